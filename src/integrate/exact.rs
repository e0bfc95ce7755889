//! The `exact` method: the linear system's exact discretization on the output grid (no ODE
//! solver), the floor the Runge-Kutta methods are measured against.

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DVector, DefaultAllocator, Dim, OMatrix, OVector, U1};

use super::{
    CHUNK_COLUMNS, ChunkBuffer, ChunkSink, Dynamics, Flow, Grid, Outcome, Sink, Stepping,
    SteppingKind, WorkStats,
};
use crate::error::NumericError;
use crate::inputs::GustField;

/// 4-point Gauss-Legendre nodes and weights on [0, 1].
const GAUSS4: [(f64, f64); 4] = [
    (
        0.5 - 0.5 * 0.861_136_311_594_052_6,
        0.5 * 0.347_854_845_137_453_8,
    ),
    (
        0.5 - 0.5 * 0.339_981_043_584_856_3,
        0.5 * 0.652_145_154_862_546_2,
    ),
    (
        0.5 + 0.5 * 0.339_981_043_584_856_3,
        0.5 * 0.652_145_154_862_546_2,
    ),
    (
        0.5 + 0.5 * 0.861_136_311_594_052_6,
        0.5 * 0.347_854_845_137_453_8,
    ),
];

/// One step of length h: x(t + h) = Phi x(t) + sum_i Gamma_i w_g(t + s_i), with Phi = e^{A h},
/// Gamma_i = h w_i e^{A (h - s_i)} g: the variation-of-constants integral by Gauss quadrature.
/// In the state's own dimension type (fixed-size for the paper aircraft: stack arithmetic).
struct Step<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    phi: OMatrix<f64, D, D>,
    gamma: [OVector<f64, D>; 4],
    s: [f64; 4],
    /// The same quadrature for an input linear over the step, w(t + s) = (1 - s/h) w(t) +
    /// (s/h) w(t + h): x(t + h) = Phi x + Gamma_0 w(t) + Gamma_1 w(t + h), exact (first-order
    /// hold), two products instead of four input evaluations.
    hold: [OVector<f64, D>; 2],
}

impl<D: Dim> Step<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn new(dim: D, a: &DMatrix<f64>, g: &DVector<f64>, h: f64) -> Self {
        let vec =
            |v: DVector<f64>| OVector::<f64, D>::from_iterator_generic(dim, U1, v.iter().copied());
        let gamma = GAUSS4.map(|(x, w)| vec(expm(a * (h * (1.0 - x))) * g * (h * w)));
        let hold = [0, 1].map(|end| {
            gamma
                .iter()
                .zip(GAUSS4)
                .fold(gamma[0].clone() * 0.0, |acc, (gm, (x, _))| {
                    acc + gm * if end == 0 { 1.0 - x } else { x }
                })
        });
        Step {
            phi: OMatrix::<f64, D, D>::from_iterator_generic(dim, dim, expm(a * h).iter().copied()),
            gamma,
            s: GAUSS4.map(|(x, _)| h * x),
            hold,
        }
    }

    fn finite(&self) -> bool {
        self.phi
            .iter()
            .chain(self.gamma.iter().flat_map(|g| g.iter()))
            .all(|v| v.is_finite())
    }

    fn advance(
        &self,
        input: &GustField,
        t: f64,
        x: &mut OVector<f64, D>,
        tmp: &mut OVector<f64, D>,
    ) {
        tmp.gemv(1.0, &self.phi, x, 0.0);
        if !input.is_empty() {
            for (gam, s) in self.gamma.iter().zip(self.s) {
                tmp.axpy(input.velocity(t + s), gam, 1.0);
            }
        }
        std::mem::swap(x, tmp);
    }

    /// [`Self::advance_linear`] for the runs of [`run_batch`] at once (state i of run r at
    /// i R + r, R a multiple of [`BATCH_LANES`]): each run's sums in gemv's and axpy's order,
    /// [`BATCH_LANES`] runs at a time in registers.
    fn advance_batch(&self, x: &[f64], next: &mut [f64], w0: &[f64], w1: &[f64]) {
        const L: usize = BATCH_LANES;
        let runs = w0.len();
        let n = self.phi.nrows();
        for (i, out) in next.chunks_exact_mut(runs).enumerate() {
            let (h0, h1) = (self.hold[0][i], self.hold[1][i]);
            let row: Vec<f64> = (0..n).map(|j| self.phi[(i, j)]).collect();
            for (b, out) in out.chunks_exact_mut(L).enumerate() {
                let r = b * L;
                let mut acc = [0.0; L];
                let x0 = lanes(x, r);
                for l in 0..L {
                    acc[l] = row[0] * x0[l];
                }
                for (j, &pij) in row.iter().enumerate().skip(1) {
                    let xj = lanes(x, j * runs + r);
                    for l in 0..L {
                        acc[l] += pij * xj[l];
                    }
                }
                let (a, c) = (lanes(w0, r), lanes(w1, r));
                let out: &mut [f64; L] = out.try_into().expect("a block of lanes");
                for l in 0..L {
                    out[l] = acc[l] + a[l] * h0 + c[l] * h1;
                }
            }
        }
    }

    /// [`Self::advance`] for an input linear over the step from `w0` to `w1`.
    fn advance_linear(&self, w0: f64, w1: f64, x: &mut OVector<f64, D>, tmp: &mut OVector<f64, D>) {
        tmp.gemv(1.0, &self.phi, x, 0.0);
        tmp.axpy(w0, &self.hold[0], 1.0);
        tmp.axpy(w1, &self.hold[1], 1.0);
        std::mem::swap(x, tmp);
    }
}

