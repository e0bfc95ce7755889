//! Results as JSON values and human-readable tables (simulation, validation, identification,
//! comparison, flight tests, turbulence and gust loads; modes, locus and stability in `general`).

pub mod general;
pub mod sweep;

use std::fmt::Write as _;

use serde_json::Value;

use crate::error::Error;
use crate::simulate::{SimReport, StopReason};
use crate::units::Units;

pub fn sim_json(r: &SimReport) -> Value {
    serde_json::to_value(r).unwrap_or(Value::Null)
}

pub fn sim_text(r: &SimReport) -> String {
    let mut s = String::new();
    sim_head(&mut s, r);
    sim_peaks(&mut s, r);
    for sat in &r.saturation {
        let _ = writeln!(
            s,
            "\nsaturation: {} at t = {:.4} s, and was past it in {:.1} % of the samples",
            sat.what(),
            sat.first_t_s,
            sat.percent_of_samples
        );
    }
    sim_detection(&mut s, r);
    s
}

/// The run's header: the scenario, the settings, the stepping and why the run stopped.
fn sim_head(s: &mut String, r: &SimReport) {
    let u = r.settings.units;
    let _ = writeln!(s, "{}", r.scenario);
    let _ = writeln!(
        s,
        "V = {:.2} {}{}, {}{}, {} samples at {} Hz to t = {:.3} s",
        r.settings.speed,
        u.speed(),
        r.settings.speed_ratio.map_or(String::new(), |x| format!(
            " ({x:.4} {})",
            r.reference_symbol
        )),
        r.settings.method,
        if matches!(r.settings.method.as_str(), "dopri5" | "dop853") {
            format!(" rtol {:e}", r.settings.rtol)
        } else {
            String::new()
        },
        r.samples,
        r.settings.output_rate_hz,
        r.t_end_s
    );
    if let Some(st) = &r.stepping {
        let _ = writeln!(s, "{}", st.describe());
    }
    match &r.stop {
        StopReason::Completed => {}
        StopReason::AmplitudeLimit {
            t_s,
            channel,
            limit,
            ..
        } => {
            let _ = writeln!(
                s,
                "stopped: amplitude limit |{channel}| > {limit}{} at t = {t_s:.4} s",
                r.peaks
                    .iter()
                    .find(|p| &p.channel == channel)
                    .map_or(String::new(), |p| format!(" {}", p.unit))
            );
        }
        StopReason::GrowthConfirmed { t_s } => {
            _ = writeln!(s, "stopped: growth confirmed at t = {t_s:.4} s")
        }
    }
}

/// The peaks table, one row per channel.
fn sim_peaks(s: &mut String, r: &SimReport) {
    // Columns as wide as the longest channel name and unit (`root_bending_moment_fs`, `lbf ft`).
    let wn = r
        .peaks
        .iter()
        .map(|p| p.channel.len())
        .max()
        .unwrap_or(0)
        .max(16);
    let wu = r
        .peaks
        .iter()
        .map(|p| p.unit.len())
        .max()
        .unwrap_or(0)
        .max(8);
    let _ = writeln!(
        s,
        "\n{:<wn$} {:>wu$} {:>14} {:>10} {:>14}",
        "channel", "unit", "peak |x|", "at t [s]", "final"
    );
    for p in &r.peaks {
        let _ = writeln!(
            s,
            "{:<wn$} {:>wu$} {:>14} {:>10.4} {:>14}",
            p.channel,
            p.unit,
            crate::io::eng(p.max_abs, 7),
            p.t_s,
            crate::io::eng(p.final_value, 7)
        );
    }
}

/// The detection verdict and, where there is one, the limit-cycle amplitudes.
fn sim_detection(s: &mut String, r: &SimReport) {
    let d = &r.detection;
    if d.verdict == crate::detect::Verdict::Unexcited {
        let _ = writeln!(
            s,
            "\ndetection: none: the response is zero over the run (no initial disturbance, and no gust acts before it ends)"
        );
        return;
    }
    let _ = writeln!(
        s,
        "\ndetection: {} (sigma = {:+.4} 1/s{}{}{})",
        d.verdict.name(),
        d.growth_rate,
        if d.frequency > 0.0 {
            format!(", omega = {:.3} rad/s", d.frequency)
        } else {
            String::new()
        },
        d.onset_time
            .map_or(String::new(), |t| format!(", onset t = {t:.3} s")),
        d.time_to_double
            .map_or(String::new(), |t| format!(", doubles every {t:.3} s"))
    );
    if !d.amplitudes.is_empty() {
        let units: std::collections::HashMap<&str, &str> = r
            .peaks
            .iter()
            .map(|p| (p.channel.as_str(), p.unit.as_str()))
            .collect();
        let list: Vec<String> = d
            .amplitudes
            .iter()
            .map(|(c, a)| {
                format!(
                    "{c} {} {}",
                    crate::io::eng(*a, 5),
                    units.get(c.as_str()).copied().unwrap_or("")
                )
                .trim_end()
                .to_string()
            })
            .collect();
        let _ = writeln!(
            s,
            "limit-cycle amplitude (largest |value| over the last window): {}",
            list.join(", ")
        );
    }
}

pub fn validation_text(
    v: &crate::ident::validate::Validation,
    fs: Option<&crate::ident::validate::FlutterSearch>,
) -> String {
    let mut s = String::new();
    let ratio = v
        .speed_ratio
        .map_or(String::new(), |r| format!(" ({r:.4} {})", v.reference));
    let signals = if v.signals.len() > 6 {
        format!("{} signals", v.signals.len())
    } else {
        v.signals.join(", ")
    };
    let _ = writeln!(
        s,
        "free response at V = {:.2} {}{ratio}, ERA over {signals}: {} samples, t = {:.3} .. {:.3} s",
        v.speed,
        v.units.speed(),
        v.samples,
        v.window[0],
        v.window[1]
    );
    validation_table(&mut s, v);
    unchecked_roots(&mut s, v);
    let _ = writeln!(
        s,
        "{}",
        if v.pass {
            "PASS: the time domain confirms the eigenvalues"
        } else {
            "FAIL: the time domain disagrees with the eigenvalues"
        }
    );
    if let Some(f) = fs {
        flutter_search_line(&mut s, f, v.reference);
    }
    s
}

