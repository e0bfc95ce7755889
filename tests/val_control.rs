//! The control loop: what closing it must leave alone and what it must change, against analytic
//! results and limits; bad laws are refused naming the key.

use std::path::Path;

use flexfly::analysis::general::{self, C64};
use flexfly::model::matrices::MatrixModel;
use flexfly::scenario::{self, Scenario};

const CANARD: &str = include_str!("../scenarios/control/case1_canard.toml");
const CASE1: &str = include_str!("../scenarios/case1_x045.toml");
const UNSTEADY: &str = include_str!("../scenarios/case1_x045_unsteady.toml");

fn load(text: &str, set: &[&str]) -> Scenario {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    scenario::from_str(text, Path::new("s.toml"), &set).unwrap()
}

fn err(text: &str, set: &[&str]) -> String {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    scenario::from_str(text, Path::new("s.toml"), &set)
        .unwrap_err()
        .to_string()
}

fn roots(m: &MatrixModel, rho: f64, v: f64) -> Vec<C64> {
    let (_, sys) = general::system_at(m, rho, v).unwrap();
    general::eigenvalues(&sys).unwrap()
}

/// Every root of `a` within `tol` (relative to the largest) of one of `b`, and as many.
fn same_roots(a: &[C64], b: &[C64], tol: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let worst = a
        .iter()
        .map(|x| {
            b.iter()
                .map(|y| (x - y).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
        / scale;
    assert!(worst < tol, "roots differ by {worst:e} relative");
    worst
}

/// A loop with a second-order actuator (omega, zeta) and the given gains on pitch, pitch rate,
/// tip deflection and tip rate, appended to `base`.
fn with_loop(base: &str, omega: Option<f64>, gain: [f64; 4]) -> String {
    let actuator = omega.map_or(String::new(), |w| {
        format!("actuator = {{ natural_frequency = {w:?}, damping = 0.7 }}\n")
    });
    format!(
        "{base}\n[[control.surface]]\nname = \"canard\"\nkind = \"stabilizer\"\nunit = \"deg\"\n{actuator}\n[control.law]\nkind = \"gain\"\nsensors = [\"pitch\", \"pitch_rate\", \"tip_deflection\", \"tip_rate\"]\ngain = [[{:?}, {:?}, {:?}, {:?}]]\n",
        gain[0], gain[1], gain[2], gain[3]
    )
}

#[test]
fn val_zero_gain_leaves_the_airframe_roots_and_adds_the_actuator_pair() {
    // Analytic: with G = 0 the actuator row is decoupled (delta'' + 2 zeta w delta' + w^2
    // delta = 0) and the airframe rows see a delta that stays zero, so the closed loop's roots
    // are the open loop's and -zeta w +- i w sqrt(1 - zeta^2); under either aerodynamic theory.
    // With lag states the actuator's coordinate has its own, fed by delta' = 0: one more root
    // per lag pole, at its rate -gamma_j V / b_r.
    for base in [CASE1, UNSTEADY] {
        let sc = load(&with_loop(base, Some(125.0), [0.0; 4]), &[]);
        let open = sc.plant.open_model().clone();
        let rho = sc.flight.density;
        for ratio in [0.3, 0.8669, 1.2] {
            let v = ratio * open.reference_speed.unwrap();
            let mut expected = roots(&open, rho, v);
            let (w, z) = (125.0_f64, 0.7_f64);
            let wd = w * (1.0 - z * z).sqrt();
            expected.push(C64::new(-z * w, wd));
            expected.push(C64::new(-z * w, -wd));
            for (gamma, _) in &open.lags {
                expected.push(C64::new(-gamma * v / open.reference_length, 0.0));
            }
            let got = roots(&sc.model(), rho, v);
            same_roots(&got, &expected, 1e-11);
        }
    }
}

/// `with_loop` with a first-order actuator of time constant `t` [s].
fn with_first_order(base: &str, t: f64, gain: [f64; 4]) -> String {
    with_loop(base, Some(125.0), gain).replace(
        "actuator = { natural_frequency = 125.0, damping = 0.7 }",
        &format!("actuator = {{ time_constant = {t:?} }}"),
    )
}

#[test]
fn val_zero_gain_on_a_first_order_actuator_adds_its_pole_and_a_neutral_root() {
    // Analytic: with G = 0, T delta' + delta = 0 is decoupled: one real root at -1/T. delta is
    // a state of the law, the velocity of a neutral coordinate: one root at s = 0, and (with
    // lag states) that coordinate's own lag states, fed by delta = 0: -gamma_j V / b_r each.
    let t = 0.02;
    for base in [CASE1, UNSTEADY] {
        let sc = load(&with_first_order(base, t, [0.0; 4]), &[]);
        let open = sc.plant.open_model().clone();
        assert_eq!(sc.model().dofs.len(), open.dofs.len() + 1);
        let rho = sc.flight.density;
        for ratio in [0.3, 0.8669, 1.2] {
            let v = ratio * open.reference_speed.unwrap();
            let mut expected = roots(&open, rho, v);
            expected.push(C64::new(-1.0 / t, 0.0));
            expected.push(C64::new(0.0, 0.0));
            for (gamma, _) in &open.lags {
                expected.push(C64::new(-gamma * v / open.reference_length, 0.0));
            }
            same_roots(&roots(&sc.model(), rho, v), &expected, 1e-11);
        }
    }
}

#[test]
fn val_a_first_order_actuator_is_the_overdamped_limit_of_second_order_ones() {
    // omega^2 / (s^2 + 2 zeta omega s + omega^2) with omega = 2 zeta / T is, as zeta grows,
    // 1 / (T s + 1 + (T s)^2 / (4 zeta^2)): its slow pole tends to -1/T and the fast one
    // (-4 zeta^2 / T) leaves. The closed loop's roots tend to the first-order loop's as
    // 1 / zeta^2 (each tenfold zeta, a hundredfold closer); the first order's extra neutral
    // root matches the airframe's rigid one.
    let t = 0.01;
    let gain = [0.0, 0.2, 5.6, 0.08];
    let first = load(&with_first_order(CASE1, t, gain), &[]);
    let rho = first.flight.density;
    let v = 0.9536 * first.model().reference_speed.unwrap();
    let fo = roots(&first.model(), rho, v);
    let errs: Vec<f64> = [10.0, 100.0]
        .iter()
        .map(|z: &f64| {
            let text = with_loop(CASE1, Some(2.0 * z / t), gain)
                .replace("damping = 0.7", &format!("damping = {z:?}"));
            let so = roots(&load(&text, &[]).model(), rho, v);
            fo.iter()
                .map(|x| {
                    so.iter()
                        .map(|y| (x - y).norm())
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(0.0, f64::max)
                * t
        })
        .collect();
    assert!(errs[0] > 50.0 * errs[1], "{errs:?}");
    assert!(errs[1] < 3e-5, "{errs:?}");
    // And it is a loop: the first-order actuator keeps the bundled law stable at 1.1 V_F.
    assert!(
        general::growing_root(first.model().as_ref(), rho, v)
            .unwrap()
            .is_none()
    );
}

#[test]
fn val_an_ideal_actuator_is_the_limit_of_ever_faster_ones() {
    // delta = u_c is the limit omega -> infinity of the second-order actuator: the closed-loop
    // flutter onset converges to the ideal actuator's (as 1/omega: the actuator's lag
    // 2 zeta / omega is what separates them).
    let gain = [0.0, 0.2, 5.6, 0.08];
    let rho = load(CASE1, &[]).flight.density;
    let onset = |omega: Option<f64>| {
        let sc = load(&with_loop(CASE1, omega, gain), &[]);
        let m = sc.model();
        let r = m.reference_speed.unwrap();
        let st = general::stability(m.as_ref(), rho, 0.3 * r, 2.0 * r, 400).unwrap();
        st.critical_speed.unwrap() / r
    };
    let ideal = onset(None);
    let errs: Vec<f64> = [1e3, 1e4, 1e5]
        .iter()
        .map(|w| (onset(Some(*w)) - ideal).abs())
        .collect();
    // Each tenfold faster actuator brings the onset at least five times closer.
    assert!(
        errs[0] > 5.0 * errs[1] && errs[1] > 5.0 * errs[2],
        "{errs:?}"
    );
    assert!(errs[2] < 1e-4 * ideal, "{errs:?} against {ideal}");
    // And the loop does something: the ideal loop's first instability is not the open loop's.
    let open = onset(None).max(0.0);
    let sc = load(CASE1, &[]);
    let m = sc.model();
    let r = m.reference_speed.unwrap();
    let st = general::stability(m.as_ref(), rho, 0.3 * r, 2.0 * r, 400).unwrap();
    assert!((st.critical_speed.unwrap() / r - open).abs() > 0.1);
}

#[test]
fn val_the_bundled_law_raises_the_first_instability_by_more_than_30_percent() {
    // The open loop's body-freedom flutter onset is 0.8669 V_DC (the paper: 0.86); the issue's
    // requirement for the bundled law is 30 % above it.
    let sc = load(CANARD, &[]);
    let rho = sc.flight.density;
    let m = sc.model();
    let r = m.reference_speed.unwrap();
    let closed = general::stability(m.as_ref(), rho, 0.02 * r, 3.0 * r, 600)
        .unwrap()
        .critical_speed
        .unwrap()
        / r;
    let open = sc.plant.open_model();
    let open_onset = general::stability(open.as_ref(), rho, 0.02 * r, 3.0 * r, 600)
        .unwrap()
        .critical_speed
        .unwrap()
        / r;
    assert!((open_onset - 0.8669).abs() < 1e-4, "{open_onset}");
    assert!(closed > 1.3 * open_onset, "{closed} against {open_onset}");
}

#[test]
fn val_era_confirms_the_closed_loop_roots() {
    // The time domain flies the closed loop: ERA on its simulated free response finds the
    // closed loop's eigenvalues, not the open loop's (which flutter at this speed).
    let sc = load(CANARD, &[]);
    let v = flexfly::ident::validate::validate(&sc, &Default::default()).unwrap();
    assert!(v.pass, "{v:?}");
    // The slowest-decaying oscillation (the one that would flutter open loop) is checked at the
    // strict tolerance, and it decays: sigma < 0.
    let strict: Vec<_> = v.modes.iter().filter(|m| m.tolerance <= 1e-3).collect();
    assert!(!strict.is_empty(), "{v:?}");
    assert!(
        strict
            .iter()
            .all(|m| m.pass && m.identified.re < 0.0 && m.rel_error < 1e-6),
        "{strict:?}"
    );
}

#[test]
fn val_the_open_loop_flag_flies_the_model_without_its_loop() {
    let closed = load(CANARD, &[]);
    let open = load(CANARD, &["control.closed=false"]);
    assert!(closed.plant.control.is_some() && open.plant.control.is_none());
    assert_eq!(open.model().dofs.len(), 3);
    assert_eq!(closed.model().dofs.len(), 4);
    // The same initial disturbance on the airframe; the actuator starts at rest.
    assert_eq!(open.plant.initial[..3], closed.plant.initial[..3]);
    assert_eq!(open.plant.initial[3..6], closed.plant.initial[4..7]);
    assert_eq!(
        (closed.plant.initial[3], closed.plant.initial[7]),
        (0.0, 0.0)
    );
    let rho = open.flight.density;
    let v = 0.9536 * open.model().reference_speed.unwrap();
    let growing = |m: &MatrixModel| general::growing_root(m, rho, v).unwrap().is_some();
    assert!(growing(&open.model()), "the open loop flutters at 1.1 V_F");
    assert!(!growing(&closed.model()), "the closed loop does not");
}

/// Bad laws as overrides: (the `--set`, what the refusal must contain).
const BAD_LAWS: [(&[&str], &str); 11] = [
    (
        &["control.law.delay=-0.01"],
        "expected a number >= 0, found -0.01",
    ),
    (
        &["control.law.delay=20"],
        "expected 0, or a delay from 1e-6 to 10 s, found 20",
    ),
    (
        &["control.law.delay_order=7"],
        "expected an integer from 1 to 6 (the Pade approximant's order), found 7",
    ),
    (
        &["control.law.gain=[[1.0, 2.0]]"],
        "expected 4 number(s), one per sensor, found 2 numbers",
    ),
    (
        &["control.law.gain=[[1.0, 2.0, 3.0, 4.0], [1.0, 2.0, 3.0, 4.0]]"],
        "expected 1 row(s), one per surface, found 2 rows",
    ),
    (
        &["control.law.sensors=[\"pitch\", \"yaw\", \"tip_deflection\", \"tip_rate\"]"],
        "expected a channel of the open-loop model (plunge, pitch, ",
    ),
    (
        &["control.surface.0.kind=\"flap\""],
        "expected \"stabilizer\" (the paper aircraft's canard or tail; a wing flap is not modelled yet), found \"flap\"",
    ),
    (
        &["control.surface.0.unit=\"mm\""],
        "expected the control's unit (\"rad\") or an angle unit that converts to it (\"deg\", \"rad\"), found \"mm\"",
    ),
    (
        &["control.surface.0.name=\"pitch\""],
        "expected a name no channel of the model and no other surface has",
    ),
    (
        &["control.surface.0.actuator.damping=-0.5"],
        "expected a number > 0, found -0.5",
    ),
    (&["control.law.kind=\"lqr\""], "expected \"gain\""),
];

#[test]
fn bad_laws_are_refused_naming_the_key() {
    let sc = with_loop(CASE1, Some(125.0), [0.0, 0.2, 5.6, 0.08]);
    let cases = BAD_LAWS;
    // The key is named as the file spells it, or as the override did.
    for (set, expected) in cases {
        let e = err(&sc, set);
        assert!(e.contains(expected), "{set:?}: {e}");
        let key = set[0].split('=').next().unwrap().replace(".0.", "[0].");
        assert!(
            e.starts_with(&format!("s.toml: `{key}"))
                || e.starts_with(&format!("s.toml: the override `{}`", set[0])),
            "{e}"
        );
    }
    // A NaN gain (TOML `nan`) names its entry.
    let e = err(&sc.replace("5.6", "nan"), &[]);
    assert!(
        e.contains("`control.law.gain[0][2]`: expected a finite number, found NaN"),
        "{e}"
    );
    // A first-order actuator: T > 0, not with a second-order actuator's keys, and no limits.
    let fo = with_first_order(CASE1, 0.02, [0.0, 0.2, 5.6, 0.08]);
    for (text, expected) in [
        (
            fo.replace("0.02 }", "0.0 }"),
            "`control.surface[0].actuator.time_constant`: expected a number > 0, found 0",
        ),
        (
            fo.replace("0.02 }", "0.02, damping = 0.7 }"),
            "`control.surface[0].actuator`: expected either time_constant (first order) or natural_frequency and damping",
        ),
        (
            fo.replace("0.02 }", "0.02 }\nrate_limit = 50.0"),
            "`control.surface[0].rate_limit`: expected a second-order actuator (natural_frequency, damping): limits on a first-order actuator are not modelled",
        ),
        (
            fo.replace("0.02 }", "0.02 }\nposition_limit = 2.0"),
            "`control.surface[0].position_limit`: expected a second-order actuator",
        ),
    ] {
        let e = err(&text, &[]);
        assert!(e.contains(expected), "{e}");
    }
    // A rate limit needs an actuator (an ideal surface has no rate of its own) and a value > 0.
    let e = err(
        &with_loop(CASE1, None, [0.0, 0.2, 5.6, 0.08])
            .replace("unit = \"deg\"", "unit = \"deg\"\nrate_limit = 50.0"),
        &[],
    );
    assert!(
        e.contains("`control.surface[0].rate_limit`: expected a surface with an actuator"),
        "{e}"
    );
    let e = err(
        &sc.replace("damping = 0.7 }", "damping = 0.7 }\nrate_limit = 0.0"),
        &[],
    );
    assert!(
        e.contains("`control.surface[0].rate_limit`: expected a number > 0, found 0"),
        "{e}"
    );
    // In the file, the key itself is named.
    let e = err(&sc.replace("unit = \"deg\"", "unit = \"mm\""), &[]);
    assert!(
        e.starts_with("s.toml: `control.surface[0].unit`: expected"),
        "{e}"
    );
    // A position limit needs an actuator, a positive value, and a law without accelerations.
    let ideal = with_loop(CASE1, None, [0.0, 0.2, 5.6, 0.08]);
    let e = err(
        &ideal.replace("unit = \"deg\"", "unit = \"deg\"\nposition_limit = 2.0"),
        &[],
    );
    assert!(
        e.contains("`control.surface[0].position_limit`: expected a surface with an actuator"),
        "{e}"
    );
    let e = err(
        &sc.replace("damping = 0.7 }", "damping = 0.7 }\nposition_limit = -1.0"),
        &[],
    );
    assert!(
        e.contains("`control.surface[0].position_limit`: expected a number > 0, found -1"),
        "{e}"
    );
    let accel = sc
        .replace("damping = 0.7 }", "damping = 0.7 }\nposition_limit = 2.0")
        .replace("\"tip_rate\"]", "\"load_factor\"]");
    let e = err(&accel, &[]);
    assert!(e.contains("`control.surface[0].position_limit`: expected no limit on a surface whose command reads accelerations"), "{e}");
}

/// The bundled run with `set` applied, flown to its end.
fn fly(set: &[&str]) -> flexfly::simulate::SimReport {
    let sc = load(CANARD, set);
    flexfly::simulate::run(&sc, &mut [], &mut |_| {}).unwrap()
}

fn peak(r: &flexfly::simulate::SimReport, channel: &str) -> f64 {
    r.peaks
        .iter()
        .find(|p| p.channel == channel)
        .unwrap()
        .max_abs
}

#[test]
fn val_a_rate_limit_the_run_never_reaches_changes_nothing() {
    // The bundled run's actuator peaks at 90.4 deg/s: a limit of 100 is never reached, the
    // cascade is the linear actuator there, and every channel's peak is the unlimited run's.
    let free = fly(&[]);
    let limited = fly(&["control.surface.0.rate_limit=100"]);
    assert!((peak(&free, "canard_rate") - 90.41).abs() < 0.01);
    assert!(limited.saturation.is_empty(), "{:?}", limited.saturation);
    for (a, b) in free.peaks.iter().zip(&limited.peaks) {
        assert_eq!(a.channel, b.channel);
        assert!(
            (a.max_abs - b.max_abs).abs() <= 1e-9 * a.max_abs.max(1e-12),
            "{}: {} vs {}",
            a.channel,
            a.max_abs,
            b.max_abs
        );
    }
    assert_eq!(free.detection.verdict, limited.detection.verdict);
}

#[test]
fn val_a_rate_limited_actuator_moves_no_faster_than_its_limit() {
    // At 50 deg/s the actuator cannot follow the law (it asks for 90): |delta'| is held at the
    // limit (the cascade's delta'' = 2 zeta omega (+-R - delta') makes |delta'| <= R invariant),
    // the loop loses authority, and the flutter it held off grows.
    let r = fly(&["control.surface.0.rate_limit=50", "simulation.duration=3"]);
    let rate = peak(&r, "canard_rate");
    assert!(rate <= 50.0 * (1.0 + 1e-7) && rate > 49.9, "{rate}");
    assert_eq!(r.saturation.len(), 1, "{:?}", r.saturation);
    let s = &r.saturation[0];
    assert_eq!(s.limit_kind, flexfly::model::assembly::LimitKind::Rate);
    assert!(s.first_t_s < 0.05 && s.percent_of_samples > 10.0, "{s:?}");
    assert_eq!(r.detection.verdict, flexfly::detect::Verdict::Flutter);
    // Both limits at once: the rate limit reads the position-limited command, and each reports.
    // The position limit bounds the command: the deflection may pass it by the actuator's
    // overshoot, which for zeta = 0.7 is at most the L1 norm of its impulse response, 1.096
    // (the linear actuator's bound; rate limiting only slows the surface).
    let both = fly(&[
        "control.surface.0.rate_limit=50",
        "control.surface.0.position_limit=2",
        "simulation.duration=3",
    ]);
    let canard = peak(&both, "canard");
    assert!(canard > 1.9 && canard <= 2.0 * 1.096, "{canard}");
    assert!(peak(&both, "canard_rate") <= 50.0 * (1.0 + 1e-7));
    use flexfly::model::assembly::LimitKind;
    let kinds: Vec<LimitKind> = both.saturation.iter().map(|s| s.limit_kind).collect();
    assert_eq!(
        kinds,
        [LimitKind::Position, LimitKind::Rate],
        "{:?}",
        both.saturation
    );
}

/// nalgebra's SVD iterated forever on the ERA Hankel matrix of this rate-limited run (a
/// stronger tip-rate gain, a 5 deg/s limit, 0.01 deg of pitch): `simulate` never finished.
/// The SVD now gives up after a bounded number of sweeps and faer's takes over.
#[test]
fn regress_the_growth_monitor_of_a_rate_limited_run_finishes() {
    let r = fly(&[
        "control.law.gain=[[0.0, 1.0, 5.6, 0.6]]",
        "control.surface.0.rate_limit=5",
        "initial.pitch_deg=0.01",
        "simulation.duration=6",
    ]);
    assert!((r.t_end_s - 6.0).abs() < 1e-9, "{}", r.t_end_s);
    assert!(peak(&r, "canard_rate") <= 5.0 * (1.0 + 1e-7));
}

#[test]
fn val_a_rate_limit_holds_an_unstable_loop_to_a_bounded_oscillation() {
    // A stronger tip-rate gain makes the linear loop unstable (a root at +0.69 +- 19.2i 1/s,
    // `flexfly modes`); a 5 deg/s rate limit takes authority away as the oscillation grows, and
    // it stops growing: over 40 s the tip stays within 0.1 ft (the linear growth would multiply
    // it by e^27). Growth was confirmed early and then stopped, so the verdict is neutral.
    let gain = "control.law.gain=[[0.0, 1.0, 5.6, 0.6]]";
    let sc = load(CANARD, &[gain]);
    let rho = sc.flight.density;
    let v = 0.9536 * sc.model().reference_speed.unwrap();
    let worst = roots(&sc.model(), rho, v)
        .into_iter()
        .max_by(|a, b| a.re.total_cmp(&b.re))
        .unwrap();
    assert!(
        worst.re > 0.5 && (worst.im.abs() - 19.2).abs() < 0.1,
        "{worst}"
    );
    let r = fly(&[
        gain,
        "control.surface.0.rate_limit=5",
        "initial.pitch_deg=0.01",
        "simulation.duration=40",
    ]);
    assert!((r.t_end_s - 40.0).abs() < 1e-9);
    assert!(peak(&r, "canard_rate") <= 5.0 * (1.0 + 1e-7));
    assert!(
        peak(&r, "tip_deflection") < 0.1,
        "{}",
        peak(&r, "tip_deflection")
    );
    assert_eq!(
        r.detection.verdict,
        flexfly::detect::Verdict::Neutral,
        "{:?}",
        r.detection
    );
    assert!(r.detection.onset_time.is_some());
}

/// H(i omega) = c (i omega I - A)^-1 b + d of a single-input filter.
fn response(
    a: &nalgebra::DMatrix<f64>,
    b: &nalgebra::DVector<f64>,
    c: &nalgebra::DVector<f64>,
    d: f64,
    omega: f64,
) -> C64 {
    let n = a.nrows();
    let m = nalgebra::DMatrix::<C64>::from_fn(n, n, |i, j| {
        let s = if i == j {
            C64::new(0.0, omega)
        } else {
            C64::new(0.0, 0.0)
        };
        s - a[(i, j)]
    });
    let z = m
        .lu()
        .solve(&b.map(|x| C64::new(x, 0.0)))
        .expect("s I - A is regular off its poles");
    c.iter().zip(z.iter()).map(|(ci, zi)| zi * *ci).sum::<C64>() + d
}

#[test]
fn val_the_pade_filter_is_an_all_pass_with_the_known_phase_error() {
    // Reference, from the formula and independently of flexfly's realization: the (n, n) Pade
    // approximant of e^{-p} is Q(-p) / Q(p) with Q(p) = sum_k (2n-k)! n! / ((2n)! k! (n-k)!) p^k.
    // It is all-pass (Q(-ix) is the conjugate of Q(ix)), 1 at p = 0, and its error
    // e^{-p} - Q(-p)/Q(p) starts at (n!)^2 / ((2n)! (2n+1)!) p^{2n+1}: on p = ix, with |H| = 1,
    // that is the phase error to leading order. The series alternates (the error is below its
    // leading term; at x = 1 it is 87 to 98 % of it, at x = 3 46 to 84 %).
    let fact = |k: usize| (1..=k).map(|x| x as f64).product::<f64>();
    let tau = 0.01;
    for n in 1..=6 {
        let (a, b, c, d) = flexfly::model::control::pade_delay(tau, n);
        assert_eq!((a.nrows(), b.len(), c.len()), (n, n, n));
        let q = |x: f64| -> C64 {
            (0..=n)
                .map(|k| {
                    let ck = fact(2 * n - k) * fact(n) / (fact(2 * n) * fact(k) * fact(n - k));
                    ck * C64::new(0.0, x).powi(k as i32)
                })
                .sum()
        };
        // DC gain 1: c (-A)^-1 b + d, solved (response at omega = 0).
        let dc = response(&a, &b, &c, d, 0.0);
        assert!((dc - 1.0).norm() < 1e-13, "order {n}: H(0) = {dc}");
        for x in [0.01, 0.3, 1.0, 3.0, 10.0, 100.0] {
            let h = response(&a, &b, &c, d, x / tau);
            let reference = q(-x) / q(x);
            assert!(
                (h - reference).norm() < 1e-12,
                "order {n}, x {x}: {h} vs {reference}"
            );
            assert!(
                (h.norm() - 1.0).abs() < 1e-12,
                "order {n}, x {x}: |H| = {}",
                h.norm()
            );
        }
        for (x, low) in [(1.0, 0.8), (3.0, 0.4)] {
            let h = response(&a, &b, &c, d, x / tau);
            let err = (h * C64::new(0.0, x).exp()).arg().abs();
            let lead = fact(n) * fact(n) / (fact(2 * n) * fact(2 * n + 1))
                * f64::powi(x, 2 * n as i32 + 1);
            assert!(
                err <= lead * (1.0 + 1e-9) + 1e-15 && err >= low * lead,
                "order {n}, x {x}: phase error {err:e} against the leading term {lead:e}"
            );
        }
    }
}

#[test]
fn val_a_zero_delay_leaves_the_loop_exactly() {
    // delay = 0 is no filter: the same loop, the same roots to the last bit, whatever the order.
    let plain = load(CANARD, &[]);
    let zero = load(
        CANARD,
        &["control.law.delay=0", "control.law.delay_order=5"],
    );
    assert_eq!(plain.plant.control, zero.plant.control);
    let rho = plain.flight.density;
    let v = 0.9536 * plain.model().reference_speed.unwrap();
    assert_eq!(roots(&plain.model(), rho, v), roots(&zero.model(), rho, v));
    // A delay adds order x sensors states, each the velocity of a neutral coordinate.
    let delayed = load(
        CANARD,
        &["control.law.delay=0.01", "control.law.delay_order=3"],
    );
    assert_eq!(delayed.model().dofs.len(), plain.model().dofs.len() + 3 * 4);
}

#[test]
fn val_a_sensor_delay_lowers_the_phase_margin_by_omega_tau() {
    // A delay tau on every sensor multiplies the return ratio by e^{-s tau}: |L| is unchanged,
    // so the gain crossover omega_c is the same, and the phase margin falls by omega_c tau
    // (analytic for a pure delay), at each crossover. The Pade filter is all-pass (the
    // crossovers are the same to rounding) and its phase differs from omega tau by about
    // (omega tau)^5 / 720 at order 2: 3e-9 rad at omega_c tau = 0.074, so each drop matches to
    // the crossings' bisection.
    use flexfly::analysis::margins::{MarginOptions, study};
    let at = |set: &[&str]| {
        let sc = load(CANARD, set);
        let (lp, open) = sc.plant.control.clone().unwrap();
        let v = 0.8522 * open.reference_speed.unwrap();
        let s = study(
            &open,
            &lp,
            sc.flight.density,
            &[v],
            1e9,
            "given",
            &MarginOptions::default(),
            &flexfly::cancel::Cancel::new(),
        )
        .unwrap();
        s.points[0].margins.phase_crossings.clone()
    };
    let plain = at(&[]);
    let tau = 0.002;
    let delayed = at(&["control.law.delay=0.002"]);
    // Two crossovers at 0.8522 V_DC: 13.3 rad/s (-76 deg) and 37.0 rad/s (59.2 deg, the margin).
    assert_eq!(plain.len(), 2, "{plain:?}");
    assert_eq!(delayed.len(), plain.len(), "{delayed:?}");
    for (p, d) in plain.iter().zip(&delayed) {
        assert!(
            (p.omega - d.omega).abs() < 1e-9 * p.omega,
            "{plain:?} vs {delayed:?}"
        );
        let drop = (p.omega * tau).to_degrees();
        assert!(drop > 1.5, "{drop}");
        assert!(
            (p.margin - d.margin - drop).abs() < 1e-6,
            "{} - {} against {drop}",
            p.margin,
            d.margin
        );
    }
}
