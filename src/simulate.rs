//! A perturbed flight of any model (the paper aircraft or a model file): its assembled system
//! integrated in time (lag and gust states with the rest), every output as a channel, amplitude
//! limits by name, growth detection, streamed in chunks to observers.
//!
//! Lag and gust states start at zero: the aircraft at rest in the air before the disturbance.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::cancel::Cancel;
use crate::detect::{DetectionReport, Monitor};
use crate::error::{Error, NumericError};
use crate::inputs::GustField;
use crate::integrate::{self, Flow, Grid, WorkStats};
use crate::model::SpeedSpec;
use crate::model::assembly::{LimitKind, LinearSystem};
use crate::model::matrices::MatrixModel;
use crate::model::{Aeroelastic, FlightPoint};
use crate::observe::{Noisy, Observer, Rms, Tee};
use crate::scenario::Scenario;
use crate::units::Units;

/// Why the run ended.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum StopReason {
    Completed,
    AmplitudeLimit {
        t_s: f64,
        channel: String,
        value: f64,
        limit: f64,
    },
    GrowthConfirmed {
        t_s: f64,
    },
}

/// Peak |value| of a channel.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Peak {
    pub channel: String,
    pub unit: String,
    pub max_abs: f64,
    pub t_s: f64,
    pub final_value: f64,
}

/// The run's settings as resolved.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RunSettings {
    pub method: String,
    pub rtol: f64,
    pub atol: f64,
    pub output_rate_hz: f64,
    pub duration_s: f64,
    pub speed: f64,
    /// V / V_DC (paper aircraft) or V / the model file's reference speed, if it has one.
    pub speed_ratio: Option<f64>,
    pub density: f64,
    pub units: Units,
}

impl RunSettings {
    /// The settings of a run of `sim` at speed V [ft/s | m/s] and density rho.
    pub fn new(
        sim: &crate::scenario::Simulation,
        speed: f64,
        speed_ratio: Option<f64>,
        density: f64,
        units: Units,
    ) -> Self {
        RunSettings {
            method: sim.method.name().into(),
            rtol: sim.rtol,
            atol: sim.atol,
            output_rate_hz: sim.output_rate_hz,
            duration_s: sim.duration_s,
            speed,
            speed_ratio,
            density,
            units,
        }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SimReport {
    pub scenario: String,
    /// What speed ratios are to: `V_DC` for the paper aircraft, else `V_ref`.
    #[serde(skip)]
    pub reference_symbol: &'static str,
    pub settings: RunSettings,
    pub samples: usize,
    pub t_end_s: f64,
    pub stop: StopReason,
    pub peaks: Vec<Peak>,
    pub detection: DetectionReport,
    /// Per surface with a position limit that its command passed: when first, and how often.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub saturation: Vec<SaturationSummary>,
    pub work: WorkStats,
    /// Modal or dense stepping of the `exact` method (absent for the other methods).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stepping: Option<integrate::Stepping>,
}

/// A surface's command past its position limit, or the rate its actuator asks for past its rate
/// limit, during a run.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SaturationSummary {
    pub surface: String,
    /// A position limit (on the command) or a rate limit (on the actuator's motion).
    pub limit_kind: LimitKind,
    /// [the surface's unit; per second for a rate]
    pub limit: f64,
    /// When the command (or the rate asked for) first passed it [s].
    pub first_t_s: f64,
    /// Share of the samples past it [%].
    pub percent_of_samples: f64,
}

impl SaturationSummary {
    /// What passed which limit, in words ("the canard command passed its position limit
    /// (+-2)").
    pub fn what(&self) -> String {
        let (name, limit) = (&self.surface, self.limit);
        match self.limit_kind {
            LimitKind::Position => {
                format!("the {name} command passed its position limit (+-{limit})")
            }
            LimitKind::Rate => {
                format!("the {name} actuator asked for more than its rate limit (+-{limit} per s)")
            }
        }
    }
}

/// One output channel: y = c . x + d w_g.
#[derive(Debug, Clone)]
pub struct Channel {
    pub name: String,
    pub unit: String,
    /// CSV column (`name_unit`).
    pub column: String,
    c: DVector<f64>,
    d: f64,
}

impl Channel {
    /// The row of y = c . x + d w_g over the run's states, and d.
    pub fn row(&self) -> (&DVector<f64>, f64) {
        (&self.c, self.d)
    }

    /// Whether the gust velocity reaches this channel directly (d != 0: an acceleration or an
    /// aerodynamic load).
    pub fn feeds_gust(&self) -> bool {
        self.d != 0.0
    }

