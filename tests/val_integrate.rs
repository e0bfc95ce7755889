//! Time integration against the exact solution x(t) = expm(A t) x0 (and the exact
//! discretization of a step gust), and rk4's order of convergence.

use flexfly::inputs::GustField;
use flexfly::inputs::{Gust, GustShape};
use flexfly::integrate::Method;
use flexfly::integrate::{self, Flow, Grid, Settings};
use flexfly::model::Model;
use flexfly::model::paper::Aircraft;
use flexfly::statespace::{Mat6, StateSpace, Vec6};
use nalgebra::SMatrix;

fn case1_ss(ratio: f64) -> StateSpace {
    let m = Model::new(&Aircraft::default(), 0.0023769);
    StateSpace::new(&m.at_ratio(ratio)).unwrap()
}

fn x0() -> Vec6 {
    // 1 deg pitch, a little tip deflection: excites every mode.
    Vec6::from([0.0, 0.002, 1f64.to_radians(), 0.0, 0.0, 0.0])
}

fn simulate(ss: &StateSpace, gusts: &[Gust], settings: Settings, grid: Grid) -> Vec<(f64, Vec6)> {
    let mut field = GustField::new(gusts, ss.speed, grid.dt);
    let mut out = Vec::new();
    let mut sink = |_k: usize, t: f64, x: &Vec6, _w: f64| {
        out.push((t, *x));
        Flow::Continue
    };
    integrate::run(
        ss,
        &mut field,
        x0(),
        grid,
        &settings,
        &|_: &Vec6| false,
        &mut sink,
    )
    .unwrap();
    out
}

/// x(t) for a step gust of `u` from `t_g`: piecewise exact via the augmented exponential.
fn exact(ss: &StateSpace, t: f64, t_g: f64, u: f64) -> Vec6 {
    let free = |x: Vec6, dt: f64| (ss.a * dt).exp() * x;
    if t <= t_g || u == 0.0 {
        return free(x0(), t);
    }
    let xg = free(x0(), t_g);
    let mut aug = SMatrix::<f64, 7, 7>::zeros();
    aug.fixed_view_mut::<6, 6>(0, 0).copy_from(&ss.a);
    aug.fixed_view_mut::<6, 1>(0, 6).copy_from(&(ss.g * u));
    let e = (aug * (t - t_g)).exp();
    let phi: Mat6 = e.fixed_view::<6, 6>(0, 0).into();
    let gam: Vec6 = e.fixed_view::<6, 1>(0, 6).into();
    phi * xg + gam
}

