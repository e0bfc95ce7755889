//! Unsteady aerodynamics: Theodorsen's C(k), Wagner/Kussner exponential approximations and their rational (lag-state) forms.

use nalgebra::Complex;

pub type C64 = Complex<f64>;

/// R.T. Jones's two-term Wagner function: phi(s) = 1 - A1 e^{-b1 s} - A2 e^{-b2 s}, as (A_j, b_j).
pub const JONES_WAGNER: [(f64, f64); 2] = [(0.165, 0.0455), (0.335, 0.3)];
/// Kussner's function psi(s) = 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}, as (a_j, b_j).
pub const KUSSNER: [(f64, f64); 2] = [(0.5, 0.13), (0.5, 1.0)];

/// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the Hankel
/// functions of the second kind (Bessel functions from puruspe); C(0) = 1, C(inf) = 1/2.
pub fn theodorsen(k: f64) -> C64 {
    if k <= 0.0 {
        return C64::new(1.0, 0.0);
    }
    if k > 1e8 {
        return C64::new(0.5, 0.0);
    }
    let h0 = C64::new(puruspe::Jn(0, k), -puruspe::Yn(0, k));
    let h1 = C64::new(puruspe::Jn(1, k), -puruspe::Yn(1, k));
    h1 / (h1 + C64::new(0.0, 1.0) * h0)
}

/// The lift-deficiency function of a Wagner approximation at reduced Laplace variable p:
/// C(p) = (1 - sum A_j) + sum A_j b_j / (p + b_j); C(ik) is its frequency response.
pub fn wagner_rational(terms: &[(f64, f64)], p: C64) -> C64 {
    let direct = 1.0 - terms.iter().map(|t| t.0).sum::<f64>();
    terms
        .iter()
        .fold(C64::new(direct, 0.0), |acc, &(a, b)| acc + a * b / (p + b))
}

/// The Wagner step response phi(s) = 1 - sum A_j e^{-b_j s} (s in semichords travelled).
pub fn wagner_step(terms: &[(f64, f64)], s: f64) -> f64 {
    1.0 - terms.iter().map(|&(a, b)| a * (-b * s).exp()).sum::<f64>()
}

/// Which aerodynamic theory the paper aircraft flies with (`[aerodynamics]` in a scenario).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "theory")]
pub enum Theory {
    /// C(k) = 1, the paper's (default).
    #[default]
    QuasiSteady,
    /// Wagner lag states on the wing's circulatory lift, Kussner on its share of the gust force.
    Unsteady {
        /// (A_j, b_j), default [`JONES_WAGNER`].
        wagner: Vec<(f64, f64)>,
        /// (a_j, b_j), default [`KUSSNER`].
        kussner: Vec<(f64, f64)>,
    },
}

impl Theory {
    pub fn is_unsteady(&self) -> bool {
        matches!(self, Theory::Unsteady { .. })
    }

    pub fn name(&self) -> &'static str {
        match self {
            Theory::QuasiSteady => "quasi-steady",
            Theory::Unsteady { .. } => "unsteady",
        }
    }
}

/// A rational approximation of Theodorsen's function fitted by least squares.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WagnerFit {
    /// (A_j, b_j): C(p) = 1 - sum A_j p / (p + b_j), so C(0) = 1 exactly.
    pub terms: Vec<(f64, f64)>,
    /// max |C(ik) - fit(ik)| over the fitted k range.
    pub max_error: f64,
    /// Fitted over k = 1e-3 k_max .. k_max (log-spaced, 200 points: dense where body-freedom
    /// flutter sits, k ~ 0.03).
    pub k_max: f64,
}

/// Fits `n` lag terms (n = 1..=MAX_LAGS) to Theodorsen's C(ik) for k up to `k_max`, by variable
/// projection: for given poles b_j the amplitudes A_j are linear least squares (real and
/// imaginary parts stacked); the log-poles, kept within [1e-3, 10] k_max, are improved by
/// golden-section line searches, one coordinate at a time, from log-spaced starting poles.
/// Deterministic.
pub fn fit_wagner(n: usize, k_max: f64) -> WagnerFit {
    let m = 200;
    let ks: Vec<f64> = (0..m)
        .map(|i| k_max * 10f64.powf(-3.0 * (1.0 - i as f64 / (m - 1) as f64)))
        .collect();
    let target: Vec<C64> = ks.iter().map(|&k| theodorsen(k)).collect();
    let theta = wagner_poles(n.max(1), k_max, &|theta| {
        wagner_amplitudes(&ks, &target, theta).1
    });
    let (amps, _) = wagner_amplitudes(&ks, &target, &theta);
    let mut terms: Vec<(f64, f64)> = theta
        .iter()
        .zip(amps.iter())
        .map(|(t, a)| (*a, t.exp()))
        .collect();
    terms.sort_by(|x, y| x.1.total_cmp(&y.1));
    let max_error = ks
        .iter()
        .zip(&target)
        .map(|(&k, c)| (wagner_rational(&terms, C64::new(0.0, k)) - c).norm())
        .fold(0.0, f64::max);
    WagnerFit {
        terms,
        max_error,
        k_max,
    }
}

