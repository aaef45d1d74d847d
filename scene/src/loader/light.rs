//! A SpotLight as the loader reads it: its values converted by the file's UNITs, clamped where
//! browsers clamp them, and validated.

use super::{Ctx, Loader};
use crate::error::{Detail, SceneError};
use crate::graph::Link;
use crate::source::{Origin, Resolver};
use crate::store::Storage;
use crate::version::Version;
use crate::warning::WarningKind;
use core::f32::consts::FRAC_PI_2;
use spotlight::{Allowed, Field, InvalidField, SpotLight};

/// How far above π/2 an angle written as π/2 rounded may be (`1.5708` is 3.7e-6 above it).
const ROUNDED_HALF_PI: f32 = 1e-4;

impl<'a, 'w, R: Resolver<'a>, S: Storage<'a>, const W: usize> Loader<'a, 'w, R, S, W> {
    /// A SpotLight read at `at` in `file` (DEF'd as `def`), its fields' values written at
    /// `written` (indexed by [`Field`]), built into the graph; `None` if it is not placed.
    ///
    /// - The file's UNIT statements convert what is written to metres and radians.
    /// - Values above the range the tiers model are clamped with a warning where browsers
    ///   clamp them: beamWidth and cutOffAngle above π/2 (silently when written as π/2 rounded,
    ///   as in `1.5708`), ambientIntensity and colour components above 1, and intensity above
    ///   1 in VRML97 and X3D 3. Under strict loading they are errors. X3D 4's intensity is in
    ///   [0, ∞) and read as written: the tiers saturate it at full output.
    /// - Any other value out of range is an error under strict loading; otherwise the light
    ///   is not placed, with a warning (as a browser renders the rest of the scene).
    #[inline(never)]
    pub(crate) fn spot_light_node(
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
        // X3D 4's intensity has no end above.
        let intensity_limit = if x3d4 { f32::INFINITY } else { 1.0 };
        let [r, g, b] = &mut light.color;
        for (field, value, limit) in [
            (Field::BeamWidth, &mut light.beam_width, FRAC_PI_2),
            (Field::CutOffAngle, &mut light.cut_off_angle, FRAC_PI_2),
            (Field::Intensity, &mut light.intensity, intensity_limit),
            (Field::AmbientIntensity, &mut light.ambient_intensity, 1.0),
            (Field::Color, r, 1.0),
            (Field::Color, g, 1.0),
            (Field::Color, b, 1.0),
        ] {
            if *value <= limit {
                continue;
            }
            let rounded = limit == FRAC_PI_2 && *value <= limit + ROUNDED_HALF_PI;
            if !rounded {
                if strict && field == Field::Intensity {
                    // VRML97's and X3D 3's [0, 1]: validation allows X3D 4's [0, ∞).
                    let e = InvalidField::new(field, None, *value, Allowed::UnitInterval);
                    let kind = Detail::InvalidLight(e);
                    return Err(SceneError::at_origin(value_at(field), kind));
                }
                if strict {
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
}