    /// Whether this channel is a constant multiple of `other` (parallel rows [c, d], to 1e-12).
    pub fn parallel_to(&self, other: &Channel) -> bool {
        let dot = self.c.dot(&other.c) + self.d * other.d;
        let na = (self.c.norm_squared() + self.d * self.d).sqrt();
        let nb = (other.c.norm_squared() + other.d * other.d).sqrt();
        na > 0.0 && nb > 0.0 && (dot.abs() / (na * nb) - 1.0).abs() <= 1e-12
    }
}

/// A scenario's model at its flight condition, ready to integrate.
pub struct Prepared {
    pub model: Arc<MatrixModel>,
    pub speed: f64,
    pub density: f64,
    pub sys: LinearSystem,
    /// DOFs and their rates (unless the model says `coordinate_channels = false`), the
    /// model's outputs, then the gust.
    pub channels: Vec<Channel>,
    /// Rows of the growth monitor: the independent ones of the coordinates and rates with the
    /// neutral rigid-body subspace projected out.
    monitor: DMatrix<f64>,
    monitor_order: usize,
    pub x0: DVector<f64>,
}

impl Prepared {
    /// The growth monitor's rows (coordinates and rates with the neutral rigid-body part
    /// projected out) and the number of roots they can show.
    pub fn monitor(&self) -> (&DMatrix<f64>, usize) {
        (&self.monitor, self.monitor_order)
    }

    /// The index in [`Self::channels`] of the first of the model's outputs (after the
    /// coordinates and rates, where the model shows them).
    pub fn first_output(&self) -> usize {
        if self.model.coordinate_channels {
            2 * self.model.dofs.len()
        } else {
            0
        }
    }

    /// Whether channel `i` reads only rigid-body displacements (the paper aircraft's plunge):
    /// neutral coordinates that wander as a random walk under turbulence.
    pub fn reads_only_rigid_displacement(&self, i: usize) -> bool {
        let ch = &self.channels[i];
        let n = self.model.dofs.len();
        let rigid = |j: usize| j < n && self.model.rigid[j];
        ch.d == 0.0
            && ch.c.iter().any(|v| *v != 0.0)
            && ch.c.iter().enumerate().all(|(j, v)| *v == 0.0 || rigid(j))
    }

    /// Indices in [`Self::channels`] of the channels called `names` (surrounding spaces
    /// ignored), each by its name or its CSV column, in the order given: the columns of a CSV
    /// of selected channels ([`crate::observe::CsvWriter`]). An unknown name is an error of the
    /// parameter `channels` listing every name.
    pub fn channels_named(&self, names: &[String]) -> Result<Vec<usize>, Error> {
        let known: Vec<&str> = self.channels.iter().map(|c| c.name.as_str()).collect();
        names
            .iter()
            .map(|n| {
                let n = n.trim();
                let by_column = || self.channels.iter().position(|c| c.column == n);
                known
                    .iter()
                    .position(|c| *c == n)
                    .or_else(by_column)
                    .ok_or_else(|| unknown_channel(&known, n))
            })
            .collect()
    }

