//! Time integration with `ode_solvers` (the only module that uses it): sampled exactly on the
//! output grid, restarted at input breakpoints, in bounded-memory chunks.
//!
//! Each solver run integrates in local time tau = t - t_start from 0, so the dense-output grid
//! (which ode_solvers builds by adding dx) stays within round-off of t_k = k / rate.

use std::cell::RefCell;

mod exact;
pub use exact::{BATCH_LANES, BatchStop, lanes, run_batch};
pub mod modal;

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DVector, DefaultAllocator, Dim, OVector};
use ode_solvers::{Dop853, Dopri5, Rk4, System};

use crate::error::NumericError;
use crate::inputs::GustField;
use crate::statespace::{StateSpace, Vec6};

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub method: Method,
    pub rtol: f64,
    pub atol: f64,
    /// rk4 step [s]; rounded down so it divides the output interval. Default: the interval.
    pub rk4_step_s: Option<f64>,
    /// Output samples per solver run (bounds memory), default 2048.
    pub chunk_samples: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::Dopri5,
            rtol: 1e-9,
            atol: 1e-12,
            rk4_step_s: None,
            chunk_samples: 2048,
        }
    }
}

/// What the sink wants after a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    Continue,
    Stop,
}

/// Solver work counters over a whole run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct WorkStats {
    pub evaluations: u64,
    pub accepted_steps: u64,
    pub rejected_steps: u64,
    pub solver_runs: u64,
}

/// A linear system x' = A x + g w_g of state dimension D: the paper model's fixed-size
/// [`StateSpace`] or any model's assembled system.
pub trait Dynamics<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    fn derivative_into(&self, x: &OVector<f64, D>, w_g: f64, dx: &mut OVector<f64, D>);
    /// (A, g) for the `exact` method.
    fn matrices(&self) -> (DMatrix<f64>, DVector<f64>);
    /// Saturating inputs added to A x + g w_g (none: the system is linear).
    fn saturations(&self) -> &[crate::model::assembly::Saturation] {
        &[]
    }
}

impl Dynamics<nalgebra::U6> for StateSpace {
    #[inline]
    fn derivative_into(&self, x: &Vec6, w_g: f64, dx: &mut Vec6) {
        *dx = self.derivative(x, w_g);
    }
    fn matrices(&self) -> (DMatrix<f64>, DVector<f64>) {
        (
            DMatrix::from_column_slice(6, 6, self.a.as_slice()),
            DVector::from_column_slice(self.g.as_slice()),
        )
    }
}

impl Dynamics<nalgebra::Dyn> for crate::model::assembly::LinearSystem {
    #[inline]
    fn derivative_into(
        &self,
        x: &nalgebra::DVector<f64>,
        w_g: f64,
        dx: &mut nalgebra::DVector<f64>,
    ) {
        crate::model::assembly::LinearSystem::derivative_into(self, x, w_g, dx);
    }
    fn matrices(&self) -> (DMatrix<f64>, DVector<f64>) {
        (self.a.clone(), self.g.clone())
    }
    fn saturations(&self) -> &[crate::model::assembly::Saturation] {
        &self.saturations
    }
}

type Hit<D> = RefCell<Option<(f64, OVector<f64, D>)>>;

/// `sink(k, t_k, x_k, w_g(t_k))` for each grid sample, in order.
pub type Sink<'a, D> = dyn FnMut(usize, f64, &OVector<f64, D>, f64) -> Flow + 'a;

struct Rhs<'a, D: Dim, S: Dynamics<D>>
where
    DefaultAllocator: Allocator<D>,
{
    ss: &'a S,
    input: &'a GustField,
    t_offset: f64,
    limit: &'a dyn Fn(&OVector<f64, D>) -> bool,
    hit: &'a Hit<D>,
    /// (a, b): set `late` when a step ends strictly inside, the last output interval (see
    /// `solve`: then the dense end point is an extrapolation).
    late_window: (f64, f64),
    late: &'a std::cell::Cell<bool>,
    /// Steps capped at this interval [s] (0: free) must end on its multiples (the input's
    /// kinks); `misaligned` records the end of the first that did not, and the run stops there.
    align_dt: f64,
    misaligned: &'a std::cell::Cell<Option<f64>>,
}

impl<D: Dim, S: Dynamics<D>> System<f64, OVector<f64, D>> for Rhs<'_, D, S>
where
    DefaultAllocator: Allocator<D>,
{
    #[inline]
    fn system(&self, tau: f64, x: &OVector<f64, D>, dx: &mut OVector<f64, D>) {
        self.ss
            .derivative_into(x, self.input.velocity(self.t_offset + tau), dx);
    }

    /// Called at accepted steps only: stop once the state leaves the amplitude limit, so a
    /// growing response never reaches overflow.
    fn solout(&mut self, tau: f64, x: &OVector<f64, D>, _dx: &OVector<f64, D>) -> bool {
        // Dense output calls this at grid points too; only a step end falls strictly inside
        // the last interval.
        if tau >= self.late_window.0 && tau < self.late_window.1 {
            self.late.set(true);
        }
        if self.align_dt > 0.0 {
            let r = tau / self.align_dt;
            if (r - r.round()).abs() > 1e-6 {
                self.misaligned.set(Some(tau));
                return true;
            }
        }
        let out = (self.limit)(x) || x.iter().any(|v| !v.is_finite());
        if out && self.hit.borrow().is_none() {
            *self.hit.borrow_mut() = Some((self.t_offset + tau, x.clone()));
        }
        out
    }
}

