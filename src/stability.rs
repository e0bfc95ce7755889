//! Stability boundaries over airspeed: flutter crossings, static (Eq. 4) and dynamic divergence.
//!
//! With the quartic a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 of the non-zero roots (see `eigen`),
//! a root pair crosses the imaginary axis where the Hurwitz determinant
//! H3 = a1 a2 a3 - a4 a1^2 - a0 a3^2 changes sign with omega^2 = a1/a3 > 0, and a real root
//! crosses zero where a0 changes sign. Both are smooth in V, so a sweep plus bisection finds
//! every crossing, also a mode that goes unstable and restabilizes.

use serde::{Deserialize, Serialize};

use crate::eigen::{self, Label, Tracker};
use crate::error::NumericError;
use crate::model::Model;

/// Search settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Lowest V/V_DC searched, default 0.02.
    pub from_ratio: f64,
    /// Highest V/V_DC searched, default 3.0.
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

/// A root pair crossing the imaginary axis.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct FlutterCrossing {
    /// V [ft/s | m/s]
    pub speed: f64,
    pub speed_ratio: f64,
    /// omega [rad/s]
    pub frequency: f64,
    pub frequency_hz: f64,
    /// omega / omega0
    pub frequency_ratio: f64,
    /// k = omega b / V (b the semichord)
    pub reduced_frequency: f64,
    /// true: stable below, unstable above (onset); false: restabilization.
    pub onset: bool,
    /// Mode label by continuity from low speed.
    pub mode: Label,
}

/// A real root crossing zero (dynamic aircraft divergence).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct DivergenceCrossing {
    pub speed: f64,
    pub speed_ratio: f64,
    pub onset: bool,
}

/// Eq. (4) static divergence.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct StaticDivergence {
    pub speed: f64,
    pub speed_ratio: f64,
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

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Stability {
    /// V_DC [ft/s | m/s]
    pub v_dc: f64,
    pub flutter: Vec<FlutterCrossing>,
    pub divergence_static: Option<StaticDivergence>,
    /// First onset of dynamic divergence, if any.
    pub divergence_dynamic: Option<DivergenceCrossing>,
    /// All zero crossings of a real root.
    pub divergence_crossings: Vec<DivergenceCrossing>,
    /// Rigid-aircraft static margin / l (neutral point aft of the c.g.).
    pub static_margin: f64,
    /// Static margin as a fraction of the wing chord 2b.
    pub static_margin_chord: f64,
    pub critical: Critical,
    /// V/V_DC of the critical instability.
    pub critical_speed_ratio: Option<f64>,
    pub searched: [f64; 2],
    /// One sentence (absolute speeds without their unit: [`Stability::summary_in`] has it).
    pub summary: String,
}

impl Stability {
    /// The one-sentence verdict with the absolute speeds in `units`.
    pub fn summary_in(&self, units: crate::units::Units) -> String {
        summary_text(
            self.critical,
            self.flutter.iter().find(|f| f.onset),
            self.divergence_dynamic.as_ref(),
            self.static_margin,
            self.searched,
            Some(units.speed()),
        )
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

/// Full stability analysis over V/V_DC.
pub fn analyze(model: &Model, opts: &SearchOptions) -> Result<Stability, NumericError> {
    let (r0, r1) = (opts.from_ratio, opts.to_ratio);
    let (flutter, divs) = scan_crossings(model, opts)?;
    let low_roots =
        eigen::quartic_roots(&eigen::quartic(&model.at_ratio(r0))).ok_or_else(|| {
            NumericError::Eigen {
                speed: r0 * model.v_dc,
                detail: "roots failed".into(),
            }
        })?;
    let unstable_low = low_roots.iter().any(|s| s.re > 0.0);
    let divergence_static = model.static_divergence_ratio().map(|r| StaticDivergence {
        speed: r * model.v_dc,
        speed_ratio: r,
    });
    let divergence_dynamic = divs.iter().find(|d| d.onset).cloned();
    let first_flutter = flutter.iter().find(|f| f.onset);
    let (critical, critical_speed_ratio) = Critical::first(
        unstable_low,
        r0,
        first_flutter.map(|f| f.speed_ratio),
        divergence_dynamic.as_ref().map(|d| d.speed_ratio),
    );
    let sm = model.static_margin();
    let summary = summary_text(
        critical,
        first_flutter,
        divergence_dynamic.as_ref(),
        sm,
        [r0, r1],
        None,
    );
    Ok(Stability {
        v_dc: model.v_dc,
        flutter,
        divergence_static,
        divergence_dynamic,
        divergence_crossings: divs,
        static_margin: sm,
        static_margin_chord: sm / (2.0 * model.aircraft.semichord),
        critical,
        critical_speed_ratio,
        searched: [r0, r1],
        summary,
    })
}

/// Every sign change of H3 (a flutter crossing, where omega^2 = a1 / a3 > 0) and of a0 (a real
/// root through zero) over `opts.steps` intervals of V/V_DC, each bisected.
fn scan_crossings(
    model: &Model,
    opts: &SearchOptions,
) -> Result<(Vec<FlutterCrossing>, Vec<DivergenceCrossing>), NumericError> {
    let (r0, r1, n) = (opts.from_ratio, opts.to_ratio, opts.steps.max(2));
    let coeffs = |r: f64| eigen::quartic(&model.at_ratio(r));
    let h3 = |r: f64| hurwitz3(&coeffs(r));
    let a0 = |r: f64| coeffs(r)[0];
    let tol = opts.rel_tol * 1e-3;
    let grid: Vec<f64> = (0..=n)
        .map(|i| r0 + (r1 - r0) * i as f64 / n as f64)
        .collect();

    let mut flutter = Vec::new();
    let mut divs = Vec::new();
    let mut tracker = Tracker::new(model).ok_or_else(|| NumericError::Eigen {
        speed: r0 * model.v_dc,
        detail: "no roots".into(),
    })?;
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
                flutter.push(flutter_crossing(
                    model,
                    &mut tracker,
                    r,
                    w2.sqrt(),
                    h_hi < 0.0,
                )?);
            }
        }
        if (a_prev > 0.0) != (a_hi > 0.0) {
            let r = bisect(&a0, lo, hi, tol);
            divs.push(DivergenceCrossing {
                speed: r * model.v_dc,
                speed_ratio: r,
                onset: a_hi < 0.0,
            });
        }
        h_prev = h_hi;
        a_prev = a_hi;
    }
    Ok((flutter, divs))
}

