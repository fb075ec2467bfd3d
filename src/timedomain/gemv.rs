//! `y <- beta y + alpha A x` for the dense column-major matrices of a
//! step (the transition, the input map, the correction's Psi1 and Psi2,
//! the rows of q''), with a fused multiply-add per term in a fixed order:
//! per entry `y_i = fma(a_ij, alpha x_j, y_i)` for j = 0, 1, .. in turn,
//! whatever the machine. Where the CPU has AVX2 and FMA (checked at run
//! time) the same operations run four rows at a time; elsewhere
//! `f64::mul_add` computes the same correctly rounded fma (IEEE 754), so
//! the results are the same bits either way. nalgebra's generic gemv runs
//! on the baseline x86-64 (SSE2, two lanes, no fma): the four products of
//! a corrected step, some 18 k multiply-adds on the 80 states of
//! `aeroelastic.modes` = 10, were half of that step's time.

use nalgebra::DMatrix;

/// `y <- alpha A x` (`accumulate` false) or `y <- y + alpha A x`.
pub fn gemv(y: &mut [f64], alpha: f64, a: &DMatrix<f64>, x: &[f64], accumulate: bool) {
    let (m, k) = a.shape();
    assert!(y.len() == m && x.len() == k, "gemv: shapes");
    run(&COLUMNS, y, alpha, a.as_slice(), x, accumulate);
}

/// A product `y <- y + alpha A x` on slices, portable (`f64::mul_add`) and
/// built for AVX2 + FMA: the same operations, the same bits.
struct Kernel {
    portable: fn(&mut [f64], f64, &[f64], &[f64]),
    #[cfg(target_arch = "x86_64")]
    fast: unsafe fn(&mut [f64], f64, &[f64], &[f64]),
}

const COLUMNS: Kernel = Kernel {
    portable: body,
    #[cfg(target_arch = "x86_64")]
    fast: gemv_avx2,
};

const ROWS: Kernel = Kernel {
    portable: rows_body,
    #[cfg(target_arch = "x86_64")]
    fast: rows_avx2,
};

/// y cleared unless `accumulate`, then the kernel: its AVX2 + FMA build
/// where the CPU has both (checked at run time), else the portable one.
fn run(kernel: &Kernel, y: &mut [f64], alpha: f64, a: &[f64], x: &[f64], accumulate: bool) {
    if !accumulate {
        y.fill(0.0);
    }
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has the features the function is built for.
            unsafe { (kernel.fast)(y, alpha, a, x) };
            return;
        }
    }
    (kernel.portable)(y, alpha, a, x);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gemv_avx2(y: &mut [f64], alpha: f64, a: &[f64], x: &[f64]) {
    body(y, alpha, a, x);
}

/// Four columns at a time (each entry of y loaded and stored once per
/// four terms), the terms of an entry in the order of j.
#[inline(always)]
fn body(y: &mut [f64], alpha: f64, a: &[f64], x: &[f64]) {
    let m = y.len();
    let k = x.len();
    let mut j = 0;
    while j + 4 <= k {
        let (x0, x1, x2, x3) = (
            alpha * x[j],
            alpha * x[j + 1],
            alpha * x[j + 2],
            alpha * x[j + 3],
        );
        let c0 = &a[j * m..(j + 1) * m];
        let c1 = &a[(j + 1) * m..(j + 2) * m];
        let c2 = &a[(j + 2) * m..(j + 3) * m];
        let c3 = &a[(j + 3) * m..(j + 4) * m];
        for i in 0..m {
            let mut v = y[i];
            v = c0[i].mul_add(x0, v);
            v = c1[i].mul_add(x1, v);
            v = c2[i].mul_add(x2, v);
            v = c3[i].mul_add(x3, v);
            y[i] = v;
        }
        j += 4;
    }
    while j < k {
        let xj = alpha * x[j];
        let c = &a[j * m..(j + 1) * m];
        for (v, c) in y.iter_mut().zip(c) {
            *v = c.mul_add(xj, *v);
        }
        j += 1;
    }
}

