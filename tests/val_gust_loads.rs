//! The tuned discrete gust: grid-independent worst peaks, each run the same as `simulate` with
//! that gust, and bad input refused.

use std::path::PathBuf;

use flexfly::sim::gust_loads::tuned_gust;

#[path = "support/gauss.rs"]
mod quadrature;
use quadrature::gauss;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

#[test]
fn val_worst_peaks_do_not_depend_on_the_gradient_grid() {
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    let grid = |n: usize| {
        (0..n)
            .map(|i| 30.0 + 320.0 * i as f64 / (n - 1) as f64)
            .collect::<Vec<_>>()
    };
    let coarse = tuned_gust(&sc, &grid(17), 1.0, 0.1).unwrap();
    let fine = tuned_gust(&sc, &grid(161), 1.0, 0.1).unwrap();
    for (a, b) in coarse.worst.iter().zip(&fine.worst) {
        assert_eq!(a.channel, b.channel);
        assert!(
            rel(a.peak, b.peak) < 1e-3,
            "{}: {} vs {}",
            a.channel,
            a.peak,
            b.peak
        );
        // Worst H strictly inside the range or at an end, and flagged as such.
        assert!(a.gradient >= 30.0 && a.gradient <= 350.0);
        assert_eq!(
            a.at_range_end,
            a.gradient < 30.4 || a.gradient > 349.6,
            "{}: H = {}",
            a.channel,
            a.gradient
        );
    }
}

/// One gradient's peaks equal `simulate` on the bundled scenario (its CS-25 gust at H = 150 ft,
/// from 0.5 s, the aircraft at rest) through the paper's own fixed-size path, to 1e-7; the
/// root bending moment is the beam's EI h''(0) for the tip deflection, EI from the bending
/// frequency (derived in the test).
#[test]
fn val_each_gradient_run_is_simulate_with_that_gust() {
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    assert_eq!(sc.initial, flexfly::model::paper::Initial::default());
    let r = tuned_gust(&sc, &[150.0], 1.0, 0.5).unwrap();
    let sim = flexfly::simulate::run(&sc, &mut [], &mut |_| {}).unwrap();
    let find = |name: &str| {
        r.runs[0]
            .peaks
            .iter()
            .find(|p| p.0 == name)
            .unwrap_or_else(|| panic!("{name}"))
            .2
    };
    for q in sim
        .peaks
        .iter()
        .filter(|p| !p.channel.starts_with("gust") && p.channel != "alpha")
    {
        assert!(
            rel(find(&q.channel), q.max_abs) < 1e-7,
            "{}: {} vs {}",
            q.channel,
            find(&q.channel),
            q.max_abs
        );
    }
    // The root moment per unit tip deflection, derived here from MODEL.md's assumptions
    // without the library's closed form: a uniform cantilever of mass m per unit span (the wing
    // mass beta' M_T over both halves, M_T = (M_T / 2S) 2 S, S = 2 b l), bending in the shape
    // gamma at omega0, so by the Rayleigh quotient EI = omega0^2 m l^4 int gamma^2 / int
    // gamma''^2; M_root = EI h''(0) = EI gamma''(0) h_tip / l^2. gamma'' by central
    // differences, the integrals by Gauss quadrature. A different constant (the old 52/81 shear
    // slip, a moment from another shape) fails.
    let a = &sc.aircraft;
    let l = a.semi_span_len;
    let s_half = 2.0 * a.semichord * l * l;
    let m_t = a.mass_per_area * 2.0 * s_half;
    assert!((m_t - 497.0).abs() < 1.0, "M_T = {m_t}");
    let beta_p = a.mass_ratio / (1.0 + a.mass_ratio);
    let m = beta_p * m_t / (2.0 * l);
    let gamma = |e: f64| (6.0 * e * e - 4.0 * e.powi(3) + e.powi(4)) / 3.0;
    let d = 1e-3;
    let curvature = |e: f64| (gamma(e + d) - 2.0 * gamma(e) + gamma(e - d)) / (d * d);
    let int = |f: &dyn Fn(f64) -> f64| gauss(24).iter().map(|&(e, w)| w * f(e)).sum::<f64>();
    let (i_gg, i_cc) = (int(&|e| gamma(e).powi(2)), int(&|e| curvature(e).powi(2)));
    let omega0 = a.bending_frequency_rad_s;
    let ei = omega0 * omega0 * m * l.powi(4) * i_gg / i_cc;
    let k = ei * curvature(0.0) / (l * l);
    // The same EI from the dynamics' own stiffness: k_s (MODEL.md's bending row, per M_T, in
    // h/l) is the generalized stiffness of both halves, 2 EI int gamma''^2 / (M_T l^3).
    let model = flexfly::model::Model::new(a, sc.flight.density);
    let ei_ks = model.derived.k_s * m_t * l.powi(3) / (2.0 * i_cc);
    assert!(rel(ei, ei_ks) < 1e-6, "EI {ei} vs {ei_ks} from k_s");
    let ratio = find("root_bending_moment") / find("tip_deflection");
    assert!(rel(ratio, k) < 1e-6, "{ratio} vs {k}");
}

