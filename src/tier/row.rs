//! Rows of a world-frame light in the narrow width (`fast`): the offsets of a row's points from
//! the light, stepped exactly in 32-bit integers at one scale for the whole row, and each point
//! the walk evaluates lit from its scaled offset with no per-point location or normalisation.
//!
//! Along the row p(t) = start + t·step the offset from the light's location rounded to the
//! point format, v(t) = v(0) + t·step, is exact in point units (an i32). The rounding moves the
//! light by at most √3/2 point units, within the contracts' position tolerance of one point
//! unit (2⁻¹⁶ world units: the bracket admits the exact value at any point that close), which
//! the per-point kernel never spends (its offsets are exact). The row is scaled once, by the
//! largest component at its ends (each component of v is monotone along the row, so largest
//! there): c(t) = round(v(t) / 2ᵏ) with every |cᵢ| ≤ 2¹⁴, the narrow width's operand range.
//! A point with |c| ≥ 2¹³ is lit by the kernel's own cone, radius and attenuation from c
//! (its normalised offset is within √3/2 units of v / 2ᵏ, half the kernel's truncation bound at
//! the same least length 2¹³), for a light with a ramp by the ramp alone: its clamp decides the
//! cone's edges (0 from cutOffAngle on, 1 within beamWidth, each up to the ramp angle's
//! 3.5·10⁻⁴ rad, within the angle contract), and one reciprocal square root serves the angle
//! and the distance; a nearer point (a row through or near the apex relative to its ends) is
//! lit by the per-point kernel.
//!
//! The proven range, checked once per row: a world-frame light within 2¹⁵ world units of the
//! origin whose rounded location fits the point format, a row the screen steps (at most 2¹⁵
//! points, each step below one world unit, no point or offset beyond an i32) and whose ends
//! lie within 2³⁰ point units (2¹⁴ world units) of the rounded location on every axis.
//! Everything else takes the per-point kernel.

use super::arith::{has, Tier, ATTENUATION, RAMP};
use super::cone::{Beam, Cone};
use super::{narrow, Light};
use crate::fixmath;
use crate::format::Point;
use crate::placement::RAW_BITS;

/// The narrow width's operands: |cᵢ| ≤ 2^OPERAND_BITS.
pub(crate) const OPERAND_BITS: u32 = 14;

/// |c|² below this is left to the per-point kernel: |c| < 2^13.
pub(crate) const NEAR: u32 = 1 << 26;

/// The offsets of a row's points from the light's rounded location, at one scale.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Steps {
    /// v(0) + 2^(k−1) (0 for k = 0), point units: the half that makes the shift round.
    first: [i32; 3],
    /// The row's step, point units (each below 2^16 in magnitude).
    step: [i32; 3],
    /// The row's scale: c = (v + 2^(k−1)) ≫ k.
    k: u32,
}

impl Steps {
    /// The row `start + t·step`, t < `n`, from `apex` (the light's location rounded to point
    /// units), for a row the screen steps (1 ≤ n ≤ 2^15, |stepᵢ| < 2^16, every point and offset
    /// inside an i32); `None` for one whose ends lie 2^30 point units or more from `apex` on
    /// some axis.
    #[inline(always)]
    pub(crate) fn new(apex: &[i32; 3], start: Point, step: Point, n: usize) -> Option<Steps> {
        // (n − 1)·|stepᵢ| < 2^15·2^16.
        let last = n.checked_sub(1)? as i32;
        let mut first = [0; 3];
        let mut m = 0u32;
        for i in 0..3 {
            let s = step[i].to_bits();
            let d = start[i].to_bits().checked_sub(apex[i])?;
            let e = d.checked_add(last * s)?;
            m = m.max(d.unsigned_abs()).max(e.unsigned_abs());
            first[i] = d;
        }
        if m > 1 << 30 {
            return None;
        }
        // The least k with m ≤ 2^(14 + k): then (±m + 2^(k−1)) ≫ k lies in [−2^14, 2^14].
        let mut k = 0;
        while m > 1 << (OPERAND_BITS + k) {
            k += 1;
        }
        // |d| ≤ 2^30 and the half below 2^15: no overflow.
        let half = (1 << k) >> 1;
        Some(Steps {
            first: first.map(|d| d + half),
            step: step.map(|s| s.to_bits()),
            k,
        })
    }

