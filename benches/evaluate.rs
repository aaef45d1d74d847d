//! Host wall time per evaluation for every tier, float backend and the reference over the
//! measured scenes of `testkit::scenes` (their one home): (a) the VRML97 default
//! light, (b) the soft spot, (c) the soft spot with every point in its ramp, each over 256
//! points; and (d) a rig of 8 lights lighting 256 points per frame (throughput in points per
//! second; the tiers through `Rig::render`). The tiers also light (a), (b) and (d) a grid row at
//! a time (`Light::along`, `Rig::render_line`).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::Rig;
use spotlight::{fast, point_to_f64, precise, reference, Affine, Evaluate, Point, SpotLight, Tier};
use std::hint::black_box;

use testkit::scenes::{self, DEFAULT, GRID, POINTS, RAMP, RIG_LIGHTS, ROW, ROW_STEP, SOFT};

/// The single-light scenes: name, light, points.
fn single() -> [(&'static str, SpotLight, &'static [Point; POINTS]); 3] {
    [
        ("a default", DEFAULT, &GRID),
        ("b soft", SOFT, &GRID),
        ("c ramp", SOFT, &RAMP),
    ]
}

/// Scenes (a)–(c) with `E`, 256 evaluations per iteration.
fn one<E: Evaluate>(c: &mut Criterion) {
    let mut group = c.benchmark_group(E::NAME);
    group.throughput(Throughput::Elements(POINTS as u64));
    for (name, light, points) in single() {
        let compiled = E::compile_placed(&light, &Affine::IDENTITY).unwrap();
        group.bench_function(name, |b| {
            b.iter(|| {
                for p in points {
                    black_box(compiled.at(black_box(*p)));
                }
            })
        });
    }
    group.finish();
}

/// Scene (d) with `E`: every light's colour summed per point (what a rig does).
fn rig_sum<E: Evaluate>(c: &mut Criterion) {
    let lights: Vec<E> = scenes::rig()
        .iter()
        .map(|(l, a)| E::compile_placed(l, a).unwrap())
        .collect();
    let mut group = c.benchmark_group(E::NAME);
    group.throughput(Throughput::Elements(POINTS as u64));
    group.bench_function("d rig of 8, per point", |b| {
        b.iter(|| {
            for p in &GRID {
                let mut sum = [0.0; 3];
                for l in &lights {
                    let c = l.color(black_box(*p));
                    for k in 0..3 {
                        sum[k] += E::to_f64(c[k]);
                    }
                }
                black_box(sum);
            }
        })
    });
    group.finish();
}

/// Scene (d)'s rig in tier `T`.
fn rig<T: Tier>() -> Rig<T, RIG_LIGHTS> {
    let mut rig = Rig::<T, RIG_LIGHTS>::new();
    for (l, a) in scenes::rig() {
        assert!(rig
            .push(spotlight::Light::compile_placed(&l, &a).unwrap())
            .is_ok());
    }
    rig
}

/// Scene (d) through a tier's `Rig::render`.
fn rig_render<T: Tier>(c: &mut Criterion) {
    let rig = rig::<T>();
    let mut out = [[spotlight::Level::<T>::ZERO; 3]; POINTS];
    let mut group = c.benchmark_group(T::NAME);
    group.throughput(Throughput::Elements(POINTS as u64));
    group.bench_function("d rig of 8, Rig::render", |b| {
        b.iter(|| rig.render(black_box(&GRID), &mut out))
    });
    group.finish();
}

/// Scenes (a), (b) and (d) in tier `T`, the grid a row at a time.
fn rows<T: Tier>(c: &mut Criterion) {
    let mut group = c.benchmark_group(T::NAME);
    group.throughput(Throughput::Elements(POINTS as u64));
    for (name, light) in [("a default, by rows", DEFAULT), ("b soft, by rows", SOFT)] {
        let compiled = spotlight::Light::<T>::compile(&light).unwrap();
        let mut out = [spotlight::Level::<T>::ZERO; POINTS];
        group.bench_function(name, |b| {
            b.iter(|| {
                for (start, row) in GRID.iter().step_by(ROW).zip(out.chunks_exact_mut(ROW)) {
                    compiled.along(black_box(*start), ROW_STEP, row);
                }
            })
        });
    }
    let rig = rig::<T>();
    let mut out = [[spotlight::Level::<T>::ZERO; 3]; POINTS];
    group.bench_function("d rig of 8, Rig::render_line by rows", |b| {
        b.iter(|| {
            for (start, row) in GRID.iter().step_by(ROW).zip(out.chunks_exact_mut(ROW)) {
                rig.render_line(black_box(*start), ROW_STEP, row);
            }
        })
    });
    group.finish();
}

fn reference_scenes(c: &mut Criterion) {
    let mut group = c.benchmark_group("reference");
    group.throughput(Throughput::Elements(POINTS as u64));
    for (name, light, points) in single() {
        let points: Vec<[f64; 3]> = points.iter().map(|&p| point_to_f64(p)).collect();
        group.bench_function(name, |b| {
            b.iter(|| {
                for p in &points {
                    black_box(reference::light_arriving(&light, black_box(*p)));
                }
            })
        });
    }
    group.finish();
}

fn bench(c: &mut Criterion) {
    one::<fast::Light>(c);
    one::<precise::Light>(c);
    one::<LibmLight>(c);
    one::<MicromathLight>(c);
    reference_scenes(c);
    rig_render::<fast::Fast>(c);
    rig_render::<precise::Precise>(c);
    rows::<fast::Fast>(c);
    rows::<precise::Precise>(c);
    rig_sum::<LibmLight>(c);
    rig_sum::<MicromathLight>(c);
}

criterion_group!(benches, bench);
criterion_main!(benches);
