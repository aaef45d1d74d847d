//! Spans of a row: the runs of a line of points that are certainly dark or certainly fully lit,
//! settled without a look at each of their points.
//!
//! Along a line of points v(t) = v₀ + t·s (offsets from the light), the points inside a convex
//! set form one interval of t. Two convex sets decide a row:
//! - K, the cone of angle cutOffAngle + margin/2 cut by the ball of radius r·(1 + margin/2)
//!   (the screen's [`MARGIN`](super::screen::MARGIN)): every point the light reaches is inside,
//!   and every point the screen calls [`Dark`](Verdict::Dark) is outside (its look errs by less
//!   than margin/2);
//! - L, the cone of angle (beamWidth or the hard edge) − margin/2 cut by the ball of radius
//!   r·(1 − margin/2), for a light that does not attenuate inside its radius: every point the
//!   screen calls [`Lit`](Verdict::Lit) is inside, and every point inside gets on × intensity.
//!
//! So a row's looks certify whole runs:
//! - a point `a` the screen calls dark and a point m > a that gets light (a *witness*: m is in
//!   K) make every t ≤ a dark: K's interval holds m and not a, so it lies beyond a; a dark `b`
//!   after a witness makes every t ≥ b dark;
//! - two points the screen calls lit make every point between them lit.
//!
//! A row that misses K by a half-space (behind the light, beyond the radius on one axis) or by
//! the plane through the apex is dark whole, with no look. Where K's angle reaches π/2 (a
//! cutOffAngle within the margin of π/2) K is not convex: no dark run is certified there, the
//! row's outer span is the whole row, and only the lit runs are settled. Elsewhere, where to
//! look is guessed per row ([`Guide::plan`]): the cone's edges are where a quadratic in t
//! changes sign, and its roots are taken in 32-bit products with the coefficients to 14 bits, a
//! table square root and a table reciprocal. The guess decides only which points are looked
//! at: a wrong one costs looks (the walk moves point by point until a look certifies), never a
//! value, so every point gets what its own look and the kernel give it, or, in the runs between
//! those the walk certifies from, its value alone (`fast` rows: from the row's stepped offsets,
//! within the contract, and non-zero only inside K, whose margin is far wider than that path's
//! errors).

use super::verdict::Verdict;
use crate::fixmath;

/// cos² of the screen's edges in Q16, to guess where a row crosses them, and K's bounds, to
/// certify the rows that miss it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Guide {
    /// cutOffAngle + margin: beyond it the screen calls a point dark. `None` where that
    /// reaches π/2: K is then not convex, so no dark run is certified by looks (a row's outer
    /// span is the whole row, and only its lit runs are settled).
    pub dark: Option<u32>,
    /// (beamWidth or the hard edge) − margin: within it (and the radius) the screen calls a
    /// point lit; `None` when it never does.
    pub lit: Option<u32>,
    /// sin² of K's angle, cutOffAngle + margin/2 + 2^-13 (covering the axis's rounding to
    /// Q14), in Q32 rounded up: for [`Guide::misses`].
    pub miss: u32,
    /// K's radius r·(1 + margin/2) in point units, rounded up, plus one (`None` for a light
    /// without a radius test, or one whose radius leaves an i32): for [`Guide::outside`].
    pub reach: Option<i32>,
}

/// The runs of a row a guess expects: `outer` the points not dark (first, last), `lit` those
/// fully lit, within `outer`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Spans {
    pub outer: (usize, usize),
    pub lit: Option<(usize, usize)>,
}

/// Rows shorter than this are looked at point by point: a guess costs more than their looks.
pub(crate) const MIN_POINTS: usize = 6;

/// What a row's walk starts from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Plan {
    /// Walk from these spans.
    Walk(Spans),
    /// The row's line misses the cone K: every point is dark.
    Dark,
    /// Look at every point.
    Each,
}

