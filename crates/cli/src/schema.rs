//! `kick schema`: every field of every JSON output with its unit and meaning, and the fields
//! that may be absent (null) with the reason. A test runs the commands and checks that each
//! field they write is listed here and each field listed here is written, so the schema cannot
//! go stale.
//!
//! Conventions: SI units (m, s, rad, m/s, N, N·m); positions in the support-foot frame (origin on
//! the ground below the support ankle, x forward, y left, z up) unless a field says otherwise;
//! `[]` marks the elements of a list of lists or objects (a list of numbers, such as a position
//! [x, y, z], is one field), `<joint>` a key per joint (Aldebaran's names); names in
//! snake_case, and so are the values of `kind`, `phase`, `end`, `controller` and the feet.

use anyhow::Result;
use clap::Args;
use serde::Serialize;

/// One field of a JSON output.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Field {
    /// The command whose JSON holds it: "plan", "simulate", "zmp" or "error".
    pub output: &'static str,
    /// Its path, e.g. `summary.physics.min_cop_margin`.
    pub path: &'static str,
    /// Unit ("m", "s", "rad", "deg", "m/s", "N", "N·m", "1" for ratios and counts, "bool",
    /// "text").
    pub unit: &'static str,
    /// What it is.
    pub meaning: &'static str,
    /// When it is null, and why (empty: never null).
    pub null_when: &'static str,
}

const fn f(
    output: &'static str,
    path: &'static str,
    unit: &'static str,
    meaning: &'static str,
) -> Field {
    Field {
        output,
        path,
        unit,
        meaning,
        null_when: "",
    }
}

const fn nullable(
    output: &'static str,
    path: &'static str,
    unit: &'static str,
    meaning: &'static str,
    null_when: &'static str,
) -> Field {
    Field {
        output,
        path,
        unit,
        meaning,
        null_when,
    }
}

