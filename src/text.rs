//! One text per message, for `Display` and, with the `defmt` feature, `defmt::Format`.
//!
//! [`message!`] takes a type and one body that writes the message with `out!(f, "…", args…)`;
//! it implements `Display` with that body writing to a `core::fmt::Formatter`, and
//! `defmt::Format` with the same body writing to a `defmt::Formatter`. The format strings are the
//! same literals in both (`{}` takes a `Display` value in one and a `Format` value in the other,
//! and every type a message names implements both), so the two texts cannot drift apart, and
//! defmt still interns each string once.

/// Implements `Display` and (feature `defmt`) `defmt::Format` for `$ty` from one body, in which
/// `$this` is the value, `$f` the formatter and `out!($f, "…", args…)` writes a piece.
///
/// Exported for the workspace's other no_std crates (`spotlight-scene`), not a public API: the
/// `defmt` feature it tests is the expanding crate's.
#[doc(hidden)]
#[macro_export]
macro_rules! __message {
    ($ty:ty, |$this:ident, $f:ident| $body:block) => {
        impl core::fmt::Display for $ty {
            fn fmt(&self, $f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                #[allow(unused_imports)]
                use $crate::__to_core as out;
                let $this = self;
                $body
                Ok(())
            }
        }

        #[cfg(feature = "defmt")]
        impl defmt::Format for $ty {
            fn format(&self, $f: defmt::Formatter<'_>) {
                #[allow(unused_imports)]
                use $crate::__to_defmt as out;
                let $this = self;
                $body
            }
        }
    };
}

/// `out!` for `Display`: the piece, or the formatter's error.
#[doc(hidden)]
#[macro_export]
macro_rules! __to_core {
    ($f:expr, $($arg:tt)*) => {
        core::write!($f, $($arg)*)?
    };
}

/// `out!` for `defmt::Format`.
#[doc(hidden)]
#[macro_export]
macro_rules! __to_defmt {
    ($f:expr, $($arg:tt)*) => {
        defmt::write!($f, $($arg)*)
    };
}

pub(crate) use __message as message;