fn expm(m: DMatrix<f64>) -> DMatrix<f64> {
    m.exp()
}

/// One exact step of the grid interval (or of a piece of it, between input breakpoints), in
/// the coordinates the stepper keeps its state in.
trait Stepper<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    fn advance(
        &self,
        input: &GustField,
        t: f64,
        x: &mut OVector<f64, D>,
        tmp: &mut OVector<f64, D>,
    );
    fn advance_linear(&self, w0: f64, w1: f64, x: &mut OVector<f64, D>, tmp: &mut OVector<f64, D>);
    /// A step of length `h` [s] from `t` (a piece of an interval cut at a breakpoint).
    fn advance_piece(
        &mut self,
        input: &GustField,
        t: f64,
        h: f64,
        x: &mut OVector<f64, D>,
        tmp: &mut OVector<f64, D>,
    );
}

/// Dense stepping: Phi = e^{A dt} in full (O(n^2) a step); pieces rebuild their own step.
struct Dense<'a, D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    full: Step<D>,
    dim: D,
    a: &'a DMatrix<f64>,
    g: &'a DVector<f64>,
}

impl<D: Dim> Stepper<D> for Dense<'_, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn advance(
        &self,
        input: &GustField,
        t: f64,
        x: &mut OVector<f64, D>,
        tmp: &mut OVector<f64, D>,
    ) {
        self.full.advance(input, t, x, tmp);
    }
    fn advance_linear(&self, w0: f64, w1: f64, x: &mut OVector<f64, D>, tmp: &mut OVector<f64, D>) {
        self.full.advance_linear(w0, w1, x, tmp);
    }
    fn advance_piece(
        &mut self,
        input: &GustField,
        t: f64,
        h: f64,
        x: &mut OVector<f64, D>,
        tmp: &mut OVector<f64, D>,
    ) {
        Step::new(self.dim, self.a, self.g, h).advance(input, t, x, tmp);
    }
}

