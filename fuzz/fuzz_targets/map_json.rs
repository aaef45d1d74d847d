//! cargo-fuzz target `map_json`: any bytes into spotlight-bake's LED-map reader, differential
//! against serde_json (see the harness, `testkit/src/fuzz/map.rs`, which `cargo test -p
//! spotlight-bake` replays on the seeds).
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::map_json(data));
