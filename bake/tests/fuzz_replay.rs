//! Replays the committed seeds of the map fuzz targets (`fuzz/seeds/map_json/`,
//! `fuzz/seeds/map_csv/`) and their minimised findings (`fuzz/regressions/<target>/`, none yet)
//! through the harness the targets run (`tests/harness/mod.rs`).

mod harness;

use std::path::Path;

/// A fuzz target's harness function.
type Target = fn(&[u8]);

const TARGETS: [(&str, Target); 2] = [
    ("map_json", harness::map_json),
    ("map_csv", harness::map_csv),
];

/// Replays every file in `fuzz/<dir>/<target>/`; a missing folder replays none.
fn replay(dir: &str, target: &str, run: Target) -> usize {
    testkit::fuzz::replay(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join(".."),
        dir,
        target,
        run,
    )
}

#[test]
fn seeds_pass() {
    for (target, run) in TARGETS {
        assert!(
            replay("seeds", target, run) >= 10,
            "too few seeds for {target}"
        );
    }
}

#[test]
fn regressions_pass() {
    for (target, run) in TARGETS {
        replay("regressions", target, run);
    }
}
