//! Nesting on the host: bounded only by [`Options::depth`], whose host default
//! ([`Options::HOST`]) is 1 024 levels: loaded at the limit and refused cleanly, never
//! overflowing, at 10 000 levels, on the stack [`Options::HOST_STACK`] states (8 MiB, a main
//! thread's); on a 2 MiB stack (a test thread's default) with the limit that stack holds
//! (256). Grouping nodes in both encodings, PROTO instances nesting through their bodies, a
//! DEF/USE chain in the graph, skipped values' brackets and skipped XML elements.
#![cfg(feature = "alloc")]

use spotlight_scene::{Options, SceneError, SceneErrorKind, VecScene};

/// A test thread's default stack.
const TEST_STACK: usize = 2 << 20;

/// Loads `text` with `options` on a thread with the stack [`Options::HOST`] needs.
fn load(text: String, options: Options) -> Result<usize, Box<SceneError>> {
    load_on(Options::HOST_STACK, text, options)
}

/// Loads `text` with `options` on a thread with a `stack`-byte stack: its lights, or the error.
fn load_on(stack: usize, text: String, options: Options) -> Result<usize, Box<SceneError>> {
    std::thread::Builder::new()
        .stack_size(stack)
        .spawn(move || {
            let source = spotlight_scene::Source {
                name: "deep",
                bytes: text.as_bytes(),
            };
            let mut ws = spotlight_scene::VecWorkspace::new();
            let scene = VecScene::<8>::load_with(
                source,
                options,
                &mut spotlight_scene::NoResolver,
                &mut ws,
            )
            .map_err(Box::new)?;
            Ok(scene.lights().len())
        })
        .unwrap()
        .join()
        .unwrap()
}

/// A light under `levels - 1` nested Transforms (the light its own level).
fn classic(levels: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\n");
    for _ in 1..levels {
        s += "Transform { translation 0 0 1 children [\n";
    }
    s += "SpotLight {}\n";
    for _ in 1..levels {
        s += "] }\n";
    }
    s
}

fn xml(levels: usize) -> String {
    let mut s = String::from("<X3D version='3.3'><Scene>\n");
    for _ in 1..levels {
        s += "<Transform translation='0 0 1'>\n";
    }
    s += "<SpotLight/>\n";
    for _ in 1..levels {
        s += "</Transform>\n";
    }
    s + "</Scene></X3D>\n"
}

/// `levels` PROTOs, each one's body an instance of the one before, the first a light: an
/// instance of the last nests `levels` instances.
fn protos(levels: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\nPROTO P0 [] { SpotLight {} }\n");
    for i in 1..levels {
        s += &format!(
            "PROTO P{i} [] {{ Transform {{ children P{} {{}} }} }}\n",
            i - 1
        );
    }
    s + &format!("P{} {{}}\n", levels - 1)
}

/// A DEF/USE chain: `groups` Transforms, each USEing the one before.
fn chain(groups: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\nDEF G0 Transform { children SpotLight {} }\n");
    for i in 1..groups {
        s += &format!("DEF G{i} Transform {{ children USE G{} }}\n", i - 1);
    }
    s
}

/// A light and an unknown field whose value nests `levels` brackets (skipped, leniently).
fn brackets(levels: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\nSpotLight { madeUp ");
    s += &"[ { ".repeat(levels / 2);
    s += &"} ] ".repeat(levels / 2);
    s + "}\n"
}

/// A light and `levels` elements nested in the head's `meta`, which the loader skips.
fn elements(levels: usize) -> String {
    let mut s = String::from("<X3D version='3.3'><head><meta>\n");
    s += &"<madeUp>".repeat(levels);
    s += &"</madeUp>".repeat(levels);
    s + "</meta></head><Scene><SpotLight/></Scene></X3D>\n"
}

fn too_deep(result: Result<usize, Box<SceneError>>, limit: usize) {
    let e = result.expect_err("deeper than the limit loads");
    assert_eq!(e.kind(), SceneErrorKind::TooDeep, "{e}");
    assert_eq!(e.limit(), Some(limit), "{e}");
}

#[test]
fn the_host_default_is_1024_levels() {
    assert_eq!(Options::HOST.depth_limit(), 1024);
    assert_eq!(Options::HOST_DEPTH, 1024);
}

#[test]
fn grouping_nodes_load_to_the_limit_and_are_refused_beyond_it_in_both_encodings() {
    let host = Options::HOST;
    assert_eq!(load(classic(1024), host).unwrap(), 1);
    too_deep(load(classic(1025), host), 1024);
    too_deep(load(classic(10_000), host), 1024);
    assert_eq!(load(xml(1024), host).unwrap(), 1);
    too_deep(load(xml(1025), host), 1024);
    too_deep(load(xml(10_000), host), 1024);
}

#[test]
fn a_test_threads_stack_holds_256_levels_and_refuses_deeper_cleanly() {
    let small = Options::HOST.depth(256);
    let on_2_mib = |text| load_on(TEST_STACK, text, small);
    assert_eq!(on_2_mib(classic(256)).unwrap(), 1);
    too_deep(on_2_mib(classic(10_000)), 256);
    assert_eq!(on_2_mib(xml(256)).unwrap(), 1);
    too_deep(on_2_mib(xml(10_000)), 256);
    too_deep(on_2_mib(protos(10_000)), 256);
    too_deep(on_2_mib(chain(10_000)), 256);
    too_deep(on_2_mib(elements(10_000)), 256);
    assert_eq!(
        on_2_mib(brackets(10_000)).unwrap_err().kind(),
        SceneErrorKind::TooDeep
    );
}

#[test]
fn the_limit_is_the_callers() {
    let shallow = Options::HOST.depth(8);
    assert_eq!(load(classic(8), shallow).unwrap(), 1);
    too_deep(load(classic(9), shallow), 8);
    too_deep(load(xml(9), shallow), 8);
    // The firmware's default stays 32.
    too_deep(load(classic(33), Options::new()), 32);
}

#[test]
fn proto_instances_nest_to_the_limit() {
    // Each PROTO level is an instance and a Transform: two levels.
    assert_eq!(load(protos(500), Options::HOST).unwrap(), 1);
    too_deep(load(protos(5_000), Options::HOST), 1024);
}

#[test]
fn a_use_chain_is_as_deep_as_it_places() {
    assert_eq!(load(chain(1023), Options::HOST).unwrap(), 1023);
    too_deep(load(chain(10_000), Options::HOST), 1024);
}

#[test]
fn skipped_brackets_and_elements_nest_to_the_limit() {
    assert_eq!(load(brackets(1024), Options::HOST).unwrap(), 1);
    too_deep(load(brackets(10_000), Options::HOST), 1024);
    // Deeper than the limit set, when it is deep, and never less than 128.
    assert_eq!(load(brackets(128), Options::new()).unwrap(), 1);
    too_deep(load(brackets(130), Options::new()), 128);
    let deeper = Options::HOST.depth(100_000);
    assert_eq!(load(brackets(50_000), deeper).unwrap(), 1);
    assert_eq!(load(elements(1023), Options::HOST).unwrap(), 1);
    too_deep(load(elements(10_000), Options::HOST), 1024);
    assert_eq!(load(elements(20_000), deeper).unwrap(), 1);
}