/// A grid of output times t_k = k dt, k = 0..=n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub dt: f64,
    pub n: usize,
}

impl Grid {
    pub fn time(&self, k: usize) -> f64 {
        k as f64 * self.dt
    }

    /// The last sample index k with t_k <= t (a time within round-off of a sample counts as on
    /// it). The tolerance is relative to k: at k ~ 3e7 (9 h at 1 kHz), t / dt is off an integer by
    /// ~4e-9 from rounding alone, which an absolute 1e-9 missed (a zero-length solver run then
    /// failed with a step-size underflow at t = 32772 s).
    pub fn last_index_at_or_before(&self, t: f64) -> usize {
        let r = t / self.dt;
        let nearest = r.round();
        (if (r - nearest).abs() <= 1e-9 * nearest.abs().max(1.0) {
            nearest
        } else {
            r.floor()
        })
        .max(0.0) as usize
    }
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome<V = Vec6> {
    pub stats: WorkStats,
    /// Time and state where `limit` first held, if it did.
    pub limit_hit: Option<(f64, V)>,
    /// How the `exact` method stepped ([`run_chunked`] only).
    pub stepping: Option<Stepping>,
}

/// Modal (block-diagonal, O(n) a step) or dense (O(n^2)) exact stepping.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SteppingKind {
    Modal,
    Dense,
}

/// What the `exact` method used, and why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Stepping {
    pub kind: SteppingKind,
    /// cond(T) of the modal basis, columns scaled to unit norm (infinite where not formed).
    pub condition: f64,
    /// The largest block of B (n for dense).
    pub largest_block: usize,
    /// Why dense, where it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl Stepping {
    /// One line for reports: `stepping: modal (cond(T) = 1.2e3, largest block 2)`.
    pub fn describe(&self) -> String {
        match self.kind {
            SteppingKind::Modal => format!(
                "stepping: modal (cond(T) = {:.2e}, largest block {})",
                self.condition, self.largest_block
            ),
            SteppingKind::Dense => format!(
                "stepping: dense ({})",
                self.note.as_deref().unwrap_or("modal form refused")
            ),
        }
    }
}

/// Columns per [`StateChunk`] at most (the state history a chunk holds: n x 512 doubles).
pub const CHUNK_COLUMNS: usize = 512;

/// Consecutive grid samples k0 .. k0 + len: their times, gust velocities and states as
/// columns, in the run's coordinates (z with x = T z as announced by
/// [`ChunkSink::coordinates`], or x itself).
pub struct StateChunk<'a> {
    pub k0: usize,
    pub t_s: &'a [f64],
    pub w_g: &'a [f64],
    pub states: nalgebra::DMatrixView<'a, f64>,
}

/// Receives a run's samples a chunk at a time, so outputs are one matrix product per chunk.
pub trait ChunkSink {
    /// Called once before the first chunk: the states are z with x = T z (`None`: x itself).
    fn coordinates(&mut self, t: Option<&DMatrix<f64>>);
    /// The samples of `c` in order; `Stop` ends the run after the sample the sink stopped at
    /// (the rest of the chunk is dropped).
    fn chunk(&mut self, c: &StateChunk<'_>) -> Flow;
    /// Whether the sink may stop a run at a sample on its own (growth detection): the
    /// adaptive methods then hand it one sample at a time, so the solver stops where it did.
    fn stops_early(&self) -> bool {
        false
    }
}

/// Collects per-sample states into a preallocated n x width matrix and hands it to a
/// [`ChunkSink`] when full; no allocation per sample.
struct ChunkBuffer {
    states: DMatrix<f64>,
    t_s: Vec<f64>,
    w_g: Vec<f64>,
    k0: usize,
    stopped: bool,
}

impl ChunkBuffer {
    fn new(n: usize, width: usize) -> Self {
        ChunkBuffer {
            states: DMatrix::zeros(n, width),
            t_s: Vec::with_capacity(width),
            w_g: Vec::with_capacity(width),
            k0: 0,
            stopped: false,
        }
    }

    fn push<D: Dim>(
        &mut self,
        sink: &mut dyn ChunkSink,
        k: usize,
        t: f64,
        x: &OVector<f64, D>,
        w: f64,
    ) -> Flow
    where
        DefaultAllocator: Allocator<D>,
    {
        if self.t_s.is_empty() {
            self.k0 = k;
        }
        let j = self.t_s.len();
        self.states.column_mut(j).copy_from_slice(x.as_slice());
        self.t_s.push(t);
        self.w_g.push(w);
        if self.t_s.len() == self.states.ncols() {
            self.flush(sink)
        } else {
            Flow::Continue
        }
    }

    fn flush(&mut self, sink: &mut dyn ChunkSink) -> Flow {
        if self.stopped {
            return Flow::Stop;
        }
        let len = self.t_s.len();
        if len > 0 {
            let c = StateChunk {
                k0: self.k0,
                t_s: &self.t_s,
                w_g: &self.w_g,
                states: self.states.columns(0, len),
            };
            if sink.chunk(&c) == Flow::Stop {
                self.stopped = true;
            }
        }
        self.t_s.clear();
        self.w_g.clear();
        if self.stopped {
            Flow::Stop
        } else {
            Flow::Continue
        }
    }

