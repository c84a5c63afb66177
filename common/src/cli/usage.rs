//! Command-line arguments, parsed so that clap's errors echo no control
//! character (chapter 1).
//!
//! clap repeats an unknown flag or a bad value as it was typed. A control
//! character in it (an escape sequence pasted by mistake, or put there by
//! a script) would then reach the terminal, which may obey it: clear the
//! screen, retitle the window. Every binary of the course, the chapters'
//! and the tools', therefore parses its arguments through [`parsed`] or
//! [`matched`]. They print clap's usage errors escaped, as every other
//! message is (`crate::printable`), with clap's own status (2). For that
//! the messages are made without clap's colours, whose escape sequences
//! could not be told from the user's.

use clap::builder::Styles;
use clap::error::ErrorKind;
use clap::{ArgMatches, Command, Parser};

/// The arguments of this process as `T`, or the end of the program with
/// clap's message (help, version or a usage error).
pub fn parsed<T: Parser>() -> T {
    let matches = matched(T::command());
    T::from_arg_matches(&matches).unwrap_or_else(|error| exit_with(error))
}

/// [`parsed`], for a command built at run time.
pub fn matched(command: Command) -> ArgMatches {
    command
        .styles(Styles::plain())
        .try_get_matches()
        .unwrap_or_else(|error| exit_with(error))
}

/// Prints `error` and exits with its status: help and the version as clap
/// prints them (they echo nothing of the user's), a usage error escaped.
pub fn exit_with(error: clap::Error) -> ! {
    match error.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => error.exit(),
        _ => {
            let message = error.render().ansi().to_string();
            eprint!("{}", crate::printable::printable_lines(&message));
            std::process::exit(error.exit_code())
        }
    }
}

/// Parses a count or a size given on the command line (`--spp 16`). Rust's
/// own parser, which clap would call, says "invalid digit found in string"
/// of `-1` and of `16x` alike; this says what was expected. The flag's own
/// range (1 to 65536 samples, say) is checked with the scene's values,
/// which may set the same settings. A flag parsed by it must allow
/// negative numbers, or clap takes `-1` for a flag of its own and suggests
/// writing `-- -1`, which would pass it as the scene's path.
pub fn whole_number<T>(text: &str) -> Result<T, String>
where
    T: std::str::FromStr<Err = std::num::ParseIntError> + num_traits::Bounded + std::fmt::Display,
{
    use std::num::IntErrorKind;
    text.parse::<T>().map_err(|error| match error.kind() {
        IntErrorKind::Empty => "expected a whole number, got nothing".to_string(),
        IntErrorKind::PosOverflow => {
            format!("{text} is too large: it can be at most {}", T::max_value())
        }
        _ if text.starts_with('-') => "expected a whole number, not a negative one".to_string(),
        _ => "expected a whole number, written in the digits 0 to 9".to_string(),
    })
}

/// Parses a length or another real number given on the command line
/// (`--aperture-radius 0.05`). Rust's parser says "invalid float literal"
/// of `0,05`, and reads `1e40` as infinity, which the flag's range check
/// would then report as "got inf", a value nobody typed. `nan` and `inf`,
/// written as such, pass through to that check.
pub fn real_number(text: &str) -> Result<f32, String> {
    let value: f32 = text
        .trim()
        .parse()
        .map_err(|_| "expected a number, such as 0.05 or 2e-3".to_string())?;
    let written_infinite = text.trim().trim_start_matches(['+', '-']).to_lowercase();
    if value.is_infinite() && !matches!(written_infinite.as_str(), "inf" | "infinity") {
        return Err(format!(
            "{} is too large: it is read as a 32-bit float, whose largest magnitude is {:e}",
            text.trim(),
            f32::MAX
        ));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_say_what_was_expected() {
        assert_eq!(whole_number::<u32>("16"), Ok(16));
        let refused = |text: &str| whole_number::<u32>(text).unwrap_err();
        assert_eq!(refused("-1"), "expected a whole number, not a negative one");
        assert_eq!(
            refused("16x"),
            "expected a whole number, written in the digits 0 to 9"
        );
        assert_eq!(refused(""), "expected a whole number, got nothing");
        assert_eq!(
            refused("99999999999"),
            "99999999999 is too large: it can be at most 4294967295"
        );
    }

    #[test]
    fn real_numbers_beyond_f32_are_refused_as_written() {
        assert_eq!(real_number("0.05"), Ok(0.05));
        assert_eq!(real_number("-1"), Ok(-1.0));
        // Written as such, infinity and NaN reach the flag's range check.
        assert_eq!(real_number("inf"), Ok(f32::INFINITY));
        assert!(real_number("nan").unwrap().is_nan());
        assert!(
            real_number("1e40")
                .unwrap_err()
                .starts_with("1e40 is too large")
        );
        assert!(
            real_number("-1e40")
                .unwrap_err()
                .starts_with("-1e40 is too large")
        );
        assert_eq!(
            real_number("0,05").unwrap_err(),
            "expected a number, such as 0.05 or 2e-3"
        );
    }
}
