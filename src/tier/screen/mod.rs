//! A coarse first look at each point that settles most of them in 32-bit arithmetic, before the
//! tier's kernel: points clearly outside the cone or beyond the radius are dark, and, for a light
//! whose attenuation is 1 throughout its radius, points clearly inside the beam are fully lit.
//!
//! "Clearly" means by a margin of [`MARGIN`] (2⁻⁸ rad in angle, 2⁻⁸ relative in distance), far
//! wider than the errors of this look and of the kernel together, so a settled point gets exactly
//! the value the kernel gives; every other point goes to the kernel.
//!
//! The look: d = point − ⌊location⌋ in the point format's units (exact, 32 bits), scaled by a power
//! of four to below 2¹⁵ (c = d ≫ k, so c is within √3 of v / 2ᵏ, v the exact offset). Only points
//! with max |dᵢ| ≥ 2¹³ (1/8 world unit from the apex) are looked at, so c's direction is within
//! √3·2⁻¹³ rad of v's and its length within √3·2⁻¹³ relative. With the direction held to 14 bits
//! and the products to 16 before they are squared, the look's angle is within 6·10⁻⁴ rad of the
//! exact one in the tangent form and 10⁻³ in the cosine form (see [`edge::COSINE_FORM`]). The
//! kernels' own edge errors are below 4.5·10⁻⁴ rad (`fast`) and 10⁻⁶ (`precise`), so
//! 2⁻⁸ = 3.9·10⁻³ is more than twice the two together.
//!
//! A single point ([`Screen::classify`]) of a light whose edges are both in the cosine form
//! ([`Cosines`]) is looked at more cheaply, with the same margin: a box test against the
//! radius by the OR of the magnitudes (no multiply), then behind, then outside the cone, with
//! the offset scaled by any power of two to a 15-bit largest component (points within 2¹⁴ of
//! the apex on every axis are the kernel's), and the radius band only for points whose scale
//! does not already put them inside it; see `classify`.

mod edge;
mod radius;
mod row;

use super::span::Guide;
use super::verdict::Verdict;
use crate::fixmath;
use crate::format::Point;
use crate::math::{self, HALF_PI};
use edge::{cos2_q16, Cosines, Edge};
use radius::{far, within, RadiusBand};

/// The margin in angle (radians) and in relative distance by which a settled point is clear of
/// every edge.
pub(crate) const MARGIN: f64 = 1.0 / 256.0;

/// Points closer to the location than 2^13 point units (1/8 world unit) on every axis are left
/// to the kernel.
const NEAR_BITS: u32 = 14;

/// For a light with [`Cosines`], points closer to the location than 2^14 point units (1/4
/// world unit) on every axis are left to the kernel, so that the scaled offset's largest
/// component has 15 bits.
const COSINE_NEAR_BITS: u32 = 14;

/// The look's operands are at most 2^15 in magnitude (2^15 only as the floor of a negative).
const OPERAND_BITS: u32 = 15;

/// Products of operands and direction (below √3·2^29 in magnitude) are shifted right by 14 before
/// they are squared, so the sum of the squares stays below 3·2^30.
const PRODUCT_SHIFT: u32 = 14;

/// Bits of the unit direction the look uses.
pub(crate) const DIRECTION_BITS: u32 = 14;

/// A light's screen: its floor and direction, and the edges moved out by the margin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Screen {
    /// The light's location rounded down to the point format (in its units).
    pub floor: [i32; 3],
    /// The unit direction in Q`DIRECTION_BITS` (world frame).
    pub direction: [i32; 3],
    /// θ not below cutOffAngle + margin is dark (`None` when that reaches π/2).
    dark: Option<Edge>,
    /// θ below (beamWidth or the hard edge) − margin is fully lit (`None` for a light that
    /// attenuates inside its radius, or when that angle is not positive).
    lit: Option<Edge>,
    /// The radius, for a bounded light.
    radius: Option<RadiusBand>,
    /// A power of two above r·(1 + margin) + 1 in point units (`u32::MAX` for an unbounded
    /// light, or one whose radius reaches 2³¹ point units): a point with some |dᵢ| at least
    /// this is beyond the radius (d being at most one unit from v on each axis).
    far: u32,
    /// For [`classify`](Self::classify)'s scale k (m below 2^(15 + k), m the OR of the offset's
    /// magnitudes): k below this puts every point inside r·(1 − margin), no radius test
    /// needed (0 when no k does; `u32::MAX` for an unbounded light).
    within: u32,
    /// The edges as [`classify`](Self::classify) compares them, for a light whose edges are
    /// both in the cosine form (`dark` 0 otherwise).
    cosines: Cosines,
    /// The edges for guessing a row's spans (`None` when the cone reaches π/2).
    guide: Option<Guide>,
}

