//! Renders as short text for insta snapshots, and failures a reader can
//! look at (chapter 1; every chapter's snapshot tests use them).
//!
//! A snapshot stores a hash of the render's exact 8-bit sRGB bytes, so any
//! visible change fails the test, next to what a reader needs to see what
//! changed: the size, the mean per channel and an 8x6 thumbnail of block
//! means. Storing 8-bit values rather than floats keeps it stable against
//! last-bit changes while still catching any visible one. The image itself
//! is kept beside the `.snap` file as a small PNG (64x48 is a few KB).
//!
//! When a snapshot changes, [`check_snapshot`] writes the new image, the
//! stored one and a false-colour difference under `target/`, and prints
//! their paths with a three-line summary before insta shows the (short)
//! text diff; `cargo insta review` still accepts or rejects the change.

use crate::film::Film;
use crate::image_io::png::{decode_rgb8_png, encode_rgb8_png};
use crate::image_io::{linear_to_srgb8, srgb8_pixels_to_linear};
use crate::math::Vec3A;
use crate::stats::false_colour_difference;
use std::fmt::Write;
use std::path::Path;

/// Columns and rows of the thumbnail in a snapshot's text.
const THUMBNAIL: (usize, usize) = (8, 6);

/// The render's exact 8-bit sRGB bytes, row by row, `rgb` per pixel.
fn srgb_bytes(film: &Film) -> Vec<u8> {
    film.pixels
        .iter()
        .flat_map(|p| p.to_array().map(linear_to_srgb8))
        .collect()
}

/// FNV-1a, 64 bits: a hash whose value is fixed by its definition, so a
/// stored snapshot stays valid across Rust versions (std's hasher is not
/// promised to).
fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ byte as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The hash line of a snapshot: it names the exact bytes.
fn hash_line(width: u32, height: u32, srgb: &[u8]) -> String {
    format!(
        "{width}x{height}, sRGB bytes fnv1a-64 {:016x}",
        fnv1a_64(srgb)
    )
}

/// The mean of linear pixels, per channel.
fn mean(pixels: &[Vec3A]) -> [f64; 3] {
    let sum = pixels.iter().fold([0.0f64; 3], |mut sum, p| {
        for (s, c) in sum.iter_mut().zip(p.to_array()) {
            *s += c as f64;
        }
        sum
    });
    sum.map(|s| s / pixels.len().max(1) as f64)
}

/// A render as snapshot text: the hash line, the mean linear colour, then
/// an 8x6 thumbnail, each cell the mean of its block of pixels in 8-bit
/// sRGB hex (`rrggbb`).
pub fn snapshot_text(film: &Film) -> String {
    let (width, height) = (film.width as usize, film.height as usize);
    let [r, g, b] = mean(&film.pixels);
    let mut text = format!(
        "{}\nmean linear rgb {r:.4} {g:.4} {b:.4}\nthumbnail {}x{} of block means, sRGB:\n",
        hash_line(film.width, film.height, &srgb_bytes(film)),
        THUMBNAIL.0,
        THUMBNAIL.1
    );
    // Block (column, row) covers pixels [column w / 8, (column + 1) w / 8)
    // across and likewise down (empty, and black, for images under 8x6).
    for row in 0..THUMBNAIL.1 {
        let rows = row * height / THUMBNAIL.1..(row + 1) * height / THUMBNAIL.1;
        for column in 0..THUMBNAIL.0 {
            let columns = column * width / THUMBNAIL.0..(column + 1) * width / THUMBNAIL.0;
            let block: Vec<Vec3A> = rows
                .clone()
                .flat_map(|y| columns.clone().map(move |x| film.pixels[y * width + x]))
                .collect();
            let [r, g, b] = mean(&block).map(|c| linear_to_srgb8(c as f32));
            let separator = if column == 0 { "" } else { " " };
            let _ = write!(text, "{separator}{r:02x}{g:02x}{b:02x}");
        }
        text.push('\n');
    }
    text
}

