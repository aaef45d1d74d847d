//! A light's axis in its frame: from f32 as compiling does ([`Frame::aim`]), or from the
//! point format in integers alone ([`Frame::aim_fixed`], for `Light::aim`).

use super::{max_abs, normalise32, Frame};
use crate::fixmath;
use crate::math;
use crate::placement;
use crate::transform::Affine;

impl Frame {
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
    /// fixed-point sibling of [`aim`](Self::aim), for [`Light::aim`](crate::Light::aim)).
    ///
    /// For a world-frame light the ancestors' linear part is applied first, read from its f32
    /// entries' bits ([`linear_q30`]; a positive uniform diagonal, the identity among them, is
    /// skipped: it changes no direction). Then, for widths of at most 15 bits (`fast`), in
    /// 32-bit arithmetic ([`unit16`]): every component within one step of the exact unit
    /// vector's (an angle error below √3·2^-14 ≈ 1.1e-4 rad); for wider ones (`precise`), the
    /// vector scaled by a power of two into [2^29, 2^30) ([`normalise32`]) and multiplied by
    /// its reciprocal length from [`fixmath::rsqrt64`] (within 3e-8 relative) ([`unit()`]):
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

/// [`unit()`] for widths of at most 15 bits, in 32-bit arithmetic (16 × 16-bit products): `w`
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

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;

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
}
