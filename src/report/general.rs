//! Text, JSON and CSV of the general analyses (any model): modes, locus, stability.

use std::fmt::Write as _;
use std::path::Path;

use serde_json::{Value, json};

use crate::analysis::general::{LocusPoint, Root, RootKind, Stability};
use crate::eigen::C64;
use crate::error::Error;
use crate::model::Aeroelastic;

fn kind_name(k: RootKind) -> &'static str {
    match k {
        RootKind::Mode => "mode",
        RootKind::Lag => "lag",
        RootKind::Zero => "rigid",
    }
}

fn root_json(r: &Root, dofs: &[String]) -> Value {
    json!({
        "label": r.label,
        "kind": kind_name(r.kind),
        "re": r.lambda.re,
        "im": r.lambda.im,
        "frequency": r.natural_frequency(),
        "damping_ratio": r.damping_ratio(),
        "shape": r.shape.iter().zip(dofs).map(|(c, d)| json!({"dof": d, "re": c.re, "im": c.im})).collect::<Vec<_>>(),
    })
}

fn speed_text(model: &dyn Aeroelastic, v: f64) -> String {
    match model.reference_speed() {
        Some(r) => format!(
            "V = {v:.2} {u} = {:.4} {n} ({n} = {r:.2} {u}{})",
            v / r,
            if model.reference_speed_derived() {
                ", derived"
            } else {
                ""
            },
            u = model.units().speed(),
            n = model.reference_symbol(),
        ),
        None => format!("V = {v:.2} {}", model.units().speed()),
    }
}

/// `uncoupled`: the paper aircraft's uncoupled modes (empty for other models).
pub fn modes_json(
    model: &dyn Aeroelastic,
    v: f64,
    rho: f64,
    roots: &[Root],
    uncoupled: &[(String, C64)],
) -> Value {
    // M, B, K of M xi'' + B xi' + K xi = F at this speed and density (structure plus the
    // quasi-steady aerodynamics; lag terms are not in them), rows of the DOFs.
    let so = model.second_order(&crate::model::FlightPoint {
        speed: v,
        density: rho,
    });
    let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..m.nrows())
            .map(|i| m.row(i).iter().copied().collect())
            .collect()
    };
    let mut j = json!({
        "model": model.name(),
        "speed": v,
        "speed_ratio": model.reference_speed().map(|r| v / r),
        "density": rho,
        "units": model.units(),
        "dofs": model.dofs(),
        "eigenvalues": roots.iter().map(|r| root_json(r, model.dofs())).collect::<Vec<_>>(),
        "M": rows(&so.m),
        "B": rows(&so.c),
        "K": rows(&so.k),
    });
    if !uncoupled.is_empty() {
        j["uncoupled"] = json!(
            uncoupled
                .iter()
                .map(|(l, z)| json!({"label": l, "re": z.re, "im": z.im}))
                .collect::<Vec<_>>()
        );
    }
    j
}

/// `uncoupled`: the paper aircraft's uncoupled modes (empty for other models).
pub fn modes_text(
    model: &dyn Aeroelastic,
    v: f64,
    roots: &[Root],
    uncoupled: &[(String, C64)],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}: {}", model.name(), speed_text(model, v));
    // Labels as wide as the longest ("canard actuator#2"), at least the 14 of the paper's.
    let w = roots
        .iter()
        .map(|r| r.label.len())
        .max()
        .unwrap_or(0)
        .max(14);
    let _ = writeln!(
        s,
        "\n{:<w$} {:>6} {:>13} {:>13} {:>10} {:>9} {:>9}",
        "mode", "kind", "Re [1/s]", "Im [rad/s]", "f [Hz]", "zeta", "stable"
    );
    for r in roots {
        let _ = writeln!(
            s,
            "{:<w$} {:>6} {:>13.6} {:>13.6} {:>10.4} {:>9.4} {:>9}",
            r.label,
            kind_name(r.kind),
            r.lambda.re,
            r.lambda.im,
            r.lambda.im.abs() / (2.0 * std::f64::consts::PI),
            r.damping_ratio(),
            if r.kind == RootKind::Zero {
                "neutral"
            } else if r.lambda.re > 0.0 {
                "NO"
            } else {
                "yes"
            }
        );
    }
    let dofs = model.dofs();
    let shown = dofs.len().min(6);
    let _ = writeln!(
        s,
        "\nmode shapes (magnitude @ phase, first {shown} of {} coordinates):",
        dofs.len()
    );
    let _ = write!(s, "{:<w$} {:>11}", "mode", "Im [rad/s]");
    for d in &dofs[..shown] {
        let _ = write!(s, " {:>20}", d);
    }
    let _ = writeln!(s);
    for r in roots
        .iter()
        .filter(|r| r.kind == RootKind::Mode && r.lambda.im >= 0.0)
    {
        let _ = write!(s, "{:<w$} {:>11.4}", r.label, r.lambda.im);
        for c in &r.shape[..shown] {
            let _ = write!(
                s,
                " {:>20}",
                format!("{:.4} @ {:+7.1} deg", c.norm(), c.arg().to_degrees())
            );
        }
        let _ = writeln!(s);
    }
    if !uncoupled.is_empty() {
        let _ = writeln!(s, "\nuncoupled modes (the paper's dashed loci):");
        for (l, z) in uncoupled {
            let _ = writeln!(s, "  {l:<8} {:>10.5} {:+10.5}i", z.re, z.im);
        }
    }
    s
}

