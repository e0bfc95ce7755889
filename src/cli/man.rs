//! `flexfly man`: the manual page (roff) of flexfly to stdout, or with `--out DIR` the pages of
//! flexfly and of each command (`flexfly.1`, `flexfly-simulate.1`, ...) written into DIR.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::CommandFactory;

#[derive(clap::Args)]
pub struct Args {
    /// Write flexfly.1 and one page per command into this directory (it must exist) instead of
    /// printing flexfly.1
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let cmd = crate::Cli::command();
    match args.out {
        Some(dir) => {
            if !dir.is_dir() {
                return Err(super::common::BadInput(format!(
                    "--out {}: expected an existing directory",
                    dir.display()
                ))
                .into());
            }
            // Every page is rendered before any is written; each is written beside its
            // target and moved into place.
            let mut pages = vec![("flexfly.1".to_string(), render(cmd.clone())?)];
            for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
                let name = format!("flexfly-{}", sub.get_name());
                let page = render(sub.clone().name(name.clone()).bin_name(name.clone()))?;
                pages.push((format!("{name}.1"), page));
            }
            for (file, page) in pages {
                flexfly::io::write_atomic(&dir.join(file), |w| w.write_all(&page))?;
            }
        }
        None => {
            super::common::out(&String::from_utf8_lossy(&render(cmd)?))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The roff page of `cmd`.
fn render(cmd: clap::Command) -> anyhow::Result<Vec<u8>> {
    let mut page = Vec::new();
    clap_mangen::Man::new(cmd).render(&mut page)?;
    Ok(page)
}
