//! What the plant reads off the world after each substep: the joint state from the multibody,
//! the ground's load from the sole points' contacts, and from them the sensors (FSRs, IMU) and the
//! world sample the simulator records.

use super::{GRAVITY, IMU, PhysicsPlant, TOUCH_FORCE};
use crate::convert::{na_pose, na_vec3};
use crate::ground::{FSR_LEFT, FSR_RIGHT, GroundReading, fsr_readings};
use crate::robot::RobotBodies;
use kick_core::Foot;
use kick_core::math::rpy;
use kick_core::robot::joint::JointId;
use kick_core::sim::VANISHED_FORCE_SHARE;
use kick_core::sim::world::{BallPathPoint, WorldSample};
use nalgebra::{Vector2, Vector3};

impl PhysicsPlant {
    /// Reads the joint state from the multibody (welded joints at their angles, at rest);
    /// accelerations by the difference of the velocities over the substep (replaced by their
    /// mean over the cycle at its end, see [`Plant::advance`]).
    pub(super) fn read_state(&mut self) {
        let Some(robot) = &self.robot else {
            return;
        };
        let Some(mb) = self.world.multibody_joints.get_multibody(robot.multibody) else {
            return;
        };
        let v = mb.generalized_velocity();
        let previous = self.state;
        for id in JointId::ALL {
            if let Some(j) = robot.joints[id.index()] {
                let q = mb.link(j.link).map_or(0.0, |l| l.joint().coords()[3]);
                self.state.q[id] = q;
                self.state.qd[id] = v[j.dof];
                self.state.qdd[id] = (v[j.dof] - previous.qd[id]) / self.h;
            } else {
                self.state.q[id] = robot.welded[id];
                self.state.qd[id] = 0.0;
                self.state.qdd[id] = 0.0;
            }
        }
        // The coupling q_R = q_L holds to the solver's tolerance (about 1e-7 rad); the motor's
        // joint, LHipYawPitch, is the reading of both.
        self.state.q.couple_hip_yaw_pitch();
        self.state.qd.couple_hip_yaw_pitch();
        self.state.qdd.couple_hip_yaw_pitch();
    }

    /// The ground's load: every sole point's normal force and position.
    pub(super) fn read_ground(&mut self) {
        let (Some(robot), Some(ground)) = (&self.robot, self.ground) else {
            return;
        };
        let mut reading = GroundReading::default();
        for (i, foot) in robot.feet.iter().enumerate() {
            for c in &foot.points {
                let Some(pair) = self.world.narrow_phase.contact_pair(ground, *c) else {
                    continue;
                };
                let f = pair.total_impulse().z.abs() / self.h;
                if f > 0.0 {
                    let p = self.world.colliders[*c].position().translation;
                    reading.force[i] += f;
                    reading.moment[i] += Vector2::new(p.x, p.y) * f;
                    if f > TOUCH_FORCE {
                        reading.points[i] += 1;
                    }
                }
            }
        }
        self.reading = reading;
    }

    /// The world now as a sample.
    pub(super) fn sample(&self) -> Option<WorldSample> {
        let robot = self.robot.as_ref()?;
        let ball = self.ball?;
        let weight = self.model.total_mass() * GRAVITY;
        let torso = na_pose(self.world.bodies[robot.torso].position());
        let sole = self.sole_pose(robot, self.support);
        Some(WorldSample {
            ball_position: na_vec3(self.world.bodies[ball].translation()),
            cop: self.reading.cop(VANISHED_FORCE_SHARE * weight),
            foot_cop: [self.reading.foot_cop(0), self.reading.foot_cop(1)],
            foot_force: self.reading.force,
            fsr: self.fsr(robot),
            ground_force: self.reading.total(),
            torso_position: torso.translation.vector,
            torso_rotation: rpy(&torso.rotation),
            support_sole_position: sole.translation.vector,
            support_sole_rotation: rpy(&sole.rotation),
        })
    }

    /// The eight FSR readings from each foot's force and centre of pressure.
    pub(super) fn fsr(&self, robot: &RobotBodies) -> [f64; 8] {
        let mut out = [0.0; 8];
        for (i, foot) in [Foot::Left, Foot::Right].into_iter().enumerate() {
            let Some(cop) = self.reading.foot_cop(i) else {
                continue;
            };
            let sole = self.sole_pose(robot, foot);
            let local = sole.inverse() * nalgebra::Point3::new(cop.x, cop.y, 0.0);
            let positions = match foot {
                Foot::Left => &FSR_LEFT,
                Foot::Right => &FSR_RIGHT,
            };
            let f = fsr_readings(positions, self.reading.force[i], &local.xy().coords);
            out[4 * i..4 * i + 4].copy_from_slice(&f);
        }
        out
    }

    /// The world-frame velocity of the IMU point.
    pub(super) fn imu_velocity(&self) -> Vector3<f64> {
        let Some(robot) = &self.robot else {
            return Vector3::zeros();
        };
        let body = &self.world.bodies[robot.torso];
        let torso = na_pose(body.position());
        let p = (torso * nalgebra::Point3::from(IMU)).coords;
        let com = na_vec3(body.center_of_mass());
        na_vec3(body.linvel()) + na_vec3(body.angvel()).cross(&(p - com))
    }

    /// Records the ball's position in its path.
    pub(super) fn record_ball(&mut self) {
        if let Some(ball) = self.ball {
            self.ball_path.push(BallPathPoint {
                t: self.time,
                position: na_vec3(self.world.bodies[ball].translation()),
            });
        }
    }
}
