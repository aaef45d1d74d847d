//! cargo-fuzz target `scene`: see [`harness::scene`]. Run with the VRML dictionary:
//! `cargo fuzz run scene -- -dict=fuzz/scene.dict`.
#![no_main]

#[path = "../harness.rs"]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::scene(data));
