//! What is wrong with an image file that cannot be read, in the course's
//! words (chapter 1: image textures; the `compare` tool).
//!
//! The decoders' own messages are written for their developers: png says
//! "CRC error: expected 0xdcf51de1 have 0xdc0a1de1 while decoding
//! ChunkType { type: IHDR, critical: true, private: false, .. } chunk.",
//! and exr says "invalid: reference to missing bytes" for a file that is
//! merely cut short. A learner who named the wrong file, or whose download
//! broke off, needs to hear which of those happened. So each decoder error
//! is sorted into what it means for the file: empty, cut short, not this
//! format at all (and, from its first bytes, which format it is instead),
//! damaged, or using a feature the course does not read. The decoder's
//! detail follows only where it adds something, cleaned of debug output.

use std::io::{ErrorKind, Read};
use std::path::Path;

/// The first bytes of a regular file, and its length: enough to tell the
/// common image formats and text apart. `None` for anything else (a pipe
/// would give its bytes only once, and they went to the decoder).
fn first_bytes(path: &Path) -> Option<(u64, Vec<u8>)> {
    let metadata = std::fs::metadata(path).ok()?;
    if !metadata.is_file() {
        return None;
    }
    let file = crate::input_file::open_for_reading(path).ok()?;
    let mut bytes = Vec::new();
    file.take(64).read_to_end(&mut bytes).ok()?;
    Some((metadata.len(), bytes))
}

/// The format a file's first bytes announce, if it is a common one.
fn format_of(bytes: &[u8]) -> Option<&'static str> {
    const SIGNATURES: [(&[u8], &str); 9] = [
        (b"\x89PNG\r\n\x1a\n", "a PNG image"),
        (b"\x76\x2f\x31\x01", "an OpenEXR image"),
        (b"\xff\xd8\xff", "a JPEG image"),
        (b"GIF8", "a GIF image"),
        (b"BM", "a BMP image"),
        (b"II*\0", "a TIFF image"),
        (b"MM\0*", "a TIFF image"),
        (b"#?RADIANCE", "a Radiance HDR image"),
        (b"#?RGBE", "a Radiance HDR image"),
    ];
    if let Some((_, name)) = SIGNATURES
        .iter()
        .find(|(magic, _)| bytes.starts_with(magic))
    {
        return Some(name);
    }
    if bytes.len() >= 12 && &bytes[..4] == b"RIFF" && &bytes[8..12] == b"WEBP" {
        return Some("a WebP image");
    }
    // Text: a scene file or notes given where an image was meant. The
    // first bytes may end inside a character, which is still text.
    let valid = match std::str::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) if e.error_len().is_none() => {
            std::str::from_utf8(&bytes[..e.valid_up_to()]).unwrap_or_default()
        }
        Err(_) => return None,
    };
    let text = valid
        .chars()
        .all(|c| !c.is_control() || matches!(c, '\n' | '\r' | '\t'));
    text.then_some("text")
}

/// Why a file that should be `expected` ("a PNG image") is not: it is
/// empty, or another format, or neither that nor any format known here.
fn not_the_format(path: &Path, expected: &str) -> String {
    let first = first_bytes(path);
    if let Some((0, _)) = first {
        return "the file is empty".into();
    }
    match first.and_then(|(_, bytes)| format_of(&bytes)) {
        Some(found) => format!("it is not {expected}: the file holds {found}"),
        None => format!("it is not {expected}: its first bytes are not the format's signature"),
    }
}

/// An input that ended before the decoder had all it needed.
fn cut_short(path: &Path) -> String {
    match first_bytes(path) {
        Some((0, _)) => "the file is empty".into(),
        _ => "the file ends early: it was cut short (an interrupted copy or download?)".into(),
    }
}

/// A decoder's message as a clause of ours ([`crate::os_errors::as_clause`]),
/// with the debug output of png's chunk types reduced to the chunk's name.
fn clause(message: &str) -> String {
    let mut text = message.trim().to_string();
    // `ChunkType { type: IHDR, critical: true, .. }` -> `IHDR`.
    while let Some(start) = text.find("ChunkType { type: ") {
        let name_start = start + "ChunkType { type: ".len();
        let Some(end) = text[start..].find('}').map(|end| start + end + 1) else {
            break;
        };
        let name: String = text[name_start..end]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        text.replace_range(start..end, &name);
    }
    crate::os_errors::as_clause(&text)
}

/// What a png decoding error says about the file at `path`.
pub fn png_problem(path: &Path, error: png::DecodingError) -> String {
    match error {
        png::DecodingError::IoError(e) if e.kind() == ErrorKind::UnexpectedEof => cut_short(path),
        png::DecodingError::IoError(e) => crate::os_errors::problem(&e),
        png::DecodingError::Format(format) => {
            let message = format.to_string();
            if message.starts_with("Invalid PNG signature") {
                not_the_format(path, "a PNG image")
            } else if message.starts_with("CRC error") {
                let chunk = clause(&message);
                let chunk = chunk
                    .rsplit("while decoding ")
                    .next()
                    .unwrap_or("")
                    .trim_end_matches(" chunk");
                format!(
                    "the file is damaged: the checksum of its {chunk} chunk does not match \
                     its contents"
                )
            } else if message.starts_with("Invalid image dimensions") {
                "its header gives a width or height of 0, or one beyond PNG's limit of \
                 2147483647"
                    .into()
            } else if message.starts_with("Corrupt deflate stream") {
                "the file is damaged: its compressed pixel data cannot be decompressed".into()
            } else {
                format!("it is not a valid PNG image: {}", clause(&message))
            }
        }
        png::DecodingError::LimitsExceeded => {
            "decoding it would take more memory than the limit allows".into()
        }
        png::DecodingError::Parameter(e) => {
            format!("the PNG decoder refused it: {}", clause(&e.to_string()))
        }
    }
}

