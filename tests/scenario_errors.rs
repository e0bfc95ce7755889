//! Scenario validation: exact error messages naming the file, the key and what was expected.

use std::path::Path;

use flexfly::scenario::{self};

use flexfly::model::SpeedSpec;

const GOOD: &str = include_str!("../scenarios/case1_x045.toml");

fn err(text: &str, set: &[&str]) -> String {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    scenario::from_str(text, Path::new("s.toml"), &set)
        .unwrap_err()
        .to_string()
}

#[test]
fn bundled_case1_parses_with_paper_values() {
    let sc = scenario::from_str(GOOD, Path::new("s.toml"), &[]).unwrap();
    assert_eq!(sc.aircraft, flexfly::model::paper::Aircraft::default());
    assert_eq!(sc.flight.speed, SpeedSpec::Ratio(0.9));
}

#[test]
fn unknown_key_names_file_key_and_alternatives() {
    let e = err(&GOOD.replace("bending_frequency", "bendng_frequency"), &[]);
    assert!(
        e.starts_with(
            "s.toml: unknown key `aircraft.bendng_frequency`; expected one of `sweep_deg`"
        ),
        "{e}"
    );
}

#[test]
fn missing_key_is_named() {
    let e = err(&GOOD.replace("semi_span = 15.0\n", ""), &[]);
    assert_eq!(e, "s.toml: missing key `aircraft.semi_span`");
}

#[test]
fn out_of_range_values_say_what_was_expected() {
    assert_eq!(
        err(GOOD, &["aircraft.mass_ratio=-0.1"]),
        "s.toml: the override `aircraft.mass_ratio=-0.1`: expected a number > 0, found -0.1"
    );
    assert_eq!(
        err(GOOD, &["aircraft.sweep_deg=-95"]),
        "s.toml: the override `aircraft.sweep_deg=-95`: expected a forward sweep angle, -90 < sweep_deg < 0 (V_DC, the reference speed, exists only for forward sweep), found -95"
    );
    assert_eq!(
        err(GOOD, &["aircraft.bending_frequency=0"]),
        "s.toml: the override `aircraft.bending_frequency=0`: expected a number > 0, found 0"
    );
}

/// Bug: `--set flight.speed=1800` on a file that gives `speed_ratio` (or `--set
/// flight.speed_ratio` on one that gives `speed`, as `validate scenarios/lag_section.toml`) was
/// refused as "found both"; the override now replaces the other key.
#[test]
fn regress_a_speed_override_replaces_the_other_speed_key() {
    let sc = scenario::from_str(GOOD, Path::new("s.toml"), &["flight.speed=1800".into()]).unwrap();
    assert_eq!(sc.flight.speed, SpeedSpec::Speed(1800.0));
    let by_speed = GOOD.replace("speed_ratio = 0.9\n", "speed = 1800\n");
    let sc = scenario::from_str(
        &by_speed,
        Path::new("s.toml"),
        &["flight.speed_ratio=0.5".into()],
    )
    .unwrap();
    assert_eq!(sc.flight.speed, SpeedSpec::Ratio(0.5));
}

#[test]
fn speed_and_speed_ratio_exactly_one() {
    assert_eq!(
        err(
            &GOOD.replace("speed_ratio = 0.9\n", "speed_ratio = 0.9\nspeed = 1800\n"),
            &[]
        ),
        "s.toml: `flight.speed`: expected exactly one of flight.speed and flight.speed_ratio, found both"
    );
    assert_eq!(
        err(GOOD, &["flight.speed=1800", "flight.speed_ratio=0.8"]),
        "s.toml: the override `flight.speed_ratio=0.8`: expected one of flight.speed and flight.speed_ratio, not both (`flight.speed` is set too)"
    );
    assert_eq!(
        err(&GOOD.replace("speed_ratio = 0.9\n", ""), &[]),
        "s.toml: `flight.speed`: expected exactly one of flight.speed and flight.speed_ratio, found neither"
    );
}

