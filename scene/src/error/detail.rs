//! What is wrong, with the data its message names: what the grammar allows, the text found, the
//! capacity exceeded.

use super::excerpt::Found;
use super::kind::SceneErrorKind;
#[cfg(feature = "xml")]
use super::xml::XmlError;
use spotlight::__message as message;
use spotlight::InvalidField;

/// What is wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Detail {
    /// The first line is not `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`, and the
    /// text is not an X3D XML document: its root element is not `X3D` (the position is the
    /// root's), or its `version` is missing or not 3.x or 4.x (the position is the value's).
    Header,
    /// The header says VRML 1.0, a different language that this crate does not read.
    Vrml1,
    /// An X3D XML document, in a build without the `xml` feature (which reads it).
    #[cfg(not(feature = "xml"))]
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
    /// `USE` of a name inside its own `DEF`'s node, which no earlier `DEF` defines: a cycle.
    UseCycle(Found),
    /// A string without its closing quote (the position is the opening quote).
    UnterminatedString,
    /// More SpotLights than the scene holds.
    TooManyLights {
        /// The scene's capacity.
        capacity: usize,
    },
    /// More DEF names in scope than the [`Workspace`](crate::Workspace) holds.
    TooManyNames {
        /// The workspace's capacity.
        capacity: usize,
    },
    /// More light-graph entries (lights, the nodes holding them and their placements) than the
    /// [`Workspace`](crate::Workspace) holds.
    TooManyNodes {
        /// The workspace's capacity.
        capacity: usize,
    },
    /// More PROTO declarations in scope, or more included files, than the loader holds.
    TooManyProtos {
        /// The capacity ([`MAX_PROTOS`](crate::MAX_PROTOS) or [`MAX_FILES`](crate::MAX_FILES)).
        capacity: usize,
    },
    /// More PROTO instances in one load than [`MAX_INSTANCES`](crate::MAX_INSTANCES).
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
    #[cfg(feature = "xml")]
    Xml(XmlError),
}

/// What the grammar allows where an error occurred.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Expected {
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
    #[cfg(feature = "xml")]
    EndOfValue,
    /// An XML attribute the element needs, e.g. a `ProtoInstance`'s `name`.
    #[cfg(feature = "xml")]
    Attribute(&'static str),
}

/// The VRML field types the loader reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FieldType {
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
        #[cfg(feature = "xml")]
        Expected::EndOfValue => out!(f, "the end of the attribute value"),
        #[cfg(feature = "xml")]
        Expected::Attribute(name) => out!(f, "the attribute `{}`", name),
    }
});

impl Detail {
    /// The kind a caller matches on.
    pub(crate) fn kind(&self) -> SceneErrorKind {
        match self {
            Detail::Header => SceneErrorKind::Header,
            Detail::Vrml1 => SceneErrorKind::Vrml1,
            #[cfg(not(feature = "xml"))]
            Detail::XmlNotEnabled => SceneErrorKind::XmlNotEnabled,
            Detail::Gzip => SceneErrorKind::Gzip,
            Detail::NotUtf8 => SceneErrorKind::NotUtf8,
            Detail::Unexpected { .. } => SceneErrorKind::Unexpected,
            Detail::UnknownField { .. } => SceneErrorKind::UnknownField,
            Detail::BadIs(_) => SceneErrorKind::BadIs,
            Detail::TransformOverflow => SceneErrorKind::TransformOverflow,
            Detail::UndefinedName(_) => SceneErrorKind::UndefinedName,
            Detail::UseCycle(_) => SceneErrorKind::UseCycle,
            Detail::UnterminatedString => SceneErrorKind::UnterminatedString,
            Detail::TooManyLights { .. } => SceneErrorKind::TooManyLights,
            Detail::TooManyNames { .. } => SceneErrorKind::TooManyNames,
            Detail::TooManyNodes { .. } => SceneErrorKind::TooManyNodes,
            Detail::TooManyProtos { .. } => SceneErrorKind::TooManyProtos,
            Detail::TooManyInstances { .. } => SceneErrorKind::TooManyInstances,
            Detail::TooDeep { .. } => SceneErrorKind::TooDeep,
            Detail::NumberOutOfRange(_) => SceneErrorKind::NumberOutOfRange,
            Detail::InvalidLight(_) => SceneErrorKind::InvalidLight,
            #[cfg(feature = "xml")]
            Detail::Xml(_) => SceneErrorKind::Xml,
        }
    }
}

message!(Detail, |detail, f| {
    match detail {
        Detail::Header => out!(
            f,
            "expected the header `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8`, \
             or an XML root element `<X3D version=\"3.x\">` or `\"4.x\"`"
        ),
        Detail::Vrml1 => out!(
            f,
            "this is VRML 1.0, which this crate does not read (VRML97 is V2.0)"
        ),
        Detail::Gzip => out!(f, "gzip-compressed: decompress it first"),
        #[cfg(not(feature = "xml"))]
        Detail::XmlNotEnabled => out!(
            f,
            "an X3D XML document: this build reads the classic encoding only (the `xml` feature reads XML)"
        ),
        Detail::NotUtf8 => out!(f, "the input is not UTF-8"),
        Detail::Unexpected { expected, found } => {
            out!(f, "expected {}, found {}", expected, found)
        }
        Detail::UnknownField {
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
        Detail::BadIs(name) => out!(
            f,
            "IS {} names no field of an enclosing PROTO's interface",
            name
        ),
        Detail::TransformOverflow => out!(
            f,
            "this Transform, composed with its ancestors, overflows the range of f32"
        ),
        Detail::UndefinedName(name) => {
            out!(f, "USE of {}, which no earlier DEF defines", name)
        }
        Detail::UseCycle(name) => out!(
            f,
            "USE of {} inside its own DEF: a cycle (a node cannot hold itself); USE a name \
             after its DEF's node ends",
            name
        ),
        Detail::UnterminatedString => out!(f, "a string without its closing quote"),
        Detail::TooManyLights { capacity } => out!(
            f,
            "more SpotLights than the scene's capacity of {}",
            capacity
        ),
        Detail::TooManyNames { capacity } => out!(
            f,
            "more DEF names in scope than the workspace's capacity of {}",
            capacity
        ),
        Detail::TooManyNodes { capacity } => out!(
            f,
            "more lights, nodes holding them and their USEs than the workspace's capacity of {}",
            capacity
        ),
        Detail::TooManyProtos { capacity } => out!(
            f,
            "more PROTO declarations or included files than the loader's capacity of {}",
            capacity
        ),
        Detail::TooManyInstances { limit } => out!(
            f,
            "more PROTO instances than the loader's limit of {}",
            limit
        ),
        Detail::TooDeep { limit } => {
            out!(f, "nested deeper than the loader's limit of {}", limit)
        }
        Detail::NumberOutOfRange(n) => out!(
            f,
            "{} is beyond the range of the field's number type",
            n
        ),
        Detail::InvalidLight(e) => out!(f, "SpotLight {}", e),
        #[cfg(feature = "xml")]
        Detail::Xml(e) => out!(f, "{}", e),
    }
});
