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

/// Hard cones only (the default beamWidth is above the cutOffAngle), one with the default
/// attenuation and one whose attenuation is 1 inside its radius: no part of the model is needed.
const HARD: &str = "#VRML V2.0 utf8
DEF A SpotLight { location 0 0 3 }
DEF B SpotLight { location 1 0 3 cutOffAngle 0.3 attenuation 0.5 0 0 radius 4 }
";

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
    fs::write(out.join("hard.wrl"), HARD).unwrap();
    Bake::new(out.join("hard.wrl")).write("hard.rs")?;
    hostile(&out)?;
    println!("cargo:rerun-if-changed=build.rs");
    // What a scene that injects build instructions would set (see `hostile`), declared so that
    // the test can ask `cfg!(injected)` without an unexpected-cfg warning.
    println!("cargo::rustc-check-cfg=cfg(injected)");
    Ok(())
}

/// A scene whose paths, urls and names try to inject cargo directives and source: newlines,
/// `cargo:` lines, `*/`, quotes, terminal escapes and a bidirectional override, in the scene's
/// folder and file name, an Inline's url (to a file that exists and to one that does not), a
/// DEF name and the map's path. Baked leniently, it must set nothing (`tests/hostile.rs`) and
/// its source must compile as the items it declares and nothing else (`src/lib.rs`).
fn hostile(out: &std::path::Path) -> Result<(), spotlight_bake::Error> {
    const PAYLOAD: &str = "\ncargo:rustc-env=INJECTED=x\ncargo:rustc-cfg=injected\n\
                           cargo:rustc-link-arg=-Wl,--no-such-flag\nfn injected() {}\n \"q\" \u{1b}[2J\r";
    // A file name holds no `/`: the folder's name ends in `*`, so the scene's path holds `*/`.
    let dir = out.join(format!("hostile{PAYLOAD}*"));
    fs::create_dir_all(&dir).unwrap();
    let scene = dir.join(format!("scene{PAYLOAD}.wrl"));
    let included = format!("inc{PAYLOAD}.wrl");
    fs::write(
        dir.join(&included),
        "#VRML V2.0 utf8\nDEF */fn_x()/*\u{202e} SpotLight { location 0 0 1 }\n",
    )
    .unwrap();
    let escaped: String = included
        .bytes()
        .map(|b| match b {
            b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'.' => char::from(b).to_string(),
            b => format!("%{b:02X}"),
        })
        .collect();
    fs::write(
        &scene,
        format!(
            "#VRML V2.0 utf8\n\
             Inline {{ url \"nothere\ncargo:rustc-env=INJECTED=x\ncargo:rustc-cfg=injected\n\" }}\n\
             Inline {{ url \"{escaped}\" }}\n\
             DEF Own SpotLight {{ location 1 0 1 }}\n"
        ),
    )
    .unwrap();
    let map = dir.join(format!("leds{PAYLOAD}.json"));
    fs::write(&map, "[[0, 0, 0], [1, 0, 0]]").unwrap();
    Bake::new(scene).map(LedMap::new(map)).write("hostile.rs")
}