impl Guide {
    /// The plan for the row from `first` to `last` (offsets from the light's floor in point
    /// units, both ends, each component below 2^(15 + k) in magnitude) of `n` points, the
    /// light's axis being `u` (Q14, unit length).
    pub(crate) fn plan(
        &self,
        first: &[i32; 3],
        last: &[i32; 3],
        k: u32,
        u: &[i32; 3],
        n: usize,
    ) -> Plan {
        // The ends scaled below 2^14: the row is v(τ) = p + τ·q for τ in [0, 1].
        let p = first.map(|c| c >> (k + 1));
        let e = last.map(|c| c >> (k + 1));
        let q = [e[0] - p[0], e[1] - p[1], e[2] - p[2]];
        let line = Line {
            a: fixmath::dot32(&p, u),
            b: fixmath::dot32(&q, u),
            np: fixmath::norm2_32(&p),
            pq: fixmath::dot32(&p, &q),
            nq: fixmath::norm2_32(&q),
        };
        if self.outside(&line, first, last) {
            return Plan::Dark;
        }
        let last_t = n as i32 - 1;
        let outer = match self.dark {
            Some(cos2) => match line.inside(cos2).and_then(|t| clamp(t, last_t)) {
                Some(outer) => outer,
                None if self.misses(&p, &e, u) => return Plan::Dark,
                None => return Plan::Each,
            },
            None => (0, n - 1),
        };
        let lit = self
            .lit
            .and_then(|cos2| line.inside(cos2))
            .and_then(|t| clamp(t, last_t))
            .and_then(|(a, b)| {
                let (a, b) = (a.max(outer.0), b.min(outer.1));
                (a <= b).then_some((a, b))
            });
        Plan::Walk(Spans { outer, lit })
    }

    /// Whether the row, from `first` to `last` (offsets from the floor in point units, `line`
    /// its ends scaled by 2^-g), lies outside K by a half-space: behind the light (v·u < 0 at
    /// both ends, so along the row, and K is within π/2 − margin/2 of the axis, far more than
    /// `u`'s rounding), or beyond K's radius on one axis at both ends (|vᵢ| > r·(1 + margin/2)).
    ///
    /// The offset from the light is the offset from the floor less the location's fraction,
    /// below one unit per axis, so each scaled end p is within √3 of the exact offset scaled
    /// alike (each component of the difference is in (−1/2, 1)).
    fn outside(&self, line: &Line, first: &[i32; 3], last: &[i32; 3]) -> bool {
        // v·u / 2^g < p·u + √3·(2^14 + 1) < p·u + 2^15, and the far end's is a + b.
        let behind = |s: i32| s + (1 << 15) <= 0;
        if behind(line.a) && behind(line.a + line.b) {
            return true;
        }
        // vᵢ is in (dᵢ − 1, dᵢ].
        self.reach.is_some_and(|reach| {
            (0..3).any(|i| {
                (first[i] > reach && last[i] > reach) || (first[i] < -reach && last[i] < -reach)
            })
        })
    }

