//! Modes from a [`Record`]: ERA on free decays, NExT-ERA (correlation functions) on responses to
//! unmeasured turbulence, model order chosen by a stabilization diagram.
//!
//! ERA keeps the poles of the highest order stable over the last orders ([`chain_modes`]);
//! NExT-ERA, whose poles jitter with the order by their statistical scatter, clusters the poles
//! of all orders ([`cluster_modes`]).

use nalgebra::DMatrix;
use serde::Serialize;

use super::data::Record;
use crate::eigen::C64;
use crate::error::{Error, NumericError};
use crate::sysid;

/// The most samples the automatic decimation averages (at 1 kHz modes up to 25 Hz stay clear
/// of aliasing).
pub const MAX_AUTO_DECIMATE: usize = 10;

/// The longest correlation record the automatic NExT window looks at [lags].
pub const MAX_AUTO_LAGS: usize = 4000;

/// Orders a physical pole must stay stable over.
pub const MIN_STABLE: usize = 3;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Free decay or impulse response: ERA on the samples.
    Era,
    /// Output-only: ERA on the cross-correlation functions (Natural Excitation Technique).
    NextEra,
}

/// Settings; `Default` gives ERA up to order 20 on at most 4000 samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    pub method: Method,
    /// Highest model order (even, >= 4), default 20.
    pub max_order: usize,
    /// Samples (ERA) or correlation lags (NExT) in the Hankel window, default 4000 / 1000.
    pub window: Option<usize>,
    /// Average each K samples into one, default 1. A moving average is an FIR filter: a sum of
    /// exponentials stays one with the same poles (each scaled by a factor common to all
    /// channels, so shapes keep too), and fewer, wider-spaced samples let the Hankel matrix
    /// span a period of slow modes: far less noise-sensitive when the data are oversampled.
    /// Modes above 1 / (4 K dt) Hz alias. None: K = samples / 2000 (ERA) or / 20000 (NExT),
    /// 1 ..= [`MAX_AUTO_DECIMATE`], so the window spans a free decay of a few seconds.
    pub decimate: Option<usize>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            method: Method::Era,
            max_order: 20,
            window: None,
            decimate: None,
        }
    }
}

impl Options {
    /// Refuses settings outside their ranges before any data are read: `max_order` 4 ..= 200,
    /// `window` 20 ..= 100,000, `decimate` 1 ..= 10,000 and `segments` (of
    /// [`identify_segments`]) 0 (off) or 2 ..= 100; [`check`] then fits them to the record.
    pub fn check(&self, segments: usize) -> Result<(), Error> {
        let bad = |parameter: &'static str, expected: &str, found: usize| {
            Err(Error::InvalidParameter {
                parameter,
                expected: expected.into(),
                found: found.to_string(),
            })
        };
        if segments == 1 || segments > 100 {
            return bad("segments", "0 (off) or 2 ..= 100", segments);
        }
        if !(4..=200).contains(&self.max_order) {
            return bad("max_order", "4 ..= 200", self.max_order);
        }
        if let Some(w) = self.window.filter(|w| !(20..=100_000).contains(w)) {
            return bad("window", "20 ..= 100000 samples", w);
        }
        if let Some(k) = self.decimate.filter(|k| !(1..=10_000).contains(k)) {
            return bad("decimate", "1 ..= 10000", k);
        }
        Ok(())
    }
}

/// One identified mode.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct IdMode {
    /// s = sigma + i omega [1/s]
    pub sigma: f64,
    /// omega [rad/s]
    pub frequency: f64,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// Orders over which it stayed stable.
    pub stable_orders: usize,
    /// Standard deviation of omega [rad/s] and of zeta over those orders: how much the model
    /// order moves the estimate (not a statistical confidence interval).
    pub frequency_spread: f64,
    pub damping_spread: f64,
    /// Relative modal amplitude (largest = 1).
    pub amplitude: f64,
    /// Shape over the channels (|.|, phase deg), largest entry 1 at 0 deg.
    pub shape: Vec<(f64, f64)>,
    /// The spread over data segments ([`identify_segments`]), if asked for.
    pub segments: Option<SegmentSpread>,
    /// NExT only: the record's information floor, the Cramer-Rao bound on the standard deviation
    /// of omega [rad/s] and of zeta for one mode driven by white noise, fully observed without
    /// noise over the record length T: sqrt(zeta omega / T) and sqrt(zeta / (omega T)). No
    /// estimator does better on average; NExT-ERA scatters about 2.3x this (README).
    pub floor: Option<(f64, f64)>,
}

