//! A perturbed flight: initial state and gusts integrated in time, physical output channels,
//! amplitude limit and growth detection, streamed in chunks to observers.

use serde::Serialize;

use crate::detect::{DetectionReport, Monitor};
use crate::error::{Error, NumericError};
use crate::inputs::GustField;
use crate::integrate::{self, Flow, Grid, Settings, WorkStats};
use crate::model::Model;
use crate::observe::{Noisy, Observer, Rms, Tee};
use crate::scenario::Scenario;
use crate::statespace::initial_state;
use crate::statespace::{StateSpace, Vec6};
use crate::units::Units;

/// Output channels of the paper aircraft, in this order in every row its runs give observers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    Plunge,
    Pitch,
    TipDeflection,
    PlungeRate,
    PitchRate,
    TipRate,
    Alpha,
    LoadFactor,
    Gust,
}

pub const CHANNELS: [Channel; 9] = [
    Channel::Plunge,
    Channel::Pitch,
    Channel::TipDeflection,
    Channel::PlungeRate,
    Channel::PitchRate,
    Channel::TipRate,
    Channel::Alpha,
    Channel::LoadFactor,
    Channel::Gust,
];

impl Channel {
    /// The channel called `name` (as in [`name`](Self::name)).
    pub fn from_name(name: &str) -> Option<Channel> {
        CHANNELS.iter().copied().find(|c| c.name() == name)
    }

    /// The channels called `names` (surrounding spaces ignored), each by its name or its CSV
    /// column in `units` (`pitch` or `pitch_deg`), in the order given: the columns of a CSV of
    /// selected channels. An unknown name is an error of the parameter `channels` listing
    /// every name.
    pub fn all_named(names: &[String], units: Units) -> Result<Vec<Channel>, Error> {
        let known: Vec<&str> = CHANNELS.iter().map(|c| c.name()).collect();
        names
            .iter()
            .map(|n| {
                let n = n.trim();
                Channel::from_name(n)
                    .or_else(|| CHANNELS.iter().copied().find(|c| c.column(units) == n))
                    .ok_or_else(|| unknown_channel(&known, n))
            })
            .collect()
    }

    /// Entity-friendly name (`signals/<name>`).
    pub fn name(&self) -> &'static str {
        match self {
            Channel::Plunge => "plunge",
            Channel::Pitch => "pitch",
            Channel::TipDeflection => "tip_deflection",
            Channel::PlungeRate => "plunge_rate",
            Channel::PitchRate => "pitch_rate",
            Channel::TipRate => "tip_rate",
            Channel::Alpha => "alpha",
            Channel::LoadFactor => "load_factor",
            Channel::Gust => "gust",
        }
    }

    /// Unit text.
    pub fn unit(&self, u: Units) -> &'static str {
        match self {
            Channel::Plunge | Channel::TipDeflection => u.length(),
            Channel::Pitch | Channel::Alpha => "deg",
            Channel::PitchRate => "deg/s",
            Channel::PlungeRate | Channel::TipRate | Channel::Gust => u.speed(),
            Channel::LoadFactor => "g",
        }
    }

    /// CSV column name with the unit: `plunge_ft`, `pitch_deg`, `plunge_rate_ft_s`, ...
    pub fn column(&self, u: Units) -> String {
        let tag = match self {
            Channel::Plunge | Channel::TipDeflection => u.length(),
            Channel::Pitch | Channel::Alpha => "deg",
            Channel::PitchRate => "deg_s",
            Channel::PlungeRate | Channel::TipRate | Channel::Gust => u.speed_tag(),
            Channel::LoadFactor => "g",
        };
        format!("{}_{}", self.name(), tag)
    }

    /// Sign convention, for labels.
    pub fn description(&self) -> &'static str {
        match self {
            Channel::Plunge => "c.g. plunge, positive down",
            Channel::Pitch => "pitch attitude, nose up",
            Channel::TipDeflection => "wing tip bending deflection, positive down",
            Channel::PlungeRate => "c.g. plunge rate, positive down",
            Channel::PitchRate => "pitch rate, nose up",
            Channel::TipRate => "tip bending rate, positive down",
            Channel::Alpha => "rigid angle of attack theta + w'/V",
            Channel::LoadFactor => "incremental c.g. load factor -w''/g0, positive up",
            Channel::Gust => "vertical gust velocity, positive up",
        }
    }
}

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
    /// The paper aircraft (speed ratios are to V_DC), not a model file.
    #[serde(skip)]
    pub paper: bool,
    pub settings: RunSettings,
    pub samples: usize,
    pub t_end_s: f64,
    pub stop: StopReason,
    pub peaks: Vec<Peak>,
    pub detection: DetectionReport,
    pub work: WorkStats,
    /// Modal or dense stepping of the `exact` method on a model file (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stepping: Option<integrate::Stepping>,
}

/// The model at the scenario's flight condition, in first-order form.
pub struct Prepared {
    pub model: Model,
    pub speed: f64,
    pub ss: StateSpace,
}

