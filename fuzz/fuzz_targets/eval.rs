//! cargo-fuzz target `eval`: see [`testkit::fuzz::eval`].
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::eval(data));
