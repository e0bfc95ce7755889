//! `flexfly locus`: the root locus over V/V_DC with mode labels and the uncoupled modes.

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::model::matrices::MatrixModel;
use flexfly::report;
use flexfly::scenario::Scenario;
use flexfly::stability::SearchOptions;
use flexfly::viz;

use super::common::{self, RerunArgs, out, print_json};

#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML; `--set` overrides its values)
    scenario: PathBuf,
    /// Lowest speed of the locus, a ratio of the reference speed (V_DC for the paper aircraft)
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest speed of the locus, a ratio of the reference speed
    #[arg(long, default_value_t = 1.5)]
    to: f64,
    /// Number of speeds from --from to --to, both included (>= 2)
    #[arg(long, default_value_t = 141)]
    steps: usize,
    /// Write the locus as CSV
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Draw the root locus (the paper's Figs. 3, 5, 9) as PNG or SVG
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    rerun: RerunArgs,
}

/// Speed intervals of the stability search whose crossings a model file's figure marks.
const FIGURE_STABILITY_STEPS: usize = 600;

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(args.csv.as_deref())?;
    let sc = common::load(&args.scenario, set)?;
    let intervals = common::speed_grid("--from/--to/--steps", args.from, args.to, args.steps)?;
    common::check_plot(args.plot.as_deref())?;
    match sc.model_file() {
        Some(m) => run_file(&args, &sc, m, intervals)?,
        None => run_paper(&args, &sc, intervals)?,
    }
    Ok(ExitCode::SUCCESS)
}

/// The paper aircraft's locus.
fn run_paper(args: &Args, sc: &Scenario, intervals: usize) -> anyhow::Result<()> {
    let (from, to) = (args.from, args.to);
    let model = sc.paper_model();
    let pts = report::locus(&model, from, to, intervals)?;
    if let Some(path) = &args.csv {
        report::locus_csv(&pts, path)?;
    }
    if let Some(p) = &args.plot {
        let search = SearchOptions {
            from_ratio: from,
            to_ratio: to,
            ..SearchOptions::default()
        };
        let st = flexfly::sweep::analyze(sc, &search, false)?;
        let title = format!("{}: root locus, V/V_DC = {from} .. {to}", sc.name);
        flexfly::plot::locus(&pts, Some(&st), &title, p)?;
    }
    if let Some(sink) = args.rerun.sink() {
        viz::record_locus(&sink, sc, &pts)?;
    }
    if args.json {
        print_json(&report::locus_json(&pts, &model))
    } else if let Some(p) = &args.csv {
        // The CSV holds the locus; the terminal gets a line, not thousands of rows.
        out(&format!(
            "{}: {} speeds from {from} to {to} V/V_DC written to {}\n",
            sc.name,
            pts.len(),
            p.display()
        ))
    } else {
        out(&report::locus_text(&pts))
    }
}

/// A model file's locus, over speeds (ratios of its reference speed when it has one).
fn run_file(args: &Args, sc: &Scenario, m: &MatrixModel, intervals: usize) -> anyhow::Result<()> {
    let (v0, v1) = common::speed_range(m, args.from, args.to);
    let density = sc.flight.density;
    let pts = flexfly::analysis::general::locus(m, density, v0, v1, intervals)?;
    if let Some(path) = &args.csv {
        report::general::locus_csv(m, &pts, path)?;
    }
    if let Some(path) = &args.plot {
        let st = flexfly::analysis::general::stability(m, density, v0, v1, FIGURE_STABILITY_STEPS)?;
        let title = format!(
            "{}: root locus, V = {v0:.4} .. {v1:.4} {}",
            sc.name,
            m.units.speed()
        );
        flexfly::plot::locus_general(&pts, Some(&st), &title, path)?;
    }
    if let Some(sink) = args.rerun.sink() {
        viz::record_locus_general(&sink, sc, m, &pts)?;
    }
    if args.json {
        print_json(&report::general::locus_json(m, &pts))
    } else if let Some(p) = &args.csv {
        out(&format!(
            "{}: {} speeds from {v0} to {v1} written to {}\n",
            sc.name,
            pts.len(),
            p.display()
        ))
    } else {
        out(&report::general::locus_text(m, &pts))
    }
}