    /// Delivers what is left; `Stop` if the sink stopped at any chunk.
    fn finish(&mut self, sink: &mut dyn ChunkSink) -> Flow {
        self.flush(sink)
    }
}

/// [`run`] delivering the samples in chunks. `exact` steps in modal coordinates where it can
/// (and returns how in `stepping`); there `limit` is not called (the sink checks its outputs)
/// and a run ends only where a state passes [`exact::GUARD`] or turns non-finite (`limit_hit`,
/// as x). The other methods run as [`run`], their samples buffered.
pub fn run_chunked<S: Dynamics<nalgebra::Dyn>>(
    ss: &S,
    input: &mut GustField,
    x0: DVector<f64>,
    grid: Grid,
    settings: &Settings,
    limit: &dyn Fn(&[f64]) -> bool,
    sink: &mut dyn ChunkSink,
) -> Result<Outcome<DVector<f64>>, NumericError> {
    if settings.method == Method::Exact {
        if !ss.saturations().is_empty() {
            return Err(NumericError::Other(
                "method exact steps a linear system exactly, and this one saturates (a control surface's position_limit or rate_limit): use dopri5, dop853 or rk4".into(),
            ));
        }
        return exact::run_chunked(ss, input, x0, grid, settings.chunk_samples, sink);
    }
    sink.coordinates(None);
    // Small systems run fixed-size: every vector operation of the solver's stages is then stack
    // arithmetic, not a heap vector per temporary.
    macro_rules! fixed {
        ($($n:literal)*) => {
            match x0.len() {
                $($n => return run_fixed::<$n>(&Fixed::<$n>::new(ss), input, &x0, grid, settings, limit, sink),)*
                _ => {}
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 18 20 22 24);
    run_buffered(
        ss,
        input,
        x0,
        grid,
        settings,
        &|x: &DVector<f64>| limit(x.as_slice()),
        sink,
    )
}

/// The largest state dimension [`run_chunked`] integrates fixed-size.
pub const FIXED_SIZE_MAX: usize = 24;

/// x' = A x + g w_g with A and g as fixed-size (N x N, N) matrices, copied from a dynamic
/// system, with its saturations.
struct Fixed<const N: usize> {
    a: nalgebra::SMatrix<f64, N, N>,
    g: nalgebra::SVector<f64, N>,
    /// (b, c, d, limit) of each saturation.
    sats: Vec<FixedSaturation<N>>,
    /// The saturations as given (what [`Dynamics::saturations`] reports).
    given: Vec<crate::model::assembly::Saturation>,
}

struct FixedSaturation<const N: usize> {
    b: nalgebra::SVector<f64, N>,
    c: nalgebra::SVector<f64, N>,
    d: f64,
    inner: Option<(usize, f64)>,
    limit: f64,
}

impl<const N: usize> Fixed<N> {
    fn new<S: Dynamics<nalgebra::Dyn>>(ss: &S) -> Self {
        let (a, g) = ss.matrices();
        let given = ss.saturations().to_vec();
        Fixed {
            a: nalgebra::SMatrix::from_column_slice(a.as_slice()),
            g: nalgebra::SVector::from_column_slice(g.as_slice()),
            sats: given
                .iter()
                .map(|s| FixedSaturation {
                    b: nalgebra::SVector::from_column_slice(s.b.as_slice()),
                    c: nalgebra::SVector::from_column_slice(s.c.as_slice()),
                    d: s.d,
                    inner: s.inner,
                    limit: s.limit,
                })
                .collect(),
            given,
        }
    }
}

impl<const N: usize> Dynamics<nalgebra::Const<N>> for Fixed<N> {
    /// dx = A x + g w_g, the same gemv then axpy as the dynamic system.
    #[inline]
    fn derivative_into(
        &self,
        x: &nalgebra::SVector<f64, N>,
        w_g: f64,
        dx: &mut nalgebra::SVector<f64, N>,
    ) {
        dx.gemv(1.0, &self.a, x, 0.0);
        dx.axpy(w_g, &self.g, 1.0);
        // In order: a rate limit reads its surface's position limit's excess.
        let mut excess = [0.0; crate::model::assembly::MAX_SATURATIONS];
        for (k, s) in self.sats.iter().enumerate() {
            let mut u = s.c.dot(x) + s.d * w_g;
            if let Some((j, weight)) = s.inner {
                u += weight * excess[j];
            }
            let e = u.clamp(-s.limit, s.limit) - u;
            excess[k] = e;
            if e != 0.0 {
                dx.axpy(e, &s.b, 1.0);
            }
        }
    }
    fn matrices(&self) -> (DMatrix<f64>, DVector<f64>) {
        (
            DMatrix::from_column_slice(N, N, self.a.as_slice()),
            DVector::from_column_slice(self.g.as_slice()),
        )
    }
    fn saturations(&self) -> &[crate::model::assembly::Saturation] {
        &self.given
    }
}

/// [`run_buffered`] on a fixed-size copy of the system.
fn run_fixed<const N: usize>(
    ss: &Fixed<N>,
    input: &mut GustField,
    x0: &DVector<f64>,
    grid: Grid,
    settings: &Settings,
    limit: &dyn Fn(&[f64]) -> bool,
    sink: &mut dyn ChunkSink,
) -> Result<Outcome<DVector<f64>>, NumericError> {
    let limit_n = |x: &nalgebra::SVector<f64, N>| limit(x.as_slice());
    let out = run_buffered(
        ss,
        input,
        nalgebra::SVector::<f64, N>::from_column_slice(x0.as_slice()),
        grid,
        settings,
        &limit_n,
        sink,
    )?;
    Ok(Outcome {
        stats: out.stats,
        limit_hit: out
            .limit_hit
            .map(|(t, x)| (t, DVector::from_column_slice(x.as_slice()))),
        stepping: out.stepping,
    })
}

/// An adaptive or rk4 run whose samples a [`ChunkBuffer`] collects for the sink.
fn run_buffered<D: Dim, S: Dynamics<D>>(
    ss: &S,
    input: &mut GustField,
    x0: OVector<f64, D>,
    grid: Grid,
    settings: &Settings,
    limit: &dyn Fn(&OVector<f64, D>) -> bool,
    sink: &mut dyn ChunkSink,
) -> Result<Outcome<OVector<f64, D>>, NumericError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let width = if sink.stops_early() {
        1
    } else {
        settings.chunk_samples.clamp(1, CHUNK_COLUMNS)
    };
    let mut buf = ChunkBuffer::new(x0.len(), width);
    // The sink checks the samples against the limits (it has the outputs); `limit` stops the
    // solver at the first accepted step past one.
    let hit = RefCell::new(None);
    let mut stats = WorkStats::default();
    let ran = run_inner(
        ss,
        input,
        x0,
        grid,
        settings,
        limit,
        false,
        &hit,
        &mut |k, t, x, w| buf.push(sink, k, t, x, w),
        &mut stats,
    );
    // A sink that stopped inside the last chunk stopped before any later limit hit, and
    // before the solver, running on to the chunk's end, could fail.
    let limit_hit = match (buf.finish(sink), ran) {
        (Flow::Stop, _) => None,
        (Flow::Continue, Ok(())) => hit.into_inner(),
        (Flow::Continue, Err(e)) => return Err(e),
    };
    Ok(Outcome {
        stats,
        limit_hit,
        stepping: None,
    })
}

/// Integrates x' = A x + G w_g(t) from x(0) = x0 and calls `sink(k, t_k, x_k, w_g(t_k))` for
/// every grid sample in order until the grid ends, the sink says stop or `limit(x)` holds at an
/// accepted step (then the samples before it are delivered and the run ends). The integration
/// restarts at every breakpoint of the input.
pub fn run<D: Dim, S: Dynamics<D>>(
    ss: &S,
    input: &mut GustField,
    x0: OVector<f64, D>,
    grid: Grid,
    settings: &Settings,
    limit: &dyn Fn(&OVector<f64, D>) -> bool,
    sink: &mut Sink<D>,
) -> Result<Outcome<OVector<f64, D>>, NumericError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    if settings.method == Method::Exact {
        return exact::run(ss, input, x0, grid, settings.chunk_samples, limit, sink);
    }
    let hit = RefCell::new(None);
    let mut stats = WorkStats::default();
    run_inner(
        ss, input, x0, grid, settings, limit, true, &hit, sink, &mut stats,
    )?;
    Ok(Outcome {
        stats,
        limit_hit: hit.into_inner(),
        stepping: None,
    })
}

#[allow(clippy::too_many_arguments)]
fn run_inner<D: Dim, S: Dynamics<D>>(
    ss: &S,
    input: &mut GustField,
    x0: OVector<f64, D>,
    grid: Grid,
    settings: &Settings,
    limit: &dyn Fn(&OVector<f64, D>) -> bool,
    check_samples: bool,
    hit: &Hit<D>,
    sink: &mut Sink<D>,
    stats: &mut WorkStats,
) -> Result<(), NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let buf: Buf<D> = RefCell::new(Default::default());
    let breaks: Vec<f64> = input
        .breakpoints()
        .into_iter()
        .filter(|&b| b > 0.0 && b < grid.time(grid.n))
        .collect();
    input.prepare(grid.time(settings.chunk_samples.min(grid.n)) + grid.dt);
    if limit(&x0) {
        *hit.borrow_mut() = Some((0.0, x0));
        return Ok(());
    }
    if sink(0, 0.0, &x0, input.velocity(0.0)) == Flow::Stop {
        return Ok(());
    }
    let hint = Hint {
        h: 0.0,
        per_interval: false,
        clean: false,
    };
    let aligned = input.kinks_on_grid(grid.dt);
    let mut m = March {
        cx: Ctx {
            ss,
            s: settings,
            limit,
            hit,
            buf: &buf,
            hint,
            stats,
        },
        grid,
        aligned,
        check_samples,
        x: x0,
        k: 0,
        t: 0.0, // current time, possibly off-grid at a breakpoint
    };
    while m.k < grid.n {
        let k_end = (m.k + settings.chunk_samples.max(1)).min(grid.n);
        let t_chunk_end = grid.time(k_end);
        input.prepare(t_chunk_end + grid.dt);
        // Pieces between breakpoints inside this chunk.
        for stop in chunk_stops(&breaks, input, m.t, t_chunk_end, aligned) {
            if m.piece(input, sink, stop, t_chunk_end, k_end)? == Flow::Stop {
                return Ok(());
            }
        }
        input.forget_before(m.t);
    }
    Ok(())
}

