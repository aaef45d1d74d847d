//! The `scene` target: any bytes into the loader; an error inside the input, or lights that
//! evaluate and whose names (DEF names, PROTO instances' DEFs) are the input's.

use super::edge::Seed;
use crate::contract::within_contract;
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::Placed;
use spotlight::{fast::Fast, precise::Precise, CompileError, Evaluate, Light};
use spotlight_scene::{
    Options, PlacedLight, Resolver, Scene, SceneError, Source, VecScene, VecWorkspace, Workspace,
};

/// The scene capacity the `scene` target loads with.
pub const SCENE_LIGHTS: usize = 8;

/// The nesting limit of the target's host load: deeper than the firmware's 32 and than the 128
/// brackets a skipped value takes in one frame, shallow enough for a sanitised build's stack.
pub const HOST_DEPTH: usize = 256;

/// Any bytes: the loader never panics; it returns either an error whose line and column lie
/// inside the input (its Display works), or lights that compile in every tier (unless their
/// transform is singular or puts them beyond ±2^30) and evaluate within contract near them,
/// each named (if at all) by a name the input writes, as is each PROTO instance's DEF in its
/// chain. The host's loader ([`VecScene`], nesting up to `HOST_DEPTH`) holds to the same,
/// and places exactly the firmware's lights wherever the firmware's capacities hold them.
pub fn scene(data: &[u8]) {
    // Every url resolves to the input itself, so that Inline, EXTERNPROTO and their cycles run.
    struct Itself<'a>(&'a [u8]);
    impl<'a> Resolver<'a> for Itself<'a> {
        fn resolve(&mut self, _base: &str, url: &str) -> Option<Source<'a>> {
            (!url.is_empty()).then_some(Source {
                name: "input",
                bytes: self.0,
            })
        }
    }
    let mut workspace = Workspace::<32, 64>::new();
    let source = Source {
        name: "input",
        bytes: data,
    };
    let loaded =
        Scene::<SCENE_LIGHTS>::load_with(source, Options::new(), &mut Itself(data), &mut workspace);
    let host = Options::HOST.depth(HOST_DEPTH);
    let mut grown = VecWorkspace::new();
    let hosted = VecScene::<8>::load_with(source, host, &mut Itself(data), &mut grown);
    match &loaded {
        Err(e) => error_inside(data, e),
        Ok(scene) => {
            for placed in scene.lights() {
                names_written(data, placed);
                evaluates::<Light<Fast>>(placed);
                evaluates::<Light<Precise>>(placed);
                evaluates::<LibmLight>(placed);
                evaluates::<MicromathLight>(placed);
            }
        }
    }
    match (&loaded, &hosted) {
        (_, Err(e)) => error_inside(data, e),
        (Ok(firmware), Ok(scene)) => {
            assert_eq!(
                firmware.lights(),
                scene.lights(),
                "the host placed other lights"
            );
        }
        (Err(_), Ok(scene)) => {
            for placed in scene.lights().iter().take(SCENE_LIGHTS) {
                names_written(data, placed);
                evaluates::<Light<Fast>>(placed);
            }
        }
    }
    if let (Ok(_), Err(e)) = (&loaded, &hosted) {
        panic!("the firmware loads what the host refuses: {e}");
    }
}

fn error_inside(data: &[u8], e: &SceneError) {
    let text = match core::str::from_utf8(data) {
        Ok(text) => text,
        Err(u) => core::str::from_utf8(&data[..u.valid_up_to()]).unwrap(),
    };
    let line = text.split('\n').nth(e.line() as usize - 1);
    let Some(line) = line else {
        panic!(
            "{e}: line {} beyond the input's {}",
            e.line(),
            text.split('\n').count()
        );
    };
    let columns = line.chars().count() + 1;
    assert!(
        e.column() >= 1 && e.column() as usize <= columns,
        "{e}: column beyond the line's {columns}"
    );
    assert!(!e.to_string().is_empty());
}

