//! Figures as PNG or SVG (the only module that uses `plotters`): root locus, sweeps and maps,
//! mode shapes and simulated time histories, in the paper's style.

use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::analysis::general::Stability;
use crate::eigen::C64;
use crate::error::Error;
use crate::observe::Observer;
use crate::simulate::SimReport;
use crate::stability::Critical;
use crate::sweep::SweepResult;

pub mod style;
use style::*;
// The palette's green, not plotters' pure (0, 255, 0).
use style::GREEN;

/// Checks that `path` ends in .png or .svg (before any work is done).
pub fn check_path(path: &Path) -> Result<(), Error> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png" | "svg") => Ok(()),
        _ => Err(Error::FigureFormat {
            path: path.to_path_buf(),
        }),
    }
}

type Res = Result<(), String>;

fn e2s<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Draws with `$body` (a generic function of the drawing area) into a temporary file beside
/// `$path` with the same extension, then moves it into place: never a half-written figure.
macro_rules! render {
    ($path:expr, $size:expr, |$root:ident| $body:expr) => {{
        let path: &Path = $path;
        check_path(path)?;
        register_font();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("png")
            .to_ascii_lowercase();
        let tmp = crate::io::temp_beside(path, &format!(".{ext}"))?;
        let tp = tmp.path().to_path_buf();
        let res: Res = if ext == "svg" {
            let $root = SVGBackend::new(&tp, $size).into_drawing_area();
            $body.and_then(|_| $root.present().map_err(e2s))
        } else {
            let $root = BitMapBackend::new(&tp, $size).into_drawing_area();
            $body.and_then(|_| $root.present().map_err(e2s))
        };
        res.map_err(|e| Error::Output(format!("cannot draw {}: {e}", path.display())))?;
        crate::io::persist(tmp.into_temp_path(), path)
    }};
}

mod loop_response;
pub use loop_response::{bode, nyquist};

fn pad(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    // No finite data (every point failed): any range will do, the plot shows nothing.
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return (0.0, 1.0);
    }
    let (lo, hi) = if (hi - lo).abs() < 1e-12 {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo, hi)
    };
    let d = (hi - lo) * frac;
    (lo - d, hi + d)
}

/// f64 on both axes: every figure's coordinates.
type Xy =
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>;
type Chart<'a, DB> = ChartContext<'a, DB, Xy>;
/// A chart with a second vertical axis on the right.
type DualChart<'a, DB> = plotters::chart::DualCoordChartContext<'a, DB, Xy, Xy>;

// ---------------------------------------------------------------------------------------------
// Root locus (Figs. 3, 5, 9)
// ---------------------------------------------------------------------------------------------

/// The frame every root-locus figure shares: an s-plane chart (Re, Im) over `x` and `y` with
/// its axis labels and the imaginary axis drawn.
fn s_plane<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    caption: u32,
    x: (f64, f64),
    y: (f64, f64),
) -> Result<Chart<'a, DB>, String> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, caption))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("Re(s) = σ [1/s]")
        .y_desc("Im(s) = ω [rad/s]")
        .label_style((FONT, 16))
        .axis_desc_style((FONT, 18))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(e2s)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(0.0, y.0), (0.0, y.1)],
            BLACK.stroke_width(1),
        )))
        .map_err(e2s)?;
    Ok(chart)
}

/// The vertical pixels of an s-plane figure outside its plotting area: margins (2 x 16), the
/// x label area (48) and the caption (about 30).
const S_PLANE_FRAME_PX: i32 = 2 * 16 + 48 + 30;

/// The s-plane extent of roots in the upper half-plane: Re padded by 5 % around them and the
/// imaginary axis, and the top of Im (8 % above the highest root, + 1 rad/s).
fn upper_half_extent(all: &[C64]) -> ((f64, f64), f64) {
    let x = pad(
        all.iter()
            .map(|z| z.re)
            .fold(f64::INFINITY, f64::min)
            .min(0.0),
        all.iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max)
            .max(0.0),
        0.05,
    );
    let y1 = all.iter().map(|z| z.im).fold(0.0, f64::max) * 1.08 + 1.0;
    (x, y1)
}

/// The flutter onset on the imaginary axis, a cross at `frequency`.
fn draw_onset<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    frequency: f64,
    label: String,
) -> Res {
    let label = keys.add(label, &[(0.0, frequency)]);
    chart
        .draw_series(std::iter::once(Cross::new(
            (0.0, frequency),
            9,
            BLACK.stroke_width(3),
        )))
        .map_err(e2s)?
        .label(label)
        .legend(|(x, y)| Cross::new((x + 12, y), 6, BLACK.stroke_width(2)));
    Ok(())
}

/// The root locus (the paper's Figs. 3, 5, 9 for the paper aircraft): each labelled oscillatory
/// root (upper half-plane) as a path over speed, the paper aircraft's uncoupled modes dashed,
/// real roots as small points, marks every 0.2 of the reference speed, the flutter onset.
pub fn locus_general(
    points: &[crate::analysis::general::LocusPoint],
    stability: Option<&crate::analysis::general::Stability>,
    title: &str,
    speed_unit: &str,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1000, 760), |root| locus_general_chart(
        &root,
        points,
        stability,
        (title, speed_unit)
    ))
}

fn locus_general_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    points: &[crate::analysis::general::LocusPoint],
    stability: Option<&crate::analysis::general::Stability>,
    (title, speed_unit): (&str, &str),
) -> Res {
    use crate::analysis::general::RootKind;
    root.fill(&WHITE).map_err(e2s)?;
    let all: Vec<C64> = points
        .iter()
        .flat_map(|p| {
            p.roots
                .iter()
                .filter(|r| r.kind != RootKind::Zero)
                .map(|r| r.lambda)
        })
        .filter(|z| z.im >= 0.0)
        .collect();
    let (x, y1) = upper_half_extent(&all);
    let mut chart = s_plane(root, title, 20, x, (-0.03 * y1, y1))?;
    let mut keys = Keys::default();
    let labels = draw_mode_paths(&mut chart, &mut keys, points)?;
    draw_uncoupled(&mut chart, &mut keys, points, &labels)?;
    draw_real_roots(&mut chart, &mut keys, points)?;
    if let Some(st) = stability {
        let symbol = st.reference_symbol();
        let marks = match st.reference_speed {
            Some(r) => (r, format!("V/{symbol}")),
            None => (1.0, format!("V [{speed_unit}]")),
        };
        draw_speed_marks(&mut chart, &mut keys, points, &labels, (marks.0, &marks.1))?;
        if let Some(f) = st.first_flutter() {
            let at = match f.speed_ratio {
                Some(r) => format!("{r:.4} {symbol}"),
                None => format!("{:.4} {speed_unit}", f.speed),
            };
            let lbl = format!(
                "flutter onset V = {at}, ω = {:.2} rad/s ({})",
                f.frequency, f.mode
            );
            draw_onset(&mut chart, &mut keys, f.frequency, lbl)?;
        }
    }
    draw_legend(&mut chart, &keys, &[], LEGEND).map(|_| ())
}

/// The colour of mode label `l` among the labels in order of first appearance.
fn label_colour(labels: &[String], l: &str) -> RGBColor {
    let k = labels.iter().position(|x| x == l).unwrap_or(labels.len());
    categorical(k)
}

/// The paper aircraft's uncoupled roots (upper half-plane) dashed, in their label's colour.
fn draw_uncoupled<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    points: &[crate::analysis::general::LocusPoint],
    labels: &[String],
) -> Res {
    let mut names: Vec<&str> = Vec::new();
    for (l, _) in points.iter().flat_map(|p| &p.uncoupled) {
        if !names.contains(&l.as_str()) {
            names.push(l);
        }
    }
    for l in names {
        let c = label_colour(labels, l);
        let pts: Vec<(f64, f64)> = points
            .iter()
            .filter_map(|p| {
                p.uncoupled
                    .iter()
                    .filter(|(x, z)| x == l && z.im >= 0.0)
                    .map(|(_, z)| *z)
                    .max_by(|a, b| a.im.total_cmp(&b.im))
            })
            .map(|z| (z.re, z.im))
            .collect();
        if pts.len() >= 2 {
            let style = c.stroke_width(2);
            let label = keys.add(format!("{l}, uncoupled"), &pts);
            chart
                .draw_series(std::iter::once(DashedPathElement::new(pts, 8, 6, style)))
                .map_err(e2s)?
                .label(label)
                .legend(dash_key(style));
        }
    }
    Ok(())
}

/// A round step for about five marks over `range`: 1, 2, 2.5 or 5 times a power of ten.
pub(crate) fn nice_step(range: f64) -> f64 {
    if !(range.is_finite() && range > 0.0) {
        return 1.0;
    }
    let raw = range / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    // The nearest on a log scale: about five marks, never fewer than three.
    let f = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .min_by(|a: &f64, b: &f64| (a / m).ln().abs().total_cmp(&(b / m).ln().abs()))
        .unwrap_or(1.0);
    f * p
}

/// Where each label's top root is at the round speeds `step` apart (speeds / `scale`, between
/// the computed speeds linearly: the locus' speeds are adaptive, so rarely on a round value),
/// as (root, speed / scale).
fn speed_marks(
    points: &[crate::analysis::general::LocusPoint],
    labels: &[String],
    scale: f64,
    step: f64,
) -> Vec<(C64, f64)> {
    let mut marks = Vec::new();
    for l in labels {
        let path: Vec<(f64, C64)> = points
            .iter()
            .filter_map(|p| {
                p.roots
                    .iter()
                    .filter(|r| &r.label == l && r.lambda.im > 0.0)
                    .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
                    .map(|r| (p.speed / scale, r.lambda))
            })
            .collect();
        for w in path.windows(2) {
            let ((ra, za), (rb, zb)) = (w[0], w[1]);
            if rb <= ra {
                continue;
            }
            let mut q = (ra / step).floor() * step + step;
            while q <= rb + 1e-9 * step {
                if q > ra + 1e-9 * step && q > 0.0 {
                    let f = (q - ra) / (rb - ra);
                    marks.push((za + (zb - za) * f, q));
                }
                q += step;
            }
        }
    }
    marks
}

/// Marks with their speed on each label's top root every round step of the speed (V / V_ref
/// with a reference speed, else V in `unit`), and an open square at each path's lowest speed:
/// the direction of increasing speed reads off the numbers.
fn draw_speed_marks<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    points: &[crate::analysis::general::LocusPoint],
    labels: &[String],
    (scale, name): (f64, &str),
) -> Res {
    let (lo, hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.speed), b.max(p.speed))
    });
    let step = nice_step((hi - lo) / scale);
    let marks = speed_marks(points, labels, scale, step);
    let starts: Vec<(f64, f64)> = labels
        .iter()
        .filter_map(|l| {
            points.iter().find_map(|p| {
                p.roots
                    .iter()
                    .filter(|r| &r.label == l && r.lambda.im > 0.0)
                    .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
                    .map(|r| (r.lambda.re, r.lambda.im))
            })
        })
        .collect();
    for &p in &starts {
        keys.data(&[p]);
    }
    chart
        .draw_series(starts.iter().map(|&p| {
            EmptyElement::at(p) + Rectangle::new([(-5, -5), (5, 5)], BLACK.stroke_width(2))
        }))
        .map_err(e2s)?
        .label(keys.add(format!("lowest speed, {}", tick(&(lo / scale))), &[]))
        .legend(|(x, y)| Rectangle::new([(x + 7, y - 5), (x + 17, y + 5)], BLACK.stroke_width(2)));
    if marks.is_empty() {
        return Ok(());
    }
    // Each mark with its number: the number's box is data the legend must not cover.
    for (z, _) in &marks {
        keys.data(&[(z.re, z.im)]);
    }
    chart
        .draw_series(marks.iter().map(|(z, q)| {
            EmptyElement::at((z.re, z.im))
                + Circle::new((0, 0), 4, BLACK.filled())
                + Text::new(tick(q), (6, -18), (FONT, LEGEND))
        }))
        .map_err(e2s)?
        .label(keys.add(format!("{name} every {}", tick(&step)), &[]))
        .legend(|(x, y)| Circle::new((x + 12, y), 4, BLACK.filled()));
    Ok(())
}

