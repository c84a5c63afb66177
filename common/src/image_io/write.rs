//! Writing linear images as PNG or EXR, atomically, and reading them back.

use super::srgb::{linear_to_srgb8, srgb8_pixels_to_linear};
use crate::math::Vec3A;
use crate::printable::shortened_path;
use std::fs;
use std::io::{BufWriter, Cursor, Seek, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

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
            // `.png` alone is a hidden file's name with no extension.
            _ if path
                .file_name()
                .and_then(|name| name.to_str())
                .is_some_and(|name| {
                    [".png", ".exr"].contains(&name.to_ascii_lowercase().as_str())
                }) =>
            {
                Err(format!(
                    "cannot tell the image format of {}: that is an extension with no name \
                     before it; name the file, as in out.png",
                    shortened_path(path)
                ))
            }
            _ => Err(format!(
                "cannot tell the image format of {}: an image's name must end in .png or .exr",
                shortened_path(path)
            )),
        }
    }
}

/// Numbers the temporary files of one process, so that two threads writing
/// the same path at once (two tests in one binary, say) each fill their own.
static NEXT_TEMPORARY: AtomicU64 = AtomicU64::new(0);

/// A fresh temporary path beside `path`, for a file to be renamed over it:
/// in the same folder, since only a rename within one file system is
/// atomic. Its name does not depend on `path`'s, which may be as long as
/// the file system allows (255 bytes), and is at most 47 bytes long.
fn temporary_beside(path: &Path) -> Result<PathBuf, String> {
    if path.file_name().is_none() {
        return Err(format!("{} is not a file name", shortened_path(path)));
    }
    let number = NEXT_TEMPORARY.fetch_add(1, Ordering::Relaxed);
    Ok(path.with_file_name(format!(".unfinished-{}-{number}.tmp", std::process::id())))
}

/// The folder `path` lies in: its parent, or `.` for a bare file name
/// (whose parent is the empty path).
pub fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(folder) if !folder.as_os_str().is_empty() => folder,
        _ => Path::new("."),
    }
}

/// Checks that `path` can be written, without touching it: the file
/// system accepts its name, and the folder lets this process create the
/// temporary file [`write_linear_image`] would write first. So a render
/// that could not save its image is refused before it starts.
pub fn check_can_write(path: &Path) -> Result<(), String> {
    let fail = |e: std::io::Error| {
        format!(
            "cannot write {}: {}",
            shortened_path(path),
            crate::os_errors::problem(&e)
        )
    };
    // `stat` of a name the file system cannot hold fails with "File name
    // too long" rather than "not found".
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(fail(e)),
        _ => {}
    }
    let temporary = temporary_beside(path)?;
    let _listed = super::temporary::list(&temporary);
    fs::File::create_new(&temporary).map_err(|e| {
        // A folder that exists but makes no new files, as /proc and /sys
        // do, answers "not found", which would read as if `path` or its
        // folder were missing.
        let folder = folder_of(&temporary);
        if e.kind() == std::io::ErrorKind::NotFound && folder.is_dir() {
            format!(
                "cannot write {}: the folder {} does not let new files be made in it",
                shortened_path(path),
                shortened_path(folder)
            )
        } else {
            fail(e)
        }
    })?;
    fs::remove_file(&temporary).map_err(fail)
}

/// A file written in full to a temporary beside its target, not yet
/// renamed over it: the first of the two steps of an atomic write. Dropped
/// without [`Unfinished::finish`], it removes its temporary, so that a
/// write abandoned for any reason leaves nothing behind.
struct Unfinished {
    temporary: PathBuf,
    target: PathBuf,
    renamed: bool,
    // Until it is renamed or removed, a signal removes it (`temporary.rs`).
    _listed: super::temporary::Listed,
}

impl Unfinished {
    /// Fills a fresh temporary beside `path` through `write`, and flushes it.
    fn write(
        path: &Path,
        write: impl FnOnce(&mut BufWriter<fs::File>) -> Result<(), String>,
    ) -> Result<Self, String> {
        let temporary = temporary_beside(path)?;
        let unfinished = Self {
            _listed: super::temporary::list(&temporary),
            temporary,
            target: path.to_path_buf(),
            renamed: false,
        };
        // `create_new`: a name this process has not used, in a folder another
        // process may share, is still refused rather than overwritten.
        fs::File::create_new(&unfinished.temporary)
            .map_err(|e| crate::os_errors::problem(&e))
            .and_then(|file| {
                let mut writer = BufWriter::new(file);
                write(&mut writer)?;
                writer.flush().map_err(|e| crate::os_errors::problem(&e))
            })
            // A full disk fails part-way: dropping `unfinished` removes the
            // part of the image it left behind.
            .map_err(|e| format!("cannot write {}: {e}", shortened_path(path)))?;
        Ok(unfinished)
    }

