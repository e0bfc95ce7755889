//! What the commands share: the Rerun and sweep output flags, scenario loading, flag checks,
//! the one writer of results (stdout or stderr) and its JSON helpers, progress bars, and the
//! flag names the library's parameters go by in messages.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use flexfly::error::Error;
use flexfly::io::{range_text, short_number};
use flexfly::report;
use flexfly::scenario::{self, Scenario};
use flexfly::shard::Shard;
use flexfly::sweep::SweepResult;
use flexfly::viz::{self, RerunSink};

/// Bad command-line input the library never sees: a flag out of range, flags that conflict
/// (exit code 2, like the library's bad-request errors).
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// A [`BadInput`] error with `message`.
pub fn bad(message: impl Into<String>) -> anyhow::Error {
    BadInput(message.into()).into()
}

/// A value of an enum-valued flag that names none of its values: `expected` lists them
/// (`era or next-era`), `found` is the value as given (at most 40 characters).
#[derive(Debug)]
pub struct BadChoice {
    pub expected: String,
    pub found: String,
}

impl std::fmt::Display for BadChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "expected {}, found `{}`", self.expected, self.found)
    }
}

impl std::error::Error for BadChoice {}

/// The value parser of an enum-valued flag: its [`clap::ValueEnum`] spellings, exactly; any
/// other value is a [`BadChoice`], which `main` reports as `FLAG: expected A or B, found `X``.
pub fn choice<T: clap::ValueEnum>(text: &str) -> Result<T, BadChoice> {
    T::from_str(text, false).map_err(|_| BadChoice {
        expected: T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value())
            .map(|p| p.get_name().to_string())
            .collect::<Vec<_>>()
            .join(" or "),
        found: text.chars().take(40).collect(),
    })
}

/// The flag that sets each parameter the library names in its errors (`Error::named`).
pub fn flag(parameter: &str) -> String {
    match parameter {
        "axis" => "--param",
        "axis2" => "--param2",
        "from" => "--from",
        "to" => "--to",
        "steps" => "--steps",
        "from2" => "--from2",
        "to2" => "--to2",
        "steps2" => "--steps2",
        "shard" => "--shard",
        "time" => "--time",
        "columns" => "--columns",
        "window" => "--window",
        "decimate" => "--decimate",
        "segments" => "--segments",
        "channels" => "--channels",
        "animate" => "--animate",
        "figure" => "--plot",
        "flutter_search" => "--flutter-search",
        "fg" => "--fg",
        "start_s" => "--start",
        "speeds" => "--speeds",
        "duration_s" => "--duration",
        "turbulence" => "--turbulence",
        "noise" => "--noise",
        "search" => "--speed-from/--speed-to/--speed-steps",
        "speed_grid" => "--from/--to/--steps",
        "tolerance" => "--tolerance",
        "window_s" => "--window",
        "margin" => "--margin",
        "speed_steps" => "--speed-steps",
        "points" => "--steps/--steps2",
        "spectrum" => "--spectrum",
        "sigma" => "--sigma",
        "scale" => "--scale",
        "u_sigma" => "--u-sigma",
        "frequencies" => "--frequencies",
        "monte_carlo" => "--monte-carlo",
        "settle_s" => "--settle",
        "max_order" => "--max-order",
        other => other,
    }
    .to_string()
}

/// A library error as the user reads it: its parameters named by their flags, and where the
/// fix is another command, that command.
pub fn describe(e: &Error) -> String {
    match e {
        Error::Scenario(s) => describe_scenario(s),
        Error::Unstable { .. } => format!(
            "{e}; fly below the instability (`flexfly stability` gives its speed), or watch the \
             growth with `flexfly simulate`"
        ),
        _ => e.named(&flag),
    }
}

/// A scenario error in the CLI's words: an override is the user's `--set`, not the file's.
pub fn describe_scenario(e: &flexfly::ScenarioError) -> String {
    match e {
        flexfly::ScenarioError::Override {
            file,
            spec,
            expected,
        } => format!(
            "--set {spec}: expected {expected} (scenario {})",
            file.display()
        ),
        _ => e.to_string(),
    }
}