/// One mode identified again on each of K consecutive segments of the record: the statistical
/// scatter of the estimate (record length and noise), unlike the spread over orders.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SegmentSpread {
    /// K
    pub segments: usize,
    /// Segments with a mode within 5 % in frequency.
    pub found: usize,
    /// Standard deviation over those segments of omega [rad/s] and of zeta (0 below two);
    /// the whole record's standard error is about this / sqrt(K).
    pub frequency_std: f64,
    pub damping_std: f64,
}

/// One point of the stabilization diagram.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct DiagramPole {
    pub order: usize,
    pub frequency: f64,
    pub damping_ratio: f64,
    pub stable: bool,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Identification {
    pub method: Method,
    pub channels: Vec<String>,
    /// Sample interval after decimation [s].
    pub dt: f64,
    /// Samples averaged into one.
    pub decimated: usize,
    /// Samples (ERA) or lags (NExT) used.
    pub window: usize,
    pub modes: Vec<IdMode>,
    pub diagram: Vec<DiagramPole>,
    /// Why there are no modes, when the data say so before any fit.
    pub note: Option<String>,
}

/// NExT-ERA's measured scatter in units of the Cramer-Rao floor (case 1 at 0.8 V_F, 24 records
/// of 120 s: 2.3 in frequency, 2.4 in damping ratio; README).
pub const NEXT_SCATTER_PER_FLOOR: f64 = 2.3;

impl IdMode {
    /// One standard deviation of (omega [rad/s], zeta): the spread over orders, or under
    /// NExT-ERA the larger of that and its measured scatter, [`NEXT_SCATTER_PER_FLOOR`] x the
    /// record's Cramer-Rao floor (the spread over orders of a turbulence record understates it).
    pub fn uncertainty(&self) -> (f64, f64) {
        match self.floor {
            Some((fw, fz)) => (
                self.frequency_spread.max(NEXT_SCATTER_PER_FLOOR * fw),
                self.damping_spread.max(NEXT_SCATTER_PER_FLOOR * fz),
            ),
            None => (self.frequency_spread, self.damping_spread),
        }
    }
}

fn zeta(s: C64) -> f64 {
    let w = s.norm();
    if w > 0.0 { -s.re / w } else { 0.0 }
}

/// Cross-correlations R_ij(tau) = mean_k y_i(k + tau) y_j(k), tau = 0..lags, channels i, j: each
/// column j of references is an impulse-like free response of the system (NExT).
fn correlations(rows: &[Vec<f64>], lags: usize) -> Vec<Vec<f64>> {
    let p = rows[0].len();
    let n = rows.len();
    let mean: Vec<f64> = (0..p)
        .map(|c| rows.iter().map(|r| r[c]).sum::<f64>() / n as f64)
        .collect();
    let y: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| r.iter().zip(&mean).map(|(v, m)| v - m).collect())
        .collect();
    use rayon::prelude::*;
    (0..lags)
        .into_par_iter()
        .map(|tau| {
            let m = n - tau;
            let mut out = vec![0.0; p * p];
            for k in 0..m {
                let (a, b) = (&y[k + tau], &y[k]);
                for i in 0..p {
                    for j in 0..p {
                        out[i * p + j] += a[i] * b[j];
                    }
                }
            }
            out.iter_mut().for_each(|v| *v /= m as f64);
            out
        })
        .collect()
}

