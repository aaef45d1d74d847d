//! Scenes baked by this crate's build script with `spotlight-bake`, each in its own module, for
//! the tests in `tests/` to compare with the same files loaded and compiled at run time.
//!
//! - [`stage`]: `examples/scenes/stage.wrl` in the `fast` tier, with a CSV LED map in
//!   centimetres;
//! - [`stage_precise`]: the same scene in the `precise` tier;
//! - [`inline`]: an X3D (XML) scene that inlines a gzip-compressed copy of the stage under a
//!   non-uniform scale, beside a light of its own, with a JSON map in millimetres scaled by 2;
//! - [`hard`]: two hard cones that do not attenuate, `fast`: its tier has no part of the model;
//! - [`hostile`]: a scene whose paths, urls and names hold newlines, `cargo:` lines, `*/`, quotes
//!   and escape sequences, with a map whose path does too.

/// `examples/scenes/stage.wrl`, `fast`, with `stage.csv`.
pub mod stage {
    include!(concat!(env!("OUT_DIR"), "/stage.rs"));
}

/// `examples/scenes/stage.wrl`, `precise`.
pub mod stage_precise {
    include!(concat!(env!("OUT_DIR"), "/stage_precise.rs"));
}

/// `inline.x3d` (written by the build script), `fast`, with `inline.json`.
pub mod inline {
    include!(concat!(env!("OUT_DIR"), "/inline.rs"));
}

/// `hard.wrl` (written by the build script), `fast`.
pub mod hard {
    include!(concat!(env!("OUT_DIR"), "/hard.rs"));
}

/// The build script's hostile scene (two lights, two points): its source declares the baked
/// items and nothing else, so the `injected` below is the only one.
pub mod hostile {
    include!(concat!(env!("OUT_DIR"), "/hostile.rs"));

    /// What the scene's paths try to declare: a second one would not compile.
    #[allow(dead_code)]
    fn injected() {}
}
