//! The file format version, which decides the SpotLight defaults.

use spotlight::SpotLight;

/// The file format version, from the header line (classic encoding) or the `X3D` element's
/// `version` (XML encoding).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Version {
    /// `#VRML V2.0 utf8`
    Vrml97,
    /// X3D 3.x.
    X3d3 {
        /// The minor version.
        minor: u8,
    },
    /// X3D 4.x.
    X3d4 {
        /// The minor version.
        minor: u8,
    },
}

impl Version {
    /// The SpotLight defaults of this version, each by its own text: VRML97 and X3D 3.0–3.2 a
    /// hard cone (beamWidth π/2, cutOffAngle π/4); X3D 3.3 swapped them (beamWidth π/4,
    /// cutOffAngle π/2); X3D 4 beamWidth 3π/16, cutOffAngle π/2.
    #[allow(clippy::approx_constant)]
    pub const fn spot_light_defaults(self) -> SpotLight {
        match self {
            Version::Vrml97 | Version::X3d3 { minor: 0..=2 } => SpotLight::VRML97,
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

    /// Whether this is an X3D version (which reads X3D's statements and fields).
    pub const fn is_x3d(self) -> bool {
        !matches!(self, Version::Vrml97)
    }

    /// The X3D version `major.minor` names, if the loader reads it.
    pub(crate) fn x3d(version: &str) -> Option<Version> {
        let (major, minor) = version.split_once('.')?;
        if minor.is_empty() || minor.len() > 2 || !minor.bytes().all(|b| b.is_ascii_digit()) {
            return None;
        }
        let minor = minor.parse().ok()?;
        match major {
            "3" => Some(Version::X3d3 { minor }),
            "4" => Some(Version::X3d4 { minor }),
            _ => None,
        }
    }
}
