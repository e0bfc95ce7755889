//! Roots, mode shapes, tracking and stability boundaries of any [`Aeroelastic`] model.
//!
//! Roots are the eigenvalues of the motion block of the assembled state matrix (real Schur).
//! A root's mode shape is the null vector of the n x n dynamic matrix
//! D(s) = M s^2 + C s + K - sum_j L_j s / (s + r_j), which also fixes its lag states
//! (x_j = s xi / (s + r_j)): a root whose lag states dominate is labelled `lag`.
//! Roots are labelled at low speed by their dominant coordinate (kinetic energy share
//! |xi_i|^2 M_ii) and carried by continuity (root distance plus 1 - MAC).
//!
//! Flutter: the largest real part of the oscillatory roots changes sign (located by regula falsi).
//! Divergence: a real root crosses zero, where the lowest non-vanishing coefficient c_r of
//! P(s) = det D(s) prod_j (s + r_j)^n changes sign; r is the number of roots at s = 0 (rigid
//! body). c_r is extracted exactly by a discrete Fourier transform of P on a small circle,
//! so the neutral rigid-body roots never blur the crossing.

use nalgebra::{Complex, DMatrix};
use serde::Serialize;

use crate::cancel::Cancel;
use crate::error::NumericError;
use crate::model::assembly::LinearSystem;
use crate::model::paper::ClosedForms;
use crate::model::{Aeroelastic, FlightPoint, SecondOrder};
use crate::stability::Critical;

use super::charpoly;

pub type C64 = Complex<f64>;

/// What a root is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RootKind {
    /// A structural / flight-dynamic root (oscillatory or real).
    Mode,
    /// An aerodynamic lag root (its lag states dominate).
    Lag,
    /// A neutral rigid-body root at s = 0.
    Zero,
}

/// One root with its mode shape over the coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Root {
    pub lambda: C64,
    pub kind: RootKind,
    /// Name carried by continuity (a DOF name, `lag` or `rigid`).
    pub label: String,
    /// xi part, scaled so the largest entry is 1 (real).
    pub shape: Vec<C64>,
}

impl Root {
    pub fn natural_frequency(&self) -> f64 {
        self.lambda.norm()
    }
    pub fn damping_ratio(&self) -> f64 {
        let w = self.lambda.norm();
        if w > 0.0 && self.kind != RootKind::Zero {
            -self.lambda.re / w
        } else {
            0.0
        }
    }
}

/// The system of `model` at speed `v` and density `rho`.
pub fn system_at(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
) -> Result<(SecondOrder, LinearSystem), NumericError> {
    if !(v.is_finite() && v > 0.0) {
        return Err(NumericError::Eigen {
            speed: v,
            detail: "speed must be positive and finite".into(),
        });
    }
    let so = model.second_order(&FlightPoint {
        speed: v,
        density: rho,
    });
    let sys = LinearSystem::assemble(&so)?;
    Ok((so, sys))
}

/// Eigenvalues of the motion block (faer's Hessenberg + multishift QR, O(n^3)).
pub fn eigenvalues(sys: &LinearSystem) -> Result<Vec<C64>, NumericError> {
    crate::linalg::eigenvalues(&sys.motion()).map_err(|e| NumericError::Eigen {
        speed: sys.speed,
        detail: e.to_string(),
    })
}

/// D(s) = M s^2 + C s + K - sum_j L_j s / (s + r_j).
pub fn dynamic_matrix(so: &SecondOrder, s: C64) -> DMatrix<C64> {
    let n = so.n();
    DMatrix::from_fn(n, n, |i, j| {
        let mut d =
            C64::new(so.m[(i, j)], 0.0) * s * s + s * so.c[(i, j)] + C64::new(so.k[(i, j)], 0.0);
        for lag in &so.lags {
            d -= s / (s + lag.rate_1_s) * lag.gain[(i, j)];
        }
        d
    })
}

