//! The LQR balancer on coupled joint pairs (paper Section 3.2, eqs. 11–16).
//!
//! The support leg's hip and ankle joints are moved in pairs: the pitch pair changes HipPitch by
//! Δθ′ and AnklePitch by β·Δθ′, the roll pair HipRoll and AnkleRoll likewise. By the chain rule
//! (eq. 11) ∂p/∂φ′ = ∂p/∂φ_hip + β·∂p/∂φ_ankle for φ ∈ {θ, θ̇, θ̈}. With e = p − p_d and
//! Δθ = θ̇ΔT + θ̈ΔT²/2 + θ⃛ΔT³/6, Δθ̇ = θ̈ΔT + θ⃛ΔT²/2, Δθ̈ = θ⃛ΔT the error changes by (eq. 12)
//!
//! Δe = a₁θ̇′_r + a₂θ̈′_r + b₁θ⃛′_r + a₃θ̇′_p + a₄θ̈′_p + b₂θ⃛′_p,
//! a₁ = ∂p/∂θ′ ΔT,  a₂ = ∂p/∂θ′ ΔT²/2 + ∂p/∂θ̇′ ΔT,
//! b₁ = ∂p/∂θ′ ΔT³/6 + ∂p/∂θ̇′ ΔT²/2 + ∂p/∂θ̈′ ΔT   (roll; a₃, a₄, b₂ likewise for pitch),
//!
//! giving x⁺ = A x + B u with x = (eₓ, e_y, θ̇′_r, θ̈′_r, θ̇′_p, θ̈′_p), u = (θ⃛′_r, θ⃛′_p) and A, B of
//! eq. (14). The model is rebuilt every cycle from the ZMP derivatives at the estimated state, the
//! finite-horizon Riccati recursion (eq. 16) of horizon k gives u = −(R + BᵀP_{k−1}B)⁻¹BᵀP_{k−1}A x
//! (eq. 15), and the pair angles advance by θ′⁺ = θ′ + ΔTθ̇′ + ΔT²/2 θ̈′ + ΔT³/6 θ⃛′.

use super::riccati::{RiccatiError, finite_horizon, lqr_gain, riccati_step_and_gain};
use crate::Foot;
use crate::dynamics::{ZmpDerivatives, dof_index};
use crate::robot::joint::{JointId, Joints};
use nalgebra::{Matrix6, SMatrix, Vector2, Vector6};
use serde::{Deserialize, Serialize};

/// Tuning of the LQR balancer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LqrParams {
    /// β of the pitch pair (AnklePitch = β·HipPitch change). Default −1: the torso keeps its
    /// orientation to first order while the leg tilts about the ankle.
    pub beta_pitch: f64,
    /// β of the roll pair. Default −1, for the same reason.
    pub beta_roll: f64,
    /// Weight of the squared ZMP error, 1/m². Default 1.
    pub q_error: f64,
    /// Weight of the squared pair rates θ̇′, s²/rad². Default 1e-4.
    pub q_rate: f64,
    /// Weight of the squared pair accelerations θ̈′, s⁴/rad². Default 1e-6.
    pub q_acceleration: f64,
    /// Weight of the squared pair jerks θ⃛′ (the controls), s⁶/rad². Default 1e-8.
    pub r_jerk: f64,
    /// Horizon k of the finite-horizon recursion, cycles. Default 50 (0.6 s at 12 ms). The ZMP's
    /// response to the pairs is non-minimum-phase (the cart-table zero e^(−ΔT√(g/c_z)) ≈ 0.93 per
    /// cycle): with horizons below about 35 cycles the receding-horizon gain destabilises the
    /// model; at 50 the closed loop's slowest pole is 0.95, close to the infinite-horizon 0.94.
    pub horizon: usize,
    /// Preview the known future changes of the error over the horizon
    /// ([`LqrBalancer::step_previewed`]): the demanded ZMP's ramps, and the shift of the ZMP
    /// that the kick leg's weight makes as it follows its planned path (rehearsed at the start
    /// with the support leg held in the lean). Default `true`; `false` is the paper's LQR, which
    /// assumes the demanded ZMP constant and meets the kick leg's weight only once it has moved
    /// the measured ZMP: it lags the strike-out's sideways swing of the leg (the paper's ±25°
    /// kicks then keep 7.1–7.7 mm on the servo plant instead of 14.3–14.5 mm, and 4 of the 144
    /// LQR kicks of the engine's grid test leave the support polygon instead of none).
    pub preview: bool,
}

