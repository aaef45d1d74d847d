//! The SpotLights of a scene, loaded.

use crate::error::SceneError;
use crate::loader::Loader;
use crate::options::Options;
use crate::placed::PlacedLight;
use crate::source::{NoResolver, Resolver, Source};
use crate::store::{Buf, Storage};
use crate::version::Version;
use crate::warning::Warnings;
#[cfg(feature = "alloc")]
use crate::workspace::VecWorkspace;
use crate::workspace::Work;
use crate::workspace::{DefaultWorkspace, Workspace};
use heapless::Vec;

/// One load of `source` in `work`: the main file's version, the lights in the order the scene
/// places them, and the warnings.
fn read<'a, R: Resolver<'a>, S: Storage<'a>, L: Buf<PlacedLight<'a>>, const W: usize>(
    source: Source<'a>,
    options: Options,
    resolver: &mut R,
    work: &mut Work<'a, S>,
) -> Result<(Version, L, Warnings<'a, W>), SceneError> {
    let mut loader = Loader::new(options, resolver, work);
    let version = loader.main(source)?;
    let mut lights = L::empty();
    loader.place(&mut lights)?;
    Ok((version, lights, loader.into_warnings()))
}

/// The SpotLights of a scene, at most `N`, in the order the scene graph places them (a USE adds
/// its lights where it occurs), and up to `W` of the load's warnings.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene<'a, const N: usize, const W: usize = 8> {
    version: Version,
    lights: Vec<PlacedLight<'a>, N>,
    warnings: Warnings<'a, W>,
}

/// The version, the lights and the warnings.
#[cfg(feature = "defmt")]
impl<const N: usize, const W: usize> defmt::Format for Scene<'_, N, W> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "Scene {{ version: {}, lights: {}, warnings: {} }}",
            self.version(),
            self.lights(),
            self.warnings()
        )
    }
}

impl<'a, const N: usize, const W: usize> Scene<'a, N, W> {
    /// Loads a scene from the text of a `.wrl` or `.x3d` file: leniently, without a resolver
    /// (an Inline or EXTERNPROTO is a warning), in a [`DefaultWorkspace`] on the stack (for
    /// larger scenes or smaller stacks, [`load_with`](Self::load_with) takes one of any size).
    ///
    /// Returns the first error, with its line and column.
    pub fn load(text: &'a str) -> Result<Self, SceneError> {
        Self::load_bytes(text.as_bytes())
    }

    /// [`load`](Self::load) from bytes, which must be UTF-8.
    pub fn load_bytes(bytes: &'a [u8]) -> Result<Self, SceneError> {
        let source = Source { name: "", bytes };
        Self::load_with(
            source,
            Options::new(),
            &mut NoResolver,
            &mut DefaultWorkspace::new(),
        )
    }

    /// Loads the scene in `source` with `options`, resolving Inline and EXTERNPROTO urls with
    /// `resolver`, in `workspace`.
    pub fn load_with<R: Resolver<'a>, const NAMES: usize, const NODES: usize>(
        source: Source<'a>,
        options: Options,
        resolver: &mut R,
        workspace: &mut Workspace<'a, NAMES, NODES>,
    ) -> Result<Self, SceneError> {
        let (version, lights, warnings) = read(source, options, resolver, &mut workspace.work)?;
        Ok(Scene {
            version,
            lights,
            warnings,
        })
    }

    /// The main file's version.
    pub fn version(&self) -> Version {
        self.version
    }

    /// The lights, in the order the scene places them.
    pub fn lights(&self) -> &[PlacedLight<'a>] {
        &self.lights
    }

    /// What the loader skipped or could not follow.
    pub fn warnings(&self) -> &Warnings<'a, W> {
        &self.warnings
    }
}

/// The SpotLights of a scene in a vector (feature `alloc`, for a host: the bake, the command):
/// as many as the scene places, in the order the scene graph places them, and up to `W` of the
/// load's warnings (the rest counted). Loaded by the same reader as [`Scene`], in a
/// [`VecWorkspace`], so no capacity of the loader stops it; nesting is bounded by
/// [`Options::depth`] ([`Options::HOST`]: 1 024 levels).
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct VecScene<'a, const W: usize = 8> {
    version: Version,
    lights: alloc::vec::Vec<PlacedLight<'a>>,
    warnings: Warnings<'a, W>,
}

#[cfg(feature = "alloc")]
impl<'a, const W: usize> VecScene<'a, W> {
    /// Loads a scene from the text of a `.wrl` or `.x3d` file: leniently, with
    /// [`Options::HOST`]'s limits, without a resolver (an Inline or EXTERNPROTO is a warning).
    ///
    /// Returns the first error, with its line and column.
    pub fn load(text: &'a str) -> Result<Self, SceneError> {
        Self::load_bytes(text.as_bytes())
    }

    /// [`load`](Self::load) from bytes, which must be UTF-8.
    pub fn load_bytes(bytes: &'a [u8]) -> Result<Self, SceneError> {
        let source = Source { name: "", bytes };
        Self::load_with(
            source,
            Options::HOST,
            &mut NoResolver,
            &mut VecWorkspace::new(),
        )
    }

    /// Loads the scene in `source` with `options`, resolving Inline and EXTERNPROTO urls with
    /// `resolver`, in `workspace`.
    pub fn load_with<R: Resolver<'a>>(
        source: Source<'a>,
        options: Options,
        resolver: &mut R,
        workspace: &mut VecWorkspace<'a>,
    ) -> Result<Self, SceneError> {
        let (version, lights, warnings) = read(source, options, resolver, &mut workspace.work)?;
        Ok(VecScene {
            version,
            lights,
            warnings,
        })
    }

    /// The main file's version.
    pub fn version(&self) -> Version {
        self.version
    }

    /// The lights, in the order the scene places them.
    pub fn lights(&self) -> &[PlacedLight<'a>] {
        &self.lights
    }

    /// What the loader skipped or could not follow.
    pub fn warnings(&self) -> &Warnings<'a, W> {
        &self.warnings
    }
}
