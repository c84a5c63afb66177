//! 8-bit RGB PNG files, through the `png` crate (chapter 1).
//!
//! Renders are written as 8-bit sRGB RGB; textures and stored snapshots are
//! read back as 8-bit RGB whatever the file's own layout (grey, palette,
//! alpha, 16 bits), which the decoder's `normalize_to_color8` transformation
//! and a last step here bring to three bytes a pixel. The `png` crate is the
//! codec the `image` crate itself uses; calling it directly spares a first
//! build the rest of `image` (its colour management and pixel-format
//! layers), which the course never needs.

use std::cell::OnceCell;
use std::fs::File;
use std::io::{self, BufReader, Write};
use std::path::Path;

/// Encodes `rgb` (three sRGB bytes a pixel, row-major, top row first) as a
/// PNG into `writer`, with the settings the `image` crate uses by default
/// (balanced compression, adaptive filtering).
pub fn encode_rgb8_png(
    writer: impl Write,
    width: u32,
    height: u32,
    rgb: &[u8],
) -> Result<(), String> {
    if rgb.len() as u64 != 3 * u64::from(width) * u64::from(height) {
        return Err("pixel count does not match the size".into());
    }
    let row_bytes = 3 * width as usize;
    encode_rgb8_png_by_rows(writer, width, height, |y, row| {
        row.copy_from_slice(&rgb[y * row_bytes..(y + 1) * row_bytes]);
    })
}

/// The bytes of compressed image data the encoder keeps before writing
/// them out as one `IDAT` chunk.
const CHUNK_BYTES: usize = 1 << 18;

/// [`encode_rgb8_png`], with each row's bytes written into the buffer by
/// `fill_row(y, row)`: the image is compressed as its rows are made, so
/// writing it takes a row's memory and a chunk's, not a copy of the image
/// (192 MiB at 8192 x 8192) and its compressed form, which the `png`
/// crate's whole-image `write_image_data` would both hold.
pub fn encode_rgb8_png_by_rows(
    writer: impl Write,
    width: u32,
    height: u32,
    mut fill_row: impl FnMut(usize, &mut [u8]),
) -> Result<(), String> {
    let file_failure = OnceCell::new();
    let fail = |e: png::EncodingError| {
        // The file's own failure (a full disk), said as such: as the
        // writer saw it, since the png crate passes a failed write of its
        // compressed stream on as a new error that keeps only the text.
        if let Some(problem) = file_failure.get() {
            return String::clone(problem);
        }
        match e {
            png::EncodingError::IoError(e) => crate::os_errors::problem(&e),
            e => format!("cannot encode the image: {e}"),
        }
    };
    let writer = FirstFailure {
        inner: writer,
        failure: &file_failure,
    };
    let mut encoder = png::Encoder::new(writer, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Balanced);
    encoder.set_filter(png::Filter::Adaptive);
    let mut png = encoder.write_header().map_err(fail)?;
    let mut stream = png.stream_writer_with_size(CHUNK_BYTES).map_err(fail)?;
    let mut row = vec![0; 3 * width as usize];
    for y in 0..height as usize {
        fill_row(y, &mut row);
        stream.write_all(&row).map_err(|e| fail(e.into()))?;
    }
    stream.finish().map_err(fail)?;
    png.finish().map_err(fail)
}

/// A writer that remembers, in the course's words, the first error its
/// inner writer returned. The png crate turns a failed write inside its
/// compressed stream into an `io::Error` of kind `Other` holding only the
/// text, "No space left on device (os error 28)", so that a full disk
/// would otherwise be named in the system's words.
struct FirstFailure<'a, W> {
    inner: W,
    failure: &'a OnceCell<String>,
}

impl<W: Write> FirstFailure<'_, W> {
    fn noted<T>(&self, result: io::Result<T>) -> io::Result<T> {
        result.inspect_err(|e| {
            // Only the first: a later one may be a consequence of it.
            let _ = self.failure.set(crate::os_errors::problem(e));
        })
    }
}

impl<W: Write> Write for FirstFailure<'_, W> {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        let result = self.inner.write(bytes);
        self.noted(result)
    }

    fn flush(&mut self) -> io::Result<()> {
        let result = self.inner.flush();
        self.noted(result)
    }
}

fn decoder(path: &Path, max_bytes: usize) -> Result<png::Decoder<BufReader<File>>, String> {
    let file =
        crate::input_file::open_for_reading(path).map_err(|e| crate::os_errors::problem(&e))?;
    let limits = png::Limits { bytes: max_bytes };
    let mut decoder = png::Decoder::new_with_limits(BufReader::new(file), limits);
    decoder.set_transformations(png::Transformations::normalize_to_color8());
    Ok(decoder)
}

/// The width and height in the header of the PNG at `path`, read without
/// decoding its pixels (so a size limit can be checked first).
pub fn png_size(path: &Path) -> Result<(u32, u32), String> {
    let mut decoder = decoder(path, usize::MAX)?;
    let info = decoder
        .read_header_info()
        .map_err(|e| super::read_errors::png_problem(path, e))?;
    Ok((info.width, info.height))
}