impl Default for LqrParams {
    fn default() -> Self {
        Self {
            beta_pitch: -1.0,
            beta_roll: -1.0,
            q_error: 1.0,
            q_rate: 1e-4,
            q_acceleration: 1e-6,
            r_jerk: 1e-8,
            horizon: 50,
            preview: true,
        }
    }
}

impl LqrParams {
    /// Checks the parameters.
    ///
    /// # Errors
    /// A message naming the parameter and the valid range.
    pub fn validate(&self) -> Result<(), (&'static str, f64, &'static str)> {
        for (name, v, ok, expected) in [
            (
                "lqr.beta_pitch",
                self.beta_pitch,
                self.beta_pitch.abs() <= 5.0,
                "|β| ≤ 5",
            ),
            (
                "lqr.beta_roll",
                self.beta_roll,
                self.beta_roll.abs() <= 5.0,
                "|β| ≤ 5",
            ),
            // The weights' envelope: twelve orders of magnitude around the defaults, where the
            // Riccati recursion stays well conditioned (as the preview controller's).
            (
                "lqr.q_error",
                self.q_error,
                (1e-6..=1e6).contains(&self.q_error),
                "1e-6 … 1e6",
            ),
            (
                "lqr.q_rate",
                self.q_rate,
                (0.0..=1e6).contains(&self.q_rate),
                "0 … 1e6",
            ),
            (
                "lqr.q_acceleration",
                self.q_acceleration,
                (0.0..=1e6).contains(&self.q_acceleration),
                "0 … 1e6",
            ),
            (
                "lqr.r_jerk",
                self.r_jerk,
                (1e-16..=1e2).contains(&self.r_jerk),
                "1e-16 … 100",
            ),
        ] {
            if !(v.is_finite() && ok) {
                return Err((name, v, expected));
            }
        }
        #[allow(clippy::cast_precision_loss)]
        let k = self.horizon as f64;
        if !(1..=1000).contains(&self.horizon) {
            return Err(("lqr.horizon", k, "1 ≤ k ≤ 1000 cycles"));
        }
        Ok(())
    }
}

/// The state of the pair angles (roll, pitch): angle, rate, acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct PairState {
    /// θ′ (roll, pitch), rad.
    pub angle: Vector2<f64>,
    /// θ̇′, rad/s.
    pub rate: Vector2<f64>,
    /// θ̈′, rad/s².
    pub acceleration: Vector2<f64>,
}

/// The chain-rule derivatives of the ZMP with respect to one pair (eq. 11): (∂p/∂θ′, ∂p/∂θ̇′,
/// ∂p/∂θ̈′).
#[must_use]
pub fn pair_derivatives(
    d: &ZmpDerivatives,
    hip: JointId,
    ankle: JointId,
    beta: f64,
) -> [Vector2<f64>; 3] {
    let (h, a) = (dof_index(hip), dof_index(ankle));
    [
        d.d_q[h] + d.d_q[a] * beta,
        d.d_qd[h] + d.d_qd[a] * beta,
        d.d_qdd[h] + d.d_qdd[a] * beta,
    ]
}

/// The linear model (A, B) of eqs. (12)–(14) for cycle `dt` from the ZMP derivatives `d` of the
/// state standing on `support`.
#[must_use]
pub fn linear_model(
    d: &ZmpDerivatives,
    support: Foot,
    params: &LqrParams,
    dt: f64,
) -> (Matrix6<f64>, SMatrix<f64, 6, 2>) {
    let leg = JointId::leg(support);
    let roll = pair_derivatives(d, leg[1], leg[5], params.beta_roll);
    let pitch = pair_derivatives(d, leg[2], leg[4], params.beta_pitch);
    let (t, t2, t3) = (dt, dt * dt, dt * dt * dt);
    let coeffs = |p: &[Vector2<f64>; 3]| {
        (
            p[0] * t,
            p[0] * (t2 / 2.0) + p[1] * t,
            p[0] * (t3 / 6.0) + p[1] * (t2 / 2.0) + p[2] * t,
        )
    };
    let (a1, a2, b1) = coeffs(&roll);
    let (a3, a4, b2) = coeffs(&pitch);
    let mut a = Matrix6::identity();
    for (row, axis) in [(0, 0), (1, 1)] {
        a[(row, 2)] = a1[axis];
        a[(row, 3)] = a2[axis];
        a[(row, 4)] = a3[axis];
        a[(row, 5)] = a4[axis];
    }
    a[(2, 3)] = t;
    a[(4, 5)] = t;
    let mut b = SMatrix::<f64, 6, 2>::zeros();
    b[(0, 0)] = b1.x;
    b[(1, 0)] = b1.y;
    b[(0, 1)] = b2.x;
    b[(1, 1)] = b2.y;
    b[(2, 0)] = t2 / 2.0;
    b[(3, 0)] = t;
    b[(4, 1)] = t2 / 2.0;
    b[(5, 1)] = t;
    (a, b)
}

