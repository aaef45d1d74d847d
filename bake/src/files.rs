//! Scene files from disk: read (gzip-compressed or not, in UTF-8, UTF-16 or Latin-1), and
//! Inline and EXTERNPROTO urls resolved relative to the file that names them, inside the main
//! file's folder (and folders the caller allows) only.

use flate2::read::MultiGzDecoder;
use spotlight_scene::{Resolver, Source};
use std::cell::RefCell;
use std::collections::HashMap;
use std::fs::File;
use std::io::{self, Read};
use std::path::{Component, Path, PathBuf};
use typed_arena::Arena;

/// The largest file read, and the most a gzip-compressed file may decompress to: 64 MiB.
pub const SIZE_LIMIT: u64 = 64 << 20;

/// The first two bytes of every gzip stream.
const GZIP_MAGIC: [u8; 2] = [0x1f, 0x8b];

/// The files of one load. They own what they read, so a scene loaded from them borrows them.
///
/// [`read`](Self::read) reads the main file, and [`resolver`](Self::resolver) serves Inline
/// and EXTERNPROTO urls from disk, inside the main file's folder or a folder
/// [allowed](Self::allow): a url naming any other file (absolute, `file:`, through `..` or a
/// symbolic link) is refused with a note naming it, so what a scene includes stays local. A file is decompressed if it is gzip (`.wrz`, `.x3dz`, a
/// gzipped `.wrl`), and decoded to UTF-8 if it is UTF-16 (with its byte-order mark) or not
/// UTF-8 (then read as Latin-1), with a [note](Self::notes). Files larger than [`SIZE_LIMIT`],
/// or decompressing to more, are refused.
///
/// ```no_run
/// use spotlight_scene::{Options, Scene, Workspace};
/// use spotlight_bake::Files;
///
/// let files = Files::new();
/// let source = files.read("stage.wrl")?;
/// let mut workspace = Workspace::<64, 64>::new();
/// let scene = Scene::<8>::load_with(source, Options::new(), &mut files.resolver(), &mut workspace)?;
/// for note in files.notes() {
///     eprintln!("note: {note}");
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Default)]
pub struct Files {
    bytes: Arena<Vec<u8>>,
    names: Arena<String>,
    notes: RefCell<Vec<String>>,
    paths: RefCell<Vec<PathBuf>>,
    /// The folders urls may name files in, canonical where they exist.
    folders: RefCell<Vec<PathBuf>>,
}

impl Files {
    /// No files yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Lets urls name files inside `folder` too (and its subfolders), besides the main file's
    /// folder: a folder of shared PROTOs or models outside the scene's.
    pub fn allow(self, folder: impl AsRef<Path>) -> Self {
        self.folders.borrow_mut().push(canonical(folder.as_ref()));
        self
    }

