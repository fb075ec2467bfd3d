//! LU factorization with partial pivoting of the small dense matrices of a
//! step (Mbar = M - rho b^2 / 2 A2, n x n: 10 to 31 coordinates), solved in
//! place. nalgebra's `LU::solve_mut` runs its two triangular solves through
//! generic views: on 10 coordinates one solve took longer than the three
//! products that form its right-hand side, and a corrected step needs up
//! to eleven. Here the factors are stored column-major and both sweeps
//! are column-oriented (`x_i -= l_ij x_j` for all i of column j at once:
//! independent updates over a contiguous column, not a chain of
//! dependent sums), 2 n^2 multiply-adds in a fixed order.

use nalgebra::DMatrix;

/// `P A = L U` (L unit lower triangular), both factors in one
/// column-major array, `perm[i]` the row of A that is row i of P A, and
/// the reciprocals of U's diagonal.
#[derive(Clone, Debug, Default)]
pub struct SmallLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
    inv_diag: Vec<f64>,
}

impl SmallLu {
    /// The factorization of the square `a`, or None if a pivot is zero or
    /// not finite (A singular to working precision).
    pub fn new(a: &DMatrix<f64>) -> Option<Self> {
        let mut lu = SmallLu::default();
        lu.factor(a).then_some(lu)
    }

    /// [`Self::new`] into this one's storage (no allocation once it has
    /// held a factorization of `a`'s size): false, and the factors
    /// unusable, if a pivot is zero or not finite.
    pub fn factor(&mut self, a: &DMatrix<f64>) -> bool {
        let n = a.nrows();
        assert_eq!(n, a.ncols(), "SmallLu: a square matrix");
        self.n = n;
        // (nalgebra's storage is column-major too.)
        let lu = &mut self.lu;
        lu.clear();
        lu.extend_from_slice(a.as_slice());
        let perm = &mut self.perm;
        perm.clear();
        perm.extend(0..n);
        let inv_diag = &mut self.inv_diag;
        inv_diag.clear();
        inv_diag.resize(n, 0.0);
        for k in 0..n {
            // The largest pivot in column k at or below row k.
            let col = &lu[k * n..(k + 1) * n];
            let mut p = k;
            for i in k + 1..n {
                if col[i].abs() > col[p].abs() {
                    p = i;
                }
            }
            let pivot = col[p];
            if pivot == 0.0 || !pivot.is_finite() {
                return false;
            }
            if p != k {
                for j in 0..n {
                    lu.swap(j * n + k, j * n + p);
                }
                perm.swap(k, p);
            }
            let inv = 1.0 / pivot;
            inv_diag[k] = inv;
            for v in &mut lu[k * n + k + 1..(k + 1) * n] {
                *v *= inv;
            }
            // The trailing columns: a_ij -= l_ik u_kj.
            let (head, tail) = lu.split_at_mut((k + 1) * n);
            let l = &head[k * n + k + 1..(k + 1) * n];
            for cj in tail.chunks_exact_mut(n) {
                let u = cj[k];
                if u != 0.0 {
                    for (c, &li) in cj[k + 1..].iter_mut().zip(l) {
                        *c -= li * u;
                    }
                }
            }
        }
        true
    }

    /// A^-1, from the factors by rows: `L Y = P`, then `U X = Y`, each a
    /// sequence of row updates `Y_i -= l_ij Y_j` over contiguous rows of n
    /// (2 n^3 / 3 + n^3 / 2 multiply-adds, vectorized across the
    /// columns), so that a solve becomes one product by X.
    pub fn inverse(&self) -> DMatrix<f64> {
        let mut out = DMatrix::zeros(self.n, self.n);
        self.inverse_into(&mut out, &mut Vec::new());
        out
    }

    /// [`Self::inverse`] into `out` (n x n), `y` (grown to n^2) its work
    /// space: no allocation once they have their sizes.
    pub fn inverse_into(&self, out: &mut DMatrix<f64>, y: &mut Vec<f64>) {
        let n = self.n;
        assert_eq!(out.shape(), (n, n), "SmallLu: shapes");
        // Row-major Y = P I: row i is e_(perm[i]).
        y.clear();
        y.resize(n * n, 0.0);
        for (i, &p) in self.perm.iter().enumerate() {
            y[i * n + p] = 1.0;
        }
        for i in 1..n {
            let (done, rest) = y.split_at_mut(i * n);
            let yi = &mut rest[..n];
            for j in 0..i {
                let l = self.lu[j * n + i];
                if l != 0.0 {
                    for (a, &b) in yi.iter_mut().zip(&done[j * n..(j + 1) * n]) {
                        *a -= l * b;
                    }
                }
            }
        }
        for i in (0..n).rev() {
            let (head, done) = y.split_at_mut((i + 1) * n);
            let yi = &mut head[i * n..];
            for j in i + 1..n {
                let u = self.lu[j * n + i];
                if u != 0.0 {
                    for (a, &b) in yi.iter_mut().zip(&done[(j - i - 1) * n..(j - i) * n]) {
                        *a -= u * b;
                    }
                }
            }
            for a in yi.iter_mut() {
                *a *= self.inv_diag[i];
            }
        }
        for i in 0..n {
            for j in 0..n {
                out[(i, j)] = y[i * n + j];
            }
        }
    }

    /// `x <- A^-1 b`, with `b` given in `x`; `work` (n) is scratch.
    pub fn solve_in_place(&self, x: &mut [f64], work: &mut [f64]) {
        let n = self.n;
        assert!(x.len() == n && work.len() == n, "SmallLu: shapes");
        for (w, &p) in work.iter_mut().zip(&self.perm) {
            *w = x[p];
        }
        // L y = P b, column by column.
        for j in 0..n {
            let yj = work[j];
            if yj != 0.0 {
                let col = &self.lu[j * n + j + 1..(j + 1) * n];
                for (w, &l) in work[j + 1..].iter_mut().zip(col) {
                    *w -= l * yj;
                }
            }
        }
        // U x = y, column by column from the last.
        for j in (0..n).rev() {
            let xj = work[j] * self.inv_diag[j];
            work[j] = xj;
            if xj != 0.0 {
                let col = &self.lu[j * n..j * n + j];
                for (w, &u) in work[..j].iter_mut().zip(col) {
                    *w -= u * xj;
                }
            }
        }
        x.copy_from_slice(work);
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

    /// The inverse from the factors times A is the identity to rounding,
    /// and matches nalgebra's inverse.
    #[test]
    fn the_inverse_inverts() {
        let n = 9;
        let a = DMatrix::from_fn(n, n, |i, j| {
            if i == j && i % 4 == 1 {
                0.0
            } else {
                ((i * 7 + j * 3) % 11) as f64 - 5.0 + 0.1 * (i as f64 - j as f64)
            }
        });
        let x = SmallLu::new(&a).expect("invertible").inverse();
        let id = &x * &a;
        let e = (id - DMatrix::<f64>::identity(n, n)).amax();
        assert!(e < 1e-12, "X A - I: {e}");
        let reference = a.clone().try_inverse().expect("invertible");
        assert!((&x - &reference).amax() < 1e-12 * reference.amax());
    }

    #[test]
    fn a_singular_matrix_is_refused() {
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0]);
        assert!(SmallLu::new(&a).is_none());
        let nan = DMatrix::from_element(2, 2, f64::NAN);
        assert!(SmallLu::new(&nan).is_none());
    }
}
