//! The inputs' byte layout: read by `arbitrary` ([`decode`]) and written by [`Encode`], so that
//! the seeds are built from readable values.

use super::input::{EvalInput, Fields, Placement, ReaimInput, Where};
use arbitrary::{Arbitrary, Unstructured};

/// The input `data` holds, as `arbitrary` reads it (`None` when it is too short).
pub(super) fn decode<'a, T: Arbitrary<'a>>(data: &'a [u8]) -> Option<T> {
    T::arbitrary(&mut Unstructured::new(data)).ok()
}

/// Writes a value the way `arbitrary` reads it (little-endian integers, f32 by its bits, a
/// bool as one byte, an `Option` as a bool then the value, fields in order).
pub trait Encode {
    fn encode(&self, out: &mut Vec<u8>);
}

impl Encode for f32 {
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_bits().to_le_bytes());
    }
}

impl Encode for i32 {
    fn encode(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl Encode for bool {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(*self as u8);
    }
}

impl<T: Encode, const N: usize> Encode for [T; N] {
    fn encode(&self, out: &mut Vec<u8>) {
        self.iter().for_each(|x| x.encode(out));
    }
}

impl<T: Encode> Encode for Option<T> {
    fn encode(&self, out: &mut Vec<u8>) {
        self.is_some().encode(out);
        if let Some(x) = self {
            x.encode(out);
        }
    }
}

impl Encode for Fields {
    fn encode(&self, out: &mut Vec<u8>) {
        self.ambient_intensity.encode(out);
        self.attenuation.encode(out);
        self.beam_width.encode(out);
        self.color.encode(out);
        self.cut_off_angle.encode(out);
        self.direction.encode(out);
        self.intensity.encode(out);
        self.location.encode(out);
        self.on.encode(out);
        self.radius.encode(out);
    }
}

impl Encode for Where {
    fn encode(&self, out: &mut Vec<u8>) {
        self.near.encode(out);
        self.bits.encode(out);
        self.angle.encode(out);
        self.azimuth.encode(out);
        self.distance.encode(out);
    }
}

impl Encode for Placement {
    fn encode(&self, out: &mut Vec<u8>) {
        self.translation.encode(out);
        self.axis.encode(out);
        self.angle.encode(out);
        self.scale.encode(out);
        self.uniform.encode(out);
    }
}

impl Encode for EvalInput {
    fn encode(&self, out: &mut Vec<u8>) {
        self.fields.encode(out);
        self.at.encode(out);
        self.placement.encode(out);
    }
}

impl Encode for ReaimInput {
    fn encode(&self, out: &mut Vec<u8>) {
        self.fields.encode(out);
        self.placement.encode(out);
        self.direction.encode(out);
        self.location.encode(out);
    }
}

/// `x` written as [`Encode`] writes it.
pub(super) fn bytes(x: &impl Encode) -> Vec<u8> {
    let mut out = Vec::new();
    x.encode(&mut out);
    out
}
