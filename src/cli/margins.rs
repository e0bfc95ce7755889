//! `flexfly margins`: gain and phase margins of the control loop broken at each actuator input,
//! over speed, against MIL-F-9490D.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::analysis::margins::MarginOptions;
use flexfly::report;
use flexfly::sweep::MarginRequest;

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
    /// Draw the Bode diagram of each broken loop's return ratio L at every speed listed
    /// (|L| in dB and arg L in deg against frequency) as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    bode: Option<PathBuf>,
    /// Draw the Nyquist diagram of each return ratio near -1 at every speed listed, as PNG or
    /// SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    nyquist: Option<PathBuf>,
    /// Write each return ratio L(j omega) at every speed listed as CSV: surface, speed, speed
    /// ratio, omega [rad/s], Re L, Im L, |L| [dB], arg L [deg] (`-` for stdout)
    #[arg(long, value_name = "FILE.csv")]
    response: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    let sc = common::load(&args.scenario, set)?;
    for p in [&args.plot, &args.bode, &args.nyquist] {
        common::check_plot(p.as_deref())?;
    }
    if let Some(to) = args.to {
        flexfly::sweep::speed_grid(args.from, to, args.steps)?;
    }
    let req = MarginRequest {
        from_ratio: args.from,
        to_ratio: args.to,
        speeds: args.steps,
        limit_speed_ratio: args.limit_speed_ratio,
        options: MarginOptions {
            points_per_decade: args.points_per_decade,
            keep_response: args.bode.is_some() || args.nyquist.is_some() || args.response.is_some(),
            ..MarginOptions::default()
        },
    };
    let study = flexfly::sweep::margins(&sc, &req, &flexfly::cancel::Cancel::new()).map_err(
        |e| match e {
            // The library names its parameters; here they are flags.
            flexfly::Error::NotFound { parameter, what } => bad(match parameter {
                "limit_speed_ratio" => what.replace("limit_speed_ratio:", "--limit-speed-ratio:"),
                "points_per_decade" => what.replace("points_per_decade:", "--points-per-decade:"),
                "speeds" => what.replace("from_ratio/to_ratio/speeds:", "--from/--to/--steps:"),
                _ => what,
            }),
            e => e.into(),
        },
    )?;
    // The figures span the study's speeds: the name without the scenario's own.
    let name = flexfly::plot::style::range_title(&sc.name, &[]);
    if let Some(path) = &args.plot {
        let title = format!("{name}: loop margins at the actuator inputs");
        flexfly::plot::margins(&study, &title, path)?;
    }
    if let Some(path) = &args.bode {
        let title = format!("{name}: return ratios at the actuator inputs (Bode)");
        flexfly::plot::bode(&study, &title, path)?;
    }
    if let Some(path) = &args.nyquist {
        let title = format!("{name}: return ratios at the actuator inputs (Nyquist)");
        flexfly::plot::nyquist(&study, &title, path)?;
    }
    if let Some(path) = &args.response {
        report::write_margins_response(&study, path)?;
    }
    if args.json {
        print_json(&serde_json::to_value(&study)?)?;
    } else {
        out(&report::margins_table(&sc.name, &study))?;
    }
    Ok(ExitCode::SUCCESS)
}
