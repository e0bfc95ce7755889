//! The paper aircraft (Weisshaar & Zeiler 1983): M, B, K of MODEL.md from physical parameters, and its closed-form results.

use nalgebra::{DMatrix, Matrix3, Vector3};

use crate::model::{Flight, SpeedSpec};

/// int_0^1 gamma d eta
const I_G: f64 = 2.0 / 5.0;
/// int_0^1 gamma^2 d eta
const I_GG: f64 = 104.0 / 405.0;
/// int_0^1 eta gamma d eta
const I_EG: f64 = 13.0 / 45.0;

/// Bending mode shape gamma(eta) = (6 eta^2 - 4 eta^3 + eta^4)/3, gamma(1) = 1.
pub fn mode_shape(eta: f64) -> f64 {
    (6.0 * eta * eta - 4.0 * eta.powi(3) + eta.powi(4)) / 3.0
}

/// gamma'(eta) = (12 eta - 12 eta^2 + 4 eta^3)/3, the bending slope per unit tip deflection over l.
pub fn mode_slope(eta: f64) -> f64 {
    (12.0 * eta - 12.0 * eta * eta + 4.0 * eta.powi(3)) / 3.0
}

/// Quantities derived once from the aircraft and air density (independent of speed).
#[derive(Debug, Clone, PartialEq)]
pub struct Derived {
    pub s: f64,
    pub c: f64,
    pub t: f64,
    pub beta_p: f64,
    pub ybar: f64,
    pub zbar: f64,
    pub e: f64,
    pub mu: f64,
    pub g: f64,
    pub k_s: f64,
    /// S = 2 b l, one wing half [ft^2 | m^2]
    pub area: f64,
    /// M_T [slug | kg]
    pub total_mass: f64,
    pub rho: f64,
}

impl Derived {
    pub fn new(a: &Aircraft, rho: f64) -> Self {
        let lam = a.sweep_deg.to_radians();
        let (s, c) = lam.sin_cos();
        let l = a.semi_span_len;
        let b = a.semichord;
        let area = 2.0 * b * l * l;
        let total_mass = a.mass_per_area * 2.0 * area;
        let beta = a.mass_ratio;
        Derived {
            s,
            c,
            t: s / c,
            beta_p: beta / (1.0 + beta),
            ybar: a.wing_position + s / 2.0,
            zbar: a.wing_position + b / 2.0 * c,
            e: a.stabilizer_effectiveness / c,
            mu: std::f64::consts::PI * rho * area * (b * l) / total_mass,
            g: std::f64::consts::PI * b * c / a.lift_slope,
            k_s: a.bending_frequency_rad_s.powi(2) * beta / (1.0 + beta) * I_GG,
            area,
            total_mass,
            rho,
        }
    }

    /// D = rho V S CLa c / M_T [1/s]
    pub fn d_factor(&self, a: &Aircraft, v: f64) -> f64 {
        self.rho * v * self.area * a.lift_slope * self.c / self.total_mass
    }

    /// Q = rho V^2 S CLa c^2 / (M_T l) [1/s^2]
    pub fn q_factor(&self, a: &Aircraft, v: f64) -> f64 {
        self.rho * v * v * self.area * a.lift_slope * self.c * self.c
            / (self.total_mass * a.semi_span_len)
    }
}

/// The second-order system M xi'' + B xi' + K xi = F w_g at one speed; xi = [w/l, h/l, theta].
#[derive(Debug, Clone, PartialEq)]
pub struct Mbk {
    pub m: Matrix3<f64>,
    pub b: Matrix3<f64>,
    pub k: Matrix3<f64>,
    /// Gust force per unit gust velocity (upward positive) [1/(ft | m)]: F = -B[:,0] / l.
    pub f_gust: Vector3<f64>,
    /// V [ft/s | m/s]
    pub speed: f64,
}

/// M = M1 + mu M2 (MODEL.md); independent of speed.
pub fn mass_matrix(a: &Aircraft, d: &Derived) -> Matrix3<f64> {
    let beta = a.mass_ratio;
    let bp = d.beta_p;
    let (s, c, b) = (d.s, d.c, a.semichord);
    let m1_33 = a.fuselage_gyration.powi(2) / (1.0 + beta)
        + beta * (d.zbar + s / 2.0).powi(2)
        + bp * (s * s / 12.0 + a.wing_gyration.powi(2) * c * c);
    let m1 = Matrix3::new(
        1.0,
        I_G * bp,
        0.0,
        I_G * bp,
        I_GG * bp,
        bp * (I_G * d.zbar + I_EG * s),
        0.0,
        bp * (I_G * d.zbar + I_EG * s),
        m1_33,
    );
    let y = d.ybar;
    let m2_13 = y + b / 2.0 * c;
    let m2_23 = I_G * (y + 2.0 / 9.0 * s + b / 2.0 * c);
    let m2_33 = y * y + s * s / 12.0 + y * b * c + 3.0 / 8.0 * b * b * c * c;
    let m2 = Matrix3::new(1.0, I_G, m2_13, I_G, I_GG, m2_23, m2_13, m2_23, m2_33);
    m1 + m2 * d.mu
}

