//! Field values of the classic encoding (ISO/IEC 14772-1 §5.3): numbers, vectors, rotations,
//! booleans, integers and strings, read or skipped by their structure.

use crate::error::{Detail, Expected, FieldType, SceneError};
use crate::lex::{string_contents, Kind, Lexer, Token};
use crate::nodes::{TransformField, TransformFields};
use spotlight::{Field, SpotLight};

pub(crate) fn keyword(lex: &mut Lexer<'_>, k: &'static str) -> Result<(), SceneError> {
    let t = lex.next()?;
    if t.is(k) {
        Ok(())
    } else {
        Err(lex.unexpected(Expected::Keyword(k), &t))
    }
}

/// Skips one field value of any type by its structure: a run of numbers, a boolean, a string, a
/// bracketed list, `NULL`, `USE name`, `IS name` (in a PROTO body) or a node.
pub(crate) fn skip_value(lex: &mut Lexer<'_>) -> Result<(), SceneError> {
    let t = lex.next()?;
    match t.kind {
        Kind::OpenBracket => lex.skip_balanced(t),
        Kind::Str => Ok(()),
        Kind::Word if t.is_numeric() => {
            while lex.peek()?.is_numeric() {
                lex.next()?;
            }
            Ok(())
        }
        Kind::Word if t.is("TRUE") || t.is("FALSE") || t.is("NULL") => Ok(()),
        Kind::Word if t.is("USE") || t.is("IS") => lex.word(Expected::Name).map(drop),
        Kind::Word => {
            if t.is("DEF") {
                lex.word(Expected::Name)?;
                lex.word(Expected::Node)?;
            }
            let open = lex.expect(Kind::OpenBrace, Expected::OpenBrace)?;
            lex.skip_balanced(open)
        }
        _ => Err(lex.unexpected(Expected::Value(FieldType::Any), &t)),
    }
}

/// Whether `t` can start a node statement (a word that is not a number or a boolean).
pub(crate) fn starts_node(t: &Token<'_>) -> bool {
    t.kind == Kind::Word && !t.is_numeric() && !t.is("TRUE") && !t.is("FALSE")
}

/// A number in the VRML97 grammar (`[+-]`, digits, one `.`, an exponent), as f32.
pub(crate) fn number(lex: &mut Lexer<'_>, ty: FieldType) -> Result<f32, SceneError> {
    let t = lex.next()?;
    let valid = t.is_numeric()
        && t.text.bytes().any(|b| b.is_ascii_digit())
        && t.text
            .bytes()
            .all(|b| matches!(b, b'0'..=b'9' | b'+' | b'-' | b'.' | b'e' | b'E'));
    match t.text.parse::<f32>() {
        Ok(x) if valid && x.is_finite() => Ok(x),
        Ok(_) if valid => Err(lex.error(t.start, Detail::NumberOutOfRange(t.found()))),
        _ => Err(lex.unexpected(Expected::Value(ty), &t)),
    }
}

pub(crate) fn sf_float(lex: &mut Lexer<'_>) -> Result<f32, SceneError> {
    number(lex, FieldType::SFFloat)
}

pub(crate) fn sf_vec3f(lex: &mut Lexer<'_>) -> Result<[f32; 3], SceneError> {
    Ok([
        number(lex, FieldType::SFVec3f)?,
        number(lex, FieldType::SFVec3f)?,
        number(lex, FieldType::SFVec3f)?,
    ])
}

pub(crate) fn sf_rotation(lex: &mut Lexer<'_>) -> Result<([f32; 3], f32), SceneError> {
    let axis = [
        number(lex, FieldType::SFRotation)?,
        number(lex, FieldType::SFRotation)?,
        number(lex, FieldType::SFRotation)?,
    ];
    Ok((axis, number(lex, FieldType::SFRotation)?))
}

/// An SFBool: `TRUE` or `FALSE`, and in an XML attribute also `true` or `false`.
pub(crate) fn sf_bool(lex: &mut Lexer<'_>) -> Result<bool, SceneError> {
    let t = lex.next()?;
    let xml = lex.is_xml();
    match t.text {
        "TRUE" if t.kind == Kind::Word => Ok(true),
        "FALSE" if t.kind == Kind::Word => Ok(false),
        "true" if t.kind == Kind::Word && xml => Ok(true),
        "false" if t.kind == Kind::Word && xml => Ok(false),
        _ => Err(lex.unexpected(Expected::Value(FieldType::SFBool), &t)),
    }
}

/// An SFInt32: decimal, or `0x` hexadecimal taken as the 32 bits of the value.
pub(crate) fn sf_int32(lex: &mut Lexer<'_>) -> Result<i32, SceneError> {
    let t = lex.next()?;
    let (negative, digits) = match t.text.as_bytes().first() {
        Some(b'-') => (true, &t.text[1..]),
        Some(b'+') => (false, &t.text[1..]),
        _ => (false, t.text),
    };
    let hex = digits
        .strip_prefix("0x")
        .or_else(|| digits.strip_prefix("0X"));
    let magnitude = match hex {
        Some(h) if !h.is_empty() && !h.starts_with('+') => u32::from_str_radix(h, 16)
            .ok()
            .map(|bits| i64::from(bits as i32)),
        None if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) => {
            digits.parse::<i64>().ok()
        }
        _ => None,
    };
    let value = magnitude.map(|m| if negative { -m } else { m });
    match value {
        Some(v) if t.kind == Kind::Word => {
            i32::try_from(v).map_err(|_| lex.error(t.start, Detail::NumberOutOfRange(t.found())))
        }
        _ => Err(lex.unexpected(Expected::Value(FieldType::SFInt32), &t)),
    }
}

