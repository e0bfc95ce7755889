//! `flexfly sweep`: stability over a swept scenario key (1-D), or a map over two keys (2-D), in
//! parallel, whole or in shards that `merge` joins.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::cancel::Cancel;
use flexfly::report;
use flexfly::scenario;
use flexfly::shard::Shard;
use flexfly::sweep::{self, Axis, SweepSpec};

use super::common::{self, Progress, SweepOutputs, out};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// The swept key, any numeric scenario value, e.g. aircraft.wing_position
    #[arg(long, value_name = "SECTION.KEY")]
    param: String,
    /// First value of --param
    #[arg(long, allow_negative_numbers = true)]
    from: f64,
    /// Last value of --param
    #[arg(long, allow_negative_numbers = true)]
    to: f64,
    /// Number of values from --from to --to, both included
    #[arg(long, default_value_t = 21)]
    steps: usize,
    /// A second swept key: a 2-D map (the second key varies fastest)
    #[arg(long, value_name = "SECTION.KEY", requires_all = ["from2", "to2"])]
    param2: Option<String>,
    /// First value of --param2
    #[arg(long, allow_negative_numbers = true, requires = "param2")]
    from2: Option<f64>,
    /// Last value of --param2
    #[arg(long, allow_negative_numbers = true, requires = "param2")]
    to2: Option<f64>,
    /// Number of values from --from2 to --to2, both included
    #[arg(long, default_value_t = 21, requires = "param2")]
    steps2: usize,
    /// Lowest speed searched at each point, V / V_ref (V_DC for the paper aircraft, the
    /// model's reference speed for a model file)
    #[arg(long, default_value_t = 0.02)]
    speed_from: f64,
    /// Highest speed searched at each point, V / V_ref
    #[arg(long, default_value_t = 3.0)]
    speed_to: f64,
    /// Number of speeds from --speed-from to --speed-to, both included, on which each point's
    /// crossings are bracketed before bisection (>= 3)
    #[arg(long, default_value_t = 601)]
    speed_steps: usize,
    /// Compute only the K-th of N slices (prints its JSON; join the slices with `merge`)
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    #[command(flatten)]
    outputs: SweepOutputs,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
    /// No progress bar
    #[arg(long, short)]
    quiet: bool,
}

/// The sweep's spec from the flags, checked ([`sweep::search`], [`SweepSpec::check`]; the
/// axes' values are checked by the run).
fn spec(args: &Args) -> Result<SweepSpec, flexfly::Error> {
    let spec = SweepSpec {
        axis: Axis {
            key: args.param.clone(),
            from: args.from,
            to: args.to,
            steps: args.steps,
        },
        axis2: args.param2.clone().map(|key| Axis {
            key,
            from: args.from2.unwrap_or(0.0),
            to: args.to2.unwrap_or(0.0),
            steps: args.steps2,
        }),
        search: sweep::search(args.speed_from, args.speed_to, args.speed_steps)?,
    };
    spec.check()?;
    Ok(spec)
}

/// Exit 1 when some points failed.
pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let outputs = &args.outputs;
    outputs.claim_stdout();
    let spec = spec(&args)?;
    outputs.check()?;
    let template = scenario::Template::load(&args.scenario, set)?;
    let paper = template.instantiate(&[])?.is_paper();
    outputs.check_model(paper, spec.axis2.is_some())?;
    let shard = common::shard(args.shard.as_deref())?;
    let bar = Progress::new(shard.range(spec.len()).len() as u64, args.quiet, "points");
    let result = sweep::run(&template, &spec, shard, &|| bar.tick(), &Cancel::new())?;
    bar.finish();
    outputs.write(&result)?;
    let as_json = args.json || outputs.out.is_some() || shard != Shard::WHOLE;
    let failed = result.points.iter().filter(|p| p.result.is_err()).count();
    let total = result.points.len();
    if as_json {
        common::emit_json(&report::sweep::to_json(&result), outputs.out.as_ref())?;
    } else {
        out(&report::sweep::to_text(&result))?;
    }
    if failed > 0 {
        eprintln!("error: {failed} of {total} points failed (see their `error` entries)");
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}
