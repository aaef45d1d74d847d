//! The tier traits and the Q-format helpers every part of the kernel shares.
//!
//! [`Tier`] is public: a tier's name, contract and level type. Its sealed supertrait
//! [`Arithmetic`] holds the numeric parameters of the kernel: the operand width, the fraction bits
//! of angles and factors (Q`FRAC_BITS`) and of the output level, and the arctangent polynomial.

use crate::contract::Contract;
use crate::fixmath;
use crate::math::{self, HALF_PI};
use core::fmt;

/// A fixed-point tier: its contract and its output type.
pub trait Tier: Arithmetic {
    /// The tier's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// The tier's accuracy contract.
    const CONTRACT: Contract;
    /// The output type: a level in [0, 1] with the contract's output step.
    type Level: Copy + Ord + fmt::Debug;
    /// A level from its raw bits, `raw` ≤ 2^`LEVEL_BITS` (1.0).
    fn level(raw: u32) -> Self::Level;
    /// The level as f64.
    fn level_to_f64(level: Self::Level) -> f64;
    /// The level's raw bits (2^`LEVEL_BITS` is 1.0).
    fn raw(level: Self::Level) -> u32;
    /// Full scale (1.0) in raw bits.
    const FULL_SCALE: u32 = 1 << <Self as Arithmetic>::LEVEL_BITS;
}

/// The numeric parameters of a tier's kernel (sealed: the module is private to the crate).
pub trait Arithmetic: Copy + core::fmt::Debug + PartialEq {
    /// Normalised operands and unit directions have magnitude ≤ 2^OPERAND_BITS.
    const OPERAND_BITS: u32;
    /// Right shift applied to dot and cross products before they are squared.
    const PRODUCT_SHIFT: u32;
    /// Fraction bits of angles and factors inside the kernel.
    const FRAC_BITS: u32;
    /// Fraction bits of the output level.
    const LEVEL_BITS: u32;
    /// atan(t) = t·P(t²) on [0, 1]: P's coefficients in Q30, lowest order first.
    const ATAN: &'static [i64];
    /// The product of two operands (each ≤ 2^OPERAND_BITS in magnitude).
    fn mul(a: i32, b: i32) -> i64;
}

/// Whether tier `T` runs the 32-bit kernel: operands and directions within 2^14 in magnitude, so
/// every dot- and cross-product term is one 32-bit multiply and every sum of three fits an i32.
pub(crate) const fn is_narrow<T: Tier>() -> bool {
    T::OPERAND_BITS <= 14
}

/// 1 in Q`FRAC_BITS`.
pub(crate) const fn one<T: Tier>() -> u64 {
    1 << T::FRAC_BITS
}

/// π/2 in Q`FRAC_BITS`.
pub(crate) const fn half_pi<T: Tier>() -> i64 {
    math::round(math::ldexp(HALF_PI, T::FRAC_BITS as i32))
}

/// x in [0, 1] as Q`FRAC_BITS`, rounded.
pub(crate) const fn fraction<T: Tier>(x: f64) -> u64 {
    math::round(math::ldexp(x, T::FRAC_BITS as i32)) as u64
}

/// a·b for a, b in Q`FRAC_BITS` ≤ 1.
#[inline(always)]
pub(crate) const fn mul_frac<T: Tier>(a: u64, b: u64) -> u64 {
    if is_narrow::<T>() {
        // Both ≤ 2^15: one 32-bit product.
        ((a as u32 * b as u32) >> T::FRAC_BITS) as u64
    } else {
        // Both ≤ 2^30.
        fixmath::mul_wide(a as u32, b as u32) >> T::FRAC_BITS
    }
}

/// A Q`FRAC_BITS` factor ≤ 1 rounded to the level's bits.
pub(crate) const fn level_bits<T: Tier>(x: u64) -> u32 {
    let sh = T::FRAC_BITS - T::LEVEL_BITS;
    ((x + (1 << (sh - 1))) >> sh) as u32
}

/// u·d for normalised operands and a unit direction.
#[inline(always)]
pub(crate) fn dot<T: Tier>(u: &[i32; 3], d: &[i32; 3]) -> i64 {
    if is_narrow::<T>() {
        fixmath::dot32(u, d) as i64
    } else {
        T::mul(u[0], d[0]) + T::mul(u[1], d[1]) + T::mul(u[2], d[2])
    }
}

/// |u|² for normalised operands.
pub(crate) fn norm2<T: Tier>(u: &[i32; 3]) -> u64 {
    (T::mul(u[0], u[0]) + T::mul(u[1], u[1]) + T::mul(u[2], u[2])) as u64
}

/// |u × d|², each component shifted right by `PRODUCT_SHIFT` first.
pub(crate) fn cross_norm2<T: Tier>(u: &[i32; 3], d: &[i32; 3]) -> u64 {
    let sq = |a: i64| {
        // |a| < 3·2^(2·OPERAND_BITS): below 2^32 after the shift.
        let c = (a >> T::PRODUCT_SHIFT).unsigned_abs() as u32;
        fixmath::mul_wide(c, c)
    };
    sq(T::mul(u[1], d[2]) - T::mul(u[2], d[1]))
        + sq(T::mul(u[2], d[0]) - T::mul(u[0], d[2]))
        + sq(T::mul(u[0], d[1]) - T::mul(u[1], d[0]))
}
