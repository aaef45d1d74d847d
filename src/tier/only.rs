//! [`Only`]: a tier restricted to some parts of the lighting model, so that a firmware whose
//! lights are all known (a baked rig) links only the kernels they use.

use super::arith::{Arithmetic, Tier};
use crate::contract::Contract;
use core::marker::PhantomData;

/// Tier `T` with only the parts in `PARTS` (an or of [`Kernel::RAMP`],
/// [`Kernel::ATTENUATION`] and [`Kernel::LOCAL_FRAME`]): a light of this tier evaluates every
/// point exactly as in `T`, and the code of the parts left out is never reached, so a firmware
/// does not link it (a stage of hard cones links no ramp, no attenuation and no local frame).
///
/// Compiling a light that needs a part left out is refused with
/// [`CompileError::PartsLeftOut`](crate::CompileError::PartsLeftOut). `spotlight-bake` writes
/// its scene's `Tier` so, with the parts its lights need.
///
/// ```
/// use spotlight::{fast, Kernel, Light, Only, SpotLight};
///
/// // Hard cones: no ramp, no attenuation, no local frame.
/// type Hard = Only<fast::Fast, 0>;
/// const SPOT: Light<Hard> = match Light::compile(&SpotLight::VRML97) {
///     Ok(light) => light,
///     Err(_) => panic!("a hard cone"),
/// };
/// assert_eq!(SPOT.kernel().parts(), 0);
/// let soft = SpotLight { beam_width: 0.3, cut_off_angle: 0.6, ..SpotLight::VRML97 };
/// assert!(Light::<Hard>::compile(&soft).is_err());
/// assert!(Light::<Only<fast::Fast, { Kernel::RAMP }>>::compile(&soft).is_ok());
/// ```
///
/// [`Kernel::RAMP`]: crate::Kernel::RAMP
/// [`Kernel::ATTENUATION`]: crate::Kernel::ATTENUATION
/// [`Kernel::LOCAL_FRAME`]: crate::Kernel::LOCAL_FRAME
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Only<T, const PARTS: u8>(PhantomData<T>);

impl<T: Tier, const PARTS: u8> Tier for Only<T, PARTS> {
    const NAME: &'static str = T::NAME;
    const CONTRACT: Contract = T::CONTRACT;
}

impl<T: Tier, const PARTS: u8> Arithmetic for Only<T, PARTS> {
    type Raw = T::Raw;
    const RAW_ZERO: Self::Raw = T::RAW_ZERO;
    const RAW_ONE: Self::Raw = T::RAW_ONE;
    const OPERAND_BITS: u32 = T::OPERAND_BITS;
    const FRAC_BITS: u32 = T::FRAC_BITS;
    const LEVEL_BITS: u32 = T::LEVEL_BITS;
    const ARC: &'static [i64] = T::ARC;
    const PARTS: u8 = PARTS & T::PARTS;
    type Cone = T::Cone;
    type Falloff = T::Falloff;
    type Radius = T::Radius;

    #[inline(always)]
    fn dot(u: &[i32; 3], d: &[i32; 3]) -> i64 {
        T::dot(u, d)
    }

    #[inline(always)]
    fn mul_frac(a: u64, b: u64) -> u64 {
        T::mul_frac(a, b)
    }
}