#[test]
fn wrong_type_names_key() {
    let e = err(GOOD, &["aircraft.mass_ratio=\"heavy\""]);
    assert_eq!(
        e,
        "s.toml: the override `aircraft.mass_ratio=\"heavy\"`: expected a number, found the text \"heavy\""
    );
}

#[test]
fn negative_density_is_rejected() {
    let e = err(GOOD, &["flight.density=-1"]);
    assert_eq!(
        e,
        "s.toml: the override `flight.density=-1`: expected a number > 0, found -1"
    );
}

#[test]
fn set_override_of_unknown_section_key_is_an_error() {
    let e = err(GOOD, &["aircraft.wingspan=3"]);
    assert!(
        e.starts_with(
            "s.toml: the override `aircraft.wingspan=3`: expected a known key (one of `sweep_deg`"
        ),
        "{e}"
    );
    let e = err(GOOD, &["nonsense"]);
    assert_eq!(
        e,
        "s.toml: the override `nonsense`: expected section.key=value"
    );
}

#[test]
fn set_override_changes_value_before_validation() {
    let sc = scenario::from_str(
        GOOD,
        Path::new("s.toml"),
        &[
            "aircraft.wing_position=0.33".into(),
            "flight.speed_ratio=0.5".into(),
        ],
    )
    .unwrap();
    assert_eq!(sc.aircraft.wing_position, 0.33);
    assert_eq!(sc.flight.speed, SpeedSpec::Ratio(0.5));
}

#[test]
fn gust_keys_are_checked_per_type() {
    let text = format!(
        "{GOOD}\n[[gust]]\ntype = \"sine\"\namplitude = 3.0\nfrequency = 20.0\ngradient = 100.0\n"
    );
    let e = err(&text, &[]);
    assert_eq!(
        e,
        "s.toml: unknown key `gust[0].gradient`; expected for type = \"sine\" one of `type`, `start`, `amplitude`, `frequency`, `frequency_end`, `duration`"
    );
    let text = format!("{GOOD}\n[[gust]]\ntype = \"gale\"\n");
    assert_eq!(
        err(&text, &[]),
        "s.toml: `gust[0].type`: expected \"one_minus_cosine\", \"sharp_edged\", \"sine\", \"dryden\", \"von_karman\" or \"table\", found \"gale\""
    );
    let text = format!(
        "{GOOD}\n[[gust]]\ntype = \"one_minus_cosine\"\ngradient = 500.0\namplitude = \"cs25\"\nfg = 1.0\n"
    );
    assert_eq!(
        err(&text, &[]),
        "s.toml: `gust[0].gradient`: expected a gust gradient H within 30 to 350 ft (9 to 107 m), found 500"
    );
}

#[test]
fn syntax_error_names_file() {
    let e = err("name = ", &[]);
    assert!(e.starts_with("s.toml: not valid TOML:"), "{e}");
}

#[test]
fn aerodynamics_section_errors_name_the_key() {
    let with = |extra: &str| format!("{GOOD}\n[aerodynamics]\n{extra}\n");
    assert_eq!(
        err(&with("theory = \"potential\""), &[]),
        "s.toml: `aerodynamics.theory`: expected \"quasi_steady\" or \"unsteady\", found \"potential\""
    );
    assert_eq!(
        err(&with("wagner = [[0.2, 0.1]]"), &[]),
        "s.toml: `aerodynamics.wagner`: expected terms only with theory = \"unsteady\", found quasi_steady"
    );
    assert_eq!(
        err(&with("theory = \"unsteady\"\nwagner = [[0.2, -0.1]]"), &[]),
        "s.toml: `aerodynamics.wagner[0]`: expected [A, b] with A > 0 and b > 0 (finite), found [0.2, -0.1]"
    );
    assert_eq!(
        err(
            &with("theory = \"unsteady\"\nwagner = [[0.6, 0.1], [0.5, 1.0]]"),
            &[]
        ),
        "s.toml: `aerodynamics.wagner`: expected amplitudes summing below 1 (C(inf) = 1 - sum A > 0), found 1.1"
    );
    assert!(
        err(&with("theory = \"unsteady\"\nlag = 3"), &[])
            .starts_with("s.toml: unknown key `aerodynamics.lag`")
    );
}

