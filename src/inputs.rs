//! Gust inputs w_g(t) [ft/s | m/s, upward positive], superposed, with their breakpoints.
//!
//! Sampled turbulence (Dryden, von Karman) is generated chunk by chunk ahead of the integrator
//! (`prepare`), from the exact discretization of its vertical shaping filter, so memory stays
//! bounded and the same seed gives the same history bit for bit.

use std::path::PathBuf;

use nalgebra::{DMatrix, DVector, RowDVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::units::Units;

/// One gust with its time base resolved at the flight speed.
#[derive(Debug, Clone)]
enum Part {
    OneMinusCosine {
        start: f64,
        amplitude: f64,
        length_s: f64,
    },
    Step {
        start: f64,
        amplitude: f64,
        end: f64,
    },
    Sine {
        start: f64,
        amplitude: f64,
        w0: f64,
        w1: f64,
        duration: f64,
        end: f64,
    },
    Table {
        start: f64,
        t_s: Vec<f64>,
        w: Vec<f64>,
    },
    /// Sampled Dryden or von Karman turbulence.
    Turbulence(Box<Shaped>),
}

/// The superposed vertical gust field seen by the aircraft.
#[derive(Debug, Clone, Default)]
pub struct GustField {
    parts: Vec<Part>,
}

impl GustField {
    /// `speed` [ft/s | m/s] converts gust lengths to times; `sample_dt` [s] is the Dryden sample
    /// interval (the output interval).
    pub fn new(gusts: &[Gust], speed: f64, sample_dt: f64) -> Self {
        let parts = gusts
            .iter()
            .map(|g| match &g.shape {
                GustShape::OneMinusCosine {
                    amplitude,
                    gradient,
                } => Part::OneMinusCosine {
                    start: g.start,
                    amplitude: *amplitude,
                    length_s: 2.0 * gradient / speed,
                },
                GustShape::SharpEdged {
                    amplitude,
                    duration,
                } => Part::Step {
                    start: g.start,
                    amplitude: *amplitude,
                    end: duration.map_or(f64::INFINITY, |d| g.start + d),
                },
                GustShape::Sine {
                    amplitude,
                    frequency,
                    frequency_end,
                    duration,
                } => Part::Sine {
                    start: g.start,
                    amplitude: *amplitude,
                    w0: *frequency,
                    w1: *frequency_end,
                    duration: duration.unwrap_or(f64::INFINITY),
                    end: duration.map_or(f64::INFINITY, |d| g.start + d),
                },
                GustShape::Table { t_s, w, .. } => Part::Table {
                    start: g.start,
                    t_s: t_s.clone(),
                    w: w.clone(),
                },
                GustShape::Dryden {
                    sigma,
                    scale_length,
                    seed,
                    duration,
                }
                | GustShape::VonKarman {
                    sigma,
                    scale_length,
                    seed,
                    duration,
                } => {
                    let filter = if matches!(g.shape, GustShape::Dryden { .. }) {
                        Filter::Dryden
                    } else {
                        Filter::VonKarman
                    };
                    let end = duration.map_or(f64::INFINITY, |d| g.start + d);
                    Part::Turbulence(Box::new(Shaped::new(
                        filter,
                        *sigma,
                        *scale_length,
                        speed,
                        sample_dt,
                        *seed,
                        g.start,
                        end,
                    )))
                }
            })
            .collect();
        GustField { parts }
    }

    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// The sample times of sampled turbulence in (t0, t1) [s]: the input is linear between them
    /// with a kink at each, so the integrator restarts there (a step across a kink costs an
    /// adaptive method dozens of rejected steps).
    pub fn kinks_in(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for p in &self.parts {
            if let Part::Turbulence(d) = p {
                let (a, b) = (t0.max(d.start), t1.min(d.end));
                if b <= a {
                    continue;
                }
                let mut j = ((a - d.start) / d.dt).floor().max(0.0) as u64;
                loop {
                    let t = d.start + j as f64 * d.dt;
                    if t >= b {
                        break;
                    }
                    if t > a {
                        out.push(t);
                    }
                    j += 1;
                }
            }
        }
        out
    }

    /// Sampled turbulence whose samples (kinks) all fall on the output grid of interval `dt` [s]:
    /// the integrator can then step from sample to sample in one run instead of restarting at each.
    /// Whether w_g is linear between its kinks (sampled turbulence only): with the kinks on
    /// the grid, the first-order hold of the samples is exact.
    pub fn only_turbulence(&self) -> bool {
        !self.parts.is_empty() && self.parts.iter().all(|p| matches!(p, Part::Turbulence(_)))
    }

    pub fn kinks_on_grid(&self, dt: f64) -> bool {
        let mut any = false;
        for p in &self.parts {
            if let Part::Turbulence(d) = p {
                let r = d.start / dt;
                if (d.dt - dt).abs() > 1e-12 * dt || (r - r.round()).abs() > 1e-9 * r.abs().max(1.0)
                {
                    return false;
                }
                any = true;
            }
        }
        any
    }

    /// Times where an input or its derivative jumps: the integrator restarts there.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut b = Vec::new();
        for p in &self.parts {
            match p {
                Part::OneMinusCosine {
                    start, length_s, ..
                } => b.extend([*start, start + length_s]),
                Part::Step { start, end, .. } | Part::Sine { start, end, .. } => {
                    b.extend([*start, *end])
                }
                Part::Table { start, t_s, .. } => {
                    b.extend([start + t_s[0], start + t_s[t_s.len() - 1]])
                }
                Part::Turbulence(d) => b.extend([d.start, d.end]),
            }
        }
        b.retain(|t| t.is_finite());
        b.sort_by(f64::total_cmp);
        b.dedup();
        b
    }

    /// Generates stochastic parts far enough to cover [.., t_end_s].
    pub fn prepare(&mut self, t_end_s: f64) {
        for p in &mut self.parts {
            if let Part::Turbulence(d) = p {
                d.extend_to(t_end_s);
            }
        }
    }

    /// Drops stochastic samples before `t_s` (the integrator never goes back further).
    pub fn forget_before(&mut self, t_s: f64) {
        for p in &mut self.parts {
            if let Part::Turbulence(d) = p {
                d.forget_before(t_s);
            }
        }
    }

    /// w_g(t) [ft/s | m/s]. Breakpoints belong to the later piece (right-continuous).
    /// w_g(t): the sum of every part, +0 with none (`Sum` for f64 would start from -0).
    #[inline]
    pub fn velocity(&self, t: f64) -> f64 {
        self.parts.iter().fold(0.0, |acc, p| acc + p.velocity(t))
    }

    /// w_g(t) [ft/s | m/s] of every field at one `t` into `out`, each the bits of
    /// [`Self::velocity`]. Fields of one turbulence part on one grid (the seeds of a Monte Carlo
    /// batch) share the position on it: one division for all of them instead of one each.
    pub fn velocities(fields: &[GustField], t: f64, out: &mut [f64]) {
        let lead = match fields.first().map(|f| f.parts.as_slice()) {
            Some([Part::Turbulence(d)]) => d,
            _ => {
                for (f, w) in fields.iter().zip(out.iter_mut()) {
                    *w = f.velocity(t);
                }
                return;
            }
        };
        if t < lead.start || t >= lead.end {
            for (f, w) in fields.iter().zip(out.iter_mut()) {
                *w = f.velocity(t);
            }
            return;
        }
        // Shaped::at's position, once: x >= 0 here, so truncation is floor.
        let x = (t - lead.start) / lead.dt;
        let k = x as usize;
        let frac = x - k as f64;
        for (f, w) in fields.iter().zip(out.iter_mut()) {
            *w = match f.parts.as_slice() {
                [Part::Turbulence(d)] if d.same_grid(lead) => 0.0 + d.at_index(k, frac),
                _ => f.velocity(t),
            };
        }
    }
}