/// The ends of a chunk's pieces from `t`: the breakpoints inside it (and, where they are off
/// the grid, the input's kinks) in order, then the chunk's end.
fn chunk_stops(
    breaks: &[f64],
    input: &GustField,
    t: f64,
    t_chunk_end: f64,
    aligned: bool,
) -> Vec<f64> {
    let mut stops: Vec<f64> = breaks
        .iter()
        .copied()
        .filter(|&b| b > t && b < t_chunk_end)
        .collect();
    if !aligned {
        stops.extend(input.kinks_in(t, t_chunk_end));
    }
    stops.sort_by(f64::total_cmp);
    // Kinks on the grid come out within rounding of the grid times: one stop each.
    stops.dedup_by(|b, a| (*b - *a).abs() <= 1e-12 * (1.0 + a.abs()));
    stops.retain(|&x| (t_chunk_end - x).abs() > 1e-12 * (1.0 + x.abs()));
    stops.push(t_chunk_end);
    stops
}

/// What the solver runs of one [`run_inner`] share and carry from run to run: the system, the
/// settings, the limit and where it first held, the output buffer, the step hint and the work
/// counters.
struct Ctx<'a, D: Dim, S>
where
    DefaultAllocator: Allocator<D>,
{
    ss: &'a S,
    s: &'a Settings,
    limit: &'a dyn Fn(&OVector<f64, D>) -> bool,
    hit: &'a Hit<D>,
    buf: &'a Buf<D>,
    hint: Hint,
    stats: &'a mut WorkStats,
}

