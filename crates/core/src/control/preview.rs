//! The cart-table preview controller (paper Section 3.3; Kajita et al. 2003, Katayama et al. 1985).
//!
//! **Model**, per horizontal axis, cycle T, COM height c_z above the ZMP plane (the sole):
//! x = (c, ċ, c̈), u = c⃛ (jerk),
//!
//! x(k+1) = A x(k) + B u(k),  p(k) = C x(k),
//! A = [[1, T, T²/2], [0, 1, T], [0, 0, 1]],  B = (T³/6, T²/2, T)ᵀ,  C = (1, 0, −c_z/g)  (eq. 17)
//!
//! **Gains** (Katayama's integral-action form, solved once per parameter set): the incremental
//! system X̃(k) = (e(k); Δx(k)) with
//! Ã = [[1, CA], [0, A]], B̃ = (CB; B), Q̃ = diag(Q_e, 0, 0, 0), R, and P̃ the DARE solution:
//! with S = R + B̃ᵀP̃B̃,
//!
//! Gᵢ = S⁻¹ B̃ᵀP̃Ĩ,  Gₓ = S⁻¹ B̃ᵀP̃F̃,  Ĩ = (1, 0, 0, 0)ᵀ, F̃ = (CA; A),
//! Ãc = Ã − B̃ S⁻¹ B̃ᵀP̃Ã,  X̃₁ = −ÃcᵀP̃Ĩ,  X̃ⱼ = ÃcᵀX̃ⱼ₋₁,
//! G_p(1) = −Gᵢ,  G_p(j) = S⁻¹ B̃ᵀX̃ⱼ₋₁ (j = 2 … N).
//!
//! **Control** u(k) = −Gᵢ Σᵢ₌₀ᵏ e(i) − Gₓ x(k) − Σⱼ₌₁ᴺ G_p(j) p_ref(k+j), with e = p − p_ref. In
//! the kick engine p is the ZMP *measured* by inverse dynamics (paper Section 3.3), x the
//! controller's own COM plan. The error integral is kept without leak.

use super::riccati::{RiccatiError, solve_dare};
use crate::dynamics::GRAVITY;
use nalgebra::{Matrix1, Matrix3, Matrix4, Matrix4x1, RowVector3, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Parameters of the preview controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PreviewParams {
    /// Weight Q_e of the squared ZMP error (1/m²). Default 1.
    pub q_error: f64,
    /// Weight R of the squared jerk (s⁶/m²). Default 1e-8: the original engine's 1e-9 (in SI)
    /// tracked so tightly that the kick leg's swing excited the joint servos; 1e-8 keeps the
    /// response within a cycle or two of the reference while the COM jerk stays below 10 m/s³.
    pub r_jerk: f64,
    /// Preview horizon N in cycles. Default 50 (original engine: 50 cycles).
    pub horizon: usize,
}

impl Default for PreviewParams {
    fn default() -> Self {
        Self {
            q_error: 1.0,
            r_jerk: 1e-8,
            horizon: 50,
        }
    }
}

/// Errors of the preview controller design.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PreviewError {
    /// A parameter is out of range.
    #[error("invalid preview parameter {name} = {}: {expected}", crate::display::Num(*.value))]
    Invalid {
        /// Parameter.
        name: &'static str,
        /// Value.
        value: f64,
        /// What would be valid.
        expected: &'static str,
    },
    /// The Riccati equation could not be solved.
    #[error("preview controller (preview.q_error, preview.r_jerk): {0}")]
    Riccati(#[from] RiccatiError),
}

/// The cart-table model of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartTable {
    /// A.
    pub a: Matrix3<f64>,
    /// B.
    pub b: Vector3<f64>,
    /// C.
    pub c: RowVector3<f64>,
}

impl CartTable {
    /// The model for cycle `dt` (s) and COM height `com_height` (m).
    #[must_use]
    pub fn new(dt: f64, com_height: f64) -> Self {
        Self {
            a: Matrix3::new(1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 1.0),
            b: Vector3::new(dt * dt * dt / 6.0, 0.5 * dt * dt, dt),
            c: RowVector3::new(1.0, 0.0, -com_height / GRAVITY),
        }
    }
}

/// Gains of the preview controller.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewGains {
    /// The model the gains were designed for.
    pub model: CartTable,
    /// Cycle time, s.
    pub dt: f64,
    /// COM height, m.
    pub com_height: f64,
    /// Gᵢ.
    pub integral: f64,
    /// Gₓ.
    pub state: RowVector3<f64>,
    /// G_p(1 … N).
    pub preview: Vec<f64>,
    /// P̃, the DARE solution (for residual checks).
    pub riccati: Matrix4<f64>,
}

