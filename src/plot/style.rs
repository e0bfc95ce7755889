//! The one style every figure uses: the bundled font, the palette (categorical colours, the
//! stable/unstable colours shared with the Rerun recordings of `viz`, a sequential colormap),
//! axis-tick and label formatting, and the legend, placed where it covers the least data.

use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// The family name the bundled DejaVu Sans is registered under (it has the Greek glyphs).
pub(crate) const FONT: &str = "sans-serif";

/// Font sizes [px]. Nothing smaller than `SMALL`: below 13 px the rasterized glyphs of the
/// bitmap backend lose their spacing.
pub(crate) const TITLE: u32 = 22;
pub(crate) const AXIS_DESC: u32 = 17;
pub(crate) const TICK: u32 = 15;
pub(crate) const LEGEND: u32 = 14;
pub(crate) const SMALL: u32 = 13;

// The categorical palette (Tableau 10's first six, in this order everywhere): the pitch mode
// red, the bending mode blue, then green, purple, orange, brown.
pub(crate) const PITCH: RGBColor = RGBColor(214, 39, 40);
pub(crate) const BENDING: RGBColor = RGBColor(31, 119, 180);
pub(crate) const GREEN: RGBColor = RGBColor(44, 160, 44);
pub(crate) const PURPLE: RGBColor = RGBColor(148, 103, 189);
pub(crate) const ORANGE: RGBColor = RGBColor(255, 127, 14);
pub(crate) const BROWN: RGBColor = RGBColor(140, 86, 75);
pub(crate) const GREY: RGBColor = RGBColor(120, 120, 120);

/// Curves of no particular order (modes, surfaces, family members), one colour each.
pub(crate) const CATEGORICAL: [RGBColor; 6] = [PITCH, BENDING, GREEN, PURPLE, ORANGE, BROWN];

/// A stable pole, root or point: green, as `viz` records it to Rerun ([44, 160, 44]).
pub(crate) const STABLE: RGBColor = GREEN;
/// An unstable or unconverged one: grey, as in Rerun ([150, 150, 150]).
pub(crate) const UNSTABLE: RGBColor = RGBColor(150, 150, 150);
/// A physical (identified) mode: red, as in Rerun ([214, 39, 40]).
pub(crate) const IDENTIFIED: RGBColor = PITCH;

/// The `k`-th categorical colour (wrapping round).
pub(crate) fn categorical(k: usize) -> RGBColor {
    CATEGORICAL[k % CATEGORICAL.len()]
}

/// Viridis at 9 stops (matplotlib's values), for ordered curves and colour scales.
const VIRIDIS: [(f64, f64, f64); 9] = [
    (68.0, 1.0, 84.0),
    (71.0, 44.0, 122.0),
    (59.0, 81.0, 139.0),
    (44.0, 113.0, 142.0),
    (33.0, 144.0, 141.0),
    (39.0, 173.0, 129.0),
    (92.0, 200.0, 99.0),
    (170.0, 220.0, 50.0),
    (253.0, 231.0, 37.0),
];

/// Curve `i` of `n` ordered curves: viridis from dark purple to yellow-green. The last 8 % of
/// the map (pale yellow) is left out: on white it is hard to see.
pub(crate) fn sequential(i: usize, n: usize) -> RGBColor {
    let t = if n > 1 {
        0.92 * i as f64 / (n - 1) as f64
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A colour in CIE L*a*b* (D65): L* the lightness 0 ..= 100. For the palette's tests.
#[cfg(test)]
pub(crate) fn lab(c: RGBColor) -> (f64, f64, f64) {
    let lin = |v: u8| {
        let v = v as f64 / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    let (r, g, b) = (lin(c.0), lin(c.1), lin(c.2));
    let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    let f = |t: f64| {
        if t > 0.008856 {
            t.cbrt()
        } else {
            7.787 * t + 16.0 / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    (116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz))
}

/// The distance of two colours in CIE L*a*b* (Delta E 1976): about 2.3 is the smallest
/// difference a reader notices, above 10 two curves read as different colours.
#[cfg(test)]
pub(crate) fn delta_e(a: RGBColor, b: RGBColor) -> f64 {
    let (p, q) = (lab(a), lab(b));
    ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2) + (p.2 - q.2).powi(2)).sqrt()
}

/// Registers the bundled DejaVu Sans, so figures render the same on every machine (no system
/// fonts) and Greek letters have glyphs.
pub(crate) fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            include_bytes!("../../assets/fonts/DejaVuSans.ttf"),
        );
    });
}

