//! Float backends for parts with an FPU (Cortex-M4F and up): the same lights, evaluated in `f32`.
//!
//! [`Light<M>`] compiles like the fixed tiers (validation, ancestor transforms, folding a uniform
//! scale into the light) and evaluates each point in `f32` the way the fixed kernel does, with no
//! arccosine, arctangent, square root or library call per point; the two backends differ only in
//! their reciprocal square root and their arcsine series ([`FloatMath`]):
//!
//! - [`Libm`], the accurate one: 1/√x by a bit-level guess and three Newton steps (within 2.5
//!   ulps), asin by a degree-13 odd series (within 5.3e-8 rad); contract [`LIBM`]. (The name is
//!   the backend's history: it called `libm::sqrtf` and `libm::atan2f`, software routines on
//!   the M4F; it now needs neither.)
//! - [`Micromath`], the fast one: micromath's `invsqrt` guess and one Newton step (within
//!   1.8e-3 relative), asin by a degree-5 series (within 2.6e-4 rad), the cone of a light whose
//!   cutOffAngle is at least 2⁻⁶ rad decided in cosine squares alone; contract [`MICROMATH`].
//!
//! Per point:
//!
//! - the offset from the apex is taken exactly in integers and rounded once to `f32` (within
//!   256 world units of the apex: the integer part minus the apex's 2⁻¹⁶ grid point, converted,
//!   minus the apex's fraction below 2⁻¹⁶, each step exact but the last; farther, or in a local
//!   frame, through the exact 64-bit (or 128-bit) path), so points far from the origin lose
//!   nothing;
//! - the radius by |v|² against radius²; the cone by squares: (v·d)² against |v|²·cos² of each
//!   edge with a margin of 2⁻¹⁸, and only the points inside the margins (or in the ramp) by the
//!   tangent form |v × d|²·cos²α against (v·d)²·sin²α, exact to a few ulps at every angle;
//! - in the ramp the angle is the arcsine of the smaller of sin θ = |v × d|/|v| (θ ≤ π/4) and
//!   cos θ = v·d/|v| (beyond), each a product with 1/|v|: no cancellation near the axis;
//! - the distance for the attenuation is |v|²·(1/|v|) (the ramp's reciprocal when it has one; none
//!   when c2 = 0), the attenuation one VDIV, and none at all when it cannot exceed 1 inside the
//!   radius.

mod backend;
mod light;
mod vector;

pub use backend::{FloatMath, Libm, LIBM};
#[cfg(feature = "micromath")]
pub use backend::{Micromath, MICROMATH};
#[cfg(feature = "micromath")]
pub use light::MicromathLight;
pub use light::{LibmLight, Light};
