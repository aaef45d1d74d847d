//! The loader's state, shared by both encodings: the workspace it builds in, the files it has
//! read, the DEF-name scopes, the PROTOs in scope and the PROTO instances being read.

use super::error::{Detail, Found, SceneError, SceneErrorKind};
use super::graph::{Link, NodeId, Open};
use super::lex::{Kind, Lexer};
use super::source::{Origin, Resolver, Source, Step, StepKind};
use super::units::Units;
use super::url::split_fragment;
#[cfg(feature = "xml")]
use super::url::{decode_entities, URL_BUFFER};
use super::warning::{Warning, WarningKind, Warnings};
use super::{
    Options, PlacedLight, Version, Workspace, MAX_FILES, MAX_INSTANCES, MAX_NESTING, MAX_PROTOS,
};
use core::f32::consts::FRAC_PI_2;
use heapless::Vec;
use spotlight::{Affine, Field, SpotLight};

/// How a file is written.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Encoding {
    /// VRML97 and X3D's classic encoding (`.wrl`, `.x3dv`).
    Classic,
    /// X3D's XML encoding (`.x3d`).
    #[cfg(feature = "xml")]
    Xml,
}

/// How far above π/2 an angle written as π/2 rounded may be (`1.5708` is 3.7e-6 above it).
const ROUNDED_HALF_PI: f32 = 1e-4;

/// One file's text, how it is written, and the version its header gives.
#[derive(Clone, Copy)]
pub(crate) struct File<'a> {
    pub(super) name: &'a str,
    pub(super) text: &'a str,
    pub(super) version: Version,
    pub(super) encoding: Encoding,
    /// Its UNIT statements so far.
    pub(super) units: Units,
}

impl<'a> File<'a> {
    pub(super) fn lexer(&self, at: usize) -> Lexer<'a> {
        Lexer::at(self.name, self.text, at)
    }
}

/// A PROTO in scope (an EXTERNPROTO that resolved is the PROTO it names).
pub(crate) struct Proto<'a> {
    pub(super) name: &'a str,
    /// Where its interface and body are written.
    pub(super) file: File<'a>,
    /// After its interface's `[` (XML: the `<` of its `ProtoDeclare` or `ExternProtoDeclare`).
    pub(super) interface: usize,
    /// After its body's `{` (XML: the `<` of its `ProtoBody`); `None` for an EXTERNPROTO that
    /// did not resolve.
    pub(super) body: Option<usize>,
    /// The PROTO declared before it where it is declared (the lookup chain).
    pub(super) prev: Option<u16>,
    /// The latest PROTO its body sees.
    pub(super) sees: Option<u16>,
}

/// A file an Inline brought in, by its resolved name: its node, once read.
pub(crate) struct Included<'a> {
    pub(super) name: &'a str,
    /// `None` while it is being read (so that reading it again is a cycle).
    pub(super) node: Option<Option<NodeId>>,
}

/// Where the walk is.
#[derive(Clone, Copy)]
pub(super) struct Ctx<'a> {
    pub(super) file: File<'a>,
    /// The DEF-name scope: the file's, or a PROTO instance's body.
    pub(super) scope: u32,
    /// The PROTO instance whose body this is (an index into the frames).
    pub(super) frame: Option<usize>,
    /// The latest PROTO visible here.
    pub(super) protos: Option<u16>,
    pub(super) depth: usize,
    /// The type of the skipped node this is inside, whose lights are not placed here.
    pub(super) inside: Option<&'a str>,
}

/// A PROTO instance being read: which PROTO, where its fields are written, and the context it
/// is written in (where its field values are read).
#[derive(Clone, Copy)]
pub(super) struct Frame<'a> {
    pub(super) proto: u16,
    /// After the instance's `{` (XML: the `<` of its `ProtoInstance`).
    pub(super) fields: usize,
    pub(super) outer: Ctx<'a>,
}

/// A field value to read: here, or (through `IS`) where the instance or the interface gives it.
pub(super) struct Value<'a> {
    pub(super) lex: Lexer<'a>,
    pub(super) ctx: Ctx<'a>,
    /// Whether the value is written here (the caller's lexer moves past it).
    pub(super) here: bool,
}

