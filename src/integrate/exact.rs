//! The `exact` method: the linear system's exact discretization on the output grid (no ODE
//! solver), the floor the Runge-Kutta methods are measured against.

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DVector, DefaultAllocator, Dim, OMatrix, OVector, U1};

use super::{Dynamics, Flow, Grid, Outcome, Sink, WorkStats};
use crate::error::NumericError;
use crate::inputs::GustField;

/// 4-point Gauss-Legendre nodes and weights on [0, 1].
const GAUSS4: [(f64, f64); 4] = [
    (0.5 - 0.5 * 0.861_136_311_594_052_6, 0.5 * 0.347_854_845_137_453_8),
    (0.5 - 0.5 * 0.339_981_043_584_856_3, 0.5 * 0.652_145_154_862_546_2),
    (0.5 + 0.5 * 0.339_981_043_584_856_3, 0.5 * 0.652_145_154_862_546_2),
    (0.5 + 0.5 * 0.861_136_311_594_052_6, 0.5 * 0.347_854_845_137_453_8),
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
        let vec = |v: DVector<f64>| OVector::<f64, D>::from_iterator_generic(dim, U1, v.iter().copied());
        let gamma = GAUSS4.map(|(x, w)| vec(expm(a * (h * (1.0 - x))) * g * (h * w)));
        let hold = [0, 1].map(|end| gamma.iter().zip(GAUSS4).fold(gamma[0].clone() * 0.0, |acc, (gm, (x, _))| acc + gm * if end == 0 { 1.0 - x } else { x }));
        Step { phi: OMatrix::<f64, D, D>::from_iterator_generic(dim, dim, expm(a * h).iter().copied()), gamma, s: GAUSS4.map(|(x, _)| h * x), hold }
    }

    fn finite(&self) -> bool {
        self.phi.iter().chain(self.gamma.iter().flat_map(|g| g.iter())).all(|v| v.is_finite())
    }

    fn advance(&self, input: &GustField, t: f64, x: &mut OVector<f64, D>, tmp: &mut OVector<f64, D>) {
        tmp.gemv(1.0, &self.phi, x, 0.0);
        if !input.is_empty() {
            for (gam, s) in self.gamma.iter().zip(self.s) {
                tmp.axpy(input.velocity(t + s), gam, 1.0);
            }
        }
        std::mem::swap(x, tmp);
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

/// Same contract as [`super::run`]; `chunk` samples of turbulence are generated at a time.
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
        return Err(NumericError::Integration { t_s: 0.0, detail: "the transition matrix e^{A dt} is not finite".into() });
    }
    let t_end = grid.time(grid.n);
    let breaks: Vec<f64> = input.breakpoints().into_iter().filter(|&b| b > 0.0 && b < t_end).collect();
    let kinks_on_grid = input.kinks_on_grid(grid.dt);
    let chunk = chunk.max(1);
    input.prepare(grid.time(chunk.min(grid.n)) + grid.dt);
    let mut stats = WorkStats::default();
    if limit(&x0) {
        return Ok(Outcome { stats, limit_hit: Some((0.0, x0)) });
    }
    // Turbulence alone, sampled on the grid from t = 0 on: linear over every step.
    let linear = input.only_turbulence() && kinks_on_grid && breaks.is_empty();
    let mut w0 = input.velocity(0.0);
    if sink(0, 0.0, &x0, w0) == Flow::Stop {
        return Ok(Outcome { stats, limit_hit: None });
    }
    let mut x = x0;
    let mut tmp = x.clone();
    let mut next_break = 0usize;
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + a.abs());
    let mut cuts: Vec<f64> = Vec::new();
    for k in 0..grid.n {
        let (t0, t1) = (grid.time(k), grid.time(k + 1));
        if k % chunk == 0 {
            input.prepare(grid.time((k + chunk).min(grid.n)) + grid.dt);
            input.forget_before(t0);
        }
        let w1 = input.velocity(t1);
        if linear {
            full.advance_linear(w0, w1, &mut x, &mut tmp);
            stats.accepted_steps += 1;
        } else {
            // Input breakpoints strictly inside this interval (on a grid time they need nothing:
            // the quadrature never evaluates the input at an interval's ends).
            while next_break < breaks.len() && (breaks[next_break] < t0 || near(breaks[next_break], t0)) {
                next_break += 1;
            }
            cuts.clear();
            cuts.extend(breaks[next_break..].iter().copied().take_while(|&b| b < t1 && !near(b, t1)));
            if !kinks_on_grid {
                cuts.extend(input.kinks_in(t0, t1).into_iter().filter(|&b| !near(b, t0) && !near(b, t1)));
            }
            if cuts.is_empty() {
                full.advance(input, t0, &mut x, &mut tmp);
                stats.accepted_steps += 1;
            } else {
                cuts.sort_by(f64::total_cmp);
                cuts.dedup_by(|b, a| near(*a, *b));
                cuts.push(t1);
                let mut p = t0;
                for &c in &cuts {
                    Step::new(dim, &a, &g, c - p).advance(input, p, &mut x, &mut tmp);
                    stats.accepted_steps += 1;
                    p = c;
                }
            }
        }
        if !x.iter().all(|v| v.is_finite()) || limit(&x) {
            return Ok(Outcome { stats, limit_hit: Some((t1, x)) });
        }
        if sink(k + 1, t1, &x, w1) == Flow::Stop {
            break;
        }
        w0 = w1;
    }
    Ok(Outcome { stats, limit_hit: None })
}
