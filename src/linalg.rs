//! Dense non-symmetric eigendecompositions (faer), converted at the boundary to nalgebra types;
//! the hot loops' vectorised sum ([`lane_sum`]) and a golden-section search ([`golden_max`]).
//!
//! nalgebra's real Schur has no eigenvectors and is slow past ~50 states; faer's Hessenberg +
//! multishift QR gives eigenvalues and left/right eigenvectors in one O(n^3) decomposition.
//! Every decomposition runs on the calling thread (`Par::Seq`): callers parallelize over speeds
//! or runs (faer's parallel QR inside one decomposition was slower on 2 cores at 200-300 states).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::linalg::svd;
use faer::{Mat, Par};
use nalgebra::{Complex, DMatrix};

pub type C64 = Complex<f64>;

/// Eigenvalues with right (and optionally left) eigenvectors as columns: A v_i = s_i v_i and
/// u_i^H A = s_i u_i^H. Conjugate pairs come next to each other, upper half-plane first.
#[derive(Debug, Clone)]
pub struct Eigen {
    pub values: Vec<C64>,
    pub right: DMatrix<C64>,
    pub left: Option<DMatrix<C64>>,
}

/// Why a decomposition failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EigenFailure {
    NonFinite,
    NoConvergence,
}

impl std::fmt::Display for EigenFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            EigenFailure::NonFinite => "non-finite matrix or eigenvalue",
            EigenFailure::NoConvergence => "the QR iteration did not converge",
        })
    }
}

fn to_faer(a: &DMatrix<f64>) -> Result<Mat<f64>, EigenFailure> {
    if a.iter().any(|x| !x.is_finite()) {
        return Err(EigenFailure::NonFinite);
    }
    Ok(Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]))
}

/// Eigenvalues with the right and left eigenvector matrices (faer's), where asked for.
type Decomposition = (Vec<C64>, Option<Mat<f64>>, Option<Mat<f64>>);

fn decompose(a: &DMatrix<f64>, left: bool, right: bool) -> Result<Decomposition, EigenFailure> {
    let n = a.nrows();
    assert_eq!(n, a.ncols(), "square matrix");
    if n == 0 {
        return Ok((
            Vec::new(),
            left.then(|| Mat::zeros(0, 0)),
            right.then(|| Mat::zeros(0, 0)),
        ));
    }
    let fa = to_faer(a)?;
    let yes = |b: bool| {
        if b {
            ComputeEigenvectors::Yes
        } else {
            ComputeEigenvectors::No
        }
    };
    let par = Par::Seq;
    let mut buf = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        yes(left),
        yes(right),
        par,
        Default::default(),
    ));
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut ul = left.then(|| Mat::<f64>::zeros(n, n));
    let mut ur = right.then(|| Mat::<f64>::zeros(n, n));
    evd::evd_real(
        fa.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        ul.as_mut().map(|m| m.as_mut()),
        ur.as_mut().map(|m| m.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|_| EigenFailure::NoConvergence)?;
    let values: Vec<C64> = (0..n).map(|i| C64::new(s_re[i], s_im[i])).collect();
    if values
        .iter()
        .any(|s| !(s.re.is_finite() && s.im.is_finite()))
    {
        return Err(EigenFailure::NonFinite);
    }
    Ok((values, ul, ur))
}

/// Up to this size eigenvalues come from nalgebra's real Schur: as fast or faster there (6 us
/// against 12 us at n = 6), and it keeps the small models' eigenvalues what they were.
pub const SMALL: usize = 64;

/// Eigenvalues only (about a third of the work of [`eigen`]).
pub fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<C64>, EigenFailure> {
    if a.nrows() <= SMALL {
        if a.iter().any(|x| !x.is_finite()) {
            return Err(EigenFailure::NonFinite);
        }
        let schur = nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 100_000)
            .ok_or(EigenFailure::NoConvergence)?;
        let ev: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
        if ev.iter().any(|e| !(e.re.is_finite() && e.im.is_finite())) {
            return Err(EigenFailure::NonFinite);
        }
        return Ok(ev);
    }
    Ok(decompose(a, false, false)?.0)
}

