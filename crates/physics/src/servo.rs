//! The joint servos: the command delay and interpolation of the servo plant, and the torque of a
//! NAO position servo (a DC motor behind a gear with a saturating proportional controller).
//!
//! A command sent at cycle k takes effect `delay` cycles later and is interpolated linearly over
//! the following cycle (as in the servo plant): during cycle k the target is
//! u(s) = u_{k−d−1} + (u_{k−d} − u_{k−d−1})·s, s ∈ [0, 1) the fraction of the cycle. A delay of
//! d + f cycles (`PlantParams::delay_fraction` f) shifts this signal by f more: until s = f the
//! target is on the ramp before, u_{k−d−2} + (u_{k−d−1} − u_{k−d−2})·(s − f + 1), then
//! u_{k−d−1} + (u_{k−d} − u_{k−d−1})·(s − f).
//!
//! The motor torque at the joint is that of a PWM-driven DC motor:
//!
//! τ = τ_max·clamp(K (u − θ)/τ_max, −1, 1) − b θ̇,  b = τ_max / ω₀,
//!
//! with K the position gain, τ_max = `torque_scale`·τ_stall and ω₀ the joint's no-load speed: the
//! duty cycle follows the position error and saturates, and the back-EMF b θ̇ makes the torque fall
//! linearly with speed, so that ω₀ is the fastest the joint can turn. (MuJoCo expresses exactly
//! this as a position actuator with a force range and a joint damping, which is how the exported
//! MJCF models it.) The back-EMF damping is rapier's implicit joint damping (−b θ̇⁺ at the end of
//! the substep); the controller's torque is applied explicitly at the start of each substep as a
//! torque pair on the child and parent bodies about the joint axis.

use kick_core::robot::joint::Joints;

/// The commands of the last `delay + 3` cycles, newest last.
#[derive(Clone, Debug)]
pub(crate) struct CommandQueue {
    queue: Vec<Joints>,
    fraction: f64,
}

impl CommandQueue {
    /// A queue for a delay of `delay` + `fraction` cycles, filled with `q0`.
    pub(crate) fn new(delay: usize, fraction: f64, q0: &Joints) -> Self {
        Self {
            queue: vec![*q0; delay + 3],
            fraction,
        }
    }

    /// Refills the queue with `q0`.
    pub(crate) fn reset(&mut self, q0: &Joints) {
        for c in &mut self.queue {
            *c = *q0;
        }
    }

    /// Sends the command of this cycle.
    pub(crate) fn push(&mut self, q_cmd: &Joints) {
        self.queue.rotate_left(1);
        if let Some(last) = self.queue.last_mut() {
            *last = *q_cmd;
            last.couple_hip_yaw_pitch();
        }
    }

    /// The ramps of this cycle: the commands of `delay + 2`, `delay + 1` and `delay` cycles ago
    /// (the queue holds `delay + 3` commands, the newest sent this cycle).
    pub(crate) fn ramp(&self) -> (&Joints, &Joints, &Joints) {
        (&self.queue[0], &self.queue[1], &self.queue[2])
    }

    /// The target of joint `id` at fraction `s` ∈ [0, 1) of this cycle (module documentation).
    pub(crate) fn target(&self, id: kick_core::robot::joint::JointId, s: f64) -> f64 {
        let f = self.fraction;
        let (before, u0, u1) = self.ramp();
        if s < f {
            target(before[id], u0[id], s - f + 1.0)
        } else {
            target(u0[id], u1[id], s - f)
        }
    }
}

/// The target of a joint at fraction `s` ∈ [0, 1) of the cycle on the ramp from `u0` to `u1`.
pub(crate) fn target(u0: f64, u1: f64, s: f64) -> f64 {
    u0 + (u1 - u0) * s
}

/// The proportional (controller) part of the motor torque, clamp(K (u − θ), −τ_max, τ_max), N·m.
pub(crate) fn proportional_torque(gain: f64, u: f64, q: f64, max: f64) -> f64 {
    (gain * (u - q)).clamp(-max, max)
}

/// The motor torque (module documentation) at position error u − θ and speed θ̇: returns the part
/// to apply explicitly (the implicit damping −b θ̇ is added by the physics engine) and the whole
/// motor torque τ, N·m.
pub(crate) fn motor_torque(
    gain: f64,
    u: f64,
    q: f64,
    qd: f64,
    max: f64,
    damping: f64,
) -> (f64, f64) {
    let controller = proportional_torque(gain, u, q, max);
    (controller, controller - damping * qd)
}

#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use kick_core::robot::joint::JointId;

    #[test]
    fn the_queue_delays_and_ramps() {
        let mut q = CommandQueue::new(2, 0.0, &Joints::ZERO);
        let mut c = Joints::ZERO;
        for k in 1..=4 {
            c[JointId::HeadYaw] = f64::from(k);
            q.push(&c);
            let (_, a, b) = q.ramp();
            // cycle k ramps from command k − 3 to command k − 2 (0 before the first)
            assert_eq!(a[JointId::HeadYaw], f64::from((k - 3).max(0)));
            assert_eq!(b[JointId::HeadYaw], f64::from((k - 2).max(0)));
            let middle = 0.5 * (a[JointId::HeadYaw] + b[JointId::HeadYaw]);
            assert_eq!(q.target(JointId::HeadYaw, 0.5), middle);
        }
        q.reset(&Joints::ZERO);
        assert_eq!(q.ramp().1[JointId::HeadYaw], 0.0);
    }

    #[test]
    fn a_fractional_delay_shifts_the_ramps() {
        // Command k (of value k) is sent at cycle k. With a delay of d whole cycles the target at
        // time t (in cycles) is t − (d + 1); a delay of 1.25 cycles makes it t − 2.25 (0 before).
        let mut q = CommandQueue::new(1, 0.25, &Joints::ZERO);
        let mut c = Joints::ZERO;
        for k in 1..=6 {
            c[JointId::HeadYaw] = f64::from(k);
            q.push(&c);
            for s in [0.0, 0.1, 0.25, 0.6, 0.9] {
                let expected = (f64::from(k) + s - 2.25).max(0.0);
                let got = q.target(JointId::HeadYaw, s);
                assert!(
                    (got - expected).abs() < 1e-12,
                    "k {k} s {s}: {got} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn the_proportional_torque_saturates() {
        assert_eq!(proportional_torque(200.0, 0.01, 0.0, 8.5), 2.0);
        assert_eq!(proportional_torque(200.0, 1.0, 0.0, 8.5), 8.5);
        assert_eq!(proportional_torque(200.0, -1.0, 0.0, 8.5), -8.5);
        assert_eq!(target(1.0, 3.0, 0.25), 1.5);
    }

    #[test]
    fn the_motor_torque_falls_with_speed() {
        // at rest: the proportional torque
        assert_eq!(motor_torque(200.0, 0.01, 0.0, 0.0, 8.5, 1.2), (2.0, 2.0));
        // saturated duty, turning forward at half the no-load speed: half the stall torque
        let (e, t) = motor_torque(200.0, 1.0, 0.0, 3.5, 8.5, 8.5 / 7.0);
        assert!((t - 4.25).abs() < 1e-12);
        assert!((e - 8.5).abs() < 1e-12);
        // at the no-load speed the saturated motor gives nothing
        let (_, t) = motor_torque(200.0, 1.0, 0.0, 7.0, 8.5, 8.5 / 7.0);
        assert!(t.abs() < 1e-12);
    }
}
