//! Sweeps: point for point equal to single `stability` runs, sharded + merged equal to the
//! unsharded run, and the paper's parameter trends (Figs. 6, 7, 10, 12).

use std::path::{Path, PathBuf};
use std::process::Command;

use flexfly::scenario::Template;
use flexfly::shard::Shard;
use flexfly::stability::SearchOptions;
use flexfly::sweep::{self, Axis, SweepSpec};
use serde_json::Value;

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

fn json_of(args: &[&str]) -> Value {
    let out = flexfly().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn spec(key: &str, from: f64, to: f64, steps: usize) -> SweepSpec {
    SweepSpec {
        axis: Axis {
            key: key.into(),
            from,
            to,
            steps,
        },
        axis2: None,
        search: SearchOptions::default(),
    }
}

fn run(file: &str, s: &SweepSpec) -> sweep::SweepResult {
    let t = Template::load(std::path::Path::new(file), &[]).unwrap();
    sweep::run(&t, s, Shard::WHOLE, &|| {}, &flexfly::cancel::Cancel::new()).unwrap()
}

#[test]
fn sweep_points_equal_single_stability_runs() {
    let sw = json_of(&[
        "sweep",
        "scenarios/paper/case1_x045.toml",
        "--param",
        "aircraft.wing_position",
        "--from",
        "0.30",
        "--to",
        "0.55",
        "--steps",
        "6",
        "--json",
    ]);
    assert_eq!(sw["param"], "aircraft.wing_position");
    let points = sw["points"].as_array().unwrap();
    assert_eq!(points.len(), 6);
    for p in points {
        let x = p["value"].as_f64().unwrap();
        let single = json_of(&[
            "stability",
            "scenarios/paper/case1_x045.toml",
            "--set",
            &format!("aircraft.wing_position={x:?}"),
            "--json",
        ]);
        let mut p = p.clone();
        p.as_object_mut().unwrap().remove("value");
        assert_eq!(p, single, "x = {x}");
    }
    let xs: Vec<f64> = points
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    assert_eq!(
        xs,
        [0.3, 0.35, 0.4, 0.45, 0.5, 0.55],
        "values as typed, ends exact"
    );
}

/// The sharded two-parameter sweep: case 2, 5 wing x 4 stabilizer positions.
const SHARDED_SWEEP: [&str; 20] = [
    "sweep",
    "scenarios/paper/case2_x030.toml",
    "--param",
    "aircraft.wing_position",
    "--from",
    "0.25",
    "--to",
    "0.45",
    "--steps",
    "5",
    "--param2",
    "aircraft.stabilizer_position",
    "--from2",
    "-2.5",
    "--to2",
    "0.0",
    "--steps2",
    "4",
    "--speed-steps",
    "200",
];

/// `merge` refuses a missing or repeated shard, or a shard of another sweep, with exit code 2.
fn assert_bad_merges_refused(dir: &Path, base: [&str; 20], files: &[PathBuf]) {
    // A missing or repeated shard, or a shard of another sweep, is refused with exit code 2.
    let missing = flexfly()
        .arg("merge")
        .args([&files[0], &files[2]])
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("missing shard(s) 2/3"));
    let twice = flexfly()
        .arg("merge")
        .args([&files[0], &files[1], &files[1], &files[2]])
        .output()
        .unwrap();
    assert_eq!(twice.status.code(), Some(2));
    let other = dir.join("other.json");
    let out = flexfly()
        .args(base)
        .args(["--set", "aircraft.sweep_deg=-25", "--shard", "2/3", "--out"])
        .arg(&other)
        .output()
        .unwrap();
    assert!(out.status.success());
    let mixed = flexfly()
        .arg("merge")
        .args([&files[0], &other, &files[2]])
        .output()
        .unwrap();
    assert_eq!(mixed.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&mixed.stderr).contains("a different sweep"),
        "{}",
        String::from_utf8_lossy(&mixed.stderr)
    );
}