/// NExT's automatic window: the lag where the correlations have decayed into their estimation
/// noise. e(tau) = sqrt(sum_ij rho_ij(tau)^2) / p with rho_ij = R_ij / sqrt(R_ii(0) R_jj(0)); its
/// noise floor is the median over the second half of the lags computed (a correlation estimate
/// from N samples scatters by ~1/sqrt(N) times the correlation's own spread, whatever the
/// lag); the window ends where e stays below 2.5 x that floor, or 10 % of its peak, for the next
/// 5 % of the lags. Past it, Hankel columns are noise or the slow tail of the turbulence filter
/// and the rigid-body motion (which a long record lifts above its lower floor): they widen the
/// scatter, and split the modes over pole pairs, without adding to them.
/// Also the peak of e over the first 5 lags in units of that floor: below [`MIN_SIGNAL`] the
/// record is noise to the correlations (poles fitted to it would be consistent over orders, as
/// they fit the same noise, yet mean nothing).
fn auto_lags(r: &[Vec<f64>]) -> (usize, f64) {
    let n = r.len();
    let p = (r[0].len() as f64).sqrt().round() as usize;
    let d: Vec<f64> = (0..p)
        .map(|i| r[0][i * p + i].max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let e: Vec<f64> = r
        .iter()
        .map(|m| {
            (0..p * p)
                .map(|k| (m[k] / (d[k / p] * d[k % p])).powi(2))
                .sum::<f64>()
                .sqrt()
                / p as f64
        })
        .collect();
    let mut tail = e[n / 2..].to_vec();
    tail.sort_by(f64::total_cmp);
    let floor = tail[tail.len() / 2];
    let span = (n / 20).max(1);
    let peak = e[1..n.min(6)].iter().copied().fold(0.0, f64::max);
    let threshold = (2.5 * floor).max(0.1 * peak);
    let lags = (1..n / 2)
        .find(|&tau| e[tau..(tau + span).min(n)].iter().all(|&v| v < threshold))
        .unwrap_or(n / 2);
    (lags, peak / floor.max(f64::MIN_POSITIVE))
}

/// The least correlation peak, in noise floors, NExT identifies from.
pub const MIN_SIGNAL: f64 = 5.0;

/// Hankel block rows for orders up to `max_order` from `p` channels: 2 max_order / p + 10.
fn block_rows_for(max_order: usize, p: usize) -> usize {
    (2 * max_order).div_ceil(p) + 10
}

/// The fewest samples (lags) a window of `block_rows` block rows needs for `max_order`.
fn shortest_window(block_rows: usize, max_order: usize) -> usize {
    block_rows + 2 * max_order + 4
}

/// Identifies the modes of `rec`.
pub fn identify(rec: &Record, opts: &Options) -> Result<Identification, NumericError> {
    let max_order = opts.max_order.max(4) & !1;
    let k = decimation(rec.rows.len(), opts);
    let rows = decimated(&scaled(&rec.rows), k);
    let dt = rec.dt * k as f64;
    if rows.len() < 20 {
        return Err(NumericError::Other(format!(
            "identify: {} samples after decimating by {k}",
            rows.len()
        )));
    }
    let data: Vec<Vec<f64>> = match opts.method {
        Method::Era => rows[..rows.len().min(opts.window.unwrap_or(4000))].to_vec(),
        Method::NextEra => match next_correlations(&rows, opts, max_order) {
            Correlations::Response(r) => r,
            Correlations::Noise { peak } => {
                return Ok(Identification {
                    method: opts.method,
                    channels: rec.names.clone(),
                    dt,
                    decimated: k,
                    window: 0,
                    modes: Vec::new(),
                    diagram: Vec::new(),
                    note: Some(format!(
                        "the correlations are at their estimation noise from the first lags (peak {peak:.1}x the noise floor, {MIN_SIGNAL}x needed): no response to identify"
                    )),
                });
            }
        },
    };
    let (modes, diagram) = fit_modes(&data, &rows, dt, max_order, opts.method)?;
    Ok(Identification {
        method: opts.method,
        channels: rec.names.clone(),
        dt,
        decimated: k,
        window: data.len(),
        modes,
        diagram,
        note: None,
    })
}

/// Samples averaged into one for a record of `samples`: `decimate`, or automatic.
fn decimation(samples: usize, opts: &Options) -> usize {
    opts.decimate
        .unwrap_or(
            (samples
                / if opts.method == Method::Era {
                    2000
                } else {
                    20_000
                })
            .min(MAX_AUTO_DECIMATE),
        )
        .max(1)
}

/// Most products the NExT correlations may take (channels^2 x lags x samples; a few seconds).
pub const MAX_NEXT_PRODUCTS: f64 = 1e10;

/// Fewest samples left after decimating that [`identify`] takes.
pub const MIN_DECIMATED: usize = 20;

/// Refuses, before any work, settings the record is too short for: `decimate` leaving fewer
/// than [`MIN_DECIMATED`] samples, an ERA `window` shorter than `max_order` needs, or
/// `segments` (>= 2) too short for either; and NExT correlations over
/// [`MAX_NEXT_PRODUCTS`] (`columns`). Each names its parameter (exit code 2).
pub fn check(rec: &Record, opts: &Options, segments: usize) -> Result<(), Error> {
    let max_order = opts.max_order.max(4) & !1;
    let n = rec.rows.len();
    let k = decimation(n, opts);
    let per = if segments >= 2 { n / segments } else { n };
    let left = per / k;
    let era_need = (opts.method == Method::Era)
        .then(|| shortest_window(block_rows_for(max_order, rec.names.len()), max_order));
    let need = era_need.unwrap_or(0).max(MIN_DECIMATED);
    if opts.method == Method::NextEra {
        // The correlations cost p^2 products per lag and sample: bound them before any.
        let (p, n_dec) = (rec.names.len(), n / k);
        let lags = (n_dec / 8)
            .min(MAX_AUTO_LAGS)
            .max(opts.window.map_or(0, |w| w.min(n_dec / 4)))
            + 1;
        let products = (p * p) as f64 * lags as f64 * n_dec as f64;
        if products > MAX_NEXT_PRODUCTS {
            return Err(Error::InvalidParameter {
                parameter: "columns",
                expected: format!(
                    "NExT-ERA work of at most {MAX_NEXT_PRODUCTS:e} products (channels^2 x lags x samples; choose fewer channels, or average samples with decimate)"
                ),
                found: format!("{p} channels, {lags} lags, {n_dec} samples: {products:.1e}"),
            });
        }
    }
    if let Some(w) = opts.window.filter(|&w| era_need.is_some_and(|e| w < e)) {
        return Err(Error::InvalidParameter {
            parameter: "window",
            expected: format!("at least {need} samples for order {max_order}"),
            found: w.to_string(),
        });
    }
    if left >= need {
        return Ok(());
    }
    if segments >= 2 && n / k >= need {
        return Err(Error::InvalidParameter {
            parameter: "segments",
            expected: format!(
                "at most {} segments of the {n}-sample record (each needs {need} samples after averaging {k} into one, for order {max_order})",
                (n / (need * k)).max(1)
            ),
            found: segments.to_string(),
        });
    }
    match opts.decimate {
        Some(k) => Err(Error::InvalidParameter {
            parameter: "decimate",
            expected: format!(
                "at most {} for the {per}-sample record{} ({need} samples must remain for order {max_order})",
                (per / need).max(1),
                if segments >= 2 { " segment" } else { "" }
            ),
            found: k.to_string(),
        }),
        None => Ok(()),
    }
}

/// The samples in units of a power of two near their largest magnitude, when that is beyond
/// 2^+-64: sums of squares in the averaging, the correlations and the SVD then neither overflow
/// (a record near 1e308) nor underflow (below 1e-200). Every result is invariant to the scale
/// (poles; amplitudes relative to the largest; shapes normalized), and a power of two is exact.
fn scaled(rows: &[Vec<f64>]) -> std::borrow::Cow<'_, [Vec<f64>]> {
    let peak = rows.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    if peak == 0.0 || (2f64.powi(-64)..=2f64.powi(64)).contains(&peak) {
        return std::borrow::Cow::Borrowed(rows);
    }
    // 2^-e in two factors, each finite and normal however large or small e is.
    let e = peak.log2().round() as i32;
    let (a, b) = (2f64.powi(-e / 2), 2f64.powi(-e + e / 2));
    std::borrow::Cow::Owned(
        rows.iter()
            .map(|r| r.iter().map(|v| v * a * b).collect())
            .collect(),
    )
}

