//! Closing a feedback loop on a model: control surfaces, their actuators and an output-feedback
//! law folded into a larger model whose extra coordinates are the actuator deflections.
//!
//! With sensors y (outputs of the model) and the law u = -G y, a surface with a second-order
//! actuator adds a coordinate delta (in its control's unit) and the row
//!
//! ```text
//! delta'' + 2 zeta omega delta' + omega^2 delta = omega^2 u_c,    u_c = -k G y
//! ```
//!
//! (k: control units per surface unit; the row is divided by omega^2, so that its inertia
//! 1/omega^2 weighs the actuator against the airframe's coordinates as its lag behind the
//! command does: roots are labelled by the coordinate with the most kinetic energy), and the control's Roger columns B0, B1, B2, Ld_j become
//! the columns of delta in A0, A1, A2, L_j. An ideal actuator (delta = u_c) adds no coordinate:
//! its force q B0 u_c moves to the left-hand side, q B0 k G (rows of y) added to M, C, K and
//! subtracted from the lag and gust gains. The sensor rows depend on the flight condition (an
//! angle of attack theta + w'/V, an aerodynamic load), so the feedback terms are not Roger
//! form: [`Feedback::apply`] adds them at each flight point, after the Roger terms.
//!
//! The result is an ordinary [`MatrixModel`] with a non-symmetric M where the loop feeds
//! accelerations back; every analysis and run takes it as it takes the open loop.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::matrices::MatrixModel;
use super::{FlightPoint, OutputDef, SecondOrder};

/// A surface's actuator: from the commanded deflection u_c to the deflection delta.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Actuator {
    /// delta = u_c: only for a control whose force depends on delta alone
    /// ([`super::ControlDef::is_static`]).
    Ideal,
    /// T delta' + delta = u_c: only for a control whose force depends on delta alone. The
    /// surface is ideal in the closed model and delta a state of the law
    /// ([`first_order_law`], [`Surface::lag_state`]).
    FirstOrder {
        /// T [s], > 0.
        time_constant_s: f64,
    },
    /// delta'' + 2 zeta omega delta' + omega^2 delta = omega^2 u_c.
    SecondOrder {
        /// omega [rad/s], > 0.
        natural_frequency_rad_s: f64,
        /// zeta [-], > 0.
        damping: f64,
    },
}

/// A control surface the law drives.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Surface {
    /// Its channel names: `name` (deflection), `name_rate`, `name_command`.
    pub name: String,
    /// Index into the model's controls.
    pub control: usize,
    /// The unit of the law's output and of the surface's channels (e.g. `deg`).
    pub unit: String,
    /// Control units per surface unit (pi/180 for a `deg` surface on a `rad` control).
    pub to_control: f64,
    pub actuator: Actuator,
    /// The command's limit [surface unit], > 0 (a second-order actuator only): the actuator
    /// receives clamp(u, -limit, limit). None: unlimited.
    pub position_limit: Option<f64>,
    /// The actuator's rate limit [surface unit / s], > 0 (a second-order actuator only): the
    /// actuator is the cascade delta'' = 2 zeta omega (clamp(r, -limit, limit) - delta') with
    /// r = omega / (2 zeta) (u - delta), the linear actuator while |r| <= limit, and |delta'|
    /// never passes the limit. None: unlimited.
    pub rate_limit: Option<f64>,
    /// A first-order actuator's deflection [surface unit]: the index of the law's state that
    /// carries it ([`first_order_law`]); None for the other actuators.
    #[serde(skip)]
    pub lag_state: Option<usize>,
}

impl Actuator {
    /// Whether the actuator is a coordinate of the closed model (second order).
    pub fn is_coordinate(&self) -> bool {
        matches!(self, Actuator::SecondOrder { .. })
    }
}

/// A checked loop: surfaces, sensors and the law u = -(C_c x_c + G y), x_c' = A_c x_c + B_c y
/// (a static output feedback has no controller states: u = -G y).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Loop {
    pub surfaces: Vec<Surface>,
    /// The sensors, outputs on the open model's coordinates (their names are the law's
    /// `sensors`).
    #[serde(skip)]
    pub sensors: Vec<OutputDef>,
    /// G (the state-space law's D) [surface unit per sensor unit]: surfaces x sensors.
    #[serde(serialize_with = "serialize_matrix")]
    pub gain: DMatrix<f64>,
    /// The law's states, if it has any.
    #[serde(skip)]
    pub controller: Option<Controller>,
}

