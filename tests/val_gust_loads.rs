//! The tuned discrete gust: grid-independent worst peaks, each run the same as `simulate` with
//! that gust, and bad input refused.

use std::path::PathBuf;

use flexfly::sim::gust_loads::tuned_gust;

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
/// root bending moment is the mode-displacement constant times the tip deflection.
#[test]
fn each_gradient_run_is_simulate_with_that_gust() {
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
    // M_root = (13/81) omega0^2 beta' M_T l h (the mode-displacement constant; M_T = 497 slug).
    let a = &sc.aircraft;
    let m_t = flexfly::model::Model::new(a, sc.flight.density)
        .derived
        .total_mass;
    assert!((m_t - 497.0).abs() < 1.0, "M_T = {m_t}");
    let beta_p = a.mass_ratio / (1.0 + a.mass_ratio);
    let k = 13.0 / 81.0 * a.bending_frequency_rad_s.powi(2) * beta_p * m_t * a.semi_span_len;
    let ratio = find("root_bending_moment") / find("tip_deflection");
    assert!(rel(ratio, k) < 1e-9, "{ratio} vs {k}");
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
    assert!(v.is_object());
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
