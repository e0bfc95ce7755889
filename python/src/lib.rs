//! `flexfly._core`: the flexfly library for Python (scenarios, modes, stability, simulation and
//! the state space), NumPy in and out; errors as `flexfly.FlexflyError`.

use std::path::PathBuf;

use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use flexfly::cancel::Cancel;
use flexfly::model::SpeedSpec;
use flexfly::scenario::Scenario;

pyo3::create_exception!(
    _core,
    FlexflyError,
    PyValueError,
    "A flexfly error: bad input (the file, the key and what was expected) or numerical trouble."
);

fn fail(e: impl std::fmt::Display) -> PyErr {
    FlexflyError::new_err(e.to_string())
}

/// A serde value as Python objects (dicts, lists, numbers), through `json.loads`.
fn to_py<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(fail)?;
    py.import("json")?.call_method1("loads", (text,))
}

/// How often a waiting call runs Python's signal handlers (Ctrl-C).
const SIGNAL_POLL: std::time::Duration = std::time::Duration::from_millis(20);

/// Runs `work` on a worker thread while this thread waits with the GIL released and runs
/// Python's signal handlers every [`SIGNAL_POLL`]: a handler's exception (Ctrl-C's
/// KeyboardInterrupt) raises the worker's cancel flag, and is raised here once the worker has
/// stopped (within one output chunk, Monte Carlo run or sweep point). Handlers run on the main
/// thread only: from another thread the call simply waits.
fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&Cancel) -> Result<T, flexfly::Error> + Send,
) -> PyResult<Result<T, flexfly::Error>> {
    use std::sync::mpsc::{self, RecvTimeoutError};
    let cancel = Cancel::new();
    std::thread::scope(|s| {
        let (tx, mut rx) = mpsc::channel();
        let flag = &cancel;
        let worker = s.spawn(move || {
            // Only a panic drops the sender unsent.
            let _ = tx.send(work(flag));
        });
        let interrupt = loop {
            let (got, back) = py.detach(move || (rx.recv_timeout(SIGNAL_POLL), rx));
            rx = back;
            match got {
                Ok(result) => return Ok(result),
                Err(RecvTimeoutError::Timeout) => match py.check_signals() {
                    Ok(()) => continue,
                    Err(e) => break Some(e),
                },
                Err(RecvTimeoutError::Disconnected) => break None,
            }
        };
        cancel.cancel();
        let joined = py.detach(move || worker.join());
        match (interrupt, joined) {
            (Some(e), _) => Err(e),
            // The worker panicked: its panic goes on here (PyO3 raises it as PanicException).
            (None, Err(panic)) => std::panic::resume_unwind(panic),
            (None, Ok(())) => Err(fail("the computation ended without a result")),
        }
    })
}

/// A Python value as TOML value text (`--set`'s right-hand side), or the name of the type
/// that has none.
fn toml_value(value: &Bound<'_, PyAny>) -> Result<String, String> {
    use pyo3::types::{PyDict, PyList, PyTuple};
    let type_name = || {
        value
            .get_type()
            .name()
            .map_or_else(|_| "a value".to_string(), |n| n.to_string())
    };
    if let Ok(b) = value.extract::<bool>() {
        return Ok(b.to_string());
    }
    if let Ok(i) = value.extract::<i64>() {
        return Ok(i.to_string());
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(format!("{x:?}"));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(format!("{s:?}"));
    }
    if let Ok(d) = value.cast::<PyDict>() {
        let mut parts = Vec::with_capacity(d.len());
        for (k, v) in d.iter() {
            let k = k.extract::<String>().map_err(|_| type_name())?;
            parts.push(format!("{k:?} = {}", toml_value(&v)?));
        }
        return Ok(format!("{{ {} }}", parts.join(", ")));
    }
    // A NumPy array (or anything with tolist) as its nested lists.
    let items = if value.cast::<PyList>().is_ok() || value.cast::<PyTuple>().is_ok() {
        value.clone()
    } else if let Ok(list) = value.call_method0("tolist") {
        if list.cast::<PyList>().is_err() {
            return toml_value(&list);
        }
        list
    } else {
        return Err(type_name());
    };
    let mut parts = Vec::new();
    for v in items.try_iter().map_err(|_| type_name())? {
        parts.push(toml_value(&v.map_err(|_| type_name())?)?);
    }
    Ok(format!("[{}]", parts.join(", ")))
}

/// An n x n array as a TOML array of rows (exact `{:?}` numbers); its shape checked under `key`.
fn toml_matrix(n: usize, key: &str, a: &numpy::PyReadonlyArray2<'_, f64>) -> PyResult<String> {
    let a = a.as_array();
    if a.dim() != (n, n) {
        return Err(fail(format!(
            "{key}: expected an array of shape ({n}, {n}), found {:?}",
            a.dim()
        )));
    }
    let rows: Vec<String> = a
        .rows()
        .into_iter()
        .map(|r| {
            let v: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
            format!("[{}]", v.join(", "))
        })
        .collect();
    Ok(format!("[{}]", rows.join(", ")))
}

/// Numbers as a TOML array (exact `{:?}` numbers).
fn toml_vector(v: &[f64]) -> String {
    let v: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", v.join(", "))
}

/// A checked model file (the format of docs/model-files.md), from TOML text or a file.
#[pyclass(name = "Model", module = "flexfly", from_py_object)]
#[derive(Clone)]
pub struct PyModel {
    text: String,
    model: std::sync::Arc<flexfly::model::matrices::MatrixModel>,
}

