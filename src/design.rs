//! LQR design of a static output-feedback law for a scenario's control surfaces at its flight condition.
//!
//! The plant is the open loop with the scenario's surfaces (its actuators as states, the law
//! at zero gain) in first-order form at the scenario's speed, x' = A x + B u, u the surfaces'
//! commands in their units. With outputs y_w = C_w x + D_w u (in their units) weighted by W,
//!
//! ```text
//! J = int (y_w^T W y_w + e x^T x + r u^T u) dt:
//! Q = C_w^T W C_w + e I,   N = C_w^T W D_w,   R = r I + D_w^T W D_w
//! ```
//!
//! and the gain K = R^-1 (B^T P + N^T) of [`crate::analysis::riccati::care`]. u = -K x is a
//! static output feedback only when the states are sensor outputs: with y_s = C_s x of full
//! column rank, G = K C_s^+ gives u = -G y_s = -K x exactly.

use nalgebra::{DMatrix, DVector};

use crate::analysis::riccati::{self, Care, CareError};
use crate::error::Error;
use crate::linalg::C64;
use crate::model::assembly::LinearSystem;
use crate::model::control::{Actuator, Loop, close};
use crate::model::matrices::MatrixModel;
use crate::model::{Aeroelastic, FlightPoint, OutputDef};
use crate::scenario::Scenario;

/// What to design: the weights of the cost (see the module's documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignRequest {
    /// (output name, W_ii >= 0) [per output unit squared]: outputs of the open-loop model, as a
    /// law's `sensors` name them.
    pub weights: Vec<(String, f64)>,
    /// e >= 0: the identity's weight on every state (mixed units: the model's coordinates,
    /// their rates, lag and actuator states). Default 0.
    pub state_weight: f64,
    /// r > 0 [per surface unit squared]: R = r I. Default 1.
    pub control_weight: f64,
    /// The law's sensors; None: the first channels (displacements and rates of the open
    /// model, in catalogue order) that together measure every state.
    pub sensors: Option<Vec<String>>,
}

/// One weighted output.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Weight {
    pub name: String,
    pub unit: String,
    pub weight: f64,
}

/// The first instability of a loop, from the stability search.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FirstInstability {
    /// `flutter`, `divergence`, `unstable at low speed` or `none`.
    pub kind: String,
    /// V [ft/s | m/s], None without one.
    pub speed: Option<f64>,
    /// V / V_ref, None without one or without a reference speed.
    pub speed_ratio: Option<f64>,
    /// The search's range [V_ref ratios or speeds].
    pub searched: [f64; 2],
}

/// The designed law and what it does.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Design {
    pub scenario: String,
    /// V [ft/s | m/s] of the design.
    pub speed: f64,
    pub speed_ratio: Option<f64>,
    /// The speed's unit (`ft/s`, `m/s`) and the reference speed's symbol (`V_DC`, `V_ref`).
    pub speed_unit: String,
    pub reference_symbol: String,
    /// [slug/ft^3 | kg/m^3]
    pub density: f64,
    pub surfaces: Vec<String>,
    /// Each surface's unit (of u).
    pub surface_units: Vec<String>,
    /// The plant's states, in the order of A's rows: coordinates, their rates (`_rate`), lag
    /// states (`lagJ_coordinate`).
    pub states: Vec<String>,
    pub weights: Vec<Weight>,
    pub state_weight: f64,
    pub control_weight: f64,
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub a: DMatrix<f64>,
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub b: DMatrix<f64>,
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub q: DMatrix<f64>,
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub r: DMatrix<f64>,
    /// N, the cross weight (zero unless a weighted output reads u directly).
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub n: DMatrix<f64>,
    /// The Riccati solution P.
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub p: DMatrix<f64>,
    /// K: surfaces x states [surface unit per state unit].
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub k: DMatrix<f64>,
    /// The Riccati equation's relative residual.
    pub residual: f64,
    /// Eigenvalues of A [1/s], as [re, im].
    #[serde(serialize_with = "roots")]
    pub open_roots: Vec<C64>,
    /// Eigenvalues of A - B K [1/s].
    #[serde(serialize_with = "roots")]
    pub closed_roots: Vec<C64>,
    /// The law's sensors.
    pub sensors: Vec<String>,
    /// G = K C_s^+: surfaces x sensors [surface unit per sensor unit]; u = -G y.
    #[serde(serialize_with = "crate::model::control::serialize_matrix")]
    pub gain: DMatrix<f64>,
    /// ||G C_s - K||_F / ||K||_F.
    pub gain_fit: f64,
    /// The largest distance from a root of the scenario flown with the law to the nearest root
    /// of A - B K, over the largest |root|.
    pub flown_roots_mismatch: f64,
    /// The open loop's (the scenario's surfaces undriven) first instability over speed.
    pub open_loop: FirstInstability,
    /// The first instability with the designed law.
    pub closed_loop: FirstInstability,
    /// The `[[control.surface]]` and `[control.law]` tables to fly the law.
    #[serde(skip)]
    pub toml: String,
}

