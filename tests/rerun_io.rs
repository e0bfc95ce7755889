//! Rerun recordings decoded in Rust and checked against the CSV output; streaming to a headless
//! receiver; an unreachable viewer fails fast and clearly.

#[path = "support/skip.rs"]
mod skip;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use re_chunk::Chunk;
use rerun::external::re_log_encoding::DecoderApp;
use rerun::external::re_log_types::LogMsg;

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

/// entity -> (t_s -> first scalar) for every scalar series on `sim_time`; plus all entity paths.
fn decode(
    path: &Path,
    tolerate_truncation: bool,
) -> (BTreeMap<String, BTreeMap<i64, f64>>, Vec<String>) {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut series: BTreeMap<String, BTreeMap<i64, f64>> = BTreeMap::new();
    let mut entities = Vec::new();
    for msg in DecoderApp::decode_lazy(file) {
        let msg = match msg {
            Ok(m) => m,
            Err(e) if tolerate_truncation => {
                eprintln!("decode stopped: {e}");
                break;
            }
            Err(e) => panic!("{}: {e}", path.display()),
        };
        let LogMsg::ArrowMsg(store, arrow) = msg else {
            continue;
        };
        if store.kind() != rerun::StoreKind::Recording {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
        let ent = chunk.entity_path().to_string();
        entities.push(ent.clone());
        let Some(times) = chunk
            .timelines()
            .iter()
            .find(|(n, _)| n.as_str() == "sim_time")
            .map(|(_, c)| c.times_raw().to_vec())
        else {
            continue;
        };
        for id in chunk.components_identifiers().collect::<Vec<_>>() {
            if !id.as_str().contains("scalars") {
                continue;
            }
            let s = series.entry(ent.clone()).or_default();
            for (t, vals) in times.iter().zip(chunk.iter_slices::<f64>(id)) {
                if let Some(v) = vals.first() {
                    s.insert(*t, *v);
                }
            }
        }
    }
    entities.sort();
    entities.dedup();
    (series, entities)
}

fn csv_columns(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            rec.unwrap()
                .iter()
                .map(|x| x.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    (header, rows)
}

fn run_saved(dir: &Path, extra: &[&str]) -> (PathBuf, PathBuf) {
    let (csv, rrd) = (dir.join("run.csv"), dir.join("run.rrd"));
    let out = flexfly()
        .args(["simulate", "scenarios/case1_x045.toml", "--quiet", "--csv"])
        .arg(&csv)
        .arg("--save")
        .arg(&rrd)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (csv, rrd)
}

fn assert_series_match_csv(series: &BTreeMap<String, BTreeMap<i64, f64>>, csv: &Path) {
    let (header, rows) = csv_columns(csv);
    let sc = flexfly::scenario::load(Path::new("scenarios/case1_x045.toml"), &[]).unwrap();
    let p = flexfly::simulate::prepare(&sc).unwrap();
    assert_eq!(header.len(), p.channels.len() + 1, "{header:?}");
    for (col, name) in header.iter().enumerate().skip(1) {
        let entity = format!("/signals/{}", p.channels[col - 1].name);
        assert!(
            name.starts_with(&entity["/signals/".len()..]),
            "{name} vs {entity}"
        );
        let s = series
            .get(&entity)
            .unwrap_or_else(|| panic!("{entity} missing; have {:?}", series.keys()));
        assert_eq!(s.len(), rows.len(), "{entity}: samples");
        for row in &rows {
            let t_ns = (row[0] * 1e9).round() as i64;
            let got = s
                .get(&t_ns)
                .unwrap_or_else(|| panic!("{entity}: no sample at t = {}", row[0]));
            assert_eq!(
                got.to_bits(),
                row[col].to_bits(),
                "{entity} at t = {}",
                row[0]
            );
        }
    }
}

#[test]
fn saved_rrd_series_equal_csv_and_aircraft_is_recorded() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, rrd) = run_saved(dir.path(), &[]);
    let (series, entities) = decode(&rrd, false);
    assert_series_match_csv(&series, &csv);
    for e in ["/aircraft", "/aircraft/airframe", "/events", "/scenario"] {
        assert!(
            entities.iter().any(|x| x == e),
            "{e} missing in {entities:?}"
        );
    }
    // No partial file left beside the recording.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn rrd_is_complete_after_amplitude_limit_stop() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, rrd) = run_saved(dir.path(), &["--set", "flight.speed_ratio=1.5"]);
    let (series, _) = decode(&rrd, false);
    assert_series_match_csv(&series, &csv);
    assert!(
        csv_columns(&csv).1.len() < 200,
        "the amplitude limit ended the run early"
    );
}

