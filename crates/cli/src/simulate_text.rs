//! The text summary of `kick simulate`: the verdict, the plan's adaptations and limits, the physics
//! plant's verdicts and the phases, one line each.

use kick_core::engine::{Adaptation, Phase, PhaseEnd, PhaseRecord};
use kick_core::sim::SimSummary;
use kick_core::sim::world::PhysicsSummary;

/// The phase log, a line each.
fn phases_text(phases: &[PhaseRecord]) -> Vec<String> {
    phases
        .iter()
        .map(|p| {
            let end = match p.end {
                PhaseEnd::Duration => "duration: its planned length",
                PhaseEnd::Balanced => "balanced: the ZMP settled at its target",
                PhaseEnd::Timeout if p.phase == Phase::LowerFoot => {
                    "timeout: no touchdown felt in time"
                }
                PhaseEnd::Timeout => "timeout: the ZMP did not settle within settle_timeout",
                PhaseEnd::Touchdown => "touchdown: the kick foot's sensors felt the ground",
            };
            format!(
                "{:<17} {:>6.3} s  (ended by {end})",
                p.phase.name(),
                p.duration
            )
        })
        .collect()
}

/// The physics verdicts as lines of text.
fn physics_lines(p: &PhysicsSummary) -> Vec<String> {
    let at = |t: Option<f64>| t.map_or(String::new(), |t| format!(" at t = {t:.3} s"));
    let mut v = vec![
        format!(
            "plant: physics (rapier; {} substeps of {:.1} ms; head and arms {}; every verdict \
             at every substep)",
            p.substeps,
            p.substep * 1e3,
            if p.upper_body_articulated {
                "articulated"
            } else {
                "welded to the torso"
            }
        ),
        format!(
            "fell: {}",
            if p.fell {
                format!("YES{}", at(p.fall_time))
            } else {
                "no".to_owned()
            }
        ),
        format!(
            "support sole: {} (largest tilt {:.1}°, slip {:.1} mm, turn {:.1}°)",
            if p.support_sole_lifted {
                format!("LIFTED{}", at(p.lift_time))
            } else {
                "stayed flat".to_owned()
            },
            p.max_support_sole_tilt.to_degrees(),
            p.max_support_sole_slip * 1e3,
            p.max_support_sole_yaw.to_degrees()
        ),
        format!(
            "min CoP margin (measured): {:.1} mm at t = {:.3} s{}",
            p.min_cop_margin * 1e3,
            p.min_cop_margin_time,
            match p.vertical_force_vanished {
                Some(t) => format!(
                    " — the ground force VANISHED (first at t = {t:.3} s: the ground carried \
                     less than 1 % of the weight, the robot bounced or jumped off it); such \
                     substeps have no centre of pressure and count as the support polygon's \
                     size outside it"
                ),
                None => String::new(),
            }
        ),
        match p.kick_foot_load_at_lift_off {
            Some(load) => format!(
                "kick-foot load at lift-off: {load:.1} N ({:.0} % of the weight)",
                100.0 * load / p.weight
            ),
            None => "kick-foot load at lift-off: — (the engine never began lifting it before \
                     the robot fell)"
                .to_owned(),
        },
        format!(
            "min foot clearance: {:.1} mm at t = {:.3} s{}",
            p.min_foot_clearance * 1e3,
            p.min_foot_clearance_time,
            if p.min_foot_clearance < 0.0 {
                " (the feet touched)"
            } else {
                ""
            }
        ),
        format!(
            "kick foot: {}; touched the ground again during the swing: {}",
            match (p.kick_foot_lift_start, p.kick_foot_off_ground_time) {
                (Some(start), Some(off)) => format!(
                    "off the ground at t = {off:.3} s, {:.0} ms after the engine began lifting it",
                    (off - start) * 1e3
                ),
                (Some(_), None) => "NEVER left the ground".to_owned(),
                (None, _) => "not lifted (the kick did not get that far)".to_owned(),
            },
            match (p.kick_foot_ground_contact, p.kick_foot_ground_contact_time) {
                (true, Some(at)) => format!("YES, at t = {at:.3} s, after rising clear of it"),
                (true, None) => "YES".to_owned(),
                (false, _) => "no".to_owned(),
            }
        ),
        format!(
            "peak torque: {:.2} × the effort limit ({} at t = {:.3} s); peak speed {:.2} × the \
             no-load speed",
            p.peak_torque_ratio,
            p.peak_torque_joint.name(),
            p.peak_torque_time,
            p.peak_velocity_ratio
        ),
        format!(
            "servo tracking: at most {:.1}° behind its target ({} at t = {:.3} s){}",
            p.max_tracking_error.to_degrees(),
            p.max_tracking_error_joint.name(),
            p.max_tracking_error_time,
            if p.max_tracking_error_saturated {
                " — its servo saturated (full torque): the joint could not follow its command"
            } else {
                ""
            }
        ),
    ];
    v.push(match &p.ball {
        Some(b) => format!(
            "ball: touched at t = {:.3} s, launched at {:.2} m/s toward {:.1}° (error {:+.1}°), \
             {} at ({:.3}, {:.3}) m, {:.2} m from its start",
            b.contact_time,
            b.launch_speed,
            b.launch_direction,
            b.direction_error,
            if b.stopped { "rests" } else { "still rolling" },
            b.rest_position[0],
            b.rest_position[1],
            b.distance
        ),
        None => "ball: not touched".to_owned(),
    });
    if let Some(b) = p.ball.as_ref().filter(|b| b.touches > 1) {
        v.push(format!(
            "ball: the foot touched it {} times (it caught up with the ball it had launched); \
             it left the foot for the last time at {:.2} m/s toward {:.1}°",
            b.touches, b.last_launch_speed, b.last_launch_direction
        ));
    }
    v
}

