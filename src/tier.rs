//! A light compiled into a tier: everything per-light precomputed once, then integer-only
//! evaluation per point.
//!
//! The per-point pipeline, in the spec's terms:
//! 1. `v` = point − location in units of 2⁻³², exact in 64 bits (the location keeps 32 fraction
//!    bits, so only the point's own rounding to the format matters); the apex (v = 0) takes its
//!    documented value;
//! 2. the light's frame: for a world-frame light (no transform, or a rotation with uniform scale)
//!    `v` is used as is, after a box test against the radius; under a non-uniform scale `v` is
//!    mapped into the light's local frame by the inverse ancestor transform;
//! 3. `v` is normalised by a power of two to the tier's operand width, so angles keep their
//!    relative precision from the apex to the format's limits;
//! 4. behind the light (v·d ≤ 0) → 0; beyond the radius (|v|² > r², inclusive) → 0;
//! 5. the cone: θ ≥ cutOffAngle and θ ≤ beamWidth are decided without any angle, by comparing
//!    |v × d|²·cos² against (v·d)²·sin²; only inside the ramp is θ = atan2(|v × d|, v·d) computed;
//! 6. the attenuation 1 / max(c1 + c2·dL + c3·dL², 1), only for lights where it can be below 1;
//! 7. on × attenuation × spot × intensity, rounded once to the tier's level.
//!
//! What a light does not need is not in its compiled form: [`Kernel`] reports which parts it has.

use crate::contract::Contract;
use crate::fixmath::{self, Scaled, Scaled16};
use crate::format::{point_on_line, Point};
use crate::light::{check_direction, check_location, InvalidField};
use crate::math::{self, HALF_PI};
use crate::screen::{self, Screen, Verdict};
use crate::transform::{Affine, Shape, TransformError};
use crate::SpotLight;
use core::cmp::Ordering;
use core::fmt;
use core::marker::PhantomData;

/// A fixed-point tier: its contract and its output type.
pub trait Tier: private::Arithmetic {
    /// The tier's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// The tier's accuracy contract.
    const CONTRACT: Contract;
    /// The output type: a level in [0, 1] with the contract's output step.
    type Level: Copy + Ord + fmt::Debug;
    /// A level from its raw bits, `raw` ≤ 2^`LEVEL_BITS` (1.0).
    fn level(raw: u32) -> Self::Level;
    /// The level as f64.
    fn level_to_f64(level: Self::Level) -> f64;
    /// The level's raw bits (2^`LEVEL_BITS` is 1.0).
    fn raw(level: Self::Level) -> u32;
    /// Full scale (1.0) in raw bits.
    const FULL_SCALE: u32 = 1 << <Self as private::Arithmetic>::LEVEL_BITS;
}

pub(crate) mod private {
    /// The numeric parameters of a tier's kernel.
    pub trait Arithmetic: Copy + core::fmt::Debug + PartialEq {
        /// Normalised operands and unit directions have magnitude ≤ 2^OPERAND_BITS.
        const OPERAND_BITS: u32;
        /// Right shift applied to dot and cross products before they are squared.
        const PRODUCT_SHIFT: u32;
        /// Fraction bits of angles and factors inside the kernel.
        const FRAC_BITS: u32;
        /// Fraction bits of the output level.
        const LEVEL_BITS: u32;
        /// atan(t) = t·P(t²) on [0, 1]: P's coefficients in Q30, lowest order first.
        const ATAN: &'static [i64];
        /// The product of two operands (each ≤ 2^OPERAND_BITS in magnitude).
        fn mul(a: i32, b: i32) -> i64;
    }
}

/// Location components (world units) a compiled light can hold: |x| ≤ 2^30.
pub const LOCATION_LIMIT: f64 = 1073741824.0;

/// The parts of the lighting model a compiled light evaluates per point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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

/// Spot factor, attenuation and light arriving at one point, as levels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<L> {
    /// The spot factor (Table 4.7).
    pub spot: L,
    /// 1 / max(c1 + c2·dL + c3·dL², 1).
    pub attenuation: L,
    /// on × attenuation × spot × intensity, with `on` false beyond the radius.
    pub light: L,
}

/// Why a light cannot be compiled.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CompileError {
    /// A field is outside its VRML97 range.
    Light(InvalidField),
    /// The ancestor transform is not finite or not invertible.
    Transform(TransformError),
    /// The light's world location has a component beyond ±[`LOCATION_LIMIT`].
    LocationOutOfRange {
        /// Which component (0, 1, 2).
        component: u8,
        /// Its world value.
        value: f64,
    },
}

impl fmt::Display for CompileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompileError::Light(e) => e.fmt(f),
            CompileError::Transform(e) => e.fmt(f),
            CompileError::LocationOutOfRange { component, value } => write!(
                f,
                "world location[{component}] = {value} is out of range; allowed: [-2^30, 2^30]"
            ),
        }
    }
}

impl core::error::Error for CompileError {}

impl From<InvalidField> for CompileError {
    fn from(e: InvalidField) -> Self {
        CompileError::Light(e)
    }
}

