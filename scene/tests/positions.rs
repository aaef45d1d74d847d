//! `Positions` gives each origin's line and column, and shows origins and chains, exactly as
//! `Origin` and `Chain` do (it only finds each file's lines once).
#![cfg(feature = "alloc")]

use spotlight_scene::{Positions, VecScene};

#[test]
fn positions_agree_with_origins_and_chains() {
    let text = "#VRML V2.0 utf8\n# é comment\nPROTO Lamp [ ] { SpotLight { } }\n\
                DEF R Transform { children [\n  DEF P Lamp { }\n  \u{e9}\u{e9} SpotLight { }\n] }\n\
                Group { children USE R }\n"
        .replace("\u{e9}\u{e9} ", "");
    let scene = VecScene::<8>::load(&text).unwrap();
    let positions = Positions::new();
    assert_eq!(scene.lights().len(), 4);
    for placed in scene.lights() {
        assert_eq!(
            positions.line_column(&placed.origin),
            placed.origin.line_column()
        );
        assert_eq!(
            positions.origin(&placed.origin).to_string(),
            placed.origin.to_string()
        );
        assert_eq!(
            positions.chain(&placed.chain).to_string(),
            placed.chain.to_string()
        );
        for step in placed.chain.steps() {
            assert_eq!(positions.line_column(&step.at), step.at.line_column());
        }
    }
    // A column counts characters: the comment's é is one.
    let source = "#VRML V2.0 utf8\n\u{e9}\u{e9} SpotLight { }\n".replace('\u{e9}', "#");
    let scene = VecScene::<8>::load(&source).unwrap();
    assert_eq!(scene.lights().len(), 0);
    let source = "#VRML V2.0 utf8\n#\u{e9}\nSpotLight { } SpotLight { }\n";
    let scene = VecScene::<8>::load(source).unwrap();
    let last = &scene.lights()[1].origin;
    assert_eq!(positions.line_column(last), (3, 15));
    assert_eq!(positions.line_column(last), last.line_column());
}