#[test]
fn bad_gust_loads_input_is_refused() {
    for args in [
        &["--from", "0"][..],
        &["--from", "nan"],
        &["--fg", "0"],
        &["--steps", "1"],
        &["--from", "200", "--to", "100"],
        &["--start", "nan"],
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_flexfly"))
            .current_dir(root())
            .args(["gust-loads", "scenarios/gust_1cos.toml"])
            .args(args)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// Gradients outside the CS-25 range 30 ..= 350 ft run, with a warning that states the range;
/// inside it, no warning.
#[test]
fn gradients_outside_the_cs_range_warn_and_run() {
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_flexfly"))
            .current_dir(root())
            .args([
                "gust-loads",
                "scenarios/gust_1cos.toml",
                "--steps",
                "3",
                "--json",
            ])
            .args(args)
            .output()
            .unwrap()
    };
    let out = run(&["--from", "10", "--to", "400"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning") && err.contains("30 ..= 350 ft"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The runs are the gradients asked for, each at CS-25.341(a)(5)'s U_ds = U_ref F_g (H /
    // 350 ft)^(1/6), U_ref = 56 ft/s EAS at sea level (= TAS there), F_g = 1.
    let runs = v["runs"].as_array().unwrap();
    let num = |x: &serde_json::Value| x.as_f64().unwrap();
    for (r, h) in runs.iter().zip([10.0, 205.0, 400.0]) {
        assert_eq!(num(&r["gradient"]), h);
        let u = 56.0 * (h / 350.0f64).powf(1.0 / 6.0);
        assert!(
            rel(num(&r["amplitude"]), u) < 1e-9,
            "U_ds({h}) = {} vs {u}",
            r["amplitude"]
        );
    }
    assert_eq!(runs.len(), 3);
    // Each channel's worst peak is at least every run's (it is refined between them), at a
    // gradient inside the range flown; the root moment and tip deflection, tuned near 160 ft
    // inside both ranges, match the CS range's 33-point search to 1e-3 (as 17 vs 161 points).
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    let cs =
        flexfly::sim::gust_loads::run(&sc, &Default::default(), &flexfly::cancel::Cancel::new())
            .unwrap();
    for w in v["worst"].as_array().unwrap() {
        let name = w["channel"].as_str().unwrap();
        let peak = num(&w["peak"]);
        for r in runs {
            let p = r["peaks"].as_array().unwrap();
            let p = p.iter().find(|p| p[0] == name).unwrap();
            assert!(
                peak >= num(&p[2]) * (1.0 - 1e-12),
                "{name}: {peak} below {}",
                p[2]
            );
        }
        let h = num(&w["gradient"]);
        assert!((10.0..=400.0).contains(&h), "{name} at {h}");
        if name == "root_bending_moment" || name == "tip_deflection" {
            let c = cs.worst.iter().find(|c| c.channel == name).unwrap();
            assert!(rel(peak, c.peak) < 1e-3, "{name}: {peak} vs {}", c.peak);
            assert!((150.0..170.0).contains(&h), "{name} at {h}");
        }
    }
    let out = run(&[]);
    assert!(out.status.success());
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning"));
}

/// Several gradients fail (here two that are not > 0, among real runs); the error reported was
/// whichever a thread met first, so it changed with the thread count (seen on case 2 at 200 Hz).
#[test]
fn regress_gust_loads_failure_does_not_depend_on_the_thread_count() {
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    // The first failure in order is the second gradient; another fails halfway, where a second
    // thread starts.
    let mut grid: Vec<f64> = (0..16).map(|i| 30.0 + 20.0 * i as f64).collect();
    grid[1] = -1.0;
    grid[8] = -2.0;
    let message = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        match pool.install(|| tuned_gust(&sc, &grid, 1.0, 0.1)) {
            Ok(_) => panic!("expected the gradients -1 and -2 to fail"),
            Err(e) => e.to_string(),
        }
    };
    let one = message(1);
    assert!(one.contains("-1"), "{one}");
    for threads in [2, 3, 8] {
        for _ in 0..3 {
            assert_eq!(message(threads), one, "{threads} threads");
        }
    }
}

/// With zero gain the loop's actuator is driven by nothing: the airframe flies as the open loop
/// does, so the alleviation is zero on every airframe channel (stepped exactly, both to
/// rounding). With the bundled law at 0.8 V_DC the loop alleviates the wing's root loads and
/// the pitch response, and each reported reduction is 1 - closed / open of the two loops' own
/// worst peaks.
#[test]
fn val_zero_gain_alleviates_nothing_and_the_canard_law_alleviates_the_root_loads() {
    use flexfly::sim::gust_loads::{TunedGustOptions, alleviation};
    let file = root().join("scenarios/control/case1_canard.toml");
    let base = [
        "flight.speed_ratio=0.8".to_string(),
        "simulation.duration=3".to_string(),
        "simulation.method=\"exact\"".to_string(),
    ];
    let opts = TunedGustOptions {
        steps: 9,
        ..Default::default()
    };
    let cancel = flexfly::cancel::Cancel::new();
    let mut zero = base.to_vec();
    zero.push("control.law.gain=[[0.0, 0.0, 0.0, 0.0]]".into());
    let sc = flexfly::scenario::load(&file, &zero).unwrap();
    let a = alleviation(&sc, &opts, &cancel).unwrap();
    assert_eq!(a.channels.len(), a.open.worst.len());
    for c in &a.channels {
        assert!(
            rel(c.closed_peak, c.open_peak) < 1e-9,
            "{}: {} vs {}",
            c.channel,
            c.closed_peak,
            c.open_peak
        );
    }
    let sc = flexfly::scenario::load(&file, &base).unwrap();
    let a = alleviation(&sc, &opts, &cancel).unwrap();
    let mut open_sc = sc.clone();
    open_sc.plant.open_loop();
    let open = flexfly::sim::gust_loads::run(&open_sc, &opts, &cancel).unwrap();
    let closed = flexfly::sim::gust_loads::run(&sc, &opts, &cancel).unwrap();
    for c in &a.channels {
        let o = open.worst.iter().find(|w| w.channel == c.channel).unwrap();
        let k = closed
            .worst
            .iter()
            .find(|w| w.channel == c.channel)
            .unwrap();
        let want = 100.0 * (1.0 - k.peak / o.peak);
        assert!(
            (c.reduction_percent.unwrap() - want).abs() < 1e-9,
            "{}",
            c.channel
        );
    }
    let reduction = |name: &str| {
        a.channels
            .iter()
            .find(|c| c.channel == name)
            .and_then(|c| c.reduction_percent)
            .unwrap()
    };
    for name in ["root_bending_moment", "root_shear", "pitch", "pitch_rate"] {
        assert!(reduction(name) > 10.0, "{name}: {:+.1} %", reduction(name));
    }
    // The canard's own channels are the closed loop's only.
    assert!(a.closed.worst.iter().any(|w| w.channel == "canard"));
    assert!(!a.channels.iter().any(|c| c.channel == "canard"));
    // A scenario without a loop has nothing to alleviate.
    let plain = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    assert!(matches!(
        alleviation(&plain, &opts, &cancel),
        Err(flexfly::Error::NotFound { .. })
    ));
}
