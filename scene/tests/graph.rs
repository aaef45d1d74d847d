//! The light graph's limits and bookkeeping, through the loader: a chain of DEF/USE groups as
//! deep as `MAX_DEPTH` loads and one deeper is an error (syntactic nesting cannot reach it:
//! `MAX_NESTING` stops it first), and a grouping node's `children` given twice keeps the last.
//! (cargo-mutants found both untested.)

use spotlight_scene::{Scene, SceneErrorKind, MAX_DEPTH};

/// A light under `groups` Transforms, each a DEF whose `children` USE the one before, so the
/// light's path from the root is `groups` groups deep although no node nests another in the
/// text.
fn chain(groups: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\nDEF G0 Transform { children SpotLight {} }\n");
    for i in 1..groups {
        s += &format!(
            "DEF G{i} Transform {{ translation 0 0 1 children USE G{} }}\n",
            i - 1
        );
    }
    s
}

#[test]
fn a_def_use_chain_as_deep_as_the_limit_loads_and_one_deeper_does_not() {
    // A light counts one level: MAX_DEPTH - 1 groups above it are the most.
    let deepest = chain(MAX_DEPTH - 1);
    let scene = Scene::<64>::load(&deepest).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.lights().len(), MAX_DEPTH - 1);
    // Each group places its chain once more, one unit further along z.
    let last = scene.lights().last().unwrap();
    assert_eq!(last.ancestors.translation[2], (MAX_DEPTH - 2) as f32);
    let e = Scene::<64>::load(&chain(MAX_DEPTH)).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::TooDeep, "{e}");
    assert_eq!(e.limit(), Some(MAX_DEPTH), "{e}");
    assert_eq!(e.line(), MAX_DEPTH as u32 + 1, "{e}");
}

#[test]
fn children_given_twice_keep_the_last() {
    let text = "#VRML V2.0 utf8\n\
                Transform {\n\
                  children [ SpotLight { location 1 0 0 } SpotLight { location 2 0 0 } ]\n\
                  children SpotLight { location 3 0 0 }\n\
                }\n";
    let scene = Scene::<8>::load(text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(scene.lights()[0].light.location, [3.0, 0.0, 0.0]);
}