/// Eigenvalues and right eigenvectors, and the left ones too if `left`.
pub fn eigen(a: &DMatrix<f64>, left: bool) -> Result<Eigen, EigenFailure> {
    let (values, ul, ur) = decompose(a, left, true)?;
    let right = complex_vectors(&values, ur.as_ref().expect("right vectors"));
    let left = ul.as_ref().map(|u| complex_vectors(&values, u));
    for m in std::iter::once(&right).chain(left.as_ref()) {
        if m.iter().any(|c| !(c.re.is_finite() && c.im.is_finite())) {
            return Err(EigenFailure::NonFinite);
        }
    }
    Ok(Eigen {
        values,
        right,
        left,
    })
}

/// LAPACK's real storage of eigenvectors (a pair's columns j, j+1 = re, im of v_j) as complex
/// columns (v_{j+1} = conj v_j).
fn complex_vectors(values: &[C64], u: &Mat<f64>) -> DMatrix<C64> {
    let n = values.len();
    let mut out = DMatrix::<C64>::zeros(n, n);
    let mut j = 0;
    while j < n {
        if values[j].im == 0.0 || j + 1 == n {
            for i in 0..n {
                out[(i, j)] = C64::new(u[(i, j)], 0.0);
            }
            j += 1;
        } else {
            for i in 0..n {
                out[(i, j)] = C64::new(u[(i, j)], u[(i, j + 1)]);
                out[(i, j + 1)] = C64::new(u[(i, j)], -u[(i, j + 1)]);
            }
            j += 2;
        }
    }
    out
}

/// 2-norm condition number estimate of the eigenvector matrix V (columns scaled to unit
/// norm): sigma_max / sigma_min of V. Large (> 1e8) means a defective or nearly defective
/// matrix, where modal coordinates amplify rounding by that factor.
pub fn vector_condition(v: &DMatrix<C64>) -> f64 {
    let norms: Vec<f64> = v.column_iter().map(|c| c.norm()).collect();
    column_condition(Mat::from_fn(v.nrows(), v.ncols(), |i, j| {
        v[(i, j)].unscale(nonzero(norms[j]))
    }))
}

/// [`vector_condition`] of a real basis (a real modal or Schur basis): the real SVD is about
/// four times cheaper than the complex one of the same matrix.
pub fn real_vector_condition(v: &DMatrix<f64>) -> f64 {
    let norms: Vec<f64> = v.column_iter().map(|c| c.norm()).collect();
    column_condition(Mat::from_fn(v.nrows(), v.ncols(), |i, j| {
        v[(i, j)] / nonzero(norms[j])
    }))
}

/// The SVD of `m` with U and V: nalgebra's (the bits every caller had), whose implicit-shift
/// iteration has no bound of its own and spun forever on an ERA Hankel matrix of a
/// rate-limited run; past [`SVD_MAX_SWEEPS`] per singular value it is abandoned for faer's.
/// `None` where neither converges or `m` is not finite.
pub fn svd(m: DMatrix<f64>) -> Option<nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    if m.is_empty() || !m.iter().all(|v| v.is_finite()) {
        return None;
    }
    let (r, c) = m.shape();
    if c >= 2 * r {
        return svd_wide(&m);
    }
    if r >= 2 * c {
        return svd_wide(&m.transpose()).map(|s| nalgebra::SVD {
            u: s.v_t.map(|vt| vt.transpose()),
            v_t: s.u.map(|u| u.transpose()),
            singular_values: s.singular_values,
        });
    }
    square_svd(m)
}

fn square_svd(m: DMatrix<f64>) -> Option<nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    bounded_svd(m.clone()).or_else(|| svd_faer(&m))
}

/// The SVD of a wide `m` (r x c, c >= 2r) through the QR factors of its transpose, as
/// LAPACK's `dgesvd` does: m^T = Q R gives m = R^T Q^T, so with R^T = U S W^T the SVD is
/// U S (Q W)^T. The iteration then runs on r x r instead of carrying c-long rotations: an ERA
/// Hankel matrix of a growth monitor window is 12 x 60.
fn svd_wide(m: &DMatrix<f64>) -> Option<nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    let qr = m.transpose().qr();
    let (q, rt) = (qr.q(), qr.r().transpose());
    let mut s = square_svd(rt)?;
    s.v_t = s.v_t.map(|wt| wt * q.transpose());
    Some(s)
}

