//! Every validation error of the authored node and of compiling it, field by field.
//!
//! Each case sets one field of the VRML97 default light and checks the exact error: the field,
//! the component, the value (NaN-aware, sign of zero included), the allowed range, and the
//! `Display` text (VRML field name, value, allowed range). Boundary values that must be accepted
//! are checked as well, and both tiers must report the same error when compiling.

// The spec's literal default angles 1.570796 and 0.785398 are used on purpose.
#![allow(clippy::approx_constant)]

use core::f32::consts::FRAC_PI_2 as HALF_PI_F32;
use spotlight::float::{LibmLight, MicromathLight};
use spotlight::{
    fast, precise, Affine, Allowed, CompileError, Evaluate, Field, InvalidField, Light, SpotLight,
    Tier, TransformError, CONDITION_LIMIT, LOCATION_LIMIT,
};

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

/// The next `f32` above a finite positive `x`.
fn above(x: f32) -> f32 {
    assert!(x > 0.0 && x.is_finite());
    f32::from_bits(x.to_bits() + 1)
}

/// The next `f32` below a finite positive `x`.
fn below(x: f32) -> f32 {
    assert!(x > 0.0 && x.is_finite());
    f32::from_bits(x.to_bits() - 1)
}

/// The smallest positive subnormal `f32`, 2^-149.
const TINY: f32 = f32::from_bits(1);

/// The same `f32`: equal bits (so -0.0 ≠ 0.0), or both NaN.
fn same_value(a: f32, b: f32) -> bool {
    (a.is_nan() && b.is_nan()) || a.to_bits() == b.to_bits()
}

/// The VRML field names, spelled out here (not taken from the crate) so that a wrong name fails.
fn vrml_name(field: Field) -> &'static str {
    match field {
        Field::AmbientIntensity => "ambientIntensity",
        Field::Attenuation => "attenuation",
        Field::BeamWidth => "beamWidth",
        Field::Color => "color",
        Field::CutOffAngle => "cutOffAngle",
        Field::Direction => "direction",
        Field::Intensity => "intensity",
        Field::Location => "location",
        Field::On => "on",
        Field::Radius => "radius",
    }
}

/// The text each allowed range must show in an error message.
fn allowed_text(allowed: Allowed) -> &'static str {
    match allowed {
        Allowed::UnitInterval => "[0, 1]",
        Allowed::NonNegative => "[0, inf)",
        Allowed::Angle => "(0, pi/2]",
        Allowed::Finite => "finite",
        Allowed::NonZero => "non-zero",
        other => panic!("unexpected Allowed variant {other:?}"),
    }
}

/// The VRML97 default light with one field (or one component of a vector field) set to `value`.
fn with(field: Field, component: Option<u8>, value: f32) -> SpotLight {
    let mut l = SpotLight::VRML97;
    match (field, component) {
        (Field::AmbientIntensity, None) => l.ambient_intensity = value,
        (Field::Attenuation, Some(i)) => l.attenuation[i as usize] = value,
        (Field::BeamWidth, None) => l.beam_width = value,
        (Field::Color, Some(i)) => l.color[i as usize] = value,
        (Field::CutOffAngle, None) => l.cut_off_angle = value,
        (Field::Direction, Some(i)) => l.direction[i as usize] = value,
        (Field::Intensity, None) => l.intensity = value,
        (Field::Location, Some(i)) => l.location[i as usize] = value,
        (Field::Radius, None) => l.radius = value,
        other => panic!("no such field/component {other:?}"),
    }
    l
}

/// Checks every part of an `InvalidField` and its `Display` text.
fn assert_error(
    e: &InvalidField,
    field: Field,
    component: Option<u8>,
    value: f32,
    allowed: Allowed,
    context: &str,
) {
    assert_eq!(e.field, field, "{context}: field of {e:?}");
    assert_eq!(e.component, component, "{context}: component of {e:?}");
    assert!(
        same_value(e.value, value),
        "{context}: value of {e:?}, expected {value:?} (bits {:#x})",
        value.to_bits()
    );
    assert_eq!(e.allowed, allowed, "{context}: allowed of {e:?}");
    let text = e.to_string();
    let name = vrml_name(field);
    assert!(
        text.contains(name),
        "{context}: {text:?} does not name {name}"
    );
    if let Some(i) = component {
        let indexed = format!("{name}[{i}]");
        assert!(
            text.contains(&indexed),
            "{context}: {text:?} does not name {indexed}"
        );
    }
    let shown = if allowed == Allowed::NonZero {
        "0 0 0".to_string()
    } else {
        format!("{value}")
    };
    assert!(
        text.contains(&shown),
        "{context}: {text:?} does not show the value {shown}"
    );
    let range = allowed_text(allowed);
    assert!(
        text.contains(range),
        "{context}: {text:?} does not show the allowed range {range}"
    );
}

