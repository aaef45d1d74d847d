//! A light compiled into a tier: everything per-light precomputed once, then integer-only
//! evaluation per point.
//!
//! The per-point pipeline of [`Light::at`], in the spec's terms:
//! 1. a dark light (off, intensity 0, or attenuated below half a level even at its apex) gives 0
//!    with no arithmetic;
//! 2. the screen, for a world-frame light whose location lies within 2¹⁵ world units: a coarse
//!    look in 32-bit arithmetic at d = point − ⌊location⌋ settles the points clearly outside the
//!    cone or beyond the radius (0) and, for a light that does not attenuate inside its radius,
//!    those clearly inside the beam (on × intensity); a settled point gets exactly what the steps
//!    below would give it, and only the others go on;
//! 3. `v` = point − location in units of 2⁻³², exact (the location keeps 32 fraction bits, so
//!    only the point's own rounding to the format matters): for a world-frame light within 2¹⁵
//!    world units, from the split location `hi · 2¹⁶ + lo` in 32-bit pieces, already normalised
//!    (step 5); otherwise, or for offsets those pieces do not cover, in 64 bits. The apex (v = 0)
//!    takes its documented value;
//! 4. the light's frame: for a world-frame light (no transform, or a rotation with uniform scale)
//!    `v` is used as is, after a box test against the radius (a point beyond it on some axis
//!    gives 0); under a non-uniform scale the exact `v` is mapped into the light's local frame
//!    by the Q62 inverse of the ancestor transform, exactly in 128-bit arithmetic;
//! 5. `v` is normalised by a power of two to the tier's operand width, so angles keep their
//!    relative precision from the apex to the format's limits;
//! 6. behind the light (v·d ≤ 0) → 0;
//! 7. the cone: θ ≥ cutOffAngle → 0 and θ ≤ beamWidth → 1 are decided without any angle, by
//!    comparing |v × d|²·cos² against (v·d)²·sin² (in the 32-bit kernel, |v × d|² against
//!    (v·d)²·tan²); only inside the ramp is θ computed, as the arcsine of the smaller of
//!    sin θ = |v × d| / |v| and cos θ = v·d / |v|, with 1/|v| from one reciprocal square root
//!    that the attenuation's distance (step 9) shares. A cutOffAngle
//!    below half the tier's angle tolerance is evaluated as that half, so that the axis of a
//!    cone narrower than the arithmetic resolves stays lit (the contract allows it);
//! 8. beyond the radius (|v|² > r², inclusive) → 0;
//! 9. the attenuation 1 / max(c1 + c2·dL + c3·dL², 1), only for lights where it can be below 1,
//!    dL = |v|² · 1/|v|;
//! 10. on × attenuation × spot × intensity, rounded once to the tier's level.
//!
//! [`Light::color`] takes the same steps. [`Light::along`] and [`Rig::render_line`] give every
//! point of a row a value within the tier's contract (`Contract::bracket`), as `at` does at each
//! point, but not necessarily bit for bit `at`'s value. They settle whole runs of the row
//! without looking at their points: a row's quadratics in t guess where it crosses the cone, and
//! the screen's looks at the runs' ends certify them (a dark look with a lit point beyond it, or
//! two lit looks, by the convexity of the cone and the ball; a row whose plane through the apex
//! misses the cone is dark whole); see `span.rs`. In `fast`, the points between are lit from
//! their offsets stepped exactly along the row at one scale (`row.rs`, which states the proven
//! range: rows of at most 2^15 points, steps below one world unit, ends within 2^14 world units
//! of the light on each axis, points at least 2^(k − 3) world units from the apex, 2^k being the
//! row's scale; a ramp's edges there are left to its clamp, within the angle contract); every
//! other point is looked at as `at` does. [`Light::spot`] and [`Light::attenuation`] take steps
//! 3–7 and 3–5 with 9 alone, without the box test, whatever the radius and `on`.
//!
//! [`Rig::render_line`]: crate::Rig::render_line
//!
//! What a light does not need is not in its compiled form: [`Kernel`] reports which parts it has.