#[derive(clap::Args, Clone, Default)]
pub struct RerunArgs {
    /// Start a Rerun viewer and stream to it
    #[arg(long)]
    pub spawn: bool,
    /// Stream to a running Rerun viewer [default: rerun+http://127.0.0.1:9876/proxy]
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = viz::DEFAULT_URL)]
    pub connect: Option<String>,
    /// Save the recording to an .rrd file
    #[arg(long, value_name = "FILE.rrd")]
    pub save: Option<PathBuf>,
    /// Write the recording to stdout (pipe into `rerun -`)
    #[arg(long)]
    pub stdout: bool,
}

impl RerunArgs {
    pub fn sink(&self) -> Option<RerunSink> {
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

    /// Gives stdout to the recording (`--stdout`) or to the CSV (`--csv -`), never to both;
    /// the text then goes to stderr. Before anything else a command does.
    pub fn claim_stdout(&self, csv: Option<&Path>) -> anyhow::Result<()> {
        let recording = self.sink() == Some(RerunSink::Stdout);
        let csv = csv.is_some_and(flexfly::io::is_stdout);
        if recording && csv {
            return Err(bad(
                "--stdout and --csv -: only one output can go to stdout",
            ));
        }
        text_to_stderr(recording || csv);
        Ok(())
    }
}

/// Where a sweep (`sweep`, or the joined shards of `merge`) goes besides the terminal.
#[derive(clap::Args, Clone, Default)]
pub struct SweepOutputs {
    /// Write the JSON to this file instead of stdout
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Write one CSV row per point
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Draw the sweep (1-D: speeds, frequency and static margin; 2-D: map) as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    pub plot: Option<PathBuf>,
    /// --plot against the static margin instead of the swept key (the paper's Fig. 8)
    #[arg(long)]
    pub plot_static_margin: bool,
}

impl SweepOutputs {
    /// Gives stdout to the CSV when it is `-` (the text then goes to stderr).
    pub fn claim_stdout(&self) {
        text_to_stderr(self.csv.as_deref().is_some_and(flexfly::io::is_stdout));
    }

    /// Refuses a bad figure name before any work.
    pub fn check(&self) -> Result<(), Error> {
        self.plot
            .as_deref()
            .map_or(Ok(()), flexfly::plot::check_path)
    }

    /// Writes the CSV and the figure, if asked for.
    pub fn write(&self, result: &SweepResult) -> Result<(), Error> {
        if let Some(p) = &self.csv {
            report::sweep::write_csv(result, p)?;
        }
        if let Some(p) = &self.plot {
            flexfly::plot::sweep(result, self.plot_static_margin, p)?;
        }
        Ok(())
    }

