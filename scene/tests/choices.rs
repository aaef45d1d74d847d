//! Choices said out loud, in the classic encoding: a warning names each light that an LOD level
//! other than the first or a Switch's unchosen child leaves out, and why; a USE inside its own
//! DEF is a cycle, said as one. Placements are checked against the f64 oracle.

#![allow(clippy::approx_constant)] // the spec's literal angles, as files are written

mod support;
use spotlight_scene::{LeftOutBy, Scene, SceneErrorKind, WarningKind};
use support::choices::{
    assert_chosen_and_used, assert_level_0, assert_the_earlier_def_placed, warnings, LOD, SWITCH,
};
use support::{load, position_of};

const VRML: &str = "#VRML V2.0 utf8\n";

#[test]
fn a_switch_names_each_light_its_unchosen_children_hold() {
    let text = format!(
        "{VRML}Switch {{ whichChoice 1 choice [
  DEF A SpotLight {{ }}
  Transform {{ translation 1 0 0 children DEF B SpotLight {{ location 0 0 1 }} }}
  Group {{ children [ DEF C SpotLight {{ }} SpotLight {{ }} ] }}
  Shape {{ }}
  SpotLight {{ }}
] }}
Switch {{ choice DEF D SpotLight {{ }} }}
Transform {{ translation 0 3 0 children USE A }}
"
    );
    let scene = load(&text);
    // The chosen child, and A placed by its USE elsewhere.
    assert_chosen_and_used(&scene);
    assert_eq!(
        warnings(&scene),
        [
            (
                position_of(&text, "SpotLight { }\n  Transform"),
                format!("SpotLight `A` in child 0 of a Switch whose whichChoice is 1: {SWITCH}")
            ),
            (
                position_of(&text, "SpotLight { } SpotLight"),
                format!(
                    "2 SpotLights (the first `C`) in child 2 of a Switch whose whichChoice is 1: \
                     {SWITCH}"
                )
            ),
            (
                position_of(&text, "SpotLight { }\n] }"),
                format!(
                    "SpotLight (no DEF name) in child 4 of a Switch whose whichChoice is 1: {SWITCH}"
                )
            ),
            (
                position_of(&text, "SpotLight { } }\nTransform"),
                format!("SpotLight `D` in child 0 of a Switch whose whichChoice is -1: {SWITCH}")
            ),
        ]
    );
    assert!(matches!(
        scene.warnings().kept()[1].kind,
        WarningKind::LeftOut {
            name: Some("C"),
            lights: 2,
            by: LeftOutBy::Switch { child: 2, which: 1 }
        }
    ));
}

#[test]
fn an_lod_names_each_light_its_other_levels_hold() {
    let text = format!(
        "{VRML}LOD {{ range [ 10 20 ] level [
  Transform {{ rotation 0 1 0 1.5707963 children DEF Near SpotLight {{ direction 0 0 -1 }} }}
  DEF Mid SpotLight {{ }}
  Group {{ }}
  DEF Far Group {{ children USE Mid }}
] }}
"
    );
    let scene = load(&text);
    assert_level_0(&scene);
    let mid = position_of(&text, "SpotLight { }\n  Group");
    assert_eq!(
        warnings(&scene),
        [
            (mid, format!("SpotLight `Mid` in level 1 of an LOD: {LOD}")),
            (mid, format!("SpotLight `Mid` in level 3 of an LOD: {LOD}")),
        ]
    );
}

#[test]
fn a_chosen_child_and_a_single_level_say_nothing() {
    let text = format!(
        "{VRML}Switch {{ whichChoice 0 choice [ SpotLight {{ }} Shape {{ }} ] }}\n\
         LOD {{ level [ SpotLight {{ }} Group {{ }} ] }}\n"
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 2);
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
}

#[test]
fn a_use_inside_its_own_def_is_a_cycle() {
    let text = format!(
        "{VRML}DEF Rig Transform {{ children [ SpotLight {{ }} Transform {{ children USE Rig }} ] }}\n"
    );
    let e = Scene::<16>::load(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::UseCycle);
    assert_eq!((e.line(), e.column()), position_of(&text, "Rig }"));
    assert_eq!(
        e.to_string(),
        format!(
            "2:{}: USE of `Rig` inside its own DEF: a cycle (a node cannot hold itself); USE a \
             name after its DEF's node ends",
            position_of(&text, "Rig }").1
        )
    );
    // An earlier DEF of the name is what a USE inside a redefinition places.
    let text = format!(
        "{VRML}DEF L SpotLight {{ location 1 0 0 }}\n\
         DEF L Transform {{ translation 0 2 0 children USE L }}\nUSE L\n"
    );
    assert_the_earlier_def_placed(&load(&text));
    // Inside a PROTO body the names are the body's own: an outer DEF is no cycle there.
    let text = format!(
        "{VRML}PROTO P [ ] {{ Group {{ children USE Outer }} }}\nDEF Outer Group {{ children P {{ }} }}\n"
    );
    let e = Scene::<16>::load(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName, "{e}");
}

#[test]
fn left_out_warnings_not_kept_are_counted_apart() {
    let text = format!(
        "{VRML}Switch {{ choice [ SpotLight {{ }} SpotLight {{ }} SpotLight {{ }} ] }}\n\
         Group {{ children SpotLight {{ unknownField 1 }} }}\n"
    );
    let scene = Scene::<4, 2>::load(&text).unwrap();
    let warnings = scene.warnings();
    assert_eq!((warnings.kept().len(), warnings.dropped()), (2, 2));
    // Of the two not kept, one is the third light left out, one the unknown field.
    assert_eq!(warnings.dropped_left_out(), 1);
}