/// One [`run_inner`] on its way along the grid: the state `x` at time `t` and the grid sample
/// `k` at or before it, kept between the pieces of a chunk and from chunk to chunk.
struct March<'a, D: Dim, S>
where
    DefaultAllocator: Allocator<D>,
{
    cx: Ctx<'a, D, S>,
    grid: Grid,
    /// The input's kinks are on the grid (see [`solve`]).
    aligned: bool,
    check_samples: bool,
    x: OVector<f64, D>,
    k: usize,
    t: f64,
}

impl<D: Dim, S: Dynamics<D>> March<'_, D, S>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    /// On from `t` to `stop` (a breakpoint, or the chunk's end at sample `k_end`), delivering
    /// the grid samples on the way; `Stop` where the run ends.
    fn piece(
        &mut self,
        input: &GustField,
        sink: &mut Sink<'_, D>,
        stop: f64,
        t_chunk_end: f64,
        k_end: usize,
    ) -> Result<Flow, NumericError> {
        // Grid samples in (t, stop]: k+1 ..= k_last.
        let k_last = if stop == t_chunk_end {
            k_end
        } else {
            self.grid.last_index_at_or_before(stop)
        }
        .min(k_end);
        let first_grid = self.k + 1;
        let on_grid = (self.t - self.grid.time(self.k)).abs() <= 1e-12 * (1.0 + self.t.abs());
        // Off-grid start (after a breakpoint): step to the next grid point first.
        if !on_grid
            && first_grid <= k_last
            && self.onto_grid(input, sink, first_grid)? == Flow::Stop
        {
            return Ok(Flow::Stop);
        }
        if k_last > self.k && self.along_grid(input, sink, k_last)? == Flow::Stop {
            return Ok(Flow::Stop);
        }
        // Off-grid end (a breakpoint): integrate to it without output.
        if stop < self.grid.time(k_last.max(self.k)) + 1e-12
            || (stop - self.t).abs() <= 1e-12 * (1.0 + self.t.abs())
        {
            return Ok(Flow::Continue);
        }
        if stop > self.t {
            let (ys, done) = solve(&mut self.cx, input, self.t, stop, 1, &self.x, false)?;
            if ys.len() < 2 || done {
                return Ok(Flow::Stop);
            }
            self.x = ys[1].clone();
            self.t = stop;
        }
        Ok(Flow::Continue)
    }

    /// From an off-grid `t` to the grid sample `first_grid`, delivered to the sink.
    fn onto_grid(
        &mut self,
        input: &GustField,
        sink: &mut Sink<'_, D>,
        first_grid: usize,
    ) -> Result<Flow, NumericError> {
        let tg = self.grid.time(first_grid);
        let (ys, done) = solve(&mut self.cx, input, self.t, tg, 1, &self.x, false)?;
        if ys.len() < 2 || done {
            return Ok(Flow::Stop);
        }
        self.x = ys[1].clone();
        self.t = tg;
        self.k = first_grid;
        if sink(self.k, self.t, &self.x, input.velocity(self.t)) == Flow::Stop {
            return Ok(Flow::Stop);
        }
        Ok(Flow::Continue)
    }

    /// The grid samples k+1 ..= `k_last` in one [`solve`], each to the sink unless it is past
    /// the limit (where samples are checked) or not finite.
    fn along_grid(
        &mut self,
        input: &GustField,
        sink: &mut Sink<'_, D>,
        k_last: usize,
    ) -> Result<Flow, NumericError> {
        let n_out = k_last - self.k;
        let (ys, done) = solve(
            &mut self.cx,
            input,
            self.grid.time(self.k),
            self.grid.time(k_last),
            n_out,
            &self.x,
            self.aligned,
        )?;
        for (i, y) in ys.iter().enumerate().skip(1) {
            let kk = self.k + i;
            let tk = self.grid.time(kk);
            if (self.check_samples && (self.cx.limit)(y)) || y.iter().any(|v| !v.is_finite()) {
                // The first sample beyond the limit is earlier than the step end.
                if self.cx.hit.borrow().as_ref().is_none_or(|(th, _)| tk < *th) {
                    *self.cx.hit.borrow_mut() = Some((tk, y.clone()));
                }
                return Ok(Flow::Stop);
            }
            if sink(kk, tk, y, input.velocity(tk)) == Flow::Stop {
                return Ok(Flow::Stop);
            }
        }
        if done || ys.len() < n_out + 1 {
            return Ok(Flow::Stop);
        }
        self.x = ys[n_out].clone();
        self.k = k_last;
        self.t = self.grid.time(self.k);
        Ok(Flow::Continue)
    }
}

type Solved<D> = (Vec<OVector<f64, D>>, bool);

/// The adaptive solvers' output buffer, one per run: reused by every solver run of it, so a
/// run of any length allocates it once (and the allocator is not asked for and handed back
/// ~100 kB per 2048 samples, which glibc answers by trimming and refaulting the heap).
type Buf<D> = RefCell<ode_solvers::dop_shared::SolverResult<f64, OVector<f64, D>>>;

