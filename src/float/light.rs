//! A light compiled for a float backend, and its per-point evaluation.

use super::backend::FloatMath;
#[cfg(feature = "micromath")]
use super::backend::Micromath;
use super::backend::{Libm, LIBM};
use super::vector::{cross, dot, finite, local_offset, norm2, to_f32};
use crate::light::{check_direction, check_location};
use crate::math;
use crate::placement::{self, placement, q62_inverse, world_location, CompileError};
use crate::transform::{Affine, Shape};
use crate::{Point, SpotLight};
use core::f32::consts::FRAC_PI_2;
use core::marker::PhantomData;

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
    /// The apex split for the short path: its 2⁻¹⁶ grid point below (floor) and what is left,
    /// in world units (exact: 16 bits).
    grid: [i32; 3],
    fraction: [f32; 3],
    /// Whether the short path applies (world frame, grid point within ±2³⁰).
    near: bool,
    /// The unit axis in the evaluation frame.
    direction: [f32; 3],
    /// radius² (rounded up), or −1 when the light gives nothing (off or of intensity 0).
    reach2: f32,
    /// |v|² above which `at` leaves the short path: reach2 when that bounds it ([`SHORT2`] at
    /// most), else [`SHORT2`], or −1 (every point) when the short path does not apply.
    bound2: f32,
    /// Whether |v|² > bound2 means the point is beyond the radius (a radius within the short
    /// path's reach: farther points get 0 without the exact path).
    bounded: bool,
    /// (v·d)² ≤ |v|²·`dark_below` puts a point outside the cone: cos² cutOffAngle, less the
    /// margin when the tangent form decides what is near the edge.
    dark_below: f32,
    /// (v·d)² ≥ |v|²·`lit_above` puts a point inside beamWidth (or inside a hard cone).
    lit_above: f32,
    /// Whether the points between the two tests are decided in the tangent form (or are all in
    /// the ramp).
    tangent: bool,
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

/// Where a point is in the cone.
enum Cone {
    /// θ ≥ cutOffAngle (or behind the light).
    Dark,
    /// θ ≤ beamWidth (or inside a hard cone; the apex).
    Lit,
    /// In the ramp: the spot factor and 1/|v|.
    Ramp(f32, f32),
}

/// An angle of the cone with its squared cosine and sine.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Edge {
    angle: f32,
    cos2: f64,
    cos2_f32: f32,
    sin2: f32,
}

impl Edge {
    const fn new(angle: f64) -> Edge {
        let (s, c) = math::sin_cos(angle);
        Edge {
            angle: angle as f32,
            cos2: c * c,
            cos2_f32: (c * c) as f32,
            sin2: (s * s) as f32,
        }
    }

    /// θ ≥ this angle, from w2 = |v × d|² and s2 = (v·d)², v·d > 0: tan²θ ≥ tan²α, without a
    /// square root or an arctangent (neither side is ever NaN).
    #[inline(always)]
    fn reached(&self, w2: f32, s2: f32) -> bool {
        w2 * self.cos2_f32 >= s2 * self.sin2
    }

    /// θ > this angle: tan²θ > tan²α.
    #[inline(always)]
    fn passed(&self, w2: f32, s2: f32) -> bool {
        w2 * self.cos2_f32 > s2 * self.sin2
    }
}

/// The cosine-square tests' margin, relative to cos²: far above their rounding error (13 ulps
/// of |v|²: the dot product, its square, |v|² and the product with cos²).
const MARGIN: f64 = 1.0 / 262144.0;

/// The cutOffAngle from which a backend with [`FloatMath::WIDE_CONES_BY_COSINE`] decides the
/// cone by cosine squares alone.
const WIDE: f64 = 1.0 / 64.0;

