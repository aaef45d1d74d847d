//! The files an Inline or EXTERNPROTO brings in: resolved through the caller's resolver, read
//! once, skipped with a warning when they cannot be read.

use super::{Ctx, Loader};
use crate::error::{Detail, SceneError, SceneErrorKind};
#[cfg(feature = "xml")]
use crate::file::Encoding;
use crate::file::File;
use crate::graph::{Link, NodeId};
use crate::source::{Origin, Resolver, Source, Step, StepKind};
use crate::store::{Buf, Names, Storage};
use crate::url::split_fragment;
#[cfg(feature = "xml")]
use crate::url::{decode_entities, URL_BUFFER};
use crate::warning::WarningKind;
use crate::workspace::{Included, Proto};
use spotlight::Affine;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// Whether the file named `name` is being read (an Inline or EXTERNPROTO of it now would be
    /// a cycle).
    pub(crate) fn is_being_read(&self, name: &str) -> bool {
        self.ws
            .files
            .iter()
            .any(|f| f.name == name && f.node.is_none())
            || self.scanning.contains(&name)
    }

    /// The file `url`, written in `base`, names (in the XML encoding, its entities replaced
    /// before the resolver sees it).
    pub(crate) fn resolve_url(&mut self, base: File<'a>, url: &str) -> Option<Source<'a>> {
        #[cfg(feature = "xml")]
        if base.encoding == Encoding::Xml && url.contains('&') {
            let mut buffer = [0; URL_BUFFER];
            let decoded = decode_entities(url, &mut buffer).unwrap_or(url);
            return self.resolver.resolve(base.name, decoded);
        }
        self.resolver.resolve(base.name, url)
    }

    /// An Inline at `at` of the first of `urls` that resolves, read as a file of its own (once,
    /// however often it is inlined); a warning if none does.
    pub(crate) fn inline_urls(
        &mut self,
        urls: &[&'a str],
        ctx: Ctx<'a>,
        at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let mut warned = false;
        for &url in urls {
            let Some(source) = self.resolve_url(ctx.file, url) else {
                continue;
            };
            let node = match self.include(source, ctx, at, url) {
                Ok(node) => node,
                Err(error) if self.skips_file(&error) => {
                    self.warn(at, WarningKind::Unreadable { url, error });
                    warned = true;
                    continue;
                }
                Err(e) => return Err(e),
            };
            let step = Step {
                kind: StepKind::Inline,
                name: url,
                def: None,
                at,
            };
            let link = node.map(|node| Link { node, via: None });
            return self.ws.graph.via(link, step, at);
        }
        if !warned {
            let url = urls.first().copied().unwrap_or("");
            self.warn(at, WarningKind::Unresolved { url });
        }
        Ok(None)
    }

    /// Declares the EXTERNPROTO `name` (written at `name_at`, its urls at `at`, its interface at
    /// `interface`): the PROTO the first of `urls` that resolves declares (`file#Name`, or the
    /// file's first PROTO) stands for it; if none does, a warning says why and its instances
    /// place nothing.
    pub(crate) fn extern_proto_urls(
        &mut self,
        name: &'a str,
        name_at: Origin<'a>,
        urls: &[&'a str],
        at: Origin<'a>,
        interface: usize,
        ctx: &mut Ctx<'a>,
    ) -> Result<(), SceneError> {
        let mut found = None;
        let mut missing = None;
        let mut warned = false;
        for &url in urls {
            let (path, fragment) = split_fragment(url);
            let Some(source) = self.resolve_url(ctx.file, path) else {
                continue;
            };
            if self.is_being_read(source.name) {
                self.warn(at, WarningKind::Cycle { url });
                warned = true;
                continue;
            }
            let file = match self.open_file(source) {
                Ok(file) => file,
                Err(error) if self.skips_file(&error) => {
                    self.warn(at, WarningKind::Unreadable { url, error });
                    warned = true;
                    continue;
                }
                Err(e) => return Err(e),
            };
            // A PROTO of the other encoding is not instanced (see the module docs).
            if file.encoding != ctx.file.encoding {
                self.warn(at, WarningKind::OtherEncoding { url });
                warned = true;
                continue;
            }
            if self.scanning.push(source.name).is_err() {
                let limit = <S::Nesting<&'a str> as Buf<_>>::CAPACITY;
                let kind = Detail::TooDeep { limit };
                return Err(SceneError::at_origin(name_at, kind));
            }
            let protos = self.ws.protos.len();
            let target = self.declarations_in(file, ctx.depth + 1, fragment);
            self.scanning.pop();
            match target {
                Ok(Some(target)) => {
                    found = Some(target);
                    break;
                }
                Ok(None) => missing = missing.or(Some(url)),
                Err(error) if self.skips_file(&error) => {
                    self.ws.protos.truncate(protos);
                    self.warn(at, WarningKind::Unreadable { url, error });
                    warned = true;
                }
                Err(e) => return Err(e),
            }
        }
        let proto = match found.and_then(|t| self.ws.protos.get(t as usize)) {
            Some(t) => Proto {
                name,
                prev: ctx.protos,
                ..*t
            },
            None => {
                let kind = match missing {
                    Some(url) => Some(WarningKind::MissingProto { url }),
                    None if warned => None,
                    None => Some(WarningKind::Unresolved {
                        url: urls.first().copied().unwrap_or(""),
                    }),
                };
                if let Some(kind) = kind {
                    self.warn(at, kind);
                }
                Proto {
                    name,
                    file: ctx.file,
                    interface,
                    body: None,
                    prev: ctx.protos,
                    sees: ctx.protos,
                }
            }
        };
        ctx.protos = Some(self.declare(name_at, proto)?);
        Ok(())
    }

    /// The node of the inlined file `source`, read now unless it was read before.
    pub(crate) fn include(
        &mut self,
        source: Source<'a>,
        ctx: Ctx<'a>,
        at: Origin<'a>,
        url: &'a str,
    ) -> Result<Option<NodeId>, SceneError> {
        let known = self.ws.files.iter().position(|f| f.name == source.name);
        match known.map(|i| self.ws.files[i].node) {
            Some(Some(node)) => return Ok(node),
            Some(_) => {
                self.warn(at, WarningKind::Cycle { url });
                return Ok(None);
            }
            None => {}
        }
        let index = self.ws.files.len();
        let included = Included {
            name: source.name,
            node: None,
        };
        if self.ws.files.push(included).is_err() {
            let kind = Detail::TooManyProtos {
                capacity: <S::Files<Included<'a>> as Buf<_>>::CAPACITY,
            };
            return Err(SceneError::at_origin(at, kind));
        }
        let (names, protos, frames) =
            (self.ws.names.len(), self.ws.protos.len(), self.frames.len());
        let open = self.ws.graph.open();
        let read = self.open_file(source).and_then(|file| {
            let inner = Ctx {
                inside: ctx.inside,
                ..self.file_ctx(file, ctx.depth)
            };
            self.read(file, inner)
        });
        let node = match read {
            Ok(()) => self.ws.graph.close(open, |_| true, Affine::IDENTITY, at),
            Err(e) => {
                self.ws.graph.discard(open);
                Err(e)
            }
        };
        // The file's DEF names, PROTOs and instances end with it (an included file sees no
        // scope but its own, so everything recorded since is its own).
        self.ws.names.truncate(names);
        self.ws.protos.truncate(protos);
        self.frames.truncate(frames);
        match node {
            Ok(node) => {
                self.ws.files[index].node = Some(node);
                Ok(node)
            }
            Err(e) => {
                // Not read: a later Inline of it tries again (and warns again).
                self.ws.files.truncate(index);
                Err(e)
            }
        }
    }

    /// Whether `e`, met in an included file, lets the load go on without that file (with a
    /// warning): any error but a capacity exceeded, unless loading strictly.
    pub(crate) fn skips_file(&self, e: &SceneError) -> bool {
        use SceneErrorKind::*;
        let capacity = matches!(
            e.kind(),
            TooManyLights
                | TooManyNames
                | TooManyNodes
                | TooManyProtos
                | TooManyInstances
                | TooDeep
        );
        !capacity && !self.options.is_strict()
    }
}