/// Each mode label's highest upper-half-plane root over speed, one colour per label in order of
/// first appearance.
fn draw_mode_paths<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    points: &[crate::analysis::general::LocusPoint],
) -> Result<Vec<String>, String> {
    let labels = crate::analysis::general::mode_labels(points);
    for (k, l) in labels.iter().enumerate() {
        let c = categorical(k);
        let pts: Vec<(f64, f64)> = points
            .iter()
            .filter_map(|p| {
                p.roots
                    .iter()
                    .filter(|r| &r.label == l && r.lambda.im > 0.0)
                    .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
            })
            .map(|r| (r.lambda.re, r.lambda.im))
            .collect();
        if pts.len() >= 2 {
            let label = keys.add(l.clone(), &pts);
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(3)))
                .map_err(e2s)?
                .label(label)
                .legend(line_key(c.stroke_width(3)));
        }
    }
    Ok(labels)
}

/// The real roots (not the zero roots) of every speed as small grey points on the real axis.
fn draw_real_roots<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    points: &[crate::analysis::general::LocusPoint],
) -> Res {
    use crate::analysis::general::RootKind;
    let real: Vec<(f64, f64)> = points
        .iter()
        .flat_map(|p| {
            p.roots
                .iter()
                .filter(|r| r.kind != RootKind::Zero && r.lambda.im == 0.0)
                .map(|r| (r.lambda.re, 0.0))
        })
        .collect();
    if !real.is_empty() {
        let label = keys.add("real roots (all speeds)", &[]);
        for &p in &real {
            keys.data(&[p]);
        }
        chart
            .draw_series(real.into_iter().map(|xy| Circle::new(xy, 2, GREY.filled())))
            .map_err(e2s)?
            .label(label)
            .legend(|(x, y)| Circle::new((x + 12, y), 3, GREY.filled()));
    }
    Ok(())
}

/// `compare --plot`: the quasi-steady locus (solid) and the unsteady lag-state locus (dashed)
/// of the pitch and bending modes in one s-plane, with each theory's flutter point.
pub fn compare_locus(
    qs: &[crate::analysis::general::LocusPoint],
    us: &[crate::analysis::general::LocusPoint],
    cmp: &crate::analysis::compare::Comparison,
    title: &str,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1000, 760), |root| compare_chart(
        &root, qs, us, cmp, title
    ))
}

fn compare_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    qs: &[crate::analysis::general::LocusPoint],
    us: &[crate::analysis::general::LocusPoint],
    cmp: &crate::analysis::compare::Comparison,
    title: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let curves = compare_curves(qs, us);
    let all: Vec<(f64, f64)> = curves
        .iter()
        .flat_map(|c| c.points.iter().copied())
        .collect();
    let (x0, x1) = pad(
        all.iter().map(|z| z.0).fold(0.0, f64::min),
        all.iter().map(|z| z.0).fold(0.0, f64::max),
        0.05,
    );
    // Room above the loci for the legend (its entries are long: no corner of the data is
    // free): the curves, and the flutter rows of the first three theories.
    let entries = curves.iter().filter(|c| c.points.len() >= 2).count()
        + cmp
            .rows
            .iter()
            .take(3)
            .filter(|r| r.flutter_speed_ratio.is_some() && r.flutter_frequency.is_some())
            .count();
    let (_, legend_h) = legend_size(&vec![String::from("x"); entries], LEGEND);
    let plot_h = root.dim_in_pixel().1 as i32 - S_PLANE_FRAME_PX;
    let ymax = all.iter().map(|z| z.1).fold(0.0, f64::max) * 1.04 + 1.0;
    let y1 = headroom(0.0, ymax, legend_h + 12, plot_h);
    let mut chart = s_plane(root, title, 20, (x0, x1), (0.0, y1))?;
    let mut keys = Keys::default();
    for curve in curves {
        draw_compare_curve(&mut chart, &mut keys, curve)?;
    }
    draw_theory_flutter(&mut chart, &mut keys, cmp)?;
    draw_legend(&mut chart, &keys, &[], LEGEND).map(|_| ())
}

/// One curve of the `compare` locus.
struct Curve {
    name: String,
    points: Vec<(f64, f64)>,
    color: RGBColor,
    dashed: bool,
}

/// The upper roots of pitch and bending of both theories (the highest root of each mode label).
fn compare_curves(
    qs: &[crate::analysis::general::LocusPoint],
    us: &[crate::analysis::general::LocusPoint],
) -> Vec<Curve> {
    use crate::analysis::general::RootKind;
    let upper = |pts: &[crate::analysis::general::LocusPoint], l: &str| -> Vec<(f64, f64)> {
        pts.iter()
            .filter_map(|p| {
                p.roots
                    .iter()
                    .filter(|r| r.kind == RootKind::Mode && r.label == l && r.lambda.im > 0.0)
                    .max_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im))
            })
            .map(|r| (r.lambda.re, r.lambda.im))
            .collect()
    };
    let upper_us = |l: &str| upper(us, l);
    let upper_qs = |l: &str| upper(qs, l);
    let curve = |name: &str, points, color, dashed| Curve {
        name: name.into(),
        points,
        color,
        dashed,
    };
    vec![
        curve("pitch, quasi-steady", upper_qs("pitch"), PITCH, false),
        curve("bending, quasi-steady", upper_qs("bending"), BENDING, false),
        curve(
            "pitch, unsteady (lag states)",
            upper_us("pitch"),
            PITCH,
            true,
        ),
        curve(
            "bending, unsteady (lag states)",
            upper_us("bending"),
            BENDING,
            true,
        ),
    ]
}

/// A curve of two points or more: dashed (unsteady) or solid (quasi-steady).
fn draw_compare_curve<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    curve: Curve,
) -> Res {
    let Curve {
        name,
        points,
        color: c,
        dashed,
    } = curve;
    if points.len() < 2 {
        return Ok(());
    }
    let name = keys.add(name, &points);
    if dashed {
        chart
            .draw_series(DashedLineSeries::new(points, 8, 6, c.stroke_width(3)))
            .map_err(e2s)?
            .label(name)
            .legend(dash_key(c.stroke_width(2)));
    } else {
        chart
            .draw_series(LineSeries::new(points, c.stroke_width(3)))
            .map_err(e2s)?
            .label(name)
            .legend(line_key(c.stroke_width(3)));
    }
    Ok(())
}

/// Each theory's flutter point (of the first three rows) as a cross on the imaginary axis.
fn draw_theory_flutter<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    cmp: &crate::analysis::compare::Comparison,
) -> Res {
    let marks = [(0usize, BLACK), (1, PURPLE), (2, ORANGE)];
    for (i, c) in marks {
        let Some(r) = cmp.rows.get(i) else { continue };
        if let (Some(v), Some(w)) = (r.flutter_speed_ratio, r.flutter_frequency) {
            let label = keys.add(
                format!(
                    "flutter, {}: {v:.4} V_DC, {w:.2} rad/s ({})",
                    r.theory, r.method
                ),
                &[(0.0, w)],
            );
            chart
                .draw_series(std::iter::once(Cross::new((0.0, w), 9, c.stroke_width(3))))
                .map_err(e2s)?
                .label(label)
                .legend(move |(x, y)| Cross::new((x + 12, y), 6, c.stroke_width(2)));
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Sweeps (Figs. 6, 7, 10-12) and 2-D maps
// ---------------------------------------------------------------------------------------------

/// 1-D: instability speeds (V_F, V_DA static and dynamic) over the swept key with the static
/// margin on a second axis, and omega_F/omega0 below. 2-D: a map of the critical instability.
///
/// A 2-D sweep with at most `FAMILY_MAX` values of the first key is drawn as a family of curves
/// against the second key instead (the paper's Fig. 8 style), and `against_static_margin` puts
/// the static margin on the horizontal axis of a 1-D sweep or a family.
pub fn sweep(r: &SweepResult, against_static_margin: bool, path: &Path) -> Result<(), Error> {
    if !r.is_paper() {
        return sweep_general(r, path);
    }
    match &r.spec.axis2 {
        Some(_) if r.spec.axis.steps > FAMILY_MAX => {
            render!(path, (1000, 800), |root| map_chart(&root, r))
        }
        Some(_) => render!(path, (1000, 760), |root| family_chart(
            &root,
            r,
            against_static_margin
        )),
        None if against_static_margin => {
            render!(path, (1000, 760), |root| family_chart(&root, r, true))
        }
        None => render!(path, (1000, 900), |root| sweep_chart(&root, r)),
    }
}

/// Most curves in a family plot; more values of the first key make a map.
pub const FAMILY_MAX: usize = 6;

const FAMILY: [RGBColor; FAMILY_MAX] = CATEGORICAL;

/// Instability speeds against the inner key (or the static margin), one colour per value of the
/// outer key: V_F solid, V_DA (Eq. 4) dashed, the dynamic divergence as circles.
fn family_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r: &SweepResult,
    against_sm: bool,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let fam = Family {
        r,
        against_sm,
        cap: r.spec.search.to_ratio,
    };
    let title = format!(
        "{}: instability speeds against {}",
        sweep_title_name(r),
        if against_sm {
            "static margin".to_string()
        } else {
            key_title(&fam.inner().key)
        }
    );
    let root = root.titled(&title, (FONT, 20)).map_err(e2s)?;
    let mut chart = family_axes(&root, &fam)?;
    let per_row = if r.spec.axis2.is_some() {
        fam.inner().steps
    } else {
        r.points.len().max(1)
    };
    let mut keys = Keys::default();
    for (row, pts) in r.points.chunks(per_row).enumerate() {
        draw_family_member(&mut chart, &mut keys, &fam, row, pts)?;
    }
    draw_legend(&mut chart, &keys, &[], SMALL).map(|_| ())
}

/// A family plot of a sweep: one curve set per value of the outer key.
struct Family<'a> {
    r: &'a SweepResult,
    /// The static margin on the horizontal axis instead of the inner key.
    against_sm: bool,
    /// The top of the search, V / V_DC: a static divergence above it is not drawn.
    cap: f64,
}

impl Family<'_> {
    /// The key along each curve: the second of a 2-D sweep, the only one of a 1-D sweep.
    fn inner(&self) -> &crate::sweep::Axis {
        self.r.spec.axis2.as_ref().unwrap_or(&self.r.spec.axis)
    }

    /// A point's horizontal position, None where it failed.
    fn x_of(&self, p: &crate::sweep::Point) -> Option<f64> {
        let st = p.result.as_ref().ok()?;
        Some(if self.against_sm {
            st.static_margin()?
        } else {
            p.value2.unwrap_or(p.value)
        })
    }

    /// V_F, V_DA (Eq. 4, up to the search's top) and the dynamic V_DA, all / V_DC.
    fn speeds(&self, p: &crate::sweep::Point) -> [Option<f64>; 3] {
        let Ok(st) = p.result.as_ref() else {
            return [None; 3];
        };
        [
            st.first_flutter().and_then(|f| f.speed_ratio),
            st.static_divergence_ratio().filter(|v| *v <= self.cap),
            st.first_divergence().and_then(|d| d.speed_ratio),
        ]
    }

    /// Runs of consecutive points that have speed `k`; a gap breaks the curve.
    fn runs(&self, pts: &[crate::sweep::Point], k: usize) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for p in pts {
            match (self.x_of(p), self.speeds(p)[k]) {
                (Some(x), Some(v)) => out.last_mut().unwrap().push((x, v)),
                _ if out.last().is_some_and(|r| !r.is_empty()) => out.push(Vec::new()),
                _ => {}
            }
        }
        out.retain(|r| !r.is_empty());
        out
    }
}

