//! Opening the files a render reads, without waiting for a writer
//! (chapter 1).
//!
//! `open()` on a named pipe (FIFO) for reading blocks until some process
//! opens it for writing, so a scene or texture path naming a FIFO that
//! nothing writes to would hang the render before it reads a byte. Opened
//! with `O_NONBLOCK`, the call returns at once; the flag is then cleared,
//! so reads block as usual, and a FIFO with no writer reads as end of file
//! (POSIX, `read()` on a FIFO: "no process has the pipe open for writing,
//! read() shall return 0"). A pipe that has a writer, such as `<(cat
//! scene.toml)` or `/dev/stdin`, reads as before. On a regular file the
//! flag changes nothing.
//!
//! A writer started just after the render (`whitted p.toml & cat s.toml >
//! p.toml`) would then find its reader gone, and wait in its own `open()`
//! for ever. So a reader of a pipe first waits, a bounded time, for
//! something to arrive ([`wait_for_a_writer`]).

use std::fs::File;
use std::io;
use std::path::Path;

/// Opens `path` for reading; on a named pipe, without waiting for a writer.
pub fn open_for_reading(path: &Path) -> io::Result<File> {
    #[cfg(unix)]
    {
        use rustix::fs::{OFlags, fcntl_getfl, fcntl_setfl};
        use std::os::unix::fs::OpenOptionsExt;
        let file = std::fs::OpenOptions::new()
            .read(true)
            .custom_flags(OFlags::NONBLOCK.bits() as i32)
            .open(path)?;
        // Reads must block again: a writer that has not yet written would
        // otherwise read as an error (EAGAIN) rather than as its data.
        let flags = fcntl_getfl(&file)?;
        fcntl_setfl(&file, flags - OFlags::NONBLOCK)?;
        Ok(file)
    }
    #[cfg(not(unix))]
    {
        File::open(path)
    }
}

/// How long a scene read from a named pipe waits for a writer to start.
pub const PIPE_WRITER_WAIT: std::time::Duration = std::time::Duration::from_secs(2);

/// Waits at most `limit` for data, or the end of the data, to reach the
/// pipe `file`: true if something did, false if nothing had opened the
/// pipe for writing by then. On Linux a pipe opened for reading reports
/// neither until a writer has come (and, for the end, gone again), so a
/// writer that starts a moment after the reader is not missed.
pub fn wait_for_a_writer(file: &File, limit: std::time::Duration) -> io::Result<bool> {
    #[cfg(unix)]
    {
        use rustix::event::{PollFd, PollFlags, Timespec, poll};
        let mut fds = [PollFd::new(file, PollFlags::IN)];
        let timeout = Timespec {
            tv_sec: limit.as_secs() as _,
            tv_nsec: limit.subsec_nanos() as _,
        };
        loop {
            match poll(&mut fds, Some(&timeout)) {
                Ok(ready) => return Ok(ready > 0),
                // A signal that the program handles: wait again.
                Err(rustix::io::Errno::INTR) => continue,
                Err(error) => return Err(error.into()),
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (file, limit);
        Ok(true)
    }
}

/// True if `file` is a pipe, named or not (`<(cmd)` and `/dev/stdin` on a
/// pipe are pipes too): a read that found nothing there means that nothing
/// was writing.
pub fn is_pipe(file: &File) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        file.metadata().is_ok_and(|m| m.file_type().is_fifo())
    }
    #[cfg(not(unix))]
    {
        let _ = file;
        false
    }
}

/// True if `path` names a pipe, found without opening it (`stat` does not
/// wait for a writer as `open` would): for an input read more than once,
/// which a pipe, giving its bytes only once, cannot be.
pub fn is_named_pipe(path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        is_of_kind(path, |kind| kind.is_fifo())
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        false
    }
}

/// True if `path` names a device or a socket (`/dev/null`, a terminal, a
/// disk), found without opening it: not a file whose bytes are an image,
/// and `/dev/null` would read as an empty one, "cut short".
pub fn is_device(path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        is_of_kind(path, |kind| {
            kind.is_char_device() || kind.is_block_device() || kind.is_socket()
        })
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        false
    }
}

/// True if `path` exists and its kind of file (followed through links)
/// passes `test`: `stat`, never `open`.
#[cfg(unix)]
fn is_of_kind(path: &Path, test: impl Fn(&std::fs::FileType) -> bool) -> bool {
    std::fs::metadata(path).is_ok_and(|metadata| test(&metadata.file_type()))
}

/// Named pipes for the tests of every module that reads one.
#[cfg(all(test, unix))]
pub(crate) mod test_support {
    use std::path::PathBuf;

