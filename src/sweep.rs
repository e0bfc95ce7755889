//! Parameter sweeps: the stability analysis over a 1-D or 2-D grid of scenario values, in
//! parallel, in deterministic shards that merge back into the unsharded result.

use rayon::prelude::*;

use crate::analysis::general::Stability;
use crate::cancel::Cancel;
use crate::error::{Error, NumericError, ScenarioError};
use crate::model::matrices::MatrixModel;
use crate::scenario::{Scenario, Template};
use crate::shard::Shard;
use crate::stability::SearchOptions;
use crate::units::Units;

/// One swept scenario key: `steps` values evenly spaced from `from` to `to`, both included.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// `section.key`, any numeric scenario key (e.g. `aircraft.wing_position`).
    pub key: String,
    pub from: f64,
    pub to: f64,
    /// Number of values, >= 1 (1: just `from`).
    pub steps: usize,
}

impl Axis {
    /// The i-th value; the ends are exactly `from` and `to`. Interior values are rounded to 9
    /// decimal digits below the step, so -1.9 + 0.03 is -1.87 (as typed), not -1.8699999999999999.
    pub fn value(&self, i: usize) -> f64 {
        if self.steps <= 1 || i == 0 {
            return self.from;
        }
        if i + 1 == self.steps {
            return self.to;
        }
        let step = (self.to - self.from) / (self.steps - 1) as f64;
        if step == 0.0 {
            return self.from;
        }
        let v = self.from + step * i as f64;
        let decimals = (9 - step.abs().log10().floor() as i32).clamp(0, 17) as usize;
        format!("{v:.decimals$}").parse().unwrap_or(v)
    }

    /// `parameter`: the axis's name in [`SweepSpec`] (`axis`, `axis2`).
    fn check(&self, parameter: &'static str) -> Result<(), Error> {
        if self.steps == 0 || !self.from.is_finite() || !self.to.is_finite() {
            return Err(Error::InvalidAxis {
                parameter,
                from: self.from,
                to: self.to,
                steps: self.steps,
            });
        }
        Ok(())
    }
}

/// A sweep: one axis, or two (a map; the second varies fastest).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    pub axis: Axis,
    pub axis2: Option<Axis>,
    pub search: SearchOptions,
}

