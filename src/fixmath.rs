//! Integer primitives of the tiers' per-point paths: no floating point, no panics, no wrapping.
//!
//! Every function here is total over its argument types; shifts saturate or flush instead of
//! overflowing, and nothing divides: quotients come from a table-seeded Newton reciprocal.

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

/// Whether the target is ARMv6-M (Cortex-M0/M0+), told apart from other Arm targets by its lack
/// of 32-bit atomics: it has no long multiply.
const ARMV6M: bool = cfg!(all(target_arch = "arm", not(target_has_atomic = "32")));

/// a·b, the full 64-bit product.
///
/// On ARMv6-M the compiler widens the operands and calls a 64 × 64-bit routine (`__aeabi_lmul`,
/// about 40 instructions with the call); [`mul_by_halves`] is about half that, inline. Elsewhere
/// the compiler's own (UMULL on ARMv7-M, MULHU on RV32M).
#[inline(always)]
pub(crate) const fn mul_wide(a: u32, b: u32) -> u64 {
    if ARMV6M {
        mul_by_halves(a, b)
    } else {
        a as u64 * b as u64
    }
}

/// a·b from four 16 × 16 → 32-bit products.
#[inline(always)]
const fn mul_by_halves(a: u32, b: u32) -> u64 {
    let (ah, al, bh, bl) = (a >> 16, a & 0xffff, b >> 16, b & 0xffff);
    let (lo, hi) = (al * bl, ah * bh);
    // The middle terms: the carry of their sum is worth 2^48.
    let (mid, carry) = (al * bh).overflowing_add(ah * bl);
    let (lo, carry_lo) = lo.overflowing_add(mid << 16);
    let hi = hi + (mid >> 16) + ((carry as u32) << 16) + carry_lo as u32;
    ((hi as u64) << 32) | lo as u64
}

/// a·b for signed operands, the full 64-bit product: on ARMv6-M by
/// [`mul_signed_by_halves`], elsewhere the compiler's (SMULL, MULH).
#[inline(always)]
pub(crate) const fn mul_wide_signed(a: i32, b: i32) -> i64 {
    if ARMV6M {
        mul_signed_by_halves(a, b)
    } else {
        a as i64 * b as i64
    }
}

/// a·b by [`mul_by_halves`] on the magnitudes.
#[inline(always)]
const fn mul_signed_by_halves(a: i32, b: i32) -> i64 {
    // |a·b| ≤ 2^62.
    let p = mul_by_halves(a.unsigned_abs(), b.unsigned_abs()) as i64;
    if (a ^ b) < 0 {
        -p
    } else {
        p
    }
}

