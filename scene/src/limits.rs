//! The loader's fixed limits: how deep it follows nesting and how many PROTOs, instances and
//! files one load holds.

/// The deepest nesting of nodes the loader follows (grouping nodes, PROTO instances and
/// Inlines, a USE counting the depth of what it places).
pub const MAX_DEPTH: usize = 32;

/// How deep PROTO instances nest inside PROTO bodies, and Inlines inside inlined files.
pub const MAX_NESTING: usize = 16;

/// How many PROTO and EXTERNPROTO declarations are in scope at once.
pub const MAX_PROTOS: usize = 32;

/// How many PROTO instances one load reads (PROTOs that instance each other twice per level
/// would otherwise double the work with each level).
pub const MAX_INSTANCES: usize = 65_536;

/// How many distinct files Inline nodes and EXTERNPROTOs bring in.
pub const MAX_FILES: usize = 128;
