//! The binary: exit codes, JSON shapes, files left intact on error.

use std::process::Command;

#[path = "support/commands.rs"]
mod commands;

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

/// Runs `cmd`, which must succeed (else its stderr is the failure).
fn success(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// [`success`], its stdout parsed as JSON.
fn success_json(cmd: &mut Command) -> serde_json::Value {
    serde_json::from_slice(&success(cmd).stdout).unwrap()
}

/// Runs `cmd`, which must be refused as bad input (exit 2); returns its stderr.
fn bad_input(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{cmd:?}: {err}");
    err
}

#[test]
fn bad_scenario_exits_2_with_file_and_key() {
    let out = flexfly()
        .args([
            "stability",
            "scenarios/case1_x045.toml",
            "--set",
            "aircraft.mass_ratio=0",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    // The value came from --set, so the message blames --set (and names the scenario).
    assert!(
        err.contains(
            "--set aircraft.mass_ratio=0: expected a number > 0, found 0 (scenario scenarios/case1_x045.toml)"
        ),
        "{err}"
    );
}

/// Fixed bug: a value of the wrong type read "expected f64, found string \"abc\"" (serde's
/// words), and a --set mistake was blamed on the scenario file. The message is now in the
/// author's words, and names the file and key for a file's value, --set for an override's.
#[test]
fn regress_type_errors_in_words_and_set_blamed() {
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path().join("s.toml");
    let text = std::fs::read_to_string("scenarios/case1_x045.toml")
        .unwrap()
        .replace("mass_ratio = 0.11", "mass_ratio = \"abc\"");
    assert!(text.contains("\"abc\""));
    std::fs::write(&s, text).unwrap();
    let err = bad_input(flexfly().arg("stability").arg(&s));
    assert!(
        err.contains("s.toml: `aircraft.mass_ratio`: expected a number, found the text \"abc\""),
        "{err}"
    );
    let err = bad_input(flexfly().args([
        "stability",
        "scenarios/case1_x045.toml",
        "--set",
        "simulation.duration=true",
    ]));
    assert!(
        err.contains("--set simulation.duration=true: expected a number, found true (scenario scenarios/case1_x045.toml)"),
        "{err}"
    );
    assert!(!err.contains("f64"), "{err}");
}

#[test]
fn missing_file_exits_2() {
    let out = flexfly().args(["modes", "no/such.toml"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such.toml: cannot read"));
}

#[test]
fn modes_json_has_documented_keys() {
    let out = flexfly()
        .args([
            "modes",
            "scenarios/case1_x045.toml",
            "--speed-ratio",
            "0.86",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 6);
    assert!((v["speed_ratio"].as_f64().unwrap() - 0.86).abs() < 1e-12);
    for k in ["speed", "dofs", "units", "uncoupled", "M", "B", "K"] {
        assert!(!v[k].is_null(), "{k}");
    }
    let pitch = v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["label"] == "pitch" && e["im"].as_f64().unwrap() > 0.0)
        .unwrap();
    assert!((pitch["re"].as_f64().unwrap() + 0.69311).abs() < 1e-4);
}

#[test]
fn stability_json_has_documented_keys() {
    let out = flexfly()
        .args(["stability", "scenarios/case1_x045.toml", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &v["paper"];
    assert!((p["v_dc"].as_f64().unwrap() - 2036.8).abs() < 0.1);
    assert_eq!(v["reference_speed"], p["v_dc"]);
    let f = &v["flutter"][0];
    assert!(
        (f["speed_ratio"].as_f64().unwrap() - 0.867).abs() < 1e-3
            && f["frequency"].as_f64().is_some()
            && f["speed"].as_f64().is_some()
    );
    assert!((p["divergence_static_ratio"].as_f64().unwrap() - 2.585).abs() < 1e-3);
    assert!(v["divergence"][0]["speed_ratio"].as_f64().is_some());
    assert!(p["static_margin"].as_f64().is_some());
    assert_eq!(v["units"], "us");
}

#[test]
fn simulate_csv_header_and_no_nan_at_amplitude_limit() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "--quiet",
            "--json",
            "--set",
            "flight.speed_ratio=1.5",
            "--set",
            "simulation.duration=20",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["stop"]["reason"], "amplitude_limit");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.starts_with("t_s,plunge_ft,pitch_deg,tip_deflection_ft,"),
        "{header}"
    );
    assert!(!text.contains("NaN") && !text.contains("inf"));
    assert!(text.lines().count() > 10);
}

#[test]
fn failed_run_leaves_existing_csv_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("keep.csv");
    std::fs::write(&csv, "precious\n").unwrap();
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "--quiet",
            "--set",
            "simulation.rtol=-1",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "precious\n");
}

#[test]
fn locus_csv_tracks_labels_and_has_uncoupled_modes() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("locus.csv");
    let out = flexfly()
        .args([
            "locus",
            "scenarios/case1_x045.toml",
            "--from",
            "0.8",
            "--to",
            "0.95",
            "--steps",
            "16",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut r = csv::Reader::from_path(&csv).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    // 16 speeds x (4 coupled + 2 neutral rigid-body + 4 uncoupled roots).
    assert_eq!(rows.len(), 16 * 10);
    assert_eq!(rows.iter().filter(|x| &x[3] == "uncoupled").count(), 16 * 4);
    // The coupled pitch root with Im > 0 crosses into the right half plane between 0.86 and 0.87.
    let pitch_re = |ratio: f64| -> f64 {
        rows.iter()
            .filter(|x| {
                x[3] == *"mode"
                    && x[2] == *"pitch"
                    && (x[1].parse::<f64>().unwrap() - ratio).abs() < 1e-9
                    && x[5].parse::<f64>().unwrap() > 0.0
            })
            .map(|x| x[4].parse::<f64>().unwrap())
            .next()
            .unwrap()
    };
    assert!(pitch_re(0.86) < 0.0 && pitch_re(0.87) > 0.0);
    assert!(
        rows.iter()
            .any(|x| x[3] == *"uncoupled" && x[2] == *"bending")
    );
}

/// Fixed bug: the gust channel was written as `-0` in the CSV (and as -0.0 to Rerun).
#[test]
fn regress_csv_has_no_signed_zero() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("z.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "-q",
            "--set",
            "simulation.duration=0.05",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let zeros = text
        .lines()
        .skip(1)
        .flat_map(|l| l.split(','))
        .filter(|f| f.starts_with('-') && f[1..].parse::<f64>() == Ok(0.0))
        .count();
    assert_eq!(zeros, 0);
    assert!(
        text.lines().nth(1).unwrap().ends_with(",0"),
        "gust column at t = 0"
    );
}

#[test]
fn simulate_channels_selects_csv_columns_in_order() {
    let dir = tempfile::tempdir().unwrap();
    let (all, some) = (dir.path().join("all.csv"), dir.path().join("some.csv"));
    for (path, extra) in [(&all, None), (&some, Some("tip_deflection,pitch"))] {
        let mut cmd = flexfly();
        cmd.args([
            "simulate",
            "scenarios/case1_x045.toml",
            "-q",
            "--set",
            "simulation.duration=0.2",
            "--csv",
        ])
        .arg(path);
        if let Some(e) = extra {
            cmd.args(["--channels", e]);
        }
        assert!(cmd.output().unwrap().status.success());
    }
    let read = |p: &std::path::Path| std::fs::read_to_string(p).unwrap();
    let (a, s) = (read(&all), read(&some));
    assert_eq!(s.lines().next().unwrap(), "t_s,tip_deflection_ft,pitch_deg");
    let head: Vec<&str> = a.lines().next().unwrap().split(',').collect();
    let (ip, it) = (
        head.iter().position(|h| *h == "pitch_deg").unwrap(),
        head.iter().position(|h| *h == "tip_deflection_ft").unwrap(),
    );
    assert_eq!(a.lines().count(), s.lines().count());
    for (la, ls) in a.lines().zip(s.lines()).skip(1) {
        let fa: Vec<&str> = la.split(',').collect();
        assert_eq!(ls, format!("{},{},{}", fa[0], fa[it], fa[ip]));
    }
    let bad = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "-q",
            "--channels",
            "pitch,yaw",
        ])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("found `yaw`"));
}

