//! Every input is refused cleanly (issue "Every input refused cleanly"): each reproducer of the
//! fuzzing report, run as the user ran it. Exit 1 for a refused input, 2 for a command line that
//! cannot be parsed, `{"error": …}` on stdout with `--json`, short messages that name the field
//! and its range in the units typed, and no non-finite number in any output.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

mod support;
use support::{REFUSED_70, kick, kick_stdin, request};

use serde_json::Value;
use std::path::PathBuf;
use std::process::Output;
use std::time::{Duration, Instant};

/// A file in the test's own temporary directory.
fn temp_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kick-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A refusal: exit 1, one short `error: …` line naming `needle` (a refused kick may add one
/// `hint: …` line: where the ball could be); with `json`, the same message as
/// `{"error": …, "kind": "refused"}` on stdout.
fn assert_refused(out: &Output, needle: &str, json: bool) -> String {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let (first, hint) = err.split_once("\nhint: ").unwrap_or((&err, ""));
    assert!(!hint.trim_end().contains('\n'), "{err}");
    let message = first
        .strip_prefix("error: ")
        .unwrap_or_else(|| panic!("{err}"))
        .trim_end();
    assert!(message.contains(needle), "{message:?} lacks {needle:?}");
    assert!(
        message.chars().count() <= 300,
        "{} characters: {message}",
        message.chars().count()
    );
    if json {
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["error"], message);
        assert_eq!(v["kind"], "refused");
    }
    message.to_owned()
}

/// The paper's straight kick at T 0.9 s in front of the kick foot, planned as requested (its
/// fastest joint is in the ball contact, so its T is not stretched).
const PLAN: [&str; 9] = [
    "plan",
    "--ball",
    "0.17,-0.1",
    "--direction",
    "0",
    "--duration",
    "0.9",
    "--speed",
    "1",
];

fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(extra).copied().collect()
}

#[test]
fn a_huge_delay_is_refused_before_anything_is_allocated() {
    for cycles in ["9223372036854775808", "4294967296", "1000000", "21"] {
        let p = temp_file(
            &format!("delay{cycles}.json"),
            &format!(r#"{{"plant":{{"delay_cycles":{cycles}}}}}"#),
        );
        let p = p.to_str().unwrap();
        let started = Instant::now();
        let out = kick(&[
            "simulate",
            "--ball",
            "0.17,-0.05",
            "--direction",
            "0",
            "--duration",
            "1.2",
            "--speed",
            "1",
            "--params",
            p,
            "--json",
        ]);
        let message = assert_refused(&out, "plant.delay_cycles", true);
        assert!(message.contains("0 … 20 cycles"), "{message}");
        assert!(started.elapsed() < Duration::from_secs(10));
    }
}

#[test]
fn the_plan_sample_interval_is_bounded() {
    for dt in ["1e-9", "1e-7", "0", "-1", "0.5", "NaN"] {
        let started = Instant::now();
        let out = kick(&with(&PLAN, &["--dt", dt, "--json"]));
        let message = assert_refused(&out, "--dt", true);
        assert!(message.contains("0.0001 … 0.1 s"), "{message}");
        assert!(started.elapsed() < Duration::from_secs(10));
    }
    // The finest accepted interval is bounded work: 9 001 samples for T = 0.9 s.
    let out = kick(&with(&PLAN, &["--dt", "1e-4", "--json"]));
    assert!(out.status.success(), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["samples"].as_array().unwrap().len(), 9001);
}

/// The paths of every null in `v` (`a.b[3].c`).
fn nulls(v: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(at.to_owned()),
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                nulls(x, &format!("{at}[]"), out);
                let _ = i;
            }
        }
        Value::Object(map) => {
            for (k, x) in map {
                nulls(x, &format!("{at}.{k}"), out);
            }
        }
        _ => {}
    }
}

