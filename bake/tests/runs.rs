//! A map's runs as the bake records them: `Baked::runs` and the source's `RUNS` are
//! `Run::split` of the map's points, expand to them exactly, and hold numbers only.

use proptest::prelude::*;
use spotlight::{Point, Run};
use spotlight_bake::map::parse;
use spotlight_bake::{Bake, LedMap, Unit};
use std::fs;
use std::path::PathBuf;

/// A fresh folder of its own under the system's temporary folder.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spotlight-runs-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// `points` as a JSON map in metres, each coordinate its exact decimal (I16F16 bits / 2^16 has at
/// most 16 fraction digits, which f64 holds exactly at this magnitude).
fn json(points: &[Point]) -> String {
    let coordinate = |c: spotlight::I16F16| format!("{:.16}", f64::from(c.to_bits()) / 65536.0);
    let entries: Vec<String> = points
        .iter()
        .map(|p| {
            format!(
                "[{}, {}, {}]",
                coordinate(p[0]),
                coordinate(p[1]),
                coordinate(p[2])
            )
        })
        .collect();
    format!("[{}]", entries.join(",\n"))
}

/// A 5 × 4 serpentine in millimetres, then a strip of 40 and two stray LEDs.
fn serpentine_map() -> String {
    let mut entries = Vec::new();
    for row in 0..4 {
        for c in 0..5 {
            let c = if row % 2 == 1 { 4 - c } else { c };
            entries.push(format!("[{}, {}, 0]", 250 * c, -500 * row));
        }
    }
    for t in 0..40 {
        entries.push(format!("[{}, 3000, 125]", -2000 + 125 * t));
    }
    entries.push("[7, 7, 7]".into());
    entries.push("[-3, 1.5, 0]".into());
    format!("[{}]", entries.join(", "))
}

#[test]
fn a_baked_map_records_its_runs() {
    let dir = folder("serpentine");
    let scene = dir.join("stage.wrl");
    fs::write(&scene, "#VRML V2.0 utf8\nSpotLight { location 0 0 3 }\n").unwrap();
    let map = dir.join("leds.json");
    fs::write(&map, serpentine_map()).unwrap();
    let baked = Bake::new(&scene)
        .map(LedMap::new(&map).unit(Unit::Millimetre))
        .generate()
        .unwrap();
    assert_eq!(baked.points.len(), 62);
    // Four rows, alternating in direction; the strip; the two stray LEDs as one run of two.
    let lengths: Vec<usize> = baked.runs.iter().map(|r| r.len).collect();
    assert_eq!(lengths, [5, 5, 5, 5, 40, 2]);
    assert_eq!(baked.runs[1].step, spotlight::point(-0.25, 0, 0));
    assert_eq!(baked.runs, Run::split(&baked.points).collect::<Vec<_>>());
    let expanded: Vec<Point> = baked.runs.iter().flat_map(Run::points).collect();
    assert_eq!(expanded, baked.points);
    // The source's RUNS: one `Run` a run, its numbers as I16F16 bits.
    let source = &baked.source;
    assert!(
        source.contains("pub const RUNS: [::spotlight::Run; 6] = ["),
        "{source}"
    );
    assert!(source.contains(
        "    // LEDs 5..=9: (1, -0.5, 0) + t·(-0.25, 0, 0)\n    ::spotlight::Run { start: \
         [::spotlight::I16F16::from_bits(65536), ::spotlight::I16F16::from_bits(-32768), \
         ::spotlight::I16F16::from_bits(0)], step: [::spotlight::I16F16::from_bits(-16384), \
         ::spotlight::I16F16::from_bits(0), ::spotlight::I16F16::from_bits(0)], len: 5 },\n"
    ));
    fs::remove_dir_all(&dir).unwrap();
}

proptest! {
    #![proptest_config(testkit::config())]

    /// Any map, written as a file and read back, gives runs that expand to its points exactly.
    #[test]
    fn the_runs_of_any_map_read_expand_to_its_points(
        points in testkit::strategies::led_map().prop_filter("a map has an LED", |p| !p.is_empty())
    ) {
        let read = parse(&json(&points), Unit::Metre, 1.0).unwrap();
        prop_assert_eq!(&read, &points);
        let runs: Vec<Run> = Run::split(&read).collect();
        let expanded: Vec<Point> = runs.iter().flat_map(Run::points).collect();
        prop_assert_eq!(expanded, points);
    }
}
