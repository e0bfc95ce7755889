//! Hostile input and faults (issue #14, first part): closed or full stdout, huge grids and
//! runs, extreme and non-finite values, leftovers of failed recordings, `--stdout` purity. Each
//! case ends within 10 s with exit 2 (bad input) or 1 (runtime fault), a message naming the flag
//! or key, no panic (exit 101), no file left behind and no existing file changed.

#[path = "support/skip.rs"]
mod skip;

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
    run_within(cmd, Duration::from_secs(10))
}

fn run_within(cmd: &mut Command, deadline: Duration) -> (Option<i32>, String, String) {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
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
        if start.elapsed() > deadline {
            let _ = child.kill();
            panic!("did not finish within {deadline:?}: {cmd:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let (o, e) = (t_out.join().unwrap(), t_err.join().unwrap());
    (
        status.code(),
        String::from_utf8_lossy(&o).into_owned(),
        String::from_utf8_lossy(&e).into_owned(),
    )
}

/// Runs `cmd` with stdout on /dev/full: it must fail (exit 1) saying it cannot write there.
fn fails_on_full_stdout(cmd: &mut Command, what: &str) {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = cmd.stdout(full).stderr(Stdio::piped()).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{what}: {err}");
    assert!(err.contains("cannot write to stdout"), "{what}: {err}");
}

fn expect(args: &[&str], code: i32, message: &str) {
    let (c, _, err) = run(flexfly().args(args));
    assert_eq!(c, Some(code), "{args:?}: {err}");
    assert!(
        err.contains(message),
        "{args:?}: expected `{message}` in: {err}"
    );
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn full_stdout_is_exit_1_with_a_message() {
    if !Path::new("/dev/full").exists() {
        skip::skip("full_stdout_is_exit_1_with_a_message", "no /dev/full");
        return;
    }
    for args in [
        &["stability", S][..],
        &["modes", S, "--json"][..],
        &["simulate", S, "-q"][..],
        &["locus", S, "--steps", "20"][..],
    ] {
        fails_on_full_stdout(flexfly().args(args), &format!("{args:?}"));
    }
}

/// `flexfly locus ... | head -1`: the reader goes away; flexfly ends quietly with exit 0.
#[test]
fn closed_pipe_ends_quietly() {
    let mut child = flexfly()
        .args([
            "locus", S, "--from", "0.05", "--to", "1.5", "--steps", "20000",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 64];
    let mut out = child.stdout.take().unwrap();
    out.read_exact(&mut first).unwrap();
    drop(out);
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "still running after the pipe closed"
        );
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    assert_eq!(status.code(), Some(0), "{err}");
    assert!(err.is_empty(), "{err}");
}

/// Two-parameter sweeps too large per axis or in all are refused with the limit.
fn expect_huge_2d_sweeps_refused() {
    expect(
        &[
            "sweep",
            S,
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.5",
            "--steps",
            "4294967296",
            "--param2",
            "aircraft.stabilizer_position",
            "--from2",
            "0",
            "--to2",
            "1",
            "--steps2",
            "4294967296",
        ],
        2,
        "--steps/--steps2: expected at most 1000000 per axis and 10000000 points in all",
    );
    expect(
        &[
            "sweep",
            S,
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.5",
            "--steps",
            "5000",
            "--param2",
            "aircraft.stabilizer_position",
            "--from2",
            "0",
            "--to2",
            "1",
            "--steps2",
            "5000",
        ],
        2,
        "10000000 points in all, found 5000 x 5000",
    );
}

#[test]
fn huge_grids_are_refused_with_the_limit() {
    expect(
        &["stability", S, "--steps", "18446744073709551615"],
        2,
        "--from/--to/--steps: expected 0 < from < to <= 1000 and 2 ..= 1000001 speeds, found 0.02 .. 3, 18446744073709551615",
    );
    expect(
        &["locus", S, "--steps", "1000000000"],
        2,
        "2 ..= 1000001 speeds",
    );
    // Grids that need two intervals (three speeds) keep needing them.
    expect(
        &["compare", S, "--steps", "2"],
        2,
        "--steps: expected at least 3 speeds, found 2",
    );
    expect(
        &[
            "sweep",
            S,
            "--param",
            "aircraft.wing_position",
            "--from",
            "0.3",
            "--to",
            "0.5",
            "--steps",
            "2",
            "--speed-steps",
            "2",
        ],
        2,
        "--speed-steps: expected at least 3 speeds, found 2",
    );
    expect_huge_2d_sweeps_refused();
}

#[test]
fn huge_runs_are_refused_with_the_key() {
    expect(
        &[
            "simulate",
            S,
            "--set",
            "simulation.method=\"rk4\"",
            "--set",
            "simulation.step=1e-9",
            "--set",
            "simulation.duration=1",
        ],
        2,
        "--set simulation.step=1e-9: expected at least 1/1000 of the output interval",
    );
    expect(
        &["simulate", S, "--set", "simulation.output_rate=1e9"],
        2,
        "--set simulation.output_rate=1e9: expected at most 1e6 Hz, found 1000000000",
    );
    expect(
        &["simulate", S, "--set", "simulation.duration=1e7"],
        2,
        "--set simulation.duration=1e7: expected at most 1e8 output samples in a run",
    );
    expect(
        &["simulate", S, "--set", "detection.window=1e12"],
        2,
        "--set detection.window=1e12: expected at most the run's duration (4 s) and 1e6 samples, found 1000000000000",
    );
}

#[test]
fn extreme_and_non_finite_values_are_refused() {
    expect(&["locus", S, "--to", "1e300"], 2, "0 < from < to <= 1000");
    expect(
        &["modes", S, "--speed-ratio", "1e300"],
        2,
        "--speed-ratio: expected a positive number up to 1000, found 1e300",
    );
    expect(
        &["modes", S, "--speed", "1e300"],
        2,
        "--speed: expected at most 1000 V_DC",
    );
    expect(&["stability", S, "--to", "inf"], 2, "0 < from < to <= 1000");
    expect(
        &["validate", S, "--window", "inf"],
        2,
        "--window: expected a number from 0.001 to 10000, found inf",
    );
    expect(
        &["validate", S, "--tolerance", "NaN"],
        2,
        "--tolerance: expected a positive number up to 1, found NaN",
    );
    expect(
        &["simulate", S, "--set", "flight.speed_ratio=1e6"],
        2,
        "--set flight.speed_ratio=1e6: expected at most 1000, found 1000000",
    );
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("x.rrd");
    for cmd in ["simulate", "modes"] {
        expect(
            &[
                cmd,
                S,
                "--exaggerate",
                "nan",
                "--save",
                rrd.to_str().unwrap(),
            ],
            2,
            "--exaggerate: expected a number from 0 to 1e6, found NaN",
        );
    }
    assert!(listing(dir.path()).is_empty());
}

/// A failed recording leaves nothing behind and never replaces an existing file.
#[test]
fn failed_recording_leaves_no_partial_and_keeps_the_old_file() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("m.rrd");
    std::fs::write(&rrd, b"old recording").unwrap();
    expect(
        &[
            "modes",
            S,
            "--animate",
            "foo",
            "--save",
            rrd.to_str().unwrap(),
        ],
        2,
        "--animate",
    );
    assert_eq!(listing(dir.path()), vec!["m.rrd".to_string()]);
    assert!(
        std::fs::read(&rrd).unwrap() == b"old recording",
        "the old recording was replaced"
    );
    let model_rrd = dir.path().join("g.rrd");
    expect(
        &[
            "modes",
            "scenarios/lag_section.toml",
            "--animate",
            "bending",
            "--save",
            model_rrd.to_str().unwrap(),
        ],
        2,
        "--animate: expected the label of an oscillatory root (plunge, pitch), found `bending`",
    );
    assert_eq!(listing(dir.path()), vec!["m.rrd".to_string()]);
}

/// `--stdout` carries the recording only: the table goes to stderr.
#[test]
fn stdout_recording_has_no_text() {
    let (c, out, err) = run(flexfly().args([
        "simulate",
        S,
        "-q",
        "--set",
        "simulation.duration=0.2",
        "--stdout",
    ]));
    assert_eq!(c, Some(0), "{err}");
    assert!(
        !out.contains("detection:"),
        "the table went into the recording"
    );
    assert!(err.contains("detection:"), "{err}");
}

/// SIGTERM (and SIGINT) during a long run with `--csv` and `--save` onto existing files: the
/// temporaries are removed, the old files are byte-identical, exit 128 + signal.
#[test]
fn signal_mid_run_removes_temporaries_and_keeps_old_files() {
    for (sig, code) in [("-TERM", 143), ("-INT", 130)] {
        let dir = tempfile::tempdir().unwrap();
        let (csv, rrd) = (dir.path().join("out.csv"), dir.path().join("out.rrd"));
        std::fs::write(&csv, b"old csv").unwrap();
        std::fs::write(&rrd, b"old rrd").unwrap();
        let mut child = flexfly()
            .args([
                "simulate",
                "scenarios/flight_080_decaying.toml",
                "-q",
                "--set",
                "simulation.duration=3600",
                "--csv",
            ])
            .arg(&csv)
            .arg("--save")
            .arg(&rrd)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until the temporaries exist and hold data.
        let start = Instant::now();
        while listing(dir.path()).len() < 4 {
            assert!(
                start.elapsed() < Duration::from_secs(10),
                "no temporaries: {:?}",
                listing(dir.path())
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        std::thread::sleep(Duration::from_millis(300));
        assert!(
            Command::new("kill")
                .arg(sig)
                .arg(child.id().to_string())
                .status()
                .unwrap()
                .success()
        );
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "did not stop on {sig}"
            );
            std::thread::sleep(Duration::from_millis(20));
        };
        let mut err = String::new();
        child
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut err)
            .unwrap();
        assert_eq!(status.code(), Some(code), "{sig}: {err}");
        assert!(err.contains("temporary outputs removed"), "{err}");
        assert_eq!(
            listing(dir.path()),
            vec!["out.csv".to_string(), "out.rrd".to_string()],
            "{sig}"
        );
        assert!(
            std::fs::read(&csv).unwrap() == b"old csv",
            "{sig}: the old CSV was replaced"
        );
        assert!(
            std::fs::read(&rrd).unwrap() == b"old rrd",
            "{sig}: the old recording was replaced"
        );
    }
}

/// A symlink, a directory or a device as the target is refused (exit 2) and left as it is; an
/// existing 0600 file keeps its permissions when replaced.
#[test]
fn targets_that_are_not_regular_files_are_refused() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.csv");
    std::fs::write(&target, b"keep").unwrap();
    let link = dir.path().join("link.csv");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    expect(
        &["simulate", S, "-q", "--csv", link.to_str().unwrap()],
        2,
        "not a regular file (a symlink, directory or device); refusing to replace it",
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read(&target).unwrap(), b"keep");
    expect(
        &["simulate", S, "-q", "--save", "/dev/null"],
        2,
        "/dev/null: not a regular file",
    );
    let private = dir.path().join("private.csv");
    std::fs::write(&private, b"x").unwrap();
    std::fs::set_permissions(&private, std::fs::Permissions::from_mode(0o600)).unwrap();
    let (c, _, err) = run(flexfly().args([
        "simulate",
        S,
        "-q",
        "--set",
        "simulation.duration=0.1",
        "--csv",
        private.to_str().unwrap(),
    ]));
    assert_eq!(c, Some(0), "{err}");
    assert_eq!(
        std::fs::metadata(&private).unwrap().permissions().mode() & 0o777,
        0o600
    );
    assert!(
        std::fs::read_to_string(&private)
            .unwrap()
            .starts_with("t_s,")
    );
}