fn max_rel_error(ss: &StateSpace, run: &[(f64, Vec6)], t_g: f64, u: f64) -> f64 {
    let ex: Vec<Vec6> = run.iter().map(|(t, _)| exact(ss, *t, t_g, u)).collect();
    let scale = ex.iter().map(|x| x.norm()).fold(0.0, f64::max);
    run.iter()
        .zip(&ex)
        .map(|((_, x), e)| (x - e).norm() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn val_dopri5_and_dop853_match_matrix_exponential_to_1e8() {
    let ss = case1_ss(0.86);
    let grid = Grid { dt: 1e-3, n: 5000 };
    for method in [Method::Dopri5, Method::Dop853] {
        let run = simulate(
            &ss,
            &[],
            Settings {
                method,
                rtol: 1e-12,
                atol: 1e-15,
                ..Settings::default()
            },
            grid,
        );
        assert_eq!(run.len(), 5001, "one sample per grid point");
        for (k, (t, _)) in run.iter().enumerate() {
            assert_eq!(*t, k as f64 * 1e-3, "samples exactly on the grid");
        }
        let err = max_rel_error(&ss, &run, 0.0, 0.0);
        assert!(err < 1e-8, "{method:?}: max relative error {err:e}");
    }
}

#[test]
fn val_step_gust_off_grid_start_matches_exact_discretization() {
    // The gust starts between samples (t = 0.1234 s): the integrator must restart there.
    let ss = case1_ss(0.80);
    let (t_g, u) = (0.1234, 10.0);
    let gust = Gust {
        start: t_g,
        shape: GustShape::SharpEdged {
            amplitude: u,
            duration: None,
        },
    };
    let grid = Grid { dt: 1e-3, n: 2000 };
    for method in [Method::Dopri5, Method::Dop853] {
        let run = simulate(
            &ss,
            std::slice::from_ref(&gust),
            Settings {
                method,
                rtol: 1e-12,
                atol: 1e-15,
                ..Settings::default()
            },
            grid,
        );
        let err = max_rel_error(&ss, &run, t_g, u);
        assert!(err < 1e-8, "{method:?}: max relative error {err:e}");
    }
}

/// Bug: with Dryden turbulence and steps no longer than the output interval, the state at the end
/// of every solver run (each 1000-sample chunk here) was ode_solvers' dense output extrapolated
/// from the step before (velocities off by 1e4x). Sampled turbulence is linear between samples
/// with a kink at each; the integrator now restarts at every sample and the end point of a dense
/// run is checked. dopri5 matches the exact first-order-hold discretization (augmented
/// exponential of [A g 0; 0 0 1; 0 0 0]) on every sample interval, and so does dop853 since
/// its stage-12 node is fixed (`val_dop853_time_dependent_forcing`).
#[test]
fn val_dryden_with_dopri5_and_dop853_matches_exact_first_order_hold() {
    let ss = case1_ss(0.80);
    let gust = Gust {
        start: 0.0,
        shape: GustShape::Dryden {
            sigma: 5.0,
            scale_length: 1750.0,
            seed: 1,
            duration: None,
        },
    };
    let grid = Grid { dt: 1e-3, n: 5000 };
    let mut aug = SMatrix::<f64, 8, 8>::zeros();
    aug.fixed_view_mut::<6, 6>(0, 0).copy_from(&ss.a);
    aug.fixed_view_mut::<6, 1>(0, 6).copy_from(&ss.g);
    aug[(6, 7)] = 1.0;
    let e = (aug * grid.dt).exp();
    for method in [Method::Dopri5, Method::Dop853] {
        let mut field = GustField::new(std::slice::from_ref(&gust), ss.speed, grid.dt);
        let mut run: Vec<(Vec6, f64)> = Vec::new();
        let mut sink = |_k: usize, _t: f64, x: &Vec6, w: f64| {
            run.push((*x, w));
            Flow::Continue
        };
        integrate::run(
            &ss,
            &mut field,
            x0(),
            grid,
            &Settings {
                method,
                rtol: 1e-12,
                atol: 1e-15,
                chunk_samples: 1000,
                ..Settings::default()
            },
            &|_: &Vec6| false,
            &mut sink,
        )
        .unwrap_or_else(|err| panic!("{method:?}: {err}"));
        assert_eq!(run.len(), grid.n + 1);
        // The input reported at each sample is the generator's sequence (chunked generation).
        let series = flexfly::inputs::Shaped::sample_series(
            flexfly::inputs::Filter::Dryden,
            5.0,
            1750.0,
            ss.speed,
            grid.dt,
            1,
            grid.n + 1,
        );
        assert!(
            run.iter()
                .zip(&series)
                .all(|(r, w)| (r.1 - w).abs() <= 1e-12 * (1.0 + w.abs()))
        );
        assert!(
            run.iter().map(|r| r.1.abs()).fold(0.0, f64::max) > 1.0,
            "turbulence present"
        );
        let (mut worst, mut scale) = (0.0f64, 0.0f64);
        for k in 0..grid.n {
            // One interval at a time from the integrated state: the local error.
            let x = run[k].0;
            let (w0, w1) = (run[k].1, run[k + 1].1);
            let mut z = nalgebra::SVector::<f64, 8>::zeros();
            z.fixed_rows_mut::<6>(0).copy_from(&x);
            z[6] = w0;
            z[7] = (w1 - w0) / grid.dt;
            let x: Vec6 = (e * z).fixed_rows::<6>(0).into();
            worst = worst.max((run[k + 1].0 - x).norm());
            scale = scale.max(x.norm());
        }
        assert!(
            worst / scale < 1e-8,
            "{method:?}: max relative error {:e}",
            worst / scale
        );
    }
}

#[test]
fn val_rk4_converges_at_fourth_order() {
    let ss = case1_ss(0.86);
    let grid = Grid { dt: 4e-3, n: 500 };
    let errs: Vec<f64> = [4e-3, 2e-3, 1e-3]
        .iter()
        .map(|&h| {
            let run = simulate(
                &ss,
                &[],
                Settings {
                    method: Method::Rk4,
                    rk4_step_s: Some(h),
                    ..Settings::default()
                },
                grid,
            );
            max_rel_error(&ss, &run, 0.0, 0.0)
        })
        .collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (order - 4.0).abs() < 0.3,
            "observed order {order} from errors {errs:?}"
        );
    }
}

