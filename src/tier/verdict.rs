//! What the screen's look at a point decided, which the spans of a row are certified from.

/// What the look decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// The kernel would give 0.
    Dark,
    /// Spot factor 1, inside the radius, no attenuation: the kernel would give on × intensity.
    Lit,
    /// Too close to a edge or to the apex: ask the kernel.
    Unknown,
}
