//! The `kick` binary as a user runs it: outputs, exit codes and error messages.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

mod support;
use support::{REFUSED_70, REQUEST, kick, kick_stdin, request};

use serde_json::Value;

#[test]
fn plan_json_has_the_documented_fields() {
    let mut args = vec!["plan"];
    args.extend(REQUEST);
    args.push("--json");
    let out = kick(&args);
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for field in [
        "kick_foot",
        "requested_speed",
        "speed",
        "speed_reduced",
        "duration",
        "reference_points",
        "durations",
        "knots",
        "de_boor_points",
        "contact_point",
        "hip",
        "reach_radius",
        "max_distance",
        "contact_speed",
        "samples",
    ] {
        assert!(v.get(field).is_some(), "missing {field}");
    }
    assert_eq!(v["reference_points"].as_array().unwrap().len(), 6);
    assert_eq!(v["durations"].as_array().unwrap().len(), 5);
    assert_eq!(v["knots"].as_array().unwrap().len(), 10);
    assert_eq!(v["de_boor_points"].as_array().unwrap().len(), 8);
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.first().unwrap()["t"], 0.0);
    assert_eq!(samples.last().unwrap()["t"], 1.2);
    assert_eq!(samples.len(), 121);
    for key in ["t", "p", "v", "a", "reachable"] {
        assert!(samples[10].get(key).is_some());
    }
}

#[test]
fn invalid_requests_fail_with_a_reason() {
    let out = kick(&request("plan", "0.5,0", "0", "1.2", &["--json"]));
    assert!(!out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("is out of reach"), "{stderr}");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["error"].as_str().unwrap().contains("reach"));
    let out = kick(&request("plan", "0.17", "0", "1", &[]));
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr).unwrap().contains("X,Y"));
    let out = kick(&request("simulate", "0.17,-0.02", "-50", "1.2", &[]));
    assert!(!out.status.success());
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("would need")
    );
}

#[test]
fn simulate_outputs_summary_json_csv_and_comparison() {
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    args.extend(["--plant", "servo"]);
    let out = kick(&args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("balanced: yes")
            && text.contains("phases:")
            && text.contains("physics not checked"),
        "{text}"
    );

    let mut json = args.clone();
    json.extend(["--json", "--controller", "lqr"]);
    let v: Value = serde_json::from_slice(&kick(&json).stdout).unwrap();
    assert_eq!(v["summary"]["controller"], "lqr");
    assert_eq!(v["summary"]["balanced"], true);
    assert!(v["parameters"]["cycle_time"].as_f64().unwrap() > 0.0);
    let series = v["series"].as_array().unwrap();
    for key in [
        "t",
        "phase",
        "q_cmd",
        "q_true",
        "qd_true",
        "qdd_true",
        "q_est",
        "zmp_true",
        "zmp_est",
        "zmp_ref",
        "zmp_cart_table",
        "com",
        "kick_foot",
    ] {
        assert!(series[0].get(key).is_some(), "missing {key}");
    }
    assert_eq!(series[0]["q_cmd"].as_object().unwrap().len(), 24);
    assert!(series[0]["kick_foot"]["position"].is_array());

    let mut csv = args.clone();
    csv.push("--csv");
    let out = String::from_utf8(kick(&csv).stdout).unwrap();
    let header = out.lines().next().unwrap();
    assert!(header.starts_with("t_s,phase,zmp_true_x_m"));
    assert!(header.contains("q_true.LKneePitch_rad"));
    assert!(header.contains("qd_true.LKneePitch_rad_s"));
    assert!(out.lines().count() > 200);

    let mut compare = args.clone();
    compare.push("--compare");
    let out = String::from_utf8(kick(&compare).stdout).unwrap();
    assert!(out.lines().next().unwrap().contains("controller: preview"));
    assert!(out.lines().next().unwrap().contains("controller: lqr"));
}

