//! `flexfly turbulence`: continuous turbulence in the frequency domain: exact transfer
//! functions from the gust to every output, output PSDs, A-bar (RMS per unit RMS gust) and N0;
//! with `--monte-carlo`, the same turbulence flown in the time domain beside them.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::analysis::turbulence::{self, DesignIntensity, Spectrum, TurbulenceResult};
use flexfly::model::matrices::MatrixModel;
use flexfly::report;
use flexfly::scenario::Scenario;
use flexfly::shard::Shard;
use flexfly::sim::monte_carlo;

use super::common::{self, Progress, bad, out, print_json};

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

/// The turbulence analysed, checked: the spectrum, sigma_w, L and the frequencies.
struct Request {
    spectrum: Spectrum,
    sigma: f64,
    scale: f64,
    frequencies: usize,
}

/// The scenario's first turbulence gust: its index, spectrum, sigma_w and L.
fn own_turbulence(sc: &Scenario) -> Option<(usize, Spectrum, f64, f64)> {
    use flexfly::inputs::GustShape;
    sc.gusts
        .iter()
        .enumerate()
        .find_map(|(i, g)| match g.shape {
            GustShape::Dryden {
                sigma,
                scale_length,
                ..
            } => Some((i, Spectrum::Dryden, sigma, scale_length)),
            GustShape::VonKarman {
                sigma,
                scale_length,
                ..
            } => Some((i, Spectrum::VonKarman, sigma, scale_length)),
            _ => None,
        })
}

/// The turbulence analysed: each of spectrum, sigma_w and L from its flag, else from the
/// scenario's turbulence gust (L only when the spectrum is the gust's), else the default; and
/// a note of where they come from.
fn turbulence_of(args: &Args, sc: &Scenario) -> anyhow::Result<(Spectrum, f64, f64, String)> {
    let own = own_turbulence(sc);
    let spectrum = args
        .spectrum
        .map(Spectrum::from)
        .or(own.map(|o| o.1))
        .unwrap_or(Spectrum::VonKarman);
    let sigma = args.sigma.or(own.map(|o| o.2)).unwrap_or(1.0);
    common::check_number("--sigma", sigma, 1e-9, 1e4)?;
    let own_scale = own.filter(|o| o.1 == spectrum).map(|o| o.3);
    let scale = args.scale.or(own_scale).unwrap_or_else(|| {
        flexfly::inputs::default_scale_length(sc.units, spectrum == Spectrum::Dryden)
    });
    common::check_number("--scale", scale, 1e-3, 1e6)?;
    let flags: Vec<&str> = [
        (args.spectrum.is_some(), "--spectrum"),
        (args.sigma.is_some(), "--sigma"),
        (args.scale.is_some(), "--scale"),
    ]
    .iter()
    .filter(|f| f.0)
    .map(|f| f.1)
    .collect();
    let source = match (own, flags.is_empty()) {
        (Some((i, ..)), true) => format!("the scenario's gust[{i}]"),
        (Some((i, ..)), false) => format!("the scenario's gust[{i}] with {}", flags.join(", ")),
        (None, true) => "default: the scenario has no turbulence gust".to_string(),
        (None, false) => flags.join(", "),
    };
    Ok((spectrum, sigma, scale, source))
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    if !(100..=1_000_000).contains(&args.frequencies) {
        return Err(bad(format!(
            "--frequencies: expected 100 ..= 1000000, found {}",
            args.frequencies
        )));
    }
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
    let (spectrum, sigma, scale, source) = turbulence_of(&args, &sc)?;
    let (mm, v) = flexfly::simulate::matrix_model_of(&sc);
    let mm = mm.as_ref();
    let design = design(&args, &sc)?;
    let mc = args
        .monte_carlo
        .map(|runs| mc_options(&args, runs))
        .transpose()?;
    let what = if mc.is_some() {
        "continuous turbulence (Monte Carlo statistics)"
    } else {
        "continuous turbulence (PSD loads)"
    };
    flexfly::simulate::require_stable(&sc, mm, v, what)?;
    let req = Request {
        spectrum,
        sigma,
        scale,
        frequencies: args.frequencies,
    };
    let density = sc.flight.density;
    let r = turbulence::analyze(mm, density, v, spectrum, req.sigma, scale, req.frequencies)?
        .with_design(design)
        .with_source(source);
    if let Some((runs, shard)) = mc {
        return run_monte_carlo(&args, &sc, (mm, v), &req, &r, (runs, shard));
    }
    if args.json {
        print_json(&serde_json::to_value(&r)?)?;
    } else {
        out(&report::turbulence_text(&sc.name, sc.units, &r))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// U_sigma of the design loads: --u-sigma, else CS-25.341(b)(3)'s at the scenario's altitude.
fn design(args: &Args, sc: &Scenario) -> anyhow::Result<DesignIntensity> {
    common::check_number("--fg", args.fg, 1e-6, 1.0)?;
    Ok(match args.u_sigma {
        Some(u) => {
            common::check_number("--u-sigma", u, 1e-9, 1e4)?;
            DesignIntensity {
                u_sigma: u,
                source: "--u-sigma".into(),
            }
        }
        None => DesignIntensity::cs25(sc.flight.altitude, args.fg, sc.units),
    })
}

/// The Monte Carlo runs and the shard of them flown, checked.
fn mc_options(args: &Args, runs: usize) -> anyhow::Result<(usize, Shard)> {
    if !(2..=1_000_000).contains(&runs) {
        return Err(bad(format!(
            "--monte-carlo: expected 2 ..= 1000000 runs, found {runs}"
        )));
    }
    common::check_number("--duration", args.duration, 1e-3, 1e6)?;
    common::check_number("--settle", args.settle, 0.0, 1e6)?;
    Ok((runs, common::shard(args.shard.as_deref())?))
}

/// The turbulence flown `runs` times (this shard of them) beside the PSD results `psd`.
fn run_monte_carlo(
    args: &Args,
    sc: &Scenario,
    (mm, v): (&MatrixModel, f64),
    req: &Request,
    psd: &TurbulenceResult,
    (runs, shard): (usize, Shard),
) -> anyhow::Result<ExitCode> {
    let opts = monte_carlo::Options {
        filter: req.spectrum.filter(),
        sigma: req.sigma,
        scale_length: req.scale,
        runs,
        seed: args.seed,
        duration_s: args.duration,
        settle_s: args.settle,
        shard,
    };
    let bar = Progress::new(shard.range(runs).len() as u64, args.quiet, "runs");
    let mc = monte_carlo::run(sc, mm, v, &opts, &|| bar.tick())?;
    bar.finish();
    let (rho, n) = (sc.flight.density, req.frequencies);
    let filt = turbulence::analyze_filter(mm, rho, v, req.spectrum, req.sigma, req.scale, n)?;
    let doc = report::monte_carlo_json(&sc.name, psd, &filt, &mc, &opts);
    if args.json || shard != Shard::WHOLE {
        print_json(&doc)?;
    } else {
        out(&report::monte_carlo_text(&doc))?;
    }
    Ok(ExitCode::SUCCESS)
}
