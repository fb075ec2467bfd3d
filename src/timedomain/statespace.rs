//! The aeroelastic state-space model of one configuration, flight speed V
//! and density rho (paper eq. 45 to 51), from the structure's M, C, K and
//! a Roger approximation of the GAFs in the same coordinates.
//!
//! With p = s b / V and Roger's
//! `Q(p) = A0 + A1 p + A2 p^2 + sum_l A_{l+2} p / (p + beta_l)`, the
//! aerodynamic force `q_d Q q` (q_d = rho V^2 / 2) becomes, with lag states
//! `x_l = s / (s + beta_l V / b) q`, i.e. `x_l' = q' - (beta_l V / b) x_l`:
//!
//! `(M - q_d (b/V)^2 A2) q'' + (C - q_d (b/V) A1) q' + (K - q_d A0) q
//!   = q_d sum_l A_{l+2} x_l + f`
//!
//! State vector `(q, q', x_1, .., x_L)`: 2 n + L n states.
//!
//! Stability is read from the eigenvalues `s = sigma + i omega` of the
//! system matrix: **sigma** (1/s) is printed, and where a damping is
//! printed it is said which: `zeta = -sigma / |s|` (ratio) or Nastran's
//! `g = 2 sigma / omega`.

use super::rational::RationalAero;
use super::rfa::RogerFit;
use super::structured::RowSplit;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// The structural matrices in the coordinates of the fit.
#[derive(Clone, Debug)]
pub struct Structure {
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
}

/// A linear time-invariant model `x' = A x + B f` (f: generalized forces).
#[derive(Clone, Debug)]
pub struct StateSpace {
    /// Number of structural coordinates.
    pub n: usize,
    /// Number of lag states N_L (L n for Roger's form).
    pub lags: usize,
    pub a: DMatrix<f64>,
    /// Input matrix of the generalized forces (columns: coordinates).
    pub b: DMatrix<f64>,
}

/// Assemble the state-space model at speed `v` (m/s, >= 0) and density
/// `rho` (kg/m^3) from Roger's fit; `semichord` is the b of the fit's
/// reduced frequency. The same as [`assemble_rational`] on
/// [`RationalAero::from_roger`].
pub fn assemble(s: &Structure, fit: &RogerFit, semichord: f64, v: f64, rho: f64) -> StateSpace {
    assemble_rational(s, &RationalAero::from_roger(fit), semichord, v, rho)
}

/// Assemble `x = (q, q', x_L)` (2 n + N_L states) for the general rational
/// form `Q(p) = A0 + A1 p + A2 p^2 + D (p I - R)^-1 E p`:
///
/// `(M - q_d (b/V)^2 A2) q'' + (C - q_d (b/V) A1) q' + (K - q_d A0) q
///   = q_d D x_L + f`,  `x_L' = (V / b) R x_L + E q'`.
///
/// Written without dividing by V: q_d (b/V) = rho V b / 2 and
/// q_d (b/V)^2 = rho b^2 / 2 (the apparent mass, which stays at V = 0), lag
/// rates r V / b. `lags` of the result is N_L.
pub fn assemble_rational(
    s: &Structure,
    aero: &RationalAero,
    semichord: f64,
    v: f64,
    rho: f64,
) -> StateSpace {
    let n = s.mass.nrows();
    let nl = aero.lag_states();
    let qd = 0.5 * rho * v * v;
    let mbar = &s.mass - &aero.a2 * (0.5 * rho * semichord * semichord);
    let cbar = &s.damping - &aero.a1 * (0.5 * rho * v * semichord);
    let kbar = &s.stiffness - &aero.a0 * qd;
    let minv = mbar
        .clone()
        .lu()
        .try_inverse()
        .expect("the aerodynamic apparent mass leaves M invertible");
    let size = 2 * n + nl;
    let mut am = DMatrix::zeros(size, size);
    for i in 0..n {
        am[(i, n + i)] = 1.0;
    }
    am.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &kbar));
    am.view_mut((n, n), (n, n)).copy_from(&(-&minv * &cbar));
    if nl > 0 {
        am.view_mut((n, 2 * n), (n, nl))
            .copy_from(&(&minv * &aero.d * qd));
        am.view_mut((2 * n, n), (nl, n)).copy_from(&aero.e);
        for (j, r) in aero.roots.iter().enumerate() {
            am[(2 * n + j, 2 * n + j)] = r * v / semichord;
        }
    }
    let mut bm = DMatrix::zeros(size, n);
    bm.view_mut((n, 0), (n, n)).copy_from(&minv);
    StateSpace {
        n,
        lags: nl,
        a: am,
        b: bm,
    }
}

impl StateSpace {
    /// Number of states.
    pub fn len(&self) -> usize {
        self.a.nrows()
    }

    /// True if there are no states.
    pub fn is_empty(&self) -> bool {
        self.a.nrows() == 0
    }

    /// Eigenvalues `sigma + i omega`, 1/s ([`bounded_eigenvalues`] with
    /// `patience` 10: up to some seconds on 248 states where nothing
    /// converges); None if the Schur iteration does not converge.
    pub fn eigenvalues(&self) -> Option<Vec<Complex64>> {
        bounded_eigenvalues(self.a.clone(), 10)
    }

    /// The exact discretization over a step h: `x(t + h) = Phi x(t)` with
    /// `Phi = exp(A h)` (no numerical damping, whatever h).
    pub fn transition(&self, h: f64) -> DMatrix<f64> {
        (&self.a * h).exp()
    }
}

