//! All parameters of a balanced kick, engine and simulated plant, in one serialisable struct.

use crate::control::lqr::LqrParams;
use crate::control::preview::PreviewParams;
use crate::estimation::EstimatorParams;
use crate::robot::posture::StandParams;
use crate::sim::world::PhysicsParams;
use crate::trajectory::PlannerParams;
use serde::{Deserialize, Serialize};

mod handover;

pub use handover::HandoverParams;

/// Which balancer runs the kick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// The cart-table preview controller (paper Section 3.3).
    #[default]
    Preview,
    /// The LQR balancer on coupled joint pairs (Section 3.2).
    Lqr,
}

impl ControllerKind {
    /// Lower-case name.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Preview => "preview",
            Self::Lqr => "lqr",
        }
    }
}

impl std::str::FromStr for ControllerKind {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "preview" | "cart-table" | "carttable" => Ok(Self::Preview),
            "lqr" => Ok(Self::Lqr),
            _ => Err(format!("unknown controller {s:?}: expected preview or lqr")),
        }
    }
}

/// What the balancer is given as the measured ZMP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ZmpFeedback {
    /// The centre of pressure of the feet's force-sensitive resistors when the plant has them and
    /// they carry at least a fifth of the weight; otherwise the inverse-dynamics ZMP of the
    /// estimated motion. The FSRs measure where the ground pushes; the estimate assumes a support
    /// sole welded to the floor and, twice differentiated from the encoders, carries every servo
    /// vibration and ball impact: fed back on the physics plant it runs away once the sole rocks on
    /// an edge (the default kick falls with it, and stays up with the FSRs).
    #[default]
    Fsr,
    /// Always the inverse-dynamics ZMP of the estimated motion (the paper's measurement, §3.1).
    Estimate,
}

/// What the arms do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ArmMode {
    /// Hold the stand posture.
    #[default]
    Hold,
    /// Swing the arms in opposition (LShoulderPitch +a, RShoulderPitch −a) during the kick so that
    /// the vertical moment on the support foot is cancelled (the original engine's idea).
    CounterRotate,
}

/// Arm behaviour.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ArmParams {
    /// Hold or counter-rotate. Default hold.
    pub mode: ArmMode,
    /// Fraction of the estimated vertical moment the arm acceleration demand cancels. Default 1.
    /// (The original engine used 0.25 with smoothing 0.1, which behind the servo delay and lag
    /// reduces the vertical moment by only a few per cent here; 1 and 0.5 reduce its RMS by
    /// 15–25 %.)
    pub gain: f64,
    /// Exponential smoothing factor of the arm acceleration demand (0 … 1]. Default 0.5.
    pub smoothing: f64,
    /// Largest arm swing |a|, rad. Default 0.6.
    pub max_angle: f64,
    /// The support-side arm raised sideways while the robot stands on one foot, where it helps,
    /// rad: the support ShoulderRoll turned outward by this angle from the stand posture
    /// (LShoulderRoll +, or RShoulderRoll −), on a half-cosine ramp over
    /// [`KickParams::shift_duration`] from the start of the weight shift, held through the kick,
    /// and lowered over the shift back. The arm's mass moves towards the support side, so the
    /// support hip carries the body over the foot with less HipRoll torque (static inverse
    /// dynamics of the lean over the left foot: LHipRoll 0.89 × its effort limit with the arms
    /// down, 0.77 × at 60°), and the torso leans less far, which moves the kick hip outwards.
    /// The default lean keeps the arms down; the arm is raised where the planned peak motor
    /// torque with the arms down exceeds the effort limit and the raise lowers it
    /// ([`super::Adaptation::SupportArmRaised`]), or where the kick leg cannot follow with the
    /// arms down ([`super::Adaptation::SupportArmRaisedToReach`]); the lean and the kick hip are
    /// then computed with the arm raised. Default 0: never raised. [`SUPPORT_ROLL`] (60°) takes
    /// the paper's ±25° kicks' peak torque ratio on the physics plant from 1.10–1.12 to
    /// 0.99–1.03 (30° and 45°: up to 1.04) and the planner's acceptance of the coverage grid
    /// from 47.5 to 52.6 %, but the kick at a ball in front of the gap between the feet (0.17,
    /// −0.05) m, raised for its planned 1.08 ×, then touches the support foot on the physics
    /// plant with its CoP at the sole's edge and 1.10 × (0.96 × with the arms down): not yet the
    /// default. At most the joint's range minus the stand's angle (NAO: 76° − 8° = 68°).
    pub support_roll: f64,
}

