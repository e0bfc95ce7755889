//! Benchmarks: the 20 s case-1 run at 0.86 V_DC (dopri5, dop853) against stepping the exact
//! discrete transition matrix on the same grid; the stability analysis of one configuration.

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use flexfly::inputs::GustField;
use flexfly::integrate::Method;
use flexfly::integrate::{self, Flow, Grid, Settings};
use flexfly::model::Model;
use flexfly::model::paper::Aircraft;
use flexfly::observe::{CsvWriter, Observer};
use flexfly::simulate;
use flexfly::stability::{self, SearchOptions};
use flexfly::statespace::{StateSpace, Vec6};

fn setup() -> (StateSpace, Vec6, Grid) {
    let m = Model::new(&Aircraft::default(), 0.0023769);
    let ss = StateSpace::new(&m.at_ratio(0.86)).unwrap();
    let x0 = Vec6::from([0.0, 0.0, 1f64.to_radians(), 0.0, 0.0, 0.0]);
    (
        ss,
        x0,
        Grid {
            dt: 1e-3,
            n: 20_000,
        },
    )
}

/// The 20 s case-1 run by dopri5 and dop853, and by stepping the exact transition matrix.
fn bench_integration(g: &mut BenchmarkGroup<'_, WallTime>, ss: &StateSpace, x0: Vec6, grid: Grid) {
    for method in [Method::Dopri5, Method::Dop853] {
        g.bench_function(format!("integrate_{}_rtol1e-9", method.name()), |b| {
            b.iter(|| {
                let mut field = GustField::default();
                let mut acc = 0.0;
                let mut sink = |_k: usize, _t: f64, x: &Vec6, _w: f64| {
                    acc += x[2];
                    Flow::Continue
                };
                integrate::run(
                    ss,
                    &mut field,
                    x0,
                    grid,
                    &Settings {
                        method,
                        rtol: 1e-9,
                        atol: 1e-12,
                        ..Settings::default()
                    },
                    &|_: &Vec6| false,
                    &mut sink,
                )
                .unwrap();
                std::hint::black_box(acc)
            })
        });
    }
    let phi = (ss.a * grid.dt).exp();
    g.bench_function("exact_transition_matrix_stepping", |b| {
        b.iter(|| {
            let mut x = x0;
            let mut acc = 0.0;
            for _ in 0..grid.n {
                x = phi * x;
                acc += x[2];
            }
            std::hint::black_box(acc)
        })
    });
}

/// The whole `simulate` job in-process, with and without a 4-column CSV.
fn bench_simulate_end_to_end(g: &mut BenchmarkGroup<'_, WallTime>) {
    // The whole `simulate` job in-process (scenario parse, integration, channels, detection,
    // peaks), with and without the 4-column CSV that bench/compare.py writes.
    let scen = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/bench_086.toml");
    let dir = tempfile::tempdir().unwrap();
    let cols: Vec<String> = ["plunge", "pitch", "tip_deflection"]
        .map(String::from)
        .to_vec();
    for with_csv in [false, true] {
        g.bench_function(
            if with_csv {
                "simulate_end_to_end_csv4"
            } else {
                "simulate_end_to_end_no_output"
            },
            |b| {
                b.iter(|| {
                    let sc = flexfly::scenario::load(&scen, &[]).unwrap();
                    let p = simulate::prepare(&sc).unwrap();
                    let mut csv = with_csv.then(|| {
                        let select = p.channels_named(&cols).unwrap();
                        CsvWriter::create(&dir.path().join("b.csv"), &p.csv_columns(Some(&select)))
                            .unwrap()
                    });
                    let mut obs: Vec<&mut dyn Observer> = Vec::new();
                    if let Some(c) = csv.as_mut() {
                        obs.push(c);
                    }
                    let r = simulate::run_prepared(&sc, &p, &mut obs, &mut |_| {}).unwrap();
                    if let Some(c) = csv {
                        c.finish().unwrap();
                    }
                    std::hint::black_box(r.samples)
                })
            },
        );
    }
}

/// The stability analyses of case 1: quasi-steady (general and quartic), lag states and p-k.
fn bench_stability(c: &mut Criterion) {
    let model = Model::new(&Aircraft::default(), 0.0023769);
    // The one analysis every model gets, on the paper aircraft in Roger form, beside the
    // paper's closed form (Hurwitz on its quartic) that used to be its own path.
    let qs = flexfly::model::paper::to_matrix_model(&model, flexfly::units::Units::Us, "case1");
    let v = model.v_dc;
    c.bench_function("stability_analysis_case1", |b| {
        b.iter(|| {
            flexfly::analysis::general::stability(&qs, model.derived.rho, 0.02 * v, 3.0 * v, 600)
                .unwrap()
        })
    });
    c.bench_function("stability_quartic_case1", |b| {
        b.iter(|| stability::quartic_crossings(&model, &SearchOptions::default()).unwrap())
    });
    // Unsteady: the 12-state lag-state eigen analysis (same 600-point grid) and p-k with
    // Theodorsen's C(k).
    let theory = flexfly::aero::Theory::Unsteady {
        wagner: flexfly::aero::JONES_WAGNER.to_vec(),
        kussner: flexfly::aero::KUSSNER.to_vec(),
    };
    let mm = flexfly::model::paper::to_matrix_model_with(
        &model,
        flexfly::units::Units::Us,
        "unsteady",
        &theory,
    );
    let (v0, v1) = (0.02 * model.v_dc, 3.0 * model.v_dc);
    c.bench_function("stability_analysis_case1_lag_states", |b| {
        b.iter(|| {
            flexfly::analysis::general::stability(&mm, model.derived.rho, v0, v1, 600).unwrap()
        })
    });
    c.bench_function("pk_theodorsen_case1", |b| {
        b.iter(|| {
            flexfly::analysis::pk::flutter(
                &model,
                &flexfly::aero::theodorsen,
                &flexfly::analysis::pk::PkOptions::default(),
            )
            .unwrap()
        })
    });
}

