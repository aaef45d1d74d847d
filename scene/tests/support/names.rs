//! What the names tests expect in both encodings: the names and the placements (against the
//! f64 oracle) of each test's scene, which the two files write alike.
#![allow(clippy::approx_constant)] // the angle the files write

use super::oracle::{self, Tf, TF};
use super::{assert_oracle, names};
use spotlight_scene::Scene;

/// Down the default direction.
const DOWN: [f64; 3] = [0.0, 0.0, -1.0];

/// Instances `P1`, `P2` and one unnamed of a Lamp whose body is `DEF BL SpotLight`, at x = 1, 2, 3.
pub fn assert_p1_p2_and_bl(scene: &Scene<'_, 16, 16>) {
    assert_eq!(names(scene), [Some("P1"), Some("P2"), Some("BL")]);
    for (light, x) in scene.lights().iter().zip([1.0, 2.0, 3.0]) {
        assert_oracle(light, &oracle::IDENTITY, [x, 0.0, 0.0], DOWN);
    }
}

/// `DEF TOP Outer` at 1 2 3, an unnamed Outer at 4 5 6, `DEF T3 Top` and an unnamed Top (whose
/// body's Outer is at 0 0 7), each Outer's body a Lamp instance DEF'd `MID`.
pub fn assert_outermost_names(scene: &Scene<'_, 16, 16>) {
    assert_eq!(
        names(scene),
        [Some("TOP"), Some("MID"), Some("T3"), Some("MID")]
    );
    let locations = [
        [1.0, 2.0, 3.0],
        [4.0, 5.0, 6.0],
        [0.0, 0.0, 7.0],
        [0.0, 0.0, 7.0],
    ];
    for (light, location) in scene.lights().iter().zip(locations) {
        assert_oracle(light, &oracle::IDENTITY, location, DOWN);
    }
}

/// `DEF R1 Rig`, whose body is a Transform (translation 1 0 0, a quarter turn about y) holding
/// `DEF Spot SpotLight` at 0 0 1, then `USE R1` under a scale of 2: `Spot` twice.
pub fn assert_rig_and_its_use(scene: &Scene<'_, 16, 16>) {
    assert_eq!(names(scene), [Some("Spot"), Some("Spot")]);
    let own = Tf {
        translation: [1.0, 0.0, 0.0],
        rotation: [0.0, 1.0, 0.0, 1.5707963],
        ..TF
    }
    .matrix();
    let scale = Tf {
        scale: [2.0; 3],
        ..TF
    }
    .matrix();
    let scaled = oracle::mul(&scale, &own);
    for (light, m) in scene.lights().iter().zip([own, scaled]) {
        assert_oracle(light, &m, [0.0, 0.0, 1.0], DOWN);
    }
}

/// `DEF Left Lamp` (its body `DEF BL SpotLight`, direction 1 0 0), then `USE Left` under a
/// translation of 0 5 0 and a quarter turn about z: `Left` twice.
pub fn assert_left_and_its_use(scene: &Scene<'_, 16, 16>) {
    assert_eq!(names(scene), [Some("Left"), Some("Left")]);
    let m = Tf {
        translation: [0.0, 5.0, 0.0],
        rotation: [0.0, 0.0, 1.0, 1.5707963],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[1], &m, [0.0; 3], [1.0, 0.0, 0.0]);
}

/// `DEF Key Lamp` (an EXTERNPROTO whose body is `DEF Inside SpotLight`, intensity 0.5), then an
/// unnamed instance under a translation of 0 0 2.
pub fn assert_key_and_inside(scene: &Scene<'_, 16, 16>) {
    assert_eq!(names(scene), [Some("Key"), Some("Inside")]);
    assert_eq!(scene.lights()[0].light.intensity, 0.5);
    let m = Tf {
        translation: [0.0, 0.0, 2.0],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[1], &m, [0.0; 3], DOWN);
}
