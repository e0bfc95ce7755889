//! `exact` in modal coordinates against dense stepping and the matrix exponential (nalgebra's
//! Pade expm, an independent method), and its fallback to dense stepping.

use flexfly::inputs::GustField;
use flexfly::integrate::Method;
use flexfly::integrate::{self, Flow, Grid, Settings, SteppingKind};
use nalgebra::DVector;

#[path = "support/random_model.rs"]
mod support;

struct Collect(Vec<(f64, Vec<f64>)>);
impl flexfly::observe::Observer for Collect {
    fn chunk(
        &mut self,
        t_s: &[f64],
        values: &[f64],
        channels: usize,
    ) -> Result<(), flexfly::Error> {
        for (k, t) in t_s.iter().enumerate() {
            self.0
                .push((*t, values[k * channels..(k + 1) * channels].to_vec()));
        }
        Ok(())
    }
}

/// Loads a scenario on the model text; `extra` goes after the [simulation] table.
fn scenario(
    dir: &std::path::Path,
    model: &str,
    initial: &str,
    extra: &str,
) -> flexfly::scenario::Scenario {
    std::fs::write(dir.join("m.toml"), model).unwrap();
    let text = format!(
        "[model]\nfile = \"m.toml\"\n[flight]\nspeed = 10.0\ndensity = 1.0\n[initial]\n{initial}\n[simulation]\nduration = 3.0\nmethod = \"exact\"\n{extra}"
    );
    std::fs::write(dir.join("s.toml"), text).unwrap();
    flexfly::scenario::load(&dir.join("s.toml"), &[]).unwrap()
}

/// Runs the scenario (modal where it can) and, on the same system and gusts, the dense
/// per-sample exact stepper; returns both state histories (DOFs and rates) and the report.
/// Modal run's samples, dense stepper's states, the report, and the initial state.
type Histories = (
    Vec<Vec<f64>>,
    Vec<DVector<f64>>,
    flexfly::simulate::SimReport,
    DVector<f64>,
);

fn modal_and_dense(sc: &flexfly::scenario::Scenario) -> Histories {
    let p = flexfly::simulate::prepare(sc).unwrap();
    let mut obs = Collect(Vec::new());
    let report = flexfly::simulate::run_prepared(sc, &p, &mut [&mut obs], &mut |_| {}).unwrap();
    let dt = 1.0 / sc.simulation.output_rate_hz;
    let grid = Grid {
        dt,
        n: (sc.simulation.duration_s * sc.simulation.output_rate_hz + 1e-9).floor() as usize,
    };
    let mut field = GustField::new(&sc.gusts, p.speed, dt);
    let mut dense = Vec::new();
    let settings = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    integrate::run(
        &p.sys,
        &mut field,
        p.x0.clone(),
        grid,
        &settings,
        &|_: &DVector<f64>| false,
        &mut |_, _, x, _| {
            dense.push(x.clone());
            Flow::Continue
        },
    )
    .unwrap();
    (
        obs.0.into_iter().map(|(_, v)| v).collect(),
        dense,
        report,
        p.x0.clone(),
    )
}

/// Random 20- and 50-mode models, released and hit by a 1-cosine gust (breakpoints inside
/// intervals, the 4-point quadrature): modal equals dense to 1e-10 of the response's max, and
/// the free response before the gust equals expm(A t) x0.
#[test]
fn val_modal_equals_dense_on_random_models() {
    let dir = tempfile::tempdir().unwrap();
    for (n, seed) in [(20usize, 11u64), (50, 12)] {
        let omegas: Vec<f64> = (0..n).map(|i| 2.0 + 1.7 * i as f64).collect();
        let init: Vec<String> = (0..n)
            .map(|i| format!("q{i} = {:?}", 0.01 * ((i * 7 % 5) as f64 - 2.0)))
            .collect();
        let gust = "[[gust]]\ntype = \"one_minus_cosine\"\nstart = 1.0003\ngradient = 3.65\namplitude = 0.5\n";
        let sc = scenario(
            dir.path(),
            &support::random_model(&omegas, seed),
            &init.join("\n"),
            gust,
        );
        let (modal, dense, report, x0) = modal_and_dense(&sc);
        let st = report.stepping.as_ref().expect("stepping reported");
        assert_eq!(st.kind, SteppingKind::Modal, "{st:?}");
        assert!(st.condition < 1e6, "{st:?}");
        assert_eq!(modal.len(), dense.len());
        let scale = dense
            .iter()
            .flat_map(|x| x.rows(0, 2 * n).iter().map(|v| v.abs()).collect::<Vec<_>>())
            .fold(0.0, f64::max);
        let worst = modal
            .iter()
            .zip(&dense)
            .flat_map(|(y, x)| (0..2 * n).map(move |i| (y[i] - x[i]).abs()))
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-10 * scale,
            "n = {n}: modal vs dense {worst:.3e} of max {scale:.3e}"
        );
        // Before the gust: the free response, against nalgebra's expm.
        let p = flexfly::simulate::prepare(&sc).unwrap();
        for k in [1usize, 250, 1000] {
            let exact = (&p.sys.a * (k as f64 * 1e-3)).exp() * &x0;
            for i in 0..2 * n {
                assert!(
                    (modal[k][i] - exact[i]).abs() <= 1e-10 * scale,
                    "n = {n}, k = {k}, state {i}: {} vs {}",
                    modal[k][i],
                    exact[i]
                );
            }
        }
    }
}

