//! Model files against independent results: the exported paper aircraft against the paper
//! model's own (specialised) analysis and simulation, the typical section against a Routh-Hurwitz
//! calculation and the analytic divergence speed, random n = 20 and 50 models against the
//! matrix exponential.

use std::path::{Path, PathBuf};
use std::process::Command;

use flexfly::analysis::general;
use flexfly::model::matrices::{self, MatrixModel};
use flexfly::model::{Aeroelastic, Model};
use flexfly::stability::{self, SearchOptions};
use nalgebra::{DMatrix, DVector};

type C64 = nalgebra::Complex<f64>;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_flexfly")
}

fn exported(scenario: &str) -> (flexfly::scenario::Scenario, Model, MatrixModel) {
    let sc = flexfly::scenario::load(&root().join(scenario), &[]).unwrap();
    let model = sc.paper_model();
    let mm = flexfly::model::paper::to_matrix_model(&model, sc.units, &sc.name);
    // Through the file format: written, read back, bit-identical numbers.
    let text = matrices::to_toml(&mm, None).unwrap();
    let back = MatrixModel::from_str(&text, Path::new("exported.toml")).unwrap();
    assert_eq!(back.mass, mm.mass);
    assert_eq!(back.a0, mm.a0);
    assert_eq!(back.a1, mm.a1);
    assert_eq!(back.a2, mm.a2);
    assert_eq!(back.g0, mm.g0);
    assert_eq!(back.outputs, mm.outputs);
    (sc, model, back)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

#[test]
fn val_export_roundtrip_eigenvalues_flutter_divergence() {
    for scenario in [
        "scenarios/case1_x045.toml",
        "scenarios/case1_x033.toml",
        "scenarios/case2_x030_d-1.5.toml",
        "scenarios/case2_x035.toml",
        "scenarios/case2_x025.toml",
    ] {
        let (sc, model, mm) = exported(scenario);
        let rho = sc.flight.density;
        for r in [0.3, 0.86, 1.2, 2.0] {
            let paper = flexfly::eigen::labelled_roots(&model, r).unwrap();
            let (_, sys) = general::system_at(&mm, rho, r * model.v_dc).unwrap();
            let ev = general::eigenvalues(&sys).unwrap();
            let scale = ev.iter().map(|e| e.norm()).fold(0.0, f64::max);
            for p in paper.iter().filter(|p| p.lambda.norm() > 1e-6 * scale) {
                let d = ev
                    .iter()
                    .map(|e| (e - p.lambda).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    d <= 1e-9 * scale,
                    "{scenario} at {r} V_DC: paper root {} has no match within 1e-9 (nearest {d:e})",
                    p.lambda
                );
            }
            assert_eq!(
                ev.iter()
                    .filter(|e| e.norm() <= general::ZERO_TOL * scale)
                    .count(),
                2,
                "{scenario}: the two neutral roots"
            );
        }
        // The paper's closed form: Hurwitz on the quartic of the 3-DOF model.
        let st = stability::quartic_crossings(&model, &SearchOptions::default()).unwrap();
        let g = general::stability(&mm, rho, 0.02 * model.v_dc, 3.0 * model.v_dc, 600).unwrap();
        assert_eq!(
            g.flutter.len(),
            st.flutter.len(),
            "{scenario}: flutter crossings {:?} vs {:?}",
            g.flutter,
            st.flutter
        );
        for (a, &(r, omega, onset)) in g.flutter.iter().zip(&st.flutter) {
            let b = r * model.v_dc;
            assert!(
                rel(a.speed, b) < 1e-9,
                "{scenario}: flutter {} vs {b}",
                a.speed
            );
            assert!(
                rel(a.frequency, omega) < 1e-7,
                "{scenario}: frequency {} vs {omega}",
                a.frequency
            );
            assert_eq!(a.onset, onset);
        }
        assert_eq!(
            g.divergence.len(),
            st.divergence.len(),
            "{scenario}: divergence {:?} vs {:?}",
            g.divergence,
            st.divergence
        );
        for (a, &(r, onset)) in g.divergence.iter().zip(&st.divergence) {
            let b = r * model.v_dc;
            assert!(
                rel(a.speed, b) < 1e-9,
                "{scenario}: divergence {} vs {b}",
                a.speed
            );
            assert_eq!(a.onset, onset);
        }
        assert_eq!(g.critical, st.critical(0.02), "{scenario}");
    }
}

/// A statically unstable aircraft (negative static margin: a real root in the right half-plane
/// from the lowest speed) whose unstable root comes back through zero restabilizes there; the
/// one analysis calls that crossing what the quartic's a0 says, not an onset. Before the fix it
/// called every real-root crossing away from the low-speed sign an onset.
#[test]
fn regress_statically_unstable_aircraft_restabilizes_through_zero() {
    for x in [0.22, 0.30] {
        let model = Model::new(
            &flexfly::model::paper::Aircraft {
                wing_position: x,
                ..Default::default()
            },
            0.0023769,
        );
        assert!(model.static_margin() < 0.0, "x = {x}: statically unstable");
        let oracle = stability::quartic_crossings(&model, &SearchOptions::default()).unwrap();
        assert!(oracle.unstable_at_low);
        let mm = flexfly::model::paper::to_matrix_model(&model, flexfly::units::Units::Us, "x");
        let v = model.v_dc;
        let g = general::stability(&mm, 0.0023769, 0.02 * v, 3.0 * v, 600).unwrap();
        assert!(
            !g.divergence.is_empty(),
            "x = {x}: a real root through zero"
        );
        assert_eq!(g.divergence.len(), oracle.divergence.len(), "x = {x}");
        for (a, &(r, onset)) in g.divergence.iter().zip(&oracle.divergence) {
            assert!(
                rel(a.speed, r * v) < 1e-9,
                "x = {x}: {} vs {}",
                a.speed,
                r * v
            );
            assert_eq!(a.onset, onset, "x = {x}: crossing at {r} V_DC");
        }
    }
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// `src` with `[model]` (file m.toml) for `[aircraft]` and `[initial]` in model coordinates.
fn model_file_scenario(src: &Path, sets: &[&str]) -> String {
    // The same scenario with [model] in place of [aircraft].
    let text = std::fs::read_to_string(src).unwrap();
    let start = text.find("[aircraft]").unwrap();
    let end = text[start..].find("\n[").map(|i| start + i + 1).unwrap();
    let mut file_sc = format!(
        "{}[model]\nfile = \"m.toml\"\n\n{}",
        &text[..start],
        &text[end..]
    );
    // [initial] in the model's coordinates (w/l, h/l, theta and their rates).
    if let Some(i0) = file_sc.find("[initial]") {
        let i1 = file_sc[i0 + 1..]
            .find("\n[")
            .map_or(file_sc.len(), |i| i0 + 2 + i);
        file_sc.replace_range(i0..i1, "");
    }
    let sets_ref: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let paper = flexfly::scenario::load(src, &sets_ref).unwrap();
    let x0 = flexfly::statespace::initial_state(&paper.initial, paper.aircraft.semi_span_len);
    let names = ["w_l", "h_l", "theta", "w_l_rate", "h_l_rate", "theta_rate"];
    file_sc.push_str("\n[initial]\n");
    for (k, v) in names.iter().zip(x0.iter()) {
        file_sc.push_str(&format!("{k} = {v:?}\n"));
    }
    file_sc
}

/// `simulate s -q --csv csv` with `sets`, which must succeed.
fn simulate_csv(s: &Path, csv: &Path, sets: &[&str]) {
    let mut c = Command::new(exe());
    c.args([
        "simulate",
        s.to_str().unwrap(),
        "-q",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    for x in sets {
        c.args(["--set", x]);
    }
    let o = c.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// The 14 columns common to CSVs `pa` (paper) and `fa` (model file) agree to 1e-9 of the peak.
fn assert_common_columns_match(scenario: &str, pa: &Path, fa: &Path) {
    let (hp, rp) = read_csv(pa);
    let (hf, rf) = read_csv(fa);
    assert_eq!(rp.len(), rf.len(), "{scenario}: sample count");
    let mut compared = 0;
    for (ip, name) in hp.iter().enumerate() {
        let Some(jf) = hf.iter().position(|h| h == name) else {
            continue;
        };
        compared += 1;
        let peak = rp
            .iter()
            .map(|r| r[ip].abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        for (a, b) in rp.iter().zip(&rf) {
            assert!(
                (a[ip] - b[jf]).abs() <= 1e-9 * peak,
                "{scenario}: {name} at t = {}: {} vs {}",
                a[0],
                a[ip],
                b[jf]
            );
        }
    }
    assert_eq!(
        compared, 14,
        "{scenario}: t_s, the 12 outputs and the gust are common"
    );
}

/// The exported paper aircraft flies the same gust encounter (and free responses) as the
/// paper model: every common CSV column within 1e-9 of its peak.
#[test]
fn val_export_roundtrip_simulate_csv() {
    let dir = tempfile::tempdir().unwrap();
    for (scenario, sets) in [
        ("scenarios/gust_1cos.toml", vec![]),
        (
            "scenarios/flight_088_flutter.toml",
            vec!["simulation.duration=3"],
        ),
        (
            "scenarios/case2_x030_d-1.5.toml",
            vec!["simulation.duration=2", "initial.pitch_deg=0.5"],
        ),
    ] {
        let src = root().join(scenario);
        let model_path = dir.path().join("m.toml");
        let mut cmd = Command::new(exe());
        cmd.args([
            "export-model",
            src.to_str().unwrap(),
            "--out",
            model_path.to_str().unwrap(),
        ]);
        for s in &sets {
            cmd.args(["--set", s]);
        }
        assert!(cmd.output().unwrap().status.success());
        let file_sc = model_file_scenario(&src, &sets);
        let sc_path = dir.path().join("s.toml");
        std::fs::write(&sc_path, &file_sc).unwrap();
        let (pa, fa) = (dir.path().join("p.csv"), dir.path().join("f.csv"));
        simulate_csv(&src, &pa, &sets);
        let file_sets: Vec<&str> = sets
            .iter()
            .copied()
            .filter(|s| s.starts_with("simulation."))
            .collect();
        simulate_csv(&sc_path, &fa, &file_sets);
        assert_common_columns_match(scenario, &pa, &fa);
    }
}

/// `export-model --npz` gives the same model as inline matrices.
#[test]
fn val_export_npz_equals_inline() {
    let dir = tempfile::tempdir().unwrap();
    let src = root().join("scenarios/case1_x045.toml");
    let inline = dir.path().join("inline.toml");
    let npz_toml = dir.path().join("npz.toml");
    let npz = dir.path().join("paper.npz");
    let run = |args: &[&str]| {
        let o = Command::new(exe()).args(args).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&[
        "export-model",
        src.to_str().unwrap(),
        "--out",
        inline.to_str().unwrap(),
    ]);
    run(&[
        "export-model",
        src.to_str().unwrap(),
        "--out",
        npz_toml.to_str().unwrap(),
        "--npz",
        npz.to_str().unwrap(),
    ]);
    assert!(
        std::fs::read_to_string(&npz_toml)
            .unwrap()
            .contains("\"paper.npz:A0\"")
    );
    let a = MatrixModel::load(&inline).unwrap();
    let b = MatrixModel::load(&npz_toml).unwrap();
    assert_eq!(
        (a.mass, a.stiffness, a.a0, a.a1, a.a2, a.g0),
        (b.mass, b.stiffness, b.a0, b.a1, b.a2, b.g0)
    );
}

/// Quartic coefficients (ascending) of det(M s^2 + C s + K) for 2 x 2 matrices.
fn quartic2(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> [f64; 5] {
    let e = |i: usize, j: usize| [k[(i, j)], c[(i, j)], m[(i, j)]];
    let mul = |a: [f64; 3], b: [f64; 3]| {
        let mut r = [0.0; 5];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                r[i + j] += x * y;
            }
        }
        r
    };
    let (p, q) = (mul(e(0, 0), e(1, 1)), mul(e(0, 1), e(1, 0)));
    [
        p[0] - q[0],
        p[1] - q[1],
        p[2] - q[2],
        p[3] - q[3],
        p[4] - q[4],
    ]
}

/// The typical section's flutter speed from the Routh-Hurwitz criterion on its own quartic,
/// built here from the model file's matrices and the Roger-form scaling, and its divergence
/// speed in closed form: q_D = k_theta / (4 pi b^2 (1/2 + a)), i.e. U_D = sqrt(8) b omega_theta.
/// The typical section's flutter speed at density `rho` from the Routh-Hurwitz criterion on its
/// own quartic, built here from the model file's matrices and the Roger-form scaling.
fn routh_hurwitz_flutter(mm: &MatrixModel, rho: f64) -> f64 {
    let b = mm.reference_length;
    let h3 = |u: f64| {
        let q = 0.5 * rho * u * u;
        let c = &mm.damping - &mm.a1 * (0.5 * rho * u * b);
        let k = &mm.stiffness - &mm.a0 * q;
        let a = quartic2(&mm.mass, &c, &k);
        a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[4] * a[1] * a[1]
    };
    // Bracket and bisect the Hurwitz determinant's first sign change.
    let (mut lo, mut hi) = (1.0, 1.0);
    while h3(hi) > 0.0 {
        lo = hi;
        hi += 0.5;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if h3(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// The typical section's flutter speed against Routh-Hurwitz, and its divergence speed in closed
/// form: q_D = k_theta / (4 pi b^2 (1/2 + a)), i.e. U_D = sqrt(8) b omega_theta at rho = 1.225.
#[test]
fn val_typical_section_flutter_and_divergence() {
    let mm = MatrixModel::load(&root().join("scenarios/models/typical_section.toml")).unwrap();
    let (rho, b) = (1.225, mm.reference_length);
    let u_f = routh_hurwitz_flutter(&mm, rho);
    let st = general::stability(&mm, rho, 0.5, 75.0, 300).unwrap();
    let f = st.flutter.iter().find(|f| f.onset).expect("flutter");
    assert!(
        rel(f.speed, u_f) < 1e-9,
        "flutter {} vs Routh-Hurwitz {}",
        f.speed,
        u_f
    );
    assert_eq!(f.mode, "pitch");
    let u_d = 8f64.sqrt() * b * 50.0;
    let d = st.divergence.iter().find(|d| d.onset).expect("divergence");
    assert!(
        rel(d.speed, u_d) < 1e-9,
        "divergence {} vs {}",
        d.speed,
        u_d
    );
    assert_eq!(st.critical, stability::Critical::Flutter);
}

/// `sweep --param flight.density` on a model file: at every density the flutter speed is the
/// Routh-Hurwitz one and the divergence speed is U_D sqrt(1.225 / rho) (q_D is fixed).
#[test]
fn val_density_sweep_of_typical_section() {
    let mm = MatrixModel::load(&root().join("scenarios/models/typical_section.toml")).unwrap();
    let template =
        flexfly::scenario::Template::load(&root().join("scenarios/typical_section.toml"), &[])
            .unwrap();
    let spec = flexfly::sweep::SweepSpec {
        axis: flexfly::sweep::Axis {
            key: "flight.density".into(),
            from: 0.9,
            to: 1.5,
            steps: 4,
        },
        axis2: None,
        search: SearchOptions {
            from_ratio: 0.02,
            to_ratio: 3.5,
            steps: 400,
            ..SearchOptions::default()
        },
    };
    let r = flexfly::sweep::run(
        &template,
        &spec,
        flexfly::shard::Shard::WHOLE,
        &|| {},
        &flexfly::cancel::Cancel::new(),
    )
    .unwrap();
    assert_eq!(r.points.len(), 4);
    let u_d0 = 8f64.sqrt() * mm.reference_length * 50.0;
    for p in &r.points {
        let st = p.result.as_ref().unwrap();
        let f = st.flutter.iter().find(|f| f.onset).unwrap();
        assert!(
            rel(f.speed, routh_hurwitz_flutter(&mm, p.value)) < 1e-9,
            "rho {}: flutter {}",
            p.value,
            f.speed
        );
        let d = st.divergence.iter().find(|d| d.onset).unwrap();
        assert!(
            rel(d.speed, u_d0 * (1.225 / p.value).sqrt()) < 1e-9,
            "rho {}: divergence {}",
            p.value,
            d.speed
        );
    }
}

/// `validate` on the model with lag states: ERA on the simulated free response finds the two
/// oscillatory pairs and the two observable lag roots to 1e-8; the other two lag roots, the
/// lag states of plunge (no lag term acts on plunge: the first column of each L_j is zero), are
/// exactly -gamma_j V / b and reported as unobservable, not checked.
#[test]
fn val_validate_lag_model_by_era() {
    let sc = flexfly::scenario::load(&root().join("scenarios/lag_section.toml"), &[]).unwrap();
    let v = flexfly::ident::validate::validate(
        &sc,
        &flexfly::ident::validate::ValidateOptions::default(),
    )
    .unwrap();
    assert!(v.pass, "{v:?}");
    assert_eq!(v.modes.len(), 6, "{:?}", v.modes);
    assert_eq!(v.modes.iter().filter(|m| m.label == "lag").count(), 2);
    for m in &v.modes {
        assert!(
            m.rel_error < 1e-8,
            "{} {:?}: {:e}",
            m.label,
            m.eigen,
            m.rel_error
        );
    }
    let mut hidden: Vec<f64> = v.unobservable.iter().map(|u| u.eigen.re).collect();
    hidden.sort_by(f64::total_cmp);
    let (speed, b) = (25.0, 0.5);
    assert_eq!(hidden.len(), 2);
    assert!(
        rel(hidden[0], -0.3 * speed / b) < 1e-9 && rel(hidden[1], -0.0455 * speed / b) < 1e-9,
        "{hidden:?}"
    );
}

/// `validate` on the exported paper aircraft confirms the same roots as on the paper model.
#[test]
fn val_validate_exported_paper_aircraft() {
    let (sc, model, mm) = exported("scenarios/case1_x045.toml");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("paper.toml"),
        matrices::to_toml(&mm, None).unwrap(),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("sc.toml"),
        format!(
            "[model]\nfile = \"paper.toml\"\n[flight]\nspeed_ratio = 0.8\ndensity = {:?}\n",
            sc.flight.density
        ),
    )
    .unwrap();
    let file_sc = flexfly::scenario::load(&dir.path().join("sc.toml"), &[]).unwrap();
    let opts = flexfly::ident::validate::ValidateOptions::default();
    let v = flexfly::ident::validate::validate(&file_sc, &opts).unwrap();
    assert!(v.pass, "{v:?}");
    let paper = flexfly::eigen::labelled_roots(&model, 0.8).unwrap();
    let osc: Vec<_> = paper.iter().filter(|r| r.lambda.im != 0.0).collect();
    assert_eq!(v.modes.len(), osc.len());
    for r in osc {
        let m = v
            .modes
            .iter()
            .min_by(|a, b| {
                (C64::new(a.eigen.re, a.eigen.im) - r.lambda)
                    .norm()
                    .total_cmp(&(C64::new(b.eigen.re, b.eigen.im) - r.lambda).norm())
            })
            .unwrap();
        let id = C64::new(m.identified.re, m.identified.im);
        assert!(
            (id - r.lambda).norm() / r.lambda.norm() < 1e-8,
            "paper root {} identified as {id}",
            r.lambda
        );
    }
}

#[path = "support/random_model.rs"]
mod support;

/// The random model of the matrix-exponential check: omega_i = 5 + 3 i rad/s.
fn random_model(n: usize, seed: u64) -> String {
    let omegas: Vec<f64> = (0..n).map(|i| 5.0 + 3.0 * i as f64).collect();
    support::random_model(&omegas, seed)
}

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

/// n = 20 and 50: the integrated free response equals expm(A t) x0 to 1e-8.
#[test]
fn val_random_models_against_matrix_exponential() {
    let dir = tempfile::tempdir().unwrap();
    for (n, seed) in [(20usize, 1u64), (50, 2)] {
        std::fs::write(dir.path().join("m.toml"), random_model(n, seed)).unwrap();
        let init: Vec<String> = (0..n)
            .map(|i| format!("q{i} = {:?}", 0.01 * ((i * 7 % 5) as f64 - 2.0)))
            .collect();
        let sc_text = format!(
            "[model]\nfile = \"m.toml\"\n[flight]\nspeed = 10.0\ndensity = 1.0\n[initial]\n{}\n[simulation]\nduration = 2.0\nrtol = 1e-10\natol = 1e-13\n",
            init.join("\n")
        );
        let sc_path = dir.path().join("s.toml");
        std::fs::write(&sc_path, sc_text).unwrap();
        let sc = flexfly::scenario::load(&sc_path, &[]).unwrap();
        let p = flexfly::simulate::prepare(&sc).unwrap();
        let mut obs = Collect(Vec::new());
        flexfly::simulate::run_prepared(&sc, &p, &mut [&mut obs], &mut |_| {}).unwrap();
        let x0 = p.x0.clone();
        let scale = x0.amax();
        for t in [0.25, 1.0, 2.0] {
            let k = (t * 1000.0) as usize;
            let (tk, row) = &obs.0[k];
            assert!((tk - t).abs() < 1e-12);
            let exact: DVector<f64> = (&p.sys.a * *tk).exp() * &x0;
            for i in 0..2 * n {
                assert!(
                    (row[i] - exact[i]).abs() <= 1e-8 * scale,
                    "n = {n}, t = {t}: state {i}: {} vs {}",
                    row[i],
                    exact[i]
                );
            }
        }
        // And its eigenvalues all decay (the model is stable), as the stability analysis says.
        let (_, sys) = general::system_at(p.model.as_ref() as &dyn Aeroelastic, 1.0, 10.0).unwrap();
        assert!(
            general::eigenvalues(&sys)
                .unwrap()
                .iter()
                .all(|e| e.re < 0.0)
        );
    }
}
