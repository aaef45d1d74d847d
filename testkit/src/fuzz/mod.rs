//! The fuzz harness: one function per cargo-fuzz target, each taking the raw input and panicking
//! on a finding, one file each ([`light()`], [`eval()`], [`reaim()`], [`scene()`], and with the
//! feature `map` the LED-map readers' `map_json` and `map_csv`). The fuzz
//! targets (`fuzz/fuzz_targets/`) call it, and so does `tests/fuzz_replay.rs`, which replays the
//! committed seeds and regressions in `cargo test`: one harness, not a copy.
//!
//! Inputs are structured with `arbitrary`; [`Encode`] writes the same layout, so that the seeds
//! (the spec's edge cases, [`seeds`]) are built from readable values.

mod edge;
mod eval;
mod input;
mod layout;
mod light;
#[cfg(feature = "map")]
mod map;
mod reaim;
mod replay;
mod scene;

pub use edge::Seed;
pub use eval::{eval, MONOTONE};
pub use input::{EvalInput, Fields, Placement, ReaimInput, Where};
pub use layout::Encode;
pub use light::light;
#[cfg(feature = "map")]
pub use map::{map_csv, map_json};
pub use reaim::reaim;
pub use replay::{replay, targets};
pub use scene::{scene, SCENE_LIGHTS};

use arbitrary::Arbitrary;
use layout::{bytes, decode};

/// The committed seeds of every target.
pub fn seeds() -> Vec<Seed> {
    let mut out = Vec::new();
    light::seeds(&mut out);
    eval::seeds(&mut out);
    reaim::seeds(&mut out);
    scene::seeds(&mut out);
    out
}

/// Whether `seed` decodes to an input that encodes back to the same bytes (so [`Encode`]
/// matches `arbitrary`'s layout).
pub fn round_trips(seed: &Seed) -> bool {
    fn again<T: for<'a> Arbitrary<'a> + Encode>(data: &[u8]) -> Vec<u8> {
        decode::<T>(data).map(|x| bytes(&x)).unwrap_or_default()
    }
    let back = match seed.target {
        "scene" => seed.bytes.clone(),
        "light" => again::<Fields>(&seed.bytes),
        "eval" => again::<EvalInput>(&seed.bytes),
        _ => again::<ReaimInput>(&seed.bytes),
    };
    // NaN payloads survive: bytes compare exactly.
    back == seed.bytes
}