/// Roots at one speed with kinds and shapes (labels: dominant coordinate, not yet tracked).
pub fn roots_at(model: &dyn Aeroelastic, rho: f64, v: f64) -> Result<Vec<Root>, NumericError> {
    let (so, sys) = system_at(model, rho, v)?;
    let e = crate::linalg::eigen(&sys.motion(), false).map_err(|e| NumericError::Eigen {
        speed: v,
        detail: e.to_string(),
    })?;
    let n = so.n();
    let scale = e
        .values
        .iter()
        .map(|e| e.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut out = Vec::with_capacity(e.values.len());
    for (col, &lambda) in e.values.iter().enumerate() {
        let lambda = if lambda.im.abs() <= 1e-12 * scale {
            C64::new(lambda.re, 0.0)
        } else {
            lambda
        };
        let zero = lambda.norm() <= ZERO_TOL * scale;
        // The eigenvector is [xi; s xi; x_1 ..]: its first n entries are the mode shape.
        let shape = normalized_shape(e.right.column(col).rows(0, n).iter().copied());
        let lag_ratio = so
            .lags
            .iter()
            .map(|l| (lambda / (lambda + l.rate_1_s)).norm())
            .fold(0.0, f64::max);
        let kind = if zero {
            RootKind::Zero
        } else if lambda.im.abs() <= 1e-9 * scale && lag_ratio > LAG_RATIO {
            RootKind::Lag
        } else {
            RootKind::Mode
        };
        let label = match kind {
            RootKind::Zero => "rigid".to_string(),
            RootKind::Lag => "lag".to_string(),
            RootKind::Mode => dominant(model, &so, &shape),
        };
        out.push(Root {
            lambda,
            kind,
            label,
            shape,
        });
    }
    Ok(out)
}

/// A shape scaled so that its largest entry is 1 (zeros if it has none).
fn normalized_shape(xi: impl Iterator<Item = C64>) -> Vec<C64> {
    let v: Vec<C64> = xi.collect();
    let pivot = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or_default();
    if pivot.norm() > 0.0 && pivot.re.is_finite() && pivot.im.is_finite() {
        v.iter().map(|c| c / pivot).collect()
    } else {
        vec![C64::new(0.0, 0.0); v.len()]
    }
}

/// |lambda| below this fraction of the largest root is a neutral rigid-body root: a defective
/// double zero comes out of floating-point Schur perturbed by ~sqrt(eps) ~ 1.5e-8.
pub const ZERO_TOL: f64 = 1e-6;
/// A real root whose lag states exceed its coordinates by this factor is a lag root.
const LAG_RATIO: f64 = 3.0;

fn dominant(model: &dyn Aeroelastic, so: &SecondOrder, shape: &[C64]) -> String {
    let k = (0..shape.len())
        .max_by(|&a, &b| {
            (shape[a].norm_sqr() * so.m[(a, a)].abs())
                .total_cmp(&(shape[b].norm_sqr() * so.m[(b, b)].abs()))
        })
        .unwrap_or(0);
    model.mode_labels().get(k).cloned().unwrap_or_default()
}

fn mac(a: &[C64], b: &[C64]) -> f64 {
    let dot: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let na: f64 = a.iter().map(|x| x.norm_sqr()).sum();
    let nb: f64 = b.iter().map(|x| x.norm_sqr()).sum();
    if na > 0.0 && nb > 0.0 {
        dot.norm_sqr() / (na * nb)
    } else {
        0.0
    }
}

/// Candidates per root in [`carry_labels`]: the nearest this many roots to its prediction.
const CANDIDATES: usize = 4;

/// Pairs `next` with `prev` by continuity and gives each new root the label of its partner:
/// greedy on distance to the predicted root / scale + 0.2 (1 - MAC), over the
/// [`CANDIDATES`] roots nearest each prediction (all pairs among any left over). `predicted[i]`
/// is where `prev[i]` is expected now. Returns `next[j]`'s partner in `prev`, and whether every
/// oscillatory pairing was clear ([`clear_pairing`]; nearly real pairs exempt).
pub fn carry_labels(prev: &[Root], predicted: &[C64], next: &mut [Root]) -> (Vec<usize>, bool) {
    let scale = prev
        .iter()
        .chain(next.iter())
        .map(|r| r.lambda.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let k = CANDIDATES.min(next.len());
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(prev.len() * k);
    let mut clear = true;
    let mut near: Vec<(f64, usize)> = Vec::with_capacity(next.len());
    let cost = |p: &Root, q: &Root, d: f64| {
        d / scale + 0.2 * (1.0 - mac(&p.shape, &q.shape)) + if p.kind == q.kind { 0.0 } else { 0.5 }
    };
    let mut nearest = vec![usize::MAX; prev.len()];
    for (i, p) in prev.iter().enumerate() {
        near.clear();
        near.extend(
            next.iter()
                .enumerate()
                .map(|(j, q)| ((q.lambda - predicted[i]).norm(), j)),
        );
        if k < near.len() {
            near.select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0));
        }
        near[..k].sort_by(|a, b| a.0.total_cmp(&b.0));
        if p.kind == RootKind::Mode {
            let (ok, j0) = clear_pairing(prev, i, predicted[i], next, scale);
            nearest[i] = j0;
            // A pair so damped that it is nearly real (zeta > 0.9987, often a cluster of lag
            // roots split into pairs) has no mode to follow.
            clear &= ok || p.lambda.im.abs() < 0.05 * p.lambda.re.abs();
        }
        for &(d, j) in &near[..k] {
            pairs.push((cost(p, &next[j], d), i, j));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut used_p = vec![false; prev.len()];
    let mut partner = vec![usize::MAX; next.len()];
    let assign = |pairs: &[(f64, usize, usize)], used_p: &mut [bool], partner: &mut [usize]| {
        for &(_, i, j) in pairs {
            if used_p[i] || partner[j] != usize::MAX {
                continue;
            }
            used_p[i] = true;
            partner[j] = i;
        }
    };
    assign(&pairs, &mut used_p, &mut partner);
    if partner.contains(&usize::MAX) {
        // Candidates taken by others: all pairs among the rest.
        let mut rest: Vec<(f64, usize, usize)> = Vec::new();
        for (i, p) in prev.iter().enumerate().filter(|(i, _)| !used_p[*i]) {
            for (j, q) in next
                .iter()
                .enumerate()
                .filter(|(j, _)| partner[*j] == usize::MAX)
            {
                rest.push((cost(p, q, (q.lambda - predicted[i]).norm()), i, j));
            }
        }
        rest.sort_by(|a, b| a.0.total_cmp(&b.0));
        assign(&rest, &mut used_p, &mut partner);
    }
    give_partner_labels(prev, next, &partner, &nearest, &mut clear);
    (partner, clear)
}

/// [`carry_labels`]' last step: partners' labels onto `next`'s modes, `clear` checked on `nearest`.
fn give_partner_labels(
    prev: &[Root],
    next: &mut [Root],
    partner: &[usize],
    nearest: &[usize],
    clear: &mut bool,
) {
    for (j, &i) in partner.iter().enumerate() {
        if i == usize::MAX {
            continue;
        }
        if prev[i].kind == RootKind::Mode {
            // Taking the nearest root's conjugate instead gives the same label.
            *clear &= (nearest[i] != usize::MAX
                && fold(next[nearest[i]].lambda) == fold(next[j].lambda))
                || prev[i].lambda.im.abs() < 0.05 * prev[i].lambda.re.abs();
            if next[j].kind == RootKind::Mode {
                next[j].label = prev[i].label.clone();
            }
        }
    }
}

/// A root folded into the upper half-plane: a pair and its conjugate carry one label.
fn fold(s: C64) -> C64 {
    if s.im < 0.0 { s.conj() } else { s }
}

/// Whether the pairing of `prev[i]` is clear, and the root of `next` nearest its prediction
/// (pairs folded together): the nearest is at most a quarter as far as any other pair, and the
/// root moved at most half its distance to the nearest other root or was predicted to a tenth
/// of it (a longer, poorly predicted move can jump branches where two roots veer past each
/// other); or it moved by rounding only.
fn clear_pairing(
    prev: &[Root],
    i: usize,
    predicted: C64,
    next: &[Root],
    scale: f64,
) -> (bool, usize) {
    let p = fold(predicted);
    let (mut d0, mut j0) = (f64::INFINITY, usize::MAX);
    for (j, q) in next.iter().enumerate() {
        let d = (fold(q.lambda) - p).norm();
        if d < d0 {
            (d0, j0) = (d, j);
        }
    }
    if j0 == usize::MAX {
        return (false, j0);
    }
    let f0 = fold(next[j0].lambda);
    let d1 = next
        .iter()
        .map(|q| fold(q.lambda))
        .filter(|&f| f != f0)
        .map(|f| (f - p).norm())
        .fold(f64::INFINITY, f64::min);
    let here = fold(prev[i].lambda);
    let sep = prev
        .iter()
        .map(|r| fold(r.lambda))
        .filter(|&f| f != here)
        .map(|f| (f - here).norm())
        .fold(f64::INFINITY, f64::min);
    let moved = (f0 - here).norm();
    let tiny = 1e-9 * scale;
    let ok =
        (d0 <= tiny || d0 <= 0.25 * d1) && (moved <= tiny || moved <= 0.5 * sep || d0 <= 0.1 * sep);
    (ok, j0)
}

/// Initial labels: the dominant coordinate, made unique per oscillatory pair (`pitch`,
/// `pitch#2`, ... by frequency) so that two modes of one coordinate stay apart. `#`, not `-`:
/// "q3-2" read as a subtraction, and DOF names cannot contain `#`.
fn unique_labels(roots: &mut [Root]) {
    let mut order: Vec<usize> = (0..roots.len())
        .filter(|&i| roots[i].kind == RootKind::Mode && roots[i].lambda.im >= 0.0)
        .collect();
    order.sort_by(|&a, &b| roots[a].lambda.norm().total_cmp(&roots[b].lambda.norm()));
    let mut seen: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for i in order {
        let c = seen.entry(roots[i].label.clone()).or_insert(0);
        *c += 1;
        if *c > 1 {
            let new = format!("{}#{}", roots[i].label, c);
            let l = roots[i].lambda;
            roots[i].label = new.clone();
            if l.im > 0.0 {
                // Its conjugate carries the same name.
                if let Some(j) = (0..roots.len())
                    .filter(|&j| roots[j].kind == RootKind::Mode && roots[j].lambda.im < 0.0)
                    .min_by(|&a, &b| {
                        (roots[a].lambda - l.conj())
                            .norm()
                            .total_cmp(&(roots[b].lambda - l.conj()).norm())
                    })
                {
                    roots[j].label = new;
                }
            }
        }
    }
}

/// Tracks roots over speed from a low-speed labelling, by continuity.
///
/// Steps in log speed adapt: a step whose pairing is clear ([`carry_labels`]) doubles the next
/// one (to [`MAX_STEP`]), an unclear one is retried at half the length (down to [`MIN_STEP`],
/// where the greedy pairing is taken as it is). Each root's rate dlambda/dV from its last step
/// predicts where it will be.
#[derive(Clone)]
pub struct Tracker<'a> {
    model: &'a dyn Aeroelastic,
    rho: f64,
    prev: Vec<Root>,
    /// dlambda/dV of each root of `prev`, from its last step (0 before the first).
    rate: Vec<C64>,
    v_prev: f64,
    /// The next step's length in ln V.
    step: f64,
    /// Decompositions made, for the benchmarks and tests.
    pub decompositions: usize,
}

/// The longest tracking step in ln V (a factor e^0.25 = 1.28 of speed).
pub const MAX_STEP: f64 = 0.25;
/// The shortest: below it a pairing that is still unclear is taken as the greedy gives it.
pub const MIN_STEP: f64 = 1e-3;

impl<'a> Tracker<'a> {
    /// Labels at speed `v0` by dominant coordinate.
    pub fn new(model: &'a dyn Aeroelastic, rho: f64, v0: f64) -> Result<Self, NumericError> {
        let mut prev = roots_at(model, rho, v0)?;
        unique_labels(&mut prev);
        let rate = vec![C64::new(0.0, 0.0); prev.len()];
        Ok(Tracker {
            model,
            rho,
            prev,
            rate,
            v_prev: v0,
            step: 0.02,
            decompositions: 1,
        })
    }

    pub fn roots(&self) -> &[Root] {
        &self.prev
    }

    /// Roots at `v`, labels carried by continuity.
    pub fn advance(&mut self, v: f64) -> Result<&[Root], NumericError> {
        self.advance_onto(v, None)
    }

    /// [`Self::advance`], with the roots at `v` already computed (`at_v`, from [`roots_at`]):
    /// used when the step to `v` is clear, else the step is subdivided.
    pub fn advance_onto(
        &mut self,
        v: f64,
        at_v: Option<Vec<Root>>,
    ) -> Result<&[Root], NumericError> {
        let mut at_v = at_v;
        while self.v_prev != v {
            let remaining = (v / self.v_prev).ln();
            let whole =
                remaining.abs() <= self.step || (at_v.is_some() && remaining.abs() <= MAX_STEP);
            let h = if whole {
                remaining
            } else {
                self.step.copysign(remaining)
            };
            let vk = if whole { v } else { self.v_prev * h.exp() };
            let mut next = match (whole, at_v.take()) {
                (true, Some(r)) => r,
                _ => {
                    self.decompositions += 1;
                    roots_at(self.model, self.rho, vk)?
                }
            };
            let dv = vk - self.v_prev;
            let predicted: Vec<C64> = self
                .prev
                .iter()
                .zip(&self.rate)
                .map(|(r, d)| r.lambda + d * dv)
                .collect();
            let (partner, clear) = carry_labels(&self.prev, &predicted, &mut next);
            if !clear && h.abs() > MIN_STEP {
                self.step = (0.5 * h.abs()).max(MIN_STEP);
                continue;
            }
            self.rate = partner
                .iter()
                .zip(&next)
                .map(|(&i, q)| {
                    if i == usize::MAX {
                        C64::new(0.0, 0.0)
                    } else {
                        (q.lambda - self.prev[i].lambda) / dv
                    }
                })
                .collect();
            self.prev = next;
            self.v_prev = vk;
            if clear {
                self.step = (2.0 * h.abs()).clamp(MIN_STEP, MAX_STEP);
            }
        }
        Ok(&self.prev)
    }
}

/// The speed labels start from: 2% of the reference speed, or of `v`.
pub fn label_speed(model: &dyn Aeroelastic, v: f64) -> f64 {
    let base = model.reference_speed().unwrap_or(v);
    (0.02 * base).min(v)
}

/// Labelled roots at speed `v`, sorted: modes by frequency (upper half-plane first), then real.
pub fn labelled_roots(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
) -> Result<Vec<Root>, NumericError> {
    let mut t = Tracker::new(model, rho, label_speed(model, v))?;
    let mut r = t.advance(v)?.to_vec();
    sort_roots(&mut r);
    Ok(r)
}

fn sort_roots(r: &mut [Root]) {
    r.sort_by(|a, b| {
        let ka = (
            a.kind != RootKind::Mode,
            a.lambda.im < 0.0,
            a.lambda.im.abs() == 0.0,
        );
        let kb = (
            b.kind != RootKind::Mode,
            b.lambda.im < 0.0,
            b.lambda.im.abs() == 0.0,
        );
        ka.cmp(&kb)
            .then(a.lambda.im.abs().total_cmp(&b.lambda.im.abs()))
            .then(a.lambda.re.total_cmp(&b.lambda.re))
    });
}

/// A locus point: speed and its labelled roots.
#[derive(Debug, Clone)]
pub struct LocusPoint {
    pub speed: f64,
    pub roots: Vec<Root>,
    /// The paper aircraft's uncoupled pitch and bending roots (each coordinate alone, the
    /// dashed loci of its Figs. 3, 5 and 9; [`paper_uncoupled`]); empty for other models.
    pub uncoupled: Vec<(String, C64)>,
}

/// The labels of a locus's oscillatory modes (upper half-plane), in order of first appearance:
/// the columns of the locus table and the curves of its figure.
pub fn mode_labels(points: &[LocusPoint]) -> Vec<String> {
    let mut labels: Vec<String> = Vec::new();
    for p in points {
        for r in p
            .roots
            .iter()
            .filter(|r| r.kind == RootKind::Mode && r.lambda.im > 0.0)
        {
            if !labels.contains(&r.label) {
                labels.push(r.label.clone());
            }
        }
    }
    labels
}

/// The paper aircraft's uncoupled roots at speed `v` [ft/s | m/s], by label.
pub fn paper_uncoupled(model: &crate::model::Model, v: f64) -> Vec<(String, C64)> {
    crate::eigen::uncoupled(&model.at_speed(v))
        .iter()
        .flat_map(|(l, rs)| rs.iter().map(move |r| (l.name().to_string(), *r)))
        .collect()
}

/// Root locus over speeds `v0 .. v1` in `steps` intervals, labels by continuity. The grid's
/// roots are computed in parallel, a chunk of speeds at a time; the labels then follow them in
/// order (with sub-steps only where a grid step's pairing is unclear).
pub fn locus(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    steps: usize,
) -> Result<Vec<LocusPoint>, NumericError> {
    use rayon::prelude::*;
    let mut t = Tracker::new(model, rho, label_speed(model, v0))?;
    let speeds: Vec<f64> = (0..=steps)
        .map(|i| v0 + (v1 - v0) * i as f64 / steps.max(1) as f64)
        .collect();
    let mut out = Vec::with_capacity(steps + 1);
    // Chunks large enough that the parallel region's start and join (tens of microseconds) are
    // small against its work; the labels follow in order between chunks.
    for chunk in speeds.chunks(256 * rayon::current_num_threads().max(1)) {
        // The first failure in speed order, whatever the scheduling (see `crossings_by_eigenvalues`).
        let roots: Vec<Vec<Root>> = chunk
            .par_iter()
            .map(|&v| roots_at(model, rho, v))
            .collect::<Vec<_>>()
            .into_iter()
            .collect::<Result<_, _>>()?;
        for (&v, at_v) in chunk.iter().zip(roots) {
            let mut r = t.advance_onto(v, Some(at_v))?.to_vec();
            sort_roots(&mut r);
            out.push(LocusPoint {
                speed: v,
                roots: r,
                uncoupled: Vec::new(),
            });
        }
    }
    Ok(out)
}

/// A root pair crossing the imaginary axis.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct FlutterCrossing {
    /// V [ft/s | m/s]
    pub speed: f64,
    /// V / reference speed, when the model has one.
    pub speed_ratio: Option<f64>,
    /// omega [rad/s]
    pub frequency: f64,
    pub frequency_hz: f64,
    /// k = omega b_r / V
    pub reduced_frequency: f64,
    /// true: stable below, unstable above.
    pub onset: bool,
    pub mode: String,
}

