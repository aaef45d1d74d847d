//! Shifts and bit lengths: `x · 2^shift` saturating or flushing for any shift, the number of
//! significant bits (without `CLZ` where the target has none), and a 64-bit right shift on
//! 32-bit halves.

use super::CLZ;

/// `x · 2^shift`, truncated toward zero, saturating at `cap` (for any shift), in one width:
/// [`shift_saturating`] (u64) and, for the 32-bit kernel, [`shift_saturating32`] (u32).
macro_rules! shift_saturating {
    ($(#[$attr:meta])* $name:ident, $t:ty) => {
        $(#[$attr])*
        pub(crate) fn $name(x: $t, shift: i32, cap: $t) -> $t {
            if shift >= 0 {
                if shift >= <$t>::BITS as i32 || x > cap >> shift {
                    if x == 0 {
                        0
                    } else {
                        cap
                    }
                } else {
                    x << shift
                }
            } else if shift <= -(<$t>::BITS as i32) {
                0
            } else {
                (x >> -shift).min(cap)
            }
        }
    };
}

shift_saturating!(
    /// `x · 2^shift`, truncated toward zero, saturating at `cap` (for any shift).
    shift_saturating,
    u64
);
shift_saturating!(
    /// [`shift_saturating`] in 32 bits.
    #[inline(always)]
    shift_saturating32,
    u32
);

/// The number of significant bits of `x` (0 for 0): `CLZ` where the target has it, else
/// [`bit_length_search`].
#[inline(always)]
pub(crate) fn bit_length(x: u32) -> u32 {
    if CLZ {
        32 - x.leading_zeros()
    } else {
        bit_length_search(x)
    }
}

/// [`bit_length`] by a binary search and a nibble table.
#[inline(always)]
fn bit_length_search(x: u32) -> u32 {
    let (mut x, mut n) = (x, 0);
    if x >> 16 != 0 {
        x >>= 16;
        n += 16;
    }
    if x >> 8 != 0 {
        x >>= 8;
        n += 8;
    }
    if x >> 4 != 0 {
        x >>= 4;
        n += 4;
    }
    n + NIBBLE_BITS[(x & 15) as usize] as u32
}

/// [`bit_length`] of `x` < 2^16, quickest for small `x`: `CLZ` where the target has it, else
/// one comparison per nibble from the bottom and a table (2–5 instructions for x < 16 on a
/// Cortex-M0, where the screen's scale of an offset a few world units long lands).
#[inline(always)]
pub(crate) fn bit_length16(x: u32) -> u32 {
    if CLZ {
        32 - x.leading_zeros()
    } else if x < 1 << 4 {
        NIBBLE_BITS[x as usize] as u32
    } else if x < 1 << 8 {
        4 + NIBBLE_BITS[(x >> 4) as usize] as u32
    } else if x < 1 << 12 {
        8 + NIBBLE_BITS[(x >> 8) as usize] as u32
    } else {
        12 + NIBBLE_BITS[((x >> 12) & 15) as usize] as u32
    }
}

/// The significant bits of each nibble.
const NIBBLE_BITS: [u8; 16] = [0, 1, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4];

/// The number of significant bits of `x` (0 for 0), on 32-bit halves.
#[inline(always)]
pub(crate) fn bit_length64(x: u64) -> u32 {
    let hi = (x >> 32) as u32;
    if hi != 0 {
        32 + bit_length(hi)
    } else {
        bit_length(x as u32)
    }
}

/// `m >> e` for `e < 64` when the result is below 2^32, on 32-bit halves (no 64-bit shift call).
#[inline(always)]
pub(crate) fn shr64(m: u64, e: u32) -> u32 {
    let (hi, lo) = ((m >> 32) as u32, m as u32);
    if e >= 32 {
        hi >> (e - 32)
    } else if e == 0 {
        lo
    } else {
        (lo >> e) | (hi << (32 - e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shifts_saturate_and_flush() {
        assert_eq!(shift_saturating(3, 2, 100), 12);
        assert_eq!(shift_saturating(3, 6, 100), 100);
        assert_eq!(shift_saturating(0, 90, 100), 0);
        assert_eq!(shift_saturating(u64::MAX, -70, 100), 0);
        assert_eq!(shift_saturating(1000, -2, 100), 100);
        assert_eq!(shift_saturating(1, 63, u64::MAX), 1 << 63);
        assert_eq!(shift_saturating(2, 63, u64::MAX), u64::MAX);
    }

    #[test]
    fn bit_length_matches_leading_zeros() {
        for x in (0..1u32 << 16)
            .chain((0..32).flat_map(|e| [1u32 << e, (1u32 << e) - 1, (1u32 << e) + 1]))
            .chain([u32::MAX])
        {
            assert_eq!(bit_length(x), 32 - x.leading_zeros(), "{x}");
            assert_eq!(bit_length_search(x), 32 - x.leading_zeros(), "{x}");
            if x < 1 << 16 {
                assert_eq!(bit_length16(x), 32 - x.leading_zeros(), "{x}");
            }
        }
        for e in 0..64 {
            for x in [1u64 << e, (1u64 << e) - 1, (1u64 << e) | 1, u64::MAX >> e] {
                assert_eq!(bit_length64(x), 64 - x.leading_zeros(), "{x}");
            }
        }
    }

    #[test]
    fn shr64_is_a_shift() {
        for e in 0..64u32 {
            for m in [
                u64::MAX,
                1 << 63,
                0x1234_5678_9abc_def0,
                12345,
                (1u64 << 40) + 7,
            ] {
                let want = m >> e;
                if want >> 32 == 0 {
                    assert_eq!(shr64(m, e) as u64, want, "{m} >> {e}");
                }
            }
        }
    }
}