#[pymethods]
impl PyModel {
    /// Loads a model file (TOML; `.npz` matrices next to it are read as the file says).
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        let model = flexfly::model::matrices::MatrixModel::load(&path).map_err(fail)?;
        let text = flexfly::model::matrices::to_toml(&model, None).map_err(fail)?;
        Ok(PyModel {
            text,
            model: std::sync::Arc::new(model),
        })
    }

    /// A model from TOML text (`Model.from_arrays` writes it from NumPy arrays).
    #[staticmethod]
    fn from_toml(text: String) -> PyResult<Self> {
        let model =
            flexfly::model::matrices::MatrixModel::from_str(&text, &PathBuf::from("model.toml"))
                .map_err(fail)?;
        Ok(PyModel {
            text,
            model: std::sync::Arc::new(model),
        })
    }

    /// A model from NumPy arrays in the Roger form of docs/model-files.md:
    /// M xi'' + B xi' + K xi = q (A0 xi + (b_r/V) A1 xi' + (b_r/V)^2 A2 xi'' + sum_j L_j x_j)
    /// + (q/V) G0 w_g, lag states x_j' = -(V/b_r) gamma_j x_j + xi'. `mass`, `stiffness`,
    /// `damping`, `A0`, `A1`, `A2`: n x n; `lag_poles` gamma_j > 0 with `lag[j]` (n x n); `G0`:
    /// n; `reference_length` b_r [m | ft]; `reference_speed` optional [m/s | ft/s]; `dofs`
    /// (default q0 .. q{n-1}); `units` "si" or "us". Written as a model file's text and read by
    /// the same parser, with the same checks (a FlexflyError names the key).
    #[staticmethod]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    #[pyo3(signature = (mass, stiffness, damping = None, A0 = None, A1 = None, A2 = None,
        lag_poles = None, lag = None, G0 = None, *, reference_length, reference_speed = None,
        dofs = None, units = "si", name = "from_arrays"))]
    fn from_arrays(
        mass: numpy::PyReadonlyArray2<'_, f64>,
        stiffness: numpy::PyReadonlyArray2<'_, f64>,
        damping: Option<numpy::PyReadonlyArray2<'_, f64>>,
        A0: Option<numpy::PyReadonlyArray2<'_, f64>>,
        A1: Option<numpy::PyReadonlyArray2<'_, f64>>,
        A2: Option<numpy::PyReadonlyArray2<'_, f64>>,
        lag_poles: Option<Vec<f64>>,
        lag: Option<Vec<numpy::PyReadonlyArray2<'_, f64>>>,
        G0: Option<numpy::PyReadonlyArray1<'_, f64>>,
        reference_length: f64,
        reference_speed: Option<f64>,
        dofs: Option<Vec<String>>,
        units: &str,
        name: &str,
    ) -> PyResult<Self> {
        let n = mass.as_array().nrows();
        let mat = |key: &str, a: &numpy::PyReadonlyArray2<'_, f64>| toml_matrix(n, key, a);
        let dofs = dofs.unwrap_or_else(|| (0..n).map(|i| format!("q{i}")).collect());
        let quoted: Vec<String> = dofs.iter().map(|d| format!("{d:?}")).collect();
        let mut t = format!(
            "name = {name:?}\nunits = {units:?}\nreference_length = {reference_length:?}\n"
        );
        if let Some(v) = reference_speed {
            t += &format!("reference_speed = {v:?}\n");
        }
        t += &format!("dofs = [{}]\n[structure]\n", quoted.join(", "));
        t += &format!(
            "mass = {}\nstiffness = {}\n",
            mat("mass", &mass)?,
            mat("stiffness", &stiffness)?
        );
        if let Some(d) = &damping {
            t += &format!("damping = {}\n", mat("damping", d)?);
        }
        let aero = [("A0", &A0), ("A1", &A1), ("A2", &A2)];
        if aero.iter().any(|(_, a)| a.is_some()) || lag_poles.is_some() {
            t += "[aero]\n";
            for (k, a) in aero {
                if let Some(a) = a {
                    t += &format!("{k} = {}\n", mat(k, a)?);
                }
            }
            if let Some(p) = &lag_poles {
                let l = lag.as_deref().unwrap_or(&[]);
                if l.len() != p.len() {
                    return Err(fail(format!(
                        "lag: expected {} matrices (one per lag pole), found {}",
                        p.len(),
                        l.len()
                    )));
                }
                let ls: Vec<String> = l
                    .iter()
                    .enumerate()
                    .map(|(j, a)| mat(&format!("lag[{j}]"), a))
                    .collect::<PyResult<_>>()?;
                t += &format!(
                    "lag_poles = {}\nlag = [{}]\n",
                    toml_vector(p),
                    ls.join(", ")
                );
            }
        }
        if let Some(g) = &G0 {
            let g = g.as_array();
            if g.len() != n {
                return Err(fail(format!("G0: expected {n} numbers, found {}", g.len())));
            }
            t += &format!("[gust]\nG0 = {}\n", toml_vector(&g.to_vec()));
        }
        Self::from_toml(t)
    }

    /// The model as a model file's TOML text.
    fn to_toml(&self) -> String {
        self.text.clone()
    }

    #[getter]
    fn dofs(&self) -> Vec<String> {
        self.model.dofs.clone()
    }

    #[getter]
    fn reference_speed(&self) -> Option<f64> {
        self.model.reference_speed
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}, {} DOF)",
            self.model.name,
            self.model.dofs.len()
        )
    }
}

/// A checked scenario: a file (or TOML text) and the `--set` overrides applied to it.
#[pyclass(name = "Scenario", module = "flexfly", from_py_object)]
#[derive(Clone)]
pub struct PyScenario {
    path: PathBuf,
    /// The TOML text when made from text (else the file is read).
    text: Option<String>,
    sets: Vec<String>,
    sc: Scenario,
    /// The directory holding the model file of `Scenario.from_model`, kept while in use.
    _dir: Option<std::sync::Arc<tempfile::TempDir>>,
}

impl PyScenario {
    fn build(path: PathBuf, text: Option<String>, sets: Vec<String>) -> PyResult<Self> {
        let sc = match &text {
            Some(t) => flexfly::scenario::from_str(t, &path, &sets),
            None => flexfly::scenario::load(&path, &sets),
        }
        .map_err(fail)?;
        Ok(PyScenario {
            path,
            text,
            sets,
            sc,
            _dir: None,
        })
    }

    /// The scenario as a sweep template: the same file or text and overrides.
    fn template(&self) -> PyResult<flexfly::scenario::Template> {
        match &self.text {
            Some(t) => flexfly::scenario::Template::parse(t, &self.path, &self.sets),
            None => flexfly::scenario::Template::load(&self.path, &self.sets),
        }
        .map_err(fail)
    }

