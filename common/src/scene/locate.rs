//! Finding a field inside a table of the scene file, so that an error about
//! a value points at its field, not at the table's header (chapter 1).
//!
//! serde gives each table its place in the file ([`toml::Spanned`] around
//! the description), but not the places of the fields inside it: the
//! description types stay plain, so that every chapter can add fields to
//! them. A check that refuses a table names the field in its message
//! (`` `radius` must be positive ``). toml's own document tree
//! ([`toml::de::DeTable`]) knows every key's place: the table is the node
//! of the tree with the same span as serde's (a `[[spheres]]` header's span
//! is the header alone, so the node, not a range of text, says which keys
//! are its own), and the key of that name inside it is where the error
//! belongs. A field in an inline table (`image = { path = "" }`) is found
//! too, and a dotted path (`image.path`) says which one. Whatever is not
//! found falls back to the table, as before.

use super::SceneFeature;
use std::ops::Range;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// A key found in the document: its path of key names from the root, the
/// span of its last key, and its value if that is a string.
struct Key<'a> {
    path: Vec<&'a str>,
    span: Range<usize>,
    string: Option<(&'a str, Range<usize>)>,
}

/// Every key of `table` and of the tables inside it, depth first, with
/// paths from `table`.
fn collect<'a>(table: &'a DeTable<'a>, parent: &[&'a str], keys: &mut Vec<Key<'a>>) {
    for (key, value) in table.iter() {
        let mut path = parent.to_vec();
        path.push(key.get_ref().as_ref());
        let string = match value.get_ref() {
            DeValue::String(text) => Some((text.as_ref(), value.span())),
            _ => None,
        };
        keys.push(Key {
            path: path.clone(),
            span: key.span(),
            string,
        });
        if let DeValue::Table(inner) = value.get_ref() {
            collect(inner, &path, keys);
        }
    }
}

/// The table of the document whose span is `span`: a table, or a table in
/// an array (of tables), at any depth.
fn table_at<'a>(value: &'a Spanned<DeValue<'a>>, span: &Range<usize>) -> Option<&'a DeTable<'a>> {
    match value.get_ref() {
        DeValue::Table(table) if value.span() == *span => Some(table),
        DeValue::Table(table) => table.values().find_map(|inner| table_at(inner, span)),
        DeValue::Array(items) => items.iter().find_map(|item| table_at(item, span)),
        _ => None,
    }
}

/// The span of the key `field` (a name, or a dotted path such as
/// `image.path` whose last names must match) in the table whose span
/// (serde's, from [`toml::Spanned`]) is `table`: the least nested such key.
/// Failing that, a string value equal to `field` (the `"stone"` of
/// `material = "stone"`, which an unknown name's message quotes). `None` if
/// there is neither, or if the source does not parse.
pub fn field_span(source: &str, table: Range<usize>, field: &str) -> Option<Range<usize>> {
    let document = DeTable::parse(source).ok()?;
    let root = Spanned::new(0..source.len(), DeValue::Table(document.into_inner()));
    let node = if table == (0..source.len()) {
        match root.get_ref() {
            DeValue::Table(table) => table,
            _ => return None,
        }
    } else {
        table_at(&root, &table)?
    };
    let mut keys = Vec::new();
    collect(node, &[], &mut keys);
    let wanted: Vec<&str> = field.split('.').collect();
    let by_key = keys
        .iter()
        .filter(|key| key.path.ends_with(&wanted))
        .min_by_key(|key| (key.path.len(), key.span.start))
        .map(|key| key.span.clone());
    by_key.or_else(|| {
        keys.iter()
            .filter_map(|key| key.string.clone())
            .find(|(text, _)| *text == field)
            .map(|(_, span)| span)
    })
}

/// The arrays of tables that hold the scene's shapes.
const SHAPE_ARRAYS: [&str; 4] = ["spheres", "planes", "rectangles", "triangles"];

