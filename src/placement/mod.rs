//! Where a compiled light sits: its fields checked, its ancestor transform classified, its world
//! location in raw units, its axis in the frame it is evaluated in, and the fixed-point inverse that
//! maps points into its local frame. Shared by the fixed-point tiers and the float backends;
//! nothing here runs per point.

mod error;

pub use error::CompileError;

use crate::fixmath;
use crate::math;
use crate::transform::{Affine, Shape};
use crate::SpotLight;

/// Location components (world units) a compiled light can hold: |x| ≤ 2^30.
pub const LOCATION_LIMIT: f64 = 1073741824.0;

/// The largest condition number ‖A‖_F·‖A⁻¹‖_F (Frobenius norms) of an ancestor transform's linear
/// part A under which a light compiles: 2²⁴. Beyond it A lies within a relative distance 3·2⁻²⁴
/// of a singular matrix (its 2-norm condition number is at least a third of this one), so a
/// rounding of its f32 entries could make it singular: the light's local frame is not determined
/// by the transform as written. Up to it every tier and backend holds its contract (the local
/// frame's map is exact to 2⁻⁵² of the condition number, and the property tests draw transforms
/// up to half the limit).
pub const CONDITION_LIMIT: f64 = 16777216.0;

/// Fraction bits of a light's world location, and of the raw offsets taken from it: raw units are
/// 2⁻³² world units.
pub(crate) const RAW_BITS: i32 = 32;

/// shape of its ancestor transform (and, under a non-uniform one, its condition number) and its
/// world location in raw units (2⁻³²), in that order.
pub(crate) const fn placement(
    light: &SpotLight,
    ancestors: &Affine,
) -> Result<(Shape, [i64; 3]), CompileError> {
    if let Err(e) = light.validate() {
        return Err(CompileError::Light(e));
    }
    let shape = match ancestors.shape() {
        Ok(shape) => shape,
        Err(e) => return Err(CompileError::Transform(e)),
    };
    if let Shape::General(inverse) = shape {
        let m = ancestors.linear;
        let linear = math::norm([
            math::norm(math::widen(m[0])),
            math::norm(math::widen(m[1])),
            math::norm(math::widen(m[2])),
        ]);
        let inverse = math::norm([
            math::norm(inverse[0]),
            math::norm(inverse[1]),
            math::norm(inverse[2]),
        ]);
        let condition = linear * inverse;
        if condition.is_nan() || condition > CONDITION_LIMIT {
            return Err(CompileError::IllConditioned { condition });
        }
    }
    match world_location(ancestors, light.location) {
        Ok(location) => Ok((shape, location)),
        Err(e) => Err(e),
    }
}

/// The light's world location in raw units (2⁻³²), within one raw unit of the exact
/// `linear · location + translation` ([`apply_compensated`]).
pub(crate) const fn world_location(
    ancestors: &Affine,
    location: [f32; 3],
) -> Result<[i64; 3], CompileError> {
    let w = apply_compensated(ancestors, location);
    let mut raw = [0i64; 3];
    let mut i = 0;
    while i < 3 {
        let (hi, lo) = w[i];
        if hi.is_nan() || hi.abs() > LOCATION_LIMIT {
            return Err(CompileError::LocationOutOfRange {
                component: i as u8,
                value: hi,
            });
        }
        // hi·2³² rounded, then corrected by what that rounding and lo leave (hi·2³² minus its
        // rounding is exact); an exact sum (lo = 0) rounds once, as hi alone.
        let scaled = math::ldexp(hi, RAW_BITS);
        let whole = math::round(scaled);
        raw[i] = if lo == 0.0 {
            whole
        } else {
            whole + math::round((scaled - whole as f64) + math::ldexp(lo, RAW_BITS))
        };
        i += 1;
    }
    Ok(raw)
}