#[test]
fn sharded_and_merged_equals_unsharded() {
    let dir = tempfile::tempdir().unwrap();
    let base = SHARDED_SWEEP;
    let whole = flexfly().args(base).arg("--json").output().unwrap();
    assert!(whole.status.success());
    let v: Value = serde_json::from_slice(&whole.stdout).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 20);
    assert_eq!(v["param2"], "aircraft.stabilizer_position");
    assert!(
        v["points"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["value2"].is_number())
    );
    // Three uneven shards (6, 7, 7 points), merged in shuffled order.
    let mut files = Vec::new();
    for k in 1..=3 {
        let f = dir.path().join(format!("s{k}.json"));
        let out = flexfly()
            .args(base)
            .args(["--shard", &format!("{k}/3"), "--out"])
            .arg(&f)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        files.push(f);
    }
    let merged = flexfly()
        .arg("merge")
        .args([&files[2], &files[0], &files[1]])
        .output()
        .unwrap();
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert_eq!(
        String::from_utf8(merged.stdout).unwrap(),
        String::from_utf8(whole.stdout).unwrap()
    );

    assert_bad_merges_refused(dir.path(), base, &files);
}

#[test]
fn shards_partition_every_sweep_size() {
    for total in [0usize, 1, 2, 7, 100, 10_001] {
        for n in 1..=7 {
            let mut next = 0;
            for k in 1..=n {
                let r = Shard { index: k, count: n }.range(total);
                assert_eq!(r.start, next);
                next = r.end;
            }
            assert_eq!(next, total);
        }
    }
}

