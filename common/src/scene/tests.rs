//! Where scene errors are reported: the line and column that
//! [`Scene::parse`] gives for parse errors (at the offending key or value)
//! and for checks made after parsing (at the field they are about, or else
//! at its table).

use super::{Scene, SceneError};
use std::path::Path;

const CAMERA: &str = "[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n";

fn error_in(source: &str) -> SceneError {
    match Scene::parse(source, Path::new("scenes/broken.toml")) {
        Ok(_) => panic!("the scene should be refused:\n{source}"),
        Err(error) => error,
    }
}

#[test]
fn an_unknown_key_is_reported_at_the_key() {
    let error = error_in(&format!(
        "{CAMERA}[materials.m]\nalbedo = 0.5\n  shine = 2\n"
    ));
    assert_eq!(error.location, Some((7, 3)));
    assert!(error.message.contains("unknown field `shine`"), "{error}");
    assert_eq!(error.source_line.as_deref(), Some("  shine = 2"));
    assert!(
        error
            .to_string()
            .starts_with("scenes/broken.toml:7:3: unknown field `shine`"),
        "{error}"
    );
}

#[test]
fn a_value_of_the_wrong_type_is_reported_at_the_value() {
    let error = error_in(&format!("{CAMERA}[[spheres]]\ncenter = [0, 1, true]\n"));
    assert_eq!(error.location, Some((6, 17)));
    assert!(
        error.message.contains("invalid type: boolean `true`"),
        "{error}"
    );
}

#[test]
fn columns_count_characters_not_bytes() {
    // `é` is two bytes in UTF-8 but one column: `"glöss"` starts at the
    // 35th character of its line and the 37th byte.
    let error = error_in(&format!(
        "materials.\"été\" = {{ albedo = 0.5, \"glöss\" = 1 }}\n{CAMERA}"
    ));
    assert_eq!(error.location, Some((1, 35)));
    assert!(error.message.contains("unknown field `glöss`"), "{error}");
}

#[test]
fn a_failed_check_is_reported_at_its_field() {
    // The second sphere, whose `[[spheres]]` header is on line 10 and whose
    // radius is on line 12; the first sphere's radius is on line 8.
    let error = error_in(&format!(
        "{CAMERA}[materials.m]\n\
         [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
         [[spheres]]\ncenter = [0, 1, 0]\nradius = -2\nmaterial = \"m\"\n"
    ));
    assert_eq!(error.location, Some((12, 1)));
    assert_eq!(error.source_line.as_deref(), Some("radius = -2"));
    assert!(
        error.message.contains("`radius` must be positive, got -2"),
        "{error}"
    );
}

#[test]
fn a_bad_background_is_reported_at_its_value() {
    let error = error_in(&format!("background = [0.1, nan, 0.1]\n{CAMERA}"));
    assert_eq!(error.location, Some((1, 14)));
    assert!(error.message.contains("`background`"), "{error}");
}

#[test]
fn a_missing_camera_is_reported_at_the_start() {
    let error = error_in("[materials.m]\nalbedo = 0.5\n");
    assert_eq!(error.location, Some((1, 1)));
    assert!(error.message.contains("missing field `camera`"), "{error}");
}

#[test]
fn a_file_that_cannot_be_read_has_no_location() {
    let error = Scene::load(Path::new("scenes/no such scene.toml")).unwrap_err();
    assert_eq!(error.location, None);
    assert!(
        error
            .to_string()
            .starts_with("scenes/no such scene.toml: cannot read the scene file"),
        "{error}"
    );
}

#[test]
fn arrays_of_three_refuse_any_other_length() {
    // serde's `[f32; 3]` would read the first three and ignore the rest.
    let cases = [
        (
            "position = [0, 1, 2, 3]",
            "invalid length 4, expected an array [x, y, z]",
        ),
        (
            "position = [0, 1]",
            "invalid length 2, expected an array [x, y, z]",
        ),
    ];
    for (line, expected) in cases {
        let error = error_in(&format!(
            "{CAMERA}[[point_lights]]\n{line}\nintensity = 1\n"
        ));
        assert_eq!(error.location, Some((6, 12)), "{error}");
        assert!(error.message.contains(expected), "{error}");
    }
    let error = error_in(&format!(
        "{CAMERA}[materials.m]\n[[triangles]]\nmaterial = \"m\"\n\
         vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]\n"
    ));
    assert_eq!(error.location, Some((8, 12)), "{error}");
    assert!(error.message.contains("invalid length 4"), "{error}");
}

