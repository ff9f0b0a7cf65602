//! Joint-motion estimation (paper Section 3.1; Bélanger 1992).
//!
//! The measured joint angles are too noisy to differentiate, so the estimate of each joint's
//! motion is the *commanded* motion (the command that reaches the joint now, i.e. delayed by the
//! servo delay, differentiated numerically) plus a Kalman-filtered offset δ = θ_measured −
//! θ_commanded with its rate and acceleration:
//!
//! θ̂ = θ_c + δ̂,  θ̂̇ = θ̇_c + δ̂̇,  θ̂̈ = θ̈_c + δ̂̈.
//!
//! Each offset follows a constant-acceleration model driven by white jerk of intensity q
//! (`paper-notes.md`): x = (δ, δ̇, δ̈), x⁺ = F x + w with
//! F = [[1, T, T²/2], [0, 1, T], [0, 0, 1]],
//! Q = q·[[T⁵/20, T⁴/8, T³/6], [T⁴/8, T³/3, T²/2], [T³/6, T²/2, T]], and the encoder measures δ
//! (H = (1, 0, 0), variance σ²_enc + Δ²/12 with quantum Δ).
//!
//! Every joint outside the support leg has its own 3-state filter. The six joints of the support
//! leg share one 18-state filter which also takes the torso gyroscope: with the support foot
//! fixed, the torso's angular velocity in its own frame is ω = J(q) q̇_leg, so the gyro residual
//! ω_measured − J(q_c) q̇_c measures J δ̇ (variance σ²_gyro per axis). This couples the legs'
//! velocity offsets and corrects them from a sensor that is not differentiated.

use crate::Foot;
use crate::dynamics::JointState;
use crate::robot::joint::{JOINT_COUNT, JointId, Joints};
use crate::robot::kinematics::KinematicsData;
use crate::robot::model::RobotModel;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use serde::{Deserialize, Serialize};

/// Tuning of the joint-motion estimation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EstimatorParams {
    /// Intensity q of the white jerk driving each offset, rad²/s⁵. Default 50: small, so the
    /// estimates are smooth ("very small process variances", paper), yet an offset building up
    /// over 50 ms is followed.
    pub process_jerk: f64,
    /// Encoder noise variance σ²_enc, rad². Default (5e-4 rad)².
    pub encoder_variance: f64,
    /// Encoder quantum Δ, rad. Default 2π/4096 (12-bit magnetic encoders).
    pub encoder_resolution: f64,
    /// Gyroscope noise variance per axis, (rad/s)². Default (0.01 rad/s)².
    pub gyro_variance: f64,
    /// Whether the support-leg filter uses the gyroscope. Default true.
    pub use_gyro: bool,
    /// Servo delay assumed by the estimator, cycles. Default 2 (the plant's default).
    pub delay_cycles: usize,
    /// The part of one more cycle of the delay, in [0, 1) (the plant's
    /// [`crate::engine::PlantParams::delay_fraction`]): the commanded motion is interpolated
    /// between the commands of `delay_cycles` and `delay_cycles + 1` cycles ago. Default 0.
    pub delay_fraction: f64,
}

impl Default for EstimatorParams {
    fn default() -> Self {
        Self {
            process_jerk: 50.0,
            encoder_variance: 5e-4 * 5e-4,
            encoder_resolution: std::f64::consts::TAU / 4096.0,
            gyro_variance: 0.01 * 0.01,
            use_gyro: true,
            delay_cycles: 2,
            delay_fraction: 0.0,
        }
    }
}

/// One sensor reading.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct SensorReading {
    /// Joint encoder angles, rad.
    pub q: Joints,
    /// Torso angular velocity in the torso frame, rad/s.
    pub gyro: Vector3<f64>,
    /// The eight force-sensitive resistors under the soles, N (left foot front-left,
    /// front-right, rear-left, rear-right, then the right foot), if the plant has them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fsr: Option<[f64; 8]>,
    /// Torso accelerometer (specific force a − g in the torso frame), m/s², if the plant has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accelerometer: Option<Vector3<f64>>,
}