/// A linear controller's state equations x_c' = A_c x_c + B_c y and its output part C_c x_c
/// (u = -(C_c x_c + D y), D the loop's gain). In the closed model each state x_c,j is the
/// velocity of a coordinate zeta_j (zeta'' = A_c zeta' + B_c y): zeta itself is a neutral
/// (rigid) coordinate, one root at s = 0 each, that nothing reads.
#[derive(Debug, Clone, PartialEq)]
pub struct Controller {
    /// A_c: states x states [1/s].
    pub a: DMatrix<f64>,
    /// B_c: states x sensors.
    pub b: DMatrix<f64>,
    /// C_c: surfaces x states [surface unit per state unit].
    pub c: DMatrix<f64>,
    /// w_j > 0: each state's row in the closed model, w_j (zeta_j'' - A_c zeta' - B_c y) = 0,
    /// is scaled by it, which changes no root but weighs the state's kinetic energy
    /// w_j x_c,j^2 / 2 against the airframe's when roots are labelled: 1 for a law's own states,
    /// the time scale squared (tau^2, T^2) for delay filters and first-order actuators, which
    /// otherwise name the airframe modes that pass through them.
    pub inertia: DVector<f64>,
}

impl Loop {
    /// The controller's state count (0 for a static law).
    pub fn controller_states(&self) -> usize {
        self.controller.as_ref().map_or(0, |c| c.a.nrows())
    }

    /// The coordinate of surface `i`'s actuator in the closed model of an open model with `n`
    /// coordinates ([`close`] appends them in surface order), or None for an ideal surface.
    pub fn actuator_coordinate(&self, n: usize, i: usize) -> Option<usize> {
        self.surfaces[i].actuator.is_coordinate().then(|| {
            n + self.surfaces[..i]
                .iter()
                .filter(|s| s.actuator.is_coordinate())
                .count()
        })
    }

    /// The command r = k (G_i y + C_c,i x_c) surface `i`'s law computes [control units] (the
    /// actuator receives -r), as a row of the first-order system `sys` of the closed model at
    /// `f` (`b_r` its reference length), and its direct part d (the command is c . x + d u):
    /// the gust's when `with_gust`, else the feedthrough of whatever input `sys.g` carries,
    /// the sensors' own gust terms left out.
    pub fn command_row(
        &self,
        i: usize,
        sys: &super::assembly::LinearSystem,
        f: &FlightPoint,
        b_r: f64,
        with_gust: bool,
    ) -> (DVector<f64>, f64) {
        let na = sys.n;
        let k = self.surfaces[i].to_control;
        let mut c = DVector::zeros(sys.states());
        let mut d = 0.0;
        for (m, o) in self.sensors.iter().enumerate() {
            let g = k * self.gain[(i, m)];
            if g == 0.0 {
                continue;
            }
            let mut rows = o.padded(na).at(f, b_r);
            if !with_gust {
                rows.gust = 0.0;
                rows.gust_lags.iter_mut().for_each(|x| *x = 0.0);
            }
            let (cm, dm) = sys.output_row(&rows);
            c.axpy(g, &cm, 1.0);
            d += g * dm;
        }
        // The controller's states are the velocities of its coordinates, the last ones: zeta_j'
        // is state na + zeta0 + j.
        if let Some(ctl) = &self.controller {
            let zeta0 = na - ctl.a.nrows();
            for j in 0..ctl.a.nrows() {
                c[na + zeta0 + j] += k * ctl.c[(i, j)];
            }
        }
        (c, d)
    }
}

/// A matrix as JSON rows (for `serialize_with`).
pub(crate) fn serialize_matrix<S: serde::Serializer>(
    m: &DMatrix<f64>,
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::Serialize as _;
    let rows: Vec<Vec<f64>> = (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect();
    rows.serialize(s)
}

/// The flight-condition-dependent terms of a closed loop (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    /// The sensors on the closed model's coordinates.
    sensors: Vec<OutputDef>,
    rows: Vec<FeedbackRow>,
}

