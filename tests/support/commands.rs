//! Every flexfly command, as the binary's own `--help` lists them (not `help`): one list for the
//! tests, which cannot fall behind a new command.

use std::process::Command;

pub fn commands() -> Vec<String> {
    let out = Command::new(env!("CARGO_BIN_EXE_flexfly"))
        .arg("--help")
        .output()
        .expect("flexfly --help");
    let help = String::from_utf8(out.stdout).unwrap();
    let list: Vec<String> = help
        .lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(String::from)
        .collect();
    assert!(list.len() >= 16, "commands in --help: {list:?}");
    list
}
