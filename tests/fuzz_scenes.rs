//! A seeded, bounded mutation fuzzer for the scene loader and the renderer.
//!
//! cargo-fuzz needs a nightly compiler, so this is a plain test instead:
//! every scene file in `scenes/` is mutated (bit flips, extreme numbers,
//! swapped, duplicated or deleted lines, truncations, stray characters),
//! each mutant goes through the scene loader, and each one that loads is
//! rendered at 4x4 pixels, 1 sample, by chapter 4's tracer (which renders
//! every effect of chapters 1 to 4, the lens's mutated fields included). The promise checked: no panic, no NaN
//! or infinite pixel, a short located error for what does not load, and
//! bounded time.
//!
//! `cargo test --workspace` runs a short fixed count. At length:
//!
//! ```sh
//! FUZZ_ITERATIONS=200000 FUZZ_SEED=7 cargo test --release -p reference-tests \
//!     --test checks fuzz_scenes:: -- --nocapture
//! ```
//!
//! A failure prints the seed and iteration of each bad mutant and the
//! mutant's first bytes. Every mutant has its own generator, seeded from
//! those two numbers, so the mutants are checked in parallel.

use common::render::{Progress, RenderSettings};
use common::scene::{MAX_SCENE_FILE_BYTES, Scene, read_bounded};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg32;
use rayon::prelude::*;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Mutants run by `cargo test` (a few seconds in the dev profile).
const DEFAULT_ITERATIONS: u64 = 20_000;
/// The longest a mutant may take to load and render.
const MAX_MUTANT_TIME: Duration = Duration::from_secs(10);
/// The longest error message accepted, in bytes.
const MAX_MESSAGE_BYTES: usize = 2000;

/// Numbers that sit on or beyond a limit of `f32`, of the scene format or of
/// the integer fields.
const EXTREMES: &[&str] = &[
    "0",
    "-0.0",
    "1e39",
    "-1e39",
    "3.4e38",
    "-3.4e38",
    "1e-45",
    "1e-50",
    // Beyond f64 itself: toml refuses the first, and reads the second as 0.
    "1e400",
    "-1e-400",
    "1e-30",
    "1e12",
    "1.1e12",
    "1e19",
    "-1",
    "1e7",
    "1e37",
    "nan",
    "inf",
    "-inf",
    "65536",
    "4294967296",
    "18446744073709551615",
    "99999999999999999999",
    "0.5",
    "180",
    "1e-3",
];

/// Characters that TOML treats specially, or forbids.
const STRAY: &[&str] = &[
    "[", "]", "[[", "\"", "=", "\0", "\u{feff}", "#", ",", "{", "}", "\n", "'", "\\", "é",
];

fn environment(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn corpus() -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
    let mut files = Vec::new();
    for folder in [root.clone(), root.join("tests")] {
        for entry in std::fs::read_dir(&folder).expect("the scenes folder") {
            let path = entry.expect("a folder entry").path();
            if path.extension().is_some_and(|e| e == "toml") {
                let text = std::fs::read_to_string(&path).expect("a scene file");
                files.push((path, text));
            }
        }
    }
    files.sort();
    assert!(files.len() >= 5, "the corpus is the course's scenes");
    files
}

/// Byte ranges of number-like tokens in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        if starts && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric()) {
            let start = i;
            i += 1;
            while i < bytes.len()
                && matches!(
                    bytes[i],
                    b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-' | b'_'
                )
            {
                i += 1;
            }
            found.push((start, i));
        } else {
            i += 1;
        }
    }
    found
}

fn pick<'a, T>(rng: &mut Pcg32, items: &'a [T]) -> &'a T {
    &items[rng.next_u32() as usize % items.len()]
}

/// One random edit of `bytes`.
fn mutate(rng: &mut Pcg32, bytes: &mut Vec<u8>) {
    let text = String::from_utf8_lossy(bytes).into_owned();
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let position = |rng: &mut Pcg32, len: usize| rng.next_u32() as usize % len.max(1);
    match rng.next_u32() % 8 {
        0 if !bytes.is_empty() => {
            let at = position(rng, bytes.len());
            bytes[at] ^= 1 << (rng.next_u32() % 8);
        }
        1 | 2 => {
            let spans = numbers(&text);
            if !spans.is_empty() {
                let (start, end) = *pick(rng, &spans);
                let mut out = text[..start].to_string();
                out.push_str(pick::<&str>(rng, EXTREMES));
                out.push_str(&text[end..]);
                *bytes = out.into_bytes();
            }
        }
        3 if lines.len() > 1 => {
            let (a, b) = (position(rng, lines.len()), position(rng, lines.len()));
            let mut lines = lines.clone();
            lines.swap(a, b);
            *bytes = lines.concat().into_bytes();
        }
        4 if !lines.is_empty() => {
            let (from, to) = (position(rng, lines.len()), position(rng, lines.len() + 1));
            let mut lines = lines.clone();
            lines.insert(to, lines[from]);
            *bytes = lines.concat().into_bytes();
        }
        5 if !lines.is_empty() => {
            let mut lines = lines.clone();
            lines.remove(position(rng, lines.len()));
            *bytes = lines.concat().into_bytes();
        }
        6 => bytes.truncate(position(rng, bytes.len())),
        _ => {
            let mut at = position(rng, bytes.len() + 1).min(bytes.len());
            while at > 0 && at < bytes.len() && (bytes[at] & 0xC0) == 0x80 {
                at -= 1;
            }
            let stray = pick(rng, STRAY).as_bytes().to_vec();
            bytes.splice(at..at, stray);
        }
    }
}

