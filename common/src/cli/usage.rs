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
    course_command(command)
        .try_get_matches()
        .unwrap_or_else(|error| exit_with(error))
}

/// `command` as every binary of the course parses it: without clap's
/// colours, and taking a value that looks like a negative number
/// (`--width -5`) as the flag's value, for the flag's own parser to refuse
/// in words ([`whole_number`]). Left to clap, `-5` would be an unknown flag
/// of its own, and clap would suggest writing `-- -5`, which would pass it
/// as the scene's path. A flag whose value is a number takes any value
/// that starts with a hyphen: `--aperture-radius -inf` is then refused by
/// the flag's range check, not as an unknown flag `-i`, and
/// `--spp --quiet` as "expected a whole number". A flag that names a file
/// does not, so that `-o --quiet` cannot write a file named `--quiet`.
/// Tests that parse a chapter's flags go through it too
/// (`check::try_parse_flags`), so they parse as the binary does.
pub fn course_command(command: Command) -> Command {
    command.styles(Styles::plain()).mut_args(|arg| {
        // clap allows negative numbers only on flags that take a value.
        if !arg.get_action().takes_values() {
            arg
        } else if takes_a_number(&arg) {
            arg.allow_hyphen_values(true)
        } else {
            arg.allow_negative_numbers(true)
        }
    })
}

/// True if `arg`'s value is parsed into one of Rust's number types.
fn takes_a_number(arg: &clap::Arg) -> bool {
    use std::any::TypeId;
    let parsed = arg.get_value_parser().type_id();
    [
        TypeId::of::<f32>(),
        TypeId::of::<f64>(),
        TypeId::of::<u8>(),
        TypeId::of::<u16>(),
        TypeId::of::<u32>(),
        TypeId::of::<u64>(),
        TypeId::of::<usize>(),
        TypeId::of::<i32>(),
        TypeId::of::<i64>(),
    ]
    .iter()
    .any(|number| parsed == *number)
}

/// Prints `error` and exits with its status: help and the version as clap
/// prints them (they echo nothing of the user's), a usage error escaped.
/// Help asked for goes to standard output through [`crate::say!`], not
/// clap's own printing, which ignores a failed write: `--help > /dev/full`
/// exited 0 having printed nothing.
pub fn exit_with(error: clap::Error) -> ! {
    match error.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion if !error.use_stderr() => {
            let text = error.render().to_string();
            crate::say!("{}", text.trim_end_matches('\n'));
            std::process::exit(error.exit_code())
        }
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => error.exit(),
        _ => {
            let message = error.render().ansi().to_string();
            crate::tell!("{}", crate::printable::printable_lines(&message).trim_end());
            std::process::exit(error.exit_code())
        }
    }
}

/// Parses a count or a size given on the command line (`--spp 16`). Rust's
/// own parser, which clap would call, says "invalid digit found in string"
/// of `-1` and of `16x` alike; this says what was expected. The flag's own
/// range (1 to 65536 samples, say) is checked with the scene's values,
/// which may set the same settings. A negative number reaches it because
/// every command allows them ([`course_command`]).
pub fn whole_number<T>(text: &str) -> Result<T, String>
where
    T: std::str::FromStr<Err = std::num::ParseIntError> + num_traits::Bounded + std::fmt::Display,
{
    parse_whole_number(text, || format!("it can be at most {}", T::max_value()))
}

/// [`whole_number`] for the render setting `name` (`--spp`): a number too
/// large for its type is told the values the setting allows
/// ([`crate::render::allowed_values`]), "expected a whole number from 1 to
/// 65536", not its type's largest, which the setting would refuse too.
pub fn setting_number(
    name: &'static str,
) -> impl Fn(&str) -> Result<u32, String> + Clone + Send + Sync + 'static {
    // A misspelt name would fall back to the type's range: every test that
    // parses a command line builds this parser, and says so.
    debug_assert!(
        crate::render::allowed_values(name).is_some(),
        "`{name}` is not a whole-number render setting"
    );
    move |text| {
        parse_whole_number(text, || match crate::render::allowed_values(name) {
            Some(allowed) => format!("expected {allowed}"),
            None => format!("it can be at most {}", u32::MAX),
        })
    }
}