impl PreviewGains {
    /// Designs the gains (module documentation).
    ///
    /// # Errors
    /// [`PreviewError::Invalid`] for non-finite or non-positive parameters, or a Riccati failure.
    pub fn design(dt: f64, com_height: f64, params: &PreviewParams) -> Result<Self, PreviewError> {
        let check = |name, value: f64, ok: bool, expected| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(PreviewError::Invalid {
                    name,
                    value,
                    expected,
                })
            }
        };
        check("cycle_time", dt, dt > 0.0 && dt <= 0.1, "0 < dt ≤ 0.1 s")?;
        check(
            "stand.com_height",
            com_height,
            com_height > 0.0 && com_height <= 2.0,
            "0 < c_z ≤ 2 m",
        )?;
        check(
            "preview.q_error",
            params.q_error,
            (1e-6..=1e6).contains(&params.q_error),
            "1e-6 ≤ Q_e ≤ 1e6",
        )?;
        check(
            "preview.r_jerk",
            params.r_jerk,
            (1e-16..=1e2).contains(&params.r_jerk),
            "1e-16 ≤ R ≤ 100 s⁶/m²",
        )?;
        #[allow(clippy::cast_precision_loss)]
        let n = params.horizon as f64;
        check(
            "preview.horizon",
            n,
            (1..=2000).contains(&params.horizon),
            "1 ≤ N ≤ 2000 cycles",
        )?;
        let model = CartTable::new(dt, com_height);
        let (a, b, c) = (model.a, model.b, model.c);
        let ca = c * a;
        let cb = (c * b)[0];
        let mut at = Matrix4::zeros();
        at[(0, 0)] = 1.0;
        for j in 0..3 {
            at[(0, j + 1)] = ca[j];
            for i in 0..3 {
                at[(i + 1, j + 1)] = a[(i, j)];
            }
        }
        let bt = Matrix4x1::new(cb, b[0], b[1], b[2]);
        let mut qt = Matrix4::zeros();
        qt[(0, 0)] = params.q_error;
        let r = Matrix1::new(params.r_jerk);
        let p = solve_dare(&at, &bt, &qt, &r)?;
        let s = params.r_jerk + (bt.transpose() * p * bt)[0];
        let i_t = Vector4::new(1.0, 0.0, 0.0, 0.0);
        let integral = (bt.transpose() * p * i_t)[0] / s;
        let mut f_t = nalgebra::Matrix4x3::zeros();
        for j in 0..3 {
            f_t[(0, j)] = ca[j];
            for i in 0..3 {
                f_t[(i + 1, j)] = a[(i, j)];
            }
        }
        let state = (bt.transpose() * p * f_t) / s;
        let ac = at - bt * (bt.transpose() * p * at) / s;
        let mut x = -(ac.transpose() * p * i_t);
        let mut preview = Vec::with_capacity(params.horizon);
        preview.push(-integral);
        for _ in 1..params.horizon {
            preview.push((bt.transpose() * x)[0] / s);
            x = ac.transpose() * x;
        }
        Ok(Self {
            model,
            dt,
            com_height,
            integral,
            state: RowVector3::new(state[0], state[1], state[2]),
            preview,
            riccati: p,
        })
    }

    /// The horizon N.
    #[must_use]
    pub fn horizon(&self) -> usize {
        self.preview.len()
    }
}

/// The state of one axis of the preview controller.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct PreviewAxis {
    /// COM plan (c, ċ, c̈), m, m/s, m/s².
    pub x: Vector3<f64>,
    /// Σ e(i), m.
    pub error_sum: f64,
}

impl PreviewAxis {
    /// At rest at COM position `c`.
    #[must_use]
    pub fn at_rest(c: f64) -> Self {
        Self {
            x: Vector3::new(c, 0.0, 0.0),
            error_sum: 0.0,
        }
    }

    /// One cycle: adds e = `measured` − `reference` to the integral, computes
    /// u = −Gᵢ Σe − Gₓ x − Σ G_p(j) p_ref(k+j) from `future` = p_ref(k+1 …) (the last value is
    /// repeated if `future` is shorter than N), advances x, and returns u.
    pub fn step(
        &mut self,
        gains: &PreviewGains,
        measured: f64,
        reference: f64,
        future: &[f64],
    ) -> f64 {
        self.error_sum += measured - reference;
        let mut u = -gains.integral * self.error_sum - (gains.state * self.x)[0];
        let last = future.last().copied().unwrap_or(reference);
        for (j, g) in gains.preview.iter().enumerate() {
            u -= g * future.get(j).copied().unwrap_or(last);
        }
        self.x = gains.model.a * self.x + gains.model.b * u;
        u
    }