fn roots<S: serde::Serializer>(v: &[C64], s: S) -> Result<S::Ok, S::Error> {
    use serde::Serialize as _;
    let r: Vec<[f64; 2]> = v.iter().map(|c| [c.re, c.im]).collect();
    r.serialize(s)
}

fn bad(parameter: &'static str, what: String) -> Error {
    Error::NotFound { parameter, what }
}

/// The plant of the scenario's surfaces at its flight condition (see the module docs).
struct Plant {
    open: std::sync::Arc<MatrixModel>,
    /// The loop at zero gain, no law states.
    zero: Loop,
    f: FlightPoint,
    sys: LinearSystem,
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    states: Vec<String>,
    /// The channels a law or a weight may name.
    catalogue: Vec<OutputDef>,
    b_r: f64,
}

impl Plant {
    fn new(sc: &Scenario) -> Result<Self, Error> {
        let Some((lp, open)) = sc.plant.control.clone() else {
            return Err(bad(
                "scenario",
                format!(
                    "{}: no control surfaces to design for: LQR design needs [[control.surface]] (and the loop closed)",
                    sc.source.display()
                ),
            ));
        };
        for (i, s) in lp.surfaces.iter().enumerate() {
            if let Actuator::FirstOrder { .. } = s.actuator {
                return Err(bad(
                    "scenario",
                    format!(
                        "{}: control.surface[{i}].actuator.time_constant: LQR design takes ideal and second-order actuators (a first-order actuator's state is the law's, which the design replaces)",
                        sc.source.display()
                    ),
                ));
            }
        }
        let zero = Loop {
            surfaces: lp.surfaces.clone(),
            sensors: Vec::new(),
            gain: DMatrix::zeros(lp.surfaces.len(), 0),
            controller: None,
        };
        let closed = close(&open, &zero);
        let speed = crate::simulate::speed_of(&open, sc.flight.speed);
        let f = FlightPoint {
            speed,
            density: sc.flight.density,
        };
        let so = closed.second_order(&f);
        let sys = LinearSystem::assemble(&so)?;
        let nm = sys.n_motion;
        let a = sys.motion();
        let q = 0.5 * f.density * f.speed * f.speed;
        let mut b = DMatrix::zeros(nm, lp.surfaces.len());
        for (i, s) in lp.surfaces.iter().enumerate() {
            // A unit command [surface unit] is k control units: on the actuator's row (whose
            // static gain is 1), or the ideal surface's force q B0 k.
            let mut force = DVector::zeros(so.n());
            match lp.actuator_coordinate(open.dofs.len(), i) {
                Some(p) => force[p] = s.to_control,
                None => {
                    let b0 = &open.controls[s.control].b0;
                    force.rows_mut(0, b0.len()).axpy(q * s.to_control, b0, 0.0);
                }
            }
            let col = LinearSystem::force_column(&so, &force)?;
            b.column_mut(i).copy_from(&col.rows(0, nm));
        }
        let na = sys.n;
        let mut states: Vec<String> = closed.dofs.clone();
        states.extend(closed.dofs.iter().map(|d| format!("{d}_rate")));
        for l in 0..closed.lags.len() {
            states.extend(closed.dofs.iter().map(|d| format!("lag{}_{d}", l + 1)));
        }
        states.truncate(nm);
        let (_, catalogue) = crate::scenario::sensor_catalogue(&open);
        let catalogue = catalogue.iter().map(|o| o.padded(na)).collect();
        Ok(Plant {
            b_r: closed.reference_length,
            open,
            zero,
            f,
            sys,
            a,
            b,
            states,
            catalogue,
        })
    }

