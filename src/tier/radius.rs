//! The radius: points farther than it from the light are unlit, a point at it is lit.
//!
//! The test compares squared lengths, never excluding a point at or inside the radius: r² is
//! rounded up when the light is compiled (to the width's `R2_BITS` significant bits), and |v|²
//! taken from the normalised offset (truncated, so never above the exact one). World-frame
//! lights first reject points beyond the radius on some axis (the box test), before any
//! multiply. The per-point tests are the widths' (`narrow`, `wide`).

use crate::math;
use crate::placement::RAW_BITS;

/// A light's radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Radius {
    /// No point of the format is beyond the radius.
    Unbounded,
    /// `bound`: ⌈radius⌉ in raw units (for the box test); r² ≤ `r2 · 2^r2_exp` raw units², with
    /// `r2` below 2^`R2_BITS` of the light's width.
    Bounded { bound: u64, r2: u64, r2_exp: i32 },
}

/// Offsets of 2^63 raw units cannot occur (|location| ≤ 2^30, |point| < 2^15 world units).
const UNBOUNDED_RAW: f64 = 9223372036854775808.0;

impl Radius {
    /// The test for `radius` world units (in the frame the light evaluates points in), r² to
    /// `r2_bits` ≤ 62 significant bits.
    pub(crate) const fn new(radius: f64, r2_bits: u32) -> Radius {
        let raw = math::ldexp(radius, RAW_BITS);
        if raw >= UNBOUNDED_RAW {
            return Radius::Unbounded;
        }
        // raw² (exact in f64 when radius is an f32) rounded up to 62 bits and an exponent.
        let squared = raw * raw;
        let r2_exp = if squared >= 4611686018427387904.0 {
            math::exponent(squared) - 61
        } else {
            0
        };
        let r2 = math::ceil(math::ldexp(squared, -r2_exp)) as u64;
        // The top `r2_bits` bits of r2, rounded up (r2 itself for 62).
        let j = (64 - r2.leading_zeros()).saturating_sub(r2_bits);
        let mut top = r2 >> j;
        let mut top_exp = r2_exp + j as i32;
        if top << j != r2 {
            top += 1;
        }
        if top >> r2_bits != 0 {
            top >>= 1;
            top_exp += 1;
        }
        Radius::Bounded {
            bound: math::ceil(raw) as u64,
            r2: top,
            r2_exp: top_exp,
        }
    }

    /// ⌈radius⌉ in raw units, for the box test; `None` when unbounded.
    #[inline(always)]
    pub(crate) const fn bound(&self) -> Option<u64> {
        match *self {
            Radius::Unbounded => None,
            Radius::Bounded { bound, .. } => Some(bound),
        }
    }
}
