//! What kind of error a load met: the variant a caller matches on.

/// What kind of error: the part of a [`SceneError`](crate::SceneError) to match on (its
/// `Display` says the rest, and [`capacity`](crate::SceneError::capacity),
/// [`limit`](crate::SceneError::limit) and [`invalid_field`](crate::SceneError::invalid_field)
/// give the data a caller may act on).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
    /// The grammar allows something else here (the message says what it allows and what the
    /// input holds).
    Unexpected,
    /// A field the node type does not have: always an error when it is one edit away from one
    /// of the node's own fields (the message suggests it), otherwise only when loading
    /// strictly.
    UnknownField,
    /// `IS` outside a PROTO body, or naming a field the PROTO does not declare.
    BadIs,
    /// A Transform whose composition with its ancestors overflows `f32` (the position is the
    /// Transform's).
    TransformOverflow,
    /// `USE` of a name that no earlier `DEF` defines (the position is the name's).
    UndefinedName,
    /// `USE` of a name inside the node its own `DEF` names, which would hold itself: a cycle
    /// (the position is the name's).
    UseCycle,
    /// A string without its closing quote (the position is the opening quote).
    UnterminatedString,
    /// More SpotLights than the scene holds ([`capacity`](crate::SceneError::capacity): its
    /// `N`).
    TooManyLights,
    /// More DEF names in scope than the [`Workspace`](crate::Workspace) holds
    /// ([`capacity`](crate::SceneError::capacity): its `NAMES`).
    TooManyNames,
    /// More light-graph entries (lights, the nodes holding them and their placements) than the
    /// [`Workspace`](crate::Workspace) holds ([`capacity`](crate::SceneError::capacity): its
    /// `NODES`).
    TooManyNodes,
    /// More PROTO declarations in scope, or more included files, than the loader holds
    /// ([`capacity`](crate::SceneError::capacity): [`MAX_PROTOS`](crate::MAX_PROTOS) or
    /// [`MAX_FILES`](crate::MAX_FILES)).
    TooManyProtos,
    /// More PROTO instances in one load than [`Options::instances`](crate::Options::instances)
    /// allows ([`limit`](crate::SceneError::limit); [`MAX_INSTANCES`](crate::MAX_INSTANCES) by
    /// default).
    TooManyInstances,
    /// Nodes, brackets, PROTO instances or Inlines nested deeper than the loader follows
    /// ([`limit`](crate::SceneError::limit): the deepest nesting allowed, the load's
    /// [`Options::depth`](crate::Options::depth), or a heapless workspace's
    /// [`MAX_NESTING`](crate::MAX_NESTING) for PROTO instances and Inlines).
    TooDeep,
    /// A number beyond the range of `f32` (or of `i32` for an SFInt32).
    NumberOutOfRange,
    /// A SpotLight field out of its range (the position is the field's value;
    /// [`invalid_field`](crate::SceneError::invalid_field) says which and why).
    InvalidLight,
    /// An XML document (`.x3d`) that is not well-formed XML (the position is where it breaks).
    Xml,
}
