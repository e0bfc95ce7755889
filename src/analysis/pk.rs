//! p-k flutter analysis of the paper aircraft in the frequency domain: a lift-deficiency
//! function C(k) (Theodorsen's, a rational approximation, or 1) on the wing's circulatory lift,
//! iterated per mode until k = omega tau is a fixed point.
//!
//! D(s; k) = M s^2 + (B_nc + B_can + C(k) B_c) s + (K_s + K_can + C(k) K_c) (MODEL.md), with
//! tau = b l / (V cos Lambda): for a root s of det D(s; k) = 0 (Newton from the previous speed's
//! root), k <- |Im s| tau until |dk| <= 1e-10. At zero damping the p-k root is exact, so the
//! flutter point is exact for the C(k) used.

use nalgebra::{Complex, Matrix3};
use serde::Serialize;

use crate::error::NumericError;
use crate::model::Model;
use crate::model::paper::AeroSplit;

pub type C64 = Complex<f64>;

/// Search settings: speeds as ratios of V_DC.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PkOptions {
    /// Lowest V/V_DC, default 0.1.
    pub from_ratio: f64,
    /// Highest V/V_DC, default 3.0.
    pub to_ratio: f64,
    /// Speed steps before bisection, default 600.
    pub steps: usize,
    /// Fixed-point tolerance on k, default 1e-10.
    pub k_tol: f64,
}

impl Default for PkOptions {
    fn default() -> Self {
        PkOptions {
            from_ratio: 0.1,
            to_ratio: 3.0,
            steps: 600,
            k_tol: 1e-10,
        }
    }
}

/// The lift deficiency function p-k takes for aerodynamics `theory`: Theodorsen's C(k) when
/// unsteady, C = 1 when quasi-steady.
pub fn lift_deficiency(theory: &crate::aero::Theory) -> fn(f64) -> C64 {
    if theory.is_unsteady() {
        crate::aero::theodorsen
    } else {
        |_| C64::new(1.0, 0.0)
    }
}

/// A p-k flutter crossing.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PkFlutter {
    pub speed_ratio: f64,
    /// V [ft/s | m/s]
    pub speed: f64,
    /// omega [rad/s]
    pub frequency: f64,
    /// k = omega tau, tau = b l / (V cos Lambda) (normal flow: what C(k) takes).
    pub reduced_frequency: f64,
    /// The paper's k = omega b l / V.
    pub reduced_frequency_paper: f64,
    /// C(k) at the crossing.
    pub c_re: f64,
    pub c_im: f64,
    pub mode: String,
    /// true: stable below, unstable above.
    pub onset: bool,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PkResult {
    pub v_dc: f64,
    pub flutter: Vec<PkFlutter>,
    pub searched: [f64; 2],
}

/// The p-k problem of one aircraft at one speed.
struct AtSpeed {
    m: Matrix3<f64>,
    b_qs: Matrix3<f64>,
    b_c: Matrix3<f64>,
    k_qs: Matrix3<f64>,
    k_c: Matrix3<f64>,
    tau: f64,
}

impl AtSpeed {
    fn new(model: &Model, v: f64) -> Self {
        let a = &model.aircraft;
        let s = AeroSplit::new(a, &model.derived, v);
        AtSpeed {
            m: crate::model::paper::mass_matrix(a, &model.derived),
            b_qs: s.b_nc + s.b_can,
            b_c: s.b_c,
            k_qs: s.k_s + s.k_can,
            k_c: s.k_c,
            tau: a.semichord * a.semi_span_len / (v * model.derived.c),
        }
    }

    /// det D(s) = det(M s^2 + (B_qs + C B_c) s + K_qs + C K_c), with `b` = B_qs + C B_c and
    /// `kc` = C K_c formed once per C ([`Self::at_c`]).
    fn det(&self, s: C64, (b, kc): &(Matrix3<C64>, Matrix3<C64>)) -> C64 {
        let s2 = s * s;
        let d = Matrix3::from_fn(|i, j| {
            s2 * self.m[(i, j)] + s * b[(i, j)] + self.k_qs[(i, j)] + kc[(i, j)]
        });
        d.determinant()
    }

