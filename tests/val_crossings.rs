//! The two ways of finding stability crossings against each other: Hurwitz tests on the
//! characteristic polynomial (the default for small models) against the largest real part of the
//! real-Schur eigenvalues at every grid speed, for quasi-steady, lag-state (Jones, fitted N = 6)
//! and bundled model files, over the paper's speed range.

use flexfly::analysis::general::{self, CrossingMethod, Stability};
use flexfly::model::Aeroelastic;
use flexfly::model::Model;
use flexfly::model::matrices::MatrixModel;

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

fn agree(name: &str, hurwitz: &Stability, eigen: &Stability) {
    // Every eigenvalue crossing (margin sign changes) is a Hurwitz crossing with the same speed,
    // frequency, direction and label; Hurwitz may also see a second mode crossing while another is
    // already unstable, which the margin cannot.
    for e in &eigen.flutter {
        let h = hurwitz
            .flutter
            .iter()
            .min_by(|a, b| rel(a.speed, e.speed).total_cmp(&rel(b.speed, e.speed)))
            .unwrap_or_else(|| panic!("{name}: no Hurwitz crossing; eigen {e:?}"));
        assert!(
            rel(h.speed, e.speed) < 1e-9,
            "{name}: flutter {} vs eigen {}",
            h.speed,
            e.speed
        );
        assert!(
            rel(h.frequency, e.frequency) < 1e-7,
            "{name}: omega {} vs {}",
            h.frequency,
            e.frequency
        );
        assert_eq!(h.onset, e.onset, "{name}: onset at {}", e.speed);
        assert_eq!(h.mode, e.mode, "{name}: mode at {}", e.speed);
    }
    assert_eq!(
        hurwitz.divergence.len(),
        eigen.divergence.len(),
        "{name}: divergence {:?} vs {:?}",
        hurwitz.divergence,
        eigen.divergence
    );
    for (h, e) in hurwitz.divergence.iter().zip(&eigen.divergence) {
        assert!(
            rel(h.speed, e.speed) < 1e-9,
            "{name}: divergence {} vs {}",
            h.speed,
            e.speed
        );
        assert_eq!(h.onset, e.onset);
    }
    assert_eq!(hurwitz.critical, eigen.critical, "{name}");
    assert_eq!(hurwitz.zero_roots, eigen.zero_roots);
    let (a, b) = (
        hurwitz.critical_speed.unwrap_or(0.0),
        eigen.critical_speed.unwrap_or(0.0),
    );
    assert!(
        a == b || rel(a, b) < 1e-9,
        "{name}: critical speed {a} vs {b}"
    );
}

fn both(name: &str, m: &dyn Aeroelastic, rho: f64, v0: f64, v1: f64, steps: usize) -> Stability {
    let h = general::stability_with(m, rho, v0, v1, steps, CrossingMethod::Hurwitz).unwrap();
    let e = general::stability_with(m, rho, v0, v1, steps, CrossingMethod::Eigenvalues).unwrap();
    eprintln!("{name}: {}", h.summary);
    agree(name, &h, &e);
    // Auto picks the polynomial for these small models.
    assert_eq!(general::stability(m, rho, v0, v1, steps).unwrap(), h);
    h
}

#[test]
fn val_hurwitz_crossings_equal_eigenvalue_crossings() {
    let fit6 = flexfly::aero::fit_wagner(6, 1.0).terms;
    for scenario in [
        "case1_x045.toml",
        "case1_x033.toml",
        "case2_x030_d-1.5.toml",
        "case2_x035.toml",
        "case2_x025.toml",
    ] {
        let sc = flexfly::scenario::load(&root().join("scenarios").join(scenario), &[]).unwrap();
        let model = Model::new(&sc.aircraft, sc.flight.density);
        let (v0, v1) = (0.02 * model.v_dc, 3.0 * model.v_dc);
        let theories = [
            ("quasi-steady", flexfly::aero::Theory::QuasiSteady),
            (
                "jones",
                flexfly::aero::Theory::Unsteady {
                    wagner: flexfly::aero::JONES_WAGNER.to_vec(),
                    kussner: flexfly::aero::KUSSNER.to_vec(),
                },
            ),
            (
                "fit6",
                flexfly::aero::Theory::Unsteady {
                    wagner: fit6.clone(),
                    kussner: flexfly::aero::KUSSNER.to_vec(),
                },
            ),
        ];
        for (tname, theory) in theories {
            let mm = flexfly::model::paper::to_matrix_model_with(&model, sc.units, "x", &theory);
            // A coarser grid too: other patches, brackets and polish starts.
            both(
                &format!("{scenario} {tname} 200"),
                &mm,
                model.derived.rho,
                v0,
                v1,
                200,
            );
            let h = both(
                &format!("{scenario} {tname}"),
                &mm,
                model.derived.rho,
                v0,
                v1,
                600,
            );
            if tname == "quasi-steady" {
                // And the paper's own quartic analysis.
                let st = flexfly::stability::quartic_crossings(
                    &model,
                    &flexfly::stability::SearchOptions::default(),
                )
                .unwrap();
                assert_eq!(h.flutter.len(), st.flutter.len(), "{scenario}");
                for (a, b) in h.flutter.iter().zip(&st.flutter) {
                    assert!(
                        rel(a.speed, b.0 * model.v_dc) < 1e-9 && a.onset == b.2,
                        "{scenario}: {a:?} vs {b:?}"
                    );
                }
            }
        }
    }
    for (file, rho, v0, v1) in [
        ("typical_section.toml", 1.225, 0.5, 75.0),
        ("lag_section.toml", 1.225, 0.5, 75.0),
    ] {
        let mm = MatrixModel::load(&root().join("scenarios/models").join(file)).unwrap();
        both(file, &mm, rho, v0, v1, 300);
    }
}
