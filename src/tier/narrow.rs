//! The narrow width (the `fast` tier): normalised operands and unit directions within 2¹⁴ in
//! magnitude, so that every dot- and cross-product term is one 32-bit multiply (a single `MULS`
//! on a Cortex-M0) and every sum of three fits an i32. Angles and factors are Q15; edges
//! are in the tangent form, the attenuation sum in Q16. Inside the ramp and for the attenuation's
//! distance, one reciprocal square root of |u|² serves both: θ is the arcsine of the smaller of
//! sin θ and cos θ, each one product with 1/|u|, and |u| is |u|² times it.

use super::arith::{half_pi, has, one, Arithmetic, ConeWidth, FalloffWidth, RadiusWidth, RAMP};
use super::cone::{self, Cone};
use super::falloff::{self, Falloff};
use super::offset::Normalised;
use super::radius::Radius;
use crate::fixmath;
use crate::placement::RAW_BITS;

/// The narrow width's cone, falloff and radius.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Narrow {}

/// v·d and the components of v × d are scaled by 2^-13 before they are squared:
/// |v|·|d| < √3·2^28, so the sum of the squares stays below 3·2^30.
pub(crate) const PRODUCT_SHIFT: u32 = 13;

/// 1/|u| ≈ r · 2^(j − 30) as `(r, j)` ([`fixmath::rsqrt30`] of |u|², which lies in
/// [2^26, 3·2^28) for an offset normalised to 14 bits): shared by the ramp's angle and the
/// attenuation's distance, found at most once per point.
#[inline(always)]
fn inverse_length(n: &Normalised) -> (u32, u32) {
    n.inverse_length(|u| fixmath::rsqrt30(fixmath::norm2_32(u)))
}

/// 2|u| in [2^14, 2^16) from |u|² = `n2` and 1/|u| ≈ r · 2^(j − 30) (`inverse`): n2·r·2^(j − 29),
/// within 1.2e-4 relative. It can fall by one unit of r (2^-15 relative) where r steps down by
/// one as n2 grows by one, so it is non-decreasing only at steps of n2 above 2^-14 relative.
#[inline(always)]
fn twice_length(n2: u32, (r, j): (u32, u32)) -> u32 {
    fixmath::mul_hi16(n2, r) >> (13 - j)
}

/// θ in Q15 for a point inside the ramp, from the cone's squares `w2` = (|u × d| ≫ 13)² and
/// `s2` = x², x = (u·d) ≫ 13 (both 2|u| times the sine and the cosine, |d| being 2^14): the
/// arcsine of the smaller of sin θ and cos θ, each one product with 1/|u|. `coeffs` are asin's
/// series on [0, 0.708] in Q15, `half_pi` is π/2 in Q15. Within 3.5e-4 rad of the angle between
/// u and the unrounded direction (the square root, the reciprocal, d's rounding to Q14, the
/// truncation of the squares and the series together, as the test's sweep measures; the
/// kernel decides the cone's edges before, in the tangent form, and a row's ramp points leave
/// them to [`ramp_spot`]'s clamp).
#[inline(always)]
fn ramp_angle(
    w2: u32,
    s2: u32,
    x: u32,
    (r, j): (u32, u32),
    coeffs: &[i32; 4],
    half_pi: i32,
) -> i32 {
    if w2 <= s2 {
        // θ ≤ π/4, up to the squares' truncation. √w2 ≈ y·2^-k with y < 2^16, so y·r < 2^32;
        // sin θ = y·2^-k · r·2^(j − 30) / 2.
        if w2 == 0 {
            return 0;
        }
        let (y, k) = fixmath::sqrt32(w2);
        fixmath::series15((y * r) >> (16 + k - j), coeffs)
    } else {
        // θ > π/4: cos θ = x · r·2^(j − 30) / 2, with x·r ≤ 2^31 (1 + 2e-4).
        half_pi - fixmath::series15((x * r) >> (16 - j), coeffs)
    }
}

impl ConeWidth for Narrow {
    const FORM: cone::Form = cone::Form::Tangent;

    /// For |u_i|, |d_i| ≤ 2^14 and s = u·d > 0.
    fn spot<A: Arithmetic>(cone: &Cone, n: &Normalised, d: &[i32; 3], s: i64) -> u64 {
        // Compiling for this width gives the tangent form.
        let Cone::Tangent(beam) = cone else {
            return 0;
        };
        let s = s as i32;
        let (w2, s2) = fixmath::cone_squares(&n.u, d, s, PRODUCT_SHIFT);
        let x = s as u32 >> PRODUCT_SHIFT;
        beam.spot(
            (w2, s2),
            one::<A>(),
            has::<A>(RAMP),
            |cut_off_angle, inverse_penumbra| {
                ramp_spot::<A>(
                    cut_off_angle,
                    inverse_penumbra,
                    (w2, s2, x),
                    inverse_length(n),
                )
            },
        )
    }
}

/// The ramp's factor (cutOffAngle − θ) / (cutOffAngle − beamWidth), clamped to [0, 1], from a
/// point's cone squares and x (as [`ramp_angle`] takes them) and 1/|u| ≈ r · 2^(j − 30): 0 from
/// cutOffAngle on and 1 within beamWidth, each up to θ's error (3.5e-4 rad), so that it decides
/// the cone's edges within the angle contract without them (as a row's points take it).
#[inline(always)]
pub(crate) fn ramp_spot<A: Arithmetic>(
    cut_off_angle: i32,
    inverse_penumbra: fixmath::Scaled,
    (w2, s2, x): (u32, u32, u32),
    inverse: (u32, u32),
) -> u64 {
    let angle = ramp_angle(
        w2,
        s2,
        x,
        inverse,
        const { &fixmath::series_q15(A::ARC) },
        const { half_pi::<A>() as i32 },
    );
    let below_cut_off = (cut_off_angle - angle).max(0) as u32;
    let fixmath::Scaled { mant, exp } = inverse_penumbra;
    fixmath::shift_saturating32(below_cut_off * mant, exp, one::<A>() as u32) as u64
}

