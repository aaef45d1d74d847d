//! What is wrong with a map, and where.

use crate::text::escape;
use spotlight::{POINT_MAX, POINT_MIN};
use std::fmt;

/// A bad map: the file, the LED and where it is written (if the error is at one), and what
/// is wrong. Its `Display` is one line, `file:line[:column]: LED i: message`.
#[derive(Clone, Debug, PartialEq)]
pub struct MapError {
    /// The file's path as given (empty for text given to [`parse`](super::parse)).
    pub file: String,
    /// The LED and its position, if the error is at one.
    pub at: Option<At>,
    /// What is wrong.
    pub kind: MapErrorKind,
}

/// Where a map error is: the LED (numbered from 0) and its line (from 1) and, in JSON, its
/// column (in characters, from 1). In a header or a JSON structure error `led` is the entry
/// being read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct At {
    /// The LED's index, from 0.
    pub led: usize,
    /// The line, from 1.
    pub line: usize,
    /// The column, from 1 (JSON only).
    pub column: Option<usize>,
}

/// What is wrong with a map.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum MapErrorKind {
    /// The file cannot be read (the system's message).
    Io(String),
    /// The file is larger than [`SIZE_LIMIT`](crate::files::SIZE_LIMIT).
    TooLarge,
    /// The file is not UTF-8.
    NotUtf8,
    /// The map holds no LED.
    Empty,
    /// The scale is 0 or not finite.
    Scale(f64),
    /// The JSON is not an array of coordinate arrays: what was expected, and what was found.
    Json {
        /// What the map's grammar allows there.
        expected: &'static str,
        /// What is written there (a token, or "the end of the file").
        found: String,
    },
    /// A JSON entry has not 2 or 3 numbers, or not as many as the first entry.
    Coordinates {
        /// How many it has.
        found: usize,
        /// How many the first entry has (2 or 3), or `None` at the first entry.
        first: Option<usize>,
    },
    /// The CSV header lacks a column `x`, `y` or `z`, or names one twice: why (quoting the
    /// header in excerpts).
    Header(String),
    /// A CSV row is not CSV (an unterminated quote): why (quoting the row in excerpts).
    Csv(String),
    /// A CSV row has not as many fields as the header.
    Ragged {
        /// Its field count.
        found: usize,
        /// The header's.
        header: usize,
    },
    /// A coordinate is not a number.
    NotANumber {
        /// The axis (`x`, `y`, `z`).
        axis: char,
        /// What is written: an excerpt (escaped, at most about 80 characters).
        value: String,
    },
    /// A coordinate is a number but not finite (NaN, an infinity, or beyond `f64`).
    NotFinite {
        /// The axis (`x`, `y`, `z`).
        axis: char,
        /// What is written: an excerpt (escaped, a long number shortened).
        value: String,
    },
    /// The point, in metres after the unit and scale, is outside the point format's range.
    OutOfRange([f64; 3]),
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = escape(&self.file);
        match (&file[..], self.at) {
            ("", None) => {}
            (file, None) => write!(f, "{file}: ")?,
            (file, Some(at)) => {
                if !file.is_empty() {
                    write!(f, "{file}:")?;
                }
                write!(f, "{}", at.line)?;
                if let Some(column) = at.column {
                    write!(f, ":{column}")?;
                }
                write!(f, ": LED {}: ", at.led)?;
            }
        }
        match &self.kind {
            MapErrorKind::Io(e) => write!(f, "{e}"),
            MapErrorKind::TooLarge => {
                write!(
                    f,
                    "larger than the limit of {} MiB",
                    crate::SIZE_LIMIT >> 20
                )
            }
            MapErrorKind::NotUtf8 => write!(f, "not UTF-8; a map is UTF-8 text (JSON or CSV)"),
            MapErrorKind::Empty => write!(f, "the map holds no LED"),
            MapErrorKind::Scale(s) => {
                write!(f, "scale {s} is not allowed; allowed: finite and not 0")
            }
            MapErrorKind::Json { expected, found } => {
                write!(f, "expected {expected}, found {found}")
            }
            MapErrorKind::Coordinates { found, first: None } => write!(
                f,
                "{found} numbers; allowed: [x, y, z], or [x, y] for a flat map (z = 0)"
            ),
            MapErrorKind::Coordinates {
                found,
                first: Some(n),
            } => write!(
                f,
                "{found} numbers, but the first LED has {n}; every entry has the same count"
            ),
            MapErrorKind::Header(why) => write!(
                f,
                "{why}; a CSV map starts with a header row naming columns x, y and z \
                 (other columns are ignored)"
            ),
            MapErrorKind::Csv(why) => write!(f, "{why}"),
            MapErrorKind::Ragged { found, header } => write!(
                f,
                "{found} fields, but the header has {header}; every row has as many"
            ),
            MapErrorKind::NotANumber { axis, value } => {
                write!(f, "{axis} = \"{value}\" is not a number")
            }
            MapErrorKind::NotFinite { axis, value } => {
                write!(f, "{axis} = {value} is not finite; allowed: finite numbers")
            }
            MapErrorKind::OutOfRange(p) => write!(
                f,
                "({}, {}, {}) m is outside the point range; allowed: [{POINT_MIN}, {POINT_MAX}] \
                 in every coordinate (check the map's unit and scale)",
                short(p[0]),
                short(p[1]),
                short(p[2])
            ),
        }
    }
}

impl std::error::Error for MapError {}

/// `x` as `Display` writes it, or in exponent form where that would be long (1.7976931348623157e308,
/// not its 309 digits).
fn short(x: f64) -> String {
    let magnitude = x.abs();
    if magnitude != 0.0 && !(1e-6..1e9).contains(&magnitude) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
