//! 8-bit RGB PNG files, through the `png` crate (chapter 1).
//!
//! Renders are written as 8-bit sRGB RGB; textures and stored snapshots are
//! read back as 8-bit RGB whatever the file's own layout (grey, palette,
//! alpha, 16 bits), which the decoder's `normalize_to_color8` transformation
//! and a last step here bring to three bytes a pixel. The `png` crate is the
//! codec the `image` crate itself uses; calling it directly spares a first
//! build the rest of `image` (its colour management and pixel-format
//! layers), which the course never needs.

use std::fs::File;
use std::io::{BufReader, Write};
use std::path::Path;

/// Encodes `rgb` (three sRGB bytes a pixel, row-major, top row first) as a
/// PNG into `writer`, with the settings the `image` crate uses by default
/// (balanced compression, adaptive filtering), so files keep their bytes.
pub fn encode_rgb8_png(
    writer: impl Write,
    width: u32,
    height: u32,
    rgb: &[u8],
) -> Result<(), String> {
    if rgb.len() as u64 != 3 * u64::from(width) * u64::from(height) {
        return Err("pixel count does not match the size".into());
    }
    let fail = |e: png::EncodingError| format!("cannot encode the image: {e}");
    let mut encoder = png::Encoder::new(writer, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Balanced);
    encoder.set_filter(png::Filter::Adaptive);
    let mut png = encoder.write_header().map_err(fail)?;
    png.write_image_data(rgb).map_err(fail)?;
    png.finish().map_err(fail)
}

fn decoder(path: &Path, max_bytes: usize) -> Result<png::Decoder<BufReader<File>>, String> {
    let file = crate::input_file::open_for_reading(path).map_err(|e| e.to_string())?;
    let limits = png::Limits { bytes: max_bytes };
    let mut decoder = png::Decoder::new_with_limits(BufReader::new(file), limits);
    decoder.set_transformations(png::Transformations::normalize_to_color8());
    Ok(decoder)
}

/// The width and height in the header of the PNG at `path`, read without
/// decoding its pixels (so a size limit can be checked first).
pub fn png_size(path: &Path) -> Result<(u32, u32), String> {
    let mut decoder = decoder(path, usize::MAX)?;
    let info = decoder.read_header_info().map_err(|e| e.to_string())?;
    Ok((info.width, info.height))
}

/// Decodes the PNG at `path` to 8-bit RGB, three bytes a pixel, refusing
/// to allocate more than `max_bytes` while decoding. Grey is repeated into
/// all three channels; alpha is dropped.
pub fn decode_rgb8_png(path: &Path, max_bytes: usize) -> Result<(u32, u32, Vec<u8>), String> {
    let mut reader = decoder(path, max_bytes)?
        .read_info()
        .map_err(|e| e.to_string())?;
    let size = reader
        .output_buffer_size()
        .ok_or("the image is too large to decode")?;
    if size > max_bytes {
        return Err(format!(
            "decoding it would take {size} bytes, more than the limit of {max_bytes}"
        ));
    }
    let mut buffer = vec![0; size];
    let frame = reader.next_frame(&mut buffer).map_err(|e| e.to_string())?;
    buffer.truncate(frame.buffer_size());
    let rgb = match frame.color_type {
        png::ColorType::Rgb => buffer,
        png::ColorType::Rgba => buffer
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect(),
        png::ColorType::Grayscale => buffer.iter().flat_map(|&g| [g, g, g]).collect(),
        png::ColorType::GrayscaleAlpha => buffer.chunks_exact(2).flat_map(|p| [p[0]; 3]).collect(),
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
