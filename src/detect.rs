//! Growth detection on the sampled response: envelope and growth rate over sliding windows.
//!
//! The monitored vector excludes the neutral altitude and flight-path roots: the rigid angle of
//! attack alpha, the tip deflection h/l and the rates theta'/omega0, (h'/l)/omega0 are all zero
//! in both, so a steady climb or altitude change is not mistaken for growth. Each window's mean
//! square E_j gives sigma_j = ln(E_j / E_{j-1}) / (2 W); sign changes of the dominant component
//! tell oscillatory from aperiodic growth.

use serde::Serialize;

use crate::scenario::Detection;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Stable,
    Neutral,
    Flutter,
    Divergence,
}

impl Verdict {
    pub fn name(&self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Neutral => "neutral",
            Verdict::Flutter => "flutter",
            Verdict::Divergence => "divergence",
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
}

#[derive(Debug, Clone, Copy)]
struct WindowStat {
    t_start: f64,
    mean_sq: f64,
    crossings: usize,
    forced: bool,
}

/// Sliding-window growth monitor, fed sample by sample.
#[derive(Debug, Clone)]
pub struct Monitor {
    settings: Detection,
    dt: f64,
    per_window: usize,
    buf: Vec<[f64; 4]>,
    buf_t0: f64,
    buf_forced: bool,
    windows: Vec<WindowStat>,
    peak_mean_sq: f64,
    confirmed: Option<(usize, Verdict)>,
}

/// Default window [s]: a second holds several periods of every oscillatory mode of this
/// aircraft class (pitch ~ 20 rad/s and faster).
pub const DEFAULT_WINDOW_S: f64 = 1.0;

impl Monitor {
    pub fn new(settings: &Detection, dt: f64) -> Self {
        let w = settings.window_s.unwrap_or(DEFAULT_WINDOW_S);
        let per_window = ((w / dt).round() as usize).max(8);
        Monitor {
            settings: settings.clone(),
            dt,
            per_window,
            buf: Vec::with_capacity(per_window),
            buf_t0: 0.0,
            buf_forced: false,
            windows: Vec::new(),
            peak_mean_sq: 0.0,
            confirmed: None,
        }
    }

    pub fn window_s(&self) -> f64 {
        self.per_window as f64 * self.dt
    }

    /// Feeds one sample; `forced` = an input acts at this time. Returns Some(report) when growth
    /// is confirmed at this sample (once).
    pub fn push(&mut self, t: f64, z: [f64; 4], forced: bool) -> Option<DetectionReport> {
        if self.buf.is_empty() {
            self.buf_t0 = t;
            self.buf_forced = false;
        }
        self.buf.push(z);
        self.buf_forced |= forced;
        if self.buf.len() < self.per_window {
            return None;
        }
        let n = self.buf.len() as f64;
        let mean_sq = self.buf.iter().map(|v| v.iter().map(|x| x * x).sum::<f64>()).sum::<f64>() / n;
        // Dominant component: largest mean square in the window.
        let dom = (0..4)
            .max_by(|&a, &b| {
                let ea: f64 = self.buf.iter().map(|v| v[a] * v[a]).sum();
                let eb: f64 = self.buf.iter().map(|v| v[b] * v[b]).sum();
                ea.total_cmp(&eb)
            })
            .unwrap_or(0);
        let crossings = self.buf.windows(2).filter(|p| (p[0][dom] > 0.0) != (p[1][dom] > 0.0)).count();
        self.windows.push(WindowStat { t_start: self.buf_t0, mean_sq, crossings, forced: self.buf_forced });
        self.peak_mean_sq = self.peak_mean_sq.max(mean_sq);
        self.buf.clear();
        if self.confirmed.is_some() {
            return None;
        }
        let need = self.settings.confirm_windows as usize;
        let j = self.windows.len();
        if j < need + 1 {
            return None;
        }
        let kinds: Vec<Option<Verdict>> = (j - need..j).map(|i| self.classify_growth(i)).collect();
        let first = kinds[0]?;
        if kinds.iter().all(|k| *k == Some(first)) {
            self.confirmed = Some((j - need, first));
            return Some(self.report());
        }
        None
    }

