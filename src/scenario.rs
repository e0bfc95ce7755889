//! Scenario files: TOML parsing, `--set` overrides and validation into checked domain types.
//!
//! Raw serde structs (`Raw*`) mirror the file; [`Scenario`] and its parts are the checked
//! values every later stage uses without re-checking.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::atmosphere;
use crate::detect::Detection;
use crate::error::{ScenarioError, clip, serde_error};
use crate::inputs::{Gust, GustShape, default_scale_length};
use crate::integrate::Method;
use crate::io::short_number;
use crate::model::paper::{Aircraft, Initial};
use crate::model::{Flight, SpeedSpec};

mod control;
use crate::units::Units;
pub(crate) use control::sensor_catalogue;

// ---------------------------------------------------------------------------------------------
// Raw file format
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Option<String>,
    description: Option<String>,
    units: Option<String>,
    aircraft: Option<RawAircraft>,
    model: Option<RawModelRef>,
    flight: RawFlight,
    initial: Option<toml::Table>,
    gust: Option<Vec<RawGust>>,
    simulation: Option<RawSimulation>,
    detection: Option<RawDetection>,
    aerodynamics: Option<RawAerodynamics>,
    measurement: Option<RawMeasurement>,
    control: Option<control::RawControl>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMeasurement {
    noise: Option<f64>,
    seed: Option<u64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAerodynamics {
    theory: Option<String>,
    /// [[A, b], ...] or "fit".
    wagner: Option<toml::Value>,
    kussner: Option<Vec<[f64; 2]>>,
    fit_terms: Option<i64>,
    fit_k_max: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModelRef {
    file: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAircraft {
    sweep_deg: f64,
    mass_ratio: f64,
    fuselage_gyration: f64,
    wing_gyration: Option<f64>,
    semichord: f64,
    semi_span: f64,
    bending_frequency: f64,
    mass_per_area: f64,
    lift_slope: Option<f64>,
    wing_position: f64,
    stabilizer_position: f64,
    stabilizer_effectiveness: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFlight {
    altitude: Option<f64>,
    density: Option<f64>,
    speed: Option<f64>,
    speed_ratio: Option<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInitial {
    plunge: Option<f64>,
    pitch_deg: Option<f64>,
    tip_deflection: Option<f64>,
    plunge_rate: Option<f64>,
    pitch_rate_deg_s: Option<f64>,
    tip_rate: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGust {
    #[serde(rename = "type")]
    kind: String,
    start: Option<f64>,
    amplitude: Option<toml::Value>,
    gradient: Option<f64>,
    fg: Option<f64>,
    duration: Option<f64>,
    frequency: Option<f64>,
    frequency_end: Option<f64>,
    sigma: Option<f64>,
    scale_length: Option<f64>,
    seed: Option<u64>,
    file: Option<String>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSimulation {
    duration: Option<f64>,
    output_rate: Option<f64>,
    method: Option<String>,
    rtol: Option<f64>,
    atol: Option<f64>,
    step: Option<f64>,
    limit_pitch_deg: Option<f64>,
    limit_tip_deflection: Option<f64>,
    limit: Option<toml::Table>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDetection {
    stop_on_growth: Option<bool>,
    window: Option<f64>,
    growth_threshold: Option<f64>,
    confirm_windows: Option<u32>,
}

// ---------------------------------------------------------------------------------------------
// Checked domain types
// ---------------------------------------------------------------------------------------------

/// Run settings.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Simulation {
    /// Simulated time [s], > 0, default 10.
    pub duration_s: f64,
    /// Output sampling rate [Hz], > 0, default 1000.
    pub output_rate_hz: f64,
    /// Default dopri5.
    pub method: Method,
    /// Relative tolerance (dopri5/dop853), default 1e-9.
    pub rtol: f64,
    /// Absolute tolerance on the nondimensional state, default 1e-12.
    pub atol: f64,
    /// rk4 step [s], default 1 / output_rate; rounded down to divide the output interval.
    pub step_s: Option<f64>,
    /// The paper aircraft's amplitude limit on |pitch| [deg], default 90 (as given; validation
    /// puts it into `limits` as the `pitch` output's, which is what a run reads).
    pub limit_pitch_deg: f64,
    /// The paper aircraft's amplitude limit on |tip deflection| [ft | m], default the
    /// semi-span (into `limits` as the `tip_deflection` output's).
    pub limit_tip_deflection: f64,
    /// Amplitude limits by output or DOF name, > 0 in the output's unit: the run stops once
    /// |value| exceeds one. A model file's `limit.<name> = value` (default none); the paper
    /// aircraft's pitch and tip limits.
    pub limits: Vec<(String, f64)>,
}

impl Simulation {
    /// The integrator's settings for these values (method, tolerances, the rk4 step).
    pub fn settings(&self) -> crate::integrate::Settings {
        crate::integrate::Settings {
            method: self.method,
            rtol: self.rtol,
            atol: self.atol,
            rk4_step_s: self.step_s,
            ..crate::integrate::Settings::default()
        }
    }
}

impl Default for Simulation {
    fn default() -> Self {
        Simulation {
            duration_s: 10.0,
            output_rate_hz: 1000.0,
            method: Method::Dopri5,
            rtol: 1e-9,
            atol: 1e-12,
            step_s: None,
            limit_pitch_deg: 90.0,
            limit_tip_deflection: 15.0,
            limits: Vec::new(),
        }
    }
}

/// Sensor noise on the outputs (`[measurement]`): never on the dynamics or the detection.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Measurement {
    /// Gaussian noise, relative to each output channel's RMS over the run, 0 ..= 1, default 0.
    pub noise: f64,
    /// Noise generator seed, default 0.
    pub seed: u64,
}

/// The model a scenario flies and the state it starts from.
#[derive(Clone, PartialEq)]
pub struct Plant {
    /// The model file (`[model] file = ...`), or the paper aircraft of `Scenario::aircraft` in
    /// Roger form ([`crate::model::paper::to_matrix_model_with`], either aerodynamic theory; its
    /// source path is empty).
    pub model: std::sync::Arc<crate::model::matrices::MatrixModel>,
    /// Initial state [xi; xi'] in the model's coordinates (zero where not given; lag states
    /// always start at zero).
    pub initial: Vec<f64>,
    /// With a `[control]` loop: the loop and the open-loop model it closes (`model` is then
    /// the closed loop, [`crate::model::control::close`]).
    pub control: Option<(
        std::sync::Arc<crate::model::control::Loop>,
        std::sync::Arc<crate::model::matrices::MatrixModel>,
    )>,
}

impl Plant {
    /// Whether the model is the paper aircraft of `[aircraft]` (built, not read: no source).
    pub fn is_paper(&self) -> bool {
        self.model.source.as_os_str().is_empty()
    }

    /// The model without its control loop (the model itself when there is none).
    pub fn open_model(&self) -> &std::sync::Arc<crate::model::matrices::MatrixModel> {
        self.control.as_ref().map_or(&self.model, |(_, open)| open)
    }

    /// Closes `lp` on the (open) model: the closed model, the initial state with the
    /// actuators at rest.
    pub fn close(&mut self, lp: crate::model::control::Loop) {
        let open = self.model.clone();
        let closed = crate::model::control::close(&open, &lp);
        let (n, na) = (open.dofs.len(), closed.dofs.len());
        let mut x0 = vec![0.0; 2 * na];
        x0[..n].copy_from_slice(&self.initial[..n]);
        x0[na..na + n].copy_from_slice(&self.initial[n..2 * n]);
        self.initial = x0;
        self.model = std::sync::Arc::new(closed);
        self.control = Some((std::sync::Arc::new(lp), open));
    }

    /// The loop opened: the open-loop model, its initial state (what `--open-loop` flies).
    pub fn open_loop(&mut self) {
        let Some((_, open)) = self.control.take() else {
            return;
        };
        let (n, na) = (open.dofs.len(), self.model.dofs.len());
        let mut x0 = vec![0.0; 2 * n];
        x0[..n].copy_from_slice(&self.initial[..n]);
        x0[n..].copy_from_slice(&self.initial[na..na + n]);
        self.initial = x0;
        self.model = open;
    }
}

impl std::fmt::Debug for Plant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Plant({}, {:?})",
            self.model.source.display(),
            self.initial
        )
    }
}

impl serde::Serialize for Plant {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if self.is_paper() {
            s.serialize_str("paper")
        } else {
            s.serialize_str(&self.model.source.display().to_string())
        }
    }
}

/// A checked scenario.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Scenario {
    /// Where it came from (for messages).
    pub source: PathBuf,
    pub name: String,
    pub description: String,
    pub units: Units,
    pub aircraft: Aircraft,
    pub flight: Flight,
    pub initial: Initial,
    pub gusts: Vec<Gust>,
    pub simulation: Simulation,
    pub detection: Detection,
    /// Which model flies: the paper aircraft or a model file. The paper aircraft with unsteady
    /// aerodynamics flies as a model file built from `[aircraft]` (lag states need the general
    /// path); its source path is empty.
    pub plant: Plant,
    /// The paper aircraft's aerodynamic theory (`[aerodynamics]`).
    pub aero: crate::aero::Theory,
    /// With `wagner = "fit"`: the fitted terms and their error.
    pub wagner_fit: Option<crate::aero::WagnerFit>,
    pub measurement: Measurement,
    /// Values that pass validation but look like a slip (e.g. a density in the other unit
    /// system's units), each naming the file and key; the front end shows them.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

impl Scenario {
    /// The paper aircraft of `[aircraft]` at the flight's air density.
    pub fn paper_model(&self) -> crate::model::Model {
        crate::model::Model::new(&self.aircraft, self.flight.density)
    }

    /// Whether nothing disturbs the aircraft: no gust and a zero initial state. Free-response
    /// analyses then apply their own.
    pub fn excites_nothing(&self) -> bool {
        self.gusts.is_empty() && self.plant.initial.iter().all(|v| *v == 0.0)
    }

    /// The aircraft at rest in the air: a zero initial state (the disturbance is then the
    /// gusts alone).
    pub fn at_rest(&mut self) {
        self.initial = Initial::default();
        self.plant.initial.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Whether the model is the paper aircraft of `[aircraft]` (either aerodynamic theory).
    pub fn is_paper(&self) -> bool {
        self.plant.is_paper()
    }

    /// The model every analysis and run works on: the model file, or the paper aircraft in
    /// Roger form ([`crate::model::paper::to_matrix_model_with`]) at the scenario's density.
    pub fn model(&self) -> std::sync::Arc<crate::model::matrices::MatrixModel> {
        self.plant.model.clone()
    }

    /// The paper aircraft's closed forms (V_DC, Eq. 4, the static margin), for the paper only.
    pub fn closed_forms(&self) -> Option<crate::model::paper::ClosedForms> {
        self.is_paper()
            .then(|| crate::model::paper::ClosedForms::of(&self.paper_model()))
    }

    /// The model file, if the scenario names one (None for the paper aircraft).
    pub fn model_file(&self) -> Option<&std::sync::Arc<crate::model::matrices::MatrixModel>> {
        (!self.is_paper()).then_some(&self.plant.model)
    }
}

// ---------------------------------------------------------------------------------------------
// Loading
// ---------------------------------------------------------------------------------------------

/// Highest `simulation.output_rate` [Hz].
pub const MAX_OUTPUT_RATE_HZ: f64 = 1e6;
/// Most output samples in one run (duration x output_rate).
pub const MAX_SAMPLES: f64 = 1e8;
/// Most rk4 steps per output interval (the solver keeps every step of a chunk).
pub const MAX_RK4_STEPS_PER_SAMPLE: f64 = 1000.0;
/// Highest `flight.speed_ratio`.
pub const MAX_SPEED_RATIO: f64 = 1000.0;

/// Reads, overrides (`section.key=value`) and validates a scenario file.
pub fn load(path: &Path, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    from_str(&read_limited(path)?, path, overrides)
}

/// Largest scenario file read [bytes].
pub const MAX_SCENARIO_BYTES: u64 = 16 << 20;

/// Reads a scenario file, refusing one larger than [`MAX_SCENARIO_BYTES`] before reading it.
fn read_limited(path: &Path) -> Result<String, ScenarioError> {
    let io = |message: String| ScenarioError::Io {
        file: path.to_path_buf(),
        message,
    };
    let md = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
    if md.is_dir() {
        return Err(io("a directory, not a scenario file".into()));
    }
    crate::io::check_regular_input(path).map_err(io)?;
    if md.len() > MAX_SCENARIO_BYTES {
        return Err(io(format!(
            "{} bytes; a scenario file is at most {} MB",
            md.len(),
            MAX_SCENARIO_BYTES >> 20
        )));
    }
    std::fs::read_to_string(path).map_err(|e| io(e.to_string()))
}

/// Like [`load`], from text; `path` names the source in messages and anchors relative files.
pub fn from_str(text: &str, path: &Path, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    Template::parse(text, path, overrides)?.instantiate(&[])
}

/// A scenario file parsed once (its TOML tree with the overrides applied) and validated per
/// instance with further overrides: a sweep builds thousands of scenarios without re-reading
/// or re-parsing the file.
#[derive(Debug, Clone)]
pub struct Template {
    root: toml::Value,
    file: PathBuf,
    /// The overrides applied at parse time (the user's), to blame them, not the file, for a
    /// value the validation refuses.
    overrides: Vec<String>,
}

impl Template {
    /// Reads and parses `path`, applying `overrides` (`section.key=value`).
    pub fn load(path: &Path, overrides: &[String]) -> Result<Template, ScenarioError> {
        Template::parse(&read_limited(path)?, path, overrides)
    }

    /// Like [`load`](Self::load), from text.
    pub fn parse(text: &str, path: &Path, overrides: &[String]) -> Result<Template, ScenarioError> {
        let file = path.to_path_buf();
        let table: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| ScenarioError::Syntax {
                    file: file.clone(),
                    message: e.to_string().trim_end().to_string(),
                })?;
        let mut root = toml::Value::Table(table);
        let mut speed_key: Option<&str> = None;
        for o in overrides {
            let key = override_key(o);
            if let Some(&k) = SPEED_KEYS.iter().find(|&&k| k == key) {
                match speed_key {
                    Some(first) if first != k => {
                        return Err(ScenarioError::Override {
                            file,
                            spec: clip(o),
                            expected: format!(
                                "one of flight.speed and flight.speed_ratio, not both (`{first}` is set too)"
                            ),
                        });
                    }
                    _ => speed_key = Some(k),
                }
            }
        }
        for o in overrides {
            apply_override(&mut root, o, &file)?;
        }
        Ok(Template {
            root,
            file,
            overrides: overrides.to_vec(),
        })
    }

    /// The validated scenario with `extra` overrides applied on top.
    pub fn instantiate(&self, extra: &[String]) -> Result<Scenario, ScenarioError> {
        let mut root = self.root.clone();
        for o in extra {
            apply_override(&mut root, o, &self.file)?;
        }
        let raw: RawScenario = serde_path_to_error::deserialize(root)
            .map_err(|e| self.blame_override(serde_error(&self.file, e)))?;
        validate(raw, &self.file).map_err(|e| self.blame_override(e))
    }

    /// An error about a key one of the parse-time overrides set is that override's error.
    fn blame_override(&self, e: ScenarioError) -> ScenarioError {
        let (key, expected) = match &e {
            ScenarioError::Invalid {
                key,
                expected,
                found,
                ..
            } => (key, format!("{expected}, found {found}")),
            ScenarioError::Unknown { key, expected, .. } => {
                (key, format!("a known key ({expected})"))
            }
            _ => return e,
        };
        match self.overrides.iter().rev().find(|o| {
            let k = override_key(o);
            *key == k || key.starts_with(&format!("{k}."))
        }) {
            Some(o) => ScenarioError::Override {
                file: self.file.clone(),
                spec: clip(o),
                expected,
            },
            None => e,
        }
    }

    /// FNV-1a (64 bit) of the parsed, overridden TOML: equal for the same scenario content and
    /// overrides on any machine (shards of one sweep must share it).
    pub fn fingerprint(&self) -> String {
        let text = toml::to_string(&self.root).unwrap_or_default();
        let h = text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
        });
        format!("{h:016x}")
    }

    /// The scenario's `name` (after overrides), as [`Scenario::name`] would give it.
    pub fn name(&self) -> String {
        self.root
            .get("name")
            .and_then(|v| v.as_str())
            .map_or_else(|| default_name(&self.file), String::from)
    }

    /// The file this template came from.
    pub fn file(&self) -> &Path {
        &self.file
    }
}

