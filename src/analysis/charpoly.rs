//! The characteristic polynomial of a (lag-state) model at one speed and its Hurwitz tests.
//!
//! P(s) = det D(s) prod_j (s + r_j)^n, D(s) = M s^2 + C s + K - sum_j L_j s / (s + r_j), is a
//! real polynomial of degree N = 2n + nL whose roots are the motion roots. Its coefficients come
//! from exact interpolation on the circle |s| = rho (N + 1 points, half of them by conjugate
//! symmetry): with rho near the roots' geometric mean the scaled coefficients c_k rho^k are
//! balanced and the interpolation (a unitary DFT) loses nothing. With the r rigid-body zeros
//! stripped, p(s) = sum_k c_(k+r) s^k generalises the paper's quartic: a pair crosses the
//! imaginary axis where the Hurwitz determinant H_(d-1) of p changes sign (Orlando: H_(d-1) is
//! a_d^(d-1) prod_(i<j) (s_i + s_j) up to sign), a real root crosses zero where c_r does.

use nalgebra::Complex;

use crate::model::SecondOrder;

type C64 = Complex<f64>;

/// Scaled coefficients of one speed's polynomial with its r zero roots stripped.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaledPoly {
    /// rho [1/s]: the polynomial is in s' = s / rho.
    pub radius: f64,
    /// a_k = c_(k+r) rho^(k+r) / max, ascending, k = 0..=d (a_d > 0 for a positive-definite M).
    pub a: Vec<f64>,
}

impl ScaledPoly {
    pub fn degree(&self) -> usize {
        self.a.len() - 1
    }

    /// The radius that balances the next speed's coefficients: the geometric mean of the
    /// non-zero roots' magnitudes, |a_0 / a_d|^(1/d) rho.
    pub fn balanced_radius(&self) -> f64 {
        let d = self.degree();
        let g = (self.a[0] / self.a[d]).abs().powf(1.0 / d as f64) * self.radius;
        if g.is_finite() && g > 0.0 {
            g
        } else {
            self.radius
        }
    }

    /// p(s) and p'(s) at an unscaled s, in real arithmetic: with z, z* the roots of
    /// s^2 - r s - q (r = 2 Re z, q = -|z|^2), p = (s^2 - r s - q) Q + b1 s + b0 gives
    /// p(z) = b1 z + b0 and p'(z) = (2z - r) Q(z) + b1 = 2i Im(z) Q(z) + b1, Q(z) the same way
    /// (Goertzel's recurrence: two real multiply-adds per coefficient and pass, against four
    /// multiplications of complex Horner, and a shorter chain).
    fn eval(&self, s: C64) -> (C64, C64) {
        let z = s / self.radius;
        let (r, q) = (2.0 * z.re, -(z.re * z.re + z.im * z.im));
        let a = &self.a;
        let n = a.len() - 1;
        // b_k = a_k + r b_(k+1) + q b_(k+2) down to k = 1; b_k (k >= 2) is Q's coefficient
        // Q_(k-2), fed to Q's own recurrence c_j = Q_j + r c_(j+1) + q c_(j+2), j >= 1.
        let (mut b1, mut b2) = (0.0, 0.0);
        let (mut c1, mut c2) = (0.0, 0.0);
        for k in (1..=n).rev() {
            let b = a[k] + r * b1 + q * b2;
            (b2, b1) = (b1, b);
            if k >= 3 {
                let c = b + r * c1 + q * c2;
                (c2, c1) = (c1, c);
            }
        }
        // Here b1 = b_1, b2 = b_2 = Q_0, and c1 = c_1, c2 = c_2 of Q (zero where Q is shorter).
        let p = C64::new(b1 * z.re + a[0] + q * b2, b1 * z.im);
        let q_at = if n >= 2 {
            C64::new(c1 * z.re + b2 + q * c2, c1 * z.im)
        } else {
            C64::new(0.0, 0.0)
        };
        let dp = C64::new(b1 - 2.0 * z.im * q_at.im, 2.0 * z.im * q_at.re);
        (p, dp / self.radius)
    }

    /// The root of p nearest to `guess` by Newton's method, to 1e-10 relative or until rounding
    /// stalls it (enough to follow a root). None if it does not converge.
    pub fn root_near(&self, guess: C64) -> Option<C64> {
        self.root_near_within(guess, 1e-10)
    }

