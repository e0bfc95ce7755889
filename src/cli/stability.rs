//! `flexfly stability`: flutter and divergence speeds, static margin, and which instability is
//! critical.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::analysis::{general, pk};
use flexfly::report;
use flexfly::scenario::Scenario;
use flexfly::stability::SearchOptions;

use super::common::{self, bad, out, print_json};

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    Eigen,
    Pk,
}

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Lowest speed searched, V / V_ref (V_DC for the paper aircraft, the model's reference
    /// speed for a model file)
    #[arg(long, default_value_t = 0.02)]
    from: f64,
    /// Highest speed searched, V / V_ref
    #[arg(long, default_value_t = 3.0)]
    to: f64,
    /// Number of speeds from --from to --to, both included, on which crossings are bracketed
    /// before they are located (default: 601 on the characteristic polynomial; a model file
    /// above 24 roots is followed by adaptive continuation instead)
    #[arg(long)]
    steps: Option<usize>,
    /// eigen: eigenvalues of the state matrix (with lag states when unsteady); pk: p-k in the
    /// frequency domain with Theodorsen's C(k) (C = 1 when quasi-steady), paper aircraft only
    #[arg(long, value_enum, default_value = "eigen")]
    method: Method,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let sc = common::load(&args.scenario, set)?;
    let speeds = args.steps.unwrap_or(general::DEFAULT_STEPS + 1);
    let steps = flexfly::sweep::speed_grid(args.from, args.to, speeds)?;
    if args.method == Method::Pk {
        run_pk(&args, &sc, steps)?;
        return Ok(ExitCode::SUCCESS);
    }
    let search = SearchOptions {
        from_ratio: args.from,
        to_ratio: args.to,
        steps,
        ..SearchOptions::default()
    };
    let m = sc.model();
    let st = flexfly::sweep::analyze_model(
        &sc,
        &m,
        &search,
        args.steps.is_none(),
        &flexfly::cancel::Cancel::new(),
    )?;
    if args.json {
        let mut v = serde_json::to_value(&st)?;
        v["units"] = serde_json::json!(sc.units);
        print_json(&v)
    } else {
        out(&report::general::stability_text(&st, m.as_ref()))
    }?;
    Ok(ExitCode::SUCCESS)
}

/// p-k with the lift deficiency of the scenario's aerodynamics (the paper aircraft only).
fn run_pk(args: &Args, sc: &Scenario, steps: usize) -> anyhow::Result<()> {
    let model = common::paper_model(sc).ok_or_else(|| {
        bad(
            "--method pk: p-k uses the paper aircraft's strip theory ([aircraft]); a model file \
             has no Theodorsen function",
        )
    })?;
    common::refuse_loop(sc, "--method pk")?;
    let opts = pk::PkOptions {
        from_ratio: args.from,
        to_ratio: args.to,
        steps,
        ..Default::default()
    };
    let p = pk::flutter(&model, &pk::lift_deficiency(&sc.aero), &opts)?;
    if args.json {
        print_json(&serde_json::to_value(&p)?)
    } else {
        out(&report::pk_text(
            &sc.name,
            &p,
            sc.units,
            sc.aero.is_unsteady(),
        ))
    }
}