/// A scenario without `name` is called after its file.
fn default_name(file: &Path) -> String {
    file.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The two ways to give the flight speed; an override of one replaces the other.
const SPEED_KEYS: [&str; 2] = ["flight.speed", "flight.speed_ratio"];

/// Applies `section.key=value` (value parsed as TOML, else taken as a string). Array-of-tables
/// entries are addressed by index: `gust.0.amplitude=10`. Setting `flight.speed` removes
/// `flight.speed_ratio` and the other way round: `--set flight.speed=1800` on a file that
/// gives a ratio means "fly at 1800", not "give both".
fn apply_override(root: &mut toml::Value, spec: &str, file: &Path) -> Result<(), ScenarioError> {
    let bad = |expected: &str| ScenarioError::Override {
        file: file.to_path_buf(),
        spec: spec.to_string(),
        expected: expected.to_string(),
    };
    let (key, value_text) = spec
        .split_once('=')
        .ok_or_else(|| bad("section.key=value"))?;
    let value_text = value_text.trim();
    let value: toml::Value = format!("v = {value_text}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(value_text.to_string()));
    let parts: Vec<&str> = key.trim().split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(bad("section.key=value"));
    }
    if let Some(k) = SPEED_KEYS.iter().position(|&k| k == key.trim())
        && let Some(toml::Value::Table(flight)) = root.get_mut("flight")
    {
        flight.remove(SPEED_KEYS[1 - k].trim_start_matches("flight."));
    }
    let mut cur = root;
    for (i, part) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        cur = match cur {
            toml::Value::Table(t) => {
                if last {
                    t.insert(part.to_string(), value);
                    return Ok(());
                }
                t.entry(part.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            }
            toml::Value::Array(a) => {
                let len = a.len();
                let idx: usize = part
                    .parse()
                    .map_err(|_| bad("an array index, e.g. gust.0.amplitude"))?;
                let slot = a
                    .get_mut(idx)
                    .ok_or_else(|| bad(&format!("an index below {len}")))?;
                if last {
                    *slot = value;
                    return Ok(());
                }
                slot
            }
            _ => return Err(bad("a key inside a table")),
        };
    }
    Ok(())
}

struct Checker<'a> {
    file: &'a Path,
}

