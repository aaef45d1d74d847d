//! The XML encoding (`.x3d`): hand-written documents whose placements are computed by hand, and
//! the exact position of every error.
#![cfg(feature = "xml")]
#![allow(clippy::approx_constant, clippy::result_large_err)] // the spec's literal angles

use spotlight::{Placed, SpotLight};
use spotlight_scene::{
    LeftOutBy, Options, Resolver, Scene, SceneError, SceneErrorKind, Source, StepKind, Version,
    WarningKind, Workspace,
};
use std::collections::HashMap;

mod support;
use support::x3d;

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

/// The message of `e`: its `Display` after the position `line:column: ` (checked here).
fn message(e: &SceneError) -> String {
    let text = e.to_string();
    let at = format!("{}:{}: ", e.line(), e.column());
    match text.strip_prefix(&at) {
        Some(message) => message.to_string(),
        None => panic!("{text}: not at {at}"),
    }
}

fn strict(text: &str) -> Result<Scene<'_, 16>, SceneError> {
    Scene::load_with(
        Source::new("", text),
        Options::new().strict(true),
        &mut spotlight_scene::NoResolver,
        &mut Workspace::<64, 128>::new(),
    )
}

/// The 1-based line and column of the first `needle` in `text`, in characters.
fn position(text: &str, needle: &str) -> (u32, u32) {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in {text}"));
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().unwrap().chars().count() + 1;
    (line as u32, column as u32)
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

/// Each light's world location and direction.
fn world(scene: &Scene<'_, 16>) -> Vec<([f64; 3], [f64; 3])> {
    scene
        .lights()
        .iter()
        .map(|l| (l.world_location(), l.world_direction()))
        .collect()
}

fn assert_world(scene: &Scene<'_, 16>, expected: &[([f64; 3], [f64; 3])]) {
    let got = world(scene);
    assert_eq!(got.len(), expected.len(), "{got:?}");
    for (g, e) in got.iter().zip(expected) {
        assert!(
            close(g.0, e.0) && close(g.1, e.1),
            "{got:?} != {expected:?}"
        );
    }
}

/// Serves files from a map, recording every url asked for.
#[derive(Default)]
struct Files<'a> {
    files: HashMap<&'a str, &'a str>,
    asked: Vec<String>,
}

impl<'a> Resolver<'a> for Files<'a> {
    fn resolve(&mut self, _base: &str, url: &str) -> Option<Source<'a>> {
        self.asked.push(url.to_string());
        let (name, text) = self.files.get_key_value(url)?;
        Some(Source::new(name, text))
    }
}

fn load_with<'a>(text: &'a str, files: &mut Files<'a>) -> Scene<'a, 16> {
    match Scene::load_with(
        Source::new("main.x3d", text),
        Options::new(),
        files,
        &mut Workspace::<64, 128>::new(),
    ) {
        Ok(scene) => scene,
        Err(e) => panic!("{e}\n{text}"),
    }
}

#[test]
fn the_x3d_element_decides_the_version_and_the_defaults() {
    for (version, expected) in [
        ("3.0", Version::X3d3 { minor: 0 }),
        ("3.2", Version::X3d3 { minor: 2 }),
        ("3.3", Version::X3d3 { minor: 3 }),
        ("4.0", Version::X3d4 { minor: 0 }),
        (" 4.1 ", Version::X3d4 { minor: 1 }),
    ] {
        let text = x3d(version, "<SpotLight/>");
        let scene = load(&text);
        assert_eq!(scene.version(), expected);
        assert_eq!(scene.lights()[0].light, expected.spot_light_defaults());
    }
    // X3D 3.2 keeps VRML97's hard cone; 3.3 swapped the defaults.
    let old = load(&x3d("3.2", "<SpotLight/>")).lights()[0].light;
    assert_eq!(old, SpotLight::VRML97);
    let new = load(&x3d("3.3", "<SpotLight/>")).lights()[0].light;
    assert_eq!((new.beam_width, new.cut_off_angle), (0.785398, 1.570796));
    // A BOM and whitespace before the document.
    let text = format!(
        "\u{feff}{}",
        x3d("3.3", "<SpotLight/>").replacen("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", "", 1)
    );
    assert_eq!(load(&text).lights().len(), 1);
    let bare = "  \n<X3D version=\"3.3\"><Scene><SpotLight/></Scene></X3D>";
    assert_eq!(load(bare).lights().len(), 1);
}

