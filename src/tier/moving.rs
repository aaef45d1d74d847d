//! A compiled light re-aimed and moved: in f32 as compiling does, or in fixed point with no
//! float routine.

use super::arith::Tier;
use super::offset::Near;
use super::{screen, Light};
use crate::format::{Point, I16F16};
use crate::light::{check_direction, check_location};
use crate::placement::{world_location, world_location_fixed, CompileError};

/// What [`Light::aim`] refuses a zero direction with: what `set_direction` gives for one (found
/// at compile time, so that no f32 comparison runs).
const ZERO_DIRECTION: CompileError = match check_direction([0.0; 3]) {
    Err(e) => CompileError::Light(e),
    Ok(()) => panic!("a zero direction is refused"),
};

impl<T: Tier> Light<T> {
    /// Re-aims the light: a new `direction` in its local frame; nothing else is recomputed.
    ///
    /// Gives exactly the light that compiling with the new direction gives.
    pub fn set_direction(&mut self, direction: [f32; 3]) -> Result<(), CompileError> {
        check_direction(direction)?;
        self.direction = self.frame.aim(&self.ancestors, direction, T::OPERAND_BITS);
        if let Some(screen) = &mut self.screen {
            screen.direction = self
                .frame
                .aim(&self.ancestors, direction, screen::DIRECTION_BITS);
        }
        Ok(())
    }

    /// Moves the light: a new `location` in its local frame; nothing else is recomputed.
    ///
    /// Gives exactly the light that compiling with the new location gives.
    pub fn set_location(&mut self, location: [f32; 3]) -> Result<(), CompileError> {
        check_location(location)?;
        self.location = world_location(&self.ancestors, location)?;
        self.near = Near::new(&self.location);
        if let Some(screen) = &mut self.screen {
            screen.floor = self.near.hi;
        }
        Ok(())
    }

    /// Re-aims the light in fixed point: a new `direction` in its local frame, as for
    /// [`set_direction`](Self::set_direction), in the point format; nothing else is
    /// recomputed, and no float routine runs (nor is linked).
    ///
    /// Cheap enough for every light every frame (a moving head): on a Cortex-M0 about 300
    /// instructions a call in `fast` and 670 in `precise` (`benches/mcu`, rows `fast reaim` and
    /// `precise reaim`) for a light compiled without a transform or under a positive uniform
    /// scale; under a rotation the ancestors' linear part is applied too (nine 32 × 32-bit
    /// products more), read from the bits of the light's own f32 transform, so moving lights
    /// cost no byte more per light.
    ///
    /// Accuracy: each component of the new axis is within one step of the tier's operand
    /// width (`fast`: 2⁻¹⁴) or within half a step and 3e-8 (`precise`: Q30) of the exact unit
    /// vector along `direction` (for a light evaluated in the world frame, along the ancestors'
    /// linear part times `direction`); [`set_direction`](Self::set_direction) rounds to half a
    /// step. That is an angle error below 1.1e-4 rad in `fast` (of its contract's 2⁻¹⁰ ≈ 9.8e-4)
    /// and below 6e-8 rad in `precise` (of 2⁻¹⁶ ≈ 1.5e-5): it need not be bit for bit the light
    /// that compiling with the new direction gives (along an axis it is, in `fast`), but it is
    /// within the tier's [`CONTRACT`](Tier::CONTRACT) of the exact light aimed along
    /// `direction` (`tests/reaim.rs`, the `reaim` fuzz target).
    ///
    /// A zero `direction` is refused with the error `set_direction` gives for one (the light
    /// is left as it was); every other I16F16 vector, from one step on an axis to the format's
    /// corners, aims the light.
    pub fn aim(&mut self, direction: [I16F16; 3]) -> Result<(), CompileError> {
        let d = direction.map(I16F16::to_bits);
        if d[0] | d[1] | d[2] == 0 {
            return Err(ZERO_DIRECTION);
        }
        let (operand, screen_direction) =
            self.frame
                .aim_fixed(&self.ancestors, d, T::OPERAND_BITS, screen::DIRECTION_BITS);
        self.direction = operand;
        if let Some(screen) = &mut self.screen {
            screen.direction = screen_direction;
        }
        Ok(())
    }

    /// Moves the light in fixed point: a new `location` in its local frame, as for
    /// [`set_location`](Self::set_location), in the point format; nothing else is recomputed,
    /// and no float routine runs (nor is linked).
    ///
    /// The world location is the ancestors applied to `location` from the bits of their f32
    /// entries, each term exact before it is rounded: within 2⁻³¹ world units of the exact
    /// one (`set_location`'s is within 2⁻³²), far below the contract's position tolerance of
    /// 2⁻¹⁶. A light compiled without a transform only shifts `location` into place.
    ///
    /// A world location beyond ±[`LOCATION_LIMIT`](crate::LOCATION_LIMIT) on some axis is
    /// refused with [`CompileError::LocationOutOfRange`] (its value truncated to f64, or ±∞
    /// where one product or the translation alone exceeds 2⁹³ world units), and the light is
    /// left as it was.
    pub fn move_to(&mut self, location: Point) -> Result<(), CompileError> {
        // By component: assigned whole, the result's payload is copied by memcpy on ARMv6-M.
        let [x, y, z] = world_location_fixed(&self.ancestors, location.map(I16F16::to_bits))?;
        self.location = [x, y, z];
        self.near = Near::new(&self.location);
        if let Some(screen) = &mut self.screen {
            screen.floor = self.near.hi;
        }
        Ok(())
    }
}
