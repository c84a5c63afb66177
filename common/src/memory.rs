//! Memory the system may refuse (chapter 1).
//!
//! The system can refuse memory: under `ulimit -v`, in a container with a
//! memory limit, with overcommit turned off. Rust's collections then
//! return no error: they abort the program with "memory allocation of N
//! bytes failed", a backtrace and status 134, and a half-written image
//! stays behind. Two things here prevent that.
//!
//! - The buffers whose size grows with the image or a texture (the film,
//!   adaptive sampling's sums and counts, `--variance`'s batch means, a
//!   decoded texture) are asked for through [`try_filled`], and a refusal
//!   becomes a message naming what could not be had ([`refusal`]) and
//!   status 1. A render asks for all of them before its first sample, so
//!   that a refusal never comes after minutes of work; writing the image
//!   needs no buffer of its size.
//! - Any other request the system refuses (a few kilobytes, at the very
//!   edge of the limit, after the large ones were granted) reaches
//!   [`RefusalReporting`], the program's allocator: the system's own, which
//!   then removes any temporary image file and ends the program with a
//!   message and status 1 instead of the abort. (Rust's own hook for this,
//!   `std::alloc::set_alloc_error_hook`, is not stable.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

/// A refused request for memory: how many bytes were asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Refused {
    /// The size of the refused buffer.
    pub bytes: u64,
}

/// `count` copies of `value`, or [`Refused`] if the system will not grant
/// the memory.
pub fn try_filled<T: Clone>(count: usize, value: T) -> Result<Vec<T>, Refused> {
    let bytes = (count as u64).saturating_mul(std::mem::size_of::<T>() as u64);
    let mut buffer = Vec::new();
    // The allocator is told that this request may be refused.
    FALLIBLE.with(|fallible| fallible.set(true));
    let reserved = buffer.try_reserve_exact(count);
    FALLIBLE.with(|fallible| fallible.set(false));
    reserved.map_err(|_| Refused { bytes })?;
    buffer.resize(count, value);
    Ok(buffer)
}

/// The message for memory refused for `what`, which takes `bytes` in all
/// (every buffer of the group, not only the one refused): "cannot allocate
/// the film of 8192x8192 pixels: it takes 2048 MiB, and the system refused
/// the memory".
pub fn refusal(what: &str, bytes: u64) -> String {
    format!(
        "cannot allocate {what}: it takes {} MiB, and the system refused the memory",
        bytes.div_ceil(1 << 20)
    )
}

thread_local! {
    /// True while this thread makes a request whose refusal its caller
    /// handles ([`try_filled`]). Constant-initialised and without a
    /// destructor, so that reading it never allocates.
    static FALLIBLE: Cell<bool> = const { Cell::new(false) };
}

/// Set by the first refused request that nobody handles, so that a second
/// one, made while the first is reported, does not report again.
static REPORTING: AtomicBool = AtomicBool::new(false);

/// The program's allocator (installed in `lib.rs` for every program built
/// on this crate): the system's, except that a refused request that its
/// caller does not handle ends the program with a message.
pub struct RefusalReporting;

impl RefusalReporting {
    /// `pointer` if the system granted the request, or a null pointer for
    /// a caller that handles the refusal; otherwise the end of the program.
    fn checked(pointer: *mut u8, size: usize) -> *mut u8 {
        let handled = FALLIBLE.try_with(Cell::get).unwrap_or(false);
        if pointer.is_null() && !handled && !REPORTING.swap(true, Ordering::SeqCst) {
            // The message is formatted straight into the unbuffered
            // standard error, which asks for no memory.
            let _ = writeln!(
                std::io::stderr(),
                "error: out of memory: the system refused {size} bytes more (a smaller \
                 image, or a higher limit than `ulimit -v` sets, would help)"
            );
            crate::image_io::remove_temporary_files();
            std::process::exit(1);
        }
        pointer
    }
}

// The one piece of unsafe code in the course: an allocator is an unsafe
// trait. Each method hands its arguments to the system's allocator
// unchanged and returns what it returned, so every guarantee the caller
// and `System` give each other holds as it would without this wrapper.
#[allow(unsafe_code)]
// SAFETY: as above, every method forwards to `System`.
unsafe impl GlobalAlloc for RefusalReporting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract.
        Self::checked(unsafe { System.alloc(layout) }, layout.size())
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller upholds `GlobalAlloc::alloc_zeroed`'s contract.
        Self::checked(unsafe { System.alloc_zeroed(layout) }, layout.size())
    }

    unsafe fn realloc(&self, pointer: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller upholds `GlobalAlloc::realloc`'s contract.
        Self::checked(
            unsafe { System.realloc(pointer, layout, new_size) },
            new_size,
        )
    }

    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        // SAFETY: the caller upholds `GlobalAlloc::dealloc`'s contract.
        unsafe { System.dealloc(pointer, layout) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_granted_buffer_is_filled_and_an_impossible_one_is_refused() {
        assert_eq!(try_filled(3, 7u16), Ok(vec![7, 7, 7]));
        // More than any address space: refused, not aborted.
        let refused = try_filled(usize::MAX / 8, 0u64).unwrap_err();
        assert_eq!(refused.bytes, (usize::MAX / 8) as u64 * 8);
        assert_eq!(
            refusal("the film of 8192x8192 pixels", 2 << 30),
            "cannot allocate the film of 8192x8192 pixels: it takes 2048 MiB, and the system \
             refused the memory"
        );
    }
}