/// The step in modal coordinates z (x = T z): per block z_b <- Phi_b z_b + sum_i Gamma_{i,b}
/// w(t + s_i), Phi_b = e^{B_b h}; O(n) a step for 1x1 and 2x2 blocks.
struct ModalStep {
    /// (first row, size, offset into `b` and `phi`) per block.
    blocks: Vec<(usize, usize, usize)>,
    /// B_b column-major, concatenated.
    b: Vec<f64>,
    g_z: DVector<f64>,
    phi: Vec<f64>,
    gamma: [DVector<f64>; 4],
    hold: [DVector<f64>; 2],
    s: [f64; 4],
}

impl ModalStep {
    fn new(m: &super::modal::Modal, h: f64) -> Self {
        let mut blocks = Vec::with_capacity(m.blocks.len());
        let mut b = Vec::new();
        for (r0, size, blk) in &m.blocks {
            blocks.push((*r0, *size, b.len()));
            b.extend_from_slice(blk.as_slice());
        }
        let n = m.g_z.len();
        let z = DVector::zeros(n);
        let mut st = ModalStep {
            blocks,
            phi: vec![0.0; b.len()],
            b,
            g_z: m.g_z.clone(),
            gamma: [z.clone(), z.clone(), z.clone(), z.clone()],
            hold: [z.clone(), z],
            s: [0.0; 4],
        };
        st.fill(h);
        st
    }

    fn finite(&self) -> bool {
        self.phi
            .iter()
            .chain(self.gamma.iter().flat_map(|g| g.iter()))
            .all(|v| v.is_finite())
    }

    /// e^{B_b tau} into `out` (column-major, size m): analytic for m <= 2, Pade beyond (allocates;
    /// only cluster blocks of 3 or more roots).
    fn block_exp(b: &[f64], m: usize, tau: f64, out: &mut [f64]) {
        match m {
            1 => out[0] = (b[0] * tau).exp(),
            2 => out.copy_from_slice(&super::modal::exp2([b[0], b[1], b[2], b[3]], tau)),
            _ => out.copy_from_slice((DMatrix::from_column_slice(m, m, b) * tau).exp().as_slice()),
        }
    }

    /// Recomputes Phi, Gamma_i and the hold vectors for step length `h` [s] in place.
    fn fill(&mut self, h: f64) {
        let mut e = [0.0f64; 4];
        let mut big = Vec::new();
        for &(r0, m, o) in &self.blocks {
            let b = &self.b[o..o + m * m];
            Self::block_exp(b, m, h, &mut self.phi[o..o + m * m]);
            for (i, (x, w)) in GAUSS4.iter().enumerate() {
                let ex: &mut [f64] = if m <= 2 {
                    &mut e[..m * m]
                } else {
                    big.resize(m * m, 0.0);
                    &mut big[..]
                };
                Self::block_exp(b, m, h * (1.0 - x), ex);
                for r in 0..m {
                    let mut acc = 0.0;
                    for c in 0..m {
                        acc += ex[r + c * m] * self.g_z[r0 + c];
                    }
                    self.gamma[i][r0 + r] = acc * h * w;
                }
            }
        }
        for end in 0..2 {
            self.hold[end].fill(0.0);
            for (i, (x, _)) in GAUSS4.iter().enumerate() {
                let f = if end == 0 { 1.0 - x } else { *x };
                self.hold[end].axpy(f, &self.gamma[i], 1.0);
            }
        }
        self.s = GAUSS4.map(|(x, _)| h * x);
    }

    /// tmp = Phi z, block by block.
    #[inline]
    fn transition(&self, z: &DVector<f64>, tmp: &mut DVector<f64>) {
        for &(r0, m, o) in &self.blocks {
            let p = &self.phi[o..o + m * m];
            match m {
                1 => tmp[r0] = p[0] * z[r0],
                2 => {
                    let (a, b) = (z[r0], z[r0 + 1]);
                    tmp[r0] = p[0] * a + p[2] * b;
                    tmp[r0 + 1] = p[1] * a + p[3] * b;
                }
                _ => {
                    for r in 0..m {
                        let mut acc = 0.0;
                        for c in 0..m {
                            acc += p[r + c * m] * z[r0 + c];
                        }
                        tmp[r0 + r] = acc;
                    }
                }
            }
        }
    }
}

