//! The flutter speed predicted from subcritical flight tests alone (free decays with 2% sensor
//! noise, ERA, Zimmerman-Weissenburger flutter margin) against the eigen analysis.

use flexfly::ident::flight_test::{self, Options};

fn predict(scenario: &str, fractions: &[f64]) -> (f64, f64) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(scenario);
    let template =
        flexfly::scenario::Template::load(&path, &["initial.pitch_deg=1".into()]).unwrap();
    // The eigen V_F first, then test points at fractions of it (at most 0.9 V_F).
    let probe = flight_test::run(
        &template,
        &Options {
            speeds: vec![0.3, 0.4, 0.5],
            duration_s: 2.0,
            ..Options::default()
        },
    )
    .unwrap();
    let vf = probe.eigen.expect("flutter");
    let p = flight_test::run(
        &template,
        &Options {
            speeds: fractions.iter().map(|f| f * vf).collect(),
            ..Options::default()
        },
    )
    .unwrap();
    (p.flutter_margin.expect("a flutter-margin prediction"), vf)
}

/// Within 0.6% of the eigen V_F. The flutter margin is quadratic in q for binary flutter and
/// its fit is unbiased here (mean error over seeds 0..=16 under 0.02%), so the error is the
/// identification noise's (2% on 10 s free decays) carried through the extrapolation: over
/// those 17 seeds RMS 0.067% (case 1) and 0.15% (case 2), at most 0.30%. The bound is 4x case
/// 2's RMS; seed 1 (fixed): -0.030% and +0.013%.
#[test]
fn val_flutter_margin_predicts_case1_and_case2_flutter() {
    for scenario in ["case1_x045.toml", "case2_x030_d-1.5.toml"] {
        let (pred, vf) = predict(scenario, &[0.5, 0.6, 0.7, 0.8, 0.9]);
        eprintln!(
            "{scenario}: flutter margin {pred:.5} V_ref, eigen {vf:.5} ({:+.3}%)",
            100.0 * (pred - vf) / vf
        );
        assert!(
            (pred - vf).abs() < 0.006 * vf,
            "{scenario}: {pred} against {vf}"
        );
    }
}

/// Two stable modes: F > 0; at binary flutter (b1 = 0): F = 0... F is continuous through it.
#[test]
fn val_flutter_margin_is_zero_at_a_neutral_pair() {
    let f_stable = flight_test::flutter_margin((-1.0, 10.0), (-2.0, 20.0));
    assert!(f_stable > 0.0);
    // Coalesced frequencies with one mode neutral: the margin vanishes.
    let f0 = flight_test::flutter_margin((-1e-9, 15.0), (-3.0, 15.0));
    assert!(f0.abs() < 1e-6 * f_stable, "{f0} vs {f_stable}");
}

/// The programme under turbulence (`--turbulence`): 120 s of Dryden turbulence (sigma 5 ft/s) at
/// 0.5 .. 0.9 V_F, 2% noise, NExT-ERA. Each 120 s record holds the body-freedom damping only to
/// about 6% (its Cramer-Rao floor) and NExT-ERA scatters twice that, so one programme's
/// prediction scatters by several percent (README); over six seeds every programme predicts,
/// the body-freedom mode is identified at four speeds or more with its damping ratio within 30%
/// of the eigenvalue's, and the median prediction error is under 5%.
#[test]
fn val_flutter_margin_from_turbulence_records() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/case1_x045.toml");
    let template = flexfly::scenario::Template::load(&path, &[]).unwrap();
    let probe = flight_test::run(
        &template,
        &Options {
            speeds: vec![0.3, 0.4, 0.5],
            duration_s: 2.0,
            ..Options::default()
        },
    )
    .unwrap();
    let vf = probe.eigen.expect("flutter");
    let speeds: Vec<f64> = [0.5, 0.6, 0.7, 0.8, 0.9].iter().map(|f| f * vf).collect();
    let mut errors: Vec<f64> = (1..=6)
        .map(|seed| {
            let p = flight_test::run(
                &template,
                &Options {
                    speeds: speeds.clone(),
                    duration_s: 120.0,
                    turbulence: Some(5.0),
                    seed,
                    ..Options::default()
                },
            )
            .unwrap();
            let bff: Vec<_> = p
                .points
                .iter()
                .filter_map(|pt| pt.modes.iter().find(|m| m.0 == "pitch"))
                .collect();
            assert!(
                bff.len() >= 4,
                "seed {seed}: the body-freedom mode at {} speeds",
                bff.len()
            );
            for (_, m, eigen_zeta, _) in &bff {
                assert!(
                    (m.damping_ratio - eigen_zeta).abs() < 0.3 * eigen_zeta,
                    "seed {seed}: zeta {} against {eigen_zeta}",
                    m.damping_ratio
                );
            }
            let pred = p
                .flutter_margin
                .unwrap_or_else(|| panic!("seed {seed}: no prediction"));
            eprintln!(
                "seed {seed}: V_F {pred:.4} +- {:?} against {vf:.4} ({:+.2}%)",
                p.flutter_margin_sd,
                100.0 * (pred - vf) / vf
            );
            ((pred - vf) / vf).abs()
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    let median = 0.5 * (errors[2] + errors[3]);
    assert!(median < 0.05, "median error {median} over {errors:?}");
}
