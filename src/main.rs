//! The `flexfly` command line: parses arguments and dispatches to the library.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use flexfly::error::Error;
use flexfly::report;
use flexfly::scenario::{self, Scenario};
use flexfly::stability::{self, SearchOptions};
use flexfly::viz::{self, RerunSink};

#[derive(Parser)]
#[command(name = "flexfly", version, about = "Time-domain flight simulation of a flexible forward-swept-wing aircraft (body-freedom flutter, aeroelastic divergence)")]
struct Cli {
    /// Override a scenario value before validation, e.g. --set aircraft.wing_position=0.33 (repeatable)
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE", global = true)]
    set: Vec<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone, Default)]
struct RerunArgs {
    /// Start a Rerun viewer and stream to it
    #[arg(long)]
    spawn: bool,
    /// Stream to a running Rerun viewer [default: rerun+http://127.0.0.1:9876/proxy]
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = viz::DEFAULT_URL)]
    connect: Option<String>,
    /// Save the recording to an .rrd file
    #[arg(long, value_name = "FILE.rrd")]
    save: Option<PathBuf>,
    /// Write the recording to stdout (pipe into `rerun -`)
    #[arg(long)]
    stdout: bool,
}

impl RerunArgs {
    fn sink(&self) -> Option<RerunSink> {
        if self.spawn {
            Some(RerunSink::Spawn)
        } else if let Some(url) = &self.connect {
            Some(RerunSink::Connect(url.clone()))
        } else if let Some(p) = &self.save {
            Some(RerunSink::Save(p.clone()))
        } else if self.stdout {
            Some(RerunSink::Stdout)
        } else {
            None
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Eigenvalues, damping and mode shapes at one speed
    Modes {
        scenario: PathBuf,
        /// V / V_DC (overrides the scenario's speed)
        #[arg(long, conflicts_with = "speed")]
        speed_ratio: Option<f64>,
        /// V [ft/s | m/s] (overrides the scenario's speed)
        #[arg(long)]
        speed: Option<f64>,
        #[arg(long)]
        json: bool,
        /// Animate this mode's eigenvector on the 3-D aircraft in Rerun (pitch | bending)
        #[arg(long, value_name = "MODE", num_args = 0..=1, default_missing_value = "pitch")]
        animate: Option<String>,
        /// Deformation exaggeration for the 3-D aircraft
        #[arg(long, default_value_t = viz::DEFAULT_EXAGGERATION)]
        exaggerate: f64,
        #[command(flatten)]
        rerun: RerunArgs,
    },
    /// Flutter and divergence speeds, static margin, and which instability is critical
    Stability {
        scenario: PathBuf,
        /// Lowest V/V_DC searched
        #[arg(long, default_value_t = 0.02)]
        from: f64,
        /// Highest V/V_DC searched
        #[arg(long, default_value_t = 3.0)]
        to: f64,
        /// Sweep intervals before bisection
        #[arg(long, default_value_t = 600)]
        steps: usize,
        #[arg(long)]
        json: bool,
    },
    /// Root locus over V/V_DC with mode labels and the uncoupled modes
    Locus {
        scenario: PathBuf,
        #[arg(long, default_value_t = 0.1)]
        from: f64,
        #[arg(long, default_value_t = 1.5)]
        to: f64,
        #[arg(long, default_value_t = 140)]
        steps: usize,
        /// Write the locus as CSV
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        rerun: RerunArgs,
    },
    /// Check the eigenvalues against modes identified (ERA) from a simulated free response
    Validate {
        scenario: PathBuf,
        /// Relative tolerance on each root
        #[arg(long, default_value_t = 1e-3)]
        tolerance: f64,
        /// Identification window after the gusts [s]
        #[arg(long, default_value_t = 2.0)]
        window: f64,
        /// Also bracket the flutter speed from time-domain runs alone
        #[arg(long)]
        flutter_search: bool,
        #[arg(long)]
        json: bool,
    },
    /// Integrate a perturbed flight in time (initial disturbance and gusts)
    Simulate {
        scenario: PathBuf,
        /// Write the time histories as CSV
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// CSV columns after t_s, comma-separated [default: all]: plunge, pitch, tip_deflection,
        /// plunge_rate, pitch_rate, tip_rate, alpha, load_factor, gust
        #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
        channels: Vec<String>,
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
    },
}

fn load(path: &PathBuf, set: &[String]) -> Result<Scenario, Error> {
    Ok(scenario::load(path, set)?)
}

fn print_json(v: &serde_json::Value) -> anyhow::Result<()> {
    println!("{}", serde_json::to_string_pretty(v)?);
    Ok(())
}

fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Modes { scenario, speed_ratio, speed, json, animate, exaggerate, rerun } => {
            let sc = load(&scenario, &cli.set)?;
            let model = flexfly::model::Model::from_scenario(&sc);
            let v = speed.or(speed_ratio.map(|r| r * model.v_dc)).unwrap_or_else(|| model.speed_of(&sc.flight));
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Usage(format!("--speed/--speed-ratio: expected a positive speed, found {v}")).into());
            }
            let res = report::modes(&model, v / model.v_dc)?;
            if let Some(sink) = rerun.sink() {
                viz::record_modes(&sink, &sc, &model, &res, animate.as_deref(), exaggerate)?;
            }
            if json {
                print_json(&res.to_json(&model, sc.units))?;
            } else {
                print!("{}", res.to_text(&model, sc.units));
            }
        }
        Command::Stability { scenario, from, to, steps, json } => {
            let sc = load(&scenario, &cli.set)?;
            if !(from > 0.0 && to > from) {
                return Err(Error::Usage(format!("--from/--to: expected 0 < from < to, found {from} .. {to}")).into());
            }
            let model = flexfly::model::Model::from_scenario(&sc);
            let st = stability::analyze(&model, &SearchOptions { from_ratio: from, to_ratio: to, steps, ..SearchOptions::default() })?;
            if json {
                print_json(&report::stability_json(&st, sc.units))?;
            } else {
                print!("{}", report::stability_text(&st, sc.units));
            }
        }
        Command::Locus { scenario, from, to, steps, csv, json, rerun } => {
            let sc = load(&scenario, &cli.set)?;
            if !(from > 0.0 && to > from && steps >= 1) {
                return Err(Error::Usage(format!("--from/--to/--steps: expected 0 < from < to and steps >= 1, found {from} .. {to}, {steps}")).into());
            }
            let model = flexfly::model::Model::from_scenario(&sc);
            let pts = report::locus(&model, from, to, steps)?;
            if let Some(path) = &csv {
                report::locus_csv(&pts, path)?;
            }
            if let Some(sink) = rerun.sink() {
                viz::record_locus(&sink, &sc, &pts)?;
            }
            if json {
                print_json(&report::locus_json(&pts, &model))?;
            } else {
                print!("{}", report::locus_text(&pts));
            }
        }
        Command::Validate { scenario, tolerance, window, flutter_search, json } => {
            let sc = load(&scenario, &cli.set)?;
            if !(tolerance > 0.0 && window > 0.0) {
                return Err(Error::Usage(format!("--tolerance/--window: expected positive numbers, found {tolerance}, {window}")).into());
            }
            let opts = flexfly::validate::ValidateOptions { tolerance, window_s: window, ..Default::default() };
            let v = flexfly::validate::validate(&sc, &opts)?;
            let fs = if flutter_search { Some(flexfly::validate::flutter_search(&sc, 0.1, 2.0, 38, 1e-4, &opts)?) } else { None };
            if json {
                let mut j = serde_json::to_value(&v)?;
                if let Some(f) = &fs {
                    j["flutter_search"] = serde_json::to_value(f)?;
                }
                print_json(&j)?;
            } else {
                print!("{}", report::validation_text(&v, fs.as_ref()));
            }
            let fs_ok = fs.as_ref().is_none_or(|f| f.rel_difference.is_none_or(|d| d <= 1e-3) && f.time_domain.is_some() == f.eigen.is_some());
            if !(v.pass && fs_ok) {
                return Ok(ExitCode::from(1));
            }
        }
        Command::Simulate { scenario, csv, channels, json, exaggerate, quiet, rerun } => {
            let sc = load(&scenario, &cli.set)?;
            let channels = channels
                .iter()
                .map(|n| {
                    flexfly::simulate::Channel::from_name(n.trim()).ok_or_else(|| {
                        let names: Vec<&str> = flexfly::simulate::CHANNELS.iter().map(|c| c.name()).collect();
                        Error::Usage(format!("--channels: expected channel names among {}, found `{n}`", names.join(", ")))
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            let prepared = flexfly::simulate::prepare(&sc)?;
            // Open every sink before any work, so a bad path or an absent viewer fails first.
            let mut csv_obs = csv.as_ref().map(|p| report::CsvObserver::create(p, sc.units, (!channels.is_empty()).then_some(channels.as_slice()))).transpose()?;
            let mut rr = rerun.sink().map(|s| viz::SimRecorder::new(&s, &sc, &prepared, exaggerate)).transpose()?;
            let bar = (!quiet && !json && std::io::IsTerminal::is_terminal(&std::io::stderr())).then(|| {
                let b = indicatif::ProgressBar::new(1000);
                b.set_style(indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent}% simulated, eta {eta}").unwrap());
                b
            });
            let mut progress = |f: f64| {
                if let Some(b) = &bar {
                    b.set_position((f * 1000.0) as u64);
                }
            };
            let result = {
                let mut obs: Vec<&mut dyn flexfly::simulate::Observer> = Vec::new();
                if let Some(c) = csv_obs.as_mut() {
                    obs.push(c);
                }
                if let Some(r) = rr.as_mut() {
                    obs.push(r);
                }
                let x0 = flexfly::simulate::initial_state(&sc.initial, sc.aircraft.semi_span_len);
                flexfly::simulate::run_from(&sc, &prepared, x0, &mut obs, &mut progress)
            };
            if let Some(b) = bar {
                b.finish_and_clear();
            }
            // Whatever happened, complete the outputs that already hold data.
            let rr_done = rr.map(|r| r.finish(result.as_ref().ok())).transpose();
            let report = result?;
            if let Some(c) = csv_obs {
                c.finish()?;
            }
            rr_done?;
            if json {
                print_json(&report::sim_json(&report))?;
            } else {
                print!("{}", report::sim_text(&report));
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            let usage = matches!(e.downcast_ref::<Error>(), Some(Error::Scenario(_) | Error::Usage(_)));
            ExitCode::from(if usage { 2 } else { 1 })
        }
    }
}