/// Modal stepping with a scratch step for pieces (refilled in place, no allocation for 1x1 and
/// 2x2 blocks).
struct Modal {
    full: ModalStep,
    piece: ModalStep,
}

impl Stepper<nalgebra::Dyn> for Modal {
    fn advance(&self, input: &GustField, t: f64, z: &mut DVector<f64>, tmp: &mut DVector<f64>) {
        advance_modal(&self.full, input, t, z, tmp);
    }
    fn advance_linear(&self, w0: f64, w1: f64, z: &mut DVector<f64>, tmp: &mut DVector<f64>) {
        self.full.transition(z, tmp);
        tmp.axpy(w0, &self.full.hold[0], 1.0);
        tmp.axpy(w1, &self.full.hold[1], 1.0);
        std::mem::swap(z, tmp);
    }
    fn advance_piece(
        &mut self,
        input: &GustField,
        t: f64,
        h: f64,
        z: &mut DVector<f64>,
        tmp: &mut DVector<f64>,
    ) {
        self.piece.fill(h);
        advance_modal(&self.piece, input, t, z, tmp);
    }
}

fn advance_modal(
    st: &ModalStep,
    input: &GustField,
    t: f64,
    z: &mut DVector<f64>,
    tmp: &mut DVector<f64>,
) {
    st.transition(z, tmp);
    if !input.is_empty() {
        for (gam, s) in st.gamma.iter().zip(st.s) {
            tmp.axpy(input.velocity(t + s), gam, 1.0);
        }
    }
    std::mem::swap(z, tmp);
}

/// Called with each sample's index, time, state and gust velocity; says whether to go on.
type Emit<'a, D> = &'a mut dyn FnMut(usize, f64, &OVector<f64, D>, f64) -> Flow;

/// The time and state where `stop_at` held, if it did.
type Stopped<D> = Option<(f64, OVector<f64, D>)>;

/// Whether `b` is the time `a` to within rounding (relative to `a`).
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs())
}

/// Where [`march`] cuts a grid interval: the input's breakpoints (the next one not yet passed
/// tracked across intervals) and, off the grid, its kinks; `cuts` is reused from step to step.
struct Cuts {
    breaks: Vec<f64>,
    next_break: usize,
    kinks_on_grid: bool,
    cuts: Vec<f64>,
}

impl Cuts {
    /// The ends of the pieces of the interval (t0, t1): empty where it steps whole, else its
    /// cuts in order and then t1.
    fn of(&mut self, input: &GustField, t0: f64, t1: f64) -> &[f64] {
        let breaks = &self.breaks;
        // Input breakpoints strictly inside this interval (on a grid time they need nothing:
        // the quadrature never evaluates the input at an interval's ends).
        while self.next_break < breaks.len()
            && (breaks[self.next_break] < t0 || near(breaks[self.next_break], t0))
        {
            self.next_break += 1;
        }
        self.cuts.clear();
        self.cuts.extend(
            breaks[self.next_break..]
                .iter()
                .copied()
                .take_while(|&b| b < t1 && !near(b, t1)),
        );
        if !self.kinks_on_grid {
            self.cuts.extend(
                input
                    .kinks_in(t0, t1)
                    .into_iter()
                    .filter(|&b| !near(b, t0) && !near(b, t1)),
            );
        }
        if !self.cuts.is_empty() {
            self.cuts.sort_by(f64::total_cmp);
            self.cuts.dedup_by(|b, a| near(*a, *b));
            self.cuts.push(t1);
        }
        &self.cuts
    }
}

