//! A simulated subcritical flight-test programme: at each speed a free decay (ERA) or a
//! turbulence response (NExT-ERA) with sensor noise, the modes' damping; the flutter speed predicted from those points alone, by damping
//! extrapolation and by the Zimmerman-Weissenburger flutter margin, against the eigen answer.
//!
//! Flutter margin of two modes s_k = b_k +- i w_k (b_k < 0 stable), Zimmerman & Weissenburger
//! (1964):
//! F = ((w2^2 - w1^2) / 2 + (b2^2 - b1^2) / 2)^2 + 4 b1 b2 ((w2^2 + w1^2) / 2 + 2 ((b1 + b2) / 2)^2)
//!     - ((b2 - b1) / (b2 + b1) ((w2^2 - w1^2) / 2) + 2 ((b1 + b2) / 2)^2)^2,
//! positive while stable, zero at binary flutter, and for a two-mode quasi-steady system a
//! quadratic in dynamic pressure: the root of a quadratic fit of F against q predicts q_F.

use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use serde::Serialize;

use super::data::Record;
use super::modal::{self, IdMode};
use crate::analysis::general;
use crate::error::Error;
use crate::model::Aeroelastic;
use crate::scenario::{Scenario, Template};

/// Settings; `Default`: 10 s free decays from the scenario's initial state, 2% noise, seed 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Test speeds V / V_ref.
    pub speeds: Vec<f64>,
    /// Run length [s], default 10 (a free decay; 120 is a turbulence record's usual length).
    pub duration_s: f64,
    /// Instead of free decays: Dryden turbulence of this RMS [ft/s | m/s] (L = 1750 ft, 533.4 m;
    /// seed `seed` + the point's index) from rest, identified output-only by NExT-ERA on pitch
    /// and tip deflection (plunge drifts under turbulence); a model file's every output.
    pub turbulence: Option<f64>,
    /// Gaussian sensor noise, relative to each channel's RMS, default 0.02.
    pub noise: f64,
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            speeds: vec![],
            duration_s: 10.0,
            turbulence: None,
            noise: 0.02,
            seed: 1,
        }
    }
}

/// The slowest test speed, as a ratio of V_ref: below it a free decay of the run length is a
/// quasi-static drift (a denormal ratio printed V = inf).
pub const MIN_SPEED_RATIO: f64 = 0.01;
/// The fastest test speed, as a ratio of V_ref.
pub const MAX_SPEED_RATIO: f64 = 10.0;

impl Options {
    /// Refuses options outside their ranges: at least 3 speeds from [`MIN_SPEED_RATIO`] to
    /// [`MAX_SPEED_RATIO`], 0.5 s <= duration <= 3600 s, 1e-9 <= turbulence sigma <= 1e4,
    /// 0 <= noise <= 1.
    pub fn check(&self) -> Result<(), Error> {
        let speeds = &self.speeds;
        let ok = |r: &f64| r.is_finite() && (MIN_SPEED_RATIO..=MAX_SPEED_RATIO).contains(r);
        if speeds.len() < 3 || !speeds.iter().all(ok) {
            let found: Vec<String> = speeds.iter().map(|r| crate::io::short_number(*r)).collect();
            return Err(Error::InvalidParameter {
                parameter: "speeds",
                expected: format!(
                    "at least 3 speed ratios from {MIN_SPEED_RATIO} to {MAX_SPEED_RATIO}"
                ),
                found: format!("[{}]", found.join(", ")),
            });
        }
        crate::error::check_range("duration_s", self.duration_s, 0.5, 3600.0)?;
        if let Some(sigma) = self.turbulence {
            crate::error::check_range("turbulence", sigma, 1e-9, 1e4)?;
        }
        crate::error::check_range("noise", self.noise, 0.0, 1.0)
    }

    /// The usual run length [s]: 10 for a free decay, 120 for a turbulence record (`turbulent`).
    pub fn default_duration_s(turbulent: bool) -> f64 {
        if turbulent { 120.0 } else { 10.0 }
    }
}

/// One test point: identified modes paired with the eigenvalue labels at that speed.
#[derive(Debug, Clone, Serialize)]
pub struct TestPoint {
    pub speed_ratio: f64,
    pub speed: f64,
    /// (label, identified mode, eigen damping ratio, eigen frequency)
    pub modes: Vec<(String, IdMode, f64, f64)>,
    /// Identified modes no eigenvalue is within [`PAIR_TOLERANCE`] of in frequency (or a
    /// second one nearest the same label): (omega [rad/s], zeta, sigma [1/s]). Not used in the
    /// predictions.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unpaired: Vec<(f64, f64, f64)>,
}