impl Mbk {
    /// Builds the matrices at speed `v` [ft/s | m/s].
    pub fn new(a: &Aircraft, d: &Derived, v: f64) -> Self {
        let (s, c, b, g, y, e) = (d.s, d.c, a.semichord, d.g, d.ybar, d.e);
        let dd = a.stabilizer_position;
        let bw = Matrix3::new(
            1.0,
            I_G,
            y + b * c + g,
            I_G,
            I_GG,
            I_G * (y + 2.0 / 9.0 * s + b * c + g),
            y,
            I_G * (y + 2.0 / 9.0 * s),
            y * y + s * s / 12.0 + y * b * c + g * (y + b * c),
        );
        let bc = Matrix3::new(1.0, 0.0, -dd, 0.0, 0.0, 0.0, -dd, 0.0, dd * dd);
        let bmat = (bw + bc * e) * d.d_factor(a, v);
        let q = d.q_factor(a, v);
        let t = d.t;
        let kmat = Matrix3::new(
            0.0,
            q * t,
            q / c * (1.0 + e),
            0.0,
            q / 2.0 * t + d.k_s,
            I_G * q / c,
            0.0,
            q * t * (y + s / 10.0),
            q / c * (y - dd * e),
        );
        let f_gust = -bmat.column(0) / a.semi_span_len;
        Mbk {
            m: mass_matrix(a, d),
            b: bmat,
            k: kmat,
            f_gust,
            speed: v,
        }
    }
}

/// The aerodynamic parts of B and K (MODEL.md, "Unsteady aerodynamics"): B = B_nc + B_c + B_can,
/// K = K_s + K_c + K_can. Theodorsen's C(k) multiplies only the wing's circulatory lift,
/// f = B_c xi' + K_c xi; the non-circulatory (apparent-mass) terms and the canard stay.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroSplit {
    /// The g terms of D Bw: the mid-chord V alpha-dot lift and the -pi rho b^3 V alpha-dot / 2 moment.
    pub b_nc: Matrix3<f64>,
    /// D Bw without the g terms: the wing's circulatory lift from the 3/4-chord downwash.
    pub b_c: Matrix3<f64>,
    /// D e Bc: the canard.
    pub b_can: Matrix3<f64>,
    /// k_s at (bending, bending).
    pub k_s: Matrix3<f64>,
    pub k_c: Matrix3<f64>,
    /// The e terms of K: K_13 = (Q/c) e, K_33 = -(Q/c) d e.
    pub k_can: Matrix3<f64>,
}

impl AeroSplit {
    pub fn new(a: &Aircraft, d: &Derived, v: f64) -> Self {
        let mbk = Mbk::new(a, d, v);
        let (b, c, g, y, e) = (a.semichord, d.c, d.g, d.ybar, d.e);
        let dd = a.stabilizer_position;
        let dv = d.d_factor(a, v);
        let q = d.q_factor(a, v);
        let b_nc = Matrix3::new(0.0, 0.0, g, 0.0, 0.0, I_G * g, 0.0, 0.0, g * (y + b * c)) * dv;
        let b_can = Matrix3::new(1.0, 0.0, -dd, 0.0, 0.0, 0.0, -dd, 0.0, dd * dd) * (dv * e);
        let mut k_s = Matrix3::zeros();
        k_s[(1, 1)] = d.k_s;
        let mut k_can = Matrix3::zeros();
        k_can[(0, 2)] = q / c * e;
        k_can[(2, 2)] = -q / c * dd * e;
        AeroSplit {
            b_c: mbk.b - b_nc - b_can,
            b_nc,
            b_can,
            k_c: mbk.k - k_s - k_can,
            k_s,
            k_can,
        }
    }
}

/// Checks that M is positive definite (for any density up to the given one, M2 enters with
/// mu >= 0, so the check is at the flight density). Returns a reason when not.
pub fn check_mass_matrix(a: &Aircraft, rho: f64) -> Result<(), String> {
    let d = Derived::new(a, rho);
    let m = mass_matrix(a, &d);
    if m.iter().any(|x| !x.is_finite()) {
        return Err("non-finite mass matrix entries".into());
    }
    match m.cholesky() {
        Some(_) => Ok(()),
        None => {
            let ev = m.symmetric_eigenvalues();
            Err(format!(
                "mass matrix eigenvalues {:.4e}, {:.4e}, {:.4e}",
                ev[0], ev[1], ev[2]
            ))
        }
    }
}

/// Cantilever wing divergence speed V_DC [ft/s | m/s]: Q_DC = -2 k_s / tan(Lambda).
pub fn v_dc(a: &Aircraft, d: &Derived) -> f64 {
    let q_dc = -2.0 * d.k_s / d.t;
    (q_dc * a.semi_span_len * d.total_mass / (d.rho * d.area * a.lift_slope * d.c * d.c)).sqrt()
}

/// The paper's Eq. (4), static aircraft divergence V_DA / V_DC =
/// sqrt(5 (ybar - d e) / (ybar - 5 d e - 0.4 s)); None when the ratio is negative or infinite.
pub fn static_divergence_ratio(a: &Aircraft, d: &Derived) -> Option<f64> {
    let dd = a.stabilizer_position;
    let num = 5.0 * (d.ybar - dd * d.e);
    let den = d.ybar - 5.0 * dd * d.e - 0.4 * d.s;
    let r = num / den;
    (r.is_finite() && r > 0.0 && den.abs() > 1e-14).then(|| r.sqrt())
}

