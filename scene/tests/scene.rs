//! The scene loader: every construct it reads, skips or rejects, with hand-computed placements
//! and the exact position of every error.
// The spec's literal angles; results carrying the one-line `SceneError`, as the library's do.
#![allow(clippy::approx_constant, clippy::result_large_err)]

use spotlight::{Allowed, Field, Placed, SpotLight};
use spotlight_scene::{
    NoResolver, Options, Scene, SceneError, SceneErrorKind, Source, Version, WarningKind, Workspace,
};

const VRML: &str = "#VRML V2.0 utf8\n";

fn load(text: &str) -> Scene<'_, 16> {
    match Scene::load(text) {
        Ok(scene) => scene,
        Err(e) => panic!("{e}\n{text}"),
    }
}

fn error(text: &str) -> SceneError {
    match Scene::<16>::load(text) {
        Ok(scene) => panic!("loaded {} lights from\n{text}", scene.lights().len()),
        Err(e) => e,
    }
}

/// Loads `text` strictly.
/// The message of `e`: its `Display` after the position `line:column: ` (checked here).
fn message(e: &SceneError) -> String {
    let text = e.to_string();
    let at = format!("{}:{}: ", e.line(), e.column());
    match text.strip_prefix(&at) {
        Some(message) => message.to_string(),
        None => panic!("{text}: not at {at}"),
    }
}

fn strict(text: &str) -> Result<Scene<'_, 4>, SceneError> {
    let source = Source::new("", text);
    let mut ws = Workspace::<64, 64>::new();
    Scene::load_with(
        source,
        Options::new().strict(true),
        &mut NoResolver,
        &mut ws,
    )
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

fn world(text: &str) -> Vec<([f64; 3], [f64; 3])> {
    load(text)
        .lights()
        .iter()
        .map(|l| (l.world_location(), l.world_direction()))
        .collect()
}

#[test]
fn the_headers_decide_the_defaults() {
    let light = "SpotLight {}";
    let cases = [
        ("#VRML V2.0 utf8", Version::Vrml97),
        ("#X3D V3.0 utf8", Version::X3d3 { minor: 0 }),
        ("#X3D V3.3 utf8 written by hand", Version::X3d3 { minor: 3 }),
        ("#X3D V4.0 utf8", Version::X3d4 { minor: 0 }),
        ("\u{feff}#X3D V4.1 utf8", Version::X3d4 { minor: 1 }),
    ];
    for (header, version) in cases {
        let text = format!("{header}\n{light}\n");
        let scene = load(&text);
        assert_eq!(scene.version(), version);
        assert_eq!(scene.lights()[0].light, version.spot_light_defaults());
    }
    assert_eq!(
        Version::Vrml97.spot_light_defaults(),
        SpotLight::VRML97,
        "VRML97: beamWidth π/2 ≥ cutOffAngle π/4, a hard cone"
    );
    let x3d3 = Version::X3d3 { minor: 3 }.spot_light_defaults();
    assert_eq!((x3d3.beam_width, x3d3.cut_off_angle), (0.785398, 1.570796));
    let x3d4 = Version::X3d4 { minor: 0 }.spot_light_defaults();
    assert_eq!((x3d4.beam_width, x3d4.cut_off_angle), (0.589049, 1.570796));
}

#[test]
fn a_missing_or_unsupported_header_is_rejected_at_1_1() {
    for text in [
        "",
        "SpotLight {}",
        "#VRML V2.0 utf16\n",
        "#X3D V2.0 utf8\n",
        "#X3D V3 utf8\n",
        "#X3D V3.x utf8\n",
        " #VRML V2.0 utf8\n",
    ] {
        let e = error(text);
        assert_eq!(
            (e.line(), e.column(), e.kind()),
            (1, 1, SceneErrorKind::Header),
            "{text:?}"
        );
    }
    let e = error("#VRML V1.0 ascii\n");
    assert_eq!(
        (e.line(), e.column(), e.kind()),
        (1, 1, SceneErrorKind::Vrml1)
    );
}

