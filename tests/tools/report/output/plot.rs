//! The report's plot: RMSE against wall time, log-log, for the book (see
//! [`super`]). Its legend sits in its own area below the chart, so it never
//! covers a point, and each point carries its samples per pixel.

use super::strategy_names;
use crate::measure::Measurement;
use plotters::prelude::*;
use std::path::Path;

/// Line colours: the Okabe-Ito palette for colour-blind readers, without
/// its yellow, which is too faint on white.
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(0, 0, 0),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// An axis label: the tick's value with no trailing zeros, and without the
/// float noise of the log scale's tick arithmetic (`0.30000000000000004`).
fn axis_label(value: &f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "0" || text.is_empty() {
        format!("{value:.0e}")
    } else {
        text.to_string()
    }
}

/// Size of the SVG, and of one legend row below the chart.
const WIDTH: u32 = 760;
const CHART_HEIGHT: u32 = 460;
const LEGEND_ROW: u32 = 22;

/// A log-log plot of RMSE against time, one line per strategy, each point
/// labelled with its samples per pixel, and the legend in its own area
/// below the chart so it never covers a point.
pub fn plot(rows: &[Measurement], title: &str, path: &Path) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    // Without a point the axes would span the whole range of f64, and
    // plotters would run out of memory placing their ticks.
    if rows.is_empty() {
        return Err(fail(&"there is no measurement to plot"));
    }
    let positive = |v: f64| v.max(1e-9);
    let (mut t0, mut t1, mut e0, mut e1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for r in rows {
        t0 = t0.min(positive(r.seconds));
        t1 = t1.max(positive(r.seconds));
        e0 = e0.min(positive(r.rmse));
        e1 = e1.max(positive(r.rmse));
    }
    let names = strategy_names(rows);
    // Two legend entries per row, plus one row saying what the labels mean.
    let legend_rows = names.len().div_ceil(2) as u32 + 1;
    let height = CHART_HEIGHT + legend_rows * LEGEND_ROW + 12;
    tools::svg::draw_svg(path, (WIDTH, height), |root| {
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let (chart_area, legend_area) = root.split_vertically(CHART_HEIGHT);
        let mut chart = ChartBuilder::on(&chart_area)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(
                // Room on the right and above for the points' labels.
                (t0 / 1.5..t1 * 2.0).log_scale(),
                (e0 / 1.5..e1 * 1.8).log_scale(),
            )
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .x_label_formatter(&axis_label)
            .y_label_formatter(&axis_label)
            .x_desc("wall time (s)")
            .y_desc("RMSE")
            .draw()
            .map_err(|e| fail(&e))?;
        for (i, name) in names.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let points: Vec<(f64, f64, u32)> = rows
                .iter()
                .filter(|r| r.strategy == *name)
                .map(|r| (positive(r.seconds), positive(r.rmse), r.spp))
                .collect();
            chart
                .draw_series(LineSeries::new(
                    points.iter().map(|&(t, e, _)| (t, e)),
                    colour.stroke_width(2),
                ))
                .map_err(|e| fail(&e))?;
            chart
                .draw_series(points.iter().map(|&(t, e, spp)| {
                    EmptyElement::at((t, e))
                        + Circle::new((0, 0), 4, colour.filled())
                        + Text::new(
                            spp.to_string(),
                            (6, -16),
                            ("sans-serif", 12).into_font().color(&colour),
                        )
                }))
                .map_err(|e| fail(&e))?;
        }
        // The legend, drawn by hand in the area below the chart: a line and
        // the name of each strategy, two to a row.
        let column_width = (WIDTH as i32 - 24) / 2;
        for (i, name) in names.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let x = 12 + (i as i32 % 2) * column_width;
            let y = 10 + (i as i32 / 2) * LEGEND_ROW as i32;
            legend_area
                .draw(&PathElement::new(
                    vec![(x, y + 8), (x + 28, y + 8)],
                    colour.stroke_width(3),
                ))
                .map_err(|e| fail(&e))?;
            legend_area
                .draw(&Circle::new((x + 14, y + 8), 4, colour.filled()))
                .map_err(|e| fail(&e))?;
            legend_area
                .draw(&Text::new(
                    name.to_string(),
                    (x + 36, y),
                    ("sans-serif", 14).into_font(),
                ))
                .map_err(|e| fail(&e))?;
        }
        let note_y = 10 + (legend_rows as i32 - 1) * LEGEND_ROW as i32;
        legend_area
            .draw(&Text::new(
                "the number at each point: samples per pixel",
                (12, note_y),
                ("sans-serif", 13).into_font().color(&RGBColor(80, 80, 80)),
            ))
            .map_err(|e| fail(&e))?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::tests::rows;

    /// The `y` attribute of the SVG `<text>` element whose content is `text`.
    fn text_y(svg: &str, text: &str) -> Vec<f64> {
        // plotters writes the text on a line of its own.
        svg.match_indices(&format!(">\n{text}\n</text>"))
            .map(|(at, _)| {
                let start = svg[..at].rfind("<text").expect("a text element");
                let element = &svg[start..at];
                let y = element.split(" y=\"").nth(1).expect("a y attribute");
                y[..y.find('"').expect("a closing quote")]
                    .parse()
                    .expect("a number")
            })
            .collect()
    }

    #[test]
    fn no_rows_is_an_error_not_a_plot() {
        let path = std::env::temp_dir().join(format!("report-empty-{}.svg", std::process::id()));
        let message = plot(&[], "Title", &path).unwrap_err();
        assert!(
            message.ends_with("there is no measurement to plot"),
            "{message}"
        );
        assert!(!path.exists());
    }

    #[test]
    fn the_plot_labels_every_point_and_keeps_the_legend_below_the_data() {
        let path = std::env::temp_dir().join(format!("report-plot-{}.svg", std::process::id()));
        plot(&rows(), "Title", &path).expect("the plot is drawn");
        let svg = std::fs::read_to_string(&path).expect("the plot is written");
        let _ = std::fs::remove_file(&path);
        // Each strategy has one label per spp: 4 and 16, twice.
        assert_eq!(text_y(&svg, "4").len(), 2);
        assert_eq!(text_y(&svg, "16").len(), 2);
        let lowest_point_label = text_y(&svg, "4")
            .into_iter()
            .chain(text_y(&svg, "16"))
            .fold(f64::MIN, f64::max);
        for name in ["area", "solid angle"] {
            let ys = text_y(&svg, name);
            assert_eq!(ys.len(), 1, "{name} is named once, in the legend");
            assert!(
                ys[0] > f64::from(CHART_HEIGHT) && ys[0] > lowest_point_label,
                "{name}'s legend entry at y = {} is not below the chart",
                ys[0]
            );
        }
    }

    #[test]
    fn axis_labels_carry_no_float_noise() {
        assert_eq!(axis_label(&0.300_000_000_000_000_04), "0.3");
        assert_eq!(axis_label(&0.000_86), "0.00086");
        assert_eq!(axis_label(&20.0), "20");
        assert_eq!(axis_label(&1e-8), "1e-8");
    }

    #[test]
    fn no_line_is_drawn_in_a_faint_colour() {
        // Faint: bright enough that its luminance is close to the white
        // background's (Palette99's yellow has about 0.9).
        for colour in COLOURS {
            let RGBColor(r, g, b) = colour;
            let luminance =
                (0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b)) / 255.0;
            assert!(luminance < 0.7, "{colour:?} has luminance {luminance:.2}");
        }
    }
}