/// Rigid-aircraft static margin as a fraction of the semi-span l: distance of the rigid
/// aircraft's neutral point aft of the c.g., (ybar - d e)/(1 + e). Positive = stable.
pub fn static_margin(a: &Aircraft, d: &Derived) -> f64 {
    (d.ybar - a.stabilizer_position * d.e) / (1.0 + d.e)
}

/// What only the paper aircraft has in closed form, beside the analysis every model gets: the
/// extras of its stability report and sweeps (and oracles of the test suite).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ClosedForms {
    /// V_DC [ft/s | m/s], cantilever wing divergence: the reference speed of the paper aircraft.
    pub v_dc: f64,
    /// Eq. (4) static aircraft divergence V_DA / V_DC; none when Eq. (4) has no real root.
    pub divergence_static_ratio: Option<f64>,
    /// Rigid-aircraft static margin / l (neutral point aft of the c.g.; positive = stable).
    pub static_margin: f64,
    /// The static margin as a fraction of the wing chord 2b.
    pub static_margin_chord: f64,
    /// omega_0 [rad/s], the cantilever wing's bending frequency (Fig. 6 plots omega_F / omega_0).
    pub bending_frequency: f64,
    /// cos(Lambda): the paper's reduced frequency omega b / V (streamwise semichord b) is the
    /// model's k = omega b_r / V (normal-flow semichord b_r = b / cos(Lambda)) times this.
    pub sweep_cosine: f64,
}

impl ClosedForms {
    pub fn of(model: &Model) -> Self {
        let sm = model.static_margin();
        ClosedForms {
            v_dc: model.v_dc,
            divergence_static_ratio: model.static_divergence_ratio(),
            static_margin: sm,
            static_margin_chord: sm / (2.0 * model.aircraft.semichord),
            bending_frequency: model.aircraft.bending_frequency_rad_s,
            sweep_cosine: model.derived.c,
        }
    }
}

/// A scenario's model, ready for any speed.
#[derive(Debug, Clone)]
pub struct Model {
    pub aircraft: Aircraft,
    pub derived: Derived,
    /// V_DC [ft/s | m/s]
    pub v_dc: f64,
}

impl Model {
    pub fn new(aircraft: &Aircraft, rho: f64) -> Self {
        let derived = Derived::new(aircraft, rho);
        let v_dc = v_dc(aircraft, &derived);
        Model {
            aircraft: aircraft.clone(),
            derived,
            v_dc,
        }
    }

    /// The flight speed [ft/s | m/s] a flight condition asks for.
    pub fn speed_of(&self, flight: &Flight) -> f64 {
        match flight.speed {
            SpeedSpec::Speed(v) => v,
            SpeedSpec::Ratio(r) => r * self.v_dc,
        }
    }

    pub fn at_speed(&self, v: f64) -> Mbk {
        Mbk::new(&self.aircraft, &self.derived, v)
    }

    pub fn at_ratio(&self, r: f64) -> Mbk {
        self.at_speed(r * self.v_dc)
    }

    pub fn static_divergence_ratio(&self) -> Option<f64> {
        static_divergence_ratio(&self.aircraft, &self.derived)
    }

    pub fn static_margin(&self) -> f64 {
        static_margin(&self.aircraft, &self.derived)
    }

    /// Semichord [ft | m].
    pub fn semichord_len(&self) -> f64 {
        self.aircraft.semichord * self.aircraft.semi_span_len
    }
}

/// Wireframe of the aircraft in body axes (x forward, y left, z up) [ft | m]: what the 3-D
/// view draws, and the exported model file's `[geometry]`.
pub struct Airframe {
    /// Semi-span l [ft | m].
    pub l: f64,
    sweep: f64,
    b: f64,
    root_x: f64,
    stab_x: f64,
    stab_span: f64,
    nose_x: f64,
    tail_x: f64,
}

impl Airframe {
    pub fn new(a: &Aircraft) -> Self {
        let l = a.semi_span_len;
        let root_x = -a.wing_position * l;
        let stab_x = a.stabilizer_position * l;
        let chord = 2.0 * a.semichord * l;
        Airframe {
            l,
            sweep: a.sweep_deg.to_radians(),
            b: a.semichord * l,
            root_x,
            stab_x,
            stab_span: (a.stabilizer_effectiveness.max(0.05) * 2.0).sqrt() * l * 0.6,
            nose_x: stab_x.max(root_x + chord).max(0.3 * l) + 0.25 * l,
            tail_x: stab_x.min(root_x - 2.0 * chord).min(-0.3 * l) - 0.25 * l,
        }
    }

