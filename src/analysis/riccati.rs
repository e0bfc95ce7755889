//! The continuous algebraic Riccati equation of the LQR problem, by the stable invariant subspace of its Hamiltonian.
//!
//! For x' = A x + B u and the cost J = int (x^T Q x + 2 x^T N u + u^T R u) dt, the optimal law
//! is u = -K x with
//!
//! ```text
//! K = R^-1 (B^T P + N^T),
//! As^T P + P As - P B R^-1 B^T P + Qs = 0,   As = A - B R^-1 N^T,   Qs = Q - N R^-1 N^T
//! ```
//!
//! P is the stabilizing solution (every eigenvalue of A - B K in Re s < 0). With the Hamiltonian
//!
//! ```text
//! H = [ As   -B R^-1 B^T ]
//!     [ -Qs  -As^T       ]
//! ```
//!
//! whose eigenvalues come in pairs (s, -s), the n with Re s < 0 span [U1; U2] and P = U2 U1^-1
//! (symmetrized). The eigenvalues of A - B K are those n. The span is built from H's right
//! eigenvectors, a complex pair's as its real and imaginary parts: a real basis of the same
//! subspace. The solution is accepted when its residual is small against the equation's terms
//! and A - B K is stable; a pair with no stabilizing solution (a root on the imaginary axis
//! that Q does not see, or one no input moves) is refused with the root named.

use nalgebra::{DMatrix, DVector};

use crate::linalg::C64;

/// The stabilizing solution and what follows from it.
#[derive(Debug, Clone, PartialEq)]
pub struct Care {
    /// P: n x n, symmetric positive semi-definite (the cost's units per state unit squared).
    pub p: DMatrix<f64>,
    /// K = R^-1 (B^T P + N^T): inputs x states.
    pub k: DMatrix<f64>,
    /// The eigenvalues of A - B K [1/s] (the Hamiltonian's with Re s < 0).
    pub closed_roots: Vec<C64>,
    /// ||res||_F / (||As^T P + P As||_F + ||P B R^-1 B^T P||_F + ||Qs||_F), res the left-hand side.
    pub residual: f64,
}

/// Why there is no stabilizing solution. `states` are the states (indices) the root's
/// eigenvector of A is mostly in, largest first.
#[derive(Debug, Clone, PartialEq)]
pub enum CareError {
    /// A, B, Q, R or N have sizes that do not agree, or a non-finite entry.
    Shape(String),
    /// R is not symmetric positive definite.
    ControlWeight(String),
    /// A root of A on (or within rounding of) the imaginary axis that Q does not weigh: the
    /// cost cannot see it, so no solution moves it off the axis.
    Undetectable { root: C64, states: Vec<usize> },
    /// A root of A with Re s >= 0 that no input moves.
    Unstabilizable { root: C64, states: Vec<usize> },
    /// The Hamiltonian has roots on the imaginary axis for another reason, or the subspace
    /// basis is singular, or the residual is too large.
    NoSolution(String),
}

impl std::fmt::Display for CareError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CareError::Shape(s) | CareError::ControlWeight(s) | CareError::NoSolution(s) => {
                f.write_str(s)
            }
            CareError::Undetectable { root, .. } => write!(
                f,
                "the root at {} is on the imaginary axis and the state weight does not see it",
                root_text(*root)
            ),
            CareError::Unstabilizable { root, .. } => write!(
                f,
                "the root at {} (Re s >= 0) is not moved by any input",
                root_text(*root)
            ),
        }
    }
}

/// A root as `a + b i` (or `a` when real), in 1/s.
pub fn root_text(s: C64) -> String {
    if s.im == 0.0 {
        format!("{:.6e} 1/s", s.re)
    } else {
        format!("{:.6e} {:+.6e} i 1/s", s.re, s.im)
    }
}

