//! `flexfly modes`: eigenvalues, damping and mode shapes at one speed.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use flexfly::analysis::general::{Root, RootKind};
use flexfly::model::matrices::MatrixModel;
use flexfly::report;
use flexfly::scenario::{MAX_SPEED_RATIO, Scenario};
use flexfly::viz;

use super::common::{self, RerunArgs, bad, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// V / V_ref (V_DC for the paper aircraft, the model's reference speed for a model file;
    /// overrides the scenario's speed)
    #[arg(long, conflicts_with = "speed")]
    speed_ratio: Option<f64>,
    /// V [ft/s | m/s] (overrides the scenario's speed)
    #[arg(long)]
    speed: Option<f64>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
    /// Animate this mode's eigenvector on the 3-D aircraft in Rerun: a mode label of the
    /// model (`flexfly modes SCENARIO` lists them; pitch or bending for the paper aircraft)
    #[arg(long, value_name = "MODE", num_args = 0..=1, default_missing_value = "pitch")]
    animate: Option<String>,
    /// Draw a mode shape (phasors and one cycle, the paper's Fig. 4) as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Mode drawn by --plot: a mode label of the model (pitch or bending for the paper
    /// aircraft) [default: the least damped]
    #[arg(long, value_name = "MODE")]
    mode: Option<String>,
    /// Deformation exaggeration for the 3-D aircraft
    #[arg(long, default_value_t = viz::DEFAULT_EXAGGERATION)]
    exaggerate: f64,
    #[command(flatten)]
    rerun: RerunArgs,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(None)?;
    common::check_number("--exaggerate", args.exaggerate, 0.0, 1e6)?;
    if let Some(r) = args.speed_ratio {
        common::check_number("--speed-ratio", r, f64::MIN_POSITIVE, MAX_SPEED_RATIO)?;
    }
    if let Some(v) = args.speed {
        common::check_number("--speed", v, f64::MIN_POSITIVE, f64::MAX)?;
    }
    let sc = common::load(&args.scenario, set)?;
    common::check_plot(args.plot.as_deref())?;
    let m = sc.model();
    run_model(&args, &sc, &m)
}

/// A positive speed from --speed/--speed-ratio.
fn check_speed(v: f64) -> anyhow::Result<()> {
    if !(v.is_finite() && v > 0.0) {
        return Err(bad(format!(
            "--speed/--speed-ratio: expected a positive speed, found {v}"
        )));
    }
    Ok(())
}

/// The speed of the modes: --speed, --speed-ratio of the reference speed, or the scenario's.
fn file_speed(args: &Args, sc: &Scenario, m: &MatrixModel) -> anyhow::Result<f64> {
    let v = match (args.speed, args.speed_ratio, m.reference_speed) {
        (Some(v), _, _) => v,
        (None, Some(r), Some(vr)) => r * vr,
        (None, Some(_), None) => {
            return Err(bad(
                "--speed-ratio: the model file has no reference_speed; give --speed",
            ));
        }
        (None, None, _) => flexfly::simulate::speed_of(m, sc.flight.speed),
    };
    check_speed(v)?;
    if let Some(r) = m.reference_speed.filter(|r| v / r > MAX_SPEED_RATIO) {
        return Err(bad(format!(
            "--speed: expected at most {MAX_SPEED_RATIO} {} = {:.1} {}, found {}",
            m.reference_symbol,
            MAX_SPEED_RATIO * r,
            m.units.speed(),
            flexfly::io::short_number(v)
        )));
    }
    Ok(v)
}

/// The oscillatory roots of a model file at one speed, by label.
struct Roots {
    roots: Vec<Root>,
    labels: Vec<String>,
    /// The least damped oscillatory mode's label: what --animate without a name and --plot
    /// without --mode show.
    least_damped: Option<String>,
}

impl Roots {
    fn new(roots: Vec<Root>) -> Self {
        let labels = viz::oscillatory_labels(&roots);
        let least_damped = roots
            .iter()
            .filter(|r| r.kind == RootKind::Mode && r.lambda.im > 0.0)
            .max_by(|a, b| a.lambda.re.total_cmp(&b.lambda.re))
            .map(|r| r.label.clone());
        Roots {
            roots,
            labels,
            least_damped,
        }
    }

    /// `name` if it labels an oscillatory root, else an error of `flag`.
    fn pick(&self, flag: &str, name: &str) -> anyhow::Result<String> {
        if self.labels.iter().any(|l| l == name) {
            Ok(name.to_string())
        } else {
            Err(bad(format!(
                "{flag}: expected the label of an oscillatory root ({}), found `{name}`",
                self.labels.join(", ")
            )))
        }
    }

    /// The mode --animate names (`pitch`, its default, is the least damped mode when no root
    /// has that label).
    fn animated(&self, animate: Option<&str>) -> anyhow::Result<Option<String>> {
        Ok(match animate {
            Some("pitch") if !self.labels.iter().any(|l| l == "pitch") => self.least_damped.clone(),
            Some(a) => Some(self.pick("--animate", a)?),
            None => None,
        })
    }
}

/// The modes of the scenario's model (the paper aircraft's with its uncoupled modes).
fn run_model(args: &Args, sc: &Scenario, m: &MatrixModel) -> anyhow::Result<ExitCode> {
    let v = file_speed(args, sc, m)?;
    let density = sc.flight.density;
    let roots = Roots::new(flexfly::analysis::general::labelled_roots(m, density, v)?);
    let uncoupled = if sc.is_paper() {
        flexfly::analysis::general::paper_uncoupled(&sc.paper_model(), v)
    } else {
        Vec::new()
    };
    let animate = roots.animated(args.animate.as_deref())?;
    let text = report::general::modes_text(m, v, &roots.roots, &uncoupled);
    if let Some(path) = &args.plot {
        plot_file_mode(&roots, args.mode.as_deref(), m, v, path)?;
    }
    if let Some(sink) = args.rerun.sink() {
        viz::record_modes_general(
            &sink,
            sc,
            m,
            &roots.roots,
            &text,
            animate.as_deref(),
            args.exaggerate,
        )?;
    }
    if args.json {
        print_json(&report::general::modes_json(
            m,
            v,
            density,
            &roots.roots,
            &uncoupled,
        ))?;
    } else {
        out(&text)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Draws the mode --mode names (default: the least damped) of a model file at speed `v`.
fn plot_file_mode(
    roots: &Roots,
    mode: Option<&str>,
    m: &MatrixModel,
    v: f64,
    path: &Path,
) -> anyhow::Result<()> {
    let label = match mode {
        Some(name) => roots.pick("--mode", name)?,
        None => roots
            .least_damped
            .clone()
            .ok_or_else(|| bad("--plot: no oscillatory root at this speed"))?,
    };
    let root = roots
        .roots
        .iter()
        .filter(|r| r.label == label && r.lambda.im > 0.0)
        .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
        .ok_or_else(|| bad(format!("--mode: no `{label}` root")))?;
    let ratio = m.reference_speed.map_or(String::new(), |r| {
        format!(" ({:.4} {})", v / r, m.reference_symbol)
    });
    let title = format!(
        "{label} mode at V = {v:.4} {}{ratio}: s = {} 1/s",
        m.units.speed(),
        flexfly::plot::style::complex(root.lambda, 4, 3)
    );
    flexfly::plot::mode_shape_general(&m.dofs, root, &title, path)?;
    Ok(())
}
