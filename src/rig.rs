//! Rigs: placed lights compiled into one tier, lighting points and LED maps.
//!
//! A rig's output for a point is the sum over its lights of each light's colour output, per
//! channel, saturating at full scale. Each term is within its tier's contract, so a channel is
//! within `N·q` of the sum of the lights' brackets (before saturation).

use crate::placed::Placed;
use crate::placement::CompileError;
use crate::text::message;
use crate::tier::span::Sink;
use crate::tier::{Level, Light, Tier};
use crate::{Point, Run};
use heapless::Vec;

/// Up to `N` lights compiled for tier `T`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rig<T: Tier, const N: usize> {
    lights: Vec<Light<T>, N>,
}

/// Why a rig cannot be compiled from a sequence of placed lights.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum RigError {
    /// The light at `index` (counted from 0 in the sequence) does not compile.
    Light {
        /// The light's index in the sequence.
        index: usize,
        /// Why it does not compile.
        error: CompileError,
    },
    /// The sequence holds more lights than the rig's capacity.
    Full {
        /// The rig's capacity `N`.
        capacity: usize,
    },
}

impl<T: Tier, const N: usize> Rig<T, N> {
    /// A rig without lights.
    pub const fn new() -> Self {
        Rig { lights: Vec::new() }
    }

    /// A rig of `lights`, in order: a `const fn`, so lights compiled at build time (as
    /// `spotlight-bake` writes them) make a rig in flash, without the loader. `M ≤ N` is checked
    /// when it is compiled.
    ///
    /// ```
    /// use spotlight::{fast, Rig, SpotLight};
    ///
    /// const WASH: fast::Light = match fast::Light::compile(&SpotLight::VRML97) {
    ///     Ok(light) => light,
    ///     Err(_) => panic!("invalid light"),
    /// };
    /// static RIG: Rig<fast::Fast, 2> = Rig::from_lights([WASH, WASH]);
    /// assert_eq!(RIG.lights(), [WASH, WASH]);
    /// ```
    pub const fn from_lights<const M: usize>(lights: [Light<T>; M]) -> Self {
        Rig {
            lights: Vec::from_array(lights),
        }
    }

    /// Compiles each light of `lights` under its ancestors, in order: a scene's lights
    /// (`Rig::compile(scene.lights())`), or any sequence of [`Placed`] lights.
    ///
    /// An error names the first light that does not compile, or says the sequence holds more
    /// than `N` lights.
    pub fn compile<P: Placed>(lights: impl IntoIterator<Item = P>) -> Result<Self, RigError> {
        let mut rig = Self::new();
        for (index, placed) in lights.into_iter().enumerate() {
            let light = Light::compile_placed(placed.light(), placed.ancestors())
                .map_err(|error| RigError::Light { index, error })?;
            rig.lights
                .push(light)
                .map_err(|_| RigError::Full { capacity: N })?;
        }
        Ok(rig)
    }

    /// Adds a compiled light; gives it back if the rig is full (as `heapless::Vec::push` does).
    #[allow(clippy::result_large_err)]
    pub fn push(&mut self, light: Light<T>) -> Result<(), Light<T>> {
        self.lights.push(light)
    }

    /// The lights, in scene order.
    pub fn lights(&self) -> &[Light<T>] {
        &self.lights
    }

    /// One light, to re-aim or move it ([`Light::set_direction`], [`Light::set_location`]).
    pub fn light_mut(&mut self, index: usize) -> Option<&mut Light<T>> {
        self.lights.get_mut(index)
    }

    /// The light arriving at `point` in colour, summed over the lights, saturating at 1.
    pub fn color(&self, point: Point) -> [Level<T>; 3] {
        let mut sum = [0u32; 3];
        for light in &self.lights {
            let c = light.color(point);
            for (s, c) in sum.iter_mut().zip(c) {
                *s += c.raw();
            }
        }
        sum.map(|s| Level::new(s.min(Level::<T>::ONE.raw())))
    }