#[test]
fn a_document_without_an_x3d_root_or_version_is_a_header_error_where_it_is() {
    for (text, needle) in [
        ("<html><body/></html>", "<html"),
        ("<!-- x -->\n  <x3d version='3.3'/>", "<x3d"),
        ("<X3D profile='Full'><Scene/></X3D>", "<X3D"),
        ("<X3D version='2.0'><Scene/></X3D>", "2.0"),
        ("<X3D version='3'><Scene/></X3D>", "3'"),
        ("<X3D\n  version=\"3.x\"><Scene/></X3D>", "3.x"),
    ] {
        let e = error(text);
        assert_eq!(e.kind(), SceneErrorKind::Header, "{text}");
        assert_eq!(
            (e.line(), e.column()),
            position(text, needle),
            "{text}: {e}"
        );
    }
    let e = error("<!-- only a comment -->");
    assert_eq!(
        (e.kind(), e.line(), e.column()),
        (SceneErrorKind::Header, 1, 24)
    );
}

#[test]
fn elements_are_nodes_and_attributes_their_fields() {
    // A rotation by π/2 about z: the direction (0, 0, -1) stays, the location (1, 0, 0) goes
    // to (0, 1, 0), then the translation.
    let text = x3d(
        "3.3",
        "<Transform translation='1 2 3' rotation='0 0 1 1.5707963'>\n\
         <SpotLight DEF='Key' location='1 0 0' direction='0 0 -1' on='true' intensity='0.5'\n\
           beamWidth='0.2' cutOffAngle='0.4' radius='20' color='1 0.5 0' attenuation='1,0,0'/>\n\
         </Transform>",
    );
    let scene = load(&text);
    assert_world(&scene, &[([1.0, 3.0, 3.0], [0.0, 0.0, -1.0])]);
    let placed = &scene.lights()[0];
    assert_eq!(placed.name, Some("Key"));
    let l = placed.light;
    assert_eq!(
        (l.intensity, l.beam_width, l.cut_off_angle, l.radius),
        (0.5, 0.2, 0.4, 20.0)
    );
    assert_eq!((l.color, l.on), ([1.0, 0.5, 0.0], true));
    assert_eq!(
        placed.origin.line_column(),
        position(&text, "<SpotLight DEF='Key'")
    );
    // Scale, then a rotation by π/2 about x: (0, 0, -1) goes to (0, 1, 0).
    let text = x3d(
        "3.3",
        "<Group><Transform scale='2 2 2'><Transform rotation='1 0 0 1.5707963'>\
         <SpotLight location='0 1 0' direction='0 0 -1'/></Transform></Transform></Group>",
    );
    assert_world(&load(&text), &[([0.0, 0.0, 2.0], [0.0, 1.0, 0.0])]);
}

#[test]
fn xml_booleans_and_classic_booleans_are_read() {
    for (on, expected) in [
        ("true", true),
        ("false", false),
        ("TRUE", true),
        ("FALSE", false),
    ] {
        let text = x3d("3.3", &format!("<SpotLight on='{on}'/>"));
        assert_eq!(load(&text).lights()[0].light.on, expected);
    }
    let text = x3d("3.3", "<SpotLight on='yes'/>");
    let e = error(&text);
    assert_eq!((e.line(), e.column()), position(&text, "yes"));
    assert_eq!(e.kind(), SceneErrorKind::Unexpected);
    assert_eq!(
        message(&e),
        "expected an SFBool (TRUE or FALSE), found `yes`"
    );
}

