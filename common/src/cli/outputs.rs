//! Checking output paths before a render (chapter 1).
//!
//! A render can take minutes; an output path that cannot be written, or
//! that names one of the render's own inputs, should be refused before it
//! starts, not after. Paths are compared as the files they name, not as
//! text: `./scene.toml`, `scene.toml` and a symbolic link to it are the same
//! file, and so is a hard link (same device and inode), and a path that does
//! not exist yet is resolved through its folder.

use crate::image_io::{ImageFormat, check_can_write, folder_of};
use crate::printable::shortened_path;
use std::path::{Path, PathBuf};

/// The absolute, symlink-free path `path` names, or would name once
/// created: its folder resolved, with its file name appended.
fn resolved(path: &Path) -> Option<PathBuf> {
    if let Ok(existing) = path.canonicalize() {
        return Some(existing);
    }
    Some(folder_of(path).canonicalize().ok()?.join(path.file_name()?))
}

/// True if `a` and `b` name the same file, existing or not.
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    if let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) {
        use std::os::unix::fs::MetadataExt;
        if (ma.dev(), ma.ino()) == (mb.dev(), mb.ino()) {
            return true;
        }
    }
    match (resolved(a), resolved(b)) {
        (Some(a), Some(b)) => a == b,
        _ => false,
    }
}

/// `output` must be a file name (no trailing `/`) in a folder that exists,
/// not an existing folder, and a name the file system accepts in a folder
/// this process may write.
fn check_writable(flag: &str, output: &Path) -> Result<(), String> {
    let text = output.as_os_str().to_string_lossy();
    if text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) {
        return Err(format!(
            "{flag} {}: the trailing `/` names a folder; name an image file, such as \
             {}",
            shortened_path(output),
            shortened_path(Path::new(
                text.trim_end_matches(['/', std::path::MAIN_SEPARATOR])
            ))
        ));
    }
    let folder = folder_of(output);
    if !folder.exists() {
        return Err(format!(
            "cannot write {}: the folder {} does not exist",
            shortened_path(output),
            shortened_path(folder)
        ));
    }
    if !folder.is_dir() {
        return Err(format!(
            "cannot write {}: {} is a file, not a folder",
            shortened_path(output),
            shortened_path(folder)
        ));
    }
    if output.is_dir() {
        return Err(format!(
            "cannot write {}: it is a folder; name an image file inside it",
            shortened_path(output)
        ));
    }
    // A name too long for the file system, or a folder this process may
    // not create files in: found now, not after the render.
    check_can_write(output)
}

/// Creates `folder`, where a tool writes its figures or reports, if need
/// be, and checks that `file` can be written in it: before the tool's work,
/// which may take an hour, rather than after it.
pub fn prepare_tool_folder(folder: &Path, file: &str) -> Result<(), String> {
    if folder.exists() && !folder.is_dir() {
        return Err(format!(
            "cannot write into {}: it is a file, not a folder",
            shortened_path(folder)
        ));
    }
    std::fs::create_dir_all(folder).map_err(|e| {
        format!(
            "cannot create the folder {}: {}",
            shortened_path(folder),
            crate::os_errors::problem(&e)
        )
    })?;
    check_can_write(&folder.join(file))
}

/// Checks an image that a tool writes beside what it reads (`compare`'s
/// `--difference`), as [`check_outputs`] checks a render's: writable, of a
/// known format, and none of `inputs`, which it would destroy.
pub fn check_tool_output(flag: &str, output: &Path, inputs: &[&Path]) -> Result<(), String> {
    check_writable(flag, output)?;
    if let Some(input) = inputs.iter().find(|input| same_file(output, input)) {
        return Err(format!(
            "{flag} {} names {}, one of the images read; writing it would destroy it",
            shortened_path(output),
            shortened_path(input)
        ));
    }
    ImageFormat::from_path(output).map(|_| ())
}

