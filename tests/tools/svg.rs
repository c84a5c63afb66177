//! Drawing a figure as SVG and writing it whole (the tools' figures:
//! the report's plots and the appendices' pictures).
//!
//! plotters' `SVGBackend::new(path, ..)` writes the file as it draws, so a
//! full disk or an interrupted run would leave half a picture under the
//! final name. The tools draw into a string instead and write it as every
//! image and table of the course is written: to a temporary file that is
//! renamed over the old one (`common::image_io::write_atomically`).

use common::printable::shortened_path;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, IntoDrawingArea, SVGBackend};
use std::path::Path;

/// The area a figure draws on.
pub type Canvas<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Draws an SVG picture of `size` pixels with `draw`, then writes it to
/// `path`, whole or not at all.
pub fn draw_svg(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Canvas) -> Result<(), String>,
) -> Result<(), String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        draw(&root)?;
        root.present()
            .map_err(|e| format!("cannot draw {}: {e}", shortened_path(path)))?;
    }
    common::image_io::write_atomically(path, text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::{BLACK, Circle};
    use plotters::style::Color;

    #[test]
    fn a_picture_is_written_whole_and_a_failed_one_not_at_all() {
        let dir = std::env::temp_dir().join(format!("drt-svg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("dot.svg");
        draw_svg(&path, (40, 30), |root| {
            root.draw(&Circle::new((20, 15), 5, BLACK.filled()))
                .map_err(|e| e.to_string())
        })
        .unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
            "{text}"
        );
        assert!(text.contains("<circle"), "{text}");
        // A figure that fails part-way leaves the old picture as it was.
        let failed = draw_svg(&path, (40, 30), |root| {
            root.draw(&Circle::new((5, 5), 2, BLACK.filled()))
                .map_err(|e| e.to_string())?;
            Err("no data".to_string())
        });
        assert_eq!(failed, Err("no data".to_string()));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
        // Nor does a folder that cannot be written.
        let into_a_file = path.join("x.svg");
        let message = draw_svg(&into_a_file, (40, 30), |_| Ok(())).unwrap_err();
        assert!(message.starts_with("cannot write"), "{message}");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