#[test]
fn values_are_read_inside_their_attribute() {
    for (scene, needle, expected) in [
        (
            "<SpotLight location='1 2'/>",
            "'/>\n</Scene>",
            "an SFVec3f (three numbers)",
        ),
        (
            "<SpotLight location='1 2 3 4'/>",
            "4'",
            "the end of the attribute value",
        ),
        (
            "<Transform rotation='0 1 0 x'/>",
            "x'",
            "an SFRotation (four numbers: axis and angle)",
        ),
        (
            "<Switch whichChoice='1.5'/>",
            "1.5",
            "an SFInt32 (an integer)",
        ),
    ] {
        let text = x3d("3.3", scene);
        let e = error(&text);
        assert_eq!(
            (e.line(), e.column()),
            position(&text, needle),
            "{scene}: {e}"
        );
        assert_eq!(e.kind(), SceneErrorKind::Unexpected, "{scene}: {e}");
        let message = message(&e);
        assert!(
            message.starts_with(&format!("expected {expected}, found ")),
            "{scene}: {e}"
        );
    }
    let text = x3d("3.3", "<SpotLight location='1 2'/>");
    assert!(error(&text)
        .to_string()
        .contains("found the end of the attribute value"));
    // An invalid light is an error at its value when strict, otherwise a warning there and
    // the light is not placed.
    let text = x3d("3.3", "<SpotLight radius='-1'/>");
    let e = strict(&text).unwrap_err();
    assert_eq!(e.kind(), SceneErrorKind::InvalidLight, "{e}");
    assert_eq!(
        e.invalid_field().map(|f| f.field),
        Some(spotlight::Field::Radius)
    );
    assert_eq!((e.line(), e.column()), position(&text, "-1"));
    let scene = load(&text);
    assert!(scene.lights().is_empty());
    let w = &scene.warnings().kept()[0];
    assert!(matches!(w.kind, WarningKind::InvalidLight(_)));
    assert_eq!(w.at.line_column(), position(&text, "-1"));
}

#[test]
fn def_and_use_place_a_node_again() {
    let text = x3d(
        "3.3",
        "<Transform DEF='A' translation='0 0 1'><SpotLight DEF='L'/></Transform>\n\
         <Transform translation='0 5 0'>\n<Transform USE='A'/>\n<SpotLight USE='L' on='false'/>\n</Transform>\n\
         <Group><Group USE='A' containerField='children'></Group></Group>",
    );
    let scene = load(&text);
    let down = [0.0, 0.0, -1.0];
    assert_world(
        &scene,
        &[
            ([0.0, 0.0, 1.0], down),
            ([0.0, 5.0, 1.0], down),
            ([0.0, 5.0, 0.0], down),
            ([0.0, 0.0, 1.0], down),
        ],
    );
    // A USE's other attributes are not read.
    assert!(scene.lights()[2].light.on);
    let steps = scene.lights()[1].chain.steps();
    assert_eq!(
        (steps.len(), steps[0].kind, steps[0].name),
        (1, StepKind::Use, "A")
    );
    assert_eq!(
        steps[0].at.line_column(),
        position(&text, "<Transform USE='A'")
    );
    let text = x3d("3.3", "<Group><SpotLight USE='Nope'/></Group>");
    let e = error(&text);
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName, "{e}");
    assert_eq!(message(&e), "USE of `Nope`, which no earlier DEF defines");
    assert_eq!((e.line(), e.column()), position(&text, "Nope"));
}