    /// [`Self::root_near`], converged once a Newton step is at most `tol` of the root.
    pub fn root_near_within(&self, guess: C64, tol: f64) -> Option<C64> {
        let mut s = guess;
        let mut prev = f64::INFINITY;
        for _ in 0..60 {
            let (p, dp) = self.eval(s);
            if dp.re == 0.0 && dp.im == 0.0 {
                return None;
            }
            // sqrt of norm_sqr, not norm (hypot): no overflow risk at these magnitudes, and
            // hypot was 5 % of the lag-state stability analysis.
            let delta = p / dp;
            let step = delta.norm_sqr().sqrt();
            s -= delta;
            let size = s.norm_sqr().sqrt();
            // A real polynomial's real root is approached along the axis: snap what is left of
            // the imaginary part (it would otherwise shrink into subnormals).
            if s.im.abs() <= 1e-12 * size {
                s.im = 0.0;
            }
            if !(s.re.is_finite() && s.im.is_finite()) {
                return None;
            }
            let scale = size.max(self.radius * 1e-10);
            // Converged, or stalled at the rounding of the coefficients (no quadratic progress
            // any more, already close): far-apart roots limit how well a small one is resolved.
            if step <= tol * scale || (step <= 1e-6 * scale && step > 0.5 * prev) {
                return Some(s);
            }
            prev = step;
        }
        None
    }

    /// The Hurwitz determinant H_(d-1) of p (H_ij = b_(2j-i), b_k = a_(d-k)), by LU with
    /// partial pivoting; for the quartic it is a1 a2 a3 - a4 a1^2 - a0 a3^2.
    pub fn hurwitz(&self) -> f64 {
        self.hurwitz_with(&mut Vec::new())
    }

    /// [`Self::hurwitz`] with `h` as the matrix's scratch (no allocation once it has grown).
    pub fn hurwitz_with(&self, h: &mut Vec<f64>) -> f64 {
        let d = self.degree();
        if d < 2 {
            return 1.0;
        }
        if let Some(x) = self.hurwitz_by_routh(h) {
            return x;
        }
        self.hurwitz_by_lu(h)
    }

    /// H_(d-1) as the product of the Routh array's first column r_2 .. r_d (r_(k+1) =
    /// H_k / H_(k-1)): elimination without pivoting on the Hurwitz matrix, O(d^2) instead of
    /// the LU's O(d^3). None where a multiplier exceeds 1e3 (a small leading entry: no pivoting
    /// to protect it), for the LU to decide.
    fn hurwitz_by_routh(&self, h: &mut Vec<f64>) -> Option<f64> {
        self.routh(h).map(|(prod, _)| prod)
    }

    /// At a zero of H_(d-1): s^2 of the pair of roots with s_i + s_j = 0 (Orlando), from the
    /// Routh array's s^2 row [r0, r1], whose auxiliary polynomial r0 s^2 + r1 then divides p.
    /// Negative: a pair on the imaginary axis, s = +-i sqrt(-s^2); positive: two opposite real
    /// roots. None without a Routh array (d < 3, or a multiplier beyond 1e3).
    pub fn axis_pair_square(&self, h: &mut Vec<f64>) -> Option<f64> {
        if self.degree() < 3 {
            return None;
        }
        let (_, upper) = self.routh(h)?;
        let s2 = -h[upper + 1] / h[upper] * self.radius * self.radius;
        s2.is_finite().then_some(s2)
    }

    /// The Routh array's first-column product H_(d-1) and where its s^2 row starts in `h`.
    fn routh(&self, h: &mut Vec<f64>) -> Option<(f64, usize)> {
        let d = self.degree();
        let w = d / 2 + 1;
        h.clear();
        h.resize(2 * w, 0.0);
        // Rows s^d and s^(d-1): a_d, a_(d-2), ... and a_(d-1), a_(d-3), ...
        for (k, x) in self.a.iter().rev().enumerate() {
            h[(k % 2) * w + k / 2] = *x;
        }
        let (first, second) = h.split_at_mut(w);
        let (mut upper, mut lower) = (first, second);
        let mut upper_first = true;
        let mut prod = lower[0];
        // The row of s^(d-i) has (d - i) / 2 + 1 entries: the rest are zeros it need not touch.
        for i in 2..d {
            let q = upper[0] / lower[0];
            let bounded = q.abs() <= 1e3; // false for NaN too
            if !bounded {
                return None;
            }
            // The new row replaces the upper one: r_new[j] = upper[j + 1] - q lower[j + 1].
            let len = (d - i) / 2 + 1;
            for j in 0..len {
                upper[j] = upper[j + 1] - q * lower[j + 1];
            }
            upper[len] = 0.0;
            std::mem::swap(&mut upper, &mut lower);
            upper_first = !upper_first;
            prod *= lower[0];
        }
        Some((prod, if upper_first { 0 } else { w }))
    }