/// The transition F and process noise Q of the constant-acceleration model for cycle `dt`.
#[must_use]
pub fn constant_acceleration(dt: f64, q: f64) -> (Matrix3<f64>, Matrix3<f64>) {
    let t = dt;
    let (t2, t3, t4, t5) = (t * t, t * t * t, t.powi(4), t.powi(5));
    (
        Matrix3::new(1.0, t, 0.5 * t2, 0.0, 1.0, t, 0.0, 0.0, 1.0),
        Matrix3::new(
            t5 / 20.0,
            t4 / 8.0,
            t3 / 6.0,
            t4 / 8.0,
            t3 / 3.0,
            t2 / 2.0,
            t3 / 6.0,
            t2 / 2.0,
            t,
        ) * q,
    )
}

/// A 3-state Kalman filter of one offset (δ, δ̇, δ̈).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffsetFilter {
    /// State estimate.
    pub x: Vector3<f64>,
    /// Covariance.
    pub p: Matrix3<f64>,
}

impl OffsetFilter {
    /// Starts at zero offset with the given prior variances (angle, rate, acceleration).
    #[must_use]
    pub fn new(prior: Vector3<f64>) -> Self {
        Self {
            x: Vector3::zeros(),
            p: Matrix3::from_diagonal(&prior),
        }
    }

    /// Prediction x ← F x, P ← F P Fᵀ + Q.
    pub fn predict(&mut self, f: &Matrix3<f64>, q: &Matrix3<f64>) {
        self.x = f * self.x;
        self.p = predicted_covariance(f, &self.p, q);
    }

    /// Update with a measurement z of δ with variance r.
    pub fn update(&mut self, z: f64, r: f64) {
        let (k, p) = updated_covariance(&self.p, r);
        self.x += k * (z - self.x[0]);
        self.p = p;
    }
}

/// P ← F P Fᵀ + Q.
fn predicted_covariance(f: &Matrix3<f64>, p: &Matrix3<f64>, q: &Matrix3<f64>) -> Matrix3<f64> {
    f * p * f.transpose() + q
}

/// The gain K = P hᵀ / (h P hᵀ + r) for h = (1, 0, 0) and the updated covariance
/// (P − K h P, symmetrised).
fn updated_covariance(p: &Matrix3<f64>, r: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let s = p[(0, 0)] + r;
    let k = p.column(0) / s;
    let p = p - k * p.row(0);
    (k, (p + p.transpose()) * 0.5)
}

/// (δ, δ̇, δ̈) for each of the six leg joints.
const LEG_STATES: usize = 18;

/// The 18-state filter of the six support-leg offsets with the gyroscope.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegFilter {
    /// State: (δ, δ̇, δ̈) per joint, hip to ankle.
    pub x: SVector<f64, LEG_STATES>,
    /// Covariance.
    pub p: SMatrix<f64, LEG_STATES, LEG_STATES>,
}

impl LegFilter {
    /// Starts at zero offset with the given prior variances.
    #[must_use]
    pub fn new(prior: Vector3<f64>) -> Self {
        let mut p = SMatrix::<f64, LEG_STATES, LEG_STATES>::zeros();
        for j in 0..6 {
            for i in 0..3 {
                p[(3 * j + i, 3 * j + i)] = prior[i];
            }
        }
        Self {
            x: SVector::zeros(),
            p,
        }
    }