/// Each checked mode: its eigenvalue, the identified pole, the error against the tolerance.
fn validation_table(s: &mut String, v: &crate::ident::validate::Validation) {
    let w = v
        .modes
        .iter()
        .map(|m| m.label.len())
        .max()
        .unwrap_or(0)
        .max(9);
    let _ = writeln!(
        s,
        "{:<w$} {:>24} {:>24} {:>10} {:>8} {:>6}",
        "mode", "eigenvalue", "identified", "rel error", "tol", ""
    );
    for m in &v.modes {
        let _ = writeln!(
            s,
            "{:<w$} {:>24} {:>24} {:>10.2e} {:>8.0e} {:>6}",
            m.label,
            format!("{:.5} {:+.5}i", m.eigen.re, m.eigen.im),
            format!("{:.5} {:+.5}i", m.identified.re, m.identified.im),
            m.rel_error,
            m.tolerance,
            if m.pass { "pass" } else { "FAIL" }
        );
        if let Some(n) = &m.note {
            let _ = writeln!(s, "          note: {n}");
        }
    }
}

/// The roots not checked: not observable in the signals, or not identifiable from this
/// response.
fn unchecked_roots(s: &mut String, v: &crate::ident::validate::Validation) {
    if !v.unobservable.is_empty() {
        let list: Vec<String> = v
            .unobservable
            .iter()
            .map(|u| format!("{} {:.5} {:+.5}i", u.label, u.eigen.re, u.eigen.im))
            .collect();
        let _ = writeln!(
            s,
            "not observable in {} (not checked): {}",
            if v.signals.len() > 6 {
                "the signals"
            } else {
                "these signals"
            },
            list.join(", ")
        );
    }
    if !v.unidentifiable.is_empty() {
        let list: Vec<String> = v
            .unidentifiable
            .iter()
            .map(|u| match &u.not_separable_from {
                Some(o) => format!(
                    "{} {:.5} {:+.5}i (within 2 tol of {:.5} {:+.5}i)",
                    u.label, u.eigen.re, u.eigen.im, o.re, o.im
                ),
                None => format!(
                    "{} {:.5} {:+.5}i (predicted {:.0e})",
                    u.label, u.eigen.re, u.eigen.im, u.predicted_error
                ),
            })
            .collect();
        let _ = writeln!(
            s,
            "not identifiable from this response (not checked: a Cramer-Rao error above tolerance / {}, i.e. too weakly excited, faded or swamped; or within twice the tolerance of a better-determined root): {}",
            v.margin,
            list.join(", ")
        );
    }
}

/// The time-domain flutter search against the eigen analysis; speeds in `reference` units.
fn flutter_search_line(s: &mut String, f: &crate::ident::validate::FlutterSearch, reference: &str) {
    match (f.time_domain, f.eigen) {
        (Some(t), Some(e)) => {
            _ = writeln!(
                s,
                "flutter speed: time domain {:.5} {r} ({:.3} rad/s), eigen analysis {:.5} {r}, difference {:.1e} ({} runs)",
                t,
                f.time_domain_frequency.unwrap_or(0.0),
                e,
                f.rel_difference.unwrap_or(0.0),
                f.runs,
                r = reference
            )
        }
        (t, e) => {
            _ = writeln!(
                s,
                "flutter speed: time domain {t:?}, eigen analysis {e:?} ({} runs)",
                f.runs
            )
        }
    }
}

/// The side-by-side table of `compare`.
pub fn comparison_text(
    name: &str,
    c: &crate::analysis::compare::Comparison,
    units: Units,
) -> String {
    let mut s = String::new();
    let o = |x: Option<f64>, p: usize| x.map_or("-".to_string(), |v| format!("{v:.p$}"));
    let _ = writeln!(
        s,
        "{name}: V_DC = {:.2} {}, searched {} .. {} V_DC",
        c.v_dc,
        units.speed(),
        c.searched[0],
        c.searched[1]
    );
    let _ = writeln!(
        s,
        "{:<40} {:<22} {:>9} {:>10} {:>8} {:>8} {:>9}  critical",
        "theory", "method", "V_F/V_DC", "w_F [r/s]", "k", "k paper", "V_DA/V_DC"
    );
    for r in &c.rows {
        let _ = writeln!(
            s,
            "{:<40} {:<22} {:>9} {:>10} {:>8} {:>8} {:>9}  {}",
            r.theory,
            r.method,
            o(r.flutter_speed_ratio, 4),
            o(r.flutter_frequency, 2),
            o(r.reduced_frequency, 4),
            o(r.reduced_frequency_paper, 4),
            o(r.divergence_speed_ratio, 4),
            r.critical.words()
        );
    }
    let pct = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:+.1}%", 100.0 * v));
    let _ = writeln!(
        s,
        "flutter speed against quasi-steady: lag states {}, p-k (Theodorsen) {}",
        pct(c.shift_state_space),
        pct(c.shift_pk)
    );
    let _ = writeln!(
        s,
        "k = omega b l / (V cos Lambda) is the normal-flow reduced frequency C(k) takes; the paper quotes omega b l / V. p-k divergence: at k = 0, C = 1, the quasi-steady value."
    );
    s
}