impl Screen {
    /// The screen of a world-frame light: `floor` its location rounded down to the point format,
    /// `direction` its unit axis in Q`DIRECTION_BITS`, `cut_off` and `lit` the angles of its
    /// cone's outer edge and of its fully lit core (radians, ≤ π/2), `radius` in world units
    /// (`None` when unbounded), `attenuates` whether its attenuation is below 1 anywhere inside
    /// the radius.
    pub(crate) const fn new(
        floor: [i32; 3],
        direction: [i32; 3],
        cut_off: f64,
        lit: f64,
        radius: Option<f64>,
        attenuates: bool,
    ) -> Screen {
        let dark = Edge::new(cut_off + MARGIN);
        let lit_edge = if attenuates {
            None
        } else {
            Edge::new(lit - MARGIN)
        };
        Screen {
            floor,
            direction,
            dark,
            lit: lit_edge,
            cosines: Cosines::new(dark, lit_edge),
            radius: match radius {
                Some(r) => Some(RadiusBand::new(r / crate::format::POINT_RESOLUTION)),
                None => None,
            },
            far: match radius {
                Some(r) => far(r / crate::format::POINT_RESOLUTION),
                None => u32::MAX,
            },
            within: match radius {
                Some(r) => within(r / crate::format::POINT_RESOLUTION),
                None => u32::MAX,
            },
            guide: {
                let dark = if cut_off + MARGIN < HALF_PI {
                    Some(cos2_q16(cut_off + MARGIN))
                } else {
                    None
                };
                let lit = if !attenuates && lit - MARGIN > 0.0 {
                    Some(cos2_q16(lit - MARGIN))
                } else {
                    None
                };
                if dark.is_none() && lit.is_none() {
                    None
                } else {
                    Some(Guide {
                        dark,
                        reach: match radius {
                            Some(r) => {
                                let reach = math::ceil(
                                    r * (1.0 + MARGIN / 2.0) / crate::format::POINT_RESOLUTION,
                                ) + 1.0;
                                if reach < 2147483647.0 {
                                    Some(reach as i32)
                                } else {
                                    None
                                }
                            }
                            None => None,
                        },
                        miss: {
                            let (sin, _) = math::sin_cos(cut_off + MARGIN / 2.0 + 1.0 / 8192.0);
                            math::ceil(math::ldexp(sin * sin, 32)) as u32
                        },
                        lit,
                    })
                }
            },
        }
    }

    /// Looks at `point`: `Dark` or `Lit` only where it is clear of every edge by the margin (so
    /// the kernel gives 0, or on × intensity), `Unknown` otherwise.
    ///
    /// For a light whose edges are both in the cosine form ([`Cosines`]), the common verdicts
    /// come first and with the fewest live values (the Cortex-M0 has eight low registers):
    /// beyond the radius's box (`far`, no multiply), behind the light (one dot product),
    /// outside the cone (|c|² and one square more); a point inside the dark edge is tested
    /// against the radius band only when its scale does not already put it inside
    /// r·(1 − margin) (`within`), then against the lit edge. The offset is scaled by any power of two
    /// (not only of four) so that its largest component has 15 bits, which lets |c|² enter
    /// the cosine comparisons through its top 16 bits (one multiply each; see [`Cosines`]).
    /// Other lights take [`classify_general`](Self::classify_general).
    #[inline(never)]
    pub(crate) fn classify(&self, point: &Point) -> Verdict {
        if self.cosines.dark == 0 {
            return self.classify_general(point);
        }
        let f = &self.floor;
        let Some(d0) = point[0].to_bits().checked_sub(f[0]) else {
            return Verdict::Unknown;
        };
        let Some(d1) = point[1].to_bits().checked_sub(f[1]) else {
            return Verdict::Unknown;
        };
        let Some(d2) = point[2].to_bits().checked_sub(f[2]) else {
            return Verdict::Unknown;
        };
        self.lean(d0, d1, d2)
    }

    /// [`classify`](Self::classify)'s lean path on the offset (d0, d1, d2) from the floor, in
    /// point units, for a light whose edges are both in the cosine form.
    #[inline(always)]
    fn lean(&self, d0: i32, d1: i32, d2: i32) -> Verdict {
        let cosines = &self.cosines;
        // x ^ (x >> 31) is |x| for x ≥ 0 and |x| − 1 below, so the OR is below 2^b exactly
        // when every dᵢ is in [−2^b, 2^b).
        let m = ((d0 ^ (d0 >> 31)) | (d1 ^ (d1 >> 31)) | (d2 ^ (d2 >> 31))) as u32;
        if m >= self.far {
            // Some |dᵢ| ≥ far, so |v| ≥ far − 1 > r·(1 + margin).
            return Verdict::Dark;
        }
        if m < 1 << COSINE_NEAR_BITS {
            return Verdict::Unknown;
        }
        // The least k with m ≫ k below 2^15: each cᵢ = dᵢ ≫ k in [−2^15, 2^15), and the
        // largest |cᵢ| at least 2^14 (the OR's top bit is one dᵢ's), so |c|² is in
        // [2^28, 3·2^30] and c·d below √3·2^29.
        let k = fixmath::bit_length16(m >> OPERAND_BITS);
        let (c0, c1, c2) = (d0 >> k, d1 >> k, d2 >> k);
        let dir = &self.direction;
        let s = c0 * dir[0] + c1 * dir[1] + c2 * dir[2];
        if s <= 0 {
            // θ ≥ π/2 (the dark edge is below it).
            return Verdict::Dark;
        }
        let n2 = (c0 * c0) as u32 + (c1 * c1) as u32 + (c2 * c2) as u32;
        // |c|² ≫ 16 is in [2^12, 3·2^14]: times a cos² in Q16 it stays below 3·2^30 + 2^16,
        // and its truncation only makes each cone test stricter than with |c|² itself.
        let h = n2 >> 16;
        let x = s as u32 >> PRODUCT_SHIFT;
        let s2 = x * x;
        if s2 <= h * cosines.dark {
            return Verdict::Dark;
        }
        if k >= self.within {
            // Perhaps near the radius: the band's squares at this scale.
            let (outer, inner) = self.limits(k);
            if n2 > outer {
                return Verdict::Dark;
            }
            if n2 > inner {
                return Verdict::Unknown;
            }
        }
        match cosines.lit {
            Some(lit) if s2 > (h + 1) * lit => Verdict::Lit,
            _ => Verdict::Unknown,
        }
    }

