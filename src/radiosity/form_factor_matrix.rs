//! The n × n matrix of form factors F_ij, row-major.

use crate::error::{Error, Result};
use serde::Serialize;

/// A square matrix of form factors, F_ij = `get(i, j)` (from patch i to patch j).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FormFactors {
    n: usize,
    data: Vec<f64>,
}

impl FormFactors {
    /// An n × n matrix of zeros.
    ///
    /// ```
    /// use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::zeros(3).len(), 3);
    /// ```
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            data: vec![0.0; n * n],
        }
    }

    /// A matrix from its rows. Errors: rows of unequal length or not square.
    ///
    /// ```
    /// use luz::radiosity::form_factor_matrix::FormFactors;
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]])?;
    /// assert_eq!(f.get(0, 1), 1.0);
    /// assert!(FormFactors::from_rows(vec![vec![0.0, 1.0]]).is_err());
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn from_rows(rows: Vec<Vec<f64>>) -> Result<Self> {
        let n = rows.len();
        if rows.iter().any(|r| r.len() != n) {
            return Err(Error::Degenerate {
                what: "a form-factor matrix must be square",
            });
        }
        Ok(Self {
            n,
            data: rows.into_iter().flatten().collect(),
        })
    }

    /// The number of patches n.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::zeros(2).len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.n
    }

    /// `true` for a 0 × 0 matrix.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert!(FormFactors::zeros(0).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// F_ij.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::zeros(2).get(1, 0), 0.0);
    /// ```
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.n + j]
    }

    /// Sets F_ij.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// let mut f = FormFactors::zeros(2);
    /// f.set(0, 1, 0.3);
    /// assert_eq!(f.get(0, 1), 0.3);
    /// ```
    pub fn set(&mut self, i: usize, j: usize, value: f64) {
        self.data[i * self.n + j] = value;
    }

    /// Row i: (F_i0, …, F_i,n−1).
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::zeros(2).row(0), &[0.0, 0.0]);
    /// ```
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.n..(i + 1) * self.n]
    }

    /// Row i, mutable.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// let mut f = FormFactors::zeros(2);
    /// f.row_mut(1)[0] = 0.5;
    /// assert_eq!(f.get(1, 0), 0.5);
    /// ```
    pub fn row_mut(&mut self, i: usize) -> &mut [f64] {
        let n = self.n;
        &mut self.data[i * n..(i + 1) * n]
    }

    /// The rows, mutable, for filling in parallel.
    ///
    /// ```
    /// use luz::radiosity::form_factor_matrix::FormFactors;
    /// use rayon::prelude::*;
    /// let mut f = FormFactors::zeros(3);
    /// f.rows_mut().enumerate().for_each(|(i, row)| row[0] = i as f64);
    /// assert_eq!(f.get(2, 0), 2.0);
    /// ```
    pub fn rows_mut(&mut self) -> impl rayon::iter::IndexedParallelIterator<Item = &mut [f64]> {
        use rayon::prelude::*;
        let n = self.n.max(1);
        self.data.par_chunks_mut(n)
    }

    /// The bytes an n × n matrix takes: 8 n² (saturating).
    ///
    /// ```
    /// use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::bytes_for(2736), 59_885_568);
    /// ```
    #[must_use]
    pub fn bytes_for(n: usize) -> u64 {
        (n as u64).saturating_mul(n as u64).saturating_mul(8)
    }

    /// The GiB an n × n matrix takes, 8 n² / 2³⁰, in f64: unlike [`FormFactors::bytes_for`]
    /// it does not saturate, so a message can say how much an absurd room would need.
    ///
    /// ```
    /// use luz::radiosity::form_factor_matrix::FormFactors;
    /// assert_eq!(FormFactors::gib_for(1 << 15), 8.0); // 2³⁰ entries of 8 bytes
    /// assert!(FormFactors::gib_for(1 << 40) > 1e15); // 2⁸³ bytes, past u64
    /// ```
    #[must_use]
    pub fn gib_for(n: usize) -> f64 {
        8.0 * (n as f64).powi(2) / (1u64 << 30) as f64
    }

    /// Σ_j F_ij: 1 for a patch in a closed room, less in an open one.
    ///
    /// ```
    /// # use luz::radiosity::form_factor_matrix::FormFactors;
    /// let f = FormFactors::from_rows(vec![vec![0.0, 0.25], vec![0.5, 0.0]])?;
    /// assert_eq!(f.row_sum(0), 0.25);
    /// # Ok::<(), luz::Error>(())
    /// ```
    pub fn row_sum(&self, i: usize) -> f64 {
        self.row(i).iter().sum()
    }
}
