//! Integer primitives of the tiers' per-point paths: no floating point, no panics, no wrapping.
//!
//! Every function here is total over its argument types; shifts saturate or flush instead of
//! overflowing, and nothing divides: quotients come from a table-seeded Newton reciprocal.
//!
//! One idea a file, each with its exhaustive or dense tests: [`scaled`] (per-light factors as
//! mantissa and exponent), [`mul`] (full products, vector products), [`shift`] (saturating
//! shifts, bit lengths), [`root`] (square roots and reciprocal square roots), [`recip`]
//! (reciprocals and quotients) and [`mod@series`] (odd series for the arc functions). Which
//! instructions a target has is decided here, once.

mod mul;
mod recip;
mod root;
mod scaled;
mod series;
mod shift;

pub(crate) use mul::{cone_squares, dot32, mul_hi16, mul_wide, mul_wide_signed, norm2_32};
pub(crate) use recip::{quotient, recip16, recip_q15};
pub(crate) use root::{rsqrt30, rsqrt64, sqrt32, sqrt64};
pub use scaled::Scaled;
pub(crate) use series::{series, series15, series_q15};
pub(crate) use shift::{
    bit_length, bit_length16, bit_length64, shift_saturating, shift_saturating32, shr64,
};

/// Whether the target is ARMv6-M (Cortex-M0/M0+), told apart from other Arm targets by its lack
/// of 32-bit atomics: it has no long multiply. (An attribute cannot read a constant: `mul_33`'s
/// `inline` attributes spell the same `cfg` out.)
const ARMV6M: bool = cfg!(all(target_arch = "arm", not(target_has_atomic = "32")));

/// Whether the target counts leading zeros in one instruction (`CLZ` on ARMv7-M and the hosts).
/// ARMv6-M and RV32IMC have none: there `leading_zeros` calls the library's `__clzsi2`, so the
/// per-point paths count bits with [`bit_length`] and [`bit_length64`] only.
const CLZ: bool = cfg!(any(
    all(target_arch = "arm", target_has_atomic = "32"),
    target_arch = "x86_64",
    target_arch = "aarch64"
));

/// Whether the target divides in one instruction: everything but ARMv6-M (`UDIV` on ARMv7-M,
/// `DIVU` on RV32M, the hosts'), where a division is a library routine.
const DIVIDE: bool = !ARMV6M;