#[test]
fn container_field_decides_which_field_a_child_fills() {
    // Switch: its children (Shape counts; its Appearance and geometry are not children);
    // Metadata is not a child either.
    let text = x3d(
        "3.3",
        "<Switch whichChoice='1'>\n\
           <MetadataString name='m' value='\"x\"'/>\n\
           <Shape><Appearance><Material/></Appearance><Box/></Shape>\n\
           <SpotLight location='1 0 0'/>\n\
           <SpotLight location='2 0 0'/>\n\
         </Switch>\n\
         <Switch><SpotLight location='3 0 0'/></Switch>\n\
         <LOD range='10 20'><Group><SpotLight location='4 0 0'/></Group><SpotLight location='5 0 0'/></LOD>\n\
         <Collision><SpotLight containerField='proxy' location='6 0 0'/><SpotLight location='7 0 0'/></Collision>",
    );
    let scene = load(&text);
    let down = [0.0, 0.0, -1.0];
    assert_world(
        &scene,
        &[
            ([1.0, 0.0, 0.0], down),
            ([4.0, 0.0, 0.0], down),
            ([7.0, 0.0, 0.0], down),
        ],
    );
    // The unchosen child, the Switch choosing none and the LOD's second level each say so.
    let left_out: Vec<_> = scene
        .warnings()
        .kept()
        .iter()
        .map(|w| (w.at.line_column(), w.kind))
        .collect();
    assert_eq!(
        left_out,
        [
            (
                position(&text, "<SpotLight location='2"),
                WarningKind::LeftOut {
                    name: None,
                    lights: 1,
                    by: LeftOutBy::Switch { child: 2, which: 1 }
                }
            ),
            (
                position(&text, "<SpotLight location='3"),
                WarningKind::LeftOut {
                    name: None,
                    lights: 1,
                    by: LeftOutBy::Switch {
                        child: 0,
                        which: -1
                    }
                }
            ),
            (
                position(&text, "<SpotLight location='5"),
                WarningKind::LeftOut {
                    name: None,
                    lights: 1,
                    by: LeftOutBy::Lod { level: 1 }
                }
            ),
        ]
    );
    // VRML97's field names work as containerFields too.
    let text = x3d(
        "3.3",
        "<Switch whichChoice='0'><SpotLight containerField='choice'/></Switch>",
    );
    assert_eq!(load(&text).lights().len(), 1);
    // A child filling a field its parent does not have: the classic rule.
    let text = x3d("3.3", "<Transform><Appearance/><SpotLight/></Transform>");
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(scene.warnings().kept().len(), 1);
    let w = &scene.warnings().kept()[0];
    assert_eq!(
        w.kind,
        WarningKind::UnknownField {
            node: "Transform",
            field: "appearance"
        }
    );
    assert_eq!(w.at.line_column(), position(&text, "<Appearance"));
    let text = x3d(
        "3.3",
        "<Group><SpotLight containerField='chidlren'/></Group>",
    );
    let e = error(&text);
    assert_eq!((e.line(), e.column()), position(&text, "chidlren"));
    assert!(e.to_string().contains("did you mean `children`?"), "{e}");
    // Lights inside fields and nodes that place nothing.
    let text = x3d(
        "3.3",
        "<Group><SpotLight containerField='metadata'/></Group>",
    );
    let scene = load(&text);
    assert!(scene.lights().is_empty());
    assert_eq!(
        scene.warnings().kept()[0].kind,
        WarningKind::LightNotPlaced { inside: "metadata" }
    );
    let text = x3d(
        "3.3",
        "<Shape><SpotLight DEF='Hidden' containerField='geometry'/></Shape><Group><SpotLight USE='Hidden'/></Group>",
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(
        scene.warnings().kept()[0].kind,
        WarningKind::LightNotPlaced { inside: "Shape" }
    );
}

#[test]
fn unknown_attributes_follow_the_classic_rules() {
    let text = x3d(
        "4.0",
        "<SpotLight DEF='S' class='c' id='i' style='s' containerField='children' shadows='true'\n  defaultShadowMap='x' global='false'/>",
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 1);
    let kept = scene.warnings().kept();
    assert_eq!(kept.len(), 1, "{kept:?}");
    assert_eq!(
        kept[0].kind,
        WarningKind::UnknownField {
            node: "SpotLight",
            field: "defaultShadowMap"
        }
    );
    assert_eq!(
        kept[0].at.line_column(),
        position(&text, "defaultShadowMap")
    );
    let e = strict(&text).unwrap_err();
    assert_eq!((e.line(), e.column()), position(&text, "defaultShadowMap"));
    assert_eq!(e.kind(), SceneErrorKind::UnknownField);
    assert_eq!(message(&e), "SpotLight has no field `defaultShadowMap`");
    // A near miss is an error in both modes.
    let text = x3d("3.3", "<SpotLight cutoffAngle='0.5'/>");
    let e = error(&text);
    assert_eq!((e.line(), e.column()), position(&text, "cutoffAngle"));
    assert_eq!(
        e.to_string(),
        format!(
            "{}:{}: SpotLight has no field `cutoffAngle`; did you mean `cutOffAngle`?",
            e.line(),
            e.column()
        )
    );
    // A field of X3D only is known in every XML file; VRML97's `shadows` is not.
    let text = x3d(
        "3.0",
        "<Group visible='false' bboxDisplay='true'><SpotLight/></Group>",
    );
    assert!(strict(&text).is_ok());
}

const PROTOS: &str = "\
<ProtoDeclare name='Lamp'>
  <ProtoInterface>
    <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 1'/>
    <field name='power' type='SFFloat' accessType='inputOutput' value='0.25'/>
    <field name='kids' type='MFNode' accessType='inputOutput'><SpotLight location='9 9 9'/></field>
    <field name='nudge' type='SFVec3f' accessType='inputOnly'/>
  </ProtoInterface>
  <ProtoBody>
    <Transform>
      <IS><connect nodeField='translation' protoField='at'/><connect nodeField='children' protoField='kids'/></IS>
    </Transform>
    <SpotLight DEF='NotPlaced'><IS><connect nodeField='intensity' protoField='power'/></IS></SpotLight>
  </ProtoBody>
</ProtoDeclare>
<ProtoDeclare name='Lamps'>
  <ProtoInterface><field name='where' type='SFVec3f' accessType='initializeOnly' value='5 0 0'/></ProtoInterface>
  <ProtoBody>
    <ProtoInstance name='Lamp'>
      <IS><connect nodeField='at' protoField='where'/></IS>
      <fieldValue name='kids'><SpotLight DEF='Inner' intensity='0.75'/></fieldValue>
    </ProtoInstance>
  </ProtoBody>
</ProtoDeclare>";

#[test]
fn proto_instances_take_field_values_or_interface_defaults() {
    let text = x3d(
        "3.3",
        &format!(
            "<SpotLight DEF='Shared' location='0 0 -1'/>\n{PROTOS}\n\
             <ProtoInstance name='Lamp' DEF='One'/>\n\
             <ProtoInstance name='Lamp'>\n<fieldValue name='at' value='1 2 3'/>\n\
               <fieldValue name='kids'><SpotLight location='1 0 0'/><SpotLight USE='Shared'/></fieldValue>\n\
             </ProtoInstance>\n\
             <Transform translation='0 0 10'><ProtoInstance USE='One'/></Transform>\n\
             <ProtoInstance name='Lamps'/>\n\
             <ProtoInstance name='Lamps'><fieldValue name='where' value='0 7 0'/></ProtoInstance>"
        ),
    );
    let scene = load(&text);
    let down = [0.0, 0.0, -1.0];
    assert_world(
        &scene,
        &[
            ([0.0, 0.0, -1.0], down),
            // The interface's defaults: at 0 0 1, kids the SpotLight at 9 9 9.
            ([9.0, 9.0, 10.0], down),
            // The instance's values.
            ([2.0, 2.0, 3.0], down),
            ([1.0, 2.0, 2.0], down),
            // USE One again, under a translation.
            ([9.0, 9.0, 20.0], down),
            // Nested: Lamps passes `where` to Lamp's `at`, and kids of its own.
            ([5.0, 0.0, 0.0], down),
            ([0.0, 7.0, 0.0], down),
        ],
    );
    let lights = scene.lights();
    assert_eq!(lights[5].light.intensity, 0.75);
    assert_eq!(lights[5].name, Some("Inner"));
    let steps = lights[4].chain.steps();
    assert_eq!(
        steps.iter().map(|s| (s.kind, s.name)).collect::<Vec<_>>(),
        // A USE of a DEF'd instance keeps the instance's step (as in the classic encoding).
        [(StepKind::Use, "One"), (StepKind::Proto, "Lamp")]
    );
    let steps = lights[6].chain.steps();
    assert_eq!(
        steps.iter().map(|s| (s.kind, s.name)).collect::<Vec<_>>(),
        [(StepKind::Proto, "Lamps"), (StepKind::Proto, "Lamp")]
    );
    assert_eq!(
        steps[0].at.line_column(),
        position(&text, "<ProtoInstance name='Lamps'><fieldValue")
    );
    assert!(scene.warnings().kept().is_empty(), "{:?}", scene.warnings());
}

#[test]
fn is_values_reach_the_spotlight_fields() {
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='P'><ProtoInterface>\
           <field name='i' type='SFFloat' accessType='inputOutput' value='0.5'/>\
           <field name='on' type='SFBool' accessType='inputOutput' value='true'/>\
         </ProtoInterface><ProtoBody>\
           <SpotLight intensity='1' on='false'><IS><connect nodeField='intensity' protoField='i'/>\
           <connect nodeField='on' protoField='on'/></IS></SpotLight>\
         </ProtoBody></ProtoDeclare>\
         <ProtoInstance name='P'/><ProtoInstance name='P'><fieldValue name='i' value='0.125'/>\
         <fieldValue name='on' value='false'/></ProtoInstance>",
    );
    let scene = load(&text);
    let got: Vec<_> = scene
        .lights()
        .iter()
        .map(|l| (l.light.intensity, l.light.on))
        .collect();
    assert_eq!(got, [(0.5, true), (0.125, false)]);
}

