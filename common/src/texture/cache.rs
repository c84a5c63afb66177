//! Decoding texture files once, under a budget (chapter 1).
//!
//! A scene may name one image in many texture tables (to repeat it at
//! several frequencies, say). Decoding it once per table would multiply
//! its memory; a small but highly compressed PNG can decode to a gigabyte.
//! So the cache decodes each file once, shares the texels, and refuses a
//! scene whose distinct textures together exceed [`MAX_TEXTURE_TEXELS`],
//! checking each file's size from its header before decoding it.

use super::image_texture::{MAX_TEXTURE_SIZE, Texels, TextureLoadError};
use crate::image_io::png::{decode_rgb8_png, png_size};
use crate::printable::shortened_path;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The most texels, over all distinct texture files of a scene, decoded:
/// one 8192 × 8192 texture, or several smaller ones, 192 MiB of sRGB bytes.
pub const MAX_TEXTURE_TEXELS: u64 = 1 << 26;

/// Decoded texture files of one scene, by canonical path.
#[derive(Debug, Default)]
pub struct TextureCache {
    decoded: HashMap<PathBuf, Arc<Texels>>,
    texels: u64,
}

impl TextureCache {
    /// The texels of the 8-bit sRGB PNG at `path`, decoded on first use.
    pub fn load(&mut self, path: &Path) -> Result<Arc<Texels>, TextureLoadError> {
        let fail = |what: String| {
            TextureLoadError(format!(
                "cannot load texture {}: {what}",
                shortened_path(path)
            ))
        };
        if path.is_dir() {
            return Err(fail("it is a folder, not a PNG file".into()));
        }
        // A texture is opened twice, for its size and then for its texels,
        // and a pipe gives its bytes only once.
        if crate::input_file::is_named_pipe(path) {
            return Err(fail(
                "it is a named pipe, not a PNG file (a texture is read twice, so it must \
                 be a file)"
                    .into(),
            ));
        }
        if crate::input_file::is_device(path) {
            return Err(fail("it is a device, not a PNG file".into()));
        }
        let key = path
            .canonicalize()
            .map_err(|e| fail(crate::os_errors::problem(&e)))?;
        if let Some(texels) = self.decoded.get(&key) {
            return Ok(Arc::clone(texels));
        }
        // Texels are decoded as 8-bit sRGB: a float format such as EXR would
        // be clamped and wrongly gamma-decoded, so only PNG is accepted.
        let (width, height) = png_size(path).map_err(fail)?;
        if width == 0 || height == 0 {
            return Err(fail("the image is empty".into()));
        }
        if width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE {
            return Err(fail(format!(
                "it is {width}x{height} texels, more than the limit of \
                 {MAX_TEXTURE_SIZE}x{MAX_TEXTURE_SIZE}"
            )));
        }
        let count = u64::from(width) * u64::from(height);
        if self.texels + count > MAX_TEXTURE_TEXELS {
            return Err(fail(format!(
                "its {width}x{height} texels would bring the scene's textures to {} texels, \
                 more than the limit of {MAX_TEXTURE_TEXELS} (one 8192x8192 image)",
                self.texels + count
            )));
        }
        let (width, height, srgb) = decode_rgb8_png(path, 512 * 1024 * 1024).map_err(fail)?;
        let texels = Arc::new(Texels {
            width,
            height,
            srgb,
        });
        self.texels += count;
        self.decoded.insert(key, Arc::clone(&texels));
        Ok(texels)
    }

    /// The files decoded, canonical paths, sorted.
    pub fn files(&self) -> Vec<PathBuf> {
        let mut files: Vec<PathBuf> = self.decoded.keys().cloned().collect();
        files.sort();
        files
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(width: u32, height: u32) -> Vec<u8> {
        let rgb = [10, 200, 30].repeat((width * height) as usize);
        let mut bytes = Vec::new();
        crate::image_io::png::encode_rgb8_png(&mut bytes, width, height, &rgb).unwrap();
        bytes
    }

    #[test]
    fn a_file_named_twice_is_decoded_once_and_the_budget_counts_files() {
        let dir = std::env::temp_dir().join(format!("drt-texture-cache-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        std::fs::write(dir.join("a.png"), png(4, 2)).unwrap();
        let mut cache = TextureCache::default();
        let first = cache.load(&dir.join("a.png")).unwrap();
        // Another spelling of the same file shares the same texels.
        let second = cache.load(&dir.join("sub/../a.png")).unwrap();
        assert!(Arc::ptr_eq(&first, &second));
        assert_eq!(cache.texels, 8);
        assert_eq!(&first.srgb[..3], &[10, 200, 30]);

        // A file that would exceed the budget is refused before decoding.
        cache.texels = MAX_TEXTURE_TEXELS - 7;
        std::fs::write(dir.join("b.png"), png(4, 2)).unwrap();
        let error = cache.load(&dir.join("b.png")).unwrap_err().to_string();
        assert!(error.contains("more than the limit"), "{error}");
        let folder = cache.load(&dir).unwrap_err().to_string();
        assert!(folder.contains("is a folder"), "{folder}");
        let missing = cache.load(Path::new("no/such/texture.png")).unwrap_err();
        assert!(missing.0.contains("no/such/texture.png"), "{missing}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
