//! Bode and Nyquist figures of the return ratios of a margins study (`flexfly margins --bode`,
//! `--nyquist`): one curve per surface and speed, coloured by speed.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::*;
use super::{Res, check_path, e2s};
use crate::analysis::margins::{MarginPoint, MarginStudy};
use crate::eigen::C64;
use crate::error::Error;

/// Most speeds named in a legend; the others are drawn in the colours between them.
const LEGEND_SPEEDS: usize = 6;

/// The study's curves: per point, its colour, whether it is a later surface (dashed), its
/// legend label (or None) and its (omega [rad/s], L) samples.
struct Curves<'a> {
    points: Vec<(&'a MarginPoint, RGBColor, bool, Option<String>)>,
}

impl<'a> Curves<'a> {
    fn of(s: &'a MarginStudy) -> Result<Self, Error> {
        let r = s.reference_speed.unwrap_or(1.0);
        let mut speeds: Vec<f64> = Vec::new();
        let mut surfaces: Vec<&str> = Vec::new();
        for p in &s.points {
            if !speeds.contains(&p.margins.speed) {
                speeds.push(p.margins.speed);
            }
            if !surfaces.contains(&p.margins.surface.as_str()) {
                surfaces.push(&p.margins.surface);
            }
        }
        let n = speeds.len();
        // The speeds a legend names: evenly spread, first and last among them.
        let named: Vec<usize> = if n <= LEGEND_SPEEDS {
            (0..n).collect()
        } else {
            (0..LEGEND_SPEEDS)
                .map(|k| (k * (n - 1) + (LEGEND_SPEEDS - 1) / 2) / (LEGEND_SPEEDS - 1))
                .collect()
        };
        let speed_text = |v: f64| match s.reference_speed {
            Some(_) => format!("V/{} = {:.3}", s.reference_symbol, v / r),
            None => format!("V = {:.1} {}", v, s.speed_unit),
        };
        let mut points = Vec::with_capacity(s.points.len());
        for p in &s.points {
            if p.margins.response.is_none() {
                return Err(Error::Output(
                    "the margins study has no frequency responses (MarginOptions::keep_response)"
                        .into(),
                ));
            }
            let i = speeds
                .iter()
                .position(|v| *v == p.margins.speed)
                .unwrap_or(0);
            let j = surfaces
                .iter()
                .position(|x| *x == p.margins.surface)
                .unwrap_or(0);
            let label = (named.contains(&i)).then(|| {
                if surfaces.len() > 1 {
                    format!("{}, {}", p.margins.surface, speed_text(p.margins.speed))
                } else {
                    speed_text(p.margins.speed)
                }
            });
            points.push((p, sequential(i, n), j > 0, label));
        }
        Ok(Curves { points })
    }
}

fn response(p: &MarginPoint) -> &[(f64, C64)] {
    p.margins.response.as_deref().unwrap_or(&[])
}

/// The phase of `l` [deg] along the frequencies, unwrapped (no jump over 180 deg), and
/// shifted by whole turns so that it starts in (-180, 180].
fn unwrapped_phase(l: &[(f64, C64)]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(l.len());
    for (_, z) in l {
        let a = z.arg().to_degrees();
        let p = match out.last() {
            Some(prev) => a + 360.0 * ((prev - a) / 360.0).round(),
            None => a,
        };
        out.push(p);
    }
    out
}

/// `flexfly margins --bode`: |L| [dB] and the unwrapped arg L [deg] against omega (log axis)
/// for every surface and speed of the study, 0 dB and the -180 deg (+- turns) lines marked.
pub fn bode(s: &MarginStudy, title: &str, path: &Path) -> Result<(), Error> {
    let curves = Curves::of(s)?;
    render!(path, (1000, 860), |root| bode_chart(&root, &curves, title))
}

