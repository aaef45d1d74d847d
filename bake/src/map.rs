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
//! ([`POINT_MIN`], [`POINT_MAX`]) is an error, as is a value that is not a finite number. An
//! error names the LED and where it is written (line and column for JSON, line for CSV; a line
//! ends at LF, CRLF or a CR alone in both forms).
//!
//! Both readers are linear in the file: an LED's line and column are found only for an error. An error's message is one line and
//! bounded: what it quotes from the file is an excerpt of at most about 80 characters, with
//! control characters and escape sequences shown escaped (`\r`, `\u{1b}`) and a long number
//! or header shortened to its start, its end and its length.
use crate::files::read_limited;
use crate::text::{escape, excerpt};
use spotlight::{try_point_from_f64, Point, POINT_MAX, POINT_MIN};
use std::borrow::Cow;
use std::fmt;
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
    let entries = if is_json { json(text)? } else { csv(text)? };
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

/// One LED as written: its coordinates (in the map's unit) and where its entry starts (in JSON
/// its byte offset, whose line and column [`line_column`] finds for an error; in CSV its line).
struct Entry {
    xyz: [f64; 3],
    at: usize,
}

/// The 1-based line and column (in characters) of byte `offset` of `text`, a line ending at LF,
/// CRLF or a CR alone. One pass over the text before `offset`: for an error only.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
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

/// A bad map: the file, the LED and where it is written (if the error is at one), and what
/// is wrong. Its `Display` is one line, `file:line[:column]: LED i: message`.
#[derive(Clone, Debug, PartialEq)]
pub struct MapError {
    /// The file's path as given (empty for text given to [`parse`]).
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

/// A coordinate as written: a finite number, or the error for `axis`.
fn coordinate(axis: char, value: &str) -> Result<f64, MapErrorKind> {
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

/// The JSON form: `[` entries `]`, each entry `[x, y, z]` or `[x, y]`.
fn json(text: &str) -> Result<Vec<Entry>, MapError> {
    let mut p = Json {
        text,
        at: 0,
        led: 0,
    };
    let mut entries = Vec::new();
    let mut first = None;
    p.expect('[', "`[`, the start of the map's array")?;
    p.skip_space();
    if !p.eat(']') {
        loop {
            p.skip_space();
            let (entry, count) = p.entry(first)?;
            first.get_or_insert(count);
            entries.push(entry);
            p.skip_space();
            if p.eat(']') {
                break;
            }
            p.expect(',', "`,` or `]` after an LED")?;
            let comma = p.at - 1;
            p.skip_space();
            if p.peek() == Some(']') {
                p.at = comma;
                return Err(p.trailing_comma("another LED after this `,`"));
            }
            p.led += 1;
        }
    }
    p.skip_space();
    if p.at < text.len() {
        p.led = entries.len();
        return Err(p.error("the end of the file after the map's array"));
    }
    Ok(entries)
}

/// A reader for the map's part of JSON, which knows the LED it is in.
struct Json<'t> {
    text: &'t str,
    at: usize,
    led: usize,
}

impl Json<'_> {
    /// The next character, if any.
    fn peek(&self) -> Option<char> {
        self.text[self.at..].chars().next()
    }

    /// JSON's whitespace: space, tab, line feed, carriage return.
    fn skip_space(&mut self) {
        let rest = &self.text[self.at..];
        self.at += rest.len() - rest.trim_start_matches([' ', '\t', '\n', '\r']).len();
    }

    /// Consumes `c` if it is next.
    fn eat(&mut self, c: char) -> bool {
        let next = self.peek() == Some(c);
        if next {
            self.at += c.len_utf8();
        }
        next
    }

    /// Consumes `c`, or fails saying `expected`.
    fn expect(&mut self, c: char, expected: &'static str) -> Result<(), MapError> {
        self.skip_space();
        if self.eat(c) {
            Ok(())
        } else {
            Err(self.error(expected))
        }
    }

    /// An error here, in the current LED.
    fn at_error(&self, kind: MapErrorKind) -> MapError {
        let (line, column) = line_column(self.text, self.at);
        MapError {
            file: String::new(),
            at: Some(At {
                led: self.led,
                line,
                column: Some(column),
            }),
            kind,
        }
    }

