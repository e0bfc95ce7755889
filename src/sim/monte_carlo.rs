//! Monte Carlo turbulence: N seeds of one turbulence field flown in parallel, each output's RMS
//! with its confidence interval, beside the frequency-domain RMS of the same spectrum.

use nalgebra::allocator::Allocator;
use nalgebra::{DVector, DefaultAllocator, Dim, OVector};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::cancel::Cancel;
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
/// density, output rate and integration settings, in parallel. `tick` is called once per
/// finished run (from worker threads); a raised `cancel` stops every run within 1,024 samples
/// and the set with [`Error::Cancelled`].
pub fn run(
    sc: &Scenario,
    model: &dyn Aeroelastic,
    v: f64,
    opts: &Options,
    tick: &(dyn Fn() + Sync),
    cancel: &Cancel,
) -> Result<McResult, Error> {
    let plan = Plan::new(sc, model, v, opts)?;
    let batch = plan.batch(opts, v, (tick, cancel));
    let per_seed = fly_seeds(&plan.sys, &plan.rows, &batch);
    let mut mean_square = vec![Vec::with_capacity(plan.seeds.len()); plan.rows.len()];
    for r in per_seed {
        for (k, m) in r?.into_iter().enumerate() {
            mean_square[k].push(m);
        }
    }
    let seeds = plan.seeds;
    Ok(summarize(&output_names(model), Runs { seeds, mean_square }))
}

/// What [`run`] flies: the system with its limits, the output rows, the grid, the first sample
/// averaged, the integration settings and this shard's seeds.
struct Plan {
    sys: LinearSystem,
    rows: Vec<(DVector<f64>, f64)>,
    grid: Grid,
    first: usize,
    settings: Settings,
    seeds: Vec<u64>,
}

impl Plan {
    fn new(sc: &Scenario, model: &dyn Aeroelastic, v: f64, opts: &Options) -> Result<Plan, Error> {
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
        let settings = sim.settings();
        let seeds: Vec<u64> = opts
            .shard
            .range(opts.runs)
            .map(|i| opts.seed.wrapping_add(i as u64))
            .collect();
        Ok(Plan {
            sys,
            rows,
            grid,
            first: (opts.settle_s / dt).round() as usize,
            settings,
            seeds,
        })
    }

    fn batch<'a>(&'a self, opts: &'a Options, v: f64, (tick, cancel): Watch<'a>) -> Batch<'a> {
        Batch {
            seeds: &self.seeds,
            opts,
            v,
            grid: self.grid,
            first: self.first,
            settings: &self.settings,
            tick,
            cancel,
        }
    }
}

/// The progress tick (once per finished run) and the cancellation flag of a set.
type Watch<'a> = (&'a (dyn Fn() + Sync), &'a Cancel);

/// What every seed's run shares, one argument for [`fly_all`]: the seeds, the field's options
/// and speed, the output grid, the first sample averaged, the settings, the progress tick and
/// the cancellation flag.
#[derive(Clone, Copy)]
struct Batch<'a> {
    seeds: &'a [u64],
    opts: &'a Options,
    v: f64,
    grid: Grid,
    first: usize,
    settings: &'a Settings,
    tick: &'a (dyn Fn() + Sync),
    cancel: &'a Cancel,
}

