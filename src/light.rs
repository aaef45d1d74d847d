//! The authored SpotLight node (ISO/IEC 14772-1 §6.45) and its validation.

use crate::math::HALF_PI;
use crate::text::message;
use core::f32::consts::FRAC_PI_2;

/// A VRML97 SpotLight with its ten fields as authored.
///
/// Angles are in radians, `location` and `radius` in the light's local units. [`Default`] gives the
/// VRML97 defaults: a hard-edged cone of half-angle π/4 (beamWidth π/2 ≥ cutOffAngle π/4).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SpotLight {
    /// `ambientIntensity`, in [0, 1].
    pub ambient_intensity: f32,
    /// `attenuation` (c1, c2, c3): the light falls off as 1 / max(c1 + c2·dL + c3·dL², 1); each ≥ 0.
    pub attenuation: [f32; 3],
    /// `beamWidth`, the half-angle of full intensity, in (0, π/2].
    pub beam_width: f32,
    /// `color` (red, green, blue), each in [0, 1].
    pub color: [f32; 3],
    /// `cutOffAngle`, the half-angle of the lit cone, in (0, π/2].
    pub cut_off_angle: f32,
    /// `direction` of the cone's axis: any finite, non-zero vector (it is normalised).
    pub direction: [f32; 3],
    /// `intensity`: VRML97's and X3D 3's range is [0, 1], X3D 4's [0, ∞). Every evaluator
    /// takes any finite intensity ≥ 0: the light arriving is min(1, on × attenuation × spot ×
    /// intensity), so a light brighter than 1 saturates at full output where the product
    /// reaches 1 (X3D 4: it "saturates the surfaces it lights") and keeps its relative
    /// brightness below that.
    pub intensity: f32,
    /// `location` of the cone's apex: any finite vector.
    pub location: [f32; 3],
    /// `on`: whether the light emits at all.
    pub on: bool,
    /// `radius`: points farther than this from `location` are unlit (dL == radius is lit); ≥ 0.
    pub radius: f32,
}

impl SpotLight {
    /// The VRML97 defaults (ISO/IEC 14772-1 §6.45), with the spec's literal angles.
    #[allow(clippy::approx_constant)]
    pub const VRML97: SpotLight = SpotLight {
        ambient_intensity: 0.0,
        attenuation: [1.0, 0.0, 0.0],
        beam_width: 1.570796,
        color: [1.0, 1.0, 1.0],
        cut_off_angle: 0.785398,
        direction: [0.0, 0.0, -1.0],
        intensity: 1.0,
        location: [0.0, 0.0, 0.0],
        on: true,
        radius: 100.0,
    };

    /// The beamWidth and cutOffAngle a compiled light evaluates, in radians: each at most π/2
    /// (the range's end), and cutOffAngle at least `floor`, half the evaluator's angle tolerance,
    /// so that a cone narrower than its arithmetic resolves still lights its axis. The contract
    /// allows it: a point within the tolerance of the cone counts as inside.
    pub(crate) const fn evaluated_angles(&self, floor: f64) -> (f64, f64) {
        let beam = (self.beam_width as f64).min(HALF_PI);
        let cut_off = (self.cut_off_angle as f64).min(HALF_PI).max(floor);
        (beam, cut_off)
    }

    /// Checks every field against its VRML97 range, in the node's field order.
    ///
    /// Returns the first offending field. NaN and infinities are never allowed; beamWidth greater
    /// than cutOffAngle is valid (a hard-edged cone).
    pub const fn validate(&self) -> Result<(), InvalidField> {
        use Allowed::*;
        use Field::*;
        let checks = [
            check(AmbientIntensity, None, self.ambient_intensity, UnitInterval),
            check_vector(Attenuation, self.attenuation, NonNegative),
            check(BeamWidth, None, self.beam_width, Angle),
            check_vector(Color, self.color, UnitInterval),
            check(CutOffAngle, None, self.cut_off_angle, Angle),
            check_direction(self.direction),
            // X3D 4's [0, ∞): saturating at full output (see the field).
            check(Intensity, None, self.intensity, NonNegative),
            check_location(self.location),
            check(Radius, None, self.radius, NonNegative),
        ];
        let mut i = 0;
        while i < checks.len() {
            if let Err(e) = checks[i] {
                return Err(e);
            }
            i += 1;
        }
        Ok(())
    }
}

impl Default for SpotLight {
    fn default() -> Self {
        Self::VRML97
    }
}

/// Checks a direction: every component finite and not all zero.
pub(crate) const fn check_direction(direction: [f32; 3]) -> Result<(), InvalidField> {
    if let Err(e) = check_vector(Field::Direction, direction, Allowed::Finite) {
        return Err(e);
    }
    if direction[0] == 0.0 && direction[1] == 0.0 && direction[2] == 0.0 {
        return Err(InvalidField {
            field: Field::Direction,
            component: None,
            value: 0.0,
            allowed: Allowed::NonZero,
        });
    }
    Ok(())
}

