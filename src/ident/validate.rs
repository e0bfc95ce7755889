//! Time-domain validation of the eigen analysis: modes identified (ERA) from simulated free
//! responses, compared root by root; the flutter speed bracketed from time-domain runs alone.

use serde::Serialize;

use crate::eigen::C64;
use crate::error::{Error, NumericError};
use crate::model::SpeedSpec;
use crate::scenario::Scenario;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidateOptions {
    /// Pass/fail tolerance on |s_id - s_eig| / |s_eig|, default 1e-3.
    pub tolerance: f64,
    /// Relaxed tolerance for modes that decay below the noise floor within the window, default 1e-2.
    pub faded_tolerance: f64,
    /// Identification window [s], default 2.
    pub window_s: f64,
    /// How far below its tolerance a root's predicted identification error must lie for the
    /// root to be checked, default 30 (0: check every root, also those within twice their
    /// tolerance of a better-determined one). The prediction is the Cramer-Rao
    /// bound for this response with noise at the validate runs' integration error (rtol 1e-11);
    /// a root the response cannot show that well (too weakly excited, faded, or too close to a
    /// stronger neighbour) is listed as not identifiable, not graded. Only where the response's
    /// modal makeup is known (model files and lag states).
    pub margin: f64,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            tolerance: 1e-3,
            faded_tolerance: 1e-2,
            window_s: 2.0,
            margin: 30.0,
        }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Complex {
    pub re: f64,
    pub im: f64,
}

impl From<C64> for Complex {
    fn from(c: C64) -> Self {
        Complex { re: c.re, im: c.im }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModeCheck {
    /// The root's name (`pitch`, `bending`; a DOF name or `lag` for model files).
    pub label: String,
    pub eigen: Complex,
    pub identified: Complex,
    pub rel_error: f64,
    pub tolerance: f64,
    pub pass: bool,
    /// Why a relaxed tolerance applies, if it does.
    pub note: Option<String>,
    /// The Cramer-Rao bound on rel_error for this response, where known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predicted_error: Option<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Validation {
    pub pass: bool,
    pub speed: f64,
    /// V over the reference speed (V_DC for the paper aircraft; None: the model has none).
    pub speed_ratio: Option<f64>,
    pub units: crate::units::Units,
    /// Start and end of the identification window [s].
    pub window: [f64; 2],
    pub samples: usize,
    /// The signals ERA identified from.
    pub signals: Vec<String>,
    /// What speed_ratio divides by (`V_DC`, `V_ref`).
    #[serde(skip)]
    pub reference: &'static str,
    pub modes: Vec<ModeCheck>,
    /// Roots the identified signals cannot show (not checked).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unobservable: Vec<Unobserved>,
    /// Roots the free response cannot show well enough to check (see `ValidateOptions::margin`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unidentifiable: Vec<Unidentifiable>,
    /// The margin the roots were held to.
    #[serde(skip)]
    pub margin: f64,
}

/// A root whose predicted identification error from this response exceeds its tolerance over
/// the margin: the disturbance hardly excites it, it fades before the window, or a stronger
/// root next to it hides it.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Unidentifiable {
    pub label: String,
    pub eigen: Complex,
    pub predicted_error: f64,
    pub tolerance: f64,
    /// A better-determined root closer than twice the tolerance: at this tolerance an
    /// identified pole could belong to either, and ERA merges such pairs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub not_separable_from: Option<Complex>,
}

/// A root outside what the measured signals can show.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Unobserved {
    pub label: String,
    pub eigen: Complex,
}

/// End of the last gust [s] (identification starts after it); error for endless gusts.
fn gusts_end(sc: &Scenario, speed: f64) -> Result<f64, Error> {
    let mut end: f64 = 0.0;
    for (i, g) in sc.gusts.iter().enumerate() {
        end = end.max(g.end_s(speed).ok_or(Error::EndlessGust { index: i })?);
    }
    Ok(end)
}

/// The run `validate` integrates: to the end of the gusts plus the identification window, at
/// tight tolerances, never stopped by detected growth. Returns the window start and the scenario.
pub(crate) fn free_response_run(
    sc: &Scenario,
    speed: f64,
    opts: &ValidateOptions,
) -> Result<(f64, Scenario), Error> {
    let t0 = gusts_end(sc, speed)?;
    let mut run_sc = sc.clone();
    run_sc.simulation.duration_s = t0 + opts.window_s;
    run_sc.simulation.rtol = sc.simulation.rtol.min(1e-11);
    run_sc.simulation.atol = sc.simulation.atol.min(1e-15);
    run_sc.detection.stop_on_growth = false;
    Ok((t0, run_sc))
}