pub fn prepare(sc: &Scenario) -> Result<Prepared, NumericError> {
    let model = sc.paper_model();
    let speed = model.speed_of(&sc.flight);
    let ss = StateSpace::new(&model.at_speed(speed))?;
    Ok(Prepared { model, speed, ss })
}

/// The CSV columns of `select` (None: every channel) in `units`: (index in [`CHANNELS`],
/// column name), for [`crate::observe::CsvWriter`].
pub fn csv_columns(units: Units, select: Option<&[Channel]>) -> Vec<(usize, String)> {
    let list: &[Channel] = select.unwrap_or(&CHANNELS);
    list.iter()
        .map(|&c| (c as usize, c.column(units)))
        .collect()
}

/// Computes the output channels from the state and gust.
pub fn channels(ss: &StateSpace, x: &Vec6, w_g: f64, l: f64, units: Units) -> [f64; 9] {
    let xdot = ss.derivative(x, w_g);
    // `+ 0.0` turns -0 into 0, so no output shows a signed zero.
    [
        l * x[0],
        x[2].to_degrees(),
        l * x[1],
        l * x[3],
        x[5].to_degrees(),
        l * x[4],
        (x[2] + l * x[3] / ss.speed).to_degrees(),
        -l * xdot[3] / units.g0(),
        w_g,
    ]
    .map(|v| v + 0.0)
}

/// Runs the scenario's simulation, feeding every observer.
pub fn run(
    sc: &Scenario,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
) -> Result<SimReport, Error> {
    let p = prepare(sc)?;
    let x0 = initial_state(&sc.initial, sc.aircraft.semi_span_len);
    run_from(sc, &p, x0, observers, progress)
}

/// The error for a channel name not among `known` (the parameter `channels`).
pub(crate) fn unknown_channel(known: &[&str], name: &str) -> Error {
    Error::InvalidParameter {
        parameter: "channels",
        expected: format!("channel names among {}", known.join(", ")),
        found: format!("`{name}`"),
    }
}

/// Like [`run`] on a prepared model, the observers seeing what is measured: with
/// `[measurement] noise`, the channels with sensor noise ([`Noisy`]), else as computed.
pub fn run_measured(
    sc: &Scenario,
    p: &Prepared,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
) -> Result<SimReport, Error> {
    let x0 = initial_state(&sc.initial, sc.aircraft.semi_span_len);
    if sc.measurement.noise > 0.0 {
        let mut rms = Rms::default();
        run_from(sc, p, x0, &mut [&mut rms], &mut |_| {})?;
        let mut sigma = rms.scaled(sc.measurement.noise);
        // The input stays clean: only responses are measured.
        if let Some(g) = sigma.get_mut(Channel::Gust as usize) {
            *g = 0.0;
        }
        let mut noisy = Noisy::new(sigma, sc.measurement.seed, observers);
        run_from(sc, p, x0, &mut [&mut noisy], progress)
    } else {
        run_from(sc, p, x0, observers, progress)
    }
}

