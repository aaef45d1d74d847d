//! Size probes: a firmware that evaluates one backend over scene (b) and exits, with nothing of
//! the bench harness. run.sh reports each one's `.text` and `.rodata`; the `empty` probe
//! evaluates nothing, so the difference is what the evaluator adds to a firmware.

use crate::scenes;
use core::hint::black_box;

#[cfg(any(
    feature = "only-fast",
    feature = "only-precise",
    feature = "only-float-libm",
    feature = "only-float-micromath"
))]
macro_rules! bake {
    ($compiled:expr) => {
        match $compiled {
            Ok(light) => light,
            Err(_) => panic!("invalid light"),
        }
    };
}

/// Baked into flash at build time (`compile` is a `const fn` for the tiers and the float
/// backends), as a firmware would.
#[cfg(feature = "only-fast")]
static LIGHT: spotlight::fast::Light = bake!(spotlight::fast::Light::compile(&scenes::SOFT));
#[cfg(feature = "only-precise")]
static LIGHT: spotlight::precise::Light = bake!(spotlight::precise::Light::compile(&scenes::SOFT));
#[cfg(feature = "only-float-libm")]
static LIGHT: spotlight::float::LibmLight =
    bake!(spotlight::float::LibmLight::compile(&scenes::SOFT));
#[cfg(feature = "only-float-micromath")]
static LIGHT: spotlight::float::MicromathLight =
    bake!(spotlight::float::MicromathLight::compile(&scenes::SOFT));

#[cfg(any(
    feature = "only-fast",
    feature = "only-precise",
    feature = "only-float-libm",
    feature = "only-float-micromath"
))]
pub fn run() -> Result<(), &'static str> {
    // black_box: the evaluator must not be specialised for this one light.
    let light = black_box(&LIGHT);
    for p in black_box(&scenes::GRID) {
        black_box(light.at(*p));
    }
    Ok(())
}

#[cfg(feature = "only-libm")]
type Float = crate::naive::Libm;
#[cfg(feature = "only-micromath")]
type Float = crate::naive::Micromath;

#[cfg(any(feature = "only-libm", feature = "only-micromath"))]
pub fn run() -> Result<(), &'static str> {
    let light = Float::compile(black_box(&scenes::SOFT)).map_err(|_| "invalid light")?;
    for p in black_box(&scenes::GRID) {
        black_box(light.at(*p));
    }
    Ok(())
}

/// The parts of the model each kind of light needs ([`spotlight::Kernel::parts`]).
#[cfg(any(
    feature = "kind-hard",
    feature = "kind-soft",
    feature = "kind-attenuated",
    feature = "kind-affine"
))]
const PARTS: u8 = {
    use spotlight::Kernel;
    if cfg!(feature = "kind-hard") {
        0
    } else if cfg!(feature = "kind-soft") {
        Kernel::RAMP
    } else if cfg!(feature = "kind-attenuated") {
        Kernel::RAMP | Kernel::ATTENUATION
    } else {
        Kernel::RAMP | Kernel::LOCAL_FRAME
    }
};

/// A `fast` light of one kind in the tier with only the parts it needs (`Only`, as
/// `spotlight-bake` writes a scene's tier), behind `black_box` as a baked rig's lights are to
/// the code that lights them: what a firmware whose lights are all of that kind links.
#[cfg(any(
    feature = "kind-hard",
    feature = "kind-soft",
    feature = "kind-attenuated",
    feature = "kind-affine"
))]
static KIND: spotlight::Light<spotlight::Only<spotlight::fast::Fast, PARTS>> = {
    use spotlight::{Affine, SpotLight};
    let soft = SpotLight {
        attenuation: [1.0, 0.0, 0.0],
        ..scenes::SOFT
    };
    let (light, ancestors) = if cfg!(feature = "kind-hard") {
        (scenes::DEFAULT, Affine::IDENTITY)
    } else if cfg!(feature = "kind-soft") {
        (soft, Affine::IDENTITY)
    } else if cfg!(feature = "kind-attenuated") {
        (scenes::SOFT, Affine::IDENTITY)
    } else {
        // Scale (1, 1, 2): a non-uniform scale, evaluated in the light's local frame.
        (
            soft,
            Affine {
                linear: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]],
                translation: [0.0; 3],
            },
        )
    };
    match spotlight::Light::compile_placed(&light, &ancestors) {
        Ok(light) => light,
        Err(_) => panic!("invalid light"),
    }
};

#[cfg(any(
    feature = "kind-hard",
    feature = "kind-soft",
    feature = "kind-attenuated",
    feature = "kind-affine"
))]
pub fn run() -> Result<(), &'static str> {
    let light = black_box(&KIND);
    for p in black_box(&scenes::GRID) {
        black_box(light.at(*p));
    }
    Ok(())
}

/// Evaluates nothing, but keeps the points (.rodata) that the other probes read.
#[cfg(feature = "empty")]
pub fn run() -> Result<(), &'static str> {
    black_box(&scenes::GRID);
    Ok(())
}
