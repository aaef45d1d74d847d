//! The cone: the spot factor of Table 4.7 from the angle θ between the offset and the axis.
//!
//! θ ≥ cutOffAngle and θ ≤ beamWidth are decided without any angle, by comparing squares: a wide
//! width compares |v × d|²·cos²α with (v·d)²·sin²α ([`Squares`], 64-bit products), a narrow one
//! |v × d|² with (v·d)²·tan²α ([`Tan2`], 32-bit products). Only inside the ramp is θ computed
//! (by each width: the arcsine of the smaller of its sine and cosine), and the factor is
//! (cutOffAngle − θ) / (cutOffAngle − beamWidth). A light's [`Cone`] holds its edges in the one form its width compares with
//! (its [`Form`]); the per-point evaluations are the widths' (`narrow`, `wide`).
//!
//! The form is a variant rather than a type chosen by the tier because `Light::compile` is a
//! generic `const fn`, and stable Rust cannot call a trait method there to build a value of a
//! tier's associated type; so both tiers' lights have the same layout, each width reads only its
//! own variant, and compiling for a width never builds the other.

use crate::fixmath::{self, Scaled};
use crate::math;
use core::cmp::Ordering;

/// The form of a cone's edges, and so of the whole cone.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// [`Tan2`] edges and 1 / penumbra to [`TANGENT_MANTISSA_BITS`] bits (32-bit kernels).
    Tangent,
    /// [`Squares`] edges and 1 / penumbra to 32 bits (64-bit kernels).
    Squares,
}

/// Significant bits of 1 / penumbra in the tangent form: its product with a Q15 angle is one
/// 32-bit multiply.
const TANGENT_MANTISSA_BITS: u32 = 16;

/// A light's cone, in the form of its width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cone {
    /// The tangent form.
    Tangent(Beam<Tan2>),
    /// The squares form.
    Squares(Beam<Squares>),
}

/// A cone with edges `E`: a hard edge, or a ramp between beamWidth and cutOffAngle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Beam<E> {
    /// θ ≥ cutOffAngle → 0, otherwise 1.
    Hard { cut_off: E },
    /// The linear ramp (θ − cutOffAngle) / (beamWidth − cutOffAngle).
    Ramp {
        cut_off: E,
        beam_width: E,
        /// cutOffAngle in Q`FRAC_BITS` radians.
        cut_off_angle: i32,
        /// 1 / (cutOffAngle − beamWidth), to the form's bits.
        inverse_penumbra: Scaled,
    },
}

/// An edge in the squares form: |v × d|²·cos²α against (v·d)²·sin²α.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Squares {
    /// cos²α in Q32, saturated at 2^32 − 1.
    cos2: u32,
    /// sin²α ≈ `sin2 · 2^-(32 + shift)`, `sin2` in [2^31, 2^32) below α = π/4 (so a narrow
    /// cone keeps 32 significant bits), saturated at 2^32 − 1 above.
    sin2: u32,
    shift: u32,
}

/// An edge in the tangent form: min(tan²α, cot²α) ≈ `mant · 2^-(16 + shift)`,
/// `mant ≤ 2^16`, with `cot` telling which (0 for α = 0 or π/2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tan2 {
    mant: u32,
    shift: u32,
    cot: bool,
}

/// A edge form's per-point tests, from what a point gives them (`Point`: the squares of
/// |v × d| and of v·d, scaled alike, v·d > 0).
pub trait Edge: Copy {
    /// A point's squares, as this form compares them.
    type Point: Copy;
    /// θ < α.
    fn inside(&self, p: Self::Point) -> bool;
    /// Whether θ at or below beamWidth `self` gives 1 without the ramp: θ ≤ α in the squares
    /// form, θ < α in the tangent form (a point at θ = α goes to the ramp).
    fn lit(&self, p: Self::Point) -> bool;
}

