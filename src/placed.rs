//! A light placed in the world: a SpotLight and the composed transform of its ancestors, as a
//! scene loader (`spotlight-scene`) or a caller's own code provides it, and as
//! [`Rig::compile`](crate::Rig::compile) takes it.

use crate::math;
use crate::reference;
use crate::transform::{Affine, TransformError};
use crate::SpotLight;

/// A SpotLight and the transform that places it: its fields as authored, in its local frame, and
/// its ancestor transforms composed (local → world).
///
/// Implemented for `(SpotLight, Affine)`, for references to any `Placed`, and by the scene
/// loader's placed lights.
pub trait Placed {
    /// The light's fields as authored, in its local frame.
    fn light(&self) -> &SpotLight;

    /// Its ancestor transforms, composed (local → world).
    fn ancestors(&self) -> &Affine;

    /// The apex in world coordinates.
    fn world_location(&self) -> [f64; 3] {
        self.ancestors().apply(math::widen(self.light().location))
    }

    /// The cone's axis in world coordinates, unit length (the linear part applied to
    /// `direction`, normalised); the zero vector if the transform collapses it.
    fn world_direction(&self) -> [f64; 3] {
        let d = self
            .ancestors()
            .apply_linear(math::widen(self.light().direction));
        if math::norm(d) > 0.0 {
            math::normalise(d)
        } else {
            [0.0; 3]
        }
    }

    /// The reference colour arriving at a world `point` (the light evaluated in its local frame,
    /// [`reference::color`]); an error if the ancestor transform is singular or not finite.
    fn reference_color(&self, point: [f64; 3]) -> Result<[f64; 3], TransformError> {
        Ok(reference::color(
            self.light(),
            self.ancestors().to_local(point)?,
        ))
    }
}

impl Placed for (SpotLight, Affine) {
    fn light(&self) -> &SpotLight {
        &self.0
    }

    fn ancestors(&self) -> &Affine {
        &self.1
    }
}

impl<P: Placed + ?Sized> Placed for &P {
    fn light(&self) -> &SpotLight {
        (**self).light()
    }

    fn ancestors(&self) -> &Affine {
        (**self).ancestors()
    }
}
