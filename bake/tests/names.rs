//! The bake's names: each named light a constant of `mod lights` in the source, from a PROTO
//! instance's DEF in either encoding, an identifier nothing of the file but its letters and
//! digits reaches, and a warning for a name several lights share or two names of one
//! identifier. (The constants compile and index the rig: `roundtrip/tests/roundtrip.rs`.)

use spotlight_bake::{Bake, Error};
use std::fs;
use std::path::PathBuf;

/// `text` written as `name` in a fresh folder of its own.
fn scene(test: &str, name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "spotlight-bake-names-{test}-{}",
        std::process::id()
    ));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path
}

/// The source's `pub const NAME: usize = i;` lines, as (NAME, i).
fn constants(source: &str) -> Vec<(String, usize)> {
    source
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub const "))
        .filter_map(|l| l.strip_suffix(';')?.split_once(": usize = "))
        .map(|(name, i)| (name.to_string(), i.parse().unwrap()))
        .collect()
}

#[test]
fn instance_names_are_constants_in_both_encodings() {
    let classic = scene(
        "classic",
        "stage.wrl",
        "#VRML V2.0 utf8\nPROTO Lamp [ ] { SpotLight { } }\nDEF P1 Lamp { }\nDEF P2 Lamp { }\n",
    );
    let xml = scene(
        "xml",
        "stage.x3d",
        "<X3D version='3.3'><Scene><ProtoDeclare name='Lamp'><ProtoBody><SpotLight/></ProtoBody>\
         </ProtoDeclare><ProtoInstance DEF='P1' name='Lamp'/><ProtoInstance DEF='P2' name='Lamp'/>\
         </Scene></X3D>",
    );
    for path in [&classic, &xml] {
        let baked = Bake::new(path).strict(true).generate().unwrap();
        assert_eq!(
            constants(&baked.source),
            [("P1".to_string(), 0), ("P2".to_string(), 1)]
        );
        assert!(
            baked.source.contains("pub mod lights {"),
            "{}",
            baked.source
        );
        assert!(baked.warnings.is_empty(), "{:?}", baked.warnings);
        fs::remove_dir_all(path.parent().unwrap()).unwrap();
    }
}

#[test]
fn a_name_on_several_lights_warns_and_fails_a_strict_bake() {
    let path = scene(
        "shared",
        "stage.wrl",
        "#VRML V2.0 utf8\nPROTO Lamp [ ] { DEF Body SpotLight { } }\nLamp { }\nLamp { }\n\
         DEF Wash SpotLight { }\nTransform { translation 1 0 0 children USE Wash }\n",
    );
    let baked = Bake::new(&path).generate().unwrap();
    assert_eq!(
        constants(&baked.source),
        [("BODY".to_string(), 0), ("WASH".to_string(), 2)]
    );
    assert_eq!(baked.warnings.len(), 2, "{:?}", baked.warnings);
    assert!(
        baked.warnings[0].starts_with("2 placed SpotLights are named `Body`: lights::BODY addresses the first, SpotLight Body at "),
        "{}",
        baked.warnings[0]
    );
    assert!(
        baked.warnings[1].contains("named `Wash`"),
        "{:?}",
        baked.warnings
    );
    let e = Bake::new(&path).strict(true).generate().unwrap_err();
    assert!(matches!(e, Error::Warnings(_)), "{e}");
    fs::remove_dir_all(path.parent().unwrap()).unwrap();
}

#[test]
fn names_of_one_identifier_are_told_apart_and_nothing_else_of_a_name_is_code() {
    let path = scene(
        "idents",
        "stage.x3d",
        "<X3D version='3.3'><Scene><SpotLight DEF='leftSpot'/><SpotLight DEF='LEFT_SPOT'/>\
         <SpotLight DEF='Left-Spot'/><SpotLight DEF='LEFT_SPOT_2'/>\
         <SpotLight DEF='&#10;pub fn x() {}&#10;'/><SpotLight DEF='9'/></Scene></X3D>",
    );
    let baked = Bake::new(&path).generate().unwrap();
    assert_eq!(
        constants(&baked.source),
        [
            ("LEFT_SPOT".to_string(), 0),
            ("LEFT_SPOT_2".to_string(), 1),
            ("LEFT_SPOT_3".to_string(), 2),
            ("LEFT_SPOT_2_2".to_string(), 3),
            ("LIGHT_10_PUB_FN_X_10".to_string(), 4),
            ("LIGHT_9".to_string(), 5),
        ]
    );
    assert_eq!(baked.warnings.len(), 3, "{:?}", baked.warnings);
    assert!(
        baked.warnings[0].contains(
            "SpotLight names `leftSpot` and `LEFT_SPOT` both make the identifier LEFT_SPOT: \
             lights::LEFT_SPOT is `leftSpot`, lights::LEFT_SPOT_2 is `LEFT_SPOT`"
        ),
        "{:?}",
        baked.warnings
    );
    // The name is in comments and string literals only.
    for line in baked.source.lines().filter(|l| l.contains("pub fn x")) {
        let code = line.trim_start();
        assert!(
            code.starts_with("//")
                || code.starts_with("pub const NAMES: ")
                || code.starts_with("Err(_) => panic!(\""),
            "{line}"
        );
    }
    fs::remove_dir_all(path.parent().unwrap()).unwrap();
}

#[test]
fn lights_left_out_by_a_switch_in_every_instance_do_not_fail_the_bake() {
    // A fixture PROTO whose spare light is off in every one of 1 100 instances: more warnings
    // than the bake keeps, all of them choices, not faults.
    let mut text = String::from(
        "#VRML V2.0 utf8\nPROTO Spare [ ] { Switch { choice SpotLight { } } }\nDEF Key SpotLight { }\n",
    );
    for _ in 0..1100 {
        text += "Spare { }\n";
    }
    let path = scene("spares", "stage.wrl", &text);
    for strict in [false, true] {
        let baked = Bake::new(&path)
            .strict(strict)
            .generate()
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(baked.lights, 1);
        assert_eq!(constants(&baked.source), [("KEY".to_string(), 0)]);
        assert!(
            baked
                .warnings
                .last()
                .unwrap()
                .ends_with("more warnings not shown"),
            "{:?}",
            baked.warnings.last()
        );
    }
    fs::remove_dir_all(path.parent().unwrap()).unwrap();
}

#[test]
fn a_2000_light_stage_bakes_with_every_light_named() {
    let mut text = String::from(
        "#VRML V2.0 utf8\nPROTO Fixture [ field SFVec3f at 0 0 0 ] { SpotLight { location IS at } }\n",
    );
    for i in 0..2000 {
        text += &format!("DEF F{i} Fixture {{ at {} {} 5 }}\n", i % 100, i / 100);
    }
    let path = scene("stage-2000", "stage.wrl", &text);
    let baked = Bake::new(&path)
        .strict(true)
        .generate()
        .unwrap_or_else(|e| panic!("{e}"));
    let constants = constants(&baked.source);
    assert_eq!(constants.len(), 2000);
    assert_eq!(constants[0], ("F0".to_string(), 0));
    assert_eq!(constants[1999], ("F1999".to_string(), 1999));
    assert!(baked
        .source
        .contains("pub const PLACED: [(::spotlight::SpotLight, ::spotlight::Affine); 2000]"));
}