/// Simulates the scenario's free response (after its gusts) and identifies the modes.
pub fn validate(sc: &Scenario, opts: &ValidateOptions) -> Result<Validation, Error> {
    super::general::validate(sc, opts)
}

/// Pairs each predicted root with the nearest unused identified pole and grades it:
/// |s_id - s| / |s| against `opts.tolerance`, or the relaxed `opts.faded_tolerance` for a root
/// whose amplitude falls by more than 1e6 within the window (too little signal above round-off
/// for the strict tolerance). Without `predicted` errors the roots choose in the order given;
/// with them the best-determined choose first (a weak root cannot take a strong one's pole),
/// and a root predicted worse than its tolerance over `opts.margin`, or within twice its
/// tolerance of a better-determined root, is returned as unidentifiable instead. Checks keep
/// the order given.
pub(crate) fn check_roots(
    roots: &[(String, C64)],
    predicted: Option<&[f64]>,
    poles: &[C64],
    window_len: f64,
    opts: &ValidateOptions,
) -> Result<(Vec<ModeCheck>, Vec<Unidentifiable>), Error> {
    let mut order: Vec<usize> = (0..roots.len()).collect();
    if let Some(pe) = predicted {
        order.sort_by(|&a, &b| pe[a].total_cmp(&pe[b]));
    }
    let mut used = vec![false; poles.len()];
    let mut checks: Vec<(usize, ModeCheck)> = Vec::with_capacity(roots.len());
    let mut unidentifiable = Vec::new();
    for (rank, &i) in order.iter().enumerate() {
        let (label, lambda) = &roots[i];
        let fade = (lambda.re * window_len).exp();
        let (tolerance, note) = if fade < 1e-6 {
            (
                opts.faded_tolerance,
                Some(format!(
                    "decays by {fade:.1e} within the {window_len:.2} s window: below the noise floor, tolerance {:.0e}",
                    opts.faded_tolerance
                )),
            )
        } else {
            (opts.tolerance, None)
        };
        let predicted_error = predicted.map(|pe| pe[i]);
        // Margin 0 checks every root.
        if let Some(e) = predicted_error.filter(|_| opts.margin > 0.0) {
            let better = order[..rank]
                .iter()
                .map(|&k| roots[k].1)
                .find(|s| (s - lambda).norm() <= 2.0 * tolerance * lambda.norm());
            // Written so that a NaN prediction is not identifiable either.
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            let unclear = !(e * opts.margin <= tolerance);
            if unclear || better.is_some() {
                unidentifiable.push(Unidentifiable {
                    label: label.clone(),
                    eigen: (*lambda).into(),
                    predicted_error: e,
                    tolerance,
                    not_separable_from: better.map(Into::into),
                });
                continue;
            }
        }
        let (j, best) = poles
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .min_by(|a, b| (a.1 - lambda).norm().total_cmp(&(b.1 - lambda).norm()))
            .map(|(j, z)| (j, *z))
            .ok_or_else(|| {
                NumericError::Other("ERA found fewer poles than the model has".into())
            })?;
        used[j] = true;
        let rel = (best - lambda).norm() / lambda.norm();
        checks.push((
            i,
            ModeCheck {
                label: label.clone(),
                eigen: (*lambda).into(),
                identified: best.into(),
                rel_error: rel,
                tolerance,
                pass: rel <= tolerance,
                note,
                predicted_error,
            },
        ));
    }
    checks.sort_by_key(|c| c.0);
    Ok((checks.into_iter().map(|c| c.1).collect(), unidentifiable))
}

/// Largest growth rate of an identified oscillatory pole (|Im| > 0.5 rad/s) at V/V_DC = r,
/// from a free response alone.
pub fn time_domain_growth(
    sc: &Scenario,
    r: f64,
    opts: &ValidateOptions,
) -> Result<(f64, f64), Error> {
    let mut s = sc.clone();
    s.flight.speed = SpeedSpec::Ratio(r);
    s.gusts.clear();
    // At rest: `validate` then excites every root by its eigenvector.
    s.at_rest();
    let v = validate(&s, opts)?;
    let best = v
        .modes
        .iter()
        .filter(|m| m.identified.im.abs() > 0.5)
        .max_by(|a, b| a.identified.re.total_cmp(&b.identified.re))
        .map(|m| (m.identified.re, m.identified.im.abs()))
        .unwrap_or((f64::NEG_INFINITY, 0.0));
    Ok(best)
}