/// A term w . y (rows of the sensors) added to the left-hand side of a row (an actuator's or
/// a controller state's), or times q B0 to every row (an ideal surface's force), with, for
/// the latter, q B0 times its controller-state velocities.
#[derive(Debug, Clone, PartialEq)]
struct FeedbackRow {
    /// The coordinate whose row it is, or None: an ideal surface, by `b0`.
    row: Option<usize>,
    /// B0 on the closed model's coordinates (an ideal surface's force per delta).
    b0: DVector<f64>,
    /// w: per sensor.
    weights: DVector<f64>,
    /// (coordinate, coefficient) of the controller velocities an ideal surface's force reads.
    controller: Vec<(usize, f64)>,
}

#[derive(Debug, Clone, PartialEq)]
struct Closed {
    /// The actuator's coordinate, or None for an ideal actuator.
    actuator: Option<usize>,
    /// B0 on the closed model's coordinates (what an ideal actuator's force is per delta).
    b0: DVector<f64>,
}

/// The closed-loop model: `open` with one coordinate per surface with actuator dynamics, the
/// surfaces' channels as outputs (deflection, rate and command in the surface's unit; an ideal
/// surface has its deflection only), and the feedback terms.
pub fn close(open: &MatrixModel, lp: &Loop) -> MatrixModel {
    let n = open.dofs.len();
    let dynamic: Vec<usize> = (0..lp.surfaces.len())
        .filter(|&i| lp.surfaces[i].actuator.is_coordinate())
        .collect();
    let nc = lp.controller_states();
    let na = n + dynamic.len() + nc;
    // The controller's coordinates follow the actuators'.
    let zeta0 = n + dynamic.len();
    let lay = Layout { n, nc, na, zeta0 };
    let mut cl = grown(open, lay);
    let closed = add_actuators(&mut cl, open, lp, lay);
    if let Some(ctl) = &lp.controller {
        add_controller(&mut cl, lp, ctl, &closed, lay);
    }
    let sensors: Vec<OutputDef> = lp.sensors.iter().map(|o| o.padded(na)).collect();
    cl.outputs = open.outputs.iter().map(|o| o.padded(na)).collect();
    add_surface_outputs(&mut cl, lp, &closed, &sensors, lay);
    if let Some(g) = &mut cl.geometry {
        let points = g.points.len();
        g.shapes.resize(na, DMatrix::zeros(points, 3));
    }
    let rows = feedback_rows(lp, &closed, lay);
    cl.feedback = Some(Arc::new(Feedback { sensors, rows }));
    cl
}

/// Where [`close`]'s coordinates lie: the open model's `n`, the `nc` controller states from
/// `zeta0` on (after the actuators), `na` in all.
#[derive(Debug, Clone, Copy)]
struct Layout {
    n: usize,
    nc: usize,
    na: usize,
    zeta0: usize,
}

impl Layout {
    /// An open model's n x n matrix in the top-left corner of an na x na zero one.
    fn grow(&self, m: &DMatrix<f64>) -> DMatrix<f64> {
        let mut g = DMatrix::zeros(self.na, self.na);
        g.view_mut((0, 0), (self.n, self.n)).copy_from(m);
        g
    }

    /// An open model's n-vector in the first rows of an na zero vector.
    fn grow_v(&self, v: &DVector<f64>) -> DVector<f64> {
        let mut g = DVector::zeros(self.na);
        g.rows_mut(0, self.n).copy_from(v);
        g
    }
}

