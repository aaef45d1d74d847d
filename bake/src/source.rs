//! The generated source: the scene's lights, their rig and names, and the map's points, as Rust
//! items whose every value is a literal that reads back bit for bit.

use crate::names::Names;
use crate::text::{self, describe};
use crate::{LedMap, Tier};
use spotlight::{Kernel, Point, Run};
use spotlight_scene::{PlacedLight, Positions};
use std::fmt::Write as _;
use std::path::Path;

/// An `f32` as a Rust literal that reads back bit for bit (the shortest that does, as `Debug`
/// writes it: `0.2`, `1.0`, `-0.0`, `1e-7`).
fn literal(x: f32) -> String {
    let s = format!("{x:?}");
    debug_assert_eq!(s.parse::<f32>().map(f32::to_bits), Ok(x.to_bits()));
    s
}

/// `[a, b, c]` of literals.
fn vector(v: [f32; 3]) -> String {
    format!("[{}, {}, {}]", literal(v[0]), literal(v[1]), literal(v[2]))
}

/// Each part of the model as the generated source names it.
const PARTS: [(u8, &str); 3] = [
    (Kernel::RAMP, "::spotlight::Kernel::RAMP"),
    (Kernel::ATTENUATION, "::spotlight::Kernel::ATTENUATION"),
    (Kernel::LOCAL_FRAME, "::spotlight::Kernel::LOCAL_FRAME"),
];