    fn at_c(&self, ck: C64) -> (Matrix3<C64>, Matrix3<C64>) {
        (
            Matrix3::from_fn(|i, j| self.b_qs[(i, j)] + ck * self.b_c[(i, j)]),
            Matrix3::from_fn(|i, j| ck * self.k_c[(i, j)]),
        )
    }

    /// The root of det D(s; C) = 0 near `s0` at fixed C (Newton).
    fn newton(&self, s0: C64, ck: C64) -> Option<C64> {
        let c_terms = self.at_c(ck);
        let mut s = s0;
        // Magnitudes as sqrt(norm_sqr), not norm (hypot): hypot was 30 % of p-k.
        let size = |z: C64| z.norm_sqr().sqrt();
        for _ in 0..60 {
            let f = self.det(s, &c_terms);
            let h = 1e-7 * (1.0 + size(s));
            let df = (self.det(s + h, &c_terms) - self.det(s - h, &c_terms)) / (2.0 * h);
            if (df.re == 0.0 && df.im == 0.0) || !(df.re.is_finite() && df.im.is_finite()) {
                return None;
            }
            let ds = f / df;
            s -= ds;
            if size(ds) <= 1e-14 * (1.0 + size(s)) {
                break;
            }
        }
        (s.re.is_finite() && s.im.is_finite()).then_some(s)
    }

    /// The root near `s0` with k a fixed point of k = |Im s| tau, by the secant method on
    /// h(k) = |Im s(k)| tau - k (plain fixed-point iteration can cycle at low damping).
    fn solve(
        &self,
        s0: C64,
        c_of_k: &dyn Fn(f64) -> C64,
        k_tol: f64,
        v: f64,
    ) -> Result<C64, NumericError> {
        let fail = |why: &str| NumericError::Eigen {
            speed: v,
            detail: format!(
                "p-k: {why} from s = {} {} {}i",
                crate::io::short_number(s0.re),
                if s0.im < 0.0 { '-' } else { '+' },
                crate::io::short_number(s0.im.abs())
            ),
        };
        let root = |k: f64, s: C64| {
            self.newton(s, c_of_k(k))
                .ok_or_else(|| fail("singular Newton step"))
        };
        let mut k0 = s0.im.abs() * self.tau;
        let mut s = root(k0, s0)?;
        let mut h0 = s.im.abs() * self.tau - k0;
        if h0.abs() <= k_tol {
            return Ok(s);
        }
        let mut k1 = k0 + h0;
        for _ in 0..100 {
            s = root(k1, s)?;
            let h1 = s.im.abs() * self.tau - k1;
            if h1.abs() <= k_tol {
                return Ok(s);
            }
            let dk = if (h1 - h0).abs() > 0.0 {
                -h1 * (k1 - k0) / (h1 - h0)
            } else {
                h1
            };
            (k0, h0) = (k1, h1);
            k1 = (k1 + dk).max(0.0);
        }
        Err(fail("k did not converge in 100 secant steps"))
    }
}

/// Flutter crossings of the oscillatory modes from `opts.from_ratio` to `opts.to_ratio` V_DC,
/// each bisected to 1e-12 in V/V_DC. Modes start from the quasi-steady roots at the lowest
/// speed (labels `pitch`, `bending`) and are carried from speed to speed.
pub fn flutter(
    model: &Model,
    c_of_k: &dyn Fn(f64) -> C64,
    opts: &PkOptions,
) -> Result<PkResult, NumericError> {
    let roots = crate::eigen::labelled_roots(model, opts.from_ratio).ok_or_else(|| {
        NumericError::Eigen {
            speed: opts.from_ratio * model.v_dc,
            detail: "no starting roots".into(),
        }
    })?;
    let mut modes: Vec<(String, C64)> = roots
        .iter()
        .filter(|r| r.lambda.im > 1e-6 && r.shape.is_some())
        .map(|r| (r.label.name().to_string(), r.lambda))
        .collect();
    let pk = PkTrack {
        model,
        c_of_k,
        k_tol: opts.k_tol,
    };
    for m in modes.iter_mut() {
        m.1 = pk.solve_at(opts.from_ratio, m.1)?;
    }
    let steps = opts.steps.max(2);
    let mut flutter = Vec::new();
    let mut r_prev = opts.from_ratio;
    for i in 1..=steps {
        let r = opts.from_ratio + (opts.to_ratio - opts.from_ratio) * i as f64 / steps as f64;
        for (label, s_prev) in modes.iter_mut() {
            if s_prev.im.abs() <= 1e-6 * s_prev.norm().max(1e-300) {
                // The mode became aperiodic (a pair of real roots): no flutter past here.
                continue;
            }
            let s = match pk.solve_at(r, *s_prev) {
                Ok(s) => s,
                // Near the real axis the oscillatory root ceases to exist: stop tracking it.
                Err(_) if s_prev.im.abs() * AtSpeed::new(model, pk.speed(r)).tau < 1e-3 => {
                    *s_prev = C64::new(s_prev.re, 0.0);
                    continue;
                }
                Err(e) => return Err(e),
            };
            if (s_prev.re < 0.0) != (s.re < 0.0)
                && let Some(f) = pk.crossing(r_prev, r, *s_prev, label)?
            {
                flutter.push(f);
            }
            *s_prev = s;
        }
        r_prev = r;
    }
    flutter.sort_by(|a, b| a.speed_ratio.total_cmp(&b.speed_ratio));
    Ok(PkResult {
        v_dc: model.v_dc,
        flutter,
        searched: [opts.from_ratio, opts.to_ratio],
    })
}

