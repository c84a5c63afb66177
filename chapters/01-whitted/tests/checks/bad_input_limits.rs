//! Bad input at the limits, run through the real `whitted` binary like the
//! rows of `bad_input.rs`: numbers `f32` can hold whose derived quantities
//! cannot, reads that must be bounded, outputs that would destroy inputs,
//! and messages that must stay short and clear whatever the input. Each
//! group is one class of defect; the rows are examples of it, and the
//! unit tests in `common/src/scene/checks.rs` and `messages.rs` check the
//! class's boundaries.

use crate::harness::{Content, DEFAULT, Row, run_rows};

/// `text` with a static lifetime, for rows built at run time.
fn leak(text: String) -> &'static str {
    Box::leak(text.into_boxed_str())
}

/// `args` with a static lifetime, for rows built at run time.
fn leak_args(args: Vec<&'static str>) -> &'static [&'static str] {
    Box::leak(args.into_boxed_slice())
}

/// The valid scene with `table` appended, its camera last.
fn with(table: &str) -> Option<&'static str> {
    Some(leak(format!(
        "[materials.m]\nalbedo = 0.5\n{table}{}",
        camera!()
    )))
}

fn overflow_rows() -> Vec<Row> {
    let row = |name, table: &str, stderr: &'static [&'static str]| Row {
        name,
        scene: with(table),
        stderr,
        ..DEFAULT
    };
    vec![
        row(
            "huge_triangle",
            "[[triangles]]\nvertices = [[-3e19, 0, 0], [3e19, 0, 0], [0, 3e19, 0]]\nmaterial = \"m\"\n",
            &["SCENE:4:1: ", "[[triangles]]", "beyond ±1e12 m"],
        ),
        row(
            "huge_rectangle",
            "[[rectangles]]\ncorner = [0, 0, 0]\nedge_u = [1.5e19, 0, 0]\nedge_v = [0, 0, 1.5e19]\nmaterial = \"m\"\n",
            &["SCENE:5:1: ", "`edge_u` has a component 1.5e19"],
        ),
        row(
            "huge_sphere",
            "[[spheres]]\ncenter = [0, 0, 0]\nradius = 2e19\nmaterial = \"m\"\n",
            &["SCENE:5:1: ", "`radius` = 2e19 is larger than 1e12 m"],
        ),
        row(
            "tiny_sphere",
            "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1e-25\nmaterial = \"m\"\n",
            &[
                "SCENE:5:1: ",
                "`radius` = 1e-25 is too small: its square underflows",
            ],
        ),
        // Within the coordinates' bounds, but the square of the area
        // (the normal's squared length) overflows: too large, not small.
        row(
            "large_triangle",
            "[[triangles]]\nvertices = [[0, 0, 0], [1e10, 0, 0], [0, 1e10, 0]]\nmaterial = \"m\"\n",
            &[
                "SCENE:3:1: ",
                "the triangle is too large: twice its area, 1.000e20 m², squared is 1.000e40",
                "make it smaller",
            ],
        ),
        row(
            "large_rectangle",
            "[[rectangles]]\ncorner = [0, 0, 0]\nedge_u = [1e10, 0, 0]\nedge_v = [0, 1e10, 0]\nmaterial = \"m\"\n",
            &[
                "SCENE:3:1: ",
                "the rectangle is too large: its area, 1.000e20 m², squared is 1.000e40",
                "must be below 1.845e19 m²: make it smaller",
            ],
        ),
        row(
            "tiny_triangle",
            "[[triangles]]\nvertices = [[0, 0, 0], [1e-20, 0, 0], [0, 1e-20, 0]]\nmaterial = \"m\"\n",
            &["SCENE:3:1: ", "the triangle is too small"],
        ),
        row(
            "plane_at_the_end_of_f32",
            "[[planes]]\npoint = [0, -3.4e38, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n",
            &["SCENE:4:1: ", "`point` has a component -3.4e38"],
        ),
        row(
            "plane_normal_underflows",
            "[[planes]]\npoint = [0, 0, 0]\nnormal = [0, 1e-30, 0]\nmaterial = \"m\"\n",
            &["SCENE:5:1: ", "`normal` is too short", "underflows f32"],
        ),
        row(
            "radius_beyond_f32",
            "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1e39\nmaterial = \"m\"\n",
            &["SCENE:5:10: ", "1e39 is too large", "32-bit floats"],
        ),
        row(
            "colour_below_f32",
            "[[point_lights]]\nposition = [0, 5, 0]\nintensity = [1, 1e-50, 1]\n",
            &["SCENE:5:", "1e-50 is too small"],
        ),
        // Beyond even f64: toml refuses 1e400 in its own words, and reads
        // 1e-400 as 0 without a word ("`radius` must be positive, got 0").
        row(
            "radius_beyond_f64",
            "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1e400\nmaterial = \"m\"\n",
            &["SCENE:5:10: ", "1e400 is too large", "32-bit floats"],
        ),
        row(
            "radius_below_f64",
            "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1e-400\nmaterial = \"m\"\n",
            &["SCENE:5:10: ", "1e-400 is too small"],
        ),
        row(
            "colour_below_f64_reads_as_zero_silently",
            "[[point_lights]]\nposition = [0, 5, 0]\nintensity = [1, 2.5e-4_00, 1]\n",
            &["SCENE:5:17: ", "2.5e-4_00 is too small"],
        ),
        row(
            "point_light_power_overflows",
            "[[point_lights]]\nposition = [0, 5, 0]\nintensity = 3e38\n",
            &["SCENE:5:1: ", "the light's power overflows f32"],
        ),
        row(
            "texture_frequency_1e37",
            "[textures.t]\nchecker = { even = 1, odd = 0, frequency = 1e37 }\n",
            &[
                "SCENE:4:32: ",
                "[textures.t]",
                "`frequency` must lie in (0, 1e6]",
            ],
        ),
        row(
            "ior_2e19",
            "[materials.glass]\ntransmission = 1\nfresnel = true\nior = 2e19\n",
            &["SCENE:6:1: ", "`ior` must lie in [0.001, 1000]"],
        ),
        row(
            "ior_5e-20",
            "[materials.glass]\ntransmission = 1\nfresnel = true\nior = 5e-20\n",
            &["SCENE:6:1: ", "`ior` must lie in [0.001, 1000]"],
        ),
        Row {
            name: "eye_and_look_at_too_close",
            scene: Some("[camera]\neye = [0, 1, 0]\nlook_at = [0, 1, 1e-30]\nfov = 40\n"),
            stderr: &[
                "`eye` and `look_at` are too close: as 32-bit floats they are 1e-30 m apart",
                "move `look_at` further from `eye`",
            ],
            ..DEFAULT
        },
        // Different as written, the same point once rounded to f32.
        Row {
            name: "eye_and_look_at_round_to_one_point",
            scene: Some("[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, -4.9999999]\nfov = 40\n"),
            stderr: &[
                "SCENE:2:1: ",
                "`eye` and `look_at` must differ, but as 32-bit floats",
                "both are [0.0, 1.0, -5.0]",
                "move `look_at` further from `eye`",
            ],
            ..DEFAULT
        },
    ]
}

