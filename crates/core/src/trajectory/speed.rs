//! Step 4 (eq. 7): speed reduction — the largest speed whose curve stays within reach.

use super::{PlanError, PlannerParams, breakpoints, durations_from_chords, max_reach_distance};
use crate::bspline::{KickSpline, POINTS, SEGMENTS};
use nalgebra::Vector3;

/// Illinois (modified regula falsi) root of `f` on [a, b] with f(a) > 0 ≥ f(b), to `tol`.
/// Returns the end of the final bracket where f ≤ 0.
pub(super) fn illinois(
    f: &impl Fn(f64) -> f64,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    tol: f64,
) -> f64 {
    let mut side = 0i8;
    for _ in 0..100 {
        if b - a <= tol {
            break;
        }
        let mut m = b - fb * (b - a) / (fb - fa);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let fm = f(m);
        if fm > 0.0 {
            a = m;
            fa = fm;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            b = m;
            fb = fm;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// The root of the parabola x(f) through three points (xᵢ, fᵢ) (inverse quadratic
/// interpolation, as in Brent's method): x = Σᵢ xᵢ Πⱼ≠ᵢ fⱼ/(fⱼ − fᵢ). `None` when two f values
/// coincide or the result is not finite.
// Exact equality is the case to exclude: it makes a denominator zero.
#[allow(clippy::float_cmp)]
pub(super) fn inverse_quadratic(points: &[(f64, f64); 3]) -> Option<f64> {
    let [(x0, f0), (x1, f1), (x2, f2)] = *points;
    if f0 == f1 || f1 == f2 || f0 == f2 {
        return None;
    }
    let x = x0 * f1 * f2 / ((f0 - f1) * (f0 - f2))
        + x1 * f0 * f2 / ((f1 - f0) * (f1 - f2))
        + x2 * f0 * f1 / ((f2 - f0) * (f2 - f1));
    x.is_finite().then_some(x)
}

/// The part of a plan that depends on the speed: durations, spline and reach.
#[derive(Clone, Copy, Debug)]
pub(super) struct SpeedPlan {
    pub(super) durations: [f64; SEGMENTS],
    pub(super) spline: KickSpline,
    pub(super) max_distance: f64,
    pub(super) max_distance_time: f64,
}

/// The speed-independent geometry of a request (canonical frame).
pub(super) struct Geometry<'a> {
    pub(super) points: [Vector3<f64>; POINTS],
    pub(super) chords: [f64; SEGMENTS],
    pub(super) duration: f64,
    pub(super) centre: Vector3<f64>,
    pub(super) params: &'a PlannerParams,
}

impl Geometry<'_> {
    pub(super) fn at_speed(&self, speed: f64) -> Result<SpeedPlan, PlanError> {
        let durations = durations_from_chords(&self.chords, self.duration, speed, self.params)?;
        let u = breakpoints(&durations, self.duration);
        let spline = KickSpline::interpolate(&u, &self.points)?;
        let (max_distance, max_distance_time) = max_reach_distance(&spline, &self.centre);
        Ok(SpeedPlan {
            durations,
            spline,
            max_distance,
            max_distance_time,
        })
    }
}

/// Relative tolerance of the speed search: the returned v′ is feasible and v′·(1 + 1e-7) lies
/// beyond the feasibility boundary found.
pub const SPEED_TOLERANCE: f64 = 1e-7;

/// Step 4 (eq. 7): the largest speed v′ ∈ [v_min, v] whose curve stays within d_max, when the
/// curve at v does not. D(v) − d_max (D the largest ankle–hip distance, continuous in v) is
/// positive at v; the speed is lowered (first ×0.9, then by secant steps through the last two
/// speeds aimed 10 % past the root, each between ×0.5 and ×0.95) until D ≤ d_max, bounding the
/// root. The bracket is then narrowed to [`SPEED_TOLERANCE`] as in Brent's method: inverse
/// quadratic interpolation through the last three speeds (regula falsi when two residuals
/// coincide, bisection when the estimate leaves the bracket), never closer than half the
/// tolerance to an end, so that an accurate estimate closes the bracket in one more step. Speeds below
/// (λ₁ + λ₂ + 4‖r₅ − r₄‖)/(0.95·T), at which Δ₂ + Δ₄ would leave less than 5 % of T for the
/// other three segments, are not tried.
pub(super) fn max_feasible_speed(
    geo: &Geometry<'_>,
    requested: f64,
    infeasible: &SpeedPlan,
) -> Result<(f64, SpeedPlan), PlanError> {
    let params = geo.params;
    let reach = params.reach_radius;
    // Below this speed Δ₂ + Δ₄ would take more than 95 % of T.
    let time_floor =
        (params.lambda_before + params.lambda_after + 4.0 * geo.chords[4]) / (0.95 * geo.duration);
    let floor = params.min_speed.max(time_floor);
    let mut hi = (requested, infeasible.max_distance - reach);
    // The evaluation before `hi` (none yet: a copy of it).
    let mut previous = hi;
    let mut lo = None;
    let mut last_plan = *infeasible;
    let mut v = requested;
    let mut step = (v * 0.9).max(floor);
    while v > floor {
        v = step;
        let plan = geo.at_speed(v)?;
        let f = plan.max_distance - reach;
        if f <= 0.0 {
            lo = Some((v, f, plan));
            break;
        }
        // The secant through the last two infeasible speeds, aimed 10 % beyond its root so that
        // it usually lands just inside the feasible side; lowered by 5 % at least and halved at
        // most (×0.9 when the secant does not fall towards a root).
        let slope = (hi.1 - f) / (hi.0 - v);
        let secant = if slope > 0.0 && slope.is_finite() {
            v - 1.1 * f / slope
        } else {
            v * 0.9
        };
        step = secant.clamp(v * 0.5, v * 0.95).max(floor);
        previous = hi;
        hi = (v, f);
        last_plan = plan;
    }
    let Some((mut v_lo, mut f_lo, mut plan_lo)) = lo else {
        return Err(PlanError::NoFeasibleSpeed {
            requested,
            minimum: floor,
            distance: last_plan.max_distance,
            reach,
        });
    };
    let (mut v_hi, mut f_hi) = hi;
    // The last three evaluations (newest first), for inverse quadratic interpolation.
    let mut recent = [(v_lo, f_lo), (v_hi, f_hi), previous];
    for _ in 0..200 {
        let tol = SPEED_TOLERANCE * v_hi;
        if v_hi - v_lo <= tol {
            break;
        }
        let mut vm = inverse_quadratic(&recent)
            .unwrap_or_else(|| v_lo - f_lo * (v_hi - v_lo) / (f_hi - f_lo));
        if !(vm > v_lo && vm < v_hi) {
            vm = 0.5 * (v_lo + v_hi);
        }
        // Never closer than tol/2 to an end (Brent's minimum step): an accurate estimate next to
        // one end then lands just across the root and closes the bracket.
        vm = vm.clamp(v_lo + 0.5 * tol, v_hi - 0.5 * tol);
        let plan = geo.at_speed(vm)?;
        let fm = plan.max_distance - reach;
        recent = [(vm, fm), recent[0], recent[1]];
        if fm <= 0.0 {
            (v_lo, f_lo, plan_lo) = (vm, fm, plan);
        } else {
            (v_hi, f_hi) = (vm, fm);
        }
    }
    Ok((v_lo, plan_lo))
}
