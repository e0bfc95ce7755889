//! First-order form x' = A x + G w_g of the second-order model, x = [xi; xi'].

use nalgebra::{Matrix3, SMatrix, SVector};

use crate::error::NumericError;
use crate::model::Mbk;
use crate::model::paper::Initial;

pub type Mat6 = SMatrix<f64, 6, 6>;
pub type Vec6 = SVector<f64, 6>;

/// A = [[0, I], [-M^-1 K, -M^-1 B]], G = [0; M^-1 F]; M^-1 is applied by Cholesky solves,
/// never formed.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: Mat6,
    /// Input column per unit gust velocity (upward) [1/(ft | m)] per s^2 scaling of xi''.
    pub g: Vec6,
    /// V [ft/s | m/s]
    pub speed: f64,
}

impl StateSpace {
    pub fn new(mbk: &Mbk) -> Result<Self, NumericError> {
        let chol = mbk
            .m
            .cholesky()
            .ok_or_else(|| NumericError::MassNotPositiveDefinite {
                speed: mbk.speed,
                detail: format!("M = {:?}", mbk.m.as_slice()),
            })?;
        let mk: Matrix3<f64> = chol.solve(&mbk.k);
        let mb: Matrix3<f64> = chol.solve(&mbk.b);
        let mf = chol.solve(&mbk.f_gust);
        let mut a = Mat6::zeros();
        for i in 0..3 {
            a[(i, i + 3)] = 1.0;
            for j in 0..3 {
                a[(i + 3, j)] = -mk[(i, j)];
                a[(i + 3, j + 3)] = -mb[(i, j)];
            }
        }
        let mut g = Vec6::zeros();
        for i in 0..3 {
            g[i + 3] = mf[i];
        }
        if a.iter().chain(g.iter()).any(|x| !x.is_finite()) {
            return Err(NumericError::NonFinite {
                what: "state matrix A".into(),
                t_s: 0.0,
            });
        }
        Ok(StateSpace {
            a,
            g,
            speed: mbk.speed,
        })
    }

    /// x' = A x + G w_g, using A's structure: the top half of x' is the rates x[3..6], and only
    /// the bottom 3 x 6 block (and G, which is zero on top) is multiplied: 18 products, not 36.
    #[inline]
    pub fn derivative(&self, x: &Vec6, w_g: f64) -> Vec6 {
        let mut d = Vec6::zeros();
        for i in 0..3 {
            d[i] = x[i + 3];
            let mut acc = self.g[i + 3] * w_g;
            for j in 0..6 {
                acc += self.a[(i + 3, j)] * x[j];
            }
            d[i + 3] = acc;
        }
        d
    }
}

/// The nondimensional state [w/l, w_tip/l, theta, rates] of physical initial values; `l` is
/// the semi-span [ft | m].
pub fn initial_state(init: &Initial, l: f64) -> Vec6 {
    Vec6::from([
        init.plunge / l,
        init.tip_deflection / l,
        init.pitch_deg.to_radians(),
        init.plunge_rate / l,
        init.tip_rate / l,
        init.pitch_rate_deg_s.to_radians(),
    ])
}
