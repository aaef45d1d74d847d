//! A row of equally spaced points: runs settled by the screen, the rest lit from offsets
//! stepped along the row (`row.rs`) or looked at as `at` does.

use super::arith::{level_bits, Tier};
use super::offset::Normalised;
use super::span::Sink;
use super::verdict::Verdict;
use super::{row, span, Level, Light};
use crate::format::{point_on_line, Point};

impl<T: Tier> Light<T> {
    /// The light arriving along a line, at `start + t·step` for every `t < out.len()`, each
    /// coordinate saturating at the point format's limits (as
    /// [`point_from_f64`](crate::point_from_f64) does). `step` is a displacement in the point
    /// format.
    ///
    /// `Light::along` and `Rig::render_line` give every point of a row a value within the
    /// tier's contract (`Contract::bracket`), as `at` does at each point, but not necessarily
    /// bit for bit `at`'s value. On a line of at most 2^15 points with steps below one world
    /// unit (an LED strip, a row of a pixel map) that stays inside the format, the runs
    /// certainly outside the cone or certainly fully lit get their value without a look at
    /// each point (exactly `at`'s); in `fast`, for a world-frame light within 2^15 world units
    /// and a row whose ends lie within 2^14 world units of it on each axis, the other points
    /// are lit from their offsets stepped along the row (the kernel's cone, radius and
    /// attenuation at one scale for the whole row, without locating each point; a ramp's edges
    /// left to its clamp, within the angle contract), except those
    /// nearer the apex than 2^13 units of that scale, which, with every point of every other
    /// row, are looked at as `at` does.
    pub fn along(&self, start: Point, step: Point, out: &mut [Level<T>]) {
        self.line_frac(start, step, out.len(), &mut Levels(out));
    }

    /// [`light_frac`](Self::light_frac) at `start + t·step` for each t < `n`, into `sink`.
    #[inline(always)]
    pub(crate) fn line_frac(&self, start: Point, step: Point, n: usize, sink: &mut impl Sink) {
        if self.intensity == 0 {
            sink.fill(0, n, 0);
            return;
        }
        let (Some(screen), true) = (&self.screen, self.near.usable) else {
            (0..n).for_each(|t| sink.put(t, self.kernel_light_frac(point_on_line(start, step, t))));
            return;
        };
        let Some(row) = screen.row(start, step, n) else {
            (0..n).for_each(|t| sink.put(t, self.light_frac(point_on_line(start, step, t))));
            return;
        };
        // The narrow width's rows step their offsets (`row.rs`); the wide width's points take
        // the kernel.
        let steps = if T::OPERAND_BITS <= row::OPERAND_BITS {
            self.near
                .rounded()
                .and_then(|apex| row::Steps::new(&apex, start, step, n))
        } else {
            None
        };
        let evaluate = |t: usize, p: Point| match &steps {
            Some(steps) => self.row_light_frac(steps, t, start, step),
            None => self.kernel_light_frac(p),
        };
        let look = |t| {
            let (verdict, p) = screen.look(&row, t);
            let x = match verdict {
                Verdict::Dark => 0,
                Verdict::Lit => self.full(),
                Verdict::Unknown => evaluate(t, p),
            };
            (verdict, x)
        };
        // A point that certifies nothing: by its row offset where there is one.
        let value = |t| match &steps {
            Some(steps) => self.row_light_frac(steps, t, start, step),
            None => look(t).1,
        };
        match screen.plan(&row, n) {
            span::Plan::Walk(spans) => span::walk(n, spans, self.full(), &look, &value, sink),
            span::Plan::Dark => sink.fill(0, n, 0),
            span::Plan::Each => (0..n).for_each(|t| sink.put(t, look(t).1)),
        }
    }

    /// The light arriving at point `t` of the row `start + t·step`, from its offset in `steps`: the
    /// kernel's cone, radius and attenuation at that offset, or the kernel at `p` for a point
    /// nearer the apex than the row's scale resolves (`row.rs`).
    #[inline(never)]
    pub(super) fn row_light_frac(
        &self,
        steps: &row::Steps,
        t: usize,
        start: Point,
        step: Point,
    ) -> u64 {
        let c = steps.at(t);
        let n2 = crate::fixmath::norm2_32(&c);
        if n2 < row::NEAR {
            return self.kernel_light_frac(point_on_line(start, step, t));
        }
        match self.ramp_frac(&c, n2, steps.exp()) {
            Some(x) => x,
            None => self.normalised_light_frac(&Normalised::new(c, steps.exp())),
        }
    }
}

/// A row's levels: each run converted once and stored by a slice fill.
struct Levels<'a, T: Tier>(&'a mut [Level<T>]);

impl<T: Tier> Sink for Levels<'_, T> {
    #[inline(always)]
    fn put(&mut self, t: usize, x: u64) {
        if let Some(o) = self.0.get_mut(t) {
            *o = Level::new(level_bits::<T>(x));
        }
    }

    #[inline(always)]
    fn fill(&mut self, from: usize, to: usize, x: u64) {
        if let Some(run) = self.0.get_mut(from..to) {
            run.fill(Level::new(level_bits::<T>(x)));
        }
    }
}
