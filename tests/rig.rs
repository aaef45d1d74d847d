//! Rigs: a scene's lights summed per channel, saturating, each term within its tier's contract;
//! batches, capacity and re-aiming.

use proptest::prelude::*;
use spotlight::point_on_line;
use spotlight::{fast, point_from_f64, precise, Affine, CompileError, Point, SpotLight, Tier};
use spotlight::{Placed, Rig, RigError};
use spotlight_scene::Scene;

const STAGE: &str = include_str!("../examples/scenes/stage.wrl");

/// Checks the rig's colour at world `p` against the sum of its lights' brackets: each channel
/// within N·q of [Σ lo·c, Σ hi·c], clipped to [0, 1].
fn check<T: Tier, const N: usize>(scene: &Scene<'_, N>, rig: &Rig<T, N>, p: [f64; 3]) {
    let lights = scene.lights().iter().map(|l| (l.light, l.ancestors));
    within_summed::<T>(lights, rig.color(point_from_f64(p)), p);
}

/// Checks `got`, a rig's colour at world `p`, against the sum of the brackets of its
/// `lights` (each as compiled under its ancestors): each channel within N·q of
/// [Σ lo·c, Σ hi·c], clipped to [0, 1].
fn within_summed<T: Tier>(
    lights: impl Iterator<Item = (SpotLight, Affine)>,
    got: [spotlight::Level<T>; 3],
    p: [f64; 3],
) {
    let q = T::CONTRACT.output_step;
    // Centred on `p` itself: δp is the point's rounding (counted once).
    let at = testkit::bracket_centre(p);
    let got = got.map(spotlight::Level::to_f64);
    let (mut lo, mut hi, mut count) = ([0.0; 3], [0.0; 3], 0);
    for (light, ancestors) in lights {
        let b = testkit::bracket_placed(&T::CONTRACT, &light, &ancestors, at);
        for k in 0..3 {
            let c = light.color[k] as f64;
            lo[k] += b.light.lo * c;
            hi[k] += b.light.hi * c;
        }
        count += 1;
    }
    let slack = count as f64 * q;
    for k in 0..3 {
        let (lo, hi) = ((lo[k] - slack).clamp(0.0, 1.0), (hi[k] + slack).min(1.0));
        assert!(
            (lo..=hi).contains(&got[k]),
            "{} channel {k} at {p:?}: {} not in [{lo}, {hi}]",
            T::NAME,
            got[k]
        );
    }
}

fn stage() -> Scene<'static, 8> {
    Scene::load(STAGE).unwrap()
}

#[test]
fn the_stage_floor_is_within_the_summed_contracts() {
    let scene = stage();
    let fast = Rig::<fast::Fast, 8>::compile(scene.lights()).unwrap();
    let precise = Rig::<precise::Precise, 8>::compile(scene.lights()).unwrap();
    for i in -100..=100 {
        for j in -100..=100 {
            let p = [i as f64 * 0.05, j as f64 * 0.05, 0.0];
            check(&scene, &fast, p);
            check(&scene, &precise, p);
        }
    }
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn any_point_near_the_stage_is_within_the_summed_contracts(
        x in -12.0..12.0f64, y in -12.0..12.0f64, z in -2.0..8.0f64,
    ) {
        let scene = stage();
        check(&scene, &Rig::<fast::Fast, 8>::compile(scene.lights()).unwrap(), [x, y, z]);
        check(&scene, &Rig::<precise::Precise, 8>::compile(scene.lights()).unwrap(), [x, y, z]);
    }
}

#[test]
fn channels_saturate_at_full_scale() {
    let text = "#VRML V2.0 utf8\nSpotLight { }\nSpotLight { }\nSpotLight { color 0 0.25 0 }";
    let scene = Scene::<4>::load(text).unwrap();
    let rig = Rig::<fast::Fast, 4>::compile(scene.lights()).unwrap();
    let below = point_from_f64([0.0, 0.0, -1.0]);
    assert_eq!(rig.color(below), [fast::Level::ONE; 3]);
    assert_eq!(rig.color(below).map(|c| c.raw()), [256; 3]);
    let behind = point_from_f64([0.0, 0.0, 1.0]);
    assert_eq!(rig.color(behind), [fast::Level::ZERO; 3]);
    assert_eq!(
        Rig::<precise::Precise, 4>::new().color(below),
        [precise::Level::ZERO; 3]
    );
}