/// The source of the scene's items: `Tier` (the tier with only `parts`, the lights' parts of
/// the model), `PLACED`, `LIGHTS`, `NAMES`, `lights` (the constants of `names`) and `RIG`.
pub(crate) fn scene_source(
    scene: &Path,
    tier: Tier,
    parts: u8,
    lights: &[PlacedLight<'_>],
    names: &Names,
) -> String {
    let n = lights.len();
    let mut s = String::new();
    // Each file's lines found once, for every light's description.
    let positions = Positions::new();
    let tier_path = tier.type_path();
    let _ = writeln!(
        s,
        "// Baked by spotlight-bake {} from {}, {n} lights in the `{}` tier. Do not edit: the \
         build script writes it.\n// Every item allows dead code: a firmware uses what it needs.",
        env!("CARGO_PKG_VERSION"),
        text::escape(&scene.to_string_lossy()),
        tier.module()
    );
    let named: Vec<&str> = PARTS
        .iter()
        .filter(|(bit, _)| parts & bit != 0)
        .map(|(_, name)| *name)
        .collect();
    let only = match named.is_empty() {
        true => "0".to_string(),
        false => format!("{{ {} }}", named.join(" | ")),
    };
    let _ = writeln!(
        s,
        "\n/// The tier the lights are compiled for, with only the parts of the model they use \
         (a firmware links no other kernel).\n#[allow(dead_code)]\n\
         pub type Tier = ::spotlight::Only<{tier_path}, {only}>;"
    );
    let _ = writeln!(
        s,
        "\n/// Each light's fields as read and its composed ancestor transform, in scene order.\n\
         #[allow(dead_code)]\n\
         // The default beamWidth and cutOffAngle are π/2 and π/4 as f32 literals, not constants.\n\
         #[allow(clippy::approx_constant)]\npub const PLACED: [(::spotlight::SpotLight, ::spotlight::Affine); {n}] = ["
    );
    for placed in lights {
        let l = &placed.light;
        let a = &placed.ancestors;
        let _ = writeln!(s, "    // {}", describe(placed, &positions));
        let _ = writeln!(s, "    (\n        ::spotlight::SpotLight {{");
        let _ = writeln!(
            s,
            "            ambient_intensity: {},\n            attenuation: {},\n            \
             beam_width: {},\n            color: {},\n            cut_off_angle: {},\n            \
             direction: {},\n            intensity: {},\n            location: {},\n            \
             on: {},\n            radius: {},",
            literal(l.ambient_intensity),
            vector(l.attenuation),
            literal(l.beam_width),
            vector(l.color),
            literal(l.cut_off_angle),
            vector(l.direction),
            literal(l.intensity),
            vector(l.location),
            l.on,
            literal(l.radius),
        );
        let _ = writeln!(
            s,
            "        }},\n        ::spotlight::Affine {{\n            linear: [{}, {}, {}],\n            \
             translation: {},\n        }},\n    ),",
            vector(a.linear[0]),
            vector(a.linear[1]),
            vector(a.linear[2]),
            vector(a.translation)
        );
    }
    let _ = writeln!(s, "];");
    let _ = writeln!(
        s,
        "\n/// The lights compiled for `Tier` by rustc while it builds the firmware \
         (`Light::compile_placed` is a `const fn`).\n#[allow(dead_code)]\n\
         pub const LIGHTS: [::spotlight::Light<Tier>; {n}] = ["
    );
    for (i, placed) in lights.iter().enumerate() {
        let _ = writeln!(
            s,
            "    match ::spotlight::Light::<Tier>::compile_placed(&PLACED[{i}].0, &PLACED[{i}].1) {{\n        \
             Ok(light) => light,\n        Err(_) => panic!({:?}),\n    }},",
            // A panic message is a format string: its braces doubled.
            format!("{} does not compile", describe(placed, &positions))
                .replace('{', "{{")
                .replace('}', "}}")
        );
    }
    let _ = writeln!(s, "];");
    let names_literals: Vec<String> = lights
        .iter()
        .map(|l| match l.name {
            Some(name) => format!("Some({name:?})"),
            None => "None".into(),
        })
        .collect();
    let _ = writeln!(
        s,
        "\n/// The lights' DEF names.\n#[allow(dead_code)]\npub const NAMES: [Option<&str>; {n}] = [{}];",
        names_literals.join(", ")
    );
    let _ = writeln!(
        s,
        "\n/// Each named light's index in `PLACED`, `LIGHTS`, `NAMES` and `RIG.lights()`, by its \
         name in the scene\n/// as an identifier (upper case, words split by `_`: `Left` is \
         `LEFT`, `leftSpot` `LEFT_SPOT`);\n/// a name several lights have is its first light's.\n\
         #[allow(dead_code)]\npub mod lights {{"
    );
    for constant in names.constants() {
        let _ = writeln!(
            s,
            "    /// {}\n    pub const {}: usize = {};",
            describe(&lights[constant.index], &positions),
            constant.ident,
            constant.index
        );
    }
    let _ = writeln!(s, "}}");
    let _ = writeln!(
        s,
        "\n/// The lights as a rig.\n#[allow(dead_code)]\n\
         pub const RIG: ::spotlight::Rig<Tier, {n}> = ::spotlight::Rig::from_lights(LIGHTS);"
    );
    s
}

/// The map's items: `POINTS`.
pub(crate) fn write_points(s: &mut String, points: &[Point], map: &LedMap) {
    let _ = writeln!(
        s,
        "\n/// The LEDs' positions from {} (unit {}, scale {}), in the map's order.\n\
         #[allow(dead_code)]\npub const POINTS: [::spotlight::Point; {}] = [",
        text::escape(&map.path().to_string_lossy()),
        map.unit_and_scale().0.symbol(),
        map.unit_and_scale().1,
        points.len()
    );
    for (i, p) in points.iter().enumerate() {
        let _ = writeln!(
            s,
            "    // {i}: ({}, {}, {})\n    {},",
            p[0],
            p[1],
            p[2],
            point_bits(p)
        );
    }
    let _ = writeln!(s, "];");
}

/// A point as the source writes it: `[I16F16::from_bits(x), …]`, numbers only.
fn point_bits(p: &Point) -> String {
    let [x, y, z] = p.map(|c| format!("::spotlight::I16F16::from_bits({})", c.to_bits()));
    format!("[{x}, {y}, {z}]")
}

/// The map's runs: `RUNS`, each with the LEDs it covers and its start and step in a comment.
pub(crate) fn write_runs(s: &mut String, runs: &[Run]) {
    let _ = writeln!(
        s,
        "\n/// The map's runs of equally spaced LEDs (`Run::split(&POINTS)`), in the map's order: \
         `rig.pixels_runs(&RUNS)` lights them by rows.\n\
         #[allow(dead_code)]\npub const RUNS: [::spotlight::Run; {}] = [",
        runs.len()
    );
    let mut first = 0usize;
    for run in runs {
        let last = first.saturating_add(run.len).saturating_sub(1);
        let (start, step) = (run.start, run.step);
        let _ = writeln!(
            s,
            "    // LEDs {first}..={last}: ({}, {}, {}) + t·({}, {}, {})\n    \
             ::spotlight::Run {{ start: {}, step: {}, len: {} }},",
            start[0],
            start[1],
            start[2],
            step[0],
            step[1],
            step[2],
            point_bits(&start),
            point_bits(&step),
            run.len
        );
        first = first.saturating_add(run.len);
    }
    let _ = writeln!(s, "];");
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every literal reads back bit for bit, at the extremes too.
    #[test]
    fn literals_round_trip() {
        let values = [
            0.0,
            -0.0,
            0.1,
            0.2,
            1.0 / 3.0,
            f32::MIN_POSITIVE,
            f32::from_bits(1),
            f32::MAX,
            -f32::MAX,
            1e-7,
            123456789.0,
            core::f32::consts::FRAC_PI_2,
        ];
        for x in values {
            let s = literal(x);
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(s.contains(['.', 'e']), "{s} is not a float literal");
        }
    }
}