    /// The scenario at another speed [ft/s | m/s] or speed ratio (V / V_ref).
    fn at(&self, speed: Option<f64>, speed_ratio: Option<f64>) -> PyResult<Scenario> {
        let mut sc = self.sc.clone();
        match (speed, speed_ratio) {
            (Some(_), Some(_)) => {
                return Err(fail("give speed or speed_ratio, not both"));
            }
            (Some(v), None) => sc.flight.speed = SpeedSpec::Speed(positive("speed", v)?),
            (None, Some(r)) => {
                if sc.model().reference_speed.is_none() {
                    return Err(fail(
                        "speed_ratio: the model has no reference speed; give speed",
                    ));
                }
                sc.flight.speed = SpeedSpec::Ratio(positive("speed_ratio", r)?)
            }
            (None, None) => {}
        }
        Ok(sc)
    }
}

fn positive(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(fail(format!(
            "{name}: expected a positive number, found {v}"
        )))
    }
}

#[pymethods]
impl PyScenario {
    /// Loads a scenario file (TOML). Raises FlexflyError naming the file and key on bad input.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Self> {
        Self::build(path, None, Vec::new())
    }

    /// A scenario from TOML text; `path` is where it would live (model files are found
    /// relative to it; default: a file in the working directory).
    #[staticmethod]
    #[pyo3(signature = (text, path = None))]
    fn from_toml(text: String, path: Option<PathBuf>) -> PyResult<Self> {
        Self::build(
            path.unwrap_or_else(|| PathBuf::from("scenario.toml")),
            Some(text),
            Vec::new(),
        )
    }

    /// A copy with `key` (e.g. "flight.speed_ratio", "gust.0.amplitude",
    /// "control.law.gain") set to `value`, checked as the CLI's `--set key=value` is; or, given
    /// a dict {key: value} alone, every key set at once, checked together (as repeated
    /// `--set`s: a law's sensors and gain change together). A value is a bool, number or
    /// string, a list, tuple or NumPy array of values (a gain matrix as rows), or a dict of
    /// values (an inline table, e.g. an actuator).
    #[pyo3(signature = (key, value = None))]
    fn set(&self, key: &Bound<'_, PyAny>, value: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let pairs: Vec<(String, Bound<'_, PyAny>)> = match value {
            Some(v) => vec![(key.extract::<String>()?, v.clone())],
            None => {
                let d = key
                    .cast::<pyo3::types::PyDict>()
                    .map_err(|_| fail("set: expected set(key, value) or set({key: value, ...})"))?;
                d.iter()
                    .map(|(k, v)| Ok((k.extract::<String>()?, v)))
                    .collect::<PyResult<_>>()?
            }
        };
        let mut sets = self.sets.clone();
        for (key, value) in pairs {
            let text = toml_value(&value).map_err(|found| {
                fail(format!(
                    "set {key}: expected a bool, number, string, list, array or dict of them, found {found}"
                ))
            })?;
            sets.push(format!("{key}={text}"));
        }
        let mut next = Self::build(self.path.clone(), self.text.clone(), sets)?;
        next._dir = self._dir.clone();
        Ok(next)
    }

    /// A scenario flying `model` at `speed` [ft/s | m/s] or `speed_ratio` (of its reference
    /// speed) and air density `density` [slug/ft^3 | kg/m^3]; `extra`: more scenario TOML
    /// (`[initial]`, `[[gust]]`, `[simulation]` tables).
    #[staticmethod]
    #[pyo3(signature = (model, density, speed = None, speed_ratio = None, extra = ""))]
    fn from_model(
        model: &PyModel,
        density: f64,
        speed: Option<f64>,
        speed_ratio: Option<f64>,
        extra: &str,
    ) -> PyResult<Self> {
        let flight = match (speed, speed_ratio) {
            (Some(v), None) => format!("speed = {:?}", positive("speed", v)?),
            (None, Some(r)) => format!("speed_ratio = {:?}", positive("speed_ratio", r)?),
            _ => return Err(fail("give speed or speed_ratio (one of them)")),
        };
        let dir = tempfile::tempdir().map_err(fail)?;
        let file = dir.path().join("model.toml");
        std::fs::write(&file, &model.text).map_err(fail)?;
        let text = format!(
            "name = {:?}\n[model]\nfile = \"model.toml\"\n[flight]\n{flight}\ndensity = {:?}\n{extra}\n",
            model.model.name,
            positive("density", density)?
        );
        let mut sc = Self::build(dir.path().join("scenario.toml"), Some(text), Vec::new())?;
        sc._dir = Some(std::sync::Arc::new(dir));
        Ok(sc)
    }

    #[getter]
    fn name(&self) -> String {
        self.sc.name.clone()
    }

    /// Whether the model is the paper aircraft (Weisshaar & Zeiler 1983).
    #[getter]
    fn is_paper(&self) -> bool {
        self.sc.is_paper()
    }

    /// "us" (ft, slug, lbf) or "si" (m, kg, N).
    #[getter]
    fn units(&self) -> String {
        serde_json::to_value(self.sc.model().units)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default()
    }

    /// The flight speed [ft/s | m/s].
    #[getter]
    fn speed(&self) -> f64 {
        flexfly::simulate::speed_of(&self.sc.model(), self.sc.flight.speed)
    }

    /// The reference speed (V_DC for the paper aircraft) [ft/s | m/s], if the model has one.
    #[getter]
    fn reference_speed(&self) -> Option<f64> {
        self.sc.model().reference_speed
    }

    /// The DOF names of the model.
    #[getter]
    fn dofs(&self) -> Vec<String> {
        self.sc.model().dofs.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, {}{})",
            self.sc.name,
            self.path.display(),
            if self.sets.is_empty() {
                String::new()
            } else {
                format!(", set {}", self.sets.join(" "))
            }
        )
    }
}

/// The roots at one speed: `eigenvalues` (complex, 1/s), `shapes` (complex, DOFs x roots, the
/// largest entry 1), `labels`, `kinds`, the speed, and `json` (the CLI's `modes --json`, made
/// into Python objects on first use).
#[pyclass(name = "Modes", module = "flexfly")]
pub struct PyModes {
    #[pyo3(get)]
    eigenvalues: Py<PyArray1<numpy::Complex64>>,
    #[pyo3(get)]
    shapes: Py<PyArray2<numpy::Complex64>>,
    #[pyo3(get)]
    labels: Vec<String>,
    #[pyo3(get)]
    kinds: Vec<String>,
    #[pyo3(get)]
    speed: f64,
    doc: serde_json::Value,
    json: pyo3::sync::PyOnceLock<Py<PyAny>>,
}