    /// Lights a batch of points (an LED map): `out[i]` within the contract of
    /// [`color`](Self::color)`(points[i])`, for as many points as both slices hold.
    ///
    /// A run of equally spaced points (a strip, a row of a matrix, either way of a serpentine)
    /// is lit as a row by [`render_line`](Self::render_line): the map's order is its rows
    /// ([`Run::split`]'s runs; those shorter than 6 points are lit point by point).
    pub fn render(&self, points: &[Point], out: &mut [[Level<T>; 3]]) {
        let mut out = out;
        for run in Run::split(points) {
            // The last run lit only as far as `out` reaches; `split_at_mut_checked`, so no panic
            // path whatever the lengths.
            let n = run.len.min(out.len());
            let Some((lit, more)) = core::mem::take(&mut out).split_at_mut_checked(n) else {
                break;
            };
            if lit.len() >= ROW_POINTS {
                self.render_line(run.start, run.step, lit);
            } else {
                for (o, p) in lit.iter_mut().zip(run.points()) {
                    *o = self.color(p);
                }
            }
            if more.is_empty() {
                break;
            }
            out = more;
        }
    }

    /// Lights a line of points (an LED strip, a row of a pixel map): `out[t]` is the colour
    /// arriving at `start + t·step` for every `t < out.len()`, by [`Light::along`]'s stepping,
    /// one light at a time.
    ///
    /// `Light::along` and `Rig::render_line` give every point of a row a value within the
    /// tier's contract (`Contract::bracket`), as `at` does at each point, but not necessarily
    /// bit for bit `at`'s value: here each light's term (see [`Light::along`] for the rows the
    /// stepped path covers), summed and saturated as [`color`](Self::color) sums them.
    pub fn render_line(&self, start: Point, step: Point, out: &mut [[Level<T>; 3]]) {
        // By index: a fill's trip count is a division by the element size at opt-level "s".
        for t in 0..out.len() {
            if let Some(o) = out.get_mut(t) {
                *o = [Level::ZERO; 3];
            }
        }
        for light in &self.lights {
            let n = out.len();
            light.line_frac(
                start,
                step,
                n,
                &mut Sum {
                    out: &mut *out,
                    light,
                },
            );
        }
    }
}

/// One light's terms added into a row's colours: a dark run adds nothing, a lit run its one
/// colour.
struct Sum<'a, T: Tier> {
    out: &'a mut [[Level<T>; 3]],
    light: &'a Light<T>,
}

impl<T: Tier> Sink for Sum<'_, T> {
    #[inline(always)]
    fn put(&mut self, t: usize, x: u64) {
        self.fill(t, t + 1, x);
    }

    // Out of line: the walk gives its points and runs from several places, and one copy of the
    // colour and its sums serves them all.
    #[inline(never)]
    fn fill(&mut self, from: usize, to: usize, x: u64) {
        if x == 0 {
            return;
        }
        let Some(run) = self.out.get_mut(from..to) else {
            return;
        };
        let term = self.light.colored(x);
        for o in run {
            for (sum, term) in o.iter_mut().zip(term) {
                // min(a + b, 1) term by term is min(Σ, 1): the sum `color` saturates once.
                *sum = sum.saturating_add(term);
            }
        }
    }
}

/// Runs shorter than this are lit point by point: a row's plan costs more than their looks.
const ROW_POINTS: usize = 6;

impl<T: Tier, const N: usize> Default for Rig<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

/// The lights, each as its tier and kernel.
#[cfg(feature = "defmt")]
impl<T: Tier, const N: usize> defmt::Format for Rig<T, N> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "Rig {{ lights: {} }}", self.lights())
    }
}

message!(RigError, |e, f| {
    match e {
        RigError::Light { index, error } => out!(f, "light {}: {}", index, error),
        RigError::Full { capacity } => {
            out!(f, "more lights than the rig holds (at most {})", capacity)
        }
    }
});

impl core::error::Error for RigError {}