impl From<TransformError> for CompileError {
    fn from(e: TransformError) -> Self {
        CompileError::Transform(e)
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
    reach: Reach,
    cone: Cone,
    falloff: Falloff,
    /// on × intensity in Q`FRAC_BITS`; 0 when the light is dark.
    intensity: u64,
    color: [u64; 3],
    /// The attenuation at the apex, 1 / max(c1, 1), Q`FRAC_BITS`.
    apex_attenuation: u64,
    tier: PhantomData<T>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Frame {
    /// Evaluate in world coordinates (the transform, if any, is folded into the light).
    World,
    /// Map `v` into the local frame: `to_local · 2^(exp − 30)` is the inverse linear part.
    Local { to_local: [[i32; 3]; 3], exp: i32 },
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Reach {
    /// No point of the format is beyond the radius.
    Unbounded,
    /// `bound`: ⌈radius⌉ in raw units (for the box test); r² ≤ `r2 · 2^r2_exp` raw units²;
    /// r² ≤ `r2_32 · 2^r2_32_exp` with `r2_32 < 2^32` (the 32-bit kernel's form).
    Bounded {
        bound: u64,
        r2: u64,
        r2_exp: i32,
        r2_32: u32,
        r2_32_exp: i32,
    },
}

/// An angle threshold for the squared comparison |v × d|²·cos²α against (v·d)²·sin²α.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Threshold {
    /// cos²α and sin²α in Q32, saturated at 2^32 − 1.
    cos2: u32,
    sin2: u32,
    /// The 32-bit kernel's form.
    tan2: Tan2,
}

/// For the 32-bit kernel: min(tan²α, cot²α) ≈ `mant · 2^-(16 + shift)`, `mant ≤ 2^16`, with
/// `cot` telling which (0 for α = 0 or π/2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Tan2 {
    mant: u32,
    shift: u32,
    cot: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Cone {
    /// θ ≥ cutOffAngle → 0, otherwise 1.
    Hard { cut_off: Threshold },
    /// The linear ramp (θ − cutOffAngle) / (beamWidth − cutOffAngle).
    Ramp {
        cut_off: Threshold,
        beam_width: Threshold,
        /// cutOffAngle in Q`FRAC_BITS` radians.
        cut_off_angle: i64,
        inverse_penumbra: Scaled,
        /// 1 / penumbra to 16 bits (the 32-bit kernel's form).
        inverse_penumbra16: Scaled16,
    },
}

/// The attenuation coefficients: c1 in Q32 (saturated at the cap), c2 and c3 scaled.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Falloff {
    c1: u64,
    c2: Scaled,
    c3: Scaled,
    /// The 32-bit kernel's form: c1 in Q16 (saturated at its cap), c2 and c3 to 16 bits.
    c1_16: u32,
    c2_16: Scaled16,
    c3_16: Scaled16,
    /// Whether the attenuation can be below 1 inside the radius. When it cannot, the light's
    /// per-point path never evaluates it ([`Light::attenuation`] still can, beyond the radius).
    within_radius: bool,
}

/// Fraction bits of the raw offset `v` and of the stored location.
const RAW_BITS: i32 = 32;

/// `v` in the light's frame, normalised: v (raw units) ≈ `u · 2^exp`, |u_i| < 2^OPERAND_BITS.
struct Normalised {
    u: [i32; 3],
    exp: i32,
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
            Shape::General(inverse) => (local_frame(inverse), 1.0),
        };
        let [c1, c2, c3] = math::widen(light.attenuation);
        let (c2, c3) = (c2 / length_scale, c3 / (length_scale * length_scale));
        let radius = light.radius as f64 * length_scale;
        let falloff = falloff::<T>(c1, c2, c3, radius);
        let apex_attenuation = fraction::<T>(1.0 / if c1 > 1.0 { c1 } else { 1.0 });
        // The apex is the brightest point; a light that rounds to 0 there is dark everywhere.
        let intensity = fraction::<T>(light.intensity as f64);
        let dark = !light.on || level_bits::<T>(mul_frac::<T>(intensity, apex_attenuation)) == 0;
        let intensity = if dark { 0 } else { intensity };
        let c = math::widen(light.color);
        // The angles of the beam and the cone's outer edge, at most π/2.
        let beam = (light.beam_width as f64).min(HALF_PI);
        let cut_off = (light.cut_off_angle as f64).min(HALF_PI);
        let cone = cone::<T>(beam, cut_off);
        let reach = reach(radius);
        let screen = match frame {
            Frame::World => {
                // The edge of the cone's fully lit core.
                let lit = match cone {
                    Cone::Hard { .. } => cut_off,
                    Cone::Ramp { .. } => beam,
                };
                Some(Screen::new(
                    aim_bits(&frame, ancestors, light.direction, screen::DIRECTION_BITS),
                    cut_off,
                    lit,
                    match reach {
                        Reach::Unbounded => None,
                        Reach::Bounded { .. } => Some(radius),
                    },
                    falloff.within_radius,
                ))
            }
            Frame::Local { .. } => None,
        };
        Ok(Light {
            ancestors: *ancestors,
            frame,
            location,
            near: Near::new(&location),
            direction: aim::<T>(&frame, ancestors, light.direction),
            screen,
            reach,
            cone,
            falloff,
            intensity,
            color: [
                fraction::<T>(c[0]),
                fraction::<T>(c[1]),
                fraction::<T>(c[2]),
            ],
            apex_attenuation,
            tier: PhantomData,
        })
    }

    /// Re-aims the light: a new `direction` in its local frame; nothing else is recomputed.
    ///
    /// Gives exactly the light that compiling with the new direction gives.
    pub fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), InvalidField> {
        check_direction(direction)?;
        self.direction = aim::<T>(&self.frame, &self.ancestors, direction);
        if let Some(screen) = &mut self.screen {
            screen.direction = aim_bits(
                &self.frame,
                &self.ancestors,
                direction,
                screen::DIRECTION_BITS,
            );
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
        Ok(())
    }

    /// Which parts of the model this light evaluates.
    pub const fn kernel(&self) -> Kernel {
        Kernel {
            dark: self.intensity == 0,
            affine: matches!(self.frame, Frame::Local { .. }),
            radius: matches!(self.reach, Reach::Bounded { .. }),
            ramp: matches!(self.cone, Cone::Ramp { .. }),
            attenuation: self.falloff.within_radius,
        }
    }

    /// The light arriving at `point`: on × attenuation × spot × intensity.
    pub fn light(&self, point: Point) -> T::Level {
        T::level(level_bits::<T>(self.light_frac(point)))
    }

    /// The light arriving along a line: `out[t]` = [`light`](Self::light)`(start + t·step)` for
    /// every `t < out.len()`, each coordinate saturating at the point format's limits (as
    /// [`point_from_f64`](crate::point_from_f64) does). `step` is a displacement in the point
    /// format.
    ///
    /// Exactly the values of `light` point by point, in less time: a line of at most 2^15 points
    /// with steps below one world unit (an LED strip, a row of a pixel map) that stays inside the
    /// format shares one scaling of its offsets and steps them with additions.
    pub fn light_line(&self, start: Point, step: Point, out: &mut [T::Level]) {
        self.line_frac(start, step, out.len(), |t, x| {
            if let Some(o) = out.get_mut(t) {
                *o = T::level(level_bits::<T>(x));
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
        match (&self.screen, self.near.usable) {
            (Some(screen), true) => screen.line(&self.near.hi, start, step, n, |t, verdict, p| {
                f(t, self.settle(verdict, p))
            }),
            _ => (0..n).for_each(|t| f(t, self.kernel_light_frac(point_on_line(start, step, t)))),
        }
    }

    /// A light arriving `x` (Q`FRAC_BITS`) times the light's colour, as levels: what
    /// [`color`](Self::color) gives.
    #[inline(always)]
    pub(crate) fn colored(&self, x: u64) -> [T::Level; 3] {
        self.color
            .map(|c| T::level(level_bits::<T>(mul_frac::<T>(x, c))))
    }

    /// The light arriving at `point` in colour: [`light`](Self::light) × color.
    pub fn color(&self, point: Point) -> [T::Level; 3] {
        self.colored(self.light_frac(point))
    }

    /// Spot factor, attenuation and light arriving at `point`.
    pub fn evaluate(&self, point: Point) -> Sample<T::Level> {
        Sample {
            spot: self.spot(point),
            attenuation: self.attenuation(point),
            light: self.light(point),
        }
    }

    /// The spot factor at `point` (Table 4.7), whatever the radius and `on`.
    pub fn spot(&self, point: Point) -> T::Level {
        let spot = match self.locate(point, false) {
            Located::Apex => one::<T>(),
            Located::Outside => 0,
            Located::At(n) => {
                let s = dot::<T>(&n.u, &self.direction);
                if s <= 0 {
                    0
                } else {
                    self.cone.spot::<T>(&n.u, &self.direction, s)
                }
            }
        };
        T::level(level_bits::<T>(spot))
    }

    /// The attenuation factor at `point`, whatever the radius and `on`.
    pub fn attenuation(&self, point: Point) -> T::Level {
        let a = match self.locate(point, false) {
            Located::Apex => self.apex_attenuation,
            Located::Outside => 0,
            Located::At(n) => self.falloff.attenuation::<T>(&n),
        };
        T::level(level_bits::<T>(a))
    }

    /// The light arriving, in Q`FRAC_BITS`.
    fn light_frac(&self, point: Point) -> u64 {
        if self.intensity == 0 {
            return 0;
        }
        match (&self.screen, self.near.usable) {
            (Some(screen), true) => self.settle(screen.classify(point, &self.near.hi), point),
            _ => self.kernel_light_frac(point),
        }
    }

    /// The light arriving at `point` given the screen's verdict on it: the kernel only where the
    /// screen left it open.
    #[inline(always)]
    fn settle(&self, verdict: Verdict, point: Point) -> u64 {
        match verdict {
            Verdict::Dark => 0,
            Verdict::Lit => self.intensity,
            Verdict::Unknown => self.kernel_light_frac(point),
        }
    }

    /// [`light_frac`](Self::light_frac) by the kernel alone (not inlined, so that a point the
    /// screen settles pays nothing for the kernel's registers and stack).
    #[inline(never)]
    fn kernel_light_frac(&self, point: Point) -> u64 {
        let n = match self.locate(point, true) {
            Located::Apex => return mul_frac::<T>(self.apex_attenuation, self.intensity),
            Located::Outside => return 0,
            Located::At(n) => n,
        };
        let s = dot::<T>(&n.u, &self.direction);
        if s <= 0 {
            return 0;
        }
        // The cone first: it rejects more points than the radius in most scenes.
        let spot = self.cone.spot::<T>(&n.u, &self.direction, s);
        if spot == 0 || !self.reach.contains::<T>(&n) {
            return 0;
        }
        let attenuated = if self.falloff.within_radius {
            mul_frac::<T>(spot, self.falloff.attenuation::<T>(&n))
        } else {
            spot
        };
        mul_frac::<T>(attenuated, self.intensity)
    }

    /// Where `point` is: the apex, outside the radius's box (only when `boxed`, for a world-frame
    /// light), or elsewhere, normalised.
    #[inline(always)]
    fn locate(&self, point: Point, boxed: bool) -> Located {
        if let Frame::World = self.frame {
            if let Some(located) = self.near.locate(point, boxed, &self.reach, T::OPERAND_BITS) {
                return located;
            }
        }
        let (v, largest) = self.offset(point);
        if largest == 0 {
            Located::Apex
        } else if boxed && self.outside_box(largest) {
            Located::Outside
        } else {
            Located::At(self.normalised(&v, largest))
        }
    }

    /// point − location in raw units (2⁻³²), exact, and its largest component's magnitude.
    fn offset(&self, point: Point) -> ([i64; 3], u64) {
        let mut v = [0i64; 3];
        for (i, c) in v.iter_mut().enumerate() {
            *c = ((point[i].to_bits() as i64) << (RAW_BITS - 16)) - self.location[i];
        }
        (v, max_abs(&v))
    }

    /// Whether a world-frame offset has a component beyond the radius, so it is beyond it:
    /// the box test that spares such points every multiply.
    fn outside_box(&self, largest: u64) -> bool {
        match (self.frame, self.reach) {
            (Frame::World, Reach::Bounded { bound, .. }) => largest > bound,
            _ => false,
        }
    }

    /// The non-zero offset `v` in the light's frame, normalised.
    fn normalised(&self, v: &[i64; 3], largest: u64) -> Normalised {
        match self.frame {
            Frame::World => {
                let (u, exp) = normalise32(v, largest, T::OPERAND_BITS);
                Normalised { u, exp }
            }
            Frame::Local { to_local, exp } => {
                let (w, exp_world) = normalise(v, largest, 30);
                let mut l = [0i64; 3];
                for (r, out) in l.iter_mut().enumerate() {
                    *out = to_local[r][0] as i64 * w[0]
                        + to_local[r][1] as i64 * w[1]
                        + to_local[r][2] as i64 * w[2];
                }
                let (u, exp_local) = normalise(&l, max_abs(&l), T::OPERAND_BITS);
                Normalised {
                    u: narrow(&u),
                    exp: exp_world + exp_local + exp - 30,
                }
            }
        }
    }
}

/// Where a point lies, for the per-point paths.
enum Located {
    Apex,
    /// Beyond the radius by the box test.
    Outside,
    At(Normalised),
}

/// The location as `hi · 2^16 + lo` raw units (`lo` < 2^16), `hi` in the point format's units: then
/// v = (p − hi)·2^16 − lo, and while p − hi fits an i32 the offset is exact in 32-bit pieces.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Near {
    hi: [i32; 3],
    lo: [u32; 3],
    /// Whether every `hi` fits an i32 (the location lies within 2^15 world units).
    usable: bool,
}

impl Near {
    const fn new(location: &[i64; 3]) -> Near {
        let mut near = Near {
            hi: [0; 3],
            lo: [0; 3],
            usable: true,
        };
        let mut i = 0;
        while i < 3 {
            let hi = location[i] >> 16;
            near.lo[i] = (location[i] & 0xffff) as u32;
            if hi < i32::MIN as i64 || hi > i32::MAX as i64 {
                near.usable = false;
            } else {
                near.hi[i] = hi as i32;
            }
            i += 1;
        }
        near
    }

    /// The world-frame offset of `point` in 32-bit pieces, normalised to `bits` (≤ 30) as
    /// [`normalise`] would, exactly; `None` where this path does not apply (a far location, an
    /// offset beyond an i32 in point units, or one below 2^-16 world units).
    #[inline(always)]
    fn locate(&self, point: Point, boxed: bool, reach: &Reach, bits: u32) -> Option<Located> {
        if !self.usable {
            return None;
        }
        // |v_i| = e_i·2^16 + r_i with r_i < 2^16.
        let mut e = [0u32; 3];
        let mut r = [0u32; 3];
        let mut neg = [false; 3];
        for i in 0..3 {
            let d = point[i].to_bits().checked_sub(self.hi[i])?;
            let lo = self.lo[i];
            (e[i], r[i], neg[i]) = if lo == 0 {
                (d.unsigned_abs(), 0, d < 0)
            } else if d > 0 {
                (d as u32 - 1, (1 << 16) - lo, false)
            } else {
                (d.unsigned_abs(), lo, true)
            };
        }
        let largest = e[0].max(e[1]).max(e[2]);
        if largest == 0 {
            if r == [0; 3] {
                return Some(Located::Apex);
            }
            return None;
        }
        if boxed {
            if let Reach::Bounded { bound, .. } = *reach {
                // |v_i| ≥ e_i·2^16 > bound: beyond the radius (a conservative box).
                if largest as u64 > bound >> 16 {
                    return Some(Located::Outside);
                }
            }
        }
        // max|v_i| has 16 + bit_length(largest) bits.
        let exp = 16 + fixmath::bit_length(largest) as i32 - bits as i32;
        let mut u = [0i32; 3];
        for i in 0..3 {
            let m = if exp >= 16 {
                e[i] >> (exp - 16)
            } else if exp >= 0 {
                (e[i] << (16 - exp)) | (r[i] >> exp)
            } else {
                ((e[i] << 16) | r[i]) << -exp
            } as i32;
            u[i] = if neg[i] { -m } else { m };
        }
        Some(Located::At(Normalised { u, exp }))
    }
}

impl Reach {
    /// |v|² ≤ r², never excluding a point at or inside the radius.
    fn contains<T: Tier>(&self, n: &Normalised) -> bool {
        match *self {
            Reach::Unbounded => true,
            Reach::Bounded {
                r2_32, r2_32_exp, ..
            } if is_narrow::<T>() => {
                // As below, in 32 bits: n2 < 3·2^28.
                let limit = fixmath::shift_saturating32(r2_32, r2_32_exp - 2 * n.exp, u32::MAX);
                norm2_32(&n.u) <= limit
            }
            Reach::Bounded { r2, r2_exp, .. } => {
                // n2 ≤ |v|² / 4^exp, so comparing against ⌊r² / 4^exp⌋ keeps every lit point.
                let limit = fixmath::shift_saturating(r2, r2_exp - 2 * n.exp, u64::MAX);
                norm2::<T>(&n.u) <= limit
            }
        }
    }
}

impl Threshold {
    const fn new(angle: f64) -> Threshold {
        let (s, c) = math::sin_cos(angle);
        Threshold {
            cos2: q32_saturated(c * c),
            sin2: q32_saturated(s * s),
            tan2: tan2(angle),
        }
    }

    /// θ compared with this threshold's angle, from w2 = |v × d|² and s2 = (v·d)², v·d > 0.
    ///
    /// Compares w2·cos²α with s2·sin²α exactly up to the 32-bit truncation of each of w2 and s2
    /// (each keeps its own exponent, so neither loses its bits to the other).
    fn compare(&self, w2: u64, s2: u64) -> Ordering {
        let (w, w_exp) = top_bits(w2);
        let (s, s_exp) = top_bits(s2);
        let (a, b) = (
            fixmath::mul_wide(w as u32, self.cos2),
            fixmath::mul_wide(s as u32, self.sin2),
        );
        // Compare a·2^w_exp with b·2^s_exp.
        if w_exp >= s_exp {
            compare_shifted(a, b, w_exp - s_exp)
        } else {
            compare_shifted(b, a, s_exp - w_exp).reverse()
        }
    }
}

impl Tan2 {
    /// From sin²α and cos²α.
    const fn new(sin2: f64, cos2: f64) -> Tan2 {
        let (num, den, cot) = if sin2 <= cos2 {
            (sin2, cos2, false)
        } else {
            (cos2, sin2, true)
        };
        let r = num / den;
        if r <= 0.0 {
            return Tan2 {
                mant: 0,
                shift: 0,
                cot,
            };
        }
        // r in [2^e, 2^(e+1)), e ≤ 0: mant = r·2^(15 − e) in [2^15, 2^16], shift = −e − 1.
        let e = math::exponent(r);
        let shift = -e - 1;
        let mant = math::round(math::ldexp(r, 15 - e)) as u32;
        if shift < 0 {
            // r = 1 (α = π/4): mant = 2^16 with shift 0.
            Tan2 {
                mant: 1 << 16,
                shift: 0,
                cot,
            }
        } else if shift >= 32 {
            Tan2 {
                mant: 0,
                shift: 0,
                cot,
            }
        } else {
            Tan2 {
                mant,
                shift: shift as u32,
                cot,
            }
        }
    }

    /// θ < α, from w2 = |v × d|² and s2 = (v·d)² (scaled alike, each below 2^32), v·d > 0.
    #[inline(always)]
    pub(crate) fn below(&self, w2: u32, s2: u32) -> bool {
        if self.cot {
            fixmath::mul_hi16(w2, self.mant) >> self.shift < s2
        } else {
            w2 < fixmath::mul_hi16(s2, self.mant) >> self.shift
        }
    }
}

/// x in [0, 1] in Q32, rounded, saturated at 2^32 − 1.
const fn q32_saturated(x: f64) -> u32 {
    let q = math::round(math::ldexp(x, 32));
    if q > u32::MAX as i64 {
        u32::MAX
    } else {
        q as u32
    }
}

/// The 32-bit threshold for `angle` in [0, π/2].
pub(crate) const fn tan2(angle: f64) -> Tan2 {
    let (s, c) = math::sin_cos(angle);
    Tan2::new(s * s, c * c)
}

/// `x` as `(m, e)` with `m < 2^32` and x ≈ m·2^e (truncated).
fn top_bits(x: u64) -> (u64, u32) {
    let e = (64 - x.leading_zeros()).saturating_sub(32);
    (x >> e, e)
}

/// `a·2^k` compared with `b`, exactly.
fn compare_shifted(a: u64, b: u64, k: u32) -> Ordering {
    if k >= 64 || a > b >> k {
        if a == 0 {
            // 0 against b ≥ 0.
            0.cmp(&b)
        } else {
            Ordering::Greater
        }
    } else if a < b >> k {
        Ordering::Less
    } else if b & ((1 << k) - 1) != 0 {
        // Equal top parts; b has more below.
        Ordering::Less
    } else {
        Ordering::Equal
    }
}

impl Cone {
    /// The spot factor in Q`FRAC_BITS` for a point with v·d = `s` > 0.
    fn spot<T: Tier>(&self, u: &[i32; 3], d: &[i32; 3], s: i64) -> u64 {
        if is_narrow::<T>() {
            return self.spot_narrow::<T>(u, d, s as i32);
        }
        let x = (s >> T::PRODUCT_SHIFT) as u64;
        let s2 = fixmath::mul_wide(x as u32, x as u32);
        let w2 = cross_norm2::<T>(u, d);
        match *self {
            Cone::Hard { cut_off } => {
                if cut_off.compare(w2, s2) == Ordering::Less {
                    one::<T>()
                } else {
                    0
                }
            }
            Cone::Ramp {
                cut_off,
                beam_width,
                cut_off_angle,
                inverse_penumbra,
                ..
            } => {
                if cut_off.compare(w2, s2) != Ordering::Less {
                    return 0;
                }
                if beam_width.compare(w2, s2) != Ordering::Greater {
                    return one::<T>();
                }
                let angle = fixmath::atan2_first_quadrant(
                    fixmath::isqrt(w2),
                    x,
                    T::ATAN,
                    T::FRAC_BITS,
                    const { half_pi::<T>() },
                );
                let below_cut_off = (cut_off_angle - angle).max(0) as u64;
                inverse_penumbra
                    .mul_shifted(below_cut_off, 0, one::<T>())
                    .min(one::<T>())
            }
        }
    }
}

impl Cone {
    /// [`Cone::spot`] in 32-bit arithmetic, for a narrow tier: |u_i|, |d_i| ≤ 2^14, s = u·d > 0.
    #[inline(always)]
    fn spot_narrow<T: Tier>(&self, u: &[i32; 3], d: &[i32; 3], s: i32) -> u64 {
        let (w2, s2) = cone_squares(u, d, s, NARROW_SHIFT);
        let x = s as u32 >> NARROW_SHIFT;
        match *self {
            Cone::Hard { cut_off } => {
                if cut_off.tan2.below(w2, s2) {
                    one::<T>()
                } else {
                    0
                }
            }
            Cone::Ramp {
                cut_off,
                beam_width,
                cut_off_angle,
                inverse_penumbra16,
                ..
            } => {
                if !cut_off.tan2.below(w2, s2) {
                    return 0;
                }
                if beam_width.tan2.below(w2, s2) {
                    return one::<T>();
                }
                let angle = fixmath::atan2_q15(
                    w2,
                    x,
                    const { &fixmath::atan_q15(T::ATAN) },
                    const { half_pi::<T>() as i32 },
                );
                let below_cut_off = (cut_off_angle as i32 - angle).max(0) as u32;
                let Scaled16 { mant, exp } = inverse_penumbra16;
                fixmath::shift_saturating32(below_cut_off * mant, exp, one::<T>() as u32) as u64
            }
        }
    }
}

/// Attenuation sums are held in Q32 and capped where 1/sum is below a quarter of a level.
const SUM_BITS: u32 = 32;

const fn sum_cap<T: Tier>() -> u64 {
    1 << (SUM_BITS + T::LEVEL_BITS + 2)
}

/// The 32-bit kernel holds attenuation sums in Q16, capped alike.
const SUM16_BITS: u32 = 16;

const fn sum_cap16<T: Tier>() -> u32 {
    // Only a narrow tier (8-bit levels) uses it; a wider one gets a cap it never reads.
    let bits = SUM16_BITS + T::LEVEL_BITS + 2;
    if bits >= 32 {
        u32::MAX
    } else {
        1 << bits
    }
}

/// Whether tier `T` runs the 32-bit kernel: operands and directions within 2^14 in magnitude, so
/// every dot- and cross-product term is one 32-bit multiply and every sum of three fits an i32.
const fn is_narrow<T: Tier>() -> bool {
    T::OPERAND_BITS <= 14
}

/// The 32-bit kernel scales v·d and the components of v × d by 2^-13 before squaring them:
/// |v|·|d| < √3·2^28, so the sum of the squares stays below 3·2^30.
const NARROW_SHIFT: u32 = 13;

impl Falloff {
    /// 1 / max(c1 + c2·dL + c3·dL², 1) in Q`FRAC_BITS`.
    fn attenuation<T: Tier>(&self, n: &Normalised) -> u64 {
        if is_narrow::<T>() {
            return self.attenuation_narrow::<T>(n);
        }
        let Falloff { c1, c2, c3, .. } = *self;
        let cap = sum_cap::<T>();
        let n2 = norm2::<T>(&n.u);
        let mut sum = c1;
        if c2.mant != 0 {
            // dL = √n2 · 2^(exp − RAW_BITS) world units.
            let shift = n.exp - RAW_BITS + SUM_BITS as i32;
            let t = c2.mul_shifted(fixmath::isqrt(n2), shift, cap);
            sum = sum.saturating_add(t);
        }
        if c3.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); keep n2's top 32 bits.
            let j = (64 - n2.leading_zeros()).saturating_sub(32);
            let shift = j as i32 + 2 * (n.exp - RAW_BITS) + SUM_BITS as i32;
            let t = c3.mul_shifted(n2 >> j, shift, cap);
            sum = sum.saturating_add(t);
        }
        if sum <= 1 << SUM_BITS {
            one::<T>()
        } else {
            // 2^32 / sum, with sum > 2^32.
            fixmath::quotient(1 << SUM_BITS, sum.min(cap), T::FRAC_BITS)
        }
    }
}

