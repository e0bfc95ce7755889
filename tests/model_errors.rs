//! Model files and scenarios naming them: bad input is an error that names the file and the
//! key (exit 2 through the CLI), never a panic.

use std::path::Path;
use std::process::Command;

use flexfly::model::matrices::MatrixModel;

const GOOD: &str = include_str!("../scenarios/models/typical_section.toml");

fn err(text: &str) -> String {
    MatrixModel::from_str(text, Path::new("m.toml"))
        .unwrap_err()
        .to_string()
}

#[test]
fn bundled_models_load() {
    for f in [
        "scenarios/models/typical_section.toml",
        "scenarios/models/lag_section.toml",
    ] {
        let m = MatrixModel::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(f)).unwrap();
        assert_eq!(m.dofs, ["plunge", "pitch"]);
    }
}

#[test]
fn wrong_shape_names_key_and_shapes() {
    let bad = GOOD
        .lines()
        .map(|l| {
            if l.starts_with("stiffness = ") {
                "stiffness = [[1.0]]".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(
        err(&bad),
        "m.toml: `structure.stiffness`: expected a 2 x 2 matrix (one row and column per DOF), found 1 x 1"
    );
    let e = err(&GOOD.replace("G0 = [", "G0 = [1.0, "));
    assert_eq!(
        e,
        "m.toml: `gust.G0`: expected a vector of 2 numbers (one per DOF), found 3"
    );
}

#[test]
fn mass_not_positive_definite_or_not_symmetric() {
    let bad = GOOD
        .lines()
        .map(|l| {
            if l.starts_with("mass = ") {
                "mass = [[1.0, 2.0], [2.0, 1.0]]".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let e = err(&bad);
    assert!(
        e.starts_with(
            "m.toml: `structure.mass`: expected a positive-definite matrix, found eigenvalues"
        ),
        "{e}"
    );
    let bad = GOOD
        .lines()
        .map(|l| {
            if l.starts_with("mass = ") {
                "mass = [[1.0, 0.5], [0.2, 1.0]]".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        err(&bad).starts_with("m.toml: `structure.mass`: expected a symmetric matrix"),
        "{}",
        err(&bad)
    );
}

#[test]
fn poles_lags_and_names() {
    let lag = include_str!("../scenarios/models/lag_section.toml");
    assert_eq!(
        err(&lag.replace("lag_poles = [0.0455, 0.3]", "lag_poles = [0.0455, -0.3]")),
        "m.toml: `aero.lag_poles[1]`: expected a lag pole gamma > 0 (reduced, p = s b_r / V), found -0.3"
    );
    assert_eq!(
        err(&lag.replace("lag_poles = [0.0455, 0.3]", "lag_poles = [0.0455]")),
        "m.toml: `aero.lag`: expected one n x n matrix per lag pole (1), found 2 matrices"
    );
    assert!(
        err(&GOOD.replace(
            "dofs = [\"plunge\", \"pitch\"]",
            "dofs = [\"plunge\", \"plunge\"]"
        ))
        .starts_with("m.toml: `dofs[1]`: expected distinct names")
    );
    assert!(
        err(&GOOD.replace("reference_length = 0.5", "reference_length = 0.0"))
            .starts_with("m.toml: `reference_length`")
    );
    assert!(
        err(&GOOD.replace("[aero]", "[aero]\nA3 = 1")).starts_with("m.toml: unknown key `aero.A3`"),
        "{}",
        err(&GOOD.replace("[aero]", "[aero]\nA3 = 1"))
    );
    assert!(
        err(&GOOD.replace("name = \"plunge_mm\"", "name = \"pitch\""))
            .starts_with("m.toml: `output[0].name`")
    );
}

/// An output's aerodynamic load rows (force summation): lag rows one per aero lag pole, n each,
/// finite; an output of aero rows alone is allowed.
#[test]
fn output_aero_rows_are_checked() {
    let lag = include_str!("../scenarios/models/lag_section.toml");
    let with = |rows: &str| {
        lag.replace(
            "name = \"trailing_edge\"",
            &format!("name = \"trailing_edge\"\n{rows}"),
        )
    };
    assert!(
        MatrixModel::from_str(
            &with("A0 = [0.0, 1.0]\nlag = [[1.0, 0.0], [0.0, 2.0]]\nG0 = 0.5"),
            Path::new("m.toml")
        )
        .is_ok()
    );
    let only = lag.replace("displacement = [1.0, 0.6]", "A1 = [1.0, 0.6]");
    let m = MatrixModel::from_str(&only, Path::new("m.toml")).unwrap();
    assert_eq!(
        m.outputs[2].aero.as_ref().unwrap().a1.as_slice(),
        [1.0, 0.6]
    );
    assert_eq!(
        err(&with("lag = [[1.0, 0.0]]")),
        "m.toml: `output[2].lag`: expected one n-vector per aero lag pole (2), found 1 vectors"
    );
    assert_eq!(
        err(&with("lag = [[1.0, 0.0], [1.0]]")),
        "m.toml: `output[2].lag[1]`: expected a vector of 2 numbers (one per DOF), found 1"
    );
    assert_eq!(
        err(&with("A2 = [1.0, 0.0, 3.0]")),
        "m.toml: `output[2].A2`: expected a vector of 2 numbers (one per DOF), found 3"
    );
    assert_eq!(
        err(&with("gust_lag = [1.0]")),
        "m.toml: `output[2].gust_lag`: expected one number per gust lag pole (0), found 1 numbers"
    );
    assert!(
        err(&with("G0 = nan")).starts_with("m.toml: `output[2].G0`: expected finite numbers"),
        "{}",
        err(&with("G0 = nan"))
    );
    assert!(
        err(&with("A3 = [1.0, 0.0]")).starts_with("m.toml: unknown key `output"),
        "{}",
        err(&with("A3 = [1.0, 0.0]"))
    );
}

#[test]
fn non_finite_and_ragged_entries() {
    let bad = GOOD
        .lines()
        .map(|l| {
            if l.starts_with("G0 = ") {
                "G0 = [nan, 1.0]".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_eq!(
        err(&bad),
        "m.toml: `gust.G0`: expected finite entries, found NaN at flat index 0"
    );
    let e = err(&GOOD.replace("A0 = [[0.0, ", "A0 = [[inf, "));
    assert!(
        e.starts_with("m.toml: `aero.A0`: expected finite entries, found inf"),
        "{e}"
    );
    let e = err(&GOOD.replace("A0 = [[0.0, ", "A0 = [[0.0, 1.0, "));
    assert!(
        e.starts_with("m.toml: `aero.A0`: expected nested arrays of numbers with a regular shape"),
        "{e}"
    );
}

#[test]
fn npz_missing_file_or_key() {
    let e = err(&GOOD
        .replace("stiffness = [[", "stiffness = \"nope.npz:K\"\nx = [[")
        .replace("\nx = ", "\n# "));
    assert!(
        e.starts_with("m.toml: `structure.stiffness`: expected \"FILE.npz:KEY\""),
        "{e}"
    );
    // A real archive without the key.
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("paper.toml");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/case1_x045.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_flexfly"))
        .args([
            "export-model",
            src.to_str().unwrap(),
            "--out",
            model.to_str().unwrap(),
            "--npz",
            dir.path().join("p.npz").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = std::fs::read_to_string(&model)
        .unwrap()
        .replace("p.npz:A1", "p.npz:A9");
    let e = MatrixModel::from_str(&text, &model)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`aero.A1`: expected an array called `A9`"),
        "{e}"
    );
}

#[test]
fn scenario_with_model_checks_density_initial_units_and_limits() {
    let dir = tempfile::tempdir().unwrap();
    // A negative aerodynamic mass that makes M - rho b^2 / 2 A2 indefinite at sea level.
    let m = GOOD.replace("[aero]\n", "[aero]\nA2 = [[200.0, 0.0], [0.0, 0.0]]\n");
    std::fs::write(dir.path().join("m.toml"), m).unwrap();
    let sc = |body: &str| {
        let p = dir.path().join("s.toml");
        let (top, rest) = body.split_once("[flight]").unwrap();
        std::fs::write(
            &p,
            format!("{top}[model]\nfile = \"m.toml\"\n[flight]{rest}"),
        )
        .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_flexfly"))
            .args(["modes", p.to_str().unwrap()])
            .output()
            .unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (code, e) = sc("[flight]\nspeed = 10.0\ndensity = 1.225\n");
    assert_eq!(code, Some(2));
    assert!(
        e.contains("`flight.density`: expected a density at which the mass matrix"),
        "{e}"
    );
    let (code, e) = sc("[flight]\nspeed = 10.0\ndensity = 0.001\n[initial]\nyaw = 1.0\n");
    assert_eq!(code, Some(2));
    assert!(e.contains("unknown key `initial.yaw`; expected a DOF of the model or its rate: plunge, plunge_rate, pitch, pitch_rate"), "{e}");
    let (code, e) = sc("units = \"us\"\n[flight]\nspeed = 10.0\ndensity = 0.001\n");
    assert_eq!(code, Some(2));
    assert!(
        e.contains("`units`: expected the model file's units (\"si\"), found \"us\""),
        "{e}"
    );
    let (code, e) = sc("[flight]\nspeed = 10.0\ndensity = 0.001\n[simulation.limit]\nwing = 1.0\n");
    assert_eq!(code, Some(2));
    assert!(e.contains("unknown key `simulation.limit.wing`"), "{e}");
    let (code, _) =
        sc("[flight]\nspeed = 10.0\ndensity = 0.001\n[simulation.limit]\npitch_deg = 5.0\n");
    assert_eq!(code, Some(0));
}

/// An unstable model stops at its named amplitude limit, with samples up to it kept.
#[test]
fn amplitude_limit_by_output_name() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let sc = root.join("scenarios/typical_section.toml");
    let csv = dir.path().join("o.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_flexfly"))
        .args([
            "simulate",
            sc.to_str().unwrap(),
            "-q",
            "--json",
            "--csv",
            csv.to_str().unwrap(),
            "--set",
            "flight.speed=40",
            "--set",
            "simulation.limit.pitch_deg=10",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["stop"]["reason"], "amplitude_limit");
    assert_eq!(j["stop"]["channel"], "pitch_deg");
    assert_eq!(j["detection"]["verdict"], "flutter");
    let last = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .last()
        .unwrap()
        .to_string();
    let pitch: f64 = last.split(',').nth(6).unwrap().parse().unwrap();
    assert!(pitch.abs() <= 10.0 && pitch.abs() > 5.0, "{last}");
}

/// CRC-32 (IEEE, as zip uses), bit by bit: small and independent of the code under test.
fn crc32(data: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                (c >> 1) ^ 0xEDB8_8320
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// A .npy (version 1.0) with `header` (the dict text) and `data` after it.
fn npy(header: &str, data: &[u8]) -> Vec<u8> {
    let mut h = header.to_string();
    while !(10 + h.len() + 1).is_multiple_of(64) {
        h.push(' ');
    }
    h.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(h.len() as u16).to_le_bytes());
    out.extend_from_slice(h.as_bytes());
    out.extend_from_slice(data);
    out
}

/// A zip of one stored (uncompressed) entry `name`, its CRC-32 in both headers `crc` (None:
/// the right one).
fn stored_zip(name: &str, body: &[u8], crc: Option<u32>) -> Vec<u8> {
    let crc = crc.unwrap_or_else(|| crc32(body));
    let (n, len) = (name.len() as u16, body.len() as u32);
    let mut z = Vec::new();
    let common = |z: &mut Vec<u8>| {
        z.extend_from_slice(&[20, 0, 0, 0, 0, 0, 0, 0, 0, 0]); // version, flags, stored, time, date
        z.extend_from_slice(&crc.to_le_bytes());
        z.extend_from_slice(&len.to_le_bytes());
        z.extend_from_slice(&len.to_le_bytes());
        z.extend_from_slice(&n.to_le_bytes());
        z.extend_from_slice(&0u16.to_le_bytes()); // extra field length
    };
    z.extend_from_slice(b"PK\x03\x04");
    common(&mut z);
    z.extend_from_slice(name.as_bytes());
    z.extend_from_slice(body);
    let cd = z.len() as u32;
    z.extend_from_slice(b"PK\x01\x02\x14\x00");
    common(&mut z);
    z.extend_from_slice(&[0; 6]); // comment length, disk, internal attributes
    z.extend_from_slice(&[0; 4]); // external attributes
    z.extend_from_slice(&0u32.to_le_bytes()); // offset of the local header
    z.extend_from_slice(name.as_bytes());
    let cd_len = z.len() as u32 - cd;
    z.extend_from_slice(b"PK\x05\x06\x00\x00\x00\x00\x01\x00\x01\x00");
    z.extend_from_slice(&cd_len.to_le_bytes());
    z.extend_from_slice(&cd.to_le_bytes());
    z.extend_from_slice(&0u16.to_le_bytes());
    z
}

/// The typical section with its stiffness in `k.npz` (entry `K`, written as `zip`), loaded.
fn load_with_npz(zip: &[u8]) -> String {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("k.npz"), zip).unwrap();
    let text = GOOD
        .lines()
        .map(|l| {
            if l.starts_with("stiffness = ") {
                "stiffness = \"k.npz:K\"".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let model = dir.path().join("m.toml");
    MatrixModel::from_str(&text, &model)
        .map(|_| "loaded".to_string())
        .unwrap_or_else(|e| e.to_string())
}

/// The typical section's stiffness as float64 bytes.
fn stiffness_bytes() -> Vec<u8> {
    [7696.902001294994f64, 0.0, 0.0, 2886.3382504856227]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect()
}

const F8_2X2: &str = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }";

/// A .npz entry declaring 20000 x 20000 (a 3 MB deflated bomb inflates to 3.2 GB) was read
/// whole before the shape check. The shape is now checked from the .npy header, before any
/// data: at most MAX_NPZ_ELEMENTS entries.
#[test]
fn regress_npz_declared_shape_checked_before_reading() {
    // The good archive loads (the writer above is sound).
    assert_eq!(
        load_with_npz(&stored_zip("K.npy", &npy(F8_2X2, &stiffness_bytes()), None)),
        "loaded"
    );
    let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (20000, 20000), }";
    let e = load_with_npz(&stored_zip("K.npy", &npy(header, &stiffness_bytes()), None));
    assert!(
        e.contains("`structure.stiffness`")
            && e.contains("k.npz:K")
            && e.contains("shape 20000 x 20000 declares more than"),
        "{e}"
    );
}

/// A .npz entry whose dtype nests 12 deep hung the header parser (10 deep: 2.2 s). A header
/// nested more than 4 deep is now refused before it is parsed.
#[test]
fn regress_npz_deeply_nested_dtype_refused() {
    let descr = format!("{}'<f8'{}", "[".repeat(8), "]".repeat(8));
    let header = format!("{{'descr': {descr}, 'fortran_order': False, 'shape': (2, 2), }}");
    let e = load_with_npz(&stored_zip(
        "K.npy",
        &npy(&header, &stiffness_bytes()),
        None,
    ));
    assert!(
        e.contains("`structure.stiffness`") && e.contains("nested more than 4 deep"),
        "{e}"
    );
}

/// A .npz entry with a wrong CRC-32 loaded (exit 0 with 43.6 rad/s instead of 49.8; numpy
/// refuses the file): the data were read to their declared length, never to the entry's end
/// where the check is. The entry is now read to its end: refused.
#[test]
fn regress_npz_bad_crc_refused() {
    let body = npy(F8_2X2, &stiffness_bytes());
    let e = load_with_npz(&stored_zip("K.npy", &body, Some(crc32(&body) ^ 1)));
    assert!(
        e.contains("`structure.stiffness`") && e.contains("checksum"),
        "{e}"
    );
}