impl SweepSpec {
    /// Points in the whole sweep.
    pub fn len(&self) -> usize {
        self.axis.steps * self.axis2.as_ref().map_or(1, |a| a.steps)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// (value, value2) of point `index` (row-major: value outer, value2 inner).
    pub fn coords(&self, index: usize) -> (f64, Option<f64>) {
        match &self.axis2 {
            Some(a2) => (
                self.axis.value(index / a2.steps),
                Some(a2.value(index % a2.steps)),
            ),
            None => (self.axis.value(index), None),
        }
    }
}

/// Most values per sweep axis (and intervals of a speed search).
pub const MAX_AXIS_STEPS: usize = 1_000_000;
/// Most points of a sweep.
pub const MAX_POINTS: usize = 10_000_000;

/// A speed grid of `speeds` ratios of the reference speed from `from_ratio` to `to_ratio`,
/// both ends included (every count of a range is a number of values): finite,
/// 0 < from < to <= [`crate::scenario::MAX_SPEED_RATIO`], 2 ..= [`MAX_AXIS_STEPS`] + 1
/// speeds, or [`Error::InvalidParameter`] naming `speed_grid`. Returns the grid's intervals,
/// speeds - 1, which is what the searches and loci take.
pub fn speed_grid(from_ratio: f64, to_ratio: f64, speeds: usize) -> Result<usize, Error> {
    grid("speed_grid", from_ratio, to_ratio, speeds)
}

fn grid(
    parameter: &'static str,
    from_ratio: f64,
    to_ratio: f64,
    speeds: usize,
) -> Result<usize, Error> {
    use crate::io::short_number;
    let max = crate::scenario::MAX_SPEED_RATIO;
    if !(from_ratio.is_finite()
        && to_ratio.is_finite()
        && from_ratio > 0.0
        && to_ratio > from_ratio
        && to_ratio <= max
        && (2..=MAX_AXIS_STEPS + 1).contains(&speeds))
    {
        return Err(Error::InvalidParameter {
            parameter,
            expected: format!(
                "0 < from < to <= {max} and 2 ..= {} speeds",
                MAX_AXIS_STEPS + 1
            ),
            found: format!(
                "{} .. {}, {speeds}",
                short_number(from_ratio),
                short_number(to_ratio)
            ),
        });
    }
    Ok(speeds - 1)
}

/// The speed search at each sweep point: `speeds` ratios of the reference speed from
/// `from_ratio` to `to_ratio`, both included, on which the crossings are bracketed before
/// bisection. Refuses (`search`) what [`speed_grid`] refuses, then (`speed_steps`) fewer than
/// 3 speeds.
pub fn search(from_ratio: f64, to_ratio: f64, speeds: usize) -> Result<SearchOptions, Error> {
    let steps = grid("search", from_ratio, to_ratio, speeds)?;
    if speeds < 3 {
        return Err(Error::InvalidParameter {
            parameter: "speed_steps",
            expected: "at least 3 speeds".into(),
            found: speeds.to_string(),
        });
    }
    Ok(SearchOptions {
        from_ratio,
        to_ratio,
        steps,
        ..SearchOptions::default()
    })
}

impl SweepSpec {
    /// Refuses (`points`) more than [`MAX_AXIS_STEPS`] values on an axis or [`MAX_POINTS`] in
    /// all, before any work; [`run`] checks the axes' bounds.
    pub fn check(&self) -> Result<(), Error> {
        let steps = self.axis.steps;
        let steps2 = self.axis2.as_ref().map_or(1, |a| a.steps);
        let points = steps
            .checked_mul(steps2)
            .filter(|&p| p <= MAX_POINTS && steps <= MAX_AXIS_STEPS && steps2 <= MAX_AXIS_STEPS);
        if points.is_none() {
            return Err(Error::InvalidParameter {
                parameter: "points",
                expected: format!(
                    "at most {MAX_AXIS_STEPS} per axis and {MAX_POINTS} points in all"
                ),
                found: format!("{steps} x {steps2}"),
            });
        }
        Ok(())
    }
}

/// One evaluated point.
#[derive(Debug, Clone)]
pub struct Point<S = Stability> {
    pub index: usize,
    pub value: f64,
    pub value2: Option<f64>,
    pub units: Units,
    /// The analysis, or why it failed at this point (numerical trouble).
    pub result: Result<S, String>,
}

/// A sweep's (or a shard's) points, in index order.
#[derive(Debug, Clone)]
pub struct SweepResult<S = Stability> {
    pub scenario: String,
    /// [`Template::fingerprint`] of the base scenario.
    pub fingerprint: String,
    pub spec: SweepSpec,
    pub shard: Shard,
    pub points: Vec<Point<S>>,
}

impl SweepResult {
    /// Whether the points are the paper aircraft's (they carry its closed forms).
    pub fn is_paper(&self) -> bool {
        self.points
            .iter()
            .find_map(|p| p.result.as_ref().ok())
            .is_some_and(|s| s.paper.is_some())
    }
}

fn overrides(spec: &SweepSpec, value: f64, value2: Option<f64>) -> Vec<String> {
    let mut o = vec![format!("{}={}", spec.axis.key, toml_number(value))];
    if let (Some(a2), Some(v2)) = (&spec.axis2, value2) {
        o.push(format!("{}={}", a2.key, toml_number(v2)));
    }
    o
}

/// `v` as a TOML value: a whole number (below 2^53) as an integer, so an integer key
/// (`aerodynamics.fit_terms`) takes it and a real key reads it as the same f64; otherwise `{:?}`,
/// the shortest string that parses back to the same f64.
fn toml_number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 9.007_199_254_740_992e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:?}")
    }
}

/// The stability analysis of a scenario's model over `search`'s ratios of its reference speed
/// (speeds when it has none), at the scenario's density: one analysis for every model, the
/// paper aircraft's closed forms attached ([`Stability::paper`]). `adaptive`: the default
/// search of a large model (continuation above 24 roots) instead of `search.steps` intervals.
pub fn analyze(
    sc: &Scenario,
    search: &SearchOptions,
    adaptive: bool,
) -> Result<Stability, NumericError> {
    analyze_model(sc, &sc.model(), search, adaptive, &Cancel::new())
}

