//! One edge of the rooted tree (x_P = d + E x_C): its rotation E = R(a, τθ) and the joint's
//! contribution to the angular motion, as code specialised for the axis ([`EdgeFrame`]).

use nalgebra::{Matrix3, Vector3};

/// R(eᵢ, φ)·v for (sin φ, cos φ).
#[inline]
pub(super) fn rotate_axis(i: usize, (s, c): (f64, f64), v: &Vector3<f64>) -> Vector3<f64> {
    match i {
        0 => Vector3::new(v.x, c * v.y - s * v.z, s * v.y + c * v.z),
        1 => Vector3::new(c * v.x + s * v.z, v.y, c * v.z - s * v.x),
        _ => Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z),
    }
}

/// v × eᵢ.
#[inline]
pub(super) fn cross_axis(v: &Vector3<f64>, i: usize) -> Vector3<f64> {
    match i {
        0 => Vector3::new(0.0, v.z, -v.y),
        1 => Vector3::new(-v.z, 0.0, v.x),
        _ => Vector3::new(v.y, -v.x, 0.0),
    }
}

/// The rotation E = R(a, τθ) of one rooted-tree edge (x_P = d + E x_C) and the joint's
/// contribution to the angular motion, as code specialised for the axis: [`CoordinateFrame`] for
/// a ±eᵢ axis, [`GeneralFrame`] for any other.
pub(super) trait EdgeFrame {
    /// E v.
    fn apply(&self, v: &Vector3<f64>) -> Vector3<f64>;
    /// Eᵀ v.
    fn apply_transpose(&self, v: &Vector3<f64>) -> Vector3<f64>;
    /// R E, column by column: (R E) e_k = R (E e_k).
    fn right_multiply(&self, r: &Matrix3<f64>) -> Matrix3<f64>;
    /// R τ a (the joint axis in the frame of R, the parent's rotation).
    fn axis_in(&self, r: &Matrix3<f64>) -> Vector3<f64>;
    /// (ω_P + τ a θ̇, ω̇_P + τ a θ̈ + ω_P × τ a θ̇) in P's axes.
    fn add_joint_motion(
        &self,
        w: &Vector3<f64>,
        wd: &Vector3<f64>,
        qd: f64,
        qdd: f64,
    ) -> (Vector3<f64>, Vector3<f64>);
}

/// An edge about τ a = κ e_I: E turns the two other components by κθ.
pub(super) struct CoordinateFrame<const I: usize> {
    kappa: f64,
    /// sin κθ.
    s: f64,
    /// cos θ.
    c: f64,
}

impl<const I: usize> CoordinateFrame<I> {
    #[inline]
    pub(super) const fn new(kappa: f64, sin: f64, cos: f64) -> Self {
        Self {
            kappa,
            s: kappa * sin,
            c: cos,
        }
    }
}

impl<const I: usize> EdgeFrame for CoordinateFrame<I> {
    #[inline]
    fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        rotate_axis(I, (self.s, self.c), v)
    }

    #[inline]
    fn apply_transpose(&self, v: &Vector3<f64>) -> Vector3<f64> {
        rotate_axis(I, (-self.s, self.c), v)
    }

    #[inline]
    fn right_multiply(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        // E turns the plane of the two other axes (n, m) = (I + 1, I + 2) mod 3:
        // E e_n = c e_n + s e_m, E e_m = −s e_n + c e_m.
        let turn = |n: usize, m: usize| {
            let (rn, rm) = (r.column(n), r.column(m));
            (rn * self.c + rm * self.s, rm * self.c - rn * self.s)
        };
        match I {
            0 => {
                let (y, z) = turn(1, 2);
                Matrix3::from_columns(&[r.column(0).into_owned(), y, z])
            }
            1 => {
                let (z, x) = turn(2, 0);
                Matrix3::from_columns(&[x, r.column(1).into_owned(), z])
            }
            _ => {
                let (x, y) = turn(0, 1);
                Matrix3::from_columns(&[x, y, r.column(2).into_owned()])
            }
        }
    }

    #[inline]
    fn axis_in(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        r.column(I) * self.kappa
    }

    #[inline]
    fn add_joint_motion(
        &self,
        w: &Vector3<f64>,
        wd: &Vector3<f64>,
        qd: f64,
        qdd: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        // Only component I of τ a θ̇ = κ θ̇ e_I is non-zero.
        let r = self.kappa * qd;
        let mut w_c = *w;
        w_c[I] += r;
        let mut wd_c = wd + cross_axis(w, I) * r;
        wd_c[I] += self.kappa * qdd;
        (w_c, wd_c)
    }
}

/// An edge about any unit axis τ a (Rodrigues' formula for R(τa, θ) = R(a, τθ)).
pub(super) struct GeneralFrame {
    /// τ a.
    axis: Vector3<f64>,
    /// sin θ.
    s: f64,
    /// cos θ.
    c: f64,
}

impl GeneralFrame {
    #[inline]
    pub(super) const fn new(axis: Vector3<f64>, s: f64, c: f64) -> Self {
        Self { axis, s, c }
    }
}

impl EdgeFrame for GeneralFrame {
    #[inline]
    fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let a = &self.axis;
        v * self.c + a.cross(v) * self.s + a * (a.dot(v) * (1.0 - self.c))
    }

    #[inline]
    fn apply_transpose(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let a = &self.axis;
        v * self.c - a.cross(v) * self.s + a * (a.dot(v) * (1.0 - self.c))
    }

    #[inline]
    fn right_multiply(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        r * Matrix3::from_columns(&[
            self.apply(&Vector3::x()),
            self.apply(&Vector3::y()),
            self.apply(&Vector3::z()),
        ])
    }

    #[inline]
    fn axis_in(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        r * self.axis
    }

    #[inline]
    fn add_joint_motion(
        &self,
        w: &Vector3<f64>,
        wd: &Vector3<f64>,
        qd: f64,
        qdd: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let rel = self.axis * qd;
        (w + rel, wd + self.axis * qdd + w.cross(&rel))
    }
}
