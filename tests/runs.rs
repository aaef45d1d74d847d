//! Runs of equally spaced points (`Run::split`): expanding them gives back the map exactly, each
//! is as long as it can be, there are as few as can cover the map, and `Rig::rows` lights them
//! as `render_line` lights each chunk of `ROW_CHUNK` points.

use proptest::prelude::*;
use spotlight::output::ROW_CHUNK;
use spotlight::{fast, point, point_on_line, precise, Level, Point, Rig, Run, Tier, I16F16};
use spotlight_scene::Scene;

const STAGE: &str = include_str!("../examples/scenes/stage.wrl");

/// `b − a` when every coordinate's difference is in the format.
fn difference(a: Point, b: Point) -> Option<Point> {
    let mut d = b;
    for k in 0..3 {
        d[k] = b[k].checked_sub(a[k])?;
    }
    Some(d)
}

/// The fewest runs of equally spaced points (steps and offsets from the run's start in the
/// format) covering `points` in order,
/// by dynamic programming over every run start: the reference for `Run::split`'s count.
fn fewest_runs(points: &[Point]) -> usize {
    let n = points.len();
    let mut best = vec![usize::MAX; n + 1];
    best[0] = 0;
    for i in 0..n {
        let here = best[i] + 1;
        best[i + 1] = best[i + 1].min(here);
        let Some(step) = points.get(i + 1).and_then(|&b| difference(points[i], b)) else {
            continue;
        };
        let mut j = i + 1;
        while j < n
            && difference(points[j - 1], points[j]) == Some(step)
            && difference(points[i], points[j]).is_some()
        {
            best[j + 1] = best[j + 1].min(here);
            j += 1;
        }
    }
    best[n]
}

/// Checks `Run::split(points)`: it expands to `points`, each run is maximal (the next point
/// does not continue it) and there are as few as [`fewest_runs`] finds.
fn check_split(points: &[Point]) {
    let runs: Vec<Run> = Run::split(points).collect();
    let expanded: Vec<Point> = runs.iter().flat_map(Run::points).collect();
    assert_eq!(expanded, points, "the runs expand to the map");
    for run in &runs {
        assert!(run.len >= 1, "an empty run: {run:?}");
        if run.len == 1 {
            assert_eq!(
                run.step,
                [I16F16::ZERO; 3],
                "a single point's step: {run:?}"
            );
        }
    }
    for pair in runs.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let last = point_on_line(a.start, a.step, a.len - 1);
        let continues = match a.len {
            1 => difference(a.start, b.start).is_some(),
            _ => {
                difference(last, b.start) == Some(a.step) && difference(a.start, b.start).is_some()
            }
        };
        assert!(!continues, "{b:?} continues {a:?}");
    }
    assert_eq!(runs.len(), fewest_runs(points), "the fewest runs");
}

proptest! {
    #![proptest_config(testkit::config())]

    #[test]
    fn the_runs_of_any_map_expand_to_it_and_are_as_few_as_can_be(
        points in testkit::strategies::led_map()
    ) {
        check_split(&points);
    }
}

fn p(bits: [i32; 3]) -> Point {
    bits.map(I16F16::from_bits)
}

#[test]
fn strips_matrices_and_serpentines_are_runs() {
    // A 6 × 4 serpentine: four runs of six, alternating in direction.
    let serpentine: Vec<Point> = (0..4)
        .flat_map(|row| {
            (0..6).map(move |c| {
                let c = if row % 2 == 1 { 5 - c } else { c };
                point(c, row, 0)
            })
        })
        .collect();
    let runs: Vec<Run> = Run::split(&serpentine).collect();
    assert_eq!(runs.len(), 4);
    assert!(runs.iter().all(|r| r.len == 6));
    assert_eq!(runs[1].start, point(5, 1, 0));
    assert_eq!(runs[1].step, point(-1, 0, 0));
    check_split(&serpentine);
    // Nothing, one point, a repeated point (step zero).
    assert_eq!(Run::split(&[]).count(), 0);
    let one = [point(1, 2, 3)];
    assert_eq!(
        Run::split(&one).collect::<Vec<_>>(),
        [Run {
            start: one[0],
            step: point(0, 0, 0),
            len: 1
        }]
    );
    let same = [point(1, 2, 3); 5];
    assert_eq!(
        Run::split(&same).collect::<Vec<_>>(),
        [Run {
            start: same[0],
            step: point(0, 0, 0),
            len: 5
        }]
    );
}

#[test]
fn steps_outside_the_format_end_a_run() {
    // From the lowest coordinate to the highest: the difference is 2^32 - 2^-16 units of the
    // format, which I16F16 does not hold. Each point is a run of its own.
    let map = [
        p([i32::MIN, 0, 0]),
        p([i32::MAX, 0, 0]),
        p([i32::MIN, 0, 0]),
    ];
    let runs: Vec<Run> = Run::split(&map).collect();
    assert_eq!(runs.len(), 3);
    check_split(&map);
    // A step of the format's largest value is a run while the offsets from its start fit:
    // MIN + 1 → 0 → MAX has steps of MAX, but its last point's offset, 2·MAX, does not fit (and
    // `point_on_line`, as rows light it, saturates 2·MAX first): two runs.
    let edge = [p([i32::MIN + 1, 0, 0]), p([0, 0, 0]), p([i32::MAX, 0, 0])];
    let runs: Vec<Run> = Run::split(&edge).collect();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0].step, p([i32::MAX, 0, 0]));
    check_split(&edge);
    // Half the range each step: MIN → MIN/2 → 0 → −MIN/2 has steps of 16384, but 0 is 32768 from
    // MIN, one past the format's largest value: two runs of two.
    let half = [
        p([i32::MIN, 0, 0]),
        p([i32::MIN / 2, 0, 0]),
        p([0, 0, 0]),
        p([-(i32::MIN / 2), 0, 0]),
    ];
    let runs: Vec<Run> = Run::split(&half).collect();
    assert_eq!(runs.iter().map(|r| r.len).collect::<Vec<_>>(), [2, 2]);
    check_split(&half);
}