    /// Closed outlines: fuselage, right wing, left wing, stabilizer; the wing bent to the tip
    /// deflection `h_tip` (h/l) and the stabilizer deflected by `delta` [rad] about its quarter
    /// chord, leading edge up for delta > 0.
    pub fn strips(&self, h_tip: f64, delta: f64) -> Vec<Vec<[f32; 3]>> {
        let (s, c) = self.sweep.sin_cos();
        let n = 16;
        let wing = |side: f64| {
            let mut le = Vec::new();
            let mut te = Vec::new();
            for i in 0..=n {
                let eta = i as f64 / n as f64;
                let z = -h_tip * self.l * mode_shape(eta);
                // Axis point (quarter chord), axis direction (-s, -c*side) in (x, y).
                let (px, py) = (self.root_x - eta * self.l * s, -side * eta * self.l * c);
                // In-plane normal toward the leading edge.
                let (nx, ny) = (c, -side * s);
                le.push([
                    (px + 0.5 * self.b * nx) as f32,
                    (py + 0.5 * self.b * ny) as f32,
                    z as f32,
                ]);
                te.push([
                    (px - 1.5 * self.b * nx) as f32,
                    (py - 1.5 * self.b * ny) as f32,
                    z as f32,
                ]);
            }
            te.reverse();
            le.extend(te);
            le.push(le[0]);
            le
        };
        let w = 0.05 * self.l;
        let fus = vec![
            [self.nose_x as f32, 0.0, 0.0],
            [(self.nose_x - 2.0 * w) as f32, w as f32, 0.0],
            [self.tail_x as f32, w as f32, 0.0],
            [self.tail_x as f32, -w as f32, 0.0],
            [(self.nose_x - 2.0 * w) as f32, -w as f32, 0.0],
            [self.nose_x as f32, 0.0, 0.0],
        ];
        let (sx, ss, sc) = (self.stab_x, self.stab_span, 0.12 * self.l);
        // A chord point `f` chords ahead of the quarter chord, rotated leading edge up by delta.
        let (sd, cd) = delta.sin_cos();
        let at = |f: f64, y: f64| [(sx + f * sc * cd) as f32, y as f32, (f * sc * sd) as f32];
        let stab = vec![
            at(0.25, ss),
            at(0.25, -ss),
            at(-0.75, -ss),
            at(-0.75, ss),
            at(0.25, ss),
        ];
        vec![fus, wing(1.0), wing(-1.0), stab]
    }
}

impl Airframe {
    /// The undeformed outline as a model file's geometry, with linear shapes per coordinate:
    /// w/l moves every point by (0, 0, -l); h/l bends the wing by -l phi(eta) (fuselage and
    /// stabilizer stay); theta (nose up, about -y) moves (x, y, z) by (-z, 0, x).
    pub fn geometry_def(&self) -> super::GeometryDef {
        let strips = self.strips(0.0, 0.0);
        let mut points: Vec<[f64; 3]> = Vec::new();
        let mut lines = Vec::new();
        let mut bend = Vec::new();
        let n = 16;
        for (k, s) in strips.iter().enumerate() {
            let first = points.len();
            // The closing point repeats the first: join back to it instead.
            let body = &s[..s.len() - 1];
            for (i, p) in body.iter().enumerate() {
                points.push([p[0] as f64, p[1] as f64, p[2] as f64]);
                // Wing strips (1, 2): leading edge eta = i/n, then the trailing edge back.
                let eta = if k == 1 || k == 2 {
                    if i <= n {
                        i as f64 / n as f64
                    } else {
                        (2 * n + 1 - i) as f64 / n as f64
                    }
                } else {
                    -1.0
                };
                bend.push(if eta >= 0.0 {
                    -self.l * mode_shape(eta)
                } else {
                    0.0
                });
                lines.push([first + i, first + (i + 1) % body.len()]);
            }
        }
        let np = points.len();
        let plunge = DMatrix::from_fn(np, 3, |_, c| if c == 2 { -self.l } else { 0.0 });
        let bending = DMatrix::from_fn(np, 3, |i, c| if c == 2 { bend[i] } else { 0.0 });
        let pitch = DMatrix::from_fn(np, 3, |i, c| match c {
            0 => -points[i][2],
            2 => points[i][0],
            _ => 0.0,
        });
        super::GeometryDef {
            points,
            lines,
            shapes: vec![plunge, bending, pitch],
        }
    }
}

/// The wing's net downward load per unit eta at one span station, both halves, in the model's
/// force unit (M_T l per unit eta, so M_T l^2 int eta p d eta is a moment), as coefficients on
/// xi'', xi', xi and w_g [ft/s | m/s]. Strip by strip it is what M, B and K integrate
/// (MODEL.md): with a = x + eta s the quarter-chord line's distance aft of the c.g.,
///
/// ```text
/// p(eta) = - beta' (w'' + gamma h'' + (zbar + eta s) theta'')         wing inertia (mass line)
///          - mu    (w'' + gamma h'' + (a + b c / 2) theta'')           apparent mass, mid-chord
///          - D     (w' + gamma h' + (a + b c) theta' + g theta')       3/4-chord downwash + V alpha-dot
///          - (Q/c) (theta + c t gamma' h)                             angle of attack, bending wash-in
///          - D w_g / l                                                 gust
/// ```
///
/// (xi = [w, h, theta] nondimensional). The section moments (the 3/8 b^2 c^2 and
/// -pi rho b^3 V alpha-dot / 2 terms, and r_alpha) twist the wing and bend nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WingStrip {
    /// Wing inertia (structural), on xi''.
    pub inertia: [f64; 3],
    /// Apparent mass, on xi''.
    pub apparent_mass: [f64; 3],
    /// Circulatory lift from the 3/4-chord downwash, on xi' (what C(k) multiplies).
    pub circulatory_rate: [f64; 3],
    /// The non-circulatory V alpha-dot lift, on xi'.
    pub noncirculatory_rate: [f64; 3],
    /// Circulatory lift from the angle of attack, on xi.
    pub circulatory: [f64; 3],
    /// Per unit upward gust velocity.
    pub gust: f64,
}

