//! Integer primitives of the tiers' per-point paths: no floating point, no panics, no wrapping.
//!
//! Every function here is total over its argument types; shifts saturate or flush instead of
//! overflowing, and the only division is by a value proven non-zero by its caller.

use crate::math;

/// A non-negative real as `mant · 2^exp`, with `mant < 2^32` (0 for zero).
///
/// Per-light factors whose magnitude is unknown until compile time (attenuation coefficients,
/// 1 / penumbra) are stored this way so that every per-point product fits in 64 bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Scaled {
    pub mant: u64,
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
            Scaled { mant, exp: e - 31 }
        }
    }

    /// `self · x · 2^shift`, truncated, saturating at `cap`; `x < 2^32`.
    pub fn mul_shifted(self, x: u64, shift: i32, cap: u64) -> u64 {
        shift_saturating(self.mant * x, self.exp + shift, cap)
    }
}

/// `x · 2^shift`, truncated toward zero, saturating at `cap` (for any shift).
pub(crate) fn shift_saturating(x: u64, shift: i32, cap: u64) -> u64 {
    if shift >= 0 {
        if shift >= 64 || x > cap >> shift {
            if x == 0 {
                0
            } else {
                cap
            }
        } else {
            x << shift
        }
    } else if shift <= -64 {
        0
    } else {
        (x >> -shift).min(cap)
    }
}

/// ⌊√n⌋, by the digit-by-digit method (no division).
pub(crate) fn isqrt(n: u64) -> u64 {
    let mut rest = n;
    let mut root = 0u64;
    let mut bit = 1u64 << (62 - (n.leading_zeros() & !1).min(62));
    while bit != 0 {
        if rest >= root + bit {
            rest -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    root
}

/// Fraction bits of the atan polynomial's coefficients and of its evaluation.
pub(crate) const ATAN_BITS: u32 = 30;

/// atan(t) for t in [0, 2^frac] (that is [0, 1]) in Q`frac`, `frac` ≤ 30, as t·P(t²) with
/// coefficients `coeffs` in Q30 (lowest order first), evaluated in Q30 and rounded once, so the
/// result never decreases as t grows.
pub(crate) fn atan_unit(t: i64, coeffs: &[i64], frac: u32) -> i64 {
    let sh = ATAN_BITS - frac;
    let t = t << sh;
    let t2 = (t * t) >> ATAN_BITS;
    let mut acc = 0i64;
    for &c in coeffs.iter().rev() {
        acc = ((acc * t2) >> ATAN_BITS) + c;
    }
    let r = (acc * t) >> ATAN_BITS;
    if sh == 0 {
        r
    } else {
        (r + (1 << (sh - 1))) >> sh
    }
}

/// atan2(y, x) for x > 0, y ≥ 0, both below 2^(63 − frac), in Q`frac` radians, folded through
/// π/2 − atan(x/y) so the polynomial only sees [0, 1]. `half_pi` is π/2 in Q`frac`.
pub(crate) fn atan2_first_quadrant(y: u64, x: u64, coeffs: &[i64], frac: u32, half_pi: i64) -> i64 {
    if y <= x {
        atan_unit(((y << frac) / x.max(1)) as i64, coeffs, frac)
    } else {
        half_pi - atan_unit(((x << frac) / y) as i64, coeffs, frac)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isqrt_is_floor_sqrt() {
        for n in (0..1u64 << 16).chain([u64::MAX, u64::MAX - 1, 1 << 62, (1 << 62) - 1]) {
            let r = isqrt(n);
            assert!(r * r <= n, "{n}");
            assert!((r + 1).checked_mul(r + 1).is_none_or(|s| s > n), "{n}");
        }
        let mut n = 1u64;
        while n < u64::MAX / 3 {
            for m in [n - 1, n, n + 1] {
                let r = isqrt(m);
                assert!(r * r <= m && (r + 1).checked_mul(r + 1).is_none_or(|s| s > m));
            }
            n = n * 3 + 7;
        }
    }

    #[test]
    fn shifts_saturate_and_flush() {
        assert_eq!(shift_saturating(3, 2, 100), 12);
        assert_eq!(shift_saturating(3, 6, 100), 100);
        assert_eq!(shift_saturating(0, 90, 100), 0);
        assert_eq!(shift_saturating(u64::MAX, -70, 100), 0);
        assert_eq!(shift_saturating(1000, -2, 100), 100);
        assert_eq!(shift_saturating(1, 63, u64::MAX), 1 << 63);
        assert_eq!(shift_saturating(2, 63, u64::MAX), u64::MAX);
    }

    #[test]
    fn scaled_round_trips() {
        for x in [1.0, 0.75, 1e6, 1e-6, 3.4e38, 1.0e-45, 0.1] {
            let s = Scaled::from_f64(x);
            let back = s.mant as f64 * libm::pow(2.0, s.exp as f64);
            assert!((back - x).abs() <= x * 2.4e-10, "{x}");
            assert!(s.mant < 1 << 32 && s.mant >= 1 << 31);
        }
        assert_eq!(Scaled::from_f64(0.0).mant, 0);
    }
}