/// The stepping loop shared by [`run`] and [`run_chunked`]: `emit(k, t_k, x_k, w_g(t_k))` for
/// every sample from k = 0 until the grid ends or it says stop; a state where `stop_at` holds is
/// not emitted and ends the run, returned with its time.
fn march<D: Dim, St: Stepper<D>>(
    step: &mut St,
    input: &mut GustField,
    x0: OVector<f64, D>,
    grid: Grid,
    chunk: usize,
    stop_at: &dyn Fn(&OVector<f64, D>) -> bool,
    emit: Emit<'_, D>,
) -> (WorkStats, Stopped<D>)
where
    DefaultAllocator: Allocator<D>,
{
    let t_end = grid.time(grid.n);
    let breaks: Vec<f64> = input
        .breakpoints()
        .into_iter()
        .filter(|&b| b > 0.0 && b < t_end)
        .collect();
    let kinks_on_grid = input.kinks_on_grid(grid.dt);
    let chunk = chunk.max(1);
    input.prepare(grid.time(chunk.min(grid.n)) + grid.dt);
    let mut stats = WorkStats::default();
    if stop_at(&x0) {
        return (stats, Some((0.0, x0)));
    }
    // Turbulence alone, sampled on the grid from t = 0 on: linear over every step.
    let linear = input.only_turbulence() && kinks_on_grid && breaks.is_empty();
    let mut w0 = input.velocity(0.0);
    if emit(0, 0.0, &x0, w0) == Flow::Stop {
        return (stats, None);
    }
    let mut x = x0;
    let mut tmp = x.clone();
    let mut pieces = Cuts {
        breaks,
        next_break: 0,
        kinks_on_grid,
        cuts: Vec::new(),
    };
    for k in 0..grid.n {
        let (t0, t1) = (grid.time(k), grid.time(k + 1));
        if k % chunk == 0 {
            input.prepare(grid.time((k + chunk).min(grid.n)) + grid.dt);
            input.forget_before(t0);
        }
        let w1 = input.velocity(t1);
        if linear {
            step.advance_linear(w0, w1, &mut x, &mut tmp);
            stats.accepted_steps += 1;
        } else {
            let cuts = pieces.of(input, t0, t1);
            if cuts.is_empty() {
                step.advance(input, t0, &mut x, &mut tmp);
                stats.accepted_steps += 1;
            } else {
                let mut p = t0;
                for &c in cuts {
                    step.advance_piece(input, p, c - p, &mut x, &mut tmp);
                    stats.accepted_steps += 1;
                    p = c;
                }
            }
        }
        if stop_at(&x) {
            return (stats, Some((t1, x)));
        }
        if emit(k + 1, t1, &x, w1) == Flow::Stop {
            break;
        }
        w0 = w1;
    }
    (stats, None)
}

/// Same contract as [`super::run`]; `chunk` samples of turbulence are generated at a time.
/// Dense stepping in the state's own dimension type.
pub fn run<D: Dim, S: Dynamics<D>>(
    ss: &S,
    input: &mut GustField,
    x0: OVector<f64, D>,
    grid: Grid,
    chunk: usize,
    limit: &dyn Fn(&OVector<f64, D>) -> bool,
    sink: &mut Sink<D>,
) -> Result<Outcome<OVector<f64, D>>, NumericError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let (a, g) = ss.matrices();
    let dim = x0.shape_generic().0;
    let full = Step::new(dim, &a, &g, grid.dt);
    if !full.finite() {
        return Err(NumericError::Integration {
            t_s: 0.0,
            detail: "the transition matrix e^{A dt} is not finite".into(),
        });
    }
    let mut step = Dense {
        full,
        dim,
        a: &a,
        g: &g,
    };
    let stop_at = |x: &OVector<f64, D>| !x.iter().all(|v| v.is_finite()) || limit(x);
    let (stats, limit_hit) = march(&mut step, input, x0, grid, chunk, &stop_at, sink);
    Ok(Outcome {
        stats,
        limit_hit,
        stepping: None,
    })
}

/// Runs a batch kernel steps together in registers; a batch's state rows are whole blocks of it.
pub const BATCH_LANES: usize = 8;

