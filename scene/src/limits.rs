//! The loader's default limits and the heapless [`Workspace`](crate::Workspace)'s fixed
//! capacities: how deep it follows nesting and how many PROTOs, instances and files one load
//! holds. With feature `alloc`, a [`VecWorkspace`](crate::VecWorkspace) has no capacity but
//! memory; the limits of [`Options`](crate::Options) bound every load.

/// The deepest nesting of nodes [`Options::new`](crate::Options::new) follows (grouping nodes,
/// PROTO instances and Inlines, a USE counting the depth of what it places): a firmware's
/// default, which [`Options::depth`](crate::Options::depth) changes.
pub const MAX_DEPTH: usize = 32;

/// How deep PROTO instances nest inside PROTO bodies, and Inlines inside inlined files, in a
/// heapless [`Workspace`](crate::Workspace).
pub const MAX_NESTING: usize = 16;

/// How many PROTO and EXTERNPROTO declarations are in scope at once in a heapless
/// [`Workspace`](crate::Workspace).
pub const MAX_PROTOS: usize = 32;

/// How many PROTO instances one load reads by default (PROTOs that instance each other twice
/// per level would otherwise double the work with each level): [`Options::instances`](crate::Options::instances)
/// changes it.
pub const MAX_INSTANCES: usize = 65_536;

/// How many distinct files Inline nodes and EXTERNPROTOs bring in, in a heapless
/// [`Workspace`](crate::Workspace).
pub const MAX_FILES: usize = 128;
