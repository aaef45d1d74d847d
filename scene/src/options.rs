//! How to load: leniently or strictly, and how deep and how much.

use crate::limits::{MAX_DEPTH, MAX_INSTANCES};

/// How to load: leniently (the default: unknown fields are warnings) or strictly, and the
/// limits that bound a load's work whatever its storage: how deep nodes nest
/// ([`depth`](Self::depth)) and how many PROTO instances it reads
/// ([`instances`](Self::instances)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Options {
    strict: bool,
    depth: usize,
    instances: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self::new()
    }
}

impl Options {
    /// The default: unknown fields of known nodes are skipped with a warning; nesting at most
    /// [`MAX_DEPTH`] deep and at most [`MAX_INSTANCES`] PROTO instances, a firmware's stack
    /// and time in mind (a host raises them: [`HOST`](Self::HOST)).
    pub const fn new() -> Self {
        Options {
            strict: false,
            depth: MAX_DEPTH,
            instances: MAX_INSTANCES,
        }
    }

    /// The host's default: as [`new`](Self::new), nesting up to [`HOST_DEPTH`](Self::HOST_DEPTH)
    /// levels deep and up to [`HOST_INSTANCES`](Self::HOST_INSTANCES) PROTO instances. The
    /// readers recurse once per level, about 3 KiB a level in the classic encoding and 4 KiB in
    /// the XML one in an optimised build (several times that unoptimised): a load this deep
    /// needs [`HOST_STACK`](Self::HOST_STACK), a Linux main thread's stack, not a test
    /// thread's 2 MiB (which holds about 256 levels with room to spare). The bake and the
    /// command load on a 256 MiB thread.
    pub const HOST: Options = Options::new()
        .depth(Self::HOST_DEPTH)
        .instances(Self::HOST_INSTANCES);

    /// [`HOST`](Self::HOST)'s nesting limit.
    pub const HOST_DEPTH: usize = 1024;

    /// The stack a load with [`HOST`](Self::HOST)'s limits needs in an optimised build, with
    /// room to spare: 8 MiB.
    pub const HOST_STACK: usize = 8 << 20;

    /// [`HOST`](Self::HOST)'s PROTO instance limit.
    pub const HOST_INSTANCES: usize = 1 << 24;

    /// Whether unknown fields of known nodes are errors ([`SceneErrorKind::UnknownField`](crate::SceneErrorKind::UnknownField))
    /// instead of warnings.
    pub const fn strict(self, strict: bool) -> Self {
        Options { strict, ..self }
    }

    /// How deep nodes may nest (grouping nodes, PROTO instances, Inlines and, in the text,
    /// skipped values' brackets and skipped XML elements; a USE counting the depth of what it
    /// places): deeper is [`SceneErrorKind::TooDeep`](crate::SceneErrorKind::TooDeep) with
    /// this [`limit`](crate::SceneError::limit). The readers recurse once per level, so the
    /// limit is what bounds the stack a load uses; at least 1.
    pub const fn depth(self, depth: usize) -> Self {
        let depth = if depth == 0 { 1 } else { depth };
        Options { depth, ..self }
    }

    /// How many PROTO instances one load reads at most (PROTOs that instance each other twice
    /// per level would otherwise double the work with each level): more is
    /// [`SceneErrorKind::TooManyInstances`](crate::SceneErrorKind::TooManyInstances).
    pub const fn instances(self, instances: usize) -> Self {
        Options { instances, ..self }
    }

    /// Whether loading is strict.
    pub const fn is_strict(&self) -> bool {
        self.strict
    }

    /// How deep nodes may nest ([`depth`](Self::depth)).
    pub const fn depth_limit(&self) -> usize {
        self.depth
    }

    /// How many PROTO instances a load reads at most ([`instances`](Self::instances)).
    pub const fn instance_limit(&self) -> usize {
        self.instances
    }
}