/// Reads an MFString value, giving each string's contents (between its quotes, escapes and
/// XML entities as written) to `each`: one string or a bracketed list, or in an XML attribute
/// the strings up to its end (or its whole value, unquoted, as one string).
pub(crate) fn strings<'a>(
    lex: &mut Lexer<'a>,
    mut each: impl FnMut(&'a str),
) -> Result<(), SceneError> {
    let contents = |t: &Token<'a>| string_contents(t.text);
    if lex.is_xml() {
        // Browsers read an unquoted value (`url="a.x3d"`) as one string.
        if lex.peek()?.kind == Kind::Word {
            each(lex.rest());
            return Ok(());
        }
        loop {
            let s = lex.next()?;
            match s.kind {
                Kind::End => return Ok(()),
                Kind::Str => each(contents(&s)),
                _ => return Err(lex.unexpected(Expected::String, &s)),
            }
        }
    }
    let t = lex.next()?;
    match t.kind {
        Kind::Str => each(contents(&t)),
        Kind::OpenBracket => loop {
            let s = lex.next()?;
            match s.kind {
                Kind::CloseBracket => break,
                Kind::Str => each(contents(&s)),
                _ => return Err(lex.unexpected(Expected::String, &s)),
            }
        },
        _ => return Err(lex.unexpected(Expected::Value(FieldType::MFString), &t)),
    }
    Ok(())
}

/// An SFString: a quoted string, or in an XML attribute the whole value as written.
pub(crate) fn sf_string(lex: &mut Lexer<'_>) -> Result<(), SceneError> {
    if lex.is_xml() {
        while lex.next()?.kind != Kind::End {}
        return Ok(());
    }
    lex.expect(Kind::Str, Expected::Value(FieldType::SFString))
        .map(drop)
}

/// Reads a value of type `ty` and drops it.
pub(crate) fn check(lex: &mut Lexer<'_>, ty: FieldType) -> Result<(), SceneError> {
    match ty {
        FieldType::SFBool => sf_bool(lex).map(drop),
        FieldType::SFFloat => sf_float(lex).map(drop),
        FieldType::SFInt32 => sf_int32(lex).map(drop),
        FieldType::SFRotation => sf_rotation(lex).map(drop),
        FieldType::SFVec3f => sf_vec3f(lex).map(drop),
        FieldType::MFString => strings(lex, |_| {}),
        FieldType::SFString => sf_string(lex),
        FieldType::Any => skip_value(lex),
    }
}

/// Reads the value of the SpotLight field `field` into `light`.
pub(crate) fn light_field(
    light: &mut SpotLight,
    field: Field,
    lex: &mut Lexer<'_>,
) -> Result<(), SceneError> {
    match field {
        Field::AmbientIntensity => light.ambient_intensity = sf_float(lex)?,
        Field::Attenuation => light.attenuation = sf_vec3f(lex)?,
        Field::BeamWidth => light.beam_width = sf_float(lex)?,
        Field::Color => light.color = sf_vec3f(lex)?,
        Field::CutOffAngle => light.cut_off_angle = sf_float(lex)?,
        Field::Direction => light.direction = sf_vec3f(lex)?,
        Field::Intensity => light.intensity = sf_float(lex)?,
        Field::Location => light.location = sf_vec3f(lex)?,
        Field::On => light.on = sf_bool(lex)?,
        Field::Radius => light.radius = sf_float(lex)?,
    }
    Ok(())
}

/// Reads the value of the Transform field `field` into `transform`.
pub(crate) fn transform_field(
    transform: &mut TransformFields,
    field: TransformField,
    lex: &mut Lexer<'_>,
) -> Result<(), SceneError> {
    match field {
        TransformField::Center => transform.center = sf_vec3f(lex)?,
        TransformField::Rotation => transform.rotation = sf_rotation(lex)?,
        TransformField::Scale => transform.scale = sf_vec3f(lex)?,
        TransformField::ScaleOrientation => transform.scale_orientation = sf_rotation(lex)?,
        TransformField::Translation => transform.translation = sf_vec3f(lex)?,
    }
    Ok(())
}

/// A UNIT's conversion factor: a number above 0.
pub(crate) fn unit_factor(lex: &mut Lexer<'_>) -> Result<f32, SceneError> {
    let at = lex.peek()?;
    let factor = sf_float(lex)?;
    if factor > 0.0 {
        Ok(factor)
    } else {
        Err(lex.error(at.start, Detail::NumberOutOfRange(at.found())))
    }
}
