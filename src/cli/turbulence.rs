//! `flexfly turbulence`: continuous turbulence in the frequency domain: exact transfer
//! functions from the gust to every output, output PSDs, A-bar (RMS per unit RMS gust) and N0;
//! with `--monte-carlo`, the same turbulence flown in the time domain beside them.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::analysis::turbulence::Spectrum;
use flexfly::cancel::Cancel;
use flexfly::report;
use flexfly::shard::Shard;
use flexfly::sim::turbulence::{self, TurbulenceOptions};

use super::common::{self, Progress, out, print_json};

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpectrumArg {
    Dryden,
    VonKarman,
}

impl From<SpectrumArg> for Spectrum {
    fn from(s: SpectrumArg) -> Self {
        match s {
            SpectrumArg::Dryden => Spectrum::Dryden,
            SpectrumArg::VonKarman => Spectrum::VonKarman,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// dryden or von-karman [default: the scenario's turbulence gust's, else von-karman]
    #[arg(long, value_parser = common::choice::<SpectrumArg>)]
    spectrum: Option<SpectrumArg>,
    /// RMS gust velocity sigma_w [ft/s | m/s] [default: the scenario's turbulence gust's, else 1]
    #[arg(long)]
    sigma: Option<f64>,
    /// Flight profile alleviation factor F_g of the design turbulence intensity, 0 < Fg <= 1
    /// (U_sigma = U_sigma,ref(altitude) Fg, CS-25.341(b)(3) at V_C)
    #[arg(long, default_value_t = 1.0)]
    fg: f64,
    /// The design turbulence intensity U_sigma [ft/s | m/s TAS] instead of CS-25.341(b)(3)'s
    /// (e.g. half of it at V_D)
    #[arg(long, value_name = "U")]
    u_sigma: Option<f64>,
    /// Scale length L [ft | m] (default: the scenario's turbulence gust's when the spectrum is
    /// its, else 1750 ft, 533.4 m for Dryden, MIL-F-8785C; 2500 ft, 762 m for von Karman,
    /// FAR 25 Appendix G: the defaults of scenario gusts)
    #[arg(long)]
    scale: Option<f64>,
    /// Frequencies (log-spaced, 1e-3 rad/s to 100x the largest root)
    #[arg(long, default_value_t = 2000)]
    frequencies: usize,
    /// Also fly N seeds of this turbulence in the time domain (the scenario's method and
    /// output rate, from rest; its own gusts unused) and give each output's RMS with a 95 %
    /// confidence interval beside the PSD RMS
    #[arg(long, value_name = "N")]
    monte_carlo: Option<usize>,
    /// Gust-load alleviation: the PSD loads with the scenario's control loop closed and open,
    /// on one frequency grid, and each output's RMS reduction (not with --monte-carlo)
    #[arg(long, conflicts_with = "monte_carlo")]
    alleviation: bool,
    /// First seed of --monte-carlo (runs use seed, seed + 1, ...)
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Averaging time per Monte Carlo run [s]
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Transient discarded at the start of each Monte Carlo run [s]
    #[arg(long, default_value_t = 10.0)]
    settle: f64,
    /// Only this shard K/N of the Monte Carlo runs (JSON; join the shards with `merge`)
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// No progress bar
    #[arg(short, long)]
    quiet: bool,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

/// The library's options from the flags (checked by the library, which names the fields;
/// [`common::flag`] names their flags).
fn options(args: &Args) -> Result<TurbulenceOptions, flexfly::Error> {
    Ok(TurbulenceOptions {
        spectrum: args.spectrum.map(Spectrum::from),
        sigma: args.sigma,
        scale: args.scale,
        fg: args.fg,
        u_sigma: args.u_sigma,
        frequencies: args.frequencies,
        monte_carlo: args.monte_carlo,
        seed: args.seed,
        duration_s: args.duration,
        settle_s: args.settle,
        // --shard slices the Monte Carlo runs only (ignored without them).
        shard: match args.monte_carlo {
            Some(_) => common::shard(args.shard.as_deref())?,
            None => Shard::WHOLE,
        },
    })
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let opts = options(&args)?;
    opts.check()?;
    let sc = common::load(&args.scenario, set)?;
    let limited = sc
        .plant
        .control
        .as_ref()
        .is_some_and(|(lp, _)| lp.surfaces.iter().any(|s| s.position_limit.is_some()));
    if limited && args.monte_carlo.is_none() {
        eprintln!(
            "warning: {}: the frequency domain is the linear loop's: its position limits act in the time domain only (--monte-carlo)",
            args.scenario.display()
        );
    }
    if args.alleviation {
        let a = turbulence::alleviation(&sc, &opts, &common::flag)?;
        if args.json {
            print_json(&serde_json::to_value(&a)?)?;
        } else {
            out(&report::turbulence_alleviation_text(&sc.name, sc.units, &a))?;
        }
        return Ok(ExitCode::SUCCESS);
    }
    let runs = opts.monte_carlo.map_or(0, |n| opts.shard.range(n).len());
    let bar = Progress::new(runs as u64, args.quiet || runs == 0, "runs");
    let loads = turbulence::run(&sc, &opts, &common::flag, &|| bar.tick(), &Cancel::new())?;
    bar.finish();
    let doc = report::turbulence_json(&sc.name, &loads)?;
    if args.json || (loads.monte_carlo.is_some() && opts.shard != Shard::WHOLE) {
        print_json(&doc)?;
    } else if loads.monte_carlo.is_some() {
        out(&report::monte_carlo_text(&doc))?;
    } else {
        out(&report::turbulence_text(&sc.name, sc.units, &loads.psd))?;
    }
    Ok(ExitCode::SUCCESS)
}
