//! The kinematic preview of a plan, shown when the engine refuses to simulate it.

use super::{
    GRAVITY, PREVIEW_DT, PREVIEW_LOWER, PREVIEW_REST, PREVIEW_SHIFT, Phase, RobotSetup, RunSample,
    RunSource, SimulatedKick,
};
use kick_core::KickPlan;
use kick_core::robot::{IkMode, KinematicsData, Pose, forward_kinematics, stance_ik};
use nalgebra::{Translation3, Vector3};

/// Quintic smoothstep 10s³ − 15s⁴ + 6s⁵ on [0, 1] (zero velocity and acceleration at both ends).
fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

/// Derivative of [`smoothstep`] with respect to s.
fn smoothstep_rate(s: f64) -> f64 {
    if (0.0..=1.0).contains(&s) {
        30.0 * s * s * (1.0 - s) * (1.0 - s)
    } else {
        0.0
    }
}

/// The kinematic preview of `plan` (module documentation): rest, shift to the lean, the kick-foot
/// spline, lowering r5 → r0, shift back, rest; every [`PREVIEW_DT`].
#[must_use]
pub fn kinematic_preview(setup: &RobotSetup, plan: &KickPlan) -> SimulatedKick {
    let model = &setup.model;
    let support = plan.request.kick_foot.other();
    let stand_torso = setup.stand.support_from_torso(support);
    let lean_torso = setup.lean_over(support).support_from_torso(support);
    let r0 = plan.reference_points[0];
    let r5 = plan.reference_points[5];
    let kick_t = plan.duration();

    let mut t0 = 0.0;
    let mut phases = Vec::with_capacity(6);
    for (name, length) in [
        ("stand", PREVIEW_REST),
        ("shift weight onto the support foot", PREVIEW_SHIFT),
        ("kick-foot trajectory", kick_t),
        ("lower the kick foot", PREVIEW_LOWER),
        ("shift weight back", PREVIEW_SHIFT),
        ("stand", PREVIEW_REST),
    ] {
        phases.push(Phase {
            name,
            start: t0,
            end: t0 + length,
        });
        t0 += length;
    }
    let total = t0;
    let kick_start = phases[2].start;

    // Truncation intended: a small positive count.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (total / PREVIEW_DT).round().max(1.0) as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut data = KinematicsData::new();
    for k in 0..=steps {
        let t = (k as f64 * PREVIEW_DT).min(total);
        // Torso shift fraction and kick-foot sole origin (+ speed) at t.
        let (shift, kick_sole, foot_speed) = if t < phases[1].start {
            (0.0, r0, 0.0)
        } else if t < phases[2].start {
            let s = (t - phases[1].start) / PREVIEW_SHIFT;
            (smoothstep(s), r0, 0.0)
        } else if t < phases[3].start {
            let p = plan.evaluate(t - kick_start);
            (1.0, p.position, p.velocity.norm())
        } else if t < phases[4].start {
            let s = (t - phases[3].start) / PREVIEW_LOWER;
            let p = r5 + (r0 - r5) * smoothstep(s);
            let v = (r0 - r5).norm() * smoothstep_rate(s) / PREVIEW_LOWER;
            (1.0, p, v)
        } else {
            let s = (t - phases[4].start) / PREVIEW_SHIFT;
            (1.0 - smoothstep(s), r0, 0.0)
        };
        let translation = stand_torso.translation.vector
            + (lean_torso.translation.vector - stand_torso.translation.vector) * shift;
        let support_from_torso =
            Pose::from_parts(Translation3::from(translation), lean_torso.rotation);
        let support_from_kick_sole = Pose::from_parts(
            Translation3::from(kick_sole),
            nalgebra::Rotation3::identity(),
        );
        let mut q = setup.stand.q;
        let solution = stance_ik(
            model,
            support,
            &support_from_torso,
            &support_from_kick_sole,
            IkMode::Clamp,
        );
        // Clamp mode fails only for non-finite targets, which a valid plan does not produce;
        // keep the previous legs then.
        let ik_clamped = if let Ok(solution) = solution {
            solution.write(&mut q);
            solution.clamped()
        } else {
            if let Some(prev) = samples.last() {
                let prev: &RunSample = prev;
                q = prev.q;
            }
            true
        };
        forward_kinematics(model, &q, &mut data);
        let com = data.com_in_support(model, support);
        samples.push(RunSample {
            t,
            q,
            com,
            zmp: com.xy(),
            zmp_cart_table: com.xy(),
            zmp_est: None,
            zmp_ref: None,
            kick_sole,
            foot_speed,
            ik_clamped,
            double_support: t < phases[2].start || t >= phases[4].start,
            world: None,
        });
    }
    cart_table_zmp(&mut samples);
    let single = model.support_polygon_of(support);
    let mut both = single.clone();
    both.extend(
        model
            .support_polygon_of(support.other())
            .iter()
            .map(|p| p + r0.xy()),
    );
    SimulatedKick {
        source: RunSource::KinematicPreview,
        plant: None,
        digest: None,
        physics: None,
        ball_path: Vec::new(),
        note: None,
        support,
        samples,
        phases,
        kick_start,
        single_support_polygon: single,
        double_support_polygon: kick_core::geometry::convex_hull(&both),
        joints_at_limit: Vec::new(),
    }
}