/// Greek letters spelled out in a label (`omega_F`, `zeta`, `Lambda`) as their glyphs; a word
/// only where it stands alone or before `_` (not inside "betaine"), case as written.
pub fn greek(text: &str) -> String {
    const LETTERS: [(&str, &str); 14] = [
        ("alpha", "α"),
        ("beta", "β"),
        ("delta", "δ"),
        ("zeta", "ζ"),
        ("theta", "θ"),
        ("lambda", "λ"),
        ("Lambda", "Λ"),
        ("mu", "μ"),
        ("pi", "π"),
        ("rho", "ρ"),
        ("sigma", "σ"),
        ("tau", "τ"),
        ("omega", "ω"),
        ("Omega", "Ω"),
    ];
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        let word_len = rest
            .find(|c: char| !c.is_ascii_alphabetic())
            .unwrap_or(rest.len());
        let prev_alnum = out
            .chars()
            .last()
            .is_some_and(|c| c.is_ascii_alphanumeric());
        let word = &rest[..word_len];
        match LETTERS.iter().find(|(w, _)| *w == word) {
            Some((_, g)) if word_len > 0 && !prev_alnum => out.push_str(g),
            _ if word_len > 0 => out.push_str(word),
            _ => {
                let c = rest.chars().next().unwrap_or(' ');
                out.push(c);
                rest = &rest[c.len_utf8()..];
                continue;
            }
        }
        rest = &rest[word_len..];
    }
    out
}

/// An axis tick as a reader writes it: at most 6 significant digits, no trailing zeros ("10",
/// not "10.0"), and never "-0".
pub(crate) fn tick(x: &f64) -> String {
    if *x == 0.0 || !x.is_finite() || x.abs() < 1e-12 * (1.0 + x.abs()) {
        return if x.is_finite() {
            "0".into()
        } else {
            format!("{x}")
        };
    }
    let text = if (1e-4..1e6).contains(&x.abs()) {
        let decimals = (5.0 - x.abs().log10().floor()).max(0.0) as usize;
        let t = format!("{x:.decimals$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    } else {
        format!("{x:.2e}")
    };
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".into()
    } else {
        text
    }
}

/// A tick on an axis of whole numbers (model orders): the integers only, none between them.
pub(crate) fn integer_tick(x: &f64) -> String {
    if (x - x.round()).abs() < 1e-9 {
        format!("{}", x.round() as i64)
    } else {
        String::new()
    }
}

/// A real number with `decimals` decimals, "-0.0000" written "0.0000".
fn fixed(x: f64, decimals: usize) -> String {
    let t = format!("{x:.decimals$}");
    if t.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        t.trim_start_matches('-').to_string()
    } else {
        t
    }
}

/// A complex root as a reader writes it, "0.0036 + 23.807i" or "-1.2000 - 3.400i" (no sign on
/// a rounded zero, spaces around the operator), `re` and `im` decimals.
pub fn complex(z: crate::eigen::C64, re: usize, im: usize) -> String {
    let (r, i) = (fixed(z.re, re), fixed(z.im.abs(), im));
    let op = if z.im < 0.0 && i.chars().any(|c| c.is_ascii_digit() && c != '0') {
        '-'
    } else {
        '+'
    };
    format!("{r} {op} {i}i")
}