/// The p-k crossings.
pub fn pk_text(
    name: &str,
    p: &crate::analysis::pk::PkResult,
    units: Units,
    unsteady: bool,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{name}: p-k with {}, V_DC = {:.2} {}, searched {} .. {} V_DC",
        if unsteady {
            "Theodorsen's C(k)"
        } else {
            "C(k) = 1 (quasi-steady)"
        },
        p.v_dc,
        units.speed(),
        p.searched[0],
        p.searched[1]
    );
    for f in &p.flutter {
        let _ = writeln!(
            s,
            "flutter {}: V = {:.6} V_DC ({:.2} {}), omega = {:.4} rad/s, k = {:.5} (normal flow; paper's omega b l / V: {:.5}), C(k) = {:.4} {:+.4}i, mode {}",
            if f.onset {
                "onset"
            } else {
                "end (restabilizes)"
            },
            f.speed_ratio,
            f.speed,
            units.speed(),
            f.frequency,
            f.reduced_frequency,
            f.reduced_frequency_paper,
            f.c_re,
            f.c_im,
            f.mode
        );
    }
    if p.flutter.is_empty() {
        let _ = writeln!(s, "no flutter crossing in the range");
    }
    s
}

/// The three theories' flutter and divergence speeds (V / V_DC) at each point of a sweep.
pub fn comparison_sweep_text(
    r: &crate::sweep::SweepResult<crate::analysis::compare::Comparison>,
) -> String {
    use std::fmt::Write as _;
    let mut s = format!(
        "{}: flutter and divergence onset V / V_DC by theory against {}\n",
        r.scenario, r.spec.axis.key
    );
    let cell = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |v| format!("{v:.4}"));
    let _ = writeln!(
        s,
        "{:>10}  {:>9} {:>9} {:>9}  {:>9} {:>9}  {:>9}  {:>21} {:>21}",
        r.spec.axis.key.rsplit('.').next().unwrap_or(""),
        "V_F qs",
        "V_F ss",
        "V_F p-k",
        "V_D qs",
        "V_D ss",
        "shift ss",
        "critical qs",
        "critical ss"
    );
    for p in &r.points {
        match &p.result {
            Ok(c) => {
                let (q, u, k) = (&c.rows[0], &c.rows[1], &c.rows[2]);
                let shift = c
                    .shift_state_space
                    .map_or_else(|| "-".to_string(), |x| format!("{:+.2}%", 100.0 * x));
                let _ = writeln!(
                    s,
                    "{:>10}  {:>9} {:>9} {:>9}  {:>9} {:>9}  {:>9}  {:>21} {:>21}",
                    crate::io::short_number(p.value),
                    cell(q.flutter_speed_ratio),
                    cell(u.flutter_speed_ratio),
                    cell(k.flutter_speed_ratio),
                    cell(q.divergence_speed_ratio),
                    cell(u.divergence_speed_ratio),
                    shift,
                    q.critical.words(),
                    u.critical.words()
                );
            }
            Err(e) => {
                let _ = writeln!(s, "{:>10}  error: {e}", crate::io::short_number(p.value));
            }
        }
    }
    s.push_str("qs: quasi-steady C(k) = 1; ss: lag-state eigenvalues (unsteady); p-k: Theodorsen C(k); shift: (V_F ss - V_F qs) / V_F qs\n");
    s
}

/// An identified mode beside the nearest eigenvalue of a scenario.
#[derive(Debug, Clone, serde::Serialize)]
pub struct IdPair {
    pub frequency: f64,
    pub damping_ratio: f64,
    pub label: String,
    pub eigen_frequency: f64,
    pub eigen_damping_ratio: f64,
    /// (identified - eigen) / eigen
    pub frequency_error: f64,
    /// identified - eigen
    pub damping_error: f64,
}

/// Pairs each identified mode with the nearest oscillatory eigenvalue (upper half-plane).
pub fn identify_pairs(
    id: &crate::ident::modal::Identification,
    roots: &[crate::analysis::general::Root],
) -> Vec<IdPair> {
    crate::ident::modal::nearest_roots(&id.modes, roots)
        .into_iter()
        .map(|(m, r)| IdPair {
            frequency: m.frequency,
            damping_ratio: m.damping_ratio,
            label: r.label.clone(),
            eigen_frequency: r.lambda.im,
            eigen_damping_ratio: r.damping_ratio(),
            frequency_error: (m.frequency - r.lambda.im) / r.lambda.im,
            damping_error: m.damping_ratio - r.damping_ratio(),
        })
        .collect()
}

/// `identify --json`: the identification and, given eigenvalues (`against`), each identified
/// mode paired with the nearest ([`identify_pairs`]).
pub fn identify_json(
    id: &crate::ident::modal::Identification,
    roots: Option<&[crate::analysis::general::Root]>,
) -> Result<Value, Error> {
    let mut v = serde_json::to_value(id).map_err(|e| Error::Output(e.to_string()))?;
    if let Some(roots) = roots {
        let pairs = serde_json::to_value(identify_pairs(id, roots));
        v["against"] = pairs.map_err(|e| Error::Output(e.to_string()))?;
    }
    Ok(v)
}