/// `open` grown to the closed model's coordinates (zeros in the new ones), before the loop's terms.
fn grown(open: &MatrixModel, lay: Layout) -> MatrixModel {
    let grow = |m: &DMatrix<f64>| lay.grow(m);
    let grow_v = |v: &DVector<f64>| lay.grow_v(v);
    let mut cl = open.clone();
    cl.mass = grow(&open.mass);
    cl.damping = grow(&open.damping);
    cl.stiffness = grow(&open.stiffness);
    cl.a0 = grow(&open.a0);
    cl.a1 = grow(&open.a1);
    cl.a2 = grow(&open.a2);
    cl.lags = open.lags.iter().map(|(g, l)| (*g, grow(l))).collect();
    cl.g0 = grow_v(&open.g0);
    cl.gust_lags = open
        .gust_lags
        .iter()
        .map(|(g, l)| (*g, grow_v(l)))
        .collect();
    cl.controls = open
        .controls
        .iter()
        .map(|c| super::ControlDef {
            b0: grow_v(&c.b0),
            b1: grow_v(&c.b1),
            b2: grow_v(&c.b2),
            lags: c.lags.iter().map(grow_v).collect(),
            ..c.clone()
        })
        .collect();
    cl
}

/// Each second-order actuator's coordinate and row in `cl`, and what the later steps read of it.
fn add_actuators(cl: &mut MatrixModel, open: &MatrixModel, lp: &Loop, lay: Layout) -> Vec<Closed> {
    let n = lay.n;
    let mut closed = Vec::with_capacity(lp.surfaces.len());
    for (si, s) in lp.surfaces.iter().enumerate() {
        let c = &open.controls[s.control];
        // Appended in surface order, as the dofs are pushed below.
        let actuator = match (s.actuator, lp.actuator_coordinate(n, si)) {
            (
                Actuator::SecondOrder {
                    natural_frequency_rad_s: w,
                    damping: z,
                },
                Some(p),
            ) => {
                cl.mass[(p, p)] = 1.0 / (w * w);
                cl.damping[(p, p)] = 2.0 * z / w;
                cl.stiffness[(p, p)] = 1.0;
                for i in 0..n {
                    cl.a0[(i, p)] = c.b0[i];
                    cl.a1[(i, p)] = c.b1[i];
                    cl.a2[(i, p)] = c.b2[i];
                }
                for ((_, l), col) in cl.lags.iter_mut().zip(&c.lags) {
                    l.view_mut((0, p), (n, 1)).copy_from(col);
                }
                cl.dofs.push(format!("{}_actuator", s.name));
                cl.rigid.push(false);
                cl.mode_labels.push(format!("{} actuator", s.name));
                Some(p)
            }
            _ => None,
        };
        closed.push(Closed {
            actuator,
            b0: lay.grow_v(&c.b0),
        });
    }
    closed
}

/// The controller's neutral coordinates in `cl`, and its velocities in the actuators' rows.
fn add_controller(
    cl: &mut MatrixModel,
    lp: &Loop,
    ctl: &Controller,
    closed: &[Closed],
    lay: Layout,
) {
    let Layout { nc, zeta0, .. } = lay;
    for j in 0..nc {
        let z = zeta0 + j;
        let w = ctl.inertia[j];
        cl.mass[(z, z)] = w;
        for l in 0..nc {
            cl.damping[(z, zeta0 + l)] = -w * ctl.a[(j, l)];
        }
        cl.dofs.push(format!("controller_{j}"));
        cl.rigid.push(true);
        cl.mode_labels.push("controller".into());
    }
    // A first-order actuator's state is named as a second-order actuator's coordinate is.
    for s in &lp.surfaces {
        if let Some(j) = s.lag_state {
            cl.dofs[zeta0 + j] = format!("{}_actuator", s.name);
            cl.mode_labels[zeta0 + j] = format!("{} actuator", s.name);
        }
    }
    // A surface with an actuator reads the controller's velocities in its own row:
    // delta'' / omega^2 + ... + delta + k C_c zeta' + k D y = 0.
    for (i, (s, c)) in lp.surfaces.iter().zip(closed).enumerate() {
        if let Some(p) = c.actuator {
            for j in 0..nc {
                cl.damping[(p, zeta0 + j)] = s.to_control * ctl.c[(i, j)];
            }
        }
    }
}