/// 1 / max(c1 + c2·dL + c3·dL², 1) in Q`FRAC_BITS` for an offset u of |u|² = `n2` (in
/// [2^26, 3·2^28]) and exponent `exp` (dL = |u| · 2^(exp − RAW_BITS) world units), with 1/|u|
/// as `inverse` where it is known (found from n2 where c2 needs it and it is not). Out of line:
/// the points and the rows share one copy.
#[inline(never)]
pub(crate) fn attenuation_at<A: Arithmetic>(
    falloff: &Falloff,
    n2: u32,
    exp: i32,
    inverse: Option<(u32, u32)>,
) -> u64 {
    const SUM_BITS: u32 = <Narrow as FalloffWidth>::FORM.sum_bits;
    let cap = const { <Narrow as FalloffWidth>::FORM.cap(A::LEVEL_BITS) as u32 };
    // c1 is at most the cap, below 2^32.
    let mut sum = falloff.c1 as u32;
    let (c2, c3) = (falloff.c2, falloff.c3);
    if c2.mant != 0 {
        // dL = |u| · 2^(exp − RAW_BITS) world units, |u| ≈ y / 2.
        let inverse = inverse.unwrap_or_else(|| fixmath::rsqrt30(n2));
        let y = twice_length(n2, inverse);
        let shift = c2.exp + exp - 1 - RAW_BITS + SUM_BITS as i32;
        sum = sum.saturating_add(fixmath::shift_saturating32(c2.mant * y, shift, cap));
    }
    if c3.mant != 0 {
        // dL² = n2 · 2^(2·exp − 2·RAW_BITS); mul_hi16 takes 2^16 off.
        let shift = c3.exp + 2 * (exp - RAW_BITS) + 16 + SUM_BITS as i32;
        let t = fixmath::mul_hi16(n2, c3.mant);
        sum = sum.saturating_add(fixmath::shift_saturating32(t, shift, cap));
    }
    if sum <= 1 << SUM_BITS {
        one::<A>()
    } else {
        // 2^16 / sum in Q15, with sum > 2^16.
        fixmath::recip_q15(sum.min(cap)) as u64
    }
}

/// |u|² = `n2` ≤ r² for an offset of exponent `exp`, never excluding a point at or inside the
/// radius.
#[inline(always)]
pub(crate) fn within(radius: &Radius, n2: u32, exp: i32) -> bool {
    match *radius {
        Radius::Unbounded => true,
        Radius::Bounded { r2, r2_exp, .. } => {
            // n2 ≤ |v|² / 4^exp (< 3·2^28), so comparing against ⌊r² / 4^exp⌋ keeps every lit
            // point; r2 has 32 bits.
            n2 <= fixmath::shift_saturating32(r2 as u32, r2_exp - 2 * exp, u32::MAX)
        }
    }
}

impl FalloffWidth for Narrow {
    const FORM: falloff::Form = falloff::Form {
        sum_bits: 16,
        mantissa_bits: 16,
        round_c1: true,
    };

    /// For |u_i| < 2^14.
    fn attenuation<A: Arithmetic>(falloff: &Falloff, n: &Normalised) -> u64 {
        attenuation_at::<A>(
            falloff,
            fixmath::norm2_32(&n.u),
            n.exp,
            n.known_inverse_length(),
        )
    }
}

impl RadiusWidth for Narrow {
    const R2_BITS: u32 = 32;

    #[inline(always)]
    fn contains(radius: &Radius, n: &Normalised) -> bool {
        within(radius, fixmath::norm2_32(&n.u), n.exp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fast::Fast;
    use crate::tier::cone::offsets_at_angles;

    /// Across the whole range of |u|² (every interval of the reciprocal's table at a dense
    /// stride): 2|u| within its bound, and never lower 2^-14 (relative) further on.
    #[test]
    fn twice_length_is_close_and_rises() {
        let mut worst = 0.0f64;
        for n2 in (1u32 << 26..3 << 28).step_by(997) {
            let y = twice_length(n2, fixmath::rsqrt30(n2));
            assert!((1 << 14..1 << 16).contains(&y), "{n2}");
            worst = worst.max((y as f64 / (2.0 * (n2 as f64).sqrt()) - 1.0).abs());
            let further = n2 + (n2 >> 14);
            assert!(
                twice_length(further, fixmath::rsqrt30(further)) >= y,
                "{n2}"
            );
        }
        assert!(worst <= 1.2e-4, "{worst}");
    }

    /// Offsets at every angle of the first quadrant from three axes: the ramp's angle is within
    /// its bound of the exact angle between the offset and the unrounded direction.
    #[test]
    fn ramp_angle_is_close() {
        let coeffs = fixmath::series_q15(Fast::ARC);
        let half_pi = half_pi::<Fast>() as i32;
        let mut worst = 0.0f64;
        for (u, d, exact) in offsets_at_angles(14) {
            let s = fixmath::dot32(&u, &d);
            if s <= 0 {
                continue;
            }
            let (w2, s2) = fixmath::cone_squares(&u, &d, s, PRODUCT_SHIFT);
            let inverse = fixmath::rsqrt30(fixmath::norm2_32(&u));
            let got = ramp_angle(w2, s2, s as u32 >> PRODUCT_SHIFT, inverse, &coeffs, half_pi);
            worst = worst.max((got as f64 / 32768.0 - exact).abs());
        }
        assert!(worst <= 3.5e-4, "{worst}");
    }
}
