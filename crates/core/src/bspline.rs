//! The clamped cubic B-spline through the six kick reference points (paper Section 2, eqs. 4–6).
//!
//! B(u) = Σⱼ₌₀ᴸ Nⱼ³(u)·dⱼ,  L = 7                                                (eq. 4)
//!
//! with the B-spline basis of eq. (5) (Cox–de Boor recursion) over the clamped knot sequence.
//! The paper writes the knots in Farin's convention, u₀ … u₉ with u₀ = u₁ = u₂ = 0,
//! u_{i+2} = u_{i+1} + Δ_{i−1} (i = 1…5, eq. 6, index range corrected in `paper-notes.md`) and
//! u₇ = u₈ = u₉ = T. In code we use the equivalent standard (de Boor) knot vector of 12 knots
//! t₀ … t₁₁ = (0, 0, 0, 0, u₃, u₄, u₅, u₆, T, T, T, T), i.e. tₖ = u_{k−1} plus one extra end knot
//! at each side; the curve and its 8 de Boor points d₀ … d₇ are the same.
//!
//! The clamped end condition fixes d₀ = d₁ = r₀ and d₆ = d₇ = r₅ (zero velocity at both ends);
//! interpolation B(u_{i+2}) = rᵢ for i = 1…4 gives four linear equations for d₂ … d₅. At an
//! interior knot only three cubic basis functions are non-zero, so the system is tridiagonal. The
//! B-spline collocation matrix is totally positive (de Boor 1978), so Gaussian elimination without
//! pivoting — the Thomas algorithm, an LU factorisation — is stable; no inverse is formed.
//!
//! The result is the unique C² cubic interpolant with zero end derivatives through (u_{i+2}, rᵢ)
//! (the same curve as scipy's `make_interp_spline(x, y, k=3, bc_type=([(1, 0)], [(1, 0)]))`).

use crate::bezier::CubicBezier;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Number of reference points (r₀ … r₅).
pub const POINTS: usize = 6;
/// Number of curve segments (knot intervals with positive length).
pub const SEGMENTS: usize = 5;
/// Number of de Boor points d₀ … d₇.
pub const CONTROL_POINTS: usize = 8;
/// Number of knots in the standard clamped knot vector t₀ … t₁₁.
pub const KNOTS: usize = 12;
/// Degree of the spline.
pub const DEGREE: usize = 3;

/// Errors of the spline construction.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SplineError {
    /// The breakpoints are not finite and strictly increasing.
    #[error(
        "spline breakpoints must be finite and strictly increasing: u[{index}] = {} s \
         does not exceed u[{previous_index}] = {} s", crate::display::Num(*.value), crate::display::Num(*.previous)
    )]
    NotIncreasing {
        /// Index of the offending breakpoint.
        index: usize,
        /// Its value, s.
        value: f64,
        /// Index of the breakpoint before it.
        previous_index: usize,
        /// The breakpoint before it, s.
        previous: f64,
    },
    /// A reference point has a NaN or infinite coordinate.
    #[error("spline reference point r{index} = {point:?} must be finite")]
    NonFinitePoint {
        /// Index of the point.
        index: usize,
        /// The point, m.
        point: [f64; 3],
    },
    /// The tridiagonal system has a (numerically) zero pivot — only possible for degenerate knots.
    #[error(
        "spline system is singular at row {row} (pivot {}); knot intervals are too uneven", crate::display::Num(*.pivot)
    )]
    Singular {
        /// Row of the zero pivot.
        row: usize,
        /// The pivot.
        pivot: f64,
    },
}

/// Position, velocity and acceleration of a curve at one instant (m, m/s, m/s²).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Position B(t), m.
    pub position: Vector3<f64>,
    /// Velocity Ḃ(t), m/s.
    pub velocity: Vector3<f64>,
    /// Acceleration B̈(t), m/s².
    pub acceleration: Vector3<f64>,
}

