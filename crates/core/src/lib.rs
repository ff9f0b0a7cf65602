//! # kick-core
//!
//! The engine of Kick Studio: online generated, dynamically balanced kick motions for the NAO
//! humanoid robot after F. Wenk and T. Röfer, "Online Generated Kick Motions for the NAO Balanced
//! Using Inverse Dynamics", RoboCup 2013.
//!
//! Pure Rust on nalgebra, no I/O; builds for native targets and `wasm32-unknown-unknown`.
//!
//! Conventions: SI units throughout (m, s, rad, kg, N). The reference frame for planning and
//! balance is the **support-foot frame**: origin on the ground below the support ankle, x forward,
//! y left, z up. Variables name their frame where it matters (`support_from_hip`, `p_zmp_support`).
//!
//! Modules, in the order of the paper:
//! - [`bezier`], [`contour`]: the foot-front contour and the ball contact point (Section 2, eqs. 1–3);
//! - [`bspline`]: the clamped cubic B-spline (eqs. 4–6);
//! - [`trajectory`]: the kick-foot trajectory planner with reachability and speed reduction (eq. 7);
//! - [`robot`]: the NAO V6/V5 model, forward and analytic inverse kinematics, stand postures, URDF;
//! - [`dynamics`]: the inverse-dynamics ZMP and its analytic derivatives (Section 3.1);
//! - [`control`]: Riccati solvers, the cart-table preview controller (§3.3), the LQR balancer (§3.2);
//! - [`estimation`]: Kalman filters of the joint motion (§3.1);
//! - [`engine`]: the kick engine — phases, demanded ZMP, one motion cycle at a time (§3);
//! - [`sim`]: the simulated plant (servos, sensors) and whole-kick simulation;
//! - [`geometry`]: convex hulls and support-polygon margins; [`math`]: a fast `sin_cos`;
//! - [`display`]: numbers in messages (a few significant digits at any magnitude).

pub mod bezier;
pub mod bspline;
pub mod contour;
pub mod control;
pub mod display;
pub mod dynamics;
pub mod engine;
pub mod estimation;
pub mod foot;
#[cfg(feature = "fuzz")]
pub mod fuzz;
pub mod geometry;
pub mod impact;
pub mod math;
pub mod robot;
pub mod sim;
pub mod trajectory;

#[cfg(test)]
pub(crate) mod test_util;

pub use foot::Foot;
pub use trajectory::{KickPlan, KickRequest, PlanError, PlannerParams, plan};