    /// The CSV columns of the channels at `select` (None: every channel): (index, column name),
    /// for [`crate::observe::CsvWriter`].
    pub fn csv_columns(&self, select: Option<&[usize]>) -> Vec<(usize, String)> {
        let column = |i: usize| (i, self.channels[i].column.clone());
        match select {
            Some(s) => s.iter().map(|&i| column(i)).collect(),
            None => (0..self.channels.len()).map(column).collect(),
        }
    }
}

/// The non-zeros (state index, coefficient) of an output row.
type SparseRow = Vec<(usize, f64)>;

/// The speed of a flight condition of a model [ft/s | m/s].
pub fn speed_of(model: &MatrixModel, spec: SpeedSpec) -> f64 {
    match spec {
        SpeedSpec::Speed(v) => v,
        SpeedSpec::Ratio(r) => r * model.reference_speed.unwrap_or(f64::NAN),
    }
}

/// The scenario's model and its flight speed [ft/s | m/s].
pub fn matrix_model_of(sc: &Scenario) -> (Arc<MatrixModel>, f64) {
    let model = sc.model();
    let speed = speed_of(&model, sc.flight.speed);
    (model, speed)
}

/// The error for a channel name not among `known` (the parameter `channels`).
pub(crate) fn unknown_channel(known: &[&str], name: &str) -> Error {
    Error::InvalidParameter {
        parameter: "channels",
        expected: format!("channel names among {}", known.join(", ")),
        found: format!("`{name}`"),
    }
}

/// Refuses a flight condition where the aircraft is unstable (`analysis::general::growing_root`:
/// the neutral rigid-body roots excluded). `what` (PSD loads, Monte Carlo statistics, tuned-gust
/// peaks) assumes a response that settles; a growing one has no stationary RMS and no worst
/// peak, only the length of the run.
pub fn require_stable(sc: &Scenario, model: &MatrixModel, v: f64, what: &str) -> Result<(), Error> {
    match crate::analysis::general::growing_root(model, sc.flight.density, v)? {
        Some((s, oscillates)) => Err(Error::Unstable {
            file: sc.source.clone(),
            what: what.to_string(),
            speed: v,
            speed_unit: sc.units.speed(),
            kind: if oscillates { "flutter" } else { "divergence" },
            root: (s.re, s.im.abs()),
        }),
        None => Ok(()),
    }
}

/// The scenario's model at its flight condition, assembled, with its channels and the growth
/// monitor's rows.
pub fn prepare(sc: &Scenario) -> Result<Prepared, Error> {
    let model = sc.plant.model.clone();
    let speed = speed_of(&model, sc.flight.speed);
    let density = sc.flight.density;
    let flight = FlightPoint { speed, density };
    let so = model.second_order(&flight);
    let mut sys = LinearSystem::assemble(&so)?;
    if let Some((lp, open)) = &sc.plant.control {
        sys.saturations = crate::model::control::saturations(lp, open, &model, &so, &sys, &flight)?;
    }
    let n = model.n();
    let total = sys.states();
    let mut channels = Vec::new();
    let unit_row = |i: usize| {
        let mut c = DVector::zeros(total);
        c[i] = 1.0;
        c
    };
    if model.coordinate_channels {
        for (i, d) in model.dofs.iter().enumerate() {
            channels.push(Channel {
                name: d.clone(),
                unit: String::new(),
                column: d.clone(),
                c: unit_row(i),
                d: 0.0,
            });
        }
        for (i, d) in model.dofs.iter().enumerate() {
            let name = format!("{d}_rate");
            channels.push(Channel {
                column: format!("{name}_1_s"),
                name,
                unit: "1/s".into(),
                c: unit_row(n + i),
                d: 0.0,
            });
        }
    }
    for (o, rows) in model.outputs.iter().zip(model.output_rows(&flight)) {
        let (c, d) = sys.output_row(&rows);
        channels.push(Channel {
            name: o.name.clone(),
            unit: o.unit.clone(),
            column: o.column(),
            c,
            d,
        });
    }
    channels.push(Channel {
        name: "gust".into(),
        unit: model.units.speed().into(),
        column: format!("gust_{}", model.units.speed_tag()),
        c: DVector::zeros(total),
        d: 1.0,
    });
    let (monitor, monitor_order) = monitor_rows(&sys)?;
    let mut x0 = DVector::zeros(total);
    for (i, v) in sc.plant.initial.iter().enumerate() {
        x0[i] = *v;
    }
    Ok(Prepared {
        model,
        speed,
        density,
        sys,
        channels,
        monitor,
        monitor_order,
        x0,
    })
}

/// Monitor rows: the coordinates and rates of (I - P0) x, P0 the spectral projector onto the
/// neutral roots at s = 0 (rigid-body altitude, heading, steady climb): those are constant or
/// ramp in a free flight and are not growth. P0 = V0 (W0^T V0)^-1 W0^T with V0, W0 the null
/// spaces of A^r and (A^T)^r, r the number of zero roots. Returns the rows and the number of
/// roots the monitored signals can show (the ERA order).
fn monitor_rows(sys: &LinearSystem) -> Result<(DMatrix<f64>, usize), NumericError> {
    let n = sys.n;
    let nm = sys.n_motion;
    let total = sys.states();
    let a = sys.motion();
    let ev = crate::analysis::general::eigenvalues(sys)?;
    let scale = ev
        .iter()
        .map(|e| e.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let r = ev
        .iter()
        .filter(|e| e.norm() <= crate::analysis::general::ZERO_TOL * scale)
        .count();
    let mut proj = DMatrix::<f64>::identity(nm, nm);
    if r > 0 {
        let mut ar = a.clone();
        for _ in 1..r {
            ar = &ar * &a;
        }
        let null = |m: DMatrix<f64>| -> Option<DMatrix<f64>> {
            let svd = m.svd(false, true);
            let vt = svd.v_t?;
            let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
            idx.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
            Some(DMatrix::from_fn(vt.ncols(), r, |row, k| vt[(idx[k], row)]))
        };
        let bad = || NumericError::Eigen {
            speed: sys.speed,
            detail: "rigid-body subspace of the monitor".into(),
        };
        let v0 = null(ar.clone()).ok_or_else(bad)?;
        let w0 = null(ar.transpose()).ok_or_else(bad)?;
        let g = (w0.transpose() * &v0).try_inverse().ok_or_else(bad)?;
        proj -= &v0 * g * w0.transpose();
    }
    // Coordinates and rates only (lag states are not measured).
    let mut rows = DMatrix::zeros(2 * n, total);
    for i in 0..2 * n {
        for j in 0..nm {
            rows[(i, j)] = proj[(i, j)];
        }
    }
    if rows.iter().any(|x| !x.is_finite()) {
        return Err(NumericError::NonFinite {
            what: "growth monitor projection".into(),
            t_s: 0.0,
        });
    }
    if r > 0 {
        rows = independent_rows(&rows);
    }
    Ok((rows, nm - r))
}

/// Relative residual below which a projected row adds no new signal.
const DEPENDENT_ROW: f64 = 1e-8;

/// The rows of `m` (in their order) that pivoted Gram-Schmidt on the unit-scaled rows keeps:
/// projecting out the r neutral roots leaves 2n coordinate and rate rows of rank 2n - r (four
/// of six for the paper aircraft), and the dependent ones only enlarge the monitor's Hankel
/// matrix without adding a root.
fn independent_rows(m: &DMatrix<f64>) -> DMatrix<f64> {
    let unit: Vec<DVector<f64>> = m
        .row_iter()
        .map(|r| {
            let v = r.transpose();
            let n = v.norm();
            if n > 0.0 { v / n } else { v }
        })
        .collect();
    let mut resid = unit.clone();
    let mut keep = Vec::new();
    loop {
        let best = (0..resid.len())
            .filter(|i| !keep.contains(i))
            .map(|i| (i, resid[i].norm()))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        let Some((b, norm)) = best.filter(|&(_, n)| n > DEPENDENT_ROW) else {
            break;
        };
        keep.push(b);
        let q = &resid[b] / norm;
        for v in resid.iter_mut() {
            let d = q.dot(v);
            *v -= &q * d;
        }
    }
    keep.sort_unstable();
    DMatrix::from_fn(keep.len(), m.ncols(), |i, j| m[(keep[i], j)])
}

/// The channel and monitor rows in the run's coordinates, the per-chunk products and
/// everything [`run`] accumulates per sample. Outputs are GEMMs over a chunk of states: Y = C X
/// (C T in modal coordinates z, x = T z) and the monitor's Z = M X, allocated once.
struct Outputs<'o, 'b> {
    sc: &'o Scenario,
    p: &'o Prepared,
    observers: Tee<'o, 'b>,
    progress: &'o mut dyn FnMut(f64),
    /// Limits by channel index, in `simulation.limit` order: |c . x| > limit stops the run.
    limits: &'o [(usize, f64)],
    gust_spans: Vec<(f64, f64)>,
    /// C (channels x states) with the monitor rows M below it unless they are C's first rows
    /// (no rigid-body projection), in run coordinates once `coordinates` ran: one product
    /// [C; M] X per chunk gives the values and the monitored signals.
    c: DMatrix<f64>,
    d: Vec<f64>,
    /// The first row of the monitored signals in Y (0 or the channel count).
    monitor_row: usize,
    /// T where the states are modal (x = T z), for observers of the state.
    t: Option<DMatrix<f64>>,
    wants_state: bool,
    y: DMatrix<f64>,
    x: DVector<f64>,
    monitor: Monitor,
    peaks: Vec<(f64, f64)>,
    /// A saturating run's per-channel amplitude over the last window (a limit cycle's).
    recent: Option<Recent>,
    /// Per channel, the chunk's largest |value| (scratch).
    scratch: Vec<f64>,
    /// Per position limit: (surface, its limit in its unit, samples past it, the first).
    saturated: Vec<(String, LimitKind, f64, usize, Option<f64>)>,
    last: Vec<f64>,
    t_chunk: Vec<f64>,
    v_chunk: Vec<f64>,
    count: usize,
    t_end: f64,
    stop: StopReason,
    failure: Option<Error>,
    events: Vec<(f64, bool, String)>,
    /// (t, channel index, c . x, limit) of the first sample past a limit.
    hit: Option<(f64, usize, f64, f64)>,
}

impl Outputs<'_, '_> {
    fn flush(&mut self) -> Result<(), Error> {
        let nch = self.d.len();
        self.observers.chunk(&self.t_chunk, &self.v_chunk, nch)?;
        for (t, warn, msg) in self.events.drain(..) {
            self.observers.event(t, warn, &msg)?;
        }
        self.t_chunk.clear();
        self.v_chunk.clear();
        Ok(())
    }

    /// The peaks (the first sample of each channel's largest |value|) over the rows of
    /// `v_chunk` from `start`, at times `t_s`, given `top`, each channel's largest |value| over
    /// them: a search for its first sample only in the channels whose peak it raised.
    fn peaks(&mut self, start: usize, t_s: &[f64], top: &[f64]) {
        let nch = self.d.len();
        let rows = &self.v_chunk[start..];
        for (i, (p, &m)) in self.peaks.iter_mut().zip(top).enumerate() {
            if m > p.0
                && let Some(j) = rows.chunks_exact(nch).position(|r| r[i].abs() == m)
            {
                *p = (m, t_s[j]);
            }
        }
        if let Some(recent) = &mut self.recent {
            for row in rows.chunks_exact(nch) {
                recent.push(row);
            }
        }
    }

    /// Samples 0..len of the chunk whose Y = C X (and Z = M X) are computed, in bulk: the
    /// channel values v = y + d w_g (+ 0.0: no negative zeros in the output) go straight into
    /// the row-major `v_chunk` (column j of Y is row j), peaks are a pass over them. Stops (a
    /// limit on c . x, a non-finite value, confirmed growth, a failing observer) end the chunk
    /// at the same sample as one sample at a time would.
    fn samples(&mut self, len: usize, c: &integrate::StateChunk<'_>) -> Flow {
        let start = self.v_chunk.len();
        let end = self.first_past_limit(len, c);
        let end = self.write_values(start, end, c);
        let flow = if end < len {
            Flow::Stop
        } else {
            Flow::Continue
        };
        let (end, flow) = self.each_sample(end, flow, c);
        self.keep(start, end, flow, c)
    }

    /// The chunk's samples before the first past a limit (all of them if none is): per limit,
    /// the first sample past it (a strided pass along its row of Y); the run stops at the
    /// earliest, naming the first limit in order that it passes.
    fn first_past_limit(&mut self, len: usize, c: &integrate::StateChunk<'_>) -> usize {
        let ld = self.y.nrows();
        let ys = self.y.as_slice();
        let first = self
            .limits
            .iter()
            .filter_map(|&(i, lim)| {
                let j = (0..len).find(|&j| ys[j * ld + i].abs() > lim)?;
                Some((j, i, ys[j * ld + i], lim))
            })
            .min_by_key(|&(j, ..)| j);
        match first {
            Some((j, i, v, lim)) => {
                self.hit = Some((c.t_s[j], i, v, lim));
                j
            }
            None => len,
        }
    }

    /// Appends the values of samples 0..end to `v_chunk` from `start`, each channel's largest
    /// |value| into `scratch`; returns the samples before the first non-finite one.
    fn write_values(&mut self, start: usize, end: usize, c: &integrate::StateChunk<'_>) -> usize {
        let nch = self.d.len();
        // Column j of Y is row j of the row-major chunk: a copy, then d w_g per value.
        let ys = self.y.as_slice();
        if self.y.nrows() == nch {
            self.v_chunk.extend_from_slice(&ys[..end * nch]);
        } else {
            for col in ys.chunks_exact(self.y.nrows()).take(end) {
                self.v_chunk.extend_from_slice(&col[..nch]);
            }
        }
        let top = &mut self.scratch;
        top.iter_mut().for_each(|m| *m = 0.0);
        for (out, &w) in self.v_chunk[start..].chunks_exact_mut(nch).zip(c.w_g) {
            for ((o, d), m) in out.iter_mut().zip(&self.d).zip(top.iter_mut()) {
                *o = *o + d * w + 0.0;
                let a = o.abs();
                *m = if a > *m { a } else { *m };
            }
        }
        // The sum is finite when every value is (|v| stays below the 1e150 guard): one
        // vectorised pass instead of a branch per value.
        if !crate::linalg::lane_sum(&self.v_chunk[start..], |v| v).is_finite()
            && let Some(bad) = self.v_chunk[start..].iter().position(|v| !v.is_finite())
        {
            let (j, i) = (bad / nch, bad % nch);
            self.failure = Some(
                NumericError::NonFinite {
                    what: format!("output `{}`", self.p.channels[i].name),
                    t_s: c.t_s[j],
                }
                .into(),
            );
            return j;
        }
        end
    }

    /// What each sample 0..end feeds in turn: the state observers, the saturation counts and
    /// the growth monitor. Returns the samples kept and the flow (a failing observer or
    /// confirmed growth with `stop_on_growth` ends the chunk there).
    // `end` is set on the way out of the loop (a `break` follows), not to change its range.
    #[allow(clippy::mut_range_bound)]
    fn each_sample(
        &mut self,
        mut end: usize,
        mut flow: Flow,
        c: &integrate::StateChunk<'_>,
    ) -> (usize, Flow) {
        let (ld, at) = (self.y.nrows(), self.monitor_row);
        let rows = self.p.monitor.nrows();
        for j in 0..end {
            let t = c.t_s[j];
            if self.wants_state {
                match &self.t {
                    Some(tm) => self.x.gemv(1.0, tm, &c.states.column(j), 0.0),
                    None => self.x.copy_from(&c.states.column(j)),
                }
                if let Err(e) = self.observers.state(t, &self.x) {
                    self.failure = Some(e);
                    return (j, Flow::Stop);
                }
            }
            if !self.saturated.is_empty() {
                let x = c.states.column(j);
                let sats = &self.p.sys.saturations;
                let e = crate::model::assembly::excesses(sats, x.as_slice(), c.w_g[j]);
                for (e, (_, _, _, n, first)) in e.iter().zip(&mut self.saturated) {
                    if *e != 0.0 {
                        *n += 1;
                        first.get_or_insert(t);
                    }
                }
            }
            let forced = self
                .gust_spans
                .iter()
                .any(|&(a, b)| t >= a && t <= b + 0.05);
            let z = &self.y.as_slice()[j * ld + at..j * ld + at + rows];
            if let Some(rep) = self.monitor.push(t, z, forced) {
                self.events.push((t, true, format!("growth confirmed: {} (sigma = {:+.3} 1/s, omega = {:.2} rad/s, onset t = {:.3} s)", rep.verdict.name(), rep.growth_rate, rep.frequency, rep.onset_time.unwrap_or(t))));
                if self.sc.detection.stop_on_growth {
                    self.stop = StopReason::GrowthConfirmed { t_s: t };
                    (end, flow) = (j + 1, Flow::Stop);
                    break;
                }
            }
        }
        (end, flow)
    }

    /// Keeps samples 0..end of the chunk written from `start`: their peaks, the last values,
    /// their times; flushes to the observers every 1,024 samples and at a stop.
    fn keep(
        &mut self,
        start: usize,
        end: usize,
        flow: Flow,
        c: &integrate::StateChunk<'_>,
    ) -> Flow {
        let nch = self.d.len();
        if start + end * nch < self.v_chunk.len() {
            // Stopped inside the chunk: the maxima of the samples kept.
            self.v_chunk.truncate(start + end * nch);
            self.scratch.iter_mut().for_each(|m| *m = 0.0);
            for row in self.v_chunk[start..].chunks_exact(nch) {
                for (m, v) in self.scratch.iter_mut().zip(row) {
                    *m = m.max(v.abs());
                }
            }
        }
        let top = std::mem::take(&mut self.scratch);
        self.peaks(start, &c.t_s[..end], &top);
        self.scratch = top;
        if end > 0 {
            self.last
                .copy_from_slice(&self.v_chunk[start + (end - 1) * nch..]);
            self.t_end = c.t_s[end - 1];
        }
        self.t_chunk.extend_from_slice(&c.t_s[..end]);
        self.count += end;
        if end > 0 && (self.t_chunk.len() >= 1024 || flow == Flow::Stop) {
            if let Err(e) = self.flush() {
                self.failure = Some(e);
                return Flow::Stop;
            }
            (self.progress)(self.t_end / self.sc.simulation.duration_s);
        }
        flow
    }
}

impl integrate::ChunkSink for Outputs<'_, '_> {
    fn coordinates(&mut self, t: Option<&DMatrix<f64>>) {
        if let Some(t) = t {
            self.c = &self.c * t;
            self.t = Some(t.clone());
        }
    }

    fn chunk(&mut self, c: &integrate::StateChunk<'_>) -> Flow {
        let len = c.t_s.len();
        if self.y.ncols() < len {
            // Only the first chunk can be wider than the scratch (sized for CHUNK_COLUMNS).
            self.y = DMatrix::zeros(self.c.nrows(), len);
        }
        self.y
            .columns_mut(0, len)
            .gemm(1.0, &self.c, &c.states, 0.0);
        self.samples(len, c)
    }

    fn stops_early(&self) -> bool {
        self.sc.detection.stop_on_growth
    }
}

/// Runs the scenario's simulation, feeding every observer (the run as computed, no sensor
/// noise): [`prepare`] then [`run_prepared`].
pub fn run(
    sc: &Scenario,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
) -> Result<SimReport, Error> {
    run_prepared(sc, &prepare(sc)?, observers, progress)
}

/// Amplitude limits as (channel index, the non-zeros of its row, bound): a limit usually reads
/// one or two states.
type Limits = Vec<(usize, SparseRow, f64)>;

/// The scenario's amplitude limits on the prepared outputs, in `simulation.limit` order.
fn amplitude_limits(sc: &Scenario, p: &Prepared) -> Limits {
    sc.simulation
        .limits
        .iter()
        .filter_map(|(name, lim)| {
            let i = p.channels.iter().position(|c| &c.name == name)?;
            let nz = p.channels[i]
                .c
                .iter()
                .enumerate()
                .filter(|(_, v)| **v != 0.0);
            Some((i, nz.map(|(j, v)| (j, *v)).collect(), *lim))
        })
        .collect()
}

/// c . x over a limit row's non-zeros.
fn row_value(row: &[(usize, f64)], x: &[f64]) -> f64 {
    row.iter().map(|&(j, v)| v * x[j]).sum::<f64>()
}

impl<'o, 'b> Outputs<'o, 'b> {
    /// The sink of one run: the channel and monitor rows, the monitor, and scratch sized for a
    /// chunk of `width` samples.
    fn new(
        sc: &'o Scenario,
        p: &'o Prepared,
        observers: Tee<'o, 'b>,
        progress: &'o mut dyn FnMut(f64),
        limits: &'o [(usize, f64)],
        dt: f64,
    ) -> Self {
        let nch = p.channels.len();
        let total = p.sys.states();
        let width = integrate::CHUNK_COLUMNS;
        let c = DMatrix::from_fn(nch, total, |i, j| p.channels[i].c[j]);
        let rows = p.monitor.nrows();
        let (c, monitor_row) = if rows <= nch && c.rows(0, rows) == p.monitor {
            (c, 0)
        } else {
            (
                DMatrix::from_fn(nch + rows, total, |i, j| {
                    if i < nch {
                        c[(i, j)]
                    } else {
                        p.monitor[(i - nch, j)]
                    }
                }),
                nch,
            )
        };
        let wants_state = observers.wants_state();
        let nonlinear = !p.sys.saturations.is_empty();
        let mut monitor = Monitor::with_channels(&sc.detection, dt, rows, p.monitor_order);
        monitor.set_nonlinear(nonlinear);
        let window_s = sc
            .detection
            .window_s
            .unwrap_or(crate::detect::DEFAULT_WINDOW_S);
        Outputs {
            sc,
            p,
            observers,
            progress,
            limits,
            gust_spans: sc
                .gusts
                .iter()
                .map(|g| (g.start, g.end_s(p.speed).unwrap_or(f64::INFINITY)))
                .collect(),
            y: DMatrix::zeros(c.nrows(), width),
            c,
            d: p.channels.iter().map(|ch| ch.d).collect(),
            monitor_row,
            t: None,
            wants_state,
            x: DVector::zeros(total),
            monitor,
            peaks: vec![(0.0f64, 0.0f64); nch],
            saturated: p
                .sys
                .saturations
                .iter()
                .map(|s| (s.name.clone(), s.kind, s.shown_limit, 0, None))
                .collect(),
            recent: nonlinear.then(|| Recent::new(nch, ((window_s / dt).round() as usize).max(16))),
            scratch: vec![0.0; nch],
            last: vec![0.0f64; nch],
            t_chunk: Vec::with_capacity(1024),
            v_chunk: Vec::with_capacity(1024 * nch),
            count: 0,
            t_end: 0.0,
            stop: StopReason::Completed,
            failure: None,
            events: Vec::new(),
            hit: None,
        }
    }

    /// Why the run stopped at a limit, if it did: the first sample past one (the sink's),
    /// else the solver's stop at an accepted step past one; a solver stop past no limit is
    /// the 1e150 guard, an error.
    fn limit_stop(
        &mut self,
        limits: &Limits,
        solver_hit: Option<&(f64, DVector<f64>)>,
    ) -> Result<(), Error> {
        let t_end = self.t_end;
        let hit = self.hit.or_else(|| {
            let (t, x) = solver_hit?;
            limits.iter().find_map(|(i, row, lim)| {
                let v = row_value(row, x.as_slice());
                (v.abs() > *lim).then_some((*t, *i, v, *lim))
            })
        });
        match (hit, solver_hit) {
            (Some((t_hit, i, value, lim)), _) => {
                let ch = &self.p.channels[i];
                self.events.push((t_hit, true, format!("amplitude limit: |{}| = {:.4} {} exceeds {lim} at t = {t_hit:.4} s; run stopped, samples to t = {t_end:.4} s kept", ch.name, value.abs(), ch.unit)));
                self.stop = StopReason::AmplitudeLimit {
                    t_s: t_hit,
                    channel: ch.name.clone(),
                    value,
                    limit: lim,
                };
            }
            (None, Some((t_hit, _))) => {
                return Err(NumericError::Integration { t_s: *t_hit, detail: "the state grew past 1e150 (an unstable model without an amplitude limit: set simulation.limit.<output>)".into() }.into());
            }
            (None, None) => {}
        }
        Ok(())
    }

    /// Each position limit the run passed: when first, and the share of samples past it (also
    /// an event for the observers).
    fn saturation(&mut self) -> Vec<SaturationSummary> {
        let mut saturation = Vec::new();
        for (name, kind, limit, n, first) in &self.saturated {
            if let Some(t0) = first {
                let share = 100.0 * *n as f64 / self.count.max(1) as f64;
                let summary = SaturationSummary {
                    surface: name.clone(),
                    limit_kind: *kind,
                    limit: *limit,
                    first_t_s: *t0,
                    percent_of_samples: share,
                };
                let what = summary.what();
                self.events.push((*t0, true, format!("saturation: {what} at t = {t0:.4} s; past it in {share:.1} % of the samples")));
                saturation.push(summary);
            }
        }
        saturation
    }

    /// The monitor's verdict, with a limit cycle's amplitude per channel.
    fn detection(&self) -> DetectionReport {
        let mut detection = self.monitor.report();
        if detection.verdict == crate::detect::Verdict::LimitCycle
            && let Some(recent) = &self.recent
        {
            detection.amplitudes = self
                .p
                .channels
                .iter()
                .zip(recent.max_abs())
                .filter(|(c, _)| c.name != "gust")
                .map(|(c, a)| (c.name.clone(), a))
                .collect();
        }
        detection
    }

    /// Per channel, its peak and final value.
    fn peak_table(&self) -> Vec<Peak> {
        self.p
            .channels
            .iter()
            .enumerate()
            .map(|(i, c)| Peak {
                channel: c.name.clone(),
                unit: c.unit.clone(),
                max_abs: self.peaks[i].0,
                t_s: self.peaks[i].1,
                final_value: self.last[i],
            })
            .collect()
    }
}

/// Integrates the prepared scenario from `p.x0`, feeding every observer; the report has a
/// peak per channel.
pub fn run_prepared(
    sc: &Scenario,
    p: &Prepared,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
) -> Result<SimReport, Error> {
    let sim = &sc.simulation;
    let dt = 1.0 / sim.output_rate_hz;
    let n_samples = (sim.duration_s * sim.output_rate_hz + 1e-9).floor() as usize;
    let grid = Grid { dt, n: n_samples };
    let mut gusts = GustField::new(&sc.gusts, p.speed, dt);
    let settings = sim.settings();
    // The solver checks the limits at every accepted step; a blow-up past 1e150 in any state
    // ends the run too.
    let limits = amplitude_limits(sc, p);
    let limit = |x: &[f64]| {
        limits
            .iter()
            .any(|(_, row, lim)| row_value(row, x).abs() > *lim)
            || x.iter().any(|v| v.abs() > 1e150)
    };
    // The sink checks every sample's outputs against the limits (it has them as one product
    // per chunk); the adaptive methods and rk4 also stop the solver at the first accepted step
    // past one, `exact` at its guard.
    let sink_limits: Vec<(usize, f64)> = limits.iter().map(|(i, _, lim)| (*i, *lim)).collect();
    let mut out = Outputs::new(sc, p, Tee(observers), progress, &sink_limits, dt);
    let outcome = integrate::run_chunked(
        &p.sys,
        &mut gusts,
        p.x0.clone(),
        grid,
        &settings,
        &limit,
        &mut out,
    )?;
    if let Some(e) = out.failure.take() {
        return Err(e);
    }
    out.limit_stop(&limits, outcome.limit_hit.as_ref())?;
    let saturation = out.saturation();
    out.flush()?;
    (out.progress)(1.0);
    Ok(SimReport {
        scenario: sc.name.clone(),
        reference_symbol: p.model.reference_symbol,
        settings: RunSettings::new(
            sim,
            p.speed,
            p.model.reference_speed.map(|r| p.speed / r),
            p.density,
            p.model.units,
        ),
        samples: out.count,
        t_end_s: out.t_end,
        stop: out.stop.clone(),
        peaks: out.peak_table(),
        detection: out.detection(),
        saturation,
        work: outcome.stats,
        stepping: outcome.stepping,
    })
}

/// Per channel, the largest |value| over the last complete window of `per_window` samples and
/// the samples since: a limit cycle's amplitude.
struct Recent {
    per_window: usize,
    count: usize,
    current: Vec<f64>,
    previous: Vec<f64>,
}

impl Recent {
    fn new(channels: usize, per_window: usize) -> Self {
        Recent {
            per_window,
            count: 0,
            current: vec![0.0; channels],
            previous: vec![0.0; channels],
        }
    }

    fn push(&mut self, row: &[f64]) {
        for (c, v) in self.current.iter_mut().zip(row) {
            *c = c.max(v.abs());
        }
        self.count += 1;
        if self.count == self.per_window {
            std::mem::swap(&mut self.current, &mut self.previous);
            self.current.iter_mut().for_each(|c| *c = 0.0);
            self.count = 0;
        }
    }

    fn max_abs(&self) -> Vec<f64> {
        self.current
            .iter()
            .zip(&self.previous)
            .map(|(a, b)| a.max(*b))
            .collect()
    }
}

/// Like [`run_prepared`], the observers seeing what is measured: with `[measurement] noise`,
/// the response channels with sensor noise ([`Noisy`]), else as computed. A raised `cancel`
/// stops the run at its next output chunk (every 1,024 samples) with [`Error::Cancelled`].
pub fn run_measured(
    sc: &Scenario,
    p: &Prepared,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
    cancel: &Cancel,
) -> Result<SimReport, Error> {
    let mut stop = cancel;
    if sc.measurement.noise > 0.0 {
        let mut rms = Rms::default();
        run_prepared(sc, p, &mut [&mut rms, &mut stop], &mut |_| {})?;
        let mut sigma = rms.scaled(sc.measurement.noise);
        // The input stays clean: only responses are measured (the gust is the last channel).
        if let Some(g) = sigma.last_mut() {
            *g = 0.0;
        }
        let names: Vec<&str> = p.channels.iter().map(|c| c.name.as_str()).collect();
        let mut noisy = Noisy::new(sigma, &names, sc.measurement.seed, observers);
        run_prepared(sc, p, &mut [&mut noisy, &mut stop], progress)
    } else {
        let mut all = Tee(observers);
        run_prepared(sc, p, &mut [&mut all, &mut stop], progress)
    }
}