pub fn identify_text(
    name: &str,
    id: &crate::ident::modal::Identification,
    roots: Option<&[crate::analysis::general::Root]>,
) -> String {
    use std::fmt::Write as _;
    let method = match id.method {
        crate::ident::modal::Method::Era => "ERA",
        crate::ident::modal::Method::NextEra => "NExT-ERA",
    };
    let mut s = format!(
        "{name}: {method} on {} channel(s) ({}), {} sample(s) averaged into one, dt = {} s, window {} {}\n",
        id.channels.len(),
        id.channels.join(", "),
        id.decimated,
        (id.dt * 1e9).round() / 1e9,
        id.window,
        if id.method == crate::ident::modal::Method::Era {
            "samples"
        } else {
            "lags"
        }
    );
    if let Some(note) = &id.note {
        let _ = writeln!(s, "{note}");
    }
    if id.modes.is_empty() {
        if id.note.is_none() {
            s.push_str("no mode stayed stable over the orders of the stabilization diagram\n");
        }
        return s;
    }
    identified_modes_table(&mut s, id);
    if id.modes.iter().any(|m| m.floor.is_some()) {
        s.push_str("the record's information floor (Cramer-Rao, one mode under white noise; NExT-ERA scatters ~2.3x it):\n");
        for m in &id.modes {
            if let Some((fw, fz)) = m.floor {
                let _ = writeln!(
                    s,
                    "{:>12.4}  omega +-{:.2}%  zeta +-{:.1}%",
                    m.frequency,
                    100.0 * fw / m.frequency,
                    100.0 * fz / m.damping_ratio
                );
            }
        }
    }
    if id.modes.iter().any(|m| m.segments.is_some()) {
        segment_spread_table(&mut s, id);
    }
    if let Some(roots) = roots {
        eigen_comparison_table(&mut s, id, roots);
    }
    s
}

/// The identified modes: frequency, damping and their spreads over orders, stability, amplitude
/// and shape.
fn identified_modes_table(s: &mut String, id: &crate::ident::modal::Identification) {
    let _ = writeln!(
        s,
        "{:>12} {:>9} {:>10} {:>9} {:>10} {:>12} {:>7} {:>9}  shape |.|@deg",
        "omega rad/s", "+-", "zeta", "+-", "f Hz", "sigma 1/s", "stable", "amplitude"
    );
    for m in &id.modes {
        let shape: Vec<String> = m
            .shape
            .iter()
            .map(|(a, p)| format!("{a:.3}@{p:.0}"))
            .collect();
        let _ = writeln!(
            s,
            "{:>12.4} {:>9.2e} {:>10.5} {:>9.2e} {:>10.4} {:>12.5} {:>7} {:>9.3}  {}",
            m.frequency,
            m.frequency_spread,
            m.damping_ratio,
            m.damping_spread,
            m.frequency_hz,
            m.sigma,
            m.stable_orders,
            m.amplitude,
            shape.join(" ")
        );
    }
    s.push_str("+-: standard deviation over the orders where the mode is stable\n");
}

/// The spread of each mode over data segments.
fn segment_spread_table(s: &mut String, id: &crate::ident::modal::Identification) {
    let _ = writeln!(
        s,
        "over data segments:\n{:>12} {:>10} {:>12} {:>12}",
        "omega rad/s", "found", "std omega", "std zeta"
    );
    for m in &id.modes {
        if let Some(g) = &m.segments {
            let _ = writeln!(
                s,
                "{:>12.4} {:>10} {:>12} {:>12}",
                m.frequency,
                format!("{}/{}", g.found, g.segments),
                crate::io::eng(g.frequency_std, 4),
                crate::io::eng(g.damping_std, 4)
            );
        }
    }
}

/// Each identified mode against the nearest eigenvalue.
fn eigen_comparison_table(
    s: &mut String,
    id: &crate::ident::modal::Identification,
    roots: &[crate::analysis::general::Root],
) {
    s.push_str("against the eigenvalues:\n");
    let _ = writeln!(
        s,
        "{:>12} {:>10} {:>10} {:>12} {:>10} {:>12} {:>10}",
        "mode", "omega", "zeta", "eigen omega", "eigen zeta", "d omega", "d zeta"
    );
    for p in identify_pairs(id, roots) {
        let _ = writeln!(
            s,
            "{:>12} {:>10.4} {:>10.5} {:>12.4} {:>10.5} {:>+11.3}% {:>+10.5}",
            p.label,
            p.frequency,
            p.damping_ratio,
            p.eigen_frequency,
            p.eigen_damping_ratio,
            100.0 * p.frequency_error,
            p.damping_error
        );
    }
}

pub fn flight_test_text(p: &crate::ident::flight_test::Programme) -> String {
    use std::fmt::Write as _;
    let mut s = match p.turbulence {
        None => format!(
            "{}: subcritical flight test ({} s free decays, ERA{})\n",
            p.scenario,
            p.duration_s,
            p.excitation.as_ref().map_or(String::new(), |e| format!(
                "; the scenario excites nothing, so each decay starts from {e}"
            ))
        ),
        Some(sigma) => format!(
            "{}: subcritical flight test ({} s of Dryden turbulence, sigma {sigma}, NExT-ERA)\n",
            p.scenario, p.duration_s
        ),
    };
    flight_test_table(&mut s, p);
    if p.modes.iter().any(String::is_empty) {
        let _ = writeln!(
            s,
            "flutter speed V_F / V_ref not predicted: the test points do not give two modes paired \
             with eigenvalues (longer or less noisy runs, or more speeds, may)"
        );
        let _ = writeln!(
            s,
            "  eigen analysis: {}",
            p.eigen
                .map_or_else(|| "-".to_string(), |v| format!("{v:.4}"))
        );
        return s;
    }
    flight_test_prediction(&mut s, p);
    s
}

