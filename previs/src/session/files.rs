//! The files dropped on the page, as the bake reads them (gunzipped, decoded to UTF-8), and the
//! resolver that serves a scene's Inline and EXTERNPROTO urls from them.

use spotlight_scene::{Resolver, Source};
use std::collections::BTreeMap;
use std::io::Read;

/// The largest file taken (the bake's limit), compressed or not.
const SIZE_LIMIT: u64 = spotlight_bake::SIZE_LIMIT;

/// Files dropped on the page, by name.
#[derive(Default)]
pub struct Files {
    /// By name; read by the scene's loader (`load_scene`) for the names it borrows.
    pub(super) files: BTreeMap<String, Vec<u8>>,
}

impl Files {
    /// Adds (or replaces) a file, gunzipped and decoded to UTF-8 as the bake reads files; a
    /// note if it was decoded.
    pub fn add(&mut self, name: &str, bytes: Vec<u8>) -> Result<Option<String>, String> {
        if bytes.len() as u64 > SIZE_LIMIT {
            return Err(format!(
                "{name}: larger than the limit of {} MiB",
                SIZE_LIMIT >> 20
            ));
        }
        let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
            let mut out = Vec::new();
            flate2::read::MultiGzDecoder::new(&bytes[..])
                .take(SIZE_LIMIT + 1)
                .read_to_end(&mut out)
                .map_err(|e| format!("{name}: not valid gzip: {e}"))?;
            if out.len() as u64 > SIZE_LIMIT {
                return Err(format!(
                    "{name}: decompresses to more than {} MiB",
                    SIZE_LIMIT >> 20
                ));
            }
            out
        } else {
            bytes
        };
        let (bytes, note) = utf8(name, bytes);
        self.files.insert(name.to_string(), bytes);
        Ok(note)
    }

    pub fn get(&self, name: &str) -> Option<&[u8]> {
        self.files.get(name).map(Vec::as_slice)
    }
}

/// `bytes` as UTF-8: as they are, or decoded from UTF-16 (with its byte-order mark) or Latin-1,
/// with a note, as `spotlight_bake::Files` reads them.
fn utf8(name: &str, bytes: Vec<u8>) -> (Vec<u8>, Option<String>) {
    if std::str::from_utf8(&bytes).is_ok() {
        return (bytes, None);
    }
    let units = |be: bool| -> Vec<u16> {
        bytes[2..]
            .chunks_exact(2)
            .map(|c| u16::from_be_bytes(if be { [c[0], c[1]] } else { [c[1], c[0]] }))
            .collect()
    };
    let utf16 = match bytes.get(..2) {
        Some([0xff, 0xfe]) => String::from_utf16(&units(false)).ok(),
        Some([0xfe, 0xff]) => String::from_utf16(&units(true)).ok(),
        _ => None,
    };
    if let Some(text) = utf16 {
        return (
            text.into_bytes(),
            Some(format!("{name} is UTF-16; read as such")),
        );
    }
    let text: String = bytes.iter().map(|&b| char::from(b)).collect();
    (
        text.into_bytes(),
        Some(format!("{name} is not UTF-8; read as Latin-1 (ISO 8859-1)")),
    )
}

/// Serves Inline and EXTERNPROTO urls from the dropped files: a relative url names a file by
/// its last path segment (the page has no folders); network urls are not fetched.
pub(super) struct DroppedResolver<'a> {
    pub(super) files: &'a Files,
}

impl<'a> Resolver<'a> for DroppedResolver<'a> {
    fn resolve(&mut self, _base: &str, url: &str) -> Option<Source<'a>> {
        if url.contains("://") {
            return None;
        }
        let file = url.rsplit('/').next()?;
        let (name, bytes) = self.files.files.get_key_value(file)?;
        Some(Source { name, bytes })
    }
}