    /// Refuses, before any work, what this sweep's model cannot give.
    pub fn check_model(&self, paper: bool, two_d: bool) -> anyhow::Result<()> {
        if !paper && two_d && self.plot.is_some() {
            return Err(bad(
                "--plot of a model file's sweep draws 1-D sweeps only so far; use --csv for a 2-D \
                 map",
            ));
        }
        if !paper && self.plot_static_margin {
            return Err(bad(
                "--plot-static-margin: the static margin is the paper aircraft's closed form; a \
                 model file's points carry none",
            ));
        }
        Ok(())
    }
}

/// The scenario at `path` with the `--set` overrides, its warnings shown on stderr.
pub fn load(path: &Path, set: &[String]) -> Result<Scenario, Error> {
    let sc = scenario::load(path, set)?;
    for w in &sc.warnings {
        eprintln!("warning: {w}");
    }
    Ok(sc)
}

/// The paper aircraft of a scenario (quasi-steady, or built unsteady from [aircraft]); None for
/// a model file of the user's.
/// Refuses a scenario with a closed control loop for `what`, an analysis of the paper
/// aircraft's own equations that has no control input (p-k, the theories of `compare`).
pub fn refuse_loop(sc: &Scenario, what: &str) -> anyhow::Result<()> {
    if sc.plant.control.is_some() {
        return Err(bad(format!(
            "{}: {what} analyses the paper aircraft without a control loop; the scenario closes one ([control]): add --open-loop to analyse the open loop",
            sc.source.display()
        )));
    }
    Ok(())
}

pub fn paper_model(sc: &Scenario) -> Option<flexfly::model::Model> {
    sc.is_paper().then(|| sc.paper_model())
}

/// Most grid intervals of `stability`, `locus`, `compare` (the library's most per sweep axis).
pub const MAX_STEPS: usize = flexfly::sweep::MAX_AXIS_STEPS;

/// A finite number for flag `flag` within `lo ..= hi`.
pub fn check_number(flag: &str, x: f64, lo: f64, hi: f64) -> anyhow::Result<()> {
    if !(x.is_finite() && x >= lo && x <= hi) {
        return Err(bad(format!(
            "{flag}: expected {}, found {}",
            range_text(lo, hi),
            short_number(x)
        )));
    }
    Ok(())
}

/// Refuses a --plot name that is neither .png nor .svg, before any work.
pub fn check_plot(plot: Option<&Path>) -> Result<(), Error> {
    plot.map_or(Ok(()), flexfly::plot::check_path)
}

/// The shard of `--shard K/N`, the whole run without it.
pub fn shard(text: Option<&str>) -> Result<Shard, Error> {
    Ok(text.map(Shard::parse).transpose()?.unwrap_or(Shard::WHOLE))
}

/// Speeds from --from/--to: ratios of the model's reference speed, or speeds when it has none.
pub fn speed_range(m: &dyn flexfly::model::Aeroelastic, from: f64, to: f64) -> (f64, f64) {
    match m.reference_speed() {
        Some(r) => (from * r, to * r),
        None => (from, to),
    }
}

/// Where results go: stdout, or stderr when stdout carries a Rerun recording (`--stdout`) or a
/// CSV (`--csv -`).
static TEXT_TO_STDERR: AtomicBool = AtomicBool::new(false);

fn text_to_stderr(yes: bool) {
    TEXT_TO_STDERR.store(yes, Ordering::Relaxed);
}

/// Writes results to stdout (one writer for every command): a closed pipe (`| head`) ends the
/// program quietly with exit 0, as ripgrep does; any other write error (e.g. `> /dev/full`) is
/// an error with context (exit 1), never a panic.
pub fn out(text: &str) -> anyhow::Result<()> {
    use std::io::Write as _;
    let res = if TEXT_TO_STDERR.load(Ordering::Relaxed) {
        let mut e = std::io::stderr().lock();
        e.write_all(text.as_bytes()).and_then(|_| e.flush())
    } else {
        let mut o = std::io::stdout().lock();
        o.write_all(text.as_bytes()).and_then(|_| o.flush())
    };
    match res {
        Ok(()) => Ok(()),
        // What the command finished stands (its held outputs move into place).
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            let code = match flexfly::io::commit_outputs() {
                Ok(()) => 0,
                Err(e) => {
                    eprintln!("error: {e}");
                    1
                }
            };
            std::process::exit(code)
        }
        Err(e) => Err(Error::Io {
            context: "cannot write to stdout".into(),
            source: e,
        }
        .into()),
    }
}

pub fn print_json(v: &serde_json::Value) -> anyhow::Result<()> {
    out(&format!("{}\n", serde_json::to_string_pretty(v)?))
}

/// JSON to `out` (written atomically) or stdout.
pub fn emit_json(v: &serde_json::Value, out: Option<&PathBuf>) -> anyhow::Result<()> {
    match out {
        Some(p) => Ok(flexfly::io::write_atomic(p, |w| {
            writeln!(w, "{}", serde_json::to_string_pretty(v)?)
        })?),
        None => print_json(v),
    }
}

/// A count progress bar (`total` `what`), on a terminal only.
pub struct Progress(Option<indicatif::ProgressBar>);

impl Progress {
    pub fn new(total: u64, quiet: bool, what: &str) -> Self {
        Progress(terminal(quiet).then(|| {
            let b = indicatif::ProgressBar::new(total);
            let style =
                format!("{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {what}, eta {{eta}}");
            b.set_style(indicatif::ProgressStyle::with_template(&style).unwrap());
            b
        }))
    }

    /// The simulated-time bar (0 ..= 1000 of the run).
    pub fn simulated(quiet: bool) -> Self {
        Progress(terminal(quiet).then(|| {
            let b = indicatif::ProgressBar::new(1000);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {percent}% simulated, eta {eta}",
                )
                .unwrap(),
            );
            b
        }))
    }

    /// One more done.
    pub fn tick(&self) {
        if let Some(b) = &self.0 {
            b.inc(1);
        }
    }

    /// The fraction `f` of the run simulated.
    pub fn at(&self, f: f64) {
        if let Some(b) = &self.0 {
            b.set_position((f * 1000.0) as u64);
        }
    }

    pub fn finish(self) {
        if let Some(b) = self.0 {
            b.finish_and_clear();
        }
    }
}

fn terminal(quiet: bool) -> bool {
    !quiet && std::io::IsTerminal::is_terminal(&std::io::stderr())
}
