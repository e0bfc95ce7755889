//! Continuous turbulence of a scenario: the spectrum, sigma_w and L (given, else its turbulence
//! gust's, else the defaults), the design intensity U_sigma, the frequency-domain loads
//! ([`crate::analysis::turbulence`]) and, when asked, the same turbulence flown as a Monte Carlo
//! set ([`super::monte_carlo`]) with the shaping filter's PSD beside it.

use crate::analysis::turbulence::{self, DesignIntensity, Spectrum, TurbulenceResult};
use crate::cancel::Cancel;
use crate::error::{Error, check_range};
use crate::scenario::Scenario;
use crate::shard::Shard;

use super::monte_carlo::{self, McResult};

/// What is analysed and, with `monte_carlo`, flown. `Default` is the command line's.
#[derive(Debug, Clone, PartialEq)]
pub struct TurbulenceOptions {
    /// None: the scenario's turbulence gust's spectrum, else von Karman. Default None.
    pub spectrum: Option<Spectrum>,
    /// sigma_w [ft/s | m/s], 1e-9 ..= 1e4; None: the scenario's turbulence gust's, else 1.
    pub sigma: Option<f64>,
    /// Scale length L [ft | m], 1e-3 ..= 1e6; None: the scenario's turbulence gust's when the
    /// spectrum is its, else 1750 ft (533.4 m) for Dryden, 2500 ft (762 m) for von Karman.
    pub scale: Option<f64>,
    /// Flight profile alleviation factor F_g of the design intensity, 1e-6 ..= 1; default 1.
    pub fg: f64,
    /// The design intensity U_sigma [ft/s | m/s TAS], 1e-9 ..= 1e4; None: CS-25.341(b)(3)'s at
    /// the scenario's altitude times `fg`.
    pub u_sigma: Option<f64>,
    /// Log-spaced frequencies from 1e-3 rad/s to 100x the largest root, 100 ..= 1e6; default
    /// 2000.
    pub frequencies: usize,
    /// Also fly this many seeds (2 ..= 1e6) in the time domain; default None.
    pub monte_carlo: Option<usize>,
    /// First seed of the Monte Carlo runs (seed, seed + 1, ...); default 0.
    pub seed: u64,
    /// Averaging time per Monte Carlo run [s], 1e-3 ..= 1e6; default 60.
    pub duration_s: f64,
    /// Transient discarded per Monte Carlo run [s], 0 ..= 1e6; default 10.
    pub settle_s: f64,
    /// The slice of the Monte Carlo runs flown; default the whole set.
    pub shard: Shard,
}

impl Default for TurbulenceOptions {
    fn default() -> Self {
        TurbulenceOptions {
            spectrum: None,
            sigma: None,
            scale: None,
            fg: 1.0,
            u_sigma: None,
            frequencies: 2000,
            monte_carlo: None,
            seed: 0,
            duration_s: 60.0,
            settle_s: 10.0,
            shard: Shard::WHOLE,
        }
    }
}

/// The turbulence analysed: its spectrum, sigma_w [ft/s | m/s], L [ft | m] and where they come
/// from (the scenario's gust, the parameters given, the defaults).
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    pub spectrum: Spectrum,
    pub sigma: f64,
    pub scale: f64,
    pub source: String,
}

impl TurbulenceOptions {
    /// Refuses, before any work, options outside their ranges (see the fields), each error
    /// naming its field; the values taken from a scenario are checked by [`Self::resolve`].
    pub fn check(&self) -> Result<(), Error> {
        if !(100..=1_000_000).contains(&self.frequencies) {
            return Err(Error::InvalidParameter {
                parameter: "frequencies",
                expected: "100 ..= 1000000".into(),
                found: self.frequencies.to_string(),
            });
        }
        self.sigma
            .map_or(Ok(()), |s| check_range("sigma", s, 1e-9, 1e4))?;
        self.scale
            .map_or(Ok(()), |l| check_range("scale", l, 1e-3, 1e6))?;
        check_range("fg", self.fg, 1e-6, 1.0)?;
        self.u_sigma
            .map_or(Ok(()), |u| check_range("u_sigma", u, 1e-9, 1e4))?;
        if let Some(runs) = self.monte_carlo.filter(|r| !(2..=1_000_000).contains(r)) {
            return Err(Error::InvalidParameter {
                parameter: "monte_carlo",
                expected: "2 ..= 1000000 runs".into(),
                found: runs.to_string(),
            });
        }
        if self.monte_carlo.is_some() {
            check_range("duration_s", self.duration_s, 1e-3, 1e6)?;
            check_range("settle_s", self.settle_s, 0.0, 1e6)?;
        }
        Ok(())
    }

