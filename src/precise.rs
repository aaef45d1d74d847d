//! The `precise` tier: 16-bit output for DMX and 16-bit PWM.
//!
//! Contract ([`CONTRACT`]): output within q = 2⁻¹⁶ of the exact value at a point within 2⁻¹⁶ rad in
//! angle, 2⁻¹⁶ relative in distance and 2⁻¹⁶ in position (the point format's resolution).
//!
//! Points are [`Point`](crate::Point)s: `I16F16` world coordinates, range [−32768, 32768),
//! resolution 2⁻¹⁶. Every value the format holds is evaluated within the contract; a coordinate
//! outside it cannot be expressed ([`point_from_f64`](crate::point_from_f64) saturates,
//! [`try_point_from_f64`](crate::try_point_from_f64) refuses).
//!
//! Per point, the offset from the light is normalised to 30-bit operands and the unit direction
//! held in Q30, with 64-bit products; angles and factors inside the kernel are Q30.

use crate::contract::Contract;
use crate::tier::arith::{Arithmetic, Tier};
use crate::tier::wide::Wide;

/// The `precise` tier (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Precise;

/// A light compiled for the `precise` tier.
pub type Light = crate::tier::Light<Precise>;

/// The `precise` tier's output: [0, 1] in steps of 2⁻¹⁶; 1.0 is 65 536 raw.
pub type Level = crate::tier::Level<Precise>;

/// The `precise` tier's accuracy contract.
pub const CONTRACT: Contract = Contract {
    output_step: 1.0 / 65536.0,
    angle: 1.0 / 65536.0,
    distance: 1.0 / 65536.0,
    position: crate::format::POINT_RESOLUTION,
};

impl Tier for Precise {
    const NAME: &'static str = "precise";
    const CONTRACT: Contract = CONTRACT;
}

impl Arithmetic for Precise {
    type Raw = u32;
    const RAW_ZERO: u32 = 0;
    const RAW_ONE: u32 = 1 << Self::LEVEL_BITS;
    const OPERAND_BITS: u32 = 30;
    const FRAC_BITS: u32 = 30;
    const LEVEL_BITS: u32 = 16;
    // asin(t) = t·P(t²), fitted (iteratively reweighted least squares, near-minimax on
    // [0, 0.7072], 3.2e-7 rad); the dense test measures at most 3.3e-7 rad in Q30.
    const ARC: &'static [i64] = &[
        1073735771, 179271007, 75920198, 76276522, -47803171, 119316296,
    ];

    type Cone = Wide;
    type Falloff = Wide;
    type Radius = Wide;

    #[inline(always)]
    fn dot(u: &[i32; 3], d: &[i32; 3]) -> i64 {
        crate::tier::wide::dot(u, d)
    }

    #[inline(always)]
    fn mul_frac(a: u64, b: u64) -> u64 {
        // Both ≤ 2^30.
        crate::fixmath::mul_wide(a as u32, b as u32) >> Self::FRAC_BITS
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixmath::series;

    /// 2^20 + 1 arguments evenly over [0, 0.7072]: the documented 3.3e-7 rad bound, and
    /// monotone; the coefficients meet [`series`]' bound.
    #[test]
    fn asin_dense() {
        assert!(Precise::ARC.iter().map(|c| c.abs()).sum::<i64>() < 1 << 31);
        let frac = Precise::FRAC_BITS;
        let top = 0.7072 * (1u64 << frac) as f64;
        let (mut worst, mut previous) = (0.0f64, 0);
        for i in 0..=1i64 << 20 {
            let t = (top * i as f64 / (1u64 << 20) as f64) as i64;
            let got = series(t, Precise::ARC, frac);
            assert!(got >= previous, "asin decreased at {t}");
            previous = got;
            let x = t as f64 / (1u64 << frac) as f64;
            worst = worst.max((got as f64 / (1u64 << frac) as f64 - libm::asin(x)).abs());
        }
        assert!(worst <= 3.3e-7, "{worst}");
    }
}
