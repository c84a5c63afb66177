//! Bad input must fail cleanly: the real `whitted` binary is run on broken
//! scene files and command lines, and each run must exit with status 1 (2
//! for clap's usage errors, never 101, a panic), print a message naming the
//! file, the place and what was expected, and leave no file behind.
//!
//! Each row of [`ROWS`] is one run. Its scene is written, with any extra
//! files, to a fresh folder under the system's temporary folder, named
//! after the row; in `args` and `stderr`, `SCENE` stands for the scene's
//! path and `DIR` for that folder.

use crate::harness::{Content, DEFAULT, Row, run_rows};

const ROWS: &[Row] = &[
    // --- The harness itself: a good scene renders and writes the image.
    Row {
        name: "valid_png",
        code: 0,
        writes: Some("out.png"),
        ..DEFAULT
    },
    Row {
        name: "valid_exr",
        args: &[
            "SCENE",
            "-o",
            "DIR/out.exr",
            "--width",
            "8",
            "--height",
            "6",
            "--spp",
            "4",
        ],
        code: 0,
        stderr: &["8x6 at 4 spp", "wrote DIR/out.exr"],
        writes: Some("out.exr"),
        ..DEFAULT
    },
    Row {
        name: "valid_image_texture",
        scene: Some(concat!(
            "[textures.grid]\nimage = { path = \"grid.png\" }\n\
             [materials.m]\nalbedo_texture = \"grid\"\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n",
            camera!()
        )),
        files: &[("grid.png", Content::GridPng)],
        code: 0,
        writes: Some("out.png"),
        ..DEFAULT
    },
    // --- A scene that needs a later chapter: refused, naming the chapter.
    Row {
        name: "rectangle_light_needs_chapter_2",
        scene: Some(concat!(
            valid!(),
            "[[rectangle_lights]]\ncorner = [-1, 4, -1]\nedge_u = [2, 0, 0]\n\
             edge_v = [0, 0, 2]\nradiance = 5\n"
        )),
        stderr: &[
            "SCENE:15:3: the scene has rectangle lights",
            "15 | [[rectangle_lights]]",
            "chapter 2",
            "cargo run --release -p soft-shadows",
        ],
        ..DEFAULT
    },
    Row {
        name: "rough_mirror_needs_chapter_3",
        scene: Some(concat!(
            valid!(),
            "[materials.rough]\nmirror = 1\nmirror_exponent = inf\n\
             [materials.rougher]\nmirror = 1\nmirror_exponent = 50\n\
             [[spheres]]\ncenter = [3, 1, 0]\nradius = 1\nmaterial = \"rougher\"\n"
        )),
        // At the finite exponent: an infinite one is a perfect mirror.
        stderr: &[
            ": the scene has rough reflection",
            "| mirror_exponent = 50",
            "cargo run --release -p rough-reflection",
        ],
        ..DEFAULT
    },
    Row {
        name: "unused_rough_material_renders",
        // No shape is made of it, so nothing rough is rendered.
        scene: Some(concat!(
            valid!(),
            "[materials.spare]\nmirror = 1\nmirror_exponent = 50\n"
        )),
        code: 0,
        writes: Some("out.png"),
        ..DEFAULT
    },
    Row {
        name: "lens_needs_chapter_4",
        scene: Some(concat!(valid!(), "aperture_radius = 0.1\n")),
        stderr: &[
            "SCENE:15:1: the scene has depth of field",
            "15 | aperture_radius = 0.1",
            "chapter 4",
            "cargo run --release -p depth-of-field",
        ],
        ..DEFAULT
    },
    Row {
        name: "motion_needs_chapter_5",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
             velocity = [1, 0, 0]\n",
            camera!()
        )),
        stderr: &[
            "SCENE:7:1: the scene has motion blur",
            "7 | velocity = [1, 0, 0]",
            "chapter 5",
            "cargo run --release -p motion-blur",
        ],
        ..DEFAULT
    },
    Row {
        name: "zero_velocity_is_at_rest",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
             velocity = [0, 0, 0]\n",
            camera!(),
            "shutter = [2, 3]\n"
        )),
        code: 0,
        writes: Some("out.png"),
        ..DEFAULT
    },
    Row {
        name: "zero_aperture_is_a_pinhole",
        scene: Some(concat!(
            valid!(),
            "aperture_radius = 0\nfocus_distance = 3\n"
        )),
        code: 0,
        writes: Some("out.png"),
        ..DEFAULT
    },
    // --- Rectangle lights are checked like every table, in any chapter.
    Row {
        name: "rectangle_light_edges_not_perpendicular",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [1, 0, 1]\nradiance = 5\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:1: ",
            "[[rectangle_lights]]",
            "must be perpendicular",
        ],
        ..DEFAULT
    },
    Row {
        name: "rectangle_light_negative_radiance",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [0, 0, 1]\nradiance = [1, -1, 1]\n",
            camera!()
        )),
        stderr: &["SCENE:5:1: ", "`radiance` must not be negative"],
        ..DEFAULT
    },
    Row {
        name: "rectangle_light_radiance_and_intensity",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [0, 0, 1]\nradiance = 1\nintensity = 1\n",
            camera!()
        )),
        stderr: &["SCENE:5:1: ", "give `radiance` or `intensity`, not both"],
        ..DEFAULT
    },
    Row {
        name: "rectangle_light_zero_size_without_normal",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [0, 0, 0]\n\
             edge_v = [0, 0, 0]\nintensity = 1\n",
            camera!()
        )),
        stderr: &["SCENE:1:1: ", "zero-size light", "needs a `normal`"],
        ..DEFAULT
    },
    Row {
        name: "rectangle_light_one_edge_zero",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [0, 0, 0]\nradiance = 1\n",
            camera!()
        )),
        stderr: &["SCENE:4:1: ", "`edge_v` must be a non-zero vector"],
        ..DEFAULT
    },
    Row {
        name: "rectangle_light_area_underflows",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1e-20, 0, 0]\n\
             edge_v = [0, 0, 1e-20]\nintensity = 1\n",
            camera!()
        )),
        stderr: &["SCENE:3:1: ", "`edge_u` is too short", "underflows f32"],
        ..DEFAULT
    },
    // --- Control characters, raw in the file or spelled as TOML escapes
    // in a key, a name or a path, are shown escaped, never sent to the
    // terminal (which would rename its window and clear the screen here).
    Row {
        name: "raw_control_characters_in_the_file",
        scene: Some(concat!(camera!(), "x = \"\u{1b}]0;pwned\u{7}\u{1b}[2J\"\n")),
        stderr: &[
            "SCENE:6:6: the control character U+001B",
            "6 | x = \"\\u{1b}]0;pwned\\u{7}\\u{1b}[2J\"\n  |      ^",
        ],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_a_key",
        scene: Some(concat!(camera!(), "\"\\u001b]0;pwned\\u0007\" = 1\n")),
        stderr: &["SCENE:6:1: unknown field `\\u{1b}]0;pwned\\u{7}`"],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_a_table_name",
        scene: Some(concat!(
            "[materials.\"\\u001b[2J\"]\nalbedo = 2\n",
            camera!()
        )),
        stderr: &["SCENE:2:1: [materials.\\u{1b}[2J]: `albedo` is a reflectance"],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_a_material_name",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"\\u001b[2J\"\n",
            camera!()
        )),
        stderr: &["SCENE:3:1: ", "unknown material `\\u{1b}[2J`"],
        ..DEFAULT
    },
    Row {
        name: "invisible_character_in_a_material_name",
        // A zero-width space pasted with the name: shown raw, the message
        // would read "unknown material `floor`; defined: `floor`".
        scene: Some(concat!(
            "[materials.floor]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"floor\\u200b\"\n",
            camera!()
        )),
        stderr: &["unknown material `floor\\u{200b}`; defined: `floor`"],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_a_texture_path",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"\\u001b[2J.png\" }\n",
            camera!()
        )),
        stderr: &["SCENE:2:11: ", "cannot load texture DIR/\\u{1b}[2J.png"],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_the_scene_path",
        scene: None,
        args: &["DIR/\u{1b}]0;pwned\u{7}.toml", "-o", "DIR/out.png"],
        stderr: &["DIR/\\u{1b}]0;pwned\\u{7}.toml: cannot read the scene file"],
        ..DEFAULT
    },
    // A file name may be 255 bytes long: each part of a path echoed is
    // cut to 60 characters, for the scene and its textures as for outputs.
    Row {
        name: "long_scene_path",
        scene: None,
        args: &[
            "DIR/aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.toml",
            "-o",
            "DIR/out.png",
        ],
        stderr: &[
            "DIR/aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...: cannot read the scene file",
        ],
        ..DEFAULT
    },
    Row {
        name: "long_texture_path",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.png\" }\n",
            camera!()
        )),
        stderr: &[
            "cannot load texture DIR/aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...: ",
        ],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_the_output_path",
        args: &["SCENE", "-o", "DIR/\u{1b}[2J/out.png", "--quiet"],
        // DIR itself is shortened, as every long part of an output path is.
        stderr: &["/\\u{1b}[2J does not exist"],
        ..DEFAULT
    },
    // --- TOML syntax.
    Row {
        name: "malformed_toml",
        scene: Some("[materials.m\nalbedo = 0.5\n"),
        stderr: &[
            "SCENE:1:13: ",
            "unclosed table, expected `]`",
            "1 | [materials.m",
        ],
        ..DEFAULT
    },
    // Habits from other languages, in TOML's rules rather than the toml
    // crate's words ("string values must be quoted", "invalid mantissa",
    // "invalid boolean, expected `true`").
    Row {
        name: "value_missing_after_the_equals_sign",
        scene: Some(concat!("[materials.m]\nalbedo = \n", camera!())),
        stderr: &["SCENE:2:10: ", "the value is missing: write one after `=`"],
        ..DEFAULT
    },
    Row {
        name: "number_written_with_a_leading_point",
        scene: Some(concat!("[materials.m]\nalbedo = .5\n", camera!())),
        stderr: &["SCENE:2:10: ", "write 0.5, not .5"],
        ..DEFAULT
    },
    Row {
        name: "table_header_in_braces",
        scene: Some(concat!("{materials.m}\nalbedo = 0.5\n", camera!())),
        stderr: &[
            "SCENE:1:1: ",
            "a table's header is written in square brackets: `[materials.m]`",
        ],
        ..DEFAULT
    },
    Row {
        name: "boolean_written_with_a_capital",
        scene: Some(concat!("[materials.m]\nfresnel = True\n", camera!())),
        stderr: &[
            "SCENE:2:11: ",
            "`True` is not a TOML value: booleans are written in lower case",
        ],
        ..DEFAULT
    },
    Row {
        name: "decimal_comma",
        scene: Some(concat!("[materials.m]\nalbedo = 0,5\n", camera!())),
        stderr: &[
            "SCENE:2:11: ",
            "a decimal point is written `.`: write 0.5, not 0,5",
        ],
        ..DEFAULT
    },
    Row {
        name: "null_for_a_default",
        scene: Some(concat!("[materials.m]\nalbedo = null\n", camera!())),
        stderr: &["SCENE:2:10: ", "TOML has no null; leave the key out"],
        ..DEFAULT
    },
    Row {
        name: "array_without_commas",
        scene: Some(concat!(
            "[materials.m]\nalbedo = [0.5 0.5 0.5]\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:11: ",
            "the elements of an array are separated by commas",
        ],
        ..DEFAULT
    },
    Row {
        name: "duplicate_key",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\nalbedo = 0.2\n",
            camera!()
        )),
        stderr: &["SCENE:3:1: ", "duplicate key"],
        ..DEFAULT
    },
    Row {
        name: "empty_file",
        scene: Some(""),
        stderr: &["SCENE:1:1: ", "missing field `camera`"],
        ..DEFAULT
    },
    Row {
        name: "deep_nesting",
        // 100 000 nested arrays: the parser's recursion limit, not the
        // stack, must stop it, and the snippet must not echo the line.
        scene: None,
        files: &[("deep_nesting.toml", Content::DeepNesting)],
        stderr: &["SCENE:1:", "nested too deeply: no field of a scene", "..."],
        ..DEFAULT
    },
    Row {
        name: "not_utf8",
        scene: None,
        files: &[(
            "not_utf8.toml",
            Content::Bytes(b"[camera]\neye = \"\xff\xfe\"\n"),
        )],
        // The place of the first bad byte, and the line with it shown as
        // U+FFFD, never as the raw bytes.
        stderr: &[
            "SCENE:2:8: cannot read the scene file: it is not UTF-8 text (the byte 0xFF",
            "2 | eye = \"\u{fffd}\u{fffd}\"\n",
        ],
        ..DEFAULT
    },
    Row {
        name: "scene_too_large",
        scene: None,
        files: &[("scene_too_large.toml", Content::Sparse17MiB)],
        stderr: &["SCENE: ", "scene files are limited to 16777216"],
        ..DEFAULT
    },
    Row {
        name: "scene_missing",
        scene: None,
        // In the course's words, not the C library's "No such file or
        // directory (os error 2)".
        stderr: &["SCENE: cannot read the scene file: there is no such file or folder"],
        ..DEFAULT
    },
    Row {
        name: "scene_is_a_folder",
        scene: None,
        args: &["DIR", "-o", "DIR/out.png", "--quiet"],
        stderr: &["DIR: cannot read the scene file: it is a folder, not a file"],
        ..DEFAULT
    },
    // --- Fields and types.
    Row {
        name: "unknown_field",
        scene: Some(concat!("[materials.m]\nalbedoo = 0.5\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "unknown field `albedoo`",
            "expected one of `albedo`, `albedo_texture`",
        ],
        ..DEFAULT
    },
    Row {
        name: "unknown_top_level_table",
        scene: Some(concat!("[lights]\nposition = [0, 1, 0]\n", camera!())),
        stderr: &["SCENE:1:2: ", "unknown field `lights`", "`point_lights`"],
        ..DEFAULT
    },
    Row {
        name: "missing_field",
        scene: Some(concat!(
            "[[spheres]]\ncenter = [0, 1, 0]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &["SCENE:1:1: ", "missing field `radius`"],
        ..DEFAULT
    },
    Row {
        name: "wrong_type_colour",
        scene: Some(concat!("[materials.m]\nalbedo = \"red\"\n", camera!())),
        stderr: &[
            "SCENE:2:10: ",
            "invalid type: string \"red\"",
            "expected a number or an array [r, g, b] of three numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "wrong_type_number",
        scene: Some(concat!(
            "[[spheres]]\ncenter = [0, 1, 0]\nradius = \"1\"\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:10: ",
            "invalid type: string \"1\", expected a number",
        ],
        ..DEFAULT
    },
    // Values of the wrong type say what was expected in the format's
    // words, never a Rust type's (`expected struct CheckerFields`).
    Row {
        name: "checker_not_a_table",
        scene: Some(concat!("[textures.t]\nchecker = 5\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "`textures.t.checker` must be a table, written `[textures.t.checker]` or \
             `{ key = value, .. }`, not an integer",
        ],
        ..DEFAULT
    },
    Row {
        name: "seed_beyond_u64",
        scene: Some(concat!(
            "[render]\nseed = 99999999999999999999\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:8: ",
            "invalid value: integer `99999999999999999999`, expected a whole number from 0 to 18446744073709551615",
        ],
        ..DEFAULT
    },
    Row {
        name: "sampler_not_a_name",
        scene: Some(concat!("[render]\nsampler = 5\n", camera!())),
        stderr: &[
            "SCENE:2:11: ",
            "expected one of `independent`, `stratified`, `fixed_pattern`, `sobol`, in double quotes",
        ],
        ..DEFAULT
    },
    Row {
        name: "array_instead_of_table",
        scene: Some(concat!("[spheres]\ncenter = [0, 1, 0]\n", camera!())),
        stderr: &[
            "SCENE:1:2: ",
            "`spheres` is an array of tables: write each one under its own `[[spheres]]` header",
        ],
        ..DEFAULT
    },
    Row {
        name: "table_written_as_an_array_of_tables",
        scene: Some("[[camera]]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n"),
        stderr: &[
            "SCENE:1:3: ",
            "`camera` must be a table, written `[camera]`, not an array of tables (`[[camera]]`)",
        ],
        ..DEFAULT
    },
    Row {
        name: "colour_of_two_numbers",
        scene: Some(concat!("[materials.m]\nalbedo = [0.5, 0.5]\n", camera!())),
        stderr: &[
            "SCENE:2:10: ",
            "invalid length 2",
            "[r, g, b] of three numbers",
        ],
        ..DEFAULT
    },
    Row {
        // An array one too long and one far too long give their own
        // lengths, not "4" for both.
        name: "colour_of_five_numbers",
        scene: Some(concat!(
            "[materials.m]\nalbedo = [0.5, 0.5, 0.5, 0.5, 0.5]\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:10: ",
            "invalid length 5, expected a number or an array [r, g, b] of three numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "vector_of_five_numbers",
        scene: Some(concat!(
            "[[point_lights]]\nposition = [0, 1, 2, 3, 4]\nintensity = 1\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:12: ",
            "invalid length 5, expected an array [x, y, z] of three numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "vector_of_four_numbers",
        scene: Some(concat!(
            "[[point_lights]]\nposition = [0, 1, 2, 3]\nintensity = 1\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:12: ",
            "invalid length 4, expected an array [x, y, z] of three numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "triangle_of_four_vertices",
        scene: Some(concat!(
            "[materials.m]\n[[triangles]]\n\
             vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:12: ",
            "invalid length 4, expected an array of three vertices",
        ],
        ..DEFAULT
    },
    Row {
        name: "negative_width_in_file",
        scene: Some(concat!("[render]\nwidth = -5\n", camera!())),
        stderr: &[
            "SCENE:2:9: ",
            "invalid value: integer `-5`, expected a whole number from 1 to 16384",
        ],
        ..DEFAULT
    },
    // A setting refused for its type is told the setting's range, not the
    // type's "from 0 to 4294967295" (which offered spp = 0 and 100000).
    Row {
        name: "fractional_spp_in_file",
        scene: Some(concat!("[render]\nspp = 1.5\n", camera!())),
        stderr: &[
            "SCENE:2:7: ",
            "invalid type: number `1.5`, expected a whole number from 1 to 65536",
        ],
        ..DEFAULT
    },
    Row {
        name: "negative_max_depth_as_a_dotted_key",
        scene: Some(concat!("render.max_depth = -1\n", camera!())),
        stderr: &[
            "SCENE:1:20: ",
            "invalid value: integer `-1`, expected a whole number from 0 to 64",
        ],
        ..DEFAULT
    },
    // --- Numbers out of range.
    Row {
        name: "negative_radius",
        scene: Some(concat!(
            "[materials.m]\n[[spheres]]\ncenter = [0, 1, 0]\nradius = -1\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:4:1: ",
            "[[spheres]]: `radius` must be positive, got -1",
        ],
        ..DEFAULT
    },
    // A huge value is repeated as written, not spelled out in 31 digits.
    Row {
        name: "huge_phong_exponent",
        scene: Some(concat!("[materials.m]\nexponent = 1e30\n", camera!())),
        stderr: &["SCENE:2:1: ", "`exponent` must lie in [0, 1e7], got 1e30"],
        ..DEFAULT
    },
    Row {
        name: "hugely_negative_radius",
        scene: Some(concat!(
            "[materials.m]\n[[spheres]]\ncenter = [0, 1, 0]\nradius = -3e38\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &["`radius` must be positive, got -3e38"],
        ..DEFAULT
    },
    Row {
        name: "nan_colour",
        scene: Some(concat!("[materials.m]\nalbedo = nan\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "[materials.m]: `albedo` must be a finite number, got NaN",
        ],
        ..DEFAULT
    },
    Row {
        name: "infinite_centre",
        scene: Some(concat!(
            "[materials.m]\n[[spheres]]\ncenter = [0, inf, 0]\nradius = 1\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &["SCENE:3:1: ", "`center` must be a finite number, got inf"],
        ..DEFAULT
    },
    Row {
        name: "nan_fov",
        scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = nan\n"),
        stderr: &[
            "SCENE:4:1: ",
            "[camera]: `fov` must be a finite number, got NaN",
        ],
        ..DEFAULT
    },
    Row {
        name: "nan_background",
        scene: Some(concat!("background = -inf\n", camera!())),
        stderr: &[
            "SCENE:1:14: ",
            "`background` must be a finite number, got -inf",
        ],
        ..DEFAULT
    },
    Row {
        name: "reflectance_above_one",
        scene: Some(concat!(
            "[materials.m]\nalbedo = [0.5, 1.5, 0.5]\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:1: ",
            "`albedo` is a reflectance and must lie in [0, 1], got [0.5, 1.5, 0.5]",
        ],
        ..DEFAULT
    },
    Row {
        name: "negative_intensity",
        scene: Some(concat!(
            "[[point_lights]]\nposition = [0, 5, 0]\nintensity = -1\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:1: ",
            "[[point_lights]]: `intensity` must not be negative",
        ],
        ..DEFAULT
    },
    // --- Degenerate geometry.
    Row {
        name: "zero_normal",
        scene: Some(concat!(
            "[materials.m]\n[[planes]]\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:4:1: ",
            "[[planes]]: `normal` must be a non-zero vector",
        ],
        ..DEFAULT
    },
    Row {
        name: "zero_edge",
        scene: Some(concat!(
            "[materials.m]\n[[rectangles]]\ncorner = [0, 0, 0]\nedge_u = [0, 0, 0]\n\
             edge_v = [0, 1, 0]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &["SCENE:4:1: ", "`edge_u` must be a non-zero vector"],
        ..DEFAULT
    },
    Row {
        name: "overflowing_edge",
        scene: Some(concat!(
            "[materials.m]\n[[rectangles]]\ncorner = [0, 0, 0]\nedge_u = [1e20, 0, 0]\n\
             edge_v = [0, 1, 0]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:4:1: ",
            "`edge_u` has a component 1e20, beyond ±1e12 m",
        ],
        ..DEFAULT
    },
    Row {
        name: "non_perpendicular_edges",
        scene: Some(concat!(
            "[materials.m]\n[[rectangles]]\ncorner = [0, 0, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [1, 1, 0]\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:4:1: ",
            "[[rectangles]]: `edge_u` and `edge_v` must be perpendicular",
        ],
        ..DEFAULT
    },
    Row {
        name: "collinear_vertices",
        scene: Some(concat!(
            "[materials.m]\n[[triangles]]\nvertices = [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\n\
             material = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:1: ",
            "the `vertices` of a triangle must not be collinear",
        ],
        ..DEFAULT
    },
    Row {
        name: "second_sphere_is_the_bad_one",
        scene: Some(concat!(
            "[materials.m]\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 0\nmaterial = \"m\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:8:1: ",
            "`radius` must be positive, got 0",
            "8 | radius = 0",
        ],
        ..DEFAULT
    },
    // --- The camera.
    Row {
        name: "parallel_up",
        scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nup = [0, 0, 2]\nfov = 40\n"),
        stderr: &[
            "SCENE:4:1: ",
            "`up` must not be parallel to the view direction",
        ],
        ..DEFAULT
    },
    Row {
        name: "zero_up",
        scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nup = [0, 0, 0]\nfov = 40\n"),
        stderr: &["SCENE:4:1: ", "`up` must be a non-zero vector"],
        ..DEFAULT
    },
    Row {
        name: "eye_at_look_at",
        scene: Some("[camera]\neye = [0, 1, 0]\nlook_at = [0, 1, 0]\nfov = 40\n"),
        stderr: &["SCENE:2:1: ", "`eye` and `look_at` must differ"],
        ..DEFAULT
    },
    Row {
        name: "eye_too_far_from_look_at",
        // Finite coordinates whose distance overflows: every ray would be
        // NaN.
        scene: Some("[camera]\neye = [-3e38, 0, 0]\nlook_at = [3e38, 0, 0]\nfov = 40\n"),
        stderr: &["SCENE:2:1: ", "`eye` has a component -3e38, beyond ±1e12 m"],
        ..DEFAULT
    },
    // --- The lens (chapter 4): checked in every chapter.
    Row {
        name: "lens_negative_aperture_radius",
        scene: Some(concat!(camera!(), "aperture_radius = -0.1\n")),
        stderr: &[
            "SCENE:6:1: ",
            "[camera]: `aperture_radius` must be positive, or 0 for a pinhole, got -0.1",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_infinite_aperture_radius",
        scene: Some(concat!(camera!(), "aperture_radius = inf\n")),
        stderr: &[
            "SCENE:6:1: ",
            "`aperture_radius` must be a finite number, got inf",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_huge_aperture_radius",
        scene: Some(concat!(camera!(), "aperture_radius = 1e13\n")),
        stderr: &[
            "SCENE:6:1: ",
            "`aperture_radius` = 1e13 is larger than 1e12 m",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_zero_focus_distance",
        scene: Some(concat!(
            camera!(),
            "aperture_radius = 0.1\nfocus_distance = 0\n"
        )),
        stderr: &["SCENE:7:1: ", "`focus_distance` must be positive, got 0"],
        ..DEFAULT
    },
    Row {
        name: "lens_nan_focus_distance",
        scene: Some(concat!(camera!(), "focus_distance = nan\n")),
        stderr: &[
            "SCENE:6:1: ",
            "`focus_distance` must be a finite number, got NaN",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_unknown_aperture",
        scene: Some(concat!(camera!(), "aperture = \"hexagon\"\n")),
        stderr: &[
            "SCENE:6:12: ",
            "unknown value `hexagon`, expected `disk` or `square`",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_negative_screen_lens_size",
        scene: Some(concat!(
            camera!(),
            "screen_lens = { size = -1, focal_distance = 2 }\n"
        )),
        stderr: &[
            "SCENE:6:17: ",
            "`screen_lens.size` is the lens's side in pixels and must lie in [0, 1e6], got -1",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_zero_screen_focal_distance",
        scene: Some(concat!(
            camera!(),
            "screen_lens = { size = 16, focal_distance = 0 }\n"
        )),
        stderr: &[
            "SCENE:6:28: ",
            "`screen_lens.focal_distance` must be positive, got 0",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_screen_lens_unknown_field",
        scene: Some(concat!(
            camera!(),
            "screen_lens = { size = 16, focal_plane = -2 }\n"
        )),
        stderr: &[
            "SCENE:6:",
            "unknown field `focal_plane`, expected `size` or `focal_distance`",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_screen_and_thin",
        scene: Some(concat!(
            camera!(),
            "aperture_radius = 0.1\nscreen_lens = { size = 16, focal_distance = 2 }\n"
        )),
        stderr: &["SCENE:7:1: ", "a camera has one lens"],
        ..DEFAULT
    },
    Row {
        name: "lens_samples_not_square",
        scene: Some(concat!("[render]\nlens_samples = 10\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "lens_samples (--lens-samples) must be a perfect square",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_samples_not_dividing_spp",
        scene: Some(concat!("[render]\nspp = 4\nlens_samples = 16\n", camera!())),
        stderr: &["SCENE:2:1: ", "spp must be a multiple of lens_samples"],
        ..DEFAULT
    },
    Row {
        name: "adaptive_spp_not_a_boolean",
        scene: Some(concat!("[render]\nadaptive_spp = 3\n", camera!())),
        stderr: &[
            "SCENE:2:16: ",
            "invalid type: integer `3`, expected `true` or `false`",
        ],
        ..DEFAULT
    },
    Row {
        name: "adaptive_spp_with_lens_samples",
        scene: Some(concat!(
            "[render]\nlens_samples = 4\nadaptive_spp = true\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:1: ",
            "adaptive_spp (--adaptive-spp) gives each pixel its own number of samples",
            "lens_samples (--lens-samples)",
        ],
        ..DEFAULT
    },
    Row {
        name: "lens_sampler_unknown",
        scene: Some(concat!("[render]\nlens_sampler = \"halton\"\n", camera!())),
        stderr: &["SCENE:2:16: ", "unknown value `halton`"],
        ..DEFAULT
    },
    // --- Motion (chapter 5): checked in every chapter.
    Row {
        name: "shutter_closes_before_it_opens",
        scene: Some(concat!(camera!(), "shutter = [1, 0]\n")),
        stderr: &[
            "SCENE:6:1: ",
            "[camera]: `shutter` = [open, close] must not close before it opens, got [1, 0]",
        ],
        ..DEFAULT
    },
    Row {
        name: "shutter_infinite",
        scene: Some(concat!(camera!(), "shutter = [0, inf]\n")),
        stderr: &[
            "SCENE:6:1: ",
            "`shutter` = [open, close] takes finite instants within ±1e6, got [0, inf]",
        ],
        ..DEFAULT
    },
    Row {
        name: "shutter_of_three_instants",
        scene: Some(concat!(camera!(), "shutter = [0, 0.5, 1]\n")),
        stderr: &[
            "SCENE:6:",
            "invalid length 3, expected an array [open, close] of two numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "shutter_of_four_instants",
        scene: Some(concat!(camera!(), "shutter = [0, 0.5, 1, 2]\n")),
        stderr: &[
            "SCENE:6:",
            "invalid length 4, expected an array [open, close] of two numbers",
        ],
        ..DEFAULT
    },
    Row {
        // Not an array at all: the message still says what one holds.
        name: "shutter_of_one_number",
        scene: Some(concat!(camera!(), "shutter = 0.5\n")),
        stderr: &[
            "SCENE:6:",
            "invalid type: number `0.5`, expected an array [open, close] of two numbers",
        ],
        ..DEFAULT
    },
    Row {
        name: "velocity_nan",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
             velocity = [nan, 0, 0]\n",
            camera!()
        )),
        stderr: &[
            "SCENE:7:1: ",
            "[[spheres]]: `velocity` must be a finite number, got NaN",
        ],
        ..DEFAULT
    },
    Row {
        name: "velocity_beyond_the_coordinates",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[triangles]]\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\nmaterial = \"m\"\n\
             velocity = [1e12, 0, 0]\n",
            camera!(),
            "shutter = [0, 10]\n"
        )),
        stderr: &[
            "SCENE:6:1: ",
            "[[triangles]]: `velocity` moves the shape 1e13 m during the shutter [0, 10]",
        ],
        ..DEFAULT
    },
    Row {
        name: "velocity_of_two_numbers",
        scene: Some(concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n\
             velocity = [1, 0]\n",
            camera!()
        )),
        stderr: &["SCENE:7:", "invalid length 2, expected an array [x, y, z]"],
        ..DEFAULT
    },
    Row {
        name: "velocity_on_a_light",
        scene: Some(concat!(
            "[[rectangle_lights]]\ncorner = [0, 4, 0]\nedge_u = [1, 0, 0]\n\
             edge_v = [0, 0, 1]\nradiance = 5\nvelocity = [1, 0, 0]\n",
            camera!()
        )),
        stderr: &["SCENE:6:", "unknown field `velocity`"],
        ..DEFAULT
    },
    Row {
        name: "time_samples_zero",
        scene: Some(concat!("[render]\ntime_samples = 0\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "time_samples (--time-samples) must be from 1 to the samples per pixel (16)",
        ],
        ..DEFAULT
    },
    Row {
        name: "time_samples_above_spp",
        scene: Some(concat!("[render]\nspp = 4\ntime_samples = 16\n", camera!())),
        stderr: &[
            "SCENE:3:1: ",
            "per pixel (4): each sample takes one instant, got 16",
        ],
        ..DEFAULT
    },
    Row {
        name: "time_scheme_unknown",
        scene: Some(concat!("[render]\ntime_scheme = \"random\"\n", camera!())),
        stderr: &[
            "SCENE:2:",
            "unknown value `random`, expected `decorrelated` or `shared_pattern`",
        ],
        ..DEFAULT
    },
    Row {
        name: "fov_180",
        scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 180\n"),
        stderr: &["SCENE:4:1: ", "`fov`", "must be below 180, got 180"],
        ..DEFAULT
    },
    Row {
        name: "fov_zero",
        scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 0\n"),
        stderr: &["SCENE:4:1: ", "`fov` must be positive, got 0"],
        ..DEFAULT
    },
    Row {
        name: "missing_camera",
        scene: Some("[materials.m]\nalbedo = 0.5\n"),
        stderr: &["SCENE:1:1: ", "missing field `camera`"],
        ..DEFAULT
    },
    // --- Materials and textures.
    Row {
        name: "unknown_material",
        scene: Some(concat!(
            "[materials.m]\n[[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"gold\"\n",
            camera!()
        )),
        stderr: &["SCENE:5:12: ", "unknown material `gold`; defined: `m`"],
        ..DEFAULT
    },
    Row {
        name: "unknown_texture",
        scene: Some(concat!(
            "[materials.m]\nalbedo_texture = \"marble\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:18: ",
            "unknown texture `marble`: the scene defines no textures",
        ],
        ..DEFAULT
    },
    Row {
        name: "fresnel_with_mirror",
        scene: Some(concat!(
            "[materials.glass]\ntransmission = 1\nior = 1.5\nfresnel = true\nmirror = 0.5\n",
            camera!()
        )),
        stderr: &[
            "SCENE:5:1: ",
            "[materials.glass]: `mirror` cannot be set with `fresnel = true`",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_of_two_kinds",
        scene: Some(concat!(
            "[textures.t]\nchecker = { even = 1, odd = 0 }\nimage = { path = \"grid.png\" }\n",
            camera!()
        )),
        files: &[("grid.png", Content::GridPng)],
        stderr: &[
            "SCENE:1:1: ",
            "a texture has exactly one kind: set `checker` or `image`, not both",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_of_unknown_kind",
        scene: Some(concat!(
            "[textures.t]\ncheckers = { even = 1, odd = 0 }\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:1: ",
            "unknown field `checkers`, expected `checker` or `image`",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_of_no_kind",
        scene: Some(concat!("[textures.t]\n", camera!())),
        stderr: &["SCENE:1:1: ", "a texture needs one key naming its kind"],
        ..DEFAULT
    },
    Row {
        name: "missing_texture_file",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"missing.png\" }\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:11: ",
            "[textures.t]: `path`: cannot load texture DIR/missing.png: there is no such file or folder",
        ],
        ..DEFAULT
    },
    Row {
        // Its own table, `path` below another key: the message points at
        // `path`, as for the inline table above, not at the header.
        name: "missing_texture_file_in_a_table_of_its_own",
        scene: Some(concat!(
            "[textures.t.image]\nfrequency = 2\npath = \"missing.png\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:3:1: ",
            "[textures.t]: `path`: cannot load texture DIR/missing.png: there is no such file or folder",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_not_a_png",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"notes.png\" }\n",
            camera!()
        )),
        files: &[("notes.png", Content::Bytes(b"these are not pixels\n"))],
        stderr: &[
            "SCENE:2:11: ",
            "cannot load texture",
            "notes.png: it is not a PNG image: the file holds text",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_in_exr",
        // Texels are decoded as 8-bit sRGB, so float images are refused
        // rather than clamped and wrongly gamma-decoded.
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"light.exr\" }\n",
            camera!()
        )),
        files: &[("light.exr", Content::Exr)],
        stderr: &[
            "SCENE:2:11: ",
            "cannot load texture",
            "light.exr: it is not a PNG image: the file holds an OpenEXR image",
        ],
        ..DEFAULT
    },
    Row {
        name: "checker_colour_above_one",
        // A checker gives albedo, so its colours are reflectances.
        scene: Some(concat!(
            "[textures.t]\nchecker = { even = 1.5, odd = 0 }\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:13: ",
            "`even` is a reflectance and must lie in [0, 1]",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_truncated",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"cut.png\" }\n",
            camera!()
        )),
        files: &[("cut.png", Content::TruncatedGridPng)],
        stderr: &[
            "SCENE:2:11: ",
            "cannot load texture",
            "cut.png: the file ends early: it was cut short",
        ],
        ..DEFAULT
    },
    // A decoder's own words are for its developers ("CRC error: expected
    // 0x.. have 0x.. while decoding ChunkType { type: IHDR, critical: true,
    // .. } chunk."); the message says what is wrong with the file.
    Row {
        name: "texture_damaged",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"bad.png\" }\n",
            camera!()
        )),
        files: &[("bad.png", Content::DamagedGridPng)],
        stderr: &[
            "SCENE:2:11: ",
            "cannot load texture DIR/bad.png: the file is damaged: the checksum of its IHDR \
             chunk does not match its contents",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_empty_file",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"empty.png\" }\n",
            camera!()
        )),
        files: &[("empty.png", Content::Bytes(b""))],
        stderr: &[
            "SCENE:2:11: ",
            "cannot load texture DIR/empty.png: the file is empty",
        ],
        ..DEFAULT
    },
    Row {
        name: "texture_in_jpeg",
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"photo.png\" }\n",
            camera!()
        )),
        files: &[(
            "photo.png",
            Content::Bytes(b"\xff\xd8\xff\xe0\x00\x10JFIF\x00"),
        )],
        stderr: &["photo.png: it is not a PNG image: the file holds a JPEG image"],
        ..DEFAULT
    },
    Row {
        name: "texture_too_large",
        // The header alone claims 10^10 pixels; the limits refuse it
        // before anything is allocated.
        scene: Some(concat!(
            "[textures.t]\nimage = { path = \"huge.png\" }\n",
            camera!()
        )),
        files: &[("huge.png", Content::HugePngHeader)],
        stderr: &["SCENE:2:11: ", "cannot load texture", "huge.png", "limit"],
        ..DEFAULT
    },
    // --- Render settings in the file.
    Row {
        name: "zero_width_in_file",
        scene: Some(concat!("[render]\nwidth = 0\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "[render]: width must be between 1 and 16384 pixels, got 0",
        ],
        ..DEFAULT
    },
    Row {
        name: "absurd_width_in_file",
        scene: Some(concat!("[render]\nwidth = 100000\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "width must be between 1 and 16384 pixels, got 100000",
        ],
        ..DEFAULT
    },
    Row {
        name: "too_many_pixels_in_file",
        scene: Some(concat!(
            "[render]\nwidth = 16384\nheight = 16384\n",
            camera!()
        )),
        stderr: &[
            "SCENE:1:1: ",
            "16384x16384 is 268435456 pixels, more than the limit",
        ],
        ..DEFAULT
    },
    Row {
        name: "non_square_spp_in_file",
        scene: Some(concat!("[render]\nspp = 10\n", camera!())),
        stderr: &["SCENE:2:1: ", "spp must be a perfect square", "got 10"],
        ..DEFAULT
    },
    Row {
        name: "deep_recursion_in_file",
        scene: Some(concat!("[render]\nmax_depth = 100\n", camera!())),
        stderr: &["SCENE:2:1: ", "max_depth must be at most 64, got 100"],
        ..DEFAULT
    },
    // Chapter 3's choices are read and checked by every chapter's binary.
    Row {
        name: "non_square_gloss_rays_in_file",
        scene: Some(concat!("[render]\ngloss_rays = 10\n", camera!())),
        stderr: &[
            "SCENE:2:1: ",
            "gloss_rays (--gloss-rays) must be a perfect square",
            "got 10",
        ],
        ..DEFAULT
    },
    Row {
        name: "zero_gloss_rays_in_file",
        scene: Some(concat!("[render]\ngloss_rays = 0\n", camera!())),
        stderr: &["SCENE:2:1: ", "from 1 to 65536", "got 0"],
        ..DEFAULT
    },
    Row {
        name: "unknown_gloss_estimator_in_file",
        scene: Some(concat!(
            "[render]\ngloss_estimator = \"cosine\"\n",
            camera!()
        )),
        stderr: &[
            "SCENE:2:19: ",
            "unknown value `cosine`",
            "`seed`, `uniform`, `importance`",
        ],
        ..DEFAULT
    },
    // --- Render settings on the command line.
    Row {
        name: "zero_spp",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "0"],
        stderr: &["invalid render settings: spp must be between 1 and 65536, got 0"],
        ..DEFAULT
    },
    Row {
        name: "non_square_spp",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "10"],
        stderr: &["spp must be a perfect square", "got 10"],
        ..DEFAULT
    },
    Row {
        name: "too_many_spp",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "66049"],
        stderr: &["spp must be between 1 and 65536, got 66049"],
        ..DEFAULT
    },
    Row {
        name: "zero_width",
        args: &["SCENE", "-o", "DIR/out.png", "--width", "0"],
        stderr: &["width must be between 1 and 16384 pixels, got 0"],
        ..DEFAULT
    },
    Row {
        name: "absurd_height",
        args: &["SCENE", "-o", "DIR/out.png", "--height", "100000"],
        stderr: &["height must be between 1 and 16384 pixels, got 100000"],
        ..DEFAULT
    },
    Row {
        name: "too_many_pixels",
        args: &[
            "SCENE",
            "-o",
            "DIR/out.png",
            "--width",
            "16384",
            "--height",
            "10000",
        ],
        stderr: &["16384x10000 is 163840000 pixels, more than the limit of 67108864"],
        ..DEFAULT
    },
    Row {
        name: "too_deep",
        args: &["SCENE", "-o", "DIR/out.png", "--max-depth", "65"],
        stderr: &["max_depth must be at most 64, got 65"],
        ..DEFAULT
    },
    Row {
        name: "zero_threads",
        args: &["SCENE", "-o", "DIR/out.png", "--threads", "0"],
        stderr: &["--threads must be between 1 and 1024, got 0"],
        ..DEFAULT
    },
    Row {
        name: "absurd_threads",
        args: &["SCENE", "-o", "DIR/out.png", "--threads", "100000"],
        stderr: &["--threads must be between 1 and 1024, got 100000"],
        ..DEFAULT
    },
    // --- The output file.
    Row {
        name: "unknown_extension",
        args: &["SCENE", "-o", "DIR/out.jpg"],
        stderr: &[
            "cannot tell the image format of DIR/out.jpg",
            "must end in .png or .exr",
        ],
        ..DEFAULT
    },
    Row {
        name: "variance_not_exr",
        args: &[
            "SCENE",
            "-o",
            "DIR/out.png",
            "--variance",
            "DIR/variance.png",
        ],
        stderr: &["--variance DIR/variance.png: the variance image must be an .exr file"],
        ..DEFAULT
    },
    Row {
        name: "no_extension",
        args: &["SCENE", "-o", "DIR/out"],
        stderr: &["DIR/out", "must end in .png or .exr"],
        ..DEFAULT
    },
    Row {
        name: "missing_output_folder",
        args: &["SCENE", "-o", "DIR/renders/out.png"],
        stderr: &["cannot write DIR/renders/out.png: the folder DIR/renders does not exist"],
        ..DEFAULT
    },
    Row {
        name: "output_folder_is_a_file",
        args: &["SCENE", "-o", "DIR/notes.txt/out.png"],
        files: &[("notes.txt", Content::Bytes(b"not a folder\n"))],
        stderr: &["cannot write DIR/notes.txt/out.png: DIR/notes.txt is a file, not a folder"],
        ..DEFAULT
    },
    Row {
        name: "output_is_a_folder",
        args: &["SCENE", "-o", "DIR", "--quiet"],
        stderr: &["cannot write DIR: it is a folder"],
        ..DEFAULT
    },
    Row {
        name: "output_is_a_folder_named_png",
        args: &[
            "SCENE",
            "-o",
            "DIR/render.png/",
            "--width",
            "8",
            "--height",
            "6",
        ],
        files: &[("render.png/keep", Content::Bytes(b""))],
        stderr: &["-o DIR/render.png/: the trailing `/` names a folder"],
        ..DEFAULT
    },
    Row {
        name: "failure_keeps_the_old_image",
        scene: Some(concat!("[materials.m]\nalbedo = 2\n", camera!())),
        files: &[("out.png", Content::Bytes(b"the previous render"))],
        stderr: &["SCENE:2:1: ", "`albedo` is a reflectance"],
        ..DEFAULT
    },
    // --- Usage errors, reported by clap with status 2.
    Row {
        name: "unknown_flag",
        args: &["SCENE", "-o", "DIR/out.png", "--samples", "4"],
        code: 2,
        stderr: &["unexpected argument '--samples'"],
        ..DEFAULT
    },
    Row {
        name: "non_numeric_spp",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "many"],
        code: 2,
        stderr: &[
            "invalid value 'many' for '--spp <SPP>': expected a whole number, written in the \
             digits 0 to 9",
        ],
        ..DEFAULT
    },
    Row {
        name: "negative_seed",
        args: &["SCENE", "-o", "DIR/out.png", "--seed=-1"],
        code: 2,
        stderr: &[
            "invalid value '-1' for '--seed <SEED>': expected a whole number, not a negative one",
        ],
        ..DEFAULT
    },
    // Written with a space, clap took `-1` for a flag of its own and
    // suggested `-- -1`, which would have made it the scene's path.
    Row {
        name: "negative_width_after_a_space",
        args: &["SCENE", "-o", "DIR/out.png", "--width", "-5"],
        code: 2,
        stderr: &[
            "invalid value '-5' for '--width <WIDTH>': expected a whole number, not a negative one",
        ],
        ..DEFAULT
    },
    // A number flag takes the next flag as its value, and says that the
    // value is missing, where clap said "a value is required" for some
    // flags and took `-inf` for an unknown flag `-i` on others.
    Row {
        name: "output_named_only_by_its_extension",
        // A hidden file's name: Rust sees no extension in `.png` at all.
        args: &["SCENE", "-o", "DIR/.png"],
        stderr: &["DIR/.png: that is an extension with no name before it; name the file"],
        ..DEFAULT
    },
    Row {
        name: "scene_named_dash_for_standard_input",
        args: &["-", "-o", "DIR/out.png"],
        stdin: Some(valid!()),
        stderr: &[
            "there is no file named `-` (to read the scene from standard input, name /dev/stdin)",
        ],
        ..DEFAULT
    },
    Row {
        name: "spp_without_its_value",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "--quiet"],
        code: 2,
        stderr: &[
            "invalid value '--quiet' for '--spp <SPP>': expected a whole number, but --quiet is a flag: the value is missing",
        ],
        ..DEFAULT
    },
    Row {
        name: "spp_beyond_its_type",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "99999999999"],
        code: 2,
        stderr: &["99999999999 is too large: expected a whole number from 1 to 65536"],
        ..DEFAULT
    },
    // clap echoes what was typed: escaped, as in every other message.
    Row {
        name: "control_characters_in_an_unknown_flag",
        args: &["SCENE", "-o", "DIR/out.png", "--\u{1b}[2J"],
        code: 2,
        stderr: &["unexpected argument '--\\u{1b}[2J'"],
        ..DEFAULT
    },
    Row {
        name: "control_characters_in_a_flag_value",
        args: &["SCENE", "-o", "DIR/out.png", "--spp", "\u{1b}]0;pwned\u{7}"],
        code: 2,
        stderr: &["invalid value '\\u{1b}]0;pwned\\u{7}' for '--spp <SPP>'"],
        ..DEFAULT
    },
    Row {
        name: "no_scene_argument",
        args: &["-o", "DIR/out.png"],
        code: 2,
        stderr: &["the following required arguments were not provided"],
        ..DEFAULT
    },
];

#[test]
fn bad_input_fails_cleanly_with_a_clear_message() {
    run_rows(ROWS);
}
