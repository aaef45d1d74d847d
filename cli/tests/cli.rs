//! The `spotlight` command end to end, on files written into a temporary directory:
//! gzip-compressed Inlines, EXTERNPROTOs, unresolvable urls, `--strict`, near-miss fields, `strip`
//! and `map` validation and the size limit.

use flate2::write::GzEncoder;
use flate2::Compression;
use std::fs::{self, File};
use std::io::Write;
use std::path::PathBuf;
use std::process::Command;

use spotlight_bake::SIZE_LIMIT;

/// What a run of the checker did.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs `spotlight` with `args`.
fn spotlight(args: &[&str]) -> Run {
    let output = Command::new(env!("CARGO_BIN_EXE_spotlight"))
        .args(args)
        .output()
        .expect("spotlight runs");
    Run {
        code: output.status.code(),
        stdout: String::from_utf8(output.stdout).expect("UTF-8 stdout"),
        stderr: String::from_utf8(output.stderr).expect("UTF-8 stderr"),
    }
}

/// A fresh directory under the system's temporary directory, removed when dropped.
struct Dir(PathBuf);

impl Dir {
    fn new(test: &str) -> Self {
        let name = format!("spotlight-scene-checker-{}-{test}", std::process::id());
        let path = std::env::temp_dir().join(name);
        let _ = fs::remove_dir_all(&path);
        fs::create_dir_all(&path).expect("temporary directory");
        Dir(path)
    }

    /// The path of `name` in the directory, as a string.
    fn path(&self, name: &str) -> String {
        self.0.join(name).to_str().expect("UTF-8 path").to_string()
    }

    /// Writes `bytes` to `name` (creating its directories) and returns its path.
    fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> String {
        let path = self.path(name);
        fs::create_dir_all(self.0.join(name).parent().expect("a parent")).expect("directories");
        fs::write(&path, bytes).expect("written");
        path
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut encoder = GzEncoder::new(Vec::new(), Compression::default());
    encoder.write_all(bytes).expect("compressed");
    encoder.finish().expect("compressed")
}

/// The checker's CSV: a header and rows, fields unquoted as RFC 4180 quotes them.
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn parse(text: &str) -> Self {
        let (mut rows, mut row, mut field) = (Vec::new(), Vec::new(), String::new());
        let mut quoted = false;
        let mut chars = text.chars().peekable();
        while let Some(c) = chars.next() {
            match (quoted, c) {
                (true, '"') if chars.peek() == Some(&'"') => {
                    chars.next();
                    field.push('"');
                }
                (true, '"') => quoted = false,
                (false, '"') => quoted = true,
                (false, ',') => row.push(std::mem::take(&mut field)),
                (false, '\n') => {
                    row.push(std::mem::take(&mut field));
                    rows.push(std::mem::take(&mut row));
                }
                (_, c) => field.push(c),
            }
        }
        assert!(
            !quoted && field.is_empty(),
            "CSV ends in a line break:\n{text}"
        );
        let header = rows.remove(0);
        for r in &rows {
            assert_eq!(
                r.len(),
                header.len(),
                "every row has the header's fields:\n{text}"
            );
        }
        Table { header, rows }
    }

    fn get(&self, row: usize, column: &str) -> &str {
        let i = self.header.iter().position(|h| h == column);
        &self.rows[row][i.unwrap_or_else(|| panic!("no column {column}"))]
    }

    fn world(&self, row: usize) -> [f64; 3] {
        ["world_x", "world_y", "world_z"].map(|c| self.get(row, c).parse().expect("a number"))
    }
}

const HEAD: &str = "#VRML V2.0 utf8\n";

