//! Growth detection on the sampled response: envelope and growth rate over sliding windows.
//!
//! The monitored vector excludes the neutral altitude and flight-path roots: the rigid angle of
//! attack alpha, the tip deflection h/l and the rates theta'/omega0, (h'/l)/omega0 are all zero
//! in both, so a steady climb or altitude change is not mistaken for growth. Each free-response
//! window is identified with ERA (order 4, the remaining roots): the most unstable pole gives
//! sigma and omega; growth over `confirm_windows` consecutive windows is confirmed. Windows
//! with an input acting are judged by their energy only (a driven response is not free).

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Stable,
    Neutral,
    Flutter,
    Divergence,
    /// The monitored response is zero throughout: nothing excites the aircraft during the run
    /// (no initial disturbance, no gust before it ends), so there is nothing to judge.
    Unexcited,
    /// A saturating loop (a control surface's position limit) ends in a bounded oscillation
    /// that neither grows nor decays (see `Monitor::limit_cycle`). Its amplitude per channel is in the report.
    #[serde(rename = "limit_cycle")]
    LimitCycle,
}

impl Verdict {
    pub fn name(&self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Neutral => "neutral",
            Verdict::Flutter => "flutter",
            Verdict::Divergence => "divergence",
            Verdict::Unexcited => "unexcited",
            Verdict::LimitCycle => "limit cycle",
        }
    }
}

/// The monitor's conclusion.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct DetectionReport {
    pub verdict: Verdict,
    /// sigma [1/s] of the response envelope (latest confirmed or final windows).
    pub growth_rate: f64,
    /// [rad/s], 0 for aperiodic.
    pub frequency: f64,
    /// Start of the first window of confirmed growth [s].
    pub onset_time: Option<f64>,
    /// ln 2 / sigma [s] when growing.
    pub time_to_double: Option<f64>,
    /// Window length used [s].
    pub window_s: f64,
    /// Windows evaluated.
    pub windows: usize,
    /// A limit cycle's amplitude: per channel, the largest |value| over the last window and the
    /// samples after it (filled in by the run, which sees the channels).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub amplitudes: Vec<(String, f64)>,
}

/// Sliding-window growth monitor, fed sample by sample.
#[derive(Debug, Clone)]
pub struct Monitor {
    settings: Detection,
    dt: f64,
    per_window: usize,
    /// Monitored channels per sample; `buf` holds them flat, sample after sample.
    channels: usize,
    /// ERA model order and Hankel block rows.
    order: usize,
    block_rows: usize,
    buf: Vec<f64>,
    buf_t0: f64,
    buf_forced: bool,
    windows: usize,
    peak_rms: f64,
    /// (window start, kind, sigma, omega) of consecutive growing windows.
    streak: Vec<(f64, Verdict, f64, f64)>,
    confirmed: Option<DetectionReport>,
    last_free: Option<(f64, f64, f64)>,
    /// RMS of the free windows since the last forced one, in order (a limit cycle's
    /// envelope).
    free_rms: Vec<f64>,
    /// The last complete window's samples (a limit cycle's frequency).
    last_window: Vec<f64>,
    /// The system saturates: a neutral oscillation at the end is a limit cycle.
    nonlinear: bool,
    last_forced_energy: Vec<f64>,
}

/// Free windows a limit cycle's envelope is judged over (the last ones).
const LCO_WINDOWS: usize = 6;
/// Largest |growth rate| of a limit cycle's RMS envelope [1/s]: 10 % a second.
const LCO_RATE: f64 = 0.1;

/// Default window [s]: long enough for ERA to separate the modes (several pitch periods at
/// flutter), short enough to confirm growth within a second or two.
pub const DEFAULT_WINDOW_S: f64 = 0.5;
/// Below this fraction of its peak RMS the response is at the integrator's noise floor
/// (tolerances ~1e-9): identification there would fit round-off.
const NOISE_FLOOR: f64 = 1e-6;
/// Windows are decimated to at most this many samples for identification.
const ERA_SAMPLES: usize = 64;
/// Block rows of the monitor's Hankel matrix: 3 x 4 channels = 12 rows, three times the order.
const ERA_BLOCK_ROWS: usize = 3;