impl WingStrip {
    /// The strip at span station eta: the point weight, moments [1, gamma, eta, gamma'].
    pub fn at(a: &Aircraft, d: &Derived, v: f64, eta: f64) -> Self {
        Self::integrated(a, d, v, [1.0, mode_shape(eta), eta, mode_slope(eta)])
    }

    /// The strip integrated against a weight w(eta) with moments
    /// `[int w, int w gamma, int w eta, int w gamma']` (weight 1: the root shear; eta: the
    /// root bending moment over l). Exact: every term is one of the four.
    pub fn integrated(a: &Aircraft, d: &Derived, v: f64, w: [f64; 4]) -> Self {
        let [i0, ig, ie, igp] = w;
        let (b, s, c) = (a.semichord, d.s, d.c);
        let x = a.wing_position;
        let dv = d.d_factor(a, v);
        let q = d.q_factor(a, v);
        WingStrip {
            inertia: [
                -d.beta_p * i0,
                -d.beta_p * ig,
                -d.beta_p * (d.zbar * i0 + s * ie),
            ],
            apparent_mass: [
                -d.mu * i0,
                -d.mu * ig,
                -d.mu * ((x + b * c / 2.0) * i0 + s * ie),
            ],
            circulatory_rate: [-dv * i0, -dv * ig, -dv * ((x + b * c) * i0 + s * ie)],
            noncirculatory_rate: [0.0, 0.0, -dv * d.g * i0],
            circulatory: [0.0, -q * d.t * igp, -q / c * i0],
            gust: -dv / a.semi_span_len * i0,
        }
    }
}

/// Weight moments `[int w, int w gamma, int w eta, int w gamma']` of w = 1 (root shear).
pub const SHEAR_WEIGHT: [f64; 4] = [1.0, I_G, 0.5, 1.0];
/// ... and of w = eta (root bending moment over l).
pub const MOMENT_WEIGHT: [f64; 4] = [0.5, I_EG, 1.0 / 3.0, 3.0 / 5.0];

/// Theodorsen's C(p) in Roger form on a circulatory force q (A0_c + p A1_c) xi (p = s b_r / V):
///
/// ```text
/// C(p) f = q [A0_c + p (1 - sum A_j) A1_c + sum_j A_j (b_j A1_c - A0_c) p / (p + b_j)] xi
/// ```
///
/// so A1 loses (sum A_j) A1_c and each Wagner pole b_j gains the lag term A_j (b_j A1_c - A0_c).
/// The same for a model's force (n x n) and an output's load row (n x 1).
fn wagner_roger(
    a1: &mut DMatrix<f64>,
    a1_c: &DMatrix<f64>,
    a0_c: &DMatrix<f64>,
    wagner: &[(f64, f64)],
) -> Vec<(f64, DMatrix<f64>)> {
    *a1 -= a1_c * wagner.iter().map(|t| t.0).sum::<f64>();
    wagner
        .iter()
        .map(|&(aj, bj)| (bj, (a1_c * bj - a0_c) * aj))
        .collect()
}

/// The paper aircraft as a Roger-form model file would hold it: the same M, B, K at every
/// speed and density, with b_r = b l / cos(Lambda) (the normal-flow semichord, so that
/// p = s b_r / V is Theodorsen's normal-flow reduced frequency). Coordinates w/l, h/l, theta;
/// the outputs are the physical channels that need no speed (alpha does).
///
/// From MODEL.md: M = M1 + mu M2 with mu M2 = -(rho b_r^2 / 2) A2; B = -(rho V b_r / 2) A1;
/// K = K_s - q A0 with K_s = k_s at (bending, bending); the gust force -B[:,0] / l = (q / V) G0.
pub fn to_matrix_model(
    model: &Model,
    units: crate::units::Units,
    name: &str,
) -> super::matrices::MatrixModel {
    to_matrix_model_with(model, units, name, &crate::aero::Theory::QuasiSteady)
}