/// The short offset path's reach in |v|²: below it every component is within 256 world units
/// of the apex's grid point, where the path is exact (see `Light::short_offset`).
const SHORT2: f32 = 65535.0;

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
        // The floor is libm's: f32's own resolution of an angle at the axis is 6e-8 rad. A
        // beamWidth below it starts the ramp there (within the contract's angle, as the floored
        // cutOffAngle is), so the beam test never rests on a |v × d|² below f32's normal range,
        // where underflow would light a point and not the one twice as far along its ray.
        let floor = LIBM.angle / 2.0;
        let (beam, cut_off) = light.evaluated_angles(floor);
        let beam = beam.max(floor);
        let ramp = if beam < cut_off {
            Some((Edge::new(beam), (1.0 / (beam - cut_off)) as f32))
        } else {
            None
        };
        let cut = Edge::new(cut_off);
        let lit = match &ramp {
            Some((beam, _)) => beam.cos2,
            None => cut.cos2,
        };
        let tangent = !(M::WIDE_CONES_BY_COSINE && cut_off >= WIDE);
        let margin = if tangent { MARGIN } else { 0.0 };
        let intensity = if light.on { light.intensity } else { 0.0 };
        let (grid, fraction, near) = split(&to_local, &location);
        // Rounded up past the error of |v|² in f32 (a few ulps), so that no point at or inside
        // the radius is dropped: the spec's radius is inclusive.
        let reach2 = if intensity > 0.0 {
            (radius * radius * (1.0 + 1.0 / 1048576.0)) as f32
        } else {
            -1.0
        };
        let (bound2, bounded) = bounds(near, reach2);
        Ok(Light {
            ancestors: *ancestors,
            to_local,
            location,
            grid,
            fraction,
            near,
            direction: aim(&to_local, ancestors, light.direction),
            reach2,
            bound2,
            bounded,
            dark_below: (cut.cos2 * (1.0 - margin)) as f32,
            lit_above: (lit * (1.0 + margin)) as f32,
            tangent,
            cut_off: cut,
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
        (self.grid, self.fraction, self.near) = split(&self.to_local, &self.location);
        (self.bound2, self.bounded) = bounds(self.near, self.reach2);
        Ok(())
    }

    /// The light arriving at `point`: on × attenuation × spot × intensity, in [0, 1].
    pub fn at(&self, point: Point) -> f32 {
        let v = self.short_offset(point);
        let d2 = dot(v, v);
        if d2 > self.bound2 {
            // Beyond the radius, or (rarely) beyond the short path's reach: see `bounds`.
            return if self.bounded {
                0.0
            } else {
                self.at_far(point)
            };
        }
        self.at_offset(v, d2)
    }

    /// `at` for a point the short path may not give exactly: by the exact offset. Cold.
    #[cold]
    #[inline(never)]
    fn at_far(&self, point: Point) -> f32 {
        let v = self.offset_exact(point);
        let d2 = dot(v, v);
        if d2 > self.reach2 {
            return 0.0;
        }
        self.at_offset(v, d2)
    }

    /// The light at the offset `v`, |v|² = `d2` ≤ radius².
    #[inline(always)]
    fn at_offset(&self, v: [f32; 3], d2: f32) -> f32 {
        let (spot, inverse) = match self.cone(v, d2) {
            Cone::Dark => return 0.0,
            Cone::Lit => (1.0, None),
            // A ramp value clamped to 0 gives 0 below too: no test.
            Cone::Ramp(spot, inverse) => (spot, Some(inverse)),
        };
        let attenuation = if self.attenuates {
            self.attenuation_of(d2, inverse)
        } else {
            1.0
        };
        // An intensity above 1 (X3D 4) saturates at full output: by a comparison, as `min`
        // calls fminf on an FPU without VMINNM (the product is never NaN).
        let arriving = spot * attenuation * self.intensity;
        if arriving < 1.0 {
            arriving
        } else {
            1.0
        }
    }

    /// The light arriving at `point` in colour: [`at`](Self::at) × color.
    pub fn color(&self, point: Point) -> [f32; 3] {
        let arriving = self.at(point);
        self.color.map(|c| arriving * c)
    }

    /// The spot factor at `point`, in [0, 1].
    pub fn spot(&self, point: Point) -> f32 {
        let v = self.offset(point);
        match self.cone(v, dot(v, v)) {
            Cone::Dark => 0.0,
            Cone::Lit => 1.0,
            Cone::Ramp(spot, _) => spot,
        }
    }

    /// The attenuation factor 1 / max(c1 + c2·dL + c3·dL², 1) at `point` (ignoring the radius).
    pub fn attenuation(&self, point: Point) -> f32 {
        let v = self.offset(point);
        self.attenuation_of(dot(v, v), None)
    }

    /// point − location in the light's frame, exact in integers and rounded once per component:
    /// by the short path when it is exact, else [`Light::offset_exact`].
    fn offset(&self, point: Point) -> [f32; 3] {
        if self.near {
            let v = self.short_offset(point);
            if dot(v, v) <= SHORT2 {
                return v;
            }
        }
        self.offset_exact(point)
    }

    /// The short path: d = point − grid point in 2⁻¹⁶ units (wrapping), d·2⁻¹⁶ − fraction. For
    /// |d| < 2²⁴ both terms are exact in `f32` and the difference is the one rounding. A larger
    /// |d| gives a component of at least 256 − 2⁻¹⁶ in magnitude, and with |grid| ≤ 2³⁰ an
    /// overflow lands beyond ±2³⁰: either way |v|² > [`SHORT2`], which is how the callers
    /// know the result is exact.
    #[inline(always)]
    fn short_offset(&self, point: Point) -> [f32; 3] {
        [0, 1, 2].map(|i| {
            let d = point[i].to_bits().wrapping_sub(self.grid[i]);
            d as f32 * (1.0 / 65536.0) - self.fraction[i]
        })
    }

    /// The exact offset: 2⁻³²-unit integers rounded once per component (in the local frame,
    /// after an exact map by the Q62 inverse in 128-bit arithmetic). Out of line and cold.
    #[cold]
    #[inline(never)]
    fn offset_exact(&self, point: Point) -> [f32; 3] {
        let mut raw = [0i64; 3];
        for (i, r) in raw.iter_mut().enumerate() {
            *r = ((point[i].to_bits() as i64) << 16) - self.location[i];
        }
        match &self.to_local {
            None => raw.map(|r| to_f32(r, -32)),
            Some(m) => local_offset(m, &raw),
        }
    }

    /// Where the offset `v` (|v|² = `d2`) is in the cone.
    #[inline(always)]
    fn cone(&self, v: [f32; 3], d2: f32) -> Cone {
        let s = dot(v, self.direction);
        // Table 4.7's order: θ ≥ cutOffAngle, then θ ≤ beamWidth, then the ramp. s·|s| is
        // negative behind the light, so one test covers it. The apex (v = 0, 0 < 0 false) falls
        // to the second test (0 ≥ 0): θ = 0.
        let s2 = s * s;
        if s * s.abs() < d2 * self.dark_below {
            return Cone::Dark;
        }
        if s2 >= d2 * self.lit_above {
            return Cone::Lit;
        }
        self.near_edge(v, s, s2, d2)
    }

    /// A point the cosine-square tests left: near an edge, or in the ramp.
    #[inline(always)]
    fn near_edge(&self, v: [f32; 3], s: f32, s2: f32, d2: f32) -> Cone {
        let w2 = if self.tangent {
            let w2 = norm2(cross(v, self.direction));
            if self.cut_off.reached(w2, s2) {
                return Cone::Dark;
            }
            match self.ramp {
                Some((beam, _)) if beam.passed(w2, s2) => w2,
                _ => return Cone::Lit,
            }
        } else {
            // Between cos² cutOffAngle and cos² beamWidth: in the ramp, s2 < d2.
            d2 - s2
        };
        let Some((_, inverse_penumbra)) = self.ramp else {
            return Cone::Lit;
        };
        // The arcsine of the smaller of sin θ = √w2/|v| and cos θ = s/|v|.
        let inverse = M::rsqrt(d2);
        let theta = if w2 <= s2 {
            M::asin_small(w2 * M::rsqrt(w2) * inverse)
        } else {
            FRAC_PI_2 - M::asin_small(s * inverse)
        };
        let spot = ((theta - self.cut_off.angle) * inverse_penumbra).clamp(0.0, 1.0);
        Cone::Ramp(spot, inverse)
    }

    /// The attenuation at |v|² = `d2`, with 1/|v| if known.
    #[inline(always)]
    fn attenuation_of(&self, d2: f32, inverse: Option<f32>) -> f32 {
        let [c1, c2, c3] = self.attenuation;
        let distance = match inverse {
            Some(inverse) => d2 * inverse,
            None if c2 == 0.0 => 0.0,
            None => d2 * M::rsqrt(d2),
        };
        let sum = c1 + c2 * distance + c3 * d2;
        if sum > 1.0 {
            1.0 / sum
        } else {
            1.0
        }
    }
}

