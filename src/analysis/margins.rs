//! Loop margins: the return ratio of a control loop broken at one surface's actuator input, its
//! gain and phase margins, and where they stand against MIL-F-9490D.
//!
//! With the loop broken at surface i (every other loop closed), the command the law computes
//! is r = k G_i y and the actuator receives u; closing u = -r gives 1 + L(s) = 0 with the
//! return ratio
//!
//! ```text
//! L(s) = c (s I - A)^-1 b + e
//! ```
//!
//! (A: the motion block with surface i's feedback removed; b: u's column, the actuator row's
//! force or the ideal surface's q B0 through M^-1; c, e: r's rows, e from the acceleration
//! rows). L is evaluated on the Hessenberg form of A, O(n^2) a frequency. A gain margin is
//! -1/L(j omega) [dB] where L crosses the negative real axis, or starts on it at omega -> 0
//! (the static margin against divergence); positive: the gain may rise by that much; negative:
//! fall. A phase margin is 180 deg + arg L where |L| = 1.
//!
//! The balanced disk margin (Seiler, Packard & Gahinet 2020, skew 0) covers simultaneous gain
//! and phase changes: the closed loop stays stable for every loop-gain factor in the disk with
//! real-axis diameter [(1 - a/2)/(1 + a/2), (1 + a/2)/(1 - a/2)], where
//!
//! ```text
//! a = 1 / max_omega |S - T| / 2 = 1 / max_omega |(1 - L) / (2 (1 + L))|
//! ```
//!
//! so the gain may change by +-20 log10((1 + a/2)/(1 - a/2)) dB alone (unbounded for a >= 2)
//! or the phase by +-2 atan(a/2) alone. It is a margin of a stable closed loop only.

use nalgebra::{DMatrix, DVector};

use crate::analysis::general::C64;
use crate::error::NumericError;
use crate::model::assembly::LinearSystem;
use crate::model::control::Loop;
use crate::model::matrices::MatrixModel;
use crate::model::{Aeroelastic, FlightPoint};

/// Options of the margin computation; `Default` gives the documented values.
#[derive(Debug, Clone, PartialEq)]
pub struct MarginOptions {
    /// Frequency grid points per decade before the crossings are refined (>= 10, default 200).
    pub points_per_decade: usize,
    /// Lowest frequency [rad/s] (> 0); default: 1e-3 of the smallest non-zero root's |s|.
    pub omega_min: Option<f64>,
    /// Highest frequency [rad/s]; default: 100 times the largest root's |s|.
    pub omega_max: Option<f64>,
    /// Keep L(j omega) on the grid in [`Margins::response`] (for Bode and Nyquist figures and
    /// the response table); default false.
    pub keep_response: bool,
}

impl Default for MarginOptions {
    fn default() -> Self {
        MarginOptions {
            points_per_decade: 200,
            omega_min: None,
            omega_max: None,
            keep_response: false,
        }
    }
}

/// A crossing of the return ratio: frequency and margin.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Crossing {
    /// [rad/s]
    pub omega: f64,
    /// A gain margin [dB] or a phase margin [deg].
    pub margin: f64,
}

/// The margins of one broken loop at one speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Margins {
    pub surface: String,
    /// V [ft/s | m/s]
    pub speed: f64,
    /// Every phase crossover (L on the negative real axis): gain margins [dB].
    pub gain_crossings: Vec<Crossing>,
    /// Every gain crossover (|L| = 1): phase margins [deg], in (-180, 180].
    pub phase_crossings: Vec<Crossing>,
    /// Roots of the loop broken here with Re s > 0 (Nyquist: the closed loop is stable when
    /// L encircles -1 that many times counter-clockwise).
    pub open_loop_unstable: usize,
    /// Whether every root of the closed loop has Re s <= 0 (to 1e-9 of the largest |s|).
    pub closed_loop_stable: bool,
    /// The balanced disk margin, for a stable closed loop (None otherwise).
    pub disk: Option<DiskMargin>,
    /// (omega [rad/s], L(j omega)) on the frequency grid, with
    /// [`MarginOptions::keep_response`].
    #[serde(skip)]
    pub response: Option<Vec<(f64, C64)>>,
}

/// The balanced (skew 0) disk margin of a loop: see the module's documentation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DiskMargin {
    /// a = 1 / max |S - T| / 2 [-] (> 0).
    pub alpha: f64,
    /// Where |S - T| / 2 peaks [rad/s] (0: at omega -> 0).
    pub omega: f64,
    /// +-20 log10((1 + a/2)/(1 - a/2)) [dB]; None (unbounded) for a >= 2.
    pub gain_margin_db: Option<f64>,
    /// +-2 atan(a/2) [deg].
    pub phase_margin_deg: f64,
}

