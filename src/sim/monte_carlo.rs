//! Monte Carlo turbulence: N seeds of one turbulence field flown in parallel, each output's RMS
//! with its confidence interval, beside the frequency-domain RMS of the same spectrum.

use nalgebra::allocator::Allocator;
use nalgebra::{DVector, DefaultAllocator, Dim, OVector};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{Error, NumericError};
use crate::inputs::{Filter, GustField};
use crate::inputs::{Gust, GustShape};
use crate::integrate::{self, Dynamics, Flow, Grid, Settings};
use crate::model::assembly::LinearSystem;
use crate::model::{Aeroelastic, FlightPoint};
use crate::scenario::Scenario;
use crate::shard::Shard;
use crate::statespace::{Mat6, StateSpace, Vec6};

/// A Monte Carlo set. Every run starts at rest in stationary turbulence (the filter state drawn
/// from its stationary covariance), discards `settle_s` of the aircraft's transient and averages
/// y^2 over the next `duration_s`; the scenario's own gusts and initial state are not used.
#[derive(Debug, Clone)]
pub struct Options {
    pub filter: Filter,
    /// sigma_w [ft/s | m/s], > 0
    pub sigma: f64,
    /// L [ft | m], > 0
    pub scale_length: f64,
    /// N >= 2 runs, seeds seed, seed + 1, ..
    pub runs: usize,
    pub seed: u64,
    /// Averaging time per run [s], default 60
    pub duration_s: f64,
    /// Transient discarded per run [s], default 10
    pub settle_s: f64,
    pub shard: Shard,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            filter: Filter::VonKarman,
            sigma: 1.0,
            scale_length: 2500.0,
            runs: 200,
            seed: 0,
            duration_s: 60.0,
            settle_s: 10.0,
            shard: Shard::WHOLE,
        }
    }
}

/// Per-run mean squares of every output: what shards carry to `merge`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Runs {
    pub seeds: Vec<u64>,
    /// [output][run]: mean of y^2 over the averaging window
    pub mean_square: Vec<Vec<f64>>,
}

/// One output's Monte Carlo RMS.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct OutputRms {
    pub name: String,
    pub unit: String,
    /// sqrt(mean over runs of the run's mean square)
    pub rms: f64,
    /// 95 % interval: the square roots of mean +- 1.96 standard errors of the mean square
    /// (normal approximation over runs).
    pub ci_low: f64,
    pub ci_high: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct McResult {
    pub runs: usize,
    pub outputs: Vec<OutputRms>,
    pub per_run: Runs,
}

/// Statistics over the runs in `per_run`.
pub fn summarize(names: &[(String, String)], per_run: Runs) -> McResult {
    let n = per_run.seeds.len();
    let outputs = names
        .iter()
        .zip(&per_run.mean_square)
        .map(|((name, unit), ms)| {
            let mean = ms.iter().sum::<f64>() / n as f64;
            let var = if n > 1 {
                ms.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (n - 1) as f64
            } else {
                f64::INFINITY
            };
            let se = (var / n as f64).sqrt();
            OutputRms {
                name: name.clone(),
                unit: unit.clone(),
                rms: mean.sqrt(),
                ci_low: (mean - 1.96 * se).max(0.0).sqrt(),
                ci_high: (mean + 1.96 * se).sqrt(),
            }
        })
        .collect();
    McResult {
        runs: n,
        outputs,
        per_run,
    }
}

/// (name, unit) of the model's outputs, in the order of [`Runs::mean_square`].
pub fn output_names(model: &dyn Aeroelastic) -> Vec<(String, String)> {
    model
        .outputs()
        .iter()
        .map(|o| (o.name.clone(), o.unit.clone()))
        .collect()
}

/// Flies this shard's runs of `opts` for `model` at speed `v` [ft/s | m/s] with the scenario's
/// density, output rate and integration settings, in parallel.
pub fn run(
    sc: &Scenario,
    model: &dyn Aeroelastic,
    v: f64,
    opts: &Options,
    tick: &(dyn Fn() + Sync),
) -> Result<McResult, Error> {
    let sim = &sc.simulation;
    let flight = FlightPoint {
        speed: v,
        density: sc.flight.density,
    };
    let so = model.second_order(&flight);
    let mut sys = LinearSystem::assemble(&so)?;
    // The loop's position limits: the runs are nonlinear then (the scenario's model is the
    // one flown here).
    if let Some((lp, open)) = &sc.plant.control {
        sys.saturations =
            crate::model::control::saturations(lp, open, &sc.model(), &so, &sys, &flight)?;
    }
    let rows: Vec<(DVector<f64>, f64)> = model
        .output_rows(&flight)
        .iter()
        .map(|o| sys.output_row(o))
        .collect();
    let dt = 1.0 / sim.output_rate_hz;
    let grid = Grid {
        dt,
        n: ((opts.settle_s + opts.duration_s) / dt).round() as usize,
    };
    let first = (opts.settle_s / dt).round() as usize;
    let settings = Settings {
        method: sim.method,
        rtol: sim.rtol,
        atol: sim.atol,
        rk4_step_s: sim.step_s,
        ..Settings::default()
    };
    let seeds: Vec<u64> = opts
        .shard
        .range(opts.runs)
        .map(|i| opts.seed.wrapping_add(i as u64))
        .collect();
    let batch = Batch {
        seeds: &seeds,
        opts,
        v,
        grid,
        first,
        settings: &settings,
        tick,
    };
    let per_seed = fly_seeds(&sys, &rows, &batch);
    let mut mean_square = vec![Vec::with_capacity(seeds.len()); rows.len()];
    for r in per_seed {
        for (k, m) in r?.into_iter().enumerate() {
            mean_square[k].push(m);
        }
    }
    Ok(summarize(&output_names(model), Runs { seeds, mean_square }))
}

