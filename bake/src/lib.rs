//! Bakes a VRML97 or X3D scene and an LED map into Rust source at build time, for
//! [`spotlight`] firmware that links no loader, no decimal parser and no `f64` code.
//!
//! In the firmware's `build.rs` (with `spotlight-bake` as a build dependency):
//!
//! ```no_run
//! use spotlight_bake::{Bake, LedMap, Tier, Unit};
//!
//! fn main() -> Result<(), spotlight_bake::Error> {
//!     Bake::new("scenes/stage.wrl")
//!         .map(LedMap::new("leds.json").unit(Unit::Millimetre))
//!         .tier(Tier::Fast)
//!         .write("stage.rs")
//! }
//! ```
//!
//! and in the firmware:
//!
//! ```ignore
//! mod stage {
//!     include!(concat!(env!("OUT_DIR"), "/stage.rs"));
//! }
//!
//! static RIG: spotlight::Rig<stage::Tier, { stage::LIGHTS.len() }> = stage::RIG;
//! let mut out = [[spotlight::fast::Level::ZERO; 3]; stage::POINTS.len()];
//! RIG.render(&stage::POINTS, &mut out);
//! ```
//!
//! The scene is read as [`Files`] reads it — classic (`.wrl`, `.x3dv`) or XML (`.x3d`, with the
//! default `xml` feature),
//! gzip-compressed or not (`.wrz`, `.x3dz`), its Inline and EXTERNPROTO files resolved relative
//! to the file that names them, inside the scene's folder (and folders [`Bake::allow`] adds) —
//! and its lights are compiled for the tier on the host, so a light that does not compile is an
//! error naming it and where it is written (unless [`Bake::skip_invalid_lights`] lets the bake
//! leave it out, with a warning naming it). A strict bake ([`Bake::strict`]) fails on any
//! warning of the loader. The source written
//! holds, in a module of the firmware's choosing:
//!
//! - `Tier`: the tier's type (`spotlight::fast::Fast` or `spotlight::precise::Precise`);
//! - `PLACED: [(SpotLight, Affine); N]`: each light's fields as read and its composed ancestor
//!   transform, as `f32` literals that round-trip bit for bit, in scene order;
//! - `LIGHTS: [Light<Tier>; N]`: each compiled by `Light::compile_placed`, a `const fn`, so
//!   rustc evaluates it while building the firmware: the result equals the light compiled at
//!   run time from the same file;
//! - `NAMES: [Option<&str>; N]`: the lights' DEF names;
//! - `RIG: Rig<Tier, N>`: the lights as a rig ([`Rig::from_lights`](spotlight::Rig::from_lights));
//! - with a map, `POINTS: [Point; M]`: the LEDs' positions (see [`map`] for the forms read, the
//!   units and the errors), exactly as `try_point_from_f64` rounds them;
//! - with a map, `RUNS: [Run; K]`: its runs of equally spaced LEDs (a strip, a matrix row, one
//!   way of a serpentine; a single LED where its neighbours are not so spaced), as
//!   [`Run::split`](spotlight::Run::split) finds them in the map's order, for
//!   `RIG.pixels_runs(&RUNS)` (lit by rows). A firmware links only what it uses: `POINTS` and
//!   `RUNS` are `const`s.
//!
//! [`Bake::write`] puts the file in `OUT_DIR`, tells cargo to rerun the build script when a file
//! it read changes, and passes the loader's warnings on as cargo warnings.
//!
//! Nothing a file holds reaches cargo or rustc as code or as a directive: each `cargo:` line
//! printed is one line however the scene, its urls, its names or the paths are written (line
//! ends, terminal escapes and other control characters are shown escaped, see
//! [`Baked::directives`]), and every name or path written into the source is a string literal or
//! a comment escaped the same way.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod files;
pub mod map;
mod source;
mod text;

pub use files::{FileResolver, Files, SIZE_LIMIT};
pub use map::{LedMap, MapError, Unit};

use source::{scene_source, write_points, write_runs};
use spotlight::{fast, precise, CompileError, Point, Run};
use spotlight_scene::{Options, PlacedLight, Scene, SceneError, WarningKind, Workspace};
use std::fmt;
use std::path::{Path, PathBuf};

/// The most lights a baked scene holds.
pub const MAX_LIGHTS: usize = 1024;

