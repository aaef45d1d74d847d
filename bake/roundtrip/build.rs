//! Writes the test scenes and maps into OUT_DIR, and bakes them.

use flate2::{write::GzEncoder, Compression};
use spotlight_bake::{Bake, LedMap, Tier, Unit};
use std::io::Write;
use std::path::PathBuf;
use std::{env, fs};

/// The demo stage, relative to this package.
const STAGE: &str = "../../examples/scenes/stage.wrl";

/// A scene in the XML encoding that inlines the gzipped stage under a non-uniform scale.
const INLINE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3">
  <Scene>
    <Transform translation="0 0 1" scale="1 2 1">
      <Inline url='"stage.wrz"'/>
    </Transform>
    <SpotLight DEF="Own" location="1 1 3" direction="0 0.1 -1" beamWidth="0.3" cutOffAngle="0.5"/>
  </Scene>
</X3D>
"#;

fn main() -> Result<(), spotlight_bake::Error> {
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let mut gz = GzEncoder::new(Vec::new(), Compression::default());
    gz.write_all(&fs::read(STAGE).unwrap()).unwrap();
    fs::write(out.join("stage.wrz"), gz.finish().unwrap()).unwrap();
    fs::write(out.join("inline.x3d"), INLINE).unwrap();
    // A CSV map as spreadsheet exports write it: a byte-order mark, CRLF, an index column.
    let mut csv = String::from("\u{feff}led,x,y,z\r\n");
    for i in 0..16 {
        csv += &format!("{i},{},{},0\r\n", -400 + 50 * i, 100 - 10 * i);
    }
    fs::write(out.join("stage.csv"), csv).unwrap();
    // A JSON map as a mapper writes it, in millimetres, pretty-printed.
    let points: Vec<String> = (0..9)
        .map(|i| {
            format!(
                "  [{}, {}, {}]",
                500 * (i % 3) - 500,
                500 * (i / 3) - 500,
                0.5
            )
        })
        .collect();
    fs::write(
        out.join("inline.json"),
        format!("[\n{}\n]\n", points.join(",\n")),
    )
    .unwrap();

    Bake::new(STAGE)
        .map(LedMap::new(out.join("stage.csv")).unit(Unit::Centimetre))
        .write("stage.rs")?;
    Bake::new(STAGE)
        .tier(Tier::Precise)
        .write("stage_precise.rs")?;
    Bake::new(out.join("inline.x3d"))
        .strict(true)
        .map(
            LedMap::new(out.join("inline.json"))
                .unit(Unit::Millimetre)
                .scale(2.0),
        )
        .write("inline.rs")?;
    println!("cargo:rerun-if-changed=build.rs");
    Ok(())
}
