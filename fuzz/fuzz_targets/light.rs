//! cargo-fuzz target `light`: see [`testkit::fuzz::light`].
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::light(data));
