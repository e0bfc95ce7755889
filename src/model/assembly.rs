//! First-order form x' = A x + g w_g of a [`SecondOrder`] system with its lag states.
//!
//! x = [xi (n); xi' (n); x_1 .. x_L (n each); z_1 .. z_G (1 each)], with
//!
//! ```text
//! xi''  = M^-1 (-K xi - C xi' + sum_j L_j x_j + f w_g + sum_j g_j z_j)
//! x_j'  = xi' - r_j x_j
//! z_j'  = rg_j (w_g - z_j)
//! ```
//!
//! The first 2n + nL states are the motion (their eigenvalues are the aircraft's roots); the
//! gust states are input filters. M^-1 is applied by Cholesky solves (by LU where M is not
//! symmetric: a closed control loop that feeds accelerations back), never formed.

use nalgebra::{DMatrix, DVector};

use crate::error::NumericError;
use crate::model::{OutputRows, SecondOrder};

/// M^-1 by Cholesky (M symmetric), or by LU (M not symmetric: a control loop's acceleration
/// feedback); either refuses a singular M.
enum MassSolver {
    Cholesky(nalgebra::linalg::Cholesky<f64, nalgebra::Dyn>),
    Lu(nalgebra::linalg::LU<f64, nalgebra::Dyn, nalgebra::Dyn>),
}

impl MassSolver {
    fn new(m: &DMatrix<f64>, speed: f64) -> Result<Self, NumericError> {
        let symmetric = (0..m.nrows()).all(|i| (0..i).all(|j| m[(i, j)] == m[(j, i)]));
        if symmetric {
            return m
                .clone()
                .cholesky()
                .map(MassSolver::Cholesky)
                .ok_or_else(|| NumericError::MassNotPositiveDefinite {
                    speed,
                    detail: "M (with the aerodynamic mass A2) has no Cholesky factor".into(),
                });
        }
        let lu = m.clone().lu();
        let scale = m.amax();
        let u = lu.u();
        let smallest = (0..m.nrows())
            .map(|i| u[(i, i)].abs())
            .fold(f64::INFINITY, f64::min);
        if !(smallest > 1e-14 * scale) {
            return Err(NumericError::MassNotPositiveDefinite {
                speed,
                detail: format!(
                    "M (with the aerodynamic mass A2 and the control loop's acceleration feedback) is singular: smallest LU pivot {smallest:e} of {scale:e}"
                ),
            });
        }
        Ok(MassSolver::Lu(lu))
    }

    fn solve<C: nalgebra::Dim, S: nalgebra::Storage<f64, nalgebra::Dyn, C>>(
        &self,
        b: &nalgebra::Matrix<f64, nalgebra::Dyn, C, S>,
    ) -> nalgebra::OMatrix<f64, nalgebra::Dyn, C>
    where
        nalgebra::DefaultAllocator: nalgebra::allocator::Allocator<nalgebra::Dyn, C>,
    {
        match self {
            MassSolver::Cholesky(c) => c.solve(b),
            // Checked non-singular when made.
            MassSolver::Lu(lu) => lu.solve(b).unwrap_or_else(|| b.clone_owned() * f64::NAN),
        }
    }
}

/// A saturating input of the system: with u = c . x + d w_g (+ weight x the excess of an
/// earlier saturation, `inner`), the right-hand side gains (clamp(u, -limit, limit) - u) b.
/// A control loop's position limit: u is a surface's command, b the column of a unit force at
/// its actuator input ([`LinearSystem::force_column`]). Its rate limit: u is the rate the
/// actuator asks for, omega / (2 zeta) (u_c - delta), from the position-limited command (the
/// position limit's excess is `inner`), b that column times 2 zeta / omega.
#[derive(Debug, Clone, PartialEq)]
pub struct Saturation {
    /// What saturates (a surface's name), for reports.
    pub name: String,
    pub kind: LimitKind,
    /// The limit in the unit reports give it (the surface's, per second for a rate).
    pub shown_limit: f64,
    pub b: DVector<f64>,
    pub c: DVector<f64>,
    pub d: f64,
    /// (index, weight): u also holds weight x the excess of saturation `index`, which comes
    /// before this one in the system's list.
    pub inner: Option<(usize, f64)>,
    /// > 0, in u's unit.
    pub limit: f64,
}

/// What a [`Saturation`] limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitKind {
    /// The command an actuator receives.
    Position,
    /// The rate an actuator moves at.
    Rate,
}

impl LimitKind {
    pub fn name(self) -> &'static str {
        match self {
            LimitKind::Position => "position",
            LimitKind::Rate => "rate",
        }
    }
}

/// Most saturations of one system: a position and a rate limit on each of the 32 surfaces a
/// loop may have. [`excesses`] works on a stack array of this size.
pub const MAX_SATURATIONS: usize = 64;

impl Saturation {
    /// clamp(u, -limit, limit) - u at (x, w_g), `earlier` the excesses of the saturations
    /// before this one: zero inside the limit.
    #[inline]
    pub fn excess(&self, x: &[f64], w_g: f64, earlier: &[f64]) -> f64 {
        let mut u = self.c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>() + self.d * w_g;
        if let Some((k, weight)) = self.inner {
            u += weight * earlier[k];
        }
        u.clamp(-self.limit, self.limit) - u
    }
}

