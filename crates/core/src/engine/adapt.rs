//! Adapt instead of refuse: when the requested kick cannot be executed — a reference point or
//! the curve out of the leg's reach, a kick-leg joint beyond its limit, the feet too close — the
//! engine looks for the nearest kick that can, and says what it changed.
//!
//! The knobs, in the order they are preferred (each has a few levels; a candidate is one level
//! of each, and candidates are tried in the order of their total cost Σ cost(knob)·level, the
//! nominal kick first):
//! 1. **strike-out shortened** (cost 1 per level): the largest strike-out distance ‖r₂ − s₁‖
//!    scaled by 0.6, 0.3 — pulls r₁ along the kick line towards the ball, into the reach
//!    sphere and away from the AnklePitch limit of the swing-back;
//! 2. **follow-through shortened** (cost 1): the largest ‖s₂ − r₃‖ scaled by 0.6, 0.3 — pulls
//!    r₄ in;
//! 3. **push after the ball shortened, then the contact segment** (cost 1.5 per level): λ₂
//!    scaled by 0.45, then 0.25 (the straight run past the ball contact b: 25 and 14 mm of the
//!    default 55 mm), then λ₁ and λ₂ both by 0.45 — pulls r₃ (and r₄ behind it) towards b, into
//!    the reach sphere: the foot still meets the ball at b at the planned speed, but brakes
//!    sooner after it. That is what makes balls beyond the default kick's reach kickable (a
//!    straight kick at x = 0.20 m needs r₃ 0.2015 m from the kick hip with λ₂ = 55 mm, the reach
//!    is 0.1928 m). λ₂ goes first because shortening the run-up λ₁ makes the spline overshoot
//!    into the ball before r₂ (an early contact, not counted); the push it costs is the foot's
//!    second touch of the ball it launched, so the ball rolls less far (README, "Push or
//!    brake");
//! 4. **kick plane raised** (cost 1.5): r₁ … r₄ 5 or 10 mm higher (the toe bumpers then meet the
//!    ball up to 10 mm above its equator) — brings the contact segment nearer the hip;
//! 5. **speed lowered** (cost 2): v scaled by 0.85, 0.7 — a gentler curve with less overshoot
//!    (the reach-driven reduction of eq. 7 happens inside the planner and is reported by the
//!    plan itself);
//! 6. **strike-out pulled into reach**, a second pass over the leans once every candidate above
//!    has failed in all of them (with each level of the knobs 2–5): where the kick line meets the strike-out circle beyond
//!    the leg's reach, r₁ is moved horizontally towards the kick hip, 10 mm inside the reach
//!    sphere ([`crate::trajectory::pull_into_reach`]) — the issue's "pull reference points into
//!    the reach sphere". Shortening the strike-out cannot do that where the strike-out is already
//!    at its shortest (the paper's 50° kick at the ball in front of the kick foot: r₁ 20 mm
//!    before r₂ and 4.7 mm beyond the reach). Last because it changes the foot's wind-up most: it
//!    no longer swings back along the kick line; so every kick the other knobs make executable
//!    is planned as without it. A candidate whose strike-out was within reach anyway is the same
//!    as one tried before and is skipped.
//!
//! Before any of these, the request as given is tried once more with the robot **leaning
//! forward** ([`LEAN_FORWARD`]): the target ZMP on the support sole moved forward, which brings
//! the kick hip over the ball by as much. It changes how the kick is executed, not the request —
//! at the price of margin at the toe edge, which the swing-out's stop pushes the centre of
//! pressure to (the reason the default target sits behind the sole's middle) — so it comes
//! first; the knobs above are then tried in the default lean and, if none is enough there, in
//! the forward lean.
//!
//! A candidate counts only if it passes every check of the requested kick and its foot meets the
//! ball on the contact segment (no early contact: otherwise it would not kick where it was
//! asked to).
//!
//! **Duration stretched.** A kick that passes every check — as requested or adapted — whose
//! fastest kick-leg joint outside the ball contact moves faster than
//! [`super::KickParams::stretch_joint_speed_ratio`] = ρ_max × its velocity limit is planned again
//! with a longer T: Tₖ₊₁ = Tₖ · max(1.1, ρₖ/ρ_max) (ρ the joint's speed over its limit, which falls
//! about as 1/T in the strike-out and the retraction), at most [`STRETCH_TRIES`] times and up to
//! [`STRETCH_MAX`] × T, until ρₖ ≤ ρ_max. Of the longer kicks that pass every check the one with
//! the smallest ρ is executed (if it is smaller than at the requested T), otherwise the kick as
//! it was. The contact segment Δ₂ = (λ₁ + λ₂)/v stays; the speed at the ball may fall, because
//! the longer curve bulges out of the leg's reach and eq. 7 lowers it — down to [`SLOWEST`] of
//! the planned speed, the floor of the speed adaptation; a longer T stops the stretch there.
//! Measured (coverage benchmark, right foot, T 0.9 s, servo plant, both balancers): 32.2 % of the
//! counted requests balanced without the stretch, 38.1 % with it (ρ_max 1.5); keeping the speed
//! at the ball exactly, 32.9 %: most of the gain is the slower foot at the ball that the stretch
//! brings along.
//!
//! **Duration stretched for the raise.** A candidate (the nominal kick, the request as given,
//! among them: it is the first) refused because the feet would come too close even with the
//! clearance raise ([`super::collision`]) is planned again at [`RAISE_STRETCH`] × T, and the
//! first of those longer kicks that passes every check is taken
//! ([`Adaptation::DurationStretchedForRaise`]): the raise rises no faster than
//! [`super::KickParams::foot_raise_speed`], and a kick foot that swings in beside the support foot
//! within a few tens of milliseconds of the strike-out has no room to rise before it gets there;
//! the longer T gives it that room. A longer kick whose foot meets the ball early, or whose speed
//! at the ball eq. 7 lowers below [`SLOWEST`] of the candidate's, is not taken. The speed stretch
//! may follow it; the two together stay within [`STRETCH_MAX`] × T and above [`SLOWEST`] of the
//! candidate's speed at T, as one stretch does.
//!
//! Only refusals a change of these can cure are adapted (reach, kick-leg limits and reach, feet
//! too close, no feasible speed); a ball overlapping a foot, a direction the contour cannot kick
//! in or invalid input are refused as they are. When no candidate works the refusal of the
//! nominal kick is returned.