/// nalgebra's ordered SVD with U and V (its bits where it converges) after at most
/// [`SVD_MAX_SWEEPS`] sweeps per singular value; `None` past them. For the complex
/// least-squares fits, whose callers have a way out; [`svd`] is the real one with a fallback.
pub fn bounded_svd<T>(m: DMatrix<T>) -> Option<nalgebra::SVD<T, nalgebra::Dyn, nalgebra::Dyn>>
where
    T: nalgebra::ComplexField<RealField = f64>,
{
    if m.is_empty() {
        return None;
    }
    let sweeps = SVD_MAX_SWEEPS * m.nrows().min(m.ncols()).max(1);
    nalgebra::SVD::try_new(m, true, true, f64::EPSILON * 5.0, sweeps)
}

/// The least-squares solution of a tall `a` x = `b`: by Householder QR where `a` has full
/// column rank (|R_ii| above 1e-10 of the largest), which costs a fraction of the SVD a
/// Vandermonde fit of 64 samples used to take in every growth-monitor window; otherwise the
/// SVD's minimum-norm solution (singular values below 1e-14 of the largest dropped).
pub fn least_squares<T>(a: DMatrix<T>, b: DMatrix<T>) -> Option<DMatrix<T>>
where
    T: nalgebra::ComplexField<RealField = f64>,
{
    let (r, c) = a.shape();
    if r >= c && c > 0 {
        let qr = a.clone().qr();
        let rr = qr.r();
        let diag: Vec<f64> = (0..c).map(|i| rr[(i, i)].clone().modulus()).collect();
        let big = diag.iter().copied().fold(0.0, f64::max);
        if big.is_finite() && diag.iter().all(|&d| d > 1e-10 * big) {
            let mut qtb = b.clone();
            qr.q_tr_mul(&mut qtb);
            let top = qtb.rows(0, c).into_owned();
            if let Some(x) = rr.solve_upper_triangular(&top) {
                return Some(x);
            }
        }
    }
    bounded_svd(a).and_then(|s| s.solve(&b, 1e-14).ok())
}

/// Implicit-shift QR sweeps allowed per singular value in [`svd`] before faer takes over (two
/// or three is usual).
pub const SVD_MAX_SWEEPS: usize = 100;

