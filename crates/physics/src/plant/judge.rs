//! The verdicts at every substep: fall, support-sole lift, slip and turn, kick-foot ground contact,
//! feet clearance, torque and speed ratios, the ball's launch, and the centre of pressure against
//! the support polygon of the soles on the ground.

use super::{FALL_TILT, GRAVITY, LIFT_HEIGHT, LIFT_TILT, PhysicsPlant};
use crate::convert::na_vec3;
use crate::robot::foot_index;
use kick_core::Foot;
use kick_core::engine::Phase;
use kick_core::geometry::{convex_hull_into, convex_margin};
use kick_core::math::{acos, rpy};
use kick_core::robot::joint::JointId;
use kick_core::sim::VANISHED_FORCE_SHARE;
use nalgebra::{Vector2, Vector3};
use rapier3d_f64::glamx::DVec3;
use rapier3d_f64::parry::query;

/// The share of the weight from which the kick sole counts as on the ground, so that the support
/// polygon is the hull of both soles (1 %, about 0.5 N on the NAO: above the contact solver's
/// noise on a sole that just grazes the floor).
pub(super) const KICK_SOLE_ON_GROUND: f64 = 0.01;

impl PhysicsPlant {
    /// The ball's first touch by the kick foot (its solid `kick_solid`) and its launch, at `t`.
    fn judge_ball(&mut self, kick_solid: rapier3d_f64::prelude::ColliderHandle, t: f64) {
        if let (Some(ball), Some(ball_collider)) = (self.ball, self.ball_collider) {
            let pair = self
                .world
                .narrow_phase
                .contact_pair(kick_solid, ball_collider)
                .filter(|p| p.total_impulse_magnitude() > 0.0);
            let touching = pair.is_some();
            let velocity = na_vec3(self.world.bodies[ball].linvel());
            if self.ball_track.touch.is_none() {
                // The first touch: the contact normal, oriented from the foot into the ball,
                // and the velocity of the foot's point that touches the ball.
                let centre = self.world.bodies[ball].translation();
                let normal = pair
                    .and_then(|p| {
                        p.manifolds()
                            .iter()
                            .find(|m| !m.data.solver_contacts.is_empty())
                    })
                    .map(|m| m.data.normal);
                let foot_body = self.world.colliders[kick_solid].parent();
                if let (Some(normal), Some(foot_body)) = (normal, foot_body) {
                    let foot = &self.world.bodies[foot_body];
                    let n = if normal.dot(centre - foot.center_of_mass()) < 0.0 {
                        -normal
                    } else {
                        normal
                    };
                    let foot_velocity = foot.velocity_at_point(centre - n * self.ball_radius);
                    self.ball_track.strike = Some((na_vec3(n), na_vec3(foot_velocity)));
                }
            }
            self.ball_track.update(t, touching, &velocity);
        }
    }

    /// The support polygon now (world, ground plane): the support sole's, or, while the kick sole
    /// is on the ground too, the hull of both soles', at their poses. Written into `self.hull`.
    fn support_polygon(&mut self, double_support: bool) {
        let Some(robot) = &self.robot else {
            return;
        };
        self.scratch.clear();
        for foot in [Foot::Left, Foot::Right] {
            if !double_support && foot != self.support {
                continue;
            }
            let sole = self.sole_pose(robot, foot);
            for v in &robot.feet[foot_index(foot)].polygon {
                let p = sole * nalgebra::Point3::new(v.x, v.y, 0.0);
                self.scratch.push(Vector2::new(p.x, p.y));
            }
        }
        convex_hull_into(&mut self.scratch, &mut self.hull);
    }