    /// Prediction with the block-diagonal F (one constant-acceleration block per joint):
    /// x ← F x, P ← F P Fᵀ + Q. F's structure is written out: (F M)ᵣ₀ = M₀ + T M₁ + T²/2 M₂,
    /// (F M)ᵣ₁ = M₁ + T M₂, (F M)ᵣ₂ = M₂ on rows, then the same on columns.
    pub fn predict(&mut self, f: &Matrix3<f64>, q: &Matrix3<f64>) {
        let (t, t2) = (f[(0, 1)], f[(0, 2)]);
        for j in 0..6 {
            let k = 3 * j;
            self.x[k] += t * self.x[k + 1] + t2 * self.x[k + 2];
            self.x[k + 1] += t * self.x[k + 2];
        }
        // rows: P ← F P
        for j in 0..6 {
            let k = 3 * j;
            for c in 0..LEG_STATES {
                let (m0, m1, m2) = (self.p[(k, c)], self.p[(k + 1, c)], self.p[(k + 2, c)]);
                self.p[(k, c)] = m0 + t * m1 + t2 * m2;
                self.p[(k + 1, c)] = m1 + t * m2;
            }
        }
        // columns: P ← P Fᵀ
        for j in 0..6 {
            let k = 3 * j;
            for r in 0..LEG_STATES {
                let (m0, m1, m2) = (self.p[(r, k)], self.p[(r, k + 1)], self.p[(r, k + 2)]);
                self.p[(r, k)] = m0 + t * m1 + t2 * m2;
                self.p[(r, k + 1)] = m1 + t * m2;
            }
        }
        for j in 0..6 {
            let k = 3 * j;
            for r in 0..3 {
                for c in 0..3 {
                    self.p[(k + r, k + c)] += q[(r, c)];
                }
            }
        }
    }

    /// Update with six encoder offsets (variance `r_enc`) and, if `gyro` is given, the gyro
    /// residual with its 3×6 Jacobian J (ω = J δ̇) and variance `r_gyro`.
    ///
    /// Returns false if an innovation variance is not positive, which only happens for
    /// non-finite input (the caller then resets the filter).
    pub fn update(
        &mut self,
        encoders: &[f64; 6],
        r_enc: f64,
        gyro: Option<(&Vector3<f64>, &SMatrix<f64, 3, 6>, f64)>,
    ) -> bool {
        // The measurement noise is uncorrelated (R diagonal), so the batch update equals nine
        // scalar updates in sequence, each with a sparse H row: an encoder picks δ_k, a gyro axis
        // sums J_{r,k} δ̇_k. P is column-major, so P hᵀ is a combination of columns.
        const N: usize = LEG_STATES;
        let gyro_rows = gyro.map_or(0, |_| 3);
        // `row` is the measurement index (encoders 0–5, then the gyro axes), not only an index
        // into `encoders`.
        #[allow(clippy::needless_range_loop)]
        for row in 0..6 + gyro_rows {
            let mut ph = [0.0; N];
            let (z, r, hx, hph);
            let p = self.p.as_slice();
            if row < 6 {
                let k = 3 * row;
                ph.copy_from_slice(&p[k * N..(k + 1) * N]);
                (z, r, hx, hph) = (encoders[row], r_enc, self.x[k], ph[k]);
            } else if let Some((w, j, r_gyro)) = gyro {
                let axis = row - 6;
                let mut hx_sum = 0.0;
                for k in 0..6 {
                    let (hk, col) = (j[(axis, k)], 3 * k + 1);
                    for (out, v) in ph.iter_mut().zip(&p[col * N..(col + 1) * N]) {
                        *out += hk * v;
                    }
                    hx_sum += hk * self.x[col];
                }
                let hph_sum: f64 = (0..6).map(|k| j[(axis, k)] * ph[3 * k + 1]).sum();
                (z, r, hx, hph) = (w[axis], r_gyro, hx_sum, hph_sum);
            } else {
                break;
            }
            let s = hph + r;
            if !(s > 0.0 && s.is_finite()) {
                return false;
            }
            let inv_s = 1.0 / s;
            let gain = ph.map(|v| v * inv_s);
            let innovation = z - hx;
            for (x, g) in self.x.iter_mut().zip(&gain) {
                *x += innovation * g;
            }
            // P ← P − K (P hᵀ)ᵀ in place (rank-one update), column by column.
            let p = self.p.as_mut_slice();
            for (c, phc) in ph.iter().enumerate() {
                for (v, g) in p[c * N..(c + 1) * N].iter_mut().zip(&gain) {
                    *v -= g * phc;
                }
            }
        }
        // Symmetrise in place: P ← (P + Pᵀ)/2.
        for c in 0..N {
            for r in 0..c {
                let avg = 0.5 * (self.p[(r, c)] + self.p[(c, r)]);
                self.p[(r, c)] = avg;
                self.p[(c, r)] = avg;
            }
        }
        true
    }
}