/// An identified mode is paired with an eigenvalue only within this fraction of the
/// eigenvalue's frequency (a 165 rad/s pole was labelled bending for an eigenvalue at 48.8).
pub const PAIR_TOLERANCE: f64 = 0.25;

#[derive(Debug, Clone, Serialize)]
pub struct Programme {
    pub scenario: String,
    /// The runs' Dryden turbulence RMS [ft/s | m/s] (NExT-ERA), or None: free decays (ERA).
    pub turbulence: Option<f64>,
    /// Run length [s].
    pub duration_s: f64,
    pub points: Vec<TestPoint>,
    /// The two modes of the flutter margin (the least damped at the last point and its partner).
    pub modes: [String; 2],
    /// V_F / V_ref from extrapolating the critical mode's decay rate (quadratic in V) to zero.
    pub damping_extrapolation: Option<f64>,
    /// Its standard deviation from the fit's residuals (delta method; 4 points or more).
    pub damping_extrapolation_sd: Option<f64>,
    /// The fit's degree: 2, or 1 where the quadratic has no root past the last point.
    pub damping_extrapolation_degree: Option<usize>,
    /// V_F / V_ref from the flutter margin (quadratic in q = V^2) reaching zero.
    pub flutter_margin: Option<f64>,
    /// Its standard deviation, likewise.
    pub flutter_margin_sd: Option<f64>,
    /// The fit's degree in q, likewise.
    pub flutter_margin_degree: Option<usize>,
    /// The eigen analysis' V_F / V_ref.
    pub eigen: Option<f64>,
    /// The two modes' eigenvalues over the tested range and beyond: (V / V_ref, label, zeta, omega).
    pub eigen_curves: Vec<(f64, String, f64, f64)>,
    /// Flutter margin at each test point (V / V_ref, F) and the quadratic fit's coefficients in q.
    pub margin_points: Vec<(f64, f64)>,
    pub margin_fit: Option<[f64; 3]>,
    /// The disturbance each free decay starts from when the scenario excites nothing (no
    /// `[initial]`, no gust): `validate`'s default, described; None when the scenario's own.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excitation: Option<String>,
}

/// Zimmerman-Weissenburger flutter margin of two modes s = b + i w.
pub fn flutter_margin(m1: (f64, f64), m2: (f64, f64)) -> f64 {
    let ((b1, w1), (b2, w2)) = (m1, m2);
    let (dw, sw, bm) = (
        (w2 * w2 - w1 * w1) / 2.0,
        (w2 * w2 + w1 * w1) / 2.0,
        (b1 + b2) / 2.0,
    );
    let a = dw + (b2 * b2 - b1 * b1) / 2.0;
    let c = (b2 - b1) / (b2 + b1) * dw + 2.0 * bm * bm;
    a * a + 4.0 * b1 * b2 * (sw + 2.0 * bm * bm) - c * c
}

/// Least-squares polynomial y = c0 + c1 x + c2 x^2 of `degree` 1 (c2 = 0) or 2.
fn poly_fit(xs: &[f64], ys: &[f64], degree: usize) -> Option<[f64; 3]> {
    if xs.len() <= degree {
        return None;
    }
    let a = nalgebra::DMatrix::from_fn(xs.len(), degree + 1, |i, j| xs[i].powi(j as i32));
    let b = nalgebra::DVector::from_column_slice(ys);
    let c = crate::linalg::svd(a)?.solve(&b, 1e-14).ok()?;
    Some([c[0], c[1], if degree == 2 { c[2] } else { 0.0 }])
}

/// The polynomial's smallest real root above `x_min`.
fn smallest_root([c0, c1, c2]: [f64; 3], x_min: f64) -> Option<f64> {
    let roots: Vec<f64> = if c2.abs() < 1e-14 * (c1.abs() + c0.abs()) {
        vec![-c0 / c1]
    } else {
        let d = c1 * c1 - 4.0 * c2 * c0;
        if d < 0.0 {
            return None;
        }
        vec![(-c1 - d.sqrt()) / (2.0 * c2), (-c1 + d.sqrt()) / (2.0 * c2)]
    };
    roots
        .into_iter()
        .filter(|r| r.is_finite() && *r > x_min)
        .min_by(f64::total_cmp)
}

