//! Spatial vector algebra (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, ch. 2), all
//! quantities expressed in one fixed frame (here the support-foot frame) and taken about its origin.
//!
//! A motion vector v = (ω; v_O) holds the angular velocity and the linear velocity of the body
//! point at the origin; a force vector f = (n; f) holds the moment about the origin and the force.
//! Cross products: v × m = (ω × m_ω; ω × m_v + v_O × m_ω) and v ×* f = (ω × n + v_O × f; ω × f).
//! A rigid-body inertia about the origin is (m, h = m·c, Ī_O) with Ī_O = I_c − m[c]ₓ², acting as
//! I·v = (Ī_O ω + h × v_O; m v_O − h × ω).

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Skew-symmetric cross-product matrix [a]ₓ with [a]ₓ b = a × b.
#[inline]
#[must_use]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// A spatial motion vector (angular; linear at the origin).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// Angular part ω, rad/s (or rad/s² for accelerations).
    pub angular: Vector3<f64>,
    /// Linear part v_O, m/s (or m/s²).
    pub linear: Vector3<f64>,
}

/// A spatial force vector (moment about the origin; force).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Moment about the origin n, N·m.
    pub moment: Vector3<f64>,
    /// Force f, N.
    pub force: Vector3<f64>,
}

impl Motion {
    /// The zero motion.
    pub const ZERO: Self = Self {
        angular: Vector3::new(0.0, 0.0, 0.0),
        linear: Vector3::new(0.0, 0.0, 0.0),
    };

    /// Motion cross product self × m.
    #[inline]
    #[must_use]
    pub fn cross(&self, m: &Self) -> Self {
        Self {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// Force cross product self ×* f.
    #[inline]
    #[must_use]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            moment: self.angular.cross(&f.moment) + self.linear.cross(&f.force),
            force: self.angular.cross(&f.force),
        }
    }

    /// Scaled by `s`.
    #[inline]
    #[must_use]
    pub fn scale(&self, s: f64) -> Self {
        Self {
            angular: self.angular * s,
            linear: self.linear * s,
        }
    }

    /// Sum.
    #[inline]
    #[must_use]
    pub fn add(&self, m: &Self) -> Self {
        Self {
            angular: self.angular + m.angular,
            linear: self.linear + m.linear,
        }
    }

    /// Difference.
    #[inline]
    #[must_use]
    pub fn sub(&self, m: &Self) -> Self {
        Self {
            angular: self.angular - m.angular,
            linear: self.linear - m.linear,
        }
    }

    /// As a 6-vector (angular first).
    #[inline]
    #[must_use]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.angular.x,
            self.angular.y,
            self.angular.z,
            self.linear.x,
            self.linear.y,
            self.linear.z,
        )
    }

    /// The 6×6 matrix crm(v) with crm(v)·m = v × m.
    #[inline]
    #[must_use]
    pub fn cross_matrix(&self) -> Matrix6<f64> {
        let w = skew(&self.angular);
        let v = skew(&self.linear);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&v);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        m
    }
}

impl Force {
    /// The zero force.
    pub const ZERO: Self = Self {
        moment: Vector3::new(0.0, 0.0, 0.0),
        force: Vector3::new(0.0, 0.0, 0.0),
    };

    /// Sum.
    #[inline]
    #[must_use]
    pub fn add(&self, f: &Self) -> Self {
        Self {
            moment: self.moment + f.moment,
            force: self.force + f.force,
        }
    }

    /// Difference.
    #[inline]
    #[must_use]
    pub fn sub(&self, f: &Self) -> Self {
        Self {
            moment: self.moment - f.moment,
            force: self.force - f.force,
        }
    }

    /// From a 6-vector (moment first).
    #[inline]
    #[must_use]
    pub fn from_vector(v: &Vector6<f64>) -> Self {
        Self {
            moment: Vector3::new(v[0], v[1], v[2]),
            force: Vector3::new(v[3], v[4], v[5]),
        }
    }
}

