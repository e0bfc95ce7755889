//! `[control]`: the scenario's control surfaces and law, checked into a [`Loop`].

use serde::Deserialize;

use super::Checker;
use crate::error::ScenarioError;
use crate::model::OutputDef;
use crate::model::control::{Actuator, Loop, Surface};
use crate::model::matrices::MatrixModel;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawControl {
    /// false: check the loop but fly the open loop (the CLI's `--open-loop`); default true.
    closed: Option<bool>,
    surface: Option<Vec<RawSurface>>,
    law: Option<RawLaw>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSurface {
    name: String,
    kind: String,
    unit: Option<String>,
    actuator: Option<RawActuator>,
    position_limit: Option<f64>,
    rate_limit: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawActuator {
    natural_frequency: Option<f64>,
    damping: Option<f64>,
    time_constant: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLaw {
    kind: String,
    sensors: Option<Vec<String>>,
    gain: Option<Vec<Vec<f64>>>,
    #[serde(rename = "A")]
    a: Option<Vec<Vec<f64>>>,
    #[serde(rename = "B")]
    b: Option<Vec<Vec<f64>>>,
    #[serde(rename = "C")]
    c: Option<Vec<Vec<f64>>>,
    #[serde(rename = "D")]
    d: Option<Vec<Vec<f64>>>,
    delay: Option<f64>,
    delay_order: Option<i64>,
}

/// Most states of a state-space law.
pub const MAX_CONTROLLER_STATES: usize = 64;
/// Most states of the law as flown: its own, its sensors' delay filters and its first-order
/// actuators'.
pub const MAX_LAW_STATES: usize = 256;
/// Pade orders of a sensor delay.
pub const DELAY_ORDERS: std::ops::RangeInclusive<i64> = 1..=6;
/// A sensor delay's range [s] (besides 0): the filter's poles lie at about 2 n / tau, so a
/// shorter delay only adds roots far beyond any airframe's.
pub const DELAY_RANGE_S: (f64, f64) = (1e-6, 10.0);

/// `control.law.KEY` as a rows x cols matrix of finite numbers.
fn law_matrix(
    c: &Checker,
    key: &str,
    v: Option<Vec<Vec<f64>>>,
    rows: usize,
    cols: usize,
    what: &str,
) -> Result<nalgebra::DMatrix<f64>, ScenarioError> {
    let full = format!("control.law.{key}");
    let v = v.ok_or_else(|| c.missing(&full))?;
    if v.len() != rows {
        return Err(c.invalid(
            &full,
            &format!("{rows} row(s), {what}"),
            format!("{} rows", v.len()),
        ));
    }
    let mut m = nalgebra::DMatrix::zeros(rows, cols);
    for (i, row) in v.iter().enumerate() {
        if row.len() != cols {
            return Err(c.invalid(
                &format!("{full}[{i}]"),
                &format!("{cols} number(s)"),
                format!("{} numbers", row.len()),
            ));
        }
        for (j, x) in row.iter().enumerate() {
            m[(i, j)] = c.finite(&format!("{full}[{i}][{j}]"), *x)?;
        }
    }
    Ok(m)
}

/// Most control surfaces in one loop.
pub const MAX_SURFACES: usize = 32;
/// Most sensors in one law.
pub const MAX_SENSORS: usize = 256;

/// Control units per `unit`: 1 for the control's own unit, the degree-radian factor between
/// angle units; None when they do not convert.
fn unit_factor(unit: &str, control_unit: &str) -> Option<f64> {
    let deg = std::f64::consts::PI / 180.0;
    let angle = |u: &str| match u {
        "rad" => Some(1.0),
        "deg" => Some(deg),
        _ => None,
    };
    if unit == control_unit {
        return Some(1.0);
    }
    Some(angle(unit)? / angle(control_unit)?)
}

/// The checked loop on `open` (None without surfaces, or with `closed = false`).
pub(super) fn validate_control(
    c: &Checker,
    raw: RawControl,
    open: &MatrixModel,
    paper: bool,
) -> Result<Option<Loop>, ScenarioError> {
    let raw_surfaces = raw.surface.unwrap_or_default();
    if raw_surfaces.is_empty() {
        if raw.law.is_some() {
            return Err(c.invalid(
                "control.surface",
                "at least one [[control.surface]] for the law to drive",
                "none",
            ));
        }
        return Ok(None);
    }
    if raw_surfaces.len() > MAX_SURFACES {
        return Err(c.invalid(
            "control.surface",
            &format!("at most {MAX_SURFACES} surfaces"),
            raw_surfaces.len(),
        ));
    }
    let (plant_names, sensors_available) = sensor_catalogue(open);
    let mut surfaces: Vec<Surface> = Vec::with_capacity(raw_surfaces.len());
    for (i, s) in raw_surfaces.into_iter().enumerate() {
        let surface = validate_surface(c, i, s, open, paper)?;
        // Its channels, and its actuator's coordinate and rate on a model that shows them.
        let own = ["", "_rate", "_command", "_actuator", "_actuator_rate"]
            .map(|x| format!("{}{x}", surface.name));
        let clash = plant_names.iter().any(|n| own.contains(n))
            || surfaces.iter().any(|o| o.name == surface.name);
        if clash {
            return Err(c.invalid(
                &format!("control.surface[{i}].name"),
                "a name no channel of the model and no other surface has (it names the surface's channels)",
                format!("\"{}\"", surface.name),
            ));
        }
        surfaces.push(surface);
    }
    let (sensors, gain, controller) = match raw.law {
        None => (
            Vec::new(),
            nalgebra::DMatrix::zeros(surfaces.len(), 0),
            None,
        ),
        Some(law) => validate_law(c, law, surfaces.len(), &sensors_available)?,
    };
    // On the law as written: the delay filters and first-order actuators read nothing new.
    check_limited_reads(c, &surfaces, &sensors, &gain, &controller)?;
    let (gain, controller) = first_order_actuators(c, &mut surfaces, gain, controller)?;
    Ok(raw.closed.unwrap_or(true).then_some(Loop {
        surfaces,
        sensors,
        gain,
        controller,
    }))
}

/// No position limit on a surface whose command reads an acceleration, directly or through the
/// controller's states: the first such surface is reported.
fn check_limited_reads(
    c: &Checker,
    surfaces: &[Surface],
    sensors: &[OutputDef],
    gain: &nalgebra::DMatrix<f64>,
    controller: &Option<crate::model::control::Controller>,
) -> Result<(), ScenarioError> {
    // A limited command that read accelerations would depend on itself (the clamp changes
    // the accelerations it reads).
    for (i, s) in surfaces.iter().enumerate() {
        let limit = match (s.position_limit, s.rate_limit) {
            (Some(_), _) => "position_limit",
            (None, Some(_)) => "rate_limit",
            (None, None) => continue,
        };
        let reads = sensors.iter().enumerate().find(|(k, o)| {
            let read_by_states =
                controller
                    .as_ref()
                    .is_some_and(|ctl: &crate::model::control::Controller| {
                        ctl.b.column(*k).iter().any(|x| *x != 0.0)
                    });
            (gain[(i, *k)] != 0.0 || read_by_states)
                && (o.acceleration.iter().any(|x| *x != 0.0)
                    || o.aero
                        .as_ref()
                        .is_some_and(|a| a.a2.iter().any(|x| *x != 0.0)))
        });
        if let Some((_, o)) = reads {
            return Err(c.invalid(
                &format!("control.surface[{i}].{limit}"),
                "no limit on a surface whose command reads accelerations: the limited command would depend on itself",
                format!("a law on `{}`", o.name),
            ));
        }
    }
    Ok(())
}

/// `control.surface[i]`.
fn validate_surface(
    c: &Checker,
    i: usize,
    s: RawSurface,
    open: &MatrixModel,
    paper: bool,
) -> Result<Surface, ScenarioError> {
    let key = |k: &str| format!("control.surface[{i}].{k}");
    if !crate::model::matrices::valid_name(&s.name) {
        return Err(c.invalid(
            &key("name"),
            "a name of letters, digits and _ (it names the surface's channels)",
            format!("\"{}\"", s.name),
        ));
    }
    let control = surface_control(c, i, &s.kind, open, paper)?;
    let def = &open.controls[control];
    let unit = s.unit.unwrap_or_else(|| def.unit.clone());
    let to_control = unit_factor(&unit, &def.unit).ok_or_else(|| {
        c.invalid(
            &key("unit"),
            &format!(
                "the control's unit (\"{}\") or an angle unit that converts to it (\"deg\", \"rad\")",
                def.unit
            ),
            format!("\"{unit}\""),
        )
    })?;
    let position_limit = s
        .position_limit
        .map(|v| c.positive(&key("position_limit"), v))
        .transpose()?;
    let actuator = validate_actuator(c, i, s.actuator)?;
    if matches!(actuator, Actuator::FirstOrder { .. }) {
        if !def.is_static() {
            return Err(c.invalid(
                &key("actuator.time_constant"),
                &format!(
                    "a second-order actuator (natural_frequency, damping): the control `{}` has B1, B2 or lag columns, which need the deflection's rate as a coordinate, and a first-order actuator's deflection is a state of the law",
                    def.name
                ),
                "a first-order actuator",
            ));
        }
        for (k, v) in [
            ("position_limit", s.position_limit),
            ("rate_limit", s.rate_limit),
        ] {
            if v.is_some() {
                return Err(c.invalid(
                    &key(k),
                    "a second-order actuator (natural_frequency, damping): limits on a first-order actuator are not modelled",
                    "a first-order actuator (time_constant)",
                ));
            }
        }
    }
    if actuator == Actuator::Ideal && !def.is_static() {
        return Err(c.invalid(
            &key("actuator"),
            &format!(
                "an actuator (natural_frequency, damping): the control `{}` has B1, B2 or lag columns, which need the deflection's rate",
                def.name
            ),
            "none (ideal)",
        ));
    }
    let rate_limit = s
        .rate_limit
        .map(|v| c.positive(&key("rate_limit"), v))
        .transpose()?;
    if rate_limit.is_some() && actuator == Actuator::Ideal {
        return Err(c.invalid(
            &key("rate_limit"),
            "a surface with an actuator (natural_frequency, damping): an ideal surface moves with its command, at any rate",
            "an ideal actuator",
        ));
    }
    if position_limit.is_some() && actuator == Actuator::Ideal {
        return Err(c.invalid(
            &key("position_limit"),
            "a surface with an actuator (natural_frequency, damping): an ideal surface's deflection is its command, which a limit would cut",
            "an ideal actuator",
        ));
    }
    Ok(Surface {
        name: s.name,
        control,
        unit,
        to_control,
        actuator,
        position_limit,
        rate_limit,
        lag_state: None,
    })
}

/// `control.surface[i].kind`: the index of the model's control it names.
fn surface_control(
    c: &Checker,
    i: usize,
    kind: &str,
    open: &MatrixModel,
    paper: bool,
) -> Result<usize, ScenarioError> {
    let key = |k: &str| format!("control.surface[{i}].{k}");
    let names: Vec<&str> = open.controls.iter().map(|k| k.name.as_str()).collect();
    let Some(control) = names.iter().position(|k| *k == kind) else {
        let expected = if paper {
            "\"stabilizer\" (the paper aircraft's canard or tail; a wing flap is not modelled yet)"
                .to_string()
        } else if names.is_empty() {
            "the name of one of the model file's [[control]] entries (it has none)".to_string()
        } else {
            format!(
                "the name of one of the model file's [[control]] entries ({})",
                names.join(", ")
            )
        };
        return Err(c.invalid(&key("kind"), &expected, format!("\"{kind}\"")));
    };
    Ok(control)
}

/// `control.surface[i].actuator`: ideal without one, first order with `time_constant`, else
/// second order (its keys checked in order).
fn validate_actuator(
    c: &Checker,
    i: usize,
    actuator: Option<RawActuator>,
) -> Result<Actuator, ScenarioError> {
    let key = |k: &str| format!("control.surface[{i}].{k}");
    Ok(match actuator {
        None => Actuator::Ideal,
        Some(a) => {
            if let Some(t) = a.time_constant {
                if a.natural_frequency.is_some() || a.damping.is_some() {
                    return Err(c.invalid(
                        &key("actuator"),
                        "either time_constant (first order) or natural_frequency and damping (second order)",
                        "both",
                    ));
                }
                let t = c.positive(&key("actuator.time_constant"), t)?;
                let t = c.within(&key("actuator.time_constant"), t, 1e-6, 1e3)?;
                return Ok(Actuator::FirstOrder { time_constant_s: t });
            }
            let w = a
                .natural_frequency
                .ok_or_else(|| c.missing(&key("actuator.natural_frequency")))?;
            let z = a
                .damping
                .ok_or_else(|| c.missing(&key("actuator.damping")))?;
            let w = c.positive(&key("actuator.natural_frequency"), w)?;
            let w = c.within(&key("actuator.natural_frequency"), w, 1e-3, 1e6)?;
            let z = c.positive(&key("actuator.damping"), z)?;
            let z = c.within(&key("actuator.damping"), z, 1e-3, 100.0)?;
            Actuator::SecondOrder {
                natural_frequency_rad_s: w,
                damping: z,
            }
        }
    })
}

/// The channels of the open model a law can read: its outputs, and its coordinates and their
/// rates where the model shows them. Returns every channel name and the sensor outputs.
pub(crate) fn sensor_catalogue(open: &MatrixModel) -> (Vec<String>, Vec<OutputDef>) {
    let n = open.dofs.len();
    let mut sensors: Vec<OutputDef> = Vec::new();
    if open.coordinate_channels {
        for (rate, suffix) in [(false, ""), (true, "_rate")] {
            for (i, d) in open.dofs.iter().enumerate() {
                let mut e = nalgebra::DVector::zeros(n);
                e[i] = 1.0;
                let zero = nalgebra::DVector::zeros(n);
                sensors.push(OutputDef {
                    name: format!("{d}{suffix}"),
                    unit: String::new(),
                    displacement: if rate { zero.clone() } else { e.clone() },
                    velocity: if rate { e } else { zero.clone() },
                    acceleration: zero.clone(),
                    velocity_per_speed: zero,
                    aero: None,
                });
            }
        }
    }
    sensors.extend(open.outputs.iter().cloned());
    let mut names: Vec<String> = sensors.iter().map(|o| o.name.clone()).collect();
    names.extend(open.dofs.iter().cloned());
    names.push("gust".into());
    (names, sensors)
}

type Law = (
    Vec<OutputDef>,
    nalgebra::DMatrix<f64>,
    Option<crate::model::control::Controller>,
);

/// `[control.law]`: kind `gain` (G surfaces x sensors) or `state_space` (A, B, C, D), sensors
/// by name.
fn validate_law(
    c: &Checker,
    law: RawLaw,
    surfaces: usize,
    available: &[OutputDef],
) -> Result<Law, ScenarioError> {
    let state_space = law_kind(c, &law)?;
    let sensors = law_sensors(c, law.sensors.as_deref(), available)?;
    let delay = law_delay(c, &law)?;
    let (sensors, gain, controller) = if state_space {
        state_space_law(c, law, surfaces, sensors)?
    } else {
        gain_law(c, law.gain, surfaces, sensors)?
    };
    let Some((tau, order)) = delay else {
        return Ok((sensors, gain, controller));
    };
    let states = controller.as_ref().map_or(0, |k| k.a.nrows()) + sensors.len() * order;
    if states > MAX_LAW_STATES {
        return Err(c.invalid(
            "control.law.delay_order",
            &format!(
                "at most {MAX_LAW_STATES} law states in all (the law's own and `delay_order` per sensor)"
            ),
            format!("{states} states"),
        ));
    }
    let (gain, ctl) = crate::model::control::delay_law(&gain, controller.as_ref(), tau, order);
    Ok((sensors, gain, Some(ctl)))
}

/// `control.law.delay` [s] and `control.law.delay_order`: Some((tau, n)) for a delay, None
/// for none (delay absent or 0).
fn law_delay(c: &Checker, law: &RawLaw) -> Result<Option<(f64, usize)>, ScenarioError> {
    let order = law.delay_order.unwrap_or(2);
    if !DELAY_ORDERS.contains(&order) {
        return Err(c.invalid(
            "control.law.delay_order",
            &format!(
                "an integer from {} to {} (the Pade approximant's order)",
                DELAY_ORDERS.start(),
                DELAY_ORDERS.end()
            ),
            order,
        ));
    }
    let Some(tau) = law.delay else {
        return Ok(None);
    };
    let tau = c.non_negative("control.law.delay", tau)?;
    if tau == 0.0 {
        return Ok(None);
    }
    let (lo, hi) = DELAY_RANGE_S;
    if !(lo..=hi).contains(&tau) {
        return Err(c.invalid(
            "control.law.delay",
            &format!("0, or a delay from {lo:e} to {hi} s"),
            tau,
        ));
    }
    Ok(Some((tau, order as usize)))
}

/// The surfaces with first-order actuators folded into the law ([`crate::model::control::first_order_law`]):
/// the law as flown, and each such surface's state in `surfaces`.
fn first_order_actuators(
    c: &Checker,
    surfaces: &mut [Surface],
    gain: nalgebra::DMatrix<f64>,
    controller: Option<crate::model::control::Controller>,
) -> Result<
    (
        nalgebra::DMatrix<f64>,
        Option<crate::model::control::Controller>,
    ),
    ScenarioError,
> {
    let first: Vec<(usize, f64)> = surfaces
        .iter()
        .enumerate()
        .filter_map(|(i, s)| match s.actuator {
            Actuator::FirstOrder { time_constant_s } => Some((i, time_constant_s)),
            _ => None,
        })
        .collect();
    if first.is_empty() {
        return Ok((gain, controller));
    }
    let states = controller.as_ref().map_or(0, |k| k.a.nrows()) + first.len();
    if states > MAX_LAW_STATES {
        return Err(c.invalid(
            &format!("control.surface[{}].actuator.time_constant", first[0].0),
            &format!(
                "at most {MAX_LAW_STATES} law states in all (the law's own, its delay filters' and one per first-order actuator)"
            ),
            format!("{states} states"),
        ));
    }
    let (gain, ctl, lag) =
        crate::model::control::first_order_law(&gain, controller.as_ref(), &first);
    for (s, l) in surfaces.iter_mut().zip(lag) {
        s.lag_state = l;
    }
    Ok((gain, Some(ctl)))
}

/// `control.law.kind`, true for `state_space`, and no key of the other kind.
fn law_kind(c: &Checker, law: &RawLaw) -> Result<bool, ScenarioError> {
    let state_space = match law.kind.as_str() {
        "gain" => false,
        "state_space" => true,
        other => {
            return Err(c.invalid(
                "control.law.kind",
                "\"gain\" (u = -G y) or \"state_space\" (x' = A x + B y, u = -(C x + D y))",
                format!("\"{other}\""),
            ));
        }
    };
    let keys = [
        ("gain", law.gain.is_some()),
        ("A", law.a.is_some()),
        ("B", law.b.is_some()),
        ("C", law.c.is_some()),
        ("D", law.d.is_some()),
    ];
    for (k, given) in keys {
        if given && (k == "gain") == state_space {
            return Err(c.invalid(
                &format!("control.law.{k}"),
                if state_space {
                    "A, B, C and D for a state_space law (no gain)"
                } else {
                    "gain for a gain law (A, B, C, D belong to kind = \"state_space\")"
                },
                "the key given",
            ));
        }
    }
    Ok(state_space)
}

/// `control.law.sensors`: 1 to MAX_SENSORS distinct channels of the open model, by name.
fn law_sensors(
    c: &Checker,
    names: Option<&[String]>,
    available: &[OutputDef],
) -> Result<Vec<OutputDef>, ScenarioError> {
    let names = names.ok_or_else(|| c.missing("control.law.sensors"))?;
    if names.is_empty() || names.len() > MAX_SENSORS {
        return Err(c.invalid(
            "control.law.sensors",
            &format!("1 to {MAX_SENSORS} channel names"),
            names.len(),
        ));
    }
    let mut sensors = Vec::with_capacity(names.len());
    for (k, name) in names.iter().enumerate() {
        let Some(o) = available.iter().find(|o| o.name == *name) else {
            let list: Vec<&str> = available.iter().map(|o| o.name.as_str()).collect();
            return Err(c.invalid(
                &format!("control.law.sensors[{k}]"),
                &crate::error::clip(&format!(
                    "a channel of the open-loop model ({})",
                    list.join(", ")
                )),
                format!("\"{name}\""),
            ));
        };
        if names[..k].contains(name) {
            return Err(c.invalid(
                &format!("control.law.sensors[{k}]"),
                "distinct sensors",
                format!("\"{name}\" twice"),
            ));
        }
        sensors.push(o.clone());
    }
    Ok(sensors)
}

/// A `state_space` law's A, B, C and D, sized by its states, the surfaces and the sensors.
fn state_space_law(
    c: &Checker,
    law: RawLaw,
    surfaces: usize,
    sensors: Vec<OutputDef>,
) -> Result<Law, ScenarioError> {
    let ns = sensors.len();
    let nc = law.a.as_ref().map_or(0, |a| a.len());
    if nc == 0 || nc > MAX_CONTROLLER_STATES {
        return Err(c.invalid(
            "control.law.A",
            &format!("a square matrix of 1 to {MAX_CONTROLLER_STATES} states"),
            format!("{nc} rows"),
        ));
    }
    let a = law_matrix(c, "A", law.a, nc, nc, "one per state")?;
    let b = law_matrix(
        c,
        "B",
        law.b,
        nc,
        ns,
        "one per state, one column per sensor",
    )?;
    let cm = law_matrix(
        c,
        "C",
        law.c,
        surfaces,
        nc,
        "one per surface, one column per state",
    )?;
    let d = law_matrix(
        c,
        "D",
        law.d,
        surfaces,
        ns,
        "one per surface, one column per sensor",
    )?;
    Ok((
        sensors,
        d,
        Some(crate::model::control::Controller {
            inertia: nalgebra::DVector::from_element(nc, 1.0),
            a,
            b,
            c: cm,
        }),
    ))
}

/// A `gain` law's G, one row per surface and one column per sensor.
fn gain_law(
    c: &Checker,
    raw_gain: Option<Vec<Vec<f64>>>,
    surfaces: usize,
    sensors: Vec<OutputDef>,
) -> Result<Law, ScenarioError> {
    let rows = raw_gain.ok_or_else(|| c.missing("control.law.gain"))?;
    if rows.len() != surfaces {
        return Err(c.invalid(
            "control.law.gain",
            &format!("{surfaces} row(s), one per surface"),
            format!("{} rows", rows.len()),
        ));
    }
    let mut gain = nalgebra::DMatrix::zeros(surfaces, sensors.len());
    for (i, row) in rows.iter().enumerate() {
        if row.len() != sensors.len() {
            return Err(c.invalid(
                &format!("control.law.gain[{i}]"),
                &format!("{} number(s), one per sensor", sensors.len()),
                format!("{} numbers", row.len()),
            ));
        }
        for (k, g) in row.iter().enumerate() {
            gain[(i, k)] = c.finite(&format!("control.law.gain[{i}][{k}]"), *g)?;
        }
    }
    Ok((sensors, gain, None))
}

#[cfg(test)]
mod tests {
    use super::unit_factor;

    #[test]
    fn val_degrees_convert_to_radians_and_back() {
        let f = unit_factor("deg", "rad").unwrap();
        assert!((f - std::f64::consts::PI / 180.0).abs() < 1e-18);
        assert!((unit_factor("rad", "deg").unwrap() * f - 1.0).abs() < 1e-15);
        assert_eq!(unit_factor("mm", "mm"), Some(1.0));
        assert_eq!(unit_factor("mm", "rad"), None);
    }
}