impl Falloff {
    /// [`Falloff::attenuation`] in 32-bit arithmetic, for a narrow tier (|u_i| < 2^14).
    #[inline(always)]
    fn attenuation_narrow<T: Tier>(&self, n: &Normalised) -> u64 {
        let cap = sum_cap16::<T>();
        let n2 = norm2_32(&n.u);
        let mut sum = self.c1_16;
        if self.c2_16.mant != 0 {
            // dL = √n2 · 2^(exp − RAW_BITS) world units, √n2 ≈ y·2^-k (n2 > 0: u ≠ 0).
            let (y, k) = fixmath::sqrt32(n2);
            let shift = self.c2_16.exp + n.exp - k as i32 - RAW_BITS + SUM16_BITS as i32;
            sum = sum.saturating_add(fixmath::shift_saturating32(self.c2_16.mant * y, shift, cap));
        }
        if self.c3_16.mant != 0 {
            // dL² = n2 · 2^(2·exp − 2·RAW_BITS); mul_hi16 takes 2^16 off.
            let shift = self.c3_16.exp + 2 * (n.exp - RAW_BITS) + 16 + SUM16_BITS as i32;
            let t = fixmath::mul_hi16(n2, self.c3_16.mant);
            sum = sum.saturating_add(fixmath::shift_saturating32(t, shift, cap));
        }
        if sum <= 1 << SUM16_BITS {
            one::<T>()
        } else {
            // 2^16 / sum in Q15, with sum > 2^16.
            fixmath::recip_q15(sum.min(cap)) as u64
        }
    }
}

