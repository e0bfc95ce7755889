//! Large models (40-300 states): eigenvalues against nalgebra's independent real Schur, mode
//! shapes against the dynamic matrix D(s), adaptive continuation against the fixed eigenvalue
//! grid, adaptive label tracking against fine fixed steps.

use flexfly::analysis::general::{self, CrossingMethod, RootKind};
use flexfly::model::Aeroelastic;
use flexfly::model::matrices::MatrixModel;
use nalgebra::Complex;

#[path = "support/random_model.rs"]
mod support;

type C64 = Complex<f64>;

fn omegas(n: usize) -> Vec<f64> {
    (0..n).map(|i| 5.0 + 3.0 * i as f64).collect()
}

fn load(text: &str) -> MatrixModel {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.toml");
    std::fs::write(&path, text).unwrap();
    MatrixModel::load(&path).unwrap()
}

/// Every eigenvalue of faer's decomposition has a partner in nalgebra's Schur form within
/// 1e-10 of the largest |s| (both backward stable; the models' eigenvalues are well separated).
#[test]
fn val_eigenvalues_match_nalgebra_schur() {
    for (n, lags) in [(20usize, vec![]), (50, vec![]), (30, vec![0.2, 0.6])] {
        let m = load(&support::random_flutter_model(
            &omegas(n),
            3,
            0.5,
            &lags,
            10.0,
        ));
        let (_, sys) = general::system_at(&m, 1.0, 7.0).unwrap();
        // faer's decomposition itself (general::eigenvalues takes nalgebra's up to 64 states).
        let ours = flexfly::linalg::eigen(&sys.motion(), false).unwrap().values;
        let theirs: Vec<C64> =
            nalgebra::linalg::Schur::try_new(sys.motion(), f64::EPSILON, 100_000)
                .unwrap()
                .complex_eigenvalues()
                .iter()
                .copied()
                .collect();
        assert_eq!(ours.len(), theirs.len());
        let scale = theirs.iter().map(|e| e.norm()).fold(0.0, f64::max);
        let mut used = vec![false; theirs.len()];
        for e in &ours {
            let j = (0..theirs.len())
                .filter(|&j| !used[j])
                .min_by(|&a, &b| (theirs[a] - e).norm().total_cmp(&(theirs[b] - e).norm()))
                .unwrap();
            used[j] = true;
            assert!(
                (theirs[j] - e).norm() <= 1e-10 * scale,
                "n = {n}: {e} vs {}",
                theirs[j]
            );
        }
    }
}

/// A root's mode shape (from the eigenvector) is a null vector of D(s): ||D(s) xi|| is at
/// rounding level against ||D(s)|| ||xi|| (1e-11: eps times the eigenvector's condition).
#[test]
fn val_mode_shapes_are_null_vectors_of_the_dynamic_matrix() {
    let m = load(&support::random_flutter_model(
        &omegas(25),
        4,
        0.5,
        &[0.3],
        10.0,
    ));
    let roots = general::roots_at(&m, 1.0, 6.0).unwrap();
    let so = m.second_order(&flexfly::model::FlightPoint {
        speed: 6.0,
        density: 1.0,
    });
    let mut checked = 0;
    // Pairs so damped they are nearly real (split lag clusters) have ill-conditioned vectors.
    for r in roots
        .iter()
        .filter(|r| r.kind == RootKind::Mode && r.lambda.im.abs() > 0.05 * r.lambda.re.abs())
    {
        let d = general::dynamic_matrix(&so, r.lambda);
        let xi = nalgebra::DVector::from_column_slice(&r.shape);
        let res = (&d * &xi).norm() / (d.norm() * xi.norm());
        assert!(res < 1e-11, "root {}: relative residual {res:e}", r.lambda);
        checked += 1;
    }
    assert!(checked >= 40, "only {checked} oscillatory roots");
}