/// Compiling an invalid light must fail with `CompileError::Light` carrying the same error.
fn assert_compile_rejects<T: Tier>(light: &SpotLight, expected: &InvalidField, context: &str) {
    match Light::<T>::compile(light) {
        Err(CompileError::Light(e)) => {
            assert_error(
                &e,
                expected.field,
                expected.component,
                expected.value,
                expected.allowed,
                &format!("{context} ({} compile)", T::NAME),
            );
            let outer = CompileError::Light(e).to_string();
            assert_eq!(outer, e.to_string(), "{context}: CompileError display");
        }
        Err(other) => panic!(
            "{context} ({}): expected CompileError::Light, got {other:?}",
            T::NAME
        ),
        Ok(_) => panic!("{context} ({}): an invalid light compiled", T::NAME),
    }
}

/// `value` in `field` must be rejected with exactly this error, by `validate` and both tiers.
fn rejects(field: Field, component: Option<u8>, value: f32, allowed: Allowed) {
    let light = with(field, component, value);
    let context = format!("{field:?}{component:?} = {value:?}");
    let e = light
        .validate()
        .expect_err(&format!("{context}: must be rejected"));
    assert_error(&e, field, component, value, allowed, &context);
    assert_compile_rejects::<fast::Fast>(&light, &e, &context);
    assert_compile_rejects::<precise::Precise>(&light, &e, &context);
}

/// `value` in `field` must be accepted by `validate` and both tiers.
fn accepts(field: Field, component: Option<u8>, value: f32) {
    let light = with(field, component, value);
    let context = format!("{field:?}{component:?} = {value:?}");
    assert_eq!(light.validate(), Ok(()), "{context}: must be accepted");
    assert!(
        fast::Light::compile(&light).is_ok(),
        "{context}: fast compile"
    );
    assert!(
        precise::Light::compile(&light).is_ok(),
        "{context}: precise compile"
    );
}

const NON_FINITE: [f32; 3] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];

// ---------------------------------------------------------------------------------------------
// The allowed ranges, field by field
// ---------------------------------------------------------------------------------------------

fn unit_interval(field: Field, component: Option<u8>) {
    for v in [
        -TINY,
        -1e-6,
        -1.0,
        above(1.0),
        1.5,
        2.0,
        f32::MAX,
        -f32::MAX,
    ] {
        rejects(field, component, v, Allowed::UnitInterval);
    }
    for v in NON_FINITE {
        rejects(field, component, v, Allowed::UnitInterval);
    }
    // A NaN with another payload and the sign bit set is still a NaN.
    rejects(
        field,
        component,
        f32::from_bits(0xffc0_0001),
        Allowed::UnitInterval,
    );
    for v in [0.0, -0.0, TINY, 1e-30, 0.5, below(1.0), 1.0] {
        accepts(field, component, v);
    }
}

fn non_negative(field: Field, component: Option<u8>) {
    for v in [-TINY, -1e-30, -1.0, -f32::MAX] {
        rejects(field, component, v, Allowed::NonNegative);
    }
    for v in NON_FINITE {
        rejects(field, component, v, Allowed::NonNegative);
    }
    for v in [0.0, -0.0, TINY, 1e-30, 1.0, 1e6, 1e30, f32::MAX] {
        accepts(field, component, v);
    }
}

fn angle(field: Field) {
    for v in [
        0.0,
        -0.0,
        -TINY,
        -1e-30,
        -1.0,
        above(HALF_PI_F32),
        2.0,
        core::f32::consts::PI,
        f32::MAX,
    ] {
        rejects(field, None, v, Allowed::Angle);
    }
    for v in NON_FINITE {
        rejects(field, None, v, Allowed::Angle);
    }
    for v in [
        TINY,
        1e-38,
        1e-30,
        1e-3,
        0.5,
        0.785398,
        1.570796,
        below(HALF_PI_F32),
        HALF_PI_F32,
    ] {
        accepts(field, None, v);
    }
}

#[test]
fn half_pi_f32_is_the_nearest_f32_to_half_pi() {
    assert_eq!(HALF_PI_F32.to_bits(), 0x3fc9_0fdb);
    // It is the f32 nearest π/2, which lies slightly above the real π/2.
    let half_pi = core::f64::consts::FRAC_PI_2;
    assert!(HALF_PI_F32 as f64 > half_pi);
    assert!((below(HALF_PI_F32) as f64) < half_pi);
    assert!((HALF_PI_F32 as f64 - half_pi) < (half_pi - below(HALF_PI_F32) as f64));
    assert_eq!(
        above(HALF_PI_F32),
        f32::from_bits(HALF_PI_F32.to_bits() + 1)
    );
}