    /// "expected …, found …" here.
    fn error(&self, expected: &'static str) -> MapError {
        self.at_error(MapErrorKind::Json {
            expected,
            found: self.token(),
        })
    }

    /// A `,` here before a `]`.
    fn trailing_comma(&self, expected: &'static str) -> MapError {
        self.at_error(MapErrorKind::Json {
            expected,
            found: "`]` (JSON allows no trailing comma)".into(),
        })
    }

    /// What is written at the reader's position, for an error: a token, cut short.
    fn token(&self) -> String {
        let rest = &self.text[self.at..];
        let Some(c) = rest.chars().next() else {
            return "the end of the file".into();
        };
        let word: String = if c.is_alphanumeric() || "+-.".contains(c) {
            rest.chars()
                .take_while(|c| c.is_alphanumeric() || "+-.".contains(*c))
                .take(24)
                .collect()
        } else {
            c.into()
        };
        format!("`{}`", excerpt(&word))
    }

    /// One LED, `[x, y, z]` or `[x, y]`, and its count; `first` is the first LED's count.
    fn entry(&mut self, first: Option<usize>) -> Result<(Entry, usize), MapError> {
        let start = self.at;
        self.expect('[', "`[`, the start of an LED's [x, y, z]")?;
        let mut xyz = [0.0; 3];
        let mut count = 0;
        self.skip_space();
        if !self.eat(']') {
            loop {
                self.skip_space();
                let axis = ['x', 'y', 'z', '?'][count.min(3)];
                let value = self.number(axis)?;
                if let Some(c) = xyz.get_mut(count) {
                    *c = value;
                }
                count += 1;
                self.skip_space();
                if self.eat(']') {
                    break;
                }
                self.expect(',', "`,` or `]` after a coordinate")?;
                let comma = self.at - 1;
                self.skip_space();
                if self.peek() == Some(']') {
                    self.at = comma;
                    return Err(self.trailing_comma("a number after this `,`"));
                }
            }
        }
        if !matches!(count, 2 | 3) || first.is_some_and(|n| n != count) {
            self.at = start;
            return Err(self.at_error(MapErrorKind::Coordinates {
                found: count,
                first,
            }));
        }
        Ok((Entry { xyz, at: start }, count))
    }

    /// A JSON number (other values, and the NaN and Infinity some tools write, are errors).
    fn number(&mut self, axis: char) -> Result<f64, MapError> {
        let rest = &self.text[self.at..];
        let len = json_number(rest.as_bytes());
        if len == 0 {
            let word = self.token();
            let bare = word.trim_matches('`');
            let kind = if ["NaN", "Infinity", "-Infinity", "+Infinity"].contains(&bare) {
                MapErrorKind::NotFinite {
                    axis,
                    value: bare.into(),
                }
            } else {
                let found = match rest.chars().next() {
                    Some('"') => "a string".into(),
                    Some('[') => "an array".into(),
                    Some('{') => "an object".into(),
                    _ => word,
                };
                MapErrorKind::Json {
                    expected: "a number",
                    found,
                }
            };
            return Err(self.at_error(kind));
        }
        let value = coordinate(axis, &rest[..len]).map_err(|kind| self.at_error(kind))?;
        self.at += len;
        Ok(value)
    }
}

/// The length of the JSON number at the start of `s` (RFC 8259:
/// `-? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?`), or 0 if none starts there.
fn json_number(s: &[u8]) -> usize {
    let digits = |from: usize| {
        s[from.min(s.len())..]
            .iter()
            .take_while(|b| b.is_ascii_digit())
            .count()
    };
    let mut i = usize::from(s.first() == Some(&b'-'));
    match s.get(i) {
        Some(b'0') => i += 1,
        Some(b'1'..=b'9') => i += digits(i),
        _ => return 0,
    }
    if s.get(i) == Some(&b'.') {
        let n = digits(i + 1);
        if n == 0 {
            return 0;
        }
        i += 1 + n;
    }
    if matches!(s.get(i), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(s.get(i + 1), Some(b'+' | b'-')));
        let n = digits(i + 1 + sign);
        if n == 0 {
            return 0;
        }
        i += 1 + sign + n;
    }
    i
}

