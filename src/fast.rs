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
    // Fitted (iteratively reweighted least squares, near-minimax on [0, 1], 8.2e-5 rad); the
    // exhaustive test over all Q15 arguments measures at most 9.7e-5 rad with the final rounding.
    const ATAN: &'static [i64] = &[1072897723, -344859641, 157051857, -41862524];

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
    use crate::fixmath::{atan2_first_quadrant, atan_unit};

    /// Every Q15 argument of the polynomial: the documented 9.7e-5 rad bound, and monotone; the
    /// coefficients meet [`atan_unit`]'s bound.
    #[test]
    fn atan_exhaustive() {
        assert!(Fast::ATAN.iter().map(|c| c.abs()).sum::<i64>() < 1 << 31);
        let frac = Fast::FRAC_BITS;
        let (mut worst, mut previous) = (0.0f64, 0);
        for t in 0..=1i64 << frac {
            let x = t as f64 / (1 << frac) as f64;
            let raw = atan_unit(t, Fast::ATAN, frac);
            assert!(raw >= previous, "atan decreased at {t}");
            previous = raw;
            worst = worst.max((raw as f64 / (1 << frac) as f64 - libm::atan(x)).abs());
        }
        assert!(worst <= 9.7e-5, "{worst}");
    }

    /// Every 16-bit (x, y) on the border of the first quadrant's square: the folded atan2 is
    /// within the polynomial's bound and never decreases as the angle grows.
    #[test]
    fn atan2_exhaustive_on_the_square() {
        let frac = Fast::FRAC_BITS;
        let half_pi = libm::round(core::f64::consts::FRAC_PI_2 * (1 << frac) as f64) as i64;
        let side = 1u64 << 15;
        let mut previous = -1;
        let border = (0..=side)
            .map(|y| (y, side))
            .chain((0..side).rev().map(|x| (side, x)));
        for (y, x) in border.filter(|&(_, x)| x > 0) {
            let got = atan2_first_quadrant(y, x, Fast::ATAN, frac, half_pi);
            let exact = libm::atan2(y as f64, x as f64);
            // The polynomial's bound plus the quotient's truncation to Q15.
            assert!((got as f64 / (1 << frac) as f64 - exact).abs() <= 9.7e-5 + 3.1e-5);
            assert!(got >= previous, "atan2 decreased at ({y}, {x})");
            previous = got;
        }
    }
}