const fn one<T: Tier>() -> u64 {
    1 << T::FRAC_BITS
}

const fn half_pi<T: Tier>() -> i64 {
    math::round(math::ldexp(HALF_PI, T::FRAC_BITS as i32))
}

/// x in [0, 1] as Q`FRAC_BITS`, rounded.
const fn fraction<T: Tier>(x: f64) -> u64 {
    math::round(math::ldexp(x, T::FRAC_BITS as i32)) as u64
}

/// a·b for a, b in Q`FRAC_BITS` ≤ 1.
#[inline(always)]
const fn mul_frac<T: Tier>(a: u64, b: u64) -> u64 {
    if is_narrow::<T>() {
        // Both ≤ 2^15: one 32-bit product.
        ((a as u32 * b as u32) >> T::FRAC_BITS) as u64
    } else {
        // Both ≤ 2^30.
        fixmath::mul_wide(a as u32, b as u32) >> T::FRAC_BITS
    }
}

/// A Q`FRAC_BITS` factor ≤ 1 rounded to the level's bits.
const fn level_bits<T: Tier>(x: u64) -> u32 {
    let sh = T::FRAC_BITS - T::LEVEL_BITS;
    ((x + (1 << (sh - 1))) >> sh) as u32
}

#[inline(always)]
fn dot<T: Tier>(u: &[i32; 3], d: &[i32; 3]) -> i64 {
    if is_narrow::<T>() {
        dot32(u, d) as i64
    } else {
        T::mul(u[0], d[0]) + T::mul(u[1], d[1]) + T::mul(u[2], d[2])
    }
}