/// Where a batch of runs ended early: the first run (by index) whose state was not finite, and
/// the time [s] of the first sample where that was seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatchStop {
    pub run: usize,
    pub t_s: f64,
}

/// `emit(k, x, w)` of [`run_batch`]: sample k's states and gust velocities of every run;
/// [`Flow::Stop`] ends every run at that sample (the caller knows why: [`run_batch`] returns as
/// for a completed batch).
pub type BatchEmit<'a> = &'a mut dyn FnMut(usize, &[f64], &[f64]) -> Flow;

/// Many runs of one system from one initial state `x0`, run r under `fields[r]`, stepped
/// together: state i of run r lives at i R + r (R the runs rounded up to whole blocks of
/// [`BATCH_LANES`]; w has R entries, zero past the last run), so a step is n^2 + 2n multiply-adds
/// over R contiguous numbers and w_g's position on the grid is found once for all runs. Each
/// run's arithmetic is [`run`]'s in the same order (Phi x by columns, then the two hold
/// terms): the same bits as flying the runs one by one. `emit(k, x, w)` receives sample k's
/// states (that layout) and gust velocities, for every k from 0 while the states are finite.
/// `None` (nothing run) unless every field is turbulence alone, sampled on the grid (the
/// first-order hold is then exact): the caller flies such runs one by one.
pub fn run_batch<S: Dynamics<nalgebra::Dyn>>(
    ss: &S,
    fields: &mut [GustField],
    x0: &DVector<f64>,
    grid: Grid,
    chunk: usize,
    emit: BatchEmit<'_>,
) -> Result<Option<Option<BatchStop>>, NumericError> {
    let t_end = grid.time(grid.n);
    let linear = |f: &GustField| {
        f.only_turbulence()
            && f.kinks_on_grid(grid.dt)
            && f.breakpoints().iter().all(|&b| !(b > 0.0 && b < t_end))
    };
    if !fields.iter().all(linear) {
        return Ok(None);
    }
    let (a, g) = ss.matrices();
    let n = x0.len();
    let step = Step::new(nalgebra::Dyn(n), &a, &g, grid.dt);
    if !step.finite() {
        return Err(NumericError::Integration {
            t_s: 0.0,
            detail: "the transition matrix e^{A dt} is not finite".into(),
        });
    }
    let runs = fields.len();
    // Whole blocks of lanes: the runs past the last are zeros, under no gust.
    let stride = runs.div_ceil(BATCH_LANES) * BATCH_LANES;
    let chunk = chunk.max(1);
    let mut x = vec![0.0; n * stride];
    for (row, &v) in x.chunks_exact_mut(stride).zip(x0.iter()) {
        row[..runs].fill(v);
    }
    let mut next = vec![0.0; n * stride];
    let (mut w0, mut w1) = (vec![0.0; stride], vec![0.0; stride]);
    let prepare = |fields: &mut [GustField], k: usize| {
        for f in fields.iter_mut() {
            f.prepare(grid.time((k + chunk).min(grid.n)) + grid.dt);
            f.forget_before(grid.time(k));
        }
    };
    prepare(fields, 0);
    if let Some(stop) = first_not_finite(&x, stride, 0.0) {
        return Ok(Some(Some(stop)));
    }
    GustField::velocities(fields, 0.0, &mut w0[..runs]);
    if emit(0, &x, &w0) == Flow::Stop {
        return Ok(Some(None));
    }
    for k in 0..grid.n {
        if k % chunk == 0 {
            prepare(fields, k);
        }
        let t1 = grid.time(k + 1);
        GustField::velocities(fields, t1, &mut w1[..runs]);
        step.advance_batch(&x, &mut next, &w0, &w1);
        std::mem::swap(&mut x, &mut next);
        if let Some(stop) = first_not_finite(&x, stride, t1) {
            return Ok(Some(Some(stop)));
        }
        if emit(k + 1, &x, &w1) == Flow::Stop {
            return Ok(Some(None));
        }
        std::mem::swap(&mut w0, &mut w1);
    }
    Ok(Some(None))
}