/// What a derived reference speed is, in one line.
pub fn derived_reference_text(v_ref: f64, unit: &str) -> String {
    format!(
        "V_ref = {v_ref:.2} {unit}, derived from the model (it has no reference_speed): the speed at \
         which the aerodynamic stiffness q A0 matches the structural stiffness K on the flexible \
         DOFs (q = 1 / max|eig(K^-1 A0)|); speed ratios and the default ranges refer to it"
    )
}

pub fn stability_text(st: &Stability, model: &dyn Aeroelastic) -> String {
    let mut s = String::new();
    let u = model.units().speed();
    let _ = writeln!(
        s,
        "{}: searched V = {:.2} .. {:.2} {u}, rho = {} {}, {} neutral rigid-body root(s)",
        st.model,
        st.searched[0],
        st.searched[1],
        st.density,
        model.units().density(),
        st.zero_roots
    );
    if let (true, Some(r)) = (st.reference_speed_derived, st.reference_speed) {
        let _ = writeln!(s, "{}", derived_reference_text(r, u));
    }
    if let Some(p) = &st.paper {
        let _ = writeln!(
            s,
            "the paper aircraft: V_ref = V_DC = {:.2} {u}, the cantilever wing's divergence speed",
            p.v_dc
        );
    }
    stability_crossings(&mut s, st, model);
    stability_paper(&mut s, st, u);
    let _ = writeln!(s, "\n{}", st.summary);
    s
}

/// The flutter and divergence crossings, each with its speed ratio where the model has one.
fn stability_crossings(s: &mut String, st: &Stability, model: &dyn Aeroelastic) {
    let u = model.units().speed();
    let name = model.reference_symbol();
    let ratio = |r: Option<f64>| r.map_or(String::new(), |r| format!(" ({r:.6} {name})"));
    for f in &st.flutter {
        // The paper's own k is on the streamwise semichord, and its Fig. 6 is omega / omega_0.
        let paper = st.paper.as_ref().map_or(String::new(), |p| {
            format!(
                " ({:.4} on the streamwise semichord), omega/omega_0 = {:.4}",
                f.reduced_frequency * p.sweep_cosine,
                f.frequency / p.bending_frequency
            )
        });
        let _ = writeln!(
            s,
            "flutter {}: V = {:.4} {u}{}, omega = {:.4} rad/s ({:.4} Hz), k = {:.5}{paper}, mode {}",
            if f.onset {
                "onset"
            } else {
                "end (restabilizes)"
            },
            f.speed,
            ratio(f.speed_ratio),
            f.frequency,
            f.frequency_hz,
            f.reduced_frequency,
            f.mode
        );
    }
    for d in &st.divergence {
        let _ = writeln!(
            s,
            "divergence {}: V = {:.4} {u}{}",
            if d.onset { "onset" } else { "end" },
            d.speed,
            ratio(d.speed_ratio)
        );
    }
    if st.flutter.is_empty() && st.divergence.is_empty() {
        let _ = writeln!(s, "no flutter or divergence crossing");
    }
}

