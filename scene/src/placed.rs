//! A SpotLight as the scene places it: its fields, its ancestors' transform and where it came
//! from.

use crate::source::{Chain, Origin};
use spotlight::{Affine, Placed, SpotLight};

/// A SpotLight as the scene places it.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PlacedLight<'a> {
    /// The light's name, as the spec gives it (VRML97 §4.6.2, §4.8.3): the DEF of the PROTO
    /// instance whose body's first node it is (through nested instances, the outermost
    /// instance's DEF, the name the scene gives it), else the SpotLight's own DEF; `None` if
    /// neither names it. A USE places it again under the same name.
    pub name: Option<&'a str>,
    /// The light's fields as read, with the version's defaults filled in.
    pub light: SpotLight,
    /// Its ancestor transforms, composed (local → world).
    pub ancestors: Affine,
    /// Where its SpotLight node is written.
    pub origin: Origin<'a>,
    /// The USEs, PROTO instances and Inlines that placed it here, outermost first.
    pub chain: Chain<'a>,
}

/// The light and its ancestors, as [`Rig::compile`](spotlight::Rig::compile) takes them; the
/// trait's methods give its world location and direction and its reference colour.
impl Placed for PlacedLight<'_> {
    fn light(&self) -> &SpotLight {
        &self.light
    }

    fn ancestors(&self) -> &Affine {
        &self.ancestors
    }
}
