//! Piecewise-linear interpolation on a table of ascending abscissae, clamped
//! at both ends. Used for coefficient tables (HiVOSS Table 1, paper Table 4)
//! and the ψ coefficient.

/// Where `x` falls in the ascending `grid`: the lower index and the weight of
/// the upper neighbour, clamped to the ends; `clamped` says whether it was.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    pub lower: usize,
    pub upper_weight: f64,
    pub clamped: bool,
}

/// Locates `x` in `grid` (at least one entry, ascending).
pub fn bracket(grid: &[f64], x: f64) -> Bracket {
    let last = grid.len() - 1;
    if x <= grid[0] || last == 0 {
        return Bracket {
            lower: 0,
            upper_weight: 0.0,
            clamped: x < grid[0],
        };
    }
    if x >= grid[last] {
        return Bracket {
            lower: last - 1,
            upper_weight: 1.0,
            clamped: x > grid[last],
        };
    }
    let upper = grid.partition_point(|&g| g <= x);
    let lower = upper - 1;
    let weight = (x - grid[lower]) / (grid[upper] - grid[lower]);
    Bracket {
        lower,
        upper_weight: weight,
        clamped: false,
    }
}

/// Linear interpolation of `values` (same length as the bracketed grid).
pub fn mix(values: &[f64], b: Bracket) -> f64 {
    if b.upper_weight == 0.0 {
        return values[b.lower];
    }
    values[b.lower] * (1.0 - b.upper_weight) + values[b.lower + 1] * b.upper_weight
}

/// Piecewise-linear function through `points` (ascending x), zero outside.
pub fn piecewise_linear_zero_outside(points: &[(f64, f64)], x: f64) -> f64 {
    if x < points[0].0 || x > points[points.len() - 1].0 {
        return 0.0;
    }
    for w in points.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if x <= x1 {
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
        }
    }
    points[points.len() - 1].1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_interior_and_clamps() {
        let grid = [0.3, 0.7, 1.1, 1.5];
        let b = bracket(&grid, 0.9);
        assert_eq!(b.lower, 1);
        assert!((b.upper_weight - 0.5).abs() < 1e-12);
        assert!(!b.clamped);
        assert!(bracket(&grid, 0.1).clamped);
        assert!(bracket(&grid, 2.0).clamped);
        assert!(!bracket(&grid, 1.5).clamped);
        // midway between 10 and 30 is 20
        assert!((mix(&[10.0, 30.0, 0.0, 0.0], bracket(&grid, 0.5)) - 20.0).abs() < 1e-12);
    }
}