    /// Whether the plane through the apex and the row misses the cone K (so the row does): the
    /// axis is further than K's angle from the plane, |ν·û| > sin α·|ν| for its normal ν.
    ///
    /// `p` and `e` are the row's ends scaled by 2^-g, each within √3 of the exact offset from the
    /// light scaled alike (see [`outside`](Self::outside)): ν = p × e is within
    /// √3·(|p| + |e|) + 3 of the exact normal, and ν / 2^14, floored to ν', within that / 2^14
    /// plus √3 of the exact normal / 2^14. `u` is within 2^-14·√3/2 rad of the exact axis, which
    /// [`miss`](Guide::miss)'s angle covers. Every bound is taken on the safe side: a row that
    /// is not certain to miss is not called dark.
    fn misses(&self, p: &[i32; 3], e: &[i32; 3], u: &[i32; 3]) -> bool {
        // |p_i|, |e_i| ≤ 2^14: each component of ν is within 2^29, of ν' within 2^15.
        let nu = [
            (p[1] * e[2] - p[2] * e[1]) >> 14,
            (p[2] * e[0] - p[0] * e[2]) >> 14,
            (p[0] * e[1] - p[1] * e[0]) >> 14,
        ];
        let l1 = |v: &[i32; 3]| v.iter().map(|c| c.unsigned_abs()).sum::<u32>();
        // Δ' ≥ (2·(|p|₁ + |e|₁) + 3) / 2^14 + √3, below 2^5; |ν'| ≤ |ν'|₁.
        let delta = ((2 * (l1(p) + l1(e)) + 3) >> 14) + 3;
        // |ν'·u| / |u| ≥ |ν'·u|·2^-14·(1 − 2^-14), |u| ≤ 2^14 + 1; below 2^16.
        let dot = fixmath::dot32(&nu, u).unsigned_abs();
        let along = (dot >> 14).saturating_sub((dot >> 28) + 1);
        let Some(gap) = along.checked_sub(delta).filter(|&g| g > 0) else {
            return false;
        };
        // (|ν'| + Δ')² ≤ |ν'|² + 2Δ'·|ν'|₁ + Δ'², below 3·2^30 + 2^23.
        let reach = fixmath::norm2_32(&nu) + 2 * delta * l1(&nu) + delta * delta;
        // sin²α·reach, rounded up: sin²α is `miss` in Q32.
        let bound = (fixmath::mul_wide(reach, self.miss) >> 32) as u32 + 1;
        // gap ≤ |ν'|: gap² < 3·2^30.
        gap * gap > bound
    }
}

/// A row as p + τ·q, τ in [0, 1]: a = p·u, b = q·u (Q14 axis), and the squares and product of
/// p and q.
struct Line {
    a: i32,
    b: i32,
    np: u32,
    pq: i32,
    nq: u32,
}

/// τ = ±∞ for the half-lines of a forward cone, in Q16: beyond every τ a row's points take
/// ([−1, 1] decides the same points of [0, 1] as any wider interval).
const UNBOUNDED: i32 = 1 << 20;

impl Line {
    /// The interval of τ (Q16, each end clamped to ±2^20) where the row is inside the forward
    /// cone of cos²α = `cos2` (Q16): h(τ) = cos²α·|v|²·|u|² − (v·u)² < 0 with v·u > 0. `None`
    /// where the row misses it, crosses only the cone behind the light, or the guess cannot
    /// tell.
    ///
    /// A guess: 32-bit products, the quadratic's coefficients to 14 bits, a table square root
    /// and reciprocal.
    fn inside(&self, cos2: u32) -> Option<(i32, i32)> {
        // s/|u| for each end and the step: within 2^15.8.
        let (alpha, beta) = (self.a >> 14, self.b >> 14);
        // h / 2^30 = A·τ² + 2B·τ + C, each term within 3·2^28 after the shift by 2.
        let kappa = |x: u32| (fixmath::mul_hi16(x, cos2) >> 2) as i32;
        let a4 = kappa(self.nq) - ((beta.unsigned_abs() * beta.unsigned_abs()) >> 2) as i32;
        let pq = kappa(self.pq.unsigned_abs());
        let b4 = if self.pq < 0 { -pq } else { pq } - ((alpha * beta) >> 2);
        let c4 = kappa(self.np) - ((alpha * alpha) >> 2);
        // To 14 bits, so that B² − A·C fits an i32.
        let top = a4.unsigned_abs() | b4.unsigned_abs() | c4.unsigned_abs();
        let sh = fixmath::bit_length(top).saturating_sub(14);
        let (a, b, c) = (a4 >> sh, b4 >> sh, c4 >> sh);
        let disc = b * b - a * c;
        if disc < 0 || a == 0 {
            return None;
        }
        let r = if disc == 0 {
            0
        } else {
            let (y, k) = fixmath::sqrt32(disc as u32);
            (y >> k) as i32
        };
        let (low, high) = (-b - r, -b + r);
        // 1 / |a| ≈ rr·2^(16 − bl) / 2^31.
        let bl = fixmath::bit_length(a.unsigned_abs());
        let rr = fixmath::recip16(a.unsigned_abs() << (16 - bl)) as i32;
        let tau = |num: i32| {
            // num/2 · rr < 2^14.1 · 2^16; τ = num/a in Q16 = (num/2)·rr·2^(2 − bl), within
            // ±2^20 (2^(bl − 1) ≤ |a| and |num| ≤ 2^15.1 bound |τ| by 2^(17.1 − bl) in Q16 units
            // only for bl ≥ 2; a one-bit |a| is clamped).
            let m = (num >> 1) * rr;
            let m = if bl >= 2 {
                m >> (bl - 2)
            } else {
                m.clamp(-UNBOUNDED / 2, UNBOUNDED / 2) << 1
            };
            let m = m.clamp(-UNBOUNDED, UNBOUNDED);
            if a < 0 {
                -m
            } else {
                m
            }
        };
        if a > 0 {
            // Inside between the roots: in front of the light if the middle is (its sign
            // from 2^-13-truncated factors: a guess).
            let (t1, t2) = (tau(low), tau(high));
            let middle = ((t1 + t2) >> 1).clamp(-(2 << 16), 2 << 16);
            // b·middle / 2^16 (|b| < 2^29.8, |middle| ≤ 2^17), within 2^30.8.
            let s = self.a.saturating_add(2 * ((self.b >> 13) * (middle >> 4)));
            (s > 0).then_some((t1, t2))
        } else if self.b > 0 {
            // Inside beyond the larger root (A < 0 divides the order).
            Some((tau(low), UNBOUNDED))
        } else {
            Some((-UNBOUNDED, tau(high)))
        }
    }
}