/// [`whole_number`], with `too_large` saying what to write instead of a
/// number beyond the type.
fn parse_whole_number<T>(text: &str, too_large: impl FnOnce() -> String) -> Result<T, String>
where
    T: std::str::FromStr<Err = std::num::ParseIntError>,
{
    use std::num::IntErrorKind;
    text.parse::<T>().map_err(|error| match error.kind() {
        IntErrorKind::Empty => "expected a whole number, got nothing".to_string(),
        IntErrorKind::PosOverflow => format!("{text} is too large: {}", too_large()),
        _ if is_a_flag(text) => format!("expected a whole number, {}", flag_instead(text)),
        _ if text.starts_with('-') && text[1..].bytes().all(|b| b.is_ascii_digit()) => {
            "expected a whole number, not a negative one".to_string()
        }
        _ => "expected a whole number, written in the digits 0 to 9".to_string(),
    })
}

/// [`whole_number`] within `low..=high`, for a flag whose range is its own
/// (a tool's `--runs`): "must be between 1 and 100, got 0". clap's own
/// range check says Rust's "invalid digit found in string" of a word.
pub fn whole_number_between<T>(
    low: T,
    high: T,
) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static
where
    T: std::str::FromStr<Err = std::num::ParseIntError>
        + num_traits::Bounded
        + std::fmt::Display
        + PartialOrd
        + Copy
        + Send
        + Sync
        + 'static,
{
    move |text| {
        let value = whole_number::<T>(text)?;
        if value < low || value > high {
            return Err(format!("must be between {low} and {high}, got {value}"));
        }
        Ok(value)
    }
}

/// True if a number flag's value is the next flag (`--spp --quiet`): the
/// flag's own value was left out.
fn is_a_flag(text: &str) -> bool {
    text.starts_with("--")
}

/// What the message says of a flag found where a number was expected.
fn flag_instead(text: &str) -> String {
    format!("but {text} is a flag: the value is missing")
}