    /// An output's rows y = c x + d u on the plant's states and inputs.
    fn output(&self, o: &OutputDef) -> (DVector<f64>, DVector<f64>) {
        let (c, _) = self.sys.output_row(&o.at(&self.f, self.b_r));
        let nm = self.sys.n_motion;
        let c = c.rows(0, nm).into_owned();
        // output_row replaced xi'' by the state equation's rows; the inputs' share of xi''
        // (an ideal surface's force) is the feedthrough.
        let rows = o.at(&self.f, self.b_r);
        let n = self.sys.n;
        let mut d = DVector::zeros(self.b.ncols());
        for i in 0..n {
            let ai = rows.acceleration[i];
            if ai != 0.0 {
                d.axpy(ai, &self.b.row(n + i).transpose(), 1.0);
            }
        }
        (c, d)
    }

    fn find(&self, name: &str) -> Option<&OutputDef> {
        self.catalogue.iter().find(|o| o.name == name)
    }

    fn channel_list(&self) -> String {
        let names: Vec<&str> = self.catalogue.iter().map(|o| o.name.as_str()).collect();
        crate::error::clip(&names.join(", "))
    }
}

/// Designs the LQR law for `sc`'s surfaces at its flight condition, checks that the sensors
/// measure every state, and runs the stability search on the scenario flown with it.
pub fn design(sc: &Scenario, req: &DesignRequest) -> Result<Design, Error> {
    let r = req.control_weight;
    if !(r.is_finite() && r > 0.0) {
        return Err(bad(
            "control_weight",
            format!("control_weight: expected a weight > 0 [per surface unit squared], found {r}"),
        ));
    }
    let e = req.state_weight;
    if !(e.is_finite() && e >= 0.0) {
        return Err(bad(
            "state_weight",
            format!("state_weight: expected a weight >= 0, found {e}"),
        ));
    }
    let plant = Plant::new(sc)?;
    let (nm, nu) = (plant.a.nrows(), plant.b.ncols());
    let mut q = DMatrix::identity(nm, nm) * e;
    let mut ncross = DMatrix::zeros(nm, nu);
    let mut rm = DMatrix::identity(nu, nu) * r;
    let mut weights = Vec::new();
    for (k, (name, w)) in req.weights.iter().enumerate() {
        let Some(o) = plant.find(name) else {
            return Err(bad(
                "weights",
                format!(
                    "weights: `{name}` is not an output of the open-loop model; expected one of: {}",
                    plant.channel_list()
                ),
            ));
        };
        if req.weights[..k].iter().any(|(n, _)| n == name) {
            return Err(bad(
                "weights",
                format!("weights: `{name}` is weighted twice; give each output once"),
            ));
        }
        if !(w.is_finite() && *w >= 0.0) {
            return Err(bad(
                "weights",
                format!(
                    "weights: `{name}`: expected a weight >= 0 [per {} squared], found {w}",
                    unit_text(&o.unit)
                ),
            ));
        }
        let (c, d) = plant.output(o);
        q.ger(*w, &c, &c, 1.0);
        ncross.ger(*w, &c, &d, 1.0);
        rm.ger(*w, &d, &d, 1.0);
        weights.push(Weight {
            name: name.clone(),
            unit: o.unit.clone(),
            weight: *w,
        });
    }
    if q.iter().all(|x| *x == 0.0) {
        return Err(bad(
            "weights",
            "weights: expected at least one output with a weight > 0, or a state_weight > 0 (the cost weighs nothing)"
                .into(),
        ));
    }
    let care = riccati::care(&plant.a, &plant.b, &q, &rm, Some(&ncross))
        .map_err(|x| care_error(x, &plant.states))?;
    let open_roots = crate::linalg::eigenvalues(&plant.a).map_err(|x| {
        Error::Numeric(crate::error::NumericError::Eigen {
            speed: plant.f.speed,
            detail: x.to_string(),
        })
    })?;
    let (sensors, cs) = sensors(&plant, req.sensors.as_deref())?;
    let (gain, gain_fit) = output_gain(&care, &cs)?;
    let law = Loop {
        surfaces: plant.zero.surfaces.clone(),
        sensors: sensors.clone(),
        gain: gain.clone(),
        controller: None,
    };
    let mut flown = sc.clone();
    flown.plant.open_loop();
    let mut open_sc = flown.clone();
    flown.plant.close(law);
    open_sc.plant.close(plant.zero.clone());
    let mismatch = flown_mismatch(&flown, &plant.f, &care.closed_roots)?;
    let search = crate::stability::SearchOptions::default();
    let first = |s: &Scenario| -> Result<FirstInstability, Error> {
        let st = crate::sweep::analyze(s, &search, true)?;
        let vr = st.reference_speed;
        Ok(FirstInstability {
            kind: st.critical.words().to_string(),
            speed: st.critical_speed,
            speed_ratio: st.critical_speed.zip(vr).map(|(v, r)| v / r),
            searched: st.searched,
        })
    };
    let toml = law_toml(sc, &plant, &sensors, &gain, req);
    Ok(Design {
        scenario: sc.name.clone(),
        speed: plant.f.speed,
        speed_ratio: plant.open.reference_speed.map(|v| plant.f.speed / v),
        speed_unit: plant.open.units.speed().to_string(),
        reference_symbol: plant.open.reference_symbol.to_string(),
        density: plant.f.density,
        surfaces: plant.zero.surfaces.iter().map(|s| s.name.clone()).collect(),
        surface_units: plant.zero.surfaces.iter().map(|s| s.unit.clone()).collect(),
        states: plant.states.clone(),
        weights,
        state_weight: e,
        control_weight: r,
        a: plant.a.clone(),
        b: plant.b.clone(),
        q,
        r: rm,
        n: ncross,
        p: care.p.clone(),
        k: care.k.clone(),
        residual: care.residual,
        open_roots,
        closed_roots: care.closed_roots.clone(),
        sensors: sensors.iter().map(|o| o.name.clone()).collect(),
        gain,
        gain_fit,
        flown_roots_mismatch: mismatch,
        open_loop: first(&open_sc)?,
        closed_loop: first(&flown)?,
        toml,
    })
}

