//! Bakes the demo stage and the LED map into `stage.rs` in OUT_DIR, and puts `memory.x` where
//! cortex-m-rt's `link.x` finds it.
//!
//! The map is the micro:bit's 5 × 5 LED matrix in millimetres, scaled by 400 onto the 10 m stage
//! floor (an LED 5 mm from its neighbour stands for a point 2 m away); run.sh gives the host
//! checker the same unit and scale.

use spotlight_bake::{Bake, LedMap, Tier, Unit};
use std::{env, fs, path::PathBuf};

fn main() -> Result<(), spotlight_bake::Error> {
    Bake::new("../scenes/stage.wrl")
        .map(LedMap::new("leds.json").unit(Unit::Millimetre).scale(400.0))
        .tier(Tier::Fast)
        .write("stage.rs")?;

    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::write(out.join("memory.x"), include_bytes!("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=build.rs");
    Ok(())
}
