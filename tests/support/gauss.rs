//! Gauss-Legendre quadrature for the tests' independent integrals (written here, not taken from
//! the library under test).

/// n-point Gauss-Legendre nodes and weights on [-1, 1], by Newton on P_n (exact for polynomials
/// of degree 2n - 1).
pub fn gauss_pm1(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// The same rule on [0, 1].
#[allow(dead_code)]
pub fn gauss(n: usize) -> Vec<(f64, f64)> {
    gauss_pm1(n)
        .into_iter()
        .map(|(x, w)| ((1.0 + x) / 2.0, w / 2.0))
        .collect()
}