fn bode_chart<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Curves, title: &str) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root.titled(title, (FONT, TITLE)).map_err(e2s)?;
    let panels = root.split_evenly((2, 1));
    let all = || c.points.iter().flat_map(|(p, ..)| response(p).iter());
    let (w0, w1) = all().fold((f64::INFINITY, 0.0f64), |(a, b), (w, _)| {
        (a.min(*w), b.max(*w))
    });
    if !(w0 > 0.0 && w1 > w0) {
        return Err("no frequencies to draw".into());
    }
    let db = |z: &C64| 20.0 * z.norm().log10();
    let (m0, m1) = all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (_, z)| {
        let d = db(z).clamp(-200.0, 200.0);
        (a.min(d), b.max(d))
    });
    let phases: Vec<Vec<f64>> = c
        .points
        .iter()
        .map(|(p, ..)| unwrapped_phase(response(p)))
        .collect();
    let (p0, p1) = phases
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    for (k, panel) in panels.iter().enumerate() {
        let magnitude = k == 0;
        let (lo, hi) = if magnitude {
            super::pad(m0.min(-10.0), m1.max(10.0), 0.04)
        } else {
            super::pad(p0.min(-200.0), p1.max(0.0), 0.04)
        };
        let mut chart = ChartBuilder::on(panel)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d((w0..w1).log_scale(), lo..hi)
            .map_err(e2s)?;
        chart
            .configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc("ω [rad/s]")
            .y_desc(if magnitude { "|L| [dB]" } else { "arg L [deg]" })
            .label_style((FONT, TICK))
            .axis_desc_style((FONT, AXIS_DESC))
            .draw()
            .map_err(e2s)?;
        // The lines a margin is measured from: 0 dB; -180 deg and the turns from it.
        let marks: Vec<f64> = if magnitude {
            vec![0.0]
        } else {
            let first = ((lo + 180.0) / 360.0).ceil() as i64;
            let last = ((hi + 180.0) / 360.0).floor() as i64;
            (first..=last).map(|t| 360.0 * t as f64 - 180.0).collect()
        };
        for y in marks {
            chart
                .draw_series(LineSeries::new(
                    vec![(w0, y), (w1, y)],
                    BLACK.stroke_width(1),
                ))
                .map_err(e2s)?;
        }
        for ((p, colour, dashed, label), phase) in c.points.iter().zip(&phases) {
            let pts: Vec<(f64, f64)> = response(p)
                .iter()
                .zip(phase)
                .map(|((w, z), ph)| (*w, if magnitude { db(z).clamp(lo, hi) } else { *ph }))
                .collect();
            let key = label.as_deref().filter(|_| magnitude);
            draw_curve(&mut chart, pts, colour.stroke_width(2), *dashed, key)?;
        }
        if magnitude {
            draw_legend_at(&mut chart, SeriesLabelPosition::LowerLeft, LEGEND)?;
        }
    }
    Ok(())
}

/// A curve, dashed (a later surface) or solid, keyed in the legend as `key` if given.
fn draw_curve<'a, DB: DrawingBackend + 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    pts: Vec<(f64, f64)>,
    style: ShapeStyle,
    dashed: bool,
    key: Option<&str>,
) -> Res {
    if dashed {
        let drawn = chart
            .draw_series(DashedLineSeries::new(pts, 9, 5, style))
            .map_err(e2s)?;
        if let Some(l) = key {
            drawn.label(l).legend(dash_key(style));
        }
    } else {
        let drawn = chart
            .draw_series(LineSeries::new(pts, style))
            .map_err(e2s)?;
        if let Some(l) = key {
            drawn.label(l).legend(line_key(style));
        }
    }
    Ok(())
}

/// The Nyquist window: Re L in [-3, 1.5], Im L in [-2.25, 2.25] (equal scales on the square
/// plot), where the margins are read.
const NYQUIST_RE: (f64, f64) = (-3.0, 1.5);
const NYQUIST_IM: (f64, f64) = (-2.25, 2.25);