/// Relative size (of the largest |s|) under which a root of the Hamiltonian counts as on the
/// imaginary axis.
const AXIS_TOL: f64 = 1e-9;
/// The same for a root of A, checked for being seen by Q: wider, because a neutral root's
/// double (Jordan) partner in the Hamiltonian is split by rounding by about sqrt(eps).
const A_AXIS_TOL: f64 = 1e-7;
/// Relative size under which Q v or w^H B counts as zero: a structural zero (a state the
/// weight does not name, a mode no surface drives) comes out at rounding level.
const ZERO_TOL: f64 = 1e-9;

/// The stabilizing solution of the Riccati equation for (A, B, Q, R, N) (N: the cross
/// weight, states x inputs; None for zero). Q and R are symmetrized before use.
pub fn care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    n_cross: Option<&DMatrix<f64>>,
) -> Result<Care, CareError> {
    let n = a.nrows();
    let m = b.ncols();
    let zero = DMatrix::zeros(n, m);
    let nx = n_cross.unwrap_or(&zero);
    if a.ncols() != n
        || b.nrows() != n
        || q.shape() != (n, n)
        || r.shape() != (m, m)
        || nx.shape() != (n, m)
        || n == 0
        || m == 0
    {
        return Err(CareError::Shape(format!(
            "A {}x{}, B {}x{}, Q {}x{}, R {}x{}, N {}x{}: expected A n x n, B n x m, Q n x n, R m x m, N n x m with n, m >= 1",
            a.nrows(),
            a.ncols(),
            b.nrows(),
            b.ncols(),
            q.nrows(),
            q.ncols(),
            r.nrows(),
            r.ncols(),
            nx.nrows(),
            nx.ncols()
        )));
    }
    if [a, b, q, r, nx]
        .iter()
        .any(|x| x.iter().any(|v| !v.is_finite()))
    {
        return Err(CareError::Shape(
            "a non-finite entry in A, B, Q, R or N".into(),
        ));
    }
    let q = (q + q.transpose()) * 0.5;
    let r = (r + r.transpose()) * 0.5;
    let Some(rc) = r.clone().cholesky() else {
        return Err(CareError::ControlWeight(
            "the control weight R is not positive definite".into(),
        ));
    };
    // R^-1 B^T and R^-1 N^T.
    let rib = rc.solve(&b.transpose());
    let rin = rc.solve(&nx.transpose());
    let as_ = a - b * &rin;
    let qs = &q - nx * &rin;
    let qs = (&qs + qs.transpose()) * 0.5;
    let s = b * &rib;
    let s = (&s + s.transpose()) * 0.5;
    check_pair(&as_, b, &qs)?;

    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&as_);
    h.view_mut((0, n), (n, n)).copy_from(&(-&s));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&qs));
    h.view_mut((n, n), (n, n)).copy_from(&(-as_.transpose()));
    let eig = crate::linalg::eigen(&h, false)
        .map_err(|e| CareError::NoSolution(format!("the Hamiltonian's eigenvalues: {e}")))?;
    let scale = eig.values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let tol = AXIS_TOL * scale.max(f64::MIN_POSITIVE);
    if let Some(s0) = eig.values.iter().find(|v| v.re.abs() <= tol) {
        return Err(CareError::NoSolution(format!(
            "the Hamiltonian has a root on the imaginary axis, at {}: no stabilizing solution",
            root_text(*s0)
        )));
    }
    // A real basis of the stable subspace: a real root's vector, a pair's real and imaginary
    // parts (the pair's lower half-plane member, its conjugate, adds nothing).
    let mut cols: Vec<DVector<f64>> = Vec::with_capacity(n);
    let mut stable = Vec::with_capacity(n);
    for (j, v) in eig.values.iter().enumerate() {
        if v.re >= 0.0 || v.im < 0.0 {
            continue;
        }
        let col = eig.right.column(j);
        let re = DVector::from_fn(2 * n, |i, _| col[i].re);
        if v.im == 0.0 {
            cols.push(re);
            stable.push(*v);
        } else {
            let im = DVector::from_fn(2 * n, |i, _| col[i].im);
            cols.push(re);
            cols.push(im);
            stable.push(*v);
            stable.push(v.conj());
        }
    }
    if cols.len() != n {
        return Err(CareError::NoSolution(format!(
            "the Hamiltonian has {} stable roots of {}, expected {n}",
            cols.len(),
            2 * n
        )));
    }
    for c in &mut cols {
        let norm = c.norm();
        *c /= norm;
    }
    let u = DMatrix::from_columns(&cols);
    let u1 = u.rows(0, n).into_owned();
    let u2 = u.rows(n, n).into_owned();
    // P U1 = U2, solved as U1^T P^T = U2^T; a singular U1 means no stabilizing solution.
    let svd = u1.clone().svd(false, false);
    let (smax, smin) = (
        svd.singular_values.max(),
        svd.singular_values.min().max(0.0),
    );
    if !(smin > 1e-12 * smax) {
        return Err(CareError::NoSolution(format!(
            "the stable subspace's basis U1 is singular (condition {:.1e}): no stabilizing solution",
            smax / smin
        )));
    }
    let Some(pt) = u1.transpose().lu().solve(&u2.transpose()) else {
        return Err(CareError::NoSolution(
            "the stable subspace's basis U1 is singular: no stabilizing solution".into(),
        ));
    };
    let p = (&pt + pt.transpose()) * 0.5;
    let k = rc.solve(&(b.transpose() * &p + nx.transpose()));
    let lin = as_.transpose() * &p + &p * &as_;
    let quad = &p * &s * &p;
    let res = &lin - &quad + &qs;
    let denom = lin.norm() + quad.norm() + qs.norm();
    let residual = res.norm() / denom.max(f64::MIN_POSITIVE);
    if !(residual < 1e-8) || p.iter().chain(k.iter()).any(|x| !x.is_finite()) {
        return Err(CareError::NoSolution(format!(
            "the solution's relative residual is {residual:.1e} (accepted below 1e-8): the problem is too ill-conditioned"
        )));
    }
    Ok(Care {
        p,
        k,
        closed_roots: stable,
        residual,
    })
}

