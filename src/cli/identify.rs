//! `flexfly identify`: modes from a time history in a CSV file (any source): ERA on a free
//! decay, NExT-ERA on a turbulence response, order by a stabilization diagram.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use flexfly::analysis::general::Root;
use flexfly::ident::modal;
use flexfly::report;
use flexfly::viz;

use super::common::{self, RerunArgs, out, print_json};

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Method {
    /// ERA on a free decay or impulse response
    Era,
    /// ERA on the correlation functions of an output-only (turbulence-excited) response
    NextEra,
}

impl From<Method> for modal::Method {
    fn from(m: Method) -> Self {
        match m {
            Method::Era => modal::Method::Era,
            Method::NextEra => modal::Method::NextEra,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The record: a CSV file with a time column and one column per signal
    data: PathBuf,
    /// Channel columns (default: every column but the time)
    #[arg(long, value_delimiter = ',')]
    columns: Option<Vec<String>>,
    /// The time column [s] (default `t_s`, else the first column)
    #[arg(long)]
    time: Option<String>,
    /// era (free decay, impulse) or next-era (output-only, turbulence-excited)
    #[arg(long, default_value = "era", value_parser = common::choice::<Method>)]
    method: Method,
    /// Highest model order of the stabilization diagram (even, 4 ..= 200)
    #[arg(long, default_value_t = 20)]
    max_order: usize,
    /// Samples (era, default 4000) or correlation lags (next-era, default 1000) in the window
    #[arg(long)]
    window: Option<usize>,
    /// Average each K samples into one first (oversampled data: the Hankel matrix then spans
    /// a period of the slow modes; modes above 1 / (4 K dt) Hz alias). Default: samples /
    /// 2000 for era, / 20000 for next-era, 1 ..= 10
    #[arg(long)]
    decimate: Option<usize>,
    /// Identify again on K consecutive segments of the record and give each mode's
    /// standard deviation over them (the estimate's statistical scatter)
    #[arg(long, value_name = "K", default_value_t = 0)]
    segments: usize,
    /// Pair the identified modes with this scenario's eigenvalues at its speed
    #[arg(long, value_name = "SCENARIO")]
    against: Option<PathBuf>,
    /// Draw the stabilization diagram (PNG or SVG)
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    plot: Option<PathBuf>,
    /// Print JSON instead of the table
    #[arg(long)]
    json: bool,
    /// Record the stabilization diagram and the modes to Rerun
    #[command(flatten)]
    rerun: RerunArgs,
}

pub fn run(args: Args, set: &[String]) -> anyhow::Result<ExitCode> {
    args.rerun.claim_stdout(None)?;
    let opts = modal::Options {
        method: args.method.into(),
        max_order: args.max_order,
        window: args.window,
        decimate: args.decimate,
    };
    opts.check(args.segments)?;
    common::check_plot(args.plot.as_deref())?;
    let rec =
        flexfly::ident::data::read_csv(&args.data, args.time.as_deref(), args.columns.as_deref())?;
    let id = modal::identify_segments(&rec, &opts, args.segments, &flexfly::cancel::Cancel::new())?;
    let eig = args
        .against
        .as_deref()
        .map(|path| eigenvalues(path, set))
        .transpose()?;
    let data = &args.data;
    if let Some(path) = &args.plot {
        let name = data.file_name().map_or_else(
            || data.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        flexfly::plot::stabilization(&id, &name, path)?;
    }
    let text = report::identify_text(&data.display().to_string(), &id, eig.as_deref());
    if let Some(sink) = args.rerun.sink() {
        viz::record_identification(&sink, &data.display().to_string(), &id, &text)?;
    }
    if args.json {
        print_json(&report::identify_json(&id, eig.as_deref())?)?;
    } else {
        out(&text)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The eigenvalues of the scenario at `path` at its speed, labelled.
fn eigenvalues(path: &Path, set: &[String]) -> anyhow::Result<Vec<Root>> {
    let sc = common::load(path, set)?;
    let (mm, v) = flexfly::simulate::matrix_model_of(&sc);
    let mm = mm.as_ref();
    Ok(flexfly::analysis::general::labelled_roots(
        mm,
        sc.flight.density,
        v,
    )?)
}
