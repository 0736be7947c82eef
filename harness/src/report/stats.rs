//! Small numerical helpers of the report: least-squares line, RMSE, decimation of long series.

use serde::{Deserialize, Serialize};

/// A least-squares straight line y = slope·x + intercept and its coefficient of determination.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearFit {
    /// Slope, units of y per unit of x (here N of muscle force per N of L1 load).
    pub slope: f64,
    /// Intercept, units of y.
    pub intercept: f64,
    /// R² = 1 − SS_res / SS_tot; 1 for a constant y fitted exactly (SS_tot = 0).
    pub r_squared: f64,
}

/// Least-squares line through the points (x, y). `None` with fewer than two points, with lengths
/// that differ, or when all x are equal (no line is defined).
pub fn linear_fit(x: &[f64], y: &[f64]) -> Option<LinearFit> {
    let n = x.len();
    if n < 2 || y.len() != n {
        return None;
    }
    let nf = n as f64;
    let mx = x.iter().sum::<f64>() / nf;
    let my = y.iter().sum::<f64>() / nf;
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let ss_res: f64 = x
        .iter()
        .zip(y)
        .map(|(a, b)| (b - (slope * a + intercept)).powi(2))
        .sum();
    let ss_tot: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    // A constant y is fitted exactly by a flat line; call that R² = 1 rather than 0/0. The scale for
    // "exactly" is the y values themselves (relative 1e-24 of Σy², i.e. ~1e-12 relative in y).
    let scale = y.iter().map(|b| b * b).sum::<f64>().max(f64::MIN_POSITIVE);
    let r_squared = if ss_tot <= 1e-24 * scale {
        1.0
    } else {
        1.0 - ss_res / ss_tot
    };
    Some(LinearFit {
        slope,
        intercept,
        r_squared,
    })
}

/// Root-mean-square difference of two equally long slices; `None` if empty or lengths differ.
pub fn rmse(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.is_empty() || a.len() != b.len() {
        return None;
    }
    let s: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
    Some((s / a.len() as f64).sqrt())
}

/// Indices of a min/max decimation of `y` into at most `2·buckets` samples, keeping the first and
/// last sample and, in each bucket, the samples with the smallest and largest value, so that
/// spikes survive in a plot. Returns all indices when the series is short enough.
pub fn decimate_indices(y: &[f64], buckets: usize) -> Vec<usize> {
    let n = y.len();
    if buckets == 0 || n <= 2 * buckets {
        return (0..n).collect();
    }
    let mut out = Vec::with_capacity(2 * buckets + 2);
    out.push(0);
    for b in 0..buckets {
        let lo = b * n / buckets;
        let hi = ((b + 1) * n / buckets).min(n);
        if lo >= hi {
            continue;
        }
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (a, c) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push(a);
        out.push(c);
    }
    out.push(n - 1);
    out.sort_unstable();
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_line_has_r2_one() {
        let x = [150.0, 200.0, 250.0, 300.0];
        let y: Vec<f64> = x.iter().map(|v| 0.2 * v + 3.0).collect();
        let f = linear_fit(&x, &y).unwrap();
        assert!((f.slope - 0.2).abs() < 1e-12 && (f.intercept - 3.0).abs() < 1e-9);
        assert!((f.r_squared - 1.0).abs() < 1e-12);
    }

    #[test]
    fn parabola_has_r2_below_one() {
        // y = x² on 0..=4, by hand: best line y = 4x − 2, residuals 2, −1, −2, −1, 2, so
        // SS_res = 14; mean 6, SS_tot = 174; R² = 1 − 14/174.
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [0.0, 1.0, 4.0, 9.0, 16.0];
        let f = linear_fit(&x, &y).unwrap();
        assert!((f.slope - 4.0).abs() < 1e-12);
        assert!(
            (f.r_squared - (1.0 - 14.0 / 174.0)).abs() < 1e-12,
            "{}",
            f.r_squared
        );
    }

    #[test]
    fn constant_series_fits_exactly() {
        let f = linear_fit(&[1.0, 2.0, 3.0], &[5.0, 5.0, 5.0]).unwrap();
        assert_eq!(f.r_squared, 1.0);
        assert!(linear_fit(&[1.0, 1.0], &[1.0, 2.0]).is_none());
    }

    #[test]
    fn rmse_of_known_pair() {
        assert_eq!(rmse(&[0.0, 0.0], &[3.0, 4.0]), Some((12.5f64).sqrt()));
        assert_eq!(rmse(&[], &[]), None);
    }

    #[test]
    fn decimation_keeps_spike_and_ends() {
        let mut y = vec![0.0; 10_000];
        y[4321] = 7.0;
        let idx = decimate_indices(&y, 100);
        assert!(idx.len() <= 202);
        assert!(idx.contains(&4321) && idx[0] == 0 && *idx.last().unwrap() == 9_999);
    }
}