/// The light's world location in raw units (2⁻³²) for a location `p` in its local frame given
/// as the bits of an I16F16 vector, in integers alone (the fixed-point sibling of
/// [`world_location`], for [`Light::move_to`](crate::Light::move_to)): `linear · p +
/// translation` with each f32 entry read from its bits, each of the twelve terms exact before it
/// is rounded to a raw unit, so the result is within 2 raw units (2⁻³¹ world units) of the exact
/// value. An identity linear part with no translation is a shift alone. A world component
/// beyond ±[`LOCATION_LIMIT`] is [`CompileError::LocationOutOfRange`], with its value truncated
/// to f64 (±∞ where a single term exceeds 2⁹³ world units, which is refused even if the other
/// terms would cancel it).
pub(crate) fn world_location_fixed(
    ancestors: &Affine,
    p: [i32; 3],
) -> Result<[i64; 3], CompileError> {
    const ONE: u32 = 0x3f80_0000;
    let (l, t) = (&ancestors.linear, &ancestors.translation);
    // Word by word (an array comparison would call memcmp): 1 on the diagonal, ±0 elsewhere.
    let zero = |x: f32| x.to_bits() << 1;
    let off = zero(l[0][1]) | zero(l[0][2]) | zero(l[1][0]) | zero(l[1][2]) | zero(l[2][0]);
    let diagonal =
        (l[0][0].to_bits() ^ ONE) | (l[1][1].to_bits() ^ ONE) | (l[2][2].to_bits() ^ ONE);
    if off | zero(l[2][1]) | diagonal | zero(t[0]) | zero(t[1]) | zero(t[2]) == 0 {
        // |p_i| ≤ 2^31 point units: 2^47 raw, within the limit.
        return Ok([
            (p[0] as i64) << (RAW_BITS - 16),
            (p[1] as i64) << (RAW_BITS - 16),
            (p[2] as i64) << (RAW_BITS - 16),
        ]);
    }
    Ok([
        world_component(&l[0], t[0], &p, 0)?,
        world_component(&l[1], t[1], &p, 1)?,
        world_component(&l[2], t[2], &p, 2)?,
    ])
}

/// The bits of three f32 values (integers: no float routine).
#[inline(always)]
pub(crate) fn bits(v: &[f32; 3]) -> [u32; 3] {
    [v[0].to_bits(), v[1].to_bits(), v[2].to_bits()]
}

/// Component `component` of [`world_location_fixed`]: `row · p + translation` from their bits.
fn world_component(
    row: &[f32; 3],
    translation: f32,
    p: &[i32; 3],
    component: u8,
) -> Result<i64, CompileError> {
    // The translation as a term of a factor 1 (2^16 point units).
    let terms = [
        raw_term(row[0].to_bits(), p[0]),
        raw_term(row[1].to_bits(), p[1]),
        raw_term(row[2].to_bits(), p[2]),
        raw_term(translation.to_bits(), 1 << 16),
    ];
    let mut sum = 0i128;
    let mut saturated = false;
    for term in terms {
        match term {
            Some(t) => sum += t,
            None => saturated = true,
        }
    }
    let limit = 1i128 << 62;
    if saturated || sum > limit || sum < -limit {
        let value = if saturated {
            if sum < 0 {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            }
        } else {
            raw_to_f64(sum)
        };
        return Err(CompileError::LocationOutOfRange { component, value });
    }
    Ok(sum as i64)
}

/// `entry · x · 2^16` rounded to the nearest integer (half away from zero), for the bits of an
/// f32 `entry` and an I16F16 `x` (in raw units, `entry · x` world units); `None` when it
/// exceeds 2^125 (above 2^93 world units).
fn raw_term(entry: u32, x: i32) -> Option<i128> {
    let field = (entry >> 23) & 0xff;
    let mantissa = (entry & 0x7f_ffff) | if field == 0 { 0 } else { 1 << 23 };
    // entry = ±mantissa · 2^(e − 150), x = ±|x| · 2^-16: the term is ±product · 2^(e − 134).
    let product = fixmath::mul_wide(mantissa, x.unsigned_abs());
    if product == 0 {
        return Some(0);
    }
    // product < 2^55.
    let k = field.max(1) as i32 - 134;
    let magnitude = if k >= 0 {
        if k > 70 {
            return None;
        }
        (product as u128) << k
    } else if k < -56 {
        0
    } else {
        (((product >> (-k - 1)) + 1) >> 1) as u128
    };
    let term = magnitude as i128;
    Some(if (entry >> 31 != 0) != (x < 0) {
        -term
    } else {
        term
    })
}

/// `raw · 2^-32` as an f64 (its significand truncated), for |raw| ≥ 2^53, in integers alone.
fn raw_to_f64(raw: i128) -> f64 {
    let m = raw.unsigned_abs();
    let length = 128 - m.leading_zeros();
    let significand = (m >> (length - 53)) as u64 & ((1 << 52) - 1);
    let exponent = (length as i64 - 1 - RAW_BITS as i64 + 1023) as u64;
    let sign = if raw < 0 { 1u64 << 63 } else { 0 };
    f64::from_bits(sign | exponent << 52 | significand)
}

