//! What went wrong while loading a scene, and where.

use super::source::Origin;
use core::fmt;
use spotlight::__message as message;
use spotlight::InvalidField;

/// A loading error: where it is (the file, 1-based line and column, in characters) and what it
/// is. Its `Display` is one line: `file:line:column: message`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct SceneError {
    /// The file's name as its [`Source`](super::Source) gave it (its end, if long); empty for
    /// the text given to [`Scene::load`](super::Scene::load).
    pub file: FileName,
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
    /// The first line is not `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`, and the
    /// text is not an X3D XML document: its root element is not `X3D` (the position is the
    /// root's), or its `version` is missing or not 3.x or 4.x (the position is the value's).
    Header,
    /// The header says VRML 1.0, a different language that this crate does not read.
    Vrml1,
    /// An X3D XML document, in a build without the `xml` feature (which reads it).
    XmlNotEnabled,
    /// The bytes are gzip-compressed (`.wrz`, `.x3dz`, a compressed `.wrl`): decompress first.
    Gzip,
    /// The bytes are not UTF-8 (the position is that of the first invalid byte).
    NotUtf8,
    /// The grammar allows something else here.
    Unexpected {
        /// What the grammar allows.
        expected: Expected,
        /// What the input holds.
        found: Found,
    },
    /// A field the node type does not have: always an error when it is one edit away from one
    /// of the node's own fields (`suggestion`), otherwise only when loading strictly.
    UnknownField {
        /// The node type, e.g. `"SpotLight"`, or a PROTO's name.
        node: Found,
        /// The field name as written.
        field: Found,
        /// The node's field it nearly spells.
        suggestion: Option<Found>,
    },
    /// `IS` outside a PROTO body, or naming a field the PROTO does not declare.
    BadIs(Found),
    /// A Transform whose composition with its ancestors overflows `f32` (the position is the
    /// Transform's).
    TransformOverflow,
    /// `USE` of a name that no earlier `DEF` defines.
    UndefinedName(Found),
    /// A string without its closing quote (the position is the opening quote).
    UnterminatedString,
    /// More SpotLights than the scene holds.
    TooManyLights {
        /// The scene's capacity.
        capacity: usize,
    },
    /// More DEF names in scope than the [`Workspace`](super::Workspace) holds.
    TooManyNames {
        /// The workspace's capacity.
        capacity: usize,
    },
    /// More light-graph entries (lights, the nodes holding them and their placements) than the
    /// [`Workspace`](super::Workspace) holds.
    TooManyNodes {
        /// The workspace's capacity.
        capacity: usize,
    },
    /// More PROTO declarations in scope, or more included files, than the loader holds.
    TooManyProtos {
        /// The capacity ([`MAX_PROTOS`](super::MAX_PROTOS) or [`MAX_FILES`](super::MAX_FILES)).
        capacity: usize,
    },
    /// More PROTO instances in one load than [`MAX_INSTANCES`](super::MAX_INSTANCES).
    TooManyInstances {
        /// The limit.
        limit: usize,
    },
    /// Nodes, brackets, PROTO instances or Inlines nested deeper than the loader follows.
    TooDeep {
        /// The deepest nesting allowed.
        limit: usize,
    },
    /// A number beyond the range of `f32` (or of `i32` for an SFInt32).
    NumberOutOfRange(Found),
    /// A SpotLight field out of its range (the position is the field's value).
    InvalidLight(InvalidField),
    /// An XML document (`.x3d`) that is not well-formed XML.
    Xml(XmlError),
}

/// What makes an XML document malformed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum XmlError {
    /// Not well-formed: in `construct`, `problem`, at the character `found`.
    Malformed {
        /// What was being read.
        construct: XmlConstruct,
        /// What is wrong with it.
        problem: XmlProblem,
        /// The character there, or the end of the input.
        found: Found,
    },
    /// A close tag naming another element than the one open (the position is the close tag's).
    Mismatched {
        /// The open element's name.
        open: Found,
        /// The name the close tag gives.
        close: Found,
    },
    /// The input ends inside an element.
    Unclosed {
        /// The open element's name.
        open: Found,
    },
}

/// The XML construct a malformed document breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum XmlConstruct {
    /// `<?xml version="1.0"?>`.
    Declaration,
    /// `<!-- … -->`.
    Comment,
    /// `<?target …?>`.
    ProcessingInstruction,
    /// `<!DOCTYPE …>`.
    Doctype,
    /// `<!ENTITY …>` in a DOCTYPE.
    EntityDeclaration,
    /// A start or close tag.
    Element,
    /// An attribute, `name="value"`.
    Attribute,
    /// `<![CDATA[ … ]]>`.
    Cdata,
    /// Text between elements.
    Text,
    /// Markup that starts no XML construct (`<!` alone, a second root element, text after it).
    Markup,
}

