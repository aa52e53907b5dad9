//! A family's measurements as a table: one row per method and setting, accuracy columns apart
//! from timing columns (timings change from run to run and machine to machine; accuracy does
//! not), printed as text or CSV and drawn by [`super::chart`].

use crate::report::{Lang, Texts};
use serde::Serialize;

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// A label (the method, the precision, a case).
    Label,
    /// A setting or a measured error: the same on every run.
    Accuracy,
    /// A timing: different on every run.
    Timing,
}

/// One column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Column {
    /// Its name (`method`, `distance_ratio`, `relative_error`, `ns_per_test`).
    pub name: &'static str,
    /// What it holds.
    pub kind: Kind,
}

/// One cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Cell {
    /// Words.
    Text(String),
    /// A number (NaN: not applicable).
    Number(f64),
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.to_string())
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Cell::Text(s)
    }
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Cell::Number(x)
    }
}

impl From<usize> for Cell {
    fn from(x: usize) -> Self {
        Cell::Number(x as f64)
    }
}

/// What a chart plots: `y` against `x`, one series per distinct value of the `series` columns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Chart {
    /// Its title.
    pub title: &'static str,
    /// The column on the x axis.
    pub x: &'static str,
    /// The column on the y axis.
    pub y: &'static str,
    /// The columns whose values name a series (`method`, `precision`).
    pub series: &'static [&'static str],
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Mark the Pareto front (the points no other point beats on both axes, lower being
    /// better on both): for a chart of error against cost.
    pub pareto: bool,
    /// Horizontal reference lines, labelled (the f32 and f64 rounding floors).
    pub floors: Vec<(String, f64)>,
    /// Draw each series as one point: its largest y at its first x (a method's worst error
    /// against its cost).
    pub worst_per_series: bool,
    /// Draw only the rows whose label column (first) has one of these values (second); all
    /// rows when empty.
    pub only: Vec<(&'static str, &'static str)>,
}

impl Chart {
    /// `y` against `x`, one series per value of the `series` columns, linear axes, nothing
    /// else; the setters below add the rest.
    ///
    /// ```
    /// use luz::study::table::Chart;
    /// let c = Chart::new("error against cost", "ns", "error", &["method"]).log(true, true).pareto();
    /// assert!(c.log_x && c.log_y && c.pareto && c.worst_per_series);
    /// ```
    #[must_use]
    pub fn new(
        title: &'static str,
        x: &'static str,
        y: &'static str,
        series: &'static [&'static str],
    ) -> Self {
        Chart {
            title,
            x,
            y,
            series,
            log_x: false,
            log_y: false,
            pareto: false,
            floors: Vec::new(),
            worst_per_series: false,
            only: Vec::new(),
        }
    }

    /// Logarithmic axes.
    #[must_use]
    pub fn log(mut self, x: bool, y: bool) -> Self {
        self.log_x = x;
        self.log_y = y;
        self
    }

    /// A chart of error against cost: the Pareto front marked, each series as its worst point.
    #[must_use]
    pub fn pareto(mut self) -> Self {
        self.pareto = true;
        self.worst_per_series = true;
        self
    }

    /// The Pareto front marked, every row a point (settings of one method are points apart).
    #[must_use]
    pub fn pareto_of_settings(mut self) -> Self {
        self.pareto = true;
        self
    }

    /// A horizontal reference line.
    #[must_use]
    pub fn floor(mut self, label: &str, y: f64) -> Self {
        self.floors.push((label.to_string(), y));
        self
    }

    /// Only the rows whose `column` holds `value`; called again, also those with the next value.
    ///
    /// ```
    /// use luz::study::table::Chart;
    /// let c = Chart::new("t", "x", "y", &["sweep"]).only("sweep", "a").only("sweep", "b");
    /// assert_eq!(c.only, vec![("sweep", "a"), ("sweep", "b")]);
    /// ```
    #[must_use]
    pub fn only(mut self, column: &'static str, value: &'static str) -> Self {
        self.only.push((column, value));
        self
    }
}

/// A family's study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table {
    /// The family's name (`sphere`).
    pub family: &'static str,
    /// What was measured.
    pub title: &'static str,
    /// The same in Portuguese.
    pub title_pt: &'static str,
    /// The columns.
    pub columns: Vec<Column>,
    /// The rows.
    pub rows: Vec<Vec<Cell>>,
    /// What to draw.
    pub charts: Vec<Chart>,
    /// What the measurements say: the fastest method that meets 10⁻⁶, where each fails, in
    /// both languages.
    pub findings: Vec<Texts>,
}

/// A label column.
pub const fn label(name: &'static str) -> Column {
    Column {
        name,
        kind: Kind::Label,
    }
}

/// An accuracy (or setting) column.
pub const fn accuracy(name: &'static str) -> Column {
    Column {
        name,
        kind: Kind::Accuracy,
    }
}

/// A timing column.
pub const fn timing(name: &'static str) -> Column {
    Column {
        name,
        kind: Kind::Timing,
    }
}