/// The summary as lines of text (one column).
pub(crate) fn summary_lines(s: &SimSummary) -> Vec<String> {
    let mut v = vec![
        format!("controller: {}", s.controller.name()),
        format!(
            "balanced: {}",
            match (&s.physics, s.balanced) {
                (_, true) => "yes".to_owned(),
                (Some(p), false) if p.fell => "NO — the robot fell".to_owned(),
                (Some(p), false) if p.support_sole_lifted => {
                    "NO — the support sole lifted".to_owned()
                }
                (Some(p), false) => match p.vertical_force_vanished {
                    Some(t) => format!(
                        "NO — the ground force vanished at t = {t:.3} s (the robot bounced or \
                         jumped off the ground)"
                    ),
                    None => "NO — the centre of pressure left the support polygon".to_owned(),
                },
                (None, false) => match s.vertical_force_vanished {
                    Some(t) => format!(
                        "NO — the vertical ground force vanished at t = {t:.3} s (the motion \
                         would pull the support foot off the ground)"
                    ),
                    None => "NO — the true ZMP left the support polygon".to_owned(),
                },
            }
        ),
        format!(
            "motion cycles: {} at t = 0 … {:.3} s",
            s.cycles, s.total_time
        ),
        format!(
            "kick-foot speed at first touch of the ball: {:.3} m/s (planned {:.3} m/s){}",
            s.contact_speed,
            s.planned_contact_speed,
            s.contact_time.map_or(
                " — the foot did not touch the ball".to_owned(),
                |t| format!(" at t = {t:.3} s")
            )
        ),
        if s.adaptations.iter().any(Adaptation::changes_request) {
            format!(
                "adapted: {}",
                s.adaptations
                    .iter()
                    .filter(|a| a.changes_request())
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join("; ")
            )
        } else {
            "adapted: no (the request as given)".to_owned()
        },
        if s.speed_reduced {
            format!(
                "speed: requested {:.3} m/s, reduced to {:.3} m/s",
                s.requested_speed, s.speed
            )
        } else {
            format!("speed: {:.3} m/s (as requested)", s.speed)
        },
        format!(
            "clamped cycles (IK or joint limits): {}{}",
            s.clamped_cycles,
            if s.joints_at_limit.is_empty() {
                String::new()
            } else {
                format!(
                    " — held at a limit: {}",
                    s.joints_at_limit
                        .iter()
                        .map(|a| format!(
                            "{} {} cycles, t {:.2}–{:.2} s",
                            a.joint.name(),
                            a.cycles,
                            a.first,
                            a.last
                        ))
                        .collect::<Vec<_>>()
                        .join("; ")
                )
            }
        ),
        format!(
            "kick sole in the air (commanded): tilted at most {:.1}° from flat (t = {:.3} s){}",
            s.max_kick_sole_tilt.to_degrees(),
            s.max_kick_sole_tilt_time,
            s.adaptations
                .iter()
                .find(|a| matches!(a, Adaptation::AnkleHeldAtLimit { .. }))
                .map_or(String::new(), |a| format!("; planned: {a}"))
        ),
        format!(
            "peak commanded joint speed: {:.2} × the velocity limit ({} at t = {:.3} s)",
            s.peak_command_velocity_ratio,
            s.peak_command_velocity_joint.name(),
            s.peak_command_velocity_time
        ),
    ];
    // The ZMP of inverse dynamics assumes a support sole welded to the floor: the servo plant's
    // verdict; on the physics plant the measured centre of pressure takes its place (below).
    if s.physics.is_none() {
        v.splice(
            2..2,
            [
                format!(
                    "min ZMP margin: {:.1} mm at t = {:.3} s (checked every {:.1} ms{}); min \
                     vertical ground force {:.1} N",
                    s.min_margin * 1e3,
                    s.min_margin_time,
                    s.margin_interval * 1e3,
                    if s.vertical_force_vanished.is_some() {
                        ", where the ground carried at least 1 % of the weight"
                    } else {
                        ""
                    },
                    s.min_vertical_force
                ),
                format!(
                    "ZMP tracking error: RMS {:.1} mm, max {:.1} mm",
                    s.rms_tracking_error * 1e3,
                    s.max_tracking_error * 1e3
                ),
            ],
        );
        v.push(format!(
            "max |vertical moment|: {:.3} N·m",
            s.max_vertical_moment
        ));
    }
    match &s.physics {
        Some(p) => v.extend(physics_lines(p)),
        None => v.push(
            "plant: servo (the support sole welded to the floor; physics not checked: no falls, \
             slips, torque limits, foot collisions or ball — run with --plant physics)"
                .to_owned(),
        ),
    }
    v.push("phases:".to_owned());
    v.extend(phases_text(&s.phases).into_iter().map(|l| format!("  {l}")));
    v
}
