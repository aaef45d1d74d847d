//! Replaying a fuzz target's committed files in `cargo test`, for every crate that has targets.

use std::fs;
use std::path::Path;

/// Runs `run` on every file in `fuzz/<dir>/<target>/` under `root` (the repository's root) and
/// returns how many there were; a missing folder replays none. Panics naming the file that
/// makes `run` panic.
pub fn replay(root: &Path, dir: &str, target: &str, run: fn(&[u8])) -> usize {
    let dir = root.join("fuzz").join(dir).join(target);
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

/// The names of the fuzz targets `fuzz/Cargo.toml` under `root` declares (its `[[bin]]` names).
pub fn targets(root: &Path) -> Vec<String> {
    let manifest = root.join("fuzz/Cargo.toml");
    let text =
        fs::read_to_string(&manifest).unwrap_or_else(|e| panic!("{}: {e}", manifest.display()));
    let mut names = Vec::new();
    let mut in_bin = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_bin = line == "[[bin]]";
        } else if let Some(value) = line.strip_prefix("name") {
            let value = value
                .trim_start()
                .trim_start_matches('=')
                .trim()
                .trim_matches('"');
            if in_bin {
                names.push(value.to_owned());
            }
        }
    }
    names
}