/// The default [`ArmParams::support_roll`]: 60°, rad.
pub const SUPPORT_ROLL: f64 = std::f64::consts::FRAC_PI_3;

impl Default for ArmParams {
    fn default() -> Self {
        Self {
            mode: ArmMode::Hold,
            gain: 1.0,
            smoothing: 0.5,
            max_angle: 0.6,
            support_roll: 0.0,
        }
    }
}

/// The simulated robot: joint servos and sensors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlantParams {
    /// Cycles between sending a command and the joint starting to follow it. Default 2 (24 ms at
    /// 12 ms; the original engine modelled 40 ms at 10 ms including the sensor path).
    pub delay_cycles: usize,
    /// The part of one more cycle the delay lasts, in [0, 1): the delay is
    /// (`delay_cycles` + `delay_fraction`)·ΔT. Default 0. [`KickParams::with_cycle_time`] sets it
    /// so that the delay keeps its duration at every cycle time (24 ms at 15.8 ms: 1.519 cycles).
    pub delay_fraction: f64,
    /// Time constant of each joint's first-order lag behind its (linearly interpolated) command,
    /// s. Default 0.015.
    pub time_constant: f64,
    /// Joint speeds are limited to this fraction of the model's velocity limits. Default 1.
    pub velocity_scale: f64,
    /// Joint accelerations are limited to this multiple of v_max/τ (the lag's acceleration when
    /// it starts from rest towards a target beyond full speed: 427 rad/s² for a 6.4 rad/s joint
    /// and τ = 15 ms). Default 1.
    pub acceleration_scale: f64,
    /// Encoder noise σ, rad. Default 5e-4.
    pub encoder_noise: f64,
    /// Encoder quantum, rad. Default 2π/4096.
    pub encoder_resolution: f64,
    /// Gyroscope noise σ per axis, rad/s. Default 0.01.
    pub gyro_noise: f64,
    /// Integration substeps per cycle; at least ⌈dt / 1 ms⌉ are used, so that the true ZMP is
    /// checked at least every millisecond. The lag is integrated exactly for the interpolated
    /// command; substeps resolve when the velocity and acceleration limits start and stop
    /// holding. Default 4 (12 at 12 ms by the 1 ms rule).
    pub substeps: usize,
}

impl Default for PlantParams {
    fn default() -> Self {
        Self {
            delay_cycles: 2,
            delay_fraction: 0.0,
            time_constant: 0.015,
            velocity_scale: 1.0,
            acceleration_scale: 1.0,
            encoder_noise: 5e-4,
            encoder_resolution: std::f64::consts::TAU / 4096.0,
            gyro_noise: 0.01,
            substeps: 4,
        }
    }
}

