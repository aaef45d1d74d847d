//! cargo-fuzz target `scene`: see [`testkit::fuzz::scene`]. Run with the VRML dictionary:
//! `cargo fuzz run scene -- -dict=fuzz/scene.dict`.
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::scene(data));
