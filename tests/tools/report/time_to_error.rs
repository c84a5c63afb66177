//! How long each strategy takes to reach a target RMSE, read off its
//! measurements (chapter 3's report; any chapter's rows would do).
//!
//! Between two measurements the error is interpolated on log-log axes,
//! where Monte Carlo error is a straight line (slope −1/2 for an unbiased
//! estimator with independent samples, steeper while stratification helps).
//! Beyond the last measurement the time is extrapolated from it, at the
//! slope of the last two measurements but never faster than 1/√t: so the
//! extrapolation never promises more than plain Monte Carlo does. A
//! strategy whose error no longer falls (a biased estimator at its floor)
//! never reaches a target below that floor, and the table says so.

use super::measure::Measurement;
use super::output::strategy_names;
use std::fmt::Write as _;

/// A last slope flatter than this (in log RMSE per log time) means the
/// error has levelled off: the estimator is at its bias.
const LEVELLED_OFF_SLOPE: f64 = -0.1;

/// How a strategy reaches a target error.
#[derive(Clone, Debug, PartialEq)]
pub enum Reached {
    /// Within the measured range, at this many seconds (interpolated).
    Measured(f64),
    /// Beyond it, at about this many seconds (extrapolated).
    Extrapolated(f64),
    /// Never: the error levels off at this RMSE.
    LevelsOff(f64),
}

/// The time at which the error of one strategy's `rows` (sorted by time)
/// falls to `target`.
pub fn time_to(rows: &[&Measurement], target: f64) -> Option<Reached> {
    let first = rows.first()?;
    if first.rmse <= target {
        return Some(Reached::Measured(first.seconds));
    }
    let log_slope =
        |a: &Measurement, b: &Measurement| (b.rmse / a.rmse).ln() / (b.seconds / a.seconds).ln();
    for pair in rows.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if a.rmse > target && b.rmse <= target {
            // On the straight line through a and b in log-log.
            let slope = log_slope(a, b);
            return Some(Reached::Measured(
                a.seconds * (target / a.rmse).powf(1.0 / slope),
            ));
        }
    }
    let last = rows[rows.len() - 1];
    let slope = match rows {
        [.., a, b] => log_slope(a, b),
        _ => -0.5,
    };
    if !slope.is_finite() || slope > LEVELLED_OFF_SLOPE {
        return Some(Reached::LevelsOff(last.rmse));
    }
    let slope = slope.max(-0.5);
    Some(Reached::Extrapolated(
        last.seconds * (target / last.rmse).powf(1.0 / slope),
    ))
}

/// `seconds` to about three significant digits, without an exponent.
fn seconds(seconds: f64) -> String {
    match seconds {
        s if s >= 100.0 => format!("{s:.0}"),
        s if s >= 10.0 => format!("{s:.1}"),
        s if s >= 1.0 => format!("{s:.2}"),
        s => format!("{s:.3}"),
    }
}

/// A table cell for `reached`.
fn cell(reached: &Reached) -> String {
    match reached {
        Reached::Measured(s) => seconds(*s),
        Reached::Extrapolated(s) => format!("≈ {} (extrapolated)", seconds(*s)),
        Reached::LevelsOff(rmse) => format!("never (levels off at {rmse:.4})"),
    }
}

/// The time each strategy of `rows` takes to reach each of `targets`, as
/// markdown and CSV.
pub fn table(rows: &[Measurement], targets: &[f64], how: &str) -> (String, String) {
    let mut markdown = format!("{how}\n\n<div class=\"report-table\">\n\n| strategy");
    let mut csv = String::from("strategy,target_rmse,kind,value\n");
    for target in targets {
        let _ = write!(markdown, " | time to RMSE {target} (s)");
    }
    markdown.push_str(" |\n| ---");
    markdown.push_str(&" | ---:".repeat(targets.len()));
    markdown.push_str(" |\n");
    for name in strategy_names(rows) {
        let mut own: Vec<&Measurement> = rows.iter().filter(|r| r.strategy == name).collect();
        own.sort_by(|a, b| a.seconds.total_cmp(&b.seconds));
        let _ = write!(markdown, "| {name}");
        for &target in targets {
            let Some(reached) = time_to(&own, target) else {
                continue;
            };
            let _ = write!(markdown, " | {}", cell(&reached));
            let (kind, value) = match reached {
                Reached::Measured(s) => ("measured", s),
                Reached::Extrapolated(s) => ("extrapolated", s),
                Reached::LevelsOff(rmse) => ("levels_off_at_rmse", rmse),
            };
            let _ = writeln!(csv, "{name},{target},{kind},{value:.6e}");
        }
        markdown.push_str(" |\n");
    }
    markdown.push_str("\n</div>\n");
    (markdown, csv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(spp: u32, seconds: f64, rmse: f64) -> Measurement {
        Measurement {
            strategy: "s".into(),
            spp,
            seconds,
            rays: 0,
            rmse,
            relative_mse: 0.0,
            efficiency: 0.0,
        }
    }

    #[test]
    fn inside_the_range_the_time_is_interpolated_in_log_log() {
        // RMSE 0.1 at 1 s and 0.05 at 4 s: slope −1/2, so 0.07 at 2.04 s.
        let rows = [row(1, 1.0, 0.1), row(4, 4.0, 0.05)];
        let rows: Vec<&Measurement> = rows.iter().collect();
        let Some(Reached::Measured(seconds)) = time_to(&rows, 0.07) else {
            panic!("reached inside the range");
        };
        assert!(
            (seconds - (0.1f64 / 0.07).powi(2)).abs() < 1e-9,
            "{seconds}"
        );
        assert_eq!(time_to(&rows, 0.2), Some(Reached::Measured(1.0)));
    }

    #[test]
    fn beyond_the_range_the_time_is_never_extrapolated_faster_than_one_over_root_t() {
        // Slope −1 over the last two rows, but the extrapolation uses −1/2:
        // 0.01 is 5 times below 0.05, so 25 times the last time.
        let rows = [row(1, 1.0, 0.1), row(4, 2.0, 0.05)];
        let rows: Vec<&Measurement> = rows.iter().collect();
        let Some(Reached::Extrapolated(seconds)) = time_to(&rows, 0.01) else {
            panic!("extrapolated");
        };
        assert!((seconds - 50.0).abs() < 1e-9, "{seconds}");
    }

    #[test]
    fn an_error_that_stops_falling_never_reaches_a_lower_target() {
        let rows = [row(1, 1.0, 0.16), row(4, 4.0, 0.159)];
        let rows: Vec<&Measurement> = rows.iter().collect();
        assert_eq!(time_to(&rows, 0.01), Some(Reached::LevelsOff(0.159)));
    }
}
