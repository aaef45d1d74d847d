//! LED maps: where each LED of a strip, panel or installation sits, as LED-mapping tools write
//! them.
//!
//! Two forms are read, told apart by their first character (after a UTF-8 byte-order mark and
//! whitespace):
//!
//! - **JSON** (`[` first): an array of `[x, y, z]` arrays of numbers, the form Pixelblaze-style
//!   mappers write, pretty-printed or on one line. `[x, y]` entries are a flat map (z = 0); every
//!   entry has the same count. JSON has no NaN, infinities or trailing commas, and neither has a
//!   map: they are errors.
//! - **CSV** (anything else): a header row naming columns `x`, `y` and `z` (any case, in any
//!   order, quoted or not), then one row per LED. Other columns (an index, a name) are ignored;
//!   every row has as many fields as the header. Fields may be quoted (RFC 4180, on one line).
//!   Lines may end in LF, CRLF or CR alone (as old Mac tools write); blank lines are skipped.
//!
//! LEDs are numbered from 0 in the file's order, as the checker's `led` column numbers them.
//! Each coordinate is multiplied by its [`Unit`] in metres (VRML's unit of length) and by the
//! map's scale, then rounded to the point format; a point outside its range
//! ([`POINT_MIN`](spotlight::POINT_MIN), [`POINT_MAX`](spotlight::POINT_MAX)) is an error, as is a value that is not a finite number. An
//! error names the LED and where it is written (line and column for JSON, line for CSV; a line
//! ends at LF, CRLF or a CR alone in both forms).
//!
//! Both readers are linear in the file: an LED's line and column are found only for an error. An error's message is one line and
//! bounded: what it quotes from the file is an excerpt of at most about 80 characters, with
//! control characters and escape sequences shown escaped (`\r`, `\u{1b}`) and a long number
//! or header shortened to its start, its end and its length.

mod csv;
mod entry;
mod error;
mod json;

pub use error::{At, MapError, MapErrorKind};

use crate::files::read_limited;
use entry::line_column;
use spotlight::{try_point_from_f64, Point};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// The unit a map's coordinates are written in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Unit {
    /// Metres, VRML's unit of length (`m`): the default.
    #[default]
    Metre,
    /// Centimetres (`cm`).
    Centimetre,
    /// Millimetres (`mm`).
    Millimetre,
    /// Inches (`in`), 25.4 mm.
    Inch,
}

impl Unit {
    /// One unit in metres.
    pub const fn metres(self) -> f64 {
        match self {
            Unit::Metre => 1.0,
            Unit::Centimetre => 0.01,
            Unit::Millimetre => 0.001,
            Unit::Inch => 0.0254,
        }
    }

    /// The unit's symbol: `m`, `cm`, `mm` or `in`.
    pub const fn symbol(self) -> &'static str {
        match self {
            Unit::Metre => "m",
            Unit::Centimetre => "cm",
            Unit::Millimetre => "mm",
            Unit::Inch => "in",
        }
    }
}

/// `m`, `cm`, `mm` or `in`.
impl FromStr for Unit {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        [Unit::Metre, Unit::Centimetre, Unit::Millimetre, Unit::Inch]
            .into_iter()
            .find(|u| u.symbol() == s)
            .ok_or_else(|| format!("unknown unit {s:?}; allowed: m, cm, mm, in"))
    }
}

/// An LED map file, its unit and its scale: what [`read`](Self::read) turns into points.
///
/// ```no_run
/// use spotlight_bake::{LedMap, Unit};
///
/// let points = LedMap::new("leds.json").unit(Unit::Millimetre).read()?;
/// # Ok::<(), spotlight_bake::MapError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LedMap {
    path: PathBuf,
    unit: Unit,
    scale: f64,
}

impl LedMap {
    /// The map at `path`, in metres, unscaled.
    pub fn new(path: impl Into<PathBuf>) -> Self {
        LedMap {
            path: path.into(),
            unit: Unit::Metre,
            scale: 1.0,
        }
    }

    /// The unit its coordinates are written in.
    pub fn unit(self, unit: Unit) -> Self {
        LedMap { unit, ..self }
    }

    /// A factor applied after the unit (a scale model, a map normalised to [0, 1]): finite and
    /// not 0 (a negative scale mirrors the map).
    pub fn scale(self, scale: f64) -> Self {
        LedMap { scale, ..self }
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The map's unit and scale, as the generated source's comment names them.
    pub(crate) fn unit_and_scale(&self) -> (Unit, f64) {
        (self.unit, self.scale)
    }

    /// Reads the file and converts its LEDs to points, in the file's order.
    pub fn read(&self) -> Result<Vec<Point>, MapError> {
        let name = self.path.to_string_lossy().into_owned();
        let fail = |kind| MapError {
            file: name.clone(),
            at: None,
            kind,
        };
        let bytes = File::open(&self.path)
            .and_then(read_limited)
            .map_err(|e| fail(MapErrorKind::Io(e.to_string())))?
            .ok_or_else(|| fail(MapErrorKind::TooLarge))?;
        let text = String::from_utf8(bytes).map_err(|_| fail(MapErrorKind::NotUtf8))?;
        parse(&text, self.unit, self.scale).map_err(|e| MapError { file: name, ..e })
    }
}

/// Parses a map's text (JSON or CSV, see the [module docs](self)) into points, in the text's
/// order, each coordinate × `unit` × `scale` in metres.
pub fn parse(text: &str, unit: Unit, scale: f64) -> Result<Vec<Point>, MapError> {
    if !scale.is_finite() || scale == 0.0 {
        return Err(MapError {
            file: String::new(),
            at: None,
            kind: MapErrorKind::Scale(scale),
        });
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let is_json = text.trim_start().starts_with('[');
    let entries = if is_json {
        json::read(text)?
    } else {
        csv::read(text)?
    };
    if entries.is_empty() {
        return Err(MapError {
            file: String::new(),
            at: None,
            kind: MapErrorKind::Empty,
        });
    }
    entries
        .iter()
        .enumerate()
        .map(|(index, entry)| {
            let metres = entry.xyz.map(|c| c * unit.metres() * scale);
            try_point_from_f64(metres).ok_or_else(|| {
                // The position is found only now, for the error.
                let (line, column) = if is_json {
                    let (line, column) = line_column(text, entry.at);
                    (line, Some(column))
                } else {
                    (entry.at, None)
                };
                MapError {
                    file: String::new(),
                    at: Some(At {
                        led: index,
                        line,
                        column,
                    }),
                    kind: MapErrorKind::OutOfRange(metres),
                }
            })
        })
        .collect()
}