impl DiskMargin {
    /// The disk margin whose |S - T| / 2 peaks at `peak` (> 0) at `omega`.
    fn from_peak(peak: f64, omega: f64) -> Self {
        let alpha = 1.0 / peak;
        let h = 0.5 * alpha;
        DiskMargin {
            alpha,
            omega,
            gain_margin_db: (h < 1.0).then(|| 20.0 * ((1.0 + h) / (1.0 - h)).log10()),
            phase_margin_deg: (2.0 * h.atan()).to_degrees(),
        }
    }
}

impl Margins {
    /// The smallest positive gain margin [dB] (how far the gain may rise), if any.
    pub fn gain_margin_up_db(&self) -> Option<f64> {
        self.gain_crossings
            .iter()
            .map(|c| c.margin)
            .filter(|m| *m > 0.0)
            .min_by(f64::total_cmp)
    }
    /// The negative gain margin closest to 0 dB [dB] (how far the gain may fall), if any.
    pub fn gain_margin_down_db(&self) -> Option<f64> {
        self.gain_crossings
            .iter()
            .map(|c| c.margin)
            .filter(|m| *m <= 0.0)
            .max_by(f64::total_cmp)
    }
    /// The phase margin of least magnitude [deg], if |L| crosses 1.
    pub fn phase_margin_deg(&self) -> Option<f64> {
        self.phase_crossings
            .iter()
            .map(|c| c.margin)
            .min_by(|a, b| a.abs().total_cmp(&b.abs()))
    }
    /// Whether the margins meet `req` (gain margins beyond +-gain_db, phase margin beyond
    /// +-phase_deg; a margin that does not exist is infinite).
    pub fn meets(&self, req: Requirement) -> bool {
        self.gain_margin_up_db().is_none_or(|g| g >= req.gain_db)
            && self.gain_margin_down_db().is_none_or(|g| g <= -req.gain_db)
            && self
                .phase_margin_deg()
                .is_none_or(|p| p.abs() >= req.phase_deg)
    }
}

/// A margin requirement: +-gain_db and +-phase_deg.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Requirement {
    pub gain_db: f64,
    pub phase_deg: f64,
}

/// MIL-F-9490D (and MIL-A-8870C) for the aeroservoelastic loop: +-6 dB and +-45 deg up to the
/// limit speed V_L, +-3 dB and +-30 deg above it (to 1.15 V_L).
pub fn mil_requirement(speed: f64, limit_speed: f64) -> Requirement {
    if speed <= limit_speed {
        Requirement {
            gain_db: 6.0,
            phase_deg: 45.0,
        }
    } else {
        Requirement {
            gain_db: 3.0,
            phase_deg: 30.0,
        }
    }
}

/// The return ratio of `lp` on `open` broken at surface `surface`, at `f`.
pub struct ReturnRatio {
    /// Hessenberg form H = Q^T A Q of the motion block.
    h: DMatrix<f64>,
    /// Q^T b.
    b: DVector<f64>,
    /// c Q.
    c: DVector<f64>,
    e: f64,
    /// Eigenvalues of A (the loop broken here).
    pub roots: Vec<C64>,
    /// Eigenvalues of the closed loop.
    pub closed_roots: Vec<C64>,
}

