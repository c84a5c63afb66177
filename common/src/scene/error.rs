//! Errors in scene files, with the file, line and column they refer to
//! (chapter 1).
//!
//! What the file says is echoed escaped ([`crate::printable`]): the line
//! under a message may hold control characters, which a terminal would
//! obey, and the caret counts the width of their escapes.

use crate::printable::{printable, printable_lines, shortened_path};
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// A problem with a scene file: what is wrong and, where known, where.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The scene file.
    pub path: PathBuf,
    /// 1-based line and column, when the error has a place in the file.
    pub location: Option<(usize, usize)>,
    /// The offending line of the file, shown under the message; a long line
    /// is cut to a window around the column, the cuts marked with `...`,
    /// and control characters are escaped (`\u{1b}`).
    pub source_line: Option<String>,
    /// 1-based position of the caret in `source_line`: the column, moved
    /// when the start of the line was cut or escapes widened it.
    pub caret: usize,
    /// What is wrong and what was expected.
    pub message: String,
}

/// The most characters of a line shown under a message. A minified or
/// machine-written scene can be one line of megabytes; echoing all of it
/// would bury the message.
const MAX_SNIPPET_CHARS: usize = 100;
/// Characters kept before the column when a long line is cut.
const SNIPPET_CHARS_BEFORE: usize = 60;

/// The part of `line` shown for an error at the 1-based `column`, escaped,
/// and the caret's position in it.
fn snippet(line: &str, column: usize) -> (String, usize) {
    let (text, caret) = window(line, column);
    let before: String = text.chars().take(caret - 1).collect();
    (
        printable(&text).into_owned(),
        printable(&before).chars().count() + 1,
    )
}

/// The part of `line` shown for an error at the 1-based `column`, and the
/// caret's position in it.
fn window(line: &str, column: usize) -> (String, usize) {
    let length = line.chars().count();
    if length <= MAX_SNIPPET_CHARS {
        return (line.to_string(), column);
    }
    let start = column
        .saturating_sub(1 + SNIPPET_CHARS_BEFORE)
        .min(length - MAX_SNIPPET_CHARS);
    let end = start + MAX_SNIPPET_CHARS;
    let mut text = String::new();
    if start > 0 {
        text.push_str("...");
    }
    text.extend(line.chars().skip(start).take(MAX_SNIPPET_CHARS));
    if end < length {
        text.push_str("...");
    }
    let marker = if start > 0 { 3 } else { 0 };
    (text, column - start + marker)
}

impl SceneError {
    /// An error about the file as a whole (unreadable, too large).
    pub fn whole_file(path: &Path, message: impl Into<String>) -> Self {
        Self {
            path: path.to_path_buf(),
            location: None,
            source_line: None,
            caret: 0,
            message: message.into(),
        }
    }

    /// An error about the text at byte offsets `span` of `source`.
    pub fn at(
        path: &Path,
        source: &str,
        span: Option<Range<usize>>,
        message: impl Into<String>,
    ) -> Self {
        let Some(span) = span else {
            return Self::whole_file(path, message);
        };
        let start = span.start.min(source.len());
        let before = &source[..start];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = source[line_start..start].chars().count() + 1;
        let (source_line, caret) =
            snippet(source[line_start..].lines().next().unwrap_or(""), column);
        Self {
            path: path.to_path_buf(),
            location: Some((line, column)),
            source_line: Some(source_line),
            caret,
            message: message.into(),
        }
    }
}

impl SceneError {
    /// The error for `bytes` that are not UTF-8, at the line and column of
    /// the first invalid byte. The excerpt of its line shows each invalid
    /// sequence as U+FFFD, and control characters escaped as every excerpt
    /// does: never the raw bytes.
    pub fn not_utf8(path: &Path, bytes: &[u8], error: std::str::Utf8Error) -> Self {
        let mut valid = error.valid_up_to();
        // The parser drops a byte-order mark; so do the columns here.
        let bytes = match bytes.strip_prefix(b"\xef\xbb\xbf") {
            Some(rest) if valid >= 3 => {
                valid -= 3;
                rest
            }
            _ => bytes,
        };
        // Everything before `valid` is UTF-8, as the error says.
        let before = std::str::from_utf8(&bytes[..valid]).unwrap_or_default();
        let line_end = bytes[valid..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |i| valid + i);
        let mut shown = before.to_string();
        let offset = shown.len();
        shown.push_str(&String::from_utf8_lossy(&bytes[valid..line_end]));
        let message = format!(
            "cannot read the scene file: it is not UTF-8 text (the byte 0x{:02X} here is not \
             valid UTF-8; save the file as UTF-8)",
            bytes[valid]
        );
        Self::at(path, &shown, Some(offset..offset + 1), message)
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The message and the path are escaped here too, whoever built
        // them.
        write!(f, "{}", shortened_path(&self.path))?;
        if let Some((line, column)) = self.location {
            write!(f, ":{line}:{column}")?;
        }
        write!(f, ": {}", printable_lines(&self.message))?;
        if let (Some(text), Some((line, _))) = (&self.source_line, self.location) {
            let gutter = line.to_string().len();
            let caret = self.caret;
            write!(
                f,
                "\n{:gutter$} |\n{line} | {text}\n{:gutter$} | {:>caret$}",
                "", "", "^"
            )?;
        }
        Ok(())
    }
}

