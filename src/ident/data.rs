//! Time histories from CSV files flexfly did not make: a time column and named channels,
//! uniformly sampled, checked once into a [`Record`].

use std::path::Path;

use crate::error::Error;

/// Uniform samples of named channels.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub names: Vec<String>,
    /// Sample interval [s].
    pub dt: f64,
    /// Time of the first sample [s].
    pub t0: f64,
    /// rows[k][channel]
    pub rows: Vec<Vec<f64>>,
}

/// Fewest samples an identification can use.
pub const MIN_SAMPLES: usize = 50;
/// Time stamps may sit off the uniform grid t0 + k dt by this much relative to t (printed
/// decimals), at most [`MAX_JITTER_DT`] dt, plus 1e-3 dt.
pub const MAX_JITTER: f64 = 1e-9;
/// The most the printed-decimals allowance of [`MAX_JITTER`] may reach, in sampling intervals:
/// a gap of one sample is always found, however large the time stamps (Unix epoch seconds).
pub const MAX_JITTER_DT: f64 = 0.1;
/// Most channels an identification takes: the Hankel matrix has about 10 rows per channel,
/// NExT p^2 correlations per lag.
pub const MAX_CHANNELS: usize = 64;
/// The sampling intervals a record may have [s]: 1 ns to a day.
pub const DT_RANGE_S: (f64, f64) = (1e-9, 86_400.0);

fn bad(path: &Path, what: impl std::fmt::Display) -> Error {
    Error::BadData {
        file: path.to_path_buf(),
        what: what.to_string(),
    }
}

/// At most 60 characters of a column name or field, for messages.
fn clip(s: &str) -> String {
    s.chars().take(60).collect()
}

/// Reads `path`: a header row of names, then numbers. `time`: the time column's name (default
/// `t_s`, else the first column); `columns`: the channels (default every other column).
pub fn read_csv(
    path: &Path,
    time: Option<&str>,
    columns: Option<&[String]>,
) -> Result<Record, Error> {
    let (mut rdr, header) = open(path)?;
    let (t_idx, idx) = select(path, &header, time, columns)?;
    let (t, rows) = read_rows(path, &mut rdr, &header, t_idx, &idx)?;
    if rows.len() < MIN_SAMPLES {
        return Err(bad(
            path,
            format!(
                "expected at least {MIN_SAMPLES} samples, found {}",
                rows.len()
            ),
        ));
    }
    let dt = csv_step(path, &t)?;
    Ok(Record {
        names: idx.iter().map(|&i| header[i].clone()).collect(),
        dt,
        t0: t[0],
        rows,
    })
}

/// The reader past the header row, and the header (a time column and at least one channel).
fn open(path: &Path) -> Result<(csv::Reader<std::fs::File>, Vec<String>), Error> {
    let meta = std::fs::metadata(path).map_err(|e| bad(path, format!("cannot read: {e}")))?;
    if !meta.is_file() {
        return Err(bad(path, "not a regular file"));
    }
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| bad(path, format!("cannot read: {e}")))?;
    let header: Vec<String> = rdr
        .headers()
        .map_err(|e| bad(path, format!("header row: {e}")))?
        .iter()
        .map(String::from)
        .collect();
    if header.len() < 2 {
        return Err(bad(
            path,
            format!(
                "expected a header with a time column and at least one channel, found {} column(s)",
                header.len()
            ),
        ));
    }
    Ok((rdr, header))
}

/// The time column's index and the channels' indices in the header.
fn select(
    path: &Path,
    header: &[String],
    time: Option<&str>,
    columns: Option<&[String]>,
) -> Result<(usize, Vec<usize>), Error> {
    let missing = |parameter: &'static str, name: &str| Error::NoSuchColumn {
        file: path.to_path_buf(),
        parameter,
        column: clip(name),
        columns: header.iter().map(|h| clip(h)).collect(),
    };
    let t_idx = match time {
        Some(name) => header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| missing("time", name))?,
        None => header.iter().position(|h| h == "t_s").unwrap_or(0),
    };
    let idx: Vec<usize> = match columns {
        Some(cols) => cols
            .iter()
            .map(|c| {
                header
                    .iter()
                    .position(|h| h == c)
                    .ok_or_else(|| missing("columns", c))
            })
            .collect::<Result<_, _>>()?,
        None => (0..header.len()).filter(|&i| i != t_idx).collect(),
    };
    if idx.is_empty() {
        return Err(bad(path, "no channel columns"));
    }
    if idx.len() > MAX_CHANNELS {
        return Err(Error::InvalidParameter {
            parameter: "columns",
            expected: format!("at most {MAX_CHANNELS} channels (choose them by name)"),
            found: format!("{} channel columns in {}", idx.len(), path.display()),
        });
    }
    // A column twice (or the time as a channel) is one signal counted twice: a rank-deficient
    // Hankel matrix, whose extra poles are spurious.
    for (k, &i) in idx.iter().enumerate() {
        if i == t_idx || idx[..k].contains(&i) {
            return Err(Error::InvalidParameter {
                parameter: "columns",
                expected: "distinct channel columns other than the time".into(),
                found: format!(
                    "`{}`{} in {}",
                    clip(&header[i]),
                    if i == t_idx {
                        ", the time column"
                    } else {
                        " twice"
                    },
                    path.display()
                ),
            });
        }
    }
    Ok((t_idx, idx))
}