/// The family's axes over every point's position and speeds; against the static margin, the
/// statically unstable side (< 0) shaded.
fn family_axes<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    fam: &Family,
) -> Result<Chart<'a, DB>, String> {
    let r = fam.r;
    let xdesc = if fam.against_sm {
        "static margin / l (neutral point aft of the c.g.)".to_string()
    } else {
        key_desc(&fam.inner().key)
    };
    let xs: Vec<f64> = r.points.iter().filter_map(|p| fam.x_of(p)).collect();
    let (x0, x1) = pad(
        xs.iter().copied().fold(f64::INFINITY, f64::min),
        xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        0.02,
    );
    let ymax = r
        .points
        .iter()
        .flat_map(|p| fam.speeds(p).into_iter().flatten())
        .fold(0.0, f64::max)
        .mul_add(1.25, 0.0)
        .clamp(0.2, fam.cap);
    let mut chart = ChartBuilder::on(root)
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..ymax)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(xdesc.as_str())
        .y_desc("instability speed V / V_DC")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    if fam.against_sm {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0.min(0.0), 0.0), (0.0f64.max(x0), ymax)],
                GREY.mix(0.15).filled(),
            )))
            .map_err(e2s)?;
    }
    Ok(chart)
}

/// One value of the outer key (`row`, its points `pts`): V_F solid, V_DA (Eq. 4) dashed, the
/// dynamic divergence as circles, in the row's colour.
fn draw_family_member<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    fam: &Family,
    row: usize,
    pts: &[crate::sweep::Point],
) -> Res {
    let r = fam.r;
    let c = FAMILY[row % FAMILY_MAX];
    let name = match (&r.spec.axis2, pts.first()) {
        (Some(_), Some(p)) => format!(
            "{} = {}",
            r.spec.axis.key.rsplit('.').next().unwrap_or(""),
            p.value
        ),
        _ => String::new(),
    };
    for (i, run) in fam.runs(pts, 0).into_iter().enumerate() {
        keys.data(&run);
        let s = chart
            .draw_series(LineSeries::new(run, c.stroke_width(3)))
            .map_err(e2s)?;
        if i == 0 {
            s.label(keys.add(format!("{name} V_F / V_DC").trim(), &[]))
                .legend(line_key(c.stroke_width(3)));
        }
    }
    for (i, run) in fam.runs(pts, 1).into_iter().enumerate() {
        keys.data(&run);
        let s = chart
            .draw_series(DashedLineSeries::new(run, 8, 5, c.stroke_width(2)))
            .map_err(e2s)?;
        if i == 0 {
            s.label(keys.add(format!("{name} V_DA / V_DC, Eq. (4)").trim(), &[]))
                .legend(dash_key(c.stroke_width(1)));
        }
    }
    let dynm: Vec<(f64, f64)> = fam.runs(pts, 2).into_iter().flatten().collect();
    if !dynm.is_empty() {
        let label = keys.add(
            format!("{name} V_DA / V_DC, real root through zero").trim(),
            &[],
        );
        for &p in &dynm {
            keys.data(&[p]);
        }
        chart
            .draw_series(dynm.iter().map(|&p| Circle::new(p, 3, c.stroke_width(1))))
            .map_err(e2s)?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 12, y), 3, c.stroke_width(1)));
    }
    Ok(())
}

fn sweep_chart<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, r: &SweepResult) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let title = format!(
        "{}: stability against {}",
        sweep_title_name(r),
        key_title(&r.spec.axis.key)
    );
    let root = root.titled(&title, (FONT, 22)).map_err(e2s)?;
    let (top, bottom) = root.split_vertically((62).percent_height());
    let curves = SweepCurves::new(r);
    let mut chart = instability_axes(&top, r, &curves)?;
    draw_statically_unstable(&mut chart, &curves)?;
    let mut keys = draw_instability_curves(&mut chart, &curves)?;
    chart
        .draw_secondary_series(LineSeries::new(curves.sm.clone(), GREEN.stroke_width(2)))
        .map_err(e2s)?
        .label(keys.add("static margin / l (right axis)", &[]))
        .legend(line_key(GREEN.stroke_width(2)));
    // The static margin is in the right axis' coordinates: its pixels, for the legend.
    let sm: Vec<(i32, i32)> = {
        let base = chart.plotting_area().get_base_pixel();
        let sec = chart.borrow_secondary();
        let line: Vec<(i32, i32)> = curves
            .sm
            .iter()
            .map(|p| {
                let q = sec.backend_coord(p);
                (q.0 - base.0, q.1 - base.1)
            })
            .collect();
        densify(&[line])
    };
    draw_legend(&mut chart, &keys, &sm, LEGEND)?;
    flutter_frequency_panel(&bottom, r, &curves)
}

/// What a paper aircraft's 1-D sweep figure draws, as (swept value, quantity) points.
struct SweepCurves {
    /// The swept range, low to high.
    x: (f64, f64),
    /// The top of the speed axis.
    vmax: f64,
    /// Flutter onset V_F / V_DC.
    flutter: Vec<(f64, f64)>,
    /// Static divergence V_DA / V_DC (Eq. 4), within the searched range.
    stat: Vec<(f64, f64)>,
    /// Dynamic divergence (a real root through zero) V_DA / V_DC.
    dynm: Vec<(f64, f64)>,
    /// Static margin / l.
    sm: Vec<(f64, f64)>,
    /// Flutter frequency omega_F / omega_0.
    freq: Vec<(f64, f64)>,
    /// Marker size on the points of a short sweep; a long one reads better as plain curves.
    marker: u32,
    /// The grid step: farther apart, two points belong to different runs.
    dx: f64,
}

impl SweepCurves {
    fn new(r: &SweepResult) -> Self {
        let ok: Vec<(f64, &Stability)> = r
            .points
            .iter()
            .filter_map(|p| p.result.as_ref().ok().map(|s| (p.value, s)))
            .collect();
        let cap = r.spec.search.to_ratio;
        let flutter: Vec<(f64, f64)> = ok
            .iter()
            .filter_map(|(x, s)| {
                s.first_flutter()
                    .and_then(|f| f.speed_ratio)
                    .map(|v| (*x, v))
            })
            .collect();
        let stat: Vec<(f64, f64)> = ok
            .iter()
            .filter_map(|(x, s)| s.static_divergence_ratio().map(|v| (*x, v)))
            .filter(|p| p.1 <= cap)
            .collect();
        let dynm: Vec<(f64, f64)> = ok
            .iter()
            .filter_map(|(x, s)| {
                s.first_divergence()
                    .and_then(|d| d.speed_ratio)
                    .map(|v| (*x, v))
            })
            .collect();
        // Up to the highest instability shown (plus room for the legend), at most the search
        // range.
        let vmax = flutter
            .iter()
            .chain(&stat)
            .chain(&dynm)
            .map(|p| p.1)
            .fold(0.0, f64::max)
            .mul_add(1.3, 0.0)
            .clamp(0.2, cap);
        SweepCurves {
            x: (
                r.spec.axis.from.min(r.spec.axis.to),
                r.spec.axis.from.max(r.spec.axis.to),
            ),
            vmax,
            sm: ok
                .iter()
                .filter_map(|(x, s)| s.static_margin().map(|m| (*x, m)))
                .collect(),
            freq: ok
                .iter()
                .filter_map(|(x, s)| s.flutter_frequency_ratio().map(|v| (*x, v)))
                .collect(),
            flutter,
            stat,
            dynm,
            marker: if r.points.len() <= 40 { 3 } else { 0 },
            dx: r.spec.axis.value(1) - r.spec.axis.value(0),
        }
    }

    /// Separate runs of consecutive points, so a curve that leaves the range is not bridged.
    fn runs(&self, pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
        for &p in pts {
            match out.last_mut() {
                Some(run)
                    if run
                        .last()
                        .is_some_and(|q| (p.0 - q.0).abs() <= self.dx.abs() * 1.01) =>
                {
                    run.push(p)
                }
                _ => out.push(vec![p]),
            }
        }
        out
    }
}

/// The speed axis (left) and the static-margin axis (right) over the swept key.
fn instability_axes<'a, DB: DrawingBackend>(
    top: &'a DrawingArea<DB, Shift>,
    r: &SweepResult,
    c: &SweepCurves,
) -> Result<DualChart<'a, DB>, String> {
    let (x0, x1) = c.x;
    let (s0, s1) = pad(
        c.sm.iter().map(|p| p.1).fold(f64::INFINITY, f64::min),
        c.sm.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max),
        0.1,
    );
    let mut chart = ChartBuilder::on(top)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .right_y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..c.vmax)
        .map_err(e2s)?
        .set_secondary_coord(x0..x1, s0..s1);
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(key_desc(&r.spec.axis.key))
        .y_desc("instability speed V / V_DC")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    chart
        .configure_secondary_axes()
        .y_desc("static margin / l")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    Ok(chart)
}

/// Shades the statically unstable side (static margin < 0): not flyable without augmentation,
/// so the paper discounts instability speeds there.
fn draw_statically_unstable<DB: DrawingBackend>(
    chart: &mut DualChart<'_, DB>,
    c: &SweepCurves,
) -> Res {
    let vmax = c.vmax;
    for w in c.sm.windows(2) {
        let ((xa, sa), (xb, sb)) = (w[0], w[1]);
        if sa < 0.0 || sb < 0.0 {
            let cut = |x_neg: f64, x_pos: f64, s_neg: f64, s_pos: f64| {
                x_neg + (x_pos - x_neg) * (-s_neg) / (s_pos - s_neg)
            };
            let (l, r_) = match (sa < 0.0, sb < 0.0) {
                (true, true) => (xa, xb),
                (true, false) => (xa, cut(xa, xb, sa, sb)),
                _ => (cut(xb, xa, sb, sa), xb),
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(l, 0.0), (r_, vmax)],
                    GREY.mix(0.15).filled(),
                )))
                .map_err(e2s)?;
        }
    }
    if let Some((xa, _)) = c.sm.iter().find(|p| p.1 < 0.0) {
        chart
            .draw_series(std::iter::once(Text::new(
                "statically unstable",
                (*xa, vmax * 0.04),
                (FONT, 14),
            )))
            .map_err(e2s)?;
    }
    Ok(())
}