#[test]
fn ambient_intensity_range() {
    unit_interval(Field::AmbientIntensity, None);
}

#[test]
fn attenuation_range() {
    for i in 0..3 {
        non_negative(Field::Attenuation, Some(i));
    }
}

#[test]
fn beam_width_range() {
    angle(Field::BeamWidth);
}

#[test]
fn color_range() {
    for i in 0..3 {
        unit_interval(Field::Color, Some(i));
    }
}

#[test]
fn cut_off_angle_range() {
    angle(Field::CutOffAngle);
}

#[test]
fn intensity_range() {
    // X3D 4's [0, ∞): above 1 the light saturates at full output.
    non_negative(Field::Intensity, None);
}

#[test]
fn radius_range() {
    non_negative(Field::Radius, None);
}

#[test]
fn location_range() {
    for i in 0..3 {
        for v in NON_FINITE {
            rejects(Field::Location, Some(i), v, Allowed::Finite);
        }
        // Validation allows any finite location (compiling limits it, see below).
        for v in [0.0, -0.0, TINY, -TINY, 1.0, -1e30, f32::MAX, -f32::MAX] {
            let light = with(Field::Location, Some(i), v);
            assert_eq!(light.validate(), Ok(()), "location[{i}] = {v:?}");
        }
    }
}

#[test]
fn direction_components_must_be_finite() {
    for i in 0..3 {
        for v in NON_FINITE {
            rejects(Field::Direction, Some(i), v, Allowed::Finite);
        }
        for v in [TINY, -TINY, 1e-30, 1.0, -1e30, f32::MAX, -f32::MAX] {
            accepts(Field::Direction, Some(i), v);
        }
    }
}

#[test]
fn direction_must_be_non_zero() {
    for direction in [[0.0, 0.0, 0.0], [-0.0, -0.0, -0.0], [0.0, -0.0, 0.0]] {
        let light = SpotLight {
            direction,
            ..SpotLight::VRML97
        };
        let context = format!("direction = {direction:?}");
        let e = light.validate().expect_err(&context);
        assert_error(&e, Field::Direction, None, 0.0, Allowed::NonZero, &context);
        assert_compile_rejects::<fast::Fast>(&light, &e, &context);
        assert_compile_rejects::<precise::Precise>(&light, &e, &context);
    }
    // A non-finite component is reported as such, before the zero test.
    let light = SpotLight {
        direction: [0.0, f32::NAN, 0.0],
        ..SpotLight::VRML97
    };
    let e = light.validate().unwrap_err();
    assert_error(
        &e,
        Field::Direction,
        Some(1),
        f32::NAN,
        Allowed::Finite,
        "direction (0, NaN, 0)",
    );
}

#[test]
fn tiny_and_huge_directions_are_accepted() {
    for direction in [
        [TINY, 0.0, 0.0],
        [0.0, -TINY, 0.0],
        [0.0, 0.0, -TINY],
        [TINY, TINY, -TINY],
        [1e-38, 0.0, -1e-38],
        [f32::MAX, f32::MAX, -f32::MAX],
        [0.0, -0.0, 1.0],
        [-0.0, 1e-45, -0.0],
    ] {
        let light = SpotLight {
            direction,
            ..SpotLight::VRML97
        };
        assert_eq!(light.validate(), Ok(()), "direction {direction:?}");
        assert!(fast::Light::compile(&light).is_ok(), "{direction:?}");
        assert!(precise::Light::compile(&light).is_ok(), "{direction:?}");
    }
}

#[test]
fn beam_width_greater_than_cut_off_angle_is_valid() {
    for (beam_width, cut_off_angle) in [
        (1.5, 0.1),
        (HALF_PI_F32, 1e-30),
        (HALF_PI_F32, TINY),
        (0.5, 0.5),
        (1.570796, 0.785398),
    ] {
        let light = SpotLight {
            beam_width,
            cut_off_angle,
            ..SpotLight::VRML97
        };
        assert_eq!(
            light.validate(),
            Ok(()),
            "BW {beam_width}, CO {cut_off_angle}"
        );
        assert!(fast::Light::compile(&light).is_ok());
        assert!(precise::Light::compile(&light).is_ok());
    }
}