impl Monitor {
    pub fn new(settings: &Detection, dt: f64) -> Self {
        Self::with_channels(settings, dt, 4, 4)
    }

    /// A monitor of `channels` signals identified with ERA of order `order` (the number of
    /// non-neutral roots the signals can show).
    pub fn with_channels(settings: &Detection, dt: f64, channels: usize, order: usize) -> Self {
        let w = settings.window_s.unwrap_or(DEFAULT_WINDOW_S);
        let per_window = ((w / dt).round() as usize).max(16);
        let channels = channels.max(1);
        let order = order.clamp(1, 2 * ERA_SAMPLES / 3);
        // Scalar Hankel rows at least three times the order, as for the paper's 3 x 4.
        let block_rows = (3 * order)
            .div_ceil(channels)
            .clamp(ERA_BLOCK_ROWS, ERA_SAMPLES / 2);
        Monitor {
            settings: settings.clone(),
            dt,
            per_window,
            channels,
            order,
            block_rows,
            buf: Vec::with_capacity(per_window * channels),
            buf_t0: 0.0,
            buf_forced: false,
            windows: 0,
            peak_rms: 0.0,
            streak: Vec::new(),
            confirmed: None,
            last_free: None,
            free_rms: Vec::new(),
            last_window: Vec::new(),
            nonlinear: false,
            last_forced_energy: Vec::new(),
        }
    }

    /// The monitored system saturates (a loop with position limits): growth may stop in a
    /// limit cycle, which the final report then says.
    pub fn set_nonlinear(&mut self, nonlinear: bool) {
        self.nonlinear = nonlinear;
    }

    pub fn window_s(&self) -> f64 {
        self.per_window as f64 * self.dt
    }

    /// Feeds one sample; `forced` = an input acts at this time. Returns Some(report) when growth
    /// is confirmed at this sample (once).
    pub fn push(&mut self, t: f64, z: &[f64], forced: bool) -> Option<DetectionReport> {
        if self.buf.is_empty() {
            self.buf_t0 = t;
            self.buf_forced = false;
        }
        debug_assert_eq!(z.len(), self.channels);
        self.buf.extend_from_slice(z);
        self.buf_forced |= forced;
        // Compared in values, not samples: no division at every sample.
        if self.buf.len() < self.per_window * self.channels {
            return None;
        }
        self.windows += 1;
        let rms = rms(&self.buf, self.channels);
        self.peak_rms = self.peak_rms.max(rms);
        let mut out = None;
        if self.buf_forced {
            self.last_forced_energy.push(rms);
            self.free_rms.clear();
            self.streak.clear();
        } else if let Some((sigma, omega)) = self.identify() {
            self.last_free = Some((self.buf_t0, sigma, omega));
            self.free_rms.push(rms);
            if self.nonlinear {
                self.last_window.clone_from(&self.buf);
            }
            if sigma > self.settings.growth_threshold && self.confirmed.is_none() {
                let kind = if omega > 0.0 {
                    Verdict::Flutter
                } else {
                    Verdict::Divergence
                };
                if self.streak.last().is_some_and(|s| s.1 != kind) {
                    self.streak.clear();
                }
                self.streak.push((self.buf_t0, kind, sigma, omega));
                if self.streak.len() >= self.settings.confirm_windows as usize {
                    let rep = growth_report(
                        kind,
                        sigma,
                        omega,
                        self.streak[0].0,
                        self.window_s(),
                        self.windows,
                    );
                    self.confirmed = Some(rep.clone());
                    out = Some(rep);
                }
            } else {
                self.streak.clear();
            }
        }
        self.buf.clear();
        out
    }

