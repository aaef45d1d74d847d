//! The offset of a point from the light: exact, in the light's frame, normalised to the tier's
//! operand width.
//!
//! `v` = point − location is taken in raw units (2⁻³², [`RAW_BITS`]) and is exact in 64 bits;
//! it is then scaled by a power of two so that its largest component has the tier's operand
//! width ([`Normalised`]). A world-frame light whose location lies within 2¹⁵ world units has a
//! faster path that gives the same result: the location split into `hi · 2¹⁶ + lo` ([`Near`]),
//! so that the offset is assembled from 32-bit pieces. A light under a non-uniform scale maps the
//! exact `v` into its local frame by the Q62 inverse of its ancestors' linear part, in 128-bit
//! arithmetic, before normalising ([`Frame::Local`]).

use crate::fixmath;
use crate::format::Point;
use crate::math;
use crate::placement::{self, RAW_BITS};
use crate::transform::Affine;
use core::cell::Cell;

/// The frame a light evaluates its points in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Frame {
    /// Evaluate in world coordinates (the transform, if any, is folded into the light).
    World,
    /// Map `v` into the local frame: `to_local · 2^(exp − 62)` is the inverse linear part.
    Local { to_local: [[i64; 3]; 3], exp: i32 },
}

impl Frame {
    /// The local frame of a light whose ancestors' linear part has the inverse `inverse`.
    pub(crate) const fn local(inverse: [[f64; 3]; 3]) -> Frame {
        let (to_local, exp) = placement::q62_inverse(inverse);
        Frame::Local { to_local, exp }
    }

    /// The light's direction in this frame, unit length in Q`bits`.
    pub(crate) const fn aim(&self, ancestors: &Affine, direction: [f32; 3], bits: u32) -> [i32; 3] {
        let d = placement::axis(ancestors, direction, matches!(self, Frame::World));
        let scale = bits as i32;
        [
            math::round(math::ldexp(d[0], scale)) as i32,
            math::round(math::ldexp(d[1], scale)) as i32,
            math::round(math::ldexp(d[2], scale)) as i32,
        ]
    }

    /// The light's direction in this frame from `direction` (the bits of an I16F16 vector, not
    /// all zero), unit length in Q`bits` and in Q`screen_bits`, in integers alone (the
    /// fixed-point sibling of [`aim`](Self::aim), for [`Light::aim`](super::Light::aim)).
    ///
    /// For a world-frame light the ancestors' linear part is applied first, read from its f32
    /// entries' bits ([`linear_q30`]; a positive uniform diagonal, the identity among them, is
    /// skipped: it changes no direction). Then, for widths of at most 15 bits (`fast`), in
    /// 32-bit arithmetic ([`unit16`]): every component within one step of the exact unit
    /// vector's (an angle error below √3·2^-14 ≈ 1.1e-4 rad); for wider ones (`precise`), the
    /// vector scaled by a power of two into [2^29, 2^30) ([`normalise32`]) and multiplied by
    /// its reciprocal length from [`fixmath::rsqrt64`] (within 3e-8 relative) ([`unit`]):
    /// every component within 3e-8 + 2^-(bits+1) of the exact one's (below 6e-8 rad). Each
    /// component is rounded to the nearest step; [`aim`](Self::aim) rounds the exact one.
    #[inline(always)]
    pub(crate) fn aim_fixed(
        &self,
        ancestors: &Affine,
        direction: [i32; 3],
        bits: u32,
        screen_bits: u32,
    ) -> ([i32; 3], [i32; 3]) {
        let d = &direction;
        // |m| < 2^30 and |d| ≤ 2^31: each product below 2^61, their sum below 2^63.
        let row = |m: &[i32; 3]| {
            fixmath::mul_wide_signed(m[0], d[0])
                + fixmath::mul_wide_signed(m[1], d[1])
                + fixmath::mul_wide_signed(m[2], d[2])
        };
        let w = match (self, linear_q30(&ancestors.linear)) {
            (Frame::World, Some(m)) => [row(&m[0]), row(&m[1]), row(&m[2])],
            _ => [d[0] as i64, d[1] as i64, d[2] as i64],
        };
        if bits <= 15 && screen_bits <= 15 {
            unit16(&w, bits, screen_bits)
        } else {
            unit(&w, bits, screen_bits)
        }
    }

