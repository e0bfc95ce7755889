//! The tuned discrete gust (CS-25.341(a)): 1-cosine gusts of U_ds(H) over the gradient range,
//! each output's worst peak and the gradient that gives it.
//!
//! U_ds = U_ref F_g (H / 350 ft)^(1/6) ([`crate::atmosphere::cs25_design_gust`]). The aircraft
//! starts at rest in the air (zero state): the response is linear in U, so a down gust gives the
//! negated response and the worst |peak| of up and down gusts is the same; up gusts are flown.

use rayon::prelude::*;
use serde::Serialize;

use crate::cancel::Cancel;
use crate::error::Error;
use crate::inputs::{Gust, GustShape};
use crate::scenario::Scenario;
use crate::units::{FT, Units};

/// One gradient's run: U_ds and every channel's largest |value|.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct GradientRun {
    /// H [ft | m]
    pub gradient: f64,
    /// U_ds, true airspeed [ft/s | m/s]
    pub amplitude: f64,
    /// (channel, unit, max |y|, t [s]) per channel.
    pub peaks: Vec<(String, String, f64, f64)>,
}

/// Each channel's worst peak over the gradients (refined between grid points).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Worst {
    pub channel: String,
    pub unit: String,
    pub peak: f64,
    /// The gradient H giving it [ft | m].
    pub gradient: f64,
    /// At an end of the searched range (the design value may lie beyond it).
    pub at_range_end: bool,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TunedGust {
    pub scenario: String,
    pub fg: f64,
    pub runs: Vec<GradientRun>,
    pub worst: Vec<Worst>,
}

/// CS-25.341(a)(3)'s range of gust gradients H [ft]: 30 ..= 350 ft.
pub const CS25_GRADIENTS_FT: (f64, f64) = (30.0, 350.0);

/// The tuned gust search: the gradients flown (by default CS-25's range), the alleviation
/// factor and the gust start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TunedGustOptions {
    /// Shortest gradient H [ft | m], 0 < from < to; None: CS-25's 30 ft (9.144 m).
    /// Default None.
    pub from: Option<f64>,
    /// Longest gradient H [ft | m], at most [`Self::max_gradient`]; None: CS-25's 350 ft
    /// (106.68 m). Default None.
    pub to: Option<f64>,
    /// Gradients from `from` to `to`, both included, >= 2; default 33.
    pub steps: usize,
    /// Flight profile alleviation factor F_g, 0 < fg <= 1; default 1.
    pub fg: f64,
    /// Gust start [s], 0 ..= the scenario's duration; default 0.1.
    pub start_s: f64,
}

impl Default for TunedGustOptions {
    fn default() -> Self {
        TunedGustOptions {
            from: None,
            to: None,
            steps: 33,
            fg: 1.0,
            start_s: 0.1,
        }
    }
}

impl TunedGustOptions {
    /// CS-25's gradient range in `units` [ft | m].
    pub fn cs25_range(units: Units) -> (f64, f64) {
        let (lo, hi) = CS25_GRADIENTS_FT;
        match units {
            Units::Us => (lo, hi),
            Units::Si => (lo * FT, hi * FT),
        }
    }

    /// The longest gradient searched [ft | m]: ten times CS-25's longest (the U_ds formula
    /// extends past the CS range, a search needs no more).
    pub fn max_gradient(units: Units) -> f64 {
        10.0 * Self::cs25_range(units).1
    }

    /// `from` and `to` [ft | m], CS-25's where not given.
    pub fn range(&self, units: Units) -> (f64, f64) {
        let (lo, hi) = Self::cs25_range(units);
        (self.from.unwrap_or(lo), self.to.unwrap_or(hi))
    }

    /// Whether the range reaches outside CS-25's (where U_ds is extrapolated).
    pub fn outside_cs25(&self, units: Units) -> bool {
        let ((lo, hi), (from, to)) = (Self::cs25_range(units), self.range(units));
        from < lo - 1e-9 || to > hi + 1e-9
    }

