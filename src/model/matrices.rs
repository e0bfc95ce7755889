//! A Roger-form model read from a TOML model file (matrices inline or from NumPy `.npz`).
//!
//! ```text
//! M xi'' + C xi' + K xi = q Q(p) xi + (q / V) Qg(p) w_g,   p = s b_r / V,  q = rho V^2 / 2
//! Q(p)  = A0 + A1 p + A2 p^2 + sum_j L_j p / (p + gamma_j)
//! Qg(p) = G0 + sum_j Lg_j gammag_j / (p + gammag_j)
//! ```
//!
//! At a flight condition this is the [`SecondOrder`] system with M - (rho b_r^2 / 2) A2,
//! C - (rho V b_r / 2) A1, K - q A0, lag rates gamma_j V / b_r and gains q L_j, gust force
//! (q / V) G0 and gust lag gains (q / V) Lg_j.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

use super::{
    Aeroelastic, FlightPoint, GeometryDef, GustLag, MotionLag, OutputAero, OutputDef, SecondOrder,
};
use crate::error::ScenarioError;
use crate::units::Units;

/// Largest model file read [bytes]: a 50-DOF model with several lag matrices inline is ~2 MB.
pub const MAX_FILE_BYTES: u64 = 16 << 20;
/// Largest number of generalized coordinates.
pub const MAX_DOFS: usize = 500;
/// Largest number of lag poles (motion or gust).
pub const MAX_LAGS: usize = 16;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    name: Option<String>,
    description: Option<String>,
    units: Option<String>,
    reference_length: f64,
    reference_speed: Option<f64>,
    dofs: Vec<String>,
    rigid: Option<Vec<String>>,
    mode_labels: Option<Vec<String>>,
    coordinate_channels: Option<bool>,
    structure: RawStructure,
    aero: Option<RawAero>,
    gust: Option<RawGustAero>,
    output: Option<Vec<RawOutput>>,
    control: Option<Vec<RawControl>>,
    geometry: Option<RawGeometry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawControl {
    name: String,
    unit: Option<String>,
    #[serde(rename = "B0")]
    b0: Option<toml::Value>,
    #[serde(rename = "B1")]
    b1: Option<toml::Value>,
    #[serde(rename = "B2")]
    b2: Option<toml::Value>,
    lag: Option<Vec<toml::Value>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStructure {
    mass: toml::Value,
    damping: Option<toml::Value>,
    stiffness: Option<toml::Value>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAero {
    #[serde(rename = "A0")]
    a0: Option<toml::Value>,
    #[serde(rename = "A1")]
    a1: Option<toml::Value>,
    #[serde(rename = "A2")]
    a2: Option<toml::Value>,
    lag_poles: Option<Vec<f64>>,
    lag: Option<Vec<toml::Value>>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGustAero {
    #[serde(rename = "G0")]
    g0: Option<toml::Value>,
    lag_poles: Option<Vec<f64>>,
    lag: Option<Vec<toml::Value>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawOutput {
    name: String,
    unit: Option<String>,
    displacement: Option<toml::Value>,
    velocity: Option<toml::Value>,
    acceleration: Option<toml::Value>,
    velocity_per_speed: Option<toml::Value>,
    #[serde(rename = "A0")]
    a0: Option<toml::Value>,
    #[serde(rename = "A1")]
    a1: Option<toml::Value>,
    #[serde(rename = "A2")]
    a2: Option<toml::Value>,
    lag: Option<Vec<toml::Value>>,
    #[serde(rename = "G0")]
    g0: Option<f64>,
    gust_lag: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGeometry {
    points: toml::Value,
    lines: Option<Vec<[usize; 2]>>,
    shapes: toml::Value,
}

/// A checked model file.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixModel {
    pub source: PathBuf,
    pub name: String,
    pub description: String,
    pub units: Units,
    /// b_r [ft | m], > 0.
    pub reference_length: f64,
    /// [ft/s | m/s], > 0: the file's `reference_speed`, or, for a file without one, the
    /// model's aeroelastic speed scale at the scenario's density
    /// ([`MatrixModel::speed_scale`], then `reference_speed_derived`). None only when neither
    /// exists (no quasi-steady aerodynamic stiffness on a flexible DOF).
    pub reference_speed: Option<f64>,
    /// `reference_speed` was derived from the matrices, not read from the file (it is then not
    /// exported, and the reports say so).
    pub reference_speed_derived: bool,
    /// What the reports call the reference speed: `V_ref`, or `V_DC` for the paper aircraft
    /// (not part of the file format: an exported paper aircraft is a model file).
    pub reference_symbol: &'static str,
    pub dofs: Vec<String>,
    pub rigid: Vec<bool>,
    /// Structural M (symmetric, positive definite), C, K.
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    pub a0: DMatrix<f64>,
    pub a1: DMatrix<f64>,
    pub a2: DMatrix<f64>,
    /// (gamma_j > 0, L_j)
    pub lags: Vec<(f64, DMatrix<f64>)>,
    pub g0: DVector<f64>,
    /// (gammag_j > 0, Lg_j)
    pub gust_lags: Vec<(f64, DVector<f64>)>,
    pub outputs: Vec<OutputDef>,
    pub geometry: Option<GeometryDef>,
    /// Per DOF, the name of a mode it dominates (default: the DOF's name).
    pub mode_labels: Vec<String>,
    /// Whether a run's channels begin with the coordinates and their rates (key
    /// `coordinate_channels`, default true). The paper aircraft says false: its physical outputs
    /// (plunge, pitch, tip deflection and their rates) are those coordinates in units.
    pub coordinate_channels: bool,
    /// Control inputs (`[[control]]`): surfaces a scenario's control law can drive.
    pub controls: Vec<super::ControlDef>,
    /// The terms of a feedback loop closed on the model ([`super::control::close`]); None for
    /// an open-loop model (every model file).
    pub feedback: Option<std::sync::Arc<super::control::Feedback>>,
}

impl MatrixModel {
    /// The model's aeroelastic speed scale at density rho [ft/s | m/s]: V* = sqrt(2 q* / rho),
    /// where q* = 1 / max |mu| over the eigenvalues mu of K_ff^-1 A0_ff, the quasi-steady
    /// aerodynamic stiffness per unit dynamic pressure relative to the structural stiffness on
    /// the flexible DOFs (those not `rigid` and with a stiffness row). At q* the aerodynamic
    /// stiffness q A0 is as large as K in some direction: static divergence when that mu is real
    /// and positive, and the order of the dynamic pressure of coalescence flutter otherwise
    /// (the typical section's torsional divergence speed; V_DC for the paper aircraft's clamped
    /// wing). None when K_ff is singular or A0 does nothing on the flexible DOFs.
    pub fn speed_scale(&self, density: f64) -> Option<f64> {
        let n = self.stiffness.nrows();
        let flex: Vec<usize> = (0..n)
            .filter(|&i| !self.rigid[i] && self.stiffness.row(i).iter().any(|&k| k != 0.0))
            .collect();
        if flex.is_empty() || !(density > 0.0) {
            return None;
        }
        let pick = |m: &DMatrix<f64>| {
            DMatrix::from_fn(flex.len(), flex.len(), |i, j| m[(flex[i], flex[j])])
        };
        let k_inv_a0 = pick(&self.stiffness).lu().solve(&pick(&self.a0))?;
        let mu = crate::linalg::eigenvalues(&k_inv_a0).ok()?;
        let big = mu.iter().map(|m| m.norm()).fold(0.0, f64::max);
        let v = (2.0 / (big * density)).sqrt();
        (big > 0.0 && v.is_finite() && v > 0.0).then_some(v)
    }

    /// A file without `reference_speed` takes [`speed_scale`](Self::speed_scale) at `density`
    /// as its reference speed, so that speed ratios (and the default search ranges, 0.02 .. 3
    /// of it) mean the same for every model.
    pub fn derive_reference_speed(&mut self, density: f64) {
        if self.reference_speed.is_none() || self.reference_speed_derived {
            self.reference_speed = self.speed_scale(density);
            self.reference_speed_derived = self.reference_speed.is_some();
        }
    }

    /// The mass matrix at density rho, M - (rho b_r^2 / 2) A2 (speed-independent).
    pub fn mass_at(&self, density: f64) -> DMatrix<f64> {
        &self.mass - &self.a2 * (0.5 * density * self.reference_length * self.reference_length)
    }

    /// Reads and checks a model file.
    pub fn load(path: &Path) -> Result<MatrixModel, ScenarioError> {
        let io = |message: String| ScenarioError::Io {
            file: path.to_path_buf(),
            message,
        };
        let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
        if !meta.is_file() {
            return Err(io("not a regular file".into()));
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(io(format!(
                "{} bytes: larger than the {} MB limit for a model file (put large matrices in a .npz)",
                meta.len(),
                MAX_FILE_BYTES >> 20
            )));
        }
        let text = std::fs::read_to_string(path).map_err(|e| io(e.to_string()))?;
        Self::from_str(&text, path)
    }

    /// Like [`load`](Self::load), from text; `path` names the file and anchors `.npz` paths.
    pub fn from_str(text: &str, path: &Path) -> Result<MatrixModel, ScenarioError> {
        let table: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| ScenarioError::Syntax {
                    file: path.to_path_buf(),
                    message: crate::error::clip(e.to_string().trim_end()),
                })?;
        let raw: RawModel = serde_path_to_error::deserialize(toml::Value::Table(table))
            .map_err(|e| crate::error::serde_error(path, e))?;
        Loader {
            file: path,
            npz: HashMap::new(),
        }
        .check(raw)
    }
}

/// Resolves matrices (inline or `.npz`) and checks every key.
struct Loader<'a> {
    file: &'a Path,
    npz: HashMap<PathBuf, npyz::npz::NpzArchive<std::io::BufReader<std::fs::File>>>,
}

/// A matrix read from a value: rows x cols, row-major data.
struct Array {
    shape: Vec<usize>,
    data: Vec<f64>,
}

impl Loader<'_> {
    fn invalid(&self, key: &str, expected: &str, found: impl std::fmt::Display) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.to_path_buf(),
            key: key.to_string(),
            expected: expected.to_string(),
            found: crate::error::clip(&found.to_string()),
        }
    }

    /// An array from inline nested TOML arrays or `"FILE.npz:KEY"`.
    fn array(&mut self, key: &str, v: &toml::Value) -> Result<Array, ScenarioError> {
        let a = match v {
            toml::Value::String(s) => self.npz_array(key, s)?,
            toml::Value::Array(_) => {
                let mut shape = Vec::new();
                let mut data = Vec::new();
                nested(v, 0, &mut shape, &mut data).map_err(|why| {
                    self.invalid(
                        key,
                        "nested arrays of numbers with a regular shape, or \"FILE.npz:KEY\"",
                        why,
                    )
                })?;
                Array { shape, data }
            }
            other => {
                return Err(self.invalid(
                    key,
                    "nested arrays of numbers, or \"FILE.npz:KEY\"",
                    other.type_str(),
                ));
            }
        };
        if let Some(i) = a.data.iter().position(|x| !x.is_finite()) {
            return Err(self.invalid(
                key,
                "finite entries",
                format!("{} at flat index {i}", a.data[i]),
            ));
        }
        Ok(a)
    }

    fn npz_array(&mut self, key: &str, spec: &str) -> Result<Array, ScenarioError> {
        let expected = "\"FILE.npz:KEY\" naming an array in a NumPy .npz file (path relative to the model file)";
        let (file, name) = spec
            .rsplit_once(':')
            .ok_or_else(|| self.invalid(key, expected, format!("\"{spec}\"")))?;
        if file.is_empty() || name.is_empty() {
            return Err(self.invalid(key, expected, format!("\"{spec}\"")));
        }
        let path = self.file.parent().unwrap_or(Path::new(".")).join(file);
        if !self.npz.contains_key(&path) {
            crate::io::check_regular_input(&path)
                .map_err(|e| self.invalid(key, expected, format!("{}: {e}", path.display())))?;
            let archive = npyz::npz::NpzArchive::open(&path)
                .map_err(|e| self.invalid(key, expected, format!("{}: {e}", path.display())))?;
            self.npz.insert(path.clone(), archive);
        }
        let file_name = self.file.to_path_buf();
        let Some(archive) = self.npz.get_mut(&path) else {
            return Err(ScenarioError::Io {
                file: path,
                message: "archive not open".into(),
            });
        };
        let names: Vec<String> = archive.array_names().map(String::from).collect();
        if !names.iter().any(|n| n == name) {
            return Err(ScenarioError::Invalid {
                file: file_name,
                key: key.into(),
                expected: format!("an array called `{name}` in {}", path.display()),
                found: crate::error::clip(&format!("arrays {}", names.join(", "))),
            });
        }
        let bad = |why: String| ScenarioError::Invalid {
            file: file_name.clone(),
            key: key.into(),
            expected: expected.into(),
            found: crate::error::clip(&format!("{}:{name}: {why}", path.display())),
        };
        let bytes = npy_bytes(archive, name).map_err(bad)?;
        let npy = npyz::NpyFile::new(&bytes[..]).map_err(|e| bad(e.to_string()))?;
        let shape: Vec<usize> = npy.shape().iter().map(|&d| d as usize).collect();
        let order = npy.order();
        let mut data: Vec<f64> = npy.into_vec::<f64>().map_err(|e| {
            self.invalid(
                key,
                "a float64 array",
                format!("{}:{name}: {e}", path.display()),
            )
        })?;
        if order == npyz::Order::Fortran && shape.len() >= 2 {
            data = fortran_to_c(&data, &shape);
        }
        Ok(Array { shape, data })
    }

    fn matrix(
        &mut self,
        key: &str,
        v: Option<&toml::Value>,
        n: usize,
    ) -> Result<DMatrix<f64>, ScenarioError> {
        let Some(v) = v else {
            return Ok(DMatrix::zeros(n, n));
        };
        let a = self.array(key, v)?;
        if a.shape != [n, n] {
            return Err(self.invalid(
                key,
                &format!("a {n} x {n} matrix (one row and column per DOF)"),
                shape_text(&a.shape),
            ));
        }
        Ok(DMatrix::from_row_slice(n, n, &a.data))
    }

    fn vector(
        &mut self,
        key: &str,
        v: Option<&toml::Value>,
        n: usize,
    ) -> Result<DVector<f64>, ScenarioError> {
        let Some(v) = v else {
            return Ok(DVector::zeros(n));
        };
        let a = self.array(key, v)?;
        if a.shape != [n] {
            return Err(self.invalid(
                key,
                &format!("a vector of {n} numbers (one per DOF)"),
                shape_text(&a.shape),
            ));
        }
        Ok(DVector::from_vec(a.data))
    }

    fn poles(&self, key: &str, p: &[f64]) -> Result<(), ScenarioError> {
        if p.len() > MAX_LAGS {
            return Err(self.invalid(key, &format!("at most {MAX_LAGS} lag poles"), p.len()));
        }
        for (i, &g) in p.iter().enumerate() {
            if !(g.is_finite() && g > 0.0) {
                return Err(self.invalid(
                    &format!("{key}[{i}]"),
                    "a lag pole gamma > 0 (reduced, p = s b_r / V)",
                    g,
                ));
            }
        }
        Ok(())
    }

    /// `section.lag_poles` (checked) paired with `section.lag`, one term each read by `read`.
    fn lag_terms<T>(
        &mut self,
        section: &str,
        expected: &str,
        found: &str,
        poles: Option<Vec<f64>>,
        values: Option<Vec<toml::Value>>,
        read: impl Fn(&mut Self, &str, &toml::Value) -> Result<T, ScenarioError>,
    ) -> Result<Vec<(f64, T)>, ScenarioError> {
        let poles = poles.unwrap_or_default();
        self.poles(&format!("{section}.lag_poles"), &poles)?;
        let values = values.unwrap_or_default();
        if values.len() != poles.len() {
            return Err(self.invalid(
                &format!("{section}.lag"),
                &format!("{expected} ({})", poles.len()),
                format!("{} {found}", values.len()),
            ));
        }
        let mut out = Vec::with_capacity(poles.len());
        for (j, (g, v)) in poles.iter().zip(&values).enumerate() {
            out.push((*g, read(self, &format!("{section}.lag[{j}]"), v)?));
        }
        Ok(out)
    }

    fn check(mut self, raw: RawModel) -> Result<MatrixModel, ScenarioError> {
        let units = self.units_and_scales(&raw)?;
        let b_r = raw.reference_length;
        self.check_dofs(&raw.dofs)?;
        let n = raw.dofs.len();
        let rigid = self.rigid(&raw.rigid.unwrap_or_default(), &raw.dofs)?;
        let mode_labels = self.mode_labels(raw.mode_labels, &raw.dofs)?;
        let structure = self.structure(&raw.structure, n)?;
        let aero = self.aero(raw.aero.unwrap_or_default(), n)?;
        let gust = self.gust(raw.gust.unwrap_or_default(), n)?;
        let lags = (aero.lags.len(), gust.lags.len());
        let outputs = self.outputs(raw.output.unwrap_or_default(), &raw.dofs, lags)?;
        let geometry = match raw.geometry {
            None => None,
            Some(g) => Some(self.geometry(g, n)?),
        };
        let controls = self.controls(
            raw.control.unwrap_or_default(),
            &raw.dofs,
            &outputs,
            aero.lags.len(),
        )?;

        Ok(MatrixModel {
            source: self.file.to_path_buf(),
            name: raw.name.unwrap_or_else(|| {
                self.file
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default()
            }),
            description: raw.description.unwrap_or_default(),
            units,
            reference_length: b_r,
            reference_speed: raw.reference_speed,
            reference_speed_derived: false,
            reference_symbol: "V_ref",
            dofs: raw.dofs,
            rigid,
            mass: structure.mass,
            damping: structure.damping,
            stiffness: structure.stiffness,
            a0: aero.a0,
            a1: aero.a1,
            a2: aero.a2,
            lags: aero.lags,
            g0: gust.g0,
            gust_lags: gust.lags,
            outputs,
            geometry,
            mode_labels,
            coordinate_channels: raw.coordinate_channels.unwrap_or(true),
            controls,
            feedback: None,
        })
    }

    /// The units and the reference length and speed: the checks that come before the DOFs'.
    fn units_and_scales(&self, raw: &RawModel) -> Result<Units, ScenarioError> {
        let units = match raw.units.as_deref() {
            None | Some("us") => Units::Us,
            Some("si") => Units::Si,
            Some(other) => {
                return Err(self.invalid("units", "\"us\" or \"si\"", format!("\"{other}\"")));
            }
        };
        let b_r = raw.reference_length;
        if !(b_r.is_finite() && b_r > 0.0) {
            return Err(self.invalid("reference_length", "a length b_r > 0 [m | ft]", b_r));
        }
        if let Some(v) = raw.reference_speed
            && !(v.is_finite() && v > 0.0)
        {
            return Err(self.invalid("reference_speed", "a speed > 0 [m/s | ft/s]", v));
        }
        Ok(units)
    }

    /// `mode_labels`, one non-empty name per DOF; the DOFs' names where not given.
    fn mode_labels(
        &self,
        labels: Option<Vec<String>>,
        dofs: &[String],
    ) -> Result<Vec<String>, ScenarioError> {
        let n = dofs.len();
        let mode_labels = match labels {
            None => dofs.to_vec(),
            Some(l) if l.len() == n && l.iter().all(|x| !x.trim().is_empty()) => l,
            Some(l) => {
                return Err(self.invalid(
                    "mode_labels",
                    &format!("{n} non-empty names, one per DOF"),
                    format!("{} names", l.len()),
                ));
            }
        };
        Ok(mode_labels)
    }

    /// Every `[[output]]` in order, each checked against those before it (`lags`: as `output`'s).
    fn outputs(
        &mut self,
        raw: Vec<RawOutput>,
        dofs: &[String],
        lags: (usize, usize),
    ) -> Result<Vec<OutputDef>, ScenarioError> {
        let mut outputs: Vec<OutputDef> = Vec::new();
        for (i, o) in raw.into_iter().enumerate() {
            let output = self.output(i, o, dofs, &outputs, lags)?;
            outputs.push(output);
        }
        Ok(outputs)
    }

    /// Every `[[control]]` in order, its name unique among the DOFs, outputs and other controls.
    fn controls(
        &mut self,
        raw: Vec<RawControl>,
        dofs: &[String],
        outputs: &[OutputDef],
        lags: usize,
    ) -> Result<Vec<super::ControlDef>, ScenarioError> {
        let n = dofs.len();
        let mut controls: Vec<super::ControlDef> = Vec::new();
        for (i, c) in raw.into_iter().enumerate() {
            let control = self.control(i, c, n, lags)?;
            let taken = dofs.contains(&control.name)
                || outputs.iter().any(|o| o.name == control.name)
                || controls.iter().any(|o| o.name == control.name);
            if taken {
                return Err(self.invalid(
                    &format!("control[{i}].name"),
                    "a name no DOF, output or other control has",
                    format!("\"{}\"", control.name),
                ));
            }
            controls.push(control);
        }
        Ok(controls)
    }

    /// `[[control]]` number `i`: a name, a unit and the Roger columns B0, B1, B2 (n each) and
    /// one lag column per motion lag pole; at least one column not zero.
    fn control(
        &mut self,
        i: usize,
        c: RawControl,
        n: usize,
        lags: usize,
    ) -> Result<super::ControlDef, ScenarioError> {
        let key = |k: &str| format!("control[{i}].{k}");
        if !valid_name(&c.name) || c.name.ends_with("_rate") || c.name.ends_with("_command") {
            return Err(self.invalid(
                &key("name"),
                "a name of letters, digits and _, not ending in `_rate` or `_command` (it names the surface's channels)",
                format!("\"{}\"", c.name),
            ));
        }
        let unit = c.unit.unwrap_or_else(|| "rad".into());
        if unit.trim().is_empty() {
            return Err(self.invalid(&key("unit"), "a unit text such as \"rad\"", "\"\""));
        }
        let b0 = self.vector(&key("B0"), c.b0.as_ref(), n)?;
        let b1 = self.vector(&key("B1"), c.b1.as_ref(), n)?;
        let b2 = self.vector(&key("B2"), c.b2.as_ref(), n)?;
        let raw_lags = c.lag.unwrap_or_default();
        if !raw_lags.is_empty() && raw_lags.len() != lags {
            return Err(self.invalid(
                &key("lag"),
                &format!("one column per motion lag pole ({lags}), or none"),
                format!("{} columns", raw_lags.len()),
            ));
        }
        let mut lag_cols = Vec::with_capacity(raw_lags.len());
        for (j, v) in raw_lags.iter().enumerate() {
            lag_cols.push(self.vector(&key(&format!("lag[{j}]")), Some(v), n)?);
        }
        let control = super::ControlDef {
            name: c.name,
            unit,
            b0,
            b1,
            b2,
            lags: lag_cols,
        };
        if control.b0.iter().all(|x| *x == 0.0) && control.is_static() {
            return Err(self.invalid(
                &key("B0"),
                "a control with a force: B0, B1, B2 or a lag column not all zero",
                "no non-zero column",
            ));
        }
        Ok(control)
    }

    /// `dofs`: 1 to [`MAX_DOFS`] distinct names, none ending in `_rate`.
    fn check_dofs(&self, dofs: &[String]) -> Result<(), ScenarioError> {
        let n = dofs.len();
        if n == 0 || n > MAX_DOFS {
            return Err(self.invalid("dofs", &format!("1 to {MAX_DOFS} coordinate names"), n));
        }
        for (i, d) in dofs.iter().enumerate() {
            if !valid_name(d) {
                return Err(self.invalid(
                    &format!("dofs[{i}]"),
                    "a name of letters, digits and _ (it names outputs and [initial] keys)",
                    format!("\"{d}\""),
                ));
            }
            if dofs[..i].contains(d) {
                return Err(self.invalid(
                    &format!("dofs[{i}]"),
                    "distinct names",
                    format!("\"{d}\" twice"),
                ));
            }
            if d.ends_with("_rate") {
                return Err(self.invalid(
                    &format!("dofs[{i}]"),
                    "a name not ending in `_rate` (reserved for [initial] rates)",
                    format!("\"{d}\""),
                ));
            }
        }
        Ok(())
    }

    /// Per DOF, whether `rigid` names it.
    fn rigid(&self, rigid: &[String], dofs: &[String]) -> Result<Vec<bool>, ScenarioError> {
        let mut out = vec![false; dofs.len()];
        for (i, r) in rigid.iter().enumerate() {
            let j = dofs.iter().position(|d| d == r).ok_or_else(|| {
                self.invalid(
                    &format!("rigid[{i}]"),
                    &format!("one of the dofs ({})", dofs.join(", ")),
                    format!("\"{r}\""),
                )
            })?;
            out[j] = true;
        }
        Ok(out)
    }

    /// `[structure]`: M symmetric and positive definite; C and K zero when not given.
    fn structure(&mut self, s: &RawStructure, n: usize) -> Result<Structure, ScenarioError> {
        let mass = self.matrix("structure.mass", Some(&s.mass), n)?;
        let asym = (&mass - mass.transpose()).amax();
        if asym > 1e-12 * mass.amax().max(f64::MIN_POSITIVE) {
            return Err(self.invalid(
                "structure.mass",
                "a symmetric matrix",
                format!("max |M - M^T| = {asym:e}"),
            ));
        }
        if mass.clone().cholesky().is_none() {
            return Err(self.invalid(
                "structure.mass",
                "a positive-definite matrix",
                format!("eigenvalues {}", eig_text(&mass)),
            ));
        }
        Ok(Structure {
            mass,
            damping: self.matrix("structure.damping", s.damping.as_ref(), n)?,
            stiffness: self.matrix("structure.stiffness", s.stiffness.as_ref(), n)?,
        })
    }

    /// `[aero]`: A0, A1, A2 (zero when not given) and one n x n matrix per lag pole.
    fn aero(&mut self, aero: RawAero, n: usize) -> Result<AeroMatrices, ScenarioError> {
        Ok(AeroMatrices {
            a0: self.matrix("aero.A0", aero.a0.as_ref(), n)?,
            a1: self.matrix("aero.A1", aero.a1.as_ref(), n)?,
            a2: self.matrix("aero.A2", aero.a2.as_ref(), n)?,
            lags: self.lag_terms(
                "aero",
                "one n x n matrix per lag pole",
                "matrices",
                aero.lag_poles,
                aero.lag,
                |l, key, v| l.matrix(key, Some(v), n),
            )?,
        })
    }

    /// `[gust]`: G0 (zero when not given) and one n-vector per gust lag pole.
    fn gust(&mut self, gust: RawGustAero, n: usize) -> Result<GustForce, ScenarioError> {
        Ok(GustForce {
            g0: self.vector("gust.G0", gust.g0.as_ref(), n)?,
            lags: self.lag_terms(
                "gust",
                "one n-vector per gust lag pole",
                "vectors",
                gust.lag_poles,
                gust.lag,
                |l, key, v| l.vector(key, Some(v), n),
            )?,
        })
    }

    /// `output[i]`, after the outputs `earlier`: its name, its rows on the coordinates and their
    /// rates, and its aerodynamic rows with `lags` = (motion, gust) lag poles of the model.
    fn output(
        &mut self,
        i: usize,
        o: RawOutput,
        dofs: &[String],
        earlier: &[OutputDef],
        lags: (usize, usize),
    ) -> Result<OutputDef, ScenarioError> {
        let n = dofs.len();
        let key = |k: &str| format!("output[{i}].{k}");
        if !valid_name(&o.name) {
            return Err(self.invalid(
                &key("name"),
                "a name of letters, digits and _",
                format!("\"{}\"", o.name),
            ));
        }
        if dofs.contains(&o.name)
            || earlier.iter().any(|p| p.name == o.name)
            || o.name == "gust"
            || o.name.ends_with("_rate") && dofs.iter().any(|d| format!("{d}_rate") == o.name)
        {
            return Err(self.invalid(
                &key("name"),
                "a name distinct from the DOFs, their rates, `gust` and the other outputs",
                format!("\"{}\"", o.name),
            ));
        }
        let has_aero = o.a0.is_some()
            || o.a1.is_some()
            || o.a2.is_some()
            || o.lag.is_some()
            || o.g0.is_some()
            || o.gust_lag.is_some();
        if o.displacement.is_none()
            && o.velocity.is_none()
            && o.acceleration.is_none()
            && o.velocity_per_speed.is_none()
            && !has_aero
        {
            return Err(ScenarioError::Missing {
                file: self.file.to_path_buf(),
                key: key("displacement"),
            });
        }
        let aero = if has_aero {
            Some(self.output_aero(i, &o, n, lags)?)
        } else {
            None
        };
        Ok(OutputDef {
            displacement: self.vector(&key("displacement"), o.displacement.as_ref(), n)?,
            velocity: self.vector(&key("velocity"), o.velocity.as_ref(), n)?,
            acceleration: self.vector(&key("acceleration"), o.acceleration.as_ref(), n)?,
            velocity_per_speed: self.vector(
                &key("velocity_per_speed"),
                o.velocity_per_speed.as_ref(),
                n,
            )?,
            aero,
            unit: o.unit.unwrap_or_default(),
            name: o.name,
        })
    }

    /// `output[i]`'s aerodynamic rows: A0, A1, A2, one row per motion lag pole and one number
    /// per gust lag pole of `lags` (omitted: zero), and G0.
    fn output_aero(
        &mut self,
        i: usize,
        o: &RawOutput,
        n: usize,
        (lags, gust_lags): (usize, usize),
    ) -> Result<OutputAero, ScenarioError> {
        let key = |k: &str| format!("output[{i}].{k}");
        // Omitted lag rows are zero, like every other row; a list must have one per pole.
        let lag = o
            .lag
            .clone()
            .unwrap_or_else(|| vec![toml::Value::Array(vec![toml::Value::Float(0.0); n]); lags]);
        if lag.len() != lags {
            return Err(self.invalid(
                &key("lag"),
                &format!("one n-vector per aero lag pole ({lags})"),
                format!("{} vectors", lag.len()),
            ));
        }
        let lag = lag
            .iter()
            .enumerate()
            .map(|(j, v)| self.vector(&key(&format!("lag[{j}]")), Some(v), n))
            .collect::<Result<Vec<_>, _>>()?;
        let gust_lag = o.gust_lag.clone().unwrap_or_else(|| vec![0.0; gust_lags]);
        if gust_lag.len() != gust_lags {
            return Err(self.invalid(
                &key("gust_lag"),
                &format!("one number per gust lag pole ({gust_lags})"),
                format!("{} numbers", gust_lag.len()),
            ));
        }
        let g0 = o.g0.unwrap_or(0.0);
        if let Some(x) = std::iter::once(g0)
            .chain(gust_lag.iter().copied())
            .find(|x| !x.is_finite())
        {
            return Err(self.invalid(&key("G0"), "finite numbers (G0 and gust_lag)", x));
        }
        Ok(OutputAero {
            a0: self.vector(&key("A0"), o.a0.as_ref(), n)?,
            a1: self.vector(&key("A1"), o.a1.as_ref(), n)?,
            a2: self.vector(&key("A2"), o.a2.as_ref(), n)?,
            lags: lag,
            g0,
            gust_lags: gust_lag,
        })
    }

    /// `[geometry]`: points, lines between them, and per DOF each point's displacement.
    fn geometry(&mut self, g: RawGeometry, n: usize) -> Result<GeometryDef, ScenarioError> {
        let p = self.array("geometry.points", &g.points)?;
        if p.shape.len() != 2 || p.shape[1] != 3 || p.shape[0] == 0 {
            return Err(self.invalid(
                "geometry.points",
                "a list of [x, y, z] points",
                shape_text(&p.shape),
            ));
        }
        let np = p.shape[0];
        let points: Vec<[f64; 3]> = p.data.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        let lines = g.lines.unwrap_or_default();
        if let Some((i, l)) = lines
            .iter()
            .enumerate()
            .find(|(_, l)| l[0] >= np || l[1] >= np)
        {
            return Err(self.invalid(
                &format!("geometry.lines[{i}]"),
                &format!("point indices below {np}"),
                format!("{l:?}"),
            ));
        }
        let s = self.array("geometry.shapes", &g.shapes)?;
        if s.shape != [n, np, 3] {
            return Err(self.invalid(
                "geometry.shapes",
                &format!("{n} x {np} x 3 (per DOF, each point's displacement per unit coordinate)"),
                shape_text(&s.shape),
            ));
        }
        let shapes = s
            .data
            .chunks(np * 3)
            .map(|c| DMatrix::from_row_slice(np, 3, c))
            .collect();
        Ok(GeometryDef {
            points,
            lines,
            shapes,
        })
    }
}

