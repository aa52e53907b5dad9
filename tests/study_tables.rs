//! The committed study tables (`book/src/study/FAMILY.csv`, made by
//! `cargo run --release -- study all --out book/src/study`) against a fresh run: the accuracy
//! columns (settings and errors, the same on every run) must not drift; the timing columns are
//! not compared (they change from run to run). Regenerate with the command above after a change
//! that moves a number on purpose.

use luz::study::FAMILIES;
use luz::study::table::Kind;
use std::path::PathBuf;

fn cells(line: &str) -> Vec<String> {
    // The tables' text cells hold no commas or quotes.
    line.split(',').map(str::to_string).collect()
}

#[test]
fn accuracy_columns_match_the_committed_tables() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("book/src/study");
    for family in FAMILIES {
        let table = (family.run)(1);
        let committed = std::fs::read_to_string(dir.join(format!("{}.csv", family.name)))
            .unwrap_or_else(|e| panic!("{}.csv: {e}", family.name));
        let mut lines = committed.lines();
        let header = cells(lines.next().unwrap());
        let names: Vec<&str> = table.columns.iter().map(|c| c.name).collect();
        assert_eq!(header, names, "{}: the columns changed", family.name);
        let rows: Vec<Vec<String>> = lines.map(cells).collect();
        assert_eq!(
            rows.len(),
            table.rows.len(),
            "{}: the rows changed",
            family.name
        );
        let fresh = table.to_csv(false);
        for (i, (old, new)) in rows
            .iter()
            .zip(fresh.lines().skip(1).map(cells))
            .enumerate()
        {
            for (k, column) in table.columns.iter().enumerate() {
                if column.kind == Kind::Timing {
                    continue;
                }
                let (a, b) = (&old[k], &new[k]);
                let same = match (a.parse::<f64>(), b.parse::<f64>()) {
                    (Ok(x), Ok(y)) => x == y || ((x - y) / x.abs().max(y.abs())).abs() < 1e-6,
                    _ => a == b,
                };
                assert!(
                    same,
                    "{} row {i} column {}: committed {a}, now {b}",
                    family.name, column.name
                );
            }
        }
    }
}

#[test]
fn every_family_has_its_chart_and_table_in_the_book() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let chapter = std::fs::read_to_string(root.join("book/src/study.md")).unwrap();
    for family in FAMILIES {
        assert!(
            root.join(format!("book/src/study/{}.svg", family.name))
                .exists()
        );
        assert!(
            chapter.contains(&format!("study/{}.svg", family.name)),
            "the chapter does not show {}",
            family.name
        );
    }
}

#[test]
fn log_axis_labels_are_powers_of_ten() {
    let t = (luz::study::family("sphere").unwrap().run)(1);
    let svg = luz::study::chart::svg(&t).unwrap();
    for label in ["10⁻⁹", "10³", "10⁸"] {
        assert!(svg.contains(label), "no tick {label}");
    }
    // plotters' own formatting would print 0.0000001 or 1e-7-like rounded labels.
    assert!(!svg.contains("0.0000"));
}