#[pymethods]
impl PyModes {
    /// The CLI's `modes --json` (a dict).
    #[getter]
    fn json(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.json
            .get_or_try_init(py, || Ok(to_py(py, &self.doc)?.unbind()))
            .map(|j| j.clone_ref(py))
    }
}

/// What `modes` computes: the labelled roots of the scenario's model at `v` [ft/s | m/s] and
/// the CLI's `modes --json` of them (with the paper aircraft's uncoupled modes).
fn modes_of(
    sc: &Scenario,
    v: f64,
) -> Result<(Vec<flexfly::analysis::general::Root>, serde_json::Value), flexfly::Error> {
    use flexfly::analysis::general;
    let (m, density) = (sc.model(), sc.flight.density);
    let roots = general::labelled_roots(m.as_ref(), density, v)?;
    let uncoupled = if sc.is_paper() {
        general::paper_uncoupled(&sc.paper_model(), v)
    } else {
        Vec::new()
    };
    let json = flexfly::report::general::modes_json(m.as_ref(), v, density, &roots, &uncoupled);
    Ok((roots, json))
}

/// The roots of the scenario's model at its flight speed, or at `speed` [ft/s | m/s] or
/// `speed_ratio` (V / V_ref; V / V_DC for the paper aircraft).
#[pyfunction]
#[pyo3(signature = (scenario, speed = None, speed_ratio = None))]
fn modes(
    py: Python<'_>,
    scenario: &PyScenario,
    speed: Option<f64>,
    speed_ratio: Option<f64>,
) -> PyResult<PyModes> {
    let moved;
    let sc = if speed.is_none() && speed_ratio.is_none() {
        &scenario.sc
    } else {
        moved = scenario.at(speed, speed_ratio)?;
        &moved
    };
    let n = sc.model().dofs.len();
    let v = flexfly::simulate::speed_of(&sc.model(), sc.flight.speed);
    let (roots, doc) = py.detach(|| modes_of(sc, v)).map_err(fail)?;
    let c = |z: flexfly::analysis::general::C64| numpy::Complex64::new(z.re, z.im);
    let eig: Vec<numpy::Complex64> = roots.iter().map(|r| c(r.lambda)).collect();
    // DOFs x roots: column j is root j's shape.
    let zero = numpy::Complex64::new(0.0, 0.0);
    let shapes: Vec<numpy::Complex64> = (0..n)
        .flat_map(|i| {
            roots
                .iter()
                .map(move |r| r.shape.get(i).copied().map_or(zero, c))
        })
        .collect();
    let shapes = numpy::ndarray::Array2::from_shape_vec((n, roots.len()), shapes).map_err(fail)?;
    Ok(PyModes {
        eigenvalues: eig.into_pyarray(py).unbind(),
        shapes: shapes.into_pyarray(py).unbind(),
        labels: roots.iter().map(|r| r.label.clone()).collect(),
        kinds: roots
            .iter()
            .map(|r| format!("{:?}", r.kind).to_lowercase())
            .collect(),
        speed: v,
        doc,
        json: pyo3::sync::PyOnceLock::new(),
    })
}

/// Benchmark hook (bench/python_overhead.py): the median time [ns] of `calls` runs of what
/// `modes(scenario)` computes in Rust ([`modes_of`]), timed in Rust with the GIL released, so
/// the binding's own cost is `modes`' time from Python minus this.
#[pyfunction]
fn _modes_compute_ns(py: Python<'_>, scenario: &PyScenario, calls: usize) -> PyResult<f64> {
    let sc = &scenario.sc;
    let v = flexfly::simulate::speed_of(&sc.model(), sc.flight.speed);
    py.detach(|| -> Result<f64, flexfly::Error> {
        let mut t = Vec::with_capacity(calls.max(1));
        for _ in 0..calls.max(1) {
            let t0 = std::time::Instant::now();
            std::hint::black_box(modes_of(std::hint::black_box(sc), v)?);
            t.push(t0.elapsed().as_nanos() as f64);
        }
        t.sort_by(f64::total_cmp);
        Ok(t[t.len() / 2])
    })
    .map_err(fail)
}

/// Flutter and divergence crossings between `from_ratio` and `to_ratio` of the reference
/// speed (V_DC for the paper aircraft): the CLI's `stability --json` as a dict. `steps`: grid
/// speeds (both ends included); without it a large model uses adaptive continuation. Ctrl-C
/// stops it within one speed of the search (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (scenario, from_ratio = 0.02, to_ratio = 3.0, steps = None))]
fn stability(
    py: Python<'_>,
    scenario: &PyScenario,
    from_ratio: f64,
    to_ratio: f64,
    steps: Option<usize>,
) -> PyResult<Py<PyAny>> {
    if !(from_ratio > 0.0 && to_ratio > from_ratio && to_ratio.is_finite()) {
        return Err(fail(format!(
            "from_ratio/to_ratio: expected 0 < from_ratio < to_ratio, found {from_ratio} .. {to_ratio}"
        )));
    }
    let speeds = steps.unwrap_or(flexfly::analysis::general::DEFAULT_STEPS + 1);
    if speeds < 2 {
        return Err(fail(format!(
            "steps: expected at least 2 speeds, found {speeds}"
        )));
    }
    let search = flexfly::stability::SearchOptions {
        from_ratio,
        to_ratio,
        steps: speeds - 1,
        ..Default::default()
    };
    let sc = &scenario.sc;
    let adaptive = steps.is_none();
    let st = interruptible(py, |cancel| {
        Ok(flexfly::sweep::analyze_model(
            sc,
            &sc.model(),
            &search,
            adaptive,
            cancel,
        )?)
    })?
    .map_err(fail)?;
    let mut v = serde_json::to_value(&st).map_err(fail)?;
    v["units"] = serde_json::json!(sc.units);
    Ok(to_py(py, &v)?.unbind())
}

