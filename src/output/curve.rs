//! The output stage's first step: a level to a 16-bit duty, linearly or through a [`Gamma`].

use super::dither::nearest_u8;
use super::gamma::Gamma;
use crate::tier::{Level, Tier};

/// How a level in [0, 1] becomes a duty: [`Linear`] or a `&`[`Gamma`] (sealed).
pub trait Curve: Copy + sealed::Sealed {
    /// The level as a 16-bit duty, 1.0 → 65 535.
    fn duty<T: Tier>(self, level: Level<T>) -> u16;
    /// The level as the nearest 8-bit duty, 1.0 → 255.
    fn nearest<T: Tier>(self, level: Level<T>) -> u8;
}

/// No correction: the level is the duty ([`Level::to_u16`], [`Level::to_u8`]), for drivers
/// and fixtures that apply their own curve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Linear;

impl Curve for Linear {
    #[inline(always)]
    fn duty<T: Tier>(self, level: Level<T>) -> u16 {
        level.to_u16()
    }

    #[inline(always)]
    fn nearest<T: Tier>(self, level: Level<T>) -> u8 {
        level.to_u8()
    }
}

impl Curve for &Gamma {
    #[inline(always)]
    fn duty<T: Tier>(self, level: Level<T>) -> u16 {
        self.apply(level)
    }

    /// The curve's 16-bit duty, rounded to the nearest 8-bit duty ([`nearest_u8`]).
    #[inline(always)]
    fn nearest<T: Tier>(self, level: Level<T>) -> u8 {
        nearest_u8(self.apply(level))
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::Linear {}
    impl Sealed for &super::Gamma {}
}
