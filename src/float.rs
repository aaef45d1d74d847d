//! Float backends for parts with an FPU (Cortex-M4F and up): the same lights, evaluated in `f32`.
//!
//! [`Light<M>`] compiles like the fixed tiers (validation, ancestor transforms, folding a uniform
//! scale into the light) and evaluates each point in `f32` with the square root and arctangent of
//! its [`FloatMath`] `M`:
//!
//! - [`Libm`] (`libm::sqrtf`, `libm::atan2f`, within an ulp or two): contract [`LIBM`];
//! - [`Micromath`] (micromath's approximations: `atan2` off by up to 0.002 rad, `sqrt` by a few
//!   per cent): contract [`MICROMATH`], whose distance tolerance is that square root's error.
//!
//! The point is the tiers' [`Point`]; its offset from the apex is taken exactly in integers and
//! rounded once to `f32`, so points far from the origin lose nothing. The angle is
//! atan2(|v × d|, v·d), accurate at small angles where acos(v·d / |v|) loses half its digits. A
//! hard cone needs neither arctangent nor square root (|v × d|²·cos²α against (v·d)²·sin²α
//! decides it), and a light whose attenuation cannot exceed 1 inside its radius needs no distance.

use crate::contract::Contract;
use crate::light::{check_direction, check_location};
use crate::math;
use crate::placement::{self, placement, q62_inverse, world_location, CompileError};
use crate::transform::{Affine, Shape};
use crate::{Point, SpotLight};
use core::marker::PhantomData;

/// The square root and four-quadrant arctangent a float backend uses.
pub trait FloatMath: Copy + core::fmt::Debug + PartialEq + private::Sealed {
    /// The backend's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// The backend's accuracy contract.
    const CONTRACT: Contract;
    /// √x for x ≥ 0.
    fn sqrt(x: f32) -> f32;
    /// atan2(y, x) for y ≥ 0, x > 0, in [0, π/2].
    fn atan2(y: f32, x: f32) -> f32;
}

mod private {
    pub trait Sealed {}
    impl Sealed for super::Libm {}
    #[cfg(feature = "micromath")]
    impl Sealed for super::Micromath {}
}

/// `f32` with `libm`'s correctly rounded (or nearly) square root and arctangent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Libm;

/// `f32` with micromath's fast approximations (feature `micromath`).
#[cfg(feature = "micromath")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Micromath;

/// The `f32` + libm backend's contract: output within 2⁻²⁰ of the exact value at a point within
/// 2⁻²⁰ rad in angle, 2⁻²⁰ relative in distance and 2⁻¹⁶ in position.
pub const LIBM: Contract = Contract {
    output_step: 1.0 / 1048576.0,
    angle: 1.0 / 1048576.0,
    distance: 1.0 / 1048576.0,
    position: crate::POINT_RESOLUTION,
};

/// The micromath backend's contract: output within 2⁻²⁰ of the exact value at a point within
/// 0.035 rad in angle (micromath's atan2, 0.002, and its square root's 6 % in |v × d|, up to
/// 0.03 at 45°), 7 % relative in distance (its square root) and 2⁻¹⁶ in position.
#[cfg(feature = "micromath")]
pub const MICROMATH: Contract = Contract {
    output_step: 1.0 / 1048576.0,
    angle: 0.035,
    distance: 0.07,
    position: crate::POINT_RESOLUTION,
};

impl FloatMath for Libm {
    const NAME: &'static str = "libm";
    const CONTRACT: Contract = LIBM;

    fn sqrt(x: f32) -> f32 {
        libm::sqrtf(x)
    }

    fn atan2(y: f32, x: f32) -> f32 {
        libm::atan2f(y, x)
    }
}

#[cfg(feature = "micromath")]
impl FloatMath for Micromath {
    const NAME: &'static str = "micromath";
    const CONTRACT: Contract = MICROMATH;

    fn sqrt(x: f32) -> f32 {
        micromath::F32Ext::sqrt(x)
    }

    fn atan2(y: f32, x: f32) -> f32 {
        micromath::F32Ext::atan2(y, x)
    }
}