/// Loop margins of the scenario's control loop, broken at each actuator input, over speed.
/// Ctrl-C stops it within one speed (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (scenario, from_ratio = 0.1, to_ratio = None, steps = 21, limit_speed_ratio = None))]
fn margins(
    py: Python<'_>,
    scenario: &PyScenario,
    from_ratio: f64,
    to_ratio: Option<f64>,
    steps: usize,
    limit_speed_ratio: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let req = flexfly::sweep::MarginRequest {
        from_ratio,
        to_ratio,
        speeds: steps,
        limit_speed_ratio,
        ..Default::default()
    };
    let sc = &scenario.sc;
    let study =
        interruptible(py, |cancel| flexfly::sweep::margins(sc, &req, cancel))?.map_err(fail)?;
    let v = serde_json::to_value(&study).map_err(fail)?;
    Ok(to_py(py, &v)?.unbind())
}

/// The tuned discrete gust (CS-25.341(a)): the scenario flown from rest under 1-cosine gusts
/// of U_ds(H) for `steps` gradients H from `from_gradient` to `to_gradient` [ft | m, the
/// scenario's units; default CS-25's 30 ..= 350 ft], with alleviation factor `fg` (0 < fg <= 1)
/// and the gust starting at `start` [s]. A dict: `runs` (per gradient H, U_ds and every
/// channel's peak) and `worst` (per channel, its worst peak and the H giving it, refined
/// between grid points), as `flexfly gust-loads --json`; with `alleviation=True`, as
/// `gust-loads --alleviation --json`: `closed`, `open` and per channel `channels` (both worst
/// peaks and `reduction_percent`). Ctrl-C stops it within 1,024
/// samples of a gradient's run (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (scenario, from_gradient = None, to_gradient = None, steps = 33, fg = 1.0, start = 0.1, alleviation = false))]
#[allow(clippy::too_many_arguments)]
fn gust_loads(
    py: Python<'_>,
    scenario: &PyScenario,
    from_gradient: Option<f64>,
    to_gradient: Option<f64>,
    steps: usize,
    fg: f64,
    start: f64,
    alleviation: bool,
) -> PyResult<Py<PyAny>> {
    use flexfly::sim::gust_loads::{self, TunedGustOptions};
    let opts = TunedGustOptions {
        from: from_gradient,
        to: to_gradient,
        steps,
        fg,
        start_s: start,
    };
    let sc = &scenario.sc;
    let r = interruptible(py, |cancel| {
        if alleviation {
            let a = gust_loads::alleviation(sc, &opts, cancel)?;
            serde_json::to_value(&a).map_err(|e| flexfly::Error::Output(e.to_string()))
        } else {
            let r = gust_loads::run(sc, &opts, cancel)?;
            serde_json::to_value(&r).map_err(|e| flexfly::Error::Output(e.to_string()))
        }
    })?
    .map_err(|e| {
        fail(e.named(&|p| {
            match p {
                "from" => "from_gradient",
                "start_s" => "start",
                other => other,
            }
            .to_string()
        }))
    })?;
    Ok(to_py(py, &r)?.unbind())
}

/// An LQR law for the scenario's control surfaces at its flight condition (`flexfly design`):
/// `weights` {output name: W >= 0 [per output unit squared]} on named outputs, `state_weight`
/// e >= 0 on every state, `control_weight` r > 0 [per surface unit squared], `sensors` the law's
/// channels (default: displacements and rates that measure every state). A dict, as
/// `flexfly design --json` (A, B, Q, R, N, P, K, the gain G on the sensors, the roots, the first
/// instabilities without and with the law), with `toml`: the `[[control.surface]]` and
/// `[control.law]` tables that fly it (as `--out` writes them). Bad input raises FlexflyError
/// naming the argument.
#[pyfunction]
#[pyo3(signature = (scenario, weights, state_weight = 0.0, control_weight = 1.0, sensors = None))]
fn design(
    py: Python<'_>,
    scenario: &PyScenario,
    weights: &Bound<'_, PyDict>,
    state_weight: f64,
    control_weight: f64,
    sensors: Option<Vec<String>>,
) -> PyResult<Py<PyAny>> {
    let weights = weights
        .iter()
        .map(|(k, v)| Ok((k.extract::<String>()?, v.extract::<f64>()?)))
        .collect::<PyResult<Vec<_>>>()?;
    let req = flexfly::design::DesignRequest {
        weights,
        state_weight,
        control_weight,
        sensors,
    };
    let sc = &scenario.sc;
    let doc = py
        .detach(|| -> Result<_, flexfly::Error> {
            let d = flexfly::design::design(sc, &req)?;
            let mut v =
                serde_json::to_value(&d).map_err(|e| flexfly::Error::Output(e.to_string()))?;
            v["toml"] = serde_json::Value::String(d.toml.clone());
            Ok(v)
        })
        .map_err(fail)?;
    Ok(to_py(py, &doc)?.unbind())
}

/// The Python argument of each library parameter `turbulence` names.
fn turbulence_arg(p: &str) -> String {
    match p {
        "duration_s" => "duration",
        "settle_s" => "settle",
        other => other,
    }
    .to_string()
}

/// Continuous turbulence at the scenario's flight condition: exact transfer functions from the
/// gust to every output, their PSDs, A-bar (RMS per unit RMS gust), N0 and the design loads
/// U_sigma A-bar, as `flexfly turbulence --json` (a dict). `spectrum` "dryden" or
/// "von-karman", `sigma` sigma_w [ft/s | m/s] and `scale` L [ft | m] default to the scenario's
/// turbulence gust's (L only when the spectrum is its), else von Karman, 1 and 1750 ft /
/// 533.4 m (Dryden) or 2500 ft / 762 m (von Karman); `source` says where they come from,
/// naming the arguments given. `fg`: the alleviation factor of CS-25.341(b)(3)'s design
/// intensity, or `u_sigma` [ft/s | m/s TAS] instead; `frequencies`: log-spaced, 1e-3 rad/s to
/// 100x the largest root. `monte_carlo=N`: also fly N seeds (`seed`, `seed` + 1, ...) from
/// rest, each averaged over `duration` [s] after `settle` [s], every output's RMS with a 95 %
/// interval beside the PSD RMS (Ctrl-C stops them: KeyboardInterrupt). `alleviation=True`
/// (not with `monte_carlo`): as `turbulence --alleviation --json`, the PSD loads with the
/// control loop closed and open on one grid and each output's RMS reduction. Options outside
/// their ranges raise FlexflyError naming the argument.
#[pyfunction]
#[pyo3(signature = (scenario, spectrum = None, sigma = None, scale = None, fg = 1.0,
    u_sigma = None, frequencies = 2000, monte_carlo = None, seed = 0, duration = 60.0,
    settle = 10.0, alleviation = false))]