impl ReturnRatio {
    pub fn new(
        open: &MatrixModel,
        lp: &Loop,
        surface: usize,
        f: &FlightPoint,
    ) -> Result<Self, NumericError> {
        let mut broken = lp.clone();
        broken.gain.row_mut(surface).fill(0.0);
        if let Some(c) = &mut broken.controller {
            c.c.row_mut(surface).fill(0.0);
        }
        let model = crate::model::control::close(open, &broken);
        let mut so = model.second_order(f);
        let na = so.n();
        let s = &lp.surfaces[surface];
        // The force of a unit u on the second-order rows.
        let mut force = DVector::zeros(na);
        match lp.actuator_coordinate(open.dofs.len(), surface) {
            Some(p) => force[p] = 1.0,
            None => {
                let q = 0.5 * f.density * f.speed * f.speed;
                let b0 = &open.controls[s.control].b0;
                force.rows_mut(0, b0.len()).axpy(q, b0, 0.0);
            }
        }
        // The injection rides on the gust input's column (M^-1 force), the gust's own terms
        // cleared; the command's direct part is then its feedthrough.
        so.gust = force;
        for g in &mut so.gust_lags {
            g.gain.fill(0.0);
        }
        let sys = LinearSystem::assemble(&so)?;
        let nm = sys.n_motion;
        let (c, e) = lp.command_row(surface, &sys, f, model.reference_length, false);
        // The law's neutral coordinates zeta (their velocities are its states) are neither
        // driven nor read: their displacement states have zero columns in A and c, and each is
        // a root at exactly 0 that L does not have. Left in, a cluster of them (a delay filter
        // per sensor) breaks the near-zero evaluation of the static margin, so they go.
        let nc = lp.controller_states();
        let zeta0 = na - nc;
        let keep: Vec<usize> = (0..nm)
            .filter(|&j| {
                !(j >= zeta0 && j < na && c[j] == 0.0 && sys.a.column(j).iter().all(|x| *x == 0.0))
            })
            .collect();
        let full = sys.motion();
        let a = DMatrix::from_fn(keep.len(), keep.len(), |i, j| full[(keep[i], keep[j])]);
        let g = DVector::from_fn(keep.len(), |i, _| sys.g[keep[i]]);
        let c = DVector::from_fn(keep.len(), |i, _| c[keep[i]]);
        let roots = crate::linalg::eigenvalues(&a).map_err(|x| NumericError::Eigen {
            speed: f.speed,
            detail: x.to_string(),
        })?;
        // The closed loop's roots without the exact zeros of its zero columns (states nothing
        // depends on: the law's neutral coordinates, a free aircraft's plunge), which rounding
        // would otherwise scatter about s = 0 in a cluster.
        let closed = crate::model::control::close(open, lp);
        let cm = LinearSystem::assemble(&closed.second_order(f))?.motion();
        let read: Vec<usize> = (0..cm.ncols())
            .filter(|&j| cm.column(j).iter().any(|x| *x != 0.0))
            .collect();
        let cm = DMatrix::from_fn(read.len(), read.len(), |i, j| cm[(read[i], read[j])]);
        let closed_roots = crate::linalg::eigenvalues(&cm).map_err(|x| NumericError::Eigen {
            speed: f.speed,
            detail: x.to_string(),
        })?;
        let (q, h) = a.hessenberg().unpack();
        let b = q.transpose() * g;
        let c = q.transpose() * c;
        Ok(ReturnRatio {
            h,
            b,
            c,
            e,
            roots,
            closed_roots,
        })
    }

    /// L(j omega), omega [rad/s].
    pub fn at(&self, omega: f64) -> C64 {
        let n = self.h.nrows();
        let s = C64::new(0.0, omega);
        // (s I - H) z = b by Gaussian elimination with row pivoting on the Hessenberg band.
        let mut m: Vec<C64> = (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                let d = if i == j { s } else { C64::new(0.0, 0.0) };
                d - self.h[(i, j)]
            })
            .collect();
        let mut z: Vec<C64> = self.b.iter().map(|x| C64::new(*x, 0.0)).collect();
        for k in 0..n.saturating_sub(1) {
            if m[(k + 1) * n + k].norm() > m[k * n + k].norm() {
                for j in k..n {
                    m.swap(k * n + j, (k + 1) * n + j);
                }
                z.swap(k, k + 1);
            }
            let p = m[k * n + k];
            if p.norm() == 0.0 {
                continue;
            }
            let f = m[(k + 1) * n + k] / p;
            if f.norm() != 0.0 {
                for j in k..n {
                    let x = m[k * n + j];
                    m[(k + 1) * n + j] -= f * x;
                }
                let x = z[k];
                z[k + 1] -= f * x;
            }
        }
        for i in (0..n).rev() {
            let mut acc = z[i];
            for j in i + 1..n {
                acc -= m[i * n + j] * z[j];
            }
            z[i] = acc / m[i * n + i];
        }
        let mut l = C64::new(self.e, 0.0);
        for (ci, zi) in self.c.iter().zip(&z) {
            l += zi * *ci;
        }
        l
    }
}