/// The body of a stored insta snapshot (what follows its `---` header).
fn stored_body(snap: &str) -> Option<&str> {
    let rest = snap.strip_prefix("---\n")?;
    let end = rest.find("\n---\n")?;
    Some(&rest[end + 5..])
}

/// Compares `text`, the snapshot of `film`, with the stored snapshot
/// `stored_snap` (insta's `.snap` file) and its image `stored_png`.
///
/// - Unchanged: if the PNG beside it is missing or stale (a snapshot was
///   just accepted), writes it, except under `CI` (as insta never writes
///   snapshots there).
/// - Changed or new: writes `new.png`, `old.png` (the stored image, if any)
///   and `difference.png` to `failures/NAME/` and returns a three-line
///   summary naming them, for the caller to print before its insta
///   assertion fails with the short text diff. Errors writing them are
///   returned the same way.
pub fn check_snapshot(
    text: &str,
    film: &Film,
    stored_snap: &Path,
    stored_png: &Path,
    failures: &Path,
) -> Result<(), String> {
    let srgb = srgb_bytes(film);
    let stored = std::fs::read_to_string(stored_snap).ok();
    let unchanged = stored
        .as_deref()
        .and_then(stored_body)
        .is_some_and(|body| body.trim_end() == text.trim_end());
    // The stored PNG: (width, height, sRGB bytes).
    let old = decode_rgb8_png(stored_png, 1 << 26).ok();
    if unchanged {
        let in_sync = old.as_ref().is_some_and(|(_, _, old)| *old == srgb);
        if !in_sync {
            if std::env::var_os("CI").is_none_or(|v| v == "false" || v == "0") {
                save_png(stored_png, film, &srgb)?;
            } else {
                eprintln!(
                    "warning: {} is missing or stale; run the snapshot tests once outside CI \
                     and commit it, so that a failure can show the old image",
                    stored_png.display()
                );
            }
        }
        return Ok(());
    }
    let name = stored_png
        .file_stem()
        .map_or("snapshot".into(), |s| s.to_string_lossy().into_owned());
    let folder = failures.join(&name);
    std::fs::create_dir_all(&folder)
        .map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    save_png(&folder.join("new.png"), film, &srgb)?;
    let [r, g, b] = mean(&film.pixels);
    let summary = match &old {
        Some((width, height, old)) if (*width, *height) == (film.width, film.height) => {
            // Both sides as the stored image holds them, 8-bit sRGB back
            // to linear: the film's own values above 1 would otherwise
            // count as differences from the stored image's clipped 1.
            let old_pixels = srgb8_pixels_to_linear(old);
            let new_pixels = srgb8_pixels_to_linear(&srgb);
            let count = old_pixels
                .iter()
                .zip(&new_pixels)
                .filter(|(o, n)| o != n)
                .count();
            let largest = old_pixels
                .iter()
                .zip(&new_pixels)
                .map(|(o, n)| (*o - *n).abs().max_element())
                .fold(0.0f32, f32::max);
            let difference = false_colour_difference(&new_pixels, &old_pixels, largest.max(1e-6));
            crate::image_io::write_linear_image(
                &folder.join("difference.png"),
                film.width,
                film.height,
                &difference,
            )?;
            std::fs::copy(stored_png, folder.join("old.png")).map_err(|e| e.to_string())?;
            // The stored text's mean is the exact one; the PNG's is rounded
            // to 8 bits.
            let old_mean = stored
                .as_deref()
                .and_then(stored_body)
                .and_then(|body| {
                    body.lines()
                        .find_map(|l| l.strip_prefix("mean linear rgb "))
                })
                .map_or_else(
                    || {
                        let [or, og, ob] = mean(&old_pixels);
                        format!("{or:.4} {og:.4} {ob:.4} (from the PNG)")
                    },
                    str::to_owned,
                );
            let stale = match stored.as_deref().and_then(stored_body) {
                Some(body) if !body.contains(&hash_line(*width, *height, old)) => {
                    " (the stored PNG does not match the stored hash: it is stale)"
                }
                _ => "",
            };
            format!(
                "snapshot {name} changed: {count} of {} pixels differ, by up to {largest:.4} (linear){stale}\n\
                 mean linear rgb {r:.4} {g:.4} {b:.4}, was {old_mean}\n\
                 new, old and difference (black = equal, red = {largest:.4}) images: {}/{{new,old,difference}}.png",
                old_pixels.len(),
                folder.display()
            )
        }
        _ => format!(
            "snapshot {name} is new or has no stored image ({}) to compare with\n\
             mean linear rgb {r:.4} {g:.4} {b:.4}\n\
             new image: {}",
            stored_png.display(),
            folder.join("new.png").display()
        ),
    };
    Err(summary)
}

