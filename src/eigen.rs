//! Eigen analysis of M s^2 + B s + K: characteristic polynomial, roots, mode shapes, labels by continuity.
//!
//! The first column of K is zero and B[:,0] is proportional to K[:,2], so s^2 divides
//! det(M s^2 + B s + K) exactly (altitude and flight-path roots). The remaining quartic
//! carries the pitch and bending modes; its roots are polished by Newton's method.

use nalgebra::{Complex, Matrix4, Vector3};
use serde::Serialize;

use crate::model::{Mbk, Model};

pub type C64 = Complex<f64>;

/// Physical name of a root, assigned at low speed and carried by continuity.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize, PartialOrd, Ord,
)]
#[serde(rename_all = "kebab-case")]
pub enum Label {
    Altitude,
    FlightPath,
    Pitch,
    Bending,
}

impl Label {
    /// The oscillatory mode called `name` (`pitch` or `bending`).
    pub fn mode_from_name(name: &str) -> Option<Label> {
        match name {
            "pitch" => Some(Label::Pitch),
            "bending" => Some(Label::Bending),
            _ => None,
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Label::Altitude => "altitude",
            Label::FlightPath => "flight-path",
            Label::Pitch => "pitch",
            Label::Bending => "bending",
        }
    }
}

/// Coefficients (ascending powers) of det(M s^2 + B s + K) / s^2: a0 + a1 s + ... + a4 s^4.
pub fn quartic(mbk: &Mbk) -> [f64; 5] {
    // Entry (i, j) of M s^2 + B s + K as coefficients [s^0, s^1, s^2].
    let entry = |i: usize, j: usize| [mbk.k[(i, j)], mbk.b[(i, j)], mbk.m[(i, j)]];
    let mut det = [0.0f64; 7];
    for (perm, sign) in [
        ([0, 1, 2], 1.0),
        ([1, 2, 0], 1.0),
        ([2, 0, 1], 1.0),
        ([0, 2, 1], -1.0),
        ([2, 1, 0], -1.0),
        ([1, 0, 2], -1.0),
    ] {
        let (a, b, c) = (entry(0, perm[0]), entry(1, perm[1]), entry(2, perm[2]));
        let mut ab = [0.0f64; 5];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                ab[i + j] += x * y;
            }
        }
        for (i, x) in ab.iter().enumerate() {
            for (j, y) in c.iter().enumerate() {
                det[i + j] += sign * x * y;
            }
        }
    }
    [det[2], det[3], det[4], det[5], det[6]]
}

fn eval_poly(a: &[f64], s: C64) -> (C64, C64) {
    let mut p = C64::new(0.0, 0.0);
    let mut dp = C64::new(0.0, 0.0);
    for &c in a.iter().rev() {
        dp = dp * s + p;
        p = p * s + c;
    }
    (p, dp)
}

/// The four roots of the quartic, polished; conjugate pairs are exactly conjugate.
pub fn quartic_roots(a: &[f64; 5]) -> Option<[C64; 4]> {
    if !(a[4].is_finite() && a[4] != 0.0) || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let n = [a[0] / a[4], a[1] / a[4], a[2] / a[4], a[3] / a[4]];
    let comp = Matrix4::new(
        0.0, 0.0, 0.0, -n[0], 1.0, 0.0, 0.0, -n[1], 0.0, 1.0, 0.0, -n[2], 0.0, 0.0, 1.0, -n[3],
    );
    let ev = comp.complex_eigenvalues();
    let mut roots = [C64::new(0.0, 0.0); 4];
    for (r, e) in roots.iter_mut().zip(ev.iter()) {
        let mut s = *e;
        for _ in 0..3 {
            let (p, dp) = eval_poly(a, s);
            if dp.norm_sqr() == 0.0 {
                break;
            }
            let step = p / dp;
            if !step.re.is_finite() || !step.im.is_finite() || abs(step) > 1e-3 * (1.0 + abs(s)) {
                break;
            }
            s -= step;
        }
        *r = s;
    }
    // Snap nearly-real roots to the real axis.
    for r in roots.iter_mut() {
        if r.im.abs() < 1e-10 * (1.0 + abs(*r)) {
            r.im = 0.0;
        }
    }
    roots
        .iter()
        .all(|r| r.re.is_finite() && r.im.is_finite())
        .then_some(roots)
}

