//! Cubic Bézier curves (paper Section 2, eqs. 1–2).
//!
//! A cubic Bézier curve of dimension `D` with control points p₀…p₃ is
//!
//! C(t) = Σᵢ₌₀³ Bᵢ³(s)·pᵢ,  s = (t − α)/(β − α),  t ∈ [α, β]            (eq. 1)
//!
//! with the Bernstein polynomials Bᵢⁿ(s) = C(n, i)·sⁱ·(1 − s)ⁿ⁻ⁱ (the printed exponent n − 1 is a
//! typo, see `paper-notes.md`). Its derivative with respect to t is
//!
//! Ċ(t) = 3/(β − α) · Σᵢ₌₀² (pᵢ₊₁ − pᵢ)·Bᵢ²(s)                               (eq. 2)
//!
//! The curve is used twice: for the foot-front contour (`D = 2`, s ∈ [0, 1]) and for drawing the
//! kick-foot spline as Bézier segments (`D = 3`, t over one knot interval).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Binomial coefficient C(n, i) for the small degrees used here (n ≤ 3).
const fn binomial(n: u32, i: u32) -> f64 {
    match (n, i) {
        (1, 0 | 1) | (2, 0 | 2) | (3, 0 | 3) | (0, 0) => 1.0,
        (2, 1) => 2.0,
        (3, 1 | 2) => 3.0,
        _ => 0.0,
    }
}

/// Bernstein polynomial Bᵢⁿ(s) = C(n, i)·sⁱ·(1 − s)ⁿ⁻ⁱ on the unit interval, for n ≤ 3.
///
/// Returns 0 for i > n.
#[must_use]
pub fn bernstein(n: u32, i: u32, s: f64) -> f64 {
    if i > n {
        return 0.0;
    }
    binomial(n, i) * s.powi(i.cast_signed()) * (1.0 - s).powi((n - i).cast_signed())
}

/// A cubic Bézier curve with four control points in ℝᴰ, parameterised over [α, β].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CubicBezier<const D: usize> {
    /// Control points p₀, p₁, p₂, p₃ (the curve starts at p₀ and ends at p₃).
    pub points: [SVector<f64, D>; 4],
    /// Start of the parameter interval α.
    pub start: f64,
    /// End of the parameter interval β (> α).
    pub end: f64,
}

impl<const D: usize> CubicBezier<D> {
    /// A curve over the unit interval [0, 1].
    #[must_use]
    pub const fn unit(points: [SVector<f64, D>; 4]) -> Self {
        Self {
            points,
            start: 0.0,
            end: 1.0,
        }
    }

    /// Local parameter s = (t − α)/(β − α).
    fn local(&self, t: f64) -> f64 {
        (t - self.start) / (self.end - self.start)
    }

    /// Position C(t) by eq. (1).
    #[must_use]
    pub fn position(&self, t: f64) -> SVector<f64, D> {
        let s = self.local(t);
        let u = 1.0 - s;
        // Bᵢ³(s) written out: u³, 3u²s, 3us², s³.
        let p = &self.points;
        p[0] * (u * u * u)
            + p[1] * (3.0 * u * u * s)
            + p[2] * (3.0 * u * s * s)
            + p[3] * (s * s * s)
    }

    /// First derivative dC/dt by eq. (2).
    #[must_use]
    pub fn derivative(&self, t: f64) -> SVector<f64, D> {
        let s = self.local(t);
        let u = 1.0 - s;
        let scale = 3.0 / (self.end - self.start);
        let p = &self.points;
        // Bᵢ²(s) written out: u², 2us, s².
        ((p[1] - p[0]) * (u * u) + (p[2] - p[1]) * (2.0 * u * s) + (p[3] - p[2]) * (s * s)) * scale
    }

    /// Second derivative d²C/dt² = 6/(β − α)² · Σᵢ₌₀¹ (pᵢ₊₂ − 2pᵢ₊₁ + pᵢ)·Bᵢ¹(s).
    #[must_use]
    pub fn second_derivative(&self, t: f64) -> SVector<f64, D> {
        let s = self.local(t);
        let h = self.end - self.start;
        let scale = 6.0 / (h * h);
        let p = &self.points;
        let d0 = p[2] - p[1] * 2.0 + p[0];
        let d1 = p[3] - p[2] * 2.0 + p[1];
        (d0 * (1.0 - s) + d1 * s) * scale
    }
}

/// A cubic Bézier curve C(t), t ∈ [α, β], in power form of its local parameter
/// s = (t − α)/(β − α): C = a₀ + a₁s + a₂s² + a₃s³ with a₀ = p₀, a₁ = 3(p₁ − p₀),
/// a₂ = 3(p₂ − 2p₁ + p₀), a₃ = p₃ − 3p₂ + 3p₁ − p₀. The same curve as eq. (1), evaluated by
/// Horner's rule in about a quarter of the operations, for inner loops (the foot contour's
/// clearance search); on s ∈ [0, 1] with coordinates of a few cm the two forms agree to ~1e−17 m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerCubic<const D: usize> {
    a: [SVector<f64, D>; 4],
    start: f64,
    inv_h: f64,
}

