//! The harness of the bad-input tables: the real `whitted` binary is run
//! on each [`Row`]'s scene and command line, in a fresh folder, and what it
//! printed, returned and left behind is checked. Shared by `bad_input.rs`
//! (the format, the file and the command line) and `bad_input_limits.rs`
//! (the numeric and size limits, and outputs that would clobber inputs).
//! A run that has not exited after [`TIME_LIMIT`] is killed and fails its
//! row: bad input must never hang the program.
#![allow(dead_code)]
use common::printable::shortened_path;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

/// How long one run may take: the rows render 8 x 6 pixels, in well under
/// a second each; a run still going after this has hung.
pub const TIME_LIMIT: Duration = Duration::from_secs(60);

/// A camera that sees the scene of [`valid!`]; appended to scenes whose
/// rows are about something else, so that line numbers count from the
/// row's own text.
#[macro_export]
macro_rules! camera {
    () => {
        "\n[camera]\neye = [0, 1, -5]\nlook_at = [0, 1, 0]\nfov = 40\n"
    };
}

/// A small scene that renders.
#[macro_export]
macro_rules! valid {
    () => {
        concat!(
            "[materials.m]\nalbedo = 0.5\n\
             [[spheres]]\ncenter = [0, 1, 0]\nradius = 1\nmaterial = \"m\"\n\
             [[point_lights]]\nposition = [0, 5, -5]\nintensity = 10\n",
            camera!()
        )
    };
}

/// One run of the binary and what it must do.
pub struct Row {
    /// Names the row, its folder and its scene file (`NAME.toml`).
    pub name: &'static str,
    /// The scene file's text, or `None` to write no scene file.
    pub scene: Option<&'static str>,
    /// Other files to put beside the scene, with their contents.
    pub files: &'static [(&'static str, Content)],
    /// The command line after the program name.
    pub args: &'static [&'static str],
    /// The exit status expected.
    pub code: i32,
    /// Fragments stderr must contain.
    pub stderr: &'static [&'static str],
    /// For a successful run, the image file expected in the folder.
    pub writes: Option<&'static str>,
    /// Text written to the binary's standard input, a pipe; with `None`
    /// standard input is empty (`/dev/null`).
    pub stdin: Option<&'static str>,
}