fn bench(c: &mut Criterion) {
    let (ss, x0, grid) = setup();
    let mut g = c.benchmark_group("case1_086_20s_1khz");
    bench_integration(&mut g, &ss, x0, grid);
    bench_simulate_end_to_end(&mut g);
    g.finish();
    bench_stability(c);
}

#[path = "../tests/support/random_model.rs"]
mod support;

/// Time per simulated second of a model file through the general path (`simulate::run_prepared`:
/// assembled n-DOF system, every channel, detection), n = 3 (the exported paper aircraft) and
/// random models of n = 10, 20, 50 with natural frequencies spread over the same band
/// (5 .. 60 rad/s), so the step count stays comparable and the per-step O(n^2) cost shows;
/// beside it, the paper's fixed-size path for the same 1 s.
fn bench_general(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let mut g = c.benchmark_group("model_file_1s_1khz");
    g.sample_size(20);
    let paper = Model::new(&Aircraft::default(), 0.0023769);
    let mm = flexfly::model::paper::to_matrix_model(&paper, flexfly::units::Units::Us, "paper");
    let mut models = vec![(
        3usize,
        flexfly::model::matrices::to_toml(&mm, None).unwrap(),
        "speed_ratio = 0.86\ndensity = 0.0023769".to_string(),
        "theta = 0.017453292519943295",
    )];
    for n in [10usize, 20, 50] {
        let omegas: Vec<f64> = (0..n)
            .map(|i| 5.0 + 55.0 * i as f64 / (n - 1) as f64)
            .collect();
        models.push((
            n,
            support::random_model(&omegas, 7),
            "speed = 30.0\ndensity = 1.225".to_string(),
            "q0 = 0.01",
        ));
    }
    for (n, text, flight, initial) in &models {
        std::fs::write(dir.path().join(format!("m{n}.toml")), text).unwrap();
        let scen = dir.path().join(format!("s{n}.toml"));
        std::fs::write(&scen, format!("[model]\nfile = \"m{n}.toml\"\n[flight]\n{flight}\n[initial]\n{initial}\n[simulation]\nduration = 1.0\nmethod = \"dop853\"\nrtol = 1e-9\natol = 1e-12\n")).unwrap();
        let sc = flexfly::scenario::load(&scen, &[]).unwrap();
        let p = flexfly::simulate::prepare(&sc).unwrap();
        g.bench_function(format!("general_n{n}"), |b| {
            b.iter(|| {
                std::hint::black_box(
                    flexfly::simulate::run_prepared(&sc, &p, &mut [], &mut |_| {})
                        .unwrap()
                        .samples,
                )
            })
        });
    }
    let scen = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/bench_086.toml");
    let sc = flexfly::scenario::load(&scen, &["simulation.duration=1.0".into()]).unwrap();
    g.bench_function("paper_fixed_size_n3", |b| {
        b.iter(|| std::hint::black_box(simulate::run(&sc, &mut [], &mut |_| {}).unwrap().samples))
    });
    g.finish();
}

/// The same 60 s at 1 kHz (case 1 at 0.80 V_DC, 1 deg pitch) free and in Dryden turbulence
/// (sigma 5 ft/s, L 1750 ft), integration only, per method: an adaptive method in turbulence
/// takes at least one step per sample (the input's kinks), so this ratio is the price of that;
/// `exact` is the floor.
fn bench_turbulence(c: &mut Criterion) {
    let m = Model::new(&Aircraft::default(), 0.0023769);
    let ss = StateSpace::new(&m.at_ratio(0.80)).unwrap();
    let x0 = Vec6::from([0.0, 0.0, 1f64.to_radians(), 0.0, 0.0, 0.0]);
    let grid = Grid {
        dt: 1e-3,
        n: 60_000,
    };
    let dryden = flexfly::inputs::Gust {
        start: 0.0,
        shape: flexfly::inputs::GustShape::Dryden {
            sigma: 5.0,
            scale_length: 1750.0,
            seed: 1,
            duration: None,
        },
    };
    let mut g = c.benchmark_group("turbulence_60s_1khz");
    g.sample_size(10);
    for method in [Method::Dopri5, Method::Dop853, Method::Rk4, Method::Exact] {
        for turbulent in [false, true] {
            let name = format!(
                "{}_{}",
                method.name(),
                if turbulent { "dryden" } else { "free" }
            );
            g.bench_function(name, |b| {
                b.iter(|| {
                    let mut field = if turbulent {
                        GustField::new(std::slice::from_ref(&dryden), ss.speed, grid.dt)
                    } else {
                        GustField::default()
                    };
                    let mut acc = 0.0;
                    let mut sink = |_k: usize, _t: f64, x: &Vec6, _w: f64| {
                        acc += x[2] * x[2];
                        Flow::Continue
                    };
                    integrate::run(
                        &ss,
                        &mut field,
                        x0,
                        grid,
                        &Settings {
                            method,
                            ..Settings::default()
                        },
                        &|_: &Vec6| false,
                        &mut sink,
                    )
                    .unwrap();
                    std::hint::black_box(acc)
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench, bench_general, bench_turbulence);
criterion_main!(benches);
