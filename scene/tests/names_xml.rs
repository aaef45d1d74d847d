//! Names as the spec gives them, in the XML encoding: a `ProtoInstance`'s DEF names the light
//! that is its body's first node; for nested instances the outermost instance's DEF; the body's
//! own DEF only where no instance is named. `placed_by` (the chain) names each instance with its
//! DEF. Placements are checked against the f64 oracle. (The classic rules: `names.rs`.)
#![cfg(feature = "xml")]
#![allow(clippy::approx_constant)] // the spec's literal angles, as files are written

mod support;
use support::names::{
    assert_key_and_inside, assert_left_and_its_use, assert_outermost_names, assert_p1_p2_and_bl,
    assert_rig_and_its_use,
};
use support::{at, chains, load, load_files, names, x3d, Files};

/// `Lamp`: a SpotLight DEF'd `BL` at the interface's `at`.
const LAMP: &str = "<ProtoDeclare name='Lamp'><ProtoInterface>\
    <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 0'/></ProtoInterface>\
    <ProtoBody><SpotLight DEF='BL'><IS><connect nodeField='location' protoField='at'/></IS>\
    </SpotLight></ProtoBody></ProtoDeclare>\n";

#[test]
fn a_proto_instances_def_names_the_light_that_is_its_first_node() {
    let text = x3d(
        "3.3",
        &format!(
            "{LAMP}<ProtoInstance DEF='P1' name='Lamp'><fieldValue name='at' value='1 0 0'/></ProtoInstance>\n\
             <ProtoInstance DEF='P2' name='Lamp'><fieldValue name='at' value='2 0 0'/></ProtoInstance>\n\
             <ProtoInstance name='Lamp'><fieldValue name='at' value='3 0 0'/></ProtoInstance>"
        ),
    );
    let scene = load(&text);
    assert_eq!(
        chains(&scene),
        [
            format!(
                "PROTO Lamp DEF P1 at {}",
                at(&text, "<ProtoInstance DEF='P1'")
            ),
            format!(
                "PROTO Lamp DEF P2 at {}",
                at(&text, "<ProtoInstance DEF='P2'")
            ),
            format!("PROTO Lamp at {}", at(&text, "<ProtoInstance name='Lamp'>")),
        ]
    );
    assert_p1_p2_and_bl(&scene);
}

#[test]
fn a_body_without_a_def_takes_the_instances_name() {
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='Lamp'><ProtoBody><SpotLight/></ProtoBody></ProtoDeclare>\
         <ProtoInstance DEF='Left' name='Lamp'/><ProtoInstance name='Lamp'/>",
    );
    assert_eq!(names(&load(&text)), [Some("Left"), None]);
}

#[test]
fn nested_instances_take_the_outermost_instances_def() {
    let text = x3d(
        "3.3",
        &format!(
            "{LAMP}<ProtoDeclare name='Outer'><ProtoInterface>\
             <field name='p' type='SFVec3f' accessType='initializeOnly' value='0 0 7'/></ProtoInterface>\
             <ProtoBody><ProtoInstance DEF='MID' name='Lamp'><IS><connect nodeField='at' protoField='p'/></IS>\
             </ProtoInstance></ProtoBody></ProtoDeclare>\n\
             <ProtoDeclare name='Top'><ProtoBody><ProtoInstance name='Outer'/></ProtoBody></ProtoDeclare>\n\
             <ProtoInstance DEF='TOP' name='Outer'><fieldValue name='p' value='1 2 3'/></ProtoInstance>\n\
             <ProtoInstance name='Outer'><fieldValue name='p' value='4 5 6'/></ProtoInstance>\n\
             <ProtoInstance DEF='T3' name='Top'/>\n\
             <ProtoInstance name='Top' class='unnamed'/>"
        ),
    );
    let scene = load(&text);
    let inner = format!(
        "PROTO Lamp DEF MID at {}",
        at(&text, "<ProtoInstance DEF='MID'")
    );
    let body = format!(
        "PROTO Outer at {}",
        at(&text, "<ProtoInstance name='Outer'/>")
    );
    assert_eq!(
        chains(&scene),
        [
            format!(
                "PROTO Outer DEF TOP at {} > {inner}",
                at(&text, "<ProtoInstance DEF='TOP'")
            ),
            format!(
                "PROTO Outer at {} > {inner}",
                at(&text, "<ProtoInstance name='Outer'><")
            ),
            format!(
                "PROTO Top DEF T3 at {} > {body} > {inner}",
                at(&text, "<ProtoInstance DEF='T3'")
            ),
            format!(
                "PROTO Top at {} > {body} > {inner}",
                at(&text, "<ProtoInstance name='Top' class")
            ),
        ]
    );
    assert_outermost_names(&scene);
}

#[test]
fn an_instance_whose_first_node_is_a_transform_names_the_transform_not_the_light() {
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='Rig'><ProtoBody>\
         <Transform translation='1 0 0' rotation='0 1 0 1.5707963'>\
         <SpotLight DEF='Spot' location='0 0 1'/></Transform></ProtoBody></ProtoDeclare>\n\
         <ProtoInstance DEF='R1' name='Rig'/>\n\
         <Transform scale='2 2 2'><ProtoInstance USE='R1'/></Transform>",
    );
    let scene = load(&text);
    let rig = format!(
        "PROTO Rig DEF R1 at {}",
        at(&text, "<ProtoInstance DEF='R1'")
    );
    let used = format!("USE R1 at {}", at(&text, "<ProtoInstance USE"));
    assert_eq!(chains(&scene), [rig.clone(), format!("{used} > {rig}")]);
    assert_rig_and_its_use(&scene);
}

#[test]
fn a_use_of_a_named_instance_places_it_again_under_its_name() {
    let text = x3d(
        "3.3",
        "<ProtoDeclare name='Lamp'><ProtoBody><SpotLight DEF='BL' direction='1 0 0'/></ProtoBody>\
         </ProtoDeclare>\n<ProtoInstance DEF='Left' name='Lamp'/>\n\
         <Transform translation='0 5 0' rotation='0 0 1 1.5707963'><ProtoInstance USE='Left'/></Transform>",
    );
    let scene = load(&text);
    assert_left_and_its_use(&scene);
}

#[test]
fn an_extern_proto_instances_def_names_its_light() {
    let lib = x3d(
        "3.3",
        "<ProtoDeclare name='Lamp'><ProtoInterface>\
         <field name='i' type='SFFloat' accessType='initializeOnly' value='1'/></ProtoInterface>\
         <ProtoBody><SpotLight DEF='Inside'><IS><connect nodeField='intensity' protoField='i'/></IS>\
         </SpotLight></ProtoBody></ProtoDeclare>",
    );
    let text = x3d(
        "3.3",
        "<ExternProtoDeclare name='Lamp' url='\"lib.x3d#Lamp\"'>\
         <field name='i' type='SFFloat' accessType='initializeOnly'/></ExternProtoDeclare>\n\
         <ProtoInstance DEF='Key' name='Lamp'><fieldValue name='i' value='0.5'/></ProtoInstance>\n\
         <Transform translation='0 0 2'><ProtoInstance name='Lamp'/></Transform>",
    );
    let mut files = Files::new(&[("lib.x3d", &lib)]);
    let scene = load_files(&text, &mut files, true).unwrap();
    assert_eq!(
        chains(&scene)[0],
        format!(
            "PROTO Lamp DEF Key at main.wrl:{}",
            at(&text, "<ProtoInstance DEF='Key'")
        )
    );
    assert_key_and_inside(&scene);
}