impl Table {
    /// An empty table with these columns, titled in English and Portuguese.
    #[must_use]
    pub fn new(
        family: &'static str,
        [title, title_pt]: [&'static str; 2],
        columns: Vec<Column>,
    ) -> Self {
        Table {
            family,
            title,
            title_pt,
            columns,
            rows: Vec::new(),
            charts: Vec::new(),
            findings: Vec::new(),
        }
    }

    /// Appends a row. Precondition: one cell per column.
    pub fn push(&mut self, row: Vec<Cell>) {
        debug_assert_eq!(row.len(), self.columns.len(), "{}", self.family);
        self.rows.push(row);
    }

    /// The index of the column called `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name)
    }

    /// The numbers of column `name` (NaN for text cells).
    #[must_use]
    pub fn numbers(&self, name: &str) -> Vec<f64> {
        let Some(k) = self.column(name) else {
            return Vec::new();
        };
        self.rows
            .iter()
            .map(|r| match &r[k] {
                Cell::Number(x) => *x,
                Cell::Text(_) => f64::NAN,
            })
            .collect()
    }

    /// The text of a row's label columns `names`, joined by a space.
    #[must_use]
    pub fn series_name(&self, row: &[Cell], names: &[&str]) -> String {
        names
            .iter()
            .filter_map(|n| self.column(n))
            .map(|k| cell_text(&row[k]))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The table as CSV: a header of column names, then the rows; numbers with 7 significant
    /// digits (NaN empty). Only the accuracy and label columns when `accuracy_only`.
    ///
    /// ```
    /// use luz::study::table::{Table, label, accuracy, timing};
    /// let mut t = Table::new("demo", ["a demo", "uma demonstração"], vec![label("method"), accuracy("error"), timing("ns")]);
    /// t.push(vec!["a".into(), 1.5e-9.into(), 12.0.into()]);
    /// assert_eq!(t.to_csv(false), "method,error,ns\na,1.500000e-9,1.200000e1\n");
    /// assert_eq!(t.to_csv(true), "method,error\na,1.500000e-9\n");
    /// ```
    #[must_use]
    pub fn to_csv(&self, accuracy_only: bool) -> String {
        let keep: Vec<usize> = (0..self.columns.len())
            .filter(|&k| !accuracy_only || self.columns[k].kind != Kind::Timing)
            .collect();
        let mut out = keep
            .iter()
            .map(|&k| self.columns[k].name)
            .collect::<Vec<_>>()
            .join(",");
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = keep
                .iter()
                .map(|&k| match &row[k] {
                    Cell::Text(s) => csv_text(s),
                    Cell::Number(x) if x.is_nan() => String::new(),
                    Cell::Number(x) => format!("{x:.6e}"),
                })
                .collect();
            out += &cells.join(",");
            out.push('\n');
        }
        out
    }

    /// The table as aligned text in `lang`, with its findings: numbers to 4 significant
    /// figures as the language writes them (decimal comma in Portuguese, powers of ten as
    /// `× 10⁻⁶`, never e-notation). The column and method names are the CSV's identifiers, the
    /// same in both languages.
    ///
    /// ```
    /// use luz::report::Lang;
    /// use luz::study::table::{Table, label, accuracy};
    /// let mut t = Table::new("demo", ["a demo", "uma demonstração"], vec![label("method"), accuracy("error")]);
    /// t.push(vec!["a".into(), 1.5e-9.into()]);
    /// assert!(t.to_text(Lang::Pt).contains("1,5 × 10⁻⁹") && t.to_text(Lang::Pt).contains("uma demonstração"));
    /// assert!(t.to_text(Lang::En).contains("1.5 × 10⁻⁹") && !t.to_text(Lang::En).contains("e-9"));
    /// ```
    #[must_use]
    pub fn to_text(&self, lang: Lang) -> String {
        let cells: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| r.iter().map(|c| cell_text_in(c, lang)).collect())
            .collect();
        let widths: Vec<usize> = (0..self.columns.len())
            .map(|k| {
                cells
                    .iter()
                    .map(|r| r[k].chars().count())
                    .chain([self.columns[k].name.len()])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let title = lang.pick(self.title, self.title_pt);
        let mut out = format!("{} — {title}\n\n", self.family);
        let line = |vals: Vec<String>| {
            vals.iter()
                .enumerate()
                .map(|(k, v)| format!("{v:>w$}", w = widths[k]))
                .collect::<Vec<_>>()
                .join("  ")
        };
        out += &line(self.columns.iter().map(|c| c.name.to_string()).collect());
        out.push('\n');
        for r in cells {
            out += &line(r);
            out.push('\n');
        }
        if !self.findings.is_empty() {
            out.push('\n');
            for f in &self.findings {
                out += &format!("- {}\n", f.get(lang));
            }
        }
        out
    }
}

/// A cell as `lang` writes it: numbers to 4 significant figures.
fn cell_text_in(c: &Cell, lang: Lang) -> String {
    match c {
        Cell::Text(s) => s.clone(),
        Cell::Number(x) if x.is_nan() => "—".into(),
        Cell::Number(x) => lang.num_to(*x, 4),
    }
}

/// A cell as text for series names: numbers with 4 significant digits.
fn cell_text(c: &Cell) -> String {
    match c {
        Cell::Text(s) => s.clone(),
        Cell::Number(x) if x.is_nan() => "—".into(),
        Cell::Number(x) if *x == 0.0 => "0".into(),
        Cell::Number(x) if x.fract() == 0.0 && x.abs() < 1e7 => format!("{x}"),
        Cell::Number(x) => format!("{x:.3e}"),
    }
}

fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}