/// The torso angular velocity in the torso frame produced by the support leg's joint rates:
/// ω = J q̇_leg with J's columns −R_k a_k (the support leg is traversed from the foot, against the
/// model's joint direction), R_k the torso-frame rotation of joint k's child link.
#[must_use]
pub fn gyro_jacobian(
    model: &RobotModel,
    data: &KinematicsData,
    support: Foot,
) -> SMatrix<f64, 3, 6> {
    let mut j = SMatrix::<f64, 3, 6>::zeros();
    for (k, id) in JointId::leg(support).iter().enumerate() {
        let joint = model.joint(*id);
        let r = data.torso_from_link[id.child_link()].rotation;
        j.set_column(k, &(-(r * joint.axis.into_inner())));
    }
    j
}

/// The joint-motion estimator of the whole robot for one support foot.
#[derive(Clone, Debug)]
pub struct JointEstimator {
    params: EstimatorParams,
    support: Foot,
    dt: f64,
    f: Matrix3<f64>,
    q_noise: Matrix3<f64>,
    r_enc: f64,
    /// Commands of the last `delay + 3` cycles, newest last.
    history: Vec<Joints>,
    /// The per-joint filters' states (δ, δ̇, δ̈), indexed by joint (support-leg entries unused).
    offsets: [Vector3<f64>; JOINT_COUNT],
    /// Their common covariance: the per-joint filters share F, Q, r and their prior, and a Kalman
    /// filter's covariance and gain do not depend on the measurements, so one P and one K serve
    /// them all (exactly what each [`OffsetFilter`] would compute).
    offset_covariance: Matrix3<f64>,
    leg: LegFilter,
    estimate: JointState,
}

impl JointEstimator {
    /// An estimator for cycle `dt` starting at rest in the posture `q0` (commanded = measured).
    #[must_use]
    pub fn new(params: &EstimatorParams, support: Foot, dt: f64, q0: &Joints) -> Self {
        let (f, q_noise) = constant_acceleration(dt, params.process_jerk);
        let r_enc = params.encoder_variance + params.encoder_resolution.powi(2) / 12.0;
        let prior = Vector3::new(r_enc, 1e-4, 1e-2);
        Self {
            params: *params,
            support,
            dt,
            f,
            q_noise,
            r_enc,
            history: vec![*q0; params.delay_cycles + 4],
            offsets: [Vector3::zeros(); JOINT_COUNT],
            offset_covariance: Matrix3::from_diagonal(&prior),
            leg: LegFilter::new(prior),
            estimate: JointState::at_rest(*q0),
        }
    }

    /// The latest estimate (RHipYawPitch = LHipYawPitch).
    #[must_use]
    pub const fn estimate(&self) -> &JointState {
        &self.estimate
    }

    /// The commanded motion that reaches the joints now: the command of `delay` cycles ago and its
    /// backward differences.
    fn commanded(&self) -> JointState {
        let (c0, c1, c2) = (self.delayed(0), self.delayed(1), self.delayed(2));
        let mut s = JointState::at_rest(c0);
        for j in JointId::ALL {
            let v0 = (c0[j] - c1[j]) / self.dt;
            let v1 = (c1[j] - c2[j]) / self.dt;
            s.qd[j] = v0;
            s.qdd[j] = (v0 - v1) / self.dt;
        }
        s
    }