/// What is wrong in a malformed XML construct.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum XmlProblem {
    /// The input ends inside it.
    End,
    /// A name (of an element, an attribute, a target) is not an XML name.
    Name,
    /// A character that XML does not allow.
    Character,
    /// Another character was expected: this one.
    Expected(u8),
    /// Another character was expected: one of these.
    ExpectedOneOf(&'static [u8]),
    /// A quote (`"` or `'`) was expected.
    Quote,
    /// Whitespace was expected.
    Space,
    /// This text was expected.
    Text(&'static str),
    /// A malformed entity or character reference.
    Reference,
    /// A malformed external id (`SYSTEM` or `PUBLIC` and their literals).
    ExternalId,
    /// `--` inside a comment.
    DoubleHyphen,
    /// A comment ending in `-`.
    CommentEnd,
    /// `]]>` in text.
    CdataEnd,
    /// Nothing that can stand here.
    Unknown,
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
    /// The end of an XML attribute value (nothing more after the field's value).
    EndOfValue,
    /// An XML attribute the element needs, e.g. a `ProtoInstance`'s `name`.
    Attribute(&'static str),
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
    /// A quoted string (in an XML attribute, the value as written).
    SFString,
    /// A quoted string or a bracketed list of them.
    MFString,
    /// Any field value (a field the loader skips).
    Any,
}

/// An excerpt of the input (at most 24 bytes, cut at a character boundary), or the end of input.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Found {
    /// The input ended.
    EndOfInput,
    /// An XML attribute value ended.
    EndOfValue,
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
    /// The error `kind` at `at`.
    pub(crate) fn at_origin(at: Origin<'_>, kind: SceneErrorKind) -> Self {
        let (line, column) = at.line_column();
        SceneError {
            file: FileName::new(at.file),
            line,
            column,
            kind,
        }
    }
}

/// The end of a file name, at most [`FileName::CAPACITY`] bytes, copied so that errors outlive
/// it.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct FileName {
    bytes: [u8; FileName::CAPACITY],
    len: u8,
    truncated: bool,
}

impl FileName {
    /// The most bytes a file name keeps (its end: the file, not the folders).
    pub const CAPACITY: usize = 64;