/// [`to_matrix_model`] with the aerodynamic theory: unsteady adds the Wagner terms as motion lag
/// poles and the Kussner terms as gust poles. With C(p) = 1 - sum_j A_j p / (p + b_j) on the
/// circulatory force f = (B_c s + K_c) xi and p = s b_r / V (b_r / V is MODEL.md's tau):
///
/// ```text
/// C(p) f = (1 - sum A_j) B_c s xi + K_c xi - sum_j A_j p / (p + b_j) (K_c - (b_j / tau) B_c) xi
/// ```
///
/// so A1 loses (sum A_j) A1_c, and L_j = A_j (b_j A1_c - A0_c) at pole b_j (speed-independent:
/// K_c = -q A0_c, (b_j / tau) B_c = -q b_j A1_c). The gust's circulatory share G0_c
/// (-B_c[:,0] / l = (q / V) G0_c) moves from G0 to the gust poles: Lg_j = a_j G0_c at b_j.
pub fn to_matrix_model_with(
    model: &Model,
    units: crate::units::Units,
    name: &str,
    theory: &crate::aero::Theory,
) -> super::matrices::MatrixModel {
    use nalgebra::DVector;
    let a = &model.aircraft;
    let at = ExportPoint::of(model);
    let (rho, b_r, v, q) = (at.rho, at.b_r, at.v, at.q);
    let mbk = model.at_speed(v);
    let m1 = mass_matrix(a, &Derived::new(a, 0.0));
    let mut k_s = DMatrix::zeros(3, 3);
    k_s[(1, 1)] = model.derived.k_s;
    let a2 = dm(&((mbk.m - m1) * (-2.0 / (rho * b_r * b_r))));
    let a1 = dm(&(mbk.b * (-2.0 / (rho * v * b_r))));
    let a0 = (dm(&mbk.k) - &k_s) * (-1.0 / q);
    let g0 = DVector::from_fn(3, |i, _| mbk.f_gust[i] * v / q);
    let mut mm = super::matrices::MatrixModel {
        source: std::path::PathBuf::new(),
        name: name.into(),
        description: format!(
            "The paper aircraft (Weisshaar & Zeiler 1983) exported by flexfly {}: coordinates w/l (plunge, down), h/l (tip bending, down), theta (pitch, nose up); V_DC = {v:?}",
            env!("CARGO_PKG_VERSION")
        ),
        units,
        reference_length: b_r,
        reference_speed: Some(v),
        reference_speed_derived: false,
        reference_symbol: "V_DC",
        dofs: vec!["w_l".into(), "h_l".into(), "theta".into()],
        rigid: vec![true, false, false],
        mass: dm(&m1),
        damping: DMatrix::zeros(3, 3),
        stiffness: k_s,
        a0,
        a1,
        a2,
        lags: Vec::new(),
        g0,
        gust_lags: Vec::new(),
        outputs: paper_outputs(model, units),
        geometry: Some(Airframe::new(a).geometry_def()),
        mode_labels: vec!["pitch".into(), "bending".into(), "pitch".into()],
        coordinate_channels: false,
        controls: vec![stabilizer_control(model, &at)],
        feedback: None,
    };
    push_force_summation_loads(&mut mm, model, &at, units, theory);
    if let crate::aero::Theory::Unsteady { wagner, kussner } = theory {
        add_unsteady_lags(&mut mm, model, &at, wagner, kussner);
    }
    mm
}

/// The stabilizer deflection delta_s [rad, leading edge up] as a control: it adds to the
/// stabilizer's angle of attack as pitch does, so its generalized force is the stabilizer's
/// part of K's pitch column moved to the right-hand side, F = -(Q/c) e [1, 0, -d] delta_s,
/// which is q B0 delta_s with B0 independent of speed (Q is proportional to V^2). Quasi-steady
/// under either theory, as the stabilizer's own lift is.
fn stabilizer_control(model: &Model, at: &ExportPoint) -> super::ControlDef {
    use nalgebra::DVector;
    let (a, d) = (&model.aircraft, &model.derived);
    let k_can = d.q_factor(a, at.v) / d.c * d.e;
    let b0 = DVector::from_row_slice(&[-k_can, 0.0, k_can * a.stabilizer_position]) / at.q;
    super::ControlDef {
        name: "stabilizer".into(),
        unit: "rad".into(),
        b0,
        b1: DVector::zeros(3),
        b2: DVector::zeros(3),
        lags: Vec::new(),
    }
}

/// The flight condition a paper model is exported at: V_DC at the model's density, with the
/// semi-span l and the reference length b_r.
struct ExportPoint {
    rho: f64,
    l: f64,
    b_r: f64,
    v: f64,
    /// Dynamic pressure.
    q: f64,
}

impl ExportPoint {
    fn of(model: &Model) -> Self {
        let a = &model.aircraft;
        let rho = model.derived.rho;
        let l = a.semi_span_len;
        let v = model.v_dc;
        ExportPoint {
            rho,
            l,
            b_r: a.semichord * l / model.derived.c,
            v,
            q: 0.5 * rho * v * v,
        }
    }
}

/// A 3 x 3 matrix as a DMatrix.
fn dm(m: &Matrix3<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(3, 3, |i, j| m[(i, j)])
}

/// The units of the root loads: (moment, force).
fn load_units(units: crate::units::Units) -> (&'static str, &'static str) {
    match units {
        crate::units::Units::Us => ("lbf ft", "lbf"),
        crate::units::Units::Si => ("N m", "N"),
    }
}

