//! Temporal dithering: a 16-bit duty shown on an 8-bit LED as the mean of its frames.

/// The error a channel carries, in 16-bit duty steps: at most 256 (one 8-bit step is 257).
const STEP: u32 = 257;

/// One pixel's dither state: the error each channel carries from frame to frame, in 16-bit
/// duty steps, in [0, 256].
///
/// Each frame, a channel adds its 16-bit duty `v` (1.0 → 65 535) to the carry `c`, shows
/// ⌊(v + c)/257⌋ and keeps the remainder as the next carry (65 535 = 255 · 257, so an 8-bit
/// step is exactly 257 duty steps). Over n frames at a held duty v starting from carry c, the
/// outputs sum to exactly ⌊(n·v + c)/257⌋: the mean is v/257 (the duty in 8-bit steps) within
/// 128/257 of an 8-bit step divided by n from [`START`](Self::START), within one step / n from
/// any carry. Each frame shows one of the two 8-bit duties around v/257 (⌊v/257⌋ or ⌈v/257⌉),
/// so 0 stays dark and full stays 255, and no sum overflows.
///
/// A firmware keeps one per LED, in an array of its strip's size (6 bytes a pixel), across
/// frames: `Pixels::dither` (feature `smart-leds`) is the form a driver pulls.
///
/// ```
/// use spotlight::output::Carry;
///
/// let mut carry = Carry::START;
/// // A quarter of an 8-bit step: one frame in four shows 1.
/// let frames: [[u8; 3]; 4] = core::array::from_fn(|_| carry.dither([64, 0, 65_535]));
/// assert_eq!(frames.map(|f| f[0]).iter().sum::<u8>(), 1);
/// assert!(frames.iter().all(|f| f[1] == 0 && f[2] == 255));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Carry([u16; 3]);

impl Carry {
    /// Half an 8-bit step on each channel: a first frame is the nearest 8-bit duty.
    pub const START: Carry = Carry([128; 3]);

    /// Shows one frame of a pixel's 16-bit duties (1.0 → 65 535) as 8-bit duties (1.0 → 255),
    /// carrying each channel's remainder to the next frame. Integer-only, no division, no
    /// panic.
    #[inline]
    pub fn dither(&mut self, duty: [u16; 3]) -> [u8; 3] {
        let [r, g, b] = &mut self.0;
        [
            channel(duty[0], r),
            channel(duty[1], g),
            channel(duty[2], b),
        ]
    }

    /// The carried errors, in 16-bit duty steps, each in [0, 256].
    pub const fn errors(&self) -> [u16; 3] {
        self.0
    }
}

impl Default for Carry {
    /// [`Carry::START`].
    fn default() -> Self {
        Carry::START
    }
}

/// A 16-bit duty (1.0 → 65 535) as the nearest 8-bit duty (1.0 → 255): round(v/257), never a
/// tie. What one frame from [`Carry::START`] shows; integer-only, no division.
#[inline]
pub fn nearest_u8(duty: u16) -> u8 {
    step(duty, 128).0
}

/// One channel's frame: shows ⌊(v + c)/257⌋ and carries the remainder.
#[inline(always)]
fn channel(duty: u16, carry: &mut u16) -> u8 {
    let (out, next) = step(duty, *carry);
    *carry = next;
    out
}

