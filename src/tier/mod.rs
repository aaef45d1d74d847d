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
//! row's scale); every other point is looked at as `at` does. [`Light::spot`] and
//! [`Light::attenuation`] take steps 3–7 and 3–5 with 9 alone, without the box test, whatever
//! the radius and `on`.
//!
//! [`Rig::render_line`]: crate::Rig::render_line
//!
//! What a light does not need is not in its compiled form: [`Kernel`] reports which parts it has.

pub(crate) mod arith;
mod cone;
mod falloff;
mod level;
pub(crate) mod narrow;
mod offset;
mod only;
mod radius;
mod raw;
mod row;
pub(crate) mod screen;
mod span;
mod verdict;
pub(crate) mod wide;

pub use arith::Tier;
pub use level::Level;
pub use only::Only;

use crate::format::{point_on_line, Point, I16F16};
use crate::light::{check_direction, check_location};
use crate::math;
use crate::placement::{placement, world_location, world_location_fixed, CompileError};
use crate::transform::{Affine, Shape};
use crate::SpotLight;
use arith::{fraction, gain, level_bits, one, ConeWidth, FalloffWidth, RadiusWidth};
use cone::Cone;
use core::marker::PhantomData;
use falloff::Falloff;
use offset::{Frame, Located, Near, Normalised};
use radius::Radius;
use screen::Screen;
use verdict::Verdict;

/// What [`Light::aim`] refuses a zero direction with: what `set_direction` gives for one (found
/// at compile time, so that no f32 comparison runs).
const ZERO_DIRECTION: CompileError = match check_direction([0.0; 3]) {
    Err(e) => CompileError::Light(e),
    Ok(()) => panic!("a zero direction is refused"),
};

/// The parts of the lighting model a compiled light evaluates per point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Kernel {
    /// The light is off, has intensity 0, or attenuates below half a level everywhere: every
    /// point gets 0 without any arithmetic.
    pub dark: bool,
    /// Points are mapped into the light's local frame (only under a non-uniform scale).
    pub affine: bool,
    /// A radius test is made per point: the radius is below 2³¹ units (a larger one covers every
    /// point the format can hold).
    pub radius: bool,
    /// The cone has a ramp (beamWidth < cutOffAngle by more than the tier's angle tolerance);
    /// otherwise it is a hard edge and no angle is ever computed.
    pub ramp: bool,
    /// The attenuation can be below 1 inside the radius; otherwise no distance is computed.
    pub attenuation: bool,
}

impl Kernel {
    /// [`ramp`](Kernel::ramp) as a bit of [`Only`]'s parts.
    pub const RAMP: u8 = arith::RAMP;
    /// [`attenuation`](Kernel::attenuation) as a bit of [`Only`]'s parts.
    pub const ATTENUATION: u8 = arith::ATTENUATION;
    /// [`affine`](Kernel::affine) (points mapped into the light's local frame) as a bit of
    /// [`Only`]'s parts.
    pub const LOCAL_FRAME: u8 = arith::LOCAL_FRAME;
    /// Every part: what the tiers themselves evaluate.
    pub const ALL: u8 = arith::ALL;

    /// The parts this light needs, as [`Only`]'s bits.
    pub const fn parts(&self) -> u8 {
        (if self.ramp { Self::RAMP } else { 0 })
            | (if self.attenuation {
                Self::ATTENUATION
            } else {
                0
            })
            | (if self.affine { Self::LOCAL_FRAME } else { 0 })
    }
}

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

/// A light's colour in Q`FRAC_BITS` (each component at most 1, so within 31 bits).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Tint {
    /// (1, 1, 1): the colour multiplies nothing.
    White,
    Rgb([u32; 3]),
}

impl Tint {
    /// From the components in Q`FRAC_BITS`, `one` being 1.0 there.
    const fn new(c: [u64; 3], one: u64) -> Tint {
        if c[0] == one && c[1] == one && c[2] == one {
            Tint::White
        } else {
            Tint::Rgb([c[0] as u32, c[1] as u32, c[2] as u32])
        }
    }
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
    /// Compiles `light` in world coordinates (no ancestor transform).
    pub const fn compile(light: &SpotLight) -> Result<Self, CompileError> {
        Self::compile_placed(light, &Affine::IDENTITY)
    }

