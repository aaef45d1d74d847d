//! [`Evaluate`]: what every fixed-point tier and float backend offers, so that host tools, tests
//! and benches can run them all through one generic function.

use crate::contract::Contract;
use crate::float::{self, FloatMath};
use crate::placement::CompileError;
use crate::tier::{self, Tier};
use crate::{Affine, Point, SpotLight};

/// A compiled light of some tier or backend, evaluated per point.
///
/// Implemented by [`crate::Light<T>`] for the fixed tiers and by [`float::Light<M>`] for the
/// float backends; each method is the type's inherent method of the same name.
pub trait Evaluate: Sized + Copy + PartialEq + core::fmt::Debug {
    /// The tier's or backend's name, as used in tables and CSV headers.
    const NAME: &'static str;
    /// Its accuracy contract.
    const CONTRACT: Contract;
    /// Its output: a level in [0, 1].
    type Level: Copy + PartialOrd + core::fmt::Debug;

    /// Compiles `light` placed by `ancestors`.
    fn compile_placed(light: &SpotLight, ancestors: &Affine) -> Result<Self, CompileError>;
    /// On × attenuation × spot × intensity at `point`, saturating at full output (an X3D 4
    /// intensity above 1).
    fn at(&self, point: Point) -> Self::Level;
    /// [`at`](Self::at) × color.
    fn color(&self, point: Point) -> [Self::Level; 3];
    /// The spot factor at `point`.
    fn spot(&self, point: Point) -> Self::Level;
    /// The attenuation factor at `point`.
    fn attenuation(&self, point: Point) -> Self::Level;
    /// Re-aims the light (a new local `direction`).
    fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError>;
    /// Moves the light (a new local `location`).
    fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError>;
    /// A level as f64.
    fn to_f64(level: Self::Level) -> f64;
}

impl<T: Tier> Evaluate for tier::Light<T> {
    const NAME: &'static str = T::NAME;
    const CONTRACT: Contract = T::CONTRACT;
    type Level = tier::Level<T>;

    fn compile_placed(light: &SpotLight, ancestors: &Affine) -> Result<Self, CompileError> {
        tier::Light::compile_placed(light, ancestors)
    }
    fn at(&self, point: Point) -> tier::Level<T> {
        self.at(point)
    }
    fn color(&self, point: Point) -> [tier::Level<T>; 3] {
        self.color(point)
    }
    fn spot(&self, point: Point) -> tier::Level<T> {
        self.spot(point)
    }
    fn attenuation(&self, point: Point) -> tier::Level<T> {
        self.attenuation(point)
    }
    fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError> {
        self.set_direction(direction)
    }
    fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError> {
        self.set_location(location)
    }
    fn to_f64(level: tier::Level<T>) -> f64 {
        level.to_f64()
    }
}

impl<M: FloatMath> Evaluate for float::Light<M> {
    const NAME: &'static str = M::NAME;
    const CONTRACT: Contract = M::CONTRACT;
    type Level = f32;

    fn compile_placed(light: &SpotLight, ancestors: &Affine) -> Result<Self, CompileError> {
        float::Light::compile_placed(light, ancestors)
    }
    fn at(&self, point: Point) -> f32 {
        self.at(point)
    }
    fn color(&self, point: Point) -> [f32; 3] {
        self.color(point)
    }
    fn spot(&self, point: Point) -> f32 {
        self.spot(point)
    }
    fn attenuation(&self, point: Point) -> f32 {
        self.attenuation(point)
    }
    fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError> {
        self.set_direction(direction)
    }
    fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError> {
        self.set_location(location)
    }
    fn to_f64(level: f32) -> f64 {
        level as f64
    }
}