#[allow(clippy::too_many_arguments)]
fn turbulence(
    py: Python<'_>,
    scenario: &PyScenario,
    spectrum: Option<&str>,
    sigma: Option<f64>,
    scale: Option<f64>,
    fg: f64,
    u_sigma: Option<f64>,
    frequencies: usize,
    monte_carlo: Option<usize>,
    seed: u64,
    duration: f64,
    settle: f64,
    alleviation: bool,
) -> PyResult<Py<PyAny>> {
    use flexfly::analysis::turbulence::Spectrum;
    use flexfly::sim::turbulence::{self, TurbulenceOptions};
    let spectrum = match spectrum {
        None => None,
        Some("dryden") => Some(Spectrum::Dryden),
        Some("von-karman") => Some(Spectrum::VonKarman),
        Some(other) => {
            return Err(fail(format!(
                "spectrum: expected \"dryden\" or \"von-karman\", found {other:?}"
            )));
        }
    };
    let opts = TurbulenceOptions {
        spectrum,
        sigma,
        scale,
        fg,
        u_sigma,
        frequencies,
        monte_carlo,
        seed,
        duration_s: duration,
        settle_s: settle,
        ..Default::default()
    };
    let sc = &scenario.sc;
    let doc = interruptible(py, |cancel| {
        if alleviation {
            let a = turbulence::alleviation(sc, &opts, &turbulence_arg)?;
            return serde_json::to_value(&a).map_err(|e| flexfly::Error::Output(e.to_string()));
        }
        let loads = turbulence::run(sc, &opts, &turbulence_arg, &|| {}, cancel)?;
        flexfly::report::turbulence_json(&sc.name, &loads)
    })?
    .map_err(|e| fail(e.named(&turbulence_arg)))?;
    Ok(to_py(py, &doc)?.unbind())
}

/// A record's channels from `data`: a mapping of names to 1-D arrays (a dict, a pandas
/// DataFrame), or a 2-D array (samples x channels; a 1-D array is one channel) named by
/// `names` (default y0, y1, ...). Returns the names and rows[k][channel].
fn record_data(
    data: &Bound<'_, PyAny>,
    names: Option<Vec<String>>,
) -> PyResult<(Vec<String>, Vec<Vec<f64>>)> {
    use numpy::{AllowTypeChange, PyArrayLike1, PyArrayLike2};
    // A dict, a pandas DataFrame (it has a shape too) or another mapping of names to columns.
    let mapping = data.is_instance_of::<PyDict>()
        || data.hasattr("columns")?
        || (data.hasattr("items")? && !data.hasattr("shape")?);
    if mapping {
        if names.is_some() {
            return Err(fail(
                "names: name the columns of a 2-D array only (a mapping names its own)",
            ));
        }
        let mut keys = Vec::new();
        let mut cols: Vec<Vec<f64>> = Vec::new();
        for item in data.call_method0("items")?.try_iter()? {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item?.extract()?;
            let col: PyArrayLike1<'_, f64, AllowTypeChange> = v.extract().map_err(|_| {
                fail(format!(
                    "data[{}]: expected a 1-D array of numbers",
                    k.str().map_or_else(|_| "?".into(), |s| s.to_string())
                ))
            })?;
            keys.push(k.str()?.to_string());
            cols.push(col.as_array().to_vec());
        }
        let n = cols.first().map_or(0, Vec::len);
        if let Some(j) = cols.iter().position(|c| c.len() != n) {
            return Err(fail(format!(
                "data: expected channels of one length, found {n} samples of `{}` and {} of `{}`",
                keys[0],
                cols[j].len(),
                keys[j]
            )));
        }
        let rows = (0..n)
            .map(|k| cols.iter().map(|c| c[k]).collect())
            .collect();
        return Ok((keys, rows));
    }
    let rows: Vec<Vec<f64>> =
        if let Ok(a) = data.extract::<PyArrayLike2<'_, f64, AllowTypeChange>>() {
            a.as_array()
                .rows()
                .into_iter()
                .map(|r| r.to_vec())
                .collect()
        } else if let Ok(a) = data.extract::<PyArrayLike1<'_, f64, AllowTypeChange>>() {
            a.as_array().iter().map(|&v| vec![v]).collect()
        } else {
            return Err(fail(format!(
                "data: expected a 2-D array (samples x channels) or a dict of 1-D arrays, found {}",
                data.get_type().name()?
            )));
        };
    let width = rows.first().map_or(0, Vec::len);
    let names = names.unwrap_or_else(|| (0..width).map(|i| format!("y{i}")).collect());
    if names.len() != width {
        return Err(fail(format!(
            "names: expected {width} names (one per column of data), found {}",
            names.len()
        )));
    }
    Ok((names, rows))
}

/// The Python argument of each library parameter `identify` names.
fn identify_arg(p: &str) -> String {
    match p {
        "columns" => "data",
        other => other,
    }
    .to_string()
}

/// Modes identified from a time history: ERA on a free decay or impulse response
/// (`method="era"`), NExT-ERA on an output-only, turbulence-excited one (`"next-era"`), the
/// model order chosen by a stabilization diagram up to `max_order` (even, 4 ..= 200). `data`: a
/// 2-D array (samples x channels, named by `names`, default y0, y1, ...) or a dict of name ->
/// 1-D array, uniformly sampled every `dt` [s] (or at the times `time` [s], checked as the
/// CLI checks a CSV's time column). `window`: samples (era, default 4000) or correlation lags
/// (next-era, default 1000) in the Hankel window; `decimate`: average each K samples into one
/// first (default from the record's length); `segments=K`: identify again on K consecutive
/// segments for each mode's scatter. `against`: a Scenario whose eigenvalues at its speed are
/// paired with the modes (`against` in the result). A dict, as `flexfly identify --json` on the
/// same data as a CSV file; bad input raises FlexflyError naming the argument. Ctrl-C stops it
/// before its next identification, the whole record's or a segment's (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (data, dt = None, time = None, method = "era", max_order = 20, window = None,
    decimate = None, segments = 0, against = None, names = None))]
