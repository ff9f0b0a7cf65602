//! The kick sole's commanded path around the spline: the unloading lift before it, the lowering
//! and the slow touchdown after it.
//!
//! Kick clock s (time since the strike-out began), T the spline's duration:
//! - before the strike-out: r₀ + h_u ẑ, with h_u the unloading lift (0 without FSRs; with them the
//!   engine servos it on the kick foot's load to take the load off, see
//!   [`crate::engine::HandoverParams::unload_gain`] and [`crate::engine::HandoverParams::unload_load`]);
//! - the spline, s ∈ [0, T]: B(s) + (h_u (1 − σ(s/Δ₀)) + L(s)) ẑ, the lift fading out over the
//!   strike-out segment (σ the smoothstep 3u² − 2u³), L the raise that keeps the foot solids apart
//!   where the spline would pass too low beside or over the support foot ([`FootRaise`]);
//! - the lowering, s − T = τ ∈ [0, T_l]: r₅ + (r₀ + h_t ẑ − r₅) σ(τ/T_l), down to the touchdown height
//!   h_t above the ground;
//! - the touchdown, τ > T_l: r₀ + (h_t − v_t (τ − T_l)) ẑ at the touchdown speed v_t, down to at
//!   most `touchdown_press` below the ground (where the engine stops waiting for the touchdown).

use super::{KickParams, smoothstep};
use crate::trajectory::KickPlan;
use nalgebra::Vector3;

/// A raise L(s) ≥ 0 of the kick sole over the spline (kick clock s ∈ [0, T]), m, sampled at a
/// fixed step and linearly interpolated; zero outside. Built by
/// [`crate::engine::collision::raise_for_clearance`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FootRaise {
    /// Sample step, s.
    pub step: f64,
    /// L(k·step), m.
    pub lift: Vec<f64>,
}

impl FootRaise {
    /// No raise.
    #[must_use]
    pub const fn none() -> Self {
        Self {
            step: 0.0,
            lift: Vec::new(),
        }
    }

    /// L(s), m.
    #[must_use]
    pub fn at(&self, s: f64) -> f64 {
        if self.lift.is_empty() || !(self.step > 0.0) || !(s >= 0.0) {
            return 0.0;
        }
        let u = s / self.step;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let k = u.floor() as usize;
        match (self.lift.get(k), self.lift.get(k + 1)) {
            (Some(a), Some(b)) => a + (b - a) * (u - u.floor()),
            (Some(a), None) => *a,
            _ => 0.0,
        }
    }

    /// The largest raise, m.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.lift.iter().copied().fold(0.0, f64::max)
    }
}

/// The lowering and touchdown after the spline, s: (lowering duration, slow-approach duration,
/// pressing duration).
#[must_use]
pub fn lowering_times(params: &KickParams) -> (f64, f64, f64) {
    (
        params.lower_duration,
        params.handover.touchdown_height / params.handover.touchdown_speed,
        params.handover.touchdown_press / params.handover.touchdown_speed,
    )
}

/// The nominal duration of the lowering phase: the lowering to the touchdown height and the slow
/// approach to the ground, s.
#[must_use]
pub fn nominal_lowering(params: &KickParams) -> f64 {
    let (lower, approach, _) = lowering_times(params);
    lower + approach
}

/// The kick sole's position at kick clock `s` (`None`: before the strike-out) with unloading lift
/// `unload` and raise `raise` (module documentation), support-foot frame, m.
#[must_use]
pub fn kick_sole_target(
    plan: &KickPlan,
    params: &KickParams,
    raise: &FootRaise,
    s: Option<f64>,
    unload: f64,
) -> Vector3<f64> {
    let r = &plan.reference_points;
    let (start, end) = (r[0], r[5]);
    let up = Vector3::z();
    let Some(s) = s else {
        return start + up * unload;
    };
    let t = plan.duration();
    if s <= t {
        let first = plan.durations[0].max(1e-9);
        return plan.evaluate(s).position
            + up * (unload * (1.0 - smoothstep(s / first)) + raise.at(s));
    }
    let (lower, approach, press) = lowering_times(params);
    let tau = s - t;
    let hover = start + up * params.handover.touchdown_height;
    if tau <= lower {
        end + (hover - end) * smoothstep(tau / lower)
    } else {
        let down = (tau - lower).min(approach + press) * params.handover.touchdown_speed;
        hover - up * down
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use crate::trajectory::{KickRequest, plan};

    #[test]
    fn the_path_is_continuous_and_ends_pressing_on_the_ground() {
        let params = KickParams::default();
        let p = plan(&KickRequest::default(), &crate::PlannerParams::default()).unwrap();
        let unload = 0.004;
        let before = kick_sole_target(&p, &params, &FootRaise::none(), None, unload);
        assert!((before - (p.reference_points[0] + Vector3::z() * unload)).norm() < 1e-15);
        let at0 = kick_sole_target(&p, &params, &FootRaise::none(), Some(0.0), unload);
        assert!((at0 - before).norm() < 1e-12);
        // continuous everywhere (1 ms steps move the foot by at most a few mm)
        let total = p.duration() + nominal_lowering(&params) + 0.5;
        let mut prev = at0;
        let mut s = 0.0;
        while s < total {
            s += 0.001;
            let q = kick_sole_target(&p, &params, &FootRaise::none(), Some(s), unload);
            assert!((q - prev).norm() < 0.005, "jump at {s}");
            prev = q;
        }
        // the lift has faded at the end of the strike-out; the foot ends below the ground
        let s1 = p.durations[0];
        assert!(
            (kick_sole_target(&p, &params, &FootRaise::none(), Some(s1), unload)
                - p.evaluate(s1).position)
                .norm()
                < 1e-12
        );
        assert!((prev.z + params.handover.touchdown_press).abs() < 1e-12);
        let hover = kick_sole_target(
            &p,
            &params,
            &FootRaise::none(),
            Some(p.duration() + params.lower_duration),
            0.0,
        );
        assert!((hover.z - params.handover.touchdown_height).abs() < 1e-12);
    }
}
