//! cargo-fuzz target `map_csv`: any bytes into spotlight-bake's LED-map reader, the CSV form
//! read alike with LF, CRLF and CR-only line ends (see the harness,
//! `bake/tests/harness/mod.rs`, which `cargo test -p spotlight-bake` replays on the seeds).
#![no_main]

use testkit::fuzz as harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::map_csv(data));