/// The identified modes per test point, and the note on unpaired ones.
fn flight_test_table(s: &mut String, p: &crate::ident::flight_test::Programme) {
    let _ = writeln!(
        s,
        "{:>8}  {:>10} {:>10} {:>10} {:>10} {:>10}",
        "V/V_ref", "mode", "omega", "zeta", "eigen zeta", "sigma"
    );
    for pt in &p.points {
        for (label, m, ez, _) in &pt.modes {
            let _ = writeln!(
                s,
                "{:>8.4}  {:>10} {:>10.4} {:>10.5} {:>10.5} {:>10.4}",
                pt.speed_ratio, label, m.frequency, m.damping_ratio, ez, m.sigma
            );
        }
        for (w, z, sigma) in &pt.unpaired {
            let _ = writeln!(
                s,
                "{:>8.4}  {:>10} {:>10.4} {:>10.5} {:>10} {:>10.4}",
                pt.speed_ratio, "unpaired", w, z, "-", sigma
            );
        }
    }
    if p.points.iter().any(|pt| !pt.unpaired.is_empty()) {
        let _ = writeln!(
            s,
            "unpaired: identified, but no eigenvalue within {:.0}% in frequency (not used below)",
            100.0 * crate::ident::flight_test::PAIR_TOLERANCE
        );
    }
}

/// The flutter speed predicted from the test points, by both methods, against the eigen value.
fn flight_test_prediction(s: &mut String, p: &crate::ident::flight_test::Programme) {
    let v = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |v| format!("{v:.4}"));
    let sd = |x: Option<f64>| x.map_or_else(String::new, |v| format!(" +- {v:.4}"));
    let err = |x: Option<f64>| match (x, p.eigen) {
        (Some(a), Some(b)) => format!(" ({:+.2}% against the eigen value)", 100.0 * (a - b) / b),
        _ => String::new(),
    };
    let _ = writeln!(
        s,
        "flutter speed V_F / V_ref predicted from the test points ({} and {}):",
        p.modes[0], p.modes[1]
    );
    let fit = |d: Option<usize>| {
        if d == Some(1) {
            "linear (the quadratic has no root)"
        } else {
            "quadratic"
        }
    };
    let _ = writeln!(
        s,
        "  damping extrapolation (sigma of {} {} in V): {}{}{}",
        p.modes[0],
        fit(p.damping_extrapolation_degree),
        v(p.damping_extrapolation),
        sd(p.damping_extrapolation_sd),
        err(p.damping_extrapolation)
    );
    let _ = writeln!(
        s,
        "  Zimmerman-Weissenburger flutter margin ({} in q): {}{}{}",
        fit(p.flutter_margin_degree),
        v(p.flutter_margin),
        sd(p.flutter_margin_sd),
        err(p.flutter_margin)
    );
    if p.damping_extrapolation_sd.is_some() || p.flutter_margin_sd.is_some() {
        s.push_str("  +-: one standard deviation from the fit's residuals (delta method)\n");
    }
    let _ = writeln!(s, "  eigen analysis: {}", v(p.eigen));
}

/// The `turbulence` table: A-bar, N0, RMS and the design load per output.
pub fn turbulence_text(
    scenario: &str,
    units: crate::units::Units,
    r: &crate::analysis::turbulence::TurbulenceResult,
) -> String {
    use std::fmt::Write as _;
    let w = name_width(r.outputs.iter().map(|o| o.name.as_str()), 16);
    let mut s = format!(
        "{}: {} turbulence{}, sigma_w = {} {}, L = {} {}, V = {:.2} {}\n",
        scenario,
        r.spectrum.name(),
        r.source
            .as_ref()
            .map_or(String::new(), |s| format!(" ({s})")),
        r.sigma,
        units.speed(),
        r.scale_length,
        units.length(),
        r.speed,
        units.speed()
    );
    let _ = writeln!(
        s,
        "{:>w$} {:>8} {:>14} {:>10} {:>14} {:>14}",
        "output", "unit", "A-bar", "N0 Hz", "RMS", "U_sigma A-bar"
    );
    for o in &r.outputs {
        match (o.a_bar, o.n0, o.rms) {
            (Some(a), Some(n0), Some(rms)) => {
                let design = o
                    .design_load
                    .map_or_else(|| "-".to_string(), |d| crate::io::eng(d, 7));
                let _ = writeln!(
                    s,
                    "{:>w$} {:>8} {:>14} {:>10.4} {:>14} {:>14}",
                    o.name,
                    o.unit,
                    crate::io::eng(a, 7),
                    n0,
                    crate::io::eng(rms, 7),
                    design
                );
            }
            _ => {
                let _ = writeln!(
                    s,
                    "{:>w$} {:>8}   drifts (a rigid-body displacement: no RMS)",
                    o.name, o.unit
                );
            }
        }
    }
    s.push_str(
        "A-bar: output RMS per unit RMS gust velocity; N0: mean rate of zero up-crossings\n",
    );
    if let Some(d) = &r.design {
        let _ = writeln!(
            s,
            "design load P = P_1g +- U_sigma A-bar, U_sigma = {:.4} {} TAS ({})",
            d.u_sigma,
            units.speed(),
            d.source
        );
    }
    s
}

/// The width of a right-aligned name column: the longest name, at least `min`.
fn name_width<'a>(names: impl Iterator<Item = &'a str>, min: usize) -> usize {
    names.map(str::len).max().unwrap_or(0).max(min)
}

pub fn gust_loads_text(
    r: &crate::sim::gust_loads::TunedGust,
    units: crate::units::Units,
) -> String {
    use std::fmt::Write as _;
    let nw = name_width(r.worst.iter().map(|w| w.channel.as_str()), 20);
    let mut s = format!(
        "{}: tuned discrete gust (CS-25.341(a), F_g = {}), {} gradients {} .. {} {}\n",
        r.scenario,
        r.fg,
        r.runs.len(),
        r.runs.first().map_or(0.0, |x| x.gradient),
        r.runs.last().map_or(0.0, |x| x.gradient),
        units.length()
    );
    let _ = writeln!(
        s,
        "{:>nw$} {:>10} {:>14} {:>10}",
        "channel", "unit", "worst |peak|", "at H"
    );
    for w in &r.worst {
        let _ = writeln!(
            s,
            "{:>nw$} {:>10} {:>14} {:>10.1}{}",
            w.channel,
            w.unit,
            crate::io::eng(w.peak, 7),
            w.gradient,
            if w.at_range_end { "  (range end)" } else { "" }
        );
    }
    s.push_str(
        "up gusts from rest; a down gust gives the negated response (linear), so the same |peak|\n",
    );
    s
}