/// The paper aircraft's static divergence and rigid-aircraft static margin.
fn stability_paper(s: &mut String, st: &Stability, u: &str) {
    if let Some(p) = &st.paper {
        match p.divergence_static_ratio {
            Some(r) => {
                _ = writeln!(
                    s,
                    "static aircraft divergence, Eq. (4): V_DA/V_DC = {r:.4} ({:.1} {u})",
                    r * p.v_dc
                )
            }
            None => {
                _ = writeln!(
                    s,
                    "static aircraft divergence, Eq. (4): none (ratio under the root negative or infinite)"
                )
            }
        }
        let _ = writeln!(
            s,
            "rigid-aircraft static margin: {:+.4} l = {:+.3} wing chords ({})",
            p.static_margin,
            p.static_margin_chord,
            if p.static_margin > 0.0 {
                "stable"
            } else {
                "unstable"
            }
        );
    }
}

pub fn locus_json(model: &dyn Aeroelastic, points: &[LocusPoint]) -> Value {
    json!({
        "model": model.name(),
        "reference_speed": model.reference_speed(),
        "points": points.iter().map(|p| {
            let mut v = json!({
                "speed": p.speed,
                "speed_ratio": model.reference_speed().map(|r| p.speed / r),
                "roots": p.roots.iter().map(|r| json!({"label": r.label, "kind": kind_name(r.kind), "re": r.lambda.re, "im": r.lambda.im})).collect::<Vec<_>>(),
            });
            if !p.uncoupled.is_empty() {
                v["uncoupled"] = json!(p.uncoupled.iter().map(|(l, z)| json!({"label": l, "re": z.re, "im": z.im})).collect::<Vec<_>>());
            }
            v
        }).collect::<Vec<_>>(),
    })
}

/// One line per speed: each oscillatory mode (upper half-plane) by label.
pub fn locus_text(model: &dyn Aeroelastic, points: &[LocusPoint]) -> String {
    let mut s = String::new();
    let labels = crate::analysis::general::mode_labels(points);
    let _ = write!(s, "{:>12}", format!("V [{}]", model.units().speed()));
    let reference = model.reference_speed();
    if reference.is_some() {
        let _ = write!(s, " {:>9}", format!("V/{}", model.reference_symbol()));
    }
    for l in &labels {
        let _ = write!(s, " {:>24}", format!("{l} (+)"));
    }
    let _ = writeln!(s);
    for p in points {
        let _ = write!(s, "{:>12.3}", p.speed);
        if let Some(r) = reference {
            let _ = write!(s, " {:>9.4}", p.speed / r);
        }
        for l in &labels {
            let r = p
                .roots
                .iter()
                .filter(|r| &r.label == l && r.lambda.im > 0.0)
                .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im));
            let _ = write!(
                s,
                " {:>24}",
                r.map_or("-".to_string(), |r| format!(
                    "{:.4} {:+.4}i",
                    r.lambda.re, r.lambda.im
                ))
            );
        }
        let _ = writeln!(s);
    }
    s
}

/// The locus as CSV: one row per speed and root (speed, speed_ratio, label, kind, re, im).
pub fn locus_csv(model: &dyn Aeroelastic, points: &[LocusPoint], path: &Path) -> Result<(), Error> {
    crate::io::write_atomic(path, |w| {
        writeln!(
            w,
            "speed_{},speed_ratio,label,kind,re,im",
            model.units().speed_tag()
        )?;
        let mut buf = zmij::Buffer::new();
        for p in points {
            let ratio = model.reference_speed().map_or(String::new(), |r| {
                crate::io::fmt_f64(&mut buf, p.speed / r).to_string()
            });
            let speed = crate::io::fmt_f64(&mut buf, p.speed).to_string();
            let rows = p
                .roots
                .iter()
                .map(|r| (&r.label, kind_name(r.kind), r.lambda));
            // The paper aircraft's uncoupled modes as rows of kind `uncoupled`.
            let uncoupled = p.uncoupled.iter().map(|(l, z)| (l, "uncoupled", *z));
            for (label, kind, z) in rows.chain(uncoupled) {
                let re = crate::io::fmt_f64(&mut buf, z.re).to_string();
                let im = crate::io::fmt_f64(&mut buf, z.im).to_string();
                writeln!(w, "{speed},{ratio},{label},{kind},{re},{im}")?;
            }
        }
        Ok(())
    })
}