/// A light compiled for a float backend: the `f32` + libm one is [`LibmLight`], micromath's
/// [`MicromathLight`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light<M: FloatMath> {
    ancestors: Affine,
    /// The inverse linear part in Q62 relative to its largest entry, when the light is evaluated
    /// in its local frame (integer, as the tiers keep it: f32 entries and products would lose
    /// the transform's condition number times 2⁻²⁴ in the angle).
    to_local: Option<[[i64; 3]; 3]>,
    /// The apex in 2⁻³² world units.
    location: [i64; 3],
    /// The unit axis in the evaluation frame.
    direction: [f32; 3],
    /// radius² (rounded up), or infinity.
    radius2: f32,
    cut_off: Edge,
    /// The ramp (beamWidth, 1 / (beamWidth − cutOffAngle)), if the cone has one.
    ramp: Option<(Edge, f32)>,
    attenuation: [f32; 3],
    /// Whether the attenuation can be below 1 inside the radius.
    attenuates: bool,
    /// on × intensity (0 when off).
    intensity: f32,
    color: [f32; 3],
    math: PhantomData<M>,
}

/// The `f32` + libm backend's light.
pub type LibmLight = Light<Libm>;

/// The micromath backend's light (feature `micromath`).
#[cfg(feature = "micromath")]
pub type MicromathLight = Light<Micromath>;

/// The backend, not the light's internals.
#[cfg(feature = "defmt")]
impl<M: FloatMath> defmt::Format for Light<M> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "float::Light<{=str}>", M::NAME)
    }
}

/// An angle of the cone with its squared cosine and sine.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Edge {
    angle: f32,
    cos2: f32,
    sin2: f32,
}

impl Edge {
    const fn new(angle: f64) -> Edge {
        let (s, c) = math::sin_cos(angle);
        Edge {
            angle: angle as f32,
            cos2: (c * c) as f32,
            sin2: (s * s) as f32,
        }
    }

    /// θ against this angle, from w2 = |v × d|² and s2 = (v·d)², v·d > 0: the sign of
    /// tan²θ − tan²α, without a square root or an arctangent.
    fn compare(&self, w2: f32, s2: f32) -> core::cmp::Ordering {
        (w2 * self.cos2).total_cmp(&(s2 * self.sin2))
    }
}

impl<M: FloatMath> Light<M> {
    /// Compiles `light` in world coordinates.
    pub const fn compile(light: &SpotLight) -> Result<Self, CompileError> {
        Self::compile_placed(light, &Affine::IDENTITY)
    }

    /// Compiles `light` placed by `ancestors`, as [`crate::Light::compile_placed`] does; a
    /// `const fn` too, so a light known at build time can be baked into flash.
    pub const fn compile_placed(
        light: &SpotLight,
        ancestors: &Affine,
    ) -> Result<Self, CompileError> {
        let (shape, location) = match placement(light, ancestors) {
            Ok(placed) => placed,
            Err(e) => return Err(e),
        };
        // s: how much longer a length is in the evaluation frame than in the light's own. The
        // world frame under a uniform scale; otherwise the local frame, through the inverse
        // scaled by a power of two so that its entries fit f32 whatever the transform's scale.
        let (to_local, s) = match shape {
            Shape::Uniform(s) => (None, s),
            Shape::General(inverse) => {
                let (m, exp) = q62_inverse(inverse);
                (Some(m), math::ldexp(1.0, -exp))
            }
        };
        let [c1, c2, c3] = math::widen(light.attenuation);
        let (c2, c3, radius) = (c2 / s, c3 / (s * s), light.radius as f64 * s);
        // The floor is libm's: f32's own resolution of an angle at the axis is 6e-8 rad.
        let (beam, cut_off) = light.evaluated_angles(LIBM.angle / 2.0);
        let ramp = if beam < cut_off {
            Some((Edge::new(beam), (1.0 / (beam - cut_off)) as f32))
        } else {
            None
        };
        let intensity = if light.on { light.intensity } else { 0.0 };
        Ok(Light {
            ancestors: *ancestors,
            to_local,
            location,
            direction: aim(&to_local, ancestors, light.direction),
            // Rounded up past the error of |v|² in f32 (a few ulps), so that no point at or
            // inside the radius is dropped: the spec's radius is inclusive.
            radius2: (radius * radius * (1.0 + 1.0 / 1048576.0)) as f32,
            cut_off: Edge::new(cut_off),
            ramp,
            attenuation: [finite(c1), finite(c2), finite(c3)],
            attenuates: c1 + c2 * radius + c3 * radius * radius > 1.0,
            intensity,
            color: light.color,
            math: PhantomData,
        })
    }