/// The cost matrices Q (6×6) and R (2×2).
#[must_use]
pub fn cost(params: &LqrParams) -> (Matrix6<f64>, nalgebra::Matrix2<f64>) {
    let q = Matrix6::from_diagonal(&Vector6::new(
        params.q_error,
        params.q_error,
        params.q_rate,
        params.q_acceleration,
        params.q_rate,
        params.q_acceleration,
    ));
    (q, nalgebra::Matrix2::identity() * params.r_jerk)
}

/// The LQR balancer: the pair state and one control step per cycle.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct LqrBalancer {
    /// Pair angles, rates and accelerations.
    pub pairs: PairState,
}

impl LqrBalancer {
    /// One cycle: builds the model from `d`, computes the jerks u for the error `error` = p − p_d
    /// (eq. 15 with the horizon-k recursion) and advances the pair state. Returns u.
    ///
    /// # Errors
    /// [`RiccatiError`] if R + BᵀPB is singular (not for valid parameters).
    pub fn step(
        &mut self,
        error: &Vector2<f64>,
        d: &ZmpDerivatives,
        support: Foot,
        params: &LqrParams,
        dt: f64,
    ) -> Result<Vector2<f64>, RiccatiError> {
        let (a, b) = linear_model(d, support, params, dt);
        let (q, r) = cost(params);
        let p = finite_horizon(&a, &b, &q, &r, params.horizon)?;
        let k = lqr_gain(&a, &b, &r, &p)?;
        let x = self.state(error);
        let u = -(k * x);
        let u = Vector2::new(u[0], u[1]);
        self.advance(&u, dt);
        Ok(u)
    }