    /// Every verdict at this substep.
    pub(super) fn judge(&mut self, phase: Phase) {
        let Some(robot) = &self.robot else {
            return;
        };
        let t = self.time;
        let sole = self.sole_pose(robot, self.support);
        let kick_sole = self.sole_pose(robot, self.support.other());
        let v = &mut self.verdicts;
        // Fall: torso tilt or height.
        let torso = self.world.bodies[robot.torso].position();
        let up = torso.rotation * DVec3::Z;
        let tilt = acos(up.z.clamp(-1.0, 1.0));
        if v.fall_time.is_none()
            && (tilt > FALL_TILT || torso.translation.z < 0.5 * self.stand_torso_height)
        {
            v.fall_time = Some(t);
        }
        if v.fall_time.is_some() {
            // Once the robot lies on the floor its feet, torques and centre of pressure say
            // nothing about the kick: the other verdicts are those up to the fall. The ball rolls
            // on and is still followed.
            self.judge_ball(robot.feet[foot_index(self.support.other())].solid, t);
            return;
        }
        // Support sole: vertex heights and tilt.
        let normal = sole.rotation * Vector3::z();
        let sole_tilt = acos(normal.z.clamp(-1.0, 1.0));
        v.max_tilt.raise(sole_tilt, t);
        v.max_slip.raise(
            (sole.translation.vector.xy() - self.support_start.xy()).norm(),
            t,
        );
        v.max_yaw.raise(rpy(&sole.rotation).z.abs(), t);
        let highest = robot.feet[foot_index(self.support)]
            .polygon
            .iter()
            .map(|p| (sole * nalgebra::Point3::new(p.x, p.y, 0.0)).z)
            .fold(f64::NEG_INFINITY, f64::max);
        if v.lift_time.is_none() && (highest > LIFT_HEIGHT || sole_tilt > LIFT_TILT) {
            v.lift_time = Some(t);
        }
        // Kick foot on the ground during the swing: it leaves the ground in the first substeps
        // of the strike-out (the lift-off, recorded as such) and may graze it once more within
        // the next millimetre (the lift-off's last load coming off); a touch after the whole
        // sole has risen clear of the ground (every vertex higher than `LIFT_HEIGHT`) is a
        // contact.
        let kick = foot_index(self.support.other());
        if phase.spline_segment().is_some() {
            let touching = self.reading.points[kick] > 0;
            if v.kick_foot_off_ground.is_none() && !touching {
                v.kick_foot_off_ground = Some(t);
            }
            if v.kick_foot_off_ground.is_some() && v.kick_foot_cleared.is_none() && !touching {
                let lowest = robot.feet[kick]
                    .polygon
                    .iter()
                    .map(|p| (kick_sole * nalgebra::Point3::new(p.x, p.y, 0.0)).z)
                    .fold(f64::INFINITY, f64::min);
                if lowest > LIFT_HEIGHT {
                    v.kick_foot_cleared = Some(t);
                }
            }
            if v.kick_foot_cleared.is_some() && touching && v.kick_foot_ground_contact.is_none() {
                v.kick_foot_ground_contact = Some(t);
            }
        }
        // Feet clearance.
        let (l, r) = (&robot.feet[0], &robot.feet[1]);
        let (pl, pr) = (
            self.world.colliders[l.solid].position(),
            self.world.colliders[r.solid].position(),
        );
        if let Ok(Some(contact)) = query::contact(pl, &*l.shape, pr, &*r.shape, 1.0) {
            v.min_foot_clearance.lower(contact.dist, t);
        }
        // Torque and speed.
        for id in JointId::ALL {
            let Some(_) = robot.joints[id.index()] else {
                continue;
            };
            let joint = self.model.joint(id);
            if v.peak_torque
                .raise(self.last_torque[id].abs() / joint.effort, t)
            {
                v.peak_torque_joint = id;
            }
            v.peak_velocity
                .raise(self.state.qd[id].abs() / joint.velocity_limit, t);
            // The motorless RHipYawPitch follows LHipYawPitch through the coupling.
            if id != JointId::RHipYawPitch
                && v.max_tracking_error
                    .raise((self.last_target[id] - self.state.q[id]).abs(), t)
            {
                v.max_tracking_error_joint = id;
            }
        }
        self.judge_ball(robot.feet[kick].solid, t);
        // Centre of pressure against the support polygon of the soles on the ground: the support
        // sole's, and the hull of both while the kick sole carries at least KICK_SOLE_ON_GROUND
        // of the weight — whatever the phase says. (Judged by the phase, the kick foot's first
        // millimetre of touchdown, a cycle before the engine senses it, put the CoP between the
        // feet "outside" the support sole; and after the kick foot had left the ground during the
        // weight shift its sole still counted.)
        let weight = self.model.total_mass() * GRAVITY;
        let kick_on_ground = self.reading.force[kick] >= KICK_SOLE_ON_GROUND * weight;
        self.support_polygon(kick_on_ground);
        let margin = if let Some(cop) = self.reading.cop(VANISHED_FORCE_SHARE * weight) {
            convex_margin(&self.hull, &cop)
        } else {
            // No ground force (the robot bounced or jumped off the ground): no centre of
            // pressure; as far out as the polygon is large, and said so.
            self.verdicts.vertical_force_vanished.get_or_insert(t);
            -polygon_size(&self.hull)
        };
        self.verdicts.min_cop_margin.lower(margin, t);
    }
}

/// The largest distance of a polygon's vertices from their mean (its size), m.
fn polygon_size(polygon: &[Vector2<f64>]) -> f64 {
    if polygon.is_empty() {
        return 0.0;
    }
    #[allow(clippy::cast_precision_loss)]
    let mean = polygon.iter().sum::<Vector2<f64>>() / polygon.len() as f64;
    polygon
        .iter()
        .map(|p| (p - mean).norm())
        .fold(0.0, f64::max)
}