#[test]
fn oversized_and_directory_scenarios_are_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(17 << 20).unwrap();
    expect(
        &["stability", big.to_str().unwrap()],
        2,
        "bytes; a scenario file is at most 16 MB",
    );
    expect(
        &["stability", dir.path().to_str().unwrap()],
        2,
        "a directory, not a scenario file",
    );
}

/// `-` is stdout for CSV and JSON (no file named `-`); the text table then goes to stderr.
#[test]
fn dash_means_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let (c, out, err) = run(flexfly().current_dir(env!("CARGO_MANIFEST_DIR")).args([
        "simulate",
        S,
        "-q",
        "--set",
        "simulation.duration=0.01",
        "--csv",
        "-",
        "--channels",
        "pitch",
    ]));
    assert_eq!(c, Some(0), "{err}");
    assert!(out.starts_with("t_s,pitch_deg\n0,0.02\n"), "{out}");
    assert_eq!(out.lines().count(), 12);
    assert!(err.contains("detection:"), "{err}");
    let (c, out, err) = run(flexfly().args([
        "sweep",
        S,
        "--param",
        "aircraft.wing_position",
        "--from",
        "0.4",
        "--to",
        "0.45",
        "--steps",
        "2",
        "-q",
        "--out",
        "-",
    ]));
    assert_eq!(c, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 2);
    assert!(!Path::new("-").exists() && listing(dir.path()).is_empty());
    expect(
        &["simulate", S, "-q", "--csv", "-", "--stdout"],
        2,
        "--stdout and --csv -: only one output can go to stdout",
    );
}