    /// One cycle with the known future changes of the error previewed: the finite-horizon
    /// optimum of Σₖ xₖᵀQxₖ + uₖᵀRuₖ (k = 0 … N−1, + x_NᵀQx_N) for x_{k+1} = A xₖ + B uₖ + wₖ,
    /// wₖ = (δₖ, 0, 0, 0, 0) with δₖ = `increments[k]` the change of the error e = p − p_d from
    /// cycle k to k + 1 that the pairs do not make (m), A and B held over the horizon as in
    /// [`Self::step`]. With the value function xᵀP⁽ᵏ⁾x + 2s⁽ᵏ⁾ᵀx of the cycles still to go
    /// (P⁽ᴺ⁾ = Q, s⁽ᴺ⁾ = 0, P⁽ᵏ⁾ the Riccati recursion of eq. 16),
    ///
    /// Kₖ = (R + BᵀP⁽ᵏ⁺¹⁾B)⁻¹BᵀP⁽ᵏ⁺¹⁾A,  s⁽ᵏ⁾ = (A − BKₖ)ᵀ(P⁽ᵏ⁺¹⁾wₖ + s⁽ᵏ⁺¹⁾)  (k = N−1 … 1),
    /// u₀ = −(R + BᵀP⁽¹⁾B)⁻¹Bᵀ(P⁽¹⁾(A x₀ + w₀) + s⁽¹⁾),
    ///
    /// which is [`Self::step`]'s u = −K x when every δₖ is zero. `increments` has at least N
    /// entries (N = `params.horizon`); `riccati` holds N matrices and `gains` N − 1 (the
    /// workspace, no allocation; a shorter workspace shortens the horizon). Returns u and
    /// advances the pair state as [`Self::step`].
    ///
    /// # Errors
    /// [`RiccatiError`] if R + BᵀPB is singular (not for valid parameters).
    #[allow(clippy::too_many_arguments)]
    pub fn step_previewed(
        &mut self,
        error: &Vector2<f64>,
        d: &ZmpDerivatives,
        support: Foot,
        params: &LqrParams,
        dt: f64,
        increments: &[Vector2<f64>],
        riccati: &mut [Matrix6<f64>],
        gains: &mut [SMatrix<f64, 2, 6>],
    ) -> Result<Vector2<f64>, RiccatiError> {
        let n = params
            .horizon
            .min(riccati.len())
            .min(increments.len())
            .min(gains.len() + 1);
        let (a, b) = linear_model(d, support, params, dt);
        let (q, r) = cost(params);
        // riccati[j] = P with j cycles to go: P⁽ᴺ⁻ʲ⁾; gains[j] its gain, K_{N−j−1}.
        riccati[0] = q;
        for j in 1..n {
            let (next, gain) = riccati_step_and_gain(&a, &b, &q, &r, &riccati[j - 1])?;
            riccati[j] = next;
            gains[j - 1] = gain;
        }
        let w = |k: usize| Vector6::new(increments[k].x, increments[k].y, 0.0, 0.0, 0.0, 0.0);
        let mut s_next = Vector6::zeros();
        for k in (1..n).rev() {
            let j = n - k - 1;
            s_next = (a - b * gains[j]).transpose() * (riccati[j] * w(k) + s_next);
        }
        let p1 = &riccati[n - 1];
        let x = self.state(error);
        let chol =
            nalgebra::Cholesky::new(r + b.transpose() * p1 * b).ok_or(RiccatiError::Singular {
                iteration: 0,
                what: "R + B^T·P·B",
            })?;
        let u = -chol.solve(&(b.transpose() * (p1 * (a * x + w(0)) + s_next)));
        self.advance(&u, dt);
        Ok(u)
    }

    /// The model's state x = (eₓ, e_y, θ̇′_r, θ̈′_r, θ̇′_p, θ̈′_p) for the error `error`.
    fn state(&self, error: &Vector2<f64>) -> Vector6<f64> {
        let s = &self.pairs;
        Vector6::new(
            error.x,
            error.y,
            s.rate.x,
            s.acceleration.x,
            s.rate.y,
            s.acceleration.y,
        )
    }

    /// θ′⁺ = θ′ + ΔTθ̇′ + ΔT²/2 θ̈′ + ΔT³/6 u, θ̇′⁺ = θ̇′ + ΔTθ̈′ + ΔT²/2 u, θ̈′⁺ = θ̈′ + ΔT u.
    fn advance(&mut self, u: &Vector2<f64>, dt: f64) {
        let p = &mut self.pairs;
        p.angle += p.rate * dt + p.acceleration * (dt * dt / 2.0) + u * (dt * dt * dt / 6.0);
        p.rate += p.acceleration * dt + u * (dt * dt / 2.0);
        p.acceleration += u * dt;
    }

