//! Choices said out loud, in the XML encoding: a warning names each light that an LOD level
//! other than the first or a Switch's unchosen child leaves out, and why; a USE inside its own
//! DEF is a cycle, said as one. Placements are checked against the f64 oracle. (The classic
//! rules: `choices.rs`.)
#![cfg(feature = "xml")]
#![allow(clippy::approx_constant)] // the spec's literal angles, as files are written

mod support;
use spotlight_scene::{Scene, SceneErrorKind};
use support::choices::{
    assert_chosen_and_used, assert_level_0, assert_the_earlier_def_placed, warnings, LOD, SWITCH,
};
use support::{load, position_of, x3d};

#[test]
fn a_switch_names_each_light_its_unchosen_children_hold() {
    let text = x3d(
        "3.3",
        "<Switch whichChoice='1'>\n\
         <SpotLight DEF='A'/>\n\
         <Transform translation='1 0 0'><SpotLight DEF='B' location='0 0 1'/></Transform>\n\
         <MetadataString value='\"not a child\"'/>\n\
         <Group><SpotLight DEF='C'/><SpotLight/></Group>\n\
         </Switch>\n\
         <Switch><SpotLight DEF='D'/></Switch>\n\
         <Transform translation='0 3 0'><SpotLight USE='A'/></Transform>",
    );
    let scene = load(&text);
    assert_chosen_and_used(&scene);
    assert_eq!(
        warnings(&scene),
        [
            (
                position_of(&text, "<SpotLight DEF='A'"),
                format!("SpotLight `A` in child 0 of a Switch whose whichChoice is 1: {SWITCH}")
            ),
            (
                position_of(&text, "<SpotLight DEF='C'"),
                format!(
                    "2 SpotLights (the first `C`) in child 2 of a Switch whose whichChoice is 1: \
                     {SWITCH}"
                )
            ),
            (
                position_of(&text, "<SpotLight DEF='D'"),
                format!("SpotLight `D` in child 0 of a Switch whose whichChoice is -1: {SWITCH}")
            ),
        ]
    );
}

#[test]
fn an_lod_names_each_light_its_other_levels_hold() {
    let text = x3d(
        "4.0",
        "<LOD range='10 20'>\n\
         <Transform rotation='0 1 0 1.5707963'><SpotLight DEF='Near'/></Transform>\n\
         <SpotLight DEF='Mid'/>\n\
         <Group/>\n\
         <Group DEF='Far'><SpotLight USE='Mid'/></Group>\n\
         </LOD>",
    );
    let scene = load(&text);
    assert_level_0(&scene);
    let mid = position_of(&text, "<SpotLight DEF='Mid'");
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
    let text = x3d(
        "3.3",
        "<Switch whichChoice='0'><SpotLight/><Shape/></Switch><LOD><SpotLight/><Group/></LOD>",
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 2);
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
}

#[test]
fn a_use_inside_its_own_def_is_a_cycle() {
    let text = x3d(
        "3.3",
        "<Transform DEF='Rig'><SpotLight/><Transform><Transform USE='Rig'/></Transform></Transform>",
    );
    let e = Scene::<16>::load(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::UseCycle);
    assert_eq!((e.line(), e.column()), position_of(&text, "Rig'/>"));
    assert!(
        e.to_string().ends_with(
            "USE of `Rig` inside its own DEF: a cycle (a node cannot hold itself); USE a name \
             after its DEF's node ends"
        ),
        "{e}"
    );
    // An earlier DEF of the name is what a USE inside a redefinition places.
    let text = x3d(
        "3.3",
        "<SpotLight DEF='L' location='1 0 0'/>\
         <Transform DEF='L' translation='0 2 0'><SpotLight USE='L'/></Transform><Transform USE='L'/>",
    );
    assert_the_earlier_def_placed(&load(&text));
}
