//! The foot-front contour and the ball contact point (paper Section 2, Fig. 1a, eq. 3).
//!
//! The front of the kick foot, seen from above, is approximated by a cubic Bézier curve
//! C_foot(s), s ∈ [0, 1], in the kick foot's sole frame (origin on the sole below the ankle,
//! x forward, y left; metres). Because the foot is not rotated during the kick, the kick is
//! approximately a collision of two round bodies, and the ball is hit at the contour point whose
//! tangent is orthogonal to the kick direction d:
//!
//! C_foot(s_bc)  with  Ċ_foot(s_bc)·d = 0.                                     (eq. 3)
//!
//! With a = p₁ − p₀, b = p₂ − p₁, c = p₃ − p₂ (eq. 2) the condition is the quadratic
//!
//! (a·d − 2 b·d + c·d)·s² + 2 (b·d − a·d)·s + a·d = 0,
//!
//! solved here in closed form (numerically stable root formula). Of its roots in [0, 1] the one
//! where the contour is foremost in direction d (largest C_foot·d) is the contact point.

use crate::bezier::CubicBezier;
use crate::foot::Foot;
use nalgebra::{Unit, Vector2};
use serde::{Deserialize, Serialize};

/// Errors of the contour and of the contact-point computation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContourError {
    /// A control point has a NaN or infinite coordinate, or lies farther than 0.5 m from the
    /// sole origin (a foot is about 0.16 m long).
    #[error("foot contour control point p{index} = ({}, {}) m: expected finite coordinates within ±0.5 m of the sole origin", crate::display::Num(*.x), crate::display::Num(*.y))]
    NonFinite {
        /// Index of the control point (0..=3).
        index: usize,
        /// Its x coordinate, m.
        x: f64,
        /// Its y coordinate, m.
        y: f64,
    },
    /// The control points span no curve (all within 1 mm of each other).
    #[error(
        "foot contour is degenerate: its control points span only {} m (need at least 0.001 m)", crate::display::Num(*.extent)
    )]
    Degenerate {
        /// Largest distance between control points, m.
        extent: f64,
    },
    /// The contour has no point whose tangent is orthogonal to the kick direction and that faces it.
    #[error(
        "kick direction {direction_deg:.1}° is outside the range the foot contour can kick in \
         ({min_deg:.1}° to {max_deg:.1}°, measured from +x towards +y in the support-foot frame)"
    )]
    DirectionOutsideContour {
        /// The requested kick direction, degrees.
        direction_deg: f64,
        /// Smallest supported direction, degrees.
        min_deg: f64,
        /// Largest supported direction, degrees.
        max_deg: f64,
    },
}

/// The ball contact point on the foot contour.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// Curve parameter s_bc ∈ [0, 1] of the contact point.
    pub parameter: f64,
    /// C_foot(s_bc): the contact point in the kick foot's sole frame, m.
    pub point: Vector2<f64>,
    /// Ċ_foot(s_bc): the (unnormalised) contour tangent at the contact, m per unit s.
    pub tangent: Vector2<f64>,
}

/// The front contour of a foot as a cubic Bézier curve in that foot's sole frame (m).
///
/// The curve runs around the toe from the inner side (s = 0) to the outer side (s = 1) for the
/// right foot; [`FootContour::for_foot`] mirrors it (y → −y) for the left foot.
///
/// Serialised as `{"points": [[x, y], …]}` (four control points, m); deserialisation validates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ContourData", into = "ContourData")]
pub struct FootContour {
    /// The Bézier curve, s ∈ [0, 1], of the **right** foot.
    curve: CubicBezier<2>,
}

/// The serialised form of a [`FootContour`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ContourData {
    /// Control points of the right-foot contour, m.
    points: [[f64; 2]; 4],
}

impl TryFrom<ContourData> for FootContour {
    type Error = ContourError;

    fn try_from(data: ContourData) -> Result<Self, Self::Error> {
        Self::new(data.points.map(|[x, y]| Vector2::new(x, y)))
    }
}