    /// The non-zero offset `v` (raw units, largest magnitude `largest`) in this frame, normalised
    /// to `bits`. Inline, so that a light known at build time keeps only its own frame's path.
    #[inline(always)]
    pub(crate) fn normalised(&self, v: &[i64; 3], largest: u64, bits: u32) -> Normalised {
        match *self {
            Frame::World => {
                let (u, exp) = normalise32(v, largest, bits);
                Normalised::new(u, exp)
            }
            Frame::Local { ref to_local, exp } => local(to_local, exp, v, bits),
        }
    }
}

/// The offset `v` in the local frame of [`Frame::Local`] `{ to_local, exp }`, normalised to
/// `bits`: the exact offset, mapped exactly, rounded once. An ill-conditioned transform can make
/// the local offset far shorter than the world one, so nothing may be rounded before the sum (a
/// world offset and an inverse held to 30 bits each lost up to 2e-4 rad at a condition number
/// of 3e5). Out of line and cold: only lights under a non-uniform scale take it, and the rest
/// should not pay for its code in their hot path.
#[cold]
#[inline(never)]
fn local(to_local: &[[i64; 3]; 3], exp: i32, v: &[i64; 3], bits: u32) -> Normalised {
    let l = placement::map(to_local, v);
    let (u, exp_local) = normalise_wide(&l, bits);
    Normalised::new(u, exp_local + exp - placement::MAP_BITS)
}

/// The linear part `linear` (f32 entries) as integers `m` with `linear ≈ m · 2^e` for one
/// power of two 2^e, its largest entry in [2^29, 2^30) and every entry truncated to a multiple of
/// 2^-29 of it (integers alone: each entry's mantissa and exponent read from its bits); `None`
/// for a positive uniform diagonal (the identity among them), which changes no direction.
/// `linear` is invertible (the light compiled), so some entry is non-zero.
#[inline(never)]
fn linear_q30(linear: &[[f32; 3]; 3]) -> Option<[[i32; 3]; 3]> {
    let bits = [
        placement::bits(&linear[0]),
        placement::bits(&linear[1]),
        placement::bits(&linear[2]),
    ];
    let diagonal = bits[0][0];
    // Off the diagonal ±0, on it one positive value.
    let off = bits[0][1] | bits[0][2] | bits[1][0] | bits[1][2] | bits[2][0] | bits[2][1];
    if off << 1 == 0 && bits[1][1] == diagonal && bits[2][2] == diagonal && diagonal >> 31 == 0 {
        return None;
    }
    // value = ±mantissa · 2^(exponent − 150), exponent ≥ 1 (subnormals included).
    let decode = |b: u32| {
        let field = (b >> 23) & 0xff;
        let mantissa = (b & 0x7f_ffff) | if field == 0 { 0 } else { 1 << 23 };
        (mantissa, field.max(1))
    };
    let mut top = 0;
    for row in &bits {
        for &b in row {
            let (mantissa, exponent) = decode(b);
            if mantissa != 0 && exponent > top {
                top = exponent;
            }
        }
    }
    Some(bits.map(|row| {
        row.map(|b| {
            let (mantissa, exponent) = decode(b);
            // mantissa < 2^24: below 2^30 after the shift by 6.
            let m =
                fixmath::shift_saturating32(mantissa << 6, exponent as i32 - top as i32, u32::MAX)
                    as i32;
            if b >> 31 != 0 {
                -m
            } else {
                m
            }
        })
    }))
}