/// `bound2` and `bounded` for a light of `reach2`: with the short path and a radius within its
/// reach, |v|² > reach2 means beyond the radius even where the short path is not exact (its
/// |v|² is then above [`SHORT2`], and so is the exact one, less 2⁻¹⁶ in each component).
const fn bounds(near: bool, reach2: f32) -> (f32, bool) {
    if !near {
        (-1.0, false)
    } else if reach2 <= SHORT2 {
        (reach2, true)
    } else {
        (SHORT2, false)
    }
}

/// The apex's 2⁻¹⁶ grid point (floor), its fraction below in world units and whether the short
/// offset path applies (world frame, grid point within ±2³⁰).
const fn split(
    to_local: &Option<[[i64; 3]; 3]>,
    location: &[i64; 3],
) -> ([i32; 3], [f32; 3], bool) {
    let mut grid = [0i32; 3];
    let mut fraction = [0f32; 3];
    let mut near = to_local.is_none();
    let mut i = 0;
    while i < 3 {
        let g = location[i] >> 16;
        if g < -(1 << 30) || g > 1 << 30 {
            near = false;
        } else {
            grid[i] = g as i32;
        }
        fraction[i] = (location[i] & 0xffff) as f32 * (1.0 / 4294967296.0);
        i += 1;
    }
    (grid, fraction, near)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The short offset path gives the exact path's offset bit for bit wherever it is trusted
    /// (|v|² ≤ SHORT2), and is not trusted beyond 256 units or on an overflow.
    #[test]
    fn short_offset_is_the_exact_offset() {
        let mut next = crate::math::draws(0x9e37_79b9_7f4a_7c15);
        let mut trusted = 0;
        for k in 0..20_000 {
            let r = next();
            // Locations on coarse and fine grids, near and far from the origin.
            let scale = [1.0, 300.0, 20_000.0][k % 3];
            let location = [0, 1, 2].map(|i| {
                let c = ((r >> (i * 20)) as u32 as f32 / u32::MAX as f32 - 0.5) * scale;
                if k % 2 == 0 {
                    (c * 16.0).round() / 16.0
                } else {
                    c
                }
            });
            let light = SpotLight {
                location,
                ..SpotLight::VRML97
            };
            let compiled = LibmLight::compile(&light).unwrap();
            let b = next();
            let spread = [1 << 18, 1 << 25, u32::MAX][(b % 3) as usize];
            let point = [0, 1, 2].map(|i| {
                let raw = (b >> (i * 21)) as u32 % spread;
                crate::I16F16::from_bits(raw.wrapping_sub(spread / 2) as i32)
            });
            let short = compiled.short_offset(point);
            if compiled.near && dot(short, short) <= SHORT2 {
                trusted += 1;
                assert_eq!(
                    short,
                    compiled.offset_exact(point),
                    "{location:?} {point:?}"
                );
            }
            assert_eq!(compiled.offset(point), compiled.offset_exact(point));
        }
        assert!(trusted > 5_000, "{trusted}");
    }
}