#[test]
fn render_is_color_per_point() {
    let scene = stage();
    let rig = Rig::<fast::Fast, 8>::compile(scene.lights()).unwrap();
    let points: Vec<_> = (0..40)
        .map(|i| point_from_f64([-4.0 + 0.2 * i as f64, 1.0, 0.0]))
        .collect();
    let mut out = vec![[fast::Level::ZERO; 3]; 40];
    rig.render(&points, &mut out);
    for (p, o) in points.iter().zip(&out) {
        assert_eq!(*o, rig.color(*p));
    }
    // A shorter buffer takes as many points as it holds.
    let mut short = [[fast::Level::ONE; 3]; 3];
    rig.render(&points, &mut short);
    assert_eq!(short, [out[0], out[1], out[2]]);
}

/// An LED map as firmware holds one: a serpentine matrix (rows of equally spaced points, every
/// other one reversed), then a strip with a gap, a repeated point and scattered points. `render`
/// lights the rows as rows and gives each point exactly `color`, in both tiers.
#[test]
fn render_is_color_per_point_on_a_serpentine_map() {
    fn check<T: Tier>(scene: &Scene<'_, 8>, points: &[Point]) {
        let rig = Rig::<T, 8>::compile(scene.lights()).unwrap();
        let mut out = vec![[spotlight::Level::<T>::ZERO; 3]; points.len()];
        rig.render(points, &mut out);
        for (i, (p, o)) in points.iter().zip(&out).enumerate() {
            assert_eq!(*o, rig.color(*p), "point {i}");
        }
    }
    let mut points = Vec::new();
    for row in 0..24 {
        for column in 0..40 {
            let c = if row % 2 == 0 { column } else { 39 - column };
            points.push(point_from_f64([
                -6.0 + 0.3 * c as f64,
                -4.0 + 0.35 * row as f64,
                0.0,
            ]));
        }
    }
    for t in 0..30 {
        let x = if t < 12 { t as f64 } else { t as f64 + 3.0 };
        points.push(point_from_f64([-3.0 + 0.25 * x, 1.5, 0.2]));
    }
    points.push(points[points.len() - 1]);
    for k in 0..20u32 {
        let h = k.wrapping_mul(2654435761);
        points.push(point_from_f64([
            (h % 1000) as f64 / 100.0 - 5.0,
            (h / 1000 % 1000) as f64 / 100.0 - 5.0,
            (h / 1_000_000 % 100) as f64 / 50.0,
        ]));
    }
    let scene = stage();
    check::<fast::Fast>(&scene, &points);
    check::<precise::Precise>(&scene, &points);
}

/// Rows of the stage floor (the stepped path), a row through a light's apex, a row that leaves
/// the point format and one with steps of a world unit (both point by point): `render_line` is
/// within the summed contracts at each point, in both tiers.
#[test]
fn render_line_is_within_the_summed_contracts() {
    fn check<T: Tier>(
        scene: &Scene<'_, 8>,
        rig: &Rig<T, 8>,
        start: [f64; 3],
        step: [f64; 3],
        n: usize,
    ) {
        let (start, step) = (point_from_f64(start), point_from_f64(step));
        let mut out = vec![[spotlight::Level::<T>::ZERO; 3]; n];
        rig.render_line(start, step, &mut out);
        for (t, o) in out.iter().enumerate() {
            let p = spotlight::point_to_f64(point_on_line(start, step, t));
            within_summed::<T>(scene.lights().iter().map(|l| (l.light, l.ancestors)), *o, p);
        }
    }
    fn all<T: Tier>(scene: &Scene<'_, 8>) {
        let rig = Rig::<T, 8>::compile(scene.lights()).unwrap();
        let apex = scene.lights()[0].world_location();
        for y in -20..20 {
            check(
                scene,
                &rig,
                [-6.0, 0.3 * y as f64, 0.0],
                [0.05, 0.0, 0.0],
                240,
            );
        }
        check(
            scene,
            &rig,
            [apex[0] - 1.0, apex[1], apex[2]],
            [0.01, 0.0, 0.0],
            200,
        );
        check(scene, &rig, [32000.0, 0.0, 0.0], [100.0, 0.0, 0.0], 20);
        check(scene, &rig, [-6.0, 0.0, 0.0], [1.0, 0.0, 0.0], 13);
        check(scene, &rig, [0.0; 3], [0.1; 3], 0);
    }
    let scene = stage();
    all::<fast::Fast>(&scene);
    all::<precise::Precise>(&scene);
}

