//! Running the `driveline` binary from the CLI tests (`#[path]`-included by each).
#![allow(dead_code)] // each test file uses a subset

use std::path::PathBuf;
use std::process::{Command, Output};

/// The binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_driveline"))
}

/// Run with `args`, capturing stdout and stderr.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// Lossy UTF-8 text of captured output.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Run with `args`, which must succeed, and parse stdout as one JSON document.
pub fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// A fresh, empty temporary directory name for test `name` of file `prefix`.
pub fn tmp(prefix: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("driveline_{prefix}_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}
