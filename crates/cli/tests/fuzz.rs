//! The command line's readers under fuzzing: request flags (and `--dt`), parameter files and
//! joint states. For every input: no panic, no case slower than a few seconds, a refusal as a
//! message of at most 300 characters, and an accepted input's output without a non-finite number
//! (JSON writes those as null) except where `kick schema` documents an absence.
//!
//! CI runs a few hundred cases per reader. The long run (README, "Inputs") sets the count:
//! `KICK_FUZZ_CASES=1000000 cargo test --release -p kick-cli --test fuzz -- --nocapture`.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

use kick_cli::plan::{RequestArgs, check_dt, plan_json};
use kick_cli::simulate::parse_params;
use kick_cli::zmp::evaluate;
use kick_core::engine::{KickParams, plan_kick, planner_params};
use kick_core::fuzz::{mutated_text, null_paths, number, run_reader};
use kick_core::robot::{NaoVersion, RobotModel};
use kick_core::{Foot, KickRequest, plan};
use proptest::prelude::*;

fn request_args() -> impl Strategy<Value = (RequestArgs, f64)> {
    (
        prop_oneof![
            3 => (0.12..0.22f64, -0.15..-0.03f64).prop_map(|(x, y)| (x, y, true)),
            1 => (number(), number()).prop_map(|(x, y)| (x, y, false)),
        ],
        prop_oneof![3 => -45.0..80.0f64, 1 => -180.0..180.0f64, 1 => number()],
        prop_oneof![3 => 0.8..2.0f64, 1 => number()],
        prop_oneof![3 => 0.5..2.0f64, 1 => number()],
        any::<bool>(),
        prop_oneof![6 => Just(0.01), 1 => number()],
    )
        .prop_map(|((x, y, near), direction, duration, speed, left, dt)| {
            // Most balls in front of the kick foot (where kicks are), the rest anywhere.
            let ball = [x, if near && left { -y } else { y }];
            (
                RequestArgs {
                    ball,
                    direction,
                    duration,
                    speed,
                    foot: if left { Foot::Left } else { Foot::Right },
                },
                dt,
            )
        })
}

#[test]
fn request_reader() {
    let model = RobotModel::nao(NaoVersion::V6);
    let params = KickParams::default();
    let planner = planner_params(&model, &params).unwrap();
    run_reader(
        "request",
        "through the engine",
        &request_args(),
        |(args, dt), t| {
            if let Err(e) = check_dt(dt) {
                return t.refused(&format!("{e:#}"));
            }
            let request = match args.request() {
                Ok(r) => r,
                Err(e) => return t.refused(&format!("{e:#}")),
            };
            match plan(&request, &planner) {
                Err(e) => t.refused(&e.to_string())?,
                Ok(p) => {
                    t.accepted += 1;
                    // Bounded samples in the fuzz: the finest intervals only on short plans.
                    let dt = if dt < 0.005 { 0.01 } else { dt };
                    let doc = plan_json(&p, &[], dt).unwrap();
                    let nulls = null_paths(&doc);
                    prop_assert!(nulls.is_empty(), "non-finite at {nulls:?} for {args:?}");
                    // Every 20th accepted request through the engine too: its checks, the search
                    // for a nearby executable kick, the peak joint speed.
                    if t.accepted % 20 == 0 {
                        t.deep += 1;
                        match plan_kick(&model, &params, &request) {
                            Err(e) => {
                                let m = e.to_string();
                                prop_assert!(m.chars().count() <= 300, "{m}");
                            }
                            Ok(x) => {
                                let doc = plan_json(&x.plan, &x.adaptations, 0.01).unwrap();
                                prop_assert!(null_paths(&doc).is_empty(), "{args:?}");
                                prop_assert!(x.peak_joint_speed.ratio.is_finite());
                            }
                        }
                    }
                }
            }
            Ok(())
        },
    );
}

#[test]
fn parameter_file_reader() {
    let model = RobotModel::nao(NaoVersion::V6);
    let defaults = serde_json::to_value(KickParams::default()).unwrap();
    run_reader(
        "params",
        "planned the default kick",
        &mutated_text(defaults, 4),
        |text, t| {
            match parse_params(&text, NaoVersion::V6) {
                Err(e) => t.refused(&format!("{e:#}"))?,
                Ok(params) => {
                    t.accepted += 1;
                    prop_assert!(params.validate().is_ok());
                    if t.accepted % 20 == 0 {
                        t.deep += 1;
                        match plan_kick(&model, &params, &KickRequest::default()) {
                            Err(e) => {
                                let m = e.to_string();
                                prop_assert!(m.chars().count() <= 300, "{m}");
                            }
                            Ok(x) => {
                                let doc = plan_json(&x.plan, &x.adaptations, 0.01).unwrap();
                                prop_assert!(null_paths(&doc).is_empty());
                            }
                        }
                    }
                }
            }
            Ok(())
        },
    );
}

#[test]
fn joint_state_reader() {
    let mut state = serde_json::json!({"support": "left", "q": {}, "qd": {}, "qdd": {}});
    for (i, j) in kick_core::robot::JointId::ALL.iter().enumerate() {
        if *j == kick_core::robot::JointId::RHipYawPitch {
            continue;
        }
        let x = f64::from(u8::try_from(i).unwrap()) * 0.01;
        state["q"][j.name()] = serde_json::json!(x);
        state["qd"][j.name()] = serde_json::json!(-x);
        state["qdd"][j.name()] = serde_json::json!(2.0 * x);
    }
    let base = serde_json::json!([state.clone(), state]);
    run_reader("zmp", "evaluated", &mutated_text(base, 4), |text, t| {
        match evaluate(&text, NaoVersion::V6) {
            Err(e) => t.refused(&format!("{e:#}"))?,
            Ok(doc) => {
                t.accepted += 1;
                t.deep += 1;
                let states = doc.as_array().cloned().unwrap_or_else(|| vec![doc.clone()]);
                for s in &states {
                    let nulls = null_paths(s);
                    if s["zmp"].is_null() {
                        prop_assert!(s["zmp_absent"].is_string());
                        prop_assert_eq!(
                            nulls,
                            vec!["d_zmp_d_q", "d_zmp_d_qd", "d_zmp_d_qdd", "zmp"]
                        );
                    } else {
                        prop_assert!(nulls.is_empty(), "non-finite at {nulls:?}");
                    }
                }
            }
        }
        Ok(())
    });
}