impl Part {
    #[inline]
    fn velocity(&self, t: f64) -> f64 {
        match self {
            Part::OneMinusCosine {
                start,
                amplitude,
                length_s,
            } => {
                let tau = t - start;
                if (0.0..*length_s).contains(&tau) {
                    0.5 * amplitude * (1.0 - (2.0 * std::f64::consts::PI * tau / length_s).cos())
                } else {
                    0.0
                }
            }
            Part::Step {
                start,
                amplitude,
                end,
            } => {
                if t >= *start && t < *end {
                    *amplitude
                } else {
                    0.0
                }
            }
            Part::Sine {
                start,
                amplitude,
                w0,
                w1,
                duration,
                end,
            } => {
                if t >= *start && t < *end {
                    let tau = t - start;
                    let chirp = if duration.is_finite() {
                        (w1 - w0) * tau * tau / (2.0 * duration)
                    } else {
                        0.0
                    };
                    amplitude * (w0 * tau + chirp).sin()
                } else {
                    0.0
                }
            }
            Part::Table { start, t_s, w } => interp(t_s, w, t - start),
            Part::Turbulence(d) => d.velocity(t),
        }
    }
}

/// Linear interpolation, zero outside [t_first, t_last).
fn interp(t_s: &[f64], w: &[f64], t: f64) -> f64 {
    if t < t_s[0] || t >= t_s[t_s.len() - 1] {
        return 0.0;
    }
    let i = t_s.partition_point(|&x| x <= t).saturating_sub(1);
    let (t0, t1) = (t_s[i], t_s[i + 1]);
    w[i] + (w[i + 1] - w[i]) * (t - t0) / (t1 - t0)
}