/// The `--plot` runs on scenario `s`: (file written, command line before `--plot`).
fn plot_runs(s: &str) -> Vec<(&'static str, Vec<&str>)> {
    vec![
        (
            "locus.png",
            vec!["locus", s, "--from", "0.2", "--to", "1.2", "--steps", "51"],
        ),
        ("modes.svg", vec!["modes", s, "--speed-ratio", "0.867"]),
        (
            "sweep.png",
            vec![
                "sweep",
                s,
                "--param",
                "aircraft.wing_position",
                "--from",
                "0.3",
                "--to",
                "0.5",
                "--steps",
                "5",
            ],
        ),
        (
            "family.svg",
            vec![
                "sweep",
                s,
                "--param",
                "aircraft.wing_position",
                "--from",
                "0.3",
                "--to",
                "0.4",
                "--steps",
                "2",
                "--param2",
                "aircraft.stabilizer_position",
                "--from2",
                "-1",
                "--to2",
                "0.3",
                "--steps2",
                "6",
                "--plot-static-margin",
            ],
        ),
        (
            "map.png",
            vec![
                "sweep",
                s,
                "--param",
                "aircraft.wing_position",
                "--from",
                "0.3",
                "--to",
                "0.5",
                "--steps",
                "8",
                "--param2",
                "aircraft.stabilizer_position",
                "--from2",
                "-1",
                "--to2",
                "0.3",
                "--steps2",
                "5",
            ],
        ),
        (
            "sim.png",
            vec!["simulate", "scenarios/case1_x045.toml", "-q"],
        ),
    ]
}

/// Every `--plot` writes a real PNG or SVG (checked by signature and size), and a bad file
/// name is refused with exit code 2 before any work, leaving nothing behind.
#[test]
fn plots_are_written_as_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let s = "scenarios/paper/case1_x045.toml";
    for (file, args) in plot_runs(s) {
        let path = dir.path().join(file);
        let out = flexfly()
            .args(&args)
            .arg("--plot")
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let bytes = std::fs::read(&path).unwrap();
        if file.ends_with(".png") {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{file}");
            assert!(bytes.len() > 20_000, "{file}: {} bytes", bytes.len());
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(
                text.contains("<svg") && text.contains("</svg>") && text.len() > 10_000,
                "{file}"
            );
        }
    }
    let bad = dir.path().join("figure.jpg");
    let out = flexfly()
        .args([
            "sweep",
            s,
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.5",
            "--plot",
        ])
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("expected a file name ending in .png or .svg")
    );
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.starts_with('.') || n.ends_with(".jpg"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// Fixed bug: outputs written through a temporary file kept its 0600 mode; they must be
/// readable like any normally created file.
#[cfg(unix)]
#[test]
fn regress_outputs_are_world_readable() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let (csv, png, json) = (
        dir.path().join("a.csv"),
        dir.path().join("a.png"),
        dir.path().join("a.json"),
    );
    assert!(
        flexfly()
            .args([
                "simulate",
                "scenarios/case1_x045.toml",
                "-q",
                "--set",
                "simulation.duration=0.1",
                "--csv"
            ])
            .arg(&csv)
            .arg("--plot")
            .arg(&png)
            .output()
            .unwrap()
            .status
            .success()
    );
    assert!(
        flexfly()
            .args([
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
                "-q",
                "--out"
            ])
            .arg(&json)
            .output()
            .unwrap()
            .status
            .success()
    );
    for p in [&csv, &png, &json] {
        let mode = std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode & 0o044, 0o044, "{}: {mode:o}", p.display());
    }
}

/// `simulate --channels` on a model file picks its channels by name, in the order given.
#[test]
fn model_file_channels_select_csv_columns() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/lag_section.toml",
            "--quiet",
            "--channels",
            "trailing_edge,pitch",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().next().unwrap(), "t_s,trailing_edge_m,pitch");
    // Trailing edge = plunge + 0.6 pitch at t = 0 (plunge 0, pitch 1 deg).
    let row1: Vec<f64> = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((row1[1] - 0.6 * row1[2]).abs() < 1e-15, "{row1:?}");
}

#[test]
fn model_file_unknown_channel_exits_2_listing_names() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/lag_section.toml",
            "--quiet",
            "--channels",
            "pitch,alpha",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--channels: expected channel names among plunge, pitch, plunge_rate, pitch_rate, plunge_mm, pitch_deg, trailing_edge, gust, found `alpha`"), "{err}");
    assert!(!csv.exists());
}

/// A model-file sweep draws a 1-D `--plot`; a 2-D one is refused before any work (the CSV asked
/// for beside it is not written).
#[test]
fn model_file_sweep_plot() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, png) = (dir.path().join("s.csv"), dir.path().join("s.png"));
    let base = [
        "sweep",
        "scenarios/typical_section.toml",
        "--param",
        "flight.density",
        "--from",
        "1",
        "--to",
        "1.2",
        "--steps",
        "3",
        "--quiet",
    ];
    let out = flexfly()
        .args(base)
        .args([
            "--param2",
            "initial.pitch",
            "--from2",
            "0",
            "--to2",
            "0.1",
            "--steps2",
            "2",
            "--csv",
        ])
        .arg(&csv)
        .arg("--plot")
        .arg(&png)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("--plot of a model file's sweep draws 1-D sweeps only so far")
    );
    assert!(!csv.exists() && !png.exists());
    let out = flexfly()
        .args(base)
        .arg("--plot")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
}

/// Model-file sweeps shard and merge like the paper's: the joined shards are the whole sweep.
#[test]
fn model_file_sweep_shards_merge_to_whole() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "sweep",
        "scenarios/lag_section.toml",
        "--param",
        "flight.density",
        "--from",
        "1.0",
        "--to",
        "1.4",
        "--steps",
        "5",
        "--speed-from",
        "0.2",
        "--speed-to",
        "3",
        "--speed-steps",
        "120",
        "--quiet",
    ];
    let whole = flexfly().args(args).arg("--json").output().unwrap();
    assert!(
        whole.status.success(),
        "{}",
        String::from_utf8_lossy(&whole.stderr)
    );
    let mut files = Vec::new();
    for k in 1..=3 {
        let f = dir.path().join(format!("s{k}.json"));
        let o = flexfly()
            .args(args)
            .args(["--shard", &format!("{k}/3"), "--out"])
            .arg(&f)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        files.push(f);
    }
    files.reverse();
    let csv = dir.path().join("m.csv");
    let merged = flexfly()
        .arg("merge")
        .args(&files)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    let a: serde_json::Value = serde_json::from_slice(&whole.stdout).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&merged.stdout).unwrap();
    assert_eq!(a, b);
    assert_eq!(a["points"].as_array().unwrap().len(), 5);
    assert!(a["points"][0]["flutter"][0]["speed"].as_f64().unwrap() > 0.0);
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(rows.lines().count(), 6);
    assert!(rows.starts_with("flight.density,value2,flutter_speed,"));
}

