//! Time-domain validation of the eigen analysis: modes identified (ERA) from simulated free
//! responses, compared root by root; the flutter speed bracketed from time-domain runs alone.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::analysis::general::{self as ga, C64, Root, RootKind};
use crate::error::{Error, NumericError};
use crate::model::Aeroelastic;
use crate::model::SpeedSpec;
use crate::observe::Observer;
use crate::scenario::Scenario;
use crate::simulate::{self as sg, Prepared};
use crate::sysid::{self, eigenvector};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidateOptions {
    /// Pass/fail tolerance on |s_id - s_eig| / |s_eig|, default 1e-3.
    pub tolerance: f64,
    /// Relaxed tolerance for modes that decay below the noise floor within the window, default 1e-2.
    pub faded_tolerance: f64,
    /// Identification window [s], default 2.
    pub window_s: f64,
    /// How far below its tolerance a root's predicted identification error must lie for the
    /// root to be checked, default 30 (0: check every root, also those within twice their
    /// tolerance of a better-determined one). The prediction is the Cramer-Rao
    /// bound for this response with noise at the validate runs' integration error (rtol 1e-11);
    /// a root the response cannot show that well (too weakly excited, faded, or too close to a
    /// stronger neighbour) is listed as not identifiable, not graded. Only where the response's
    /// modal makeup is known (model files and lag states).
    pub margin: f64,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            tolerance: 1e-3,
            faded_tolerance: 1e-2,
            window_s: 2.0,
            margin: 30.0,
        }
    }
}