impl std::error::Error for SceneError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_are_one_based_lines_and_columns() {
        let source = "a = 1\nbb = [1, 2]\n";
        let error = SceneError::at(Path::new("s.toml"), source, Some(11..12), "bad");
        assert_eq!(error.location, Some((2, 6)));
        assert_eq!(
            error.to_string(),
            "s.toml:2:6: bad\n  |\n2 | bb = [1, 2]\n  |      ^"
        );
    }

    #[test]
    fn control_characters_are_shown_escaped_with_the_caret_on_its_column() {
        let source = "[camera]\nx = \"\u{1b}]0;pwned\u{7}\u{1b}[2J\" \u{1b}\n";
        let at = source.rfind('\u{1b}').unwrap();
        let path = Path::new("s\u{1b}[2J.toml");
        let error = SceneError::at(path, source, Some(at..at + 1), "bad \u{7}");
        // Column 22 of the file, the last ESC, after three escapes.
        assert_eq!(error.location, Some((2, 22)));
        let shown = error.to_string();
        assert!(
            !shown.chars().any(|c| c.is_control() && c != '\n'),
            "{shown:?}"
        );
        let expected = format!(
            "s\\u{{1b}}[2J.toml:2:22: bad \\u{{7}}\n  |\n\
             2 | x = \"\\u{{1b}}]0;pwned\\u{{7}}\\u{{1b}}[2J\" \\u{{1b}}\n  |{}^",
            " ".repeat(36)
        );
        assert_eq!(shown, expected);
        let text = error.source_line.as_deref().unwrap();
        assert_eq!(&text[error.caret - 1..], "\\u{1b}");
        // A tab is one column of the file and two of the excerpt.
        let tabbed = SceneError::at(Path::new("s.toml"), "\tx = 1", Some(1..2), "bad");
        assert_eq!((tabbed.location, tabbed.caret), (Some((1, 2)), 3));
        assert_eq!(tabbed.source_line.as_deref(), Some("\\tx = 1"));
    }

    #[test]
    fn text_that_is_not_utf8_is_located_and_never_echoed_raw() {
        let not_utf8 = |bytes: &[u8]| {
            let error = std::str::from_utf8(bytes).unwrap_err();
            SceneError::not_utf8(Path::new("latin1.toml"), bytes, error)
        };
        // Latin-1 "café" on line 4, after an escape sequence.
        let error = not_utf8(
            b"[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, 1]\n# \x1b[2Jcaf\xe9 au lait\nfov = 40\n",
        );
        // `# `, the escape, `[2Jcaf`: the 0xE9 is the 10th character, and
        // the 15th of the excerpt, where the escape is `\u{1b}`.
        assert_eq!(error.location, Some((4, 10)));
        assert_eq!(error.caret, 15);
        let text = error.to_string();
        assert!(
            text.starts_with("latin1.toml:4:10: cannot read the scene file: it is not UTF-8 text"),
            "{text}"
        );
        assert!(text.contains("0xE9"), "{text}");
        assert!(
            text.contains("4 | # \\u{1b}[2Jcaf\u{fffd} au lait\n"),
            "{text}"
        );
        assert!(!text.contains('\x1b'), "{text}");
        // A bad byte at the very end, at the very start, and after a
        // byte-order mark, which the parser drops and so the columns too.
        assert_eq!(not_utf8(b"a = 1\n\xff").location, Some((2, 1)));
        assert_eq!(not_utf8(b"\xc3(").location, Some((1, 1)));
        assert_eq!(not_utf8(b"\xef\xbb\xbfab\xff").location, Some((1, 3)));
    }

    #[test]
    fn long_lines_are_cut_around_the_column() {
        let line = format!("x = [{}1]", "[".repeat(10_000));
        let start = line.find('1').unwrap();
        let error = SceneError::at(Path::new("s.toml"), &line, Some(start..start + 1), "bad");
        assert_eq!(error.location, Some((1, start + 1)));
        let shown = error.source_line.as_deref().unwrap();
        assert!(shown.starts_with("...") && shown.ends_with("1]"), "{shown}");
        assert!(shown.chars().count() <= MAX_SNIPPET_CHARS + 6);
        // The caret still points at the `1`.
        assert_eq!(shown.chars().nth(error.caret - 1), Some('1'));
        let head = SceneError::at(Path::new("s.toml"), &line, Some(0..1), "bad");
        let shown = head.source_line.as_deref().unwrap();
        assert!(shown.starts_with("x = [") && shown.ends_with("..."));
        assert_eq!(head.caret, 1);
    }
}