/// `flexfly gust-loads --alleviation`: per channel both loops have, the worst |peak| with the
/// loop closed and open, the reduction and the gradients giving them.
pub fn alleviation_text(
    a: &crate::sim::gust_loads::Alleviation,
    units: crate::units::Units,
) -> String {
    use std::fmt::Write as _;
    let r = &a.closed;
    let nw = name_width(a.channels.iter().map(|w| w.channel.as_str()), 20);
    let len = units.length();
    let mut s = format!(
        "{}: gust-load alleviation, the tuned discrete gust (CS-25.341(a), F_g = {}) with the control loop closed and open, {} gradients {} .. {} {len}\n",
        r.scenario,
        r.fg,
        r.runs.len(),
        r.runs.first().map_or(0.0, |x| x.gradient),
        r.runs.last().map_or(0.0, |x| x.gradient),
    );
    let _ = writeln!(
        s,
        "{:>nw$} {:>10} {:>14} {:>10} {:>14} {:>10} {:>10}",
        "channel",
        "unit",
        "closed |peak|",
        format!("at H [{len}]"),
        "open |peak|",
        format!("at H [{len}]"),
        "reduction"
    );
    for c in &a.channels {
        let _ = writeln!(
            s,
            "{:>nw$} {:>10} {:>14} {:>10.1} {:>14} {:>10.1} {:>10}",
            c.channel,
            c.unit,
            crate::io::eng(c.closed_peak, 7),
            c.closed_gradient,
            crate::io::eng(c.open_peak, 7),
            c.open_gradient,
            c.reduction_percent
                .map_or("-".to_string(), |p| format!("{p:+.1} %"))
        );
    }
    s.push_str(
        "reduction: 100 (1 - closed / open); negative where the loop raises the load. Each loop's worst peak is searched over H on its own\n",
    );
    s
}

/// `flexfly turbulence --alleviation`: per output both loops have, A-bar and N0 with the loop
/// closed and open and the RMS reduction.
pub fn turbulence_alleviation_text(
    name: &str,
    units: Units,
    a: &crate::sim::turbulence::Alleviation,
) -> String {
    use std::fmt::Write as _;
    let c = &a.closed;
    let nw = name_width(a.outputs.iter().map(|o| o.name.as_str()), 20);
    let mut s = format!(
        "{name}: gust-load alleviation in {} turbulence, sigma_w = {} {}, L = {} {}, the control loop closed and open\n",
        c.spectrum.name(),
        crate::io::short_number(c.sigma),
        units.speed(),
        crate::io::short_number(c.scale_length),
        units.length(),
    );
    if let Some(src) = &c.source {
        let _ = writeln!(s, "turbulence: {src}");
    }
    let _ = writeln!(
        s,
        "{:>nw$} {:>10} {:>14} {:>14} {:>10} {:>9} {:>9}",
        "output", "unit", "A-bar closed", "A-bar open", "reduction", "N0 closed", "N0 open"
    );
    let opt = |x: Option<f64>| x.map_or("-".to_string(), |v| crate::io::eng(v, 7));
    let hz = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.4}"));
    for o in &a.outputs {
        let _ = writeln!(
            s,
            "{:>nw$} {:>10} {:>14} {:>14} {:>10} {:>9} {:>9}",
            o.name,
            o.unit,
            opt(o.closed_a_bar),
            opt(o.open_a_bar),
            o.reduction_percent
                .map_or("-".to_string(), |p| format!("{p:+.1} %")),
            hz(o.closed_n0),
            hz(o.open_n0)
        );
    }
    s.push_str("A-bar: RMS per unit RMS gust [unit per (ft/s | m/s)]; reduction: 100 (1 - closed / open), the RMS and design-load reduction, negative where the loop raises it; '-' for an output that drifts\n");
    s
}

/// The JSON of `turbulence --monte-carlo` (also one shard's, and `merge`'s): the set, the
/// per-run mean squares, and per output the Monte Carlo RMS and interval beside the PSD RMS of
/// the exact spectrum and of the simulated shaping filter.
pub fn monte_carlo_json(
    scenario: &str,
    psd: &crate::analysis::turbulence::TurbulenceResult,
    filter: &crate::analysis::turbulence::TurbulenceResult,
    mc: &crate::sim::monte_carlo::McResult,
    opts: &crate::sim::monte_carlo::Options,
) -> serde_json::Value {
    let rms: Vec<(Option<f64>, Option<f64>)> = psd
        .outputs
        .iter()
        .zip(&filter.outputs)
        .map(|(p, f)| (p.rms, f.rms))
        .collect();
    let outputs = monte_carlo_rows(&mc.outputs, &rms);
    serde_json::json!({
        "scenario": scenario,
        "spectrum": psd.spectrum, "sigma": psd.sigma, "scale_length": psd.scale_length, "speed": psd.speed,
        "source": psd.source,
        "seed": opts.seed, "runs_total": opts.runs, "duration_s": opts.duration_s, "settle_s": opts.settle_s,
        "shard": format!("{}/{}", opts.shard.index, opts.shard.count),
        "monte_carlo": { "runs": mc.runs, "outputs": outputs, "per_run": mc.per_run },
    })
}

