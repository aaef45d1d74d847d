//! The narrow width (the `fast` tier): normalised operands and unit directions within 2¹⁴ in
//! magnitude, so that every dot- and cross-product term is one 32-bit multiply (a single `MULS`
//! on a Cortex-M0) and every sum of three fits an i32. Angles and factors are Q15; edges
//! are in the tangent form, the attenuation sum in Q16.

use super::arith::{half_pi, one, Arithmetic, ConeWidth, FalloffWidth, RadiusWidth};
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
const PRODUCT_SHIFT: u32 = 13;

impl ConeWidth for Narrow {
    const FORM: cone::Form = cone::Form::Tangent;

    /// For |u_i|, |d_i| ≤ 2^14 and s = u·d > 0.
    fn spot<A: Arithmetic>(cone: &Cone, u: &[i32; 3], d: &[i32; 3], s: i64) -> u64 {
        // Compiling for this width gives the tangent form.
        let Cone::Tangent(beam) = cone else {
            return 0;
        };
        let s = s as i32;
        let (w2, s2) = fixmath::cone_squares(u, d, s, PRODUCT_SHIFT);
        let x = s as u32 >> PRODUCT_SHIFT;
        beam.spot((w2, s2), one::<A>(), |cut_off_angle, inverse_penumbra| {
            let angle = fixmath::atan2_q15(
                w2,
                x,
                const { &fixmath::atan_q15(A::ATAN) },
                const { half_pi::<A>() as i32 },
            );
            let below_cut_off = (cut_off_angle - angle).max(0) as u32;
            let fixmath::Scaled { mant, exp } = inverse_penumbra;
            fixmath::shift_saturating32(below_cut_off * mant, exp, one::<A>() as u32) as u64
        })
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
        const SUM_BITS: u32 = <Narrow as FalloffWidth>::FORM.sum_bits;
        let cap = const { <Narrow as FalloffWidth>::FORM.cap(A::LEVEL_BITS) as u32 };
        let n2 = fixmath::norm2_32(&n.u);
        // c1 is at most the cap, below 2^32.
        let mut sum = falloff.c1 as u32;
        let (c2, c3) = (falloff.c2, falloff.c3);
        if c2.mant != 0 {
            // dL = √n2 · 2^(exp − RAW_BITS) world units, √n2 ≈ y·2^-k (n2 > 0: u ≠ 0).
            let (y, k) = fixmath::sqrt32(n2);
            let shift = c2.exp + n.exp - k as i32 - RAW_BITS + SUM_BITS as i32;
            sum = sum.saturating_add(fixmath::shift_saturating32(c2.mant * y, shift, cap));
        }
        if c3.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); mul_hi16 takes 2^16 off.
            let shift = c3.exp + 2 * (n.exp - RAW_BITS) + 16 + SUM_BITS as i32;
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
}

impl RadiusWidth for Narrow {
    const R2_BITS: u32 = 32;

    fn contains(radius: &Radius, n: &Normalised) -> bool {
        match *radius {
            Radius::Unbounded => true,
            Radius::Bounded { r2, r2_exp, .. } => {
                // n2 ≤ |v|² / 4^exp (< 3·2^28), so comparing against ⌊r² / 4^exp⌋ keeps every
                // lit point; r2 has 32 bits.
                let limit = fixmath::shift_saturating32(r2 as u32, r2_exp - 2 * n.exp, u32::MAX);
                fixmath::norm2_32(&n.u) <= limit
            }
        }
    }
}