    /// Adds the pair angles to the support leg of `base` (HipRoll += θ′_r, AnkleRoll += β_r θ′_r,
    /// HipPitch += θ′_p, AnklePitch += β_p θ′_p).
    #[must_use]
    pub fn apply(&self, base: &Joints, support: Foot, params: &LqrParams) -> Joints {
        let leg = JointId::leg(support);
        let mut q = *base;
        let (r, p) = (self.pairs.angle.x, self.pairs.angle.y);
        q[leg[1]] += r;
        q[leg[5]] += params.beta_roll * r;
        q[leg[2]] += p;
        q[leg[4]] += params.beta_pitch * p;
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
    use crate::control::riccati::solve_dare;
    use crate::dynamics::{JointState, ZmpWorkspace, zmp_with_derivatives};
    use crate::robot::{RobotModel, StandParams, stand_posture};

    pub(super) fn stand_derivatives() -> ZmpDerivatives {
        let model = RobotModel::nao_v6();
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        let mut ws = ZmpWorkspace::new(&model);
        let mut d = ZmpDerivatives::default();
        zmp_with_derivatives(
            &model,
            &mut ws,
            Foot::Left,
            &JointState::at_rest(stand.q),
            &mut d,
        )
        .unwrap();
        d
    }

    #[test]
    fn lqr_stabilises_its_linear_model() {
        let d = stand_derivatives();
        let params = LqrParams::default();
        let dt = 0.012;
        let (a, b) = linear_model(&d, Foot::Left, &params, dt);
        let (q, r) = cost(&params);
        let p = finite_horizon(&a, &b, &q, &r, params.horizon).unwrap();
        let k = lqr_gain(&a, &b, &r, &p).unwrap();
        let closed = a - b * k;
        let radius = closed
            .complex_eigenvalues()
            .iter()
            .map(|e| e.norm())
            .fold(0.0, f64::max);
        assert!(radius < 1.0, "spectral radius {radius}");
        // and on that model an initial 2 cm error decays
        let mut x = Vector6::new(0.02, -0.01, 0.0, 0.0, 0.0, 0.0);
        for _ in 0..200 {
            x = closed * x;
        }
        assert!(x.fixed_rows::<2>(0).norm() < 1e-4, "{x}");
    }

    /// The previewed step's first control is the optimum of the whole horizon's quadratic
    /// programme, solved by stacking: with X = Φx₀ + ΓU + ΨW (x₁ … x_N), J = Σₖ xₖᵀQxₖ + UᵀR̄U
    /// is least at U = −(ΓᵀQ̄Γ + R̄)⁻¹ΓᵀQ̄(Φx₀ + ΨW); and with no increments it is the plain step.
    #[test]
    fn the_previewed_step_is_the_optimum_of_the_stacked_programme() {
        use nalgebra::{DMatrix, DVector};
        let d = stand_derivatives();
        let dt = 0.012;
        for horizon in [1, 2, 8, 20] {
            let params = LqrParams {
                horizon,
                ..LqrParams::default()
            };
            let (a, b) = linear_model(&d, Foot::Left, &params, dt);
            let (q, r) = cost(&params);
            let error = Vector2::new(0.004, -0.007);
            let pairs = PairState {
                angle: Vector2::new(0.01, -0.02),
                rate: Vector2::new(0.05, -0.03),
                acceleration: Vector2::new(-0.4, 0.7),
            };
            #[allow(clippy::cast_precision_loss)]
            let increments: Vec<Vector2<f64>> = (0..horizon)
                .map(|k| {
                    let t = k as f64;
                    Vector2::new(1e-3 * (0.3 * t).sin(), -4e-4 * (0.2 * t + 1.0).cos())
                })
                .collect();
            let mut riccati = vec![Matrix6::zeros(); horizon];
            let mut gains = vec![SMatrix::<f64, 2, 6>::zeros(); horizon];
            let mut previewed = LqrBalancer { pairs };
            let u = previewed
                .step_previewed(
                    &error,
                    &d,
                    Foot::Left,
                    &params,
                    dt,
                    &increments,
                    &mut riccati,
                    &mut gains,
                )
                .unwrap();
            // The stacked programme.
            let n = horizon;
            let x0 = Vector6::new(
                error.x,
                error.y,
                pairs.rate.x,
                pairs.acceleration.x,
                pairs.rate.y,
                pairs.acceleration.y,
            );
            let mut phi = DMatrix::zeros(6 * n, 6);
            let mut gamma = DMatrix::zeros(6 * n, 2 * n);
            let mut free = DVector::zeros(6 * n);
            let mut power = Matrix6::identity(); // Aᵏ
            for k in 1..=n {
                power = a * power;
                phi.view_mut((6 * (k - 1), 0), (6, 6)).copy_from(&power);
                // x_k = Aᵏx₀ + Σ_{i<k} A^{k−1−i}(B uᵢ + wᵢ)
                let mut drift = Vector6::zeros();
                for i in 0..k {
                    let mut ai = Matrix6::identity();
                    for _ in 0..(k - 1 - i) {
                        ai = a * ai;
                    }
                    gamma
                        .view_mut((6 * (k - 1), 2 * i), (6, 2))
                        .copy_from(&(ai * b));
                    let w = Vector6::new(increments[i].x, increments[i].y, 0.0, 0.0, 0.0, 0.0);
                    drift += ai * w;
                }
                free.rows_mut(6 * (k - 1), 6).copy_from(&drift);
            }
            let mut q_bar = DMatrix::zeros(6 * n, 6 * n);
            let mut r_bar = DMatrix::zeros(2 * n, 2 * n);
            for k in 0..n {
                q_bar.view_mut((6 * k, 6 * k), (6, 6)).copy_from(&q);
                r_bar.view_mut((2 * k, 2 * k), (2, 2)).copy_from(&r);
            }
            let hessian = gamma.transpose() * &q_bar * &gamma + r_bar;
            let rhs = gamma.transpose() * &q_bar * (phi * x0 + free);
            let stacked = -hessian.lu().solve(&rhs).unwrap();
            let oracle = Vector2::new(stacked[0], stacked[1]);
            assert!(
                (u - oracle).norm() <= 1e-6 * oracle.norm(),
                "N = {n}: {u} vs {oracle}"
            );
            // With no increments the previewed step is the paper's.
            let zeros = vec![Vector2::zeros(); horizon];
            let mut plain = LqrBalancer { pairs };
            let mut with_zeros = LqrBalancer { pairs };
            let u_plain = plain.step(&error, &d, Foot::Left, &params, dt).unwrap();
            let u_zeros = with_zeros
                .step_previewed(
                    &error,
                    &d,
                    Foot::Left,
                    &params,
                    dt,
                    &zeros,
                    &mut riccati,
                    &mut gains,
                )
                .unwrap();
            assert!(
                (u_plain - u_zeros).norm() <= 1e-8 * u_plain.norm(),
                "N = {n}: {u_plain} vs {u_zeros}"
            );
            assert!((plain.pairs.angle - with_zeros.pairs.angle).norm() < 1e-12);
        }
    }

    #[test]
    fn doubling_equals_the_stepwise_recursion_on_the_kick_model() {
        let d = stand_derivatives();
        let params = LqrParams::default();
        let (a, b) = linear_model(&d, Foot::Left, &params, 0.012);
        let (q, r) = cost(&params);
        for k in [1, 2, 5, 25, 50, 51, 100] {
            let fast = finite_horizon(&a, &b, &q, &r, k).unwrap();
            let slow = crate::control::riccati::finite_horizon_stepwise(&a, &b, &q, &r, k).unwrap();
            assert!(
                (fast - slow).norm() <= 1e-8 * slow.norm(),
                "k = {k}: {}",
                (fast - slow).norm() / slow.norm()
            );
        }
    }

    #[test]
    fn finite_horizon_converges_to_the_dare() {
        let d = stand_derivatives();
        let params = LqrParams::default();
        let (a, b) = linear_model(&d, Foot::Left, &params, 0.012);
        let (q, r) = cost(&params);
        let p = solve_dare(&a, &b, &q, &r).unwrap();
        let mut last = f64::INFINITY;
        for k in [1, 5, 25, 100, 400, 1600] {
            let pk = finite_horizon(&a, &b, &q, &r, k).unwrap();
            let err = (pk - p).norm() / p.norm();
            assert!(
                err <= last * (1.0 + 1e-6) + 1e-13,
                "k = {k}: {err} > {last}"
            );
            last = err;
        }
        assert!(last < 1e-6, "{last}");
    }

    #[test]
    fn model_matches_the_paper_structure() {
        let d = stand_derivatives();
        let params = LqrParams::default();
        let dt = 0.012;
        let (a, b) = linear_model(&d, Foot::Left, &params, dt);
        let leg = JointId::LEFT_LEG;
        let pitch = pair_derivatives(&d, leg[2], leg[4], params.beta_pitch);
        assert!((a[(0, 4)] - pitch[0].x * dt).abs() < 1e-15);
        assert!((a[(1, 5)] - (pitch[0].y * dt * dt / 2.0 + pitch[1].y * dt)).abs() < 1e-15);
        let b2 = pitch[0] * (dt.powi(3) / 6.0) + pitch[1] * (dt * dt / 2.0) + pitch[2] * dt;
        assert!((b[(0, 1)] - b2.x).abs() < 1e-15 && (b[(1, 1)] - b2.y).abs() < 1e-15);
        assert_eq!(a[(2, 3)], dt);
        assert_eq!(b[(5, 1)], dt);
        assert_eq!(a[(3, 2)], 0.0);
    }
}
