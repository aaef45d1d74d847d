//! Replays every fuzz target's committed seeds (`fuzz/seeds/<target>/`) and minimised findings
//! (`fuzz/regressions/<target>/`) through the harness the fuzz targets call.
//!
//! `SPOTLIGHT_WRITE_SEEDS=1 cargo test --test fuzz_replay` rewrites the seed files from
//! `harness::seeds()`.

#[path = "../fuzz/harness.rs"]
mod harness;

use std::fs;
use std::path::Path;

/// A fuzz target's harness function.
type Target = fn(&[u8]);

const TARGETS: [(&str, Target); 4] = [
    ("light", harness::light),
    ("eval", harness::eval),
    ("reaim", harness::reaim),
    ("scene", harness::scene),
];

fn replay(dir: &str, target: &str, run: Target) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(dir)
        .join(target);
    let Ok(entries) = fs::read_dir(&dir) else {
        return 0;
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
fn regressions_pass() {
    for (target, run) in TARGETS {
        replay("regressions", target, run);
    }
}
