//! What a command's end means to the shell: library and parse errors as messages and exit
//! codes (2 for bad input, 1 for a failure), and the signal handler that removes temporaries.

use std::process::ExitCode;

use flexfly::error::Error;

use super::common::{BadChoice, BadInput};

/// SIGINT/SIGTERM: remove the temporary outputs (targets stay as they were) and exit 128 + signal.
pub fn install_signal_cleanup() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    if let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) {
        std::thread::spawn(move || {
            if let Some(sig) = signals.forever().next() {
                flexfly::io::remove_temporaries();
                eprintln!(
                    "flexfly: interrupted (signal {sig}); temporary outputs removed, existing files unchanged"
                );
                std::process::exit(128 + sig);
            }
        });
    }
}

/// A parse error: an enum-valued flag's value that is none of its values as
/// `error: FLAG: expected A or B, found `X`` (exit 2); any other as clap reports it (`--help`
/// and `--version` exit 0, the rest 2).
pub fn parse_error(e: clap::Error) -> ExitCode {
    use clap::error::{ContextKind, ContextValue};
    use std::error::Error as _;
    if let Some(choice) = e.source().and_then(|s| s.downcast_ref::<BadChoice>()) {
        let flag = match e.get(ContextKind::InvalidArg) {
            Some(ContextValue::String(arg)) => arg.split(' ').next().unwrap_or_default(),
            _ => "",
        };
        eprintln!("error: {flag}: {choice}");
        return ExitCode::from(2);
    }
    e.exit()
}

/// Bad input (exit 2): a scenario error, a request the library refuses, a bad flag.
fn is_bad_input(e: &anyhow::Error) -> bool {
    // A scenario error arrives bare (a sweep template's) or wrapped in Error.
    e.downcast_ref::<BadInput>().is_some()
        || e.downcast_ref::<flexfly::ScenarioError>().is_some()
        || e.downcast_ref::<Error>().is_some_and(Error::is_bad_input)
}

/// Reports a failed command on stderr: exit 2 for bad input, 1 for the rest.
pub fn fail(e: &anyhow::Error) -> ExitCode {
    // A closed pipe on a `-` output: the reader is gone, nothing to say.
    if let Some(Error::Io { source, .. }) = e.downcast_ref::<Error>()
        && source.kind() == std::io::ErrorKind::BrokenPipe
    {
        return ExitCode::SUCCESS;
    }
    // The library's errors name its parameters by their flags.
    let mut msg = match (
        e.downcast_ref::<Error>(),
        e.downcast_ref::<flexfly::ScenarioError>(),
    ) {
        (Some(lib), _) => super::common::describe(lib),
        (None, Some(s)) => super::common::describe_scenario(s),
        (None, None) => e.to_string(),
    };
    // The chain, each cause once (an error whose message already quotes its source would
    // otherwise print it twice).
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !msg.contains(&c) {
            msg = format!("{msg}: {c}");
        }
    }
    eprintln!("error: {msg}");
    ExitCode::from(if is_bad_input(e) { 2 } else { 1 })
}
