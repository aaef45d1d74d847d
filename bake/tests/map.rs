//! LED maps as mapping tools write them: JSON arrays pretty-printed and on one line, 2D maps,
//! CSV with CRLF, a byte-order mark, quoted headers and extra columns; and the bad ones, each an
//! error naming the LED and where it is written.

use spotlight::I16F16;
use spotlight::{point_from_f64, Point};
use spotlight_bake::map::{parse, At, MapErrorKind};
use spotlight_bake::{LedMap, MapError, Unit};

fn points(text: &str) -> Vec<Point> {
    parse(text, Unit::Metre, 1.0).unwrap_or_else(|e| panic!("{e}"))
}

fn error(text: &str) -> MapError {
    parse(text, Unit::Metre, 1.0).expect_err("a bad map")
}

fn p(x: f64, y: f64, z: f64) -> Point {
    point_from_f64([x, y, z])
}

#[test]
fn pretty_printed_json() {
    let text = "[\n  [0, 0, 0],\n  [0.5, -1.25, 2],\n  [1e-3, 2E+1, -0]\n]\n";
    assert_eq!(
        points(text),
        [p(0.0, 0.0, 0.0), p(0.5, -1.25, 2.0), p(0.001, 20.0, 0.0)]
    );
}

#[test]
fn one_line_json_with_a_bom_and_tabs() {
    let text = "\u{feff}[[1,2,3],\t[4,5,6]]";
    assert_eq!(points(text), [p(1.0, 2.0, 3.0), p(4.0, 5.0, 6.0)]);
}

#[test]
fn a_flat_json_map_has_z_zero() {
    assert_eq!(
        points("[[1, 2], [3, 4]]"),
        [p(1.0, 2.0, 0.0), p(3.0, 4.0, 0.0)]
    );
}

#[test]
fn units_and_scale() {
    let mm = parse("[[1000, -500, 25.4]]", Unit::Millimetre, 1.0).unwrap();
    assert_eq!(mm, [p(1.0, -0.5, 0.0254)]);
    let inch = parse("[[1, 0, 0]]", Unit::Inch, 1.0).unwrap();
    assert_eq!(inch, [p(0.0254, 0.0, 0.0)]);
    let cm = parse("x,y,z\n10,20,30\n", Unit::Centimetre, 2.0).unwrap();
    assert_eq!(cm, [p(0.2, 0.4, 0.6)]);
    // A normalised map scaled to a 4 m stage, mirrored.
    let scaled = parse("[[0.25, 1, 0]]", Unit::Metre, -4.0).unwrap();
    assert_eq!(scaled, [p(-1.0, -4.0, 0.0)]);
    assert_eq!("mm".parse(), Ok(Unit::Millimetre));
    assert!("furlong"
        .parse::<Unit>()
        .unwrap_err()
        .contains("allowed: m, cm, mm, in"));
}

#[test]
fn points_round_to_nearest_in_the_point_format() {
    // 1/3 m is not a multiple of 2^-16: rounded to nearest, as try_point_from_f64 does.
    let got = points("[[0.3333333333333333, 0, 0]]");
    assert_eq!(got[0][0], I16F16::from_bits(21845));
}

#[test]
fn csv_with_crlf_a_bom_an_index_column_and_quotes() {
    let text =
        "\u{feff}index,\"X\", y ,Z,name\r\n0,1.5,2,3,\"left, front\"\r\n\r\n1,-1,0,0.5,right\r\n";
    assert_eq!(points(text), [p(1.5, 2.0, 3.0), p(-1.0, 0.0, 0.5)]);
}

#[test]
fn csv_columns_in_any_order() {
    assert_eq!(points("z,x,y\n3,1,2\n"), [p(1.0, 2.0, 3.0)]);
}

fn at(led: usize, line: usize, column: Option<usize>) -> Option<At> {
    Some(At { led, line, column })
}

#[test]
fn trailing_commas_are_errors() {
    let e = error("[\n  [0, 0, 0],\n  [1, 1, 1],\n]");
    assert_eq!(e.at, at(1, 3, Some(12)));
    assert!(e.to_string().contains("no trailing comma"), "{e}");
    let e = error("[[0, 0, 0,]]");
    assert_eq!(e.at, at(0, 1, Some(10)));
    assert!(e.to_string().contains("no trailing comma"), "{e}");
}

