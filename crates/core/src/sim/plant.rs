//! The simulated robot behind a trait, so a physics-engine plant can replace it.
//!
//! [`ServoPlant`]: the support foot stays on the ground; each joint follows its command through a
//! servo model — the command takes effect `delay_cycles` (+ `delay_fraction`) cycles after it was
//! sent and is interpolated linearly over the following cycle, u(t) = u₀ + (u₁ − u₀)(t − t₀)/T
//! (a fraction f of the delay shifts this ramp by f·T), and the joint lags behind it as
//! τ θ̇ = u − θ, integrated exactly per substep (θ(h) = u(h) − bτ + (θ₀ − u₀ + bτ)e^(−h/τ)
//! for u = u₀ + b t, θ̇ = (u − θ)/τ, θ̈ = (b − θ̇)/τ) as long as |θ̇| stays within the joint's
//! velocity limit v_max and |θ̈| within the acceleration limit a_max = s_a·v_max/τ (s_a
//! [`PlantParams::acceleration_scale`]: by default the lag's own acceleration when it starts from
//! rest towards a target beyond full speed). Where the lag would break either limit, the velocity
//! moves towards the lag's demand at most a_max·h per substep and stays within ±v_max:
//! θ̇ₖ₊₁ = clamp(clamp((u − θ)/τ, ±v_max), θ̇ₖ ± a_max h), θₖ₊₁ = θₖ + h(θ̇ₖ + θ̇ₖ₊₁)/2,
//! θ̈ = (θ̇ₖ₊₁ − θ̇ₖ)/h. So the velocity is continuous and the acceleration bounded: a joint never
//! jumps to or from its speed limit. Substeps are at most 1 ms long, and the states at the end of
//! every substep are kept ([`Plant::substep_states`]) so the simulator can check balance between
//! the cycles. RHipYawPitch follows LHipYawPitch (one motor). Sensors: encoders with Gaussian noise, quantised; the torso gyroscope ω = J(θ) θ̇_leg of
//! the support leg, with Gaussian noise. All noise is seeded and deterministic.

use super::noise::Noise;
use super::world::{BallPathPoint, PhysicsSummary, WorldSample};
use crate::Foot;
use crate::dynamics::JointState;
use crate::engine::{Phase, PlantParams};
use crate::estimation::{SensorReading, gyro_jacobian};
use crate::robot::joint::{JointId, Joints};
use crate::robot::kinematics::{KinematicsData, leg_forward_kinematics};
use crate::robot::model::RobotModel;
use nalgebra::{Vector3, Vector6};

/// A simulated robot: takes joint commands, advances in cycles, reports its true state and
/// noisy sensor readings.
pub trait Plant {
    /// Places the robot at rest in `q0` with `support` on the ground.
    fn reset(&mut self, q0: &Joints, support: Foot);
    /// The true joint state now.
    fn state(&self) -> &JointState;
    /// A sensor reading now.
    fn sense(&mut self) -> SensorReading;
    /// Sends the joint command of this cycle.
    fn command(&mut self, q_cmd: &Joints);
    /// Advances by one cycle, in which the engine is in `phase` (a physics plant judges the
    /// centre of pressure against the support polygon of that phase, and watches the kick foot
    /// during the swing).
    fn advance(&mut self, phase: Phase);
    /// The physics world now, if the plant simulates one.
    fn world(&self) -> Option<WorldSample> {
        None
    }
    /// The verdicts of the physics world so far, if the plant simulates one.
    fn physics_summary(&self) -> Option<PhysicsSummary> {
        None
    }
    /// Called once when the engine has finished: a physics plant follows the ball until it
    /// rests.
    fn finish(&mut self) {}
    /// The ball's path from the start to its rest, sampled every cycle (empty without a ball).
    fn ball_path(&self) -> &[BallPathPoint] {
        &[]
    }
    /// The true joint states at the end of each substep of the last [`Plant::advance`], in
    /// order (the last is [`Plant::state`]), and the substep length, s: for the simulator's
    /// checks between the cycles. Empty for a plant that judges itself (the physics plant).
    fn substep_states(&self) -> (&[JointState], f64) {
        (&[], 0.0)
    }
}