/// `simulate`, `modes` and `locus --plot` and `validate` on a model file: figures are written,
/// a mode that is not there is refused (exit 2), ERA passes (exit 0).
#[test]
fn model_file_plot_and_validate() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("run.png");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/typical_section.toml",
            "--quiet",
            "--plot",
        ])
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    for args in [
        &[
            "modes",
            "scenarios/lag_section.toml",
            "--mode",
            "plunge",
            "--plot",
        ][..],
        &["locus", "scenarios/lag_section.toml", "--plot"][..],
    ] {
        let f = dir.path().join(format!("{}.svg", args[0]));
        let out = flexfly().args(args).arg(&f).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(std::fs::read_to_string(&f).unwrap().contains("<svg"));
    }
    let out = flexfly()
        .args([
            "modes",
            "scenarios/lag_section.toml",
            "--mode",
            "bending",
            "--plot",
        ])
        .arg(dir.path().join("x.png"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains(
        "--mode: expected the label of an oscillatory root (plunge, pitch), found `bending`"
    ));
    let out = flexfly()
        .args(["validate", "scenarios/lag_section.toml", "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["pass"], true);
    assert_eq!(v["unobservable"].as_array().unwrap().len(), 2);
}

/// `export-model --npz` whose TOML cannot be written leaves no .npz behind (both files are
/// complete temporaries before either is moved into place; the .npz used to land first).
#[test]
fn export_model_failed_toml_leaves_no_npz() {
    let dir = tempfile::tempdir().unwrap();
    let npz = dir.path().join("m.npz");
    let out = flexfly()
        .args(["export-model", "scenarios/case1_x045.toml", "--out"])
        .arg(dir.path().join("missing/m.toml"))
        .arg("--npz")
        .arg(&npz)
        .output()
        .unwrap();
    // A missing output directory is a bad argument: exit 2, checked before anything is written.
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("missing does not exist"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// `compare`: three theories for the paper aircraft (JSON), a figure, and a clear refusal for
/// a model file.
#[test]
fn compare_three_theories() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("c.svg");
    let out = flexfly()
        .args(["compare", "scenarios/case1_x045.toml", "--json", "--plot"])
        .arg(&svg)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    let vf: Vec<f64> = rows
        .iter()
        .map(|r| r["flutter_speed_ratio"].as_f64().unwrap())
        .collect();
    assert!(vf[1] < vf[0] && vf[2] < vf[0], "{vf:?}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let out = flexfly()
        .args(["compare", "scenarios/typical_section.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("compare: the theories are the paper aircraft's")
    );
}

/// `compare --sweep`: the three theories at each swept value; each point equals `compare` run on
/// that value alone (the sweep changes nothing but the key), and the figure is drawn.
#[test]
fn compare_sweep_equals_pointwise_compare() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("s.png");
    let out = flexfly()
        .args([
            "compare",
            "scenarios/case1_x045.toml",
            "--sweep",
            "aircraft.wing_position",
            "--sweep-from",
            "0.3",
            "--sweep-to",
            "0.5",
            "--sweep-steps",
            "3",
            "-q",
            "--json",
            "--plot",
        ])
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for p in points {
        let x = p["value"].as_f64().unwrap();
        let one = flexfly()
            .args(["compare", "scenarios/case1_x045.toml", "--json", "--set"])
            .arg(format!("aircraft.wing_position={x:?}"))
            .output()
            .unwrap();
        assert!(one.status.success());
        let w: serde_json::Value = serde_json::from_slice(&one.stdout).unwrap();
        assert_eq!(p["comparison"]["rows"], w["rows"], "x = {x}");
    }
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    let out = flexfly()
        .args([
            "compare",
            "scenarios/case1_x045.toml",
            "--sweep",
            "aircraft.wing_position",
            "--sweep-from",
            "0.3",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--sweep-to"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `flight-test --plot --json`: the points, both predictions and the figure; too few speeds is
/// exit 2.
#[test]
fn flight_test_plot_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("f.png");
    let out = flexfly()
        .args([
            "flight-test",
            "scenarios/flight_080_decaying.toml",
            "--speeds",
            "0.5,0.6,0.7,0.78",
            "--duration",
            "4",
            "--json",
            "--plot",
        ])
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    let (pred, eig) = (
        v["flutter_margin"].as_f64().unwrap(),
        v["eigen"].as_f64().unwrap(),
    );
    assert!((pred - eig).abs() < 0.03 * eig, "{pred} vs {eig}");
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    let out = flexfly()
        .args([
            "flight-test",
            "scenarios/flight_080_decaying.toml",
            "--speeds",
            "0.5,0.6",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Every bundled scenario runs with every method, and each channel's peak agrees with `exact`
/// (the exact discretization) to 1e-5 of its size (rk4 steps the 1 kHz grid; the adaptive
/// methods run at rtol 1e-9; flutter runs stop at the amplitude limit at the same sample).
#[test]
fn val_every_bundled_scenario_runs_with_every_method() {
    let mut files: Vec<_> = ["scenarios", "scenarios/paper"]
        .iter()
        .flat_map(|d| std::fs::read_dir(d).unwrap().map(|e| e.unwrap().path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 15, "{files:?}");
    for f in &files {
        let run = |method: &str| -> serde_json::Value {
            let out = flexfly()
                .arg("simulate")
                .arg(f)
                .args([
                    "--json",
                    "-q",
                    "--set",
                    &format!("simulation.method=\"{method}\""),
                ])
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{} {method}: {}",
                f.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            serde_json::from_slice(&out.stdout).unwrap()
        };
        let exact = run("exact");
        for method in ["dopri5", "dop853", "rk4"] {
            let v = run(method);
            assert_eq!(v["samples"], exact["samples"], "{} {method}", f.display());
            for (p, q) in v["peaks"]
                .as_array()
                .unwrap()
                .iter()
                .zip(exact["peaks"].as_array().unwrap())
            {
                let (a, b) = (
                    p["max_abs"].as_f64().unwrap(),
                    q["max_abs"].as_f64().unwrap(),
                );
                assert!(
                    (a - b).abs() <= 1e-5 * b.abs() + 1e-12,
                    "{} {method} {}: {a} vs {b}",
                    f.display(),
                    p["channel"]
                );
            }
        }
    }
}

/// `turbulence --monte-carlo --shard K/N` then `merge`: the same runs, intervals and verdicts as
/// the unsharded set; a shard given twice is refused (exit 2).
#[test]
fn regress_monte_carlo_shards_merge_into_the_whole_set() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "turbulence",
        "scenarios/dryden.toml",
        "--monte-carlo",
        "12",
        "--duration",
        "5",
        "--settle",
        "2",
        "--set",
        "simulation.method=\"exact\"",
        "--json",
    ];
    let whole = flexfly().args(args).output().unwrap();
    assert!(
        whole.status.success(),
        "{}",
        String::from_utf8_lossy(&whole.stderr)
    );
    let whole: serde_json::Value = serde_json::from_slice(&whole.stdout).unwrap();
    let mut files = Vec::new();
    for k in 1..=3 {
        let out = flexfly()
            .args(args)
            .args(["--shard", &format!("{k}/3")])
            .output()
            .unwrap();
        assert!(out.status.success());
        let p = dir.path().join(format!("s{k}.json"));
        std::fs::write(&p, &out.stdout).unwrap();
        files.push(p);
    }
    let merged = dir.path().join("m.json");
    let out = flexfly()
        .arg("merge")
        .args(&files)
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let merged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&merged).unwrap()).unwrap();
    assert_eq!(merged["monte_carlo"]["runs"], 12);
    assert_eq!(
        merged["monte_carlo"]["per_run"],
        whole["monte_carlo"]["per_run"]
    );
    assert_eq!(
        merged["monte_carlo"]["outputs"],
        whole["monte_carlo"]["outputs"]
    );
    let out = flexfly()
        .arg("merge")
        .args([&files[0], &files[0]])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("seed 0 is already in another shard"));
}

/// Bug: `merge` of Monte Carlo shards printed the table before writing `--out`, so a missing
/// output directory failed after output had gone out. Now exit 2 with nothing printed.
#[test]
fn monte_carlo_merge_into_a_missing_directory_prints_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = flexfly()
        .args([
            "turbulence",
            "scenarios/dryden.toml",
            "--monte-carlo",
            "2",
            "--duration",
            "1",
            "--settle",
            "0",
            "--set",
            "simulation.method=\"exact\"",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let shard = dir.path().join("s.json");
    std::fs::write(&shard, &out.stdout).unwrap();
    let out = flexfly()
        .arg("merge")
        .arg(&shard)
        .arg("--out")
        .arg(dir.path().join("no/such/m.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not exist"));
}

/// `turbulence scenarios/dryden.toml --frequencies 200 --json` with `extra`, which must succeed.
fn turbulence_json(extra: &[&str]) -> serde_json::Value {
    let out = flexfly()
        .args([
            "turbulence",
            "scenarios/dryden.toml",
            "--frequencies",
            "200",
            "--json",
        ])
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
}

/// `turbulence` design loads: U_sigma from CS-25.341(b)(3) (90 ft/s TAS at sea level, 79 ft/s
/// from 24,000 ft, times --fg) or --u-sigma, and every output's U_sigma A-bar; a bad --fg is
/// exit 2 naming it.
#[test]
fn turbulence_design_load_is_u_sigma_times_a_bar() {
    for (extra, u) in [
        (&[][..], 90.0),
        (&["--fg", "0.5"][..], 45.0),
        (&["--set", "flight.altitude=30000"][..], 79.0),
        (&["--u-sigma", "42.5"][..], 42.5),
    ] {
        let v = turbulence_json(extra);
        assert!(
            (v["design"]["u_sigma"].as_f64().unwrap() - u).abs() < 1e-9,
            "{extra:?}: {}",
            v["design"]
        );
        let mut checked = 0;
        for o in v["outputs"].as_array().unwrap() {
            match o["a_bar"].as_f64() {
                Some(a) => {
                    let d = o["design_load"].as_f64().unwrap();
                    assert!(
                        (d - u * a).abs() <= 1e-12 * d.abs(),
                        "{}: {d} vs {u} x {a}",
                        o["name"]
                    );
                    checked += 1;
                }
                None => assert!(o["design_load"].is_null()),
            }
        }
        assert!(checked >= 5);
    }
    let out = flexfly()
        .args(["turbulence", "scenarios/dryden.toml", "--fg", "1.5"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--fg"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `turbulence --spectrum dryden` without `--scale` used von Karman's 2500 ft; its default is
/// now Dryden's own 1750 ft (533.4 m), the same as a scenario's Dryden gust, and von Karman's
/// stays 2500 ft.
#[test]
fn regress_turbulence_default_scale_follows_the_spectrum() {
    let dryden = turbulence_json(&["--spectrum", "dryden"]);
    assert_eq!(dryden["scale_length"].as_f64(), Some(1750.0));
    assert_eq!(
        dryden["outputs"],
        turbulence_json(&["--spectrum", "dryden", "--scale", "1750"])["outputs"]
    );
    assert_eq!(
        turbulence_json(&["--spectrum", "von-karman"])["scale_length"].as_f64(),
        Some(2500.0)
    );
}

/// Bug: `turbulence` printed PSD RMS values and `gust-loads` worst peaks (1e5 deg of pitch) for
/// case 1 at 0.90 V_DC, above the flutter speed, where no stationary response and no worst peak
/// exist. Both now refuse exactly above the eigen analysis's flutter speed (quasi-steady and
/// unsteady), exit 2 naming the file and `[flight]`, and still run just below it.
#[test]
fn val_loads_refuse_an_unstable_flight_from_the_flutter_speed_on() {
    for theory in ["quasi_steady", "unsteady"] {
        let th = format!("aerodynamics.theory=\"{theory}\"");
        let st = flexfly()
            .args([
                "stability",
                "scenarios/case1_x045.toml",
                "--json",
                "--set",
                &th,
            ])
            .output()
            .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
        let vf = v["flutter"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["onset"] == true)
            .unwrap()["speed_ratio"]
            .as_f64()
            .unwrap();
        for (args, what) in [
            (
                &["turbulence", "--frequencies", "200"][..],
                "continuous turbulence",
            ),
            (
                &["turbulence", "--monte-carlo", "2", "--duration", "1"][..],
                "Monte Carlo",
            ),
            (&["gust-loads", "--steps", "2"][..], "tuned discrete gust"),
        ] {
            let run = |ratio: f64| {
                flexfly()
                    .args(&args[..1])
                    .arg("scenarios/case1_x045.toml")
                    .args(&args[1..])
                    .args([
                        "--json",
                        "--set",
                        &th,
                        "--set",
                        &format!("flight.speed_ratio={ratio}"),
                    ])
                    .output()
                    .unwrap()
            };
            let below = run(vf * (1.0 - 1e-3));
            assert!(
                below.status.success(),
                "{theory} {what} below V_F: {}",
                String::from_utf8_lossy(&below.stderr)
            );
            let above = run(vf * (1.0 + 1e-3));
            let err = String::from_utf8_lossy(&above.stderr);
            assert_eq!(
                above.status.code(),
                Some(2),
                "{theory} {what} above V_F: {err}"
            );
            assert!(
                err.contains("scenarios/case1_x045.toml: [flight]")
                    && err.contains(what)
                    && err.contains("unstable (flutter")
                    && above.stdout.is_empty(),
                "{err}"
            );
        }
    }
}

/// Every command that reads a scenario exits 2 on a bad one; `sweep`, `compare --sweep` and
/// `turbulence --monte-carlo` read theirs as a template, whose error exited 1.
#[test]
fn regress_bad_scenario_exits_2_in_every_command() {
    let runs: [&[&str]; 4] = [
        &[
            "sweep",
            "no/such.toml",
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.4",
        ],
        &[
            "sweep",
            "scenarios/models/lag_section.toml",
            "--param",
            "flight.density",
            "--from",
            "1",
            "--to",
            "1.2",
        ],
        &[
            "compare",
            "no/such.toml",
            "--sweep",
            "aircraft.wing_position",
            "--sweep-from",
            "0.3",
            "--sweep-to",
            "0.4",
        ],
        &["turbulence", "no/such.toml", "--monte-carlo", "2"],
    ];
    for args in runs {
        let out = flexfly().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(args[1]), "{args:?}: {err}");
    }
}

/// A bad second sweep axis named the first axis's bounds (`--from/--to/--steps`).
#[test]
fn regress_second_axis_error_names_its_own_flags() {
    let out = flexfly()
        .args([
            "sweep",
            "scenarios/case2_x030_d-1.5.toml",
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.4",
            "--param2",
            "aircraft.stabilizer_position",
            "--from2",
            "-1",
            "--to2",
            "nan",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--param2: expected finite --from2/--to2 and --steps2 >= 1"),
        "{err}"
    );
}

/// `--plot-static-margin` on the paper aircraft with lag states was refused (its sweep ran on
/// another path, without the closed forms); one analysis now carries them for either theory, and
/// the static margin, a property of the rigid aircraft at k = 0, is the quasi-steady one.
#[test]
fn regress_static_margin_plot_of_the_unsteady_paper_aircraft() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("sm.png");
    let sweep = |scenario: &str, plot: Option<&std::path::Path>| {
        let mut c = flexfly();
        c.args([
            "sweep",
            scenario,
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.4",
            "--steps",
            "3",
            "--json",
            "-q",
        ]);
        if let Some(p) = plot {
            c.arg("--plot").arg(p).arg("--plot-static-margin");
        }
        let out = c.output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["paper"]["static_margin"].as_f64().unwrap())
            .collect::<Vec<f64>>()
    };
    let unsteady = sweep("scenarios/case1_x045_unsteady.toml", Some(&png));
    assert_eq!(unsteady, sweep("scenarios/case1_x045.toml", None));
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
}

/// The bash completion script parses (`bash -n`) and completes every command; the zsh one
/// names them too.
#[test]
fn completions_cover_every_command() {
    let bash = flexfly().args(["completions", "bash"]).output().unwrap();
    assert!(bash.status.success());
    let script = String::from_utf8(bash.stdout).unwrap();
    for c in commands::commands() {
        assert!(script.contains(&c), "bash completion lacks `{c}`");
    }
    assert!(script.contains("--speed-ratio") && script.contains("--csv"));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flexfly.bash");
    std::fs::write(&path, &script).unwrap();
    let check = Command::new("bash").arg("-n").arg(&path).output().unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let zsh = flexfly().args(["completions", "zsh"]).output().unwrap();
    let zsh = String::from_utf8(zsh.stdout).unwrap();
    assert!(
        zsh.starts_with("#compdef flexfly"),
        "{}",
        &zsh[..zsh.len().min(80)]
    );
    assert!(
        commands::commands()
            .iter()
            .all(|c| zsh.contains(c.as_str()))
    );
    let bad = flexfly().args(["completions", "nosh"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

/// `man` prints flexfly(1); `man --out DIR` writes it and one page per command, each a roff
/// page titled after its command with that command's flags; a missing DIR exits 2 and writes
/// nothing.
#[test]
fn man_pages_for_every_command() {
    let page = flexfly().arg("man").output().unwrap();
    assert!(page.status.success());
    let page = String::from_utf8(page.stdout).unwrap();
    assert!(
        page.contains(".TH flexfly 1"),
        "{}",
        &page[..page.len().min(200)]
    );
    let dir = tempfile::tempdir().unwrap();
    success(flexfly().args(["man", "--out"]).arg(dir.path()));
    let sim = std::fs::read_to_string(dir.path().join("flexfly-simulate.1")).unwrap();
    assert!(sim.contains(".TH flexfly-simulate 1"));
    assert!(sim.contains("csv") && sim.contains("exaggerate"));
    let pages = std::fs::read_dir(dir.path()).unwrap().count();
    assert_eq!(pages, 18, "flexfly.1 and 17 commands");
    let missing = dir.path().join("no-such-dir");
    let bad = flexfly()
        .args(["man", "--out"])
        .arg(&missing)
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(!missing.exists());
}

/// `turbulence` on a scenario with a Dryden gust (sigma 5 ft/s, L 1750 ft) analysed von Karman
/// turbulence of sigma 1 and L 2500 ft, its header reading "VonKarman turbulence". It now takes
/// the scenario's own turbulence unless a flag says otherwise, and says where it came from.
#[test]
fn regress_turbulence_defaults_to_the_scenarios_turbulence() {
    let json = |extra: &[&str]| {
        success_json(
            flexfly()
                .args(["turbulence", "scenarios/dryden.toml", "-q", "--json"])
                .args(extra),
        )
    };
    let own = json(&[]);
    let explicit = json(&["--spectrum", "dryden", "--sigma", "5", "--scale", "1750"]);
    assert_eq!(own["spectrum"], "dryden");
    assert_eq!(own["sigma"], 5.0);
    assert_eq!(own["scale_length"], 1750.0);
    assert_eq!(own["source"], "the scenario's gust[0]");
    assert_eq!(own["outputs"], explicit["outputs"]);
    // A flag overrides its value only; L stays the scenario's while the spectrum is its.
    let sigma2 = json(&["--sigma", "2"]);
    assert_eq!(sigma2["sigma"], 2.0);
    assert_eq!(sigma2["scale_length"], 1750.0);
    assert_eq!(sigma2["source"], "the scenario's gust[0] with --sigma");
    let vk = json(&["--spectrum", "von-karman"]);
    assert_eq!(
        vk["scale_length"], 2500.0,
        "von Karman's default L, not the Dryden gust's"
    );
    let text = flexfly()
        .args(["turbulence", "scenarios/dryden.toml", "-q"])
        .output()
        .unwrap();
    let head = String::from_utf8_lossy(&text.stdout)
        .lines()
        .next()
        .unwrap_or("")
        .to_string();
    assert!(
        head.contains("Dryden turbulence (the scenario's gust[0]), sigma_w = 5 ft/s, L = 1750 ft"),
        "{head}"
    );
}

/// A model output named with its unit (`plunge_mm` in mm) got the unit twice in its CSV column
/// (`plunge_mm_mm`), and `--channels` took only names. Columns carry the unit once, and
/// `--channels` takes a channel's name or its column, for model files and the paper aircraft.
#[test]
fn regress_csv_columns_carry_the_unit_once() {
    let csv = |scenario: &str, channels: Option<&str>| -> String {
        let mut cmd = flexfly();
        cmd.args(["simulate", scenario, "-q", "--csv", "-"]);
        if let Some(c) = channels {
            cmd.args(["--channels", c]);
        }
        String::from_utf8(success(&mut cmd).stdout).unwrap()
    };
    let head = |text: &str| text.lines().next().unwrap().to_string();
    let all = csv("scenarios/typical_section.toml", None);
    let header = head(&all);
    assert!(header.contains(",plunge_mm,pitch_deg,"), "{header}");
    assert!(
        !header.contains("_mm_mm") && !header.contains("_deg_deg"),
        "{header}"
    );
    // By column or by name, the same columns with the same values.
    let by_column = csv(
        "scenarios/typical_section.toml",
        Some("pitch_deg,pitch_rate_1_s"),
    );
    let by_name = csv(
        "scenarios/typical_section.toml",
        Some("pitch_deg,pitch_rate"),
    );
    assert_eq!(head(&by_column), "t_s,pitch_deg,pitch_rate_1_s");
    assert_eq!(by_column, by_name);
    let paper = csv("scenarios/case1_x045.toml", Some("pitch_deg,tip_rate"));
    assert_eq!(head(&paper), "t_s,pitch_deg,tip_rate_ft_s");
    assert_eq!(
        paper,
        csv("scenarios/case1_x045.toml", Some("pitch,tip_rate_ft_s"))
    );
}

/// `--speed=-3` printed the whole double range in full decimals ("from 0.000...00022250738585072014
/// to 179769313486231570000...000"). Ranges read as words and short numbers.
#[test]
fn regress_number_flag_ranges_read_short() {
    let err = |args: &[&str]| {
        let out = flexfly().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2));
        String::from_utf8(out.stderr).unwrap()
    };
    let speed = err(&["modes", "scenarios/case1_x045.toml", "--speed=-3"]);
    assert_eq!(
        speed.trim(),
        "error: --speed: expected a positive number, found -3"
    );
    let ratio = err(&["modes", "scenarios/case1_x045.toml", "--speed-ratio=0"]);
    assert_eq!(
        ratio.trim(),
        "error: --speed-ratio: expected a positive number up to 1000, found 0"
    );
    let sigma = err(&["turbulence", "scenarios/dryden.toml", "--sigma", "1e-12"]);
    assert_eq!(
        sigma.trim(),
        "error: --sigma: expected a number from 1e-9 to 10000, found 1e-12"
    );
}

/// A scenario with no disturbance: `simulate` printed "detection: stable (sigma = -1000.0000
/// 1/s)" and `flight-test` failed with "ERA: zero response". The verdict is now `unexcited`
/// (said in words, growth rate 0), and `flight-test` starts each free decay from `validate`'s
/// default disturbance and says so: its modes then match the eigenvalues.
#[test]
fn regress_nothing_excites_the_aircraft() {
    let out = flexfly()
        .args(["simulate", "scenarios/case1_x045.toml", "-q", "--json"])
        .args(["--set", "initial.pitch_deg=0"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["detection"]["verdict"], "unexcited");
    assert_eq!(v["detection"]["growth_rate"], 0.0);
    let text = flexfly()
        .args(["simulate", "scenarios/case1_x045.toml", "-q"])
        .args(["--set", "initial.pitch_deg=0"])
        .output()
        .unwrap();
    assert!(
        String::from_utf8_lossy(&text.stdout).contains("detection: none: the response is zero")
    );
    for (scenario, zero) in [
        ("scenarios/case1_x045.toml", "initial.pitch_deg=0"),
        ("scenarios/typical_section.toml", "initial.pitch=0"),
    ] {
        let p = success_json(flexfly().args([
            "flight-test",
            scenario,
            "--speeds",
            "0.5,0.6,0.7",
            "--json",
            "--set",
            zero,
        ]));
        assert!(p["excitation"].is_string(), "{scenario}");
        let points = p["points"].as_array().unwrap();
        assert_eq!(points.len(), 3);
        // Every identified mode within 1 % of its eigen damping ratio (noise-free decays).
        for pt in points {
            for m in pt["modes"].as_array().unwrap() {
                // [label, identified mode, eigen zeta, eigen omega]
                let (z, ze) = (
                    m[1]["damping_ratio"].as_f64().unwrap(),
                    m[2].as_f64().unwrap(),
                );
                assert!((z - ze).abs() <= 0.01 * ze.abs(), "{scenario}: {z} vs {ze}");
            }
        }
    }
}

/// `--set flight.density=1.225` in a US-unit scenario (515 times sea level) ran without a
/// word. A density far from the atmosphere of the scenario's units is warned about on stderr
/// (the run still goes); a plausible one is not.
#[test]
fn regress_implausible_density_is_warned() {
    let run = |density: &str| {
        let out = flexfly()
            .args(["modes", "scenarios/case1_x045.toml", "--set"])
            .arg(format!("flight.density={density}"))
            .output()
            .unwrap();
        assert!(out.status.success());
        String::from_utf8(out.stderr).unwrap()
    };
    let slip = run("1.225");
    assert!(slip.starts_with("warning: scenarios/case1_x045.toml: `flight.density` = 1.225 slug/ft^3 is 515.379 times"), "{slip}");
    assert!(slip.contains("kg/m^3"), "{slip}");
    assert_eq!(run("0.002"), "");
    assert!(run("0.00005").contains("0.021 times"));
}

/// A flight speed far outside what an aircraft flies (a unit slip: knots or km/h for ft/s, or
/// m/s for a US-unit scenario's ft/s) ran without a word. Above Mach 5 at the scenario's
/// altitude it is warned about; the paper aircraft at 0.9 and 2.5 V_DC (Mach 1.6 and 4.5 at sea
/// level) is not. Mach numbers from the standard atmosphere's speed of sound, 1116.45 ft/s at
/// sea level (ISA table).
#[test]
fn regress_implausible_speed_is_warned() {
    let run = |set: &str| {
        let out = flexfly()
            .args(["modes", "scenarios/case1_x045.toml", "--set", set])
            .output()
            .unwrap();
        assert!(out.status.success());
        String::from_utf8(out.stderr).unwrap()
    };
    assert_eq!(run("flight.speed_ratio=0.9"), "");
    assert_eq!(run("flight.speed_ratio=2.5"), "");
    let slip = run("flight.speed_ratio=3");
    // 3 x 2036.83 ft/s / 1116.45 ft/s = Mach 5.47.
    assert!(slip.contains("Mach 5.5 at 0 ft"), "{slip}");
    assert!(
        slip.starts_with("warning: scenarios/case1_x045.toml: the flight speed"),
        "{slip}"
    );
}

/// `--json`, `<SCENARIO>` and other arguments had no help text. Every argument and option of
/// every command now says what it is in `--help`.
#[test]
fn regress_every_argument_has_help() {
    for c in commands::commands() {
        let out = flexfly().args([&c, "--help"]).output().unwrap();
        assert!(out.status.success(), "{c}");
        let help = String::from_utf8(out.stdout).unwrap();
        let mut section = false;
        let lines: Vec<&str> = help.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if *line == "Arguments:" || *line == "Options:" {
                section = true;
                continue;
            }
            if !section || !line.starts_with("  ") {
                continue;
            }
            let item = line.trim_start();
            if !(item.starts_with('-') || item.starts_with('<')) {
                continue;
            }
            let inline = item.split_once("  ").map_or("", |(_, t)| t.trim());
            // Where some help is long, clap puts every text on the line below its flag, indented
            // deeper (as `margins --help` does).
            let indent = line.len() - item.len();
            let below = lines.get(i + 1).map_or("", |next| {
                let t = next.trim_start();
                if next.len() - t.len() > indent && !t.starts_with('-') {
                    t
                } else {
                    ""
                }
            });
            assert!(
                !inline.is_empty() || !below.is_empty(),
                "{c}: `{item}` has no help text"
            );
        }
    }
}

/// Fixed bug: `--steps` counted grid intervals for `locus`, `stability` and `compare` ("--steps
/// 50" gave 51 speeds) but values for `sweep` and `gust-loads`. Every count is now of values,
/// both ends included: 11 speeds from 0.5 to 1.5 are 0.5, 0.6, .., 1.5, for the paper aircraft
/// and for a model file alike; a one-speed grid is refused.
#[test]
fn regress_steps_counts_values_everywhere() {
    for s in [
        "scenarios/case1_x045.toml",
        "scenarios/typical_section.toml",
    ] {
        let locus = success_json(flexfly().args([
            "locus", s, "--from", "0.5", "--to", "1.5", "--steps", "11", "--json",
        ]));
        let pts = locus["points"].as_array().unwrap();
        assert_eq!(pts.len(), 11, "{s}");
        let sweep = success_json(flexfly().args([
            "sweep",
            s,
            "--param",
            "flight.density",
            "--from",
            "0.5",
            "--to",
            "1.5",
            "--steps",
            "11",
            "--json",
            "-q",
        ]));
        assert_eq!(sweep["points"].as_array().unwrap().len(), 11, "{s}");
    }
    let err = bad_input(flexfly().args(["stability", "scenarios/case1_x045.toml", "--steps", "1"]));
    assert!(
        err.contains("2 ..= 1000001 speeds, found 0.02 .. 3, 1"),
        "{err}"
    );
}

/// Fixed bug: a model file without `reference_speed` was searched from 0.02 to 3 m/s ("no
/// instability" for the typical section, whose flutter is at 32.5 m/s) and `flight-test`
/// refused it. Its reference speed is now derived from the model: V* = sqrt(2 q* / rho) with
/// q* = 1 / max|eig(K^-1 A0)|, which for the typical section is its torsional divergence speed
/// (K - q A0 singular), so divergence must come out at exactly 1 V_ref. The defaults then find
/// the same flutter onset as the file with its reference speed, the outputs say that V_ref was
/// derived, and `flight-test` takes ratios of it.
#[test]
fn regress_model_without_reference_speed_gets_a_derived_one() {
    let dir = tempfile::tempdir().unwrap();
    let model = std::fs::read_to_string("scenarios/models/typical_section.toml").unwrap();
    let stripped: String = model
        .lines()
        .filter(|l| !l.starts_with("reference_speed"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_ne!(stripped.len(), model.len() + 1);
    std::fs::write(dir.path().join("m.toml"), stripped).unwrap();
    let scen = std::fs::read_to_string("scenarios/typical_section.toml")
        .unwrap()
        .replace("models/typical_section.toml", "m.toml");
    let s = dir.path().join("s.toml");
    std::fs::write(&s, scen).unwrap();
    let with_ref =
        success_json(flexfly().args(["stability", "scenarios/typical_section.toml", "--json"]));
    let derived = success_json(flexfly().arg("stability").arg(&s).arg("--json"));
    assert_eq!(derived["reference_speed_derived"], true);
    assert!(with_ref.get("reference_speed_derived").is_none());
    let onset = |j: &serde_json::Value| j["flutter"][0]["speed"].as_f64().unwrap();
    assert!((onset(&derived) / onset(&with_ref) - 1.0).abs() < 1e-9);
    let v_ref = derived["reference_speed"].as_f64().unwrap();
    let v_div = derived["divergence"][0]["speed"].as_f64().unwrap();
    assert!((v_div / v_ref - 1.0).abs() < 1e-9, "{v_div} vs {v_ref}");
    let text = String::from_utf8(success(flexfly().arg("stability").arg(&s)).stdout).unwrap();
    assert!(text.contains("derived from the model"), "{text}");
    success(
        flexfly()
            .arg("flight-test")
            .arg(&s)
            .args(["--speeds", "0.3,0.4,0.45"]),
    );
}

/// Fixed bug: `compare` called a statically unstable aircraft (wing at 0.22 l: negative static
/// margin) "flutter" critical at 1.26 V_DC and `compare --sweep` called it "none", where
/// `stability` and `sweep` say it is unstable already at the lowest speed. Every row of
/// `compare` now gives `stability`'s verdict, and the model-file path spells it the same
/// (`unstable-at-low-speed`).
#[test]
fn regress_compare_gives_the_stability_verdict() {
    for (wing, expect) in [("0.22", "unstable-at-low-speed"), ("0.45", "flutter")] {
        let set = format!("aircraft.wing_position={wing}");
        let st = success_json(flexfly().args([
            "stability",
            "scenarios/case1_x045.toml",
            "--set",
            &set,
            "--json",
        ]));
        assert_eq!(st["critical"], expect);
        let c = success_json(flexfly().args([
            "compare",
            "scenarios/case1_x045.toml",
            "-q",
            "--set",
            &set,
            "--json",
        ]));
        for row in c["rows"].as_array().unwrap() {
            assert_eq!(row["critical"], expect, "{wing}: {row}");
        }
    }
}

/// Fixed bug: tables printed "7.609121e0", "3.890243e-2" and "0.000000e0" (every mantissa in
/// scientific form). Numbers between 1e-3 and 1e6 are now plain decimals with the same seven
/// significant digits, zero is "0", and only numbers outside that range use an exponent.
#[test]
fn regress_tables_print_plain_numbers() {
    let sim = success(flexfly().args(["simulate", "scenarios/case1_x045.toml", "-q"]));
    let gust = success(flexfly().args([
        "gust-loads",
        "scenarios/case1_x033.toml",
        "--steps",
        "3",
        "--set",
        "simulation.duration=2",
    ]));
    for out in [sim, gust] {
        let text = String::from_utf8(out.stdout).unwrap();
        let scientific: Vec<&str> = text
            .split_whitespace()
            .filter(|w| w.parse::<f64>().is_ok() && w.contains('e'))
            .collect();
        for w in &scientific {
            let x: f64 = w.parse().unwrap();
            assert!(
                !(1e-3..1e6).contains(&x.abs()) && x != 0.0,
                "{w} in\n{text}"
            );
        }
        assert!(text.contains("plunge"), "{text}");
    }
}

/// tests/data/two_mode.csv (modes 11.99 and 46.67 rad/s) as (t, channels), its header aside.
fn two_mode() -> Vec<(f64, Vec<f64>)> {
    std::fs::read_to_string("tests/data/two_mode.csv")
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1..].to_vec())
        })
        .collect()
}

/// Writes `rows` as a record with columns time, acc_a, acc_b, acc_c.
fn write_record(path: &std::path::Path, rows: &[(f64, Vec<f64>)]) {
    let mut s = String::from("time,acc_a,acc_b,acc_c\n");
    for (t, y) in rows {
        let y: Vec<String> = y.iter().map(|v| format!("{v:e}")).collect();
        s += &format!("{t},{}\n", y.join(","));
    }
    std::fs::write(path, s).unwrap();
}

/// The frequencies identify reports for the record at `path` [rad/s].
fn identified_frequencies(path: &std::path::Path) -> Vec<f64> {
    let v = success_json(flexfly().arg("identify").arg(path).arg("--json"));
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect()
}

/// A record near 1e308 made ERA's SVD spin forever; 1e155 .. 9e307 or below 1e-200 gave exit 1
/// "ERA: zero response" (the squares overflowed or underflowed). The samples are now scaled by
/// a power of two first: the same modes as the record at unit scale.
#[test]
fn regress_identify_scales_extreme_values() {
    let dir = tempfile::tempdir().unwrap();
    let want = identified_frequencies(std::path::Path::new("tests/data/two_mode.csv"));
    assert_eq!(want.len(), 2);
    for scale in [1e307, 1e160, 1e-250] {
        let rows: Vec<_> = two_mode()
            .into_iter()
            .map(|(t, y)| (t, y.iter().map(|v| v * scale).collect()))
            .collect();
        let path = dir.path().join("scaled.csv");
        write_record(&path, &rows);
        let got = identified_frequencies(&path);
        assert_eq!(got.len(), 2, "x{scale}: {got:?}");
        for (g, w) in got.iter().zip(&want) {
            assert!(((g - w) / w).abs() < 1e-6, "x{scale}: {g} vs {w}");
        }
    }
}

/// 2,000 columns ran for minutes at gigabytes (200,000 under next-era aborted allocating 320
/// GB). More than 64 channels are now refused before the rows are read: exit 2 naming
/// `--columns` and the file.
#[test]
fn regress_identify_refuses_too_many_channels() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wide.csv");
    let mut s = String::from("t_s");
    for c in 0..65 {
        s += &format!(",c{c}");
    }
    s += "\n";
    for k in 0..200 {
        s += &format!("{}", k as f64 * 0.01);
        for c in 0..65 {
            s += &format!(",{}", ((k * (c + 1)) as f64 * 0.1).sin());
        }
        s += "\n";
    }
    std::fs::write(&path, s).unwrap();
    let err = bad_input(flexfly().arg("identify").arg(&path));
    assert!(
        err.contains("--columns") && err.contains("at most 64") && err.contains("wide.csv"),
        "{err}"
    );
}

/// Unix-epoch time stamps allowed 1e-9 x |t| = 1.7 s of jitter: 300 missing rows of a
/// 0.002 s record passed (exit 0, the wrong modes). The allowance is now at most 0.1 dt: the gap
/// is refused (exit 2), and the whole record, on the mean step, gives the modes of the record at
/// t = 0.
#[test]
fn regress_identify_finds_gaps_in_epoch_timestamps() {
    let dir = tempfile::tempdir().unwrap();
    let epoch: Vec<_> = two_mode()
        .into_iter()
        .map(|(t, y)| (1.7e9 + t, y))
        .collect();
    let whole = dir.path().join("epoch.csv");
    write_record(&whole, &epoch);
    let want = identified_frequencies(std::path::Path::new("tests/data/two_mode.csv"));
    let got = identified_frequencies(&whole);
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!(((g - w) / w).abs() < 1e-6, "{g} vs {w}");
    }
    let gap = dir.path().join("gap.csv");
    let rows: Vec<_> = epoch
        .iter()
        .enumerate()
        .filter(|(k, _)| !(1000..1300).contains(k))
        .map(|(_, r)| r.clone())
        .collect();
    write_record(&gap, &rows);
    let err = bad_input(flexfly().arg("identify").arg(&gap));
    assert!(
        err.contains("gap.csv") && err.contains("off the uniform grid"),
        "{err}"
    );
}

/// `--columns c0,c0` gave no modes or spurious ones (a rank-deficient Hankel matrix). A column
/// named twice, or the time column as a channel, is now refused: exit 2 naming `--columns`.
#[test]
fn regress_identify_refuses_duplicate_columns() {
    for cols in ["acc_a,acc_a", "acc_b,time"] {
        let err =
            bad_input(flexfly().args(["identify", "tests/data/two_mode.csv", "--columns", cols]));
        assert!(
            err.contains("--columns") && err.contains("two_mode.csv"),
            "{cols}: {err}"
        );
    }
}

/// dt = 1e-300 s, 1e300 s or a denormal printed "inf" frequencies, "dt = inf s" or
/// "dt = 0 s" (and hung with --plot). A sampling interval outside 1 ns ..= 1 day is now
/// refused: exit 2 naming the file.
#[test]
fn regress_identify_refuses_implausible_sampling() {
    let dir = tempfile::tempdir().unwrap();
    for dt in [1e-300, 1e300, 5e-324] {
        let rows: Vec<_> = two_mode()
            .into_iter()
            .enumerate()
            .map(|(k, (_, y))| (k as f64 * dt, y))
            .collect();
        let path = dir.path().join("dt.csv");
        write_record(&path, &rows);
        let err = bad_input(flexfly().arg("identify").arg(&path));
        assert!(
            err.contains("dt.csv") && err.contains("implausible"),
            "dt {dt}: {err}"
        );
    }
}

/// `--segments 50` on 3000 samples printed "0/50 found, std 0.000e0" (exit 0); `--decimate 1000`
/// and a too-short `--window` gave exit 1 without the flag named. Each is now refused before
/// the fit: exit 2 naming the flag and the most it can be.
#[test]
fn regress_identify_too_short_settings_name_their_flag() {
    for (flag, value, needle) in [
        (
            "--segments",
            "50",
            "--segments: expected at most 44 segments",
        ),
        ("--decimate", "1000", "--decimate: expected at most 44"),
        ("--window", "20", "--window: expected at least 68 samples"),
    ] {
        let err = bad_input(flexfly().args(["identify", "tests/data/two_mode.csv", flag, value]));
        assert!(err.contains(needle), "{flag}: {err}");
    }
}

/// `identify --plot old.png --save DIR/` refused the directory (exit 2) after old.png had been
/// replaced by the new figure. Outputs now move into place only when the whole command has
/// succeeded: old.png stays as it was.
#[test]
fn regress_identify_refused_save_keeps_the_old_plot() {
    let dir = tempfile::tempdir().unwrap();
    let old = dir.path().join("old.png");
    std::fs::write(&old, "old\n").unwrap();
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    let err = bad_input(
        flexfly()
            .args(["identify", "tests/data/two_mode.csv", "--plot"])
            .arg(&old)
            .arg("--save")
            .arg(dir.path().join("sub")),
    );
    assert!(err.contains("not a regular file"), "{err}");
    assert_eq!(std::fs::read(&old).unwrap(), b"old\n");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        2,
        "a temporary was left"
    );
}

/// `export-model --out x.toml --npz x.toml` exited 0 with a model file naming itself as its
/// matrices, and `--out -` / `--npz -` wrote files called `-`. The same file twice and a .npz to
/// stdout are now refused (exit 2 naming the flags); `--out -` writes the TOML to stdout.
#[test]
fn regress_export_model_out_and_npz_paths() {
    let dir = tempfile::tempdir().unwrap();
    let x = dir.path().join("x.toml");
    for extra in [vec!["--npz", x.to_str().unwrap()], vec!["--npz", "-"]] {
        let err = bad_input(
            flexfly()
                .current_dir(dir.path())
                .args([
                    "export-model",
                    &format!("{}/scenarios/case1_x045.toml", env!("CARGO_MANIFEST_DIR")),
                    "--out",
                ])
                .arg(&x)
                .args(&extra),
        );
        assert!(err.contains("--npz"), "{extra:?}: {err}");
    }
    let out = success(flexfly().current_dir(dir.path()).args([
        "export-model",
        &format!("{}/scenarios/case1_x045.toml", env!("CARGO_MANIFEST_DIR")),
        "--out",
        "-",
    ]));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("reference_length") && text.contains("[structure]"),
        "{text}"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "files were written"
    );
}

/// `flight-test --speeds 5e-324,...` was accepted (a denormal speed ratio, V = inf). Speed
/// ratios below 0.01 are now refused: exit 2 naming `--speeds`.
#[test]
fn regress_flight_test_refuses_a_vanishing_speed() {
    let err = bad_input(flexfly().args([
        "flight-test",
        "scenarios/case1_x045.toml",
        "--speeds",
        "5e-324,0.5,0.6",
    ]));
    assert!(err.contains("--speeds") && err.contains("0.01"), "{err}");
}

/// `compare --sweep` refused aircraft.stabilizer_position from -3 and flight.altitude from 0
/// with the speed-ratio rule `0 < from < to <= 1000`. The swept key's values are now the
/// scenario's to check at each point, as in `sweep`: both run.
#[test]
fn regress_compare_sweep_takes_each_keys_range() {
    for (key, from, to) in [
        ("aircraft.stabilizer_position", "-3", "-1"),
        ("flight.altitude", "0", "30000"),
    ] {
        let v = success_json(flexfly().args([
            "compare",
            "scenarios/case1_x045.toml",
            "--sweep",
            key,
            &format!("--sweep-from={from}"),
            &format!("--sweep-to={to}"),
            "--sweep-steps",
            "3",
            "--json",
        ]));
        let values: Vec<f64> = v["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["value"].as_f64().unwrap())
            .collect();
        let (a, b): (f64, f64) = (from.parse().unwrap(), to.parse().unwrap());
        assert_eq!(values, [a, 0.5 * (a + b), b], "{key}");
    }
}

/// Sweeping an integer key (`aerodynamics.fit_terms`) failed at every point: "expected i64,
/// found floating point 2.0". Whole values now go to the scenario as TOML integers (a real key
/// reads them as the same number).
#[test]
fn regress_sweep_integer_key_takes_whole_numbers() {
    let v = success_json(flexfly().args([
        "sweep",
        "scenarios/case1_x045_unsteady.toml",
        "--set",
        "aerodynamics.wagner=\"fit\"",
        "--param",
        "aerodynamics.fit_terms",
        "--from",
        "2",
        "--to",
        "4",
        "--steps",
        "3",
        "-q",
        "--json",
    ]));
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 3, "{v}");
    for p in points {
        assert!(p["error"].is_null(), "{p}");
    }
}

/// flight-test paired every identified pole with the nearest eigenvalue: with a 0.5 s decay
/// under full noise a 473 rad/s pole was labelled "bending" (eigenvalue near 60 rad/s), and
/// with fewer than two modes the text read "( and bending)", "sigma of  quadratic". A pole is
/// now paired only within 25 % of the eigenvalue's frequency, the others are listed as
/// unpaired, and without two paired modes the text says the flutter speed is not predicted.
#[test]
fn regress_flight_test_pairs_modes_within_a_frequency_tolerance() {
    let args = [
        "flight-test",
        "scenarios/case1_x045.toml",
        "--speeds",
        "0.5,0.6,0.7",
        "--noise",
        "1",
        "--duration",
        "0.5",
    ];
    let v = success_json(flexfly().args(args).arg("--json"));
    let mut unpaired = 0;
    for pt in v["points"].as_array().unwrap() {
        for m in pt["modes"].as_array().unwrap() {
            let (w, eigen) = (m[1]["frequency"].as_f64().unwrap(), m[3].as_f64().unwrap());
            assert!((w - eigen).abs() <= 0.25 * eigen, "{m}");
        }
        unpaired += pt["unpaired"].as_array().map_or(0, Vec::len);
    }
    assert!(unpaired > 0, "{v}");
    let text = String::from_utf8(success(flexfly().args(args)).stdout).unwrap();
    assert!(
        text.contains("unpaired") && text.contains("not predicted"),
        "{text}"
    );
    assert!(
        !text.contains("( and") && !text.contains("of  quadratic"),
        "{text}"
    );
}

/// NExT-ERA on 32 channels of 20,000 samples ran for minutes (the correlations cost
/// channels^2 x lags x samples products: 5e10 here, 2e11 on 64 channels). The work is now
/// bounded before any is done: exit 2 naming `--columns`.
#[test]
fn regress_identify_next_era_work_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wide.csv");
    let mut s = String::from("t_s");
    for c in 0..32 {
        s += &format!(",c{c}");
    }
    s += "\n";
    for k in 0..20_000u64 {
        s += &format!("{}", k as f64 * 0.005);
        for c in 0..32u64 {
            // A deterministic pseudo-random signal.
            let x = (k.wrapping_mul(2_654_435_761).wrapping_add(c * 40_503) % 1000) as f64;
            s += &format!(",{}", x / 1000.0 - 0.5);
        }
        s += "\n";
    }
    std::fs::write(&path, s).unwrap();
    let err = bad_input(
        flexfly()
            .arg("identify")
            .arg(&path)
            .args(["--method", "next-era"]),
    );
    assert!(
        err.contains("--columns") && err.contains("32 channels"),
        "{err}"
    );
}

/// Fixed bug: two modes dominated by one coordinate were labelled `q3` and `q3-2`, which reads
/// as a subtraction. The second is now `q3#2`. The model: M = I and K = Q diag(100, 400, 900) Q^T
/// with Q's first two columns (0.7071, +-0.5, +-0.5): both modes have 1/2 of their energy in
/// `a` and 1/4 in each of the others, so both are `a` modes.
#[test]
fn regress_repeated_labels_are_numbered_with_a_hash() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let q = [[h, h, 0.0], [0.5, -0.5, h], [0.5, -0.5, -h]];
    let w2 = [100.0, 400.0, 900.0];
    let k: Vec<String> = (0..3)
        .map(|i| {
            let row: Vec<String> = (0..3)
                .map(|j| {
                    format!(
                        "{:?}",
                        (0..3).map(|m| q[i][m] * w2[m] * q[j][m]).sum::<f64>()
                    )
                })
                .collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("m.toml"),
        format!(
            "units = \"si\"\nreference_length = 1.0\ndofs = [\"a\", \"b\", \"c\"]\n[structure]\nmass = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\nstiffness = [{}]\n",
            k.join(", ")
        ),
    )
    .unwrap();
    let s = dir.path().join("s.toml");
    std::fs::write(
        &s,
        "[model]\nfile = \"m.toml\"\n[flight]\ndensity = 1.225\nspeed = 10.0\n",
    )
    .unwrap();
    let modes = success_json(flexfly().arg("modes").arg(&s).arg("--json"));
    let labels: Vec<&str> = modes["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["label"].as_str().unwrap())
        .collect();
    assert!(
        labels.contains(&"a") && labels.contains(&"a#2"),
        "{labels:?}"
    );
    assert!(labels.iter().all(|l| !l.contains('-')), "{labels:?}");
}

/// Fixed bug: axis ticks read "10.0", "-100.0" and "-0.0" (plotters' default float text), and
/// the mode plot's title could read "s = -0.0000 +35.599i". Ticks are now written as a reader
/// would ("10", "-100", "0").
#[test]
fn regress_axis_ticks_read_as_written() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("l.svg");
    success(
        flexfly()
            .args(["locus", "scenarios/case1_x045.toml", "--plot"])
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let words: Vec<String> = text
        .split("</text>")
        .filter_map(|t| t.rsplit('>').next())
        .map(|t| t.trim().to_string())
        .collect();
    assert!(words.iter().any(|w| w == "-100"), "{words:?}");
    for bad in ["-100.0", "10.0", "-0", "-0.0"] {
        assert!(!words.iter().any(|w| w == bad), "{bad} in {words:?}");
    }
}

/// Fixed bug: a dashed curve's legend key was one polyline through the dash ends, drawn solid
/// (locus, compare, sweep). The key of the locus's dashed uncoupled modes is now two dashes or
/// more on the key's line, left of its text.
#[test]
fn regress_dashed_curves_have_dashed_legend_keys() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("l.svg");
    success(
        flexfly()
            .args(["locus", "scenarios/case1_x045.toml", "--plot"])
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let attr = |tag: &str, name: &str| -> Option<i64> {
        let v = tag
            .split(&format!(" {name}=\""))
            .nth(1)?
            .split('"')
            .next()?;
        v.parse().ok()
    };
    // The legend entry's text position.
    let entry = text
        .split("<text")
        .find(|t| t.contains("bending, uncoupled"))
        .expect("legend entry");
    let (tx, ty) = (attr(entry, "x").unwrap(), attr(entry, "y").unwrap());
    let dashes = text
        .split("<polyline")
        .skip(1)
        .filter_map(|p| p.split("points=\"").nth(1)?.split('"').next())
        .map(|pts| {
            pts.split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse::<i64>().unwrap(), y.parse::<i64>().unwrap())
                })
                .collect::<Vec<_>>()
        })
        .filter(|p| {
            p.len() == 2
                && p[0].1 == p[1].1
                && (p[0].1 - ty).abs() <= 12
                && p[1].0 < tx
                && tx - p[0].0 <= 40
        })
        .count();
    assert!(
        dashes >= 2,
        "{dashes} dashes left of the text at ({tx}, {ty})"
    );
}

