//! Names as the spec gives them, in the classic encoding: a PROTO instance is its body's first
//! node (VRML97 §4.8.3) and its DEF names that node (§4.6.2), so the instance's DEF names the
//! light that is its first node; for nested instances the outermost instance's DEF; the body's
//! own DEF only where no instance is named. `placed_by` (the chain) names each instance with its
//! DEF. Placements are checked against the f64 oracle.

#![allow(clippy::approx_constant)] // the spec's literal angles, as files are written

mod support;
use oracle::{Tf, TF};
use support::{assert_oracle, at, chains, load, load_files, names, oracle, Files};

const VRML: &str = "#VRML V2.0 utf8\n";

#[test]
fn an_instances_def_names_the_light_that_is_its_first_node() {
    let text = format!(
        "{VRML}PROTO Lamp [ field SFVec3f at 0 0 0 ] {{ DEF BL SpotLight {{ location IS at }} }}
DEF P1 Lamp {{ at 1 0 0 }}
DEF P2 Lamp {{ at 2 0 0 }}
Lamp {{ at 3 0 0 }}
"
    );
    let scene = load(&text);
    // Before: `BL` three times, and P1 and P2 nowhere.
    assert_eq!(names(&scene), [Some("P1"), Some("P2"), Some("BL")]);
    assert_eq!(
        chains(&scene),
        [
            format!("PROTO Lamp DEF P1 at {}", at(&text, "Lamp { at 1")),
            format!("PROTO Lamp DEF P2 at {}", at(&text, "Lamp { at 2")),
            format!("PROTO Lamp at {}", at(&text, "Lamp { at 3")),
        ]
    );
    for (light, x) in scene.lights().iter().zip([1.0, 2.0, 3.0]) {
        assert_oracle(light, &oracle::IDENTITY, [x, 0.0, 0.0], [0.0, 0.0, -1.0]);
    }
}

#[test]
fn a_body_without_a_def_takes_the_instances_name() {
    let text =
        format!("{VRML}PROTO Lamp [ ] {{ SpotLight {{ }} }}\nDEF Left Lamp {{ }}\nLamp {{ }}\n");
    assert_eq!(names(&load(&text)), [Some("Left"), None]);
}

#[test]
fn nested_instances_take_the_outermost_instances_def() {
    let text = format!(
        "{VRML}PROTO Inner [ field SFVec3f at 0 0 0 ] {{ DEF IL SpotLight {{ location IS at }} }}
PROTO Outer [ field SFVec3f at 0 0 0 ] {{ DEF MID Inner {{ at IS at }} }}
PROTO Top [ ] {{ Outer {{ at 0 0 7 }} }}
DEF TOP Outer {{ at 1 2 3 }}
Outer {{ at 4 5 6 }}
DEF T3 Top {{ }}
Top {{ }} # unnamed
"
    );
    let scene = load(&text);
    assert_eq!(
        names(&scene),
        [Some("TOP"), Some("MID"), Some("T3"), Some("MID")]
    );
    let inner = format!("PROTO Inner DEF MID at {}", at(&text, "Inner { at IS"));
    let outer = |needle| format!("PROTO Outer at {}", at(&text, needle));
    assert_eq!(
        chains(&scene),
        [
            format!(
                "PROTO Outer DEF TOP at {} > {inner}",
                at(&text, "Outer { at 1")
            ),
            format!("{} > {inner}", outer("Outer { at 4")),
            format!(
                "PROTO Top DEF T3 at {} > {} > {inner}",
                at(&text, "Top { }\n"),
                outer("Outer { at 0")
            ),
            format!(
                "PROTO Top at {} > {} > {inner}",
                at(&text, "Top { } #"),
                outer("Outer { at 0")
            ),
        ]
    );
    let locations = [
        [1.0, 2.0, 3.0],
        [4.0, 5.0, 6.0],
        [0.0, 0.0, 7.0],
        [0.0, 0.0, 7.0],
    ];
    for (light, location) in scene.lights().iter().zip(locations) {
        assert_oracle(light, &oracle::IDENTITY, location, [0.0, 0.0, -1.0]);
    }
}

