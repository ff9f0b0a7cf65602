//! Elementary functions tuned for the engine's inner loops, and platform-independent ones.
//!
//! **Same bits everywhere.** `f64::exp`, `atan2` and the like call the platform's C library on
//! native targets (glibc here) and a port of musl's libm on wasm32; their last bits may differ,
//! and a simulation then diverges. The functions below ([`exp`], [`ln`], [`atan2`], [`acos`],
//! [`asin`], [`hypot`], [`rpy`]) use the `libm` crate — that port of musl's libm — on every
//! target, so that a kick gives the same bits natively and in the browser (within 1 ulp of the
//! exact values). `sqrt`, the arithmetic operators and `mul_add` are correctly rounded
//! everywhere and need no wrapper.

use std::f64::consts::FRAC_2_PI;

/// π/2 split into three parts (33 + 33 significant bits and the rest), so that k·P1 and k·P2 are
/// exact for |k| < 2²⁰ and the reduction x − k·π/2 loses nothing (Cody & Waite 1980). Computed
/// with 300-bit arithmetic: P1 + P2 + P3 − π/2 ≈ 1e−37.
const P1: f64 = 1.570_796_326_734_125_6;
const P2: f64 = 6.077_100_506_303_966e-11;
const P3: f64 = 2.022_266_248_795_950_6e-21;

/// 1.5·2⁵²: for |y| < 2⁵¹, (y + M) − M is y rounded to the nearest integer.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

/// (sin x, cos x) of one argument; see [`sin_cos_reduced`] for the method and accuracy.
/// Arguments with |x| ≥ 10⁵ or non-finite ones use `f64::sin_cos`.
#[must_use]
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < 1e5) {
        return libm::sincos(x);
    }
    sin_cos_reduced(x)
}

/// eˣ, the same on every target (module documentation).
#[must_use]
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// ln x, the same on every target.
#[must_use]
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// atan2(y, x) in (−π, π], the same on every target.
#[must_use]
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// arccos x in [0, π], the same on every target.
#[must_use]
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// arcsin x in [−π/2, π/2], the same on every target.
#[must_use]
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// √(x² + y²) without overflow, the same on every target.
#[must_use]
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// Roll, pitch, yaw of a rotation R = R_z(yaw)·R_y(pitch)·R_x(roll) (z-y-x Euler angles, the
/// convention of nalgebra's `euler_angles`), the same on every target: pitch = −asin r₂₀,
/// roll = atan2(r₂₁, r₂₂), yaw = atan2(r₁₀, r₀₀); at the gimbal lock (|r₂₀| = 1) yaw = 0 and
/// roll = atan2(∓r₀₁, ∓r₀₂).
#[must_use]
pub fn rpy(r: &nalgebra::Rotation3<f64>) -> nalgebra::Vector3<f64> {
    let m = r.matrix();
    let s = m[(2, 0)];
    if s.abs() < 1.0 - 1e-12 {
        nalgebra::Vector3::new(
            atan2(m[(2, 1)], m[(2, 2)]),
            -asin(s),
            atan2(m[(1, 0)], m[(0, 0)]),
        )
    } else if s <= 0.0 {
        nalgebra::Vector3::new(
            atan2(m[(0, 1)], m[(0, 2)]),
            std::f64::consts::FRAC_PI_2,
            0.0,
        )
    } else {
        nalgebra::Vector3::new(
            atan2(-m[(0, 1)], -m[(0, 2)]),
            -std::f64::consts::FRAC_PI_2,
            0.0,
        )
    }
}

/// (sin xᵢ, cos xᵢ) of every element, into `sin` and `cos`: the branch-free kernel
/// [`sin_cos_reduced`] over the whole array (which the compiler can vectorise), then
/// `f64::sin_cos` for the rare elements with |x| ≥ 10⁵ or non-finite ones.
#[inline]
pub fn sin_cos_array<const N: usize>(x: &[f64; N], sin: &mut [f64; N], cos: &mut [f64; N]) {
    for i in 0..N {
        (sin[i], cos[i]) = sin_cos_reduced(x[i]);
    }
    for i in 0..N {
        if !(x[i].abs() < 1e5) {
            (sin[i], cos[i]) = libm::sincos(x[i]);
        }
    }
}

