//! What the page shows of the scene, as JSON: its lights, the warnings, the map's size, the
//! re-aims.

use super::Session;
use crate::json::Json;

impl Session {
    /// What the page shows of the scene: its lights (names, where they are and point, their
    /// cones), the warnings, the map's size and bounds.
    pub fn describe(&self) -> String {
        let mut j = Json::object();
        j.field_str("scene", &self.scene_name);
        j.field_str("map", &self.map_name);
        j.field_str("unit", self.unit.symbol());
        j.field_num("leds", self.points.len() as f64);
        j.field_num("runs", self.runs.len() as f64);
        let mut lights = Json::array();
        for (i, l) in self.lights.iter().enumerate() {
            let (location, direction) = self.world(i);
            let mut o = Json::object();
            match &l.name {
                Some(name) => o.field_str("name", name),
                None => o.field_raw("name", "null"),
            }
            o.field_str("origin", &l.origin);
            o.field_nums("location", &location);
            o.field_nums("direction", &direction);
            let (aim, outline) = self.cone(i);
            o.field_nums("aim", &aim);
            o.field_nums("outline", &outline.concat());
            o.field_num("cutOffAngle", f64::from(l.light.cut_off_angle));
            o.field_num("beamWidth", f64::from(l.light.beam_width));
            o.field_nums("color", &l.light.color.map(f64::from));
            o.field_num("radius", f64::from(l.light.radius));
            o.field_raw("on", if l.light.on { "true" } else { "false" });
            lights.push_raw(&o.finish());
        }
        j.field_raw("lights", &lights.finish());
        let mut warnings = Json::array();
        for w in &self.warnings {
            warnings.push_str(w);
        }
        j.field_raw("warnings", &warnings.finish());
        j.field_raw("aims", &{
            let mut a = Json::array();
            for s in self.aim_args() {
                a.push_str(&s);
            }
            a.finish()
        });
        j.finish()
    }
}