/// (|u × d|, u·d) with each product shifted right by `shift`, then squared: `(w2, s2)`, for
/// s = u·d > 0 and |u|·|d|·2^-`shift` below √3·2^15 (so w2 + s2 < 3·2^30).
#[inline(always)]
pub(crate) fn cone_squares(u: &[i32; 3], d: &[i32; 3], s: i32, shift: u32) -> (u32, u32) {
    let sq = |a: i32| {
        let c = a.unsigned_abs() >> shift;
        c * c
    };
    let w2 = sq(u[1] * d[2] - u[2] * d[1])
        + sq(u[2] * d[0] - u[0] * d[2])
        + sq(u[0] * d[1] - u[1] * d[0]);
    (w2, sq(s))
}

/// |u|² for |u_i| ≤ 2^15 (below 3·2^30 + 1).
#[inline(always)]
pub(crate) fn norm2_32(u: &[i32; 3]) -> u32 {
    // Each square is at most 2^30: exact in an i32, and the sum fits a u32.
    let sq = |a: i32| (a * a) as u32;
    sq(u[0]) + sq(u[1]) + sq(u[2])
}

/// u·d for |u_i| ≤ 2^15, |d_i| ≤ 2^14 and |u|·|d| < 2^31.
#[inline(always)]
pub(crate) fn dot32(u: &[i32; 3], d: &[i32; 3]) -> i32 {
    u[0] * d[0] + u[1] * d[1] + u[2] * d[2]
}

