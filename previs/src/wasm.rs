//! The page's interface: bytes in, bytes out, through two buffers in the module's memory.
//!
//! The page asks for an input buffer of a length ([`previs_input`], its address returned),
//! writes its bytes there, calls [`previs_call`] with an operation's code and reads the result
//! from [`previs_output`] / [`previs_output_len`]. Each export is `#[no_mangle]`, which the
//! `unsafe_code` lint counts (an unmangled symbol could clash at link time; these four names
//! are the module's only ones): allowed here, and nothing else here is unsafe.
#![allow(unsafe_code)]

use crate::glue::{Glue, Outcome};
use std::cell::RefCell;

thread_local! {
    static GLUE: RefCell<Glue> = RefCell::new(Glue::default());
}

/// Makes the input buffer `len` bytes long (zeroed) and returns its address.
#[no_mangle]
pub extern "C" fn previs_input(len: usize) -> usize {
    GLUE.with(|g| {
        let mut g = g.borrow_mut();
        g.input.clear();
        g.input.resize(len, 0);
        g.input.as_ptr() as usize
    })
}

/// Runs operation `op` on the input; 0 if it succeeded, 1 if the output is an error message.
#[no_mangle]
pub extern "C" fn previs_call(op: u32) -> u32 {
    GLUE.with(|g| match g.borrow_mut().call(op) {
        Outcome::Ok => 0,
        Outcome::Error => 1,
    })
}

/// The output's address.
#[no_mangle]
pub extern "C" fn previs_output() -> usize {
    GLUE.with(|g| g.borrow().output.as_ptr() as usize)
}

/// The output's length in bytes.
#[no_mangle]
pub extern "C" fn previs_output_len() -> usize {
    GLUE.with(|g| g.borrow().output.len())
}