#[test]
fn a_coarse_cycle_gives_finite_numbers_in_every_output() {
    for plant in ["servo", "physics"] {
        let args = [
            "simulate",
            "--ball",
            "0.17,-0.05",
            "--direction",
            "0",
            "--duration",
            "1.2",
            "--speed",
            "1",
            "--dt",
            "0.02",
            "--plant",
            plant,
        ];
        let text = kick(&args);
        assert!(text.status.success(), "{}", stderr(&text));
        let text = String::from_utf8(text.stdout).unwrap();
        for bad in ["inf", "NaN"] {
            assert!(!text.contains(bad), "{plant}: {text}");
        }
        let csv = kick(&with(&args, &["--csv"]));
        let csv = String::from_utf8(csv.stdout).unwrap();
        for bad in ["inf", "NaN", "-0,", "0.0000000"] {
            assert!(!csv.contains(bad), "{plant}: CSV contains {bad}");
        }
        let json = kick(&with(&args, &["--json"]));
        let v: Value = serde_json::from_slice(&json.stdout).unwrap();
        let mut found = Vec::new();
        nulls(&v, "", &mut found);
        found.sort();
        found.dedup();
        // The documented absences (`kick schema`): no ZMP without a vertical force, no estimate
        // before the estimator's first cycle, no limit set.
        for path in &found {
            assert!(
                [
                    ".parameters.max_joint_speed_ratio",
                    ".parameters.max_torque_ratio",
                    ".summary.vertical_force_vanished",
                    ".series[].zmp_true",
                    ".series[].zmp_est",
                    ".series[].support_margin",
                    ".series[].world.cop",
                    ".series[].world.foot_cop[]",
                ]
                .contains(&path.as_str())
                    || path.starts_with(".summary.physics."),
                "{plant}: undocumented null at {path}"
            );
        }
    }
}