/// Per output: the Monte Carlo RMS and interval, the (exact-spectrum, filter) PSD RMS beside it,
/// and whether the interval holds the filter's (None for a drifting output).
fn monte_carlo_rows(
    mc: &[crate::sim::monte_carlo::OutputRms],
    rms: &[(Option<f64>, Option<f64>)],
) -> Vec<serde_json::Value> {
    mc.iter()
        .zip(rms)
        .map(|(m, (p, f))| {
            serde_json::json!({
                "name": m.name, "unit": m.unit, "rms": m.rms, "ci_low": m.ci_low, "ci_high": m.ci_high,
                "psd_rms": p, "filter_rms": f,
                "inside": f.map(|r| m.ci_low <= r && r <= m.ci_high),
            })
        })
        .collect()
}

/// `turbulence --json`: the frequency-domain loads, or with a Monte Carlo set its document
/// ([`monte_carlo_json`]).
pub fn turbulence_json(
    scenario: &str,
    loads: &crate::sim::turbulence::TurbulenceLoads,
) -> Result<Value, Error> {
    Ok(match &loads.monte_carlo {
        Some(mc) => monte_carlo_json(scenario, &loads.psd, &mc.filter, &mc.runs, &mc.options),
        None => serde_json::to_value(&loads.psd).map_err(|e| Error::Output(e.to_string()))?,
    })
}

/// Joins `turbulence --monte-carlo --shard` JSON documents of one set.
pub fn merge_monte_carlo(docs: &[(String, serde_json::Value)]) -> Result<serde_json::Value, Error> {
    use crate::sim::monte_carlo::{self, Runs};
    let (first_name, first) = &docs[0];
    let mut parts = Vec::new();
    for (name, d) in docs {
        for k in [
            "scenario",
            "spectrum",
            "sigma",
            "scale_length",
            "speed",
            "seed",
            "runs_total",
            "duration_s",
            "settle_s",
        ] {
            if d[k] != first[k] {
                return Err(Error::BadData {
                    file: name.into(),
                    what: format!(
                        "`{k}` is {} but {} in {first_name}: not shards of one Monte Carlo set",
                        d[k], first[k]
                    ),
                });
            }
        }
        let runs: Runs =
            serde_json::from_value(d["monte_carlo"]["per_run"].clone()).map_err(|e| {
                Error::BadData {
                    file: name.into(),
                    what: format!("expected `monte_carlo.per_run` of a Monte Carlo shard: {e}"),
                }
            })?;
        parts.push((name.clone(), runs));
    }
    let all = monte_carlo::merge(&parts)?;
    let outs = first["monte_carlo"]["outputs"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    let names: Vec<(String, String)> = outs
        .iter()
        .map(|o| {
            (
                o["name"].as_str().unwrap_or("").to_string(),
                o["unit"].as_str().unwrap_or("").to_string(),
            )
        })
        .collect();
    if names.len() != all.mean_square.len() {
        return Err(Error::BadData {
            file: first_name.into(),
            what: "expected one output row per mean square".into(),
        });
    }
    let mc = monte_carlo::summarize(&names, all);
    let rms: Vec<(Option<f64>, Option<f64>)> = outs
        .iter()
        .map(|o| (o["psd_rms"].as_f64(), o["filter_rms"].as_f64()))
        .collect();
    let outputs = monte_carlo_rows(&mc.outputs, &rms);
    let mut doc = first.clone();
    doc["shard"] = serde_json::json!(format!("merged from {} files", docs.len()));
    doc["monte_carlo"] =
        serde_json::json!({ "runs": mc.runs, "outputs": outputs, "per_run": mc.per_run });
    Ok(doc)
}

pub fn monte_carlo_text(doc: &serde_json::Value) -> String {
    let mc = &doc["monte_carlo"];
    let mut s = format!(
        "{}: {} turbulence, sigma_w = {}, L = {}, V = {:.2}; {} Monte Carlo runs of {} s (after {} s settling), seeds from {}\n",
        doc["scenario"].as_str().unwrap_or(""),
        doc["spectrum"].as_str().unwrap_or(""),
        doc["sigma"],
        doc["scale_length"],
        doc["speed"].as_f64().unwrap_or(f64::NAN),
        mc["runs"],
        doc["duration_s"],
        doc["settle_s"],
        doc["seed"]
    );
    let w = name_width(
        mc["outputs"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|o| o["name"].as_str().unwrap_or("")),
        16,
    );
    let _ = writeln!(
        s,
        "{:>w$} {:>8} {:>13} {:>13} {:>13} {:>29} {:>7}",
        "output", "unit", "PSD RMS", "filter RMS", "MC RMS", "95 % interval", "inside"
    );
    for o in mc["outputs"].as_array().into_iter().flatten() {
        let (name, unit) = (
            o["name"].as_str().unwrap_or(""),
            o["unit"].as_str().unwrap_or(""),
        );
        match (o["psd_rms"].as_f64(), o["filter_rms"].as_f64()) {
            (Some(p), Some(f)) => {
                let (lo, hi) = (
                    o["ci_low"].as_f64().unwrap_or(f64::NAN),
                    o["ci_high"].as_f64().unwrap_or(f64::NAN),
                );
                let inside = if o["inside"].as_bool() == Some(true) {
                    "yes"
                } else {
                    "NO"
                };
                let _ = writeln!(
                    s,
                    "{name:>w$} {unit:>8} {p:>13.5e} {f:>13.5e} {:>13.5e} [{lo:>12.5e}, {hi:>12.5e}] {inside:>7}",
                    o["rms"].as_f64().unwrap_or(f64::NAN)
                );
            }
            _ => {
                let _ = writeln!(
                    s,
                    "{name:>w$} {unit:>8}   drifts (a rigid-body displacement: no RMS)"
                );
            }
        }
    }
    s.push_str("PSD RMS: the exact spectrum; filter RMS: the spectrum of the simulated shaping filter (for von Karman its rational approximation), which the Monte Carlo RMS estimates\n");
    s
}

/// `flexfly margins`: per surface and speed, the gain margins (up, down), the phase margin, the
/// crossover frequencies and whether MIL-F-9490D's requirement at that speed is met.
pub fn margins_table(name: &str, s: &crate::analysis::margins::MarginStudy) -> String {
    use std::fmt::Write as _;
    let r = s.reference_speed.unwrap_or(1.0);
    let sym = &s.reference_symbol;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{name}: loop margins, the loop broken at each actuator input (every other loop closed)"
    );
    margins_requirement(&mut t, s);
    let w = name_width(s.points.iter().map(|p| p.margins.surface.as_str()), 8);
    let _ = writeln!(
        t,
        "\n{:<w$} {:>8} {:>10} {:>19} {:>19} {:>19} {:>9} {:>6} {:>27}",
        "surface",
        format!("V/{sym}"),
        format!("V [{}]", s.speed_unit),
        "GM up [dB] @ rad/s",
        "GM down [dB] @ rad/s",
        "PM [deg] @ rad/s",
        "unstable",
        "meets",
        "disk: +-dB +-deg @ rad/s"
    );
    let disk = |m: &crate::analysis::margins::Margins| match m.disk {
        Some(d) => format!(
            "{:>7} {:>6.2} @ {:>8.3}",
            d.gain_margin_db
                .map_or("inf".to_string(), |g| format!("{g:.2}")),
            d.phase_margin_deg,
            d.omega
        ),
        None if !m.closed_loop_stable => format!("{:>27}", "closed loop unstable"),
        None => format!("{:>27}", "none"),
    };
    let cell = |x: Option<(f64, f64)>| match x {
        Some((m, w)) => format!("{m:>8.2} @ {w:>8.3}"),
        None => format!("{:>19}", "none"),
    };
    for p in &s.points {
        let m = &p.margins;
        let at = |v: Option<f64>, list: &[crate::analysis::margins::Crossing]| {
            v.and_then(|v| list.iter().find(|c| c.margin == v).map(|c| (v, c.omega)))
        };
        let _ = writeln!(
            t,
            "{:<w$} {:>8.4} {:>10.2} {} {} {} {:>9} {:>6} {}",
            m.surface,
            m.speed / r,
            m.speed,
            cell(at(p.gain_margin_up_db, &m.gain_crossings)),
            cell(at(p.gain_margin_down_db, &m.gain_crossings)),
            cell(at(p.phase_margin_deg, &m.phase_crossings)),
            m.open_loop_unstable,
            if p.meets { "yes" } else { "NO" },
            disk(m)
        );
    }
    let failing: Vec<String> = s
        .points
        .iter()
        .filter(|p| !p.meets)
        .map(|p| format!("{} at {:.4} {sym}", p.margins.surface, p.margins.speed / r))
        .collect();
    let _ = writeln!(
        t,
        "\n{}",
        if failing.is_empty() {
            "every loop meets the requirement at every speed listed".to_string()
        } else {
            format!("below the requirement: {}", failing.join(", "))
        }
    );
    let _ = writeln!(
        t,
        "'unstable' counts the roots with Re s > 0 of the loop broken there: the closed loop is stable when the Nyquist plot of L encircles -1 that many times counter-clockwise"
    );
    let _ = writeln!(
        t,
        "'disk': the balanced disk margin, a = 1/max|S - T|/2: the loop stays stable for a gain change of up to +-dB alone, a phase change of up to +-deg alone, or any mix inside that disk"
    );
    t
}