#[allow(clippy::too_many_arguments)]
fn identify(
    py: Python<'_>,
    data: &Bound<'_, PyAny>,
    dt: Option<f64>,
    time: Option<numpy::PyArrayLike1<'_, f64, numpy::AllowTypeChange>>,
    method: &str,
    max_order: usize,
    window: Option<usize>,
    decimate: Option<usize>,
    segments: usize,
    against: Option<&PyScenario>,
    names: Option<Vec<String>>,
) -> PyResult<Py<PyAny>> {
    use flexfly::ident::data::{Record, Times};
    use flexfly::ident::modal;
    let method = match method {
        "era" => modal::Method::Era,
        "next-era" => modal::Method::NextEra,
        other => {
            return Err(fail(format!(
                "method: expected \"era\" or \"next-era\", found {other:?}"
            )));
        }
    };
    let (names, rows) = record_data(data, names)?;
    let stamps = time.map(|t| t.as_array().to_vec());
    let times = match (dt, &stamps) {
        (Some(dt), None) => Times::Interval { dt, t0: 0.0 },
        (None, Some(t)) => Times::Stamps(t),
        (Some(_), Some(_)) => return Err(fail("dt/time: give dt or time, not both")),
        (None, None) => {
            return Err(fail(
                "dt: give the sample interval dt [s] or the sample times time [s]",
            ));
        }
    };
    let opts = modal::Options {
        method,
        max_order,
        window,
        decimate,
    };
    let against = against.map(|a| &a.sc);
    let doc = interruptible(py, |cancel| -> Result<_, flexfly::Error> {
        let rec = Record::from_samples(names, rows, times)?;
        let id = modal::identify_segments(&rec, &opts, segments, cancel)?;
        let roots = match against {
            Some(sc) => {
                let (mm, v) = flexfly::simulate::matrix_model_of(sc);
                let rho = sc.flight.density;
                Some(flexfly::analysis::general::labelled_roots(
                    mm.as_ref(),
                    rho,
                    v,
                )?)
            }
            None => None,
        };
        flexfly::report::identify_json(&id, roots.as_deref())
    })?
    .map_err(|e| fail(e.named(&identify_arg)))?;
    Ok(to_py(py, &doc)?.unbind())
}

/// The Python argument of each library parameter `sweep` names.
fn sweep_arg(p: &str) -> String {
    match p {
        "axis" => "param",
        "axis2" => "param2",
        "from" => "from_value",
        "to" => "to_value",
        "from2" => "from_value2",
        "to2" => "to_value2",
        "search" => "speed_from/speed_to/speed_steps",
        "points" => "steps/steps2",
        other => other,
    }
    .to_string()
}

/// Stability over a swept scenario key `param` (any numeric key, e.g.
/// "aircraft.wing_position"): `steps` values from `from_value` to `to_value`, both included;
/// with `param2` a 2-D map (`steps2` values from `from_value2` to `to_value2`, the second key
/// varying fastest). At each point the flutter and divergence crossings are searched between
/// `speed_from` and `speed_to` (ratios of the reference speed, V_DC for the paper aircraft) on
/// `speed_steps` speeds before bisection. A dict, as `flexfly sweep --json`; a point whose
/// analysis failed carries its `error` (the CLI then exits 1). Ctrl-C stops it
/// (KeyboardInterrupt); bad options raise FlexflyError naming the argument.
#[pyfunction]
#[pyo3(signature = (scenario, param, from_value, to_value, steps = 21, param2 = None,
    from_value2 = None, to_value2 = None, steps2 = 21, speed_from = 0.02, speed_to = 3.0,
    speed_steps = 601))]
#[allow(clippy::too_many_arguments)]
fn sweep(
    py: Python<'_>,
    scenario: &PyScenario,
    param: String,
    from_value: f64,
    to_value: f64,
    steps: usize,
    param2: Option<String>,
    from_value2: Option<f64>,
    to_value2: Option<f64>,
    steps2: usize,
    speed_from: f64,
    speed_to: f64,
    speed_steps: usize,
) -> PyResult<Py<PyAny>> {
    use flexfly::sweep::{self, Axis, SweepSpec};
    let named = |e: flexfly::Error| fail(e.named(&sweep_arg));
    let axis2 = match (param2, from_value2, to_value2) {
        (Some(key), Some(from), Some(to)) => Some(Axis {
            key,
            from,
            to,
            steps: steps2,
        }),
        (None, None, None) => None,
        (Some(_), _, _) => return Err(fail("param2: give from_value2 and to_value2 with it")),
        (None, _, _) => return Err(fail("from_value2/to_value2: give param2 with them")),
    };
    let spec = SweepSpec {
        axis: Axis {
            key: param,
            from: from_value,
            to: to_value,
            steps,
        },
        axis2,
        search: sweep::search(speed_from, speed_to, speed_steps).map_err(named)?,
    };
    spec.check().map_err(named)?;
    let template = scenario.template()?;
    let shard = flexfly::shard::Shard::WHOLE;
    let result = interruptible(py, |cancel| {
        sweep::run(&template, &spec, shard, &|| {}, cancel)
    })?
    .map_err(named)?;
    Ok(to_py(py, &flexfly::report::sweep::to_json(&result))?.unbind())
}

/// Collects every channel of a run, column by column.
struct Columns {
    t: Vec<f64>,
    cols: Vec<Vec<f64>>,
}

impl flexfly::observe::Observer for Columns {
    fn chunk(
        &mut self,
        t_s: &[f64],
        values: &[f64],
        channels: usize,
    ) -> Result<(), flexfly::Error> {
        self.t.extend_from_slice(t_s);
        for row in values.chunks_exact(channels.max(1)) {
            for (c, v) in self.cols.iter_mut().zip(row) {
                c.push(*v);
            }
        }
        Ok(())
    }
}