/// For log-poles `theta` (b_j = e^theta_j), the amplitudes A_j fitting 1 - C(ik) = sum A_j p /
/// (p + b_j), p = ik, at `ks` by linear least squares (real and imaginary parts stacked), and
/// the squared residual (infinite where the fit fails).
fn wagner_amplitudes(ks: &[f64], target: &[C64], theta: &[f64]) -> (nalgebra::DVector<f64>, f64) {
    use nalgebra::{DMatrix, DVector};
    let m = ks.len();
    let mut a = DMatrix::zeros(2 * m, theta.len());
    let mut y = DVector::zeros(2 * m);
    for (i, &k) in ks.iter().enumerate() {
        let r = C64::new(1.0, 0.0) - target[i];
        y[2 * i] = r.re;
        y[2 * i + 1] = r.im;
        let p = C64::new(0.0, k);
        for (j, t) in theta.iter().enumerate() {
            let f = p / (p + t.exp());
            a[(2 * i, j)] = f.re;
            a[(2 * i + 1, j)] = f.im;
        }
    }
    match a.clone().svd(true, true).solve(&y, 1e-15) {
        Ok(x) => {
            let res = (&a * &x - &y).norm_squared();
            (x, if res.is_finite() { res } else { f64::INFINITY })
        }
        Err(_) => (DVector::zeros(theta.len()), f64::INFINITY),
    }
}

/// The `n` log-poles minimizing `residual`: from log-spaced starting poles, golden-section line
/// searches one coordinate at a time (40 sweeps at most, narrowing), the poles kept within
/// [1e-3, 10] `k_max`.
fn wagner_poles(n: usize, k_max: f64, residual: &dyn Fn(&[f64]) -> f64) -> Vec<f64> {
    let (lo, hi) = ((0.01 * k_max).ln(), (3.0 * k_max).ln());
    let mut theta: Vec<f64> = (0..n)
        .map(|j| lo + (hi - lo) * (j as f64 + 0.5) / n as f64)
        .collect();
    let mut best = residual(&theta);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for sweep in 0..40 {
        let width = 1.5 / (1.0 + sweep as f64 / 8.0);
        let before = best;
        for j in 0..n {
            let eval = |x: f64, th: &mut Vec<f64>| {
                let old = th[j];
                th[j] = x;
                let r = residual(th);
                th[j] = old;
                r
            };
            // Poles stay within [1e-3, 10] k_max: beyond, a term only mimics a p or constant term
            // and makes a stiff, spurious lag state.
            let (pmin, pmax) = ((1e-3 * k_max).ln(), (10.0 * k_max).ln());
            let (mut a, mut b) = ((theta[j] - width).max(pmin), (theta[j] + width).min(pmax));
            let mut th = theta.clone();
            for _ in 0..40 {
                let (c, d) = (b - g * (b - a), a + g * (b - a));
                if eval(c, &mut th) < eval(d, &mut th) {
                    b = d
                } else {
                    a = c
                }
            }
            let x = 0.5 * (a + b);
            let r = eval(x, &mut th);
            if r < best {
                best = r;
                theta[j] = x;
            }
        }
        if before - best <= 1e-14 * before.max(1e-300) {
            break;
        }
    }
    theta
}

/// [`fit_wagner`], computed once per (n, k_max) per process (a sweep builds many scenarios).
pub fn fit_wagner_cached(n: usize, k_max: f64) -> WagnerFit {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static CACHE: OnceLock<Mutex<HashMap<(usize, u64), WagnerFit>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let key = (n, k_max.to_bits());
    if let Some(f) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return f;
    }
    let f = fit_wagner(n, k_max);
    if let Ok(mut c) = cache.lock() {
        c.insert(key, f.clone());
    }
    f
}