/// The margins of the loop broken at `surface` at flight point `f`.
pub fn margins(
    open: &MatrixModel,
    lp: &Loop,
    surface: usize,
    f: &FlightPoint,
    opts: &MarginOptions,
) -> Result<Margins, NumericError> {
    let rr = ReturnRatio::new(open, lp, surface, f)?;
    let (top, small) = root_scale(&rr);
    let lo = opts.omega_min.unwrap_or(1e-3 * small.min(top));
    let hi = opts.omega_max.unwrap_or(100.0 * top);
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return Err(NumericError::Other(format!(
            "margins at V = {}: no frequency range ({lo} .. {hi} rad/s)",
            f.speed
        )));
    }
    let decades = (hi / lo).log10();
    let points = ((decades * opts.points_per_decade.max(10) as f64).ceil() as usize).max(2);
    let grid: Vec<f64> = (0..=points)
        .map(|i| lo * 10f64.powf(decades * i as f64 / points as f64))
        .collect();
    let values: Vec<C64> = grid.iter().map(|w| rr.at(*w)).collect();
    if values
        .iter()
        .any(|v| !(v.re.is_finite() && v.im.is_finite()))
    {
        return Err(NumericError::NonFinite {
            what: format!("the return ratio at V = {}", f.speed),
            t_s: 0.0,
        });
    }
    let mut gain_crossings = Vec::new();
    let mut phase_crossings = Vec::new();
    // The static crossing: L(0) on the negative real axis is a gain margin at omega = 0 (the
    // gain that makes a real root cross s = 0, aircraft divergence). L(j omega) there is real
    // to first order in omega, so it is taken 1e-7 of the smallest root's |s| above 0 (an
    // integrator in L makes it imaginary there instead: no static crossing).
    let l0 = rr.at(1e-7 * small.min(top));
    if l0.re < 0.0 && l0.im.abs() <= 1e-3 * l0.re.abs() {
        gain_crossings.push(Crossing {
            omega: 0.0,
            margin: 20.0 * (-1.0 / l0.re).log10(),
        });
    }
    grid_crossings(
        &rr,
        &grid,
        &values,
        &mut gain_crossings,
        &mut phase_crossings,
    );
    let open_loop_unstable = rr.roots.iter().filter(|r| r.re > 1e-9 * top).count();
    let closed_top = rr.closed_roots.iter().map(|r| r.norm()).fold(top, f64::max);
    let closed_loop_stable = rr.closed_roots.iter().all(|r| r.re <= 1e-9 * closed_top);
    let disk = closed_loop_stable
        .then(|| disk_margin(&rr, &grid, &values, l0))
        .flatten();
    Ok(Margins {
        surface: lp.surfaces[surface].name.clone(),
        speed: f.speed,
        gain_crossings,
        phase_crossings,
        open_loop_unstable,
        closed_loop_stable,
        disk,
        response: opts
            .keep_response
            .then(|| grid.iter().copied().zip(values.iter().copied()).collect()),
    })
}

/// |S - T| / 2 = |(1 - L) / (2 (1 + L))| of a return ratio value.
fn half_s_minus_t(l: C64) -> f64 {
    ((C64::new(1.0, 0.0) - l) / (2.0 * (C64::new(1.0, 0.0) + l))).norm()
}

/// The balanced disk margin from |S - T| / 2 on the grid (`values` = L there) and near
/// omega = 0 (`l0`), its largest grid value refined by golden-section search on log omega
/// between the neighbours (to 1e-10 relative in omega); None where it vanishes everywhere.
fn disk_margin(rr: &ReturnRatio, grid: &[f64], values: &[C64], l0: C64) -> Option<DiskMargin> {
    let f: Vec<f64> = values.iter().map(|l| half_s_minus_t(*l)).collect();
    let k = (0..f.len()).max_by(|&a, &b| f[a].total_cmp(&f[b]))?;
    let at_zero = half_s_minus_t(l0);
    if at_zero >= f[k] {
        return (at_zero > 0.0).then(|| DiskMargin::from_peak(at_zero, 0.0));
    }
    let (a, b) = (
        grid[k.saturating_sub(1)].ln(),
        grid[(k + 1).min(grid.len() - 1)].ln(),
    );
    let g = |x: f64| Ok::<_, std::convert::Infallible>(half_s_minus_t(rr.at(x.exp())));
    // The bracket is a grid interval (a 200th of a decade by default): 1e-10 takes ~40 steps.
    let Ok([p1, p2]) = crate::linalg::golden_max(g, a, b, 1e-10, 200);
    let (w, peak) = [(grid[k].ln(), f[k]), p1, p2]
        .into_iter()
        .max_by(|p, q| p.1.total_cmp(&q.1))?;
    (peak > 0.0).then(|| DiskMargin::from_peak(peak, w.exp()))
}

/// The largest root |s| (at least 1e-300) and the smallest above 1e-6 of it: the range's scale.
fn root_scale(rr: &ReturnRatio) -> (f64, f64) {
    let mags: Vec<f64> = rr.roots.iter().map(|r| r.norm()).collect();
    let top = mags.iter().copied().fold(0.0, f64::max).max(1e-300);
    let small = mags
        .iter()
        .copied()
        .filter(|m| *m > 1e-6 * top)
        .fold(f64::INFINITY, f64::min);
    (top, small)
}

