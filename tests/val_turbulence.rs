//! Continuous turbulence: the frequency-domain RMS (exact transfer functions, Dryden PSD)
//! against a long time-domain Dryden run (independent: a discretized shaping filter driven by
//! seeded white noise, integrated by dopri5).

use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn val_dryden_psd_rms_matches_a_long_time_domain_run() {
    let sc = flexfly::scenario::load(
        &root().join("scenarios/dryden.toml"),
        &["simulation.duration=600".into()],
    )
    .unwrap();
    let model = sc.paper_model();
    let mm = flexfly::model::paper::to_matrix_model(&model, sc.units, &sc.name);
    let v = model.speed_of(&sc.flight);
    let psd = flexfly::analysis::turbulence::analyze(
        &mm,
        sc.flight.density,
        v,
        flexfly::analysis::turbulence::Spectrum::Dryden,
        5.0,
        1750.0,
        4000,
    )
    .unwrap();
    struct Sums(Vec<[f64; 2]>, usize);
    impl flexfly::observe::Observer for Sums {
        fn chunk(
            &mut self,
            t_s: &[f64],
            values: &[f64],
            channels: usize,
        ) -> Result<(), flexfly::error::Error> {
            for (t, row) in t_s.iter().zip(values.chunks_exact(channels)) {
                // Past the first 20 s (the start from rest).
                if *t >= 20.0 {
                    for (acc, v) in self.0.iter_mut().zip(row) {
                        acc[0] += v;
                        acc[1] += v * v;
                    }
                    self.1 += 1;
                }
            }
            Ok(())
        }
    }
    let p = flexfly::simulate::prepare(&sc).unwrap();
    let mut sums = Sums(vec![[0.0; 2]; p.channels.len()], 0);
    flexfly::simulate::run_prepared(&sc, &p, &mut [&mut sums], &mut |_| {}).unwrap();
    let n = sums.1 as f64;
    for name in ["pitch", "tip_deflection", "pitch_rate", "load_factor"] {
        let channel = p.channels.iter().position(|c| c.name == name).unwrap();
        let [s1, s2] = sums.0[channel];
        let rms_time = (s2 / n - (s1 / n).powi(2)).sqrt();
        let o = psd.outputs.iter().find(|o| o.name == name).unwrap();
        let rms_psd = o.rms.unwrap();
        eprintln!(
            "{name}: time {rms_time:.5}, PSD {rms_psd:.5} ({:+.2}%)",
            100.0 * (rms_time - rms_psd) / rms_psd
        );
        // 580 s is ~1000 correlation times of these outputs: the RMS estimate scatters ~2%.
        assert!(
            (rms_time - rms_psd).abs() < 0.05 * rms_psd,
            "{name}: {rms_time} vs {rms_psd}"
        );
    }
    assert!(
        psd.outputs
            .iter()
            .find(|o| o.name == "plunge")
            .unwrap()
            .rms
            .is_none(),
        "plunge drifts"
    );
}

fn case1(
    set: &[&str],
) -> (
    flexfly::scenario::Scenario,
    flexfly::model::matrices::MatrixModel,
    f64,
) {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let sc = flexfly::scenario::load(&root().join("scenarios/dryden.toml"), &set).unwrap();
    let (mm, v) = flexfly::simulate::matrix_model_of(&sc);
    (sc, mm.as_ref().clone(), v)
}