/// The standard deviation of the root `x` of the least-squares polynomial through (xs, ys), by
/// the delta method: the coefficients' covariance s^2 (A^T A)^-1 from the residuals (n - degree
/// - 1 degrees of freedom, at least 1), and dx/dc_j = -x^j / p'(x).
fn root_sd(xs: &[f64], ys: &[f64], x: f64, degree: usize) -> Option<f64> {
    let (n, m) = (xs.len(), degree + 1);
    if n <= m {
        return None;
    }
    let [c0, c1, c2] = poly_fit(xs, ys, degree)?;
    let rss: f64 = xs
        .iter()
        .zip(ys)
        .map(|(&xi, &yi)| (yi - c0 - c1 * xi - c2 * xi * xi).powi(2))
        .sum();
    let a = nalgebra::DMatrix::from_fn(n, m, |i, j| xs[i].powi(j as i32));
    let cov = (a.transpose() * &a).try_inverse()? * (rss / (n - m) as f64);
    let g = nalgebra::DVector::from_fn(m, |j, _| x.powi(j as i32)) / -(c1 + 2.0 * c2 * x);
    let var = (g.transpose() * cov * &g)[(0, 0)];
    (var.is_finite() && var >= 0.0).then(|| var.sqrt())
}

/// An extrapolation to zero: the root, its standard deviation, the fit's coefficients and
/// degree.
type Extrapolation = (f64, Option<f64>, [f64; 3], usize);

/// An extrapolation to zero: the least-squares quadratic's smallest root above `x_min`, or, if
/// it has none (noisy points can bend it away from zero), the least-squares line's. The root,
/// its standard deviation, the coefficients and the degree used.
fn extrapolate(xs: &[f64], ys: &[f64], x_min: f64) -> Option<Extrapolation> {
    [2, 1].into_iter().find_map(|degree| {
        let c = poly_fit(xs, ys, degree)?;
        let x = smallest_root(c, x_min)?;
        Some((x, root_sd(xs, ys, x, degree), c, degree))
    })
}

/// One identified mode per eigenvalue label, the nearest to it, in order of frequency: a spurious
/// pole nearest to the same eigenvalue would otherwise pose as a second body-freedom mode.
fn one_per_label<'a, 'r>(
    mut pairs: Vec<(&'a IdMode, &'r general::Root)>,
) -> Vec<(&'a IdMode, &'r general::Root)> {
    let d = |(m, e): &(&IdMode, &general::Root)| {
        (crate::eigen::C64::new(m.sigma, m.frequency) - e.lambda).norm()
    };
    pairs.sort_by(|a, b| a.1.label.cmp(&b.1.label).then(d(a).total_cmp(&d(b))));
    pairs.dedup_by(|b, a| a.1.label == b.1.label);
    pairs.sort_by(|a, b| a.0.frequency.total_cmp(&b.0.frequency));
    pairs
}

/// Runs the programme on `template` at `opts.speeds`.
pub fn run(template: &Template, opts: &Options) -> Result<Programme, Error> {
    opts.check()?;
    let mut campaign = Campaign::new(template, opts)?;
    let mut points = Vec::new();
    for (index, &r) in opts.speeds.iter().enumerate() {
        points.push(campaign.test_point(index, r)?);
    }
    let (mm, rho, v_ref) = (campaign.mm.as_ref(), campaign.rho, campaign.v_ref);
    let eigen = general::stability(mm, rho, 0.02 * v_ref, 3.0 * v_ref, 600)?
        .flutter
        .iter()
        .find(|f| f.onset)
        .map(|f| f.speed / v_ref);
    let [critical, partner] = margin_modes(&points);
    let r_max = fastest(&points).map_or(0.0, |p| p.speed_ratio);
    let p = Predictions::new(&points, &critical, &partner, r_max);
    // The two modes' eigenvalues from the slowest test speed to past the flutter speed.
    let r_min = opts.speeds.iter().copied().fold(f64::INFINITY, f64::min);
    let r_top = eigen.unwrap_or(r_max).max(r_max) * 1.1;
    let mut eigen_curves = Vec::new();
    for pt in general::locus(mm, rho, r_min * v_ref, r_top * v_ref, 120)? {
        for r in pt
            .roots
            .iter()
            .filter(|x| x.lambda.im > 0.0 && (x.label == critical || x.label == partner))
        {
            eigen_curves.push((
                pt.speed / v_ref,
                r.label.clone(),
                r.damping_ratio(),
                r.lambda.im,
            ));
        }
    }
    Ok(Programme {
        scenario: campaign.base.name.clone(),
        turbulence: opts.turbulence,
        duration_s: opts.duration_s,
        points,
        modes: [critical, partner],
        damping_extrapolation: p.damping.map(|d| d.0),
        damping_extrapolation_sd: p.damping.and_then(|d| d.1),
        damping_extrapolation_degree: p.damping.map(|d| d.3),
        flutter_margin: p.margin.map(|m| m.0.sqrt()),
        flutter_margin_sd: p
            .margin
            .and_then(|(q, sd, _, _)| sd.map(|sd_q| sd_q / (2.0 * q.sqrt()))),
        flutter_margin_degree: p.margin.map(|m| m.3),
        eigen,
        eigen_curves,
        margin_points: p.margin_points,
        margin_fit: p.margin_fit,
        excitation: (opts.turbulence.is_none() && campaign.unexcited).then(|| {
            "every observable root's eigenvector at once, the largest coordinate 0.01".into()
        }),
    })
}

