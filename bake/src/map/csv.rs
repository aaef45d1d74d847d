//! The CSV form: a header naming `x`, `y` and `z`, then a row per LED.

use super::entry::{coordinate, Entry};
use super::error::{At, MapError, MapErrorKind};
use crate::text::excerpt;
use std::borrow::Cow;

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
pub(super) fn read(text: &str) -> Result<Vec<Entry>, MapError> {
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