#[test]
fn proto_errors_are_where_they_are_written() {
    // IS outside a PROTO body, and naming no interface field.
    let text = x3d(
        "3.3",
        "<SpotLight><IS><connect nodeField='intensity' protoField='x'/></IS></SpotLight>",
    );
    let e = error(&text);
    assert_eq!(e.kind(), SceneErrorKind::BadIs, "{e}");
    assert_eq!(
        message(&e),
        "IS `x` names no field of an enclosing PROTO's interface"
    );
    assert_eq!((e.line(), e.column()), position(&text, "x'/>"));
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='P'><ProtoBody><SpotLight><IS><connect nodeField='intensity' protoField='nope'/></IS></SpotLight></ProtoBody></ProtoDeclare>\
         <ProtoInstance name='P'/>",
    );
    let e = error(&text);
    assert_eq!(e.kind(), SceneErrorKind::BadIs, "{e}");
    assert_eq!(
        message(&e),
        "IS `nope` names no field of an enclosing PROTO's interface"
    );
    assert_eq!((e.line(), e.column()), position(&text, "nope"));
    // A fieldValue the interface does not declare: the classic rules.
    let protos = "<ProtoDeclare name='P'><ProtoInterface><field name='power' type='SFFloat' \
                  accessType='inputOutput' value='1'/></ProtoInterface><ProtoBody><SpotLight/>\
                  </ProtoBody></ProtoDeclare>";
    let text = x3d(
        "3.3",
        &format!(
            "{protos}<ProtoInstance name='P'><fieldValue name='colour' value='1'/></ProtoInstance>"
        ),
    );
    let scene = load(&text);
    assert_eq!(
        scene.warnings().kept()[0].kind,
        WarningKind::UnknownField {
            node: "P",
            field: "colour"
        }
    );
    assert!(strict(&text).is_err());
    let text = x3d(
        "3.3",
        &format!(
            "{protos}<ProtoInstance name='P'><fieldValue name='pwer' value='1'/></ProtoInstance>"
        ),
    );
    let e = error(&text);
    assert_eq!((e.line(), e.column()), position(&text, "pwer"));
    assert!(e.to_string().contains("did you mean `power`?"), "{e}");
    // A ProtoInstance needs its name.
    let text = x3d("3.3", "<ProtoInstance DEF='x'/>");
    let e = error(&text);
    assert_eq!((e.line(), e.column()), position(&text, "<ProtoInstance"));
    assert_eq!(e.kind(), SceneErrorKind::Unexpected);
    assert!(
        message(&e).starts_with("expected the attribute `name`, found "),
        "{e}"
    );
    // An undeclared PROTO is read as an unknown node: its DEFs are recorded.
    let text = x3d(
        "3.3",
        "<ProtoInstance name='Nope'><fieldValue name='x'><SpotLight DEF='L'/></fieldValue></ProtoInstance>\
         <SpotLight USE='L'/>",
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 1);
    assert_eq!(
        scene.warnings().kept()[0].kind,
        WarningKind::LightNotPlaced {
            inside: "ProtoInstance"
        }
    );
}