fn norm2<T: Tier>(u: &[i32; 3]) -> u64 {
    (T::mul(u[0], u[0]) + T::mul(u[1], u[1]) + T::mul(u[2], u[2])) as u64
}

/// |u × d|², each component shifted right by `PRODUCT_SHIFT` first.
fn cross_norm2<T: Tier>(u: &[i32; 3], d: &[i32; 3]) -> u64 {
    let sq = |a: i64| {
        // |a| < 3·2^(2·OPERAND_BITS): below 2^32 after the shift.
        let c = (a >> T::PRODUCT_SHIFT).unsigned_abs() as u32;
        fixmath::mul_wide(c, c)
    };
    sq(T::mul(u[1], d[2]) - T::mul(u[2], d[1]))
        + sq(T::mul(u[2], d[0]) - T::mul(u[0], d[2]))
        + sq(T::mul(u[0], d[1]) - T::mul(u[1], d[0]))
}

fn max_abs(v: &[i64; 3]) -> u64 {
    v[0].unsigned_abs()
        .max(v[1].unsigned_abs())
        .max(v[2].unsigned_abs())
}

/// Scales `v` by a power of two so that `largest` = max|v_i| > 0 lands in [2^(bits−1), 2^bits):
/// a left shift is exact, a right shift truncates magnitudes. Returns the scaled vector and the
/// exponent e with v ≈ result · 2^e.
fn normalise(v: &[i64; 3], largest: u64, bits: u32) -> ([i64; 3], i32) {
    let exp = fixmath::bit_length64(largest) as i32 - bits as i32;
    let scale = |c: i64| {
        let m = c.unsigned_abs();
        let m = if exp >= 0 { m >> exp } else { m << -exp } as i64;
        if c < 0 {
            -m
        } else {
            m
        }
    };
    ([scale(v[0]), scale(v[1]), scale(v[2])], exp)
}

