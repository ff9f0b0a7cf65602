//! The README cannot go stale: every `kick` command it shows runs (and exits 0), every output it
//! quotes is the binary's output, its table of the default and the paper's kicks is generated
//! from `kick simulate --json`, and each number it quotes from a quick run is checked here.
//!
//! `UPDATE_README=1 cargo test -p kick-cli --test readme` rewrites the generated parts.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

mod support;
use support::{REQUEST, json, kick};

use serde_json::Value;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

fn readme_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md")
}

fn readme() -> String {
    std::fs::read_to_string(readme_path()).unwrap()
}

fn updating() -> bool {
    std::env::var("UPDATE_README").is_ok_and(|v| v == "1")
}

/// The text of `section` (from its `## ` heading to the next one).
fn section<'a>(text: &'a str, heading: &str) -> &'a str {
    let start = text
        .find(&format!("\n## {heading}\n"))
        .unwrap_or_else(|| panic!("no section {heading}"));
    let rest = &text[start + 1..];
    let end = rest[3..].find("\n## ").map_or(rest.len(), |i| i + 3);
    &rest[..end]
}

/// The shell commands of the ```sh blocks of `text`, one per command (a quote left open
/// continues on the next line), without comments.
fn commands(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_block = false;
    let mut pending = String::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_block = line == "```sh";
            continue;
        }
        if !in_block {
            continue;
        }
        let code = if pending.is_empty() {
            line.split(" #").next().unwrap_or(line).trim()
        } else {
            line
        };
        if pending.is_empty() && (code.is_empty() || code.starts_with('#')) {
            continue;
        }
        if !pending.is_empty() {
            pending.push('\n');
        }
        pending.push_str(code);
        if pending.matches('\'').count().is_multiple_of(2) {
            out.push(std::mem::take(&mut pending));
        }
    }
    out
}

