//! A light's colour: its tint, precomputed once, and the light arriving in colour.

use super::arith::{level_bits, Tier};
use super::{Level, Light};
use crate::format::Point;

/// A light's colour in Q`FRAC_BITS` (each component at most 1, so within 31 bits).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Tint {
    /// (1, 1, 1): the colour multiplies nothing.
    White,
    Rgb([u32; 3]),
}

impl Tint {
    /// From the components in Q`FRAC_BITS`, `one` being 1.0 there.
    pub(super) const fn new(c: [u64; 3], one: u64) -> Tint {
        if c[0] == one && c[1] == one && c[2] == one {
            Tint::White
        } else {
            Tint::Rgb([c[0] as u32, c[1] as u32, c[2] as u32])
        }
    }
}

impl<T: Tier> Light<T> {
    /// A light arriving `x` (Q`FRAC_BITS`) times the light's colour, as levels: what
    /// [`color`](Self::color) gives.
    #[inline(always)]
    pub(crate) fn colored(&self, x: u64) -> [Level<T>; 3] {
        // No light (a dark point) and a white light need no product: x × 1 is x.
        if x == 0 {
            return [Level::ZERO; 3];
        }
        match self.color {
            Tint::White => [Level::new(level_bits::<T>(x)); 3],
            Tint::Rgb(c) => c.map(|c| Level::new(level_bits::<T>(T::mul_frac(x, c.into())))),
        }
    }

    /// The light arriving at `point` in colour: [`at`](Self::at) × color.
    pub fn color(&self, point: Point) -> [Level<T>; 3] {
        self.colored(self.light_frac(point))
    }
}
