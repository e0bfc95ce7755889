//! Aeroelastic models: the plug-in trait [`Aeroelastic`], the paper aircraft ([`paper`]) and
//! Roger-form models read from files ([`matrices`]).
//!
//! Every model hands the rest of flexfly the same thing at a flight condition: the
//! [`SecondOrder`] system
//!
//! ```text
//! M xi'' + C xi' + K xi = sum_j L_j x_j + f w_g + sum_j g_j z_j
//! x_j' = -r_j x_j + xi'          (motion lag states, n each)
//! z_j' = rg_j (w_g - z_j)        (gust lag states, 1 each)
//! ```
//!
//! with the aerodynamics already folded into M, C, K (quasi-steady terms) and the lag gains.

pub mod assembly;
pub mod matrices;
pub mod paper;

pub use paper::*;

use nalgebra::{DMatrix, DVector};

use crate::units::Units;

/// A flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightPoint {
    /// V [ft/s | m/s], > 0.
    pub speed: f64,
    /// rho [slug/ft^3 | kg/m^3], > 0.
    pub density: f64,
}

/// One aerodynamic lag term acting on the motion: state x' = -rate x + xi', force gain x.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionLag {
    /// r = gamma V / b_r [1/s]
    pub rate_1_s: f64,
    /// q L_j (n x n)
    pub gain: DMatrix<f64>,
}

/// One gust lag term: state z' = rate (w_g - z), force gain z.
#[derive(Debug, Clone, PartialEq)]
pub struct GustLag {
    /// rg = gamma_g V / b_r [1/s]
    pub rate_1_s: f64,
    /// (q / V) Lg_j (n) [force per unit gust velocity]
    pub gain: DVector<f64>,
}

/// The second-order system of a model at one flight condition (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct SecondOrder {
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub k: DMatrix<f64>,
    pub lags: Vec<MotionLag>,
    /// Direct gust force per unit gust velocity (upward) f.
    pub gust: DVector<f64>,
    pub gust_lags: Vec<GustLag>,
    /// V [ft/s | m/s]
    pub speed: f64,
}

impl SecondOrder {
    pub fn n(&self) -> usize {
        self.m.nrows()
    }
}

/// A physical output y = displacement . xi + (velocity + velocity_per_speed / V) . xi' plus
/// acceleration . xi'' and, when
/// it carries an aerodynamic load (a force-summation load), that load in the model's own
/// Roger form ([`OutputAero`]).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputDef {
    /// Entity and CSV name, e.g. `tip_deflection`.
    pub name: String,
    /// Unit text, e.g. `m`, `deg`, `g`.
    pub unit: String,
    pub displacement: DVector<f64>,
    pub velocity: DVector<f64>,
    pub acceleration: DVector<f64>,
    /// Divided by the flight speed V before it multiplies xi': an angle of attack
    /// theta + w'/V, in the output's unit times speed per coordinate rate (zero by default).
    pub velocity_per_speed: DVector<f64>,
    pub aero: Option<OutputAero>,
}

/// The aerodynamic part of an output, scaled like the model's generalized aerodynamic force:
///
/// ```text
/// y_aero = q (A0 . xi + (b_r/V) A1 . xi' + (b_r/V)^2 A2 . xi'' + sum_j L_j . x_j)
///        + (q/V) (G0 w_g + sum_j Lg_j z_j)
/// ```
///
/// with the model's lag states x_j, z_j: one row per motion lag pole, one number per gust pole.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputAero {
    pub a0: DVector<f64>,
    pub a1: DVector<f64>,
    pub a2: DVector<f64>,
    pub lags: Vec<DVector<f64>>,
    pub g0: f64,
    pub gust_lags: Vec<f64>,
}

/// An output's rows at one flight condition: y = displacement . xi + velocity . xi'
/// + acceleration . xi'' + sum_j lags_j . x_j + gust w_g + sum_j gust_lags_j z_j.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputRows {
    pub displacement: DVector<f64>,
    pub velocity: DVector<f64>,
    pub acceleration: DVector<f64>,
    pub lags: Vec<DVector<f64>>,
    pub gust: f64,
    pub gust_lags: Vec<f64>,
}

