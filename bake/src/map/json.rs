//! The JSON form: an array of `[x, y, z]` (or `[x, y]`) arrays of numbers.

use super::entry::{coordinate, line_column, Entry};
use super::error::{At, MapError, MapErrorKind};
use crate::text::excerpt;

/// The JSON form: `[` entries `]`, each entry `[x, y, z]` or `[x, y]`.
pub(super) fn read(text: &str) -> Result<Vec<Entry>, MapError> {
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