/// A free-free model: plunge h is a rigid DOF with no stiffness and no aerodynamics, so A has a
/// defective double zero (h'' = 0: a Jordan block; its eigenvectors are parallel). The block
/// form keeps it as one 2x2 block beside the pitch pair; h(t) = h0 + h0' t exactly. Three
/// uncoupled oscillators take it past the 8 states that `exact` steps dense.
#[test]
fn val_jordan_block_is_kept_as_one_block() {
    let dir = tempfile::tempdir().unwrap();
    let diag = |v: [f64; 5]| {
        let rows: Vec<String> = (0..5)
            .map(|i| {
                let r: Vec<String> = (0..5)
                    .map(|j| format!("{:?}", if i == j { v[i] } else { 0.0 }))
                    .collect();
                format!("[{}]", r.join(", "))
            })
            .collect();
        format!("[{}]", rows.join(", "))
    };
    let model = format!(
        "name = \"free plunge\"\nunits = \"si\"\nreference_length = 1.0\ndofs = [\"h\", \"theta\", \"q1\", \"q2\", \"q3\"]\nrigid = [\"h\"]\n[structure]\nmass = {}\ndamping = {}\nstiffness = {}\n",
        diag([2.0, 1.0, 1.0, 1.0, 1.0]),
        diag([0.0, 0.2, 0.1, 0.1, 0.1]),
        diag([0.0, 100.0, 400.0, 900.0, 1600.0])
    );
    let model = model.as_str();
    let sc = scenario(
        dir.path(),
        model,
        "h = 0.3\nh_rate = -0.2\ntheta = 0.05",
        "",
    );
    let (modal, dense, report, _) = modal_and_dense(&sc);
    let st = report.stepping.as_ref().expect("stepping reported");
    assert_eq!(st.kind, SteppingKind::Modal, "{st:?}");
    assert_eq!(st.largest_block, 2, "{st:?}");
    assert!(st.condition < 1e3, "{st:?}");
    for (k, (y, x)) in modal.iter().zip(&dense).enumerate() {
        let t = k as f64 * 1e-3;
        assert!(
            (y[0] - (0.3 - 0.2 * t)).abs() < 1e-12,
            "h at t = {t}: {}",
            y[0]
        );
        for i in 0..10 {
            assert!(
                (y[i] - x[i]).abs() < 1e-12,
                "state {i} at t = {t}: {} vs {}",
                y[i],
                x[i]
            );
        }
    }
    let text = flexfly::report::sim_text(&report);
    assert!(text.contains("stepping: modal (cond(T) ="), "{text}");
}

/// 24 identical uncoupled oscillators: one cluster of 48 equal roots, past the block limit,
/// so the run steps dense and says why (text and JSON), with the same response.
#[test]
fn val_fallback_to_dense_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let n = 24;
    let diag = |v: f64| {
        format!(
            "[{}]",
            (0..n)
                .map(|i| format!(
                    "[{}]",
                    (0..n)
                        .map(|j| if i == j {
                            format!("{v:?}")
                        } else {
                            "0.0".into()
                        })
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let dofs: Vec<String> = (0..n).map(|i| format!("\"q{i}\"")).collect();
    let model = format!(
        "name = \"repeated\"\nunits = \"si\"\nreference_length = 1.0\ndofs = [{}]\n[structure]\nmass = {}\ndamping = {}\nstiffness = {}\n[aero]\nA0 = {}\nA1 = {}\n",
        dofs.join(", "),
        diag(1.0),
        diag(0.3),
        diag(400.0),
        diag(0.0),
        diag(0.0)
    );
    let init: Vec<String> = (0..n)
        .map(|i| format!("q{i} = {:?}", 0.001 * i as f64))
        .collect();
    let sc = scenario(dir.path(), &model, &init.join("\n"), "");
    let (modal, dense, report, _) = modal_and_dense(&sc);
    let st = report.stepping.as_ref().expect("stepping reported");
    assert_eq!(st.kind, SteppingKind::Dense, "{st:?}");
    assert!(
        st.note.as_deref().unwrap_or("").contains("block limit"),
        "{st:?}"
    );
    let text = flexfly::report::sim_text(&report);
    assert!(
        text.contains("stepping: dense (a cluster of 48 near-equal roots"),
        "{text}"
    );
    let json = flexfly::report::sim_json(&report);
    assert_eq!(json["stepping"]["kind"], "dense", "{json}");
    for (y, x) in modal.iter().zip(&dense) {
        for i in 0..2 * n {
            assert_eq!(y[i], x[i] + 0.0);
        }
    }
}

/// Up to 8 states `exact` steps the dense e^{A dt} fixed-size (the paper aircraft has 6): the
/// run says so and equals the dynamic dense stepping.
#[test]
fn val_small_system_steps_dense_fixed_size() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/case1_x045.toml");
    let sc = flexfly::scenario::load(
        &path,
        &[
            "simulation.method=exact".into(),
            "simulation.duration=1.0".into(),
        ],
    )
    .unwrap();
    let (fixed, dense, report, _) = modal_and_dense(&sc);
    let st = report.stepping.as_ref().expect("stepping reported");
    assert_eq!(st.kind, SteppingKind::Dense, "{st:?}");
    assert!(
        st.note.as_deref().unwrap_or("").contains("6 states"),
        "{st:?}"
    );
    assert_eq!(fixed.len(), dense.len());
    // The channels plunge, pitch and tip deflection against the dense states w/l, h/l, theta.
    let l = sc.aircraft.semi_span_len;
    for (y, x) in fixed.iter().zip(&dense) {
        let want = [l * x[0], x[2].to_degrees(), l * x[1]];
        for (i, w) in want.iter().enumerate() {
            assert!(
                (y[i] - w).abs() <= 1e-12 * (1e-3 + w.abs()),
                "{} vs {w}",
                y[i]
            );
        }
    }
}
