//! The smart-leds glue: a rig's pixels pulled by a (mock) `SmartLedsWrite` driver equal the
//! rig's colours through the output stage, pixel by pixel, computed as the driver pulls them.

use smart_leds_trait::{SmartLedsWrite, RGB16, RGB8};
use spotlight::output::{nearest_u8, Carry, Gamma, Pixels, GAMMA_2_2, GAMMA_2_8, ROW_CHUNK, SRGB};
use spotlight::{fast, point, point_from_f64, point_on_line, precise, Level, Point, Tier};
use spotlight::{Rig, Run};
use spotlight_scene::Scene;
use std::cell::Cell;

const STAGE: &str = include_str!("../examples/scenes/stage.wrl");

/// A driver that records what it was sent, as ws2812-spi's `write` does with its SPI bus:
/// it pulls the iterator to the end, converting each item with `Into`.
struct Mock<C> {
    sent: Vec<C>,
}

impl<C> Mock<C> {
    fn new() -> Self {
        Mock { sent: Vec::new() }
    }
}

impl<C> SmartLedsWrite for Mock<C> {
    type Error = ();
    type Color = C;

    fn write<T, I>(&mut self, iterator: T) -> Result<(), ()>
    where
        T: IntoIterator<Item = I>,
        I: Into<C>,
    {
        self.sent.clear();
        self.sent.extend(iterator.into_iter().map(Into::into));
        Ok(())
    }
}

fn rgb8(c: [u8; 3]) -> RGB8 {
    RGB8::new(c[0], c[1], c[2])
}

fn rgb16(c: [u16; 3]) -> RGB16 {
    RGB16::new(c[0], c[1], c[2])
}

/// The stage floor, 41 × 41 points 0.5 apart, lit and dark.
fn floor() -> Vec<Point> {
    (-20..=20)
        .flat_map(|i| {
            (-20..=20).map(move |j| point_from_f64([i as f64 / 2.0, j as f64 / 2.0, 0.0]))
        })
        .collect()
}

fn rig<T: Tier>() -> Rig<T, 8> {
    Rig::compile(Scene::<8>::load(STAGE).unwrap().lights()).unwrap()
}

fn pixels_are_the_colours<T: Tier>() {
    let (rig, map) = (rig::<T>(), floor());
    let colors: Vec<[Level<T>; 3]> = map.iter().map(|&p| rig.color(p)).collect();
    assert!(colors.iter().any(|c| c.iter().any(|&l| l > Level::ZERO)));
    assert!(colors.iter().any(|c| c.iter().all(|&l| l == Level::ZERO)));

    let mut driver = Mock::<RGB8>::new();
    driver.write(rig.pixels(&map)).unwrap();
    let want: Vec<RGB8> = colors.iter().map(|c| rgb8(c.map(Level::to_u8))).collect();
    assert_eq!(driver.sent, want);
    // An array of points, by value, gives the same.
    driver.write(rig.pixels([map[0], map[1]])).unwrap();
    assert_eq!(driver.sent, want[..2]);

    for gamma in [&SRGB, &GAMMA_2_2, &GAMMA_2_8] {
        driver.write(rig.pixels(&map).gamma(gamma)).unwrap();
        let want: Vec<RGB8> = colors
            .iter()
            .map(|c| rgb8(gamma.apply_color(*c).map(nearest_u8)))
            .collect();
        assert_eq!(driver.sent, want);
    }

    let mut wide = Mock::<RGB16>::new();
    wide.write(rig.pixels(&map).rgb16()).unwrap();
    let want: Vec<RGB16> = colors.iter().map(|c| rgb16(c.map(Level::to_u16))).collect();
    assert_eq!(wide.sent, want);
    wide.write(rig.pixels(&map).gamma(&SRGB).rgb16()).unwrap();
    let want: Vec<RGB16> = colors.iter().map(|c| rgb16(SRGB.apply_color(*c))).collect();
    assert_eq!(wide.sent, want);
}

