//! The README's command table against the binary: every command it lists exists, every flag a
//! row names is one that command takes (its `--help`), and each row's synopsis, its optional
//! parts left out and its placeholders filled from bundled scenarios, runs with exit 0.

use std::path::Path;
use std::process::Command;

#[path = "support/commands.rs"]
mod commands;

fn flexfly() -> Command {
    Command::new(env!("CARGO_BIN_EXE_flexfly"))
}

/// The table rows: (synopsis, the whole row), for every row that starts with `flexfly`.
fn rows() -> Vec<(String, String)> {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    readme
        .lines()
        .filter(|l| l.starts_with("| `flexfly "))
        .map(|l| {
            let synopsis = l[3..].split('`').next().unwrap().replace("\\|", "|");
            (synopsis, l.to_string())
        })
        .collect()
}

/// The `--flags` a text names.
fn flags(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while let Some(k) = text[i..].find("--") {
        let start = i + k;
        let mut end = start + 2;
        while end < b.len()
            && (b[end].is_ascii_lowercase() || b[end].is_ascii_digit() || b[end] == b'-')
        {
            end += 1;
        }
        let f = &text[start..end];
        if f.len() > 3 && b[start + 2].is_ascii_lowercase() && !out.iter().any(|o| o == f) {
            out.push(f.to_string());
        }
        i = end;
    }
    out
}

/// The row's code spans that are about its own command: a span that starts with another
/// command (`sweep --shard` in `merge`'s row) names that command's flags.
fn own_spans(row: &str, cmd: &str) -> Vec<String> {
    let commands = commands::commands();
    row.split('`')
        .skip(1)
        .step_by(2)
        .filter(|span| {
            let first = span
                .split_whitespace()
                .find(|w| *w != "flexfly")
                .unwrap_or("");
            !(commands.iter().any(|c| c == first) && first != cmd)
        })
        .map(String::from)
        .collect()
}

/// The synopsis without its optional `[...]` parts (nested ones included).
fn required(synopsis: &str) -> Vec<String> {
    let mut depth = 0;
    let mut s = String::new();
    for c in synopsis.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            _ if depth == 0 => s.push(c),
            _ => {}
        }
    }
    s.split_whitespace().map(String::from).collect()
}

#[test]
fn regress_readme_table_lists_every_command_with_real_flags() {
    let rows = rows();
    assert!(
        rows.len() >= 15,
        "the command table has {} rows",
        rows.len()
    );
    let help = String::from_utf8(flexfly().arg("--help").output().unwrap().stdout).unwrap();
    for (synopsis, row) in &rows {
        let cmd = synopsis.split_whitespace().nth(1).unwrap();
        assert!(
            help.contains(&format!("  {cmd} ")),
            "`{cmd}` is not a command"
        );
        let out = flexfly().args([cmd, "--help"]).output().unwrap();
        assert!(out.status.success(), "{cmd} --help");
        let text = String::from_utf8(out.stdout).unwrap();
        for f in own_spans(row, cmd).iter().flat_map(|t| flags(t)) {
            assert!(
                text.contains(&format!("{f} "))
                    || text.contains(&format!("{f}\n"))
                    || text.contains(&format!("{f}="))
                    || text.contains(&format!("{f},")),
                "README: `{cmd}` row names {f}, which `flexfly {cmd} --help` does not list"
            );
        }
    }
}

/// Each synopsis's required form runs: SCENARIO is the paper aircraft at 0.8 V_DC (the canard loop for
/// `margins`), data and shard files are made first by the commands the README says make them.
#[test]
fn regress_readme_table_commands_run_as_written() {
    let dir = tempfile::tempdir().unwrap();
    let d = |name: &str| dir.path().join(name).display().to_string();
    let paper = "scenarios/flight_080_decaying.toml";
    let shards = [d("s1.json"), d("s2.json")];
    for (k, s) in shards.iter().enumerate() {
        let shard = format!("{}/2", k + 1);
        let st = flexfly()
            .args([
                "sweep",
                paper,
                "--param",
                "aircraft.wing_position",
                "--from",
                "0.3",
                "--to",
                "0.4",
                "--steps",
                "3",
                "--shard",
                &shard,
                "--out",
                s,
            ])
            .output()
            .unwrap();
        assert!(
            st.status.success(),
            "{}",
            String::from_utf8_lossy(&st.stderr)
        );
    }
    let data = d("data.csv");
    let st = flexfly()
        .args(["simulate", paper, "-q", "--csv", &data])
        .output()
        .unwrap();
    assert!(st.status.success());
    let mut ran = 0;
    for (synopsis, _) in rows() {
        ran += 1;
        let words = required(&synopsis);
        let cmd = words[1].clone();
        let mut args: Vec<String> = Vec::new();
        for w in &words[1..] {
            let filled = match w.as_str() {
                "SCENARIO" if cmd == "margins" => "scenarios/control/case1_canard.toml".into(),
                "SCENARIO" if cmd == "design" => "scenarios/control/case1_ideal_canard.toml".into(),
                "NAME=W" => "plunge=1".into(),
                "SCENARIO" => paper.into(),
                "KEY" => "aircraft.wing_position".into(),
                "A" => "0.3".into(),
                "B" => "0.4".into(),
                "R1,R2,R3,.." => "0.4,0.55,0.7".into(),
                "DATA.csv" => data.clone(),
                "FILE.toml" => d("model.toml"),
                "SHELL" => "bash".into(),
                "FILE..." => {
                    args.extend(shards.iter().cloned());
                    continue;
                }
                w if w.chars().any(|c| c.is_ascii_uppercase()) => {
                    panic!("README: `{synopsis}`: no value for the placeholder {w}")
                }
                w => w.into(),
            };
            args.push(filled);
        }
        let out = flexfly().args(&args).output().unwrap();
        assert!(
            out.status.success(),
            "README: `{synopsis}` as `flexfly {}` exits {:?}: {}",
            args.join(" "),
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(ran >= 16, "{ran} README commands ran");
}