    /// The second step: renames the temporary over the target.
    fn finish(mut self) -> Result<(), String> {
        fs::rename(&self.temporary, &self.target).map_err(|e| {
            format!(
                "cannot rename {} to {}: {}",
                shortened_path(&self.temporary),
                shortened_path(&self.target),
                crate::os_errors::problem(&e)
            )
        })?;
        self.renamed = true;
        Ok(())
    }
}

impl Drop for Unfinished {
    fn drop(&mut self) {
        if !self.renamed {
            let _ = fs::remove_file(&self.temporary);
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
    Unfinished::write(path, write)?.finish()
}

/// Writes `bytes` to `path` through a temporary file in the same folder and
/// a rename, so `path` holds either its old contents or all of the new ones.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    write_atomically_with(path, |writer| {
        writer
            .write_all(bytes)
            .map_err(|e| crate::os_errors::problem(&e))
    })
}

/// Encodes a linear RGB image (row-major, top row first) in `format` into
/// `writer`. Neither format makes a flat copy of the image: the EXR is
/// written straight from `pixels` by the exr crate, and the PNG is
/// converted to sRGB a row at a time as it is compressed, so a render's
/// largest images cost no more memory to write than they hold.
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
            let row_pixels = width as usize;
            super::png::encode_rgb8_png_by_rows(writer, width, height, |y, row| {
                let pixels = &pixels[y * row_pixels..(y + 1) * row_pixels];
                for (bytes, pixel) in row.chunks_exact_mut(3).zip(pixels) {
                    bytes.copy_from_slice(&pixel.to_array().map(linear_to_srgb8));
                }
            })
        }
        ImageFormat::Exr => {
            use exr::prelude::{Encoding, Image, LineOrder, SpecificChannels, WritableImage};
            let row = width as usize;
            let channels = SpecificChannels::rgb(|position: exr::math::Vec2<usize>| {
                let pixel = pixels[position.y() * row + position.x()];
                (pixel.x, pixel.y, pixel.z)
            });
            // exr's fast default leaves the line order unspecified, so that
            // its threads write each compressed block as it is done: the
            // blocks' order, and the offset table, then depend on timing and
            // the thread count. In increasing order the file's bytes depend
            // on the pixels alone.
            let encoding = Encoding {
                line_order: LineOrder::Increasing,
                ..Encoding::FAST_LOSSLESS
            };
            Image::from_encoded_channels((width as usize, height as usize), encoding, channels)
                .write()
                .to_buffered(writer)
                .map_err(|e| match e {
                    // The file's own failure (a full disk), said as such.
                    exr::error::Error::Io(e) => crate::os_errors::problem(&e),
                    e => format!("cannot encode the image: {e}"),
                })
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
    write_linear_images(width, height, &[(path, pixels)])
}

/// Writes several linear RGB images of one size (a render and its
/// variance), each as [`write_linear_image`] does, and all or none of them:
/// every image is written in full to its temporary file before any is
/// renamed over its target. So an image whose write fails (a full disk, a
/// folder removed during the render) leaves none of the others behind: a
/// `--variance` that cannot be written leaves no `-o` image either. Only a
/// rename can still fail after another succeeded. Each renames within its
/// own target's folder, which fails only if that folder or target changed
/// since its temporary was written (the target became a folder, say).
pub fn write_linear_images(
    width: u32,
    height: u32,
    images: &[(&Path, &[Vec3A])],
) -> Result<(), String> {
    let formats = images
        .iter()
        .map(|(path, _)| ImageFormat::from_path(path))
        .collect::<Result<Vec<_>, _>>()?;
    let mut written = Vec::with_capacity(images.len());
    for (&(path, pixels), format) in images.iter().zip(formats) {
        // On an error the images written so far are dropped, which
        // removes their temporaries.
        written.push(Unfinished::write(path, |writer| {
            encode_into(writer, width, height, pixels, format)
        })?);
    }
    written.into_iter().try_for_each(Unfinished::finish)
}

/// The most pixels [`read_linear_image`] accepts: the largest image a
/// render may write (8192 × 8192), so a corrupt or hostile header cannot
/// make it allocate without bound.
pub const MAX_READ_PIXELS: u64 = 8192 * 8192;

