//! The planned kick: reference points, durations, spline, reach, contact, and its samples.

use super::{KickRequest, bisect};
use crate::bezier::CubicBezier;
use crate::bspline::{CurvePoint, KickSpline, POINTS, SEGMENTS};
use crate::contour::Contact;
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// How a strike-out or swing-out point was constructed.
// Six independent facts about one construction, reported as such (not a state machine).
#[allow(clippy::struct_excessive_bools)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PointConstruction {
    /// The kick line b + τ·d missed the circle: the point of closest approach was used.
    pub line_missed_circle: bool,
    /// The circle point was moved to the strike-out/follow-through distance limits.
    pub clamped: bool,
    /// The point was pulled back along the line to keep the margin to the support leg.
    pub pulled_back: bool,
    /// Even at the minimum distance the point lies within the support-leg margin.
    pub within_margin: bool,
    /// The user moved the point (a direct edit): it lies at the construction plus its offset
    /// ([`crate::trajectory::PlannerParams::strike_out_offset`], `swing_out_offset`).
    #[serde(default)]
    pub edited: bool,
    /// The constructed point lay beyond the leg's reach sphere and was pulled horizontally
    /// towards the reach centre, to [`crate::trajectory::REACH_PULL_MARGIN`] inside it
    /// ([`crate::trajectory::pull_into_reach`], where
    /// [`crate::trajectory::PlannerParams::strike_out_into_reach`] allows it).
    #[serde(default)]
    pub pulled_into_reach: bool,
}

/// A complete kick-foot trajectory (support-foot frame of the actual support foot, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickPlan {
    /// The request as given.
    pub request: KickRequest,
    /// Unit kick direction d.
    pub direction: Vector2<f64>,
    /// Requested kick-foot speed v, m/s.
    pub requested_speed: f64,
    /// Speed used v′ (≤ v), m/s.
    pub speed: f64,
    /// Whether the speed had to be reduced to keep the curve reachable.
    pub speed_reduced: bool,
    /// The ball contact point on the contour, in the kick foot's sole frame.
    pub contact: Contact,
    /// b: kick-foot sole origin when the contact point is at the ball centre (at kick height), m.
    pub ball_contact_origin: Vector3<f64>,
    /// r₀ … r₅, m.
    pub reference_points: [Vector3<f64>; POINTS],
    /// How s₁ (r₁) was constructed.
    pub strike_out: PointConstruction,
    /// How s₂ (r₄) was constructed.
    pub swing_out: PointConstruction,
    /// How far r₁ was pulled towards the kick hip into the reach sphere (rule 4,
    /// [`crate::trajectory::PlannerParams::strike_out_into_reach`]), m; 0 when it was not.
    #[serde(default)]
    pub strike_out_pull: f64,
    /// Δ₀ … Δ₄, s.
    pub durations: [f64; SEGMENTS],
    /// The kick-foot sole trajectory B(t).
    pub spline: KickSpline,
    /// Kick-leg hip joint, m.
    pub hip: Vector3<f64>,
    /// Centre of the sole's reach sphere, p_hip − h_foot·ẑ, m.
    pub reach_centre: Vector3<f64>,
    /// d_max, m.
    pub reach_radius: f64,
    /// Largest ankle–hip distance over the whole curve, m.
    pub max_distance: f64,
    /// When it occurs, s.
    pub max_distance_time: f64,
    /// When the foot contour first touches the ball surface, s.
    pub contact_time: f64,
    /// ‖Ḃ(contact_time)‖: the actual foot speed at ball contact, m/s.
    pub contact_speed: f64,
    /// Strike-out circle centre (ground plane), m.
    pub circle_centre: Vector2<f64>,
    /// Strike-out circle radius, m.
    pub circle_radius: f64,
    /// Lowest sole height over the curve, m.
    pub min_height: f64,
    /// The foot touches the ball before the contact segment r₂ → r₃ begins (the strike-out
    /// passes through the ball): the kick will not go where it was planned to.
    pub early_contact: bool,
}

/// One sample of the planned trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectorySample {
    /// Time, s.
    pub t: f64,
    /// Position, velocity, acceleration.
    pub point: CurvePoint,
    /// Whether the ankle is within d_max of the hip.
    pub reachable: bool,
}