/// Times (strictly increasing) and the chosen channels of every row, each a finite number.
fn read_rows(
    path: &Path,
    rdr: &mut csv::Reader<std::fs::File>,
    header: &[String],
    t_idx: usize,
    idx: &[usize],
) -> Result<(Vec<f64>, Vec<Vec<f64>>), Error> {
    let mut t = Vec::new();
    let mut rows = Vec::new();
    for (line, rec) in rdr.records().enumerate() {
        let row = line + 2;
        let rec = rec.map_err(|e| bad(path, format!("row {row}: {e}")))?;
        let num = |i: usize| field(path, &rec, header, row, i);
        let tk = num(t_idx)?;
        if let Some(&prev) = t.last()
            && tk <= prev
        {
            return Err(bad(
                path,
                format!("row {row}: time {tk} does not increase (previous {prev})"),
            ));
        }
        t.push(tk);
        rows.push(
            idx.iter()
                .map(|&i| num(i))
                .collect::<Result<Vec<f64>, Error>>()?,
        );
    }
    Ok((t, rows))
}

/// Column `i` of row `row` as a finite number.
fn field(
    path: &Path,
    rec: &csv::StringRecord,
    header: &[String],
    row: usize,
    i: usize,
) -> Result<f64, Error> {
    let text = rec.get(i).ok_or_else(|| {
        bad(
            path,
            format!("row {row}: missing column `{}`", clip(&header[i])),
        )
    })?;
    let v: f64 = text.parse().map_err(|_| {
        bad(
            path,
            format!(
                "row {row}, column `{}`: expected a number, found `{}`",
                clip(&header[i]),
                clip(text)
            ),
        )
    })?;
    if !v.is_finite() {
        return Err(bad(
            path,
            format!(
                "row {row}, column `{}`: expected a finite number, found {v}",
                clip(&header[i])
            ),
        ));
    }
    Ok(v)
}

/// Why times are not a uniform grid ([`uniform_step`]).
#[derive(Debug, Clone, Copy, PartialEq)]
enum StepError {
    /// Sample `k` (time `t`) is off the grid t0 + k dt, at `want`, of the median step `dt`.
    OffGrid {
        k: usize,
        t: f64,
        want: f64,
        dt: f64,
    },
    /// The step `dt` [s] is outside [`DT_RANGE_S`].
    Implausible { dt: f64 },
}

/// The sampling interval: the median step, every time checked against the uniform grid
/// t0 + k dt itself (so there is no drift either). Large time stamps (Unix epoch seconds) hold
/// their steps to a few ulps of t, so the median step can sit off dt by more than the grid
/// allows over the record: then the mean step (t_last - t0) / (n - 1) is tried too. Either way a
/// gap of one sample is found, as the allowance is at most [`MAX_JITTER_DT`] dt.
fn uniform_step(t: &[f64]) -> Result<f64, StepError> {
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let dt = match off_grid(t, median) {
        None => median,
        Some((k, want)) => {
            let mean = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
            if off_grid(t, mean).is_some() {
                return Err(StepError::OffGrid {
                    k,
                    t: t[k],
                    want,
                    dt: median,
                });
            }
            mean
        }
    };
    let (lo, hi) = DT_RANGE_S;
    if !(lo..=hi).contains(&dt) {
        return Err(StepError::Implausible { dt });
    }
    Ok(dt)
}

/// [`uniform_step`] of a CSV file's times (row k + 2 holds sample k).
fn csv_step(path: &Path, t: &[f64]) -> Result<f64, Error> {
    let (lo, hi) = DT_RANGE_S;
    uniform_step(t).map_err(|e| match e {
        StepError::OffGrid { k, t, want, dt } => bad(
            path,
            format!(
                "row {}: t = {t} is off the uniform grid t0 + k dt = {want} (dt = {dt}): a gap or uneven sampling; resample first",
                k + 2
            ),
        ),
        StepError::Implausible { dt } => bad(
            path,
            format!(
                "the sampling interval dt = {dt:e} s is implausible: expected {lo:e} ..= {hi:e} s (are the times in seconds?)"
            ),
        ),
    })
}

/// The times of [`Record::from_samples`]: a sampling interval and the first time [s], or the
/// time of every sample (strictly increasing and uniform, checked as a CSV file's are).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Times<'a> {
    Interval { dt: f64, t0: f64 },
    Stamps(&'a [f64]),
}

