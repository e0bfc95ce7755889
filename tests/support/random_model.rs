//! A random stable model file (TOML text) of n coordinates for tests and benchmarks:
//! M = I + R R^T / (4n), K = diag(omega_i^2) plus a small symmetric coupling, Rayleigh damping
//! C = 0.4 M + 2e-3 K, and a mild aerodynamic stiffness A0 and damping A1 (seeded, repeatable).

use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};

/// The model with natural frequencies `omegas` [rad/s] (n = omegas.len()).
pub fn random_model(omegas: &[f64], seed: u64) -> String {
    let n = omegas.len();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let r = DMatrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
    let m = DMatrix::identity(n, n) + &r * r.transpose() / (4.0 * n as f64);
    let mut k = DMatrix::from_fn(n, n, |i, j| if i == j { omegas[i].powi(2) } else { 0.0 });
    for i in 0..n {
        for j in 0..i {
            let x = rng.random_range(-1.0..1.0);
            k[(i, j)] = x;
            k[(j, i)] = x;
        }
    }
    let c = &m * 0.4 + &k * 2e-3;
    let a0 = DMatrix::from_fn(n, n, |_, _| rng.random_range(-0.05..0.05));
    let a1 = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            -0.5
        } else {
            rng.random_range(-0.02..0.02)
        }
    });
    let mat = |m: &DMatrix<f64>| {
        format!(
            "[{}]",
            (0..n)
                .map(|i| format!(
                    "[{}]",
                    m.row(i)
                        .iter()
                        .map(|x| format!("{x:?}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let dofs: Vec<String> = (0..n).map(|i| format!("\"q{i}\"")).collect();
    format!(
        "name = \"random {n}\"\nunits = \"si\"\nreference_length = 1.0\ndofs = [{}]\n[structure]\nmass = {}\ndamping = {}\nstiffness = {}\n[aero]\nA0 = {}\nA1 = {}\n",
        dofs.join(", "),
        mat(&m),
        mat(&c),
        mat(&k),
        mat(&a0),
        mat(&a1)
    )
}

/// [`random_model`] with a flutter mechanism: a skew aerodynamic coupling `coupling` between
/// the first two coordinates in A0 (a follower-force term: coalescence flutter once q coupling
/// exceeds about (omega_1^2 - omega_0^2) / 2), `lags` Roger lag poles with small random lag
/// matrices, and a reference speed [m/s].
#[allow(dead_code)]
pub fn random_flutter_model(
    omegas: &[f64],
    seed: u64,
    coupling: f64,
    lags: &[f64],
    reference_speed: f64,
) -> String {
    let n = omegas.len();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
    let base = random_model(omegas, seed);
    let mat = |m: &DMatrix<f64>| {
        format!(
            "[{}]",
            (0..n)
                .map(|i| format!(
                    "[{}]",
                    m.row(i)
                        .iter()
                        .map(|x| format!("{x:?}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let mut a0 = DMatrix::from_fn(n, n, |_, _| rng.random_range(-0.05..0.05));
    a0[(0, 1)] += coupling;
    a0[(1, 0)] -= coupling;
    let mut text: String = base
        .lines()
        .filter(|l| !l.starts_with("A0 = "))
        .map(|l| format!("{l}\n"))
        .collect();
    text = text.replacen(
        "reference_length = 1.0\n",
        &format!("reference_length = 1.0\nreference_speed = {reference_speed:?}\n"),
        1,
    );
    text.push_str(&format!("A0 = {}\n", mat(&a0)));
    if !lags.is_empty() {
        let l: Vec<String> = lags
            .iter()
            .map(|_| {
                mat(&DMatrix::from_fn(n, n, |i, j| {
                    if i == j {
                        -0.05
                    } else {
                        rng.random_range(-0.01..0.01)
                    }
                }))
            })
            .collect();
        text.push_str(&format!(
            "lag_poles = [{}]\nlag = [{}]\n",
            lags.iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join(", "),
            l.join(", ")
        ));
    }
    text
}