#[test]
fn def_names_in_a_proto_body_are_local_to_each_instance() {
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='P'><ProtoBody><Group><SpotLight DEF='L'/><SpotLight USE='L'/></Group>\
         </ProtoBody></ProtoDeclare>\
         <ProtoInstance name='P'/><ProtoInstance name='P'/><Group><SpotLight USE='L'/></Group>",
    );
    let e = error(&text);
    assert_eq!(e.kind(), SceneErrorKind::UndefinedName);
    assert_eq!(message(&e), "USE of `L`, which no earlier DEF defines");
    assert_eq!((e.line(), e.column()), position(&text, "L'/></Group>\n"));
}

#[test]
fn inline_reads_either_encoding_through_the_resolver() {
    let classic = "#VRML V2.0 utf8\nTransform { translation 0 0 5 children SpotLight { } }\n";
    let xml = "<X3D version='3.3'><Scene><Transform translation='1 0 0'>\
               <Inline url='\"lamp.wrl\"'/></Transform></Scene></X3D>";
    let mut files = Files::default();
    files.files.insert("lamp.wrl", classic);
    files.files.insert("lamp.x3d", xml);
    files.files.insert("a&b.x3d", xml);
    let text = x3d(
        "3.3",
        "<Inline url='\"missing.x3d\" \"lamp.wrl\"'/>\n\
         <Transform translation='0 2 0'><Inline url=\"&quot;lamp.x3d&quot;\"/></Transform>\n\
         <Inline url='\"a&amp;b.x3d\"' load='false'/>\n\
         <Inline url='&#34;a&amp;b.x3d&#x22;'/>\n\
         <Inline url='\"nowhere.x3d\"'/>",
    );
    let scene = load_with(&text, &mut files);
    let down = [0.0, 0.0, -1.0];
    assert_world(
        &scene,
        &[
            ([0.0, 0.0, 5.0], down),
            ([1.0, 2.0, 5.0], down),
            ([1.0, 0.0, 5.0], down),
        ],
    );
    // The classic file's lights keep VRML97's defaults, whatever the XML file's version.
    assert_eq!(scene.lights()[0].light, SpotLight::VRML97);
    assert_eq!(
        files.asked,
        [
            "missing.x3d",
            "lamp.wrl",
            "lamp.x3d",
            "lamp.wrl",
            "a&b.x3d",
            "lamp.wrl",
            "nowhere.x3d"
        ]
    );
    let steps = scene.lights()[1].chain.steps();
    assert_eq!(
        steps.iter().map(|s| (s.kind, s.name)).collect::<Vec<_>>(),
        [
            (StepKind::Inline, "lamp.x3d"),
            (StepKind::Inline, "lamp.wrl")
        ]
    );
    let kept = scene.warnings().kept();
    assert_eq!(kept.len(), 1, "{kept:?}");
    assert_eq!(kept[0].kind, WarningKind::Unresolved { url: "nowhere.x3d" });
    // A classic file inlines an XML one.
    let main =
        "#VRML V2.0 utf8\nTransform { translation 0 0 -1 children Inline { url \"lamp.x3d\" } }\n";
    let scene = load_with(main, &mut files);
    assert_world(&scene, &[([1.0, 0.0, 4.0], down)]);
}