/// The p-k problem of a model and a lift-deficiency function C(k), solved at any V/V_DC.
struct PkTrack<'a> {
    model: &'a Model,
    c_of_k: &'a dyn Fn(f64) -> C64,
    k_tol: f64,
}

impl PkTrack<'_> {
    fn speed(&self, r: f64) -> f64 {
        r * self.model.v_dc
    }

    /// The p-k root at V/V_DC = `r`, from `s0`.
    fn solve_at(&self, r: f64, s0: C64) -> Result<C64, NumericError> {
        AtSpeed::new(self.model, self.speed(r)).solve(s0, self.c_of_k, self.k_tol, self.speed(r))
    }

    /// The crossing of mode `label` between V/V_DC `lo` (root `s_lo`) and `hi`, bisected to
    /// 1e-12 in V/V_DC with each midpoint solved from the lower end's root. None for a crossing
    /// at zero frequency (k below 1e-6): a real root, not flutter (the neutral rigid-body root
    /// at s = 0 wanders across the axis by rounding).
    fn crossing(
        &self,
        mut lo: f64,
        mut hi: f64,
        mut s_lo: C64,
        label: &str,
    ) -> Result<Option<PkFlutter>, NumericError> {
        let below = s_lo.re < 0.0;
        // A root with no frequency left is a real root going through s = 0, where det D(s) of the
        // free-free aircraft is singular (its neutral rigid-body roots): Newton may fail there,
        // and the crossing is not flutter either way.
        let real =
            |r: f64, s: C64| s.im.abs() * AtSpeed::new(self.model, self.speed(r)).tau <= 1e-6;
        while hi - lo > 1e-12 * hi {
            let mid = 0.5 * (lo + hi);
            let sm = match self.solve_at(mid, s_lo) {
                Ok(sm) => sm,
                Err(_) if real(mid, s_lo) => return Ok(None),
                Err(e) => return Err(e),
            };
            if (sm.re < 0.0) == below {
                lo = mid;
                s_lo = sm;
            } else {
                hi = mid;
            }
        }
        let rc = 0.5 * (lo + hi);
        let sc = match self.solve_at(rc, s_lo) {
            Ok(sc) => sc,
            Err(_) if real(rc, s_lo) => return Ok(None),
            Err(e) => return Err(e),
        };
        if real(rc, sc) {
            return Ok(None);
        }
        let at = AtSpeed::new(self.model, self.speed(rc));
        let k = sc.im.abs() * at.tau;
        let ck = (self.c_of_k)(k);
        let a = &self.model.aircraft;
        Ok(Some(PkFlutter {
            speed_ratio: rc,
            speed: self.speed(rc),
            frequency: sc.im.abs(),
            reduced_frequency: k,
            reduced_frequency_paper: sc.im.abs() * a.semichord * a.semi_span_len / self.speed(rc),
            c_re: ck.re,
            c_im: ck.im,
            mode: label.to_string(),
            onset: below,
        }))
    }
}