/// The exported motion outputs (plunge, pitch, tip deflection, their rates, load factor) and
/// the wing-root loads by the mode-displacement method.
fn paper_outputs(model: &Model, units: crate::units::Units) -> Vec<super::OutputDef> {
    use nalgebra::DVector;
    let a = &model.aircraft;
    let l = a.semi_span_len;
    let deg = 180.0 / std::f64::consts::PI;
    let row = |x: [f64; 3]| DVector::from_row_slice(&x);
    let out =
        |name: &str, unit: &str, d: [f64; 3], vel: [f64; 3], acc: [f64; 3]| super::OutputDef {
            name: name.into(),
            unit: unit.into(),
            displacement: row(d),
            velocity: row(vel),
            acceleration: row(acc),
            velocity_per_speed: DVector::zeros(3),
            aero: None,
        };
    let (len, spd) = (units.length(), units.speed());
    let z = [0.0; 3];
    let (moment_unit, force_unit) = load_units(units);
    let w0sq_mass = a.bending_frequency_rad_s
        * a.bending_frequency_rad_s
        * model.derived.beta_p
        * model.derived.total_mass;
    vec![
        out("plunge", len, [l, 0.0, 0.0], z, z),
        out("pitch", "deg", [0.0, 0.0, deg], z, z),
        out("tip_deflection", len, [0.0, l, 0.0], z, z),
        out("plunge_rate", spd, z, [l, 0.0, 0.0], z),
        out("pitch_rate", "deg/s", z, [0.0, 0.0, deg], z),
        out("tip_rate", spd, z, [0.0, l, 0.0], z),
        // The rigid angle of attack theta + w'/V (w = l w_l), the stall check of a disturbance.
        super::OutputDef {
            velocity_per_speed: row([deg * l, 0.0, 0.0]),
            ..out("alpha", "deg", [0.0, 0.0, deg], z, z)
        },
        out("load_factor", "g", z, z, [-l / units.g0(), 0.0, 0.0]),
        // Wing-root loads per wing half by the mode-displacement method: with the assumed shape
        // gamma(eta) = (6 eta^2 - 4 eta^3 + eta^4)/3 and a uniform beam, omega0^2 = (16/5 EI/l^3)
        // / (m l 104/405), so EI = (13/162) omega0^2 m l^4 with m = beta' M_T / (2 l) the wing's
        // mass per unit span; M_root = EI h'' (0) = 4 EI h / l^2 = (13/81) omega0^2 beta' M_T l h,
        // V_root = -EI h'''(0) = 8 EI h / l^3 = (26/81) omega0^2 beta' M_T h (h = l xi_2).
        out(
            "root_bending_moment",
            moment_unit,
            [0.0, 13.0 / 81.0 * w0sq_mass * l * l, 0.0],
            z,
            z,
        ),
        out(
            "root_shear",
            force_unit,
            [0.0, 26.0 / 81.0 * w0sq_mass * l, 0.0],
            z,
            z,
        ),
    ]
}

/// The same root loads by force summation: the strip loads of [`WingStrip`] times eta (the
/// moment arm along the axis) or 1, integrated in closed form, per wing half.
fn push_force_summation_loads(
    mm: &mut super::matrices::MatrixModel,
    model: &Model,
    at: &ExportPoint,
    units: crate::units::Units,
    theory: &crate::aero::Theory,
) {
    use nalgebra::DVector;
    let a = &model.aircraft;
    let (rho, l, b_r, v, q) = (at.rho, at.l, at.b_r, at.v, at.q);
    let (moment_unit, force_unit) = load_units(units);
    let mass_l = model.derived.total_mass * l;
    for (name, unit, weight, scale) in [
        (
            "root_bending_moment_fs",
            moment_unit,
            MOMENT_WEIGHT,
            mass_l * l / 2.0,
        ),
        ("root_shear_fs", force_unit, SHEAR_WEIGHT, mass_l / 2.0),
    ] {
        let w = WingStrip::integrated(a, &model.derived, v, weight);
        let col = |x: [f64; 3], k: f64| DMatrix::from_column_slice(3, 1, &x.map(|e| e * scale * k));
        let (k2, k1) = (2.0 / (rho * b_r * b_r), 2.0 / (rho * v * b_r));
        let a1_c = col(w.circulatory_rate, k1);
        let mut a1 = &a1_c + col(w.noncirculatory_rate, k1);
        let a0 = col(w.circulatory, 1.0 / q);
        let g0_c = w.gust * scale * v / q;
        let (lags, g0, gust_lags) = match theory {
            crate::aero::Theory::Unsteady { wagner, kussner } => (
                wagner_roger(&mut a1, &a1_c, &a0, wagner),
                0.0,
                kussner.iter().map(|&(aj, _)| aj * g0_c).collect(),
            ),
            _ => (Vec::new(), g0_c, Vec::new()),
        };
        let vec = |m: &DMatrix<f64>| DVector::from_column_slice(m.as_slice());
        mm.outputs.push(super::OutputDef {
            name: name.into(),
            unit: unit.into(),
            displacement: DVector::zeros(3),
            velocity: DVector::zeros(3),
            acceleration: vec(&col(w.inertia, 1.0)),
            velocity_per_speed: DVector::zeros(3),
            aero: Some(super::OutputAero {
                a0: vec(&a0),
                a1: vec(&a1),
                a2: vec(&col(w.apparent_mass, k2)),
                lags: lags.iter().map(|(_, m)| vec(m)).collect(),
                g0,
                gust_lags,
            }),
        });
    }
}

