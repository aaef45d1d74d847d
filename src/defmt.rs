//! `defmt::Format` for every public type (feature `defmt`).
//!
//! All impls live here, written by hand with [`defmt::write!`] (no `defmt::info!` or other log
//! macro: those need a global logger, which would break linking on the host). Floats go over the
//! wire as their bits (`{=f32}`, `{=f64}`), so formatting a `SpotLight` or an error adds no
//! soft-float code to a firmware that has none.
//!
//! The `fixed` level types do not implement `Format`, so a [`Sample`] is formatted for the two
//! tiers' levels only, each level as an approximate decimal (4 digits, truncated) and its raw bits,
//! computed with integer shifts and multiplies.
//!
//! A compiled [`Light`] prints its tier and its [`Kernel`], not its internals; a float
//! backend's light prints its backend.

use crate::contract::{Bracket, Contract, Interval};
use crate::fast::Fast;
use crate::float::{self, FloatMath, Libm, Micromath};
use crate::format::{U16F16, U8F8};
use crate::light::{Allowed, Field, InvalidField, SpotLight};
use crate::placement::CompileError;
use crate::precise::Precise;
use crate::reference::Geometry;
use crate::rig::{Rig, RigError};
use crate::scene::{Excerpt, FileName, Found, Scene, Warnings};
use crate::tier::{Kernel, Light, Sample, Tier};
use crate::transform::{Affine, TransformError};
use defmt::{write, Format, Formatter};

impl Format for SpotLight {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "SpotLight {{ ambientIntensity: {=f32}, attenuation: {}, beamWidth: {=f32}, color: {}, cutOffAngle: {=f32}, direction: {}, intensity: {=f32}, location: {}, on: {=bool}, radius: {=f32} }}",
            self.ambient_intensity,
            self.attenuation,
            self.beam_width,
            self.color,
            self.cut_off_angle,
            self.direction,
            self.intensity,
            self.location,
            self.on,
            self.radius,
        )
    }
}

impl Format for Field {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "{=str}", self.vrml_name())
    }
}

impl Format for Allowed {
    fn format(&self, f: Formatter<'_>) {
        // As `Display` prints them.
        match self {
            Allowed::UnitInterval => write!(f, "[0, 1]"),
            Allowed::NonNegative => write!(f, "[0, inf)"),
            Allowed::Angle => write!(f, "(0, pi/2] radians"),
            Allowed::Finite => write!(f, "any finite number"),
            Allowed::NonZero => write!(f, "a non-zero vector"),
        }
    }
}

impl Format for InvalidField {
    fn format(&self, f: Formatter<'_>) {
        // The same message as `Display`.
        match self.component {
            Some(i) => write!(f, "{}[{=u8}] = {=f32}", self.field, i, self.value),
            None if self.allowed == Allowed::NonZero => write!(f, "{} = 0 0 0", self.field),
            None => write!(f, "{} = {=f32}", self.field, self.value),
        }
        write!(f, " is out of range; allowed: {}", self.allowed)
    }
}

impl Format for Affine {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Affine {{ linear: [{}, {}, {}], translation: {} }}",
            self.linear[0], self.linear[1], self.linear[2], self.translation,
        )
    }
}

impl Format for TransformError {
    fn format(&self, f: Formatter<'_>) {
        // The same messages as `Display`.
        match self {
            TransformError::NotFinite { row, column, value } => write!(
                f,
                "transform entry [{=u8}][{=u8}] = {=f32}; allowed: any finite number",
                row, column, value
            ),
            TransformError::Singular { determinant } => write!(
                f,
                "transform is singular (determinant {=f32}); allowed: an invertible linear part",
                determinant
            ),
        }
    }
}

impl Format for CompileError {
    fn format(&self, f: Formatter<'_>) {
        // The same messages as `Display`.
        match self {
            CompileError::Light(e) => e.format(f),
            CompileError::Transform(e) => e.format(f),
            CompileError::IllConditioned { condition } => write!(
                f,
                "transform is ill-conditioned (condition number {=f64}); allowed: at most 2^24",
                condition
            ),
            CompileError::LocationOutOfRange { component, value } => write!(
                f,
                "world location[{=u8}] = {=f64} is out of range; allowed: [-2^30, 2^30]",
                component, value
            ),
        }
    }
}

