//! The physics plant against MuJoCo, an engine nobody here wrote: the fixtures were made by
//! `scripts/fixtures/physics_mujoco.py`, which replays the joint targets of each of these kicks
//! (from this plant, closed loop with the engine) on the exported MJCF in MuJoCo 4.2.0, at a tenth
//! of the plant's 1 ms substep (MuJoCo's ball contact is not resolved at 1 ms). Regenerate
//! them after any change to the model, the servos or the contacts.
//!
//! What must agree, and does: whether the robot fell and whether the support sole lifted; the
//! centre of pressure through the weight shift (double support). What agrees only until the
//! first bifurcation: once the centre of pressure reaches a sole edge, which happens in every one
//! of these kicks, tiny differences of the two contact models decide whether and when the foot
//! rolls, and the open-loop replay diverges (ARCHITECTURE.md, "Physics"). The table of every
//! figure is printed (`cargo test -p kick-physics --test mujoco_agreement -- --nocapture`).
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

use kick_core::Foot;
use kick_core::engine::{ControllerKind, KickParams, Phase};
use kick_core::robot::model::RobotModel;
use kick_core::sim::Simulator;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;
use nalgebra::Vector2;
use serde_json::Value;

struct Comparison {
    name: String,
    fell: (bool, bool),
    lifted: (bool, bool),
    max_sole_tilt: (f64, f64),
    feet_touched: bool,
    lift_time: (f64, f64),
    shift_rms: f64,
    single_rms_before_lift: f64,
    single_rms_lagged: f64,
    direction: (f64, f64),
    speed: (f64, f64),
    distance: (f64, f64),
    touches: (u64, u64),
    last_speed: (f64, f64),
}

fn compare(case: &Value) -> Comparison {
    let foot: Foot = case["foot"].as_str().unwrap().parse().unwrap();
    let ball = case["ball"].as_array().unwrap();
    let request = KickRequest {
        ball: Vector2::new(ball[0].as_f64().unwrap(), ball[1].as_f64().unwrap()),
        direction: case["direction"].as_f64().unwrap().to_radians(),
        duration: case["duration"].as_f64().unwrap(),
        speed: case["speed"].as_f64().unwrap(),
        kick_foot: foot,
    };
    let params = KickParams {
        controller: case["controller"]
            .as_str()
            .unwrap()
            .parse::<ControllerKind>()
            .unwrap(),
        ..KickParams::default()
    };
    let model = RobotModel::nao_v6();
    let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    let sim = Simulator::with_plant(&model, &params, &request, plant)
        .unwrap()
        .run_to_end()
        .unwrap();
    let ours = sim.summary.physics.unwrap();
    let mj = &case["mujoco"];
    let lift = |t: &Value| t.as_f64().unwrap_or(f64::INFINITY);
    let first_lift = ours
        .lift_time
        .unwrap_or(f64::INFINITY)
        .min(lift(&mj["lift_time"]))
        .min(ours.ball.map_or(f64::INFINITY, |b| b.contact_time))
        .min(lift(&mj["ball"]["contact_time"]));
    // Centre of pressure at the cycles: MuJoCo's [t, x, y] against ours at the same t.
    // `single_lagged`: the error to the nearest of our samples up to one cycle earlier or later.
    let (mut shift, mut single, mut single_lagged) = ((0.0, 0usize), (0.0, 0usize), (0.0, 0usize));
    for row in mj["cop"].as_array().unwrap() {
        let r = row.as_array().unwrap();
        let (Some(t), Some(x), Some(y)) = (r[0].as_f64(), r[1].as_f64(), r[2].as_f64()) else {
            continue;
        };
        let Some(k) = sim.samples.iter().position(|s| (s.t - t).abs() < 1e-6) else {
            continue;
        };
        let s = &sim.samples[k];
        let Some(cop) = s.world.and_then(|w| w.cop) else {
            continue;
        };
        let e2 = (cop - Vector2::new(x, y)).norm_squared();
        if s.phase == Phase::ShiftToSupport {
            shift = (shift.0 + e2, shift.1 + 1);
        } else if !s.phase.double_support() && t < first_lift {
            single = (single.0 + e2, single.1 + 1);
            let lagged = sim.samples[k.saturating_sub(1)..(k + 2).min(sim.samples.len())]
                .iter()
                .filter_map(|s| s.world.and_then(|w| w.cop))
                .map(|c| (c - Vector2::new(x, y)).norm_squared())
                .fold(e2, f64::min);
            single_lagged = (single_lagged.0 + lagged, single_lagged.1 + 1);
        }
    }
    let rms = |(sum, n): (f64, usize)| (sum / n.max(1) as f64).sqrt();
    let ball = ours.ball.unwrap();
    let mj_ball = &mj["ball"];
    Comparison {
        name: case["name"].as_str().unwrap().to_owned(),
        fell: (ours.fell, mj["fell"].as_bool().unwrap()),
        lifted: (
            ours.support_sole_lifted,
            mj["support_sole_lifted"].as_bool().unwrap(),
        ),
        feet_touched: ours.min_foot_clearance < 0.0,
        max_sole_tilt: (
            ours.max_support_sole_tilt,
            mj["max_sole_tilt"].as_f64().unwrap(),
        ),
        lift_time: (
            ours.lift_time.unwrap_or(f64::NAN),
            mj["lift_time"].as_f64().unwrap_or(f64::NAN),
        ),
        shift_rms: rms(shift),
        single_rms_before_lift: rms(single),
        single_rms_lagged: rms(single_lagged),
        direction: (
            ball.launch_direction,
            mj_ball["launch_direction"].as_f64().unwrap(),
        ),
        speed: (ball.launch_speed, mj_ball["launch_speed"].as_f64().unwrap()),
        distance: (ball.distance, mj_ball["distance"].as_f64().unwrap()),
        touches: (ball.touches as u64, mj_ball["touches"].as_u64().unwrap()),
        last_speed: (
            ball.last_launch_speed,
            mj_ball["last_launch_speed"].as_f64().unwrap(),
        ),
    }
}

