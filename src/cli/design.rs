//! `flexfly design`: an LQR law for the scenario's control surfaces at its flight condition, written as a `[control.law]` a scenario can fly.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::design::DesignRequest;

use super::common::{self, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file with [[control.surface]] tables (TOML; `--set` overrides its values);
    /// its [control.law], if any, is replaced
    scenario: PathBuf,
    /// Weight W >= 0 on an output, NAME=W [per output unit squared], NAME a channel of the
    /// open-loop model as a law's `sensors` name it (e.g. pitch=1 in deg, tip_deflection=10 in
    /// ft); repeatable: Q = C_w^T W C_w
    #[arg(long = "weight", value_name = "NAME=W")]
    weight: Vec<String>,
    /// Weight e >= 0 of the identity on every state (mixed units: coordinates, rates, lag and
    /// actuator states), added to Q
    #[arg(long, value_name = "E", default_value_t = 0.0)]
    state_weight: f64,
    /// Weight r > 0 on each surface's command, R = r I [per surface unit squared]
    #[arg(long, value_name = "R", default_value_t = 1.0)]
    control_weight: f64,
    /// The law's sensors, comma-separated channel names (default: the open model's first
    /// displacement and rate channels that together measure every state)
    #[arg(long, value_name = "NAME,NAME,..", value_delimiter = ',')]
    sensors: Option<Vec<String>>,
    /// Write the scenario's [[control.surface]] tables and the new [control.law] as TOML (`-`
    /// for stdout)
    #[arg(long, value_name = "FILE.toml")]
    out: Option<PathBuf>,
    /// Print JSON (A, B, Q, R, N, P, K, G, the roots, the first instabilities) instead of the
    /// report
    #[arg(long)]
    json: bool,
}

/// NAME=W pairs from --weight.
fn weights(list: &[String]) -> anyhow::Result<Vec<(String, f64)>> {
    list.iter()
        .map(|w| {
            let Some((name, value)) = w.split_once('=') else {
                return Err(bad(format!(
                    "--weight: expected NAME=W (an output name and a weight >= 0), found `{w}`"
                )));
            };
            let value: f64 = value.trim().parse().map_err(|_| {
                bad(format!(
                    "--weight: expected NAME=W with W a number >= 0, found `{w}`"
                ))
            })?;
            Ok((name.trim().to_string(), value))
        })
        .collect()
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let sc = common::load(&args.scenario, set)?;
    let req = DesignRequest {
        weights: weights(&args.weight)?,
        state_weight: args.state_weight,
        control_weight: args.control_weight,
        sensors: args.sensors.clone(),
    };
    let d = flexfly::design::design(&sc, &req).map_err(|e| match e {
        // The library names its parameters; here they are flags.
        flexfly::Error::NotFound { parameter, what } => bad(match parameter {
            "weights" => what.replacen("weights:", "--weight:", 1),
            "state_weight" => what.replacen("state_weight:", "--state-weight:", 1),
            "control_weight" => what.replacen("control_weight:", "--control-weight:", 1),
            "sensors" => what.replacen("sensors:", "--sensors:", 1),
            _ => what,
        }
        .replace("a state_weight", "a --state-weight")),
        e => e.into(),
    })?;
    if let Some(path) = &args.out {
        flexfly::io::write_atomic(path, |w| w.write_all(d.toml.as_bytes()))?;
    }
    if args.json {
        print_json(&serde_json::to_value(&d)?)?;
    } else {
        out(&d.text())?;
    }
    Ok(ExitCode::SUCCESS)
}