    /// H_(d-1) by LU with partial pivoting of the Hurwitz matrix.
    fn hurwitz_by_lu(&self, h: &mut Vec<f64>) -> f64 {
        let d = self.degree();
        let m = d - 1;
        // Row i (1-based) holds b_(2j-i), j = 1..=m: b_k = a_(d-k) for 0 <= k <= d, else 0.
        h.clear();
        h.resize(m * m, 0.0);
        for i in 1..=m {
            let row = &mut h[(i - 1) * m..i * m];
            for (j, x) in row.iter_mut().enumerate() {
                let k = 2 * (j + 1);
                if k >= i && k - i <= d {
                    *x = self.a[d - (k - i)];
                }
            }
        }
        det_in_place(h, m)
    }
}

/// Determinant of the m x m row-major matrix in `h` (overwritten) by LU with partial pivoting,
/// for real (the Hurwitz matrix) and complex (D(s)) entries; scratch buffers keep it allocation-
/// free on the per-speed path.
fn det_in_place<T: nalgebra::ComplexField>(h: &mut [T], m: usize) -> T {
    let mut det = T::one();
    for col in 0..m {
        let mut piv = col;
        for x in col + 1..m {
            if h[x * m + col].clone().modulus_squared() > h[piv * m + col].clone().modulus_squared()
            {
                piv = x;
            }
        }
        if h[piv * m + col].is_zero() {
            return T::zero();
        }
        if piv != col {
            for j in 0..m {
                h.swap(piv * m + j, col * m + j);
            }
            det = -det;
        }
        let p = h[col * m + col].clone();
        det *= p.clone();
        let inv = T::one() / p;
        for i in col + 1..m {
            let f = h[i * m + col].clone() * inv.clone();
            // The Hurwitz matrix is half zeros: skip the rows with nothing to eliminate.
            if !f.is_zero() {
                for j in col + 1..m {
                    let w = h[col * m + j].clone();
                    h[i * m + j] -= f.clone() * w;
                }
            }
        }
    }
    det
}

/// det D(s) prod_j (s + r_j)^n, with `work` (n x n) and `lag` (one per lag) as scratch.
fn p_at(so: &SecondOrder, s: C64, work: &mut Vec<C64>, lag: &mut Vec<C64>) -> C64 {
    let n = so.n();
    lag.clear();
    lag.extend(so.lags.iter().map(|l| s / (s + l.rate_1_s)));
    let s2 = s * s;
    let (m, c, k) = (so.m.as_slice(), so.c.as_slice(), so.k.as_slice());
    work.clear();
    // Row-major from the column-major matrices (the determinant does not care, the pivoting does
    // not either).
    for idx in 0..n * n {
        let mut d = s2 * m[idx] + s * c[idx] + k[idx];
        for (f, l) in lag.iter().zip(&so.lags) {
            d -= f * l.gain.as_slice()[idx];
        }
        work.push(d);
    }
    // Small systems by cofactors (the paper aircraft: n = 3), larger by LU.
    let mut det = match n {
        1 => work[0],
        2 => work[0] * work[3] - work[1] * work[2],
        3 => {
            let w = &work[..9];
            w[0] * (w[4] * w[8] - w[5] * w[7]) - w[1] * (w[3] * w[8] - w[5] * w[6])
                + w[2] * (w[3] * w[7] - w[4] * w[6])
        }
        _ => det_in_place(work, n),
    };
    for l in &so.lags {
        det *= (s + l.rate_1_s).powu(n as u32);
    }
    det
}

/// The root of P(s) = det D(s) prod_j (s + r_j)^n nearest `guess` (a root of the interpolated
/// polynomial), by Newton's method on P evaluated directly, its derivative by central
/// differences: accurate to the rounding of det D(s), as an eigenvalue is, where the
/// interpolated coefficients of a high degree are not. Also the last Newton step, the error
/// estimate once rounding stalls it. None if P or the step is not finite.
pub fn refine_root(so: &SecondOrder, guess: C64) -> Option<(C64, f64)> {
    let (mut work, mut lag) = (
        Vec::with_capacity(so.n() * so.n()),
        Vec::with_capacity(so.lags.len()),
    );
    let mut s = guess;
    let mut last = f64::INFINITY;
    for _ in 0..8 {
        // Truncation h^2 of the derivative, rounding eps / h: both far below what Newton needs.
        let h = 1e-6 * s.norm();
        let f = p_at(so, s, &mut work, &mut lag);
        let df = (p_at(so, s + h, &mut work, &mut lag) - p_at(so, s - h, &mut work, &mut lag))
            / (2.0 * h);
        let delta = f / df;
        let step = delta.norm();
        if !step.is_finite() {
            return None;
        }
        if step >= last {
            // Stalled at the rounding of P: this step is noise of the root's own size.
            return Some((s, step));
        }
        s -= delta;
        last = step;
        if step <= 1e-15 * s.norm() {
            break;
        }
    }
    Some((s, last))
}

