//! The output stage: levels to LED duties, with gamma correction and temporal dithering.
//!
//! A rig's levels are light in [0, 1]. An LED's duty is not perceived linearly, and an 8-bit
//! duty has too few steps at low brightness for a smooth fade. The stage runs, per channel:
//!
//! 1. **curve** ([`Curve`]): the level to a 16-bit duty (1.0 → 65 535), [`Linear`]ly or
//!    through a [`Gamma`] table chosen at compile time ([`SRGB`], [`GAMMA_2_2`],
//!    [`GAMMA_2_8`], or [`Gamma::power`] of your own). The curve works on the full level, so a
//!    `precise` level keeps its 16 bits through it;
//! 2. **quantize** to the driver's width: 16 bits as they are (DMX, 16-bit drivers); 8 bits
//!    rounded to nearest ([`nearest_u8`]), or **dithered** ([`Carry`]): the error carried per
//!    pixel from frame to frame, so the mean over frames is the 16-bit duty.
//!
//! Gamma first, then dithering — FastLED's and Fadecandy's order — because the curve squeezes
//! the low levels into the bottom 8-bit steps: γ 2.2 maps every level below 0.08 to 8-bit
//! duty 0 or 1, which only the dithered frames tell apart. Dithering pays off with `precise`
//! levels (2⁻¹⁶ steps); `fast` levels have 257 values, which the curve still spreads over
//! 16-bit duties.
//!
//! With the `smart-leds` feature, `Rig::pixels`, `Rig::pixels_line` and `Rig::pixels_runs` (with
//! `Pixels`, `Dithered` and `Pixels16` here) give the stage as an iterator of `RGB8` or `RGB16`
//! that a driver's `SmartLedsWrite::write` pulls pixel by pixel. `pixels_runs` lights a map by
//! its runs of equally spaced points ([`Run`](crate::Run), baked as `RUNS`), a row of up to
//! [`ROW_CHUNK`] points at a time ([`Rows`]); `pixels` lights each point by itself:
//!
//! ```
//! # #[cfg(feature = "smart-leds")] {
//! # use smart_leds_trait::{SmartLedsWrite, RGB8};
//! # struct Ws2812;
//! # impl SmartLedsWrite for Ws2812 {
//! #     type Error = ();
//! #     type Color = RGB8;
//! #     fn write<T: IntoIterator<Item = I>, I: Into<RGB8>>(&mut self, it: T) -> Result<(), ()> {
//! #         it.into_iter().for_each(|p| drop(p.into()));
//! #         Ok(())
//! #     }
//! # }
//! # let mut ws2812 = Ws2812;
//! use spotlight::output::{Carry, SRGB};
//! use spotlight::{point, precise, Rig};
//!
//! const LEDS: usize = 60;
//! let map: [spotlight::Point; LEDS] = core::array::from_fn(|i| point(i as i32 / 8, 0, 0));
//! let rig = Rig::<precise::Precise, 4>::new(); // Rig::compile(scene.lights()), or baked lights
//! let mut carry = [Carry::START; LEDS]; // once; then per frame:
//! ws2812.write(rig.pixels(&map).gamma(&SRGB).dither(&mut carry))?;
//! # }
//! # Ok::<(), ()>(())
//! ```
//!
//! Everything per pixel is integer-only, allocation-free and cannot panic.

mod curve;
mod dither;
mod gamma;
#[cfg(feature = "smart-leds")]
mod pixels;
mod rows;

pub use curve::{Curve, Linear};
pub use dither::{nearest_u8, Carry};
pub use gamma::{Gamma, GAMMA_2_2, GAMMA_2_8, SRGB};
#[cfg(feature = "smart-leds")]
pub use pixels::{Dithered, Line, Pixels, Pixels16, Points};
/// The pixel types the smart-leds drivers take (the `rgb` crate's, as `smart_leds::RGB8`).
#[cfg(feature = "smart-leds")]
pub use rgb::{RGB16, RGB8};
pub use rows::{Rows, ROW_CHUNK};