/// A viewer that accepts the connection and never answers: every Rerun command gives up after
/// the bounded connect probe / flush (10 s) with exit 1 and says no viewer accepted data.
#[test]
fn silent_viewer_is_a_bounded_failure() {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || {
        let mut held = Vec::new();
        for c in listener.incoming() {
            held.push(c);
        }
    });
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    std::fs::write(&csv, b"old").unwrap();
    let cases: Vec<Vec<String>> = vec![
        vec![
            "simulate".into(),
            S.into(),
            "-q".into(),
            "--csv".into(),
            csv.display().to_string(),
            "--connect".into(),
            url.clone(),
        ],
        vec![
            "locus".into(),
            S.into(),
            "--steps".into(),
            "20".into(),
            "--connect".into(),
            url.clone(),
        ],
    ];
    for args in cases {
        let start = Instant::now();
        let (c, _, err) = run_within(flexfly().args(&args), Duration::from_secs(30));
        assert_eq!(c, Some(1), "{args:?}: {err}");
        assert!(
            err.contains(&format!("no viewer accepted data at {url}")),
            "{err}"
        );
        assert!(
            start.elapsed() < Duration::from_secs(25),
            "{args:?} took {:?}",
            start.elapsed()
        );
    }
    assert!(
        std::fs::read(&csv).unwrap() == b"old",
        "the old CSV was replaced"
    );
    assert_eq!(listing(dir.path()), vec!["run.csv".to_string()]);
}