/// One solver run from t0 to t1 with n_out equal output intervals; returns the n_out + 1
/// states (fewer if the limit stopped it) and whether it stopped early.
///
/// `kinks_on_grid`: the input has a kink at every output time (sampled turbulence on the grid).
/// An adaptive method then steps exactly one output interval at a time (h0 = h_max = dt), so no
/// step straddles a kink and one run covers the span instead of a solver run per sample. Where
/// the controller shortens a step (the natural step is shorter there) the run is cut at it, that
/// interval runs on its own, and the aligned run resumes; cuts closer than 32 intervals apart
/// turn the rest of the span into one run per interval. (Aligned substeps of dt/2, dt/4 were
/// tried: dopri5 at rtol 1e-9 needs ~0.5 ms in turbulence, and 2.5 steps per sample in one run
/// cost more than 1.1 per sample in a run each, 33 against 23 ms for 60 s.)
fn solve<D: Dim, S: Dynamics<D>>(
    cx: &mut Ctx<'_, D, S>,
    input: &GustField,
    t0: f64,
    t1: f64,
    n_out: usize,
    x0: &OVector<f64, D>,
    kinks_on_grid: bool,
) -> Result<Solved<D>, NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    if !kinks_on_grid || n_out == 1 || cx.s.method == Method::Rk4 {
        return Ok(solve_once(cx, input, t0, t1, n_out, x0, None)?.done());
    }
    let dx = (t1 - t0) / n_out as f64;
    // One run per interval if the last span ended so and ran without a cut (it made no aligned
    // attempt); otherwise aligned runs are tried again.
    let mut per_interval = cx.hint.per_interval && !cx.hint.clean;
    cx.hint.clean = true;
    let mut out = vec![x0.clone()];
    while out.len() <= n_out {
        let i0 = out.len() - 1;
        let a = t0 + i0 as f64 * dx;
        let attempt = if per_interval {
            None
        } else {
            Some(solve_once(
                cx,
                input,
                a,
                t1,
                n_out - i0,
                &out[i0],
                Some(dx),
            )?)
        };
        match attempt {
            Some(Attempt::Done((ys, done))) => {
                out.extend(ys.into_iter().skip(1));
                cx.hint.per_interval = false;
                return Ok((out, done));
            }
            Some(Attempt::Cut(ys)) => {
                let got = ys.len() - 1;
                out.extend(ys.into_iter().skip(1));
                cx.hint.clean = false;
                // Cuts closer than this many intervals cost more restarts than one run saves.
                if got < 32 {
                    per_interval = true;
                }
            }
            None => {}
        }
        // The interval with the cut (or, per interval, every one) in free steps.
        let i0 = out.len() - 1;
        if i0 == n_out {
            break;
        }
        let a = t0 + i0 as f64 * dx;
        let b = if i0 + 1 == n_out { t1 } else { a + dx };
        let (ys, done) = solve_once(cx, input, a, b, 1, &out[i0], None)?.done();
        out.extend(ys.into_iter().skip(1));
        if done || out.len() < i0 + 2 {
            return Ok((out, true));
        }
    }
    cx.hint.per_interval = per_interval;
    Ok((out, false))
}

/// What one solver run carried between calls: the step to start with, and whether the last
/// span of turbulence on the grid ended in one run per interval and ran without a cut.
#[derive(Debug, Clone, Copy)]
struct Hint {
    h: f64,
    per_interval: bool,
    clean: bool,
}

enum Attempt<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    Done(Solved<D>),
    /// An aligned run cut at a step that ended off its grid: the grid states before the cut.
    Cut(Vec<OVector<f64, D>>),
}

impl<D: Dim> Attempt<D>
where
    DefaultAllocator: Allocator<D>,
{
    fn done(self) -> Solved<D> {
        match self {
            Attempt::Done(s) => s,
            Attempt::Cut(_) => unreachable!("free steps are never cut"),
        }
    }
}

/// The output grid of one [`solve_once`] in local time: `n_out` intervals of `dx` over
/// [0, `span`] from `t0`, and what [`Rhs::solout`] recorded of its steps' ends.
struct RunGrid {
    t0: f64,
    span: f64,
    n_out: usize,
    dx: f64,
    late: std::cell::Cell<bool>,
    misaligned: std::cell::Cell<Option<f64>>,
}

impl RunGrid {
    /// Appends to `out` the states of every `stride`-th output that is on the grid, up to where
    /// an aligned run was cut.
    fn keep<D: Dim>(
        &self,
        out: &mut Vec<OVector<f64, D>>,
        taus: &[f64],
        ys: &[OVector<f64, D>],
        stride: usize,
    ) where
        DefaultAllocator: Allocator<D>,
    {
        let (n_out, dx) = (self.n_out, self.dx);
        let mut next = 0usize;
        for (tau, y) in taus.iter().step_by(stride).zip(ys.iter().step_by(stride)) {
            if next > n_out
                || self
                    .misaligned
                    .get()
                    .is_some_and(|cut| *tau > cut + 1e-7 * dx)
            {
                break;
            }
            if (tau - next as f64 * dx).abs() <= 1e-7 * dx {
                out.push(y.clone());
                next += 1;
            }
        }
    }
}

/// A solver failure in the run from `t_s` [s].
fn integration_error(t_s: f64, e: ode_solvers::dop_shared::IntegrationError) -> NumericError {
    NumericError::Integration {
        t_s,
        detail: e.to_string(),
    }
}

