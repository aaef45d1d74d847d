//! The radius: points farther than it from the light are unlit, a point at it is lit.
//!
//! The test compares squared lengths, never excluding a point at or inside the radius: r² is
//! rounded up when the light is compiled, and |v|² taken from the normalised offset (truncated,
//! so never above the exact one). World-frame lights first reject points beyond the radius on
//! some axis (the box test), before any multiply.

use super::arith::{is_narrow, norm2, Tier};
use super::offset::Normalised;
use crate::fixmath;
use crate::math;
use crate::placement::RAW_BITS;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Reach {
    /// No point of the format is beyond the radius.
    Unbounded,
    /// `bound`: ⌈radius⌉ in raw units (for the box test); r² ≤ `r2 · 2^r2_exp` raw units²;
    /// r² ≤ `r2_32 · 2^r2_32_exp` with `r2_32 < 2^32` (the 32-bit kernel's form).
    Bounded {
        bound: u64,
        r2: u64,
        r2_exp: i32,
        r2_32: u32,
        r2_32_exp: i32,
    },
}

/// Offsets of 2^63 raw units cannot occur (|location| ≤ 2^30, |point| < 2^15 world units).
const UNBOUNDED_RAW: f64 = 9223372036854775808.0;

impl Reach {
    /// The reach of `radius` world units (in the frame the light evaluates points in).
    pub(crate) const fn new(radius: f64) -> Reach {
        let raw = math::ldexp(radius, RAW_BITS);
        if raw >= UNBOUNDED_RAW {
            return Reach::Unbounded;
        }
        // raw² (exact in f64 when radius is an f32) rounded up to 62 bits and an exponent.
        let squared = raw * raw;
        let r2_exp = if squared >= 4611686018427387904.0 {
            math::exponent(squared) - 61
        } else {
            0
        };
        let r2 = math::ceil(math::ldexp(squared, -r2_exp)) as u64;
        // The top 32 bits of r2, rounded up.
        let j = (64 - r2.leading_zeros()).saturating_sub(32);
        let mut r2_32 = r2 >> j;
        let mut r2_32_exp = r2_exp + j as i32;
        if r2_32 << j != r2 {
            r2_32 += 1;
        }
        if r2_32 >> 32 != 0 {
            r2_32 >>= 1;
            r2_32_exp += 1;
        }
        Reach::Bounded {
            bound: math::ceil(raw) as u64,
            r2,
            r2_exp,
            r2_32: r2_32 as u32,
            r2_32_exp,
        }
    }

    /// ⌈radius⌉ in raw units, for the box test; `None` when unbounded.
    #[inline(always)]
    pub(crate) const fn bound(&self) -> Option<u64> {
        match *self {
            Reach::Unbounded => None,
            Reach::Bounded { bound, .. } => Some(bound),
        }
    }

    /// |v|² ≤ r², never excluding a point at or inside the radius.
    pub(crate) fn contains<T: Tier>(&self, n: &Normalised) -> bool {
        match *self {
            Reach::Unbounded => true,
            Reach::Bounded {
                r2_32, r2_32_exp, ..
            } if is_narrow::<T>() => {
                // As below, in 32 bits: n2 < 3·2^28.
                let limit = fixmath::shift_saturating32(r2_32, r2_32_exp - 2 * n.exp, u32::MAX);
                fixmath::norm2_32(&n.u) <= limit
            }
            Reach::Bounded { r2, r2_exp, .. } => {
                // n2 ≤ |v|² / 4^exp, so comparing against ⌊r² / 4^exp⌋ keeps every lit point.
                let limit = fixmath::shift_saturating(r2, r2_exp - 2 * n.exp, u64::MAX);
                norm2::<T>(&n.u) <= limit
            }
        }
    }
}
