//! A baked light equals the light compiled at run time from the same file, and a baked point
//! the point read from the same map: the source `spotlight-bake` writes, evaluated by rustc,
//! against the loader, the tiers and the map reader run here.

use spotlight::Rig;
use spotlight::{Point, Run, Tier};
use spotlight_bake::{Files, LedMap, Unit};
use spotlight_bake_roundtrip::{hard, inline, stage, stage_precise};
use spotlight_scene::{Options, Scene, Workspace};

/// The file's lights loaded and compiled at run time: each light's fields and ancestors as
/// `Debug` text (which tells `-0.0` from `0.0`), its DEF name, and the rig.
fn load<T: Tier>(path: &str, strict: bool) -> (Vec<String>, Vec<Option<String>>, Rig<T, 16>) {
    let files = Files::new();
    let source = files.read(path).unwrap();
    let options = Options::new().strict(strict);
    let mut workspace = Box::new(Workspace::<64, 64>::new());
    let scene =
        Scene::<16>::load_with(source, options, &mut files.resolver(), &mut *workspace).unwrap();
    let placed = scene
        .lights()
        .iter()
        .map(|l| format!("{:?}", (l.light, l.ancestors)))
        .collect();
    let names = scene
        .lights()
        .iter()
        .map(|l| l.name.map(str::to_string))
        .collect();
    (placed, names, Rig::compile(scene.lights()).unwrap())
}

/// What the baked module holds, in the same form as [`load`]'s.
macro_rules! check {
    ($module:ident, $path:expr, $strict:expr) => {{
        let (placed, names, rig) = load::<$module::Tier>($path, $strict);
        let baked: Vec<String> = $module::PLACED.iter().map(|p| format!("{p:?}")).collect();
        assert_eq!(baked, placed, "the fields and transforms, bit for bit");
        let baked_names: Vec<Option<String>> = $module::NAMES
            .iter()
            .map(|n| n.map(str::to_string))
            .collect();
        assert_eq!(baked_names, names);
        assert_eq!(
            $module::LIGHTS.as_slice(),
            rig.lights(),
            "the compiled lights"
        );
        assert_eq!($module::RIG.lights(), rig.lights());
        rig
    }};
}

const STAGE: &str = "../../examples/scenes/stage.wrl";

#[test]
fn the_baked_stage_equals_the_stage_compiled_at_run_time() {
    let rig = check!(stage, STAGE, false);
    assert_eq!(stage::LIGHTS.len(), 5);
    assert_eq!(stage::NAMES[0], Some("Left"));
    // The map's points, exactly as the map reader rounds them, and the rig lights them alike.
    let map = LedMap::new(concat!(env!("OUT_DIR"), "/stage.csv")).unit(Unit::Centimetre);
    let points: Vec<Point> = map.read().unwrap();
    assert_eq!(stage::POINTS.as_slice(), points);
    let mut baked = [[spotlight::Level::<stage::Tier>::ZERO; 3]; 16];
    let mut loaded = baked;
    stage::RIG.render(&stage::POINTS, &mut baked);
    rig.render(&points, &mut loaded);
    assert_eq!(baked, loaded);
    assert!(baked.iter().flatten().any(|l| *l > spotlight::Level::ZERO));
    // The map's runs, as `Run::split` finds them in the points read, lit alike by rows.
    let runs: Vec<Run> = Run::split(&points).collect();
    assert_eq!(stage::RUNS.as_slice(), runs);
    assert!(stage::RUNS
        .iter()
        .flat_map(Run::points)
        .eq(points.iter().copied()));
    assert!(stage::RIG.rows(&stage::RUNS).eq(rig.rows(&runs)));
}

#[test]
fn a_baked_tier_has_only_the_parts_its_lights_need() {
    let name = std::any::type_name::<stage::Tier>();
    assert!(name.ends_with("Only<spotlight::fast::Fast, 7>"), "{name}");
    let name = std::any::type_name::<hard::Tier>();
    assert!(name.ends_with("Only<spotlight::fast::Fast, 0>"), "{name}");
    check!(hard, concat!(env!("OUT_DIR"), "/hard.wrl"), true);
    // A light that needs a part the tier left out does not compile in it.
    let soft = spotlight::SpotLight {
        beam_width: 0.3,
        cut_off_angle: 0.6,
        ..spotlight::SpotLight::VRML97
    };
    let error = spotlight::Light::<hard::Tier>::compile(&soft).unwrap_err();
    assert_eq!(
        error.to_string(),
        "the light needs a ramp (beamWidth below cutOffAngle), which its tier leaves out; \
         allowed: a tier whose parts include them"
    );
}

#[test]
fn the_precise_tier_bakes_too() {
    check!(stage_precise, STAGE, false);
}

#[test]
fn an_xml_scene_inlining_a_gzipped_one_bakes_as_it_loads() {
    check!(inline, concat!(env!("OUT_DIR"), "/inline.x3d"), true);
    // The stage's five lights under the Inline, then the scene's own.
    assert_eq!(inline::NAMES.len(), 6);
    assert_eq!(inline::NAMES[5], Some("Own"));
    let map = LedMap::new(concat!(env!("OUT_DIR"), "/inline.json"))
        .unit(Unit::Millimetre)
        .scale(2.0);
    assert_eq!(inline::POINTS.as_slice(), map.read().unwrap());
    assert!(inline::RUNS
        .iter()
        .flat_map(Run::points)
        .eq(inline::POINTS.iter().copied()));
    assert_eq!(
        inline::POINTS[8],
        spotlight::point_from_f64([1.0, 1.0, 0.001])
    );
}