/// [`solve`] with steps free (`align` None) or capped at and aligned to `align` [s].
fn solve_once<D: Dim, S: Dynamics<D>>(
    cx: &mut Ctx<'_, D, S>,
    input: &GustField,
    t0: f64,
    t1: f64,
    n_out: usize,
    x0: &OVector<f64, D>,
    align: Option<f64>,
) -> Result<Attempt<D>, NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let span = t1 - t0;
    let dx = span / n_out as f64;
    let rg = RunGrid {
        t0,
        span,
        n_out,
        dx,
        late: std::cell::Cell::new(false),
        misaligned: std::cell::Cell::new(None),
    };
    // From the last-but-one grid point on: a step ending exactly there (aligned steps) also
    // leaves the end point extrapolated.
    let window = ((n_out as f64 - 1.0 - 1e-9) * dx, span * (1.0 - 1e-12));
    let align_dt = align.unwrap_or(0.0);
    let rhs = Rhs {
        ss: cx.ss,
        input,
        t_offset: t0,
        limit: cx.limit,
        hit: cx.hit,
        late_window: window,
        late: &rg.late,
        align_dt,
        misaligned: &rg.misaligned,
    };
    cx.stats.solver_runs += 1;
    // Keep one state per output time (dense output may repeat the endpoint).
    let mut out: Vec<OVector<f64, D>> = Vec::with_capacity(n_out + 1);
    match cx.s.method {
        Method::Dopri5 | Method::Dop853 => {
            if solve_adaptive(cx, input, rhs, &rg, x0, align, &mut out)? {
                return Ok(Attempt::Cut(out));
            }
        }
        Method::Exact => unreachable!("exact::run"),
        Method::Rk4 => solve_rk4(cx, rhs, &rg, x0, &mut out)?,
    }
    let stopped = out.len() < n_out + 1 || out.last().is_some_and(&cx.limit);
    Ok(Attempt::Done((out, stopped)))
}

/// Receives each batch of output times and states.
type Take<'a, D> = &'a mut dyn FnMut(&[f64], &[OVector<f64, D>]);

/// The step control of the dopri5 or dop853 calls of one [`solve_adaptive`].
struct Adaptive<'a, D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    s: &'a Settings,
    buf: &'a Buf<D>,
    /// The run's start [s], for its errors.
    t0: f64,
    dx: f64,
    h_max: f64,
    h0: f64,
    beta: f64,
}

impl<D: Dim> Adaptive<'_, D>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    /// One solver call from `from` to `to` (local time), dense output on the grid or only the
    /// end point, its output handed to `take`.
    fn run<S: Dynamics<D>>(
        &self,
        rhs: Rhs<'_, D, S>,
        from: f64,
        to: f64,
        dense: bool,
        y0: OVector<f64, D>,
        take: Take<'_, D>,
    ) -> Result<ode_solvers::dop_shared::Stats, NumericError> {
        let out = if dense {
            ode_solvers::OutputType::Dense
        } else {
            ode_solvers::OutputType::Sparse
        };
        let len = to - from;
        let (h_max, h0) = (self.h_max.min(len), self.h0.min(len));
        let (s, buf, dx) = (self.s, self.buf, self.dx);
        // Hairer's stiffness test is off (n_stiff = 0, vendor patch): it estimates
        // |lambda| by |A d| / |d| along a round-off direction d, which is ||A||, not the
        // spectral radius. In x = [xi; xi'] form ||A|| ~ omega^2 while |lambda| ~ omega,
        // so a stable aircraft failed as "stiff" once h was long (case 2, output at
        // 200 Hz). A truly stiff model only takes more steps (max_steps bounds them).
        // The two solvers share no trait: the same run, written once for both.
        macro_rules! fly {
            ($solver:ident, $beta:expr, $fac_min:expr, $fac_max:expr) => {{
                let mut solver = $solver::from_param(
                    rhs, from, to, dx, y0, s.rtol, s.atol, 0.9, $beta, $fac_min, $fac_max, h_max,
                    h0, 1_000_000, 0, out,
                )
                .with_results(buf.take());
                let st = solver.integrate();
                if st.is_ok() {
                    take(solver.x_out(), solver.y_out());
                }
                buf.replace(solver.take_results());
                st.map_err(|e| integration_error(self.t0, e))
            }};
        }
        if s.method == Method::Dopri5 {
            fly!(Dopri5, self.beta, 0.2, 10.0)
        } else {
            fly!(Dop853, 0.0, 0.333, 6.0)
        }
    }
}

/// The steps of the solver calls of one [`solve_adaptive`], which set the next run's first step.
#[derive(Default)]
struct Steps {
    accepted: usize,
    rejected: usize,
}

impl Steps {
    /// Counts one solver call here and in the run's totals.
    fn add(&mut self, stats: &mut WorkStats, a: &ode_solvers::dop_shared::Stats) {
        stats.evaluations += a.num_eval as u64;
        stats.accepted_steps += a.accepted_steps as u64;
        stats.rejected_steps += a.rejected_steps as u64;
        self.accepted += a.accepted_steps as usize;
        self.rejected += a.rejected_steps as usize;
    }
}