/// A scenario's name for a figure over a range of `symbols` (e.g. "x", "d") and speeds: the
/// parts that name one value of them dropped ("x = 0.45", "tail d = -1.5", "0.90 V_DC",
/// "at 0.80 V_DC"), as the figure shows a whole range. "Case 1: wing/canard, x = 0.45, 0.90
/// V_DC" over speed and x is "Case 1: wing/canard". A speed in units goes too, with a
/// parenthetical right after it that starts with a number: "Typical section at 30 m/s (0.92 of
/// its flutter speed), released" is "Typical section, released".
pub fn range_title(name: &str, symbols: &[&str]) -> String {
    let is_num = |w: &str| {
        let w = w.trim_end_matches([',', ':', ')']);
        !w.is_empty() && w.parse::<f64>().is_ok()
    };
    let name = without_speeds(name, &is_num);
    let words: Vec<&str> = name.split(' ').collect();
    let mut keep = vec![true; words.len()];
    let mut i = 0;
    while i < words.len() {
        let w = words[i];
        // "<number> V_DC" (also V_F, V_ref), with a leading "at".
        if is_num(w) && words.get(i + 1).is_some_and(|n| n.starts_with("V_")) {
            keep[i] = false;
            keep[i + 1] = false;
            if i > 0 && words[i - 1] == "at" {
                keep[i - 1] = false;
            }
            i += 2;
            continue;
        }
        // "<symbol> = <number>", with a leading "wing"/"tail"/"canard".
        if symbols.contains(&w)
            && words.get(i + 1) == Some(&"=")
            && words.get(i + 2).is_some_and(|n| is_num(n))
        {
            keep[i] = false;
            keep[i + 1] = false;
            keep[i + 2] = false;
            if i > 0 && matches!(words[i - 1], "wing" | "tail" | "canard" | "stabilizer") {
                keep[i - 1] = false;
            }
            i += 3;
            continue;
        }
        i += 1;
    }
    // Rejoin, then tidy the punctuation the dropped parts leave ("a, , b", "a,: b", "a, (").
    let mut out: Vec<String> = Vec::new();
    for (k, w) in words.iter().enumerate() {
        if keep[k] {
            out.push((*w).to_string());
        } else {
            // A dropped word's trailing punctuation (":" of "V_DC:") stays with the text before.
            let p: String = w
                .chars()
                .rev()
                .take_while(|c| [':', ')'].contains(c))
                .collect();
            if let Some(last) = out.last_mut()
                && !p.is_empty()
            {
                last.push_str(&p.chars().rev().collect::<String>());
            }
        }
    }
    let mut s = out.join(" ");
    for (a, b) in [
        (", ,", ","),
        (",:", ":"),
        (", :", ":"),
        (" ,", ","),
        (",)", ")"),
        (", (", " ("),
    ] {
        while s.contains(a) {
            s = s.replace(a, b);
        }
    }
    s.trim_end_matches([',', ' '])
        .replace("( ", "(")
        .replace(" )", ")")
}

/// Speed units a scenario name may give a speed in.
const SPEED_UNITS: [&str; 6] = ["m/s", "ft/s", "kn", "kt", "km/h", "mph"];

/// `name` without each "[at] <number> <speed unit>" and a "(<number> ...)" right after it; the
/// punctuation after the dropped part stays ("at 30 m/s, a" is ", a").
fn without_speeds(name: &str, is_num: &dyn Fn(&str) -> bool) -> String {
    let words: Vec<&str> = name.split(' ').collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let unit = words
            .get(i + 1)
            .map(|u| u.trim_end_matches([',', ':', ';']));
        if !(is_num(words[i]) && unit.is_some_and(|u| SPEED_UNITS.contains(&u))) {
            out.push(words[i].to_string());
            i += 1;
            continue;
        }
        if out.last().is_some_and(|w| w == "at") {
            out.pop();
        }
        let unit_word = words[i + 1];
        let mut tail = unit_word[unit.map_or(0, str::len)..].to_string();
        i += 2;
        let opens = words
            .get(i)
            .is_some_and(|w| w.starts_with('(') && is_num(w.trim_start_matches('(')));
        if tail.is_empty()
            && opens
            && let Some(k) = (i..words.len()).find(|&k| words[k].contains(')'))
        {
            let close = words[k];
            tail = close[close.find(')').map_or(close.len(), |p| p + 1)..].to_string();
            i = k + 1;
        }
        match out.last_mut() {
            Some(last) => last.push_str(&tail),
            None if !tail.is_empty() => out.push(tail),
            None => {}
        }
    }
    out.join(" ")
}

/// A legend key for a solid line: 24 px of `style`.
pub(crate) fn line_key(style: ShapeStyle) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style)
}

/// A legend key for a dashed line: 24 px in dashes of 7 with gaps of 5, as the curves (one
/// polyline through the dash ends was drawn solid).
pub(crate) fn dash_key(
    style: ShapeStyle,
) -> impl Fn((i32, i32)) -> DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32> {
    move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 7, 5, style)
}

/// What a chart's legend must not cover: the labels it will show (to size the box) and the
/// data drawn, as polylines and markers in the chart's coordinates.
#[derive(Default)]
pub(crate) struct Keys {
    pub labels: Vec<String>,
    pub curves: Vec<Vec<(f64, f64)>>,
}