impl<E: Edge> Beam<E> {
    /// The spot factor in Table 4.7's order, with `one` for 1: 0 at or beyond cutOffAngle, 1
    /// within beamWidth, and `ramp(cut_off_angle, inverse_penumbra)` between. `ramps` false (a
    /// tier without the ramp, which compiles no light with one) leaves `ramp` out of the code:
    /// a ramp would then be lit to cutOffAngle.
    #[inline(always)]
    pub(crate) fn spot(
        &self,
        p: E::Point,
        one: u64,
        ramps: bool,
        ramp: impl FnOnce(i32, Scaled) -> u64,
    ) -> u64 {
        match *self {
            Beam::Hard { cut_off } => {
                if cut_off.inside(p) {
                    one
                } else {
                    0
                }
            }
            Beam::Ramp {
                cut_off,
                beam_width,
                cut_off_angle,
                inverse_penumbra,
            } => {
                if !cut_off.inside(p) {
                    return 0;
                }
                if !ramps || beam_width.lit(p) {
                    return one;
                }
                ramp(cut_off_angle, inverse_penumbra)
            }
        }
    }
}

impl Cone {
    /// The cone for beamWidth `beam` and cutOffAngle `cut_off`, both already at most π/2, in
    /// `form`, for a tier with angles in Q`frac_bits` and the angle tolerance `tolerance`.
    pub(crate) const fn new(
        beam: f64,
        cut_off: f64,
        form: Form,
        tolerance: f64,
        frac_bits: u32,
    ) -> Cone {
        // A penumbra narrower than half the angle tolerance is a hard edge within the contract.
        if cut_off - beam <= tolerance / 2.0 {
            return match form {
                Form::Tangent => Cone::Tangent(Beam::Hard {
                    cut_off: tan2(cut_off),
                }),
                Form::Squares => Cone::Squares(Beam::Hard {
                    cut_off: Squares::new(cut_off),
                }),
            };
        }
        let cut_off_angle = math::round(math::ldexp(cut_off, frac_bits as i32)) as i32;
        let inverse_penumbra = Scaled::from_f64(1.0 / (cut_off - beam));
        match form {
            Form::Tangent => Cone::Tangent(Beam::Ramp {
                cut_off: tan2(cut_off),
                beam_width: tan2(beam),
                cut_off_angle,
                inverse_penumbra: inverse_penumbra.rounded(TANGENT_MANTISSA_BITS),
            }),
            Form::Squares => Cone::Squares(Beam::Ramp {
                cut_off: Squares::new(cut_off),
                beam_width: Squares::new(beam),
                cut_off_angle,
                inverse_penumbra,
            }),
        }
    }

    /// Whether the cone has a ramp.
    pub(crate) const fn is_ramp(&self) -> bool {
        matches!(
            self,
            Cone::Tangent(Beam::Ramp { .. }) | Cone::Squares(Beam::Ramp { .. })
        )
    }
}

impl Squares {
    const fn new(angle: f64) -> Squares {
        let (s, c) = math::sin_cos(angle);
        let sin2 = s * s;
        // sin²α in [2^e, 2^(e+1)) for e < −1: scaled by 2^(−e−1) into [1/2, 1).
        let shift = if sin2 > 0.0 && sin2 < 0.5 {
            (-math::exponent(sin2) - 1) as u32
        } else {
            0
        };
        Squares {
            cos2: q32_saturated(c * c),
            sin2: q32_saturated(math::ldexp(sin2, shift as i32)),
            shift,
        }
    }

    /// θ compared with this edge's angle, from a point's [`Tops`] (v·d > 0).
    ///
    /// Compares w2·cos²α with s2·sin²α exactly up to the 32-bit truncation of each of w2 and s2
    /// (each keeps its own exponent, so neither loses its bits to the other).
    fn compare(&self, Tops { w, w_exp, s, s_exp }: Tops) -> Ordering {
        let (a, b) = (
            fixmath::mul_wide(w, self.cos2),
            fixmath::mul_wide(s, self.sin2),
        );
        // Compare a·2^(w_exp + shift) with b·2^s_exp: sin²α is sin2·2^−shift in Q32.
        let w_exp = w_exp + self.shift;
        if w_exp >= s_exp {
            compare_shifted(a, b, w_exp - s_exp)
        } else {
            compare_shifted(b, a, s_exp - w_exp).reverse()
        }
    }
}

