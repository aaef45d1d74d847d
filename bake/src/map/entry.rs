//! One LED as a reader finds it, and where: shared by both forms.

use super::error::MapErrorKind;
use crate::text::excerpt;

/// One LED as written: its coordinates (in the map's unit) and where its entry starts (in JSON
/// its byte offset, whose line and column [`line_column`] finds for an error; in CSV its line).
pub(super) struct Entry {
    pub(super) xyz: [f64; 3],
    pub(super) at: usize,
}

/// The 1-based line and column (in characters) of byte `offset` of `text`, a line ending at LF,
/// CRLF or a CR alone. One pass over the text before `offset`: for an error only.
pub(super) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset).unwrap_or(text);
    let mut line = 1usize;
    let mut line_start = 0;
    let bytes = before.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        let ends = b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n'));
        if ends {
            line = line.saturating_add(1);
            line_start = i + 1;
        }
    }
    // A CR right before `offset` whose LF is at `offset` ended no line yet.
    (line, 1 + before[line_start..].chars().count())
}

/// A coordinate as written: a finite number, or the error for `axis`.
pub(super) fn coordinate(axis: char, value: &str) -> Result<f64, MapErrorKind> {
    match value.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(MapErrorKind::NotFinite {
            axis,
            value: excerpt(value),
        }),
        Err(_) => Err(MapErrorKind::NotANumber {
            axis,
            value: excerpt(value),
        }),
    }
}