#[test]
fn bad_sweep_key_or_value_exits_2_naming_it() {
    let out = flexfly()
        .args([
            "sweep",
            "scenarios/paper/case1_x045.toml",
            "--param",
            "aircraft.wing_positon",
            "--from",
            "0.3",
            "--to",
            "0.4",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("wing_positon"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = flexfly()
        .args([
            "sweep",
            "scenarios/paper/case1_x045.toml",
            "--param",
            "aircraft.mass_ratio",
            "--from",
            "-0.1",
            "--to",
            "0.2",
            "--steps",
            "4",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("sweep point aircraft.mass_ratio = -0.1")
            && err.contains("`aircraft.mass_ratio`: expected"),
        "{err}"
    );
    let out = flexfly()
        .args([
            "sweep",
            "scenarios/paper/case1_x045.toml",
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.4",
            "--shard",
            "4/3",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Fig. 6: moving the wing toward the c.g. raises the body-freedom flutter speed, and the flutter
/// frequency stays near one third of the wing's bending frequency.
#[test]
fn val_paper_fig6_flutter_speed_rises_as_wing_moves_toward_cg() {
    let r = run(
        "scenarios/paper/case1_x045.toml",
        &spec("aircraft.wing_position", 0.33, 0.55, 23),
    );
    let vf: Vec<(f64, f64, f64)> = r
        .points
        .iter()
        .map(|p| {
            let st = p.result.as_ref().unwrap();
            let f = st.first_flutter().expect("flutter at every x");
            let w = st.flutter_frequency_ratio().expect("the paper's omega_0");
            (p.value, f.speed_ratio.expect("V / V_DC"), w)
        })
        .collect();
    for w in vf.windows(2) {
        assert!(w[0].1 > w[1].1, "V_F must fall as x grows: {w:?}");
    }
    assert!(
        vf.iter().all(|p| (0.28..0.40).contains(&p.2)),
        "omega_F/omega0 near 1/3: {vf:?}"
    );
    // Where the static margin is positive (x >= 0.33 here), flutter is the critical instability.
    assert!(
        r.points
            .iter()
            .all(|p| p.result.as_ref().unwrap().critical == flexfly::stability::Critical::Flutter)
    );
}

/// Fig. 7: V_DA (Eq. 4) grows without bound as x falls toward about 0.35 and does not exist just
/// forward of it.
#[test]
fn val_paper_fig7_divergence_speed_goes_to_infinity_near_x_035() {
    let r = run(
        "scenarios/paper/case1_x045.toml",
        &spec("aircraft.wing_position", 0.33, 0.40, 71),
    );
    let sd: Vec<(f64, Option<f64>)> = r
        .points
        .iter()
        .map(|p| {
            (
                p.value,
                p.result.as_ref().unwrap().static_divergence_ratio(),
            )
        })
        .collect();
    let first = sd.iter().position(|p| p.1.is_some()).unwrap();
    let x_star = sd[first].0;
    assert!((0.33..0.37).contains(&x_star), "asymptote at x = {x_star}");
    assert!(sd[..first].iter().all(|p| p.1.is_none()));
    assert!(sd[first].1.unwrap() > 10.0, "{:?}", sd[first]);
    for w in sd[first..].windows(2) {
        assert!(
            w[0].1.unwrap() > w[1].1.unwrap(),
            "V_DA falls away from the asymptote: {w:?}"
        );
    }
}

/// Fig. 10: case 2 at x = 0.30: V_DA = V_DC for every tail position, and flutter disappears for
/// tails aft of about d = -1.8 (paper: between -1.80 and -1.95).
#[test]
fn val_paper_fig10_case2_x030_flutter_vanishes_aft_of_d_about_minus_1_8() {
    let r = run(
        "scenarios/paper/case2_x030.toml",
        &spec("aircraft.stabilizer_position", -2.5, -1.0, 151),
    );
    for p in &r.points {
        let st = p.result.as_ref().unwrap();
        let d = st.static_divergence_ratio().unwrap();
        assert!((d - 1.0).abs() < 1e-12, "d = {}: {d}", p.value);
    }
    let has = |p: &sweep::Point| p.result.as_ref().unwrap().flutter.iter().any(|f| f.onset);
    let first = r.points.iter().position(has).unwrap();
    let d_edge = r.points[first].value;
    assert!(
        r.points[first..].iter().all(has),
        "flutter at every d forward of the edge"
    );
    assert!((-1.95..=-1.70).contains(&d_edge), "edge at d = {d_edge}");
}

/// Fig. 12: case 2 at x = 0.35: flutter disappears beyond about d = -2.6 (paper: -2.62).
#[test]
fn val_paper_fig12_case2_x035_flutter_vanishes_beyond_d_about_minus_2_6() {
    let r = run(
        "scenarios/paper/case2_x035.toml",
        &spec("aircraft.stabilizer_position", -3.0, -2.0, 101),
    );
    let has = |p: &sweep::Point| p.result.as_ref().unwrap().flutter.iter().any(|f| f.onset);
    let first = r.points.iter().position(has).unwrap();
    let d_edge = r.points[first].value;
    assert!(r.points[first..].iter().all(has));
    assert!((-2.75..=-2.45).contains(&d_edge), "edge at d = {d_edge}");
}

/// Fixed bug: with several bad values, the error named whichever point a worker thread
/// validated first; it must name the first bad point in sweep order.
#[test]
fn regress_sweep_error_names_first_bad_point_in_order() {
    for _ in 0..5 {
        let out = flexfly()
            .args([
                "sweep",
                "scenarios/paper/case1_x045.toml",
                "--param",
                "aircraft.mass_ratio",
                "--from",
                "-0.3",
                "--to",
                "0.0",
                "--steps",
                "16",
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(
            String::from_utf8_lossy(&out.stderr)
                .contains("sweep point aircraft.mass_ratio = -0.3:"),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The sweep CSV carries the same numbers as the JSON, one row per point, keys as headers.
#[test]
fn sweep_csv_matches_json() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let args = [
        "sweep",
        "scenarios/paper/case2_x030.toml",
        "--param",
        "aircraft.stabilizer_position",
        "--from",
        "-2.0",
        "--to",
        "-1.0",
        "--steps",
        "11",
    ];
    let j = json_of(&[&args[..], &["--json"]].concat());
    let out = flexfly()
        .args(args)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    let mut r = csv::Reader::from_path(&csv).unwrap();
    let head: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(head[0], "aircraft.stabilizer_position");
    assert_eq!(head[3], "flutter_speed_ratio");
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    let pts = j["points"].as_array().unwrap();
    assert_eq!(rows.len(), pts.len());
    for (row, p) in rows.iter().zip(pts) {
        assert_eq!(row[0].parse::<f64>().unwrap(), p["value"].as_f64().unwrap());
        let vf = p["flutter"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["onset"] == true)
            .map(|f| f["speed_ratio"].as_f64().unwrap());
        assert_eq!(row[3].parse::<f64>().ok(), vf, "{:?}", row);
        assert_eq!(&row[9], p["critical"].as_str().unwrap());
    }
}

/// Fixed bug: with --from equal to --to and several steps, the zero step made the rounding of
/// interior values overflow and round them to integers.
#[test]
fn regress_zero_step_axis_keeps_its_value() {
    let a = Axis {
        key: "aircraft.wing_position".into(),
        from: 0.3,
        to: 0.3,
        steps: 3,
    };
    assert_eq!(
        (0..3).map(|i| a.value(i)).collect::<Vec<_>>(),
        [0.3, 0.3, 0.3]
    );
}

/// `merge --csv --plot` gives the unsharded sweep's CSV byte for byte, and its figure.
#[test]
fn merged_csv_equals_unsharded_csv() {
    let dir = tempfile::tempdir().unwrap();
    let base = [
        "sweep",
        "scenarios/paper/case2_x030.toml",
        "--param",
        "aircraft.wing_position",
        "--from",
        "0.25",
        "--to",
        "0.45",
        "--steps",
        "4",
        "--param2",
        "aircraft.stabilizer_position",
        "--from2",
        "-2.5",
        "--to2",
        "0.0",
        "--steps2",
        "3",
        "--speed-steps",
        "200",
    ];
    let whole = dir.path().join("whole.csv");
    assert!(
        flexfly()
            .args(base)
            .arg("--csv")
            .arg(&whole)
            .output()
            .unwrap()
            .status
            .success()
    );
    let mut files = Vec::new();
    for k in 1..=2 {
        let f = dir.path().join(format!("s{k}.json"));
        assert!(
            flexfly()
                .args(base)
                .args(["--shard", &format!("{k}/2"), "--out"])
                .arg(&f)
                .output()
                .unwrap()
                .status
                .success()
        );
        files.push(f);
    }
    let (merged, png) = (dir.path().join("merged.csv"), dir.path().join("merged.png"));
    let out = flexfly()
        .arg("merge")
        .args(&files)
        .arg("--csv")
        .arg(&merged)
        .arg("--plot")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(&merged).unwrap(),
        std::fs::read_to_string(&whole).unwrap()
    );
    assert_eq!(&std::fs::read(&png).unwrap()[..4], b"\x89PNG");
}

/// Fixed bug: a shard with no points (more shards than points) took its scenario name from its
/// first point, wrote an empty name, and `merge` refused it as a different sweep.
#[test]
fn regress_empty_shard_merges() {
    let dir = tempfile::tempdir().unwrap();
    let base = [
        "sweep",
        "scenarios/paper/case1_x045.toml",
        "--param",
        "aircraft.wing_position",
        "--from",
        "0.4",
        "--to",
        "0.5",
        "--steps",
        "2",
        "--speed-steps",
        "100",
    ];
    let whole = flexfly().args(base).arg("--json").output().unwrap();
    assert!(whole.status.success());
    let mut files = Vec::new();
    for k in 1..=3 {
        let f = dir.path().join(format!("s{k}.json"));
        assert!(
            flexfly()
                .args(base)
                .args(["--shard", &format!("{k}/3"), "--out"])
                .arg(&f)
                .output()
                .unwrap()
                .status
                .success()
        );
        files.push(f);
    }
    let merged = flexfly().arg("merge").args(&files).output().unwrap();
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert_eq!(merged.stdout, whole.stdout);
}
