//! The attenuation: 1 / max(c1 + c2·dL + c3·dL², 1), dL the distance from the light.
//!
//! The sum is held in fixed point, Q`sum_bits` of the width's [`Form`], with the coefficients
//! scaled per light, capped where 1/sum is below a quarter of a level, and its reciprocal taken
//! without a division. A light whose attenuation is 1 throughout its radius never evaluates it
//! per point. The per-point evaluations are the widths' (`narrow`, `wide`).

use crate::fixmath::Scaled;
use crate::math;

/// How a width holds the attenuation: the sum in Q`sum_bits`, c2 and c3 to `mantissa_bits`
/// significant bits, c1 rounded to the nearest unit of the sum (`round_c1`) or truncated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Form {
    pub sum_bits: u32,
    pub mantissa_bits: u32,
    pub round_c1: bool,
}

impl Form {
    /// The largest sum held, for levels of `level_bits`: where 1/sum is below a quarter of a
    /// level.
    pub const fn cap(&self, level_bits: u32) -> u64 {
        1 << (self.sum_bits + level_bits + 2)
    }
}

/// The attenuation coefficients in their width's [`Form`]: c1 in Q`sum_bits` (saturated at the
/// cap), c2 and c3 scaled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Falloff {
    pub(crate) c1: u64,
    pub(crate) c2: Scaled,
    pub(crate) c3: Scaled,
    /// Whether the attenuation can be below 1 inside the radius. When it cannot, the light's
    /// per-point path never evaluates it (`Light::attenuation` still can, beyond the radius).
    pub(crate) within_radius: bool,
}

impl Falloff {
    /// The falloff of coefficients (c1, c2, c3) for lengths in the light's evaluation frame and
    /// a light of `radius` there, in `form`, for levels of `level_bits`.
    pub(crate) const fn new(
        [c1, c2, c3]: [f64; 3],
        radius: f64,
        form: Form,
        level_bits: u32,
    ) -> Falloff {
        let cap = form.cap(level_bits);
        let c1_sum = math::ldexp(c1, form.sum_bits as i32);
        Falloff {
            c1: if c1_sum >= cap as f64 {
                cap
            } else if form.round_c1 {
                math::round(c1_sum) as u64
            } else {
                c1_sum as u64
            },
            c2: Scaled::from_f64(c2).rounded(form.mantissa_bits),
            c3: Scaled::from_f64(c3).rounded(form.mantissa_bits),
            // Monotone in dL, so the largest sum inside the radius is at the radius.
            within_radius: c1 + c2 * radius + c3 * radius * radius > 1.0,
        }
    }
}
