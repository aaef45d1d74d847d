//! How to load: leniently or strictly.

/// How to load: leniently (the default: unknown fields are warnings) or strictly.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Options {
    strict: bool,
}

impl Options {
    /// The default: unknown fields of known nodes are skipped with a warning.
    pub const fn new() -> Self {
        Options { strict: false }
    }

    /// Whether unknown fields of known nodes are errors ([`SceneErrorKind::UnknownField`](crate::SceneErrorKind::UnknownField))
    /// instead of warnings.
    pub const fn strict(self, strict: bool) -> Self {
        Options { strict }
    }

    /// Whether loading is strict.
    pub const fn is_strict(&self) -> bool {
        self.strict
    }
}