use super::EngineError;
use crate::robot::joint::JointId;
use crate::trajectory::{KickRequest, PlanError, PlannerParams};
use serde::{Deserialize, Serialize};

/// One change the engine made to a request so that the kick can be executed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Adaptation {
    /// The largest strike-out distance ‖r₂ − s₁‖ was lowered, m.
    StrikeOutShortened {
        /// The planner's value, m.
        from: f64,
        /// The value used, m.
        to: f64,
    },
    /// The strike-out r₁, beyond the leg's reach where the kick line meets the strike-out
    /// circle, was pulled horizontally towards the kick hip into the reach sphere
    /// ([`crate::trajectory::pull_into_reach`]; tried after every other change of the lean).
    StrikeOutPulledIntoReach {
        /// How far r₁ moved, m.
        by: f64,
    },
    /// The largest follow-through ‖s₂ − r₃‖ was lowered, m.
    FollowThroughShortened {
        /// The planner's value, m.
        from: f64,
        /// The value used, m.
        to: f64,
    },
    /// The push after the ball was shortened: λ₂, the straight run past the ball contact b, m
    /// (λ₁ unchanged).
    PushShortened {
        /// λ₂ of the planner, m.
        from: f64,
        /// λ₂ used, m.
        to: f64,
    },
    /// The contact segment was shortened: λ₁ and λ₂ (before and after the ball contact b) scaled
    /// alike.
    ContactSegmentShortened {
        /// λ₁ + λ₂ of the planner, m.
        from: f64,
        /// λ₁ + λ₂ used, m.
        to: f64,
    },
    /// The kick plane (sole height at r₁ … r₄) was raised, m.
    KickPlaneRaised {
        /// The planner's value, m.
        from: f64,
        /// The value used, m.
        to: f64,
    },
    /// The kick-foot speed at the ball was lowered, m/s.
    SpeedLowered {
        /// The requested speed, m/s.
        from: f64,
        /// The speed planned with, m/s.
        to: f64,
    },
    /// The kick-foot speed at the ball was lowered, m/s, because a kick-leg joint would have
    /// turned faster in the ball contact than [`super::KickParams::contact_joint_speed_ratio`]
    /// × its velocity limit (the contact segment runs at the speed; only a slower foot slows it).
    SpeedLoweredForServos {
        /// The speed at the ball planned for the request, m/s (eq. 7 may have lowered the
        /// requested one).
        from: f64,
        /// The speed planned with, m/s.
        to: f64,
        /// The fastest joint in the contact at the requested speed.
        joint: JointId,
        /// Its speed as a multiple of its velocity limit.
        ratio_from: f64,
        /// The fastest joint in the contact at the lowered speed.
        joint_to: JointId,
        /// Its speed as a multiple of its velocity limit.
        ratio_to: f64,
    },
    /// The kick-foot trajectory's duration T was stretched, s: its fastest joint outside the
    /// ball contact moved faster than [`super::KickParams::stretch_joint_speed_ratio`] × its
    /// velocity limit. The contact segment is unchanged; the speed at the ball may be lower
    /// (eq. 7 on the longer curve, at least [`SLOWEST`] of it).
    DurationStretched {
        /// The requested duration, s.
        from: f64,
        /// The duration planned with, s.
        to: f64,
        /// The fastest joint outside the contact at the requested duration, as a multiple of its
        /// velocity limit.
        ratio_from: f64,
        /// The same at the duration planned with.
        ratio_to: f64,
        /// The speed at the ball planned at the requested duration, m/s.
        speed_from: f64,
        /// The speed at the ball planned at the stretched duration, m/s.
        speed_to: f64,
    },
    /// The kick-foot trajectory's duration T was stretched, s, so that the clearance raise,
    /// which rises no faster than [`super::KickParams::foot_raise_speed`], lifts the kick foot
    /// clear of the support foot before it passes beside it (at the requested T the feet came
    /// too close). The contact segment is unchanged; the speed at the ball may be lower (eq. 7
    /// on the longer curve, at least [`SLOWEST`] of it).
    DurationStretchedForRaise {
        /// The requested duration, s.
        from: f64,
        /// The duration planned with, s.
        to: f64,
        /// The speed at the ball planned at the requested duration, m/s.
        speed_from: f64,
        /// The speed at the ball planned at the stretched duration, m/s.
        speed_to: f64,
    },
    /// Not a change of the request but of its execution: the robot leans further forward over
    /// the support foot (the target ZMP moved forward along the sole, m), bringing the kick hip
    /// nearer the ball, with less margin to the toe edge.
    LeanedForward {
        /// The target's distance ahead of the ankle in [`super::KickParams`], m.
        from: f64,
        /// The distance used, m.
        to: f64,
    },
    /// Not a change of the request but of its execution: the support arm is raised sideways
    /// while the robot stands on one foot ([`super::ArmParams::support_roll`]) because the
    /// support hip would work beyond its effort limit with the arms down (the planned peak motor
    /// torque in the air, by inverse dynamics): the arm's mass moves towards the support side
    /// and the support HipRoll carries the body with less torque.
    SupportArmRaised {
        /// The raise, rad.
        to: f64,
        /// The hardest-working motor with the arms down.
        joint_from: JointId,
        /// Its torque over its effort limit.
        ratio_from: f64,
        /// The hardest-working motor with the arm raised.
        joint_to: JointId,
        /// Its torque over its effort limit.
        ratio_to: f64,
    },
    /// Not a change of the request but of its execution: the support arm is raised sideways
    /// ([`super::ArmParams::support_roll`]) because with the arms down the kick leg cannot
    /// follow: with the arm raised the torso leans less far over the support foot, which moves
    /// the kick hip outwards (further from the support foot).
    SupportArmRaisedToReach {
        /// The raise, rad.
        to: f64,
    },
    /// Not a change of the request but of its execution: the torso rolls over the support foot
    /// while the robot stands on one foot ([`super::KickParams::torso_roll`]) because with it
    /// upright the support hip would work near its effort limit (the planned peak motor torque
    /// in the air, by inverse dynamics, above 0.95 ×: the balancer adds to it): less of the body
    /// hangs beside the support hip.
    TorsoRolled {
        /// The roll, rad.
        to: f64,
        /// The hardest-working motor with the torso upright (and the arms down).
        joint_from: JointId,
        /// Its torque over its effort limit.
        ratio_from: f64,
        /// The hardest-working motor with the torso rolled.
        joint_to: JointId,
        /// Its torque over its effort limit.
        ratio_to: f64,
    },
    /// Not a change of the request but of its execution: the torso rolls over the support foot
    /// ([`super::KickParams::torso_roll`]) because with it upright the kick leg cannot follow:
    /// rolled, the kick hip rises (the default lean rolled 0.12 rad: by 6.6 mm) and reaches
    /// further.
    TorsoRolledToReach {
        /// The roll, rad.
        to: f64,
    },
    /// Not a change of the request but of its execution: an ankle joint of the kick leg is held
    /// at its limit while the foot is in the air, so the sole tilts instead of staying flat
    /// (allowed up to [`super::KickParams::airborne_sole_tilt`]; the foot's path is unaffected).
    AnkleHeldAtLimit {
        /// The joint.
        joint: JointId,
        /// The largest tilt of the sole, rad (how far beyond its limit the flat sole needs the
        /// joint), with the torso in the lean over the support foot.
        tilt: f64,
        /// Where, time since the kick foot started moving, s.
        time: f64,
    },
}