impl Checker<'_> {
    fn invalid(&self, key: &str, expected: &str, found: impl std::fmt::Display) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.to_path_buf(),
            key: key.to_string(),
            expected: expected.to_string(),
            found: found.to_string(),
        }
    }
    fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.invalid(key, "a finite number", v))
        }
    }
    fn missing(&self, key: &str) -> ScenarioError {
        ScenarioError::Missing {
            file: self.file.to_path_buf(),
            key: key.to_string(),
        }
    }
    fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.invalid(key, "a number > 0", v))
        }
    }
    fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.invalid(key, "a number >= 0", v))
        }
    }
    /// `v` (already checked for sign) within the documented physical range `lo ..= hi`.
    fn within(&self, key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, ScenarioError> {
        if v >= lo && v <= hi {
            Ok(v)
        } else {
            Err(self.invalid(
                key,
                &format!(
                    "a number from {} to {} (the physical range flexfly accepts)",
                    short_number(lo),
                    short_number(hi)
                ),
                short_number(v),
            ))
        }
    }
}

/// Physical ranges of the `[aircraft]` keys (after their sign checks): far beyond any aircraft,
/// but they keep V_DC, the matrices and the roots finite.
const AIRCRAFT_RANGES: [(&str, f64, f64); 12] = [
    ("aircraft.sweep_deg", -90.0, 0.0),
    ("aircraft.mass_ratio", 1e-6, 100.0),
    ("aircraft.fuselage_gyration", 0.0, 10.0),
    ("aircraft.wing_gyration", 0.0, 10.0),
    ("aircraft.semichord", 1e-4, 10.0),
    ("aircraft.semi_span", 1e-3, 1e4),
    ("aircraft.bending_frequency", 1e-3, 1e4),
    ("aircraft.mass_per_area", 1e-3, 1e6),
    ("aircraft.lift_slope", 1e-3, 100.0),
    ("aircraft.wing_position", -100.0, 100.0),
    ("aircraft.stabilizer_position", -100.0, 100.0),
    ("aircraft.stabilizer_effectiveness", 0.0, 100.0),
];

fn validate(raw: RawScenario, file: &Path) -> Result<Scenario, ScenarioError> {
    let c = Checker { file };
    let units = validate_units(&c, raw.units.as_deref())?;
    // The plant: the paper aircraft ([aircraft]) or a model file ([model] file = ...).
    let mut model_file = load_plant_file(&c, raw.aircraft.is_some(), raw.model.as_ref())?;
    let units = match &model_file {
        Some(m) => model_file_units(&c, m, raw.units.is_some(), units)?,
        None => units,
    };
    let aircraft = match raw.aircraft {
        None => Aircraft::default(),
        Some(a) => validate_aircraft(&c, a)?,
    };
    let density = flight_density(&c, &raw.flight, units)?;
    if let Some(m) = model_file.as_mut().filter(|m| m.reference_speed.is_none()) {
        std::sync::Arc::make_mut(m).derive_reference_speed(density);
    }
    let flight = validate_flight(&c, raw.flight, density, model_file.as_deref())?;
    let model_is_file = model_file.is_some();
    let (aero, wagner_fit) = validate_aerodynamics(&c, raw.aerodynamics, model_is_file)?;
    let name = raw.name.unwrap_or_else(|| default_name(file));
    let (initial, plant) = match model_file {
        None => {
            let initial = validate_paper_initial(&c, &aircraft, flight.density, raw.initial)?;
            (
                initial,
                paper_plant(&aircraft, &flight, &initial, units, &name, &aero),
            )
        }
        Some(m) => {
            let x0 = validate_file_initial(&c, &m, flight.density, raw.initial)?;
            (
                Initial::default(),
                Plant {
                    model: m,
                    initial: x0,
                    control: None,
                },
            )
        }
    };
    let mut plant = plant;
    if let Some(rc) = raw.control
        && let Some(lp) = control::validate_control(&c, rc, &plant.model, plant.is_paper())?
    {
        plant.close(lp);
    }

    let gusts = validate_gusts(&c, raw.gust, units, &flight)?;
    let simulation = validate_simulation(
        &c,
        raw.simulation.unwrap_or_default(),
        &aircraft,
        &initial,
        &plant,
    )?;
    let detection = validate_detection(&c, raw.detection.unwrap_or_default(), &simulation)?;
    let measurement = validate_measurement(&c, raw.measurement)?;
    let speed = match flight.speed {
        SpeedSpec::Speed(v) => Some(v),
        SpeedSpec::Ratio(r) => plant.model.reference_speed.map(|v| r * v),
    };
    let warnings = implausible_density(file, flight.density, units)
        .into_iter()
        .chain(speed.and_then(|v| implausible_speed(file, v, flight.altitude, units)))
        .collect();
    Ok(Scenario {
        warnings,
        aero,
        wagner_fit,
        source: file.to_path_buf(),
        name,
        description: raw.description.unwrap_or_default(),
        units,
        aircraft,
        flight,
        initial,
        gusts,
        simulation,
        detection,
        plant,
        measurement,
    })
}