    /// Re-aims the light: a new `direction` in its local frame; nothing else is recomputed.
    pub fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError> {
        check_direction(direction)?;
        self.direction = aim(&self.to_local, &self.ancestors, direction);
        Ok(())
    }

    /// Moves the light: a new `location` in its local frame; nothing else is recomputed.
    pub fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError> {
        check_location(location)?;
        self.location = world_location(&self.ancestors, location)?;
        Ok(())
    }

    /// The light arriving at `point`: on × attenuation × spot × intensity, in [0, 1].
    pub fn at(&self, point: Point) -> f32 {
        if self.intensity == 0.0 {
            return 0.0;
        }
        let v = self.offset(point);
        let d2 = dot(v, v);
        if d2 > self.radius2 {
            return 0.0;
        }
        let spot = self.spot_of(v, d2);
        if spot == 0.0 {
            return 0.0;
        }
        let attenuation = if self.attenuates {
            self.attenuation_of(d2)
        } else {
            1.0
        };
        spot * attenuation * self.intensity
    }

    /// The light arriving at `point` in colour: [`at`](Self::at) × color.
    pub fn color(&self, point: Point) -> [f32; 3] {
        let arriving = self.at(point);
        self.color.map(|c| arriving * c)
    }

    /// The spot factor at `point`, in [0, 1].
    pub fn spot(&self, point: Point) -> f32 {
        let v = self.offset(point);
        self.spot_of(v, dot(v, v))
    }

    /// The attenuation factor 1 / max(c1 + c2·dL + c3·dL², 1) at `point` (ignoring the radius).
    pub fn attenuation(&self, point: Point) -> f32 {
        let v = self.offset(point);
        self.attenuation_of(dot(v, v))
    }

    /// point − location in the light's frame: exact in integers, rounded once per component
    /// (in the local frame, after an exact map by the Q62 inverse in 128-bit arithmetic).
    fn offset(&self, point: Point) -> [f32; 3] {
        let mut raw = [0i64; 3];
        for (i, r) in raw.iter_mut().enumerate() {
            *r = ((point[i].to_bits() as i64) << 16) - self.location[i];
        }
        match &self.to_local {
            None => raw.map(|r| to_f32(r, -32)),
            Some(m) => local_offset(m, &raw),
        }
    }

    fn spot_of(&self, v: [f32; 3], d2: f32) -> f32 {
        if d2 == 0.0 {
            // The apex: θ = 0.
            return 1.0;
        }
        // The angle does not depend on |v|: scaling v by a power of two first makes every
        // product below the same for every point on a ray, underflow included.
        let u = scaled(v);
        let s = dot(u, self.direction);
        if s <= 0.0 {
            return 0.0;
        }
        let (w2, s2) = (norm2(cross(u, self.direction)), s * s);
        // Table 4.7's order: θ ≥ cutOffAngle, then θ ≤ beamWidth, then the ramp.
        if self.cut_off.compare(w2, s2).is_ge() {
            return 0.0;
        }
        match self.ramp {
            Some((beam, inverse_penumbra)) if beam.compare(w2, s2).is_gt() => {
                let theta = M::atan2(M::sqrt(w2), s);
                ((theta - self.cut_off.angle) * inverse_penumbra).clamp(0.0, 1.0)
            }
            _ => 1.0,
        }
    }

    fn attenuation_of(&self, d2: f32) -> f32 {
        let [c1, c2, c3] = self.attenuation;
        let sum = c1 + c2 * M::sqrt(d2) + c3 * d2;
        if sum > 1.0 {
            1.0 / sum
        } else {
            1.0
        }
    }
}

/// The unit axis in the evaluation frame: `direction` through the linear part (world frame) or
/// as it is (local frame).
const fn aim(
    to_local: &Option<[[i64; 3]; 3]>,
    ancestors: &Affine,
    direction: [f32; 3],
) -> [f32; 3] {
    let u = placement::axis(ancestors, direction, to_local.is_none());
    [u[0] as f32, u[1] as f32, u[2] as f32]
}

