//! Wing-root loads of the paper aircraft: the strip loads of force summation against the
//! model's own equations (MODEL.md's M, B, K), their closed-form integrals against quadrature,
//! the mode-displacement constants against the static beam they assume, and the unsteady
//! force-summation output against C(p) applied to its circulatory strip load.

use flexfly::aero::{C64, JONES_WAGNER, KUSSNER};
use flexfly::model::paper::{self, MOMENT_WEIGHT, SHEAR_WEIGHT, WingStrip, mode_shape};
use flexfly::model::{Aeroelastic, FlightPoint, Model};
use nalgebra::{DMatrix, DVector, Vector3};

#[path = "support/gauss.rs"]
mod quadrature;
use quadrature::gauss;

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

/// Why mode displacement (one assumed mode) and force summation differ, shape by shape. The
/// strip load per unit eta is exactly p = c0 + c1 eta + c2 gamma + c3 gamma' (MODEL.md's terms:
/// uniform: gust, plunge, pitch angle, rigid inertia; eta: pitch rate and acceleration at the
/// swept strips; gamma: bending inertia and rate; gamma': the bending slope's angle of attack
/// h' tan Lambda). Force summation takes M_fs ~ int eta p and V_fs ~ int p; mode displacement
/// takes EI h'' from the bending equation k_s h = int gamma p, so M_md ~ (5/4) int gamma p and
/// V_md = 2 M_md / l (gamma''(0) = 4, -gamma'''(0) = 8). Per shape phi, a = (5/4) int gamma
/// phi minus int eta phi is its M_md - M_fs, b = int eta phi - (1/2) int phi its M_fs - (l/2) V_fs
/// (in M_T l^2 / 2): both vanish for the uniform load, and a/b = 1/3, 13/36, 1/4 for eta,
/// gamma, gamma'. So wherever the three non-uniform parts act the same way, kappa = (M_md -
/// M_fs) / (M_fs - (l/2) V_fs) is a weighted mean of those, in [1/4, 13/36], whatever the
/// uniform part (the gust's load and the inertia relief) is. The ratios are computed here by
/// quadrature of gamma, not taken from the library.
fn shape_ratio_bracket() -> (f64, f64) {
    let gamma = |e: f64| (6.0 * e * e - 4.0 * e.powi(3) + e.powi(4)) / 3.0;
    let slope = |e: f64| (12.0 * e - 12.0 * e * e + 4.0 * e.powi(3)) / 3.0;
    let q = gauss(24);
    let int = |f: &dyn Fn(f64) -> f64| q.iter().map(|&(e, w)| w * f(e)).sum::<f64>();
    let shapes: [&dyn Fn(f64) -> f64; 3] = [&|e| e, &gamma, &slope];
    let ratios: Vec<f64> = shapes
        .iter()
        .map(|phi| {
            let a = 1.25 * int(&|e| gamma(e) * phi(e)) - int(&|e| e * phi(e));
            let b = int(&|e| e * phi(e)) - 0.5 * int(&|e| phi(e));
            a / b
        })
        .collect();
    for (r, want) in ratios.iter().zip([1.0 / 3.0, 13.0 / 36.0, 0.25]) {
        assert!((r - want).abs() < 1e-14, "{r} vs {want}");
    }
    (
        ratios.iter().copied().fold(f64::INFINITY, f64::min),
        ratios.iter().copied().fold(0.0, f64::max),
    )
}

/// The two methods through one tuned-gust encounter (H = 160 ft, near the worst gradient): at
/// every instant V_md = 2 M_md / l, and at every load peak (local extremum of M_fs above 20 %
/// of the largest) kappa lies in [1/4, 13/36] (`shape_ratio_bracket`: the non-uniform parts of
/// the load act together there; measured 0.269 .. 0.292 at five peaks, where M_md/M_fs is
/// 1.034 .. 1.052 and V_md/V_fs 1.186 .. 1.278). Between peaks, where M_fs - (l/2)
/// V_fs passes zero, kappa is not bounded.
#[test]
fn val_mode_displacement_exceeds_force_summation_by_the_load_shape() {
    let (lo, hi) = shape_ratio_bracket();
    let mut sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    let l = sc.aircraft.semi_span_len;
    // The paper aircraft flies its Roger-form model (with the root-load outputs), at rest.
    sc.at_rest();
    for g in sc.gusts.iter_mut() {
        g.start = 0.1;
        if let flexfly::inputs::GustShape::OneMinusCosine { gradient, .. } = &mut g.shape {
            *gradient = 160.0;
        }
    }
    let p = flexfly::simulate::prepare(&sc).unwrap();
    struct Rows(Vec<Vec<f64>>);
    impl flexfly::observe::Observer for Rows {
        fn chunk(&mut self, t: &[f64], v: &[f64], n: usize) -> Result<(), flexfly::Error> {
            for k in 0..t.len() {
                self.0.push(v[k * n..(k + 1) * n].to_vec());
            }
            Ok(())
        }
    }
    let mut rows = Rows(Vec::new());
    flexfly::simulate::run_prepared(&sc, &p, &mut [&mut rows], &mut |_| {}).unwrap();
    let col = |n: &str| {
        let i = p.channels.iter().position(|c| c.name == n).unwrap();
        rows.0.iter().map(|r| r[i]).collect::<Vec<f64>>()
    };
    let (m_md, v_md) = (col("root_bending_moment"), col("root_shear"));
    let (m_fs, v_fs) = (col("root_bending_moment_fs"), col("root_shear_fs"));
    let big = m_fs.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(big > 0.0);
    for (m, v) in m_md.iter().zip(&v_md) {
        assert!((m - l / 2.0 * v).abs() <= 1e-12 * big, "{m} vs {v}");
    }
    let mut peaks = 0;
    for i in 1..m_fs.len() - 1 {
        let m = m_fs[i].abs();
        if m > 0.2 * big && m >= m_fs[i - 1].abs() && m >= m_fs[i + 1].abs() {
            let kappa = (m_md[i] - m_fs[i]) / (m_fs[i] - l / 2.0 * v_fs[i]);
            eprintln!(
                "peak {i}: M_md/M_fs {:.4}, V_md/V_fs {:.4}, kappa {kappa:.4}",
                m_md[i] / m_fs[i],
                v_md[i] / v_fs[i]
            );
            assert!(
                (lo..=hi).contains(&kappa),
                "sample {i}: kappa {kappa} outside [{lo}, {hi}]"
            );
            peaks += 1;
        }
    }
    assert!(peaks >= 3, "{peaks} load peaks");
}