/// The unit vector along `w` (not zero) in Q`bits` and Q`screen_bits` (each at most 30),
/// components rounded to the nearest step: see [`Frame::aim_fixed`].
#[inline(never)]
fn unit(w: &[i64; 3], bits: u32, screen_bits: u32) -> ([i32; 3], [i32; 3]) {
    let (u, _) = normalise32(w, max_abs(w), 30);
    let m = u.map(i32::unsigned_abs);
    // |u|² < 3·2^60, at least 2^58.
    let n = fixmath::mul_wide(m[0], m[0])
        + fixmath::mul_wide(m[1], m[1])
        + fixmath::mul_wide(m[2], m[2]);
    // 1/|u| ≈ r · 2^(s − 63), s in {1, 2}.
    let (r, s) = fixmath::rsqrt64(n);
    let p = [
        fixmath::mul_wide(m[0], r),
        fixmath::mul_wide(m[1], r),
        fixmath::mul_wide(m[2], r),
    ];
    let round = |b: u32| {
        [
            rounded(p[0], u[0] < 0, s, b),
            rounded(p[1], u[1] < 0, s, b),
            rounded(p[2], u[2] < 0, s, b),
        ]
    };
    (round(bits), round(screen_bits))
}

/// [`unit`] for widths of at most 15 bits, in 32-bit arithmetic (16 × 16-bit products): `w`
/// scaled by a power of two to 17 bits and rounded to 16 (so every component within 2^-16 of
/// the largest's direction), its squared length's reciprocal root from [`fixmath::rsqrt30`]
/// (1.1e-4) refined by one Newton step (to 2e-8) and rounded to 16 bits (1.5e-5, a length
/// error only), each component rounded: within one step of Q`bits` of the exact unit vector's.
/// Inline, so that the widths are constants (and one rounding serves both when they are equal);
/// only `fast` takes it, so there is one copy.
#[inline(always)]
fn unit16(w: &[i64; 3], bits: u32, screen_bits: u32) -> ([i32; 3], [i32; 3]) {
    let largest = max_abs(w);
    let negative = [w[0] < 0, w[1] < 0, w[2] < 0];
    let u = if largest >> 32 == 0 {
        // A direction without a transform: the same in 32-bit shifts.
        let shift = fixmath::bit_length(largest as u32) as i32 - 17;
        let scale = |c: i64| {
            let m = c.unsigned_abs() as u32;
            if shift >= 0 {
                m >> shift
            } else {
                m << -shift
            }
        };
        [scale(w[0]), scale(w[1]), scale(w[2])]
    } else {
        let (u, _) = normalise32(w, largest, 17);
        [
            u[0].unsigned_abs(),
            u[1].unsigned_abs(),
            u[2].unsigned_abs(),
        ]
    };
    // Rounded to 16 bits, below 2^16 (the largest, in [2^15, 2^16), may lose a unit).
    let half = |c: u32| ((c + 1) >> 1).min((1 << 16) - 1);
    let m = [half(u[0]), half(u[1]), half(u[2])];
    // |u|² in [2^30, 3·2^32): each square below 2^32.
    let n = (m[0] * m[0]) as u64 + (m[1] * m[1]) as u64 + (m[2] * m[2]) as u64;
    // x in [2^26, 3·2^28): 1/√x ≈ r · 2^(j − 30), and x·4^j in [2^28, 2^30).
    let x = (n >> 4) as u32;
    let (r, j) = fixmath::rsqrt30(x);
    let x = x << (2 * j);
    // Newton: r·(3 − x·r²/2^60)/2 = r + r·e/2^29 with e = 2^28 − x·r²/2^32 (|e| < 2^16).
    let b = fixmath::mul_hi16(fixmath::mul_hi16(x, r), r);
    let e = (1i32 << 28) - b as i32;
    let refined = ((r as i32) << 8) + ((r as i32 * (e >> 2)) >> 19);
    // 1/√x ≈ r16 · 2^(j − 30), so 1/|u| = 1/(4√x) ≈ r16 · 2^(j − 32); r16 ≤ 2^16.
    let r16 = ((refined + 128) >> 8) as u32;
    let round = |b: u32| {
        // u_i/|u| · 2^b = m_i · r16 · 2^(j − 32 + b): a right shift by at least 16.
        let shift = 32 - j - b;
        let component = |k: usize| {
            let q = (((m[k] * r16) >> (shift - 1)) + 1) >> 1;
            let q = q.min(1 << b) as i32;
            if negative[k] {
                -q
            } else {
                q
            }
        };
        [component(0), component(1), component(2)]
    };
    (round(bits), round(screen_bits))
}