/// Checks a location: every component finite.
pub(crate) const fn check_location(location: [f32; 3]) -> Result<(), InvalidField> {
    check_vector(Field::Location, location, Allowed::Finite)
}

const fn check_vector(field: Field, value: [f32; 3], allowed: Allowed) -> Result<(), InvalidField> {
    let mut i = 0;
    while i < 3 {
        if let Err(e) = check(field, Some(i as u8), value[i], allowed) {
            return Err(e);
        }
        i += 1;
    }
    Ok(())
}

const fn check(
    field: Field,
    component: Option<u8>,
    value: f32,
    allowed: Allowed,
) -> Result<(), InvalidField> {
    if allowed.contains(value) {
        Ok(())
    } else {
        Err(InvalidField {
            field,
            component,
            value,
            allowed,
        })
    }
}

/// A SpotLight field, named as in the VRML97 node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Field {
    /// `ambientIntensity`
    AmbientIntensity,
    /// `attenuation`
    Attenuation,
    /// `beamWidth`
    BeamWidth,
    /// `color`
    Color,
    /// `cutOffAngle`
    CutOffAngle,
    /// `direction`
    Direction,
    /// `intensity`
    Intensity,
    /// `location`
    Location,
    /// `on`
    On,
    /// `radius`
    Radius,
}

impl Field {
    /// The field's name as written in a VRML file, e.g. `"cutOffAngle"`.
    pub const fn vrml_name(self) -> &'static str {
        match self {
            Field::AmbientIntensity => "ambientIntensity",
            Field::Attenuation => "attenuation",
            Field::BeamWidth => "beamWidth",
            Field::Color => "color",
            Field::CutOffAngle => "cutOffAngle",
            Field::Direction => "direction",
            Field::Intensity => "intensity",
            Field::Location => "location",
            Field::On => "on",
            Field::Radius => "radius",
        }
    }
}

message!(Field, |field, f| {
    out!(f, "{}", field.vrml_name());
});

/// The values a field allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Allowed {
    /// [0, 1]
    UnitInterval,
    /// [0, ∞)
    NonNegative,
    /// (0, π/2], with π/2 written as the nearest `f32` or anything below it.
    Angle,
    /// any finite number
    Finite,
    /// a vector that is not (0, 0, 0)
    NonZero,
}

impl Allowed {
    /// Whether `value` lies in this range (NaN and infinities never do).
    pub const fn contains(self, value: f32) -> bool {
        if !value.is_finite() {
            return false;
        }
        match self {
            Allowed::UnitInterval => value >= 0.0 && value <= 1.0,
            Allowed::NonNegative => value >= 0.0,
            Allowed::Angle => value > 0.0 && value <= FRAC_PI_2,
            Allowed::Finite => true,
            Allowed::NonZero => value != 0.0,
        }
    }
}

message!(Allowed, |allowed, f| {
    match allowed {
        Allowed::UnitInterval => out!(f, "[0, 1]"),
        Allowed::NonNegative => out!(f, "[0, inf)"),
        Allowed::Angle => out!(f, "(0, pi/2] radians"),
        Allowed::Finite => out!(f, "any finite number"),
        Allowed::NonZero => out!(f, "a non-zero vector"),
    }
});

/// A field value outside its VRML97 range.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct InvalidField {
    /// The offending field.
    pub field: Field,
    /// For a vector field, the index (0, 1, 2) of the offending component; `None` for a scalar or
    /// for a vector that is invalid as a whole (a zero direction).
    pub component: Option<u8>,
    /// The offending value (the component, or 0 for a zero direction).
    pub value: f32,
    /// What the field allows.
    pub allowed: Allowed,
}

impl InvalidField {
    /// `value` of `field` (or of its `component`) outside what `allowed` names: for a loader
    /// checking a file version's own range, such as VRML97's intensity in [0, 1] where
    /// [`SpotLight::validate`] takes X3D 4's [0, ∞).
    pub const fn new(field: Field, component: Option<u8>, value: f32, allowed: Allowed) -> Self {
        InvalidField {
            field,
            component,
            value,
            allowed,
        }
    }
}

message!(InvalidField, |e, f| {
    match e.component {
        Some(i) => out!(f, "{}[{}] = {}", e.field, i, e.value),
        None if e.allowed == Allowed::NonZero => out!(f, "{} = 0 0 0", e.field),
        None => out!(f, "{} = {}", e.field, e.value),
    }
    out!(f, " is out of range; allowed: {}", e.allowed);
});

impl core::error::Error for InvalidField {}
