//! The tier traits and the Q-format helpers every part of the kernel shares.
//!
//! [`Tier`] is public: a tier's name and contract. Its sealed supertrait
//! [`Arithmetic`] holds the numeric parameters of the kernel (the operand width, the fraction
//! bits of angles and factors, Q`FRAC_BITS`, and of the output level, and the ramp's angle
//! series), the tier's products, and, as associated types, the implementations of the cone,
//! the falloff and the radius for its operand width ([`ConeWidth`], [`FalloffWidth`],
//! [`RadiusWidth`]): `narrow::Narrow` (16-bit operands, 32-bit products) or `wide::Wide`
//! (30-bit operands, 64-bit products). Each is one algorithm for its width, with no branch on the
//! width inside it; the representation each part of a compiled light takes is set by the width's
//! constants (`FORM`, `R2_BITS`), which a `const fn` can read where it could not call a trait
//! method.

use super::cone::{self, Cone};
use super::falloff::{self, Falloff};
use super::offset::Normalised;
use super::radius::Radius;
use super::raw::Raw;
use crate::contract::Contract;
use crate::fixmath;
use crate::math::{self, HALF_PI};

/// A fixed-point tier: its name and contract; its output is [`Level<Self>`](super::Level).
pub trait Tier: Arithmetic {
    /// The tier's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// The tier's accuracy contract.
    const CONTRACT: Contract;
}

/// The numeric parameters of a tier's kernel (sealed: the module is private to the crate).
pub trait Arithmetic: Copy + Ord + core::hash::Hash + core::fmt::Debug {
    /// The integer a level is held in: the narrowest that holds 2^`LEVEL_BITS`.
    type Raw: Raw;
    /// 0 and 1.0 (2^`LEVEL_BITS`) as [`Raw`](Self::Raw).
    const RAW_ZERO: Self::Raw;
    /// See [`RAW_ZERO`](Self::RAW_ZERO).
    const RAW_ONE: Self::Raw;
    /// Normalised operands and unit directions have magnitude ≤ 2^OPERAND_BITS.
    const OPERAND_BITS: u32;
    /// Fraction bits of angles and factors inside the kernel.
    const FRAC_BITS: u32;
    /// Fraction bits of the output level.
    const LEVEL_BITS: u32;
    /// The ramp's angle as an odd series θ = asin t = t·P(t²), t the smaller of sin θ and
    /// cos θ (so t in [0, √½], with θ = π/2 − asin(cos θ) above π/4): P's coefficients in Q30,
    /// lowest order first, fitted on [0, 0.7072] for the wide width and [0, 0.7085] for the
    /// narrow one.
    const ARC: &'static [i64];
    /// The parts of the model this tier's lights may use: [`ALL`] but in an
    /// [`Only`](super::Only).
    const PARTS: u8 = ALL;
    /// The cone at this tier's operand width.
    type Cone: ConeWidth;
    /// The attenuation at this tier's operand width.
    type Falloff: FalloffWidth;
    /// The radius test at this tier's operand width.
    type Radius: RadiusWidth;
    /// u·d for a normalised offset `u` and the unit direction `d` (Q`OPERAND_BITS`).
    fn dot(u: &[i32; 3], d: &[i32; 3]) -> i64;
    /// a·b for a, b in Q`FRAC_BITS` ≤ 1, truncated.
    fn mul_frac(a: u64, b: u64) -> u64;
}

/// A cone's per-point evaluation at one operand width.
pub trait ConeWidth {
    /// The form of the edges this width compares with.
    const FORM: cone::Form;
    /// The spot factor in Q`FRAC_BITS` for a point with v·d = `s` > 0, `n` the normalised
    /// offset and `d` the unit direction.
    fn spot<A: Arithmetic>(cone: &Cone, n: &Normalised, d: &[i32; 3], s: i64) -> u64;
}

/// An attenuation's per-point evaluation at one operand width.
pub trait FalloffWidth {
    /// How this width holds the coefficients and the sum.
    const FORM: falloff::Form;
    /// 1 / max(c1 + c2·dL + c3·dL², 1) in Q`FRAC_BITS` at the offset `n`.
    fn attenuation<A: Arithmetic>(falloff: &Falloff, n: &Normalised) -> u64;
}

/// A radius test at one operand width.
pub trait RadiusWidth {
    /// Significant bits of r² (rounded up) this width compares with.
    const R2_BITS: u32;
    /// |v|² ≤ r² at the offset `n`, never excluding a point at or inside the radius.
    fn contains(radius: &Radius, n: &Normalised) -> bool;
}

/// The ramp, as a bit of a tier's [`PARTS`](Arithmetic::PARTS) (`Kernel::RAMP`).
pub(crate) const RAMP: u8 = 1;
/// The attenuation inside the radius, as a bit of a tier's parts.
pub(crate) const ATTENUATION: u8 = 1 << 1;
/// The local frame (points mapped under a non-uniform scale), as a bit of a tier's parts.
pub(crate) const LOCAL_FRAME: u8 = 1 << 2;
/// Every part.
pub(crate) const ALL: u8 = RAMP | ATTENUATION | LOCAL_FRAME;

/// Whether tier `A` evaluates `part` (a bit of [`ALL`]): a constant, so a branch on it leaves
/// the part's code out of a tier without it.
#[inline(always)]
pub(crate) const fn has<A: Arithmetic>(part: u8) -> bool {
    A::PARTS & part != 0
}

/// 1 in Q`FRAC_BITS`.
pub(crate) const fn one<A: Arithmetic>() -> u64 {
    1 << A::FRAC_BITS
}

/// π/2 in Q`FRAC_BITS`.
pub(crate) const fn half_pi<A: Arithmetic>() -> i64 {
    math::round(math::ldexp(HALF_PI, A::FRAC_BITS as i32))
}

/// x in [0, 1] as Q`FRAC_BITS`, rounded.
pub(crate) const fn fraction<A: Arithmetic>(x: f64) -> u64 {
    math::round(math::ldexp(x, A::FRAC_BITS as i32)) as u64
}

/// a·b for a, b in Q`FRAC_BITS` ≤ 1, truncated, for a `const fn`: what
/// [`Arithmetic::mul_frac`] gives, by a product wide enough for every tier.
pub(crate) const fn mul_frac_wide<A: Arithmetic>(a: u64, b: u64) -> u64 {
    fixmath::mul_wide(a as u32, b as u32) >> A::FRAC_BITS
}

/// A Q`FRAC_BITS` factor ≤ 1 rounded to the level's bits.
pub(crate) const fn level_bits<A: Arithmetic>(x: u64) -> u32 {
    let sh = A::FRAC_BITS - A::LEVEL_BITS;
    ((x + (1 << (sh - 1))) >> sh) as u32
}
