//! LQR design: the Riccati solver against closed forms and its own equation, its refusals, the
//! written law flown as a scenario, and bad input refused naming the flag.

use std::path::Path;
use std::process::Command;

use flexfly::analysis::general::{self, C64};
use flexfly::analysis::riccati::{CareError, care};
use flexfly::design::{DesignRequest, design};
use flexfly::scenario;
use nalgebra::DMatrix;

const CASE1: &str = include_str!("../scenarios/case1_x045.toml");
const IDEAL_CANARD: &str =
    "\n[[control.surface]]\nname = \"canard\"\nkind = \"stabilizer\"\nunit = \"deg\"\n";

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn val_riccati_scalar_closed_form() {
    // a p + p a - p^2 b^2 / r + q = 0: p = (a + sqrt(a^2 + b^2 q / r)) r / b^2, k = b p / r.
    for &(a, b, q, r) in &[
        (1.0, 1.0, 1.0, 1.0),
        (-2.0, 0.5, 3.0, 0.1),
        (40.0, 2.0, 1e-3, 10.0),
        (0.0, 1.0, 4.0, 1.0),
    ] {
        let m = |x: f64| DMatrix::from_element(1, 1, x);
        let s = care(&m(a), &m(b), &m(q), &m(r), None).unwrap();
        let p = (a + (a * a + b * b * q / r).sqrt()) * r / (b * b);
        assert!(
            (s.p[(0, 0)] - p).abs() <= 1e-12 * p,
            "{a} {b} {q} {r}: {} vs {p}",
            s.p[(0, 0)]
        );
        assert!((s.k[(0, 0)] - b * p / r).abs() <= 1e-12 * (b * p / r).abs());
        // The closed loop a - b k = -sqrt(a^2 + b^2 q / r).
        let cl = -(a * a + b * b * q / r).sqrt();
        assert!((s.closed_roots[0].re - cl).abs() <= 1e-12 * cl.abs());
    }
}

#[test]
fn val_riccati_double_integrator() {
    // x'' = u, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]], K = [1, sqrt 3].
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let s = care(
        &a,
        &b,
        &DMatrix::identity(2, 2),
        &DMatrix::identity(1, 1),
        None,
    )
    .unwrap();
    let r3 = 3f64.sqrt();
    let p = DMatrix::from_row_slice(2, 2, &[r3, 1.0, 1.0, r3]);
    assert!(rel(&s.p, &p) < 1e-12, "{}", s.p);
    let k = DMatrix::from_row_slice(1, 2, &[1.0, r3]);
    assert!(rel(&s.k, &k) < 1e-12, "{}", s.k);
    // Closed loop s^2 + sqrt 3 s + 1: roots (-sqrt 3 +- i) / 2.
    for r in &s.closed_roots {
        assert!((r.re + r3 / 2.0).abs() < 1e-12 && (r.im.abs() - 0.5).abs() < 1e-12);
    }
}

/// A deterministic uniform number in [-1, 1) (64-bit LCG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn matrix(&mut self, r: usize, c: usize) -> DMatrix<f64> {
        DMatrix::from_fn(r, c, |_, _| self.next())
    }
}

#[test]
fn val_riccati_random_20_states_satisfies_its_equation() {
    let mut g = Lcg(7);
    for trial in 0..5 {
        let n = 20;
        // Unstable roots (A's spectrum spread about 0), three inputs, Q = C^T C + 1e-3 I.
        let a = g.matrix(n, n) * 2.0 + DMatrix::identity(n, n) * 0.3;
        let b = g.matrix(n, 3);
        let c = g.matrix(4, n);
        let q = c.transpose() * &c + DMatrix::identity(n, n) * 1e-3;
        let r = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 0.5, 2.0]));
        let s = care(&a, &b, &q, &r, None).unwrap();
        let ri = r.clone().try_inverse().unwrap();
        let lin = a.transpose() * &s.p + &s.p * &a;
        let quad = &s.p * &b * &ri * b.transpose() * &s.p;
        let res = (&lin - &quad + &q).norm() / (lin.norm() + quad.norm() + q.norm());
        assert!(res < 1e-10, "trial {trial}: residual {res:e}");
        // P symmetric positive definite, K = R^-1 B^T P, A - B K stable.
        assert!(rel(&s.p.transpose(), &s.p) < 1e-14);
        assert!(
            s.p.clone().cholesky().is_some(),
            "trial {trial}: P not positive definite"
        );
        assert!(rel(&s.k, &(&ri * b.transpose() * &s.p)) < 1e-12);
        let cl = flexfly::linalg::eigenvalues(&(&a - &b * &s.k)).unwrap();
        assert!(cl.iter().all(|x| x.re < 0.0), "trial {trial}: {cl:?}");
    }
}

