//! The `flexfly` command line: parses arguments and dispatches to the library.

mod cli;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use flexfly::error::Error;
use flexfly::report;
use flexfly::scenario;
use flexfly::stability::SearchOptions;
use flexfly::viz;

use cli::common::{
    BadChoice, BadInput, MAX_STEPS, MAX_SWEEP_POINTS, Progress, RerunArgs, SweepOutputs, bad,
    check_number, check_plot, check_range, emit_json, load, out, print_json,
};

#[derive(Parser)]
#[command(
    name = "flexfly",
    version,
    about = "Time-domain flight simulation of a flexible forward-swept-wing aircraft (body-freedom flutter, aeroelastic divergence)"
)]
struct Cli {
    /// Override a scenario value before validation, e.g. --set aircraft.wing_position=0.33 (repeatable)
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE", global = true)]
    set: Vec<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Eigenvalues, damping and mode shapes at one speed
    Modes(cli::modes::Args),
    /// Flutter and divergence speeds, static margin, and which instability is critical
    Stability(cli::stability::Args),
    /// The paper aircraft's flutter and divergence under quasi-steady, unsteady (lag states) and
    /// p-k (Theodorsen) aerodynamics, side by side
    Compare(cli::compare::Args),
    /// Root locus over V/V_DC with mode labels and the uncoupled modes
    Locus(cli::locus::Args),
    /// Check the eigenvalues against modes identified (ERA) from a simulated free response
    Validate(cli::validate::Args),
    /// Modes from a time history in a CSV file (any source): ERA on a free decay, NExT-ERA on a
    /// turbulence response, order by a stabilization diagram
    Identify(cli::identify::Args),
    /// A simulated subcritical flight-test programme: free decays (ERA) or turbulence responses
    /// (NExT-ERA) with sensor noise at each speed, damping against speed, and the flutter speed
    /// predicted from them
    FlightTest(cli::flight_test::Args),
    /// The tuned discrete gust (CS-25.341(a)): 1-cosine gusts of U_ds(H) over the gradient
    /// range, each output's worst peak and the gradient that gives it, in parallel
    GustLoads(cli::gust_loads::Args),
    /// Continuous turbulence in the frequency domain: exact transfer functions from the gust to
    /// every output, output PSDs, A-bar (RMS per unit RMS gust) and N0
    Turbulence {
        scenario: PathBuf,
        /// dryden or von-karman
        #[arg(long, default_value = "von-karman")]
        spectrum: String,
        /// RMS gust velocity sigma_w [ft/s | m/s]
        #[arg(long, default_value_t = 1.0)]
        sigma: f64,
        /// Flight profile alleviation factor F_g of the design turbulence intensity, 0 < Fg <= 1
        /// (U_sigma = U_sigma,ref(altitude) Fg, CS-25.341(b)(3) at V_C)
        #[arg(long, default_value_t = 1.0)]
        fg: f64,
        /// The design turbulence intensity U_sigma [ft/s | m/s TAS] instead of CS-25.341(b)(3)'s
        /// (e.g. half of it at V_D)
        #[arg(long, value_name = "U")]
        u_sigma: Option<f64>,
        /// Scale length L [ft | m] (default: 1750 ft, 533.4 m for Dryden, MIL-F-8785C; 2500 ft,
        /// 762 m for von Karman, FAR 25 Appendix G: the defaults of scenario gusts)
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
        #[arg(short, long)]
        quiet: bool,
        #[arg(long)]
        json: bool,
    },
    /// Stability over a swept scenario key (1-D), or a map over two keys (2-D), in parallel
    Sweep {
        scenario: PathBuf,
        /// The swept key, any numeric scenario value, e.g. aircraft.wing_position
        #[arg(long, value_name = "SECTION.KEY")]
        param: String,
        /// First value of --param
        #[arg(long, allow_negative_numbers = true)]
        from: f64,
        /// Last value of --param
        #[arg(long, allow_negative_numbers = true)]
        to: f64,
        /// Number of values from --from to --to, both included
        #[arg(long, default_value_t = 21)]
        steps: usize,
        /// A second swept key: a 2-D map (the second key varies fastest)
        #[arg(long, value_name = "SECTION.KEY", requires_all = ["from2", "to2"])]
        param2: Option<String>,
        #[arg(long, allow_negative_numbers = true, requires = "param2")]
        from2: Option<f64>,
        #[arg(long, allow_negative_numbers = true, requires = "param2")]
        to2: Option<f64>,
        #[arg(long, default_value_t = 21, requires = "param2")]
        steps2: usize,
        /// Lowest V/V_DC searched at each point
        #[arg(long, default_value_t = 0.02)]
        speed_from: f64,
        /// Highest V/V_DC searched at each point
        #[arg(long, default_value_t = 3.0)]
        speed_to: f64,
        /// Speed-sweep intervals before bisection at each point
        #[arg(long, default_value_t = 600)]
        speed_steps: usize,
        /// Compute only the K-th of N slices (prints its JSON; join the slices with `merge`)
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        #[command(flatten)]
        outputs: SweepOutputs,
        #[arg(long)]
        json: bool,
        /// No progress bar
        #[arg(long, short)]
        quiet: bool,
    },
    /// Join the JSON of `sweep --shard K/N` runs into the unsharded sweep's JSON
    Merge {
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        outputs: SweepOutputs,
    },
    /// Write the scenario's paper aircraft as a model file (Roger form), to run as `[model] file`
    ExportModel {
        scenario: PathBuf,
        /// The model file to write (TOML)
        #[arg(long, value_name = "FILE.toml")]
        out: PathBuf,
        /// Put the matrices in this NumPy .npz beside the TOML instead of inline
        #[arg(long, value_name = "FILE.npz")]
        npz: Option<PathBuf>,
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
    },
}

fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    // `--stdout` (or `--csv -`) carries that output only: the text goes to stderr.
    match &cli.command {
        Command::Simulate { rerun, csv, .. } => rerun.claim_stdout(csv.as_deref())?,
        Command::Sweep { outputs, .. } | Command::Merge { outputs, .. } => outputs.claim_stdout(),
        _ => {}
    }
    match cli.command {
        Command::GustLoads(a) => return cli::gust_loads::run(a, &cli.set),
        Command::FlightTest(a) => return cli::flight_test::run(a, &cli.set),
        Command::Identify(a) => return cli::identify::run(a, &cli.set),
        Command::Validate(a) => return cli::validate::run(a, &cli.set),
        Command::Locus(a) => return cli::locus::run(a, &cli.set),
        Command::Compare(a) => return cli::compare::run(a, &cli.set),
        Command::Stability(a) => return cli::stability::run(a, &cli.set),
        Command::Modes(a) => return cli::modes::run(a, &cli.set),
        Command::Sweep {
            scenario,
            param,
            from,
            to,
            steps,
            param2,
            from2,
            to2,
            steps2,
            speed_from,
            speed_to,
            speed_steps,
            shard,
            outputs,
            json,
            quiet,
        } => {
            check_range(
                "--speed-from/--speed-to/--speed-steps",
                speed_from,
                speed_to,
                speed_steps,
            )?;
            if speed_steps < 2 {
                return Err(bad(format!(
                    "--speed-steps: expected at least 2 grid intervals, found {speed_steps}"
                )));
            }
            let points = steps
                .checked_mul(if param2.is_some() { steps2 } else { 1 })
                .filter(|&p| p <= MAX_SWEEP_POINTS && steps <= MAX_STEPS && steps2 <= MAX_STEPS);
            if points.is_none() {
                return Err(bad(format!(
                    "--steps/--steps2: expected at most {MAX_STEPS} per axis and {MAX_SWEEP_POINTS} points in all, found {steps} x {}",
                    if param2.is_some() { steps2 } else { 1 }
                )));
            }
            outputs.check()?;
            let template = scenario::Template::load(&scenario, &cli.set)?;
            let file_model = template.instantiate(&[])?.model_file().is_some();
            outputs.check_model(file_model, param2.is_some())?;
            let spec = flexfly::sweep::SweepSpec {
                axis: flexfly::sweep::Axis {
                    key: param,
                    from,
                    to,
                    steps,
                },
                axis2: param2.map(|key| flexfly::sweep::Axis {
                    key,
                    from: from2.unwrap_or(0.0),
                    to: to2.unwrap_or(0.0),
                    steps: steps2,
                }),
                search: SearchOptions {
                    from_ratio: speed_from,
                    to_ratio: speed_to,
                    steps: speed_steps,
                    ..SearchOptions::default()
                },
            };
            let shard = cli::common::shard(shard.as_deref())?;
            let bar = Progress::new(shard.range(spec.len()).len() as u64, quiet, "points");
            let tick = || bar.tick();
            let result = flexfly::sweep::run_any(&template, &spec, shard, &tick)?;
            bar.finish();
            outputs.write(&result)?;
            let as_json = json || outputs.out.is_some() || shard != flexfly::sweep::Shard::WHOLE;
            let (doc, text, failed, total) = match &result {
                flexfly::sweep::Sweep::Paper(r) => (
                    report::sweep::to_json(r),
                    report::sweep::to_text(r),
                    r.points.iter().filter(|p| p.result.is_err()).count(),
                    r.points.len(),
                ),
                flexfly::sweep::Sweep::File(r) => (
                    report::sweep::to_json(r),
                    report::sweep::to_text(r),
                    r.points.iter().filter(|p| p.result.is_err()).count(),
                    r.points.len(),
                ),
            };
            if as_json {
                emit_json(&doc, outputs.out.as_ref())?;
            } else {
                out(&text)?;
            }
            if failed > 0 {
                eprintln!("error: {failed} of {total} points failed (see their `error` entries)");
                return Ok(ExitCode::from(1));
            }
        }
        Command::Turbulence {
            scenario,
            spectrum,
            sigma,
            fg,
            u_sigma,
            scale,
            frequencies,
            monte_carlo,
            seed,
            duration,
            settle,
            shard,
            quiet,
            json,
        } => {
            use flexfly::analysis::turbulence::{self, Spectrum};
            let spectrum = match spectrum.as_str() {
                "dryden" => Spectrum::Dryden,
                "von-karman" => Spectrum::VonKarman,
                other => {
                    return Err(bad(format!(
                        "--spectrum: expected dryden or von-karman, found `{}`",
                        other.chars().take(40).collect::<String>()
                    )));
                }
            };
            check_number("--sigma", sigma, 1e-9, 1e4)?;
            if !(100..=1_000_000).contains(&frequencies) {
                return Err(bad(format!(
                    "--frequencies: expected 100 ..= 1000000, found {frequencies}"
                )));
            }
            let sc = load(&scenario, &cli.set)?;
            let scale = scale.unwrap_or_else(|| {
                flexfly::scenario::default_scale_length(
                    sc.units,
                    matches!(spectrum, Spectrum::Dryden),
                )
            });
            check_number("--scale", scale, 1e-3, 1e6)?;
            let (mm, v) = flexfly::sim::general::matrix_model_of(&sc);
            check_number("--fg", fg, 1e-6, 1.0)?;
            let design = match u_sigma {
                Some(u) => {
                    check_number("--u-sigma", u, 1e-9, 1e4)?;
                    turbulence::DesignIntensity {
                        u_sigma: u,
                        source: "--u-sigma".into(),
                    }
                }
                None => turbulence::DesignIntensity::cs25(sc.flight.altitude, fg, sc.units),
            };
            let shard = match monte_carlo {
                Some(runs) => {
                    if !(2..=1_000_000).contains(&runs) {
                        return Err(bad(format!(
                            "--monte-carlo: expected 2 ..= 1000000 runs, found {runs}"
                        )));
                    }
                    check_number("--duration", duration, 1e-3, 1e6)?;
                    check_number("--settle", settle, 0.0, 1e6)?;
                    cli::common::shard(shard.as_deref())?
                }
                None => flexfly::sweep::Shard::WHOLE,
            };
            flexfly::sim::general::require_stable(
                &sc,
                &mm,
                v,
                if monte_carlo.is_some() {
                    "continuous turbulence (Monte Carlo statistics)"
                } else {
                    "continuous turbulence (PSD loads)"
                },
            )?;
            let r = turbulence::analyze(
                &mm,
                sc.flight.density,
                v,
                spectrum,
                sigma,
                scale,
                frequencies,
            )?
            .with_design(design);
            if let Some(runs) = monte_carlo {
                use flexfly::sim::monte_carlo;
                let opts = monte_carlo::Options {
                    filter: spectrum.filter(),
                    sigma,
                    scale_length: scale,
                    runs,
                    seed,
                    duration_s: duration,
                    settle_s: settle,
                    shard,
                };
                let bar = Progress::new(shard.range(runs).len() as u64, quiet, "runs");
                let tick = || bar.tick();
                let mc = monte_carlo::run(&sc, &mm, v, &opts, &tick)?;
                bar.finish();
                let filt = turbulence::analyze_filter(
                    &mm,
                    sc.flight.density,
                    v,
                    spectrum,
                    sigma,
                    scale,
                    frequencies,
                )?;
                let doc = report::monte_carlo_json(&sc.name, &r, &filt, &mc, &opts);
                if json || shard != flexfly::sweep::Shard::WHOLE {
                    print_json(&doc)?;
                } else {
                    out(&report::monte_carlo_text(&doc))?;
                }
                return Ok(ExitCode::SUCCESS);
            }
            if json {
                print_json(&serde_json::to_value(&r)?)?;
            } else {
                out(&report::turbulence_text(&sc.name, sc.units, &r))?;
            }
        }
        Command::Merge { files, outputs } => {
            outputs.check()?;
            let mut docs = Vec::new();
            for f in &files {
                let name = f.display().to_string();
                let text = std::fs::read_to_string(f)
                    .map_err(|e| bad(format!("{name}: cannot read: {e}")))?;
                let v: serde_json::Value = serde_json::from_str(&text)
                    .map_err(|e| bad(format!("{name}: expected sweep JSON: {e}")))?;
                docs.push((name, v));
            }
            if docs.iter().any(|(_, v)| !v["monte_carlo"].is_null()) {
                let doc = report::merge_monte_carlo(&docs)?;
                // The file first: a bad --out fails before anything is printed.
                if outputs.out.is_some() {
                    emit_json(&doc, outputs.out.as_ref())?;
                }
                out(&report::monte_carlo_text(&doc))?;
                return Ok(ExitCode::SUCCESS);
            }
            let merged = report::sweep::merge(&docs)?;
            let file_model = report::sweep::is_file_sweep(&merged);
            outputs.check_model(file_model, !merged["axis2"].is_null())?;
            if outputs.csv.is_some() || outputs.plot.is_some() {
                let result = if file_model {
                    flexfly::sweep::Sweep::File(report::sweep::from_json(&merged)?)
                } else {
                    flexfly::sweep::Sweep::Paper(report::sweep::from_json(&merged)?)
                };
                outputs.write(&result)?;
            }
            emit_json(&merged, outputs.out.as_ref())?;
        }
        Command::ExportModel { scenario, out, npz } => {
            let sc = load(&scenario, &cli.set)?;
            let mm = match sc.model_file() {
                // The paper aircraft with unsteady aerodynamics: already built from [aircraft].
                Some(m) if m.source.as_os_str().is_empty() => m.as_ref().clone(),
                Some(_) => {
                    return Err(bad(format!(
                        "{}: export-model writes the paper aircraft; this scenario already names a model file",
                        scenario.display()
                    )));
                }
                None => flexfly::model::paper::to_matrix_model(
                    &flexfly::model::Model::from_scenario(&sc),
                    sc.units,
                    &sc.name,
                ),
            };
            // The .npz as the TOML names it: relative to the model file when beside it.
            let rel = npz.as_ref().map(|p| {
                if p.parent() == out.parent() {
                    p.file_name()
                        .map(|f| f.to_string_lossy().into_owned())
                        .unwrap_or_default()
                } else {
                    std::path::absolute(p)
                        .map(|a| a.display().to_string())
                        .unwrap_or_else(|_| p.display().to_string())
                }
            });
            let io = |p: &PathBuf, e: std::io::Error| Error::Io {
                context: format!("cannot write {}", p.display()),
                source: e,
            };
            // Both files complete as temporaries first, then moved into place back to back, the
            // .npz first: a failure leaves neither, and the TOML never names a half-written .npz.
            let npz_tmp = npz
                .as_ref()
                .map(|p| report::temp_beside(p, ".npz.tmp"))
                .transpose()?;
            let text = flexfly::model::matrices::to_toml(
                &mm,
                npz_tmp
                    .as_ref()
                    .zip(rel.as_deref())
                    .map(|(t, r)| (t.path(), r)),
            )
            .map_err(|e| io(npz.as_ref().unwrap_or(&out), e))?;
            let mut toml_tmp = report::temp_beside(&out, ".toml.tmp")?;
            use std::io::Write as _;
            toml_tmp
                .write_all(text.as_bytes())
                .and_then(|_| toml_tmp.as_file().sync_all())
                .map_err(|e| io(&out, e))?;
            if let (Some(t), Some(p)) = (npz_tmp, &npz) {
                t.persist(p).map_err(|e| io(p, e.error))?;
            }
            toml_tmp.persist(&out).map_err(|e| io(&out, e.error))?;
            eprintln!(
                "{}: the paper aircraft at rho = {} written to {}{}",
                sc.name,
                sc.flight.density,
                out.display(),
                npz.as_ref()
                    .map_or(String::new(), |p| format!(" (matrices in {})", p.display()))
            );
        }
        Command::Simulate {
            scenario,
            csv,
            channels,
            plot,
            json,
            exaggerate,
            quiet,
            rerun,
        } => {
            check_number("--exaggerate", exaggerate, 0.0, 1e6)?;
            check_plot(plot.as_deref())?;
            let sc = load(&scenario, &cli.set)?;
            if sc.model_file().is_some() {
                let p = flexfly::sim::general::prepare(&sc)?;
                let selected = p.channels_named(&channels)?;
                // Open every sink before any work, so a bad path or an absent viewer fails first.
                let mut csv_w = csv
                    .as_ref()
                    .map(|path| {
                        flexfly::sim::general::CsvWriter::create(
                            path,
                            &p,
                            (!selected.is_empty()).then_some(selected.as_slice()),
                        )
                    })
                    .transpose()?;
                let mut rr = rerun
                    .sink()
                    .map(|s| viz::FileRecorder::new(&s, &sc, &p, exaggerate))
                    .transpose()?;
                let mut plot_obs = plot.as_ref().map(|_| {
                    flexfly::plot::FilePlotObserver::new(
                        (sc.simulation.duration_s * sc.simulation.output_rate_hz) as usize,
                    )
                });
                let bar = Progress::simulated(quiet || json);
                let mut progress = |f: f64| bar.at(f);
                let result = {
                    let mut obs: Vec<&mut dyn flexfly::sim::general::Observer> = Vec::new();
                    if let Some(c) = csv_w.as_mut() {
                        obs.push(c);
                    }
                    if let Some(r) = rr.as_mut() {
                        obs.push(r);
                    }
                    if let Some(o) = plot_obs.as_mut() {
                        obs.push(o);
                    }
                    flexfly::sim::general::run_measured(&sc, &p, &mut obs, &mut progress)
                };
                bar.finish();
                let rr_done = rr.map(|r| r.finish(result.as_ref().ok())).transpose();
                let report = result?;
                // A failed recording fails the command: the CSV is then not moved into place.
                rr_done?;
                if let Some(c) = csv_w {
                    c.finish()?;
                }
                if let (Some(path), Some(o)) = (&plot, plot_obs) {
                    o.finish(&report, &p, path)?;
                }
                if json {
                    print_json(&report::sim_json(&report))?;
                } else {
                    out(&report::sim_text(&report))?;
                }
                return Ok(ExitCode::SUCCESS);
            }
            let channels = flexfly::simulate::Channel::all_named(&channels)?;
            let prepared = flexfly::simulate::prepare(&sc)?;
            // Open every sink before any work, so a bad path or an absent viewer fails first.
            let mut csv_obs = csv
                .as_ref()
                .map(|p| {
                    report::CsvObserver::create(
                        p,
                        sc.units,
                        (!channels.is_empty()).then_some(channels.as_slice()),
                    )
                })
                .transpose()?;
            let mut rr = rerun
                .sink()
                .map(|s| viz::SimRecorder::new(&s, &sc, &prepared, exaggerate))
                .transpose()?;
            let mut plot_obs = plot.as_ref().map(|_| {
                flexfly::plot::PlotObserver::new(
                    (sc.simulation.duration_s * sc.simulation.output_rate_hz) as usize,
                )
            });
            let bar = Progress::simulated(quiet || json);
            let mut progress = |f: f64| bar.at(f);
            let result = {
                let mut obs: Vec<&mut dyn flexfly::simulate::Observer> = Vec::new();
                if let Some(c) = csv_obs.as_mut() {
                    obs.push(c);
                }
                if let Some(r) = rr.as_mut() {
                    obs.push(r);
                }
                if let Some(p) = plot_obs.as_mut() {
                    obs.push(p);
                }
                flexfly::simulate::run_measured(&sc, &prepared, &mut obs, &mut progress)
            };
            bar.finish();
            // Whatever happened, complete the outputs that already hold data.
            let rr_done = rr.map(|r| r.finish(result.as_ref().ok())).transpose();
            let report = result?;
            // A failed recording fails the command: the CSV is then not moved into place.
            rr_done?;
            if let Some(c) = csv_obs {
                c.finish()?;
            }
            if let (Some(p), Some(o)) = (&plot, plot_obs) {
                o.finish(&report, sc.units, p)?;
            }
            if json {
                print_json(&report::sim_json(&report))?;
            } else {
                out(&report::sim_text(&report))?;
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// A parse error: an enum-valued flag's value that is none of its values as
/// `error: FLAG: expected A or B, found `X`` (exit 2); any other as clap reports it (`--help`
/// and `--version` exit 0, the rest 2).
fn parse_error(e: clap::Error) -> ExitCode {
    use clap::error::{ContextKind, ContextValue};
    use std::error::Error as _;
    if let Some(choice) = e.source().and_then(|s| s.downcast_ref::<BadChoice>()) {
        let flag = match e.get(ContextKind::InvalidArg) {
            Some(ContextValue::String(arg)) => arg.split(' ').next().unwrap_or_default(),
            _ => "",
        };
        eprintln!("error: {flag}: {choice}");
        return ExitCode::from(2);
    }
    e.exit()
}

/// Bad input (exit 2): a scenario error, a request the library refuses.
fn is_bad_input(e: &anyhow::Error) -> bool {
    e.downcast_ref::<BadInput>().is_some()
        || matches!(
            e.downcast_ref::<Error>(),
            Some(
                Error::Scenario(_)
                    | Error::Usage(_)
                    | Error::InvalidParameter { .. }
                    | Error::Unsupported { .. }
                    | Error::NoReferenceSpeed { .. }
                    | Error::InvalidAxis { .. }
                    | Error::SameAxisKey { .. }
                    | Error::NoSuchColumn { .. }
                    | Error::FigureFormat { .. }
                    | Error::Unstable { .. }
            )
        )
}

/// SIGINT/SIGTERM: remove the temporary outputs (targets stay as they were) and exit 128 + signal.
fn install_signal_cleanup() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    if let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) {
        std::thread::spawn(move || {
            if let Some(sig) = signals.forever().next() {
                report::remove_temporaries();
                eprintln!(
                    "flexfly: interrupted (signal {sig}); temporary outputs removed, existing files unchanged"
                );
                std::process::exit(128 + sig);
            }
        });
    }
}

fn main() -> ExitCode {
    install_signal_cleanup();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return parse_error(e),
    };
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            // A closed pipe on a `-` output: the reader is gone, nothing to say.
            if let Some(Error::Io { source, .. }) = e.downcast_ref::<Error>()
                && source.kind() == std::io::ErrorKind::BrokenPipe
            {
                return ExitCode::SUCCESS;
            }
            // The library's errors name its parameters by their flags.
            let mut msg = match e.downcast_ref::<Error>() {
                Some(lib) => cli::common::describe(lib),
                None => e.to_string(),
            };
            // The chain, each cause once (an error whose message already quotes its source would
            // otherwise print it twice).
            for cause in e.chain().skip(1) {
                let c = cause.to_string();
                if !msg.contains(&c) {
                    msg = format!("{msg}: {c}");
                }
            }
            eprintln!("error: {msg}");
            ExitCode::from(if is_bad_input(&e) { 2 } else { 1 })
        }
    }
}