/// Scene (e): the panel's points are its rows' points, its rows run diagonally (no step
/// component and no normal component is zero), and the rig of (d) lights each row by
/// `render_line` within the summed contracts, in both tiers.
#[test]
fn the_tilted_panel_is_lit_by_rows_as_by_points() {
    use testkit::scenes::{rig, PANEL, PANEL_SIDE, PANEL_STARTS, PANEL_STEP};
    for (r, start) in PANEL_STARTS.iter().enumerate() {
        for k in 0..PANEL_SIDE {
            assert_eq!(
                PANEL[r * PANEL_SIDE + k],
                point_on_line(*start, PANEL_STEP, k)
            );
        }
    }
    let step = spotlight::point_to_f64(PANEL_STEP);
    let across: [f64; 3] = std::array::from_fn(|i| {
        spotlight::point_to_f64(PANEL_STARTS[1])[i] - spotlight::point_to_f64(PANEL_STARTS[0])[i]
    });
    let normal = [
        step[1] * across[2] - step[2] * across[1],
        step[2] * across[0] - step[0] * across[2],
        step[0] * across[1] - step[1] * across[0],
    ];
    assert!(
        step.iter().chain(&normal).all(|c| c.abs() > 0.01),
        "{step:?} {normal:?}"
    );
    fn rows<T: Tier>() {
        let mut lit = Rig::<T, 8>::new();
        for (light, ancestors) in rig() {
            assert!(lit
                .push(spotlight::Light::compile_placed(&light, &ancestors).unwrap())
                .is_ok());
        }
        let mut any = false;
        for (r, start) in PANEL_STARTS.iter().enumerate() {
            let mut out = [[spotlight::Level::<T>::ZERO; 3]; PANEL_SIDE];
            lit.render_line(*start, PANEL_STEP, &mut out);
            for (k, o) in out.iter().enumerate() {
                let p = spotlight::point_to_f64(PANEL[r * PANEL_SIDE + k]);
                within_summed::<T>(rig().into_iter(), *o, p);
                any |= o.iter().any(|c| *c > spotlight::Level::ZERO);
            }
        }
        assert!(any, "{}: the rig lights none of the panel", T::NAME);
    }
    rows::<fast::Fast>();
    rows::<precise::Precise>();
}

#[test]
fn re_aiming_one_light_is_compiling_the_re_aimed_scene() {
    let scene = stage();
    let mut rig = Rig::<fast::Fast, 8>::compile(scene.lights()).unwrap();
    let follow = scene
        .lights()
        .iter()
        .position(|l| l.name == Some("Follow"))
        .unwrap();
    rig.light_mut(follow)
        .unwrap()
        .set_direction([0.2, 0.1, -1.0])
        .unwrap();
    rig.light_mut(follow)
        .unwrap()
        .set_location([0.0, 0.5, 0.0])
        .unwrap();
    let moved_text = STAGE.replace(
        "beamWidth 0.08 cutOffAngle 0.16",
        "beamWidth 0.08 cutOffAngle 0.16 direction 0.2 0.1 -1 location 0 0.5 0",
    );
    let moved =
        Rig::<fast::Fast, 8>::compile(Scene::<8>::load(&moved_text).unwrap().lights()).unwrap();
    assert_eq!(rig, moved);
    assert!(rig.light_mut(8).is_none());
}

#[test]
fn a_light_that_does_not_compile_is_named_by_its_index() {
    let text = "#VRML V2.0 utf8\nSpotLight { }\nTransform { scale 1 0 1 children SpotLight { } }";
    let scene = Scene::<4>::load(text).unwrap();
    let e = Rig::<fast::Fast, 4>::compile(scene.lights()).unwrap_err();
    assert!(
        matches!(
            e,
            RigError::Light {
                index: 1,
                error: CompileError::Transform(_),
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().starts_with("light 1: "), "{e}");
}

#[test]
fn more_lights_than_the_rig_holds_are_an_error() {
    let text = "#VRML V2.0 utf8\nSpotLight { }\nSpotLight { }\nSpotLight { }";
    let scene = Scene::<4>::load(text).unwrap();
    let e = Rig::<fast::Fast, 2>::compile(scene.lights()).unwrap_err();
    assert_eq!(e, RigError::Full { capacity: 2 });
    assert_eq!(e.to_string(), "more lights than the rig holds (at most 2)");
    // A scene's lights, or any placed lights: here pairs of a light and its transform.
    let pairs = scene.lights().iter().map(|p| (p.light, p.ancestors));
    let rig = Rig::<fast::Fast, 4>::compile(pairs).unwrap();
    assert_eq!(rig, Rig::<fast::Fast, 4>::compile(scene.lights()).unwrap());
}

#[test]
fn push_refuses_beyond_the_capacity() {
    let light = fast::Light::compile(&spotlight::SpotLight::VRML97).unwrap();
    let mut rig = Rig::<fast::Fast, 1>::new();
    assert!(rig.push(light).is_ok());
    assert_eq!(rig.push(light), Err(light));
    assert_eq!(rig.lights().len(), 1);
}