/// Each surface's channels on `cl`'s outputs: its command (ideal), or deflection, rate, command.
fn add_surface_outputs(
    cl: &mut MatrixModel,
    lp: &Loop,
    closed: &[Closed],
    sensors: &[OutputDef],
    lay: Layout,
) {
    let Layout { nc, na, zeta0, .. } = lay;
    for (i, (s, c)) in lp.surfaces.iter().zip(closed).enumerate() {
        let terms: Vec<(f64, &OutputDef)> = sensors
            .iter()
            .enumerate()
            .map(|(k, o)| (-lp.gain[(i, k)], o))
            .collect();
        let mut command = OutputDef::combination(&s.name, &s.unit, &terms, na);
        if let Some(ctl) = &lp.controller {
            for j in 0..nc {
                command.velocity[zeta0 + j] -= ctl.c[(i, j)];
            }
        }
        match (c.actuator, s.lag_state, s.actuator) {
            (None, Some(j), Actuator::FirstOrder { time_constant_s: t }) => {
                // The command (an ideal surface's) is delta = x_a = zeta_a'; its rate is
                // zeta_a'' and the actuator's command delta + T delta'.
                let z = zeta0 + j;
                let mut rate = OutputDef {
                    name: format!("{}_rate", s.name),
                    unit: format!("{}/s", s.unit),
                    ..command.clone()
                };
                rate.velocity.fill(0.0);
                rate.acceleration[z] = 1.0;
                let mut cmd = OutputDef {
                    name: format!("{}_command", s.name),
                    ..command.clone()
                };
                cmd.acceleration[z] += t;
                cl.outputs.push(command);
                cl.outputs.push(rate);
                cl.outputs.push(cmd);
            }
            (None, _, _) => cl.outputs.push(command),
            (Some(p), _, _) => {
                let mut unit_row = DVector::zeros(na);
                unit_row[p] = 1.0 / s.to_control;
                let zero = DVector::zeros(na);
                let row =
                    |name: String, unit: String, d: &DVector<f64>, v: &DVector<f64>| OutputDef {
                        name,
                        unit,
                        displacement: d.clone(),
                        velocity: v.clone(),
                        acceleration: zero.clone(),
                        velocity_per_speed: zero.clone(),
                        aero: None,
                    };
                cl.outputs
                    .push(row(s.name.clone(), s.unit.clone(), &unit_row, &zero));
                cl.outputs.push(row(
                    format!("{}_rate", s.name),
                    format!("{}/s", s.unit),
                    &zero,
                    &unit_row,
                ));
                cl.outputs.push(OutputDef {
                    name: format!("{}_command", s.name),
                    ..command
                });
            }
        }
    }
}

/// The terms [`Feedback::apply`] adds at each flight point: per surface, then per controller state.
fn feedback_rows(lp: &Loop, closed: &[Closed], lay: Layout) -> Vec<FeedbackRow> {
    let Layout { nc, na, zeta0, .. } = lay;
    let mut rows = Vec::new();
    for (i, (s, c)) in lp.surfaces.iter().zip(closed).enumerate() {
        let k = s.to_control;
        let controller = match (&lp.controller, c.actuator) {
            (Some(ctl), None) => (0..nc).map(|j| (zeta0 + j, k * ctl.c[(i, j)])).collect(),
            _ => Vec::new(),
        };
        rows.push(FeedbackRow {
            row: c.actuator,
            b0: c.b0.clone(),
            weights: DVector::from_fn(lp.gain.ncols(), |m, _| k * lp.gain[(i, m)]),
            controller,
        });
    }
    if let Some(ctl) = &lp.controller {
        // zeta'' - A_c zeta' - B_c y = 0.
        for j in 0..nc {
            rows.push(FeedbackRow {
                row: Some(zeta0 + j),
                b0: DVector::zeros(na),
                weights: DVector::from_fn(ctl.b.ncols(), |m, _| -ctl.inertia[j] * ctl.b[(j, m)]),
                controller: Vec::new(),
            });
        }
    }
    rows
}

