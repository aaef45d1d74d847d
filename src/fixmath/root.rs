//! Square roots and reciprocal square roots: table-seeded, refined by Newton where the width
//! needs it, with no division and no loop.

use super::mul::{mul_wide, mul_wide_signed};
use super::shift::{bit_length, bit_length64, shr64};
use crate::math;

/// 1/√n for n in [1, 2^64) (0 is taken as 1) as `(r, s)`: 1/√n ≈ r · 2^(s − 63), r in
/// [2^31, 2^32), within 3e-8 relative, with no division and no loop: n is scaled by 4^s into
/// [2^62, 2^64), 1/√ of its top 32 bits `a` read from [`rsqrt30`] (within 1.1e-4) and refined by
/// one Newton step.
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

#[cfg(test)]
mod tests {
    use super::*;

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
