//! Continuous turbulence in the frequency domain: the exact transfer function from w_g to every
//! output, the output PSDs, A-bar and N0.
//!
//! H_y(i w) = c_y (i w I - A)^-1 g + d_y from the assembled state space (lag and gust states
//! included). One-sided gust PSDs in time frequency w [rad/s], T = L / V, integrating to sigma^2:
//! Dryden     Phi(w) = sigma^2 T/pi (1 + 3 (T w)^2) / (1 + (T w)^2)^2;
//! von Karman Phi(w) = sigma^2 T/pi (1 + 8/3 (1.339 T w)^2) / (1 + (1.339 T w)^2)^(11/6).
//! A-bar = sigma_y / sigma_w = sqrt(int |H|^2 Phi dw) / sigma; N0 = (1/2pi) sqrt(int w^2 |H|^2
//! Phi dw / int |H|^2 Phi dw) [Hz] (Rice's rate of up-crossings of zero).

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use crate::error::NumericError;
use crate::model::assembly::LinearSystem;
use crate::model::{Aeroelastic, FlightPoint};

type C64 = Complex<f64>;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Spectrum {
    Dryden,
    VonKarman,
}

impl Spectrum {
    /// The name in text: `Dryden`, `von Karman`.
    pub fn name(self) -> &'static str {
        match self {
            Spectrum::Dryden => "Dryden",
            Spectrum::VonKarman => "von Karman",
        }
    }

    /// One-sided Phi(w) [(velocity)^2 s/rad] for intensity `sigma` and T = L / V [s].
    pub fn psd(self, sigma: f64, t: f64, w: f64) -> f64 {
        let x = t * w;
        match self {
            Spectrum::Dryden => {
                sigma * sigma * t / std::f64::consts::PI * (1.0 + 3.0 * x * x)
                    / (1.0 + x * x).powi(2)
            }
            Spectrum::VonKarman => {
                let y = 1.339 * x;
                sigma * sigma * t / std::f64::consts::PI * (1.0 + 8.0 / 3.0 * y * y)
                    / (1.0 + y * y).powf(11.0 / 6.0)
            }
        }
    }
}

/// One output's statistics per unit RMS gust.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct OutputStats {
    pub name: String,
    pub unit: String,
    /// sigma_y / sigma_w [output unit per (ft/s | m/s)]; None for an output that drifts (a
    /// rigid-body displacement: |H|^2 ~ 1/w^2 at low frequency, a random walk without RMS).
    pub a_bar: Option<f64>,
    /// [Hz]
    pub n0: Option<f64>,
    /// sigma_y at the given sigma_w [output unit]
    pub rms: Option<f64>,
    /// The design load increment U_sigma A-bar [output unit] (CS-25.341(b)(1): P = P_1g +- it),
    /// once [`TurbulenceResult::with_design`] set U_sigma.
    pub design_load: Option<f64>,
}

/// The limit turbulence intensity the design loads use.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct DesignIntensity {
    /// U_sigma, true airspeed [ft/s | m/s]
    pub u_sigma: f64,
    /// Where it came from, e.g. "CS-25.341(b)(3) at 0 ft, Fg = 1".
    pub source: String,
}