/// The default search (adaptive continuation above 24 roots) finds the crossings of the fixed
/// 600-interval eigenvalue grid, to 1e-9 of the speed, with the same labels; and each flutter
/// speed is where nalgebra's Schur (independent) puts a root on the axis.
#[test]
fn val_continuation_finds_the_grid_crossings() {
    let mut flutter_seen = 0;
    for (n, lags, seed) in [
        (15usize, vec![], 5u64),
        (40, vec![], 6),
        (12, vec![0.25, 0.8], 7),
    ] {
        let m = load(&support::random_flutter_model(
            &omegas(n),
            seed,
            0.5,
            &lags,
            10.0,
        ));
        let (v0, v1) = (0.2, 30.0);
        let cont = general::stability_default(&m, 1.0, v0, v1).unwrap();
        let grid =
            general::stability_with(&m, 1.0, v0, v1, 600, CrossingMethod::Eigenvalues).unwrap();
        assert_eq!(
            cont.flutter.len(),
            grid.flutter.len(),
            "n = {n}: {:?} vs {:?}",
            cont.flutter,
            grid.flutter
        );
        assert_eq!(cont.divergence.len(), grid.divergence.len(), "n = {n}");
        for (a, b) in cont.flutter.iter().zip(&grid.flutter) {
            assert!(
                (a.speed - b.speed).abs() <= 1e-9 * b.speed,
                "n = {n}: {} vs {}",
                a.speed,
                b.speed
            );
            assert!((a.frequency - b.frequency).abs() <= 1e-8 * b.frequency);
            assert_eq!((a.onset, &a.mode), (b.onset, &b.mode));
            let (_, sys) = general::system_at(&m, 1.0, a.speed).unwrap();
            let ev = nalgebra::linalg::Schur::try_new(sys.motion(), f64::EPSILON, 100_000)
                .unwrap()
                .complex_eigenvalues();
            let near = ev
                .iter()
                .min_by(|x, y| {
                    (x.im.abs() - a.frequency)
                        .abs()
                        .total_cmp(&(y.im.abs() - a.frequency).abs())
                })
                .unwrap();
            assert!(
                near.re.abs() <= 1e-8 * near.norm(),
                "n = {n}: root {near} at the flutter speed"
            );
            flutter_seen += 1;
        }
        for (a, b) in cont.divergence.iter().zip(&grid.divergence) {
            assert!((a.speed - b.speed).abs() <= 1e-9 * b.speed);
        }
        assert_eq!(cont.critical, grid.critical);
    }
    assert!(
        flutter_seen >= 3,
        "the coupled models were meant to flutter: {flutter_seen} crossings"
    );
}

/// Adaptive tracking gives every oscillatory root the label that 2000 fixed steps of 0.2 % give.
#[test]
fn val_adaptive_labels_match_fine_steps() {
    let m = load(&support::random_flutter_model(
        &omegas(20),
        8,
        0.5,
        &[0.4],
        10.0,
    ));
    let v = 9.0;
    let adaptive = general::labelled_roots(&m, 1.0, v).unwrap();
    let v0 = general::label_speed(&m, v);
    let mut t = general::Tracker::new(&m, 1.0, v0).unwrap();
    let steps = ((v / v0).ln() / 2e-3).ceil() as usize;
    for k in 1..=steps {
        t.advance(v0 * (v / v0).powf(k as f64 / steps as f64))
            .unwrap();
    }
    let fine = t.roots();
    let mut checked = 0;
    for r in adaptive.iter().filter(|r| r.kind == RootKind::Mode) {
        let f = fine
            .iter()
            .min_by(|a, b| {
                (a.lambda - r.lambda)
                    .norm()
                    .total_cmp(&(b.lambda - r.lambda).norm())
            })
            .unwrap();
        assert!((f.lambda - r.lambda).norm() < 1e-9 * r.lambda.norm());
        assert_eq!(f.label, r.label, "root {}", r.lambda);
        checked += 1;
    }
    assert!(checked >= 40);
    // The point of adapting: far fewer decompositions than fixed 2 % steps (196 here).
    let mut t = general::Tracker::new(&m, 1.0, v0).unwrap();
    t.advance(v).unwrap();
    assert!(t.decompositions < 60, "{} decompositions", t.decompositions);
}