/// The position and rate limits of `lp` closed on `open` (`closed` = [`close`]`(open, lp)`),
/// as saturations of the closed system `sys` at `f` (`so` its second-order form there): per
/// limited surface, the command u_c = -k G y [control units] as a row of the state and the
/// gust, and the column of a unit force on its actuator row. A rate limit follows its
/// surface's position limit, whose excess it reads.
pub fn saturations(
    lp: &Loop,
    open: &MatrixModel,
    closed: &MatrixModel,
    so: &SecondOrder,
    sys: &super::assembly::LinearSystem,
    f: &FlightPoint,
) -> Result<Vec<super::assembly::Saturation>, crate::error::NumericError> {
    use super::assembly::{LimitKind, Saturation};
    let mut out = Vec::new();
    for (i, s) in lp.surfaces.iter().enumerate() {
        let Some(p) = lp.actuator_coordinate(open.dofs.len(), i) else {
            continue;
        };
        if s.position_limit.is_none() && s.rate_limit.is_none() {
            continue;
        }
        let mut force = DVector::zeros(closed.dofs.len());
        force[p] = 1.0;
        let b = super::assembly::LinearSystem::force_column(so, &force)?;
        // u_c = -r.
        let (c, d) = lp.command_row(i, sys, f, closed.reference_length, true);
        let (c, d) = (-c, -d);
        let mut position = None;
        if let Some(limit) = s.position_limit {
            position = Some(out.len());
            out.push(Saturation {
                name: s.name.clone(),
                kind: LimitKind::Position,
                shown_limit: limit,
                b: b.clone(),
                c: c.clone(),
                d,
                inner: None,
                limit: limit * s.to_control,
            });
        }
        if let (
            Some(limit),
            Actuator::SecondOrder {
                natural_frequency_rad_s: w,
                damping: z,
            },
        ) = (s.rate_limit, s.actuator)
        {
            // r = omega / (2 zeta) (u_s - delta), u_s the position-limited command; delta is
            // state p. The excess enters the row (divided by omega^2) times 2 zeta / omega.
            let gain = w / (2.0 * z);
            let mut cr = c * gain;
            cr[p] -= gain;
            out.push(Saturation {
                name: s.name.clone(),
                kind: LimitKind::Rate,
                shown_limit: limit,
                b: b * (2.0 * z / w),
                c: cr,
                d: d * gain,
                inner: position.map(|k| (k, gain)),
                limit: limit * s.to_control,
            });
        }
    }
    Ok(out)
}

impl Feedback {
    /// Adds the loop's terms to the Roger-form system `out` of the closed model at `f` (b_r the
    /// model's reference length): per surface, the command rows k G (rows of y) into its
    /// actuator's row, or times q B0 (an ideal actuator) into every row.
    pub fn apply(&self, f: &FlightPoint, b_r: f64, out: &mut SecondOrder) {
        let rows: Vec<_> = self.sensors.iter().map(|o| o.at(f, b_r)).collect();
        let q = 0.5 * f.density * f.speed * f.speed;
        for t in &self.rows {
            // Rows scaled by `col` (one entry per coordinate row of the system).
            let col: DVector<f64> = match t.row {
                Some(p) => {
                    let mut e = DVector::zeros(out.n());
                    e[p] = 1.0;
                    e
                }
                None => &t.b0 * q,
            };
            for &(z, g) in &t.controller {
                out.c.column_mut(z).axpy(g, &col, 1.0);
            }
            let terms: Vec<(f64, &super::OutputRows)> = rows
                .iter()
                .zip(t.weights.iter())
                .map(|(r, w)| (*w, r))
                .filter(|(w, _)| *w != 0.0)
                .collect();
            if terms.is_empty() {
                continue;
            }
            let c = combine_rows(&terms, out.n(), out.lags.len(), out.gust_lags.len());
            out.m.ger(1.0, &col, &c.acceleration, 1.0);
            out.c.ger(1.0, &col, &c.velocity, 1.0);
            out.k.ger(1.0, &col, &c.displacement, 1.0);
            for (l, row) in out.lags.iter_mut().zip(&c.lags) {
                l.gain.ger(-1.0, &col, row, 1.0);
            }
            out.gust.axpy(-c.gust, &col, 1.0);
            for (l, g) in out.gust_lags.iter_mut().zip(&c.gust_lags) {
                l.gain.axpy(-g, &col, 1.0);
            }
        }
    }
}