/// The light's name and its chain's instance DEFs are non-empty names the input writes.
fn names_written(data: &[u8], placed: &PlacedLight<'_>) {
    let defs = placed.chain.steps().iter().filter_map(|s| s.def);
    for name in placed.name.into_iter().chain(defs) {
        assert!(!name.is_empty(), "an empty name for {placed:?}");
        let written = data.windows(name.len()).any(|w| w == name.as_bytes());
        assert!(written, "{name:?} is not in the input");
    }
}

fn evaluates<E: Evaluate>(placed: &PlacedLight<'_>) {
    let compiled = match E::compile_placed(&placed.light, &placed.ancestors) {
        Ok(compiled) => compiled,
        Err(
            CompileError::Transform(_)
            | CompileError::IllConditioned { .. }
            | CompileError::LocationOutOfRange { .. },
        ) => return,
        Err(e) => panic!("{}: a loaded light does not compile: {e}", E::NAME),
    };
    let apex = placed.world_location();
    let axis = placed.world_direction();
    let reach = (placed.light.radius as f64).min(100.0);
    for k in [0.0, 1.0, reach] {
        let p = [0, 1, 2].map(|i| apex[i] + k * axis[i]);
        if p.iter().any(|x| !x.is_finite() || x.abs() > 30_000.0) {
            continue;
        }
        if let Err(why) = within_contract(&compiled, &placed.light, &placed.ancestors, p) {
            panic!("{why} at {p:?} for {placed:?}");
        }
    }
}

/// The scene seeds, in both encodings.
pub(super) fn seeds(out: &mut Vec<Seed>) {
    for (name, text) in classic().into_iter().chain(xml()) {
        out.push(Seed {
            target: "scene",
            name: name.into(),
            bytes: text.as_bytes().to_vec(),
        });
    }
}

