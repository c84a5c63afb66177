//! Tables written as arrays of tables, and the reverse (chapter 1).
//!
//! `[[camera]]` for `[camera]` is an easy slip, and serde reports it
//! through whatever the struct reads first: it reads a struct from an
//! array positionally, so `[[camera]]` came out as "invalid type: map,
//! expected an array [x, y, z] of three numbers" (its first field, `eye`).
//! So when a scene does not parse, its document tree is checked against
//! the layout of the format first: which keys hold a table, which an array
//! of tables, and the first key of the wrong kind is reported in those
//! words, at the key.

use super::messages::quoted;
use std::ops::Range;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// What a key of the format holds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    /// `[name]` or `name = { .. }`.
    Table,
    /// `[[name]]`, once per element.
    ArrayOfTables,
}

/// The keys that hold tables or arrays of tables, as paths from the root
/// (`*` stands for any name). Every other key holds a value, which serde's
/// own messages describe.
const LAYOUT: &[(&str, Kind)] = &[
    ("camera", Kind::Table),
    ("camera.screen_lens", Kind::Table),
    ("render", Kind::Table),
    ("materials", Kind::Table),
    ("materials.*", Kind::Table),
    ("textures", Kind::Table),
    ("textures.*", Kind::Table),
    ("textures.*.checker", Kind::Table),
    ("textures.*.image", Kind::Table),
    ("spheres", Kind::ArrayOfTables),
    ("planes", Kind::ArrayOfTables),
    ("rectangles", Kind::ArrayOfTables),
    ("triangles", Kind::ArrayOfTables),
    ("point_lights", Kind::ArrayOfTables),
    ("rectangle_lights", Kind::ArrayOfTables),
];

/// The kind the format gives the key at `path`, if it is a table's.
fn expected(path: &[&str]) -> Option<Kind> {
    LAYOUT.iter().find_map(|(pattern, kind)| {
        let names: Vec<&str> = pattern.split('.').collect();
        let matches =
            names.len() == path.len() && names.iter().zip(path).all(|(n, p)| *n == "*" || n == p);
        matches.then_some(*kind)
    })
}

