//! `flexfly flight-test`: a simulated subcritical flight-test programme: free decays (ERA) or
//! turbulence responses (NExT-ERA) with sensor noise at each speed, damping against speed, and
//! the flutter speed predicted from them.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::ident::flight_test;
use flexfly::report;
use flexfly::scenario;

use super::common::{self, out, print_json};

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

/// The programme's options from the flags, checked (the library names the parameters; the
/// message names the flags).
fn options(args: Args) -> anyhow::Result<flight_test::Options> {
    let turbulence = args.turbulence;
    let opts = flight_test::Options {
        speeds: args.speeds,
        duration_s: args
            .duration
            .unwrap_or(flight_test::Options::default_duration_s(
                turbulence.is_some(),
            )),
        turbulence,
        noise: args.noise,
        seed: args.seed,
    };
    opts.check()?;
    Ok(opts)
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
