//! The loader's state, shared by both encodings and importing neither: where the walk is, the
//! PROTO instances being read, the warnings, and the workspace it builds in. Its parts continue
//! `impl Loader` in the files below: a SpotLight's values ([`light`]), DEF and PROTO names in
//! scope ([`names`]), what grouping nodes and PROTO instances place ([`place`]) and the files an
//! Inline or EXTERNPROTO brings in ([`include`]). A file is
//! opened and read in its encoding through `open_file`, `read` and `declarations_in`, which
//! [`crate::encoding`], the one module above both encodings, adds to `Loader`.

mod include;
mod light;
mod names;
mod place;

use crate::error::{Detail, Found, SceneError};
use crate::file::File;
use crate::graph::Open;
use crate::lex::Lexer;
use crate::options::Options;
use crate::placed::PlacedLight;
use crate::source::{Origin, Resolver, Source};
use crate::store::Buf;
use crate::store::Storage;
use crate::version::Version;
use crate::warning::{Warning, WarningKind, Warnings};
use crate::workspace::{Included, Work};

/// Where the walk is.
#[derive(Clone, Copy)]
pub(crate) struct Ctx<'a> {
    pub(crate) file: File<'a>,
    /// The DEF-name scope: the file's, or a PROTO instance's body.
    pub(crate) scope: u32,
    /// The PROTO instance whose body this is (an index into the frames).
    pub(crate) frame: Option<usize>,
    /// The latest PROTO visible here.
    pub(crate) protos: Option<u32>,
    pub(crate) depth: usize,
    /// The type of the skipped node this is inside, whose lights are not placed here.
    pub(crate) inside: Option<&'a str>,
}

/// A PROTO instance being read: which PROTO, where its fields are written, and the context it
/// is written in (where its field values are read).
#[derive(Clone, Copy)]
pub(crate) struct Frame<'a> {
    pub(crate) proto: u32,
    /// After the instance's `{` (XML: the `<` of its `ProtoInstance`).
    pub(crate) fields: usize,
    pub(crate) outer: Ctx<'a>,
}

/// A field value to read: here, or (through `IS`) where the instance or the interface gives it.
pub(crate) struct Value<'a> {
    pub(crate) lex: Lexer<'a>,
    pub(crate) ctx: Ctx<'a>,
    /// Whether the value is written here (the caller's lexer moves past it).
    pub(crate) here: bool,
}

/// The loader: the caller's options, resolver and workspace, the warnings so far and the PROTO
/// instances being read.
pub(crate) struct Loader<'a, 'w, R, S: Storage<'a>, const W: usize> {
    options: Options,
    resolver: &'w mut R,
    pub(crate) ws: &'w mut Work<'a, S>,
    warnings: Warnings<'a, W>,
    pub(crate) frames: S::Nesting<Frame<'a>>,
    /// The files whose declarations an EXTERNPROTO is reading, innermost last.
    scanning: S::Nesting<&'a str>,
    /// The PROTO instances read so far.
    instances: usize,
    scopes: u32,
    top: Open,
}

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    pub(crate) fn new(options: Options, resolver: &'w mut R, ws: &'w mut Work<'a, S>) -> Self {
        ws.reset(options.depth_limit());
        let top = ws.graph.open();
        Loader {
            options,
            resolver,
            ws,
            warnings: Warnings::new(),
            frames: Buf::empty(),
            scanning: Buf::empty(),
            instances: 0,
            scopes: 0,
            top,
        }
    }

    /// Reads the main file; its top-level nodes are the scene's roots.
    pub(crate) fn main(&mut self, source: Source<'a>) -> Result<Version, SceneError> {
        let file = self.open_file(source)?;
        // Being read: an Inline of the main file is a cycle.
        let main = Included {
            name: source.name,
            node: None,
        };
        if self.ws.files.push(main).is_err() {
            return Err(SceneError::at_origin(
                Origin::new(source.name, file.text, 0),
                Detail::TooManyProtos {
                    capacity: <S::Files<Included<'a>> as Buf<_>>::CAPACITY,
                },
            ));
        }
        self.top = self.ws.graph.open();
        let ctx = self.file_ctx(file, 0);
        self.read(file, ctx)?;
        Ok(file.version)
    }

    /// The scene's lights, from the roots read by [`main`](Self::main).
    pub(crate) fn place<L: Buf<PlacedLight<'a>>>(&self, lights: &mut L) -> Result<(), SceneError> {
        self.ws.graph.place(self.top, lights)
    }

    pub(crate) fn into_warnings(self) -> Warnings<'a, W> {
        self.warnings
    }

    pub(crate) fn file_ctx(&mut self, file: File<'a>, depth: usize) -> Ctx<'a> {
        Ctx {
            file,
            scope: self.fresh_scope(),
            frame: None,
            protos: None,
            depth,
            inside: None,
        }
    }

    pub(crate) fn fresh_scope(&mut self) -> u32 {
        self.scopes = self.scopes.saturating_add(1);
        self.scopes
    }

    /// The deepest the load nests ([`Options::depth`]).
    pub(crate) fn depth_limit(&self) -> usize {
        self.options.depth_limit()
    }

    pub(crate) fn warn(&mut self, at: Origin<'a>, kind: WarningKind<'a>) {
        self.warnings.push(Warning { at, kind });
    }

    /// A field `field` that a node of type `node` does not have, written at `at`: an error if
    /// it nearly spells one of the node's fields (`suggestion`) or loading is strict, otherwise
    /// a warning (the caller skips its value). Both encodings' rule.
    pub(crate) fn unknown_field_at(
        &mut self,
        at: Origin<'a>,
        node: &'a str,
        field: &'a str,
        suggestion: Option<Found>,
    ) -> Result<(), SceneError> {
        if suggestion.is_some() || self.options.is_strict() {
            let kind = Detail::UnknownField {
                node: Found::text(node),
                field: Found::text(field),
                suggestion,
            };
            return Err(SceneError::at_origin(at, kind));
        }
        self.warn(at, WarningKind::UnknownField { node, field });
        Ok(())
    }

    /// Counts one more PROTO instance read, at `at`: at most [`Options::instances`] per load,
    /// so that PROTOs instancing each other cannot multiply the work without bound.
    pub(crate) fn expand(&mut self, at: Origin<'a>) -> Result<(), SceneError> {
        self.instances += 1;
        let limit = self.options.instance_limit();
        if self.instances > limit {
            let kind = Detail::TooManyInstances { limit };
            return Err(SceneError::at_origin(at, kind));
        }
        Ok(())
    }
}
