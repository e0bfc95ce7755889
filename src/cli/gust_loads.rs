//! `flexfly gust-loads`: the tuned discrete gust (CS-25.341(a)): 1-cosine gusts of U_ds(H) over
//! the gradient range, each output's worst peak and the gradient that gives it, in parallel.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::report;
use flexfly::sim::gust_loads::{self, TunedGustOptions};
use flexfly::units::Units;

use super::common::{self, out, print_json};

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
    /// Gust-load alleviation: fly the gusts with the scenario's control loop closed and open,
    /// and report each channel's worst peak in both and the reduction
    #[arg(long)]
    alleviation: bool,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

/// Warns of a gradient range reaching outside CS-25's (the library refuses one outside its own).
fn warn_range(opts: &TunedGustOptions, units: Units) {
    let (lo, hi) = TunedGustOptions::cs25_range(units);
    let (from, to) = opts.range(units);
    if opts.outside_cs25(units) {
        eprintln!(
            "warning: --from/--to: gradients {from} .. {to} {u} reach outside the CS-25.341(a)(3) \
             range {lo} ..= {hi} {u}; U_ds = U_ref F_g (H / 350 ft)^(1/6) is extrapolated there",
            u = units.length()
        );
    }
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
    // Checked before the warning (run checks again): a refused range is not also warned of.
    opts.check(sc.units, sc.simulation.duration_s)?;
    warn_range(&opts, sc.units);
    if args.alleviation {
        let a = gust_loads::alleviation(&sc, &opts, &flexfly::cancel::Cancel::new())?;
        if let Some(path) = &args.plot {
            flexfly::plot::gust_loads(&a.closed, sc.units.length(), path)?;
        }
        if args.json {
            print_json(&serde_json::to_value(&a)?)?;
        } else {
            out(&report::alleviation_text(&a, sc.units))?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let r = gust_loads::run(&sc, &opts, &flexfly::cancel::Cancel::new())?;
    if let Some(path) = &args.plot {
        flexfly::plot::gust_loads(&r, sc.units.length(), path)?;
    }
    if args.json {
        print_json(&serde_json::to_value(&r)?)?;
    } else {
        out(&report::gust_loads_text(&r, sc.units))?;
    }
    Ok(ExitCode::SUCCESS)
}
