//! Names as the spec gives them, in the classic encoding: a PROTO instance is its body's first
//! node (VRML97 §4.8.3) and its DEF names that node (§4.6.2), so the instance's DEF names the
//! light that is its first node; for nested instances the outermost instance's DEF; the body's
//! own DEF only where no instance is named. `placed_by` (the chain) names each instance with its
//! DEF. Placements are checked against the f64 oracle.

#![allow(clippy::approx_constant)] // the spec's literal angles, as files are written

mod support;
use support::names::{
    assert_key_and_inside, assert_left_and_its_use, assert_outermost_names, assert_p1_p2_and_bl,
    assert_rig_and_its_use,
};
use support::{at, chains, load, load_files, names, Files};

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
    assert_eq!(
        chains(&scene),
        [
            format!("PROTO Lamp DEF P1 at {}", at(&text, "Lamp { at 1")),
            format!("PROTO Lamp DEF P2 at {}", at(&text, "Lamp { at 2")),
            format!("PROTO Lamp at {}", at(&text, "Lamp { at 3")),
        ]
    );
    // Before: `BL` three times, and P1 and P2 nowhere.
    assert_p1_p2_and_bl(&scene);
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
    assert_outermost_names(&scene);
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
    let rig = format!("PROTO Rig DEF R1 at {}", at(&text, "Rig { }"));
    let used = format!("USE R1 at {}", at(&text, "USE R1"));
    assert_eq!(chains(&scene), [rig.clone(), format!("{used} > {rig}")]);
    assert_rig_and_its_use(&scene);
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
    let lamp = format!("PROTO Lamp DEF Left at {}", at(&text, "Lamp { }"));
    assert_eq!(
        chains(&scene),
        [
            lamp.clone(),
            format!("USE Left at {} > {lamp}", at(&text, "USE Left"))
        ]
    );
    assert_left_and_its_use(&scene);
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
    assert_eq!(
        chains(&scene)[0],
        format!("PROTO Lamp DEF Key at main.wrl:{}", at(&text, "Lamp { i"))
    );
    assert_key_and_inside(&scene);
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