/// Each `k` consecutive samples averaged into one (`k` = 1: the samples as they are).
fn decimated(rows: &[Vec<f64>], k: usize) -> Vec<Vec<f64>> {
    if k == 1 {
        rows.to_vec()
    } else {
        rows.chunks_exact(k)
            .map(|c| {
                (0..c[0].len())
                    .map(|ch| c.iter().map(|r| r[ch]).sum::<f64>() / k as f64)
                    .collect()
            })
            .collect()
    }
}

/// NExT's input: the correlation functions, or the finding that they are noise.
enum Correlations {
    /// From lag 1 over the window: R(0) carries the sensors' (white) noise variance, which is
    /// no free response of the system.
    Response(Vec<Vec<f64>>),
    /// At their estimation noise from the first lags; `peak` in noise floors (below
    /// [`MIN_SIGNAL`]).
    Noise { peak: f64 },
}

/// The correlations of `rows` over the automatic window ([`auto_lags`], at least the shortest
/// for `max_order`) or the given one.
fn next_correlations(rows: &[Vec<f64>], opts: &Options, max_order: usize) -> Correlations {
    let shortest = shortest_window(block_rows_for(max_order, rows[0].len()), max_order);
    let long = (rows.len() / 8).min(MAX_AUTO_LAGS);
    let mut r = correlations(
        rows,
        long.max(opts.window.map_or(0, |w| w.min(rows.len() / 4))) + 1,
    );
    let (auto, signal) = auto_lags(&r[..long + 1]);
    if signal < MIN_SIGNAL {
        return Correlations::Noise { peak: signal };
    }
    let lags = opts
        .window
        .map_or(auto.max(shortest), |w| w.min(rows.len() / 4))
        .min(r.len() - 1);
    r.truncate(lags + 1);
    r.remove(0);
    Correlations::Response(r)
}

