//! Discrete-time algebraic and finite-horizon Riccati equations.
//!
//! For x_{t+1} = A x_t + B u_t and the cost Σ xᵀQx + uᵀRu (Q ⪰ 0, R ≻ 0):
//!
//! P = Q + AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA                                      (DARE)
//!
//! solved by the structured doubling algorithm (Chu, Fan, Lin & Wang 2004), which converges
//! quadratically: with A₀ = A, G₀ = B R⁻¹ Bᵀ, H₀ = Q and W_k = I + G_k H_k,
//! A_{k+1} = A_k W_k⁻¹ A_k, G_{k+1} = G_k + A_k W_k⁻¹ G_k A_kᵀ, H_{k+1} = H_k + A_kᵀ H_k W_k⁻¹ A_k,
//! H_k → P. Every "W⁻¹ X" is an LU solve, never an explicit inverse.
//!
//! The finite-horizon recursion (paper eq. 16) P₀ = Q, P_i = Q + AᵀP_{i−1}A − … gives the optimal
//! first control of a k-step horizon u = −(R + BᵀP_{k−1}B)⁻¹ BᵀP_{k−1}A x (eq. 15, with the index
//! corrected in `paper-notes.md`).

use nalgebra::{Cholesky, Const, DimMin, SMatrix};

/// Errors of the Riccati solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RiccatiError {
    /// R + BᵀPB (or W) is singular or not positive definite.
    #[error("Riccati iteration {iteration}: {what} is singular; check that R is positive definite")]
    Singular {
        /// Iteration.
        iteration: usize,
        /// Which matrix.
        what: &'static str,
    },
    /// The doubling iteration did not converge (the pair (A, B) is not stabilisable or (A, Q)
    /// not detectable).
    #[error(
        "the DARE did not converge in {iterations} doubling steps (relative change {})", crate::display::Num(*.change)
    )]
    NoConvergence {
        /// Steps taken.
        iterations: usize,
        /// Last relative change of P.
        change: f64,
    },
    /// A matrix entry is NaN or infinite.
    #[error("Riccati input contains non-finite values")]
    NonFinite,
}

fn finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    m.iter().all(|v| v.is_finite())
}

/// Solves the DARE for P (N states, M inputs).
///
/// # Errors
/// [`RiccatiError`] for non-finite input, a singular R or W, or no convergence.
pub fn solve_dare<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Result<SMatrix<f64, N, N>, RiccatiError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    if !(finite(a) && finite(b) && finite(q) && finite(r)) {
        return Err(RiccatiError::NonFinite);
    }
    let r_chol = Cholesky::new(*r).ok_or(RiccatiError::Singular {
        iteration: 0,
        what: "R",
    })?;
    let mut ak = *a;
    let mut gk = b * r_chol.solve(&b.transpose());
    let mut hk = *q;
    let identity = SMatrix::<f64, N, N>::identity();
    let mut change = f64::INFINITY;
    for iteration in 1..=100 {
        let w = identity + gk * hk;
        let lu = w.lu();
        let w_inv_a = lu.solve(&ak).ok_or(RiccatiError::Singular {
            iteration,
            what: "I + G H",
        })?;
        let w_inv_g = lu.solve(&gk).ok_or(RiccatiError::Singular {
            iteration,
            what: "I + G H",
        })?;
        let a_next = ak * w_inv_a;
        let g_next = gk + ak * w_inv_g * ak.transpose();
        let h_next = hk + ak.transpose() * hk * w_inv_a;
        change = (h_next - hk).norm() / h_next.norm().max(f64::MIN_POSITIVE);
        ak = a_next;
        gk = (g_next + g_next.transpose()) * 0.5;
        hk = (h_next + h_next.transpose()) * 0.5;
        if !finite(&hk) {
            return Err(RiccatiError::NoConvergence {
                iterations: iteration,
                change,
            });
        }
        if change < 1e-15 || ak.norm() < 1e-300 {
            return Ok(hk);
        }
    }
    if change < 1e-12 {
        Ok(hk)
    } else {
        Err(RiccatiError::NoConvergence {
            iterations: 100,
            change,
        })
    }
}

/// One step of the Riccati recursion: Q + AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA.
///
/// # Errors
/// [`RiccatiError::Singular`] if R + BᵀPB is not positive definite.
pub fn riccati_step<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> Result<SMatrix<f64, N, N>, RiccatiError> {
    riccati_step_and_gain(a, b, q, r, p).map(|(next, _)| next)
}