/// `y <- alpha A x` (`accumulate` false) or `y <- y + alpha A x` with A
/// given by its transpose `at` (k x m, column-major: each row of A
/// contiguous), for the short, wide A of the reduced models (the rows of
/// q'', 10 x 80): per entry eight partial sums `s_l`, s_l over the
/// columns j = l mod 8 in the order of j (`s_l = fma(a_ij, alpha x_j,
/// s_l)`), then `((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7))` added
/// to y: eight independent chains of fmas per entry, where [`gemv`]'s one
/// chain per entry ran latency-bound on 10 rows (a third of its rate on
/// 80 rows). A fixed order, the same bits on either path.
pub fn gemv_rows(y: &mut [f64], alpha: f64, at: &DMatrix<f64>, x: &[f64], accumulate: bool) {
    let (k, m) = at.shape();
    assert!(y.len() == m && x.len() == k, "gemv_rows: shapes");
    run(&ROWS, y, alpha, at.as_slice(), x, accumulate);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn rows_avx2(y: &mut [f64], alpha: f64, at: &[f64], x: &[f64]) {
    rows_body(y, alpha, at, x);
}

#[inline(always)]
fn rows_body(y: &mut [f64], alpha: f64, at: &[f64], x: &[f64]) {
    let k = x.len();
    let full = k - k % 8;
    for (i, yi) in y.iter_mut().enumerate() {
        let row = &at[i * k..(i + 1) * k];
        let mut s = [0.0f64; 8];
        for (r, xc) in row[..full].chunks_exact(8).zip(x[..full].chunks_exact(8)) {
            for l in 0..8 {
                s[l] = r[l].mul_add(alpha * xc[l], s[l]);
            }
        }
        for (l, (r, xj)) in row[full..].iter().zip(&x[full..]).enumerate() {
            s[l] = r.mul_add(alpha * xj, s[l]);
        }
        *yi += ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A test matrix with entries over five decades (along the rows or
    /// the columns), x, and y before the product.
    fn inputs(m: usize, k: usize, by_column: bool) -> (DMatrix<f64>, Vec<f64>, Vec<f64>) {
        let a = DMatrix::from_fn(m, k, |i, j| {
            let decade = if by_column { j % 5 } else { i % 5 };
            ((i * 7 + j * 13) as f64).sin() * 10f64.powi(decade as i32)
        });
        let x = (0..k).map(|j| (j as f64 * 0.37).cos()).collect();
        let y0 = (0..m).map(|i| (i as f64).sqrt()).collect();
        (a, x, y0)
    }

    /// `y = y0 + alpha A x` against the sum in exact rational arithmetic's
    /// stand-in, a compensated double-double sum (error far below the one
    /// fma rounding per term).
    fn assert_accurate(a: &DMatrix<f64>, alpha: f64, x: &[f64], y0: &[f64], y: &[f64]) {
        let k = x.len();
        for i in 0..y.len() {
            // Two-sum accumulation of the exact products (TwoProduct by fma).
            let (mut s, mut e) = (y0[i], 0.0f64);
            for j in 0..k {
                let p = a[(i, j)] * (alpha * x[j]);
                let pe = a[(i, j)].mul_add(alpha * x[j], -p);
                let t = s + p;
                let bp = t - s;
                e += (s - (t - bp)) + (p - bp) + pe;
                s = t;
            }
            let exact = s + e;
            let scale: f64 =
                (0..k).map(|j| (a[(i, j)] * x[j]).abs()).sum::<f64>() * alpha.abs() + y0[i].abs();
            assert!((y[i] - exact).abs() <= 1e-15 * scale * k as f64, "{i}");
        }
    }

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|v| v.to_bits()).collect()
    }

    type Product<'a> = &'a dyn Fn(&mut [f64], f64, bool);

    /// `product(y, alpha, accumulate)` accurate, the same bits as
    /// `portable(y, alpha)` (accumulating), and without accumulating the
    /// same as nalgebra's product to rounding.
    fn check(a: &DMatrix<f64>, x: &[f64], y0: &[f64], product: Product, portable: Product) {
        let mut y = y0.to_vec();
        product(&mut y, -1.5, true);
        let mut p = y0.to_vec();
        portable(&mut p, -1.5, true);
        assert_eq!(bits(&y), bits(&p));
        assert_accurate(a, -1.5, x, y0, &y);
        let mut z = vec![7.0; y0.len()];
        product(&mut z, 1.0, false);
        let nal = a * nalgebra::DVector::from_vec(x.to_vec());
        for (z, n) in z.iter().zip(nal.iter()) {
            assert!((z - n).abs() <= 1e-14 * nal.amax());
        }
    }

    /// Accurate, and the run-time path the same bits as the portable one.
    #[test]
    fn the_product_is_accurate_and_the_same_bits_on_either_path() {
        let (a, x, y0) = inputs(37, 23, false);
        check(
            &a,
            &x,
            &y0,
            &|y, alpha, acc| gemv(y, alpha, &a, &x, acc),
            &|y, alpha, _| body(y, alpha, a.as_slice(), &x),
        );
    }

    /// gemv_rows (A by its transpose, eight partial sums) likewise, with a
    /// column count that is not a multiple of eight.
    #[test]
    fn the_product_by_rows_is_accurate_and_the_same_bits_on_either_path() {
        let (a, x, y0) = inputs(10, 83, true);
        let at = a.transpose();
        check(
            &a,
            &x,
            &y0,
            &|y, alpha, acc| gemv_rows(y, alpha, &at, &x, acc),
            &|y, alpha, _| rows_body(y, alpha, at.as_slice(), &x),
        );
    }
}