/// The contents of an extra file.
#[derive(Clone, Copy)]
pub enum Content {
    Bytes(&'static [u8]),
    /// The course's texture `scenes/textures/grid.png`.
    GridPng,
    /// The first bytes of `grid.png`: a valid signature, then nothing.
    TruncatedGridPng,
    /// `grid.png` with a byte of its header (the width) changed, so that
    /// the header's checksum no longer matches.
    DamagedGridPng,
    /// A PNG whose header claims 100000 x 100000 pixels.
    HugePngHeader,
    /// A sparse file of 17 MiB, over the scene file limit.
    Sparse17MiB,
    /// `x = [[[[...]]]]`, nested 100 000 deep, on one line.
    DeepNesting,
    /// A valid 2x2 linear OpenEXR image.
    Exr,
    /// A named pipe (FIFO) that nothing writes to.
    NamedPipe,
}

/// Renders the scene tiny and quietly into `DIR/out.png`.
pub const SMALL: &[&str] = &[
    "SCENE",
    "-o",
    "DIR/out.png",
    "--width",
    "8",
    "--height",
    "6",
    "--spp",
    "1",
    "--quiet",
];

pub const DEFAULT: Row = Row {
    name: "",
    scene: Some(valid!()),
    files: &[],
    args: SMALL,
    code: 1,
    stderr: &[],
    writes: None,
    stdin: None,
};

fn grid_png() -> Vec<u8> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/textures/grid.png");
    fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A PNG signature and a well-formed header for a 100000 x 100000 RGB
/// image, and no pixel data.
fn huge_png_header() -> Vec<u8> {
    let mut chunk = b"IHDR".to_vec();
    chunk.extend(100_000u32.to_be_bytes());
    chunk.extend(100_000u32.to_be_bytes());
    chunk.extend([8, 2, 0, 0, 0]); // 8-bit RGB, deflate, no filter, no interlace
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(13u32.to_be_bytes());
    png.extend(&chunk);
    png.extend(crc32fast::hash(&chunk).to_be_bytes());
    png
}

fn write_content(path: &Path, content: Content) {
    if let Some(parent) = path.parent() {
        fs::create_dir_all(parent).unwrap();
    }
    match content {
        Content::Bytes(bytes) => fs::write(path, bytes).unwrap(),
        Content::GridPng => fs::write(path, grid_png()).unwrap(),
        Content::Exr => {
            let pixels = [common::math::Vec3A::splat(2.0); 4];
            let bytes = common::image_io::encode_linear_image(
                2,
                2,
                &pixels,
                common::image_io::ImageFormat::Exr,
            );
            fs::write(path, bytes.unwrap()).unwrap()
        }
        Content::TruncatedGridPng => fs::write(path, &grid_png()[..60]).unwrap(),
        Content::DamagedGridPng => {
            let mut bytes = grid_png();
            // Bytes 16 to 19 are the IHDR chunk's width.
            bytes[18] ^= 0x40;
            fs::write(path, bytes).unwrap()
        }
        Content::HugePngHeader => fs::write(path, huge_png_header()).unwrap(),
        Content::Sparse17MiB => fs::File::create(path)
            .and_then(|file| file.set_len(17 << 20))
            .unwrap(),
        Content::NamedPipe => {
            let made = Command::new("mkfifo").arg(path).status();
            assert!(made.is_ok_and(|status| status.success()), "mkfifo failed");
        }
        Content::DeepNesting => {
            let depth = 100_000;
            let text = format!("x = {}{}\n", "[".repeat(depth), "]".repeat(depth));
            fs::write(path, text).unwrap()
        }
    }
}

/// Every file under `folder`, as paths relative to it, sorted.
fn files_under(folder: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![folder.to_path_buf()];
    while let Some(current) = pending.pop() {
        for entry in fs::read_dir(&current).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else {
                found.push(path.strip_prefix(folder).unwrap().to_path_buf());
            }
        }
    }
    found.sort();
    found
}

/// The contents of `path` if it is a regular file: reading a named pipe
/// would wait for a writer.
fn regular_contents(path: &Path) -> Option<Vec<u8>> {
    let regular = fs::symlink_metadata(path).is_ok_and(|m| m.is_file());
    regular.then(|| fs::read(path).unwrap())
}

/// Runs `command` with `stdin` on its standard input, collecting what it
/// prints; an error if it is still running after [`TIME_LIMIT`], when it is
/// killed.
fn run_with_time_limit(
    mut command: Command,
    stdin: Option<&'static str>,
) -> Result<Output, String> {
    let mut child = command
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the whitted binary runs");
    if let (Some(text), Some(mut input)) = (stdin, child.stdin.take()) {
        std::thread::spawn(move || input.write_all(text.as_bytes()));
    }
    let pid = child.id();
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || sender.send(child.wait_with_output()));
    match receiver.recv_timeout(TIME_LIMIT) {
        Ok(output) => Ok(output.expect("the whitted binary's output")),
        Err(_) => {
            let _ = Command::new("kill")
                .args(["-KILL", &pid.to_string()])
                .status();
            Err(format!(
                "still running after {TIME_LIMIT:?}: it hung, and was killed"
            ))
        }
    }
}