/// A run past t = 32772 s (it used to stop there with "step size underflow") completes.
#[test]
fn long_run_completes() {
    let (c, out, err) = run_within(
        flexfly().args([
            "simulate",
            "scenarios/flight_080_decaying.toml",
            "-q",
            "--set",
            "simulation.duration=40000",
        ]),
        Duration::from_secs(120),
    );
    assert_eq!(c, Some(0), "{err}");
    assert!(out.contains("to t = 40000.000 s"), "{out}");
}

/// Determinism: the same scenario and seed give byte-identical CSV, JSON and sweep outputs with
/// 1 and 2 worker threads.
#[test]
fn outputs_are_identical_with_one_and_two_threads() {
    let mut seen: Vec<Vec<Vec<u8>>> = Vec::new();
    for threads in ["1", "2"] {
        let dir = tempfile::tempdir().unwrap();
        let csv = dir.path().join("d.csv");
        let mut outs = Vec::new();
        let o = flexfly()
            .env("RAYON_NUM_THREADS", threads)
            .args(["simulate", "scenarios/dryden.toml", "-q", "--json", "--csv"])
            .arg(&csv)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        outs.push(o.stdout);
        outs.push(std::fs::read(&csv).unwrap());
        let o = flexfly()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "sweep",
                S,
                "--param",
                "aircraft.wing_position",
                "--from",
                "0.3",
                "--to",
                "0.5",
                "--steps",
                "9",
                "--json",
                "-q",
            ])
            .output()
            .unwrap();
        assert!(o.status.success());
        outs.push(o.stdout);
        let o = flexfly()
            .env("RAYON_NUM_THREADS", threads)
            .args(["locus", S, "--steps", "3000", "--json"])
            .output()
            .unwrap();
        assert!(o.status.success());
        outs.push(o.stdout);
        seen.push(outs);
    }
    for (i, (a, b)) in seen[0].iter().zip(&seen[1]).enumerate() {
        assert!(a == b, "output {i} differs between 1 and 2 threads");
    }
}

