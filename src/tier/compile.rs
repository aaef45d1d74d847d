//! A SpotLight compiled into a tier: everything per-light, once, as a `const fn`.

use super::arith::{fraction, gain, level_bits, one, ConeWidth, FalloffWidth, RadiusWidth, Tier};
use super::color::Tint;
use super::cone::Cone;
use super::falloff::Falloff;
use super::offset::{Frame, Near};
use super::radius::Radius;
use super::screen::{self, Screen};
use super::Light;
use crate::math;
use crate::placement::{placement, CompileError};
use crate::transform::{Affine, Shape};
use crate::SpotLight;
use core::marker::PhantomData;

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
}