fn unit_text(u: &str) -> &str {
    if u.is_empty() { "unit" } else { u }
}

/// The Riccati solver's refusal, with the plant's state names.
fn care_error(e: CareError, states: &[String]) -> Error {
    let names = |idx: &[usize]| -> String {
        idx.iter()
            .map(|&i| {
                states
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("state {i}"))
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    match e {
        CareError::Undetectable { root, states: idx } => bad(
            "weights",
            format!(
                "weights: no stabilizing LQR gain: the neutral root at {} (mostly in the state(s) {}) is not seen by the cost; weigh an output that reads it (e.g. the coordinate itself) or give a state_weight > 0",
                riccati::root_text(root),
                names(&idx)
            ),
        ),
        CareError::Unstabilizable { root, states: idx } => bad(
            "scenario",
            format!(
                "no stabilizing LQR gain: the root at {} (mostly in the state(s) {}) is not stable and no surface moves it",
                riccati::root_text(root),
                names(&idx)
            ),
        ),
        e => bad("weights", format!("weights: no stabilizing LQR gain: {e}")),
    }
}

/// The law's sensors and C_s (sensors x states), of full column rank, or the refusal naming
/// the states no sensor measures.
fn sensors(
    plant: &Plant,
    names: Option<&[String]>,
) -> Result<(Vec<OutputDef>, DMatrix<f64>), Error> {
    let nm = plant.a.nrows();
    let mut chosen: Vec<OutputDef> = Vec::new();
    let mut rows: Vec<DVector<f64>> = Vec::new();
    match names {
        Some(list) => {
            for (k, name) in list.iter().enumerate() {
                let Some(o) = plant.find(name) else {
                    return Err(bad(
                        "sensors",
                        format!(
                            "sensors: `{name}` is not a channel of the open-loop model; expected one of: {}",
                            plant.channel_list()
                        ),
                    ));
                };
                if list[..k].contains(name) {
                    return Err(bad("sensors", format!("sensors: `{name}` twice")));
                }
                let (c, d) = plant.output(o);
                if d.iter().any(|x| *x != 0.0) {
                    return Err(bad(
                        "sensors",
                        format!(
                            "sensors: `{name}` reads the surfaces' commands directly (an acceleration): u = -G y would be an algebraic loop; choose displacements and rates"
                        ),
                    ));
                }
                chosen.push(o.clone());
                rows.push(c);
            }
        }
        None => {
            // Greedy: the static channels (no acceleration, no 1/V or aerodynamic part, so the
            // law reads the same rows at every speed) that raise the rank.
            for o in &plant.catalogue {
                let static_row = o.acceleration.iter().all(|x| *x == 0.0)
                    && o.velocity_per_speed.iter().all(|x| *x == 0.0)
                    && o.aero.is_none();
                if !static_row || rows.len() == nm {
                    continue;
                }
                let (c, _) = plant.output(o);
                let mut trial = rows.clone();
                trial.push(c.clone());
                if rank(&stack(&trial, nm)) == trial.len() {
                    rows.push(c);
                    chosen.push(o.clone());
                }
            }
        }
    }
    let cs = stack(&rows, nm);
    let unmeasured = unmeasured(&cs);
    if !unmeasured.is_empty() || chosen.is_empty() {
        let list: Vec<&str> = unmeasured
            .iter()
            .map(|&j| plant.states[j].as_str())
            .collect();
        return Err(bad(
            "sensors",
            format!(
                "sensors: the LQR law u = -K x is a static output feedback only when the sensors measure every state, and {} of the {nm} states are not measured by {}: {} (actuator and lag states have no sensor channel; a law with an observer is not available)",
                unmeasured.len().max(1),
                if names.is_some() {
                    "the sensors given".to_string()
                } else {
                    "any displacement or rate channel".to_string()
                },
                crate::error::clip(&list.join(", "))
            ),
        ));
    }
    Ok((chosen, cs))
}

fn stack(rows: &[DVector<f64>], n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), n, |i, j| rows[i][j])
}

