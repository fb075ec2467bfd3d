//! Products by a matrix most of whose rows are sparse: the state-space
//! form's A ([`super::statespace::assemble_rational`]). Of its 2 n + N_L
//! rows only the n rows of q'' are dense; the n rows of q (q' = I q') and
//! the N_L lag rows (`x_L' = E q' + Lambda x_L`, E one entry per row in
//! Roger's form) have one or two entries, and a diagonal similarity
//! (balancing) keeps that pattern. So `A X` costs about `n (2 n + N_L)`
//! multiply-adds per column of X instead of `(2 n + N_L)^2`: an eighth on
//! the shipped model, full or reduced.

use nalgebra::DMatrix;
use num_complex::Complex64;

/// Rows with at most this many nonzeros are kept as entries, the others
/// as a dense block (the lag and q rows have one or two).
pub const SPARSE_ROW: usize = 4;

/// A square matrix split by rows: the dense rows as one block, the
/// others as their nonzero entries.
#[derive(Clone, Debug)]
pub struct RowSplit {
    size: usize,
    /// The rows with more than [`SPARSE_ROW`] nonzeros, in order, and
    /// those rows transposed (size x rows.len()).
    rows: Vec<usize>,
    block_t: DMatrix<f64>,
    /// The other rows, each as (row, end): its entries are those of
    /// `entries` from the previous row's end to its own.
    sparse: Vec<(usize, usize)>,
    /// (column, value) of the sparse rows' nonzeros.
    entries: Vec<(usize, f64)>,
}

impl RowSplit {
    pub fn new(a: &DMatrix<f64>) -> Self {
        let size = a.nrows();
        assert_eq!(size, a.ncols(), "a square matrix");
        let mut rows = Vec::new();
        let mut sparse = Vec::new();
        let mut entries = Vec::new();
        for i in 0..size {
            let row = a.row(i);
            let nonzero = row.iter().filter(|v| **v != 0.0).count();
            if nonzero > SPARSE_ROW {
                rows.push(i);
            } else {
                entries.extend(
                    row.iter()
                        .enumerate()
                        .filter(|(_, v)| **v != 0.0)
                        .map(|(j, v)| (j, *v)),
                );
                sparse.push((i, entries.len()));
            }
        }
        let block_t = a.select_rows(&rows).transpose();
        RowSplit {
            size,
            rows,
            block_t,
            sparse,
            entries,
        }
    }

    /// Multiply-adds per column of a product, against `size` for a dense
    /// matrix's.
    pub fn cost(&self) -> usize {
        self.rows.len() * self.size + self.entries.len()
    }

    /// `out_t = alpha x_t A^T`: the product `alpha A x` transposed, from
    /// x transposed (x_t: k x size; `dense_t`, k x rows.len(), is work
    /// space). In this layout a sparse row of A is a sum of contiguous
    /// columns of x_t, and the dense rows one product. With alpha a power
    /// of two the bits are those of `(alpha A) x`'s rounded alike.
    pub fn mul_t(
        &self,
        alpha: f64,
        x_t: &DMatrix<f64>,
        out_t: &mut DMatrix<f64>,
        dense_t: &mut DMatrix<f64>,
    ) {
        let k = x_t.nrows();
        debug_assert_eq!(x_t.ncols(), self.size);
        debug_assert_eq!(out_t.shape(), (k, self.size));
        debug_assert_eq!(dense_t.shape(), (k, self.rows.len()));
        dense_t.gemm(alpha, x_t, &self.block_t, 0.0);
        let x = x_t.as_slice();
        let d = dense_t.as_slice();
        let out = out_t.as_mut_slice();
        for (r, &i) in self.rows.iter().enumerate() {
            out[i * k..(i + 1) * k].copy_from_slice(&d[r * k..(r + 1) * k]);
        }
        let mut start = 0;
        for &(i, end) in &self.sparse {
            let col = &mut out[i * k..(i + 1) * k];
            match self.entries[start..end] {
                [(j, v)] => {
                    let c = alpha * v;
                    for (o, x) in col.iter_mut().zip(&x[j * k..(j + 1) * k]) {
                        *o = c * x;
                    }
                }
                [(j1, v1), (j2, v2)] => {
                    let (c1, c2) = (alpha * v1, alpha * v2);
                    let (x1, x2) = (&x[j1 * k..(j1 + 1) * k], &x[j2 * k..(j2 + 1) * k]);
                    for ((o, a), b) in col.iter_mut().zip(x1).zip(x2) {
                        *o = c1 * a + c2 * b;
                    }
                }
                ref entries => {
                    col.fill(0.0);
                    for &(j, v) in entries {
                        let c = alpha * v;
                        for (o, x) in col.iter_mut().zip(&x[j * k..(j + 1) * k]) {
                            *o += c * x;
                        }
                    }
                }
            }
            start = end;
        }
    }