    /// The most unstable pole identified in the current buffer: (sigma, omega).
    fn samples(&self) -> usize {
        self.buf.len() / self.channels
    }

    fn identify(&self) -> Option<(f64, f64)> {
        if self.samples() < 16 {
            return None;
        }
        let rms = rms(&self.buf, self.channels);
        if rms <= NOISE_FLOOR * self.peak_rms || rms == 0.0 {
            // Decayed to round-off: nothing left to identify; report as decaying fast.
            return Some(self.last_free.map_or((-f64::INFINITY, 0.0), |l| {
                (l.1.min(-self.settings.growth_threshold * 2.0), l.2)
            }));
        }
        let q = (self.samples() / ERA_SAMPLES).max(1);
        let out: Vec<Vec<f64>> = self
            .buf
            .chunks_exact(self.channels)
            .step_by(q)
            .map(|z| z.to_vec())
            .collect();
        let id =
            crate::sysid::era_shaped(&out, q as f64 * self.dt, self.order, Some(self.block_rows))
                .ok()?;
        // Only poles that carry a visible share of the response count.
        let big = id
            .amplitudes
            .iter()
            .copied()
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        id.poles
            .iter()
            .zip(&id.amplitudes)
            .filter(|(p, a)| p.re.is_finite() && p.im.is_finite() && **a >= 1e-3 * big)
            .map(|(p, _)| p)
            .max_by(|a, b| a.re.total_cmp(&b.re))
            .map(|p| (p.re, if p.im.abs() > 0.5 { p.im.abs() } else { 0.0 }))
    }

    /// The verdict so far (final once the run ended): confirmed growth, or the latest free
    /// window (including a partial one at the end of a short run).
    pub fn report(&self) -> DetectionReport {
        if let Some(lc) = self.limit_cycle() {
            return lc;
        }
        if let Some(c) = &self.confirmed {
            return self
                .bounded_after_growth(c)
                .unwrap_or_else(|| self.confirmed_report(c));
        }
        if self.peak_rms == 0.0 && self.buf.iter().all(|v| *v == 0.0) {
            return DetectionReport {
                verdict: Verdict::Unexcited,
                growth_rate: 0.0,
                frequency: 0.0,
                onset_time: None,
                time_to_double: None,
                window_s: self.window_s(),
                windows: self.windows,
                amplitudes: Vec::new(),
            };
        }
        let thr = self.settings.growth_threshold;
        let partial = if !self.buf_forced {
            self.identify()
        } else {
            None
        };
        let latest = match (
            partial,
            self.samples() * 2 >= self.per_window || self.last_free.is_none(),
        ) {
            (Some(p), true) => Some(p),
            _ => self.last_free.map(|l| (l.1, l.2)),
        };
        let forced_tail =
            self.buf_forced || (self.last_free.is_none() && !self.last_forced_energy.is_empty());
        let (verdict, sigma, omega) = match latest {
            _ if forced_tail => self.forced_verdict(),
            Some((s, w)) if s > thr => (
                if w > 0.0 {
                    Verdict::Flutter
                } else {
                    Verdict::Divergence
                },
                s,
                w,
            ),
            Some((s, w)) if s < -thr => (
                Verdict::Stable,
                if s.is_finite() { s } else { f64::NEG_INFINITY },
                w,
            ),
            Some((s, w)) => (Verdict::Neutral, s, w),
            None => (Verdict::Neutral, 0.0, 0.0),
        };
        let sigma = if sigma.is_finite() { sigma } else { -1e3 };
        // A saturating system's window poles do not describe it: a response still at a fifth of
        // its peak RMS has not decayed, whatever ERA fits.
        let still_large = self
            .free_rms
            .last()
            .is_some_and(|r| *r >= 0.2 * self.peak_rms);
        let verdict = if self.nonlinear && verdict == Verdict::Stable && still_large {
            Verdict::Neutral
        } else {
            verdict
        };
        DetectionReport {
            verdict,
            growth_rate: sigma,
            frequency: omega,
            onset_time: None,
            time_to_double: (matches!(verdict, Verdict::Flutter | Verdict::Divergence)
                && sigma > 0.0)
                .then(|| std::f64::consts::LN_2 / sigma),
            window_s: self.window_s(),
            windows: self.windows,
            amplitudes: Vec::new(),
        }
    }