/// One segment of the spline in power form around its start: B(t) = c₀ + c₁τ + c₂τ² + c₃τ³,
/// τ = t − t_start. Derived once from the de Boor form, used for fast evaluation and analysis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolySegment {
    /// Segment start time, s.
    pub start: f64,
    /// Segment end time, s.
    pub end: f64,
    /// Power-basis coefficients c₀ … c₃ (m, m/s, m/s², m/s³).
    pub coefficients: [Vector3<f64>; 4],
}

impl PolySegment {
    /// Position at absolute time `t` (extrapolates outside the segment).
    #[must_use]
    pub fn position(&self, t: f64) -> Vector3<f64> {
        let s = t - self.start;
        let c = &self.coefficients;
        c[0] + (c[1] + (c[2] + c[3] * s) * s) * s
    }

    /// Velocity at absolute time `t`.
    #[must_use]
    pub fn velocity(&self, t: f64) -> Vector3<f64> {
        let s = t - self.start;
        let c = &self.coefficients;
        c[1] + (c[2] * 2.0 + c[3] * (3.0 * s)) * s
    }

    /// Acceleration at absolute time `t`.
    #[must_use]
    pub fn acceleration(&self, t: f64) -> Vector3<f64> {
        let s = t - self.start;
        let c = &self.coefficients;
        c[2] * 2.0 + c[3] * (6.0 * s)
    }

    /// Segment length in time, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.end - self.start
    }
}

/// A clamped cubic B-spline through six points with zero end velocities.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickSpline {
    knots: [f64; KNOTS],
    de_boor: [Vector3<f64>; CONTROL_POINTS],
    segments: [PolySegment; SEGMENTS],
}

impl KickSpline {
    /// Interpolates `points` r₀ … r₅ at the breakpoints u₂ … u₇ = `breakpoints` (s), with zero
    /// velocity at both ends.
    ///
    /// # Errors
    /// [`SplineError::NotIncreasing`], [`SplineError::NonFinitePoint`], or
    /// [`SplineError::Singular`] (not reachable for increasing knots, reported rather than assumed).
    pub fn interpolate(
        breakpoints: &[f64; POINTS],
        points: &[Vector3<f64>; POINTS],
    ) -> Result<Self, SplineError> {
        if !breakpoints[0].is_finite() {
            return Err(SplineError::NotIncreasing {
                index: 0,
                value: breakpoints[0],
                previous_index: 0,
                previous: f64::NEG_INFINITY,
            });
        }
        for i in 1..POINTS {
            // `!(a > b)` also catches NaN.
            if !(breakpoints[i] > breakpoints[i - 1]) || !breakpoints[i].is_finite() {
                return Err(SplineError::NotIncreasing {
                    index: i,
                    value: breakpoints[i],
                    previous_index: i - 1,
                    previous: breakpoints[i - 1],
                });
            }
        }
        for (index, p) in points.iter().enumerate() {
            if !p.iter().all(|c| c.is_finite()) {
                return Err(SplineError::NonFinitePoint {
                    index,
                    point: [p.x, p.y, p.z],
                });
            }
        }
        let u = breakpoints;
        let knots = [
            u[0], u[0], u[0], u[0], u[1], u[2], u[3], u[4], u[5], u[5], u[5], u[5],
        ];

        // Rows k = 4…7: Σ_{i=k−3}^{k−1} N_i(t_k)·d_i = r_{k−3}. Unknowns d₂…d₅ (x = 0…3).
        // sub[r], diag[r], sup[r] are the coefficients of d_{r+1}, d_{r+2}, d_{r+3}.
        let mut sub = [0.0; 4];
        let mut diag = [0.0; 4];
        let mut sup = [0.0; 4];
        let mut rhs = [Vector3::zeros(); 4];
        for row in 0..4 {
            let k = row + 4;
            let n = basis_at_knot(&knots, k);
            sub[row] = n[0];
            diag[row] = n[1];
            sup[row] = n[2];
            rhs[row] = points[row + 1];
        }
        // Known end points d₁ = r₀ (row 0, sub) and d₆ = r₅ (row 3, sup) move to the right side.
        rhs[0] -= points[0] * sub[0];
        rhs[3] -= points[5] * sup[3];

        // Thomas algorithm (LU without pivoting, stable for totally positive matrices).
        let mut c_prime = [0.0; 4];
        let mut d_prime = [Vector3::zeros(); 4];
        let mut pivot = diag[0];
        if pivot.abs() < 1e-300 {
            return Err(SplineError::Singular { row: 0, pivot });
        }
        c_prime[0] = sup[0] / pivot;
        d_prime[0] = rhs[0] / pivot;
        for row in 1..4 {
            pivot = diag[row] - sub[row] * c_prime[row - 1];
            if pivot.abs() < 1e-300 || !pivot.is_finite() {
                return Err(SplineError::Singular { row, pivot });
            }
            c_prime[row] = sup[row] / pivot;
            d_prime[row] = (rhs[row] - d_prime[row - 1] * sub[row]) / pivot;
        }
        let mut x = [Vector3::zeros(); 4];
        x[3] = d_prime[3];
        for row in (0..3).rev() {
            x[row] = d_prime[row] - x[row + 1] * c_prime[row];
        }
        let de_boor = [
            points[0], points[0], x[0], x[1], x[2], x[3], points[5], points[5],
        ];
        let mut spline = Self {
            knots,
            de_boor,
            segments: [PolySegment {
                start: 0.0,
                end: 0.0,
                coefficients: [Vector3::zeros(); 4],
            }; SEGMENTS],
        };
        spline.segments = spline.power_forms();
        Ok(spline)
    }