#[test]
fn ragged_json_entries_are_errors() {
    let e = error("[[0, 0, 0],\n [1, 1]]");
    assert_eq!(e.at, at(1, 2, Some(2)));
    assert_eq!(
        e.kind,
        MapErrorKind::Coordinates {
            found: 2,
            first: Some(3)
        }
    );
    assert_eq!(
        e.to_string(),
        "2:2: LED 1: 2 numbers, but the first LED has 3; every entry has the same count"
    );
    let e = error("[[1, 2, 3, 4]]");
    assert!(e.to_string().contains("allowed: [x, y, z]"), "{e}");
}

#[test]
fn non_numbers_and_non_finite_values_are_errors() {
    let e = error("[[0, \"1\", 0]]");
    assert_eq!(e.at, at(0, 1, Some(6)));
    assert!(
        e.to_string().contains("expected a number, found a string"),
        "{e}"
    );
    let e = error("[[0, 0, 0], [NaN, 0, 0]]");
    assert_eq!(e.at, at(1, 1, Some(14)));
    assert!(
        matches!(e.kind, MapErrorKind::NotFinite { axis: 'x', .. }),
        "{e}"
    );
    let e = error("[[0, 1e999, 0]]");
    assert!(e.to_string().contains("y = 1e999 is not finite"), "{e}");
    let e = error("[[0, null, 0]]");
    assert!(e.to_string().contains("found `null`"), "{e}");
    // JSON numbers only: no leading `+`, no `.5`, no hex.
    for bad in [
        "[[+1, 0, 0]]",
        "[[.5, 0, 0]]",
        "[[0x10, 0, 0]]",
        "[[1., 0, 0]]",
    ] {
        assert!(
            matches!(error(bad).kind, MapErrorKind::Json { .. }),
            "{bad}"
        );
    }
    let e = error("x,y,z\n0,0,0\n1,one,2\n");
    assert_eq!(e.at, at(1, 3, None));
    assert_eq!(e.to_string(), "3: LED 1: y = \"one\" is not a number");
    let e = error("x,y,z\n0,inf,0\n");
    assert!(e.to_string().contains("y = inf is not finite"), "{e}");
    let e = error("x,y,z\n0,,0\n");
    assert!(e.to_string().contains("y = \"\" is not a number"), "{e}");
}

#[test]
fn ragged_csv_rows_are_errors_with_their_line() {
    let e = error("i,x,y,z\r\n0,0,0,0\r\n1,0,0\r\n");
    assert_eq!(e.at, at(1, 3, None));
    assert_eq!(
        e.kind,
        MapErrorKind::Ragged {
            found: 3,
            header: 4
        }
    );
    let e = error("x,y,z\n\"0,0,0\n");
    assert!(e.to_string().contains("quoted field does not end"), "{e}");
}

#[test]
fn a_csv_without_a_header_is_an_error() {
    let e = error("0,0,0\n1,1,1\n");
    assert_eq!(e.at, at(0, 1, None));
    assert!(e.to_string().contains("no column `x`"), "{e}");
    assert!(
        e.to_string()
            .contains("header row naming columns x, y and z"),
        "{e}"
    );
    let e = error("x,y,z,x\n0,0,0,0\n");
    assert!(e.to_string().contains("names column `x` twice"), "{e}");
}

#[test]
fn points_out_of_range_are_errors() {
    let e = error("[[0, 0, 0], [32768, 0, 0]]");
    assert_eq!(e.at, at(1, 1, Some(13)));
    assert!(
        e.to_string()
            .contains("(32768, 0, 0) m is outside the point range"),
        "{e}"
    );
    // A huge value is written in exponent form, not in its 309 digits.
    let e = error("[[1e308, 0, 0]]");
    assert!(e.to_string().contains("(1e308, 0, 0) m is outside"), "{e}");
    // In range in mm, out of range once scaled.
    assert!(parse("[[1000, 0, 0]]", Unit::Millimetre, 1.0).is_ok());
    let e = parse("[[1000, 0, 0]]", Unit::Millimetre, 40000.0).unwrap_err();
    assert!(
        e.to_string().contains("check the map's unit and scale"),
        "{e}"
    );
    assert!(parse("[[0, -32768, 0]]", Unit::Metre, 1.0).is_ok());
}