impl From<FootContour> for ContourData {
    fn from(c: FootContour) -> Self {
        Self {
            points: c.curve.points.map(|p| [p.x, p.y]),
        }
    }
}

impl Default for FootContour {
    fn default() -> Self {
        Self::nao()
    }
}

impl FootContour {
    /// The NAO's right-foot front contour: the cubic Bézier fitted (vertical end tangents,
    /// largest fit error 1.86 mm) to 11 measured points of the foot front in the authors'
    /// original engine (`original-engine.md`, "Foot front contour"):
    /// p₀ = (64.716, 38.435), p₁ = (130.656, 38.435), p₂ = (110.472, −48.199),
    /// p₃ = (53.394, −48.199) mm. Its tip is near (104.2, 1.9) mm.
    #[must_use]
    pub fn nao() -> Self {
        Self {
            curve: CubicBezier::unit([
                Vector2::new(0.064_716, 0.038_435),
                Vector2::new(0.130_656, 0.038_435),
                Vector2::new(0.110_472, -0.048_199),
                Vector2::new(0.053_394, -0.048_199),
            ]),
        }
    }

    /// A contour from four control points of the **right** foot (sole frame, m).
    ///
    /// # Errors
    /// [`ContourError::NonFinite`] for a NaN/infinite coordinate or one beyond ±0.5 m,
    /// [`ContourError::Degenerate`] if the
    /// points lie within 1 mm of each other.
    pub fn new(points: [Vector2<f64>; 4]) -> Result<Self, ContourError> {
        for (index, p) in points.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite() && p.x.abs() <= 0.5 && p.y.abs() <= 0.5) {
                return Err(ContourError::NonFinite {
                    index,
                    x: p.x,
                    y: p.y,
                });
            }
        }
        let mut extent: f64 = 0.0;
        for a in &points {
            for b in &points {
                extent = extent.max((a - b).norm());
            }
        }
        if extent < 1e-3 {
            return Err(ContourError::Degenerate { extent });
        }
        Ok(Self {
            curve: CubicBezier::unit(points),
        })
    }

    /// The control points of the right-foot contour (m).
    #[must_use]
    pub const fn control_points(&self) -> &[Vector2<f64>; 4] {
        &self.curve.points
    }

    /// The contour of `foot` (the right-foot curve, mirrored y → −y for the left foot).
    #[must_use]
    pub fn for_foot(&self, foot: Foot) -> CubicBezier<2> {
        match foot {
            Foot::Right => self.curve,
            Foot::Left => {
                let mut c = self.curve;
                for p in &mut c.points {
                    p.y = -p.y;
                }
                c
            }
        }
    }

    /// The ball contact point of the **right** foot for the unit kick direction `d` (eq. 3).
    ///
    /// Closed form: the roots of the quadratic in the module documentation. Of the roots in [0, 1]
    /// the one with the largest C·d is taken; it must be at least as far forward in direction d as
    /// both ends of the contour, otherwise the contour does not face d.
    ///
    /// # Errors
    /// [`ContourError::DirectionOutsideContour`] if no point of the contour faces `d`.
    pub fn contact(&self, d: &Unit<Vector2<f64>>) -> Result<Contact, ContourError> {
        contact_on(&self.curve, d).ok_or_else(|| self.direction_error(d))
    }

    fn direction_error(&self, d: &Unit<Vector2<f64>>) -> ContourError {
        let (min_deg, max_deg) = self.direction_range_deg();
        ContourError::DirectionOutsideContour {
            direction_deg: crate::math::atan2(d.y, d.x).to_degrees(),
            min_deg,
            max_deg,
        }
    }

    /// The contour's radius of curvature at parameter `s`, m: ρ = |Ċ|³ / |Ċ × C̈| (`None` where
    /// the contour is straight).
    #[must_use]
    pub fn curvature_radius(&self, s: f64) -> Option<f64> {
        let d1 = self.curve.derivative(s);
        let d2 = self.curve.second_derivative(s);
        let cross = (d1.x * d2.y - d1.y * d2.x).abs();
        let speed = d1.norm();
        (cross > 1e-12 * speed * speed * speed).then(|| speed * speed * speed / cross)
    }

    /// The range of kick directions (degrees, from +x towards +y) the right-foot contour faces:
    /// the directions of its outward normals at s = 1 and s = 0. For the NAO contour: −90°..90°.
    #[must_use]
    pub fn direction_range_deg(&self) -> (f64, f64) {
        let c = &self.curve;
        let normal_angle = |s: f64, inward: Vector2<f64>| {
            let t = c.derivative(s);
            let mut n = Vector2::new(-t.y, t.x);
            if n.dot(&inward) > 0.0 {
                n = -n;
            }
            crate::math::atan2(n.y, n.x).to_degrees()
        };
        let mid = c.position(0.5);
        let a = normal_angle(0.0, mid - c.points[0]);
        let b = normal_angle(1.0, mid - c.points[3]);
        (a.min(b), a.max(b))
    }
}

