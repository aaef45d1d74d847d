//! The cone: the spot factor of Table 4.7 from the angle θ between the offset and the axis.
//!
//! θ ≥ cutOffAngle and θ ≤ beamWidth are decided without any angle, by comparing |v × d|²·cos²α
//! with (v·d)²·sin²α ([`Threshold`]), or in the 32-bit kernel |v × d|² with (v·d)²·tan²α
//! ([`Tan2`]); only inside the ramp is θ = atan2(|v × d|, v·d) computed, and the factor is
//! (cutOffAngle − θ) / (cutOffAngle − beamWidth).

use super::arith::{cross_norm2, half_pi, is_narrow, one, Tier};
use crate::fixmath::{self, Scaled, Scaled16};
use crate::math;
use core::cmp::Ordering;

/// An angle threshold for the squared comparison |v × d|²·cos²α against (v·d)²·sin²α.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Threshold {
    /// cos²α and sin²α in Q32, saturated at 2^32 − 1.
    cos2: u32,
    sin2: u32,
    /// The 32-bit kernel's form.
    tan2: Tan2,
}

/// For the 32-bit kernel: min(tan²α, cot²α) ≈ `mant · 2^-(16 + shift)`, `mant ≤ 2^16`, with
/// `cot` telling which (0 for α = 0 or π/2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Tan2 {
    mant: u32,
    shift: u32,
    cot: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Cone {
    /// θ ≥ cutOffAngle → 0, otherwise 1.
    Hard { cut_off: Threshold },
    /// The linear ramp (θ − cutOffAngle) / (beamWidth − cutOffAngle).
    Ramp {
        cut_off: Threshold,
        beam_width: Threshold,
        /// cutOffAngle in Q`FRAC_BITS` radians.
        cut_off_angle: i64,
        inverse_penumbra: Scaled,
        /// 1 / penumbra to 16 bits (the 32-bit kernel's form).
        inverse_penumbra16: Scaled16,
    },
}

/// The 32-bit kernel scales v·d and the components of v × d by 2^-13 before squaring them:
/// |v|·|d| < √3·2^28, so the sum of the squares stays below 3·2^30.
const NARROW_SHIFT: u32 = 13;

impl Threshold {
    const fn new(angle: f64) -> Threshold {
        let (s, c) = math::sin_cos(angle);
        Threshold {
            cos2: q32_saturated(c * c),
            sin2: q32_saturated(s * s),
            tan2: tan2(angle),
        }
    }

    /// θ compared with this threshold's angle, from w2 = |v × d|² and s2 = (v·d)², v·d > 0.
    ///
    /// Compares w2·cos²α with s2·sin²α exactly up to the 32-bit truncation of each of w2 and s2
    /// (each keeps its own exponent, so neither loses its bits to the other).
    fn compare(&self, w2: u64, s2: u64) -> Ordering {
        let (w, w_exp) = top_bits(w2);
        let (s, s_exp) = top_bits(s2);
        let (a, b) = (
            fixmath::mul_wide(w as u32, self.cos2),
            fixmath::mul_wide(s as u32, self.sin2),
        );
        // Compare a·2^w_exp with b·2^s_exp.
        if w_exp >= s_exp {
            compare_shifted(a, b, w_exp - s_exp)
        } else {
            compare_shifted(b, a, s_exp - w_exp).reverse()
        }
    }
}

impl Tan2 {
    /// From sin²α and cos²α.
    const fn new(sin2: f64, cos2: f64) -> Tan2 {
        let (num, den, cot) = if sin2 <= cos2 {
            (sin2, cos2, false)
        } else {
            (cos2, sin2, true)
        };
        let r = num / den;
        if r <= 0.0 {
            return Tan2 {
                mant: 0,
                shift: 0,
                cot,
            };
        }
        // r in [2^e, 2^(e+1)), e ≤ 0: mant = r·2^(15 − e) in [2^15, 2^16], shift = −e − 1.
        let e = math::exponent(r);
        let shift = -e - 1;
        let mant = math::round(math::ldexp(r, 15 - e)) as u32;
        if shift < 0 {
            // r = 1 (α = π/4): mant = 2^16 with shift 0.
            Tan2 {
                mant: 1 << 16,
                shift: 0,
                cot,
            }
        } else if shift >= 32 {
            Tan2 {
                mant: 0,
                shift: 0,
                cot,
            }
        } else {
            Tan2 {
                mant,
                shift: shift as u32,
                cot,
            }
        }
    }

    /// θ < α, from w2 = |v × d|² and s2 = (v·d)² (scaled alike, each below 2^32), v·d > 0.
    #[inline(always)]
    pub(crate) fn below(&self, w2: u32, s2: u32) -> bool {
        if self.cot {
            fixmath::mul_hi16(w2, self.mant) >> self.shift < s2
        } else {
            w2 < fixmath::mul_hi16(s2, self.mant) >> self.shift
        }
    }
}

/// x in [0, 1] in Q32, rounded, saturated at 2^32 − 1.
const fn q32_saturated(x: f64) -> u32 {
    let q = math::round(math::ldexp(x, 32));
    if q > u32::MAX as i64 {
        u32::MAX
    } else {
        q as u32
    }
}