#[test]
fn the_physics_agrees_with_mujoco() {
    let fixtures: Value =
        serde_json::from_str(include_str!("fixtures/mujoco_agreement.json")).unwrap();
    let cases = fixtures["cases"].as_array().unwrap();
    assert!(cases.len() >= 7);
    let results: Vec<Comparison> = cases.iter().map(compare).collect();
    println!(
        "| kick | fell (rapier / MuJoCo) | sole lifted | largest sole tilt | feet touched | lift time, s | CoP RMS, weight shift | \
         CoP RMS, one foot before a lift or the ball (± 1 cycle) | launch direction | launch speed, m/s | foot touches | last launch speed, m/s | distance, m |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &results {
        println!(
            "| {} | {} / {} | {} / {} | {:.1}° / {:.1}° | {} | {:.3} / {:.3} | {:.1} mm | {:.1} mm ({:.1} mm) | {:.1}° / {:.1}° | \
             {:.2} / {:.2} | {} / {} | {:.2} / {:.2} | {:.2} / {:.2} |",
            c.name,
            c.fell.0,
            c.fell.1,
            c.lifted.0,
            c.lifted.1,
            c.max_sole_tilt.0.to_degrees(),
            c.max_sole_tilt.1.to_degrees(),
            if c.feet_touched { "yes" } else { "no" },
            c.lift_time.0,
            c.lift_time.1,
            c.shift_rms * 1e3,
            c.single_rms_before_lift * 1e3,
            c.single_rms_lagged * 1e3,
            c.direction.0,
            c.direction.1,
            c.speed.0,
            c.speed.1,
            c.touches.0,
            c.touches.1,
            c.last_speed.0,
            c.last_speed.1,
            c.distance.0,
            c.distance.1
        );
    }
    for c in &results {
        // Where the kick foot strikes the support foot, the engines' contacts between the two
        // rigid feet (velocity constraints here, soft penalties in MuJoCo) part: once both have
        // lifted the sole (neither calls the kick balanced), one robot may tip over while the
        // other recovers — as in the 80° kick at a ball before the gap until 2026-12-22
        // (ARCHITECTURE.md, "Physics").
        if c.feet_touched && c.lifted.0 && c.lifted.1 {
            continue;
        }
        assert_eq!(c.fell.0, c.fell.1, "{}: fell", c.name);
        // Whether the sole lifted is a threshold (a vertex 2 mm up or 2° of tilt) on a sole that
        // rocks on its edge in most kicks: where one engine crosses it and the other does not, both
        // must have seen a small rock (< 2°), not a tip.
        let rock = 2f64.to_radians();
        assert!(
            c.lifted.0 == c.lifted.1 || (c.max_sole_tilt.0 < rock && c.max_sole_tilt.1 < rock),
            "{}: support sole lifted {:?}, largest tilt {:?} rad",
            c.name,
            c.lifted,
            c.max_sole_tilt
        );
        // Through the weight shift the two CoPs part by rapier's discretisation at the plant's
        // 1 ms substeps: measured on the default kick against MuJoCo at 0.1 ms, 2.4 mm RMS (rapier
        // 1.5 mm to the kick side on average), 1.7 mm at 0.5 ms substeps, 1.1 mm at 0.2 ms.
        assert!(c.shift_rms < 0.003, "{}: CoP {} m", c.name, c.shift_rms);
        // On one foot the centre of pressure swings heel to toe within 0.1 s in these kicks, and
        // the two engines' servos differ in phase by up to a cycle there; compared with a cycle of
        // slack. Where the kick foot brushes the support foot, the two engines' contacts between
        // the feet (soft in MuJoCo, rigid in rapier) push the robot differently: only the verdicts
        // above are compared.
        if !c.feet_touched {
            assert!(
                c.single_rms_lagged < 0.025,
                "{}: CoP {} m",
                c.name,
                c.single_rms_lagged
            );
        }
    }
    // The ball is hit after the replays have begun to diverge in most of these kicks (the edge
    // events above), yet its launch agrees within the issue's bounds (README, "The physics
    // plant"); the kicks whose feet touch are left out (above).
    // A ball nudged slower than 0.3 m/s (the robot falling onto it) has no meaningful direction.
    let clean = || {
        results
            .iter()
            .filter(|c| !c.feet_touched && c.speed.0 >= 0.3 && c.speed.1 >= 0.3)
    };
    let mut dir: Vec<f64> = clean()
        .map(|c| (c.direction.0 - c.direction.1).abs())
        .collect();
    let mut speed: Vec<f64> = clean()
        .map(|c| (c.speed.0 - c.speed.1).abs() / c.speed.1.max(1e-3))
        .collect();
    assert!(dir.len() >= 5, "{} kicks without foot contact", dir.len());
    println!("{} kicks in the ball comparison", dir.len());
    dir.sort_by(f64::total_cmp);
    speed.sort_by(f64::total_cmp);
    let median = |v: &[f64]| 0.5 * (v[(v.len() - 1) / 2] + v[v.len() / 2]);
    println!(
        "median |Δ direction| {:.1}°, median |Δ speed| {:.0} %",
        median(&dir),
        100.0 * median(&speed)
    );
    assert!(median(&dir) < 2.0, "{dir:?}");
    // the 3° in every kick
    assert!(dir[dir.len() - 1] < 3.0, "{dir:?}");
    // The issue asks for 15 % per kick, which holds in every kick: MuJoCo, converged, launches the
    // ball 6–11 % faster (at 1 ms steps it launched the default kick's 20 % faster, README).
    assert!(
        speed.iter().all(|&e| e < 0.15),
        "launch speed parts by more than 15 %: {speed:?}"
    );
    // Distances within 25 % where both feet touch the ball once (a second touch here adds up to
    // 0.45 m/s and 55 %, README, "The physics plant").
    let once: Vec<f64> = clean()
        .filter(|c| c.touches == (1, 1))
        .map(|c| (c.distance.0 - c.distance.1).abs() / c.distance.1.max(1e-3))
        .collect();
    assert!(once.len() >= 5, "{once:?}");
    assert!(
        once.iter().all(|&e| e < 0.25),
        "distance parts by more than 25 % with one touch: {once:?}"
    );
}