/// The shaping filter of sampled turbulence, on unit white noise (one-sided output PSD
/// |H(i w)|^2 / pi), T = L / V:
/// - Dryden (MIL-F-8785C), exact: H(s) = sigma sqrt(T) (1 + sqrt(3) T s) / (1 + T s)^2, i.e.
///   Phi_w(w) = sigma^2 (T/pi) (1 + 3 (T w)^2) / (1 + (T w)^2)^2;
/// - von Karman, the rational approximation of MIL-HDBK-1797 (as in MATLAB's Aerospace Blockset
///   "Von Karman Wind Turbulence Model"), with T = L / V for L the scale length of
///   Phi_w = sigma^2 (T/pi) (1 + 8/3 (1.339 T w)^2) / (1 + (1.339 T w)^2)^(11/6) (L = 2500 ft
///   above 2000 ft): H(s) = sigma sqrt(T) (1 + 2.7478 T s + 0.3398 (T s)^2) /
///   (1 + 2.9958 T s + 1.9754 (T s)^2 + 0.1539 (T s)^3). Within 1 % of the exact spectrum for
///   T w < 1 and 5 % to T w = 10; it falls as w^-2 above instead of w^-5/3 (36 % low at
///   T w = 100), so its variance is 0.96 sigma^2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filter {
    Dryden,
    VonKarman,
}

impl Filter {
    /// (F, C) of a controllable canonical realization z' = F z + e_n u, w = C z.
    fn realization(self, sigma: f64, t: f64) -> (DMatrix<f64>, RowDVector<f64>) {
        let k = sigma * t.sqrt();
        match self {
            Filter::Dryden => {
                // (1 + sqrt3 T s) / (T^2 (s^2 + 2 s/T + 1/T^2))
                let f = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0 / (t * t), -2.0 / t]);
                let g = k / (t * t);
                (f, RowDVector::from_row_slice(&[g, g * 3f64.sqrt() * t]))
            }
            Filter::VonKarman => {
                let (b1, b2, b3) = (2.9958, 1.9754, 0.1539);
                let (a1, a2) = (2.7478, 0.3398);
                let t3 = b3 * t * t * t;
                let f = DMatrix::from_row_slice(
                    3,
                    3,
                    &[
                        0.0,
                        1.0,
                        0.0,
                        0.0,
                        0.0,
                        1.0,
                        -1.0 / t3,
                        -b1 * t / t3,
                        -b2 * t * t / t3,
                    ],
                );
                let g = k / t3;
                (
                    f,
                    RowDVector::from_row_slice(&[g, g * a1 * t, g * a2 * t * t]),
                )
            }
        }
    }

    /// The filter's one-sided output PSD |H(i w)|^2 / pi [(velocity)^2 s/rad]: what a time
    /// history of this turbulence has (for von Karman, the rational approximation).
    pub fn psd(self, sigma: f64, t: f64, w: f64) -> f64 {
        let s = nalgebra::Complex::new(0.0, t * w);
        let one = nalgebra::Complex::new(1.0, 0.0);
        let h = match self {
            Filter::Dryden => (one + s * 3f64.sqrt()) / ((one + s) * (one + s)),
            Filter::VonKarman => {
                (one + s * 2.7478 + s * s * 0.3398)
                    / (one + s * 2.9958 + s * s * 1.9754 + s * s * s * 0.1539)
            }
        };
        sigma * sigma * t * h.norm_sqr() / std::f64::consts::PI
    }
}

