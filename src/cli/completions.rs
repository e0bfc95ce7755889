//! `flexfly completions SHELL`: the shell's completion script for every command and flag.

use std::process::ExitCode;

use clap::CommandFactory;

#[derive(clap::Args)]
pub struct Args {
    /// The shell to complete in
    shell: clap_complete::Shell,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut cmd = crate::Cli::command();
    let mut out = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "flexfly", &mut out);
    super::common::out(&String::from_utf8_lossy(&out))?;
    Ok(ExitCode::SUCCESS)
}