/// A rigid-body (or composite) spatial inertia about the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass m, kg.
    pub mass: f64,
    /// First moment h = m·c, kg·m.
    pub first_moment: Vector3<f64>,
    /// Rotational inertia about the origin Ī_O = I_c − m[c]ₓ², kg·m².
    pub rotational: Matrix3<f64>,
}

impl Inertia {
    /// Zero inertia.
    pub const ZERO: Self = Self {
        mass: 0.0,
        first_moment: Vector3::new(0.0, 0.0, 0.0),
        rotational: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// A body of mass `m` with COM `c` and rotational inertia `i_c` about the COM (all in the
    /// common frame).
    ///
    /// Ī_O = I_c − m[c]ₓ² = I_c + m(|c|² 1 − c cᵀ), by [c]ₓ² = c cᵀ − |c|² 1.
    #[inline]
    #[must_use]
    pub fn from_com(m: f64, c: &Vector3<f64>, i_c: &Matrix3<f64>) -> Self {
        let h = c * m;
        let d = h.dot(c);
        let (xy, xz, yz) = (h.x * c.y, h.x * c.z, h.y * c.z);
        let shift = Matrix3::new(
            d - h.x * c.x,
            -xy,
            -xz,
            -xy,
            d - h.y * c.y,
            -yz,
            -xz,
            -yz,
            d - h.z * c.z,
        );
        Self {
            mass: m,
            first_moment: h,
            rotational: i_c + shift,
        }
    }

    /// I·v (momentum of the body moving with `v`).
    #[inline]
    #[must_use]
    pub fn apply(&self, v: &Motion) -> Force {
        Force {
            moment: self.rotational * v.angular + self.first_moment.cross(&v.linear),
            force: v.linear * self.mass - self.first_moment.cross(&v.angular),
        }
    }

    /// Sum of two inertias (composite body).
    #[inline]
    #[must_use]
    pub fn add(&self, o: &Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }

    /// The 6×6 matrix I·crm(v), whose sums over a subtree give the velocity-product aggregates
    /// of the ZMP derivatives: with H = [h]ₓ, W = [ω]ₓ, V = [v_O]ₓ,
    /// I·crm(v) = [[Ī_O W + H V, H W], [−H W + m V, m W]].
    #[inline]
    #[must_use]
    pub fn times_cross(&self, v: &Motion) -> Matrix6<f64> {
        let h = skew(&self.first_moment);
        let w = skew(&v.angular);
        let vv = skew(&v.linear);
        let hw = h * w;
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(self.rotational * w + h * vv));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&hw);
        out.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(vv * self.mass - hw));
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&(w * self.mass));
        out
    }

    /// The symmetric part S = I·crm(v) + (I·crm(v))ᵀ of [`Inertia::times_cross`] in compressed
    /// form ([`VelocityProduct`]): with M = Ī_O W + H V,
    /// S = [[M + Mᵀ, [s]ₓ], [−[s]ₓ, 0]], s = h × ω − m v_O
    /// (the off-diagonal blocks are HW − WH − mV = [h × ω]ₓ − m[v_O]ₓ and its transpose, and the
    /// lower-right blocks mW + (mW)ᵀ cancel).
    ///
    /// In closed form, with Ī_O symmetric and W skew: Ī_O W + (Ī_O W)ᵀ = Ī_O W − W Ī_O, and by
    /// [a]ₓ[b]ₓ = b aᵀ − (a·b) 1, H V + (H V)ᵀ = v_O hᵀ + h v_Oᵀ − 2 (h·v_O) 1.
    #[inline]
    #[must_use]
    pub fn velocity_product(&self, v: &Motion) -> VelocityProduct {
        let (i, w, h, u) = (&self.rotational, &v.angular, &self.first_moment, &v.linear);
        // Column k of Ī_O W is Ī_O (ω × e_k): (Ī_O W)_{i·} = (Ī_{i1} ω_z − Ī_{i2} ω_y,
        // Ī_{i2} ω_x − Ī_{i0} ω_z, Ī_{i0} ω_y − Ī_{i1} ω_x).
        let iw = |r: usize| {
            (
                i[(r, 1)] * w.z - i[(r, 2)] * w.y,
                i[(r, 2)] * w.x - i[(r, 0)] * w.z,
                i[(r, 0)] * w.y - i[(r, 1)] * w.x,
            )
        };
        let (m00, m01, m02) = iw(0);
        let (m10, m11, m12) = iw(1);
        let (m20, m21, m22) = iw(2);
        let hv2 = 2.0 * h.dot(u);
        let a01 = m01 + m10 + u.x * h.y + h.x * u.y;
        let a02 = m02 + m20 + u.x * h.z + h.x * u.z;
        let a12 = m12 + m21 + u.y * h.z + h.y * u.z;
        VelocityProduct {
            symmetric: Matrix3::new(
                2.0 * (m00 + u.x * h.x) - hv2,
                a01,
                a02,
                a01,
                2.0 * (m11 + u.y * h.y) - hv2,
                a12,
                a02,
                a12,
                2.0 * (m22 + u.z * h.z) - hv2,
            ),
            skew: h.cross(w) - u * self.mass,
        }
    }

    /// The 6×6 matrix form [[Ī_O, H], [−H, m·1]].
    #[inline]
    #[must_use]
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let h = skew(&self.first_moment);
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotational);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&h);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-h));
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(Matrix3::identity() * self.mass));
        out
    }
}

