//! Slips carried over from other languages, told in TOML's rules (the
//! scene format, chapter 1).
//!
//! The toml crate reports `albedo = .5` as "invalid mantissa, expected
//! digits", `fresnel = True` as "invalid boolean, expected `true`" and a
//! value left out after `=` as "string values must be quoted": true of its
//! grammar, but not what a learner used to Python, C or JSON needs to hear.
//! [`habit`] recognises such a slip from the crate's message and the text
//! it points at, and says the rule it broke.

use super::messages::quoted;

/// What a TOML value can be, for a message about one that is none.
const VALUES: &str = "a number, `true` or `false`, a \"quoted string\", an [array] or an \
                      { inline table }";

/// The rule that the slip the toml crate reported as `message`, at byte
/// `at` of `source`, broke; `None` for any other message.
pub(super) fn habit(message: &str, source: &str, at: usize) -> Option<String> {
    let here = source.get(at..).unwrap_or("");
    let before = source.get(..at).unwrap_or("");
    let line_rest = here.lines().next().unwrap_or("").trim();
    let token = token_at(source, at);
    let previous = before.trim_end_matches([' ', '\t']).chars().last();
    let not_a_value = |text: &str| format!("{} is not a TOML value: {VALUES}", quoted(text));
    // The line up to the place the crate pointed at, and the whole line.
    let line_head = &before[before.rfind('\n').map_or(0, |i| i + 1)..];
    let line_end = at + here.lines().next().map_or(0, str::len);
    let line = source.get(at - line_head.len()..line_end).unwrap_or("");
    if let Some(name) = header_in_other_brackets(line.trim()) {
        return Some(format!(
            "a table's header is written in square brackets: {}",
            quoted(&format!("[{name}]"))
        ));
    }
    Some(if message.starts_with("string values must be quoted") {
        if line_rest.is_empty() || line_rest.starts_with('#') {
            "the value is missing: write one after `=`".to_string()
        } else if matches!(previous, Some('[' | ',')) && spaced_numbers(here) {
            "the elements of an array are separated by commas: [0.5, 0.5, 0.5]".to_string()
        } else {
            not_a_value(line_rest)
        }
    } else if message.starts_with("invalid boolean") {
        // `True`, or a word that happens to start like `true` or `false`.
        if ["true", "false"].contains(&token.to_lowercase().as_str()) {
            format!(
                "{} is not a TOML value: booleans are written in lower case, `true` or `false`",
                quoted(token)
            )
        } else {
            not_a_value(line_rest)
        }
    } else if message.starts_with("invalid float") {
        let word = token.trim_start_matches(['+', '-']).to_lowercase();
        if ["null", "none", "nil", "undefined"].contains(&word.as_str()) {
            format!(
                "{} is not a TOML value: TOML has no null; leave the key out to take its default",
                quoted(token)
            )
        } else if ["nan", "inf", "infinity"].contains(&word.as_str()) {
            format!(
                "{} is not a TOML value: TOML writes not-a-number and infinity as `nan` and \
                 `inf`, in lower case",
                quoted(token)
            )
        } else {
            format!(
                "{} is not a TOML number: one holds digits, a sign, one `.`, an exponent \
                 (`e-3`) and `_` between digits, and nothing else",
                quoted(token)
            )
        }
    } else if message.starts_with("invalid mantissa")
        && token.trim_start_matches(['+', '-']).starts_with('.')
    {
        "a number needs a digit before its point: write 0.5, not .5".to_string()
    } else if message.starts_with("invalid fraction") {
        "a number needs a digit after its point: write 5.0 or 5, not 5.".to_string()
    } else if message.starts_with("unexpected leading zero") {
        "a number may not start with a 0 followed by more digits: write 5 or 0.5, not 05 or 00.5"
            .to_string()
    } else if message.starts_with("key with no value")
        && (previous == Some(':') || here.trim_start().starts_with(':'))
    {
        "TOML writes `key = value`, not `key: value`".to_string()
    } else if message.starts_with("unexpected key or value, expected newline") {
        let decimal_comma = previous.is_some_and(|c| c.is_ascii_digit())
            && here.starts_with(',')
            && here[1..].starts_with(|c: char| c.is_ascii_digit());
        let value_head = line_head
            .split_once('=')
            .map_or("", |(_, value)| value.trim_start());
        if line_head.trim_start().starts_with('[') {
            "more follows the table's header on this line: a header is written [name] or \
             [[name]], alone on its line"
                .to_string()
        } else if value_head.starts_with('(') {
            "TOML writes an array in square brackets: [0.5, 0.5, 0.5], not (0.5, 0.5, 0.5)"
                .to_string()
        } else if decimal_comma {
            "a decimal point is written `.`: write 0.5, not 0,5".to_string()
        } else {
            "more follows the value on this line: a line holds one `key = value` (a comment \
             starts with `#`)"
                .to_string()
        }
    } else {
        return None;
    })
}

