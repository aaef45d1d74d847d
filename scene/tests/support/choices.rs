//! What the choices tests expect in both encodings: the lights a Switch, an LOD and a USE
//! inside a redefinition place, against the f64 oracle, and the left-out warnings' reasons.

#![allow(clippy::approx_constant)] // the angle the files write

use super::assert_oracle;
use super::oracle::{self, Tf, TF};
use spotlight_scene::Scene;

/// Why a Switch's unchosen child is left out.
pub const SWITCH: &str = "not placed (a Switch places only the child whichChoice names, \
                          counted from 0; -1 places none)";

/// Why an LOD's other levels are left out.
pub const LOD: &str = "not placed (an LOD places only its first, most detailed level, level 0: \
                       a scene file fixes no viewer distance)";

/// Each kept warning's position and message.
pub fn warnings(scene: &Scene<'_, 16, 16>) -> Vec<((u32, u32), String)> {
    let kept = scene.warnings().kept();
    kept.iter()
        .map(|w| (w.at.line_column(), w.kind.to_string()))
        .collect()
}

/// A Switch choosing child 1, `B` at 0 0 1 under a translation of 1 0 0, then `A` (at the
/// origin) placed by a USE under a translation of 0 3 0: those two lights and no other.
pub fn assert_chosen_and_used(scene: &Scene<'_, 16, 16>) {
    assert_eq!(scene.lights().len(), 2);
    assert_eq!(scene.lights()[0].name, Some("B"));
    let chosen = translated([1.0, 0.0, 0.0]);
    let down = [0.0, 0.0, -1.0];
    assert_oracle(&scene.lights()[0], &chosen, [0.0, 0.0, 1.0], down);
    let used = translated([0.0, 3.0, 0.0]);
    assert_oracle(&scene.lights()[1], &used, [0.0; 3], down);
}

/// An LOD whose level 0 is a light at the origin under a quarter turn about y: that light alone.
pub fn assert_level_0(scene: &Scene<'_, 16, 16>) {
    assert_eq!(scene.lights().len(), 1);
    let near = Tf {
        rotation: [0.0, 1.0, 0.0, 1.5707963],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[0], &near, [0.0; 3], [0.0, 0.0, -1.0]);
}

/// `L` at 1 0 0, a redefinition of `L` under a translation of 0 2 0 that USEs the first, then a
/// USE of the second: the first light three times, the last two moved up.
pub fn assert_the_earlier_def_placed(scene: &Scene<'_, 16, 16>) {
    let up = translated([0.0, 2.0, 0.0]);
    let [first, second, third] = scene.lights() else {
        panic!("{:?}", scene.lights())
    };
    let (at, down) = ([1.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    assert_oracle(first, &oracle::IDENTITY, at, down);
    assert_oracle(second, &up, at, down);
    assert_oracle(third, &up, at, down);
}

fn translated(translation: [f64; 3]) -> oracle::M {
    Tf { translation, ..TF }.matrix()
}
