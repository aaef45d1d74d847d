//! Intensity as the file's version states it, in the XML encoding: an `X3D` root of version 4.x
//! reads an intensity above 1 as written, and every tier evaluates it saturating at full output
//! (checked against the f64 reference); version 3.x keeps [0, 1], an intensity above it read as
//! 1 with a warning (an error when strict). (The classic rules: `intensity.rs`.)
#![cfg(feature = "xml")]

mod support;
use support::intensity::{assert_clamped_to_1, assert_read_as_written};
use support::x3d;

/// The light of `support::intensity`: its light on the axis is min(1, 2.5 / d).
const BRIGHT: &str =
    "<Transform translation='1 0 0'><SpotLight intensity='2.5' attenuation='0 1 0' \
                      cutOffAngle='0.5' beamWidth='0.2'/></Transform>";

#[test]
fn x3d4_reads_an_intensity_above_1_and_the_tiers_saturate_it() {
    assert_read_as_written(&x3d("4.0", BRIGHT), &[0.5, 2.0, 2.5, 5.0, 20.0], &[]);
}

#[test]
fn x3d3_keeps_0_to_1_with_a_warning() {
    assert_clamped_to_1(&x3d("3.3", BRIGHT));
}