/// Runs one corpus row (name, args, code, needles) in a fresh scratch directory: what is wrong.
fn corpus_case(corpus: &Path, row: &[String]) -> Option<String> {
    let [name, args, code, needles] = row else {
        panic!("bad row {row:?}")
    };
    let scratch = tempfile::tempdir().unwrap();
    let d = scratch.path().to_str().unwrap().to_string();
    std::fs::write(scratch.path().join("old.csv"), "t_s,pitch_rad\n0,1\n").unwrap();
    std::fs::write(scratch.path().join("old.json"), "{\"old\": true}\n").unwrap();
    let argv: Vec<String> = args
        .split(' ')
        .map(|a| a.replace("{f}", name).replace("{d}", &d))
        .collect();
    let (c, _, err) = run(flexfly().current_dir(corpus).args(&argv));
    let code: i32 = code.parse().unwrap();
    let mut why = Vec::new();
    if c != Some(code) {
        why.push(format!("exit {c:?}, expected {code}"));
    }
    if err.contains("panicked") {
        why.push("panicked".into());
    }
    for n in needles.split(" && ").filter(|n| !n.is_empty()) {
        let n = n.replace("{d}", &d);
        if !err.contains(&n) {
            why.push(format!("message lacks `{n}`"));
        }
    }
    let names_a_file = needles.split(" && ").any(|n| {
        [".toml", ".csv", ".npz", ".json"]
            .iter()
            .any(|e| n.ends_with(e))
    });
    if code == 2 && args.contains("{f}") && !names_a_file && !err.contains(name.as_str()) {
        why.push(format!("message does not name `{name}`"));
    }
    if err.len() > 2000 {
        why.push(format!("message of {} bytes", err.len()));
    }
    if listing(scratch.path()) != ["old.csv", "old.json"] {
        why.push(format!(
            "scratch directory now {:?}",
            listing(scratch.path())
        ));
    }
    if std::fs::read_to_string(scratch.path().join("old.csv")).unwrap() != "t_s,pitch_rad\n0,1\n" {
        why.push("old.csv changed".into());
    }
    if !why.is_empty() {
        return Some(format!(
            "{name} ({args}): {}\n    stderr: {}",
            why.join("; "),
            err.chars().take(300).collect::<String>().trim_end()
        ));
    }
    None
}

