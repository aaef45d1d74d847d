//! `defmt::Format` for every public type (feature `defmt`).
