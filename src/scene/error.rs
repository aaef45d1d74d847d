//! What went wrong while loading a scene, and where.

use crate::InvalidField;
use core::fmt;

/// A loading error: where it is (1-based line and column, in characters) and what it is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct SceneError {
    /// The line, from 1.
    pub line: u32,
    /// The column in characters, from 1.
    pub column: u32,
    /// What is wrong there.
    pub kind: SceneErrorKind,
}

/// What is wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SceneErrorKind {
    /// The first line is not `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`.
    Header,
    /// The bytes are not UTF-8 (the position is that of the first invalid byte).
    NotUtf8,
    /// The grammar allows something else here.
    Unexpected {
        /// What the grammar allows.
        expected: Expected,
        /// What the input holds.
        found: Found,
    },
    /// A field the node type does not have.
    UnknownField {
        /// The node type, e.g. `"SpotLight"`.
        node: &'static str,
        /// The field name as written.
        field: Found,
    },
    /// `USE` of a name that no earlier `DEF` defines.
    UndefinedName(Found),
    /// A string without its closing quote (the position is the opening quote).
    UnterminatedString,
    /// More SpotLights than the scene holds.
    TooManyLights {
        /// The scene's capacity.
        capacity: usize,
    },
    /// More DEF'd nodes that place lights than the loader keeps.
    TooManyDefinitions {
        /// The loader's capacity.
        capacity: usize,
    },
    /// Nodes or brackets nested deeper than the loader follows.
    TooDeep {
        /// The deepest nesting allowed.
        limit: usize,
    },
    /// A number beyond the range of `f32` (or of `i32` for an SFInt32).
    NumberOutOfRange(Found),
    /// A SpotLight field out of its range (the position is the field's value).
    InvalidLight(InvalidField),
}

/// What the grammar allows where an error occurred.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Expected {
    /// Any token (a character that starts none was found).
    Token,
    /// A statement: a node, `DEF`, `USE`, `ROUTE`, `PROTO` or `EXTERNPROTO`.
    Statement,
    /// A node, `DEF`, `USE` or `NULL`.
    Node,
    /// A node, `DEF`, `USE`, `NULL` or `]`.
    NodeOrCloseBracket,
    /// A name (after `DEF`, `USE`, `PROTO`, …).
    Name,
    /// A field name or `}`.
    FieldOrCloseBrace,
    /// `{`.
    OpenBrace,
    /// `}`.
    CloseBrace,
    /// `[`.
    OpenBracket,
    /// `]`.
    CloseBracket,
    /// A quoted string.
    String,
    /// A keyword, e.g. `TO` in a ROUTE or `AS` in an IMPORT.
    Keyword(&'static str),
    /// A value of the given VRML field type.
    Value(FieldType),
}

/// The VRML field types the loader reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FieldType {
    /// `TRUE` or `FALSE`.
    SFBool,
    /// One number.
    SFFloat,
    /// One integer (decimal or `0x` hexadecimal).
    SFInt32,
    /// Four numbers: an axis and an angle in radians.
    SFRotation,
    /// Three numbers.
    SFVec3f,
    /// Any field value (a field the loader skips).
    Any,
}

/// An excerpt of the input (at most 24 bytes, cut at a character boundary), or the end of input.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Found {
    /// The input ended.
    EndOfInput,
    /// The text found.
    Text(Excerpt),
}

/// Up to [`Excerpt::CAPACITY`] bytes of the input, copied so that errors outlive it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Excerpt {
    bytes: [u8; Excerpt::CAPACITY],
    len: u8,
    truncated: bool,
}

impl Excerpt {
    /// The most bytes an excerpt keeps.
    pub const CAPACITY: usize = 24;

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
    pub fn as_str(&self) -> &str {
        // The bytes are a prefix of a `str` cut at a character boundary.
        core::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("")
    }

    /// Whether the original was longer than what is kept.
    pub fn is_truncated(&self) -> bool {
        self.truncated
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

impl SceneError {
    /// The error `kind` at byte offset `at` of `text`.
    pub(crate) fn at(text: &str, at: usize, kind: SceneErrorKind) -> Self {
        let before = &text.as_bytes()[..at.min(text.len())];
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
        // Characters, not bytes: count the bytes that start one.
        let column = 1 + before[line_start..]
            .iter()
            .filter(|&&b| b & 0xc0 != 0x80)
            .count();
        SceneError {
            line: line as u32,
            column: column as u32,
            kind,
        }
    }
}

impl fmt::Debug for Excerpt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for Excerpt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())?;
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
            Found::Text(e) => fmt::Debug::fmt(e, f),
        }
    }
}

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Found::EndOfInput => f.write_str("the end of the input"),
            Found::Text(e) => write!(f, "`{e}`"),
        }
    }
}

impl fmt::Display for FieldType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FieldType::SFBool => "an SFBool (TRUE or FALSE)",
            FieldType::SFFloat => "an SFFloat (a number)",
            FieldType::SFInt32 => "an SFInt32 (an integer)",
            FieldType::SFRotation => "an SFRotation (four numbers: axis and angle)",
            FieldType::SFVec3f => "an SFVec3f (three numbers)",
            FieldType::Any => "a field value",
        })
    }
}

impl fmt::Display for Expected {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expected::Token => f.write_str("a token"),
            Expected::Statement => f.write_str("a node, DEF, USE, ROUTE, PROTO or EXTERNPROTO"),
            Expected::Node => f.write_str("a node, DEF, USE or NULL"),
            Expected::NodeOrCloseBracket => f.write_str("a node, DEF, USE, NULL or `]`"),
            Expected::Name => f.write_str("a name"),
            Expected::FieldOrCloseBrace => f.write_str("a field name or `}`"),
            Expected::OpenBrace => f.write_str("`{`"),
            Expected::CloseBrace => f.write_str("`}`"),
            Expected::OpenBracket => f.write_str("`[`"),
            Expected::CloseBracket => f.write_str("`]`"),
            Expected::String => f.write_str("a quoted string"),
            Expected::Keyword(k) => write!(f, "`{k}`"),
            Expected::Value(t) => fmt::Display::fmt(t, f),
        }
    }
}

impl fmt::Display for SceneErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneErrorKind::Header => f.write_str(
                "expected the header `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`",
            ),
            SceneErrorKind::NotUtf8 => f.write_str("the input is not UTF-8"),
            SceneErrorKind::Unexpected { expected, found } => {
                write!(f, "expected {expected}, found {found}")
            }
            SceneErrorKind::UnknownField { node, field } => {
                write!(f, "{node} has no field {field}")
            }
            SceneErrorKind::UndefinedName(name) => {
                write!(f, "USE of {name}, which no earlier DEF defines")
            }
            SceneErrorKind::UnterminatedString => f.write_str("a string without its closing quote"),
            SceneErrorKind::TooManyLights { capacity } => {
                write!(f, "more SpotLights than the scene's capacity of {capacity}")
            }
            SceneErrorKind::TooManyDefinitions { capacity } => write!(
                f,
                "more DEF'd nodes placing lights than the loader's capacity of {capacity}"
            ),
            SceneErrorKind::TooDeep { limit } => {
                write!(f, "nested deeper than the loader's limit of {limit}")
            }
            SceneErrorKind::NumberOutOfRange(n) => {
                write!(f, "{n} is beyond the range of the field's number type")
            }
            SceneErrorKind::InvalidLight(e) => write!(f, "SpotLight {e}"),
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.kind)
    }
}

impl core::error::Error for SceneError {}
