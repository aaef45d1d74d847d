//! The harness of the `map_json` and `map_csv` fuzz targets (`fuzz/fuzz_targets/`), which
//! spotlight-bake's `tests/fuzz_replay.rs` runs on the committed seeds and regressions in
//! `cargo test` (feature `map`).
//!
//! - [`map_json`]: differential against serde_json (with `float_roundtrip`, correctly rounded):
//!   a text the reader takes as JSON is a map exactly when serde_json reads it as a non-empty
//!   array of arrays of 2 or 3 numbers, all of one count, each in the point range; then the
//!   points are the same.
//! - [`map_csv`]: the CSV reader reads a text with its LFs written as CRLF or CR alone as it
//!   reads the text itself, points and errors alike.
//!
//! Both check every error: one line, printable, bounded (excerpts of about 80 characters), at a
//! line and column inside the text.

use spotlight::{try_point_from_f64, Point};
use spotlight_bake::map::{parse, MapErrorKind};
use spotlight_bake::{MapError, Unit};

/// The longest message an error may have (it quotes at most a few excerpts).
const MESSAGE: usize = 400;

/// The 1-based count of lines of `text`, a line ending at LF, CRLF or a CR alone.
fn lines(text: &str) -> usize {
    let bytes = text.as_bytes();
    1 + bytes
        .iter()
        .enumerate()
        .filter(|&(i, &b)| b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n')))
        .count()
}

/// Every error's contract.
fn check_error(text: &str, e: &MapError) {
    let message = e.to_string();
    assert!(
        message.chars().count() <= MESSAGE,
        "{} characters: {message}",
        message.chars().count()
    );
    assert!(!message.chars().any(char::is_control), "{message:?}");
    if let Some(at) = e.at {
        assert!(at.line >= 1 && at.line <= lines(text), "{message}");
        if let Some(column) = at.column {
            assert!(
                column >= 1 && column <= text.chars().count() + 1,
                "{message}"
            );
        }
    }
}

/// What a well-kept JSON parser makes of the map: its points, `Err(true)` if an entry is out
/// of the point range, `Err(false)` if it is not a map.
fn reference(json: &str) -> Result<Vec<Point>, bool> {
    let entries: Vec<Vec<f64>> = serde_json::from_str(json).map_err(|_| false)?;
    let first = entries.first().ok_or(false)?.len();
    if !matches!(first, 2 | 3) || entries.iter().any(|e| e.len() != first) {
        return Err(false);
    }
    entries
        .iter()
        .map(|e| try_point_from_f64([e[0], e[1], e.get(2).copied().unwrap_or(0.0)]).ok_or(true))
        .collect()
}

/// The `map_json` target: any bytes, and the JSON reader against serde_json.
pub fn map_json(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let ours = parse(text, Unit::Metre, 1.0);
    if let Err(e) = &ours {
        check_error(text, e);
    }
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    if !body.trim_start().starts_with('[') {
        return;
    }
    match (ours, reference(body)) {
        (Ok(ours), Ok(theirs)) => assert_eq!(ours, theirs, "{text:?}"),
        (Err(e), Err(true)) => {
            assert!(
                matches!(e.kind, MapErrorKind::OutOfRange(_)),
                "{e}: {text:?}"
            )
        }
        (Err(e), Err(false)) => {
            assert!(
                !matches!(e.kind, MapErrorKind::OutOfRange(_)),
                "{e}: {text:?}"
            )
        }
        (ours, theirs) => panic!("{text:?}: the bake reads {ours:?}, serde_json {theirs:?}"),
    }
}

/// The `map_csv` target: any bytes, and the CSV reader across line ends.
pub fn map_csv(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // A text starting with `[` is the JSON form, `map_json`'s to check.
    let body = text.strip_prefix('\u{feff}').unwrap_or(text);
    if body.trim_start().starts_with('[') {
        return;
    }
    let ours = parse(text, Unit::Metre, 1.0);
    match &ours {
        Err(e) => check_error(text, e),
        // A header line, then at most a point a line.
        Ok(points) => assert!(points.len() < lines(text), "{text:?}"),
    }
    if text.contains('\r') {
        return;
    }
    for end in ["\r\n", "\r"] {
        let other = text.replace('\n', end);
        assert_eq!(
            parse(&other, Unit::Metre, 1.0),
            ours,
            "{text:?} with {end:?} line ends"
        );
    }
}