/// S = [[A, [s]ₓ], [−[s]ₓ, 0]] with A symmetric: the form of I·crm(v) + (I·crm(v))ᵀ
/// ([`Inertia::velocity_product`]) and of its sums over a subtree, 9 numbers instead of 36.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityProduct {
    /// The symmetric upper-left block A.
    pub symmetric: Matrix3<f64>,
    /// The vector s of the off-diagonal blocks.
    pub skew: Vector3<f64>,
}

impl VelocityProduct {
    /// Zero.
    pub const ZERO: Self = Self {
        symmetric: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        skew: Vector3::new(0.0, 0.0, 0.0),
    };

    /// Sum.
    #[inline]
    #[must_use]
    pub fn add(&self, o: &Self) -> Self {
        Self {
            symmetric: self.symmetric + o.symmetric,
            skew: self.skew + o.skew,
        }
    }

    /// S·x as a force: (A x_ω + s × x_v; x_ω × s).
    #[inline]
    #[must_use]
    pub fn apply(&self, x: &Motion) -> Force {
        Force {
            moment: self.symmetric * x.angular + self.skew.cross(&x.linear),
            force: x.angular.cross(&self.skew),
        }
    }

    /// The linear map x ↦ x ×* h − S x for a momentum h = (h_n; h_f), in closed form
    /// ([`MomentumTerms`]): (−(A + [h_n]ₓ) x_ω − (s + h_f) × x_v; (s − h_f) × x_ω).
    #[inline]
    #[must_use]
    pub fn momentum_terms(&self, h: &Force) -> MomentumTerms {
        MomentumTerms {
            angular: -(self.symmetric + skew(&h.moment)),
            plus: self.skew + h.force,
            minus: self.skew - h.force,
        }
    }

    /// The 6×6 matrix S.
    #[inline]
    #[must_use]
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let s = skew(&self.skew);
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.symmetric);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&s);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-s));
        out
    }
}

/// x ↦ x ×* h − S x for a [`VelocityProduct`] S = [[A, [s]ₓ], [−[s]ₓ, 0]] and a momentum h
/// ([`VelocityProduct::momentum_terms`]): the terms of the ZMP derivatives that are linear in
/// the subtree's momentum and velocity product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MomentumTerms {
    /// −(A + [h_n]ₓ).
    pub angular: Matrix3<f64>,
    /// s + h_f.
    pub plus: Vector3<f64>,
    /// s − h_f.
    pub minus: Vector3<f64>,
}