/// (⌊(v + c)/257⌋, (v + c) mod 257) for a carry c ≤ 256 (a [`Carry`]'s are, by construction).
#[inline(always)]
fn step(duty: u16, carry: u16) -> (u8, u16) {
    // x < 65 792 = 256 · 257, so the quotient is at most 255.
    let x = u32::from(duty) + u32::from(carry);
    // x/256 exceeds x/257 by x/65 792 < 1: the quotient is x >> 8 or one less.
    let high = x >> 8;
    let q = high - u32::from(high * STEP > x);
    (q as u8, (x - q * STEP) as u16)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_is_floor_division_by_257() {
        for duty in 0..=u16::MAX {
            for carry in [0, 1, 127, 128, 129, 255, 256] {
                let x = u32::from(duty) + u32::from(carry);
                assert_eq!(step(duty, carry), ((x / 257) as u8, (x % 257) as u16));
            }
        }
    }

    #[test]
    fn nearest_is_round_to_nearest() {
        for duty in 0..=u16::MAX {
            let want = libm::floor(f64::from(duty) / 257.0 + 0.5);
            assert_eq!(f64::from(nearest_u8(duty)), want, "{duty}");
        }
        assert_eq!((nearest_u8(0), nearest_u8(65535)), (0, 255));
    }

    /// Every 16-bit duty held for n frames: the outputs sum to exactly ⌊(n·v + 128)/257⌋ (which
    /// fails if the carry is dropped or the rounding moves), so the mean is within
    /// 128/257 / n of v/257; each frame is ⌊v/257⌋ or ⌈v/257⌉.
    #[test]
    fn held_duty_means_are_exact() {
        for n in [1u32, 2, 3, 4, 7, 16, 60, 255, 256] {
            for duty in 0..=u16::MAX {
                let mut carry = Carry::START;
                let (mut sum, v) = (0u32, u32::from(duty));
                for _ in 0..n {
                    let [r, g, b] = carry.dither([duty, duty, 65535 - duty]);
                    assert_eq!(r, g);
                    let r = u32::from(r);
                    assert!(v / 257 <= r && r <= v.div_ceil(257), "{duty}: {r}");
                    let (b, w) = (u32::from(b), 65535 - v);
                    assert!(w / 257 <= b && b <= w.div_ceil(257), "{duty}: {b}");
                    sum += r;
                }
                assert_eq!(sum, (n * v + 128) / 257, "duty {duty}, {n} frames");
                let mean = f64::from(sum) / f64::from(n);
                let err = (mean - f64::from(duty) / 257.0).abs();
                assert!(err <= 128.0 / 257.0 / f64::from(n) + 1e-12, "{duty}, {n}");
                assert!(carry.errors().iter().all(|&e| e <= 256));
            }
        }
    }

    /// From any carry, the mean over n frames is within one 8-bit step / n.
    #[test]
    fn means_from_any_carry_are_within_a_step_over_n() {
        for start in [0, 1, 200, 256] {
            for n in [1u32, 5, 64] {
                for duty in (0..=u16::MAX).step_by(13) {
                    let mut carry = Carry([start; 3]);
                    let sum: u32 = (0..n).map(|_| u32::from(carry.dither([duty; 3])[0])).sum();
                    assert_eq!(sum, (n * u32::from(duty) + u32::from(start)) / 257);
                    let err = f64::from(sum) / f64::from(n) - f64::from(duty) / 257.0;
                    assert!(err.abs() < 1.0 / f64::from(n), "{start} {duty} {n}");
                }
            }
        }
    }

    /// A fade from 0 to full at several speeds: no frame falls below the lower 8-bit duty of
    /// an earlier frame's level (the output never steps back past one dither flicker), and the
    /// running sum of the outputs is exactly ⌊(Σ duties + 128)/257⌋ at every frame.
    #[test]
    fn fades_never_step_back() {
        for speed in [1u32, 3, 64, 257, 1000] {
            let mut carry = Carry::START;
            let (mut floor_seen, mut sum, mut duties) = (0u32, 0u64, 128u64);
            let mut v = 0u32;
            loop {
                let o = u32::from(carry.dither([v as u16; 3])[0]);
                floor_seen = floor_seen.max(v / 257);
                assert!(
                    o >= floor_seen,
                    "speed {speed}: {o} after level {floor_seen}"
                );
                sum += u64::from(o);
                duties += u64::from(v);
                // 257 · sum = (Σ duties + 128) − carry, with the carry in [0, 256].
                assert_eq!(duties / 257, sum, "speed {speed} at {v}");
                if v == 65535 {
                    break;
                }
                v = (v + speed).min(65535);
            }
            assert_eq!(carry.dither([65535; 3]), [255; 3]);
        }
    }
}
