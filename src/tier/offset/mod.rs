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

mod aim;

use crate::fixmath;
use crate::format::Point;
use crate::placement::{self, RAW_BITS};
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

    /// 1/|u| in the width's form if it has been found.
    #[inline(always)]
    pub(crate) fn known_inverse_length(&self) -> Option<(u32, u32)> {
        self.inverse_length.get()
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
