//! The numbers, vectors and colours of a scene file (chapter 1).
//!
//! TOML numbers are 64-bit; the renderer works in `f32`. serde's own
//! conversion rounds `1e39` to infinity and `1e-50` to zero without a word,
//! so that a later check could only say "got inf" about a number the user
//! never wrote. Every real number of a scene is read here instead, and one
//! that `f32` cannot hold is refused where it is written, with its own
//! spelling. (Infinity and NaN, which TOML spells `inf` and `nan`, pass
//! through to the checks of [`super::build`], which name the field.)

use crate::printable::shortened;
use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;
use std::marker::PhantomData;
use std::ops::Range;

/// The `f32` nearest to a TOML number, or why there is none.
fn to_f32(value: f64) -> Result<f32, String> {
    let single = value as f32;
    if value.is_finite() && single.is_infinite() {
        return Err(too_large(&format!("{value:e}")));
    }
    if value != 0.0 && single == 0.0 {
        return Err(too_small(&format!("{value:e}")));
    }
    Ok(single)
}

/// Why the number spelt `number` cannot be a scene's: beyond `f32`.
pub(super) fn too_large(number: &str) -> String {
    format!(
        "{} is too large: scene numbers are 32-bit floats, whose largest magnitude is {:e}",
        shortened(number),
        f32::MAX
    )
}

/// Why the non-zero number spelt `number` cannot be a scene's: it rounds
/// to 0 in `f32`.
fn too_small(number: &str) -> String {
    format!(
        "{} is too small: it would round to 0 as a 32-bit float, whose smallest positive \
         value is {:e}",
        shortened(number),
        f32::from_bits(1)
    )
}

/// The first number of the scene text written non-zero that reads as 0
/// even in 64 bits (`1e-400`, or `0.` followed by 400 zeros and a 1),
/// with its span and why it is refused. TOML reads such a number as 0
/// without a word, before any visitor here sees it, so only its spelling
/// tells; it is refused in the words [`to_f32`] uses for `1e-50`. (A number
/// too large for 64 bits, `1e400`, the toml crate refuses itself, and
/// `messages::rewrite` words its refusal the same way.) `None` if there is
/// none, or if the text does not parse, whose own error is then reported.
pub fn vanishing_number(source: &str) -> Option<(Range<usize>, String)> {
    // Only a three-digit negative exponent, or hundreds of digits in a
    // row, can come below f64's smallest value, 4.9e-324: most scenes are
    // not parsed a second time.
    let bytes = source.as_bytes();
    let long_exponent = bytes.windows(2).enumerate().any(|(at, pair)| {
        let exponent = bytes[at + 2..]
            .iter()
            .take_while(|b| b.is_ascii_digit() || **b == b'_');
        matches!(pair, [b'e' | b'E', b'-']) && exponent.filter(|b| b.is_ascii_digit()).count() >= 3
    });
    let long_digits = bytes
        .split(|b| !b.is_ascii_digit() && *b != b'_')
        .any(|run| run.len() >= 300);
    if !long_exponent && !long_digits {
        return None;
    }
    let document = toml::de::DeTable::parse(source).ok()?;
    let mut values: Vec<&toml::Spanned<toml::de::DeValue>> = document.get_ref().values().collect();
    // Every value, tables' and arrays' too; the first in the file is
    // reported (a table's keys are not kept in the file's order).
    let mut first: Option<Range<usize>> = None;
    while let Some(value) = values.pop() {
        match value.get_ref() {
            toml::de::DeValue::Float(number) => {
                let text = number.as_str();
                let mantissa = text.split(['e', 'E']).next().unwrap_or("");
                let written_non_zero = mantissa.bytes().any(|b| (b'1'..=b'9').contains(&b));
                let span = value.span();
                let earlier = first.as_ref().is_none_or(|f| span.start < f.start);
                if written_non_zero && text.parse::<f64>() == Ok(0.0) && earlier {
                    first = Some(span);
                }
            }
            toml::de::DeValue::Array(items) => values.extend(items.iter()),
            toml::de::DeValue::Table(table) => values.extend(table.values()),
            _ => {}
        }
    }
    let span = first?;
    let spelt = source.get(span.clone()).unwrap_or("").trim();
    Some((span, too_small(spelt)))
}