impl Format for Kernel {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Kernel {{ dark: {=bool}, affine: {=bool}, radius: {=bool}, ramp: {=bool}, attenuation: {=bool} }}",
            self.dark,
            self.affine,
            self.radius,
            self.ramp,
            self.attenuation,
        )
    }
}

/// A level with `FRAC` fraction bits, from its raw bits: `whole.dddd (raw bits)`, the four
/// decimals truncated. Integer arithmetic only.
struct Level<const FRAC: u32>(u32);

impl<const FRAC: u32> Format for Level<FRAC> {
    fn format(&self, f: Formatter<'_>) {
        let raw = self.0;
        let whole = raw >> FRAC;
        let fraction = raw & ((1 << FRAC) - 1);
        // fraction < 2^16, so the product stays below 2^32.
        let decimals = (fraction * 10_000) >> FRAC;
        write!(f, "{=u32}.{=u32:04} ({=u32} raw)", whole, decimals, raw)
    }
}

impl Format for Sample<U8F8> {
    fn format(&self, f: Formatter<'_>) {
        let level = |l: U8F8| Level::<8>(u32::from(l.to_bits()));
        write!(
            f,
            "Sample {{ spot: {}, attenuation: {}, light: {} }}",
            level(self.spot),
            level(self.attenuation),
            level(self.light),
        )
    }
}

impl Format for Sample<U16F16> {
    fn format(&self, f: Formatter<'_>) {
        let level = |l: U16F16| Level::<16>(l.to_bits());
        write!(
            f,
            "Sample {{ spot: {}, attenuation: {}, light: {} }}",
            level(self.spot),
            level(self.attenuation),
            level(self.light),
        )
    }
}

impl<T: Tier> Format for Light<T> {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Light<{=str}> {{ {} }}", T::NAME, self.kernel())
    }
}

impl Format for Contract {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Contract {{ output_step: {=f64}, angle: {=f64}, distance: {=f64}, position: {=f64} }}",
            self.output_step, self.angle, self.distance, self.position,
        )
    }
}

impl Format for Interval {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "[{=f64}, {=f64}]", self.lo, self.hi)
    }
}

impl Format for Bracket {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Bracket {{ spot: {}, attenuation: {}, light: {} }}",
            self.spot, self.attenuation, self.light,
        )
    }
}

impl Format for Geometry {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Geometry {{ angle: {=f64}, distance: {=f64} }}",
            self.angle, self.distance,
        )
    }
}

impl Format for Fast {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Fast")
    }
}

impl Format for Precise {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Precise")
    }
}

impl Format for Libm {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Libm")
    }
}

impl Format for Micromath {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Micromath")
    }
}

impl<M: FloatMath> Format for float::Light<M> {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "float::Light<{=str}>", M::NAME)
    }
}

impl<const N: usize, const W: usize> Format for Scene<'_, N, W> {
    fn format(&self, f: Formatter<'_>) {
        write!(
            f,
            "Scene {{ version: {}, lights: {}, warnings: {} }}",
            self.version(),
            self.lights(),
            self.warnings()
        )
    }
}

impl Format for Excerpt {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "{=str}", self.as_str());
        if self.is_truncated() {
            write!(f, "...");
        }
    }
}

impl Format for FileName {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "{=str}", self.as_str());
    }
}

impl<const W: usize> Format for Warnings<'_, W> {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "{} (+{=usize})", self.kept(), self.dropped());
    }
}

impl Format for Found {
    fn format(&self, f: Formatter<'_>) {
        match self {
            Found::EndOfInput => write!(f, "the end of the input"),
            Found::EndOfValue => write!(f, "the end of the attribute value"),
            Found::Text(e) => write!(f, "`{}`", e),
        }
    }
}

impl<T: Tier, const N: usize> Format for Rig<T, N>
where
    Light<T>: Format,
{
    fn format(&self, f: Formatter<'_>) {
        write!(f, "Rig {{ lights: {} }}", self.lights())
    }
}

impl Format for RigError {
    fn format(&self, f: Formatter<'_>) {
        write!(f, "scene light {=usize}: {}", self.index, self.error)
    }
}