/// The modes and the stabilization diagram of `data` (ERA: the samples; NExT: the
/// correlations of the decimated record `rows`) for every even order up to `max_order`.
fn fit_modes(
    data: &[Vec<f64>],
    rows: &[Vec<f64>],
    dt: f64,
    max_order: usize,
    method: Method,
) -> Result<(Vec<IdMode>, Vec<DiagramPole>), NumericError> {
    let mut block_rows = block_rows_for(max_order, data[0].len());
    // NExT: the correlations as p x p Markov parameters (response channel x reference) of one
    // multi-reference Hankel matrix; its poles, the stacked `data` for amplitudes and shapes.
    let blocks: Option<Vec<DMatrix<f64>>> = (method == Method::NextEra).then(|| {
        let ch = rows[0].len();
        block_rows = block_rows_for(max_order, ch).max((data.len() / 3).min(60));
        data.iter()
            .map(|v| DMatrix::from_row_slice(ch, ch, v))
            .collect()
    });
    if data.len() < shortest_window(block_rows, max_order) {
        return Err(NumericError::Other(format!(
            "identify: {} samples in the window, need at least {} for order {max_order}",
            data.len(),
            shortest_window(block_rows, max_order)
        )));
    }
    // One block Hankel and one SVD for every order (ERA's free decay as p x 1 Markov
    // parameters): each order's balanced realization is a truncation of the largest.
    let orders: Vec<usize> = (2..=max_order).step_by(2).collect();
    match &blocks {
        None => {
            let single: Vec<DMatrix<f64>> = data
                .iter()
                .map(|v| DMatrix::from_column_slice(v.len(), 1, v))
                .collect();
            chain_modes(
                data,
                dt,
                &orders,
                &sysid::era_blocks(&single, dt, &orders, block_rows)?.poles,
            )
        }
        Some(b) => Ok(cluster_modes(
            data,
            dt,
            &orders,
            &sysid::era_blocks(b, dt, &orders, block_rows)?,
            rows.len() as f64 * dt,
        )),
    }
}

/// ERA's selection: a pole is stable at an order when the order below has one within 1 % in
/// frequency and 5 % (+ 0.002) in damping ratio; the modes are the poles of the highest order
/// stable over the last [`MIN_STABLE`] orders, with at least 1 % of the largest amplitude. A free
/// decay's poles barely move with the order, so this is tight and exact.
fn chain_modes(
    data: &[Vec<f64>],
    dt: f64,
    orders: &[usize],
    all: &[Vec<C64>],
) -> Result<(Vec<IdMode>, Vec<DiagramPole>), NumericError> {
    let (diagram, runs, chains) = stability_chains(orders, all)?;
    // The highest order's poles with their modal amplitudes.
    let poles = all.last().cloned().unwrap_or_default();
    let z: Vec<C64> = poles.iter().map(|s| (s * dt).exp()).collect();
    let id = sysid::Identified {
        amplitudes: sysid::amplitudes(data, &z),
        poles,
        singular_values: Vec::new(),
        dt,
    };
    // Amplitudes relative to the strongest stable oscillatory pole (a spurious pole of an
    // ill-conditioned fit can carry any amplitude).
    let stable = |i: usize| id.poles[i].im > 0.0 && runs[i] + 1 >= MIN_STABLE;
    let top = (0..id.poles.len())
        .filter(|&i| stable(i))
        .map(|i| id.amplitudes[i])
        .filter(|a| a.is_finite())
        .fold(0.0, f64::max);
    let shapes = shapes(data, &z);
    let mut modes: Vec<IdMode> = id
        .poles
        .iter()
        .enumerate()
        .filter(|(i, _)| stable(*i) && id.amplitudes[*i] >= 0.01 * top)
        .map(|(i, &s)| IdMode {
            sigma: s.re,
            frequency: s.im,
            frequency_hz: s.im / (2.0 * std::f64::consts::PI),
            damping_ratio: zeta(s),
            stable_orders: runs[i] + 1,
            frequency_spread: spread(chains.get(i).map_or(&[][..], |c| &c[..]), |p| p.im),
            damping_spread: spread(chains.get(i).map_or(&[][..], |c| &c[..]), zeta),
            amplitude: id.amplitudes[i] / top,
            shape: shapes[i].clone(),
            segments: None,
            floor: None,
        })
        .collect();
    modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok((modes, diagram))
}

/// What [`stability_chains`] finds: the stabilization diagram, and per pole of the highest
/// order how many orders in a row it has been stable and the poles of its chain.
type Chains = (Vec<DiagramPole>, Vec<usize>, Vec<Vec<C64>>);