/// A value's kind in a message: "an integer", "an array of tables".
fn described(value: &DeValue) -> &'static str {
    match value {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a number",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(items) if is_array_of_tables(items) => "an array of tables",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

fn is_array_of_tables(items: &[Spanned<DeValue>]) -> bool {
    !items.is_empty()
        && items
            .iter()
            .all(|item| matches!(item.get_ref(), DeValue::Table(_)))
}

/// What is wrong with `value` at `path`, if it is not of the kind the
/// format gives it.
fn mismatch(path: &str, kind: Kind, value: &DeValue) -> Option<String> {
    let name = quoted(path);
    match (kind, value) {
        (Kind::Table, DeValue::Table(_)) => None,
        (Kind::Table, DeValue::Array(items)) if is_array_of_tables(items) => Some(format!(
            "{name} must be a table, written `[{path}]`, not an array of tables \
             (`[[{path}]]`): a scene has one"
        )),
        (Kind::Table, other) => Some(format!(
            "{name} must be a table, written `[{path}]` or `{{ key = value, .. }}`, not {}",
            described(other)
        )),
        (Kind::ArrayOfTables, DeValue::Array(items)) if is_array_of_tables(items) => None,
        (Kind::ArrayOfTables, DeValue::Array(items)) if items.is_empty() => None,
        (Kind::ArrayOfTables, DeValue::Table(_)) => Some(format!(
            "{name} is an array of tables: write each one under its own `[[{path}]]` \
             header, not `[{path}]`"
        )),
        (Kind::ArrayOfTables, other) => Some(format!(
            "{name} must be an array of tables, each under a `[[{path}]]` header, not {}",
            described(other)
        )),
    }
}

/// The first key of `table` (at `parent`) or of the tables in it whose
/// value is of the wrong kind: the span of its key, and the message.
fn first_mismatch(table: &DeTable, parent: &[&str]) -> Option<(Range<usize>, String)> {
    let mut found: Vec<(Range<usize>, String)> = Vec::new();
    for (key, value) in table.iter() {
        let mut path = parent.to_vec();
        path.push(key.get_ref().as_ref());
        let kind = expected(&path);
        if let Some(message) =
            kind.and_then(|kind| mismatch(&path.join("."), kind, value.get_ref()))
        {
            found.push((key.span(), message));
        } else if let (Some(Kind::Table), DeValue::Table(inner)) = (kind, value.get_ref()) {
            found.extend(first_mismatch(inner, &path));
        }
    }
    found.into_iter().min_by_key(|(span, _)| span.start)
}

/// The first key of `source` whose value is a table where the format wants
/// an array of tables or anything else where it wants a table, with the
/// span of the key and a message in those words; `None` if there is none
/// or the source does not parse.
pub fn misplaced_table(source: &str) -> Option<(Range<usize>, String)> {
    let document = DeTable::parse(source).ok()?;
    first_mismatch(document.get_ref(), &[])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;
    use std::path::Path;

    const CAMERA: &str = "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 40\n";

    fn message(source: &str) -> String {
        match Scene::parse(source, Path::new("s.toml")) {
            Ok(_) => panic!("refused:\n{source}"),
            Err(error) => error.to_string(),
        }
    }

    #[test]
    fn every_table_written_as_an_array_of_tables_and_back_is_named() {
        for (pattern, kind) in LAYOUT {
            let path = pattern.replace('*', "x");
            let source = match (kind, path.as_str()) {
                (Kind::Table, "camera") => "[[camera]]\neye = [0, 0, 0]\n".to_string(),
                (Kind::Table, _) => format!("{CAMERA}[[{path}]]\nfov = 1\n"),
                (Kind::ArrayOfTables, _) => format!("{CAMERA}[{path}]\nmaterial = \"m\"\n"),
            };
            let text = message(&source);
            let wanted = match kind {
                Kind::Table => format!("`{path}` must be a table, written `[{path}]`"),
                Kind::ArrayOfTables => format!("`{path}` is an array of tables"),
            };
            assert!(text.contains(&wanted), "{source}\n{text}");
        }
        let inline = message(&format!(
            "{CAMERA}[textures.t]\ncheckerless = 1\nchecker = 5\n"
        ));
        assert!(
            inline.starts_with("s.toml:7:1: `textures.t.checker` must be a table")
                && inline.ends_with("not an integer\n  |\n7 | checker = 5\n  | ^"),
            "{inline}"
        );
        let camera = message("[[camera]]\neye = [0, 0, 0]\n");
        assert!(
            camera.starts_with("s.toml:1:3: `camera` must be a table"),
            "{camera}"
        );
    }

    /// Every key of the course's scenes that holds a table or an array of
    /// tables is in [`LAYOUT`], so a table added to the format and used
    /// in a scene cannot be left out.
    #[test]
    fn the_layout_covers_the_tables_of_every_scene() {
        fn walk(table: &DeTable, parent: &[String], missing: &mut Vec<String>) {
            for (key, value) in table.iter() {
                let mut path = parent.to_vec();
                path.push(key.get_ref().to_string());
                let names: Vec<&str> = path.iter().map(String::as_str).collect();
                let inner: Vec<&DeTable> = match value.get_ref() {
                    DeValue::Table(inner) => vec![inner],
                    DeValue::Array(items) if is_array_of_tables(items) => items
                        .iter()
                        .filter_map(|item| match item.get_ref() {
                            DeValue::Table(inner) => Some(inner),
                            _ => None,
                        })
                        .collect(),
                    _ => continue,
                };
                if expected(&names).is_none() {
                    missing.push(path.join("."));
                }
                for table in inner {
                    walk(table, &path, missing);
                }
            }
        }
        let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
        let mut missing = Vec::new();
        let mut read = 0;
        for entry in std::fs::read_dir(&scenes).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let source = std::fs::read_to_string(&path).unwrap();
                let document = DeTable::parse(&source).unwrap();
                walk(document.get_ref(), &[], &mut missing);
                read += 1;
            }
        }
        assert!(read > 10, "only {read} scenes in {}", scenes.display());
        assert!(missing.is_empty(), "not in LAYOUT: {missing:?}");
    }
}
