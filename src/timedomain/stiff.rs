//! The stiff oscillatory pairs of the rational state-space model
//! ([`super::statespace::assemble_rational`]), for the corrected step of
//! order [`super::outofplane::STIFF`]: its eigenvalues near the
//! structure's fastest normal modes, with their right and left
//! eigenvectors, found by inverse iteration on A's blocks instead of A's
//! whole real modal form (2.2 ms at 80 states, 54 ms at 248, against
//! some 0.1 ms for the pairs: docs/timedomain.md, "Stiff pairs").
//!
//! With `x = (q, q', x_L)` and A = [[0, I, 0], [A_qq, A_qv, A_qL], [0, E,
//! Lambda]] (Lambda the lag rates' diagonal), a shifted solve
//! `(A - sigma I) y = r` reduces to the n x n system
//! `S(sigma) y_q = r_v - (A_qv - sigma I) r_q - A_qL (Lambda - sigma)^-1
//! (r_L - E r_q)`, `S(sigma) = A_qq + sigma (A_qv - sigma I) - sigma A_qL
//! (Lambda - sigma)^-1 E`, then `y_q' = r_q + sigma y_q` and `y_L =
//! (Lambda - sigma)^-1 (r_L - E y_q')`; the transposed solve `(A - sigma
//! I)^T z = w` by S(sigma)^T: `S^T z_q' = w_q + sigma w_q' - sigma E^T
//! (Lambda - sigma)^-1 w_L`, `z_L = (Lambda - sigma)^-1 (w_L - A_qL^T
//! z_q')`, `z_q = w_q' - (A_qv^T - sigma I) z_q' - E^T z_L` (substitute
//! the q and lag rows into the rate rows). The iteration starts at the
//! undamped mode (i omega, phi), and updates the shift by the two-sided
//! Rayleigh quotient `z^T A y / z^T y` (cubic convergence).

use super::statespace::{StateSpace, Structure};
use super::structured::RowSplit;
use crate::structure::eigen::normal_modes;
use nalgebra::DMatrix;
use num_complex::Complex64 as C;

/// At most this many shifted solves per pair.
const ITERATIONS: usize = 8;

/// A pair is converged when both residuals, `|A y - lambda y| / (|lambda|
/// |y|)` and the same of z^T, are below this (ample: the pairs' coupling
/// to the rest, of first order in the schedule's move, is left out, and
/// the step is exact at the cached schedule whatever the vectors; the
/// two-sided Rayleigh quotient is good to about the residuals' product,
/// 1e-11 here). On the shipped model the first solve from the starts of
/// [`stiff_pairs`] (their Rayleigh quotient the shift) leaves 2e-6 to
/// 7e-6 at m = 10 and a median of 2.3e-6 (at most 1.4e-3) on the full
/// model, the second 1e-15: with 1e-5 most pairs take one solve instead
/// of two, and the corrected steps' outputs (V and rho every 1 ms step,
/// tolerances 0.02 and 0.03, m = 10 and the full model) agree with those
/// of 1e-6 to three digits of their difference to the exact schedule.
const CONVERGED: f64 = 1e-5;

/// An eigenvalue of A (Im > 0) with its right eigenvector `right` and the
/// left one `left` (`left^T A = lambda left^T`), scaled so that
/// `left^T right = 1` (no conjugate).
#[derive(Clone, Debug)]
pub struct Pair {
    pub lambda: C,
    pub right: Vec<C>,
    pub left: Vec<C>,
}

/// A's blocks, read from the assembled matrix.
struct Blocks<'a> {
    a: &'a DMatrix<f64>,
    n: usize,
    nl: usize,
    /// Per distinct lag rate r: `sum_(l: Lambda_l = r) A_qL[:, l] E[l, :]`
    /// (n x n; Roger's form shares each root across the coordinates), so
    /// that S(sigma)'s lag part is `sum_r G_r / (r - sigma)`.
    groups: Vec<(f64, DMatrix<f64>)>,
    split: RowSplit,
    /// E, A_qv and A_qL, contiguous.
    e: DMatrix<f64>,
    a_v: DMatrix<f64>,
    a_l: DMatrix<f64>,
}

type Lu = nalgebra::LU<C, nalgebra::Dyn, nalgebra::Dyn>;