impl Record {
    /// A record from samples in memory, with the checks of [`read_csv`]: `rows[k][channel]`
    /// of the channels `names` (distinct, at most [`MAX_CHANNELS`]), at least [`MIN_SAMPLES`]
    /// rows of finite numbers, at `times`. Errors name the parameter at fault: `data` (the
    /// samples), `names`, `dt` or `time`.
    pub fn from_samples(
        names: Vec<String>,
        rows: Vec<Vec<f64>>,
        times: Times<'_>,
    ) -> Result<Record, Error> {
        let invalid =
            |parameter: &'static str, expected: &str, found: String| Error::InvalidParameter {
                parameter,
                expected: expected.to_string(),
                found,
            };
        check_samples(&names, &rows)?;
        let (dt, t0) = match times {
            Times::Interval { dt, t0 } => (dt, t0),
            Times::Stamps(t) => (stamps_step(t, rows.len())?, t[0]),
        };
        let (lo, hi) = DT_RANGE_S;
        if !(dt.is_finite() && (lo..=hi).contains(&dt) && t0.is_finite()) {
            return Err(invalid(
                "dt",
                &format!("a sampling interval from {lo:e} to {hi:e} s (are the times in seconds?)"),
                format!("dt = {dt:e} s, t0 = {t0}"),
            ));
        }
        Ok(Record {
            names,
            dt,
            t0,
            rows,
        })
    }
}

/// The samples of [`Record::from_samples`]: enough rows, each of every channel, all finite;
/// distinct names, not too many.
fn check_samples(names: &[String], rows: &[Vec<f64>]) -> Result<(), Error> {
    let invalid =
        |parameter: &'static str, expected: String, found: String| Error::InvalidParameter {
            parameter,
            expected,
            found,
        };
    if names.is_empty() || names.len() > MAX_CHANNELS {
        return Err(invalid(
            "data",
            format!("1 ..= {MAX_CHANNELS} channels"),
            format!("{} channels", names.len()),
        ));
    }
    if let Some(k) = (0..names.len()).find(|&k| names[..k].contains(&names[k])) {
        return Err(invalid(
            "names",
            "distinct channel names".into(),
            format!("`{}` twice", clip(&names[k])),
        ));
    }
    if rows.len() < MIN_SAMPLES {
        return Err(invalid(
            "data",
            format!("at least {MIN_SAMPLES} samples"),
            rows.len().to_string(),
        ));
    }
    for (k, row) in rows.iter().enumerate() {
        if row.len() != names.len() {
            return Err(invalid(
                "data",
                format!("{} values per sample", names.len()),
                format!("{} at sample {k}", row.len()),
            ));
        }
        if let Some(c) = row.iter().position(|v| !v.is_finite()) {
            return Err(invalid(
                "data",
                "finite numbers".into(),
                format!("{} at sample {k} of `{}`", row[c], clip(&names[c])),
            ));
        }
    }
    Ok(())
}

/// The sampling interval of `n` samples' times `t` (strictly increasing, uniform; parameter
/// `time`).
fn stamps_step(t: &[f64], n: usize) -> Result<f64, Error> {
    let invalid = |expected: &str, found: String| Error::InvalidParameter {
        parameter: "time",
        expected: expected.to_string(),
        found,
    };
    if t.len() != n {
        return Err(invalid(
            "one time per sample",
            format!("{} times for {n} samples", t.len()),
        ));
    }
    if let Some(k) = t.iter().position(|v| !v.is_finite()) {
        return Err(invalid("finite times [s]", format!("time[{k}] = {}", t[k])));
    }
    if let Some(k) = (1..n).find(|&k| t[k] <= t[k - 1]) {
        return Err(invalid(
            "strictly increasing times",
            format!("time[{k}] = {} after time[{}] = {}", t[k], k - 1, t[k - 1]),
        ));
    }
    let (lo, hi) = DT_RANGE_S;
    uniform_step(t).map_err(|e| match e {
        StepError::OffGrid { k, t, want, dt } => invalid(
            "uniformly sampled times (a gap or uneven sampling: resample first)",
            format!("time[{k}] = {t}, off the grid t0 + k dt = {want} (dt = {dt})"),
        ),
        StepError::Implausible { dt } => invalid(
            &format!("a sampling interval from {lo:e} to {hi:e} s (are the times in seconds?)"),
            format!("dt = {dt:e} s"),
        ),
    })
}

/// The first sample off the grid t0 + k dt (its index and grid time), if any.
fn off_grid(t: &[f64], dt: f64) -> Option<(usize, f64)> {
    t.iter().enumerate().find_map(|(k, &tk)| {
        let want = t[0] + k as f64 * dt;
        let allowed = (MAX_JITTER * tk.abs().max(dt)).min(MAX_JITTER_DT * dt) + 1e-3 * dt;
        ((tk - want).abs() > allowed).then_some((k, want))
    })
}
