//! The ball: a solid sphere with rolling resistance, its launch off the kick foot, and its roll
//! to rest.
//!
//! **Rolling resistance.** rapier has none, so a couple τ_r opposite to the ball's horizontal
//! spin acts while the ball touches the ground. For a ball rolling without slipping (v = ω r),
//! m v̇ = −f and I ω̇ = f r − τ_r with I = 2/5 m r² give v̇ = −τ_r / (r (m + I/r²)), so
//! τ_r = (7/5) m r a makes it decelerate by exactly a. Below a spin of ω_ε the couple fades
//! linearly (τ = −τ_r ω/ω_ε), so that it stops the ball instead of reversing it.
//!
//! **Launch.** The ball is launched when it leaves the kick foot after their first touch: its
//! velocity then is the launch velocity, its horizontal direction the launch direction.
//!
//! **Roll to rest.** When the robot has finished, the ball alone (on the same ground) is followed
//! until its speed falls below 1 mm/s or `physics.ball_time` has passed.

use crate::convert::{na_vec3, vec3};
use crate::robot::{BALL, GROUND, LEFT_FOOT, RIGHT_FOOT, groups};
use kick_core::sim::world::{BallOutcome, BallParams, BallPathPoint, PhysicsParams};
use nalgebra::{Vector2, Vector3};
use rapier3d_f64::glamx::DVec3;
use rapier3d_f64::prelude::{
    CoefficientCombineRule, ColliderBuilder, ColliderHandle, MassProperties, PhysicsWorld,
    RigidBodyBuilder, RigidBodyHandle,
};

/// Spin below which the rolling-resistance couple fades, rad/s (1 mm/s of rolling for the SPL
/// ball).
const SPIN_EPSILON: f64 = 0.02;
/// A ball slower than this has stopped, m/s.
const STOPPED: f64 = 0.001;

/// The ball's collider: a sphere of radius `r` with mass `params.mass` (solid: I = 2/5 m r²),
/// its friction and restitution deciding its contacts (minimum friction, maximum restitution
/// with the other collider's).
pub(crate) fn ball_collider(r: f64, params: &BallParams) -> ColliderBuilder {
    let inertia = 0.4 * params.mass * r * r;
    ColliderBuilder::ball(r)
        .mass_properties(MassProperties::new(
            DVec3::ZERO,
            params.mass,
            DVec3::splat(inertia),
        ))
        .friction(params.friction)
        .friction_combine_rule(CoefficientCombineRule::Min)
        .restitution(params.restitution)
        .restitution_combine_rule(CoefficientCombineRule::Max)
        .collision_groups(groups(BALL, GROUND | LEFT_FOOT | RIGHT_FOOT))
}

/// The rolling-resistance couple's magnitude τ_r = (7/5) m r a, N·m.
pub(crate) fn rolling_couple(r: f64, params: &BallParams) -> f64 {
    1.4 * params.mass * r * params.rolling_deceleration
}

/// Applies the rolling resistance (module documentation) for the next step, if the ball touches
/// the ground.
pub(crate) fn rolling_resistance(
    world: &mut PhysicsWorld,
    ball: RigidBodyHandle,
    ground: ColliderHandle,
    ball_collider: ColliderHandle,
    r: f64,
    params: &BallParams,
) {
    let on_ground = world
        .narrow_phase
        .contact_pair(ground, ball_collider)
        .is_some_and(rapier3d_f64::geometry::ContactPair::has_any_active_contact);
    let body = &mut world.bodies[ball];
    body.reset_torques(false);
    if !on_ground {
        return;
    }
    let w = body.angvel();
    let spin = DVec3::new(w.x, w.y, 0.0);
    let n = spin.length();
    if n == 0.0 {
        return;
    }
    let couple = rolling_couple(r, params);
    let torque = -spin * (couple / n.max(SPIN_EPSILON));
    body.add_torque(torque, false);
}

/// The ball's first touch by the kick foot and its launch.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct BallTrack {
    /// When the kick foot first touched the ball, s.
    pub touch: Option<f64>,
    /// The ball's velocity when it first left the foot, m/s.
    pub launch: Option<Vector3<f64>>,
    /// How many separate times the foot touched the ball (a touch begins when the foot pushes
    /// the ball after a substep in which it did not).
    pub touches: usize,
    /// The ball's velocity when it last left the foot, m/s.
    pub last_launch: Option<Vector3<f64>>,
    /// Whether the foot pushed the ball in the previous substep.
    touching: bool,
    /// At the first touch: the contact normal from the foot into the ball (unit) and the
    /// velocity of the foot's contact point, m/s.
    pub strike: Option<(Vector3<f64>, Vector3<f64>)>,
}

