//! `Only`: a tier with some parts of the model left out evaluates every light it compiles
//! exactly as its base tier does (at points, in colour, along rows, in a rig), and refuses each
//! light that needs a part it leaves out, with the error that names the part.

use proptest::prelude::*;
use spotlight::{
    fast::Fast, point_from_f64, precise::Precise, Affine, CompileError, Kernel, Light, Only, Rig,
    SpotLight, Tier,
};
use testkit::strategies::{config, line_near, placed_light_and_point};

/// `light` under `ancestors` in `T` and in `Only<T, PARTS>`, where both compile: the same levels
/// at `point`, in colour and along `row`. A light whose parts are not all in `PARTS` is refused
/// by `Only` with exactly the parts missing.
fn same<T: Tier, const PARTS: u8>(
    light: &SpotLight,
    ancestors: &Affine,
    point: [f64; 3],
    row: (spotlight::Point, spotlight::Point, usize),
) {
    let Ok(full) = Light::<T>::compile_placed(light, ancestors) else {
        return;
    };
    let needs = full.kernel().parts();
    let only = Light::<Only<T, PARTS>>::compile_placed(light, ancestors);
    if needs & !PARTS != 0 {
        assert_eq!(
            only.unwrap_err(),
            CompileError::PartsLeftOut {
                missing: needs & !PARTS
            }
        );
        return;
    }
    let only = only.unwrap();
    assert_eq!(only.kernel(), full.kernel());
    let p = point_from_f64(point);
    assert_eq!(only.at(p).raw(), full.at(p).raw());
    assert_eq!(
        only.color(p).map(|l| l.raw()),
        full.color(p).map(|l| l.raw())
    );
    let (start, step, n) = row;
    let mut a = vec![spotlight::Level::ZERO; n];
    let mut b = vec![spotlight::Level::ZERO; n];
    only.along(start, step, &mut a);
    full.along(start, step, &mut b);
    let a: Vec<u32> = a.iter().map(|l| l.raw()).collect();
    let b: Vec<u32> = b.iter().map(|l| l.raw()).collect();
    assert_eq!(a, b);
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn only_evaluates_as_its_tier(
        ((light, ancestors, point), row) in placed_light_and_point()
            .prop_flat_map(|(l, a, p)| (Just((l, a, p)), line_near(l)))
    ) {
        same::<Fast, 0>(&light, &ancestors, point, row);
        same::<Fast, { Kernel::RAMP }>(&light, &ancestors, point, row);
        same::<Fast, { Kernel::RAMP | Kernel::ATTENUATION }>(&light, &ancestors, point, row);
        same::<Fast, { Kernel::ALL }>(&light, &ancestors, point, row);
        same::<Precise, { Kernel::ATTENUATION | Kernel::LOCAL_FRAME }>(&light, &ancestors, point, row);
        same::<Precise, { Kernel::ALL }>(&light, &ancestors, point, row);
    }
}

#[test]
fn each_part_left_out_is_named() {
    let soft = SpotLight {
        beam_width: 0.3,
        cut_off_angle: 0.6,
        attenuation: [1.0, 0.1, 0.0],
        ..SpotLight::VRML97
    };
    let squash = Affine {
        linear: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]],
        translation: [0.0; 3],
    };
    let error = Light::<Only<Fast, 0>>::compile_placed(&soft, &squash).unwrap_err();
    assert_eq!(
        error,
        CompileError::PartsLeftOut {
            missing: Kernel::ALL
        }
    );
    assert_eq!(
        error.to_string(),
        "the light needs a ramp (beamWidth below cutOffAngle), an attenuation below 1 inside its \
         radius, its local frame (a non-uniform scale), which its tier leaves out; allowed: a \
         tier whose parts include them"
    );
    let error = Light::<Only<Fast, { Kernel::RAMP }>>::compile(&soft).unwrap_err();
    assert_eq!(
        error,
        CompileError::PartsLeftOut {
            missing: Kernel::ATTENUATION
        }
    );
    // The default light needs nothing: a hard cone, not attenuated.
    assert_eq!(
        Light::<Fast>::compile(&SpotLight::VRML97)
            .unwrap()
            .kernel()
            .parts(),
        0
    );
}

#[test]
fn a_rig_of_an_only_tier_refuses_what_it_leaves_out() {
    let soft = SpotLight {
        beam_width: 0.3,
        cut_off_angle: 0.6,
        ..SpotLight::VRML97
    };
    let placed = [
        (SpotLight::VRML97, Affine::IDENTITY),
        (soft, Affine::IDENTITY),
    ];
    let error = Rig::<Only<Fast, 0>, 2>::compile(placed).unwrap_err();
    assert_eq!(
        error,
        spotlight::RigError::Light {
            index: 1,
            error: CompileError::PartsLeftOut {
                missing: Kernel::RAMP
            }
        }
    );
    let rig = Rig::<Only<Fast, { Kernel::RAMP }>, 2>::compile(placed).unwrap();
    let full = Rig::<Fast, 2>::compile(placed).unwrap();
    let p = point_from_f64([0.3, 0.0, 0.0]);
    assert_eq!(
        rig.color(p).map(|l| l.raw()),
        full.color(p).map(|l| l.raw())
    );
}