#[test]
fn fast_pixels_are_the_colours() {
    pixels_are_the_colours::<fast::Fast>();
}

#[test]
fn precise_pixels_are_the_colours() {
    pixels_are_the_colours::<precise::Precise>();
}

/// `pixels_line` is `color` at each point of the line, including lines that run off the point
/// format (`render_line`'s stepping is within the contract of these: `tests/rig.rs`).
fn lines_are_colors_per_point<T: Tier>() {
    let rig = rig::<T>();
    let lines = [
        (
            point_from_f64([-5.0, 0.5, 0.0]),
            point_from_f64([1.0 / 16.0, 0.0, 0.0]),
            160,
        ),
        (
            point_from_f64([0.0, -3.0, 0.0]),
            point_from_f64([0.01, 0.04, 0.0]),
            150,
        ),
        (
            point_from_f64([32760.0, 0.0, -32760.0]),
            point(2, 0, -3),
            20,
        ),
        (point(0, 0, 0), point(0, 0, 0), 3),
    ];
    for (start, step, count) in lines {
        let want: Vec<RGB8> = (0..count)
            .map(|t| rgb8(rig.color(point_on_line(start, step, t)).map(Level::to_u8)))
            .collect();
        let mut driver = Mock::<RGB8>::new();
        let pixels = rig.pixels_line(start, step, count);
        assert_eq!(pixels.len(), count);
        driver.write(pixels).unwrap();
        assert_eq!(driver.sent, want, "line from {start:?}");
    }
    assert_eq!(
        rig.pixels_line(point(0, 0, 0), point(1, 0, 0), 0).count(),
        0
    );
}

#[test]
fn fast_lines_are_colors_per_point() {
    lines_are_colors_per_point::<fast::Fast>();
}

#[test]
fn precise_lines_are_colors_per_point() {
    lines_are_colors_per_point::<precise::Precise>();
}

/// `pixels_runs` is `rows` through the output stage: the floor's 41 runs of 41 points (each
/// longer than a chunk), and a serpentine with stray points, in every stage.
fn runs_are_rows<T: Tier>() {
    let rig = rig::<T>();
    let mut serpentine: Vec<Point> = (0..7)
        .flat_map(|row| {
            (0..45).map(move |c| {
                let c = if row % 2 == 1 { 44 - c } else { c };
                point_from_f64([-5.5 + 0.25 * c as f64, -3.0 + row as f64, 0.0])
            })
        })
        .collect();
    serpentine.extend([point(1, 1, 0), point(-2, 0.5, 0), point(-2, 0.5, 0)]);
    for map in [floor(), serpentine] {
        let runs: Vec<Run> = Run::split(&map).collect();
        assert!(runs.iter().any(|r| r.len > ROW_CHUNK));
        let colors: Vec<[Level<T>; 3]> = rig.rows(&runs).collect();
        assert_eq!(colors.len(), map.len());
        assert!(colors.iter().any(|c| c.iter().any(|&l| l > Level::ZERO)));

        let mut driver = Mock::<RGB8>::new();
        driver.write(rig.pixels_runs(&runs)).unwrap();
        let want: Vec<RGB8> = colors.iter().map(|c| rgb8(c.map(Level::to_u8))).collect();
        assert_eq!(driver.sent, want);
        // Runs by value, from the iterator itself, give the same.
        driver.write(rig.pixels_runs(Run::split(&map))).unwrap();
        assert_eq!(driver.sent, want);

        driver.write(rig.pixels_runs(&runs).gamma(&SRGB)).unwrap();
        let want: Vec<RGB8> = colors
            .iter()
            .map(|c| rgb8(SRGB.apply_color(*c).map(nearest_u8)))
            .collect();
        assert_eq!(driver.sent, want);

        let mut wide = Mock::<RGB16>::new();
        wide.write(rig.pixels_runs(&runs).rgb16()).unwrap();
        let want: Vec<RGB16> = colors.iter().map(|c| rgb16(c.map(Level::to_u16))).collect();
        assert_eq!(wide.sent, want);

        let mut carry = vec![Carry::START; map.len()];
        let mut by_hand = carry.clone();
        for _ in 0..3 {
            driver
                .write(rig.pixels_runs(&runs).gamma(&SRGB).dither(&mut carry))
                .unwrap();
            for (i, sent) in driver.sent.iter().enumerate() {
                assert_eq!(*sent, rgb8(by_hand[i].dither(SRGB.apply_color(colors[i]))));
            }
        }
        assert_eq!(carry, by_hand);
    }
}

