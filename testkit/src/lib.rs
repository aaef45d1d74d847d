//! The spotlight crate's test support, one crate that `tests/`, `examples/`, `benches/`,
//! `fuzz/` and `benches/mcu` depend on (nobody includes another target's file):
//!
//! - [`scenes`]: the measured benchmark scenes (no_std: the MCU firmware uses them);
//! - [`geometry`]: points as the tiers see them, and [`geometry::point_at`], the one point at an
//!   angle, azimuth and distance from a light;
//! - [`contract`]: the one contract check ([`contract::within_bracket`]) and the brackets it
//!   checks against;
//! - [`strategies`]: the proptest strategies and their one configuration ([`config`]);
//! - [`sweep`]: the dense sweep over the spec's extremes;
//! - [`fuzz`]: the fuzz harness, its `arbitrary` inputs and the committed seeds.
//!
//! Everything but [`scenes`] needs the default `std` feature, and [`strategies`] the default
//! `proptest` feature.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]

pub mod scenes;

#[cfg(feature = "std")]
pub mod contract;
#[cfg(feature = "std")]
pub mod fuzz;
#[cfg(feature = "std")]
pub mod geometry;
#[cfg(feature = "proptest")]
pub mod strategies;
#[cfg(feature = "std")]
pub mod sweep;

#[cfg(feature = "std")]
pub use contract::*;
#[cfg(feature = "std")]
pub use geometry::*;
#[cfg(feature = "proptest")]
pub use strategies::config;
