//! What the output stage reports besides its pixels: each pixel iterator's exact length (the
//! `size_hint` an `ExactSizeIterator` promises, which a driver may size its buffer by) and the
//! error a dither carries. (cargo-mutants found both untested.)
#![cfg(feature = "smart-leds")]

use spotlight::output::{Carry, Pixels, SRGB};
use spotlight::rig::Rig;
use spotlight::{fast, point, SpotLight};

fn rig() -> Rig<fast::Fast, 1> {
    let mut rig = Rig::new();
    rig.push(fast::Light::compile(&SpotLight::VRML97).unwrap())
        .ok();
    rig
}

#[test]
fn every_pixel_iterator_knows_its_length() {
    let rig = rig();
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
    let levels = [[spotlight::Level::<fast::Fast>::ZERO; 3]; 5];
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