    /// [`classify`](Self::classify) for a light with an edge in the tangent form or none
    /// (a cone reaching π/2).
    #[inline(never)]
    fn classify_general(&self, point: &Point) -> Verdict {
        let mut d = [0i32; 3];
        for i in 0..3 {
            match point[i].to_bits().checked_sub(self.floor[i]) {
                Some(x) => d[i] = x,
                None => return Verdict::Unknown,
            }
        }
        // The OR of the magnitudes is below 2^b exactly when the largest is.
        let m = d[0].unsigned_abs() | d[1].unsigned_abs() | d[2].unsigned_abs();
        if m < 1 << (NEAR_BITS - 1) {
            return Verdict::Unknown;
        }
        let k = scale(m);
        self.decide(&d.map(|x| x >> k), self.limits(k))
    }

    /// Whether [`classify`](Self::classify) takes its lean path for this light.
    #[cfg(test)]
    pub(crate) fn is_cosine_form(&self) -> bool {
        self.cosines.dark != 0
    }

    /// The radius's outer and inner squares at scale 2^-k (`u32::MAX` for an unbounded light).
    #[inline(always)]
    fn limits(&self, k: u32) -> (u32, u32) {
        match self.radius {
            Some(band) => band.at(k),
            None => (u32::MAX, u32::MAX),
        }
    }

    /// The verdict for c = d ≫ k, the radius's squares at that scale being `(outer, inner)`.
    #[inline(always)]
    fn decide(&self, c: &[i32; 3], (outer, inner): (u32, u32)) -> Verdict {
        // |c|² (scaled as s2 below, |d|² being 2^28 up to its rounding): below 3·2^30 + 1.
        let n2 = fixmath::norm2_32(c);
        if n2 < 1 << (2 * (NEAR_BITS - 1)) {
            // |c| < 2^13: too coarse (only on a line through the apex's neighbourhood).
            return Verdict::Unknown;
        }
        let s = fixmath::dot32(c, &self.direction);
        if s <= 0 {
            // θ ≥ π/2: dark unless the cone reaches π/2.
            return match self.dark {
                Some(_) => Verdict::Dark,
                None => Verdict::Unknown,
            };
        }
        let x = s as u32 >> PRODUCT_SHIFT;
        let s2 = x * x;
        let w2 = || fixmath::cone_squares(c, &self.direction, s, PRODUCT_SHIFT).0;
        if let Some(dark) = self.dark {
            if !dark.below(s2, n2, w2) {
                return Verdict::Dark;
            }
        }
        if n2 > outer {
            return Verdict::Dark;
        }
        match self.lit {
            Some(lit) if n2 <= inner && lit.below(s2, n2, w2) => Verdict::Lit,
            _ => Verdict::Unknown,
        }
    }
}

/// The shift k (even) that brings an OR of magnitudes `m` < 2^32 below 2^15: then, for k > 0,
/// the largest magnitude is at least 2^13 after it.
#[inline(always)]
fn scale(mut m: u32) -> u32 {
    // A loop: one or two rounds for the offsets of a scene a few units across, cheaper than a
    // bit length on the M0.
    let mut k = 0;
    while m >= 1 << OPERAND_BITS {
        m >>= 2;
        k += 2;
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`scale`] is the least even shift that brings `m` below 2^15, for every bit length.
    #[test]
    fn scale_is_the_least_even_shift() {
        for e in 0..32 {
            for m in [
                1u32 << e,
                (1u32 << e) - 1,
                (1u32 << e) | 1,
                u32::MAX >> (31 - e),
            ] {
                let k = scale(m);
                assert_eq!(k % 2, 0, "{m}");
                assert!(m >> k < 1 << OPERAND_BITS, "{m}");
                assert!(k == 0 || m >> (k - 2) >= 1 << OPERAND_BITS, "{m}");
            }
        }
    }
}
