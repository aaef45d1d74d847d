//! Why a light cannot be compiled: [`CompileError`], with what was wrong and what is allowed.

use crate::light::InvalidField;
use crate::text::message;
use crate::transform::TransformError;

/// Why a light cannot be compiled.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CompileError {
    /// A field is outside its VRML97 range.
    Light(InvalidField),
    /// The ancestor transform is not finite or not invertible.
    Transform(TransformError),
    /// The ancestor transform's linear part is so ill-conditioned (its condition number
    /// ‖A‖_F·‖A⁻¹‖_F is above [`CONDITION_LIMIT`](crate::CONDITION_LIMIT)) that it is
    /// singular to the precision of its entries.
    IllConditioned {
        /// Its condition number ‖A‖_F·‖A⁻¹‖_F.
        condition: f64,
    },
    /// The light's world location has a component beyond
    /// ±[`LOCATION_LIMIT`](crate::LOCATION_LIMIT).
    LocationOutOfRange {
        /// Which component (0, 1, 2).
        component: u8,
        /// Its world value.
        value: f64,
    },
    /// The light needs parts of the model its tier, an [`Only`](crate::Only), leaves out.
    PartsLeftOut {
        /// The parts needed and left out, as [`Kernel`](crate::Kernel)'s bits.
        missing: u8,
    },
}

message!(CompileError, |e, f| {
    match *e {
        CompileError::Light(e) => out!(f, "{}", e),
        CompileError::Transform(e) => out!(f, "{}", e),
        CompileError::IllConditioned { condition } => out!(
            f,
            "transform is ill-conditioned (condition number {}); allowed: at most 2^24",
            condition
        ),
        CompileError::LocationOutOfRange { component, value } => out!(
            f,
            "world location[{}] = {} is out of range; allowed: [-2^30, 2^30]",
            component,
            value
        ),
        CompileError::PartsLeftOut { missing } => {
            out!(f, "the light needs");
            let mut first = true;
            for (bit, part) in PART_NAMES {
                if missing & bit != 0 {
                    out!(f, "{} {}", if first { "" } else { "," }, part);
                    first = false;
                }
            }
            out!(
                f,
                ", which its tier leaves out; allowed: a tier whose parts include them"
            );
        }
    }
});

/// Each part of [`Kernel::ALL`](crate::Kernel::ALL) as [`CompileError::PartsLeftOut`] names it.
const PART_NAMES: [(u8, &str); 3] = [
    (crate::Kernel::RAMP, "a ramp (beamWidth below cutOffAngle)"),
    (
        crate::Kernel::ATTENUATION,
        "an attenuation below 1 inside its radius",
    ),
    (
        crate::Kernel::LOCAL_FRAME,
        "its local frame (a non-uniform scale)",
    ),
];

impl core::error::Error for CompileError {}

impl From<InvalidField> for CompileError {
    fn from(e: InvalidField) -> Self {
        CompileError::Light(e)
    }
}

impl From<TransformError> for CompileError {
    fn from(e: TransformError) -> Self {
        CompileError::Transform(e)
    }
}