impl Keys {
    /// Records a labelled series and its data; returns the label, for `.label(..)`.
    pub fn add(&mut self, label: impl Into<String>, data: &[(f64, f64)]) -> String {
        let l = label.into();
        self.labels.push(l.clone());
        self.curves.push(data.to_vec());
        l
    }

    /// Records data that has no legend entry.
    pub fn data(&mut self, data: &[(f64, f64)]) {
        self.curves.push(data.to_vec());
    }
}

/// Padding and key column of plotters' legend box [px] (SeriesLabelStyle's defaults).
const LEGEND_MARGIN: i32 = 10;
const LEGEND_KEY: i32 = 30;

/// The legend positions tried, in order of preference (the top corners first: the eye looks
/// there), and their box origin in an area of `area` px for a box of `size` px, as plotters
/// lays them out (5 px from the edges).
const CORNERS: [SeriesLabelPosition; 8] = [
    SeriesLabelPosition::UpperRight,
    SeriesLabelPosition::UpperLeft,
    SeriesLabelPosition::LowerRight,
    SeriesLabelPosition::LowerLeft,
    SeriesLabelPosition::UpperMiddle,
    SeriesLabelPosition::LowerMiddle,
    SeriesLabelPosition::MiddleRight,
    SeriesLabelPosition::MiddleLeft,
];

fn corner_origin(p: &SeriesLabelPosition, area: (i32, i32), size: (i32, i32)) -> (i32, i32) {
    use SeriesLabelPosition::*;
    let x = match p {
        UpperLeft | MiddleLeft | LowerLeft => 5,
        UpperMiddle | MiddleMiddle | LowerMiddle => (area.0 - size.0) / 2,
        _ => area.0 - size.0 - 5,
    };
    let y = match p {
        UpperLeft | UpperMiddle | UpperRight => 5,
        MiddleLeft | MiddleMiddle | MiddleRight => (area.1 - size.1) / 2,
        _ => area.1 - size.1 - 5,
    };
    (x, y)
}

/// Of the legend positions, the one whose box (`size` px in a plotting area of `area` px)
/// covers the fewest of the data's pixels `data` (relative to the area's top left), with a
/// clearance of 6 px; ties go to the earlier position. Returns it and how many it covers.
pub(crate) fn legend_position(
    area: (i32, i32),
    size: (i32, i32),
    data: &[(i32, i32)],
) -> (SeriesLabelPosition, usize) {
    let clear = 6;
    let mut best = (CORNERS[0].clone(), usize::MAX);
    for p in CORNERS.iter() {
        let (x, y) = corner_origin(p, area, size);
        let covered = data
            .iter()
            .filter(|q| {
                q.0 >= x - clear
                    && q.0 <= x + size.0 + clear
                    && q.1 >= y - clear
                    && q.1 <= y + size.1 + clear
            })
            .count();
        if covered < best.1 {
            best = (p.clone(), covered);
        }
    }
    best
}

/// The pixels of polylines given as pixel vertices, every 3 px along each segment (a curve
/// between two far vertices crosses the boxes between them too).
pub(crate) fn densify(lines: &[Vec<(i32, i32)>]) -> Vec<(i32, i32)> {
    let mut out = Vec::new();
    for l in lines {
        if let [only] = l.as_slice() {
            out.push(*only);
        }
        for w in l.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = ((b.0 - a.0) as f64).hypot((b.1 - a.1) as f64);
            let n = (len / 3.0).ceil().clamp(1.0, 4000.0) as i32;
            for k in 0..=n {
                let f = k as f64 / n as f64;
                out.push((
                    a.0 + ((b.0 - a.0) as f64 * f).round() as i32,
                    a.1 + ((b.1 - a.1) as f64 * f).round() as i32,
                ));
            }
        }
    }
    out
}

/// The size [px] of plotters' legend box for `labels` in the legend font of `font_size`.
pub(crate) fn legend_size(labels: &[String], font_size: u32) -> (i32, i32) {
    let mut text = MultiLineText::<_, &str>::new((0, 0), (FONT, font_size));
    for l in labels {
        text.push_line(l.as_str());
    }
    let (w, h) = text
        .estimate_dimension()
        .unwrap_or((200, 20 * labels.len() as i32));
    (w + LEGEND_KEY + 2 * LEGEND_MARGIN, h + 2 * LEGEND_MARGIN)
}

