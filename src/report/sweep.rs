//! Sweep outputs: JSON (with shards and their merge), the table or map, and CSV rows.

use serde_json::{Value, json};

use crate::analysis::general::Stability;
use crate::error::Error;
use crate::shard::Shard;
use crate::stability::Critical;
use crate::sweep::{Axis, Point, SweepResult};
use crate::units::Units;

/// The sweep JSON: `{"param", "points": [{"value", ["value2",] ...stability JSON...}]}` plus
/// the grid and search settings (what `merge` checks shards against); a shard adds `"shard"`.
pub fn to_json<S: SweepRow>(r: &SweepResult<S>) -> Value {
    let s = &r.spec;
    let axis = |a: &Axis| json!({"key": a.key, "from": a.from, "to": a.to, "steps": a.steps});
    let mut root = json!({
        "scenario": r.scenario,
        "scenario_fingerprint": r.fingerprint,
        "param": s.axis.key,
        "axis": axis(&s.axis),
        "search": {"from": s.search.from_ratio, "to": s.search.to_ratio, "steps": s.search.steps, "rel_tol": s.search.rel_tol},
        "points": r.points.iter().map(point_json).collect::<Vec<_>>(),
    });
    if let Some(a2) = &s.axis2 {
        root["param2"] = json!(a2.key);
        root["axis2"] = axis(a2);
    }
    if r.shard != Shard::WHOLE {
        let range = r.shard.range(s.len());
        root["shard"] = json!({"index": r.shard.index, "count": r.shard.count, "first": range.start, "points_total": s.len()});
    }
    root
}

fn point_json<S: SweepRow>(p: &Point<S>) -> Value {
    let mut v = match &p.result {
        Ok(st) => st.json(p.units),
        Err(e) => json!({"error": e}),
    };
    v["value"] = json!(p.value);
    if let Some(v2) = p.value2 {
        v["value2"] = json!(v2);
    }
    v
}

/// Joins shard JSON documents (any order) into the unsharded sweep's JSON. Every shard of one
/// sweep must be present exactly once, and all must describe the same sweep.
pub fn merge(docs: &[(String, Value)]) -> Result<Value, Error> {
    let Some((first_name, first)) = docs.first() else {
        return Err(Error::NoShards);
    };
    let h0 = sweep_header(first);
    let whole = shard_of(first_name, first)?;
    let (count, total) = (whole.count, whole.points_total);
    let mut slots: Vec<Option<(usize, &Value)>> = vec![None; count];
    for (name, doc) in docs {
        let s = check_shard(name, doc, &h0, first_name, (count, total))?;
        let (k, n) = (s.index, s.count);
        if slots[k - 1].replace((k, doc)).is_some() {
            return Err(merge_error(name, format!("shard {k}/{n} given twice")));
        }
    }
    let missing: Vec<String> = slots
        .iter()
        .enumerate()
        .filter(|(_, s)| s.is_none())
        .map(|(i, _)| format!("{}/{count}", i + 1))
        .collect();
    if !missing.is_empty() {
        return Err(Error::MissingShards { missing });
    }
    let mut out = h0;
    let points: Vec<Value> = slots
        .into_iter()
        .flatten()
        .flat_map(|(_, d)| d["points"].as_array().cloned().unwrap_or_default())
        .collect();
    out["points"] = Value::Array(points);
    Ok(out)
}

/// What is wrong with the shard file `name`.
fn merge_error(name: &str, why: String) -> Error {
    Error::BadData {
        file: name.into(),
        what: why,
    }
}

/// A sweep document without its points and shard: what every shard of one sweep shares.
fn sweep_header(v: &Value) -> Value {
    let mut h = v.clone();
    if let Some(m) = h.as_object_mut() {
        m.remove("points");
        m.remove("shard");
    }
    h
}

/// Where a document sits in its sweep (`"shard"`; an unsharded sweep is shard 1 of 1).
struct ShardPos {
    /// 1-based.
    index: usize,
    count: usize,
    /// The index of its first point in the whole sweep.
    first: usize,
    points_total: usize,
}

fn shard_of(name: &str, v: &Value) -> Result<ShardPos, Error> {
    let s = &v["shard"];
    if !v["points"].is_array() {
        return Err(merge_error(
            name,
            "expected a sweep JSON document (with `points`)".into(),
        ));
    }
    if s.is_null() {
        return Ok(ShardPos {
            index: 1,
            count: 1,
            first: 0,
            points_total: v["points"].as_array().map_or(0, |p| p.len()),
        });
    }
    let num = |k: &str| {
        s[k].as_u64().map(|x| x as usize).ok_or_else(|| {
            merge_error(
                name,
                format!("`shard.{k}`: expected a non-negative integer"),
            )
        })
    };
    Ok(ShardPos {
        index: num("index")?,
        count: num("count")?,
        first: num("first")?,
        points_total: num("points_total")?,
    })
}