    /// The turbulence of `sc` these options ask for: each of spectrum, sigma_w and L given,
    /// else the scenario's first turbulence gust's (L only when the spectrum is the gust's),
    /// else the default; its `source` names the parameters given as `name` spells them.
    pub fn resolve(
        &self,
        sc: &Scenario,
        name: &dyn Fn(&str) -> String,
    ) -> Result<Turbulence, Error> {
        let own = own_turbulence(sc);
        let spectrum = self
            .spectrum
            .or(own.map(|o| o.1))
            .unwrap_or(Spectrum::VonKarman);
        let sigma = self.sigma.or(own.map(|o| o.2)).unwrap_or(1.0);
        check_range("sigma", sigma, 1e-9, 1e4)?;
        let own_scale = own.filter(|o| o.1 == spectrum).map(|o| o.3);
        let scale = self.scale.or(own_scale).unwrap_or_else(|| {
            crate::inputs::default_scale_length(sc.units, spectrum == Spectrum::Dryden)
        });
        check_range("scale", scale, 1e-3, 1e6)?;
        let given: Vec<String> = [
            (self.spectrum.is_some(), "spectrum"),
            (self.sigma.is_some(), "sigma"),
            (self.scale.is_some(), "scale"),
        ]
        .iter()
        .filter(|g| g.0)
        .map(|g| name(g.1))
        .collect();
        let source = match (own, given.is_empty()) {
            (Some((i, ..)), true) => format!("the scenario's gust[{i}]"),
            (Some((i, ..)), false) => format!("the scenario's gust[{i}] with {}", given.join(", ")),
            (None, true) => "default: the scenario has no turbulence gust".to_string(),
            (None, false) => given.join(", "),
        };
        Ok(Turbulence {
            spectrum,
            sigma,
            scale,
            source,
        })
    }

    /// U_sigma of the design loads: `u_sigma` (its source `name("u_sigma")`), else
    /// CS-25.341(b)(3)'s at the scenario's altitude times `fg`.
    pub fn design(&self, sc: &Scenario, name: &dyn Fn(&str) -> String) -> DesignIntensity {
        match self.u_sigma {
            Some(u) => DesignIntensity {
                u_sigma: u,
                source: name("u_sigma"),
            },
            None => DesignIntensity::cs25(sc.flight.altitude, self.fg, sc.units),
        }
    }
}

/// The scenario's first turbulence gust: its index, spectrum, sigma_w and L.
fn own_turbulence(sc: &Scenario) -> Option<(usize, Spectrum, f64, f64)> {
    use crate::inputs::GustShape;
    sc.gusts
        .iter()
        .enumerate()
        .find_map(|(i, g)| match g.shape {
            GustShape::Dryden {
                sigma,
                scale_length,
                ..
            } => Some((i, Spectrum::Dryden, sigma, scale_length)),
            GustShape::VonKarman {
                sigma,
                scale_length,
                ..
            } => Some((i, Spectrum::VonKarman, sigma, scale_length)),
            _ => None,
        })
}

/// The Monte Carlo part of [`TurbulenceLoads`]: the shaping filter's PSD results (what the
/// runs converge to), the runs' statistics and the options they were flown with.
#[derive(Debug, Clone)]
pub struct MonteCarloLoads {
    pub filter: TurbulenceResult,
    pub runs: McResult,
    pub options: monte_carlo::Options,
}

/// The frequency-domain loads (with the design intensity and the source of the turbulence)
/// and, when asked, the Monte Carlo set.
#[derive(Debug, Clone)]
pub struct TurbulenceLoads {
    pub psd: TurbulenceResult,
    pub monte_carlo: Option<MonteCarloLoads>,
}

/// The turbulence loads of `sc` at its flight condition ([`TurbulenceOptions::check`]ed; an
/// aircraft unstable there is refused). `name` spells the parameters in `source` texts (a front
/// end's own names); `tick` is called per finished Monte Carlo run; a raised `cancel` stops the
/// runs with [`Error::Cancelled`].
pub fn run(
    sc: &Scenario,
    opts: &TurbulenceOptions,
    name: &dyn Fn(&str) -> String,
    tick: &(dyn Fn() + Sync),
    cancel: &Cancel,
) -> Result<TurbulenceLoads, Error> {
    opts.check()?;
    let t = opts.resolve(sc, name)?;
    let (mm, v) = crate::simulate::matrix_model_of(sc);
    let mm = mm.as_ref();
    let what = if opts.monte_carlo.is_some() {
        "continuous turbulence (Monte Carlo statistics)"
    } else {
        "continuous turbulence (PSD loads)"
    };
    crate::simulate::require_stable(sc, mm, v, what)?;
    let (rho, n) = (sc.flight.density, opts.frequencies);
    let psd = turbulence::analyze(mm, rho, v, t.spectrum, t.sigma, t.scale, n)?
        .with_design(opts.design(sc, name))
        .with_source(t.source);
    let Some(runs) = opts.monte_carlo else {
        return Ok(TurbulenceLoads {
            psd,
            monte_carlo: None,
        });
    };
    let options = monte_carlo::Options {
        filter: t.spectrum.filter(),
        sigma: t.sigma,
        scale_length: t.scale,
        runs,
        seed: opts.seed,
        duration_s: opts.duration_s,
        settle_s: opts.settle_s,
        shard: opts.shard,
    };
    let mc = monte_carlo::run(sc, mm, v, &options, tick, cancel)?;
    let filter = turbulence::analyze_filter(mm, rho, v, t.spectrum, t.sigma, t.scale, n)?;
    Ok(TurbulenceLoads {
        psd,
        monte_carlo: Some(MonteCarloLoads {
            filter,
            runs: mc,
            options,
        }),
    })
}

