//! Products: the full 64-bit product of two words (by 16-bit halves where the target has no
//! long multiply), a product by a 33-bit factor, a high half, and the 3-vector products of the
//! 32-bit kernel.

use super::ARMV6M;

/// a·b, the full 64-bit product.
///
/// On ARMv6-M, which has no long multiply, the compiler would widen the operands and call a
/// 64 × 64-bit routine (`__aeabi_lmul`): there [`mul_by_halves`], inline. Elsewhere the
/// compiler's own (UMULL on ARMv7-M, MULHU on RV32M).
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

/// a·b for b < 2^33 and a product below 2^64: [`mul_wide`] and one shifted add (no 64 × 64-bit
/// product, which the M0 takes from a library call). Out of line on ARMv6-M, where the
/// reciprocal's eight products would each inline four multiplies; inline elsewhere.
#[cfg_attr(all(target_arch = "arm", not(target_has_atomic = "32")), inline(never))]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_has_atomic = "32"))),
    inline(always)
)]
pub(super) fn mul_33(a: u32, b: u64) -> u64 {
    let high = if b >> 32 != 0 { (a as u64) << 32 } else { 0 };
    mul_wide(a, b as u32) + high
}

/// ⌊x·m / 2^16⌋ up to one unit (each partial product truncated), `m ≤ 2^16`: two 16×16 → 32-bit
/// products. Never exceeds x·m / 2^16, so it cannot overflow.
#[inline(always)]
pub(crate) fn mul_hi16(x: u32, m: u32) -> u32 {
    (x >> 16) * m + (((x & 0xffff) * m) >> 16)
}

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
}