/// The k-th roots of unity for interpolating polynomials of degree k - 1, computed once.
#[derive(Debug, Clone)]
pub struct Circle {
    unit: Vec<C64>,
    work: Vec<C64>,
    lag: Vec<C64>,
    samples: Vec<C64>,
}

impl Circle {
    /// For the polynomial of a model of `n` coordinates and `lags` motion lags.
    pub fn new(n: usize, lags: usize) -> Self {
        let k = 2 * n + n * lags + 1;
        let unit = (0..k)
            .map(|m| C64::from_polar(1.0, 2.0 * std::f64::consts::PI * m as f64 / k as f64))
            .collect();
        Circle {
            unit,
            work: Vec::with_capacity(n * n),
            lag: Vec::with_capacity(lags),
            samples: Vec::with_capacity(k / 2 + 1),
        }
    }
}

/// The polynomial of `so` on the circle of `radius`, its `r` lowest coefficients (the rigid-body
/// zeros) dropped, scaled so that the largest |a_k| is 1. None if it is not finite, vanishes or
/// `circle` was made for another size.
pub fn scaled(so: &SecondOrder, radius: f64, r: usize, circle: &mut Circle) -> Option<ScaledPoly> {
    normalized(radius, coefficients(so, radius, r, circle)?)
}

/// [`scaled`]'s normalization of the coefficients of [`coefficients`]: the largest |a_k| made 1.
/// None if they vanish, are not finite or are fewer than two.
pub fn normalized(radius: f64, mut a: Vec<f64>) -> Option<ScaledPoly> {
    let top = max_abs(&a);
    if !(top.is_finite() && top > 0.0) || a.len() < 2 {
        return None;
    }
    a.iter_mut().for_each(|x| *x /= top);
    Some(ScaledPoly { radius, a })
}

/// The largest |x| of `a` (0 if empty).
pub fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |t, x| t.max(x.abs()))
}

/// The coefficients c_j rho^j (j = r..=N) of [`scaled`], not normalized.
pub fn coefficients(
    so: &SecondOrder,
    radius: f64,
    r: usize,
    circle: &mut Circle,
) -> Option<Vec<f64>> {
    let big_n = 2 * so.n() + so.n() * so.lags.len();
    let k = big_n + 1;
    if circle.unit.len() != k {
        return None;
    }
    // Samples m = 0..=k/2; the rest are their conjugates.
    let half = k / 2;
    let Circle {
        unit,
        work,
        lag,
        samples,
    } = circle;
    samples.clear();
    for u in unit.iter().take(half + 1) {
        let p = p_at(so, u * radius, work, lag);
        samples.push(p);
    }
    let mut a = Vec::with_capacity(k - r.min(big_n));
    for j in r.min(big_n)..=big_n {
        // c_j rho^j = (1/k) sum_m P(s_m) e^(-i j theta_m), the sum folded by conjugate symmetry.
        let mut acc = samples[0].re;
        let mut idx = 0; // (j m) mod k, stepped without a division
        for (m, pm) in samples.iter().enumerate().skip(1) {
            idx += j;
            if idx >= k {
                idx %= k;
            }
            let u = unit[idx];
            let term = pm.re * u.re + pm.im * u.im;
            // m and k - m are distinct unless 2m = k.
            acc += if 2 * m == k { term } else { 2.0 * term };
        }
        a.push(acc / k as f64);
    }
    Some(a)
}

