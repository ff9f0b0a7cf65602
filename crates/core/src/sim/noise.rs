//! Seeded, deterministic noise: xoshiro256++ (Blackman & Vigna 2018) seeded by SplitMix64, and
//! standard normal variates by the Box–Muller transform. No dependency, identical on every target.

/// A deterministic random-number generator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Noise {
    s: [u64; 4],
    spare: Option<u64>,
}

fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Noise {
    /// A generator from `seed` (any value, 0 included).
    #[must_use]
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        Self {
            s: [
                splitmix64(&mut x),
                splitmix64(&mut x),
                splitmix64(&mut x),
                splitmix64(&mut x),
            ],
            spare: None,
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        #[allow(clippy::cast_precision_loss)]
        let v = (self.next_u64() >> 11) as f64;
        v * (1.0 / 9_007_199_254_740_992.0)
    }

    /// A standard normal variate (Box–Muller; the second value of each pair is kept).
    pub fn normal(&mut self) -> f64 {
        if let Some(bits) = self.spare.take() {
            return f64::from_bits(bits);
        }
        let u = 1.0 - self.uniform(); // (0, 1]
        let v = self.uniform();
        let r = (-2.0 * crate::math::ln(u)).sqrt();
        let (s, c) = crate::math::sin_cos(std::f64::consts::TAU * v);
        self.spare = Some((r * s).to_bits());
        r * c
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

    #[test]
    fn deterministic_and_standard_normal() {
        let mut a = Noise::new(7);
        let mut b = Noise::new(7);
        for _ in 0..10 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        let mut n = Noise::new(1);
        let samples: Vec<f64> = (0..200_000).map(|_| n.normal()).collect();
        #[allow(clippy::cast_precision_loss)]
        let len = samples.len() as f64;
        let mean = samples.iter().sum::<f64>() / len;
        let var = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / len;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.01, "{var}");
        let within = samples.iter().filter(|x| x.abs() < 1.0).count();
        #[allow(clippy::cast_precision_loss)]
        let frac = within as f64 / len;
        assert!((frac - 0.6827).abs() < 0.005, "{frac}");
    }
}