/// The most warnings kept from a load (the rest are counted; a load with more fails unless
/// lights that do not compile may be skipped, as the bake cannot tell whether one was).
const WARNINGS: usize = 1024;

/// The loader's workspace: DEF names in scope at once (a power of two) and light-graph nodes.
const NAMES: usize = 4096;
const NODES: usize = 8192;

/// The loading thread's stack: the scene lives on it, and the workspace passes through it into
/// its `Box`.
const STACK: usize = 256 << 20;

/// The scene as the bake loads it.
type BakedScene<'a> = Scene<'a, MAX_LIGHTS, WARNINGS>;

/// The tier the lights are compiled for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Tier {
    /// [`spotlight::fast`]: 8-bit LEDs.
    #[default]
    Fast,
    /// [`spotlight::precise`]: 16-bit DMX.
    Precise,
}

impl Tier {
    /// The tier's module in `spotlight` (`fast`, `precise`).
    pub const fn module(self) -> &'static str {
        match self {
            Tier::Fast => "fast",
            Tier::Precise => "precise",
        }
    }

    /// The tier's type, as the generated source names it.
    const fn type_path(self) -> &'static str {
        match self {
            Tier::Fast => "::spotlight::fast::Fast",
            Tier::Precise => "::spotlight::precise::Precise",
        }
    }

    /// Compiles `placed` in this tier (on the host, to report a light that does not compile),
    /// giving the parts of the model it needs ([`Kernel::parts`]).
    fn compile(self, placed: &PlacedLight<'_>) -> Result<u8, CompileError> {
        let kernel = match self {
            Tier::Fast => fast::Light::compile_placed(&placed.light, &placed.ancestors)?.kernel(),
            Tier::Precise => {
                precise::Light::compile_placed(&placed.light, &placed.ancestors)?.kernel()
            }
        };
        Ok(kernel.parts())
    }
}

/// A scene, an optional LED map and a tier: what to bake.
#[derive(Clone, Debug, PartialEq)]
pub struct Bake {
    scene: PathBuf,
    map: Option<LedMap>,
    tier: Tier,
    strict: bool,
    skip_invalid: bool,
    folders: Vec<PathBuf>,
}

/// What [`Bake::generate`] made: the source and what went into it.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Baked {
    /// The Rust source, for `include!`.
    pub source: String,
    /// How many lights it holds.
    pub lights: usize,
    /// The map's points (empty without a map).
    pub points: Vec<Point>,
    /// The map's runs of equally spaced points, [`Run::split`]'s (empty without a map).
    pub runs: Vec<Run>,
    /// The files read: the scene's, the files it includes and the map; and the files it
    /// includes that were not there (so a build reruns when one appears).
    pub paths: Vec<PathBuf>,
    /// The loader's warnings and the files' notes, one line each.
    pub warnings: Vec<String>,
}

/// Why a bake failed. Its `Display` is one line (what a file holds in it shown escaped, as in
/// [`Baked::directives`], and cut to about 1 000 characters).
#[derive(Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The scene file cannot be read (the path and the system's message).
    Read(String),
    /// The scene does not load: the loader's error, with file, line and column.
    Scene(Box<SceneError>),
    /// A light does not compile in the tier.
    Light {
        /// Where its SpotLight node is written (`file:line:column`).
        origin: String,
        /// Its DEF name, if it has one.
        name: Option<String>,
        /// Why it does not compile.
        error: CompileError,
    },
    /// The LED map is bad.
    Map(MapError),
    /// The load warned, and the bake fails on that: any warning under [`Bake::strict`], or more
    /// warnings than the bake keeps (it cannot tell whether a light was left out). Each warning,
    /// one line, as [`Baked::warnings`] would hold it.
    Warnings(Vec<String>),
    /// `OUT_DIR` is not set: [`Bake::write`] runs in a build script.
    NoOutDir,
    /// The source cannot be written (the path and the system's message).
    Write(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // What a file holds is shown escaped and bounded: a build log runs no escape sequence.
        let shown = |s: &str| text::excerpt_to(s, 1000);
        match self {
            Error::Read(why) | Error::Write(why) => write!(f, "{}", shown(why)),
            Error::Scene(e) => write!(f, "{}", shown(&e.to_string())),
            Error::Light {
                origin,
                name,
                error,
            } => match name {
                Some(name) => write!(f, "{}: SpotLight {}: {error}", shown(origin), shown(name)),
                None => write!(f, "{}: SpotLight: {error}", shown(origin)),
            },
            Error::Map(e) => write!(f, "{e}"),
            Error::Warnings(warnings) => {
                let first = warnings.first().map_or("", String::as_str);
                write!(f, "{}", shown(first))?;
                match warnings.len() {
                    0 | 1 => Ok(()),
                    n => write!(f, " (and {} more warnings)", n - 1),
                }
            }
            Error::NoOutDir => write!(
                f,
                "OUT_DIR is not set: Bake::write runs in a build script (Bake::generate runs anywhere)"
            ),
        }
    }
}