/// sum_k w_k rows_k, with absent lag rows as zeros.
fn combine_rows(
    terms: &[(f64, &super::OutputRows)],
    n: usize,
    lags: usize,
    gust_lags: usize,
) -> super::OutputRows {
    let mut c = super::OutputRows {
        displacement: DVector::zeros(n),
        velocity: DVector::zeros(n),
        acceleration: DVector::zeros(n),
        lags: vec![DVector::zeros(n); lags],
        gust: 0.0,
        gust_lags: vec![0.0; gust_lags],
    };
    for (w, r) in terms {
        c.displacement.axpy(*w, &r.displacement, 1.0);
        c.velocity.axpy(*w, &r.velocity, 1.0);
        c.acceleration.axpy(*w, &r.acceleration, 1.0);
        for (c, l) in c.lags.iter_mut().zip(&r.lags) {
            c.axpy(*w, l, 1.0);
        }
        c.gust += w * r.gust;
        for (c, g) in c.gust_lags.iter_mut().zip(&r.gust_lags) {
            *c += w * g;
        }
    }
    c
}

/// The (n, n) Pade approximant of a pure delay e^{-s tau} as a state-space filter
/// x_p' = A_p x_p + b_p y, y_d = c_p . x_p + d_p y (n = `order` states, tau [s] > 0):
///
/// ```text
/// H(s) = P(s tau) / Q(s tau),   Q(p) = sum_k c_k p^k,   P(p) = Q(-p),
/// c_k = (2n - k)! n! / ((2n)! k! (n - k)!)
/// ```
///
/// H(0) = 1 and |H(i omega)| = 1 (P(i x) is the conjugate of Q(i x)): an all-pass whose phase
/// is -omega tau + O((omega tau)^(2n+1)). The realization is the controllable canonical form
/// in q = p / r with r = c_n^(-1/n), the geometric mean of the poles' magnitudes in p: the
/// polynomial in q is monic with coefficients of order one (from 1 to 12 for n = 6, where the
/// plain companion form in p has them up to 6.7e5). A_p = (r / tau) A_q, b_p = (r / tau) e_n,
/// c_p the numerator's part past the feedthrough d_p = (-1)^n.
pub fn pade_delay(tau: f64, order: usize) -> (DMatrix<f64>, DVector<f64>, DVector<f64>, f64) {
    let n = order;
    let fact = |k: usize| (1..=k).map(|x| x as f64).product::<f64>();
    let ck: Vec<f64> = (0..=n)
        .map(|k| fact(2 * n - k) * fact(n) / (fact(2 * n) * fact(k) * fact(n - k)))
        .collect();
    let r = ck[n].powf(-1.0 / n as f64);
    // Monic in q: a_k = c_k r^k / (c_n r^n), the last factor 1 up to rounding.
    let lead = ck[n] * r.powi(n as i32);
    let a: Vec<f64> = (0..n).map(|k| ck[k] * r.powi(k as i32) / lead).collect();
    let sign = if n.is_multiple_of(2) { 1.0 } else { -1.0 };
    let scale = r / tau;
    let mut am = DMatrix::zeros(n, n);
    for i in 0..n - 1 {
        am[(i, i + 1)] = scale;
    }
    for k in 0..n {
        am[(n - 1, k)] = -scale * a[k];
    }
    let mut b = DVector::zeros(n);
    b[n - 1] = scale;
    // P~(q) - d Q~(q) = sum_k a_k ((-1)^k - (-1)^n) q^k: 2 (-1)^k a_k where k and n differ in
    // parity, zero where they agree.
    let c = DVector::from_fn(n, |k, _| {
        let s = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        a[k] * (s - sign)
    });
    (am, b, c, sign)
}