/// What went wrong with one mutant, if anything.
fn check(bytes: &[u8], path: &Path) -> Result<bool, String> {
    let text = match read_bounded(bytes, MAX_SCENE_FILE_BYTES, path) {
        Ok(text) => text,
        // Not UTF-8: refused, as it must be.
        Err(_) => return Ok(false),
    };
    let loaded = catch_unwind(|| Scene::parse(&text, path))
        .map_err(|_| "the loader panicked".to_string())?;
    let scene = match loaded {
        Ok(scene) => scene,
        Err(error) => {
            let message = error.to_string();
            if message.len() > MAX_MESSAGE_BYTES {
                return Err(format!("a {}-byte message", message.len()));
            }
            return Ok(false);
        }
    };
    let settings = RenderSettings {
        width: 4,
        height: 4,
        spp: 1,
        // Depth is bounded so that a mutant cannot ask for the exponential
        // Whitted tree of 64 glass bounces; the depth limit has its own tests.
        max_depth: scene.settings.max_depth.min(4),
        ..scene.settings
    };
    settings
        .check()
        .map_err(|e| format!("tiny settings refused: {e}"))?;
    let render = catch_unwind(AssertUnwindSafe(|| {
        depth_of_field::render(&scene, &settings, Progress::Quiet)
    }))
    .map_err(|_| "the renderer panicked".to_string())?;
    if let Some(pixel) = render.film.pixels.iter().find(|p| !p.is_finite()) {
        return Err(format!("a pixel is {pixel}"));
    }
    // The film keeps pixels finite by repairing samples, so the samples are
    // what show a tracer's NaN.
    if render.repairs.undefined > 0 {
        return Err(format!("{} samples were NaN", render.repairs.undefined));
    }
    Ok(true)
}

#[test]
fn mutated_scenes_load_or_fail_cleanly_and_render_finite() {
    let iterations = environment("FUZZ_ITERATIONS", DEFAULT_ITERATIONS);
    let seed = environment("FUZZ_SEED", 1);
    let corpus = corpus();
    // Each mutant draws from its own generator, seeded from the seed and its
    // iteration: the mutants are checked side by side on every core, and a
    // failure's seed and iteration name its mutant on their own.
    let outcomes: Vec<(Duration, Result<bool, String>)> = (0..iterations)
        .into_par_iter()
        .map(|iteration| {
            let mut rng = Pcg32::seed_from_u64(seed.rotate_left(40) ^ iteration);
            let (path, text) = pick(&mut rng, &corpus);
            let mut bytes = text.clone().into_bytes();
            for _ in 0..1 + rng.next_u32() % 3 {
                mutate(&mut rng, &mut bytes);
            }
            let start = Instant::now();
            let result = check(&bytes, path);
            let elapsed = start.elapsed();
            let result = result
                .and_then(|ok| {
                    if elapsed > MAX_MUTANT_TIME {
                        Err(format!("it took {elapsed:?}"))
                    } else {
                        Ok(ok)
                    }
                })
                .map_err(|problem| {
                    format!(
                        "seed {seed}, iteration {iteration}, from {}: {problem}\n{}",
                        path.display(),
                        String::from_utf8_lossy(&bytes[..bytes.len().min(400)])
                    )
                });
            (elapsed, result)
        })
        .collect();
    let (mut rendered, mut refused) = (0u64, 0u64);
    let mut slowest = Duration::ZERO;
    let mut failures = Vec::new();
    for (elapsed, result) in outcomes {
        slowest = slowest.max(elapsed);
        match result {
            Ok(true) => rendered += 1,
            Ok(false) => refused += 1,
            Err(failure) if failures.len() < 10 => failures.push(failure),
            Err(_) => {}
        }
    }
    eprintln!(
        "fuzz_scenes: {iterations} mutants (seed {seed}): {rendered} loaded and rendered, \
         {refused} refused, slowest {slowest:?}"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // A fuzzer that never gets past the loader tests only the loader.
    assert!(rendered > iterations / 20, "only {rendered} mutants loaded");
}