#[test]
fn every_spot_light_field_is_read() {
    let scene = load(
        "#VRML V2.0 utf8
        DEF Key SpotLight {
            ambientIntensity 0.25 attenuation 1 0.5 0.125 beamWidth 0.3
            color 1 0.5 0 cutOffAngle 0.6 direction 0 -1 0 intensity 0.75
            location 1 2 3 on FALSE radius 7
        }",
    );
    let placed = &scene.lights()[0];
    assert_eq!(placed.name, Some("Key"));
    assert_eq!(
        placed.light,
        SpotLight {
            ambient_intensity: 0.25,
            attenuation: [1.0, 0.5, 0.125],
            beam_width: 0.3,
            color: [1.0, 0.5, 0.0],
            cut_off_angle: 0.6,
            direction: [0.0, -1.0, 0.0],
            intensity: 0.75,
            location: [1.0, 2.0, 3.0],
            on: false,
            radius: 7.0,
        }
    );
    assert_eq!(placed.ancestors, spotlight::Affine::IDENTITY);
}

#[test]
fn every_number_form_is_read() {
    let scene = load(
        "#VRML V2.0 utf8
        SpotLight { location 1 -2 +3 }
        SpotLight { location .5 -.25 1. }
        SpotLight { location 1e1 2.5E-1 -1.5e+2 }
        SpotLight { location 0 -0 00.500 }
        Switch { whichChoice 0x1 choice [ Group {} SpotLight { radius 9 } ] }
        Switch { whichChoice -0X1 choice SpotLight {} }
        ",
    );
    let l: Vec<_> = scene.lights().iter().map(|p| p.light.location).collect();
    assert_eq!(
        &l[..4],
        [
            [1.0, -2.0, 3.0],
            [0.5, -0.25, 1.0],
            [10.0, 0.25, -150.0],
            [0.0, -0.0, 0.5]
        ]
    );
    assert_eq!(scene.lights()[4].light.radius, 9.0);
    assert_eq!(scene.lights().len(), 5, "whichChoice -1 chooses nothing");
}

#[test]
fn comments_commas_and_strings_are_separators_and_skipped() {
    let scene = load(
        "#VRML V2.0 utf8 # a comment after the header
        # SpotLight { } in a comment
        Anchor { description \"a \\\"quoted\\\" } [ SpotLight { }\" url [ \"a\", \"b\\\\\" ]
          children [ SpotLight { location 1, 2, 3, }, ] } # trailing",
    );
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(scene.lights()[0].light.location, [1.0, 2.0, 3.0]);
}