    /// A saturating system's end in a limit cycle, judged on the envelope (ERA's poles do not
    /// describe a nonlinear oscillation): over the last [`LCO_WINDOWS`] complete free windows
    /// (at least 3), the RMS's log-linear growth rate within [`LCO_RATE`], its spread within a
    /// factor 1.5, and its level at least a fifth of the run's peak. Growth confirmed earlier
    /// (the linear loop's instability at small amplitude) has then stopped; the frequency is
    /// the last window's, from its zero crossings.
    fn limit_cycle(&self) -> Option<DetectionReport> {
        if !self.nonlinear || self.buf_forced {
            return None;
        }
        self.last_free?;
        let w = self.crossing_frequency()?;
        let (rate, lo, hi) = self.envelope()?;
        let sustained = lo > 0.0 && hi <= 1.5 * lo && lo >= 0.2 * self.peak_rms;
        (sustained && rate.abs() <= LCO_RATE).then(|| DetectionReport {
            verdict: Verdict::LimitCycle,
            growth_rate: rate,
            frequency: w,
            onset_time: self.confirmed.as_ref().and_then(|c| c.onset_time),
            time_to_double: None,
            window_s: self.window_s(),
            windows: self.windows,
            amplitudes: Vec::new(),
        })
    }

    /// The last (up to [`LCO_WINDOWS`], at least 3) free windows' RMS envelope: its
    /// least-squares growth rate of ln RMS [1/s], its smallest and its largest RMS.
    fn envelope(&self) -> Option<(f64, f64, f64)> {
        self.envelope_over(LCO_WINDOWS)
    }