/// The dopri5 or dop853 run of [`solve_once`] into `out`; true where an aligned run was cut
/// (`out` then holds the grid states before the cut).
fn solve_adaptive<D: Dim, S: Dynamics<D>>(
    cx: &mut Ctx<'_, D, S>,
    input: &GustField,
    rhs: Rhs<'_, D, S>,
    rg: &RunGrid,
    x0: &OVector<f64, D>,
    align: Option<f64>,
    out: &mut Vec<OVector<f64, D>>,
) -> Result<bool, NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let (span, n_out) = (rg.span, rg.n_out);
    let (h_max, h0) = match align {
        Some(h) => (h.min(span), h.min(span)),
        None => (span, cx.hint.h.min(span)),
    };
    // Grid points from the dense output. ode_solvers' dense output extrapolates the step
    // before the last one to the end point whenever that step ends inside the last output
    // interval (its end-point test runs at every step): a wrong state at the end of the
    // run, common once steps are no longer than the output interval (sampled
    // turbulence). `solout` sees that step end; then the end point comes from a separate
    // run over the last interval.
    // Aligned steps: Hairer's PI controller (beta 0.04) shrinks a step below h_max after
    // a smaller error even at err ~ 0.06, which cuts the alignment; the plain controller
    // keeps h_max unless err > 0.9^5.
    let beta = if align.is_some() { 0.0 } else { 0.04 };
    let run = Adaptive {
        s: cx.s,
        buf: cx.buf,
        t0: rg.t0,
        dx: rg.dx,
        h_max,
        h0,
        beta,
    };
    let mut steps = Steps::default();
    let mut out_end = None;
    if n_out > 1 {
        let st1 = run.run(rhs, 0.0, span, true, x0.clone(), &mut |xs, ys| {
            rg.keep(out, xs, ys, 1)
        })?;
        steps.add(cx.stats, &st1);
        if rg.misaligned.get().is_some() {
            return Ok(true);
        }
        if out.len() > n_out {
            out_end = out.pop();
        }
    } else {
        out.push(x0.clone());
    }
    // The dense end point is right unless a step ended inside the last interval.
    if n_out > 1 && out.len() == n_out && !rg.late.get() {
        out.extend(out_end);
    } else if out.len() == n_out && !out.last().is_some_and(&cx.limit) {
        let st2 = end_point(cx, input, &run, rg, out)?;
        steps.add(cx.stats, &st2);
    }
    if steps.accepted > 0 && align.is_none() {
        // A one-interval run (between turbulence samples) ends on a truncated step, so
        // its mean step understates the natural one and would stick there from run to
        // run: without a rejection, offer the next run twice as much.
        let probe = if n_out == 1 && steps.rejected == 0 {
            2.0
        } else {
            1.0
        };
        cx.hint.h = probe * span / steps.accepted as f64;
    }
    Ok(false)
}

/// The end point of [`solve_adaptive`] from a run of its own over the last interval, appended
/// to `out` (which holds the grid states before it).
fn end_point<D: Dim, S: Dynamics<D>>(
    cx: &Ctx<'_, D, S>,
    input: &GustField,
    run: &Adaptive<'_, D>,
    rg: &RunGrid,
    out: &mut Vec<OVector<f64, D>>,
) -> Result<ode_solvers::dop_shared::Stats, NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let n_out = rg.n_out;
    let from = (n_out - 1) as f64 * rg.dx;
    let (no_late, no_cut) = (std::cell::Cell::new(false), std::cell::Cell::new(None));
    let tail = Rhs {
        ss: cx.ss,
        input,
        t_offset: rg.t0,
        limit: cx.limit,
        hit: cx.hit,
        late_window: (0.0, 0.0),
        late: &no_late,
        align_dt: 0.0,
        misaligned: &no_cut,
    };
    let mut end = None;
    let st2 = run.run(
        tail,
        from,
        rg.span,
        false,
        out[n_out - 1].clone(),
        &mut |_, ys| end = ys.last().cloned(),
    )?;
    out.extend(end);
    Ok(st2)
}

/// The rk4 run of [`solve_once`] into `out`: `sub` equal steps per output interval.
fn solve_rk4<D: Dim, S: Dynamics<D>>(
    cx: &mut Ctx<'_, D, S>,
    rhs: Rhs<'_, D, S>,
    rg: &RunGrid,
    x0: &OVector<f64, D>,
    out: &mut Vec<OVector<f64, D>>,
) -> Result<(), NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let (span, n_out, dx) = (rg.span, rg.n_out, rg.dx);
    let h_target = cx.s.rk4_step_s.unwrap_or(dx).min(dx);
    let sub = (dx / h_target - 1e-9).ceil().max(1.0) as usize;
    let n_steps = sub * n_out;
    let mut step = span / n_steps as f64;
    if ((span / step).ceil() as usize) > n_steps {
        step *= 1.0 + 4.0 * f64::EPSILON;
    }
    let mut solver = Rk4::new(rhs, 0.0, x0.clone(), span, step);
    let st = solver
        .integrate()
        .map_err(|e| integration_error(rg.t0, e))?;
    cx.stats.evaluations += st.num_eval as u64;
    cx.stats.accepted_steps += st.accepted_steps as u64;
    rg.keep(out, solver.x_out(), solver.y_out(), sub);
    Ok(())
}

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    Dopri5,
    Dop853,
    Rk4,
    /// The exact discretization of the linear system: x_{k+1} = e^{A dt} x_k plus the gust
    /// term by 4-point Gauss-Legendre quadrature of e^{A (dt - s)} g w_g(t_k + s) (exact to
    /// round-off for piecewise-linear input such as sampled turbulence; ~(|lambda| dt)^8 / 8!
    /// for smooth gusts), restarted at every input breakpoint.
    Exact,
}

impl Method {
    pub fn name(&self) -> &'static str {
        match self {
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
            Method::Rk4 => "rk4",
            Method::Exact => "exact",
        }
    }
}
