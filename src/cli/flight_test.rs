//! `flexfly flight-test`: a simulated subcritical flight-test programme: free decays (ERA) or
//! turbulence responses (NExT-ERA) with sensor noise at each speed, damping against speed, and
//! the flutter speed predicted from them.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::ident::flight_test;
use flexfly::report;
use flexfly::scenario;

use super::common::{self, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Test speeds V / V_ref (V_DC for the paper aircraft), at least 3
    #[arg(long, value_delimiter = ',', required = true)]
    speeds: Vec<f64>,
    /// Run length at each speed [s] (default 10, or 120 with --turbulence)
    #[arg(long)]
    duration: Option<f64>,
    /// Fly Dryden turbulence of this RMS [ft/s | m/s] from rest instead of free decays, and
    /// identify output-only (NExT-ERA)
    #[arg(long, value_name = "SIGMA")]
    turbulence: Option<f64>,
    /// Gaussian sensor noise relative to each channel's RMS (0 ..= 1)
    #[arg(long, default_value_t = 0.02)]
    noise: f64,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Damping, frequency and flutter margin against speed (PNG or SVG)
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

/// The slowest test speed, as a ratio of V_ref: below it a free decay of the run length is a
/// quasi-static drift (a denormal ratio printed V = inf).
const MIN_SPEED_RATIO: f64 = 0.01;

/// The programme's options from the flags, checked.
fn options(args: Args) -> anyhow::Result<flight_test::Options> {
    let speeds = args.speeds;
    if speeds.len() < 3
        || speeds
            .iter()
            .any(|r| !(r.is_finite() && *r > 0.0 && *r <= 10.0))
    {
        return Err(bad(format!(
            "--speeds: expected at least 3 speed ratios in (0, 10], found {speeds:?}"
        )));
    }
    if let Some(r) = speeds.iter().find(|&&r| r < MIN_SPEED_RATIO) {
        return Err(bad(format!(
            "--speeds: expected speed ratios of at least {MIN_SPEED_RATIO}, found {}",
            flexfly::io::short_number(*r)
        )));
    }
    let turbulence = args.turbulence;
    let duration = args
        .duration
        .unwrap_or(flight_test::Options::default_duration_s(
            turbulence.is_some(),
        ));
    common::check_number("--duration", duration, 0.5, 3600.0)?;
    if let Some(sigma) = turbulence {
        common::check_number("--turbulence", sigma, 1e-9, 1e4)?;
    }
    common::check_number("--noise", args.noise, 0.0, 1.0)?;
    Ok(flight_test::Options {
        speeds,
        duration_s: duration,
        turbulence,
        noise: args.noise,
        seed: args.seed,
    })
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    common::check_plot(args.plot.as_deref())?;
    let (scenario, plot, json) = (args.scenario.clone(), args.plot.clone(), args.json);
    let opts = options(args)?;
    let template = scenario::Template::load(&scenario, set)?;
    let p = flight_test::run(&template, &opts)?;
    if let Some(path) = &plot {
        flexfly::plot::flight_test(&p, path)?;
    }
    if json {
        print_json(&serde_json::to_value(&p)?)?;
    } else {
        out(&report::flight_test_text(&p))?;
    }
    Ok(ExitCode::SUCCESS)
}