/// V_F solid with markers, static V_DA dashed, dynamic V_DA as circles.
fn draw_instability_curves<DB: DrawingBackend>(
    chart: &mut DualChart<'_, DB>,
    c: &SweepCurves,
) -> Result<Keys, String> {
    let mut keys = Keys::default();
    let marker = c.marker;
    for (i, run) in c.runs(&c.flutter).into_iter().enumerate() {
        keys.data(&run);
        let s = chart
            .draw_series(LineSeries::new(run.clone(), PITCH.stroke_width(3)).point_size(marker))
            .map_err(e2s)?;
        if i == 0 {
            s.label(keys.add("V_F / V_DC, body-freedom flutter", &[]))
                .legend(line_key(PITCH.stroke_width(3)));
        }
    }
    for (i, run) in c.runs(&c.stat).into_iter().enumerate() {
        keys.data(&run);
        let s = chart
            .draw_series(DashedLineSeries::new(run, 8, 5, BENDING.stroke_width(3)))
            .map_err(e2s)?;
        if i == 0 {
            s.label(keys.add("V_DA / V_DC, static (Eq. 4)", &[]))
                .legend(dash_key(BENDING.stroke_width(1)));
        }
    }
    if !c.dynm.is_empty() {
        let label = keys.add("V_DA / V_DC, real root through zero", &[]);
        for &p in &c.dynm {
            keys.data(&[p]);
        }
        chart
            .draw_series(c.dynm.iter().map(|&p| {
                Circle::new(
                    p,
                    marker.max(2) + 1,
                    BENDING.stroke_width(if marker > 0 { 2 } else { 1 }),
                )
            }))
            .map_err(e2s)?
            .label(label)
            .legend(|(x, y)| Circle::new((x + 12, y), 4, BENDING.stroke_width(2)));
    }
    Ok(keys)
}

/// The lower panel: omega_F / omega_0 over the swept key.
fn flutter_frequency_panel<DB: DrawingBackend>(
    bottom: &DrawingArea<DB, Shift>,
    r: &SweepResult,
    c: &SweepCurves,
) -> Res {
    let (x0, x1) = c.x;
    let f1 = c.freq.iter().map(|p| p.1).fold(0.0, f64::max).max(0.1) * 1.15;
    let mut c2 = ChartBuilder::on(bottom)
        .margin(12)
        .margin_right(12 + 64)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..f1)
        .map_err(e2s)?;
    c2.configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(key_desc(&r.spec.axis.key))
        .y_desc("flutter frequency ω_F / ω_0")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    for run in c.runs(&c.freq) {
        c2.draw_series(LineSeries::new(run, PITCH.stroke_width(3)).point_size(c.marker))
            .map_err(e2s)?;
    }
    Ok(())
}

/// Axis title for a scenario key: the paper's symbol for the usual ones.
/// A model file's 1-D sweep (the unsteady paper aircraft's too): flutter and divergence onset
/// speeds (as ratios of the reference speed when the model has one) and the flutter frequency.
fn sweep_general(
    r: &crate::sweep::SweepResult<crate::analysis::general::Stability>,
    path: &Path,
) -> Result<(), Error> {
    if r.spec.axis2.is_some() {
        return Err(Error::Unsupported {
            parameter: "r",
            reason: "a model file's sweep is drawn for 1-D sweeps only so far; write a 2-D map \
                     as CSV"
                .into(),
        });
    }
    render!(path, (1000, 760), |root| sweep_general_chart(&root, r))
}

fn sweep_general_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r: &crate::sweep::SweepResult<crate::analysis::general::Stability>,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root
        .titled(
            &format!(
                "{}: stability against {}",
                sweep_title_name(r),
                key_title(&r.spec.axis.key)
            ),
            (FONT, 22),
        )
        .map_err(e2s)?;
    let (top, bottom) = root.split_vertically((62).percent_height());
    let c = OnsetCurves::new(r);
    onset_speed_panel(&top, r, &c)?;
    let fmax = c.freq.iter().map(|p| p.1).fold(0.0, f64::max) * 1.2 + 1e-9;
    let mut fc = frequency_axes(&bottom, r, c.x, fmax)?;
    fc.draw_series(LineSeries::new(c.freq, GREEN.stroke_width(3)))
        .map_err(e2s)?;
    Ok(())
}

/// A model file's 1-D sweep as (swept value, quantity) points.
struct OnsetCurves {
    /// The swept range (never empty).
    x: (f64, f64),
    /// Speeds as ratios of the model's reference speed (it has one).
    ratio: bool,
    /// Flutter and divergence onset speeds.
    flutter: Vec<(f64, f64)>,
    diverg: Vec<(f64, f64)>,
    /// Flutter frequency [rad/s].
    freq: Vec<(f64, f64)>,
}

impl OnsetCurves {
    fn new(r: &crate::sweep::SweepResult<crate::analysis::general::Stability>) -> Self {
        let ok: Vec<(f64, &crate::analysis::general::Stability)> = r
            .points
            .iter()
            .filter_map(|p| p.result.as_ref().ok().map(|s| (p.value, s)))
            .collect();
        let sp = |v: f64, s: &crate::analysis::general::Stability| {
            s.reference_speed.map_or(v, |vr| v / vr)
        };
        let (x0, x1) = (
            r.spec.axis.from.min(r.spec.axis.to),
            r.spec.axis.from.max(r.spec.axis.to),
        );
        OnsetCurves {
            x: (x0, if x1 > x0 { x1 } else { x0 + 1.0 }),
            ratio: ok.first().is_some_and(|(_, s)| s.reference_speed.is_some()),
            flutter: ok
                .iter()
                .filter_map(|(x, s)| {
                    s.flutter
                        .iter()
                        .find(|f| f.onset)
                        .map(|f| (*x, sp(f.speed, s)))
                })
                .collect(),
            diverg: ok
                .iter()
                .filter_map(|(x, s)| {
                    s.divergence
                        .iter()
                        .find(|d| d.onset)
                        .map(|d| (*x, sp(d.speed, s)))
                })
                .collect(),
            freq: ok
                .iter()
                .filter_map(|(x, s)| {
                    s.flutter
                        .iter()
                        .find(|f| f.onset)
                        .map(|f| (*x, f.frequency))
                })
                .collect(),
        }
    }
}

/// The upper panel of a model file's sweep: flutter onset (line and points) and divergence
/// onset (points) over the swept key.
fn onset_speed_panel<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    r: &crate::sweep::SweepResult<crate::analysis::general::Stability>,
    c: &OnsetCurves,
) -> Res {
    let (x0, x1) = c.x;
    let vmax = c
        .flutter
        .iter()
        .chain(&c.diverg)
        .map(|p| p.1)
        .fold(0.0, f64::max)
        * 1.3
        + 1e-9;
    let ydesc = if c.ratio {
        "instability speed V / V_ref"
    } else {
        "instability speed V"
    };
    let mut chart = ChartBuilder::on(top)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..vmax.max(1e-6))
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(key_desc(&r.spec.axis.key))
        .y_desc(ydesc)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    let mut keys = Keys::default();
    if !c.flutter.is_empty() {
        chart
            .draw_series(LineSeries::new(c.flutter.clone(), PITCH.stroke_width(3)))
            .map_err(e2s)?
            .label(keys.add("flutter onset", &c.flutter))
            .legend(line_key(PITCH.stroke_width(3)));
        chart
            .draw_series(c.flutter.iter().map(|&p| Circle::new(p, 3, PITCH.filled())))
            .map_err(e2s)?;
    }
    if !c.diverg.is_empty() {
        // Points only: where divergence leaves the searched range there is no value to join.
        chart
            .draw_series(
                c.diverg
                    .iter()
                    .map(|&p| Circle::new(p, 4, BENDING.filled())),
            )
            .map_err(e2s)?
            .label(keys.add("divergence onset", &[]))
            .legend(|(x, y)| Circle::new((x + 12, y), 4, BENDING.filled()));
        for &p in &c.diverg {
            keys.data(&[p]);
        }
    }
    draw_legend(&mut chart, &keys, &[], LEGEND).map(|_| ())
}

/// The lower panel of a model file's or a comparison's sweep: flutter frequency [rad/s] from 0
/// to `fmax` over the swept key.
fn frequency_axes<'a, DB: DrawingBackend, S>(
    bottom: &'a DrawingArea<DB, Shift>,
    r: &crate::sweep::SweepResult<S>,
    (x0, x1): (f64, f64),
    fmax: f64,
) -> Result<Chart<'a, DB>, String> {
    let mut fc = ChartBuilder::on(bottom)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..fmax.max(1e-6))
        .map_err(e2s)?;
    fc.configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(key_desc(&r.spec.axis.key))
        .y_desc("flutter frequency [rad/s]")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    Ok(fc)
}

/// Flutter (lines) and divergence (markers) onset V / V_DC of the three theories against the
/// swept key, and the flutter frequencies below: the paper's Fig. 6/7 with unsteady aerodynamics.
pub fn compare_sweep(
    r: &crate::sweep::SweepResult<crate::analysis::compare::Comparison>,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1000, 760), |root| compare_sweep_chart(&root, r))
}

fn compare_sweep_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r: &crate::sweep::SweepResult<crate::analysis::compare::Comparison>,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root
        .titled(
            &format!(
                "{}: quasi-steady vs unsteady against {}",
                sweep_title_name(r),
                key_title(&r.spec.axis.key)
            ),
            (FONT, 22),
        )
        .map_err(e2s)?;
    let (top, bottom) = root.split_vertically((62).percent_height());
    let ok: Vec<(f64, &crate::analysis::compare::Comparison)> = r
        .points
        .iter()
        .filter_map(|p| p.result.as_ref().ok().map(|c| (p.value, c)))
        .collect();
    let (x0, x1) = (
        r.spec.axis.from.min(r.spec.axis.to),
        r.spec.axis.from.max(r.spec.axis.to),
    );
    let x = (x0, if x1 > x0 { x1 } else { x0 + 1.0 });
    theory_onset_panel(&top, r, &ok, x)?;
    let fmax = ok
        .iter()
        .flat_map(|(_, c)| c.rows.iter().filter_map(|t| t.flutter_frequency))
        .fold(0.0, f64::max)
        * 1.2
        + 1e-9;
    let mut fc = frequency_axes(&bottom, r, x, fmax)?;
    for (i, (_, color)) in THEORIES.iter().enumerate() {
        fc.draw_series(LineSeries::new(
            theory_series(&ok, i, &|t| t.flutter_frequency),
            color.stroke_width(3),
        ))
        .map_err(e2s)?;
    }
    Ok(())
}

/// The theories of a comparison's rows, in order, with their colours.
const THEORIES: [(&str, RGBColor); 3] = [
    ("quasi-steady", BENDING),
    ("unsteady, lag states", ORANGE),
    ("unsteady, p-k Theodorsen", GREEN),
];

/// Quantity `f` of theory `i` at every swept value where it has one.
fn theory_series(
    ok: &[(f64, &crate::analysis::compare::Comparison)],
    i: usize,
    f: &dyn Fn(&crate::analysis::compare::TheoryRow) -> Option<f64>,
) -> Vec<(f64, f64)> {
    ok.iter()
        .filter_map(|(x, c)| f(&c.rows[i]).map(|v| (*x, v)))
        .collect()
}

