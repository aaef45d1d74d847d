//! Exact conversions of integer offsets to `f32`, and the vector products of the kernel.

use crate::placement;

/// x·2^e as f32, correctly rounded (so that doubling x doubles the result exactly), for
/// −95 ≤ e ≤ −29: the magnitude's top 32 bits with a sticky bit, converted once.
pub(super) fn to_f32(x: i64, e: i32) -> f32 {
    let m = x.unsigned_abs();
    if m == 0 {
        return 0.0;
    }
    let lz = m.leading_zeros();
    let n = m << lz;
    let top = (n >> 32) as u32 | (n as u32 != 0) as u32;
    // 2^(32 − lz + e), within f32's normal range for the e above.
    let scale = f32::from_bits(((127 + 32 - lz as i32 + e) as u32) << 23);
    let magnitude = top as f32 * scale;
    if x < 0 {
        -magnitude
    } else {
        magnitude
    }
}

/// The offset `raw` (2⁻³² world units) in the evaluation frame of a light under a non-uniform
/// scale, inverse · raw · 2^-exp in world units, that is m · raw · 2^(−62 − 32): mapped exactly,
/// rounded once per component. Out of line and cold, as the tiers' local frame is.
#[cold]
#[inline(never)]
pub(super) fn local_offset(m: &[[i64; 3]; 3], raw: &[i64; 3]) -> [f32; 3] {
    let l = placement::map(m, raw);
    [
        to_f32_wide(l[0], -placement::MAP_BITS - 32),
        to_f32_wide(l[1], -placement::MAP_BITS - 32),
        to_f32_wide(l[2], -placement::MAP_BITS - 32),
    ]
}

/// x·2^e as f32, correctly rounded, for |x| < 2^127 and −94 ≤ e ≤ −29: [`to_f32`] of the
/// magnitude's top 63 bits with a sticky bit (on 64-bit halves: no 128-bit shift calls). One
/// copy, not inlined three times.
#[inline(never)]
pub(super) fn to_f32_wide(x: i128, e: i32) -> f32 {
    let m = x.unsigned_abs();
    let (hi, lo) = ((m >> 64) as u64, m as u64);
    // The bit length less 63, when above 63: in 1..=64.
    let shift = if hi != 0 {
        65 - hi.leading_zeros()
    } else {
        (lo >> 63) as u32
    };
    let kept = match shift {
        0 => lo,
        64 => hi | (lo != 0) as u64,
        _ => (hi << (64 - shift)) | (lo >> shift) | (lo << (64 - shift) != 0) as u64,
    };
    let magnitude = to_f32(kept as i64, e + shift as i32);
    if x < 0 {
        -magnitude
    } else {
        magnitude
    }
}

/// `x` as f32, saturated at ±f32::MAX (an infinite coefficient would make 0·∞ at the apex).
pub(super) const fn finite(x: f64) -> f32 {
    (x as f32).clamp(-f32::MAX, f32::MAX)
}

pub(super) fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(super) fn norm2(a: [f32; 3]) -> f32 {
    dot(a, a)
}

pub(super) fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wide_conversion_is_correctly_rounded() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for k in 0..20_000u32 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // Magnitudes of every length up to 127 bits, ties and sticky bits included.
            let m = ((x as u128) << 64 | x.rotate_left(k) as u128) >> (1 + k % 127);
            let m = if k % 5 == 0 {
                m & !((1 << (k % 90)) - 1)
            } else {
                m
            } as i128;
            for v in [m, -m] {
                for e in [-94, -62, -29] {
                    let expected = v as f32 * f32::from_bits(((127 + e) as u32) << 23);
                    assert_eq!(to_f32_wide(v, e), expected, "{v} · 2^{e}");
                }
            }
        }
    }
}