/// The test programme as it flies: the scenario, its model and the noise generator shared by
/// every test point.
struct Campaign<'a> {
    template: &'a Template,
    opts: &'a Options,
    base: Scenario,
    mm: std::sync::Arc<crate::model::matrices::MatrixModel>,
    rho: f64,
    v_ref: f64,
    rng: rand_chacha::ChaCha8Rng,
    normal: StandardNormal,
    /// The scenario gives no disturbance (no `[initial]`, no gust): free decays start from
    /// `validate`'s default one.
    unexcited: bool,
}

impl<'a> Campaign<'a> {
    fn new(template: &'a Template, opts: &'a Options) -> Result<Self, Error> {
        let base = template.instantiate(&[]).map_err(Error::Scenario)?;
        let rng = rand_chacha::ChaCha8Rng::seed_from_u64(opts.seed);
        let normal = StandardNormal;
        let (mm, _) = crate::simulate::matrix_model_of(&base);
        let unexcited = base.excites_nothing();
        Ok(Campaign {
            unexcited,
            template,
            opts,
            rho: base.flight.density,
            v_ref: mm.reference_speed().unwrap_or(1.0),
            base,
            mm,
            rng,
            normal,
        })
    }

    /// Test point `index` at V / V_ref = `r`: the run with sensor noise, its modes identified
    /// and paired with the eigenvalues' labels.
    fn test_point(&mut self, index: usize, r: f64) -> Result<TestPoint, Error> {
        let opts = self.opts;
        let mut rec = self.record(index, r)?;
        // Sensor noise, relative to each channel's RMS.
        let p = rec.rows[0].len();
        let rms: Vec<f64> = (0..p)
            .map(|c| {
                (rec.rows.iter().map(|x| x[c] * x[c]).sum::<f64>() / rec.rows.len() as f64).sqrt()
            })
            .collect();
        for row in &mut rec.rows {
            for (c, v) in row.iter_mut().enumerate() {
                *v +=
                    opts.noise * rms[c] * Distribution::<f64>::sample(&self.normal, &mut self.rng);
            }
        }
        let method = if opts.turbulence.is_some() {
            modal::Method::NextEra
        } else {
            modal::Method::Era
        };
        let id = modal::identify(
            &rec,
            &modal::Options {
                method,
                ..modal::Options::default()
            },
        )?;
        let v = r * self.v_ref;
        let roots = general::labelled_roots(self.mm.as_ref(), self.rho, v)?;
        let near = modal::nearest_roots(&id.modes, &roots)
            .into_iter()
            .filter(|(m, e)| (m.frequency - e.lambda.im).abs() <= PAIR_TOLERANCE * e.lambda.im)
            .collect();
        let paired = one_per_label(near);
        let unpaired = id
            .modes
            .iter()
            .filter(|m| !paired.iter().any(|(p, _)| std::ptr::eq(*p, *m)))
            .map(|m| (m.frequency, m.damping_ratio, m.sigma))
            .collect();
        let modes = paired
            .into_iter()
            .map(|(m, e)| (e.label.clone(), m.clone(), e.damping_ratio(), e.lambda.im))
            .collect();
        Ok(TestPoint {
            speed_ratio: r,
            speed: v,
            modes,
            unpaired,
        })
    }

