//! Unsteady aerodynamics against independent results: Theodorsen's C(k) against tabulated
//! values, p-k (frequency domain) against the lag-state eigenvalues (time-domain model), the
//! quasi-steady p-k against today's eigen analysis, Kussner's function in time, ERA.

use flexfly::aero::{self, C64, JONES_WAGNER};
use flexfly::analysis::{general, pk};
use flexfly::model::Model;
use flexfly::stability::{self, SearchOptions};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

fn case1() -> (flexfly::scenario::Scenario, Model) {
    let sc = flexfly::scenario::load(&root().join("scenarios/case1_x045_unsteady.toml"), &[]).unwrap();
    let model = Model::new(&sc.aircraft, sc.flight.density);
    (sc, model)
}

/// Tabulated Theodorsen values (Bisplinghoff, Ashley & Halfman; Fung) and the limits.
#[test]
fn val_theodorsen_against_table() {
    for (k, re, im) in [(0.1, 0.832, -0.172), (0.5, 0.598, -0.151), (1.0, 0.539, -0.100), (0.05, 0.909, -0.130), (2.0, 0.513, -0.058)] {
        let c = aero::theodorsen(k);
        assert!((c.re - re).abs() < 1e-3 && (c.im - im).abs() < 1e-3, "C({k}) = {c}, table {re} {im}");
    }
    assert_eq!(aero::theodorsen(0.0), C64::new(1.0, 0.0));
    assert!((aero::theodorsen(1e-6) - C64::new(1.0, 0.0)).norm() < 1e-4);
    assert!((aero::theodorsen(1e4) - C64::new(0.5, 0.0)).norm() < 1e-4);
}

/// p-k is exact at zero damping: with C(k) replaced by the Jones rational function C(ik) it
/// finds the flutter point of the 12-state (lag-state) eigenvalues to 1e-6.
#[test]
fn val_pk_with_jones_equals_lag_state_eigenvalues() {
    let (sc, model) = case1();
    let m = sc.model_file().unwrap();
    assert_eq!(m.lags.len(), 2);
    let ss = general::stability(m.as_ref(), sc.flight.density, 0.1 * model.v_dc, 3.0 * model.v_dc, 600).unwrap();
    let f_ss = ss.flutter.iter().find(|f| f.onset).unwrap();
    let jones = |k: f64| aero::wagner_rational(&JONES_WAGNER, C64::new(0.0, k));
    let p = pk::flutter(&model, &jones, &pk::PkOptions::default()).unwrap();
    let f_pk = p.flutter.iter().find(|f| f.onset).unwrap();
    assert!(rel(f_pk.speed, f_ss.speed) < 1e-6, "p-k (Jones) {} vs state space {}", f_pk.speed, f_ss.speed);
    assert!(rel(f_pk.frequency, f_ss.frequency) < 1e-6, "omega {} vs {}", f_pk.frequency, f_ss.frequency);
    assert_eq!(f_pk.mode, "pitch");
}

/// With C = 1, p-k is today's quasi-steady eigen answer.
#[test]
fn val_pk_quasi_steady_equals_eigen_analysis() {
    let (_, model) = case1();
    let p = pk::flutter(&model, &|_| C64::new(1.0, 0.0), &pk::PkOptions::default()).unwrap();
    let st = stability::analyze(&model, &SearchOptions::default()).unwrap();
    let a = p.flutter.iter().find(|f| f.onset).unwrap();
    let b = st.flutter.iter().find(|f| f.onset).unwrap();
    assert!(rel(a.speed_ratio, b.speed_ratio) < 1e-8, "{} vs {}", a.speed_ratio, b.speed_ratio);
    assert!(rel(a.frequency, b.frequency) < 1e-8);
}

/// Theodorsen p-k at case 1: flutter below the quasi-steady speed (the unsafe side the paper
/// warns of), and the Jones state-space value within 2% of it.
#[test]
fn val_pk_theodorsen_case1() {
    let (sc, model) = case1();
    let p = pk::flutter(&model, &aero::theodorsen, &pk::PkOptions::default()).unwrap();
    let f = p.flutter.iter().find(|f| f.onset).unwrap();
    let qs = stability::analyze(&model, &SearchOptions::default()).unwrap();
    let q = qs.flutter.iter().find(|f| f.onset).unwrap();
    assert!(f.speed_ratio < q.speed_ratio, "p-k {} vs quasi-steady {}", f.speed_ratio, q.speed_ratio);
    let m = sc.model_file().unwrap();
    let ss = general::stability(m.as_ref(), sc.flight.density, 0.1 * model.v_dc, 3.0 * model.v_dc, 600).unwrap();
    let s = ss.flutter.iter().find(|f| f.onset).unwrap();
    assert!(rel(s.speed, f.speed) < 0.02, "Jones state space {} vs Theodorsen p-k {}", s.speed, f.speed);
}