/// The four roots by Newton's method from `guess` (the roots a small speed step earlier): the
/// continuation that makes tracking cheap. None, and the caller falls back to the companion
/// matrix, unless every start converges and the four results are distinct (then they are all
/// the roots of the quartic).
fn quartic_roots_near(a: &[f64; 5], guess: &[C64; 4]) -> Option<[C64; 4]> {
    if !(a[4].is_finite() && a[4] != 0.0) || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mut out = *guess;
    for r in out.iter_mut() {
        let mut s = *r;
        let mut converged = false;
        for _ in 0..12 {
            let (p, dp) = eval_poly(a, s);
            if dp.norm_sqr() == 0.0 {
                return None;
            }
            let step = p / dp;
            s -= step;
            if !(s.re.is_finite() && s.im.is_finite()) {
                return None;
            }
            if abs(step) <= 1e-14 * (1.0 + abs(s)) {
                converged = true;
                break;
            }
        }
        if !converged {
            return None;
        }
        if s.im.abs() < 1e-10 * (1.0 + abs(s)) {
            s.im = 0.0;
        }
        *r = s;
    }
    for i in 0..4 {
        for j in i + 1..4 {
            if abs(out[i] - out[j]) <= 1e-7 * (1.0 + abs(out[i])) {
                return None;
            }
        }
    }
    Some(out)
}

/// Mode shape xi = [w/l, h/l, theta] at a root: a null vector of M s^2 + B s + K, normalized so the
/// largest component has magnitude 1 and theta has phase 0 (when theta is not ~0).
pub fn mode_shape_at(mbk: &Mbk, s: C64) -> Vector3<C64> {
    let p = |i: usize, j: usize| {
        C64::from(mbk.m[(i, j)]) * s * s + C64::from(mbk.b[(i, j)]) * s + C64::from(mbk.k[(i, j)])
    };
    let row = |i: usize| Vector3::new(p(i, 0), p(i, 1), p(i, 2));
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let cross = |a: &Vector3<C64>, b: &Vector3<C64>| {
        Vector3::new(
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        )
    };
    let cands = [cross(&r0, &r1), cross(&r0, &r2), cross(&r1, &r2)];
    let mut v = cands
        .into_iter()
        .max_by(|a, b| a.norm_squared().total_cmp(&b.norm_squared()))
        .unwrap();
    let big = v.iter().map(|c| c.norm_sqr()).fold(0.0, f64::max).sqrt();
    if big > 0.0 {
        let refc = if abs(v[2]) > 1e-6 * big {
            v[2] / abs(v[2])
        } else {
            C64::new(1.0, 0.0)
        };
        v /= refc * big;
    }
    v
}

/// One root of the coupled system with its shape and label.
#[derive(Debug, Clone)]
pub struct PaperRoot {
    pub lambda: C64,
    /// [w/l, h/l, theta]; None for the altitude / flight-path roots.
    pub shape: Option<Vector3<C64>>,
    pub label: Label,
}

impl PaperRoot {
    /// Undamped natural frequency |s| [rad/s].
    pub fn natural_frequency(&self) -> f64 {
        self.lambda.norm()
    }
    /// Damping ratio zeta = -Re(s)/|s|, 0 for s = 0.
    pub fn damping_ratio(&self) -> f64 {
        let n = self.lambda.norm();
        if n == 0.0 { 0.0 } else { -self.lambda.re / n }
    }
}

/// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2).
/// |z| without `hypot`'s overflow guard (roots and shapes here are far from overflow); the
/// tracker calls it dozens of times per step.
#[inline]
fn abs(z: C64) -> f64 {
    z.norm_sqr().sqrt()
}

fn mac(a: &Vector3<C64>, b: &Vector3<C64>) -> f64 {
    let num = a.dotc(b).norm_sqr();
    let den = a.norm_squared() * b.norm_squared();
    if den == 0.0 { 0.0 } else { num / den }
}

const PERMS4: [[usize; 4]; 24] = {
    let mut out = [[0usize; 4]; 24];
    let mut n = 0;
    let mut a = 0;
    while a < 4 {
        let mut b = 0;
        while b < 4 {
            let mut c = 0;
            while c < 4 {
                if a != b && a != c && b != c && a + b + c <= 6 && 6 - a - b - c < 4 {
                    let d = 6 - a - b - c;
                    if d != a && d != b && d != c {
                        out[n] = [a, b, c, d];
                        n += 1;
                    }
                }
                c += 1;
            }
            b += 1;
        }
        a += 1;
    }
    out
};