/// The flutter crossing at V/V_DC = `r` and frequency `omega`, labelled by the tracked root
/// nearest i omega (`tracker` advanced to `r`).
fn flutter_crossing(
    model: &Model,
    tracker: &mut Tracker,
    r: f64,
    omega: f64,
    onset: bool,
) -> Result<FlutterCrossing, NumericError> {
    let roots = tracker
        .advance(model, r)
        .ok_or_else(|| NumericError::Eigen {
            speed: r * model.v_dc,
            detail: "roots failed".into(),
        })?;
    let target = eigen::C64::new(0.0, omega);
    let mode = roots
        .iter()
        .min_by(|x, y| {
            (x.lambda - target)
                .norm()
                .total_cmp(&(y.lambda - target).norm())
        })
        .map(|x| x.label)
        .unwrap_or(Label::Pitch);
    let v = r * model.v_dc;
    Ok(FlutterCrossing {
        speed: v,
        speed_ratio: r,
        frequency: omega,
        frequency_hz: omega / (2.0 * std::f64::consts::PI),
        frequency_ratio: omega / model.aircraft.bending_frequency_rad_s,
        reduced_frequency: omega * model.semichord_len() / v,
        onset,
        mode,
    })
}

/// The one-sentence verdict of [`analyze`] (speeds in V_DC; `searched` the V/V_DC range).
fn summary_text(
    critical: Critical,
    first_flutter: Option<&FlutterCrossing>,
    divergence_dynamic: Option<&DivergenceCrossing>,
    sm: f64,
    [r0, r1]: [f64; 2],
    speed_unit: Option<&str>,
) -> String {
    let unit = speed_unit.map_or(String::new(), |u| format!(" {u}"));
    match critical {
        Critical::Flutter => {
            let f = first_flutter.unwrap();
            format!(
                "Body-freedom flutter is critical: the {} mode goes unstable at V = {:.4} V_DC ({:.1}{unit}) at {:.2} rad/s{}.",
                f.mode.name(),
                f.speed_ratio,
                f.speed,
                f.frequency,
                match divergence_dynamic {
                    Some(d) => format!(", before aircraft divergence at {:.4} V_DC", d.speed_ratio),
                    None => ", with no aircraft divergence in the searched range".to_string(),
                }
            )
        }
        Critical::Divergence => format!(
            "Aircraft divergence is critical: a real root crosses zero at V = {:.4} V_DC ({:.1}{unit}){}.",
            divergence_dynamic.unwrap().speed_ratio,
            divergence_dynamic.unwrap().speed,
            match first_flutter {
                Some(f) => format!(", below the flutter speed {:.4} V_DC", f.speed_ratio),
                None => ", with no flutter in the searched range".to_string(),
            }
        ),
        Critical::UnstableAtLowSpeed => format!(
            "The aircraft is unstable already at {:.3} V_DC (static margin {:.4} l): a rigid-body instability.",
            r0, sm
        ),
        Critical::None => format!("No instability between {:.3} and {:.3} V_DC.", r0, r1),
    }
}