#[test]
fn val_amplitude_limit_stops_before_overflow() {
    // 1.5 V_DC: an aperiodic root near +34/s; without a limit the state would overflow.
    let ss = case1_ss(1.5);
    let grid = Grid {
        dt: 1e-3,
        n: 200_000,
    };
    let mut field = GustField::default();
    let mut last = Vec6::zeros();
    let mut n = 0;
    let lim = 90f64.to_radians();
    let outcome = integrate::run(
        &ss,
        &mut field,
        x0(),
        grid,
        &Settings::default(),
        &|x: &Vec6| x[2].abs() > lim,
        &mut |_, _, x, _| {
            last = *x;
            n += 1;
            Flow::Continue
        },
    )
    .unwrap();
    let (t_hit, x_hit) = outcome.limit_hit.expect("limit reached");
    assert!(x_hit[2].abs() > lim && x_hit.iter().all(|v| v.is_finite()));
    assert!(
        last[2].abs() <= lim && n > 10 && (t_hit - (n - 1) as f64 * 1e-3) <= 1e-3 + 1e-12,
        "t_hit {t_hit}, n {n}"
    );
}

/// Bug: past t = 32772.096 s at 1 kHz, t_k / dt came out ~4e-9 below k, the chunk's last
/// sample was taken as k - 1, and a zero-length solver run failed ("step size underflow").
/// Every sample time maps back to its own index, for runs of up to 1e8 samples.
#[test]
fn sample_index_of_sample_time_is_exact_at_large_k() {
    for dt in [1e-3, 1e-4, 1.0 / 3.0e3] {
        let grid = flexfly::integrate::Grid { dt, n: 100_000_000 };
        for k in (0..100_000_000usize)
            .step_by(9_973)
            .chain(32_772_000..32_773_000)
        {
            assert_eq!(
                grid.last_index_at_or_before(grid.time(k)),
                k,
                "dt {dt}, k {k}"
            );
            assert_eq!(grid.last_index_at_or_before(grid.time(k) + 0.5 * dt), k);
        }
    }
}

/// Bug: ode_solvers 0.6.2's DOP853 tableau has c_12 = 0 (Hairer and scipy: 1), so stage 12 of
/// every step saw the input at the step start: for x' = A x + g w(t) it took ~590 steps for
/// 1 ms of a ramp and tripped the stiffness test on sampled turbulence. Fixed by the vendored
/// patch (vendor/ode_solvers/PATCHED.md): a ramp gust w = 5 + 100 t over 1 ms is a degree-1
/// input, which the 8th-order method integrates in one step, to the matrix exponential.
#[test]
fn val_dop853_time_dependent_forcing() {
    let ss = case1_ss(0.80);
    let grid = Grid { dt: 1e-3, n: 1 };
    let gust = Gust {
        start: 0.0,
        shape: GustShape::Table {
            file: "ramp.csv".into(),
            t_s: vec![0.0, 0.002],
            w: vec![5.0, 5.2],
        },
    };
    let mut field = GustField::new(std::slice::from_ref(&gust), ss.speed, grid.dt);
    let mut last = Vec6::zeros();
    let out = integrate::run(
        &ss,
        &mut field,
        x0(),
        grid,
        &Settings {
            method: Method::Dop853,
            ..Settings::default()
        },
        &|_: &Vec6| false,
        &mut |_, _, x, _| {
            last = *x;
            Flow::Continue
        },
    )
    .unwrap();
    // From the initial-step guess up, growing at most 6x per step (the bug: ~590 steps).
    assert!(
        out.stats.accepted_steps + out.stats.rejected_steps <= 8,
        "{:?}",
        out.stats
    );
    let mut aug = SMatrix::<f64, 8, 8>::zeros();
    aug.fixed_view_mut::<6, 6>(0, 0).copy_from(&ss.a);
    aug.fixed_view_mut::<6, 1>(0, 6).copy_from(&ss.g);
    aug[(6, 7)] = 1.0;
    let mut z = nalgebra::SVector::<f64, 8>::zeros();
    z.fixed_rows_mut::<6>(0).copy_from(&x0());
    z[6] = 5.0;
    z[7] = 100.0;
    let exact: Vec6 = ((aug * grid.dt).exp() * z).fixed_rows::<6>(0).into();
    assert!(
        (last - exact).norm() <= 1e-9 * exact.norm(),
        "{last} vs {exact}"
    );
}

