//! Checks the model against MODEL.md's reference table and the paper's numbers.

use flexfly::analysis::general::{self, Stability};
use flexfly::eigen::{self, Label};
use flexfly::model::Model;
use flexfly::model::paper::Aircraft;
use flexfly::model::paper::ClosedForms;
use flexfly::stability::Critical;
use nalgebra::Matrix3;

const RHO_SL: f64 = 0.0023769;

fn case1(x: f64) -> Model {
    Model::new(
        &Aircraft {
            wing_position: x,
            ..Aircraft::default()
        },
        RHO_SL,
    )
}

fn case2(x: f64, d: f64) -> Model {
    Model::new(
        &Aircraft {
            wing_position: x,
            stabilizer_position: d,
            ..Aircraft::default()
        },
        RHO_SL,
    )
}

/// The one stability analysis every model gets (the paper aircraft in Roger form), searched
/// over 0.02 .. 3 V_DC on 600 intervals as `flexfly stability` does, the closed forms attached.
fn analyze(model: &Model) -> Stability {
    let units = flexfly::units::Units::Us;
    let mm = flexfly::model::paper::to_matrix_model(model, units, "paper");
    let v = model.v_dc;
    general::stability(&mm, model.derived.rho, 0.02 * v, 3.0 * v, 600)
        .unwrap()
        .with_paper(ClosedForms::of(model), units)
}

/// V / V_DC of a crossing.
fn ratio(speed: f64, model: &Model) -> f64 {
    speed / model.v_dc
}

/// MODEL.md prints entries to 6-7 significant digits: each must match to 1e-6 relative or to
/// half a unit in its last printed digit, whichever is looser.
fn assert_matrix(name: &str, got: &Matrix3<f64>, want: [[&str; 3]; 3]) {
    for i in 0..3 {
        for j in 0..3 {
            let (g, text) = (got[(i, j)], want[i][j]);
            let w: f64 = text.parse().unwrap();
            let decimals = text.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
            let tol = (1e-6 * w.abs()).max(0.5 * 10f64.powi(-decimals));
            let ok = if w == 0.0 {
                g.abs() < 1e-12
            } else {
                (g - w).abs() <= tol
            };
            assert!(
                ok,
                "{name}[{i}][{j}] = {g}, MODEL.md {w} (tolerance {tol:e})"
            );
        }
    }
}

#[test]
fn val_v_dc_case1_sea_level_2036_8() {
    let m = case1(0.45);
    assert!((m.v_dc - 2036.8).abs() < 0.05, "V_DC = {}", m.v_dc);
    assert!((0.86 * m.v_dc - 1751.67).abs() < 0.01);
}

#[test]
fn val_transcription_mbk_at_086_vdc_matches_model_md() {
    let mbk = case1(0.45).at_ratio(0.86);
    assert_matrix(
        "M",
        &mbk.m,
        [
            ["1.002141", "0.04049621", "0.000563018"],
            ["0.04049621", "0.02599757", "0.006147553"],
            ["0.000563018", "0.006147553", "0.3450904"],
        ],
    );
    assert_matrix(
        "B",
        &mbk.b,
        [
            ["3.566159", "1.192397", "0.983312"],
            ["1.192397", "0.765489", "0.331056"],
            ["0.420649", "0.105991", "0.370142"],
        ],
    );
    assert_matrix(
        "K",
        &mbk.k,
        [
            ["0.0", "-174.0575", "416.4497"],
            ["0.0", "30.64128", "139.2460"],
            ["0.0", "-26.10863", "49.12260"],
        ],
    );
}

#[test]
fn val_eigenvalues_at_086_vdc_match_model_md_and_state_matrix() {
    let model = case1(0.45);
    let roots = eigen::labelled_roots(&model, 0.86).unwrap();
    let want = [
        (-0.69311, 23.31004, Label::Pitch),
        (-15.39997, 29.74490, Label::Bending),
    ];
    for (re, im, label) in want {
        for sign in [1.0, -1.0] {
            let w = eigen::C64::new(re, sign * im);
            let got = roots
                .iter()
                .min_by(|a, b| (a.lambda - w).norm().total_cmp(&(b.lambda - w).norm()))
                .unwrap();
            assert!(
                (got.lambda - w).norm() / w.norm() < 1e-6,
                "{w} vs {}",
                got.lambda
            );
            assert_eq!(got.label, label, "label of {w}");
        }
    }
    // Independent method: eigenvalues of the 6x6 state matrix A (Schur, not the quartic).
    let ss = flexfly::statespace::StateSpace::new(&model.at_ratio(0.86)).unwrap();
    let ev = ss.a.complex_eigenvalues();
    let mut near_zero = 0;
    for e in ev.iter() {
        if e.norm() < 1e-5 {
            near_zero += 1;
            continue;
        }
        let best = roots
            .iter()
            .map(|r| (r.lambda - e).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best / e.norm() < 1e-8,
            "A eigenvalue {e} not among the quartic's roots"
        );
    }
    assert_eq!(near_zero, 2, "exact double zero root: {ev:?}");
}

