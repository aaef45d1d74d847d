//! The number formats of the fixed-point tiers.
//!
//! **Points** are world coordinates in [`I16F16`]: range [−32768, 32768), resolution 2⁻¹⁶ in every
//! tier. A tier's per-point path is exact for every value the format holds; coordinates beyond it
//! cannot be expressed, and [`point_from_f64`] saturates them to the nearest limit.
//!
//! **Levels** are outputs in [0, 1] with 0 and 1 exactly representable:
//! [`Level`](crate::Level) in steps of 2⁻⁸ for `fast` and of 2⁻¹⁶ for `precise`.

use fixed::traits::ToFixed;
pub use fixed::types::I16F16;

/// A world point: x, y, z in [`I16F16`].
pub type Point = [I16F16; 3];

/// The resolution of a point coordinate, 2⁻¹⁶.
pub const POINT_RESOLUTION: f64 = 1.0 / 65536.0;

/// The smallest point coordinate, −32768.
pub const POINT_MIN: f64 = -32768.0;

/// The largest point coordinate, 32768 − 2⁻¹⁶.
pub const POINT_MAX: f64 = 32768.0 - POINT_RESOLUTION;

/// Rounds an f64 point to the point format, or `None` when a coordinate is NaN or outside
/// [[`POINT_MIN`], [`POINT_MAX`]] after rounding.
pub fn try_point_from_f64(p: [f64; 3]) -> Option<Point> {
    let mut out = [I16F16::ZERO; 3];
    for (o, &c) in out.iter_mut().zip(&p) {
        *o = I16F16::checked_from_num(c)?;
    }
    Some(out)
}

/// A point from three numbers of any type `fixed` converts (integers, floats, fixed-point
/// numbers), each rounded to nearest and saturating at the format's limits; NaN gives 0.
///
/// ```
/// use spotlight::{point, point_from_f64};
/// assert_eq!(point(1, 0.5, -2.25f32), point_from_f64([1.0, 0.5, -2.25]));
/// assert_eq!(point(0, 1e9, f64::NAN), point_from_f64([0.0, 32768.0, 0.0]));
/// ```
pub fn point(
    x: impl ToFixed + PartialOrd + Copy,
    y: impl ToFixed + PartialOrd + Copy,
    z: impl ToFixed + PartialOrd + Copy,
) -> Point {
    [coordinate(x), coordinate(y), coordinate(z)]
}

/// One coordinate, as [`point`] takes it.
fn coordinate(c: impl ToFixed + PartialOrd + Copy) -> I16F16 {
    // Only NaN is unordered with itself.
    if c.partial_cmp(&c).is_none() {
        I16F16::ZERO
    } else {
        c.saturating_to_fixed()
    }
}

/// Rounds an f64 point to the point format, as [`point`] does.
pub fn point_from_f64(p: [f64; 3]) -> Point {
    p.map(coordinate)
}

/// A point in the format, widened back to f64 (exact).
pub fn point_to_f64(p: Point) -> [f64; 3] {
    p.map(|c| c.to_num::<f64>())
}

/// Point `t` of the line from `start` in steps of `step` (a displacement in the format), as
/// [`Light::along`](crate::Light::along) and
/// [`Rig::render_line`](crate::Rig::render_line) light it: `start + t·step`, each coordinate
/// saturating at the format's limits.
pub fn point_on_line(start: Point, step: Point, t: usize) -> Point {
    let mut p = start;
    let reach = step.iter().fold(0, |m, s| m | s.to_bits().unsigned_abs());
    if t < 1 << 15 && reach < 1 << 16 {
        // t·step in 32 bits: below 2^15 · 2^16 (a row the kernels step; no 64-bit product).
        let t = t as i32;
        for (c, s) in p.iter_mut().zip(step) {
            *c = c.saturating_add(I16F16::from_bits(s.to_bits() * t));
        }
        return p;
    }
    let t = i32::try_from(t).unwrap_or(i32::MAX);
    for (c, s) in p.iter_mut().zip(step) {
        *c = c.saturating_add(s.saturating_mul_int(t));
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    /// start + t·step per coordinate, the product and the sum each saturating (t beyond an i32
    /// as i32::MAX), in 64 bits, on both sides of the 32-bit path's limits (t = 2^15,
    /// |step| = 2^16) and at the format's ends.
    #[test]
    fn point_on_line_is_the_saturating_sum() {
        let bits = [
            0,
            1,
            -1,
            (1 << 16) - 1,
            1 << 16,
            -(1 << 16) + 1,
            -(1 << 16),
            1 << 20,
            i32::MAX,
            i32::MIN,
        ];
        let ts = [0, 1, 7, (1 << 15) - 1, 1 << 15, 1 << 20, usize::MAX];
        for &a in &bits {
            for &b in &bits {
                for &t in &ts {
                    let start = [a, b, a.wrapping_neg()].map(I16F16::from_bits);
                    let step = [b, a, 3].map(I16F16::from_bits);
                    let expected = [0, 1, 2].map(|i| {
                        let clamp = |x: i64| x.clamp(i32::MIN as i64, i32::MAX as i64);
                        let t = t.min(i32::MAX as usize) as i64;
                        let run = clamp(t * step[i].to_bits() as i64);
                        I16F16::from_bits(clamp(start[i].to_bits() as i64 + run) as i32)
                    });
                    assert_eq!(point_on_line(start, step, t), expected, "{a} {b} {t}");
                }
            }
        }
    }

    /// `point` takes integers, floats and fixed-point numbers alike, rounds to nearest,
    /// saturates at the format's limits and reads NaN as 0, as `point_from_f64` does.
    #[test]
    fn point_takes_any_numbers() {
        let half = I16F16::from_bits(1 << 15);
        assert_eq!(
            point(1, 0.5f32, -2.25),
            [I16F16::ONE, half, I16F16::from_num(-2.25)]
        );
        assert_eq!(point(3u8, -7i64, half), point_from_f64([3.0, -7.0, 0.5]));
        assert_eq!(
            point(f64::NAN, 1e9, -1e9f32),
            [I16F16::ZERO, I16F16::MAX, I16F16::MIN]
        );
        // Nearest: a quarter of a step rounds down, three quarters up.
        let step = POINT_RESOLUTION;
        assert_eq!(
            point(step * 0.25, step * 0.75, 0)[..2],
            [I16F16::ZERO, I16F16::DELTA]
        );
    }
}