/// The unlabelled elastic/short-period roots with shapes at one speed.
fn raw_roots(mbk: &Mbk) -> Option<[(C64, Vector3<C64>); 4]> {
    let roots = quartic_roots(&quartic(mbk))?;
    Some(roots.map(|s| (s, mode_shape_at(mbk, s))))
}

/// Like [`raw_roots`], continuing from the roots `near` (falls back to the companion matrix).
fn raw_roots_near(mbk: &Mbk, near: &[C64; 4]) -> Option<[(C64, Vector3<C64>); 4]> {
    let a = quartic(mbk);
    let roots = quartic_roots_near(&a, near).or_else(|| quartic_roots(&a))?;
    Some(roots.map(|s| (s, mode_shape_at(mbk, s))))
}

/// Follows the four non-zero roots over increasing speed, labelling them by continuity.
#[derive(Debug, Clone)]
pub struct PaperTracker {
    prev: [(C64, Vector3<C64>, Label); 4],
    pub ratio: f64,
}

/// Speed ratio V/V_DC at which labels are first assigned, and the first tracking step.
pub const LABEL_RATIO: f64 = 0.02;
pub const TRACK_STEP: f64 = 0.005;
/// Adaptive tracking bounds (see [`PaperTracker::advance`]).
pub const TRACK_STEP_MAX: f64 = 0.04;
pub const TRACK_STEP_MIN: f64 = 0.000625;

impl PaperTracker {
    /// Starts at V/V_DC = LABEL_RATIO: the pair of higher frequency is the bending mode.
    pub fn new(model: &Model) -> Option<Self> {
        let r = raw_roots(&model.at_ratio(LABEL_RATIO))?;
        let mut idx: Vec<usize> = (0..4).collect();
        idx.sort_by(|&i, &j| {
            r[i].0
                .im
                .abs()
                .total_cmp(&r[j].0.im.abs())
                .then(r[i].0.re.total_cmp(&r[j].0.re))
        });
        let mut prev = r.map(|(s, v)| (s, v, Label::Pitch));
        for &i in &idx[2..] {
            prev[i].2 = Label::Bending;
        }
        Some(PaperTracker {
            prev,
            ratio: LABEL_RATIO,
        })
    }

    /// Moves to `ratio` and returns the labelled roots. Steps adapt: up to TRACK_STEP_MAX while
    /// the pairing of old and new roots is unambiguous (the best permutation far cheaper than
    /// the next), halved down to TRACK_STEP_MIN where roots approach each other.
    pub fn advance(&mut self, model: &Model, ratio: f64) -> Option<[PaperRoot; 4]> {
        let dir = if ratio >= self.ratio { 1.0 } else { -1.0 };
        let mut h = TRACK_STEP;
        while (ratio - self.ratio) * dir > 1e-15 {
            let step = h.min((ratio - self.ratio).abs());
            let r = if step >= (ratio - self.ratio).abs() {
                ratio
            } else {
                self.ratio + dir * step
            };
            let new = raw_roots_near(&model.at_ratio(r), &self.prev.map(|p| p.0))?;
            let (next, best, second) = assign(&self.prev, &new);
            // The pairing cost grows with the step (root motion); a clear winner is one the next
            // best pairing costs several times more than.
            if step > TRACK_STEP_MIN * 1.000001 && second <= 4.0 * best + 0.5 {
                h = step / 2.0;
                continue;
            }
            self.prev = next;
            self.ratio = r;
            if second > 10.0 * best + 1.0 {
                h = (step * 2.0).min(TRACK_STEP_MAX);
            }
        }
        Some(self.prev.map(|(s, v, l)| PaperRoot {
            lambda: s,
            shape: Some(v),
            label: l,
        }))
    }
}

