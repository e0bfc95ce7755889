//! Property tests (proptest, a bounded number of cases per CI run; `PROPTEST_CASES` raises it):
//! random TOML through the scenario parser, validation and model build never panics; random
//! valid scenarios (any aircraft in the documented ranges, quasi-steady or unsteady, gusts)
//! either fail with an error value or give finite samples and finite stability results.

use std::path::Path;

use proptest::prelude::*;

const GOOD: &str = include_str!("../scenarios/case1_x045.toml");

/// `cases` cases (`PROPTEST_CASES` raises it). Under CI (`CI` set) a fixed seed, so every CI
/// run tries the same cases; elsewhere a random one. A failing case is saved in
/// `tests/fuzz_scenarios.proptest-regressions` (commit it) and replayed first on every run.
fn config(cases: u32) -> ProptestConfig {
    use proptest::test_runner::{FileFailurePersistence, RngSeed};
    let ci = std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0");
    let base = ProptestConfig::default();
    ProptestConfig {
        cases: match std::env::var("PROPTEST_CASES") {
            Ok(_) => base.cases.max(cases),
            Err(_) => cases,
        },
        rng_seed: if ci {
            RngSeed::Fixed(0xf1e7_f1e7)
        } else {
            RngSeed::Random
        },
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..base
    }
}

const KEYS: &[&str] = &[
    "aircraft.sweep_deg",
    "aircraft.mass_ratio",
    "aircraft.fuselage_gyration",
    "aircraft.wing_gyration",
    "aircraft.semichord",
    "aircraft.semi_span",
    "aircraft.bending_frequency",
    "aircraft.mass_per_area",
    "aircraft.lift_slope",
    "aircraft.wing_position",
    "aircraft.stabilizer_position",
    "aircraft.stabilizer_effectiveness",
    "flight.altitude",
    "flight.speed_ratio",
    "flight.speed",
    "flight.density",
    "initial.pitch_deg",
    "initial.plunge",
    "simulation.duration",
    "simulation.output_rate",
    "simulation.method",
    "simulation.rtol",
    "simulation.atol",
    "simulation.step",
    "detection.window",
    "aerodynamics.theory",
    "aerodynamics.wagner",
    "aerodynamics.fit_terms",
    "aerodynamics.fit_k_max",
    "units",
    "name",
    "model.file",
    "nosuch.key",
];

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:?}").replace("NaN", "nan")),
        (-1e3f64..1e3).prop_map(|x| format!("{x:?}")),
        any::<i64>().prop_map(|x| x.to_string()),
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("-0.0".to_string()),
        Just("1e308".to_string()),
        Just("true".to_string()),
        "[a-z_ ]{0,12}".prop_map(|s| format!("{s:?}")),
        Just("\"unsteady\"".to_string()),
        Just("\"fit\"".to_string()),
        Just("\"rk4\"".to_string()),
        Just("[[0.165, 0.0455], [0.335, 0.3]]".to_string()),
        Just("[]".to_string()),
        Just("{ a = 1 }".to_string()),
    ]
}

/// TOML text: the bundled scenario with random overrides in its own sections, random extra
/// lines, random truncation, or random bytes.
fn toml_text() -> impl Strategy<Value = String> {
    let edits = prop::collection::vec((prop::sample::select(KEYS), value()), 0..6);
    prop_oneof![
        4 => edits.prop_map(|edits| {
            let mut text = GOOD.to_string();
            for (key, v) in edits {
                match key.split_once('.') {
                    Some((section, k)) => text.push_str(&format!("\n[{section}]\n{k} = {v}\n")),
                    None => text = format!("{key} = {v}\n{text}"),
                }
            }
            text
        }),
        1 => (0usize..GOOD.len()).prop_map(|n| GOOD[..n].to_string()),
        1 => prop::collection::vec(any::<u8>(), 0..400).prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
        1 => "[\\[\\]a-z_.=\"0-9 \n\\-]{0,200}",
    ]
}

proptest! {
    #![proptest_config(config(300))]

    /// Parse, validate, build the model and its state space: errors are values, never panics.
    #[test]
    fn random_toml_never_panics(text in toml_text(), set in prop::option::of((prop::sample::select(KEYS), value()))) {
        let set: Vec<String> = set.into_iter().map(|(k, v)| format!("{k}={v}")).collect();
        if let Ok(sc) = flexfly::scenario::from_str(&text, Path::new("fuzz.toml"), &set)
            && sc.model_file().is_none() {
                let _ = flexfly::simulate::prepare(&sc);
                let _ = flexfly::sweep::analyze(&sc, &flexfly::stability::SearchOptions { steps: 40, ..Default::default() }, false);
            }
    }
}

