//! A rig's colours along runs of points, lit by rows in chunks of [`ROW_CHUNK`] points.

use crate::format::point_on_line;
use crate::rig::Rig;
use crate::tier::{Level, Tier};
use crate::{Point, Run};
use core::borrow::Borrow;
use core::iter::FusedIterator;

/// The most points [`Rows`] lights at once: a run longer than this is lit as consecutive rows
/// of `ROW_CHUNK` points (the last one shorter), each by one
/// [`Rig::render_line`] call. The buffer holds `ROW_CHUNK` colours: 192 bytes in `fast`, 384
/// in `precise`.
pub const ROW_CHUNK: usize = 32;

/// A rig's colour at each point of a sequence of [`Run`]s, lit by rows ([`Rig::rows`]).
///
/// Each run is cut into rows of at most [`ROW_CHUNK`] points: row `k` starts at
/// `start + k·ROW_CHUNK·step` ([`point_on_line`]) and is lit by one
/// [`render_line`](Rig::render_line) into a buffer of `ROW_CHUNK` colours when the first of
/// its pixels is pulled. The item is [`render_line`](Rig::render_line)'s colour for that point:
/// within the contract of [`color`](Rig::color), as rows are. A run of length 0 gives nothing.
#[derive(Clone, Debug)]
pub struct Rows<'r, T: Tier, const N: usize, R> {
    rig: &'r Rig<T, N>,
    runs: R,
    /// The current run's points not yet lit: the first, the step and how many.
    next: Point,
    step: Point,
    left: usize,
    /// The lit row: `buffer[at..lit]` not yet pulled.
    buffer: [[Level<T>; 3]; ROW_CHUNK],
    at: usize,
    lit: usize,
}

impl<T: Tier, const N: usize> Rig<T, N> {
    /// The rig's colours along `runs` (a slice of [`Run`]s, such as a baked map's `RUNS`, or any
    /// iterator of them), in order, lit by rows in chunks of [`ROW_CHUNK`] points ([`Rows`]):
    /// what [`render_line`](Self::render_line) gives each chunk, computed a chunk at a time as
    /// the colours are pulled. Nothing the size of the strip is stored.
    ///
    /// With the `smart-leds` feature, `pixels_runs` gives them as pixels.
    ///
    /// ```
    /// use spotlight::{fast, point, Rig, Run, SpotLight};
    ///
    /// let mut rig = Rig::<fast::Fast, 1>::new();
    /// rig.push(fast::Light::compile(&SpotLight::VRML97)?).ok();
    /// let map = [point(0, 0, -1), point(1, 0, -1), point(2, 0, -1), point(9, 9, 9)];
    /// let runs: Vec<Run> = Run::split(&map).collect();
    /// assert_eq!(runs.len(), 2);
    /// let mut row = [[fast::Level::ZERO; 3]; 3];
    /// rig.render_line(map[0], point(1, 0, 0), &mut row);
    /// let lit: Vec<_> = rig.rows(&runs).collect();
    /// assert_eq!(lit[..3], row);
    /// assert_eq!(lit.len(), 4);
    /// # Ok::<(), spotlight::CompileError>(())
    /// ```
    pub fn rows<R>(&self, runs: R) -> Rows<'_, T, N, R::IntoIter>
    where
        R: IntoIterator,
        R::Item: Borrow<Run>,
    {
        Rows {
            rig: self,
            runs: runs.into_iter(),
            next: [crate::I16F16::ZERO; 3],
            step: [crate::I16F16::ZERO; 3],
            left: 0,
            buffer: [[Level::ZERO; 3]; ROW_CHUNK],
            at: 0,
            lit: 0,
        }
    }
}

impl<T: Tier, const N: usize, R> Iterator for Rows<'_, T, N, R>
where
    R: Iterator,
    R::Item: Borrow<Run>,
{
    type Item = [Level<T>; 3];

    #[inline]
    fn next(&mut self) -> Option<[Level<T>; 3]> {
        loop {
            if let Some(&color) = self.buffer.get(self.at..self.lit).and_then(<[_]>::first) {
                self.at += 1;
                return Some(color);
            }
            if self.left == 0 {
                let run = *self.runs.next()?.borrow();
                (self.next, self.step, self.left) = (run.start, run.step, run.len);
                continue;
            }
            let n = self.left.min(ROW_CHUNK);
            let row = self.buffer.get_mut(..n)?;
            self.rig.render_line(self.next, self.step, row);
            self.next = point_on_line(self.next, self.step, n);
            self.left -= n;
            (self.at, self.lit) = (0, n);
        }
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let lower = self.lit.saturating_sub(self.at).saturating_add(self.left);
        (lower, None)
    }
}

impl<T: Tier, const N: usize, R> FusedIterator for Rows<'_, T, N, R>
where
    R: FusedIterator,
    R::Item: Borrow<Run>,
{
}