/// Follows every pole through the orders: stable at an order when the order below has an
/// oscillatory pole within 1 % in frequency and 5 % (+ 0.002) in damping ratio.
fn stability_chains(orders: &[usize], all: &[Vec<C64>]) -> Result<Chains, NumericError> {
    let mut diagram = Vec::new();
    let mut prev: Vec<C64> = Vec::new();
    // Per pole of the current order: how many orders in a row it has been stable, and the poles
    // of that chain.
    let mut run_prev: Vec<usize> = Vec::new();
    let mut chain_prev: Vec<Vec<C64>> = Vec::new();
    let mut last = None;
    for (&order, poles) in orders.iter().zip(all) {
        let mut runs = Vec::with_capacity(poles.len());
        let mut chains = Vec::with_capacity(poles.len());
        for &s in poles {
            let matched = prev
                .iter()
                .enumerate()
                .filter(|(_, q)| q.im > 0.0)
                .find(|(_, q)| {
                    ((q.im - s.im) / s.im).abs() <= 0.01
                        && (zeta(**q) - zeta(s)).abs() <= 0.05 * zeta(s).abs() + 0.002
                });
            let run = matched.map_or(0, |(j, _)| run_prev[j] + 1);
            let mut chain = matched.map_or_else(Vec::new, |(j, _)| chain_prev[j].clone());
            chain.push(s);
            runs.push(run);
            chains.push(chain);
            if s.im > 0.0 {
                diagram.push(DiagramPole {
                    order,
                    frequency: s.im,
                    damping_ratio: zeta(s),
                    stable: run > 0,
                });
            }
        }
        prev = poles.clone();
        run_prev = runs.clone();
        chain_prev = chains.clone();
        last = Some((order, runs));
    }
    let (_, runs) = last.ok_or_else(|| NumericError::Other("identify: no order".into()))?;
    Ok((diagram, runs, chain_prev))
}

/// Relative frequency and damping-ratio tolerances of [`cluster_modes`].
const CLUSTER_FREQUENCY: f64 = 0.02;
const CLUSTER_DAMPING: f64 = 0.3;

/// NExT's selection. On a turbulence record a physical pole moves with the model order by about
/// its own statistical scatter (1-3 % in frequency on 120 s), more than [`chain_modes`]' 1 %,
/// while noise poles scatter widely; so the poles of all orders are clustered. Candidates are
/// oscillatory, decaying (a stationary response comes from a stable system) and zeta < 0.6. The
/// pole with the most orders holding a candidate within 2 % in frequency and 0.3 zeta + 0.005 in
/// damping ratio seeds a cluster of itself and the nearest such pole of each other order; they
/// leave the pool, and so on. A cluster over at least half the orders (and [`MIN_STABLE`]) is a
/// mode: the medians of its frequencies and damping ratios, its scatter the spread.
fn cluster_modes(
    data: &[Vec<f64>],
    dt: f64,
    orders: &[usize],
    realization: &sysid::BlockRealization,
    record_s: f64,
) -> (Vec<IdMode>, Vec<DiagramPole>) {
    let all = &realization.poles[..];
    let clusters = cluster_poles(all, orders.len());
    let diagram = cluster_diagram(orders, all, &clusters);
    let poles = cluster_poles_median(all, &clusters);
    if poles.is_empty() {
        return (Vec::new(), diagram);
    }
    // Amplitudes: one least-squares fit of the correlations by the modes' poles (and conjugates)
    // and the real poles of the highest order (the turbulence filter's, the slow rigid-body
    // ones), so the modes need not share a realization. Shapes: the realization's C psi of the
    // member of the highest order.
    let mut z: Vec<C64> = poles
        .iter()
        .flat_map(|(s, _)| [(s * dt).exp(), (s.conj() * dt).exp()])
        .collect();
    z.extend(
        all.last()
            .into_iter()
            .flatten()
            .filter(|s| s.im == 0.0 && s.re < 0.0)
            .map(|s| (s * dt).exp()),
    );
    let amplitudes = sysid::amplitudes(data, &z);
    let shape_of = |c: &[(usize, usize)]| {
        c.iter()
            .max_by_key(|(k, _)| *k)
            .map_or_else(Vec::new, |&(k, i)| {
                normalized(&realization.shape(k, all[k][i]))
            })
    };
    let top = (0..poles.len())
        .map(|m| amplitudes[2 * m])
        .filter(|a| a.is_finite())
        .fold(0.0, f64::max);
    let mut modes: Vec<IdMode> = poles
        .iter()
        .enumerate()
        .filter(|(m, _)| amplitudes[2 * m] >= 0.01 * top)
        .map(|(m, (s, members))| IdMode {
            sigma: s.re,
            frequency: s.im,
            frequency_hz: s.im / (2.0 * std::f64::consts::PI),
            damping_ratio: zeta(*s),
            stable_orders: members.len(),
            frequency_spread: spread(members, |p| p.im),
            damping_spread: spread(members, zeta),
            amplitude: amplitudes[2 * m] / top,
            shape: shape_of(&clusters[m]),
            segments: None,
            floor: Some((
                (zeta(*s) * s.norm() / record_s).sqrt(),
                (zeta(*s) / (s.norm() * record_s)).sqrt(),
            )),
        })
        .collect();
    modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    (modes, diagram)
}

