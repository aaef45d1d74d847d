//! Replays the committed seeds of the map fuzz targets (`fuzz/seeds/map_json/`,
//! `fuzz/seeds/map_csv/`) and their minimised findings (`fuzz/regressions/<target>/`)
//! through the harness the targets run (`testkit::fuzz`, feature `map`).

use testkit::fuzz as harness;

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

/// How many minimised findings each target has committed under `fuzz/regressions/<target>/`.
const REGRESSIONS: [(&str, usize); 2] = [("map_json", 0), ("map_csv", 1)];

#[test]
fn regressions_pass() {
    for ((target, run), (name, count)) in TARGETS.into_iter().zip(REGRESSIONS) {
        assert_eq!(target, name);
        assert_eq!(
            replay("regressions", target, run),
            count,
            "{target}'s regressions"
        );
    }
}