#[test]
fn extern_proto_declare_resolves_xml_files_and_refuses_classic_ones() {
    let library = format!(
        "<X3D version='3.3'><Scene>{PROTOS}<ProtoDeclare name='Other'><ProtoBody><SpotLight/></ProtoBody></ProtoDeclare></Scene></X3D>"
    );
    let classic = "#VRML V2.0 utf8\nPROTO Lamp [ ] { SpotLight { } }\n";
    let mut files = Files::default();
    files.files.insert("lib.x3d", &library);
    files.files.insert("lib.wrl", classic);
    let text = x3d(
        "3.3",
        "<ExternProtoDeclare name='L' url='\"lib.x3d#Lamps\"'>\
           <field name='where' type='SFVec3f' accessType='initializeOnly'/></ExternProtoDeclare>\n\
         <ExternProtoDeclare name='First' url='\"lib.x3d\"'/>\n\
         <ExternProtoDeclare name='C' url='\"lib.wrl#Lamp\"'/>\n\
         <ExternProtoDeclare name='M' url='\"lib.x3d#Missing\"'/>\n\
         <ProtoInstance name='L'><fieldValue name='where' value='0 0 3'/></ProtoInstance>\n\
         <ProtoInstance name='First'/>\n\
         <ProtoInstance name='C'/>\n\
         <ProtoInstance name='M'/>",
    );
    let scene = load_with(&text, &mut files);
    let down = [0.0, 0.0, -1.0];
    assert_world(
        &scene,
        &[([0.0, 0.0, 3.0], down), ([9.0, 9.0, 9.0 + 1.0], down)],
    );
    let kinds: Vec<_> = scene.warnings().kept().iter().map(|w| w.kind).collect();
    assert_eq!(
        kinds,
        [
            WarningKind::OtherEncoding {
                url: "lib.wrl#Lamp"
            },
            WarningKind::MissingProto {
                url: "lib.x3d#Missing"
            },
        ]
    );
    // A classic EXTERNPROTO naming an XML file is refused the same way.
    let main = "#VRML V2.0 utf8\nEXTERNPROTO L [ ] \"lib.x3d#Lamp\"\nL { }\n";
    let scene = load_with(main, &mut files);
    assert!(scene.lights().is_empty());
    assert_eq!(
        scene
            .warnings()
            .kept()
            .iter()
            .map(|w| w.kind)
            .collect::<Vec<_>>(),
        [WarningKind::OtherEncoding {
            url: "lib.x3d#Lamp"
        }]
    );
}