#[test]
fn every_command_of_the_readme_runs() {
    let text = readme();
    let dir = std::env::temp_dir().join(format!("kick-readme-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bin = Path::new(env!("CARGO_BIN_EXE_kick")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut run = Vec::new();
    for heading in ["Run", "The command line"] {
        for command in commands(section(&text, heading)) {
            // `cargo run … -p kick-cli -- ARGS` is `kick ARGS` (the app's `cargo run` is not run).
            let command = match command.split_once("-p kick-cli -- ") {
                Some((_, args)) => format!("kick {args}"),
                None if command.starts_with("cargo ") => continue,
                None => command,
            };
            run.push(command);
        }
    }
    assert!(run.len() >= 20, "{run:?}");
    for command in &run {
        let out = Command::new("sh")
            .arg("-c")
            .arg(command)
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README command failed: {command}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // The files the commands say they write are there.
    for file in [
        "plan.csv",
        "plan.json",
        "params.json",
        "fig4.svg",
        "kick.xml",
        "ctrl.csv",
        "nao_world.xml",
        "kick.json",
        "kick.csv",
        "nao_v6.urdf",
        "coverage.csv",
        "kicks.csv",
        "plots/fig5.svg",
        "plots/distance.svg",
    ] {
        let len = std::fs::metadata(dir.join(file)).map_or(0, |m| m.len());
        assert!(len > 0, "{file} was not written");
    }
}

/// `kick ARGS` as the README quotes it: exit status, then each non-empty stream.
fn quoted_output(args: &str) -> String {
    let args: Vec<&str> = args.split_whitespace().collect();
    let out = kick(&args);
    let mut text = format!("exit status {}\n", out.status.code().unwrap_or(-1));
    for (name, bytes) in [("stdout", &out.stdout), ("stderr", &out.stderr)] {
        let s = String::from_utf8_lossy(bytes);
        if !s.trim().is_empty() {
            let _ = writeln!(text, "{name}: {}", s.trim_end());
        }
    }
    text
}

/// Replaces, or checks, the block after each `marker ARGS -->` line with `generate(ARGS)`.
fn generated_blocks(text: &str, marker: &str, generate: impl Fn(&str) -> String) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(marker) {
        let (before, after) = rest.split_at(i);
        out.push_str(before);
        let line_end = after.find('\n').unwrap();
        let args = after[marker.len()..line_end]
            .trim()
            .trim_end_matches("-->")
            .trim();
        out.push_str(&after[..=line_end]);
        let body = &after[line_end + 1..];
        let fence_end = body.find("\n```\n").unwrap() + 5;
        let _ = write!(out, "```text\n{}```\n", generate(args));
        rest = &body[fence_end..];
    }
    out.push_str(rest);
    out
}

/// The README's table of the default kick and the paper's evaluation kicks, from
/// `kick simulate --json` on both plants with both balancers.
fn acceptance_table() -> String {
    let mut kicks = vec![("default", "right", (0.17, -0.10), 0, 1.2, 1.0)];
    for (foot, side) in [("right", 1), ("left", -1)] {
        for deg in [0, 25, 50, 80] {
            kicks.push((
                "paper",
                foot,
                (0.17, -0.10 * f64::from(side)),
                deg * side,
                0.9,
                1.0,
            ));
        }
    }
    kicks.push(("paper, fast", "right", (0.17, -0.10), 0, 0.75, 1.3));
    let mm = |x: f64| {
        let s = format!("{:.1}", x * 1e3);
        if s == "-0.0" { "0.0".to_owned() } else { s }
    };
    let mut t = String::from(
        "| kick | balancer | adapted | physics plant | min CoP margin | kick-foot load at lift-off \
         | feet apart | peak torque / effort limit | ball: direction / speed | servo plant (every \
         1 ms): verdict, min ZMP margin |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (label, foot, ball, deg, duration, speed) in kicks {
        let mut name = format!(
            "{label}: {foot}, ({:.2}, {:+.2}), {deg}°, T {duration}",
            ball.0, ball.1
        );
        if (speed - 1.0f64).abs() > 1e-9 {
            let _ = write!(name, ", v {speed}");
        }
        for controller in ["preview", "lqr"] {
            let ball_arg = format!("{},{}", ball.0, ball.1);
            let (deg_arg, t_arg, v_arg) =
                (deg.to_string(), duration.to_string(), speed.to_string());
            let args = |plant: &'static str| {
                vec![
                    "simulate".to_owned(),
                    "--ball".to_owned(),
                    ball_arg.clone(),
                    "--direction".to_owned(),
                    deg_arg.clone(),
                    "--duration".to_owned(),
                    t_arg.clone(),
                    "--speed".to_owned(),
                    v_arg.clone(),
                    "--foot".to_owned(),
                    foot.to_owned(),
                    "--controller".to_owned(),
                    controller.to_owned(),
                    "--plant".to_owned(),
                    plant.to_owned(),
                    "--json".to_owned(),
                ]
            };
            let run = |plant| {
                let a = args(plant);
                json(&a.iter().map(String::as_str).collect::<Vec<_>>())
            };
            let phys = run("physics");
            if let Some(e) = phys["error"].as_str() {
                let _ = writeln!(t, "| {name} | {controller} | | refused: {e} | | | | | | |");
                continue;
            }
            let s = &phys["summary"];
            let p = &s["physics"];
            let f = |v: &Value| v.as_f64().unwrap();
            let verdict = if p["fell"] == true {
                "falls"
            } else if p["support_sole_lifted"] == true {
                "sole lifts"
            } else if s["balanced"] == true {
                "**stays up**, balanced"
            } else {
                "stays up; CoP at the edge"
            };
            let changes: Vec<String> = s["adaptations"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| match a["kind"].as_str().unwrap() {
                    "ankle_held_at_limit" => format!(
                        "sole tilt {:.1}° ({})",
                        f(&a["tilt"]).to_degrees(),
                        a["joint"].as_str().unwrap()
                    ),
                    "speed_lowered" => format!("v {:.2}", f(&a["to"])),
                    "support_arm_raised" => format!(
                        "support arm raised {:.0}° ({} {:.2}× → {:.2}× planned)",
                        f(&a["to"]).to_degrees(),
                        a["joint_from"].as_str().unwrap(),
                        f(&a["ratio_from"]),
                        f(&a["ratio_to"])
                    ),
                    "torso_rolled" => format!(
                        "torso rolled {:.1}° ({} {:.2}× → {:.2}× planned)",
                        f(&a["to"]).to_degrees(),
                        a["joint_from"].as_str().unwrap(),
                        f(&a["ratio_from"]),
                        f(&a["ratio_to"])
                    ),
                    "torso_rolled_to_reach" => {
                        format!("torso rolled {:.1}° to reach", f(&a["to"]).to_degrees())
                    }
                    "strike_out_pulled_into_reach" => {
                        format!("strike-out pulled {:.0} mm into reach", f(&a["by"]) * 1e3)
                    }
                    "support_arm_raised_to_reach" => format!(
                        "support arm raised {:.0}° to reach",
                        f(&a["to"]).to_degrees()
                    ),
                    "speed_lowered_for_servos" => format!(
                        "v {:.2} m/s for the servos ({} {:.2}× → {:.2}× in the contact)",
                        f(&a["to"]),
                        a["joint"].as_str().unwrap(),
                        f(&a["ratio_from"]),
                        f(&a["ratio_to"])
                    ),
                    kind => format!(
                        "{} {:.0}→{:.0} mm",
                        kind.replace('_', " "),
                        f(&a["from"]) * 1e3,
                        f(&a["to"]) * 1e3
                    ),
                })
                .collect();
            let changes = if changes.is_empty() {
                "—".to_owned()
            } else {
                changes.join("; ")
            };
            let ball_text = if p["ball"].is_object() {
                format!(
                    "{:.1}° / {:.2} m/s",
                    f(&p["ball"]["launch_direction"]),
                    f(&p["ball"]["launch_speed"])
                )
            } else {
                "not hit".to_owned()
            };
            let servo = run("servo");
            let servo_text = if servo["error"].is_string() {
                "refused".to_owned()
            } else {
                let ss = &servo["summary"];
                format!(
                    "{}, {} mm",
                    if ss["balanced"] == true {
                        "balanced"
                    } else {
                        "NOT balanced"
                    },
                    mm(f(&ss["min_margin"]))
                )
            };
            let load = f(&p["kick_foot_load_at_lift_off"]) / f(&p["weight"]);
            let _ = writeln!(
                t,
                "| {name} | {controller} | {changes} | {verdict} | {} mm | {:.0} % | {} mm | {:.2} | {ball_text} | {servo_text} |",
                mm(f(&p["min_cop_margin"])),
                load * 100.0,
                mm(f(&p["min_foot_clearance"])),
                f(&p["peak_torque_ratio"]),
            );
        }
    }
    t
}

#[test]
fn the_quoted_outputs_and_the_table_are_the_binarys() {
    let text = readme();
    let mut updated = generated_blocks(&text, "<!-- kick-output:", quoted_output);
    let (start, end) = ("<!-- acceptance-table -->\n", "<!-- /acceptance-table -->");
    let i = updated.find(start).unwrap() + start.len();
    let j = updated.find(end).unwrap();
    updated.replace_range(i..j, &acceptance_table());
    if updating() {
        std::fs::write(readme_path(), &updated).unwrap();
    } else if updated != text {
        let diff: Vec<String> = updated
            .lines()
            .zip(text.lines())
            .filter(|(a, b)| a != b)
            .take(5)
            .map(|(a, b)| format!("README: {b}\nbinary: {a}"))
            .collect();
        panic!(
            "the README quotes stale output (UPDATE_README=1 cargo test -p kick-cli --test readme \
             rewrites it):\n{}",
            diff.join("\n")
        );
    }
}

/// A number the README quotes, and how it comes out of the binary now.
struct Claim {
    quoted: &'static str,
    actual: fn() -> String,
}

/// `command` on the default kick, as JSON.
fn default_kick(command: &'static str) -> Vec<&'static str> {
    let mut args = vec![command];
    args.extend(REQUEST);
    args.push("--json");
    args
}

fn plan_default() -> Value {
    let args = default_kick("plan");
    json(&args)
}

fn servo(controller: &str) -> Value {
    let mut args = default_kick("simulate");
    args.extend(["--plant", "servo", "--controller", controller]);
    json(&args)
}

/// The default kick on the servo plant as the paper's engine ran it (`docs/paper-lqr.json`: its
/// LQR without the preview, the torso upright), with `controller`.
fn servo_paper(controller: &str) -> Value {
    let mut args = default_kick("simulate");
    args.extend([
        "--plant",
        "servo",
        "--controller",
        controller,
        "--params",
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/paper-lqr.json"),
    ]);
    json(&args)
}

fn physics_preview() -> Value {
    let args = default_kick("simulate");
    json(&args)
}

fn phase_end(doc: &Value, phase: &str) -> f64 {
    let p = doc["summary"]["phases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["phase"] == phase)
        .unwrap();
    p["start"].as_f64().unwrap() + p["duration"].as_f64().unwrap()
}

const CLAIMS: &[Claim] = &[
    Claim {
        quoted: "the default kick: RAnklePitch at 1.14×",
        actual: || {
            let p = &plan_default()["peak_joint_speed"];
            format!(
                "the default kick: {} at {:.2}×",
                p["joint"].as_str().unwrap(),
                p["ratio"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "with the balancer's torso motion, 1.23×",
        actual: || {
            let s = &servo("preview")["summary"];
            format!(
                "with the balancer's torso motion, {:.2}×",
                s["peak_command_velocity_ratio"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "on the servo plant the default kick commands RAnklePitch at 1.23× its\nlimit",
        actual: || {
            let s = &servo("preview")["summary"];
            format!(
                "on the servo plant the default kick commands {} at {:.2}× its\nlimit",
                s["peak_command_velocity_joint"].as_str().unwrap(),
                s["peak_command_velocity_ratio"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "1.0 lowers the default kick to 0.68 m/s",
        actual: || {
            let dir = std::env::temp_dir().join(format!("kick-claims-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join("ratio.json");
            std::fs::write(&path, r#"{"max_joint_speed_ratio": 1.0}"#).unwrap();
            let mut args = default_kick("plan");
            let p = path.to_str().unwrap();
            args.extend(["--params", p]);
            format!(
                "1.0 lowers the default kick to {:.2} m/s",
                json(&args)["speed"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "its weight shift takes 1.48 s until the balance condition holds and\nthe kick 4.62 s in all",
        actual: || {
            let d = servo_paper("lqr");
            format!(
                "its weight shift takes {:.2} s until the balance condition holds and\nthe kick {:.2} s in all",
                phase_end(&d, "shift_to_support"),
                d["summary"]["total_time"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "tracks it within 3.6 mm RMS (the LQR: 14.8 mm) and finishes in 4.04 s",
        actual: || {
            let (p, l) = (servo_paper("preview"), servo_paper("lqr"));
            let rms = |d: &Value| d["summary"]["rms_tracking_error"].as_f64().unwrap() * 1e3;
            format!(
                "tracks it within {:.1} mm RMS (the LQR: {:.1} mm) and finishes in {:.2} s",
                rms(&p),
                rms(&l),
                p["summary"]["total_time"].as_f64().unwrap()
            )
        },
    },
    Claim {
        quoted: "its weight shift ends after 1.03 s, the kick after 3.92 s, and it tracks\nwithin 4.3 mm RMS",
        actual: || {
            let d = servo("lqr");
            format!(
                "its weight shift ends after {:.2} s, the kick after {:.2} s, and it tracks\nwithin {:.1} mm RMS",
                phase_end(&d, "shift_to_support"),
                d["summary"]["total_time"].as_f64().unwrap(),
                d["summary"]["rms_tracking_error"].as_f64().unwrap() * 1e3
            )
        },
    },
    Claim {
        quoted: "physics plant is 13.0–14.6 mm",
        actual: || {
            let mut args = default_kick("simulate");
            args.extend(["--controller", "lqr"]);
            let margin =
                |d: &Value| d["summary"]["physics"]["min_cop_margin"].as_f64().unwrap() * 1e3;
            let (a, b) = (margin(&json(&args)), margin(&physics_preview()));
            format!("physics plant is {:.1}–{:.1} mm", a.min(b), a.max(b))
        },
    },
];

#[test]
fn the_numbers_the_readme_quotes_are_the_binarys() {
    let text = readme().replace('\n', " ");
    let mut stale = Vec::new();
    for claim in CLAIMS {
        let quoted = claim.quoted.replace('\n', " ");
        assert!(
            text.contains(&quoted),
            "the README no longer says {quoted:?}"
        );
        let actual = (claim.actual)().replace('\n', " ");
        if actual != quoted {
            stale.push(format!("README: {quoted}\nbinary: {actual}"));
        }
    }
    assert!(stale.is_empty(), "stale numbers:\n{}", stale.join("\n"));
}