impl MomentumTerms {
    /// x ×* h − S x.
    #[inline]
    #[must_use]
    pub fn apply(&self, x: &Motion) -> Force {
        Force {
            moment: self.angular * x.angular - self.plus.cross(&x.linear),
            force: self.minus.cross(&x.angular),
        }
    }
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

    fn m(a: [f64; 6]) -> Motion {
        Motion {
            angular: Vector3::new(a[0], a[1], a[2]),
            linear: Vector3::new(a[3], a[4], a[5]),
        }
    }

    #[test]
    fn cross_products_match_their_matrices() {
        let v = m([0.3, -1.2, 0.5, 2.0, 0.1, -0.7]);
        let u = m([1.1, 0.4, -0.2, -0.5, 0.9, 0.3]);
        let c = v.cross(&u).to_vector();
        assert!((c - v.cross_matrix() * u.to_vector()).norm() < 1e-15);
        // crf(v) = −crm(v)ᵀ
        let f = Force::from_vector(&Vector6::new(0.2, -0.1, 0.4, 1.0, -2.0, 0.5));
        let cf = v.cross_force(&f);
        let expected = -v.cross_matrix().transpose() * Vector6::new(0.2, -0.1, 0.4, 1.0, -2.0, 0.5);
        assert!(
            (Vector6::new(
                cf.moment.x,
                cf.moment.y,
                cf.moment.z,
                cf.force.x,
                cf.force.y,
                cf.force.z
            ) - expected)
                .norm()
                < 1e-15
        );
    }

    #[test]
    fn inertia_forms_agree() {
        let i = Inertia::from_com(
            0.4,
            &Vector3::new(0.01, -0.02, -0.05),
            &Matrix3::new(5e-4, 2e-6, 5e-5, 2e-6, 4.6e-4, -8e-6, 5e-5, -8e-6, 3e-4),
        );
        // the closed form of the parallel-axis shift
        let (c, i_c) = (
            Vector3::new(0.01, -0.02, -0.05),
            Matrix3::new(5e-4, 2e-6, 5e-5, 2e-6, 4.6e-4, -8e-6, 5e-5, -8e-6, 3e-4),
        );
        assert!((i.rotational - (i_c - skew(&c) * skew(&c) * 0.4)).norm() < 1e-18);
        let v = m([0.3, -1.2, 0.5, 2.0, 0.1, -0.7]);
        let f = i.apply(&v);
        let mv = i.to_matrix() * v.to_vector();
        assert!(
            (Vector6::new(
                f.moment.x, f.moment.y, f.moment.z, f.force.x, f.force.y, f.force.z
            ) - mv)
                .norm()
                < 1e-15
        );
        assert!((i.to_matrix() - i.to_matrix().transpose()).norm() < 1e-18);
        let tc = i.times_cross(&v);
        assert!((tc - i.to_matrix() * v.cross_matrix()).norm() < 1e-15);
        // the compressed symmetric part
        let vp = i.velocity_product(&v);
        assert!((vp.to_matrix() - (tc + tc.transpose())).norm() < 1e-15);
        let x = m([0.7, 0.2, -0.4, 0.1, -1.5, 0.8]);
        // the closed-form momentum terms x ×* h − S x
        let h = Force::from_vector(&Vector6::new(0.2, -0.1, 0.4, 1.0, -2.0, 0.5));
        let direct = x.cross_force(&h).sub(&vp.apply(&x));
        let closed = vp.momentum_terms(&h).apply(&x);
        assert!((direct.moment - closed.moment).norm() < 1e-15);
        assert!((direct.force - closed.force).norm() < 1e-15);
        let a = vp.apply(&x);
        let e = vp.to_matrix() * x.to_vector();
        assert!(
            (Vector6::new(
                a.moment.x, a.moment.y, a.moment.z, a.force.x, a.force.y, a.force.z
            ) - e)
                .norm()
                < 1e-15
        );
    }
}