/// The PSD loads with the scenario's control loop closed and open (as `--open-loop` flies it),
/// on one frequency grid (up to 100 times the larger of the two loops' largest roots), and per
/// output both loops have its A-bar in each.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Alleviation {
    pub closed: TurbulenceResult,
    pub open: TurbulenceResult,
    pub outputs: Vec<RmsReduction>,
}

/// One output's RMS per unit RMS gust with the loop closed and open.
#[derive(Debug, Clone, serde::Serialize, PartialEq)]
pub struct RmsReduction {
    pub name: String,
    pub unit: String,
    /// A-bar = sigma_y / sigma_w with the loop closed and open [output unit per (ft/s | m/s)];
    /// None for an output that drifts.
    pub closed_a_bar: Option<f64>,
    pub open_a_bar: Option<f64>,
    /// 100 (1 - closed / open) [%]: the RMS (and design-load) reduction; negative where the
    /// loop raises it.
    pub reduction_percent: Option<f64>,
    /// N0 with the loop closed and open [Hz].
    pub closed_n0: Option<f64>,
    pub open_n0: Option<f64>,
}

/// [`run`]'s PSD loads with the scenario's loop closed and open ([`Alleviation`]); Monte Carlo
/// runs are not part of it (`opts.monte_carlo` must be None). A scenario without a closed loop
/// is an error naming `scenario`; both loops must be stable at the flight condition.
pub fn alleviation(
    sc: &Scenario,
    opts: &TurbulenceOptions,
    name: &dyn Fn(&str) -> String,
) -> Result<Alleviation, Error> {
    if opts.monte_carlo.is_some() {
        return Err(Error::InvalidParameter {
            parameter: "monte_carlo",
            expected: "none: the alleviation compares the PSD loads".into(),
            found: format!("{:?}", opts.monte_carlo),
        });
    }
    let open_sc = super::open_loop_of(sc)?;
    opts.check()?;
    let t = opts.resolve(sc, name)?;
    let rho = sc.flight.density;
    let (closed_m, v) = crate::simulate::matrix_model_of(sc);
    let (open_m, _) = crate::simulate::matrix_model_of(&open_sc);
    crate::simulate::require_stable(sc, &closed_m, v, "continuous turbulence (PSD loads)")?;
    crate::simulate::require_stable(
        &open_sc,
        &open_m,
        v,
        "the alleviation, measured against the PSD loads of the open loop,",
    )?;
    let top = turbulence::frequency_top(closed_m.as_ref(), rho, v)?.max(turbulence::frequency_top(
        open_m.as_ref(),
        rho,
        v,
    )?);
    let n = opts.frequencies;
    let at = |m: &crate::model::matrices::MatrixModel| -> Result<TurbulenceResult, Error> {
        Ok(
            turbulence::analyze_to(m, rho, v, t.spectrum, t.sigma, t.scale, n, Some(top))?
                .with_design(opts.design(sc, name))
                .with_source(t.source.clone()),
        )
    };
    let closed = at(&closed_m)?;
    let open = at(&open_m)?;
    let outputs = open
        .outputs
        .iter()
        .filter_map(|o| {
            let c = closed.outputs.iter().find(|c| c.name == o.name)?;
            Some(RmsReduction {
                name: o.name.clone(),
                unit: o.unit.clone(),
                closed_a_bar: c.a_bar,
                open_a_bar: o.a_bar,
                reduction_percent: match (c.a_bar, o.a_bar) {
                    (Some(c), Some(o)) if o > 0.0 => Some(100.0 * (1.0 - c / o)),
                    _ => None,
                },
                closed_n0: c.n0,
                open_n0: o.n0,
            })
        })
        .collect();
    Ok(Alleviation {
        closed,
        open,
        outputs,
    })
}
