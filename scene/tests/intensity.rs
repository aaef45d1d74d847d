//! Intensity as the file's version states it, in the classic encoding: X3D 4's intensity is in
//! [0, ∞) and read as written, and every tier evaluates it saturating at full output
//! (min(1, on × attenuation × spot × intensity), checked against the f64 reference); VRML97's and
//! X3D 3's range is [0, 1], an intensity above it read as 1 with a warning (an error when
//! strict).

mod support;
use support::intensity::{assert_clamped_to_1, assert_read_as_written};

/// The light of `support::intensity`: its light on the axis is min(1, 2.5 / d).
const BRIGHT: &str = "Transform { translation 1 0 0 children \
                      SpotLight { intensity 2.5 attenuation 0 1 0 cutOffAngle 0.5 beamWidth 0.2 } }\n";

#[test]
fn x3d4_reads_an_intensity_above_1_and_the_tiers_saturate_it() {
    // On the axis: saturated up to d = 2.5, then 2.5 / d; on the ramp, half the spot factor.
    let ramp_angle = 0.35_f64; // halfway between beamWidth 0.2 and cutOffAngle 0.5
    let d = 5.0;
    let ramp = (
        [1.0 + d * ramp_angle.sin(), 0.0, -d * ramp_angle.cos()],
        2.5 / d * 0.5,
    );
    assert_read_as_written(
        &format!("#X3D V4.0 utf8\n{BRIGHT}"),
        &[0.5, 1.0, 2.0, 4.0, 10.0],
        &[ramp],
    );
}

#[test]
fn vrml97_and_x3d3_keep_0_to_1_with_a_warning() {
    for header in ["#VRML V2.0 utf8", "#X3D V3.3 utf8"] {
        assert_clamped_to_1(&format!("{header}\n{BRIGHT}"));
    }
}
