//! Which parts of the lighting model a compiled light evaluates: [`Kernel`].

use super::arith;

/// The parts of the lighting model a compiled light evaluates per point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Kernel {
    /// The light is off, has intensity 0, or attenuates below half a level everywhere: every
    /// point gets 0 without any arithmetic.
    pub dark: bool,
    /// Points are mapped into the light's local frame (only under a non-uniform scale).
    pub affine: bool,
    /// A radius test is made per point: the radius is below 2³¹ units (a larger one covers every
    /// point the format can hold).
    pub radius: bool,
    /// The cone has a ramp (beamWidth < cutOffAngle by more than the tier's angle tolerance);
    /// otherwise it is a hard edge and no angle is ever computed.
    pub ramp: bool,
    /// The attenuation can be below 1 inside the radius; otherwise no distance is computed.
    pub attenuation: bool,
}

impl Kernel {
    /// [`ramp`](Kernel::ramp) as a bit of [`Only`](super::Only)'s parts.
    pub const RAMP: u8 = arith::RAMP;
    /// [`attenuation`](Kernel::attenuation) as a bit of [`Only`](super::Only)'s parts.
    pub const ATTENUATION: u8 = arith::ATTENUATION;
    /// [`affine`](Kernel::affine) (points mapped into the light's local frame) as a bit of
    /// [`Only`](super::Only)'s parts.
    pub const LOCAL_FRAME: u8 = arith::LOCAL_FRAME;
    /// Every part: what the tiers themselves evaluate.
    pub const ALL: u8 = arith::ALL;

    /// The parts this light needs, as [`Only`](super::Only)'s bits.
    pub const fn parts(&self) -> u8 {
        (if self.ramp { Self::RAMP } else { 0 })
            | (if self.attenuation {
                Self::ATTENUATION
            } else {
                0
            })
            | (if self.affine { Self::LOCAL_FRAME } else { 0 })
    }
}
