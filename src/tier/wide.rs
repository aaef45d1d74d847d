//! The wide width (the `precise` tier): normalised operands and unit directions within 2³⁰ in
//! magnitude, with 64-bit products. Angles and factors are Q`FRAC_BITS` (Q30); edges are in
//! the squares form, the attenuation sum in Q32. As in the narrow width, one reciprocal square
//! root of |u|² serves the ramp's angle (the arcsine of the smaller of sin θ and cos θ) and the
//! attenuation's distance.

use super::arith::{half_pi, has, one, Arithmetic, ConeWidth, FalloffWidth, RadiusWidth, RAMP};
use super::cone::{self, Cone, Tops};
use super::falloff::{self, Falloff};
use super::offset::Normalised;
use super::radius::Radius;
use crate::fixmath;
use crate::placement::RAW_BITS;

/// The wide width's cone, falloff and radius.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wide {}

/// The product of two operands (each ≤ 2^30 in magnitude).
#[inline(always)]
fn mul(a: i32, b: i32) -> i64 {
    fixmath::mul_wide_signed(a, b)
}

/// u·d.
#[inline(always)]
pub(crate) fn dot(u: &[i32; 3], d: &[i32; 3]) -> i64 {
    mul(u[0], d[0]) + mul(u[1], d[1]) + mul(u[2], d[2])
}

/// |u|².
fn norm2(u: &[i32; 3]) -> u64 {
    (mul(u[0], u[0]) + mul(u[1], u[1]) + mul(u[2], u[2])) as u64
}

/// |u × d|², each component shifted right by `OPERAND_BITS` first.
fn cross_norm2<A: Arithmetic>(u: &[i32; 3], d: &[i32; 3]) -> u64 {
    let sq = |a: i64| {
        // |a| < 3·2^(2·OPERAND_BITS): below 2^32 after the shift.
        let c = (a >> A::OPERAND_BITS).unsigned_abs() as u32;
        fixmath::mul_wide(c, c)
    };
    sq(mul(u[1], d[2]) - mul(u[2], d[1]))
        + sq(mul(u[2], d[0]) - mul(u[0], d[2]))
        + sq(mul(u[0], d[1]) - mul(u[1], d[0]))
}

/// 1/|u| ≈ r · 2^(j − 63) as `(r, j)` ([`fixmath::rsqrt64`] of |u|², which lies in
/// [2^58, 3·2^60) for an offset normalised to 30 bits, so j is 1 or 2): shared by the ramp's
/// angle and the attenuation's distance, found at most once per point.
#[inline(always)]
fn inverse_length(n: &Normalised) -> (u32, u32) {
    n.inverse_length(|u| fixmath::rsqrt64(norm2(u)))
}

/// |u| (below 2^31) from |u|² = `n2` (below 3·2^60) and 1/|u| ≈ r · 2^(j − 63): n2's top 32
/// bits times r, within 3e-8 relative.
#[inline(always)]
fn length(n2: u64, (r, j): (u32, u32)) -> u64 {
    fixmath::mul_wide((n2 >> 30) as u32, r) >> (33 - j)
}

/// `x` · 1/|u| in Q`FRAC_BITS` for `x` < 2^32 in the units of u (at most |u| for a sine or a
/// cosine times |u|): one 32 × 32-bit product.
#[inline(always)]
fn per_length<A: Arithmetic>(x: u32, (r, j): (u32, u32)) -> i64 {
    (fixmath::mul_wide(x, r) >> (63 - A::FRAC_BITS - j)) as i64
}

/// θ in Q`FRAC_BITS` for a point inside the ramp, from the cone's squares `w2` = |u × d|² and
/// `s2` = x², x = u·d, both with |d| taken off (2^-OPERAND_BITS): the arcsine of the smaller of
/// sin θ = √w2 / |u| and cos θ = x / |u|, each one product with 1/|u|. Within 4e-7 rad (the
/// series' 3.3e-7 and the roots' 3e-8).
#[inline(always)]
fn ramp_angle<A: Arithmetic>(w2: u64, s2: u64, x: u64, n: &Normalised) -> i64 {
    let inverse = inverse_length(n);
    if w2 <= s2 {
        // θ ≤ π/4; √w2 ≤ |u| < 2^31.
        let sin = per_length::<A>(fixmath::sqrt64(w2) as u32, inverse);
        fixmath::series(sin, A::ARC, A::FRAC_BITS)
    } else {
        let cos = per_length::<A>(x as u32, inverse);
        let half_pi = const { half_pi::<A>() };
        half_pi - fixmath::series(cos, A::ARC, A::FRAC_BITS)
    }
}