/// A valid scenario: aircraft parameters anywhere in the documented ranges (log-uniform where
/// the range spans decades), a speed ratio, maybe unsteady aerodynamics and a gust, 0.2 s.
fn valid_scenario() -> impl Strategy<Value = Vec<String>> {
    let log = |lo: f64, hi: f64| (lo.ln()..hi.ln()).prop_map(f64::exp);
    (
        (
            -80.0f64..-5.0,
            log(1e-3, 10.0),
            0.0f64..2.0,
            log(1e-2, 1.0),
            log(1.0, 100.0),
        ),
        (
            log(1.0, 500.0),
            log(0.1, 100.0),
            0.5f64..10.0,
            -2.0f64..2.0,
            -2.0f64..2.0,
            0.0f64..1.0,
        ),
        (log(0.02, 3.0), any::<bool>(), 0usize..4, -10.0f64..10.0),
    )
        .prop_map(
            |((sweep, mu, rg, b, l), (wb, m, cla, x, d, eta), (ratio, unsteady, gust, pitch))| {
                let mut set = vec![
                    format!("aircraft.sweep_deg={sweep:?}"),
                    format!("aircraft.mass_ratio={mu:?}"),
                    format!("aircraft.fuselage_gyration={rg:?}"),
                    format!("aircraft.semichord={b:?}"),
                    format!("aircraft.semi_span={l:?}"),
                    format!("aircraft.bending_frequency={wb:?}"),
                    format!("aircraft.mass_per_area={m:?}"),
                    format!("aircraft.lift_slope={cla:?}"),
                    format!("aircraft.wing_position={x:?}"),
                    format!("aircraft.stabilizer_position={d:?}"),
                    format!("aircraft.stabilizer_effectiveness={eta:?}"),
                    format!("flight.speed_ratio={ratio:?}"),
                    format!("initial.pitch_deg={pitch:?}"),
                    "simulation.duration=0.2".to_string(),
                ];
                if unsteady {
                    set.push("aerodynamics.theory=\"unsteady\"".into());
                }
                set.push(
                    [
                        "",
                        "gust.0.type=\"one_minus_cosine\"",
                        "gust.0.type=\"sharp_edged\"",
                        "gust.0.type=\"dryden\"",
                    ][gust]
                        .to_string(),
                );
                set.retain(|s| !s.is_empty());
                set
            },
        )
}

/// What a scenario inside the documented ranges may still be refused for: the physics.
const PHYSICS_REFUSALS: &[&str] = &["mass matrix", "V_DC"];

fn gust_section(set: &[String]) -> String {
    match set.iter().find(|s| s.starts_with("gust.0.type=")) {
        Some(s) => {
            let ty = s.trim_start_matches("gust.0.type=");
            let extra = match ty {
                "\"one_minus_cosine\"" => "amplitude = 5.0\ngradient = 20.0",
                "\"sharp_edged\"" => "amplitude = 2.0",
                _ => "sigma = 3.0\nseed = 4",
            };
            format!("\n[[gust]]\ntype = {ty}\n{extra}\n")
        }
        None => String::new(),
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// Any valid scenario simulates to finite samples (or stops with an error value: a blow-up
    /// is reported, never written), and its stability result has finite numbers.
    #[test]
    fn random_valid_scenarios_give_finite_outputs(set in valid_scenario()) {
        let text = format!("{GOOD}{}", gust_section(&set));
        let set: Vec<String> = set.into_iter().filter(|s| !s.starts_with("gust.")).collect();
        // Some combinations are outside the physics (a mass matrix that is not positive
        // definite, no V_DC): those are validation errors, which is fine; any other refusal of
        // values inside the documented ranges is a failure.
        let sc = match flexfly::scenario::from_str(&text, Path::new("valid.toml"), &set) {
            Ok(sc) => sc,
            Err(e) => {
                let m = e.to_string();
                prop_assert!(PHYSICS_REFUSALS.iter().any(|r| m.contains(r)), "refused: {m}");
                return Ok(());
            }
        };
        struct Finite(usize, bool);
        impl flexfly::observe::Observer for Finite {
            fn chunk(&mut self, t_s: &[f64], values: &[f64], _channels: usize) -> Result<(), flexfly::error::Error> {
                self.0 += t_s.len();
                self.1 &= t_s.iter().chain(values).all(|v| v.is_finite());
                Ok(())
            }
            fn state(&mut self, _t_s: f64, x: &nalgebra::DVector<f64>) -> Result<(), flexfly::error::Error> {
                self.1 &= x.iter().all(|v| v.is_finite());
                Ok(())
            }
            fn wants_state(&self) -> bool {
                true
            }
        }
        let mut obs = Finite(0, true);
        let report = flexfly::simulate::run(&sc, &mut [&mut obs], &mut |_| {})
            .map(|r| serde_json::to_value(&r).unwrap());
        prop_assert!(obs.1, "a non-finite sample reached an observer");
        if let Ok(r) = report {
            prop_assert!(obs.0 > 0);
            prop_assert!(!r.to_string().contains("NaN"));
        }
        if let Ok(st) = flexfly::sweep::analyze(&sc, &flexfly::stability::SearchOptions { steps: 60, ..Default::default() }, false) {
            prop_assert!(st.flutter.iter().all(|f| f.speed.is_finite() && f.frequency.is_finite()));
            prop_assert!(st.divergence.iter().all(|d| d.speed.is_finite()));
        }
    }
}
