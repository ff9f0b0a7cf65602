//! What the ground carries: the normal force at every sole contact point, each foot's force and
//! centre of pressure, the total centre of pressure and the eight FSR readings.
//!
//! Every sole point touches the ground plane, so the centre of pressure of a set of points is
//! p = Σ fᵢ pᵢ / Σ fᵢ with fᵢ the normal forces (the horizontal friction forces act in the ground
//! plane and have no moment about it). The force of a substep is the contact impulse of that
//! substep over its length.
//!
//! **FSRs.** The NAO's sole plate rests on four force-sensitive resistors per foot
//! ([`FSR_LEFT`], [`FSR_RIGHT`]). Each foot's normal force F and centre of pressure c (sole
//! frame) are split among its four FSRs: f minimises ‖f‖² subject to Σ fᵢ = F, Σ fᵢ sᵢ = F c
//! (sᵢ the FSR positions) and f ≥ 0. The equalities leave a line f = f₀ + t n (f₀ the
//! minimum-norm solution, n spanning the null space of the 3 × 4 system), and ‖f‖² is smallest at
//! t = 0, so t is clamped to the interval where f ≥ 0. That interval exists exactly when c lies in
//! the FSR quadrilateral, and then F and c are reproduced exactly; outside it, negative readings
//! are zeroed and the rest rescaled to sum to F (an FSR cannot pull), so the CoP seen by the FSRs
//! saturates at their quadrilateral, as on the real robot.

pub use kick_core::robot::fsr::{FSR_LEFT, FSR_RIGHT};
use nalgebra::{Matrix3, Vector2, Vector3, Vector4};

/// The four FSR readings of a foot carrying normal force `force` (N) with centre of pressure
/// `cop` (sole frame, m), for FSRs at `fsr` (module documentation).
#[must_use]
pub fn fsr_readings(fsr: &[[f64; 2]; 4], force: f64, cop: &Vector2<f64>) -> [f64; 4] {
    if !(force > 0.0) {
        return [0.0; 4];
    }
    // A f = b with A = [1 1 1 1; x₁ … x₄; y₁ … y₄], b = F (1, c_x, c_y); f = Aᵀ (A Aᵀ)⁻¹ b.
    let mut aat = Matrix3::zeros();
    for s in fsr {
        let a = Vector3::new(1.0, s[0], s[1]);
        aat += a * a.transpose();
    }
    let b = Vector3::new(1.0, cop.x, cop.y) * force;
    let Some(lambda) = aat.try_inverse().map(|inv| inv * b) else {
        return [force / 4.0; 4];
    };
    let mut f = Vector4::zeros();
    for (k, s) in fsr.iter().enumerate() {
        f[k] = lambda.x + lambda.y * s[0] + lambda.z * s[1];
    }
    // The null space: nᵢ = (−1)ⁱ det(A without column i).
    let column = |k: usize| Vector3::new(1.0, fsr[k][0], fsr[k][1]);
    let minor = |skip: usize| {
        let mut cols = [Vector3::zeros(); 3];
        for (c, k) in cols.iter_mut().zip((0..4).filter(|k| *k != skip)) {
            *c = column(k);
        }
        Matrix3::from_columns(&cols).determinant()
    };
    let n = Vector4::new(minor(0), -minor(1), minor(2), -minor(3));
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for k in 0..4 {
        if n[k] > 0.0 {
            lo = lo.max(-f[k] / n[k]);
        } else if n[k] < 0.0 {
            hi = hi.min(-f[k] / n[k]);
        } else if f[k] < 0.0 {
            lo = f64::INFINITY;
        }
    }
    if lo <= hi {
        let g = f + n * 0.0f64.clamp(lo, hi);
        return [g[0].max(0.0), g[1].max(0.0), g[2].max(0.0), g[3].max(0.0)];
    }
    let clamped = f.map(|v| v.max(0.0));
    let sum = clamped.sum();
    if sum > 0.0 {
        let scaled = clamped * (force / sum);
        [scaled[0], scaled[1], scaled[2], scaled[3]]
    } else {
        [force / 4.0; 4]
    }
}

/// The ground's load in one substep (world frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct GroundReading {
    /// Normal force on each foot (left, right), N.
    pub force: [f64; 2],
    /// Σ fᵢ pᵢ of each foot (left, right), N·m.
    pub moment: [Vector2<f64>; 2],
    /// Contact points carrying force on each foot.
    pub points: [usize; 2],
}

impl GroundReading {
    /// Total normal force, N.
    pub(crate) fn total(&self) -> f64 {
        self.force[0] + self.force[1]
    }

    /// The centre of pressure of foot `i` (0 left, 1 right), if it carries any force.
    pub(crate) fn foot_cop(&self, i: usize) -> Option<Vector2<f64>> {
        (self.force[i] > 0.0).then(|| self.moment[i] / self.force[i])
    }

    /// The centre of pressure of both feet, if the ground carries at least `min_force`.
    pub(crate) fn cop(&self, min_force: f64) -> Option<Vector2<f64>> {
        let total = self.total();
        (total >= min_force && total > 0.0).then(|| (self.moment[0] + self.moment[1]) / total)
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn fsrs_reproduce_force_and_cop_inside_their_quadrilateral() {
        for fsr in [&FSR_LEFT, &FSR_RIGHT] {
            for cop in [
                Vector2::new(0.02, 0.0),
                Vector2::new(0.05, 0.01),
                Vector2::new(-0.01, -0.005),
                Vector2::new(0.065, 0.02),
                Vector2::new(-0.025, -0.015),
            ] {
                let f = fsr_readings(fsr, 26.0, &cop);
                let sum: f64 = f.iter().sum();
                assert!((sum - 26.0).abs() < 1e-12);
                let c = fsr.iter().zip(f).fold(Vector2::zeros(), |a, (s, v)| {
                    a + Vector2::new(s[0], s[1]) * v
                }) / sum;
                assert!((c - cop).norm() < 1e-12, "{c} vs {cop}");
                assert!(f.iter().all(|v| *v >= 0.0));
            }
        }
    }

    #[test]
    fn fsrs_cannot_pull() {
        // A CoP at the toe, beyond the front FSRs: only the front ones read, summing to F.
        let f = fsr_readings(&FSR_LEFT, 10.0, &Vector2::new(0.095, 0.0));
        assert!(f.iter().all(|v| *v >= 0.0));
        assert!((f.iter().sum::<f64>() - 10.0).abs() < 1e-12);
        assert!(f[2] == 0.0 || f[3] == 0.0);
        assert_eq!(fsr_readings(&FSR_LEFT, 0.0, &Vector2::zeros()), [0.0; 4]);
    }

    #[test]
    fn reading_cops() {
        let r = GroundReading {
            force: [10.0, 30.0],
            moment: [Vector2::new(0.1, 0.5), Vector2::new(0.9, -3.0)],
            points: [3, 4],
        };
        assert!((r.foot_cop(0).unwrap() - Vector2::new(0.01, 0.05)).norm() < 1e-15);
        assert!((r.cop(1.0).unwrap() - Vector2::new(0.025, -0.0625)).norm() < 1e-15);
        assert!(r.cop(50.0).is_none());
    }
}