/// The points t = τ·(n − 1) strictly inside (τ1, τ2) (Q16), within [0, `last`], as (first,
/// last); `None` for none.
fn clamp((t1, t2): (i32, i32), last: i32) -> Option<(usize, usize)> {
    // τ within [−1, 1] decides the same points of [0, 1], and τ·last fits an i32 (last < 2^15).
    let at = |tau: i32| (tau.clamp(-(1 << 16), 1 << 16) * last) >> 16;
    let first = (at(t1) + 1).max(0);
    let end = at(t2).min(last);
    (first <= end).then_some((first as usize, end as usize))
}

/// Where a row's light goes: each point once, by [`put`](Sink::put) or as part of a run by
/// [`fill`](Sink::fill).
pub(crate) trait Sink {
    /// Point `t` gets `x`.
    fn put(&mut self, t: usize, x: u64);
    /// Every point of `from..to` gets `x` (a run certified dark or lit): a sink that converts
    /// a value before storing it does so once here.
    #[inline(always)]
    fn fill(&mut self, from: usize, to: usize, x: u64) {
        (from..to).for_each(|t| self.put(t, x));
    }
}

impl<F: FnMut(usize, u64)> Sink for F {
    #[inline(always)]
    fn put(&mut self, t: usize, x: u64) {
        self(t, x)
    }
}