/// [`svd`] by faer (thin: k = min(rows, cols) columns of U, rows of V^T), singular values in
/// decreasing order as nalgebra's ordered SVD gives them.
fn svd_faer(m: &DMatrix<f64>) -> Option<nalgebra::SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    let (r, c) = m.shape();
    let k = r.min(c);
    let a = Mat::from_fn(r, c, |i, j| m[(i, j)]);
    let par = Par::Seq;
    let mut buf = MemBuffer::new(svd::svd_scratch::<f64>(
        r,
        c,
        svd::ComputeSvdVectors::Thin,
        svd::ComputeSvdVectors::Thin,
        par,
        Default::default(),
    ));
    let mut s = faer::diag::Diag::<f64>::zeros(k);
    let mut u = Mat::<f64>::zeros(r, k);
    let mut v = Mat::<f64>::zeros(c, k);
    svd::svd(
        a.as_ref(),
        s.as_mut(),
        Some(u.as_mut()),
        Some(v.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .ok()?;
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
    Some(nalgebra::SVD {
        u: Some(DMatrix::from_fn(r, k, |i, j| u[(i, order[j])])),
        v_t: Some(DMatrix::from_fn(k, c, |i, j| v[(j, order[i])])),
        singular_values: nalgebra::DVector::from_fn(k, |i, _| s[order[i]]),
    })
}

fn nonzero(x: f64) -> f64 {
    if x > 0.0 { x } else { 1.0 }
}

/// sigma_max / sigma_min of columns already scaled to unit norm; infinite when singular or
/// when the SVD fails (faer's, on this thread).
fn column_condition<T: faer::traits::ComplexField<Real = f64>>(w: Mat<T>) -> f64 {
    let (m, n) = w.shape();
    if n == 0 {
        return 1.0;
    }
    let par = Par::Seq;
    let mut buf = MemBuffer::new(svd::svd_scratch::<T>(
        m,
        n,
        svd::ComputeSvdVectors::No,
        svd::ComputeSvdVectors::No,
        par,
        Default::default(),
    ));
    let mut s = faer::diag::Diag::<T>::zeros(m.min(n));
    if svd::svd(
        w.as_ref(),
        s.as_mut(),
        None,
        None,
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .is_err()
    {
        return f64::INFINITY;
    }
    let sv: Vec<f64> = (0..m.min(n))
        .map(|i| faer::traits::math_utils::real(&s[i]))
        .collect();
    let max = sv.iter().copied().fold(0.0, f64::max);
    let min = sv.iter().copied().fold(f64::INFINITY, f64::min);
    if min > 0.0 && m >= n {
        max / min
    } else {
        f64::INFINITY
    }
}

/// A golden-section search for a maximum of `f` in [a, b]: the bracket shrinks by the golden
/// ratio per step, one evaluation each, until it is at most `tol` wide or `max_steps` steps
/// were taken. Returns the last two interior points and their values; the caller compares them
/// with what it already knows (a grid's best point). An error of `f` ends the search.
pub fn golden_max<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    mut a: f64,
    mut b: f64,
    tol: f64,
    max_steps: usize,
) -> Result<[(f64, f64); 2], E> {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    let mut steps = 0;
    while b - a > tol && steps < max_steps {
        steps += 1;
        if f1 > f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = f(x1)?;
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = f(x2)?;
        }
    }
    Ok([(x1, f1), (x2, f2)])
}