mod along;
pub(crate) mod arith;
mod color;
mod compile;
mod cone;
mod falloff;
mod kernel;
mod level;
mod moving;
pub(crate) mod narrow;
mod offset;
mod only;
mod radius;
mod raw;
mod row;
pub(crate) mod screen;
pub(crate) mod span;
mod verdict;
pub(crate) mod wide;

pub use arith::Tier;
pub use kernel::Kernel;
pub use level::Level;
pub use only::Only;

use crate::format::Point;
use crate::transform::Affine;
use arith::{gain, level_bits, one, ConeWidth, FalloffWidth, RadiusWidth};
use color::Tint;
use cone::Cone;
use core::marker::PhantomData;
use falloff::Falloff;
use offset::{Frame, Located, Near, Normalised};
use radius::Radius;
use screen::Screen;
use verdict::Verdict;

/// Spot factor, attenuation and light arriving at one point, as levels.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sample<L> {
    /// The spot factor (Table 4.7).
    pub spot: L,
    /// 1 / max(c1 + c2·dL + c3·dL², 1).
    pub attenuation: L,
    /// on × attenuation × spot × intensity, with `on` false beyond the radius.
    pub light: L,
}

/// A SpotLight compiled for tier `T`. Use the aliases [`fast::Light`](crate::fast::Light) and
/// [`precise::Light`](crate::precise::Light).
///
/// Compiling is a `const fn`, so a light known at build time can be baked into flash:
///
/// ```
/// use spotlight::{fast, SpotLight};
/// const STAGE_LEFT: fast::Light = match fast::Light::compile(&SpotLight {
///     location: [-2.0, 0.0, 4.0],
///     ..SpotLight::VRML97
/// }) {
///     Ok(light) => light,
///     Err(_) => panic!("invalid light"),
/// };
/// assert!(!STAGE_LEFT.kernel().ramp);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<T: Tier> {
    ancestors: Affine,
    frame: Frame,
    location: [i64; 3],
    /// The location split for the 32-bit offset path.
    near: Near,
    direction: [i32; 3],
    /// The coarse first look at each point (world-frame lights only).
    screen: Option<Screen>,
    radius: Radius,
    cone: Cone,
    falloff: Falloff,
    /// on × intensity in Q`FRAC_BITS`, above 1 for an X3D 4 intensity above 1 (at most
    /// 2^`FRAC_BITS`, beyond which every lit point is at full output); 0 when the light is dark.
    intensity: u64,
    color: Tint,
    /// The attenuation at the apex, 1 / max(c1, 1), Q`FRAC_BITS`.
    apex_attenuation: u64,
    tier: PhantomData<T>,
}

impl<T: Tier> Light<T> {
    /// Which parts of the model this light evaluates.
    pub const fn kernel(&self) -> Kernel {
        Kernel {
            dark: self.intensity == 0,
            affine: matches!(self.frame, Frame::Local { .. }),
            radius: self.radius.bound().is_some(),
            ramp: self.cone.is_ramp(),
            attenuation: self.falloff.within_radius,
        }
    }

    /// The light arriving at `point`: on × attenuation × spot × intensity, saturating at full
    /// output for an intensity above 1.
    pub fn at(&self, point: Point) -> Level<T> {
        Level::new(level_bits::<T>(self.light_frac(point)))
    }

    /// Spot factor, attenuation and light arriving at `point`.
    pub fn evaluate(&self, point: Point) -> Sample<Level<T>> {
        Sample {
            spot: self.spot(point),
            attenuation: self.attenuation(point),
            light: self.at(point),
        }
    }

    /// The spot factor at `point` (Table 4.7), whatever the radius and `on`.
    pub fn spot(&self, point: Point) -> Level<T> {
        let spot = match self.locate(point, false) {
            Located::Apex => one::<T>(),
            Located::Outside => 0,
            Located::At(n) => {
                let s = T::dot(&n.u, &self.direction);
                if s <= 0 {
                    0
                } else {
                    T::Cone::spot::<T>(&self.cone, &n, &self.direction, s)
                }
            }
        };
        Level::new(level_bits::<T>(spot))
    }

    /// The attenuation factor at `point`, whatever the radius and `on`.
    pub fn attenuation(&self, point: Point) -> Level<T> {
        let a = match self.locate(point, false) {
            Located::Apex => self.apex_attenuation,
            Located::Outside => 0,
            Located::At(n) => T::Falloff::attenuation::<T>(&self.falloff, &n),
        };
        Level::new(level_bits::<T>(a))
    }