/// Decodes the PNG at `path` to 8-bit RGB, three bytes a pixel, refusing
/// to allocate more than `max_bytes` while decoding. Grey is repeated into
/// all three channels; alpha is dropped.
pub fn decode_rgb8_png(path: &Path, max_bytes: usize) -> Result<(u32, u32, Vec<u8>), String> {
    let problem = |e| super::read_errors::png_problem(path, e);
    let mut reader = decoder(path, max_bytes)?.read_info().map_err(problem)?;
    let size = reader
        .output_buffer_size()
        .ok_or("the image is too large to decode")?;
    if size > max_bytes {
        return Err(format!(
            "decoding it would take {size} bytes, more than the limit of {max_bytes}"
        ));
    }
    let refused = |refused: crate::memory::Refused| {
        crate::memory::refusal("its decoded texels", refused.bytes)
    };
    let mut buffer = crate::memory::try_filled(size, 0u8).map_err(refused)?;
    let frame = reader.next_frame(&mut buffer).map_err(problem)?;
    buffer.truncate(frame.buffer_size());
    let rgb = match frame.color_type {
        png::ColorType::Rgb => buffer,
        png::ColorType::Rgba => {
            // In place: pixel i moves from byte 4i to byte 3i, never ahead
            // of what is still to be read.
            let pixels = buffer.len() / 4;
            for i in 0..pixels {
                buffer.copy_within(4 * i..4 * i + 3, 3 * i);
            }
            buffer.truncate(3 * pixels);
            buffer
        }
        png::ColorType::Grayscale | png::ColorType::GrayscaleAlpha => {
            let step = if frame.color_type == png::ColorType::Grayscale {
                1
            } else {
                2
            };
            let mut rgb =
                crate::memory::try_filled(3 * (buffer.len() / step), 0u8).map_err(refused)?;
            for (out, grey) in rgb.chunks_exact_mut(3).zip(buffer.iter().step_by(step)) {
                out.fill(*grey);
            }
            rgb
        }
        png::ColorType::Indexed => {
            return Err("the palette was not expanded".into());
        }
    };
    Ok((frame.width, frame.height, rgb))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_png(path: &Path, color: png::ColorType, depth: png::BitDepth, data: &[u8]) {
        let mut encoder = png::Encoder::new(File::create(path).unwrap(), 2, 1);
        encoder.set_color(color);
        encoder.set_depth(depth);
        if color == png::ColorType::Indexed {
            encoder.set_palette(vec![0, 0, 0, 10, 200, 30]);
        }
        encoder
            .write_header()
            .unwrap()
            .write_image_data(data)
            .unwrap();
    }

    #[test]
    fn every_layout_decodes_to_the_same_rgb_bytes() {
        let dir = std::env::temp_dir().join(format!("drt-png-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.png");
        use png::{BitDepth::*, ColorType::*};
        let cases: [(png::ColorType, png::BitDepth, Vec<u8>, [u8; 6]); 5] = [
            (
                Rgb,
                Eight,
                vec![10, 200, 30, 1, 2, 3],
                [10, 200, 30, 1, 2, 3],
            ),
            (
                Rgba,
                Eight,
                vec![10, 200, 30, 0, 1, 2, 3, 255],
                [10, 200, 30, 1, 2, 3],
            ),
            (Grayscale, Eight, vec![7, 250], [7, 7, 7, 250, 250, 250]),
            (
                GrayscaleAlpha,
                Eight,
                vec![7, 0, 250, 9],
                [7, 7, 7, 250, 250, 250],
            ),
            // 16 bits keep their high byte; a palette is expanded.
            (
                Rgb,
                Sixteen,
                vec![10, 99, 200, 0, 30, 1, 1, 0, 2, 0, 3, 0],
                [10, 200, 30, 1, 2, 3],
            ),
        ];
        for (color, depth, data, expected) in cases {
            write_png(&path, color, depth, &data);
            assert_eq!(png_size(&path).unwrap(), (2, 1));
            let (width, height, rgb) = decode_rgb8_png(&path, 1 << 20).unwrap();
            assert_eq!((width, height), (2, 1));
            assert_eq!(rgb, expected, "{color:?} {depth:?}");
        }
        write_png(&path, Indexed, Eight, &[1, 0]);
        assert_eq!(
            decode_rgb8_png(&path, 1 << 20).unwrap().2,
            [10, 200, 30, 0, 0, 0]
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Accepts `room` bytes, then fails as a full disk does.
    struct FullDisk {
        room: usize,
    }

    impl Write for FullDisk {
        fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
            if self.room == 0 {
                return Err(io::Error::from(io::ErrorKind::StorageFull));
            }
            let taken = bytes.len().min(self.room);
            self.room -= taken;
            Ok(taken)
        }

        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_full_disk_is_named_wherever_the_encoder_meets_it() {
        // Noise does not compress, so the image data fills the disk, inside
        // the png crate's compressed stream, as well as its header does.
        let (width, height) = (64, 64);
        let mut state = 1u32;
        let noise: Vec<u8> = (0..3 * width * height)
            .map(|_| {
                state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (state >> 24) as u8
            })
            .collect();
        for room in [0, 40, 5000] {
            let message = encode_rgb8_png(FullDisk { room }, width, height, &noise).unwrap_err();
            assert_eq!(message, "the disk is full", "with room for {room} bytes");
        }
    }

    #[test]
    fn decoding_stops_at_the_byte_limit() {
        let dir = std::env::temp_dir().join(format!("drt-png-limit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.png");
        let (width, height) = (256, 256);
        let mut bytes = Vec::new();
        encode_rgb8_png(&mut bytes, width, height, &vec![9; 3 * 256 * 256]).unwrap();
        std::fs::write(&path, bytes).unwrap();
        // The whole image needs 192 KiB; with a 64 KiB limit it is refused.
        let message = decode_rgb8_png(&path, 64 * 1024).unwrap_err();
        assert!(message.to_lowercase().contains("limit"), "{message}");
        assert_eq!(
            decode_rgb8_png(&path, 1 << 20).unwrap().2.len(),
            3 * 256 * 256
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