/// [`analyze`] on `m`, the scenario's model ([`Scenario::model`]) when the caller holds it
/// already (the paper aircraft's is built on each call of `Scenario::model`). A raised
/// `cancel` stops it within one speed of the search with [`NumericError::Cancelled`].
pub fn analyze_model(
    sc: &Scenario,
    m: &MatrixModel,
    search: &SearchOptions,
    adaptive: bool,
    cancel: &Cancel,
) -> Result<Stability, NumericError> {
    use crate::analysis::general::{self, CrossingMethod};
    let r = m.reference_speed.unwrap_or(1.0);
    let (v0, v1) = (search.from_ratio * r, search.to_ratio * r);
    let (steps, method) = if adaptive {
        (general::DEFAULT_STEPS, CrossingMethod::AutoAdaptive)
    } else {
        (search.steps, CrossingMethod::Auto)
    };
    let st = general::stability_cancellable(m, sc.flight.density, v0, v1, steps, method, cancel)?;
    Ok(match sc.closed_forms() {
        Some(p) => st.with_paper(p, sc.units),
        None => st,
    })
}

/// Evaluates the shard's points of `spec` ([`SweepSpec::check`]ed) on `template` in parallel;
/// `tick` is called once per finished point (from worker threads). Every point's scenario is
/// validated before any analysis runs, so a bad value fails the whole sweep with the key and
/// value named. A raised `cancel` stops the sweep before its next point with
/// [`Error::Cancelled`].
pub fn run(
    template: &Template,
    spec: &SweepSpec,
    shard: Shard,
    tick: &(dyn Fn() + Sync),
    cancel: &Cancel,
) -> Result<SweepResult, Error> {
    spec.check()?;
    run_with(template, spec, shard, (tick, cancel), &|sc| {
        analyze(sc, &spec.search, false).map_err(|e| e.to_string())
    })
}

/// The three aerodynamic theories ([`crate::analysis::compare`]) at each point of a sweep of the
/// paper aircraft: the paper's Fig. 6/7 with quasi-steady, lag-state and p-k boundaries.
pub fn run_compare(
    template: &Template,
    spec: &SweepSpec,
    shard: Shard,
    tick: &(dyn Fn() + Sync),
) -> Result<SweepResult<crate::analysis::compare::Comparison>, Error> {
    run_with(template, spec, shard, (tick, &Cancel::new()), &|sc| {
        if !sc.is_paper() {
            return Err(
                "compare: the theories are the paper aircraft's; this point names a model file"
                    .into(),
            );
        }
        let s = &spec.search;
        crate::analysis::compare::compare(
            &sc.paper_model(),
            &sc.aero,
            sc.wagner_fit.as_ref(),
            &crate::analysis::compare::CompareOptions {
                from_ratio: s.from_ratio,
                to_ratio: s.to_ratio,
                steps: s.steps,
                ..Default::default()
            },
        )
        .map_err(|e| e.to_string())
    })
}

/// The progress tick (once per finished point) and the cancellation flag of a sweep.
type Watch<'a> = (&'a (dyn Fn() + Sync), &'a Cancel);

fn run_with<S: Send>(
    template: &Template,
    spec: &SweepSpec,
    shard: Shard,
    (tick, cancel): Watch<'_>,
    analyze: &(dyn Fn(&Scenario) -> Result<S, String> + Sync),
) -> Result<SweepResult<S>, Error> {
    spec.axis.check("axis")?;
    if let Some(a2) = &spec.axis2 {
        a2.check("axis2")?;
        if a2.key == spec.axis.key {
            return Err(Error::SameAxisKey {
                key: a2.key.clone(),
            });
        }
    }
    let range = shard.range(spec.len());
    type Checked = Result<(usize, f64, Option<f64>, Scenario), Error>;
    let checked: Vec<Checked> = range
        .into_par_iter()
        .map(|i| {
            cancel.check()?;
            let (v, v2) = spec.coords(i);
            let sc = template
                .instantiate(&overrides(spec, v, v2))
                .map_err(|e| point_error(e, spec, v, v2))?;
            Ok((i, v, v2, sc))
        })
        .collect();
    // The first bad point in sweep order, whichever thread found it first.
    let scenarios: Vec<(usize, f64, Option<f64>, Scenario)> =
        checked.into_iter().collect::<Result<_, Error>>()?;
    let points = scenarios
        .into_par_iter()
        .map(|(index, value, value2, sc)| {
            cancel.check()?;
            let result = analyze(&sc);
            tick();
            Ok(Point {
                index,
                value,
                value2,
                units: sc.units,
                result,
            })
        })
        .collect::<Result<_, Error>>()?;
    Ok(SweepResult {
        scenario: template.name(),
        fingerprint: template.fingerprint(),
        spec: spec.clone(),
        shard,
        points,
    })
}