    /// The noiseless run at V / V_ref = `r`: a free decay, or the response to turbulence from
    /// rest (seed + `index`) without the plunge channel (plunge drifts under turbulence).
    fn record(&self, index: usize, r: f64) -> Result<Record, Error> {
        let opts = self.opts;
        let speed = match self.base.flight.speed {
            crate::model::SpeedSpec::Ratio(_) => format!("flight.speed_ratio={r:?}"),
            _ => format!("flight.speed={:?}", r * self.v_ref),
        };
        let sc = self
            .template
            .instantiate(&[speed, format!("simulation.duration={:?}", opts.duration_s)])
            .map_err(Error::Scenario)?;
        let Some(sigma) = opts.turbulence else {
            return free_decay(
                &Scenario {
                    gusts: Vec::new(),
                    ..sc
                },
                self.unexcited,
                false,
            );
        };
        let scale_length = crate::inputs::default_scale_length(sc.units, true);
        let gust = crate::inputs::Gust {
            start: 0.0,
            shape: crate::inputs::GustShape::Dryden {
                sigma,
                scale_length,
                seed: opts.seed.wrapping_add(index as u64),
                duration: None,
            },
        };
        let mut sc = Scenario {
            gusts: vec![gust],
            ..sc
        };
        sc.at_rest();
        free_decay(&sc, false, true)
    }
}

/// The fastest test point.
fn fastest(points: &[TestPoint]) -> Option<&TestPoint> {
    points
        .iter()
        .max_by(|a, b| a.speed_ratio.total_cmp(&b.speed_ratio))
}

/// The two modes of the flutter margin. The critical mode: least damped at the fastest point.
/// Its partner: the other mode identified at the most points (a heavily damped mode can go
/// unseen at some, above all under turbulence), ties to the least damped at the fastest point.
fn margin_modes(points: &[TestPoint]) -> [String; 2] {
    let last = fastest(points);
    let critical = last
        .and_then(|p| {
            p.modes
                .iter()
                .max_by(|a, b| a.1.sigma.total_cmp(&b.1.sigma))
                .map(|m| m.0.clone())
        })
        .unwrap_or_default();
    let seen = |l: &str| {
        points
            .iter()
            .filter(|p| p.modes.iter().any(|m| m.0 == l))
            .count()
    };
    let at_last = |l: &str| {
        last.and_then(|p| p.modes.iter().find(|m| m.0 == l))
            .map_or(f64::NEG_INFINITY, |m| m.1.sigma)
    };
    let mut labels: Vec<String> = points
        .iter()
        .flat_map(|p| p.modes.iter().map(|m| m.0.clone()))
        .filter(|l| *l != critical)
        .collect();
    labels.sort();
    labels.dedup();
    let partner = labels
        .into_iter()
        .max_by(|a, b| {
            seen(a)
                .cmp(&seen(b))
                .then(at_last(a).total_cmp(&at_last(b)))
        })
        .unwrap_or_default();
    [critical, partner]
}

/// The flutter speed predicted from the test points alone.
struct Predictions {
    /// The critical mode's decay rate extrapolated to zero over V / V_ref.
    damping: Option<Extrapolation>,
    /// The flutter margin extrapolated to zero over q = (V / V_ref)^2.
    margin: Option<Extrapolation>,
    /// The margin's quadratic fit in q (even when it has no root).
    margin_fit: Option<[f64; 3]>,
    /// (V / V_ref, F) at each point where both modes were identified.
    margin_points: Vec<(f64, f64)>,
}

impl Predictions {
    fn new(points: &[TestPoint], critical: &str, partner: &str, r_max: f64) -> Self {
        let find = |p: &TestPoint, l: &str| {
            p.modes
                .iter()
                .find(|m| m.0 == l)
                .map(|m| (m.1.sigma, m.1.frequency))
        };
        let (xs, ys): (Vec<f64>, Vec<f64>) = points
            .iter()
            .filter_map(|p| find(p, critical).map(|(b, _)| (p.speed_ratio, b)))
            .unzip();
        let (qs, fs): (Vec<f64>, Vec<f64>) = points
            .iter()
            .filter_map(|p| {
                Some((
                    p.speed_ratio * p.speed_ratio,
                    flutter_margin(find(p, critical)?, find(p, partner)?),
                ))
            })
            .unzip();
        let margin = extrapolate(&qs, &fs, r_max * r_max);
        Predictions {
            damping: extrapolate(&xs, &ys, r_max),
            margin,
            margin_fit: margin.map(|m| m.2).or_else(|| poly_fit(&qs, &fs, 2)),
            margin_points: qs.iter().zip(&fs).map(|(q, f)| (q.sqrt(), *f)).collect(),
        }
    }
}