/// Force summation and mode displacement side by side on the tuned gust (worst peaks over
/// 30 .. 350 ft). Mode displacement's shear is exactly 2/l times its moment (same H). Each
/// method's worst peaks sit on the flat top of peak(H) (H = 160 .. 168 ft), so mixing their
/// gradients changes them only to second order, and the bracket of
/// `val_mode_displacement_exceeds_force_summation_by_the_load_shape` holds for them:
/// M_md = M_fs + kappa E and V_md = (2/l) M_md with E = M_fs - (l/2) V_fs and kappa in
/// [1/4, 13/36], a band of +-0.9 % on each (measured: M_md/M_fs 1.0457 in [1.039, 1.057],
/// V_md/V_fs 1.241 in [1.233, 1.254]). Mode displacement is the larger, as it must be for a
/// load whose centre is outboard of mid-span (M_fs / (l V_fs) = 0.59). The worst gradients
/// agree within 5 % (measured 1.3 %).
#[test]
fn val_force_summation_and_mode_displacement_agree_on_the_tuned_gust() {
    let (lo, hi) = shape_ratio_bracket();
    let sc = flexfly::scenario::load(&root().join("scenarios/gust_1cos.toml"), &[]).unwrap();
    let l = sc.aircraft.semi_span_len;
    let grid: Vec<f64> = (0..33).map(|i| 30.0 + 10.0 * i as f64).collect();
    let r = flexfly::sim::gust_loads::tuned_gust(&sc, &grid, 1.0, 0.1).unwrap();
    let find = |name: &str| {
        r.worst
            .iter()
            .find(|w| w.channel == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let (m_md, m_fs) = (find("root_bending_moment"), find("root_bending_moment_fs"));
    let (v_md, v_fs) = (find("root_shear"), find("root_shear_fs"));
    assert!(
        rel(m_md.peak, l / 2.0 * v_md.peak) < 1e-12 && m_md.gradient == v_md.gradient,
        "mode displacement: M {} at {} vs V {} at {}",
        m_md.peak,
        m_md.gradient,
        v_md.peak,
        v_md.gradient
    );
    let e = m_fs.peak - l / 2.0 * v_fs.peak;
    assert!(e > 0.0, "load centre inboard of mid-span: {e}");
    let (m_lo, m_hi) = (m_fs.peak + lo * e, m_fs.peak + hi * e);
    assert!(
        (m_lo..=m_hi).contains(&m_md.peak),
        "moment {} vs force summation {} (band {m_lo} .. {m_hi})",
        m_md.peak,
        m_fs.peak
    );
    let (v_lo, v_hi) = (2.0 / l * m_lo, 2.0 / l * m_hi);
    assert!(
        (v_lo..=v_hi).contains(&v_md.peak),
        "shear {} vs force summation {} (band {v_lo} .. {v_hi})",
        v_md.peak,
        v_fs.peak
    );
    eprintln!(
        "M_md/M_fs {:.4} in [{:.4}, {:.4}]; V_md/V_fs {:.4} in [{:.4}, {:.4}]",
        m_md.peak / m_fs.peak,
        m_lo / m_fs.peak,
        m_hi / m_fs.peak,
        v_md.peak / v_fs.peak,
        v_lo / v_fs.peak,
        v_hi / v_fs.peak
    );
    assert!(
        rel(m_md.gradient, m_fs.gradient) < 0.05,
        "H {} vs {}",
        m_md.gradient,
        m_fs.gradient
    );
}
