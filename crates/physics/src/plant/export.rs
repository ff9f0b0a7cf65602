//! The physics world for MuJoCo: its MJCF and the servo targets of every substep.

use super::{ControlRow, PhysicsPlant};
use kick_core::robot::joint::JointId;

impl PhysicsPlant {
    /// Records the servo targets of every substep from the next reset on
    /// ([`PhysicsPlant::controls_csv`]).
    pub fn record_controls(&mut self, on: bool) {
        self.record_controls = on;
    }

    /// The recorded servo targets.
    #[must_use]
    pub fn controls(&self) -> &[ControlRow] {
        &self.controls
    }

    /// The joints with a motor in this world, in the order of the MJCF's actuators.
    #[must_use]
    pub fn actuated_joints(&self) -> Vec<JointId> {
        self.model
            .joints
            .iter()
            .map(|j| j.id)
            .filter(|id| {
                (self.mjcf_articulated || crate::robot::is_leg(*id)) && *id != JointId::RHipYawPitch
            })
            .collect()
    }

    /// The recorded servo targets as CSV: `t` (kick time at the start of the substep, s; negative
    /// while the robot settles before the kick, the first row starting at the MJCF's keyframe) and
    /// one column per actuator (rad), one row per substep; set them as MuJoCo's `ctrl` before each
    /// step of the MJCF ([`PhysicsPlant::mjcf`]).
    #[must_use]
    pub fn controls_csv(&self) -> String {
        use std::fmt::Write;
        let joints = self.actuated_joints();
        let mut out = String::from("t");
        for j in &joints {
            out.push(',');
            out.push_str(j.name());
        }
        out.push('\n');
        for row in &self.controls {
            let _ = write!(out, "{:.6}", row.t);
            for j in &joints {
                let _ = write!(out, ",{:.9}", row.u[*j]);
            }
            out.push('\n');
        }
        out
    }

    /// This world as MJCF (robot in the start posture of the last reset, ball, floor, servos).
    #[must_use]
    pub fn mjcf(&self) -> String {
        crate::mjcf::mjcf(&crate::mjcf::MjcfScene {
            model: &self.model,
            physics: &self.physics,
            ball_radius: self.ball_radius,
            ball: self.ball_start,
            q0: &self.q0,
            support: self.support,
            upper_articulated: self.mjcf_articulated,
        })
    }
}
