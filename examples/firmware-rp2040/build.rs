use spotlight_bake::{Bake, LedMap, Tier, Unit};
use std::{env, fs, path::PathBuf};

fn main() -> Result<(), spotlight_bake::Error> {
    // The lights and the map's points as constants (`stage.rs` in OUT_DIR). `precise`, as the
    // firmware dithers: 16-bit levels are what dithering spreads over 8-bit frames.
    Bake::new("../scenes/stage.wrl")
        .map(LedMap::new("leds.json").unit(Unit::Millimetre))
        .tier(Tier::Precise)
        .write("stage.rs")?;

    // memory.x where cortex-m-rt's link.x finds it.
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::write(out.join("memory.x"), include_bytes!("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    Ok(())
}
