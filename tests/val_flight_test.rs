//! The flutter speed predicted from subcritical flight tests alone (free decays with 2% sensor
//! noise, ERA, Zimmerman-Weissenburger flutter margin) against the eigen analysis.

use flexfly::ident::flight_test::{self, Options};

fn predict(scenario: &str, fractions: &[f64]) -> (f64, f64) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios").join(scenario);
    let template = flexfly::scenario::Template::load(&path, &["initial.pitch_deg=1".into()]).unwrap();
    // The eigen V_F first, then test points at fractions of it (at most 0.9 V_F).
    let probe = flight_test::run(&template, &Options { speeds: vec![0.3, 0.4, 0.5], duration_s: 2.0, ..Options::default() }).unwrap();
    let vf = probe.eigen.expect("flutter");
    let p = flight_test::run(&template, &Options { speeds: fractions.iter().map(|f| f * vf).collect(), ..Options::default() }).unwrap();
    (p.flutter_margin.expect("a flutter-margin prediction"), vf)
}

#[test]
fn val_flutter_margin_predicts_case1_and_case2_flutter() {
    for scenario in ["case1_x045.toml", "case2_x030_d-1.5.toml"] {
        let (pred, vf) = predict(scenario, &[0.5, 0.6, 0.7, 0.8, 0.9]);
        eprintln!("{scenario}: flutter margin {pred:.5} V_ref, eigen {vf:.5} ({:+.3}%)", 100.0 * (pred - vf) / vf);
        assert!((pred - vf).abs() < 0.03 * vf, "{scenario}: {pred} against {vf}");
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
