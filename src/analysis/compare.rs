//! The paper aircraft under three aerodynamic theories side by side: quasi-steady eigenvalues,
//! unsteady lag-state eigenvalues (Wagner), and p-k with Theodorsen's exact C(k).

use serde::Serialize;

use crate::aero::{self, Theory};
use crate::analysis::general::{LocusPoint, Stability};
use crate::error::NumericError;
use crate::model::Model;
use crate::stability::Critical;

/// One theory's flutter and divergence.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TheoryRow {
    pub theory: String,
    pub method: String,
    /// Flutter onset V_F / V_DC (None: none in the range).
    pub flutter_speed_ratio: Option<f64>,
    /// omega_F [rad/s]
    pub flutter_frequency: Option<f64>,
    /// k = omega b l / (V cos Lambda) at flutter (normal flow, what C(k) takes).
    pub reduced_frequency: Option<f64>,
    /// The paper's k = omega b l / V.
    pub reduced_frequency_paper: Option<f64>,
    pub flutter_mode: Option<String>,
    /// First aperiodic (real-root) divergence onset V_DA / V_DC.
    pub divergence_speed_ratio: Option<f64>,
    /// The critical instability, the verdict `stability` gives: unstable already at the lowest
    /// searched speed (e.g. a negative static margin: no theory's flutter or divergence onset is
    /// then the critical one), else the first onset, or none.
    pub critical: Critical,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Comparison {
    pub v_dc: f64,
    pub searched: [f64; 2],
    pub rows: Vec<TheoryRow>,
    /// (V_F unsteady state space - V_F quasi-steady) / V_F quasi-steady, and the same for p-k.
    pub shift_state_space: Option<f64>,
    pub shift_pk: Option<f64>,
}

/// What [`compare`] searches and which unsteady theory it sets beside the quasi-steady one.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareOptions {
    /// Lowest V/V_DC searched, > 0 (p-k from 0.05 at the lowest); default 0.1.
    pub from_ratio: f64,
    /// Highest V/V_DC searched, > `from_ratio`; default 3.0.
    pub to_ratio: f64,
    /// Speed-grid intervals before bisection, >= 2; default 600.
    pub steps: usize,
    /// The unsteady theory compared when the scenario's own is quasi-steady (one that is
    /// unsteady is compared as it is); default R.T. Jones's Wagner terms and Kussner's
    /// ([`aero::JONES_WAGNER`], [`aero::KUSSNER`]).
    pub unsteady: Theory,
}

impl Default for CompareOptions {
    fn default() -> Self {
        CompareOptions {
            from_ratio: 0.1,
            to_ratio: 3.0,
            steps: 600,
            unsteady: Theory::Unsteady {
                wagner: aero::JONES_WAGNER.to_vec(),
                kussner: aero::KUSSNER.to_vec(),
            },
        }
    }
}

/// The compare figure's root loci end at this V/V_DC (or at `to_ratio`, below it) ...
pub const FIGURE_LOCUS_TO_RATIO: f64 = 1.5;
/// ... in this many speed intervals: enough for the loci to read as curves.
pub const FIGURE_LOCUS_STEPS: usize = 280;

/// Both theories' root loci for the compare figure: quasi-steady and the unsteady theory
/// compared, from `from_ratio` to min(`to_ratio`, [`FIGURE_LOCUS_TO_RATIO`]) V_DC in
/// [`FIGURE_LOCUS_STEPS`] intervals. Returns (quasi-steady, unsteady, the upper V/V_DC).
pub fn figure_loci(
    model: &Model,
    units: crate::units::Units,
    name: &str,
    theory: &Theory,
    opts: &CompareOptions,
) -> Result<(Vec<LocusPoint>, Vec<LocusPoint>, f64), NumericError> {
    let to = opts.to_ratio.min(FIGURE_LOCUS_TO_RATIO);
    let (v0, v1) = (opts.from_ratio * model.v_dc, to * model.v_dc);
    let locus = |theory: &Theory| {
        let mm = crate::model::paper::to_matrix_model_with(model, units, name, theory);
        crate::analysis::general::locus(&mm, model.derived.rho, v0, v1, FIGURE_LOCUS_STEPS)
    };
    Ok((
        locus(&Theory::QuasiSteady)?,
        locus(&opts.unsteady_theory(theory))?,
        to,
    ))
}

impl CompareOptions {
    /// Refuses (`steps`) a grid of fewer than 3 speeds: the crossings are bracketed between
    /// grid speeds, the first of which is the search's lower end.
    pub fn check(&self) -> Result<(), crate::error::Error> {
        if self.steps < 2 {
            return Err(crate::error::Error::InvalidParameter {
                parameter: "steps",
                expected: "at least 3 speeds".into(),
                found: (self.steps + 1).to_string(),
            });
        }
        Ok(())
    }

    /// The unsteady theory compared for a scenario flying `theory`: its own when unsteady,
    /// else [`Self::unsteady`].
    pub fn unsteady_theory(&self, theory: &Theory) -> Theory {
        if theory.is_unsteady() {
            theory.clone()
        } else {
            self.unsteady.clone()
        }
    }
}