/// A borrowed plant is a plant (so [`super::simulate_with`] can drive a `&mut dyn Plant`).
impl<P: Plant + ?Sized> Plant for &mut P {
    fn reset(&mut self, q0: &Joints, support: Foot) {
        (**self).reset(q0, support);
    }
    fn state(&self) -> &JointState {
        (**self).state()
    }
    fn sense(&mut self) -> SensorReading {
        (**self).sense()
    }
    fn command(&mut self, q_cmd: &Joints) {
        (**self).command(q_cmd);
    }
    fn advance(&mut self, phase: Phase) {
        (**self).advance(phase);
    }
    fn world(&self) -> Option<WorldSample> {
        (**self).world()
    }
    fn physics_summary(&self) -> Option<PhysicsSummary> {
        (**self).physics_summary()
    }
    fn finish(&mut self) {
        (**self).finish();
    }
    fn ball_path(&self) -> &[BallPathPoint] {
        (**self).ball_path()
    }
    fn substep_states(&self) -> (&[JointState], f64) {
        (**self).substep_states()
    }
}

/// A boxed plant is a plant (so one simulator type can drive either plant).
impl<P: Plant + ?Sized> Plant for Box<P> {
    fn reset(&mut self, q0: &Joints, support: Foot) {
        (**self).reset(q0, support);
    }
    fn state(&self) -> &JointState {
        (**self).state()
    }
    fn sense(&mut self) -> SensorReading {
        (**self).sense()
    }
    fn command(&mut self, q_cmd: &Joints) {
        (**self).command(q_cmd);
    }
    fn advance(&mut self, phase: Phase) {
        (**self).advance(phase);
    }
    fn world(&self) -> Option<WorldSample> {
        (**self).world()
    }
    fn physics_summary(&self) -> Option<PhysicsSummary> {
        (**self).physics_summary()
    }
    fn finish(&mut self) {
        (**self).finish();
    }
    fn ball_path(&self) -> &[BallPathPoint] {
        (**self).ball_path()
    }
    fn substep_states(&self) -> (&[JointState], f64) {
        (**self).substep_states()
    }
}

/// The servo-model plant (module documentation).
#[derive(Clone, Debug)]
pub struct ServoPlant {
    model: RobotModel,
    params: PlantParams,
    dt: f64,
    noise: Noise,
    /// Commands of the last `delay + 2` cycles, newest last.
    queue: Vec<Joints>,
    state: JointState,
    support: Foot,
    kin: KinematicsData,
    /// Substeps per cycle: `params.substeps`, at least enough for 1 ms substeps.
    substeps: usize,
    /// The states at the end of each substep of the last cycle.
    substep_states: Vec<JointState>,
}

/// The longest substep of the servo plant, s.
pub const MAX_SUBSTEP: f64 = 0.001;

impl ServoPlant {
    /// A plant for `model` with cycle `dt` and noise seed `seed`.
    #[must_use]
    pub fn new(model: &RobotModel, params: &PlantParams, dt: f64, seed: u64) -> Self {
        Self {
            model: model.clone(),
            params: *params,
            dt,
            noise: Noise::new(seed),
            queue: vec![Joints::ZERO; params.delay_cycles + 3],
            state: JointState::default(),
            support: Foot::Left,
            kin: KinematicsData::new(),
            substeps: Self::substeps_for(params, dt),
            substep_states: Vec::with_capacity(Self::substeps_for(params, dt)),
        }
    }

    /// Substeps per cycle of `dt`: `params.substeps`, at least ⌈dt / 1 ms⌉.
    #[must_use]
    pub fn substeps_for(params: &PlantParams, dt: f64) -> usize {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let needed = (dt / MAX_SUBSTEP - 1e-9).ceil().max(1.0) as usize;
        params.substeps.max(needed)
    }
}

impl Plant for ServoPlant {
    fn reset(&mut self, q0: &Joints, support: Foot) {
        let mut q = *q0;
        q.couple_hip_yaw_pitch();
        for c in &mut self.queue {
            *c = q;
        }
        self.state = JointState::at_rest(q);
        self.support = support;
    }

    fn state(&self) -> &JointState {
        &self.state
    }

    fn sense(&mut self) -> SensorReading {
        let p = &self.params;
        let mut q = Joints::ZERO;
        for j in JointId::ALL {
            let mut v = self.state.q[j] + p.encoder_noise * self.noise.normal();
            if p.encoder_resolution > 0.0 {
                v = crate::math::round(v / p.encoder_resolution) * p.encoder_resolution;
            }
            q[j] = v;
        }
        q[JointId::RHipYawPitch] = q[JointId::LHipYawPitch];
        leg_forward_kinematics(&self.model, &self.state.q, self.support, &mut self.kin);
        let jac = gyro_jacobian(&self.model, &self.kin, self.support);
        let mut rates = Vector6::zeros();
        for (k, j) in JointId::leg(self.support).iter().enumerate() {
            rates[k] = self.state.qd[*j];
        }
        let noise = Vector3::new(
            self.noise.normal(),
            self.noise.normal(),
            self.noise.normal(),
        );
        SensorReading {
            q,
            gyro: jac * rates + noise * p.gyro_noise,
            ..SensorReading::default()
        }
    }

