//! Runs: an LED map's stretches of equally spaced points (a strip, a matrix row, either way of a
//! serpentine), found in the map's order, for lighting a map by rows.

use crate::format::{point_on_line, Point};
use crate::I16F16;
use core::iter::FusedIterator;

/// `len` equally spaced points `start + t·step` for `t < len` (each coordinate saturating at
/// the point format's limits, as [`point_on_line`] computes it): a strip, a row of a matrix,
/// one way of a serpentine, or one point (`len` 1, `step` zero).
///
/// [`Run::split`] finds a map's runs (`spotlight-bake` bakes them as `RUNS`), and
/// [`Rig::rows`](crate::Rig::rows) lights them by rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Run {
    /// The first point.
    pub start: Point,
    /// The displacement from each point to the next (any value of the point format).
    pub step: Point,
    /// How many points (0 is an empty run).
    pub len: usize,
}

impl Run {
    /// The runs of `points`, in their order: each as long as the points stay exactly equally
    /// spaced (the step between neighbours is the same, and it and each point's offset from the
    /// run's start are representable in [`I16F16`]), the next starting at the point after it.
    /// A point whose neighbours are not so spaced is a run of one. Expanding the runs in order
    /// gives back `points` exactly.
    ///
    /// The fewest runs that cover `points` in order, in one pass (linear in `points`, no
    /// allocation).
    ///
    /// ```
    /// use spotlight::{point, Run};
    ///
    /// // A 3 × 2 serpentine, then a stray LED.
    /// let map = [
    ///     point(0, 0, 0), point(1, 0, 0), point(2, 0, 0),
    ///     point(2, 1, 0), point(1, 1, 0), point(0, 1, 0),
    ///     point(7, 7, 7),
    /// ];
    /// let runs: Vec<Run> = Run::split(&map).collect();
    /// assert_eq!(runs.len(), 3);
    /// assert_eq!(runs[1], Run { start: point(2, 1, 0), step: point(-1, 0, 0), len: 3 });
    /// assert_eq!(runs[2], Run { start: point(7, 7, 7), step: point(0, 0, 0), len: 1 });
    /// assert!(runs.iter().flat_map(Run::points).eq(map));
    /// ```
    pub fn split(points: &[Point]) -> Runs<'_> {
        Runs { points }
    }

    /// The run's points, in order: `start + t·step` for `t < len` ([`point_on_line`]).
    pub fn points(&self) -> impl ExactSizeIterator<Item = Point> + Clone {
        let (start, step) = (self.start, self.step);
        (0..self.len).map(move |t| point_on_line(start, step, t))
    }
}

/// The runs of a slice of points ([`Run::split`]).
#[derive(Clone, Debug)]
pub struct Runs<'p> {
    points: &'p [Point],
}

/// `b − a`, exactly, or `None` when a coordinate's difference leaves [`I16F16`].
fn difference(a: &Point, b: &Point) -> Option<Point> {
    let mut d = *b;
    for (d, a) in d.iter_mut().zip(a) {
        *d = d.checked_sub(*a)?;
    }
    Some(d)
}

impl Iterator for Runs<'_> {
    type Item = Run;

    fn next(&mut self) -> Option<Run> {
        let start = *self.points.first()?;
        let step = match self.points.get(..2) {
            Some([a, b]) => difference(a, b),
            _ => None,
        };
        let len = match step {
            Some(step) => {
                // Point t is start + t·step as `point_on_line` computes it only while t·step,
                // which is the point's offset from `start`, is in the format too.
                let more = self
                    .points
                    .windows(2)
                    .skip(1)
                    .take_while(|w| {
                        difference(&w[0], &w[1]) == Some(step)
                            && difference(&start, &w[1]).is_some()
                    })
                    .count();
                2 + more
            }
            None => 1,
        };
        // `len ≤ points.len()`: the rest is what follows the run.
        self.points = self.points.get(len..).unwrap_or_default();
        Some(Run {
            start,
            step: step.unwrap_or([I16F16::ZERO; 3]),
            len,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.points.len();
        (n.min(1), Some(n))
    }
}

impl FusedIterator for Runs<'_> {}

/// The start, the step (as I16F16 bits) and the length.
#[cfg(feature = "defmt")]
impl defmt::Format for Run {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "Run {{ start: {}, step: {}, len: {=usize} }} (I16F16 bits)",
            self.start.map(I16F16::to_bits),
            self.step.map(I16F16::to_bits),
            self.len
        )
    }
}