/// The lines of `text` and their numbers (from 1), a line ending at LF, CRLF or a CR alone.
fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let mut rest = Some(text);
    let mut number = 0usize;
    std::iter::from_fn(move || {
        let s = rest?;
        number = number.saturating_add(1);
        match s.bytes().position(|b| b == b'\n' || b == b'\r') {
            Some(end) => {
                let next = match s.as_bytes()[end..] {
                    [b'\r', b'\n', ..] => end + 2,
                    _ => end + 1,
                };
                rest = Some(&s[next..]);
                Some((number, &s[..end]))
            }
            None => {
                rest = None;
                Some((number, s))
            }
        }
    })
}

/// The CSV form: a header naming x, y and z, then a row per LED.
fn csv(text: &str) -> Result<Vec<Entry>, MapError> {
    let mut lines = lines(text).filter(|(_, l)| !l.trim().is_empty());
    let error = |led, line, kind| MapError {
        file: String::new(),
        at: Some(At {
            led,
            line,
            column: None,
        }),
        kind,
    };
    let Some((header_line, header)) = lines.next() else {
        return Ok(Vec::new());
    };
    let mut names = Vec::new();
    fields(header, &mut names).map_err(|why| error(0, header_line, MapErrorKind::Header(why)))?;
    let mut columns = [0; 3];
    for (column, axis) in columns.iter_mut().zip(["x", "y", "z"]) {
        let mut found = names
            .iter()
            .enumerate()
            .filter(|(_, n)| n.trim().eq_ignore_ascii_case(axis));
        *column = match (found.next(), found.next()) {
            (Some((i, _)), None) => i,
            (None, _) => {
                let why = format!(
                    "the header row has no column `{axis}` (it names: {})",
                    excerpt(&names.join(", "))
                );
                return Err(error(0, header_line, MapErrorKind::Header(why)));
            }
            (Some(_), Some(_)) => {
                let why = format!("the header row names column `{axis}` twice");
                return Err(error(0, header_line, MapErrorKind::Header(why)));
            }
        };
    }
    let width = names.len();
    let mut entries = Vec::new();
    let mut row = Vec::with_capacity(width);
    for (led, (line, text)) in lines.enumerate() {
        fields(text, &mut row).map_err(|why| error(led, line, MapErrorKind::Csv(why)))?;
        if row.len() != width {
            return Err(error(
                led,
                line,
                MapErrorKind::Ragged {
                    found: row.len(),
                    header: width,
                },
            ));
        }
        let mut xyz = [0.0; 3];
        for ((c, &column), axis) in xyz.iter_mut().zip(&columns).zip(['x', 'y', 'z']) {
            *c = coordinate(axis, row[column].trim()).map_err(|kind| error(led, line, kind))?;
        }
        entries.push(Entry { xyz, at: line });
    }
    Ok(entries)
}

/// A CSV line's fields, into `out` (cleared first): RFC 4180 on one line, a field in double
/// quotes may hold commas, and `""` in it is a quote. Or why the line is not CSV, quoting it in
/// an excerpt.
fn fields<'t>(line: &'t str, out: &mut Vec<Cow<'t, str>>) -> Result<(), String> {
    out.clear();
    let mut rest = line;
    loop {
        let Some(quoted) = rest.trim_start().strip_prefix('"') else {
            match rest.split_once(',') {
                Some((field, next)) => {
                    out.push(Cow::Borrowed(field));
                    rest = next;
                    continue;
                }
                None => {
                    out.push(Cow::Borrowed(rest));
                    return Ok(());
                }
            }
        };
        let mut field = String::new();
        let mut chars = quoted.char_indices();
        let end = loop {
            match chars.next() {
                Some((i, '"')) if quoted[i + 1..].starts_with('"') => {
                    chars.next();
                    field.push('"');
                }
                Some((i, '"')) => break i + 1,
                Some((_, c)) => field.push(c),
                None => {
                    return Err(format!(
                        "a quoted field does not end on its line (`\"{}`)",
                        excerpt(quoted)
                    ))
                }
            }
        };
        out.push(Cow::Owned(field));
        let after = quoted[end..].trim_start();
        match after.strip_prefix(',') {
            Some(next) => rest = next,
            None => match after.chars().next() {
                None => return Ok(()),
                Some(c) => {
                    return Err(format!(
                        "`{}` follows a quoted field's closing quote; a quoted field ends at \
                         `\",` or the line's end",
                        excerpt(c.encode_utf8(&mut [0; 4]))
                    ))
                }
            },
        }
    }
}