impl BallTrack {
    /// Records a substep at `t`: whether the kick foot pushes the ball, and its velocity.
    pub(crate) fn update(&mut self, t: f64, touching: bool, velocity: &Vector3<f64>) {
        if touching && self.touch.is_none() {
            self.touch = Some(t);
        }
        if touching && !self.touching {
            self.touches += 1;
        }
        if !touching && self.touching {
            if self.launch.is_none() {
                self.launch = Some(*velocity);
            }
            self.last_launch = Some(*velocity);
        }
        self.touching = touching;
    }

    /// The outcome, if the ball was touched: launch from this track, rest at `rest`, the
    /// direction error against `demanded` (rad).
    pub(crate) fn outcome(
        &self,
        start: &Vector2<f64>,
        rest: &Vector2<f64>,
        demanded: f64,
        stopped: bool,
        params: &BallParams,
    ) -> Option<BallOutcome> {
        let contact_time = self.touch?;
        let v = self.launch.unwrap_or_else(Vector3::zeros);
        let direction = kick_core::math::atan2(v.y, v.x).to_degrees();
        let last = self.last_launch.unwrap_or(v);
        let (normal, foot) = self.strike.unwrap_or((Vector3::zeros(), Vector3::zeros()));
        let predicted =
            kick_core::impact::launch_velocity(&normal, &foot, params.restitution, params.friction);
        let (predicted_direction, predicted_speed) = kick_core::impact::horizontal(&predicted);
        Some(BallOutcome {
            contact_time,
            launch_velocity: [v.x, v.y, v.z],
            launch_speed: v.xy().norm(),
            launch_direction: direction,
            direction_error: normalise_degrees(direction - demanded.to_degrees()),
            rest_position: [rest.x, rest.y],
            distance: (rest - start).norm(),
            stopped,
            contact_normal: [normal.x, normal.y, normal.z],
            foot_velocity_at_contact: [foot.x, foot.y, foot.z],
            predicted_launch_velocity: [predicted.x, predicted.y, predicted.z],
            predicted_launch_direction: predicted_direction,
            predicted_launch_speed: predicted_speed,
            touches: self.touches,
            last_launch_velocity: [last.x, last.y, last.z],
            last_launch_speed: last.xy().norm(),
            last_launch_direction: kick_core::math::atan2(last.y, last.x).to_degrees(),
        })
    }
}

/// An angle in degrees normalised to (−180°, 180°].
#[must_use]
pub fn normalise_degrees(a: f64) -> f64 {
    let r = a.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}

/// The ball alone on the ground after the robot has finished, followed until it stops or
/// `physics.ball_time` has passed, a slice of steps at a time ([`BallRoll::roll`]).
pub(crate) struct BallRoll {
    world: PhysicsWorld,
    ball: RigidBodyHandle,
    ground: ColliderHandle,
    collider: ColliderHandle,
    r: f64,
    params: BallParams,
    h: f64,
    t0: f64,
    stride: usize,
    steps: usize,
    k: usize,
    stopped: bool,
}

