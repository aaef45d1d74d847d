//! Lines and columns of many origins (feature `alloc`): each file's line starts found once, each
//! origin's line then in logarithmic time, so that a host listing 10⁵ lights with their origins
//! and chains takes time linear in its files, where [`Origin::line_column`] counts from the
//! start of the file each time.

use crate::source::{Chain, Origin, Step, StepKind};
use alloc::collections::BTreeMap;
use alloc::vec::Vec;
use core::cell::RefCell;
use core::fmt;

/// The line starts of each file an origin has named so far.
#[derive(Default)]
pub struct Positions {
    /// By the text's address and length: the byte offset of each line's start.
    starts: RefCell<BTreeMap<(usize, usize), Vec<u32>>>,
}

impl fmt::Debug for Positions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Positions")
    }
}

impl Positions {
    /// No file read yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// `at`'s 1-based line and column (in characters), as [`Origin::line_column`] gives them.
    pub fn line_column(&self, at: &Origin<'_>) -> (u32, u32) {
        let text = at.text();
        let offset = at.offset();
        let mut files = self.starts.borrow_mut();
        let starts = files
            .entry((text.as_ptr() as usize, text.len()))
            .or_insert_with(|| {
                let mut starts = alloc::vec![0];
                let newlines = text.bytes().enumerate().filter(|&(_, b)| b == b'\n');
                starts.extend(newlines.map(|(i, _)| i as u32 + 1));
                starts
            });
        let line = starts.partition_point(|&s| s as usize <= offset);
        let start = starts[line - 1] as usize;
        let bytes = &text.as_bytes()[start..offset];
        let column = 1 + bytes.iter().filter(|&&b| b & 0xc0 != 0x80).count();
        (line as u32, column as u32)
    }

    /// `at` as its `Display` shows it (`file:line:column`).
    pub fn origin<'p>(&'p self, at: &'p Origin<'p>) -> impl fmt::Display + 'p {
        Shown(move |f: &mut fmt::Formatter<'_>| self.write_origin(f, at))
    }

    /// `chain` as its `Display` shows it (its steps joined by ` > `).
    pub fn chain<'p>(&'p self, chain: &'p Chain<'p>) -> impl fmt::Display + 'p {
        Shown(move |f: &mut fmt::Formatter<'_>| {
            for (i, step) in chain.steps().iter().enumerate() {
                if i > 0 {
                    f.write_str(" > ")?;
                }
                self.write_step(f, step)?;
            }
            if chain.dropped() > 0 {
                write!(f, " > … ({} more)", chain.dropped())?;
            }
            Ok(())
        })
    }

    fn write_origin(&self, f: &mut fmt::Formatter<'_>, at: &Origin<'_>) -> fmt::Result {
        let (line, column) = self.line_column(at);
        if !at.file.is_empty() {
            write!(f, "{}:", at.file)?;
        }
        write!(f, "{line}:{column}")
    }

    fn write_step(&self, f: &mut fmt::Formatter<'_>, step: &Step<'_>) -> fmt::Result {
        let kind = match step.kind {
            StepKind::Use => "USE",
            StepKind::Proto => "PROTO",
            StepKind::Inline => "Inline",
        };
        write!(f, "{kind} {}", step.name)?;
        if let Some(def) = step.def {
            write!(f, " DEF {def}")?;
        }
        f.write_str(" at ")?;
        self.write_origin(f, &step.at)
    }
}

/// A closure shown as `Display`.
struct Shown<F>(F);

impl<F: Fn(&mut fmt::Formatter<'_>) -> fmt::Result> fmt::Display for Shown<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        (self.0)(f)
    }
}
