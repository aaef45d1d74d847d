//! What the scene tests share: the f64 placement oracle, and loading with a resolver of fixed
//! texts. Each test file uses the part it needs.
#![allow(dead_code)]

pub mod choices;
pub mod intensity;
pub mod names;
pub mod oracle;

use spotlight::Placed;
use spotlight_scene::{Options, PlacedLight, Resolver, Scene, SceneError, Source, Workspace};
use std::collections::HashMap;

/// A resolver serving fixed texts by url, recording every (base, url) it is asked for.
#[derive(Default)]
pub struct Files<'a> {
    pub files: HashMap<&'a str, &'a str>,
    pub asked: Vec<(String, String)>,
}

impl<'a> Files<'a> {
    pub fn new(files: &[(&'a str, &'a str)]) -> Self {
        Files {
            files: files.iter().copied().collect(),
            asked: Vec::new(),
        }
    }
}

impl<'a> Resolver<'a> for Files<'a> {
    fn resolve(&mut self, base: &str, url: &str) -> Option<Source<'a>> {
        self.asked.push((base.to_string(), url.to_string()));
        let (&name, &text) = self.files.get_key_value(url)?;
        Some(Source {
            name,
            bytes: text.as_bytes(),
        })
    }
}

/// Loads `main` (named `main.wrl`) with `files` resolvable and the given strictness.
#[allow(clippy::result_large_err)] // SceneError is the crate's
pub fn load_files<'a>(
    main: &'a str,
    files: &mut Files<'a>,
    strict: bool,
) -> Result<Scene<'a, 16, 16>, SceneError> {
    Scene::<16, 16>::load_with(
        Source::new("main.wrl", main),
        Options::new().strict(strict),
        files,
        &mut Workspace::<64, 64>::new(),
    )
}

/// Loads `text` leniently without a resolver; panics with the error and the text.
pub fn load(text: &str) -> Scene<'_, 16, 16> {
    match Scene::<16, 16>::load(text) {
        Ok(scene) => scene,
        Err(e) => panic!("{e}\n{text}"),
    }
}

/// Component-wise closeness, 1e-5 relative (absolute below magnitude 1).
pub fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= 1e-5 * y.abs().max(1.0))
}

/// Asserts a placed light's world location and direction.
#[track_caller]
pub fn assert_placed(light: &PlacedLight, location: [f64; 3], direction: [f64; 3]) {
    let (l, d) = (light.world_location(), light.world_direction());
    assert!(
        close(l, location),
        "world location {l:?}, want {location:?}"
    );
    assert!(
        close(d, direction),
        "world direction {d:?}, want {direction:?}"
    );
}

/// Asserts a placed light against the oracle: `m` applied to the light's own location and
/// direction, as written in the file (`location`, `direction`).
#[track_caller]
pub fn assert_oracle(light: &PlacedLight, m: &oracle::M, location: [f64; 3], direction: [f64; 3]) {
    assert_placed(
        light,
        oracle::point(m, location),
        oracle::direction(m, direction),
    );
}

/// The lights' names, in scene order.
pub fn names<'a>(scene: &Scene<'a, 16, 16>) -> Vec<Option<&'a str>> {
    scene.lights().iter().map(|l| l.name).collect()
}

/// The lights' placement chains as the checker prints them (`placed_by`).
pub fn chains(scene: &Scene<'_, 16, 16>) -> Vec<String> {
    scene.lights().iter().map(|l| l.chain.to_string()).collect()
}

/// The 1-based line and character column of the first occurrence of `needle` in `text`.
#[track_caller]
pub fn position_of(text: &str, needle: &str) -> (u32, u32) {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in text"));
    let before = &text[..at];
    let line = 1 + before.matches('\n').count();
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = 1 + before[line_start..].chars().count();
    (line as u32, column as u32)
}

/// `line:column` of the first `needle` in `text`, as a step or warning prints it.
pub fn at(text: &str, needle: &str) -> String {
    let (line, column) = position_of(text, needle);
    format!("{line}:{column}")
}

/// An X3D XML document of `version` whose Scene holds `scene`.
pub fn x3d(version: &str, scene: &str) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 3.3//EN\" \"https://www.web3d.org/specifications/x3d-3.3.dtd\">\n\
         <X3D profile='Immersive' version='{version}' xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' \
         xsd:noNamespaceSchemaLocation='https://www.web3d.org/specifications/x3d-3.3.xsd'>\n\
         <head><meta name='title' content='test'/><component name='Lighting' level='3'/></head>\n\
         <Scene>\n{scene}\n</Scene>\n</X3D>\n"
    )
}

/// Checks a loaded light's evaluation at world points whose light arriving is known by hand
/// (`expected`: point, min(1, on × attenuation × spot × intensity)): the f64 reference gives it,
/// and every tier and float backend lies within its contract there (`testkit::within_contract`,
/// whose light tolerance is q × intensity above 1) and saturates at full output where it is 1.
#[track_caller]
pub fn assert_evaluates(placed: &PlacedLight, expected: &[([f64; 3], f64)]) {
    use spotlight::float::{LibmLight, MicromathLight};
    use spotlight::{fast::Fast, precise::Precise, Evaluate, Light};
    fn tier<E: Evaluate>(placed: &PlacedLight, p: [f64; 3], want: f64) {
        let compiled = E::compile_placed(&placed.light, &placed.ancestors)
            .unwrap_or_else(|e| panic!("{}: {e}", E::NAME));
        testkit::within_contract(&compiled, &placed.light, &placed.ancestors, p)
            .unwrap_or_else(|why| panic!("{why} at {p:?}"));
        let got = E::to_f64(compiled.at(spotlight::point_from_f64(p)));
        if want == 1.0 {
            assert_eq!(got, 1.0, "{}: saturated at {p:?}", E::NAME);
        }
    }
    for &(p, want) in expected {
        let reference = placed.reference_color(p).unwrap()[0];
        assert!(
            (reference - want).abs() < 1e-6,
            "reference {reference} at {p:?}, want {want}"
        );
        tier::<Light<Fast>>(placed, p, want);
        tier::<Light<Precise>>(placed, p, want);
        tier::<LibmLight>(placed, p, want);
        tier::<MicromathLight>(placed, p, want);
    }
}