#[test]
fn on_false_is_valid() {
    let light = SpotLight {
        on: false,
        ..SpotLight::VRML97
    };
    assert_eq!(light.validate(), Ok(()));
    assert!(fast::Light::compile(&light).is_ok());
    assert!(precise::Light::compile(&light).is_ok());
}

#[test]
fn first_offending_component_is_reported() {
    let light = SpotLight {
        attenuation: [1.0, -1.0, -2.0],
        ..SpotLight::VRML97
    };
    let e = light.validate().unwrap_err();
    assert_error(
        &e,
        Field::Attenuation,
        Some(1),
        -1.0,
        Allowed::NonNegative,
        "attenuation (1, -1, -2)",
    );
    let light = SpotLight {
        color: [f32::NAN, 2.0, -1.0],
        ..SpotLight::VRML97
    };
    let e = light.validate().unwrap_err();
    assert_error(
        &e,
        Field::Color,
        Some(0),
        f32::NAN,
        Allowed::UnitInterval,
        "color (NaN, 2, -1)",
    );
}

/// `validate` documents "in the node's field order; returns the first offending field". The node's
/// order (ISO/IEC 14772-1 §6.45, and the spec table) is ambientIntensity, attenuation, beamWidth,
/// color, cutOffAngle, direction, intensity, location, on, radius.
#[test]
fn first_offending_field_in_node_order() {
    let bad = |field: Field| -> (Field, Option<u8>, f32) {
        match field {
            Field::AmbientIntensity => (field, None, 2.0),
            Field::Attenuation => (field, Some(0), -1.0),
            Field::BeamWidth => (field, None, 0.0),
            Field::Color => (field, Some(0), 2.0),
            Field::CutOffAngle => (field, None, 0.0),
            Field::Direction => (field, Some(0), f32::INFINITY),
            Field::Intensity => (field, None, -1.0),
            Field::Location => (field, Some(0), f32::NAN),
            Field::Radius => (field, None, -1.0),
            Field::On => unreachable!(),
        }
    };
    let order = [
        Field::AmbientIntensity,
        Field::Attenuation,
        Field::BeamWidth,
        Field::Color,
        Field::CutOffAngle,
        Field::Direction,
        Field::Intensity,
        Field::Location,
        Field::Radius,
    ];
    // Every pair of invalid fields: the one earlier in the node is reported.
    let mut wrong = Vec::new();
    for (i, &first) in order.iter().enumerate() {
        for &second in &order[i + 1..] {
            let (f1, c1, v1) = bad(first);
            let (f2, c2, v2) = bad(second);
            let mut light = with(f1, c1, v1);
            let other = with(f2, c2, v2);
            match f2 {
                Field::Attenuation => light.attenuation = other.attenuation,
                Field::BeamWidth => light.beam_width = other.beam_width,
                Field::Color => light.color = other.color,
                Field::CutOffAngle => light.cut_off_angle = other.cut_off_angle,
                Field::Direction => light.direction = other.direction,
                Field::Intensity => light.intensity = other.intensity,
                Field::Location => light.location = other.location,
                Field::Radius => light.radius = other.radius,
                _ => unreachable!(),
            }
            let e = light.validate().unwrap_err();
            if e.field != first {
                wrong.push(format!(
                    "{first:?} and {second:?} both invalid: reported {:?}",
                    e.field
                ));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "not the first offending field in node order:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn allowed_contains() {
    assert!(Allowed::UnitInterval.contains(0.0));
    assert!(Allowed::UnitInterval.contains(1.0));
    assert!(!Allowed::UnitInterval.contains(above(1.0)));
    assert!(!Allowed::UnitInterval.contains(-TINY));
    assert!(Allowed::NonNegative.contains(0.0));
    assert!(Allowed::NonNegative.contains(f32::MAX));
    assert!(!Allowed::NonNegative.contains(f32::INFINITY));
    assert!(Allowed::Angle.contains(TINY));
    assert!(Allowed::Angle.contains(HALF_PI_F32));
    assert!(!Allowed::Angle.contains(above(HALF_PI_F32)));
    assert!(!Allowed::Angle.contains(0.0));
    assert!(!Allowed::Angle.contains(-0.0));
    assert!(Allowed::Finite.contains(-f32::MAX));
    assert!(!Allowed::Finite.contains(f32::NEG_INFINITY));
    for allowed in [
        Allowed::UnitInterval,
        Allowed::NonNegative,
        Allowed::Angle,
        Allowed::Finite,
        Allowed::NonZero,
    ] {
        assert!(!allowed.contains(f32::NAN), "{allowed:?}");
        assert!(
            allowed.to_string().contains(allowed_text(allowed)),
            "{allowed:?}: {}",
            allowed
        );
    }
}

#[test]
fn field_names_are_the_vrml_names() {
    for field in [
        Field::AmbientIntensity,
        Field::Attenuation,
        Field::BeamWidth,
        Field::Color,
        Field::CutOffAngle,
        Field::Direction,
        Field::Intensity,
        Field::Location,
        Field::On,
        Field::Radius,
    ] {
        assert_eq!(field.vrml_name(), vrml_name(field));
        assert_eq!(field.to_string(), vrml_name(field));
    }
}

#[test]
fn display_examples() {
    let text = |l: SpotLight| l.validate().unwrap_err().to_string();
    let t = text(with(Field::CutOffAngle, None, 2.0));
    assert!(t.starts_with("cutOffAngle = 2 "), "{t:?}");
    assert!(t.contains("(0, pi/2]"), "{t:?}");
    let t = text(with(Field::Color, Some(2), -0.5));
    assert!(t.starts_with("color[2] = -0.5 "), "{t:?}");
    assert!(t.contains("[0, 1]"), "{t:?}");
    let t = text(with(Field::Radius, None, f32::NEG_INFINITY));
    assert!(t.starts_with("radius = -inf "), "{t:?}");
    assert!(t.contains("[0, inf)"), "{t:?}");
    let t = text(with(Field::Direction, Some(2), 0.0));
    assert!(t.starts_with("direction = 0 0 0 "), "{t:?}");
    assert!(t.contains("non-zero"), "{t:?}");
}

// ---------------------------------------------------------------------------------------------
// Defaults
// ---------------------------------------------------------------------------------------------

#[test]
fn defaults_are_vrml97() {
    assert_eq!(SpotLight::default(), SpotLight::VRML97);
    let d = SpotLight::default();
    assert_eq!(d.ambient_intensity, 0.0);
    assert_eq!(d.attenuation, [1.0, 0.0, 0.0]);
    assert_eq!(d.beam_width, 1.570796);
    assert_eq!(d.color, [1.0, 1.0, 1.0]);
    assert_eq!(d.cut_off_angle, 0.785398);
    assert_eq!(d.direction, [0.0, 0.0, -1.0]);
    assert_eq!(d.intensity, 1.0);
    assert_eq!(d.location, [0.0, 0.0, 0.0]);
    assert!(d.on);
    assert_eq!(d.radius, 100.0);
    // No -0.0 hiding in the defaults.
    assert_eq!(d.ambient_intensity.to_bits(), 0);
    assert!(d.location.iter().all(|c| c.to_bits() == 0));
    // The default light is valid and is a hard edge (beamWidth > cutOffAngle).
    assert_eq!(d.validate(), Ok(()));
    assert!(d.beam_width > d.cut_off_angle);
    assert!(fast::Light::compile(&d).is_ok());
    assert!(precise::Light::compile(&d).is_ok());
}

// ---------------------------------------------------------------------------------------------
// CompileError
// ---------------------------------------------------------------------------------------------

fn transform_errors<T: Tier>() {
    let light = SpotLight::VRML97;
    // A NaN or infinite entry anywhere in the linear part or the translation.
    for row in 0..3u8 {
        for column in 0..4u8 {
            for value in NON_FINITE {
                let mut a = Affine::IDENTITY;
                if column < 3 {
                    a.linear[row as usize][column as usize] = value;
                } else {
                    a.translation[row as usize] = value;
                }
                let context = format!("{}: entry [{row}][{column}] = {value}", T::NAME);
                match Light::<T>::compile_placed(&light, &a) {
                    Err(CompileError::Transform(e)) => {
                        match e {
                            TransformError::NotFinite {
                                row: r,
                                column: c,
                                value: v,
                            } => {
                                assert_eq!((r, c), (row, column), "{context}");
                                assert!(same_value(v, value), "{context}: value {v}");
                            }
                            other => panic!("{context}: expected NotFinite, got {other:?}"),
                        }
                        let text = CompileError::Transform(e).to_string();
                        assert_eq!(text, e.to_string(), "{context}");
                        assert!(
                            text.contains(&format!("[{row}][{column}]")),
                            "{context}: {text:?}"
                        );
                        assert!(text.contains(&format!("{value}")), "{context}: {text:?}");
                        assert!(text.contains("finite"), "{context}: {text:?}");
                    }
                    other => panic!("{context}: expected a transform error, got {other:?}"),
                }
            }
        }
    }
    // A zero scale is singular.
    for s in [[1.0, 0.0, 1.0], [0.0, 0.0, 0.0], [-0.0, 2.0, 3.0]] {
        let context = format!("{}: scale {s:?}", T::NAME);
        match Light::<T>::compile_placed(&light, &Affine::scale(s)) {
            Err(CompileError::Transform(e)) => {
                match e {
                    TransformError::Singular { determinant } => {
                        assert_eq!(determinant, 0.0, "{context}")
                    }
                    other => panic!("{context}: expected Singular, got {other:?}"),
                }
                let text = CompileError::Transform(e).to_string();
                assert!(text.contains("singular"), "{context}: {text:?}");
                assert!(text.contains("invertible"), "{context}: {text:?}");
            }
            other => panic!("{context}: expected a transform error, got {other:?}"),
        }
    }
    // Rank 2 without a zero entry on the diagonal.
    let rank2 = Affine {
        linear: [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]],
        translation: [0.0; 3],
    };
    assert!(matches!(
        Light::<T>::compile_placed(&light, &rank2),
        Err(CompileError::Transform(TransformError::Singular { .. }))
    ));
    // Reflections and negative uniform scales are invertible: they compile.
    for a in [
        Affine::scale([-1.0, 1.0, 1.0]),
        Affine::scale([-2.0, -2.0, -2.0]),
    ] {
        assert!(Light::<T>::compile_placed(&light, &a).is_ok(), "{a:?}");
    }
}

#[test]
fn compile_rejects_bad_transforms() {
    transform_errors::<fast::Fast>();
    transform_errors::<precise::Precise>();
}

fn assert_location_out_of_range<T: Tier>(
    result: Result<Light<T>, CompileError>,
    component: u8,
    value: f64,
    context: &str,
) {
    match result {
        Err(CompileError::LocationOutOfRange {
            component: c,
            value: v,
        }) => {
            assert_eq!(c, component, "{context}");
            assert_eq!(v, value, "{context}");
            let text = CompileError::LocationOutOfRange {
                component: c,
                value: v,
            }
            .to_string();
            assert!(text.contains("location"), "{context}: {text:?}");
            assert!(
                text.contains(&format!("[{component}]")),
                "{context}: {text:?}"
            );
            assert!(text.contains(&format!("{value}")), "{context}: {text:?}");
            assert!(text.contains("2^30"), "{context}: {text:?}");
        }
        other => panic!("{context}: expected LocationOutOfRange, got {other:?}"),
    }
}

fn location_limits<T: Tier>() {
    assert_eq!(LOCATION_LIMIT, 1073741824.0);
    let limit = LOCATION_LIMIT as f32;
    assert_eq!(limit as f64, LOCATION_LIMIT);
    // At the limit: accepted, in every component and sign.
    for location in [
        [limit, -limit, limit],
        [-limit, limit, -limit],
        [limit, 0.0, 0.0],
    ] {
        let light = SpotLight {
            location,
            ..SpotLight::VRML97
        };
        assert!(Light::<T>::compile(&light).is_ok(), "{location:?}");
    }
    // Just beyond it.
    for i in 0..3u8 {
        for sign in [1.0f32, -1.0] {
            let mut location = [0.0f32; 3];
            location[i as usize] = sign * above(limit);
            let light = SpotLight {
                location,
                ..SpotLight::VRML97
            };
            // Validation accepts any finite location; compiling limits it.
            assert_eq!(light.validate(), Ok(()));
            assert_location_out_of_range(
                Light::<T>::compile(&light),
                i,
                (sign * above(limit)) as f64,
                &format!("{}: location {location:?}", T::NAME),
            );
        }
    }
    // Far beyond, with the first offending component reported.
    let light = SpotLight {
        location: [1.0, -1e30, f32::MAX],
        ..SpotLight::VRML97
    };
    assert_location_out_of_range(
        Light::<T>::compile(&light),
        1,
        -1e30f32 as f64,
        &format!("{}: location (1, -1e30, MAX)", T::NAME),
    );
    // The world location counts: a translation or a scale can move a light out of range.
    assert_location_out_of_range(
        Light::<T>::compile_placed(
            &SpotLight::VRML97,
            &Affine::translation([0.0, 0.0, 2147483648.0]),
        ),
        2,
        2147483648.0,
        &format!("{}: translated by 2^31", T::NAME),
    );
    let light = SpotLight {
        location: [0.0, 536870912.0, 0.0],
        ..SpotLight::VRML97
    };
    assert_location_out_of_range(
        Light::<T>::compile_placed(&light, &Affine::scale([4.0, 4.0, 4.0])),
        1,
        2147483648.0,
        &format!("{}: 2^29 scaled by 4", T::NAME),
    );
    assert!(Light::<T>::compile_placed(&light, &Affine::scale([2.0, 2.0, 2.0])).is_ok());
}

#[test]
fn compile_rejects_locations_beyond_the_limit() {
    location_limits::<fast::Fast>();
    location_limits::<precise::Precise>();
}

/// ‖a‖_F·‖a⁻¹‖_F, from the entries (a diagonal matrix's inverse is exact).
fn diagonal_condition(s: [f32; 3]) -> f64 {
    let s = s.map(|x| x as f64);
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    norm(s) * norm(s.map(|x| 1.0 / x))
}

fn condition_limit<E: Evaluate>() {
    assert_eq!(CONDITION_LIMIT, 16777216.0);
    let light = SpotLight {
        location: [1.0, -2.0, 3.0],
        ..SpotLight::VRML97
    };
    // A squashed axis: κ_F = √(2 + ε²)·√(2 + ε⁻²) ≈ √2/ε, on both sides of 2^24.
    let inside = [1.0, 1.0, 1.0 / 11_800_000.0];
    let beyond = [1.0, 1.0, 1.0 / 11_900_000.0];
    assert!(diagonal_condition(inside) < CONDITION_LIMIT);
    assert!(diagonal_condition(beyond) > CONDITION_LIMIT);
    // Under a rotation too, and under a stretch by the same ratio: the Frobenius norms do not
    // see the orientation or the overall size.
    let rotation = Affine::rotation([0.3, -0.5, 0.8], 1.1);
    let orient = |s: [f32; 3]| {
        Affine::translation([5.0, 0.0, -1.0])
            .then_apply(&rotation)
            .then_apply(&Affine::scale(s))
    };
    for (s, refused) in [
        (inside, false),
        (beyond, true),
        (inside.map(|c| -1e3 * c), false),
        (beyond.map(|c| 1e3 * c), true),
    ] {
        for a in [Affine::scale(s), orient(s)] {
            let context = format!("{}: {a:?}", E::NAME);
            match E::compile_placed(&light, &a) {
                Err(CompileError::IllConditioned { condition }) => {
                    assert!(refused, "{context}: refused at {condition}");
                    assert!(condition > CONDITION_LIMIT, "{context}: {condition}");
                    let expected = diagonal_condition(s);
                    assert!(
                        (condition / expected - 1.0).abs() < 1e-5,
                        "{context}: condition {condition}, expected {expected}"
                    );
                    let text = CompileError::IllConditioned { condition }.to_string();
                    assert!(text.contains("ill-conditioned"), "{context}: {text:?}");
                    assert!(
                        text.contains(&format!("{condition}")),
                        "{context}: {text:?}"
                    );
                    assert!(text.contains("2^24"), "{context}: {text:?}");
                }
                Ok(_) => assert!(!refused, "{context}: compiled"),
                Err(other) => panic!("{context}: {other:?}"),
            }
        }
    }
    // A uniform scale of any size, reflected or not, is perfectly conditioned.
    for s in [1e-30f32, 1e30] {
        let a = Affine::scale([s, -s, s]);
        assert!(E::compile_placed(&SpotLight::VRML97, &a).is_ok(), "{s}");
    }
    // An invalid light is reported first, a singular transform as singular.
    let invalid = SpotLight {
        cut_off_angle: 0.0,
        ..light
    };
    assert!(matches!(
        E::compile_placed(&invalid, &Affine::scale(beyond)),
        Err(CompileError::Light(_))
    ));
    assert!(matches!(
        E::compile_placed(&light, &Affine::scale([1.0, 1.0, 0.0])),
        Err(CompileError::Transform(TransformError::Singular { .. }))
    ));
    // The condition comes before the location: a light the transform puts out of range is
    // ill-conditioned first.
    assert!(matches!(
        E::compile_placed(
            &SpotLight {
                location: [0.0, 0.0, 1e38],
                ..light
            },
            &Affine::scale(beyond)
        ),
        Err(CompileError::IllConditioned { .. })
    ));
}

#[test]
fn compile_rejects_ill_conditioned_transforms() {
    condition_limit::<fast::Light>();
    condition_limit::<precise::Light>();
    condition_limit::<LibmLight>();
    condition_limit::<MicromathLight>();
}

#[test]
fn compile_aliases_report_invalid_fields() {
    let light = SpotLight {
        cut_off_angle: 0.0,
        ..SpotLight::VRML97
    };
    match fast::Light::compile(&light) {
        Err(CompileError::Light(e)) => {
            assert_error(&e, Field::CutOffAngle, None, 0.0, Allowed::Angle, "fast")
        }
        other => panic!("fast: {other:?}"),
    }
    match precise::Light::compile(&light) {
        Err(CompileError::Light(e)) => {
            assert_error(&e, Field::CutOffAngle, None, 0.0, Allowed::Angle, "precise")
        }
        other => panic!("precise: {other:?}"),
    }
    // The From conversion wraps the field error.
    let e = light.validate().unwrap_err();
    assert_eq!(CompileError::from(e), CompileError::Light(e));
    // An invalid light is reported before a bad transform.
    match fast::Light::compile_placed(&light, &Affine::scale([0.0, 1.0, 1.0])) {
        Err(CompileError::Light(e)) => assert_eq!(e.field, Field::CutOffAngle),
        other => panic!("{other:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// Re-aiming and moving a compiled light
// ---------------------------------------------------------------------------------------------

fn set_direction_errors<T: Tier>() {
    let base = SpotLight {
        beam_width: 0.2,
        cut_off_angle: 0.5,
        direction: [1.0, 2.0, -3.0],
        location: [1.0, -2.0, 0.5],
        ..SpotLight::VRML97
    };
    let original = Light::<T>::compile(&base).unwrap();
    let mut light = original;
    for direction in [[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0]] {
        match light.set_direction(direction) {
            Err(CompileError::Light(e)) => assert_error(
                &e,
                Field::Direction,
                None,
                0.0,
                Allowed::NonZero,
                &format!("{}: set_direction({direction:?})", T::NAME),
            ),
            other => panic!("{}: set_direction({direction:?}): {other:?}", T::NAME),
        }
        assert_eq!(
            light,
            original,
            "{}: light changed by a failed set_direction",
            T::NAME
        );
    }
    for i in 0..3u8 {
        for value in NON_FINITE {
            let mut direction = [0.0, 0.0, -1.0];
            direction[i as usize] = value;
            match light.set_direction(direction) {
                Err(CompileError::Light(e)) => assert_error(
                    &e,
                    Field::Direction,
                    Some(i),
                    value,
                    Allowed::Finite,
                    &format!("{}: set_direction({direction:?})", T::NAME),
                ),
                other => panic!("{}: set_direction({direction:?}): {other:?}", T::NAME),
            }
            assert_eq!(light, original, "{}: light changed", T::NAME);
        }
    }
    // A valid re-aim gives exactly the light compiled with that direction.
    for direction in [[0.0, 0.0, -1.0], [3.0, -1.0, 0.5], [TINY, 0.0, 0.0]] {
        let mut aimed = original;
        aimed.set_direction(direction).unwrap();
        let compiled = Light::<T>::compile(&SpotLight { direction, ..base }).unwrap();
        assert_eq!(aimed, compiled, "{}: set_direction({direction:?})", T::NAME);
    }
}

#[test]
fn set_direction_rejects_zero_and_non_finite() {
    set_direction_errors::<fast::Fast>();
    set_direction_errors::<precise::Precise>();
}

fn set_location_errors<T: Tier>() {
    let base = SpotLight {
        location: [1.0, -2.0, 0.5],
        ..SpotLight::VRML97
    };
    let original = Light::<T>::compile(&base).unwrap();
    let mut light = original;
    for i in 0..3u8 {
        for value in NON_FINITE {
            let mut location = [0.0; 3];
            location[i as usize] = value;
            match light.set_location(location) {
                Err(CompileError::Light(e)) => assert_error(
                    &e,
                    Field::Location,
                    Some(i),
                    value,
                    Allowed::Finite,
                    &format!("{}: set_location({location:?})", T::NAME),
                ),
                other => panic!("{}: set_location({location:?}): {other:?}", T::NAME),
            }
            assert_eq!(light, original, "{}: light changed", T::NAME);
        }
    }
    let location = [0.0, 0.0, -above(LOCATION_LIMIT as f32)];
    assert_location_out_of_range::<T>(
        light.set_location(location).map(|()| light),
        2,
        -above(LOCATION_LIMIT as f32) as f64,
        &format!("{}: set_location beyond the limit", T::NAME),
    );
    assert_eq!(light, original, "{}: light changed", T::NAME);
    let location = [3.0, 0.25, -7.5];
    let mut moved = original;
    moved.set_location(location).unwrap();
    assert_eq!(
        moved,
        Light::<T>::compile(&SpotLight { location, ..base }).unwrap()
    );
}

#[test]
fn set_location_rejects_non_finite_and_out_of_range() {
    set_location_errors::<fast::Fast>();
    set_location_errors::<precise::Precise>();
}
