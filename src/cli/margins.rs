//! `flexfly margins`: gain and phase margins of the control loop broken at each actuator input,
//! over speed, against MIL-F-9490D.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::analysis::margins::{self, MarginOptions};
use flexfly::report;
use flexfly::stability::SearchOptions;

use super::common::{self, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file with a [control] loop (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Lowest speed, a ratio of the reference speed (V_DC for the paper aircraft)
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest speed, a ratio of the reference speed (default: 1.2 times the open loop's
    /// first instability, or 1.5)
    #[arg(long)]
    to: Option<f64>,
    /// Number of speeds from --from to --to, both included (>= 2)
    #[arg(long, default_value_t = 21)]
    steps: usize,
    /// The requirement's limit speed V_L, a ratio of the reference speed (default: the open
    /// loop's first flutter or divergence onset): +-6 dB / +-45 deg up to it, +-3 dB / +-30 deg above
    #[arg(long, value_name = "RATIO")]
    limit_speed_ratio: Option<f64>,
    /// Frequency grid points per decade before the crossings are refined (>= 10)
    #[arg(long, default_value_t = 200)]
    points_per_decade: usize,
    /// Draw the margins against speed as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let sc = common::load(&args.scenario, set)?;
    common::check_plot(args.plot.as_deref())?;
    if args.points_per_decade < 10 || args.points_per_decade > 100_000 {
        return Err(bad(format!(
            "--points-per-decade: expected 10 to 100000, found {}",
            args.points_per_decade
        )));
    }
    let Some((lp, open)) = sc.plant.control.clone() else {
        return Err(bad(format!(
            "{}: no control loop to break: margins need [[control.surface]] and [control.law] (and no --open-loop)",
            args.scenario.display()
        )));
    };
    let r = open.reference_speed.unwrap_or(1.0);
    let open_st = flexfly::sweep::analyze_model(&sc, &open, &SearchOptions::default(), true)?;
    let (limit, source) = match (args.limit_speed_ratio, open_st.critical_speed) {
        (Some(x), _) => {
            if !(x.is_finite() && x > 0.0) {
                return Err(bad(format!(
                    "--limit-speed-ratio: expected a ratio > 0, found {x}"
                )));
            }
            (x * r, "given".to_string())
        }
        (None, Some(v)) => (
            v,
            format!("the open loop's {} onset", open_st.critical.words()),
        ),
        (None, None) => (
            f64::INFINITY,
            "none (the open loop is stable over the search)".into(),
        ),
    };
    let to = args.to.unwrap_or(if limit.is_finite() {
        1.2 * limit / r
    } else {
        1.5
    });
    let intervals = common::speed_grid("--from/--to/--steps", args.from, to, args.steps)?;
    let (v0, v1) = common::speed_range(open.as_ref(), args.from, to);
    let speeds: Vec<f64> = (0..=intervals)
        .map(|i| v0 + (v1 - v0) * i as f64 / intervals as f64)
        .collect();
    let opts = MarginOptions {
        points_per_decade: args.points_per_decade,
        ..MarginOptions::default()
    };
    let study = margins::study(
        &open,
        &lp,
        sc.flight.density,
        &speeds,
        limit,
        &source,
        &opts,
    )?;
    if let Some(path) = &args.plot {
        let title = format!("{}: loop margins at the actuator inputs", sc.name);
        flexfly::plot::margins(&study, &title, path)?;
    }
    if args.json {
        print_json(&serde_json::to_value(&study)?)?;
    } else {
        out(&report::margins_table(&sc.name, &study))?;
    }
    Ok(ExitCode::SUCCESS)
}
