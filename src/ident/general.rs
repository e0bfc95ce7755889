//! `validate` for model files: ERA on a simulated free response against the assembled roots.
//!
//! The free response starts from every non-zero root's eigenvector at once (unless the scenario
//! gives `[initial]` or gusts), so each root is in the signal with the same displacement
//! amplitude; ERA sees the coordinates and rates with the neutral rigid-body part projected out.

use nalgebra::DVector;

use crate::analysis::general::{self as ga, C64, GRoot, RootKind};
use crate::error::{Error, NumericError};
use crate::model::SecondOrder;
use crate::scenario::{Plant, Scenario};
use crate::sim::general::{self as sg, Observer, Prepared};
use crate::sysid;
use crate::validate::{ValidateOptions, Validation, check_roots, gusts_end};

/// The motion state of root `r` (conjugate pairs: its real part), coordinates scaled to 1:
/// [phi; s phi; s phi / (s + r_j) per lag pole], the eigenvector of the assembled A.
fn eigenstate(so: &SecondOrder, r: &GRoot, total: usize) -> DVector<f64> {
    let n = so.n();
    let s = r.lambda;
    let mut x = DVector::zeros(total);
    for (i, phi) in r.shape.iter().enumerate() {
        x[i] = phi.re;
        x[n + i] = (s * phi).re;
        for (j, lag) in so.lags.iter().enumerate() {
            x[2 * n + j * n + i] = (s * phi / (s + C64::new(lag.rate_1_s, 0.0))).re;
        }
    }
    x
}

/// Sum of the eigenstates of every non-zero root (one per conjugate pair), scaled so that the
/// largest coordinate is 0.01 (model units): a disturbance that excites every root.
pub fn modal_initial(so: &SecondOrder, roots: &[GRoot], total: usize) -> DVector<f64> {
    let mut x = DVector::zeros(total);
    for r in roots.iter().filter(|r| r.kind != RootKind::Zero && r.lambda.im >= 0.0) {
        x += eigenstate(so, r, total);
    }
    let peak = x.rows(0, so.n()).amax();
    if peak > 0.0 { x * (0.01 / peak) } else { x }
}

/// Collects the monitored signals from `from_t` on.
struct Collect<'a> {
    p: &'a Prepared<'a>,
    from_t: f64,
    t: Vec<f64>,
    y: Vec<Vec<f64>>,
}

impl Observer for Collect<'_> {
    fn chunk(&mut self, _t_s: &[f64], _values: &[f64], _channels: usize) -> Result<(), Error> {
        Ok(())
    }
    fn state(&mut self, t_s: f64, x: &DVector<f64>) -> Result<(), Error> {
        if t_s >= self.from_t - 1e-12 {
            self.t.push(t_s);
            self.y.push((self.p.monitor().0 * x).iter().copied().collect());
        }
        Ok(())
    }
}

/// Simulates the model file's free response (after its gusts) and identifies its roots.
pub fn validate(sc: &Scenario, opts: &ValidateOptions) -> Result<Validation, Error> {
    let Plant::File { model, .. } = &sc.plant else {
        return Err(Error::Usage("ident::general validates model files; the paper aircraft has its own path".into()));
    };
    let mut p = sg::prepare(sc)?;
    let (so, _) = ga::system_at(model.as_ref(), p.density, p.speed)?;
    let roots = ga::labelled_roots(model.as_ref(), p.density, p.speed)?;
    if sc.gusts.is_empty() && p.x0.iter().all(|v| *v == 0.0) {
        p.x0 = modal_initial(&so, &roots, p.sys.states());
    }
    let t0 = gusts_end(sc, p.speed)?;
    let mut run_sc = sc.clone();
    run_sc.simulation.duration_s = t0 + opts.window_s;
    run_sc.simulation.rtol = sc.simulation.rtol.min(1e-11);
    run_sc.simulation.atol = sc.simulation.atol.min(1e-15);
    run_sc.detection.stop_on_growth = false;
    let mut col = Collect { p: &p, from_t: t0, t: Vec::new(), y: Vec::new() };
    sg::run(&run_sc, &p, &mut [&mut col], &mut |_| {})?;
    let (t, y) = (col.t, col.y);
    let n = y.len();
    let order = p.monitor().1;
    if n < 60.max(2 * order + 8) {
        return Err(NumericError::Other(format!("only {n} free-response samples before the amplitude limit; too few to identify {order} roots")).into());
    }
    // Decimate to about 320 samples (small Hankel matrices), but keep |s| dt <= 1 for the
    // fastest root: ERA cannot tell s from s + 2 pi i / dt.
    let dt0 = 1.0 / sc.simulation.output_rate_hz;
    let fastest = roots.iter().map(|r| r.lambda.norm()).fold(0.0, f64::max);
    let alias_cap = if fastest > 0.0 { (1.0 / (fastest * dt0)).floor().max(1.0) as usize } else { usize::MAX };
    let q = (n / 320).clamp(1, alias_cap);
    let outputs: Vec<Vec<f64>> = y.into_iter().step_by(q).collect();
    let id = sysid::era(&outputs, q as f64 * dt0, order)?;
    let window_len = t[n - 1] - t[0];
    let named: Vec<(String, C64)> = roots.iter().filter(|r| r.kind != RootKind::Zero).map(|r| (r.label.clone(), r.lambda)).collect();
    let modes = check_roots(&named, &id.poles, window_len, opts)?;
    let names = model.dofs.iter().cloned().chain(model.dofs.iter().map(|d| format!("{d}_rate"))).collect();
    Ok(Validation {
        pass: modes.iter().all(|m| m.pass),
        speed: p.speed,
        speed_ratio: model.reference_speed.map(|r| p.speed / r),
        units: model.units,
        window: [t[0], t[n - 1]],
        samples: outputs.len(),
        signals: names,
        reference: "V_ref",
        modes,
    })
}
