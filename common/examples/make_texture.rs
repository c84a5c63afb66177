//! Generates `scenes/textures/grid.png`, the texture of the textured scene.
//!
//! The texture is made by code so that the repository may redistribute it:
//! an equirectangular grid of coloured tiles (hue by longitude, brightness
//! by latitude) with thin dark lines every 30°, which shows at a glance how
//! uv coordinates wrap a sphere and a rectangle.
//!
//! `cargo run -p common --example make_texture`

use common::image_io::{linear_to_srgb8, write_atomically};
use std::path::Path;

fn hue_to_rgb(hue: f32) -> [f32; 3] {
    let channel = |offset: f32| {
        let h = (hue + offset).rem_euclid(1.0) * 6.0;
        (h - 3.0).abs().clamp(1.0, 2.0) - 1.0
    };
    [
        1.0 - channel(0.0),
        1.0 - channel(2.0 / 3.0),
        1.0 - channel(1.0 / 3.0),
    ]
}

fn main() {
    let (width, height) = (256u32, 128u32);
    let mut data = Vec::with_capacity((width * height * 3) as usize);
    for y in 0..height {
        for x in 0..width {
            let u = (x as f32 + 0.5) / width as f32;
            let v = (y as f32 + 0.5) / height as f32;
            let tile_hue = (u * 12.0).floor() / 12.0;
            let band = (v * 6.0).floor();
            let brightness = 0.35 + 0.1 * band;
            let on_line = (u * 12.0).fract() < 0.06 || (v * 6.0).fract() < 0.06;
            let rgb = if on_line {
                [0.02; 3]
            } else {
                hue_to_rgb(tile_hue).map(|c| brightness * (0.25 + 0.75 * c))
            };
            data.extend(rgb.map(linear_to_srgb8));
        }
    }
    let mut bytes = Vec::new();
    common::image_io::png::encode_rgb8_png(&mut bytes, width, height, &data)
        .expect("PNG encoding cannot fail in memory");
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes/textures/grid.png");
    write_atomically(&path, &bytes).unwrap_or_else(|e| panic!("{e}"));
    println!("wrote {}", path.display());
}