    /// The power form of all segments from the de Boor points: the velocity at each breakpoint
    /// tₖ is Ḃ(tₖ) = Q_{k−3}·N_{k−2}²(tₖ) + Q_{k−2}·N_{k−1}²(tₖ) with the derivative control
    /// points Qᵢ = 3(P_{i+1} − Pᵢ)/(t_{i+4} − t_{i+1}) and the quadratic basis values at a simple
    /// knot N_{k−2}²(tₖ) = (t_{k+1} − tₖ)/(t_{k+1} − t_{k−1}), N_{k−1}²(tₖ) = 1 − N_{k−2}²(tₖ);
    /// each segment is then the cubic Hermite interpolant of its end positions and velocities.
    fn power_forms(&self) -> [PolySegment; SEGMENTS] {
        let t = &self.knots;
        let p = &self.de_boor;
        let q = |i: usize| (p[i + 1] - p[i]) * (3.0 / (t[i + 4] - t[i + 1]));
        let mut velocity = [Vector3::zeros(); POINTS];
        for k in 4..=7 {
            let w = (t[k + 1] - t[k]) / (t[k + 1] - t[k - 1]);
            velocity[k - 3] = q(k - 3) * w + q(k - 2) * (1.0 - w);
        }
        // The end velocities are zero (d₀ = d₁, d₆ = d₇).
        let position = |k: usize| self.de_boor_in_span(t[k], k.min(7));
        let mut out = [PolySegment {
            start: 0.0,
            end: 0.0,
            coefficients: [Vector3::zeros(); 4],
        }; SEGMENTS];
        let mut start = position(3);
        for (s, seg) in out.iter_mut().enumerate() {
            let (a, b) = (t[s + 3], t[s + 4]);
            let h = b - a;
            let end = if s + 1 == SEGMENTS {
                p[7]
            } else {
                position(s + 4)
            };
            let (v0, v1) = (velocity[s], velocity[s + 1]);
            let chord = (end - start) / h;
            *seg = PolySegment {
                start: a,
                end: b,
                coefficients: [
                    start,
                    v0,
                    (chord * 3.0 - v0 * 2.0 - v1) / h,
                    (v0 + v1 - chord * 2.0) / (h * h),
                ],
            };
            start = end;
        }
        out
    }

    /// The standard clamped knot vector t₀ … t₁₁ (s).
    #[must_use]
    pub const fn knots(&self) -> &[f64; KNOTS] {
        &self.knots
    }