/// What an exr reading error says about the file at `path`.
pub fn exr_problem(path: &Path, error: exr::error::Error) -> String {
    use exr::error::Error;
    match error {
        Error::Invalid(message) if message == "file identifier missing" => {
            not_the_format(path, "an OpenEXR image")
        }
        // exr turns every early end of its input into this one message.
        Error::Invalid(message) if message == "reference to missing bytes" => cut_short(path),
        Error::Invalid(message) if message.starts_with("no layer in the image matched") => {
            "it has no layer with R, G and B channels".into()
        }
        Error::Invalid(message) => {
            format!("it is not a valid OpenEXR image: {}", clause(&message))
        }
        Error::NotSupported(message) => format!(
            "it uses an OpenEXR feature this program does not read: {}",
            clause(&message)
        ),
        Error::Io(e) if e.kind() == ErrorKind::UnexpectedEof => cut_short(path),
        Error::Io(e) => crate::os_errors::problem(&e),
        Error::Aborted => "reading it was cancelled".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image_io::{read_linear_image, write_linear_image};
    use crate::math::Vec3A;

    /// The message `read_linear_image` gives for a file named `name`
    /// holding `bytes`, without its `cannot read PATH: ` prefix.
    fn problem_with(dir: &Path, name: &str, bytes: &[u8]) -> String {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let message = read_linear_image(&path).expect_err("the file is broken");
        let (_, problem) = message.split_once(": ").expect("a prefix");
        problem.to_string()
    }

    #[test]
    fn broken_images_are_named_for_what_is_wrong_with_them() {
        let dir = std::env::temp_dir().join(format!("drt-read-errors-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let pixels = [Vec3A::new(0.1, 0.5, 0.9); 4];
        let (png, exr) = (dir.join("good.png"), dir.join("good.exr"));
        write_linear_image(&png, 2, 2, &pixels).unwrap();
        write_linear_image(&exr, 2, 2, &pixels).unwrap();
        let (png, exr) = (std::fs::read(png).unwrap(), std::fs::read(exr).unwrap());
        let cases: [(&str, Vec<u8>, &str); 10] = [
            ("empty.png", vec![], "the file is empty"),
            ("empty.exr", vec![], "the file is empty"),
            (
                "scene.png",
                b"[camera]\nfov = 40\n".to_vec(),
                "it is not a PNG image: the file holds text",
            ),
            (
                "image.png",
                exr.clone(),
                "it is not a PNG image: the file holds an OpenEXR image",
            ),
            (
                "image.exr",
                png.clone(),
                "it is not an OpenEXR image: the file holds a PNG image",
            ),
            ("cut.png", png[..40].to_vec(), "the file ends early"),
            (
                "cut.exr",
                exr[..exr.len() / 2].to_vec(),
                "the file ends early",
            ),
            (
                "noise.exr",
                vec![7; 100],
                "it is not an OpenEXR image: its first bytes are not",
            ),
            (
                "damaged.png",
                {
                    let mut bytes = png.clone();
                    bytes[18] ^= 0x40; // the header's width: its checksum fails
                    bytes
                },
                "the file is damaged: the checksum of its IHDR chunk does not match",
            ),
            (
                "zero.png",
                {
                    // A width of 0, with the header's checksum made right again.
                    let mut bytes = png.clone();
                    bytes[16..20].copy_from_slice(&[0; 4]);
                    let crc = crc32fast::hash(&bytes[12..29]);
                    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
                    bytes
                },
                "its header gives a width or height of 0",
            ),
        ];
        for (name, bytes, expected) in cases {
            let problem = problem_with(&dir, name, &bytes);
            assert!(problem.starts_with(expected), "{name}: {problem}");
            assert!(!problem.contains("ChunkType"), "{name}: {problem}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn png_chunk_debug_output_is_reduced_to_the_chunk_name() {
        assert_eq!(
            clause(
                "CRC error: expected 0x1 have 0x2 while decoding ChunkType { type: IHDR, \
                 critical: true, private: false, reserved: false, safecopy: false } chunk."
            ),
            "CRC error: expected 0x1 have 0x2 while decoding IHDR chunk"
        );
        assert_eq!(clause("Invalid bit depth 7."), "invalid bit depth 7");
    }

    #[test]
    fn common_formats_and_text_are_told_by_their_first_bytes() {
        assert_eq!(
            format_of(b"\xff\xd8\xff\xe0\x00\x10JFIF"),
            Some("a JPEG image")
        );
        assert_eq!(
            format_of(b"\x76\x2f\x31\x01\x02\0\0\0"),
            Some("an OpenEXR image")
        );
        assert_eq!(format_of(b"RIFF\0\0\0\0WEBPVP8 "), Some("a WebP image"));
        assert_eq!(format_of(b"[camera]\neye = [0, 0, -5]\n"), Some("text"));
        assert_eq!(format_of(b"\x00\x01\x02\x03"), None);
        // Cut inside a character ("é" is two bytes): still text.
        assert_eq!(format_of(b"# caf\xc3"), Some("text"));
    }
}
