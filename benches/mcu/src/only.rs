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

/// Evaluates nothing, but keeps the points (.rodata) that the other probes read.
#[cfg(feature = "empty")]
pub fn run() -> Result<(), &'static str> {
    black_box(&scenes::GRID);
    Ok(())
}