/// Asserts that a render matches its stored snapshot, in a chapter's
/// integration test: `assert_render_snapshot!(name, header, &film)`.
///
/// The snapshot is `tests/snapshots/NAME.snap` holding `header` and
/// [`snapshot_text`], beside `tests/snapshots/NAME.png`, wherever in the
/// crate's tests the macro is invoked (insta would otherwise file it beside
/// the invoking file, under its module's name). On a change it first prints the summary of
/// [`check_snapshot`], whose images go to
/// `target/tmp/snapshot-failures/NAME/`, then fails through
/// `insta::assert_snapshot!` (so the caller needs insta as a
/// dev-dependency, and `cargo insta review` works as usual). A macro rather
/// than a function because insta files a snapshot under the module that
/// invokes it.
#[macro_export]
macro_rules! assert_render_snapshot {
    ($name:expr, $header:expr, $film:expr $(,)?) => {{
        let (name, film): (&str, &$crate::film::Film) = ($name, $film);
        let text = format!("{}\n{}", $header, $crate::check::snapshot_text(film));
        let snapshots = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
        if let Err(summary) = $crate::check::check_snapshot(
            &text,
            film,
            &snapshots.join(format!("{name}.snap")),
            &snapshots.join(format!("{name}.png")),
            &::std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("snapshot-failures"),
        ) {
            eprintln!("{summary}");
        }
        let mut settings = ::insta::Settings::clone_current();
        settings.set_snapshot_path(&snapshots);
        settings.set_prepend_module_to_snapshot(false);
        settings.bind(|| ::insta::assert_snapshot!(name, text));
    }};
}

