//! The targets' `arbitrary` inputs, and how an input becomes a light, a point and a placement.

use arbitrary::Arbitrary;
use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::{Affine, SpotLight};

/// The ten SpotLight fields, any bit pattern.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Fields {
    pub ambient_intensity: f32,
    pub attenuation: [f32; 3],
    pub beam_width: f32,
    pub color: [f32; 3],
    pub cut_off_angle: f32,
    pub direction: [f32; 3],
    pub intensity: f32,
    pub location: [f32; 3],
    pub on: bool,
    pub radius: f32,
}

/// Where the point is: near the light (by angle and distance in its local frame) or anywhere
/// in the point format (raw bits).
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Where {
    pub near: bool,
    pub bits: [i32; 3],
    pub angle: f32,
    pub azimuth: f32,
    pub distance: f32,
}

/// An ancestor transform: translation · rotation · scale.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub translation: [f32; 3],
    pub axis: [f32; 3],
    pub angle: f32,
    pub scale: [f32; 3],
    pub uniform: bool,
}

/// The `eval` target's input.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct EvalInput {
    pub fields: Fields,
    pub at: Where,
    pub placement: Option<Placement>,
}

/// The `reaim` target's input.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq)]
pub struct ReaimInput {
    pub fields: Fields,
    pub placement: Option<Placement>,
    pub direction: [f32; 3],
    pub location: [f32; 3],
}

impl Fields {
    /// The fields as authored, unchanged.
    pub fn at(&self) -> SpotLight {
        SpotLight {
            ambient_intensity: self.ambient_intensity,
            attenuation: self.attenuation,
            beam_width: self.beam_width,
            color: self.color,
            cut_off_angle: self.cut_off_angle,
            direction: self.direction,
            intensity: self.intensity,
            location: self.location,
            on: self.on,
            radius: self.radius,
        }
    }

    /// A valid light: every field folded into its range (a valid value is kept as it is; the
    /// intensity into X3D 4's [0, ∞)), the location within the point format and, below 256, on its 2⁻¹⁶ grid.
    pub fn valid(&self) -> SpotLight {
        let unit = |x: f32| fold(x, 0.0, 1.0);
        let angle = |x: f32| fold(x, f32::MIN_POSITIVE, HALF_PI_F32);
        let on_grid = |x: f32| {
            let x = fold(x, -30000.0, 30000.0);
            if x.abs() < 256.0 {
                (x * 65536.0).round() / 65536.0
            } else {
                x
            }
        };
        let direction =
            if self.direction.iter().all(|c| c.is_finite()) && self.direction != [0.0; 3] {
                self.direction
            } else {
                [0.0, 0.0, -1.0]
            };
        SpotLight {
            ambient_intensity: unit(self.ambient_intensity),
            attenuation: self.attenuation.map(|c| fold(c, 0.0, f32::MAX)),
            beam_width: angle(self.beam_width),
            color: self.color.map(unit),
            cut_off_angle: angle(self.cut_off_angle),
            direction,
            // [0, ∞): X3D 4's range, which validate takes (above 1 the light saturates).
            intensity: fold(self.intensity, 0.0, f32::MAX),
            location: self.location.map(on_grid),
            on: self.on,
            radius: fold(self.radius, 0.0, f32::MAX),
        }
    }
}

/// `x` if it lies in [lo, hi]; otherwise |x| clamped into it (NaN → lo).
pub(super) fn fold(x: f32, lo: f32, hi: f32) -> f32 {
    if (lo..=hi).contains(&x) {
        x
    } else if x.is_nan() {
        lo
    } else {
        x.abs().clamp(lo, hi)
    }
}

impl Placement {
    /// The transform, with scales folded into ±[1/16, 16] (signs kept: reflections) and the
    /// translation into ±1000.
    pub fn affine(&self) -> Affine {
        let scale = |s: f32| {
            let m = fold(s, 1.0 / 16.0, 16.0);
            if s.is_sign_negative() {
                -m
            } else {
                m
            }
        };
        let s = if self.uniform {
            [scale(self.scale[0]); 3]
        } else {
            self.scale.map(scale)
        };
        let finite = |v: [f32; 3]| v.map(|c| if c.is_finite() { c } else { 0.0 });
        Affine::translation(
            self.translation
                .map(|t| fold(t, -1000.0, 1000.0).copysign(t)),
        )
        .then_apply(&Affine::rotation(
            finite(self.axis),
            fold(self.angle, 0.0, 7.0),
        ))
        .then_apply(&Affine::scale(s))
    }
}

/// The fields of `light`, as they are.
pub(super) fn fields(light: SpotLight) -> Fields {
    Fields {
        ambient_intensity: light.ambient_intensity,
        attenuation: light.attenuation,
        beam_width: light.beam_width,
        color: light.color,
        cut_off_angle: light.cut_off_angle,
        direction: light.direction,
        intensity: light.intensity,
        location: light.location,
        on: light.on,
        radius: light.radius,
    }
}
