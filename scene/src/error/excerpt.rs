//! The excerpts an error quotes: text of the input and the file's name, copied so that an error
//! outlives the text it was read from.

use core::fmt;
use spotlight::__message as message;

/// An excerpt of the input (at most 24 bytes, cut at a character boundary), or the end of input.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Found {
    /// The input ended.
    EndOfInput,
    /// An XML attribute value ended.
    EndOfValue,
    /// The text found.
    Text(Excerpt),
}

/// Up to [`Excerpt::CAPACITY`] bytes of the input, copied so that errors outlive it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) struct Excerpt {
    bytes: [u8; Excerpt::CAPACITY],
    len: u8,
    truncated: bool,
}

impl Excerpt {
    /// The most bytes an excerpt keeps.
    pub(crate) const CAPACITY: usize = 24;

    fn new(text: &str) -> Self {
        let mut len = text.len().min(Self::CAPACITY);
        while !text.is_char_boundary(len) {
            len -= 1;
        }
        let mut bytes = [0; Self::CAPACITY];
        bytes[..len].copy_from_slice(&text.as_bytes()[..len]);
        Excerpt {
            bytes,
            len: len as u8,
            truncated: len < text.len(),
        }
    }

    /// The text kept.
    pub(crate) fn as_str(&self) -> &str {
        // The bytes are a prefix of a `str` cut at a character boundary.
        core::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("")
    }
}

impl Found {
    pub(crate) fn text(text: &str) -> Self {
        Found::Text(Excerpt::new(text))
    }

    pub(crate) fn character(c: char) -> Self {
        let mut buf = [0; 4];
        Found::text(c.encode_utf8(&mut buf))
    }
}

/// The end of a file name, at most [`FileName::CAPACITY`] bytes, copied so that errors outlive
/// it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) struct FileName {
    bytes: [u8; FileName::CAPACITY],
    len: u8,
    truncated: bool,
}

impl FileName {
    /// The most bytes a file name keeps (its end: the file, not the folders).
    pub(crate) const CAPACITY: usize = 64;

    pub(super) fn new(name: &str) -> Self {
        let mut start = name.len().saturating_sub(Self::CAPACITY);
        while !name.is_char_boundary(start) {
            start += 1;
        }
        let kept = &name.as_bytes()[start..];
        let mut bytes = [0; Self::CAPACITY];
        bytes[..kept.len()].copy_from_slice(kept);
        FileName {
            bytes,
            len: kept.len() as u8,
            truncated: start > 0,
        }
    }

    /// The name kept (empty for an unnamed text).
    pub(crate) fn as_str(&self) -> &str {
        // The bytes are a suffix of a `str` cut at a character boundary.
        core::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("")
    }
}

impl fmt::Debug for FileName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for FileName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.truncated {
            f.write_str("…")?;
        }
        f.write_str(self.as_str())
    }
}

/// The name, `...` first when its start was cut.
#[cfg(feature = "defmt")]
impl defmt::Format for FileName {
    fn format(&self, f: defmt::Formatter<'_>) {
        if self.truncated {
            defmt::write!(f, "...");
        }
        defmt::write!(f, "{=str}", self.as_str());
    }
}

impl fmt::Debug for Excerpt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for Excerpt {
    /// The text with control characters escaped (`\n`, `\u{7f}`), so a message stays one line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.as_str().chars() {
            if c.is_control() {
                write!(f, "{}", c.escape_default())?;
            } else {
                fmt::Write::write_char(f, c)?;
            }
        }
        if self.truncated {
            f.write_str("…")?;
        }
        Ok(())
    }
}

impl fmt::Debug for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Found::EndOfInput => f.write_str("EndOfInput"),
            Found::EndOfValue => f.write_str("EndOfValue"),
            Found::Text(e) => fmt::Debug::fmt(e, f),
        }
    }
}

/// The text, `...` last when it was cut.
#[cfg(feature = "defmt")]
impl defmt::Format for Excerpt {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "{=str}", self.as_str());
        if self.truncated {
            defmt::write!(f, "...");
        }
    }
}

message!(Found, |found, f| {
    match found {
        Found::EndOfInput => out!(f, "the end of the input"),
        Found::EndOfValue => out!(f, "the end of the attribute value"),
        Found::Text(e) => out!(f, "`{}`", e),
    }
});