impl Adaptation {
    /// Whether this changes the request (strike-out, follow-through, push, contact segment, kick
    /// plane, speed) rather than only how it is executed ([`Adaptation::AnkleHeldAtLimit`],
    /// [`Adaptation::LeanedForward`], [`Adaptation::SupportArmRaised`],
    /// [`Adaptation::SupportArmRaisedToReach`]).
    #[must_use]
    pub const fn changes_request(&self) -> bool {
        !matches!(
            self,
            Self::AnkleHeldAtLimit { .. }
                | Self::LeanedForward { .. }
                | Self::SupportArmRaised { .. }
                | Self::SupportArmRaisedToReach { .. }
                | Self::TorsoRolled { .. }
                | Self::TorsoRolledToReach { .. }
        )
    }
}

/// Why the engine changed the request, for the line before the list of `adaptations`: the request
/// as given cannot be executed, or — when the only changes are a lower speed for the servos or a
/// longer duration — it can, but its kick leg would move faster than the servos follow.
#[must_use]
pub fn why_changed(adaptations: &[Adaptation]) -> &'static str {
    if adaptations.iter().filter(|a| a.changes_request()).all(|a| {
        matches!(
            a,
            Adaptation::DurationStretched { .. } | Adaptation::SpeedLoweredForServos { .. }
        )
    }) {
        "as requested the kick leg would move faster than its servos follow"
    } else {
        "the request as given cannot be executed"
    }
}

