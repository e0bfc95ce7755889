//! `flexfly export-model`: the scenario's paper aircraft as a model file (Roger form), to run as
//! `[model] file`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use flexfly::error::Error;
use flexfly::model::matrices::MatrixModel;

use super::common::{self, bad};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// The model file to write (TOML; `-` for stdout)
    #[arg(long, value_name = "FILE.toml")]
    out: PathBuf,
    /// Put the matrices in this NumPy .npz beside the TOML instead of inline
    #[arg(long, value_name = "FILE.npz")]
    npz: Option<PathBuf>,
}

/// Refuses, before any work, a .npz to stdout (`-`: the model file names it by path) and a
/// .npz that is the model file itself (the TOML would name itself as its matrices).
fn check(out: &Path, npz: Option<&Path>) -> anyhow::Result<()> {
    let Some(npz) = npz else { return Ok(()) };
    if flexfly::io::is_stdout(npz) {
        return Err(bad(
            "--npz -: the model file names its .npz by path, so it cannot go to stdout; give a \
             file name",
        ));
    }
    let same = |a: &Path, b: &Path| match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => std::path::absolute(a).ok() == std::path::absolute(b).ok(),
    };
    if !flexfly::io::is_stdout(out) && same(out, npz) {
        return Err(bad(format!(
            "--out and --npz: expected two different files, found {} for both",
            out.display()
        )));
    }
    Ok(())
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    check(&args.out, args.npz.as_deref())?;
    let sc = common::load(&args.scenario, set)?;
    if !sc.is_paper() {
        return Err(bad(format!(
            "{}: export-model writes the paper aircraft; this scenario already names a model file",
            args.scenario.display()
        )));
    }
    // The paper aircraft in Roger form as it flies (with the Wagner and Kussner lags when
    // unsteady), without a control loop: its surfaces are [[control]] entries, the law stays in
    // the scenario.
    let mm = sc.plant.open_model().as_ref().clone();
    write(&mm, &args.out, args.npz.as_deref())?;
    let out = if flexfly::io::is_stdout(&args.out) {
        "stdout".to_string()
    } else {
        args.out.display().to_string()
    };
    eprintln!(
        "{}: the paper aircraft at rho = {} written to {}{}",
        sc.name,
        sc.flight.density,
        out,
        args.npz
            .as_ref()
            .map_or(String::new(), |p| format!(" (matrices in {})", p.display()))
    );
    if sc.plant.control.is_some() {
        eprintln!(
            "{}: the open loop, its surfaces as [[control]] entries; the [control] law is the scenario's, not the model's",
            sc.name
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// The .npz as the TOML names it: relative to the model file when beside it, else absolute.
fn npz_name(npz: &Path, out: &Path) -> String {
    if npz.parent() == out.parent() && !flexfly::io::is_stdout(out) {
        npz.file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default()
    } else {
        std::path::absolute(npz)
            .map(|a| a.display().to_string())
            .unwrap_or_else(|_| npz.display().to_string())
    }
}

fn io(p: &Path, e: std::io::Error) -> Error {
    Error::Io {
        context: format!("cannot write {}", p.display()),
        source: e,
    }
}

/// Writes the model file `out` (`-`: stdout; the matrices to `npz`). Both files complete as
/// temporaries first, then move into place back to back ([`flexfly::io::persist`]), the .npz
/// first: a failure leaves neither, and the TOML never names a half-written .npz.
fn write(mm: &MatrixModel, out: &Path, npz: Option<&Path>) -> Result<(), Error> {
    let rel = npz.map(|p| npz_name(p, out));
    let npz_tmp = npz
        .map(|p| flexfly::io::temp_beside(p, ".npz.tmp"))
        .transpose()?;
    let text = flexfly::model::matrices::to_toml(
        mm,
        npz_tmp
            .as_ref()
            .zip(rel.as_deref())
            .map(|(t, r)| (t.path(), r)),
    )
    .map_err(|e| io(npz.unwrap_or(out), e))?;
    if let (Some(t), Some(p)) = (npz_tmp, npz) {
        flexfly::io::persist(t.into_temp_path(), p)?;
    }
    // `-`: standard output.
    flexfly::io::write_atomic(out, |w| w.write_all(text.as_bytes()))
}