    /// One cycle: records the command `q_cmd` just sent, and updates the estimate with `reading`
    /// (taken before that command acts). `data` must hold the forward kinematics of the commanded
    /// posture that reaches the joints now (for the gyro Jacobian); pass `None` to skip the gyro.
    pub fn update(
        &mut self,
        reading: &SensorReading,
        data: Option<&KinematicsData>,
        model: &RobotModel,
    ) -> &JointState {
        let c = self.commanded();
        let leg = JointId::leg(self.support);
        // Per-joint filters for every joint outside the support leg: one covariance step, the
        // same gain for every state.
        let (gain, p) = updated_covariance(
            &predicted_covariance(&self.f, &self.offset_covariance, &self.q_noise),
            self.r_enc,
        );
        self.offset_covariance = p;
        for j in JointId::ALL {
            if leg.contains(&j) || j == JointId::RHipYawPitch || j == JointId::LHipYawPitch {
                continue;
            }
            let x = &mut self.offsets[j.index()];
            *x = self.f * *x;
            *x += gain * (reading.q[j] - c.q[j] - x[0]);
        }
        // The support-leg filter with the gyro.
        self.leg.predict(&self.f, &self.q_noise);
        let mut enc = [0.0; 6];
        for (k, j) in leg.iter().enumerate() {
            enc[k] = reading.q[*j] - c.q[*j];
        }
        let gyro = match (self.params.use_gyro, data) {
            (true, Some(d)) => {
                let jac = gyro_jacobian(model, d, self.support);
                let mut qd = nalgebra::Vector6::zeros();
                for (k, j) in leg.iter().enumerate() {
                    qd[k] = c.qd[*j];
                }
                Some((reading.gyro - jac * qd, jac))
            }
            _ => None,
        };
        let ok = self.leg.update(
            &enc,
            self.r_enc,
            gyro.as_ref()
                .map(|(w, j)| (w, j, self.params.gyro_variance)),
        );
        if !ok {
            self.leg = LegFilter::new(Vector3::new(self.r_enc, 1e-4, 1e-2));
        }
        // Assemble θ̂ = θ_c + δ̂ etc.
        let mut e = c;
        for j in JointId::ALL {
            let x = if let Some(k) = leg.iter().position(|l| *l == j) {
                self.leg.x.fixed_rows::<3>(3 * k).into_owned()
            } else if j == JointId::LHipYawPitch || j == JointId::RHipYawPitch {
                // The other leg's HipYawPitch is the support leg's (one motor).
                self.leg.x.fixed_rows::<3>(0).into_owned()
            } else {
                self.offsets[j.index()]
            };
            e.q[j] += x[0];
            e.qd[j] += x[1];
            e.qdd[j] += x[2];
        }
        e.q.couple_hip_yaw_pitch();
        e.qd.couple_hip_yaw_pitch();
        e.qdd.couple_hip_yaw_pitch();
        self.estimate = e;
        &self.estimate
    }

    /// Records the command sent this cycle.
    pub fn push_command(&mut self, q_cmd: &Joints) {
        self.history.rotate_left(1);
        if let Some(last) = self.history.last_mut() {
            *last = *q_cmd;
        }
    }

    /// The commanded posture that reaches the joints now.
    #[must_use]
    pub fn commanded_now(&self) -> Joints {
        self.delayed(0)
    }