/// The [`BATCH_LANES`] numbers of `v` from `at` on, as an array (so that loops over them have a
/// length known at compile time and vectorize).
#[inline(always)]
pub fn lanes(v: &[f64], at: usize) -> &[f64; BATCH_LANES] {
    v[at..at + BATCH_LANES]
        .try_into()
        .expect("a block of lanes")
}

/// The first run with a state that is not finite, in the layout of [`run_batch`].
fn first_not_finite(x: &[f64], runs: usize, t_s: f64) -> Option<BatchStop> {
    // One sum per state row first: finite rows (every step of a healthy batch) cost one pass.
    if crate::linalg::lane_sum(x, |v| v * 0.0).is_finite() {
        return None;
    }
    (0..runs)
        .find(|&r| x.iter().skip(r).step_by(runs).any(|v| !v.is_finite()))
        .map(|run| BatchStop { run, t_s })
}

/// A state past this magnitude (or non-finite) ends a chunked exact run: the blow-up guard.
pub const GUARD: f64 = 1e150;

/// Up to this many states [`run_chunked`] steps the dense e^{A dt} in fixed-size arithmetic
/// (n^2 stack products a step cost less than the modal blocks' loops and the transform at
/// that size; the paper aircraft has 6).
pub const DENSE_FIXED_MAX: usize = 8;

/// What a chunked exact run steps: the system, its initial state and its grid, shared by the
/// dense and modal ways of stepping it.
struct Problem<'a> {
    a: &'a DMatrix<f64>,
    g: &'a DVector<f64>,
    x0: &'a DVector<f64>,
    grid: Grid,
    chunk: usize,
}

/// Dense stepping in the dimension `dim` (fixed-size `Const<N>` or `Dyn`), samples into
/// `buf`; the state where the guard tripped, if it did.
fn dense<D: Dim>(
    dim: D,
    p: &Problem<'_>,
    input: &mut GustField,
    buf: &mut ChunkBuffer,
    sink: &mut dyn ChunkSink,
) -> Result<(WorkStats, Stopped<nalgebra::Dyn>), NumericError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let full = Step::new(dim, p.a, p.g, p.grid.dt);
    if !full.finite() {
        return Err(NumericError::Integration {
            t_s: 0.0,
            detail: "the transition matrix e^{A dt} is not finite".into(),
        });
    }
    let mut step = Dense {
        full,
        dim,
        a: p.a,
        g: p.g,
    };
    let guard = |x: &OVector<f64, D>| x.iter().any(|v| !(v.abs() <= GUARD));
    let x0 = OVector::<f64, D>::from_iterator_generic(dim, U1, p.x0.iter().copied());
    let (stats, hit) = march(
        &mut step,
        input,
        x0,
        p.grid,
        p.chunk,
        &guard,
        &mut |k, t, x, w| buf.push(sink, k, t, x, w),
    );
    Ok((
        stats,
        hit.map(|(t, x)| (t, DVector::from_iterator(x.len(), x.iter().copied()))),
    ))
}