    /// The main file, at `path`, named by its path; an error names the path and what was wrong.
    /// Its folder is where the [resolver](Self::resolver) finds the files it includes.
    pub fn read(&self, path: impl AsRef<Path>) -> Result<Source<'_>, String> {
        let path = path.as_ref();
        let folder = path.parent().unwrap_or(Path::new(""));
        self.folders.borrow_mut().push(canonical(folder));
        self.read_file(path)
    }

    /// The file at `path`, as [`read`](Self::read) reads it, without allowing its folder.
    fn read_file(&self, path: &Path) -> Result<Source<'_>, String> {
        let name = path.to_string_lossy().into_owned();
        let file = File::open(path).map_err(|e| format!("{name}: {e}"))?;
        let limit = SIZE_LIMIT >> 20;
        let mut bytes = read_limited(file)
            .map_err(|e| format!("{name}: {e}"))?
            .ok_or_else(|| format!("{name}: larger than the limit of {limit} MiB"))?;
        if bytes.starts_with(&GZIP_MAGIC) {
            bytes = read_limited(MultiGzDecoder::new(&bytes[..]))
                .map_err(|e| format!("{name}: not valid gzip: {e}"))?
                .ok_or_else(|| format!("{name}: decompresses to more than {limit} MiB"))?;
        }
        let bytes = self.utf8(&name, bytes);
        self.paths.borrow_mut().push(path.to_path_buf());
        Ok(Source {
            name: self.names.alloc(name),
            bytes: self.bytes.alloc(bytes),
        })
    }

    /// A resolver for Inline and EXTERNPROTO urls, relative to the file that names them: plain
    /// paths and `file:` urls, percent-decoded, with `.` and `..` folded as a browser resolves
    /// a relative url (RFC 3986), so that one file has one name. Network urls are not fetched.
    ///
    /// Only files inside the main file's folder or an [allowed](Self::allow) one are read
    /// (symbolic links followed, then checked): a url naming another is refused.
    ///
    /// Each distinct file (or refused url) is read or refused once, however often the loader
    /// asks; a refusal is a [note](Self::notes), and the loader warns that the url did not
    /// resolve, with its position. A file that is allowed but cannot be read (it does not exist
    /// yet) is in [`paths`](Self::paths) all the same, so a build script reruns when it appears.
    pub fn resolver(&self) -> FileResolver<'_> {
        FileResolver {
            files: self,
            seen: HashMap::new(),
        }
    }

    /// What was noted while reading: urls refused or not read (and why), files decoded from
    /// UTF-16 or Latin-1.
    pub fn notes(&self) -> Vec<String> {
        self.notes.borrow().clone()
    }

    /// The paths of the files read, and of the allowed files named that could not be read, in
    /// the order they were asked for (a build script reruns when one changes or appears).
    pub fn paths(&self) -> Vec<PathBuf> {
        self.paths.borrow().clone()
    }

    /// `bytes` as UTF-8, which the loader reads: as they are if they are UTF-8, else decoded
    /// from UTF-16 (after its byte-order mark) or Latin-1 (ISO 8859-1, which older tools
    /// write), with a note.
    fn utf8(&self, name: &str, bytes: Vec<u8>) -> Vec<u8> {
        if std::str::from_utf8(&bytes).is_ok() {
            return bytes;
        }
        let units = |be: bool| {
            bytes[2..]
                .chunks_exact(2)
                .map(|c| u16::from_be_bytes(if be { [c[0], c[1]] } else { [c[1], c[0]] }))
                .collect::<Vec<u16>>()
        };
        let utf16 = match bytes.get(..2) {
            Some([0xff, 0xfe]) => String::from_utf16(&units(false)).ok(),
            Some([0xfe, 0xff]) => String::from_utf16(&units(true)).ok(),
            _ => None,
        };
        let mut notes = self.notes.borrow_mut();
        if let Some(text) = utf16 {
            notes.push(format!("{name} is UTF-16; read as such"));
            return text.into_bytes();
        }
        notes.push(format!("{name} is not UTF-8; read as Latin-1 (ISO 8859-1)"));
        bytes
            .iter()
            .map(|&b| char::from(b))
            .collect::<String>()
            .into_bytes()
    }
}

/// [`Files::resolver`]: serves Inline and EXTERNPROTO urls from disk.
pub struct FileResolver<'a> {
    files: &'a Files,
    /// Each url's file by what [`local_path`] makes of it (or why it refused it).
    seen: HashMap<Result<String, String>, Option<Source<'a>>>,
}

impl<'a> Resolver<'a> for FileResolver<'a> {
    fn resolve(&mut self, base: &str, url: &str) -> Option<Source<'a>> {
        let files = self.files;
        *self
            .seen
            .entry(local_path(base, url))
            .or_insert_with_key(|path| {
                let read = path.clone().and_then(|path| {
                    let path = Path::new(&path);
                    files.inside(url, path)?;
                    files.read_file(path).inspect_err(|_| {
                        // Watched all the same: creating it reruns the build.
                        files.paths.borrow_mut().push(path.to_path_buf());
                    })
                });
                read.map_err(|why| files.notes.borrow_mut().push(why)).ok()
            })
    }
}

impl Files {
    /// Whether `path` (which `url` names) is inside an allowed folder, once symbolic links are
    /// followed (as far as it exists): else why not.
    fn inside(&self, url: &str, path: &Path) -> Result<(), String> {
        let real = canonical(path);
        let folders = self.folders.borrow();
        if folders.iter().any(|folder| real.starts_with(folder)) {
            return Ok(());
        }
        let allowed: Vec<String> = folders
            .iter()
            .map(|f| f.to_string_lossy().into_owned())
            .collect();
        Err(format!(
            "`{url}` names {}, outside the scene's folder; allowed: files in {} (a build adds \
             folders with Bake::allow, the checker with --allow)",
            real.display(),
            allowed.join(", ")
        ))
    }
}

/// `path` made absolute with its symbolic links, `.` and `..` resolved as far as it exists (a
/// file not there yet: its nearest existing folder resolved, the rest appended).
fn canonical(path: &Path) -> PathBuf {
    let path = if path.as_os_str().is_empty() {
        Path::new(".")
    } else {
        path
    };
    let mut rest = Vec::new();
    let mut at = path;
    loop {
        if let Ok(real) = std::fs::canonicalize(at) {
            return rest.iter().rev().fold(real, |p, part| p.join(part));
        }
        match (at.parent(), at.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                at = if parent.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    parent
                };
            }
            // Nothing of it exists (or `..` above a missing folder): as written, which no
            // canonical folder starts with unless it is one.
            _ => return std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
        }
    }
}

