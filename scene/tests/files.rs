//! Whole scene files, small and hand-written, loaded through the public scene API: transforms,
//! unknown fields, DEF/USE, PROTO, EXTERNPROTO, Inline, X3D versions and errors.
//!
//! Every expected world placement is computed independently of the crate's `Affine`: by the
//! f64 4×4 matrices of the `oracle` module (`support/oracle.rs`) (Rodrigues' formula written out from the
//! cross-product matrix, ISO/IEC 14772-1 §6.52 for the Transform), or by hand.
#![allow(clippy::approx_constant)] // the spec's literal angles

use spotlight::SpotLight;
use spotlight_scene::{
    Options, PlacedLight, Scene, SceneError, SceneErrorKind, Source, StepKind, Version,
    WarningKind, Workspace,
};

mod support;
use oracle::{Tf, TF};
use support::{assert_oracle, assert_placed, close, load, load_files, oracle, position_of, Files};

// ---------------------------------------------------------------------------------------------
// Helpers

/// The error of loading `text` leniently.
fn error(text: &str) -> SceneError {
    match Scene::<16, 16>::load(text) {
        Ok(scene) => panic!("loaded {} lights from\n{text}", scene.lights().len()),
        Err(e) => e,
    }
}

/// `(line, column)` of an error.
fn where_(e: &SceneError) -> (u32, u32) {
    (e.line(), e.column())
}

fn radii(scene: &Scene<'_, 16, 16>) -> Vec<f32> {
    scene.lights().iter().map(|l| l.light.radius).collect()
}

fn steps(light: &PlacedLight) -> Vec<(StepKind, String)> {
    light
        .chain
        .steps()
        .iter()
        .map(|s| (s.kind, s.name.to_string()))
        .collect()
}

// ---------------------------------------------------------------------------------------------
// The oracle itself