impl DesignIntensity {
    /// CS-25.341(b)(3)'s U_sigma at V_C at `altitude` [ft | m] times the flight profile
    /// alleviation factor `fg` (0 < fg <= 1), in `units`.
    pub fn cs25(altitude: f64, fg: f64, units: crate::units::Units) -> Self {
        DesignIntensity {
            u_sigma: crate::atmosphere::cs25_turbulence_intensity(altitude, fg, units),
            source: format!(
                "CS-25.341(b)(3) at V_C, altitude {altitude} {}, Fg = {fg}",
                units.length()
            ),
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct TurbulenceResult {
    pub spectrum: Spectrum,
    /// sigma_w [ft/s | m/s]
    pub sigma: f64,
    /// L [ft | m]
    pub scale_length: f64,
    pub speed: f64,
    pub outputs: Vec<OutputStats>,
    /// w [rad/s]
    pub frequencies: Vec<f64>,
    /// Phi_w(w)
    pub gust_psd: Vec<f64>,
    /// Phi_y(w) per output
    pub output_psd: Vec<Vec<f64>>,
    /// U_sigma of the design loads, if set.
    pub design: Option<DesignIntensity>,
    /// Where the spectrum, sigma_w and L come from (e.g. the scenario's turbulence), if said.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The assembled system x' = A x + g w_g, y = c x + d w_g these come from (for checks
    /// elsewhere, e.g. bench/turbulence_scipy.py).
    pub state_space: StateSpaceRows,
}

#[derive(Debug, Clone, Serialize)]
pub struct StateSpaceRows {
    /// A row by row
    pub a: Vec<Vec<f64>>,
    pub g: Vec<f64>,
    /// (name, c, d) per output
    pub outputs: Vec<(String, Vec<f64>, f64)>,
}

impl TurbulenceResult {
    /// Sets U_sigma and every output's design load increment U_sigma A-bar (none for a drifting
    /// output).
    /// The result with where its turbulence comes from ([`Self::source`]).
    pub fn with_source(mut self, source: String) -> Self {
        self.source = Some(source);
        self
    }

    pub fn with_design(mut self, design: DesignIntensity) -> Self {
        for o in &mut self.outputs {
            o.design_load = o.a_bar.map(|a| a * design.u_sigma);
        }
        self.design = Some(design);
        self
    }
}

impl Spectrum {
    /// The time-domain shaping filter of this spectrum (`inputs::Filter`).
    pub fn filter(self) -> crate::inputs::Filter {
        match self {
            Spectrum::Dryden => crate::inputs::Filter::Dryden,
            Spectrum::VonKarman => crate::inputs::Filter::VonKarman,
        }
    }
}

/// The analysis at speed `v` over `n` log-spaced frequencies from 1e-3 to 100x the largest root.
pub fn analyze(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    spectrum: Spectrum,
    sigma: f64,
    scale_length: f64,
    n: usize,
) -> Result<TurbulenceResult, NumericError> {
    analyze_to(model, rho, v, spectrum, sigma, scale_length, n, None)
}

/// [`analyze`] on the frequencies from 1e-3 rad/s to `w_max` [rad/s] (None: 100 times the
/// largest root, [`frequency_top`]): two models compared on one grid (a loop closed and open)
/// differ by their responses only, not by the quadrature.
#[allow(clippy::too_many_arguments)]
pub fn analyze_to(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    spectrum: Spectrum,
    sigma: f64,
    scale_length: f64,
    n: usize,
    w_max: Option<f64>,
) -> Result<TurbulenceResult, NumericError> {
    analyze_with(
        model,
        rho,
        v,
        spectrum,
        sigma,
        scale_length,
        n,
        w_max,
        &|t, w| spectrum.psd(sigma, t, w),
    )
}

/// The top of [`analyze`]'s frequency grid for `model` at V = `v`, rho: 100 times its largest
/// root |s| (at least 100 rad/s) [rad/s].
pub fn frequency_top(model: &dyn Aeroelastic, rho: f64, v: f64) -> Result<f64, NumericError> {
    let flight = FlightPoint {
        speed: v,
        density: rho,
    };
    top_of(&LinearSystem::assemble(&model.second_order(&flight))?)
}

/// 100 times the largest root |s| of `sys` (at least 100 rad/s) [rad/s].
fn top_of(sys: &LinearSystem) -> Result<f64, NumericError> {
    Ok(100.0
        * crate::analysis::general::eigenvalues(sys)?
            .iter()
            .map(|e| e.norm())
            .fold(1.0, f64::max))
}

/// [`analyze`] with the PSD of the time-domain shaping filter (for von Karman its rational
/// approximation): the RMS a Monte Carlo estimate converges to.
pub fn analyze_filter(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    spectrum: Spectrum,
    sigma: f64,
    scale_length: f64,
    n: usize,
) -> Result<TurbulenceResult, NumericError> {
    analyze_with(
        model,
        rho,
        v,
        spectrum,
        sigma,
        scale_length,
        n,
        None,
        &|t, w| spectrum.filter().psd(sigma, t, w),
    )
}

#[allow(clippy::too_many_arguments)]
fn analyze_with(
    model: &dyn Aeroelastic,
    rho: f64,
    v: f64,
    spectrum: Spectrum,
    sigma: f64,
    scale_length: f64,
    n: usize,
    w_max: Option<f64>,
    psd: &dyn Fn(f64, f64) -> f64,
) -> Result<TurbulenceResult, NumericError> {
    let flight = FlightPoint {
        speed: v,
        density: rho,
    };
    let so = model.second_order(&flight);
    let sys = LinearSystem::assemble(&so)?;
    let w_max = match w_max {
        Some(w) => w,
        None => top_of(&sys)?,
    };
    let (lo, hi) = (1e-3f64.ln(), w_max.ln());
    let freqs: Vec<f64> = (0..n)
        .map(|i| (lo + (hi - lo) * i as f64 / (n - 1) as f64).exp())
        .collect();
    let rows: Vec<(DVector<f64>, f64)> = model
        .output_rows(&flight)
        .iter()
        .map(|o| sys.output_row(o))
        .collect();
    let t = scale_length / v;
    let (output_psd, gust_psd) = response_psds(&sys, &rows, &freqs, v, &|w| psd(t, w))?;
    let outputs = model
        .outputs()
        .iter()
        .zip(&output_psd)
        .map(|(o, p)| output_stats(o, &freqs, p, sigma))
        .collect();
    let state_space = StateSpaceRows {
        a: (0..sys.states())
            .map(|i| sys.a.row(i).iter().copied().collect())
            .collect(),
        g: sys.g.iter().copied().collect(),
        outputs: model
            .outputs()
            .iter()
            .zip(&rows)
            .map(|(o, (c, d))| (o.name.clone(), c.iter().copied().collect(), *d))
            .collect(),
    };
    Ok(TurbulenceResult {
        spectrum,
        sigma,
        scale_length,
        speed: v,
        outputs,
        frequencies: freqs,
        gust_psd,
        output_psd,
        design: None,
        source: None,
        state_space,
    })
}

/// Each output's PSD |H_y(i w)|^2 Phi(w) (output rows `rows` = (c_y, d_y)) and the gust PSD
/// Phi(w) = `psd(w)` at every frequency, at speed `v` (for messages).
fn response_psds(
    sys: &LinearSystem,
    rows: &[(DVector<f64>, f64)],
    freqs: &[f64],
    v: f64,
    psd: &dyn Fn(f64) -> f64,
) -> Result<(Vec<Vec<f64>>, Vec<f64>), NumericError> {
    let (ns, n) = (sys.states(), freqs.len());
    let a = sys.a.map(|x| C64::new(x, 0.0));
    let g = sys.g.map(|x| C64::new(x, 0.0));
    let mut output_psd = vec![Vec::with_capacity(n); rows.len()];
    let mut gust_psd = Vec::with_capacity(n);
    for &w in freqs {
        let m = DMatrix::from_diagonal_element(ns, ns, C64::new(0.0, w)) - &a;
        let x = m.lu().solve(&g).ok_or_else(|| NumericError::Eigen {
            speed: v,
            detail: format!("i w I - A singular at w = {w}"),
        })?;
        let phi = psd(w);
        gust_psd.push(phi);
        for (k, (c, d)) in rows.iter().enumerate() {
            let h: C64 = c.iter().zip(x.iter()).map(|(ci, xi)| xi * *ci).sum::<C64>() + d;
            output_psd[k].push(h.norm_sqr() * phi);
        }
    }
    Ok((output_psd, gust_psd))
}

/// An output's RMS, A-bar and N0 from its PSD `p` over `freqs` (trapezoidal), none for an
/// output that drifts.
fn output_stats(o: &crate::model::OutputDef, freqs: &[f64], p: &[f64], sigma: f64) -> OutputStats {
    let n = freqs.len();
    let trap = |y: &dyn Fn(usize) -> f64| {
        (1..n)
            .map(|i| 0.5 * (y(i) + y(i - 1)) * (freqs[i] - freqs[i - 1]))
            .sum::<f64>()
    };
    let m0 = trap(&|i| p[i]);
    let m2 = trap(&|i| freqs[i] * freqs[i] * p[i]);
    // Drift: the PSD still rises as 1/w^2 a decade above the lowest frequency.
    let k = freqs
        .iter()
        .position(|&w| w >= 10.0 * freqs[0])
        .unwrap_or(n - 1);
    let drift = p[k] > 0.0 && p[0] / p[k] > 30.0;
    let rms = (!drift).then(|| m0.sqrt());
    OutputStats {
        name: o.name.clone(),
        unit: o.unit.clone(),
        a_bar: rms.map(|r| r / sigma),
        n0: rms.map(|_| {
            if m0 > 0.0 {
                (m2 / m0).sqrt() / (2.0 * std::f64::consts::PI)
            } else {
                0.0
            }
        }),
        rms,
        design_load: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both spectra integrate to sigma^2.
    #[test]
    fn val_spectra_integrate_to_sigma_squared() {
        for s in [Spectrum::Dryden, Spectrum::VonKarman] {
            let (sigma, t) = (3.0, 1.2);
            let n = 200_000;
            let (lo, hi) = (1e-6f64.ln(), 1e6f64.ln());
            let w: Vec<f64> = (0..n)
                .map(|i| (lo + (hi - lo) * i as f64 / (n - 1) as f64).exp())
                .collect();
            let int: f64 = (1..n)
                .map(|i| {
                    0.5 * (s.psd(sigma, t, w[i]) + s.psd(sigma, t, w[i - 1])) * (w[i] - w[i - 1])
                })
                .sum();
            // von Karman's tail ~ w^(-5/3) leaves ~1e-4 beyond 1e6.
            assert!((int / (sigma * sigma) - 1.0).abs() < 2e-3, "{s:?}: {int}");
        }
    }
}