/// [`normalise`] into i32 components, `bits` ≤ 30, on 32-bit halves: no 64-bit shift calls.
#[inline(always)]
fn normalise32(v: &[i64; 3], largest: u64, bits: u32) -> ([i32; 3], i32) {
    let exp = fixmath::bit_length64(largest) as i32 - bits as i32;
    let scale = |c: i64| {
        let m = c.unsigned_abs();
        // The result is below 2^bits; for exp < 0 so is m.
        let m = if exp >= 0 {
            fixmath::shr64(m, exp as u32)
        } else {
            (m as u32) << -exp
        } as i32;
        if c < 0 {
            -m
        } else {
            m
        }
    };
    ([scale(v[0]), scale(v[1]), scale(v[2])], exp)
}

/// Normalised components (below 2^30 in magnitude, so exact) as i32.
fn narrow(v: &[i64; 3]) -> [i32; 3] {
    v.map(|c| c as i32)
}

/// The light's direction in its evaluation frame, unit length in Q`OPERAND_BITS`.
const fn aim<T: Tier>(frame: &Frame, ancestors: &Affine, direction: [f32; 3]) -> [i32; 3] {
    aim_bits(frame, ancestors, direction, T::OPERAND_BITS)
}

/// The light's direction in its evaluation frame, unit length in Q`bits`.
const fn aim_bits(frame: &Frame, ancestors: &Affine, direction: [f32; 3], bits: u32) -> [i32; 3] {
    let d = math::widen(direction);
    let d = match frame {
        Frame::World => ancestors.apply_linear(d),
        Frame::Local { .. } => d,
    };
    let d = math::normalize(d);
    let scale = bits as i32;
    [
        math::round(math::ldexp(d[0], scale)) as i32,
        math::round(math::ldexp(d[1], scale)) as i32,
        math::round(math::ldexp(d[2], scale)) as i32,
    ]
}

/// What every tier and backend checks and computes first when compiling: the light's fields, the
/// shape of its ancestor transform and its world location in raw units (2⁻³²), in that order.
pub(crate) const fn placement(
    light: &SpotLight,
    ancestors: &Affine,
) -> Result<(Shape, [i64; 3]), CompileError> {
    if let Err(e) = light.validate() {
        return Err(CompileError::Light(e));
    }
    let shape = match ancestors.shape() {
        Ok(shape) => shape,
        Err(e) => return Err(CompileError::Transform(e)),
    };
    match world_location(ancestors, light.location) {
        Ok(location) => Ok((shape, location)),
        Err(e) => Err(e),
    }
}

/// The light's world location in raw units (2⁻³²).
pub(crate) const fn world_location(
    ancestors: &Affine,
    location: [f32; 3],
) -> Result<[i64; 3], CompileError> {
    let w = ancestors.apply(math::widen(location));
    let mut raw = [0i64; 3];
    let mut i = 0;
    while i < 3 {
        if w[i].is_nan() || w[i].abs() > LOCATION_LIMIT {
            return Err(CompileError::LocationOutOfRange {
                component: i as u8,
                value: w[i],
            });
        }
        raw[i] = math::round(math::ldexp(w[i], RAW_BITS));
        i += 1;
    }
    Ok(raw)
}

/// The inverse linear part with a shared exponent: entries in Q30 relative to 2^exp.
const fn local_frame(inverse: [[f64; 3]; 3]) -> Frame {
    let mut largest = 0.0f64;
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            largest = largest.max(inverse[r][c].abs());
            c += 1;
        }
        r += 1;
    }
    // 2^exp > every entry, so every scaled entry is below 2^30.
    let exp = math::exponent(largest) + 1;
    let mut to_local = [[0i32; 3]; 3];
    let mut r = 0;
    while r < 3 {
        let mut c = 0;
        while c < 3 {
            to_local[r][c] = math::round(math::ldexp(inverse[r][c], 30 - exp)) as i32;
            c += 1;
        }
        r += 1;
    }
    Frame::Local { to_local, exp }
}

/// Offsets of 2^63 raw units cannot occur (|location| ≤ 2^30, |point| < 2^15 world units).
const UNBOUNDED_RAW: f64 = 9223372036854775808.0;

const fn reach(radius: f64) -> Reach {
    let raw = math::ldexp(radius, RAW_BITS);
    if raw >= UNBOUNDED_RAW {
        return Reach::Unbounded;
    }
    // raw² (exact in f64 when radius is an f32) rounded up to 62 bits and an exponent.
    let squared = raw * raw;
    let r2_exp = if squared >= 4611686018427387904.0 {
        math::exponent(squared) - 61
    } else {
        0
    };
    let r2 = math::ceil(math::ldexp(squared, -r2_exp)) as u64;
    // The top 32 bits of r2, rounded up.
    let j = (64 - r2.leading_zeros()).saturating_sub(32);
    let mut r2_32 = r2 >> j;
    let mut r2_32_exp = r2_exp + j as i32;
    if r2_32 << j != r2 {
        r2_32 += 1;
    }
    if r2_32 >> 32 != 0 {
        r2_32 >>= 1;
        r2_32_exp += 1;
    }
    Reach::Bounded {
        bound: math::ceil(raw) as u64,
        r2,
        r2_exp,
        r2_32: r2_32 as u32,
        r2_32_exp,
    }
}