/// `[[gust]]`: each entry checked in order, the first failing one reported.
fn validate_gusts(
    c: &Checker,
    raw: Option<Vec<RawGust>>,
    units: Units,
    flight: &Flight,
) -> Result<Vec<Gust>, ScenarioError> {
    let mut gusts = Vec::new();
    for (i, g) in raw.unwrap_or_default().into_iter().enumerate() {
        gusts.push(validate_gust(c, i, g, units, flight)?);
    }
    Ok(gusts)
}

/// `[measurement]`: the output noise (relative, 0 ..= 1) and its seed.
fn validate_measurement(
    c: &Checker,
    raw: Option<RawMeasurement>,
) -> Result<Measurement, ScenarioError> {
    let rm = raw.unwrap_or_default();
    Ok(Measurement {
        noise: c.within("measurement.noise", rm.noise.unwrap_or(0.0), 0.0, 1.0)?,
        seed: rm.seed.unwrap_or(0),
    })
}

/// A warning for an air density more than twice sea level's or under a twentieth of it (the
/// standard atmosphere's 20 km is 0.07 of it): most likely a value in the other unit system's
/// units (1.225 in a US scenario is 515 times sea level).
fn implausible_density(file: &Path, rho: f64, units: Units) -> Option<String> {
    let sea_level = atmosphere::density(0.0, units)?;
    let ratio = rho / sea_level;
    let other = match units {
        Units::Us => Units::Si,
        Units::Si => Units::Us,
    };
    (!(0.05..=2.0).contains(&ratio)).then(|| {
        format!(
            "{}: `flight.density` = {rho} {} is {:.3} times the sea-level density ({sea_level:.6} {}): a value in {} with units = \"{}\"?",
            file.display(),
            units.density(),
            ratio,
            units.density(),
            other.density(),
            match units {
                Units::Us => "us",
                Units::Si => "si",
            }
        )
    })
}

/// Past this Mach number a flight speed is taken for a unit mistake (knots or km/h for ft/s or
/// m/s, or the other unit system's): no aircraft this tool models flies hypersonically.
const IMPLAUSIBLE_MACH: f64 = 5.0;

/// A warning for a flight speed above [`IMPLAUSIBLE_MACH`] at the scenario's altitude.
fn implausible_speed(file: &Path, v: f64, altitude: f64, units: Units) -> Option<String> {
    let a = atmosphere::speed_of_sound(altitude, units)?;
    let mach = v / a;
    (mach > IMPLAUSIBLE_MACH).then(|| {
        format!(
            "{}: the flight speed V = {v:.1} {} is Mach {mach:.1} at {} {} (speed of sound {a:.1} {}): a speed in other units?",
            file.display(),
            units.speed(),
            crate::io::short_number(altitude),
            units.length(),
            units.speed()
        )
    })
}

/// `units`: "us" (the default) or "si".
fn validate_units(c: &Checker, units: Option<&str>) -> Result<Units, ScenarioError> {
    match units {
        None | Some("us") => Ok(Units::Us),
        Some("si") => Ok(Units::Si),
        Some(other) => Err(c.invalid("units", "\"us\" or \"si\"", format!("\"{other}\""))),
    }
}

/// Exactly one of `[aircraft]` and `[model]`; the model file read (relative to the scenario
/// file) when it is `[model]`.
fn load_plant_file(
    c: &Checker,
    has_aircraft: bool,
    model: Option<&RawModelRef>,
) -> Result<Option<std::sync::Arc<crate::model::matrices::MatrixModel>>, ScenarioError> {
    match (has_aircraft, model) {
        (true, Some(_)) => Err(c.invalid(
            "model",
            "either [aircraft] (the paper aircraft) or [model] file = \"...\" (a model file), not both",
            "both",
        )),
        (false, None) => Err(ScenarioError::Missing {
            file: c.file.to_path_buf(),
            key: "aircraft".into(),
        }),
        (_, Some(m)) => {
            let path = c.file.parent().unwrap_or(Path::new(".")).join(&m.file);
            Ok(Some(load_model_cached(&path)?))
        }
        (true, None) => Ok(None),
    }
}

/// A model file's scenario flies in the file's units: `units`, when given, must be the same.
fn model_file_units(
    c: &Checker,
    m: &crate::model::matrices::MatrixModel,
    given: bool,
    units: Units,
) -> Result<Units, ScenarioError> {
    if !given {
        return Ok(m.units);
    }
    if m.units != units {
        return Err(c.invalid(
            "units",
            &format!(
                "the model file's units (\"{}\")",
                if m.units == Units::Si { "si" } else { "us" }
            ),
            format!("\"{}\"", if units == Units::Si { "si" } else { "us" }),
        ));
    }
    Ok(units)
}

/// `[aircraft]`: every key's sign, then its physical range ([`AIRCRAFT_RANGES`]).
fn validate_aircraft(c: &Checker, a: RawAircraft) -> Result<Aircraft, ScenarioError> {
    let sweep = c.finite("aircraft.sweep_deg", a.sweep_deg)?;
    if !(sweep > -90.0 && sweep < 0.0) {
        return Err(c.invalid(
            "aircraft.sweep_deg",
            "a forward sweep angle, -90 < sweep_deg < 0 (V_DC, the reference speed, exists only for forward sweep)",
            sweep,
        ));
    }
    let aircraft = Aircraft {
        sweep_deg: sweep,
        mass_ratio: c.positive("aircraft.mass_ratio", a.mass_ratio)?,
        fuselage_gyration: c.non_negative("aircraft.fuselage_gyration", a.fuselage_gyration)?,
        wing_gyration: c.non_negative("aircraft.wing_gyration", a.wing_gyration.unwrap_or(0.0))?,
        semichord: c.positive("aircraft.semichord", a.semichord)?,
        semi_span_len: c.positive("aircraft.semi_span", a.semi_span)?,
        bending_frequency_rad_s: c.positive("aircraft.bending_frequency", a.bending_frequency)?,
        mass_per_area: c.positive("aircraft.mass_per_area", a.mass_per_area)?,
        lift_slope: c.positive(
            "aircraft.lift_slope",
            a.lift_slope.unwrap_or(2.0 * std::f64::consts::PI),
        )?,
        wing_position: c.finite("aircraft.wing_position", a.wing_position)?,
        stabilizer_position: c.finite("aircraft.stabilizer_position", a.stabilizer_position)?,
        stabilizer_effectiveness: c.non_negative(
            "aircraft.stabilizer_effectiveness",
            a.stabilizer_effectiveness,
        )?,
    };
    let values = [
        aircraft.sweep_deg,
        aircraft.mass_ratio,
        aircraft.fuselage_gyration,
        aircraft.wing_gyration,
        aircraft.semichord,
        aircraft.semi_span_len,
        aircraft.bending_frequency_rad_s,
        aircraft.mass_per_area,
        aircraft.lift_slope,
        aircraft.wing_position,
        aircraft.stabilizer_position,
        aircraft.stabilizer_effectiveness,
    ];
    for ((key, lo, hi), v) in AIRCRAFT_RANGES.iter().zip(values) {
        c.within(key, v, *lo, *hi)?;
    }
    Ok(aircraft)
}