/// (sin x, cos x) for |x| < 10⁵ (all joint angles), without branches: x = kπ/2 + r with
/// |r| ≤ π/4 by the three-part reduction above, then the Taylor polynomials
/// sin r = Σ_{n=0}^{7} (−1)ⁿ r^{2n+1}/(2n+1)!, cos r = Σ_{n=0}^{8} (−1)ⁿ r^{2n}/(2n)!
/// (truncation below 7e−17 and 2e−18 on |r| ≤ π/4) evaluated by Horner's rule, and the quadrant
/// n = k mod 4: sin x = (n odd ? cos r : sin r)·(n ∈ {2,3} ? −1 : 1),
/// cos x = (n odd ? sin r : cos r)·(n ∈ {1,2} ? −1 : 1). Within 2 ulp of the correctly rounded
/// values (tested against `f64::sin_cos`). Meaningless for larger arguments.
#[inline]
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    // k = nearest integer to 2x/π: adding 1.5·2⁵² rounds to an integer in floating point (ties to
    // even), which baseline x86-64 (no SSE4.1 `roundsd`) would otherwise do with a library call;
    // the low bits of the sum's mantissa are then k mod 4 (two's complement, as 2⁵¹ ≡ 0 mod 4).
    let shifted = x * FRAC_2_PI + ROUND_MAGIC;
    let k = shifted - ROUND_MAGIC;
    let n = shifted.to_bits();
    let r = ((x - k * P1) - k * P2) - k * P3;
    let r2 = r * r;
    let s = r + r
        * r2
        * (-1.0 / 6.0
            + r2 * (1.0 / 120.0
                + r2 * (-1.0 / 5_040.0
                    + r2 * (1.0 / 362_880.0
                        + r2 * (-1.0 / 39_916_800.0
                            + r2 * (1.0 / 6_227_020_800.0 + r2 * (-1.0 / 1_307_674_368_000.0)))))));
    let c = 1.0 - 0.5 * r2
        + r2 * r2
            * (1.0 / 24.0
                + r2 * (-1.0 / 720.0
                    + r2 * (1.0 / 40_320.0
                        + r2 * (-1.0 / 3_628_800.0
                            + r2 * (1.0 / 479_001_600.0
                                + r2 * (-1.0 / 87_178_291_200.0
                                    + r2 * (1.0 / 20_922_789_888_000.0)))))));
    // Bit masks: swap the two when n is odd; flip the sign bit of sin when n & 2, of cos when
    // (n + 1) & 2.
    let swap = 0u64.wrapping_sub(n & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let sin = (cb & swap) | (sb & !swap);
    let cos = (sb & swap) | (cb & !swap);
    let sin_sign = (n & 2) << 62;
    let cos_sign = (n.wrapping_add(1) & 2) << 62;
    (
        f64::from_bits(sin ^ sin_sign),
        f64::from_bits(cos ^ cos_sign),
    )
}

/// x rounded to the nearest integer, halfway cases away from zero: the same value as
/// `f64::round`, which baseline x86-64 (no SSE4.1 `roundsd`) computes with a library call. Here
/// t = trunc x by the integer conversion, f = x − t (exact), and t ± 1 when |f| ≥ ½. For
/// |x| ≥ 2⁵² (already integers) and non-finite x it returns `f64::round(x)`.
#[must_use]
#[inline]
pub fn round(x: f64) -> f64 {
    if !(x.abs() < 4_503_599_627_370_496.0) {
        return x.round();
    }
    // |x| < 2⁵², so the conversion is exact truncation.
    #[allow(clippy::cast_possible_truncation, clippy::cast_precision_loss)]
    let t = (x as i64) as f64;
    let f = x - t;
    if f >= 0.5 {
        t + 1.0
    } else if f <= -0.5 {
        t - 1.0
    } else {
        // keeps the sign of zero, as f64::round does (−0.3 → −0)
        t.copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_agrees_with_the_standard_library() {
        let mut cases = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            0.499_999_999_999_999_94,
            -0.3,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
        ];
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        for _ in 0..100_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            #[allow(clippy::cast_precision_loss)]
            let u = (state >> 11) as f64 / 9_007_199_254_740_992.0;
            cases.push((u - 0.5) * 2e4);
        }
        for x in cases {
            assert_eq!(round(x).to_bits(), x.round().to_bits(), "{x}");
        }
        assert!(round(f64::NAN).is_nan());
    }

    #[test]
    fn sin_cos_is_within_two_ulp() {
        let mut worst = 0.0f64;
        let n = 200_000;
        for i in 0..=n {
            let x = -10.0 + 20.0 * f64::from(i) / f64::from(n);
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            let ulp = f64::EPSILON; // values are within [−1, 1]
            worst = worst.max((s - es).abs() / ulp).max((c - ec).abs() / ulp);
        }
        assert!(worst <= 2.0, "{worst} ulp");
        for x in [
            0.0,
            -0.0,
            1e-300,
            std::f64::consts::FRAC_PI_4,
            1e6,
            f64::INFINITY,
        ] {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            assert!((s - es).abs() <= 2.0 * f64::EPSILON || (s.is_nan() && es.is_nan()));
            assert!((c - ec).abs() <= 2.0 * f64::EPSILON || (c.is_nan() && ec.is_nan()));
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
    }

    #[test]
    fn the_array_form_agrees_with_the_scalar_one() {
        let x = [
            0.3,
            -2.0,
            1e6,
            f64::NAN,
            7.9,
            -1e-8,
            std::f64::consts::PI,
            1e5,
        ];
        let (mut s, mut c) = ([0.0; 8], [0.0; 8]);
        sin_cos_array(&x, &mut s, &mut c);
        for i in 0..x.len() {
            let (es, ec) = sin_cos(x[i]);
            assert!(
                s[i].to_bits() == es.to_bits() && c[i].to_bits() == ec.to_bits(),
                "{}",
                x[i]
            );
        }
    }
}