/// The corpus (`tests/hostile/cases.tsv`, written by `make_corpus.py`): malformed scenarios,
/// gust tables, model files, merge inputs and flag sets. Each ends within 10 s with the stated
/// exit code, no panic, a bounded message that names the file (or flag) and the key, and
/// leaves both the corpus and the scratch directory (with its `old.csv`, `old.json`) unchanged.
#[test]
fn corpus_cases_fail_cleanly() {
    let corpus = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/hostile");
    let table = std::fs::read_to_string(corpus.join("cases.tsv")).unwrap();
    let rows: Vec<Vec<String>> = table
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split('\t').map(String::from).collect())
        .collect();
    assert!(rows.len() >= 80, "the corpus has {} cases", rows.len());
    let files_before = listing(&corpus);
    let mut failures = Vec::new();
    for row in &rows {
        if let Some(failure) = corpus_case(&corpus, row) {
            failures.push(failure);
        }
    }
    assert_eq!(
        listing(&corpus),
        files_before,
        "files left in the corpus directory"
    );
    assert!(
        failures.is_empty(),
        "{} of {} corpus cases failed:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}

/// A full disk during `--save`, `--csv` and `--plot` onto existing files: a small tmpfs (when
/// this test may mount one, e.g. as root; otherwise it says SKIPPED) holds the old output and a
/// filler written until the disk refuses more, then a 32 KiB pad is freed; flexfly runs out of
/// space, exits 1 naming the output, removes its temporaries, and the old file is byte-identical.
/// The disk is filled by writing, not sized by arithmetic: a kernel that backs tmpfs with large
/// folios charges more blocks than the bytes written (a 200 kB file did not fit in 256 KiB on CI).
#[test]
fn full_disk_keeps_old_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let mnt = dir.path().join("small");
    std::fs::create_dir(&mnt).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=8m", "tmpfs"])
        .arg(&mnt)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        skip::skip(
            "full_disk_keeps_old_outputs",
            "cannot mount a tmpfs here (needs root)",
        );
        return;
    }
    struct Unmount<'a>(&'a Path);
    impl Drop for Unmount<'_> {
        fn drop(&mut self) {
            let _ = Command::new("umount").arg(self.0).status();
        }
    }
    let _guard = Unmount(&mnt);
    let old: Vec<u8> = (0..200_000u32).map(|i| (i % 251) as u8).collect();
    for (flag, name) in [("--save", "o.rrd"), ("--csv", "o.csv"), ("--plot", "o.png")] {
        let target = mnt.join(name);
        std::fs::write(&target, &old).unwrap();
        fill_leaving(&mnt, 32 << 10);
        let (c, _, err) = run(flexfly()
            .args([
                "simulate",
                "scenarios/flight_080_decaying.toml",
                "-q",
                "--set",
                "simulation.duration=60",
                flag,
            ])
            .arg(&target));
        assert_eq!(c, Some(1), "{flag}: {err}");
        assert!(!err.contains("panicked"), "{flag}: {err}");
        let full = err.to_lowercase().contains("no space") || err.contains("disk full");
        assert!(err.contains(name) && full, "{flag}: {err}");
        assert_eq!(
            listing(&mnt),
            vec!["filler".to_string(), name.to_string()],
            "{flag}: temporaries left"
        );
        assert!(
            std::fs::read(&target).unwrap() == old,
            "{flag}: the old file was changed"
        );
        std::fs::remove_file(&target).unwrap();
        std::fs::remove_file(mnt.join("filler")).unwrap();
    }
}

/// Writes `dir/filler` until the file system refuses more, then frees a pad of `pad_bytes`
/// written beforehand: whole files free all their blocks whatever the page size or folio policy.
fn fill_leaving(dir: &Path, pad_bytes: usize) {
    use std::io::Write;
    let pad = dir.join("pad");
    std::fs::write(&pad, vec![7u8; pad_bytes]).unwrap();
    let mut f = std::fs::File::create(dir.join("filler")).unwrap();
    let chunk = vec![0u8; 4096];
    let refused = loop {
        if let Err(e) = f.write_all(&chunk).and_then(|_| f.sync_data()) {
            break e;
        }
    };
    assert_eq!(
        refused.raw_os_error(),
        Some(28),
        "filling {}: {refused}",
        dir.display()
    );
    drop(f);
    std::fs::remove_file(&pad).unwrap();
}

