//! The radius as the screen compares with it: the band of squares about r·(1 ± margin)
//! ([`RadiusBand`]) and the two power-of-two boxes of the lean look ([`far`], [`within`]).

use super::MARGIN;
use crate::math;

/// (r·(1 + margin))² and (r·(1 − margin))² in point units² as `outer · 2^exp` and
/// `inner · 2^exp`, `outer` in [2^31, 2^32), rounded outwards and inwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct RadiusBand {
    outer: u32,
    inner: u32,
    exp: i32,
}

impl RadiusBand {
    /// For a radius of `r` point units.
    pub(super) const fn new(r: f64) -> RadiusBand {
        let outer = r * (1.0 + MARGIN) * r * (1.0 + MARGIN);
        let inner = r * (1.0 - MARGIN) * r * (1.0 - MARGIN);
        if outer <= 0.0 {
            // 0, or an underflow: nothing is inside (the look sees no offset below 2^13).
            return RadiusBand {
                outer: 0,
                inner: 0,
                exp: 0,
            };
        }
        let exp = math::exponent(outer) - 31;
        let outer = math::ceil(math::ldexp(outer, -exp));
        let inner = math::ldexp(inner, -exp) as u64 as u32;
        if outer >= 4294967296.0 {
            // Rounded up to 2^32.
            RadiusBand {
                outer: 1 << 31,
                inner: inner >> 1,
                exp: exp + 1,
            }
        } else {
            RadiusBand {
                outer: outer as u32,
                inner,
                exp,
            }
        }
    }

    /// The outer and inner squares scaled by 4^-k (saturating at u32::MAX, truncated: within
    /// one unit, 2^-26 of any |c|² the look compares them with).
    #[inline(always)]
    pub(super) fn at(self, k: u32) -> (u32, u32) {
        let sh = 2 * k as i32 - self.exp;
        if sh < 0 {
            (u32::MAX, u32::MAX)
        } else if sh >= 32 {
            (0, 0)
        } else {
            (self.outer >> sh, self.inner >> sh)
        }
    }
}

/// The least power of two above r·(1 + [`MARGIN`]) + 1 for a radius of `r` point units,
/// `u32::MAX` when that is not below 2³¹.
pub(super) const fn far(r: f64) -> u32 {
    let bound = r * (1.0 + MARGIN) + 1.0;
    let mut far = 1u32;
    while far < 1 << 31 {
        if far as f64 > bound {
            return far;
        }
        far <<= 1;
    }
    if far as f64 > bound {
        far
    } else {
        u32::MAX
    }
}

/// For a radius of `r` point units: b − 14 for the largest b ≤ 31 with
/// √3·(2^b + 1) ≤ r·(1 − [`MARGIN`]), 0 when b < 15 (or none). A point whose offset's OR of
/// magnitudes is below 2^(15 + k) for k < this has every |dᵢ| ≤ 2^b, so |v| ≤ √3·2^b + √3
/// (v being within one unit of d on each axis): inside r·(1 − margin).
pub(super) const fn within(r: f64) -> u32 {
    let bound = r * (1.0 - MARGIN) / SQRT_3;
    let mut b = 31;
    while b >= 15 {
        if math::ldexp(1.0, b) + 1.0 <= bound {
            return (b - 14) as u32;
        }
        b -= 1;
    }
    0
}

/// √3, rounded up (so that bounds divided by it stay below the exact ones).
const SQRT_3: f64 = 1.732_050_807_568_877_4;

#[cfg(test)]
mod tests {
    use super::*;

    /// [`far`] is the least power of two above r·(1 + margin) + 1, and [`within`] the
    /// largest k bound whose points all lie inside r·(1 − margin), over radii from 0 to past
    /// the format's range.
    #[test]
    fn radius_boxes_are_tight_and_safe() {
        let mut r = 0.0;
        while r < 1e11 {
            let f = far(r);
            if r * (1.0 + MARGIN) + 1.0 < 2147483648.0 {
                assert!(f.is_power_of_two(), "{r}: {f}");
                assert!(f as f64 > r * (1.0 + MARGIN) + 1.0, "{r}: {f}");
                assert!(
                    f == 1 || (f / 2) as f64 <= r * (1.0 + MARGIN) + 1.0,
                    "{r}: {f}"
                );
            } else {
                assert_eq!(f, u32::MAX, "{r}");
            }
            let w = within(r);
            let inside =
                |k: u32| (2f64.powi(k as i32 + 14) + 1.0) * 3f64.sqrt() <= r * (1.0 - MARGIN);
            if w > 0 {
                // k < w: the OR below 2^(14 + w), so every |dᵢ| ≤ 2^(14 + w).
                assert!(inside(w), "{r}: {w}");
                assert!(w == 17 || !inside(w + 1), "{r}: {w}");
            } else {
                assert!(!inside(1), "{r}");
            }
            r = r * 1.01 + 0.37;
        }
    }
}