#[test]
fn a_texture_names_exactly_one_kind() {
    let both = error_in(&format!(
        "[textures.t]\nchecker = {{ even = 1, odd = 0 }}\nimage = {{ path = \"t.png\" }}\n{CAMERA}"
    ));
    assert_eq!(both.location, Some((1, 1)));
    assert!(
        both.message.contains("`checker` or `image`, not both"),
        "{both}"
    );
    let neither = error_in(&format!("[textures.t]\nfrequency = 2\n{CAMERA}"));
    assert_eq!(neither.location, Some((2, 1)));
    assert!(
        neither
            .message
            .contains("unknown field `frequency`, expected `checker` or `image`"),
        "{neither}"
    );
}

#[test]
fn reads_are_bounded_by_the_limit_not_by_the_reported_size() {
    // An endless reader, like /dev/zero or a pipe: the read must stop.
    let path = Path::new("s.toml");
    let endless = super::read_bounded(std::io::repeat(b'a'), 1000, path).unwrap_err();
    assert!(
        endless.message.contains("limited to 1000 bytes"),
        "{endless}"
    );
    assert_eq!(
        super::read_bounded(&b"x = 1"[..], 5, path),
        Ok("x = 1".to_string())
    );
    let bytes = super::read_bounded(&[b'a', 0xff][..], 10, path).unwrap_err();
    assert_eq!(bytes.location, Some((1, 2)), "{bytes}");
    assert!(bytes.message.contains("0xFF"), "{bytes}");
}

#[test]
fn a_byte_order_mark_does_not_shift_columns() {
    let source = "\u{feff}x = 1\n[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nfov = 40\n";
    let error = Scene::parse(source, Path::new("s.toml")).unwrap_err();
    assert_eq!(error.location, Some((1, 1)), "{error}");
    assert!(error.message.contains("unknown field `x`"), "{error}");
}

