//! Host wall time per evaluation, for every tier and the reference, over two scenes.

use criterion::{criterion_group, criterion_main, Criterion};
use spotlight::{fast, point_from_f64, precise, reference, SpotLight};
use std::hint::black_box;

fn scenes() -> [(&'static str, SpotLight); 2] {
    [
        ("default", SpotLight::VRML97),
        (
            "soft",
            SpotLight {
                beam_width: 0.3,
                cut_off_angle: 0.6,
                attenuation: [1.0, 0.1, 0.01],
                radius: 10.0,
                location: [0.0, 0.0, 3.0],
                ..SpotLight::VRML97
            },
        ),
    ]
}

/// The 16×16 floor grid x, y ∈ {−4, −3.5, …, 3.5}, z = 0.
fn grid() -> Vec<[f64; 3]> {
    (0..256)
        .map(|i| {
            [
                -4.0 + 0.5 * (i % 16) as f64,
                -4.0 + 0.5 * (i / 16) as f64,
                0.0,
            ]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let points = grid();
    let fixed: Vec<_> = points.iter().map(|&p| point_from_f64(p)).collect();
    for (name, light) in scenes() {
        let f = fast::Light::compile(&light).unwrap();
        let p = precise::Light::compile(&light).unwrap();
        c.bench_function(&format!("{name}/fast/256 points"), |b| {
            b.iter(|| {
                fixed
                    .iter()
                    .map(|&q| f.light(black_box(q)).to_bits() as u32)
                    .sum::<u32>()
            })
        });
        c.bench_function(&format!("{name}/precise/256 points"), |b| {
            b.iter(|| {
                fixed
                    .iter()
                    .map(|&q| p.light(black_box(q)).to_bits())
                    .sum::<u32>()
            })
        });
        c.bench_function(&format!("{name}/reference/256 points"), |b| {
            b.iter(|| {
                points
                    .iter()
                    .map(|&q| reference::light_arriving(&light, black_box(q)))
                    .sum::<f64>()
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
