//! One file of a scene as the loader reads it: its text, its encoding, its version and its
//! units.

use crate::lex::Lexer;
use crate::units::Units;
use crate::version::Version;

/// How a file is written.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Encoding {
    /// VRML97 and X3D's classic encoding (`.wrl`, `.x3dv`).
    Classic,
    /// X3D's XML encoding (`.x3d`).
    #[cfg(feature = "xml")]
    Xml,
}

/// One file's text, how it is written, and the version its header gives.
#[derive(Clone, Copy)]
pub(crate) struct File<'a> {
    pub(crate) name: &'a str,
    pub(crate) text: &'a str,
    pub(crate) version: Version,
    pub(crate) encoding: Encoding,
    /// Its UNIT statements so far.
    pub(crate) units: Units,
    /// How deep its skipped values' brackets and skipped elements may nest (the load's
    /// [`Options::depth`](crate::Options::depth)).
    pub(crate) depth: usize,
}

impl<'a> File<'a> {
    pub(crate) fn lexer(&self, at: usize) -> Lexer<'a> {
        Lexer::at(self.name, self.text, at).nesting(self.depth)
    }
}