#[test]
fn splitting_is_linear() {
    // A million-point strip, then a million stray points: one pass each.
    let strip: Vec<Point> = (0..1_000_000).map(|i| p([i, -i, 7])).collect();
    assert_eq!(Run::split(&strip).count(), 1);
    let stray: Vec<Point> = (0..1_000_000u32)
        .map(|i| p([(i.wrapping_mul(2654435761) >> 1) as i32, (i % 7) as i32, 0]))
        .collect();
    assert_eq!(
        Run::split(&stray).map(|r| r.len).sum::<usize>(),
        stray.len()
    );
}

fn rig<T: Tier>() -> Rig<T, 8> {
    Rig::compile(Scene::<8>::load(STAGE).unwrap().lights()).unwrap()
}

/// What `rows` gives for `runs`, by its definition: each run cut into chunks of `ROW_CHUNK`
/// points, each chunk lit by one `render_line`.
fn by_chunks<T: Tier>(rig: &Rig<T, 8>, runs: &[Run]) -> Vec<[Level<T>; 3]> {
    let mut out = Vec::new();
    for run in runs {
        let mut t = 0;
        while t < run.len {
            let n = (run.len - t).min(ROW_CHUNK);
            let mut row = vec![[Level::<T>::ZERO; 3]; n];
            rig.render_line(point_on_line(run.start, run.step, t), run.step, &mut row);
            out.extend(row);
            t += n;
        }
    }
    out
}

fn check_rows<T: Tier>(runs: &[Run]) {
    let rig = rig::<T>();
    let lit: Vec<_> = rig.rows(runs).collect();
    assert_eq!(lit.len(), runs.iter().map(|r| r.len).sum::<usize>());
    assert_eq!(lit, by_chunks(&rig, runs));
}

/// Runs of 0, 1, 2, a chunk less one, a chunk, a chunk and one, several chunks, across the lit
/// stage floor, in both tiers.
#[test]
fn rows_light_each_chunk_as_render_line_does() {
    let lengths = [
        0,
        1,
        2,
        ROW_CHUNK - 1,
        ROW_CHUNK,
        ROW_CHUNK + 1,
        0,
        2 * ROW_CHUNK,
        3 * ROW_CHUNK + 5,
        1,
        0,
    ];
    let runs: Vec<Run> = lengths
        .iter()
        .enumerate()
        .map(|(i, &len)| Run {
            start: point(-6, i as f64 * 0.75 - 4.0, 0),
            step: point(0.125, 0.01, 0),
            len,
        })
        .collect();
    check_rows::<fast::Fast>(&runs);
    check_rows::<precise::Precise>(&runs);
    // No runs, only empty runs.
    check_rows::<fast::Fast>(&[]);
    check_rows::<fast::Fast>(
        &[Run {
            start: point(0, 0, 0),
            step: point(1, 0, 0),
            len: 0,
        }; 3],
    );
}

/// A run that leaves the point format saturates as `render_line` does, chunk after chunk.
#[test]
fn rows_saturate_at_the_format_s_limits() {
    let runs = [Run {
        start: point(32000, 0, 0),
        step: point(100, 0, 0),
        len: 3 * ROW_CHUNK,
    }];
    check_rows::<fast::Fast>(&runs);
}

proptest! {
    #![proptest_config(testkit::config())]

    /// Any map's runs, lit by rows, are its points chunk by chunk as `render_line` lights them.
    #[test]
    fn rows_of_any_map_are_render_line_per_chunk(points in testkit::strategies::led_map()) {
        let runs: Vec<Run> = Run::split(&points).collect();
        check_rows::<fast::Fast>(&runs);
    }
}

/// Six points 8192 apart from the format's lowest x, the fifth at the stage's centre: its offset
/// from the first, 32768, leaves the format, so they are not one row (`point_on_line` would
/// saturate the offset, not the point), and `render` lights each where it is.
#[test]
fn render_lights_a_map_spanning_the_format_where_its_points_are() {
    let x = |t: i64| i32::try_from(i64::from(i32::MIN) + t * (1 << 29)).unwrap();
    let map: Vec<Point> = (0..6).map(|t| p([x(t), 0, 0])).collect();
    assert_eq!(map[4], point(0, 0, 0));
    let runs: Vec<Run> = Run::split(&map).collect();
    assert_eq!(runs.iter().map(|r| r.len).collect::<Vec<_>>(), [4, 2]);
    check_split(&map);
    let rig = rig::<fast::Fast>();
    let mut out = [[fast::Level::ZERO; 3]; 6];
    rig.render(&map, &mut out);
    assert!(out[4].iter().any(|&l| l > fast::Level::ZERO));
    for (o, q) in out.iter().zip(&map) {
        assert_eq!(*o, rig.color(*q));
    }
}