/// Lights the points 0..n of a row through `look(t)` (the screen's verdict on point t and the
/// light it gets) and `value(t)` (the light alone, non-zero only inside K), giving each to
/// `sink` once: from the guessed `spans`, the runs certified dark or lit (see the module) get 0
/// or `lit` without a look, as runs; the points of `spans.outer` get their value, and every
/// other point its look.
#[inline(always)]
pub(crate) fn walk(
    n: usize,
    spans: Spans,
    lit: u64,
    mut look: impl FnMut(usize) -> (Verdict, u64),
    mut value: impl FnMut(usize) -> u64,
    sink: &mut impl Sink,
) {
    // Whether some point looked at so far gets light (it is inside K).
    let mut witness = false;
    let mut see = |t: usize, witness: &mut bool| {
        let (verdict, x) = look(t);
        *witness |= x != 0;
        (verdict, x)
    };
    let (first, last) = spans.outer;
    let mut t = first;
    if let Some((_, l2)) = spans.lit {
        // Point by point up to the first lit look at or after l1, then down from l2 to the
        // last; every point between the two is lit.
        let mut low = None;
        while t <= l2 {
            let (verdict, x) = see(t, &mut witness);
            sink.put(t, x);
            t += 1;
            if verdict == Verdict::Lit {
                low = Some(t);
                break;
            }
        }
        if let Some(low) = low {
            let mut high = l2;
            while high >= low {
                let (verdict, x) = see(high, &mut witness);
                sink.put(high, x);
                if verdict == Verdict::Lit {
                    break;
                }
                high -= 1;
            }
            sink.fill(low, high, lit);
            t = l2 + 1;
        }
    }
    while t <= last {
        let x = value(t);
        witness |= x != 0;
        sink.put(t, x);
        t += 1;
    }
    // Before the middle: down to the first dark look that a witness after it certifies.
    let mut a = first;
    while a > 0 {
        a -= 1;
        let (verdict, x) = see(a, &mut witness);
        if verdict == Verdict::Dark && witness {
            sink.fill(0, a + 1, 0);
            break;
        }
        sink.put(a, x);
    }
    // After it: up to the first dark look after a witness.
    let mut b = last + 1;
    while b < n {
        let (verdict, x) = see(b, &mut witness);
        if verdict == Verdict::Dark && witness {
            sink.fill(b, n, 0);
            break;
        }
        sink.put(b, x);
        b += 1;
    }
}

#[cfg(test)]
mod tests {
    //! The walk against a model row, for any guess: a convex run K of points the screen does not
    //! call dark (those that get light inside it), a convex lit run L inside, and spans from
    //! anywhere.

    extern crate std;
    use super::*;
    use proptest::prelude::*;
    use std::vec::Vec;

    /// The model: K = [k0, k1] not dark, L = [l0, l1] lit (empty when l0 > l1), and inside K
    /// but outside L a point gets light unless `t % holes == 0`.
    #[derive(Clone, Copy, Debug)]
    struct Model {
        k: (usize, usize),
        l: (usize, usize),
        holes: usize,
    }

    const LIT: u64 = 1000;

    impl Model {
        fn look(&self, t: usize) -> (Verdict, u64) {
            if t < self.k.0 || t > self.k.1 {
                (Verdict::Dark, 0)
            } else if t >= self.l.0 && t <= self.l.1 {
                (Verdict::Lit, LIT)
            } else if t.is_multiple_of(self.holes) {
                (Verdict::Unknown, 0)
            } else {
                (Verdict::Unknown, 1 + t as u64)
            }
        }
    }

    fn case() -> impl Strategy<Value = (usize, Model, Spans)> {
        (2usize..60).prop_flat_map(|n| {
            let at = 0..n;
            (
                Just(n),
                (at.clone(), at.clone(), at.clone(), at.clone(), 1usize..5),
                (at.clone(), at.clone(), prop::option::of((at.clone(), at))),
            )
                .prop_map(|(n, (k0, k1, l0, l1, holes), (a, b, lit))| {
                    let k = (k0.min(k1), k0.max(k1));
                    let l = (l0.max(k.0), l1.min(k.1));
                    let outer = (a.min(b), a.max(b));
                    let lit = lit.and_then(|(c, d)| {
                        let (c, d) = (c.min(d).max(outer.0), c.max(d).min(outer.1));
                        (c <= d).then_some((c, d))
                    });
                    (n, Model { k, l, holes }, Spans { outer, lit })
                })
        })
    }

    proptest! {
        #![proptest_config(testkit::strategies::config())]

        /// Every point once, with the value its own look gives, whatever the guess.
        #[test]
        fn walk_gives_every_point_its_look((n, model, spans) in case()) {
            let mut got: Vec<Option<u64>> = std::vec![None; n];
            walk(n, spans, LIT, |t| model.look(t), |t| model.look(t).1, &mut |t: usize, x: u64| {
                assert!(got[t].is_none(), "point {t} twice");
                got[t] = Some(x);
            });
            for (t, x) in got.iter().enumerate() {
                prop_assert_eq!(*x, Some(model.look(t).1), "t = {}", t);
            }
        }
    }
}