/// `linear · p + translation` for an f32 point, each component as `(hi, lo)`: hi the sum rounded
/// to f64 and lo what that rounding left, to about 2⁻¹⁰⁴ of the largest term. Each product of
/// two f32 values is exact in f64 and the four terms are summed without losing their rounding
/// errors (Knuth's two-sum), so a location far out in the light's own frame that an
/// ill-conditioned transform brings near the world's origin keeps its position: a plain f64 sum
/// loses 2⁻⁵³ of the terms, which there can exceed the point format's resolution.
pub(crate) const fn apply_compensated(a: &Affine, p: [f32; 3]) -> [(f64, f64); 3] {
    let p = math::widen(p);
    let mut out = [(0.0, 0.0); 3];
    let mut r = 0;
    while r < 3 {
        let m = math::widen(a.linear[r]);
        let (s, e1) = two_sum(m[0] * p[0], m[1] * p[1]);
        let (s, e2) = two_sum(s, m[2] * p[2]);
        let (s, e3) = two_sum(s, a.translation[r] as f64);
        out[r] = two_sum(s, e1 + e2 + e3);
        r += 1;
    }
    out
}

/// `a + b` as `(s, e)`: s rounded to f64 and e its exact rounding error (Knuth).
const fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// The unit axis of a light aimed along `direction` (in its local frame): through the ancestors'
/// linear part when the light is evaluated in the world frame (`world`), as it is otherwise.
pub(crate) const fn axis(ancestors: &Affine, direction: [f32; 3], world: bool) -> [f64; 3] {
    let d = math::widen(direction);
    let d = if world { ancestors.apply_linear(d) } else { d };
    math::normalise(d)
}

/// Fraction bits of the local map's entries ([`q62_inverse`]).
pub(crate) const MAP_BITS: i32 = 62;

/// The inverse linear part `inverse` as `(m, exp)`: entries in Q62 relative to the power of two
/// 2^exp above its largest entry (so every entry of `m` is at most 2^62 in magnitude),
/// `inverse ≈ m · 2^(exp − 62)`. Each entry keeps the f64 inverse's 53 significant bits, or is
/// within 2^-63 of its largest entry: the map stays exact to far below the point format's
/// resolution even where the transform's condition number lets the local offset be 10⁶ times
/// shorter than the products it is summed from.
pub(crate) const fn q62_inverse(inverse: [[f64; 3]; 3]) -> ([[i64; 3]; 3], i32) {
    let mut largest = 0.0f64;
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            largest = largest.max(inverse[r][c].abs());
            c += 1;
        }
        r += 1;
    }
    let exp = math::exponent(largest) + 1;
    let mut m = [[0i64; 3]; 3];
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            m[r][c] = math::round(math::ldexp(inverse[r][c], MAP_BITS - exp));
            c += 1;
        }
        r += 1;
    }
    (m, exp)
}

/// `m · v`, exact: an offset `v` (raw units, |v_i| < 2^63) mapped by the Q62 inverse `m` of
/// [`q62_inverse`]; the local offset in raw units is the result times 2^(exp − 62). Each product
/// is below 2^125 in magnitude and their sum below 2^127, so nothing is rounded before the
/// caller normalises the result. Each row by [`dot_i64`] and each product by [`mul_i64`], none
/// inlined: one small copy for every tier and backend (nine products of four 32 × 32-bit
/// pieces, no 128-bit routine).
pub(crate) fn map(m: &[[i64; 3]; 3], v: &[i64; 3]) -> [i128; 3] {
    [dot_i64(&m[0], v), dot_i64(&m[1], v), dot_i64(&m[2], v)]
}

/// `a · b`, exactly (see [`map`]).
#[inline(never)]
fn dot_i64(a: &[i64; 3], b: &[i64; 3]) -> i128 {
    mul_i64(a[0], b[0]) + mul_i64(a[1], b[1]) + mul_i64(a[2], b[2])
}

/// a·b exactly, for |a|, |b| < 2^63 (so that the product is below 2^126), from four
/// 32 × 32 → 64-bit products of the magnitudes.
#[inline(never)]
fn mul_i64(a: i64, b: i64) -> i128 {
    let (x, y) = (a.unsigned_abs(), b.unsigned_abs());
    let (x1, x0, y1, y0) = ((x >> 32) as u32, x as u32, (y >> 32) as u32, y as u32);
    let middle = mul_u32(x0, y1) as u128 + mul_u32(x1, y0) as u128;
    let p = ((mul_u32(x1, y1) as u128) << 64) + (middle << 32) + mul_u32(x0, y0) as u128;
    if (a ^ b) < 0 {
        -(p as i128)
    } else {
        p as i128
    }
}

/// [`fixmath::mul_wide`], out of line on ARMv6-M (where it is built of 16-bit pieces and
/// [`mul_i64`] takes it four times), inline elsewhere (one long multiply).
#[cfg_attr(all(target_arch = "arm", not(target_has_atomic = "32")), inline(never))]
#[cfg_attr(
    not(all(target_arch = "arm", not(target_has_atomic = "32"))),
    inline(always)
)]
fn mul_u32(a: u32, b: u32) -> u64 {
    fixmath::mul_wide(a, b)
}

#[cfg(test)]
mod tests;
