//! A row of points as the screen looks at it: scaled once by its ends, each point's offset
//! stepped from the first, and the plan its spans start from.

use super::super::span::{self, Plan};
use super::super::verdict::Verdict;
use super::{scale, Screen};
use crate::format::{Point, I16F16};

/// A line of points as the screen looks at it: its first offset from the floor, its step (both
/// in point units), the scale 2^-k of every look and the radius's squares at that scale.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Row {
    start: Point,
    first: [i32; 3],
    step: [i32; 3],
    k: u32,
    limits: (u32, u32),
}

impl Screen {
    /// A line of points `start + t·step`, t < `n`, for [`look`](Self::look): `None` for one
    /// of more than 2^15 points, one with a step of a world unit or more, or one whose points or
    /// offsets leave an i32 (look at those point by point).
    ///
    /// The line is scaled once, by its ends (where each |dᵢ| is largest), so its looks are those
    /// of [`classify`](Self::classify) at one scale for all its points.
    #[inline(always)]
    pub(crate) fn row(&self, start: Point, step: Point, n: usize) -> Option<Row> {
        let (first, m) = line_offsets(&self.floor, start, step, n)?;
        let k = scale(m);
        Some(Row {
            start,
            first,
            step: step.map(|c| c.to_bits()),
            k,
            limits: self.limits(k),
        })
    }

    /// The verdict on point `t` of `row` and the point itself: for a light whose edges are both
    /// in the cosine form, [`classify`](Self::classify)'s own (lean) look at the point's
    /// offset; for others, the look at the row's scale.
    #[inline(always)]
    pub(crate) fn look(&self, row: &Row, t: usize) -> (Verdict, Point) {
        // t·|step_i| < 2^31 and the point and its offset are inside an i32 (`row`).
        let mut d = row.first;
        let mut p = row.start;
        for i in 0..3 {
            let run = t as i32 * row.step[i];
            d[i] += run;
            p[i] = I16F16::from_bits(p[i].to_bits() + run);
        }
        if self.cosines.dark != 0 {
            return (self.lean(d[0], d[1], d[2]), p);
        }
        (self.decide(&d.map(|x| x >> row.k), row.limits), p)
    }

    /// What [`span::walk`] starts from on `row` of `n` points.
    pub(crate) fn plan(&self, row: &Row, n: usize) -> Plan {
        let Some(guide) = self.guide.filter(|_| n >= span::MIN_POINTS) else {
            return Plan::Each;
        };
        // The last point's offset is inside an i32 (`row`).
        let last = (n - 1) as i32;
        let (d, s) = (row.first, row.step);
        let end = [d[0] + last * s[0], d[1] + last * s[1], d[2] + last * s[2]];
        guide.plan(&row.first, &end, row.k, &self.direction, n)
    }
}

/// For a line the look can step: its first offset from `floor` and the OR of the magnitudes of
/// the offsets at both ends. `None` for an empty line, one of more than 2^15 points, one with a
/// step of a world unit or more, or one whose points or offsets leave an i32.
#[inline(always)]
fn line_offsets(floor: &[i32; 3], start: Point, step: Point, n: usize) -> Option<([i32; 3], u32)> {
    if n == 0 || n > 1 << 15 {
        return None;
    }
    // (n − 1)·|step_i| < 2^15·2^16: no overflow.
    let last = n as i32 - 1;
    let mut d = [0i32; 3];
    let mut m = 0;
    for i in 0..3 {
        let (p, delta) = (start[i].to_bits(), step[i].to_bits());
        if delta.unsigned_abs() >= 1 << 16 {
            return None;
        }
        let run = last * delta;
        p.checked_add(run)?;
        d[i] = p.checked_sub(floor[i])?;
        m |= d[i].unsigned_abs() | d[i].checked_add(run)?.unsigned_abs();
    }
    Some((d, m))
}
