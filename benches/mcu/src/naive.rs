//! The naive f32 baselines: the SpotLight as a user would port it straight from the spec,
//! instead of using the library. Two variants differ only in their square root and arccosine:
//! [`Libm`] (`libm::sqrtf`, `libm::acosf`) and [`Micromath`] (`micromath::F32Ext`).
//!
//! Per point: the I16F16 point converted to f32 (raw bits × 2⁻¹⁶), v = p − location, d = |v|, 0 beyond the
//! radius, cos θ = v·dir / d, θ = acos(cos θ) (clamped to 1; v·dir ≤ 0 → θ = π/2), the spot
//! factor per the spec's table (θ ≥ cutOffAngle → 0, θ ≤ beamWidth → 1, otherwise
//! (θ − cutOffAngle) / (beamWidth − cutOffAngle)), the attenuation 1 / max(c1 + c2·d + c3·d², 1),
//! times intensity.

use core::convert::Infallible;
use core::f32::consts::FRAC_PI_2;
use core::marker::PhantomData;
use spotlight::{Point, SpotLight};

/// The two functions the naive port needs beyond + − × ÷.
pub trait Math {
    fn sqrt(x: f32) -> f32;
    fn acos(x: f32) -> f32;
}

/// `libm`'s correctly rounded-ish f32 functions.
#[cfg(any(not(probe), feature = "only-libm"))]
pub struct LibmMath;

#[cfg(any(not(probe), feature = "only-libm"))]
impl Math for LibmMath {
    fn sqrt(x: f32) -> f32 {
        libm::sqrtf(x)
    }
    fn acos(x: f32) -> f32 {
        libm::acosf(x)
    }
}

/// `micromath`'s fast approximations.
#[cfg(any(not(probe), feature = "only-micromath"))]
pub struct MicromathMath;

#[cfg(any(not(probe), feature = "only-micromath"))]
impl Math for MicromathMath {
    fn sqrt(x: f32) -> f32 {
        micromath::F32Ext::sqrt(x)
    }
    fn acos(x: f32) -> f32 {
        micromath::F32Ext::acos(x)
    }
}

/// The naive f32 port with libm.
#[cfg(any(not(probe), feature = "only-libm"))]
pub type Libm = Naive<LibmMath>;
/// The naive f32 port with micromath.
#[cfg(any(not(probe), feature = "only-micromath"))]
pub type Micromath = Naive<MicromathMath>;

/// A SpotLight with its fields as f32, the direction normalised.
pub struct Naive<M> {
    location: [f32; 3],
    direction: [f32; 3],
    beam_width: f32,
    cut_off_angle: f32,
    attenuation: [f32; 3],
    radius: f32,
    /// on × intensity.
    intensity: f32,
    math: PhantomData<M>,
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl<M: Math> Naive<M> {
    /// Takes the fields as they are (no validation, as a quick port would) and normalises the
    /// direction; the signature is that of a library backend's `compile`.
    pub fn compile(light: &SpotLight) -> Result<Self, Infallible> {
        let n = M::sqrt(dot(light.direction, light.direction));
        Ok(Naive {
            location: light.location,
            direction: light.direction.map(|c| c / n),
            beam_width: light.beam_width,
            cut_off_angle: light.cut_off_angle,
            attenuation: light.attenuation,
            radius: light.radius,
            intensity: if light.on { light.intensity } else { 0.0 },
            math: PhantomData,
        })
    }

    /// The light arriving at `point`: on × attenuation × spot × intensity.
    pub fn at(&self, point: Point) -> f32 {
        // Exact, like `to_num::<f32>()`, but an int-to-float conversion and a multiply (VCVT and
        // VMUL on an FPU) rather than `fixed`'s bit-by-bit conversion, which costs ~30
        // instructions per component on the M4F.
        let p = point.map(|c| c.to_bits() as f32 * (1.0 / 65536.0));
        let v = [
            p[0] - self.location[0],
            p[1] - self.location[1],
            p[2] - self.location[2],
        ];
        let d = M::sqrt(dot(v, v));
        if d > self.radius {
            return 0.0;
        }
        let cos = dot(v, self.direction);
        let theta = if cos <= 0.0 {
            FRAC_PI_2
        } else {
            M::acos((cos / d).min(1.0))
        };
        let spot = if theta >= self.cut_off_angle {
            0.0
        } else if theta <= self.beam_width {
            1.0
        } else {
            (theta - self.cut_off_angle) / (self.beam_width - self.cut_off_angle)
        };
        let [c1, c2, c3] = self.attenuation;
        let attenuation = 1.0 / (c1 + c2 * d + c3 * d * d).max(1.0);
        self.intensity * spot * attenuation
    }
}
