//! Bakes the demo stage into the rig's lights (`stage.rs` in OUT_DIR), and puts `memory.x` where
//! cortex-m-rt's `link.x` finds it.

use spotlight_bake::{Bake, Tier};
use std::{env, fs, path::PathBuf};

fn main() -> Result<(), spotlight_bake::Error> {
    Bake::new("../scenes/stage.wrl")
        .tier(Tier::Fast)
        .write("stage.rs")?;

    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::write(out.join("memory.x"), include_bytes!("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=build.rs");
    Ok(())
}
