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
use kick_core::fuzz::{mutated_text, null_paths, number};
use kick_core::robot::{NaoVersion, RobotModel};
use kick_core::{Foot, KickRequest, plan};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::time::{Duration, Instant};

/// Cases per reader: `KICK_FUZZ_CASES`, 300 by default.
fn cases() -> u32 {
    std::env::var("KICK_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300)
}

/// The slowest a single case may be (a hang is anything longer).
const SLOWEST: Duration = Duration::from_secs(5);

/// Tallies of one reader's run.
#[derive(Default)]
struct Tally {
    cases: u64,
    accepted: u64,
    refused: u64,
    deep: u64,
    longest_message: usize,
    slowest: Duration,
}

impl Tally {
    fn refused(&mut self, message: &str) -> Result<(), TestCaseError> {
        self.refused += 1;
        let n = message.chars().count();
        self.longest_message = self.longest_message.max(n);
        prop_assert!(n <= 300, "{n} characters: {message}");
        prop_assert!(!message.is_empty());
        Ok(())
    }

    fn report(&self, reader: &str) {
        eprintln!(
            "fuzz {reader}: {} cases, {} accepted, {} refused, {} run through the engine; \
             0 panics, 0 non-finite outputs; longest message {} characters, slowest case {:.1} ms",
            self.cases,
            self.accepted,
            self.refused,
            self.deep,
            self.longest_message,
            self.slowest.as_secs_f64() * 1e3
        );
    }
}

fn run<S: Strategy>(
    reader: &str,
    strategy: &S,
    case: impl Fn(S::Value, &mut Tally) -> Result<(), TestCaseError>,
) where
    S::Value: std::fmt::Debug,
{
    // A fixed seed (`KICK_FUZZ_SEED`, 1 by default): a run's tallies can be reproduced.
    let seed = std::env::var("KICK_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(seed),
        ..Config::default()
    });
    let tally = std::cell::RefCell::new(Tally::default());
    let result = runner.run(strategy, |input| {
        let started = Instant::now();
        let mut t = tally.borrow_mut();
        t.cases += 1;
        case(input, &mut t)?;
        let took = started.elapsed();
        t.slowest = t.slowest.max(took);
        prop_assert!(took < SLOWEST, "a case took {took:?}");
        Ok(())
    });
    tally.borrow().report(reader);
    if let Err(e) = result {
        panic!("{reader}: {e}");
    }
}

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
    run("request", &request_args(), |(args, dt), t| {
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
    });
}

#[test]
fn parameter_file_reader() {
    let model = RobotModel::nao(NaoVersion::V6);
    let defaults = serde_json::to_value(KickParams::default()).unwrap();
    run("params", &mutated_text(defaults, 4), |text, t| {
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
    });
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
    run("zmp", &mutated_text(base, 4), |text, t| {
        match evaluate(&text, NaoVersion::V6) {
            Err(e) => t.refused(&format!("{e:#}"))?,
            Ok(doc) => {
                t.accepted += 1;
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