/// Fixed bug: messages printed extreme numbers in full (`--speed 1e300` gave a 301-digit
/// number; a p-k failure near s = 0 printed a 300-digit imaginary part). They are in exponent
/// form now.
#[test]
fn regress_messages_print_extreme_numbers_short() {
    let out = flexfly()
        .args(["modes", "scenarios/case1_x045.toml", "--speed", "1e300"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("found 1e300"), "{err}");
    let e = flexfly::NumericError::Eigen {
        speed: 2.5e80,
        detail: "x".into(),
    };
    assert_eq!(
        e.to_string(),
        "eigenvalue computation failed at V = 2.5e80: x"
    );
    let digits = |s: &str| {
        s.split(|c: char| !c.is_ascii_digit())
            .map(str::len)
            .max()
            .unwrap_or(0)
    };
    assert!(digits(&err) < 20 && digits(&e.to_string()) < 20);
}

/// `margins --bode/--nyquist/--response`: the figures name the speeds drawn, the table has every
/// frequency of every speed, and a figure with a wrong extension is refused before any work.
#[test]
fn margins_draw_bode_and_nyquist_and_write_the_response() {
    let dir = tempfile::tempdir().unwrap();
    let (bode, nyq, csv) = (
        dir.path().join("b.svg"),
        dir.path().join("n.svg"),
        dir.path().join("r.csv"),
    );
    success(
        flexfly()
            .args([
                "margins",
                "scenarios/control/case1_canard.toml",
                "--from",
                "0.2",
                "--to",
                "0.8",
                "--steps",
                "3",
                "--bode",
            ])
            .arg(&bode)
            .arg("--nyquist")
            .arg(&nyq)
            .arg("--response")
            .arg(&csv),
    );
    for svg in [&bode, &nyq] {
        let text = std::fs::read_to_string(svg).unwrap();
        for label in ["V/V_DC = 0.200", "V/V_DC = 0.500", "V/V_DC = 0.800"] {
            assert!(text.contains(label), "{label} in {}", svg.display());
        }
    }
    let table = std::fs::read_to_string(&csv).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next().unwrap(),
        "surface,speed_ft_per_s,speed_ratio_V_DC,omega_rad_s,re,im,magnitude_db,phase_deg"
    );
    let ratios: std::collections::BTreeSet<String> = lines
        .map(|l| l.split(',').nth(2).unwrap().to_string())
        .collect();
    assert_eq!(ratios.len(), 3, "{ratios:?}");
    let out = flexfly()
        .args(["margins", "scenarios/control/case1_canard.toml", "--bode"])
        .arg(dir.path().join("b.pdf"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