/// x·2^e as f32, correctly rounded (so that doubling x doubles the result exactly), for
/// −95 ≤ e ≤ −29: the magnitude's top 32 bits with a sticky bit, converted once.
fn to_f32(x: i64, e: i32) -> f32 {
    let m = x.unsigned_abs();
    if m == 0 {
        return 0.0;
    }
    let lz = m.leading_zeros();
    let n = m << lz;
    let top = (n >> 32) as u32 | (n as u32 != 0) as u32;
    // 2^(32 − lz + e), within f32's normal range for the e above.
    let scale = f32::from_bits(((127 + 32 - lz as i32 + e) as u32) << 23);
    let magnitude = top as f32 * scale;
    if x < 0 {
        -magnitude
    } else {
        magnitude
    }
}

/// The offset `raw` (2⁻³² world units) in the evaluation frame of a light under a non-uniform
/// scale, inverse · raw · 2^-exp in world units, that is m · raw · 2^(−62 − 32): mapped exactly,
/// rounded once per component. Out of line and cold, as the tiers' local frame is.
#[cold]
#[inline(never)]
fn local_offset(m: &[[i64; 3]; 3], raw: &[i64; 3]) -> [f32; 3] {
    let l = placement::map(m, raw);
    [
        to_f32_wide(l[0], -placement::MAP_BITS - 32),
        to_f32_wide(l[1], -placement::MAP_BITS - 32),
        to_f32_wide(l[2], -placement::MAP_BITS - 32),
    ]
}

/// x·2^e as f32, correctly rounded, for |x| < 2^127 and −94 ≤ e ≤ −29: [`to_f32`] of the
/// magnitude's top 63 bits with a sticky bit (on 64-bit halves: no 128-bit shift calls). One
/// copy, not inlined three times.
#[inline(never)]
fn to_f32_wide(x: i128, e: i32) -> f32 {
    let m = x.unsigned_abs();
    let (hi, lo) = ((m >> 64) as u64, m as u64);
    // The bit length less 63, when above 63: in 1..=64.
    let shift = if hi != 0 {
        65 - hi.leading_zeros()
    } else {
        (lo >> 63) as u32
    };
    let kept = match shift {
        0 => lo,
        64 => hi | (lo != 0) as u64,
        _ => (hi << (64 - shift)) | (lo >> shift) | (lo << (64 - shift) != 0) as u64,
    };
    let magnitude = to_f32(kept as i64, e + shift as i32);
    if x < 0 {
        -magnitude
    } else {
        magnitude
    }
}

/// `v` times the power of two that brings its largest component into [1, 2) (exact).
fn scaled(v: [f32; 3]) -> [f32; 3] {
    let largest = v[0].abs().max(v[1].abs()).max(v[2].abs());
    // The biased exponent e of `largest`; 2^(127 − (e − 127)) has biased exponent 254 − e.
    let e = largest.to_bits() >> 23;
    let k = f32::from_bits(254u32.saturating_sub(e).max(1) << 23);
    v.map(|x| x * k)
}

/// `x` as f32, saturated at ±f32::MAX (an infinite coefficient would make 0·∞ at the apex).
const fn finite(x: f64) -> f32 {
    (x as f32).clamp(-f32::MAX, f32::MAX)
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm2(a: [f32; 3]) -> f32 {
    dot(a, a)
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wide_conversion_is_correctly_rounded() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        for k in 0..20_000u32 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // Magnitudes of every length up to 127 bits, ties and sticky bits included.
            let m = ((x as u128) << 64 | x.rotate_left(k) as u128) >> (1 + k % 127);
            let m = if k % 5 == 0 {
                m & !((1 << (k % 90)) - 1)
            } else {
                m
            } as i128;
            for v in [m, -m] {
                for e in [-94, -62, -29] {
                    let expected = v as f32 * f32::from_bits(((127 + e) as u32) << 23);
                    assert_eq!(to_f32_wide(v, e), expected, "{v} · 2^{e}");
                }
            }
        }
    }
}