/// The clusters of [`cluster_modes`] as (order index, pole index) members: repeatedly, the
/// candidate pole with the most orders holding a near candidate seeds a cluster of itself and
/// the nearest such pole of each other order, and they leave the pool; clusters over fewer
/// than half of the `orders` orders (or [`MIN_STABLE`]) are dropped.
fn cluster_poles(all: &[Vec<C64>], orders: usize) -> Vec<Vec<(usize, usize)>> {
    let candidate = |s: &C64| s.im > 0.0 && s.re < 0.0 && zeta(*s) < 0.6;
    let mut pool: Vec<(usize, usize)> = all
        .iter()
        .enumerate()
        .flat_map(|(k, ps)| {
            ps.iter()
                .enumerate()
                .filter(|(_, s)| candidate(s))
                .map(move |(i, _)| (k, i))
        })
        .collect();
    let near = |a: C64, b: C64| {
        ((b.im - a.im) / a.im).abs() <= CLUSTER_FREQUENCY
            && (zeta(b) - zeta(a)).abs() <= CLUSTER_DAMPING * zeta(a) + 0.005
    };
    let members_of = |pool: &[(usize, usize)], seed: (usize, usize)| {
        let s = all[seed.0][seed.1];
        let mut best: Vec<Option<(usize, usize)>> = vec![None; all.len()];
        best[seed.0] = Some(seed);
        for &(k, i) in pool {
            let q = all[k][i];
            if k != seed.0
                && near(s, q)
                && best[k].is_none_or(|(_, j)| (q - s).norm() < (all[k][j] - s).norm())
            {
                best[k] = Some((k, i));
            }
        }
        best.into_iter().flatten().collect::<Vec<_>>()
    };
    let needed = MIN_STABLE.max(orders.div_ceil(2));
    let mut clusters: Vec<Vec<(usize, usize)>> = Vec::new();
    while !pool.is_empty() {
        let Some(members) = pool
            .iter()
            .map(|&seed| members_of(&pool, seed))
            .max_by_key(|m| m.len())
        else {
            break;
        };
        pool.retain(|x| !members.contains(x));
        if members.len() >= needed {
            clusters.push(members);
        }
    }
    clusters
}

/// The stabilization diagram of [`cluster_modes`]: every oscillatory pole, stable when it is a
/// cluster's member.
fn cluster_diagram(
    orders: &[usize],
    all: &[Vec<C64>],
    clusters: &[Vec<(usize, usize)>],
) -> Vec<DiagramPole> {
    orders
        .iter()
        .enumerate()
        .flat_map(|(k, &order)| {
            all[k]
                .iter()
                .enumerate()
                .filter(|(_, s)| s.im > 0.0)
                .map(move |(i, s)| DiagramPole {
                    order,
                    frequency: s.im,
                    damping_ratio: zeta(*s),
                    stable: clusters.iter().any(|c| c.contains(&(k, i))),
                })
        })
        .collect()
}

/// Each cluster's mode: the medians of its members' frequencies and damping ratios (as a
/// pole), with the members.
fn cluster_poles_median(
    all: &[Vec<C64>],
    clusters: &[Vec<(usize, usize)>],
) -> Vec<(C64, Vec<C64>)> {
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    };
    clusters
        .iter()
        .map(|c| {
            let members: Vec<C64> = c.iter().map(|&(k, i)| all[k][i]).collect();
            let (wd, z) = (
                median(members.iter().map(|s| s.im).collect()),
                median(members.iter().map(|&s| zeta(s)).collect()),
            );
            let wn = wd / (1.0 - z * z).max(1e-12).sqrt();
            (C64::new(-z * wn, wd), members)
        })
        .collect()
}