#[test]
fn structure_errors() {
    assert!(error("[]").to_string().contains("holds no LED"));
    assert!(error("x,y,z\r\n").to_string().contains("holds no LED"));
    let e = error("[[0, 0, 0]] extra");
    assert!(
        e.to_string().contains("expected the end of the file"),
        "{e}"
    );
    let e = error("[[0, 0, 0]");
    assert!(e.to_string().contains("found the end of the file"), "{e}");
    let e = error("[{\"x\": 0}]");
    assert!(e.to_string().contains("the start of an LED"), "{e}");
    assert!(parse("[[0, 0, 0]]", Unit::Metre, 0.0).is_err());
    assert!(parse("[[0, 0, 0]]", Unit::Metre, f64::NAN).is_err());
}

#[test]
fn files_are_named_in_errors() {
    let dir = std::env::temp_dir().join(format!("spotlight-bake-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("leds.csv");
    std::fs::write(&path, "x,y,z\n0,0\n").unwrap();
    let e = LedMap::new(&path).read().unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "{}:2: LED 0: 2 fields, but the header has 3; every row has as many",
            path.display()
        )
    );
    std::fs::write(&path, [0xff, 0xfe, 0x00]).unwrap();
    assert!(LedMap::new(&path)
        .read()
        .unwrap_err()
        .to_string()
        .contains("not UTF-8"));
    let missing = LedMap::new(dir.join("missing.json")).read().unwrap_err();
    assert!(matches!(missing.kind, MapErrorKind::Io(_)), "{missing}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Whether an error's message is one printable line of about `limit` characters at most.
fn bounded(e: &MapError, limit: usize) -> bool {
    let s = e.to_string();
    s.chars().count() <= limit && !s.chars().any(|c| c.is_control())
}

#[test]
fn a_40_mb_one_line_csv_gives_a_short_error() {
    // Before: the header error quoted the whole line (62.9 MB for 40 MB).
    let line = "name,".repeat(8 << 20);
    let e = error(&line);
    assert!(matches!(e.kind, MapErrorKind::Header(_)), "{e}");
    assert!(bounded(&e, 300), "{} characters", e.to_string().len());
    assert!(e.to_string().contains("no column `x`"), "{e}");
    // An unterminated quote on a long line, too.
    let e = error(&format!("x,y,z\n\"{}", "0".repeat(1 << 20)));
    assert!(bounded(&e, 300), "{} characters", e.to_string().len());
}

#[test]
fn cr_only_line_ends_are_line_ends() {
    // Before: one line, so a header error echoing the whole file with its carriage returns.
    assert_eq!(
        points("x,y,z\r0,0,0\r1,2,3\r"),
        [p(0.0, 0.0, 0.0), p(1.0, 2.0, 3.0)]
    );
    let e = error("x,y,z\r0,0,0\r\r1,one,2\r");
    assert_eq!(e.at, at(1, 4, None));
    // Mixed line ends count once each, in both forms.
    let e = error("x,y,z\r\n0,0,0\n1,1,1\r1,x,1\r\n");
    assert_eq!(e.at, at(2, 4, None));
    let e = error("[\r  [0, 0, 0],\r\n  [1, 1]\n]");
    assert_eq!(e.at, at(1, 3, Some(3)));
    let e = error("[[0, 0, 0],\r[1, 1, 1],\r[32768, 0, 0]]");
    assert_eq!(e.at, at(2, 3, Some(1)));
}

#[test]
fn control_characters_and_escape_sequences_are_shown_escaped() {
    // Before: printed as they are, so a terminal ran them.
    let e = error("\u{1b}[2J\u{1b}[31mX,y,z\n0,0,0\n");
    assert!(bounded(&e, 300), "{e}");
    assert!(e.to_string().contains("\\u{1b}[2J\\u{1b}[31mX"), "{e}");
    let e = error("x,y,z\n0,\u{1b}]0;owned\u{7},0\n");
    assert!(bounded(&e, 300), "{e}");
    assert!(e.to_string().contains("\\u{1b}]0;owned\\u{7}"), "{e}");
    let e = error("[[0, \u{1b}, 0]]");
    assert!(e.to_string().contains("found `\\u{1b}`"), "{e}");
    let e = error("x,y,z\n\"0\"\r\u{9b}2J,0,0\n");
    assert!(bounded(&e, 300), "{e}");
    let e = parse("[[0, 0]", Unit::Metre, 1.0).unwrap_err();
    let named = MapError {
        file: "leds\nfn injected() {}\n.json".into(),
        ..e
    };
    assert!(bounded(&named, 300), "{named}");
    assert!(named
        .to_string()
        .starts_with("leds\\nfn injected() {}\\n.json:1:8: "));
}

#[test]
fn a_million_digit_number_is_shortened() {
    // Before: all 10⁶ digits were printed.
    let digits = "7".repeat(1_000_000);
    for text in [
        format!("[[0, {digits}, 0]]"),
        format!("x,y,z\n0,{digits},0\n"),
        format!("x,y,z\n0,{digits}x,0\n"),
    ] {
        let e = error(&text);
        assert!(
            matches!(
                e.kind,
                MapErrorKind::NotFinite { axis: 'y', .. }
                    | MapErrorKind::NotANumber { axis: 'y', .. }
            ),
            "{e}"
        );
        assert!(bounded(&e, 300), "{} characters", e.to_string().len());
        assert!(e.to_string().contains("(1000"), "{e}");
    }
}

#[test]
fn a_large_json_map_reads_in_linear_time() {
    // Before: each LED's line and column were found by rescanning the text from its start, so
    // 10⁵ LEDs took minutes (an error at the last one, too). Debug builds take well under 20 s.
    let n = 100_000;
    let mut text = String::from("[\n");
    for i in 0..n {
        text += &format!("  [{}, {}, 0.5],\n", i % 1000, i / 1000);
    }
    let start = std::time::Instant::now();
    let e = error(&format!("{text}  [1, 2]\n]"));
    assert_eq!(e.at, at(n, n + 2, Some(3)));
    text += "  [0, 0, 0]\n]";
    assert_eq!(points(&text).len(), n + 1);
    let elapsed = start.elapsed();
    assert!(elapsed.as_secs() < 20, "{elapsed:?}");
}

#[test]
fn arrays_and_objects_for_a_coordinate_are_named() {
    let e = error("[[0, [1], 0]]");
    assert!(e.to_string().contains("found an array"), "{e}");
    let e = error("[[0, {\"y\": 1}, 0]]");
    assert!(e.to_string().contains("found an object"), "{e}");
    assert_eq!(e.at, at(0, 1, Some(6)));
}

#[test]
fn doubled_quotes_in_quoted_csv_fields_are_quotes() {
    let text = "x,y,z,\"say \"\"hi\"\", or \"\"bye\"\"\"\n1,\"2\",3,\"a \"\"b\"\", c\"\n";
    assert_eq!(points(text), [p(1.0, 2.0, 3.0)]);
    // The quote's name is read with its quotes: a header naming `"x"` has no column x.
    let e = error("\"\"\"x\"\"\",y,z\n0,0,0\n");
    assert!(e.to_string().contains("it names: \"x\", y, z"), "{e}");
}

#[test]
fn a_map_keeps_its_path_unit_and_scale() {
    let dir = std::env::temp_dir().join(format!("spotlight-bake-units-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("leds.csv");
    std::fs::write(&file, "x,y,z\n1,2,-4\n").unwrap();
    let map = LedMap::new(&file).unit(Unit::Inch).scale(-2.5);
    assert_eq!(map.path(), file);
    let inch = -2.5 * 0.0254;
    assert_eq!(map.read().unwrap(), [p(inch, 2.0 * inch, -4.0 * inch)]);
    // Metres and a scale of 1 unless the map says otherwise.
    assert_eq!(LedMap::new(&file).read().unwrap(), [p(1.0, 2.0, -4.0)]);
    std::fs::remove_dir_all(&dir).unwrap();
}