/// A run: `time` [s] and every channel as NumPy arrays (`channels[name]`), their `units`, the
/// CSV `columns`, and `report` (the CLI's `simulate --json`).
#[pyclass(name = "Simulation", module = "flexfly", get_all)]
pub struct PySimulation {
    time: Py<PyArray1<f64>>,
    channels: Py<PyDict>,
    units: Py<PyDict>,
    columns: Vec<String>,
    report: Py<PyAny>,
}

#[pymethods]
impl PySimulation {
    /// The run as a pandas DataFrame indexed by time (pandas must be installed), columns named
    /// as in the CLI's CSV (`pitch_deg`).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pd = py.import("pandas")?;
        let data = PyDict::new(py);
        let ch = self.channels.bind(py);
        for ((_, values), column) in ch.iter().zip(&self.columns) {
            data.set_item(column, values)?;
        }
        let df = pd.call_method1("DataFrame", (data,))?;
        df.call_method1(
            "set_index",
            (pd.call_method1("Index", (self.time.bind(py),))?,),
        )
        .and_then(|df| {
            df.getattr("index")?.setattr("name", "t_s")?;
            Ok(df)
        })
    }
}

/// Flies the scenario (its initial state and gusts; `[measurement]` noise included) and
/// returns every channel. `save`: also write the Rerun recording there (`.rrd`). Ctrl-C stops
/// the run (KeyboardInterrupt).
#[pyfunction]
#[pyo3(signature = (scenario, save = None))]
fn simulate(
    py: Python<'_>,
    scenario: &PyScenario,
    save: Option<PathBuf>,
) -> PyResult<PySimulation> {
    let sc = &scenario.sc;
    let (cols, report, names, units, columns) =
        interruptible(py, |cancel| -> Result<_, flexfly::Error> {
            let p = flexfly::simulate::prepare(sc)?;
            let mut cols = Columns {
                t: Vec::new(),
                cols: vec![Vec::new(); p.channels.len()],
            };
            let mut rr = match &save {
                Some(path) => Some(flexfly::viz::SimRecorder::new(
                    &flexfly::viz::RerunSink::Save(path.clone()),
                    sc,
                    &p,
                    flexfly::viz::DEFAULT_EXAGGERATION,
                )?),
                None => None,
            };
            let result = {
                let mut obs: Vec<&mut dyn flexfly::observe::Observer> = vec![&mut cols];
                if let Some(r) = rr.as_mut() {
                    obs.push(r);
                }
                flexfly::simulate::run_measured(sc, &p, &mut obs, &mut |_| {}, cancel)
            };
            if let Some(r) = rr {
                r.finish(result.as_ref().ok())?;
            }
            let report = result?;
            let names: Vec<String> = p.channels.iter().map(|c| c.name.clone()).collect();
            let units: Vec<String> = p.channels.iter().map(|c| c.unit.clone()).collect();
            let columns: Vec<String> = p.channels.iter().map(|c| c.column.clone()).collect();
            Ok((cols, report, names, units, columns))
        })?
        .map_err(fail)?;
    let channels = PyDict::new(py);
    let unit_map = PyDict::new(py);
    for ((name, unit), col) in names.iter().zip(&units).zip(cols.cols) {
        channels.set_item(name, col.into_pyarray(py))?;
        unit_map.set_item(name, unit)?;
    }
    Ok(PySimulation {
        time: cols.t.into_pyarray(py).unbind(),
        channels: channels.unbind(),
        units: unit_map.unbind(),
        columns,
        report: to_py(py, &flexfly::report::sim_json(&report))?.unbind(),
    })
}

/// The first-order system at the flight speed (or `speed` [ft/s | m/s] / `speed_ratio`):
/// x' = A x + B w_g, y = C x + D w_g with the gust velocity w_g as the input and every run
/// channel as an output (in `simulate`'s order), so `control.ss(*flexfly.state_space(sc))`
/// works. Returns (A, B, C, D).
#[pyfunction]
#[pyo3(signature = (scenario, speed = None, speed_ratio = None))]
fn state_space<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    speed: Option<f64>,
    speed_ratio: Option<f64>,
) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
    let sc = scenario.at(speed, speed_ratio)?;
    let p = flexfly::simulate::prepare(&sc).map_err(fail)?;
    let n = p.sys.states();
    let a = &p.sys.a;
    let rows = |m: usize, f: &dyn Fn(usize, usize) -> f64| -> Vec<Vec<f64>> {
        (0..m).map(|i| (0..n).map(|j| f(i, j)).collect()).collect()
    };
    let am = PyArray2::from_vec2(py, &rows(n, &|i, j| a[(i, j)])).map_err(fail)?;
    let bm = PyArray2::from_vec2(py, &(0..n).map(|i| vec![p.sys.g[i]]).collect::<Vec<_>>())
        .map_err(fail)?;
    let ch = &p.channels;
    let cm = PyArray2::from_vec2(py, &rows(ch.len(), &|i, j| ch[i].row().0[j])).map_err(fail)?;
    let dm = PyArray2::from_vec2(py, &ch.iter().map(|c| vec![c.row().1]).collect::<Vec<_>>())
        .map_err(fail)?;
    pyo3::types::PyTuple::new(
        py,
        [am.into_any(), bm.into_any(), cm.into_any(), dm.into_any()],
    )
}

/// The output names of `state_space`'s C rows, in order.
#[pyfunction]
fn channel_names(scenario: &PyScenario) -> PyResult<Vec<String>> {
    let p = flexfly::simulate::prepare(&scenario.sc).map_err(fail)?;
    Ok(p.channels.iter().map(|c| c.name.clone()).collect())
}

/// The version of the flexfly library inside.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("FlexflyError", m.py().get_type::<FlexflyError>())?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PyModel>()?;
    m.add_class::<PyModes>()?;
    m.add_class::<PySimulation>()?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(_modes_compute_ns, m)?)?;
    m.add_function(wrap_pyfunction!(stability, m)?)?;
    m.add_function(wrap_pyfunction!(margins, m)?)?;
    m.add_function(wrap_pyfunction!(design, m)?)?;
    m.add_function(wrap_pyfunction!(gust_loads, m)?)?;
    m.add_function(wrap_pyfunction!(turbulence, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(state_space, m)?)?;
    m.add_function(wrap_pyfunction!(channel_names, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