    /// A fresh folder `drt-TAG-PID` under the temporary folder, holding a
    /// named pipe called `name` that nothing has opened: the folder, and
    /// the pipe's path. The caller removes the folder.
    pub(crate) fn fresh_pipe(tag: &str, name: &str) -> (PathBuf, PathBuf) {
        let dir = std::env::temp_dir().join(format!("drt-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let pipe = dir.join(name);
        let made = std::process::Command::new("mkfifo").arg(&pipe).status();
        assert!(made.is_ok_and(|status| status.success()), "mkfifo");
        (dir, pipe)
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::test_support::fresh_pipe;
    use super::*;
    use std::io::{Read, Write};
    use std::time::{Duration, Instant};

    #[test]
    fn devices_are_told_from_files() {
        assert!(is_device(Path::new("/dev/null")));
        let file = std::env::temp_dir().join(format!("drt-device-{}", std::process::id()));
        std::fs::write(&file, "x").unwrap();
        assert!(!is_device(&file));
        assert!(!is_device(&file.with_extension("missing")));
        std::fs::remove_file(&file).unwrap();
    }

    #[test]
    fn a_named_pipe_without_a_writer_opens_at_once_and_reads_empty() {
        let (dir, fifo) = fresh_pipe("input-fifo", "nobody-writes.toml");
        // On a thread, so that a regression fails the test instead of
        // hanging it: File::open would block here forever.
        let (sender, receiver) = std::sync::mpsc::channel();
        let path = fifo.clone();
        std::thread::spawn(move || {
            let mut file = open_for_reading(&path).unwrap();
            let mut text = String::new();
            file.read_to_string(&mut text).unwrap();
            sender.send((text, is_pipe(&file))).unwrap();
        });
        let (text, pipe) = receiver
            .recv_timeout(Duration::from_secs(10))
            .expect("opening a named pipe with no writer returns");
        assert_eq!((text.as_str(), pipe), ("", true));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_named_pipe_with_a_slow_writer_reads_all_it_writes() {
        let (dir, fifo) = fresh_pipe("input-writer", "written.toml");
        // Opened for reading and writing, which Linux does without waiting
        // for a reader, so that the writer is there before the reader opens.
        let mut pipe = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(&fifo)
            .unwrap();
        let writer = std::thread::spawn(move || {
            pipe.write_all(b"a = 1\n").unwrap();
            // Nothing to read for a while: with O_NONBLOCK still set, the
            // reader's next read would fail with EAGAIN.
            std::thread::sleep(Duration::from_millis(200));
            pipe.write_all(b"b = 2\n").unwrap();
        });
        let start = Instant::now();
        let mut file = open_for_reading(&fifo).unwrap();
        let mut text = String::new();
        file.read_to_string(&mut text).unwrap();
        writer.join().unwrap();
        assert_eq!(text, "a = 1\nb = 2\n");
        assert!(start.elapsed() >= Duration::from_millis(200));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The reader first, the writer a moment later (`whitted p.toml & cat
    /// s.toml > p.toml`): the reader waits for it and reads what it
    /// writes. Without the wait it read nothing at once, and the writer's
    /// own `open()` then waited for a reader for ever.
    #[test]
    fn a_writer_that_starts_after_the_reader_is_waited_for() {
        let (dir, fifo) = fresh_pipe("input-late", "late.toml");
        let file = open_for_reading(&fifo).unwrap();
        let path = fifo.clone();
        let writer = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(300));
            // Opened for writing only: this open waits for a reader, and
            // finds this test's.
            std::fs::write(path, "late = 1\n").unwrap();
        });
        let start = Instant::now();
        assert!(wait_for_a_writer(&file, Duration::from_secs(10)).unwrap());
        assert!(start.elapsed() >= Duration::from_millis(300));
        let mut text = String::new();
        (&file).read_to_string(&mut text).unwrap();
        writer.join().unwrap();
        assert_eq!(text, "late = 1\n");
        std::fs::remove_dir_all(&dir).unwrap();
        // With no writer at all, the wait ends at its limit.
        let (dir, nobody) = fresh_pipe("input-nobody", "nobody.toml");
        let start = Instant::now();
        let file = open_for_reading(&nobody).unwrap();
        assert!(!wait_for_a_writer(&file, Duration::from_millis(100)).unwrap());
        assert!(start.elapsed() >= Duration::from_millis(100));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn regular_files_read_as_before() {
        let path = std::env::temp_dir().join(format!("drt-input-file-{}", std::process::id()));
        std::fs::write(&path, "x = 1").unwrap();
        let mut file = open_for_reading(&path).unwrap();
        let mut text = String::new();
        file.read_to_string(&mut text).unwrap();
        assert_eq!(text, "x = 1");
        assert!(!is_pipe(&file));
        std::fs::remove_file(&path).unwrap();
    }
}