/// The 32-bit threshold for `angle` in [0, π/2].
pub(crate) const fn tan2(angle: f64) -> Tan2 {
    let (s, c) = math::sin_cos(angle);
    Tan2::new(s * s, c * c)
}

/// `x` as `(m, e)` with `m < 2^32` and x ≈ m·2^e (truncated).
fn top_bits(x: u64) -> (u64, u32) {
    let e = (64 - x.leading_zeros()).saturating_sub(32);
    (x >> e, e)
}

/// `a·2^k` compared with `b`, exactly.
fn compare_shifted(a: u64, b: u64, k: u32) -> Ordering {
    if k >= 64 || a > b >> k {
        if a == 0 {
            // 0 against b ≥ 0.
            0.cmp(&b)
        } else {
            Ordering::Greater
        }
    } else if a < b >> k {
        Ordering::Less
    } else if b & ((1 << k) - 1) != 0 {
        // Equal top parts; b has more below.
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

impl Cone {
    /// The cone for beamWidth `beam` and cutOffAngle `cut_off`, both already at most π/2.
    pub(crate) const fn new<T: Tier>(beam: f64, cut_off: f64) -> Cone {
        // A penumbra narrower than half the angle tolerance is a hard edge within the contract.
        if cut_off - beam <= T::CONTRACT.angle / 2.0 {
            return Cone::Hard {
                cut_off: Threshold::new(cut_off),
            };
        }
        Cone::Ramp {
            cut_off: Threshold::new(cut_off),
            beam_width: Threshold::new(beam),
            cut_off_angle: math::round(math::ldexp(cut_off, T::FRAC_BITS as i32)),
            inverse_penumbra: Scaled::from_f64(1.0 / (cut_off - beam)),
            inverse_penumbra16: Scaled16::from_scaled(Scaled::from_f64(1.0 / (cut_off - beam))),
        }
    }

    /// Whether the cone has a ramp.
    pub(crate) const fn is_ramp(&self) -> bool {
        matches!(self, Cone::Ramp { .. })
    }

    /// The spot factor in Q`FRAC_BITS` for a point with v·d = `s` > 0.
    pub(crate) fn spot<T: Tier>(&self, u: &[i32; 3], d: &[i32; 3], s: i64) -> u64 {
        if is_narrow::<T>() {
            return self.spot_narrow::<T>(u, d, s as i32);
        }
        let x = (s >> T::PRODUCT_SHIFT) as u64;
        let s2 = fixmath::mul_wide(x as u32, x as u32);
        let w2 = cross_norm2::<T>(u, d);
        match *self {
            Cone::Hard { cut_off } => {
                if cut_off.compare(w2, s2) == Ordering::Less {
                    one::<T>()
                } else {
                    0
                }
            }
            Cone::Ramp {
                cut_off,
                beam_width,
                cut_off_angle,
                inverse_penumbra,
                ..
            } => {
                if cut_off.compare(w2, s2) != Ordering::Less {
                    return 0;
                }
                if beam_width.compare(w2, s2) != Ordering::Greater {
                    return one::<T>();
                }
                let angle = fixmath::atan2_first_quadrant(
                    fixmath::isqrt(w2),
                    x,
                    T::ATAN,
                    T::FRAC_BITS,
                    const { half_pi::<T>() },
                );
                let below_cut_off = (cut_off_angle - angle).max(0) as u64;
                inverse_penumbra
                    .mul_shifted(below_cut_off, 0, one::<T>())
                    .min(one::<T>())
            }
        }
    }

    /// [`Cone::spot`] in 32-bit arithmetic, for a narrow tier: |u_i|, |d_i| ≤ 2^14, s = u·d > 0.
    #[inline(always)]
    fn spot_narrow<T: Tier>(&self, u: &[i32; 3], d: &[i32; 3], s: i32) -> u64 {
        let (w2, s2) = fixmath::cone_squares(u, d, s, NARROW_SHIFT);
        let x = s as u32 >> NARROW_SHIFT;
        match *self {
            Cone::Hard { cut_off } => {
                if cut_off.tan2.below(w2, s2) {
                    one::<T>()
                } else {
                    0
                }
            }
            Cone::Ramp {
                cut_off,
                beam_width,
                cut_off_angle,
                inverse_penumbra16,
                ..
            } => {
                if !cut_off.tan2.below(w2, s2) {
                    return 0;
                }
                if beam_width.tan2.below(w2, s2) {
                    return one::<T>();
                }
                let angle = fixmath::atan2_q15(
                    w2,
                    x,
                    const { &fixmath::atan_q15(T::ATAN) },
                    const { half_pi::<T>() as i32 },
                );
                let below_cut_off = (cut_off_angle as i32 - angle).max(0) as u32;
                let Scaled16 { mant, exp } = inverse_penumbra16;
                fixmath::shift_saturating32(below_cut_off * mant, exp, one::<T>() as u32) as u64
            }
        }
    }
}