/// The upper panel of a comparison sweep: each theory's flutter onset (line) and divergence
/// onset (triangles) V / V_DC.
fn theory_onset_panel<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    r: &crate::sweep::SweepResult<crate::analysis::compare::Comparison>,
    ok: &[(f64, &crate::analysis::compare::Comparison)],
    (x0, x1): (f64, f64),
) -> Res {
    let vmax = ok
        .iter()
        .flat_map(|(_, c)| {
            c.rows
                .iter()
                .flat_map(|t| [t.flutter_speed_ratio, t.divergence_speed_ratio])
        })
        .flatten()
        .fold(0.0, f64::max)
        * 1.5
        + 1e-9;
    let mut chart = ChartBuilder::on(top)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..vmax.max(1e-6))
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(key_desc(&r.spec.axis.key))
        .y_desc("onset speed V / V_DC")
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    let mut keys = Keys::default();
    for (i, (name, color)) in THEORIES.iter().enumerate() {
        let color = *color;
        let fl = theory_series(ok, i, &|t| t.flutter_speed_ratio);
        if !fl.is_empty() {
            chart
                .draw_series(LineSeries::new(fl.clone(), color.stroke_width(3)))
                .map_err(e2s)?
                .label(keys.add(format!("flutter, {name}"), &fl))
                .legend(line_key(color.stroke_width(3)));
        }
        // p-k's divergence is the quasi-steady one (C(0) = 1): drawn once.
        if i < 2 {
            let dv = theory_series(ok, i, &|t| t.divergence_speed_ratio);
            if !dv.is_empty() {
                let size = if i == 0 { 6 } else { 3 };
                for &p in &dv {
                    keys.data(&[p]);
                }
                chart
                    .draw_series(
                        dv.iter()
                            .map(|&p| TriangleMarker::new(p, size, color.filled())),
                    )
                    .map_err(e2s)?
                    .label(keys.add(format!("divergence, {name}"), &[]))
                    .legend(move |(x, y)| TriangleMarker::new((x + 12, y), size, color.filled()));
            }
        }
    }
    draw_legend(&mut chart, &keys, &[], LEGEND).map(|_| ())
}

/// The stabilization diagram: every oscillatory pole by model order against frequency, stable
/// ones filled; the identified modes as vertical lines.
pub fn stabilization(
    id: &crate::ident::modal::Identification,
    name: &str,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1000, 640), |root| stabilization_chart(
        &root, id, name
    ))
}

fn stabilization_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    id: &crate::ident::modal::Identification,
    name: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root
        .titled(&format!("{name}: stabilization diagram"), (FONT, 22))
        .map_err(e2s)?;
    let fmax = id
        .diagram
        .iter()
        .map(|p| p.frequency)
        .fold(0.0, f64::max)
        .max(1e-6)
        * 1.05;
    let omax = id.diagram.iter().map(|p| p.order).max().unwrap_or(2) as f64 + 2.0;
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..fmax, 0.0..omax)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&integer_tick)
        .x_desc("frequency ω [rad/s]")
        .y_desc("model order")
        .label_style((FONT, TICK))
        .axis_desc_style((FONT, AXIS_DESC))
        .draw()
        .map_err(e2s)?;
    draw_stabilization_series(&mut chart, id, omax)
}

/// The diagram's series in the colours of its Rerun recording (viz::record_identification):
/// identified modes red (lines over every order), stable poles green, the others grey.
fn draw_stabilization_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    id: &crate::ident::modal::Identification,
    omax: f64,
) -> Res {
    let mut keys = Keys::default();
    let at = |p: &crate::ident::modal::DiagramPole| (p.frequency, p.order as f64);
    for (k, m) in id.modes.iter().enumerate() {
        let line = vec![(m.frequency, 0.0), (m.frequency, omax)];
        keys.data(&line);
        let s = chart
            .draw_series(LineSeries::new(line, IDENTIFIED.mix(0.6).stroke_width(2)))
            .map_err(e2s)?;
        if k == 0 {
            s.label(keys.add("identified mode", &[])).legend(|(x, y)| {
                PathElement::new(
                    vec![(x + 12, y - 7), (x + 12, y + 7)],
                    IDENTIFIED.stroke_width(2),
                )
            });
        }
    }
    let unstable: Vec<(f64, f64)> = id.diagram.iter().filter(|p| !p.stable).map(at).collect();
    let stable: Vec<(f64, f64)> = id.diagram.iter().filter(|p| p.stable).map(at).collect();
    for &p in unstable.iter().chain(&stable) {
        keys.data(&[p]);
    }
    chart
        .draw_series(
            unstable
                .iter()
                .map(|&p| Circle::new(p, 3, UNSTABLE.stroke_width(1))),
        )
        .map_err(e2s)?
        .label(keys.add("pole", &[]))
        .legend(|(x, y)| Circle::new((x + 12, y), 3, UNSTABLE.stroke_width(1)));
    chart
        .draw_series(stable.iter().map(|&p| Circle::new(p, 4, STABLE.filled())))
        .map_err(e2s)?
        .label(keys.add("stable pole (frequency 1 %, damping 5 %)", &[]))
        .legend(|(x, y)| Circle::new((x + 12, y), 4, STABLE.filled()));
    draw_legend(chart, &keys, &[], LEGEND).map(|_| ())
}

/// The flight-test figure: damping ratio and frequency of the two modes against speed (eigen
/// curves, identified points), and the flutter margin with its quadratic fit and predicted V_F.
pub fn flight_test(p: &crate::ident::flight_test::Programme, path: &Path) -> Result<(), Error> {
    render!(path, (1000, 1000), |root| flight_test_chart(&root, p))
}

fn flight_test_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &crate::ident::flight_test::Programme,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root
        .titled(
            &format!("{}: subcritical flight test", range_title(&p.scenario, &[])),
            (FONT, 22),
        )
        .map_err(e2s)?;
    let panels = root.split_evenly((3, 1));
    let x0 = p
        .points
        .iter()
        .map(|q| q.speed_ratio)
        .fold(f64::INFINITY, f64::min)
        * 0.95;
    let x1 = p
        .eigen_curves
        .iter()
        .map(|c| c.0)
        .fold(0.0, f64::max)
        .max(p.flutter_margin.unwrap_or(0.0))
        * 1.02;
    for (panel, quantity) in panels
        .iter()
        .take(2)
        .zip([ModeQuantity::Damping, ModeQuantity::Frequency])
    {
        mode_panel(panel, p, (x0, x1), quantity)?;
    }
    flutter_margin_panel(&panels[2], p, (x0, x1))
}

/// What a flight-test mode panel shows.
#[derive(Clone, Copy)]
enum ModeQuantity {
    Damping,
    Frequency,
}

impl ModeQuantity {
    /// Of a damping ratio and a frequency, the one shown.
    fn of(self, zeta: f64, omega: f64) -> f64 {
        match self {
            ModeQuantity::Damping => zeta,
            ModeQuantity::Frequency => omega,
        }
    }
}

/// The two modes' damping ratio or frequency against speed: eigenvalue curves, identified
/// points, and the eigen V_F as a vertical line.
fn mode_panel<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    p: &crate::ident::flight_test::Programme,
    (x0, x1): (f64, f64),
    quantity: ModeQuantity,
) -> Res {
    let ydesc = match quantity {
        ModeQuantity::Damping => "damping ratio ζ",
        ModeQuantity::Frequency => "frequency ω [rad/s]",
    };
    let ys: Vec<f64> = p
        .eigen_curves
        .iter()
        .map(|c| quantity.of(c.2, c.3))
        .collect();
    // From zero (or the lowest value, 6 % of the span below it, so a curve that goes
    // negative is not cut by the axis) to 10 % above the highest.
    let (ymin, ymax) = (
        ys.iter().copied().fold(0.0f64, f64::min),
        ys.iter().copied().fold(0.0f64, f64::max),
    );
    let lo = if ymin < 0.0 {
        ymin - 0.06 * (ymax - ymin)
    } else {
        0.0
    };
    let hi = ymax * 1.1 + 1e-9;
    let mut chart = ChartBuilder::on(panel)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, lo..hi)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("V / V_ref")
        .y_desc(ydesc)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e2s)?;
    let mut keys = Keys::default();
    for (mode, color) in p.modes.iter().zip([PITCH, BENDING]) {
        draw_mode_estimates(&mut chart, &mut keys, p, mode, color, quantity)?;
    }
    if let Some(vf) = p.eigen {
        chart
            .draw_series(LineSeries::new(
                vec![(vf, lo), (vf, hi)],
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(e2s)?;
    }
    draw_legend(&mut chart, &keys, &[], SMALL).map(|_| ())
}

/// One mode: its eigenvalue curve, and the identified points with error bars of one standard
/// deviation (IdMode::uncertainty).
fn draw_mode_estimates<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    p: &crate::ident::flight_test::Programme,
    mode: &str,
    color: RGBColor,
    quantity: ModeQuantity,
) -> Res {
    let curve: Vec<(f64, f64)> = p
        .eigen_curves
        .iter()
        .filter(|c| c.1 == mode)
        .map(|c| (c.0, quantity.of(c.2, c.3)))
        .collect();
    let label = keys.add(format!("{mode}: eigenvalues"), &curve);
    chart
        .draw_series(LineSeries::new(curve, color.stroke_width(2)))
        .map_err(e2s)?
        .label(label)
        .legend(line_key(color.stroke_width(2)));
    let pts: Vec<(f64, f64)> = p
        .points
        .iter()
        .flat_map(|q| {
            q.modes
                .iter()
                .filter(|m| m.0 == mode)
                .map(move |m| (q.speed_ratio, quantity.of(m.1.damping_ratio, m.1.frequency)))
        })
        .collect();
    let bars: Vec<(f64, f64, f64)> = p
        .points
        .iter()
        .flat_map(|q| {
            q.modes.iter().filter(|m| m.0 == mode).map(move |m| {
                let (sw, sz) = m.1.uncertainty();
                let (y, e) = (
                    quantity.of(m.1.damping_ratio, m.1.frequency),
                    quantity.of(sz, sw),
                );
                (q.speed_ratio, y - e, y + e)
            })
        })
        .collect();
    chart
        .draw_series(
            bars.iter().map(|&(x, lo, hi)| {
                PathElement::new(vec![(x, lo), (x, hi)], color.stroke_width(2))
            }),
        )
        .map_err(e2s)?;
    for &(x, lo, hi) in &bars {
        keys.data(&[(x, lo), (x, hi)]);
    }
    chart
        .draw_series(pts.iter().map(|&c| Circle::new(c, 5, color.filled())))
        .map_err(e2s)?
        .label(keys.add(format!("{mode}: identified, ±1 sd"), &[]))
        .legend(move |(x, y)| Circle::new((x + 12, y), 5, color.filled()));
    Ok(())
}

