//! The indicial functions flexfly's lag states use (`aero::KUSSNER`, `aero::JONES_WAGNER`)
//! against the exact thin-airfoil functions, computed here from Bessel functions (puruspe) and
//! not from anything in the library:
//!
//! - Theodorsen's C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n (Hankel, second kind);
//! - Sears's function (mid-chord reference, e^{ikt}), S(k) = (J0(k) - i J1(k)) C(k) + i J1(k)
//!   (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955, sec. 5-7; Fung, An Introduction
//!   to the Theory of Aeroelasticity, sec. 6.10);
//! - the indicial functions as Fourier inversions of these frequency responses (a causal
//!   response h with transfer H(k) has the step response u(s) = (2/pi) int_0^inf Re H(k)
//!   sin(ks)/k dk for s > 0):
//!   Wagner phi(s) from C(k), Kussner psi(s) from S(k) e^{-ik} (the gust front measured from
//!   the leading edge, one semichord ahead of the mid-chord Sears refers to).
//!
//! s is distance travelled in semichords.

use std::f64::consts::PI;

use nalgebra::Complex;

#[path = "support/gauss.rs"]
mod quadrature;
use quadrature::gauss_pm1 as gauss;

type C64 = Complex<f64>;

fn theodorsen(k: f64) -> C64 {
    let h0 = C64::new(puruspe::Jn(0, k), -puruspe::Yn(0, k));
    let h1 = C64::new(puruspe::Jn(1, k), -puruspe::Yn(1, k));
    h1 / (h1 + C64::i() * h0)
}

/// The Sears function referred to the leading edge: the lift per unit gust at the leading edge.
fn sears_le(k: f64) -> C64 {
    let (j0, j1) = (puruspe::Jn(0, k), puruspe::Jn(1, k));
    let s = C64::new(j0, -j1) * theodorsen(k) + C64::new(0.0, j1);
    s * C64::new(0.0, -k).exp()
}

/// Nodes and weights for int_0^k_max: panels of width 0.05 (a tenth of the shortest sine period
/// used, s <= 12), 8 Gauss points each.
fn k_nodes(k_max: f64) -> Vec<(f64, f64)> {
    let g = gauss(8);
    let h = 0.05;
    let panels = (k_max / h).round() as usize;
    let mut out = Vec::with_capacity(panels * g.len());
    for p in 0..panels {
        let a = p as f64 * h;
        for &(x, w) in &g {
            out.push((a + 0.5 * h * (x + 1.0), 0.5 * h * w));
        }
    }
    out
}

/// The step responses at `ss` from the sampled frequency response: by Re H (the sine
/// integral) and, as a check of causality (and so of the e^{-ik} reference), by Im H:
/// u(s) = -(2/pi) int Im H(k) (1 - cos ks)/k dk. `offset` is subtracted from Re H before the
/// sine integral and added back (it integrates to offset exactly), for a response that tends
/// to a constant at high frequency; `tail` is c in -Im H(k) ~ c / sqrt(k) at high k, whose
/// non-oscillating part (2/pi) int_K^inf c k^(-3/2) dk = (4/pi) c / sqrt(K) beyond the last
/// node K the Im integral adds.
fn step(samples: &[(f64, f64, C64)], offset: f64, tail: f64, ss: &[f64]) -> Vec<(f64, f64)> {
    let k_max = samples.last().map_or(1.0, |s| s.0);
    ss.iter()
        .map(|&s| {
            let (mut re, mut im) = (0.0, 0.0);
            for &(k, w, h) in samples {
                re += w * (h.re - offset) * (k * s).sin() / k;
                im -= w * h.im * (1.0 - (k * s).cos()) / k;
            }
            (
                offset + 2.0 / PI * re,
                2.0 / PI * im + 4.0 / PI * tail / k_max.sqrt(),
            )
        })
        .collect()
}

/// s = 0.1 .. 2 by 0.1 (the gust front crossing the chord), then to 60 by 0.5.
fn s_values() -> Vec<f64> {
    let early = (1..20).map(|i| 0.1 * i as f64);
    early.chain((4..=120).map(|i| 0.5 * i as f64)).collect()
}

fn exponential_fit(terms: &[(f64, f64)], s: f64) -> f64 {
    1.0 - terms.iter().map(|&(a, b)| a * (-b * s).exp()).sum::<f64>()
}

