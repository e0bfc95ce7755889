//! `identify` against known answers: a record written by an independent numpy script (two
//! damped modes, 1% noise), flexfly's own free decay with 2% sensor noise against the
//! eigenvalues, and bad data files.

use std::path::{Path, PathBuf};
use std::process::Command;

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn flexfly() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_flexfly"));
    c.current_dir(root());
    c
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = flexfly().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// `tests/data/two_mode.csv` (tests/data/make_two_mode.py): omega 12 rad/s, zeta 0.04 and
/// omega 47 rad/s, zeta 0.12, shapes (1, 0.6, -0.3) and (0.2, -0.5, 1), 1% noise.
#[test]
fn val_identify_record_from_numpy() {
    let v = json(&[
        "identify",
        "tests/data/two_mode.csv",
        "--time",
        "time",
        "--json",
    ]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2, "{modes:?}");
    for (m, (w, z, shape)) in modes.iter().zip([
        (12.0f64, 0.04f64, [1.0f64, 0.6, -0.3]),
        (47.0, 0.12, [0.2, -0.5, 1.0]),
    ]) {
        let wd = w * (1.0f64 - z * z).sqrt();
        let (f, zeta) = (
            m["frequency"].as_f64().unwrap(),
            m["damping_ratio"].as_f64().unwrap(),
        );
        // One fixed record, 1% noise on 3000 samples: measured 3.0e-5 and 2.3e-4 in frequency,
        // 5.4e-3 and 1.7e-3 in damping ratio. The noise-driven scatter is that of the free decay
        // below (half its noise, 3.3x fewer samples: 0.5 sqrt(3.3) = 0.9x), whose seed-to-seed
        // RMS is 2.8e-4 and 1e-3; the bounds are 4x the worst measured error.
        assert!(rel(f, wd) < 1e-3, "omega_d {f} vs {wd}");
        assert!(rel(zeta, z) < 0.02, "zeta {zeta} vs {z}");
        let big = shape.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        for (c, want) in m["shape"].as_array().unwrap().iter().zip(shape) {
            let (mag, phase) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
            assert!(
                (mag - want.abs() / big).abs() < 0.02,
                "shape {mag} vs {}",
                want.abs() / big
            );
            let sign_flip = (phase.abs() - 180.0).abs() < 5.0;
            let same = phase.abs() < 5.0;
            assert!(
                if want * shape[shape.iter().position(|x| x.abs() == big).unwrap()] < 0.0 {
                    sign_flip
                } else {
                    same
                },
                "phase {phase} for {want}"
            );
        }
    }
}

/// `--set` for case 1 at 0.8 of its eigen flutter speed (from `stability`).
fn case1_at_08_vf() -> String {
    let st = json(&["stability", "scenarios/case1_x045.toml", "--json"]);
    let vf = st["flutter"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["onset"] == true)
        .unwrap()["speed_ratio"]
        .as_f64()
        .unwrap();
    format!("flight.speed_ratio={:?}", 0.8 * vf)
}