/// `[flight]`: the altitude, the density ([`flight_density`], checked before: a model file's
/// derived reference speed needs it) and the speed.
fn validate_flight(
    c: &Checker,
    f: RawFlight,
    density: f64,
    model_file: Option<&crate::model::matrices::MatrixModel>,
) -> Result<Flight, ScenarioError> {
    let altitude = c.finite("flight.altitude", f.altitude.unwrap_or(0.0))?;
    Ok(Flight {
        altitude,
        density,
        speed: validate_speed(c, f.speed, f.speed_ratio, model_file)?,
    })
}

/// The key an override (`section.key=value`) sets.
fn override_key(spec: &str) -> &str {
    spec.split_once('=').map_or(spec, |(k, _)| k).trim()
}

/// The flight's air density: `flight.density`, or the standard atmosphere's at
/// `flight.altitude`.
fn flight_density(c: &Checker, f: &RawFlight, units: Units) -> Result<f64, ScenarioError> {
    let altitude = c.finite("flight.altitude", f.altitude.unwrap_or(0.0))?;
    match f.density {
        Some(rho) => c.positive("flight.density", rho),
        None => atmosphere::density(altitude, units).ok_or_else(|| {
            c.invalid(
                "flight.altitude",
                "an altitude within the standard atmosphere, 0 to 20 km (65,617 ft)",
                altitude,
            )
        }),
    }
}

/// Exactly one of `flight.speed` and `flight.speed_ratio` (a ratio needs the model file's
/// reference speed).
fn validate_speed(
    c: &Checker,
    speed: Option<f64>,
    speed_ratio: Option<f64>,
    model_file: Option<&crate::model::matrices::MatrixModel>,
) -> Result<SpeedSpec, ScenarioError> {
    match (speed, speed_ratio) {
        (Some(v), None) => Ok(SpeedSpec::Speed(c.positive("flight.speed", v)?)),
        (None, Some(r)) => {
            if model_file.is_some_and(|m| m.reference_speed.is_none()) {
                return Err(c.invalid(
                    "flight.speed_ratio",
                    "flight.speed: the model file has no reference_speed for a ratio to multiply",
                    r,
                ));
            }
            let r = c.positive("flight.speed_ratio", r)?;
            if r > MAX_SPEED_RATIO {
                return Err(c.invalid(
                    "flight.speed_ratio",
                    &format!("at most {MAX_SPEED_RATIO}"),
                    r,
                ));
            }
            Ok(SpeedSpec::Ratio(r))
        }
        (Some(_), Some(_)) => Err(c.invalid(
            "flight.speed",
            "exactly one of flight.speed and flight.speed_ratio",
            "both",
        )),
        (None, None) => Err(c.invalid(
            "flight.speed",
            "exactly one of flight.speed and flight.speed_ratio",
            "neither",
        )),
    }
}

/// The paper aircraft's `[initial]` state, once its mass matrix is known to be positive
/// definite at the flight density.
fn validate_paper_initial(
    c: &Checker,
    aircraft: &Aircraft,
    density: f64,
    raw: Option<toml::Table>,
) -> Result<Initial, ScenarioError> {
    crate::model::check_mass_matrix(aircraft, density).map_err(|why| {
        c.invalid(
            "aircraft",
            "parameters giving a positive-definite mass matrix",
            why,
        )
    })?;
    let ri: RawInitial = match raw {
        None => RawInitial::default(),
        Some(t) => serde_path_to_error::deserialize(toml::Value::Table(t))
            .map_err(|e| prefix_key(serde_error(c.file, e), "initial"))?,
    };
    Ok(Initial {
        plunge: c.finite("initial.plunge", ri.plunge.unwrap_or(0.0))?,
        pitch_deg: c.finite("initial.pitch_deg", ri.pitch_deg.unwrap_or(0.0))?,
        tip_deflection: c.finite("initial.tip_deflection", ri.tip_deflection.unwrap_or(0.0))?,
        plunge_rate: c.finite("initial.plunge_rate", ri.plunge_rate.unwrap_or(0.0))?,
        pitch_rate_deg_s: c.finite(
            "initial.pitch_rate_deg_s",
            ri.pitch_rate_deg_s.unwrap_or(0.0),
        )?,
        tip_rate: c.finite("initial.tip_rate", ri.tip_rate.unwrap_or(0.0))?,
    })
}

/// A model file's `[initial]` state [xi; xi'] (keys: its DOFs and `<dof>_rate`), once its mass
/// matrix is known to be positive definite at the flight density.
fn validate_file_initial(
    c: &Checker,
    m: &crate::model::matrices::MatrixModel,
    density: f64,
    raw: Option<toml::Table>,
) -> Result<Vec<f64>, ScenarioError> {
    if m.mass_at(density).cholesky().is_none() {
        return Err(c.invalid(
            "flight.density",
            &format!(
                "a density at which the mass matrix M - (rho b_r^2 / 2) A2 of {} is positive definite",
                m.source.display()
            ),
            density,
        ));
    }
    let n = m.dofs.len();
    let mut x0 = vec![0.0; 2 * n];
    for (k, v) in raw.unwrap_or_default() {
        let key = format!("initial.{k}");
        let slot = m.dofs.iter().position(|d| *d == k).or_else(|| {
            k.strip_suffix("_rate")
                .and_then(|b| m.dofs.iter().position(|d| d == b))
                .map(|i| i + n)
        });
        let Some(slot) = slot else {
            return Err(ScenarioError::Unknown {
                file: c.file.to_path_buf(),
                key,
                expected: clip(&format!(
                    "a DOF of the model or its rate: {}",
                    m.dofs
                        .iter()
                        .flat_map(|d| [d.clone(), format!("{d}_rate")])
                        .collect::<Vec<_>>()
                        .join(", ")
                )),
            });
        };
        let x = match v {
            toml::Value::Float(x) => x,
            toml::Value::Integer(i) => i as f64,
            other => {
                return Err(c.invalid(
                    &key,
                    "a number (in the model's coordinates)",
                    other.type_str(),
                ));
            }
        };
        x0[slot] = c.finite(&key, x)?;
    }
    Ok(x0)
}

/// `[simulation]`: the integrator and its settings, the amplitude limits, and a run size the
/// output can hold.
fn validate_simulation(
    c: &Checker,
    rs: RawSimulation,
    aircraft: &Aircraft,
    initial: &Initial,
    plant: &Plant,
) -> Result<Simulation, ScenarioError> {
    let d = Simulation::default();
    let method = match rs.method.as_deref() {
        None | Some("dopri5") => Method::Dopri5,
        Some("dop853") => Method::Dop853,
        Some("rk4") => Method::Rk4,
        Some("exact") => Method::Exact,
        Some(other) => {
            return Err(c.invalid(
                "simulation.method",
                "\"dopri5\", \"dop853\", \"rk4\" or \"exact\"",
                format!("\"{other}\""),
            ));
        }
    };
    let mut simulation = Simulation {
        duration_s: c.positive("simulation.duration", rs.duration.unwrap_or(d.duration_s))?,
        output_rate_hz: c.positive(
            "simulation.output_rate",
            rs.output_rate.unwrap_or(d.output_rate_hz),
        )?,
        method,
        rtol: c.positive("simulation.rtol", rs.rtol.unwrap_or(d.rtol))?,
        atol: c.positive("simulation.atol", rs.atol.unwrap_or(d.atol))?,
        step_s: rs
            .step
            .map(|s| c.positive("simulation.step", s))
            .transpose()?,
        limit_pitch_deg: c.positive(
            "simulation.limit_pitch_deg",
            rs.limit_pitch_deg.unwrap_or(d.limit_pitch_deg),
        )?,
        limit_tip_deflection: c.positive(
            "simulation.limit_tip_deflection",
            rs.limit_tip_deflection.unwrap_or(aircraft.semi_span_len),
        )?,
        limits: Vec::new(),
    };
    if initial.pitch_deg.abs() >= simulation.limit_pitch_deg {
        return Err(c.invalid(
            "initial.pitch_deg",
            &format!(
                "|pitch_deg| below simulation.limit_pitch_deg = {}",
                simulation.limit_pitch_deg
            ),
            short_number(initial.pitch_deg),
        ));
    }
    if let Some(t) = rs.limit {
        simulation.limits = validate_limits(c, t, plant)?;
    } else if plant.is_paper() {
        // The paper aircraft's two limits act on its outputs of those names.
        simulation.limits = vec![
            ("pitch".into(), simulation.limit_pitch_deg),
            ("tip_deflection".into(), simulation.limit_tip_deflection),
        ];
    }
    check_run_size(c, &simulation)?;
    Ok(simulation)
}

