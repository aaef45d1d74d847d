//! cargo-fuzz target `reaim`: see [`testkit::fuzz::reaim`].
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::reaim(data));
