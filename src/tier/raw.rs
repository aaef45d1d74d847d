//! The integer a level is held in: below both the tiers' parameters (`Arithmetic::Raw`) and
//! their levels.

/// The raw integer of a level (sealed with the tiers).
pub trait Raw: Copy + Ord + core::hash::Hash + Into<u32> {
    /// `raw` ≤ 2^`LEVEL_BITS`, narrowed.
    fn narrow(raw: u32) -> Self;
}

impl Raw for u16 {
    #[inline(always)]
    fn narrow(raw: u32) -> u16 {
        raw as u16
    }
}

impl Raw for u32 {
    #[inline(always)]
    fn narrow(raw: u32) -> u32 {
        raw
    }
}