#[test]
fn an_instance_whose_first_node_is_a_transform_names_the_transform_not_the_light() {
    let text = format!(
        "{VRML}PROTO Rig [ ] {{ Transform {{ translation 1 0 0 rotation 0 1 0 1.5707963
  children DEF Spot SpotLight {{ location 0 0 1 }} }} }}
DEF R1 Rig {{ }}
Transform {{ scale 2 2 2 children USE R1 }}
"
    );
    let scene = load(&text);
    assert_eq!(names(&scene), [Some("Spot"), Some("Spot")]);
    let rig = format!("PROTO Rig DEF R1 at {}", at(&text, "Rig { }"));
    let used = format!("USE R1 at {}", at(&text, "USE R1"));
    assert_eq!(chains(&scene), [rig.clone(), format!("{used} > {rig}")]);
    let own = Tf {
        translation: [1.0, 0.0, 0.0],
        rotation: [0.0, 1.0, 0.0, 1.5707963],
        ..TF
    }
    .matrix();
    let scaled = oracle::mul(
        &Tf {
            scale: [2.0; 3],
            ..TF
        }
        .matrix(),
        &own,
    );
    for (light, m) in scene.lights().iter().zip([own, scaled]) {
        assert_oracle(light, &m, [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
    }
}

#[test]
fn a_use_of_a_named_instance_places_it_again_under_its_name() {
    let text = format!(
        "{VRML}PROTO Lamp [ ] {{ DEF BL SpotLight {{ direction 1 0 0 }} }}
DEF Left Lamp {{ }}
Transform {{ translation 0 5 0 rotation 0 0 1 1.5707963 children USE Left }}
"
    );
    let scene = load(&text);
    assert_eq!(names(&scene), [Some("Left"), Some("Left")]);
    let lamp = format!("PROTO Lamp DEF Left at {}", at(&text, "Lamp { }"));
    assert_eq!(
        chains(&scene),
        [
            lamp.clone(),
            format!("USE Left at {} > {lamp}", at(&text, "USE Left"))
        ]
    );
    let m = Tf {
        translation: [0.0, 5.0, 0.0],
        rotation: [0.0, 0.0, 1.0, 1.5707963],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[1], &m, [0.0; 3], [1.0, 0.0, 0.0]);
}

#[test]
fn an_externproto_instances_def_names_its_light() {
    let lib = "#VRML V2.0 utf8\nPROTO Lamp [ field SFFloat i 1 ] { DEF Inside SpotLight { intensity IS i } }\n";
    let text = format!(
        "{VRML}EXTERNPROTO Lamp [ field SFFloat i ] \"lib.wrl#Lamp\"
DEF Key Lamp {{ i 0.5 }}
Transform {{ translation 0 0 2 children Lamp {{ }} }}
"
    );
    let mut files = Files::new(&[("lib.wrl", lib)]);
    let scene = load_files(&text, &mut files, true).unwrap();
    assert_eq!(names(&scene), [Some("Key"), Some("Inside")]);
    assert_eq!(
        chains(&scene)[0],
        format!("PROTO Lamp DEF Key at main.wrl:{}", at(&text, "Lamp { i"))
    );
    assert_eq!(scene.lights()[0].light.intensity, 0.5);
    let m = Tf {
        translation: [0.0, 0.0, 2.0],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[1], &m, [0.0; 3], [0.0, 0.0, -1.0]);
}

#[test]
fn an_instance_def_in_a_body_is_local_to_each_instance_and_renamed_by_the_outer_one() {
    // Each Outer instance reads its body again: its light is its own, so naming one instance
    // does not rename another's.
    let text = format!(
        "{VRML}PROTO Lamp [ ] {{ SpotLight {{ }} }}
PROTO Pair [ ] {{ Group {{ children [ DEF A Lamp {{ }} DEF B Lamp {{ }} ] }} }}
DEF Stage Pair {{ }}
Pair {{ }}
"
    );
    assert_eq!(
        names(&load(&text)),
        [Some("A"), Some("B"), Some("A"), Some("B")]
    );
}