/// Sampled turbulence: the shaping filter's state at the sample times from its exact
/// discretization (z_{k+1} = Phi z_k + Qd^(1/2) n_k, started from the stationary covariance),
/// so the samples have exactly the filter's covariance at any interval; linear in between.
#[derive(Debug, Clone)]
pub struct Shaped {
    start: f64,
    end: f64,
    dt: f64,
    phi: DMatrix<f64>,
    /// Square root of the discrete process-noise covariance.
    q_sqrt: DMatrix<f64>,
    c: RowDVector<f64>,
    state: DVector<f64>,
    rng: ChaCha8Rng,
    /// Index of samples[0] on the grid start + k dt.
    first_index: usize,
    samples: Vec<f64>,
}

impl Shaped {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        filter: Filter,
        sigma: f64,
        scale_length: f64,
        speed: f64,
        dt: f64,
        seed: u64,
        start: f64,
        end: f64,
    ) -> Self {
        let (phi, qd, c, p_inf) = Self::discretize(filter, sigma, scale_length / speed, dt);
        let n = phi.nrows();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let p_sqrt = sym_sqrt(&p_inf);
        let n0 = DVector::from_fn(n, |_, _| StandardNormal.sample(&mut rng));
        let state = p_sqrt * n0;
        let mut d = Shaped {
            start,
            end,
            dt,
            phi,
            q_sqrt: sym_sqrt(&qd),
            c,
            state,
            rng,
            first_index: 0,
            samples: Vec::new(),
        };
        d.samples.push(d.c.dot(&d.state.transpose()));
        d
    }

    /// (Phi, Qd, C, P_inf) of the filter sampled at dt; C P_inf C^T is the filter's variance.
    pub fn discretize(
        filter: Filter,
        sigma: f64,
        t_c: f64,
        dt: f64,
    ) -> (DMatrix<f64>, DMatrix<f64>, RowDVector<f64>, DMatrix<f64>) {
        let (f, c) = filter.realization(sigma, t_c);
        let n = f.nrows();
        // Van Loan: expm([[-F, G G^T], [0, F^T]] dt) = [[., Phi^-1 Qd], [0, Phi^T]], G = e_n.
        let mut vl = DMatrix::zeros(2 * n, 2 * n);
        vl.view_mut((0, 0), (n, n)).copy_from(&(-&f * dt));
        vl[(n - 1, 2 * n - 1)] = dt;
        vl.view_mut((n, n), (n, n)).copy_from(&(f.transpose() * dt));
        let e = vl.exp();
        let phi: DMatrix<f64> = e.view((n, n), (n, n)).transpose();
        let qd = &phi * e.view((0, n), (n, n));
        let qd = (&qd + qd.transpose()) * 0.5;
        // Continuous Lyapunov F P + P F^T + G G^T = 0 by Kronecker: (I (x) F + F (x) I) vec P.
        let eye = DMatrix::<f64>::identity(n, n);
        let kron = eye.kronecker(&f) + f.kronecker(&eye);
        let mut rhs = DVector::zeros(n * n);
        rhs[n * n - 1] = -1.0;
        let p = kron.lu().solve(&rhs).expect("a stable filter");
        let p = DMatrix::from_column_slice(n, n, p.as_slice());
        let p_inf = (&p + p.transpose()) * 0.5;
        (phi, qd, c, p_inf)
    }

    fn extend_to(&mut self, t_end: f64) {
        let t_end = t_end.min(self.end);
        // The samples the loop below adds, reserved at once (pushing them grew the vector a
        // dozen times over a long run).
        let have = self.first_index + self.samples.len();
        let want = ((t_end + self.dt - self.start) / self.dt).floor();
        if want.is_finite() && want > have as f64 {
            self.samples
                .reserve((want as usize + 1).saturating_sub(have));
        }
        let target = t_end + self.dt;
        match self.state.len() {
            2 => self.extend_fixed::<2>(target),
            3 => self.extend_fixed::<3>(target),
            n => unreachable!("a turbulence filter of {n} states: Dryden's has 2, von Karman's 3"),
        }
    }

    /// Whether the grid sample after the last one held is still at or before `target` [s].
    fn wants_more(&self, target: f64) -> bool {
        self.start + (self.first_index + self.samples.len()) as f64 * self.dt <= target
    }

    /// Samples the filter of `N` states on the grid until [`Self::wants_more`] says stop:
    /// state' = phi state + q_sqrt noise, w = c state, on the stack (loops of run-time length
    /// and heap vectors cost more than the arithmetic at 2 or 3 states). The sums run in
    /// gemv's order, and c . state from 0 in index order as RowDVector::dot does.
    fn extend_fixed<const N: usize>(&mut self, target: f64) {
        let mut phi = [[0.0; N]; N];
        let mut q = [[0.0; N]; N];
        let mut c = [0.0; N];
        let mut s = [0.0; N];
        for i in 0..N {
            for j in 0..N {
                phi[j][i] = self.phi[(i, j)];
                q[j][i] = self.q_sqrt[(i, j)];
            }
            c[i] = self.c[i];
            s[i] = self.state[i];
        }
        let mut z = [0.0; N];
        while self.wants_more(target) {
            for v in z.iter_mut() {
                *v = StandardNormal.sample(&mut self.rng);
            }
            let mut next = [0.0; N];
            for (i, out) in next.iter_mut().enumerate() {
                let mut acc = phi[0][i] * s[0];
                for j in 1..N {
                    acc += phi[j][i] * s[j];
                }
                for j in 0..N {
                    acc += q[j][i] * z[j];
                }
                *out = acc;
            }
            s = next;
            let mut w = 0.0;
            for (c, s) in c.iter().zip(s.iter()) {
                w += c * s;
            }
            self.samples.push(w);
        }
        self.state.copy_from_slice(&s);
    }

    /// Whether `other` samples on the same grid over the same span.
    #[inline]
    fn same_grid(&self, other: &Shaped) -> bool {
        self.start == other.start && self.dt == other.dt && self.end == other.end
    }

    fn forget_before(&mut self, t: f64) {
        let k = ((t - self.start) / self.dt).floor() as isize - 1;
        if k > self.first_index as isize {
            let drop = (k as usize - self.first_index).min(self.samples.len().saturating_sub(2));
            self.samples.drain(..drop);
            self.first_index += drop;
        }
    }

    fn velocity(&self, t: f64) -> f64 {
        if t < self.start || t >= self.end {
            return 0.0;
        }
        self.at((t - self.start) / self.dt)
    }

    /// The samples interpolated at `x` >= 0 sample intervals from the start.
    #[inline]
    fn at(&self, x: f64) -> f64 {
        // x >= 0 here, so truncation is floor (and no libm call: the solvers ask 6-15 times a step).
        let k = x as usize;
        self.at_index(k, x - k as f64)
    }

    /// [`Self::at`] with x split into its sample index `k` and the fraction `frac` after it.
    #[inline]
    fn at_index(&self, k: usize, frac: f64) -> f64 {
        let i = k.saturating_sub(self.first_index);
        match (self.samples.get(i), self.samples.get(i + 1)) {
            (Some(a), Some(b)) => a + (b - a) * frac,
            (Some(a), None) => *a,
            _ => 0.0,
        }
    }

    /// Generates `n` samples from a fresh generator (for tests and tables).
    pub fn sample_series(
        filter: Filter,
        sigma: f64,
        scale_length: f64,
        speed: f64,
        dt: f64,
        seed: u64,
        n: usize,
    ) -> Vec<f64> {
        let mut d = Shaped::new(
            filter,
            sigma,
            scale_length,
            speed,
            dt,
            seed,
            0.0,
            f64::INFINITY,
        );
        d.extend_to((n as f64 - 1.5) * dt);
        d.samples.truncate(n);
        d.samples
    }
}