    fn command(&mut self, q_cmd: &Joints) {
        self.queue.rotate_left(1);
        if let Some(last) = self.queue.last_mut() {
            *last = *q_cmd;
            last.couple_hip_yaw_pitch();
        }
    }

    fn advance(&mut self, _phase: Phase) {
        let p = &self.params;
        // The ramp of this cycle: from the command of d + 1 cycles ago to that of d cycles ago,
        // for a delay of d + f cycles the ramp before it until the fraction f of the cycle.
        let n = self.queue.len();
        let (u_before, u0, u1) = (
            self.queue[n - 3 - p.delay_cycles],
            self.queue[n - 2 - p.delay_cycles],
            self.queue[n - 1 - p.delay_cycles],
        );
        let f = p.delay_fraction;
        #[allow(clippy::cast_precision_loss)]
        let h = self.dt / self.substeps as f64;
        let tau = p.time_constant;
        let decay = crate::math::exp(-h / tau);
        self.substep_states.clear();
        for k in 0..self.substeps {
            #[allow(clippy::cast_precision_loss)]
            let t0 = h * k as f64;
            for joint in &self.model.joints {
                let j = joint.id;
                if j == JointId::RHipYawPitch {
                    continue;
                }
                let vmax = joint.velocity_limit * p.velocity_scale;
                let amax = p.acceleration_scale * vmax / tau;
                let (ua, b) = if f == 0.0 {
                    let b = (u1[j] - u0[j]) / self.dt;
                    (u0[j] + b * t0, b)
                } else {
                    // u at fraction x of the cycle, over the substep its chord (exact but where
                    // the fraction f falls inside the substep)
                    let u_at = |x: f64| {
                        if x < f {
                            u_before[j] + (u0[j] - u_before[j]) * (x - f + 1.0)
                        } else {
                            u0[j] + (u1[j] - u0[j]) * (x - f)
                        }
                    };
                    let ua = u_at(t0 / self.dt);
                    (ua, (u_at((t0 + h) / self.dt) - ua) / h)
                };
                let (q, qd) = (self.state.q[j], self.state.qd[j]);
                // The exact lag over this substep.
                let q_lag = ua + b * h - b * tau + (q - ua + b * tau) * decay;
                let qd_lag = (ua + b * h - q_lag) / tau;
                let qdd_lag = (b - qd_lag) / tau;
                let within = qd_lag.abs() <= vmax
                    && ((q_lag - q) / h).abs() <= vmax
                    && qdd_lag.abs() <= amax
                    && (qd_lag - qd).abs() <= amax * h;
                if within {
                    self.state.q[j] = q_lag;
                    self.state.qd[j] = qd_lag;
                    self.state.qdd[j] = qdd_lag;
                } else {
                    let demand = ((ua + b * h - q) / tau).clamp(-vmax, vmax);
                    let v = demand.clamp(qd - amax * h, qd + amax * h);
                    self.state.q[j] = q + 0.5 * (qd + v) * h;
                    self.state.qd[j] = v;
                    self.state.qdd[j] = (v - qd) / h;
                }
            }
            self.state.q.couple_hip_yaw_pitch();
            self.state.qd.couple_hip_yaw_pitch();
            self.state.qdd.couple_hip_yaw_pitch();
            self.substep_states.push(self.state);
        }
    }