/// [`riccati_step`] and the gain K = (R + BᵀPB)⁻¹BᵀPA it computes on the way (that of
/// [`lqr_gain`] for the same P).
///
/// # Errors
/// [`RiccatiError::Singular`] if R + BᵀPB is not positive definite.
pub fn riccati_step_and_gain<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> Result<(SMatrix<f64, N, N>, SMatrix<f64, M, N>), RiccatiError> {
    let pa = p * a;
    let pb = p * b;
    let s = r + b.transpose() * pb;
    let chol = Cholesky::new(s).ok_or(RiccatiError::Singular {
        iteration: 0,
        what: "R + B^T·P·B",
    })?;
    let k = chol.solve(&(pb.transpose() * a)); // (R + BᵀPB)⁻¹ BᵀPA
    let next = q + a.transpose() * pa - (a.transpose() * pb) * k;
    Ok(((next + next.transpose()) * 0.5, k))
}

/// The gain K = (R + BᵀPB)⁻¹ BᵀPA, so that u = −K x.
///
/// # Errors
/// [`RiccatiError::Singular`] if R + BᵀPB is not positive definite.
pub fn lqr_gain<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    r: &SMatrix<f64, M, M>,
    p: &SMatrix<f64, N, N>,
) -> Result<SMatrix<f64, M, N>, RiccatiError> {
    let pb = p * b;
    let chol = Cholesky::new(r + b.transpose() * pb).ok_or(RiccatiError::Singular {
        iteration: 0,
        what: "R + B^T·P·B",
    })?;
    Ok(chol.solve(&(pb.transpose() * a)))
}

/// P_{k−1} of the finite-horizon recursion P₀ = Q, P_i = step(P_{i−1}) (eq. 16), whose gain is
/// the optimal first control of a horizon of `k` steps (k ≥ 1), computed step by step.
///
/// # Errors
/// As [`riccati_step`].
pub fn finite_horizon_stepwise<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    k: usize,
) -> Result<SMatrix<f64, N, N>, RiccatiError> {
    let mut p = *q;
    for _ in 1..k.max(1) {
        p = riccati_step(a, b, q, r, &p)?;
    }
    Ok(p)
}

/// The n-step Riccati map as a triple (A_n, G_n, H_n): from a terminal weight P it gives
/// P_n = H_n + A_nᵀ P (I + G_n P)⁻¹ A_n. One step is (A, B R⁻¹ Bᵀ, Q).
#[derive(Clone, Copy, Debug)]
struct RiccatiMap<const N: usize> {
    a: SMatrix<f64, N, N>,
    g: SMatrix<f64, N, N>,
    h: SMatrix<f64, N, N>,
}

impl<const N: usize> RiccatiMap<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// `self` followed by `later` (`self` nearer the terminal end): with W = I + G₂H₁,
    /// A = A₁W⁻¹A₂, G = G₁ + A₁W⁻¹G₂A₁ᵀ, H = H₂ + A₂ᵀH₁W⁻¹A₂ (the composition behind the
    /// structured doubling algorithm; both maps are powers of one step, so they commute).
    fn then(&self, later: &Self) -> Result<Self, RiccatiError> {
        let w = SMatrix::<f64, N, N>::identity() + later.g * self.h;
        let lu = w.lu();
        let singular = RiccatiError::Singular {
            iteration: 0,
            what: "I + G H",
        };
        let w_inv_a = lu.solve(&later.a).ok_or(singular.clone())?;
        let w_inv_g = lu.solve(&(later.g * self.a.transpose())).ok_or(singular)?;
        let g = self.g + self.a * w_inv_g;
        let h = later.h + later.a.transpose() * self.h * w_inv_a;
        Ok(Self {
            a: self.a * w_inv_a,
            g: (g + g.transpose()) * 0.5,
            h: (h + h.transpose()) * 0.5,
        })
    }
}