#[test]
fn fast_runs_are_rows() {
    runs_are_rows::<fast::Fast>();
}

#[test]
fn precise_runs_are_rows() {
    runs_are_rows::<precise::Precise>();
}

/// Frames dithered through the driver: pixel i's frames are `carry[i].dither` of the curve's
/// duties, frame after frame, and their mean is the 16-bit duty within one 8-bit step / n.
#[test]
fn dithered_frames_carry_per_pixel() {
    let (rig, map) = (rig::<precise::Precise>(), floor());
    let duties: Vec<[u16; 3]> = map
        .iter()
        .map(|&p| SRGB.apply_color(rig.color(p)))
        .collect();
    let mut carry = vec![Carry::START; map.len()];
    let mut by_hand = carry.clone();
    let mut sums = vec![[0u32; 3]; map.len()];
    let mut driver = Mock::<RGB8>::new();
    let frames = 40;
    for _ in 0..frames {
        driver
            .write(rig.pixels(&map).gamma(&SRGB).dither(&mut carry))
            .unwrap();
        for (i, sent) in driver.sent.iter().enumerate() {
            assert_eq!(*sent, rgb8(by_hand[i].dither(duties[i])), "pixel {i}");
            for (s, c) in sums[i].iter_mut().zip([sent.r, sent.g, sent.b]) {
                *s += u32::from(c);
            }
        }
    }
    assert_eq!(carry, by_hand);
    let mut flickering = 0;
    for (sum, duty) in sums.iter().zip(&duties) {
        for (&s, &d) in sum.iter().zip(duty) {
            let mean = f64::from(s) / f64::from(frames);
            assert!((mean - f64::from(d) / 257.0).abs() < 1.0 / f64::from(frames));
            flickering += usize::from(d % 257 != 0);
        }
    }
    assert!(flickering > 100, "the floor has levels between 8-bit steps");
}

/// Pixels past the end of the carry array are rounded, not dropped; the linear curve dithers
/// `to_u16`.
#[test]
fn a_short_carry_rounds_the_rest() {
    let (rig, map) = (rig::<precise::Precise>(), floor());
    let mut carry = [Carry::START; 10];
    let mut driver = Mock::<RGB8>::new();
    driver.write(rig.pixels(&map).dither(&mut carry)).unwrap();
    assert_eq!(driver.sent.len(), map.len());
    for (i, (sent, &p)) in driver.sent.iter().zip(&map).enumerate() {
        let c = rig.color(p);
        let want = if i < carry.len() {
            let mut by_hand = Carry::START;
            let frame = by_hand.dither(c.map(Level::to_u16));
            assert_eq!(carry[i], by_hand, "pixel {i}");
            rgb8(frame)
        } else {
            rgb8(c.map(Level::to_u8))
        };
        assert_eq!(*sent, want, "pixel {i}");
    }
}

