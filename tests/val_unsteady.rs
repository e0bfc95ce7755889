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
    let sc =
        flexfly::scenario::load(&root().join("scenarios/case1_x045_unsteady.toml"), &[]).unwrap();
    let model = Model::new(&sc.aircraft, sc.flight.density);
    (sc, model)
}

/// Tabulated Theodorsen values (Bisplinghoff, Ashley & Halfman; Fung) and the limits.
#[test]
fn val_theodorsen_against_table() {
    for (k, re, im) in [
        (0.1, 0.832, -0.172),
        (0.5, 0.598, -0.151),
        (1.0, 0.539, -0.100),
        (0.05, 0.909, -0.130),
        (2.0, 0.513, -0.058),
    ] {
        let c = aero::theodorsen(k);
        assert!(
            (c.re - re).abs() < 1e-3 && (c.im - im).abs() < 1e-3,
            "C({k}) = {c}, table {re} {im}"
        );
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
    let m = sc.model();
    assert_eq!(m.lags.len(), 2);
    let ss = general::stability(
        m.as_ref(),
        sc.flight.density,
        0.1 * model.v_dc,
        3.0 * model.v_dc,
        600,
    )
    .unwrap();
    let f_ss = ss.flutter.iter().find(|f| f.onset).unwrap();
    let jones = |k: f64| aero::wagner_rational(&JONES_WAGNER, C64::new(0.0, k));
    let p = pk::flutter(&model, &jones, &pk::PkOptions::default()).unwrap();
    let f_pk = p.flutter.iter().find(|f| f.onset).unwrap();
    assert!(
        rel(f_pk.speed, f_ss.speed) < 1e-6,
        "p-k (Jones) {} vs state space {}",
        f_pk.speed,
        f_ss.speed
    );
    assert!(
        rel(f_pk.frequency, f_ss.frequency) < 1e-6,
        "omega {} vs {}",
        f_pk.frequency,
        f_ss.frequency
    );
    assert_eq!(f_pk.mode, "pitch");
}

/// With C = 1, p-k is today's quasi-steady eigen answer.
#[test]
fn val_pk_quasi_steady_equals_eigen_analysis() {
    let (_, model) = case1();
    let p = pk::flutter(&model, &|_| C64::new(1.0, 0.0), &pk::PkOptions::default()).unwrap();
    let st = stability::quartic_crossings(&model, &SearchOptions::default()).unwrap();
    let a = p.flutter.iter().find(|f| f.onset).unwrap();
    let (ratio, omega) = st.first_flutter().unwrap();
    assert!(
        rel(a.speed_ratio, ratio) < 1e-8,
        "{} vs {ratio}",
        a.speed_ratio
    );
    assert!(rel(a.frequency, omega) < 1e-8);
}

/// Theodorsen p-k at case 1: flutter below the quasi-steady speed (the unsafe side the paper
/// warns of), and the Jones state-space value within 2% of it.
#[test]
fn val_pk_theodorsen_case1() {
    let (sc, model) = case1();
    let p = pk::flutter(&model, &aero::theodorsen, &pk::PkOptions::default()).unwrap();
    let f = p.flutter.iter().find(|f| f.onset).unwrap();
    let qs = stability::quartic_crossings(&model, &SearchOptions::default()).unwrap();
    let (q, _) = qs.first_flutter().unwrap();
    assert!(
        f.speed_ratio < q,
        "p-k {} vs quasi-steady {q}",
        f.speed_ratio
    );
    let m = sc.model();
    let ss = general::stability(
        m.as_ref(),
        sc.flight.density,
        0.1 * model.v_dc,
        3.0 * model.v_dc,
        600,
    )
    .unwrap();
    let s = ss.flutter.iter().find(|f| f.onset).unwrap();
    assert!(
        rel(s.speed, f.speed) < 0.02,
        "Jones state space {} vs Theodorsen p-k {}",
        s.speed,
        f.speed
    );
}

/// A sharp-edged gust on the unsteady aircraft held still (structural mass x 1e9, so the motion
/// and its aerodynamic forces stay ~1e-9 of the gust's): the integrated generalized force
/// M xi'' equals (q / V)(G0_qs + G0_c psi(V t / b_r)) w_g with Kussner's psi(s) = 1 -
/// 0.5 e^{-0.13 s} - 0.5 e^{-s}: zero circulatory gust lift at the gust front, half of it after
/// about 3.3 semichords.
#[test]
fn val_sharp_edged_gust_follows_kussner() {
    use nalgebra::DVector;
    let (mut sc, model) = case1();
    let mut mm = sc.model().as_ref().clone();
    let qs = flexfly::model::paper::to_matrix_model(&model, sc.units, "qs");
    mm.mass *= 1e9;
    mm.outputs = (0..3)
        .map(|i| flexfly::model::OutputDef {
            name: format!("acc{i}"),
            unit: "1/s2".into(),
            displacement: DVector::zeros(3),
            velocity: DVector::zeros(3),
            acceleration: DVector::from_fn(3, |j, _| if i == j { 1.0 } else { 0.0 }),
            velocity_per_speed: DVector::zeros(3),
            aero: None,
        })
        .collect();
    let text = "[[gust]]\ntype = \"sharp_edged\"\namplitude = 10.0\n";
    let g: flexfly::scenario::Scenario = flexfly::scenario::Template::parse(
        &format!(
            "{}\n{text}",
            std::fs::read_to_string(root().join("scenarios/case1_x045_unsteady.toml")).unwrap()
        ),
        &root().join("scenarios/case1_x045_unsteady.toml"),
        &[],
    )
    .unwrap()
    .instantiate(&[])
    .unwrap();
    sc.gusts = g.gusts.clone();
    sc.simulation.duration_s = 0.1;
    let m_eff = mm.mass_at(sc.flight.density);
    sc.plant = flexfly::scenario::Plant {
        model: std::sync::Arc::new(mm),
        initial: vec![0.0; 6],
        control: None,
    };
    let p = flexfly::simulate::prepare(&sc).unwrap();
    struct Rows(Vec<(f64, Vec<f64>)>);
    impl flexfly::observe::Observer for Rows {
        fn chunk(&mut self, t: &[f64], v: &[f64], n: usize) -> Result<(), flexfly::Error> {
            for (k, t) in t.iter().enumerate() {
                self.0.push((*t, v[k * n..(k + 1) * n].to_vec()));
            }
            Ok(())
        }
    }
    let mut rows = Rows(Vec::new());
    flexfly::simulate::run_prepared(&sc, &p, &mut [&mut rows], &mut |_| {}).unwrap();
    let acc0 = p.first_output();
    let v = p.speed;
    let q = 0.5 * sc.flight.density * v * v;
    let m = sc.model();
    let g0_c = &qs.g0 - &m.g0; // the circulatory share moved to the gust poles
    let b_r = m.reference_length;
    let mut worst = 0.0f64;
    for (t, y) in rows.0.iter().skip(1) {
        let s = v * t / b_r;
        let psi = 1.0
            - aero::KUSSNER
                .iter()
                .map(|&(a, b)| a * (-b * s).exp())
                .sum::<f64>();
        let force = (&m.g0 + &g0_c * psi) * (q / v * 10.0);
        let got = &m_eff * DVector::from_fn(3, |i, _| y[acc0 + i]);
        worst = worst.max((got - &force).norm() / force.norm());
    }
    assert!(
        worst < 1e-6,
        "generalized gust force differs from Kussner's by {worst:e} (relative)"
    );
    // The circulatory share is a real part of the gust force: psi matters.
    assert!(g0_c.norm() > 0.3 * qs.g0.norm());
}

/// ERA `validate` with the lag states on passes at 0.5, 0.8 and 1.0 of the unsteady V_F.
#[test]
fn val_validate_unsteady_by_era() {
    let (sc, model) = case1();
    let m = sc.model();
    let g = general::stability(
        m.as_ref(),
        sc.flight.density,
        0.1 * model.v_dc,
        3.0 * model.v_dc,
        600,
    )
    .unwrap();
    let vf = g.flutter.iter().find(|f| f.onset).unwrap().speed / model.v_dc;
    for frac in [0.5, 0.8, 1.0] {
        let s = flexfly::scenario::load(
            &root().join("scenarios/case1_x045_unsteady.toml"),
            &[
                format!("flight.speed_ratio={:?}", frac * vf),
                "initial.pitch_deg=0".into(),
            ],
        )
        .unwrap();
        let v = flexfly::ident::validate::validate(
            &s,
            &flexfly::ident::validate::ValidateOptions::default(),
        )
        .unwrap();
        assert!(v.pass, "{frac} V_F: {v:?}");
        assert!(
            v.modes.iter().filter(|m| m.label == "pitch").count() == 2,
            "{frac}: {:?}",
            v.modes
        );
    }
}

/// The bundled unsteady scenario with its own pitch disturbance (bug: `validate` graded lag
/// roots the disturbance hardly excites, and let a weak root take a strong one's ERA pole, so
/// it said FAIL): below, near and above the unsteady V_F the oscillatory pairs are checked and
/// pass (far above it, at 1.0 V_DC, the pitch pair), every checked root passes, and a root left
/// out is one whose Cramer-Rao error for this response exceeds its tolerance over the margin, or
/// that lies within twice its tolerance of a better-determined root (the Wagner poles come in
/// such pairs, one per lagged DOF). Grading every root (margin 0) fails, so these rules are what
/// separates them.
#[test]
fn val_validate_unsteady_with_its_pitch_disturbance() {
    let opts = flexfly::ident::validate::ValidateOptions::default();
    for (ratio, pitch_deg) in [(0.5, 1.0), (0.8, 0.02), (0.9, 1.0), (1.0, 0.02)] {
        let s = flexfly::scenario::load(
            &root().join("scenarios/case1_x045_unsteady.toml"),
            &[
                format!("flight.speed_ratio={ratio}"),
                format!("initial.pitch_deg={pitch_deg}"),
            ],
        )
        .unwrap();
        let v = flexfly::ident::validate::validate(&s, &opts).unwrap();
        assert!(v.pass, "{ratio} V_DC: {v:?}");
        // At 1.0 V_DC the flutter mode grows e^17 in the window and swamps the bending pair.
        let pairs: &[&str] = if ratio < 1.0 {
            &["pitch", "bending"]
        } else {
            &["pitch"]
        };
        for name in pairs {
            assert!(
                v.modes
                    .iter()
                    .filter(|m| m.label == *name && m.eigen.im != 0.0)
                    .count()
                    == 2,
                "{ratio}: {name} pair not checked: {v:?}"
            );
        }
        assert_eq!(
            v.modes.len() + v.unidentifiable.len() + v.unobservable.len(),
            10,
            "{ratio}: every non-zero root is accounted for"
        );
        for m in &v.modes {
            assert!(
                m.predicted_error.unwrap() * opts.margin <= m.tolerance,
                "{ratio}: {m:?}"
            );
        }
        for u in &v.unidentifiable {
            let close = u.not_separable_from.as_ref().is_some_and(|o| {
                C64::new(o.re - u.eigen.re, o.im - u.eigen.im).norm()
                    <= 2.0 * u.tolerance * C64::new(u.eigen.re, u.eigen.im).norm()
            });
            assert!(
                u.predicted_error * opts.margin > u.tolerance || close,
                "{ratio}: {u:?}"
            );
        }
        if ratio == 0.8 {
            assert!(
                v.modes.iter().filter(|m| m.label == "lag").count() >= 3,
                "{:?}",
                v.modes
            );
        }
    }
    let s = flexfly::scenario::load(
        &root().join("scenarios/case1_x045_unsteady.toml"),
        &[
            "flight.speed_ratio=0.5".into(),
            "initial.pitch_deg=1".into(),
        ],
    )
    .unwrap();
    let all = flexfly::ident::validate::validate(
        &s,
        &flexfly::ident::validate::ValidateOptions {
            margin: 0.0,
            ..opts
        },
    )
    .unwrap();
    assert!(!all.pass && all.unidentifiable.is_empty(), "{all:?}");
}

/// A least-squares rational fit of Theodorsen's C(ik): its error falls with the number of
/// terms and, with 4 terms, brings the lag-state flutter speed of case 1 within 0.1% of p-k.
#[test]
fn val_wagner_fit_converges_to_theodorsen_pk() {
    let (_, model) = case1();
    let p = pk::flutter(&model, &aero::theodorsen, &pk::PkOptions::default()).unwrap();
    let v_pk = p.flutter.iter().find(|f| f.onset).unwrap().speed;
    let mut prev = f64::INFINITY;
    for n in 2..=6 {
        let fit = aero::fit_wagner(n, 1.0);
        assert!(
            fit.max_error < prev,
            "N = {n}: error {} not below {prev}",
            fit.max_error
        );
        prev = fit.max_error;
        let theory = aero::Theory::Unsteady {
            wagner: fit.terms.clone(),
            kussner: aero::KUSSNER.to_vec(),
        };
        let mm = flexfly::model::paper::to_matrix_model_with(
            &model,
            flexfly::units::Units::Us,
            "fit",
            &theory,
        );
        let g = general::stability(
            &mm,
            model.derived.rho,
            0.1 * model.v_dc,
            3.0 * model.v_dc,
            600,
        )
        .unwrap();
        let Some(f) = g.flutter.iter().find(|f| f.onset) else {
            panic!("N = {n}: no flutter; fit {:?}; {}", fit.terms, g.summary)
        };
        let v = f.speed;
        eprintln!(
            "N = {n}: max |error| {:.2e}, V_F {:.6} V_DC, p-k {:.6}, diff {:+.3e}",
            fit.max_error,
            v / model.v_dc,
            v_pk / model.v_dc,
            (v - v_pk) / v_pk
        );
        if n >= 4 {
            assert!(rel(v, v_pk) < 1e-3, "N = {n}: {v} vs p-k {v_pk}");
        }
    }
}

/// Bug: at wing positions where the aircraft diverges (x = 0.2, 0.22 of case 1), p-k reported the
/// real root's zero crossing as a "flutter" onset at 0 rad/s. A flutter crossing is oscillatory.
#[test]
fn pk_reports_no_zero_frequency_flutter() {
    for x in [0.2, 0.22, 0.3] {
        let sc = flexfly::scenario::load(
            &root().join("scenarios/case1_x045.toml"),
            &[format!("aircraft.wing_position={x}")],
        )
        .unwrap();
        let model = Model::new(&sc.aircraft, sc.flight.density);
        let p = pk::flutter(&model, &aero::theodorsen, &pk::PkOptions::default()).unwrap();
        for f in &p.flutter {
            assert!(
                f.frequency > 0.1,
                "x = {x}: p-k flutter at {} V_DC with omega = {}",
                f.speed_ratio,
                f.frequency
            );
        }
    }
}

/// Fixed bug: p-k on a statically unstable aircraft (x = 0.22) failed with "singular Newton
/// step" on the CLI's grid (0.02 .. 3 V_DC, 600 intervals): a tracked root turned real and its
/// crossing was bisected into s = 0, where det D(s) of the free-free aircraft is singular. Such
/// a crossing is not flutter; p-k with C = 1 now gives the eigen analysis's two crossings.
#[test]
fn regress_pk_real_root_through_zero_is_not_an_error() {
    let sc = flexfly::scenario::load(
        &root().join("scenarios/case1_x045.toml"),
        &["aircraft.wing_position=0.22".into()],
    )
    .unwrap();
    let model = Model::new(&sc.aircraft, sc.flight.density);
    let opts = pk::PkOptions {
        from_ratio: 0.02,
        to_ratio: 3.0,
        steps: 600,
        ..Default::default()
    };
    let p = pk::flutter(&model, &|_| C64::new(1.0, 0.0), &opts).unwrap();
    let qs = stability::quartic_crossings(&model, &SearchOptions::default()).unwrap();
    assert_eq!(
        p.flutter.len(),
        qs.flutter.len(),
        "{:?} vs {:?}",
        p.flutter,
        qs.flutter
    );
    assert!(!qs.flutter.is_empty());
    for (a, b) in p.flutter.iter().zip(&qs.flutter) {
        assert!(
            rel(a.speed_ratio, b.0) < 1e-8,
            "{} vs {}",
            a.speed_ratio,
            b.0
        );
        assert!(rel(a.frequency, b.1) < 1e-7, "{} vs {}", a.frequency, b.1);
        assert_eq!(a.onset, b.2);
    }
}