/// The coefficients of [`coefficients`] on one circle as polynomials in the speed over
/// [v_lo, v_hi], by Chebyshev interpolation: exact (to rounding) for a model whose M, C, K, lag
/// gains and rates are polynomials of degree 0, 1, 2, 2 and 1 in V (a Roger-form model). Then
/// every entry of D(s) prod_j (s + r_j) has total degree 2 + L in (s, V), the determinant N =
/// n (2 + L), and the coefficient c_j of s^j degree at most N - j in V (N - r for the kept
/// ones). One patch of N - r + 1 exact polynomials serves any number of speeds at N - r + 1
/// multiply-adds per coefficient; the caller checks it against an exact polynomial.
#[derive(Debug, Clone)]
pub struct SpeedPatch {
    mid: f64,
    half: f64,
    radius: f64,
    /// Chebyshev coefficients, term-major: term t of polynomial coefficient j at t * len + j.
    cheb: Vec<f64>,
    len: usize,
}

impl SpeedPatch {
    /// Fits the coefficients at the `degree + 1` Chebyshev nodes of [v_lo, v_hi]; `at(v)` gives
    /// them exactly. None if any is missing.
    pub fn fit(
        v_lo: f64,
        v_hi: f64,
        radius: f64,
        degree: usize,
        at: &mut dyn FnMut(f64) -> Option<Vec<f64>>,
    ) -> Option<Self> {
        let m = degree + 1;
        let (mid, half) = (0.5 * (v_lo + v_hi), 0.5 * (v_hi - v_lo));
        let nodes: Vec<f64> = (0..m)
            .map(|i| (std::f64::consts::PI * (i as f64 + 0.5) / m as f64).cos())
            .collect();
        let mut samples: Vec<Vec<f64>> = Vec::with_capacity(m);
        for &x in &nodes {
            samples.push(at(mid + half * x)?);
        }
        let len = samples[0].len();
        if samples.iter().any(|s| s.len() != len) {
            return None;
        }
        let mut cheb = vec![0.0; len * m];
        for (s, &x) in samples.iter().zip(&nodes) {
            // T_t(x_i) = cos(t theta_i).
            for (t, tt) in chebyshev_t(x).take(m).enumerate() {
                let c = tt * if t == 0 { 1.0 } else { 2.0 } / m as f64;
                for (j, x) in s.iter().enumerate() {
                    cheb[t * len + j] += c * x;
                }
            }
        }
        Some(SpeedPatch {
            mid,
            half,
            radius,
            cheb,
            len,
        })
    }

    /// The coefficients at speed `v`, not normalized.
    pub fn coefficients(&self, v: f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.len);
        self.coefficients_into(v, &mut out);
        out
    }

    /// [`Self::coefficients`] into `out`: sum_t c_t T_t(x), T_t by [`chebyshev_t`] once, then
    /// one multiply-add per term and coefficient with no chain between the coefficients
    /// (Clenshaw's chain through every term was three times slower here).
    pub fn coefficients_into(&self, v: f64, out: &mut Vec<f64>) {
        let x = (v - self.mid) / self.half;
        let mut rows = self.cheb.chunks_exact(self.len);
        out.clear();
        out.extend_from_slice(rows.next().expect("one term at least"));
        let acc = &mut out[..];
        for (row, tt) in rows.zip(chebyshev_t(x).skip(1)) {
            for (a, c) in acc.iter_mut().zip(row) {
                *a += tt * c;
            }
        }
    }

    /// The scaled polynomial at speed `v`, as [`scaled`] would give it on this patch's circle.
    pub fn at(&self, v: f64) -> Option<ScaledPoly> {
        normalized(self.radius, self.coefficients(v))
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }
}

/// T_0(x), T_1(x), ... by the recurrence T_(t+1) = 2x T_t - T_(t-1), started from T_(-1) = T_1.
fn chebyshev_t(x: f64) -> impl Iterator<Item = f64> {
    let (mut prev, mut cur) = (x, 1.0);
    std::iter::from_fn(move || {
        let t = cur;
        (prev, cur) = (cur, 2.0 * x * cur - prev);
        Some(t)
    })
}