/// Runs one row; returns what went wrong, if anything.
pub fn check(row: &Row) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!(
        "whitted-bad-input-{}-{}",
        std::process::id(),
        row.name
    ));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    let scene = dir.join(format!("{}.toml", row.name));
    if let Some(text) = row.scene {
        fs::write(&scene, text).unwrap();
    }
    for (name, content) in row.files {
        write_content(&dir.join(name), *content);
    }
    let before = files_under(&dir);
    let contents_before: Vec<Option<Vec<u8>>> = before
        .iter()
        .map(|f| regular_contents(&dir.join(f)))
        .collect();

    let (dir_text, scene_text) = (dir.display().to_string(), scene.display().to_string());
    let substitute = |text: &str| text.replace("SCENE", &scene_text).replace("DIR", &dir_text);
    // Messages echo each part of a path cut to 60 characters, and the
    // row's folder and scene are named after the row.
    let (dir_echoed, scene_echoed) = (shortened_path(&dir), shortened_path(&scene));
    let echoed = |text: &str| {
        text.replace("SCENE", &scene_echoed)
            .replace("DIR", &dir_echoed)
    };
    let mut command = Command::new(env!("CARGO_BIN_EXE_whitted"));
    command
        .args(row.args.iter().map(|arg| substitute(arg)))
        .current_dir(&dir);
    let output = match run_with_time_limit(command, row.stdin) {
        Ok(output) => output,
        Err(problem) => {
            let _ = fs::remove_dir_all(&dir);
            return Err(format!("{}: {problem}", row.name));
        }
    };
    let stderr = String::from_utf8_lossy(&output.stderr);

    let mut problems = Vec::new();
    if output.status.code() != Some(row.code) {
        problems.push(format!(
            "exit status {:?}, expected {}",
            output.status.code(),
            row.code
        ));
    }
    // Bytes of a file that is not UTF-8 must not be echoed raw.
    if std::str::from_utf8(&output.stderr).is_err() {
        problems.push("stderr is not UTF-8 text".into());
    }
    if stderr.contains("panicked") {
        problems.push("it panicked".into());
    }
    for fragment in row.stderr {
        let fragment = echoed(fragment);
        if !stderr.contains(&fragment) {
            problems.push(format!("stderr lacks {fragment:?}"));
        }
    }
    // No control character reaches the terminal, whatever file, name or
    // path a message echoes: each is shown escaped (`\u{1b}`).
    if let Some(c) = stderr.chars().find(|&c| c.is_control() && c != '\n') {
        problems.push(format!("stderr holds the raw control character {c:?}"));
    }
    // Messages stay short however long the offending line is.
    if stderr.len() > 2_000 {
        problems.push(format!("stderr is {} bytes long", stderr.len()));
    }
    let mut expected_files = before.clone();
    if let Some(image) = row.writes {
        expected_files.push(PathBuf::from(image));
        expected_files.sort();
        let written = fs::read(dir.join(image)).unwrap_or_default();
        let magic: &[u8] = if image.ends_with(".png") {
            b"\x89PNG"
        } else {
            b"\x76\x2f\x31\x01"
        };
        if !written.starts_with(magic) {
            problems.push(format!("{image} is not a {} file", &image[4..]));
        }
    }
    let after = files_under(&dir);
    if after != expected_files {
        problems.push(format!(
            "the folder holds {after:?}, expected {expected_files:?}"
        ));
    }
    for (file, old) in before.iter().zip(&contents_before) {
        if regular_contents(&dir.join(file)) != *old {
            problems.push(format!("{} was changed", file.display()));
        }
    }

    let _ = fs::remove_dir_all(&dir);
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: {}\n  stderr: {}",
            row.name,
            problems.join("; "),
            stderr.trim_end().replace('\n', "\n          ")
        ))
    }
}

/// Runs every row and fails with the list of rows that went wrong.
pub fn run_rows(rows: &[Row]) {
    let mut names: Vec<&str> = rows.iter().map(|row| row.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), rows.len(), "row names must be unique");

    let failures: Vec<String> = rows.iter().filter_map(|row| check(row).err()).collect();
    assert!(
        failures.is_empty(),
        "{} of {} rows failed:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}