/// As `Display`: a build script's `main` returning `Result<(), Error>` prints this on failure.
impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for Error {}

impl From<MapError> for Error {
    fn from(e: MapError) -> Self {
        Error::Map(e)
    }
}

impl Bake {
    /// Bakes the scene file at `scene` (a path relative to the build script's package, as
    /// cargo runs it there), in the `fast` tier, loaded leniently, without a map.
    pub fn new(scene: impl Into<PathBuf>) -> Self {
        Bake {
            scene: scene.into(),
            map: None,
            tier: Tier::Fast,
            strict: false,
            skip_invalid: false,
            folders: Vec::new(),
        }
    }

    /// Bakes `map`'s points and their runs too, as `POINTS` and `RUNS`.
    pub fn map(self, map: LedMap) -> Self {
        Bake {
            map: Some(map),
            ..self
        }
    }

    /// The tier the lights are compiled for.
    pub fn tier(self, tier: Tier) -> Self {
        Bake { tier, ..self }
    }

    /// Loads strictly: unknown fields of known nodes, unreadable Inline files and SpotLight
    /// values that browsers clamp are errors ([`Options::strict`]), and so is every other
    /// warning of the loader (an Inline or EXTERNPROTO url that does not resolve, one outside
    /// the allowed folders, a cycle, …): [`Error::Warnings`].
    pub fn strict(self, strict: bool) -> Self {
        Bake { strict, ..self }
    }

    /// Lets a lenient bake leave out a SpotLight that does not compile (a cutOffAngle of 0, a
    /// zero direction, …): a [warning](Baked::warnings) names it, and the rig is baked
    /// without it. Without this (the default) such a light is an [`Error::Light`]; under
    /// [`strict`](Self::strict) it is an error either way.
    pub fn skip_invalid_lights(self, skip: bool) -> Self {
        Bake {
            skip_invalid: skip,
            ..self
        }
    }

    /// Lets the scene's Inline and EXTERNPROTO urls name files inside `folder` too (a folder of
    /// shared PROTOs or models), besides the scene's own folder: a url naming a file anywhere
    /// else is a warning naming it (an error under [`strict`](Self::strict)), and the file is
    /// not read. May be given more than once.
    pub fn allow(mut self, folder: impl Into<PathBuf>) -> Self {
        self.folders.push(folder.into());
        self
    }

    /// Loads the scene, compiles its lights, reads the map and writes the source.
    pub fn generate(&self) -> Result<Baked, Error> {
        let mut baked = std::thread::scope(|scope| {
            std::thread::Builder::new()
                .stack_size(STACK)
                .spawn_scoped(scope, || self.bake_scene())
                .map_err(|e| Error::Read(format!("cannot start the bake's thread: {e}")))?
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        })?;
        if let Some(map) = &self.map {
            baked.points = map.read()?;
            baked.runs = Run::split(&baked.points).collect();
            baked.paths.push(map.path().to_path_buf());
            write_points(&mut baked.source, &baked.points, map);
            write_runs(&mut baked.source, &baked.runs);
        }
        Ok(baked)
    }

    /// [`generate`](Self::generate)s the source into `OUT_DIR/file_name`, for a build script:
    /// prints `cargo:rerun-if-changed` for every file read and a `cargo:warning` for each
    /// warning. The file is rewritten only when its text changes.
    pub fn write(&self, file_name: impl AsRef<Path>) -> Result<(), Error> {
        let out = std::env::var_os("OUT_DIR").ok_or(Error::NoOutDir)?;
        let path = Path::new(&out).join(file_name);
        let baked = self.generate()?;
        for line in baked.directives() {
            println!("{line}");
        }
        if std::fs::read(&path).ok().as_deref() != Some(baked.source.as_bytes()) {
            std::fs::write(&path, &baked.source)
                .map_err(|e| Error::Write(format!("{}: {e}", path.display())))?;
        }
        Ok(())
    }

