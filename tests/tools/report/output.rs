//! Writing a report: CSV, a markdown table and a log-log plot (SVG).
//!
//! The book includes the markdown and the plot as they are, so their layout
//! is the reader's: the table keeps each number on one line (the book's
//! `theme/numbers.css` styles the `report-table` blocks written here), a
//! short summary comes first and the full measurement is folded, and the
//! plot keeps its legend off the data and labels each point with its
//! samples per pixel.

mod plot;

use super::measure::Measurement;
pub use plot::plot;
use std::fmt::Write as _;

/// The measurements as CSV.
pub fn csv(rows: &[Measurement]) -> String {
    let mut text = String::from("strategy,spp,seconds,rays,rmse,relative_mse,efficiency\n");
    for r in rows {
        let _ = writeln!(
            text,
            "{},{},{:.6},{},{:.6e},{:.6e},{:.6e}",
            r.strategy, r.spp, r.seconds, r.rays, r.rmse, r.relative_mse, r.efficiency
        );
    }
    text
}

/// The strategies' names, in the order of their first row.
pub(crate) fn strategy_names(rows: &[Measurement]) -> Vec<&str> {
    let mut names: Vec<&str> = Vec::new();
    for r in rows {
        if !names.contains(&r.strategy.as_str()) {
            names.push(&r.strategy);
        }
    }
    names
}

/// The header and rule of a table with these columns; every column but the
/// first (the strategy) is numeric and right-aligned.
fn table_header(columns: &[&str]) -> String {
    let mut text = format!("| {} |\n| ---", columns.join(" | "));
    text.push_str(&" | ---:".repeat(columns.len() - 1));
    text.push_str(" |\n");
    text
}

/// One table row: the strategy and its measurement at one spp. Fewer columns
/// than the CSV (no relative MSE, rays in millions) so the table fits a phone.
fn table_row(r: &Measurement) -> String {
    format!(
        "| {} | {} | {:.3} | {:.2} | {:.5} | {:.2e} |\n",
        r.strategy,
        r.spp,
        r.seconds,
        r.rays as f64 / 1e6,
        r.rmse,
        r.efficiency
    )
}

/// The columns of [`table_row`].
const COLUMNS: [&str; 6] = [
    "strategy",
    "spp",
    "time (s)",
    "Mrays",
    "RMSE",
    "efficiency 1/(MSE·s)",
];

/// The measurements as markdown ready to include in the book, with a header
/// saying how they were made: first each strategy at its largest sample
/// count, then every measurement, folded in a `<details>` block so that the
/// page stays short. Both tables sit in a `report-table` block, whose
/// numeric cells the book's stylesheet keeps on one line.
pub fn markdown(rows: &[Measurement], title: &str, how: &str) -> String {
    let mut text = format!("### {title}\n\n{how}\n\n");
    // Blank lines around the table: markdown inside an HTML block is only
    // parsed as markdown when it is separated from the tags by blank lines.
    text.push_str("<div class=\"report-table\">\n\n");
    text.push_str(&table_header(&COLUMNS));
    for name in strategy_names(rows) {
        let most_samples = rows
            .iter()
            .filter(|r| r.strategy == name)
            .max_by_key(|r| r.spp);
        if let Some(r) = most_samples {
            text.push_str(&table_row(r));
        }
    }
    let _ = write!(
        text,
        "\n</div>\n\n<details>\n<summary>Every measurement ({} rows)</summary>\n\n\
         <div class=\"report-table\">\n\n",
        rows.len()
    );
    text.push_str(&table_header(&COLUMNS));
    for r in rows {
        text.push_str(&table_row(r));
    }
    text.push_str("\n</div>\n\n</details>\n");
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two strategies at two sample counts, with made-up measurements.
    pub(crate) fn rows() -> Vec<Measurement> {
        let row = |strategy: &str, spp, seconds, rmse| Measurement {
            strategy: strategy.to_string(),
            spp,
            seconds,
            rays: 1_234_567 * u64::from(spp),
            rmse,
            relative_mse: 0.0524,
            efficiency: 1.0 / (rmse * rmse * seconds),
        };
        vec![
            row("area", 4, 0.05, 0.02),
            row("area", 16, 0.2, 0.01),
            row("solid angle", 4, 0.1, 0.015),
            row("solid angle", 16, 0.4, 0.007),
        ]
    }

    #[test]
    fn the_summary_shows_each_strategy_at_its_most_samples_and_the_rest_is_folded() {
        let text = markdown(&rows(), "Title", "How.");
        let (summary, folded) = text.split_once("<details>").expect("a folded part");
        fn table_rows(part: &str) -> Vec<&str> {
            part.lines()
                .filter(|l| l.starts_with("| ") && !l.starts_with("| ---"))
                .collect()
        }
        let summary_rows = table_rows(summary);
        assert_eq!(summary_rows.len(), 3, "header and one row per strategy");
        assert!(summary_rows[1].starts_with("| area | 16 |"));
        assert!(summary_rows[2].starts_with("| solid angle | 16 |"));
        assert_eq!(
            table_rows(folded).len(),
            1 + rows().len(),
            "header and every row"
        );
        assert!(folded.contains("(4 rows)"));
        assert!(text.trim_end().ends_with("</details>"));
    }

    #[test]
    fn tables_are_separated_from_their_html_blocks_by_blank_lines() {
        // Otherwise mdBook shows the table as raw text inside the block.
        let text = markdown(&rows(), "Title", "How.");
        for tag in ["<div class=\"report-table\">", "<summary>"] {
            for (at, _) in text.match_indices(tag) {
                let line_end = at + text[at..].find('\n').expect("a line end");
                assert!(text[line_end..].starts_with("\n\n"), "{tag} at {at}");
            }
        }
        for (at, _) in text.match_indices("</div>") {
            assert!(text[..at].ends_with("\n\n"), "</div> at {at}");
        }
    }

    #[test]
    fn every_row_has_as_many_cells_as_the_header() {
        let text = markdown(&rows(), "Title", "How.");
        for line in text.lines().filter(|l| l.starts_with("| ")) {
            assert_eq!(line.matches(" | ").count() + 1, COLUMNS.len(), "{line}");
        }
    }
}
