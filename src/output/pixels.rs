//! The smart-leds glue: a rig's LEDs as an iterator of `RGB8` or `RGB16`, each pixel lit,
//! corrected and quantized as the driver pulls it.

use super::curve::{Curve, Linear};
use super::dither::Carry;
use super::gamma::Gamma;
use super::rows::Rows;
use crate::rig::Rig;
use crate::tier::{Level, Tier};
use crate::{Point, Run};
use core::borrow::Borrow;
use core::iter::FusedIterator;
use core::slice;
use rgb::{RGB16, RGB8};

/// A rig's colour at each point of an iterator ([`Rig::pixels`]).
#[derive(Clone, Debug)]
pub struct Points<'r, T: Tier, const N: usize, I> {
    rig: &'r Rig<T, N>,
    points: I,
}

/// A rig's colour along a line of points ([`Rig::pixels_line`]).
#[derive(Clone, Debug)]
pub struct Line<'r, T: Tier, const N: usize> {
    rig: &'r Rig<T, N>,
    next: Point,
    step: Point,
    left: usize,
}

/// An LED strip's pixels through the output stage: each item is one pixel's colour as 8-bit
/// duties (`RGB8`, 1.0 → 255), the curve `C` ([`Linear`] or `&`[`Gamma`]) rounded to nearest.
/// [`dither`](Self::dither) and [`rgb16`](Self::rgb16) change the quantizer.
///
/// Made by [`Rig::pixels`], [`Rig::pixels_line`], [`Rig::pixels_runs`] or [`Pixels::new`];
/// nothing is computed until the driver pulls a pixel, and nothing the size of the strip is
/// stored.
#[derive(Clone, Debug)]
pub struct Pixels<S, C = Linear> {
    levels: S,
    curve: C,
}

/// [`Pixels`] as 16-bit duties (`RGB16`, 1.0 → 65 535): for DMX (coarse = duty >> 8, fine =
/// duty & 255) and 16-bit drivers.
#[derive(Clone, Debug)]
pub struct Pixels16<S, C = Linear> {
    levels: S,
    curve: C,
}

/// [`Pixels`] dithered to 8 bits: pixel `i` by `carry[i]` ([`Carry::dither`]); pixels past
/// the end of `carry` are rounded to nearest, as [`Pixels`] does.
#[derive(Debug)]
pub struct Dithered<'c, S, C = Linear> {
    levels: S,
    curve: C,
    carry: slice::IterMut<'c, Carry>,
}

impl<T: Tier, const N: usize> Rig<T, N> {
    /// The rig's colour at each of `points` (a slice, an array, any iterator of points), as
    /// 8-bit `RGB8` pixels for `SmartLedsWrite::write`: pixel `i` is
    /// [`color`](Self::color)`(points[i])` mapped by [`Level::to_u8`], computed when pulled.
    /// Add the output stage with [`gamma`](Pixels::gamma), [`dither`](Pixels::dither) or
    /// [`rgb16`](Pixels::rgb16).
    ///
    /// ```
    /// use spotlight::output::{Carry, SRGB, RGB8};
    /// use spotlight::{point, precise, Rig, SpotLight};
    ///
    /// let mut rig = Rig::<precise::Precise, 1>::new();
    /// rig.push(precise::Light::compile(&SpotLight::VRML97)?).ok();
    /// let map = [point(0, 0, -1), point(5, 0, -1)];
    /// let mut carry = [Carry::START; 2];
    /// // What a firmware passes to `ws2812.write(..)`, once per frame.
    /// let frame: Vec<RGB8> = rig.pixels(&map).gamma(&SRGB).dither(&mut carry).collect();
    /// assert_eq!(frame, [RGB8::new(255, 255, 255), RGB8::new(0, 0, 0)]);
    /// # Ok::<(), spotlight::CompileError>(())
    /// ```
    pub fn pixels<P>(&self, points: P) -> Pixels<Points<'_, T, N, P::IntoIter>>
    where
        P: IntoIterator,
        P::Item: Borrow<Point>,
    {
        Pixels::new(Points {
            rig: self,
            points: points.into_iter(),
        })
    }

    /// [`pixels`](Self::pixels) of the line of `count` points `start + t·step`, each
    /// coordinate saturating at the point format's limits: each pixel by
    /// [`color`](Self::color), one at a time, without [`render_line`](Self::render_line)'s
    /// stepping (whose colours are within the contract of these, not bit for bit them).
    pub fn pixels_line(&self, start: Point, step: Point, count: usize) -> Pixels<Line<'_, T, N>> {
        Pixels::new(Line {
            rig: self,
            next: start,
            step,
            left: count,
        })
    }
    /// [`pixels`](Self::pixels) of a map given as its runs of equally spaced points (a baked
    /// map's `RUNS`, or [`Run::split`]'s), lit by rows: the colours [`rows`](Self::rows) gives
    /// (one [`render_line`](Self::render_line) per [`ROW_CHUNK`](super::ROW_CHUNK) points of a
    /// run, into a buffer of that many colours on the stack), as `RGB8` pixels. Nothing the
    /// size of the strip is stored.
    ///
    /// ```
    /// use spotlight::output::{Carry, SRGB, RGB8};
    /// use spotlight::{point, precise, Rig, Run, SpotLight};
    ///
    /// let mut rig = Rig::<precise::Precise, 1>::new();
    /// rig.push(precise::Light::compile(&SpotLight::VRML97)?).ok();
    /// // A strip of 40 LEDs 0.25 apart, and one more elsewhere.
    /// let runs = [
    ///     Run { start: point(-5, 0, -1), step: point(0.25, 0, 0), len: 40 },
    ///     Run { start: point(9, 9, 9), step: point(0, 0, 0), len: 1 },
    /// ];
    /// let mut carry = [Carry::START; 41];
    /// // What a firmware passes to `ws2812.write(..)`, once per frame.
    /// let frame: Vec<RGB8> = rig.pixels_runs(&runs).gamma(&SRGB).dither(&mut carry).collect();
    /// assert_eq!(frame.len(), 41);
    /// assert_eq!(frame[20], RGB8::new(255, 255, 255)); // (0, 0, -1), under the light
    /// # Ok::<(), spotlight::CompileError>(())
    /// ```
    pub fn pixels_runs<R>(&self, runs: R) -> Pixels<Rows<'_, T, N, R::IntoIter>>
    where
        R: IntoIterator,
        R::Item: Borrow<Run>,
    {
        Pixels::new(self.rows(runs))
    }
}

