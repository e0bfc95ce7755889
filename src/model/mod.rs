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
pub mod control;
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

/// A control input delta of a model (a surface deflection, in `unit`), in the Roger form of the
/// model's aerodynamics: its generalized force is
///
/// ```text
/// q (B0 delta + (b_r/V) B1 delta' + (b_r/V)^2 B2 delta'' + sum_j Ld_j xd_j),
/// xd_j' = -r_j xd_j + delta'   (on the model's motion lag poles r_j = gamma_j V / b_r)
/// ```
///
/// the columns an aeroservoelastic tool exports per control (`B0`, `B1`, `B2`, `lag`).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlDef {
    /// The name a scenario's `control.surface.kind` gives.
    pub name: String,
    /// The unit of delta (`rad`, `deg`, ...): the columns are per unit of it.
    pub unit: String,
    pub b0: DVector<f64>,
    pub b1: DVector<f64>,
    pub b2: DVector<f64>,
    /// One column per motion lag pole (empty: none).
    pub lags: Vec<DVector<f64>>,
}

impl ControlDef {
    /// Whether the force depends on delta alone (no B1, B2 or lag column): what an ideal
    /// actuator (delta = command, no rate) can drive.
    pub fn is_static(&self) -> bool {
        self.b1.iter().chain(self.b2.iter()).all(|x| *x == 0.0)
            && self.lags.iter().all(|l| l.iter().all(|x| *x == 0.0))
    }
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

    /// sum_k w_k y_k over outputs on the same coordinates (named `name`, in `unit`): every
    /// row, including the aerodynamic part, is linear in the outputs.
    pub fn combination(name: &str, unit: &str, terms: &[(f64, &OutputDef)], n: usize) -> OutputDef {
        let mut out = OutputDef {
            name: name.into(),
            unit: unit.into(),
            displacement: DVector::zeros(n),
            velocity: DVector::zeros(n),
            acceleration: DVector::zeros(n),
            velocity_per_speed: DVector::zeros(n),
            aero: None,
        };
        for (w, o) in terms {
            out.displacement.axpy(*w, &o.displacement, 1.0);
            out.velocity.axpy(*w, &o.velocity, 1.0);
            out.acceleration.axpy(*w, &o.acceleration, 1.0);
            out.velocity_per_speed.axpy(*w, &o.velocity_per_speed, 1.0);
            if let Some(a) = &o.aero {
                let t = out.aero.get_or_insert_with(|| OutputAero {
                    a0: DVector::zeros(n),
                    a1: DVector::zeros(n),
                    a2: DVector::zeros(n),
                    lags: Vec::new(),
                    g0: 0.0,
                    gust_lags: Vec::new(),
                });
                t.a0.axpy(*w, &a.a0, 1.0);
                t.a1.axpy(*w, &a.a1, 1.0);
                t.a2.axpy(*w, &a.a2, 1.0);
                t.g0 += w * a.g0;
                if t.lags.len() < a.lags.len() {
                    t.lags.resize(a.lags.len(), DVector::zeros(n));
                }
                for (t, l) in t.lags.iter_mut().zip(&a.lags) {
                    t.axpy(*w, l, 1.0);
                }
                if t.gust_lags.len() < a.gust_lags.len() {
                    t.gust_lags.resize(a.gust_lags.len(), 0.0);
                }
                for (t, g) in t.gust_lags.iter_mut().zip(&a.gust_lags) {
                    *t += w * g;
                }
            }
        }
        out
    }

    /// The same output on `n` coordinates, the ones past the current count zero (coordinates
    /// appended to a model, such as actuator deflections).
    pub fn padded(&self, n: usize) -> OutputDef {
        let pad = |v: &DVector<f64>| {
            let mut p = DVector::zeros(n);
            p.rows_mut(0, v.len()).copy_from(v);
            p
        };
        OutputDef {
            name: self.name.clone(),
            unit: self.unit.clone(),
            displacement: pad(&self.displacement),
            velocity: pad(&self.velocity),
            acceleration: pad(&self.acceleration),
            velocity_per_speed: pad(&self.velocity_per_speed),
            aero: self.aero.as_ref().map(|a| OutputAero {
                a0: pad(&a.a0),
                a1: pad(&a.a1),
                a2: pad(&a.a2),
                lags: a.lags.iter().map(pad).collect(),
                g0: a.g0,
                gust_lags: a.gust_lags.clone(),
            }),
        }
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