/// The roots of A that make a stabilizing solution impossible: on the imaginary axis and not
/// seen by Q (their eigenvector v has v^H Q v ~ 0), or with Re s >= 0 and not moved by B
/// (their left eigenvector w has w^H B ~ 0).
fn check_pair(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<(), CareError> {
    let eig = crate::linalg::eigen(a, true)
        .map_err(|e| CareError::NoSolution(format!("the eigenvalues of A: {e}")))?;
    let scale = eig.values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let tol = A_AXIS_TOL * scale.max(f64::MIN_POSITIVE);
    let qn = q.norm().max(f64::MIN_POSITIVE);
    let bn = b.norm().max(f64::MIN_POSITIVE);
    let left = eig.left.as_ref().expect("left vectors");
    for (j, s) in eig.values.iter().enumerate() {
        if s.re > tol {
            // Unstable roots need only be moved.
        } else if s.re.abs() <= tol {
            let v = eig.right.column(j);
            let v = v.into_owned() / C64::new(v.norm(), 0.0);
            let qv = q.map(|x| C64::new(x, 0.0)) * &v;
            let seen = qv.norm();
            if seen <= ZERO_TOL * qn {
                return Err(CareError::Undetectable {
                    root: *s,
                    states: dominant(&v),
                });
            }
        } else {
            continue;
        }
        let w = left.column(j);
        let w = w.into_owned() / C64::new(w.norm(), 0.0);
        let wb = w.adjoint() * b.map(|x| C64::new(x, 0.0));
        if wb.norm() <= ZERO_TOL * bn {
            return Err(CareError::Unstabilizable {
                root: *s,
                states: dominant(&eig.right.column(j).into_owned()),
            });
        }
    }
    Ok(())
}

/// The states whose components of `v` are at least a tenth of the largest, largest first.
fn dominant(v: &DVector<C64>) -> Vec<usize> {
    let big = v.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let mut idx: Vec<usize> = (0..v.len()).filter(|&i| v[i].norm() >= 0.1 * big).collect();
    idx.sort_by(|&i, &j| v[j].norm().total_cmp(&v[i].norm()));
    idx
}