impl KickPlan {
    /// Duration T, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.spline.end()
    }

    /// Position, velocity and acceleration of the kick-foot sole at `t` (clamped to [0, T]).
    #[must_use]
    pub fn evaluate(&self, t: f64) -> CurvePoint {
        self.spline.evaluate_fast(t)
    }

    /// The free run before the ball, m: how far the foot has moved along the kick direction d
    /// from r₂, where the contact segment r₂ → r₃ begins, when it first touches the ball,
    /// (B(t_c) − r₂)·d with t_c [`Self::contact_time`]; where it touches the ball before it
    /// reaches r₂ ([`Self::early_contact`]), −‖B(t_c) − r₂‖, the distance it still had to go to
    /// r₂ (so the sign says which). A ball nearer than perceived along the
    /// kick direction by more than this is met before the segment, while the foot still comes
    /// from its strike-out — harmless for a straight kick, whose foot comes along d, decisive
    /// for one whose foot comes to the segment from the side (README, "The paper's Fig. 5 in
    /// simulation", 50°). Since r₂ = b − λ₁·d and the contour point is at the ball's centre at b,
    /// it is λ₁ − r_ball (5 mm by default) where that contour point touches first.
    #[must_use]
    pub fn free_run(&self) -> f64 {
        let moved = self.evaluate(self.contact_time).position - self.reference_points[2];
        if self.early_contact {
            -moved.norm()
        } else {
            moved.xy().dot(&self.direction)
        }
    }

    /// Ankle–hip distance at `t`, m.
    #[must_use]
    pub fn distance_from_hip(&self, t: f64) -> f64 {
        (self.evaluate(t).position - self.reach_centre).norm()
    }

    /// Samples every `dt` from 0, always including t = T. A non-positive or non-finite `dt` gives
    /// just the two end points.
    pub fn samples(&self, dt: f64) -> impl Iterator<Item = TrajectorySample> + '_ {
        let total = self.duration();
        let steps = if dt.is_finite() && dt > 0.0 {
            // `total / dt` is at most 10 s / tiny dt; cap the sample count at 10⁷.
            let n = (total / dt - 1e-9).ceil().clamp(1.0, 1e7);
            // Truncation is intended: n is a small positive integer value.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let n = n as usize;
            n
        } else {
            1
        };
        (0..=steps).map(move |k| {
            let t = if k == steps {
                total
            } else {
                (k as f64 * dt).min(total)
            };
            let point = self.evaluate(t);
            TrajectorySample {
                t,
                point,
                reachable: (point.position - self.reach_centre).norm() <= self.reach_radius + 1e-12,
            }
        })
    }

    /// The time intervals [t₀, t₁] in which the ankle is farther than d_max from the hip (for
    /// drawing the unreachable parts), boundaries located to 1e-12 s.
    #[must_use]
    pub fn unreachable_intervals(&self) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let r2 = self.reach_radius * self.reach_radius;
        let c = self.reach_centre;
        for seg in self.spline.segments() {
            let f = |t: f64| (seg.position(t) - c).norm_squared() - r2;
            let n = 32;
            let mut prev_t = seg.start;
            let mut prev = f(prev_t);
            let mut open = if prev > 0.0 { Some(prev_t) } else { None };
            for k in 1..=n {
                let t = seg.start + seg.duration() * f64::from(k) / f64::from(n);
                let val = f(t);
                if (prev > 0.0) != (val > 0.0) {
                    let root = bisect(&f, prev_t, t);
                    if val > 0.0 {
                        open = Some(root);
                    } else if let Some(t0) = open.take() {
                        out.push((t0, root));
                    }
                }
                prev_t = t;
                prev = val;
            }
            if let Some(t0) = open {
                out.push((t0, seg.end));
            }
        }
        // Merge intervals that touch at segment boundaries.
        let mut merged: Vec<(f64, f64)> = Vec::with_capacity(out.len());
        for (a, b) in out {
            if let Some(last) = merged.last_mut()
                && (a - last.1).abs() < 1e-12
            {
                last.1 = b;
                continue;
            }
            merged.push((a, b));
        }
        merged
    }

    /// The curve as five Bézier segments (for drawing).
    #[must_use]
    pub fn bezier_segments(&self) -> [CubicBezier<3>; SEGMENTS] {
        self.spline.bezier_segments()
    }
}
