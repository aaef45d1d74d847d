//! The wide width (the `precise` tier): normalised operands and unit directions within 2³⁰ in
//! magnitude, with 64-bit products. Angles and factors are Q`FRAC_BITS` (Q30); edges are in
//! the squares form, the attenuation sum in Q32.

use super::arith::{half_pi, one, Arithmetic, ConeWidth, FalloffWidth, RadiusWidth};
use super::cone::{self, Cone};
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
        beam.spot((w2, s2), one::<A>(), |cut_off_angle, inverse_penumbra| {
            let angle = fixmath::atan2_first_quadrant(
                fixmath::sqrt64(w2),
                x,
                A::ARC,
                A::FRAC_BITS,
                const { half_pi::<A>() },
            );
            let below_cut_off = (cut_off_angle as i64 - angle).max(0) as u64;
            inverse_penumbra
                .mul_shifted(below_cut_off, 0, one::<A>())
                .min(one::<A>())
        })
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
            // dL = √n2 · 2^(exp − RAW_BITS) world units.
            let shift = n.exp - RAW_BITS + SUM_BITS as i32;
            let t = c2.mul_shifted(fixmath::sqrt64(n2), shift, cap);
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