/// psi(s) of flexfly's Kussner terms against the exact Kussner function, s up to 60.
///
/// Expected accuracy: the exact function starts as sqrt(2 s)/pi (Re S(k) e^{-ik} ~ 1/(2 sqrt(pi
/// k)) at high k: the lift builds while the gust front crosses the chord), which no sum of
/// exponentials follows: 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s} starts as 0.565 s, so it lags by
/// about max_s (sqrt(2 s)/pi - 0.565 s) = 1/(2 pi^2 0.565) = 0.090 at s = 0.16 (measured 0.095 at
/// s = 0.1 with the exact function's next terms) — the bound 0.1.
/// Its tail decays exponentially where the exact one is algebraic (1 - psi ~ 1/s), so it runs
/// ahead after the front has crossed the chord: measured 0.034 at s ~ 20 — the bound 0.04 for
/// s >= 2. A wrong constant (0.31 for 0.13, or 10 for 1) misses by 0.15 or more.
#[test]
fn val_kussner_terms_follow_the_exact_kussner_function() {
    let samples: Vec<(f64, f64, C64)> = k_nodes(2000.0)
        .into_iter()
        .map(|(k, w)| (k, w, sears_le(k)))
        .collect();
    let ss = s_values();
    let exact = step(&samples, 0.0, 0.5 / PI.sqrt(), &ss);
    // The exact function's own checks. Causality: the inversions by Re H and by Im H agree
    // (they would not with the wrong reference point; quadrature error ~1e-5).
    for (&s, &(by_re, by_im)) in ss.iter().zip(&exact) {
        assert!((by_re - by_im).abs() < 1e-4, "s = {s}: {by_re} vs {by_im}");
    }
    // It starts as sqrt(2 s)/pi (to 1 % at s = 0.02, where the next term is ~ s).
    let small = step(&samples, 0.0, 0.5 / PI.sqrt(), &[0.02]);
    let start = (2.0f64 * 0.02).sqrt() / PI;
    assert!(
        (small[0].0 / start - 1.0).abs() < 0.01,
        "psi(0.02) = {} vs sqrt(2 s)/pi = {start}",
        small[0].0
    );
    // Published: Sears & Sparks's fit of the exact function (J. Aero. Sci. 9, 1941; quoted in
    // Bisplinghoff, Ashley & Halfman), 1 - 0.236 e^{-0.058 s} - 0.513 e^{-0.364 s} - 0.171
    // e^{-2.42 s}, within 0.02 of ours (measured 0.015: its own fitting error, at s < 1).
    let kussner = flexfly::aero::KUSSNER;
    let (mut all, mut late) = (0.0f64, 0.0f64);
    for (&s, &(psi, _)) in ss.iter().zip(&exact) {
        let published = exponential_fit(&[(0.236, 0.058), (0.513, 0.364), (0.171, 2.42)], s);
        assert!(
            (published - psi).abs() < 0.02,
            "s = {s}: {psi} vs Sears-Sparks {published}"
        );
        let e = (exponential_fit(&kussner, s) - psi).abs();
        all = all.max(e);
        if s >= 2.0 - 1e-9 {
            late = late.max(e);
        }
    }
    eprintln!("Kussner terms: max error {all:.4}, over s >= 2 {late:.4}");
    assert!(all < 0.1, "max error {all}");
    assert!(late < 0.04, "max error over s >= 2: {late}");
    // Both end at 1.
    assert!((exponential_fit(&kussner, 1e3) - 1.0).abs() < 1e-12);
}

/// R.T. Jones's two Wagner terms against the exact Wagner function phi(s) (from C(k); phi(0+)
/// = 1/2), s up to 60. Expected accuracy: Jones fitted these to the exact function (NACA
/// Report 681, 1940); measured here within 0.01 everywhere — the bound.
#[test]
fn val_jones_wagner_terms_follow_the_exact_wagner_function() {
    let samples: Vec<(f64, f64, C64)> = k_nodes(2000.0)
        .into_iter()
        .map(|(k, w)| (k, w, theodorsen(k)))
        .collect();
    let ss = s_values();
    let exact = step(&samples, 0.5, 0.0, &ss);
    let jones = flexfly::aero::JONES_WAGNER;
    let mut worst = 0.0f64;
    for (&s, &(phi, _)) in ss.iter().zip(&exact) {
        worst = worst.max((exponential_fit(&jones, s) - phi).abs());
    }
    eprintln!("Jones terms: max error {worst:.4}");
    // phi(0+) = 1/2: the exact function's start, and the fit's (1 - 0.165 - 0.335).
    assert!((exact[0].0 - 0.5).abs() < 0.02, "phi(0.1) = {}", exact[0].0);
    assert!((exponential_fit(&jones, 0.0) - 0.5).abs() < 1e-12);
    assert!(worst < 0.01, "max error {worst}");
}