impl<'r, T: Tier, const N: usize, I> Iterator for Points<'r, T, N, I>
where
    I: Iterator,
    I::Item: Borrow<Point>,
{
    type Item = [Level<T>; 3];

    #[inline]
    fn next(&mut self) -> Option<[Level<T>; 3]> {
        let point = self.points.next()?;
        Some(self.rig.color(*point.borrow()))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.points.size_hint()
    }
}

impl<T: Tier, const N: usize, I> ExactSizeIterator for Points<'_, T, N, I>
where
    I: ExactSizeIterator,
    I::Item: Borrow<Point>,
{
}

impl<T: Tier, const N: usize> Iterator for Line<'_, T, N> {
    type Item = [Level<T>; 3];

    #[inline]
    fn next(&mut self) -> Option<[Level<T>; 3]> {
        self.left = self.left.checked_sub(1)?;
        let color = self.rig.color(self.next);
        // Saturating steps reach start + t·step saturated: each coordinate moves one way.
        for (c, s) in self.next.iter_mut().zip(self.step) {
            *c = c.saturating_add(s);
        }
        Some(color)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

impl<T: Tier, const N: usize> ExactSizeIterator for Line<'_, T, N> {}
impl<T: Tier, const N: usize> FusedIterator for Line<'_, T, N> {}

impl<S: Iterator> Pixels<S> {
    /// Any colours as pixels, linearly: a single light's
    /// ([`Light::color`](crate::Light::color) per point), or levels computed elsewhere.
    pub fn new<T: Tier>(levels: impl IntoIterator<IntoIter = S>) -> Self
    where
        S: Iterator<Item = [Level<T>; 3]>,
    {
        Pixels {
            levels: levels.into_iter(),
            curve: Linear,
        }
    }

    /// Gamma-corrects each channel by `gamma` ([`Gamma::apply`]) before quantizing.
    pub fn gamma(self, gamma: &Gamma) -> Pixels<S, &Gamma> {
        Pixels {
            levels: self.levels,
            curve: gamma,
        }
    }
}

impl<S, C> Pixels<S, C> {
    /// Dithers to 8 bits instead of rounding: pixel `i` carries its error in `carry[i]` from
    /// this frame to the next ([`Carry`]; keep the array across frames, one per LED, started
    /// at [`Carry::START`]). Pixels past the end of `carry` are rounded to nearest.
    pub fn dither(self, carry: &mut [Carry]) -> Dithered<'_, S, C> {
        Dithered {
            levels: self.levels,
            curve: self.curve,
            carry: carry.iter_mut(),
        }
    }

    /// 16-bit duties (`RGB16`) instead of 8-bit ones.
    pub fn rgb16(self) -> Pixels16<S, C> {
        Pixels16 {
            levels: self.levels,
            curve: self.curve,
        }
    }
}

/// The three channels of a colour, mapped, as an `RGB` pixel.
#[inline(always)]
fn rgb<T: Tier, U>(color: [Level<T>; 3], f: impl FnMut(Level<T>) -> U) -> rgb::RGB<U> {
    let [r, g, b] = color.map(f);
    rgb::RGB { r, g, b }
}

impl<T: Tier, S: Iterator<Item = [Level<T>; 3]>, C: Curve> Iterator for Pixels<S, C> {
    type Item = RGB8;

    #[inline]
    fn next(&mut self) -> Option<RGB8> {
        let curve = self.curve;
        Some(rgb(self.levels.next()?, |l| curve.nearest(l)))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.levels.size_hint()
    }
}

impl<T: Tier, S: Iterator<Item = [Level<T>; 3]>, C: Curve> Iterator for Pixels16<S, C> {
    type Item = RGB16;

    #[inline]
    fn next(&mut self) -> Option<RGB16> {
        let curve = self.curve;
        Some(rgb(self.levels.next()?, |l| curve.duty(l)))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.levels.size_hint()
    }
}

impl<T: Tier, S: Iterator<Item = [Level<T>; 3]>, C: Curve> Iterator for Dithered<'_, S, C> {
    type Item = RGB8;

    #[inline]
    fn next(&mut self) -> Option<RGB8> {
        let color = self.levels.next()?;
        let curve = self.curve;
        let [r, g, b] = match self.carry.next() {
            Some(carry) => carry.dither(color.map(|l| curve.duty(l))),
            None => color.map(|l| curve.nearest(l)),
        };
        Some(RGB8 { r, g, b })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.levels.size_hint()
    }
}

impl<T: Tier, S: ExactSizeIterator<Item = [Level<T>; 3]>, C: Curve> ExactSizeIterator
    for Pixels<S, C>
{
}
impl<T: Tier, S: ExactSizeIterator<Item = [Level<T>; 3]>, C: Curve> ExactSizeIterator
    for Pixels16<S, C>
{
}
impl<T: Tier, S: ExactSizeIterator<Item = [Level<T>; 3]>, C: Curve> ExactSizeIterator
    for Dithered<'_, S, C>
{
}