    /// Refuses options outside their ranges: 0 < from < to <= [`Self::max_gradient`],
    /// 2 ..= 10,000 gradients, 1e-6 <= fg <= 1, 0 <= start_s <= `duration_s` (the scenario's).
    pub fn check(&self, units: Units, duration_s: f64) -> Result<(), Error> {
        let (lo, hi) = Self::cs25_range(units);
        let (from, to) = self.range(units);
        let max = Self::max_gradient(units);
        if !(from.is_finite() && to.is_finite() && from > 0.0 && from < to && to <= max) {
            return Err(Error::InvalidParameter {
                parameter: "from",
                expected: format!(
                    "gradients 0 < from < to <= {max} {} (the CS-25 range is {lo} ..= {hi})",
                    units.length()
                ),
                found: format!("{from} .. {to}"),
            });
        }
        if !(2..=10_000).contains(&self.steps) {
            return Err(Error::InvalidParameter {
                parameter: "steps",
                expected: "2 ..= 10000 gradients".into(),
                found: self.steps.to_string(),
            });
        }
        if !(self.fg.is_finite() && (1e-6..=1.0).contains(&self.fg)) {
            return Err(Error::InvalidParameter {
                parameter: "fg",
                expected: "an alleviation factor from 1e-6 to 1".into(),
                found: crate::io::short_number(self.fg),
            });
        }
        if !(self.start_s.is_finite() && (0.0..=duration_s).contains(&self.start_s)) {
            return Err(Error::InvalidParameter {
                parameter: "start_s",
                expected: format!("a gust start [s] from 0 to the duration, {duration_s}"),
                found: crate::io::short_number(self.start_s),
            });
        }
        Ok(())
    }

    /// The gradients flown [ft | m]: `steps` values evenly spaced over [`Self::range`].
    pub fn gradients(&self, units: Units) -> Vec<f64> {
        let (from, to) = self.range(units);
        let steps = self.steps.max(2);
        (0..steps)
            .map(|i| from + (to - from) * i as f64 / (steps - 1) as f64)
            .collect()
    }
}

/// [`tuned_gust`] over the gradients of `opts`, once [`TunedGustOptions::check`] passed them.
/// A raised `cancel` stops it within one output chunk of a gradient's run with
/// [`Error::Cancelled`].
pub fn run(sc: &Scenario, opts: &TunedGustOptions, cancel: &Cancel) -> Result<TunedGust, Error> {
    opts.check(sc.units, sc.simulation.duration_s)?;
    flown(sc, &opts.gradients(sc.units), opts.fg, opts.start_s, cancel)
}

/// Flies `sc` (its gusts and initial state replaced) under 1-cosine gusts of U_ds(H), starting
/// at `start_s`, for each H in `gradients`, in parallel.
pub fn tuned_gust(
    sc: &Scenario,
    gradients: &[f64],
    fg: f64,
    start_s: f64,
) -> Result<TunedGust, Error> {
    flown(sc, gradients, fg, start_s, &Cancel::new())
}

/// [`tuned_gust`], stopped by a raised `cancel`.
fn flown(
    sc: &Scenario,
    gradients: &[f64],
    fg: f64,
    start_s: f64,
    cancel: &Cancel,
) -> Result<TunedGust, Error> {
    let (mm, v) = crate::simulate::matrix_model_of(sc);
    crate::simulate::require_stable(sc, &mm, v, "the tuned discrete gust (worst peaks)")?;
    let mut base = sc.clone();
    // At rest in the air: the gust is the only disturbance.
    base.at_rest();
    // The peaks of the whole linear response: an amplitude limit would cut them short.
    base.simulation.limits.clear();
    let flight = GustFlight {
        sc,
        base,
        fg,
        start_s,
        cancel,
    };
    // Collected whole, then the first failure in gradient order: a parallel collect into Result
    // returns whichever failure a thread met first, and the message changed with the scheduling.
    let runs: Vec<GradientRun> = gradients
        .par_iter()
        .map(|&h| flight.fly(h))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<_, Error>>()?;
    let (lo, hi) = (
        gradients.iter().copied().fold(f64::INFINITY, f64::min),
        gradients.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let channels = runs.first().map_or(0, |r| r.peaks.len());
    // Each channel's worst: the best grid gradient, then a golden-section search between its
    // neighbours (to 1e-4 of the range, or a few ulps of H), so the answer does not depend on
    // the grid.
    let worst: Vec<Worst> = (0..channels)
        .into_par_iter()
        .map(|c| worst_of(&flight, &runs, c, lo, hi))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<_, Error>>()?;
    Ok(TunedGust {
        scenario: sc.name.clone(),
        fg,
        runs,
        worst,
    })
}

/// Gust-load alleviation: the tuned discrete gust flown with the scenario's control loop closed
/// and again with it open, and each airframe channel's worst peak in both.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Alleviation {
    pub closed: TunedGust,
    pub open: TunedGust,
    /// The channels both loops have (the surfaces' own channels are the closed loop's only).
    pub channels: Vec<Reduction>,
}

/// One channel's worst peak with the loop closed and open.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Reduction {
    pub channel: String,
    pub unit: String,
    /// Worst |peak| with the loop closed and open [the channel's unit].
    pub closed_peak: f64,
    pub open_peak: f64,
    /// 100 (1 - closed / open) [%]: positive where the loop alleviates the load, negative where
    /// it raises it; None where the open-loop peak is 0.
    pub reduction_percent: Option<f64>,
    /// The gradients H giving the worst peaks [ft | m].
    pub closed_gradient: f64,
    pub open_gradient: f64,
}