pub(crate) struct Loader<'a, 'w, R, const NAMES: usize, const NODES: usize, const W: usize> {
    pub(super) options: Options,
    pub(super) resolver: &'w mut R,
    pub(super) ws: &'w mut Workspace<'a, NAMES, NODES>,
    pub(super) warnings: Warnings<'a, W>,
    pub(super) frames: Vec<Frame<'a>, MAX_NESTING>,
    /// The files whose declarations an EXTERNPROTO is reading, innermost last.
    pub(super) scanning: Vec<&'a str, MAX_NESTING>,
    /// The PROTO instances read so far.
    pub(super) instances: usize,
    pub(super) scopes: u32,
    pub(super) top: Open,
}

/// The text of `source`, or why it cannot be read.
pub(crate) fn decode<'a>(source: Source<'a>) -> Result<&'a str, SceneError> {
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

/// The version a classic header line names.
pub(super) fn header(name: &str, text: &str) -> Result<Version, SceneError> {
    let line = text.split(['\n', '\r']).next().unwrap_or("");
    let line = if line.starts_with('#') { line } else { "" };
    let mut words = line.split([' ', '\t']).filter(|w| !w.is_empty());
    let version = match (words.next(), words.next(), words.next()) {
        (Some("#VRML"), Some("V2.0"), Some("utf8")) => Some(Version::Vrml97),
        (Some("#VRML"), Some("V1.0"), _) => {
            let e = Detail::Vrml1;
            return Err(SceneError::at_origin(Origin::new(name, text, 0), e));
        }
        (Some("#X3D"), Some(v), Some("utf8")) => v.strip_prefix('V').and_then(Version::x3d),
        _ => None,
    };
    version.ok_or_else(|| SceneError::at_origin(Origin::new(name, text, 0), Detail::Header))
}