#[test]
fn unreachable_viewer_fails_fast_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("never.csv");
    let start = Instant::now();
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "--quiet",
            "--connect",
            "rerun+http://127.0.0.1:9/proxy",
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        start.elapsed() < Duration::from_secs(30),
        "took {:?}",
        start.elapsed()
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no viewer accepted data at rerun+http://127.0.0.1:9/proxy"),
        "{err}"
    );
    assert!(!csv.exists());
}

fn rerun_cli() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("FLEXFLY_RERUN_CLI") {
        return Some(PathBuf::from(p));
    }
    // An absolute path: the spawn test puts a wrapper named `rerun` first on PATH that execs
    // this one, and a bare name would exec the wrapper itself, forever.
    let found = std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|d| d.join("rerun"))
        .find(|p| p.is_file())?;
    let ok = Command::new(&found)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    ok.then_some(found)
}

#[test]
fn streams_to_headless_receiver_on_loopback() {
    let Some(cli) = rerun_cli() else {
        skip::skip(
            "streams_to_headless_receiver_on_loopback",
            "no `rerun` CLI (set FLEXFLY_RERUN_CLI; .ci/run installs it)",
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let received = dir.path().join("received.rrd");
    let port = 19000 + (std::process::id() % 1000) as u16;
    let mut server = Command::new(&cli)
        .arg("--save")
        .arg(&received)
        .args(["--bind", "127.0.0.1", "--port", &port.to_string()])
        .env("RERUN_ANALYTICS", "0")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Wait for the receiver to listen.
    let deadline = Instant::now() + Duration::from_secs(30);
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(Instant::now() < deadline, "receiver did not start");
        std::thread::sleep(Duration::from_millis(200));
    }
    let csv = dir.path().join("sent.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "--quiet",
            "--connect",
            &format!("rerun+http://127.0.0.1:{port}/proxy"),
            "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2));
    let _ = server.kill();
    let _ = server.wait();
    // The pip `rerun` is a wrapper: killing it leaves the real receiver running.
    let _ = Command::new("pkill")
        .arg("-f")
        .arg(received.to_str().unwrap())
        .status();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The receiver's file has no footer (it was killed): decode what arrived.
    let (series, entities) = decode(&received, true);
    assert_series_match_csv(&series, &csv);
    assert!(entities.iter().any(|e| e == "/aircraft/airframe"));
}

/// `--stdout` writes a complete recording to stdout (for `| rerun -`): decoded, it holds the
/// same pitch series as a saved file of the same run.
#[test]
fn stdout_recording_equals_saved_recording() {
    let dir = tempfile::tempdir().unwrap();
    let (piped, saved) = (dir.path().join("piped.rrd"), dir.path().join("saved.rrd"));
    let args = [
        "simulate",
        "scenarios/case1_x045.toml",
        "-q",
        "--set",
        "simulation.duration=0.5",
    ];
    let out = flexfly()
        .args(args)
        .arg("--stdout")
        .stderr(Stdio::inherit())
        .output()
        .unwrap();
    assert!(out.status.success());
    std::fs::write(&piped, &out.stdout).unwrap();
    assert!(
        flexfly()
            .args(args)
            .arg("--save")
            .arg(&saved)
            .output()
            .unwrap()
            .status
            .success()
    );
    let (a, ents) = decode(&piped, false);
    let (b, _) = decode(&saved, false);
    assert_eq!(a["/signals/pitch"].len(), 501);
    assert_eq!(a["/signals/pitch"], b["/signals/pitch"]);
    assert!(ents.iter().any(|e| e.starts_with("/aircraft")), "{ents:?}");
}

/// `locus`, `modes --animate`, `validate` and `identify` recordings hold their entities.
#[test]
fn locus_modes_and_validate_recordings_have_their_entities() {
    let dir = tempfile::tempdir().unwrap();
    let runs: [(&str, Vec<&str>, &[&str]); 4] = [
        (
            "identify.rrd",
            vec!["identify", "tests/data/two_mode.csv", "--time", "time"],
            &[
                "/identify/diagram/stable",
                "/identify/diagram/unstable",
                "/identify/diagram/modes",
                "/identify/table",
            ],
        ),
        (
            "locus.rrd",
            vec![
                "locus",
                "scenarios/case1_x045.toml",
                "--from",
                "0.5",
                "--to",
                "1.0",
                "--steps",
                "20",
            ],
            &["/locus/paths", "/locus/roots", "/locus/uncoupled"],
        ),
        (
            "modes.rrd",
            vec![
                "modes",
                "scenarios/case1_x045.toml",
                "--speed-ratio",
                "0.867",
                "--animate",
                "pitch",
            ],
            &["/modes", "/geometry/lines"],
        ),
        (
            "validate.rrd",
            vec!["validate", "scenarios/case1_x045.toml"],
            &[
                "/validation/roots/eigen",
                "/validation/roots/identified",
                "/validation/table",
            ],
        ),
    ];
    for (file, args, expected) in runs {
        let path = dir.path().join(file);
        let out = flexfly()
            .args(&args)
            .arg("--save")
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let (_, ents) = decode(&path, false);
        for e in expected {
            assert!(
                ents.iter().any(|x| x.starts_with(e)),
                "{file}: {e} missing from {ents:?}"
            );
        }
    }
}

/// `--spawn` starts a viewer (here a stand-in `rerun` on PATH that runs the real CLI as a
/// headless receiver), bound to loopback, and everything arrives.
#[cfg(unix)]
#[test]
fn spawn_starts_a_loopback_viewer_that_receives_everything() {
    use std::os::unix::fs::PermissionsExt;
    let test = "spawn_starts_a_loopback_viewer_that_receives_everything";
    let Some(cli) = rerun_cli() else {
        skip::skip(
            test,
            "no `rerun` CLI (set FLEXFLY_RERUN_CLI; .ci/run installs it)",
        );
        return;
    };
    if std::net::TcpStream::connect(("127.0.0.1", 9876)).is_ok() {
        skip::skip(
            test,
            "a viewer already listens on 9876 (spawn would reuse it)",
        );
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join("bin");
    std::fs::create_dir(&bin).unwrap();
    let fake = bin.join("rerun");
    std::fs::write(
        &fake,
        "#!/bin/sh\nif [ \"$1\" = \"--version\" ]; then exec \"$FLEXFLY_REAL_RERUN\" --version; fi\n\
         echo \"$@\" > \"$FLEXFLY_SPAWN_OUT.args\"\n\
         exec \"$FLEXFLY_REAL_RERUN\" --save \"$FLEXFLY_SPAWN_OUT\" \"$@\"\n",
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let (received, csv) = (dir.path().join("spawned.rrd"), dir.path().join("sent.csv"));
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    // The spawned viewer outlives flexfly and inherits its stdout/stderr: files, not pipes,
    // or waiting for flexfly's output would wait for the viewer too.
    let log = dir.path().join("flexfly.log");
    let status = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "--quiet",
            "--spawn",
            "--csv",
        ])
        .arg(&csv)
        .env("PATH", path)
        .env("FLEXFLY_REAL_RERUN", &cli)
        .env("FLEXFLY_SPAWN_OUT", &received)
        .env("RERUN_ANALYTICS", "0")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .status()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2));
    // The pip `rerun` is a wrapper around the real binary: stop every process saving there.
    let _ = Command::new("pkill")
        .arg("-f")
        .arg(received.to_str().unwrap())
        .status();
    assert!(
        status.success(),
        "{}",
        std::fs::read_to_string(&log).unwrap_or_default()
    );
    let args = std::fs::read_to_string(dir.path().join("spawned.rrd.args")).unwrap();
    assert!(args.contains("--bind 127.0.0.1"), "{args}");
    let (series, entities) = decode(&received, true);
    assert_series_match_csv(&series, &csv);
    assert!(entities.iter().any(|e| e == "/aircraft/airframe"));
}