impl BallRoll {
    /// The roll from `start` (position, velocity, spin) at kick time `t0`, its path sampled every
    /// `every` seconds.
    pub(crate) fn new(
        start: (Vector3<f64>, Vector3<f64>, Vector3<f64>),
        r: f64,
        physics: &PhysicsParams,
        t0: f64,
        every: f64,
    ) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = DVec3::new(0.0, 0.0, -crate::plant::GRAVITY);
        let ip = &mut world.integration_parameters;
        ip.dt = physics.substep;
        // As in the robot's world (`PhysicsPlant::build_world`): a fresh narrow phase every step.
        ip.contact_recycling = false;
        ip.static_contact_softness.natural_frequency = physics.contact.natural_frequency;
        ip.static_contact_softness.damping_ratio = physics.contact.damping_ratio;
        let ground_body =
            world.insert_body(RigidBodyBuilder::fixed().translation(DVec3::new(0.0, 0.0, -0.5)));
        let ground = world.insert_collider(
            ColliderBuilder::cuboid(1000.0, 1000.0, 0.5)
                .friction(physics.foot.friction)
                .restitution(0.0)
                .collision_groups(groups(GROUND, BALL)),
            Some(ground_body),
        );
        let ball = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(vec3(&start.0))
                .linvel(vec3(&start.1))
                .angvel(vec3(&start.2))
                .ccd_enabled(true)
                .can_sleep(false),
        );
        let collider = world.insert_collider(ball_collider(r, &physics.ball), Some(ball));
        let h = physics.substep;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let steps = (physics.ball_time / h).ceil() as usize;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let stride = ((every / h).round() as usize).max(1);
        Self {
            world,
            ball,
            ground,
            collider,
            r,
            params: physics.ball,
            h,
            t0,
            stride,
            steps,
            k: 0,
            stopped: false,
        }
    }

    /// Runs up to `max_steps` steps, appending the ball's position to `path` every sample
    /// interval; returns whether the roll is over (the ball stopped or the time is up).
    pub(crate) fn roll(&mut self, max_steps: usize, path: &mut Vec<BallPathPoint>) -> bool {
        for _ in 0..max_steps {
            if self.done() {
                break;
            }
            self.k += 1;
            rolling_resistance(
                &mut self.world,
                self.ball,
                self.ground,
                self.collider,
                self.r,
                &self.params,
            );
            self.world.step();
            let body = &self.world.bodies[self.ball];
            if self.k.is_multiple_of(self.stride) {
                #[allow(clippy::cast_precision_loss)]
                path.push(BallPathPoint {
                    t: self.t0 + self.k as f64 * self.h,
                    position: na_vec3(body.translation()),
                });
            }
            if na_vec3(body.linvel()).norm() < STOPPED && body.translation().z < self.r + 0.001 {
                self.stopped = true;
            }
        }
        self.done()
    }

    /// Whether the roll is over.
    pub(crate) const fn done(&self) -> bool {
        self.stopped || self.k >= self.steps
    }

    /// Whether the ball stopped (rather than the time ran out).
    pub(crate) const fn stopped(&self) -> bool {
        self.stopped
    }

    /// The ball's position now.
    pub(crate) fn position(&self) -> Vector3<f64> {
        na_vec3(self.world.bodies[self.ball].translation())
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A world with the ground and the ball at `position` with velocity `v` and spin `w`.
    fn ball_world(
        position: Vector3<f64>,
        v: Vector3<f64>,
        w: Vector3<f64>,
    ) -> (
        PhysicsWorld,
        RigidBodyHandle,
        ColliderHandle,
        ColliderHandle,
    ) {
        let physics = PhysicsParams::default();
        let mut world = PhysicsWorld::new();
        world.gravity = DVec3::new(0.0, 0.0, -crate::plant::GRAVITY);
        world.integration_parameters.dt = physics.substep;
        world.integration_parameters.contact_recycling = false;
        let ground_body =
            world.insert_body(RigidBodyBuilder::fixed().translation(DVec3::new(0.0, 0.0, -0.5)));
        let ground = world.insert_collider(
            ColliderBuilder::cuboid(100.0, 100.0, 0.5)
                .friction(physics.foot.friction)
                .restitution(0.0)
                .collision_groups(groups(GROUND, BALL)),
            Some(ground_body),
        );
        let ball = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(vec3(&position))
                .linvel(vec3(&v))
                .angvel(vec3(&w))
                .ccd_enabled(true)
                .can_sleep(false),
        );
        let collider = world.insert_collider(ball_collider(0.05, &physics.ball), Some(ball));
        (world, ball, ground, collider)
    }

    #[test]
    fn a_dropped_ball_rebounds_as_its_restitution_says() {
        let r = 0.05;
        let e = PhysicsParams::default().ball.restitution;
        let (mut world, ball, ..) = ball_world(
            Vector3::new(0.0, 0.0, r + 0.2),
            Vector3::zeros(),
            Vector3::zeros(),
        );
        let (mut bounced, mut apex) = (false, 0.0f64);
        for _ in 0..1500 {
            world.step();
            let b = &world.bodies[ball];
            if b.linvel().z > 0.0 {
                bounced = true;
            }
            if bounced {
                apex = apex.max(b.translation().z - r);
                if b.linvel().z < 0.0 {
                    break;
                }
            }
        }
        // rebound height e²·h
        let expected = e * e * 0.2;
        assert!(bounced);
        assert!(
            (apex - expected).abs() < 0.05 * expected,
            "rebound {apex} m, expected {expected} m"
        );
    }

    #[test]
    fn a_rolling_ball_stops_where_its_deceleration_says() {
        let r = 0.05;
        let params = PhysicsParams::default();
        let v = 1.0;
        let mut path = Vec::new();
        let mut roll = BallRoll::new(
            (
                Vector3::new(0.0, 0.0, r),
                Vector3::new(v, 0.0, 0.0),
                Vector3::new(0.0, v / r, 0.0),
            ),
            r,
            &params,
            0.0,
            0.012,
        );
        // in slices, as the app runs it
        while !roll.roll(250, &mut path) {}
        let (rest, stopped) = (roll.position(), roll.stopped());
        let expected = v * v / (2.0 * params.ball.rolling_deceleration);
        assert!(stopped);
        assert!(
            (rest.x - expected).abs() < 0.05 * expected,
            "rolled {} m, expected {expected} m",
            rest.x
        );
        assert!(rest.y.abs() < 1e-6);
        // the path is sampled every cycle and ends near the rest
        assert!(path.len() > 100);
        assert!((path[path.len() - 1].position - rest).norm() < 0.01);
        let _ = ball_world;
    }

    /// The ball alone on the floor from the same starting states in both engines (the MuJoCo
    /// fixture's `ball_roll`, made by `scripts/fixtures/physics_mujoco.py` on the exported MJCF).
    /// Rolling, this plant stops the ball where v²/(2a) says (a = 0.30 m/s²), and MuJoCo within 1 %
    /// (its rolling friction, condim 6, is a soft constraint like its contacts: with the exported
    /// elliptic cones and `impratio` 10 it creeps 0.9 % farther; with MuJoCo's default pyramidal
    /// cones it crept 14 % farther, a deceleration of 0.26 m/s², until 2026-12-25). A ball that
    /// starts sliding without spin ends 6.5 % shorter here than in MuJoCo, its sliding phase
    /// included (ARCHITECTURE.md, "Physics").
    #[test]
    fn the_ball_rolls_as_in_mujoco_up_to_its_rolling_friction() {
        let fixtures: serde_json::Value =
            serde_json::from_str(include_str!("../tests/fixtures/mujoco_agreement.json")).unwrap();
        let rolls = fixtures["ball_roll"].as_array().unwrap();
        assert!(rolls.len() >= 3);
        let r = 0.05;
        let params = PhysicsParams::default();
        let a = params.ball.rolling_deceleration;
        for roll in rolls {
            let v = roll["speed"].as_f64().unwrap();
            let w = roll["spin"].as_f64().unwrap();
            let mujoco = roll["x_below_10_mm_s"].as_f64().unwrap();
            let mut path = Vec::new();
            let mut ours = BallRoll::new(
                (
                    Vector3::new(0.0, 0.0, r),
                    Vector3::new(v, 0.0, 0.0),
                    Vector3::new(0.0, w, 0.0),
                ),
                r,
                &params,
                0.0,
                0.012,
            );
            while !ours.roll(1000, &mut path) {}
            let x = ours.position().x;
            let ratio = x / mujoco;
            println!(
                "v {v} m/s, spin {w} rad/s: rapier {x:.3} m, MuJoCo {mujoco:.3} m ({ratio:.3})"
            );
            if (w * r - v).abs() < 1e-9 {
                let expected = v * v / (2.0 * a);
                assert!((x - expected).abs() < 0.02 * expected, "{x} vs {expected}");
                assert!((0.97..=1.01).contains(&ratio), "rolling: {ratio}");
            } else {
                assert!((0.9..=0.97).contains(&ratio), "sliding: {ratio}");
            }
        }
    }

    #[test]
    fn angles_are_normalised() {
        assert_eq!(normalise_degrees(190.0), -170.0);
        assert_eq!(normalise_degrees(-180.0), 180.0);
        assert_eq!(normalise_degrees(180.0), 180.0);
        assert_eq!(normalise_degrees(720.5), 0.5);
    }

    #[test]
    fn a_track_launches_when_the_ball_leaves_the_foot() {
        let mut t = BallTrack::default();
        t.update(0.1, false, &Vector3::zeros());
        t.update(0.2, true, &Vector3::new(0.5, 0.0, 0.0));
        t.update(0.21, true, &Vector3::new(1.0, 0.1, 0.0));
        t.update(0.22, false, &Vector3::new(1.2, 1.2, 0.0));
        t.update(0.23, true, &Vector3::new(9.0, 0.0, 0.0));
        let outcome = |t: &BallTrack| {
            t.outcome(
                &Vector2::zeros(),
                &Vector2::new(3.0, 4.0),
                0.0,
                true,
                &BallParams::default(),
            )
            .unwrap()
        };
        let o = outcome(&t);
        assert_eq!(o.contact_time, 0.2);
        assert_eq!(o.launch_velocity, [1.2, 1.2, 0.0]);
        assert!((o.launch_direction - 45.0).abs() < 1e-12);
        assert!((o.direction_error - 45.0).abs() < 1e-12);
        assert_eq!(o.distance, 5.0);
        // the second touch has begun, not ended: the last launch is still the first
        assert_eq!(o.touches, 2);
        assert_eq!(o.last_launch_velocity, [1.2, 1.2, 0.0]);
        t.update(0.24, false, &Vector3::new(0.0, 2.0, 0.0));
        t.update(0.25, false, &Vector3::new(0.0, 1.9, 0.0));
        t.update(0.26, true, &Vector3::new(0.0, 3.0, 0.0));
        t.update(0.27, false, &Vector3::new(0.0, 3.0, 0.0));
        let o = outcome(&t);
        assert_eq!(o.touches, 3);
        assert_eq!(o.launch_velocity, [1.2, 1.2, 0.0]);
        assert_eq!(o.last_launch_velocity, [0.0, 3.0, 0.0]);
        assert_eq!(o.last_launch_speed, 3.0);
        assert!((o.last_launch_direction - 90.0).abs() < 1e-12);
    }
}