/// `flexfly margins --response`: L(j omega) of each surface's broken loop at each speed, one
/// row per frequency (written atomically): surface, V [ft/s | m/s], V / V_ref, omega [rad/s],
/// Re L, Im L, |L| [dB], arg L [deg] in (-180, 180]. Needs the study's responses
/// ([`crate::analysis::margins::MarginOptions::keep_response`]).
pub fn write_margins_response(
    s: &crate::analysis::margins::MarginStudy,
    path: &std::path::Path,
) -> Result<(), Error> {
    let r = s.reference_speed.unwrap_or(1.0);
    crate::io::write_atomic(path, |w| {
        let mut c = csv::Writer::from_writer(w);
        c.write_record([
            "surface".to_string(),
            format!("speed_{}", s.speed_unit.replace('/', "_per_")),
            format!("speed_ratio_{}", s.reference_symbol),
            "omega_rad_s".into(),
            "re".into(),
            "im".into(),
            "magnitude_db".into(),
            "phase_deg".into(),
        ])?;
        for p in &s.points {
            let m = &p.margins;
            for (w, l) in m.response.iter().flatten() {
                c.write_record([
                    m.surface.clone(),
                    format!("{:?}", m.speed),
                    format!("{:?}", m.speed / r),
                    format!("{w:?}"),
                    format!("{:?}", l.re),
                    format!("{:?}", l.im),
                    format!("{:?}", 20.0 * l.norm().log10()),
                    format!("{:?}", l.arg().to_degrees()),
                ])?;
            }
        }
        c.flush()
    })
}

/// The MIL-F-9490D requirement line: the margins below and above the limit speed, if any.
fn margins_requirement(t: &mut String, s: &crate::analysis::margins::MarginStudy) {
    let r = s.reference_speed.unwrap_or(1.0);
    let sym = &s.reference_symbol;
    if s.limit_speed.is_finite() {
        let _ = writeln!(
            t,
            "requirement (MIL-F-9490D): +-6 dB and +-45 deg up to V_L = {:.2} {} ({:.4} {sym}, {}), +-3 dB and +-30 deg above",
            s.limit_speed,
            s.speed_unit,
            s.limit_speed / r,
            s.limit_speed_source
        );
    } else {
        let _ = writeln!(
            t,
            "requirement (MIL-F-9490D): +-6 dB and +-45 deg at every speed (no limit speed: {})",
            s.limit_speed_source
        );
    }
}