/// Scenes in the classic encoding (.wrl, .x3dv): the example stage, every SpotLight field,
/// transforms, DEF/USE, grouping nodes, PROTO and Inline, X3D headers, skipped nodes and
/// statements, and broken input.
fn classic() -> [(&'static str, &'static str); 19] {
    [
        ("deep.wrl", include_str!("../../../fuzz/seeds/scene/deep.wrl")),
        ("brackets.wrl", include_str!("../../../fuzz/seeds/scene/brackets.wrl")),
        ("stage.wrl", include_str!("../../../examples/scenes/stage.wrl")),
        ("default.wrl", "#VRML V2.0 utf8\nSpotLight { }\n"),
        (
            "fields.wrl",
            "#VRML V2.0 utf8\nDEF K SpotLight { ambientIntensity 0.5 attenuation 0 1e6 0 beamWidth 1e-4 \
             color 1 0 1 cutOffAngle 1e-3 direction 0 0 1e-30 intensity 1 location -1 2 -3 on TRUE \
             radius 0 }\n",
        ),
        (
            "transforms.wrl",
            "#VRML V2.0 utf8\nTransform { translation 1 2 3 rotation 0 1 0 1.57 scale 2 0.5 1 \
             scaleOrientation 1 0 0 0.3 center 0 0 1 children [ SpotLight { cutOffAngle 1.5707964 } \
             Transform { scale 1e-3 1e-3 1e-3 children SpotLight { radius 1e4 } } ] }\n",
        ),
        (
            "def-use.wrl",
            "#VRML V2.0 utf8\nDEF A Transform { translation 0 0 1 children DEF L SpotLight { } }\n\
             Transform { translation 0 5 0 children [ USE A USE L ] }\nGroup { children USE A }\n",
        ),
        (
            "switch-lod.wrl",
            "#VRML V2.0 utf8\nSwitch { whichChoice 1 choice [ SpotLight { } DEF S SpotLight { on FALSE } ] }\n\
             LOD { range [ 10 ] level [ Billboard { children SpotLight { } } Group { } ] }\n\
             Collision { proxy SpotLight { } children Anchor { url \"x\" children SpotLight { } } }\n",
        ),
        (
            "skipped.wrl",
            "#VRML V2.0 utf8\nPROTO P [ field SFFloat f 1 ] { SpotLight { intensity IS f } }\n\
             EXTERNPROTO E [ ] \"e.wrl\"\nP { f 0.5 } Shape { geometry Box { } }\n\
             Script { field SFNode n NULL url \"javascript: f() { }\" }\nROUTE a.b TO c.d\n",
        ),
        (
            "x3d.wrl",
            "#X3D V4.0 utf8\nPROFILE Immersive\nCOMPONENT Lighting:3\nMETA \"a\" \"b\"\n\
             UNIT length m 1\nStaticGroup { children SpotLight { global FALSE } }\nIMPORT i.L AS L\n",
        ),
        ("x3d3.wrl", "#X3D V3.3 utf8\nSwitch { whichChoice 0 children SpotLight { } }\n"),
        ("unbalanced.wrl", "#VRML V2.0 utf8\nGroup { children [ SpotLight { ] }\n"),
        (
            "numbers.wrl",
            "#VRML V2.0 utf8\nSpotLight { location +1. -.5 1e-3 radius 0x10 }\nSwitch { whichChoice 0x7fffffff }\n",
        ),
        ("truncated.wrl", "#VRML V2.0 utf8\n# comment\nSpotLight { color 1, 0.5,"),
        (
            "proto.wrl",
            "#VRML V2.0 utf8\nPROTO Lamp [ field SFVec3f at 0 0 0 field SFFloat cut 0.5 field MFNode kids [ ] ] \
             { Transform { translation IS at children [ SpotLight { cutOffAngle IS cut } Group { children IS kids } ] } }\n\
             PROTO Outer [ field SFVec3f p 1 2 3 ] { Lamp { at IS p kids [ DEF X SpotLight { } ] } }\n\
             DEF O Outer { } Lamp { at 4 5 6 cut 0.25 } Transform { scale 2 2 2 children USE O }\n",
        ),
        (
            "inline.wrl",
            "#VRML V2.0 utf8\nEXTERNPROTO Lamp [ field SFVec3f at ] [ \"input#Lamp\" ]\n\
             PROTO Lamp [ field SFVec3f at 0 0 0 ] { Transform { translation IS at children SpotLight { } } }\n\
             DEF R Transform { translation 1 0 0 children Inline { url [ \"\" \"input\" ] } }\n\
             Lamp { at 0 1 0 } USE R\n",
        ),
        (
            "unknown.wrl",
            "#VRML V2.0 utf8\nSpotLight { defaultShadowMap NULL projectionNear 0.1 projectionFar 10 \
             projectionAngle 0.5 up 0 1 0 effects [ ] shadows TRUE }\n\
             Shape { appearance Appearance { material DEF L SpotLight { radius 3 } } }\n\
             Transform { translation 1 0 0 children USE L }\n",
        ),
        (
            "names.wrl",
            "#VRML V2.0 utf8\nPROTO Inner [ field SFVec3f at 0 0 0 ] { DEF IL SpotLight { location IS at } }\n\
             PROTO Outer [ field SFVec3f at 0 0 1 ] { DEF MID Inner { at IS at } Group { } }\n\
             PROTO Rig [ ] { Transform { translation 1 0 0 children DEF R SpotLight { } } }\n\
             DEF TOP Outer { at 1 2 3 } Outer { } DEF Left Inner { } DEF R1 Rig { }\n\
             Transform { translation 0 5 0 children [ USE TOP USE R1 ] }\n\
             Switch { whichChoice 0 choice [ DEF A Outer { } DEF B Inner { } ] }\n\
             LOD { level [ Group { } DEF Far SpotLight { } ] }\n",
        ),
        (
            "x3d32.x3dv",
            "#X3D V3.2 utf8\nIMPORT inline.Lamp\nEXPORT Lamp\nDEF Lamp SpotLight { }\nEXPORT Lamp AS Other\n",
        ),
    ]
}