#[test]
fn comments_cdata_processing_instructions_and_statements_are_skipped() {
    let text = x3d(
        "3.3",
        "<!-- a comment with <SpotLight/> inside -->\n\
         <?processing instruction?>\n\
         <Script DEF='S'><field name='n' type='SFNode' accessType='initializeOnly'><SpotLight DEF='InScript'/></field>\
         <![CDATA[ecmascript: function f() { return 1 < 2; }]]></Script>\n\
         <ROUTE fromNode='S' fromField='a' toNode='T' toField='b'/>\n\
         <IMPORT inlineDEF='I' importedDEF='L' AS='L'/><EXPORT localDEF='L'/>\n\
         <Transform>text is ignored<SpotLight USE='InScript'/></Transform>",
    );
    let scene = load(&text);
    assert_eq!(scene.lights().len(), 1);
}

#[test]
fn malformed_xml_is_an_error_at_its_position() {
    let cases = [
        (
            "<X3D version='3.3'><Scene><SpotLight intensity=0.5/></Scene></X3D>",
            "0.5",
            "malformed XML in an attribute: expected a quote (`\"` or `'`), found `0`",
        ),
        (
            "<X3D version='3.3'><Scene>\n  <Group><SpotLight/></Transform></Scene></X3D>",
            "</Transform>",
            "malformed XML: the close tag `Transform` does not close the element `Group`",
        ),
        (
            "<X3D version='3.3'><Scene><Group>\n<SpotLight/>",
            "",
            "malformed XML: the input ends inside the element `Group`",
        ),
        (
            "<X3D version='3.3'><Scene><!-- a -- b --></Scene></X3D>",
            "<!--",
            "malformed XML in a comment: `--` inside it, found `<`",
        ),
        (
            "<X3D version='3.3'><Scene/></X3D>\n<X3D/>",
            "<X3D/>",
            "malformed XML in markup: nothing can start here, found `<`",
        ),
        (
            "<X3D version='3.3'><Scene><ProtoDeclare name='P'><ProtoBody><Group></ProtoBody></ProtoDeclare></Scene></X3D>",
            "</ProtoBody>",
            "malformed XML: the close tag `ProtoBody` does not close the element `Group`",
        ),
        (
            "<X3D version='3.3'><Scene><Transform\n   translation='1 2 3'",
            "",
            "malformed XML in a tag: it is not finished, found the end of the input",
        ),
    ];
    for (text, needle, expected) in cases {
        let e = error(text);
        let at = if needle.is_empty() {
            let line = text.matches('\n').count() as u32 + 1;
            (
                line,
                text.rsplit('\n').next().unwrap().chars().count() as u32 + 1,
            )
        } else {
            position(text, needle)
        };
        assert_eq!((e.line(), e.column()), at, "{text}: {e}");
        assert_eq!(e.kind(), SceneErrorKind::Xml, "{text}: {e}");
        assert_eq!(message(&e), expected, "{text}");
        assert!(!e.to_string().contains('\n'));
    }
    let e = error("<X3D version='3.3'><Scene><SpotLight intensity=0.5/></Scene></X3D>");
    assert_eq!(
        e.to_string(),
        "1:48: malformed XML in an attribute: expected a quote (`\"` or `'`), found `0`"
    );
    // An unquoted url is one string, as browsers read it.
    let text = x3d("3.3", "<Inline url=' lamp.x3d '/>");
    let scene = load(&text);
    let kinds: Vec<_> = scene.warnings().kept().iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::Unresolved { url: "lamp.x3d" }]);
    let text = x3d("3.3", "<Inline url='\"lamp.x3d'/>");
    let e = error(&text);
    assert_eq!(e.kind(), SceneErrorKind::UnterminatedString);
    assert_eq!((e.line(), e.column()), position(&text, "\"lamp.x3d"));
}

#[test]
fn nesting_is_bounded() {
    let deep = "<Group>".repeat(40) + &"</Group>".repeat(40);
    let e = error(&x3d("3.3", &deep));
    assert_eq!(e.kind(), SceneErrorKind::TooDeep, "{e}");
    let skipped = "<head>".to_string() + &"<meta>".repeat(200) + &"</meta>".repeat(200) + "</head>";
    let text = format!("<X3D version='3.3'>{skipped}<Scene/></X3D>");
    let e = error(&text);
    assert_eq!(
        (e.kind(), e.limit()),
        (SceneErrorKind::TooDeep, Some(128)),
        "{e}"
    );
    // A PROTO's body does not see the PROTO itself.
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='P'><ProtoBody><ProtoInstance name='P'/><SpotLight/></ProtoBody></ProtoDeclare>\
         <ProtoInstance name='P'/>",
    );
    assert!(load(&text).lights().is_empty());
}