/// Where the scene file first asks for `feature`: the key that makes it
/// need a later chapter (the first finite `mirror_exponent` or
/// `transmission_exponent`, the lens's `aperture_radius` or `screen_lens`,
/// the first non-zero `velocity`, the `rectangle_lights` header), for the
/// message of a chapter that cannot render it. `None` if the source does
/// not parse or holds no such key.
pub fn feature_span(source: &str, feature: SceneFeature) -> Option<Range<usize>> {
    let document = DeTable::parse(source).ok()?;
    let root = document.get_ref();
    let tables_in = |key: &str| -> Vec<&DeTable<'_>> {
        match root.get(key).map(|value| value.get_ref()) {
            Some(DeValue::Table(table)) => table
                .values()
                .filter_map(|value| match value.get_ref() {
                    DeValue::Table(inner) => Some(inner),
                    _ => None,
                })
                .collect(),
            Some(DeValue::Array(items)) => items
                .iter()
                .filter_map(|item| match item.get_ref() {
                    DeValue::Table(inner) => Some(inner),
                    _ => None,
                })
                .collect(),
            _ => Vec::new(),
        }
    };
    // The first key, in the file, among `fields` of `tables` whose value
    // `needs` the feature.
    let first_key =
        |tables: Vec<&DeTable<'_>>, fields: &[&str], needs: &dyn Fn(&DeValue) -> bool| {
            tables
                .into_iter()
                .flat_map(|table| table.iter())
                .filter(|(key, value)| {
                    fields.contains(&key.get_ref().as_ref()) && needs(value.get_ref())
                })
                .map(|(key, _)| key.span())
                .min_by_key(|span| span.start)
        };
    match feature {
        SceneFeature::RectangleLights => root
            .iter()
            .find(|(key, _)| key.get_ref().as_ref() == "rectangle_lights")
            .map(|(key, _)| key.span()),
        SceneFeature::RoughReflection => {
            // Only a material some shape uses asks for the chapter
            // (`Scene::features`).
            let used: Vec<&str> = SHAPE_ARRAYS
                .into_iter()
                .flat_map(tables_in)
                .filter_map(|shape| match shape.get("material")?.get_ref() {
                    DeValue::String(name) => Some(name.as_ref()),
                    _ => None,
                })
                .collect();
            let materials = match root.get("materials").map(|value| value.get_ref()) {
                Some(DeValue::Table(table)) => table
                    .iter()
                    .filter(|(name, _)| used.contains(&name.get_ref().as_ref()))
                    .filter_map(|(_, value)| match value.get_ref() {
                        DeValue::Table(inner) => Some(inner),
                        _ => None,
                    })
                    .collect(),
                _ => Vec::new(),
            };
            first_key(
                materials,
                &["mirror_exponent", "transmission_exponent"],
                &|value| number(value).is_some_and(f64::is_finite),
            )
        }
        SceneFeature::DepthOfField => {
            let camera = match root.get("camera").map(|value| value.get_ref()) {
                Some(DeValue::Table(table)) => vec![table],
                _ => Vec::new(),
            };
            first_key(camera, &["aperture_radius", "screen_lens"], &|_| true)
        }
        SceneFeature::Motion => {
            let shapes = SHAPE_ARRAYS.into_iter().flat_map(tables_in).collect();
            first_key(shapes, &["velocity"], &|value| match value {
                DeValue::Array(items) => items
                    .iter()
                    .any(|item| number(item.get_ref()).is_some_and(|x| x != 0.0)),
                _ => false,
            })
        }
    }
}

/// A TOML number's value, if `value` is one.
fn number(value: &DeValue) -> Option<f64> {
    match value {
        DeValue::Integer(integer) => {
            let digits = integer.as_str().replace('_', "");
            i64::from_str_radix(&digits, integer.radix())
                .ok()
                .map(|n| n as f64)
        }
        DeValue::Float(float) => float.as_str().replace('_', "").parse().ok(),
        _ => None,
    }
}