/// `x · 2^shift`, truncated toward zero, saturating at `cap` (for any shift), in one width:
/// [`shift_saturating`] (u64) and, for the 32-bit kernel, [`shift_saturating32`] (u32).
macro_rules! shift_saturating {
    ($(#[$attr:meta])* $name:ident, $t:ty) => {
        $(#[$attr])*
        pub(crate) fn $name(x: $t, shift: i32, cap: $t) -> $t {
            if shift >= 0 {
                if shift >= <$t>::BITS as i32 || x > cap >> shift {
                    if x == 0 {
                        0
                    } else {
                        cap
                    }
                } else {
                    x << shift
                }
            } else if shift <= -(<$t>::BITS as i32) {
                0
            } else {
                (x >> -shift).min(cap)
            }
        }
    };
}

shift_saturating!(
    /// `x · 2^shift`, truncated toward zero, saturating at `cap` (for any shift).
    shift_saturating,
    u64
);
shift_saturating!(
    /// [`shift_saturating`] in 32 bits.
    #[inline(always)]
    shift_saturating32,
    u32
);

/// 1/√n for n in [1, 2^64) (0 is taken as 1) as `(r, s)`: 1/√n ≈ r · 2^(s − 63), r in
/// [2^31, 2^32), within 3e-8 relative, with no division and no loop: n is scaled
/// by 4^s into [2^62, 2^64),
/// 1/√ of its top 32 bits `a` read from [`rsqrt30`] (1.1e-4) and refined by one Newton step.
/// Out of line: [`sqrt64`] and the wide kernel share one copy.
#[inline(never)]
pub(crate) fn rsqrt64(n: u64) -> (u32, u32) {
    let n = n.max(1);
    let s = (64 - bit_length64(n)) / 2;
    let a = top_word(n, s);
    // 1/√a ≈ r·2^-31, r in [2^15, 2^16].
    let (r, _) = rsqrt30(a >> 2);
    // p = a·r² ≈ 2^62, from a·r (below 2^48) in two 32-bit pieces.
    let q = mul_wide(a, r);
    let p = ((((q >> 32) as u32 * r) as u64) << 32) + mul_wide(q as u32, r);
    // Newton: r·(3 − a·r²/2^62)/2 = r + r·e/2^63, e = 2^62 − p (|e| < 2^51), held as
    // 1/√a ≈ refined·2^-47 (from below: Newton's step for 1/√ never overshoots; a itself is
    // n's truncation, so 1/√n may be exceeded by 2^-31 relative).
    let e = ((1u64 << 62) as i64 - p as i64) >> 20;
    let refined = ((r as i64) << 16) + (mul_wide_signed(r as i32, e as i32) >> 27);
    // 1/√n = 2^s/√(a·2^32) up to a's truncation.
    (refined.min(u32::MAX as i64) as u32, s)
}

/// The top 32 bits of n·4^s for the s of [`rsqrt64`] (in [2^30, 2^32)).
#[inline(always)]
fn top_word(n: u64, s: u32) -> u32 {
    if 2 * s <= 32 {
        shr64(n, 32 - 2 * s)
    } else {
        (n as u32) << (2 * s - 32)
    }
}

/// √n for n < 2^64, truncated, within 3e-8 relative or one unit (whichever is larger): the top
/// 32 bits of n·4^s times [`rsqrt64`].
pub(crate) fn sqrt64(n: u64) -> u64 {
    if n == 0 {
        return 0;
    }
    let (r, s) = rsqrt64(n);
    // √(n·4^s) ≈ a·2^16/√a = a·r·2^-31, below 2^32.
    let root = (mul_wide(top_word(n, s), r) >> 31) as u32;
    (root >> s) as u64
}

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

/// a·b for b < 2^33 and a product below 2^64: [`mul_wide`] and one shifted add (no 64 × 64-bit
/// product, which the M0 takes from a library call). Out of line on ARMv6-M, where
/// [`reciprocal`]'s eight products would each inline four multiplies; a few instructions inline
/// elsewhere.
#[cfg_attr(all(target_arch = "arm", not(target_has_atomic = "32")), inline(never))]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_has_atomic = "32"))),
    inline(always)
)]
fn mul_33(a: u32, b: u64) -> u64 {
    let high = if b >> 32 != 0 { (a as u64) << 32 } else { 0 };
    mul_wide(a, b as u32) + high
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

/// Whether the target counts leading zeros in one instruction (`CLZ` on ARMv7-M and the hosts).
/// ARMv6-M and RV32IMC have none: there `leading_zeros` calls the library's `__clzsi2` (about
/// 35 instructions a call), so the per-point paths count bits with [`bit_length`] and
/// [`bit_length64`] only.
const CLZ: bool = cfg!(any(
    all(target_arch = "arm", target_has_atomic = "32"),
    target_arch = "x86_64",
    target_arch = "aarch64"
));

/// Whether the target divides in one instruction: everything but ARMv6-M (`UDIV` on ARMv7-M,
/// `DIVU` on RV32M, the hosts'), where a division is a library routine.
const DIVIDE: bool = !ARMV6M;

/// The number of significant bits of `x` (0 for 0): `CLZ` where the target has it, else
/// [`bit_length_search`].
#[inline(always)]
pub(crate) fn bit_length(x: u32) -> u32 {
    if CLZ {
        32 - x.leading_zeros()
    } else {
        bit_length_search(x)
    }
}

/// [`bit_length`] by a binary search and a nibble table.
#[inline(always)]
fn bit_length_search(x: u32) -> u32 {
    let (mut x, mut n) = (x, 0);
    if x >> 16 != 0 {
        x >>= 16;
        n += 16;
    }
    if x >> 8 != 0 {
        x >>= 8;
        n += 8;
    }
    if x >> 4 != 0 {
        x >>= 4;
        n += 4;
    }
    n + NIBBLE_BITS[(x & 15) as usize] as u32
}

/// The significant bits of each nibble.
const NIBBLE_BITS: [u8; 16] = [0, 1, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4];

/// The number of significant bits of `x` (0 for 0), on 32-bit halves.
#[inline(always)]
pub(crate) fn bit_length64(x: u64) -> u32 {
    let hi = (x >> 32) as u32;
    if hi != 0 {
        32 + bit_length(hi)
    } else {
        bit_length(x as u32)
    }
}

/// `m >> e` for `e < 64` when the result is below 2^32, on 32-bit halves (no 64-bit shift call).
#[inline(always)]
pub(crate) fn shr64(m: u64, e: u32) -> u32 {
    let (hi, lo) = ((m >> 32) as u32, m as u32);
    if e >= 32 {
        hi >> (e - 32)
    } else if e == 0 {
        lo
    } else {
        (lo >> e) | (hi << (32 - e))
    }
}

/// ⌊x·m / 2^16⌋ up to one unit (each partial product truncated), `m ≤ 2^16`: two 16×16 → 32-bit
/// products. Never exceeds x·m / 2^16, so it cannot overflow.
#[inline(always)]
pub(crate) fn mul_hi16(x: u32, m: u32) -> u32 {
    (x >> 16) * m + (((x & 0xffff) * m) >> 16)
}

/// √x for x > 0 as `(y, k)`: √x ≈ y · 2^-k with y in [2^15, 2^16], within 1.6e-4 relative and
/// never above √x. x is scaled by 4^k into [2^30, 2^32) and √ read from a 49-point table with
/// linear interpolation (chords of a concave function: below it). Non-decreasing in x, as a real
/// y · 2^-k.
#[inline(always)]
pub(crate) fn sqrt32(x: u32) -> (u32, u32) {
    let k = (32 - bit_length(x)) / 2;
    let xn = x << (2 * k);
    let i = (xn >> 26) as usize;
    let f = (xn >> 10) & 0xffff;
    let (a, b) = (SQRT_TABLE[i] as u32, SQRT_TABLE[i + 1] as u32);
    (SQRT_BASE + a + (((b - a) * f) >> 16), k)
}

const SQRT_BASE: u32 = 1 << 15;

/// ⌊2^13·√i⌋ − 2^15 for i in [16, 64] (0 below 16, never read: the argument is scaled first).
const SQRT_TABLE: [u16; 65] = {
    let mut table = [0u16; 65];
    let mut i = 16;
    while i <= 64 {
        // The exact integer floor of √(i·2^26), whatever the f64 square root's last bit.
        let n = (i as u64) << 26;
        let mut r = (math::sqrt(i as f64) * 8192.0) as u64;
        while r * r > n {
            r -= 1;
        }
        while (r + 1) * (r + 1) <= n {
            r += 1;
        }
        table[i] = (r - (1 << 15)) as u16;
        i += 1;
    }
    table
};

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

/// 1/√x for x in [2^26, 2^30) (the squared length of an offset normalised to 14 bits) as
/// `(r, j)`: 1/√x ≈ r · 2^(j − 30), r in [2^15, 2^16], j in {0, 1}. x is scaled by 4^j into
/// [2^28, 2^30) and 1/√ read from a 97-point table with linear interpolation: within 1.1e-4
/// relative. Outside that range the result is not meaningful (but there is no panic).
#[inline(always)]
pub(crate) fn rsqrt30(x: u32) -> (u32, u32) {
    let j = (x < 1 << 28) as u32;
    let m = x << (2 * j);
    // m in [2^28, 2^30): its top 7 bits are the interval, the next 16 the fraction.
    let i = ((m >> 23) as usize).saturating_sub(32).min(95);
    let f = (m >> 7) & 0xffff;
    let (a, b) = (RSQRT_TABLE[i] as u32, RSQRT_TABLE[i + 1] as u32);
    // The table falls: a ≥ b.
    (RSQRT_BASE + a - (((a - b) * f) >> 16), j)
}

const RSQRT_BASE: u32 = 1 << 15;

/// 2^30 / √(t · 2^23) − 2^15, rounded, for t in [32, 128] (at index t − 32).
const RSQRT_TABLE: [u16; 97] = {
    let mut table = [0u16; 97];
    let mut i = 0;
    while i < 97 {
        let t = (i + 32) as f64;
        let r = 1073741824.0 / math::sqrt(t * 8388608.0);
        table[i] = (math::round(r) as u32 - RSQRT_BASE) as u16;
        i += 1;
    }
    table
};

/// u·d for |u_i| ≤ 2^15, |d_i| ≤ 2^14 and |u|·|d| < 2^31.
#[inline(always)]
pub(crate) fn dot32(u: &[i32; 3], d: &[i32; 3]) -> i32 {
    u[0] * d[0] + u[1] * d[1] + u[2] * d[2]
}

/// |u|² for |u_i| ≤ 2^15 (below 3·2^30 + 1).
#[inline(always)]
pub(crate) fn norm2_32(u: &[i32; 3]) -> u32 {
    // Each square is at most 2^30: exact in an i32, and the sum fits a u32.
    let sq = |a: i32| (a * a) as u32;
    sq(u[0]) + sq(u[1]) + sq(u[2])
}

/// (|u × d|, u·d) with each product shifted right by `shift`, then squared: `(w2, s2)`, for
/// s = u·d > 0 and |u|·|d|·2^-`shift` below √3·2^15 (so w2 + s2 < 3·2^30).
#[inline(always)]
pub(crate) fn cone_squares(u: &[i32; 3], d: &[i32; 3], s: i32, shift: u32) -> (u32, u32) {
    let sq = |a: i32| {
        let c = a.unsigned_abs() >> shift;
        c * c
    };
    let w2 = sq(u[1] * d[2] - u[2] * d[1])
        + sq(u[2] * d[0] - u[0] * d[2])
        + sq(u[0] * d[1] - u[1] * d[0]);
    (w2, sq(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ARMv6-M product against the compiler's, over edges and a dense pseudo-random sample.
    #[test]
    fn mul_by_halves_is_exact() {
        let edges = [
            0,
            1,
            0xffff,
            0x1_0000,
            0x1_0001,
            0x7fff_ffff,
            0x8000_0000,
            u32::MAX,
        ];
        for &a in &edges {
            for &b in &edges {
                assert_eq!(mul_by_halves(a, b), a as u64 * b as u64, "{a} {b}");
            }
        }
        let mut x = 0x9e37_79b9u32;
        for _ in 0..1 << 20 {
            // xorshift32
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            let (a, b) = (x, x.rotate_left(11) ^ 0x5bd1_e995);
            assert_eq!(mul_by_halves(a, b), a as u64 * b as u64, "{a} {b}");
        }
        for (a, b) in [
            (i32::MIN, i32::MIN),
            (i32::MIN, -1),
            (-3, 5),
            (7, -9),
            (i32::MAX, i32::MIN),
        ] {
            assert_eq!(mul_signed_by_halves(a, b), a as i64 * b as i64);
        }
    }

    /// Every n below 2^20, each power of two and its neighbours, and a dense geometric sweep to
    /// 2^64 (there [`rsqrt64`] too): within the bounds.
    #[test]
    fn sqrt64_is_close() {
        let check = |n: u64| {
            let got = sqrt64(n) as f64;
            let exact = libm::sqrt(n as f64);
            assert!(
                got <= exact + 1e-9 * exact && got >= exact * (1.0 - 3e-8) - 1.0,
                "{n}: {got} {exact}"
            );
        };
        (0..1u64 << 20).for_each(check);
        for e in 0..64 {
            let p = 1u64 << e;
            [p - 1, p, p + 1, p | (p >> 1), u64::MAX >> (63 - e)]
                .into_iter()
                .for_each(check);
        }
        let mut n = 1u64 << 20;
        while let Some(next) = n.checked_add(n / 1_000_003 + 1) {
            check(n);
            // The reciprocal itself.
            let (r, k) = rsqrt64(n);
            let product = r as f64 * libm::pow(2.0, k as f64 - 63.0) * libm::sqrt(n as f64);
            assert!((product - 1.0).abs() <= 3e-8, "{n}: {product}");
            n = next;
        }
        assert_eq!(rsqrt64(0), rsqrt64(1));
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

    #[test]
    fn bit_length_matches_leading_zeros() {
        for x in (0..1u32 << 16)
            .chain((0..32).flat_map(|e| [1u32 << e, (1u32 << e) - 1, (1u32 << e) + 1]))
            .chain([u32::MAX])
        {
            assert_eq!(bit_length(x), 32 - x.leading_zeros(), "{x}");
            assert_eq!(bit_length_search(x), 32 - x.leading_zeros(), "{x}");
        }
        for e in 0..64 {
            for x in [1u64 << e, (1u64 << e) - 1, (1u64 << e) | 1, u64::MAX >> e] {
                assert_eq!(bit_length64(x), 64 - x.leading_zeros(), "{x}");
            }
        }
    }

    #[test]
    fn shr64_is_a_shift() {
        for e in 0..64u32 {
            for m in [
                u64::MAX,
                1 << 63,
                0x1234_5678_9abc_def0,
                12345,
                (1u64 << 40) + 7,
            ] {
                let want = m >> e;
                if want >> 32 == 0 {
                    assert_eq!(shr64(m, e) as u64, want, "{m} >> {e}");
                }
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

    /// Every 16-bit argument and a sweep beyond: within the bound, never above, monotone.
    #[test]
    fn sqrt32_is_close_below_and_monotone() {
        let mut previous = 0.0f64;
        let mut x = 1u32;
        loop {
            let (y, k) = sqrt32(x);
            assert!((1 << 15..=1 << 16).contains(&y), "{x}");
            let got = y as f64 / (1u64 << k) as f64;
            let exact = (x as f64).sqrt();
            assert!(
                got <= exact && got >= exact * (1.0 - 1.6e-4),
                "{x}: {got} {exact}"
            );
            assert!(got >= previous, "{x}");
            previous = got;
            if x == u32::MAX {
                break;
            }
            x = if x < 1 << 18 {
                x + 1
            } else {
                x.saturating_add(x / 4099 + 1)
            };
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

    /// Every interval and fraction of the table, at both ends of the bits below it, for both
    /// scales: within the bound.
    #[test]
    fn rsqrt30_is_close() {
        let mut worst = 0.0f64;
        for m in (1u32 << 28..1 << 30).step_by(1 << 7) {
            for x in [m, m + 127, m >> 2, (m >> 2) + 31] {
                let (r, j) = rsqrt30(x);
                assert!((1 << 15..=1 << 16).contains(&r), "{x}");
                assert_eq!(j, (x < 1 << 28) as u32);
                let got = r as f64 * libm::pow(2.0, j as f64 - 30.0);
                worst = worst.max((got * (x as f64).sqrt() - 1.0).abs());
            }
        }
        assert!(worst <= 1.1e-4, "{worst}");
    }
}