/// Compares the theories over V/V_DC = `opts.from_ratio .. opts.to_ratio`. The Wagner and
/// Kussner terms come from `theory` when it is unsteady, else from `opts.unsteady`.
pub fn compare(
    model: &Model,
    theory: &Theory,
    fit: Option<&aero::WagnerFit>,
    opts: &CompareOptions,
) -> Result<Comparison, NumericError> {
    let (from, to, steps) = (opts.from_ratio, opts.to_ratio, opts.steps);
    let cos = model.derived.c;
    let v_dc = model.v_dc;
    let one = |theory: &Theory| {
        let mm = crate::model::paper::to_matrix_model_with(
            model,
            crate::units::Units::Us,
            "compare",
            theory,
        );
        crate::analysis::general::stability(&mm, model.derived.rho, from * v_dc, to * v_dc, steps)
    };
    let st = one(&Theory::QuasiSteady)?;
    // The rigid-body static instability comes from k = 0, where every theory has C = 1.
    let low_qs = st.critical == Critical::UnstableAtLowSpeed;
    let qd = st.first_divergence().map(|d| d.speed / v_dc);
    let scale = RowScale { v_dc, cos, from };
    let qs = eigen_row(
        &st,
        "quasi-steady, C(k) = 1".into(),
        "eigenvalues, 6 states".into(),
        scale,
    );
    let unsteady = opts.unsteady_theory(theory);
    let Theory::Unsteady { wagner, .. } = &unsteady else {
        return Err(NumericError::Other(
            "compare: the unsteady theory to compare is quasi-steady".into(),
        ));
    };
    let g = one(&unsteady)?;
    let nl = wagner.len();
    let ss = eigen_row(
        &g,
        unsteady_name(wagner, fit),
        format!("eigenvalues, {} states", 6 + 3 * nl),
        scale,
    );
    let pk_row = pk_row(model, opts, low_qs, qd)?;
    let shift = |r: &TheoryRow| match (r.flutter_speed_ratio, qs.flutter_speed_ratio) {
        (Some(a), Some(b)) => Some((a - b) / b),
        _ => None,
    };
    let (shift_state_space, shift_pk) = (shift(&ss), shift(&pk_row));
    Ok(Comparison {
        v_dc: model.v_dc,
        searched: [from, to],
        rows: vec![qs, ss, pk_row],
        shift_state_space,
        shift_pk,
    })
}

/// What turns an eigenvalue sweep's onsets into a row's ratios: V_DC, the sweep's cosine (the
/// paper's k from the normal-flow one) and the lowest ratio searched (the critical verdict's).
#[derive(Debug, Clone, Copy)]
struct RowScale {
    v_dc: f64,
    cos: f64,
    from: f64,
}

/// One eigenvalue sweep's row: the quasi-steady and unsteady state-space rows read theirs alike.
fn eigen_row(st: &Stability, theory: String, method: String, s: RowScale) -> TheoryRow {
    let RowScale { v_dc, cos, from } = s;
    let f = st.first_flutter();
    let d = st.first_divergence().map(|d| d.speed / v_dc);
    TheoryRow {
        theory,
        method,
        flutter_speed_ratio: f.map(|f| f.speed / v_dc),
        flutter_frequency: f.map(|f| f.frequency),
        reduced_frequency: f.map(|f| f.reduced_frequency),
        reduced_frequency_paper: f.map(|f| f.reduced_frequency * cos),
        flutter_mode: f.map(|f| f.mode.clone()),
        divergence_speed_ratio: d,
        critical: Critical::first(
            st.critical == Critical::UnstableAtLowSpeed,
            from,
            f.map(|f| f.speed / v_dc),
            d,
        )
        .0,
    }
}

/// The unsteady state-space row's name: the fit's terms and error, else the Wagner terms'.
fn unsteady_name(wagner: &[(f64, f64)], fit: Option<&aero::WagnerFit>) -> String {
    let nl = wagner.len();
    match fit {
        Some(f) => format!("unsteady, fit ({nl} terms, err {:.1e})", f.max_error),
        None => format!(
            "unsteady, Wagner ({nl} terms{})",
            if wagner == aero::JONES_WAGNER {
                ", R.T. Jones"
            } else {
                ""
            }
        ),
    }
}

/// The p-k row (Theodorsen's C(k)); its divergence and low-speed verdict are the quasi-steady's.
fn pk_row(
    model: &Model,
    opts: &CompareOptions,
    low_qs: bool,
    qd: Option<f64>,
) -> Result<TheoryRow, NumericError> {
    let (from, to, steps) = (opts.from_ratio, opts.to_ratio, opts.steps);
    let p = crate::analysis::pk::flutter(
        model,
        &aero::theodorsen,
        &crate::analysis::pk::PkOptions {
            from_ratio: from.max(0.05),
            to_ratio: to,
            steps,
            ..Default::default()
        },
    )?;
    let pf = p.flutter.iter().find(|f| f.onset);
    // At k = 0, C = 1: the p-k divergence is the quasi-steady one.
    Ok(TheoryRow {
        theory: "unsteady, Theodorsen C(k)".into(),
        method: "p-k".into(),
        flutter_speed_ratio: pf.map(|f| f.speed_ratio),
        flutter_frequency: pf.map(|f| f.frequency),
        reduced_frequency: pf.map(|f| f.reduced_frequency),
        reduced_frequency_paper: pf.map(|f| f.reduced_frequency_paper),
        flutter_mode: pf.map(|f| f.mode.clone()),
        divergence_speed_ratio: qd,
        critical: Critical::first(low_qs, from, pf.map(|f| f.speed_ratio), qd).0,
    })
}