/// [`dense`] in the fixed-size dimension of the state (at most [`DENSE_FIXED_MAX`]).
fn dense_fixed(
    p: &Problem<'_>,
    input: &mut GustField,
    buf: &mut ChunkBuffer,
    sink: &mut dyn ChunkSink,
) -> Result<(WorkStats, Stopped<nalgebra::Dyn>), NumericError> {
    macro_rules! fixed {
        ($($n:literal)*) => {
            match p.x0.len() {
                $($n => dense(nalgebra::Const::<$n>, p, input, buf, sink),)*
                _ => unreachable!("n <= DENSE_FIXED_MAX"),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8)
}

/// Modal stepping in z (x = T z) of `m`, samples into `buf`: the state where the guard
/// tripped (as x), if it did, and how it stepped.
fn run_modal(
    m: &super::modal::Modal,
    p: &Problem<'_>,
    input: &mut GustField,
    buf: &mut ChunkBuffer,
    sink: &mut dyn ChunkSink,
) -> Result<(WorkStats, Stopped<nalgebra::Dyn>, Stepping), NumericError> {
    let guard = |x: &DVector<f64>| x.iter().any(|v| !(v.abs() <= GUARD));
    let full = ModalStep::new(m, p.grid.dt);
    if !full.finite() {
        return Err(NumericError::Integration {
            t_s: 0.0,
            detail: "the modal transition e^{B dt} is not finite".into(),
        });
    }
    let z0 = m.lu.solve(p.x0).ok_or_else(|| NumericError::Integration {
        t_s: 0.0,
        detail: "modal basis T is singular".into(),
    })?;
    let largest = m.blocks.iter().map(|b| b.1).max().unwrap_or(0);
    let stepping = Stepping {
        kind: SteppingKind::Modal,
        condition: m.condition,
        largest_block: largest,
        note: None,
    };
    sink.coordinates(Some(&m.t));
    let mut step = Modal {
        piece: ModalStep::new(m, p.grid.dt),
        full,
    };
    let (stats, hit) = march(
        &mut step,
        input,
        z0,
        p.grid,
        p.chunk,
        &guard,
        &mut |k, t, z, w| buf.push(sink, k, t, z, w),
    );
    // Identification and limits downstream read x: the one state formed here.
    Ok((stats, hit.map(|(t, z)| (t, &m.t * z)), stepping))
}

/// [`super::run_chunked`] for the `exact` method: modal stepping where A block-diagonalizes
/// with cond(T) <= [`super::modal::CONDITION_MAX`], dense otherwise.
pub fn run_chunked<S: Dynamics<nalgebra::Dyn>>(
    ss: &S,
    input: &mut GustField,
    x0: DVector<f64>,
    grid: Grid,
    chunk: usize,
    sink: &mut dyn ChunkSink,
) -> Result<Outcome<DVector<f64>>, NumericError> {
    let (a, g) = ss.matrices();
    let n = x0.len();
    let width = chunk.clamp(1, CHUNK_COLUMNS);
    let mut buf = ChunkBuffer::new(n, width);
    let p = Problem {
        a: &a,
        g: &g,
        x0: &x0,
        grid,
        chunk,
    };
    if n <= DENSE_FIXED_MAX {
        sink.coordinates(None);
        let (stats, hit) = dense_fixed(&p, input, &mut buf, sink)?;
        let hit = if buf.finish(sink) == Flow::Stop {
            None
        } else {
            hit
        };
        return Ok(Outcome {
            stats,
            limit_hit: hit,
            stepping: Some(Stepping {
                kind: SteppingKind::Dense,
                condition: f64::INFINITY,
                largest_block: n,
                note: Some(format!(
                    "{n} states: the fixed-size e^(A dt) costs less than modal blocks"
                )),
            }),
        });
    }
    let (stats, hit, stepping) = match super::modal::decompose(&a, &g) {
        Ok(m) => run_modal(&m, &p, input, &mut buf, sink)?,
        Err(r) => {
            sink.coordinates(None);
            let dyn_n = nalgebra::Dyn(n);
            let (stats, hit) = dense(dyn_n, &p, input, &mut buf, sink)?;
            let stepping = Stepping {
                kind: SteppingKind::Dense,
                condition: r.condition,
                largest_block: n,
                note: Some(r.reason),
            };
            (stats, hit, stepping)
        }
    };
    // A sink that stopped on a sample before the guard tripped ended the run there.
    let hit = if buf.finish(sink) == Flow::Stop {
        None
    } else {
        hit
    };
    Ok(Outcome {
        stats,
        limit_hit: hit,
        stepping: Some(stepping),
    })
}