    /// Compiles `light` placed by `ancestors` (its Transform nodes, composed).
    ///
    /// A rotation with uniform scale is folded into the light; any other invertible transform
    /// makes the light evaluate each point in its local frame.
    pub const fn compile_placed(
        light: &SpotLight,
        ancestors: &Affine,
    ) -> Result<Self, CompileError> {
        let (shape, location) = match placement(light, ancestors) {
            Ok(placed) => placed,
            Err(e) => return Err(e),
        };
        let (frame, length_scale) = match shape {
            Shape::Uniform(s) => (Frame::World, s),
            Shape::General(inverse) => (Frame::local(inverse), 1.0),
        };
        let [c1, c2, c3] = math::widen(light.attenuation);
        let (c2, c3) = (c2 / length_scale, c3 / (length_scale * length_scale));
        let radius = light.radius as f64 * length_scale;
        let falloff = Falloff::new(
            [c1, c2, c3],
            radius,
            <T::Falloff as FalloffWidth>::FORM,
            T::LEVEL_BITS,
        );
        let apex_attenuation = fraction::<T>(1.0 / if c1 > 1.0 { c1 } else { 1.0 });
        // The apex is the brightest point; a light that rounds to 0 there is dark everywhere.
        // Above 2^FRAC_BITS an intensity saturates every point whose light is not 0 in Q.
        let cap = math::ldexp(1.0, T::FRAC_BITS as i32);
        let intensity = light.intensity as f64;
        let intensity = fraction::<T>(if intensity < cap { intensity } else { cap });
        let dark = !light.on || level_bits::<T>(gain::<T>(apex_attenuation, intensity)) == 0;
        let intensity = if dark { 0 } else { intensity };
        let c = math::widen(light.color);
        let (beam, cut_off) = light.evaluated_angles(T::CONTRACT.angle / 2.0);
        let cone = Cone::new(
            beam,
            cut_off,
            <T::Cone as ConeWidth>::FORM,
            T::CONTRACT.angle,
            T::FRAC_BITS,
        );
        let radius_test = Radius::new(radius, <T::Radius as RadiusWidth>::R2_BITS);
        let near = Near::new(&location);
        let screen = match frame {
            Frame::World => {
                // The edge of the cone's fully lit core.
                let lit = if cone.is_ramp() { beam } else { cut_off };
                Some(Screen::new(
                    near.hi,
                    frame.aim(ancestors, light.direction, screen::DIRECTION_BITS),
                    cut_off,
                    lit,
                    match radius_test.bound() {
                        Some(_) => Some(radius),
                        None => None,
                    },
                    falloff.within_radius,
                ))
            }
            Frame::Local { .. } => None,
        };
        let light = Light {
            ancestors: *ancestors,
            frame,
            location,
            near,
            direction: frame.aim(ancestors, light.direction, T::OPERAND_BITS),
            screen,
            radius: radius_test,
            cone,
            falloff,
            intensity,
            color: Tint::new(
                [
                    fraction::<T>(c[0]),
                    fraction::<T>(c[1]),
                    fraction::<T>(c[2]),
                ],
                one::<T>(),
            ),
            apex_attenuation,
            tier: PhantomData,
        };
        // A part the tier leaves out is never evaluated: refused rather than left dark.
        let missing = light.kernel().parts() & !T::PARTS;
        if missing != 0 {
            return Err(CompileError::PartsLeftOut { missing });
        }
        Ok(light)
    }

    /// Re-aims the light: a new `direction` in its local frame; nothing else is recomputed.
    ///
    /// Gives exactly the light that compiling with the new direction gives.
    pub fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError> {
        check_direction(direction)?;
        self.direction = self.frame.aim(&self.ancestors, direction, T::OPERAND_BITS);
        if let Some(screen) = &mut self.screen {
            screen.direction = self
                .frame
                .aim(&self.ancestors, direction, screen::DIRECTION_BITS);
        }
        Ok(())
    }

    /// Moves the light: a new `location` in its local frame; nothing else is recomputed.
    ///
    /// Gives exactly the light that compiling with the new location gives.
    pub fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError> {
        check_location(location)?;
        self.location = world_location(&self.ancestors, location)?;
        self.near = Near::new(&self.location);
        if let Some(screen) = &mut self.screen {
            screen.floor = self.near.hi;
        }
        Ok(())
    }

    /// Re-aims the light in fixed point: a new `direction` in its local frame, as for
    /// [`set_direction`](Self::set_direction), in the point format; nothing else is
    /// recomputed, and no float routine runs (nor is linked).
    ///
    /// Cheap enough for every light every frame (a moving head): on a Cortex-M0 about 300
    /// instructions a call in `fast` and 670 in `precise` (`benches/mcu`, rows `fast reaim` and
    /// `precise reaim`) for a light compiled without a transform or under a positive uniform
    /// scale; under a rotation the ancestors' linear part is applied too (nine 32 × 32-bit
    /// products more), read from the bits of the light's own f32 transform, so moving lights
    /// cost no byte more per light.
    ///
    /// Accuracy: each component of the new axis is within one step of the tier's operand
    /// width (`fast`: 2⁻¹⁴) or within half a step and 3e-8 (`precise`: Q30) of the exact unit
    /// vector along `direction` (for a light evaluated in the world frame, along the ancestors'
    /// linear part times `direction`); [`set_direction`](Self::set_direction) rounds to half a
    /// step. That is an angle error below 1.1e-4 rad in `fast` (of its contract's 2⁻¹⁰ ≈ 9.8e-4)
    /// and below 6e-8 rad in `precise` (of 2⁻¹⁶ ≈ 1.5e-5): it need not be bit for bit the light
    /// that compiling with the new direction gives (along an axis it is, in `fast`), but it is
    /// within the tier's [`CONTRACT`](Tier::CONTRACT) of the exact light aimed along
    /// `direction` (`tests/reaim.rs`, the `reaim` fuzz target).
    ///
    /// A zero `direction` is refused with the error `set_direction` gives for one (the light
    /// is left as it was); every other I16F16 vector, from one step on an axis to the format's
    /// corners, aims the light.
    pub fn aim(&mut self, direction: [I16F16; 3]) -> Result<(), CompileError> {
        let d = direction.map(I16F16::to_bits);
        if d[0] | d[1] | d[2] == 0 {
            return Err(ZERO_DIRECTION);
        }
        let (operand, screen_direction) =
            self.frame
                .aim_fixed(&self.ancestors, d, T::OPERAND_BITS, screen::DIRECTION_BITS);
        self.direction = operand;
        if let Some(screen) = &mut self.screen {
            screen.direction = screen_direction;
        }
        Ok(())
    }