/// Unsteady aerodynamics: the Wagner terms as motion lag poles on the wing's circulatory
/// force, the Kussner terms as gust poles on its gust share.
fn add_unsteady_lags(
    mm: &mut super::matrices::MatrixModel,
    model: &Model,
    at: &ExportPoint,
    wagner: &[(f64, f64)],
    kussner: &[(f64, f64)],
) {
    use nalgebra::DVector;
    let (rho, l, b_r, v, q) = (at.rho, at.l, at.b_r, at.v, at.q);
    let split = AeroSplit::new(&model.aircraft, &model.derived, v);
    let a1_c = dm(&split.b_c) * (-2.0 / (rho * v * b_r));
    let a0_c = dm(&split.k_c) * (-1.0 / q);
    let g0_c = DVector::from_fn(3, |i, _| -split.b_c[(i, 0)] / l * v / q);
    mm.lags = wagner_roger(&mut mm.a1, &a1_c, &a0_c, wagner);
    mm.g0 -= &g0_c;
    mm.gust_lags = kussner.iter().map(|&(aj, bj)| (bj, &g0_c * aj)).collect();
    mm.description = format!(
        "{} Unsteady: Wagner {wagner:?} on the wing's circulatory lift, Kussner {kussner:?} on its gust share (poles in p = s b_r / V).",
        mm.description
    );
}

/// The aircraft's physical parameters (MODEL.md, Table A). Lengths other than `semi_span_len`
/// are fractions of the semi-span l.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Aircraft {
    /// Lambda [deg], -90 < sweep < 0 (forward swept). Default: none (required).
    pub sweep_deg: f64,
    /// beta = 2 m l / M_F, wing mass over fuselage mass, > 0.
    pub mass_ratio: f64,
    /// r0: fuselage radius of gyration / l, >= 0.
    pub fuselage_gyration: f64,
    /// r_alpha: wing section radius of gyration / l, >= 0, default 0.
    pub wing_gyration: f64,
    /// b: semichord normal to the wing axis / l, > 0.
    pub semichord: f64,
    /// l: semi-span along the swept axis [ft | m], > 0.
    pub semi_span_len: f64,
    /// omega0: in-vacuo cantilever bending frequency [rad/s], > 0.
    pub bending_frequency_rad_s: f64,
    /// M_T / (2 S): total mass per total wing area [slug/ft^2 | kg/m^2], > 0.
    pub mass_per_area: f64,
    /// CL_alpha: wing section lift slope [1/rad], > 0, default 2 pi.
    pub lift_slope: f64,
    /// x: c.g. to wing-root quarter chord / l, positive aft.
    pub wing_position: f64,
    /// d: c.g. to canard (d > 0) or tail (d < 0) centre of pressure / l, positive ahead.
    pub stabilizer_position: f64,
    /// f = (S_c/S)(CLa_c/CLa), >= 0.
    pub stabilizer_effectiveness: f64,
}

impl Default for Aircraft {
    /// Table A of the paper, case 1 (wing/canard) at x = 0.45, d = 0.30.
    fn default() -> Self {
        Aircraft {
            sweep_deg: -30.0,
            mass_ratio: 0.11,
            fuselage_gyration: 0.61,
            wing_gyration: 0.0,
            semichord: 0.1453,
            semi_span_len: 15.0,
            bending_frequency_rad_s: 68.0,
            mass_per_area: 3.8,
            lift_slope: 2.0 * std::f64::consts::PI,
            wing_position: 0.45,
            stabilizer_position: 0.30,
            stabilizer_effectiveness: 0.17,
        }
    }
}

/// Initial disturbance, physical units; zero where not given.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct Initial {
    /// c.g. plunge, positive down [ft | m].
    pub plunge: f64,
    /// pitch attitude, nose up [deg].
    pub pitch_deg: f64,
    /// wing tip bending deflection, positive down [ft | m].
    pub tip_deflection: f64,
    /// [ft/s | m/s]
    pub plunge_rate: f64,
    /// [deg/s]
    pub pitch_rate_deg_s: f64,
    /// [ft/s | m/s]
    pub tip_rate: f64,
}

impl Initial {
    pub fn is_zero(&self) -> bool {
        *self == Initial::default()
    }
}

#[cfg(test)]
mod airframe_tests {
    use super::*;

    /// The stabilizer outline turns about its quarter chord by delta, leading edge up; the rest
    /// of the airframe does not move.
    #[test]
    fn val_the_stabilizer_outline_turns_about_its_quarter_chord() {
        let a = Aircraft::default();
        let f = Airframe::new(&a);
        let (flat, turned) = (f.strips(0.1, 0.0), f.strips(0.1, 0.2));
        assert_eq!(flat[..3], turned[..3]);
        let chord = 0.12 * a.semi_span_len;
        let (le, te) = (turned[3][0], turned[3][2]);
        let (s, c) = 0.2f64.sin_cos();
        let close = |x: f32, y: f64| ((x as f64) - y).abs() < 1e-5 * a.semi_span_len;
        assert!(close(le[2], 0.25 * chord * s) && close(te[2], -0.75 * chord * s));
        let stab_x = a.stabilizer_position * a.semi_span_len;
        assert!(close(le[0], stab_x + 0.25 * chord * c));
        assert!(close(te[0], stab_x - 0.75 * chord * c));
        assert!(flat[3].iter().all(|p| p[2] == 0.0));
    }
}
