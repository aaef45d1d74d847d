//! What a bake leaves out, and what it reads: a light that does not compile fails the bake
//! unless the caller lets it be skipped, a strict bake fails on every warning, a missing Inline
//! is watched, and urls name files inside the scene's folder (and allowed folders) only.

use spotlight_bake::{Bake, Error};
use std::fs;
use std::path::{Path, PathBuf};

/// A fresh folder of its own under the system's temporary folder.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("spotlight-bake-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(path: &Path, text: &str) {
    fs::create_dir_all(path.parent().unwrap()).unwrap();
    fs::write(path, text).unwrap();
}

const HEADER: &str = "#VRML V2.0 utf8\n";

#[test]
fn a_light_that_does_not_compile_fails_the_bake_unless_skipped() {
    let dir = folder("invalid");
    let scene = dir.join("stage.wrl");
    write(
        &scene,
        &format!(
            "{HEADER}DEF Good SpotLight {{ location 0 0 1 }}\n\
             DEF Bad SpotLight {{ cutOffAngle 0 }}\n"
        ),
    );
    // Before: a warning, and a rig of one light.
    let e = Bake::new(&scene).generate().unwrap_err();
    assert!(matches!(e, Error::Light { .. }), "{e}");
    assert!(e.to_string().contains("stage.wrl:3:"), "{e}");
    assert!(e.to_string().contains("cutOffAngle"), "{e}");
    let baked = Bake::new(&scene)
        .skip_invalid_lights(true)
        .generate()
        .unwrap();
    assert_eq!(baked.lights, 1);
    let warning = baked
        .directives()
        .into_iter()
        .find(|d| d.starts_with("cargo:warning=") && d.contains("not placed"))
        .expect("a warning naming the light left out");
    assert!(warning.contains("stage.wrl:3:"), "{warning}");
    // Strict: an error either way.
    assert!(Bake::new(&scene)
        .strict(true)
        .skip_invalid_lights(true)
        .generate()
        .is_err());
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn strict_turns_every_loader_warning_into_an_error() {
    let dir = folder("strict");
    let scene = dir.join("stage.wrl");
    write(
        &scene,
        &format!("{HEADER}Inline {{ url \"missing.wrl\" }}\nSpotLight {{}}\n"),
    );
    let lenient = Bake::new(&scene).generate().unwrap();
    assert!(lenient.warnings.iter().any(|w| w.contains("missing.wrl")));
    // Before: a strict bake only warned about the Inline it could not read.
    let e = Bake::new(&scene).strict(true).generate().unwrap_err();
    let Error::Warnings(warnings) = &e else {
        panic!("{e}")
    };
    assert!(
        warnings.iter().any(|w| w.contains("was not resolved")),
        "{warnings:?}"
    );
    assert!(e.to_string().contains("missing.wrl"), "{e}");
    // A file that is not a scene, too.
    write(&dir.join("missing.wrl"), "glTF");
    assert!(Bake::new(&scene).generate().is_ok());
    assert!(Bake::new(&scene).strict(true).generate().is_err());
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_missing_inline_is_watched() {
    let dir = folder("watched");
    let scene = dir.join("stage.wrl");
    write(
        &scene,
        &format!("{HEADER}Inline {{ url \"later/lights.wrl\" }}\n"),
    );
    let target = dir.join("later/lights.wrl");
    // Before: only the scene was watched, so creating the file did not rebuild.
    let baked = Bake::new(&scene).generate().unwrap();
    assert_eq!(baked.lights, 0);
    assert!(baked.paths.contains(&target), "{:?}", baked.paths);
    let line = format!("cargo:rerun-if-changed={}", target.display());
    assert!(
        baked.directives().contains(&line),
        "{:?}",
        baked.directives()
    );
    write(&target, &format!("{HEADER}SpotLight {{}}\n"));
    assert_eq!(Bake::new(&scene).generate().unwrap().lights, 1);
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn urls_name_files_inside_the_scenes_folder_only() {
    let dir = folder("local");
    let secret = dir.join("secret.wrl");
    // Not a scene: its text would be quoted in the loader's error excerpt.
    write(&secret, "#VRML V2.0 utf8\nSpotLight { TOKEN=hunter2 }\n");
    let shared = dir.join("shared/lights.wrl");
    write(&shared, &format!("{HEADER}SpotLight {{}}\n"));
    let scene = dir.join("scenes/stage.wrl");
    let abs = secret.display().to_string();
    write(
        &scene,
        &format!(
            "{HEADER}Inline {{ url \"../secret.wrl\" }}\n\
             Inline {{ url \"{abs}\" }}\n\
             Inline {{ url \"file://{abs}\" }}\n\
             Inline {{ url \"sub/../../secret.wrl\" }}\n\
             Inline {{ url \"link.wrl\" }}\n\
             EXTERNPROTO P [] \"../secret.wrl#P\"\n\
             Inline {{ url \"../shared/lights.wrl\" }}\n\
             Inline {{ url \"own.wrl\" }}\n"
        ),
    );
    write(
        &dir.join("scenes/own.wrl"),
        &format!("{HEADER}SpotLight {{}}\n"),
    );
    #[cfg(unix)]
    std::os::unix::fs::symlink(&secret, dir.join("scenes/link.wrl")).unwrap();
    // Before: every url was read, and the secret's text reached the warnings.
    let baked = Bake::new(&scene).generate().unwrap();
    assert_eq!(baked.lights, 1, "{:?}", baked.warnings);
    let all = baked.warnings.join("\n");
    assert!(!all.contains("hunter2"), "{all}");
    assert!(all.contains("outside the scene's folder"), "{all}");
    for url in [
        "../secret.wrl",
        "sub/../../secret.wrl",
        "../shared/lights.wrl",
    ] {
        assert!(all.contains(&format!("`{url}`")), "{url}: {all}");
    }
    assert!(!baked.paths.contains(&secret), "{:?}", baked.paths);
    assert!(Bake::new(&scene).strict(true).generate().is_err());
    // An allowed folder's files are read.
    let baked = Bake::new(&scene)
        .allow(dir.join("shared"))
        .generate()
        .unwrap();
    assert_eq!(baked.lights, 2, "{:?}", baked.warnings);
    fs::remove_dir_all(&dir).unwrap();
}