#[test]
fn simulate_on_the_physics_plant_reports_its_verdicts_and_exports_the_world() {
    let dir = std::env::temp_dir().join(format!("kick-cli-physics-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (mjcf, ctrl) = (dir.join("kick.xml"), dir.join("ctrl.csv"));
    let (m, c) = (mjcf.to_str().unwrap(), ctrl.to_str().unwrap());
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    let text = String::from_utf8(kick(&args).stdout).unwrap();
    for line in [
        "plant: physics",
        "fell:",
        "support sole:",
        "min CoP margin",
        "ball:",
    ] {
        assert!(text.contains(line), "{line} missing in {text}");
    }
    args.extend(["--json", "--mjcf", m, "--ctrl-csv", c]);
    let out = kick(&args);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &v["summary"]["physics"];
    for key in [
        "fell",
        "fall_time",
        "support_sole_lifted",
        "lift_time",
        "max_support_sole_tilt",
        "min_cop_margin",
        "min_cop_margin_time",
        "kick_foot_load_at_lift_off",
        "min_foot_clearance",
        "kick_foot_lift_start",
        "kick_foot_off_ground_time",
        "kick_foot_ground_contact",
        "peak_torque_ratio",
    ] {
        assert!(p.get(key).is_some(), "summary.physics.{key} missing");
    }
    for key in [
        "contact_time",
        "launch_velocity",
        "launch_direction",
        "direction_error",
        "rest_position",
        "distance",
    ] {
        assert!(
            p["ball"].get(key).is_some(),
            "summary.physics.ball.{key} missing"
        );
    }
    let w = &v["series"][10]["world"];
    for key in ["ball_position", "cop", "fsr", "torso_rotation"] {
        assert!(w.get(key).is_some(), "series[].world.{key} missing");
    }
    assert_eq!(w["fsr"].as_array().unwrap().len(), 8);
    assert!(v["ball_path"].as_array().unwrap().len() > 10);
    let xml = std::fs::read_to_string(&mjcf).unwrap();
    assert!(xml.starts_with("<mujoco") && xml.contains("<key name=\"start\""));
    assert!(xml.matches("<position ").count() >= 11);
    let csv = std::fs::read_to_string(&ctrl).unwrap();
    assert!(csv.starts_with("t,LHipYawPitch,"));
    assert!(csv.lines().count() > 3000);
    // the CSV series gains the world's columns
    let mut csv_args = vec!["simulate"];
    csv_args.extend(REQUEST);
    csv_args.push("--csv");
    let out = String::from_utf8(kick(&csv_args).stdout).unwrap();
    assert!(
        out.lines()
            .next()
            .unwrap()
            .contains(",ball_x_m,ball_y_m,ball_z_m,cop_x_m,")
    );
    // exports need the physics plant
    let mut servo = vec!["simulate"];
    servo.extend(REQUEST);
    servo.extend(["--plant", "servo", "--mjcf", m]);
    assert!(!kick(&servo).status.success());
    // and `kick model --mjcf` writes the same kind of world
    let xml = String::from_utf8(kick(&["model", "--mjcf", "--foot", "left"]).stdout).unwrap();
    assert!(xml.contains("<freejoint name=\"ball\"/>"));
}

#[test]
fn simulate_writes_the_fig4_plot() {
    let dir = std::env::temp_dir().join(format!("kick-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("fig4.svg");
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    let p = path.to_str().unwrap().to_owned();
    args.extend(["--compare", "--plot", &p, "--plant", "servo"]);
    assert!(kick(&args).status.success());
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("LQR") && svg.contains("preview"));
    assert!(svg.matches("<path").count() >= 8);
}

#[test]
fn model_and_zmp_commands() {
    let urdf = String::from_utf8(kick(&["model", "--urdf"]).stdout).unwrap();
    assert!(urdf.contains("<mimic joint=\"LHipYawPitch\""));
    let v: Value =
        serde_json::from_slice(&kick(&["model", "--json", "--robot", "v5"]).stdout).unwrap();
    assert_eq!(v["version"], "V5");
    assert_eq!(v["joints"].as_array().unwrap().len(), 24);

    let out = kick_stdin(
        &["zmp"],
        r#"[{"support": "left"}, {"support": "right", "qdd": {"LHipPitch": 2}}]"#,
    );
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 2);
    assert_eq!(v[0]["d_zmp_d_q"].as_object().unwrap().len(), 23);
    let out = kick_stdin(&["zmp"], r#"{"support": "left", "q": {"Knee": 1}}"#);
    assert!(!out.status.success());
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains(r#"state.q: unknown joint "Knee""#)
    );
}

#[test]
fn defaults_round_trip_through_params() {
    let out = kick(&["defaults"]);
    let dir = std::env::temp_dir().join(format!("kick-cli-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("params.json");
    std::fs::write(&path, &out.stdout).unwrap();
    let mut args = vec!["plan"];
    args.extend(REQUEST);
    let p = path.to_str().unwrap().to_owned();
    args.extend(["--params", &p]);
    assert!(kick(&args).status.success());
    std::fs::write(&path, r#"{"cycle_time": -1}"#).unwrap();
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    args.extend(["--params", &p]);
    let out = kick(&args);
    assert!(!out.status.success());
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("cycle_time")
    );
}

#[test]
fn every_command_takes_the_robot_version() {
    // V5: its own model and its 10 ms cycle, with the 24 ms servo delay kept in time
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    args.extend(["--plant", "servo", "--robot", "v5", "--json"]);
    let v: Value = serde_json::from_slice(&kick(&args).stdout).unwrap();
    assert_eq!(v["parameters"]["cycle_time"], 0.01);
    assert_eq!(v["parameters"]["plant"]["delay_cycles"], 2);
    assert_eq!(v["summary"]["balanced"], true);
    // --dt keeps the delays and horizons in time
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    args.extend(["--plant", "servo", "--dt", "0.005", "--json"]);
    let v: Value = serde_json::from_slice(&kick(&args).stdout).unwrap();
    // 24 ms at 5 ms: 4 whole cycles and 0.8 of one more
    assert_eq!(v["parameters"]["plant"]["delay_cycles"], 4);
    let fraction = v["parameters"]["plant"]["delay_fraction"].as_f64().unwrap();
    assert!((fraction - 0.8).abs() < 1e-9, "{fraction}");
    assert_eq!(v["parameters"]["preview"]["horizon"], 120);
    assert_eq!(v["summary"]["balanced"], true);
    assert_eq!(v["summary"]["margin_interval"], 0.001);
    // a parameter file sets only what it names; the rest are the robot's defaults
    let dir = std::env::temp_dir().join(format!("kick-cli-robot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("params.json");
    std::fs::write(&path, r#"{"preview": {"q_error": 2.0}}"#).unwrap();
    let out = kick(&["defaults", "--robot", "v5"]);
    let v5: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v5["cycle_time"], 0.01);
    let mut args = vec!["simulate"];
    args.extend(REQUEST);
    let p = path.to_str().unwrap().to_owned();
    args.extend([
        "--plant", "servo", "--robot", "v5", "--params", &p, "--json",
    ]);
    let v: Value = serde_json::from_slice(&kick(&args).stdout).unwrap();
    assert_eq!(v["parameters"]["cycle_time"], 0.01);
    assert_eq!(v["parameters"]["preview"]["q_error"], 2.0);
    assert_eq!(v["parameters"]["preview"]["horizon"], 60);
    // plan and zmp
    let mut args = vec!["plan"];
    args.extend(REQUEST);
    args.extend(["--robot", "v5", "--json"]);
    assert!(kick(&args).status.success());
    let weight = |robot: &str| {
        let out = kick_stdin(&["zmp", "--robot", robot], r#"{"support": "left"}"#);
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        v["force"][2].as_f64().unwrap()
    };
    let (w5, w6) = (weight("v5"), weight("v6"));
    assert!(
        w5 > 40.0 && w6 > 40.0 && (w5 - w6).abs() > 1e-6,
        "{w5} {w6}"
    );
}

#[test]
fn plan_lists_the_adaptations_and_coverage_tallies_a_grid() {
    // A kick 30° outwards whose strike-out would pass too close to the support foot: the
    // paper's planner alone plans it, the engine without adaptation refuses it, the engine
    // adapts it by default.
    let request = [
        "--ball",
        "0.17,-0.08",
        "--direction",
        "-30",
        "--duration",
        "0.9",
        "--speed",
        "1",
    ];
    // With the paper's retraction time uncapped the strike-out of this kick dips beside the
    // support foot (the default third of T leaves it time to clear it).
    let dir = std::env::temp_dir().join(format!("kick-cli-adapt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let paper = dir.join("paper.json");
    std::fs::write(&paper, r#"{"planner": {"retract_share_max": 1.0}}"#).unwrap();
    let paper = ["--params", paper.to_str().unwrap()];
    let bare = kick(&[&["plan"], &request[..], &paper, &["--planner-only"]].concat());
    assert!(bare.status.success());
    assert!(!String::from_utf8_lossy(&bare.stdout).contains("ADAPTED"));
    let strict = dir.join("strict.json");
    std::fs::write(
        &strict,
        r#"{"adapt": false, "planner": {"retract_share_max": 1.0}}"#,
    )
    .unwrap();
    let refused = kick(
        &[
            &["plan"],
            &request[..],
            &["--params", strict.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("the feet would come"));
    let out = kick(&[&["plan"], &request[..], &paper, &["--json"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let adaptations = v["adaptations"].as_array().unwrap();
    assert!(
        adaptations
            .iter()
            .any(|a| a["kind"] != "ankle_held_at_limit"),
        "{adaptations:?}"
    );
    let text = kick(&[&["plan"], &request[..], &paper].concat());
    assert!(String::from_utf8_lossy(&text.stdout).contains("ADAPTED"));

    // A small grid: four directions at one ball position, planning only.
    let out = kick(&[
        "coverage",
        "--x",
        "0.17",
        "--dy",
        "0",
        "--directions",
        "0:75:25",
        "--durations",
        "0.9",
        "--feet",
        "right",
        "--plants",
        "none",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(report.contains("requests: 4"), "{report}");
    assert!(
        report.contains("accepted by the engine: 3 (75.0 %)"),
        "{report}"
    );
    assert!(
        report.contains("1 ( 25.0 %)  ball out of reach"),
        "{report}"
    );
    assert!(
        report.contains("3  torso rolled 6.9° over the support foot"),
        "{report}"
    );
    // Ranges are validated.
    let bad = kick(&["coverage", "--x", "0.2:0.1:0.01", "--plants", "none"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("TO ≥ FROM"));
}

/// A refused kick says where the ball could be instead: a 70° kick with the ball in front of
/// the kick foot is out of the leg's reach, and a ball 30 mm further inwards is kicked as
/// requested — the suggestion, run, is accepted without a change of the request beyond the
/// speed lowered for the servos (its ankle would turn at 1.21 × its limit in the contact).
#[test]
fn a_refused_kick_suggests_a_ball_position_that_works() {
    let request = REFUSED_70;
    let out = kick(&[&["plan"], &request[..], &["--json"]].concat());
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("hint: with the ball at (0.170, -0.070) m"),
        "{stderr}"
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["kind"], "refused");
    let b = v["suggested_ball"].as_array().unwrap();
    let ball = format!("{},{}", b[0].as_f64().unwrap(), b[1].as_f64().unwrap());
    let mut moved = request;
    moved[1] = &ball;
    let ok = kick(&[&["plan"], &moved[..]].concat());
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let text = String::from_utf8_lossy(&ok.stdout);
    let changes: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("ADAPTED"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .collect();
    assert!(
        changes
            .iter()
            .all(|l| l.starts_with("  speed lowered for the servos")),
        "{text}"
    );
    // simulate refuses the same way, and a ball far out of reach has no position nearby.
    let sim = kick(&[&["simulate"], &request[..], &["--plant", "servo"]].concat());
    assert_eq!(sim.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&sim.stderr).contains("hint: with the ball at"));
    let far = kick(&support::request(
        "plan",
        "0.4,-0.1",
        "0",
        "0.9",
        &["--json"],
    ));
    let v: Value = serde_json::from_slice(&far.stdout).unwrap();
    assert!(v.get("suggested_ball").is_none());
    assert!(String::from_utf8_lossy(&far.stderr).contains("hint: no ball within 80 mm"));
    // The default ball with the left foot: in front of the support foot; its mirror image is
    // the default ball of a left kick.
    let args: Vec<&str> = std::iter::once("plan")
        .chain(REQUEST)
        .chain(["--foot", "left"])
        .collect();
    let wrong_side = kick(&args);
    assert_eq!(wrong_side.status.code(), Some(1));
    let hint = String::from_utf8_lossy(&wrong_side.stderr);
    assert!(
        hint.contains("the ball is on the support foot's side")
            && hint.contains("with the ball at (0.170, 0.100) m the engine kicks as requested"),
        "{hint}"
    );
    assert!(!String::from_utf8_lossy(&far.stderr).contains("support foot's side"));
}