/// The numerical rank (singular values above 1e-10 of the largest).
fn rank(m: &DMatrix<f64>) -> usize {
    if m.nrows() == 0 {
        return 0;
    }
    let sv = m.clone().svd(false, false).singular_values;
    let top = sv.max();
    sv.iter().filter(|s| **s > 1e-10 * top).count()
}

/// The states (unit vectors e_j) not in the row space of `cs`.
fn unmeasured(cs: &DMatrix<f64>) -> Vec<usize> {
    let n = cs.ncols();
    if cs.nrows() == 0 {
        return (0..n).collect();
    }
    let svd = cs.clone().svd(false, true);
    let top = svd.singular_values.max();
    let vt = svd.v_t.expect("v_t");
    let keep: Vec<usize> = (0..svd.singular_values.len())
        .filter(|&i| svd.singular_values[i] > 1e-10 * top)
        .collect();
    (0..n)
        .filter(|&j| {
            let inside: f64 = keep.iter().map(|&i| vt[(i, j)] * vt[(i, j)]).sum();
            (1.0 - inside).abs() > 1e-8
        })
        .collect()
}

/// G = K C_s^+ and ||G C_s - K||_F / ||K||_F (refused above 1e-9: then G is not K).
fn output_gain(care: &Care, cs: &DMatrix<f64>) -> Result<(DMatrix<f64>, f64), Error> {
    let pinv = cs.clone().pseudo_inverse(1e-12 * cs.amax()).map_err(|x| {
        bad(
            "sensors",
            format!("sensors: C_s has no pseudo-inverse: {x}"),
        )
    })?;
    let g = &care.k * pinv;
    let fit = (&g * cs - &care.k).norm() / care.k.norm().max(f64::MIN_POSITIVE);
    if !(fit < 1e-9) {
        return Err(bad(
            "sensors",
            format!("sensors: G C_s reproduces K only to {fit:.1e} relative (expected 1e-9)"),
        ));
    }
    Ok((g, fit))
}

