//! Which encoding reads a file: the one module that knows both, above the loader and the
//! encodings, so that neither imports the other.

use crate::classic;
use crate::error::{Detail, SceneError};
use crate::file::{Encoding, File};
use crate::lex::Kind;
use crate::loader::{Ctx, Loader};
use crate::source::{Origin, Resolver, Source};
use crate::store::Storage;
#[cfg(feature = "xml")]
use crate::xml;

/// The text of `source`, or why it cannot be read.
fn decode<'a>(source: Source<'a>) -> Result<&'a str, SceneError> {
    let at = |text: &'a str, offset, kind| {
        SceneError::at_origin(Origin::new(source.name, text, offset), kind)
    };
    if source.bytes.starts_with(&[0x1f, 0x8b]) {
        return Err(at("", 0, Detail::Gzip));
    }
    match core::str::from_utf8(source.bytes) {
        Ok(text) => Ok(text),
        Err(e) => {
            let valid = core::str::from_utf8(&source.bytes[..e.valid_up_to()]).unwrap_or("");
            Err(at(valid, valid.len(), Detail::NotUtf8))
        }
    }
}

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// The text of `source`, its encoding and its version (from its header line or its `X3D`
    /// element).
    pub(crate) fn open_file(&mut self, source: Source<'a>) -> Result<File<'a>, SceneError> {
        let text = decode(source)?;
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.trim_start().starts_with('<') {
            #[cfg(feature = "xml")]
            return xml::open(source.name, text, self.depth_limit());
            #[cfg(not(feature = "xml"))]
            return Err(SceneError::at_origin(
                Origin::new(source.name, text, 0),
                Detail::XmlNotEnabled,
            ));
        }
        classic::open(source.name, text, self.depth_limit())
    }

    /// Reads the statements of `file`, in its encoding, into the innermost open node.
    pub(crate) fn read(&mut self, file: File<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        match file.encoding {
            Encoding::Classic => self.statements(file.lexer(0), ctx, Kind::End),
            #[cfg(feature = "xml")]
            Encoding::Xml => self.xml_document(file, ctx),
        }
    }

    /// The PROTO and EXTERNPROTO declarations at the top of `file` (an EXTERNPROTO's), read in
    /// its encoding at nesting `depth`; returns the one named `name` (the first if `name` is
    /// empty).
    pub(crate) fn declarations_in(
        &mut self,
        file: File<'a>,
        depth: usize,
        name: &str,
    ) -> Result<Option<u32>, SceneError> {
        match file.encoding {
            Encoding::Classic => self.declarations(file, depth, name),
            #[cfg(feature = "xml")]
            Encoding::Xml => self.xml_declarations(file, depth, name),
        }
    }
}