/// A real root crossing zero.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct DivergenceCrossing {
    pub speed: f64,
    pub speed_ratio: Option<f64>,
    pub onset: bool,
}

/// Stability boundaries of any model over a speed range.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct Stability {
    pub model: String,
    pub reference_speed: Option<f64>,
    /// The reference speed is the model's derived speed scale (no `reference_speed` in the file);
    /// in the JSON only when true.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub reference_speed_derived: bool,
    pub density: f64,
    /// Neutral rigid-body roots at s = 0 (excluded from both criteria).
    pub zero_roots: usize,
    pub flutter: Vec<FlutterCrossing>,
    pub divergence: Vec<DivergenceCrossing>,
    pub critical: Critical,
    pub critical_speed: Option<f64>,
    /// [from, to] speeds searched [ft/s | m/s].
    pub searched: [f64; 2],
    pub summary: String,
    /// The paper aircraft's closed forms (V_DC, Eq. 4, the static margin): only for the paper
    /// aircraft, and in the JSON only then.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper: Option<ClosedForms>,
}

/// The sign change of `f` in [lo, hi] (f(lo) = flo and f(hi) = fhi of opposite signs) to `tol`
/// relative, by the Illinois variant of regula falsi: superlinear on the smooth determinants
/// (10-15 evaluations where bisection took 45), and never leaves the bracket; a step that does
/// not at least halve the bracket in three tries is followed by a bisection.
fn root_in_bracket(
    f: &mut dyn FnMut(f64) -> Result<f64, NumericError>,
    mut lo: f64,
    mut hi: f64,
    mut flo: f64,
    mut fhi: f64,
    tol: f64,
) -> Result<f64, NumericError> {
    let mut side = 0i8;
    let mut width = hi - lo;
    let mut slow = 0;
    for _ in 0..200 {
        if hi - lo <= tol * hi.abs() {
            break;
        }
        let secant = (lo * fhi - hi * flo) / (fhi - flo);
        let bisecting = slow >= 3 || !(secant > lo && secant < hi);
        let x = if bisecting { 0.5 * (lo + hi) } else { secant };
        if bisecting {
            slow = 0;
        }
        let fx = f(x)?;
        if fx == 0.0 {
            return Ok(x);
        }
        if (fx > 0.0) == (flo > 0.0) {
            (lo, flo) = (x, fx);
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            (hi, fhi) = (x, fx);
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
        if hi - lo > 0.5 * width {
            slow += 1;
        } else {
            (width, slow) = (hi - lo, 0);
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The largest real part of the oscillatory (non-zero, non-lag) roots, and that root.
fn flutter_margin(model: &dyn Aeroelastic, rho: f64, v: f64) -> Result<(f64, C64), NumericError> {
    Ok(margin(&eigenvalues_at(model, rho, v)?))
}

/// The largest real part among the oscillatory roots of `ev` that are not at s = 0, and that root.
fn margin(ev: &[C64]) -> (f64, C64) {
    rightmost(ev, true)
        .0
        .map_or((f64::NEG_INFINITY, C64::new(0.0, 0.0)), |e| (e.re, e))
}

/// The root of `ev` with the largest real part among those not at s = 0 (|s| > ZERO_TOL of the
/// largest |s|), oscillatory ones only (|Im s| > 1e-9 of it) if `oscillatory`; and that scale.
fn rightmost(ev: &[C64], oscillatory: bool) -> (Option<C64>, f64) {
    let scale = ev
        .iter()
        .map(|e| e.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let best = ev
        .iter()
        .filter(|e| e.norm() > ZERO_TOL * scale && (!oscillatory || e.im.abs() > 1e-9 * scale))
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .copied();
    (best, scale)
}

/// The growing root at (rho, V), if any: the rightmost root not at s = 0, when its real part
/// exceeds 1e-9 of the largest |s|; with whether it oscillates (flutter) or not (divergence).
pub fn growing_root(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
) -> Result<Option<(C64, bool)>, NumericError> {
    let (_, sys) = system_at(model, rho, v)?;
    let (best, scale) = rightmost(&eigenvalues(&sys)?, false);
    Ok(best
        .filter(|s| s.re > 1e-9 * scale)
        .map(|s| (s, s.im.abs() > 1e-9 * scale)))
}

/// c_r of P(s) = det D(s) prod_j (s + r_j)^n, up to a positive factor: the DFT of P on a
/// circle of radius `radius` (16 points: higher coefficients alias in as radius^16).
fn divergence_coefficient(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    r: usize,
    radius: f64,
) -> Result<f64, NumericError> {
    let so = model.second_order(&FlightPoint {
        speed: v,
        density: rho,
    });
    let n = so.n();
    const POINTS: usize = 16;
    let mut logs = Vec::with_capacity(POINTS);
    for m in 0..POINTS {
        let theta = 2.0 * std::f64::consts::PI * (m as f64 + 0.5) / POINTS as f64;
        let s = C64::from_polar(radius, theta);
        let d = dynamic_matrix(&so, s);
        let lu = d.lu();
        let u = lu.u();
        let mut log_abs = 0.0;
        let mut phase = C64::new(lu.p().determinant::<f64>(), 0.0);
        for i in 0..n {
            let x = u[(i, i)];
            let a = x.norm();
            if a == 0.0 {
                return Ok(0.0);
            }
            log_abs += a.ln();
            phase *= x / a;
        }
        for lag in &so.lags {
            let f = s + lag.rate_1_s;
            log_abs += n as f64 * f.norm().ln();
            phase *= (f / f.norm()).powu(n as u32);
        }
        // Divide by s^r (the DFT's kernel for coefficient r).
        log_abs -= r as f64 * radius.ln();
        phase *= C64::from_polar(1.0, -(r as f64) * theta);
        logs.push((log_abs, phase));
    }
    let top = logs.iter().map(|l| l.0).fold(f64::NEG_INFINITY, f64::max);
    let sum: C64 = logs.iter().map(|(la, ph)| ph * (la - top).exp()).sum();
    if !(sum.re.is_finite()) {
        return Err(NumericError::Eigen {
            speed: v,
            detail: "divergence determinant not finite".into(),
        });
    }
    Ok(sum.re)
}

/// How [`stability_with`] finds the crossings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrossingMethod {
    /// Hurwitz tests on the characteristic polynomial when its degree is at most
    /// [`MAX_HURWITZ_DEGREE`], else eigenvalues.
    Auto,
    /// The largest real part of the oscillatory eigenvalues (real Schur at every grid speed).
    Eigenvalues,
    /// Sign changes of H_(d-1) and c_r of the characteristic polynomial ([`charpoly`]); an
    /// error where `Auto` would fall back to eigenvalues.
    Hurwitz,
    /// Adaptive continuation on the eigenvalues (`steps` unused): see
    /// [`crossings_by_continuation`].
    Continuation,
    /// `Auto`, with continuation instead of the eigenvalue grid ([`stability_default`]).
    AutoAdaptive,
}

/// Above this degree (non-zero roots) the Hurwitz determinant's rounding is no longer small
/// against its sign changes and `Auto` uses eigenvalues.
pub const MAX_HURWITZ_DEGREE: usize = 24;

/// Flutter and divergence crossings between speeds `v0` and `v1` (grid of `steps`
/// intervals, each sign change located to 1e-13 relative).
pub fn stability(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    steps: usize,
) -> Result<Stability, NumericError> {
    stability_with(model, rho, v0, v1, steps, CrossingMethod::Auto)
}

/// The default search: Hurwitz tests on a grid of [`DEFAULT_STEPS`] intervals where the
/// characteristic polynomial is usable (degree <= [`MAX_HURWITZ_DEGREE`]), else adaptive
/// continuation on the eigenvalues.
pub fn stability_default(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
) -> Result<Stability, NumericError> {
    stability_with(
        model,
        rho,
        v0,
        v1,
        DEFAULT_STEPS,
        CrossingMethod::AutoAdaptive,
    )
}

/// Grid intervals of the default search on the characteristic polynomial.
pub const DEFAULT_STEPS: usize = 600;

/// [`stability`] with a chosen crossing method (both give the same crossings; the test suite
/// checks one against the other).
pub fn stability_with(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    steps: usize,
    method: CrossingMethod,
) -> Result<Stability, NumericError> {
    stability_cancellable(model, rho, v0, v1, steps, method, &Cancel::new())
}

/// [`stability_with`] that stops with [`NumericError::Cancelled`] within one speed of its
/// search (one grid speed, continuation step or crossing) once `cancel` is raised.
pub fn stability_cancellable(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    steps: usize,
    method: CrossingMethod,
    cancel: &Cancel,
) -> Result<Stability, NumericError> {
    let steps = steps.max(2);
    let grid: Vec<f64> = (0..=steps)
        .map(|i| v0 + (v1 - v0) * i as f64 / steps as f64)
        .collect();
    let tracker = Tracker::new(model, rho, label_speed(model, v0))?;
    let r = tracker
        .roots()
        .iter()
        .filter(|x| x.kind == RootKind::Zero)
        .count();
    let degree = tracker.roots().len() - r;
    let use_poly = match method {
        CrossingMethod::Auto | CrossingMethod::AutoAdaptive => degree <= MAX_HURWITZ_DEGREE,
        CrossingMethod::Eigenvalues | CrossingMethod::Continuation => false,
        CrossingMethod::Hurwitz => true,
    };
    let found = if use_poly {
        crossings_by_polynomial(model, rho, &grid, tracker.clone(), r, cancel)?
    } else {
        None
    };
    let (low, flutter, divergence) = match found {
        Some(x) => x,
        None if method == CrossingMethod::Hurwitz => {
            return Err(NumericError::Eigen {
                speed: v0,
                detail: "the characteristic polynomial could not be followed over the speed range"
                    .into(),
            });
        }
        None if matches!(
            method,
            CrossingMethod::Continuation | CrossingMethod::AutoAdaptive
        ) =>
        {
            crossings_by_continuation(model, rho, v0, v1, tracker, r, cancel)?
        }
        None => crossings_by_eigenvalues(model, rho, &grid, tracker, r, cancel)?,
    };
    Ok(finish(model, rho, v0, v1, r, &low, flutter, divergence))
}

/// The sign the divergence coefficient (the product of the non-zero roots, up to a positive
/// factor and a sign fixed by the model) has where no real root is in the right half-plane: its
/// sign at the lowest speed, flipped once per unstable real root there. A real root through zero
/// flips it, so a crossing is an onset when the coefficient leaves this sign (as the paper
/// aircraft's a0 > 0) and a restabilization when it returns: a statically unstable aircraft whose
/// unstable root comes back through zero restabilizes.
fn stable_sign(c_low: f64, low: &[Root]) -> bool {
    let unstable_real = low
        .iter()
        .filter(|x| {
            x.kind != RootKind::Zero
                && x.lambda.im.abs() <= 1e-9 * x.lambda.norm()
                && x.lambda.re > 0.0
        })
        .count();
    (c_low > 0.0) != (unstable_real % 2 == 1)
}

type Crossings = (Vec<Root>, Vec<FlutterCrossing>, Vec<DivergenceCrossing>);

fn flutter_at(
    model: &dyn Aeroelastic,
    vc: f64,
    root: C64,
    onset: bool,
    mode: String,
) -> FlutterCrossing {
    let omega = root.im.abs();
    FlutterCrossing {
        speed: vc,
        speed_ratio: model.reference_speed().map(|r| vc / r),
        frequency: omega,
        frequency_hz: omega / (2.0 * std::f64::consts::PI),
        reduced_frequency: omega * model.reference_length() / vc,
        onset,
        mode,
    }
}

/// Grid of Hurwitz tests: per speed one polynomial (N/2 + 1 determinants of n x n), no
/// eigenvalues; each crossing then costs a Newton polish on det D(s) (frequency, and the check
/// that a pair is on the axis; a real Schur where that cannot decide) and a Newton continuation
/// of its root back to the low-speed labels.
/// None when the polynomial is unusable (the eigenvalue path then runs).
fn crossings_by_polynomial(
    model: &dyn Aeroelastic,
    rho: f64,
    grid: &[f64],
    tracker: Tracker,
    r: usize,
    cancel: &Cancel,
) -> Result<Option<Crossings>, NumericError> {
    let v0 = grid[0];
    let start = tracker.clone();
    let mut tracker = tracker;
    let low = tracker.advance(v0)?.to_vec();
    let degree = low.len() - r;
    let radius0 = mean_radius(&low);
    let src = PolySource::new(model, rho, r, degree, &low, v0);
    let Some(gp) = grid_polys(&src, grid, radius0, cancel)? else {
        return Ok(None);
    };
    let polys = &gp.polys;
    // c_r from the balanced circle is exact to ~1e-14 of the largest coefficient: its sign is
    // trusted above 1e-9; near a sign change the small circle decides (and is refined).
    let mut accurate: Vec<Option<f64>> = vec![None; grid.len()];
    let mut c_exact = |k: usize| cached(&mut accurate, k, || src.c_at(grid[k]));
    let stable = stable_sign(c_exact(0)?, &low);
    let mut flutter = Vec::new();
    let mut divergence = Vec::new();
    // One Hurwitz determinant per grid speed (each serves two intervals).
    let mut scratch = Vec::new();
    let hs: Vec<f64> = polys.iter().map(|p| p.hurwitz_with(&mut scratch)).collect();
    // A patch's H is exact to rounding, which can flip its sign right at a crossing: a sign
    // change there is confirmed on the exact polynomials of its interval and both neighbours
    // (off patches they are the grid's own, so this changes nothing).
    let mut exact_h: Vec<Option<f64>> = vec![None; grid.len()];
    let mut exact = |i: usize| {
        cached(&mut exact_h, i, || {
            src.poly(grid[i], polys[i].radius)?
                .map(|p| p.hurwitz())
                .ok_or_else(|| degenerate(grid[i]))
        })
    };
    let scan = PolyScan {
        src: &src,
        grid,
        gp: &gp,
        hs: &hs,
        low: &low,
        start: &start,
    };
    for k in 1..grid.len() {
        cancel.check_numeric()?;
        let near = (k.saturating_sub(1).max(1)..=(k + 1).min(grid.len() - 1))
            .any(|j| sign_change(hs[j - 1], hs[j]));
        let (h_lo, h_hi) = if near {
            (exact(k - 1)?, exact(k)?)
        } else {
            (hs[k - 1], hs[k])
        };
        if near && sign_change(h_lo, h_hi) {
            let Some(crossing) = scan.flutter_crossing(k, h_lo, h_hi, &mut scratch)? else {
                continue;
            };
            flutter.push(crossing);
        }
        if let Some(crossing) = scan.divergence_crossing(k, stable, &mut c_exact)? {
            divergence.push(crossing);
        }
    }
    Ok(Some((low, flutter, divergence)))
}

/// The first polynomial's circle: the geometric mean of the lowest speed's non-zero |s| (or 1).
fn mean_radius(low: &[Root]) -> f64 {
    let mags: Vec<f64> = low
        .iter()
        .filter(|x| x.kind != RootKind::Zero)
        .map(|x| x.lambda.norm().ln())
        .collect();
    if mags.is_empty() {
        1.0
    } else {
        (mags.iter().sum::<f64>() / mags.len() as f64).exp()
    }
}

/// The characteristic polynomial of [`crossings_by_polynomial`] at any speed: the model, the
/// rigid-body root count `r`, the degree of a usable polynomial, and the workspaces reused.
struct PolySource<'m> {
    model: &'m dyn Aeroelastic,
    rho: f64,
    r: usize,
    degree: usize,
    /// The small circle's radius for c_r: 1e-3 of the median non-zero |s| at the lowest speed.
    small: f64,
    circle: std::cell::RefCell<charpoly::Circle>,
    so: std::cell::RefCell<SecondOrder>,
}

impl<'m> PolySource<'m> {
    /// The source for `model` whose lowest speed `v0` has the roots `low`.
    fn new(
        model: &'m dyn Aeroelastic,
        rho: f64,
        r: usize,
        degree: usize,
        low: &[Root],
        v0: f64,
    ) -> Self {
        let circle = std::cell::RefCell::new(charpoly::Circle::new(model.n(), model.motion_lags()));
        let so = std::cell::RefCell::new(model.second_order(&FlightPoint {
            speed: v0,
            density: rho,
        }));
        let small = {
            let mut m: Vec<f64> = low
                .iter()
                .filter(|x| x.kind != RootKind::Zero)
                .map(|x| x.lambda.norm())
                .collect();
            m.sort_by(f64::total_cmp);
            1e-3 * m.get(m.len() / 2).copied().unwrap_or(1.0)
        };
        PolySource {
            model,
            rho,
            r,
            degree,
            small,
            circle,
            so,
        }
    }

    // The coefficients at one speed, before and after charpoly::scaled's normalization.
    /// The raw coefficients at `v` on the circle of `radius`.
    fn raw(&self, v: f64, radius: f64) -> Option<Vec<f64>> {
        let mut so = self.so.borrow_mut();
        self.model.second_order_into(
            &FlightPoint {
                speed: v,
                density: self.rho,
            },
            &mut so,
        );
        charpoly::coefficients(&so, radius, self.r, &mut self.circle.borrow_mut())
    }

    /// The normalized polynomial at `v`, None unless usable.
    fn poly(&self, v: f64, radius: f64) -> Result<Option<charpoly::ScaledPoly>, NumericError> {
        if !(v.is_finite() && v > 0.0) {
            return Err(NumericError::Eigen {
                speed: v,
                detail: "speed must be positive and finite".into(),
            });
        }
        Ok(self
            .raw(v, radius)
            .and_then(|a| charpoly::normalized(radius, a))
            .filter(|p| usable(p, self.degree)))
    }

    /// A root of det D(s) at `v` by Newton from `guess`.
    fn refine(&self, v: f64, guess: C64) -> Option<(C64, f64)> {
        let mut so = self.so.borrow_mut();
        self.model.second_order_into(
            &FlightPoint {
                speed: v,
                density: self.rho,
            },
            &mut so,
        );
        charpoly::refine_root(&so, guess)
    }

    /// c_r at `v` on the small circle; an error where it is not finite.
    fn c_at(&self, v: f64) -> Result<f64, NumericError> {
        let c = charpoly::low_coefficient(
            &self.model.second_order(&FlightPoint {
                speed: v,
                density: self.rho,
            }),
            self.r,
            self.small,
        );
        if c.is_finite() {
            Ok(c)
        } else {
            Err(NumericError::Eigen {
                speed: v,
                detail: "divergence determinant not finite".into(),
            })
        }
    }
}

/// The grid's polynomials: one per grid speed, the patches, and which one each speed was taken
/// from.
struct GridPolys {
    polys: Vec<charpoly::ScaledPoly>,
    patches: Vec<charpoly::SpeedPatch>,
    patch_of: Vec<Option<usize>>,
}

/// The polynomial at every grid speed, from patches where they hold; None where one is unusable.
fn grid_polys(
    src: &PolySource,
    grid: &[f64],
    radius0: f64,
    cancel: &Cancel,
) -> Result<Option<GridPolys>, NumericError> {
    let (model, r, degree) = (src.model, src.r, src.degree);
    let poly = |v: f64, radius: f64| src.poly(v, radius);
    let raw = |v: f64, radius: f64| src.raw(v, radius);
    let mut polys: Vec<charpoly::ScaledPoly> = Vec::with_capacity(grid.len());
    let mut radius = radius0;
    // c_j has degree N - j in V (charpoly::SpeedPatch), the kept ones N - r at most.
    let speed_degree = 2 * model.n() + model.n() * model.motion_lags() - r;
    // Speeds within a factor f = min(3, 1e5^(1/(N - r))): one patch of exact polynomials in V
    // where it has many more grid speeds than nodes (a coefficient of degree N - r then changes
    // by at most f^(N - r) = 1e5 in it), checked between nodes at both ends against the exact
    // polynomial (to 1e-12; the paper aircraft's patches reach 1e-14, the fitted six-term model's
    // 1.2e-13); elsewhere, or if a check fails (a model not polynomial in V), every speed
    // exactly.
    let span = 1e5f64.powf(1.0 / speed_degree as f64).min(3.0);
    // The patches, and which one each grid speed was taken from.
    let mut patches: Vec<charpoly::SpeedPatch> = Vec::new();
    let mut patch_of: Vec<Option<usize>> = vec![None; grid.len()];
    let mut k = 0;
    while k < grid.len() {
        cancel.check_numeric()?;
        let mut end = k + 1;
        while end < grid.len() && grid[end] <= span * grid[k] {
            end += 1;
        }
        // A patch costs N + 4 exact polynomials (nodes, its circle, two checks).
        let patch = if end - k > speed_degree + 8 {
            speed_patch(&poly, &raw, grid[k], grid[end - 1], radius, speed_degree)?
        } else {
            None
        };
        if let Some(patch) = patch {
            for &v in &grid[k..end] {
                let Some(p) = patch.at(v).filter(|p| usable(p, degree)) else {
                    return Ok(None);
                };
                polys.push(p);
            }
            radius = patch.radius();
            patch_of[k..end].fill(Some(patches.len()));
            patches.push(patch);
        } else {
            for &v in &grid[k..end] {
                let Some(p) = poly(v, radius)? else {
                    return Ok(None);
                };
                radius = p.balanced_radius();
                polys.push(p);
            }
        }
        k = end;
    }
    Ok(Some(GridPolys {
        polys,
        patches,
        patch_of,
    }))
}

/// What a flutter crossing found on the polynomial grid reads: the source, the grid with its
/// polynomials and Hurwitz determinants `hs`, the lowest speed's roots and its tracker.
struct PolyScan<'a, 'm> {
    src: &'a PolySource<'m>,
    grid: &'a [f64],
    gp: &'a GridPolys,
    hs: &'a [f64],
    low: &'a [Root],
    start: &'a Tracker<'m>,
}

impl PolyScan<'_, '_> {
    /// The labelled crossing where H changes sign over grid interval k (None: no pair on the axis).
    fn flutter_crossing(
        &self,
        k: usize,
        h_lo: f64,
        h_hi: f64,
        scratch: &mut Vec<f64>,
    ) -> Result<Option<FlutterCrossing>, NumericError> {
        let (src, grid, hs) = (self.src, self.grid, self.hs);
        let (model, rho, degree) = (src.model, src.rho, src.degree);
        let (polys, patches, patch_of) = (&self.gp.polys, &self.gp.patches, &self.gp.patch_of);
        let poly = |v: f64, radius: f64| src.poly(v, radius);
        let refine = |v: f64, guess: C64| src.refine(v, guess);
        let lo = &polys[k - 1];
        // To 1e-9: the polish's secant steps in speed take the rest.
        // Inside a patch whose H changes sign here too, on the patch (its H is that of the
        // exact polynomials to their rounding), else on exact polynomials.
        let inside = match (patch_of[k - 1], patch_of[k]) {
            (Some(a), Some(b)) if a == b && sign_change(hs[k - 1], hs[k]) => Some(&patches[a]),
            _ => None,
        };
        let v_h = match inside {
            Some(patch) => {
                let mut f = |x: f64| {
                    patch
                        .at(x)
                        .filter(|p| usable(p, degree))
                        .map(|p| p.hurwitz_with(scratch))
                        .ok_or_else(|| degenerate(x))
                };
                root_in_bracket(&mut f, grid[k - 1], grid[k], hs[k - 1], hs[k], 1e-9)?
            }
            None => {
                let mut f = |x: f64| {
                    poly(x, lo.radius)?
                        .map(|p| p.hurwitz())
                        .ok_or_else(|| degenerate(x))
                };
                root_in_bracket(&mut f, grid[k - 1], grid[k], h_lo, h_hi, 1e-9)?
            }
        };
        // H also vanishes where two real roots are opposite; only a pair on the axis counts.
        // The crossing is then polished on det D(s) itself (Newton from the polynomial's
        // root, secant steps in speed), so its accuracy does not depend on the
        // interpolated coefficients; where that cannot vouch for itself, on the eigenvalues.
        let polished = match polish_on_polynomial(
            &poly,
            &refine,
            v_h,
            grid[k - 1],
            grid[k],
            lo.radius,
            scratch,
        )? {
            Some(x) => x,
            None => polish(model, rho, v_h, grid[k - 1], grid[k])?,
        };
        let Some((vc, root, rising)) = polished else {
            return Ok(None);
        };
        // Newton cannot follow a pair back through the double real root it was born from;
        // then the labels are carried over the grid by eigenvectors, as the eigenvalue path does.
        let mode = match label_back(&polys[..k], grid, self.low, root, &poly)? {
            Some(m) => m,
            None => {
                let mut t = self.start.clone();
                for &v in &grid[..k] {
                    t.advance(v)?;
                }
                nearest_label(t.advance(vc)?, root)
            }
        };
        Ok(Some(flutter_at(model, vc, root, rising, mode)))
    }

    /// The divergence crossing where c_r (`c_exact`) changes sign over grid interval k, if any.
    fn divergence_crossing(
        &self,
        k: usize,
        stable: bool,
        c_exact: &mut dyn FnMut(usize) -> Result<f64, NumericError>,
    ) -> Result<Option<DivergenceCrossing>, NumericError> {
        let (src, grid, polys) = (self.src, self.grid, &self.gp.polys);
        let model = src.model;
        let lo = &polys[k - 1];
        let (a_lo, a_hi) = (lo.a[0], polys[k].a[0]);
        if (a_lo > 0.0) != (a_hi > 0.0) || a_lo.abs().min(a_hi.abs()) < 1e-9 {
            let (c_prev, c) = (c_exact(k - 1)?, c_exact(k)?);
            if sign_change(c_prev, c) {
                let mut f = |x: f64| src.c_at(x);
                let vc = root_in_bracket(&mut f, grid[k - 1], grid[k], c_prev, c, 1e-13)?;
                let onset = (c > 0.0) != stable;
                return Ok(Some(DivergenceCrossing {
                    speed: vc,
                    speed_ratio: model.reference_speed().map(|r| vc / r),
                    onset,
                }));
            }
        }
        Ok(None)
    }
}

/// a and b are non-zero and of opposite signs.
fn sign_change(a: f64, b: f64) -> bool {
    (a > 0.0) != (b > 0.0) && a != 0.0 && b != 0.0
}

/// `cache[i]`, computed by `f` the first time.
fn cached(
    cache: &mut [Option<f64>],
    i: usize,
    f: impl FnOnce() -> Result<f64, NumericError>,
) -> Result<f64, NumericError> {
    if let Some(x) = cache[i] {
        return Ok(x);
    }
    let x = f()?;
    cache[i] = Some(x);
    Ok(x)
}

fn usable(p: &charpoly::ScaledPoly, degree: usize) -> bool {
    p.degree() == degree && p.a[degree] > 0.0 && p.a.iter().all(|x| x.is_finite())
}

/// A [`charpoly::SpeedPatch`] over [v_lo, v_hi] on the balanced circle of its middle speed, if it
/// reproduces the exact polynomial between its outermost nodes at both ends to 1e-12 of that
/// speed's largest coefficient (None otherwise: the caller then takes every speed exactly).
fn speed_patch(
    poly: &dyn Fn(f64, f64) -> Result<Option<charpoly::ScaledPoly>, NumericError>,
    raw: &dyn Fn(f64, f64) -> Option<Vec<f64>>,
    v_lo: f64,
    v_hi: f64,
    radius: f64,
    speed_degree: usize,
) -> Result<Option<charpoly::SpeedPatch>, NumericError> {
    let Some(middle) = poly(0.5 * (v_lo + v_hi), radius)? else {
        return Ok(None);
    };
    let rho = middle.balanced_radius();
    let Some(patch) =
        charpoly::SpeedPatch::fit(v_lo, v_hi, rho, speed_degree, &mut |v| raw(v, rho))
    else {
        return Ok(None);
    };
    // Near the ends, where a wrong degree shows first and the low end's smaller coefficients
    // carry the patch's absolute rounding.
    for x in [0.003, 0.997] {
        let v = v_lo + (v_hi - v_lo) * x;
        let (Some(exact), fitted) = (raw(v, rho), patch.coefficients(v)) else {
            return Ok(None);
        };
        let err = exact
            .iter()
            .zip(&fitted)
            .fold(0.0f64, |e, (a, b)| e.max((a - b).abs()));
        let close = err <= 1e-12 * charpoly::max_abs(&exact); // false for NaN too
        if exact.len() != fitted.len() || !close {
            return Ok(None);
        }
    }
    Ok(Some(patch))
}

/// The oscillatory root nearest the imaginary axis at `v` (None unless within 1e-3 of it), the
/// speed in [lo, hi] where its real part vanishes by secant steps on the eigenvalues, and whether
/// that real part rises with speed (onset).
fn polish(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    lo: f64,
    hi: f64,
) -> Result<Option<(f64, C64, bool)>, NumericError> {
    let nearest_axis = |v: f64| -> Result<Vec<C64>, NumericError> {
        let (_, sys) = system_at(model, rho, v)?;
        let ev = eigenvalues(&sys)?;
        let scale = ev
            .iter()
            .map(|e| e.norm())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        Ok(ev
            .into_iter()
            .filter(|e| e.im > 1e-9 * scale && e.norm() > ZERO_TOL * scale)
            .collect())
    };
    let ev = nearest_axis(v)?;
    let Some(root) = ev
        .iter()
        .min_by(|a, b| (a.re.abs() / a.norm()).total_cmp(&(b.re.abs() / b.norm())))
        .copied()
    else {
        return Ok(None);
    };
    if root.re.abs() > 1e-3 * root.norm() {
        return Ok(None);
    }
    // Schur's eigenvalues are backward stable: no rounding estimate to check.
    let mut at = |v: f64, guess: C64| -> Result<Option<(C64, f64)>, NumericError> {
        Ok(nearest_axis(v)?
            .into_iter()
            .min_by(|a, b| (a - guess).norm().total_cmp(&(b - guess).norm()))
            .map(|x| (x, 0.0)))
    };
    secant_to_axis(&mut at, v, root, 0.0, lo, hi)
}

/// Secant steps in speed from `root` at `v` (with rounding estimate `e0`) to where its real part
/// vanishes, within (lo, hi): `at(v, guess)` is the root near `guess` at speed v and its
/// rounding estimate. The slope comes from v and v + dv (dv = 1e-6 v); a step shorter than dv
/// ends it, with the root interpolated there (off by its curvature times dv^2, 1e-12 of it).
/// None if a root is lost, its rounding exceeds 1e-12 of the speed once divided by the slope,
/// a step leaves the bracket, or four steps do not converge.
fn secant_to_axis(
    at: &mut dyn FnMut(f64, C64) -> Result<Option<(C64, f64)>, NumericError>,
    mut v: f64,
    mut root: C64,
    mut e0: f64,
    lo: f64,
    hi: f64,
) -> Result<Option<(f64, C64, bool)>, NumericError> {
    for _ in 0..4 {
        let dv = 1e-6 * v;
        let Some((next, e1)) = at(v + dv, root)? else {
            return Ok(None);
        };
        let slope = (next.re - root.re) / dv;
        // Written so that a NaN error or slope also gives up.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(e0.max(e1) <= 1e-12 * v * slope.abs()) {
            return Ok(None);
        }
        let step = -root.re / slope;
        if step.abs() < dv {
            return Ok(Some((
                v + step,
                root + (next - root) * (step / dv),
                slope > 0.0,
            )));
        }
        if !(v + step > lo && v + step < hi) {
            return Ok(None);
        }
        let predicted = root + (next - root) * (step / dv);
        v += step;
        let Some((r, e)) = at(v, predicted)? else {
            return Ok(None);
        };
        (root, e0) = (r, e);
    }
    Ok(None)
}

/// [`polish`] on the characteristic polynomial, without eigenvalues: near the zero `v` of
/// H_(d-1) in [lo, hi] the Routh array's auxiliary polynomial gives the pair with
/// s_i + s_j = 0 (two opposite real roots, confirmed by Newton on p: Some(None), nothing
/// crosses); Newton refines it on det D(s), and [`secant_to_axis`] sets its real part to zero
/// (the located zero of an interpolated H can be off by more than one secant step reaches).
/// None (the eigenvalues decide) where it cannot vouch for the answer: no Routh array, Newton
/// leaving the pair, or the secant failing.
/// A crossing polished on the polynomial: speed, root on the axis, and whether it was verified.
type PolishedCrossing = (f64, C64, bool);

#[allow(clippy::too_many_arguments)]
fn polish_on_polynomial(
    poly: &dyn Fn(f64, f64) -> Result<Option<charpoly::ScaledPoly>, NumericError>,
    refine: &dyn Fn(f64, C64) -> Option<(C64, f64)>,
    v: f64,
    lo: f64,
    hi: f64,
    radius: f64,
    scratch: &mut Vec<f64>,
) -> Result<Option<Option<PolishedCrossing>>, NumericError> {
    let Some(p) = poly(v, radius)? else {
        return Ok(None);
    };
    let Some(s2) = p.axis_pair_square(scratch) else {
        return Ok(None);
    };
    if s2 > 1e-6 * radius * radius {
        // Only if p has the two opposite real roots: the Routh array of a polynomial whose
        // coefficients span many decades can be wrong (case 2 with a six-term Wagner fit).
        let sigma = s2.sqrt();
        let real = |x: Option<C64>| x.filter(|r| r.im == 0.0).map(|r| r.re);
        return Ok(
            match (
                real(p.root_near(C64::new(sigma, 0.0))),
                real(p.root_near(C64::new(-sigma, 0.0))),
            ) {
                (Some(a), Some(b)) if (a + b).abs() <= 1e-6 * (a.abs() + b.abs()) => Some(None),
                _ => None,
            },
        );
    }
    if s2 >= 0.0 {
        return Ok(None);
    }
    let guess = C64::new(0.0, (-s2).sqrt());
    let Some((root, e0)) = p.root_near(guess).and_then(|s| refine(v, s)) else {
        return Ok(None);
    };
    if !((root - guess).norm() <= 0.1 * guess.im && root.re.abs() <= 1e-3 * root.norm()) {
        return Ok(None);
    }
    let mut at =
        |v: f64, guess: C64| -> Result<Option<(C64, f64)>, NumericError> { Ok(refine(v, guess)) };
    Ok(secant_to_axis(&mut at, v, root, e0, lo, hi)?.map(Some))
}

/// The label of the upper-half-plane root of `roots` nearest to `root` or its conjugate.
fn nearest_label(roots: &[Root], root: C64) -> String {
    let dist = |x: &Root| {
        (x.lambda - root)
            .norm()
            .min((x.lambda - root.conj()).norm())
    };
    roots
        .iter()
        .filter(|x| x.lambda.im >= 0.0)
        .min_by(|a, b| dist(a).total_cmp(&dist(b)))
        .map_or_else(String::new, |x| x.label.clone())
}

fn degenerate(v: f64) -> NumericError {
    NumericError::Eigen {
        speed: v,
        detail: "the characteristic polynomial lost degree (singular M?)".into(),
    }
}

/// Where [`label_back`]'s walk down in speed stands, for its Newton steps' predictions.
struct Walk {
    // The previous (speed, root) of the walk: Newton starts from the straight-line prediction
    // through the last two, and its answer is kept only when the correction is small against the
    // predicted move (the same branch; near a collision of two real roots it is not), else
    // Newton starts again from the last root, as without a prediction.
    last: Option<(f64, C64)>,
    /// The speed of the walk's current root.
    v_s: f64,
}

impl Walk {
    /// Moves `s` onto `p` at `v` (by the prediction alone if `predicted_only`); false: `s` kept.
    fn step(
        &mut self,
        p: &charpoly::ScaledPoly,
        v: f64,
        s: &mut C64,
        predicted_only: bool,
    ) -> bool {
        let (last, v_s) = (self.last, self.v_s);
        let predicted = match last {
            Some((v_l, s_l)) if v_l != v_s => Some(*s + (*s - s_l) * ((v - v_s) / (v_s - v_l))),
            _ => None,
        };
        // From a prediction one Newton step suffices (its correction is the prediction's error,
        // the answer is then good to its square): the walk needs the branch, not 1e-10.
        let from_prediction = predicted.and_then(|g| {
            p.root_near_within(g, 1e-3)
                .filter(|x| (x - g).norm_sqr() <= 0.01 * (g - *s).norm_sqr())
        });
        let next = if predicted_only {
            from_prediction
        } else {
            from_prediction.or_else(|| p.root_near(*s))
        };
        let Some(next) = next else { return false };
        // A pair this close to the real axis may be about to split into two real roots, going
        // down in speed: which branch continues it is not Newton's to say (the labels are then
        // carried forward by eigenvectors).
        if next.im.abs() < 0.05 * next.re.abs() {
            return false;
        }
        self.last = Some((v_s, *s));
        self.v_s = v;
        *s = next;
        true
    }
}

/// The low-speed label of the root `root` found between `grid[polys.len() - 1]` and the next grid
/// speed: Newton continuation on the stored polynomials down to `grid[0]` (sub-steps where a grid
/// step exceeds 5% of speed and the straight-line prediction does not hold over it), then the
/// nearest labelled root there.
fn label_back(
    polys: &[charpoly::ScaledPoly],
    grid: &[f64],
    low: &[Root],
    root: C64,
    poly: &dyn Fn(f64, f64) -> Result<Option<charpoly::ScaledPoly>, NumericError>,
) -> Result<Option<String>, NumericError> {
    let mut s = root;
    let mut walk = Walk {
        last: None,
        v_s: grid[polys.len()],
    };
    // Down the grid with a stride that doubles (to 16 grid speeds, 5 % of speed) while the
    // prediction holds and falls back to single grid steps where it does not: where the root
    // moves straight, most grid polynomials are not needed to stay on its branch.
    let mut k = polys.len();
    let mut stride = 1usize;
    while k > 0 {
        if stride > 1 {
            let j = k.saturating_sub(stride);
            let ok = grid[j] * 1.05 >= grid[k] && walk.step(&polys[j], grid[j], &mut s, true);
            if ok {
                k = j;
                stride = (2 * stride).min(16);
                continue;
            }
            stride /= 2;
            continue;
        }
        let k1 = k - 1;
        let v_above = grid[k];
        let sub = ((v_above / grid[k1]).ln() / 0.05).ceil().max(1.0) as usize;
        // Where the prediction holds, a grid step longer than 5 % needs no sub-steps either.
        if sub > 1 && walk.step(&polys[k1], grid[k1], &mut s, true) {
            k = k1;
            stride = 2;
            continue;
        }
        for j in 1..sub {
            let v = v_above * (grid[k1] / v_above).powf(j as f64 / sub as f64);
            let Some(p) = poly(v, polys[k1].radius)? else {
                return Ok(None);
            };
            if !walk.step(&p, v, &mut s, false) {
                return Ok(None);
            }
        }
        if !walk.step(&polys[k1], grid[k1], &mut s, false) {
            return Ok(None);
        }
        k = k1;
        stride = 2;
    }
    let s = if s.im < 0.0 { s.conj() } else { s };
    Ok(low
        .iter()
        .filter(|x| x.kind == RootKind::Mode && x.lambda.im >= 0.0)
        .min_by(|a, b| (a.lambda - s).norm().total_cmp(&(b.lambda - s).norm()))
        .map(|x| x.label.clone()))
}

/// The eigenvalues of the motion block at speed `v`.
fn eigenvalues_at(model: &dyn Aeroelastic, rho: f64, v: f64) -> Result<Vec<C64>, NumericError> {
    let (_, sys) = system_at(model, rho, v)?;
    eigenvalues(&sys)
}

/// The sign of c_r from the roots: P(s) = c_d prod (s - s_i), so c_r = c_d prod (-s_i) over the
/// roots other than the `r` smallest (the neutral rigid-body roots); complex pairs give
/// |s_i|^2 > 0, so it is (-1)^(real roots > 0), up to the sign of c_d (det M > 0, fixed).
fn divergence_sign(ev: &[C64], r: usize) -> f64 {
    let mut mags: Vec<(f64, usize)> = ev.iter().enumerate().map(|(i, e)| (e.norm(), i)).collect();
    mags.sort_by(|a, b| a.0.total_cmp(&b.0));
    let positive = mags[r.min(mags.len())..]
        .iter()
        .filter(|&&(_, i)| ev[i].im == 0.0 && ev[i].re > 0.0)
        .count();
    if positive % 2 == 0 { 1.0 } else { -1.0 }
}

/// A sampled speed: the flutter margin and the sign of the divergence coefficient there.
#[derive(Debug, Clone, Copy)]
struct Sample {
    v: f64,
    margin: f64,
    /// The root that sets the margin (upper half-plane).
    root: Option<C64>,
    divergence: f64,
}

fn sample(ev: &[C64], v: f64, r: usize) -> Sample {
    let (g, s) = margin(ev);
    Sample {
        v,
        margin: g,
        root: g.is_finite().then(|| if s.im < 0.0 { s.conj() } else { s }),
        divergence: divergence_sign(ev, r),
    }
}

/// Eigenvalues at every grid speed, in parallel (labels tracked to each crossing only).
fn crossings_by_eigenvalues(
    model: &dyn Aeroelastic,
    rho: f64,
    grid: &[f64],
    tracker: Tracker,
    r: usize,
    cancel: &Cancel,
) -> Result<Crossings, NumericError> {
    use rayon::prelude::*;
    // Collected whole, then the first failure in speed order: a parallel collect into Result
    // returns whichever failure a thread met first.
    let samples: Vec<Sample> = grid
        .par_iter()
        .map(|&v| {
            cancel.check_numeric()?;
            Ok(sample(&eigenvalues_at(model, rho, v)?, v, r))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<_, NumericError>>()?;
    crossings_between(model, rho, &samples, tracker, r, cancel)
}

/// Fewest steps of [`crossings_by_continuation`] over the speed range (its longest step).
pub const CONTINUATION_MIN_STEPS: usize = 40;

/// Adaptive continuation in speed on the eigenvalues, the default for models above
/// [`MAX_HURWITZ_DEGREE`]: each root's path is extrapolated (through the last three accepted
/// speeds) and the step accepted when every root lands within 0.1 |Re s| + 1e-4 |s| + 1e-6
/// max|s| of its prediction, nearer to it than half the distance to any other root; the step
/// then grows as q^(-1/3) (at most 2x, to 1/[`CONTINUATION_MIN_STEPS`] of the range) and shrinks
/// likewise on rejection. A root's real part can therefore not cross and come back between
/// samples unnoticed unless its path bends by more than a tenth of its distance to the axis.
fn crossings_by_continuation(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    tracker: Tracker,
    r: usize,
    cancel: &Cancel,
) -> Result<Crossings, NumericError> {
    let span = v1 - v0;
    let (h_max, h_min) = (span / CONTINUATION_MIN_STEPS as f64, span * 1e-7);
    let ev0 = eigenvalues_at(model, rho, v0)?;
    let mut samples = vec![sample(&ev0, v0, r)];
    let mut hist: std::collections::VecDeque<(f64, Vec<C64>)> =
        std::collections::VecDeque::from([(v0, ev0)]);
    let mut h = span * 1e-3;
    let mut v = v0;
    let mut pred: Vec<C64> = Vec::new();
    while v < v1 {
        cancel.check_numeric()?;
        let vn = if v1 - (v + h) < 0.1 * h { v1 } else { v + h };
        let ev = eigenvalues_at(model, rho, vn)?;
        predict(&hist, vn, &mut pred);
        let (ordered, q) = follow(&pred, &ev, r);
        if q > 1.0 && vn - v > h_min {
            h = (vn - v) * (0.8 * q.powf(-1.0 / 3.0)).clamp(0.2, 0.9);
            continue;
        }
        samples.push(sample(&ordered, vn, r));
        hist.push_back((vn, ordered));
        if hist.len() > 3 {
            hist.pop_front();
        }
        h = ((vn - v) * (0.8 * q.max(1e-12).powf(-1.0 / 3.0)).min(2.0)).clamp(h_min, h_max);
        v = vn;
    }
    crossings_between(model, rho, &samples, tracker, r, cancel)
}

/// Each root's value at `v` by Lagrange extrapolation through the accepted speeds in `hist`.
fn predict(hist: &std::collections::VecDeque<(f64, Vec<C64>)>, v: f64, out: &mut Vec<C64>) {
    let m = hist[0].1.len();
    out.clear();
    out.resize(m, C64::new(0.0, 0.0));
    for (a, (va, ea)) in hist.iter().enumerate() {
        let w: f64 = hist
            .iter()
            .enumerate()
            .filter(|&(b, _)| b != a)
            .map(|(_, (vb, _))| (v - vb) / (va - vb))
            .product();
        for (o, e) in out.iter_mut().zip(ea) {
            *o += e * w;
        }
    }
}

/// The roots `ev` in the order of their predictions `pred` (greedy on distance), and the worst
/// ratio of a root's prediction error to what it is allowed (see [`crossings_by_continuation`]);
/// a root as near to another root's prediction as to its own counts as an error too.
fn follow(pred: &[C64], ev: &[C64], r: usize) -> (Vec<C64>, f64) {
    let scale = ev
        .iter()
        .map(|e| e.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let k = CANDIDATES.min(ev.len());
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(pred.len() * k);
    let mut near: Vec<(f64, usize)> = Vec::with_capacity(ev.len());
    let mut second = vec![f64::INFINITY; pred.len()];
    for (i, p) in pred.iter().enumerate() {
        near.clear();
        near.extend(ev.iter().enumerate().map(|(j, e)| ((e - p).norm(), j)));
        if k < near.len() {
            near.select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0));
        }
        near[..k].sort_by(|a, b| a.0.total_cmp(&b.0));
        second[i] = near.get(1).map_or(f64::INFINITY, |x| x.0);
        pairs.extend(near[..k].iter().map(|&(d, j)| (d, i, j)));
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut of = vec![usize::MAX; pred.len()];
    let mut taken = vec![false; ev.len()];
    for &(_, i, j) in &pairs {
        if of[i] == usize::MAX && !taken[j] {
            of[i] = j;
            taken[j] = true;
        }
    }
    // Any left over (their candidates taken, in a cluster of lag roots): the nearest free root.
    for i in 0..pred.len() {
        if of[i] == usize::MAX {
            let j = (0..ev.len())
                .filter(|&j| !taken[j])
                .min_by(|&a, &b| {
                    (ev[a] - pred[i])
                        .norm()
                        .total_cmp(&(ev[b] - pred[i]).norm())
                })
                .unwrap_or(0);
            of[i] = j;
            taken[j] = true;
        }
    }
    // The r smallest roots are the neutral rigid-body ones: not followed.
    let mut mags: Vec<(f64, usize)> = pred
        .iter()
        .enumerate()
        .map(|(i, p)| (p.norm(), i))
        .collect();
    mags.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut q = 0.0f64;
    for &(_, i) in &mags[r.min(mags.len())..] {
        let e = ev[of[i]];
        let d = (e - pred[i]).norm();
        let allowed = 0.1 * e.re.abs() + 1e-4 * e.norm() + 1e-6 * scale;
        q = q.max(d / allowed);
        // A swap within a cluster of real (lag) roots, or of two well-damped roots, changes
        // neither criterion.
        if pred[i].im != 0.0
            && -pred[i].re < 0.3 * pred[i].norm()
            && d > allowed * 1e-2
            && second[i] < 2.0 * d
        {
            q = q.max(2.0);
        }
    }
    (of.iter().map(|&j| ev[j]).collect(), q)
}

/// The flutter crossing between samples `a` and `b` (margins of opposite signs): the rightmost
/// oscillatory root, interpolated to where the margin's chord crosses zero, refined by Newton on
/// det D(s) ([`charpoly::refine_root`]) and moved onto the axis by [`secant_to_axis`]. None
/// where Newton fails or the root it finds is not the rightmost there (the caller then locates
/// the crossing on the eigenvalues).
fn secant_on_dynamic_matrix(
    model: &dyn Aeroelastic,
    rho: f64,
    a: Sample,
    b: Sample,
    so: &mut SecondOrder,
) -> Result<Option<(f64, C64, bool)>, NumericError> {
    let (Some(ra), Some(rb)) = (a.root, b.root) else {
        return Ok(None);
    };
    let x = a.margin / (a.margin - b.margin);
    let v = a.v + x * (b.v - a.v);
    let guess = ra + (rb - ra) * x;
    let mut refine = |v: f64, guess: C64| -> Result<Option<(C64, f64)>, NumericError> {
        model.second_order_into(
            &FlightPoint {
                speed: v,
                density: rho,
            },
            so,
        );
        Ok(charpoly::refine_root(so, guess)
            .filter(|(s, _)| (s - guess).norm() <= 0.1 * guess.norm()))
    };
    let Some((root, e0)) = refine(v, guess)? else {
        return Ok(None);
    };
    secant_to_axis(&mut refine, v, root, e0, a.v, b.v)
}

/// Crossings between consecutive samples: flutter margin sign changes by regula falsi on the
/// eigenvalues, divergence by regula falsi on c_r; labels tracked to each flutter crossing.
fn crossings_between(
    model: &dyn Aeroelastic,
    rho: f64,
    samples: &[Sample],
    tracker: Tracker,
    r: usize,
    cancel: &Cancel,
) -> Result<Crossings, NumericError> {
    let v0 = samples[0].v;
    let mut tracker = tracker;
    let low = tracker.advance(v0)?.to_vec();
    let radius = {
        let mut mags: Vec<f64> = low
            .iter()
            .filter(|x| x.kind != RootKind::Zero)
            .map(|x| x.lambda.norm())
            .collect();
        mags.sort_by(f64::total_cmp);
        1e-3 * mags.get(mags.len() / 2).copied().unwrap_or(1.0)
    };
    let mut flutter = Vec::new();
    let mut divergence = Vec::new();
    let mut c_low = None;
    let mut so = model.second_order(&FlightPoint {
        speed: v0,
        density: rho,
    });
    for w in samples.windows(2) {
        cancel.check_numeric()?;
        let (a, b) = (w[0], w[1]);
        let (g_prev, g) = (a.margin, b.margin);
        if g.is_finite() && g_prev.is_finite() && (g > 0.0) != (g_prev > 0.0) {
            // Secant steps in speed on the crossing root, refined by Newton on det D(s) (n x n
            // determinants, not an eigenvalue problem of the whole state); regula falsi on
            // the eigenvalues where that cannot vouch for itself.
            type OnAxis = Option<(f64, (f64, C64))>;
            let on_axis = |vc: f64| -> Result<OnAxis, NumericError> {
                let m = flutter_margin(model, rho, vc)?;
                Ok((m.0.abs() <= 1e-6 * m.1.norm()).then_some((vc, m)))
            };
            let found = match secant_on_dynamic_matrix(model, rho, a, b, &mut so)? {
                Some((vc, _, _)) => on_axis(vc)?,
                None => None,
            };
            let (vc, (gc, root)) = match found {
                Some(x) => x,
                None => {
                    let mut f = |x: f64| flutter_margin(model, rho, x).map(|m| m.0);
                    let vc = root_in_bracket(&mut f, a.v, b.v, g_prev, g, 1e-13)?;
                    (vc, flutter_margin(model, rho, vc)?)
                }
            };
            // A pair that turned real makes the margin jump; only a true crossing counts.
            if gc.abs() <= 1e-6 * root.norm() {
                // Crossings come in increasing speed: one tracker follows the labels to each.
                let mode = nearest_label(tracker.advance(vc)?, root);
                flutter.push(flutter_at(model, vc, root, g > 0.0, mode));
            }
        }
        if a.divergence != b.divergence {
            let c_lo = divergence_coefficient(model, rho, a.v, r, radius)?;
            let c_hi = divergence_coefficient(model, rho, b.v, r, radius)?;
            let c_first = match c_low {
                Some(c) => c,
                None => *c_low.insert(divergence_coefficient(model, rho, v0, r, radius)?),
            };
            if sign_change(c_lo, c_hi) {
                let mut f = |x: f64| divergence_coefficient(model, rho, x, r, radius);
                let vc = root_in_bracket(&mut f, a.v, b.v, c_lo, c_hi, 1e-13)?;
                let onset = (c_hi > 0.0) != stable_sign(c_first, &low);
                divergence.push(DivergenceCrossing {
                    speed: vc,
                    speed_ratio: model.reference_speed().map(|r| vc / r),
                    onset,
                });
            }
        }
    }
    Ok((low, flutter, divergence))
}

#[allow(clippy::too_many_arguments)]
fn finish(
    model: &dyn Aeroelastic,
    rho: f64,
    v0: f64,
    v1: f64,
    r: usize,
    low: &[Root],
    flutter: Vec<FlutterCrossing>,
    divergence: Vec<DivergenceCrossing>,
) -> Stability {
    let unstable_low = low
        .iter()
        .any(|x| x.kind != RootKind::Zero && x.lambda.re > 0.0);
    let first_f = flutter.iter().find(|f| f.onset);
    let first_d = divergence.iter().find(|d| d.onset);
    let (critical, critical_speed) = Critical::first(
        unstable_low,
        v0,
        first_f.map(|f| f.speed),
        first_d.map(|d| d.speed),
    );
    let mut st = Stability {
        model: model.name().to_string(),
        reference_speed: model.reference_speed(),
        reference_speed_derived: model.reference_speed_derived(),
        density: rho,
        zero_roots: r,
        flutter,
        divergence,
        critical,
        critical_speed,
        searched: [v0, v1],
        summary: String::new(),
        paper: None,
    };
    st.summary = st.summary_text(model.units(), model.reference_symbol());
    st
}

impl Stability {
    /// The first flutter onset.
    pub fn first_flutter(&self) -> Option<&FlutterCrossing> {
        self.flutter.iter().find(|f| f.onset)
    }

    /// The first divergence onset.
    pub fn first_divergence(&self) -> Option<&DivergenceCrossing> {
        self.divergence.iter().find(|d| d.onset)
    }

    /// The critical speed as a ratio of the reference speed.
    pub fn critical_speed_ratio(&self) -> Option<f64> {
        Some(self.critical_speed? / self.reference_speed?)
    }

    /// The paper aircraft's static margin / l.
    pub fn static_margin(&self) -> Option<f64> {
        self.paper.as_ref().map(|p| p.static_margin)
    }

    /// The paper aircraft's Eq. (4) static divergence V_DA / V_DC.
    pub fn static_divergence_ratio(&self) -> Option<f64> {
        self.paper.as_ref()?.divergence_static_ratio
    }

    /// omega_F / omega_0 of the first flutter onset (the paper aircraft's Fig. 6).
    pub fn flutter_frequency_ratio(&self) -> Option<f64> {
        Some(self.first_flutter()?.frequency / self.paper.as_ref()?.bending_frequency)
    }

    /// What the ratios are ratios of: `V_DC` for the paper aircraft, else `V_ref`.
    pub fn reference_symbol(&self) -> &'static str {
        if self.paper.is_some() {
            "V_DC"
        } else {
            "V_ref"
        }
    }

    /// The paper aircraft's analysis: its closed forms attached (the summary then names its
    /// static margin).
    pub fn with_paper(mut self, paper: ClosedForms, units: crate::units::Units) -> Self {
        self.paper = Some(paper);
        self.summary = self.summary_text(units, self.reference_symbol());
        self
    }

    /// The one-sentence verdict, ratios of the reference speed called `reference`.
    fn summary_text(&self, units: crate::units::Units, reference: &str) -> String {
        let (first_f, first_d) = (self.first_flutter(), self.first_divergence());
        let sp = |v: f64| match self.reference_speed {
            Some(r) => format!("V = {v:.2} {} ({:.4} {reference})", units.speed(), v / r),
            None => format!("V = {v:.2} {}", units.speed()),
        };
        let [v0, v1] = self.searched;
        match self.critical {
            Critical::Flutter => {
                let f = first_f.expect("flutter");
                format!(
                    "Flutter is critical: the {} mode goes unstable at {} at {:.2} rad/s (k = {:.4}){}.",
                    f.mode,
                    sp(f.speed),
                    f.frequency,
                    f.reduced_frequency,
                    match first_d {
                        Some(d) => format!(", before divergence at {}", sp(d.speed)),
                        None => ", with no divergence in the searched range".into(),
                    }
                )
            }
            Critical::Divergence => format!(
                "Divergence is critical: a real root crosses zero at {}{}.",
                sp(first_d.expect("divergence").speed),
                match first_f {
                    Some(f) => format!(", below the flutter speed {}", sp(f.speed)),
                    None => ", with no flutter in the searched range".into(),
                }
            ),
            Critical::UnstableAtLowSpeed => match &self.paper {
                Some(p) => format!(
                    "The aircraft is unstable already at {} (static margin {:+.4} l): a rigid-body instability.",
                    sp(v0),
                    p.static_margin
                ),
                None => format!("The model is unstable already at {}.", sp(v0)),
            },
            Critical::None => format!("No instability between {} and {}.", sp(v0), sp(v1)),
        }
    }
}
