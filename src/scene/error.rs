//! What went wrong while loading a scene, and where.

use super::source::Origin;
use crate::InvalidField;
use core::fmt;

/// A loading error: where it is (the file, 1-based line and column, in characters) and what it
/// is. Its `Display` is one line: `file:line:column: message`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Found::EndOfInput => f.write_str("the end of the input"),
            Found::EndOfValue => f.write_str("the end of the attribute value"),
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
            FieldType::SFString => "an SFString (a quoted string)",
            FieldType::MFString => "an MFString (quoted strings)",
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
            Expected::EndOfValue => f.write_str("the end of the attribute value"),
            Expected::Attribute(name) => write!(f, "the attribute `{name}`"),
        }
    }
}

impl fmt::Display for SceneErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneErrorKind::Header => f.write_str(
                "expected the header `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`, \
                 or an XML root element `<X3D version=\"3.x\">` or `\"4.x\"`",
            ),
            SceneErrorKind::Vrml1 => {
                f.write_str("this is VRML 1.0, which this crate does not read (VRML97 is V2.0)")
            }
            SceneErrorKind::Gzip => f.write_str("gzip-compressed: decompress it first"),
            SceneErrorKind::XmlNotEnabled => f.write_str(
                "an X3D XML document: this build reads the classic encoding only (the `xml` feature reads XML)",
            ),
            SceneErrorKind::NotUtf8 => f.write_str("the input is not UTF-8"),
            SceneErrorKind::Unexpected { expected, found } => {
                write!(f, "expected {expected}, found {found}")
            }
            SceneErrorKind::UnknownField {
                node,
                field,
                suggestion,
            } => {
                match node {
                    Found::Text(node) => write!(f, "{node} has no field {field}")?,
                    _ => write!(f, "the node has no field {field}")?,
                }
                match suggestion {
                    Some(s) => write!(f, "; did you mean {s}?"),
                    None => Ok(()),
                }
            }
            SceneErrorKind::BadIs(name) => write!(
                f,
                "IS {name} names no field of an enclosing PROTO's interface"
            ),
            SceneErrorKind::TransformOverflow => f.write_str(
                "this Transform, composed with its ancestors, overflows the range of f32",
            ),
            SceneErrorKind::UndefinedName(name) => {
                write!(f, "USE of {name}, which no earlier DEF defines")
            }
            SceneErrorKind::UnterminatedString => f.write_str("a string without its closing quote"),
            SceneErrorKind::TooManyLights { capacity } => {
                write!(f, "more SpotLights than the scene's capacity of {capacity}")
            }
            SceneErrorKind::TooManyNames { capacity } => write!(
                f,
                "more DEF names in scope than the workspace's capacity of {capacity}"
            ),
            SceneErrorKind::TooManyNodes { capacity } => write!(
                f,
                "more lights, nodes holding them and their USEs than the workspace's capacity of {capacity}"
            ),
            SceneErrorKind::TooManyProtos { capacity } => write!(
                f,
                "more PROTO declarations or included files than the loader's capacity of {capacity}"
            ),
            SceneErrorKind::TooManyInstances { limit } => {
                write!(f, "more PROTO instances than the loader's limit of {limit}")
            }
            SceneErrorKind::TooDeep { limit } => {
                write!(f, "nested deeper than the loader's limit of {limit}")
            }
            SceneErrorKind::NumberOutOfRange(n) => {
                write!(f, "{n} is beyond the range of the field's number type")
            }
            SceneErrorKind::InvalidLight(e) => write!(f, "SpotLight {e}"),
            SceneErrorKind::Xml(e) => fmt::Display::fmt(e, f),
        }
    }
}

impl fmt::Display for XmlConstruct {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            XmlConstruct::Declaration => "the XML declaration",
            XmlConstruct::Comment => "a comment",
            XmlConstruct::ProcessingInstruction => "a processing instruction",
            XmlConstruct::Doctype => "the DOCTYPE",
            XmlConstruct::EntityDeclaration => "an entity declaration",
            XmlConstruct::Element => "a tag",
            XmlConstruct::Attribute => "an attribute",
            XmlConstruct::Cdata => "a CDATA section",
            XmlConstruct::Text => "text",
            XmlConstruct::Markup => "markup",
        })
    }
}

/// Writes `bytes`, ASCII as the tokenizer names them, as `` `a` ``, `` `b` `` or `` `c` ``.
fn write_chars(f: &mut fmt::Formatter<'_>, bytes: &[u8]) -> fmt::Result {
    for (i, &b) in bytes.iter().enumerate() {
        match i {
            0 => {}
            _ if i + 1 == bytes.len() => f.write_str(" or ")?,
            _ => f.write_str(", ")?,
        }
        write!(f, "`{}`", char::from(b).escape_default())?;
    }
    Ok(())
}

impl fmt::Display for XmlProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            XmlProblem::End => f.write_str("it is not finished"),
            XmlProblem::Name => f.write_str("expected an XML name"),
            XmlProblem::Character => f.write_str("a character XML does not allow"),
            XmlProblem::Expected(b) => {
                f.write_str("expected ")?;
                write_chars(f, &[*b])
            }
            XmlProblem::ExpectedOneOf(bytes) => {
                f.write_str("expected ")?;
                write_chars(f, bytes)
            }
            XmlProblem::Quote => f.write_str("expected a quote (`\"` or `'`)"),
            XmlProblem::Space => f.write_str("expected whitespace"),
            XmlProblem::Text(t) => write!(f, "expected `{t}`"),
            XmlProblem::Reference => f.write_str("a malformed entity or character reference"),
            XmlProblem::ExternalId => f.write_str("a malformed SYSTEM or PUBLIC id"),
            XmlProblem::DoubleHyphen => f.write_str("`--` inside it"),
            XmlProblem::CommentEnd => f.write_str("it ends in `-`"),
            XmlProblem::CdataEnd => f.write_str("`]]>` inside it"),
            XmlProblem::Unknown => f.write_str("nothing can start here"),
        }
    }
}

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            XmlError::Malformed {
                construct,
                problem,
                found,
            } => write!(f, "malformed XML in {construct}: {problem}, found {found}"),
            XmlError::Mismatched { open, close } => write!(
                f,
                "malformed XML: the close tag {close} does not close the element {open}"
            ),
            XmlError::Unclosed { open } => {
                write!(f, "malformed XML: the input ends inside the element {open}")
            }
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.file.as_str().is_empty() {
            write!(f, "{}:", self.file)?;
        }
        write!(f, "{}:{}: {}", self.line, self.column, self.kind)
    }
}

impl core::error::Error for SceneError {}