/// One real number, read without a silent rounding to infinity or zero.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Real(f32);

impl<'de> Deserialize<'de> for Real {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct RealVisitor;
        impl Visitor<'_> for RealVisitor {
            type Value = Real;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Real, E> {
                to_f32(v).map(Real).map_err(E::custom)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Real, E> {
                Ok(Real(v as f32))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Real, E> {
                Ok(Real(v as f32))
            }
        }
        deserializer.deserialize_any(RealVisitor)
    }
}

/// Reads a required real number (`#[serde(deserialize_with = "real")]`).
pub fn real<'de, D: Deserializer<'de>>(deserializer: D) -> Result<f32, D::Error> {
    Real::deserialize(deserializer).map(|Real(value)| value)
}

/// Reads an optional real number; use with `#[serde(default)]`.
pub fn optional_real<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<f32>, D::Error> {
    real(deserializer).map(Some)
}

/// The names of an enumeration, as a message lists them: "`a` or `b`",
/// "one of `a`, `b`, `c`".
fn names<T: clap::ValueEnum>() -> String {
    let names: Vec<String> = T::value_variants()
        .iter()
        .filter_map(|variant| variant.to_possible_value())
        .map(|value| format!("`{}`", value.get_name()))
        .collect();
    match &names[..] {
        [first, second] => format!("{first} or {second}"),
        _ => format!("one of {}", names.join(", ")),
    }
}

/// Reads one of an enumeration's names (`sampler = "sobol"`), the same
/// names the command line takes; use with `#[serde(default)]`. serde's
/// own enum reading says "unknown variant" of a misspelt name and, through
/// toml, only "wanted string or table" of a number.
pub fn choice<'de, D, T>(deserializer: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: clap::ValueEnum,
{
    struct ChoiceVisitor<T>(PhantomData<T>);
    impl<T: clap::ValueEnum> Visitor<'_> for ChoiceVisitor<T> {
        type Value = T;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            write!(f, "{}, in double quotes", names::<T>())
        }
        fn visit_str<E: de::Error>(self, v: &str) -> Result<T, E> {
            T::from_str(v, false).map_err(|_| {
                // (The message's rewriting caps and escapes the name.)
                E::custom(format!("unknown value `{v}`, expected {}", names::<T>()))
            })
        }
    }
    deserializer
        .deserialize_any(ChoiceVisitor(PhantomData))
        .map(Some)
}

/// A point or direction, written `[x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vector(pub [f32; 3]);

impl<'de> Deserialize<'de> for Vector {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = ArrayOf::<Real, 3>::new("an array [x, y, z] of three numbers");
        let xyz = deserializer.deserialize_seq(expected)?;
        Ok(Self(xyz.map(|Real(value)| value)))
    }
}

/// Reads `vertices = [a, b, c]`.
pub fn three_vertices<'de, D: Deserializer<'de>>(deserializer: D) -> Result<[Vector; 3], D::Error> {
    deserializer.deserialize_seq(ArrayOf::new("an array of three vertices [x, y, z]"))
}

/// A visitor of an array of exactly `N` elements of `T` (see [`exactly`]),
/// which says `expected` of anything else: every fixed-length array of
/// the scene format is read through it.
struct ArrayOf<T, const N: usize> {
    expected: &'static str,
    element: PhantomData<T>,
}

impl<T, const N: usize> ArrayOf<T, N> {
    fn new(expected: &'static str) -> Self {
        Self {
            expected,
            element: PhantomData,
        }
    }
}

impl<'de, T: Deserialize<'de>, const N: usize> Visitor<'de> for ArrayOf<T, N> {
    type Value = [T; N];
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.expected)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<[T; N], A::Error> {
        exactly(seq, &self)
    }
}

