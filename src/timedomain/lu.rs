//! LU factorization with partial pivoting of the small dense matrices of a
//! step (Mbar = M - rho b^2 / 2 A2, n x n: 10 to 31 coordinates), solved in
//! place. nalgebra's `LU::solve_mut` runs its two triangular solves column
//! by column through generic views: on 10 coordinates one solve took
//! longer than the three products that form its right-hand side, and a
//! corrected step needs up to ten. Here the factors are stored row-major
//! (each row of a triangular sweep is one contiguous dot product) and a
//! solve is 2 n^2 multiply-adds in a fixed order.

use nalgebra::DMatrix;

/// `P A = L U` (L unit lower triangular), the factors in one row-major
/// array, `perm[i]` the row of A that is row i of P A.
#[derive(Clone, Debug)]
pub struct SmallLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
}

impl SmallLu {
    /// The factorization of the square `a`, or None if a pivot is zero or
    /// not finite (A singular to working precision).
    pub fn new(a: &DMatrix<f64>) -> Option<Self> {
        let n = a.nrows();
        assert_eq!(n, a.ncols(), "SmallLu: a square matrix");
        let mut lu: Vec<f64> = (0..n * n).map(|k| a[(k / n, k % n)]).collect();
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            // The largest pivot in column k at or below row k.
            let mut p = k;
            for i in k + 1..n {
                if lu[i * n + k].abs() > lu[p * n + k].abs() {
                    p = i;
                }
            }
            let pivot = lu[p * n + k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            if p != k {
                for j in 0..n {
                    lu.swap(k * n + j, p * n + j);
                }
                perm.swap(k, p);
            }
            for i in k + 1..n {
                let l = lu[i * n + k] / pivot;
                lu[i * n + k] = l;
                if l != 0.0 {
                    for j in k + 1..n {
                        lu[i * n + j] -= l * lu[k * n + j];
                    }
                }
            }
        }
        Some(SmallLu { n, lu, perm })
    }

    /// `x <- A^-1 b`, with `b` given in `x`; `work` (n) is scratch.
    pub fn solve_in_place(&self, x: &mut [f64], work: &mut [f64]) {
        let n = self.n;
        assert!(x.len() == n && work.len() == n, "SmallLu: shapes");
        // L y = P b.
        for i in 0..n {
            let row = &self.lu[i * n..i * n + i];
            let s: f64 = row.iter().zip(&work[..i]).map(|(l, y)| l * y).sum();
            work[i] = x[self.perm[i]] - s;
        }
        // U x = y.
        for i in (0..n).rev() {
            let row = &self.lu[i * n..(i + 1) * n];
            let s: f64 = row[i + 1..]
                .iter()
                .zip(&x[i + 1..])
                .map(|(u, v)| u * v)
                .sum();
            x[i] = (work[i] - s) / row[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against nalgebra's LU on a non-symmetric matrix that needs pivoting
    /// (a zero on the diagonal): the same solution to rounding, and the
    /// residual A x - b at rounding.
    #[test]
    fn solves_as_nalgebra_does_with_pivoting() {
        let n = 12;
        let a = DMatrix::from_fn(n, n, |i, j| {
            if i == j && i % 3 == 0 {
                0.0
            } else {
                ((i * 7 + j * 3) % 11) as f64 - 5.0 + 0.1 * (i as f64 - j as f64)
            }
        });
        let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let lu = SmallLu::new(&a).expect("invertible");
        let mut x = b.clone();
        let mut work = vec![0.0; n];
        lu.solve_in_place(&mut x, &mut work);
        let reference = a
            .clone()
            .lu()
            .solve(&nalgebra::DVector::from_vec(b.clone()));
        let reference = reference.expect("invertible");
        let scale = reference.amax();
        for i in 0..n {
            assert!((x[i] - reference[i]).abs() <= 1e-12 * scale, "{i}");
        }
        let r = &a * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(b);
        assert!(r.amax() < 1e-12 * a.amax() * scale, "residual {}", r.amax());
    }

    #[test]
    fn a_singular_matrix_is_refused() {
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0]);
        assert!(SmallLu::new(&a).is_none());
        let nan = DMatrix::from_element(2, 2, f64::NAN);
        assert!(SmallLu::new(&nan).is_none());
    }
}