/// The top of a vertical axis from `y0` that leaves a band of `band_px` pixels (of a plotting
/// area `plot_px` high) above `ymax`, the data's top: a legend there covers nothing.
pub(crate) fn headroom(y0: f64, ymax: f64, band_px: i32, plot_px: i32) -> f64 {
    let f = (band_px as f64 / plot_px.max(1) as f64).clamp(0.0, 0.6);
    y0 + (ymax - y0) / (1.0 - f)
}

/// The legend box every figure draws (translucent white with a black border) at `position`.
pub(crate) fn draw_legend_at<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
    font_size: u32,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FONT, font_size))
        .draw()
        .map_err(|e| e.to_string())
}

/// Draws the legend where it covers the least of `keys`' data (legend_position). `extra` are
/// data of a second coordinate system already in pixels relative to the plotting area.
pub(crate) fn draw_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, super::Xy>,
    keys: &Keys,
    extra: &[(i32, i32)],
    font_size: u32,
) -> Result<(SeriesLabelPosition, usize), String> {
    let area = chart.plotting_area().strip_coord_spec();
    let (w, h) = area.dim_in_pixel();
    let size = legend_size(&keys.labels, font_size);
    let mut data = densify(&to_pixels(chart, &keys.curves));
    data.extend_from_slice(extra);
    let (p, covered) = legend_position((w as i32, h as i32), size, &data);
    draw_legend_at(chart, p.clone(), font_size)?;
    Ok((p, covered))
}