    /// [`Self::envelope`] over the last `k` free windows (fewer if there are fewer, at least 3).
    fn envelope_over(&self, k: usize) -> Option<(f64, f64, f64)> {
        let k = self.free_rms.len().min(k);
        if k < 3 {
            return None;
        }
        let r = &self.free_rms[self.free_rms.len() - k..];
        let (lo, hi) = r
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(*x), b.max(*x)));
        if !(lo > 0.0) {
            return None;
        }
        let n = k as f64;
        let mean_i = (n - 1.0) / 2.0;
        let mean_l = r.iter().map(|x| x.ln()).sum::<f64>() / n;
        let (num, den) = r.iter().enumerate().fold((0.0, 0.0), |(a, b), (i, x)| {
            let di = i as f64 - mean_i;
            (a + di * (x.ln() - mean_l), b + di * di)
        });
        Some((num / den / self.window_s(), lo, hi))
    }

    /// A saturating system whose growth (confirmed as `c`) stopped: over the later half of the
    /// free windows since the confirmation (at least [`LCO_WINDOWS`]) the envelope neither
    /// grows nor decays by more than [`LCO_RATE`], without the regularity of a limit cycle.
    /// The verdict is then `neutral` (bounded), not the flutter or divergence that began it.
    fn bounded_after_growth(&self, c: &DetectionReport) -> Option<DetectionReport> {
        if !self.nonlinear || self.buf_forced {
            return None;
        }
        let after = self
            .windows
            .saturating_sub(c.windows)
            .min(self.free_rms.len());
        let k = after / 2;
        if k < LCO_WINDOWS {
            return None;
        }
        let (rate, _, _) = self.envelope_over(k)?;
        (rate.abs() <= LCO_RATE).then(|| DetectionReport {
            verdict: Verdict::Neutral,
            growth_rate: rate,
            frequency: self.crossing_frequency().unwrap_or(c.frequency),
            onset_time: c.onset_time,
            time_to_double: None,
            window_s: self.window_s(),
            windows: self.windows,
            amplitudes: Vec::new(),
        })
    }

    /// The frequency of the last complete window's largest channel from its zero crossings
    /// about its mean [rad/s]: pi per crossing, over the time between the first and the last
    /// (ERA's poles do not describe a nonlinear oscillation). None below two cycles.
    fn crossing_frequency(&self) -> Option<f64> {
        let ch = self.channels;
        let w = &self.last_window;
        let samples = w.len() / ch;
        let col = (0..ch).max_by(|&a, &b| {
            let e = |c: usize| w.iter().skip(c).step_by(ch).map(|x| x * x).sum::<f64>();
            e(a).total_cmp(&e(b))
        })?;
        let x: Vec<f64> = w.iter().skip(col).step_by(ch).copied().collect();
        let mean = x.iter().sum::<f64>() / samples.max(1) as f64;
        // Crossing times by linear interpolation between samples.
        let mut times = Vec::new();
        for j in 1..x.len() {
            let (a, b) = (x[j - 1] - mean, x[j] - mean);
            if (a < 0.0) != (b < 0.0) && a != b {
                times.push((j - 1) as f64 + a / (a - b));
            }
        }
        if times.len() < 5 {
            return None;
        }
        let span = (times[times.len() - 1] - times[0]) * self.dt;
        (span > 0.0).then(|| std::f64::consts::PI * (times.len() - 1) as f64 / span)
    }

    /// The confirmed growth `c`, with the latest free window's growth rate (and frequency, for
    /// flutter) when that window still grows.
    fn confirmed_report(&self, c: &DetectionReport) -> DetectionReport {
        let mut c = c.clone();
        if let Some((_, s, w)) = self.last_free.filter(|l| l.1.is_finite() && l.1 > 0.0) {
            c.growth_rate = s;
            c.frequency = if c.verdict == Verdict::Flutter {
                w
            } else {
                0.0
            };
            c.time_to_double = Some(std::f64::consts::LN_2 / s);
        }
        c.windows = self.windows;
        c
    }

    /// Driven to the end (continuous turbulence): bounded unless the energy of the forced
    /// windows grows; (verdict, growth rate of the last window's energy, 0).
    fn forced_verdict(&self) -> (Verdict, f64, f64) {
        let e = &self.last_forced_energy;
        let growing = e.len() >= 4
            && e[e.len() - 1] > 4.0 * e[e.len() / 2].max(1e-300)
            && e.windows(2).rev().take(3).all(|w| w[1] > w[0]);
        let s = if e.len() >= 2 {
            (e[e.len() - 1] / e[e.len() - 2].max(1e-300)).ln() / self.window_s()
        } else {
            0.0
        };
        (
            if growing {
                Verdict::Divergence
            } else {
                Verdict::Stable
            },
            s,
            0.0,
        )
    }
}

/// RMS over samples of the channel vector's length (`buf` flat, `channels` per sample): the
/// sum of squares over all channels per sample count.
fn rms(buf: &[f64], channels: usize) -> f64 {
    (crate::linalg::lane_sum(buf, |x| x * x) / (buf.len() / channels).max(1) as f64).sqrt()
}

fn growth_report(
    kind: Verdict,
    sigma: f64,
    omega: f64,
    onset: f64,
    window_s: f64,
    windows: usize,
) -> DetectionReport {
    DetectionReport {
        verdict: kind,
        growth_rate: sigma,
        frequency: if kind == Verdict::Flutter { omega } else { 0.0 },
        onset_time: Some(onset),
        time_to_double: Some(std::f64::consts::LN_2 / sigma),
        window_s,
        windows,
        amplitudes: Vec::new(),
    }
}

