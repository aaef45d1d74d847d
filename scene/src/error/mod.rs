//! What went wrong while loading a scene, and where: the public [`SceneError`] and
//! [`SceneErrorKind`], and the details their messages name, which stay inside the crate.

mod detail;
mod excerpt;
mod kind;
#[cfg(feature = "xml")]
mod xml;

pub(crate) use detail::{Detail, Expected, FieldType};
pub(crate) use excerpt::Found;
pub use kind::SceneErrorKind;
#[cfg(feature = "xml")]
pub(crate) use xml::{XmlConstruct, XmlError, XmlProblem};

use crate::source::Origin;
use excerpt::FileName;
use spotlight::__message as message;
use spotlight::InvalidField;

/// A loading error: what kind it is, where it is (the file, the 1-based line and column, in
/// characters) and a message. Its `Display` is one line: `file:line:column: message` (without
/// `file:` for a text without a name).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneError {
    file: FileName,
    line: u32,
    column: u32,
    detail: Detail,
}

impl SceneError {
    /// The error `detail` at `at`.
    pub(crate) fn at_origin(at: Origin<'_>, detail: Detail) -> Self {
        let (line, column) = at.line_column();
        SceneError {
            file: FileName::new(at.file),
            line,
            column,
            detail,
        }
    }

    /// What kind of error it is.
    pub fn kind(&self) -> SceneErrorKind {
        self.detail.kind()
    }

    /// The name of the file it is in, as its [`Source`](crate::Source) gave it; of a long name,
    /// its end (cut at a character boundary; `Display` marks the cut with `…`). Empty for the
    /// text given to [`Scene::load`](crate::Scene::load).
    pub fn file(&self) -> &str {
        self.file.as_str()
    }

    /// The line, from 1.
    pub fn line(&self) -> u32 {
        self.line
    }

    /// The column in characters, from 1.
    pub fn column(&self) -> u32 {
        self.column
    }

    /// The capacity exceeded, for [`TooManyLights`](SceneErrorKind::TooManyLights),
    /// [`TooManyNames`](SceneErrorKind::TooManyNames),
    /// [`TooManyNodes`](SceneErrorKind::TooManyNodes) and
    /// [`TooManyProtos`](SceneErrorKind::TooManyProtos); `None` for the other kinds.
    pub fn capacity(&self) -> Option<usize> {
        match self.detail {
            Detail::TooManyLights { capacity }
            | Detail::TooManyNames { capacity }
            | Detail::TooManyNodes { capacity }
            | Detail::TooManyProtos { capacity } => Some(capacity),
            _ => None,
        }
    }

    /// The limit exceeded, for [`TooManyInstances`](SceneErrorKind::TooManyInstances) and
    /// [`TooDeep`](SceneErrorKind::TooDeep); `None` for the other kinds.
    pub fn limit(&self) -> Option<usize> {
        match self.detail {
            Detail::TooManyInstances { limit } | Detail::TooDeep { limit } => Some(limit),
            _ => None,
        }
    }

    /// The SpotLight field out of range and why, for
    /// [`InvalidLight`](SceneErrorKind::InvalidLight); `None` for the other kinds.
    pub fn invalid_field(&self) -> Option<InvalidField> {
        match self.detail {
            Detail::InvalidLight(e) => Some(e),
            _ => None,
        }
    }
}

message!(SceneError, |e, f| {
    if !e.file.as_str().is_empty() {
        out!(f, "{}:", e.file);
    }
    out!(f, "{}:{}: {}", e.line, e.column, e.detail);
});

impl core::error::Error for SceneError {}