/// The name inside `{materials.m}`, `(materials.m)` or `<materials.m>`: a
/// line that is a table's header but for its brackets (braces are a TOML
/// inline table, and only after `key =`).
fn header_in_other_brackets(line: &str) -> Option<&str> {
    let name = [('{', '}'), ('(', ')'), ('<', '>')]
        .into_iter()
        .find_map(|(open, close)| line.strip_prefix(open)?.strip_suffix(close))?
        .trim();
    let is_name = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | ' ');
    (!name.is_empty() && name.chars().all(is_name)).then_some(name)
}

/// The value-like word of `source` around byte `at`: from the last space,
/// `=`, `[`, `,` or `{` before it to the first space, `,`, `]`, `}` or `#`
/// after it.
pub(super) fn token_at(source: &str, at: usize) -> &str {
    let at = at.min(source.len());
    if !source.is_char_boundary(at) {
        return "";
    }
    let starts = |c: char| c.is_whitespace() || matches!(c, '=' | '[' | ',' | '{');
    let ends = |c: char| c.is_whitespace() || matches!(c, ',' | ']' | '}' | '#');
    let start = source[..at].rfind(starts).map_or(0, |i| i + 1);
    let end = source[at..].find(ends).map_or(source.len(), |i| at + i);
    source.get(start..end).unwrap_or("")
}

/// True if `text` starts with two or more numbers separated by spaces
/// only, up to the array's next `,` or `]`: `0.5 0.5 0.5]`.
fn spaced_numbers(text: &str) -> bool {
    let element = text.split([',', ']', '\n']).next().unwrap_or("");
    let words: Vec<&str> = element.split_whitespace().collect();
    words.len() >= 2 && words.iter().all(|word| word.parse::<f64>().is_ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `habit` of `message` at the first `marker` of `source`.
    fn told(message: &str, source: &str, marker: &str) -> String {
        let at = source.find(marker).expect("the marker is in the source");
        habit(message, source, at).unwrap_or_else(|| panic!("no habit for {message}"))
    }

    #[test]
    fn each_slip_is_told_by_the_rule_it_broke() {
        let quoted_rule = "string values must be quoted, expected literal string";
        assert_eq!(
            told(quoted_rule, "a = \n", "\n"),
            "the value is missing: write one after `=`"
        );
        assert!(told(quoted_rule, "a = 0.5 0.6\n", "0.5").starts_with("`0.5 0.6` is not a TOML"));
        assert!(told(quoted_rule, "a = [0.5 0.5 0.5]\n", "0.5").contains("separated by commas"));
        // Words inside an array are not numbers missing their commas.
        assert!(told(quoted_rule, "a = [ab cd]\n", "ab").starts_with("`ab cd]` is not"));
        let boolean = "invalid boolean, expected `true`";
        assert!(
            told(boolean, "a = True\n", "True").contains("`True` is not a TOML value: booleans")
        );
        assert!(told(boolean, "a = forty\n", "forty").starts_with("`forty` is not a TOML value"));
        let float = "invalid float, expected `nan`";
        assert!(told(float, "a = null\n", "null").contains("TOML has no null"));
        assert!(told(float, "a = -Infinity\n", "-Inf").contains("`inf`, in lower case"));
        assert!(
            told("invalid float", "a = 0.5f\n", "f").starts_with("`0.5f` is not a TOML number")
        );
        let mantissa = "invalid mantissa, expected digits";
        assert!(told(mantissa, "a = -.5\n", ".").contains("not .5"));
        assert!(
            told("key with no value, expected `=`", "a: 1\n", ":").contains("not `key: value`")
        );
        let trailing = "unexpected key or value, expected newline, `#`";
        assert!(told(trailing, "a = 0,5\n", ",").contains("not 0,5"));
        assert!(told(trailing, "a = 1 2\n", "2").starts_with("more follows the value"));
        assert!(told(trailing, "x = 1\n[m.a]]\n", "]]").starts_with("more follows the table's"));
        assert!(told(trailing, "a = (1, 2)\n", ",").contains("not (0.5, 0.5, 0.5)"));
        // A place inside a character, or past the end, is no panic.
        assert_eq!(token_at("a = é", 5), "");
        assert_eq!(token_at("a = 1", 99), "1");
        assert!(habit("invalid float", "a = é", 5).is_some());
        let header = "a table's header is written in square brackets: `[materials.m]`";
        for (message, line) in [
            ("invalid key-value pair, expected key", "{materials.m}"),
            ("key with no value, expected `=`", "<materials.m>"),
            ("key with no value, expected `=`", "( materials.m )"),
        ] {
            let source = format!("x = 1\n{line}\nalbedo = 0.5\n");
            assert_eq!(
                habit(message, &source, 6).as_deref(),
                Some(header),
                "{line}"
            );
        }
        // An inline table's braces on a line of their own are not a header.
        assert_eq!(header_in_other_brackets("{ a = 1 }"), None);
        assert_eq!(header_in_other_brackets("{}"), None);
        // Any other message is left to the caller.
        assert_eq!(habit("duplicate key", "a = 1\na = 2\n", 6), None);
    }
}