/// Solves eq. (3) on `curve` for the unit direction `d`; `None` if no contour point faces `d`.
fn contact_on(curve: &CubicBezier<2>, d: &Unit<Vector2<f64>>) -> Option<Contact> {
    let p = &curve.points;
    let alpha = (p[1] - p[0]).dot(d);
    let beta = (p[2] - p[1]).dot(d);
    let gamma = (p[3] - p[2]).dot(d);
    // f(s) = A s² + B s + C, proportional to Ċ(s)·d.
    let qa = alpha - 2.0 * beta + gamma;
    let qb = 2.0 * (beta - alpha);
    let qc = alpha;
    let scale = alpha.abs().max(beta.abs()).max(gamma.abs());
    if scale == 0.0 {
        return None;
    }
    let mut roots = [f64::NAN; 2];
    if qa.abs() <= 1e-12 * scale {
        if qb.abs() > 1e-12 * scale {
            roots[0] = -qc / qb;
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= -1e-14 * scale * scale {
            let sq = disc.max(0.0).sqrt();
            let q = -0.5 * (qb + qb.signum() * sq);
            if q == 0.0 {
                // B = 0 and disc = 0 ⇒ C = 0: the double root s = 0.
                roots[0] = 0.0;
            } else {
                roots[0] = q / qa;
                roots[1] = qc / q;
            }
        }
    }
    let tol = 1e-9;
    let mut best: Option<(f64, f64)> = None;
    for s in roots {
        if s.is_finite() && (-tol..=1.0 + tol).contains(&s) {
            let s = s.clamp(0.0, 1.0);
            let forward = curve.position(s).dot(d);
            if best.is_none_or(|(_, f)| forward > f) {
                best = Some((s, forward));
            }
        }
    }
    let (s, forward) = best?;
    let ends = curve.position(0.0).dot(d).max(curve.position(1.0).dot(d));
    if forward + 1e-9 < ends {
        return None;
    }
    Some(Contact {
        parameter: s,
        point: curve.position(s),
        tangent: curve.derivative(s),
    })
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
    fn the_radius_of_curvature_of_a_bezier_quarter_circle_is_its_radius() {
        // The Bézier quarter circle of radius 0.05 m (k = 0.5523): ρ within 2.5 % of 0.05 (the
        // approximation's curvature is 2.2 % off at its ends).
        let k = 0.552_284_75 * 0.05;
        let c = FootContour::new([
            Vector2::new(0.05, 0.0),
            Vector2::new(0.05, k),
            Vector2::new(k, 0.05),
            Vector2::new(0.0, 0.05),
        ])
        .unwrap();
        for s in [0.0, 0.3, 0.5, 0.8, 1.0] {
            let rho = c.curvature_radius(s).unwrap();
            assert!((rho - 0.05).abs() < 0.05 * 0.025, "s = {s}: {rho}");
        }
        // At the ends the closed form of a cubic Bézier's curvature, κ(0) = (2/3)·|(P₁ − P₀) ×
        // (P₂ − P₁)| / |P₁ − P₀|³ (independent of the derivative formulas), and by symmetry κ(1).
        let p = c.control_points();
        let (a, b) = (p[1] - p[0], p[2] - p[1]);
        let kappa0 = 2.0 / 3.0 * (a.x * b.y - a.y * b.x).abs() / a.norm().powi(3);
        assert!((c.curvature_radius(0.0).unwrap() * kappa0 - 1.0).abs() < 1e-12);
        assert!((c.curvature_radius(1.0).unwrap() * kappa0 - 1.0).abs() < 1e-12);
        // A straight contour has no radius.
        let line = FootContour::new([
            Vector2::new(0.0, 0.0),
            Vector2::new(0.01, 0.01),
            Vector2::new(0.02, 0.02),
            Vector2::new(0.03, 0.03),
        ])
        .unwrap();
        assert_eq!(line.curvature_radius(0.5), None);
    }

    fn dir(deg: f64) -> Unit<Vector2<f64>> {
        let a = deg.to_radians();
        Unit::new_normalize(Vector2::new(a.cos(), a.sin()))
    }

    #[test]
    fn straight_kick_contact_matches_original_engine() {
        // original-engine.md: straight ahead about (105.9, 3.2) mm.
        let c = FootContour::nao().contact(&dir(0.0)).unwrap();
        assert!((c.point.x - 0.1059).abs() < 2e-4, "{:?}", c.point);
        assert!((c.point.y - 0.0032).abs() < 2e-4, "{:?}", c.point);
        assert!(c.tangent.dot(&dir(0.0)).abs() < 1e-12);
    }

    #[test]
    fn tangent_orthogonal_to_direction_over_range() {
        let contour = FootContour::nao();
        for k in -90..=90 {
            let d = dir(f64::from(k));
            let c = contour.contact(&d).unwrap();
            let t = c.tangent.normalize();
            assert!(t.dot(&d).abs() < 1e-9, "{k}°: {}", t.dot(&d));
            // the contact is the foremost contour point in direction d
            for j in 0..=200 {
                let s = f64::from(j) / 200.0;
                assert!(contour.curve.position(s).dot(&d) <= c.point.dot(&d) + 1e-12);
            }
        }
    }

    #[test]
    fn backward_directions_are_refused() {
        let contour = FootContour::nao();
        let (lo, hi) = contour.direction_range_deg();
        assert!(
            (lo + 90.0).abs() < 1e-6 && (hi - 90.0).abs() < 1e-6,
            "{lo} {hi}"
        );
        let err = contour.contact(&dir(120.0)).unwrap_err();
        assert!(matches!(err, ContourError::DirectionOutsideContour { .. }));
        assert!(err.to_string().contains("-90.0° to 90.0°"), "{err}");
    }

    #[test]
    fn left_foot_is_mirrored() {
        let contour = FootContour::nao();
        let left = contour.for_foot(Foot::Left);
        for k in 0..=10 {
            let s = f64::from(k) / 10.0;
            let r = contour.curve.position(s);
            let l = left.position(s);
            assert_eq!(l.x, r.x);
            assert_eq!(l.y, -r.y);
        }
    }

    #[test]
    fn serde_round_trip_validates() {
        let c = FootContour::nao();
        let text = serde_json::to_string(&c).unwrap();
        assert!(
            text.starts_with("{\"points\":[[0.064716,0.038435]"),
            "{text}"
        );
        let back: FootContour = serde_json::from_str(&text).unwrap();
        assert_eq!(back, c);
        let bad = r#"{"points": [[0,0],[0,0],[0,0],[0,0]]}"#;
        let err = serde_json::from_str::<FootContour>(bad).unwrap_err();
        assert!(err.to_string().contains("degenerate"), "{err}");
    }

    #[test]
    fn invalid_contours_are_refused() {
        let mut p = *FootContour::nao().control_points();
        p[2].x = f64::NAN;
        assert!(matches!(
            FootContour::new(p),
            Err(ContourError::NonFinite { index: 2, .. })
        ));
        let q = [Vector2::new(0.1, 0.0); 4];
        assert!(matches!(
            FootContour::new(q),
            Err(ContourError::Degenerate { .. })
        ));
    }
}