/// Writes the exact sRGB bytes as an 8-bit PNG.
fn save_png(path: &Path, film: &Film, srgb: &[u8]) -> Result<(), String> {
    let mut bytes = Vec::new();
    encode_rgb8_png(&mut bytes, film.width, film.height, srgb)
        .and_then(|()| std::fs::write(path, bytes).map_err(|e| e.to_string()))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn film(pixels: Vec<Vec3A>, width: u32) -> Film {
        let height = pixels.len() as u32 / width;
        Film {
            width,
            height,
            variance: vec![Vec3A::ZERO; pixels.len()],
            pixels,
        }
    }

    #[test]
    fn the_text_names_the_bytes_the_mean_and_a_thumbnail() {
        // 16x12 black, with the top-left 2x2 block white: one thumbnail cell.
        let mut pixels = vec![Vec3A::ZERO; 16 * 12];
        for i in [0, 1, 16, 17] {
            pixels[i] = Vec3A::ONE;
        }
        let text = snapshot_text(&film(pixels, 16));
        let lines: Vec<&str> = text.lines().collect();
        assert!(
            lines[0].starts_with("16x12, sRGB bytes fnv1a-64 "),
            "{}",
            lines[0]
        );
        assert_eq!(lines[1], "mean linear rgb 0.0208 0.0208 0.0208");
        assert_eq!(
            lines[3],
            "ffffff 000000 000000 000000 000000 000000 000000 000000"
        );
        assert_eq!(lines.len(), 3 + 6);
    }

    #[test]
    fn one_changed_byte_changes_the_hash() {
        let a = snapshot_text(&film(vec![Vec3A::splat(0.5); 64], 8));
        let mut pixels = vec![Vec3A::splat(0.5); 64];
        pixels[63].z = 0.51;
        let b = snapshot_text(&film(pixels, 8));
        assert_ne!(a.lines().next(), b.lines().next());
    }

    #[test]
    fn fnv1a_matches_its_published_test_vector() {
        // From the FNV reference (Noll): FNV-1a 64 of "a".
        assert_eq!(fnv1a_64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_64(b""), 0xcbf2_9ce4_8422_2325);
    }

    #[test]
    fn the_body_of_an_insta_file() {
        let snap = "---\nsource: x.rs\nexpression: y\n---\nline one\nline two\n";
        assert_eq!(stored_body(snap), Some("line one\nline two\n"));
        assert_eq!(stored_body("no header"), None);
    }

    /// Pixels brighter than 1 are clipped in the stored 8-bit image; they
    /// must not count as differences when only one pixel changed.
    #[test]
    fn a_change_is_measured_on_the_stored_bytes_not_on_values_above_one() {
        let folder = std::env::temp_dir().join(format!("drt-snapshot-hdr-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&folder);
        std::fs::create_dir_all(&folder).unwrap();
        let (snap, png) = (folder.join("s.snap"), folder.join("s.png"));
        let old = film(vec![Vec3A::splat(3.0); 16], 4);
        let mut new = film(vec![Vec3A::splat(2.5); 16], 4);
        new.pixels[5] = Vec3A::splat(0.5);
        std::fs::write(
            &snap,
            format!("---\nsource: t\n---\n{}", snapshot_text(&old)),
        )
        .unwrap();
        save_png(&png, &old, &srgb_bytes(&old)).unwrap();
        let summary = check_snapshot(
            &snapshot_text(&new),
            &new,
            &snap,
            &png,
            &folder.join("failures"),
        )
        .unwrap_err();
        let linear_half = crate::image_io::srgb_to_linear(linear_to_srgb8(0.5));
        let expected = format!(
            "1 of 16 pixels differ, by up to {:.4} (linear)",
            1.0 - linear_half
        );
        assert!(summary.contains(&expected), "{summary}");
        let _ = std::fs::remove_dir_all(&folder);
    }

    #[test]
    fn a_changed_snapshot_writes_new_old_and_difference_images() {
        let folder = std::env::temp_dir().join(format!("drt-snapshot-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&folder);
        std::fs::create_dir_all(&folder).unwrap();
        let (snap, png, failures) = (
            folder.join("s.snap"),
            folder.join("s.png"),
            folder.join("failures"),
        );
        let old = film(vec![Vec3A::splat(0.25); 16], 4);
        let new = film(vec![Vec3A::splat(0.75); 16], 4);
        std::fs::write(
            &snap,
            format!("---\nsource: t\n---\n{}", snapshot_text(&old)),
        )
        .unwrap();
        // Unchanged and no PNG yet (outside CI): the PNG is written.
        if std::env::var_os("CI").is_none() {
            check_snapshot(&snapshot_text(&old), &old, &snap, &png, &failures).unwrap();
            assert!(png.exists());
            let summary =
                check_snapshot(&snapshot_text(&new), &new, &snap, &png, &failures).unwrap_err();
            assert_eq!(summary.lines().count(), 3, "{summary}");
            assert!(summary.contains("16 of 16 pixels differ"), "{summary}");
            for image in ["new", "old", "difference"] {
                assert!(
                    failures.join("s").join(format!("{image}.png")).exists(),
                    "{image}.png"
                );
            }
        }
        let _ = std::fs::remove_dir_all(&folder);
    }
}