/// Symmetric positive semi-definite square root (negative round-off eigenvalues clamped).
fn sym_sqrt(m: &DMatrix<f64>) -> DMatrix<f64> {
    let e = m.clone().symmetric_eigen();
    let d = DMatrix::from_diagonal(&e.eigenvalues.map(|x| x.max(0.0).sqrt()));
    &e.eigenvectors * d * e.eigenvectors.transpose()
}

/// Gust amplitude: given, or the CS-25.341 design gust velocity.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum GustShape {
    /// U/2 (1 - cos(pi V (t - start) / H)) for 0 <= t - start <= 2H/V.
    OneMinusCosine { amplitude: f64, gradient: f64 },
    /// Step of `amplitude` from `start`, lasting `duration` [s] (forever if None).
    SharpEdged {
        amplitude: f64,
        duration: Option<f64>,
    },
    /// amplitude sin(phase(t)), frequency [rad/s] swept linearly to `frequency_end` over `duration`.
    Sine {
        amplitude: f64,
        frequency: f64,
        frequency_end: f64,
        duration: Option<f64>,
    },
    /// Dryden vertical turbulence (MIL-F-8785C): sigma [ft/s | m/s], scale length L [ft | m].
    Dryden {
        sigma: f64,
        scale_length: f64,
        seed: u64,
        duration: Option<f64>,
    },
    /// von Karman vertical turbulence by the rational shaping filter of MIL-HDBK-1797
    /// (`inputs::Filter`): sigma [ft/s | m/s], scale length L [ft | m] (default 2500 ft, 762 m).
    VonKarman {
        sigma: f64,
        scale_length: f64,
        seed: u64,
        duration: Option<f64>,
    },
    /// Tabulated (t [s] relative to start, w_g) from a CSV file, linearly interpolated.
    Table {
        file: PathBuf,
        #[serde(skip)]
        t_s: Vec<f64>,
        #[serde(skip)]
        w: Vec<f64>,
    },
}

