//! Making the TOML reader's messages clear and bounded (chapter 1).
//!
//! The toml crate's messages are precise about TOML but speak serde's
//! language ("invalid type: map" for a date, "expected u64"), echo whatever
//! the user wrote in full (a 100 000-character key), and "duplicate key"
//! does not say where the first definition is. These functions rewrite
//! them, and check the text for what TOML forbids outright before the
//! parser reports it as something else (a NUL byte as "invalid float").
//! cargo's messages, which cap names and suggest the nearest ones, are the
//! model. Every name echoed is escaped, since a quoted TOML key or string
//! may spell a control character (`"\u001b[2J"`).

use crate::printable::{MAX_ECHOED_CHARS, printable, shortened};
use std::ops::Range;

/// The most names suggested for an unknown one.
const MAX_SUGGESTIONS: usize = 3;
/// Up to this many defined names, all of them are listed.
const MAX_LISTED: usize = 8;

pub use crate::printable::number;

/// `name` in backquotes, cut to [`MAX_ECHOED_CHARS`] with an ellipsis and
/// escaped ([`printable`]).
pub fn quoted(name: &str) -> String {
    let count = name.chars().count();
    if count <= MAX_ECHOED_CHARS {
        format!("`{}`", printable(name))
    } else {
        format!("`{}` ({count} characters)", shortened(name))
    }
}

/// What to say about an unknown `name` among the `known` ones: all of them
/// when they are few, otherwise the nearest few by edit distance.
pub fn suggest(name: &str, known: &[&str]) -> String {
    if known.len() <= MAX_LISTED {
        let listed: Vec<String> = known.iter().map(|k| quoted(k)).collect();
        return format!("defined: {}", listed.join(", "));
    }
    // Comparing against a capped name keeps the cost bounded whatever the
    // user wrote.
    let probe: String = name.chars().take(4 * MAX_ECHOED_CHARS).collect();
    let mut ranked: Vec<(usize, &str)> = known
        .iter()
        .map(|k| {
            let candidate: String = k.chars().take(4 * MAX_ECHOED_CHARS).collect();
            (strsim::levenshtein(&probe, &candidate), *k)
        })
        .collect();
    ranked.sort_unstable();
    let nearest: Vec<String> = ranked
        .iter()
        .take(MAX_SUGGESTIONS)
        .map(|(_, k)| quoted(k))
        .collect();
    format!(
        "the nearest of the {} defined: {}",
        known.len(),
        nearest.join(", ")
    )
}

/// The first character TOML forbids anywhere in a file (control characters
/// other than tab, line feed and carriage return), with its byte offset.
pub fn forbidden_character(source: &str) -> Option<(usize, String)> {
    source
        .char_indices()
        .find(|&(_, c)| (c.is_control() && !matches!(c, '\t' | '\n' | '\r')) || c == '\u{7f}')
        .map(|(offset, c)| {
            let name = if c == '\0' {
                "a NUL byte (U+0000)".to_string()
            } else {
                format!("the control character U+{:04X}", c as u32)
            };
            (
                offset,
                format!("{name} is not allowed in a TOML file; is this a text file?"),
            )
        })
}

/// Cuts every backquoted part of `message` to [`MAX_ECHOED_CHARS`].
fn cap_quoted(message: &str) -> String {
    let mut out = String::new();
    let mut parts = message.split('`');
    if let Some(first) = parts.next() {
        out.push_str(first);
    }
    // Odd parts lie between backquotes; a part left unclosed is kept as is.
    let rest: Vec<&str> = parts.collect();
    for (index, part) in rest.iter().enumerate() {
        let inside = index % 2 == 0 && index + 1 < rest.len();
        if inside {
            out.push_str(&quoted(part));
        } else {
            if index % 2 == 0 {
                out.push('`');
            }
            out.push_str(part);
        }
    }
    out
}

