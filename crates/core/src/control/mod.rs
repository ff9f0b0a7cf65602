//! Balance controllers: the Riccati solvers, the cart-table preview controller (paper Section 3.3)
//! and the LQR balancer on coupled joint pairs (Section 3.2).

pub mod lqr;
pub mod preview;
pub mod riccati;