    /// `A x` for a complex x.
    pub fn apply(&self, x: &[Complex64]) -> Vec<Complex64> {
        debug_assert_eq!(x.len(), self.size);
        let mut out = vec![Complex64::new(0.0, 0.0); self.size];
        for (r, &i) in self.rows.iter().enumerate() {
            let row = &self.block_t.as_slice()[r * self.size..(r + 1) * self.size];
            out[i] = row.iter().zip(x).map(|(a, x)| x * a).sum();
        }
        let mut start = 0;
        for &(i, end) in &self.sparse {
            out[i] = self.entries[start..end]
                .iter()
                .map(|&(j, v)| x[j] * v)
                .sum();
            start = end;
        }
        out
    }

    /// `A^T z` for a complex z.
    pub fn apply_t(&self, z: &[Complex64]) -> Vec<Complex64> {
        debug_assert_eq!(z.len(), self.size);
        let mut out = vec![Complex64::new(0.0, 0.0); self.size];
        for (r, &i) in self.rows.iter().enumerate() {
            let row = &self.block_t.as_slice()[r * self.size..(r + 1) * self.size];
            let zi = z[i];
            for (o, a) in out.iter_mut().zip(row) {
                *o += zi * a;
            }
        }
        let mut start = 0;
        for &(i, end) in &self.sparse {
            for &(j, v) in &self.entries[start..end] {
                out[j] += z[i] * v;
            }
            start = end;
        }
        out
    }

    /// The dense rows' count.
    pub fn dense_rows(&self) -> usize {
        self.rows.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_split_product_is_the_product() {
        let n = 9;
        // Rows 0..3 one entry, 3..6 dense, 6..9 two entries.
        let a = DMatrix::from_fn(n, n, |i, j| match i {
            0..=2 => {
                if j == i + 3 {
                    1.5
                } else {
                    0.0
                }
            }
            3..=5 => ((i * n + j) as f64 * 0.37).sin(),
            _ => {
                if j == i || j == i - 3 {
                    -0.25 * (j as f64 + 1.0)
                } else {
                    0.0
                }
            }
        });
        let split = RowSplit::new(&a);
        assert_eq!(split.dense_rows(), 3);
        assert_eq!(split.cost(), 3 * n + 3 + 6);
        let x = DMatrix::from_fn(n, 4, |i, j| ((i + 2 * j) as f64 * 0.71).cos());
        let mut out = DMatrix::from_element(4, n, f64::NAN);
        let mut dense = DMatrix::zeros(4, 3);
        split.mul_t(0.5, &x.transpose(), &mut out, &mut dense);
        let want = (&a * &x * 0.5).transpose();
        assert!((&out - &want).amax() < 1e-15, "{}", (&out - &want).amax());
        // Complex vectors, both ways.
        let z: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new((i as f64 * 0.3).sin(), (i as f64 * 0.8).cos()))
            .collect();
        let dense = a.map(|v| Complex64::new(v, 0.0));
        let zv = nalgebra::DVector::from_column_slice(&z);
        for (got, want) in [
            (split.apply(&z), &dense * &zv),
            (split.apply_t(&z), dense.transpose() * &zv),
        ] {
            let err = got
                .iter()
                .zip(want.iter())
                .map(|(g, w)| (g - w).norm())
                .fold(0.0, f64::max);
            assert!(err < 1e-15, "{err}");
        }
    }
}