/// The bare key whose value starts at byte `at` of `source` (`spp` in
/// `spp = -1`, in `render.spp = -1` and in `{ spp = -1 }`), or "" if the
/// text before the value is not `key =`.
fn key_before(source: &str, at: usize) -> &str {
    let Some(before) = source.get(..at) else {
        return "";
    };
    let Some(before) = before.trim_end_matches([' ', '\t']).strip_suffix('=') else {
        return "";
    };
    let before = before.trim_end_matches([' ', '\t']);
    let start = before
        .char_indices()
        .rev()
        .take_while(|&(_, c)| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        .last()
        .map_or(before.len(), |(i, _)| i);
    &before[start..]
}

/// True if `text` starts like a TOML date or time (`1979-05-27`, `07:32`).
fn looks_like_datetime(text: &str) -> bool {
    let bytes = text.as_bytes();
    let digits = |range: Range<usize>| {
        bytes.len() >= range.end && bytes[range].iter().all(u8::is_ascii_digit)
    };
    (digits(0..4) && bytes.get(4) == Some(&b'-')) || (digits(0..2) && bytes.get(2) == Some(&b':'))
}

/// 1-based number of the first line before `before` whose trimmed text is
/// `line`.
fn first_line_equal_to(source: &str, before: usize, line: &str) -> Option<usize> {
    source[..before]
        .lines()
        .position(|candidate| candidate.trim() == line)
        .map(|index| index + 1)
}

/// The toml crate's `message` about the text at `span`, made clear and
/// bounded.
pub fn rewrite(message: &str, source: &str, span: Option<Range<usize>>) -> String {
    let at = span.clone().map_or(0, |s| s.start.min(source.len()));
    let here = source.get(at..).unwrap_or("");
    let mut message = message.to_string();
    if message.starts_with("invalid type: map") && looks_like_datetime(here) {
        message = message.replacen("map", "date-time (TOML dates are not numbers)", 1);
    }
    // A whole-number setting refused for its type (`spp = -1`, `spp = 1.5`)
    // is told the values the setting allows, not those of its type: "from
    // 0 to 4294967295" would offer 0 and 100000 samples, which the
    // setting's own check then refuses.
    if let Some(head) = message.strip_suffix("expected u32")
        && let Some(allowed) = crate::render::allowed_values(key_before(source, at))
    {
        message = format!("{head}expected {allowed}");
    }
    for (serde_type, spelled) in [
        ("u32", "a whole number from 0 to 4294967295"),
        ("u64", "a whole number from 0 to 18446744073709551615"),
        ("i128", "a whole number"),
        ("a sequence", "an array"),
        ("a map", "a table"),
        ("a boolean", "`true` or `false`"),
    ] {
        if let Some(head) = message.strip_suffix(&format!("expected {serde_type}")) {
            message = format!("{head}expected {spelled}");
        }
    }
    // What was found, in TOML's words rather than serde's: a whole number
    // beyond i64 is reported "as i128", a table as a map.
    if let Some((head, tail)) = message.split_once("` as i128") {
        message = format!(
            "{}`{tail}",
            head.replacen("invalid type:", "invalid value:", 1)
        );
    }
    for (serde_word, toml_word) in [
        ("invalid type: map", "invalid type: table"),
        ("invalid type: sequence", "invalid type: array"),
        ("invalid type: floating point", "invalid type: number"),
    ] {
        if let Some(tail) = message.strip_prefix(serde_word) {
            message = format!("{toml_word}{tail}");
        }
    }
    if message == "floating-point number overflowed" {
        // `1e400`, beyond even f64: said as `1e39` is (`values.rs`).
        let number = super::habits::token_at(source, at);
        if !number.is_empty() {
            message = super::values::too_large(number);
        }
    }
    // Slips from other languages, in TOML's rules (`habits.rs`).
    if let Some(rule) = super::habits::habit(&message, source, at) {
        message = rule;
    }
    // "expected nothing" says nothing.
    if let Some(head) = message.strip_suffix(", expected nothing") {
        message = head.to_string();
    }
    if message.starts_with("carriage return must be followed by newline") {
        // Lines ended by `\r` alone: classic Mac OS, or a converter's slip.
        message = "a carriage return (\\r) ends this line on its own: TOML lines end in \
                   \\n or \\r\\n (convert the file's line endings)"
            .to_string();
    }
    if message == "cannot recurse further; max recursion depth met" {
        message = "arrays, inline tables or dotted keys are nested too deeply: no field \
                   of a scene nests deeper than a triangle's `vertices`, an array of arrays"
            .to_string();
    }
    if message == "duplicate key" {
        let line_start = source[..at].rfind('\n').map_or(0, |i| i + 1);
        let line = here_line(source, line_start);
        message = if line.starts_with('[') {
            match first_line_equal_to(source, line_start, line) {
                Some(first) => format!(
                    "duplicate table {}: it is already defined at line {first}",
                    quoted(line)
                ),
                None => format!("duplicate table {}: it is already defined", quoted(line)),
            }
        } else {
            let key = line.split('=').next().unwrap_or("").trim();
            format!(
                "duplicate key {}: a key may be set only once in a table",
                quoted(key)
            )
        };
    }
    cap_quoted(&message)
}

fn here_line(source: &str, line_start: usize) -> &str {
    source[line_start..].lines().next().unwrap_or("").trim()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_of_a_value_is_found_bare_dotted_or_inline() {
        fn value_of(source: &str) -> &str {
            key_before(source, source.rfind('-').unwrap())
        }
        assert_eq!(value_of("spp = -1"), "spp");
        assert_eq!(value_of("render.spp=-1"), "spp");
        assert_eq!(value_of("render = { width = -1"), "width");
        assert_eq!(value_of("é.spp = -1"), "spp");
        assert_eq!(value_of("é = -1"), "");
        assert_eq!(value_of("spp = [-1"), "");
        assert_eq!(key_before("spp", 99), "");
        // Inside a character: no key, and no panic.
        assert_eq!(key_before("é = 1", 1), "");
    }

    #[test]
    fn a_setting_refused_for_its_type_is_told_its_own_range() {
        let source = "spp = -1";
        let message = "invalid value: integer `-1`, expected u32";
        assert_eq!(
            rewrite(message, source, Some(6..8)),
            "invalid value: integer `-1`, expected a whole number from 1 to 65536"
        );
        // A whole number with no range of its own keeps its type's.
        assert_eq!(
            rewrite(message, "count = -1", Some(8..10)),
            "invalid value: integer `-1`, expected a whole number from 0 to 4294967295"
        );
    }

    #[test]
    fn numbers_are_repeated_as_a_scene_writes_them() {
        let shown: Vec<String> = [
            0.5,
            -3.0,
            250000.0,
            1e30,
            -2.5e-12,
            1e-4,
            1e7,
            0.0,
            f32::NAN,
        ]
        .map(number)
        .into();
        let expected = [
            "0.5", "-3", "250000", "1e30", "-2.5e-12", "0.0001", "1e7", "0", "NaN",
        ];
        assert_eq!(shown, expected);
    }

    #[test]
    fn long_names_are_cut_and_short_ones_kept() {
        assert_eq!(quoted("glass"), "`glass`");
        let long = "k".repeat(100_000);
        let shown = quoted(&long);
        assert!(
            shown.len() < 100 && shown.contains("100000 characters"),
            "{shown}"
        );
        let message = cap_quoted(&format!("unknown field `{long}`, expected `width`"));
        assert!(
            message.len() < 150 && message.ends_with("expected `width`"),
            "{message}"
        );
    }

    #[test]
    fn an_unknown_name_among_many_suggests_the_nearest_few() {
        let names: Vec<String> = (0..5000).map(|i| format!("material{i}")).collect();
        let known: Vec<&str> = names.iter().map(String::as_str).collect();
        let text = suggest("materail42", &known);
        assert!(
            text.contains("`material42`") && text.contains("5000"),
            "{text}"
        );
        assert!(text.len() < 200, "{text}");
        assert_eq!(suggest("x", &["a", "b"]), "defined: `a`, `b`");
    }

    #[test]
    fn dates_duplicates_and_control_characters_are_named() {
        let date = rewrite(
            "invalid type: map, expected a number",
            "x = 1979-05-27",
            Some(4..14),
        );
        assert!(
            date.contains("date-time") && !date.contains("map"),
            "{date}"
        );
        let source = "[materials.m]\nalbedo = 1\n[materials.m]\n";
        let duplicate = rewrite("duplicate key", source, Some(36..37));
        assert!(
            duplicate.contains("`[materials.m]`") && duplicate.contains("line 1"),
            "{duplicate}"
        );
        let underscore = rewrite(
            "`_` may only go between digits, expected nothing",
            "a = 1__0",
            Some(6..7),
        );
        assert_eq!(underscore, "`_` may only go between digits");
        let lone_return = rewrite(
            "carriage return must be followed by newline, expected newline",
            "[camera]\reye = [0, 0, 0]\r",
            Some(8..9),
        );
        assert!(lone_return.contains("\\r) ends this line"), "{lone_return}");
        let unsigned = rewrite("invalid value: integer `-1`, expected u64", "", None);
        assert!(
            unsigned.ends_with("from 0 to 18446744073709551615"),
            "{unsigned}"
        );
        assert_eq!(forbidden_character("a = 1\n\tb"), None);
        let (offset, nul) = forbidden_character("a = 1\0").unwrap();
        assert_eq!(offset, 5);
        assert!(nul.contains("NUL"), "{nul}");
    }
}
