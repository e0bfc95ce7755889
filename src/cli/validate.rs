//! `flexfly validate`: the eigenvalues against modes identified (ERA) from a simulated free
//! response; with `--flutter-search`, the flutter speed bracketed from time-domain runs too.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::ident::validate::{self, FlutterSearchOptions, ValidateOptions};
use flexfly::report;
use flexfly::viz;

use super::common::{self, RerunArgs, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Relative tolerance on each root
    #[arg(long, default_value_t = 1e-3)]
    tolerance: f64,
    /// Identification window after the gusts [s]
    #[arg(long, default_value_t = 2.0)]
    window: f64,
    /// Check a root only if its predicted (Cramer-Rao) identification error from this
    /// response is this many times below its tolerance; 0 checks every root. Model files
    /// and lag states only, where the response's modal makeup is known
    #[arg(long, default_value_t = 30.0)]
    margin: f64,
    /// Also bracket the flutter speed from time-domain runs alone
    #[arg(long)]
    flutter_search: bool,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    rerun: RerunArgs,
}

/// Exit 1 when a checked root or the flutter search fails.
pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(None)?;
    let sc = common::load(&args.scenario, set)?;
    let opts = ValidateOptions {
        tolerance: args.tolerance,
        window_s: args.window,
        margin: args.margin,
        ..Default::default()
    };
    let search = FlutterSearchOptions::default();
    let v = validate::validate(&sc, &opts)?;
    let fs = args
        .flutter_search
        .then(|| validate::flutter_search(&sc, &search, &opts))
        .transpose()?;
    let text = || report::validation_text(&v, fs.as_ref());
    if let Some(sink) = args.rerun.sink() {
        viz::record_validation(&sink, &sc, &v, &text())?;
    }
    if args.json {
        let mut j = serde_json::to_value(&v)?;
        if let Some(f) = &fs {
            j["flutter_search"] = serde_json::to_value(f)?;
        }
        print_json(&j)?;
    } else {
        out(&text())?;
    }
    Ok(if validate::passes(&v, fs.as_ref(), &search) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