/// `exact` (the exact discretization, no ODE solver) against dopri5 at rtol 1e-10, sample by
/// sample: a free response, a 1-cosine gust whose end falls between samples (a partial step),
/// and Dryden turbulence (piecewise-linear input, exact for the quadrature).
#[test]
fn val_exact_equals_dopri5_on_free_one_minus_cosine_and_dryden() {
    let ss = case1_ss(0.86);
    let grid = Grid {
        dt: 1e-3,
        n: 10_000,
    };
    let cases: [(&str, Vec<Gust>); 3] = [
        ("free", vec![]),
        (
            "1-cosine",
            vec![Gust {
                start: 0.5004,
                shape: GustShape::OneMinusCosine {
                    amplitude: 20.0,
                    gradient: 250.0,
                },
            }],
        ),
        (
            "dryden",
            vec![Gust {
                start: 0.0,
                shape: GustShape::Dryden {
                    sigma: 5.0,
                    scale_length: 1750.0,
                    seed: 3,
                    duration: None,
                },
            }],
        ),
    ];
    for (name, gusts) in cases {
        let rk = simulate(
            &ss,
            &gusts,
            Settings {
                method: Method::Dopri5,
                rtol: 1e-10,
                atol: 1e-14,
                ..Settings::default()
            },
            grid,
        );
        let ex = simulate(
            &ss,
            &gusts,
            Settings {
                method: Method::Exact,
                ..Settings::default()
            },
            grid,
        );
        assert_eq!(rk.len(), ex.len(), "{name}");
        let scale = ex.iter().map(|(_, x)| x.norm()).fold(0.0, f64::max);
        let worst = rk.iter().zip(&ex).map(|((ta, a), (tb, b))| {
            assert_eq!(ta.to_bits(), tb.to_bits());
            (a - b).norm() / scale
        });
        let worst = worst.fold(0.0, f64::max);
        assert!(worst < 1e-8, "{name}: max relative difference {worst:e}");
        if !gusts.is_empty() {
            // The gust matters: the response differs from the free one by far more than that.
            let free = simulate(
                &ss,
                &[],
                Settings {
                    method: Method::Exact,
                    ..Settings::default()
                },
                grid,
            );
            let d = free
                .iter()
                .zip(&ex)
                .map(|((_, a), (_, b))| (a - b).norm())
                .fold(0.0, f64::max);
            assert!(d / scale > 1e-3, "{name}: {d}");
        }
    }
}

/// The step gust against its closed form: exact to round-off, far tighter than any RK run.
#[test]
fn val_exact_step_gust_to_round_off() {
    let ss = case1_ss(0.86);
    let grid = Grid { dt: 1e-3, n: 3000 };
    let gust = Gust {
        start: 0.2505,
        shape: GustShape::SharpEdged {
            amplitude: 10.0,
            duration: None,
        },
    };
    let run = simulate(
        &ss,
        &[gust],
        Settings {
            method: Method::Exact,
            ..Settings::default()
        },
        grid,
    );
    let err = max_rel_error(&ss, &run, 0.2505, 10.0);
    assert!(err < 1e-11, "{err:e}");
}