/// Every parameter of a kick: timing, planner, stand posture, ZMP reference, both balancers,
/// estimator, arms and the simulated plant. Missing fields take their defaults when deserialised.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KickParams {
    /// Motion cycle, s. Default 0.012 (NAO V6, 83.3 Hz); 0.010 for older NAOs.
    pub cycle_time: f64,
    /// The balancer. Default preview.
    pub controller: ControllerKind,
    /// Kick-foot trajectory planner.
    pub planner: PlannerParams,
    /// Recompute the planner's start pose, kick hip and strike-out circle centre from the stand
    /// posture below (and its lean over the support foot), so the plan matches the executed kick.
    /// Default true.
    pub derive_planner_geometry: bool,
    /// When the requested kick cannot be executed (out of reach, a kick-leg joint beyond its
    /// limit, the feet too close), build the nearest one that can — strike-out or
    /// follow-through shortened, the push after the ball or the contact segment shortened, kick
    /// plane raised, speed lowered — and report each change
    /// ([`crate::engine::adapt`]). Default true; false refuses instead.
    pub adapt: bool,
    /// Stand posture at the start and end; its COM height is the cart-table c_z.
    pub stand: StandParams,
    /// Target ZMP on the support sole: forward of the ankle, m. Default 0.0175 (see
    /// [`crate::robot::posture::lean_target`]: behind the sole's middle, away from the toe edge
    /// the kick's swing-out pushes the centre of pressure to).
    pub zmp_target_forward: f64,
    /// Target ZMP on the support sole: towards the other foot, m. Default 0.008 (see
    /// [`crate::robot::posture::lean_target`]).
    pub zmp_target_inward: f64,
    /// Duration of each ZMP shift ramp, s. Default 1.0 (original: 1001 ms).
    pub shift_duration: f64,
    /// While on one foot the torso rolls about its own x axis by this angle, its top toward the
    /// support foot, rad: R_support_from_torso = R_stand · Rₓ(∓φ) (− over the left foot, + over
    /// the right), ramped in and out with the support arm's raise (half-cosine over
    /// [`Self::shift_duration`], [`crate::robot::posture::lean_posture`]). The torso then
    /// hangs less of its weight beside the support hip, and the support HipRoll, the joint
    /// nearest its effort limit on the sideways kicks, holds less; the kick hip rises. The
    /// torso is rolled where the planned peak motor torque upright exceeds 0.95 × the effort
    /// limit and the roll lowers it ([`super::Adaptation::TorsoRolled`]; the balancer adds
    /// 4–6 % to the plan), or where the kick leg cannot follow upright
    /// ([`super::Adaptation::TorsoRolledToReach`]); the lean and the kick hip are then those of
    /// the rolled torso. Default 0.12 (6.9°). On the physics plant (measured 2026-12-25) it takes
    /// the paper's ±25° kicks from 1.09–1.10 to 0.90–0.92 × the effort limit and its straight
    /// kicks from 0.98–1.01 to 0.80–0.87 ×, and makes the paper's 50° kicks executable; the
    /// default kick's speed is then bounded by the reach (eq. 7: 0.84 m/s) rather than by the
    /// servos (0.88 m/s). 0 is the paper's upright torso. Valid 0 ≤ φ ≤ 0.2 rad (11.5°).
    pub torso_roll: f64,
    /// Balance condition: ZMP within this distance of the ramp's end value, m. Default 0.003.
    pub settle_tolerance: f64,
    /// Balance condition: ZMP slower than this, m/s. Default 0.1 (1.2 mm per 12 ms cycle).
    pub settle_speed: f64,
    /// A shift phase ends at the latest this long after its ramp, s. Default 1.0.
    pub settle_timeout: f64,
    /// Time constant of the low-pass filter on the estimated ZMP used for the balance condition,
    /// s. Default 0.05.
    pub settle_filter: f64,
    /// Duration of lowering the kick foot from r₅ to the touchdown height above the ground
    /// ([`HandoverParams::touchdown_height`]), s. Default 0.25.
    pub lower_duration: f64,
    /// Unloading before the lift, the slow touchdown after the lowering.
    pub handover: HandoverParams,
    /// The kick foot's solid keeps at least this distance from the support foot's along its
    /// whole commanded path ([`crate::engine::collision`]), or the kick is refused, m. Default
    /// 0.010. The feet of the stand are 22.5 mm apart.
    pub foot_clearance: f64,
    /// The fastest the clearance raise ([`crate::engine::collision`]) lifts the kick foot over
    /// the support foot, m/s: its flanks and its fade-in widen until no part of it rises faster.
    /// Default 0.3. The formerly fixed 60 ms fade-in lifted the foot 42 mm at about 1 m/s and
    /// asked the knee for 2.3 × its velocity limit; the servos lagged and outward kicks met the
    /// ball in their wind-up (146 of the coverage benchmark's covered kicks sent it > 5° off).
    /// Measured on the right-foot T 0.9 s kicks of the coverage benchmark (both plants, both
    /// balancers): 0.25 m/s stretches slow kicks beyond where their legs balance (the kick at
    /// (0.16, 0.0) m, T 1.8 s, falls), 0.4 m/s still meets the ball early at −45°.
    pub foot_raise_speed: f64,
    /// How far beyond a joint limit the kick leg may be asked to go before the kick is refused (or
    /// adapted), rad, except for the airborne ankles (below). Within it the joint is held at its
    /// limit: a hip or knee joint then moves the foot off its path, an ankle on the ground tilts
    /// the sole. Default 0: a kick the engine accepts keeps these joints within their limits along
    /// the whole planned path (the coverage benchmark: 52.5 % of its requests accepted, against
    /// 52.7 % with the former 0.05).
    pub joint_limit_tolerance: f64,
    /// While the kick foot is more than 10 mm above the ground its ankle joints may stay at their
    /// limits and let the sole tilt by up to this much instead of refusing the kick, rad. The
    /// ankles only orient the foot, so the foot's path is unaffected; leaning over the support foot
    /// already tilts the kick leg outwards by about 20°, which puts the NAO's AnkleRoll
    /// (−44° … 22.8°) near its limit before the foot moves. Default 0.35 (20°). Never silent: the
    /// plan reports the largest tilt ([`crate::engine::Adaptation::AnkleHeldAtLimit`]). A flat
    /// sole within 2° (0.035) accepts 22.5 % of the coverage benchmark's requests, 5° 27.3 %,
    /// 10° 36.2 %, 20° 52.5 %: the NAO's outward AnkleRoll range is what limits where a
    /// flat-footed kick can reach.
    pub airborne_sole_tilt: f64,
    /// The largest speed of a kick-leg joint along the planned path, as a multiple of its
    /// velocity limit (with the torso held in the lean), before the kick is refused or adapted
    /// (lower speed, shorter strike-out …). Default `None`: not enforced, only reported — the
    /// paper's kick speeds ask the NAO's ankles for up to 1.4 × their URDF velocity limits
    /// (no-load speeds), which the servos' velocity and torque limits then cut.
    pub max_joint_speed_ratio: Option<f64>,
    /// Where the kick leg's fastest joint outside the ball contact would move faster than this
    /// multiple of its velocity limit, the engine stretches the kick-foot trajectory's duration
    /// T (up to [`crate::engine::adapt::STRETCH_MAX`] × T) towards it
    /// ([`crate::engine::Adaptation::DurationStretched`], [`crate::engine::adapt`]): the
    /// strike-out, the approach, the swing-out and the retraction share T, the ball contact
    /// Δ₂ = (λ₁ + λ₂)/v does not, so the stretch slows the wind-up and the return; the longer
    /// curve may leave the leg's reach, and eq. 7 then lowers the speed at the ball (to no less
    /// than [`crate::engine::adapt::SLOWEST`] of it). Default 1.5: on the coverage benchmark's
    /// right-foot T 0.9 s kicks, 98 % of those whose fastest joint stays below 1.4 × its limit
    /// are balanced on the servo plant with both balancers, 25 % of those above 2 × (the servos'
    /// velocity limits cut such a command, and the motion lags it and the balancer's model);
    /// with the stretch 38.1 % of the counted requests are balanced there instead of 32.2 %.
    /// `None`: never stretched.
    pub stretch_joint_speed_ratio: Option<f64>,
    /// Where the kick leg's fastest joint in the ball contact would move faster than this
    /// multiple of its velocity limit, the engine lowers the speed at the ball
    /// ([`crate::engine::Adaptation::SpeedLoweredForServos`]): the
    /// contact segment runs at the requested speed, so only a slower foot slows it; to no less
    /// than [`crate::engine::adapt::SLOWEST`] of it. Default 1.2 (measured on the physics
    /// plant): at v = 1 m/s the paper's straight kicks turn the kick ankle at 1.31–1.45 × its
    /// no-load speed in the contact, the fast kick (T 0.75 s, v 1.3 m/s) at 1.85 ×; the servo
    /// falls 16–25° behind, and its catching up as the swing-out stops drives the centre of
    /// pressure to the toe (the default kick with LQR 6.7 mm from the edge, its support ankle
    /// at 1.16 × its effort limit; the fast kick at the edge). Held at 1.2 × the kicks keep
    /// 10–18 mm and the fast kick 12–14 mm; at 1.0 × the fast kick would need 0.70 m/s, below
    /// the floor. `None`: never lowered.
    pub contact_joint_speed_ratio: Option<f64>,
    /// The largest motor torque along the planned path while the kick foot is in the air, as a
    /// multiple of the joint's effort limit (URDF, `nao-model.md` §4), by inverse dynamics with
    /// the torso held in the lean, before the kick is refused or adapted (lower speed, shorter
    /// strike-out …). `None`: not enforced, only reported.
    pub max_torque_ratio: Option<f64>,
    /// The measured ZMP fed back to the balancer. Default FSR (falls back to the estimate on a
    /// plant without FSRs, such as the servo plant).
    pub zmp_feedback: ZmpFeedback,
    /// Preview controller.
    pub preview: PreviewParams,
    /// Passes of Kajita's multibody correction of the preview reference (Kajita et al. 2003, the
    /// second stage of their preview control): the planned kick is rehearsed kinematically, the
    /// difference Δ between the inverse-dynamics ZMP and the cart-table ZMP of that motion is
    /// computed, and the preview controller is given p_ref − Δ, so that the multibody ZMP rather
    /// than the cart-table ZMP follows the reference. 0 is the paper's plain cart-table
    /// controller. Default 1 (more passes overshoot: the correction of the corrected motion
    /// includes the torso motion it caused, and the iteration does not converge monotonically).
    pub multibody_passes: usize,
    /// LQR balancer.
    pub lqr: LqrParams,
    /// Joint-motion estimation.
    pub estimator: EstimatorParams,
    /// Arms.
    pub arms: ArmParams,
    /// The simulated robot.
    pub plant: PlantParams,
    /// The physics world of the physics plant (servos, feet, ball, contacts); the servo plant
    /// ignores it.
    pub physics: PhysicsParams,
}