/// Diagonal similarity by powers of two that balances the rows and columns
/// of `x` (Parlett & Reinsch 1969, as LAPACK's gebal, without the
/// permutation): on return `x` holds `D^-1 X D` and the result is the
/// diagonal of D. Exact in the scaling; the eigenvalues and the
/// exponential of the balanced matrix round far less when the rows differ
/// by orders of magnitude (the rates q' and the coordinates differ by the
/// structure's frequencies, up to 5e5 1/s).
pub fn balance(x: &mut DMatrix<f64>) -> Vec<f64> {
    let n = x.nrows();
    let mut d = vec![1.0f64; n];
    // x is scaled once at the end: during the sweeps the sums of the
    // balanced matrix D^-1 X D are read from X itself, column i's as
    // d_i sum_j |x_ji| / d_j and row i's as sum_j |x_ij| d_j / d_i (the
    // rows from a transposed copy, so that both read contiguous memory).
    // Products by powers of two are exact: these are the sums of the
    // scaled entries, without writing them at every update (strided rows
    // out of the first-level cache: most of the time before). Each sum is
    // of the entries off the diagonal, in four partial sums (a heuristic:
    // only its ratio to the other, to a power of two, matters).
    let xt = x.transpose();
    let mut dinv = vec![1.0f64; n];
    // (Built for AVX2 where the CPU has it, checked at run time: the same
    // operations in the same order, no fused multiply-adds, so the same
    // bits; the sums of the baseline x86-64 build run two lanes wide.)
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has the feature the function is built for.
            unsafe { balance_sweeps_avx2(x, &xt, &mut d, &mut dinv) };
        } else {
            balance_sweeps(x, &xt, &mut d, &mut dinv, abs_dot);
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    balance_sweeps(x, &xt, &mut d, &mut dinv, abs_dot);
    for j in 0..n {
        for i in 0..n {
            x[(i, j)] = x[(i, j)] * dinv[i] * d[j];
        }
    }
    d
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn balance_sweeps_avx2(
    x: &DMatrix<f64>,
    xt: &DMatrix<f64>,
    d: &mut [f64],
    dinv: &mut [f64],
) {
    balance_sweeps(x, xt, d, dinv, |v, w| abs_dot_avx2(v, w));
}

/// [`balance`]'s sweeps: D (`d`, its inverse `dinv`) from X and its
/// transpose `xt`, X not written; `abs_dot` is [`abs_dot`] or its AVX2
/// build (the same bits).
#[inline(always)]
fn balance_sweeps(
    x: &DMatrix<f64>,
    xt: &DMatrix<f64>,
    d: &mut [f64],
    dinv: &mut [f64],
    abs_dot: impl Fn(&[f64], &[f64]) -> f64,
) {
    let n = x.nrows();
    let weighted = |v: &[f64], w: &[f64], i: usize| {
        abs_dot(&v[..i], &w[..i]) + abs_dot(&v[i + 1..], &w[i + 1..])
    };
    for _ in 0..20 {
        let mut done = true;
        for i in 0..n {
            let c = weighted(x.column(i).as_slice(), dinv, i) * d[i];
            let r = weighted(xt.column(i).as_slice(), d, i) * dinv[i];
            // (Not finite: the loops below would not end on two infinities.)
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let mut f = 1.0;
            let s = c + r;
            let (mut c2, mut r2) = (c, r);
            while c2 < r2 / 2.0 {
                c2 *= 2.0;
                r2 /= 2.0;
                f *= 2.0;
            }
            while c2 >= r2 * 2.0 {
                c2 /= 2.0;
                r2 *= 2.0;
                f /= 2.0;
            }
            if c2 + r2 < 0.95 * s {
                done = false;
                d[i] *= f;
                dinv[i] = 1.0 / d[i];
            }
        }
        if done {
            break;
        }
    }
}

/// [`abs_dot`] four lanes wide: lane k holds the partial sum of the
/// entries k mod 4, each `acc + |v| * w` rounded twice as there (no fused
/// multiply-add), so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn abs_dot_avx2(v: &[f64], w: &[f64]) -> f64 {
    use std::arch::x86_64::*;
    assert_eq!(v.len(), w.len(), "abs_dot: lengths");
    let chunks = v.len() / 4;
    let sign = _mm256_set1_pd(-0.0);
    let mut acc = _mm256_setzero_pd();
    for c in 0..chunks {
        // SAFETY: 4 c + 4 <= len of both slices.
        let (a, b) = unsafe {
            (
                _mm256_loadu_pd(v.as_ptr().add(4 * c)),
                _mm256_loadu_pd(w.as_ptr().add(4 * c)),
            )
        };
        acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_andnot_pd(sign, a), b));
    }
    let mut lanes = [0.0f64; 4];
    // SAFETY: four f64 into an array of four.
    unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), acc) };
    let rest: f64 = v[4 * chunks..]
        .iter()
        .zip(&w[4 * chunks..])
        .map(|(v, w)| v.abs() * w)
        .sum();
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + rest
}