/// A point's squares w2 = |v × d|² and s2 = (v·d)² (each below 2^64) as the squares form
/// compares them: each to its top 32 bits, `w2 ≈ w·2^w_exp` and `s2 ≈ s·2^s_exp`, found once
/// for both edges.
#[derive(Clone, Copy, Debug)]
pub struct Tops {
    w: u32,
    w_exp: u32,
    s: u32,
    s_exp: u32,
}

impl Tops {
    #[inline(always)]
    pub(crate) fn new(w2: u64, s2: u64) -> Tops {
        let (w, w_exp) = top_bits(w2);
        let (s, s_exp) = top_bits(s2);
        Tops { w, w_exp, s, s_exp }
    }
}

impl Edge for Squares {
    type Point = Tops;

    #[inline(always)]
    fn inside(&self, p: Tops) -> bool {
        self.compare(p) == Ordering::Less
    }

    #[inline(always)]
    fn lit(&self, p: Tops) -> bool {
        self.compare(p) != Ordering::Greater
    }
}

/// (w2, s2) = (|v × d|², (v·d)²), scaled alike, each below 2^32.
impl Edge for Tan2 {
    type Point = (u32, u32);

    #[inline(always)]
    fn inside(&self, (w2, s2): (u32, u32)) -> bool {
        self.below(w2, s2)
    }

    #[inline(always)]
    fn lit(&self, (w2, s2): (u32, u32)) -> bool {
        self.below(w2, s2)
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

/// The tangent-form edge for `angle` in [0, π/2].
pub(crate) const fn tan2(angle: f64) -> Tan2 {
    let (s, c) = math::sin_cos(angle);
    Tan2::new(s * s, c * c)
}

/// `x` as `(m, e)` with `m < 2^32` and x ≈ m·2^e (truncated).
#[inline(always)]
fn top_bits(x: u64) -> (u32, u32) {
    let e = fixmath::bit_length64(x).saturating_sub(32);
    (fixmath::shr64(x, e), e)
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

/// Offsets at every angle of the first quadrant from three axes, for the widths' ramp tests:
/// `(u, d, axis, exact)` with `u` of largest magnitude in [2^(bits − 1), 2^bits), `d` the axis
/// rounded to Q`bits` and `exact` the angle between `u` and the unrounded `axis`, radians.
#[cfg(test)]
pub(crate) fn offsets_at_angles(bits: u32) -> impl Iterator<Item = ([i32; 3], [i32; 3], f64)> {
    let one = (1u64 << bits) as f64;
    let axes = [
        [0.0, 0.0, 1.0],
        [0.3, -0.5, 0.81],
        [0.577, 0.577, -0.577f64],
    ];
    axes.into_iter().flat_map(move |axis| {
        let norm = |v: [f64; 3]| libm::sqrt(v.iter().map(|c| c * c).sum::<f64>());
        let a = axis.map(|c| c / norm(axis));
        let d = a.map(|c| libm::round(c * one) as i32);
        // A unit vector perpendicular to the axis.
        let p = if a[2].abs() < 0.9 {
            [0.0, 0.0, 1.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let along = a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
        let e = [0, 1, 2].map(|i| p[i] - along * a[i]);
        let e = e.map(|c| c / norm(e));
        (1..20_000).flat_map(move |step| {
            let theta = step as f64 * core::f64::consts::FRAC_PI_2 / 20_000.0;
            let (sin, cos) = (libm::sin(theta), libm::cos(theta));
            [0.501, 0.55, 0.7, 0.85, 0.999].map(move |length| {
                let v = [0, 1, 2].map(|i| cos * a[i] + sin * e[i]);
                let largest = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                let u = v.map(|c| libm::round(c / largest * length * (one - 1.0)) as i32);
                let uf = u.map(|c| c as f64);
                let cos_exact = (uf[0] * a[0] + uf[1] * a[1] + uf[2] * a[2]) / norm(uf);
                (u, d, libm::acos(cos_exact.min(1.0)))
            })
        })
    })
}