    /// c(t), each component within [−2^14, 2^14] and within 1/2 of v(t) / 2^k.
    #[inline(always)]
    pub(crate) fn at(&self, t: usize) -> [i32; 3] {
        // t < 2^15 and |stepᵢ| < 2^16; v(t) lies between the ends (checked by `new`).
        let t = t as i32;
        [
            (self.first[0] + t * self.step[0]) >> self.k,
            (self.first[1] + t * self.step[1]) >> self.k,
            (self.first[2] + t * self.step[2]) >> self.k,
        ]
    }

    /// The exponent of c in raw units (2^-RAW_BITS world units): v ≈ c · 2^exp.
    #[inline(always)]
    pub(crate) fn exp(&self) -> i32 {
        self.k as i32 + RAW_BITS - 16
    }
}

impl<T: Tier> Light<T> {
    /// The light arriving at a row's point from its scaled offset `c` (|cᵢ| ≤ 2^14, |c|² = `n2`
    /// ≥ [`NEAR`], the offset ≈ c · 2^`exp` raw units), for a light whose cone is a ramp in the
    /// tangent form: the kernel's ramp, radius and attenuation with one reciprocal square root
    /// for both, the cone's edges left to the ramp's clamp ([`narrow::ramp_spot`]: within the
    /// angle contract). `None` for any other cone (the caller takes the kernel's path).
    #[inline(always)]
    pub(super) fn ramp_frac(&self, c: &[i32; 3], n2: u32, exp: i32) -> Option<u64> {
        let Cone::Tangent(Beam::Ramp {
            cut_off_angle,
            inverse_penumbra,
            ..
        }) = self.cone
        else {
            return None;
        };
        if !has::<T>(RAMP) {
            return None;
        }
        let s = fixmath::dot32(c, &self.direction);
        if s <= 0 {
            return Some(0);
        }
        let squares = fixmath::cone_squares(c, &self.direction, s, narrow::PRODUCT_SHIFT);
        let inverse = fixmath::rsqrt30(n2);
        let x = s as u32 >> narrow::PRODUCT_SHIFT;
        let spot = narrow::ramp_spot::<T>(
            cut_off_angle,
            inverse_penumbra,
            (squares.0, squares.1, x),
            inverse,
        );
        if spot == 0 || !narrow::within(&self.radius, n2, exp) {
            return Some(0);
        }
        let attenuated = if has::<T>(ATTENUATION) && self.falloff.within_radius {
            let attenuation = narrow::attenuation_at::<T>(&self.falloff, n2, exp, Some(inverse));
            T::mul_frac(spot, attenuation)
        } else {
            spot
        };
        Some(self.intensified(attenuated))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::I16F16;

    /// Rows of every scale, ends at the range's limits: each c(t) is the rounded scaled offset,
    /// within the operand range.
    #[test]
    fn steps_round_the_scaled_offset() {
        let mut next = crate::math::draws(0x2545_f491_4f6c_dd1d);
        let mut checked = 0;
        for _ in 0..20_000 {
            let r = next();
            let apex = [0; 3].map(|_| (next() as i32) >> (r % 8));
            let reach = 1i64 << (r % 31);
            let start = [0, 1, 2].map(|i| {
                let o = (next() as i64).rem_euclid(2 * reach + 1) - reach;
                I16F16::from_bits(
                    (apex[i] as i64 + o).clamp(i32::MIN as i64, i32::MAX as i64) as i32
                )
            });
            let step = [0; 3].map(|_| I16F16::from_bits((next() as i32) >> (15 + (r >> 8) % 17)));
            let n = 1 + (next() % 1024) as usize;
            let ends_fit = (0..3).all(|i| {
                let e = start[i].to_bits() as i64 + (n as i64 - 1) * step[i].to_bits() as i64;
                e >= i32::MIN as i64 && e <= i32::MAX as i64
            });
            if !ends_fit {
                continue;
            }
            let Some(steps) = Steps::new(&apex, start, step, n) else {
                continue;
            };
            for t in [0, n / 3, n / 2, n - 1] {
                let c = steps.at(t);
                for i in 0..3 {
                    let v = start[i].to_bits() as i64 + t as i64 * step[i].to_bits() as i64
                        - apex[i] as i64;
                    let scaled = v as f64 / (1u64 << steps.k) as f64;
                    assert!((c[i] as f64 - scaled).abs() <= 0.5, "{v} {steps:?} {c:?}");
                    assert!(c[i].unsigned_abs() <= 1 << OPERAND_BITS, "{steps:?} {c:?}");
                }
            }
            checked += 1;
        }
        assert!(checked > 5_000, "{checked}");
    }
}