/// A delay of n + f cycles of `old` s in cycles of `dt` s: whole cycles and the fraction of one
/// more, (n + f)·old/dt (unchanged where either cycle is not a positive number).
fn rescale_delay(n: usize, f: f64, old: f64, dt: f64) -> (usize, f64) {
    if !(dt.is_finite() && dt > 0.0 && old.is_finite() && old > 0.0 && f.is_finite()) {
        return (n, f);
    }
    #[allow(clippy::cast_precision_loss)]
    let delay = (n as f64 + f) * old / dt;
    let whole = (delay + 1e-9).floor().clamp(0.0, 1e6);
    let fraction = (delay - whole).clamp(0.0, 1.0);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let whole = whole as usize;
    if fraction < 1e-9 {
        (whole, 0.0)
    } else {
        (whole, fraction)
    }
}

impl Default for KickParams {
    fn default() -> Self {
        Self {
            cycle_time: 0.012,
            controller: ControllerKind::Preview,
            planner: PlannerParams::default(),
            derive_planner_geometry: true,
            adapt: true,
            stand: StandParams::default(),
            zmp_target_forward: 0.0175,
            zmp_target_inward: 0.008,
            shift_duration: 1.0,
            settle_tolerance: 0.003,
            settle_speed: 0.1,
            settle_timeout: 1.0,
            settle_filter: 0.05,
            torso_roll: 0.12,
            lower_duration: 0.25,
            handover: HandoverParams::default(),
            foot_clearance: 0.010,
            foot_raise_speed: 0.3,
            joint_limit_tolerance: 0.0,
            airborne_sole_tilt: 0.35,
            max_joint_speed_ratio: None,
            stretch_joint_speed_ratio: Some(1.5),
            contact_joint_speed_ratio: Some(1.2),
            max_torque_ratio: None,
            zmp_feedback: ZmpFeedback::Fsr,
            preview: PreviewParams::default(),
            multibody_passes: 1,
            lqr: LqrParams::default(),
            estimator: EstimatorParams::default(),
            arms: ArmParams::default(),
            plant: PlantParams::default(),
            physics: PhysicsParams::default(),
        }
    }
}