/// A unit vector's component u_i/|u| in Q`b` from p = |u_i|·r (1/|u| ≈ r · 2^(s − 63)): p ·
/// 2^(s − 63 + b), a right shift by at least 31, rounded to nearest, at most 2^b, with the sign.
#[inline(always)]
fn rounded(p: u64, negative: bool, s: u32, b: u32) -> i32 {
    let q = ((fixmath::shr64(p, 63 - s - b - 1) + 1) >> 1).min(1 << b) as i32;
    if negative {
        -q
    } else {
        q
    }
}

/// `v` in the light's frame, normalised: v (raw units) ≈ `u · 2^exp`, |u_i| < 2^OPERAND_BITS.
pub struct Normalised {
    pub u: [i32; 3],
    pub exp: i32,
    /// 1/|u| as a width holds it, for a width that shares it between the angle and the
    /// distance: found at most once per point, by whichever needs it first.
    inverse_length: Cell<Option<(u32, u32)>>,
}

impl Normalised {
    pub(crate) const fn new(u: [i32; 3], exp: i32) -> Normalised {
        Normalised {
            u,
            exp,
            inverse_length: Cell::new(None),
        }
    }

    /// 1/|u| in the width's form, found by `find` from u the first time it is asked for.
    #[inline(always)]
    pub(crate) fn inverse_length(&self, find: impl FnOnce(&[i32; 3]) -> (u32, u32)) -> (u32, u32) {
        match self.inverse_length.get() {
            Some(inverse) => inverse,
            None => {
                let inverse = find(&self.u);
                self.inverse_length.set(Some(inverse));
                inverse
            }
        }
    }
}

/// Where a point lies, for the per-point paths.
pub(crate) enum Located {
    Apex,
    /// Beyond the radius by the box test.
    Outside,
    At(Normalised),
}

/// point − `location` in raw units (2⁻³²), exact, and its largest component's magnitude.
pub(crate) fn offset(point: Point, location: &[i64; 3]) -> ([i64; 3], u64) {
    let mut v = [0i64; 3];
    for (i, c) in v.iter_mut().enumerate() {
        *c = ((point[i].to_bits() as i64) << (RAW_BITS - 16)) - location[i];
    }
    (v, max_abs(&v))
}

/// The location as `hi · 2^16 + lo` raw units (`lo` < 2^16), `hi` in the point format's units: then
/// v = (p − hi)·2^16 − lo, and while p − hi fits an i32 the offset is exact in 32-bit pieces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Near {
    pub hi: [i32; 3],
    lo: [u32; 3],
    /// Whether every `hi` fits an i32 (the location lies within 2^15 world units).
    pub usable: bool,
}

impl Near {
    pub(crate) const fn new(location: &[i64; 3]) -> Near {
        let mut near = Near {
            hi: [0; 3],
            lo: [0; 3],
            usable: true,
        };
        let mut i = 0;
        while i < 3 {
            let hi = location[i] >> 16;
            near.lo[i] = (location[i] & 0xffff) as u32;
            if hi < i32::MIN as i64 || hi > i32::MAX as i64 {
                near.usable = false;
            } else {
                near.hi[i] = hi as i32;
            }
            i += 1;
        }
        near
    }

    /// The location rounded to the nearest point unit (a half up), in point units: within
    /// √3/2 point units of it; `None` for a far location or one that rounds beyond an i32.
    pub(crate) fn rounded(&self) -> Option<[i32; 3]> {
        if !self.usable {
            return None;
        }
        let mut r = [0; 3];
        for ((r, &hi), &lo) in r.iter_mut().zip(&self.hi).zip(&self.lo) {
            *r = hi.checked_add((lo >> 15) as i32)?;
        }
        Some(r)
    }

