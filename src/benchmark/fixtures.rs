//! The degenerate ellipse pairs of `tests/data/pairs/*.txt`, read by tests/kernel.rs,
//! benches/kernel.rs and `ptzcov bench` alike.
//!
//! A fixture file has `#` comment lines, then `relation R` (the `Debug` form of the true
//! `EllipseRelation`), `multiplicities m₁ m₂ …` (of the common points in order along the first
//! ellipse) and two `ellipse cx cy m11 m12 m21 m22` lines: centre and matrix row by row, in
//! shortest round-trip decimals, so every `f64` is read back bit for bit.

use crate::kernel::Ellipse;
use std::path::{Path, PathBuf};

/// One fixture: a pair and its true relation.
#[derive(Debug, Clone)]
pub struct PairFixture {
    /// The file name without `.txt`.
    pub name: String,
    /// The first ellipse.
    pub a: Ellipse,
    /// The second ellipse.
    pub b: Ellipse,
    /// The true relation, as `format!("{:?}", relation)` prints it.
    pub relation: String,
    /// The multiplicities of the common points, in order along `a`.
    pub multiplicities: Vec<u8>,
}

/// The fixtures' folder in this crate.
pub fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/pairs")
}

/// The `*.txt` files of `dir`, sorted by name.
pub fn text_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut paths = Vec::new();
    for e in entries {
        let p = e.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if p.extension().is_some_and(|x| x == "txt") {
            paths.push(p);
        }
    }
    paths.sort();
    Ok(paths)
}

/// Every fixture of `dir`, by name.
pub fn all_in(dir: &Path) -> Result<Vec<PairFixture>, String> {
    text_files(dir)?.iter().map(|p| read(p)).collect()
}

/// One fixture file.
pub fn read(path: &Path) -> Result<PairFixture, String> {
    let at = |m: &str| format!("{}: {m}", path.display());
    let text = std::fs::read_to_string(path).map_err(|e| at(&e.to_string()))?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let (mut relation, mut multiplicities, mut ellipses) = (None, Vec::new(), Vec::new());
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let (key, rest) = line.split_once(' ').unwrap_or((line, ""));
        match key {
            "relation" => relation = Some(rest.to_string()),
            "multiplicities" => {
                multiplicities = rest
                    .split_whitespace()
                    .map(|m| m.parse().map_err(|_| at("bad multiplicity")))
                    .collect::<Result<_, _>>()?
            }
            "ellipse" => {
                let v: Vec<f64> = rest
                    .split_whitespace()
                    .map(|x| x.parse().map_err(|_| at("bad number")))
                    .collect::<Result<_, _>>()?;
                let [cx, cy, m11, m12, m21, m22] = v[..] else {
                    return Err(at("an ellipse needs 6 numbers"));
                };
                let e = Ellipse::new([cx, cy], [[m11, m12], [m21, m22]])
                    .map_err(|e| at(&e.to_string()))?;
                ellipses.push(e);
            }
            other => return Err(at(&format!("unknown line `{other}`"))),
        }
    }
    let [a, b] = ellipses[..] else {
        return Err(at("a fixture needs two ellipses"));
    };
    Ok(PairFixture {
        name,
        a,
        b,
        relation: relation.ok_or_else(|| at("no relation line"))?,
        multiplicities,
    })
}