    /// The paper's knot sequence u₀ … u₉ (Farin's convention, eq. 6): tₖ = u_{k−1}.
    #[must_use]
    pub fn paper_knots(&self) -> [f64; 10] {
        let mut u = [0.0; 10];
        u.copy_from_slice(&self.knots[1..11]);
        u
    }

    /// The breakpoints u₂ … u₇ (s) at which the curve passes through r₀ … r₅.
    #[must_use]
    pub fn breakpoints(&self) -> [f64; POINTS] {
        let mut u = [0.0; POINTS];
        u.copy_from_slice(&self.knots[3..9]);
        u
    }

    /// The de Boor (control) points d₀ … d₇ (m).
    #[must_use]
    pub const fn de_boor_points(&self) -> &[Vector3<f64>; CONTROL_POINTS] {
        &self.de_boor
    }

    /// The five segments in power form.
    #[must_use]
    pub const fn segments(&self) -> &[PolySegment; SEGMENTS] {
        &self.segments
    }

    /// Start time u₂ (s).
    #[must_use]
    pub const fn start(&self) -> f64 {
        self.knots[3]
    }

    /// End time u₇ = T (s).
    #[must_use]
    pub const fn end(&self) -> f64 {
        self.knots[8]
    }

    /// Index (0…4) of the segment containing `t`; times outside [u₂, u₇] map to the first or last.
    #[must_use]
    pub fn segment_index(&self, t: f64) -> usize {
        // Segment s covers [t_{s+3}, t_{s+4}); the last one is closed.
        let mut s = 0;
        while s + 1 < SEGMENTS && t >= self.knots[s + 4] {
            s += 1;
        }
        s
    }

    /// Position, velocity and acceleration at `t` (clamped to [0, T]) by de Boor's algorithm.
    #[must_use]
    pub fn evaluate(&self, t: f64) -> CurvePoint {
        let t = t.clamp(self.start(), self.end());
        let span = self.segment_index(t) + DEGREE;
        CurvePoint {
            position: self.de_boor_in_span(t, span),
            velocity: self.derivative_in_span(t, span, 1),
            acceleration: self.derivative_in_span(t, span, 2),
        }
    }

    /// Like [`Self::evaluate`] but in the given `segment` (0…4), without clamping `t` — the
    /// one-sided value at a knot, used to check continuity.
    #[must_use]
    pub fn evaluate_in_segment(&self, segment: usize, t: f64) -> CurvePoint {
        let span = segment.min(SEGMENTS - 1) + DEGREE;
        CurvePoint {
            position: self.de_boor_in_span(t, span),
            velocity: self.derivative_in_span(t, span, 1),
            acceleration: self.derivative_in_span(t, span, 2),
        }
    }

    /// Fast evaluation from the cached power form (same values as [`Self::evaluate`] to rounding).
    #[must_use]
    pub fn evaluate_fast(&self, t: f64) -> CurvePoint {
        let t = t.clamp(self.start(), self.end());
        let seg = &self.segments[self.segment_index(t)];
        CurvePoint {
            position: seg.position(t),
            velocity: seg.velocity(t),
            acceleration: seg.acceleration(t),
        }
    }

    /// de Boor's algorithm for the position in knot span `[t_span, t_{span+1})`.
    fn de_boor_in_span(&self, t: f64, span: usize) -> Vector3<f64> {
        let mut d = [Vector3::zeros(); DEGREE + 1];
        for (j, dj) in d.iter_mut().enumerate() {
            *dj = self.de_boor[j + span - DEGREE];
        }
        self.de_boor_triangle(t, span, DEGREE, &mut d)
    }