/// The end of a lean's relief, "…, now r ×)" or "…; now J at r ×)" when another motor is then
/// the hardest-working.
fn write_now(
    f: &mut std::fmt::Formatter<'_>,
    joint_from: JointId,
    joint_to: JointId,
    ratio_to: f64,
) -> std::fmt::Result {
    if joint_to == joint_from {
        write!(f, ", now {ratio_to:.2} ×)")
    } else {
        write!(f, "; now {} at {ratio_to:.2} ×)", joint_to.name())
    }
}

impl std::fmt::Display for Adaptation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Self::StrikeOutShortened { from, to } => write!(
                f,
                "strike-out shortened: at most {:.0} mm instead of {:.0} mm",
                to * 1e3,
                from * 1e3
            ),
            Self::StrikeOutPulledIntoReach { by } => write!(
                f,
                "strike-out pulled into the leg's reach: r1 {:.0} mm nearer the kick hip, {:.0} \
                 mm inside the reach sphere",
                by * 1e3,
                crate::trajectory::REACH_PULL_MARGIN * 1e3
            ),
            Self::FollowThroughShortened { from, to } => write!(
                f,
                "follow-through shortened: at most {:.0} mm instead of {:.0} mm",
                to * 1e3,
                from * 1e3
            ),
            Self::PushShortened { from, to } => write!(
                f,
                "push after the ball shortened: λ₂ = {:.0} mm instead of {:.0} mm (the foot \
                 brakes sooner after the ball)",
                to * 1e3,
                from * 1e3
            ),
            Self::ContactSegmentShortened { from, to } => write!(
                f,
                "contact segment shortened: λ₁ + λ₂ = {:.0} mm instead of {:.0} mm",
                to * 1e3,
                from * 1e3
            ),
            Self::KickPlaneRaised { from, to } => write!(
                f,
                "kick plane raised: {:.1} mm instead of {:.1} mm above the ground",
                to * 1e3,
                from * 1e3
            ),
            Self::SpeedLowered { from, to } => {
                write!(f, "speed lowered: {to:.2} m/s instead of {from:.2} m/s")
            }
            Self::SpeedLoweredForServos {
                from,
                to,
                joint,
                ratio_from,
                joint_to,
                ratio_to,
            } => {
                // Three decimals where two would show the same value twice (a slowing by less
                // than 5 mm/s, a joint just beyond the bound).
                let digits = |x: f64, y: f64| {
                    if format!("{x:.2}") == format!("{y:.2}") {
                        3
                    } else {
                        2
                    }
                };
                let (v, r) = (digits(to, from), digits(ratio_from, ratio_to));
                write!(
                    f,
                    "speed lowered for the servos: {to:.v$} m/s instead of {from:.v$} m/s (in \
                     the ball contact {} at {ratio_from:.r$} × its velocity limit",
                    joint.name()
                )?;
                if joint_to == joint {
                    write!(f, ", now {ratio_to:.r$} ×)")
                } else {
                    write!(f, "; now {} at {ratio_to:.r$} ×)", joint_to.name())
                }
            }
            Self::DurationStretched {
                from,
                to,
                ratio_from,
                ratio_to,
                speed_from,
                speed_to,
            } => {
                write!(
                    f,
                    "duration stretched: T = {to:.2} s instead of {from:.2} s (the fastest \
                     kick-leg joint outside the ball contact at {ratio_to:.2} × its velocity \
                     limit instead of {ratio_from:.2} ×; "
                )?;
                speed_at_ball(f, speed_from, speed_to)
            }
            Self::DurationStretchedForRaise {
                from,
                to,
                speed_from,
                speed_to,
            } => {
                write!(
                    f,
                    "duration stretched to rise clear of the support foot: T = {to:.2} s \
                     instead of {from:.2} s (the foot has the time to rise over it at its raise \
                     speed; "
                )?;
                speed_at_ball(f, speed_from, speed_to)
            }
            Self::LeanedForward { from, to } => write!(
                f,
                "leaned forward to reach the ball: the ZMP target {:.1} mm instead of {:.1} mm \
                 ahead of the ankle (less margin to the toe edge)",
                to * 1e3,
                from * 1e3
            ),
            Self::SupportArmRaised {
                to,
                joint_from,
                ratio_from,
                joint_to,
                ratio_to,
            } => {
                write!(
                    f,
                    "support arm raised {:.0}° sideways: the support hip works less (hardest \
                     motor {} at {ratio_from:.2} × its effort limit with the arms down",
                    to.to_degrees(),
                    joint_from.name()
                )?;
                write_now(f, joint_from, joint_to, ratio_to)
            }
            Self::SupportArmRaisedToReach { to } => write!(
                f,
                "support arm raised {:.0}° sideways: the torso leans less far over the support \
                 foot, which brings the kick hip where the kick leg can follow",
                to.to_degrees()
            ),
            Self::TorsoRolled {
                to,
                joint_from,
                ratio_from,
                joint_to,
                ratio_to,
            } => {
                write!(
                    f,
                    "torso rolled {:.1}° over the support foot: the support hip works less \
                     (hardest motor {} at {ratio_from:.2} × its effort limit upright",
                    to.to_degrees(),
                    joint_from.name()
                )?;
                write_now(f, joint_from, joint_to, ratio_to)
            }
            Self::TorsoRolledToReach { to } => write!(
                f,
                "torso rolled {:.1}° over the support foot: the kick hip rises to where the kick \
                 leg can follow",
                to.to_degrees()
            ),
            Self::AnkleHeldAtLimit { joint, tilt, time } => write!(
                f,
                "sole tilted: {} held at its limit, the kick sole tilts up to {:.1}° in the air \
                 (at t = {time:.2} s of the kick-foot motion)",
                joint.name(),
                tilt.to_degrees()
            ),
        }
    }
}