/// Checks the image path `output` and the optional `variance` path: each
/// writable, of the right format, different from each other and from every
/// one of `inputs`.
pub fn check_outputs(
    output: &Path,
    variance: Option<&Path>,
    inputs: &[&Path],
) -> Result<(), String> {
    check_writable("-o", output)?;
    let mut outputs = vec![("-o", output)];
    if let Some(path) = variance {
        check_writable("--variance", path)?;
        if same_file(output, path) {
            return Err(format!(
                "-o {} and --variance {} name the same file; the variance would replace the \
                 image",
                shortened_path(output),
                shortened_path(path)
            ));
        }
        outputs.push(("--variance", path));
    }
    // Before the formats: `-o scene.toml` is above all a lost scene.
    for &(flag, path) in &outputs {
        if let Some(input) = inputs.iter().find(|input| same_file(path, input)) {
            return Err(format!(
                "{flag} {} names {}, an input of this render; writing it would destroy it",
                shortened_path(path),
                shortened_path(input)
            ));
        }
    }
    ImageFormat::from_path(output)?;
    if let Some(path) = variance
        && ImageFormat::from_path(path)? != ImageFormat::Exr
    {
        return Err(format!(
            "--variance {}: the variance image must be an .exr file",
            shortened_path(path)
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fs;

    /// A tool's folder is made if missing, and refused, in words, if it is
    /// a file or lies under one (the tools said "Not a directory (os error
    /// 20)" or "File exists (os error 17)").
    #[test]
    fn a_tool_folder_is_made_or_refused_in_words() {
        let dir = std::env::temp_dir().join(format!("drt-tool-folder-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        let nested = dir.join("a/b");
        assert_eq!(prepare_tool_folder(&nested, "out.md"), Ok(()));
        assert!(nested.is_dir());
        let file = dir.join("file");
        fs::write(&file, "x").unwrap();
        let message = prepare_tool_folder(&file, "out.md").unwrap_err();
        assert!(message.ends_with("it is a file, not a folder"), "{message}");
        let message = prepare_tool_folder(&file.join("under"), "out.md").unwrap_err();
        assert!(
            message.ends_with("a part of the path is a file, not a folder"),
            "{message}"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn outputs_that_name_inputs_or_folders_are_refused() {
        let dir = std::env::temp_dir().join(format!("drt-outputs-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let scene = dir.join("scene.toml");
        fs::write(&scene, "x").unwrap();
        let check = |output: PathBuf, variance: Option<PathBuf>| {
            check_outputs(&output, variance.as_deref(), &[&scene])
        };
        assert_eq!(check(dir.join("out.png"), Some(dir.join("v.exr"))), Ok(()));
        // The scene under another spelling, and a hard link to it.
        let same = dir.join(".").join("scene.toml");
        let error = check_outputs(&same, None, &[&scene]).unwrap_err();
        assert!(error.contains("an input of this render"), "{error}");
        let error = check(dir.join("out.exr"), Some(scene.clone())).unwrap_err();
        assert!(
            error.contains("--variance") && error.contains("an input"),
            "{error}"
        );
        let error = check(dir.join("out.exr"), Some(dir.join("v.png"))).unwrap_err();
        assert!(error.contains("an .exr file"), "{error}");
        fs::hard_link(&scene, dir.join("link.exr")).unwrap();
        let error = check(dir.join("out.png"), Some(dir.join("link.exr"))).unwrap_err();
        assert!(error.contains("an input"), "{error}");
        // The image and the variance in one (not yet existing) file.
        fs::create_dir_all(dir.join("sub")).unwrap();
        let error = check(dir.join("a.exr"), Some(dir.join("sub/../a.exr"))).unwrap_err();
        assert!(error.contains("name the same file"), "{error}");
        let error = check(dir.join("new.png/"), None).unwrap_err();
        assert!(error.contains("trailing `/`"), "{error}");
        let error = check(dir.join("missing/out.png"), None).unwrap_err();
        assert!(error.contains("does not exist"), "{error}");
        fs::remove_dir_all(&dir).unwrap();
    }
}
