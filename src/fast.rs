//! The `fast` tier: 8-bit output for LED pixels, built on 16-bit operands.
//!
//! Contract ([`CONTRACT`]): output within q = 2⁻⁸ of the exact value at a point within 2⁻¹⁰ rad in
//! angle, 2⁻¹⁰ relative in distance and 2⁻¹⁶ in position (the point format's resolution).
//!
//! Points are [`Point`](crate::Point)s: `I16F16` world coordinates, range [−32768, 32768),
//! resolution 2⁻¹⁶. Every value the format holds is evaluated within the contract; a coordinate
//! outside it cannot be expressed ([`point_from_f64`](crate::point_from_f64) saturates,
//! [`try_point_from_f64`](crate::try_point_from_f64) refuses).
//!
//! Per point, the offset from the light is normalised to operands below 2¹⁴ and the unit
//! direction held in Q14, so every dot- and cross-product term is one 16×16 → 32-bit multiply
//! (a single `MULS` on a Cortex-M0). Angles and factors inside the kernel are Q15, and the cone,
//! the attenuation and the radius test run in 32-bit arithmetic (the narrow width).

use crate::contract::Contract;
use crate::tier::arith::{Arithmetic, Tier};
use crate::tier::narrow::Narrow;

/// The `fast` tier (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Fast;

/// A light compiled for the `fast` tier.
pub type Light = crate::tier::Light<Fast>;

/// The `fast` tier's output: [0, 1] in steps of 2⁻⁸; 1.0 is 256 raw.
pub type Level = crate::tier::Level<Fast>;

/// The `fast` tier's accuracy contract.
pub const CONTRACT: Contract = Contract {
    output_step: 1.0 / 256.0,
    angle: 1.0 / 1024.0,
    distance: 1.0 / 1024.0,
    position: crate::format::POINT_RESOLUTION,
};

impl Tier for Fast {
    const NAME: &'static str = "fast";
    const CONTRACT: Contract = CONTRACT;
}

impl Arithmetic for Fast {
    type Raw = u16;
    const RAW_ZERO: u16 = 0;
    const RAW_ONE: u16 = 1 << Self::LEVEL_BITS;
    const OPERAND_BITS: u32 = 14;
    const FRAC_BITS: u32 = 15;
    const LEVEL_BITS: u32 = 8;
    // asin(t) = t·P(t²), fitted (iteratively reweighted least squares, near-minimax on
    // [0, 0.7085], 1.9e-5 rad); the exhaustive test over the Q15 arguments measures at most
    // 7.3e-5 rad with the coefficients and the evaluation in Q15.
    const ARC: &'static [i64] = &[1073490029, 184983505, 42740484, 127485735];

    type Cone = Narrow;
    type Falloff = Narrow;
    type Radius = Narrow;

    #[inline(always)]
    fn dot(u: &[i32; 3], d: &[i32; 3]) -> i64 {
        // Each term is one 32-bit product, and so is their sum.
        crate::fixmath::dot32(u, d) as i64
    }

    #[inline(always)]
    fn mul_frac(a: u64, b: u64) -> u64 {
        // Both ≤ 2^15: one 32-bit product.
        ((a as u32 * b as u32) >> Self::FRAC_BITS) as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixmath::{series15, series_q15};

    /// Every Q15 argument up to 0.7085: the documented 7.3e-5 rad bound, and monotone.
    #[test]
    fn asin_exhaustive() {
        let coeffs = series_q15(Fast::ARC);
        let (mut worst, mut previous) = (0.0f64, 0);
        for t in 0..=23216u32 {
            let got = series15(t, &coeffs);
            assert!(got >= previous, "asin decreased at {t}");
            previous = got;
            let exact = libm::asin(t as f64 / 32768.0);
            worst = worst.max((got as f64 / 32768.0 - exact).abs());
        }
        assert!(worst <= 7.3e-5, "{worst}");
    }
}
