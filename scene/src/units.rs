//! X3D's UNIT statements: what a file's lengths and angles are, converted to metres and
//! radians as they are read.

use spotlight::{Field, SpotLight};

/// A file's units (X3D's UNIT statements): what its lengths and angles are, in metres and
/// radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Units {
    pub(crate) length: f32,
    pub(crate) angle: f32,
}

impl Units {
    /// X3D's base units.
    pub(crate) const BASE: Units = Units {
        length: 1.0,
        angle: 1.0,
    };

    /// Sets the unit of `category` (`length`, `angle`; the others place nothing) to `factor`
    /// base units.
    pub(crate) fn set(&mut self, category: &str, factor: f32) {
        match category {
            "length" => self.length = factor,
            "angle" => self.angle = factor,
            _ => {}
        }
    }

    /// `light`'s written values (`written` says which) in base units: location and radius
    /// are lengths, beamWidth and cutOffAngle angles, and the attenuation's linear and
    /// quadratic coefficients per length and per length squared.
    pub(crate) fn convert(&self, light: &mut SpotLight, written: impl Fn(Field) -> bool) {
        if *self == Units::BASE {
            return;
        }
        let (l, a) = (self.length, self.angle);
        if written(Field::Location) {
            light.location = light.location.map(|x| x * l);
        }
        if written(Field::Radius) {
            light.radius *= l;
        }
        if written(Field::BeamWidth) {
            light.beam_width *= a;
        }
        if written(Field::CutOffAngle) {
            light.cut_off_angle *= a;
        }
        if written(Field::Attenuation) {
            light.attenuation[1] /= l;
            light.attenuation[2] /= l * l;
        }
    }
}
