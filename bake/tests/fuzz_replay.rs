//! Replays the committed seeds of the map fuzz targets (`fuzz/seeds/map_json/`,
//! `fuzz/seeds/map_csv/`) and their minimised findings (`fuzz/regressions/<target>/`, none yet)
//! through the harness the targets run (`tests/harness/mod.rs`).

mod harness;

use std::fs;
use std::path::Path;

/// A fuzz target's harness function.
type Target = fn(&[u8]);

const TARGETS: [(&str, Target); 2] = [
    ("map_json", harness::map_json),
    ("map_csv", harness::map_csv),
];

/// Replays every file in `fuzz/<dir>/<target>/`; a missing folder replays none.
fn replay(dir: &str, target: &str, run: Target) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzz")
        .join(dir)
        .join(target);
    let entries = match fs::read_dir(&dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return 0,
        Err(e) => panic!("{}: {e}", dir.display()),
    };
    let mut count = 0;
    for entry in entries {
        let path = entry.unwrap().path();
        let data = fs::read(&path).unwrap();
        let outcome = std::panic::catch_unwind(|| run(&data));
        assert!(outcome.is_ok(), "{target}: {} fails", path.display());
        count += 1;
    }
    count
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
