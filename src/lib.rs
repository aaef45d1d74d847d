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
//! - [`scene`] and [`rig`]: the SpotLights of a VRML97 file, compiled into one tier to light
//!   LED maps.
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
//! let level = light.light(point_from_f64([0.5, 0.0, 0.0]));
//! assert!(level > fast::Level::ZERO);
//! # Ok::<(), spotlight::CompileError>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod contract;
#[cfg(feature = "defmt")]
mod defmt;
mod evaluate;
pub mod fast;
mod fixmath;
pub mod float;
pub mod format;
mod light;
mod math;
mod placement;
pub mod precise;
pub mod reference;
pub mod rig;
pub mod scene;
mod tier;
mod transform;

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub use contract::{Bracket, Contract, Interval};
pub use evaluate::Evaluate;
pub use format::{point_from_f64, point_to_f64, try_point_from_f64, Point};
pub use light::{Allowed, Field, InvalidField, SpotLight, HALF_PI_F32};
pub use placement::{CompileError, CONDITION_LIMIT, LOCATION_LIMIT};
pub use tier::{Kernel, Light, Sample, Tier};
pub use transform::{Affine, TransformError};
