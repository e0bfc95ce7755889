//! The stability verdict every model gets ([`Critical`]), the search settings, and the paper
//! aircraft's closed-form crossings on its quartic, the oracle of the one analysis.
//!
//! With the quartic a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 of the non-zero roots (see `eigen`),
//! a root pair crosses the imaginary axis where the Hurwitz determinant
//! H3 = a1 a2 a3 - a4 a1^2 - a0 a3^2 changes sign with omega^2 = a1/a3 > 0, and a real root
//! crosses zero where a0 changes sign. Both are smooth in V, so a sweep plus bisection finds
//! every crossing, also a mode that goes unstable and restabilizes.

use serde::{Deserialize, Serialize};

use crate::eigen;
use crate::error::NumericError;
use crate::model::Model;

/// Search settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Lowest V/V_ref searched (V_DC for the paper aircraft), default 0.02.
    pub from_ratio: f64,
    /// Highest V/V_ref searched, default 3.0.
    pub to_ratio: f64,
    /// Sweep intervals before bisection, default 600.
    pub steps: usize,
    /// Relative tolerance on the crossing speed, default 1e-6 (bisection goes to 1e-9 of it).
    pub rel_tol: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            from_ratio: 0.02,
            to_ratio: 3.0,
            steps: 600,
            rel_tol: 1e-6,
        }
    }
}

/// What limits the aircraft (or any model) first: the one verdict of `stability`, `sweep` and
/// `compare`, for the paper aircraft and model files alike.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Critical {
    Flutter,
    Divergence,
    /// Unstable already at the lowest searched speed (e.g. negative static margin).
    UnstableAtLowSpeed,
    None,
}

impl Critical {
    /// What limits first, with its speed: unstable already at the lowest searched speed `low`
    /// (whatever follows), else the lower of the first flutter and divergence onsets, else
    /// none. The speeds in any one unit (V/V_DC, ft/s, m/s).
    pub fn first(
        unstable_at_low: bool,
        low: f64,
        flutter: Option<f64>,
        divergence: Option<f64>,
    ) -> (Critical, Option<f64>) {
        if unstable_at_low {
            return (Critical::UnstableAtLowSpeed, Some(low));
        }
        match (flutter, divergence) {
            (Some(f), Some(d)) if d < f => (Critical::Divergence, Some(d)),
            (Some(f), _) => (Critical::Flutter, Some(f)),
            (None, Some(d)) => (Critical::Divergence, Some(d)),
            (None, None) => (Critical::None, None),
        }
    }

    /// The JSON and CSV spelling: `flutter`, `divergence`, `unstable-at-low-speed`, `none`.
    pub fn as_str(self) -> &'static str {
        match self {
            Critical::Flutter => "flutter",
            Critical::Divergence => "divergence",
            Critical::UnstableAtLowSpeed => "unstable-at-low-speed",
            Critical::None => "none",
        }
    }

    /// In words, for tables.
    pub fn words(self) -> &'static str {
        match self {
            Critical::UnstableAtLowSpeed => "unstable at low speed",
            c => c.as_str(),
        }
    }
}

fn hurwitz3(a: &[f64; 5]) -> f64 {
    a[1] * a[2] * a[3] - a[4] * a[1] * a[1] - a[0] * a[3] * a[3]
}

/// Bisects a sign change of f on [lo, hi] to relative width `tol`.
fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, tol: f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        if (hi - lo) <= tol * hi.abs() {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if (fm > 0.0) == (flo > 0.0) {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// The quartic's crossings over V/V_DC: what the paper's closed form says, an oracle for the
/// one analysis every model runs ([`crate::analysis::general::stability`]).
#[derive(Debug, Clone, PartialEq)]
pub struct QuarticCrossings {
    /// (V/V_DC, omega [rad/s], onset): H3 changes sign where omega^2 = a1 / a3 > 0.
    pub flutter: Vec<(f64, f64, bool)>,
    /// (V/V_DC, onset): a0 changes sign, a real root through zero.
    pub divergence: Vec<(f64, bool)>,
    /// A root in the right half-plane at the lowest speed.
    pub unstable_at_low: bool,
}

impl QuarticCrossings {
    /// The first flutter onset (V/V_DC, omega).
    pub fn first_flutter(&self) -> Option<(f64, f64)> {
        self.flutter.iter().find(|f| f.2).map(|f| (f.0, f.1))
    }

    /// The first divergence onset, V/V_DC.
    pub fn first_divergence(&self) -> Option<f64> {
        self.divergence.iter().find(|d| d.1).map(|d| d.0)
    }

    /// The verdict by [`Critical::first`].
    pub fn critical(&self, low: f64) -> Critical {
        Critical::first(
            self.unstable_at_low,
            low,
            self.first_flutter().map(|f| f.0),
            self.first_divergence(),
        )
        .0
    }
}

/// Every sign change of H3 (a flutter crossing, where omega^2 = a1 / a3 > 0) and of a0 (a real
/// root through zero) over `opts.steps` intervals of V/V_DC, each bisected.
pub fn quartic_crossings(
    model: &Model,
    opts: &SearchOptions,
) -> Result<QuarticCrossings, NumericError> {
    let (r0, r1, n) = (opts.from_ratio, opts.to_ratio, opts.steps.max(2));
    let coeffs = |r: f64| eigen::quartic(&model.at_ratio(r));
    let h3 = |r: f64| hurwitz3(&coeffs(r));
    let a0 = |r: f64| coeffs(r)[0];
    let tol = opts.rel_tol * 1e-3;
    let low_roots = eigen::quartic_roots(&coeffs(r0)).ok_or_else(|| NumericError::Eigen {
        speed: r0 * model.v_dc,
        detail: "roots failed".into(),
    })?;
    let mut out = QuarticCrossings {
        flutter: Vec::new(),
        divergence: Vec::new(),
        unstable_at_low: low_roots.iter().any(|s| s.re > 0.0),
    };
    let grid: Vec<f64> = (0..=n)
        .map(|i| r0 + (r1 - r0) * i as f64 / n as f64)
        .collect();
    let c0 = coeffs(grid[0]);
    let (mut h_prev, mut a_prev) = (hurwitz3(&c0), c0[0]);
    for w in grid.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        let c = coeffs(hi);
        let (h_hi, a_hi) = (hurwitz3(&c), c[0]);
        if (h_prev > 0.0) != (h_hi > 0.0) {
            let r = bisect(&h3, lo, hi, tol);
            let a = coeffs(r);
            let w2 = a[1] / a[3];
            if w2 > 0.0 {
                out.flutter.push((r, w2.sqrt(), h_hi < 0.0));
            }
        }
        if (a_prev > 0.0) != (a_hi > 0.0) {
            out.divergence.push((bisect(&a0, lo, hi, tol), a_hi < 0.0));
        }
        h_prev = h_hi;
        a_prev = a_hi;
    }
    Ok(out)
}