/// The flutter margin F (in units of its largest test value) against speed: the test points,
/// the quadratic fit in q, and the predicted and eigen V_F on the zero line.
fn flutter_margin_panel<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    p: &crate::ident::flight_test::Programme,
    (x0, x1): (f64, f64),
) -> Res {
    let scale = p
        .margin_points
        .iter()
        .map(|m| m.1.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut chart = ChartBuilder::on(panel)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, -0.15..1.1)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("V / V_ref")
        .y_desc("flutter margin F / largest F")
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e2s)?;
    let mut keys = Keys::default();
    if let Some([c0, c1, c2]) = p.margin_fit {
        let fit: Vec<(f64, f64)> = (0..=100)
            .map(|i| x0 + (x1 - x0) * i as f64 / 100.0)
            .map(|v| (v, (c0 + c1 * v * v + c2 * v.powi(4)) / scale))
            .filter(|c| c.1 > -0.15)
            .collect();
        let label = keys.add("quadratic in q = V²", &fit);
        chart
            .draw_series(LineSeries::new(fit, GREEN.stroke_width(2)))
            .map_err(e2s)?
            .label(label)
            .legend(line_key(GREEN.stroke_width(2)));
    }
    chart
        .draw_series(
            p.margin_points
                .iter()
                .map(|&(v, f)| Circle::new((v, f / scale), 5, BLACK.filled())),
        )
        .map_err(e2s)?
        .label(keys.add("from the identified modes", &[]))
        .legend(|(x, y)| Circle::new((x + 12, y), 5, BLACK.filled()));
    chart
        .draw_series(LineSeries::new(
            vec![(x0, 0.0), (x1, 0.0)],
            BLACK.stroke_width(1),
        ))
        .map_err(e2s)?;
    for &(v, f) in &p.margin_points {
        keys.data(&[(v, f / scale)]);
    }
    draw_flutter_speeds(&mut chart, &mut keys, p)?;
    draw_legend(&mut chart, &keys, &[], SMALL).map(|_| ())
}

/// The flutter margin's predicted V_F (triangle) and the eigen analysis' (cross) at F = 0.
fn draw_flutter_speeds<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    keys: &mut Keys,
    p: &crate::ident::flight_test::Programme,
) -> Res {
    if let Some(vf) = p.flutter_margin {
        chart
            .draw_series(std::iter::once(TriangleMarker::new(
                (vf, 0.0),
                8,
                RED.filled(),
            )))
            .map_err(e2s)?
            .label(keys.add(format!("predicted V_F = {vf:.4}"), &[(vf, 0.0)]))
            .legend(|(x, y)| TriangleMarker::new((x + 12, y), 6, RED.filled()));
    }
    if let Some(vf) = p.eigen {
        chart
            .draw_series(std::iter::once(Cross::new(
                (vf, 0.0),
                8,
                BLACK.stroke_width(2),
            )))
            .map_err(e2s)?
            .label(keys.add(format!("eigen V_F = {vf:.4}"), &[(vf, 0.0)]))
            .legend(|(x, y)| Cross::new((x + 12, y), 6, BLACK.stroke_width(2)));
    }
    Ok(())
}

/// Each channel's peak against the gust gradient H [`length_unit`], normalised by its worst
/// (the classic tuned-gust figure), the worst H marked; the channels in the sequential colours
/// of their order, keyed beside the plot (eleven curves would cover any corner).
pub fn gust_loads(
    r: &crate::sim::gust_loads::TunedGust,
    length_unit: &str,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1100, 640), |root| gust_loads_chart(
        &root,
        r,
        length_unit
    ))
}

fn gust_loads_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    r: &crate::sim::gust_loads::TunedGust,
    length_unit: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root
        .titled(
            &format!("{}: tuned discrete gust, peak against gradient", r.scenario),
            (FONT, TITLE),
        )
        .map_err(e2s)?;
    let (main, key) = root.split_horizontally((70).percent_width());
    // 2 % beyond the range each side: the worst-H markers at its ends stay whole.
    let (x0, x1) = pad(
        r.runs.first().map_or(0.0, |x| x.gradient),
        r.runs.last().map_or(1.0, |x| x.gradient),
        0.02,
    );
    let mut chart = ChartBuilder::on(&main)
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, 0.0..1.06)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(format!("gust gradient H [{length_unit}]"))
        .y_desc("|peak| / worst |peak|")
        .label_style((FONT, TICK))
        .axis_desc_style((FONT, AXIS_DESC))
        .draw()
        .map_err(e2s)?;
    let shown: Vec<usize> = (0..r.worst.len())
        .filter(|&c| r.worst[c].peak > 0.0)
        .collect();
    for (k, &c) in shown.iter().enumerate() {
        let (w, color) = (&r.worst[c], sequential(k, shown.len()));
        let line: Vec<(f64, f64)> = r
            .runs
            .iter()
            .map(|x| (x.gradient, x.peaks[c].2 / w.peak))
            .collect();
        chart
            .draw_series(LineSeries::new(line, color.stroke_width(2)))
            .map_err(e2s)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                (w.gradient, 1.0),
                5,
                color.filled(),
            )))
            .map_err(e2s)?;
    }
    let entries: Vec<(String, RGBColor)> = shown
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            let w = &r.worst[c];
            (
                format!(
                    "{} (worst at H = {:.0} {length_unit})",
                    w.channel, w.gradient
                ),
                sequential(k, shown.len()),
            )
        })
        .collect();
    draw_key_column(&key, "channel (dot: worst H)", &entries)
}

/// A colour key beside a plot: a heading, then one line swatch and label per entry.
fn draw_key_column<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    heading: &str,
    entries: &[(String, RGBColor)],
) -> Res {
    let line = (LEGEND as i32 * 3) / 2;
    let y0 = 24;
    area.draw(&Text::new(heading, (8, y0), (FONT, LEGEND)))
        .map_err(e2s)?;
    for (i, (label, c)) in entries.iter().enumerate() {
        let y = y0 + line * (i as i32 + 1) + LEGEND as i32 / 2;
        area.draw(&PathElement::new(vec![(8, y), (36, y)], c.stroke_width(3)))
            .map_err(e2s)?;
        area.draw(&Circle::new((22, y), 4, c.filled()))
            .map_err(e2s)?;
        area.draw(&Text::new(
            label.as_str(),
            (44, y - LEGEND as i32 / 2),
            (FONT, LEGEND),
        ))
        .map_err(e2s)?;
    }
    Ok(())
}

/// A swept key's symbol in scenario names ("x = 0.45"), for the keys that have one.
fn key_symbol(key: &str) -> Option<&'static str> {
    match key {
        "aircraft.wing_position" => Some("x"),
        "aircraft.stabilizer_position" => Some("d"),
        _ => None,
    }
}

/// A swept key in a title: its last part in words, with its symbol ("wing position x").
fn key_title(key: &str) -> String {
    let words = key.rsplit('.').next().unwrap_or(key).replace('_', " ");
    match key_symbol(key) {
        Some(sym) => format!("{words} {sym}"),
        None => words,
    }
}

/// A sweep's scenario name for its title: without the one value of a swept key or a speed
/// the name gives (style::range_title), as the figure spans them.
fn sweep_title_name<S>(r: &crate::sweep::SweepResult<S>) -> String {
    let syms: Vec<&str> = std::iter::once(&r.spec.axis)
        .chain(r.spec.axis2.as_ref())
        .filter_map(|a| key_symbol(&a.key))
        .collect();
    range_title(&r.scenario, &syms)
}

fn key_desc(key: &str) -> String {
    match key {
        "aircraft.wing_position" => "wing position x / l (wing root aft of the c.g.)".into(),
        "aircraft.stabilizer_position" => {
            "stabilizer position d / l (ahead of the c.g.; < 0: tail)".into()
        }
        "aircraft.sweep_deg" => "wing sweep Λ [deg]".into(),
        "aircraft.mass_ratio" => "wing / fuselage mass ratio β".into(),
        "aircraft.stabilizer_effectiveness" => "stabilizer effectiveness".into(),
        "aircraft.bending_frequency" => "bending frequency ω_0 [rad/s]".into(),
        "flight.altitude" => "altitude".into(),
        other => other.to_string(),
    }
}

fn map_chart<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, r: &SweepResult) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let a1 = &r.spec.axis;
    let Some(a2) = r.spec.axis2.as_ref() else {
        return Ok(());
    };
    let title = format!(
        "{}: the critical instability over {} and {}",
        sweep_title_name(r),
        key_title(&a1.key),
        key_title(&a2.key)
    );
    let root = root.titled(&title, (FONT, 22)).map_err(e2s)?;
    let (main, legend) = root.split_horizontally((82).percent_width());
    let half = |a: &crate::sweep::Axis| {
        if a.steps > 1 {
            (a.to - a.from).abs() / (a.steps - 1) as f64 / 2.0
        } else {
            0.5
        }
    };
    let cell = (half(a1), half(a2));
    let shade = Shade::new(r);
    draw_map_cells(&main, r, (a1, a2), cell, &shade)?;
    draw_map_legend(&legend, &shade)
}

/// The map's colour scale over the critical speeds found: flutter cells in reds, divergence in
/// blues, darker = lower critical speed.
struct Shade {
    vmin: f64,
    vmax: f64,
}

/// A map cell with no instability in the searched range: pale yellow, a hue apart from both
/// scales (light grey read as the palest blue), and one unstable from the lowest speed.
const NONE_CELL: RGBColor = RGBColor(250, 238, 180);
const LOW_SPEED_CELL: RGBColor = RGBColor(40, 40, 40);

/// The base colours of the flutter and divergence scales.
const FLUTTER_SHADE: (f64, f64, f64) = (200.0, 20.0, 30.0);
const DIVERGENCE_SHADE: (f64, f64, f64) = (20.0, 80.0, 200.0);

impl Shade {
    fn new(r: &SweepResult) -> Self {
        let crit: Vec<f64> = r
            .points
            .iter()
            .filter_map(|p| {
                p.result
                    .as_ref()
                    .ok()
                    .filter(|s| matches!(s.critical, Critical::Flutter | Critical::Divergence))
                    .and_then(|s| s.critical_speed_ratio())
            })
            .collect();
        let (vmin, vmax) = pad(
            crit.iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
                .min(r.spec.search.to_ratio),
            crit.iter().copied().fold(0.0, f64::max),
            0.02,
        );
        Shade {
            vmin: vmin.max(0.0),
            vmax,
        }
    }

    /// `base` lightened towards white the higher the critical speed `v`.
    fn color(&self, base: (f64, f64, f64), v: f64) -> RGBColor {
        let (vmin, vmax) = (self.vmin, self.vmax);
        // At least 25 % of the base colour: the palest shade stays apart from white and from
        // the pale yellow of "none".
        let t = (1.0 - ((v - vmin) / (vmax - vmin)).clamp(0.0, 1.0)) * 0.75 + 0.25;
        RGBColor(
            (255.0 - (255.0 - base.0) * t) as u8,
            (255.0 - (255.0 - base.1) * t) as u8,
            (255.0 - (255.0 - base.2) * t) as u8,
        )
    }
}

/// One cell per point, of half-widths `(h1, h2)`, coloured by its critical instability.
fn draw_map_cells<DB: DrawingBackend>(
    main: &DrawingArea<DB, Shift>,
    r: &SweepResult,
    (a1, a2): (&crate::sweep::Axis, &crate::sweep::Axis),
    (h1, h2): (f64, f64),
    shade: &Shade,
) -> Res {
    let (x0, x1) = (a1.from.min(a1.to) - h1, a1.from.max(a1.to) + h1);
    let (y0, y1) = (a2.from.min(a2.to) - h2, a2.from.max(a2.to) + h2);
    let mut chart = ChartBuilder::on(main)
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .disable_mesh()
        .x_desc(key_desc(&a1.key))
        .y_desc(key_desc(&a2.key))
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(e2s)?;
    chart
        .draw_series(r.points.iter().map(|p| {
            let v2 = p.value2.unwrap_or(0.0);
            let color = match p
                .result
                .as_ref()
                .map(|s| (s.critical, s.critical_speed_ratio()))
            {
                Ok((Critical::Flutter, Some(v))) => shade.color(FLUTTER_SHADE, v),
                Ok((Critical::Divergence, Some(v))) => shade.color(DIVERGENCE_SHADE, v),
                Ok((Critical::UnstableAtLowSpeed, _)) => LOW_SPEED_CELL,
                Ok(_) => NONE_CELL,
                Err(_) => RGBColor(255, 0, 255),
            };
            Rectangle::new(
                [(p.value - h1, v2 - h2), (p.value + h1, v2 + h2)],
                color.filled(),
            )
        }))
        .map_err(e2s)?;
    Ok(())
}