/// The end of a stretch's description: the speed at the ball planned at the longer duration
/// against the requested one (eq. 7 may lower it on the longer curve), and the closing bracket;
/// to the millimetre per second where the two would print alike to the centimetre.
fn speed_at_ball(
    f: &mut std::fmt::Formatter<'_>,
    speed_from: f64,
    speed_to: f64,
) -> std::fmt::Result {
    if speed_to < speed_from - 5e-4 {
        let decimals = if format!("{speed_to:.2}") == format!("{speed_from:.2}") {
            3
        } else {
            2
        };
        write!(
            f,
            "the speed at the ball {speed_to:.decimals$} m/s instead of {speed_from:.decimals$} \
             m/s: eq. 7 on the longer curve)"
        )
    } else {
        write!(f, "the speed at the ball unchanged)")
    }
}

/// How much further forward the target ZMP moves when the robot leans forward to reach the
/// ball, m: 7.5 mm, back to the middle of the sole's x range (24.4 mm with the default target).
pub const LEAN_FORWARD: f64 = 0.0075;

/// The longest stretch of the duration T ([`super::KickParams::stretch_joint_speed_ratio`]), as
/// a multiple of the requested T.
pub const STRETCH_MAX: f64 = 2.5;

/// How many longer durations a stretch tries ([`STRETCH_MAX`]).
pub const STRETCH_TRIES: usize = 6;