/// `simulation.limit.<name> = value`: a model file's outputs and DOFs by name, each > 0.
fn validate_limits(
    c: &Checker,
    t: toml::Table,
    plant: &Plant,
) -> Result<Vec<(String, f64)>, ScenarioError> {
    if plant.is_paper() {
        return Err(c.invalid(
            "simulation.limit",
            "simulation.limit_pitch_deg / limit_tip_deflection for the paper aircraft (limit.<name> is for model files)",
            "a limit table",
        ));
    }
    let model = &plant.model;
    let names: Vec<String> = model
        .outputs
        .iter()
        .map(|o| o.name.clone())
        .chain(model.dofs.iter().cloned())
        .collect();
    let mut limits = Vec::new();
    for (k, v) in t {
        let key = format!("simulation.limit.{k}");
        if !names.contains(&k) {
            return Err(ScenarioError::Unknown {
                file: c.file.to_path_buf(),
                key,
                expected: clip(&format!(
                    "an output or DOF of the model: {}",
                    names.join(", ")
                )),
            });
        }
        let x = match v {
            toml::Value::Float(x) => x,
            toml::Value::Integer(i) => i as f64,
            other => {
                return Err(c.invalid(
                    &key,
                    "a number > 0 (in the output's unit)",
                    other.type_str(),
                ));
            }
        };
        limits.push((k, c.positive(&key, x)?));
    }
    Ok(limits)
}

/// The output rate, the samples of a run and the rk4 steps per sample within their limits.
fn check_run_size(c: &Checker, simulation: &Simulation) -> Result<(), ScenarioError> {
    if simulation.output_rate_hz > MAX_OUTPUT_RATE_HZ {
        return Err(c.invalid(
            "simulation.output_rate",
            &format!("at most {MAX_OUTPUT_RATE_HZ:e} Hz"),
            simulation.output_rate_hz,
        ));
    }
    let samples = simulation.duration_s * simulation.output_rate_hz;
    if samples > MAX_SAMPLES {
        return Err(c.invalid(
            "simulation.duration",
            &format!(
                "at most {MAX_SAMPLES:e} output samples in a run (duration x output_rate; 24 h at 1 kHz is 8.64e7)"
            ),
            samples,
        ));
    }
    if let Some(h) = simulation.step_s
        && h * MAX_RK4_STEPS_PER_SAMPLE < 1.0 / simulation.output_rate_hz
    {
        return Err(c.invalid(
            "simulation.step",
            &format!(
                "at least 1/{MAX_RK4_STEPS_PER_SAMPLE} of the output interval 1/output_rate = {:e} s",
                1.0 / simulation.output_rate_hz
            ),
            h,
        ));
    }
    Ok(())
}

/// `[detection]`: the growth detector's settings (a window within the run and 1e6 samples).
fn validate_detection(
    c: &Checker,
    rd: RawDetection,
    simulation: &Simulation,
) -> Result<Detection, ScenarioError> {
    let dd = Detection::default();
    Ok(Detection {
        stop_on_growth: rd.stop_on_growth.unwrap_or(dd.stop_on_growth),
        window_s: rd
            .window
            .map(|w| {
                let w = c.positive("detection.window", w)?;
                if w > simulation.duration_s || w * simulation.output_rate_hz > 1e6 {
                    return Err(c.invalid(
                        "detection.window",
                        &format!(
                            "at most the run's duration ({} s) and 1e6 samples",
                            simulation.duration_s
                        ),
                        w,
                    ));
                }
                Ok(w)
            })
            .transpose()?,
        growth_threshold: c.positive(
            "detection.growth_threshold",
            rd.growth_threshold.unwrap_or(dd.growth_threshold),
        )?,
        confirm_windows: match rd.confirm_windows.unwrap_or(dd.confirm_windows) {
            0 => return Err(c.invalid("detection.confirm_windows", "an integer >= 1", 0)),
            n => n,
        },
    })
}

/// The paper aircraft of `[aircraft]` as the model it flies: in Roger form at the flight's
/// density, with the Wagner and Kussner lags under the unsteady theory.
fn paper_plant(
    aircraft: &Aircraft,
    flight: &Flight,
    initial: &Initial,
    units: Units,
    name: &str,
    aero: &crate::aero::Theory,
) -> Plant {
    let model = crate::model::Model::new(aircraft, flight.density);
    let mm = crate::model::paper::to_matrix_model_with(&model, units, name, aero);
    Plant {
        model: std::sync::Arc::new(mm),
        initial: crate::statespace::initial_state(initial, aircraft.semi_span_len)
            .iter()
            .copied()
            .collect(),
        control: None,
    }
}

/// `[aerodynamics]`: theory (`quasi_steady` | `unsteady`), Wagner and Kussner terms as
/// [[A, b], ...] with A > 0, b > 0 (Wagner: sum A < 1, so C(inf) = 1 - sum A > 0).
fn validate_aerodynamics(
    c: &Checker,
    raw: Option<RawAerodynamics>,
    model_file: bool,
) -> Result<(crate::aero::Theory, Option<crate::aero::WagnerFit>), ScenarioError> {
    use crate::aero::{KUSSNER, Theory};
    let Some(r) = raw else {
        return Ok((Theory::QuasiSteady, None));
    };
    let unsteady = match r.theory.as_deref() {
        None | Some("quasi_steady") => false,
        Some("unsteady") => true,
        Some(other) => {
            return Err(c.invalid(
                "aerodynamics.theory",
                "\"quasi_steady\" or \"unsteady\"",
                format!("\"{other}\""),
            ));
        }
    };
    if model_file && (unsteady || r.wagner.is_some() || r.kussner.is_some()) {
        return Err(c.invalid(
            "aerodynamics",
            "no [aerodynamics] with a model file (its lag terms are in the file; [aerodynamics] is the paper aircraft's)",
            "[aerodynamics]",
        ));
    }
    let kussner = lag_terms(
        c,
        unsteady,
        "aerodynamics.kussner",
        r.kussner,
        &KUSSNER,
        false,
    )?;
    let fit_asked = matches!(&r.wagner, Some(toml::Value::String(t)) if t == "fit");
    if !fit_asked && (r.fit_terms.is_some() || r.fit_k_max.is_some()) {
        return Err(c.invalid(
            "aerodynamics.fit_terms",
            "fit_terms and fit_k_max only with wagner = \"fit\"",
            "no fit",
        ));
    }
    let (wagner, fit) = validate_wagner(c, unsteady, r.wagner, r.fit_terms, r.fit_k_max)?;
    Ok((
        if unsteady {
            Theory::Unsteady { wagner, kussner }
        } else {
            Theory::QuasiSteady
        },
        fit,
    ))
}