    /// The world-frame offset of `point` in 32-bit pieces, normalised to `bits` (≤ 30) as
    /// [`normalise32`] would, exactly; `None` where this path does not apply (a far location, an
    /// offset beyond an i32 in point units, or one below 2^-16 world units). With `bound` (the
    /// radius in raw units, rounded up), a point beyond it on some axis is
    /// [`Outside`](Located::Outside).
    #[inline(always)]
    pub(crate) fn locate(&self, point: Point, bound: Option<u64>, bits: u32) -> Option<Located> {
        if !self.usable {
            return None;
        }
        // |v_i| = e_i·2^16 + r_i with r_i < 2^16.
        let mut e = [0u32; 3];
        let mut r = [0u32; 3];
        let mut neg = [false; 3];
        for i in 0..3 {
            let d = point[i].to_bits().checked_sub(self.hi[i])?;
            let lo = self.lo[i];
            (e[i], r[i], neg[i]) = if lo == 0 {
                (d.unsigned_abs(), 0, d < 0)
            } else if d > 0 {
                (d as u32 - 1, (1 << 16) - lo, false)
            } else {
                (d.unsigned_abs(), lo, true)
            };
        }
        let largest = e[0].max(e[1]).max(e[2]);
        if largest == 0 {
            if r == [0; 3] {
                return Some(Located::Apex);
            }
            return None;
        }
        if let Some(bound) = bound {
            // |v_i| ≥ e_i·2^16 > bound: beyond the radius (a conservative box).
            if largest as u64 > bound >> 16 {
                return Some(Located::Outside);
            }
        }
        // max|v_i| has 16 + bit_length(largest) bits.
        let exp = 16 + fixmath::bit_length(largest) as i32 - bits as i32;
        let mut u = [0i32; 3];
        for i in 0..3 {
            let m = if exp >= 16 {
                e[i] >> (exp - 16)
            } else if exp >= 0 {
                (e[i] << (16 - exp)) | (r[i] >> exp)
            } else {
                ((e[i] << 16) | r[i]) << -exp
            } as i32;
            u[i] = if neg[i] { -m } else { m };
        }
        Some(Located::At(Normalised::new(u, exp)))
    }
}

fn max_abs(v: &[i64; 3]) -> u64 {
    v[0].unsigned_abs()
        .max(v[1].unsigned_abs())
        .max(v[2].unsigned_abs())
}

/// Scales `v` by a power of two so that `largest` = max|v_i| > 0 lands in [2^(bits−1), 2^bits),
/// `bits` ≤ 30: a left shift is exact, a right shift truncates magnitudes. Returns the scaled
/// vector and the exponent e with v ≈ result · 2^e. On 32-bit halves: no 64-bit shift calls.
#[inline(always)]
fn normalise32(v: &[i64; 3], largest: u64, bits: u32) -> ([i32; 3], i32) {
    let exp = fixmath::bit_length64(largest) as i32 - bits as i32;
    let scale = |c: i64| {
        let m = c.unsigned_abs();
        // The result is below 2^bits; for exp < 0 so is m.
        let m = if exp >= 0 {
            fixmath::shr64(m, exp as u32)
        } else {
            (m as u32) << -exp
        } as i32;
        if c < 0 {
            -m
        } else {
            m
        }
    };
    ([scale(v[0]), scale(v[1]), scale(v[2])], exp)
}

/// [`normalise32`] of a 128-bit vector, on 32- and 64-bit pieces (no 128-bit shift calls): the
/// bit length of its largest magnitude is that of the three magnitudes or'd. A zero vector stays
/// zero.
fn normalise_wide(v: &[i128; 3], bits: u32) -> ([i32; 3], i32) {
    let m = [
        v[0].unsigned_abs(),
        v[1].unsigned_abs(),
        v[2].unsigned_abs(),
    ];
    let top = m[0] | m[1] | m[2];
    let mut length = 0;
    let mut k = 4;
    while k > 0 {
        k -= 1;
        let word = (top >> (32 * k)) as u32;
        if word != 0 {
            length = 32 * k + fixmath::bit_length(word);
            break;
        }
    }
    let exp = length as i32 - bits as i32;
    let signed = |i: usize| {
        let u = shift_wide(&m[i], exp) as i32;
        if v[i] < 0 {
            -u
        } else {
            u
        }
    };
    ([signed(0), signed(1), signed(2)], exp)
}

