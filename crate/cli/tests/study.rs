//! `olley study` end to end: init, run, resume, and the shipped example studies.

use std::path::PathBuf;
use std::process::Command;

fn olley() -> Command {
    Command::new(env!("CARGO_BIN_EXE_olley"))
}

fn repo_file(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").join(rel)
}

fn init(args: &[&str]) -> String {
    let out = olley().arg("study").arg("init").args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn shipped_examples_are_what_init_prints() {
    // The examples are generated; this keeps them from drifting from the code's defaults.
    let default = std::fs::read_to_string(repo_file("static/examples/default-study.json")).unwrap();
    assert_eq!(init(&[]), default, "regenerate with `olley study init > static/examples/default-study.json`");
    let quick = std::fs::read_to_string(repo_file("static/examples/quick-study.json")).unwrap();
    assert_eq!(init(&["--quick"]), quick, "regenerate with `olley study init --quick > static/examples/quick-study.json`");
}
