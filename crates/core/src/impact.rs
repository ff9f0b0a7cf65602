//! The ball's launch from the foot's strike, in closed form: an impulse model with restitution
//! and Coulomb friction (Stronge, *Impact Mechanics*, ch. 2–3; the sphere's tangential effective
//! mass is Brach's classic 2/7·m).
//!
//! The foot is taken as infinitely heavy against the 45 g ball (a swinging NAO leg weighs about
//! 1 kg at the foot), the ball at rest, and the impact as instantaneous, so that the ground
//! plays no part in it. With n the unit contact normal from the foot into the ball and u the
//! velocity of the foot's contact point relative to the ball's,
//!
//! - normal approach speed uₙ = u·n (> 0 when they approach), tangential slip uₜ = u − uₙ·n;
//! - normal impulse per unit ball mass jₙ = (1 + e)·uₙ (Newton's restitution e);
//! - tangential impulse per unit mass jₜ = min(μ·jₙ, (2/7)·|uₜ|) along uₜ: (2/7)·m is the effective
//!   mass of a solid sphere at its surface, 1/m_eff = 1/m + r²/I with I = (2/5)·m·r², so (2/7)·|uₜ|
//!   is what stops the slip; friction cannot give more than μ·jₙ;
//! - the ball leaves with v = jₙ·n + jₜ·uₜ/|uₜ|.
//!
//! The designer's prediction before any simulation uses the plan's contact (normal = the
//! contour's normal at the planned contact point, u = the planned foot velocity there); the
//! physics plant's uses the normal and foot velocity it measured at the first touch.

use crate::math::{atan2, hypot};
use nalgebra::Vector3;

/// The ball's velocity after the strike, m/s (the frame of the inputs).
///
/// `normal`: contact normal from the foot into the ball (any length > 0; normalised here);
/// `foot_velocity`: velocity of the foot's contact point relative to the ball's, m/s;
/// `restitution` e ∈ [0, 1]; `friction` μ ≥ 0. A foot that does not approach (uₙ ≤ 0) gives zero.
#[must_use]
pub fn launch_velocity(
    normal: &Vector3<f64>,
    foot_velocity: &Vector3<f64>,
    restitution: f64,
    friction: f64,
) -> Vector3<f64> {
    let norm = normal.norm();
    if !(norm > 0.0) || !norm.is_finite() {
        return Vector3::zeros();
    }
    let n = normal / norm;
    let u_n = foot_velocity.dot(&n);
    if !(u_n > 0.0) {
        return Vector3::zeros();
    }
    let j_n = (1.0 + restitution) * u_n;
    let u_t = foot_velocity - n * u_n;
    let slip = u_t.norm();
    let j_t = (friction * j_n).min(2.0 / 7.0 * slip);
    if slip > 0.0 {
        n * j_n + u_t * (j_t / slip)
    } else {
        n * j_n
    }
}

/// The launch the plan predicts, before any simulation, m/s (support-foot frame): the impulse
/// model with the planned contact normal — the contour's normal at the planned contact point,
/// which eq. 3 makes the kick direction d — and the planned kick-foot velocity Ḃ at the first
/// touch (`plan.contact_time`).
#[must_use]
pub fn planned_launch(plan: &crate::KickPlan, restitution: f64, friction: f64) -> Vector3<f64> {
    let n = Vector3::new(plan.direction.x, plan.direction.y, 0.0);
    let u = plan.evaluate(plan.contact_time).velocity;
    launch_velocity(&n, &u, restitution, friction)
}

/// The horizontal part of a launch velocity: (direction in degrees, 0 = +x, positive toward +y;
/// speed in m/s).
#[must_use]
pub fn horizontal(v: &Vector3<f64>) -> (f64, f64) {
    (atan2(v.y, v.x).to_degrees(), hypot(v.x, v.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_head_on_strike_gives_one_plus_e_times_the_foot_speed() {
        let v = launch_velocity(&Vector3::x(), &Vector3::new(1.2, 0.0, 0.0), 0.5, 0.3);
        assert!((v - Vector3::new(1.8, 0.0, 0.0)).norm() < 1e-15);
        let (dir, speed) = horizontal(&v);
        assert!(dir.abs() < 1e-12 && (speed - 1.8).abs() < 1e-15);
    }

    #[test]
    fn without_friction_the_ball_leaves_along_the_normal() {
        let n = Vector3::new(1.0, 1.0, 0.0);
        let v = launch_velocity(&n, &Vector3::new(1.0, 0.0, 0.0), 0.0, 0.0);
        // uₙ = 1/√2, v = uₙ·n̂ = (0.5, 0.5, 0).
        assert!((v - Vector3::new(0.5, 0.5, 0.0)).norm() < 1e-15);
        assert!((horizontal(&v).0 - 45.0).abs() < 1e-12);
    }

    #[test]
    fn friction_turns_the_ball_toward_the_slip_up_to_the_sticking_impulse() {
        let n = Vector3::x();
        let u = Vector3::new(1.0, 1.0, 0.0);
        // μ·jₙ = 0.3·1.5 = 0.45 > (2/7)·1 = 0.2857: the slip stops, jₜ = 2/7.
        let v = launch_velocity(&n, &u, 0.5, 0.3);
        assert!((v - Vector3::new(1.5, 2.0 / 7.0, 0.0)).norm() < 1e-15);
        // μ = 0.1: jₜ = 0.15 (sliding throughout).
        let v = launch_velocity(&n, &u, 0.5, 0.1);
        assert!((v - Vector3::new(1.5, 0.15, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn a_foot_moving_away_or_a_degenerate_normal_gives_no_launch() {
        let u = Vector3::new(-1.0, 0.0, 0.0);
        assert_eq!(
            launch_velocity(&Vector3::x(), &u, 0.5, 0.3),
            Vector3::zeros()
        );
        assert_eq!(
            launch_velocity(&Vector3::zeros(), &u, 0.5, 0.3),
            Vector3::zeros()
        );
        let nan = Vector3::new(f64::NAN, 0.0, 0.0);
        assert_eq!(
            launch_velocity(&nan, &Vector3::x(), 0.5, 0.3),
            Vector3::zeros()
        );
    }

    #[test]
    fn the_plan_predicts_its_launch_from_its_own_contact() {
        let plan = crate::plan(
            &crate::KickRequest::default(),
            &crate::PlannerParams::default(),
        )
        .unwrap();
        let v = planned_launch(&plan, 0.5, 0.3);
        let u = plan.evaluate(plan.contact_time).velocity;
        let d = Vector3::new(plan.direction.x, plan.direction.y, 0.0);
        // The normal part is (1 + e)·(u·d); friction adds at most 2/7 of the slip.
        assert!((v.dot(&d) - 1.5 * u.dot(&d)).abs() < 1e-12);
        let slip = (u - d * u.dot(&d)).norm();
        assert!((v - d * v.dot(&d)).norm() <= 2.0 / 7.0 * slip + 1e-12);
        let (dir, speed) = horizontal(&v);
        assert!(dir.abs() < 15.0 && speed > 0.5, "{dir}° {speed} m/s");
    }

    #[test]
    fn the_normal_need_not_be_unit_length() {
        let a = launch_velocity(
            &Vector3::new(2.0, 1.0, 0.5),
            &Vector3::new(1.0, 0.2, 0.0),
            0.4,
            0.3,
        );
        let b = launch_velocity(
            &Vector3::new(4.0, 2.0, 1.0),
            &Vector3::new(1.0, 0.2, 0.0),
            0.4,
            0.3,
        );
        assert!((a - b).norm() < 1e-15);
    }
}