/// Growth-detection settings .
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Detection {
    /// End the run once growth is confirmed, default false.
    pub stop_on_growth: bool,
    /// Sliding window length [s], > 0, default `detect::DEFAULT_WINDOW_S` (0.5 s).
    pub window_s: Option<f64>,
    /// |sigma| below this is `neutral` [1/s], default 0.02.
    pub growth_threshold: f64,
    /// Consecutive windows that must agree before growth is confirmed, default 3.
    pub confirm_windows: u32,
}

impl Default for Detection {
    fn default() -> Self {
        Detection {
            stop_on_growth: false,
            window_s: None,
            growth_threshold: 0.02,
            confirm_windows: 3,
        }
    }
}

#[cfg(test)]
mod limit_cycle_tests {
    use super::*;

    /// A monitor of one channel fed x(t) = a(t) sin(omega t) at 1 kHz for `t_end` seconds.
    fn run(nonlinear: bool, amplitude: impl Fn(f64) -> f64, t_end: f64) -> DetectionReport {
        let dt = 1e-3;
        let mut m = Monitor::with_channels(&Detection::default(), dt, 1, 2);
        m.set_nonlinear(nonlinear);
        let omega = 30.0;
        for k in 0..=(t_end / dt) as usize {
            let t = k as f64 * dt;
            m.push(t, &[amplitude(t) * (omega * t).sin()], false);
        }
        m.report()
    }

    #[test]
    fn val_a_sustained_oscillation_of_a_saturating_system_is_a_limit_cycle() {
        // Growth (sigma = 3 1/s) that levels off at amplitude 1 after t = 2 s: the shape of a
        // loop unstable at small amplitude and saturated at large.
        let a = |t: f64| (3.0 * (t - 2.0)).exp().min(1.0);
        let r = run(true, a, 6.0);
        assert_eq!(r.verdict, Verdict::LimitCycle, "{r:?}");
        assert!((r.frequency - 30.0).abs() < 0.3, "{r:?}");
        assert!(r.growth_rate.abs() <= LCO_RATE);
        // The same record from a linear system is not a limit cycle (it is neutral there).
        assert_ne!(run(false, a, 6.0).verdict, Verdict::LimitCycle);
    }

    #[test]
    fn val_growth_and_decay_are_told_from_a_limit_cycle() {
        let grows = run(true, |t: f64| (2.0 * t).exp() * 1e-6, 6.0);
        assert_eq!(grows.verdict, Verdict::Flutter, "{grows:?}");
        let decays = run(true, |t: f64| (-2.0 * t).exp(), 6.0);
        assert_eq!(decays.verdict, Verdict::Stable, "{decays:?}");
        // Slow growth (0.3 1/s, 35 % over the last six windows) is growth, not a cycle.
        let slow = run(true, |t: f64| (0.3 * t).exp(), 6.0);
        assert_ne!(slow.verdict, Verdict::LimitCycle, "{slow:?}");
    }

    #[test]
    fn val_growth_that_stops_short_of_a_regular_cycle_is_neutral_not_flutter() {
        // Growth (sigma = 3 1/s) to a bounded but irregular oscillation (amplitude 1.25 to
        // 2.25, a spread no limit cycle has): the run ends bounded, so its verdict is not the
        // flutter that began it. A linear system's record keeps its flutter.
        let a = |t: f64| {
            let grow = 1.75 * (3.0 * (t - 2.0)).exp();
            if t < 2.0 {
                grow
            } else {
                1.75 + 0.5 * (5.0 * (t - 2.0)).sin()
            }
        };
        let r = run(true, a, 12.0);
        assert_eq!(r.verdict, Verdict::Neutral, "{r:?}");
        assert!(r.growth_rate.abs() <= LCO_RATE, "{r:?}");
        assert!(r.onset_time.is_some(), "{r:?}");
        assert_eq!(run(false, a, 12.0).verdict, Verdict::Flutter);
        // Growth to the end stays flutter.
        let grows = run(true, |t: f64| (0.8 * t).exp() * 1e-3, 10.0);
        assert_eq!(grows.verdict, Verdict::Flutter, "{grows:?}");
    }
}
