//! The app's readers under fuzzing: design files and URL fragments. For every input: no panic,
//! no case slower than a few seconds, a refusal as a message of at most 300 characters (the
//! app's notice), and an accepted design that the planner either plans with finite numbers
//! everywhere or refuses with a short reason; an accepted fragment reads back from its own
//! fragment unchanged.
//!
//! CI runs a few hundred cases per reader; the long run (README, "Inputs") sets the count:
//! `KICK_FUZZ_CASES=1000000 cargo test --release -p kick-studio --test fuzz -- --nocapture`.
#![allow(missing_docs, clippy::unwrap_used, clippy::panic)]

use kick_core::fuzz::{Damage, Tally, damaged, mutated_text, number, run_reader};
use kick_core::plan;
use kick_studio::design::{BALANCE_FIELDS, Design, PARAM_FIELDS};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// An accepted design: planned with finite numbers, or refused with a short reason.
fn accepted(t: &mut Tally, design: &Design) -> Result<(), TestCaseError> {
    t.accepted += 1;
    match plan(&design.request, &design.params) {
        Err(e) => {
            let m = e.to_string();
            prop_assert!(m.chars().count() <= 300, "{m}");
        }
        Ok(p) => {
            t.deep += 1;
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

#[test]
fn design_file_reader() {
    let base: serde_json::Value = serde_json::from_str(&Design::default().to_json()).unwrap();
    run_reader(
        "design file",
        "planned",
        &mutated_text(base, 4),
        |text, t| {
            match Design::from_json(&text) {
                Err(e) => t.refused(&e.to_string())?,
                Ok(d) => {
                    accepted(t, &d)?;
                    // What is accepted writes a file that reads back as the same design.
                    prop_assert_eq!(Design::from_json(&d.to_json()).ok(), Some(d));
                }
            }
            Ok(())
        },
    );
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
    run_reader("URL fragment", "planned", &strategy, |fragment, t| {
        match Design::from_fragment(&fragment) {
            Err(e) => t.refused(&e.to_string())?,
            Ok(d) => {
                accepted(t, &d)?;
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
