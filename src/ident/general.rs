//! `validate` for model files: ERA on a simulated free response against the assembled roots.
//!
//! ERA sees the coordinates and rates with the neutral rigid-body part projected out. The free
//! response starts from every observable root's eigenvector at once (unless the scenario gives
//! `[initial]` or gusts), each equally visible. A root the signals cannot see (its eigenvector
//! has no coordinate or rate part, like the lag state of a coordinate no lag term acts on) is
//! reported as unobservable, not checked, and not counted in the ERA order. A root this very
//! response cannot show to well within its tolerance (its Cramer-Rao bound, see
//! `ValidateOptions::margin`) is reported as not identifiable and not graded.

use nalgebra::{DMatrix, DVector};

use crate::analysis::general::{self as ga, C64, Root, RootKind};
use crate::error::{Error, NumericError};
use crate::ident::validate::{ValidateOptions, Validation, check_roots, free_response_run};
use crate::model::Aeroelastic;
use crate::observe::Observer;
use crate::scenario::Scenario;
use crate::simulate::{self as sg, Prepared};
use crate::sysid::{self, eigenvector};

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

fn root_signals(p: &Prepared, roots: &[Root]) -> Result<Vec<RootSignal>, Error> {
    let a = p.sys.motion();
    let nm = a.nrows();
    let (c, _) = p.monitor();
    let c = c.columns(0, nm).map(|x| C64::new(x, 0.0));
    let mut out = Vec::new();
    for r in roots.iter().filter(|r| r.kind != RootKind::Zero) {
        let v = eigenvector(&a, r.lambda).ok_or_else(|| NumericError::Eigen {
            speed: p.speed,
            detail: format!(
                "no eigenvector for the root {:.6}{:+.6}i",
                r.lambda.re, r.lambda.im
            ),
        })?;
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
        let u = eigenvector(&at, s.lambda).ok_or_else(|| NumericError::Eigen {
            speed: p.speed,
            detail: format!(
                "no left eigenvector for the root {:.6}{:+.6}i",
                s.lambda.re, s.lambda.im
            ),
        })?;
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

/// Simulates the model's free response (after its gusts) and identifies its roots.
pub fn validate(sc: &Scenario, opts: &ValidateOptions) -> Result<Validation, Error> {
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
    // Decimate to about 320 samples (small Hankel matrices), but keep |s| dt <= 1 for the
    // fastest root: ERA cannot tell s from s + 2 pi i / dt.
    let dt0 = 1.0 / sc.simulation.output_rate_hz;
    let fastest = roots.iter().map(|r| r.lambda.norm()).fold(0.0, f64::max);
    let alias_cap = if fastest > 0.0 {
        (1.0 / (fastest * dt0)).floor().max(1.0) as usize
    } else {
        usize::MAX
    };
    let q = (n / 320).clamp(1, alias_cap);
    let rms = (y.iter().flatten().map(|v| v * v).sum::<f64>()
        / (y.len() * y[0].len()).max(1) as f64)
        .sqrt();
    let outputs: Vec<Vec<f64>> = y.into_iter().step_by(q).collect();
    let td: Vec<f64> = t.iter().copied().step_by(q).collect();
    let predicted = predicted_errors(&parts, &seen, &td, INTEGRATION_NOISE * rms);
    // A fast root caps the decimation, and a square Hankel of 2000 samples costs a 1700 x 1700
    // SVD (40 s); past 400 samples a wide one of about 400 scalar rows keeps it to about a second.
    let channels = outputs.first().map_or(1, |y| y.len()).max(1);
    let block_rows =
        (outputs.len() > 400).then(|| (400 / channels).max(order.div_ceil(channels) + 2));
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
