//! Per-light factors of unknown magnitude as a mantissa and a power of two.

use super::mul::mul_wide;
use super::shift::shift_saturating;
use crate::math;

/// A non-negative real as `mant · 2^exp`, with `mant < 2^32` (0 for zero).
///
/// Per-light factors whose magnitude is unknown until compile time (attenuation coefficients,
/// 1 / penumbra) are stored this way so that every per-point product fits in 64 bits; a 32-bit
/// kernel keeps them to 16 significant bits ([`rounded`](Self::rounded)), so that their product
/// with a 16-bit operand is one 32-bit multiply.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scaled {
    pub mant: u32,
    pub exp: i32,
}

impl Scaled {
    /// Rounds finite `x ≥ 0` to 32 significant bits.
    pub const fn from_f64(x: f64) -> Scaled {
        if x.is_nan() || x <= 0.0 {
            return Scaled { mant: 0, exp: 0 };
        }
        let e = math::exponent(x);
        let mant = math::round(math::ldexp(x, 31 - e)) as u64;
        if mant >> 32 != 0 {
            // Rounded up to 2^32.
            Scaled {
                mant: 1 << 31,
                exp: e - 30,
            }
        } else {
            Scaled {
                mant: mant as u32,
                exp: e - 31,
            }
        }
    }

    /// `self` rounded to `bits` (1 to 32) significant bits: `mant < 2^bits`; itself for 32.
    pub const fn rounded(self, bits: u32) -> Scaled {
        let k = 32 - bits;
        if k == 0 || self.mant == 0 {
            return self;
        }
        let mant = (self.mant as u64 + (1 << (k - 1))) >> k;
        if mant >> bits != 0 {
            // Rounded up to 2^bits.
            Scaled {
                mant: 1 << (bits - 1),
                exp: self.exp + k as i32 + 1,
            }
        } else {
            Scaled {
                mant: mant as u32,
                exp: self.exp + k as i32,
            }
        }
    }

    /// `self · x · 2^shift`, truncated, saturating at `cap`; `x < 2^32`.
    pub fn mul_shifted(self, x: u64, shift: i32, cap: u64) -> u64 {
        shift_saturating(mul_wide(self.mant, x as u32), self.exp + shift, cap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_round_trips() {
        for x in [1.0, 0.75, 1e6, 1e-6, 3.4e38, 1.0e-45, 0.1] {
            let s = Scaled::from_f64(x);
            let back = s.mant as f64 * libm::pow(2.0, s.exp as f64);
            assert!((back - x).abs() <= x * 2.4e-10, "{x}");
            assert!(s.mant >= 1 << 31);
            // To 16 bits: within half a unit of the 16th bit, below 2^16.
            let r = s.rounded(16);
            let back16 = r.mant as f64 * libm::pow(2.0, r.exp as f64);
            assert!((back16 - back).abs() <= back * libm::pow(2.0, -16.0), "{x}");
            assert!(r.mant < 1 << 16 && r.mant >= 1 << 15);
            assert_eq!(s.rounded(32), s);
        }
        assert_eq!(Scaled::from_f64(0.0).mant, 0);
        assert_eq!(
            Scaled::from_f64(0.0).rounded(16),
            Scaled { mant: 0, exp: 0 }
        );
        // 2^32 − 1 rounds up to 2^16 in 16 bits, held as 2^15 one exponent up.
        let top = Scaled {
            mant: u32::MAX,
            exp: -32,
        };
        assert_eq!(
            top.rounded(16),
            Scaled {
                mant: 1 << 15,
                exp: -15
            }
        );
    }
}