    fn sigma(&self, i: usize) -> Option<f64> {
        if i == 0 {
            return None;
        }
        let (a, b) = (self.windows[i - 1].mean_sq, self.windows[i].mean_sq);
        (a > 0.0 && b > 0.0).then(|| (b / a).ln() / (2.0 * self.window_s()))
    }

    /// Growth kind of window i, if it grows beyond the threshold.
    fn classify_growth(&self, i: usize) -> Option<Verdict> {
        let s = self.sigma(i)?;
        let w = &self.windows[i];
        // A window that is still being driven (a gust just started) is not evidence of growth.
        if s <= self.settings.growth_threshold || w.forced || self.windows[i - 1].forced {
            return None;
        }
        if w.mean_sq < 1e-24 * self.peak_mean_sq.max(1e-300) {
            return None;
        }
        Some(if w.crossings >= 2 { Verdict::Flutter } else { Verdict::Divergence })
    }

    /// The verdict so far (final once the run ended).
    pub fn report(&self) -> DetectionReport {
        let window_s = self.window_s();
        let nw = self.windows.len();
        let freq = |i: usize| {
            let c = self.windows[i].crossings;
            if c >= 2 { std::f64::consts::PI * c as f64 / window_s } else { 0.0 }
        };
        if let Some((first, kind)) = self.confirmed {
            // Growth rate over all windows since onset: least squares of ln E against time.
            let idx: Vec<usize> = (first.max(1)..nw).collect();
            let sig = ls_sigma(&idx.iter().map(|&i| (self.windows[i].t_start, self.windows[i].mean_sq)).collect::<Vec<_>>())
                .or_else(|| self.sigma(first))
                .unwrap_or(0.0);
            let frequency = if kind == Verdict::Flutter { freq(nw - 1) } else { 0.0 };
            return DetectionReport {
                verdict: kind,
                growth_rate: sig,
                frequency,
                onset_time: Some(self.windows[first].t_start),
                time_to_double: (sig > 0.0).then(|| std::f64::consts::LN_2 / sig),
                window_s,
                windows: nw,
            };
        }
        // No confirmed growth: judge the last free-response windows above the noise floor.
        let live: Vec<usize> = (1..nw).filter(|&i| self.windows[i].mean_sq > 1e-24 * self.peak_mean_sq).collect();
        let tail: Vec<usize> = live.iter().rev().take(3).rev().copied().collect();
        let sig = if tail.len() >= 2 {
            ls_sigma(&tail.iter().map(|&i| (self.windows[i].t_start, self.windows[i].mean_sq)).collect::<Vec<_>>()).unwrap_or(0.0)
        } else {
            tail.first().and_then(|&i| self.sigma(i)).unwrap_or(0.0)
        };
        let decayed_out = nw > 1 && live.len() + 1 < nw;
        let forced = tail.iter().any(|&i| self.windows[i].forced);
        let verdict = if decayed_out || sig < -self.settings.growth_threshold || (forced && sig <= self.settings.growth_threshold) {
            Verdict::Stable
        } else if sig > self.settings.growth_threshold {
            // Growing but not yet confirmed over enough windows.
            if tail.last().is_some_and(|&i| self.windows[i].crossings >= 2) { Verdict::Flutter } else { Verdict::Divergence }
        } else {
            Verdict::Neutral
        };
        let frequency = tail.last().map_or(0.0, |&i| freq(i));
        DetectionReport {
            verdict,
            growth_rate: sig,
            frequency,
            onset_time: None,
            time_to_double: (sig > self.settings.growth_threshold).then(|| std::f64::consts::LN_2 / sig),
            window_s,
            windows: nw,
        }
    }
}

/// sigma from a least-squares line through ln(E) = 2 sigma t + c.
fn ls_sigma(pts: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = pts.iter().filter(|p| p.1 > 0.0).map(|&(t, e)| (t, e.ln())).collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mt = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx / 2.0)
}
