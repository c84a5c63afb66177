//! Temporary files that a signal does not leave behind (chapter 1).
//!
//! An image is written to a temporary file beside its target and renamed
//! over it (`write.rs`), so the target never holds half an image. A signal
//! that ends the program during the write (Ctrl-C's SIGINT, SIGTERM from
//! `kill` or a job runner, SIGHUP from a closed terminal) would still leave
//! the half-written temporary behind. So each temporary file is listed
//! here while it exists, and the first of those signals removes every
//! listed file and exits with the status a shell gives a program that
//! signal killed: 128 plus its number (130 for SIGINT, 143 for SIGTERM,
//! 129 for SIGHUP). A signal the program was started ignoring (SIGHUP
//! under `nohup`) is left ignored.
//!
//! Memory the system refuses during the write ends the program the same
//! way (`common::memory`), through [`remove_temporary_files`].
//!
//! The signals arrive on a thread of their own (signal-hook's iterator,
//! started with the first temporary file), so the removal is ordinary
//! code rather than a signal handler. The list is locked only to add or
//! take off a name, never while a file is written.

use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, Once};

/// The temporary files that exist now, by path.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Starts the signal thread once.
static LISTENING: Once = Once::new();

/// A temporary file on the list; dropping it takes the file off the list
/// (after its owner has renamed or removed the file).
pub(super) struct Listed {
    path: PathBuf,
}

/// Lists `path`, which must be listed before the file is created, so that
/// no signal can come between its creation and its listing.
pub(super) fn list(path: &Path) -> Listed {
    listen_for_signals();
    temporaries().push(path.to_path_buf());
    Listed {
        path: path.to_path_buf(),
    }
}

impl Drop for Listed {
    fn drop(&mut self) {
        let mut temporaries = temporaries();
        if let Some(index) = temporaries.iter().position(|p| *p == self.path) {
            temporaries.swap_remove(index);
        }
    }
}

/// The list, even if a thread panicked while holding it: a list of paths
/// is valid at every step.
fn temporaries() -> MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The signals this process was started with set to be ignored, as a mask
/// with bit `n - 1` for signal `n`: `nohup` starts a program so for
/// SIGHUP, and a shell without job control starts a background job so for
/// SIGINT. Linux lists them in `/proc/self/status` (`SigIgn:`, in hex);
/// elsewhere none are known to be ignored.
fn ignored_at_start() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|line| line.strip_prefix("SigIgn:"))
        .and_then(|mask| u64::from_str_radix(mask.trim(), 16).ok())
        .unwrap_or(0)
}

fn listen_for_signals() {
    #[cfg(unix)]
    LISTENING.call_once(|| {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        // A signal the program was started ignoring stays ignored: catching
        // it would let the hang-up that `nohup` guards against end the
        // render in its last second, with its image.
        let ignored = ignored_at_start();
        let caught: Vec<i32> = [SIGINT, SIGTERM, SIGHUP]
            .into_iter()
            .filter(|&signal| ignored & (1 << (signal - 1)) == 0)
            .collect();
        if caught.is_empty() {
            return;
        }
        // Without the thread, the signals keep their default action, which
        // ends the program as before, only without the clean-up.
        let Ok(mut signals) = signal_hook::iterator::Signals::new(caught) else {
            return;
        };
        let _ = std::thread::Builder::new()
            .name("temporary-file-cleanup".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    // Held to the exit, so that no new file is listed and
                    // created after this removal.
                    let mut temporaries = temporaries();
                    for path in temporaries.drain(..) {
                        let _ = std::fs::remove_file(path);
                    }
                    std::process::exit(128 + signal);
                }
            });
    });
}

/// Removes every temporary file that exists now, for a program about to
/// exit in the middle of a write (the system refused it memory). The list
/// is skipped if it is locked: the thread holding it may be the very one
/// whose request was refused, in `list`, before its file was created.
pub fn remove_temporary_files() {
    if let Ok(mut temporaries) = TEMPORARIES.try_lock() {
        for path in temporaries.drain(..) {
            let _ = std::fs::remove_file(path);
        }
    }
}