fn read_and_output_rows() -> Vec<Row> {
    let texture = concat!(
        "[textures.grid]\nimage = { path = \"grid.png\" }\n",
        "[materials.t]\nalbedo_texture = \"grid\"\n",
        "[[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"t\"\n",
        camera!()
    );
    let shared: String = (0..5)
        .map(|i| format!("[textures.t{i}]\nimage = {{ path = \"grid.png\", frequency = {i}.5 }}\n"))
        .collect();
    // The longest name most file systems allow, 255 bytes, and one more.
    let longest = leak(format!("{}.png", "a".repeat(251)));
    let too_long = leak(format!("DIR/{}.png", "a".repeat(252)));
    vec![
        // Its temporary file, `.NAME.PID.N.tmp`, was once too long to make.
        Row {
            name: "output_name_of_255_bytes",
            args: leak_args(vec![
                "SCENE",
                "-o",
                leak(format!("DIR/{longest}")),
                "--width",
                "8",
                "--height",
                "6",
                "--quiet",
            ]),
            code: 0,
            writes: Some(longest),
            ..DEFAULT
        },
        // Refused before the render, which at this size and spp would take
        // minutes (and the row its time limit); the name is echoed cut.
        Row {
            name: "output_name_too_long",
            args: leak_args(vec![
                "SCENE", "-o", too_long, "--width", "4096", "--height", "4096", "--spp", "1024",
                "--quiet",
            ]),
            stderr: leak_args(vec![leak(format!(
                "error: cannot write DIR/{}...: the name is longer than the file system accepts",
                "a".repeat(60)
            ))]),
            ..DEFAULT
        },
        // A device whose size reads 0 and whose content never ends.
        Row {
            name: "scene_is_dev_zero",
            scene: None,
            args: &["/dev/zero", "-o", "DIR/out.png", "--quiet"],
            stderr: &["/dev/zero: ", "scene files are limited to 16777216 bytes"],
            ..DEFAULT
        },
        // A named pipe that nothing writes to: open() would wait for a
        // writer for ever.
        Row {
            name: "scene_is_a_named_pipe_without_a_writer",
            scene: None,
            files: &[("pipe.toml", Content::NamedPipe)],
            args: &["DIR/pipe.toml", "-o", "DIR/out.png", "--quiet"],
            stderr: &[
                "DIR/pipe.toml: cannot read the scene file: it is a pipe, and nothing wrote to it",
            ],
            ..DEFAULT
        },
        Row {
            name: "texture_is_a_named_pipe_without_a_writer",
            scene: Some(texture),
            files: &[("grid.png", Content::NamedPipe)],
            stderr: &[
                "cannot load texture ",
                "grid.png: it is a named pipe, not a PNG file",
            ],
            ..DEFAULT
        },
        // A pipe with a writer is read to its end, as before.
        Row {
            name: "scene_from_standard_input",
            scene: None,
            stdin: Some(valid!()),
            args: &[
                "/dev/stdin",
                "-o",
                "DIR/out.png",
                "--width",
                "8",
                "--height",
                "6",
                "--quiet",
            ],
            code: 0,
            writes: Some("out.png"),
            ..DEFAULT
        },
        Row {
            name: "one_file_in_five_textures_is_decoded_once",
            scene: with(&format!(
                "{shared}[materials.t]\nalbedo_texture = \"t3\"\n\
                 [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"t\"\n"
            )),
            files: &[("grid.png", Content::GridPng)],
            code: 0,
            writes: Some("out.png"),
            ..DEFAULT
        },
        Row {
            name: "texture_path_empty",
            scene: with("[textures.t]\nimage = { path = \"\" }\n"),
            stderr: &["SCENE:4:11: ", "`path` is empty"],
            ..DEFAULT
        },
        // TOML writes a NUL as `\u0000`; the system's refusal ("file name
        // contained an unexpected NUL byte") named no field.
        Row {
            name: "texture_path_with_a_nul",
            scene: with("[textures.t]\nimage = { path = \"grid\\u0000.png\" }\n"),
            stderr: &["SCENE:4:11: ", "`path` holds a NUL character (\\u0000)"],
            ..DEFAULT
        },
        // /dev/null read as an empty file "cut short (an interrupted copy
        // or download?)".
        Row {
            name: "texture_path_is_a_device",
            scene: with("[textures.t]\nimage = { path = \"/dev/null\" }\n"),
            stderr: &["SCENE:4:11: ", "/dev/null: it is a device, not a PNG file"],
            ..DEFAULT
        },
        Row {
            name: "texture_path_is_a_folder",
            scene: with("[textures.t]\nimage = { path = \".\" }\n"),
            stderr: &["SCENE:4:11: ", "it is a folder, not a PNG file"],
            ..DEFAULT
        },
        Row {
            name: "output_is_the_scene",
            args: &["SCENE", "-o", "SCENE", "--quiet"],
            stderr: &["-o SCENE names SCENE, an input of this render"],
            ..DEFAULT
        },
        Row {
            name: "output_is_the_scene_spelled_otherwise",
            args: &[
                "SCENE",
                "-o",
                "DIR/./output_is_the_scene_spelled_otherwise.toml",
            ],
            stderr: &["an input of this render"],
            ..DEFAULT
        },
        Row {
            name: "output_is_the_texture",
            scene: Some(texture),
            files: &[("grid.png", Content::GridPng)],
            args: &["SCENE", "-o", "DIR/grid.png", "--quiet"],
            stderr: &[
                "-o DIR/grid.png names ",
                "grid.png, an input of this render",
            ],
            ..DEFAULT
        },
        Row {
            name: "variance_is_the_image",
            args: &["SCENE", "-o", "DIR/a.exr", "--variance", "DIR/a.exr"],
            stderr: &["-o DIR/a.exr and --variance DIR/a.exr name the same file"],
            ..DEFAULT
        },
        Row {
            name: "variance_needs_whole_batches",
            args: &[
                "SCENE",
                "-o",
                "DIR/a.exr",
                "--variance",
                "DIR/v.exr",
                "--spp",
                "4",
            ],
            stderr: &[
                "--variance renders 16 independently seeded batches, so spp must be a multiple of 16, got 4",
            ],
            ..DEFAULT
        },
        Row {
            name: "variance_is_the_scene",
            args: &["SCENE", "-o", "DIR/a.exr", "--variance", "SCENE"],
            stderr: &["--variance SCENE names SCENE, an input"],
            ..DEFAULT
        },
        Row {
            name: "output_with_a_trailing_slash",
            args: &["SCENE", "-o", "DIR/new.png/", "--quiet"],
            stderr: &["-o DIR/new.png/: the trailing `/` names a folder"],
            ..DEFAULT
        },
        Row {
            // procfs answers "not found" to a new file in a folder that is
            // there; the message said "there is no such file or folder".
            name: "output_in_a_folder_that_makes_no_files",
            args: &["SCENE", "-o", "/proc/version"],
            stderr: &[
                "cannot write /proc/version: the folder /proc does not let new files be made in it",
            ],
            ..DEFAULT
        },
        Row {
            name: "variance_in_a_missing_folder",
            args: &["SCENE", "-o", "DIR/a.png", "--variance", "DIR/no/v.exr"],
            stderr: &["cannot write DIR/no/v.exr: the folder DIR/no does not exist"],
            ..DEFAULT
        },
    ]
}