/// Checks that shard file `name` belongs to the sweep of `first_name` (header `h0`, `count`
/// shards of `total` points) and holds exactly its share of the points.
fn check_shard(
    name: &str,
    doc: &Value,
    h0: &Value,
    first_name: &str,
    (count, total): (usize, usize),
) -> Result<ShardPos, Error> {
    if sweep_header(doc) != *h0 {
        return Err(merge_error(
            name,
            format!(
                "a different sweep from {first_name} (scenario content, parameters, grid or search differ)"
            ),
        ));
    }
    let s = shard_of(name, doc)?;
    let (k, n, first_index, t) = (s.index, s.count, s.first, s.points_total);
    if n != count || t != total || k == 0 || k > n {
        return Err(merge_error(
            name,
            format!("shard {k}/{n} of {t} points does not belong with {count} shards of {total}"),
        ));
    }
    let expected = Shard { index: k, count: n }.range(total);
    let pts = doc["points"].as_array().map_or(0, |p| p.len());
    if first_index != expected.start || pts != expected.len() {
        return Err(merge_error(
            name,
            format!(
                "shard {k}/{n}: expected {} points from index {}, found {pts} from {first_index}",
                expected.len(),
                expected.start
            ),
        ));
    }
    Ok(s)
}

/// The sweep back from its JSON (a `merge` result or an unsharded `--json`), so merged shards
/// can be tabulated, written as CSV and plotted like a sweep run in one piece.
pub fn from_json<S: SweepRow>(v: &Value) -> Result<SweepResult<S>, Error> {
    let bad = |what: &str| Error::NotASweep { what: what.into() };
    let axis = |a: &Value| -> Result<Axis, Error> {
        Ok(Axis {
            key: a["key"]
                .as_str()
                .ok_or_else(|| bad("`axis.key`"))?
                .to_string(),
            from: a["from"].as_f64().ok_or_else(|| bad("`axis.from`"))?,
            to: a["to"].as_f64().ok_or_else(|| bad("`axis.to`"))?,
            steps: a["steps"].as_u64().ok_or_else(|| bad("`axis.steps`"))? as usize,
        })
    };
    let s = &v["search"];
    let num = |k: &str| s[k].as_f64().ok_or_else(|| bad(&format!("`search.{k}`")));
    let spec = crate::sweep::SweepSpec {
        axis: axis(&v["axis"])?,
        axis2: if v["axis2"].is_null() {
            None
        } else {
            Some(axis(&v["axis2"])?)
        },
        search: crate::stability::SearchOptions {
            from_ratio: num("from")?,
            to_ratio: num("to")?,
            steps: num("steps")? as usize,
            rel_tol: num("rel_tol")?,
        },
    };
    let first = v["shard"]["first"].as_u64().unwrap_or(0) as usize;
    let points = v["points"]
        .as_array()
        .ok_or_else(|| bad("`points`"))?
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let result = match p["error"].as_str() {
                Some(e) => Err(e.to_string()),
                None => Ok(S::parse(p).map_err(|e| bad(&format!("point {i}: {e}")))?),
            };
            Ok(Point {
                index: first + i,
                value: p["value"]
                    .as_f64()
                    .ok_or_else(|| bad(&format!("point {i}: `value`")))?,
                value2: p["value2"].as_f64(),
                units: serde_json::from_value(p["units"].clone())
                    .unwrap_or(crate::units::Units::Us),
                result,
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let shard = match (v["shard"]["index"].as_u64(), v["shard"]["count"].as_u64()) {
        (Some(k), Some(n)) => Shard {
            index: k as usize,
            count: n as usize,
        },
        _ => Shard::WHOLE,
    };
    Ok(SweepResult {
        scenario: v["scenario"].as_str().unwrap_or_default().to_string(),
        fingerprint: v["scenario_fingerprint"]
            .as_str()
            .unwrap_or_default()
            .to_string(),
        spec,
        shard,
        points,
    })
}

/// Fixed-width table of a 1-D sweep, or a map of the critical instability for a 2-D one.
pub fn to_text<S: SweepRow>(r: &SweepResult<S>) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: sweep of {}{}",
        r.scenario,
        r.spec.axis.key,
        r.spec
            .axis2
            .as_ref()
            .map_or(String::new(), |a| format!(" x {}", a.key))
    );
    let units = r
        .points
        .first()
        .map_or(crate::units::Units::Us, |p| p.units);
    let sample = first_ok(r);
    if r.spec.axis2.is_none() {
        let _ = writeln!(s, "{}", S::legend(units, sample));
    }
    if let Some(a2) = &r.spec.axis2 {
        let _ = writeln!(
            s,
            "critical instability and {} (F flutter, D divergence, U unstable at low speed, - none); rows {}, columns {}",
            S::map_speed(units, sample),
            r.spec.axis.key,
            a2.key
        );
        let _ = write!(s, "{:>10}", "");
        for c in (0..a2.steps).map(|j| a2.value(j)) {
            let _ = write!(s, " {c:>8.4}");
        }
        s.push('\n');
        let mut row = usize::MAX;
        for p in &r.points {
            let i = p.index / a2.steps;
            if i != row {
                if row != usize::MAX {
                    s.push('\n');
                }
                row = i;
                let _ = write!(s, "{:>10.4}", p.value);
                for _ in 0..(p.index % a2.steps) {
                    let _ = write!(s, " {:>8}", "");
                }
            }
            let cell = match &p.result {
                Ok(st) => st.cell(),
                Err(_) => "error".into(),
            };
            let _ = write!(s, " {cell:>8}");
        }
        s.push('\n');
    } else {
        let _ = writeln!(s, "{:>12} {}", "value", S::table_header(sample));
        for p in &r.points {
            match &p.result {
                Ok(st) => _ = writeln!(s, "{:>12.6} {}", p.value, st.table_row()),
                Err(e) => _ = writeln!(s, "{:>12.6} error: {e}", p.value),
            }
        }
    }
    s
}