/// The sum of f(x) over `xs` in eight independent lanes, then the remainder: LLVM vectorises
/// it, where one running sum is a serial chain of dependent adds (a window of ~3,000 values in
/// the growth monitor, every chunk of outputs in a run).
pub fn lane_sum(xs: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let mut lanes = [0.0f64; 8];
    let mut blocks = xs.chunks_exact(8);
    for b in &mut blocks {
        for (l, x) in lanes.iter_mut().zip(b) {
            *l += f(*x);
        }
    }
    lanes.iter().sum::<f64>() + blocks.remainder().iter().map(|x| f(*x)).sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_faer_svd_reconstructs_the_matrix_as_nalgebra_does() {
        let m = DMatrix::from_fn(7, 4, |i, j| {
            ((i * 3 + j * 5) % 7) as f64 - 2.5 + 0.1 * i as f64
        });
        let f = svd_faer(&m).unwrap();
        let n = nalgebra::SVD::new(m.clone(), true, true);
        let back = f.u.as_ref().unwrap()
            * DMatrix::from_diagonal(&f.singular_values)
            * f.v_t.as_ref().unwrap();
        assert!((back - &m).amax() < 1e-13 * m.amax());
        for (a, b) in f.singular_values.iter().zip(n.singular_values.iter()) {
            assert!((a - b).abs() < 1e-13 * n.singular_values[0], "{a} vs {b}");
        }
        assert!(
            f.singular_values
                .as_slice()
                .windows(2)
                .all(|w| w[0] >= w[1])
        );
        assert!(svd(DMatrix::from_element(2, 2, f64::NAN)).is_none());
    }

    /// The QR-first SVD of a wide or tall matrix (a rank-3 12 x 60 Hankel-like one, as ERA's)
    /// against nalgebra's direct SVD: the same singular values, U S V^T = m, orthonormal
    /// factors.
    #[test]
    fn val_wide_and_tall_svd_agree_with_the_direct_one() {
        let m = DMatrix::from_fn(12, 60, |i, j| {
            let t = (i + j) as f64 * 0.05;
            (-0.3 * t).exp() * (7.0 * t).cos() + 0.2 * (-1.1 * t).exp() + 1e-3 * (i * j % 5) as f64
        });
        for m in [m.clone(), m.transpose()] {
            let q = svd(m.clone()).unwrap();
            let n = nalgebra::SVD::new(m.clone(), true, true);
            let (u, vt) = (q.u.as_ref().unwrap(), q.v_t.as_ref().unwrap());
            let back = u * DMatrix::from_diagonal(&q.singular_values) * vt;
            assert!((back - &m).amax() < 1e-13 * m.amax());
            let k = q.singular_values.len();
            assert!((u.transpose() * u - DMatrix::identity(k, k)).amax() < 1e-13);
            assert!((vt * vt.transpose() - DMatrix::identity(k, k)).amax() < 1e-13);
            let mut a: Vec<f64> = q.singular_values.iter().copied().collect();
            let mut b: Vec<f64> = n.singular_values.iter().copied().collect();
            a.sort_by(|x, y| y.total_cmp(x));
            b.sort_by(|x, y| y.total_cmp(x));
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-13 * b[0], "{x} vs {y}");
            }
        }
    }

    /// QR least squares against the SVD's solution of a full-rank complex Vandermonde fit, and
    /// the SVD's minimum-norm one where the columns repeat.
    #[test]
    fn val_least_squares_matches_the_svd_solution() {
        let z = [C64::new(0.9, 0.3), C64::new(0.9, -0.3), C64::new(0.5, 0.0)];
        let v = DMatrix::from_fn(64, 3, |k, i| z[i].powu(k as u32));
        let y = DMatrix::from_fn(64, 2, |k, c| {
            C64::new(((k * (c + 2)) % 7) as f64 - 3.0, 0.0)
        });
        let qr = least_squares(v.clone(), y.clone()).unwrap();
        let sv = nalgebra::SVD::new(v.clone(), true, true)
            .solve(&y, 1e-14)
            .unwrap();
        assert!(
            (&qr - &sv).camax() < 1e-12 * sv.camax(),
            "{}",
            (&qr - &sv).camax()
        );
        let rep = DMatrix::from_fn(64, 2, |k, _| z[0].powu(k as u32));
        let x = least_squares(rep.clone(), y.clone()).unwrap();
        let sv = nalgebra::SVD::new(rep, true, true)
            .solve(&y, 1e-14)
            .unwrap();
        assert!((&x - &sv).camax() < 1e-10 * sv.camax());
    }

    #[test]
    fn val_eigen_pairs_satisfy_the_definition() {
        // A rotation-scaling block, a real root and a coupling: A v = s v, u^H A = s u^H.
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                -0.1, 2.0, 0.3, 0.0, -2.0, -0.1, 0.0, 0.5, 0.0, 0.0, -3.0, 1.0, 0.2, 0.0, 0.0, -0.7,
            ],
        );
        let e = eigen(&a, true).unwrap();
        let ac = a.map(|x| C64::new(x, 0.0));
        let left = e.left.as_ref().unwrap();
        for (j, &s) in e.values.iter().enumerate() {
            let v = e.right.column(j);
            let r = &ac * v - v * s;
            assert!(r.norm() < 1e-13 * v.norm(), "right residual {}", r.norm());
            let u = left.column(j);
            let l = u.adjoint() * &ac - u.adjoint() * s;
            assert!(l.norm() < 1e-13 * u.norm(), "left residual {}", l.norm());
        }
        let mut ev = eigenvalues(&a).unwrap();
        ev.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
        let mut ew = e.values.clone();
        ew.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
        for (x, y) in ev.iter().zip(&ew) {
            assert!((x - y).norm() < 1e-13);
        }
    }

    #[test]
    fn val_jordan_block_is_ill_conditioned() {
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 1.0, 0.0, -1.0]);
        let e = eigen(&a, false).unwrap();
        assert!(vector_condition(&e.right) > 1e7);
        let d = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -2.0]);
        assert!((vector_condition(&eigen(&d, false).unwrap().right) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn val_nonfinite_is_an_error() {
        let a = DMatrix::from_row_slice(2, 2, &[f64::NAN, 0.0, 0.0, 1.0]);
        assert_eq!(eigenvalues(&a).unwrap_err(), EigenFailure::NonFinite);
    }
}
