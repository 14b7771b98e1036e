//! Ellipse lists, the input of `ptzcov arrangement`: plain text, one ellipse `cx cy a b theta` a
//! line (centre, semi-axis a along direction theta in radians, semi-axis b across it); blank
//! lines and lines starting with `#` are skipped.

use crate::kernel::Ellipse;
use crate::scenario::Problem;

/// The fields of a line, in order.
const FIELDS: [&str; 5] = ["cx", "cy", "a", "b", "theta"];

/// Parses an ellipse list. `name` (the file) prefixes each problem's line number, `name:line`;
/// every bad line gives one problem naming everything wrong with it.
///
/// ```
/// use ptzcov::io::parse_ellipses;
/// let list = parse_ellipses("# two circles\n0 0 1 1 0\n\n1 0 1 1 0\n", "x.txt").unwrap();
/// assert_eq!(list.len(), 2);
/// let err = parse_ellipses("0 0 1 1\n0 0 -1 1 0\n", "x.txt").unwrap_err();
/// assert_eq!(err[0].to_string(), "x.txt:1: expected 5 numbers `cx cy a b theta`, found 4");
/// assert_eq!(err[1].to_string(), "x.txt:2: a = -1 must be positive");
/// ```
pub fn parse_ellipses(text: &str, name: &str) -> Result<Vec<Ellipse>, Vec<Problem>> {
    let mut ellipses = Vec::new();
    let mut problems = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        match parse_line(line) {
            Ok(e) => ellipses.push(e),
            Err(message) => problems.push(Problem::new(format!("{name}:{}", k + 1), message)),
        }
    }
    if problems.is_empty() {
        Ok(ellipses)
    } else {
        Err(problems)
    }
}

/// One ellipse, or what is wrong with the line.
fn parse_line(line: &str) -> Result<Ellipse, String> {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    if tokens.len() != FIELDS.len() {
        return Err(format!(
            "expected 5 numbers `cx cy a b theta`, found {}",
            tokens.len()
        ));
    }
    let mut values = [0.0; 5];
    let mut wrong = Vec::new();
    for (k, (token, field)) in tokens.iter().zip(FIELDS).enumerate() {
        match token.parse::<f64>() {
            Err(_) => wrong.push(format!("{field} `{token}` is not a number")),
            Ok(v) if !v.is_finite() => wrong.push(format!("{field} = {v} is not finite")),
            Ok(v) if (field == "a" || field == "b") && v <= 0.0 => {
                wrong.push(format!("{field} = {v} must be positive"))
            }
            Ok(v) => values[k] = v,
        }
    }
    if !wrong.is_empty() {
        return Err(wrong.join("; "));
    }
    let [cx, cy, a, b, theta] = values;
    Ellipse::from_axes([cx, cy], a, b, theta).map_err(|e| e.to_string())
}