/// The largest distance from a root of the scenario flown with the law (at `f`) to the
/// nearest of `expected`, over the largest |root|.
fn flown_mismatch(sc: &Scenario, f: &FlightPoint, expected: &[C64]) -> Result<f64, Error> {
    let m = sc.model();
    let sys = LinearSystem::assemble(&m.second_order(f))?;
    let roots = crate::linalg::eigenvalues(&sys.motion()).map_err(|x| {
        Error::Numeric(crate::error::NumericError::Eigen {
            speed: f.speed,
            detail: x.to_string(),
        })
    })?;
    let scale = expected.iter().map(|s| s.norm()).fold(0.0, f64::max);
    let worst = roots
        .iter()
        .map(|s| {
            expected
                .iter()
                .map(|e| (s - e).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    Ok(worst / scale.max(f64::MIN_POSITIVE))
}

/// The `[[control.surface]]` tables of `sc` and the new `[control.law]`, as TOML.
fn law_toml(
    sc: &Scenario,
    plant: &Plant,
    sensors: &[OutputDef],
    gain: &DMatrix<f64>,
    req: &DesignRequest,
) -> String {
    use std::fmt::Write as _;
    let s = |x: &str| toml::Value::String(x.to_string()).to_string();
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# LQR law by `flexfly design` for {} at V = {}{}.",
        s(&sc.name),
        plant.f.speed,
        plant
            .open
            .reference_speed
            .map(|v| format!(" ({} of the reference speed)", plant.f.speed / v))
            .unwrap_or_default()
    );
    let w: Vec<String> = req
        .weights
        .iter()
        .map(|(n, w)| format!("{n}={w}"))
        .collect();
    let _ = writeln!(
        t,
        "# Weights: {}; state weight {}; control weight {}.",
        if w.is_empty() {
            "none".into()
        } else {
            w.join(", ")
        },
        req.state_weight,
        req.control_weight
    );
    let _ = writeln!(t, "# These tables replace the scenario's [control] tables.");
    for sf in &plant.zero.surfaces {
        let _ = writeln!(t, "\n[[control.surface]]");
        let _ = writeln!(t, "name = {}", s(&sf.name));
        let _ = writeln!(t, "kind = {}", s(&plant.open.controls[sf.control].name));
        let _ = writeln!(t, "unit = {}", s(&sf.unit));
        if let Actuator::SecondOrder {
            natural_frequency_rad_s: wn,
            damping: z,
        } = sf.actuator
        {
            let _ = writeln!(
                t,
                "actuator = {{ natural_frequency = {wn:?}, damping = {z:?} }}"
            );
        }
        if let Some(l) = sf.position_limit {
            let _ = writeln!(t, "position_limit = {l:?}");
        }
        if let Some(l) = sf.rate_limit {
            let _ = writeln!(t, "rate_limit = {l:?}");
        }
    }
    let _ = writeln!(t, "\n[control.law]\nkind = \"gain\"");
    let names: Vec<String> = sensors.iter().map(|o| s(&o.name)).collect();
    let _ = writeln!(t, "sensors = [{}]", names.join(", "));
    let _ = writeln!(t, "gain = [");
    for i in 0..gain.nrows() {
        let row: Vec<String> = gain.row(i).iter().map(|g| format!("{g:?}")).collect();
        let _ = writeln!(t, "  [{}],", row.join(", "));
    }
    let _ = writeln!(t, "]");
    t
}

impl Design {
    /// The report: K, the roots at the design speed, the first instability over speed.
    pub fn text(&self) -> String {
        use std::fmt::Write as _;
        let mut t = String::new();
        let ratio = self
            .speed_ratio
            .map(|r| format!(" ({r:.4} {})", self.reference_symbol))
            .unwrap_or_default();
        let _ = writeln!(
            t,
            "{}: LQR design at V = {:.4} {}{ratio}",
            self.scenario, self.speed, self.speed_unit
        );
        let w: Vec<String> = self
            .weights
            .iter()
            .map(|w| format!("{}={} [1/{}^2]", w.name, w.weight, unit_text(&w.unit)))
            .collect();
        let _ = writeln!(
            t,
            "weights: {}; state weight {}; control weight {} per surface unit^2; Riccati residual {:.1e}",
            if w.is_empty() {
                "none".into()
            } else {
                w.join(", ")
            },
            self.state_weight,
            self.control_weight,
            self.residual
        );
        let _ = writeln!(t, "\nK (u = -K x) [surface unit per state unit]:");
        let _ = write!(t, "{:>16}", "state");
        for (s, u) in self.surfaces.iter().zip(&self.surface_units) {
            let _ = write!(t, " {:>16}", format!("{s} [{u}]"));
        }
        let _ = writeln!(t);
        for (j, name) in self.states.iter().enumerate() {
            let _ = write!(t, "{name:>16}");
            for i in 0..self.k.nrows() {
                let _ = write!(t, " {:>16.6e}", self.k[(i, j)]);
            }
            let _ = writeln!(t);
        }
        let _ = writeln!(
            t,
            "\nlaw u = -G y, G = K C_s^+ (G C_s = K to {:.1e}):",
            self.gain_fit
        );
        for (k, name) in self.sensors.iter().enumerate() {
            let _ = write!(t, "{name:>16}");
            for i in 0..self.gain.nrows() {
                let _ = write!(t, " {:>16.6e}", self.gain[(i, k)]);
            }
            let _ = writeln!(t);
        }
        let _ = writeln!(
            t,
            "\nroots at V = {:.4} {} [1/s]:",
            self.speed, self.speed_unit
        );
        let _ = writeln!(t, "{:>30} {:>30}", "open loop (A)", "closed loop (A - B K)");
        let sorted = |v: &[C64]| {
            let mut v: Vec<C64> = v.to_vec();
            v.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
            v
        };
        let (o, c) = (sorted(&self.open_roots), sorted(&self.closed_roots));
        for i in 0..o.len().max(c.len()) {
            let f = |v: &[C64]| {
                v.get(i)
                    .map(|s| format!("{:+.5e} {:+.5e}i", s.re, s.im))
                    .unwrap_or_default()
            };
            let _ = writeln!(t, "{:>30} {:>30}", f(&o), f(&c));
        }
        let _ = writeln!(
            t,
            "the scenario flown with the law has these roots to {:.1e} of the largest",
            self.flown_roots_mismatch
        );
        let (u, sym) = (&self.speed_unit, &self.reference_symbol);
        let line = |f: &FirstInstability| match (f.speed, f.speed_ratio) {
            (Some(v), Some(r)) => format!("{} at V = {v:.4} {u} ({r:.4} {sym})", f.kind),
            (Some(v), None) => format!("{} at V = {v:.4} {u}", f.kind),
            _ => format!(
                "{} (searched V = {:.4} to {:.4} {u})",
                f.kind, f.searched[0], f.searched[1]
            ),
        };
        let _ = writeln!(t, "\nfirst instability over speed (the gain fixed):");
        let _ = writeln!(t, "  open loop:  {}", line(&self.open_loop));
        let _ = writeln!(t, "  with law:   {}", line(&self.closed_loop));
        t
    }
}