/// Reads a PNG (decoded from sRGB) or EXR (linear) image as linear RGB.
pub fn read_linear_image(path: &Path) -> Result<(u32, u32, Vec<Vec3A>), String> {
    let format = ImageFormat::from_path(path)?;
    let fail = |e: String| format!("cannot read {}: {e}", shortened_path(path));
    let too_large = |width: u64, height: u64| {
        (width * height > MAX_READ_PIXELS).then(|| {
            fail(format!(
                "its {width}x{height} pixels are more than the limit of {MAX_READ_PIXELS} \
                 (8192x8192)"
            ))
        })
    };
    // Neither format can be read from a pipe, which gives its bytes once: a
    // PNG is opened twice, for its size and then for its pixels (the second
    // read would find it "cut short"), and an EXR is read by seeking.
    if crate::input_file::is_named_pipe(path) {
        let why = match format {
            ImageFormat::Png => {
                "a PNG image to read must be a file (it is read twice, its size first)"
            }
            ImageFormat::Exr => "an EXR image must be a file",
        };
        return Err(fail(format!("it is a pipe; {why}")));
    }
    if crate::input_file::is_device(path) {
        return Err(fail("it is a device, not a file".into()));
    }
    match format {
        ImageFormat::Png => {
            let (width, height) = super::png::png_size(path).map_err(fail)?;
            if let Some(message) = too_large(width.into(), height.into()) {
                return Err(message);
            }
            let max_bytes = 3 * MAX_READ_PIXELS as usize + (1 << 20);
            let (width, height, rgb) =
                super::png::decode_rgb8_png(path, max_bytes).map_err(fail)?;
            Ok((width, height, srgb8_pixels_to_linear(&rgb)))
        }
        ImageFormat::Exr => {
            use exr::prelude::{ReadChannels, ReadLayers, read};
            // Opened without waiting, as every input is (`input_file`).
            let open = || {
                crate::input_file::open_for_reading(path)
                    .map(std::io::BufReader::new)
                    .map_err(|e| fail(crate::os_errors::problem(&e)))
            };
            // The header first: its size bounds what the pixels will take.
            let problem = |e| fail(super::read_errors::exr_problem(path, e));
            let meta = exr::meta::MetaData::read_from_buffered(open()?, false).map_err(problem)?;
            let header = meta
                .headers
                .first()
                .ok_or_else(|| fail("no layer".into()))?;
            let size = header.layer_size;
            if let Some(message) = too_large(size.width() as u64, size.height() as u64) {
                return Err(message);
            }
            let image = read()
                .no_deep_data()
                .largest_resolution_level()
                .rgba_channels(
                    |resolution, _| {
                        let (width, height) = (resolution.width(), resolution.height());
                        (width, vec![Vec3A::ZERO; width * height])
                    },
                    |(width, pixels): &mut (usize, Vec<Vec3A>),
                     position: exr::math::Vec2<usize>,
                     (r, g, b, _): (f32, f32, f32, f32)| {
                        pixels[position.y() * *width + position.x()] = Vec3A::new(r, g, b);
                    },
                )
                .first_valid_layer()
                .all_attributes()
                .from_buffered(open()?)
                .map_err(problem)?;
            let size = image.layer_data.size;
            let (_, pixels) = image.layer_data.channel_data.pixels;
            Ok((size.width() as u32, size.height() as u32, pixels))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn an_image_that_is_a_named_pipe_is_refused_without_waiting() {
        // EXR is read by seeking, PNG twice (its size, then its pixels):
        // neither can be read from a pipe, which gives its bytes once.
        for name in ["nobody-writes.exr", "nobody-writes.png"] {
            let (dir, fifo) = crate::input_file::test_support::fresh_pipe("image-fifo", name);
            // On a thread, so that a regression fails instead of hanging.
            let (sender, receiver) = std::sync::mpsc::channel();
            let path = fifo.clone();
            std::thread::spawn(move || sender.send(read_linear_image(&path).map(|_| ())));
            let result = receiver.recv_timeout(std::time::Duration::from_secs(10));
            let _ = std::fs::remove_dir_all(&dir);
            let message = result
                .expect("read_linear_image waited on the pipe")
                .unwrap_err();
            assert!(message.contains("it is a pipe"), "{name}: {message}");
        }
    }

    #[test]
    fn threads_writing_one_path_at_once_each_succeed() {
        // Two tests of one binary once wrote the same failure image at the
        // same time: with one temporary name per process, one thread's
        // rename took the other's file, which then failed to rename.
        let dir = std::env::temp_dir().join(format!("drt-atomic-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("shared.png");
        std::thread::scope(|scope| {
            for thread in 0..4u8 {
                let path = &path;
                scope.spawn(move || {
                    for _ in 0..200 {
                        write_atomically(path, &[thread; 64]).unwrap();
                    }
                });
            }
        });
        let bytes = fs::read(&path).unwrap();
        assert!(bytes.len() == 64 && bytes.iter().all(|&b| b == bytes[0]));
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            1,
            "a temporary was left behind"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    /// The same pixels give the same EXR bytes whatever the thread count:
    /// encoded on 1 thread and, ten times, on 4, for an image of many
    /// blocks. (With exr's unspecified line order the blocks were written
    /// in the order the threads finished them.)
    #[test]
    fn exr_bytes_do_not_depend_on_the_thread_count() {
        let (width, height) = (256, 256);
        let pixels: Vec<Vec3A> = (0..width * height)
            .map(|i| Vec3A::new((i % 251) as f32, (i % 13) as f32 * 0.5, (i / 7 % 97) as f32))
            .collect();
        let encode_on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| encode_linear_image(width, height, &pixels, ImageFormat::Exr).unwrap())
        };
        let one_thread = encode_on(1);
        for attempt in 0..10 {
            assert!(
                encode_on(4) == one_thread,
                "attempt {attempt}: the bytes differ"
            );
        }
    }

    #[test]
    fn images_written_together_are_all_written_or_none() {
        let dir = std::env::temp_dir().join(format!("drt-together-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        let (image, variance) = (dir.join("image.png"), dir.join("variance.exr"));
        let pixels = [Vec3A::splat(0.5); 2];
        let listing = || {
            let mut names: Vec<String> = fs::read_dir(&dir)
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            names.sort();
            names
        };
        // The second image fails, once as it is encoded (its pixels do not
        // fill the size) and once as its file is made (no such folder): the
        // first, written in full by then, is not renamed into place.
        let missing_folder = dir.join("gone").join("variance.exr");
        for (second, second_pixels) in [(&variance, &pixels[..1]), (&missing_folder, &pixels[..])] {
            let error = write_linear_images(2, 1, &[(&image, &pixels), (second, second_pixels)])
                .unwrap_err();
            assert!(error.starts_with("cannot write "), "{error}");
            assert!(listing().is_empty(), "left behind: {:?}", listing());
        }
        // An image already there keeps its old contents.
        fs::write(&image, b"old").unwrap();
        write_linear_images(2, 1, &[(&image, &pixels), (&variance, &pixels[..1])]).unwrap_err();
        assert_eq!(fs::read(&image).unwrap(), b"old");
        assert_eq!(listing(), ["image.png"]);
        // Both succeed together.
        write_linear_images(2, 1, &[(&image, &pixels), (&variance, &pixels)]).unwrap();
        assert_eq!(listing(), ["image.png", "variance.exr"]);
        assert_eq!(read_linear_image(&variance).unwrap().2, pixels);
        fs::remove_dir_all(&dir).unwrap();
    }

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
    fn the_longest_legal_name_is_written_and_a_longer_one_refused_before() {
        let dir = std::env::temp_dir().join(format!("drt-long-name-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        // 255 bytes, the most most file systems (ext4, tmpfs, XFS, btrfs)
        // allow; the temporary file once prefixed it with `.` and suffixed
        // `.PID.N.tmp`, which no file system accepted.
        let longest = dir.join(format!("{}.png", "a".repeat(251)));
        assert_eq!(check_can_write(&longest), Ok(()));
        write_linear_image(&longest, 1, 1, &[Vec3A::ONE]).unwrap();
        assert_eq!(read_linear_image(&longest).unwrap().2, [Vec3A::ONE]);
        let too_long = dir.join(format!("{}.png", "a".repeat(252)));
        let error = check_can_write(&too_long).unwrap_err();
        // The name is echoed cut, as the scene loader cuts names.
        assert!(
            error.starts_with(&format!(
                "cannot write {}/{}...: ",
                shortened_path(&dir),
                "a".repeat(60)
            )),
            "{error}"
        );
        assert!(error.len() < 200, "{error}");
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            1,
            "a file was left behind"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    #[cfg(unix)]
    fn a_folder_that_refuses_new_files_is_found_before_writing() {
        use std::os::unix::fs::PermissionsExt;
        let dir = std::env::temp_dir().join(format!("drt-read-only-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        fs::set_permissions(&dir, fs::Permissions::from_mode(0o555)).unwrap();
        let result = check_can_write(&dir.join("out.png"));
        // Root may write anywhere: then the check rightly passes.
        let root = fs::File::create_new(dir.join("probe")).is_ok();
        fs::set_permissions(&dir, fs::Permissions::from_mode(0o755)).unwrap();
        if root {
            assert_eq!(result, Ok(()));
        } else {
            let error = result.unwrap_err();
            assert!(error.contains("ermission denied"), "{error}");
        }
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn unknown_extensions_are_refused() {
        let message = ImageFormat::from_path(Path::new("out.jpg")).unwrap_err();
        assert!(message.contains(".png or .exr"));
        // The same check serves the images `compare` reads: not "the output".
        assert!(!message.contains("output"), "{message}");
    }
}
