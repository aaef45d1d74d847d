//! Odd series t·P(t²) for the arc functions (the ramp's angle), in Q30 for the wide width and
//! in 32-bit Q15 for the narrow one.

use super::mul::mul_wide_signed;

/// Fraction bits of an odd series' coefficients and of its evaluation.
pub(crate) const SERIES_BITS: u32 = 30;

/// t·P(t²) for t in [0, 2^frac] (that is [0, 1]) in Q`frac`, `frac` ≤ 30, with P's coefficients
/// `coeffs` in Q30 (lowest order first, their magnitudes summing below 2^31 so that every
/// partial sum fits an i32), evaluated in Q30 and rounded once: an arc function's odd series
/// (the ramp's angle), which never decreases as t grows where its coefficients make it so.
pub(crate) fn series(t: i64, coeffs: &[i64], frac: u32) -> i64 {
    let sh = SERIES_BITS - frac;
    // t ≤ 2^30.
    let t = (t << sh) as i32;
    let t2 = (mul_wide_signed(t, t) >> SERIES_BITS) as i32;
    let mut acc = 0i64;
    for &c in coeffs.iter().rev() {
        acc = (mul_wide_signed(acc as i32, t2) >> SERIES_BITS) + c;
    }
    let r = mul_wide_signed(acc as i32, t) >> SERIES_BITS;
    if sh == 0 {
        r
    } else {
        (r + (1 << (sh - 1))) >> sh
    }
}

/// The Q15 coefficients of an odd series t·P(t²) given in Q30 (its first four terms).
pub(crate) const fn series_q15(coeffs: &[i64]) -> [i32; 4] {
    let mut out = [0i32; 4];
    let mut i = 0;
    while i < 4 && i < coeffs.len() {
        out[i] = ((coeffs[i] + (1 << 14)) >> 15) as i32;
        i += 1;
    }
    out
}

/// t·P(t²) for t in [0, 2^15] (that is [0, 1]) in Q15, evaluated in 32-bit Q15 and rounded
/// once: P's coefficients in Q15 from [`series_q15`], each below 2^16.
#[inline(always)]
pub(crate) fn series15(t: u32, coeffs: &[i32; 4]) -> i32 {
    let t = t as i32;
    let t2 = (t * t) >> 15;
    let mut acc = coeffs[3];
    acc = ((acc * t2) >> 15) + coeffs[2];
    acc = ((acc * t2) >> 15) + coeffs[1];
    acc = ((acc * t2) >> 15) + coeffs[0];
    (acc * t + (1 << 14)) >> 15
}