/// How many lower speeds the speed search in the contact tries
/// ([`super::KickParams::contact_joint_speed_ratio`]).
pub const SLOW_TRIES: usize = 4;

/// The longer durations, as multiples of the requested T, that a candidate whose feet come too
/// close is tried at, in order ([`Adaptation::DurationStretchedForRaise`]).
pub const RAISE_STRETCH: [f64; 3] = [1.3, 1.6, 2.0];

/// Scale factors of the strike-out levels (level 0 = unchanged).
const STRIKE_OUT: [f64; 3] = [1.0, 0.6, 0.3];
/// Scale factors of the follow-through levels.
const FOLLOW_THROUGH: [f64; 3] = [1.0, 0.6, 0.3];
/// Scale factors (λ₁, λ₂) of the contact-segment levels: the push after the ball alone, then
/// both.
const CONTACT: [(f64, f64); 4] = [(1.0, 1.0), (1.0, 0.45), (1.0, 0.25), (0.45, 0.45)];
/// Raises of the kick plane, m.
const RAISE: [f64; 3] = [0.0, 0.005, 0.010];
/// Scale factors of the speed.
const SPEED: [f64; 3] = [1.0, 0.85, SLOWEST];

/// The lowest share of the requested speed an adaptation plans with: the last speed level, and
/// the least a duration stretch may leave of the planned speed through eq. 7.
pub const SLOWEST: f64 = 0.7;

/// The speed, m/s, that every lowering of a kick's speed together stays above [`SLOWEST`] of
/// (the servo slowing, the duration stretches): the user's requested speed `user_speed` where
/// the candidate lowered the speed itself (its request's speed `candidate_speed` is lower:
/// [`Adaptation::SpeedLowered`]), else `planned`, the speed planned for the candidate's request
/// (eq. 7 may have lowered it: that reduction is the plan's own). So a candidate's 0.7 v is not
/// slowed to 0.7 · 0.7 v.
#[must_use]
pub(super) fn floor_base(candidate_speed: f64, user_speed: f64, planned: f64) -> f64 {
    if candidate_speed < user_speed {
        user_speed
    } else {
        planned
    }
}

/// Whether a change of the knobs may cure `error`.
#[must_use]
pub fn adaptable(error: &EngineError) -> bool {
    match error {
        EngineError::Plan(p) => matches!(
            p,
            PlanError::BallOutOfReach { .. }
                | PlanError::ReferencePointOutOfReach { .. }
                | PlanError::NoFeasibleSpeed { .. }
        ),
        EngineError::KickLegLimit { .. }
        | EngineError::KickLegTooFast { .. }
        | EngineError::KickTooStrong { .. }
        | EngineError::KickLegReach { .. }
        | EngineError::FeetCollide { .. } => true,
        _ => false,
    }
}

/// One candidate: the planner parameters and request to try, and what they change.
#[derive(Clone, Debug)]
pub(super) struct Candidate {
    pub(super) planner: PlannerParams,
    pub(super) request: KickRequest,
    pub(super) changes: Vec<Adaptation>,
}

/// How many candidates [`candidates`] gives (the same for every request): 324, with `pull` the
/// 108 of them without the strike-out shortened.
pub(super) const fn candidate_count(pull: bool) -> usize {
    let all = STRIKE_OUT.len() * FOLLOW_THROUGH.len() * CONTACT.len() * RAISE.len() * SPEED.len();
    if pull { all / STRIKE_OUT.len() } else { all }
}