fn point_error(e: ScenarioError, spec: &SweepSpec, v: f64, v2: Option<f64>) -> Error {
    let at = match (&spec.axis2, v2) {
        (Some(a2), Some(v2)) => format!("{} = {v}, {} = {v2}", spec.axis.key, a2.key),
        _ => format!("{} = {v}", spec.axis.key),
    };
    Error::AtSweepPoint { at, source: e }
}

/// What `margins` studies: speeds as ratios of the reference speed, the requirement's limit
/// speed, the frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct MarginRequest {
    /// Lowest speed, V / V_ref (> 0, default 0.1).
    pub from_ratio: f64,
    /// Highest speed, V / V_ref; None: 1.2 times the limit speed, or 1.5 without one.
    pub to_ratio: Option<f64>,
    /// Speeds from `from_ratio` to `to_ratio`, both included (>= 2, default 21).
    pub speeds: usize,
    /// V_L / V_ref; None: the open loop's first flutter or divergence onset.
    pub limit_speed_ratio: Option<f64>,
    pub options: crate::analysis::margins::MarginOptions,
}

impl Default for MarginRequest {
    fn default() -> Self {
        MarginRequest {
            from_ratio: 0.1,
            to_ratio: None,
            speeds: 21,
            limit_speed_ratio: None,
            options: Default::default(),
        }
    }
}

/// The margins of the scenario's control loop ([`crate::analysis::margins::study`]) over the
/// request's speeds; the limit speed defaults to the open loop's first instability. A
/// scenario without a loop, or a bad range, is an error naming the parameter. A raised
/// `cancel` stops it within one speed with [`crate::error::Error::Cancelled`].
pub fn margins(
    sc: &Scenario,
    req: &MarginRequest,
    cancel: &Cancel,
) -> Result<crate::analysis::margins::MarginStudy, crate::error::Error> {
    use crate::error::Error;
    let bad = |parameter: &'static str, what: String| Error::NotFound { parameter, what };
    let Some((lp, open)) = sc.plant.control.clone() else {
        return Err(bad(
            "scenario",
            format!(
                "{}: no control loop to break: margins need [[control.surface]] and [control.law] (and the loop closed)",
                sc.source.display()
            ),
        ));
    };
    let r = open.reference_speed.unwrap_or(1.0);
    let (limit, source) = match req.limit_speed_ratio {
        Some(x) if x.is_finite() && x > 0.0 => (x * r, "given".to_string()),
        Some(x) => {
            return Err(bad(
                "limit_speed_ratio",
                format!("limit_speed_ratio: expected a ratio > 0, found {x}"),
            ));
        }
        None => {
            let st = analyze_model(sc, &open, &SearchOptions::default(), true, cancel)?;
            match st.critical_speed {
                Some(v) => (v, format!("the open loop's {} onset", st.critical.words())),
                None => (
                    f64::INFINITY,
                    "none (the open loop is stable over the search)".into(),
                ),
            }
        }
    };
    let to = req.to_ratio.unwrap_or(if limit.is_finite() {
        1.2 * limit / r
    } else {
        1.5
    });
    let from = req.from_ratio;
    if !(from.is_finite() && from > 0.0 && to.is_finite() && to > from && req.speeds >= 2) {
        return Err(bad(
            "speeds",
            format!(
                "from_ratio/to_ratio/speeds: expected 0 < from < to and at least 2 speeds, found {from} .. {to}, {}",
                req.speeds
            ),
        ));
    }
    let points = req.options.points_per_decade;
    if !(10..=100_000).contains(&points) {
        return Err(bad(
            "points_per_decade",
            format!("points_per_decade: expected 10 to 100000, found {points}"),
        ));
    }
    let n = req.speeds - 1;
    let speeds: Vec<f64> = (0..=n)
        .map(|i| (from + (to - from) * i as f64 / n as f64) * r)
        .collect();
    Ok(crate::analysis::margins::study(
        &open,
        &lp,
        sc.flight.density,
        &speeds,
        limit,
        &source,
        &req.options,
        cancel,
    )?)
}
