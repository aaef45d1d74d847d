//! Host wall time to load scenes dominated by USE: a light-less `DEF A Group { }` USEd 100 000
//! times, and a light-bearing `DEF A SpotLight { }` USEd 1 000 times (each USE places a light,
//! so the scene's capacity bounds the count). Both should take time linear in the file's length
//! (throughput in bytes per second).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use spotlight_scene::{NoResolver, Options, Scene, Source, Workspace};
use std::hint::black_box;

/// `#VRML V2.0 utf8`, `DEF A <def>`, then a Group whose children are `uses` × `USE A`.
fn uses(def: &str, uses: usize) -> String {
    format!(
        "#VRML V2.0 utf8\nDEF A {def}\nGroup {{ children [ {}] }}\n",
        "USE A ".repeat(uses)
    )
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("scene");

    let lightless = uses("Group { }", 100_000);
    group.throughput(Throughput::Bytes(lightless.len() as u64));
    group.bench_function("100 000 USEs of a light-less DEF", |b| {
        b.iter(|| {
            let scene = Scene::<1>::load(black_box(&lightless)).unwrap();
            assert_eq!(scene.lights().len(), 0);
        })
    });

    // The DEF itself places one light, and each USE one more. Each USE of a light-bearing node
    // is a link of the light graph, and links count against the workspace's NODES as nodes do,
    // so `Scene::load`'s default workspace (64) is too small: load into a larger one.
    let lit = uses("SpotLight { }", 1_000);
    group.throughput(Throughput::Bytes(lit.len() as u64));
    group.bench_function("1 000 USEs of a SpotLight DEF", |b| {
        b.iter(|| {
            let mut workspace = Box::new(Workspace::<64, 2048>::new());
            let scene = Scene::<1024>::load_with(
                Source::new("", black_box(&lit)),
                Options::new(),
                &mut NoResolver,
                &mut workspace,
            )
            .unwrap();
            assert_eq!(scene.lights().len(), 1_001);
        })
    });

    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