/// The run's response channels as a record (every channel but the gust and multiples of an
/// earlier one; `modal::identify` scales each to unit RMS). `excite`: start from `validate`'s default disturbance, every
/// observable root's eigenvector at once (the scenario gives none). `turbulence`: without the
/// channels that read only rigid-body displacements (they wander as a random walk under
/// turbulence, with no mode of their own) and those that carry the gust itself (a direct
/// feedthrough: NExT takes the correlations of the response for free decays).
fn free_decay(sc: &Scenario, excite: bool, turbulence: bool) -> Result<Record, Error> {
    let dt = 1.0 / sc.simulation.output_rate_hz;
    /// The rows of the run, the channels at `select`.
    struct Keep(Vec<Vec<f64>>, Vec<usize>);
    impl crate::observe::Observer for Keep {
        fn chunk(&mut self, _t: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
            let rows = values.chunks_exact(channels.max(1));
            self.0
                .extend(rows.map(|r| self.1.iter().map(|&i| r[i]).collect::<Vec<f64>>()));
            Ok(())
        }
    }
    let mut p = crate::simulate::prepare(sc)?;
    if excite {
        p.x0 = super::validate::default_excitation(&p)?;
    }
    let mut select: Vec<usize> = Vec::new();
    for i in 0..p.channels.len() - 1 {
        let skip = turbulence && (p.reads_only_rigid_displacement(i) || p.channels[i].feeds_gust());
        // A multiple of a channel already kept measures nothing new (the paper aircraft's
        // mode-displacement root loads are its tip deflection scaled).
        if !skip
            && !select
                .iter()
                .any(|&j| p.channels[i].parallel_to(&p.channels[j]))
        {
            select.push(i);
        }
    }
    let names = select.iter().map(|&i| p.channels[i].name.clone()).collect();
    let mut k = Keep(Vec::new(), select);
    crate::simulate::run_prepared(sc, &p, &mut [&mut k], &mut |_| {})?;
    Ok(Record {
        names,
        dt,
        t0: 0.0,
        rows: k.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two identified modes nearest to the same eigenvalue (a spurious NExT pole at 21 rad/s
    /// beside the body-freedom mode at 8.1): only the nearer is kept for that label.
    #[test]
    fn regress_one_identified_mode_per_label() {
        let mode = |w: f64, z: f64| IdMode {
            sigma: -z * w,
            frequency: w,
            frequency_hz: 0.0,
            damping_ratio: z,
            stable_orders: 5,
            frequency_spread: 0.0,
            damping_spread: 0.0,
            amplitude: 1.0,
            shape: vec![],
            segments: None,
            floor: None,
        };
        let root = |label: &str, w: f64, z: f64| general::Root {
            lambda: crate::eigen::C64::new(-z * w, w),
            kind: general::RootKind::Mode,
            label: label.into(),
            shape: vec![],
        };
        let (bff, spurious, bending) = (mode(8.1, 0.19), mode(21.0, 0.04), mode(59.4, 0.136));
        let roots = [root("pitch", 8.095, 0.195), root("bending", 59.29, 0.1357)];
        let modes = [spurious, bff, bending];
        let kept = one_per_label(modal::nearest_roots(&modes, &roots));
        let got: Vec<(&str, f64)> = kept
            .iter()
            .map(|(m, e)| (e.label.as_str(), m.frequency))
            .collect();
        assert_eq!(got, vec![("pitch", 8.1), ("bending", 59.4)]);
    }

    #[test]
    fn options_out_of_range_name_their_parameter() {
        let good = Options {
            speeds: vec![0.5, 0.7, 0.9],
            ..Options::default()
        };
        assert!(good.check().is_ok());
        let named = |o: Options| match o.check() {
            Err(Error::InvalidParameter { parameter, .. }) => parameter,
            other => panic!("{other:?}"),
        };
        let with = |f: fn(&mut Options)| {
            let mut o = good.clone();
            f(&mut o);
            named(o)
        };
        assert_eq!(with(|o| o.speeds.truncate(2)), "speeds");
        assert_eq!(with(|o| o.speeds[1] = 0.005), "speeds");
        assert_eq!(with(|o| o.speeds[2] = f64::NAN), "speeds");
        assert_eq!(with(|o| o.duration_s = 0.2), "duration_s");
        assert_eq!(with(|o| o.turbulence = Some(0.0)), "turbulence");
        assert_eq!(with(|o| o.noise = 1.5), "noise");
    }
}