impl OutputDef {
    /// The rows at a flight condition (b_r the model's reference length).
    pub fn at(&self, f: &FlightPoint, b_r: f64) -> OutputRows {
        let mut r = OutputRows {
            displacement: self.displacement.clone(),
            velocity: self.velocity.clone(),
            acceleration: self.acceleration.clone(),
            lags: Vec::new(),
            gust: 0.0,
            gust_lags: Vec::new(),
        };
        if self.velocity_per_speed.iter().any(|x| *x != 0.0) {
            r.velocity
                .axpy(1.0 / f.speed, &self.velocity_per_speed, 1.0);
        }
        if let Some(a) = &self.aero {
            let (v, rho) = (f.speed, f.density);
            let q = 0.5 * rho * v * v;
            r.displacement.axpy(q, &a.a0, 1.0);
            r.velocity.axpy(0.5 * rho * v * b_r, &a.a1, 1.0);
            r.acceleration.axpy(0.5 * rho * b_r * b_r, &a.a2, 1.0);
            r.lags = a.lags.iter().map(|l| l * q).collect();
            r.gust = a.g0 * q / v;
            r.gust_lags = a.gust_lags.iter().map(|g| g * q / v).collect();
        }
        r
    }

    /// The CSV column: `name_unit` with the unit made identifier-safe (`m/s` -> `m_s`), or the
    /// name alone when it already ends in that unit (`plunge_mm` in mm stays `plunge_mm`).
    pub fn column(&self) -> String {
        let tag: String = self
            .unit
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        if tag.is_empty() || self.name.ends_with(&format!("_{tag}")) {
            self.name.clone()
        } else {
            format!("{}_{}", self.name, tag)
        }
    }
}

/// What the 3-D view draws: points deformed by the mode shapes, joined by lines.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryDef {
    /// Undeformed points [ft | m].
    pub points: Vec<[f64; 3]>,
    /// Point index pairs.
    pub lines: Vec<[usize; 2]>,
    /// Per DOF, the displacement of each point per unit xi (points x 3).
    pub shapes: Vec<DMatrix<f64>>,
}

/// A linear aeroelastic model: n generalized coordinates, their second-order system at any
/// flight condition, physical outputs and (optionally) geometry and a reference speed.
pub trait Aeroelastic: Send + Sync {
    fn name(&self) -> &str;
    fn units(&self) -> Units;
    /// Names of the coordinates xi, in order.
    fn dofs(&self) -> &[String];
    /// Per DOF: a rigid-body coordinate (no structural stiffness)?
    fn rigid(&self) -> &[bool];
    /// Per DOF, the name of a mode it dominates (roots are labelled by it).
    fn mode_labels(&self) -> &[String] {
        self.dofs()
    }
    /// What `flight.speed_ratio` multiplies [ft/s | m/s] (V_DC for the paper aircraft).
    fn reference_speed(&self) -> Option<f64>;
    /// What reports call the reference speed (`V_ref`; `V_DC` for the paper aircraft).
    fn reference_symbol(&self) -> &str {
        "V_ref"
    }
    /// The reference speed was derived from the model (a model file without
    /// `reference_speed`), not given.
    fn reference_speed_derived(&self) -> bool {
        false
    }
    /// b_r [ft | m]: reduced frequency k = omega b_r / V.
    fn reference_length(&self) -> f64;
    fn second_order(&self, flight: &FlightPoint) -> SecondOrder;
    /// [`Self::second_order`] into `out`, reusing its storage where the model can: the same
    /// numbers, without the allocations (the stability analysis asks at every grid speed).
    fn second_order_into(&self, flight: &FlightPoint, out: &mut SecondOrder) {
        *out = self.second_order(flight);
    }
    fn outputs(&self) -> &[OutputDef];
    /// Every output's rows at a flight condition.
    fn output_rows(&self, f: &FlightPoint) -> Vec<OutputRows> {
        self.outputs()
            .iter()
            .map(|o| o.at(f, self.reference_length()))
            .collect()
    }
    fn geometry(&self) -> Option<&GeometryDef>;
    /// Motion lag poles (each adds n states).
    fn motion_lags(&self) -> usize;
    /// Gust lag poles (each adds one state).
    fn gust_lags(&self) -> usize;
    fn n(&self) -> usize {
        self.dofs().len()
    }
}

/// How the flight speed is given.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum SpeedSpec {
    /// V [ft/s | m/s].
    Speed(f64),
    /// V / V_DC.
    Ratio(f64),
}

/// The flight condition.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Flight {
    /// Altitude [ft | m], standard atmosphere.
    pub altitude: f64,
    /// Air density [slug/ft^3 | kg/m^3]: the atmosphere's at `altitude` unless overridden.
    pub density: f64,
    pub speed: SpeedSpec,
}
