//! A frame's cost on a Cortex-M0 and an M4F, from the bench table (`benches/mcu/results.csv`,
//! embedded when the module is built).

use crate::json::Json;
use crate::session::TierChoice;

/// The bench table, as `benches/mcu/run.sh` wrote it.
pub const RESULTS: &str = include_str!("../../benches/mcu/results.csv");

/// The bench row that prices one light at one LED of a rig, for `tier`: scene (e), a rig
/// lighting a panel, by rows for the fixed tiers (as `Rig::rows` lights a map), per point for
/// the float backend; the reference runs on no MCU.
fn row(tier: TierChoice) -> Option<&'static str> {
    match tier {
        TierChoice::Fast => Some("fast lines"),
        TierChoice::Precise => Some("precise lines"),
        TierChoice::Libm => Some("libm"),
        TierChoice::Reference => None,
    }
}

/// The figures of `name`, scene `scene`: (M0 cycles, M4F instructions) per light-point.
pub fn figures(name: &str, scene: &str) -> Option<(f64, f64)> {
    let mut lines = RESULTS.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    let col = |h: &str| header.iter().position(|c| *c == h);
    let (m0, m4f) = (col("m0_cycles")?, col("m4f_instructions")?);
    lines.find_map(|line| {
        let f: Vec<&str> = line.split(',').collect();
        if f.first() == Some(&name) && f.get(1) == Some(&scene) {
            Some((f.get(m0)?.parse().ok()?, f.get(m4f)?.parse().ok()?))
        } else {
            None
        }
    })
}

/// The estimate for a frame of `lights` lights over `leds` LEDs in `tier`, as JSON: cycles per
/// light-point and per frame, and milliseconds at the clocks of a micro:bit v1 (16 MHz M0) and
/// an M4F at 64 MHz (the M4F column counts instructions, about its cycles).
pub fn estimate(tier: TierChoice, lights: usize, leds: usize) -> String {
    let mut j = Json::object();
    let work = (lights * leds) as f64;
    match row(tier).and_then(|r| figures(r, "e").map(|f| (r, f))) {
        Some((name, (m0, m4f))) => {
            j.field_str("row", &format!("{name}, scene (e), per light-point"));
            j.field_num("m0PerLightPoint", m0);
            j.field_num("m4fPerLightPoint", m4f);
            j.field_num("m0Cycles", m0 * work);
            j.field_num("m4fInstructions", m4f * work);
            j.field_num("m0Ms16MHz", m0 * work / 16e3);
            j.field_num("m4fMs64MHz", m4f * work / 64e3);
        }
        None => j.field_raw("row", "null"),
    }
    j.finish()
}