/// `m x` (or `m^T x`) for a real m and a complex x (a matrix without
/// rows, E of a model without lags, gives zeros: its columns are empty).
fn mv(m: &DMatrix<f64>, x: &[C], transpose: bool) -> Vec<C> {
    let rows = m.nrows();
    let column = |j: usize| &m.as_slice()[j * rows..(j + 1) * rows];
    if transpose {
        (0..m.ncols())
            .map(|j| column(j).iter().zip(x).map(|(a, x)| x * a).sum())
            .collect()
    } else {
        let mut y = vec![C::new(0.0, 0.0); rows];
        for (j, &xj) in x.iter().enumerate().take(m.ncols()) {
            for (y, a) in y.iter_mut().zip(column(j)) {
                *y += xj * a;
            }
        }
        y
    }
}

fn dot(a: &[C], b: &[C]) -> C {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

fn norm(a: &[C]) -> f64 {
    a.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt()
}

/// `v / |v|` (None for a zero or non-finite v).
fn normalized(mut v: Vec<C>) -> Option<Vec<C>> {
    let s = norm(&v);
    if !(s > 0.0 && s.is_finite()) {
        return None;
    }
    for x in &mut v {
        *x /= s;
    }
    Some(v)
}

impl<'a> Blocks<'a> {
    fn new(ss: &'a StateSpace) -> Self {
        let (n, a) = (ss.n, &ss.a);
        let nl = ss.len() - 2 * n;
        let mut groups: Vec<(f64, DMatrix<f64>)> = Vec::new();
        for l in 0..nl {
            let o = 2 * n + l;
            let r = a[(o, o)];
            let k = match groups.iter().position(|(g, _)| *g == r) {
                Some(k) => k,
                None => {
                    groups.push((r, DMatrix::zeros(n, n)));
                    groups.len() - 1
                }
            };
            let g = &mut groups[k].1;
            for j in 0..n {
                let e = a[(o, n + j)];
                if e != 0.0 {
                    for i in 0..n {
                        g[(i, j)] += a[(n + i, o)] * e;
                    }
                }
            }
        }
        Blocks {
            a,
            n,
            nl,
            groups,
            split: RowSplit::new(a),
            e: a.view((2 * n, n), (nl, n)).into_owned(),
            a_v: a.view((n, n), (n, n)).into_owned(),
            a_l: a.view((n, 2 * n), (n, nl)).into_owned(),
        }
    }

    fn lambda(&self, j: usize) -> f64 {
        let o = 2 * self.n + j;
        self.a[(o, o)]
    }

    /// A's blocks E (N_L x n), A_qv (n x n) and A_qL (n x N_L).
    fn coupling(&self) -> (&DMatrix<f64>, &DMatrix<f64>, &DMatrix<f64>) {
        (&self.e, &self.a_v, &self.a_l)
    }

    /// `y = A x` (A's sparse rows by their entries: [`RowSplit`]).
    fn apply(&self, x: &[C]) -> Vec<C> {
        self.split.apply(x)
    }

    /// `y = A^T x`.
    fn apply_t(&self, x: &[C]) -> Vec<C> {
        self.split.apply_t(x)
    }

    /// S(sigma) (module docs).
    fn reduced(&self, sigma: C) -> DMatrix<C> {
        let (n, a) = (self.n, self.a);
        let inv: Vec<C> = self.groups.iter().map(|(r, _)| 1.0 / (r - sigma)).collect();
        DMatrix::from_fn(n, n, |i, j| {
            let lag: C = self
                .groups
                .iter()
                .zip(&inv)
                .map(|((_, g), inv)| g[(i, j)] * inv)
                .sum();
            let mut s = a[(n + i, j)] + sigma * a[(n + i, n + j)] - sigma * lag;
            if i == j {
                s -= sigma * sigma;
            }
            s
        })
    }

    /// `(A - sigma I)^-1 r`, by S(sigma)'s LU.
    fn solve(&self, lu: &Lu, sigma: C, r: &[C]) -> Option<Vec<C>> {
        let (n, nl) = (self.n, self.nl);
        let (e, a_v, a_l) = self.coupling();
        let (rq, rv, rl) = (&r[..n], &r[n..2 * n], &r[2 * n..]);
        let er = mv(e, rq, false);
        let t: Vec<C> = (0..nl)
            .map(|l| (rl[l] - er[l]) / (self.lambda(l) - sigma))
            .collect();
        let (vr, lt) = (mv(a_v, rq, false), mv(a_l, &t, false));
        let rhs = nalgebra::DVector::from_fn(n, |i, _| rv[i] - (vr[i] - sigma * rq[i]) - lt[i]);
        let yq = lu.solve(&rhs)?;
        let mut y = Vec::with_capacity(2 * n + nl);
        y.extend(yq.iter());
        y.extend((0..n).map(|i| rq[i] + sigma * yq[i]));
        let ey = mv(e, &y[n..2 * n], false);
        y.extend((0..nl).map(|l| (rl[l] - ey[l]) / (self.lambda(l) - sigma)));
        Some(y)
    }

    /// `(A - sigma I)^-T w`, by S(sigma)^T's LU.
    fn solve_t(&self, lu_t: &Lu, sigma: C, w: &[C]) -> Option<Vec<C>> {
        let (n, nl) = (self.n, self.nl);
        let (e, a_v, a_l) = self.coupling();
        let (wq, wv, wl) = (&w[..n], &w[n..2 * n], &w[2 * n..]);
        let u: Vec<C> = (0..nl).map(|l| wl[l] / (self.lambda(l) - sigma)).collect();
        let eu = mv(e, &u, true);
        let rhs = nalgebra::DVector::from_fn(n, |j, _| wq[j] + sigma * wv[j] - sigma * eu[j]);
        let zv: Vec<C> = lu_t.solve(&rhs)?.iter().copied().collect();
        let az = mv(a_l, &zv, true);
        let zl: Vec<C> = (0..nl)
            .map(|l| (wl[l] - az[l]) / (self.lambda(l) - sigma))
            .collect();
        let (av, el) = (mv(a_v, &zv, true), mv(e, &zl, true));
        let mut z = Vec::with_capacity(2 * n + nl);
        z.extend((0..n).map(|j| wv[j] - (av[j] - sigma * zv[j]) - el[j]));
        z.extend(zv);
        z.extend(zl);
        Some(z)
    }

    /// The eigenpair nearest the shift `sigma`, from the right start `y`
    /// and the left one `z`: None unless converged ([`CONVERGED`]).
    fn refine(&self, mut sigma: C, mut y: Vec<C>, mut z: Vec<C>) -> Option<Pair> {
        for _ in 0..ITERATIONS {
            let s = self.reduced(sigma);
            let lu = s.clone().lu();
            let lu_t = s.transpose().lu();
            // (S exactly singular: sigma is the eigenvalue to rounding.)
            if let (Some(y1), Some(z1)) =
                (self.solve(&lu, sigma, &y), self.solve_t(&lu_t, sigma, &z))
            {
                y = normalized(y1)?;
                z = normalized(z1)?;
            }
            let (ay, az) = (self.apply(&y), self.apply_t(&z));
            let zy = dot(&z, &y);
            if zy.norm() == 0.0 {
                return None;
            }
            sigma = dot(&z, &ay) / zy;
            let residual = |v: &[C], av: &[C]| {
                let r: Vec<C> = av.iter().zip(v).map(|(av, v)| av - sigma * v).collect();
                norm(&r) / (sigma.norm() * norm(v))
            };
            if residual(&y, &ay) < CONVERGED && residual(&z, &az) < CONVERGED {
                let zy = dot(&z, &y);
                let left = z.iter().map(|v| v / zy).collect();
                return Some(Pair {
                    lambda: sigma,
                    right: y,
                    left,
                });
            }
        }
        None
    }
}

/// The eigenpairs of `ss.a` (Im lambda > 0) that continue the normal
/// modes of `st` with omega h above `0.75 turn`, whose |lambda| h is above
/// `turn`; each eigenvalue once, in the modes' order. A mode whose
/// iteration does not converge is left out (its pair then stays in the
/// cubic's part). A function of its arguments alone.
pub fn stiff_pairs(ss: &StateSpace, st: &Structure, h: f64, turn: f64) -> Vec<Pair> {
    let n = ss.n;
    let Ok((w2, shapes)) = normal_modes(&st.stiffness, &st.mass, n) else {
        return Vec::new();
    };
    let blocks = Blocks::new(ss);
    let mut pairs: Vec<Pair> = Vec::new();
    for (j, &w2) in w2.iter().enumerate() {
        let omega = w2.max(0.0).sqrt();
        if omega * h <= 0.75 * turn {
            continue;
        }
        let sigma = C::new(0.0, omega);
        // (phi, i omega phi, the lags it drives: (sigma - Lambda)^-1 E q').
        let mut y = vec![C::new(0.0, 0.0); ss.len()];
        for i in 0..n {
            y[i] = C::new(shapes[(i, j)], 0.0);
            y[n + i] = sigma * shapes[(i, j)];
        }
        for l in 0..blocks.nl {
            let o = 2 * n + l;
            let e: C = (0..n).map(|k| y[n + k] * ss.a[(o, n + k)]).sum();
            y[o] = e / (sigma - blocks.lambda(l));
        }
        // The left start continues the undamped mode's left vector the
        // same way (z^T A = lambda z^T by A's block columns: z_q' = M phi,
        // z_q = A_qq^T z_q' / sigma, z_L = (sigma - Lambda)^-1 A_qL^T z_q').
        let mut z = vec![C::new(0.0, 0.0); ss.len()];
        for i in 0..n {
            z[n + i] = (0..n)
                .map(|k| C::new(st.mass[(i, k)] * shapes[(k, j)], 0.0))
                .sum();
        }
        for i in 0..n {
            z[i] = (0..n).map(|k| z[n + k] * ss.a[(n + k, i)]).sum::<C>() / sigma;
        }
        for l in 0..blocks.nl {
            let o = 2 * n + l;
            let e: C = (0..n).map(|k| z[n + k] * ss.a[(n + k, o)]).sum();
            z[o] = e / (sigma - blocks.lambda(l));
        }
        let (Some(y), Some(z)) = (normalized(y), normalized(z)) else {
            continue;
        };
        // The first shift: the starts' two-sided Rayleigh quotient, the
        // eigenvalue to first order in the damping and the air forces
        // (from i omega, the first solve left residuals of 2e-4 and 2e-2
        // on the shipped model, and a second solve was needed).
        // (i omega where the quotient is not finite or strays by half of
        // omega: a start that poor would converge to another pair.)
        let zy = dot(&z, &y);
        let rq = dot(&z, &blocks.apply(&y)) / zy;
        let near = rq.is_finite() && (rq - sigma).norm() < 0.5 * omega;
        let sigma = if near { rq } else { sigma };
        let Some(p) = blocks.refine(sigma, y, z) else {
            continue;
        };
        let distinct = pairs
            .iter()
            .all(|q| (q.lambda - p.lambda).norm() > 1e-6 * p.lambda.norm());
        if p.lambda.im > 0.0 && p.lambda.norm() * h > turn && distinct {
            pairs.push(p);
        }
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::timedomain::rational::RationalAero;
    use crate::timedomain::statespace::assemble_rational;

    /// A 3-coordinate structure with stiff modes and two lags per
    /// coordinate, the aerodynamic matrices dense (coupling everything).
    fn model(v: f64) -> (StateSpace, Structure) {
        let n = 3;
        let mass = DMatrix::from_row_slice(n, n, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.05, 0.0, 0.05, 0.5]);
        let stiffness = DMatrix::from_row_slice(
            n,
            n,
            &[
                8.0e6, -1.0e6, 0.0, -1.0e6, 2.0e7, -3.0e6, 0.0, -3.0e6, 6.0e7,
            ],
        );
        let damping = &stiffness * 2e-6;
        let st = Structure {
            mass,
            damping,
            stiffness,
        };
        let f = |i: usize, j: usize, s: f64| ((i * 3 + j) as f64 * 0.7 + s).cos();
        let roots = vec![-0.2, -0.2, -0.2, -0.8, -0.8, -0.8];
        let aero = RationalAero {
            a0: DMatrix::from_fn(n, n, |i, j| 0.3 * f(i, j, 0.1)),
            a1: DMatrix::from_fn(n, n, |i, j| 0.2 * f(i, j, 0.5)),
            a2: DMatrix::from_fn(n, n, |i, j| 0.01 * f(i, j, 0.9)),
            d: DMatrix::from_fn(n, 6, |i, j| 0.5 * f(i, j, 1.3)),
            e: DMatrix::from_fn(
                6,
                n,
                |i, j| if j == i % 3 { 1.0 } else { 0.1 * f(i, j, 2.0) },
            ),
            roots,
        };
        (assemble_rational(&st, &aero, 0.05, v, 1.2), st)
    }

    /// Each pair's lambda within 1e-10 of one of A's eigenvalues from
    /// nalgebra's Schur form (an independent path; balanced: the rates'
    /// rows are 1e4 times the coordinates').
    fn assert_eigenvalues_of_a(ss: &StateSpace, pairs: &[Pair]) {
        let mut balanced = ss.a.clone();
        crate::timedomain::statespace::balance(&mut balanced);
        let eig = balanced.complex_eigenvalues();
        for p in pairs {
            let nearest = eig
                .iter()
                .map(|e| (e - p.lambda).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-10 * p.lambda.norm(),
                "{} from {nearest:.1e}",
                p.lambda
            );
        }
    }

    /// A model without lag states (E is 0 x n) has its stiff pairs, A's
    /// eigenvalues (order 5 once indexed out of bounds there).
    #[test]
    fn a_model_without_lags_has_its_stiff_pairs_too() {
        let (_, st) = model(300.0);
        let n = st.mass.nrows();
        let aero = RationalAero {
            a0: DMatrix::from_fn(n, n, |i, j| 0.3 * ((i * 3 + j) as f64).cos()),
            a1: DMatrix::from_fn(n, n, |i, j| 0.2 * ((i * 3 + j) as f64 + 0.5).cos()),
            a2: DMatrix::zeros(n, n),
            d: DMatrix::zeros(n, 0),
            e: DMatrix::zeros(0, n),
            roots: Vec::new(),
        };
        let ss = assemble_rational(&st, &aero, 0.05, 300.0, 1.2);
        assert_eq!(ss.len(), 2 * n);
        let pairs = stiff_pairs(&ss, &st, 1e-3, 1.5);
        assert!(!pairs.is_empty());
        assert_eigenvalues_of_a(&ss, &pairs);
    }

    /// The pairs against A's eigenvalues from nalgebra's Schur form (an
    /// independent path), and their vectors against their definitions:
    /// A y = lambda y, z^T A = lambda z^T, z^T y = 1, and z^T of one pair
    /// orthogonal to the other pairs' y.
    #[test]
    fn the_stiff_pairs_are_eigenpairs_of_a() {
        let (ss, st) = model(300.0);
        let h = 1e-3;
        let pairs = stiff_pairs(&ss, &st, h, 1.5);
        assert_eq!(
            pairs.len(),
            3,
            "{:?}",
            pairs.iter().map(|p| p.lambda).collect::<Vec<_>>()
        );
        assert_eigenvalues_of_a(&ss, &pairs);
        for p in &pairs {
            let b = Blocks::new(&ss);
            let ay = b.apply(&p.right);
            let r: Vec<C> = ay
                .iter()
                .zip(&p.right)
                .map(|(a, y)| a - p.lambda * y)
                .collect();
            assert!(norm(&r) < CONVERGED * p.lambda.norm() * norm(&p.right));
            // The blocks' products against the dense matrix.
            let dense: Vec<C> = (0..ss.len())
                .map(|i| (0..ss.len()).map(|j| p.right[j] * ss.a[(i, j)]).sum())
                .collect();
            let d: Vec<C> = dense.iter().zip(&ay).map(|(a, b)| a - b).collect();
            assert!(norm(&d) < 1e-12 * norm(&dense));
            assert!((dot(&p.left, &p.right) - 1.0).norm() < 1e-12);
            // Left and right vectors of distinct eigenvalues are
            // orthogonal to the residuals: with |z| = |y| = 1, A y_q =
            // lambda_q y_q + r_q and z_p^T A = lambda_p z_p^T + s_p^T,
            // (lambda_p - lambda_q) z_p^T y_q = z_p^T r_q - s_p^T y_q, so
            // |z_p^T y_q| <= CONVERGED (|lambda_p| + |lambda_q|) /
            // |lambda_p - lambda_q| before z's scaling by 1 / z_p^T y_p
            // (the same for the conjugate pairs' y). (On this model the
            // products are some 1e-11, far inside.)
            for q in &pairs {
                if q.lambda != p.lambda {
                    let zy = norm(&p.left).recip();
                    let bound =
                        |mu: C| CONVERGED * (p.lambda.norm() + mu.norm()) / (p.lambda - mu).norm();
                    let c: Vec<C> = q.right.iter().map(|v| v.conj()).collect();
                    for (y, mu) in [(&q.right, q.lambda), (&c, q.lambda.conj())] {
                        let o = dot(&p.left, y).norm() * zy / norm(y);
                        assert!(o < bound(mu), "{o:.1e} against {:.1e}", bound(mu));
                    }
                }
            }
        }
        // The slow modes are not stiff at a long turn.
        assert!(stiff_pairs(&ss, &st, h, 1e3).is_empty());
    }
}