/// `sum_k |v_k| w_k` in four interleaved partial sums.
#[inline(always)]
fn abs_dot(v: &[f64], w: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (cv, cw) = (v.chunks_exact(4), w.chunks_exact(4));
    let rest: f64 = cv
        .remainder()
        .iter()
        .zip(cw.remainder())
        .map(|(v, w)| v.abs() * w)
        .sum();
    for (a, b) in cv.zip(cw) {
        for k in 0..4 {
            acc[k] += a[k].abs() * b[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + rest
}

/// exp(X) by scaling and squaring of the Taylor polynomial of degree 16,
/// evaluated as Paterson & Stockmeyer (1973) do: X is scaled by 2^-s to a
/// 1-norm of at most 1/2, where the truncation error is below
/// 0.5^17 / 17! = 2e-20 relative, the polynomial costs six matrix
/// products (X^2, X^3, X^4 and three Horner steps in X^4) and no linear
/// solve, then s squarings. Every operation is a matrix product: on the
/// sizes of the aeroelastic model (200 to 300) several times faster than
/// the Padé form with its LU solve.
pub fn exponential(x: &DMatrix<f64>) -> DMatrix<f64> {
    let n = x.nrows();
    let norm1 = x
        .column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !norm1.is_finite() {
        return DMatrix::from_element(n, n, f64::NAN);
    }
    let s = if norm1 > 0.5 {
        (norm1 / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let x1 = x * 2f64.powi(-s);
    let x2 = &x1 * &x1;
    let x3 = &x2 * &x1;
    let x4 = &x2 * &x2;
    // c_k = 1 / k!.
    let mut c = [1.0f64; 17];
    for k in 1..17 {
        c[k] = c[k - 1] / k as f64;
    }
    let id = DMatrix::<f64>::identity(n, n);
    let block = |j: usize| -> DMatrix<f64> {
        let k = 4 * j;
        &id * c[k] + &x1 * c[k + 1] + &x2 * c[k + 2] + &x3 * c[k + 3]
    };
    let mut r = block(3) + &x4 * c[16];
    for j in (0..3).rev() {
        r = block(j) + &x4 * r;
    }
    for _ in 0..s {
        r = &r * &r;
    }
    r
}

/// The infinity norm (largest row sum of magnitudes).
fn norm_inf(x: &DMatrix<f64>) -> f64 {
    let mut rows = vec![0.0f64; x.nrows()];
    for col in x.column_iter() {
        for (r, v) in rows.iter_mut().zip(col.iter()) {
            *r += v.abs();
        }
    }
    rows.into_iter().fold(0.0, f64::max)
}

/// The 1-norm (largest column sum of magnitudes).
fn norm1(x: &DMatrix<f64>) -> f64 {
    x.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// A bound on the truncation of the degree-`degree` Taylor series of
/// exp(Y), `sum_{k > degree} ||Y^k|| / k!`, from the norms `t[j] =
/// ||Y^j||` (j = 1 to 4; `t[0]` = 1): `||Y^k|| <= ||Y^4||^q ||Y^r||` for k
/// = 4 q + r (submultiplicativity), which for the non-normal matrices of
/// the aeroelastic model (||Y^4||^(1/4) 0.4 times ||Y|| on the balanced
/// 80-state model) is far sharper than `||Y||^k`.
fn taylor_remainder(t: &[f64; 5], degree: usize) -> f64 {
    let mut sum = 0.0;
    let mut inv_fact = 1.0 / (1..=degree).map(|k| k as f64).product::<f64>();
    for k in degree + 1..=degree + 64 {
        inv_fact /= k as f64;
        let term = t[4].powi((k / 4) as i32) * t[k % 4] * inv_fact;
        sum += term;
        if term <= 1e-40 * sum {
            break;
        }
    }
    sum
}

/// The number of squarings s of the degree-16 Taylor polynomial for X,
/// from the norms `t[j] = ||X^j||_1`: the least s at which the truncation
/// of exp(X / 2^s) is below 2^-53 / 2^s (after the s squarings, which
/// multiply it by up to 2^s, below one rounding), and at most the s of
/// [`exponential`]'s criterion ||X / 2^s||_1 <= 1/2 (truncation 2e-20;
/// never more squarings than it).
fn squarings(t: &[f64; 5]) -> i32 {
    let by_norm = if t[1] > 0.5 {
        (t[1] / 0.5).log2().ceil() as i32
    } else {
        0
    };
    for s in 0..by_norm {
        let mut y = [1.0; 5];
        for j in 1..5 {
            y[j] = t[j] * 2f64.powi(-(j as i32) * s);
        }
        if taylor_remainder(&y, 16) <= f64::EPSILON / 2.0 * 2f64.powi(-s) {
            return s;
        }
    }
    by_norm
}

/// `exp([[A, B], [0, 0]])` = `[[exp(A), phi1(A) B], [0, I]]` (Van Loan
/// 1978), returned as (exp(A), phi1(A) B), `phi1(A) = int_0^1 exp(A s) ds`:
/// the same Taylor polynomial of degree 16 as [`exponential`], evaluated
/// as Paterson & Stockmeyer, on the block upper triangular form: every
/// power and product of `[[P, Q], [0, c I]]` is again of that form,
/// `[[P1 P2, P1 Q2 + c2 Q1], [0, c1 c2 I]]`, so a product costs N^3 +
/// N^2 n instead of (N + n)^3 (on the 80 + 10 of the reduced model, 0.71
/// of the multiply-adds). The squarings are chosen from ||X^j||_1, j = 1
/// to 4, of the augmented X ([`squarings`]: ||X^k|| <= ||X^4||^q ||X^r||
/// bounds the truncation; the powers of X / 2^s are those of X times
/// 2^-js exactly, so they are formed once before s is known): on the
/// balanced 80-state model two squarings fewer than the 1-norm's bound.
/// The caller balances.
pub fn exponential_augmented(a: &DMatrix<f64>, b: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    let norm_aug = |p: &DMatrix<f64>, q: &DMatrix<f64>| norm1(p).max(norm1(q));
    let t1 = norm_aug(a, b);
    if !t1.is_finite() {
        return (
            DMatrix::from_element(n, n, f64::NAN),
            DMatrix::from_element(n, m, f64::NAN),
        );
    }
    let split = RowSplit::new(a);
    if split.cost() * STRUCTURED_BELOW <= n * n {
        return structured_exponential(a, b, &split, t1);
    }
    // X^2 = (A^2, A B), X^3 = (A^3, A^2 B), X^4 = (A^4, A^3 B), unscaled.
    let a2 = a * a;
    let b2 = a * b;
    let a3 = &a2 * a;
    let b3 = a * &b2;
    let a4 = &a2 * &a2;
    let b4 = &a2 * &b2;
    let t = [
        1.0,
        t1,
        norm_aug(&a2, &b2),
        norm_aug(&a3, &b3),
        norm_aug(&a4, &b4),
    ];
    let s = squarings(&t);
    let sc = |j: i32| 2f64.powi(-j * s);
    let (x1, y1) = (a * sc(1), b * sc(1));
    let (x2, y2) = (a2 * sc(2), b2 * sc(2));
    let (x3, y3) = (a3 * sc(3), b3 * sc(3));
    let (x4, y4) = (a4 * sc(4), b4 * sc(4));
    // c_k = 1 / k!.
    let mut c = [1.0f64; 17];
    for k in 1..17 {
        c[k] = c[k - 1] / k as f64;
    }
    // block(j) = c_k I + c_(k+1) X + c_(k+2) X^2 + c_(k+3) X^3, k = 4 j:
    // (P, Q) with the corner c_k.
    let block = |j: usize| -> (DMatrix<f64>, DMatrix<f64>) {
        let k = 4 * j;
        let mut p = &x1 * c[k + 1] + &x2 * c[k + 2] + &x3 * c[k + 3];
        for i in 0..n {
            p[(i, i)] += c[k];
        }
        (p, &y1 * c[k + 1] + &y2 * c[k + 2] + &y3 * c[k + 3])
    };
    // r = block(3) + c_16 X^4, then r = block(j) + X^4 r (X^4's corner is
    // 0: X^4 (P, Q, c) = (A4 P, A4 Q + c B4, 0)).
    let (mut p, mut q) = block(3);
    p += &x4 * c[16];
    q += &y4 * c[16];
    let mut corner = c[12];
    let mut pp = DMatrix::zeros(n, n);
    let mut qq = DMatrix::zeros(n, m);
    for j in (0..3).rev() {
        let (bp, bq) = block(j);
        pp.gemm(1.0, &x4, &p, 0.0);
        qq.copy_from(&bq);
        qq.gemm(1.0, &x4, &q, 1.0);
        qq += &y4 * corner;
        pp += &bp;
        std::mem::swap(&mut p, &mut pp);
        std::mem::swap(&mut q, &mut qq);
        corner = c[4 * j];
    }
    square(p, q, pp, qq, s)
}

/// [`exponential_augmented`] takes the structured path when a product by
/// A costs at most 1 / STRUCTURED_BELOW of a dense one ([`RowSplit`]).
const STRUCTURED_BELOW: usize = 3;

/// The highest Taylor degree of the structured path.
const MAX_DEGREE: usize = 30;

/// The largest ||X / 2^s||_1 the structured path evaluates its
/// polynomial at (the Horner sums' terms, up to about e^4 / 4 their
/// result's size, keep their rounding near the degree-16 path's; Higham's
/// Padé-13 takes 5.4).
const MAX_SCALED_NORM: f64 = 4.0;

/// The squarings s and the Taylor degree of the structured path, from the
/// norms `t[j] = ||X^j||_1` and a product by A's cost relative to a dense
/// product (`relative`): of the pairs whose truncation after the s
/// squarings is below one rounding, as [`squarings`] asks of degree 16,
/// and whose scaled norm is at most [`MAX_SCALED_NORM`], the one of least
/// cost (degree times `relative` plus s dense squarings). Degree 16 at
/// the 1-norm's s (||X / 2^s||_1 <= 1/2, truncation 2e-20) is the
/// fallback, as in [`squarings`].
fn degree_and_squarings(t: &[f64; 5], relative: f64) -> (i32, usize) {
    let by_norm = if t[1] > 0.5 {
        (t[1] / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let mut best = (by_norm, 16, 16.0 * relative + by_norm as f64);
    for s in 0..=by_norm {
        let mut y = [1.0; 5];
        for j in 1..5 {
            y[j] = t[j] * 2f64.powi(-(j as i32) * s);
        }
        if y[1] > MAX_SCALED_NORM {
            continue;
        }
        let bound = f64::EPSILON / 2.0 * 2f64.powi(-s);
        // The bounds on ||Y^k|| / k! (as [`taylor_remainder`]), then the
        // least degree whose tail is within the bound.
        let mut terms = [0.0f64; MAX_DEGREE + 65];
        let (mut inv_fact, mut y4q) = (1.0, 1.0);
        for (k, term) in terms.iter_mut().enumerate().skip(1) {
            inv_fact /= k as f64;
            if k % 4 == 0 {
                y4q *= y[4];
            }
            *term = y4q * y[k % 4] * inv_fact;
        }
        let mut tail: f64 = terms[MAX_DEGREE + 1..].iter().sum();
        let mut degree = None;
        for m in (1..=MAX_DEGREE).rev() {
            if tail > bound {
                break;
            }
            degree = Some(m);
            tail += terms[m];
        }
        if let Some(degree) = degree {
            let cost = degree as f64 * relative + s as f64;
            if cost < best.2 {
                best = (s, degree, cost);
            }
        }
    }
    (best.0, best.1)
}

/// [`exponential_augmented`] for an A whose products are cheap
/// ([`RowSplit`]): the Taylor polynomial by Horner's rule,
/// `R <- X R / 2^s + c_k I` from `R = c_m I`, every step a product by A
/// (on the block form, `X (P, Q, c) = (A P, A Q + c B, 0)`), then the s
/// squarings. Horner's m products by the sparse A cost less than
/// Paterson & Stockmeyer's dense ones, so a higher degree with fewer
/// squarings pays ([`degree_and_squarings`]): on the 80-state reduced
/// model at 1 ms, degree 22 and 4 squarings instead of degree 16 and 6.
fn structured_exponential(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    split: &RowSplit,
    t1: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    // Transposed throughout, as one stack Y = [P^T; Q^T] ((n + m) x n:
    // X (P, Q, c) = (A P, A Q + c B) is Y A^T plus c B^T in Q's rows,
    // [`RowSplit::mul_t`]'s layout, one product for both blocks).
    let mut y = DMatrix::zeros(n + m, n);
    y.rows_mut(0, n).copy_from(&a.transpose());
    y.rows_mut(n, m).copy_from(&b.transpose());
    let mut next = DMatrix::zeros(n + m, n);
    let mut work = DMatrix::zeros(n + m, split.dense_rows());
    // X^j = (A^j, A^(j-1) B), j = 2 to 4, for their norms: the 1-norm
    // of X is the largest row sum of Y.
    let mut t = [1.0, t1, 0.0, 0.0, 0.0];
    for tj in &mut t[2..] {
        split.mul_t(1.0, &y, &mut next, &mut work);
        *tj = norm_inf(&next);
        std::mem::swap(&mut y, &mut next);
    }
    let relative = split.cost() as f64 / (n * n) as f64;
    let (s, degree) = degree_and_squarings(&t, relative);
    let alpha = 2f64.powi(-s);
    // c_k = 1 / k!.
    let mut c = [1.0f64; MAX_DEGREE + 1];
    for k in 1..=MAX_DEGREE {
        c[k] = c[k - 1] / k as f64;
    }
    y.fill(0.0);
    for i in 0..n {
        y[(i, i)] = c[degree];
    }
    let mut corner = c[degree];
    // B's rows contiguous (column j of B^T), for Q's rows of Y's columns.
    let bt = b.transpose();
    let bt = bt.as_slice();
    for k in (0..degree).rev() {
        split.mul_t(alpha, &y, &mut next, &mut work);
        let f = alpha * corner;
        let stack = next.as_mut_slice();
        for (j, column) in stack.chunks_exact_mut(n + m).enumerate() {
            column[j] += c[k];
            for (v, w) in column[n..].iter_mut().zip(&bt[j * m..(j + 1) * m]) {
                *v += f * w;
            }
        }
        corner = c[k];
        std::mem::swap(&mut y, &mut next);
    }
    let (p, q) = (y.rows(0, n).transpose(), y.rows(n, m).transpose());
    square(p, q, DMatrix::zeros(n, n), DMatrix::zeros(n, m), s)
}

/// The s squarings of the augmented exponential's block form: `(P, Q, 1)`
/// squared is `(P P, P Q + Q, 1)` (`pp`, `qq` work space of P's and Q's
/// shapes).
fn square(
    mut p: DMatrix<f64>,
    mut q: DMatrix<f64>,
    mut pp: DMatrix<f64>,
    mut qq: DMatrix<f64>,
    s: i32,
) -> (DMatrix<f64>, DMatrix<f64>) {
    for _ in 0..s {
        pp.gemm(1.0, &p, &p, 0.0);
        qq.copy_from(&q);
        qq.gemm(1.0, &p, &q, 1.0);
        std::mem::swap(&mut p, &mut pp);
        std::mem::swap(&mut q, &mut qq);
    }
    (p, q)
}

/// The real modal form of a real matrix A: `A = V L V^-1` to rounding,
/// with V real and L block diagonal in blocks of 1 (a real root), 2 (a
/// conjugate pair, columns `(Re v, -Im v)` of V for the eigenvector v, so
/// that `x = Re(v (a + i b))`) or k (a cluster of k real roots closer
/// than [`CLUSTER`] relative, real or complex: Roger's lag roots, once
/// per coordinate, which the aerodynamic coupling splits by parts in 1e6
/// to 1e3, some into pairs with small imaginary parts; their
/// single eigenvectors are ill-determined, to about eps ||A|| / gap, but
/// together they span the cluster's invariant subspace to rounding). The
/// blocks of L are the diagonal blocks of the computed `V^-1 A V`
/// (Rayleigh quotients: consistent with V and V^-1, where the Schur
/// form's roots are not, a phase drift over long runs otherwise); the
/// rest of `V^-1 A V` is rounding.
#[derive(Clone, Debug)]
pub struct RealModes {
    /// (first coordinate, size) of each block.
    pub blocks: Vec<(usize, usize)>,
    /// Each block of L (size x size), row-major.
    pub matrices: Vec<Vec<f64>>,
    /// V (states x states): `x = V zeta`.
    pub basis: DMatrix<f64>,
    /// V^-1: `zeta = V^-1 x`.
    pub inverse: DMatrix<f64>,
    /// 1-norm condition number of V (of the balanced matrix's basis,
    /// whose rounding is what the coordinates see).
    pub condition: f64,
    /// The balancing scales D ([`balance`]): `D^-1 A D` is what was
    /// decomposed.
    pub scaling: Vec<f64>,
}

/// Roots closer than this, relative, share a block of the real
/// modal form ([`RealModes`]).
pub const CLUSTER: f64 = 1e-2;

/// Passes of subspace iteration that refine a cluster's invariant
/// subspace ([`real_modes`]).
const REFINE_PASSES: usize = 3;

/// The real modal form of `a` (see [`RealModes`]): balanced, then the real
/// Schur form `Q T Q^T` (Francis' double-shift QR with a bounded number of
/// iterations: None if it does not converge), eigenvectors by complex
/// back-substitution on the quasi-triangular T (as LAPACK's trevc, tiny
/// pivots replaced by `eps ||T||`), normalized, and V inverted by LU. None
/// when V's condition number exceeds `max_condition` (nearly defective:
/// near a coalescence of two roots, say), so that the caller can fall
/// back to the dense exponential.
pub fn real_modes(a: &DMatrix<f64>, max_condition: f64) -> Option<RealModes> {
    let n = a.nrows();
    if n == 0 || !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    let mut ab = a.clone();
    let d = balance(&mut ab);
    let schur = nalgebra::Schur::try_new(ab.clone(), f64::EPSILON, 100 * n.max(10))?;
    let (q, t) = schur.unpack();
    let tnorm = t.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let small = f64::EPSILON * tnorm.max(f64::MIN_POSITIVE);
    // Diagonal blocks of T: (start, size).
    let mut tblocks = Vec::new();
    let mut i = 0;
    while i < n {
        if i + 1 < n && t[(i + 1, i)] != 0.0 {
            tblocks.push((i, 2));
            i += 2;
        } else {
            tblocks.push((i, 1));
            i += 1;
        }
    }
    let c = |re: f64| Complex64::new(re, 0.0);
    // Per eigenvector: its root, the T block it belongs to, and whether it
    // takes two real columns (a complex pair).
    let mut wanted = Vec::with_capacity(n);
    for (kb, &(k, size)) in tblocks.iter().enumerate() {
        if size == 1 {
            wanted.push((c(t[(k, k)]), kb, false));
            continue;
        }
        let (t11, t12, t21, t22) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
        let half = 0.5 * (t11 - t22);
        let disc = half * half + t12 * t21;
        let mean = 0.5 * (t11 + t22);
        if disc < 0.0 {
            wanted.push((Complex64::new(mean, (-disc).sqrt()), kb, true));
        } else {
            // A 2 x 2 block with two real roots (not the standard form).
            let r = disc.sqrt();
            wanted.push((c(mean + r), kb, false));
            wanted.push((c(mean - r), kb, false));
        }
    }
    // The eigenvectors of T as the real columns of the basis (in T's
    // coordinates).
    let mut y_re = DMatrix::<f64>::zeros(n, n);
    let mut blocks = Vec::with_capacity(wanted.len());
    let mut col = 0;
    let mut y = vec![c(0.0); n];
    for &(lambda, kb, pair) in &wanted {
        let (k, size) = tblocks[kb];
        y.iter_mut().for_each(|v| *v = c(0.0));
        let top = k + size;
        if size == 1 {
            y[k] = c(1.0);
        } else {
            // (T_b - lambda) y_b = 0, from the better-scaled row.
            let (t11, t12, t21, t22) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
            if t12.abs() >= t21.abs() {
                y[k] = c(t12);
                y[k + 1] = lambda - t11;
            } else {
                y[k] = lambda - t22;
                y[k + 1] = c(t21);
            }
        }
        for &(ib, isz) in tblocks[..kb].iter().rev() {
            let rhs = |r: usize, y: &[Complex64]| -> Complex64 {
                let mut s = c(0.0);
                for j in ib + isz..top {
                    s += y[j] * t[(r, j)];
                }
                -s
            };
            if isz == 1 {
                let mut p = c(t[(ib, ib)]) - lambda;
                if p.norm() < small {
                    p = c(small);
                }
                y[ib] = rhs(ib, &y) / p;
            } else {
                let (r0, r1) = (rhs(ib, &y), rhs(ib + 1, &y));
                let a11 = c(t[(ib, ib)]) - lambda;
                let a12 = c(t[(ib, ib + 1)]);
                let a21 = c(t[(ib + 1, ib)]);
                let a22 = c(t[(ib + 1, ib + 1)]) - lambda;
                let mut det = a11 * a22 - a12 * a21;
                if det.norm() < small * tnorm {
                    det = c(small * tnorm);
                }
                y[ib] = (r0 * a22 - a12 * r1) / det;
                y[ib + 1] = (a11 * r1 - a21 * r0) / det;
            }
        }
        let norm = y[..top].iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        for (r, v) in y[..top].iter().enumerate() {
            y_re[(r, col)] = v.re / norm;
            if pair {
                y_re[(r, col + 1)] = -v.im / norm;
            }
        }
        let width = if pair { 2 } else { 1 };
        blocks.push((col, width));
        col += width;
    }
    if col != n {
        return None;
    }
    // Roots closer than CLUSTER (relative; a conjugate pair by its root
    // of positive imaginary part) form one block, chained: their columns
    // are made adjacent, in the order of the first of each.
    // (blocks[b] holds the eigenvector of wanted[b].)
    let mut group: Vec<usize> = (0..blocks.len()).collect();
    for a in 0..blocks.len() {
        for b in a + 1..blocks.len() {
            let (ra, rb) = (wanted[a].0, wanted[b].0);
            if group[a] != group[b] && (ra - rb).norm() <= CLUSTER * ra.norm().max(rb.norm()) {
                let (keep, gone) = (group[a].min(group[b]), group[a].max(group[b]));
                group
                    .iter_mut()
                    .filter(|g| **g == gone)
                    .for_each(|g| *g = keep);
            }
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut merged = Vec::with_capacity(blocks.len());
    let mut members = Vec::with_capacity(blocks.len());
    let mut taken = vec![false; blocks.len()];
    for b in 0..blocks.len() {
        if taken[b] {
            continue;
        }
        let start = order.len();
        let mut these = Vec::new();
        for c in b..blocks.len() {
            if !taken[c] && group[c] == group[b] {
                taken[c] = true;
                let (o, w) = blocks[c];
                order.extend(o..o + w);
                these.push(c);
            }
        }
        merged.push((start, order.len() - start));
        members.push(these);
    }
    let blocks = merged;
    let y_re = y_re.select_columns(&order);
    let mut basis = &q * y_re;
    // A cluster's single eigenvectors carry rounding amplified by the
    // small gaps inside it, along every other mode too: its invariant
    // subspace is refined by subspace iteration with (A - mu I)^-1, mu the
    // mean of its real parts (the other roots are at least ten times
    // farther from mu than its own, so each pass divides their share by
    // ten or more), orthonormalized each pass.
    for (&(o, w), these) in blocks.iter().zip(&members) {
        if these.len() < 2 {
            continue;
        }
        let mu = these.iter().map(|&c| wanted[c].0.re).sum::<f64>() / these.len() as f64;
        let shifted = (&ab - DMatrix::<f64>::identity(n, n) * mu).lu();
        let mut y = basis.columns(o, w).into_owned();
        for _ in 0..REFINE_PASSES {
            y = shifted.solve(&y)?;
            y = y.qr().q();
        }
        basis.columns_mut(o, w).copy_from(&y);
    }
    let inverse = basis.clone().lu().try_inverse()?;
    let norm1 = |m: &DMatrix<f64>| {
        m.column_iter()
            .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let condition = norm1(&basis) * norm1(&inverse);
    if !(condition.is_finite() && condition <= max_condition) {
        return None;
    }
    // L: the diagonal blocks of V^-1 A V.
    let av = &ab * &basis;
    let dot = |r: usize, c: usize| inverse.row(r).transpose().dot(&av.column(c));
    let matrices = blocks
        .iter()
        .map(|&(o, w)| (0..w * w).map(|k| dot(o + k / w, o + k % w)).collect())
        .collect();
    // Undo the balancing: A = D Ab D^-1, so V = D Vb, V^-1 = Vb^-1 D^-1.
    let mut inverse = inverse;
    for (i, di) in d.iter().enumerate() {
        basis.row_mut(i).scale_mut(*di);
        inverse.column_mut(i).scale_mut(1.0 / di);
    }
    Some(RealModes {
        blocks,
        matrices,
        basis,
        inverse,
        condition,
        scaling: d,
    })
}

/// The largest real part of the eigenvalues (1/s) at speed `v`; +infinity
/// (unstable) if they cannot be computed, so that a flutter search errs on
/// the side of flutter.
pub fn max_growth(s: &Structure, fit: &RogerFit, semichord: f64, v: f64, rho: f64) -> f64 {
    assemble(s, fit, semichord, v, rho)
        .eigenvalues()
        .map_or(f64::INFINITY, |ev| {
            ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
        })
}

/// The eigenvalues of `a`: balanced (Parlett-Reinsch, a similarity by
/// powers of two, so the eigenvalues are those of `a`), then a real Schur
/// form with at most 100 `patience` n iterations, a second try at a looser
/// tolerance with 400 `patience` n, and the same two on `a` unbalanced.
/// None if `a` is not finite or no try converges. nalgebra's
/// `complex_eigenvalues` iterates without bound and does not balance: on
/// the full model at piston-theory points (decoupled lag states, widely
/// spread roots) it hung. Its QR iteration stalls now and then on either
/// form (on the coarse model of `tests/fmu_timedomain.rs`, 152 states, the
/// balanced form failed both tries at patience 1 at 2 of 33 speeds where
/// `a` itself converged in 5 ms; in `tests/modal_reduction.rs` both forms
/// failed at patience 1 where the balanced one converged at 4000 n).
pub fn bounded_eigenvalues(mut a: DMatrix<f64>, patience: usize) -> Option<Vec<Complex64>> {
    if a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let raw = a.clone();
    nalgebra::linalg::balancing::balance_parlett_reinsch(&mut a);
    let n = a.nrows().max(1);
    let p = patience.max(1);
    let tries = [
        (&a, f64::EPSILON, 100 * p * n),
        (&a, 1e-13, 400 * p * n),
        (&raw, f64::EPSILON, 100 * p * n),
        (&raw, 1e-13, 400 * p * n),
    ];
    let schur = tries.into_iter().find_map(|(m, eps, iterations)| {
        nalgebra::linalg::Schur::try_new(m.clone(), eps, iterations)
    })?;
    Some(schur.complex_eigenvalues().iter().copied().collect())
}

/// The lowest speed in `[v_lo, v_hi]` (m/s) at which an eigenvalue's real
/// part crosses zero: a scan over `steps` speeds, then bisection to a
/// relative 1e-6. None if the model is stable over the whole range.
pub fn flutter_speed(
    s: &Structure,
    fit: &RogerFit,
    semichord: f64,
    rho: f64,
    v_lo: f64,
    v_hi: f64,
    steps: usize,
) -> Option<f64> {
    let g = |v: f64| max_growth(s, fit, semichord, v, rho);
    first_instability(
        g,
        v_lo,
        |i| v_lo + (v_hi - v_lo) * i as f64 / steps as f64,
        steps,
        1e-6,
    )
}

/// The lowest speed at which the growth rate `g` (1/s) turns positive:
/// `v_lo` if it already is, else the first of the scan speeds `speed(1)`,
/// .., `speed(steps)` where it is, narrowed by bisection with the speed
/// before it to a relative `tol`. None if it stays stable over the scan.
/// Shared by [`flutter_speed`] (a linear scan) and the flutter table's
/// `flutter_speed_rational` (a geometric one).
pub fn first_instability(
    g: impl Fn(f64) -> f64,
    v_lo: f64,
    speed: impl Fn(usize) -> f64,
    steps: usize,
    tol: f64,
) -> Option<f64> {
    let mut prev = v_lo;
    if g(prev) > 0.0 {
        return Some(prev);
    }
    for i in 1..=steps {
        let v = speed(i);
        if g(v) > 0.0 {
            let (mut lo, mut hi) = (prev, v);
            while hi - lo > tol * hi {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        prev = v;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-degree-of-freedom structure with a made-up Roger fit.
    fn system() -> (Structure, RogerFit) {
        let mass = DMatrix::from_row_slice(2, 2, &[2.0, 0.3, 0.3, 1.0]);
        let stiffness = DMatrix::from_row_slice(2, 2, &[800.0, -50.0, -50.0, 300.0]);
        let fit = RogerFit {
            lags: vec![0.2, 0.9],
            coefficients: (0..5)
                .map(|c| DMatrix::from_fn(2, 2, |i, j| 0.1 * ((c * 5 + i * 2 + j) as f64).sin()))
                .collect(),
        };
        (
            Structure {
                mass,
                damping: DMatrix::zeros(2, 2),
                stiffness,
            },
            fit,
        )
    }

    #[test]
    fn in_vacuum_the_roots_are_the_undamped_structure_s() {
        let (s, fit) = system();
        // rho = 0: no air, whatever V; the lag states are decoupled
        // integrators of q' (roots -beta V / b).
        let ss = assemble(&s, &fit, 0.5, 30.0, 0.0);
        let mut osc: Vec<Complex64> = ss
            .eigenvalues()
            .expect("converges")
            .into_iter()
            .filter(|z| z.im > 1e-9)
            .collect();
        osc.sort_by(|a, b| a.im.total_cmp(&b.im));
        // omega^2: eigenvalues of L^-1 K L^-T, M = L L^T.
        let l = s.mass.clone().cholesky().unwrap().l();
        let li = l.clone().try_inverse().unwrap();
        let eig = nalgebra::SymmetricEigen::new(&li * &s.stiffness * li.transpose());
        let mut w: Vec<f64> = eig.eigenvalues.iter().map(|x| x.sqrt()).collect();
        w.sort_by(f64::total_cmp);
        for (z, w) in osc.iter().zip(&w) {
            assert!(
                z.re.abs() < 1e-9 * w && (z.im - w).abs() < 1e-9 * w,
                "{z} vs {w}"
            );
        }
        assert_eq!(osc.len(), 2);
    }

    #[test]
    fn at_rest_only_the_apparent_mass_remains_and_nothing_is_infinite() {
        let (s, fit) = system();
        let ss = assemble(&s, &fit, 0.5, 0.0, 1.2);
        assert!(ss.a.iter().all(|x| x.is_finite()));
        // The same as a structure whose mass carries rho b^2 / 2 A2.
        let heavier = Structure {
            mass: &s.mass - &fit.coefficients[2] * (0.5 * 1.2 * 0.25),
            ..s.clone()
        };
        let none = RogerFit {
            lags: fit.lags.clone(),
            coefficients: fit.coefficients.iter().map(|c| c * 0.0).collect(),
        };
        let b = assemble(&heavier, &none, 0.5, 0.0, 1.2);
        assert!((&ss.a - &b.a).norm() < 1e-12 * b.a.norm());
    }

    /// Balancing is an exact diagonal similarity by powers of two, and it
    /// evens the rows against the columns of a matrix scaled over 12
    /// orders of magnitude (the state space's rates against coordinates).
    #[test]
    fn balancing_is_an_exact_similarity_that_evens_rows_and_columns() {
        let (mut s, fit) = system();
        s.damping = &s.stiffness * 1e-3;
        let a = assemble(&s, &fit, 0.5, 30.0, 1.2).a;
        let n = a.nrows();
        let g = DMatrix::from_fn(n, n, |i, j| 10f64.powi(i as i32 * 2 - j as i32 * 2));
        let x0 = a.component_mul(&g);
        let mut x = x0.clone();
        let d = balance(&mut x);
        for j in 0..n {
            for i in 0..n {
                assert_eq!(x[(i, j)], x0[(i, j)] / d[i] * d[j], "{i} {j}");
            }
        }
        let off = |v: Vec<f64>, i: usize| -> f64 {
            v.iter()
                .enumerate()
                .filter(|(k, _)| *k != i)
                .map(|(_, v)| v.abs())
                .sum()
        };
        for i in 0..n {
            let c = off(x.column(i).iter().copied().collect(), i);
            let r = off(x.row(i).iter().copied().collect(), i);
            if c > 0.0 && r > 0.0 {
                assert!(c / r < 1e3 && r / c < 1e3, "{i}: {c} {r}");
            }
        }
    }

    /// The block form of the augmented exponential against nalgebra's
    /// Padé exponential of the whole augmented matrix (an independent
    /// algorithm: rational approximant, its own scaling), on the 2-dof
    /// model in air at several step sizes (1 to 13 squarings), and the
    /// bound on the squarings never above the 1-norm's.
    #[test]
    fn the_augmented_exponential_matches_the_pade_exponential() {
        let (mut s, fit) = system();
        s.damping = &s.stiffness * 1e-3;
        let ss = assemble(&s, &fit, 0.5, 30.0, 1.2);
        let (ns, n) = (ss.len(), ss.n);
        for h in [1e-3, 0.05, 0.3, 2.0, 20.0] {
            let mut aug = DMatrix::<f64>::zeros(ns + n, ns + n);
            aug.view_mut((0, 0), (ns, ns)).copy_from(&(&ss.a * h));
            aug.view_mut((0, ns), (ns, n)).copy_from(&(&ss.b * h));
            let pade = aug.clone().exp();
            let (phi, gamma) = exponential_augmented(
                &aug.view((0, 0), (ns, ns)).into_owned(),
                &aug.view((0, ns), (ns, n)).into_owned(),
            );
            let top = pade.amax();
            let e1 = (&phi - pade.view((0, 0), (ns, ns))).amax() / top;
            let e2 = (&gamma - pade.view((0, ns), (ns, n))).amax() / top;
            assert!(e1 < 1e-12 && e2 < 1e-12, "h {h}: {e1:.1e} {e2:.1e}");
            let old = exponential(&aug);
            let e3 = (old.view((0, 0), (ns, ns)) - &phi).amax() / top;
            assert!(e3 < 1e-12, "h {h}: {e3:.1e}");
        }
        // The criterion: never more squarings than ||X||_1 <= 1/2 asks,
        // fewer where the powers' norms fall faster than ||X||^k, and a
        // remainder that meets the bound it was chosen for.
        let t = [1.0, 52.0, 27.6f64.powi(2), 23.2f64.powi(3), 20.7f64.powi(4)];
        let s = squarings(&t);
        assert!((4..=7).contains(&s), "{s}");
        let y: Vec<f64> = (0..5).map(|j| t[j] * 2f64.powi(-(j as i32) * s)).collect();
        assert!(
            taylor_remainder(&[y[0], y[1], y[2], y[3], y[4]], 16)
                <= f64::EPSILON / 2.0 * 2f64.powi(-s)
        );
        assert_eq!(squarings(&[1.0, 0.4, 0.16, 0.064, 0.0256]), 0);
        let normal = [1.0, 100.0, 1e4, 1e6, 1e8];
        assert_eq!(squarings(&normal), (100.0f64 / 0.5).log2().ceil() as i32);
    }

    /// The structured path ([`RowSplit`]: Horner by products of the
    /// sparse A, fewer squarings) against nalgebra's Padé exponential of
    /// the whole augmented matrix, on an 8-coordinate Roger model with 4
    /// lags (40 states, the q'' rows dense, stiff modes to 7.7e3 rad/s) at
    /// steps from 1e-4 to 2 s (up to 16 squarings), both of the matrix
    /// balanced as the FMU balances it; and the choice of degree and squarings on the norms of the
    /// 80-state reduced model at 1 ms.
    #[test]
    fn the_structured_exponential_matches_the_pade_exponential() {
        let n = 8;
        let mass = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                1.0 + 0.1 * i as f64
            } else {
                0.02 / (1.0 + (i as f64 - j as f64).abs())
            }
        });
        let stiffness = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                1e3 * (1.0 + i as f64).powi(4)
            } else {
                -30.0 / (1.0 + (i as f64 - j as f64).abs())
            }
        });
        let s = Structure {
            damping: &stiffness * 2e-5,
            mass,
            stiffness,
        };
        let fit = RogerFit {
            lags: vec![0.05, 0.2, 0.6, 1.5],
            coefficients: (0..7)
                .map(|c| DMatrix::from_fn(n, n, |i, j| 0.3 * ((c * 11 + i * 3 + j) as f64).sin()))
                .collect(),
        };
        let ss = assemble(&s, &fit, 0.5, 200.0, 1.2);
        let (ns, m) = (ss.len(), ss.n);
        for h in [1e-4, 1e-3, 0.01, 0.1, 2.0] {
            let mut aug = DMatrix::<f64>::zeros(ns + m, ns + m);
            aug.view_mut((0, 0), (ns, ns)).copy_from(&(&ss.a * h));
            aug.view_mut((0, ns), (ns, m)).copy_from(&(&ss.b * h));
            // (In the balanced coordinates, as the FMU exponentiates.)
            let mut balanced = aug.clone();
            balance(&mut balanced);
            let pade = balanced.clone().exp();
            let a = balanced.view((0, 0), (ns, ns)).into_owned();
            let split = RowSplit::new(&a);
            assert!(
                split.cost() * STRUCTURED_BELOW <= ns * ns,
                "h {h}: structured"
            );
            let (phi, gamma) =
                exponential_augmented(&a, &balanced.view((0, ns), (ns, m)).into_owned());
            let top = pade.amax();
            let e1 = (&phi - pade.view((0, 0), (ns, ns))).amax() / top;
            let e2 = (&gamma - pade.view((0, ns), (ns, m))).amax() / top;
            assert!(e1 < 1e-12 && e2 < 1e-12, "h {h}: {e1:.1e} {e2:.1e}");
        }
        // The 80-state model's norms: fewer squarings than degree 16's
        // criterion takes (6), at a scaled norm within the bound, and a
        // remainder below the rounding it was chosen for.
        let t = [1.0, 52.0, 27.6f64.powi(2), 23.2f64.powi(3), 20.7f64.powi(4)];
        let (s, degree) = degree_and_squarings(&t, 0.145);
        assert!(
            s < squarings(&t) && degree > 16 && degree <= MAX_DEGREE,
            "{s} {degree}"
        );
        let y: Vec<f64> = (0..5).map(|j| t[j] * 2f64.powi(-(j as i32) * s)).collect();
        assert!(y[1] <= MAX_SCALED_NORM);
        assert!(
            taylor_remainder(&[y[0], y[1], y[2], y[3], y[4]], degree)
                <= f64::EPSILON / 2.0 * 2f64.powi(-s)
        );
    }

    /// The real modal form reproduces A (A V = V L, L the real blocks of
    /// the roots) and the exponential (V e^(L h) V^-1 against the Padé
    /// exponential), on the 2-dof model with lags, in air and moving.
    #[test]
    fn the_real_modal_form_reproduces_the_matrix_and_its_exponential() {
        let (mut s, fit) = system();
        s.damping = &s.stiffness * 1e-3;
        let ss = assemble(&s, &fit, 0.5, 30.0, 1.2);
        let m = real_modes(&ss.a, 1e8).expect("well conditioned");
        let n = ss.len();
        // L as a real block diagonal.
        let mut l = DMatrix::<f64>::zeros(n, n);
        for (&(o, w), b) in m.blocks.iter().zip(&m.matrices) {
            for i in 0..w {
                for j in 0..w {
                    l[(o + i, o + j)] = b[2 * i + j];
                }
            }
        }
        let res = (&ss.a * &m.basis - &m.basis * &l).norm() / (ss.a.norm() * m.basis.norm());
        assert!(res < 1e-13, "{res}");
        let id = (&m.inverse * &m.basis - DMatrix::<f64>::identity(n, n)).norm();
        assert!(id < 1e-12, "{id}");
        // The roots of L are those of the unreduced eigenvalue solver.
        let mut all: Vec<Complex64> = ss.eigenvalues().expect("converges");
        for r in l.complex_eigenvalues().iter() {
            let k = all
                .iter()
                .position(|z| (z - r).norm() < 1e-9 * r.norm().max(1.0))
                .expect("a root of A");
            all.remove(k);
        }
        let h = 0.05;
        let e = (&l * h).exp();
        let phi = &m.basis * e * &m.inverse;
        let err = (&phi - ss.transition(h)).norm() / ss.transition(h).norm();
        assert!(err < 1e-12, "{err}");
    }
}
