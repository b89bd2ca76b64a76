//! Summary statistics of measured times and counts.

/// Median of `v`, in `v`'s unit: the middle value, the mean of the two middle values for an
/// even count; 0 when empty.
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => 0.0,
        n if n % 2 == 1 => s[n / 2],
        n => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_by_hand() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0]), 2.5);
        // Six values (the delivery task's seeds): (3 + 5) / 2 = 4.
        assert_eq!(median(&[9.0, 1.0, 5.0, 3.0, 2.0, 7.0]), 4.0);
        assert_eq!(median(&[]), 0.0);
    }
}
