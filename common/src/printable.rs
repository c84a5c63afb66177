//! Text from a scene file or the command line, made safe and short to
//! print (chapter 1).
//!
//! Messages echo what the user wrote: a line of the scene, a name, a path.
//! Printed raw, a control character in it is an instruction to the
//! terminal: `ESC ] 0 ; title BEL` renames the window, `ESC [ 2 J` clears
//! the screen, a carriage return writes over the message itself. The
//! bidirectional overrides (U+202A to U+202E, U+2066 to U+2069) reorder
//! what is shown without being seen ("Trojan Source", Boucher and Anderson
//! 2021). So every message shows them escaped, as Rust writes them
//! (`\u{1b}`, `\t`), and the caret under an excerpt counts the escapes'
//! width ([`crate::scene::SceneError`]). And a name or a path is echoed
//! cut to [`MAX_ECHOED_CHARS`] per part, so that a 100 000-character key or
//! a 255-byte file name gives a message of a few lines.

use std::borrow::Cow;
use std::fmt::Write;
use std::path::Path;

/// True for a character that is shown escaped: a control character (C0,
/// DEL and C1, which includes the one-byte CSI U+009B), an invisible
/// bidirectional control, or another character that takes no room on the
/// screen (a zero-width space, a soft hyphen, a word joiner, a byte-order
/// mark, a tag character). A name holding one, pasted from a web page,
/// would otherwise be shown exactly as the name it fails to match:
/// "unknown material `floor`; defined: `floor`".
fn needs_escape(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{00ad}'
                | '\u{061c}'
                | '\u{180e}'
                | '\u{200b}'..='\u{200f}'
                | '\u{202a}'..='\u{202e}'
                | '\u{2060}'..='\u{206f}'
                | '\u{feff}'
                | '\u{fff9}'..='\u{fffb}'
                | '\u{e0000}'..='\u{e007f}'
        )
}

/// `text` with every control character (line feeds too) escaped: for a
/// name, a value or a line of a file, which is one line of a message.
pub fn printable(text: &str) -> Cow<'_, str> {
    escape(text, false)
}

/// `text` with every control character escaped but the line feeds that
/// separate a message's own lines.
pub fn printable_lines(text: &str) -> Cow<'_, str> {
    escape(text, true)
}

/// The most characters of a user's name echoed in a message.
pub const MAX_ECHOED_CHARS: usize = 60;

/// `name`, cut to [`MAX_ECHOED_CHARS`] with an ellipsis and escaped
/// ([`printable`]): a quoted TOML key or string may hold any character.
pub fn shortened(name: &str) -> String {
    if name.chars().count() <= MAX_ECHOED_CHARS {
        printable(name).into_owned()
    } else {
        let head: String = name.chars().take(MAX_ECHOED_CHARS).collect();
        format!("{}...", printable(&head))
    }
}

/// `path` for a message, each of its components cut to
/// [`MAX_ECHOED_CHARS`] with an ellipsis, as [`shortened`] cuts a name: a
/// file name may be 255 bytes long, and a path 4096.
pub fn shortened_path(path: &std::path::Path) -> String {
    let text = path.display().to_string();
    let parts: Vec<String> = text
        .split(std::path::MAIN_SEPARATOR)
        .map(shortened)
        .collect();
    parts.join(std::path::MAIN_SEPARATOR_STR)
}

/// A path as [`printable`] text.
pub fn printable_path(path: &Path) -> String {
    printable(&path.display().to_string()).into_owned()
}

fn escape(text: &str, keep_line_feeds: bool) -> Cow<'_, str> {
    let kept = |c: char| !needs_escape(c) || (keep_line_feeds && c == '\n');
    if text.chars().all(kept) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match c {
            _ if kept(c) => out.push(c),
            '\t' => out.push_str("\\t"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            _ => {
                let _ = write!(out, "\\u{{{:x}}}", c as u32);
            }
        }
    }
    Cow::Owned(out)
}

/// A number a message repeats, as a scene or a command line would write it: plainly where
/// that is short (`0.5`, `-3`, `250000`), in e-notation where `{}` would
/// spell out dozens of digits (`1e30`, not `1000000000000000000000000000000`;
/// `-2.5e-12`).
///
/// Either width of float: a scene's numbers are `f32`, some of `compare`'s
/// flags `f64`.
pub fn number<T>(value: T) -> String
where
    T: Copy + Into<f64> + std::fmt::Display + std::fmt::LowerExp,
{
    let wide: f64 = value.into();
    let magnitude = wide.abs();
    // The bounds as f32 has them, so that an f32's `1e-4` (just below the
    // f64 one) is still written plainly.
    let plain = f64::from(1e-4f32)..1e7;
    if wide == 0.0 || !wide.is_finite() || plain.contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_written_short_in_either_width() {
        assert_eq!(number(0.5f32), "0.5");
        assert_eq!(number(-3.0f32), "-3");
        assert_eq!(number(1e30f32), "1e30");
        assert_eq!(number(-2.5e-12f32), "-2.5e-12");
        // An f64 flag's value, not its 41 digits.
        assert_eq!(number(1e40f64), "1e40");
        assert_eq!(number(0.02f64), "0.02");
        assert_eq!(number(f64::NAN), "NaN");
    }

    #[test]
    fn control_characters_are_escaped_and_the_rest_kept() {
        assert!(matches!(printable("été [[x]]"), Cow::Borrowed("été [[x]]")));
        assert_eq!(
            printable("x = \"\u{1b}]0;pwned\u{7}\u{1b}[2J\""),
            "x = \"\\u{1b}]0;pwned\\u{7}\\u{1b}[2J\""
        );
        assert_eq!(printable("a\tb\r\nc"), "a\\tb\\r\\nc");
        assert_eq!(printable_lines("a\nb\rc"), "a\nb\\rc");
        // C1's CSI, DEL and a right-to-left override.
        assert_eq!(printable("\u{9b}\u{7f}\u{202e}"), "\\u{9b}\\u{7f}\\u{202e}");
        assert_eq!(printable_path(Path::new("s\u{1b}.toml")), "s\\u{1b}.toml");
        // Characters that take no room: a zero-width space, a soft hyphen,
        // a word joiner, a byte-order mark, a tag.
        assert_eq!(
            printable("floor\u{200b}\u{ad}\u{2060}\u{feff}\u{e0041}"),
            "floor\\u{200b}\\u{ad}\\u{2060}\\u{feff}\\u{e0041}"
        );
        // Letters of every script stay as they are.
        assert!(matches!(printable("木材 ñ ß"), Cow::Borrowed(_)));
    }
}
