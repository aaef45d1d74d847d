//! Scenes: the SpotLights of a VRML97 (or X3D classic encoding) file, placed by their ancestors.
//!
//! [`Scene::load`] reads a `.wrl` file without allocating: it keeps each SpotLight with its DEF
//! name and its composed ancestor transform, up to the scene's capacity, and nothing else.
//!
//! - **Read:** the header `#VRML V2.0 utf8`, `#X3D V3.x utf8` or `#X3D V4.x utf8` (it decides the
//!   SpotLight defaults, [`Version::spot_light_defaults`]); SpotLight with all its fields;
//!   Transform (translation, rotation, scale, scaleOrientation and center, composed in the VRML97
//!   order T·C·R·SR·S·−SR·−C); Group, Anchor, Collision, Switch (only the chosen child), Billboard,
//!   LOD and, in X3D, StaticGroup; `DEF`/`USE` (a USEd node places its lights again under the
//!   USE's ancestors).
//! - **Documented choices:** a Billboard's rotation depends on the viewer, which a scene file does
//!   not fix, so Billboard is read as a Group; an LOD places its first (most detailed) level;
//!   a Collision's proxy is never rendered and places nothing; X3D's `global` field is read and
//!   every light lights every point (the VRML97 rule).
//! - **Skipped by their brackets:** every other node (geometry, appearance, interpolators,
//!   sensors, Script, Inline, prototype instances and unknown types, with any lights inside them),
//!   ROUTE, PROTO and EXTERNPROTO declarations, and X3D's PROFILE, COMPONENT, META, UNIT, IMPORT
//!   and EXPORT statements. Comments, commas, strings with `\"` and `\\` escapes and every VRML
//!   number form (`1`, `-.5`, `1.`, `2e-3`, `0x1F` for integers) are read.
//! - **Rejected, with line and column:** a missing header, unbalanced brackets, truncated input,
//!   malformed numbers, values of the wrong type, fields the known nodes do not have, `USE` of an
//!   undefined name, more lights than the capacity ([`SceneErrorKind::TooManyLights`]), nesting
//!   deeper than [`MAX_DEPTH`], and SpotLight values out of range (the light's
//!   [`InvalidField`](crate::InvalidField), at the value). X3D 4's intensities above 1 are
//!   out of range here: the tiers model the VRML97 range [0, 1].

mod error;
mod lex;
mod load;

pub use error::{Excerpt, Expected, FieldType, Found, SceneError, SceneErrorKind};

use crate::{math, reference, Affine, SpotLight, TransformError};
use heapless::Vec;

/// The deepest nesting of nodes the loader follows (each USE counts as one more level).
pub const MAX_DEPTH: usize = 32;

/// How many DEF'd nodes that place lights [`Scene::load`] keeps for later `USE`s.
pub const DEFINITIONS: usize = 32;

/// The file format version, from the header line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// `#VRML V2.0 utf8`
    Vrml97,
    /// `#X3D V3.x utf8`
    X3d3 {
        /// The minor version.
        minor: u8,
    },
    /// `#X3D V4.x utf8`
    X3d4 {
        /// The minor version.
        minor: u8,
    },
}

impl Version {
    /// The SpotLight defaults of this version: VRML97's hard cone (beamWidth π/2, cutOffAngle
    /// π/4); X3D 3's beamWidth π/4, cutOffAngle π/2; X3D 4's beamWidth 3π/16, cutOffAngle π/2.
    #[allow(clippy::approx_constant)]
    pub const fn spot_light_defaults(self) -> SpotLight {
        match self {
            Version::Vrml97 => SpotLight::VRML97,
            Version::X3d3 { .. } => SpotLight {
                beam_width: 0.785398,
                cut_off_angle: 1.570796,
                ..SpotLight::VRML97
            },
            Version::X3d4 { .. } => SpotLight {
                beam_width: 0.589049,
                cut_off_angle: 1.570796,
                ..SpotLight::VRML97
            },
        }
    }