/// The map's legend: the two colour scales side by side, each headed by what it shows, and
/// swatches for the cells without a critical speed.
fn draw_map_legend<DB: DrawingBackend>(legend: &DrawingArea<DB, Shift>, shade: &Shade) -> Res {
    let (vmin, vmax) = (shade.vmin, shade.vmax);
    let mut lg = ChartBuilder::on(legend)
        .margin(16)
        .margin_top(44)
        .margin_bottom(86)
        .x_label_area_size(10)
        .y_label_area_size(52)
        .build_cartesian_2d(0.0..2.0, vmin..vmax)
        .map_err(e2s)?;
    lg.configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .disable_mesh()
        .disable_x_axis()
        .y_desc("critical V / V_DC")
        .label_style((FONT, SMALL))
        .axis_desc_style((FONT, LEGEND))
        .draw()
        .map_err(e2s)?;
    let n = 60;
    lg.draw_series((0..n).flat_map(|i| {
        let v = vmin + (vmax - vmin) * (i as f64 + 0.5) / n as f64;
        let dv = (vmax - vmin) / n as f64 / 2.0;
        [
            Rectangle::new(
                [(0.0, v - dv), (1.0, v + dv)],
                shade.color(FLUTTER_SHADE, v).filled(),
            ),
            Rectangle::new(
                [(1.0, v - dv), (2.0, v + dv)],
                shade.color(DIVERGENCE_SHADE, v).filled(),
            ),
        ]
    }))
    .map_err(e2s)?;
    lg.draw_series(std::iter::once(Rectangle::new(
        [(0.0, vmin), (2.0, vmax)],
        BLACK.stroke_width(1),
    )))
    .map_err(e2s)?;
    draw_map_legend_labels(legend, &lg)
}

/// The map legend's words: the two bars' headings over the scale `lg`, and swatches for the
/// cells without a critical speed below it.
fn draw_map_legend_labels<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    lg: &Chart<'_, DB>,
) -> Res {
    // The bars' headings, staggered (they do not fit side by side over two 48 px bars):
    // "flutter" from the left bar's left edge, "divergence" to the right bar's right edge,
    // each with a tick down to its bar.
    let (bx, by) = lg.plotting_area().get_base_pixel();
    let (lx, ly) = legend.get_base_pixel();
    let (w, _) = lg.plotting_area().dim_in_pixel();
    let (x0, y0, w) = (bx - lx, by - ly, w as i32);
    let font: TextStyle = (FONT, SMALL).into();
    let (dw, _) = legend
        .estimate_text_size("divergence", &font)
        .map_err(e2s)?;
    for (text, x, y, tick_x) in [
        ("flutter", x0, y0 - 38, x0 + 6),
        ("divergence", x0 + w - dw as i32, y0 - 20, x0 + 3 * w / 4),
    ] {
        legend
            .draw(&Text::new(text, (x, y), font.clone()))
            .map_err(e2s)?;
        legend
            .draw(&PathElement::new(
                vec![(tick_x, y + 15), (tick_x, y0 - 2)],
                BLACK.stroke_width(1),
            ))
            .map_err(e2s)?;
    }
    let (_, lh) = legend.dim_in_pixel();
    for (i, (c, line)) in [(NONE_CELL, "none"), (LOW_SPEED_CELL, "unstable at")]
        .iter()
        .enumerate()
    {
        let y = lh as i32 - 70 + 24 * i as i32;
        legend
            .draw(&Rectangle::new([(8, y), (24, y + 14)], c.filled()))
            .map_err(e2s)?;
        legend
            .draw(&Rectangle::new(
                [(8, y), (24, y + 14)],
                BLACK.stroke_width(1),
            ))
            .map_err(e2s)?;
        legend
            .draw(&Text::new(*line, (30, y), (FONT, SMALL)))
            .map_err(e2s)?;
    }
    legend
        .draw(&Text::new(
            "low speed",
            (30, lh as i32 - 46 + 16),
            (FONT, SMALL),
        ))
        .map_err(e2s)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Mode shape (Fig. 4)
// ---------------------------------------------------------------------------------------------

/// A model file's mode shape (the root of `label` in the upper half-plane with the highest
/// frequency): phasors of its largest coordinates (at most 6) relative to the largest, and
/// one cycle of each.
pub fn mode_shape_general(
    dofs: &[String],
    root: &crate::analysis::general::Root,
    title: &str,
    path: &Path,
) -> Result<(), Error> {
    let mut idx: Vec<usize> = (0..root.shape.len()).collect();
    idx.sort_by(|&a, &b| root.shape[b].norm().total_cmp(&root.shape[a].norm()));
    idx.truncate(CATEGORICAL.len());
    let refc = root
        .shape
        .get(idx[0])
        .copied()
        .filter(|c| c.norm() > 0.0)
        .unwrap_or(C64::new(1.0, 0.0));
    let comps: Vec<(String, C64, RGBColor)> = idx
        .iter()
        .enumerate()
        .map(|(k, &i)| (dofs[i].clone(), root.shape[i] / refc, categorical(k)))
        .collect();
    let reference = dofs[idx[0]].clone();
    render!(path, (1100, 560), |area| mode_chart(
        &area,
        &comps,
        root.lambda,
        title,
        &reference
    ))
}

fn mode_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    comps: &[(String, C64, RGBColor)],
    lambda: C64,
    title: &str,
    reference: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root.titled(title, (FONT, 20)).map_err(e2s)?;
    let (left, right) = root.split_horizontally((44).percent_width());
    let big = comps
        .iter()
        .map(|c| c.1.norm())
        .fold(0.0, f64::max)
        .max(1e-12)
        * 1.15;
    phasor_panel(&left, comps, big, reference)?;
    cycle_panel(&right, comps, lambda, big, reference)
}

/// The components' phasors in the complex plane (each relative to `reference`), out to `big`.
fn phasor_panel<DB: DrawingBackend>(
    left: &DrawingArea<DB, Shift>,
    comps: &[(String, C64, RGBColor)],
    big: f64,
    reference: &str,
) -> Res {
    let mut ph = ChartBuilder::on(left)
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(-big..big, -big..big)
        .map_err(e2s)?;
    // The table's normalization (modes): the largest component is 1 at 0 deg.
    let re_desc = format!("Re ({} = 1, the largest component)", greek(reference));
    ph.configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(re_desc.as_str())
        .y_desc("Im")
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e2s)?;
    for (name, z, c) in comps.iter().cloned() {
        ph.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (z.re, z.im)],
            c.stroke_width(4),
        )))
        .map_err(e2s)?
        .label(format!(
            "{}: {:.3} at {}°",
            greek(&name),
            z.norm(),
            tick(&z.arg().to_degrees().round())
        ))
        .legend(line_key(c.stroke_width(4)));
        ph.draw_series(std::iter::once(Circle::new((z.re, z.im), 5, c.filled())))
            .map_err(e2s)?;
    }
    draw_legend_at(&mut ph, SeriesLabelPosition::LowerLeft, 13)
}

/// The motion over one cycle, Re(v e^{s t}) over the period 2 pi / omega: the envelope grows or
/// decays by e^{2 pi sigma / omega}.
fn cycle_panel<DB: DrawingBackend>(
    right: &DrawingArea<DB, Shift>,
    comps: &[(String, C64, RGBColor)],
    lambda: C64,
    big: f64,
    reference: &str,
) -> Res {
    let period = if lambda.im.abs() > 1e-9 {
        2.0 * std::f64::consts::PI / lambda.im.abs()
    } else {
        1.0
    };
    let grow = (lambda.re * period).exp().max(1.0);
    let mut tc = ChartBuilder::on(right)
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(76)
        .build_cartesian_2d(0.0..1.0, -big * grow..big * grow)
        .map_err(e2s)?;
    let amp_desc = format!("amplitude ({} = 1, the largest)", greek(reference));
    tc.configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc("fraction of a cycle, t ω / 2π")
        .y_desc(amp_desc.as_str())
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e2s)?;
    for &(_, z, c) in comps {
        let pts = (0..=200).map(|i| {
            let f = i as f64 / 200.0;
            (f, (z * (lambda * (f * period)).exp()).re)
        });
        tc.draw_series(LineSeries::new(pts, c.stroke_width(3)))
            .map_err(e2s)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Time histories
// ---------------------------------------------------------------------------------------------

/// Keeps every n-th row (and the last) of any model's run so a figure of any run length stays
/// small (at most ~4000 rows), and the events; draws the paper aircraft's or a model file's
/// time histories.
pub struct PlotObserver {
    stride: usize,
    seen: usize,
    kept: Vec<(f64, Vec<f64>)>,
    last: Option<(f64, Vec<f64>)>,
    events: Vec<(f64, String)>,
}

impl PlotObserver {
    /// For a run of about `expected_samples` samples; keeps at most ~4000.
    pub fn new(expected_samples: usize) -> Self {
        PlotObserver {
            stride: expected_samples.div_ceil(4000).max(1),
            seen: 0,
            kept: Vec::new(),
            last: None,
            events: Vec::new(),
        }
    }
}

impl Observer for PlotObserver {
    fn chunk(&mut self, t_s: &[f64], values: &[f64], channels: usize) -> Result<(), Error> {
        let rows = values.chunks_exact(channels.max(1));
        for (t, row) in t_s.iter().zip(rows.clone()) {
            if self.seen.is_multiple_of(self.stride) {
                self.kept.push((*t, row.to_vec()));
            }
            self.seen += 1;
        }
        if let (Some(t), Some(row)) = (t_s.last(), rows.last()) {
            self.last = Some((*t, row.to_vec()));
        }
        Ok(())
    }

    fn event(&mut self, t_s: f64, _warn: bool, message: &str) -> Result<(), Error> {
        self.events.push((t_s, message.to_string()));
        Ok(())
    }
}

/// One panel of a time-history figure.
struct Trace {
    /// Axis label, with the unit.
    label: String,
    color: RGBColor,
    /// Index in each kept row.
    column: usize,
}

fn verdict_text(r: &SimReport) -> String {
    let d = &r.detection;
    if d.verdict == crate::detect::Verdict::Unexcited {
        return "detection: none (zero response: nothing excites the aircraft)".into();
    }
    format!(
        "detection: {} (σ = {:+.3} 1/s{}{})",
        d.verdict.name(),
        d.growth_rate,
        if d.frequency > 0.0 {
            format!(", ω = {:.2} rad/s", d.frequency)
        } else {
            String::new()
        },
        d.onset_time
            .map_or(String::new(), |t| format!(", onset t = {t:.2} s"))
    )
}

/// Stacked panels, one per trace, over time, with the events and the growth onset marked.
fn traces_chart<DB: DrawingBackend, R: AsRef<[f64]>>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    data: &[(f64, R)],
    traces: &[Trace],
    events: &[(f64, String)],
    onset: Option<f64>,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let mut root = root.clone();
    for line in title.lines() {
        root = root.titled(line, (FONT, 18)).map_err(e2s)?;
    }
    let panels = root.split_evenly((traces.len().max(1), 1));
    let t1 = data.last().map_or(1.0, |s| s.0).max(1e-6);
    for (k, (panel, tr)) in panels.iter().zip(traces).enumerate() {
        let i = tr.column;
        let val = |s: &(f64, R)| s.1.as_ref()[i];
        let (y0, y1) = pad(
            data.iter().map(val).fold(f64::INFINITY, f64::min),
            data.iter().map(val).fold(f64::NEG_INFINITY, f64::max),
            0.08,
        );
        let mut c = ChartBuilder::on(panel)
            .margin(8)
            .x_label_area_size(if k + 1 == traces.len() { 40 } else { 22 })
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..t1, y0..y1)
            .map_err(e2s)?;
        let mut mesh = c.configure_mesh();
        mesh.x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .y_desc(tr.label.as_str())
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 15));
        if k + 1 == traces.len() {
            mesh.x_desc("time t [s]");
        }
        mesh.draw().map_err(e2s)?;
        c.draw_series(LineSeries::new(
            data.iter().map(|s| (s.0, val(s))),
            tr.color.stroke_width(2),
        ))
        .map_err(e2s)?;
        if let Some(t) = onset {
            c.draw_series(std::iter::once(PathElement::new(
                vec![(t, y0), (t, y1)],
                BLACK.stroke_width(1),
            )))
            .map_err(e2s)?;
        }
        for (t, _) in events {
            c.draw_series(DashedLineSeries::new(
                vec![(*t, y0), (*t, y1)],
                5,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(e2s)?;
        }
        if k == 0 {
            for (j, (t, msg)) in events.iter().enumerate() {
                c.draw_series(std::iter::once(Text::new(
                    greek(&format!("t = {t:.2} s: {msg}")),
                    (0.01 * t1, y1 - (y1 - y0) * (0.1 + 0.12 * j as f64)),
                    (FONT, 13),
                )))
                .map_err(e2s)?;
            }
        }
    }
    Ok(())
}