/// The cone for beamWidth `beam` and cutOffAngle `cut_off`, both already at most π/2.
const fn cone<T: Tier>(beam: f64, cut_off: f64) -> Cone {
    // A penumbra narrower than half the angle tolerance is a hard edge within the contract.
    if cut_off - beam <= T::CONTRACT.angle / 2.0 {
        return Cone::Hard {
            cut_off: Threshold::new(cut_off),
        };
    }
    Cone::Ramp {
        cut_off: Threshold::new(cut_off),
        beam_width: Threshold::new(beam),
        cut_off_angle: math::round(math::ldexp(cut_off, T::FRAC_BITS as i32)),
        inverse_penumbra: Scaled::from_f64(1.0 / (cut_off - beam)),
        inverse_penumbra16: Scaled16::from_scaled(Scaled::from_f64(1.0 / (cut_off - beam))),
    }
}

const fn falloff<T: Tier>(c1: f64, c2: f64, c3: f64, radius: f64) -> Falloff {
    let cap = sum_cap::<T>();
    let c1_sum = math::ldexp(c1, SUM_BITS as i32);
    let cap16 = sum_cap16::<T>();
    let c1_16 = math::ldexp(c1, SUM16_BITS as i32);
    Falloff {
        c1: if c1_sum >= cap as f64 {
            cap
        } else {
            c1_sum as u64
        },
        c2: Scaled::from_f64(c2),
        c3: Scaled::from_f64(c3),
        c1_16: if c1_16 >= cap16 as f64 {
            cap16
        } else {
            math::round(c1_16) as u32
        },
        c2_16: Scaled16::from_scaled(Scaled::from_f64(c2)),
        c3_16: Scaled16::from_scaled(Scaled::from_f64(c3)),
        // Monotone in dL, so the largest sum inside the radius is at the radius.
        within_radius: c1 + c2 * radius + c3 * radius * radius > 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{fast::Fast, format, precise::Precise};
    use core::f64::consts::PI;
    use proptest::prelude::*;

    /// A light whose cone, radius and attenuation put every threshold of the screen in play.
    fn light() -> impl Strategy<Value = SpotLight> {
        (
            (1e-3f64.ln()..HALF_PI.ln()).prop_map(f64::exp),
            0.0..1.2f64,
            prop::array::uniform3(-200.0..200.0f32),
            prop::array::uniform3(-1.0..1.0f32),
            prop_oneof![
                (0.1f64.ln()..1e4f64.ln()).prop_map(|r| r.exp() as f32),
                Just(1e30)
            ],
            prop_oneof![
                Just([1.0, 0.0, 0.0]),
                Just([0.0, 0.0, 0.0]),
                Just([1.0, 0.1, 0.01])
            ],
        )
            .prop_map(
                |(cut, beam, location, direction, radius, attenuation)| SpotLight {
                    cut_off_angle: cut as f32,
                    beam_width: (beam * cut) as f32,
                    location,
                    direction,
                    radius,
                    attenuation,
                    ..SpotLight::VRML97
                },
            )
            .prop_filter("a valid light", |l| l.validate().is_ok())
    }

    /// A point within twice the screen's margin of one of `light`'s thresholds (or anywhere).
    fn point(light: SpotLight) -> impl Strategy<Value = Point> {
        let (cut, beam) = (light.cut_off_angle as f64, light.beam_width as f64);
        let radius = (light.radius as f64).min(3e4);
        let m = 2.0 * screen::MARGIN;
        (
            prop_oneof![
                0.0..PI,
                (cut - m).max(0.0)..cut + m,
                (beam - m).max(0.0)..beam + m,
            ],
            0.0..2.0 * PI,
            prop_oneof![
                (1e-3f64.ln()..(2.0 * radius).ln()).prop_map(f64::exp),
                radius * (1.0 - m)..radius * (1.0 + m),
            ],
        )
            .prop_map(move |(theta, phi, dist)| {
                let d = math::normalize(math::widen(light.direction));
                // Two unit vectors normal to d.
                let a = if d[0].abs() < 0.9 {
                    [1.0, 0.0, 0.0]
                } else {
                    [0.0, 1.0, 0.0]
                };
                let e1 = math::normalize([
                    a[1] * d[2] - a[2] * d[1],
                    a[2] * d[0] - a[0] * d[2],
                    a[0] * d[1] - a[1] * d[0],
                ]);
                let e2 = [
                    d[1] * e1[2] - d[2] * e1[1],
                    d[2] * e1[0] - d[0] * e1[2],
                    d[0] * e1[1] - d[1] * e1[0],
                ];
                let mut p = [0.0; 3];
                for i in 0..3 {
                    let across = phi.cos() * e1[i] + phi.sin() * e2[i];
                    p[i] = light.location[i] as f64
                        + dist * (theta.cos() * d[i] + theta.sin() * across);
                }
                format::point_from_f64(p)
            })
    }

    /// The screen settles a point only where the kernel gives the same value.
    fn screened_equals_kernel<T: Tier>(light: &SpotLight, p: Point) -> Result<(), TestCaseError> {
        let compiled = Light::<T>::compile(light).expect("a valid light compiles");
        prop_assert_eq!(compiled.light_frac(p), compiled.kernel_light_frac(p));
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        #[test]
        fn fast_screen_equals_kernel((light, p) in light().prop_flat_map(|l| (Just(l), point(l)))) {
            screened_equals_kernel::<Fast>(&light, p)?;
        }

        #[test]
        fn precise_screen_equals_kernel((light, p) in light().prop_flat_map(|l| (Just(l), point(l)))) {
            screened_equals_kernel::<Precise>(&light, p)?;
        }
    }
}
