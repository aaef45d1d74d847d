//! The previsualiser's module: the scene and the map loaded, compiled and lit by the library,
//! for the page in `previs/web` (compiled to `wasm32-unknown-unknown`), and tested on the host.
//!
//! The page calls a few `extern "C"` functions (`wasm.rs`, only on wasm32) that pass bytes
//! through two buffers; everything else is safe Rust in [`session`].
// `forbid` cannot be lifted for the exports' `#[no_mangle]` (the `unsafe_code` lint's only
// hit here): `deny` everywhere, allowed in `wasm` alone, which has no `unsafe` block.
#![deny(unsafe_code)]

pub mod cost;
mod glue;
pub mod json;
pub mod session;
#[cfg(target_arch = "wasm32")]
mod wasm;

pub use glue::{Glue, Outcome};
pub use session::{Files, Session, TierChoice};

#[cfg(test)]
mod tests;
