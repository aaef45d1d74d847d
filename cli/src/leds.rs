//! `strip` and `map`: what each LED shows under the scene's `fast` rig, lit by rows as a firmware
//! lights a baked map.

use crate::{Loaded, LIGHTS};
use spotlight::{fast, Point, Rig, Run};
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

/// `led,red,green,blue`: what each LED shows, as raw levels or (`rgb8`) as bytes, lit as a
/// firmware lights a baked map: by the runs of equally spaced points `Run::split` finds (the
/// bake's `RUNS`), through `Rig::rows` (raw levels) or `Rig::pixels_runs` (bytes, what a
/// smart-leds driver receives).
pub fn print(
    out: &mut impl Write,
    rig: &Rig<fast::Fast, LIGHTS>,
    points: &[Point],
    rgb8: bool,
) -> io::Result<()> {
    let runs: Vec<Run> = Run::split(points).collect();
    writeln!(out, "led,red,green,blue")?;
    if rgb8 {
        for (i, p) in rig.pixels_runs(&runs).enumerate() {
            writeln!(out, "{i},{},{},{}", p.r, p.g, p.b)?;
        }
    } else {
        for (i, [r, g, b]) in rig.rows(&runs).enumerate() {
            writeln!(out, "{i},{},{},{}", r.raw(), g.raw(), b.raw())?;
        }
    }
    Ok(())
}