/// A parameter that is out of range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid kick parameter {name} = {}: {expected}", crate::display::Num(*.value))]
pub struct InvalidParameter {
    /// Parameter path, e.g. `"plant.time_constant"`.
    pub name: &'static str,
    /// Its value.
    pub value: f64,
    /// What would be valid.
    pub expected: &'static str,
}

impl KickParams {
    /// The default parameters for a NAO `version`: the V6's motion cycle is 12 ms (83.3 Hz), the
    /// V5's 10 ms (100 Hz); the rest is the same.
    #[must_use]
    pub fn defaults_for(version: crate::robot::NaoVersion) -> Self {
        let cycle_time = match version {
            crate::robot::NaoVersion::V5 => 0.010,
            crate::robot::NaoVersion::V6 => 0.012,
        };
        Self::default().with_cycle_time(cycle_time)
    }

    /// These parameters at motion cycle `dt` (s), with every parameter counted in cycles rescaled
    /// to keep its duration: the servo delay and the estimator's model of it
    /// (`plant.delay_cycles` + `plant.delay_fraction`, `estimator.delay_cycles` +
    /// `estimator.delay_fraction`; by default 2 cycles = 24 ms) exactly, as whole cycles and a
    /// fraction of one more ((n + f)·ΔT/dt: 24 ms at 15.8 ms is 1 + 0.519 cycles; rounded to whole
    /// cycles, 31.6 ms of delay made the cart-table preview balancer oscillate at half the cycle
    /// rate and the default kick fall off its support polygon at 15.7–15.9 ms), and both
    /// balancers' horizons (`preview.horizon`, `lqr.horizon`; by default 50 cycles = 0.6 s): a
    /// count n at ΔT becomes round(n·ΔT/dt) (halves round down), at least 1. The weights stay:
    /// they are per cycle on both sides of each balancer's trade-off.
    /// So a kick behaves the same in time at every cycle time; with only `cycle_time` changed, the
    /// default kick loses its balance below 8 ms and above 13 ms (a 2-cycle delay at 14 ms is
    /// 28 ms; a 50-cycle preview at 5 ms sees 0.25 s ahead).
    #[must_use]
    pub fn with_cycle_time(&self, dt: f64) -> Self {
        let old = self.cycle_time;
        let rescale = |n: usize, at_least: usize| -> usize {
            if !(dt.is_finite() && dt > 0.0 && old.is_finite() && old > 0.0) {
                return n;
            }
            #[allow(clippy::cast_precision_loss)]
            let x = n as f64 * old / dt;
            let down = x.floor();
            let k = if x - down <= 0.5 + 1e-9 {
                down
            } else {
                down + 1.0
            };
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = k.clamp(0.0, 1e6) as usize;
            k.max(at_least)
        };
        let mut p = *self;
        p.cycle_time = dt;
        (p.plant.delay_cycles, p.plant.delay_fraction) =
            rescale_delay(self.plant.delay_cycles, self.plant.delay_fraction, old, dt);
        (p.estimator.delay_cycles, p.estimator.delay_fraction) = rescale_delay(
            self.estimator.delay_cycles,
            self.estimator.delay_fraction,
            old,
            dt,
        );
        p.preview.horizon = rescale(self.preview.horizon, 1);
        p.lqr.horizon = rescale(self.lqr.horizon, 1);
        p
    }