/// A law that reads its sensors through [`pade_delay`] filters, one per sensor, as one
/// state-space law: with the filters (A_p, B_p, C_p, d I) in front of the law (A, B, C, D)
/// (no states for a gain law, D = G), the composed law has the states [x_c; x_p] and
///
/// ```text
/// A' = [A, B C_p; 0, A_p],  B' = [d B; B_p],  C' = [C, D C_p],  D' = d D
/// ```
///
/// Returns (D', the composed controller).
pub fn delay_law(
    gain: &DMatrix<f64>,
    controller: Option<&Controller>,
    tau: f64,
    order: usize,
) -> (DMatrix<f64>, Controller) {
    let (ap, bp, cp, d) = pade_delay(tau, order);
    let (nu, ns) = gain.shape();
    let nc = controller.map_or(0, |c| c.a.nrows());
    let np = ns * order;
    let nt = nc + np;
    // C_p: sensors x filter states.
    let mut cpm = DMatrix::zeros(ns, np);
    let mut a = DMatrix::zeros(nt, nt);
    let mut b = DMatrix::zeros(nt, ns);
    for k in 0..ns {
        let o = nc + k * order;
        a.view_mut((o, o), (order, order)).copy_from(&ap);
        b.view_mut((o, k), (order, 1)).copy_from(&bp);
        cpm.view_mut((k, o - nc), (1, order))
            .copy_from(&cp.transpose());
    }
    let mut c = DMatrix::zeros(nu, nt);
    c.view_mut((0, nc), (nu, np)).copy_from(&(gain * &cpm));
    if let Some(ctl) = controller {
        a.view_mut((0, 0), (nc, nc)).copy_from(&ctl.a);
        a.view_mut((0, nc), (nc, np)).copy_from(&(&ctl.b * &cpm));
        b.view_mut((0, 0), (nc, ns)).copy_from(&(&ctl.b * d));
        c.view_mut((0, 0), (nu, nc)).copy_from(&ctl.c);
    }
    let inertia = DVector::from_fn(nt, |j, _| match controller {
        Some(ctl) if j < nc => ctl.inertia[j],
        _ => tau * tau,
    });
    (gain * d, Controller { a, b, c, inertia })
}

/// A law whose surfaces `first_order` (index, T [s] > 0) have first-order actuators
/// T delta' + delta = u_i, as one state-space law on ideal surfaces. Each such delta becomes a
/// controller state x_a (surface units), appended in order after the law's states:
///
/// ```text
/// x_a' = (u_i - x_a) / T = -(C_i x_c + D_i y + x_a) / T,    surface i's command: delta = x_a
/// ```
///
/// that is, in the law's convention u = -(C' x + D' y): row i of C' is -1 at x_a and row i of
/// D' is zero. Returns (D', the composed controller, each surface's state or None).
pub fn first_order_law(
    gain: &DMatrix<f64>,
    controller: Option<&Controller>,
    first_order: &[(usize, f64)],
) -> (DMatrix<f64>, Controller, Vec<Option<usize>>) {
    let (nu, ns) = gain.shape();
    let nc = controller.map_or(0, |c| c.a.nrows());
    let nt = nc + first_order.len();
    let mut a = DMatrix::zeros(nt, nt);
    let mut b = DMatrix::zeros(nt, ns);
    let mut c = DMatrix::zeros(nu, nt);
    if let Some(ctl) = controller {
        a.view_mut((0, 0), (nc, nc)).copy_from(&ctl.a);
        b.view_mut((0, 0), (nc, ns)).copy_from(&ctl.b);
        c.view_mut((0, 0), (nu, nc)).copy_from(&ctl.c);
    }
    let mut d = gain.clone();
    let mut states = vec![None; nu];
    let mut inertia = DVector::from_element(nt, 1.0);
    if let Some(ctl) = controller {
        inertia.rows_mut(0, nc).copy_from(&ctl.inertia);
    }
    for (j, &(i, t)) in first_order.iter().enumerate() {
        let s = nc + j;
        for l in 0..nc {
            a[(s, l)] = -c[(i, l)] / t;
        }
        a[(s, s)] = -1.0 / t;
        inertia[s] = t * t;
        for k in 0..ns {
            b[(s, k)] = -gain[(i, k)] / t;
        }
        states[i] = Some(s);
    }
    for &(i, _) in first_order {
        c.row_mut(i).fill(0.0);
        d.row_mut(i).fill(0.0);
    }
    for (i, s) in states.iter().enumerate() {
        if let Some(s) = s {
            c[(i, *s)] = -1.0;
        }
    }
    (d, Controller { a, b, c, inertia }, states)
}