/// [`run`] with the scenario's loop closed and opened (the open loop flown as `--open-loop`
/// flies it), paired by channel. A scenario without a closed loop is an error naming
/// `scenario`; an open loop unstable at the flight condition is the error of [`run`] on it.
pub fn alleviation(
    sc: &Scenario,
    opts: &TunedGustOptions,
    cancel: &Cancel,
) -> Result<Alleviation, Error> {
    let open_sc = super::open_loop_of(sc)?;
    let closed = run(sc, opts, cancel)?;
    let open = run(&open_sc, opts, cancel).map_err(|e| match e {
        Error::Unstable {
            file,
            what,
            speed,
            speed_unit,
            kind,
            root,
        } => Error::Unstable {
            file,
            what: format!("the alleviation, measured against {what} of the open loop,"),
            speed,
            speed_unit,
            kind,
            root,
        },
        e => e,
    })?;
    let channels = open
        .worst
        .iter()
        .filter_map(|o| {
            let c = closed.worst.iter().find(|c| c.channel == o.channel)?;
            Some(Reduction {
                channel: o.channel.clone(),
                unit: o.unit.clone(),
                closed_peak: c.peak,
                open_peak: o.peak,
                reduction_percent: (o.peak > 0.0).then(|| 100.0 * (1.0 - c.peak / o.peak)),
                closed_gradient: c.gradient,
                open_gradient: o.gradient,
            })
        })
        .collect();
    Ok(Alleviation {
        closed,
        open,
        channels,
    })
}

/// What one gradient's run needs, shared by the grid and the searches: the scenario, its
/// at-rest copy without limits whose gusts each run replaces, F_g, the gust start [s], and the
/// flag that stops every run.
struct GustFlight<'a> {
    sc: &'a Scenario,
    base: Scenario,
    fg: f64,
    start_s: f64,
    cancel: &'a Cancel,
}

impl GustFlight<'_> {
    /// The run under the 1-cosine gust of gradient `h` [ft | m] and its U_ds.
    fn fly(&self, h: f64) -> Result<GradientRun, Error> {
        let sc = self.sc;
        // Past the CS range 30 ..= 350 ft the caller has warned; the formula extends.
        let u = crate::atmosphere::design_gust_formula(
            sc.flight.altitude,
            h,
            self.fg,
            sc.flight.density,
            sc.units,
        )
        .ok_or_else(|| Error::InvalidParameter {
            parameter: "gradients",
            expected: "gust gradients > 0".into(),
            found: format!("{h}"),
        })?;
        let mut s = self.base.clone();
        s.gusts = vec![Gust {
            start: self.start_s,
            shape: GustShape::OneMinusCosine {
                amplitude: u,
                gradient: h,
            },
        }];
        let mut cancel = self.cancel;
        let peaks = crate::simulate::run(&s, &mut [&mut cancel], &mut |_| {})?
            .peaks
            .into_iter()
            .filter(|p| !p.channel.starts_with("gust"))
            .map(|p| (p.channel, p.unit, p.max_abs, p.t_s))
            .collect();
        Ok(GradientRun {
            gradient: h,
            amplitude: u,
            peaks,
        })
    }
}

/// Channel `c`'s worst over `lo ..= hi`: the best of `runs`, refined by golden-section search.
fn worst_of(
    flight: &GustFlight,
    runs: &[GradientRun],
    c: usize,
    lo: f64,
    hi: f64,
) -> Result<Worst, Error> {
    let i = (0..runs.len())
        .max_by(|&a, &b| runs[a].peaks[c].2.total_cmp(&runs[b].peaks[c].2))
        .expect("runs");
    let (a, b) = (
        runs[i.saturating_sub(1)].gradient,
        runs[(i + 1).min(runs.len() - 1)].gradient,
    );
    let (mut best_h, mut best) = (runs[i].gradient, runs[i].peaks[c].2);
    let peak = |h: f64| flight.fly(h).map(|r| r.peaks[c].2);
    // To 1e-4 of the range, but never below what the gradients can resolve (a range
    // of 1e-10 ft at 100 ft is under the tolerance's ulps: the loop never ended), and
    // at most 200 steps (1e-4 takes 20).
    let tol = (1e-4 * (hi - lo)).max(16.0 * f64::EPSILON * hi.abs());
    for (x, f) in crate::linalg::golden_max(peak, a, b, tol, 200)? {
        if f > best {
            (best_h, best) = (x, f);
        }
    }
    let (name, unit) = (runs[0].peaks[c].0.clone(), runs[0].peaks[c].1.clone());
    let end = (best_h - lo).abs() <= 1e-3 * (hi - lo) || (best_h - hi).abs() <= 1e-3 * (hi - lo);
    Ok(Worst {
        channel: name,
        unit,
        peak: best,
        gradient: best_h,
        at_range_end: end,
    })
}