    /// The version a header line names, if it is one the loader reads.
    fn from_header(text: &str) -> Option<Version> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let line = text.split(['\n', '\r']).next().unwrap_or("");
        if !line.starts_with('#') {
            return None;
        }
        let mut words = line.split([' ', '\t']).filter(|w| !w.is_empty());
        let version = match (words.next()?, words.next()?, words.next()?) {
            ("#VRML", "V2.0", "utf8") => Version::Vrml97,
            ("#X3D", v, "utf8") => {
                let (major, minor) = v.strip_prefix('V')?.split_once('.')?;
                let minor = minor.parse().ok()?;
                match major {
                    "3" => Version::X3d3 { minor },
                    "4" => Version::X3d4 { minor },
                    _ => return None,
                }
            }
            _ => return None,
        };
        Some(version)
    }
}

/// A SpotLight as the scene places it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedLight<'a> {
    /// The SpotLight's DEF name, if it has one.
    pub name: Option<&'a str>,
    /// The light's fields as read, with the version's defaults filled in.
    pub light: SpotLight,
    /// Its ancestor transforms, composed (local → world).
    pub ancestors: Affine,
}

impl PlacedLight<'_> {
    /// The apex in world coordinates.
    pub fn world_location(&self) -> [f64; 3] {
        self.ancestors.apply(math::widen(self.light.location))
    }

    /// The cone's axis in world coordinates, unit length (the linear part applied to
    /// `direction`, normalised); the zero vector if the transform collapses it.
    pub fn world_direction(&self) -> [f64; 3] {
        let d = self
            .ancestors
            .apply_linear(math::widen(self.light.direction));
        if math::norm(d) > 0.0 {
            math::normalize(d)
        } else {
            [0.0; 3]
        }
    }

    /// The reference colour arriving at a world `point` (the light evaluated in its local frame,
    /// [`reference::color`]); an error if the ancestor transform is singular or not finite.
    pub fn reference_color(&self, point: [f64; 3]) -> Result<[f64; 3], TransformError> {
        Ok(reference::color(
            &self.light,
            self.ancestors.to_local(point)?,
        ))
    }
}

/// The SpotLights of a scene file, at most `N`, in file order (a USE adds its lights where it
/// occurs).
#[derive(Clone, Debug, PartialEq)]
pub struct Scene<'a, const N: usize> {
    version: Version,
    lights: Vec<PlacedLight<'a>, N>,
}

impl<'a, const N: usize> Scene<'a, N> {
    /// Loads a scene from the text of a `.wrl` file, keeping up to [`DEFINITIONS`] DEF'd nodes
    /// that place lights.
    ///
    /// Returns the first error, with its line and column.
    pub fn load(text: &'a str) -> Result<Self, SceneError> {
        Self::load_with::<DEFINITIONS>(text)
    }

    /// [`load`](Self::load), keeping up to `D` DEF'd nodes that place lights.
    pub fn load_with<const D: usize>(text: &'a str) -> Result<Self, SceneError> {
        let Some(version) = Version::from_header(text) else {
            return Err(SceneError::at(text, 0, SceneErrorKind::Header));
        };
        let mut loader = load::Loader::<N, D>::new(text, version);
        loader.file()?;
        Ok(Scene {
            version,
            lights: loader.lights,
        })
    }

    /// [`load`](Self::load) from bytes, which must be UTF-8.
    pub fn load_bytes(bytes: &'a [u8]) -> Result<Self, SceneError> {
        match core::str::from_utf8(bytes) {
            Ok(text) => Self::load(text),
            Err(e) => {
                let valid = core::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or("");
                Err(SceneError::at(valid, valid.len(), SceneErrorKind::NotUtf8))
            }
        }
    }

    /// The file's version.
    pub fn version(&self) -> Version {
        self.version
    }

    /// The lights, in the order the file places them.
    pub fn lights(&self) -> &[PlacedLight<'a>] {
        &self.lights
    }
}
