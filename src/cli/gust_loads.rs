//! `flexfly gust-loads`: the tuned discrete gust (CS-25.341(a)): 1-cosine gusts of U_ds(H) over
//! the gradient range, each output's worst peak and the gradient that gives it, in parallel.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::report;
use flexfly::sim::gust_loads::{self, TunedGustOptions};
use flexfly::units::Units;

use super::common::{self, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Shortest gradient H [ft | m] (CS-25: 30 ft, 9 m)
    #[arg(long)]
    from: Option<f64>,
    /// Longest gradient H [ft | m] (CS-25: 350 ft, 107 m)
    #[arg(long)]
    to: Option<f64>,
    /// Gradients from --from to --to, both included
    #[arg(long, default_value_t = 33)]
    steps: usize,
    /// Flight profile alleviation factor F_g (0 < F_g <= 1)
    #[arg(long, default_value_t = 1.0)]
    fg: f64,
    /// Gust start [s]
    #[arg(long, default_value_t = 0.1)]
    start: f64,
    /// Peak against H per channel (PNG or SVG)
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

/// Refuses a gradient range outside 0 < from < to <= ten times CS-25's longest; warns of one
/// reaching outside CS-25's.
fn check_range(opts: &TunedGustOptions, units: Units) -> anyhow::Result<()> {
    let (lo, hi) = TunedGustOptions::cs25_range(units);
    let (from, to) = opts.range(units);
    let max = TunedGustOptions::max_gradient(units);
    if !(from.is_finite() && to.is_finite() && from > 0.0 && from < to && to <= max) {
        return Err(bad(format!(
            "--from/--to: expected gradients 0 < --from < --to <= {max} {} (the CS-25 range is \
             {lo} ..= {hi}), found {from} .. {to}",
            units.length()
        )));
    }
    if opts.outside_cs25(units) {
        eprintln!(
            "warning: --from/--to: gradients {from} .. {to} {u} reach outside the CS-25.341(a)(3) \
             range {lo} ..= {hi} {u}; U_ds = U_ref F_g (H / 350 ft)^(1/6) is extrapolated there",
            u = units.length()
        );
    }
    Ok(())
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    common::check_plot(args.plot.as_deref())?;
    let sc = common::load(&args.scenario, set)?;
    let opts = TunedGustOptions {
        from: args.from,
        to: args.to,
        steps: args.steps,
        fg: args.fg,
        start_s: args.start,
    };
    check_range(&opts, sc.units)?;
    if !(2..=10_000).contains(&opts.steps) {
        return Err(bad(format!(
            "--steps: expected 2 ..= 10000 gradients, found {}",
            opts.steps
        )));
    }
    common::check_number("--fg", opts.fg, 1e-6, 1.0)?;
    common::check_number("--start", opts.start_s, 0.0, sc.simulation.duration_s)?;
    let r = gust_loads::run(&sc, &opts)?;
    if let Some(path) = &args.plot {
        flexfly::plot::gust_loads(&r, path)?;
    }
    if args.json {
        print_json(&serde_json::to_value(&r)?)?;
    } else {
        out(&report::gust_loads_text(&r, sc.units))?;
    }
    Ok(ExitCode::SUCCESS)
}
