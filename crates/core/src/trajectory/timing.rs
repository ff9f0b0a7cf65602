//! Step 3: segment durations (Δ₂, Δ₄ and the centripetal rest) and the knots (eq. 6).

use super::{PlanError, PlannerParams};
use crate::bspline::{POINTS, SEGMENTS};
use nalgebra::Vector3;

/// Step 3: the segment durations Δ₀ … Δ₄ (s) for duration T and speed v:
/// Δ₂ = (λ₁ + λ₂)/v, Δ₄ = min(4‖r₅ − r₄‖/v, s·T) (the paper's Δ₄, capped at the share
/// s = [`PlannerParams::retract_share_max`] of T as in the original engine), and Δᵢ = (T − Δ₂ − Δ₄)·√‖r_{i+1} − rᵢ‖ / Σ_{k∈{0,1,3}} √‖r_{k+1} − r_k‖
/// for i ∈ {0, 1, 3} (centripetal parameterisation).
///
/// # Errors
/// [`PlanError::DurationTooShort`] if T ≤ Δ₂ + Δ₄, [`PlanError::DegenerateGeometry`] if two
/// consecutive points are closer than 0.1 mm.
pub fn segment_durations(
    points: &[Vector3<f64>; POINTS],
    duration: f64,
    speed: f64,
    params: &PlannerParams,
) -> Result<[f64; SEGMENTS], PlanError> {
    let mut chord = [0.0; SEGMENTS];
    for (i, c) in chord.iter_mut().enumerate() {
        *c = (points[i + 1] - points[i]).norm();
        if *c < 1e-4 {
            return Err(PlanError::DegenerateGeometry {
                index: i,
                next: i + 1,
                distance: *c,
            });
        }
    }
    durations_from_chords(&chord, duration, speed, params)
}

pub(super) fn durations_from_chords(
    chord: &[f64; SEGMENTS],
    duration: f64,
    speed: f64,
    params: &PlannerParams,
) -> Result<[f64; SEGMENTS], PlanError> {
    let contact = (params.lambda_before + params.lambda_after) / speed;
    let share = params.retract_share_max;
    let uncapped = 4.0 * chord[4] / speed;
    let lowering = uncapped.min(share * duration);
    let rest = duration - contact - lowering;
    // Every centripetal segment needs a positive duration; require at least 1 µs in total.
    if !(rest > 1e-6) {
        // The shortest T with rest > 0: Δ₂ + 4‖r₅ − r₄‖/v while that retraction stays within
        // its share of T (always so for a share of 1), else Δ₂/(1 − share).
        let needed = if uncapped <= share * (contact + uncapped) {
            contact + uncapped
        } else {
            contact / (1.0 - share)
        };
        return Err(PlanError::DurationTooShort {
            duration,
            speed,
            contact,
            lowering,
            needed,
        });
    }
    let w = [chord[0].sqrt(), chord[1].sqrt(), chord[3].sqrt()];
    let sum = w[0] + w[1] + w[2];
    Ok([
        rest * w[0] / sum,
        rest * w[1] / sum,
        contact,
        rest * w[2] / sum,
        lowering,
    ])
}

/// Step 3 (eq. 6): breakpoints u₂ … u₇ from the durations; u₇ is set to T exactly.
#[must_use]
pub fn breakpoints(durations: &[f64; SEGMENTS], duration: f64) -> [f64; POINTS] {
    let mut u = [0.0; POINTS];
    for i in 0..SEGMENTS {
        u[i + 1] = u[i] + durations[i];
    }
    u[SEGMENTS] = duration;
    u
}