/// Every saturation's excess at (x, w_g), in order (each may read the ones before it), into
/// the first `sats.len()` entries of a stack array.
#[inline]
pub fn excesses(sats: &[Saturation], x: &[f64], w_g: f64) -> [f64; MAX_SATURATIONS] {
    let mut e = [0.0; MAX_SATURATIONS];
    for (k, s) in sats.iter().enumerate().take(MAX_SATURATIONS) {
        e[k] = s.excess(x, w_g, &e[..k]);
    }
    e
}

/// The assembled system at one flight condition: linear, x' = A x + g w_g, unless
/// `saturations` are given.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSystem {
    pub a: DMatrix<f64>,
    pub g: DVector<f64>,
    /// Saturating inputs (a control loop's position limits); empty: linear.
    pub saturations: Vec<Saturation>,
    /// Generalized coordinates.
    pub n: usize,
    /// Motion states 2n + nL.
    pub n_motion: usize,
    /// V [ft/s | m/s]
    pub speed: f64,
}

impl LinearSystem {
    pub fn assemble(so: &SecondOrder) -> Result<Self, NumericError> {
        let n = so.n();
        let nl = so.lags.len();
        let ng = so.gust_lags.len();
        let n_motion = 2 * n + n * nl;
        let total = n_motion + ng;
        let chol = MassSolver::new(&so.m, so.speed)?;
        let mut a = DMatrix::zeros(total, total);
        let mut g = DVector::zeros(total);
        let mk = chol.solve(&so.k);
        let mc = chol.solve(&so.c);
        let mf = chol.solve(&so.gust);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -mk[(i, j)];
                a[(n + i, n + j)] = -mc[(i, j)];
            }
            g[n + i] = mf[i];
        }
        for (l, lag) in so.lags.iter().enumerate() {
            let ml = chol.solve(&lag.gain);
            let off = 2 * n + l * n;
            for i in 0..n {
                a[(off + i, n + i)] = 1.0;
                a[(off + i, off + i)] = -lag.rate_1_s;
                for j in 0..n {
                    a[(n + i, off + j)] = ml[(i, j)];
                }
            }
        }
        for (l, gl) in so.gust_lags.iter().enumerate() {
            let mg = chol.solve(&gl.gain);
            let row = n_motion + l;
            a[(row, row)] = -gl.rate_1_s;
            g[row] = gl.rate_1_s;
            for i in 0..n {
                a[(n + i, row)] = mg[i];
            }
        }
        if a.iter().chain(g.iter()).any(|x| !x.is_finite()) {
            return Err(NumericError::NonFinite {
                what: format!("state matrix A at V = {}", so.speed),
                t_s: 0.0,
            });
        }
        Ok(LinearSystem {
            a,
            g,
            saturations: Vec::new(),
            n,
            n_motion,
            speed: so.speed,
        })
    }

    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// The motion block (no gust filter states): its eigenvalues are the aircraft's roots.
    pub fn motion(&self) -> DMatrix<f64> {
        self.a
            .view((0, 0), (self.n_motion, self.n_motion))
            .into_owned()
    }

    /// dx = A x + g w_g, plus the saturations' excess.
    #[inline]
    pub fn derivative_into(&self, x: &DVector<f64>, w_g: f64, dx: &mut DVector<f64>) {
        dx.gemv(1.0, &self.a, x, 0.0);
        dx.axpy(w_g, &self.g, 1.0);
        if self.saturations.is_empty() {
            return;
        }
        let e = excesses(&self.saturations, x.as_slice(), w_g);
        for (s, e) in self.saturations.iter().zip(e) {
            if e != 0.0 {
                dx.axpy(e, &s.b, 1.0);
            }
        }
    }

    /// The first-order column of a generalized force `force` (per unit input) on the
    /// second-order rows of `so`: M^-1 force in the acceleration block, zero elsewhere.
    pub fn force_column(
        so: &SecondOrder,
        force: &DVector<f64>,
    ) -> Result<DVector<f64>, NumericError> {
        let n = so.n();
        let mf = MassSolver::new(&so.m, so.speed)?.solve(force);
        let mut col = DVector::zeros(2 * n + n * so.lags.len() + so.gust_lags.len());
        col.rows_mut(n, n).copy_from(&mf);
        Ok(col)
    }

    /// Output rows y = c . x + d w_g for an output at this flight condition (xi'' from the
    /// state equation, so an acceleration row brings the gust and lag forces with it).
    pub fn output_row(&self, o: &OutputRows) -> (DVector<f64>, f64) {
        let n = self.n;
        let mut c = DVector::zeros(self.states());
        for i in 0..n {
            c[i] += o.displacement[i];
            c[n + i] += o.velocity[i];
        }
        for (l, row) in o.lags.iter().enumerate() {
            let off = 2 * n + l * n;
            for i in 0..n {
                c[off + i] += row[i];
            }
        }
        for (l, g) in o.gust_lags.iter().enumerate() {
            c[self.n_motion + l] += g;
        }
        let mut d = o.gust;
        for i in 0..n {
            let ai = o.acceleration[i];
            if ai != 0.0 {
                for j in 0..self.states() {
                    c[j] += ai * self.a[(n + i, j)];
                }
                d += ai * self.g[n + i];
            }
        }
        (c, d)
    }
}