/// c_r of P, up to a positive factor, from a small circle (`radius` well below every non-zero
/// root): the DFT of P(s) / s^r over 16 points, where the higher coefficients alias in only as
/// radius^16. Interpolation on the balanced circle gives c_r with an absolute error of eps times
/// the largest coefficient, too coarse when the roots spread over decades (a fast lag pole).
pub fn low_coefficient(so: &SecondOrder, r: usize, radius: f64) -> f64 {
    const POINTS: usize = 16;
    let (mut work, mut lag) = (Vec::with_capacity(so.n() * so.n()), Vec::new());
    // theta_m = 2 pi (m + 1/2) / 16: the points m and 15 - m are conjugate, so 8 suffice.
    let mut sum = 0.0;
    for m in 0..POINTS / 2 {
        let theta = 2.0 * std::f64::consts::PI * (m as f64 + 0.5) / POINTS as f64;
        let p = p_at(so, C64::from_polar(radius, theta), &mut work, &mut lag);
        sum += (p * C64::from_polar(radius.powi(-(r as i32)), -(r as f64) * theta)).re;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A 1-DOF system m s^2 + c s + k: P = m s^2 + c s + k exactly.
    #[test]
    fn val_interpolated_coefficients_equal_the_polynomial() {
        let so = SecondOrder {
            m: DMatrix::from_element(1, 1, 2.0),
            c: DMatrix::from_element(1, 1, 0.3),
            k: DMatrix::from_element(1, 1, 50.0),
            lags: vec![crate::model::MotionLag {
                rate_1_s: 4.0,
                gain: DMatrix::from_element(1, 1, 1.5),
            }],
            gust: nalgebra::DVector::zeros(1),
            gust_lags: vec![],
            speed: 1.0,
        };
        // (2 s^2 + 0.3 s + 50)(s + 4) - 1.5 s = 2 s^3 + 8.3 s^2 + 50.2 s - ... : expand exactly.
        let expect = [200.0, 50.0 + 1.2 - 1.5, 0.3 + 8.0, 2.0];
        for radius in [0.5, 3.0, 40.0] {
            let p = scaled(&so, radius, 0, &mut Circle::new(1, 1)).unwrap();
            let top = (0..4)
                .map(|k| (expect[k] * radius.powi(k as i32)).abs())
                .fold(0.0, f64::max);
            for (k, e) in expect.iter().enumerate() {
                let want = e * radius.powi(k as i32) / top;
                assert!(
                    (p.a[k] - want).abs() < 1e-14,
                    "radius {radius} k {k}: {} vs {want}",
                    p.a[k]
                );
            }
        }
    }

    /// The real-arithmetic p and p' equal complex Horner for degrees 1..=14 at complex, real and
    /// imaginary points, on and off the unit circle.
    #[test]
    fn val_eval_equals_complex_horner() {
        let mut seed = 99u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for d in 1..=14 {
            let p = ScaledPoly {
                radius: 1.7,
                a: (0..=d).map(|_| next()).collect(),
            };
            for s in [
                C64::new(0.3, 2.1),
                C64::new(-1.9, 0.0),
                C64::new(0.0, -3.3),
                C64::new(-0.2, 0.05),
                C64::new(2.5, -1.5),
            ] {
                let z = s / p.radius;
                let (mut h, mut dh) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
                let (mut size, mut dsize) = (0.0, 0.0);
                for &c in p.a.iter().rev() {
                    dh = dh * z + h;
                    h = h * z + c;
                    dsize = dsize * z.norm() + size;
                    size = size * z.norm() + c.abs();
                }
                dh /= p.radius;
                let (v, dv) = p.eval(s);
                // Rounding of either method: a few eps per term of sum |a_k z^k| (of p' for p').
                let tol = 1e-15 * (1.0 + d as f64);
                assert!((v - h).norm() <= tol * size, "d {d} s {s}: {v} vs {h}");
                assert!(
                    (dv - dh).norm() <= tol * dsize / p.radius,
                    "d {d} s {s}: {dv} vs {dh}"
                );
            }
        }
    }

    #[test]
    fn val_hurwitz_of_a_quartic_is_the_closed_form() {
        let a = [1.3, 2.1, 3.7, 0.9, 0.4];
        let p = ScaledPoly {
            radius: 1.0,
            a: a.to_vec(),
        };
        let h3 = a[1] * a[2] * a[3] - a[4] * a[1] * a[1] - a[0] * a[3] * a[3];
        assert!((p.hurwitz() - h3).abs() < 1e-13 * h3.abs().max(1.0));
    }

    /// A speed patch of the lag-state paper aircraft (degree N - r = 10 in V) reproduces the exact
    /// coefficients at speeds between its nodes to 1e-12 of the largest, over the range where the
    /// stability grid uses it, and a patch of too low a degree does not (the check would refuse it).
    #[test]
    fn val_speed_patch_equals_exact_coefficients() {
        use crate::model::{Aeroelastic, FlightPoint, Model};
        let model = Model::new(&crate::model::paper::Aircraft::default(), 0.0023769);
        let theory = crate::aero::Theory::Unsteady {
            wagner: crate::aero::JONES_WAGNER.to_vec(),
            kussner: crate::aero::KUSSNER.to_vec(),
        };
        let mm = crate::model::paper::to_matrix_model_with(
            &model,
            crate::units::Units::Us,
            "u",
            &theory,
        );
        let mut circle = Circle::new(3, 2);
        let mut exact = |v: f64| {
            coefficients(
                &mm.second_order(&FlightPoint {
                    speed: v,
                    density: 0.0023769,
                }),
                25.0,
                2,
                &mut circle,
            )
        };
        let (lo, hi) = (1600.0, 2800.0);
        // N - r = 12 - 2: the degree bound the stability grid uses.
        let patch = SpeedPatch::fit(lo, hi, 25.0, 10, &mut exact).unwrap();
        let low = SpeedPatch::fit(lo, hi, 25.0, 8, &mut exact).unwrap();
        let (mut worst, mut worst_low) = (0.0f64, 0.0f64);
        for i in 0..=40 {
            let v = lo + (hi - lo) * (i as f64 + 0.37) / 41.0;
            let e = exact(v).unwrap();
            let top = e.iter().fold(0.0f64, |t, x| t.max(x.abs()));
            let err = |p: &SpeedPatch| {
                p.coefficients(v)
                    .iter()
                    .zip(&e)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
                    / top
            };
            worst = worst.max(err(&patch));
            worst_low = worst_low.max(err(&low));
        }
        assert!(worst < 1e-12, "{worst:e}");
        assert!(worst_low > 1e-9, "{worst_low:e}");
    }

    /// p = (s^2 + w^2) q(s) with q stable: H_(d-1) vanishes and the Routh array's auxiliary gives
    /// s^2 = -w^2; with (s^2 - w^2) instead, two opposite real roots, +w^2; on a circle of radius
    /// rho the answer is in unscaled s.
    #[test]
    fn val_axis_pair_square_is_the_pair_at_a_hurwitz_zero() {
        let mul = |a: &[f64], q: &[f64]| -> Vec<f64> {
            (0..a.len() + q.len() - 1)
                .map(|k| {
                    (0..q.len())
                        .filter(|&i| i <= k && k - i < a.len())
                        .map(|i| q[i] * a[k - i])
                        .sum()
                })
                .collect()
        };
        // q = (s^2 + 0.8 s + 5)(s^2 + 0.3 s + 0.7)(s + 2): stable, degree 5.
        let q = mul(&mul(&[5.0, 0.8, 1.0], &[0.7, 0.3, 1.0]), &[2.0, 1.0]);
        let mut h = Vec::new();
        for (w2, sign) in [(1.7f64, -1.0), (0.4, 1.0), (12.0, -1.0)] {
            for rho in [1.0f64, 3.0] {
                // In s' = s / rho: a_k = c_k rho^k.
                let c = mul(&q, &[-sign * w2, 0.0, 1.0]);
                let a: Vec<f64> = c
                    .iter()
                    .enumerate()
                    .map(|(k, x)| x * rho.powi(k as i32))
                    .collect();
                let top = a.iter().fold(0.0f64, |t, x| t.max(x.abs()));
                let p = ScaledPoly {
                    radius: rho,
                    a: a.iter().map(|x| x / top).collect(),
                };
                assert!(p.hurwitz().abs() < 1e-13, "w2 {w2}: H = {}", p.hurwitz());
                let s2 = p.axis_pair_square(&mut h).unwrap();
                assert!(
                    (s2 - sign * w2).abs() < 1e-12 * w2,
                    "w2 {w2} rho {rho}: {s2}"
                );
            }
        }
    }

    /// Newton on det D(s) from a root perturbed by 1e-6 returns the real-Schur eigenvalue to
    /// 1e-12 of its size, for the lag-state aircraft with a six-term Wagner fit (degree 24, where
    /// the roots of the interpolated polynomial are not that close), and its error estimate says
    /// so.
    #[test]
    fn val_refined_roots_equal_the_eigenvalues() {
        use crate::model::{Aeroelastic, FlightPoint, Model};
        let model = Model::new(&crate::model::paper::Aircraft::default(), 0.0023769);
        let theory = crate::aero::Theory::Unsteady {
            wagner: crate::aero::fit_wagner(6, 1.0).terms,
            kussner: crate::aero::KUSSNER.to_vec(),
        };
        let mm = crate::model::paper::to_matrix_model_with(
            &model,
            crate::units::Units::Us,
            "u",
            &theory,
        );
        let (mut checked, mut worst_interpolated) = (0, 0.0f64);
        for v in [0.4 * model.v_dc, 0.85 * model.v_dc, 2.5 * model.v_dc] {
            let (_, sys) = crate::analysis::general::system_at(&mm, 0.0023769, v).unwrap();
            let ev = crate::analysis::general::eigenvalues(&sys).unwrap();
            let so = mm.second_order(&FlightPoint {
                speed: v,
                density: 0.0023769,
            });
            let scale = ev.iter().fold(0.0f64, |t, e| t.max(e.norm()));
            let nonzero: Vec<f64> = ev
                .iter()
                .map(|e| e.norm())
                .filter(|&x| x > 1e-6 * scale)
                .collect();
            let radius = (nonzero.iter().map(|x| x.ln()).sum::<f64>() / nonzero.len() as f64).exp();
            let p = scaled(
                &so,
                radius,
                ev.len() - nonzero.len(),
                &mut Circle::new(3, so.lags.len()),
            )
            .unwrap();
            // The oscillatory roots (the crossings' kind), well apart from the others.
            for &e in ev.iter().filter(|e| e.im > 1e-3 * scale) {
                let interpolated = p.root_near(e).unwrap();
                worst_interpolated = worst_interpolated.max((interpolated - e).norm() / e.norm());
                let (root, err) = refine_root(&so, e * C64::new(1.0 + 1e-6, 1e-6)).unwrap();
                assert!((root - e).norm() < 1e-12 * e.norm(), "v {v}: {root} vs {e}");
                assert!(err < 1e-11 * e.norm(), "v {v}: error estimate {err:e}");
                checked += 1;
            }
        }
        assert!(checked >= 5, "{checked}");
        // Where the refinement matters: the interpolated polynomial's own roots are off by ~3e-8.
        assert!(worst_interpolated > 1e-10, "{worst_interpolated:e}");
    }

    /// The Routh product equals the pivoted LU's determinant of the Hurwitz matrix, for stable
    /// and unstable polynomials of degree 2..=14 (both signs of H), and a vanishing leading
    /// entry (b1 = 0, where Routh cannot start) goes to the LU.
    #[test]
    fn val_hurwitz_by_routh_equals_lu() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut signs, mut h) = ([0usize; 2], Vec::new());
        for d in 2..=14 {
            for case in 0..40 {
                // Products of stable factors, with one factor made unstable in half the cases.
                let mut a = vec![1.0];
                for f in 0..d / 2 {
                    let (re, im) = (
                        if case % 2 == 1 && f == 0 {
                            0.3
                        } else {
                            -0.2 - next()
                        },
                        0.2 + 2.0 * next(),
                    );
                    let q = [re * re + im * im, -2.0 * re, 1.0];
                    a = (0..a.len() + 2)
                        .map(|k| {
                            (0..3)
                                .filter(|&i| i <= k && k - i < a.len())
                                .map(|i| q[i] * a[k - i])
                                .sum()
                        })
                        .collect();
                }
                if d % 2 == 1 {
                    let r = 0.5 + next();
                    a = (0..a.len() + 1)
                        .map(|k| {
                            if k == 0 {
                                r * a[0]
                            } else if k == a.len() {
                                a[k - 1]
                            } else {
                                r * a[k] + a[k - 1]
                            }
                        })
                        .collect();
                }
                let top = a.iter().fold(0.0f64, |t, x| t.max(x.abs()));
                let p = ScaledPoly {
                    radius: 1.0,
                    a: a.iter().map(|x| x / top).collect(),
                };
                let lu = p.hurwitz_by_lu(&mut h);
                let routh = p.hurwitz_by_routh(&mut h).unwrap_or(lu);
                // Same sign; the value to the rounding of a product of up to 13 pivots (1e-25 at
                // the worst case here, where the two differ in the 10th digit).
                assert!(
                    (routh > 0.0) == (lu > 0.0) && (routh - lu).abs() <= 1e-8 * lu.abs(),
                    "d = {d}, case {case}: {routh} vs {lu}"
                );
                signs[(lu > 0.0) as usize] += 1;
            }
        }
        assert!(signs[0] > 50 && signs[1] > 50, "{signs:?}");
        // p = s^3 + s + 1: b = [1, 0, 1, 1], H_2 = b1 b2 - b0 b3 = -1.
        let p = ScaledPoly {
            radius: 1.0,
            a: vec![1.0, 1.0, 0.0, 1.0],
        };
        assert_eq!(p.hurwitz_by_routh(&mut h), None);
        assert!((p.hurwitz() + 1.0).abs() < 1e-15);
    }
}
