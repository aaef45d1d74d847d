//! `strip` and `map`: what each LED shows under the scene's `fast` rig.

use crate::{Loaded, LIGHTS};
use spotlight::{fast, Point, Rig};
use spotlight_scene::PlacedLight;
use std::io::{self, Write};

/// The scene's lights compiled for the `fast` tier, or the first that does not compile, named by
/// where it is written.
pub fn compile(scene: &Loaded) -> Result<Box<Rig<fast::Fast, LIGHTS>>, String> {
    let mut rig = Box::new(Rig::new());
    for placed in scene.lights() {
        let light = fast::Light::compile_placed(&placed.light, &placed.ancestors)
            .map_err(|e| format!("{}: {}: {e}", placed.origin, describe(placed)))?;
        // The scene holds at most LIGHTS lights, as the rig does.
        let _ = rig.push(light);
    }
    Ok(rig)
}

/// `SpotLight Name`, or `SpotLight` for one without a DEF name.
fn describe(placed: &PlacedLight<'_>) -> String {
    match placed.name {
        Some(name) => format!("SpotLight {name}"),
        None => "SpotLight".into(),
    }
}

/// `led,red,green,blue`: what each LED shows, as raw levels or (`rgb8`) as bytes.
pub fn print(
    out: &mut impl Write,
    rig: &Rig<fast::Fast, LIGHTS>,
    points: impl Iterator<Item = Point>,
    rgb8: bool,
) -> io::Result<()> {
    writeln!(out, "led,red,green,blue")?;
    for (i, point) in points.enumerate() {
        let [r, g, b] = rig
            .color(point)
            .map(|c| if rgb8 { c.to_u8().into() } else { c.raw() });
        writeln!(out, "{i},{r},{g},{b}")?;
    }
    Ok(())
}