    /// Moves the light in fixed point: a new `location` in its local frame, as for
    /// [`set_location`](Self::set_location), in the point format; nothing else is recomputed,
    /// and no float routine runs (nor is linked).
    ///
    /// The world location is the ancestors applied to `location` from the bits of their f32
    /// entries, each term exact before it is rounded: within 2⁻³¹ world units of the exact
    /// one (`set_location`'s is within 2⁻³²), far below the contract's position tolerance of
    /// 2⁻¹⁶. A light compiled without a transform only shifts `location` into place.
    ///
    /// A world location beyond ±[`LOCATION_LIMIT`](crate::LOCATION_LIMIT) on some axis is
    /// refused with [`CompileError::LocationOutOfRange`] (its value truncated to f64, or ±∞
    /// where one product or the translation alone exceeds 2⁹³ world units), and the light is
    /// left as it was.
    pub fn move_to(&mut self, location: Point) -> Result<(), CompileError> {
        self.location = world_location_fixed(&self.ancestors, location.map(I16F16::to_bits))?;
        self.near = Near::new(&self.location);
        if let Some(screen) = &mut self.screen {
            screen.floor = self.near.hi;
        }
        Ok(())
    }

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
    /// attenuation at one scale for the whole row, without locating each point), except those
    /// nearer the apex than 2^13 units of that scale, which, with every point of every other
    /// row, are looked at as `at` does.
    pub fn along(&self, start: Point, step: Point, out: &mut [Level<T>]) {
        self.line_frac(start, step, out.len(), |t, x| {
            if let Some(o) = out.get_mut(t) {
                *o = Level::new(level_bits::<T>(x));
            }
        });
    }

    /// [`light_frac`](Self::light_frac) at `start + t·step` for each t < `n`, as `f(t, light)`.
    #[inline(always)]
    pub(crate) fn line_frac(
        &self,
        start: Point,
        step: Point,
        n: usize,
        mut f: impl FnMut(usize, u64),
    ) {
        if self.intensity == 0 {
            (0..n).for_each(|t| f(t, 0));
            return;
        }
        let (Some(screen), true) = (&self.screen, self.near.usable) else {
            (0..n).for_each(|t| f(t, self.kernel_light_frac(point_on_line(start, step, t))));
            return;
        };
        let Some(row) = screen.row(start, step, n) else {
            (0..n).for_each(|t| f(t, self.light_frac(point_on_line(start, step, t))));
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
            span::Plan::Walk(spans) => span::walk(n, spans, self.full(), &look, &value, f),
            span::Plan::Dark => (0..n).for_each(|t| f(t, 0)),
            span::Plan::Each => (0..n).for_each(|t| f(t, value(t))),
        }
    }

    /// The light arriving at point `t` of the row `start + t·step`, from its offset in `steps`: the
    /// kernel's cone, radius and attenuation at that offset, or the kernel at `p` for a point
    /// nearer the apex than the row's scale resolves (`row.rs`).
    #[inline(never)]
    fn row_light_frac(&self, steps: &row::Steps, t: usize, start: Point, step: Point) -> u64 {
        let c = steps.at(t);
        if crate::fixmath::norm2_32(&c) < row::NEAR {
            return self.kernel_light_frac(point_on_line(start, step, t));
        }
        self.normalised_light_frac(&Normalised::new(c, steps.exp()))
    }

    /// A light arriving `x` (Q`FRAC_BITS`) times the light's colour, as levels: what
    /// [`color`](Self::color) gives.
    #[inline(always)]
    pub(crate) fn colored(&self, x: u64) -> [Level<T>; 3] {
        // No light (a dark point) and a white light need no product: x × 1 is x.
        if x == 0 {
            return [Level::ZERO; 3];
        }
        match self.color {
            Tint::White => [Level::new(level_bits::<T>(x)); 3],
            Tint::Rgb(c) => c.map(|c| Level::new(level_bits::<T>(T::mul_frac(x, c.into())))),
        }
    }

    /// The light arriving at `point` in colour: [`at`](Self::at) × color.
    pub fn color(&self, point: Point) -> [Level<T>; 3] {
        self.colored(self.light_frac(point))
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
