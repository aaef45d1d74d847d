//! cargo-fuzz target `reaim`: see [`harness::reaim`].
#![no_main]

#[path = "../harness.rs"]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::reaim(data));
