//! A raised `Cancel` flag stops the long analyses with `Cancelled` (Python's Ctrl-C raises it;
//! `python/tests` checks the timing), and a flag never raised changes nothing.

use std::path::PathBuf;

use flexfly::cancel::Cancel;
use flexfly::error::{Error, NumericError};
use flexfly::scenario::Scenario;
use flexfly::stability::SearchOptions;

fn load(file: &str) -> Scenario {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    flexfly::scenario::load(&root.join(file), &[]).unwrap()
}

fn raised() -> Cancel {
    let c = Cancel::new();
    c.cancel();
    c
}

#[test]
fn a_raised_flag_stops_stability_on_every_crossing_method() {
    let sc = load("scenarios/case1_x045.toml");
    let m = sc.model();
    // At n = 3 both searches take the Hurwitz path; the eigenvalue grid and the continuation
    // are asked for by name below.
    for adaptive in [false, true] {
        let r =
            flexfly::sweep::analyze_model(&sc, &m, &SearchOptions::default(), adaptive, &raised());
        assert!(matches!(r, Err(NumericError::Cancelled)), "{r:?}");
    }
    use flexfly::analysis::general::{CrossingMethod, stability_cancellable};
    for method in [CrossingMethod::Eigenvalues, CrossingMethod::Continuation] {
        let r = stability_cancellable(
            m.as_ref(),
            sc.flight.density,
            10.0,
            900.0,
            50,
            method,
            &raised(),
        );
        assert!(
            matches!(r, Err(NumericError::Cancelled)),
            "{method:?}: {r:?}"
        );
    }
}

#[test]
fn a_flag_never_raised_leaves_stability_as_it_was() {
    let sc = load("scenarios/case1_x045.toml");
    let search = SearchOptions::default();
    let plain = flexfly::sweep::analyze(&sc, &search, false).unwrap();
    let watched =
        flexfly::sweep::analyze_model(&sc, &sc.model(), &search, false, &Cancel::new()).unwrap();
    assert_eq!(
        serde_json::to_string(&plain).unwrap(),
        serde_json::to_string(&watched).unwrap()
    );
}

#[test]
fn a_raised_flag_stops_margins_gust_loads_and_identify() {
    let canard = load("scenarios/control/case1_canard.toml");
    let r = flexfly::sweep::margins(&canard, &Default::default(), &raised());
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
    // A limit speed given: the open loop's search is skipped, the study itself stops.
    let req = flexfly::sweep::MarginRequest {
        limit_speed_ratio: Some(0.8669),
        ..Default::default()
    };
    let r = flexfly::sweep::margins(&canard, &req, &raised());
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");

    let gust = load("scenarios/gust_1cos.toml");
    let r = flexfly::sim::gust_loads::run(&gust, &Default::default(), &raised());
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");

    use flexfly::ident::data::{Record, Times};
    let rows: Vec<Vec<f64>> = (0..2000)
        .map(|k| {
            let t = k as f64 * 1e-2;
            vec![(-0.1 * t).exp() * (3.0 * t).cos()]
        })
        .collect();
    let rec = Record::from_samples(
        vec!["y".into()],
        rows,
        Times::Interval { dt: 1e-2, t0: 0.0 },
    )
    .unwrap();
    let opts = flexfly::ident::modal::Options::default();
    let r = flexfly::ident::modal::identify_segments(&rec, &opts, 4, &raised());
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
    let id = flexfly::ident::modal::identify_segments(&rec, &opts, 4, &Cancel::new()).unwrap();
    assert!(
        id.modes.iter().any(|m| (m.frequency - 3.0).abs() < 1e-3),
        "the unraised flag's identification finds the 3 rad/s mode: {:?}",
        id.modes
    );
}

#[test]
fn cancelled_as_a_library_error_is_cancelled() {
    let e: Error = NumericError::Cancelled.into();
    assert!(matches!(e, Error::Cancelled));
    assert!(!e.is_bad_input());
}