/// Lag terms `[[A, b], ...]` at `key`, or `default` when not given: 1 to MAX_LAGS pairs, only
/// with the unsteady theory, A > 0 and b > 0, and with `sum_below_1` the amplitudes summing
/// below 1.
fn lag_terms(
    c: &Checker,
    unsteady: bool,
    key: &str,
    v: Option<Vec<[f64; 2]>>,
    default: &[(f64, f64)],
    sum_below_1: bool,
) -> Result<Vec<(f64, f64)>, ScenarioError> {
    let Some(v) = v else {
        return Ok(default.to_vec());
    };
    if !unsteady {
        return Err(c.invalid(key, "terms only with theory = \"unsteady\"", "quasi_steady"));
    }
    if v.is_empty() || v.len() > crate::model::matrices::MAX_LAGS {
        return Err(c.invalid(
            key,
            &format!("1 to {} [A, b] pairs", crate::model::matrices::MAX_LAGS),
            format!("{} pairs", v.len()),
        ));
    }
    for (i, [a, b]) in v.iter().enumerate() {
        if !(a.is_finite() && *a > 0.0 && b.is_finite() && *b > 0.0) {
            return Err(c.invalid(
                &format!("{key}[{i}]"),
                "[A, b] with A > 0 and b > 0 (finite)",
                format!("[{a}, {b}]"),
            ));
        }
    }
    let sum: f64 = v.iter().map(|t| t[0]).sum();
    if sum_below_1 && sum >= 1.0 {
        return Err(c.invalid(
            key,
            "amplitudes summing below 1 (C(inf) = 1 - sum A > 0)",
            sum,
        ));
    }
    Ok(v.into_iter().map(|[a, b]| (a, b)).collect())
}

/// Wagner terms (A_j, b_j) and, with `wagner = "fit"`, the fit they came from.
type WagnerTerms = (Vec<(f64, f64)>, Option<crate::aero::WagnerFit>);

/// `aerodynamics.wagner`: terms, `"fit"` (fitted to Theodorsen's function with `fit_terms`
/// terms up to `fit_k_max`), or R.T. Jones's by default.
fn validate_wagner(
    c: &Checker,
    unsteady: bool,
    wagner: Option<toml::Value>,
    fit_terms: Option<i64>,
    fit_k_max: Option<f64>,
) -> Result<WagnerTerms, ScenarioError> {
    use crate::aero::JONES_WAGNER;
    match wagner {
        Some(toml::Value::String(t)) if t == "fit" => {
            if !unsteady {
                return Err(c.invalid(
                    "aerodynamics.wagner",
                    "terms only with theory = \"unsteady\"",
                    "quasi_steady",
                ));
            }
            let n = fit_terms.unwrap_or(4);
            if !(1..=crate::model::matrices::MAX_LAGS as i64).contains(&n) {
                return Err(c.invalid(
                    "aerodynamics.fit_terms",
                    &format!("an integer from 1 to {}", crate::model::matrices::MAX_LAGS),
                    n,
                ));
            }
            let k_max = c.positive("aerodynamics.fit_k_max", fit_k_max.unwrap_or(1.0))?;
            let f = crate::aero::fit_wagner_cached(n as usize, k_max);
            Ok((f.terms.clone(), Some(f)))
        }
        Some(toml::Value::Array(a)) => {
            let pairs: Result<Vec<[f64; 2]>, _> = toml::Value::Array(a).try_into();
            let pairs = pairs.map_err(|_| {
                c.invalid(
                    "aerodynamics.wagner",
                    "[[A, b], ...] pairs of numbers, or \"fit\"",
                    "another value",
                )
            })?;
            Ok((
                lag_terms(
                    c,
                    unsteady,
                    "aerodynamics.wagner",
                    Some(pairs),
                    &JONES_WAGNER,
                    true,
                )?,
                None,
            ))
        }
        Some(other) => Err(c.invalid(
            "aerodynamics.wagner",
            "[[A, b], ...] pairs of numbers, or \"fit\"",
            other.type_str(),
        )),
        None => Ok((JONES_WAGNER.to_vec(), None)),
    }
}

/// Prefixes a serde error's key with `section.` (for tables deserialized on their own).
fn prefix_key(e: ScenarioError, section: &str) -> ScenarioError {
    let fix = |k: String| {
        if k.is_empty() || k == "." {
            section.to_string()
        } else {
            format!("{section}.{k}")
        }
    };
    match e {
        ScenarioError::Missing { file, key } => ScenarioError::Missing {
            file,
            key: fix(key),
        },
        ScenarioError::Unknown {
            file,
            key,
            expected,
        } => ScenarioError::Unknown {
            file,
            key: fix(key),
            expected,
        },
        ScenarioError::Invalid {
            file,
            key,
            expected,
            found,
        } => ScenarioError::Invalid {
            file,
            key: fix(key),
            expected,
            found,
        },
        other => other,
    }
}

/// Model files read once per process (a sweep instantiates thousands of scenarios), keyed by
/// path, size and modification time so an edited file is read again.
fn load_model_cached(
    path: &Path,
) -> Result<std::sync::Arc<crate::model::matrices::MatrixModel>, ScenarioError> {
    use std::sync::{Arc, Mutex, OnceLock};
    type Key = (PathBuf, u64, Option<std::time::SystemTime>);
    type Entry = (Key, Arc<crate::model::matrices::MatrixModel>);
    static CACHE: OnceLock<Mutex<Vec<Entry>>> = OnceLock::new();
    let meta = std::fs::metadata(path).map_err(|e| ScenarioError::Io {
        file: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let key: Key = (path.to_path_buf(), meta.len(), meta.modified().ok());
    let cache = CACHE.get_or_init(|| Mutex::new(Vec::new()));
    if let Some((_, m)) = cache
        .lock()
        .ok()
        .and_then(|c| c.iter().find(|(k, _)| *k == key).cloned())
    {
        return Ok(m);
    }
    let m = Arc::new(crate::model::matrices::MatrixModel::load(path)?);
    if let Ok(mut c) = cache.lock() {
        if c.len() >= 16 {
            c.remove(0);
        }
        c.push((key, m.clone()));
    }
    Ok(m)
}

fn validate_gust(
    c: &Checker,
    i: usize,
    g: RawGust,
    units: Units,
    flight: &Flight,
) -> Result<Gust, ScenarioError> {
    let gc = GustChecker { c, i };
    let start = c.non_negative(&gc.key("start"), g.start.unwrap_or(0.0))?;
    let duration = g
        .duration
        .map(|d| c.positive(&gc.key("duration"), d))
        .transpose()?;
    let (shape, allowed): (GustShape, &[&str]) = match g.kind.as_str() {
        "one_minus_cosine" => (
            one_minus_cosine(&gc, &g, units, flight)?,
            &["amplitude", "gradient", "fg"],
        ),
        "sharp_edged" => (
            GustShape::SharpEdged {
                amplitude: gc.amplitude(&g.amplitude)?,
                duration,
            },
            &["amplitude", "duration"],
        ),
        "sine" => (
            sine_gust(&gc, &g, duration)?,
            &["amplitude", "frequency", "frequency_end", "duration"],
        ),
        kind @ ("dryden" | "von_karman") => (
            turbulence_gust(&gc, &g, kind == "dryden", units, duration)?,
            &["sigma", "scale_length", "seed", "duration"],
        ),
        "table" => (table_gust(&gc, &g)?, &["file"]),
        other => {
            return Err(c.invalid(
                &gc.key("type"),
                "\"one_minus_cosine\", \"sharp_edged\", \"sine\", \"dryden\", \"von_karman\" or \"table\"",
                format!("\"{other}\""),
            ));
        }
    };
    check_gust_keys(&gc, &g, allowed)?;
    Ok(Gust { start, shape })
}

/// Checks the keys of `gust[i]`.
struct GustChecker<'a> {
    c: &'a Checker<'a>,
    i: usize,
}

impl GustChecker<'_> {
    fn key(&self, k: &str) -> String {
        format!("gust[{}].{k}", self.i)
    }

    /// A number the gust type requires.
    fn number(&self, k: &str, v: Option<f64>) -> Result<f64, ScenarioError> {
        v.ok_or_else(|| self.missing(k))
    }

    fn missing(&self, k: &str) -> ScenarioError {
        ScenarioError::Missing {
            file: self.c.file.to_path_buf(),
            key: self.key(k),
        }
    }

    /// `amplitude` as a velocity [ft/s | m/s] (required).
    fn amplitude(&self, v: &Option<toml::Value>) -> Result<f64, ScenarioError> {
        match v {
            Some(toml::Value::Float(x)) => self.c.finite(&self.key("amplitude"), *x),
            Some(toml::Value::Integer(x)) => Ok(*x as f64),
            Some(other) => {
                Err(self
                    .c
                    .invalid(&self.key("amplitude"), "a velocity [ft/s | m/s]", other))
            }
            None => Err(self.missing("amplitude")),
        }
    }
}