impl ValidateOptions {
    /// Refuses, naming the field: a tolerance outside (0, 1], a window outside 1 ms .. 10^4 s
    /// (`window_s`), a margin outside 0 .. 1e12. [`validate`] calls it.
    pub fn check(&self) -> Result<(), Error> {
        crate::error::check_range("tolerance", self.tolerance, f64::MIN_POSITIVE, 1.0)?;
        crate::error::check_range(
            "faded_tolerance",
            self.faded_tolerance,
            f64::MIN_POSITIVE,
            1.0,
        )?;
        crate::error::check_range("window_s", self.window_s, 1e-3, 1e4)?;
        crate::error::check_range("margin", self.margin, 0.0, 1e12)
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Complex {
    pub re: f64,
    pub im: f64,
}

impl From<C64> for Complex {
    fn from(c: C64) -> Self {
        Complex { re: c.re, im: c.im }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModeCheck {
    /// The root's name (`pitch`, `bending`; a DOF name or `lag` for model files).
    pub label: String,
    pub eigen: Complex,
    pub identified: Complex,
    pub rel_error: f64,
    pub tolerance: f64,
    pub pass: bool,
    /// Why a relaxed tolerance applies, if it does.
    pub note: Option<String>,
    /// The Cramer-Rao bound on rel_error for this response, where known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predicted_error: Option<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Validation {
    pub pass: bool,
    pub speed: f64,
    /// V over the reference speed (V_DC for the paper aircraft; None: the model has none).
    pub speed_ratio: Option<f64>,
    pub units: crate::units::Units,
    /// Start and end of the identification window [s].
    pub window: [f64; 2],
    pub samples: usize,
    /// The signals ERA identified from.
    pub signals: Vec<String>,
    /// What speed_ratio divides by (`V_DC`, `V_ref`).
    #[serde(skip)]
    pub reference: &'static str,
    pub modes: Vec<ModeCheck>,
    /// Roots the identified signals cannot show (not checked).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unobservable: Vec<Unobserved>,
    /// Roots the free response cannot show well enough to check (see `ValidateOptions::margin`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unidentifiable: Vec<Unidentifiable>,
    /// The margin the roots were held to.
    #[serde(skip)]
    pub margin: f64,
}

/// A root whose predicted identification error from this response exceeds its tolerance over
/// the margin: the disturbance hardly excites it, it fades before the window, or a stronger
/// root next to it hides it.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Unidentifiable {
    pub label: String,
    pub eigen: Complex,
    pub predicted_error: f64,
    pub tolerance: f64,
    /// A better-determined root closer than twice the tolerance: at this tolerance an
    /// identified pole could belong to either, and ERA merges such pairs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub not_separable_from: Option<Complex>,
}

/// A root outside what the measured signals can show.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Unobserved {
    pub label: String,
    pub eigen: Complex,
}

/// End of the last gust [s] (identification starts after it); error for endless gusts.
fn gusts_end(sc: &Scenario, speed: f64) -> Result<f64, Error> {
    let mut end: f64 = 0.0;
    for (i, g) in sc.gusts.iter().enumerate() {
        end = end.max(g.end_s(speed).ok_or(Error::EndlessGust { index: i })?);
    }
    Ok(end)
}

/// The run `validate` integrates: to the end of the gusts plus the identification window, at
/// tight tolerances, never stopped by detected growth. Returns the window start and the scenario.
pub(crate) fn free_response_run(
    sc: &Scenario,
    speed: f64,
    opts: &ValidateOptions,
) -> Result<(f64, Scenario), Error> {
    let t0 = gusts_end(sc, speed)?;
    let mut run_sc = sc.clone();
    run_sc.simulation.duration_s = t0 + opts.window_s;
    run_sc.simulation.rtol = sc.simulation.rtol.min(1e-11);
    run_sc.simulation.atol = sc.simulation.atol.min(1e-15);
    run_sc.detection.stop_on_growth = false;
    Ok((t0, run_sc))
}

/// Pairs each predicted root with the nearest unused identified pole and grades it:
/// |s_id - s| / |s| against `opts.tolerance`, or the relaxed `opts.faded_tolerance` for a root
/// whose amplitude falls by more than 1e6 within the window (too little signal above round-off
/// for the strict tolerance). Without `predicted` errors the roots choose in the order given;
/// with them the best-determined choose first (a weak root cannot take a strong one's pole),
/// and a root predicted worse than its tolerance over `opts.margin`, or within twice its
/// tolerance of a better-determined root, is returned as unidentifiable instead. Checks keep
/// the order given.
pub(crate) fn check_roots(
    roots: &[(String, C64)],
    predicted: Option<&[f64]>,
    poles: &[C64],
    window_len: f64,
    opts: &ValidateOptions,
) -> Result<(Vec<ModeCheck>, Vec<Unidentifiable>), Error> {
    let mut order: Vec<usize> = (0..roots.len()).collect();
    if let Some(pe) = predicted {
        order.sort_by(|&a, &b| pe[a].total_cmp(&pe[b]));
    }
    let mut used = vec![false; poles.len()];
    let mut checks: Vec<(usize, ModeCheck)> = Vec::with_capacity(roots.len());
    let mut unidentifiable = Vec::new();
    for (rank, &i) in order.iter().enumerate() {
        let (label, lambda) = &roots[i];
        let fade = (lambda.re * window_len).exp();
        let (tolerance, note) = if fade < 1e-6 {
            (
                opts.faded_tolerance,
                Some(format!(
                    "decays by {fade:.1e} within the {window_len:.2} s window: below the noise floor, tolerance {:.0e}",
                    opts.faded_tolerance
                )),
            )
        } else {
            (opts.tolerance, None)
        };
        let predicted_error = predicted.map(|pe| pe[i]);
        // Margin 0 checks every root.
        if let Some(e) = predicted_error.filter(|_| opts.margin > 0.0) {
            let better = order[..rank]
                .iter()
                .map(|&k| roots[k].1)
                .find(|s| (s - lambda).norm() <= 2.0 * tolerance * lambda.norm());
            // Written so that a NaN prediction is not identifiable either.
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            let unclear = !(e * opts.margin <= tolerance);
            if unclear || better.is_some() {
                unidentifiable.push(Unidentifiable {
                    label: label.clone(),
                    eigen: (*lambda).into(),
                    predicted_error: e,
                    tolerance,
                    not_separable_from: better.map(Into::into),
                });
                continue;
            }
        }
        let (j, best) = poles
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .min_by(|a, b| (a.1 - lambda).norm().total_cmp(&(b.1 - lambda).norm()))
            .map(|(j, z)| (j, *z))
            .ok_or_else(|| {
                NumericError::Other("ERA found fewer poles than the model has".into())
            })?;
        used[j] = true;
        let rel = (best - lambda).norm() / lambda.norm();
        checks.push((
            i,
            ModeCheck {
                label: label.clone(),
                eigen: (*lambda).into(),
                identified: best.into(),
                rel_error: rel,
                tolerance,
                pass: rel <= tolerance,
                note,
                predicted_error,
            },
        ));
    }
    checks.sort_by_key(|c| c.0);
    Ok((checks.into_iter().map(|c| c.1).collect(), unidentifiable))
}

/// Largest growth rate of an identified oscillatory pole (|Im| > 0.5 rad/s) at V/V_DC = r,
/// from a free response alone.
pub fn time_domain_growth(
    sc: &Scenario,
    r: f64,
    opts: &ValidateOptions,
) -> Result<(f64, f64), Error> {
    let mut s = sc.clone();
    s.flight.speed = SpeedSpec::Ratio(r);
    s.gusts.clear();
    // At rest: `validate` then excites every root by its eigenvector.
    s.at_rest();
    let v = validate(&s, opts)?;
    let best = v
        .modes
        .iter()
        .filter(|m| m.identified.im.abs() > 0.5)
        .max_by(|a, b| a.identified.re.total_cmp(&b.identified.re))
        .map(|m| (m.identified.re, m.identified.im.abs()))
        .unwrap_or((f64::NEG_INFINITY, 0.0));
    Ok(best)
}

/// The time-domain flutter search: where it scans, how finely it bisects, and how close to the
/// eigen analysis its flutter speed must come to pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterSearchOptions {
    /// Lowest speed scanned, a ratio of the reference speed (V_DC for the paper aircraft), > 0;
    /// default 0.1.
    pub from_ratio: f64,
    /// Highest speed scanned, a ratio of the reference speed, > `from_ratio`; default 2.0.
    pub to_ratio: f64,
    /// Scan intervals from `from_ratio` to `to_ratio` before bisection, >= 1; default 38.
    pub steps: usize,
    /// Bisection ends when the bracket is narrower than `rel_tol` times its upper end,
    /// 0 < rel_tol < 1; default 1e-4.
    pub rel_tol: f64,
    /// Largest relative difference |V_F,time - V_F,eigen| / V_F,eigen that passes, >= 0;
    /// default 1e-3.
    pub agreement: f64,
}

impl Default for FlutterSearchOptions {
    fn default() -> Self {
        FlutterSearchOptions {
            from_ratio: 0.1,
            to_ratio: 2.0,
            steps: 38,
            rel_tol: 1e-4,
            agreement: 1e-3,
        }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FlutterSearch {
    /// Time-domain V_F / V_DC (None: no oscillatory growth found in the range).
    pub time_domain: Option<f64>,
    pub time_domain_frequency: Option<f64>,
    /// Eigen-analysis V_F / V_DC.
    pub eigen: Option<f64>,
    pub rel_difference: Option<f64>,
    pub runs: usize,
}

impl FlutterSearch {
    /// Whether the time domain agrees with the eigen analysis: both find flutter in the range or
    /// neither does, and where both do, within `agreement` (relative).
    pub fn agrees(&self, agreement: f64) -> bool {
        self.rel_difference.is_none_or(|d| d <= agreement)
            && self.time_domain.is_some() == self.eigen.is_some()
    }
}

/// The verdict of a validation and its flutter search, if one was run: every checked root passes
/// and the search agrees with the eigen analysis to `search.agreement`.
pub fn passes(v: &Validation, fs: Option<&FlutterSearch>, search: &FlutterSearchOptions) -> bool {
    v.pass && fs.is_none_or(|f| f.agrees(search.agreement))
}

/// Brackets the flutter speed from time-domain runs: scan, then bisect on the identified
/// growth rate to `search.rel_tol`. Speeds are ratios of V_DC, or of a model file's reference
/// speed.
pub fn flutter_search(
    sc: &Scenario,
    search: &FlutterSearchOptions,
    opts: &ValidateOptions,
) -> Result<FlutterSearch, Error> {
    let FlutterSearchOptions {
        from_ratio: from,
        to_ratio: to,
        steps,
        rel_tol,
        ..
    } = *search;
    if sc.model().reference_speed.is_none() {
        return Err(Error::NoReferenceSpeed {
            parameter: "flutter_search",
        });
    }
    let mut runs = 0;
    let mut g = |r: f64| -> Result<(f64, f64), Error> {
        runs += 1;
        time_domain_growth(sc, r, opts)
    };
    let mut prev = (from, g(from)?);
    let mut found = None;
    for i in 1..=steps {
        let r = from + (to - from) * i as f64 / steps as f64;
        let cur = g(r)?;
        if prev.1.0 < 0.0 && cur.0 >= 0.0 {
            found = Some((prev.0, r));
            break;
        }
        prev = (r, cur);
    }
    let (time_domain, freq) = match found {
        Some((mut lo, mut hi)) => {
            let mut w = 0.0;
            while hi - lo > rel_tol * hi {
                let mid = 0.5 * (lo + hi);
                let (s, om) = g(mid)?;
                w = om;
                if s < 0.0 { lo = mid } else { hi = mid }
            }
            (Some(0.5 * (lo + hi)), Some(w))
        }
        None => (None, None),
    };
    let eigen = eigen_flutter_ratio(sc, from, to)?;
    let rel_difference = match (time_domain, eigen) {
        (Some(a), Some(b)) => Some((a - b).abs() / b),
        _ => None,
    };
    Ok(FlutterSearch {
        time_domain,
        time_domain_frequency: freq,
        eigen,
        rel_difference,
        runs,
    })
}

/// The eigen analysis's flutter onset over the same ratios of the reference speed.
fn eigen_flutter_ratio(sc: &Scenario, from: f64, to: f64) -> Result<Option<f64>, Error> {
    let search = crate::stability::SearchOptions {
        from_ratio: from,
        to_ratio: to,
        ..Default::default()
    };
    let st = crate::sweep::analyze(sc, &search, false)?;
    Ok(st.first_flutter().and_then(|f| f.speed_ratio))
}

// ---------------------------------------------------------------------------------------------
// `validate` for every model: ERA on a simulated free response against the assembled roots.
//
// ERA sees the coordinates and rates with the neutral rigid-body part projected out. The free
// response starts from every observable root's eigenvector at once (unless the scenario gives
// `[initial]` or gusts), each equally visible. A root the signals cannot see (its eigenvector
// has no coordinate or rate part, like the lag state of a coordinate no lag term acts on) is
// reported as unobservable, not checked, and not counted in the ERA order. A root this very
// response cannot show to well within its tolerance (its Cramer-Rao bound, see
// `ValidateOptions::margin`) is reported as not identifiable and not graded.
// ---------------------------------------------------------------------------------------------

/// What the free response is made of: each non-zero root with its eigenvector, its shape in
/// the monitored signals C v, and how much of it they see (||C v|| for unit ||v||).
struct RootSignal {
    label: String,
    lambda: C64,
    v: DVector<C64>,
    cv: DVector<C64>,
    visibility: f64,
}

/// A root whose visibility is below this fraction of the most visible one is not observable
/// in the coordinates and rates (e.g. the lag state of a coordinate no lag term acts on).
const UNOBSERVABLE: f64 = 1e-8;

/// The noise the identification's error is predicted for, relative to the response's RMS:
/// the validate runs' integration tolerance (rtol 1e-11).
const INTEGRATION_NOISE: f64 = 1e-11;

/// The error of an eigenvector (`kind` "" or "left ") that inverse iteration could not find.
fn no_eigenvector(p: &Prepared, kind: &str, lambda: C64) -> NumericError {
    NumericError::Eigen {
        speed: p.speed,
        detail: format!(
            "no {kind}eigenvector for the root {:.6}{:+.6}i",
            lambda.re, lambda.im
        ),
    }
}

fn root_signals(p: &Prepared, roots: &[Root]) -> Result<Vec<RootSignal>, Error> {
    let a = p.sys.motion();
    let nm = a.nrows();
    let (c, _) = p.monitor();
    let c = c.columns(0, nm).map(|x| C64::new(x, 0.0));
    let mut out = Vec::new();
    for r in roots.iter().filter(|r| r.kind != RootKind::Zero) {
        let v = eigenvector(&a, r.lambda).ok_or_else(|| no_eigenvector(p, "", r.lambda))?;
        let cv = &c * &v;
        let visibility = cv.norm();
        out.push(RootSignal {
            label: r.label.clone(),
            lambda: r.lambda,
            v,
            cv,
            visibility,
        });
    }
    Ok(out)
}

/// Sum of the real parts of the observable roots' eigenvectors (one per conjugate pair), each
/// scaled to unit size in the signals, then all scaled so that the largest coordinate is 0.01
/// (model units): a disturbance that shows every observable root equally.
fn modal_initial(signals: &[&RootSignal], n: usize, total: usize) -> DVector<f64> {
    let mut x = DVector::zeros(total);
    for s in signals
        .iter()
        .filter(|s| s.lambda.im >= 0.0 && s.visibility > 0.0)
    {
        for (i, c) in s.v.iter().enumerate() {
            x[i] += c.re / s.visibility;
        }
    }
    let peak = x.rows(0, n).amax();
    if peak > 0.0 { x * (0.01 / peak) } else { x }
}

/// The disturbance [`validate`] starts a model file's free response from when the scenario
/// gives none: every observable root at once, equally visible ([`modal_initial`]).
pub(crate) fn default_excitation(p: &Prepared) -> Result<DVector<f64>, Error> {
    let roots = ga::labelled_roots(p.model.as_ref(), p.density, p.speed)?;
    let signals = root_signals(p, &roots)?;
    let (seen, _) = by_visibility(&signals);
    Ok(modal_initial(&seen, p.model.n(), p.sys.states()))
}

/// The roots the signals show (visibility above [`UNOBSERVABLE`] of the most visible one's)
/// and those they do not.
fn by_visibility(signals: &[RootSignal]) -> (Vec<&RootSignal>, Vec<&RootSignal>) {
    let most = signals.iter().map(|s| s.visibility).fold(0.0, f64::max);
    signals
        .iter()
        .partition(|s| s.visibility > UNOBSERVABLE * most)
}

/// Each root's part of the monitored signals at the window's start, b = C v c with
/// c = u^T x(t_0) / u^T v (u the left eigenvector, a right one of A^T): y(t) = sum b e^(s (t - t_0)).
fn modal_parts(
    p: &Prepared,
    signals: &[&RootSignal],
    x_start: &DVector<f64>,
) -> Result<Vec<DVector<C64>>, Error> {
    let at = p.sys.motion().transpose();
    let x = x_start.rows(0, at.nrows()).map(|v| C64::new(v, 0.0));
    let mut out = Vec::with_capacity(signals.len());
    for s in signals {
        let u = eigenvector(&at, s.lambda).ok_or_else(|| no_eigenvector(p, "left ", s.lambda))?;
        let coef = (u.transpose() * &x)[0] / (u.transpose() * &s.v)[0];
        out.push(&s.cv * coef);
    }
    Ok(out)
}

/// The Cramer-Rao bound on each root's relative error, |delta s| / |s|, for identifying the
/// response y(t_k) = sum_i b_i e^(s_i (t_k - t_0)) (conjugate pairs: 2 Re) from samples at
/// `t` with white noise of standard deviation `sigma` on every channel, the s_i and all of
/// b_i unknown (ERA knows neither the roots nor their shapes). It accounts for how strongly
/// each root is excited, how fast it fades, and how close its neighbours are.
fn predicted_errors(
    parts: &[DVector<C64>],
    signals: &[&RootSignal],
    t: &[f64],
    sigma: f64,
) -> Vec<f64> {
    let ch = parts.first().map_or(0, |b| b.len());
    let rows = t.len() * ch;
    // Columns: per root, d/ds (re[, im]) then d/db_j (re[, im]); conjugates share their partner's.
    let mut cols: Vec<DVector<f64>> = Vec::new();
    let mut lam_cols: Vec<Option<(usize, usize)>> = Vec::with_capacity(parts.len());
    for (b, s) in parts.iter().zip(signals) {
        if s.lambda.im < 0.0 {
            lam_cols.push(None);
            continue;
        }
        let complex = s.lambda.im > 0.0;
        let k = if complex { 2.0 } else { 1.0 };
        let e: Vec<C64> = t.iter().map(|tk| (s.lambda * (tk - t[0])).exp()).collect();
        let col = |f: &dyn Fn(usize, usize) -> C64, imag: bool| -> DVector<f64> {
            DVector::from_fn(rows, |r, _| {
                let z = f(r / ch, r % ch);
                k * if imag { -z.im } else { z.re }
            })
        };
        let first = cols.len();
        let dlam = |kk: usize, j: usize| b[j] * e[kk] * (t[kk] - t[0]);
        cols.push(col(&dlam, false));
        if complex {
            cols.push(col(&dlam, true));
        }
        lam_cols.push(Some((first, cols.len() - first)));
        for j in 0..ch {
            let db = |kk: usize, jj: usize| if jj == j { e[kk] } else { C64::new(0.0, 0.0) };
            cols.push(col(&db, false));
            if complex {
                cols.push(col(&db, true));
            }
        }
    }
    let np = cols.len();
    let norms: Vec<f64> = cols
        .iter()
        .map(|c| c.norm().max(f64::MIN_POSITIVE))
        .collect();
    let mut f = DMatrix::<f64>::zeros(np, np);
    for i in 0..np {
        for j in i..np {
            let v = cols[i].dot(&cols[j]) / (norms[i] * norms[j]);
            f[(i, j)] = v;
            f[(j, i)] = v;
        }
        // A floor on the scaled information: a direction the data cannot tell apart gets a
        // variance of about 1e13 in scaled units, not an infinite or negative one.
        f[(i, i)] += 1e-13;
    }
    let inv = f.cholesky().map(|c| c.inverse());
    let mut out = vec![f64::INFINITY; parts.len()];
    for (i, s) in signals.iter().enumerate() {
        let idx = if s.lambda.im < 0.0 {
            signals.iter().position(|o| {
                o.lambda.im > 0.0 && (o.lambda.conj() - s.lambda).norm() <= 1e-9 * s.lambda.norm()
            })
        } else {
            Some(i)
        };
        if let (Some(inv), Some(Some((c0, nc)))) = (&inv, idx.map(|x| lam_cols[x])) {
            let var: f64 = (c0..c0 + nc)
                .map(|c| inv[(c, c)] / (norms[c] * norms[c]))
                .sum();
            out[i] = sigma * var.sqrt() / s.lambda.norm();
        }
    }
    out
}

/// Collects the monitored signals from `from_t` on.
struct Collect<'a> {
    p: &'a Prepared,
    from_t: f64,
    t: Vec<f64>,
    y: Vec<Vec<f64>>,
    /// The state at the window's first sample.
    x_start: Option<DVector<f64>>,
}

impl Observer for Collect<'_> {
    fn chunk(&mut self, _t_s: &[f64], _values: &[f64], _channels: usize) -> Result<(), Error> {
        Ok(())
    }
    fn state(&mut self, t_s: f64, x: &DVector<f64>) -> Result<(), Error> {
        if t_s >= self.from_t - 1e-12 {
            if self.x_start.is_none() {
                self.x_start = Some(x.clone());
            }
            self.t.push(t_s);
            self.y
                .push((self.p.monitor().0 * x).iter().copied().collect());
        }
        Ok(())
    }
    fn wants_state(&self) -> bool {
        true
    }
}

/// How far ERA's `n` samples `dt0` apart are decimated: a rule of its own, speed against aliasing.
fn decimation(roots: &[Root], n: usize, dt0: f64) -> usize {
    // Decimate to about 320 samples (small Hankel matrices), but keep |s| dt <= 1 for the
    // fastest root: ERA cannot tell s from s + 2 pi i / dt.
    let fastest = roots.iter().map(|r| r.lambda.norm()).fold(0.0, f64::max);
    let alias_cap = if fastest > 0.0 {
        (1.0 / (fastest * dt0)).floor().max(1.0) as usize
    } else {
        usize::MAX
    };
    (n / 320).clamp(1, alias_cap)
}

/// ERA's Hankel block rows for the decimated `outputs` (None: square), identifying `order` roots.
fn hankel_block_rows(outputs: &[Vec<f64>], order: usize) -> Option<usize> {
    // A fast root caps the decimation, and a square Hankel of 2000 samples costs a 1700 x 1700
    // SVD (40 s); past 400 samples a wide one of about 400 scalar rows keeps it to about a second.
    let channels = outputs.first().map_or(1, |y| y.len()).max(1);
    (outputs.len() > 400).then(|| (400 / channels).max(order.div_ceil(channels) + 2))
}

/// Simulates the model's free response (after its gusts) and identifies its roots.
pub fn validate(sc: &Scenario, opts: &ValidateOptions) -> Result<Validation, Error> {
    opts.check()?;
    let model = &sc.plant.model;
    let mut p = sg::prepare(sc)?;
    let roots = ga::labelled_roots(model.as_ref(), p.density, p.speed)?;
    let signals = root_signals(&p, &roots)?;
    let (seen, hidden) = by_visibility(&signals);
    if sc.excites_nothing() {
        p.x0 = modal_initial(&seen, model.n(), p.sys.states());
    }
    let (t0, run_sc) = free_response_run(sc, p.speed, opts)?;
    let mut col = Collect {
        p: &p,
        from_t: t0,
        t: Vec::new(),
        y: Vec::new(),
        x_start: None,
    };
    sg::run_prepared(&run_sc, &p, &mut [&mut col], &mut |_| {})?;
    let (t, y) = (col.t, col.y);
    let n = y.len();
    let order = seen.len();
    if n < 60.max(2 * order + 8) {
        return Err(NumericError::Other(format!("only {n} free-response samples before the amplitude limit; too few to identify {order} roots")).into());
    }
    let x_start = col
        .x_start
        .as_ref()
        .ok_or_else(|| NumericError::Other("no free-response sample in the window".into()))?;
    let parts = modal_parts(&p, &seen, x_start)?;
    let dt0 = 1.0 / sc.simulation.output_rate_hz;
    let q = decimation(&roots, n, dt0);
    let rms = (y.iter().flatten().map(|v| v * v).sum::<f64>()
        / (y.len() * y[0].len()).max(1) as f64)
        .sqrt();
    let outputs: Vec<Vec<f64>> = y.into_iter().step_by(q).collect();
    let td: Vec<f64> = t.iter().copied().step_by(q).collect();
    let predicted = predicted_errors(&parts, &seen, &td, INTEGRATION_NOISE * rms);
    let block_rows = hankel_block_rows(&outputs, order);
    let id = sysid::era_shaped(&outputs, q as f64 * dt0, order, block_rows)?;
    let window_len = t[n - 1] - t[0];
    let named: Vec<(String, C64)> = seen.iter().map(|r| (r.label.clone(), r.lambda)).collect();
    let (modes, unidentifiable) =
        check_roots(&named, Some(&predicted), &id.poles, window_len, opts)?;
    let names = model
        .dofs
        .iter()
        .cloned()
        .chain(model.dofs.iter().map(|d| format!("{d}_rate")))
        .collect();
    Ok(Validation {
        pass: !modes.is_empty() && modes.iter().all(|m| m.pass),
        speed: p.speed,
        speed_ratio: model.reference_speed.map(|r| p.speed / r),
        units: model.units,
        window: [t[0], t[n - 1]],
        samples: outputs.len(),
        signals: names,
        reference: model.reference_symbol,
        modes,
        unobservable: hidden
            .iter()
            .map(|s| crate::ident::validate::Unobserved {
                label: s.label.clone(),
                eigen: s.lambda.into(),
            })
            .collect(),
        unidentifiable,
        margin: opts.margin,
    })
}