/// `[structure]` checked.
struct Structure {
    mass: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
}

/// `[aero]` checked: A0, A1, A2 and the (gamma_j, L_j).
struct AeroMatrices {
    a0: DMatrix<f64>,
    a1: DMatrix<f64>,
    a2: DMatrix<f64>,
    lags: Vec<(f64, DMatrix<f64>)>,
}

/// `[gust]` checked: G0 and the (gammag_j, Lg_j).
struct GustForce {
    g0: DVector<f64>,
    lags: Vec<(f64, DVector<f64>)>,
}

/// Most entries an array in a .npz may declare (8 MB of float64): checked from its .npy header,
/// before the data are inflated.
pub const MAX_NPZ_ELEMENTS: usize = 4 * MAX_DOFS * MAX_DOFS;
/// Longest .npy header read [bytes], and its deepest nesting of brackets: a float64 array's
/// header nests 2 deep; the header parser takes exponential time in the depth.
const MAX_NPY_HEADER: usize = 1 << 16;
const MAX_NPY_DEPTH: usize = 4;

/// The whole .npy entry `name` of `archive`, checked as it is read: the header's length and
/// nesting, its declared shape against [`MAX_NPZ_ELEMENTS`] before any data, no data past the
/// shape, and the entry's CRC-32 (checked at its end, which reading only the declared data
/// never reaches). Errors say what is wrong.
fn npy_bytes(
    archive: &mut npyz::npz::NpzArchive<std::io::BufReader<std::fs::File>>,
    name: &str,
) -> Result<Vec<u8>, String> {
    use std::io::Read as _;
    let mut f = archive
        .zip_archive()
        .by_name(&npyz::npz::file_name_from_array_name(name))
        .map_err(|e| e.to_string())?;
    let mut bytes = vec![0u8; 8];
    let eof = |e: std::io::Error| format!("not a .npy array: {e}");
    f.read_exact(&mut bytes).map_err(eof)?;
    if &bytes[..6] != b"\x93NUMPY" {
        return Err("not a .npy array (no NUMPY magic)".into());
    }
    let len = if bytes[6] == 1 {
        let mut l = [0u8; 2];
        f.read_exact(&mut l).map_err(eof)?;
        bytes.extend_from_slice(&l);
        u16::from_le_bytes(l) as usize
    } else {
        let mut l = [0u8; 4];
        f.read_exact(&mut l).map_err(eof)?;
        bytes.extend_from_slice(&l);
        u32::from_le_bytes(l) as usize
    };
    if len > MAX_NPY_HEADER {
        return Err(format!(
            "a .npy header of {len} bytes (at most {MAX_NPY_HEADER})"
        ));
    }
    let start = bytes.len();
    bytes.resize(start + len, 0);
    f.read_exact(&mut bytes[start..]).map_err(eof)?;
    let mut depth = 0usize;
    for &b in &bytes[start..] {
        match b {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if depth > MAX_NPY_DEPTH {
            return Err(format!(
                "a .npy header nested more than {MAX_NPY_DEPTH} deep (a float64 array's nests 2)"
            ));
        }
    }
    let header = npyz::NpyFile::new(&bytes[..]).map_err(|e| e.to_string())?;
    let shape = header.shape().to_vec();
    let elements = shape
        .iter()
        .try_fold(1u64, |n, &d| n.checked_mul(d))
        .filter(|&n| n <= MAX_NPZ_ELEMENTS as u64)
        .ok_or_else(|| {
            format!(
                "shape {} declares more than {MAX_NPZ_ELEMENTS} entries",
                shape_text(&shape.iter().map(|&d| d as usize).collect::<Vec<_>>())
            )
        })?;
    drop(header);
    let data = elements * 8;
    let got = f
        .by_ref()
        .take(data + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("corrupt ({e}); numpy refuses it too"))?;
    if got as u64 > data {
        return Err(format!(
            "more data than its shape {} holds",
            shape_text(&shape.iter().map(|&d| d as usize).collect::<Vec<_>>())
        ));
    }
    Ok(bytes)
}

pub(crate) fn valid_name(s: &str) -> bool {
    !s.is_empty()
        && s.len() <= 64
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !s.starts_with(|c: char| c.is_ascii_digit())
}

fn shape_text(shape: &[usize]) -> String {
    if shape.is_empty() {
        "a scalar".into()
    } else {
        shape
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(" x ")
    }
}

fn eig_text(m: &DMatrix<f64>) -> String {
    let ev = m.clone().symmetric_eigenvalues();
    ev.iter()
        .take(6)
        .map(|e| format!("{e:.4e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Flattens nested TOML arrays (row-major), recording the shape; ragged or non-numeric is an error.
fn nested(
    v: &toml::Value,
    depth: usize,
    shape: &mut Vec<usize>,
    out: &mut Vec<f64>,
) -> Result<(), String> {
    match v {
        toml::Value::Array(items) => {
            if depth > 3 {
                return Err("more than 3 levels of nesting".into());
            }
            if shape.len() == depth {
                shape.push(items.len());
            } else if shape.len() < depth || shape[depth] != items.len() {
                return Err(format!(
                    "ragged: a row of {} where others have {}",
                    items.len(),
                    shape.get(depth).copied().unwrap_or(0)
                ));
            }
            for it in items {
                nested(it, depth + 1, shape, out)?;
            }
            Ok(())
        }
        toml::Value::Float(x) if shape.len() == depth => {
            out.push(*x);
            Ok(())
        }
        toml::Value::Integer(x) if shape.len() == depth => {
            out.push(*x as f64);
            Ok(())
        }
        toml::Value::Float(_) | toml::Value::Integer(_) => {
            Err("ragged: a number where a row was expected".into())
        }
        other => Err(format!(
            "a {} where a number was expected",
            other.type_str()
        )),
    }
}

/// Column-major (Fortran order) data of `shape` to row-major.
fn fortran_to_c(data: &[f64], shape: &[usize]) -> Vec<f64> {
    let total: usize = shape.iter().product();
    let mut out = vec![0.0; total];
    let mut idx = vec![0usize; shape.len()];
    for (f, &x) in data.iter().enumerate().take(total) {
        // idx from the Fortran flat index f (first index fastest).
        let mut r = f;
        for (d, n) in shape.iter().enumerate() {
            idx[d] = r % n;
            r /= n;
        }
        let c = idx
            .iter()
            .zip(shape)
            .fold(0usize, |acc, (i, n)| acc * n + i);
        out[c] = x;
    }
    out
}

impl Aeroelastic for MatrixModel {
    fn name(&self) -> &str {
        &self.name
    }
    fn units(&self) -> Units {
        self.units
    }
    fn dofs(&self) -> &[String] {
        &self.dofs
    }
    fn rigid(&self) -> &[bool] {
        &self.rigid
    }
    fn mode_labels(&self) -> &[String] {
        &self.mode_labels
    }
    fn reference_speed(&self) -> Option<f64> {
        self.reference_speed
    }
    fn reference_symbol(&self) -> &str {
        self.reference_symbol
    }
    fn reference_speed_derived(&self) -> bool {
        self.reference_speed_derived
    }
    fn reference_length(&self) -> f64 {
        self.reference_length
    }
    fn second_order(&self, f: &FlightPoint) -> SecondOrder {
        let n = self.mass.nrows();
        let mut out = SecondOrder {
            m: DMatrix::zeros(n, n),
            c: DMatrix::zeros(n, n),
            k: DMatrix::zeros(n, n),
            lags: self
                .lags
                .iter()
                .map(|_| MotionLag {
                    rate_1_s: 0.0,
                    gain: DMatrix::zeros(n, n),
                })
                .collect(),
            gust: DVector::zeros(n),
            gust_lags: self
                .gust_lags
                .iter()
                .map(|_| GustLag {
                    rate_1_s: 0.0,
                    gain: DVector::zeros(n),
                })
                .collect(),
            speed: f.speed,
        };
        self.second_order_into(f, &mut out);
        out
    }
    /// M - (rho b_r^2/2) A2, C - (rho V b_r/2) A1, K - q A0, q L_j, (q/V) G0, (q/V) Lg_j, in
    /// place (the same numbers as [`Self::mass_at`] for M).
    fn second_order_into(&self, f: &FlightPoint, out: &mut SecondOrder) {
        let n = self.mass.nrows();
        if out.m.nrows() != n
            || out.lags.len() != self.lags.len()
            || out.gust_lags.len() != self.gust_lags.len()
        {
            *out = self.second_order(f);
            return;
        }
        let (v, rho, b) = (f.speed, f.density, self.reference_length);
        let q = 0.5 * rho * v * v;
        let (xm, xc) = (0.5 * rho * b * b, 0.5 * rho * v * b);
        let fill = |o: &mut DMatrix<f64>, base: &DMatrix<f64>, aero: &DMatrix<f64>, x: f64| {
            for ((o, b), a) in o.iter_mut().zip(base.iter()).zip(aero.iter()) {
                *o = b - a * x;
            }
        };
        fill(&mut out.m, &self.mass, &self.a2, xm);
        fill(&mut out.c, &self.damping, &self.a1, xc);
        fill(&mut out.k, &self.stiffness, &self.a0, q);
        for (o, (g, l)) in out.lags.iter_mut().zip(&self.lags) {
            o.rate_1_s = g * v / b;
            for (o, l) in o.gain.iter_mut().zip(l.iter()) {
                *o = l * q;
            }
        }
        for (o, g) in out.gust.iter_mut().zip(self.g0.iter()) {
            *o = g * (q / v);
        }
        for (o, (g, l)) in out.gust_lags.iter_mut().zip(&self.gust_lags) {
            o.rate_1_s = g * v / b;
            for (o, l) in o.gain.iter_mut().zip(l.iter()) {
                *o = l * (q / v);
            }
        }
        out.speed = v;
        if let Some(fb) = &self.feedback {
            fb.apply(f, b, out);
        }
    }
    fn outputs(&self) -> &[OutputDef] {
        &self.outputs
    }
    fn geometry(&self) -> Option<&GeometryDef> {
        self.geometry.as_ref()
    }
    fn motion_lags(&self) -> usize {
        self.lags.len()
    }
    fn gust_lags(&self) -> usize {
        self.gust_lags.len()
    }
}

/// Writes a model as a model file: matrices inline, or into `npz` (path as written in the TOML,
/// relative to the model file) when given. Numbers are written in shortest round-trip form, so
/// reading the file back gives the same bits.
pub fn to_toml(m: &MatrixModel, npz: Option<(&Path, &str)>) -> Result<String, std::io::Error> {
    if m.feedback.is_some() {
        return Err(std::io::Error::other(
            "a model with a closed control loop has no model-file form (its feedback terms are not Roger form): write the open loop",
        ));
    }
    let mut w = TomlWriter {
        s: String::new(),
        npz: match npz {
            Some((path, rel)) => Some((npyz::npz::NpzWriter::create(path)?, rel)),
            None => None,
        },
        n: m.dofs.len() as u64,
    };
    w.header(m);
    w.structure(m)?;
    w.aero(m)?;
    w.gust(m)?;
    for o in &m.outputs {
        w.output(o);
    }
    for c in &m.controls {
        w.control(c)?;
    }
    if let Some(g) = &m.geometry {
        w.geometry(g)?;
    }
    if let Some((mut writer, _)) = w.npz {
        use std::io::Write as _;
        let mut f = writer
            .zip_writer()
            .finish()
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        f.flush()?;
    }
    Ok(w.s)
}

/// A TOML string.
fn toml_str(t: &str) -> String {
    toml::Value::String(t.to_string()).to_string()
}

/// A number in shortest round-trip form (-0 as 0).
fn toml_num(x: f64) -> String {
    format!("{:?}", x + 0.0)
}

fn vec_text(v: &[f64]) -> String {
    format!(
        "[{}]",
        v.iter()
            .map(|x| toml_num(*x))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// A matrix inline, one row per line.
fn mat_text(m: &DMatrix<f64>) -> String {
    let rows: Vec<String> = (0..m.nrows())
        .map(|i| vec_text(&m.row(i).iter().copied().collect::<Vec<_>>()))
        .collect();
    format!("[\n  {},\n]", rows.join(",\n  "))
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|i| m.row(i).iter().copied().collect::<Vec<_>>())
        .collect()
}

/// The model file's text as it is written, table by table, and the `.npz` archive (with the
/// path the TOML names it by) its arrays go to when there is one.
struct TomlWriter<'a> {
    s: String,
    npz: Option<(
        npyz::npz::NpzWriter<std::io::BufWriter<std::fs::File>>,
        &'a str,
    )>,
    /// DOFs.
    n: u64,
}

impl TomlWriter<'_> {
    /// An array's value: `inline`, or with an archive `"FILE.npz:KEY"` once written there.
    fn put(
        &mut self,
        key: &str,
        shape: &[u64],
        data: Vec<f64>,
        inline: String,
    ) -> Result<String, std::io::Error> {
        match &mut self.npz {
            Some((w, rel)) => {
                use npyz::WriterBuilder;
                let mut a = w
                    .array::<f64>(key, Default::default())?
                    .default_dtype()
                    .shape(shape)
                    .begin_nd()?;
                a.extend(data)?;
                a.finish()?;
                Ok(toml_str(&format!("{rel}:{key}")))
            }
            None => Ok(inline),
        }
    }

    /// An n x n matrix's value.
    fn mat(&mut self, key: &str, mm: &DMatrix<f64>) -> Result<String, std::io::Error> {
        let n = self.n;
        self.put(key, &[n, n], row_major(mm), mat_text(mm))
    }

    /// An n-vector's value.
    fn vect(&mut self, key: &str, v: &DVector<f64>) -> Result<String, std::io::Error> {
        let n = self.n;
        self.put(
            key,
            &[n],
            v.iter().copied().collect(),
            vec_text(v.as_slice()),
        )
    }

    /// The top-level keys: name, description, units, reference length and speed, DOFs.
    fn header(&mut self, m: &MatrixModel) {
        use std::fmt::Write as _;
        let s = &mut self.s;
        let q = toml_str;
        let _ = writeln!(
            s,
            "# flexfly model file (Roger form); see scenarios/README.md"
        );
        let _ = writeln!(s, "name = {}", q(&m.name));
        if !m.description.is_empty() {
            let _ = writeln!(s, "description = {}", q(&m.description));
        }
        let _ = writeln!(
            s,
            "units = {}",
            q(if m.units == Units::Si { "si" } else { "us" })
        );
        let _ = writeln!(s, "reference_length = {}", toml_num(m.reference_length));
        if let Some(v) = m.reference_speed.filter(|_| !m.reference_speed_derived) {
            let _ = writeln!(s, "reference_speed = {}", toml_num(v));
        }
        let _ = writeln!(
            s,
            "dofs = [{}]",
            m.dofs.iter().map(|d| q(d)).collect::<Vec<_>>().join(", ")
        );
        let rigid: Vec<String> = m
            .dofs
            .iter()
            .zip(&m.rigid)
            .filter(|(_, r)| **r)
            .map(|(d, _)| q(d))
            .collect();
        if !rigid.is_empty() {
            let _ = writeln!(s, "rigid = [{}]", rigid.join(", "));
        }
        if m.mode_labels != m.dofs {
            let _ = writeln!(
                s,
                "mode_labels = [{}]",
                m.mode_labels
                    .iter()
                    .map(|d| q(d))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        if !m.coordinate_channels {
            let _ = writeln!(s, "coordinate_channels = false");
        }
    }

    /// `[structure]`: M, C, K.
    fn structure(&mut self, m: &MatrixModel) -> Result<(), std::io::Error> {
        use std::fmt::Write as _;
        let _ = writeln!(self.s, "\n[structure]");
        for (k, key, mm) in [
            ("mass", "M", &m.mass),
            ("damping", "C", &m.damping),
            ("stiffness", "K", &m.stiffness),
        ] {
            let value = self.mat(key, mm)?;
            let _ = writeln!(self.s, "{k} = {value}");
        }
        Ok(())
    }

    /// `[aero]`: A0, A1, A2, the lag poles and their matrices.
    fn aero(&mut self, m: &MatrixModel) -> Result<(), std::io::Error> {
        use std::fmt::Write as _;
        let _ = writeln!(self.s, "\n[aero]");
        for (key, mm) in [("A0", &m.a0), ("A1", &m.a1), ("A2", &m.a2)] {
            let value = self.mat(key, mm)?;
            let _ = writeln!(self.s, "{key} = {value}");
        }
        if !m.lags.is_empty() {
            let _ = writeln!(
                self.s,
                "lag_poles = {}",
                vec_text(&m.lags.iter().map(|l| l.0).collect::<Vec<_>>())
            );
            let mut ls = Vec::new();
            for (j, (_, l)) in m.lags.iter().enumerate() {
                ls.push(self.mat(&format!("L{}", j + 1), l)?);
            }
            let _ = writeln!(self.s, "lag = [{}]", ls.join(", "));
        }
        Ok(())
    }

    /// `[gust]`: G0, the gust lag poles and vectors.
    fn gust(&mut self, m: &MatrixModel) -> Result<(), std::io::Error> {
        use std::fmt::Write as _;
        let g0 = self.vect("G0", &m.g0)?;
        let _ = writeln!(self.s, "\n[gust]\nG0 = {g0}");
        if !m.gust_lags.is_empty() {
            let _ = writeln!(
                self.s,
                "lag_poles = {}",
                vec_text(&m.gust_lags.iter().map(|l| l.0).collect::<Vec<_>>())
            );
            let mut ls = Vec::new();
            for (j, (_, l)) in m.gust_lags.iter().enumerate() {
                ls.push(self.vect(&format!("Lg{}", j + 1), l)?);
            }
            let _ = writeln!(self.s, "lag = [{}]", ls.join(", "));
        }
        Ok(())
    }

    /// One `[[output]]` table (always inline): its non-zero motion rows and its aerodynamic
    /// rows.
    fn control(&mut self, c: &super::ControlDef) -> Result<(), std::io::Error> {
        use std::fmt::Write as _;
        let mut text = format!(
            "\n[[control]]\nname = {}\nunit = {}\n",
            toml_str(&c.name),
            toml_str(&c.unit)
        );
        for (k, v) in [("B0", &c.b0), ("B1", &c.b1), ("B2", &c.b2)] {
            if v.iter().any(|x| *x != 0.0) {
                let value = self.vect(&format!("control_{}_{k}", c.name), v)?;
                let _ = writeln!(text, "{k} = {value}");
            }
        }
        if !c.lags.is_empty() {
            let mut cols = Vec::with_capacity(c.lags.len());
            for (j, l) in c.lags.iter().enumerate() {
                cols.push(self.vect(&format!("control_{}_lag{j}", c.name), l)?);
            }
            let _ = writeln!(text, "lag = [{}]", cols.join(", "));
        }
        self.s.push_str(&text);
        Ok(())
    }

    fn output(&mut self, o: &OutputDef) {
        use std::fmt::Write as _;
        let s = &mut self.s;
        let _ = writeln!(
            s,
            "\n[[output]]\nname = {}\nunit = {}",
            toml_str(&o.name),
            toml_str(&o.unit)
        );
        for (k, v) in [
            ("displacement", &o.displacement),
            ("velocity", &o.velocity),
            ("acceleration", &o.acceleration),
            ("velocity_per_speed", &o.velocity_per_speed),
        ] {
            if v.iter().any(|x| *x != 0.0) {
                let _ = writeln!(s, "{k} = {}", vec_text(v.as_slice()));
            }
        }
        if let Some(a) = &o.aero {
            for (k, v) in [("A0", &a.a0), ("A1", &a.a1), ("A2", &a.a2)] {
                let _ = writeln!(s, "{k} = {}", vec_text(v.as_slice()));
            }
            if !a.lags.is_empty() {
                let _ = writeln!(
                    s,
                    "lag = [{}]",
                    a.lags
                        .iter()
                        .map(|l| vec_text(l.as_slice()))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
            let _ = writeln!(s, "G0 = {}", toml_num(a.g0));
            if !a.gust_lags.is_empty() {
                let _ = writeln!(s, "gust_lag = {}", vec_text(&a.gust_lags));
            }
        }
    }

    /// `[geometry]`: points and lines inline, the shapes inline or in the archive.
    fn geometry(&mut self, g: &GeometryDef) -> Result<(), std::io::Error> {
        use std::fmt::Write as _;
        let np = g.points.len() as u64;
        let pts: Vec<String> = g.points.iter().map(|p| vec_text(p)).collect();
        let _ = writeln!(self.s, "\n[geometry]\npoints = [{}]", pts.join(", "));
        let _ = writeln!(
            self.s,
            "lines = [{}]",
            g.lines
                .iter()
                .map(|l| format!("[{}, {}]", l[0], l[1]))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let data: Vec<f64> = g.shapes.iter().flat_map(row_major).collect();
        let inline = format!(
            "[{}]",
            g.shapes.iter().map(mat_text).collect::<Vec<_>>().join(", ")
        );
        let n = self.n;
        let shapes = self.put("PHI", &[n, np, 3], data, inline)?;
        let _ = writeln!(self.s, "shapes = {shapes}");
        Ok(())
    }
}