    fn new(name: &str) -> Self {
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
    pub fn as_str(&self) -> &str {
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

message!(FieldType, |t, f| {
    match t {
        FieldType::SFBool => out!(f, "an SFBool (TRUE or FALSE)"),
        FieldType::SFFloat => out!(f, "an SFFloat (a number)"),
        FieldType::SFInt32 => out!(f, "an SFInt32 (an integer)"),
        FieldType::SFRotation => out!(f, "an SFRotation (four numbers: axis and angle)"),
        FieldType::SFVec3f => out!(f, "an SFVec3f (three numbers)"),
        FieldType::SFString => out!(f, "an SFString (a quoted string)"),
        FieldType::MFString => out!(f, "an MFString (quoted strings)"),
        FieldType::Any => out!(f, "a field value"),
    }
});

message!(Expected, |expected, f| {
    match expected {
        Expected::Token => out!(f, "a token"),
        Expected::Statement => out!(f, "a node, DEF, USE, ROUTE, PROTO or EXTERNPROTO"),
        Expected::Node => out!(f, "a node, DEF, USE or NULL"),
        Expected::NodeOrCloseBracket => out!(f, "a node, DEF, USE, NULL or `]`"),
        Expected::Name => out!(f, "a name"),
        Expected::FieldOrCloseBrace => out!(f, "a field name or `}}`"),
        Expected::OpenBrace => out!(f, "`{{`"),
        Expected::CloseBrace => out!(f, "`}}`"),
        Expected::OpenBracket => out!(f, "`[`"),
        Expected::CloseBracket => out!(f, "`]`"),
        Expected::String => out!(f, "a quoted string"),
        Expected::Keyword(k) => out!(f, "`{}`", k),
        Expected::Value(t) => out!(f, "{}", t),
        Expected::EndOfValue => out!(f, "the end of the attribute value"),
        Expected::Attribute(name) => out!(f, "the attribute `{}`", name),
    }
});

message!(SceneErrorKind, |kind, f| {
    match kind {
        SceneErrorKind::Header => out!(
            f,
            "expected the header `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`, \
             or an XML root element `<X3D version=\"3.x\">` or `\"4.x\"`"
        ),
        SceneErrorKind::Vrml1 => out!(
            f,
            "this is VRML 1.0, which this crate does not read (VRML97 is V2.0)"
        ),
        SceneErrorKind::Gzip => out!(f, "gzip-compressed: decompress it first"),
        SceneErrorKind::XmlNotEnabled => out!(
            f,
            "an X3D XML document: this build reads the classic encoding only (the `xml` feature reads XML)"
        ),
        SceneErrorKind::NotUtf8 => out!(f, "the input is not UTF-8"),
        SceneErrorKind::Unexpected { expected, found } => {
            out!(f, "expected {}, found {}", expected, found)
        }
        SceneErrorKind::UnknownField {
            node,
            field,
            suggestion,
        } => {
            match node {
                Found::Text(node) => out!(f, "{} has no field {}", node, field),
                _ => out!(f, "the node has no field {}", field),
            }
            if let Some(s) = suggestion {
                out!(f, "; did you mean {}?", s);
            }
        }
        SceneErrorKind::BadIs(name) => out!(
            f,
            "IS {} names no field of an enclosing PROTO's interface",
            name
        ),
        SceneErrorKind::TransformOverflow => out!(
            f,
            "this Transform, composed with its ancestors, overflows the range of f32"
        ),
        SceneErrorKind::UndefinedName(name) => {
            out!(f, "USE of {}, which no earlier DEF defines", name)
        }
        SceneErrorKind::UnterminatedString => out!(f, "a string without its closing quote"),
        SceneErrorKind::TooManyLights { capacity } => out!(
            f,
            "more SpotLights than the scene's capacity of {}",
            capacity
        ),
        SceneErrorKind::TooManyNames { capacity } => out!(
            f,
            "more DEF names in scope than the workspace's capacity of {}",
            capacity
        ),
        SceneErrorKind::TooManyNodes { capacity } => out!(
            f,
            "more lights, nodes holding them and their USEs than the workspace's capacity of {}",
            capacity
        ),
        SceneErrorKind::TooManyProtos { capacity } => out!(
            f,
            "more PROTO declarations or included files than the loader's capacity of {}",
            capacity
        ),
        SceneErrorKind::TooManyInstances { limit } => out!(
            f,
            "more PROTO instances than the loader's limit of {}",
            limit
        ),
        SceneErrorKind::TooDeep { limit } => {
            out!(f, "nested deeper than the loader's limit of {}", limit)
        }
        SceneErrorKind::NumberOutOfRange(n) => out!(
            f,
            "{} is beyond the range of the field's number type",
            n
        ),
        SceneErrorKind::InvalidLight(e) => out!(f, "SpotLight {}", e),
        SceneErrorKind::Xml(e) => out!(f, "{}", e),
    }
});

message!(XmlConstruct, |construct, f| {
    match construct {
        XmlConstruct::Declaration => out!(f, "the XML declaration"),
        XmlConstruct::Comment => out!(f, "a comment"),
        XmlConstruct::ProcessingInstruction => out!(f, "a processing instruction"),
        XmlConstruct::Doctype => out!(f, "the DOCTYPE"),
        XmlConstruct::EntityDeclaration => out!(f, "an entity declaration"),
        XmlConstruct::Element => out!(f, "a tag"),
        XmlConstruct::Attribute => out!(f, "an attribute"),
        XmlConstruct::Cdata => out!(f, "a CDATA section"),
        XmlConstruct::Text => out!(f, "text"),
        XmlConstruct::Markup => out!(f, "markup"),
    }
});

/// An ASCII byte the tokenizer names, escaped as Rust escapes a `char` (`\"`, `\'`).
#[derive(Clone, Copy)]
struct Ascii(u8);

impl fmt::Display for Ascii {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&char::from(self.0).escape_default(), f)
    }
}

#[cfg(feature = "defmt")]
impl defmt::Format for Ascii {
    fn format(&self, f: defmt::Formatter<'_>) {
        for c in char::from(self.0).escape_default() {
            defmt::write!(f, "{=char}", c);
        }
    }
}

message!(XmlProblem, |problem, f| {
    match problem {
        XmlProblem::End => out!(f, "it is not finished"),
        XmlProblem::Name => out!(f, "expected an XML name"),
        XmlProblem::Character => out!(f, "a character XML does not allow"),
        XmlProblem::Expected(b) => out!(f, "expected `{}`", Ascii(*b)),
        XmlProblem::ExpectedOneOf(bytes) => {
            out!(f, "expected ");
            for (i, &b) in bytes.iter().enumerate() {
                let separator = match i {
                    0 => "",
                    _ if i + 1 == bytes.len() => " or ",
                    _ => ", ",
                };
                out!(f, "{}`{}`", separator, Ascii(b));
            }
        }
        XmlProblem::Quote => out!(f, "expected a quote (`\"` or `'`)"),
        XmlProblem::Space => out!(f, "expected whitespace"),
        XmlProblem::Text(t) => out!(f, "expected `{}`", t),
        XmlProblem::Reference => out!(f, "a malformed entity or character reference"),
        XmlProblem::ExternalId => out!(f, "a malformed SYSTEM or PUBLIC id"),
        XmlProblem::DoubleHyphen => out!(f, "`--` inside it"),
        XmlProblem::CommentEnd => out!(f, "it ends in `-`"),
        XmlProblem::CdataEnd => out!(f, "`]]>` inside it"),
        XmlProblem::Unknown => out!(f, "nothing can start here"),
    }
});

message!(XmlError, |e, f| {
    match e {
        XmlError::Malformed {
            construct,
            problem,
            found,
        } => out!(
            f,
            "malformed XML in {}: {}, found {}",
            construct,
            problem,
            found
        ),
        XmlError::Mismatched { open, close } => out!(
            f,
            "malformed XML: the close tag {} does not close the element {}",
            close,
            open
        ),
        XmlError::Unclosed { open } => out!(
            f,
            "malformed XML: the input ends inside the element {}",
            open
        ),
    }
});

message!(SceneError, |e, f| {
    if !e.file.as_str().is_empty() {
        out!(f, "{}:", e.file);
    }
    out!(f, "{}:{}: {}", e.line, e.column, e.kind);
});

impl core::error::Error for SceneError {}