    /// The command of d + f + k cycles ago (d, f the delay): the commands of d + k and d + k + 1
    /// cycles ago interpolated with weight f.
    fn delayed(&self, k: usize) -> Joints {
        let n = self.history.len();
        let d = self.params.delay_cycles + k;
        let f = self.params.delay_fraction;
        let (a, b) = (&self.history[n - 1 - d], &self.history[n - 2 - d]);
        if f == 0.0 {
            return *a;
        }
        let mut q = *a;
        for j in JointId::ALL {
            q[j] = a[j] + (b[j] - a[j]) * f;
        }
        q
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
    use crate::test_util::Rng;

    /// A normal variate by Box–Muller.
    fn normal(rng: &mut Rng) -> f64 {
        let u = rng.next_f64().max(1e-300);
        let v = rng.next_f64();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    #[test]
    fn offset_filter_converges_and_beats_finite_differences() {
        // δ(t) = 0.01 sin(2π·1.5 t) + 0.004, measured with σ = 5e-4 rad every 12 ms.
        let dt = 0.012;
        let sigma = 5e-4;
        let (f, q) = constant_acceleration(dt, 50.0);
        let mut filter = OffsetFilter::new(Vector3::new(1e-2, 1.0, 100.0));
        let mut rng = Rng::new(9);
        let w = std::f64::consts::TAU * 1.5;
        let (mut err_kf, mut err_fd, mut err_pos_kf, mut err_pos_raw) = (0.0, 0.0, 0.0, 0.0);
        let mut n = 0.0;
        let mut prev_z = 0.0;
        for k in 0..2000 {
            let t = f64::from(k) * dt;
            let truth = 0.01 * (w * t).sin() + 0.004;
            let rate = 0.01 * w * (w * t).cos();
            let z = truth + sigma * normal(&mut rng);
            filter.predict(&f, &q);
            filter.update(z, sigma * sigma);
            if k > 100 {
                err_kf += (filter.x[1] - rate).powi(2);
                err_fd += ((z - prev_z) / dt - rate).powi(2);
                err_pos_kf += (filter.x[0] - truth).powi(2);
                err_pos_raw += (z - truth).powi(2);
                n += 1.0;
            }
            prev_z = z;
        }
        let (rms_kf, rms_fd) = ((err_kf / n).sqrt(), (err_fd / n).sqrt());
        assert!(rms_kf < 0.5 * rms_fd, "rate: KF {rms_kf} vs FD {rms_fd}");
        assert!((err_pos_kf / n).sqrt() < (err_pos_raw / n).sqrt(), "angle");
    }

    #[test]
    fn structured_prediction_equals_the_dense_one() {
        let (f, q) = constant_acceleration(0.012, 50.0);
        let mut rng = Rng::new(4);
        let mut leg = LegFilter::new(Vector3::new(1e-4, 1e-2, 1.0));
        for i in 0..18 {
            leg.x[i] = rng.uniform(-1.0, 1.0);
            for j in 0..=i {
                let v = rng.uniform(-0.1, 0.1) + if i == j { 1.0 } else { 0.0 };
                leg.p[(i, j)] = v;
                leg.p[(j, i)] = v;
            }
        }
        let mut big_f = SMatrix::<f64, 18, 18>::zeros();
        let mut big_q = SMatrix::<f64, 18, 18>::zeros();
        for j in 0..6 {
            big_f.fixed_view_mut::<3, 3>(3 * j, 3 * j).copy_from(&f);
            big_q.fixed_view_mut::<3, 3>(3 * j, 3 * j).copy_from(&q);
        }
        let (x, p) = (big_f * leg.x, big_f * leg.p * big_f.transpose() + big_q);
        leg.predict(&f, &q);
        assert!((leg.x - x).norm() < 1e-14);
        assert!((leg.p - p).norm() < 1e-13);
    }

    #[test]
    fn sequential_update_equals_the_batch_update() {
        let mut rng = Rng::new(21);
        let mut leg = LegFilter::new(Vector3::new(1e-4, 1e-2, 1.0));
        for i in 0..18 {
            leg.x[i] = rng.uniform(-0.1, 0.1);
            for j in 0..=i {
                let v = rng.uniform(-1e-3, 1e-3) + if i == j { 1e-2 } else { 0.0 };
                leg.p[(i, j)] = v;
                leg.p[(j, i)] = v;
            }
        }
        let jac = SMatrix::<f64, 3, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let enc: [f64; 6] = std::array::from_fn(|_| rng.uniform(-0.01, 0.01));
        let w = Vector3::new(0.1, -0.2, 0.05);
        let (r_enc, r_gyro) = (2.5e-7, 1e-4);
        // dense batch update
        let mut h = SMatrix::<f64, 9, 18>::zeros();
        let mut z = SVector::<f64, 9>::zeros();
        let mut r = SMatrix::<f64, 9, 9>::zeros();
        for k in 0..6 {
            h[(k, 3 * k)] = 1.0;
            z[k] = enc[k];
            r[(k, k)] = r_enc;
            for a in 0..3 {
                h[(6 + a, 3 * k + 1)] = jac[(a, k)];
            }
        }
        for a in 0..3 {
            z[6 + a] = w[a];
            r[(6 + a, 6 + a)] = r_gyro;
        }
        let s = h * leg.p * h.transpose() + r;
        let k = leg.p * h.transpose() * s.try_inverse().unwrap();
        let x = leg.x + k * (z - h * leg.x);
        let p = leg.p - k * h * leg.p;
        assert!(leg.update(&enc, r_enc, Some((&w, &jac, r_gyro))));
        assert!(
            (leg.x - x).norm() < 1e-12 * x.norm().max(1.0),
            "{}",
            (leg.x - x).norm()
        );
        assert!((leg.p - p).norm() < 1e-12, "{}", (leg.p - p).norm());
    }

    #[test]
    fn gyro_improves_the_leg_rate_estimate() {
        let dt = 0.012;
        let (f, q) = constant_acceleration(dt, 50.0);
        let mut rng = Rng::new(10);
        let jac = SMatrix::<f64, 3, 6>::from_row_slice(&[
            0.0, 1.0, 0.0, 0.0, 0.0, 1.0, //
            0.7, 0.0, 1.0, 1.0, 1.0, 0.0, //
            -0.7, 0.0, 0.0, 0.0, 0.0, 0.0,
        ]);
        let r_enc = 5e-4f64.powi(2);
        let r_gyro = 0.01f64.powi(2);
        let mut with = LegFilter::new(Vector3::new(1e-4, 1e-2, 1.0));
        let mut without = with;
        let (mut e_with, mut e_without) = (0.0, 0.0);
        for k in 0..1500 {
            let t = f64::from(k) * dt;
            let mut enc = [0.0; 6];
            let mut rate = nalgebra::Vector6::zeros();
            for j in 0..6 {
                let w = 2.0 + f64::from(u32::try_from(j).unwrap_or(0));
                enc[j] = 0.01 * (w * t).sin() + 5e-4 * normal(&mut rng);
                rate[j] = 0.01 * w * (w * t).cos();
            }
            let gyro = jac * rate
                + Vector3::new(normal(&mut rng), normal(&mut rng), normal(&mut rng)) * 0.01;
            with.predict(&f, &q);
            without.predict(&f, &q);
            assert!(with.update(&enc, r_enc, Some((&gyro, &jac, r_gyro))));
            assert!(without.update(&enc, r_enc, None));
            if k > 200 {
                for j in 0..6 {
                    e_with += (with.x[3 * j + 1] - rate[j]).powi(2);
                    e_without += (without.x[3 * j + 1] - rate[j]).powi(2);
                }
            }
        }
        assert!(e_with < 0.8 * e_without, "{e_with} vs {e_without}");
    }

    #[test]
    fn shared_covariance_equals_one_filter_per_joint() {
        // Constant command, so the commanded motion is (q0, 0, 0) and the estimate of a joint
        // outside the support leg is q0 + δ̂ of its own filter.
        let params = EstimatorParams::default();
        let dt = 0.012;
        let q0 = Joints::ZERO;
        let mut estimator = JointEstimator::new(&params, Foot::Left, dt, &q0);
        let (f, q) = constant_acceleration(dt, params.process_jerk);
        let r_enc = params.encoder_variance + params.encoder_resolution.powi(2) / 12.0;
        let mut filters = [OffsetFilter::new(Vector3::new(r_enc, 1e-4, 1e-2)); JOINT_COUNT];
        let model = RobotModel::nao_v6();
        let mut rng = Rng::new(11);
        let others = [
            JointId::HeadYaw,
            JointId::LShoulderRoll,
            JointId::RKneePitch,
        ];
        for k in 0..300 {
            let t = f64::from(k) * dt;
            let mut reading = SensorReading::default();
            for (i, j) in others.iter().enumerate() {
                reading.q[*j] = 0.02 * (t * (1.0 + f64::from(u8::try_from(i).unwrap_or(0)))).sin()
                    + 5e-4 * normal(&mut rng);
            }
            estimator.push_command(&q0);
            let e = *estimator.update(&reading, None, &model);
            for j in others {
                let filter = &mut filters[j.index()];
                filter.predict(&f, &q);
                filter.update(reading.q[j], r_enc);
                assert_eq!(e.q[j], filter.x[0], "{j:?} at cycle {k}");
                assert_eq!(e.qd[j], filter.x[1], "{j:?} at cycle {k}");
                assert_eq!(e.qdd[j], filter.x[2], "{j:?} at cycle {k}");
            }
        }
    }
}