    /// The model ZMP C x, m.
    #[must_use]
    pub fn zmp(&self, gains: &PreviewGains) -> f64 {
        (gains.model.c * self.x)[0]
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
    use crate::control::riccati::riccati_step;

    fn kajita() -> PreviewGains {
        // Kajita et al. 2003: c_z = 0.814 m, T = 5 ms, Q_e = 1, R = 1e-6, N = 320, g = 9.81.
        PreviewGains::design(
            0.005,
            0.814,
            &PreviewParams {
                q_error: 1.0,
                r_jerk: 1e-6,
                horizon: 320,
            },
        )
        .unwrap()
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-6 * b.abs()
    }

    #[test]
    fn gains_match_the_kajita_oracle() {
        let g = kajita();
        assert!(close(g.integral, 618.701_623_8), "{}", g.integral);
        for (got, want) in g
            .state
            .iter()
            .zip([72_719.438_94, 21_549.597_7, 177.012_656_7])
        {
            assert!(close(*got, want), "{got} vs {want}");
        }
        let gp = [
            -618.701_623_8,
            -777.507_330_5,
            -952.261_292_1,
            -1_082.276_767,
            -1_155.280_352,
            -1_181.389_37,
        ];
        for (j, want) in gp.iter().enumerate() {
            assert!(
                close(g.preview[j], *want),
                "G_p({}) = {}",
                j + 1,
                g.preview[j]
            );
        }
        assert!(close(g.preview[319], -5.028_222_646), "{}", g.preview[319]);
    }

    #[test]
    fn dare_residual_is_zero() {
        let g = kajita();
        let m = g.model;
        let ca = m.c * m.a;
        let mut at = Matrix4::zeros();
        at[(0, 0)] = 1.0;
        for j in 0..3 {
            at[(0, j + 1)] = ca[j];
            for i in 0..3 {
                at[(i + 1, j + 1)] = m.a[(i, j)];
            }
        }
        let bt = Matrix4x1::new((m.c * m.b)[0], m.b[0], m.b[1], m.b[2]);
        let mut qt = Matrix4::zeros();
        qt[(0, 0)] = 1.0;
        let next = riccati_step(&at, &bt, &qt, &Matrix1::new(1e-6), &g.riccati).unwrap();
        assert!((next - g.riccati).norm() < 1e-9 * g.riccati.norm());
    }

    #[test]
    fn zmp_step_is_tracked_as_the_note_describes() {
        // A ZMP step 0 → 0.05 m at t = 1 s, simulated 3 s from rest, reference known beyond the
        // horizon; x(600) has the COM at 0.04997645037 m.
        let g = kajita();
        let reference = |k: usize| if k >= 200 { 0.05 } else { 0.0 };
        let mut axis = PreviewAxis::at_rest(0.0);
        let mut future = vec![0.0; 320];
        let mut worst = (0.0f64, 0usize);
        let mut worst_after = 0.0f64;
        for k in 0..600 {
            let p = axis.zmp(&g);
            let e = (p - reference(k)).abs();
            if e > worst.0 {
                worst = (e, k);
            }
            if k >= 200 {
                worst_after = worst_after.max(e);
            }
            for (j, f) in future.iter_mut().enumerate() {
                *f = reference(k + j + 1);
            }
            axis.step(&g, p, reference(k), &future);
        }
        assert!((axis.x[0] - 0.049_976_450_37).abs() < 1e-9, "{}", axis.x[0]);
        assert!((worst.0 - 0.047_84).abs() < 1e-5, "{worst:?}");
        assert_eq!(worst.1, 2); // t = 0.01 s
        assert!((worst_after - 0.018_95).abs() < 1e-5, "{worst_after}");
    }

    #[test]
    fn invalid_parameters_are_refused() {
        let p = PreviewParams {
            r_jerk: 0.0,
            ..PreviewParams::default()
        };
        assert!(matches!(
            PreviewGains::design(0.012, 0.245, &p),
            Err(PreviewError::Invalid {
                name: "preview.r_jerk",
                ..
            })
        ));
        assert!(PreviewGains::design(f64::NAN, 0.245, &PreviewParams::default()).is_err());
    }
}
