//! Replays every fuzz target's committed seeds (`fuzz/seeds/<target>/`) and minimised findings
//! (`fuzz/regressions/<target>/`) through the harness the fuzz targets call.
//!
//! `SPOTLIGHT_WRITE_SEEDS=1 cargo test --test fuzz_replay` rewrites the seed files from
//! `testkit::fuzz::seeds()`.

use std::fs;
use std::path::Path;
use testkit::fuzz as harness;

/// A fuzz target's harness function.
type Target = fn(&[u8]);

const TARGETS: [(&str, Target); 4] = [
    ("light", harness::light),
    ("eval", harness::eval),
    ("reaim", harness::reaim),
    ("scene", harness::scene),
];

/// How many minimised findings each target has committed under `fuzz/regressions/<target>/`
/// (0: no folder). A missing or partly missing folder fails instead of replaying nothing.
const REGRESSIONS: [(&str, usize); 4] = [("light", 1), ("eval", 10), ("reaim", 1), ("scene", 0)];

/// Replays every file in `fuzz/<dir>/<target>/`; a missing folder replays none.
fn replay(dir: &str, target: &str, run: Target) -> usize {
    testkit::fuzz::replay(Path::new(env!("CARGO_MANIFEST_DIR")), dir, target, run)
}

#[test]
fn seeds_are_committed_and_pass() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds");
    for seed in harness::seeds() {
        let path = root.join(seed.target).join(&seed.name);
        if std::env::var_os("SPOTLIGHT_WRITE_SEEDS").is_some() {
            fs::create_dir_all(path.parent().unwrap()).unwrap();
            fs::write(&path, &seed.bytes).unwrap();
        }
        assert!(
            harness::round_trips(&seed),
            "{} does not decode back",
            seed.name
        );
        let committed = fs::read(&path).unwrap_or_default();
        assert_eq!(committed, seed.bytes, "{} is stale", path.display());
    }
    for (target, run) in TARGETS {
        assert!(replay("seeds", target, run) > 0, "no seeds for {target}");
    }
}

#[test]
fn regressions_are_committed_and_pass() {
    for ((target, run), (name, expected)) in TARGETS.into_iter().zip(REGRESSIONS) {
        assert_eq!(target, name);
        assert_eq!(
            replay("regressions", target, run),
            expected,
            "fuzz/regressions/{target}/: files replayed (update REGRESSIONS when adding one)"
        );
    }
    // No folder for a target `fuzz/Cargo.toml` does not declare (the bake's targets replay in
    // its own test).
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let declared = testkit::fuzz::targets(root);
    for dir in ["seeds", "regressions"] {
        for entry in fs::read_dir(root.join("fuzz").join(dir)).unwrap() {
            let name = entry.unwrap().file_name();
            assert!(
                declared.iter().any(|t| name == t.as_str()),
                "fuzz/{dir}/{name:?} is not a target of fuzz/Cargo.toml"
            );
        }
    }
    for (target, _) in TARGETS {
        assert!(
            declared.iter().any(|t| t == target),
            "{target} is not in fuzz/Cargo.toml"
        );
    }
}