impl ConeWidth for Wide {
    const FORM: cone::Form = cone::Form::Squares;

    fn spot<A: Arithmetic>(cone: &Cone, n: &Normalised, d: &[i32; 3], s: i64) -> u64 {
        // Compiling for this width gives the squares form.
        let Cone::Squares(beam) = cone else {
            return 0;
        };
        // v·d and v × d are scaled by 2^-OPERAND_BITS before they are squared.
        let x = (s >> A::OPERAND_BITS) as u64;
        let s2 = fixmath::mul_wide(x as u32, x as u32);
        let w2 = cross_norm2::<A>(&n.u, d);
        beam.spot(
            Tops::new(w2, s2),
            one::<A>(),
            has::<A>(RAMP),
            |cut_off_angle, inverse_penumbra| {
                let angle = ramp_angle::<A>(w2, s2, x, n);
                let below_cut_off = (cut_off_angle as i64 - angle).max(0) as u64;
                inverse_penumbra
                    .mul_shifted(below_cut_off, 0, one::<A>())
                    .min(one::<A>())
            },
        )
    }
}

impl FalloffWidth for Wide {
    const FORM: falloff::Form = falloff::Form {
        sum_bits: 32,
        mantissa_bits: 32,
        round_c1: false,
    };

    fn attenuation<A: Arithmetic>(falloff: &Falloff, n: &Normalised) -> u64 {
        const SUM_BITS: u32 = <Wide as FalloffWidth>::FORM.sum_bits;
        let cap = const { <Wide as FalloffWidth>::FORM.cap(A::LEVEL_BITS) };
        let Falloff { c1, c2, c3, .. } = *falloff;
        let n2 = norm2(&n.u);
        let mut sum = c1;
        if c2.mant != 0 {
            // dL = |u| · 2^(exp − RAW_BITS) world units.
            let shift = n.exp - RAW_BITS + SUM_BITS as i32;
            let t = c2.mul_shifted(length(n2, inverse_length(n)), shift, cap);
            sum = sum.saturating_add(t);
        }
        if c3.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); keep n2's top 32 bits.
            let j = fixmath::bit_length64(n2).saturating_sub(32);
            let shift = j as i32 + 2 * (n.exp - RAW_BITS) + SUM_BITS as i32;
            let t = c3.mul_shifted(n2 >> j, shift, cap);
            sum = sum.saturating_add(t);
        }
        if sum <= 1 << SUM_BITS {
            one::<A>()
        } else {
            // 2^32 / sum, with sum > 2^32.
            fixmath::quotient(1 << SUM_BITS, sum.min(cap), A::FRAC_BITS)
        }
    }
}

impl RadiusWidth for Wide {
    const R2_BITS: u32 = 62;

    fn contains(radius: &Radius, n: &Normalised) -> bool {
        match *radius {
            Radius::Unbounded => true,
            Radius::Bounded { r2, r2_exp, .. } => {
                // n2 ≤ |v|² / 4^exp, so comparing against ⌊r² / 4^exp⌋ keeps every lit point.
                let limit = fixmath::shift_saturating(r2, r2_exp - 2 * n.exp, u64::MAX);
                norm2(&n.u) <= limit
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::precise::Precise;
    use crate::tier::cone::offsets_at_angles;

    /// Offsets at every angle of the first quadrant from three axes: the ramp's angle is within
    /// its bound of the exact angle between the offset and the unrounded direction, and |u| from
    /// the shared reciprocal within 3e-8 relative.
    #[test]
    fn ramp_angle_and_length_are_close() {
        let frac = Precise::FRAC_BITS;
        let (mut angle, mut error) = (0.0f64, 0.0f64);
        for (u, d, exact) in offsets_at_angles(Precise::OPERAND_BITS) {
            let s = dot(&u, &d);
            if s <= 0 {
                continue;
            }
            let x = (s >> Precise::OPERAND_BITS) as u64;
            let w2 = cross_norm2::<Precise>(&u, &d);
            let n = Normalised::new(u, 0);
            let got = ramp_angle::<Precise>(w2, x * x, x, &n);
            angle = angle.max((got as f64 / (1u64 << frac) as f64 - exact).abs());
            let got = length(norm2(&u), inverse_length(&n)) as f64;
            error = error.max((got / libm::sqrt(norm2(&u) as f64) - 1.0).abs());
        }
        assert!(angle <= 4e-7, "{angle}");
        assert!(error <= 3e-8, "{error}");
    }
}