/// Case 1 at 0.8 V_F from 1 deg of pitch, 2% noise (relative RMS) on plunge, pitch and tip:
/// body-freedom flutter and bending modes within 1e-3 in frequency and 5e-3 (relative) in
/// damping ratio of the eigenvalues.
///
/// The simulation is exact to ~1e-9, so the error is the noise's: it scales as the noise level
/// over sqrt(samples) (here 10,001 at 1000 Hz; the Cramer-Rao variance of a damped sinusoid's
/// frequency and decay rate scales as alpha^3 sigma^2 / (A^2 f_s)). Over seeds 1..=24 ERA's
/// error has RMS 1.4e-4 (pitch) and 2.8e-4 (bending) in frequency, 1.0e-3 (both) in damping
/// ratio, at most 7.8e-4 and 2.9e-3; the bounds are 3.5x and 5x the RMS so any seed passes.
/// Seed 7 (fixed, so the test is deterministic): 2.5e-5 / 1.0e-4 (pitch), 1.6e-4 / 7.2e-4
/// (bending).
#[test]
fn val_identify_noisy_free_decay_against_eigenvalues() {
    let dir = tempfile::tempdir().unwrap();
    let set = case1_at_08_vf();
    let clean = dir.path().join("clean.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/flight_080_decaying.toml",
            "-q",
            "--set",
            &set,
            "--channels",
            "plunge,pitch,tip_deflection",
            "--csv",
        ])
        .arg(&clean)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let noisy = dir.path().join("noisy.csv");
    add_noise(&clean, &noisy, 0.02, 7);
    let scen = dir.path().join("s.toml");
    std::fs::write(
        &scen,
        std::fs::read_to_string(root().join("scenarios/flight_080_decaying.toml"))
            .unwrap()
            .replace(
                "speed_ratio = 0.80",
                &set.replace("flight.speed_ratio=", "speed_ratio = "),
            ),
    )
    .unwrap();
    let v = json(&[
        "identify",
        noisy.to_str().unwrap(),
        "--against",
        scen.to_str().unwrap(),
        "--json",
    ]);
    let pairs = v["against"].as_array().unwrap();
    for label in ["pitch", "bending"] {
        let p = pairs
            .iter()
            .find(|p| p["label"] == label)
            .unwrap_or_else(|| panic!("no {label} mode in {pairs:?}"));
        let (df, fz, ez) = (
            p["frequency_error"].as_f64().unwrap(),
            p["damping_ratio"].as_f64().unwrap(),
            p["eigen_damping_ratio"].as_f64().unwrap(),
        );
        eprintln!("{label}: d omega {:+.3e}, zeta {fz:.5} vs {ez:.5}", df);
        assert!(df.abs() < 1e-3, "{label}: frequency off by {df:e}");
        assert!(rel(fz, ez) < 5e-3, "{label}: zeta {fz} vs {ez}");
    }
}

/// Adds Gaussian noise of `level` times each channel's RMS (seeded) to every column but t_s.
fn add_noise(from: &Path, to: &Path, level: f64, seed: u64) {
    let text = std::fs::read_to_string(from).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let p = rows[0].len();
    let rms: Vec<f64> = (0..p)
        .map(|c| (rows.iter().map(|r| r[c] * r[c]).sum::<f64>() / rows.len() as f64).sqrt())
        .collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let n = Normal::new(0.0, 1.0).unwrap();
    let mut out = format!("{header}\n");
    for r in &rows {
        let vals: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(c, v)| {
                if c == 0 {
                    format!("{v}")
                } else {
                    format!("{:e}", v + level * rms[c] * n.sample(&mut rng))
                }
            })
            .collect();
        out.push_str(&vals.join(","));
        out.push('\n');
    }
    std::fs::write(to, out).unwrap();
}

/// The bad data files: (file name, contents, what the refusal must name).
fn bad_data_cases() -> Vec<(&'static str, String, &'static str)> {
    let good: String = (0..100)
        .map(|k| format!("{},{}\n", k as f64 * 0.01, (k as f64 * 0.3).sin()))
        .collect();
    vec![
        ("empty.csv", String::new(), "header"),
        (
            "one_column.csv",
            format!(
                "t_s\n{}",
                (0..100).map(|k| format!("{k}\n")).collect::<String>()
            ),
            "at least one channel",
        ),
        (
            "few.csv",
            "t_s,y\n0,1\n0.01,2\n".into(),
            "at least 50 samples",
        ),
        (
            "nan.csv",
            format!(
                "t_s,y\n{}",
                good.replacen(",0.29552020666133955", ",nan", 1)
            ),
            "finite",
        ),
        (
            "text.csv",
            format!(
                "t_s,y\n{}",
                good.replacen(",0.29552020666133955", ",abc", 1)
            ),
            "expected a number",
        ),
        (
            "backwards.csv",
            format!("t_s,y\n0.5,1\n{good}"),
            "does not increase",
        ),
        (
            "gap.csv",
            format!(
                "t_s,y\n{}",
                good.lines()
                    .filter(|l| !l.starts_with("0.5,"))
                    .map(|l| format!("{l}\n"))
                    .collect::<String>()
            ),
            "off the uniform grid",
        ),
        ("short_row.csv", format!("t_s,y\n{good}0.99\n"), "row"),
    ]
}