#[test]
fn everything_else_is_skipped_by_its_structure() {
    let scene = load(
        "#VRML V2.0 utf8
        PROTO Lamp [ field SFFloat power 1 eventIn SFBool set_on ] {
            SpotLight { intensity IS power }
        }
        EXTERNPROTO Far [ field SFVec3f where ] [ \"far.wrl#Far\" \"http://x/far.wrl\" ]
        EXTERNPROTO Near [ ] \"near.wrl\"
        Lamp { power 0.5 }
        Shape {
            appearance Appearance { material DEF M Material { diffuseColor 1 0 0 } }
            geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }
                coordIndex [ 0 1 2 -1 ] }
        }
        DEF T TimeSensor { cycleInterval 4 loop TRUE }
        DEF P PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 0 1 1 1 ] }
        Script { eventIn SFFloat go field SFNode n USE M url \"javascript: function go(v) { }\" }
        Inline { url \"stage.wrl\" }
        Transform { children [ Shape { geometry Box { } } SpotLight { } ] ROUTE T.fraction_changed TO P.set_fraction }
        ROUTE T.fraction_changed TO P.set_fraction
        Viewpoint { position 0 0 10 } NavigationInfo { type [ \"EXAMINE\" \"ANY\" ] }
        Group { children [ ] } Group { }
        ",
    );
    // The Lamp instance and the Transform's SpotLight; the Inline and the EXTERNPROTOs did
    // not resolve (no resolver), which the warnings say.
    let lights = scene.lights();
    assert_eq!(lights.len(), 2);
    assert_eq!(lights[0].light.intensity, 0.5);
    let unresolved: Vec<_> = scene.warnings().kept().iter().map(|w| w.kind).collect();
    assert_eq!(
        unresolved,
        [
            WarningKind::Unresolved { url: "far.wrl#Far" },
            WarningKind::Unresolved { url: "near.wrl" },
            WarningKind::Unresolved { url: "stage.wrl" },
        ]
    );
}

#[test]
fn x3d_statements_and_fields_are_read() {
    let scene = load(
        "#X3D V4.0 utf8
        PROFILE Interchange
        COMPONENT Lighting:3
        META \"title\" \"stage\"
        UNIT length centimetre 0.01
        StaticGroup { children [
            DEF Spot SpotLight { global TRUE shadows FALSE shadowIntensity 1 metadata MetadataString { value \"x\" } }
        ] }
        Switch { whichChoice 1 children [ SpotLight { radius 1 } SpotLight { radius 2 } ] }
        LOD { forceTransitions FALSE children [ SpotLight { radius 3 } SpotLight { radius 4 } ] }
        Collision { enabled TRUE children [ SpotLight { radius 5 } ] }
        Transform { visible TRUE bboxDisplay FALSE metadata NULL }
        IMPORT inline.Light AS Imported
        EXPORT Spot AS Exported
        ",
    );
    // UNIT converts the lengths written to metres; the default radius is in metres already.
    let radii: Vec<f32> = scene.lights().iter().map(|l| l.light.radius).collect();
    assert_eq!(radii, [100.0, 2.0 * 0.01, 3.0 * 0.01, 5.0 * 0.01]);
    assert_eq!(scene.lights()[0].name, Some("Spot"));
    assert_eq!(scene.lights()[0].light.beam_width, 0.589049);
}

#[test]
fn transforms_compose_in_the_vrml97_order() {
    // T·C·R·SR·S·−SR·−C applied to the light's location and direction, by hand.
    let placed = world(
        "#VRML V2.0 utf8
        Transform { translation 10 0 0 children [
            SpotLight { location 1 0 0 direction 1 0 0 }
            Transform { rotation 0 0 1 1.5707963 children [
                SpotLight { location 1 0 0 direction 1 0 0 }
                Transform { scale 2 3 4 children SpotLight { location 1 1 1 direction 1 1 0 } }
            ] }
        ] }
        Transform { center 1 0 0 rotation 0 1 0 3.14159265 children SpotLight { location 2 0 0 } }
        Transform { scale 2 1 1 scaleOrientation 0 0 1 0.78539816 children SpotLight { location 1 0 0 } }
        Transform { children [ ] translation 0 0 5 }
        ",
    );
    let expected = [
        ([11.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([10.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        // scale (2, 3, 4) then the quarter turn about z then the translation.
        ([7.0, 2.0, 4.0], {
            let (x, y) = (-3.0, 2.0);
            let n = f64::hypot(x, y);
            [x / n, y / n, 0.0]
        }),
        // Rotating π about y around the centre (1, 0, 0): x ↦ 2 − x, z ↦ −z; direction (0,0,−1) ↦ (0,0,1).
        ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        // Scale 2 along the diagonal (1, 1)/√2: (1, 0) ↦ (1.5, 0.5).
        ([1.5, 0.5, 0.0], [0.0, 0.0, -1.0]),
    ];
    assert_eq!(placed.len(), expected.len());
    for (i, (got, want)) in placed.iter().zip(expected).enumerate() {
        assert!(
            close(got.0, want.0),
            "light {i}: location {:?} ≠ {:?}",
            got.0,
            want.0
        );
        assert!(
            close(got.1, want.1),
            "light {i}: direction {:?} ≠ {:?}",
            got.1,
            want.1
        );
    }
}

#[test]
fn fields_after_children_still_place_them() {
    let placed = world(
        "#VRML V2.0 utf8
        Transform { children SpotLight { } translation 0 0 3 }
        Switch { choice [ SpotLight { location 1 0 0 } SpotLight { location 2 0 0 } ] whichChoice 1 }",
    );
    assert!(close(placed[0].0, [0.0, 0.0, 3.0]));
    assert!(close(placed[1].0, [2.0, 0.0, 0.0]));
    assert_eq!(placed.len(), 2);
}

#[test]
fn use_places_a_subtree_again_under_its_own_ancestors() {
    let scene = load(
        "#VRML V2.0 utf8
        DEF Bar Transform { translation 0 0 1 children [
            DEF Left SpotLight { location -1 0 0 }
            DEF Right SpotLight { location 1 0 0 }
        ] }
        Transform { translation 0 5 0 children USE Bar }
        Transform { translation 0 0 -1 children [ USE Left ] }
        DEF Dark Group { children Shape { } }
        USE Dark
        ",
    );
    let placed: Vec<_> = scene
        .lights()
        .iter()
        .map(|l| (l.name, l.world_location()))
        .collect();
    let want = [
        (Some("Left"), [-1.0, 0.0, 1.0]),
        (Some("Right"), [1.0, 0.0, 1.0]),
        (Some("Left"), [-1.0, 5.0, 1.0]),
        (Some("Right"), [1.0, 5.0, 1.0]),
        (Some("Left"), [-1.0, 0.0, -1.0]),
    ];
    assert_eq!(placed.len(), want.len());
    for (got, want) in placed.iter().zip(want) {
        assert_eq!(got.0, want.0);
        assert!(close(got.1, want.1), "{got:?} vs {want:?}");
    }
}

#[test]
fn use_refers_to_the_most_recent_earlier_def() {
    let scene = load(
        "#VRML V2.0 utf8
        DEF A SpotLight { radius 1 }
        DEF B Group { children USE A }
        DEF A Group { children [ USE B SpotLight { radius 2 } ] }
        USE A
        ",
    );
    let radii: Vec<f32> = scene.lights().iter().map(|l| l.light.radius).collect();
    assert_eq!(radii, [1.0, 1.0, 1.0, 2.0, 1.0, 2.0]);
}

#[test]
fn defs_in_unchosen_children_can_be_used() {
    let scene = load(
        "#VRML V2.0 utf8
        Switch { whichChoice -1 choice DEF Spare SpotLight { radius 3 } }
        LOD { level [ Group { } DEF Far SpotLight { radius 4 } ] }
        Collision { proxy DEF Proxy SpotLight { radius 5 } }
        Transform { translation 1 0 0 children [ USE Spare USE Far USE Proxy ] }
        ",
    );
    let radii: Vec<f32> = scene.lights().iter().map(|l| l.light.radius).collect();
    assert_eq!(radii, [3.0, 4.0, 5.0]);
    assert!(close(scene.lights()[0].world_location(), [1.0, 0.0, 0.0]));
}

#[test]
fn billboards_are_groups() {
    let placed = world(
        "#VRML V2.0 utf8
        Transform { translation 0 1 0 children Billboard { axisOfRotation 0 1 0 children SpotLight { } } }",
    );
    assert!(close(placed[0].0, [0.0, 1.0, 0.0]));
    assert!(close(placed[0].1, [0.0, 0.0, -1.0]));
}

#[test]
fn doubling_uses_stay_linear_in_work() {
    // Each level USEs the previous one twice: 2^40 walks if light-less subtrees were walked again.
    let mut text = String::from("#VRML V2.0 utf8\nDEF L0 Group { children Shape { } }\n");
    for i in 1..40 {
        text += &format!(
            "DEF L{i} Group {{ children [ USE L{} USE L{} ] }}\n",
            i - 1,
            i - 1
        );
    }
    assert_eq!(load(&text).lights().len(), 0);
    // With a light at the bottom, the scene's capacity stops the doubling (2^20 lights).
    let text: String = text.lines().take(22).collect::<Vec<_>>().join("\n");
    let text = text.replace("Shape { }", "SpotLight { }");
    let e = error(&text);
    assert_eq!(
        (e.kind(), e.capacity()),
        (SceneErrorKind::TooManyLights, Some(16))
    );
}

fn at(text: &str, line: u32, column: u32) -> SceneError {
    let e = error(text);
    assert_eq!((e.line(), e.column()), (line, column), "{e}\n{text}");
    e
}

/// What an [`Unexpected`](SceneErrorKind::Unexpected) error says the grammar allows and what
/// it found, from its message `expected …, found …`.
fn unexpected(e: SceneError) -> (String, String) {
    assert_eq!(e.kind(), SceneErrorKind::Unexpected, "{e}");
    let message = message(&e);
    let parts = message
        .strip_prefix("expected ")
        .and_then(|m| m.split_once(", found "));
    match parts {
        Some((expected, found)) => (expected.to_string(), found.to_string()),
        None => panic!("{e}: not `expected …, found …`"),
    }
}

#[test]
fn truncated_input_names_what_is_missing() {
    let cases = [
        ("SpotLight {", 2, 12, "a field name or `}`"),
        ("SpotLight { radius", 2, 19, "an SFFloat (a number)"),
        (
            "SpotLight { location 1 2",
            2,
            25,
            "an SFVec3f (three numbers)",
        ),
        (
            "Transform { children [ SpotLight { } ",
            2,
            38,
            "a node, DEF, USE, NULL or `]`",
        ),
        ("Shape { geometry Box { ", 2, 24, "a field name or `}`"),
        ("DEF", 2, 4, "a name"),
        ("DEF X", 2, 6, "a node, DEF, USE or NULL"),
        ("SpotLight", 2, 10, "`{`"),
        ("ROUTE a.b TO", 2, 13, "a name"),
        ("PROTO P [ ]", 2, 12, "`{`"),
    ];
    for (body, line, column, want) in cases {
        let (expected, found) = unexpected(at(&format!("{VRML}{body}"), line, column));
        assert_eq!(expected, want, "{body}");
        assert_eq!(found, "the end of the input", "{body}");
    }
    let kind = at(&format!("{VRML}Anchor {{ url \"open"), 2, 14);
    assert_eq!(kind.kind(), SceneErrorKind::UnterminatedString);
}

#[test]
fn unbalanced_brackets_are_found_where_they_break() {
    let (expected, found) = unexpected(at(&format!("{VRML}Shape {{ a [ 1 2 }} }}"), 2, 17));
    assert_eq!((expected.as_str(), found.as_str()), ("`]`", "`}`"));
    let (expected, found) = unexpected(at(&format!("{VRML}Shape {{ a {{ ] }}"), 2, 11));
    assert_eq!(
        (expected.as_str(), found.as_str()),
        ("a field value", "`{`")
    );
    let (expected, found) = unexpected(at(&format!("{VRML}Group {{ }} }}"), 2, 11));
    assert_eq!(
        (expected.as_str(), found.as_str()),
        ("a node, DEF, USE, ROUTE, PROTO or EXTERNPROTO", "`}`")
    );
    let (expected, _) = unexpected(at(&format!("{VRML}Group {{ children [ ] ] }}"), 2, 22));
    assert_eq!(expected, "a field name or `}`");
}

#[test]
fn bad_numbers_and_wrong_types_are_rejected_at_the_value() {
    let cases = [
        (
            "SpotLight { radius 1.2.3 }",
            20,
            "an SFFloat (a number)",
            "`1.2.3`",
        ),
        (
            "SpotLight { radius 0x10 }",
            20,
            "an SFFloat (a number)",
            "`0x10`",
        ),
        (
            "SpotLight { radius inf }",
            20,
            "an SFFloat (a number)",
            "`inf`",
        ),
        ("SpotLight { radius - }", 20, "an SFFloat (a number)", "`-`"),
        (
            "SpotLight { radius TRUE }",
            20,
            "an SFFloat (a number)",
            "`TRUE`",
        ),
        (
            "SpotLight { radius \"5\" }",
            20,
            "an SFFloat (a number)",
            "`\"5\"`",
        ),
        ("SpotLight { on 1 }", 16, "an SFBool (TRUE or FALSE)", "`1`"),
        (
            "SpotLight { on true }",
            16,
            "an SFBool (TRUE or FALSE)",
            "`true`",
        ),
        (
            "SpotLight { color 1 1 }",
            23,
            "an SFVec3f (three numbers)",
            "`}`",
        ),
        (
            "Transform { rotation 0 1 0 }",
            28,
            "an SFRotation (four numbers: axis and angle)",
            "`}`",
        ),
        (
            "Switch { whichChoice 1.5 }",
            22,
            "an SFInt32 (an integer)",
            "`1.5`",
        ),
        (
            "Switch { whichChoice 0x }",
            22,
            "an SFInt32 (an integer)",
            "`0x`",
        ),
        (
            "Group { children 5 }",
            18,
            "a node, DEF, USE or NULL",
            "`5`",
        ),
        (
            "Group { children [ 5 ] }",
            20,
            "a node, DEF, USE, NULL or `]`",
            "`5`",
        ),
        (
            "Group { children TRUE }",
            18,
            "a node, DEF, USE or NULL",
            "`TRUE`",
        ),
        (
            "Group { bboxSize [ 1 ] }",
            18,
            "an SFVec3f (three numbers)",
            "`[`",
        ),
        ("Anchor { url }", 14, "an MFString (quoted strings)", "`}`"),
    ];
    for (body, column, want, found_text) in cases {
        let text = format!("{VRML}{body}");
        let e = error(&text);
        assert_eq!((e.line(), e.column()), (2, column), "{body}: {e}");
        let (expected, found) = unexpected(e);
        assert_eq!(expected, want, "{body}");
        assert_eq!(found, found_text, "{body}");
    }
    for (body, column, number) in [
        ("SpotLight { radius 1e39 }", 20, "1e39"),
        ("Switch { whichChoice 3000000000 }", 22, "3000000000"),
    ] {
        let e = at(&format!("{VRML}{body}"), 2, column);
        assert_eq!(e.kind(), SceneErrorKind::NumberOutOfRange, "{e}");
        assert_eq!(
            message(&e),
            format!("`{number}` is beyond the range of the field's number type")
        );
    }
}

#[test]
fn unknown_fields_of_known_nodes_are_warnings_or_strict_errors() {
    for (body, node, field, column, near) in [
        (
            "SpotLight { cutoffAngle 0.5 }",
            "SpotLight",
            "cutoffAngle",
            13,
            Some("cutOffAngle"),
        ),
        (
            "Transform { translate 1 2 3 }",
            "Transform",
            "translate",
            13,
            None,
        ),
        ("Switch { which 0 }", "Switch", "which", 10, None),
        ("SpotLight { global TRUE }", "SpotLight", "global", 13, None),
        ("Group { visible TRUE }", "Group", "visible", 9, None),
    ] {
        let text = format!("{VRML}{body}");
        let e = strict(&text).unwrap_err();
        assert_eq!((e.line(), e.column()), (2, column), "{body}");
        assert_eq!(e.kind(), SceneErrorKind::UnknownField, "{body}: {e}");
        let suggestion = near.map_or(String::new(), |s| format!("; did you mean `{s}`?"));
        assert_eq!(
            message(&e),
            format!("{node} has no field `{field}`{suggestion}"),
            "{body}"
        );
        // Leniently, a near miss is still an error; anything else is a warning.
        match near {
            Some(_) => assert_eq!(at(&text, 2, column), e),
            None => {
                let scene = load(&text);
                let w = scene.warnings().kept();
                assert_eq!(w.len(), 1, "{body}");
                assert_eq!(w[0].at.line_column(), (2, column));
                assert_eq!(w[0].kind, WarningKind::UnknownField { node, field });
            }
        }
    }
}

#[test]
fn undefined_names_are_rejected() {
    let e = at(&format!("{VRML}Group {{ children USE Nowhere }}"), 2, 22);
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName);
    assert_eq!(
        message(&e),
        "USE of `Nowhere`, which no earlier DEF defines"
    );
    // A DEF after the USE does not define it; a USE inside its own DEF is a cycle.
    at(&format!("{VRML}USE Later\nDEF Later Group {{ }}"), 2, 5);
    let e = at(&format!("{VRML}DEF Me Group {{ children USE Me }}"), 2, 29);
    assert_eq!(e.kind(), SceneErrorKind::UseCycle);
    assert_eq!(
        message(&e),
        "USE of `Me` inside its own DEF: a cycle (a node cannot hold itself); USE a name after \
         its DEF's node ends"
    );
}

#[test]
fn out_of_range_values_give_the_lights_validation_error_at_the_value() {
    let cases = [
        (
            "SpotLight { beamWidth 0 }",
            23,
            Field::BeamWidth,
            None,
            Allowed::Angle,
        ),
        (
            "SpotLight { cutOffAngle 1.6 }",
            25,
            Field::CutOffAngle,
            None,
            Allowed::Angle,
        ),
        (
            "SpotLight {\n  intensity 1.5 }",
            13,
            Field::Intensity,
            None,
            Allowed::UnitInterval,
        ),
        (
            "SpotLight { color 1 2 0 }",
            19,
            Field::Color,
            Some(1),
            Allowed::UnitInterval,
        ),
        (
            "SpotLight { attenuation 0 -1 0 }",
            25,
            Field::Attenuation,
            Some(1),
            Allowed::NonNegative,
        ),
        (
            "SpotLight { radius -1 }",
            20,
            Field::Radius,
            None,
            Allowed::NonNegative,
        ),
        (
            "SpotLight { direction 0 0 0 }",
            23,
            Field::Direction,
            None,
            Allowed::NonZero,
        ),
        (
            "SpotLight { ambientIntensity 2 }",
            30,
            Field::AmbientIntensity,
            None,
            Allowed::UnitInterval,
        ),
    ];
    for (body, column, field, component, allowed) in cases {
        let text = format!("{VRML}{body}");
        let line = 2 + body.matches('\n').count() as u32;
        // Strictly, every value out of range is an error at the value.
        let e = strict(&text).unwrap_err();
        assert_eq!((e.line(), e.column()), (line, column), "{body}");
        assert_eq!(e.kind(), SceneErrorKind::InvalidLight, "{body}: {e}");
        match e.invalid_field() {
            Some(e) => assert_eq!(
                (e.field, e.component, e.allowed),
                (field, component, allowed),
                "{body}"
            ),
            None => panic!("{body}: {e}"),
        }
        // Leniently, values above a range browsers clamp are clamped, with a warning there.
        let above = [
            "cutOffAngle 1.6",
            "intensity 1.5",
            "color 1 2",
            "ambientIntensity 2",
        ];
        let clamps = above.iter().any(|a| body.contains(a));
        if clamps {
            let scene = load(&text);
            let w = &scene.warnings().kept()[0];
            assert_eq!(w.at.line_column(), (line, column), "{body}");
            assert!(matches!(w.kind, WarningKind::Clamped { field: f, .. } if f == field));
            let l = &scene.lights()[0].light;
            assert!(l.validate().is_ok());
            let read = match field {
                Field::BeamWidth => l.beam_width,
                Field::CutOffAngle => l.cut_off_angle,
                Field::Intensity => l.intensity,
                Field::AmbientIntensity => l.ambient_intensity,
                _ => l.color[1],
            };
            let limit = match allowed {
                Allowed::Angle => core::f32::consts::FRAC_PI_2,
                _ => 1.0,
            };
            assert_eq!(read, limit, "{body}");
        } else {
            // Leniently, a light with any other value out of range is not placed, with a
            // warning at the value, and the rest of the scene loads.
            let scene = load(&text);
            assert!(scene.lights().is_empty(), "{body}");
            let w = &scene.warnings().kept()[0];
            assert_eq!(w.at.line_column(), (line, column), "{body}");
            match (w.kind, e.invalid_field()) {
                (WarningKind::InvalidLight(w), Some(e)) => {
                    assert_eq!(w, e, "{body}")
                }
                other => panic!("{body}: {other:?}"),
            }
        }
    }
    // X3D 4 allows intensities above 1: read as written (the tiers saturate them).
    let scene = load("#X3D V4.0 utf8\nSpotLight { intensity 2 }");
    assert_eq!(scene.lights()[0].light.intensity, 2.0);
    assert!(scene.warnings().kept().is_empty());
    // Unchosen children are validated too.
    let text = format!("{VRML}Switch {{ choice SpotLight {{ radius -1 }} }}");
    let e = strict(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::InvalidLight);
    let w = load(&text).warnings().kept()[0].kind;
    assert!(matches!(w, WarningKind::InvalidLight(_)));
}

#[test]
fn capacities_are_errors_never_silent_drops() {
    let three = format!("{VRML}SpotLight {{ }}\nSpotLight {{ }}\nSpotLight {{ }}");
    assert_eq!(Scene::<3>::load(&three).map(|s| s.lights().len()), Ok(3));
    let e = Scene::<2>::load(&three).unwrap_err();
    assert_eq!((e.line(), e.column()), (4, 1));
    assert_eq!(
        (e.kind(), e.capacity()),
        (SceneErrorKind::TooManyLights, Some(2))
    );
    let defs = format!("{VRML}DEF A SpotLight {{ }}\nDEF B SpotLight {{ }}\nDEF C Group {{ }}");
    let mut ws = Workspace::<2, 64>::new();
    let source = Source::new("", &defs);
    let e = Scene::<4>::load_with(source, Options::new(), &mut NoResolver, &mut ws).unwrap_err();
    assert_eq!((e.line(), e.column()), (4, 5));
    assert_eq!(
        (e.kind(), e.capacity()),
        (SceneErrorKind::TooManyNames, Some(2))
    );
    let mut ws = Workspace::<64, 2>::new();
    let source = Source::new("", &three);
    let e = Scene::<4>::load_with(source, Options::new(), &mut NoResolver, &mut ws).unwrap_err();
    assert_eq!((e.line(), e.column()), (4, 1));
    assert_eq!(
        (e.kind(), e.capacity()),
        (SceneErrorKind::TooManyNodes, Some(2))
    );
}

#[test]
fn nesting_is_bounded() {
    let depth = spotlight_scene::MAX_DEPTH;
    let nest = |n: usize| {
        format!(
            "{VRML}{}SpotLight {{ }}{}",
            "Group { children ".repeat(n),
            " }".repeat(n)
        )
    };
    assert_eq!(load(&nest(depth - 1)).lights().len(), 1);
    let e = error(&nest(depth));
    assert_eq!(
        (e.kind(), e.limit()),
        (SceneErrorKind::TooDeep, Some(depth))
    );
    // Skipped structure is bounded too, by its bracket stack.
    // Nodes the loader does not place are read too (for their DEFs), and bounded alike.
    let deep = format!(
        "{VRML}{}{}",
        "Shape { appearance ".repeat(200),
        "}".repeat(200)
    );
    assert_eq!(error(&deep).kind(), SceneErrorKind::TooDeep);
}

#[test]
fn bytes_must_be_utf8_and_columns_count_characters() {
    let mut bytes = b"#VRML V2.0 utf8\nSpotLight { }\nGroup { \xff }".to_vec();
    let e = Scene::<4>::load_bytes(&bytes).unwrap_err();
    assert_eq!(
        (e.line(), e.column(), e.kind()),
        (3, 9, SceneErrorKind::NotUtf8)
    );
    bytes.truncate(30);
    assert_eq!(
        Scene::<4>::load_bytes(&bytes).map(|s| s.lights().len()),
        Ok(1)
    );
    let e = error(&format!("{VRML}DEF Lumière Group {{ }} ]"));
    assert_eq!((e.line(), e.column()), (2, 23));
    let e = error(&format!("{VRML}Group {{ \u{1} }}"));
    assert_eq!((e.line(), e.column()), (2, 9));
}

#[test]
fn errors_read_as_sentences() {
    let cases = [
        (
            "SpotLight { radius x }",
            "2:20: expected an SFFloat (a number), found `x`",
        ),
        (
            "Transform { translatio 1 2 3 }",
            "2:13: Transform has no field `translatio`; did you mean `translation`?",
        ),
        (
            "USE Ghost",
            "2:5: USE of `Ghost`, which no earlier DEF defines",
        ),
        (
            "Group {",
            "2:8: expected a field name or `}`, found the end of the input",
        ),
    ];
    for (body, message) in cases {
        assert_eq!(error(&format!("{VRML}{body}")).to_string(), message);
    }
    let e = strict(&format!("{VRML}SpotLight {{ beamWidth -2 }}")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "2:23: SpotLight beamWidth = -2 is out of range; allowed: (0, pi/2] radians"
    );
    assert_eq!(
        error("#VRML V1.0 ascii").to_string(),
        "1:1: this is VRML 1.0, which this crate does not read (VRML97 is V2.0)"
    );
}

#[test]
fn a_use_of_a_defd_instance_keeps_its_proto_step() {
    let text = format!(
        "{VRML}PROTO Holder [ field MFNode kids [ ] ] {{ Transform {{ translation 0 1 0 children IS kids }} }}
DEF K Holder {{ kids [ SpotLight {{ }} ] }}
Transform {{ translation 10 0 0 children USE K }}"
    );
    let scene = load(&text);
    let chains: Vec<String> = scene.lights().iter().map(|l| l.chain.to_string()).collect();
    assert_eq!(
        chains,
        [
            "PROTO Holder DEF K at 3:7",
            "USE K at 4:41 > PROTO Holder DEF K at 3:7"
        ]
    );
    assert!(close(scene.lights()[1].world_location(), [10.0, 1.0, 0.0]));
}

#[test]
fn units_convert_lengths_and_angles_to_metres_and_radians() {
    // Centimetres and degrees, computed by hand: a quarter turn about y maps the axis (0, 0, −1)
    // to (−1, 0, 0) and keeps (0, 2 m, 0); the Transform then moves it by 1 m along x.
    let scene = load(
        "#X3D V3.3 utf8
        UNIT angle degree 0.017453292519943295
        UNIT length centimetre 0.01
        Transform { rotation 0 1 0 90 translation 100 0 0 children
            SpotLight { location 0 200 0 cutOffAngle 30 radius 500 attenuation 1 1 1 } }",
    );
    let placed = &scene.lights()[0];
    assert!(close(placed.world_location(), [1.0, 2.0, 0.0]));
    assert!(close(placed.world_direction(), [-1.0, 0.0, 0.0]));
    let l = &placed.light;
    assert!((l.cut_off_angle - 0.523_598_8).abs() < 1e-6);
    assert!((l.radius - 5.0).abs() < 1e-6);
    // dL in metres is dL in centimetres / 100: c2 per length, c3 per length squared.
    let [c1, c2, c3] = l.attenuation;
    assert_eq!(c1, 1.0);
    assert!((c2 - 100.0).abs() < 1e-3 && (c3 - 10_000.0).abs() < 1e-1);
    // Defaults are in metres already: an unwritten radius stays 100.
    let scene = load("#X3D V3.3 utf8\nUNIT length centimetre 0.01\nSpotLight { }");
    assert_eq!(scene.lights()[0].light.radius, 100.0);
}