/// `flexfly margins --nyquist`: L(j omega) in the complex plane near -1 for every surface and
/// speed (omega > 0 solid, its mirror omega < 0 faint), the unit circle dotted and -1 marked.
/// Curves leave the window where |L| is large; they are cut there, not clamped.
pub fn nyquist(s: &MarginStudy, title: &str, path: &Path) -> Result<(), Error> {
    let curves = Curves::of(s)?;
    render!(path, (900, 960), |root| nyquist_chart(
        &root, &curves, title
    ))
}

/// The runs of consecutive points inside the Nyquist window.
fn inside_runs(pts: impl Iterator<Item = (f64, f64)>) -> Vec<Vec<(f64, f64)>> {
    let inside = |(x, y): (f64, f64)| {
        (NYQUIST_RE.0..=NYQUIST_RE.1).contains(&x) && (NYQUIST_IM.0..=NYQUIST_IM.1).contains(&y)
    };
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in pts {
        if inside(p) {
            runs.last_mut().expect("a run").push(p);
        } else if !runs.last().expect("a run").is_empty() {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() >= 2);
    runs
}

fn nyquist_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: &Curves,
    title: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root.titled(title, (FONT, TITLE)).map_err(e2s)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(NYQUIST_RE.0..NYQUIST_RE.1, NYQUIST_IM.0..NYQUIST_IM.1)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("Re L")
        .y_desc("Im L")
        .label_style((FONT, TICK))
        .axis_desc_style((FONT, AXIS_DESC))
        .draw()
        .map_err(e2s)?;
    let circle: Vec<(f64, f64)> = (0..=360)
        .map(|k| {
            let t = (k as f64).to_radians();
            (t.cos(), t.sin())
        })
        .collect();
    chart
        .draw_series(DashedLineSeries::new(circle, 3, 4, GREY.stroke_width(1)))
        .map_err(e2s)?
        .label("|L| = 1")
        .legend(dash_key(GREY.stroke_width(1)));
    for ((p, colour, dashed, label), mirror) in c
        .points
        .iter()
        .flat_map(|x| [(x, true), (x, false)])
        .map(|(x, m)| ((x.0, x.1, x.2, &x.3), m))
    {
        let sign = if mirror { -1.0 } else { 1.0 };
        let runs = inside_runs(response(p).iter().map(|(_, z)| (z.re, sign * z.im)));
        let style = if mirror {
            colour.mix(0.3).stroke_width(1)
        } else {
            colour.stroke_width(2)
        };
        for (k, run) in runs.into_iter().enumerate() {
            let key = label.as_deref().filter(|_| !mirror && k == 0);
            draw_curve(&mut chart, run, style, dashed, key)?;
        }
    }
    chart
        .draw_series(std::iter::once(Cross::new(
            (-1.0, 0.0),
            7,
            PITCH.stroke_width(3),
        )))
        .map_err(e2s)?
        .label("-1")
        .legend(|(x, y)| Cross::new((x + 12, y), 6, PITCH.stroke_width(3)));
    draw_legend_at(&mut chart, SeriesLabelPosition::UpperLeft, LEGEND)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regress_phase_is_unwrapped_and_cut_runs_stay_inside() {
        // A phase falling through -180 deg keeps falling instead of jumping to +180.
        let l: Vec<(f64, C64)> = [170.0f64, 179.0, -179.0, -170.0]
            .iter()
            .map(|d| (1.0, C64::from_polar(1.0, (-d).to_radians())))
            .collect();
        let p = unwrapped_phase(&l);
        assert!(p.windows(2).all(|w| w[1] < w[0]), "{p:?}");
        assert!((p[3] - (-190.0)).abs() < 1e-9, "{p:?}");
        // A curve leaving the window is cut into the runs inside it.
        let runs =
            inside_runs([(0.0, 0.0), (0.5, 0.0), (9.0, 0.0), (0.2, 0.1), (0.3, 0.1)].into_iter());
        assert_eq!(
            runs,
            vec![vec![(0.0, 0.0), (0.5, 0.0)], vec![(0.2, 0.1), (0.3, 0.1)]]
        );
    }
}
