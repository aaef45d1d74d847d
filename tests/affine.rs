//! `Affine` against hand-computed values: the rotation's handedness, the order `then_apply`
//! composes in, and the inverse (`inverse`, `to_local`). Every expected value here is written out
//! by hand, not computed by the crate, so that a placement error cannot hide behind the same code
//! placing the light and the test's expectation.

use spotlight::Affine;
use std::f32::consts::FRAC_PI_2;

/// Entry-wise within `tol` (f32 rotations carry errors near 6e-8).
#[track_caller]
fn assert_matrix(got: [[f32; 3]; 3], want: [[f64; 3]; 3], tol: f64) {
    for r in 0..3 {
        for c in 0..3 {
            assert!(
                (got[r][c] as f64 - want[r][c]).abs() <= tol,
                "[{r}][{c}] = {}, want {}\ngot {got:?}",
                got[r][c],
                want[r][c]
            );
        }
    }
}

#[track_caller]
fn assert_point(got: [f64; 3], want: [f64; 3], tol: f64) {
    for i in 0..3 {
        assert!(
            (got[i] - want[i]).abs() <= tol,
            "[{i}] = {}, want {}\ngot {got:?}",
            got[i],
            want[i]
        );
    }
}

/// Right-handed: a quarter turn about +z takes +x to +y, about +x takes +y to +z, about +y
/// takes +z to +x; a negative angle (or a flipped axis) turns the other way.
#[test]
fn rotations_are_right_handed() {
    let z = Affine::rotation([0.0, 0.0, 1.0], FRAC_PI_2);
    assert_matrix(
        z.linear,
        [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        1e-7,
    );
    assert_point(z.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0], 1e-7);
    let x = Affine::rotation([2.0, 0.0, 0.0], FRAC_PI_2);
    assert_point(x.apply([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0], 1e-7);
    let y = Affine::rotation([0.0, 0.5, 0.0], FRAC_PI_2);
    assert_point(y.apply([0.0, 0.0, 1.0]), [1.0, 0.0, 0.0], 1e-7);
    let back = Affine::rotation([0.0, 0.0, 1.0], -FRAC_PI_2);
    assert_point(back.apply([1.0, 0.0, 0.0]), [0.0, -1.0, 0.0], 1e-7);
    let flipped = Affine::rotation([0.0, 0.0, -1.0], FRAC_PI_2);
    assert_point(flipped.apply([1.0, 0.0, 0.0]), [0.0, -1.0, 0.0], 1e-7);
    // A third of a turn about (1, 1, 1) cycles the axes: x → y → z → x.
    let third = Affine::rotation([1.0, 1.0, 1.0], 2.0 * std::f32::consts::FRAC_PI_3);
    assert_matrix(
        third.linear,
        [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        2e-7,
    );
    // A zero axis is the identity.
    assert_eq!(Affine::rotation([0.0; 3], 1.0), Affine::IDENTITY);
}

/// `a.then_apply(b)` applies `b` first: translation ∘ scale scales then translates, scale ∘
/// translation translates then scales; rotation ∘ scale is R·S (columns scaled), not S·R.
#[test]
fn then_apply_applies_the_inner_transform_first() {
    let t = Affine::translation([1.0, 2.0, 3.0]);
    let s = Affine::scale([2.0, 3.0, 4.0]);
    // (2·1 + 1, 3·1 + 2, 4·1 + 3)
    assert_point(
        t.then_apply(&s).apply([1.0, 1.0, 1.0]),
        [3.0, 5.0, 7.0],
        0.0,
    );
    // (2·(1 + 1), 3·(1 + 2), 4·(1 + 3))
    assert_point(
        s.then_apply(&t).apply([1.0, 1.0, 1.0]),
        [4.0, 9.0, 16.0],
        0.0,
    );
    assert_eq!(s.then_apply(&t).translation, [2.0, 6.0, 12.0]);
    let r = Affine::rotation([0.0, 0.0, 1.0], FRAC_PI_2);
    // R·S: x scaled by 2 then turned to +y; S·R: x turned to +y then scaled by 3.
    assert_point(
        r.then_apply(&s).apply([1.0, 0.0, 0.0]),
        [0.0, 2.0, 0.0],
        2e-7,
    );
    assert_point(
        s.then_apply(&r).apply([1.0, 0.0, 0.0]),
        [0.0, 3.0, 0.0],
        2e-7,
    );
    assert_matrix(
        r.then_apply(&s).linear,
        [[0.0, -3.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 4.0]],
        1e-6,
    );
    // Translate then turn: (1, 0, 0) + (1, 2, 3) = (2, 2, 3) ↦ (−2, 2, 3).
    assert_point(
        r.then_apply(&t).apply([1.0, 0.0, 0.0]),
        [-2.0, 2.0, 3.0],
        1e-6,
    );
    // Turn then translate: (1, 0, 0) ↦ (0, 1, 0) + (1, 2, 3).
    assert_point(
        t.then_apply(&r).apply([1.0, 0.0, 0.0]),
        [1.0, 3.0, 3.0],
        1e-6,
    );
}

/// The inverse of hand-invertible linear parts, and `to_local` undoing the translation first.
#[test]
fn the_inverse_is_the_hand_computed_one() {
    let s = Affine::scale([2.0, -4.0, 0.5]);
    assert_eq!(
        s.inverse().unwrap(),
        [[0.5, 0.0, 0.0], [0.0, -0.25, 0.0], [0.0, 0.0, 2.0]]
    );
    // A shear: [[1, 2, 0], [0, 1, 0], [0, 0, 2]]⁻¹ = [[1, −2, 0], [0, 1, 0], [0, 0, 0.5]].
    let shear = Affine {
        linear: [[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]],
        translation: [0.0; 3],
    };
    assert_eq!(
        shear.inverse().unwrap(),
        [[1.0, -2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.5]]
    );
    // Not symmetric, so a transposed inverse fails: [[0, 1, 0], [0, 0, 2], [3, 0, 0]] maps
    // (x, y, z) ↦ (y, 2z, 3x), whose inverse is (u, v, w) ↦ (w/3, u, v/2).
    let cycle = Affine {
        linear: [[0.0, 1.0, 0.0], [0.0, 0.0, 2.0], [3.0, 0.0, 0.0]],
        translation: [1.0, 2.0, 3.0],
    };
    let inv = cycle.inverse().unwrap();
    let want = [[0.0, 0.0, 1.0 / 3.0], [1.0, 0.0, 0.0], [0.0, 0.5, 0.0]];
    for r in 0..3 {
        assert_point(inv[r], want[r], 1e-15);
    }
    // world (5, 8, 12) − t = (4, 6, 9) ↦ (9/3, 4, 6/2) = (3, 4, 3); and back.
    assert_point(
        cycle.to_local([5.0, 8.0, 12.0]).unwrap(),
        [3.0, 4.0, 3.0],
        1e-12,
    );
    assert_point(cycle.apply([3.0, 4.0, 3.0]), [5.0, 8.0, 12.0], 0.0);
    // A rotation's inverse is its transpose: a quarter turn about z inverts to the reverse one.
    let r = Affine::rotation([0.0, 0.0, 1.0], FRAC_PI_2);
    assert_point(r.to_local([0.0, 1.0, 0.0]).unwrap(), [1.0, 0.0, 0.0], 1e-7);
    // Singular and non-finite transforms are refused.
    assert!(Affine::scale([1.0, 0.0, 1.0]).inverse().is_err());
    assert!(Affine::translation([f32::NAN, 0.0, 0.0])
        .to_local([0.0; 3])
        .is_err());
}