/// Every field of every JSON output.
pub const FIELDS: &[Field] = &[
    // --- errors (every command) ---
    f(
        "error",
        "error",
        "text",
        "why the input was refused (at most 300 characters)",
    ),
    f(
        "error",
        "kind",
        "text",
        "\"refused\" (exit status 1) or \"usage\" (exit status 2)",
    ),
    // --- kick plan --json ---
    f(
        "plan",
        "kick_foot",
        "text",
        "the kicking foot: \"left\" or \"right\"",
    ),
    f(
        "plan",
        "support_foot",
        "text",
        "the other foot; its sole frame is the frame of every position",
    ),
    f("plan", "ball", "m", "ball centre [x, y] as requested"),
    f(
        "plan",
        "direction",
        "rad",
        "kick direction as requested (−π … π, from +x towards +y)",
    ),
    f(
        "plan",
        "requested_speed",
        "m/s",
        "requested kick-foot speed v along the contact segment r2 → r3",
    ),
    f(
        "plan",
        "speed",
        "m/s",
        "speed v′ ≤ v planned with (lower if the foot had to stay within reach)",
    ),
    f(
        "plan",
        "speed_reduced",
        "bool",
        "whether speed < requested_speed",
    ),
    f(
        "plan",
        "duration",
        "s",
        "duration T of the kick-foot motion (Δ0 + … + Δ4)",
    ),
    f(
        "plan",
        "reference_points[]",
        "m",
        "r0 … r5 as [x, y, z] (kick-sole origin)",
    ),
    f(
        "plan",
        "durations",
        "s",
        "Δ0 … Δ4, the segment durations between the reference points",
    ),
    f(
        "plan",
        "knots",
        "s",
        "the clamped cubic B-spline's knot vector u0 … u9",
    ),
    f("plan", "de_boor_points[]", "m", "d0 … d7 as [x, y, z]"),
    f(
        "plan",
        "contact_point",
        "m",
        "the contour point that meets the ball, [x, y] in the kick sole's frame",
    ),
    f(
        "plan",
        "contact_parameter",
        "1",
        "its Bézier parameter s_bc ∈ [0, 1] along the foot contour",
    ),
    f(
        "plan",
        "ball_contact_origin",
        "m",
        "b: the kick-sole origin when the contact point is at the ball centre",
    ),
    f("plan", "hip", "m", "the kick leg's hip joint"),
    f(
        "plan",
        "reach_centre",
        "m",
        "centre of the sole's reach sphere (hip less the foot height)",
    ),
    f("plan", "reach_radius", "m", "d_max, the reach radius"),
    f(
        "plan",
        "max_distance",
        "m",
        "largest ankle–hip distance along the curve",
    ),
    f(
        "plan",
        "max_distance_time",
        "s",
        "when (time since the kick foot starts moving)",
    ),
    f(
        "plan",
        "contact_time",
        "s",
        "when the foot contour first touches the ball",
    ),
    f(
        "plan",
        "contact_speed",
        "m/s",
        "kick-foot speed ‖Ḃ‖ at that first touch (differs from speed, which is along the contact segment)",
    ),
    f(
        "plan",
        "early_contact",
        "bool",
        "the foot touches the ball before the contact segment (the kick will not go where planned)",
    ),
    f(
        "plan",
        "min_height",
        "m",
        "lowest sole height along the curve",
    ),
    f(
        "plan",
        "strike_out.line_missed_circle",
        "bool",
        "s1: the line through the ball missed the strike-out circle",
    ),
    f(
        "plan",
        "strike_out.clamped",
        "bool",
        "s1: clamped to the strike-out distance limits",
    ),
    f(
        "plan",
        "strike_out.pulled_back",
        "bool",
        "s1: pulled back from the support leg",
    ),
    f(
        "plan",
        "strike_out.within_margin",
        "bool",
        "s1: still within the support-leg margin",
    ),
    f(
        "plan",
        "swing_out.line_missed_circle",
        "bool",
        "s2: as for strike_out",
    ),
    f("plan", "swing_out.clamped", "bool", "s2: as for strike_out"),
    f(
        "plan",
        "swing_out.pulled_back",
        "bool",
        "s2: as for strike_out",
    ),
    f(
        "plan",
        "swing_out.within_margin",
        "bool",
        "s2: as for strike_out",
    ),
    f(
        "plan",
        "circle_centre",
        "m",
        "strike-out circle centre [x, y]",
    ),
    f("plan", "circle_radius", "m", "strike-out circle radius"),
    f(
        "plan",
        "unreachable_intervals[]",
        "s",
        "[from, to] times where the ankle is beyond d_max",
    ),
    f(
        "plan",
        "adaptations[].kind",
        "text",
        "what the engine changed: strike_out_shortened, follow_through_shortened, contact_segment_shortened, kick_plane_raised, speed_lowered, ankle_held_at_limit",
    ),
    f(
        "plan",
        "adaptations[].from",
        "m or m/s",
        "the planner's value (m; m/s for speed_lowered)",
    ),
    f("plan", "adaptations[].to", "m or m/s", "the value used"),
    f(
        "plan",
        "adaptations[].joint",
        "text",
        "ankle_held_at_limit: the joint",
    ),
    f(
        "plan",
        "adaptations[].tilt",
        "rad",
        "ankle_held_at_limit: the largest tilt of the kick sole in the air",
    ),
    f(
        "plan",
        "adaptations[].time",
        "s",
        "ankle_held_at_limit: where (time since the kick foot starts moving)",
    ),
    f(
        "plan",
        "peak_joint_speed.joint",
        "text",
        "the fastest kick-leg joint along the path (absent with --planner-only)",
    ),
    f(
        "plan",
        "peak_joint_speed.ratio",
        "1",
        "its speed over its velocity limit",
    ),
    f("plan", "peak_joint_speed.time", "s", "when"),
    f(
        "plan",
        "samples[].t",
        "s",
        "time since the kick foot starts moving (every --dt)",
    ),
    f("plan", "samples[].p", "m", "kick-sole origin [x, y, z]"),
    f("plan", "samples[].v", "m/s", "its velocity"),
    f("plan", "samples[].a", "m/s²", "its acceleration"),
    f(
        "plan",
        "samples[].reachable",
        "bool",
        "whether the ankle is within d_max of the hip",
    ),
    // --- kick simulate --json: summary ---
    f(
        "simulate",
        "summary.controller",
        "text",
        "the balancer: \"preview\" or \"lqr\"",
    ),
    f("simulate", "summary.kick_foot", "text", "the kicking foot"),
    f(
        "simulate",
        "summary.balanced",
        "bool",
        "the verdict: servo plant, true ZMP inside the support polygon at every instant; physics plant, no fall, support sole flat, CoP inside",
    ),
    f(
        "simulate",
        "summary.min_margin",
        "m",
        "smallest signed distance of the inverse-dynamics ZMP (welded sole) to the support-polygon edge (negative: outside)",
    ),
    f("simulate", "summary.min_margin_time", "s", "when"),
    f(
        "simulate",
        "summary.margin_interval",
        "s",
        "how often that ZMP was checked",
    ),
    f(
        "simulate",
        "summary.min_vertical_force",
        "N",
        "smallest vertical ground force of the welded-sole inverse dynamics",
    ),
    nullable(
        "simulate",
        "summary.vertical_force_vanished",
        "s",
        "when the vertical ground force first vanished (the motion would lift the robot)",
        "it never vanished",
    ),
    f(
        "simulate",
        "summary.rms_tracking_error",
        "m",
        "RMS of |ZMP_true − ZMP_ref|",
    ),
    f(
        "simulate",
        "summary.max_tracking_error",
        "m",
        "largest |ZMP_true − ZMP_ref|",
    ),
    f(
        "simulate",
        "summary.total_time",
        "s",
        "time of the last motion cycle",
    ),
    f(
        "simulate",
        "summary.phases[].phase",
        "text",
        "phase name (shift_to_support, strike_out, approach, ball_contact, swing_out, retract, lower_foot, shift_back)",
    ),
    f("simulate", "summary.phases[].start", "s", "when it began"),
    f(
        "simulate",
        "summary.phases[].duration",
        "s",
        "how long it lasted",
    ),
    f(
        "simulate",
        "summary.phases[].end",
        "text",
        "how it ended: duration (its planned length), balanced (the ZMP settled), timeout (it did not settle, or no touchdown, in time), touchdown (the kick foot felt the ground)",
    ),
    f(
        "simulate",
        "summary.requested_speed",
        "m/s",
        "requested kick-foot speed along the contact segment",
    ),
    f("simulate", "summary.speed", "m/s", "speed the planner used"),
    f(
        "simulate",
        "summary.speed_reduced",
        "bool",
        "whether the planner reduced it",
    ),
    f(
        "simulate",
        "summary.adaptations[].kind",
        "text",
        "as plan's adaptations[].kind",
    ),
    f(
        "simulate",
        "summary.adaptations[].from",
        "m or m/s",
        "as plan's",
    ),
    f(
        "simulate",
        "summary.adaptations[].to",
        "m or m/s",
        "as plan's",
    ),
    f(
        "simulate",
        "summary.adaptations[].joint",
        "text",
        "as plan's",
    ),
    f("simulate", "summary.adaptations[].tilt", "rad", "as plan's"),
    f("simulate", "summary.adaptations[].time", "s", "as plan's"),
    f(
        "simulate",
        "summary.planned_contact_speed",
        "m/s",
        "planned kick-foot speed at the first touch of the ball",
    ),
    nullable(
        "simulate",
        "summary.contact_time",
        "s",
        "when the true foot contour first touched the ball",
        "the foot never touched the ball",
    ),
    f(
        "simulate",
        "summary.contact_speed",
        "m/s",
        "true kick-foot speed then (0 without contact)",
    ),
    f(
        "simulate",
        "summary.max_vertical_moment",
        "N·m",
        "largest |vertical moment| on the support foot",
    ),
    f(
        "simulate",
        "summary.clamped_cycles",
        "1",
        "cycles in which IK or a joint limit clamped the command",
    ),
    f(
        "simulate",
        "summary.joints_at_limit[].joint",
        "text",
        "a joint the engine held at a limit",
    ),
    f(
        "simulate",
        "summary.joints_at_limit[].cycles",
        "1",
        "in how many cycles",
    ),
    f(
        "simulate",
        "summary.joints_at_limit[].first",
        "s",
        "first such cycle",
    ),
    f(
        "simulate",
        "summary.joints_at_limit[].last",
        "s",
        "last such cycle",
    ),
    f(
        "simulate",
        "summary.max_kick_sole_tilt",
        "rad",
        "largest tilt of the commanded kick sole from flat in the air",
    ),
    f("simulate", "summary.max_kick_sole_tilt_time", "s", "when"),
    f(
        "simulate",
        "summary.peak_command_velocity_ratio",
        "1",
        "largest commanded joint speed over the joint's velocity limit",
    ),
    f(
        "simulate",
        "summary.peak_command_velocity_joint",
        "text",
        "its joint",
    ),
    f(
        "simulate",
        "summary.peak_command_velocity_time",
        "s",
        "when",
    ),
    f(
        "simulate",
        "summary.cycles",
        "1",
        "motion cycles simulated (one series entry each)",
    ),
    f(
        "simulate",
        "summary.physics.fell",
        "bool",
        "physics plant: the torso tilted > 45° or sank below half its stand height",
    ),
    nullable(
        "simulate",
        "summary.physics.fall_time",
        "s",
        "when it fell",
        "it did not fall",
    ),
    f(
        "simulate",
        "summary.physics.support_sole_lifted",
        "bool",
        "a support-sole vertex rose > 2 mm or the sole tilted > 2°",
    ),
    nullable(
        "simulate",
        "summary.physics.lift_time",
        "s",
        "when it first did",
        "it never did",
    ),
    f(
        "simulate",
        "summary.physics.max_support_sole_tilt",
        "rad",
        "largest tilt of the support sole",
    ),
    f(
        "simulate",
        "summary.physics.max_support_sole_slip",
        "m",
        "largest horizontal slip of the support sole",
    ),
    f(
        "simulate",
        "summary.physics.max_support_sole_yaw",
        "rad",
        "largest turn of the support sole about the vertical",
    ),
    f(
        "simulate",
        "summary.physics.min_cop_margin",
        "m",
        "smallest signed distance of the measured CoP to the support polygon, every substep",
    ),
    f(
        "simulate",
        "summary.physics.min_cop_margin_time",
        "s",
        "when",
    ),
    f(
        "simulate",
        "summary.physics.kick_foot_load_at_lift_off",
        "N",
        "the kick foot's FSR sum when the engine lifts it",
    ),
    f(
        "simulate",
        "summary.physics.weight",
        "N",
        "the robot's weight m·g",
    ),
    f(
        "simulate",
        "summary.physics.min_foot_clearance",
        "m",
        "smallest distance between the feet's solids (negative: they touched)",
    ),
    f(
        "simulate",
        "summary.physics.min_foot_clearance_time",
        "s",
        "when",
    ),
    f(
        "simulate",
        "summary.physics.kick_foot_ground_contact",
        "bool",
        "the kick foot touched the ground during the swing",
    ),
    f(
        "simulate",
        "summary.physics.peak_torque_ratio",
        "1",
        "largest |τ| over the effort limit, every substep",
    ),
    f(
        "simulate",
        "summary.physics.peak_torque_joint",
        "text",
        "its joint",
    ),
    f("simulate", "summary.physics.peak_torque_time", "s", "when"),
    f(
        "simulate",
        "summary.physics.peak_velocity_ratio",
        "1",
        "largest |θ̇| over the no-load speed",
    ),
    nullable(
        "simulate",
        "summary.physics.ball",
        "",
        "the ball's flight (below)",
        "the kick foot never touched the ball",
    ),
    f(
        "simulate",
        "summary.physics.ball.contact_time",
        "s",
        "when the kick foot first touched the ball",
    ),
    f(
        "simulate",
        "summary.physics.ball.launch_velocity",
        "m/s",
        "ball velocity [x, y, z] when it left the foot",
    ),
    f(
        "simulate",
        "summary.physics.ball.launch_speed",
        "m/s",
        "its horizontal speed",
    ),
    f(
        "simulate",
        "summary.physics.ball.launch_direction",
        "deg",
        "direction of the horizontal launch velocity (the --direction convention, in degrees like it)",
    ),
    f(
        "simulate",
        "summary.physics.ball.direction_error",
        "deg",
        "launch direction minus demanded direction, (−180, 180]",
    ),
    f(
        "simulate",
        "summary.physics.ball.rest_position",
        "m",
        "where the ball came to rest, [x, y]",
    ),
    f(
        "simulate",
        "summary.physics.ball.distance",
        "m",
        "from its start to its rest position",
    ),
    f(
        "simulate",
        "summary.physics.ball.stopped",
        "bool",
        "it stopped within physics.ball_time (otherwise rest_position is where it was then)",
    ),
    f(
        "simulate",
        "summary.physics.substeps",
        "1",
        "substeps simulated",
    ),
    f("simulate", "summary.physics.substep", "s", "substep length"),
    f(
        "simulate",
        "summary.physics.upper_body_articulated",
        "bool",
        "head and arms simulated as servos (otherwise welded to the torso)",
    ),
    f(
        "simulate",
        "parameters",
        "SI",
        "every parameter used, as `kick defaults` writes them",
    ),
    // --- kick simulate --json: series (one entry per motion cycle) ---
    f("simulate", "series[].t", "s", "time"),
    f("simulate", "series[].phase", "text", "phase name"),
    f(
        "simulate",
        "series[].q_cmd.<joint>",
        "rad",
        "command sent this cycle",
    ),
    f(
        "simulate",
        "series[].q_true.<joint>",
        "rad",
        "true joint angle",
    ),
    f(
        "simulate",
        "series[].qd_true.<joint>",
        "rad/s",
        "true joint velocity",
    ),
    f(
        "simulate",
        "series[].qdd_true.<joint>",
        "rad/s²",
        "true joint acceleration",
    ),
    f(
        "simulate",
        "series[].q_est.<joint>",
        "rad",
        "estimated joint angle",
    ),
    nullable(
        "simulate",
        "series[].zmp_true",
        "m",
        "ZMP of the true motion by inverse dynamics (welded sole), [x, y]",
        "the vertical ground force vanished: no ZMP exists",
    ),
    nullable(
        "simulate",
        "series[].zmp_est",
        "m",
        "ZMP of the estimated motion",
        "the estimated vertical ground force vanished",
    ),
    f("simulate", "series[].zmp_ref", "m", "demanded ZMP"),
    f(
        "simulate",
        "series[].zmp_cart_table",
        "m",
        "cart-table ZMP of the true motion, c − c_z/g·c̈",
    ),
    f(
        "simulate",
        "series[].com",
        "m",
        "true whole-body COM [x, y, z]",
    ),
    f(
        "simulate",
        "series[].kick_foot.position",
        "m",
        "true kick-sole position",
    ),
    f(
        "simulate",
        "series[].kick_foot.rotation",
        "rad",
        "true kick-sole roll, pitch, yaw",
    ),
    nullable(
        "simulate",
        "series[].support_margin",
        "m",
        "signed distance of zmp_true to the support-polygon edge",
        "zmp_true is null",
    ),
    f(
        "simulate",
        "series[].vertical_moment",
        "N·m",
        "true vertical moment on the support foot",
    ),
    f(
        "simulate",
        "series[].double_support",
        "bool",
        "both feet down",
    ),
    f(
        "simulate",
        "series[].ik_clamped",
        "bool",
        "IK or a joint limit clamped this cycle's command",
    ),
    f(
        "simulate",
        "series[].world.ball_position",
        "m",
        "physics plant: ball centre",
    ),
    nullable(
        "simulate",
        "series[].world.cop",
        "m",
        "measured centre of pressure of all contacts",
        "the ground carries < 1 % of the weight",
    ),
    nullable(
        "simulate",
        "series[].world.foot_cop[]",
        "m",
        "each foot's centre of pressure (left, right)",
        "that foot carries nothing",
    ),
    f(
        "simulate",
        "series[].world.foot_force",
        "N",
        "each foot's vertical ground force (left, right)",
    ),
    f(
        "simulate",
        "series[].world.fsr",
        "N",
        "the eight FSRs: left front-left, front-right, rear-left, rear-right, then right",
    ),
    f(
        "simulate",
        "series[].world.ground_force",
        "N",
        "total vertical ground force",
    ),
    f(
        "simulate",
        "series[].world.torso_position",
        "m",
        "torso origin",
    ),
    f(
        "simulate",
        "series[].world.torso_rotation",
        "rad",
        "torso roll, pitch, yaw",
    ),
    f(
        "simulate",
        "series[].world.support_sole_position",
        "m",
        "support-sole origin (starts at the origin)",
    ),
    f(
        "simulate",
        "series[].world.support_sole_rotation",
        "rad",
        "support-sole roll, pitch, yaw",
    ),
    f(
        "simulate",
        "ball_path[]",
        "s, m",
        "physics plant: [t, x, y, z] of the ball centre",
    ),
    // --- kick zmp ---
    f(
        "zmp",
        "support",
        "text",
        "the support foot (its sole frame is the frame of the outputs)",
    ),
    nullable(
        "zmp",
        "zmp",
        "m",
        "ZMP [x, y] of inverse dynamics",
        "the vertical ground force is not positive (zmp_absent says so)",
    ),
    f(
        "zmp",
        "zmp_absent",
        "text",
        "why there is no ZMP (present only then)",
    ),
    f("zmp", "force", "N", "ground reaction force [x, y, z]"),
    f(
        "zmp",
        "moment",
        "N·m",
        "ground reaction moment about the support-frame origin",
    ),
    f("zmp", "com", "m", "whole-body COM"),
    f("zmp", "zmp_cart_table", "m", "cart-table ZMP c − c_z/g·c̈"),
    nullable(
        "zmp",
        "d_zmp_d_q",
        "",
        "∂ZMP/∂q, one entry per independent joint (below)",
        "there is no ZMP",
    ),
    f(
        "zmp",
        "d_zmp_d_q.<joint>",
        "m/rad",
        "∂ZMP/∂q of that joint, [x, y]",
    ),
    nullable(
        "zmp",
        "d_zmp_d_qd",
        "",
        "∂ZMP/∂q̇ per joint",
        "there is no ZMP",
    ),
    f(
        "zmp",
        "d_zmp_d_qd.<joint>",
        "m·s/rad",
        "∂ZMP/∂q̇ of that joint",
    ),
    nullable(
        "zmp",
        "d_zmp_d_qdd",
        "",
        "∂ZMP/∂q̈ per joint",
        "there is no ZMP",
    ),
    f(
        "zmp",
        "d_zmp_d_qdd.<joint>",
        "m·s²/rad",
        "∂ZMP/∂q̈ of that joint",
    ),
];

/// Arguments of `kick schema`.
#[derive(Args, Debug)]
pub struct SchemaArgs {
    /// Write the schema as JSON (a list of {output, path, unit, meaning, null_when}).
    #[arg(long)]
    pub json: bool,
}

/// Runs `kick schema`.
///
/// # Errors
/// The output cannot be written.
pub fn run(args: &SchemaArgs) -> Result<()> {
    if args.json {
        return Ok(crate::output::line(&serde_json::to_string(FIELDS)?)?);
    }
    let mut text = String::from(
        "JSON outputs of kick (SI units; positions in the support-foot frame: origin on the \
         ground below the support ankle, x forward, y left, z up; [] a list element, <joint> one \
         key per joint):\n",
    );
    let mut output = "";
    for field in FIELDS {
        if field.output != output {
            output = field.output;
            text.push_str(&format!("\n{output}:\n"));
        }
        text.push_str(&format!(
            "  {:<44} {:<9} {}",
            field.path, field.unit, field.meaning
        ));
        if !field.null_when.is_empty() {
            text.push_str(&format!(" (null when {})", field.null_when));
        }
        text.push('\n');
    }
    Ok(crate::output::stdout(&text)?)
}