/// Which system the seeds fly: the fixed-size one for six states without limits, else `sys`.
fn fly_seeds(sys: &LinearSystem, rows: &[(DVector<f64>, f64)], b: &Batch) -> SeedResults {
    if sys.saturations.is_empty()
        && let Some(runs) = fly_batched(sys, rows, b)
    {
        return runs;
    }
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

/// Outputs summed together: four lanes, held in registers over a sample's states.
const LANES: usize = 4;

/// The running sums of y_i^2, y_i = c_i . x + d_i w_g, over every output i at once.
struct SquareSums {
    /// Block b of [`LANES`] outputs, state j, lane l at (b n + j) LANES + l; outputs past the
    /// last are zero rows.
    ct: Vec<f64>,
    d: Vec<f64>,
    sums: Vec<f64>,
    /// The outputs' count (`sums` holds whole blocks).
    p: usize,
}

impl SquareSums {
    fn new<D: Dim>(rows: &[(OVector<f64, D>, f64)]) -> Self
    where
        DefaultAllocator: Allocator<D>,
    {
        let p = rows.len();
        let n = rows.first().map_or(0, |(c, _)| c.len());
        let padded = p.div_ceil(LANES) * LANES;
        let mut ct = vec![0.0; n * padded];
        let mut d = vec![0.0; padded];
        for (i, (c, di)) in rows.iter().enumerate() {
            let (b, l) = (i / LANES, i % LANES);
            for (j, v) in c.iter().enumerate() {
                ct[(b * n + j) * LANES + l] = *v;
            }
            d[i] = *di;
        }
        SquareSums {
            ct,
            d,
            sums: vec![0.0; padded],
            p,
        }
    }

    /// Adds one sample's squares. Each y_i sums c_i[j] x[j] in index order, as a dot product of
    /// up to eight terms does (so the paper aircraft's six states give the same bits).
    fn add(&mut self, x: &[f64], w: f64) {
        let n = x.len();
        if n == 0 {
            return;
        }
        let blocks = self.ct.chunks_exact(n * LANES);
        let sums = self.sums.chunks_exact_mut(LANES);
        for ((c, s), d) in blocks.zip(sums).zip(self.d.chunks_exact(LANES)) {
            let mut y = [0.0; LANES];
            for l in 0..LANES {
                y[l] = c[l] * x[0];
            }
            for (cj, xj) in c[LANES..].chunks_exact(LANES).zip(&x[1..]) {
                for l in 0..LANES {
                    y[l] += cj[l] * xj;
                }
            }
            for l in 0..LANES {
                let v = y[l] + d[l] * w;
                s[l] += v * v;
            }
        }
    }

    /// The mean squares over `m` samples, one per output.
    fn means(mut self, m: f64) -> Vec<f64> {
        self.sums.truncate(self.p);
        self.sums.into_iter().map(|a| a / m).collect()
    }
}

/// The turbulence field of one seed, from t = 0 on, sampled every `dt` [s] at speed `v`.
fn turbulence(opts: &Options, seed: u64, v: f64, dt: f64) -> GustField {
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
    GustField::new(&[Gust { start: 0.0, shape }], v, dt)
}

/// The seeds' mean squares by [`integrate::run_batch`]: one batch of seeds per thread, every
/// seed of a batch stepped together. `None` where the batch kernel does not apply (it needs
/// the `exact` method); the results are the bits of flying the seeds one by one.
fn fly_batched(sys: &LinearSystem, rows: &[(DVector<f64>, f64)], b: &Batch) -> Option<SeedResults> {
    if b.settings.method != integrate::Method::Exact || b.seeds.is_empty() {
        return None;
    }
    let per_thread = b.seeds.len().div_ceil(rayon::current_num_threads().max(1));
    let batches: Vec<Option<SeedResults>> = b
        .seeds
        .par_chunks(per_thread)
        .map(|seeds| fly_batch(sys, rows, b, seeds))
        .collect();
    batches
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .map(|v| v.into_iter().flatten().collect())
}

/// One batch of [`fly_batched`]: `None` if the kernel does not apply.
fn fly_batch(
    sys: &LinearSystem,
    rows: &[(DVector<f64>, f64)],
    b: &Batch,
    seeds: &[u64],
) -> Option<SeedResults> {
    let (grid, first, runs) = (b.grid, b.first, seeds.len());
    let mut fields: Vec<GustField> = seeds
        .iter()
        .map(|&s| turbulence(b.opts, s, b.v, grid.dt))
        .collect();
    let mut sums = BatchSums::new(rows, runs);
    let x0 = DVector::zeros(sys.states());
    // Every seed's samples of a chunk are read at every step: a short chunk keeps them all in
    // cache (200 seeds x 2048 samples was 3 MB); where chunks end changes no sample.
    let chunk = b.settings.chunk_samples.min(BATCH_CHUNK);
    let mut emit = |k: usize, x: &[f64], w: &[f64]| {
        if k.is_multiple_of(1024) && b.cancel.is_cancelled() {
            return Flow::Stop;
        }
        if k > first {
            sums.add(x, w);
        }
        Flow::Continue
    };
    let outcome = integrate::run_batch(sys, &mut fields, &x0, grid, chunk, &mut emit);
    if b.cancel.is_cancelled() {
        return Some(vec![Err(Error::Cancelled)]);
    }
    let stop = match outcome {
        Ok(None) => return None,
        Ok(Some(stop)) => stop,
        Err(e) => return Some(vec![Err(e.into())]),
    };
    if let Some(s) = stop {
        return Some(vec![Err(not_finite(seeds[s.run], s.t_s).into())]);
    }
    let m = (grid.n - first) as f64;
    let means = sums.means(m);
    seeds.iter().for_each(|_| (b.tick)());
    Some(means)
}

/// Every seed's mean squares (one per output), or why its run failed.
type SeedResults = Vec<Result<Vec<f64>, Error>>;

/// Samples of turbulence a batch generates per seed at a time.
const BATCH_CHUNK: usize = 128;

/// A seed whose response left the finite numbers at `t_s` [s].
fn not_finite(seed: u64, t_s: f64) -> NumericError {
    NumericError::Integration {
        t_s,
        detail: format!("seed {seed}: the response is not finite (unstable at this speed?)"),
    }
}

/// [`SquareSums`] for a batch of runs in [`integrate::run_batch`]'s layout (state i of run r
/// at i R + r, R a multiple of [`integrate::BATCH_LANES`]): output o of run r sums
/// c_o[j] x[j][r] in index order, adds d_o w_r and accumulates the square, a block of runs at
/// a time in registers.
struct BatchSums {
    /// Each output's nonzero (j, c_j) in index order, and d. The zeros a dot product adds
    /// change a sum by at most its sign when it is zero, which the square removes: the same
    /// bits with a third of the products (most outputs are one state or a few).
    rows: Vec<(Vec<(usize, f64)>, f64)>,
    /// Output o of run r at o R + r.
    sums: Vec<f64>,
    /// R, and the runs that are real (the rest pad the last block).
    stride: usize,
    runs: usize,
}

impl BatchSums {
    fn new(rows: &[(DVector<f64>, f64)], runs: usize) -> Self {
        let stride = runs.div_ceil(integrate::BATCH_LANES) * integrate::BATCH_LANES;
        let sparse = |c: &DVector<f64>| {
            c.iter()
                .copied()
                .enumerate()
                .filter(|&(_, v)| v != 0.0)
                .collect()
        };
        BatchSums {
            rows: rows.iter().map(|(c, d)| (sparse(c), *d)).collect(),
            sums: vec![0.0; rows.len() * stride],
            stride,
            runs,
        }
    }

    fn add(&mut self, x: &[f64], w: &[f64]) {
        const L: usize = integrate::BATCH_LANES;
        let stride = self.stride;
        for ((c, d), sums) in self.rows.iter().zip(self.sums.chunks_exact_mut(stride)) {
            for (b, s) in sums.chunks_exact_mut(L).enumerate() {
                let r = b * L;
                let mut y = [0.0; L];
                if let Some(&(j0, c0)) = c.first() {
                    let x0 = integrate::lanes(x, j0 * stride + r);
                    for l in 0..L {
                        y[l] = c0 * x0[l];
                    }
                }
                for &(j, cj) in c.iter().skip(1) {
                    let xj = integrate::lanes(x, j * stride + r);
                    for l in 0..L {
                        y[l] += cj * xj[l];
                    }
                }
                let wb = integrate::lanes(w, r);
                let s: &mut [f64; L] = s.try_into().expect("a block of lanes");
                for l in 0..L {
                    let v = y[l] + d * wb[l];
                    s[l] += v * v;
                }
            }
        }
    }

    /// Every run's mean squares over `m` samples, one vector (per output) per run.
    fn means(&self, m: f64) -> SeedResults {
        (0..self.runs)
            .map(|r| {
                Ok(self
                    .sums
                    .iter()
                    .skip(r)
                    .step_by(self.stride)
                    .map(|s| s / m)
                    .collect())
            })
            .collect()
    }
}

/// Every seed's mean squares of y = c . x + d w_g, in parallel.
fn fly_all<D: Dim, S: Dynamics<D> + Sync>(
    sys: &S,
    x0: OVector<f64, D>,
    rows: &[(OVector<f64, D>, f64)],
    b: &Batch,
) -> SeedResults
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
        cancel,
    } = *b;
    let dt = grid.dt;
    seeds
        .par_iter()
        .map(|&seed| {
            cancel.check()?;
            let mut field = turbulence(opts, seed, v, dt);
            let mut acc = SquareSums::new(rows);
            let mut sink = |k: usize, _t: f64, x: &OVector<f64, D>, w: f64| {
                if k.is_multiple_of(1024) && cancel.is_cancelled() {
                    return Flow::Stop;
                }
                if k > first {
                    acc.add(x.as_slice(), w);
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
            cancel.check()?;
            if let Some((t, _)) = out.limit_hit {
                return Err(not_finite(seed, t).into());
            }
            tick();
            let m = (grid.n - first) as f64;
            Ok(acc.means(m))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::Method;

    /// The plan of `runs` Dryden seeds of `path` (with `sets`) at its own speed, by `exact`.
    fn plan(path: &str, sets: &[&str], runs: usize, duration_s: f64) -> (Plan, Options, f64) {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        sets.push("simulation.method=\"exact\"".into());
        let sc = crate::scenario::load(&root.join(path), &sets).unwrap();
        let (mm, v) = crate::simulate::matrix_model_of(&sc);
        let opts = Options {
            filter: Filter::Dryden,
            sigma: 5.0,
            scale_length: 1750.0,
            runs,
            seed: 7,
            duration_s,
            settle_s: 1.0,
            ..Options::default()
        };
        let plan = Plan::new(&sc, mm.as_ref(), v, &opts).unwrap();
        assert_eq!(plan.settings.method, Method::Exact);
        (plan, opts, v)
    }

    /// Both ways of flying the seeds: all together, and one by one on the heap-allocated path.
    fn both(path: &str, sets: &[&str], runs: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let (plan, opts, v) = plan(path, sets, runs, 3.0);
        let cancel = Cancel::new();
        let b = plan.batch(&opts, v, (&|| {}, &cancel));
        let together =
            fly_batched(&plan.sys, &plan.rows, &b).expect("turbulence alone on the grid");
        let x0 = DVector::zeros(plan.sys.states());
        let alone = fly_all(&plan.sys, x0, &plan.rows, &b);
        let ok = |r: SeedResults| -> Vec<Vec<f64>> { r.into_iter().map(|m| m.unwrap()).collect() };
        (ok(together), ok(alone))
    }

    #[test]
    fn val_seeds_flown_together_are_the_bits_of_flying_them_one_by_one() {
        // 13 seeds: one whole block of lanes and a padded one, on the paper aircraft's six
        // states, where a dot product sums in index order as the batch does.
        let (together, alone) = both("scenarios/dryden.toml", &[], 13);
        assert_eq!(together.len(), 13);
        for (t, a) in together.iter().zip(&alone) {
            assert!(t.iter().all(|v| *v > 0.0), "{t:?}");
            assert_eq!(t, a);
        }
    }

    #[test]
    fn val_seeds_flown_together_match_one_by_one_with_lag_states() {
        // 12 states (Wagner lags): nalgebra's dot sums eight lanes from eight terms on, the batch
        // in index order, so the sums may differ in the last bits only.
        let (together, alone) = both("scenarios/case1_x045_unsteady.toml", &[], 3);
        for (t, a) in together.iter().zip(&alone) {
            for (x, y) in t.iter().zip(a) {
                assert!((x - y).abs() <= 1e-13 * y.abs(), "{x} vs {y}");
            }
        }
    }

    #[test]
    fn val_an_unstable_batch_names_a_seed_of_the_batch() {
        // At 2.5 V_DC a real root at +109 1/s (flexfly modes) takes the response past f64
        // (e^709) in about 7 s.
        let (plan, opts, v) = plan(
            "scenarios/dryden.toml",
            &["flight.speed_ratio=2.5"],
            4,
            20.0,
        );
        let cancel = Cancel::new();
        let b = plan.batch(&opts, v, (&|| {}, &cancel));
        let out = fly_batched(&plan.sys, &plan.rows, &b).unwrap();
        let err = out
            .into_iter()
            .find_map(|r| r.err())
            .expect("a seed failed");
        let text = err.to_string();
        assert!(text.contains("not finite"), "{text}");
        assert!(
            (7..11).any(|s| text.contains(&format!("seed {s}:"))),
            "{text}"
        );
    }
}
