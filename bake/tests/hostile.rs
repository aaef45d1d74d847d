//! Files that try to inject cargo directives or source through the bake: newlines, `cargo:`
//! prefixes, `*/`, quotes, terminal escapes and bidirectional overrides in every path, url and
//! name. Every `cargo:` line is one line, and every name or path in the source is a string
//! literal or an escaped comment. (`spotlight-bake-roundtrip` bakes such a scene in its build
//! script, so cargo and rustc read the result too.)
#![cfg(unix)]

use spotlight_bake::{Bake, LedMap};
use std::fs;
use std::path::PathBuf;

const PAYLOAD: &str = "\ncargo:rustc-env=INJECTED=x\r\ncargo:rustc-cfg=injected\n\
                       cargo:rustc-link-arg=-Wl,--bogus\nfn injected() {}\n \"q\" '\u{1b}[2J\u{85}\u{2028}\u{202e}\\n*";

/// A folder of its own under the system's temporary folder.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("spotlight-bake-{name}-{}", std::process::id()))
        .join(format!("hostile{PAYLOAD}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn percent_encoded(s: &str) -> String {
    s.bytes()
        .map(|b| match b {
            b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'.' => char::from(b).to_string(),
            b => format!("%{b:02X}"),
        })
        .collect()
}

/// Whether `line` is one line a build script may print.
fn one_line(line: &str) -> bool {
    !line.contains(['\n', '\r', '\u{1b}', '\u{85}', '\u{2028}', '\u{202e}'])
}

#[test]
fn no_file_reaches_cargo_or_rustc_unescaped() {
    let dir = folder("inject");
    let included = format!("inc{PAYLOAD}.wrl");
    fs::write(
        dir.join(&included),
        "#VRML V2.0 utf8\nDEF */fn_x()/*\u{202e} SpotLight { location 0 0 1 }\n",
    )
    .unwrap();
    let scene = dir.join(format!("scene{PAYLOAD}.wrl"));
    fs::write(
        &scene,
        format!(
            "#VRML V2.0 utf8\n\
             Inline {{ url \"nothere\ncargo:rustc-env=INJECTED=x\ncargo:rustc-cfg=injected\n\" }}\n\
             Inline {{ url \"{}\" }}\n\
             EXTERNPROTO P [] \"proto\ncargo:rustc-link-arg=-Wl,--bogus\n\u{1b}[2J#P\"\n\
             DEF Own SpotLight {{ location 1 0 1 }}\n",
            percent_encoded(&included)
        ),
    )
    .unwrap();
    let map = dir.join(format!("leds{PAYLOAD}.json"));
    fs::write(&map, "[[0, 0, 0], [1, 0, 0]]").unwrap();
    let baked = Bake::new(&scene)
        .map(LedMap::new(&map))
        .generate()
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(baked.lights, 2);
    assert!(baked.paths.contains(&scene) && baked.paths.contains(&map));
    assert!(baked.paths.len() >= 5, "{:?}", baked.paths);
    let directives = baked.directives();
    assert!(directives.len() >= baked.paths.len() + 2, "{directives:#?}");
    for line in &directives {
        assert!(one_line(line), "{line:?}");
        assert!(
            line.starts_with("cargo:rerun-if-changed=") || line.starts_with("cargo:warning="),
            "{line:?}"
        );
        if let Some(path) = line.strip_prefix("cargo:rerun-if-changed=") {
            assert!(std::path::Path::new(path).exists(), "{path}");
        }
    }
    // The lines of the source are its items' and their comments: the payload's `fn` is in a
    // comment, escaped, and the names are string literals.
    for line in baked.source.lines() {
        assert!(one_line(line), "{line:?}");
        let code = line.trim_start();
        assert!(
            code.starts_with("//")
                || code.starts_with("Err(_) => panic!(\"")
                || !code.contains("injected"),
            "{line:?}"
        );
    }
    assert!(
        baked.source.contains(r#"Some("*/fn_x()/*\u{202e}")"#),
        "{}",
        baked.source
    );
    fs::remove_dir_all(dir.parent().unwrap()).unwrap();
}
