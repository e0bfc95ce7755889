//! `flexfly compare`: the paper aircraft's flutter and divergence under quasi-steady, unsteady
//! (lag states) and p-k (Theodorsen) aerodynamics, side by side; at one point or over a sweep.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use flexfly::analysis::compare::{self, CompareOptions, Comparison};
use flexfly::model::Model;
use flexfly::report;
use flexfly::scenario::{self, Scenario};
use flexfly::shard::Shard;
use flexfly::stability::SearchOptions;
use flexfly::sweep::{self, Axis, SweepSpec};

use super::common::{self, MAX_STEPS, Progress, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Lowest V/V_DC searched
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest V/V_DC searched
    #[arg(long, default_value_t = 3.0)]
    to: f64,
    /// Number of speeds from --from to --to, both included, on which crossings are bracketed
    /// before bisection (>= 3)
    #[arg(long, default_value_t = 601)]
    steps: usize,
    /// Draw both theories' root loci (pitch and bending) and the three flutter points as PNG or
    /// SVG; with --sweep, the three theories' flutter and divergence speeds against the key
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Compare over a sweep of this scenario key (e.g. aircraft.wing_position: the paper's
    /// Fig. 6 with both theories) from --sweep-from to --sweep-to in --sweep-steps values
    #[arg(long, value_name = "KEY")]
    sweep: Option<String>,
    /// First value of the swept key
    #[arg(long, requires = "sweep")]
    sweep_from: Option<f64>,
    /// Last value of the swept key
    #[arg(long, requires = "sweep")]
    sweep_to: Option<f64>,
    /// Values of the swept key (>= 2)
    #[arg(long, default_value_t = 21)]
    sweep_steps: usize,
    /// No progress bar
    #[arg(long, short)]
    quiet: bool,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

const NOT_PAPER: &str = "compare: the theories are the paper aircraft's ([aircraft]); a model \
                         file carries its own aerodynamics";

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    common::check_plot(args.plot.as_deref())?;
    match args.sweep.clone() {
        Some(key) => run_sweep(&args, key, set),
        None => run_point(&args, set),
    }
}

/// The theories at the scenario's flight condition.
fn run_point(args: &Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let sc = common::load(&args.scenario, set)?;
    let steps = speed_intervals(args)?;
    let model = common::paper_model(&sc).ok_or_else(|| bad(NOT_PAPER))?;
    common::refuse_loop(&sc, "compare")?;
    let opts = CompareOptions {
        from_ratio: args.from,
        to_ratio: args.to,
        steps,
        ..Default::default()
    };
    let c = compare::compare(&model, &sc.aero, sc.wagner_fit.as_ref(), &opts)?;
    if let Some(path) = &args.plot {
        plot_loci(&sc, &model, &c, &opts, path)?;
    }
    if args.json {
        print_json(&serde_json::to_value(&c)?)?;
    } else {
        out(&report::comparison_text(&sc.name, &c, sc.units))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Both theories' root loci (quasi-steady; the unsteady one compared) and the flutter points.
fn plot_loci(
    sc: &Scenario,
    model: &Model,
    c: &Comparison,
    opts: &CompareOptions,
    path: &Path,
) -> anyhow::Result<()> {
    let (qs, us, to) =
        flexfly::analysis::compare::figure_loci(model, sc.units, &sc.name, &sc.aero, opts)?;
    let from = opts.from_ratio;
    // The name without the scenario's own speed: the loci span a range of speeds.
    let title = format!(
        "{}: quasi-steady vs unsteady, V/V_DC = {from} .. {to}",
        flexfly::plot::style::range_title(&sc.name, &[])
    );
    flexfly::plot::compare_locus(&qs, &us, c, &title, path)?;
    Ok(())
}

/// The speed grid's intervals from --from/--to/--steps, checked as the comparison checks them.
fn speed_intervals(args: &Args) -> anyhow::Result<usize> {
    let steps = flexfly::sweep::speed_grid(args.from, args.to, args.steps)?;
    CompareOptions {
        steps,
        ..Default::default()
    }
    .check()?;
    Ok(steps)
}

/// The sweep's spec from the flags, checked.
fn sweep_spec(args: &Args, key: String) -> anyhow::Result<SweepSpec> {
    let steps = speed_intervals(args)?;
    let (Some(a), Some(b)) = (args.sweep_from, args.sweep_to) else {
        return Err(bad(
            "--sweep: give the range with --sweep-from and --sweep-to",
        ));
    };
    let n = args.sweep_steps;
    // The swept key's own range is the scenario's to check at each point (as in `sweep`): a
    // stabilizer position from -3, an altitude from 0 are values, not speed ratios.
    if !(a.is_finite() && b.is_finite()) {
        return Err(bad(format!(
            "--sweep-from/--sweep-to: expected finite values, found {a} .. {b}"
        )));
    }
    if !(2..=MAX_STEPS).contains(&n) {
        return Err(bad(format!(
            "--sweep-steps: expected 2 ..= {MAX_STEPS} values, found {n}"
        )));
    }
    Ok(SweepSpec {
        axis: Axis {
            key,
            from: a,
            to: b,
            steps: n,
        },
        axis2: None,
        search: SearchOptions {
            from_ratio: args.from,
            to_ratio: args.to,
            steps,
            ..SearchOptions::default()
        },
    })
}

/// The theories over a swept key; exit 1 when some points failed.
fn run_sweep(args: &Args, key: String, set: &[String]) -> anyhow::Result<ExitCode> {
    let spec = sweep_spec(args, key)?;
    let template = scenario::Template::load(&args.scenario, set)?;
    let first = template.instantiate(&[])?;
    if common::paper_model(&first).is_none() {
        return Err(bad(NOT_PAPER));
    }
    common::refuse_loop(&first, "compare")?;
    let bar = Progress::new(spec.len() as u64, args.quiet, "points");
    let r = sweep::run_compare(&template, &spec, Shard::WHOLE, &|| bar.tick())?;
    bar.finish();
    if let Some(path) = &args.plot {
        flexfly::plot::compare_sweep(&r, path)?;
    }
    if args.json {
        let points: Vec<serde_json::Value> = r
            .points
            .iter()
            .map(|p| match &p.result {
                Ok(c) => serde_json::json!({ "value": p.value, "comparison": c }),
                Err(e) => serde_json::json!({ "value": p.value, "error": e }),
            })
            .collect();
        print_json(&serde_json::json!({
            "scenario": r.scenario, "key": r.spec.axis.key, "points": points
        }))?;
    } else {
        out(&report::comparison_sweep_text(&r))?;
    }
    let failed = r.points.iter().filter(|p| p.result.is_err()).count();
    if failed > 0 {
        eprintln!("error: {failed} of {} points failed", r.points.len());
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}