/// Fills `zmp_cart_table` = c_xy − (c_z/g)·c̈_xy with c̈ by central second differences of the COM
/// (one-sided at the ends, where the preview is at rest).
fn cart_table_zmp(samples: &mut [RunSample]) {
    let n = samples.len();
    if n < 3 {
        return;
    }
    let coms: Vec<Vector3<f64>> = samples.iter().map(|s| s.com).collect();
    for i in 0..n {
        let j = i.clamp(1, n - 2);
        let h0 = samples[j].t - samples[j - 1].t;
        let h1 = samples[j + 1].t - samples[j].t;
        if !(h0 > 0.0 && h1 > 0.0) {
            continue;
        }
        // Non-uniform second difference (the last step may be shorter).
        let acc = 2.0 * ((coms[j + 1] - coms[j]) / h1 - (coms[j] - coms[j - 1]) / h0) / (h0 + h1);
        let c = coms[i];
        samples[i].zmp_cart_table = c.xy() - acc.xy() * (c.z / GRAVITY);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::robot::Joints;
    use kick_core::robot::posture::lean_target;
    use kick_core::{Foot, KickRequest, PlannerParams, plan};
    use nalgebra::Vector2;

    fn preview(request: &KickRequest) -> SimulatedKick {
        let setup = RobotSetup::nao_v6().unwrap();
        let plan = plan(request, &PlannerParams::default()).unwrap();
        kinematic_preview(&setup, &plan)
    }

    #[test]
    fn preview_follows_the_plan_and_leans_over_the_support_foot() {
        // A ball in front of the gap between the feet (the default before the kicks were made
        // executable): its strike-out folds the kick ankle against its limit.
        let request = KickRequest {
            ball: Vector2::new(0.17, -0.05),
            ..KickRequest::default()
        };
        let run = preview(&request);
        let setup = RobotSetup::nao_v6().unwrap();
        let plan = plan(&request, &PlannerParams::default()).unwrap();
        assert_eq!(run.source, RunSource::KinematicPreview);
        assert_eq!(run.support, Foot::Left);
        // The default swing-back asks for more ankle pitch than the NAO has with a flat foot
        // (about −83° against the −68° limit), so the IK clamps there — around the strike-out
        // point r₁, from the strike-out into the approach — and only there.
        let (first, last) = run.clamped_span().unwrap();
        let strike_out = plan.spline.breakpoints()[1] + run.kick_start;
        assert!(
            first > run.kick_start + 0.5 * (strike_out - run.kick_start),
            "{first}"
        );
        assert!(
            last < plan.spline.breakpoints()[2] + run.kick_start,
            "{last}"
        );
        // At rest the static and the cart-table ZMP agree with the stand COM.
        let first = &run.samples[0];
        assert!((first.zmp - first.zmp_cart_table).norm() < 1e-9);
        // During the kick the COM stays at the lean target over the support foot, and FK of the
        // solved legs puts the kick sole on the spline.
        let mut data = KinematicsData::new();
        let target = lean_target(Foot::Left);
        let kick = |s: &&RunSample| s.t > run.kick_start && s.t < run.kick_start + plan.duration();
        assert!(
            run.samples
                .iter()
                .filter(kick)
                .filter(|s| !s.ik_clamped)
                .count()
                > 70
        );
        for s in run.samples.iter().filter(kick).filter(|s| !s.ik_clamped) {
            forward_kinematics(&setup.model, &s.q, &mut data);
            let sole = data.support_from_torso(&setup.model, Foot::Left)
                * data.torso_from_sole(&setup.model, Foot::Right);
            let expected = plan.evaluate(s.t - run.kick_start).position;
            assert!(
                (sole.translation.vector - expected).norm() < 1e-9,
                "t = {}",
                s.t
            );
            assert!((s.kick_sole - expected).norm() < 1e-12);
            // The swinging leg moves the COM a little, the torso is held.
            assert!((s.com.xy() - target).norm() < 0.03, "{}", s.com);
        }
        // The motion starts and ends in the stand: zero cart-table correction there.
        let last = run.samples.last().unwrap();
        assert!((last.zmp - last.zmp_cart_table).norm() < 1e-6);
        assert!((run.duration() - run.phases.last().unwrap().end).abs() < 1e-9);
    }

    #[test]
    fn cart_table_zmp_is_exact_for_a_parabola() {
        // c_x(t) = t², c_z = 0.25 → c̈_x = 2, p_x = t² − 0.25·2/g.
        let mut samples: Vec<RunSample> = (0..10)
            .map(|k| {
                let t = f64::from(k) * 0.01;
                RunSample {
                    t,
                    q: Joints::ZERO,
                    com: Vector3::new(t * t, 0.0, 0.25),
                    zmp: Vector2::zeros(),
                    zmp_cart_table: Vector2::zeros(),
                    zmp_est: None,
                    zmp_ref: None,
                    kick_sole: Vector3::zeros(),
                    foot_speed: 0.0,
                    ik_clamped: false,
                    double_support: true,
                    world: None,
                }
            })
            .collect();
        cart_table_zmp(&mut samples);
        for s in &samples {
            let expected = s.t * s.t - 0.25 * 2.0 / GRAVITY;
            assert!((s.zmp_cart_table.x - expected).abs() < 1e-9);
        }
    }

    #[test]
    fn left_kick_is_the_mirror_image() {
        let right = preview(&KickRequest::default());
        let left = preview(&KickRequest::default().mirrored());
        assert_eq!(left.support, Foot::Right);
        // The V6 head's COM is 1.46 mm off the mid-plane, so the robot is not exactly symmetric:
        // the COMs agree to a fraction of a millimetre, the kick feet exactly.
        assert_eq!(right.samples.len(), left.samples.len());
        for (a, b) in right.samples.iter().zip(&left.samples) {
            assert!((a.com.x - b.com.x).abs() < 5e-4 && (a.com.y + b.com.y).abs() < 5e-4);
            assert!((a.kick_sole.x - b.kick_sole.x).abs() < 1e-12);
            assert!((a.kick_sole.y + b.kick_sole.y).abs() < 1e-12);
        }
    }

    #[test]
    fn exports_have_a_row_per_sample() {
        let run = preview(&KickRequest::default());
        let csv = run.to_csv();
        let rows = csv.lines().filter(|l| !l.starts_with('#')).count();
        assert_eq!(rows, run.samples.len() + 1);
        assert!(csv.contains("LHipYawPitch"));
        let json: serde_json::Value = serde_json::from_str(&run.to_json()).unwrap();
        assert_eq!(json["samples"].as_array().unwrap().len(), run.samples.len());
        assert_eq!(json["units"]["q"], "rad");
        assert_eq!(json["units"]["t"], "s");
        assert!(csv.contains(",com_x_m,") && csv.contains("t_s,"));
    }
}