/// Polylines in chart coordinates as pixels relative to the plotting area's top left.
pub(crate) fn to_pixels<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, super::Xy>,
    curves: &[Vec<(f64, f64)>],
) -> Vec<Vec<(i32, i32)>> {
    let base = chart.plotting_area().get_base_pixel();
    curves
        .iter()
        .map(|c| {
            c.iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|p| {
                    let q = chart.backend_coord(p);
                    (q.0 - base.0, q.1 - base.1)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eigen::C64;

    #[test]
    fn regress_integer_ticks_print_no_decimals() {
        // Model orders on the stabilization diagram: "10", never "10.0"; no label between.
        assert_eq!(integer_tick(&10.0), "10");
        assert_eq!(integer_tick(&0.0), "0");
        assert_eq!(integer_tick(&2.5), "");
        assert_eq!(tick(&10.0), "10");
        assert_eq!(tick(&-0.0), "0");
        assert_eq!(tick(&-1e-17), "0");
        assert_eq!(tick(&0.25), "0.25");
    }

    #[test]
    fn regress_complex_root_has_no_negative_zero_and_spaced_sign() {
        assert_eq!(
            complex(C64::new(-0.00001, 35.599), 4, 3),
            "0.0000 + 35.599i"
        );
        assert_eq!(complex(C64::new(0.0036, 23.807), 4, 3), "0.0036 + 23.807i");
        assert_eq!(complex(C64::new(-1.2, -3.4), 4, 3), "-1.2000 - 3.400i");
        // A negative imaginary part that rounds to zero: no sign either.
        assert_eq!(complex(C64::new(1.0, -1e-9), 1, 2), "1.0 + 0.00i");
    }

    #[test]
    fn regress_greek_letters_as_glyphs() {
        assert_eq!(greek("frequency omega_F / omega_0"), "frequency ω_F / ω_0");
        assert_eq!(greek("damping ratio zeta"), "damping ratio ζ");
        assert_eq!(greek("Re(s) = sigma [1/s]"), "Re(s) = σ [1/s]");
        assert_eq!(greek("wing sweep Lambda [deg]"), "wing sweep Λ [deg]");
        // Not inside words or identifiers.
        assert_eq!(greek("betaine x2pi omegas"), "betaine x2pi omegas");
    }

    #[test]
    fn regress_range_title_drops_the_single_configuration() {
        let s = &["x", "d"];
        assert_eq!(
            range_title("Case 1: wing/canard, x = 0.45, 0.90 V_DC", s),
            "Case 1: wing/canard"
        );
        assert_eq!(
            range_title("Case 1 at 0.80 V_DC: decaying response", &[]),
            "Case 1: decaying response"
        );
        assert_eq!(
            range_title("Case 2, x = 0.30, tail d = -1.5 (Figs. 9, 10)", s),
            "Case 2 (Figs. 9, 10)"
        );
        // Only the swept symbols go: d stays when only x is swept.
        assert_eq!(
            range_title("Case 2: wing/tail, x = 0.30, d = -1.5", &["x"]),
            "Case 2: wing/tail, d = -1.5"
        );
        assert_eq!(range_title("Typical section", s), "Typical section");
        // A speed in units, with the parenthetical that qualifies it.
        assert_eq!(
            range_title(
                "Typical section at 30 m/s (0.92 of its flutter speed), released with 1 deg of pitch",
                &[]
            ),
            "Typical section, released with 1 deg of pitch"
        );
        assert_eq!(
            range_title("Lag section at 25.5 m/s: a gust", &[]),
            "Lag section: a gust"
        );
        assert_eq!(range_title("Glider, 120 kn", &[]), "Glider");
        // Numbers in other units stay.
        assert_eq!(
            range_title("Wing of 30 m span (1 deg twist)", &[]),
            "Wing of 30 m span (1 deg twist)"
        );
    }

    #[test]
    fn regress_legend_position_avoids_the_data() {
        let area = (900, 600);
        let size = (300, 120);
        // A curve along the top edge from left to right and down the right side: only the
        // lower left corner is free.
        let mut line = vec![(0, 10), (890, 10), (890, 590)];
        let pts = densify(&[std::mem::take(&mut line)]);
        let (p, covered) = legend_position(area, size, &pts);
        assert_eq!(covered, 0);
        assert!(matches!(p, SeriesLabelPosition::LowerLeft), "{p:?}");
        // Data in the upper right only: the preferred free corner, upper left.
        let pts = densify(&[vec![(700, 20), (880, 100)]]);
        let (p, covered) = legend_position(area, size, &pts);
        assert_eq!(covered, 0);
        assert!(matches!(p, SeriesLabelPosition::UpperLeft), "{p:?}");
        // Nothing free: the fewest covered.
        let grid: Vec<(i32, i32)> = (0..90)
            .flat_map(|i| (0..60).map(move |j| (i * 10, j * 10)))
            .filter(|q| !(q.0 > 580 && q.1 > 460))
            .collect();
        let (p, _) = legend_position(area, size, &grid);
        assert!(matches!(p, SeriesLabelPosition::LowerRight), "{p:?}");
    }

    #[test]
    fn regress_densify_fills_long_segments() {
        // Two far vertices: the points between are there, every 3 px at most.
        let pts = densify(&[vec![(0, 0), (300, 0)]]);
        assert!(pts.len() >= 100);
        assert!(pts.contains(&(150, 0)) || pts.iter().any(|p| (p.0 - 150).abs() <= 2));
    }

    #[test]
    fn regress_sequential_palette_distinct_for_eleven_curves() {
        // Gust loads draws 11 or 12 curves: every pair at least Delta E 8 apart (distinct
        // at a glance), in order of lightness.
        for n in [11, 12] {
            let c: Vec<RGBColor> = (0..n).map(|i| sequential(i, n)).collect();
            let mut min = f64::INFINITY;
            for i in 0..n {
                for j in i + 1..n {
                    min = min.min(delta_e(c[i], c[j]));
                }
            }
            assert!(min > 8.0, "n = {n}: min Delta E {min}");
            assert!(
                c.windows(2).all(|w| lab(w[1]).0 > lab(w[0]).0),
                "not ordered"
            );
        }
        // The categorical palette's colours are far apart too.
        for (i, a) in CATEGORICAL.iter().enumerate() {
            for b in &CATEGORICAL[i + 1..] {
                assert!(delta_e(*a, *b) > 20.0);
            }
        }
    }

    #[test]
    fn regress_stable_colour_is_reruns_green() {
        // viz::record_identification logs stable poles as [44, 160, 44].
        assert_eq!((STABLE.0, STABLE.1, STABLE.2), (44, 160, 44));
        assert_eq!((UNSTABLE.0, UNSTABLE.1, UNSTABLE.2), (150, 150, 150));
    }

    #[test]
    fn regress_headroom_leaves_the_band_free() {
        // 120 px of 600 above the data: the data's top at 80 % of the axis.
        let y1 = headroom(0.0, 80.0, 120, 600);
        assert!((y1 - 100.0).abs() < 1e-9);
    }
}
