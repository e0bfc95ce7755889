//! `flexfly locus`: the root locus over speed with mode labels (and the paper aircraft's
//! uncoupled modes).

use std::path::PathBuf;
use std::process::ExitCode;

use flexfly::report;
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

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(args.csv.as_deref())?;
    let sc = common::load(&args.scenario, set)?;
    let intervals = flexfly::sweep::speed_grid(args.from, args.to, args.steps)?;
    common::check_plot(args.plot.as_deref())?;
    let m = sc.model();
    let (v0, v1) = common::speed_range(m.as_ref(), args.from, args.to);
    let density = sc.flight.density;
    let mut pts = flexfly::analysis::general::locus(m.as_ref(), density, v0, v1, intervals)?;
    if sc.is_paper() {
        let paper = sc.paper_model();
        for p in &mut pts {
            p.uncoupled = flexfly::analysis::general::paper_uncoupled(&paper, p.speed);
        }
    }
    if let Some(path) = &args.csv {
        report::general::locus_csv(m.as_ref(), &pts, path)?;
    }
    if let Some(path) = &args.plot {
        let search = SearchOptions {
            from_ratio: args.from,
            to_ratio: args.to,
            ..SearchOptions::default()
        };
        let st = flexfly::sweep::analyze_model(
            &sc,
            &m,
            &search,
            false,
            &flexfly::cancel::Cancel::new(),
        )?;
        // The name without the scenario's own speed ("0.90 V_DC"): the figure spans a range.
        let name = flexfly::plot::style::range_title(&sc.name, &[]);
        let title = match m.reference_speed {
            Some(_) => format!(
                "{name}: root locus, V/{} = {} .. {}",
                m.reference_symbol, args.from, args.to
            ),
            None => format!("{name}: root locus, V = {v0} .. {v1} {}", m.units.speed()),
        };
        flexfly::plot::locus_general(&pts, Some(&st), &title, m.units.speed(), path)?;
    }
    if let Some(sink) = args.rerun.sink() {
        viz::record_locus_general(&sink, &sc, m.as_ref(), &pts)?;
    }
    if args.json {
        print_json(&report::general::locus_json(m.as_ref(), &pts))
    } else if let Some(p) = &args.csv {
        // The CSV holds the locus; the terminal gets a line, not thousands of rows.
        out(&format!(
            "{}: {} speeds from {} written to {}\n",
            sc.name,
            pts.len(),
            match m.reference_speed {
                Some(_) => format!("{} to {} {}", args.from, args.to, m.reference_symbol),
                None => format!("{v0} to {v1} {}", m.units.speed()),
            },
            p.display()
        ))
    } else {
        out(&report::general::locus_text(m.as_ref(), &pts))
    }?;
    Ok(ExitCode::SUCCESS)
}