    /// The light arriving, in Q`FRAC_BITS`.
    fn light_frac(&self, point: Point) -> u64 {
        if self.intensity == 0 {
            return 0;
        }
        match (&self.screen, self.near.usable) {
            (Some(screen), true) => self.settle(screen.classify(&point), point),
            _ => self.kernel_light_frac(point),
        }
    }

    /// The light arriving at `point` given the screen's verdict on it: the kernel only where the
    /// screen left it open.
    #[inline(always)]
    fn settle(&self, verdict: Verdict, point: Point) -> u64 {
        match verdict {
            Verdict::Dark => 0,
            Verdict::Lit => self.full(),
            Verdict::Unknown => self.kernel_light_frac(point),
        }
    }

    /// [`light_frac`](Self::light_frac) by the kernel alone (not inlined, so that a point the
    /// screen settles pays nothing for the kernel's registers and stack).
    #[inline(never)]
    fn kernel_light_frac(&self, point: Point) -> u64 {
        let n = match self.locate(point, true) {
            Located::Apex => return self.intensified(self.apex_attenuation),
            Located::Outside => return 0,
            Located::At(n) => n,
        };
        self.normalised_light_frac(&n)
    }

    /// The light arriving at the offset `n` (not the apex): steps 6–10.
    #[inline(always)]
    fn normalised_light_frac(&self, n: &Normalised) -> u64 {
        let s = T::dot(&n.u, &self.direction);
        if s <= 0 {
            return 0;
        }
        // The cone first: it rejects more points than the radius in most scenes.
        let spot = T::Cone::spot::<T>(&self.cone, n, &self.direction, s);
        if spot == 0 || !T::Radius::contains(&self.radius, n) {
            return 0;
        }
        let attenuated = if arith::has::<T>(arith::ATTENUATION) && self.falloff.within_radius {
            T::mul_frac(spot, T::Falloff::attenuation::<T>(&self.falloff, n))
        } else {
            spot
        };
        self.intensified(attenuated)
    }

    /// The light arriving where spot × attenuation is 1: on × intensity, saturating at full
    /// output.
    #[inline(always)]
    fn full(&self) -> u64 {
        self.intensity.min(one::<T>())
    }

    /// `x` (spot × attenuation, Q`FRAC_BITS` ≤ 1) × on × intensity: the tier's product for an
    /// intensity up to 1, and above it (X3D 4) a 64-bit one saturating at full output.
    #[inline(always)]
    fn intensified(&self, x: u64) -> u64 {
        if self.intensity <= one::<T>() {
            T::mul_frac(x, self.intensity)
        } else {
            gain::<T>(x, self.intensity)
        }
    }

    /// Where `point` is: the apex, outside the radius's box (only when `boxed`, for a world-frame
    /// light), or elsewhere, normalised.
    #[inline(always)]
    fn locate(&self, point: Point, boxed: bool) -> Located {
        let bound = if boxed { self.radius.bound() } else { None };
        if let Frame::World = self.frame {
            if let Some(located) = self.near.locate(point, bound, T::OPERAND_BITS) {
                return located;
            }
        }
        let (v, largest) = offset::offset(point, &self.location);
        if largest == 0 {
            Located::Apex
        } else if matches!(self.frame, Frame::World) && bound.is_some_and(|b| largest > b) {
            // A component beyond the radius, so the point is: the box test that spares such
            // points every multiply.
            Located::Outside
        } else {
            // A tier without the local frame has no light in one: its code is left out.
            let frame = if arith::has::<T>(arith::LOCAL_FRAME) {
                &self.frame
            } else {
                &Frame::World
            };
            Located::At(frame.normalised(&v, largest, T::OPERAND_BITS))
        }
    }
}

/// The tier and the [`Kernel`], not the light's internals.
#[cfg(feature = "defmt")]
impl<T: Tier> defmt::Format for Light<T> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "Light<{=str}> {{ {} }}", T::NAME, self.kernel())
    }
}

#[cfg(test)]
mod tests;