#[test]
fn a_gzip_inline_under_a_used_transform_is_placed_twice() {
    let dir = Dir::new("gzip");
    let fixture = format!("{HEAD}DEF Head SpotLight {{ location 0 0 1 direction 0 0 -1 }}\n");
    let fixture_path = dir.write("fixture.wrl.gz", gzip(fixture.as_bytes()));
    let stage = dir.write(
        "stage.wrl",
        format!(
            "{HEAD}DEF Rig Transform {{\n  translation 1 0 0\n  children [\n    \
             Inline {{ url \"fixture.wrl.gz\" }}\n  ]\n}}\n\
             Transform {{ translation 0 2 0 children USE Rig }}\n"
        ),
    );
    let run = spotlight(&["check", &stage]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let table = Table::parse(&run.stdout);
    let tail = &table.header[table.header.len() - 4..];
    assert_eq!(tail, ["file", "line", "column", "placed_by"]);
    assert_eq!(table.header[0], "name");
    assert_eq!(table.rows.len(), 2, "{}", run.stdout);
    assert_eq!(table.world(0), [1.0, 0.0, 1.0]);
    assert_eq!(table.world(1), [1.0, 2.0, 1.0]);
    for row in 0..2 {
        assert_eq!(table.get(row, "name"), "Head");
        assert_eq!(table.get(row, "file"), fixture_path);
        assert_eq!(table.get(row, "line"), "2");
        assert_eq!(table.get(row, "column"), "10");
    }
    let inline = format!("Inline fixture.wrl.gz at {stage}:5:5");
    assert_eq!(table.get(0, "placed_by"), inline);
    let used = format!("USE Rig at {stage}:8:40 > {inline}");
    assert_eq!(table.get(1, "placed_by"), used);
}

#[test]
fn an_externproto_resolves_relative_to_its_scene_and_csv_quotes_commas() {
    // A comma in the directory's name: the file column is quoted.
    let dir = Dir::new("proto");
    let lib = dir.write(
        "show, act 1/lamp lib.wrl",
        format!("{HEAD}PROTO Lamp [ ] {{ SpotLight {{ location 0 0 3 }} }}\n"),
    );
    let scene = dir.write(
        "show, act 1/scene.wrl",
        format!(
            "{HEAD}EXTERNPROTO Lamp [ ] \"lamp%20lib.wrl#Lamp\"\n\
             Transform {{ translation 5 0 0 children Lamp {{ }} }}\n"
        ),
    );
    let run = spotlight(&["check", &scene]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stdout.contains(&format!("\"{lib}\"")), "{}", run.stdout);
    let table = Table::parse(&run.stdout);
    assert_eq!(table.rows.len(), 1, "{}", run.stdout);
    assert_eq!(table.world(0), [5.0, 0.0, 3.0]);
    assert_eq!(table.get(0, "file"), lib);
    let placed_by = table.get(0, "placed_by");
    assert!(placed_by.starts_with("PROTO Lamp at "), "{placed_by}");
}

#[test]
fn a_file_url_resolves_with_its_dot_segments_folded() {
    let dir = Dir::new("file-url");
    let fixture = dir.write("shared/fixture.wrl", format!("{HEAD}SpotLight {{ }}\n"));
    let stage = dir.write(
        "scenes/stage.wrl",
        format!("{HEAD}Inline {{ url \"file:./../shared/./fixture.wrl\" }}\n"),
    );
    // Outside the scene's folder: refused, with a note naming the url.
    let run = spotlight(&["check", &stage]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stderr.contains("outside the scene's folder"),
        "{}",
        run.stderr
    );
    assert!(Table::parse(&run.stdout).rows.is_empty(), "{}", run.stdout);
    // Allowed.
    let shared = dir.path("shared");
    let run = spotlight(&["check", &stage, "--allow", &shared]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let table = Table::parse(&run.stdout);
    assert_eq!(table.rows.len(), 1, "{}", run.stdout);
    assert_eq!(table.get(0, "file"), fixture, "one file, one name");
}

#[test]
fn a_network_url_is_a_warning_not_an_error() {
    let dir = Dir::new("http");
    let stage = dir.write(
        "stage.wrl",
        format!("{HEAD}Inline {{ url \"http://example.com/truss.wrl\" }}\nSpotLight {{ }}\n"),
    );
    let run = spotlight(&["check", &stage]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("note: http://example.com/truss.wrl is not a local file"),
        "{}",
        run.stderr
    );
    let warning = format!("{stage}:2:1: warning: ");
    assert!(run.stderr.contains(&warning), "{}", run.stderr);
    assert_eq!(Table::parse(&run.stdout).rows.len(), 1);
}

#[test]
fn strict_makes_an_unknown_field_an_error() {
    let dir = Dir::new("strict");
    let stage = dir.write("stage.wrl", format!("{HEAD}SpotLight {{ shadows TRUE }}\n"));
    let lenient = spotlight(&["check", &stage]);
    assert_eq!(lenient.code, Some(0), "{}", lenient.stderr);
    assert!(lenient.stderr.contains("shadows"), "{}", lenient.stderr);
    let strict = spotlight(&["check", &stage, "--strict"]);
    assert_eq!(strict.code, Some(1), "{}", strict.stdout);
    assert!(
        // The error's file name is its end if the temporary directory's path is long.
        strict.stderr.contains("stage.wrl:2:") && strict.stderr.contains("shadows"),
        "{}",
        strict.stderr
    );
    assert_eq!(strict.stderr.lines().count(), 1, "{}", strict.stderr);
}

#[test]
fn a_near_miss_field_is_an_error_with_a_suggestion() {
    let dir = Dir::new("near-miss");
    let stage = dir.write(
        "stage.wrl",
        format!("{HEAD}SpotLight {{ cutoffAngle 0.5 }}\n"),
    );
    let run = spotlight(&["check", &stage]);
    assert_eq!(run.code, Some(1), "{}", run.stdout);
    assert!(run.stderr.contains("did you mean"), "{}", run.stderr);
    assert!(run.stderr.contains("cutOffAngle"), "{}", run.stderr);
}

#[test]
fn strip_lights_pixels_and_refuses_bad_numbers() {
    let dir = Dir::new("strip");
    let stage = dir.write(
        "stage.wrl",
        format!("{HEAD}SpotLight {{ location 0 0 2 direction 0 0 -1 }}\n"),
    );
    let run = spotlight(&["strip", &stage, "-2,0,0", "1,0,0", "5", "--strict"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let table = Table::parse(&run.stdout);
    assert_eq!(table.header, ["led", "red", "green", "blue"]);
    assert_eq!(table.rows.len(), 5);
    assert_ne!(table.get(2, "red"), "0", "the pixel under the light is lit");
    assert_eq!(table.get(0, "red"), "0", "a pixel outside the cone is dark");
    let refused = [
        (["nan,0,0", "0,0,1", "4"], "not a finite number"),
        (["0,0,0", "inf,0,0", "4"], "not a finite number"),
        (["0,0,0", "0,0,1", "2.5"], "whole number"),
        (["0,0", "0,0,1", "4"], "three numbers"),
        (
            ["40000,0,0", "0,0,1", "4"],
            "outside the point format's range",
        ),
        (["0,0,0", "0,0,10000", "5"], "LED 4"),
    ];
    for (strip, message) in refused {
        let run = spotlight(&["strip", &stage, strip[0], strip[1], strip[2]]);
        assert_eq!(run.code, Some(1), "{strip:?}: {}", run.stdout);
        assert!(run.stderr.contains(message), "{strip:?}: {}", run.stderr);
        assert!(run.stdout.is_empty(), "{strip:?}: {}", run.stdout);
    }
    // A light the `fast` tier cannot place is named by where it is written.
    let far = dir.write(
        "far.wrl",
        format!("{HEAD}Transform {{ translation 2e9 0 0 children DEF Far SpotLight {{ }} }}\n"),
    );
    let run = spotlight(&["strip", &far, "0,0,0", "1,0,0", "2"]);
    assert_eq!(run.code, Some(1), "{}", run.stdout);
    let message = format!("{far}:2:50: SpotLight Far: world location[0]");
    assert!(run.stderr.starts_with(&message), "{}", run.stderr);
}

#[test]
fn map_lights_the_leds_of_a_map_as_a_strip_lights_the_same_points() {
    let dir = Dir::new("map");
    let stage = dir.write(
        "stage.wrl",
        format!("{HEAD}SpotLight {{ location 0 0 2 direction 0 0 -1 }}\n"),
    );
    let strip = spotlight(&["strip", &stage, "-2,0,0", "1,0,0", "5"]);
    assert_eq!(strip.code, Some(0), "{}", strip.stderr);
    // The same five points: JSON in millimetres, CSV in centimetres scaled by 10, with CRLF,
    // a byte-order mark and an index column.
    let json = dir.write(
        "leds.json",
        "[\n  [-2000, 0, 0],\n  [-1000, 0, 0],\n  [0, 0, 0],\n  [1000, 0, 0],\n  [2000, 0, 0]\n]\n",
    );
    let run = spotlight(&["map", &stage, &json, "--unit", "mm"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(run.stdout, strip.stdout);
    let csv = dir.write(
        "leds.csv",
        "\u{feff}index,x,y,z\r\n0,-20,0,0\r\n1,-10,0,0\r\n2,0,0,0\r\n3,10,0,0\r\n4,20,0,0\r\n",
    );
    let run = spotlight(&["map", &stage, &csv, "--scale", "10", "--unit", "cm"]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(run.stdout, strip.stdout);
    // `--rgb8`: each raw level r (256 is full) as the byte round(r · 255 / 256).
    let bytes = spotlight(&["map", &stage, &json, "--unit", "mm", "--rgb8"]);
    assert_eq!(bytes.code, Some(0), "{}", bytes.stderr);
    let expected: String = strip
        .stdout
        .lines()
        .enumerate()
        .map(|(i, line)| {
            if i == 0 {
                return format!("{line}\n");
            }
            let f: Vec<u32> = line.split(',').map(|x| x.parse().unwrap()).collect();
            let byte = |raw: u32| (raw * 255 + 128) >> 8;
            format!("{},{},{},{}\n", f[0], byte(f[1]), byte(f[2]), byte(f[3]))
        })
        .collect();
    assert_eq!(bytes.stdout, expected);
    assert!(bytes
        .stdout
        .lines()
        .nth(3)
        .unwrap()
        .ends_with(",255,255,255"));
    // `--aim`: the light re-aimed in fixed point, as a firmware re-aims it; along its own axis
    // (at any length) it is the light as compiled, and sideways it lights other LEDs.
    for direction in ["0,0,0,-1", "0,0,0,-3.5"] {
        let aimed = spotlight(&["map", &stage, &json, "--unit", "mm", "--aim", direction]);
        assert_eq!(aimed.code, Some(0), "{}", aimed.stderr);
        assert_eq!(aimed.stdout, strip.stdout, "--aim {direction}");
    }
    let aimed = spotlight(&["map", &stage, &json, "--unit", "mm", "--aim", "0,1,0,-1"]);
    assert_eq!(aimed.code, Some(0), "{}", aimed.stderr);
    assert_ne!(aimed.stdout, strip.stdout);
    let twice = spotlight(&[
        "map", &stage, &json, "--unit", "mm", "--aim", "0,0,1,0", "--aim", "0,1,0,-1",
    ]);
    assert_eq!(twice.stdout, aimed.stdout, "the last --aim holds");
    // Bad maps and arguments: errors naming the LED and its line, nothing on stdout.
    let ragged = dir.write("ragged.csv", "x,y,z\n0,0,0\n1,0\n");
    let trailing = dir.write("trailing.json", "[[0, 0, 0],]");
    let far = dir.write("far.json", "[[0, 0, 0], [0, 0, 40]]");
    let refused: [(&[&str], String); 14] = [
        (
            &["map", &json, "--aim", "0,0,0,0"],
            "--aim: light 0: direction".into(),
        ),
        (
            &["map", &json, "--aim", "1,0,0,-1"],
            "--aim: no light 1 (the rig has 1)".into(),
        ),
        (
            &["map", &json, "--aim", "0,0,-1"],
            "is not LIGHT,X,Y,Z".into(),
        ),
        (
            &["check", "--aim", "0,0,0,-1"],
            "--aim goes with strip or map".into(),
        ),
        (&["map", &ragged], format!("{ragged}:3: LED 1: 2 fields")),
        (&["map", &trailing], format!("{trailing}:1:11: LED 0:")),
        (
            &["map", &far, "--unit", "in", "--scale", "100000"],
            format!("{far}:1:13: LED 1:"),
        ),
        (
            &["map", &json, "--unit", "ft"],
            "allowed: m, cm, mm, in".into(),
        ),
        (
            &["map", &json, "--scale", "0"],
            "allowed: a finite number, not 0".into(),
        ),
        (&["map"], "map takes FILE MAP".into()),
        (&["check", "--unit", "mm"], "--unit goes with map".into()),
        (&["check", "--rgb8"], "--rgb8 goes with strip or map".into()),
        (
            &["strip", "0,0,0"],
            "strip takes FILE X,Y,Z DX,DY,DZ COUNT".into(),
        ),
        (&["light"], "unknown command \"light\"".into()),
    ];
    for (args, message) in refused {
        let (command, rest) = args.split_first().unwrap();
        let run = spotlight(&[&[*command, stage.as_str()], rest].concat());
        assert_eq!(run.code, Some(1), "{args:?}: {}", run.stdout);
        assert!(run.stderr.contains(&message), "{args:?}: {}", run.stderr);
        assert!(run.stdout.is_empty(), "{args:?}: {}", run.stdout);
    }
}

#[test]
fn files_above_the_size_limit_are_refused() {
    let dir = Dir::new("limit");
    // Sparse: one byte over the limit costs no disk.
    let big = dir.path("big.wrl");
    File::create(&big)
        .and_then(|f| f.set_len(SIZE_LIMIT + 1))
        .expect("a sparse file");
    let run = spotlight(&["check", &big]);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr.starts_with(&big) && run.stderr.contains("limit of 64 MiB"),
        "{}",
        run.stderr
    );

    // Compressed, small; decompressed, over the limit.
    let zeros = vec![b' '; SIZE_LIMIT as usize + 1];
    let bomb = dir.write("bomb.wrl.gz", gzip(&zeros));
    let run = spotlight(&["check", &bomb]);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr.contains("decompresses to more than"),
        "{}",
        run.stderr
    );

    // Included, it is a note and the loader's warning, and the rest of the scene loads.
    let stage = dir.write(
        "stage.wrl",
        format!("{HEAD}Inline {{ url \"big.wrl\" }}\nSpotLight {{ }}\n"),
    );
    let run = spotlight(&["check", &stage]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stderr.contains(&format!("note: {big}: larger than")),
        "{}",
        run.stderr
    );
    assert!(run.stderr.contains("warning:"), "{}", run.stderr);
    assert_eq!(Table::parse(&run.stdout).rows.len(), 1);
}

#[cfg(unix)]
#[test]
fn an_endless_file_is_refused_at_the_limit() {
    let run = spotlight(&["check", "/dev/zero"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("limit of 64 MiB"), "{}", run.stderr);
}

#[test]
fn latin1_and_utf16_files_are_read_with_a_note() {
    let dir = Dir::new("encodings");
    let latin1 = dir.write(
        "latin1.wrl",
        b"#VRML V2.0 utf8\n# \xa9 1997\nDEF Lumi\xe8re SpotLight { location 1 2 3 }\n",
    );
    let run = spotlight(&["check", &latin1]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stderr.contains("Latin-1"), "{}", run.stderr);
    let table = Table::parse(&run.stdout);
    assert_eq!(table.get(0, "name"), "Lumière");
    assert_eq!(table.world(0), [1.0, 2.0, 3.0]);
    // Line and column count characters, as the file's author sees them.
    assert_eq!((table.get(0, "line"), table.get(0, "column")), ("3", "13"));

    let text = "#X3D V3.3 utf8\nSpotLight { location 4 5 6 }\n";
    let mut utf16 = vec![0xff, 0xfe];
    utf16.extend(text.encode_utf16().flat_map(u16::to_le_bytes));
    let utf16 = dir.write("utf16.x3dv", utf16);
    let run = spotlight(&["check", &utf16]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stderr.contains("UTF-16"), "{}", run.stderr);
    assert_eq!(Table::parse(&run.stdout).world(0), [4.0, 5.0, 6.0]);
}

/// `map` lights a map as a firmware lights the baked one: by the runs `Run::split` finds in its
/// points, through `Rig::rows` (raw levels) and `Rig::pixels_runs` (`--rgb8`).
#[test]
fn map_lights_a_serpentine_by_its_runs_as_a_firmware_does() {
    use spotlight::{fast, Rig};
    let dir = Dir::new("serpentine");
    let scene = format!(
        "{HEAD}SpotLight {{ location 0 0 2 direction 0 0 -1 color 1 0.5 0.25 }}\n\
         SpotLight {{ location 1 -1 3 direction 0 0 -1 cutOffAngle 0.5 }}\n"
    );
    let stage = dir.write("stage.wrl", &scene);
    // A 48 × 3 serpentine (rows longer than a chunk), then two stray LEDs, in millimetres.
    let mut entries = Vec::new();
    for row in 0..3 {
        for c in 0..48 {
            let c = if row % 2 == 1 { 47 - c } else { c };
            entries.push(format!("[{}, {}, 0]", -3000 + 125 * c, 1000 - 500 * row));
        }
    }
    entries.push("[7, 7, 7]".into());
    entries.push("[-300, 1100, 0]".into());
    let json = dir.write("leds.json", format!("[{}]", entries.join(",\n")));
    let points = spotlight_bake::LedMap::new(&json)
        .unit(spotlight_bake::Unit::Millimetre)
        .read()
        .unwrap();
    let runs: Vec<spotlight::Run> = spotlight::Run::split(&points).collect();
    assert_eq!(runs.len(), 4);
    let loaded = spotlight_scene::Scene::<4>::load(&scene).unwrap();
    let rig = Rig::<fast::Fast, 4>::compile(loaded.lights()).unwrap();
    let expect = |lines: Vec<String>| {
        let mut text = String::from("led,red,green,blue\n");
        for (i, line) in lines.iter().enumerate() {
            text += &format!("{i},{line}\n");
        }
        text
    };
    let raw = spotlight(&["map", &stage, &json, "--unit", "mm"]);
    assert_eq!(raw.code, Some(0), "{}", raw.stderr);
    let rows: Vec<String> = rig
        .rows(&runs)
        .map(|[r, g, b]| format!("{},{},{}", r.raw(), g.raw(), b.raw()))
        .collect();
    assert_eq!(raw.stdout, expect(rows));
    let bytes = spotlight(&["map", &stage, &json, "--unit", "mm", "--rgb8"]);
    assert_eq!(bytes.code, Some(0), "{}", bytes.stderr);
    let pixels: Vec<String> = rig
        .pixels_runs(&runs)
        .map(|p| format!("{},{},{}", p.r, p.g, p.b))
        .collect();
    assert_eq!(bytes.stdout, expect(pixels));
    // Some LEDs are lit, some dark.
    let lines = || bytes.stdout.lines().skip(1);
    assert!(lines().any(|l| l.ends_with(",0,0,0")) && lines().any(|l| !l.ends_with(",0,0,0")));
}