#[test]
fn chapter_2_choices_are_read_from_render_and_checked_there() {
    let scene = Scene::parse(
        &format!("{CAMERA}[render]\nlight_sampling = \"area\"\nshadow_rays = 16\n"),
        Path::new("inline.toml"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let choices = scene.settings.soft_shadows;
    assert_eq!(
        choices.light_sampling,
        Some(crate::light::LightSampling::Area)
    );
    assert_eq!(choices.shadow_rays, Some(16));
    let error = error_in(&format!("{CAMERA}[render]\nshadow_rays = 10\n"));
    assert_eq!(error.location, Some((6, 1)));
    assert!(error.message.contains("perfect square"), "{error}");
    let error = error_in(&format!("{CAMERA}[render]\nlight_sampling = \"cosine\"\n"));
    assert!(error.message.contains("solid_angle"), "{error}");
}

#[test]
fn chapter_3_choices_are_read_from_render_and_checked_there() {
    let scene = Scene::parse(
        &format!("{CAMERA}[render]\ngloss_estimator = \"seed\"\ngloss_rays = 16\n"),
        Path::new("inline.toml"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let choices = scene.settings.gloss;
    assert_eq!(
        choices.estimator,
        Some(crate::material::GlossEstimator::Seed)
    );
    assert_eq!(choices.rays, Some(16));
    let error = error_in(&format!("{CAMERA}[render]\ngloss_rays = 15\n"));
    assert_eq!(error.location, Some((6, 1)));
    assert!(error.message.contains("perfect square"), "{error}");
    let error = error_in(&format!("{CAMERA}[render]\ngloss_estimator = \"cosine\"\n"));
    assert!(error.message.contains("importance"), "{error}");
}

/// The fields of the table that `context` opens, as the message for an
/// unknown field lists them.
fn fields_of(context: &str, base: &str) -> Vec<String> {
    let error = error_in(&format!("{context}\n{base}\nzzz_unknown = 1\n"));
    let (_, expected) = error
        .message
        .split_once("expected ")
        .unwrap_or_else(|| panic!("{error}"));
    expected
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[test]
fn no_message_about_a_value_of_the_wrong_type_names_a_rust_type() {
    // Every table of the format, with the fields it needs; its fields are
    // found from the file itself, so that a new field is tried too.
    let contexts = [
        ("[camera]", "eye = [0, 0, 0]\nlook_at = [0, 0, 1]\nfov = 40"),
        ("[render]", ""),
        ("[camera.screen_lens]", "size = 1\nfocal_distance = 2"),
        ("[materials.m]", ""),
        ("[textures.t]", ""),
        ("[textures.t.checker]", "even = 1\nodd = 0"),
        ("[textures.t.image]", "path = \"t.png\""),
        ("[[spheres]]", ""),
        ("[[planes]]", ""),
        ("[[rectangles]]", ""),
        ("[[triangles]]", ""),
        ("[[point_lights]]", ""),
        ("[[rectangle_lights]]", ""),
    ];
    let wrong = [
        "5",
        "1.5",
        "true",
        "\"x\"",
        "[1]",
        "{ a = 1 }",
        "1979-05-27",
        "99999999999999999999",
    ];
    let leaks = [
        "struct",
        "enum",
        "variant",
        "wanted",
        "i128",
        "i64",
        "u128",
        "u64",
        "u32",
        "f32",
        "f64",
        "sequence",
        "map",
        "floating point",
        "Description",
        "Fields",
        "Kinds",
    ];
    let mut tried = 0;
    let mut check = |source: String| {
        if let Err(error) = Scene::parse(&source, Path::new("s.toml")) {
            tried += 1;
            for leak in leaks {
                assert!(
                    !error.message.contains(leak),
                    "{leak:?} in {error}\n{source}"
                );
            }
        }
    };
    for (context, base) in contexts {
        // The camera first, unless it is the table under test.
        let camera = if context.starts_with("[camera") {
            ""
        } else {
            CAMERA
        };
        let base = if context == "[camera.screen_lens]" {
            format!("{base}\n")
        } else {
            base.to_string()
        };
        for field in fields_of(&format!("{camera}{context}"), &base) {
            let others: Vec<&str> = base
                .lines()
                .filter(|line| !line.starts_with(&format!("{field} =")))
                .collect();
            for value in wrong {
                check(format!(
                    "{camera}{context}\n{}\n{field} = {value}\n",
                    others.join("\n")
                ));
            }
        }
    }
    // The top-level keys.
    for field in fields_of("", CAMERA) {
        for value in wrong {
            let camera = if field == "camera" { "" } else { CAMERA };
            check(format!("{field} = {value}\n{camera}"));
        }
    }
    assert!(tried > 500, "only {tried} scenes were refused");
}

/// A scene read from a named pipe whose writer starts a moment after the
/// render (`whitted p.toml & cat s.toml > p.toml`) is read whole. Without
/// the wait for a writer, the read found nothing, the render refused the
/// scene at once, and the writer's `open()` then waited for ever.
#[cfg(unix)]
#[test]
fn a_scene_pipe_whose_writer_starts_late_is_read() {
    let (dir, fifo) = crate::input_file::test_support::fresh_pipe("scene-late", "late.toml");
    let path = fifo.clone();
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        use std::os::unix::fs::OpenOptionsExt;
        std::thread::sleep(std::time::Duration::from_millis(300));
        // Opened without waiting (O_NONBLOCK): with no reader there, the
        // open fails instead of hanging the test.
        let pipe = std::fs::OpenOptions::new()
            .write(true)
            .custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32)
            .open(path);
        pipe.and_then(|mut pipe| pipe.write_all(b"[camera]\n"))
            .is_ok()
    });
    let source = Scene::read_source(&fifo);
    let wrote = writer.join().unwrap();
    assert!(wrote, "the writer found no reader: {source:?}");
    assert_eq!(source.map_err(|e| e.to_string()).unwrap(), "[camera]\n");
    std::fs::remove_dir_all(&dir).unwrap();
}