/// [`identify`] on the whole record, then again on each of `k` (>= 2) consecutive equal segments
/// with the same decimation and window (a segment too short is skipped): each whole-record
/// mode gets the scatter of the segments' estimates nearest in frequency (within 5 %). A raised
/// `cancel` stops it before its next identification (the whole record's or a segment's) with
/// [`Error::Cancelled`].
pub fn identify_segments(
    rec: &Record,
    opts: &Options,
    k: usize,
    cancel: &crate::cancel::Cancel,
) -> Result<Identification, Error> {
    use rayon::prelude::*;
    opts.check(k)?;
    check(rec, opts, k)?;
    cancel.check()?;
    let mut whole = identify(rec, opts)?;
    if k < 2 {
        return Ok(whole);
    }
    let len = rec.rows.len() / k;
    let sub = Options {
        decimate: Some(whole.decimated),
        ..opts.clone()
    };
    let parts: Vec<Option<Identification>> = (0..k)
        .into_par_iter()
        .map(|j| {
            if cancel.is_cancelled() {
                return None;
            }
            let part = Record {
                rows: rec.rows[j * len..(j + 1) * len].to_vec(),
                names: rec.names.clone(),
                dt: rec.dt,
                t0: rec.t0 + (j * len) as f64 * rec.dt,
            };
            identify(&part, &sub).ok()
        })
        .collect();
    cancel.check()?;
    for m in &mut whole.modes {
        let hits: Vec<&IdMode> = parts
            .iter()
            .flatten()
            .filter_map(|p| {
                p.modes
                    .iter()
                    .filter(|q| ((q.frequency - m.frequency) / m.frequency).abs() <= 0.05)
                    .min_by(|a, b| {
                        (a.frequency - m.frequency)
                            .abs()
                            .total_cmp(&(b.frequency - m.frequency).abs())
                    })
            })
            .collect();
        let std = |f: &dyn Fn(&IdMode) -> f64| {
            if hits.len() < 2 {
                return 0.0;
            }
            let mean = hits.iter().map(|h| f(h)).sum::<f64>() / hits.len() as f64;
            (hits.iter().map(|h| (f(h) - mean).powi(2)).sum::<f64>() / (hits.len() - 1) as f64)
                .sqrt()
        };
        m.segments = Some(SegmentSpread {
            segments: k,
            found: hits.len(),
            frequency_std: std(&|h| h.frequency),
            damping_std: std(&|h| h.damping_ratio),
        });
    }
    Ok(whole)
}

/// Each identified mode with the nearest oscillatory eigenvalue (upper half-plane) of `roots`.
pub fn nearest_roots<'a, 'r>(
    modes: &'a [IdMode],
    roots: &'r [crate::analysis::general::Root],
) -> Vec<(&'a IdMode, &'r crate::analysis::general::Root)> {
    modes
        .iter()
        .filter_map(|m| {
            let s = C64::new(m.sigma, m.frequency);
            roots
                .iter()
                .filter(|x| x.lambda.im > 0.0)
                .min_by(|a, b| (a.lambda - s).norm().total_cmp(&(b.lambda - s).norm()))
                .map(|r| (m, r))
        })
        .collect()
}

fn spread(chain: &[C64], f: impl Fn(C64) -> f64) -> f64 {
    if chain.len() < 2 {
        return 0.0;
    }
    let v: Vec<f64> = chain.iter().map(|&p| f(p)).collect();
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

/// Shapes over the channels: least-squares coefficients of y_k = sum_i c_i z_i^k over the
/// window, per pole the channels' [`normalized`] c.
fn shapes(data: &[Vec<f64>], z: &[C64]) -> Vec<Vec<(f64, f64)>> {
    let (n, p, m) = (data.len(), data.first().map_or(0, Vec::len), z.len());
    if n == 0 || p == 0 || m == 0 {
        return vec![vec![(0.0, 0.0); p]; m];
    }
    let v = DMatrix::from_fn(n, m, |k, i| z[i].powu(k as u32));
    let y = DMatrix::from_fn(n, p, |k, c| C64::new(data[k][c], 0.0));
    let Some(Ok(c)) = crate::linalg::bounded_svd(v).map(|s| s.solve(&y, 1e-14)) else {
        return vec![vec![(0.0, 0.0); p]; m];
    };
    (0..m)
        .map(|i| normalized(&(0..p).map(|ch| c[(i, ch)]).collect::<Vec<_>>()))
        .collect()
}

/// A shape as (|.|, phase deg) with its largest entry 1 at 0 deg.
fn normalized(row: &[C64]) -> Vec<(f64, f64)> {
    let big = row
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(C64::new(1.0, 0.0));
    row.iter()
        .map(|x| {
            if big.norm() > 0.0 {
                let r = x / big;
                (r.norm(), r.arg().to_degrees())
            } else {
                (0.0, 0.0)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    /// White noise has no mode: NExT-ERA says so (the correlations are at their noise floor)
    /// instead of fitting consistent poles to the noise, or panicking in the fit of no poles.
    #[test]
    fn regress_next_era_on_white_noise_returns_without_panic() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let normal = Normal::new(0.0, 1.0).unwrap();
        for seed in 0..4 {
            let rows: Vec<Vec<f64>> = (0..6000 + 1000 * seed)
                .map(|_| vec![normal.sample(&mut rng), normal.sample(&mut rng)])
                .collect();
            let rec = Record {
                names: vec!["a".into(), "b".into()],
                dt: 0.01,
                t0: 0.0,
                rows,
            };
            let id = identify(
                &rec,
                &Options {
                    method: Method::NextEra,
                    ..Options::default()
                },
            )
            .unwrap();
            assert!(id.modes.is_empty() && id.note.is_some(), "{:?}", id.modes);
        }
    }
}
