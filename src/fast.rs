//! The `fast` tier: 8-bit output for LED pixels, built on 16-bit operands.
//!
//! Contract ([`CONTRACT`]): output within q = 2⁻⁸ of the exact value at a point within 2⁻¹⁰ rad in
//! angle, 2⁻¹⁰ relative in distance and 2⁻¹⁶ in position (the point format's resolution).
//!
//! Per point, the offset from the light is normalised to operands below 2¹⁴ and the unit
//! direction held in Q14, so every dot- and cross-product term is one 16×16 → 32-bit multiply
//! (a single `MULS` on a Cortex-M0). Angles and factors inside the kernel are Q15.

use crate::contract::Contract;
use crate::format::U8F8;
use crate::tier::{private::Arithmetic, Tier};

/// The `fast` tier (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fast;

/// A light compiled for the `fast` tier.
pub type Light = crate::tier::Light<Fast>;

/// The `fast` tier's output: [0, 1] in steps of 2⁻⁸; 1.0 is 256 raw.
pub type Level = U8F8;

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
    type Level = Level;

    fn level(raw: u32) -> Level {
        Level::from_bits(raw as u16)
    }

    fn level_to_f64(level: Level) -> f64 {
        level.to_num()
    }
}

impl Arithmetic for Fast {
    const OPERAND_BITS: u32 = 14;
    const PRODUCT_SHIFT: u32 = 0;
    const FRAC_BITS: u32 = 15;
    const LEVEL_BITS: u32 = 8;
    // Fitted (weighted least squares, minimax on [0, 1]); the exhaustive test over all Q15
    // arguments measures at most 1.8e-4 rad of error.
    const ATAN: &'static [i64] = &[32742, -10524, 4793, -1278];

    fn mul(a: i32, b: i32) -> i64 {
        // Both operands are below 2^14 in magnitude: a 32-bit product cannot overflow.
        (a * b) as i64
    }
}