/// The gain and phase crossings between the grid's points (`values` = L there), in grid order.
fn grid_crossings(
    rr: &ReturnRatio,
    grid: &[f64],
    values: &[C64],
    gain_crossings: &mut Vec<Crossing>,
    phase_crossings: &mut Vec<Crossing>,
) {
    let points = grid.len() - 1;
    for i in 0..points {
        let (w0, w1) = (grid[i], grid[i + 1]);
        let (l0, l1) = (values[i], values[i + 1]);
        if (l0.im > 0.0) != (l1.im > 0.0) && l0.im != 0.0 {
            let w = bisect(w0, w1, |w| rr.at(w).im);
            let l = rr.at(w);
            if l.re < 0.0 {
                gain_crossings.push(Crossing {
                    omega: w,
                    margin: 20.0 * (-1.0 / l.re).log10(),
                });
            }
        }
        let (g0, g1) = (l0.norm().ln(), l1.norm().ln());
        if (g0 > 0.0) != (g1 > 0.0) {
            let w = bisect(w0, w1, |w| rr.at(w).norm().ln());
            let l = rr.at(w);
            let mut pm = 180.0 + l.arg().to_degrees();
            if pm > 180.0 {
                pm -= 360.0;
            }
            phase_crossings.push(Crossing {
                omega: w,
                margin: pm,
            });
        }
    }
}

/// A sign change of `f` in [a, b], bisected on log omega to 1e-13 relative.
fn bisect(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let mut fa = f(a);
    for _ in 0..100 {
        let m = (a * b).sqrt();
        if (b - a) <= 1e-13 * b {
            break;
        }
        let fm = f(m);
        if (fm > 0.0) == (fa > 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    (a * b).sqrt()
}

/// The margins of every surface's loop at every speed, with the requirement at each.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MarginStudy {
    pub model: String,
    /// V_L [ft/s | m/s]: the requirement's limit speed.
    pub limit_speed: f64,
    /// What V_L is (e.g. "the open loop's flutter onset").
    pub limit_speed_source: String,
    pub reference_speed: Option<f64>,
    pub reference_symbol: String,
    /// The speeds' unit (`ft/s`, `m/s`).
    pub speed_unit: String,
    pub points: Vec<MarginPoint>,
}

/// One surface at one speed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MarginPoint {
    #[serde(flatten)]
    pub margins: Margins,
    pub gain_margin_up_db: Option<f64>,
    pub gain_margin_down_db: Option<f64>,
    pub phase_margin_deg: Option<f64>,
    pub requirement: Requirement,
    pub meets: bool,
}

/// Margins of each of `lp`'s surfaces on `open` at each speed [ft/s | m/s] (in parallel), the
/// MIL-F-9490D requirement taken at `limit_speed` (`source` says what it is). A raised
/// `cancel` stops it before its next speed with [`NumericError::Cancelled`].
#[allow(clippy::too_many_arguments)]
pub fn study(
    open: &MatrixModel,
    lp: &Loop,
    density: f64,
    speeds: &[f64],
    limit_speed: f64,
    source: &str,
    opts: &MarginOptions,
    cancel: &crate::cancel::Cancel,
) -> Result<MarginStudy, NumericError> {
    use rayon::prelude::*;
    let jobs: Vec<(usize, f64)> = speeds
        .iter()
        .flat_map(|v| (0..lp.surfaces.len()).map(move |i| (i, *v)))
        .collect();
    let points = jobs
        .par_iter()
        .map(|&(i, v)| {
            cancel.check_numeric()?;
            let f = FlightPoint { speed: v, density };
            let m = margins(open, lp, i, &f, opts)?;
            let requirement = mil_requirement(v, limit_speed);
            Ok(MarginPoint {
                gain_margin_up_db: m.gain_margin_up_db(),
                gain_margin_down_db: m.gain_margin_down_db(),
                phase_margin_deg: m.phase_margin_deg(),
                meets: m.meets(requirement),
                requirement,
                margins: m,
            })
        })
        .collect::<Vec<Result<MarginPoint, NumericError>>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    Ok(MarginStudy {
        model: open.name.clone(),
        limit_speed,
        limit_speed_source: source.into(),
        reference_speed: open.reference_speed,
        reference_symbol: open.reference_symbol.into(),
        speed_unit: open.units.speed().into(),
        points,
    })
}