impl PlotObserver {
    /// Draws the model's first three outputs (its DOFs when it has none) and the gust when
    /// there is one, with the verdict.
    pub fn finish(
        mut self,
        report: &SimReport,
        p: &crate::simulate::Prepared,
        path: &Path,
    ) -> Result<(), Error> {
        if let Some(l) = self.last.take()
            && self.kept.last().is_none_or(|k| k.0 < l.0)
        {
            self.kept.push(l);
        }
        let first = p.first_output();
        let outputs = p.channels.len() - first - 1;
        let mut cols: Vec<usize> = if outputs > 0 {
            (first..first + outputs).collect()
        } else {
            (0..p.model.dofs.len()).collect()
        };
        cols.truncate(3);
        let gust = p.channels.len() - 1;
        if self.kept.iter().any(|s| s.1[gust] != 0.0) {
            cols.push(gust);
        }
        let traces: Vec<Trace> = cols
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let c = &p.channels[i];
                Trace {
                    label: if c.unit.is_empty() {
                        greek(&c.name)
                    } else {
                        format!("{} [{}]", greek(&c.name), c.unit)
                    },
                    color: if i == gust { GREY } else { categorical(k) },
                    column: i,
                }
            })
            .collect();
        let ratio = report.settings.speed_ratio.map_or(String::new(), |r| {
            format!(" = {r:.4} {}", report.reference_symbol)
        });
        // Two lines: the scenario and speed, then the verdict (one line ran past both edges).
        let title = format!(
            "{}  |  V = {:.2} {}{ratio}\n{}",
            report.scenario,
            p.speed,
            p.model.units.speed(),
            verdict_text(report)
        );
        let (data, events) = (self.kept, self.events);
        render!(path, (1100, 900), |root| traces_chart(
            &root,
            &title,
            &data,
            &traces,
            &events,
            report.detection.onset_time
        ))
    }
}

/// Loop margins over speed (`flexfly margins --plot`): gain margins (both signs) and the phase
/// margin of each surface's loop against V / V_ref, the MIL-F-9490D requirement shaded.
pub fn margins(
    s: &crate::analysis::margins::MarginStudy,
    title: &str,
    path: &Path,
) -> Result<(), Error> {
    render!(path, (1000, 800), |root| margins_chart(&root, s, title))
}

fn margins_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &crate::analysis::margins::MarginStudy,
    title: &str,
) -> Res {
    root.fill(&WHITE).map_err(e2s)?;
    let root = root.titled(title, (FONT, 20)).map_err(e2s)?;
    let panels = root.split_evenly((2, 1));
    let r = s.reference_speed.unwrap_or(1.0);
    let x: Vec<f64> = s.points.iter().map(|p| p.margins.speed / r).collect();
    let (x0, x1) = pad(
        x.iter().copied().fold(f64::INFINITY, f64::min),
        x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        0.03,
    );
    let surfaces: Vec<String> = {
        let mut v: Vec<String> = Vec::new();
        for p in &s.points {
            if !v.contains(&p.margins.surface) {
                v.push(p.margins.surface.clone());
            }
        }
        v
    };
    let xdesc = match s.reference_speed {
        Some(_) => format!("V / {}", s.reference_symbol),
        None => "V".to_string(),
    };
    let limit = s.limit_speed / r;
    let ax = MarginsAxes {
        s,
        r,
        x0,
        x1,
        surfaces,
        xdesc,
        limit,
    };
    for (k, panel) in panels.iter().enumerate() {
        margins_panel(panel, &ax, k == 0)?;
    }
    Ok(())
}

/// What the two panels of the margins chart share: the study, the speed axis (V / V_ref from
/// x0 to x1, V_L at `limit`) and the surfaces in the order they first appear.
struct MarginsAxes<'a> {
    s: &'a crate::analysis::margins::MarginStudy,
    r: f64,
    x0: f64,
    x1: f64,
    surfaces: Vec<String>,
    xdesc: String,
    limit: f64,
}

/// One panel of the margins chart (gain margins with `gain`, else phase margins): its axes,
/// the requirement, V_L, the surfaces' margins and the legend.
fn margins_panel<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    ax: &MarginsAxes,
    gain: bool,
) -> Res {
    let (x0, x1, xdesc, limit) = (ax.x0, ax.x1, &ax.xdesc, ax.limit);
    // Phase margins by magnitude (the smallest |PM| at each speed): a sign flip between
    // two crossovers of similar margin is not a change in robustness.
    let (lim, low, ydesc) = if gain {
        (40.0, -40.0, "gain margin [dB]")
    } else {
        (180.0, 0.0, "phase margin |PM| [deg]")
    };
    let mut chart = ChartBuilder::on(panel)
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, low..lim)
        .map_err(e2s)?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(xdesc.as_str())
        .y_desc(ydesc)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 16))
        .draw()
        .map_err(e2s)?;
    // The requirement: the band a margin must stay out of, to V_L and above it.
    for (a, b, req) in [
        (x0, limit.min(x1), if gain { 6.0 } else { 45.0 }),
        (limit.max(x0), x1, if gain { 3.0 } else { 30.0 }),
    ] {
        if b > a {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a, if gain { -req } else { 0.0 }), (b, req)],
                    RGBColor(255, 200, 200).mix(0.5).filled(),
                )))
                .map_err(e2s)?;
        }
    }
    chart
        .draw_series(LineSeries::new(
            vec![(limit, low), (limit, lim)],
            BLACK.stroke_width(1),
        ))
        .map_err(e2s)?
        .label("V_L (the requirement's limit speed)")
        .legend(line_key(BLACK.stroke_width(1)));
    margins_series(&mut chart, ax, gain, lim)?;
    let corner = if gain {
        SeriesLabelPosition::LowerRight
    } else {
        SeriesLabelPosition::UpperRight
    };
    draw_legend_at(&mut chart, corner, 13)?;
    Ok(())
}

/// Each surface's margins over speed (up and down for the gain, |PM| for the phase), clipped
/// to the panel's `lim`, as lines with a point per speed.
fn margins_series<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    ax: &MarginsAxes,
    gain: bool,
    lim: f64,
) -> Res {
    let (s, r, surfaces) = (ax.s, ax.r, &ax.surfaces);
    for (j, name) in surfaces.iter().enumerate() {
        let colour = categorical(j);
        let pts = s.points.iter().filter(|p| &p.margins.surface == name);
        let series: Vec<Vec<(f64, f64)>> = if gain {
            vec![
                pts.clone()
                    .filter_map(|p| {
                        p.gain_margin_up_db
                            .map(|g| (p.margins.speed / r, g.min(lim)))
                    })
                    .collect(),
                pts.filter_map(|p| {
                    p.gain_margin_down_db
                        .map(|g| (p.margins.speed / r, g.max(-lim)))
                })
                .collect(),
            ]
        } else {
            vec![
                pts.filter_map(|p| p.phase_margin_deg.map(|m| (p.margins.speed / r, m.abs())))
                    .collect(),
            ]
        };
        for (i, pts) in series.into_iter().enumerate() {
            let style = colour.stroke_width(2);
            let drawn = chart
                .draw_series(LineSeries::new(pts.clone(), style))
                .map_err(e2s)?;
            if i == 0 {
                drawn.label(name.as_str()).legend(line_key(style));
            }
            chart
                .draw_series(
                    pts.iter()
                        .map(|&(a, b)| Circle::new((a, b), 3, colour.filled())),
                )
                .map_err(e2s)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regress_locus_marks_at_round_speeds() {
        // Five or so marks over the range, at 1, 2, 2.5 or 5 times a power of ten.
        assert_eq!(nice_step(1.15), 0.25);
        assert_eq!(nice_step(1.4), 0.25);
        assert_eq!(nice_step(1.0), 0.2);
        assert_eq!(nice_step(270.0), 50.0);
        assert_eq!(nice_step(40.0), 10.0);
        assert_eq!(nice_step(0.0), 1.0);
    }

    /// Fixed bug: the flutter onset of a locus without a reference speed printed a bare number
    /// ("V = 11.4876"). The marks and the onset name the speed unit.
    #[test]
    fn regress_a_locus_without_a_reference_speed_marks_speeds_in_units() {
        use crate::analysis::general;
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut m = crate::model::matrices::MatrixModel::load(
            &root.join("scenarios/models/typical_section.toml"),
        )
        .unwrap();
        m.reference_speed = None;
        let (rho, v0, v1) = (1.225, 2.5, 37.5);
        let pts = general::locus(&m, rho, v0, v1, 140).unwrap();
        let st = general::stability(&m, rho, v0, v1, 140).unwrap();
        let f = st
            .first_flutter()
            .expect("the typical section flutters below 37.5 m/s");
        let dir = tempfile::tempdir().unwrap();
        let svg = dir.path().join("l.svg");
        locus_general(&pts, Some(&st), "t", "m/s", &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        let words: Vec<&str> = text
            .split("</text>")
            .filter_map(|t| t.rsplit('>').next())
            .map(str::trim)
            .collect();
        assert!(
            words.iter().any(|w| w.starts_with("V [m/s] every ")),
            "{words:?}"
        );
        let onset = format!("flutter onset V = {:.4} m/s,", f.speed);
        assert!(
            words.iter().any(|w| w.starts_with(&onset)),
            "{onset} in {words:?}"
        );
    }

    #[test]
    fn regress_titles_name_the_swept_keys() {
        assert_eq!(key_title("aircraft.wing_position"), "wing position x");
        assert_eq!(key_title("flight.altitude"), "altitude");
    }
}