/// The time-domain flutter search: where it scans, how finely it bisects, and how close to the
/// eigen analysis its flutter speed must come to pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterSearchOptions {
    /// Lowest speed scanned, a ratio of the reference speed (V_DC for the paper aircraft), > 0;
    /// default 0.1.
    pub from_ratio: f64,
    /// Highest speed scanned, a ratio of the reference speed, > `from_ratio`; default 2.0.
    pub to_ratio: f64,
    /// Scan intervals from `from_ratio` to `to_ratio` before bisection, >= 1; default 38.
    pub steps: usize,
    /// Bisection ends when the bracket is narrower than `rel_tol` times its upper end,
    /// 0 < rel_tol < 1; default 1e-4.
    pub rel_tol: f64,
    /// Largest relative difference |V_F,time - V_F,eigen| / V_F,eigen that passes, >= 0;
    /// default 1e-3.
    pub agreement: f64,
}

impl Default for FlutterSearchOptions {
    fn default() -> Self {
        FlutterSearchOptions {
            from_ratio: 0.1,
            to_ratio: 2.0,
            steps: 38,
            rel_tol: 1e-4,
            agreement: 1e-3,
        }
    }
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FlutterSearch {
    /// Time-domain V_F / V_DC (None: no oscillatory growth found in the range).
    pub time_domain: Option<f64>,
    pub time_domain_frequency: Option<f64>,
    /// Eigen-analysis V_F / V_DC.
    pub eigen: Option<f64>,
    pub rel_difference: Option<f64>,
    pub runs: usize,
}

impl FlutterSearch {
    /// Whether the time domain agrees with the eigen analysis: both find flutter in the range or
    /// neither does, and where both do, within `agreement` (relative).
    pub fn agrees(&self, agreement: f64) -> bool {
        self.rel_difference.is_none_or(|d| d <= agreement)
            && self.time_domain.is_some() == self.eigen.is_some()
    }
}

/// The verdict of a validation and its flutter search, if one was run: every checked root passes
/// and the search agrees with the eigen analysis to `search.agreement`.
pub fn passes(v: &Validation, fs: Option<&FlutterSearch>, search: &FlutterSearchOptions) -> bool {
    v.pass && fs.is_none_or(|f| f.agrees(search.agreement))
}

/// Brackets the flutter speed from time-domain runs: scan, then bisect on the identified
/// growth rate to `search.rel_tol`. Speeds are ratios of V_DC, or of a model file's reference
/// speed.
pub fn flutter_search(
    sc: &Scenario,
    search: &FlutterSearchOptions,
    opts: &ValidateOptions,
) -> Result<FlutterSearch, Error> {
    let FlutterSearchOptions {
        from_ratio: from,
        to_ratio: to,
        steps,
        rel_tol,
        ..
    } = *search;
    if sc.model().reference_speed.is_none() {
        return Err(Error::NoReferenceSpeed {
            parameter: "flutter_search",
        });
    }
    let mut runs = 0;
    let mut g = |r: f64| -> Result<(f64, f64), Error> {
        runs += 1;
        time_domain_growth(sc, r, opts)
    };
    let mut prev = (from, g(from)?);
    let mut found = None;
    for i in 1..=steps {
        let r = from + (to - from) * i as f64 / steps as f64;
        let cur = g(r)?;
        if prev.1.0 < 0.0 && cur.0 >= 0.0 {
            found = Some((prev.0, r));
            break;
        }
        prev = (r, cur);
    }
    let (time_domain, freq) = match found {
        Some((mut lo, mut hi)) => {
            let mut w = 0.0;
            while hi - lo > rel_tol * hi {
                let mid = 0.5 * (lo + hi);
                let (s, om) = g(mid)?;
                w = om;
                if s < 0.0 { lo = mid } else { hi = mid }
            }
            (Some(0.5 * (lo + hi)), Some(w))
        }
        None => (None, None),
    };
    let eigen = eigen_flutter_ratio(sc, from, to)?;
    let rel_difference = match (time_domain, eigen) {
        (Some(a), Some(b)) => Some((a - b).abs() / b),
        _ => None,
    };
    Ok(FlutterSearch {
        time_domain,
        time_domain_frequency: freq,
        eigen,
        rel_difference,
        runs,
    })
}

/// The eigen analysis's flutter onset over the same ratios of the reference speed.
fn eigen_flutter_ratio(sc: &Scenario, from: f64, to: f64) -> Result<Option<f64>, Error> {
    let search = crate::stability::SearchOptions {
        from_ratio: from,
        to_ratio: to,
        ..Default::default()
    };
    let st = crate::sweep::analyze(sc, &search, false)?;
    Ok(st.first_flutter().and_then(|f| f.speed_ratio))
}