    /// The scene's part of the source, the files read and the warnings.
    fn bake_scene(&self) -> Result<Baked, Error> {
        let files = self.folders.iter().fold(Files::new(), Files::allow);
        let source = files.read(&self.scene).map_err(Error::Read)?;
        let options = Options::new().strict(self.strict);
        let mut workspace = Box::new(Workspace::<NAMES, NODES>::new());
        let scene = BakedScene::load_with(source, options, &mut files.resolver(), &mut *workspace)
            .map_err(|e| Error::Scene(Box::new(e)))?;
        let mut parts = 0;
        for placed in scene.lights() {
            parts |= self.tier.compile(placed).map_err(|error| Error::Light {
                origin: placed.origin.to_string(),
                name: placed.name.map(str::to_string),
                error,
            })?;
        }
        let kept = scene.warnings().kept();
        let loader: Vec<String> = kept.iter().map(|w| w.to_string()).collect();
        let dropped = scene.warnings().dropped();
        if self.strict && !loader.is_empty() {
            // The files' notes first: why a url did not resolve.
            let mut all = files.notes();
            all.extend(loader);
            if dropped > 0 {
                all.push(format!("{dropped} more warnings not shown"));
            }
            return Err(Error::Warnings(all));
        }
        if !self.skip_invalid {
            // A light the loader left out because it does not compile fails the bake.
            for warning in kept {
                if let WarningKind::InvalidLight(field) = warning.kind {
                    return Err(Error::Light {
                        origin: warning.at.to_string(),
                        name: None,
                        error: CompileError::Light(field),
                    });
                }
            }
            if dropped > 0 {
                let mut all = loader;
                all.push(format!(
                    "{dropped} more warnings than the {WARNINGS} the bake keeps: it cannot tell \
                     whether a light that does not compile was left out (fix the warnings, or \
                     let it skip such lights with Bake::skip_invalid_lights)"
                ));
                return Err(Error::Warnings(all));
            }
        }
        let mut warnings = files.notes();
        warnings.extend(loader);
        match dropped {
            0 => {}
            n => warnings.push(format!("{n} more warnings not shown")),
        }
        Ok(Baked {
            source: scene_source(&self.scene, self.tier, parts, scene.lights()),
            lights: scene.lights().len(),
            points: Vec::new(),
            runs: Vec::new(),
            paths: files.paths(),
            warnings,
        })
    }
}

impl Baked {
    /// What [`Bake::write`] prints for cargo, one line each: `cargo:rerun-if-changed=` for every
    /// path in [`paths`](Self::paths), then `cargo:warning=` for every warning.
    ///
    /// Each is one line whatever the files hold: a warning's control characters (line feeds,
    /// carriage returns, terminal escapes), line separators and bidirectional overrides are
    /// shown escaped (`\n`, `\u{1b}`), and a warning is cut to 1 000 characters. A path cargo
    /// cannot be given (one holding such a character, or not UTF-8) is watched through its
    /// nearest folder that can, with a warning saying so.
    pub fn directives(&self) -> Vec<String> {
        let mut lines = Vec::new();
        let mut warnings = Vec::new();
        for path in &self.paths {
            match path.to_str().filter(|p| text::is_plain(p)) {
                Some(p) => lines.push(format!("cargo:rerun-if-changed={p}")),
                None => {
                    let folder = path
                        .ancestors()
                        .skip(1)
                        .filter_map(Path::to_str)
                        .find(|p| !p.is_empty() && text::is_plain(p))
                        .unwrap_or(".");
                    lines.push(format!("cargo:rerun-if-changed={folder}"));
                    warnings.push(format!(
                        "{}: cargo cannot be given this path (it holds a control character or is \
                         not UTF-8); watching the folder {folder} instead",
                        path.to_string_lossy()
                    ));
                }
            }
        }
        for warning in warnings.iter().chain(&self.warnings) {
            lines.push(format!("cargo:warning={}", text::excerpt_to(warning, 1000)));
        }
        lines
    }
}
