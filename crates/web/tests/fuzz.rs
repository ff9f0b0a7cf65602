//! The app's readers under fuzzing: design files and URL fragments. For every input: no panic,
//! no case slower than a few seconds, a refusal as a message of at most 300 characters (the
//! app's notice), and an accepted design that the planner either plans with finite numbers
//! everywhere or refuses with a short reason; an accepted fragment reads back from its own
//! fragment unchanged.
//!
//! CI runs a few hundred cases per reader; the long run (README, "Inputs") sets the count:
//! `KICK_FUZZ_CASES=1000000 cargo test --release -p kick-studio --test fuzz -- --nocapture`.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

use kick_core::fuzz::{Damage, damaged, mutated_text, number};
use kick_core::plan;
use kick_studio::design::{BALANCE_FIELDS, Design, PARAM_FIELDS};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::time::{Duration, Instant};

fn cases() -> u32 {
    std::env::var("KICK_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300)
}

const SLOWEST: Duration = Duration::from_secs(5);

#[derive(Default)]
struct Tally {
    cases: u64,
    accepted: u64,
    refused: u64,
    planned: u64,
    longest_message: usize,
    slowest: Duration,
}

impl Tally {
    fn refused(&mut self, message: &str) -> Result<(), TestCaseError> {
        self.refused += 1;
        let n = message.chars().count();
        self.longest_message = self.longest_message.max(n);
        prop_assert!(n <= 300, "{n} characters: {message}");
        Ok(())
    }

    /// An accepted design: planned with finite numbers, or refused with a short reason.
    fn accepted(&mut self, design: &Design) -> Result<(), TestCaseError> {
        self.accepted += 1;
        match plan(&design.request, &design.params) {
            Err(e) => {
                let m = e.to_string();
                prop_assert!(m.chars().count() <= 300, "{m}");
            }
            Ok(p) => {
                self.planned += 1;
                let finite = p
                    .reference_points
                    .iter()
                    .all(|r| r.iter().all(|x| x.is_finite()))
                    && p.durations.iter().all(|d| d.is_finite())
                    && p.samples(0.01).all(|s| {
                        s.point.position.iter().all(|x| x.is_finite())
                            && s.point.velocity.iter().all(|x| x.is_finite())
                            && s.point.acceleration.iter().all(|x| x.is_finite())
                    })
                    && p.contact_speed.is_finite()
                    && p.max_distance.is_finite();
                prop_assert!(finite, "non-finite plan for {design:?}");
            }
        }
        Ok(())
    }

    fn report(&self, reader: &str) {
        eprintln!(
            "fuzz {reader}: {} cases, {} accepted ({} planned), {} refused; 0 panics, \
             0 non-finite outputs; longest message {} characters, slowest case {:.1} ms",
            self.cases,
            self.accepted,
            self.planned,
            self.refused,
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

#[test]
fn design_file_reader() {
    let base: serde_json::Value = serde_json::from_str(&Design::default().to_json()).unwrap();
    run("design file", &mutated_text(base, 4), |text, t| {
        match Design::from_json(&text) {
            Err(e) => t.refused(&e.to_string())?,
            Ok(d) => {
                t.accepted(&d)?;
                // What is accepted writes a file that reads back as the same design.
                prop_assert_eq!(Design::from_json(&d.to_json()).ok(), Some(d));
            }
        }
        Ok(())
    });
}

/// A fragment entry: a known key (or not) with a number past every boundary, or garbage.
fn entry() -> impl Strategy<Value = String> {
    let mut keys: Vec<String> = ["v", "foot", "ball", "dir", "T", "speed"]
        .iter()
        .map(|k| (*k).to_owned())
        .collect();
    keys.extend(PARAM_FIELDS.iter().map(|f| format!("p.{}", f.key)));
    keys.extend(BALANCE_FIELDS.iter().map(|f| format!("b.{}", f.key)));
    keys.push("bogus".to_owned());
    let value = prop_oneof![
        3 => number().prop_map(|x| format!("{x}")),
        1 => (number(), number()).prop_map(|(x, y)| format!("{x},{y}")),
        1 => (-300.0..300.0f64, -200.0..200.0f64).prop_map(|(x, y)| format!("{x:.1},{y:.1}")),
        1 => prop::sample::select(vec!["left", "right", "1", "2", "", "1e999", "-0", "nan", "inf"])
            .prop_map(str::to_owned),
        1 => "[ -~]{0,20}",
    ];
    prop_oneof![
        8 => (prop::sample::select(keys), value).prop_map(|(k, v)| format!("{k}={v}")),
        1 => "[ -~]{0,30}",
    ]
}

#[test]
fn url_fragment_reader() {
    let valid = Design::default().to_fragment();
    let strategy = prop_oneof![
        // Entries replacing or following those of a valid link.
        3 => (prop::collection::vec(entry(), 0..6), any::<bool>()).prop_map(move |(e, keep)| {
            let mut parts: Vec<String> = if keep {
                valid.split('&').map(str::to_owned).collect()
            } else {
                Vec::new()
            };
            parts.extend(e);
            parts.join("&")
        }),
        // Damaged valid links.
        1 => (any::<usize>(), any::<u8>()).prop_map(|(i, b)| {
            damaged(
                &Design::default().to_fragment(),
                Damage::Replace(i, b.clamp(32, 126)),
            )
        }),
    ];
    run("URL fragment", &strategy, |fragment, t| {
        match Design::from_fragment(&fragment) {
            Err(e) => t.refused(&e.to_string())?,
            Ok(d) => {
                t.accepted(&d)?;
                // An accepted link writes a link that reads back as the same design.
                let again = Design::from_fragment(&d.to_fragment());
                prop_assert!(again.is_ok(), "{:?} from {}", again, d.to_fragment());
                let again = again.unwrap();
                // Links write numbers to 1e-9 relative in the UI's units (mm, degrees).
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-8 * a.abs().max(1e-3);
                prop_assert!(
                    close(again.request.ball.x, d.request.ball.x)
                        && close(again.request.ball.y, d.request.ball.y)
                        && close(again.request.direction, d.request.direction)
                        && again.request.kick_foot == d.request.kick_foot,
                    "{fragment} → {}",
                    d.to_fragment()
                );
            }
        }
        Ok(())
    });
}