    /// The triangle of de Boor's algorithm for a spline of `degree` whose local control points are
    /// `d[0..=degree]`, on the knots shifted so that `span` indexes them as for degree 3:
    /// dⱼ ← (1 − α) dⱼ₋₁ + α dⱼ, α = (t − t_{j+span−p}) / (t_{j+1+span−r} − t_{j+span−p}).
    fn de_boor_triangle(
        &self,
        t: f64,
        span: usize,
        degree: usize,
        d: &mut [Vector3<f64>; DEGREE + 1],
    ) -> Vector3<f64> {
        for r in 1..=degree {
            for j in (r..=degree).rev() {
                let left = self.knots[j + span - degree];
                let right = self.knots[j + 1 + span - r];
                let alpha = (t - left) / (right - left);
                d[j] = d[j - 1] * (1.0 - alpha) + d[j] * alpha;
            }
        }
        d[degree]
    }

    /// The `order`-th derivative (1…3) in knot span `span`: de Boor's algorithm on the derivative
    /// spline, whose control points are Qᵢ = p·(P_{i+1} − Pᵢ)/(t_{i+p+1} − t_{i+1}) (degree p − 1).
    fn derivative_in_span(&self, t: f64, span: usize, order: usize) -> Vector3<f64> {
        // Local control points P_{span−3} … P_span, differenced `order` times.
        let mut q = [Vector3::zeros(); DEGREE + 1];
        for (j, qj) in q.iter_mut().enumerate() {
            *qj = self.de_boor[j + span - DEGREE];
        }
        // After m differences, q[j] (j ≥ m) holds the control point of index (span − 3 + j) of the
        // degree-(3 − m) derivative spline on the knots t₀…t_{11−m} shifted by m.
        for m in 1..=order {
            let p = (DEGREE + 1 - m) as f64; // degree before this differencing
            for j in (m..=DEGREE).rev() {
                let i = j + span - DEGREE; // global index of the newer control point
                let denom = self.knots[i + DEGREE + 1 - m] - self.knots[i];
                q[j] = if denom > 0.0 {
                    (q[j] - q[j - 1]) * (p / denom)
                } else {
                    Vector3::zeros()
                };
            }
        }
        let degree = DEGREE - order;
        if degree == 0 {
            return q[DEGREE];
        }
        // de Boor on the reduced-degree spline with control points q[order..=3].
        let mut d = [Vector3::zeros(); DEGREE + 1];
        d[..=degree].copy_from_slice(&q[order..=DEGREE]);
        self.de_boor_triangle(t, span, degree, &mut d)
    }

    /// The spline as five cubic Bézier segments (for drawing): on [a, b] with h = b − a,
    /// P₀ = B(a), P₁ = B(a) + h/3·Ḃ(a), P₂ = B(b) − h/3·Ḃ(b), P₃ = B(b) — exact for cubics.
    #[must_use]
    pub fn bezier_segments(&self) -> [CubicBezier<3>; SEGMENTS] {
        let mut out = [CubicBezier::unit([Vector3::zeros(); 4]); SEGMENTS];
        for (o, seg) in out.iter_mut().zip(&self.segments) {
            *o = segment_bezier(seg);
        }
        out
    }

    /// The spline mirrored in the x–z plane (y → −y): de Boor points and segments negated in y.
    #[must_use]
    pub fn mirrored_y(&self) -> Self {
        let mut out = *self;
        for d in &mut out.de_boor {
            d.y = -d.y;
        }
        for seg in &mut out.segments {
            for c in &mut seg.coefficients {
                c.y = -c.y;
            }
        }
        out
    }

    /// All B-spline basis values Nⱼ³(t), j = 0…7, by the Cox–de Boor recursion (eq. 5), with the
    /// last interval closed so that the basis sums to one on [0, T].
    #[must_use]
    pub fn basis(&self, t: f64) -> [f64; CONTROL_POINTS] {
        basis_functions(&self.knots, t)
    }
}

/// The Bézier control points of one power-form segment.
#[must_use]
pub fn segment_bezier(seg: &PolySegment) -> CubicBezier<3> {
    let (a, b) = (seg.start, seg.end);
    let h = b - a;
    let p0 = seg.position(a);
    let p3 = seg.position(b);
    let p1 = p0 + seg.velocity(a) * (h / 3.0);
    let p2 = p3 - seg.velocity(b) * (h / 3.0);
    CubicBezier {
        points: [p0, p1, p2, p3],
        start: a,
        end: b,
    }
}

