//! What the page hands to the firmware: the map as the bake reads it, and the `build.rs` (with
//! the lines that use what it bakes) for this scene, map, unit, tier and re-aims.

use super::{Session, TierChoice};
use spotlight_bake::{escape, Unit};

impl Session {
    /// The map as the bake reads it: a JSON array of `[x, y, z]` in metres, each coordinate
    /// the point format's value written exactly, so that `LedMap::new(..)` (unit m) reads
    /// these very points.
    pub fn saved_map(&self) -> String {
        let mut out = String::from("[\n");
        for (i, p) in self.points.iter().enumerate() {
            let [x, y, z] = spotlight::point_to_f64(*p);
            let comma = if i + 1 < self.points.len() { "," } else { "" };
            out.push_str(&format!("  [{x}, {y}, {z}]{comma}\n"));
        }
        out.push_str("]\n");
        out
    }

    /// The firmware's `build.rs` and the lines that use what it bakes, for this scene, map,
    /// unit and tier, with the re-aims as `Light::aim` calls.
    pub fn build_rs(&self, tier: TierChoice) -> String {
        let (tier_name, level) = match tier {
            TierChoice::Precise => ("Precise", "precise"),
            _ => ("Fast", "fast"),
        };
        let unit = match self.unit {
            Unit::Centimetre => ".unit(Unit::Centimetre)",
            Unit::Millimetre => ".unit(Unit::Millimetre)",
            Unit::Inch => ".unit(Unit::Inch)",
            _ => "",
        };
        let scale = if self.scale == 1.0 {
            String::new()
        } else {
            format!(".scale({:?})", self.scale)
        };
        let mut s = format!(
            "// build.rs (spotlight-bake as a build dependency)\n\
             use spotlight_bake::{{Bake, LedMap, Tier, Unit}};\n\n\
             fn main() -> Result<(), spotlight_bake::Error> {{\n    \
             Bake::new({:?})\n        \
             .map(LedMap::new({:?}){unit}{scale})\n        \
             .tier(Tier::{tier_name})\n        \
             .write(\"stage.rs\")\n}}\n\n\
             // src/main.rs\n\
             mod stage {{\n    include!(concat!(env!(\"OUT_DIR\"), \"/stage.rs\"));\n}}\n\n",
            escape(&self.scene_name),
            escape(&self.map_name),
        );
        if tier != TierChoice::Fast && tier != TierChoice::Precise {
            s.push_str(
                "// (the float backend and the reference are not baked: Tier::Fast shown)\n",
            );
        }
        if self.aims.is_empty() {
            s.push_str(&format!(
                "static RIG: spotlight::Rig<stage::Tier, {{ stage::LIGHTS.len() }}> = stage::RIG;\n\
                 let mut out = [[spotlight::{level}::Level::ZERO; 3]; stage::POINTS.len()];\n\
                 RIG.render(&stage::POINTS, &mut out);\n"
            ));
        } else {
            s.push_str("let mut rig = stage::RIG;\n");
            for (i, d) in &self.aims {
                let light = match self.lights.get(*i).and_then(|l| l.ident.as_ref()) {
                    Some(id) => format!("stage::lights::{id}"),
                    None => i.to_string(),
                };
                s.push_str(&format!(
                    "rig.light_mut({light}).map(|l| l.aim([I16F16::from_bits({}), I16F16::from_bits({}), I16F16::from_bits({})]));\n",
                    d[0].to_bits(),
                    d[1].to_bits(),
                    d[2].to_bits()
                ));
            }
            s.push_str(&format!(
                "let mut out = [[spotlight::{level}::Level::ZERO; 3]; stage::POINTS.len()];\n\
                 rig.render(&stage::POINTS, &mut out);\n"
            ));
        }
        s
    }
}