/// The new roots in the order of `prev` (labels carried over), with the cost of that pairing and
/// of the second-best one.
#[allow(clippy::type_complexity)]
fn assign(
    prev: &[(C64, Vector3<C64>, Label); 4],
    new: &[(C64, Vector3<C64>); 4],
) -> ([(C64, Vector3<C64>, Label); 4], f64, f64) {
    // Pairing cost of previous root i with new root j: shape mismatch plus relative distance.
    let cost: [[f64; 4]; 4] = std::array::from_fn(|i| {
        let (sp, vp, _) = &prev[i];
        std::array::from_fn(|j| {
            let (sn, vn) = &new[j];
            (1.0 - mac(vp, vn)) + abs(sp - sn) / (1.0 + abs(*sp) + abs(*sn)) * 10.0
        })
    });
    let mut best = (f64::INFINITY, PERMS4[0]);
    let mut second = f64::INFINITY;
    for p in PERMS4 {
        let total: f64 = (0..4).map(|i| cost[i][p[i]]).sum();
        if total < best.0 {
            second = best.0;
            best = (total, p);
        } else if total < second {
            second = total;
        }
    }
    (
        std::array::from_fn(|i| (new[best.1[i]].0, new[best.1[i]].1, prev[i].2)),
        best.0,
        second,
    )
}

/// All six roots at V/V_DC = `ratio`, labelled by continuity from low speed, sorted by label
/// then by imaginary part (positive first).
pub fn labelled_roots(model: &Model, ratio: f64) -> Option<Vec<PaperRoot>> {
    let mut t = PaperTracker::new(model)?;
    let four = t.advance(model, ratio)?;
    let mut all = vec![
        PaperRoot {
            lambda: C64::new(0.0, 0.0),
            shape: Some(Vector3::new(
                C64::new(1.0, 0.0),
                C64::new(0.0, 0.0),
                C64::new(0.0, 0.0),
            )),
            label: Label::Altitude,
        },
        PaperRoot {
            lambda: C64::new(0.0, 0.0),
            shape: None,
            label: Label::FlightPath,
        },
    ];
    all.extend(four);
    all.sort_by(|a, b| {
        a.label
            .cmp(&b.label)
            .then(b.lambda.im.total_cmp(&a.lambda.im))
            .then(b.lambda.re.total_cmp(&a.lambda.re))
    });
    Some(all)
}

/// Roots of the uncoupled 1-DOF pitch (M33, B33, K33) and bending (M22, B22, K22) modes.
pub fn uncoupled(mbk: &Mbk) -> [(Label, [C64; 2]); 2] {
    let quad = |m: f64, b: f64, k: f64| {
        let disc = C64::from(b * b - 4.0 * m * k).sqrt();
        [(-b + disc) / (2.0 * m), (-b - disc) / (2.0 * m)].map(|mut z: C64| {
            if z.im.abs() < 1e-12 * (1.0 + z.re.abs()) {
                z.im = 0.0;
            }
            z
        })
    };
    [
        (
            Label::Pitch,
            quad(mbk.m[(2, 2)], mbk.b[(2, 2)], mbk.k[(2, 2)]),
        ),
        (
            Label::Bending,
            quad(mbk.m[(1, 1)], mbk.b[(1, 1)], mbk.k[(1, 1)]),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::paper::Aircraft;

    /// The tracker's Newton continuation returns the same four roots as the companion matrix
    /// (an independent method), at every speed of a sweep through the flutter crossing and the
    /// bending root's split onto the real axis.
    #[test]
    fn val_continuation_roots_equal_companion_roots() {
        for ac in [
            Aircraft::default(),
            Aircraft {
                wing_position: 0.30,
                stabilizer_position: -2.0,
                ..Aircraft::default()
            },
        ] {
            let model = Model::new(&ac, 0.0023769);
            let mut t = PaperTracker::new(&model).unwrap();
            for i in 0..300 {
                let r = 0.03 + 0.005 * i as f64;
                let tracked = t.advance(&model, r).unwrap();
                let direct = quartic_roots(&quartic(&model.at_ratio(r))).unwrap();
                for z in direct {
                    let best = tracked
                        .iter()
                        .map(|x| abs(x.lambda - z) / (1.0 + abs(z)))
                        .fold(f64::INFINITY, f64::min);
                    assert!(
                        best < 1e-9,
                        "V/V_DC = {r}: {z} missing from {:?}",
                        tracked.iter().map(|x| x.lambda).collect::<Vec<_>>()
                    );
                }
            }
        }
    }
}