/// `m · 2^-exp` truncated, for a result below 2^30 (one copy, not inlined three times).
#[inline(never)]
fn shift_wide(m: &u128, exp: i32) -> u32 {
    let (hi, lo) = ((*m >> 64) as u64, *m as u64);
    // For exp < 0 the magnitude is below 2^30 already; a non-zero hi needs exp > 34.
    if exp < 0 {
        (lo as u32) << -exp
    } else if exp >= 64 {
        fixmath::shr64(hi, exp as u32 - 64)
    } else if hi == 0 {
        fixmath::shr64(lo, exp as u32)
    } else {
        fixmath::shr64(lo, exp as u32) | (hi as u32) << (64 - exp)
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::format::I16F16;

    /// Locations with and without a fraction below the point unit, each sign, and points from
    /// the apex's neighbourhood (where the 32-bit path hands over) to far away: the 32-bit
    /// path's offset is the exact one normalised, and its box test never cuts a point inside
    /// the bound.
    #[test]
    fn near_is_the_exact_offset() {
        let mut next = crate::math::draws(0x2545_f491_4f6c_dd1d);
        let mut checked = 0;
        for _ in 0..20_000 {
            let location = [0, 1, 2].map(|_| {
                let r = next();
                let whole = (r >> 40) as i64 % (1 << 23) - (1 << 22);
                let fraction = if r & 1 == 0 {
                    0
                } else {
                    (r >> 8) as i64 & 0xffff
                };
                (whole << 16) | fraction
            });
            let near = Near::new(&location);
            let r = next();
            let reach = 1i64 << (r % 31);
            let point = [0, 1, 2].map(|i| {
                let offset = (next() as i64).rem_euclid(2 * reach + 1) - reach;
                I16F16::from_bits(
                    ((location[i] >> 16) + offset).clamp(i32::MIN as i64, i32::MAX as i64) as i32,
                )
            });
            let (v, largest) = offset(point, &location);
            let bound = if r & 2 == 0 {
                u64::MAX
            } else {
                (r >> 8) % (1 << 48)
            };
            for bits in [14, 30] {
                match near.locate(point, Some(bound), bits) {
                    Some(Located::At(n)) => {
                        let exact = Frame::World.normalised(&v, largest, bits);
                        assert_eq!((n.u, n.exp), (exact.u, exact.exp), "{location:?} {point:?}");
                        checked += 1;
                    }
                    Some(Located::Outside) => assert!(largest > bound, "{location:?} {point:?}"),
                    Some(Located::Apex) => assert_eq!(largest, 0),
                    None => {}
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
    }

    /// xorshift64, for the fixed-point aim's tests.
    /// An I16F16 component's bits of any magnitude class, either sign, or 0.
    fn component(r: u64) -> i32 {
        match r % 8 {
            0 => 0,
            1 => i32::MIN,
            2 => i32::MAX,
            _ => {
                let m = ((r >> 8) as u32 >> (r >> 3 & 31)) as i32;
                if r >> 63 == 0 {
                    m
                } else {
                    -m
                }
            }
        }
    }

    /// A world-frame light's linear part (a rotation times a uniform scale): the identity, a
    /// positive or negative uniform diagonal, a signed permutation, or any rotation, at scales
    /// 2^-40 to 2^40.
    fn linear(next: &mut impl FnMut() -> u64) -> [[f32; 3]; 3] {
        let r = next();
        let s = libm::exp2f((r >> 8) as f32 % 81.0 - 40.0) * if r >> 63 == 0 { 1.0 } else { -1.0 };
        let unit = |r: u64| (r >> 40) as f32 / (1u64 << 24) as f32 - 0.5;
        let m = match r % 5 {
            0 => return Affine::IDENTITY.linear,
            1 => Affine::IDENTITY.linear,
            2 => [[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]],
            _ => {
                Affine::rotation(
                    [unit(next()), unit(next()), unit(next())],
                    7.0 * unit(next()),
                )
                .linear
            }
        };
        m.map(|row| row.map(|x| x * s))
    }

    /// The fixed-point aim against the exact unit vector (f64, from the exact input) in both
    /// widths and both frames: in Q30 within half a step plus the reciprocal square root's 3e-8
    /// relative, in Q14 (the 32-bit path) within one step, never beyond the unit vector's
    /// length, and axes exact in Q14 (in Q30 within one step).
    #[test]
    fn fixed_aim_is_the_unit_vector() {
        let mut next = crate::math::draws(0x9e37_79b9_7f4a_7c15);
        let mut worst = [0.0f64; 2];
        let mut checked = 0;
        for _ in 0..60_000 {
            let linear = linear(&mut next);
            let ancestors = Affine {
                linear,
                ..Affine::IDENTITY
            };
            let d = [0; 3].map(|_| component(next()));
            if d == [0; 3] {
                continue;
            }
            let world = !next().is_multiple_of(4);
            let frame = if world {
                Frame::World
            } else {
                Frame::Local {
                    to_local: [[0; 3]; 3],
                    exp: 0,
                }
            };
            let exact = {
                let d = d.map(|c| c as f64);
                let w = if world {
                    [0, 1, 2].map(|r| (0..3).map(|c| linear[r][c] as f64 * d[c]).sum::<f64>())
                } else {
                    d
                };
                let n = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
                if n == 0.0 || !n.is_finite() {
                    continue;
                }
                w.map(|c| c / n)
            };
            for (k, bits) in [14u32, 30].into_iter().enumerate() {
                let (u, screen) = frame.aim_fixed(&ancestors, d, bits, 14);
                let scale = (1u64 << bits) as f64;
                // Q14 and the screen with it by unit16 (one step), Q30 by unit (half a step and
                // the reciprocal root's 3e-8).
                let path16 = bits <= 15;
                for i in 0..3 {
                    let error = (u[i] as f64 - exact[i] * scale).abs();
                    assert!(
                        error <= if path16 { 1.0 } else { 0.5 + 5e-8 * scale },
                        "{d:?} {linear:?} {bits}: {u:?} {exact:?}"
                    );
                    assert!(u[i].unsigned_abs() <= 1 << bits);
                    worst[k] = worst[k].max(error / scale);
                    let error = (screen[i] as f64 - exact[i] * 16384.0).abs();
                    assert!(
                        error <= if path16 { 1.0 } else { 0.5 + 5e-8 * 16384.0 },
                        "{d:?} {linear:?}: {screen:?}"
                    );
                }
            }
            checked += 1;
        }
        assert!(checked > 40_000, "{checked}");
        // Within the bound, and not far from it (the bound is not slack).
        assert!(worst[1] <= 5e-8 + 2f64.powi(-31), "{worst:?}");
        for (axis, sign) in [(0, 1), (1, -1), (2, 1), (0, -1)] {
            for m in [1, 1 << 16, i32::MAX] {
                let mut d = [0; 3];
                d[axis] = sign * m;
                for bits in [14, 30] {
                    let (u, _) = Frame::World.aim_fixed(&Affine::IDENTITY, d, bits, 14);
                    let mut f = [0.0f32; 3];
                    f[axis] = sign as f32;
                    let expected = Frame::World.aim(&Affine::IDENTITY, f, bits);
                    if bits == 14 || m != i32::MAX {
                        // A power of two (and any axis in Q14) comes out exact.
                        assert_eq!(u, expected, "{d:?}");
                    } else {
                        // 2^31 − 1 truncates to 2^30 − 1, whose reciprocal root is short by
                        // 1e-9: one step of Q30.
                        assert!(u[axis].abs_diff(expected[axis]) <= 1, "{d:?} {u:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn wide_normalisation_truncates_as_a_shift() {
        let mut x = 0x853c_49e6_748f_ea9bu64;
        for k in 0..20_000u32 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let top = ((x as u128) << 64 | x.rotate_left(7) as u128) >> (1 + k % 127);
            let v = [
                top as i128,
                -((top >> (k % 40)) as i128),
                (top >> (k % 3)) as i128,
            ];
            for bits in [14, 30] {
                let (u, exp) = normalise_wide(&v, bits);
                let largest = v.iter().map(|c| c.unsigned_abs()).max().unwrap();
                let length = 128 - largest.leading_zeros() as i32;
                assert_eq!(exp, length - bits as i32);
                for i in 0..3 {
                    let m = v[i].unsigned_abs();
                    let shifted = if exp >= 0 { m >> exp } else { m << -exp } as i32;
                    assert_eq!(
                        u[i],
                        if v[i] < 0 { -shifted } else { shifted },
                        "{v:?} {bits}"
                    );
                }
            }
        }
        assert_eq!(normalise_wide(&[0; 3], 30).0, [0; 3]);
    }
}