/// The first point that succeeded: what decides the columns.
fn first_ok<S>(r: &SweepResult<S>) -> Option<&S> {
    r.points.iter().find_map(|p| p.result.as_ref().ok())
}

/// Writes the sweep as CSV (atomically): the swept keys, then [`SweepRow::csv_columns`].
pub fn write_csv<S: SweepRow>(r: &SweepResult<S>, path: &std::path::Path) -> Result<(), Error> {
    crate::io::write_atomic(path, |w| {
        let mut c = csv::Writer::from_writer(w);
        let mut head: Vec<String> = vec![
            r.spec.axis.key.clone(),
            r.spec
                .axis2
                .as_ref()
                .map_or("value2".into(), |a| a.key.clone()),
        ];
        head.extend(S::csv_columns(first_ok(r)).iter().map(|s| s.to_string()));
        c.write_record(&head)?;
        for row in csv_rows(r) {
            c.write_record(&row)?;
        }
        c.flush()
    })
}

/// The CSV rows (value, value2, then [`SweepRow::csv_columns`]; empty fields for absent values).
pub fn csv_rows<S: SweepRow>(r: &SweepResult<S>) -> Vec<Vec<String>> {
    r.points
        .iter()
        .map(|p| {
            let mut row = vec![format!("{:?}", p.value), opt_field(p.value2)];
            match &p.result {
                Ok(st) => row.extend(st.csv_fields()),
                Err(_) => row.extend(S::csv_columns(first_ok(r)).iter().map(|c| {
                    if *c == "critical" {
                        "error".to_string()
                    } else {
                        String::new()
                    }
                })),
            }
            row
        })
        .collect()
}

fn opt_field(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:?}"))
}

/// What one point of a sweep is, for the table, the map, the CSV and the JSON. `sample` is a
/// point of the sweep (the first that succeeded): what the columns are can depend on the model.
pub trait SweepRow: Sized {
    /// CSV columns after the two swept keys.
    fn csv_columns(sample: Option<&Self>) -> Vec<&'static str>;
    fn json(&self, units: Units) -> Value;
    fn parse(v: &Value) -> Result<Self, String>;
    /// The line above a 1-D table.
    fn legend(units: Units, sample: Option<&Self>) -> String;
    /// What a map cell's number is.
    fn map_speed(units: Units, sample: Option<&Self>) -> String;
    /// A map cell: `F0.923`, `D1.200`, `U` or `-`.
    fn cell(&self) -> String;
    fn table_header(sample: Option<&Self>) -> String;
    fn table_row(&self) -> String;
    fn csv_fields(&self) -> Vec<String>;
}

fn opt(x: Option<f64>, w: usize) -> String {
    x.map_or(format!("{:>w$}", "-"), |v| format!("{v:>w$.4}"))
}

/// The paper aircraft's columns after every model's (its closed forms, Figs. 6-8).
const PAPER_CSV_COLUMNS: [&str; 5] = [
    "v_dc",
    "flutter_frequency_ratio",
    "divergence_static_ratio",
    "static_margin_l",
    "static_margin_chord",
];

fn is_paper(sample: Option<&Stability>) -> bool {
    sample.is_some_and(|s| s.paper.is_some())
}