/// With stdout on /dev/full, identify, flight-test, gust-loads, compare, modes, locus and
/// simulate ended with exit 1 but had already replaced their --plot, --save and --csv files.
/// Every output now waits as a temporary until the whole command has succeeded: the old files
/// stay as they were, and no temporary is left.
#[test]
fn regress_full_stdout_replaces_no_output() {
    if !Path::new("/dev/full").exists() {
        skip::skip("regress_full_stdout_replaces_no_output", "no /dev/full");
        return;
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let data = format!("{root}/tests/data/two_mode.csv");
    let sc = format!("{root}/{S}");
    let decaying = format!("{root}/scenarios/flight_080_decaying.toml");
    let cases: [Vec<&str>; 7] = [
        vec!["identify", &data, "--plot", "a.png", "--save", "a.rrd"],
        vec![
            "flight-test",
            &sc,
            "--speeds",
            "0.5,0.6,0.7",
            "--duration",
            "2",
            "--plot",
            "a.png",
        ],
        vec!["gust-loads", &decaying, "--steps", "3", "--plot", "a.png"],
        vec!["compare", &sc, "--plot", "a.png"],
        vec!["modes", &sc, "--plot", "a.png", "--save", "a.rrd"],
        vec![
            "locus", &sc, "--steps", "20", "--csv", "a.csv", "--plot", "a.png",
        ],
        vec!["simulate", &sc, "-q", "--csv", "a.csv", "--plot", "a.png"],
    ];
    for args in cases {
        let dir = tempfile::tempdir().unwrap();
        for f in ["a.png", "a.rrd", "a.csv"] {
            std::fs::write(dir.path().join(f), "old\n").unwrap();
        }
        fails_on_full_stdout(
            flexfly().current_dir(dir.path()).args(&args),
            &format!("{args:?}"),
        );
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["a.csv", "a.png", "a.rrd"], "{args:?}: left behind");
        for f in &names {
            let text = std::fs::read(dir.path().join(f)).unwrap();
            assert_eq!(text, b"old\n", "{args:?}: {f} was replaced");
        }
    }
}

/// A FIFO as the scenario, `--against`, a `merge` input, a gust table or a model's .npz
/// blocked (waiting for a writer). Each is now refused before it is opened: exit 2, "not a
/// regular file", naming it.
#[test]
fn regress_fifo_inputs_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let fifo = d.join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        skip::skip("regress_fifo_inputs_are_refused", "no mkfifo");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // A gust table that is the FIFO.
    let table = std::fs::read_to_string(root.join("tests/hostile/table_duplicate_t.toml"))
        .unwrap()
        .replace("file = \"table_duplicate_t.csv\"", "file = \"fifo\"");
    std::fs::write(d.join("table.toml"), table).unwrap();
    // A model whose stiffness is in a .npz that is the FIFO.
    let model = std::fs::read_to_string(root.join("scenarios/models/typical_section.toml"))
        .unwrap()
        .lines()
        .map(|l| {
            if l.starts_with("stiffness = ") {
                "stiffness = \"fifo:K\"".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(d.join("m.toml"), model).unwrap();
    let sc = std::fs::read_to_string(root.join("scenarios/typical_section.toml"))
        .unwrap()
        .replace(
            "file = \"models/typical_section.toml\"",
            "file = \"m.toml\"",
        );
    std::fs::write(d.join("npz.toml"), sc).unwrap();
    let data = root.join("tests/data/two_mode.csv");
    let data = data.to_str().unwrap();
    for args in [
        vec!["stability", "fifo"],
        vec!["identify", data, "--against", "fifo"],
        vec!["merge", "fifo"],
        vec!["stability", "table.toml"],
        vec!["stability", "npz.toml"],
    ] {
        let (c, _, err) = run(flexfly().current_dir(d).args(&args));
        assert_eq!(c, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("fifo") && err.contains("not a regular file"),
            "{args:?}: {err}"
        );
    }
}

/// `gust-loads --from 100 --to 100.0000000001` never ended: the golden-section search ran to
/// 1e-4 of the range, below the ulps of H. It now stops at a few ulps of H (and 200 steps).
#[test]
fn regress_gust_loads_degenerate_range_ends() {
    let (c, out, err) = run(flexfly().current_dir(env!("CARGO_MANIFEST_DIR")).args([
        "gust-loads",
        "scenarios/flight_080_decaying.toml",
        "--from",
        "100",
        "--to",
        "100.0000000001",
        "--steps",
        "3",
        "--json",
    ]));
    assert_eq!(c, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let worst = v["worst"].as_array().unwrap();
    assert!(!worst.is_empty());
    for w in worst {
        let h = w["gradient"].as_f64().unwrap();
        assert!((100.0..=100.0000000001).contains(&h), "{w}");
    }
}
