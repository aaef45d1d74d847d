//! The attenuation: 1 / max(c1 + c2·dL + c3·dL², 1), dL the distance from the light.
//!
//! The sum is held in fixed point with its coefficients scaled per light, capped where 1/sum is
//! below a quarter of a level, and its reciprocal taken without a division. A light whose
//! attenuation is 1 throughout its radius never evaluates it per point.

use super::arith::{is_narrow, norm2, one, Tier};
use super::offset::Normalised;
use crate::fixmath::{self, Scaled, Scaled16};
use crate::math;
use crate::placement::RAW_BITS;

/// The attenuation coefficients: c1 in Q32 (saturated at the cap), c2 and c3 scaled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Falloff {
    c1: u64,
    c2: Scaled,
    c3: Scaled,
    /// The 32-bit kernel's form: c1 in Q16 (saturated at its cap), c2 and c3 to 16 bits.
    c1_16: u32,
    c2_16: Scaled16,
    c3_16: Scaled16,
    /// Whether the attenuation can be below 1 inside the radius. When it cannot, the light's
    /// per-point path never evaluates it (`Light::attenuation` still can, beyond the radius).
    pub within_radius: bool,
}

/// Attenuation sums are held in Q32 and capped where 1/sum is below a quarter of a level.
const SUM_BITS: u32 = 32;

const fn sum_cap<T: Tier>() -> u64 {
    1 << (SUM_BITS + T::LEVEL_BITS + 2)
}

/// The 32-bit kernel holds attenuation sums in Q16, capped alike.
const SUM16_BITS: u32 = 16;

const fn sum_cap16<T: Tier>() -> u32 {
    // Only a narrow tier (8-bit levels) uses it; a wider one gets a cap it never reads.
    let bits = SUM16_BITS + T::LEVEL_BITS + 2;
    if bits >= 32 {
        u32::MAX
    } else {
        1 << bits
    }
}

impl Falloff {
    /// The falloff of coefficients (c1, c2, c3) for lengths in the light's evaluation frame, and
    /// a light of `radius` there.
    pub(crate) const fn new<T: Tier>(c1: f64, c2: f64, c3: f64, radius: f64) -> Falloff {
        let cap = sum_cap::<T>();
        let c1_sum = math::ldexp(c1, SUM_BITS as i32);
        let cap16 = sum_cap16::<T>();
        let c1_16 = math::ldexp(c1, SUM16_BITS as i32);
        Falloff {
            c1: if c1_sum >= cap as f64 {
                cap
            } else {
                c1_sum as u64
            },
            c2: Scaled::from_f64(c2),
            c3: Scaled::from_f64(c3),
            c1_16: if c1_16 >= cap16 as f64 {
                cap16
            } else {
                math::round(c1_16) as u32
            },
            c2_16: Scaled16::from_scaled(Scaled::from_f64(c2)),
            c3_16: Scaled16::from_scaled(Scaled::from_f64(c3)),
            // Monotone in dL, so the largest sum inside the radius is at the radius.
            within_radius: c1 + c2 * radius + c3 * radius * radius > 1.0,
        }
    }

    /// 1 / max(c1 + c2·dL + c3·dL², 1) in Q`FRAC_BITS`.
    pub(crate) fn attenuation<T: Tier>(&self, n: &Normalised) -> u64 {
        if is_narrow::<T>() {
            return self.attenuation_narrow::<T>(n);
        }
        let Falloff { c1, c2, c3, .. } = *self;
        let cap = sum_cap::<T>();
        let n2 = norm2::<T>(&n.u);
        let mut sum = c1;
        if c2.mant != 0 {
            // dL = √n2 · 2^(exp − RAW_BITS) world units.
            let shift = n.exp - RAW_BITS + SUM_BITS as i32;
            let t = c2.mul_shifted(fixmath::isqrt(n2), shift, cap);
            sum = sum.saturating_add(t);
        }
        if c3.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); keep n2's top 32 bits.
            let j = (64 - n2.leading_zeros()).saturating_sub(32);
            let shift = j as i32 + 2 * (n.exp - RAW_BITS) + SUM_BITS as i32;
            let t = c3.mul_shifted(n2 >> j, shift, cap);
            sum = sum.saturating_add(t);
        }
        if sum <= 1 << SUM_BITS {
            one::<T>()
        } else {
            // 2^32 / sum, with sum > 2^32.
            fixmath::quotient(1 << SUM_BITS, sum.min(cap), T::FRAC_BITS)
        }
    }

    /// [`Falloff::attenuation`] in 32-bit arithmetic, for a narrow tier (|u_i| < 2^14).
    #[inline(always)]
    fn attenuation_narrow<T: Tier>(&self, n: &Normalised) -> u64 {
        let cap = sum_cap16::<T>();
        let n2 = fixmath::norm2_32(&n.u);
        let mut sum = self.c1_16;
        if self.c2_16.mant != 0 {
            // dL = √n2 · 2^(exp − RAW_BITS) world units, √n2 ≈ y·2^-k (n2 > 0: u ≠ 0).
            let (y, k) = fixmath::sqrt32(n2);
            let shift = self.c2_16.exp + n.exp - k as i32 - RAW_BITS + SUM16_BITS as i32;
            sum = sum.saturating_add(fixmath::shift_saturating32(self.c2_16.mant * y, shift, cap));
        }
        if self.c3_16.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); mul_hi16 takes 2^16 off.
            let shift = self.c3_16.exp + 2 * (n.exp - RAW_BITS) + 16 + SUM16_BITS as i32;
            let t = fixmath::mul_hi16(n2, self.c3_16.mant);
            sum = sum.saturating_add(fixmath::shift_saturating32(t, shift, cap));
        }
        if sum <= 1 << SUM16_BITS {
            one::<T>()
        } else {
            // 2^16 / sum in Q15, with sum > 2^16.
            fixmath::recip_q15(sum.min(cap)) as u64
        }
    }
}
