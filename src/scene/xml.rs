//! X3D's XML encoding (ISO/IEC 19776-1).

use super::error::SceneError;
use super::loader::{Ctx, File, Loader};
use super::source::Resolver;

impl<'a, R: Resolver<'a>, const NAMES: usize, const NODES: usize, const W: usize>
    Loader<'a, '_, R, NAMES, NODES, W>
{
    /// Reads an XML document's scene into the innermost open node.
    pub(super) fn xml_document(&mut self, file: File<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        let _ = (file, ctx);
        unimplemented!()
    }
}

/// The file `name` holding the XML document `text`: its version, from the `X3D` element.
pub(super) fn open<'a>(name: &'a str, text: &'a str) -> Result<File<'a>, SceneError> {
    let _ = (name, text);
    unimplemented!()
}