/// The oracle agrees with hand-computed values: a quarter turn about z maps x to y, about x maps
/// y to z; the centre is a fixed point of the rotation; scaleOrientation scales along its axes.
#[test]
fn the_oracle_agrees_with_hand_computed_values() {
    let q = std::f64::consts::FRAC_PI_2;
    let z = oracle::rotate([0.0, 0.0, 1.0, q]);
    assert!(close(oracle::point(&z, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
    let x = oracle::rotate([1.0, 0.0, 0.0, q]);
    assert!(close(oracle::point(&x, [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]));
    let centred = Tf {
        rotation: [0.3, 0.4, 0.5, 1.1],
        center: [1.0, 2.0, 3.0],
        ..TF
    };
    assert!(close(
        oracle::point(&centred.matrix(), [1.0, 2.0, 3.0]),
        [1.0, 2.0, 3.0]
    ));
    // Scale 2 along (1, 1, 0)/√2: (1, 0, 0) = ((1,1)+(1,−1))/2 ↦ (2·(1,1)+(1,−1))/2 = (1.5, 0.5).
    let diagonal = Tf {
        scale: [2.0, 1.0, 1.0],
        scale_orientation: [0.0, 0.0, 1.0, std::f64::consts::FRAC_PI_4],
        ..TF
    };
    assert!(close(
        oracle::point(&diagonal.matrix(), [1.0, 0.0, 0.0]),
        [1.5, 0.5, 0.0]
    ));
}

// ---------------------------------------------------------------------------------------------
// 1. Transforms

/// One Transform with every field (translation, rotation, scale, scaleOrientation, center) is
/// T · C · R · SR · S · SR⁻¹ · C⁻¹, for both the light's location and its direction; and a
/// hand-computed quarter turn about a centre.
#[test]
fn one_transform_with_every_field_composes_in_the_spec_order() {
    let text = "#VRML V2.0 utf8
        Transform {
            translation 1 2 3
            rotation 0.6 0 0.8 0.7
            scale 2 0.5 3
            scaleOrientation 0.48 0.6 0.64 0.4
            center 0.5 -1 2
            children SpotLight { location 1 -2 0.5 direction 0.3 -1 0.2 }
        }
        Transform { translation 1 0 0 rotation 0 0 1 1.5707963 center 0 1 0
            children SpotLight { location 1 1 0 direction 1 0 0 } }";
    let scene = load(text);
    assert_eq!(scene.lights().len(), 2);
    let m = Tf {
        translation: [1.0, 2.0, 3.0],
        rotation: [0.6, 0.0, 0.8, 0.7],
        scale: [2.0, 0.5, 3.0],
        scale_orientation: [0.48, 0.6, 0.64, 0.4],
        center: [0.5, -1.0, 2.0],
    }
    .matrix();
    assert_oracle(&scene.lights()[0], &m, [1.0, -2.0, 0.5], [0.3, -1.0, 0.2]);
    // (1,1,0) − centre (0,1,0) = (1,0,0) ↦ (0,1,0), + centre = (0,2,0), + translation = (1,2,0).
    assert_placed(&scene.lights()[1], [1.0, 2.0, 0.0], [0.0, 1.0, 0.0]);
}

/// Nested Transforms multiply parent · child, at every depth, and sibling lights get only their
/// own ancestors.
#[test]
fn nested_transforms_compose_parent_times_child() {
    let text = "#VRML V2.0 utf8
        Transform { translation 0 0 -4 rotation 0 0 1 0.5 scale 1.5 1.5 1.5 children [
            Transform { center 1 1 0 rotation 1 0 0 1.2 scale 1 2 1 scaleOrientation 0 1 0 0.3
                        translation 2 0 0 children [
                SpotLight { location 0 1 0 direction 0 0 -1 }
                Transform { translation -1 -1 -1 scale 0.5 4 2
                    children SpotLight { location 1 1 1 direction 1 1 1 } }
            ] }
            SpotLight { location 1 0 0 direction 1 0 0 }
        ] }";
    let scene = load(text);
    assert_eq!(scene.lights().len(), 3);
    let outer = Tf {
        translation: [0.0, 0.0, -4.0],
        rotation: [0.0, 0.0, 1.0, 0.5],
        scale: [1.5; 3],
        ..TF
    }
    .matrix();
    let middle = Tf {
        center: [1.0, 1.0, 0.0],
        rotation: [1.0, 0.0, 0.0, 1.2],
        scale: [1.0, 2.0, 1.0],
        scale_orientation: [0.0, 1.0, 0.0, 0.3],
        translation: [2.0, 0.0, 0.0],
    }
    .matrix();
    let inner = Tf {
        translation: [-1.0, -1.0, -1.0],
        scale: [0.5, 4.0, 2.0],
        ..TF
    }
    .matrix();
    let lights = scene.lights();
    assert_oracle(
        &lights[0],
        &oracle::mul(&outer, &middle),
        [0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0],
    );
    let all = oracle::product(&[outer, middle, inner]);
    assert_oracle(&lights[1], &all, [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]);
    assert_oracle(&lights[2], &outer, [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
}

/// A negative scale is a reflection: scale −1 1 1 mirrors x of both location and direction; a
/// reflection combined with rotation and scaleOrientation matches the oracle.
#[test]
fn a_negative_scale_reflects() {
    let text = "#VRML V2.0 utf8
        Transform { translation 0 1 0 scale -1 1 1
            children SpotLight { location 2 0 3 direction 1 0 -1 } }
        Transform { rotation 0 1 0 0.9 scale 1 -2 1 scaleOrientation 1 0 0 0.3
            children SpotLight { location 1 2 3 direction 0 1 1 } }";
    let scene = load(text);
    assert_eq!(scene.lights().len(), 2);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_placed(&scene.lights()[0], [-2.0, 1.0, 3.0], [-h, 0.0, -h]);
    let m = Tf {
        rotation: [0.0, 1.0, 0.0, 0.9],
        scale: [1.0, -2.0, 1.0],
        scale_orientation: [1.0, 0.0, 0.0, 0.3],
        ..TF
    }
    .matrix();
    assert_oracle(&scene.lights()[1], &m, [1.0, 2.0, 3.0], [0.0, 1.0, 1.0]);
}

// ---------------------------------------------------------------------------------------------
// 2. Unknown fields

const SHADOWED: &str = "#VRML V2.0 utf8
SpotLight {
  location 1 2 3
  defaultShadowMap NULL
  projectionNear 0.1
  radius 5
  projectionFar 10
  projectionAngle 0.5
  up 0 1 0
  effects []
  shadows TRUE
  cutOffAngle 0.5
}
";

const SHADOW_FIELDS: [&str; 7] = [
    "defaultShadowMap",
    "projectionNear",
    "projectionFar",
    "projectionAngle",
    "up",
    "effects",
    "shadows",
];

/// Leniently, a VRML97 SpotLight with X3D/extension fields (shadow maps, projection, `up`,
/// `effects`, `shadows`) is placed with its other fields as written, and each unknown field
/// gives exactly one UnknownField warning at the field name's line:column.
#[test]
fn unknown_spot_light_fields_are_warnings_when_lenient() {
    let scene = load(SHADOWED);
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(
        scene.lights()[0].light,
        SpotLight {
            location: [1.0, 2.0, 3.0],
            radius: 5.0,
            cut_off_angle: 0.5,
            ..SpotLight::VRML97
        }
    );
    let warnings = scene.warnings().kept();
    assert_eq!(
        scene.warnings().total(),
        SHADOW_FIELDS.len(),
        "{warnings:?}"
    );
    for (w, field) in warnings.iter().zip(SHADOW_FIELDS) {
        assert_eq!(
            w.kind,
            WarningKind::UnknownField {
                node: "SpotLight",
                field
            }
        );
        // Each field is written on its own line after two spaces.
        let (line, _) = position_of(SHADOWED, &format!("  {field} "));
        assert_eq!(w.at.line_column(), (line, 3), "{field}");
    }
}

/// Strictly, the first unknown field is an UnknownField error at its line:column, with no
/// suggestion (it is no near miss of a SpotLight field).
#[test]
fn unknown_spot_light_fields_are_errors_when_strict() {
    let e = load_files(SHADOWED, &mut Files::default(), true).unwrap_err();
    assert_eq!(where_(&e), (4, 3), "{e}");
    assert_eq!(e.kind(), SceneErrorKind::UnknownField, "{e}");
    assert_eq!(
        e.to_string(),
        "main.wrl:4:3: SpotLight has no field `defaultShadowMap`"
    );
    // And the lenient load of the same text through load_with agrees with Scene::load.
    let lenient = load_files(SHADOWED, &mut Files::default(), false).unwrap();
    assert_eq!(lenient.lights().len(), 1);
}

/// Near misses of SpotLight fields (wrong case) are errors in both modes, naming the field meant.
#[test]
fn near_misses_are_errors_with_a_suggestion_in_both_modes() {
    for (written, meant) in [
        ("cutoffAngle 0.5", "cutOffAngle"),
        ("beamwidth 0.5", "beamWidth"),
        ("Location 1 2 3", "location"),
    ] {
        let text = format!("#VRML V2.0 utf8\nSpotLight {{ radius 2 {written} }}\n");
        for strict in [false, true] {
            let e = load_files(&text, &mut Files::default(), strict).unwrap_err();
            assert_eq!(where_(&e), (2, 22), "{written}, strict {strict}: {e}");
            assert_eq!(e.kind(), SceneErrorKind::UnknownField, "{e}");
            let field = written.split(' ').next().unwrap();
            assert_eq!(
                e.to_string(),
                format!("main.wrl:2:22: SpotLight has no field `{field}`; did you mean `{meant}`?"),
                "strict {strict}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 3. DEF / USE

/// A SpotLight DEF'd inside a Shape's Appearance (which the loader does not descend into for
/// placement) is not placed there, but a later USE under a Transform places it under that
/// Transform.
#[test]
fn a_light_defined_in_a_skipped_node_is_placed_by_its_use() {
    let scene = load(
        "#VRML V2.0 utf8
        Shape { appearance Appearance { material DEF Lamp SpotLight { location 0 0 1 radius 7 } } }
        Transform { translation 1 2 3 children USE Lamp }",
    );
    assert_eq!(radii(&scene), [7.0]);
    assert_eq!(scene.lights()[0].name, Some("Lamp"));
    assert_placed(&scene.lights()[0], [1.0, 2.0, 4.0], [0.0, 0.0, -1.0]);
    assert_eq!(
        steps(&scene.lights()[0]),
        [(StepKind::Use, "Lamp".to_string())]
    );
}

/// A later DEF of the same name, even inside a skipped node, shadows the earlier DEF for every
/// later USE (VRML97 §4.6.2: USE refers to the most recent DEF).
#[test]
fn a_redefinition_inside_a_skipped_node_shadows_the_older_one() {
    let scene = load(
        "#VRML V2.0 utf8
        DEF L SpotLight { radius 1 }
        Shape { appearance Appearance { material DEF L SpotLight { radius 2 } } }
        Transform { translation 0 0 1 children USE L }",
    );
    assert_eq!(radii(&scene), [1.0, 2.0]);
    assert_placed(&scene.lights()[1], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
}

/// A grouping node DEF'd as an unchosen Switch choice is not placed there, but its USE elsewhere
/// places its light under the USE's ancestors and its own Transform.
#[test]
fn a_group_defined_in_an_unchosen_choice_is_placed_by_its_use() {
    let scene = load(
        "#VRML V2.0 utf8
        Switch { whichChoice 0 choice [
            Group { }
            DEF Rig Transform { translation 1 0 0 children SpotLight { radius 3 } }
        ] }
        Transform { translation 0 5 0 children USE Rig }",
    );
    assert_eq!(radii(&scene), [3.0]);
    assert_placed(&scene.lights()[0], [1.0, 5.0, 0.0], [0.0, 0.0, -1.0]);
}

/// `USE` of a name no earlier DEF defines is an UndefinedName error at the name.
#[test]
fn use_of_an_undefined_name_is_an_error() {
    let e = error("#VRML V2.0 utf8\nTransform { children USE Nowhere }\n");
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName, "{e}");
    assert_eq!(
        e.to_string(),
        "2:26: USE of `Nowhere`, which no earlier DEF defines"
    );
}

// ---------------------------------------------------------------------------------------------
// 4. PROTO

const LAMP: &str = "PROTO Lamp [ field SFVec3f at 0 0 0  field SFFloat cut 0.5 ] {
    Transform { translation IS at children SpotLight { cutOffAngle IS cut } }
}
";

/// A PROTO instance places its body's light by the IS-connected fields: the instance's value
/// where given, the declaration's default where not; the chain names the PROTO and where the
/// instance is written.
#[test]
fn proto_instances_take_their_fields_or_the_defaults() {
    let text =
        format!("#VRML V2.0 utf8\n{LAMP}Lamp {{ at 1 2 3 }}\nLamp {{ at 4 5 6 cut 0.25 }}\n");
    let scene = load(&text);
    let lights = scene.lights();
    assert_eq!(lights.len(), 2);
    assert_placed(&lights[0], [1.0, 2.0, 3.0], [0.0, 0.0, -1.0]);
    assert_eq!(lights[0].light.cut_off_angle, 0.5);
    assert_placed(&lights[1], [4.0, 5.0, 6.0], [0.0, 0.0, -1.0]);
    assert_eq!(lights[1].light.cut_off_angle, 0.25);
    for (light, instance) in lights.iter().zip(["Lamp { at 1", "Lamp { at 4"]) {
        let chain = light.chain.steps();
        assert_eq!(chain.len(), 1, "{}", light.chain);
        assert_eq!((chain[0].kind, chain[0].name), (StepKind::Proto, "Lamp"));
        assert_eq!(chain[0].at.line_column(), position_of(&text, instance));
        assert_eq!(light.origin.line_column(), position_of(&text, "SpotLight"));
    }
}

/// A PROTO whose body instances another PROTO passes an IS field through (`at IS p`), with the
/// outer default when the outer instance omits it; the chain lists both, outermost first.
#[test]
fn nested_protos_pass_is_fields_through() {
    let text = format!(
        "#VRML V2.0 utf8\n{LAMP}
        PROTO Outer [ field SFVec3f p 0 0 0 ] {{ Lamp {{ at IS p }} }}
        Transform {{ translation 10 0 0 children Outer {{ p 1 2 3 }} }}
        Outer {{ }}\n"
    );
    let scene = load(&text);
    let lights = scene.lights();
    assert_eq!(lights.len(), 2);
    assert_placed(&lights[0], [11.0, 2.0, 3.0], [0.0, 0.0, -1.0]);
    assert_placed(&lights[1], [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for light in lights {
        assert_eq!(light.light.cut_off_angle, 0.5);
        assert_eq!(
            steps(light),
            [
                (StepKind::Proto, "Outer".to_string()),
                (StepKind::Proto, "Lamp".to_string())
            ]
        );
    }
}

/// An MFNode field connected by IS to a Transform's children places the nodes the instance
/// gives under the body's Transform; its empty default places nothing.
#[test]
fn an_mfnode_field_places_the_instances_nodes_in_the_body() {
    let scene = load(
        "#VRML V2.0 utf8
        PROTO Holder [ field MFNode kids [] ] { Transform { translation 0 1 0 children IS kids } }
        Holder { kids [ SpotLight { location 1 0 0 } ] }
        Holder { }",
    );
    assert_eq!(scene.lights().len(), 1);
    assert_placed(&scene.lights()[0], [1.0, 1.0, 0.0], [0.0, 0.0, -1.0]);
    assert_eq!(
        steps(&scene.lights()[0]),
        [(StepKind::Proto, "Holder".to_string())]
    );
}

/// DEF names in a PROTO body are local to it: a body's `DEF A` neither clashes with nor replaces
/// the top-level `DEF A`, a USE inside the body sees the body's A, and a top-level USE after the
/// instance still refers to the top-level A.
#[test]
fn def_names_in_a_proto_body_are_local() {
    let scene = load(
        "#VRML V2.0 utf8
        DEF A SpotLight { radius 1 }
        PROTO P [ ] { Group { children [ DEF A SpotLight { radius 2 } USE A ] } }
        P { }
        Transform { translation 0 0 1 children USE A }",
    );
    assert_eq!(radii(&scene), [1.0, 2.0, 2.0, 1.0]);
    assert_placed(&scene.lights()[3], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
}

/// Only a PROTO body's first node is the instance (§4.8.3): a second SpotLight in the body is
/// not placed.
#[test]
fn only_the_first_node_of_a_proto_body_is_placed() {
    let scene = load(
        "#VRML V2.0 utf8
        PROTO Two [ ] { SpotLight { radius 1 } SpotLight { radius 2 } }
        Two { }",
    );
    assert_eq!(radii(&scene), [1.0]);
}

// ---------------------------------------------------------------------------------------------
// 5. EXTERNPROTO and Inline

const LIB: &str = "#VRML V2.0 utf8
PROTO Lamp [ field SFVec3f at 0 0 0 ] {
    Transform { translation IS at children SpotLight { radius 4 } }
}
";

/// An EXTERNPROTO `"lib.wrl#Lamp"` is the PROTO Lamp of lib.wrl (the resolver asked for the url
/// without its fragment): instances take their fields or lib.wrl's defaults, their light is
/// written in lib.wrl, and the chain names the PROTO.
#[test]
fn an_externproto_instances_the_proto_of_the_resolved_file() {
    let main = "#VRML V2.0 utf8
        EXTERNPROTO Lamp [ field SFVec3f at ] \"lib.wrl#Lamp\"
        Lamp { at 1 2 3 }
        Lamp { }";
    let mut files = Files::new(&[("lib.wrl", LIB)]);
    let scene = load_files(main, &mut files, false).unwrap();
    assert_eq!(
        files
            .asked
            .iter()
            .map(|(_, u)| u.as_str())
            .collect::<Vec<_>>(),
        ["lib.wrl"]
    );
    assert_eq!(radii(&scene), [4.0, 4.0]);
    assert_placed(&scene.lights()[0], [1.0, 2.0, 3.0], [0.0, 0.0, -1.0]);
    assert_placed(&scene.lights()[1], [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for light in scene.lights() {
        assert_eq!(light.origin.file, "lib.wrl");
        assert_eq!(steps(light), [(StepKind::Proto, "Lamp".to_string())]);
    }
    assert!(
        scene.warnings().kept().is_empty(),
        "{:?}",
        scene.warnings().kept()
    );
}

/// An Inline's url list is tried in order and the first resolvable entry wins, silently; an
/// Inline under a DEF'd Transform USEd three times places its light four times, each chain
/// naming the USE (if any) and the Inline.
#[test]
fn an_inline_under_a_used_transform_is_placed_at_every_use() {
    let main = "#VRML V2.0 utf8
        DEF Stage Transform { translation 1 0 0
            children Inline { url [ \"missing.wrl\" \"fixture.wrl\" ] } }
        Transform { translation 0 10 0 children USE Stage }
        Transform { translation 0 20 0 children USE Stage }
        Transform { translation 0 30 0 children USE Stage }";
    let fixture = "#VRML V2.0 utf8\nSpotLight { location 0 0 1 }\n";
    let mut files = Files::new(&[("fixture.wrl", fixture)]);
    let scene = load_files(main, &mut files, false).unwrap();
    let asked: Vec<_> = files.asked.iter().map(|(_, u)| u.as_str()).collect();
    assert_eq!(&asked[..2], ["missing.wrl", "fixture.wrl"]);
    assert!(
        scene.warnings().kept().is_empty(),
        "{:?}",
        scene.warnings().kept()
    );
    let lights = scene.lights();
    assert_eq!(lights.len(), 4);
    let inline = (StepKind::Inline, "fixture.wrl".to_string());
    let used = (StepKind::Use, "Stage".to_string());
    for (i, light) in lights.iter().enumerate() {
        assert_placed(light, [1.0, 10.0 * i as f64, 1.0], [0.0, 0.0, -1.0]);
        assert_eq!(light.origin.file, "fixture.wrl");
        assert_eq!(light.origin.line_column(), (2, 1));
        if i == 0 {
            assert_eq!(steps(light), std::slice::from_ref(&inline));
        } else {
            assert_eq!(steps(light), [used.clone(), inline.clone()]);
        }
    }
}

/// An Inline whose urls resolve to nothing is an Unresolved warning naming its (first) url, and
/// places no light.
#[test]
fn an_unresolved_inline_is_a_warning() {
    let main = "#VRML V2.0 utf8\nTransform { children Inline { url \"nowhere.wrl\" } }\n";
    let scene = load_files(main, &mut Files::default(), false).unwrap();
    assert_eq!(scene.lights().len(), 0);
    let kinds: Vec<_> = scene.warnings().kept().iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::Unresolved { url: "nowhere.wrl" }]);
    assert_eq!(scene.warnings().kept()[0].at.file, "main.wrl");
}

/// An Inline cycle (a.wrl inlines b.wrl, which inlines a.wrl) terminates: the inner Inline of
/// a.wrl is an Cycle warning and each file's own light is placed once.
#[test]
fn an_inline_cycle_terminates_with_a_warning() {
    let a = "#VRML V2.0 utf8\nInline { url \"b.wrl\" }\nSpotLight { radius 1 }\n";
    let b = "#VRML V2.0 utf8\nInline { url \"a.wrl\" }\nSpotLight { radius 2 }\n";
    let mut files = Files::new(&[("a.wrl", a), ("b.wrl", b)]);
    let scene = Scene::<16, 16>::load_with(
        Source {
            name: "a.wrl",
            bytes: a.as_bytes(),
        },
        Options::new(),
        &mut files,
        &mut Workspace::<64, 64>::new(),
    )
    .unwrap();
    assert_eq!(radii(&scene), [2.0, 1.0]);
    let kinds: Vec<_> = scene.warnings().kept().iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::Cycle { url: "a.wrl" }]);
    assert_eq!(scene.warnings().kept()[0].at.file, "b.wrl");
}

/// The inlined file's own header decides its lights' defaults: a VRML97 file inlined into an
/// X3D 3.3 file keeps VRML97's beamWidth π/2 and cutOffAngle π/4, while the X3D file's own
/// SpotLight gets 3.3's swapped defaults.
#[test]
fn an_inlined_file_keeps_its_own_version_defaults() {
    let main = "#X3D V3.3 utf8\nInline { url \"old.wrl\" }\nSpotLight { }\n";
    let old = "#VRML V2.0 utf8\nSpotLight { }\n";
    let mut files = Files::new(&[("old.wrl", old)]);
    let scene = load_files(main, &mut files, false).unwrap();
    assert_eq!(scene.version(), Version::X3d3 { minor: 3 });
    assert_eq!(scene.lights().len(), 2);
    assert_eq!(scene.lights()[0].light, SpotLight::VRML97);
    let x3d = &scene.lights()[1].light;
    assert_eq!((x3d.beam_width, x3d.cut_off_angle), (0.785398, 1.570796));
}

/// DEF names inside an inlined file are not visible outside it (§4.6.2), nor the including
/// file's names inside it: either USE is UndefinedName.
#[test]
fn def_names_do_not_cross_an_inline() {
    let main = "#VRML V2.0 utf8\nInline { url \"lib.wrl\" }\nTransform { children USE Inner }\n";
    let lib = "#VRML V2.0 utf8\nDEF Inner SpotLight { }\n";
    let mut files = Files::new(&[("lib.wrl", lib)]);
    let e = load_files(main, &mut files, false).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName, "{e}");
    assert_eq!(
        e.to_string(),
        "main.wrl:3:26: USE of `Inner`, which no earlier DEF defines"
    );

    let main = "#VRML V2.0 utf8\nDEF Outer SpotLight { }\nInline { url \"user.wrl\" }\n";
    let user = "#VRML V2.0 utf8\nTransform { children USE Outer }\n";
    let mut files = Files::new(&[("user.wrl", user)]);
    let e = load_files(main, &mut files, true).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName, "{e}");
    assert_eq!(
        e.to_string(),
        "user.wrl:2:26: USE of `Outer`, which no earlier DEF defines"
    );
    // Leniently, the included file is skipped as unreadable, as browsers skip a broken Inline.
    let mut files = Files::new(&[("user.wrl", user)]);
    let scene = load_files(main, &mut files, false).unwrap();
    assert_eq!(scene.lights().len(), 1);
    match scene.warnings().kept()[0].kind {
        WarningKind::Unreadable { url, error } => {
            assert_eq!(url, "user.wrl");
            assert_eq!(error.kind(), SceneErrorKind::UndefinedName, "{error}");
            assert_eq!(
                (error.file(), error.line(), error.column()),
                ("user.wrl", 2, 26)
            );
        }
        other => panic!("{other:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// 6. X3D versions

/// Each X3D version's header gives its version and SpotLight defaults: 3.0–3.2 VRML97's hard
/// cone (beamWidth π/2, cutOffAngle π/4), 3.3 swapped (π/4, π/2), 4.0 beamWidth 3π/16.
#[test]
fn each_x3d_version_has_its_defaults() {
    let cases = [
        (
            "#X3D V3.0 utf8",
            Version::X3d3 { minor: 0 },
            1.570796,
            0.785398,
        ),
        (
            "#X3D V3.1 utf8",
            Version::X3d3 { minor: 1 },
            1.570796,
            0.785398,
        ),
        (
            "#X3D V3.2 utf8",
            Version::X3d3 { minor: 2 },
            1.570796,
            0.785398,
        ),
        (
            "#X3D V3.3 utf8",
            Version::X3d3 { minor: 3 },
            0.785398,
            1.570796,
        ),
        (
            "#X3D V4.0 utf8",
            Version::X3d4 { minor: 0 },
            0.589049,
            1.570796,
        ),
    ];
    for (header, version, beam, cut) in cases {
        let text = format!("{header}\nSpotLight {{ }}\n");
        let scene = load(&text);
        assert_eq!(scene.version(), version, "{header}");
        let light = &scene.lights()[0].light;
        assert!(
            (light.beam_width as f64 - beam).abs() < 1e-6,
            "{header}: {light:?}"
        );
        assert!(
            (light.cut_off_angle as f64 - cut).abs() < 1e-6,
            "{header}: {light:?}"
        );
    }
}

/// X3D's IMPORT and EXPORT statements are accepted with and without AS.
#[test]
fn import_and_export_with_and_without_as() {
    let scene = load(
        "#X3D V3.3 utf8
        DEF Spot SpotLight { }
        IMPORT inline.name
        IMPORT inline.other AS Local
        EXPORT Spot
        EXPORT Spot AS Exported
        SpotLight { radius 2 }",
    );
    assert_eq!(radii(&scene), [100.0, 2.0]);
}

// ---------------------------------------------------------------------------------------------
// 7. Errors

/// An error's message is one line even when its excerpt is a string token spanning lines.
#[test]
fn errors_are_one_line() {
    for body in [
        "SpotLight { radius \"five\nmetres\" }",
        "SpotLight { on \"yes\r\nno\" }",
        "Group { children \"a\nb\" }",
        "Group { children [ \"a\nb\" ] }",
        "DEF \"x\ny\" Group { }",
    ] {
        let e = error(&format!("#VRML V2.0 utf8\n{body}\n"));
        let message = e.to_string();
        assert!(
            !message.contains('\n') && !message.contains('\r'),
            "{body:?}: {message:?}"
        );
    }
}

/// A translation of 3e38 under a parent translation of 3e38 overflows f32 when composed: a
/// TransformOverflow error at a Transform's line:column. Expected: the inner Transform (3:11),
/// whose composition with its parent overflows; the outer (2:1) is accepted too.
#[test]
fn an_overflowing_composition_is_an_error_at_its_transform() {
    let text = "#VRML V2.0 utf8
Transform { translation 3e38 0 0 children
          Transform { translation 3e38 0 0 children SpotLight { } }
}
";
    let e = error(text);
    assert_eq!(e.kind(), SceneErrorKind::TransformOverflow, "{e}");
    let (outer, inner) = (
        (2, 1),
        position_of(text, "Transform { translation 3e38 0 0 children SpotLight"),
    );
    assert_eq!(inner, (3, 11));
    assert!([inner, outer].contains(&where_(&e)), "{e}");
    if where_(&e) != inner {
        eprintln!("TransformOverflow reported at the outer Transform: {e}");
    }
}

/// gzip'd bytes (magic 1f 8b) are a Gzip error, not a header or UTF-8 error.
#[test]
fn gzip_bytes_are_named() {
    let bytes: &[u8] = &[
        0x1f, 0x8b, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0xff,
    ];
    let e = Scene::<4>::load_with(
        Source {
            name: "scene.wrz",
            bytes,
        },
        Options::new(),
        &mut Files::default(),
        &mut Workspace::<64, 64>::new(),
    )
    .unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::Gzip, "{e}");
    assert_eq!(where_(&e), (1, 1));
}

/// A VRML 1.0 file is a Vrml1 error, not a generic header error.
#[test]
fn vrml1_is_named() {
    let e = error("#VRML V1.0 ascii\nSeparator { SpotLight { } }\n");
    assert_eq!(e.kind(), SceneErrorKind::Vrml1, "{e}");
    assert_eq!(where_(&e), (1, 1));
}

// ---------------------------------------------------------------------------------------------
// 8. Many USEs

/// 100 000 USEs of a light-less DEF load, placing no light (the benchmark `benches/scene.rs`
/// times this; no timing here).
#[test]
fn a_hundred_thousand_uses_of_a_lightless_def_load() {
    let text = format!(
        "#VRML V2.0 utf8\nDEF A Group {{ }}\nGroup {{ children [ {}] }}\n",
        "USE A ".repeat(100_000)
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 0);
    assert!(scene.warnings().kept().is_empty());
}

// ---------------------------------------------------------------------------------------------
// Placed lights evaluated against the oracle

/// A light under one Transform with rotation, non-uniform scale, scaleOrientation and center
/// (and translation) is lit, in each tier, within the contract's bracket computed in the frame of
/// the oracle's matrix: the world point is carried back by the inverse of the f64 matrix of the
/// fields as written, not by the loader's `Affine` (`testkit::inverse3`).
#[test]
fn a_light_under_every_transform_field_is_lit_where_the_oracle_places_it() {
    let text = "#VRML V2.0 utf8
        Transform {
            translation 1 2 3
            rotation 0.6 0 0.8 0.7
            scale 2 0.5 3
            scaleOrientation 0.48 0.6 0.64 0.4
            center 0.5 -1 2
            children SpotLight { location 1 -2 0.5 direction 0.3 -1 0.2
                beamWidth 0.3 cutOffAngle 0.6 attenuation 1 0.1 0 radius 8 color 1 0.5 0.25 }
        }";
    let scene = load(text);
    let placed = &scene.lights()[0];
    let m = Tf {
        translation: [1.0, 2.0, 3.0],
        rotation: [0.6, 0.0, 0.8, 0.7],
        scale: [2.0, 0.5, 3.0],
        scale_orientation: [0.48, 0.6, 0.64, 0.4],
        center: [0.5, -1.0, 2.0],
    }
    .matrix();
    oracle_contract::<spotlight::fast::Fast>(placed, &m);
    oracle_contract::<spotlight::precise::Precise>(placed, &m);
}

fn oracle_contract<T: spotlight::Tier>(placed: &PlacedLight, m: &oracle::M) {
    use spotlight::{point_from_f64, point_to_f64, Contract, Light};
    let light = &placed.light;
    let compiled = Light::<T>::compile_placed(light, &placed.ancestors).unwrap();
    let linear: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| m[r][c]));
    let inv = testkit::inverse3(linear);
    let column = |c: usize| inv[0][c].abs() + inv[1][c].abs() + inv[2][c].abs();
    let row = |r: usize| inv[r][0].abs() + inv[r][1].abs() + inv[r][2].abs();
    let scale = (column(0).max(column(1)).max(column(2)) * row(0).max(row(1)).max(row(2))).sqrt();
    let c = T::CONTRACT;
    let contract = Contract {
        position: c.position * scale,
        ..c
    };
    let q = c.output_step;
    let mut lit = 0;
    for distance in [0.05, 0.5, 2.0, 5.0, 7.9, 8.1] {
        for angle in [0.0, 0.1, 0.29, 0.31, 0.4, 0.5, 0.59, 0.61, 1.0, 2.0] {
            for k in 0..4 {
                let local = testkit::point_at(light, angle, k as f64 * 1.6, distance);
                let world = point_to_f64(point_from_f64(oracle::point(m, local)));
                let t = [m[0][3], m[1][3], m[2][3]];
                let at = testkit::mul3(&inv, [world[0] - t[0], world[1] - t[1], world[2] - t[2]]);
                let b = contract.bracket(light, at);
                let out = compiled.at(point_from_f64(world)).to_f64();
                assert!(
                    b.light.admits(out, q),
                    "{}: light {out} at local {local:?} (oracle {at:?}) outside [{}, {}] ± q",
                    T::NAME,
                    b.light.lo,
                    b.light.hi
                );
                let colour = compiled
                    .color(point_from_f64(world))
                    .map(spotlight::Level::to_f64);
                for (i, value) in colour.into_iter().enumerate() {
                    let k = light.color[i] as f64;
                    assert!(
                        spotlight::Interval {
                            lo: b.light.lo * k,
                            hi: b.light.hi * k
                        }
                        .admits(value, q),
                        "{}: colour[{i}] {value} at local {local:?}",
                        T::NAME
                    );
                }
                lit += (out > 0.0) as u32;
            }
        }
    }
    assert!(lit > 40, "{}: only {lit} points lit", T::NAME);
}