#[test]
fn val_riccati_refuses_an_unseen_neutral_mode_and_an_unmoved_unstable_one() {
    // The double integrator with only its rate weighted: the position's root at 0 is unseen.
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let q = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
    match care(&a, &b, &q, &DMatrix::identity(1, 1), None) {
        Err(CareError::Undetectable { root, states }) => {
            assert_eq!(root.norm(), 0.0);
            assert_eq!(states, vec![0]);
        }
        other => panic!("{other:?}"),
    }
    // An unstable root no input drives.
    let a = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    match care(
        &a,
        &b,
        &DMatrix::identity(2, 2),
        &DMatrix::identity(1, 1),
        None,
    ) {
        Err(CareError::Unstabilizable { root, states }) => {
            assert!((root.re - 1.0).abs() < 1e-15);
            assert_eq!(states, vec![0]);
        }
        other => panic!("{other:?}"),
    }
    // R not positive definite.
    assert!(matches!(
        care(
            &a,
            &b,
            &DMatrix::identity(2, 2),
            &DMatrix::zeros(1, 1),
            None
        ),
        Err(CareError::ControlWeight(_))
    ));
}

#[test]
fn val_written_law_flies_the_designed_closed_loop() {
    // Case 1 at 0.9 V_DC (above its body-freedom flutter) with an ideal canard.
    let sc =
        scenario::from_str(&format!("{CASE1}{IDEAL_CANARD}"), Path::new("s.toml"), &[]).unwrap();
    let req = DesignRequest {
        weights: vec![
            ("plunge".into(), 1.0),
            ("pitch".into(), 1.0),
            ("tip_deflection".into(), 10.0),
        ],
        state_weight: 0.0,
        control_weight: 1.0,
        sensors: None,
    };
    let d = design(&sc, &req).unwrap();
    assert!(d.closed_roots.iter().all(|r| r.re < 0.0));
    // The open loop flutters below the design speed; the law holds to above it.
    assert!(d.open_loop.speed_ratio.unwrap() < 0.9 && d.closed_loop.speed_ratio.unwrap() > 0.9);
    // The fragment, in place of a [control] section, is a scenario whose roots at the design
    // speed are eig(A - B K) of the design (computed by the Riccati route, not the loop's).
    let flown =
        scenario::from_str(&format!("{CASE1}\n{}", d.toml), Path::new("law.toml"), &[]).unwrap();
    let roots: Vec<C64> = {
        let (_, sys) =
            general::system_at(flown.model().as_ref(), flown.flight.density, d.speed).unwrap();
        general::eigenvalues(&sys).unwrap()
    };
    assert_eq!(roots.len(), d.closed_roots.len());
    let scale = d.closed_roots.iter().map(|r| r.norm()).fold(0.0, f64::max);
    for r in &d.closed_roots {
        let near = roots
            .iter()
            .map(|x| (x - r).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            near < 1e-10 * scale,
            "{r}: nearest flown root {near:e} away"
        );
    }
}

fn design_cli(extra: &[&str]) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("ideal.toml");
    std::fs::write(&p, format!("{CASE1}{IDEAL_CANARD}")).unwrap();
    let out = flexfly()
        .arg("design")
        .arg(&p)
        .args(extra)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn val_design_refuses_bad_input_naming_the_flag() {
    let (code, err) = design_cli(&["--weight", "no_such=1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--weight") && err.contains("no_such") && err.contains("pitch"),
        "{err}"
    );
    let (code, err) = design_cli(&["--weight", "plunge=1", "--control-weight", "0"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--control-weight") && err.contains("> 0"),
        "{err}"
    );
    let (code, err) = design_cli(&["--weight", "pitch"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--weight") && err.contains("NAME=W"), "{err}");
    let (code, err) = design_cli(&["--weight", "plunge=-1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--weight") && err.contains(">= 0"), "{err}");
    let (code, err) = design_cli(&["--state-weight=-1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--state-weight"), "{err}");
    // Nothing weighted.
    let (code, err) = design_cli(&[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--weight") && err.contains("--state-weight"),
        "{err}"
    );
    // The neutral plunge unweighted: named.
    let (code, err) = design_cli(&["--weight", "pitch=1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("neutral") && err.contains("w_l"), "{err}");
    // Sensors that miss a state.
    let (code, err) = design_cli(&["--weight", "plunge=1", "--sensors", "pitch,plunge"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--sensors") && err.contains("h_l"), "{err}");
    assert!(!err.contains("NaN") && !err.contains("panicked"), "{err}");
}