/// The default turbulence scale length [ft | m]: MIL-F-8785C Dryden 1750 ft (533.4 m); von
/// Karman 2500 ft (762 m, FAR 25 App. G).
pub fn default_scale_length(units: Units, dryden: bool) -> f64 {
    match (units, dryden) {
        (Units::Us, true) => 1750.0,
        (Units::Si, true) => 533.4,
        (Units::Us, false) => 2500.0,
        (Units::Si, false) => 762.0,
    }
}

/// One vertical gust, upward positive [ft/s | m/s].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Gust {
    /// Start time [s], >= 0, default 0.
    pub start: f64,
    pub shape: GustShape,
}

impl Gust {
    /// When the gust ends [s] at flight speed `speed` [ft/s | m/s]; None if it never ends.
    pub fn end_s(&self, speed: f64) -> Option<f64> {
        match &self.shape {
            GustShape::OneMinusCosine { gradient, .. } => Some(self.start + 2.0 * gradient / speed),
            GustShape::SharpEdged { duration, .. }
            | GustShape::Sine { duration, .. }
            | GustShape::Dryden { duration, .. }
            | GustShape::VonKarman { duration, .. } => duration.map(|d| self.start + d),
            GustShape::Table { t_s, .. } => Some(self.start + t_s[t_s.len() - 1]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_dryden_stationary_variance_is_sigma_squared() {
        let (phi, qd, c, p) = Shaped::discretize(Filter::Dryden, 3.0, 1750.0 / 1800.0, 1e-3);
        // P_inf satisfies the discrete Lyapunov equation and gives sigma^2 at the output.
        let resid = &phi * &p * phi.transpose() + qd - &p;
        assert!(resid.norm() / p.norm() < 1e-9, "{resid}");
        assert!(((&c * &p * c.transpose())[0] / 9.0 - 1.0).abs() < 1e-9);
    }

    /// The von Karman filter: its stationary variance (Lyapunov) equals the integral of its PSD
    /// (quadrature, 1e-3) and the same integral in closed form by residues (1e-9), 0.96 sigma^2
    /// (the rational tail), and its PSD is within 1 % of the exact von Karman spectrum for
    /// T w <= 1 and 5 % to T w = 10.
    #[test]
    fn val_von_karman_filter_variance_and_spectrum() {
        let (sigma, t) = (2.0, 1.5);
        let (phi, qd, c, p) = Shaped::discretize(Filter::VonKarman, sigma, t, 1e-3);
        let resid = &phi * &p * phi.transpose() + qd - &p;
        assert!(resid.norm() / p.norm() < 1e-9, "{resid}");
        let var = (&c * &p * c.transpose())[0];
        let (lo, hi, n) = (1e-4f64.ln(), 1e5f64.ln(), 200_000);
        let w: Vec<f64> = (0..n)
            .map(|i| (lo + (hi - lo) * i as f64 / (n - 1) as f64).exp())
            .collect();
        let integral: f64 = (1..n)
            .map(|i| {
                0.5 * (Filter::VonKarman.psd(sigma, t, w[i])
                    + Filter::VonKarman.psd(sigma, t, w[i - 1]))
                    * (w[i] - w[i - 1])
            })
            .sum();
        assert!((integral / var - 1.0).abs() < 1e-3, "{integral} vs {var}");
        // The reference: var / sigma^2 = (1/2 pi) int |H(i u)|^2 du over the whole axis for the
        // filter H(s) = (1 + 2.7478 s + 0.3398 s^2) / (1 + 2.9958 s + 1.9754 s^2 + 0.1539 s^3)
        // (u = T w), by residues: closing in the left half-plane, the sum over D's roots p of
        // N(p) N(-p) / (D'(p) D(-p)). Not 1: the rational fit's spectrum falls below the exact
        // von Karman spectrum (w^-2 instead of w^-5/3 at high frequency), so it misses 4 %.
        type C = nalgebra::Complex<f64>;
        let num = [1.0, 2.7478, 0.3398];
        let den = [1.0, 2.9958, 1.9754, 0.1539];
        let poly = |c: &[f64], s: C| c.iter().rev().fold(C::new(0.0, 0.0), |acc, &k| acc * s + k);
        let dpoly = |c: &[f64], s: C| {
            (1..c.len())
                .rev()
                .fold(C::new(0.0, 0.0), |acc, i| acc * s + c[i] * i as f64)
        };
        // D's roots by Durand-Kerner (monic: divided by 0.1539).
        let mut roots = [
            C::new(0.4, 0.9),
            C::new(0.4, 0.9).powu(2),
            C::new(0.4, 0.9).powu(3),
        ];
        for _ in 0..500 {
            for i in 0..3 {
                let mut q = C::new(den[3], 0.0);
                for j in 0..3 {
                    if j != i {
                        q *= roots[i] - roots[j];
                    }
                }
                roots[i] -= poly(&den, roots[i]) / q;
            }
        }
        let mut residues = C::new(0.0, 0.0);
        for &p in &roots {
            assert!(p.re < 0.0 && poly(&den, p).norm() < 1e-12, "root {p}");
            residues += poly(&num, p) * poly(&num, -p) / (dpoly(&den, p) * poly(&den, -p));
        }
        assert!(residues.im.abs() < 1e-12, "{residues}");
        let reference = residues.re;
        assert!(
            (var / (sigma * sigma) / reference - 1.0).abs() < 1e-9,
            "{} vs {reference} by residues",
            var / (sigma * sigma)
        );
        assert!((reference - 0.96).abs() < 0.01, "{reference}");
        let exact = |w: f64| {
            let y = 1.339 * t * w;
            sigma * sigma * t / std::f64::consts::PI * (1.0 + 8.0 / 3.0 * y * y)
                / (1.0 + y * y).powf(11.0 / 6.0)
        };
        for &tw in &[0.01, 0.1, 0.5, 1.0, 3.0, 10.0] {
            let r = Filter::VonKarman.psd(sigma, t, tw / t) / exact(tw / t);
            assert!(
                (r - 1.0).abs() < if tw <= 1.0 { 0.01 } else { 0.05 },
                "T w = {tw}: ratio {r}"
            );
        }
    }

    #[test]
    fn val_dryden_sample_variance_converges_to_sigma_squared() {
        // T = L/V ~ 0.97 s; 2000 s at 100 Hz holds ~2000 correlation times: the relative
        // standard error of the variance is about sqrt(2 * 2T/N_T) ~ 4 %.
        let sigma = 2.0;
        let v = Shaped::sample_series(Filter::Dryden, sigma, 1750.0, 1800.0, 0.01, 7, 200_000);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
        assert!((var / (sigma * sigma) - 1.0).abs() < 0.12, "variance {var}");
        let again = Shaped::sample_series(Filter::Dryden, sigma, 1750.0, 1800.0, 0.01, 7, 200_000);
        assert!(
            v.iter()
                .zip(&again)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "same seed, same bits"
        );
        let other = Shaped::sample_series(Filter::Dryden, sigma, 1750.0, 1800.0, 0.01, 8, 1000);
        assert_ne!(v[..1000], other[..]);
    }

    #[test]
    fn val_one_minus_cosine_peaks_at_amplitude_after_h_of_travel() {
        let g = Gust {
            start: 1.0,
            shape: GustShape::OneMinusCosine {
                amplitude: 20.0,
                gradient: 300.0,
            },
        };
        let f = GustField::new(&[g], 1500.0, 1e-3);
        assert_eq!(f.velocity(0.999), 0.0);
        assert!((f.velocity(1.0 + 300.0 / 1500.0) - 20.0).abs() < 1e-12);
        assert_eq!(f.velocity(1.0 + 600.0 / 1500.0 + 1e-9), 0.0);
        assert_eq!(f.breakpoints(), vec![1.0, 1.4]);
    }
}
