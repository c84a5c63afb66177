//! The median of a measuring tool's timings (chapter 1's tools onward).
//!
//! Wall times on a shared machine have a long tail (another process, a
//! frequency change), so the tools keep the median of several runs rather
//! than their mean.

/// The median of `values`, which it sorts: for an even count, the upper of
/// the two middle values. `values` must not be empty.
pub fn median(values: &mut [f64]) -> f64 {
    assert!(!values.is_empty(), "the median of no values");
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_middle_value_whatever_the_order() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 3.0);
        assert_eq!(median(&mut [0.5]), 0.5);
    }
}
