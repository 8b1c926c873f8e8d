//! Comparison of two JSON reports number by number, shared by the native
//! fixture tests (`tests/it/timedomain_fixture.rs`) and the wasm tests.

/// Compares the numbers of two JSON trees of the same shape (None if the
/// shapes differ). A number's difference is relative to its own magnitude,
/// or, inside an array of numbers (a spectrum), to the array's largest
/// magnitude: FFT rounding is relative to the whole transform, so the far
/// tail of a spectrum carries the rounding of its peak. Returns the worst
/// difference, how many numbers are not bit-identical, and where the worst is.
pub fn compare(
    a: &serde_json::Value,
    b: &serde_json::Value,
    path: &str,
) -> Option<(f64, usize, String)> {
    use serde_json::Value;
    let scalar = |x: f64, y: f64, scale: f64, at: String| {
        let diff = if x == y {
            0.0
        } else {
            (x - y).abs() / scale.max(1e-300)
        };
        Some((diff, usize::from(x != y), at))
    };
    let worse = |acc: (f64, usize, String), next: (f64, usize, String)| {
        let count = acc.1 + next.1;
        if next.0 > acc.0 {
            (next.0, count, next.2)
        } else {
            (acc.0, count, acc.2)
        }
    };
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64()?, y.as_f64()?);
            scalar(x, y, x.abs().max(y.abs()), path.to_string())
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            let numbers: Option<Vec<(f64, f64)>> = x
                .iter()
                .zip(y)
                .map(|(p, q)| Some((p.as_f64()?, q.as_f64()?)))
                .collect();
            match numbers {
                Some(pairs) if !pairs.is_empty() => {
                    let scale = pairs
                        .iter()
                        .fold(0.0_f64, |m, (p, q)| m.max(p.abs()).max(q.abs()));
                    pairs.iter().enumerate().try_fold(
                        (0.0, 0, String::new()),
                        |acc, (i, (p, q))| {
                            scalar(*p, *q, scale, format!("{path}[{i}]"))
                                .map(|next| worse(acc, next))
                        },
                    )
                }
                _ => x.iter().zip(y).enumerate().try_fold(
                    (0.0, 0, String::new()),
                    |acc, (i, (p, q))| {
                        compare(p, q, &format!("{path}[{i}]")).map(|next| worse(acc, next))
                    },
                ),
            }
        }
        (Value::Object(x), Value::Object(y)) if x.len() == y.len() => {
            x.iter().try_fold((0.0, 0, String::new()), |acc, (k, p)| {
                compare(p, y.get(k)?, &format!("{path}.{k}")).map(|next| worse(acc, next))
            })
        }
        (x, y) if x == y => Some((0.0, 0, String::new())),
        _ => None,
    }
}