    fn substep_states(&self) -> (&[JointState], f64) {
        #[allow(clippy::cast_precision_loss)]
        let h = self.dt / self.substeps as f64;
        (&self.substep_states, h)
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests {
    use super::*;

    #[test]
    fn servo_follows_a_step_with_delay_and_lag() {
        let model = RobotModel::nao_v6();
        let params = PlantParams {
            encoder_noise: 0.0,
            ..PlantParams::default()
        };
        let dt = 0.012;
        let mut plant = ServoPlant::new(&model, &params, dt, 1);
        plant.reset(&Joints::ZERO, Foot::Left);
        let mut cmd = Joints::ZERO;
        cmd[JointId::HeadYaw] = 0.1;
        let mut history = Vec::new();
        for _ in 0..30 {
            plant.command(&cmd);
            plant.advance(Phase::ShiftToSupport);
            history.push(plant.state().q[JointId::HeadYaw]);
        }
        // nothing happens during the delay, then an approach to 0.1 without overshoot
        assert!(
            history[0].abs() < 1e-15 && history[1].abs() < 1e-15,
            "{history:?}"
        );
        assert!(history[2] > 0.0);
        assert!(history.windows(2).all(|w| w[1] >= w[0] - 1e-15));
        assert!((history[29] - 0.1).abs() < 1e-6, "{}", history[29]);
        assert!(history.iter().all(|v| *v <= 0.1 + 1e-12));
    }

    #[test]
    fn velocity_limit_holds_and_derivatives_are_consistent() {
        let model = RobotModel::nao_v6();
        let params = PlantParams {
            delay_cycles: 0,
            ..PlantParams::default()
        };
        let dt = 0.012;
        let mut plant = ServoPlant::new(&model, &params, dt, 2);
        plant.reset(&Joints::ZERO, Foot::Left);
        let limit = model.joint(JointId::LKneePitch).velocity_limit;
        let mut prev = *plant.state();
        let mut cmd = Joints::ZERO;
        for k in 0..40 {
            cmd[JointId::LKneePitch] = if k < 20 { 2.0 } else { 0.5 };
            plant.command(&cmd);
            plant.advance(Phase::ShiftToSupport);
            let s = *plant.state();
            assert!(s.qd[JointId::LKneePitch].abs() <= limit + 1e-12);
            let avg = (s.q[JointId::LKneePitch] - prev.q[JointId::LKneePitch]) / dt;
            assert!(avg.abs() <= limit + 1e-9);
            prev = s;
        }
    }

    #[test]
    fn the_velocity_never_jumps_and_the_acceleration_stays_bounded() {
        // A step far beyond what one cycle can reach, held, then a reversal: the joint runs into
        // its velocity limit and off it again, in 1 ms substeps.
        let model = RobotModel::nao_v6();
        let params = PlantParams {
            delay_cycles: 0,
            ..PlantParams::default()
        };
        let dt = 0.012;
        let mut plant = ServoPlant::new(&model, &params, dt, 3);
        plant.reset(&Joints::ZERO, Foot::Left);
        let j = JointId::LKneePitch;
        let vmax = model.joint(j).velocity_limit;
        let amax = vmax / params.time_constant;
        let mut cmd = Joints::ZERO;
        let mut qd = 0.0;
        let (mut peak_v, mut peak_a) = (0.0f64, 0.0f64);
        for k in 0..60 {
            cmd[j] = if k < 30 { 2.0 } else { 0.2 };
            plant.command(&cmd);
            plant.advance(Phase::ShiftToSupport);
            let (states, h) = plant.substep_states();
            assert_eq!(states.len(), 12);
            assert!((h - 0.001).abs() < 1e-15);
            for s in states {
                let dv = s.qd[j] - qd;
                assert!(dv.abs() <= amax * h * (1.0 + 1e-9), "Δv {dv} at cycle {k}");
                assert!(
                    s.qdd[j].abs() <= amax * (1.0 + 1e-9),
                    "a {} at cycle {k}",
                    s.qdd[j]
                );
                assert!(s.qd[j].abs() <= vmax * (1.0 + 1e-12));
                peak_v = peak_v.max(s.qd[j].abs());
                peak_a = peak_a.max(s.qdd[j].abs());
                qd = s.qd[j];
            }
            assert_eq!(states.last().map(|s| s.q), Some(plant.state().q));
        }
        // the limits were reached, not avoided
        assert!(peak_v > 0.99 * vmax, "{peak_v}");
        assert!(peak_a > 0.9 * amax, "{peak_a}");
        assert!((plant.state().q[j] - 0.2).abs() < 1e-3);
    }

    #[test]
    fn sensors_are_noisy_quantised_and_deterministic() {
        let model = RobotModel::nao_v6();
        let params = PlantParams::default();
        let mut a = ServoPlant::new(&model, &params, 0.012, 42);
        let mut b = ServoPlant::new(&model, &params, 0.012, 42);
        a.reset(&Joints::ZERO, Foot::Right);
        b.reset(&Joints::ZERO, Foot::Right);
        let (ra, rb) = (a.sense(), b.sense());
        assert_eq!(ra, rb);
        let quantum = params.encoder_resolution;
        for (_, v) in ra.q.iter() {
            let k = v / quantum;
            assert!((k - k.round()).abs() < 1e-9);
            assert!(v.abs() < 5.0 * params.encoder_noise + quantum);
        }
        assert!(ra.gyro.norm() < 0.1);
        let mut c = ServoPlant::new(&model, &params, 0.012, 43);
        c.reset(&Joints::ZERO, Foot::Right);
        assert_ne!(c.sense(), ra);
    }
}