/// sim_time (ns) -> z of the trailing-edge point of the chord drawn on `/geometry/lines`.
fn trailing_edge_frames(rrd: &Path) -> BTreeMap<i64, f32> {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    let mut frames: BTreeMap<i64, f32> = BTreeMap::new();
    for msg in DecoderApp::decode_lazy(file) {
        let LogMsg::ArrowMsg(store, arrow) = msg.unwrap() else {
            continue;
        };
        if store.kind() != rerun::StoreKind::Recording {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
        if chunk.entity_path().to_string() != "/geometry/lines" {
            continue;
        }
        let Some(times) = chunk
            .timelines()
            .iter()
            .find(|(n, _)| n.as_str() == "sim_time")
            .map(|(_, c)| c.times_raw().to_vec())
        else {
            continue;
        };
        let id = chunk
            .components_identifiers()
            .find(|c| c.as_str().contains("strips"))
            .expect("strips component");
        for (t, strips) in times
            .iter()
            .zip(chunk.iter_component::<rerun::components::LineStrip3D>(id))
        {
            let te = strips.as_slice()[1].0[1];
            frames.insert(*t, te.z());
        }
    }
    frames
}

/// A model file's recording: every CSV column (DOFs, rates, outputs, gust) equals its
/// `/signals/<name>` series bit for bit, and the `[geometry]` is drawn at 50 frames per second
/// with the chord's trailing-edge point moving as the `trailing_edge` output says.
#[test]
fn model_file_rrd_series_equal_csv_and_geometry_is_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, rrd) = (dir.path().join("lag.csv"), dir.path().join("lag.rrd"));
    let scenario = "scenarios/lag_section.toml";
    let out = flexfly()
        .args([
            "simulate",
            scenario,
            "--quiet",
            "--exaggerate",
            "1",
            "--set",
            "simulation.duration=1.0",
            "--csv",
        ])
        .arg(&csv)
        .arg("--save")
        .arg(&rrd)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let sc = flexfly::scenario::load(Path::new(scenario), &[]).unwrap();
    let p = flexfly::simulate::prepare(&sc).unwrap();
    let (series, entities) = decode(&rrd, false);
    let (header, rows) = csv_columns(&csv);
    assert_eq!(header.len(), p.channels.len() + 1);
    for (k, ch) in p.channels.iter().enumerate() {
        assert_eq!(header[k + 1], ch.column);
        let entity = format!("/signals/{}", ch.name);
        let s = series
            .get(&entity)
            .unwrap_or_else(|| panic!("{entity} missing; have {:?}", series.keys()));
        assert_eq!(s.len(), rows.len(), "{entity}: samples");
        for row in &rows {
            let got = s[&((row[0] * 1e9).round() as i64)];
            assert_eq!(
                got.to_bits(),
                row[k + 1].to_bits(),
                "{entity} at t = {}",
                row[0]
            );
        }
    }
    for e in ["/geometry", "/geometry/lines", "/events", "/scenario"] {
        assert!(
            entities.iter().any(|x| x == e),
            "{e} missing in {entities:?}"
        );
    }
    // The drawn chord: strips [[LE, EA], [EA, TE]]; the TE point's z is -(trailing_edge output)
    // (deflection down, z up), exaggeration 1.
    let frames = trailing_edge_frames(&rrd);
    assert!(
        (49..=51).contains(&frames.len()),
        "{} frames for 1 s at 50 fps",
        frames.len()
    );
    let te_col = header.iter().position(|h| h == "trailing_edge_m").unwrap();
    for (t, z) in &frames {
        let row = rows
            .iter()
            .find(|r| ((r[0] * 1e9).round() as i64) == *t)
            .unwrap();
        assert!(
            (f64::from(*z) + row[te_col]).abs() < 1e-6,
            "t = {t} ns: drawn z {z}, output {}",
            row[te_col]
        );
    }
}