/// The three non-zero cubic basis values at a simple interior knot tₖ, in closed form (from the
/// recursion eq. 5: N_{k−1}¹(tₖ) = 1, then one step per degree):
/// N_{k−3}(tₖ) = (t_{k+1} − tₖ)² / ((t_{k+1} − t_{k−2})(t_{k+1} − t_{k−1})),
/// N_{k−1}(tₖ) = (tₖ − t_{k−1})² / ((t_{k+2} − t_{k−1})(t_{k+1} − t_{k−1})),
/// N_{k−2}(tₖ) = 1 − N_{k−3}(tₖ) − N_{k−1}(tₖ).
fn basis_at_knot(knots: &[f64; KNOTS], k: usize) -> [f64; 3] {
    let t = knots;
    let a = (t[k + 1] - t[k]).powi(2) / ((t[k + 1] - t[k - 2]) * (t[k + 1] - t[k - 1]));
    let c = (t[k] - t[k - 1]).powi(2) / ((t[k + 2] - t[k - 1]) * (t[k + 1] - t[k - 1]));
    [a, 1.0 - a - c, c]
}

/// Cox–de Boor recursion (eq. 5) for all cubic basis functions over the 12-knot vector.
/// Nᵢ⁰(t) = 1 on [tᵢ, tᵢ₊₁) (the last non-empty interval closed at its right end);
/// Nᵢᵖ(t) = (t − tᵢ)/(t_{i+p} − tᵢ)·Nᵢᵖ⁻¹(t) + (t_{i+p+1} − t)/(t_{i+p+1} − t_{i+1})·N_{i+1}ᵖ⁻¹(t),
/// with 0/0 := 0.
fn basis_functions(knots: &[f64; KNOTS], t: f64) -> [f64; CONTROL_POINTS] {
    let mut n = [0.0; KNOTS - 1];
    let last = knots[KNOTS - 1];
    for i in 0..KNOTS - 1 {
        let (a, b) = (knots[i], knots[i + 1]);
        let inside = (a <= t && t < b) || (t >= last && b >= last && a < b);
        n[i] = if inside { 1.0 } else { 0.0 };
    }
    for p in 1..=DEGREE {
        for i in 0..KNOTS - 1 - p {
            let d1 = knots[i + p] - knots[i];
            let d2 = knots[i + p + 1] - knots[i + 1];
            let left = if d1 > 0.0 {
                (t - knots[i]) / d1 * n[i]
            } else {
                0.0
            };
            let right = if d2 > 0.0 {
                (knots[i + p + 1] - t) / d2 * n[i + 1]
            } else {
                0.0
            };
            n[i] = left + right;
        }
    }
    let mut out = [0.0; CONTROL_POINTS];
    out.copy_from_slice(&n[..CONTROL_POINTS]);
    out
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

    fn sample_spline() -> KickSpline {
        let u = [0.0, 0.21, 0.39, 0.52, 0.71, 0.9];
        let r = [
            Vector3::new(0.0, -0.1, 0.0),
            Vector3::new(-0.09, -0.06, 0.04),
            Vector3::new(-0.01, -0.053, 0.04),
            Vector3::new(0.14, -0.053, 0.04),
            Vector3::new(0.16, -0.05, 0.04),
            Vector3::new(0.0, -0.1, 0.0125),
        ];
        KickSpline::interpolate(&u, &r).unwrap()
    }

    #[test]
    fn closed_form_knot_basis_equals_the_recursion() {
        let s = sample_spline();
        let knots = s.knots();
        for k in 4..=7 {
            let all = basis_functions(knots, knots[k]);
            let closed = basis_at_knot(knots, k);
            for (i, v) in closed.iter().enumerate() {
                assert!((v - all[k - 3 + i]).abs() < 1e-15, "k {k} i {i}");
            }
        }
    }

    #[test]
    fn passes_through_points_with_zero_end_velocity() {
        let u = [0.0, 0.21, 0.39, 0.52, 0.71, 0.9];
        let s = sample_spline();
        let r = [
            Vector3::new(0.0, -0.1, 0.0),
            Vector3::new(-0.09, -0.06, 0.04),
            Vector3::new(-0.01, -0.053, 0.04),
            Vector3::new(0.14, -0.053, 0.04),
            Vector3::new(0.16, -0.05, 0.04),
            Vector3::new(0.0, -0.1, 0.0125),
        ];
        for i in 0..POINTS {
            assert!((s.evaluate(u[i]).position - r[i]).norm() < 1e-12, "r{i}");
        }
        assert!(s.evaluate(0.0).velocity.norm() < 1e-12);
        assert!(s.evaluate(0.9).velocity.norm() < 1e-12);
    }

    #[test]
    fn basis_evaluation_equals_de_boor_and_power_form() {
        let s = sample_spline();
        for k in 0..=90 {
            let t = 0.9 * f64::from(k) / 90.0;
            let n = s.basis(t);
            let sum: f64 = n.iter().sum();
            assert!((sum - 1.0).abs() < 1e-12);
            let mut p = Vector3::zeros();
            for (nj, dj) in n.iter().zip(s.de_boor_points()) {
                p += dj * *nj;
            }
            let a = s.evaluate(t);
            let b = s.evaluate_fast(t);
            assert!((p - a.position).norm() < 1e-12);
            assert!((a.position - b.position).norm() < 1e-12);
            assert!((a.velocity - b.velocity).norm() < 1e-10);
            assert!((a.acceleration - b.acceleration).norm() < 1e-8);
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let s = sample_spline();
        let h = 1e-6;
        for k in 1..90 {
            let t = 0.9 * f64::from(k) / 90.0 + 0.003;
            let seg = s.segment_index(t);
            if s.segment_index(t - h) != seg || s.segment_index(t + h) != seg {
                continue;
            }
            let fd_v = (s.evaluate(t + h).position - s.evaluate(t - h).position) / (2.0 * h);
            let fd_a = (s.evaluate(t + h).velocity - s.evaluate(t - h).velocity) / (2.0 * h);
            assert!((fd_v - s.evaluate(t).velocity).norm() < 1e-7);
            assert!((fd_a - s.evaluate(t).acceleration).norm() < 1e-5);
        }
    }

    #[test]
    fn c2_at_interior_knots() {
        let s = sample_spline();
        let u = s.breakpoints();
        for k in 1..SEGMENTS {
            let left = s.evaluate_in_segment(k - 1, u[k]);
            let right = s.evaluate_in_segment(k, u[k]);
            assert!((left.position - right.position).norm() < 1e-12);
            assert!((left.velocity - right.velocity).norm() < 1e-10);
            assert!(
                (left.acceleration - right.acceleration).norm() < 1e-8,
                "knot {k}: {} vs {}",
                left.acceleration,
                right.acceleration
            );
        }
    }

    #[test]
    fn bezier_segments_reproduce_the_curve() {
        let s = sample_spline();
        for (seg, bez) in s.segments().iter().zip(s.bezier_segments()) {
            for k in 0..=10 {
                let t = seg.start + seg.duration() * f64::from(k) / 10.0;
                assert!((bez.position(t) - s.evaluate(t).position).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn invalid_input_is_refused() {
        let r = [Vector3::zeros(); POINTS];
        let u = [0.0, 0.1, 0.1, 0.3, 0.4, 0.5];
        assert!(matches!(
            KickSpline::interpolate(&u, &r),
            Err(SplineError::NotIncreasing { index: 2, .. })
        ));
        let u = [0.0, 0.1, f64::NAN, 0.3, 0.4, 0.5];
        assert!(KickSpline::interpolate(&u, &r).is_err());
        let mut r2 = r;
        r2[3].y = f64::INFINITY;
        let u = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5];
        assert!(matches!(
            KickSpline::interpolate(&u, &r2),
            Err(SplineError::NonFinitePoint { index: 3, .. })
        ));
    }
}
