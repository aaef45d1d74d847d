//! How long a host load of a large stage takes: `cargo bench -p spotlight-scene --features alloc
//! --bench stage`.
//!
//! Loads stages of 2 000, 10⁴ and 10⁵ SpotLights with [`VecScene`] (the bake's and the checker's
//! loader), in both encodings and in two forms each: every light under a DEF'd Transform, and
//! every light a DEF'd PROTO instance (XML: `ProtoInstance`) whose body places it. Prints the
//! time of each load (the best of a few). `SPOTLIGHT_BENCH_LIGHTS=2000,100000` picks the sizes,
//! `SPOTLIGHT_BENCH_RUNS=1` one load each. A load is linear in the file: about ten times longer
//! at ten times the lights.

use spotlight_scene::{Options, VecScene};
use std::time::{Duration, Instant};

/// `n` lights, each under a DEF'd Transform on a 100-wide grid.
fn transforms(n: usize) -> String {
    let mut s = String::from("#VRML V2.0 utf8\n");
    for i in 0..n {
        s += &format!(
            "DEF T{i} Transform {{ translation {} {} 5 children DEF L{i} SpotLight {{ direction 0 0 -1 }} }}\n",
            i % 100,
            i / 100
        );
    }
    s
}

/// `n` DEF'd instances of a PROTO whose body is the light.
fn instances(n: usize) -> String {
    let mut s = String::from(
        "#VRML V2.0 utf8\nPROTO Fixture [ field SFVec3f at 0 0 0 ] { SpotLight { location IS at direction 0 0 -1 } }\n",
    );
    for i in 0..n {
        s += &format!("DEF F{i} Fixture {{ at {} {} 5 }}\n", i % 100, i / 100);
    }
    s
}

fn transforms_xml(n: usize) -> String {
    let mut s = String::from("<X3D version='3.3'><Scene>\n");
    for i in 0..n {
        s += &format!(
            "<Transform DEF='T{i}' translation='{} {} 5'><SpotLight DEF='L{i}' direction='0 0 -1'/></Transform>\n",
            i % 100,
            i / 100
        );
    }
    s + "</Scene></X3D>\n"
}

fn instances_xml(n: usize) -> String {
    let mut s = String::from(
        "<X3D version='3.3'><Scene>\n<ProtoDeclare name='Fixture'><ProtoInterface>\
         <field name='at' type='SFVec3f' accessType='initializeOnly' value='0 0 0'/>\
         </ProtoInterface><ProtoBody><SpotLight direction='0 0 -1'><IS>\
         <connect nodeField='location' protoField='at'/></IS></SpotLight></ProtoBody></ProtoDeclare>\n",
    );
    for i in 0..n {
        s += &format!(
            "<ProtoInstance DEF='F{i}' name='Fixture'><fieldValue name='at' value='{} {} 5'/></ProtoInstance>\n",
            i % 100,
            i / 100
        );
    }
    s + "</Scene></X3D>\n"
}

/// The best of `runs` loads of `text`.
fn time(text: &str, n: usize, runs: usize) -> Duration {
    (0..runs)
        .map(|_| {
            let start = Instant::now();
            let source = spotlight_scene::Source {
                name: "stage",
                bytes: text.as_bytes(),
            };
            let mut ws = spotlight_scene::VecWorkspace::new();
            let scene = VecScene::<8>::load_with(
                source,
                Options::HOST.strict(true),
                &mut spotlight_scene::NoResolver,
                &mut ws,
            )
            .unwrap_or_else(|e| panic!("{e}"));
            let elapsed = start.elapsed();
            assert_eq!(scene.lights().len(), n);
            elapsed
        })
        .min()
        .unwrap_or_default()
}

/// Writes a stage of `n` lights in one form.
type Stage = fn(usize) -> String;

fn main() {
    let sizes: Vec<usize> = std::env::var("SPOTLIGHT_BENCH_LIGHTS")
        .ok()
        .map(|s| {
            s.split(',')
                .map(|n| n.trim().parse().expect("a size"))
                .collect()
        })
        .unwrap_or_else(|| vec![2_000, 10_000, 100_000]);
    let runs: usize = std::env::var("SPOTLIGHT_BENCH_RUNS")
        .ok()
        .map(|s| s.parse().expect("a count"))
        .unwrap_or(3);
    let forms: [(&str, Stage); 4] = [
        ("classic transforms", transforms),
        ("classic instances", instances),
        ("xml transforms", transforms_xml),
        ("xml instances", instances_xml),
    ];
    for n in sizes {
        for (form, make) in forms {
            let text = make(n);
            let t = time(&text, n, runs);
            println!(
                "{n:>7} lights, {form:<18} {:>9} bytes: {:>10.3} ms",
                text.len(),
                t.as_secs_f64() * 1e3
            );
        }
    }
}