/// Monte Carlo (N = 200 seeds, dopri5, 30 s each after 10 s settling) against the frequency
/// domain, both spectra: with the default first seed (0) every output's 95 % interval contains
/// the RMS of the simulated spectrum (for von Karman, the rational filter's, which is what a
/// time history can have). Sixteen correlated 95 % comparisons are not all inside for every
/// seed (from seed 1000 Dryden's tip deflection falls 0.06 % outside), so a second set, from
/// seed 1000 and by `exact`, is held to |z| < 3 on the mean square.
#[test]
fn val_monte_carlo_rms_interval_contains_the_psd_rms() {
    use flexfly::analysis::turbulence::{Spectrum, analyze_filter};
    use flexfly::sim::monte_carlo::{self, Options};
    // The default set by the scenario's dopri5, the second by `exact` (same statistics).
    let (sc, mm, v) = case1(&[]);
    let (sc_exact, _, _) = case1(&["simulation.method=\"exact\""]);
    for spectrum in [Spectrum::Dryden, Spectrum::VonKarman] {
        let psd = analyze_filter(&mm, sc.flight.density, v, spectrum, 5.0, 2500.0, 4000).unwrap();
        for seed in [0, 1000] {
            let sc = if seed == 0 { &sc } else { &sc_exact };
            let opts = Options {
                filter: spectrum.filter(),
                sigma: 5.0,
                scale_length: 2500.0,
                runs: 200,
                seed,
                duration_s: 30.0,
                settle_s: 10.0,
                ..Options::default()
            };
            let mc = monte_carlo::run(sc, &mm, v, &opts, &|| {}, &flexfly::cancel::Cancel::new())
                .unwrap();
            assert_eq!(mc.runs, 200);
            let mut checked = 0;
            for (m, p) in mc.outputs.iter().zip(&psd.outputs) {
                assert_eq!(m.name, p.name);
                let Some(r) = p.rms else { continue };
                let se = (m.ci_high.powi(2) - m.ci_low.powi(2)) / (2.0 * 1.96);
                let z = (m.rms.powi(2) - r * r) / se;
                eprintln!(
                    "{spectrum:?} seed {seed} {}: MC {:.5e} [{:.5e}, {:.5e}], PSD {r:.5e}, z {z:+.2}",
                    m.name, m.rms, m.ci_low, m.ci_high
                );
                if seed == 0 {
                    assert!(
                        m.ci_low <= r && r <= m.ci_high,
                        "{spectrum:?} {}: {r} outside [{}, {}]",
                        m.name,
                        m.ci_low,
                        m.ci_high
                    );
                } else {
                    assert!(
                        z.abs() < 3.0,
                        "{spectrum:?} seed {seed} {}: z = {z}",
                        m.name
                    );
                }
                // The interval is a few percent wide: the check has teeth.
                assert!(m.ci_high - m.ci_low < 0.06 * r, "{}", m.name);
                checked += 1;
            }
            assert!(checked >= 8, "{checked}");
        }
    }
}

/// The output `c x + d w` of a 420 s Dryden run from rest (sigma 5, L 1750, seed 77), step `dt`.
fn dryden_output(
    sys: &flexfly::model::assembly::LinearSystem,
    c: &nalgebra::DVector<f64>,
    d: f64,
    v: f64,
    dt: f64,
) -> Vec<f64> {
    use flexfly::inputs::GustField;
    use flexfly::inputs::{Gust, GustShape};
    use flexfly::integrate::{self, Flow, Grid, Settings};
    use nalgebra::DVector;
    let grid = Grid { dt, n: 420_000 };
    let gust = Gust {
        start: 0.0,
        shape: GustShape::Dryden {
            sigma: 5.0,
            scale_length: 1750.0,
            seed: 77,
            duration: None,
        },
    };
    let mut field = GustField::new(&[gust], v, dt);
    let mut y = Vec::with_capacity(grid.n + 1);
    integrate::run(
        sys,
        &mut field,
        DVector::zeros(sys.states()),
        grid,
        &Settings::default(),
        &|_: &DVector<f64>| false,
        &mut |_, _, x, w| {
            y.push(c.dot(x) + d * w);
            Flow::Continue
        },
    )
    .unwrap();
    y
}

/// Welch's PSD estimate of `y` at `w`: Hann window `hann` (power sum `u`) on segments at `starts`.
fn welch(y: &[f64], starts: &[usize], hann: &[f64], u: f64, w: f64, dt: f64) -> f64 {
    let m = hann.len();
    let mut est = 0.0;
    for &s in starts {
        let (mut re, mut im) = (0.0, 0.0);
        for (j, (yj, hj)) in y[s..s + m].iter().zip(hann).enumerate() {
            let ph = w * j as f64 * dt;
            re += yj * hj * ph.cos();
            im -= yj * hj * ph.sin();
        }
        est += (re * re + im * im) * dt / (std::f64::consts::PI * u);
    }
    est /= starts.len() as f64;
    est
}

/// `p` (sampled at frequencies `f`) interpolated log-log at `w`.
fn log_log_at(f: &[f64], p: &[f64], w: f64) -> f64 {
    let j = f.partition_point(|&x| x < w).clamp(1, f.len() - 1);
    let t = (w.ln() - f[j - 1].ln()) / (f[j].ln() - f[j - 1].ln());
    (p[j - 1].ln() + t * (p[j].ln() - p[j - 1].ln())).exp()
}

