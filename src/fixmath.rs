//! Integer primitives of the tiers' per-point paths: no floating point, no panics, no wrapping.
//!
//! Every function here is total over its argument types; shifts saturate or flush instead of
//! overflowing, and nothing divides: quotients come from a table-seeded Newton reciprocal.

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

/// ⌊2^63 / d⌋ for d in [2^31, 2^32), exactly, without dividing: a 256-entry seed (9 bits),
/// two Newton steps (about 2^-30 relative) and a final correction to the exact floor.
fn reciprocal(d: u64) -> u64 {
    let mut y = (RECIPROCAL_SEED[((d >> 23) & 0xff) as usize] as u64) << 16;
    for _ in 0..2 {
        // y ← y·(2 − d·y / 2^63); d·y stays within 2^63 ± 2^55, so e fits comfortably.
        let e = (1i64 << 62) - ((d * y) >> 1) as i64;
        y = (y as i64 + ((y as i64 * (e >> 30)) >> 32)) as u64;
    }
    // Newton lands within one or two units; a fixed number of steps (not a loop to a fixed
    // point, which the compiler would turn back into a division) corrects it, as the
    // exhaustive test shows.
    for _ in 0..2 {
        if d * y > 1 << 63 {
            y -= 1;
        }
        if d * (y + 1) <= 1 << 63 {
            y += 1;
        }
    }
    y
}

/// 2^63 / d at the middle of each of the 256 intervals of d in [2^31, 2^32), in units of 2^16.
const RECIPROCAL_SEED: [u16; 256] = {
    let mut table = [0u16; 256];
    let mut i = 0;
    while i < 256 {
        let mid = (1u64 << 31) + ((i as u64) << 23) + (1 << 22);
        table[i] = (((1u64 << 63) / mid) >> 16) as u16;
        i += 1;
    }
    table
};

/// num · 2^frac / den for 0 ≤ num ≤ den, den > 0, frac ≤ 30, within 1 + 2^(frac − 30) units of
/// the exact quotient: normalised operands and [`reciprocal`], no division. Non-decreasing in
/// `num` and non-increasing in `den`.
pub(crate) fn quotient(num: u64, den: u64, frac: u32) -> u64 {
    let s = den.leading_zeros();
    let d = (den << s) >> 32;
    let n = (num << s) >> 32;
    // n ≤ d and d·⌊2^63/d⌋ ≤ 2^63, so the product cannot overflow.
    (n * reciprocal(d.max(1 << 31))) >> (63 - frac)
}

/// atan2(y, x) for x > 0, y ≥ 0, in Q`frac` radians, folded through
/// π/2 − atan(x/y) so the polynomial only sees [0, 1]. `half_pi` is π/2 in Q`frac`.
pub(crate) fn atan2_first_quadrant(y: u64, x: u64, coeffs: &[i64], frac: u32, half_pi: i64) -> i64 {
    if y <= x {
        atan_unit(quotient(y, x.max(1), frac) as i64, coeffs, frac)
    } else {
        half_pi - atan_unit(quotient(x, y, frac) as i64, coeffs, frac)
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

    /// Every 16-bit prefix of the divisor (and both ends of each): the reciprocal is exact.
    #[test]
    fn reciprocal_is_exact() {
        for k in 0..1u64 << 16 {
            let base = (1u64 << 31) + (k << 15);
            for d in [base, base + 1, base + (1 << 14), base + (1 << 15) - 1] {
                assert_eq!(reciprocal(d), ((1u128 << 63) / d as u128) as u64, "{d}");
            }
        }
    }

    #[test]
    fn quotient_is_close_and_monotone() {
        let cases = (1..2000u64)
            .chain((0..64).map(|e| 1 << e))
            .chain([u64::MAX, u64::MAX / 3]);
        for den in cases {
            for num in [0, 1, den / 3, den / 2, den - 1, den]
                .into_iter()
                .filter(|&n| n <= den)
            {
                for frac in [15, 30] {
                    let exact = ((num as u128) << frac) / den as u128;
                    let got = quotient(num, den, frac) as u128;
                    let slack = 1 + (1u128 << frac >> 30);
                    assert!(
                        got + slack >= exact && got <= exact + slack,
                        "{num}/{den} at {frac}"
                    );
                }
            }
            if den > 1 {
                assert!(quotient(den - 1, den, 30) <= quotient(den - 1, den - 1, 30));
                assert!(quotient(den / 2, den, 30) <= quotient(den / 2, den - 1, 30));
            }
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