#[test]
fn zmp_refuses_unbounded_velocities_and_says_why_a_zmp_is_absent() {
    for (state, field) in [
        (
            r#"{"support":"left","qd":{"LKneePitch":1e200}}"#,
            "state.qd.LKneePitch",
        ),
        (
            r#"{"support":"left","qd":{"HeadYaw":1e100}}"#,
            "state.qd.HeadYaw",
        ),
        (
            r#"{"support":"left","q":{"HeadYaw":1e3}}"#,
            "state.q.HeadYaw",
        ),
        (
            r#"{"support":"left","qdd":{"HeadYaw":-1e9}}"#,
            "state.qdd.HeadYaw",
        ),
    ] {
        let out = kick_stdin(&["zmp"], state);
        // zmp always writes JSON, so its errors are JSON too.
        assert_refused(&out, field, true);
    }
    // The largest accepted values give finite numbers everywhere.
    let out = kick_stdin(
        &["zmp"],
        r#"{"support":"left","q":{"LKneePitch":10},"qd":{"LKneePitch":1000,"HeadYaw":-1000},"qdd":{"LHipPitch":1e5}}"#,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut found = Vec::new();
    nulls(&v, "", &mut found);
    if v["zmp"].is_null() {
        assert!(v["zmp_absent"].is_string());
    } else {
        assert!(found.is_empty(), "{found:?}");
    }
    // Without a vertical force there is no ZMP: null with the reason, and no made-up zeros.
    let out = kick_stdin(&["zmp"], r#"{"support":"left","qdd":{"LKneePitch":-1000}}"#);
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["zmp"].is_null());
    assert!(v["d_zmp_d_q"].is_null());
    let why = v["zmp_absent"].as_str().unwrap();
    assert!(why.contains("vertical ground force"), "{why}");
    // A 10 MB unknown joint name is not echoed back whole.
    let name = "x".repeat(10_000_000);
    let out = kick_stdin(
        &["zmp"],
        &format!(r#"{{"support":"left","q":{{"{name}":1}}}}"#),
    );
    assert_refused(&out, "unknown joint", true);
}

#[test]
fn one_error_contract_for_every_command() {
    // Refused input: exit 1, JSON error on stdout with --json.
    assert_refused(&kick(&with(&PLAN, &["--dt", "0", "--json"])), "--dt", true);
    let bad = temp_file("bad.json", "{not json");
    let bad = bad.to_str().unwrap();
    assert_refused(
        &kick(&with(&PLAN, &["--params", bad, "--json"])),
        "not valid JSON",
        true,
    );
    let missing = "/nonexistent/params.json";
    assert_refused(
        &kick(&with(&PLAN, &["--params", missing, "--json"])),
        "cannot read parameters",
        true,
    );
    // Usage errors: exit 2, and with --json still the JSON error.
    for args in [
        with(&PLAN, &["--bogus", "--json"]),
        vec!["plan", "--ball", "0.17", "--json"],
        request(
            "simulate",
            "0.17,-0.05",
            "0",
            "1.2",
            &["--seed", "-1", "--json"],
        ),
    ] {
        let out = kick(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["kind"], "usage");
        assert!(v["error"].as_str().unwrap().len() <= 300);
    }
    // Without --json a usage error writes nothing to stdout.
    let out = kick(&with(&PLAN, &["--bogus"]));
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    // Help is not an error.
    assert!(kick(&["plan", "--help"]).status.success());
}

#[test]
fn messages_are_short_and_speak_in_the_units_typed() {
    for (flag, value, needle) in [
        (
            "--speed",
            "1e308",
            "--speed = 1e308 m/s: expected 0 < v ≤ 10 m/s",
        ),
        ("--speed", "-3", "--speed = -3 m/s"),
        (
            "--direction",
            "1e6",
            "--direction = 1e6°: expected −180° … 180°",
        ),
        ("--direction", "720", "--direction = 720°"),
        (
            "--duration",
            "-1",
            "--duration = -1 s: expected 0 < T ≤ 10 s",
        ),
    ] {
        let args: Vec<&str> = PLAN
            .iter()
            .copied()
            .map(|a| {
                if a == "1" && flag == "--speed" {
                    value
                } else {
                    a
                }
            })
            .map(|a| {
                if a == "0" && flag == "--direction" {
                    value
                } else {
                    a
                }
            })
            .map(|a| {
                if a == "0.9" && flag == "--duration" {
                    value
                } else {
                    a
                }
            })
            .collect();
        assert_refused(&kick(&args), needle, false);
    }
    // A tiny speed makes T far too short: the message stays short, its numbers few-digit.
    let args: Vec<&str> = PLAN
        .iter()
        .map(|a| if *a == "1" { "1e-308" } else { a })
        .collect();
    let message = assert_refused(&kick(&args), "too short", false);
    assert!(message.len() < 200, "{message}");
    assert!(message.contains("1e-308 m/s"), "{message}");
    // A negative cycle time or seed is read as a value, not as a flag.
    let sim = [
        "simulate",
        "--ball",
        "0.17,-0.05",
        "--direction",
        "0",
        "--duration",
        "1.2",
        "--speed",
        "1",
    ];
    assert_refused(
        &kick(&with(&sim, &["--dt", "-1"])),
        "--dt = -1 s: expected a motion cycle of 0.002 … 0.03 s",
        false,
    );
    let out = kick(&with(&sim, &["--seed", "-1"]));
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("'-1' for '--seed"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn parameter_files_name_the_field_and_its_range() {
    let defaults: Value = serde_json::from_slice(&kick(&["defaults"]).stdout).unwrap();
    let mut upper = defaults["stand"]["upper_body"].clone();
    upper[0] = Value::from(3.0);
    let mut huge = upper.clone();
    huge[0] = Value::from(1e308);
    for (name, contents, needle) in [
        (
            "type.json",
            r#"{"plant":{"delay_cycles":[1,2,3]}}"#.to_owned(),
            "plant.delay_cycles: invalid type: sequence",
        ),
        (
            "unknown.json",
            r#"{"plant":{"dealy_cycles":3}}"#.to_owned(),
            "plant.dealy_cycles: unknown field `dealy_cycles` (did you mean `delay_cycles`? every field: `kick defaults`)",
        ),
        (
            "head.json",
            serde_json::json!({"stand": {"upper_body": upper}}).to_string(),
            "stand.upper_body.HeadYaw = 3 rad: outside the joint's limits -2.086 … 2.086 rad",
        ),
        (
            "head_huge.json",
            serde_json::json!({"stand": {"upper_body": huge}}).to_string(),
            "stand.upper_body.HeadYaw = 1e308 rad",
        ),
        (
            "jerk.json",
            r#"{"preview":{"r_jerk":1e308}}"#.to_owned(),
            "preview.r_jerk = 1e308: 1e-16 ≤ R ≤ 100",
        ),
        (
            "planner.json",
            r#"{"planner":{"kick_height":-1}}"#.to_owned(),
            "planner.kick_height = -1",
        ),
        ("array.json", "[1, 2]".to_owned(), "expected a JSON object"),
    ] {
        let p = temp_file(name, &contents);
        let out = kick(&with(&PLAN, &["--params", p.to_str().unwrap()]));
        let message = assert_refused(&out, needle, false);
        assert!(!message.contains("line 1 column"), "{message}");
    }
    // A file larger than 1 MiB is not read.
    let p = temp_file("big.json", &" ".repeat(2 << 20));
    assert_refused(
        &kick(&with(&PLAN, &["--params", p.to_str().unwrap()])),
        "more than the 1048576",
        false,
    );
}

#[test]
fn left_foot_errors_speak_in_the_coordinates_typed() {
    let out = kick(&request(
        "plan",
        "0.15,0.02",
        "0",
        "0.9",
        &["--foot", "left"],
    ));
    assert_refused(
        &out,
        "ball at (0.15, 0.02) m overlaps the support foot",
        false,
    );
    let out = kick(&request(
        "plan",
        "0.17,0.08",
        "-80",
        "0.9",
        &["--foot", "left", "--planner-only"],
    ));
    assert_refused(&out, "ball at (0.17, 0.08) m is out of reach", false);
}

#[test]
fn outputs_are_checked_before_the_work_and_go_where_asked() {
    // An unwritable plot path: refused before the simulation, no JSON document written.
    let out = kick(&request(
        "simulate",
        "0.17,-0.1",
        "0",
        "1.2",
        &["--json", "--plot", "/nonexistent/dir/fig4.svg"],
    ));
    assert_refused(&out, "cannot write /nonexistent/dir/fig4.svg", true);
    // -o writes the output to a file; plan has CSV.
    let dir = temp_file("dummy", "").with_file_name("");
    let path = dir.join("plan.csv");
    let out = kick(&with(
        &PLAN,
        &["--csv", "--dt", "0.05", "-o", path.to_str().unwrap()],
    ));
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    let csv = std::fs::read_to_string(&path).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2,reachable")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 19, "T = 0.9 s at 50 ms");
    assert!(rows.iter().all(|r| r.split(',').count() == 11));
    assert!(!csv.contains("-0,") && !csv.contains("inf") && !csv.contains("NaN"));
}

/// The field paths of a JSON output in `kick schema`'s notation: leaves (numbers, lists of
/// numbers, strings, booleans, nulls) and, in `nodes`, the objects on the way.
fn field_paths(
    v: &Value,
    at: &str,
    leaves: &mut std::collections::BTreeSet<String>,
    nodes: &mut std::collections::BTreeSet<String>,
) {
    const JOINTS: [&str; 24] = [
        "HeadYaw",
        "HeadPitch",
        "LShoulderPitch",
        "LShoulderRoll",
        "LElbowYaw",
        "LElbowRoll",
        "LWristYaw",
        "LHipYawPitch",
        "LHipRoll",
        "LHipPitch",
        "LKneePitch",
        "LAnklePitch",
        "LAnkleRoll",
        "RHipYawPitch",
        "RHipRoll",
        "RHipPitch",
        "RKneePitch",
        "RAnklePitch",
        "RAnkleRoll",
        "RShoulderPitch",
        "RShoulderRoll",
        "RElbowYaw",
        "RElbowRoll",
        "RWristYaw",
    ];
    let join = |key: &str| {
        if at.is_empty() {
            key.to_owned()
        } else {
            format!("{at}.{key}")
        }
    };
    match v {
        Value::Object(map) if at != "parameters" => {
            if !at.is_empty() {
                nodes.insert(at.to_owned());
            }
            for (k, x) in map {
                let key = if JOINTS.contains(&k.as_str()) {
                    "<joint>"
                } else {
                    k.as_str()
                };
                field_paths(x, &join(key), leaves, nodes);
            }
        }
        // An empty list shows that the field exists, not what its elements hold.
        Value::Array(items) if items.is_empty() => {
            nodes.insert(format!("{at}[]"));
        }
        Value::Array(items) if items.iter().any(|x| x.is_array() || x.is_object()) => {
            for x in items {
                field_paths(x, &format!("{at}[]"), leaves, nodes);
            }
        }
        _ => {
            leaves.insert(at.to_owned());
        }
    }
}

#[test]
fn the_schema_lists_every_field_written_and_nothing_else() {
    let schema: Value = serde_json::from_slice(&kick(&["schema", "--json"]).stdout).unwrap();
    // The support arm raised for the support hip (`support_arm_raised`: joint_from).
    let raise = std::env::temp_dir().join(format!("kick-schema-raise-{}.json", std::process::id()));
    std::fs::write(&raise, r#"{"arms": {"support_roll": 1.0}}"#).unwrap();
    let raise = raise.to_str().unwrap().to_owned();
    let mut runs: Vec<(&str, Vec<&str>, Option<&str>)> = vec![
        (
            "plan",
            request(
                "plan",
                "0.17,-0.1",
                "25",
                "0.9",
                &["--json", "--params", &raise],
            ),
            None,
        ),
        (
            "simulate",
            request(
                "simulate",
                "0.17,-0.1",
                "25",
                "0.9",
                &["--json", "--params", &raise],
            ),
            None,
        ),
        // As requested (an ankle held at its limit), adapted (the request changed), refused.
        (
            "plan",
            request("plan", "0.17,-0.1", "0", "1.2", &["--json"]),
            None,
        ),
        (
            "plan",
            request(
                "plan",
                "0.16,-0.14",
                "-30",
                "0.9",
                &["--json", "--dt", "0.05"],
            ),
            None,
        ),
        // Too fast for the servos at T 0.3 s: its duration stretched (ratio_from, ratio_to).
        (
            "plan",
            request("plan", "0.17,-0.1", "0", "0.3", &["--json"]),
            None,
        ),
        ("error", with(&PLAN, &["--dt", "-1", "--json"]), None),
        // The paper's 50° kick: its strike-out pulled into the reach (by).
        (
            "plan",
            request("plan", "0.17,-0.1", "50", "0.9", &["--json"]),
            None,
        ),
        // A refused kick with a ball position nearby that works.
        (
            "error",
            [&["plan"], &REFUSED_70[..], &["--json"]].concat(),
            None,
        ),
        (
            "zmp",
            vec!["zmp"],
            Some(r#"[{"support":"left"},{"support":"left","qdd":{"LKneePitch":-1000}}]"#),
        ),
    ];
    runs.push((
        "simulate",
        request("simulate", "0.17,-0.1", "0", "1.2", &["--json"]),
        None,
    ));
    // The adapted kick on the servo plant: no physics, and a changed request.
    runs.push((
        "simulate",
        request(
            "simulate",
            "0.16,-0.14",
            "-30",
            "0.9",
            &["--json", "--plant", "servo"],
        ),
        None,
    ));
    // The paper's 50° kick on the servo plant: its strike-out pulled into the reach (by).
    runs.push((
        "simulate",
        request(
            "simulate",
            "0.17,-0.1",
            "50",
            "0.9",
            &["--json", "--plant", "servo"],
        ),
        None,
    ));
    // The stretched kick on the servo plant (its adaptation's ratio_from, ratio_to).
    runs.push((
        "simulate",
        request(
            "simulate",
            "0.17,-0.1",
            "0",
            "0.3",
            &["--json", "--plant", "servo"],
        ),
        None,
    ));
    // A study with a cell the paper measured and one it did not, and the sensitivity study.
    runs.push((
        "study",
        vec![
            "study",
            "-n",
            "3",
            "--direction",
            "0,30",
            "--sensitivity",
            "--json",
        ],
        None,
    ));
    let mut leaves = std::collections::BTreeMap::<&str, std::collections::BTreeSet<String>>::new();
    let mut nodes = leaves.clone();
    for (output, args, stdin) in &runs {
        let out = match stdin {
            Some(input) => kick_stdin(args, input),
            None => kick(args),
        };
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        for doc in v.as_array().cloned().unwrap_or_else(|| vec![v.clone()]) {
            field_paths(
                &doc,
                "",
                leaves.entry(output).or_default(),
                nodes.entry(output).or_default(),
            );
        }
    }
    let listed: std::collections::BTreeSet<(String, String)> = schema
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["output"].as_str().unwrap().to_owned(),
                f["path"].as_str().unwrap().to_owned(),
            )
        })
        .collect();
    for (output, paths) in &leaves {
        for path in paths {
            assert!(
                listed.contains(&((*output).to_owned(), path.clone())),
                "{output}: {path} is written but not in `kick schema`"
            );
        }
    }
    for (output, path) in &listed {
        let written = leaves
            .get(output.as_str())
            .is_some_and(|p| p.contains(path))
            || nodes.get(output.as_str()).is_some_and(|p| p.contains(path));
        assert!(
            written,
            "{output}: {path} is in `kick schema` but not written"
        );
    }
    // Every unit is named.
    for f in schema.as_array().unwrap() {
        let path = f["path"].as_str().unwrap();
        assert!(
            !f["meaning"].as_str().unwrap().is_empty(),
            "{path} has no meaning"
        );
    }
}

#[test]
fn summaries_say_what_they_count_and_why_phases_ended() {
    let out = kick(&request(
        "simulate",
        "0.17,-0.1",
        "0",
        "1.2",
        &["--plant", "servo"],
    ));
    let text = String::from_utf8(out.stdout).unwrap();
    // Cycles, not samples: "motion cycles: 338 at t = 0 … 4.044 s" (one sample per cycle).
    let cycles = text
        .lines()
        .find(|l| l.starts_with("motion cycles: "))
        .unwrap_or_else(|| panic!("{text}"));
    let n: f64 = cycles["motion cycles: ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let last: f64 = cycles
        .rsplit("… ")
        .next()
        .unwrap()
        .trim_end_matches(" s")
        .parse()
        .unwrap();
    assert!((last - (n - 1.0) * 0.012).abs() < 1e-6, "{cycles}");
    // Each phase says how it ended, in the JSON's words.
    for reason in [
        "(ended by duration: its planned length)",
        "(ended by balanced: the ZMP settled at its target)",
    ] {
        assert!(text.contains(reason), "{text}");
    }
    assert!(text.contains("kick-foot speed at first touch of the ball"));
    // The help lists the feet and says which speed --speed is.
    let help = String::from_utf8(kick(&["plan", "--help"]).stdout).unwrap();
    assert!(help.contains("right or left"), "{help}");
    assert!(help.contains("contact segment"), "{help}");
}

#[test]
fn the_model_export_checks_its_ball_and_parameters() {
    assert_refused(
        &kick(&["model", "--mjcf", "--ball", "1e308,0"]),
        "--ball x = 1e308 m",
        false,
    );
    let p = temp_file(
        "model_delay.json",
        r#"{"plant":{"delay_cycles":4294967296}}"#,
    );
    assert_refused(
        &kick(&["model", "--json", "--params", p.to_str().unwrap()]),
        "plant.delay_cycles",
        true,
    );
}