/// The `N` elements of an array, or an error that gives its length. serde's
/// own `[T; N]` stops after the `N`th element and the toml crate ignores
/// the rest, so `[1, 2, 3, 4]` would pass as three numbers; and stopping
/// at the first one too many would call an array of any longer length
/// one of `N + 1`. So the rest is counted (each element skipped as
/// it is read, so a long array costs no memory).
fn exactly<'de, T, A, const N: usize>(
    mut seq: A,
    expected: &dyn de::Expected,
) -> Result<[T; N], A::Error>
where
    T: Deserialize<'de>,
    A: SeqAccess<'de>,
{
    let mut elements = Vec::with_capacity(N);
    while elements.len() < N {
        match seq.next_element()? {
            Some(element) => elements.push(element),
            None => return Err(de::Error::invalid_length(elements.len(), expected)),
        }
    }
    let mut length = N;
    while seq.next_element::<de::IgnoredAny>()?.is_some() {
        length += 1;
    }
    match elements.try_into() {
        Ok(array) if length == N => Ok(array),
        _ => Err(de::Error::invalid_length(length, expected)),
    }
}

impl From<[f32; 3]> for Vector {
    fn from(value: [f32; 3]) -> Self {
        Self(value)
    }
}

impl Vector {
    /// The default `up`, +y.
    pub fn y() -> Self {
        Self([0.0, 1.0, 0.0])
    }
}

/// An interval of time, written `[start, end]` (chapter 5's shutter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval(pub [f32; 2]);

impl<'de> Deserialize<'de> for Interval {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let expected = ArrayOf::<Real, 2>::new("an array [open, close] of two numbers");
        let [Real(open), Real(close)] = deserializer.deserialize_seq(expected)?;
        Ok(Self([open, close]))
    }
}

/// A colour, written `[r, g, b]` or as one number for grey.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color(pub [f32; 3]);

impl<'de> Deserialize<'de> for Color {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ColorVisitor;
        impl<'de> Visitor<'de> for ColorVisitor {
            type Value = Color;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or an array [r, g, b] of three numbers")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Color, E> {
                to_f32(v).map(|grey| Color([grey; 3])).map_err(E::custom)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Color, E> {
                Ok(Color([v as f32; 3]))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Color, E> {
                Ok(Color([v as f32; 3]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Color, A::Error> {
                let rgb: [Real; 3] = exactly(seq, &self)?;
                Ok(Color(rgb.map(|Real(value)| value)))
            }
        }
        deserializer.deserialize_any(ColorVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_beyond_f32_are_refused_in_their_own_spelling() {
        assert_eq!(to_f32(1.5), Ok(1.5));
        assert_eq!(to_f32(-3.4e38), Ok(-3.4e38));
        assert_eq!(to_f32(0.0), Ok(0.0));
        // Infinity as written passes, for the field's own check to name.
        assert_eq!(to_f32(f64::INFINITY), Ok(f32::INFINITY));
        let large = to_f32(1e39).unwrap_err();
        assert!(large.contains("1e39 is too large"), "{large}");
        let small = to_f32(-1e-50).unwrap_err();
        assert!(small.contains("-1e-50 is too small"), "{small}");
    }

    #[test]
    fn a_number_that_reads_as_zero_even_in_64_bits_is_found_by_its_spelling() {
        let find = vanishing_number;
        let source = "a = 1.0\n[t]\nb = [0.5, 2.5e-400]\n";
        let (span, message) = find(source).expect("2.5e-400 reads as 0");
        assert_eq!(&source[span], "2.5e-400");
        assert!(message.starts_with("2.5e-400 is too small"), "{message}");
        // In an inline table, in an array of tables, and with 400 zeros.
        let inline = "[[s]]\nc = { d = -1E-9_99 }\n";
        assert_eq!(&inline[find(inline).unwrap().0], "-1E-9_99");
        let zeros = format!("x = 0.{}1\n", "0".repeat(400));
        assert!(find(&zeros).is_some());
        // Zeros written as zeros, and small numbers f64 holds, are not.
        for fine in [
            "a = 0.0e-500\n",
            "a = -0e-400\n",
            "a = 1e-300\n",
            "a = 1e-50\n",
        ] {
            assert_eq!(find(fine), None, "{fine}");
        }
        // The first in the file, whatever the order of the keys.
        let two = "[z]\na = 1e-400\n[a]\nb = 2e-400\n";
        assert_eq!(&two[find(two).unwrap().0], "1e-400");
        // A scene that does not parse is left to the parse's own error.
        assert_eq!(find("a = 1e-400\nb = \n"), None);
    }
}
