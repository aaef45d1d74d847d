//! Where text comes from: the files of a scene, the resolver that serves Inline and EXTERNPROTO
//! urls, and the positions and placement chains that say where each light came from.

use core::fmt;
use spotlight::__message as message;

/// One file of a scene: a name (shown in errors and provenance, and the base the resolver
/// resolves relative urls against) and its bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Source<'a> {
    /// The file's name, e.g. its path; may be empty.
    pub name: &'a str,
    /// The file's bytes: UTF-8 text in the classic or the XML encoding.
    pub bytes: &'a [u8],
}

impl<'a> Source<'a> {
    /// A source named `name` holding `text`.
    pub const fn new(name: &'a str, text: &'a str) -> Self {
        Source {
            name,
            bytes: text.as_bytes(),
        }
    }
}

/// Serves the files that Inline nodes and EXTERNPROTO declarations name.
///
/// The loader calls [`resolve`](Resolver::resolve) for each Inline and EXTERNPROTO it reads, in
/// file order, trying a url list's entries in order until one resolves; a file that resolves to
/// a name already read is not read again, but the resolver is asked each time (keep what it
/// read if reading is costly). A url that no entry resolves is a
/// [`WarningKind::Unresolved`](super::WarningKind::Unresolved), never an error.
pub trait Resolver<'a> {
    /// The file `url` names (without any `#fragment`), relative to the file named `base`.
    fn resolve(&mut self, base: &str, url: &str) -> Option<Source<'a>>;
}

/// A resolver that resolves nothing: Inline and EXTERNPROTO are then warnings.
#[derive(Clone, Copy, Debug, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct NoResolver;

impl<'a> Resolver<'a> for NoResolver {
    fn resolve(&mut self, _base: &str, _url: &str) -> Option<Source<'a>> {
        None
    }
}

/// A position in one of a scene's files.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Origin<'a> {
    /// The file's name, as its [`Source`] gave it.
    pub file: &'a str,
    text: &'a str,
    offset: u32,
}

impl<'a> Origin<'a> {
    pub(crate) fn new(file: &'a str, text: &'a str, offset: usize) -> Self {
        Origin {
            file,
            text,
            offset: offset.min(text.len()) as u32,
        }
    }

    /// The byte offset into the file.
    pub fn offset(&self) -> usize {
        self.offset as usize
    }

    /// The text of the file.
    pub fn text(&self) -> &'a str {
        self.text
    }

    /// The 1-based line and column (in characters), counted from the start of the file (for
    /// many origins, [`Positions`](crate::Positions) finds each file's lines once).
    pub fn line_column(&self) -> (u32, u32) {
        line_column(self.text, self.offset as usize)
    }
}

/// The 1-based line and column (in characters) of byte offset `at` of `text`.
pub(crate) fn line_column(text: &str, at: usize) -> (u32, u32) {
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
    (line as u32, column as u32)
}

impl fmt::Debug for Origin<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

message!(Origin<'_>, |at, f| {
    let (line, column) = at.line_column();
    if !at.file.is_empty() {
        out!(f, "{}:", at.file);
    }
    out!(f, "{}:{}", line, column);
});

/// How a light came to be placed where it is: one step of its placement chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum StepKind {
    /// `USE name` placed a DEF'd node again.
    Use,
    /// An instance of the PROTO `name` (declared in the file, or through an EXTERNPROTO).
    Proto,
    /// An Inline node of the url `name`.
    Inline,
}

/// One step of a light's placement chain: what it was, its name (the DEF name, the PROTO's
/// name or the Inline's url), the DEF name of a PROTO instance, and where it is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct Step<'a> {
    /// A USE, a PROTO instance or an Inline.
    pub kind: StepKind,
    /// The name USEd, the PROTO's name, or the url inlined.
    pub name: &'a str,
    /// A PROTO instance's own DEF name (`P1` in `DEF P1 Lamp { }`), if it has one.
    pub def: Option<&'a str>,
    /// Where the USE, the instance or the Inline is written.
    pub at: Origin<'a>,
}

message!(Step<'_>, |step, f| {
    let kind = match step.kind {
        StepKind::Use => "USE",
        StepKind::Proto => "PROTO",
        StepKind::Inline => "Inline",
    };
    out!(f, "{} {}", kind, step.name);
    if let Some(def) = step.def {
        out!(f, " DEF {}", def);
    }
    out!(f, " at {}", step.at);
});

/// The USEs, PROTO instances and Inlines that placed a light, outermost first.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Chain<'a> {
    steps: heapless::Vec<Step<'a>, { Chain::CAPACITY }>,
    dropped: u16,
}

impl<'a> Chain<'a> {
    /// The most steps a chain keeps (the outermost ones).
    pub const CAPACITY: usize = 8;

    pub(crate) fn push(&mut self, step: Step<'a>) {
        if self.steps.push(step).is_err() {
            self.dropped = self.dropped.saturating_add(1);
        }
    }

    /// How long the chain is now, to [`reset`](Self::reset) it to later.
    pub(crate) fn mark(&self) -> (usize, u16) {
        (self.steps.len(), self.dropped)
    }

    pub(crate) fn reset(&mut self, (len, dropped): (usize, u16)) {
        self.steps.truncate(len);
        self.dropped = dropped;
    }

    /// The steps kept, outermost first.
    pub fn steps(&self) -> &[Step<'a>] {
        &self.steps
    }

    /// How many inner steps beyond [`CAPACITY`](Self::CAPACITY) were not kept.
    pub fn dropped(&self) -> usize {
        self.dropped as usize
    }
}

message!(Chain<'_>, |chain, f| {
    // The steps joined by ` > `, outermost first (empty for a light written where it is placed).
    for (i, step) in chain.steps.iter().enumerate() {
        if i > 0 {
            out!(f, " > ");
        }
        out!(f, "{}", step);
    }
    if chain.dropped > 0 {
        out!(f, " > … ({} more)", chain.dropped);
    }
});