/// `one_minus_cosine`: a gradient H and an amplitude, given or `"cs25"` (the design gust at the
/// flight's altitude, H and the alleviation factor `fg`).
fn one_minus_cosine(
    gc: &GustChecker,
    g: &RawGust,
    units: Units,
    flight: &Flight,
) -> Result<GustShape, ScenarioError> {
    let c = gc.c;
    let gradient = c.positive(&gc.key("gradient"), gc.number("gradient", g.gradient)?)?;
    let amplitude = match &g.amplitude {
        Some(toml::Value::String(s)) if s == "cs25" => {
            let fg = gc.number("fg", g.fg)?;
            if !(fg > 0.0 && fg <= 1.0) {
                return Err(c.invalid(
                    &gc.key("fg"),
                    "a flight profile alleviation factor 0 < fg <= 1",
                    fg,
                ));
            }
            atmosphere::cs25_design_gust(flight.altitude, gradient, fg, flight.density, units)
                .ok_or_else(|| {
                    c.invalid(
                        &gc.key("gradient"),
                        "a gust gradient H within 30 to 350 ft (9 to 107 m)",
                        gradient,
                    )
                })?
        }
        Some(toml::Value::String(s)) => {
            return Err(c.invalid(
                &gc.key("amplitude"),
                "a velocity [ft/s | m/s] or \"cs25\"",
                format!("\"{s}\""),
            ));
        }
        other => gc.amplitude(other)?,
    };
    Ok(GustShape::OneMinusCosine {
        amplitude,
        gradient,
    })
}

/// `sine`: a frequency, swept to `frequency_end` (which needs a duration) if given.
fn sine_gust(
    gc: &GustChecker,
    g: &RawGust,
    duration: Option<f64>,
) -> Result<GustShape, ScenarioError> {
    let c = gc.c;
    let frequency = c.positive(&gc.key("frequency"), gc.number("frequency", g.frequency)?)?;
    let frequency_end = match g.frequency_end {
        Some(fe) => {
            let fe = c.positive(&gc.key("frequency_end"), fe)?;
            if duration.is_none() {
                return Err(gc.missing("duration"));
            }
            fe
        }
        None => frequency,
    };
    Ok(GustShape::Sine {
        amplitude: gc.amplitude(&g.amplitude)?,
        frequency,
        frequency_end,
        duration,
    })
}

/// `dryden` or `von_karman`: an RMS, a scale length (default by units and spectrum), a seed.
fn turbulence_gust(
    gc: &GustChecker,
    g: &RawGust,
    dryden: bool,
    units: Units,
    duration: Option<f64>,
) -> Result<GustShape, ScenarioError> {
    let c = gc.c;
    let sigma = c.positive(&gc.key("sigma"), gc.number("sigma", g.sigma)?)?;
    let scale_length = c.positive(
        &gc.key("scale_length"),
        g.scale_length
            .unwrap_or(default_scale_length(units, dryden)),
    )?;
    let seed = g.seed.unwrap_or(0);
    Ok(if dryden {
        GustShape::Dryden {
            sigma,
            scale_length,
            seed,
            duration,
        }
    } else {
        GustShape::VonKarman {
            sigma,
            scale_length,
            seed,
            duration,
        }
    })
}

/// `table`: a CSV file of (t_s, w_g) rows, relative to the scenario file.
fn table_gust(gc: &GustChecker, g: &RawGust) -> Result<GustShape, ScenarioError> {
    let file = gc.c.file;
    let rel = g.file.clone().ok_or_else(|| gc.missing("file"))?;
    let path = file.parent().unwrap_or(Path::new(".")).join(&rel);
    let (t_s, w) = read_gust_table(&path).map_err(|why| {
        gc.c.invalid(
            &gc.key("file"),
            "a CSV file of t_s, w_g rows with increasing t",
            format!("{}: {why}", path.display()),
        )
    })?;
    Ok(GustShape::Table { file: path, t_s, w })
}

/// Keys that do not belong to this gust type are errors, not silently ignored.
fn check_gust_keys(gc: &GustChecker, g: &RawGust, allowed: &[&str]) -> Result<(), ScenarioError> {
    let present: [(&str, bool); 10] = [
        ("amplitude", g.amplitude.is_some()),
        ("gradient", g.gradient.is_some()),
        ("fg", g.fg.is_some()),
        ("duration", g.duration.is_some()),
        ("frequency", g.frequency.is_some()),
        ("frequency_end", g.frequency_end.is_some()),
        ("sigma", g.sigma.is_some()),
        ("scale_length", g.scale_length.is_some()),
        ("seed", g.seed.is_some()),
        ("file", g.file.is_some()),
    ];
    for (k, is) in present {
        if is && !allowed.contains(&k) {
            return Err(ScenarioError::Unknown {
                file: gc.c.file.to_path_buf(),
                key: gc.key(k),
                expected: format!(
                    "for type = \"{}\" one of `type`, `start`, {}",
                    g.kind,
                    allowed
                        .iter()
                        .map(|a| format!("`{a}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
    }
    Ok(())
}

fn read_gust_table(path: &Path) -> Result<(Vec<f64>, Vec<f64>), String> {
    crate::io::check_regular_input(path)?;
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| e.to_string())?;
    let (mut t, mut w) = (Vec::new(), Vec::new());
    for (n, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| e.to_string())?;
        if rec.len() != 2 {
            return Err(format!(
                "row {}: expected 2 columns (t_s, w_g), found {}",
                n + 1,
                rec.len()
            ));
        }
        let (a, b) = (rec[0].trim().parse::<f64>(), rec[1].trim().parse::<f64>());
        match (a, b) {
            (Ok(a), Ok(b)) if a.is_finite() && b.is_finite() => {
                if t.last().is_some_and(|&l| a <= l) {
                    return Err(format!("row {}: t must increase", n + 1));
                }
                if a < 0.0 {
                    return Err(format!(
                        "row {}: t_s = {a} is before the gust's start (t_s >= 0)",
                        n + 1
                    ));
                }
                t.push(a);
                w.push(b);
            }
            _ if n == 0 => continue, // header row
            _ => return Err(format!("row {}: expected two numbers", n + 1)),
        }
    }
    if t.len() < 2 {
        return Err("fewer than 2 rows".into());
    }
    Ok((t, w))
}

impl Scenario {
    /// The resolved scenario as TOML-like text (for logs and viewers).
    pub fn resolved_text(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("(unprintable: {e})"))
    }
}