fn message_rows() -> Vec<Row> {
    let long = "k".repeat(100_000);
    let materials: String = (0..5000)
        .map(|i| format!("[materials.material{i}]\nalbedo = 0.5\n"))
        .collect();
    vec![
        Row {
            name: "unknown_key_of_100k_characters",
            scene: with(&format!("[render]\n{long} = 1\n")),
            stderr: &["SCENE:4:1: unknown field `kkkk", "...` (100000 characters)"],
            ..DEFAULT
        },
        Row {
            name: "sampler_name_of_100k_characters",
            scene: with(&format!("[render]\nsampler = \"{long}\"\n")),
            stderr: &["SCENE:4:11: ", "(100000 characters)", "`sobol`"],
            ..DEFAULT
        },
        Row {
            name: "material_name_of_100k_characters",
            scene: with(&format!(
                "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\nmaterial = \"{long}\"\n"
            )),
            stderr: &[
                "unknown material `kkkk",
                "(100000 characters); defined: `m`",
            ],
            ..DEFAULT
        },
        Row {
            name: "typo_among_5000_materials",
            scene: Some(leak(format!(
                "{materials}[[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"materail4321\"\n{}",
                camera!()
            ))),
            stderr: &[
                "unknown material `materail4321`; the nearest of the 5000 defined: ",
                "`material4321`",
            ],
            ..DEFAULT
        },
        Row {
            name: "a_date_is_called_a_date",
            scene: with("[[point_lights]]\nposition = [0, 5, 0]\nintensity = 1979-05-27\n"),
            stderr: &["SCENE:5:13: invalid type: date-time"],
            ..DEFAULT
        },
        Row {
            name: "duplicate_table_names_the_first",
            scene: with("[materials.m]\nalbedo = 0.2\n"),
            stderr: &[
                "SCENE:3:12: ",
                "duplicate table `[materials.m]`: it is already defined at line 1",
            ],
            ..DEFAULT
        },
        Row {
            name: "nul_byte",
            scene: with("[[point_lights]]\nposition = [0, 5, 0]\0\nintensity = 1\n"),
            stderr: &["SCENE:4:21: a NUL byte (U+0000) is not allowed in a TOML file"],
            ..DEFAULT
        },
        Row {
            name: "bom_does_not_shift_columns",
            scene: Some(leak(format!("\u{feff}radius = 1{}", camera!()))),
            stderr: &["SCENE:1:1: unknown field `radius`"],
            ..DEFAULT
        },
        Row {
            name: "negative_seed",
            scene: with("[render]\nseed = -1\n"),
            stderr: &[
                "SCENE:4:8: ",
                "expected a whole number from 0 to 18446744073709551615",
            ],
            ..DEFAULT
        },
    ]
}

#[test]
fn numbers_that_overflow_f32_downstream_are_refused_where_written() {
    run_rows(&overflow_rows());
}

#[test]
fn reads_are_bounded_and_outputs_never_replace_inputs() {
    run_rows(&read_and_output_rows());
}

#[test]
fn messages_stay_short_and_say_what_was_written() {
    run_rows(&message_rows());
}
