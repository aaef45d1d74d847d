//! The VRML97 SpotLight (ISO/IEC 14772-1 §6.45, lighting model §4.14) in fixed point, for
//! lighting rigs on microcontrollers without an FPU, checked against an f64 reference.
//!
//! - [`SpotLight`]: the node's ten fields as authored, with VRML97 defaults and validation.
//! - [`reference`](mod@reference): the spec transcribed in f64, the oracle for every test.
//! - [`fast`] and [`precise`]: fixed-point tiers. A light is compiled once (a `const fn`, so it
//!   can be baked into flash), then evaluated per point with integer arithmetic only.
//! - [`float`]: `f32` backends for parts with an FPU (libm and micromath), behind the same
//!   [`Evaluate`] interface as the tiers.
//! - [`Contract`]: what each tier promises, and the bracket that checks it.
//! - [`Rig`]: [`Placed`] lights (a scene's, from `spotlight-scene`, or your own) compiled into
//!   one tier to light points, rows and LED maps.
//! - [`output`]: gamma tables and temporal dithering from levels to LED duties; with the
//!   `smart-leds` feature, a rig's pixels as the iterator `SmartLedsWrite::write` takes.
//!
//! ```
//! use spotlight::{fast, point_from_f64, SpotLight};
//!
//! let light = fast::Light::compile(&SpotLight {
//!     location: [0.0, 0.0, 3.0],
//!     beam_width: 0.3,
//!     cut_off_angle: 0.6,
//!     attenuation: [1.0, 0.1, 0.01],
//!     radius: 10.0,
//!     ..SpotLight::VRML97
//! })?;
//! let level = light.at(point_from_f64([0.5, 0.0, 0.0]));
//! assert!(level > fast::Level::ZERO);
//! # Ok::<(), spotlight::CompileError>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod contract;
mod evaluate;
pub mod fast;
mod fixmath;
pub mod float;
mod format;
mod light;
mod math;
pub mod output;
mod placed;
mod placement;
pub mod precise;
pub mod reference;
mod rig;
mod run;
mod text;
mod tier;
mod transform;

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub use contract::{Bracket, Contract, Interval};
pub use evaluate::Evaluate;
pub use format::{
    point, point_from_f64, point_on_line, point_to_f64, try_point_from_f64, Point, I16F16,
    POINT_MAX, POINT_MIN, POINT_RESOLUTION,
};
pub use light::{Allowed, Field, InvalidField, SpotLight};
pub use placed::Placed;
pub use placement::{CompileError, CONDITION_LIMIT, LOCATION_LIMIT};
pub use rig::{Rig, RigError};
pub use run::{Run, Runs};
pub use tier::{Kernel, Level, Light, Only, Sample, Tier};
pub use transform::{Affine, TransformError};

/// Every public type formats with defmt: a type missing from the feature fails to build here.
#[cfg(feature = "defmt")]
const _: fn() = || {
    fn format<T: defmt::Format>() {}
    format::<SpotLight>();
    format::<Field>();
    format::<Allowed>();
    format::<InvalidField>();
    format::<Affine>();
    format::<TransformError>();
    format::<CompileError>();
    format::<Kernel>();
    format::<fast::Fast>();
    format::<precise::Precise>();
    format::<fast::Level>();
    format::<precise::Level>();
    format::<Sample<fast::Level>>();
    format::<Sample<precise::Level>>();
    format::<fast::Light>();
    format::<precise::Light>();
    format::<float::Libm>();
    #[cfg(feature = "micromath")]
    format::<float::Micromath>();
    format::<float::LibmLight>();
    #[cfg(feature = "micromath")]
    format::<float::MicromathLight>();
    format::<Contract>();
    format::<Interval>();
    format::<Bracket>();
    format::<reference::Geometry>();
    format::<Rig<fast::Fast, 1>>();
    format::<RigError>();
    format::<Run>();
    format::<output::Gamma>();
    format::<output::Carry>();
    format::<output::Linear>();
};
