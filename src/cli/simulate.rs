//! `flexfly simulate`: a perturbed flight integrated in time (initial disturbance and gusts),
//! streamed to the CSV, the Rerun recording and the figure asked for.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::cancel::Cancel;
use flexfly::observe::{CsvWriter, Observer};
use flexfly::plot::PlotObserver;
use flexfly::report;
use flexfly::scenario::Scenario;
use flexfly::simulate::{self, SimReport};
use flexfly::viz;

use super::common::{self, Progress, RerunArgs, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Write the time histories as CSV
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// CSV columns after t_s, comma-separated, by channel name or column [default: all]; the
    /// paper aircraft's: plunge, pitch, tip_deflection, plunge_rate, pitch_rate, tip_rate,
    /// alpha, load_factor, root_bending_moment, root_shear, root_bending_moment_fs,
    /// root_shear_fs, gust
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    channels: Vec<String>,
    /// Draw the time histories with the detection verdict as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print a JSON summary instead of the table
    #[arg(long)]
    json: bool,
    /// Deformation exaggeration for the 3-D aircraft
    #[arg(long, default_value_t = viz::DEFAULT_EXAGGERATION)]
    exaggerate: f64,
    /// No progress bar
    #[arg(long, short)]
    quiet: bool,
    #[command(flatten)]
    rerun: RerunArgs,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(args.csv.as_deref())?;
    common::check_number("--exaggerate", args.exaggerate, 0.0, 1e6)?;
    common::check_plot(args.plot.as_deref())?;
    let sc = common::load(&args.scenario, set)?;
    let report = fly(&args, &sc)?;
    if args.json {
        print_json(&report::sim_json(&report))?;
    } else {
        out(&report::sim_text(&report))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Output samples of the run: the figure's capacity.
fn samples(sc: &Scenario) -> usize {
    (sc.simulation.duration_s * sc.simulation.output_rate_hz) as usize
}

/// Flies the scenario into the sinks asked for: the CSV of the selected channels, the Rerun
/// recording and the figure. Every sink opens before any work, so a bad path or an absent
/// viewer fails first; whatever happens, the outputs that hold data are completed.
fn fly(args: &Args, sc: &Scenario) -> anyhow::Result<SimReport> {
    let p = simulate::prepare(sc)?;
    let selected = p.channels_named(&args.channels)?;
    let columns = p.csv_columns((!selected.is_empty()).then_some(selected.as_slice()));
    let mut csv = args
        .csv
        .as_ref()
        .map(|path| CsvWriter::create(path, &columns))
        .transpose()?;
    let mut rr = args
        .rerun
        .sink()
        .map(|s| viz::SimRecorder::new(&s, sc, &p, args.exaggerate))
        .transpose()?;
    let mut plot = args.plot.as_ref().map(|_| PlotObserver::new(samples(sc)));
    let bar = Progress::simulated(args.quiet || args.json);
    let result = {
        let mut obs: Vec<&mut dyn Observer> = Vec::new();
        if let Some(c) = csv.as_mut() {
            obs.push(c);
        }
        if let Some(r) = rr.as_mut() {
            obs.push(r);
        }
        if let Some(p) = plot.as_mut() {
            obs.push(p);
        }
        simulate::run_measured(sc, &p, &mut obs, &mut |f| bar.at(f), &Cancel::new())
    };
    bar.finish();
    let rr_done = rr.map(|r| r.finish(result.as_ref().ok())).transpose();
    let report = result?;
    // A failed recording fails the command: the CSV is then not moved into place.
    rr_done?;
    if let Some(c) = csv {
        c.finish()?;
    }
    if let (Some(path), Some(o)) = (&args.plot, plot) {
        o.finish(&report, &p, path)?;
    }
    Ok(report)
}