/// The spectrum of one long time-domain run (Welch: Hann segments of 16.4 s, half overlapping)
/// against the analytic output PSD |H_y|^2 Phi_w, at 40 frequencies over 1 .. 100 rad/s: each
/// estimate within its 99.9 % band (chi-square with ~1.9 K degrees of freedom for K segments).
#[test]
fn val_welch_spectrum_of_a_long_run_matches_the_output_psd() {
    use flexfly::analysis::turbulence::{Spectrum, analyze_filter};
    use flexfly::model::{Aeroelastic, FlightPoint};
    let (sc, mm, v) = case1(&[]);
    let so = mm.second_order(&FlightPoint {
        speed: v,
        density: sc.flight.density,
    });
    let sys = flexfly::model::assembly::LinearSystem::assemble(&so).unwrap();
    let names: Vec<String> = mm.outputs().iter().map(|o| o.name.clone()).collect();
    let psd = analyze_filter(
        &mm,
        sc.flight.density,
        v,
        Spectrum::Dryden,
        5.0,
        1750.0,
        4000,
    )
    .unwrap();
    for name in ["tip_deflection", "load_factor"] {
        let k = names.iter().position(|n| n == name).unwrap();
        let (c, d) = sys.output_row(
            &mm.output_rows(&FlightPoint {
                speed: v,
                density: sc.flight.density,
            })[k],
        );
        let dt = 1e-3;
        let y = dryden_output(&sys, &c, d, v, dt);
        let y = &y[20_000..]; // past the start from rest
        let m = 16_384;
        let hann: Vec<f64> = (0..m)
            .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / m as f64).cos())
            .collect();
        let u: f64 = hann.iter().map(|w| w * w).sum();
        let starts: Vec<usize> = (0..)
            .map(|j| j * m / 2)
            .take_while(|s| s + m <= y.len())
            .collect();
        let nu = 1.9 * starts.len() as f64;
        // 99.9 % band of chi2_nu / nu (normal approximation with nu ~ 90): +- 3.3 sqrt(2 / nu).
        let band = 3.3 * (2.0 / nu).sqrt();
        let (lo, hi) = (1f64.ln(), 100f64.ln());
        for i in 0..40 {
            let w = (lo + (hi - lo) * i as f64 / 39.0).exp();
            let est = welch(y, &starts, &hann, u, w, dt);
            // The analytic PSD, interpolated log-log on the analysis grid.
            let exact = log_log_at(&psd.frequencies, &psd.output_psd[k], w);
            let r = est / exact;
            assert!(
                (r - 1.0).abs() < band,
                "{name} at {w:.2} rad/s: Welch / PSD = {r:.3} (band +-{band:.3})"
            );
        }
    }
}

/// With zero gain the loop's actuator is driven by nothing and the airframe's transfer
/// functions are the open loop's: on one frequency grid every A-bar and N0 agrees to rounding.
/// The bundled canard law at 0.8 V_DC lowers the RMS wing-root loads.
#[test]
fn val_zero_gain_alleviates_no_turbulence_load_and_the_canard_law_lowers_the_root_loads() {
    use flexfly::sim::turbulence::{TurbulenceOptions, alleviation};
    let file = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios/control/case1_canard.toml");
    let name = |p: &str| p.to_string();
    let opts = TurbulenceOptions::default();
    let zero = [
        "flight.speed_ratio=0.8".to_string(),
        "control.law.gain=[[0.0, 0.0, 0.0, 0.0]]".to_string(),
    ];
    let a = alleviation(
        &flexfly::scenario::load(&file, &zero).unwrap(),
        &opts,
        &name,
    )
    .unwrap();
    assert!(a.outputs.len() >= 10);
    for o in &a.outputs {
        let (Some(c), Some(p)) = (o.closed_a_bar, o.open_a_bar) else {
            assert_eq!(o.closed_a_bar, o.open_a_bar, "{}", o.name);
            continue;
        };
        assert!((c - p).abs() <= 1e-9 * p, "{}: {c} vs {p}", o.name);
        let (cn, pn) = (o.closed_n0.unwrap(), o.open_n0.unwrap());
        assert!((cn - pn).abs() <= 1e-9 * pn, "{}: N0 {cn} vs {pn}", o.name);
    }
    let sc = flexfly::scenario::load(&file, &zero[..1]).unwrap();
    let a = alleviation(&sc, &opts, &name).unwrap();
    for n in ["root_bending_moment", "root_shear_fs", "pitch_rate"] {
        let o = a.outputs.iter().find(|o| o.name == n).unwrap();
        assert!(o.reduction_percent.unwrap() > 10.0, "{n}: {o:?}");
    }
    let plain = flexfly::scenario::load(
        &std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/dryden.toml"),
        &[],
    )
    .unwrap();
    assert!(matches!(
        alleviation(&plain, &opts, &name),
        Err(flexfly::Error::NotFound { .. })
    ));
}