/// P_{k−1} of the finite-horizon recursion P₀ = Q, P_i = step(P_{i−1}) (eq. 16), whose gain is
/// the optimal first control of a horizon of `k` steps (k ≥ 1).
///
/// Since one step from P = 0 gives Q, P_{k−1} from Q is P_k from 0, i.e. H_k of the k-step map;
/// the map is built by binary exponentiation of the one-step map with [`RiccatiMap::then`]:
/// about 2·log₂ k compositions instead of k − 1 steps (the same values to rounding; see
/// [`finite_horizon_stepwise`]).
///
/// # Errors
/// [`RiccatiError::Singular`] if R is not positive definite or a composition is singular.
pub fn finite_horizon<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    k: usize,
) -> Result<SMatrix<f64, N, N>, RiccatiError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let r_chol = Cholesky::new(*r).ok_or(RiccatiError::Singular {
        iteration: 0,
        what: "R",
    })?;
    let mut power = RiccatiMap {
        a: *a,
        g: b * r_chol.solve(&b.transpose()),
        h: *q,
    };
    let mut result: Option<RiccatiMap<N>> = None;
    let mut n = k.max(1);
    loop {
        if n & 1 == 1 {
            result = Some(match result {
                None => power,
                Some(acc) => acc.then(&power)?,
            });
        }
        n >>= 1;
        if n == 0 {
            break;
        }
        power = power.then(&power)?;
    }
    result.map(|m| m.h).ok_or(RiccatiError::NonFinite)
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
    use nalgebra::{Matrix1, Matrix2, Vector2};

    #[test]
    fn scalar_dare_has_the_closed_form() {
        // x' = a x + b u: P = q + a²P − a²b²P²/(r + b²P) ⇒ b²P² + (r(1 − a²) − q b²)P − q r = 0.
        let (a, b, q, r) = (1.2, 0.5, 2.0, 0.3);
        let p = solve_dare(
            &Matrix1::new(a),
            &Matrix1::new(b),
            &Matrix1::new(q),
            &Matrix1::new(r),
        )
        .unwrap()[(0, 0)];
        let (qa, qb, qc) = (b * b, r * (1.0 - a * a) - q * b * b, -q * r);
        let exact = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert!((p - exact).abs() < 1e-12 * exact, "{p} vs {exact}");
    }

    #[test]
    fn double_integrator_residual_and_stability() {
        let dt = 0.01;
        let a = Matrix2::new(1.0, dt, 0.0, 1.0);
        let b = nalgebra::Matrix2x1::new(0.5 * dt * dt, dt);
        let q = Matrix2::new(1.0, 0.0, 0.0, 0.1);
        let r = Matrix1::new(1e-3);
        let p = solve_dare(&a, &b, &q, &r).unwrap();
        let residual = riccati_step(&a, &b, &q, &r, &p).unwrap() - p;
        assert!(residual.norm() < 1e-10 * p.norm());
        let k = lqr_gain(&a, &b, &r, &p).unwrap();
        let closed = a - b * k;
        let eig = closed.complex_eigenvalues();
        assert!(eig.iter().all(|e| e.norm() < 1.0), "{eig}");
        // doubling and stepping agree
        for horizon in [1, 2, 3, 7, 50, 64, 100] {
            let fast = finite_horizon(&a, &b, &q, &r, horizon).unwrap();
            let slow = finite_horizon_stepwise(&a, &b, &q, &r, horizon).unwrap();
            assert!((fast - slow).norm() <= 1e-9 * slow.norm(), "k = {horizon}");
        }
        // the finite-horizon recursion converges to the DARE solution
        let mut previous = f64::INFINITY;
        for horizon in [2, 10, 50, 200, 1000, 5000] {
            let pk = finite_horizon(&a, &b, &q, &r, horizon).unwrap();
            let err = (pk - p).norm();
            assert!(err <= previous + 1e-12);
            previous = err;
        }
        assert!(previous < 1e-8 * p.norm(), "{previous}");
        let _ = Vector2::<f64>::zeros();
    }

    #[test]
    fn bad_input_is_an_error() {
        let a = Matrix1::new(f64::NAN);
        assert!(matches!(
            solve_dare(
                &a,
                &Matrix1::new(1.0),
                &Matrix1::new(1.0),
                &Matrix1::new(1.0)
            ),
            Err(RiccatiError::NonFinite)
        ));
        assert!(matches!(
            solve_dare(
                &Matrix1::new(1.0),
                &Matrix1::new(1.0),
                &Matrix1::new(1.0),
                &Matrix1::new(0.0)
            ),
            Err(RiccatiError::Singular { .. })
        ));
    }
}