/// `exact` on turbulence alone takes the first-order hold of the samples (two products per
/// step): it equals the augmented exponential of [A g 0; 0 0 1; 0 0 0] interval by interval to
/// round-off, and the general quadrature path (the same turbulence beside a zero step gust,
/// which keeps it) to 1e-12.
#[test]
fn val_exact_first_order_hold_on_turbulence_to_round_off() {
    let ss = case1_ss(0.80);
    let grid = Grid { dt: 1e-3, n: 5000 };
    let dryden = Gust {
        start: 0.0,
        shape: GustShape::Dryden {
            sigma: 5.0,
            scale_length: 1750.0,
            seed: 2,
            duration: None,
        },
    };
    let zero = Gust {
        start: 0.0,
        shape: GustShape::SharpEdged {
            amplitude: 0.0,
            duration: None,
        },
    };
    let run = |gusts: &[Gust]| {
        let mut field = GustField::new(gusts, ss.speed, grid.dt);
        let mut out: Vec<(Vec6, f64)> = Vec::new();
        let mut sink = |_k: usize, _t: f64, x: &Vec6, w: f64| {
            out.push((*x, w));
            Flow::Continue
        };
        integrate::run(
            &ss,
            &mut field,
            x0(),
            grid,
            &Settings {
                method: Method::Exact,
                ..Settings::default()
            },
            &|_: &Vec6| false,
            &mut sink,
        )
        .unwrap();
        out
    };
    let hold = run(std::slice::from_ref(&dryden));
    let quad = run(&[dryden.clone(), zero]);
    let scale = hold.iter().map(|r| r.0.norm()).fold(0.0, f64::max);
    let diff = hold
        .iter()
        .zip(&quad)
        .map(|(a, b)| (a.0 - b.0).norm())
        .fold(0.0, f64::max);
    assert!(
        diff <= 1e-12 * scale,
        "hold vs quadrature {:e}",
        diff / scale
    );
    let mut aug = SMatrix::<f64, 8, 8>::zeros();
    aug.fixed_view_mut::<6, 6>(0, 0).copy_from(&ss.a);
    aug.fixed_view_mut::<6, 1>(0, 6).copy_from(&ss.g);
    aug[(6, 7)] = 1.0;
    let e = (aug * grid.dt).exp();
    let worst = (0..grid.n)
        .map(|k| {
            let mut z = nalgebra::SVector::<f64, 8>::zeros();
            z.fixed_rows_mut::<6>(0).copy_from(&hold[k].0);
            z[6] = hold[k].1;
            z[7] = (hold[k + 1].1 - hold[k].1) / grid.dt;
            let x: Vec6 = (e * z).fixed_rows::<6>(0).into();
            (hold[k + 1].0 - x).norm()
        })
        .fold(0.0, f64::max);
    assert!(
        worst <= 1e-12 * scale,
        "one interval against the augmented exponential {:e}",
        worst / scale
    );
}

/// Case 2 at x = 0.25, output at 200 Hz: dopri5 stopped at t = 0 with "the problem seems to
/// become stiff" on a stable aircraft (|lambda| < 36 1/s, h lambda ~ 0.2). Hairer's stiffness
/// estimate measures ||A|| (~ omega^2 in [xi; xi'] form), not the spectral radius. Both adaptive
/// methods now finish and agree with the exact discretization.
#[test]
fn regress_dopri5_long_steps_are_not_stiff() {
    struct Keep(Vec<Vec<f64>>);
    impl flexfly::observe::Observer for Keep {
        fn chunk(&mut self, _t: &[f64], v: &[f64], n: usize) -> Result<(), flexfly::Error> {
            self.0.extend(v.chunks_exact(n).map(|r| r.to_vec()));
            Ok(())
        }
    }
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/case2_x025.toml");
    let fly = |method: &str| {
        let sc = flexfly::scenario::load(
            &path,
            &[
                "simulation.output_rate=200".into(),
                format!("simulation.method=\"{method}\""),
            ],
        )
        .unwrap();
        let mut keep = Keep(Vec::new());
        let r = flexfly::simulate::run(&sc, &mut [&mut keep], &mut |_| {}).unwrap();
        assert_eq!(r.stop, flexfly::simulate::StopReason::Completed, "{method}");
        keep.0
    };
    let exact = fly("exact");
    for method in ["dopri5", "dop853"] {
        let run = fly(method);
        assert_eq!(run.len(), exact.len(), "{method}");
        // pitch [deg] and tip deflection [ft], against their peaks
        for ch in [1, 2] {
            let peak = exact.iter().map(|v| v[ch].abs()).fold(0.0, f64::max);
            let err = run
                .iter()
                .zip(&exact)
                .map(|(a, b)| (a[ch] - b[ch]).abs())
                .fold(0.0, f64::max);
            assert!(
                err < 1e-6 * peak,
                "{method} channel {ch}: {err:e} of {peak:e}"
            );
        }
    }
}