/// The unsteady paper aircraft flies as a Roger-form model with 2 motion and 2 gust poles;
/// quasi-steady (the default, or said explicitly) as one without lag states.
#[test]
fn unsteady_theory_builds_the_lag_state_model() {
    let sc = scenario::from_str(
        &format!("{GOOD}\n[aerodynamics]\ntheory = \"unsteady\"\n"),
        Path::new("s.toml"),
        &[],
    )
    .unwrap();
    assert!(sc.is_paper() && sc.model_file().is_none());
    let m = sc.model();
    assert!(m.source.as_os_str().is_empty());
    assert_eq!((m.lags.len(), m.gust_lags.len()), (2, 2));
    assert_eq!(m.lags[1].0, 0.3);
    let qs = scenario::from_str(
        &format!("{GOOD}\n[aerodynamics]\ntheory = \"quasi_steady\"\n"),
        Path::new("s.toml"),
        &[],
    )
    .unwrap();
    assert!(qs.is_paper() && qs.model_file().is_none());
    assert_eq!((qs.model().lags.len(), qs.model().gust_lags.len()), (0, 0));
}

#[test]
fn wagner_fit_keys() {
    let with = |extra: &str| format!("{GOOD}\n[aerodynamics]\n{extra}\n");
    assert_eq!(
        err(&with("theory = \"unsteady\"\nfit_terms = 3"), &[]),
        "s.toml: `aerodynamics.fit_terms`: expected fit_terms and fit_k_max only with wagner = \"fit\", found no fit"
    );
    assert_eq!(
        err(
            &with("theory = \"unsteady\"\nwagner = \"fit\"\nfit_terms = 0"),
            &[]
        ),
        "s.toml: `aerodynamics.fit_terms`: expected an integer from 1 to 16, found 0"
    );
    assert_eq!(
        err(&with("theory = \"unsteady\"\nwagner = \"jones\""), &[]),
        "s.toml: `aerodynamics.wagner`: expected [[A, b], ...] pairs of numbers, or \"fit\", found string"
    );
    let sc = scenario::from_str(
        &with("theory = \"unsteady\"\nwagner = \"fit\"\nfit_terms = 2"),
        Path::new("s.toml"),
        &[],
    )
    .unwrap();
    let fit = sc.wagner_fit.as_ref().expect("fit");
    assert_eq!(fit.terms.len(), 2);
    assert_eq!(sc.model().lags.len(), 2);
}

/// Extreme aircraft values are bad input (exit 2, key named, a short number), not a numerical
/// failure deep in the analysis.
#[test]
fn extreme_aircraft_values_are_out_of_the_physical_range() {
    assert_eq!(
        err(GOOD, &["aircraft.mass_ratio=1e308"]),
        "s.toml: the override `aircraft.mass_ratio=1e308`: expected a number from 1e-6 to 100 (the physical range flexfly accepts), found 1e308"
    );
    assert_eq!(
        err(GOOD, &["aircraft.mass_per_area=1e-300"]),
        "s.toml: the override `aircraft.mass_per_area=1e-300`: expected a number from 0.001 to 1e6 (the physical range flexfly accepts), found 1e-300"
    );
    for kv in [
        "aircraft.bending_frequency=1e300",
        "aircraft.lift_slope=1e308",
        "aircraft.semi_span=1e9",
        "aircraft.wing_position=1e5",
    ] {
        let e = err(GOOD, &[kv]);
        assert!(
            e.contains("the physical range flexfly accepts") && e.len() < 200,
            "{kv}: {e}"
        );
    }
}
