//! A chapter's binary and flags, as its tests drive them (chapter 2 on,
//! whose binaries have flags of their own).

use std::path::Path;
use std::process::Command;

/// Runs the chapter binary `binary` (from `env!("CARGO_BIN_EXE_…")`) on
/// `scene` at 8 x 6 pixels and 1 spp with `flags`, into a temporary image
/// it then removes: its exit code and its standard error.
pub fn run_tiny_render(binary: &str, scene: &Path, flags: &[&str]) -> (Option<i32>, String) {
    let name = Path::new(binary)
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default();
    let out = std::env::temp_dir().join(format!("{name}-tiny-{}.png", std::process::id()));
    let output = Command::new(binary)
        .arg(scene)
        .arg("-o")
        .arg(&out)
        .args(["--width", "8", "--height", "6", "--spp", "1"])
        .args(flags)
        .output()
        .expect("the binary runs");
    let _ = std::fs::remove_file(&out);
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A chapter's own flags `F`, parsed from `flags` as its binary `binary`
/// would parse them; panics with clap's message if they are refused.
pub fn parse_flags<F: clap::Args + clap::FromArgMatches>(
    binary: &'static str,
    flags: &[&str],
) -> F {
    try_parse_flags(binary, flags).unwrap_or_else(|e| panic!("{e}"))
}

/// [`parse_flags`], or clap's message if the flags are refused.
pub fn try_parse_flags<F: clap::Args + clap::FromArgMatches>(
    binary: &'static str,
    flags: &[&str],
) -> Result<F, String> {
    let command = crate::cli::usage::course_command(F::augment_args(clap::Command::new(binary)));
    let matches = command
        .try_get_matches_from(std::iter::once(binary).chain(flags.iter().copied()))
        .map_err(|e| e.to_string())?;
    F::from_arg_matches(&matches).map_err(|e| e.to_string())
}