impl SweepRow for Stability {
    fn csv_columns(sample: Option<&Self>) -> Vec<&'static str> {
        let mut c = vec![
            "flutter_speed",
            "flutter_speed_ratio",
            "flutter_frequency_rad_s",
            "reduced_frequency",
            "flutter_mode",
            "divergence_speed",
            "divergence_speed_ratio",
            "critical",
            "critical_speed",
        ];
        if is_paper(sample) {
            c.extend(PAPER_CSV_COLUMNS);
        }
        c
    }

    fn json(&self, units: Units) -> Value {
        let mut v = serde_json::to_value(self).unwrap_or(Value::Null);
        v["units"] = json!(units);
        v
    }

    fn parse(v: &Value) -> Result<Self, String> {
        let mut v = v.clone();
        if let Some(m) = v.as_object_mut() {
            m.remove("units");
            m.remove("value");
            m.remove("value2");
        }
        serde_json::from_value(v).map_err(|e| e.to_string())
    }

    fn legend(units: Units, sample: Option<&Self>) -> String {
        if is_paper(sample) {
            format!(
                "(speeds in {}; ratios of each point's V_DC; V_DA Eq. (4) static divergence, SM static margin)",
                units.speed()
            )
        } else {
            format!(
                "(speeds in {}; ratios of the model's reference speed where it has one)",
                units.speed()
            )
        }
    }

    fn map_speed(units: Units, sample: Option<&Self>) -> String {
        if is_paper(sample) {
            "V/V_DC".into()
        } else {
            format!("V [{}]", units.speed())
        }
    }

    fn cell(&self) -> String {
        // The paper aircraft's map reads in V/V_DC, as its figures do.
        let v = match (&self.paper, self.critical_speed) {
            (Some(p), Some(v)) => Some(v / p.v_dc),
            (_, v) => v,
        };
        match (self.critical, v) {
            (Critical::Flutter, Some(v)) => format!("F{v:.3}"),
            (Critical::Divergence, Some(v)) => format!("D{v:.3}"),
            (Critical::UnstableAtLowSpeed, _) => "U".into(),
            _ => "-".into(),
        }
    }

    fn table_header(sample: Option<&Self>) -> String {
        let r = sample.map_or("V_ref", Stability::reference_symbol);
        let mut h = format!(
            "{:>10} {:>9} {:>10} {:>8} {:>10} {:>9}",
            "V_F",
            format!("V_F/{r}"),
            "w_F [r/s]",
            "k",
            "V_D",
            format!("V_D/{r}")
        );
        if is_paper(sample) {
            h += &format!(
                " {:>9} {:>8} {:>9} {:>8}",
                "V_DC", "w_F/w0", "V_DA/V_DC", "SM/l"
            );
        }
        h + "  critical"
    }

    fn table_row(&self) -> String {
        let f = self.flutter.iter().find(|f| f.onset);
        let d = self.divergence.iter().find(|d| d.onset);
        let critical = match (self.critical, self.critical_speed) {
            (Critical::Flutter, Some(v)) => {
                format!("flutter ({}) at {v:.4}", f.map_or("", |f| f.mode.as_str()))
            }
            (Critical::Divergence, Some(v)) => format!("divergence at {v:.4}"),
            (c, _) => c.words().into(),
        };
        let paper = self.paper.as_ref().map_or(String::new(), |p| {
            format!(
                " {:>9.2} {} {} {:>8.4}",
                p.v_dc,
                opt(f.map(|f| f.frequency / p.bending_frequency), 8),
                opt(p.divergence_static_ratio, 9),
                p.static_margin
            )
        });
        format!(
            "{} {} {} {} {} {}{paper}  {critical}",
            opt(f.map(|f| f.speed), 10),
            opt(f.and_then(|f| f.speed_ratio), 9),
            opt(f.map(|f| f.frequency), 10),
            opt(f.map(|f| f.reduced_frequency), 8),
            opt(d.map(|d| d.speed), 10),
            opt(d.and_then(|d| d.speed_ratio), 9),
        )
    }

    fn csv_fields(&self) -> Vec<String> {
        let f = self.flutter.iter().find(|f| f.onset);
        let d = self.divergence.iter().find(|d| d.onset);
        let mut row = vec![
            opt_field(f.map(|f| f.speed)),
            opt_field(f.and_then(|f| f.speed_ratio)),
            opt_field(f.map(|f| f.frequency)),
            opt_field(f.map(|f| f.reduced_frequency)),
            f.map_or(String::new(), |f| f.mode.clone()),
            opt_field(d.map(|d| d.speed)),
            opt_field(d.and_then(|d| d.speed_ratio)),
            self.critical.as_str().into(),
            opt_field(self.critical_speed),
        ];
        if let Some(p) = &self.paper {
            row.extend([
                format!("{:?}", p.v_dc),
                opt_field(f.map(|f| f.frequency / p.bending_frequency)),
                opt_field(p.divergence_static_ratio),
                format!("{:?}", p.static_margin),
                format!("{:?}", p.static_margin_chord),
            ]);
        }
        row
    }
}