/// Bad data files: exit 2 naming the file and what is wrong, no panic.
#[test]
fn bad_data_files_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text, needle) in bad_data_cases() {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let out = flexfly().args(["identify"]).arg(&path).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(
            err.contains(name) && err.contains(needle),
            "{name}: expected `{needle}` in {err}"
        );
    }
    for (args, needle) in [
        (vec!["--columns", "nosuch"], "--columns: no column `nosuch`"),
        (vec!["--time", "when"], "--time: no column `when`"),
        (vec!["--method", "fft"], "--method"),
        (vec!["--max-order", "2"], "--max-order"),
    ] {
        let out = flexfly()
            .args(["identify", "tests/data/two_mode.csv"])
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    let out = flexfly()
        .args(["identify"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    (
        header,
        lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect(),
    )
}

/// `[measurement] noise`: the CSV differs from the clean one by noise of the stated RMS on every
/// output (the gust input stays clean), repeatable with the seed; the run's report (peaks,
/// detection) is the clean run's; and `identify` on the noisy CSV finds the eigenvalues.
#[test]
fn measurement_noise_is_on_the_outputs_only() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, set: &[&str]| {
        let path = dir.path().join(name);
        let mut c = flexfly();
        c.args([
            "simulate",
            "scenarios/gust_1cos.toml",
            "-q",
            "--json",
            "--csv",
        ])
        .arg(&path);
        for s in set {
            c.args(["--set", s]);
        }
        let out = c.output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        report["settings"] = serde_json::Value::Null;
        (read_csv(&path), report)
    };
    let ((header, clean), r0) = run("clean.csv", &[]);
    let ((_, noisy), r1) = run(
        "noisy.csv",
        &["measurement.noise=0.02", "measurement.seed=5"],
    );
    let ((_, again), _) = run(
        "again.csv",
        &["measurement.noise=0.02", "measurement.seed=5"],
    );
    let ((_, other), _) = run(
        "other.csv",
        &["measurement.noise=0.02", "measurement.seed=6"],
    );
    assert_eq!(noisy, again, "the same seed gives the same noise");
    assert_ne!(noisy, other);
    assert_eq!(
        r0, r1,
        "the report (dynamics, peaks, detection) does not see the noise"
    );
    for (c, name) in header.iter().enumerate().skip(1) {
        let rms = (clean.iter().map(|r| r[c] * r[c]).sum::<f64>() / clean.len() as f64).sqrt();
        let diff = (clean
            .iter()
            .zip(&noisy)
            .map(|(a, b)| (a[c] - b[c]).powi(2))
            .sum::<f64>()
            / clean.len() as f64)
            .sqrt();
        if name.starts_with("gust") {
            assert_eq!(diff, 0.0, "{name}: the input stays clean");
        } else if rms > 0.0 {
            assert!(
                (diff / rms - 0.02).abs() < 0.002,
                "{name}: noise RMS {} of the signal's",
                diff / rms
            );
        }
    }
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/case1_x045.toml",
            "-q",
            "--set",
            "measurement.noise=2",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("measurement.noise"));
}

/// A 100 MB record (1.7 million rows) is read and identified in bounded time: the window, not
/// the record, sets the work.
#[test]
fn large_record_is_bounded() {
    use std::io::Write as _;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.csv");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    writeln!(f, "t_s,a,b,c").unwrap();
    let mut k = 0u64;
    while f.get_ref().metadata().unwrap().len() < 100_000_000 {
        for _ in 0..10_000 {
            let t = k as f64 * 1e-3;
            let e = (-0.5 * t).exp();
            writeln!(
                f,
                "{t:.3},{:.12e},{:.12e},{:.12e}",
                e * (12.0 * t).cos(),
                e * (12.0 * t).sin(),
                e * (40.0 * t + 1.0).cos()
            )
            .unwrap();
            k += 1;
        }
        f.flush().unwrap();
    }
    drop(f);
    let start = std::time::Instant::now();
    let v = json(&["identify", path.to_str().unwrap(), "--json"]);
    let secs = start.elapsed().as_secs_f64();
    assert!(secs < 20.0, "{secs} s");
    let f: Vec<f64> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency"].as_f64().unwrap())
        .collect();
    // e^(-t/2) cos(w t): poles -1/2 +- i w.
    for w in [12.0f64, 40.0] {
        assert!(
            f.iter().any(|x| (x - w).abs() < 1e-4 * w),
            "{w} not in {f:?}"
        );
    }
}

