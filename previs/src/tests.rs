//! The module's logic on the host, against the checker's way of lighting a map.

use crate::glue::{self, Glue, Outcome};
use crate::session::{Files, Session, TierChoice, LIGHTS};
use spotlight::{fast, Rig, Run, I16F16};
use spotlight_bake::{map, Unit};

/// The rigs of 1 024 lights are built on the stack before they are boxed, and the loader
/// recurses once per nesting level (the checker runs on a 256 MiB thread).
fn on_big_stack(f: fn()) {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

const STAGE: &str = include_str!("../../examples/scenes/stage.wrl");
const LEDS: &str = include_str!("../../examples/firmware-rp2040/leds.json");

fn session() -> Session {
    let mut files = Files::default();
    files.add("stage.wrl", STAGE.as_bytes().to_vec()).unwrap();
    files.add("leds.json", LEDS.as_bytes().to_vec()).unwrap();
    Session::load(&files, "stage.wrl", "leds.json", Unit::Millimetre, 1.0).unwrap()
}

/// The checker's `map` levels: the scene's `fast` rig by the map's runs.
fn checker(aims: &[(usize, [I16F16; 3])]) -> Vec<u32> {
    let scene = spotlight_scene::Scene::<8>::load(STAGE).unwrap();
    let mut rig = Rig::<fast::Fast, 8>::compile(scene.lights()).unwrap();
    for &(i, d) in aims {
        rig.light_mut(i).unwrap().aim(d).unwrap();
    }
    let points = map::parse(LEDS, Unit::Millimetre, 1.0).unwrap();
    let runs: Vec<Run> = Run::split(&points).collect();
    rig.rows(&runs).flat_map(|c| c.map(|l| l.raw())).collect()
}

#[test]
fn fast_levels_are_the_checkers() {
    on_big_stack(fast_levels_are_the_checkers_body);
}

fn fast_levels_are_the_checkers_body() {
    let s = session();
    assert_eq!(s.lights.len(), 5);
    assert_eq!(s.render(TierChoice::Fast, None).raw, checker(&[]));
}

#[test]
fn aiming_is_the_checkers_aim() {
    on_big_stack(aiming_is_the_checkers_aim_body);
}

fn aiming_is_the_checkers_aim_body() {
    let mut s = session();
    let d = s.aim_at(1, [0.5, -1.0, 0.0]).unwrap();
    assert_eq!(s.render(TierChoice::Fast, None).raw, checker(&[(1, d)]));
    let args = s.aim_args();
    assert_eq!(args.len(), 1);
    // The printed direction parses back to the same bits, as the checker parses `--aim`.
    let parts: Vec<I16F16> = args[0]
        .split(',')
        .skip(1)
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(parts, d);
}

#[test]
fn every_tier_lights_and_the_reference_has_no_error() {
    on_big_stack(every_tier_lights_and_the_reference_has_no_error_body);
}

fn every_tier_lights_and_the_reference_has_no_error_body() {
    let s = session();
    for tier in [
        TierChoice::Fast,
        TierChoice::Precise,
        TierChoice::Libm,
        TierChoice::Reference,
    ] {
        let f = s.render(tier, crate::session::gamma(1));
        assert_eq!(f.bytes.len(), 3 * s.points.len());
        assert_eq!(f.raw.len(), 3 * s.points.len());
        assert!(f.error.iter().all(|e| e.is_finite()));
        if tier == TierChoice::Reference {
            assert!(f.error.iter().all(|&e| e <= 0.5));
        }
        if tier == TierChoice::Fast {
            assert!(f.error.iter().all(|&e| e < 4.0), "{:?}", f.error);
        }
    }
}

#[test]
fn the_saved_map_reads_back_to_the_same_points() {
    on_big_stack(the_saved_map_reads_back_to_the_same_points_body);
}

fn the_saved_map_reads_back_to_the_same_points_body() {
    let s = session();
    let back = map::parse(&s.saved_map(), Unit::Metre, 1.0).unwrap();
    assert_eq!(back, s.points);
}

#[test]
fn build_rs_names_the_files_and_aims() {
    on_big_stack(build_rs_names_the_files_and_aims_body);
}

fn build_rs_names_the_files_and_aims_body() {
    let mut s = session();
    assert!(s.build_rs(TierChoice::Fast).contains(
        "Bake::new(\"stage.wrl\")\n        .map(LedMap::new(\"leds.json\").unit(Unit::Millimetre))"
    ));
    s.aim_at(1, [0.0, 0.0, 0.0]).unwrap();
    assert!(s
        .build_rs(TierChoice::Precise)
        .contains("rig.light_mut(stage::lights::CENTRE)"));
}

#[test]
fn errors_are_the_checkers() {
    on_big_stack(errors_are_the_checkers_body);
}

fn errors_are_the_checkers_body() {
    let mut files = Files::default();
    files
        .add(
            "bad.wrl",
            b"#VRML V2.0 utf8\nDEF A SpotLight {\n  location 0 0 4\n  cutOffAngle 3 2\n}\n"
                .to_vec(),
        )
        .unwrap();
    files.add("leds.json", LEDS.as_bytes().to_vec()).unwrap();
    let e = Session::load(&files, "bad.wrl", "leds.json", Unit::Millimetre, 1.0)
        .err()
        .unwrap();
    assert_eq!(e, "bad.wrl:5:1: expected a field value, found `}`");
    files
        .add("bad.json", b"[[1, 2, 3],\n [4, x]]".to_vec())
        .unwrap();
    files.add("stage.wrl", STAGE.as_bytes().to_vec()).unwrap();
    let e = Session::load(&files, "stage.wrl", "bad.json", Unit::Metre, 1.0)
        .err()
        .unwrap();
    assert!(e.starts_with("bad.json:2:"), "{e}");
}

#[test]
fn a_scene_of_more_lights_than_the_rig_is_refused_by_count() {
    on_big_stack(a_scene_of_more_lights_than_the_rig_is_refused_by_count_body);
}

fn a_scene_of_more_lights_than_the_rig_is_refused_by_count_body() {
    let stage = |n: usize| {
        let mut text = String::from("#VRML V2.0 utf8\n");
        for i in 0..n {
            text += &format!("SpotLight {{ location {} {} 5 }}\n", i % 32, i / 32);
        }
        text.into_bytes()
    };
    let mut files = Files::default();
    files.add("leds.json", LEDS.as_bytes().to_vec()).unwrap();
    files.add("full.wrl", stage(LIGHTS)).unwrap();
    let full = Session::load(&files, "full.wrl", "leds.json", Unit::Millimetre, 1.0).unwrap();
    assert_eq!(full.size().0, LIGHTS);
    files.add("over.wrl", stage(LIGHTS + 1)).unwrap();
    let e = Session::load(&files, "over.wrl", "leds.json", Unit::Millimetre, 1.0)
        .err()
        .unwrap();
    assert_eq!(
        e,
        "the scene places 1025 lights; the page lights at most 1024"
    );
}

#[test]
fn the_glue_loads_renders_and_costs() {
    on_big_stack(the_glue_loads_renders_and_costs_body);
}

fn the_glue_loads_renders_and_costs_body() {
    let mut g = Glue::default();
    for (name, text) in [("stage.wrl", STAGE), ("leds.json", LEDS)] {
        g.input = [name.as_bytes(), &[0], text.as_bytes()].concat();
        assert_eq!(g.call(glue::ADD_FILE), Outcome::Ok);
    }
    g.input = b"stage.wrl\nleds.json\nmm\n1".to_vec();
    assert_eq!(
        g.call(glue::LOAD),
        Outcome::Ok,
        "{}",
        String::from_utf8_lossy(&g.output)
    );
    let describe = String::from_utf8(g.output.clone()).unwrap();
    assert!(describe.contains("\"name\":\"Follow\""), "{describe}");
    g.input = vec![0, 0];
    assert_eq!(g.call(glue::RENDER), Outcome::Ok);
    assert_eq!(g.output.len(), 32 * (12 + 4 + 3));
    g.input = vec![0];
    assert_eq!(g.call(glue::COST), Outcome::Ok);
    let cost = String::from_utf8(g.output.clone()).unwrap();
    assert!(cost.contains("\"m0PerLightPoint\":"), "{cost}");
}

#[test]
fn json_strings_are_escaped() {
    on_big_stack(json_strings_are_escaped_body);
}

fn json_strings_are_escaped_body() {
    assert_eq!(
        crate::json::string("a\"<b>\n\u{1b}"),
        "\"a\\\"<b>\\n\\u001b\""
    );
}
