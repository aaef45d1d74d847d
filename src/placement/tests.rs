//! Placement's arithmetic, tested: exact products, the fixed-point world location, and the
//! compensated sums.

extern crate std;
use super::*;
use std::vec::Vec;

/// Magnitudes from 0 to the largest each operand takes, both signs.
fn operands() -> impl Iterator<Item = i64> {
    let mut x = 0x9e37_79b9_7f4a_7c15u64;
    let edges = [
        0,
        1,
        -1,
        (1 << 62),
        -(1 << 62),
        i64::MAX,
        -i64::MAX,
        1 << 31,
        u32::MAX as i64,
    ];
    edges.into_iter().chain((0..4000).map(move |k| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        // Every magnitude class: shift the draw down by 0..63 bits.
        let m = (x >> 1) >> (k % 63);
        if x & 1 == 0 {
            m as i64
        } else {
            -(m as i64)
        }
    }))
}

#[test]
fn products_are_exact() {
    let pairs: Vec<i64> = operands().collect();
    for (i, &a) in pairs.iter().enumerate() {
        let a = a.clamp(-(1 << 62), 1 << 62);
        for &b in pairs.iter().skip(i % 7).step_by(97) {
            assert_eq!(mul_i64(a, b), a as i128 * b as i128, "{a} · {b}");
        }
    }
    let m = [
        [1 << 62, -(1 << 62), 3],
        [-5, 1 << 61, -(1 << 62)],
        [7, 11, -13],
    ];
    let v = [i64::MAX, -i64::MAX, 12345];
    let expected = m.map(|row| (0..3).map(|c| row[c] as i128 * v[c] as i128).sum::<i128>());
    assert_eq!(map(&m, &v), expected);
}

/// The fixed-point world location against the f64 one (within a raw unit of exact) for
/// locations the f32 path takes exactly (24 significant bits) under transforms of every
/// scale, dense or along the axes, translated or not: within 3 raw units, or refused
/// alike; and without a transform, any location, exactly.
#[test]
fn fixed_world_location_is_the_exact_one() {
    let mut next = crate::math::draws(0x2545_f491_4f6c_dd1d);
    let entry = |r: u64, spread: u64| {
        let m = (r >> 40) as f32 / (1u64 << 24) as f32 - 0.5;
        m * libm::exp2f(((r >> 8) % (2 * spread + 1)) as f32 - spread as f32)
    };
    let (mut compared, mut refused) = (0, 0);
    for k in 0..100_000u64 {
        let bits = [0; 3].map(|_| {
            let r = next();
            let c = (r as u32 >> 1 >> ((r >> 40) % 32)) as i32;
            // At most 24 significant bits: f32 holds the value exactly.
            let c = c & !(((1u64 << (32 - c.leading_zeros()).saturating_sub(24)) - 1) as i32);
            if r >> 63 == 0 {
                c
            } else {
                -c
            }
        });
        let p = bits.map(|c| c as f32 / 65536.0);
        let spread = [0, 4, 20, 60][(k % 4) as usize];
        let mut a = Affine {
            linear: [0; 3].map(|_| [0; 3].map(|_| entry(next(), spread))),
            translation: [0; 3].map(|_| entry(next(), spread) * 2000.0),
        };
        match k % 5 {
            0 => a.linear = Affine::IDENTITY.linear,
            1 => a.translation = [0.0; 3],
            2 => a = Affine::scale([entry(next(), spread), 1.0, -2.0]),
            _ => {}
        }
        match (world_location(&a, p), world_location_fixed(&a, bits)) {
            (Ok(exact), Ok(fixed)) => {
                for i in 0..3 {
                    assert!(
                        exact[i].abs_diff(fixed[i]) <= 3,
                        "{a:?} {p:?}: {exact:?} {fixed:?}"
                    );
                }
                compared += 1;
            }
            (
                Err(CompileError::LocationOutOfRange { component, value }),
                Err(CompileError::LocationOutOfRange {
                    component: c,
                    value: v,
                }),
            ) => {
                assert_eq!(component, c, "{a:?} {p:?}");
                assert!(
                    v.is_infinite() || (v - value).abs() <= 1e-15 * value.abs(),
                    "{a:?} {p:?}: {value} {v}"
                );
                refused += 1;
            }
            (exact, fixed) => {
                // Only at the limit itself (within the rounding of either).
                let near = |r: &Result<[i64; 3], CompileError>| match r {
                    Ok(raw) => raw.iter().any(|c| c.unsigned_abs() >= (1 << 62) - 4),
                    Err(CompileError::LocationOutOfRange { value, .. }) => {
                        value.abs() <= LOCATION_LIMIT * (1.0 + 1e-15)
                    }
                    Err(_) => false,
                };
                assert!(
                    near(&exact) || near(&fixed),
                    "{a:?} {p:?}: {exact:?} {fixed:?}"
                );
            }
        }
    }
    assert!(compared > 50_000 && refused > 1_000, "{compared} {refused}");
    for c in [0, 1, -1, i32::MAX, i32::MIN, 12345678] {
        let raw = world_location_fixed(&Affine::IDENTITY, [c, c.wrapping_neg(), c / 3]).unwrap();
        assert_eq!(raw, [c, c.wrapping_neg(), c / 3].map(|c| (c as i64) << 16));
    }
}

#[test]
fn compensated_sums_are_exact_where_the_plain_one_is_not() {
    // 2^40 + 2^-20 − 2^40: the plain sum loses the small term.
    let a = Affine {
        linear: [[1099511627776.0, 1.0, 0.0], [0.0; 3], [0.0; 3]],
        translation: [0.0; 3],
    };
    let p = [1.0, 9.536743e-7, 0.0];
    let t = Affine {
        translation: [-1099511627776.0, 0.0, 0.0],
        ..a
    };
    let (hi, lo) = apply_compensated(&t, p)[0];
    assert_eq!(hi + lo, 9.536743e-7f32 as f64);
    assert_eq!(t.apply(math::widen(p))[0], 0.0);
    assert_eq!(world_location(&t, p).unwrap()[0], 4096);
}