/// Parses a length or another real number given on the command line
/// (`--aperture-radius 0.05`). Rust's parser says "invalid float literal"
/// of `0,05`, and reads `1e40` as infinity, which the flag's range check
/// would then report as "got inf", a value nobody typed. `nan` and `inf`,
/// written as such, pass through to that check.
pub fn real_number<T>(text: &str) -> Result<T, String>
where
    T: std::str::FromStr + num_traits::Float + std::fmt::LowerExp,
{
    if is_a_flag(text) {
        return Err(format!("expected a number, {}", flag_instead(text)));
    }
    let value: T = text
        .trim()
        .parse()
        .map_err(|_| "expected a number, such as 0.05 or 2e-3".to_string())?;
    let written_infinite = text.trim().trim_start_matches(['+', '-']).to_lowercase();
    if value.is_infinite() && !matches!(written_infinite.as_str(), "inf" | "infinity") {
        return Err(format!(
            "{} is too large: it is read as a {}-bit float, whose largest magnitude is {:e}",
            text.trim(),
            8 * std::mem::size_of::<T>(),
            T::max_value()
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
            refused("-inf"),
            "expected a whole number, written in the digits 0 to 9"
        );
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
    fn a_setting_too_large_for_its_type_is_told_its_own_range() {
        assert_eq!(setting_number("spp")("16"), Ok(16));
        assert_eq!(
            setting_number("lens_samples")("99999999999").unwrap_err(),
            "99999999999 is too large: expected a perfect square from 1 to 65536"
        );
        assert_eq!(
            setting_number("spp")("-1").unwrap_err(),
            "expected a whole number, not a negative one"
        );
    }

    /// `--sampler fixed-pattern` as well as `fixed_pattern`: flags are
    /// spelt with hyphens, and a learner spells their values the same way.
    #[test]
    fn names_of_two_words_take_a_hyphen_too() {
        use crate::light::LightSampling;
        use crate::render::TimeScheme;
        use crate::sampling::{SamplerKind, ShadowJitter};
        use clap::ValueEnum;
        assert_eq!(
            SamplerKind::from_str("fixed-pattern", false),
            Ok(SamplerKind::FixedPattern)
        );
        assert_eq!(
            LightSampling::from_str("solid-angle", false),
            Ok(LightSampling::SolidAngle)
        );
        assert_eq!(
            TimeScheme::from_str("shared-pattern", false),
            Ok(TimeScheme::SharedPattern)
        );
        for (name, jitter) in [
            ("random-jitter", ShadowJitter::RandomJitter),
            ("constant-jitter", ShadowJitter::ConstantJitter),
        ] {
            assert_eq!(ShadowJitter::from_str(name, false), Ok(jitter));
        }
        // The names messages list stay the scene format's own.
        let listed = SamplerKind::FixedPattern.to_possible_value().unwrap();
        assert_eq!(listed.get_name(), "fixed_pattern");
    }

    #[test]
    fn counts_with_a_range_say_it() {
        let runs = whole_number_between(1u32, 100);
        assert_eq!(runs("7"), Ok(7));
        assert_eq!(
            runs("0"),
            Err("must be between 1 and 100, got 0".to_string())
        );
        assert_eq!(
            runs("101"),
            Err("must be between 1 and 100, got 101".to_string())
        );
        assert_eq!(
            runs("x"),
            Err("expected a whole number, written in the digits 0 to 9".to_string())
        );
    }

    /// A number flag takes `-inf` and even `--quiet` as its value, for its
    /// own parser to judge; a path flag does not take `--quiet`.
    #[test]
    fn number_flags_take_values_that_start_with_a_hyphen() {
        let command = || {
            course_command(
                Command::new("t")
                    .arg(
                        clap::Arg::new("radius")
                            .long("radius")
                            .value_parser(real_number::<f32>),
                    )
                    .arg(
                        clap::Arg::new("spp")
                            .long("spp")
                            .value_parser(whole_number::<u32>),
                    )
                    .arg(
                        clap::Arg::new("out")
                            .short('o')
                            .value_parser(clap::value_parser!(std::path::PathBuf)),
                    )
                    .arg(
                        clap::Arg::new("quiet")
                            .long("quiet")
                            .action(clap::ArgAction::SetTrue),
                    ),
            )
        };
        let matches = command()
            .try_get_matches_from(["t", "--radius", "-inf", "-o", "-5"])
            .expect("parses");
        assert_eq!(matches.get_one::<f32>("radius"), Some(&f32::NEG_INFINITY));
        assert_eq!(
            matches.get_one::<std::path::PathBuf>("out"),
            Some(&std::path::PathBuf::from("-5"))
        );
        let refused = command()
            .try_get_matches_from(["t", "--spp", "--quiet"])
            .unwrap_err()
            .to_string();
        assert!(
            refused
                .contains("expected a whole number, but --quiet is a flag: the value is missing"),
            "{refused}"
        );
        let refused = command()
            .try_get_matches_from(["t", "-o", "--quiet"])
            .unwrap_err();
        assert_ne!(refused.kind(), ErrorKind::ValueValidation, "{refused}");
    }

    #[test]
    fn real_numbers_beyond_f32_are_refused_as_written() {
        assert_eq!(real_number::<f32>("0.05"), Ok(0.05));
        assert_eq!(real_number::<f32>("-1"), Ok(-1.0));
        // Written as such, infinity and NaN reach the flag's range check.
        assert_eq!(real_number::<f32>("inf"), Ok(f32::INFINITY));
        assert!(real_number::<f32>("nan").unwrap().is_nan());
        assert!(
            real_number::<f32>("1e40")
                .unwrap_err()
                .starts_with("1e40 is too large")
        );
        assert!(
            real_number::<f32>("-1e40")
                .unwrap_err()
                .starts_with("-1e40 is too large")
        );
        // In f64, the same number is in range.
        assert_eq!(real_number::<f64>("1e40"), Ok(1e40));
        assert_eq!(
            real_number::<f32>("0,05").unwrap_err(),
            "expected a number, such as 0.05 or 2e-3"
        );
    }
}