/// `locus --save` and `modes --animate --save` on a model file: the roots on the `airspeed`
/// timeline (one frame per speed) and the animated `[geometry]`.
#[test]
fn model_file_locus_and_modes_recordings() {
    let dir = tempfile::tempdir().unwrap();
    let (locus, modes) = (dir.path().join("locus.rrd"), dir.path().join("modes.rrd"));
    let out = flexfly()
        .args([
            "locus",
            "scenarios/lag_section.toml",
            "--from",
            "0.2",
            "--to",
            "1.6",
            "--steps",
            "71",
            "--csv",
        ])
        .arg(dir.path().join("l.csv"))
        .arg("--save")
        .arg(&locus)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = flexfly()
        .args([
            "modes",
            "scenarios/lag_section.toml",
            "--animate",
            "pitch",
            "--save",
        ])
        .arg(&modes)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let file = std::io::BufReader::new(std::fs::File::open(&locus).unwrap());
    let mut ticks = std::collections::BTreeSet::new();
    for msg in DecoderApp::decode_lazy(file) {
        let LogMsg::ArrowMsg(store, arrow) = msg.unwrap() else {
            continue;
        };
        if store.kind() != rerun::StoreKind::Recording {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
        if chunk.entity_path().to_string() == "/locus/roots"
            && let Some((_, c)) = chunk
                .timelines()
                .iter()
                .find(|(n, _)| n.as_str() == "airspeed")
        {
            ticks.extend(c.times_raw().iter().copied());
        }
    }
    // V / V_ref x 10^4 from 0.2 to 1.6: 71 speeds.
    assert_eq!(ticks.len(), 71);
    assert_eq!(
        (*ticks.first().unwrap(), *ticks.last().unwrap()),
        (2000, 16000)
    );
    let (_, entities) = decode(&modes, false);
    for e in ["/geometry", "/geometry/lines", "/modes"] {
        assert!(
            entities.iter().any(|x| x == e),
            "{e} missing in {entities:?}"
        );
    }
}
