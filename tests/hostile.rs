//! Hostile input and faults (issue #14, first part): closed or full stdout, huge grids and
//! runs, extreme and non-finite values, leftovers of failed recordings, `--stdout` purity. Each
//! case ends within 10 s with exit 2 (bad input) or 1 (runtime fault), a message naming the flag
//! or key, no panic (exit 101), no file left behind and no existing file changed.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const S: &str = "scenarios/case1_x045.toml";

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

/// Runs with a 10 s deadline: (exit code, stdout, stderr).
fn run(cmd: &mut Command) -> (Option<i32>, String, String) {
    let mut child = cmd.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let start = Instant::now();
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if start.elapsed() > Duration::from_secs(10) {
            let _ = child.kill();
            panic!("did not finish within 10 s: {cmd:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let (o, e) = (t_out.join().unwrap(), t_err.join().unwrap());
    (status.code(), String::from_utf8_lossy(&o).into_owned(), String::from_utf8_lossy(&e).into_owned())
}

fn expect(args: &[&str], code: i32, message: &str) {
    let (c, _, err) = run(flexfly().args(args));
    assert_eq!(c, Some(code), "{args:?}: {err}");
    assert!(err.contains(message), "{args:?}: expected `{message}` in: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

#[test]
fn full_stdout_is_exit_1_with_a_message() {
    if !Path::new("/dev/full").exists() {
        eprintln!("SKIPPED: no /dev/full");
        return;
    }
    for args in [&["stability", S][..], &["modes", S, "--json"][..], &["simulate", S, "-q"][..], &["locus", S, "--steps", "20"][..]] {
        let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
        let out = flexfly().args(args).stdout(full).stderr(Stdio::piped()).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains("cannot write to stdout"), "{args:?}: {err}");
    }
}

/// `flexfly locus ... | head -1`: the reader goes away; flexfly ends quietly with exit 0.
#[test]
fn closed_pipe_ends_quietly() {
    let mut child = flexfly().args(["locus", S, "--from", "0.05", "--to", "1.5", "--steps", "20000"]).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let mut first = [0u8; 64];
    let mut out = child.stdout.take().unwrap();
    out.read_exact(&mut first).unwrap();
    drop(out);
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(start.elapsed() < Duration::from_secs(10), "still running after the pipe closed");
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert_eq!(status.code(), Some(0), "{err}");
    assert!(err.is_empty(), "{err}");
}

#[test]
fn huge_grids_are_refused_with_the_limit() {
    expect(&["stability", S, "--steps", "18446744073709551615"], 2, "--from/--to/--steps: expected 0 < from < to <= 1000 and 1 <= steps <= 1000000, found 0.02 .. 3, 18446744073709551615");
    expect(&["locus", S, "--steps", "1000000000"], 2, "1 <= steps <= 1000000");
    expect(&["sweep", S, "--param", "aircraft.wing_position", "--from", "0.3", "--to", "0.5", "--steps", "4294967296", "--param2", "aircraft.stabilizer_position", "--from2", "0", "--to2", "1", "--steps2", "4294967296"], 2, "--steps/--steps2: expected at most 1000000 per axis and 10000000 points in all");
    expect(&["sweep", S, "--param", "aircraft.wing_position", "--from", "0.3", "--to", "0.5", "--steps", "5000", "--param2", "aircraft.stabilizer_position", "--from2", "0", "--to2", "1", "--steps2", "5000"], 2, "10000000 points in all, found 5000 x 5000");
}

#[test]
fn huge_runs_are_refused_with_the_key() {
    expect(&["simulate", S, "--set", "simulation.method=\"rk4\"", "--set", "simulation.step=1e-9", "--set", "simulation.duration=1"], 2, "`simulation.step`: expected at least 1/1000 of the output interval");
    expect(&["simulate", S, "--set", "simulation.output_rate=1e9"], 2, "`simulation.output_rate`: expected at most 1e6 Hz, found 1000000000");
    expect(&["simulate", S, "--set", "simulation.duration=1e7"], 2, "`simulation.duration`: expected at most 1e8 output samples in a run");
    expect(&["simulate", S, "--set", "detection.window=1e12"], 2, "`detection.window`: expected at most the run's duration (4 s) and 1e6 samples, found 1000000000000");
}

#[test]
fn extreme_and_non_finite_values_are_refused() {
    expect(&["locus", S, "--to", "1e300"], 2, "0 < from < to <= 1000");
    expect(&["modes", S, "--speed-ratio", "1e300"], 2, "--speed-ratio: expected a number from");
    expect(&["modes", S, "--speed", "1e300"], 2, "--speed: expected at most 1000 V_DC");
    expect(&["stability", S, "--to", "inf"], 2, "0 < from < to <= 1000");
    expect(&["validate", S, "--window", "inf"], 2, "--window: expected a number from 0.001 to 10000, found inf");
    expect(&["validate", S, "--tolerance", "NaN"], 2, "--tolerance: expected a number");
    expect(&["simulate", S, "--set", "flight.speed_ratio=1e6"], 2, "`flight.speed_ratio`: expected at most 1000, found 1000000");
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("x.rrd");
    for cmd in ["simulate", "modes"] {
        expect(&[cmd, S, "--exaggerate", "nan", "--save", rrd.to_str().unwrap()], 2, "--exaggerate: expected a number from 0 to 1000000, found NaN");
    }
    assert!(listing(dir.path()).is_empty());
}

/// A failed recording leaves nothing behind and never replaces an existing file.
#[test]
fn failed_recording_leaves_no_partial_and_keeps_the_old_file() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("m.rrd");
    std::fs::write(&rrd, b"old recording").unwrap();
    expect(&["modes", S, "--animate", "foo", "--save", rrd.to_str().unwrap()], 2, "--animate");
    assert_eq!(listing(dir.path()), vec!["m.rrd".to_string()]);
    assert_eq!(std::fs::read(&rrd).unwrap(), b"old recording");
    let model_rrd = dir.path().join("g.rrd");
    expect(&["modes", "scenarios/lag_section.toml", "--animate", "bending", "--save", model_rrd.to_str().unwrap()], 2, "--animate: expected the label of an oscillatory root (plunge, pitch), found `bending`");
    assert_eq!(listing(dir.path()), vec!["m.rrd".to_string()]);
}

/// `--stdout` carries the recording only: the table goes to stderr.
#[test]
fn stdout_recording_has_no_text() {
    let (c, out, err) = run(flexfly().args(["simulate", S, "-q", "--set", "simulation.duration=0.2", "--stdout"]));
    assert_eq!(c, Some(0), "{err}");
    assert!(!out.contains("detection:"), "the table went into the recording");
    assert!(err.contains("detection:"), "{err}");
}