/// The file `url` names, relative to the directory of the file `base`: a plain path or a `file:`
/// url, percent-decoded, with `.` and `..` segments folded as a browser resolves a relative url
/// (RFC 3986), so that one file has one name.
fn local_path(base: &str, url: &str) -> Result<String, String> {
    let path = match split_scheme(url) {
        None => url,
        Some((scheme, rest)) if scheme.eq_ignore_ascii_case("file") => file_url_path(url, rest)?,
        Some(_) => return Err(format!("{url} is not a local file")),
    };
    let path = percent_decode(path)
        .ok_or_else(|| format!("{url}: not UTF-8 once its %-escapes are decoded"))?;
    let joined = Path::new(base).parent().unwrap_or(Path::new("")).join(path);
    let mut folded = PathBuf::new();
    for part in joined.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir => match folded.components().next_back() {
                Some(Component::Normal(_)) => {
                    folded.pop();
                }
                // `/..` is `/`.
                Some(Component::RootDir | Component::Prefix(_)) => {}
                _ => folded.push(".."),
            },
            part => folded.push(part),
        }
    }
    // Both parts are UTF-8, so their join is.
    Ok(folded.to_string_lossy().into_owned())
}

/// The url's scheme (`http`, `file`, …) and what follows its colon, if it has one. A single
/// letter before the colon is a Windows drive, not a scheme.
fn split_scheme(url: &str) -> Option<(&str, &str)> {
    let (scheme, rest) = url.split_once(':')?;
    let mut chars = scheme.chars();
    let is_scheme = scheme.len() > 1
        && chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
    is_scheme.then_some((scheme, rest))
}

/// The path of a `file:` url, given what follows `file:`: `///p` and `//localhost/p` are `/p`;
/// `/p` is `/p` and `p` is relative. Another host is not this machine.
fn file_url_path<'u>(url: &str, rest: &'u str) -> Result<&'u str, String> {
    let Some(authority) = rest.strip_prefix("//") else {
        return Ok(rest);
    };
    let (host, path) = authority.split_at(authority.find('/').unwrap_or(authority.len()));
    if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
        Ok(path)
    } else {
        Err(format!("{url} names the host {host:?}, not this machine"))
    }
}

/// `s` with its `%XX` escapes decoded (a `%` not followed by two hex digits is kept as written),
/// if the result is UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let hex = |b: u8| char::from(b).to_digit(16).map(|d| d as u8);
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let escaped = match bytes[i..] {
            [b'%', high, low, ..] => hex(high).zip(hex(low)).map(|(h, l)| h << 4 | l),
            _ => None,
        };
        match escaped {
            Some(byte) => {
                out.push(byte);
                i += 3;
            }
            None => {
                out.push(bytes[i]);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// Everything `reader` holds, or `None` if that is more than [`SIZE_LIMIT`] bytes; it stops
/// reading there, so an endless input (`/dev/zero`, a gzip bomb) costs no more.
pub(crate) fn read_limited(reader: impl Read) -> io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    reader.take(SIZE_LIMIT + 1).read_to_end(&mut bytes)?;
    Ok((bytes.len() as u64 <= SIZE_LIMIT).then_some(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn urls_resolve_relative_to_the_naming_file() {
        assert_eq!(
            local_path("a/b/main.wrl", "inc.wrl"),
            Ok("a/b/inc.wrl".into())
        );
        assert_eq!(
            local_path("a/b/main.wrl", "../c/x%20y.wrl"),
            Ok("a/c/x y.wrl".into())
        );
        assert_eq!(
            local_path("main.wrl", "file:///abs/x.wrl"),
            Ok("/abs/x.wrl".into())
        );
        assert_eq!(
            local_path("main.wrl", "file://localhost/x.wrl"),
            Ok("/x.wrl".into())
        );
        assert!(local_path("main.wrl", "http://example.com/x.wrl").is_err());
        assert!(local_path("main.wrl", "file://other/x.wrl").is_err());
        assert_eq!(local_path("/m.wrl", "../../x.wrl"), Ok("/x.wrl".into()));
        assert_eq!(local_path("m.wrl", "../x.wrl"), Ok("../x.wrl".into()));
    }
}
