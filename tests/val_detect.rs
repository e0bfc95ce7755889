//! Growth detection and time-domain validation against the eigenvalues, case 1 over 0.3-1.6 V_DC.

use std::path::Path;

use flexfly::detect::Verdict;
use flexfly::eigen;
use flexfly::ident::validate::{self, ValidateOptions};
use flexfly::scenario::{self, Scenario};
use flexfly::simulate;

fn scenario(file: &str, set: &[String]) -> Scenario {
    scenario::load(Path::new(file), set).unwrap()
}

fn at(ratio: f64) -> Scenario {
    scenario(
        "scenarios/flight_080_decaying.toml",
        &[format!("flight.speed_ratio={ratio}")],
    )
}

/// The most unstable of the four non-zero roots (the double zero root excluded).
fn most_unstable(sc: &Scenario, ratio: f64) -> eigen::C64 {
    let m = sc.paper_model();
    let r = eigen::quartic_roots(&eigen::quartic(&m.at_ratio(ratio))).unwrap();
    r.into_iter()
        .max_by(|a, b| {
            a.re.total_cmp(&b.re)
                .then(a.im.abs().total_cmp(&b.im.abs()))
        })
        .unwrap()
}

const RATIOS: [f64; 15] = [
    0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.87, 0.9, 1.0, 1.1, 1.2, 1.3, 1.5, 1.6,
];

#[test]
fn val_detection_verdict_matches_most_unstable_eigenvalue_0_3_to_1_6_vdc() {
    for r in RATIOS {
        let sc = at(r);
        let rep = simulate::run(&sc, &mut [], &mut |_| {}).unwrap();
        let lam = most_unstable(&sc, r);
        let d = &rep.detection;
        let want = if lam.re < 0.0 {
            Verdict::Stable
        } else if lam.im.abs() > 0.0 {
            Verdict::Flutter
        } else {
            Verdict::Divergence
        };
        assert_eq!(
            d.verdict, want,
            "V/V_DC = {r}: eigenvalue {lam}, detection {d:?}"
        );
        if want != Verdict::Stable {
            // Growth rate and frequency of the growing mode to 1e-3 relative of |lambda|.
            let id = eigen::C64::new(d.growth_rate, d.frequency);
            let target = eigen::C64::new(lam.re, lam.im.abs());
            assert!(
                (id - target).norm() / lam.norm() < 1e-3,
                "V/V_DC = {r}: identified {id}, eigen {lam}"
            );
        }
    }
}

#[test]
fn val_validate_passes_0_3_to_1_6_vdc_including_amplitude_limited_runs() {
    for r in RATIOS {
        let mut sc = at(r);
        sc.initial = Default::default();
        let v = validate::validate(&sc, &ValidateOptions::default()).unwrap();
        assert!(v.pass, "V/V_DC = {r}: {v:#?}");
        for m in &v.modes {
            assert!(
                m.rel_error <= 1e-3 || (m.note.is_some() && m.rel_error <= 1e-2),
                "{r}: {m:?}"
            );
        }
    }
    // At 1.5 V_DC the aperiodic root is +34/s: the amplitude limit ends the run within 0.1 s.
    let v = validate::validate(&at(1.5), &ValidateOptions::default()).unwrap();
    assert!(v.window[1] < 0.2, "window {:?}", v.window);
}

#[test]
fn val_time_domain_flutter_speed_matches_stability_to_1e3() {
    let sc = at(0.8);
    let search = validate::FlutterSearchOptions {
        from_ratio: 0.5,
        to_ratio: 1.2,
        steps: 14,
        rel_tol: 1e-5,
        ..Default::default()
    };
    let fs = validate::flutter_search(&sc, &search, &ValidateOptions::default()).unwrap();
    let (td, eig) = (fs.time_domain.unwrap(), fs.eigen.unwrap());
    assert!(
        (td - eig).abs() / eig < 1e-3,
        "time domain {td}, eigen {eig}"
    );
    assert!((fs.time_domain_frequency.unwrap() - 23.8).abs() < 0.1);
}

#[test]
fn val_gust_and_dryden_responses_get_a_verdict_without_false_flutter() {
    for file in ["scenarios/gust_1cos.toml", "scenarios/dryden.toml"] {
        let sc = scenario(file, &[]);
        let rep = simulate::run(&sc, &mut [], &mut |_| {}).unwrap();
        assert_eq!(
            rep.detection.verdict,
            Verdict::Stable,
            "{file}: {:?}",
            rep.detection
        );
        assert!(rep.peaks.iter().all(|p| p.max_abs.is_finite()));
    }
    // Above V_F the same gust excites flutter, and the detector says so.
    let sc = scenario(
        "scenarios/gust_1cos.toml",
        &["flight.speed_ratio=0.9".into(), "gust.0.fg=0.01".into()],
    );
    let rep = simulate::run(&sc, &mut [], &mut |_| {}).unwrap();
    assert_eq!(
        rep.detection.verdict,
        Verdict::Flutter,
        "{:?}",
        rep.detection
    );
}

#[test]
fn stop_on_growth_ends_the_run_and_keeps_the_history() {
    let sc = scenario(
        "scenarios/flight_088_flutter.toml",
        &["detection.stop_on_growth=true".into()],
    );
    let rep = simulate::run(&sc, &mut [], &mut |_| {}).unwrap();
    match rep.stop {
        simulate::StopReason::GrowthConfirmed { t_s } => {
            assert!(t_s < 3.0 && rep.t_end_s == t_s, "{t_s}")
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(rep.detection.verdict, Verdict::Flutter);
}

/// The monitor of the free-free paper aircraft: the three coordinates and their rates with the
/// double zero root (altitude and steady climb) projected out have rank 2n - 2 = 4, and the
/// monitor keeps four independent rows that do not see that root: M v = 0 for every vector of
/// the null space of A^2 (computed here by an SVD of A^2, independently of the projector).
#[test]
fn val_monitor_rows_are_independent_and_blind_to_the_rigid_body_roots() {
    let sc = at(0.8);
    let p = simulate::prepare(&sc).unwrap();
    let (m, order) = p.monitor();
    assert_eq!((m.nrows(), order), (4, 4), "rows and ERA order");
    let nm = p.sys.motion().nrows();
    let mm = m.columns(0, nm).into_owned();
    let sv = mm.clone().svd(false, false).singular_values;
    let (big, small) = (sv.max(), sv.min());
    assert!(small > 1e-6 * big, "rank 4: singular values {sv}");
    let a = p.sys.motion();
    let a2 = &a * &a;
    let svd = a2.clone().svd(false, true);
    let vt = svd.v_t.unwrap();
    let scale = a2.amax();
    let null: Vec<_> = (0..vt.nrows())
        .filter(|&i| svd.singular_values[i] < 1e-10 * scale)
        .map(|i| vt.row(i).transpose())
        .collect();
    assert_eq!(null.len(), 2, "the double zero root's null space of A^2");
    for v in null {
        let seen = (&mm * &v).amax();
        assert!(seen < 1e-9 * mm.amax(), "M v = {seen}");
    }
}
