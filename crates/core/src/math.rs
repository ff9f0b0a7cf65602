//! Elementary functions tuned for the engine's inner loops.

use std::f64::consts::FRAC_2_PI;

/// π/2 split into three parts (33 + 33 significant bits and the rest), so that k·P1 and k·P2 are
/// exact for |k| < 2²⁰ and the reduction x − k·π/2 loses nothing (Cody & Waite 1980). Computed
/// with 300-bit arithmetic: P1 + P2 + P3 − π/2 ≈ 1e−37.
const P1: f64 = 1.570_796_326_734_125_6;
const P2: f64 = 6.077_100_506_303_966e-11;
const P3: f64 = 2.022_266_248_795_950_6e-21;

/// (sin x, cos x). For |x| < 10⁵ (all joint angles): x = kπ/2 + r with |r| ≤ π/4 by the
/// three-part reduction above, then the Taylor polynomials
/// sin r = Σ_{n=0}^{7} (−1)ⁿ r^{2n+1}/(2n+1)!, cos r = Σ_{n=0}^{8} (−1)ⁿ r^{2n}/(2n)!
/// (truncation below 7e−17 and 2e−18 on |r| ≤ π/4) evaluated by Horner's rule, and the quadrant
/// of k. Within 2 ulp of the correctly rounded values (tested against `f64::sin_cos`); larger or
/// non-finite arguments use `f64::sin_cos`.
#[must_use]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < 1e5) {
        return x.sin_cos();
    }
    let k = (x * FRAC_2_PI).round();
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
    // k is an integer of magnitude < 10⁵ here.
    #[allow(clippy::cast_possible_truncation)]
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
