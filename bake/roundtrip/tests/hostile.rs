//! The build script baked a scene whose paths, urls and names try to inject cargo directives
//! (`cargo:rustc-env`, `cargo:rustc-cfg`, `cargo:rustc-link-arg`) and source: cargo set
//! nothing, rustc linked, and the source holds the scene's items only.

use spotlight_bake_roundtrip::hostile;

#[test]
#[allow(clippy::assertions_on_constants)] // cfg! is a constant: the point of the test
fn the_scene_set_no_environment_and_no_cfg() {
    assert_eq!(option_env!("INJECTED"), None);
    assert!(!cfg!(injected));
}

#[test]
fn the_source_holds_the_scene_and_the_names_as_written() {
    assert_eq!(hostile::LIGHTS.len(), 2);
    assert_eq!(hostile::POINTS.len(), 2);
    assert_eq!(hostile::NAMES, [Some("*/fn_x()/*\u{202e}"), Some("Own")]);
}
