//! Running the `kick` binary as a user does, for the CLI's tests.
#![allow(dead_code)] // each test file uses some of these

use std::process::{Command, Output};

/// `kick ARGS`: its exit status and both streams.
pub fn kick(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kick"))
        .args(args)
        .output()
        .unwrap()
}

/// `kick ARGS` with `input` on standard input (written from a thread, so that a large input
/// cannot dead-lock against a full stdout pipe).
pub fn kick_stdin(args: &[&str], input: &str) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_kick"))
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_owned();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// The JSON document `kick ARGS` writes.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = kick(args);
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", String::from_utf8_lossy(&out.stderr)))
}

/// A 70° kick with the ball in front of the kick foot (the paper's ball), T 0.9 s: refused (its
/// point before the ball is out of the leg's reach), with a ball position nearby that works.
pub const REFUSED_70: [&str; 8] = [
    "--ball",
    "0.17,-0.1",
    "--direction",
    "70",
    "--duration",
    "0.9",
    "--speed",
    "1",
];

/// The default kick's request flags.
pub const REQUEST: [&str; 8] = [
    "--ball",
    "0.17,-0.1",
    "--direction",
    "0",
    "--duration",
    "1.2",
    "--speed",
    "1",
];

/// `COMMAND --ball BALL --direction DIRECTION --duration DURATION --speed 1` and then `extra`:
/// the arguments of a kick request at 1 m/s (ball "x,y" in m, direction in degrees, T in s).
pub fn request<'a>(
    command: &'a str,
    ball: &'a str,
    direction: &'a str,
    duration: &'a str,
    extra: &[&'a str],
) -> Vec<&'a str> {
    let head = [
        command,
        "--ball",
        ball,
        "--direction",
        direction,
        "--duration",
        duration,
        "--speed",
        "1",
    ];
    head.iter().chain(extra).copied().collect()
}