/// What every seed's run shares, one argument for [`fly_all`]: the seeds, the field's options
/// and speed, the output grid, the first sample averaged, the settings and the progress tick.
#[derive(Clone, Copy)]
struct Batch<'a> {
    seeds: &'a [u64],
    opts: &'a Options,
    v: f64,
    grid: Grid,
    first: usize,
    settings: &'a Settings,
    tick: &'a (dyn Fn() + Sync),
}

/// Which system the seeds fly: the fixed-size one for six states without limits, else `sys`.
fn fly_seeds(
    sys: &LinearSystem,
    rows: &[(DVector<f64>, f64)],
    b: &Batch,
) -> Vec<Result<Vec<f64>, NumericError>> {
    // Six states (the paper aircraft, quasi-steady) fly the fixed-size system: ~5x faster than
    // the heap-allocated one under ode_solvers.
    if sys.states() == 6 && sys.saturations.is_empty() {
        let ss = StateSpace {
            a: Mat6::from_iterator(sys.a.iter().copied()),
            g: Vec6::from_iterator(sys.g.iter().copied()),
            speed: b.v,
        };
        let rows6: Vec<(Vec6, f64)> = rows
            .iter()
            .map(|(c, d)| (Vec6::from_iterator(c.iter().copied()), *d))
            .collect();
        fly_all(&ss, Vec6::zeros(), &rows6, b)
    } else {
        fly_all(sys, DVector::zeros(sys.states()), rows, b)
    }
}

/// Every seed's mean squares of y = c . x + d w_g, in parallel.
fn fly_all<D: Dim, S: Dynamics<D> + Sync>(
    sys: &S,
    x0: OVector<f64, D>,
    rows: &[(OVector<f64, D>, f64)],
    b: &Batch,
) -> Vec<Result<Vec<f64>, NumericError>>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>> + Sync,
{
    let Batch {
        seeds,
        opts,
        v,
        grid,
        first,
        settings,
        tick,
    } = *b;
    let dt = grid.dt;
    seeds
        .par_iter()
        .map(|&seed| {
            let (sigma, scale_length, duration) = (opts.sigma, opts.scale_length, None);
            let shape = match opts.filter {
                Filter::Dryden => GustShape::Dryden {
                    sigma,
                    scale_length,
                    seed,
                    duration,
                },
                Filter::VonKarman => GustShape::VonKarman {
                    sigma,
                    scale_length,
                    seed,
                    duration,
                },
            };
            let mut field = GustField::new(&[Gust { start: 0.0, shape }], v, dt);
            let mut acc = vec![0.0; rows.len()];
            let mut sink = |k: usize, _t: f64, x: &OVector<f64, D>, w: f64| {
                if k > first {
                    for ((c, d), a) in rows.iter().zip(acc.iter_mut()) {
                        let y = c.dot(x) + d * w;
                        *a += y * y;
                    }
                }
                Flow::Continue
            };
            let out = integrate::run(
                sys,
                &mut field,
                x0.clone(),
                grid,
                settings,
                &|_: &OVector<f64, D>| false,
                &mut sink,
            )?;
            if let Some((t, _)) = out.limit_hit {
                return Err(NumericError::Integration {
                    t_s: t,
                    detail: format!(
                        "seed {seed}: the response is not finite (unstable at this speed?)"
                    ),
                });
            }
            tick();
            let m = (grid.n - first) as f64;
            Ok(acc.into_iter().map(|a| a / m).collect())
        })
        .collect()
}

/// Joins shards' runs (from their JSON) into one set; the same seed twice is an error.
pub fn merge(parts: &[(String, Runs)]) -> Result<Runs, Error> {
    let mut all = Runs {
        seeds: Vec::new(),
        mean_square: Vec::new(),
    };
    for (name, r) in parts {
        if all.seeds.is_empty() && all.mean_square.is_empty() {
            all.mean_square = vec![Vec::new(); r.mean_square.len()];
        }
        if r.mean_square.len() != all.mean_square.len()
            || r.mean_square.iter().any(|m| m.len() != r.seeds.len())
        {
            return Err(Error::BadData {
                file: name.into(),
                what: format!(
                    "expected the outputs of the other shards, {} per run",
                    all.mean_square.len()
                ),
            });
        }
        for s in &r.seeds {
            if all.seeds.contains(s) {
                return Err(Error::BadData {
                    file: name.into(),
                    what: format!("seed {s} is already in another shard"),
                });
            }
        }
        all.seeds.extend(&r.seeds);
        for (a, m) in all.mean_square.iter_mut().zip(&r.mean_square) {
            a.extend(m);
        }
    }
    Ok(all)
}