/// Like [`run`] from a given initial state.
pub fn run_from(
    sc: &Scenario,
    p: &Prepared,
    x0: Vec6,
    observers: &mut [&mut dyn Observer],
    progress: &mut dyn FnMut(f64),
) -> Result<SimReport, Error> {
    let sim = &sc.simulation;
    let l = sc.aircraft.semi_span_len;
    let units = sc.units;
    let dt = 1.0 / sim.output_rate_hz;
    let n = (sim.duration_s * sim.output_rate_hz + 1e-9).floor() as usize;
    let grid = Grid { dt, n };
    let mut gusts = GustField::new(&sc.gusts, p.speed, dt);
    let settings = Settings {
        method: sim.method,
        rtol: sim.rtol,
        atol: sim.atol,
        rk4_step_s: sim.step_s,
        ..Settings::default()
    };
    let lim_pitch = sim.limit_pitch_deg.to_radians();
    let lim_tip = sim.limit_tip_deflection / l;
    let limit = |x: &Vec6| x[2].abs() > lim_pitch || x[1].abs() > lim_tip;
    // Forced intervals (for detection): each gust from its start to its end.
    let gust_spans: Vec<(f64, f64)> = sc
        .gusts
        .iter()
        .map(|g| (g.start, g.end_s(p.speed).unwrap_or(f64::INFINITY)))
        .collect();
    let omega0 = sc.aircraft.bending_frequency_rad_s;
    let mut monitor = Monitor::new(&sc.detection, dt);
    let mut t_chunk: Vec<f64> = Vec::with_capacity(1024);
    let mut v_chunk: Vec<f64> = Vec::with_capacity(1024 * CHANNELS.len());
    let mut peaks = [(0.0f64, 0.0f64); 9];
    let mut last = [0.0f64; 9];
    let mut count = 0usize;
    let mut t_end = 0.0;
    let mut stop = StopReason::Completed;
    let mut failure: Option<Error> = None;
    let mut pending_events: Vec<(f64, bool, String)> = Vec::new();
    let stop_on_growth = sc.detection.stop_on_growth;
    let duration = sim.duration_s;

    let mut observers = Tee(observers);
    let flush = |t_chunk: &mut Vec<f64>,
                 v_chunk: &mut Vec<f64>,
                 events: &mut Vec<(f64, bool, String)>,
                 observers: &mut Tee|
     -> Result<(), Error> {
        observers.chunk(t_chunk, v_chunk, CHANNELS.len())?;
        for (t, warn, msg) in events.drain(..) {
            observers.event(t, warn, &msg)?;
        }
        t_chunk.clear();
        v_chunk.clear();
        Ok(())
    };
    let wants_state = observers.wants_state();
    let mut state = nalgebra::DVector::<f64>::zeros(6);

    let stats = {
        let mut sink = |_k: usize, t: f64, x: &Vec6, w_g: f64| -> Flow {
            let values = channels(&p.ss, x, w_g, l, units);
            if values.iter().any(|v| !v.is_finite()) {
                failure = Some(
                    NumericError::NonFinite {
                        what: "output channels".into(),
                        t_s: t,
                    }
                    .into(),
                );
                return Flow::Stop;
            }
            for (i, v) in values.iter().enumerate() {
                if v.abs() > peaks[i].0 {
                    peaks[i] = (v.abs(), t);
                }
            }
            last = values;
            count += 1;
            t_end = t;
            let forced = gust_spans.iter().any(|&(a, b)| t >= a && t <= b + 0.05);
            let z = [
                x[2] + l * x[3] / p.ss.speed,
                x[1],
                x[5] / omega0,
                x[4] / omega0,
            ];
            let mut flow = Flow::Continue;
            if let Some(rep) = monitor.push(t, &z, forced) {
                pending_events.push((
                    t,
                    true,
                    format!(
                        "growth confirmed: {} (sigma = {:+.3} 1/s, omega = {:.2} rad/s, onset t = {:.3} s)",
                        rep.verdict.name(),
                        rep.growth_rate,
                        rep.frequency,
                        rep.onset_time.unwrap_or(t)
                    ),
                ));
                if stop_on_growth {
                    stop = StopReason::GrowthConfirmed { t_s: t };
                    flow = Flow::Stop;
                }
            }
            if wants_state {
                state.copy_from_slice(x.as_slice());
                if let Err(e) = observers.state(t, &state) {
                    failure = Some(e);
                    return Flow::Stop;
                }
            }
            t_chunk.push(t);
            v_chunk.extend_from_slice(&values);
            if t_chunk.len() >= 1024 || flow == Flow::Stop {
                if let Err(e) = flush(
                    &mut t_chunk,
                    &mut v_chunk,
                    &mut pending_events,
                    &mut observers,
                ) {
                    failure = Some(e);
                    return Flow::Stop;
                }
                progress(t / duration);
            }
            flow
        };
        integrate::run(&p.ss, &mut gusts, x0, grid, &settings, &limit, &mut sink)
    };
    let outcome = stats?;
    let stats = outcome.stats;
    if let Some(e) = failure {
        return Err(e);
    }
    if let Some((t_hit, x)) = outcome.limit_hit {
        let (pitch_deg, tip) = (x[2].to_degrees(), x[1] * l);
        let (ch, value, lim) = if pitch_deg.abs() > sim.limit_pitch_deg {
            ("pitch", pitch_deg, sim.limit_pitch_deg)
        } else {
            ("tip_deflection", tip, sim.limit_tip_deflection)
        };
        let unit = if ch == "pitch" { "deg" } else { units.length() };
        pending_events.push((
            t_hit,
            true,
            format!("amplitude limit: |{ch}| = {:.4} {unit} exceeds {lim} {unit} at t = {t_hit:.4} s; run stopped, samples to t = {t_end:.4} s kept", value.abs()),
        ));
        stop = StopReason::AmplitudeLimit {
            t_s: t_hit,
            channel: ch.into(),
            value,
            limit: lim,
        };
    }
    flush(
        &mut t_chunk,
        &mut v_chunk,
        &mut pending_events,
        &mut observers,
    )?;
    progress(1.0);
    let detection = monitor.report();
    let peaks = crate::simulate::CHANNELS
        .iter()
        .enumerate()
        .map(|(i, c)| Peak {
            channel: c.name().into(),
            unit: c.unit(units).into(),
            max_abs: peaks[i].0,
            t_s: peaks[i].1,
            final_value: last[i],
        })
        .collect();
    Ok(SimReport {
        scenario: sc.name.clone(),
        paper: true,
        settings: RunSettings::new(
            sim,
            p.speed,
            Some(p.speed / p.model.v_dc),
            sc.flight.density,
            units,
        ),
        samples: count,
        t_end_s: t_end,
        stop,
        peaks,
        detection,
        work: stats,
        stepping: None,
    })
}