    /// Checks every engine and plant parameter (the planner, stand and preview parameters are
    /// checked where they are used).
    ///
    /// # Errors
    /// [`InvalidParameter`] naming the first bad parameter.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        #[allow(clippy::cast_precision_loss)]
        let checks: [(&'static str, f64, bool, &'static str); 35] = [
            (
                "cycle_time",
                self.cycle_time,
                (0.002..=0.03).contains(&self.cycle_time),
                "2 ms ≤ dt ≤ 30 ms (where the default kick balances with both balancers)",
            ),
            (
                "zmp_target_forward",
                self.zmp_target_forward,
                self.zmp_target_forward.abs() <= 0.1,
                "|x| ≤ 0.1 m (on the sole)",
            ),
            (
                "zmp_target_inward",
                self.zmp_target_inward,
                self.zmp_target_inward.abs() <= 0.05,
                "|y| ≤ 0.05 m (on the sole)",
            ),
            (
                "shift_duration",
                self.shift_duration,
                (0.05..=10.0).contains(&self.shift_duration),
                "0.05 s ≤ T ≤ 10 s",
            ),
            (
                "torso_roll",
                self.torso_roll,
                (0.0..=0.2).contains(&self.torso_roll),
                "0 ≤ φ ≤ 0.2 rad (11.5°)",
            ),
            (
                "settle_tolerance",
                self.settle_tolerance,
                self.settle_tolerance > 0.0 && self.settle_tolerance <= 0.05,
                "0 < tol ≤ 0.05 m",
            ),
            (
                "settle_speed",
                self.settle_speed,
                self.settle_speed > 0.0 && self.settle_speed <= 10.0,
                "0 < v ≤ 10 m/s",
            ),
            (
                "settle_timeout",
                self.settle_timeout,
                (0.0..=10.0).contains(&self.settle_timeout),
                "0 ≤ T ≤ 10 s",
            ),
            (
                "settle_filter",
                self.settle_filter,
                self.settle_filter > 0.0 && self.settle_filter <= 1.0,
                "0 < τ ≤ 1 s",
            ),
            (
                "lower_duration",
                self.lower_duration,
                (0.01..=5.0).contains(&self.lower_duration),
                "0.01 s ≤ T ≤ 5 s",
            ),
            (
                "foot_clearance",
                self.foot_clearance,
                (0.0..=0.02).contains(&self.foot_clearance),
                "0 ≤ clearance ≤ 0.02 m (the feet of the stand are 22.5 mm apart)",
            ),
            (
                "foot_raise_speed",
                self.foot_raise_speed,
                (0.05..=5.0).contains(&self.foot_raise_speed),
                "0.05 m/s ≤ v ≤ 5 m/s",
            ),
            (
                "joint_limit_tolerance",
                self.joint_limit_tolerance,
                (0.0..=0.5).contains(&self.joint_limit_tolerance),
                "0 ≤ tol ≤ 0.5 rad",
            ),
            (
                "airborne_sole_tilt",
                self.airborne_sole_tilt,
                (0.0..=0.8).contains(&self.airborne_sole_tilt),
                "0 ≤ tilt ≤ 0.8 rad",
            ),
            (
                "max_joint_speed_ratio",
                self.max_joint_speed_ratio.unwrap_or(1.0),
                self.max_joint_speed_ratio
                    .is_none_or(|r| r.is_finite() && (0.1..=10.0).contains(&r)),
                "0.1 ≤ ratio ≤ 10, or null (not enforced)",
            ),
            (
                "stretch_joint_speed_ratio",
                self.stretch_joint_speed_ratio.unwrap_or(1.0),
                self.stretch_joint_speed_ratio
                    .is_none_or(|r| r.is_finite() && (1.0..=10.0).contains(&r)),
                "1 ≤ ratio ≤ 10, or null (never stretched)",
            ),
            (
                "contact_joint_speed_ratio",
                self.contact_joint_speed_ratio.unwrap_or(1.0),
                self.contact_joint_speed_ratio
                    .is_none_or(|r| r.is_finite() && (1.0..=10.0).contains(&r)),
                "1 ≤ ratio ≤ 10, or null (never lowered)",
            ),
            (
                "max_torque_ratio",
                self.max_torque_ratio.unwrap_or(1.0),
                self.max_torque_ratio
                    .is_none_or(|r| r.is_finite() && (0.1..=10.0).contains(&r)),
                "0.1 ≤ ratio ≤ 10, or null (not enforced)",
            ),
            (
                "multibody_passes",
                self.multibody_passes as f64,
                self.multibody_passes <= 10,
                "0 … 10",
            ),
            (
                "arms.gain",
                self.arms.gain,
                (0.0..=1.0).contains(&self.arms.gain),
                "0 ≤ gain ≤ 1",
            ),
            (
                "arms.smoothing",
                self.arms.smoothing,
                self.arms.smoothing > 0.0 && self.arms.smoothing <= 1.0,
                "0 < α ≤ 1",
            ),
            (
                "arms.max_angle",
                self.arms.max_angle,
                (0.0..=1.5).contains(&self.arms.max_angle),
                "0 ≤ a ≤ 1.5 rad",
            ),
            (
                "arms.support_roll",
                self.arms.support_roll,
                (0.0..=1.2).contains(&self.arms.support_roll),
                "0 ≤ roll ≤ 1.2 rad (and within the ShoulderRoll's range from the stand)",
            ),
            (
                "plant.delay_cycles",
                self.plant.delay_cycles as f64,
                self.plant.delay_cycles <= 20,
                "0 … 20 cycles",
            ),
            (
                "plant.delay_fraction",
                self.plant.delay_fraction,
                (0.0..1.0).contains(&self.plant.delay_fraction),
                "0 ≤ f < 1 (of a cycle)",
            ),
            (
                "plant.time_constant",
                self.plant.time_constant,
                self.plant.time_constant > 0.0 && self.plant.time_constant <= 1.0,
                "0 < τ ≤ 1 s",
            ),
            (
                "plant.velocity_scale",
                self.plant.velocity_scale,
                self.plant.velocity_scale > 0.0 && self.plant.velocity_scale <= 10.0,
                "0 < scale ≤ 10",
            ),
            (
                "plant.acceleration_scale",
                self.plant.acceleration_scale,
                self.plant.acceleration_scale > 0.0 && self.plant.acceleration_scale <= 100.0,
                "0 < scale ≤ 100",
            ),
            (
                "plant.encoder_noise",
                self.plant.encoder_noise,
                (0.0..=0.1).contains(&self.plant.encoder_noise),
                "0 ≤ σ ≤ 0.1 rad",
            ),
            (
                "plant.encoder_resolution",
                self.plant.encoder_resolution,
                (0.0..=0.1).contains(&self.plant.encoder_resolution),
                "0 ≤ Δ ≤ 0.1 rad",
            ),
            (
                "plant.gyro_noise",
                self.plant.gyro_noise,
                (0.0..=1.0).contains(&self.plant.gyro_noise),
                "0 ≤ σ ≤ 1 rad/s",
            ),
            (
                "plant.substeps",
                self.plant.substeps as f64,
                (1..=1000).contains(&self.plant.substeps),
                "1 … 1000",
            ),
            (
                "estimator.process_jerk",
                self.estimator.process_jerk,
                self.estimator.process_jerk > 0.0 && self.estimator.process_jerk <= 1e9,
                "0 < q ≤ 1e9",
            ),
            (
                "estimator.delay_cycles",
                self.estimator.delay_cycles as f64,
                self.estimator.delay_cycles <= 20,
                "0 … 20 cycles",
            ),
            (
                "estimator.delay_fraction",
                self.estimator.delay_fraction,
                (0.0..1.0).contains(&self.estimator.delay_fraction),
                "0 ≤ f < 1 (of a cycle)",
            ),
        ];
        for (name, value, ok, expected) in checks {
            if !(value.is_finite() && ok) {
                return Err(InvalidParameter {
                    name,
                    value,
                    expected,
                });
            }
        }
        for (name, value) in [
            (
                "estimator.encoder_variance",
                self.estimator.encoder_variance,
            ),
            ("estimator.gyro_variance", self.estimator.gyro_variance),
            (
                "estimator.encoder_resolution",
                self.estimator.encoder_resolution,
            ),
        ] {
            if !(value.is_finite() && (0.0..=1.0).contains(&value)) {
                return Err(InvalidParameter {
                    name,
                    value,
                    expected: "0 ≤ value ≤ 1",
                });
            }
        }
        if !(self.estimator.encoder_variance + self.estimator.encoder_resolution.powi(2) > 0.0) {
            return Err(InvalidParameter {
                name: "estimator.encoder_variance",
                value: self.estimator.encoder_variance,
                expected: "> 0 (or a positive encoder resolution)",
            });
        }
        if let Err((name, value, expected)) = self.handover.validate() {
            return Err(InvalidParameter {
                name,
                value,
                expected,
            });
        }
        if let Err((name, value, expected)) = self.physics.validate() {
            return Err(InvalidParameter {
                name,
                value,
                expected,
            });
        }
        if let Err((name, value, expected)) = self.lqr.validate() {
            return Err(InvalidParameter {
                name,
                value,
                expected,
            });
        }
        Ok(())
    }
}
