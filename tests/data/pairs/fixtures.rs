//! The degenerate ellipse pairs of `tests/data/pairs/*.txt`, shared by tests/kernel.rs and
//! benches/kernel.rs (each includes this file with `#[path]`).
//!
//! A fixture file has `#` comment lines, then `relation R` (the `Debug` form of the true
//! `EllipseRelation`), `multiplicities m₁ m₂ …` (of the common points in order along the first
//! ellipse) and two `ellipse cx cy m11 m12 m21 m22` lines: centre and matrix row by row, in
//! shortest round-trip decimals, so every `f64` is read back bit for bit.
#![allow(dead_code)]

use ptzcov::kernel::Ellipse;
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

/// The fixtures' folder.
pub fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/pairs")
}

/// Every fixture, by name.
pub fn all() -> Vec<PairFixture> {
    txt_files(&dir()).iter().map(|p| read(p)).collect()
}

/// The pairs the kernel_pair fuzz target reported (tests/data/pairs/fuzz/*.txt), by name.
pub fn fuzz() -> Vec<PairFixture> {
    txt_files(&dir().join("fuzz"))
        .iter()
        .map(|p| read(p))
        .collect()
}

fn txt_files(dir: &Path) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("a fixture folder")
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    paths.sort();
    paths
}

/// The fixture `name` (`fuzz/…` for a fuzz pair).
pub fn named(name: &str) -> PairFixture {
    read(&dir().join(format!("{name}.txt")))
}

fn read(path: &Path) -> PairFixture {
    let text = std::fs::read_to_string(path).expect("fixture file");
    let name = path
        .file_stem()
        .expect("file name")
        .to_string_lossy()
        .into_owned();
    let (mut relation, mut multiplicities, mut ellipses) = (None, None, Vec::new());
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let (key, rest) = line.split_once(' ').expect("`key value` line");
        match key {
            "relation" => relation = Some(rest.to_string()),
            "multiplicities" => {
                multiplicities = Some(
                    rest.split_whitespace()
                        .map(|m| m.parse().expect("multiplicity"))
                        .collect(),
                )
            }
            "ellipse" => {
                let v: Vec<f64> = rest
                    .split_whitespace()
                    .map(|x| x.parse().expect("number"))
                    .collect();
                assert_eq!(v.len(), 6, "{name}: ellipse needs 6 numbers");
                let e = Ellipse::new([v[0], v[1]], [[v[2], v[3]], [v[4], v[5]]])
                    .expect("valid ellipse");
                ellipses.push(e);
            }
            other => panic!("{name}: unknown line `{other}`"),
        }
    }
    assert_eq!(ellipses.len(), 2, "{name}: two ellipses");
    PairFixture {
        name,
        a: ellipses[0],
        b: ellipses[1],
        relation: relation.expect("relation line"),
        multiplicities: multiplicities.unwrap_or_default(),
    }
}
