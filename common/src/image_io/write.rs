//! Writing linear images as PNG or EXR, atomically, and reading them back.

use super::srgb::linear_to_srgb8;
use crate::math::Vec3A;
use std::fs;
use std::io::{BufWriter, Cursor, Seek, Write};
use std::path::{Path, PathBuf};

/// The output formats, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// 8-bit sRGB PNG (`.png`).
    Png,
    /// 32-bit float linear OpenEXR (`.exr`).
    Exr,
}

impl ImageFormat {
    /// The format for `path`'s extension, or an error saying what is allowed.
    pub fn from_path(path: &Path) -> Result<Self, String> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("png") => Ok(Self::Png),
            Some("exr") => Ok(Self::Exr),
            _ => Err(format!(
                "cannot tell the image format of {}: the output must end in .png or .exr",
                path.display()
            )),
        }
    }
}

/// Writes `path` through `write`, which fills a temporary file in the same
/// folder that is then renamed over `path`, so `path` holds either its old
/// contents or all of the new ones.
fn write_atomically_with(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<fs::File>) -> Result<(), String>,
) -> Result<(), String> {
    let name = path
        .file_name()
        .ok_or_else(|| format!("{} is not a file name", path.display()))?;
    let mut temporary_name = std::ffi::OsString::from(".");
    temporary_name.push(name);
    temporary_name.push(format!(".{}.tmp", std::process::id()));
    let temporary: PathBuf = path.with_file_name(temporary_name);
    let written = fs::File::create(&temporary)
        .map_err(|e| e.to_string())
        .and_then(|file| {
            let mut writer = BufWriter::new(file);
            write(&mut writer)?;
            writer.flush().map_err(|e| e.to_string())
        });
    if let Err(e) = written {
        // A full disk fails part-way, leaving part of the image behind.
        let _ = fs::remove_file(&temporary);
        return Err(format!("cannot write {}: {e}", path.display()));
    }
    fs::rename(&temporary, path).map_err(|e| {
        let _ = fs::remove_file(&temporary);
        format!(
            "cannot rename {} to {}: {e}",
            temporary.display(),
            path.display()
        )
    })
}

/// Writes `bytes` to `path` through a temporary file in the same folder and
/// a rename, so `path` holds either its old contents or all of the new ones.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    write_atomically_with(path, |writer| {
        writer.write_all(bytes).map_err(|e| e.to_string())
    })
}

/// Encodes a linear RGB image (row-major, top row first) in `format` into
/// `writer`. The EXR is written straight from `pixels` by the exr crate,
/// without the flat copy of the image that the image crate needs, so a
/// render's largest images cost no more memory to write than they hold.
fn encode_into<W: Write + Seek>(
    writer: &mut W,
    width: u32,
    height: u32,
    pixels: &[Vec3A],
    format: ImageFormat,
) -> Result<(), String> {
    if pixels.len() as u64 != u64::from(width) * u64::from(height) {
        return Err("pixel count does not match the size".into());
    }
    match format {
        ImageFormat::Png => {
            let data = pixels
                .iter()
                .flat_map(|p| p.to_array().map(linear_to_srgb8))
                .collect();
            let image = image::RgbImage::from_raw(width, height, data)
                .ok_or("pixel count does not match the size")?;
            image
                .write_to(writer, image::ImageFormat::Png)
                .map_err(|e| format!("cannot encode the image: {e}"))
        }
        ImageFormat::Exr => {
            use exr::prelude::{Image, SpecificChannels, WritableImage};
            let row = width as usize;
            let channels = SpecificChannels::rgb(|position: exr::math::Vec2<usize>| {
                let pixel = pixels[position.y() * row + position.x()];
                (pixel.x, pixel.y, pixel.z)
            });
            Image::from_channels((width as usize, height as usize), channels)
                .write()
                .to_buffered(writer)
                .map_err(|e| format!("cannot encode the image: {e}"))
        }
    }
}

/// Encodes a linear RGB image (row-major, top row first) in `format`.
pub fn encode_linear_image(
    width: u32,
    height: u32,
    pixels: &[Vec3A],
    format: ImageFormat,
) -> Result<Vec<u8>, String> {
    let mut bytes = Cursor::new(Vec::new());
    encode_into(&mut bytes, width, height, pixels, format)?;
    Ok(bytes.into_inner())
}

/// Writes a linear RGB image to `path` (PNG or EXR by extension),
/// atomically, encoding it straight into the file.
pub fn write_linear_image(
    path: &Path,
    width: u32,
    height: u32,
    pixels: &[Vec3A],
) -> Result<(), String> {
    let format = ImageFormat::from_path(path)?;
    write_atomically_with(path, |writer| {
        encode_into(writer, width, height, pixels, format)
    })
}

/// Reads a PNG (decoded from sRGB) or EXR (linear) image as linear RGB.
pub fn read_linear_image(path: &Path) -> Result<(u32, u32, Vec<Vec3A>), String> {
    let format = ImageFormat::from_path(path)?;
    let fail = |e: image::ImageError| format!("cannot read {}: {e}", path.display());
    let mut reader = image::ImageReader::open(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut limits = image::Limits::default();
    limits.max_alloc = Some(2 * 1024 * 1024 * 1024);
    reader.limits(limits);
    let decoded = reader
        .with_guessed_format()
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let decoded = decoded.decode().map_err(fail)?;
    let (width, height) = (decoded.width(), decoded.height());
    let pixels = match format {
        ImageFormat::Png => decoded
            .into_rgb8()
            .pixels()
            .map(|p| Vec3A::from_array(p.0.map(super::srgb_to_linear)))
            .collect(),
        ImageFormat::Exr => decoded
            .into_rgb32f()
            .pixels()
            .map(|p| Vec3A::from_array(p.0))
            .collect(),
    };
    Ok((width, height, pixels))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_round_trips_exactly_and_png_to_8_bits() {
        let dir = std::env::temp_dir().join(format!("drt-image-io-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let pixels = vec![Vec3A::new(0.0, 0.5, 2.0), Vec3A::new(1e-3, 0.25, 1.0)];
        let exr = dir.join("t.exr");
        write_linear_image(&exr, 2, 1, &pixels).unwrap();
        let (w, h, back) = read_linear_image(&exr).unwrap();
        assert_eq!((w, h), (2, 1));
        assert_eq!(back, pixels);
        let png = dir.join("t.png");
        write_linear_image(&png, 2, 1, &pixels).unwrap();
        let (_, _, back) = read_linear_image(&png).unwrap();
        assert!((back[0].y - 0.5).abs() < 0.01 && back[0].z == 1.0);
        // No temporary file is left behind.
        let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).collect();
        assert_eq!(leftovers.len(), 2);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn unknown_extensions_are_refused() {
        let message = ImageFormat::from_path(Path::new("out.jpg")).unwrap_err();
        assert!(message.contains(".png or .exr"));
    }
}