impl<'a, 'w, R: Resolver<'a>, const NAMES: usize, const NODES: usize, const W: usize>
    Loader<'a, 'w, R, NAMES, NODES, W>
{
    pub(crate) fn new(
        options: Options,
        resolver: &'w mut R,
        ws: &'w mut Workspace<'a, NAMES, NODES>,
    ) -> Self {
        let top = ws.graph.open();
        Loader {
            options,
            resolver,
            ws,
            warnings: Warnings::new(),
            frames: Vec::new(),
            scanning: Vec::new(),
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
                    capacity: MAX_FILES,
                },
            ));
        }
        self.top = self.ws.graph.open();
        let ctx = self.file_ctx(file, 0);
        self.read(file, ctx)?;
        Ok(file.version)
    }

    /// The scene's lights, from the roots read by [`main`](Self::main).
    pub(crate) fn place<const N: usize>(
        &self,
        lights: &mut Vec<PlacedLight<'a>, N>,
    ) -> Result<(), SceneError> {
        self.ws.graph.place(self.top, lights)
    }

    pub(crate) fn into_warnings(self) -> Warnings<'a, W> {
        self.warnings
    }

    /// A SpotLight read at `at` in `file` (DEF'd as `def`), its fields' values written at
    /// `written` (indexed by [`Field`]), built into the graph; `None` if it is not placed.
    ///
    /// - The file's UNIT statements convert what is written to metres and radians.
    /// - Values above the range the tiers model are clamped with a warning where browsers
    ///   clamp them: beamWidth and cutOffAngle above π/2 (silently when written as π/2 rounded,
    ///   as in `1.5708`), intensity, ambientIntensity and colour components above 1. Under
    ///   strict loading they are errors, except X3D 4's intensities above 1, which are valid.
    /// - Any other value out of range is an error under strict loading; otherwise the light
    ///   is not placed, with a warning (as a browser renders the rest of the scene).
    pub(super) fn spot_light_node(
        &mut self,
        mut light: SpotLight,
        written: &[Option<Origin<'a>>; 10],
        def: Option<&'a str>,
        at: Origin<'a>,
        ctx: Ctx<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let value_at = |field: Field| written[field as usize].unwrap_or(at);
        let is_written = |field: Field| written[field as usize].is_some();
        ctx.file.units.convert(&mut light, is_written);
        let strict = self.options.is_strict();
        let x3d4 = matches!(ctx.file.version, Version::X3d4 { .. });
        let [r, g, b] = &mut light.color;
        for (field, value, limit, valid_above) in [
            (Field::BeamWidth, &mut light.beam_width, FRAC_PI_2, false),
            (
                Field::CutOffAngle,
                &mut light.cut_off_angle,
                FRAC_PI_2,
                false,
            ),
            (Field::Intensity, &mut light.intensity, 1.0, x3d4),
            (
                Field::AmbientIntensity,
                &mut light.ambient_intensity,
                1.0,
                false,
            ),
            (Field::Color, r, 1.0, false),
            (Field::Color, g, 1.0, false),
            (Field::Color, b, 1.0, false),
        ] {
            if *value <= limit {
                continue;
            }
            let rounded = limit == FRAC_PI_2 && *value <= limit + ROUNDED_HALF_PI;
            if !rounded {
                if strict && !valid_above {
                    continue; // validation reports it
                }
                let kind = WarningKind::Clamped {
                    field,
                    value: *value,
                    to: limit,
                };
                self.warn(value_at(field), kind);
            }
            *value = limit;
        }
        if let Err(e) = light.validate() {
            if strict {
                let kind = Detail::InvalidLight(e);
                return Err(SceneError::at_origin(value_at(e.field), kind));
            }
            self.warn(value_at(e.field), WarningKind::InvalidLight(e));
            return Ok(None);
        }
        if let Some(inside) = ctx.inside {
            self.warn(at, WarningKind::LightNotPlaced { inside });
        }
        let node = self.ws.graph.light(def, light, at)?;
        Ok(Some(Link { node, via: None }))
    }

    /// Counts one more PROTO instance read, at `at`: at most [`MAX_INSTANCES`] per load, so
    /// that PROTOs instancing each other cannot multiply the work without bound.
    pub(super) fn expand(&mut self, at: Origin<'a>) -> Result<(), SceneError> {
        self.instances += 1;
        if self.instances > MAX_INSTANCES {
            let kind = Detail::TooManyInstances {
                limit: MAX_INSTANCES,
            };
            return Err(SceneError::at_origin(at, kind));
        }
        Ok(())
    }

    /// Whether the file named `name` is being read (an Inline or EXTERNPROTO of it now would be
    /// a cycle).
    pub(super) fn is_being_read(&self, name: &str) -> bool {
        self.ws
            .files
            .iter()
            .any(|f| f.name == name && f.node.is_none())
            || self.scanning.contains(&name)
    }

    /// The text of `source`, its encoding and its version.
    pub(super) fn open_file(&mut self, source: Source<'a>) -> Result<File<'a>, SceneError> {
        let text = decode(source)?;
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.trim_start().starts_with('<') {
            #[cfg(feature = "xml")]
            return super::xml::open(source.name, text);
            #[cfg(not(feature = "xml"))]
            return Err(SceneError::at_origin(
                Origin::new(source.name, text, 0),
                Detail::XmlNotEnabled,
            ));
        }
        let version = header(source.name, text)?;
        Ok(File {
            name: source.name,
            text,
            version,
            encoding: Encoding::Classic,
            units: Units::BASE,
        })
    }

    pub(super) fn file_ctx(&mut self, file: File<'a>, depth: usize) -> Ctx<'a> {
        Ctx {
            file,
            scope: self.fresh_scope(),
            frame: None,
            protos: None,
            depth,
            inside: None,
        }
    }

    pub(super) fn fresh_scope(&mut self) -> u32 {
        self.scopes = self.scopes.saturating_add(1);
        self.scopes
    }

    pub(super) fn warn(&mut self, at: Origin<'a>, kind: WarningKind<'a>) {
        self.warnings.push(Warning { at, kind });
    }

    /// A field `field` that a node of type `node` does not have, written at `at`: an error if
    /// it nearly spells one of the node's fields (`suggestion`) or loading is strict, otherwise
    /// a warning (the caller skips its value). Both encodings' rule.
    pub(super) fn unknown_field_at(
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

    pub(super) fn declare(&mut self, at: Origin<'a>, proto: Proto<'a>) -> Result<u16, SceneError> {
        let index = self.ws.protos.len() as u16;
        let kind = Detail::TooManyProtos {
            capacity: MAX_PROTOS,
        };
        self.ws
            .protos
            .push(proto)
            .map_err(|_| SceneError::at_origin(at, kind))?;
        Ok(index)
    }

    /// `USE name` written at `at` (the name at `name_at`) in `scope`: a link to the node of the
    /// most recent DEF of `name` (`None` if it places no light), or an error if there is none.
    pub(super) fn use_name(
        &self,
        scope: u32,
        name: &'a str,
        at: Origin<'a>,
        name_at: Origin<'a>,
    ) -> Result<Option<Link<'a>>, SceneError> {
        let Some(node) = self.ws.names.get(&(scope, name)) else {
            let kind = Detail::UndefinedName(Found::text(name));
            return Err(SceneError::at_origin(name_at, kind));
        };
        let via = Some(Step {
            kind: StepKind::Use,
            name,
            at,
        });
        Ok(node.map(|node| Link { node, via }))
    }

    /// `DEF name` (written at `at`) in `scope` for what `link` places.
    pub(super) fn define(
        &mut self,
        scope: u32,
        name: &'a str,
        link: Option<Link<'a>>,
        at: Origin<'a>,
    ) -> Result<(), SceneError> {
        let node = match link {
            Some(link) => Some(self.ws.graph.node_of(link, at)?),
            None => None,
        };
        if self.ws.names.insert((scope, name), node).is_err() {
            let kind = Detail::TooManyNames { capacity: NAMES };
            return Err(SceneError::at_origin(at, kind));
        }
        Ok(())
    }

    /// The file `url`, written in `base`, names (in the XML encoding, its entities replaced
    /// before the resolver sees it).
    pub(super) fn resolve_url(&mut self, base: File<'a>, url: &str) -> Option<Source<'a>> {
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
    pub(super) fn inline_urls(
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
    pub(super) fn extern_proto_urls(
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
                let kind = Detail::TooDeep { limit: MAX_NESTING };
                return Err(SceneError::at_origin(name_at, kind));
            }
            let protos = self.ws.protos.len();
            let target = match file.encoding {
                Encoding::Classic => self.declarations(file, ctx.depth + 1, fragment),
                #[cfg(feature = "xml")]
                Encoding::Xml => self.xml_declarations(file, ctx.depth + 1, fragment),
            };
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

    /// The PROTO `name` visible from `latest`.
    pub(super) fn find_proto(&self, name: &str, mut latest: Option<u16>) -> Option<u16> {
        while let Some(i) = latest {
            let p = &self.ws.protos[i as usize];
            if p.name == name {
                return Some(i);
            }
            latest = p.prev;
        }
        None
    }

    /// Forgets the DEF names of `scope`, all recorded since the names table held `mark`.
    pub(super) fn leave_scope(&mut self, scope: u32, mark: usize) {
        for i in (mark..self.ws.names.len()).rev() {
            let key = self.ws.names.get_index(i).map(|(k, _)| *k);
            if let Some(key) = key.filter(|k| k.0 == scope) {
                self.ws.names.swap_remove(&key);
            }
        }
    }

    /// The node of the inlined file `source`, read now unless it was read before.
    pub(super) fn include(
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
                capacity: MAX_FILES,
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
    pub(super) fn skips_file(&self, e: &SceneError) -> bool {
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

    /// Reads the statements of `file`, in its encoding, into the innermost open node.
    pub(super) fn read(&mut self, file: File<'a>, ctx: Ctx<'a>) -> Result<(), SceneError> {
        match file.encoding {
            Encoding::Classic => self.statements(file.lexer(0), ctx, Kind::End),
            #[cfg(feature = "xml")]
            Encoding::Xml => self.xml_document(file, ctx),
        }
    }
}
