//! `flexfly merge`: the JSON of `sweep --shard K/N` (or `turbulence --monte-carlo --shard K/N`)
//! runs joined into the unsharded run's.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::report;

use super::common::{SweepOutputs, bad, emit_json, out};

#[derive(clap::Args)]
pub struct Args {
    /// The JSON outputs of the `--shard K/N` runs to join (every shard once)
    #[arg(required = true)]
    files: Vec<PathBuf>,
    #[command(flatten)]
    outputs: SweepOutputs,
}

/// Each file's name and JSON document.
fn read(files: &[PathBuf]) -> anyhow::Result<Vec<(String, serde_json::Value)>> {
    let mut docs = Vec::new();
    for f in files {
        let name = f.display().to_string();
        flexfly::io::check_regular_input(f).map_err(|e| bad(format!("{name}: {e}")))?;
        let text =
            std::fs::read_to_string(f).map_err(|e| bad(format!("{name}: cannot read: {e}")))?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| bad(format!("{name}: expected sweep JSON: {e}")))?;
        docs.push((name, v));
    }
    Ok(docs)
}

pub fn run(args: Args, _set: &[String]) -> anyhow::Result<ExitCode> {
    let outputs = &args.outputs;
    outputs.claim_stdout();
    outputs.check()?;
    let docs = read(&args.files)?;
    if docs.iter().any(|(_, v)| !v["monte_carlo"].is_null()) {
        let doc = report::merge_monte_carlo(&docs)?;
        // The file first: a bad --out fails before anything is printed.
        if outputs.out.is_some() {
            emit_json(&doc, outputs.out.as_ref())?;
        }
        out(&report::monte_carlo_text(&doc))?;
        return Ok(ExitCode::SUCCESS);
    }
    let merged = report::sweep::merge(&docs)?;
    let result: flexfly::sweep::SweepResult = report::sweep::from_json(&merged)?;
    outputs.check_model(result.is_paper(), !merged["axis2"].is_null())?;
    if outputs.csv.is_some() || outputs.plot.is_some() {
        outputs.write(&result)?;
    }
    emit_json(&merged, outputs.out.as_ref())?;
    Ok(ExitCode::SUCCESS)
}