/// A driver pulls pixels one at a time and each is lit when pulled: the map is read point by
/// point, in step with the driver, and no frame buffer stands between them.
#[test]
fn pixels_are_computed_as_pulled() {
    let rig = rig::<fast::Fast>();
    let map = floor();
    let read = Cell::new(0usize);
    let points = map.iter().inspect(|_| read.set(read.get() + 1));
    let mut pixels = rig.pixels(points).gamma(&GAMMA_2_8);
    assert_eq!(read.get(), 0);
    for pulled in 1..=map.len() {
        let pixel = pixels.next().unwrap();
        assert_eq!(read.get(), pulled);
        let want = GAMMA_2_8
            .apply_color(rig.color(map[pulled - 1]))
            .map(nearest_u8);
        assert_eq!(pixel, rgb8(want));
    }
    assert_eq!(pixels.next(), None);
    // The iterators hold a reference to the rig, the points' iterator and the curve: their size
    // does not grow with the strip.
    let size = core::mem::size_of_val(&rig.pixels(&map).gamma(&SRGB));
    assert!(size <= 4 * core::mem::size_of::<usize>(), "{size}");
    assert!(core::mem::size_of_val(&rig.pixels_line(map[0], map[1], 1 << 20)) <= 48);
}

/// `Pixels::new` takes any levels: a single light's, point by point.
#[test]
fn any_levels_are_pixels() {
    let light = precise::Light::compile(&testkit::scenes::SOFT).unwrap();
    let map = floor();
    let pixels = Pixels::new(map.iter().map(|&p| light.color(p))).gamma(&GAMMA_2_2);
    let want: Vec<RGB8> = map
        .iter()
        .map(|&p| rgb8(GAMMA_2_2.apply_color(light.color(p)).map(nearest_u8)))
        .collect();
    assert_eq!(pixels.collect::<Vec<_>>(), want);
    let custom = Gamma::power(1.0).unwrap();
    assert_eq!(custom.apply(precise::Level::ONE), 65535);
}

// What the output stage reports besides its pixels: each pixel iterator's exact length (the
// `size_hint` an `ExactSizeIterator` promises, which a driver may size its buffer by) and the
// error a dither carries (cargo-mutants found both untested).

/// One VRML97-default light in the `fast` tier.
fn default_rig() -> Rig<fast::Fast, 1> {
    let mut rig = Rig::new();
    rig.push(fast::Light::compile(&spotlight::SpotLight::VRML97).unwrap())
        .ok();
    rig
}

#[test]
fn every_pixel_iterator_knows_its_length() {
    let rig = default_rig();
    let map = [point(0, 0, -1), point(5, 0, -1), point(0, 1, -2)];
    let mut carry = [Carry::START; 3];
    let mut pixels = rig.pixels(&map);
    assert_eq!(pixels.size_hint(), (3, Some(3)));
    pixels.next();
    assert_eq!(pixels.len(), 2);
    assert_eq!(rig.pixels(&map).rgb16().size_hint(), (3, Some(3)));
    assert_eq!(rig.pixels(&map).gamma(&SRGB).rgb16().len(), 3);
    let mut dithered = rig.pixels(&map).gamma(&SRGB).dither(&mut carry);
    assert_eq!(dithered.size_hint(), (3, Some(3)));
    dithered.next();
    assert_eq!(dithered.len(), 2);
    let mut line = rig.pixels_line(point(0, 0, -1), point(1, 0, 0), 4);
    assert_eq!(line.size_hint(), (4, Some(4)));
    line.next();
    assert_eq!(line.len(), 3);
    assert_eq!(line.by_ref().count(), 3);
    assert_eq!(line.size_hint(), (0, Some(0)));
    let levels = [[Level::<fast::Fast>::ZERO; 3]; 5];
    assert_eq!(Pixels::new(levels).len(), 5);
}

#[test]
fn a_carry_reports_the_error_it_carries() {
    let mut carry = Carry::START;
    assert_eq!(carry.errors(), [128; 3]);
    // 64 + 128 shows 0 and carries 192; 0 + 128 carries 128; 65 535 + 128 shows 255, carries 128.
    assert_eq!(carry.dither([64, 0, 65_535]), [0, 0, 255]);
    assert_eq!(carry.errors(), [192, 128, 128]);
    // 64 + 192 = 256 still shows 0 (one 8-bit step is 257); 200 + 128 shows 1, carries 71.
    assert_eq!(carry.dither([64, 200, 1]), [0, 1, 0]);
    assert_eq!(carry.errors(), [256, 71, 129]);
}
