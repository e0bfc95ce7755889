//! Wing-root loads of the paper aircraft: the strip loads of force summation against the
//! model's own equations (MODEL.md's M, B, K), their closed-form integrals against quadrature,
//! the mode-displacement constants against the static beam they assume, and the unsteady
//! force-summation output against C(p) applied to its circulatory strip load.

use flexfly::aero::{C64, JONES_WAGNER, KUSSNER};
use flexfly::model::paper::{self, MOMENT_WEIGHT, SHEAR_WEIGHT, WingStrip, mode_shape};
use flexfly::model::{Aeroelastic, FlightPoint, Model};
use nalgebra::{DMatrix, DVector, Vector3};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

fn case1() -> (flexfly::scenario::Scenario, Model) {
    let sc = flexfly::scenario::load(&root().join("scenarios/case1_x045.toml"), &[]).unwrap();
    let model = Model::new(&sc.aircraft, sc.flight.density);
    (sc, model)
}

/// 24-point Gauss-Legendre on [0, 1] (exact for polynomials of degree 47), by Newton on P_24.
fn gauss(n: usize) -> Vec<(f64, f64)> {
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
            ((1.0 + x) / 2.0, 1.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// int_0^1 weight(eta) * (the strip's coefficient picked by `f`) d eta, by quadrature.
fn integrate(
    model: &Model,
    v: f64,
    weight: impl Fn(f64) -> f64,
    f: impl Fn(&WingStrip) -> f64,
) -> f64 {
    gauss(24)
        .iter()
        .map(|&(eta, w)| {
            w * weight(eta) * f(&WingStrip::at(&model.aircraft, &model.derived, v, eta))
        })
        .sum()
}

fn dot(r: &[f64; 3], x: &Vector3<f64>) -> f64 {
    r[0] * x[0] + r[1] * x[1] + r[2] * x[2]
}

/// The strip loads are what the bending equation integrates: int gamma p d eta equals the
/// generalized force of MODEL.md's bending row, -(M xi'' + B xi' + K xi - F w_g)_2 + k_s h,
/// for any state (not only one that satisfies the equations), at two speeds; and the
/// circulatory, non-circulatory and angle-of-attack parts integrate to the bending rows of
/// the unsteady split (B_c, B_nc, K_c) that C(k) acts on.
#[test]
fn val_strip_loads_reproduce_the_bending_equation_and_its_circulatory_split() {
    let (_, model) = case1();
    for ratio in [0.5, 0.86] {
        let v = ratio * model.v_dc;
        let mbk = model.at_speed(v);
        let split = paper::AeroSplit::new(&model.aircraft, &model.derived, v);
        for (xi, xid, xidd, w_g) in [
            (
                Vector3::new(0.3, -0.02, 0.01),
                Vector3::new(-1.5, 0.7, 0.2),
                Vector3::new(4.0, -30.0, 2.5),
                7.0,
            ),
            (
                Vector3::new(-1.0, 0.05, -0.03),
                Vector3::new(0.2, -2.0, 0.9),
                Vector3::new(-3.0, 11.0, -6.0),
                -2.0,
            ),
        ] {
            let strip_total = |s: &WingStrip| {
                let acc: [f64; 3] = std::array::from_fn(|j| s.inertia[j] + s.apparent_mass[j]);
                let rate: [f64; 3] =
                    std::array::from_fn(|j| s.circulatory_rate[j] + s.noncirculatory_rate[j]);
                dot(&acc, &xidd) + dot(&rate, &xid) + dot(&s.circulatory, &xi) + s.gust * w_g
            };
            let by_strips = integrate(&model, v, mode_shape, strip_total);
            let residual = (mbk.m * xidd + mbk.b * xid + mbk.k * xi - mbk.f_gust * w_g)[1];
            let by_matrices = -residual + model.derived.k_s * xi[1];
            assert!(
                rel(by_strips, by_matrices) < 1e-12,
                "V/V_DC = {ratio}: {by_strips} vs {by_matrices}"
            );
        }
        for j in 0..3 {
            let pick =
                |f: fn(&WingStrip) -> [f64; 3]| integrate(&model, v, mode_shape, move |s| f(s)[j]);
            let scale = split.b_c.amax().max(split.k_c.amax());
            assert!(
                (pick(|s| s.circulatory_rate) + split.b_c[(1, j)]).abs() < 1e-13 * scale,
                "B_c[1,{j}]"
            );
            assert!(
                (pick(|s| s.noncirculatory_rate) + split.b_nc[(1, j)]).abs() < 1e-13 * scale,
                "B_nc[1,{j}]"
            );
            assert!(
                (pick(|s| s.circulatory) + split.k_c[(1, j)]).abs() < 1e-13 * scale,
                "K_c[1,{j}]"
            );
        }
    }
}

/// The closed-form root loads (weights 1 and eta) equal quadrature of the strip loads.
#[test]
fn val_closed_form_root_loads_equal_quadrature_of_the_strip_loads() {
    let (_, model) = case1();
    let v = 0.8 * model.v_dc;
    for (weight, moments) in [
        (
            Box::new(|_: f64| 1.0) as Box<dyn Fn(f64) -> f64>,
            SHEAR_WEIGHT,
        ),
        (Box::new(|e: f64| e), MOMENT_WEIGHT),
    ] {
        let closed = WingStrip::integrated(&model.aircraft, &model.derived, v, moments);
        let fields: [fn(&WingStrip) -> [f64; 3]; 5] = [
            |s| s.inertia,
            |s| s.apparent_mass,
            |s| s.circulatory_rate,
            |s| s.noncirculatory_rate,
            |s| s.circulatory,
        ];
        for (k, f) in fields.iter().enumerate() {
            for j in 0..3 {
                let quad = integrate(&model, v, &weight, |s| f(s)[j]);
                assert!(
                    (quad - f(&closed)[j]).abs() <= 1e-13 * quad.abs().max(1.0),
                    "field {k}[{j}]: {quad} vs {}",
                    f(&closed)[j]
                );
            }
        }
        assert!(rel(integrate(&model, v, &weight, |s| s.gust), closed.gust) < 1e-13);
    }
}

/// gamma is the static deflection of a uniform cantilever under a uniform load, so for that
/// load the mode-displacement root loads are exact: with the generalized coordinate the
/// bending equation gives (k_s h = int gamma p = (2/5) p0), M_root = EI h''(0) and
/// V_root = -EI h'''(0) must equal the force sums l^2 int eta p and l int p (per wing half).
/// (This test found the mode-displacement shear twice too large: (52/81) for (26/81).)
#[test]
fn val_mode_displacement_root_loads_are_exact_for_the_uniform_load_the_shape_solves() {
    let (sc, model) = case1();
    let mm = paper::to_matrix_model(&model, sc.units, "case1");
    let row = |name: &str| {
        mm.outputs
            .iter()
            .find(|o| o.name == name)
            .unwrap()
            .displacement[1]
    };
    let p0 = 3.7; // uniform downward load, both halves, per unit eta in M_T l
    let h = 2.0 / 5.0 * p0 / model.derived.k_s;
    let (m_t, l) = (model.derived.total_mass, model.aircraft.semi_span_len);
    let half = 0.5;
    assert!(
        rel(
            row("root_bending_moment") * h,
            half * m_t * l * l * p0 / 2.0
        ) < 1e-13
    );
    assert!(rel(row("root_shear") * h, half * m_t * l * p0) < 1e-13);
}

/// The unsteady force-summation output in the frequency domain: from the 12-state model's
/// response xi(s) to a gust, the root moment must be the strip loads with Jones's C(p) on the
/// circulatory part and Kussner's on the gust, p = s b_r / V (b_r the normal-flow semichord):
/// y = s^2 (inertia + apparent mass) xi + s (nc + C circ_rate) xi + C circ xi + K(p) gust.
/// That checks the output's lag rows and gust-lag terms against an independent formula.
#[test]
fn val_unsteady_force_summation_is_c_of_p_on_the_circulatory_strip_load() {
    let sc =
        flexfly::scenario::load(&root().join("scenarios/case1_x045_unsteady.toml"), &[]).unwrap();
    let model = Model::new(&sc.aircraft, sc.flight.density);
    let theory = flexfly::aero::Theory::Unsteady {
        wagner: JONES_WAGNER.to_vec(),
        kussner: KUSSNER.to_vec(),
    };
    let mm = paper::to_matrix_model_with(&model, sc.units, "u", &theory);
    // Through the model file: the output lag rows come back bit for bit.
    let text = flexfly::model::matrices::to_toml(&mm, None).unwrap();
    let back =
        flexfly::model::matrices::MatrixModel::from_str(&text, std::path::Path::new("u.toml"))
            .unwrap();
    assert_eq!(back.outputs, mm.outputs);
    let mm = back;
    let v = 0.8 * model.v_dc;
    let flight = FlightPoint {
        speed: v,
        density: sc.flight.density,
    };
    let sys = flexfly::model::assembly::LinearSystem::assemble(&mm.second_order(&flight)).unwrap();
    let rows = mm.output_rows(&flight);
    let b_r = mm.reference_length;
    let (m_t, l) = (model.derived.total_mass, model.aircraft.semi_span_len);
    for (name, weight, scale) in [
        ("root_bending_moment_fs", MOMENT_WEIGHT, m_t * l * l / 2.0),
        ("root_shear_fs", SHEAR_WEIGHT, m_t * l / 2.0),
    ] {
        let k = mm.outputs.iter().position(|o| o.name == name).unwrap();
        let (c, d) = sys.output_row(&rows[k]);
        let w = WingStrip::integrated(&model.aircraft, &model.derived, v, weight);
        for omega in [0.5, 23.0, 80.0] {
            let s = C64::new(0.0, omega);
            let ns = sys.states();
            let a = DMatrix::from_fn(
                ns,
                ns,
                |i, j| if i == j { s } else { C64::new(0.0, 0.0) } - C64::new(sys.a[(i, j)], 0.0),
            );
            let g = DVector::from_fn(ns, |i, _| C64::new(sys.g[i], 0.0));
            let x = a.lu().solve(&g).unwrap();
            let by_rows = (0..ns).map(|i| x[i] * c[i]).sum::<C64>() + d;
            let p = s * b_r / v;
            let cp = C64::new(1.0, 0.0)
                - JONES_WAGNER
                    .iter()
                    .map(|&(aj, bj)| p * aj / (p + bj))
                    .sum::<C64>();
            let kp = KUSSNER
                .iter()
                .map(|&(aj, bj)| C64::new(aj * bj, 0.0) / (p + bj))
                .sum::<C64>();
            let xi = |row: &[f64; 3]| (0..3).map(|j| x[j] * row[j]).sum::<C64>();
            let acc: [f64; 3] = std::array::from_fn(|j| w.inertia[j] + w.apparent_mass[j]);
            let direct = (s * s * xi(&acc)
                + s * (xi(&w.noncirculatory_rate) + cp * xi(&w.circulatory_rate))
                + cp * xi(&w.circulatory)
                + kp * w.gust)
                * scale;
            assert!(
                (by_rows - direct).norm() < 1e-9 * direct.norm(),
                "{name} at {omega} rad/s: {by_rows} vs {direct}"
            );
        }
    }
}

/// Force summation and mode displacement side by side on the tuned gust: the same bending
/// moment within 10% (one assumed mode: the strip loads are not the ones gamma solves), the
/// same worst gradient within 5%, and both shears within a factor 1.5 of each other.
#[test]
fn val_force_summation_and_mode_displacement_agree_on_the_tuned_gust() {
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    let grid: Vec<f64> = (0..33).map(|i| 30.0 + 10.0 * i as f64).collect();
    let r = flexfly::sim::gust_loads::tuned_gust(&sc, &grid, 1.0, 0.1).unwrap();
    let find = |name: &str| {
        r.worst
            .iter()
            .find(|w| w.channel == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let (md, fs) = (find("root_bending_moment"), find("root_bending_moment_fs"));
    assert!(
        rel(md.peak, fs.peak) < 0.10,
        "moment {} vs {}",
        md.peak,
        fs.peak
    );
    assert!(
        rel(md.gradient, fs.gradient) < 0.05,
        "H {} vs {}",
        md.gradient,
        fs.gradient
    );
    let (md, fs) = (find("root_shear"), find("root_shear_fs"));
    assert!(
        md.peak / fs.peak < 1.5 && fs.peak / md.peak < 1.5,
        "shear {} vs {}",
        md.peak,
        fs.peak
    );
}