#[test]
fn val_flutter_case1_x045_paper_086_vdc_23_rad_s() {
    // Paper: V_F = 0.86 V_DC at 23 rad/s; this model: 0.867 and 23.8 rad/s.
    let model = case1(0.45);
    let s = analyze(&model);
    let f = s.first_flutter().expect("flutter");
    let r = ratio(f.speed, &model);
    assert!((r - 0.867).abs() < 5e-4, "V_F/V_DC = {r}");
    assert!(
        (f.frequency - 23.8).abs() < 0.05,
        "omega_F = {}",
        f.frequency
    );
    assert_eq!(
        f.mode, "pitch",
        "the paper's body-freedom flutter is the pitch mode"
    );
    // Paper: k = 0.02-0.03 on the streamwise semichord b, omega b / V.
    let k = f.frequency * model.semichord_len() / f.speed;
    assert!((k - 0.029).abs() < 5e-4, "k = {k}");
    let p = s.paper.as_ref().expect("the paper's closed forms");
    assert!((f.reduced_frequency * p.sweep_cosine - k).abs() < 1e-12 * k);
    assert_eq!(s.critical, Critical::Flutter);
    // Bisection to 1e-6 relative: the crossing root's real part is ~0 there.
    let roots = eigen::quartic_roots(&eigen::quartic(&model.at_ratio(r))).unwrap();
    let closest = roots
        .iter()
        .map(|r| r.re.abs())
        .fold(f64::INFINITY, f64::min);
    assert!(closest < 1e-4, "Re at crossing {closest}");
}

#[test]
fn val_eq4_static_divergence_case1_x045_paper_2_59() {
    let r = case1(0.45).static_divergence_ratio().unwrap();
    assert!((r - 2.585).abs() < 5e-4, "V_DA/V_DC = {r}");
}

#[test]
fn val_flutter_case1_x033_higher_than_x045_paper_trend() {
    let model = case1(0.33);
    let f = analyze(&model).first_flutter().cloned().expect("flutter");
    let r = ratio(f.speed, &model);
    assert!((r - 0.967).abs() < 5e-4, "V_F/V_DC = {r}");
}

#[test]
fn val_case2_x030_flutter_at_d_minus_1_5_not_at_minus_2_0() {
    let model = case2(0.30, -1.5);
    let with = analyze(&model);
    let f = with
        .first_flutter()
        .expect("paper: flutter before divergence at d = -1.5");
    let r = ratio(f.speed, &model);
    assert!((r - 1.0).abs() < 0.1, "V_F ~ V_DC, got {r}");
    let without = analyze(&case2(0.30, -2.0));
    assert!(
        without.flutter.iter().all(|f| !f.onset),
        "paper: no flutter at d = -2.0: {:?}",
        without.flutter
    );
}

/// The one locus every model gets, on the paper aircraft in Roger form, against the paper's
/// own roots (the quartic's, labelled by its fixed-size tracker) at 2,001 speeds from 0.05 to
/// 1.5 V_DC: every oscillatory root within 1e-9 of a quartic root with the same label.
#[test]
fn val_locus_equals_the_quartic_roots_and_labels() {
    let model = case1(0.45);
    let mm = flexfly::model::paper::to_matrix_model(&model, flexfly::units::Units::Us, "paper");
    let n = 2000;
    let v = model.v_dc;
    let pts = general::locus(&mm, model.derived.rho, 0.05 * v, 1.5 * v, n).unwrap();
    assert_eq!(pts.len(), n + 1);
    let mut t = eigen::PaperTracker::new(&model).unwrap();
    let mut checked = 0;
    for p in &pts {
        let r = p.speed / v;
        let quartic = t.advance(&model, r).unwrap();
        let scale = quartic.iter().map(|q| q.lambda.norm()).fold(0.0, f64::max);
        for g in p
            .roots
            .iter()
            .filter(|g| g.kind == general::RootKind::Mode && g.lambda.im > 0.0)
        {
            let q = quartic
                .iter()
                .min_by(|a, b| {
                    (a.lambda - g.lambda)
                        .norm()
                        .total_cmp(&(b.lambda - g.lambda).norm())
                })
                .unwrap();
            assert!(
                (q.lambda - g.lambda).norm() < 1e-9 * scale,
                "V/V_DC = {r}: {} vs {}",
                g.lambda,
                q.lambda
            );
            assert_eq!(g.label, q.label.name(), "V/V_DC = {r}: {}", g.lambda);
            checked += 1;
        }
    }
    // Pitch is oscillatory over the whole range, bending up to about 1.07 V_DC.
    assert!(checked > 3 * n / 2, "{checked} oscillatory roots compared");
}

/// The same aircraft in SI units (m, kg/m^2, m of altitude) gives V_DC converted exactly by
/// 0.3048 m/ft (ISA density in kg/m^3) and the same flutter ratio and frequency.
#[test]
fn val_si_units_give_the_same_aircraft() {
    let us = flexfly::scenario::load(std::path::Path::new("scenarios/paper/case1_x045.toml"), &[])
        .unwrap();
    let slug_per_ft2_in_kg_per_m2 = 14.593_902_937_206_364 / (0.3048 * 0.3048);
    let si = flexfly::scenario::load(
        std::path::Path::new("scenarios/paper/case1_x045.toml"),
        &[
            "units=\"si\"".into(),
            format!("aircraft.semi_span={:?}", 15.0 * 0.3048),
            format!(
                "aircraft.mass_per_area={:?}",
                3.8 * slug_per_ft2_in_kg_per_m2
            ),
        ],
    )
    .unwrap();
    let (mu, ms) = (us.paper_model(), si.paper_model());
    assert!(
        (ms.v_dc / (mu.v_dc * 0.3048) - 1.0).abs() < 1e-6,
        "{} m/s vs {} ft/s",
        ms.v_dc,
        mu.v_dc
    );
    let (a, b) = (analyze(&mu), analyze(&ms));
    let (fa, fb) = (&a.flutter[0], &b.flutter[0]);
    assert!(
        (ratio(fa.speed, &mu) - ratio(fb.speed, &ms)).abs() < 1e-6
            && (fa.frequency - fb.frequency).abs() < 1e-5,
        "{fa:?} vs {fb:?}"
    );
    assert!((fb.speed - fa.speed * 0.3048).abs() < 1e-3 * fb.speed);
}