/// The field an error message is about: its first backquoted name (`` `radius`
/// must be positive ``), else its first word if that reads as a field name
/// (`width must be between ...`).
pub fn field_in_message(message: &str) -> Option<&str> {
    let is_name = |text: &str| {
        !text.is_empty()
            && text
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
    };
    let quoted = message.split('`').nth(1).filter(|name| is_name(name));
    quoted.or_else(|| message.split(' ').next().filter(|word| is_name(word)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "[[spheres]]\ncenter = [0, 1, 0]\nradius = -1\n\n\
                          [[spheres]]\ncenter = [2, 1, 0]\nradius = 1\n\n\
                          [textures.t]\nimage = { path = \"\" }\n\n\
                          [[triangles]]\nmaterial = \"stone\"\n";

    /// The span serde gives the table whose header is the `nth` `header`:
    /// the header's.
    fn header(header: &str, nth: usize) -> Range<usize> {
        let (start, _) = SOURCE.match_indices(header).nth(nth).unwrap();
        start..start + header.len()
    }

    fn table(nth: usize) -> Range<usize> {
        header("[[spheres]]", nth)
    }

    #[test]
    fn a_field_is_found_inside_its_own_table_only() {
        let first = field_span(SOURCE, table(0), "radius").unwrap();
        assert_eq!(&SOURCE[first.clone()], "radius");
        assert_eq!(first.start, SOURCE.find("radius").unwrap());
        let second = field_span(SOURCE, table(1), "radius").unwrap();
        assert_eq!(second.start, SOURCE.rfind("radius").unwrap());
        assert_eq!(field_span(SOURCE, table(0), "material"), None);
    }

    #[test]
    fn a_field_of_an_inline_table_is_found_by_name_or_path() {
        let span = header("[textures.t]", 0);
        let path = field_span(SOURCE, span.clone(), "path").unwrap();
        assert_eq!(path.start, SOURCE.find("path").unwrap());
        assert_eq!(field_span(SOURCE, span.clone(), "image.path"), Some(path));
        assert_eq!(field_span(SOURCE, span, "checker.path"), None);
    }

    #[test]
    fn an_unknown_name_is_found_as_the_value_that_names_it() {
        let span = field_span(SOURCE, header("[[triangles]]", 0), "stone").unwrap();
        assert_eq!(&SOURCE[span], "\"stone\"");
    }

    #[test]
    fn each_later_chapters_feature_is_found_at_the_key_that_asks_for_it() {
        let source = "[camera]\neye = [0, 1, -5]\naperture_radius = 0.1\n\
                      [materials.a]\nmirror_exponent = inf\n\
                      [materials.b]\nmirror = 1\ntransmission_exponent = 1_000\n\
                      [[spheres]]\nmaterial = \"a\"\nvelocity = [0, 0.0, -0]\n\
                      [[spheres]]\nmaterial = \"b\"\nvelocity = [0, 1e-3, 0]\n\
                      [[rectangle_lights]]\ncorner = [0, 0, 0]\n";
        let found = |feature| {
            let span = feature_span(source, feature).expect("found");
            (&source[span.clone()], span.start)
        };
        assert_eq!(
            found(SceneFeature::DepthOfField),
            ("aperture_radius", source.find("aperture_radius").unwrap())
        );
        // Not the infinite exponent, which is a perfect mirror.
        assert_eq!(
            found(SceneFeature::RoughReflection),
            (
                "transmission_exponent",
                source.find("transmission").unwrap()
            )
        );
        // Not the first sphere's velocity, which is zero.
        assert_eq!(
            found(SceneFeature::Motion),
            ("velocity", source.rfind("velocity").unwrap())
        );
        assert_eq!(found(SceneFeature::RectangleLights).0, "rectangle_lights");
        assert_eq!(feature_span("[camera]\n", SceneFeature::Motion), None);
        assert_eq!(feature_span("[camera", SceneFeature::Motion), None);
    }

    #[test]
    fn the_field_is_read_from_the_message() {
        assert_eq!(
            field_in_message("`radius` must be positive"),
            Some("radius")
        );
        assert_eq!(
            field_in_message("the `vertices` of a triangle must not be collinear"),
            Some("vertices")
        );
        assert_eq!(
            field_in_message("width must be between 1 and 16384 pixels, got 0"),
            Some("width")
        );
        assert_eq!(field_in_message("`a b` is odd"), None);
    }
}