/// Every candidate, cheapest first (module documentation): the nominal one (no change; tried for
/// its [`Adaptation::DurationStretchedForRaise`]) first; with `pull`, instead, those of knob 6
/// (the strike-out pulled into reach, with each level of the knobs 2–5), which the search tries
/// only once every lean's other candidates have failed.
pub(super) fn candidates(
    planner: &PlannerParams,
    request: &KickRequest,
    pull: bool,
) -> Vec<Candidate> {
    let mut levels = Vec::new();
    for a in 0..STRIKE_OUT.len() {
        for b in 0..FOLLOW_THROUGH.len() {
            for l in 0..CONTACT.len() {
                for c in 0..RAISE.len() {
                    for d in 0..SPEED.len() {
                        #[allow(clippy::cast_precision_loss)]
                        let cost = (a + b) as f64 + 1.5 * (l + c) as f64 + 2.0 * d as f64;
                        levels.push((cost, [a, b, l, c, d]));
                    }
                }
            }
        }
    }
    // Stable: equal costs keep the knob order of the loops (strike-out varied last).
    levels.sort_by(|x, y| x.0.total_cmp(&y.0));
    // The strike-out pulled into reach goes with each level of the other knobs but not with the
    // strike-out shortened, which moves the point the pull replaces.
    levels
        .into_iter()
        .filter(|(_, [a, ..])| !pull || *a == 0)
        .map(|(_, [a, b, l, c, d])| {
            let mut p = *planner;
            let mut q = *request;
            let mut changes = Vec::new();
            if a > 0 {
                let to = planner.strike_out_max * STRIKE_OUT[a];
                p.strike_out_max = to;
                p.strike_out_min = p.strike_out_min.min(to);
                changes.push(Adaptation::StrikeOutShortened {
                    from: planner.strike_out_max,
                    to,
                });
            }
            if pull {
                p.strike_out_into_reach = true;
                // How far is known once the candidate is planned ([`fill_pull`]).
                changes.push(Adaptation::StrikeOutPulledIntoReach { by: 0.0 });
            }
            if b > 0 {
                let to = planner.follow_through_max * FOLLOW_THROUGH[b];
                p.follow_through_max = to;
                p.follow_through_min = p.follow_through_min.min(to);
                changes.push(Adaptation::FollowThroughShortened {
                    from: planner.follow_through_max,
                    to,
                });
            }
            if l > 0 {
                let (before, after) = CONTACT[l];
                p.lambda_before = planner.lambda_before * before;
                p.lambda_after = planner.lambda_after * after;
                changes.push(if before < 1.0 {
                    Adaptation::ContactSegmentShortened {
                        from: planner.lambda_before + planner.lambda_after,
                        to: p.lambda_before + p.lambda_after,
                    }
                } else {
                    Adaptation::PushShortened {
                        from: planner.lambda_after,
                        to: p.lambda_after,
                    }
                });
            }
            if c > 0 {
                let to = planner.kick_height + RAISE[c];
                p.kick_height = to;
                changes.push(Adaptation::KickPlaneRaised {
                    from: planner.kick_height,
                    to,
                });
            }
            if d > 0 {
                let to = request.speed * SPEED[d];
                q.speed = to;
                changes.push(Adaptation::SpeedLowered {
                    from: request.speed,
                    to,
                });
            }
            Candidate {
                planner: p,
                request: q,
                changes,
            }
        })
        .collect()
}

