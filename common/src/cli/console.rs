//! Printing a program's report and messages without a panic (chapter 1's
//! binaries, `compare` and the tools).
//!
//! `println!` and `eprintln!` panic when their stream cannot be written:
//! standard output redirected to a full disk (or `/dev/full`), or piped
//! into `head`, which has already exited (Rust ignores SIGPIPE, so the
//! write fails with a broken pipe instead of ending the program). The
//! panic then exits with status 101, whatever the run's own outcome, and
//! tries to print a backtrace. So the programs print through [`say!`]
//! (standard output) and [`tell!`] (standard error):
//!
//! - a report that cannot be written ends the program, with a message on
//!   standard error where it can still go and the status
//!   [`set_failure_status`] chose (1 unless told otherwise);
//! - a message that cannot be written is dropped: there is nowhere left to
//!   say it, and the exit status still carries the outcome.
//!
//! [`say!`]: crate::say
//! [`tell!`]: crate::tell

use std::fmt;
use std::io::Write;
use std::sync::atomic::{AtomicU8, Ordering};

/// The status a program exits with when its report cannot be written.
static FAILURE_STATUS: AtomicU8 = AtomicU8::new(1);

/// Sets the status [`say`] exits with when standard output cannot be
/// written: `compare` keeps 1 for a failed comparison and uses 2 for
/// every other error.
pub fn set_failure_status(status: u8) {
    FAILURE_STATUS.store(status, Ordering::Relaxed);
}

/// Writes one line to standard output, or ends the program if it cannot.
pub fn say(line: fmt::Arguments) {
    let mut stdout = std::io::stdout().lock();
    let written = stdout
        .write_fmt(line)
        .and_then(|()| stdout.write_all(b"\n"))
        .and_then(|()| stdout.flush());
    if let Err(error) = written {
        tell(format_args!(
            "error: cannot write to standard output: {}",
            crate::os_errors::problem(&error)
        ));
        std::process::exit(FAILURE_STATUS.load(Ordering::Relaxed).into());
    }
}

/// Writes one line to standard error, if it can.
pub fn tell(line: fmt::Arguments) {
    let mut stderr = std::io::stderr().lock();
    let _ = stderr
        .write_fmt(line)
        .and_then(|()| stderr.write_all(b"\n"));
}

/// `println!`, without the panic: [`say`].
#[macro_export]
macro_rules! say {
    ($($arguments:tt)*) => {
        $crate::cli::console::say(format_args!($($arguments)*))
    };
}

/// `eprintln!`, without the panic: [`tell`].
#[macro_export]
macro_rules! tell {
    ($($arguments:tt)*) => {
        $crate::cli::console::tell(format_args!($($arguments)*))
    };
}
