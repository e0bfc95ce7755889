//! Unsteady aerodynamics: Theodorsen's C(k), Wagner/Kussner exponential approximations and their rational (lag-state) forms.

use nalgebra::Complex;

pub type C64 = Complex<f64>;

/// R.T. Jones's two-term Wagner function: phi(s) = 1 - A1 e^{-b1 s} - A2 e^{-b2 s}, as (A_j, b_j).
pub const JONES_WAGNER: [(f64, f64); 2] = [(0.165, 0.0455), (0.335, 0.3)];
/// Kussner's function psi(s) = 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}, as (a_j, b_j).
pub const KUSSNER: [(f64, f64); 2] = [(0.5, 0.13), (0.5, 1.0)];

/// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n the Hankel
/// functions of the second kind (Bessel functions from puruspe); C(0) = 1, C(inf) = 1/2.
pub fn theodorsen(k: f64) -> C64 {
    if k <= 0.0 {
        return C64::new(1.0, 0.0);
    }
    if k > 1e8 {
        return C64::new(0.5, 0.0);
    }
    let h0 = C64::new(puruspe::Jn(0, k), -puruspe::Yn(0, k));
    let h1 = C64::new(puruspe::Jn(1, k), -puruspe::Yn(1, k));
    h1 / (h1 + C64::new(0.0, 1.0) * h0)
}

/// The lift-deficiency function of a Wagner approximation at reduced Laplace variable p:
/// C(p) = (1 - sum A_j) + sum A_j b_j / (p + b_j); C(ik) is its frequency response.
pub fn wagner_rational(terms: &[(f64, f64)], p: C64) -> C64 {
    let direct = 1.0 - terms.iter().map(|t| t.0).sum::<f64>();
    terms.iter().fold(C64::new(direct, 0.0), |acc, &(a, b)| acc + a * b / (p + b))
}

/// The Wagner step response phi(s) = 1 - sum A_j e^{-b_j s} (s in semichords travelled).
pub fn wagner_step(terms: &[(f64, f64)], s: f64) -> f64 {
    1.0 - terms.iter().map(|&(a, b)| a * (-b * s).exp()).sum::<f64>()
}

/// Which aerodynamic theory the paper aircraft flies with (`[aerodynamics]` in a scenario).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "theory")]
pub enum Theory {
    /// C(k) = 1, the paper's (default).
    #[default]
    QuasiSteady,
    /// Wagner lag states on the wing's circulatory lift, Kussner on its share of the gust force.
    Unsteady {
        /// (A_j, b_j), default [`JONES_WAGNER`].
        wagner: Vec<(f64, f64)>,
        /// (a_j, b_j), default [`KUSSNER`].
        kussner: Vec<(f64, f64)>,
    },
}

impl Theory {
    pub fn is_unsteady(&self) -> bool {
        matches!(self, Theory::Unsteady { .. })
    }

    pub fn name(&self) -> &'static str {
        match self {
            Theory::QuasiSteady => "quasi-steady",
            Theory::Unsteady { .. } => "unsteady",
        }
    }
}