/// `changes` of a candidate with the pull of its strike-out into reach as planned: r₁ moved
/// `by` m ([`crate::trajectory::KickPlan::strike_out_pull`]).
pub(super) fn fill_pull(changes: &mut [Adaptation], by: f64) {
    for change in changes {
        if let Adaptation::StrikeOutPulledIntoReach { by: moved } = change {
            *moved = by;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn candidates_are_ordered_by_cost_and_change_what_they_say() {
        let planner = PlannerParams::default();
        let request = KickRequest::default();
        let mut c = candidates(&planner, &request, false);
        assert_eq!(c.len(), 3 * 3 * CONTACT.len() * 3 * 3);
        assert_eq!(c.len(), candidate_count(false));
        assert_eq!(
            candidates(&planner, &request, true).len(),
            candidate_count(true)
        );
        // The pulls: one for each candidate without the strike-out shortened, in its order.
        let pulled = candidates(&planner, &request, true);
        assert_eq!(pulled.len(), c.len() / 3);
        let unshortened = c.iter().filter(|cand| {
            !cand
                .changes
                .iter()
                .any(|a| matches!(a, Adaptation::StrikeOutShortened { .. }))
        });
        for (with, without) in pulled.iter().zip(unshortened) {
            assert!(with.planner.strike_out_into_reach && !without.planner.strike_out_into_reach);
            assert_eq!(
                with.changes[0],
                Adaptation::StrikeOutPulledIntoReach { by: 0.0 }
            );
            assert_eq!(with.changes[1..], without.changes[..]);
            assert_eq!(with.request, without.request);
        }
        c.extend(pulled);
        // The nominal kick first, then the cheapest change: one level of one geometric knob,
        // never the speed.
        assert!(c[0].changes.is_empty());
        assert_eq!((c[0].planner, c[0].request), (planner, request));
        assert_eq!(c[1].changes.len(), 1);
        assert!(!matches!(c[1].changes[0], Adaptation::SpeedLowered { .. }));
        for cand in &c[1..] {
            assert!(!cand.changes.is_empty());
            for ch in &cand.changes {
                match *ch {
                    Adaptation::StrikeOutShortened { to, .. } => {
                        assert!((cand.planner.strike_out_max - to).abs() < 1e-15);
                        assert!(cand.planner.strike_out_min <= to);
                    }
                    Adaptation::FollowThroughShortened { to, .. } => {
                        assert!((cand.planner.follow_through_max - to).abs() < 1e-15);
                    }
                    Adaptation::StrikeOutPulledIntoReach { .. } => {
                        assert!(cand.planner.strike_out_into_reach);
                    }
                    Adaptation::PushShortened { from, to } => {
                        assert!(to < from && (cand.planner.lambda_after - to).abs() < 1e-15);
                        assert!((cand.planner.lambda_before - planner.lambda_before).abs() < 1e-15);
                    }
                    Adaptation::ContactSegmentShortened { from, to } => {
                        let sum = cand.planner.lambda_before + cand.planner.lambda_after;
                        assert!(to < from && (sum - to).abs() < 1e-15);
                    }
                    Adaptation::KickPlaneRaised { from, to } => {
                        assert!(to > from && (cand.planner.kick_height - to).abs() < 1e-15);
                    }
                    Adaptation::SpeedLowered { from, to } => {
                        assert!(to < from && (cand.request.speed - to).abs() < 1e-15);
                    }
                    Adaptation::AnkleHeldAtLimit { .. }
                    | Adaptation::LeanedForward { .. }
                    | Adaptation::SupportArmRaised { .. }
                    | Adaptation::SupportArmRaisedToReach { .. }
                    | Adaptation::TorsoRolled { .. }
                    | Adaptation::TorsoRolledToReach { .. } => {
                        panic!("a candidate changes the request, not its execution");
                    }
                    Adaptation::DurationStretched { .. }
                    | Adaptation::DurationStretchedForRaise { .. }
                    | Adaptation::SpeedLoweredForServos { .. } => {
                        panic!("a stretch follows a candidate's plan, it is not one");
                    }
                }
            }
            assert!(cand.planner.validate().is_ok());
        }
    }

    #[test]
    fn a_stretch_names_a_lower_speed_at_the_ball_with_the_digits_that_show_it() {
        let text = |speed_to: f64| {
            Adaptation::DurationStretchedForRaise {
                from: 0.4,
                to: 0.8,
                speed_from: 1.0,
                speed_to,
            }
            .to_string()
        };
        assert!(
            text(0.9).contains("0.90 m/s instead of 1.00 m/s"),
            "{}",
            text(0.9)
        );
        assert!(
            text(0.9982).contains("0.998 m/s instead of 1.000 m/s"),
            "{}",
            text(0.9982)
        );
        assert!(
            text(0.9998).contains("the speed at the ball unchanged"),
            "{}",
            text(0.9998)
        );
    }

    #[test]
    fn only_curable_refusals_are_adapted() {
        let overlap = EngineError::Plan(PlanError::BallOverlapsFoot {
            x: 0.1,
            y: -0.1,
            foot: "kick",
            clearance: -0.01,
            radius: 0.05,
        });
        assert!(!adaptable(&overlap));
        let reach = EngineError::Plan(PlanError::ReferencePointOutOfReach {
            index: 1,
            name: "strike-out",
            distance: 0.2,
            reach: 0.19,
        });
        assert!(adaptable(&reach));
    }
}