/// Scenes in the XML encoding (.x3d): transforms, containers, prototypes, skipped content, and
/// broken input.
fn xml() -> [(&'static str, &'static str); 8] {
    [
        ("deep.x3d", include_str!("../../../fuzz/seeds/scene/deep.x3d")),
        (
            "transforms.x3d",
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" \"x3d-3.3.dtd\">\n\
             <X3D profile='Immersive' version='3.3' xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance'>\n\
             <head><meta name='title' content='t'/></head>\n<Scene>\n\
             <Transform DEF='T' translation='1 2 3' rotation='0 0 1 1.5707963' scale='2 1 1'>\n\
             <SpotLight DEF='L' location='1 0 0' on='true' beamWidth='0.3' cutOffAngle='0.6'/>\n\
             </Transform>\n<Group><Transform USE='T'/><SpotLight USE='L'/></Group>\n</Scene>\n</X3D>\n",
        ),
        (
            "containers.x3d",
            "<X3D version='3.2'><Scene><Switch whichChoice='1'><MetadataString value='\"m\"'/>\
             <Shape><Appearance><Material/></Appearance><Box/></Shape><SpotLight/></Switch>\
             <LOD><Group><SpotLight radius='5'/></Group><SpotLight/></LOD>\
             <Collision><SpotLight containerField='proxy'/><SpotLight on='FALSE'/></Collision>\
             </Scene></X3D>",
        ),
        (
            "proto.x3d",
            "<X3D version='4.0'><Scene><ProtoDeclare name='Lamp'><ProtoInterface>\
             <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 1'/>\
             <field name='kids' type='MFNode' accessType='inputOutput'><SpotLight/></field>\
             </ProtoInterface><ProtoBody><Transform><IS><connect nodeField='translation' protoField='at'/>\
             <connect nodeField='children' protoField='kids'/></IS></Transform></ProtoBody></ProtoDeclare>\
             <ProtoDeclare name='Two'><ProtoInterface><field name='w' type='SFVec3f' accessType='initializeOnly' value='1 0 0'/>\
             </ProtoInterface><ProtoBody><ProtoInstance name='Lamp'><IS><connect nodeField='at' protoField='w'/></IS>\
             </ProtoInstance></ProtoBody></ProtoDeclare>\
             <ProtoInstance name='Lamp' DEF='A'><fieldValue name='at' value='1 2 3'/></ProtoInstance>\
             <ProtoInstance name='Two'/><Transform><ProtoInstance USE='A'/></Transform></Scene></X3D>",
        ),
        (
            "names.x3d",
            "<X3D version='3.3'><Scene><ProtoDeclare name='Lamp'><ProtoInterface>\
             <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 0'/></ProtoInterface>\
             <ProtoBody><SpotLight DEF='BL'><IS><connect nodeField='location' protoField='at'/></IS>\
             </SpotLight></ProtoBody></ProtoDeclare>\
             <ProtoDeclare name='Outer'><ProtoBody><ProtoInstance DEF='MID' name='Lamp'/></ProtoBody></ProtoDeclare>\
             <ProtoInstance DEF='P1' name='Lamp'><fieldValue name='at' value='1 0 0'/></ProtoInstance>\
             <ProtoInstance DEF='TOP' name='Outer'/><ProtoInstance name='Outer'/>\
             <Transform translation='0 2 0'><ProtoInstance USE='P1'/></Transform>\
             <Switch whichChoice='1'><ProtoInstance DEF='S0' name='Lamp'/><SpotLight DEF='S1'/></Switch>\
             </Scene></X3D>",
        ),
        (
            "skipped.x3d",
            "<X3D version='3.3'><Scene><!-- c --><?pi x?>\
             <ExternProtoDeclare name='E' url='\"lib.x3d#E\" &quot;lib.wrl&quot;'/>\
             <Inline url='&quot;a&amp;b.x3d&quot;' load='true'/>\
             <Script><field name='n' type='SFNode' accessType='initializeOnly'><SpotLight DEF='S'/></field>\
             <![CDATA[ecmascript: function f() { return 1 < 2; }]]></Script>\
             <ROUTE fromNode='a' fromField='b' toNode='c' toField='d'/>\
             <SpotLight USE='S' shadows='true' defaultShadowMap='x'/></Scene></X3D>",
        ),
        (
            "mismatched.x3d",
            "<X3D version='3.3'><Scene><Group><SpotLight intensity='0.5'/></Transform></Scene></X3D>",
        ),
        (
            "truncated.x3d",
            "<X3D version='3.3'><Scene><Transform translation='1 2",
        ),
    ]
}