/// `--segments 4` on the numpy record: the 12 rad/s mode is found in every segment, and the
/// whole record's error against the known values is within three standard errors (segment
/// standard deviation / sqrt(found)) — the spread measures the estimate's scatter. The
/// 47 rad/s mode (zeta 0.12) has decayed before the second segment: found in fewer.
#[test]
fn val_identify_segment_spread_covers_the_error() {
    let v = json(&[
        "identify",
        "tests/data/two_mode.csv",
        "--time",
        "time",
        "--segments",
        "4",
        "--json",
    ]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2, "{modes:?}");
    let m = &modes[0];
    let seg = &m["segments"];
    assert_eq!(seg["segments"], 4);
    assert_eq!(seg["found"], 4, "{seg}");
    let (w, z) = (12.0f64, 0.04f64);
    let wd = w * (1.0 - z * z).sqrt();
    let (f, zeta) = (
        m["frequency"].as_f64().unwrap(),
        m["damping_ratio"].as_f64().unwrap(),
    );
    let (sf, sz) = (
        seg["frequency_std"].as_f64().unwrap(),
        seg["damping_std"].as_f64().unwrap(),
    );
    assert!(sf > 0.0 && sz > 0.0, "{seg}");
    assert!(
        (f - wd).abs() < 3.0 * sf / 2.0,
        "omega {f} vs {wd}, segment std {sf}"
    );
    assert!(
        (zeta - z).abs() < 3.0 * sz / 2.0,
        "zeta {zeta} vs {z}, segment std {sz}"
    );
    assert!(modes[1]["segments"]["found"].as_u64().unwrap() < 4);
    let out = flexfly()
        .args(["identify", "tests/data/two_mode.csv", "--segments", "1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// The body-freedom mode's shape: tip over pitch (magnitude ratio, phase difference in deg).
fn tip_over_pitch(m: &serde_json::Value) -> (f64, f64) {
    (
        m["shape"][1][0].as_f64().unwrap() / m["shape"][0][0].as_f64().unwrap(),
        m["shape"][1][1].as_f64().unwrap() - m["shape"][0][1].as_f64().unwrap(),
    )
}

/// The shape of reference: ERA on a noise-free free decay of `set`, its lowest mode.
fn free_decay_era_shape(dir: &Path, set: &str, channels: &str) -> (f64, f64) {
    // The shape of reference: ERA on a noise-free free decay (exact to 1e-5 in the test above).
    let free = dir.join("free.csv");
    let out = flexfly()
        .args([
            "simulate",
            "scenarios/flight_080_decaying.toml",
            "-q",
            "--set",
            set,
            "--channels",
            "pitch,tip_deflection",
            "--csv",
        ])
        .arg(&free)
        .output()
        .unwrap();
    assert!(out.status.success());
    let era = json(&[
        "identify",
        free.to_str().unwrap(),
        "--columns",
        channels,
        "--json",
    ]);
    let era_bff = era["modes"]
        .as_array()
        .unwrap()
        .iter()
        .min_by(|a, b| {
            a["frequency"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["frequency"].as_f64().unwrap())
        })
        .unwrap()
        .clone();
    tip_over_pitch(&era_bff)
}

/// Per seed: frequency error, signed damping error, relative floors (frequency, damping), shape.
type SeedResult = (f64, f64, f64, f64, (f64, f64));

/// One seed's 120 s turbulence record, 2% noise, identified by NExT-ERA against the eigenvalues.
fn turbulence_seed(dir: &Path, set: &str, channels: &str, seed: u64) -> SeedResult {
    let csv = dir.join(format!("turb{seed}.csv"));
    let (gs, ms) = (
        format!("gust.0.seed={seed}"),
        format!("measurement.seed={seed}"),
    );
    let args = [
        "simulate",
        "scenarios/dryden.toml",
        "-q",
        "--set",
        set,
        "--set",
        "simulation.duration=120",
        "--set",
        &gs,
        "--set",
        "measurement.noise=0.02",
        "--set",
        &ms,
        "--channels",
        "pitch,tip_deflection",
        "--csv",
    ];
    let out = flexfly().args(args).arg(&csv).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v = json(&[
        "identify",
        csv.to_str().unwrap(),
        "--columns",
        channels,
        "--method",
        "next-era",
        "--against",
        "scenarios/dryden.toml",
        "--set",
        set,
        "--json",
    ]);
    let p = v["against"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["label"] == "pitch" && p["frequency_error"].as_f64().unwrap().abs() < 0.1)
        .unwrap_or_else(|| panic!("seed {seed}: no body-freedom mode in {}", v["against"]))
        .clone();
    let m = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| {
            (m["frequency"].as_f64().unwrap() - p["frequency"].as_f64().unwrap()).abs() < 1e-12
        })
        .unwrap()
        .clone();
    let (fz, ez) = (
        p["damping_ratio"].as_f64().unwrap(),
        p["eigen_damping_ratio"].as_f64().unwrap(),
    );
    let floor = (
        m["floor"][0].as_f64().unwrap() / m["frequency"].as_f64().unwrap(),
        m["floor"][1].as_f64().unwrap() / fz,
    );
    (
        p["frequency_error"].as_f64().unwrap(),
        rel(fz, ez) * (fz - ez).signum(),
        floor.0,
        floor.1,
        tip_over_pitch(&m),
    )
}

/// NExT-ERA on turbulence only: case 1 at 0.8 V_F, 120 s of Dryden turbulence (12 seeds), 2%
/// sensor noise on pitch and tip deflection, default settings. A single 120 s record holds the
/// body-freedom frequency only to about +-1.1% (the Cramer-Rao floor sqrt(zeta / (omega T)),
/// which the identification reports; even the optimal estimator is within 1% on ~60% of such
/// records), so the check is statistical: the mode is found in every record, without bias
/// (mean frequency error < 2%, three standard errors of a 12-record mean; mean damping error
/// < 10%), its scatter under 3x the floor, the median damping error under 15%, and its shape
/// (tip over pitch) that of ERA on a free decay within 10% and 10 deg.
#[test]
fn val_next_era_turbulence_against_eigenvalues_and_cramer_rao_floor() {
    let dir = tempfile::tempdir().unwrap();
    let set = case1_at_08_vf();
    let channels = "pitch_deg,tip_deflection_ft";
    let (ref_ratio, ref_phase) = free_decay_era_shape(dir.path(), &set, channels);

    let seeds: Vec<u64> = (1..=12).collect();
    let results: Vec<SeedResult> = std::thread::scope(|s| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                let (dir, set) = (dir.path().to_path_buf(), set.clone());
                s.spawn(move || turbulence_seed(&dir, &set, channels, seed))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let n = results.len() as f64;
    let mean = |f: &dyn Fn(&SeedResult) -> f64| results.iter().map(f).sum::<f64>() / n;
    let (bias_w, bias_z) = (mean(&|r| r.0), mean(&|r| r.1));
    let (rms_w, rms_z) = (mean(&|r| r.0 * r.0).sqrt(), mean(&|r| r.1 * r.1).sqrt());
    let (floor_w, floor_z) = (mean(&|r| r.2), mean(&|r| r.3));
    let mut abs_z: Vec<f64> = results.iter().map(|r| r.1.abs()).collect();
    abs_z.sort_by(f64::total_cmp);
    let median_z = 0.5 * (abs_z[5] + abs_z[6]);
    let mut ratios: Vec<f64> = results.iter().map(|r| r.4.0).collect();
    ratios.sort_by(f64::total_cmp);
    let mut phases: Vec<f64> = results
        .iter()
        .map(|r| (r.4.1 - ref_phase + 540.0).rem_euclid(360.0) - 180.0)
        .collect();
    phases.sort_by(f64::total_cmp);
    eprintln!(
        "NExT-ERA, 12 x 120 s: frequency bias {bias_w:+.4}, rms {rms_w:.4} (floor {floor_w:.4}); damping bias {bias_z:+.3}, rms {rms_z:.3} (floor {floor_z:.3}), median |error| {median_z:.3}; shape ratio median {:.3} vs {ref_ratio:.3}, phase median {:+.1} deg off",
        0.5 * (ratios[5] + ratios[6]),
        0.5 * (phases[5] + phases[6])
    );
    assert!(
        bias_w.abs() < 0.02 && bias_z.abs() < 0.10,
        "biased: {bias_w} {bias_z}"
    );
    assert!(
        rms_w < 3.0 * floor_w && rms_z < 3.0 * floor_z,
        "scatter {rms_w} {rms_z} against floors {floor_w} {floor_z}"
    );
    assert!(median_z < 0.15, "median damping error {median_z}");
    assert!(
        rel(0.5 * (ratios[5] + ratios[6]), ref_ratio) < 0.10
            && (0.5 * (phases[5] + phases[6])).abs() < 10.0,
        "shape {ratios:?} {phases:?} vs {ref_ratio} {ref_phase}"
    );
}
