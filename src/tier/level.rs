//! A tier's output level: a value in [0, 1] with 0 and 1 exact, in the tier's output step.

use super::arith::Tier;
use super::raw::Raw;
use core::fmt;
use core::marker::PhantomData;

/// A level of tier `T`: a value in [0, 1] in steps of 2^−`LEVEL_BITS` (2⁻⁸ for
/// [`fast`](crate::fast::Level), 2⁻¹⁶ for [`precise`](crate::precise::Level)), held in the
/// narrowest integer that holds 1.0 (`u16` for `fast`, `u32` for `precise`).
///
/// ```
/// use spotlight::{fast, precise};
/// assert_eq!(fast::Level::ONE.to_u8(), 255);
/// assert_eq!(fast::Level::ONE.raw(), 256);
/// assert_eq!(precise::Level::ONE.to_u16(), 65_535);
/// assert_eq!(fast::Level::from_raw(128).map(fast::Level::to_f64), Some(0.5));
/// ```
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Level<T: Tier> {
    raw: T::Raw,
    tier: PhantomData<T>,
}

impl<T: Tier> Level<T> {
    /// 0: no light.
    pub const ZERO: Self = Level {
        raw: T::RAW_ZERO,
        tier: PhantomData,
    };

    /// 1: full light.
    pub const ONE: Self = Level {
        raw: T::RAW_ONE,
        tier: PhantomData,
    };

    /// The level of `raw` steps (1.0 is 2^`LEVEL_BITS`: 256 for `fast`, 65 536 for `precise`),
    /// or `None` above 1.0.
    pub fn from_raw(raw: u32) -> Option<Self> {
        (raw <= T::RAW_ONE.into()).then(|| Self::new(raw))
    }

    /// `raw` steps, `raw` ≤ 2^`LEVEL_BITS` (as the kernel's levels are).
    #[inline(always)]
    pub(crate) fn new(raw: u32) -> Self {
        debug_assert!(raw <= T::RAW_ONE.into());
        Level {
            raw: T::Raw::narrow(raw),
            tier: PhantomData,
        }
    }

    /// The level in steps of 2^−`LEVEL_BITS`: 0 to 256 for `fast`, 0 to 65 536 for `precise`.
    #[inline(always)]
    pub fn raw(self) -> u32 {
        self.raw.into()
    }

    /// The level as an 8-bit duty, 1.0 → 255, rounded to nearest (half up): a further error of
    /// at most 1/510 beside the tier's own.
    #[inline]
    pub fn to_u8(self) -> u8 {
        self.scaled(u8::MAX.into()) as u8
    }

    /// The level as a 16-bit duty, 1.0 → 65 535, rounded to nearest (half up): a further error
    /// of at most 1/131 070 beside the tier's own (a `fast` level has only 257 values).
    #[inline]
    pub fn to_u16(self) -> u16 {
        self.scaled(u16::MAX.into()) as u16
    }

    /// round(level · `full`), in 32 bits: raw ≤ 2^16 and `full` < 2^16.
    #[inline(always)]
    fn scaled(self, full: u32) -> u32 {
        let bits = T::LEVEL_BITS;
        (self.raw() * full + (1 << (bits - 1))) >> bits
    }

    /// The level as f64 (exact).
    pub fn to_f64(self) -> f64 {
        f64::from(self.raw()) / f64::from(T::RAW_ONE.into())
    }

    /// The sum of two levels, at most 1.0.
    #[inline]
    pub fn saturating_add(self, other: Self) -> Self {
        Self::new((self.raw() + other.raw()).min(T::RAW_ONE.into()))
    }
}

impl<T: Tier> Default for Level<T> {
    /// [`Level::ZERO`].
    fn default() -> Self {
        Self::ZERO
    }
}

impl<T: Tier> fmt::Debug for Level<T> {
    /// The value, as [`to_f64`](Level::to_f64) gives it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&self.to_f64(), f)
    }
}

impl<T: Tier> fmt::Display for Level<T> {
    /// The value, as [`to_f64`](Level::to_f64) gives it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.to_f64(), f)
    }
}

/// `whole.dddd (raw raw)`, the four decimals truncated, in integer arithmetic only (so a
/// firmware without float code gains none).
#[cfg(feature = "defmt")]
impl<T: Tier> defmt::Format for Level<T> {
    fn format(&self, f: defmt::Formatter<'_>) {
        let (whole, decimals) = self.decimal();
        defmt::write!(
            f,
            "{=u32}.{=u32:04} ({=u32} raw)",
            whole,
            decimals,
            self.raw()
        )
    }
}

impl<T: Tier> Level<T> {
    /// The whole part and the first four decimals (truncated), in integer arithmetic.
    #[cfg(any(test, feature = "defmt"))]
    fn decimal(self) -> (u32, u32) {
        let (raw, bits) = (self.raw(), T::LEVEL_BITS);
        // The fraction is below 2^16, so its product with 10 000 stays below 2^32.
        (raw >> bits, ((raw & ((1 << bits) - 1)) * 10_000) >> bits)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{fast::Fast, precise::Precise};

    /// Every raw value of each tier: the duties are the nearest integers to level · 255 and
    /// level · 65 535, and the round trip through `raw` is exact.
    fn duties_are_nearest<T: Tier>() {
        let one = T::RAW_ONE.into();
        for raw in 0..=one {
            let level = Level::<T>::from_raw(raw).expect("at most 1.0");
            assert_eq!(level.raw(), raw);
            let x = f64::from(raw) / f64::from(one);
            assert_eq!(level.to_f64(), x);
            assert_eq!(
                f64::from(level.to_u8()),
                libm::floor(x * 255.0 + 0.5),
                "{raw}"
            );
            assert_eq!(
                f64::from(level.to_u16()),
                libm::floor(x * 65535.0 + 0.5),
                "{raw}"
            );
        }
        assert_eq!(Level::<T>::from_raw(one + 1), None);
        // The decimal defmt prints: the first four decimals, truncated.
        for raw in [0, 1, one / 3, one / 2, one - 1, one] {
            let x = f64::from(raw) / f64::from(one);
            let (whole, decimals) = Level::<T>::from_raw(raw).unwrap().decimal();
            assert_eq!(f64::from(whole), libm::floor(x));
            assert_eq!(
                f64::from(decimals),
                libm::floor((x - libm::floor(x)) * 10_000.0)
            );
        }
        assert_eq!(Level::<T>::ONE.saturating_add(Level::ONE), Level::ONE);
        assert_eq!(Level::<T>::default(), Level::ZERO);
        assert!(Level::<T>::ZERO < Level::ONE);
    }

    /// `Debug` and `Display` print the value.
    #[test]
    fn levels_print_their_value() {
        extern crate std;
        use std::format;
        let half = Level::<Fast>::from_raw(128).unwrap();
        assert_eq!(
            format!("{half:?} {half} {}", Level::<Precise>::ONE),
            "0.5 0.5 1"
        );
    }

    #[test]
    fn fast_duties_are_nearest() {
        duties_are_nearest::<Fast>();
        assert_eq!(core::mem::size_of::<Level<Fast>>(), 2);
    }

    #[test]
    fn precise_duties_are_nearest() {
        duties_are_nearest::<Precise>();
        assert_eq!(core::mem::size_of::<Level<Precise>>(), 4);
    }
}
