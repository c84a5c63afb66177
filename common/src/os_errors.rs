//! What an operating-system error means, in the course's words (chapter 1).
//!
//! Rust shows a failed `open` as the C library words it, with the error's
//! number: "No such file or directory (os error 2)". The mistakes a learner
//! makes with files (a path mistyped, a folder named where a file was
//! meant, a name too long, a folder they may not write to) each get one
//! short clause here instead, so that every message about a scene, a
//! texture, an image or an output says it the same way. An error the list
//! does not know keeps the system's words, without the number.

use std::io::{Error, ErrorKind};

/// `error` as a clause of a message: "cannot read the scene file: there is
/// no such file or folder".
pub fn problem(error: &Error) -> String {
    let known = match error.kind() {
        ErrorKind::NotFound => "there is no such file or folder",
        ErrorKind::PermissionDenied => "permission denied",
        ErrorKind::IsADirectory => "it is a folder, not a file",
        ErrorKind::NotADirectory => "a part of the path is a file, not a folder",
        ErrorKind::InvalidFilename => {
            "the name is longer than the file system accepts (most take 255 bytes a name)"
        }
        ErrorKind::ReadOnlyFilesystem => "the file system is read-only",
        ErrorKind::StorageFull => "the disk is full",
        ErrorKind::QuotaExceeded => "the disk quota is used up",
        ErrorKind::FileTooLarge => "the file would be larger than the file system allows",
        _ => "",
    };
    if !known.is_empty() {
        return known.to_string();
    }
    // "Too many open files (os error 24)" -> "too many open files".
    let text = error.to_string();
    let text = match text.rfind(" (os error ") {
        Some(at) if text.ends_with(')') => &text[..at],
        _ => &text,
    };
    as_clause(text)
}

/// A library's sentence as a clause of one of ours, after a colon: its
/// first word in lower case unless it is an acronym ("CRC error"), and no
/// full stop at the end.
pub(crate) fn as_clause(sentence: &str) -> String {
    let text = sentence.trim().trim_end_matches('.').trim_end();
    let mut chars = text.chars();
    let acronym = text.chars().nth(1).is_some_and(char::is_uppercase);
    match chars.next() {
        Some(first) if !acronym => first.to_lowercase().chain(chars).collect(),
        _ => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn common_file_mistakes_are_said_plainly() {
        let dir = std::env::temp_dir().join(format!("drt-os-errors-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("scene.toml");
        std::fs::write(&file, "").unwrap();
        let failure = |result: std::io::Result<std::fs::File>| problem(&result.unwrap_err());
        assert_eq!(
            failure(std::fs::File::open(dir.join("missing.toml"))),
            "there is no such file or folder"
        );
        assert_eq!(
            failure(std::fs::File::open(file.join("inner.toml"))),
            "a part of the path is a file, not a folder"
        );
        assert_eq!(
            failure(std::fs::File::create(&dir)),
            "it is a folder, not a file"
        );
        let long = dir.join("a".repeat(300));
        assert!(failure(std::fs::File::create(long)).starts_with("the name is longer"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn other_errors_keep_the_systems_words_without_the_number() {
        let error = Error::from_raw_os_error(24); // EMFILE on Linux
        assert_eq!(problem(&error), "too many open files");
        let custom = Error::other("nothing wrote to it within 2 s");
        assert_eq!(problem(&custom), "nothing wrote to it within 2 s");
    }
}
