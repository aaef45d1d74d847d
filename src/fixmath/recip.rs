//! Reciprocals and quotients without a division: table seeds, Newton steps and a fixed number
//! of corrections to the exact floor (a hardware divide where the target has one).

use super::mul::mul_33;
use super::shift::{bit_length, bit_length64};
use super::DIVIDE;

/// ⌊2^63 / d⌋ for d in [2^31, 2^32), exactly, without dividing: a 256-entry seed (9 bits),
/// two Newton steps (about 2^-30 relative) and a final correction to the exact floor.
fn reciprocal(d: u64) -> u64 {
    let d = d as u32;
    let mut y = (RECIPROCAL_SEED[((d >> 23) & 0xff) as usize] as u64) << 16;
    for _ in 0..2 {
        // y ← y·(2 − d·y / 2^63); d·y stays within 2^63 ± 2^55, so e fits comfortably.
        let e = (1i64 << 62) - (mul_33(d, y) >> 1) as i64;
        let step = mul_33((e >> 30).unsigned_abs() as u32, y) >> 32;
        y = if e < 0 { y - step } else { y + step };
    }
    // Newton lands within one or two units; a fixed number of steps (not a loop to a fixed
    // point, which the compiler would turn back into a division) corrects it, as the
    // exhaustive test shows.
    for _ in 0..2 {
        if mul_33(d, y) > 1 << 63 {
            y -= 1;
        }
        if mul_33(d, y + 1) <= 1 << 63 {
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
    let s = 64 - bit_length64(den);
    let d = (den << s) >> 32;
    let n = (num << s) >> 32;
    // n ≤ d and d·⌊2^63/d⌋ ≤ 2^63, so the product cannot overflow.
    mul_33(n as u32, reciprocal(d.max(1 << 31))) >> (63 - frac)
}

/// ⌊2^31 / d⌋ for d in [2^15, 2^16), exactly: a 128-entry seed (8 bits), one Newton step in
/// 32-bit products, and a fixed number of corrections to the exact floor, as the exhaustive test
/// shows. Non-increasing in d.
#[inline(always)]
pub(crate) fn recip16(d: u32) -> u32 {
    if DIVIDE {
        // d ≥ 2^15, said so that no zero check (and panic path) is compiled in.
        (1 << 31) / d.max(1 << 15)
    } else {
        recip16_newton(d)
    }
}

/// [`recip16`] without a division, for ARMv6-M.
#[inline(always)]
fn recip16_newton(d: u32) -> u32 {
    const TWO31: u32 = 1 << 31;
    let r = RECIP16_SEED[((d >> 8) & 127) as usize] as u32;
    // |2^31 − d·r| ≤ 2^31 · 2^-8, so the correction term stays far below 2^32.
    let p = d * r;
    let mut r = if p <= TWO31 {
        r + ((r * ((TWO31 - p) >> 15)) >> 16)
    } else {
        r - ((r * ((p - TWO31) >> 15)) >> 16)
    };
    for _ in 0..2 {
        if d * r > TWO31 {
            r -= 1;
        }
        if d * (r + 1) <= TWO31 {
            r += 1;
        }
    }
    r
}

/// 2^31 / d at the middle of each of the 128 intervals of d in [2^15, 2^16).
const RECIP16_SEED: [u16; 128] = {
    let mut table = [0u16; 128];
    let mut i = 0;
    while i < 128 {
        let mid = (1u32 << 15) + ((i as u32) << 8) + (1 << 7);
        table[i] = ((1u32 << 31) / mid) as u16;
        i += 1;
    }
    table
};

/// ⌊2^31 / x⌋ truncated to 16 significant bits of x, for x in [2^15, 2^32): x / 2^16 in Q15 when
/// x is a Q16 value above 1. Non-increasing in x.
#[inline(always)]
pub(crate) fn recip_q15(x: u32) -> u32 {
    let j = bit_length(x) - 16;
    recip16(x >> j) >> j
}

#[cfg(test)]
mod tests {
    use super::*;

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

    /// Every divisor: the 16-bit reciprocal is the exact floor.
    #[test]
    fn recip16_is_exact() {
        for d in 1u32 << 15..1 << 16 {
            assert_eq!(recip16(d), (1u32 << 31) / d, "{d}");
            assert_eq!(recip16_newton(d), (1u32 << 31) / d, "{d}");
        }
    }

    #[test]
    fn q15_helpers() {
        // The reciprocal of a Q16 sum, non-increasing.
        let mut previous = u32::MAX;
        for x in (1u32 << 16..1 << 26).step_by(61) {
            let r = recip_q15(x);
            let exact = (1u64 << 31) as f64 / x as f64;
            assert!(
                r as f64 <= exact * (1.0 + 1.6e-5) + 1.0 && r as f64 >= exact - 1.0,
                "{x}"
            );
            assert!(r <= previous, "{x}");
            previous = r;
        }
    }
}