impl<const D: usize> CubicBezier<D> {
    /// The same curve in power form.
    #[must_use]
    pub fn power_form(&self) -> PowerCubic<D> {
        let p = &self.points;
        PowerCubic {
            a: [
                p[0],
                (p[1] - p[0]) * 3.0,
                (p[2] - p[1] * 2.0 + p[0]) * 3.0,
                p[3] - p[2] * 3.0 + p[1] * 3.0 - p[0],
            ],
            start: self.start,
            inv_h: 1.0 / (self.end - self.start),
        }
    }
}

impl<const D: usize> PowerCubic<D> {
    /// C(t).
    #[must_use]
    pub fn position(&self, t: f64) -> SVector<f64, D> {
        let s = (t - self.start) * self.inv_h;
        let a = &self.a;
        a[0] + (a[1] + (a[2] + a[3] * s) * s) * s
    }

    /// C(t), dC/dt and d²C/dt².
    #[must_use]
    pub fn derivatives(&self, t: f64) -> (SVector<f64, D>, SVector<f64, D>, SVector<f64, D>) {
        let s = (t - self.start) * self.inv_h;
        let a = &self.a;
        let c = a[0] + (a[1] + (a[2] + a[3] * s) * s) * s;
        let d1 = (a[1] + (a[2] * 2.0 + a[3] * (3.0 * s)) * s) * self.inv_h;
        let d2 = (a[2] * 2.0 + a[3] * (6.0 * s)) * (self.inv_h * self.inv_h);
        (c, d1, d2)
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
    use nalgebra::Vector2;

    #[test]
    fn bernstein_partition_of_unity() {
        for k in 0..=20 {
            let s = f64::from(k) / 20.0;
            let sum: f64 = (0..=3).map(|i| bernstein(3, i, s)).sum();
            assert!((sum - 1.0).abs() < 1e-15);
        }
        assert!((bernstein(3, 1, 0.5) - 0.375).abs() < 1e-15);
        assert_eq!(bernstein(2, 3, 0.5), 0.0);
    }

    #[test]
    fn written_out_forms_equal_bernstein_sums() {
        let b = CubicBezier::<2>::unit([
            Vector2::new(0.0, 0.0),
            Vector2::new(1.0, 2.0),
            Vector2::new(3.0, -1.0),
            Vector2::new(4.0, 0.5),
        ]);
        for k in 0..=10 {
            let s = f64::from(k) / 10.0;
            let mut c = Vector2::zeros();
            let mut d = Vector2::zeros();
            for i in 0..4u32 {
                c += b.points[i as usize] * bernstein(3, i, s);
            }
            for i in 0..3u32 {
                d += (b.points[i as usize + 1] - b.points[i as usize]) * (3.0 * bernstein(2, i, s));
            }
            assert!((c - b.position(s)).norm() < 1e-14);
            assert!((d - b.derivative(s)).norm() < 1e-13);
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let b = CubicBezier::<2> {
            points: [
                Vector2::new(0.0, 0.0),
                Vector2::new(1.0, 2.0),
                Vector2::new(3.0, -1.0),
                Vector2::new(4.0, 0.5),
            ],
            start: 0.5,
            end: 2.0,
        };
        let h = 1e-6;
        for k in 1..10 {
            let t = 0.5 + 1.5 * f64::from(k) / 10.0;
            let fd = (b.position(t + h) - b.position(t - h)) / (2.0 * h);
            assert!((fd - b.derivative(t)).norm() < 1e-7);
            let fd2 = (b.derivative(t + h) - b.derivative(t - h)) / (2.0 * h);
            assert!((fd2 - b.second_derivative(t)).norm() < 1e-6);
        }
        assert!((b.position(0.5) - b.points[0]).norm() < 1e-15);
        assert!((b.position(2.0) - b.points[3]).norm() < 1e-15);
    }

    #[test]
    fn the_power_form_is_the_same_curve() {
        // The power form against the Bernstein form of eq. (1)–(2).
        let curves = [
            CubicBezier {
                points: [
                    Vector2::new(0.05, -0.03),
                    Vector2::new(0.09, -0.02),
                    Vector2::new(0.1, 0.02),
                    Vector2::new(0.06, 0.04),
                ],
                start: 0.0,
                end: 1.0,
            },
            CubicBezier {
                points: [
                    Vector2::new(-1.0, 2.0),
                    Vector2::new(3.0, -1.5),
                    Vector2::new(0.5, 0.25),
                    Vector2::new(2.0, 1.0),
                ],
                start: 0.3,
                end: 1.7,
            },
        ];
        for curve in &curves {
            let cubic = curve.power_form();
            for k in 0..=50 {
                let t = curve.start + (curve.end - curve.start) * f64::from(k) / 50.0;
                let (c, d1, d2) = cubic.derivatives(t);
                let scale = 1.0
                    + curve
                        .points
                        .iter()
                        .map(nalgebra::Matrix::norm)
                        .fold(0.0, f64::max);
                let tol = 1e-14 * scale / (curve.end - curve.start).powi(2).min(1.0);
                assert!((c - curve.position(t)).norm() < tol, "{t}");
                assert!((cubic.position(t) - c).norm() == 0.0, "{t}");
                assert!((d1 - curve.derivative(t)).norm() < tol, "{t}");
                assert!((d2 - curve.second_derivative(t)).norm() < tol, "{t}");
            }
        }
    }
}
