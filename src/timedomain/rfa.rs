//! Rational function approximation of generalized aerodynamic forces
//! tabulated at reduced frequencies k (paper eq. 38 to 41), in the
//! Laplace variable p = i k (p = s b / V):
//!
//! Roger's form, exact at k = 0,
//!
//!   Q(p) ≈ A0 + A1 p + A2 p² + Σ_l A_{l+2} p / (p + β_l),
//!
//! with lag roots β_l shared by every element and, across a grid of
//! configurations and Mach numbers, by every grid point: the coefficients
//! are then linear in Q and interpolate soundly between grid points
//! (MODEL.md section 3).
//!
//! The least-squares problem has the same design matrix for every element
//! (it depends on k and the lags only), so one factorization serves all.

use nalgebra::DMatrix;
use num_complex::Complex64;
use rayon::prelude::*;

/// Roger's approximation of one tabulated Q(k).
#[derive(Clone, Debug, PartialEq)]
pub struct RogerFit {
    /// Lag roots β_l (reduced, i.e. in units of V / b).
    pub lags: Vec<f64>,
    /// A0, A1, A2, then one matrix per lag.
    pub coefficients: Vec<DMatrix<f64>>,
}

impl RogerFit {
    /// The approximation at reduced frequency k.
    pub fn eval(&self, k: f64) -> DMatrix<Complex64> {
        let p = Complex64::new(0.0, k);
        let (n, m) = self.coefficients[0].shape();
        let mut out = DMatrix::<Complex64>::zeros(n, m);
        for (c, f) in self.coefficients.iter().zip(basis(p, &self.lags)) {
            out += c.map(|v| Complex64::new(v, 0.0)) * f;
        }
        out
    }
}

/// The basis functions 1, p, p², p/(p + β_l).
fn basis(p: Complex64, lags: &[f64]) -> Vec<Complex64> {
    let mut b = vec![Complex64::new(1.0, 0.0), p, p * p];
    b.extend(lags.iter().map(|&beta| p / (p + beta)));
    b
}

/// Errors of the fit.
#[derive(Clone, Debug, PartialEq)]
pub enum RfaError {
    /// The table must start at k = 0 (Roger's form is exact there).
    NoSteadyPoint,
    /// Fewer samples than unknowns.
    TooFewFrequencies { samples: usize, unknowns: usize },
    /// The matrices of the table differ in size.
    ShapeMismatch,
    /// Q(0) has an imaginary part (it must be the steady, real result).
    ComplexSteadyPart { largest_imaginary: f64 },
}

impl std::fmt::Display for RfaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RfaError::NoSteadyPoint => write!(f, "the table must start at k = 0"),
            RfaError::TooFewFrequencies { samples, unknowns } => write!(
                f,
                "{samples} reduced frequencies cannot fix {unknowns} coefficients per element: tabulate more"
            ),
            RfaError::ShapeMismatch => write!(f, "the tabulated matrices differ in size"),
            RfaError::ComplexSteadyPart { largest_imaginary } => write!(
                f,
                "Q(k = 0) has an imaginary part up to {largest_imaginary:e}: it must be real"
            ),
        }
    }
}

impl std::error::Error for RfaError {}

/// Fit Roger's form with the given lags to Q tabulated at `ks` (the first
/// must be 0): A0 = Q(0) exactly, the rest by least squares over the real
/// and imaginary parts at k > 0.
pub fn fit_roger(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
) -> Result<RogerFit, RfaError> {
    fit_roger_given(ks, table, lags, None)
}

/// The basis functions [`basis`] that a fit determines: p, p² (unless A2
/// is given) and the lags' (indices into the basis).
fn free_terms(lags: &[f64], a2_given: bool) -> Vec<usize> {
    (1..3 + lags.len())
        .filter(|&c| !(a2_given && c == 2))
        .collect()
}

/// [`fit_roger`], with A2 given instead of fitted when `a2` is Some (the
/// table less A2 p² is fitted by the other terms).
fn fit_roger_given(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
    a2: Option<&DMatrix<f64>>,
) -> Result<RogerFit, RfaError> {
    if ks.first() != Some(&0.0) || table.len() != ks.len() {
        return Err(RfaError::NoSteadyPoint);
    }
    let (n, m) = table[0].shape();
    if table.iter().any(|q| q.shape() != (n, m)) {
        return Err(RfaError::ShapeMismatch);
    }
    let free = free_terms(lags, a2.is_some());
    let unknowns = free.len();
    let samples = 2 * (ks.len() - 1);
    if samples < unknowns {
        return Err(RfaError::TooFewFrequencies { samples, unknowns });
    }
    if a2.is_some_and(|a| a.shape() != (n, m)) {
        return Err(RfaError::ShapeMismatch);
    }
    let largest_imaginary = table[0].iter().map(|z| z.im.abs()).fold(0.0, f64::max);
    let scale = table[0]
        .iter()
        .map(|z| z.re.abs())
        .fold(0.0, f64::max)
        .max(1e-300);
    if largest_imaginary > 1e-9 * scale {
        return Err(RfaError::ComplexSteadyPart { largest_imaginary });
    }
    let a0 = table[0].map(|z| z.re);
    // Design matrix: rows (Re, Im) per k > 0, columns p, p² (unless
    // given), lags.
    let mut x = DMatrix::<f64>::zeros(samples, unknowns);
    for (r, &k) in ks.iter().skip(1).enumerate() {
        let b = basis(Complex64::new(0.0, k), lags);
        for (c, &f) in free.iter().enumerate() {
            x[(2 * r, c)] = b[f].re;
            x[(2 * r + 1, c)] = b[f].im;
        }
    }
    // Normalize the columns for conditioning, then solve all elements with
    // one SVD.
    let norms: Vec<f64> = (0..unknowns)
        .map(|c| x.column(c).norm().max(1e-300))
        .collect();
    for (c, nc) in norms.iter().enumerate() {
        x.column_mut(c).scale_mut(1.0 / nc);
    }
    let svd = x.svd(true, true);
    let mut rhs = DMatrix::<f64>::zeros(samples, n * m);
    for (r, (q, &k)) in table.iter().zip(ks).skip(1).enumerate() {
        for i in 0..n {
            for j in 0..m {
                let mut d = q[(i, j)] - Complex64::new(a0[(i, j)], 0.0);
                if let Some(a2) = a2 {
                    // Less A2 p², p² = -k².
                    d.re += a2[(i, j)] * k * k;
                }
                rhs[(2 * r, i * m + j)] = d.re;
                rhs[(2 * r + 1, i * m + j)] = d.im;
            }
        }
    }
    let sol = svd
        .solve(&rhs, 1e-14)
        .expect("the SVD was computed with U and V");
    let mut coefficients = vec![a0];
    for (c, nc) in norms.iter().enumerate() {
        if let (2, Some(a2)) = (coefficients.len(), a2) {
            coefficients.push(a2.clone());
        }
        let mut a = DMatrix::<f64>::zeros(n, m);
        for i in 0..n {
            for j in 0..m {
                a[(i, j)] = sol[(c, i * m + j)] / nc;
            }
        }
        coefficients.push(a);
    }
    if let (2, Some(a2)) = (coefficients.len(), a2) {
        coefficients.push(a2.clone());
    }
    Ok(RogerFit {
        lags: lags.to_vec(),
        coefficients,
    })
}

/// Roger's fit with the given lags, each element's coefficients then
/// refined towards the minimax fit of the error measure (the
/// largest deviation over the tabulated k): Lawson's iteratively
/// reweighted least squares, `iterations` rounds per element, keeping the
/// best round (never worse than least squares at the samples). A0 = Q(0)
/// stays exact.
pub fn fit_roger_minimax(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
    iterations: usize,
) -> Result<RogerFit, RfaError> {
    fit_roger_minimax_given(ks, table, lags, iterations, None)
}

/// [`fit_roger_minimax`] with A2 given instead of fitted when `a2` is
/// Some ([`fit_roger_given`]).
pub fn fit_roger_minimax_given(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
    iterations: usize,
    a2: Option<&DMatrix<f64>>,
) -> Result<RogerFit, RfaError> {
    let mut fit = fit_roger_given(ks, table, lags, a2)?;
    if iterations == 0 {
        return Ok(fit);
    }
    let (n, m) = table[0].shape();
    let free = free_terms(lags, a2.is_some());
    let unknowns = free.len();
    let samples = ks.len() - 1;
    // Complex basis at k > 0 (columns p, p² unless given, p/(p + β)),
    // column-scaled.
    let cols: Vec<Vec<Complex64>> = ks[1..]
        .iter()
        .map(|&k| {
            let b = basis(Complex64::new(0.0, k), lags);
            free.iter().map(|&f| b[f]).collect()
        })
        .collect();
    let norms: Vec<f64> = (0..unknowns)
        .map(|c| {
            cols.iter()
                .map(|b| b[c].norm_sqr())
                .sum::<f64>()
                .sqrt()
                .max(1e-300)
        })
        .collect();
    for i in 0..n {
        for j in 0..m {
            let y: Vec<Complex64> = table[1..]
                .iter()
                .zip(&ks[1..])
                .map(|(q, &k)| {
                    let mut y = q[(i, j)] - table[0][(i, j)].re;
                    if let Some(a2) = a2 {
                        y.re += a2[(i, j)] * k * k;
                    }
                    y
                })
                .collect();
            let residual = |x: &[f64]| -> Vec<f64> {
                (0..samples)
                    .map(|r| {
                        let f: Complex64 = (0..unknowns).map(|c| cols[r][c] * x[c]).sum();
                        (y[r] - f).norm()
                    })
                    .collect()
            };
            let mut x: Vec<f64> = free.iter().map(|&f| fit.coefficients[f][(i, j)]).collect();
            let mut r = residual(&x);
            let mut best = (r.iter().copied().fold(0.0, f64::max), x.clone());
            if best.0 == 0.0 {
                continue;
            }
            let mut w = vec![1.0 / samples as f64; samples];
            for _ in 0..iterations {
                // Lawson's update, then the weighted normal equations.
                let s: f64 = w.iter().zip(&r).map(|(a, b)| a * b).sum();
                if s <= 0.0 {
                    break;
                }
                for (wk, rk) in w.iter_mut().zip(&r) {
                    *wk *= rk / s;
                }
                // Rows sqrt(w_k) (Re, Im) of the column-scaled basis.
                let mut a = DMatrix::<f64>::zeros(2 * samples, unknowns);
                let mut b = nalgebra::DVector::<f64>::zeros(2 * samples);
                for rr in 0..samples {
                    let sw = w[rr].sqrt();
                    for c in 0..unknowns {
                        let bc = cols[rr][c] / norms[c];
                        a[(2 * rr, c)] = sw * bc.re;
                        a[(2 * rr + 1, c)] = sw * bc.im;
                    }
                    b[2 * rr] = sw * y[rr].re;
                    b[2 * rr + 1] = sw * y[rr].im;
                }
                let svd = a.svd(true, true);
                let cut = 1e-14 * svd.singular_values.max();
                let Some(z) = svd.solve(&b, cut).ok() else {
                    break;
                };
                x = (0..unknowns).map(|c| z[c] / norms[c]).collect();
                r = residual(&x);
                let worst = r.iter().copied().fold(0.0, f64::max);
                if worst < best.0 {
                    best = (worst, x.clone());
                }
            }
            for (&f, &v) in free.iter().zip(&best.1) {
                fit.coefficients[f][(i, j)] = v;
            }
        }
    }
    Ok(fit)
}

/// The fit error as the issue asks for it: for each element, the largest
/// deviation over the tabulated k divided by that element's largest
/// magnitude; the worst element's value (elements that are zero
/// everywhere are skipped).
pub fn fit_error(fit: &RogerFit, ks: &[f64], table: &[DMatrix<Complex64>]) -> f64 {
    let (n, m) = table[0].shape();
    let fitted: Vec<DMatrix<Complex64>> = ks.iter().map(|&k| fit.eval(k)).collect();
    let overall = table
        .iter()
        .flat_map(|q| q.iter().map(|z| z.norm()))
        .fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for i in 0..n {
        for j in 0..m {
            let largest = table.iter().map(|q| q[(i, j)].norm()).fold(0.0, f64::max);
            if largest <= 1e-12 * overall {
                continue;
            }
            let dev = table
                .iter()
                .zip(&fitted)
                .map(|(q, f)| (q[(i, j)] - f[(i, j)]).norm())
                .fold(0.0, f64::max);
            worst = worst.max(dev / largest);
        }
    }
    worst
}

/// Lag roots spread geometrically between `lo` and `hi` (reduced).
pub fn geometric_lags(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![(lo * hi).sqrt()],
        _ => (0..count)
            .map(|l| lo * (hi / lo).powf(l as f64 / (count - 1) as f64))
            .collect(),
    }
}

/// Lags shared by a whole grid of tables: the geometric spread whose two
/// ends minimize the worst fit error over the grid (a coarse search, then
/// a refinement), with the fits it gives per grid point.
pub fn fit_roger_grid(
    ks: &[f64],
    grid: &[Vec<DMatrix<Complex64>>],
    count: usize,
) -> Result<(Vec<RogerFit>, Vec<f64>), RfaError> {
    let k_max = ks.iter().copied().fold(0.0, f64::max).max(1e-6);
    let evaluate = |lo: f64, hi: f64| -> Result<(f64, Vec<RogerFit>), RfaError> {
        let lags = geometric_lags(lo, hi, count);
        let mut worst: f64 = 0.0;
        let mut fits = Vec::with_capacity(grid.len());
        for table in grid {
            let fit = fit_roger(ks, table, &lags)?;
            worst = worst.max(fit_error(&fit, ks, table));
            fits.push(fit);
        }
        Ok((worst, fits))
    };
    let mut best: Option<(f64, f64, f64, Vec<RogerFit>)> = None;
    for a in [0.02, 0.05, 0.1, 0.2, 0.4] {
        for b in [0.3, 0.6, 1.0, 1.5, 2.5] {
            let (lo, hi) = (a * k_max, b * k_max);
            if hi <= lo {
                continue;
            }
            let (err, fits) = evaluate(lo, hi)?;
            if best.as_ref().is_none_or(|(e, ..)| err < *e) {
                best = Some((err, lo, hi, fits));
            }
        }
    }
    let (mut err, mut lo, mut hi, mut fits) = best.expect("the search grid is not empty");
    let mut step = 1.5f64;
    for _ in 0..12 {
        let mut improved = false;
        for (nlo, nhi) in [
            (lo / step, hi),
            (lo * step, hi),
            (lo, hi / step),
            (lo, hi * step),
        ] {
            if nhi <= nlo * 1.01 {
                continue;
            }
            let (e, f) = evaluate(nlo, nhi)?;
            if e < err {
                (err, lo, hi, fits) = (e, nlo, nhi, f);
                improved = true;
            }
        }
        if !improved {
            step = step.sqrt();
        }
    }
    let errors = fits
        .iter()
        .zip(grid)
        .map(|(f, t)| fit_error(f, ks, t))
        .collect();
    Ok((fits, errors))
}

/// The worst fit error ([`fit_error`], least squares) of each group of
/// tables with `lags`. The tables run in parallel; the maxima are exact
/// whatever the order, so the result does not depend on the thread count.
pub fn group_errors(
    ks: &[f64],
    groups: &[Vec<&[DMatrix<Complex64>]>],
    lags: &[f64],
) -> Result<Vec<f64>, RfaError> {
    groups
        .iter()
        .map(|g| {
            g.par_iter()
                .map(|t| Ok(fit_error(&fit_roger(ks, t, lags)?, ks, t)))
                .try_reduce(|| 0.0, |a, b| Ok(a.max(b)))
        })
        .collect()
}

/// The smallest ratio between neighbouring lags that [`optimize_lags`]
/// lets through. Without it the search of c183f48 put four of eight lags
/// within 0.6 % of each other (0.4929 to 0.4959): near-parallel basis
/// columns with large cancelling coefficients. The fit at the tabulated k
/// was fine, but the flutter table printed 42 to 127 m/s at phi 75 to
/// 180 deg against 575 to 1733 m/s before: with nearly repeated lag roots
/// and large couplings the balanced Schur form failed to converge at some
/// points (seen at Mach 0.95), which the table counts as flutter. Of the
/// ratios tried on the default grid (1.05, 1.1, 1.25, 1.5:
/// docs/timedomain.md) 1.05 fits best and keeps the flutter speeds of
/// the 6-lag database.
pub const LAG_RATIO_MIN: f64 = 1.05;

/// `lags` (ascending) moved so that neighbours are at least
/// [`LAG_RATIO_MIN`] apart and all lie within `[lo, hi]` (when
/// `hi / lo` leaves room): pushed up from the bottom, then down from the
/// top.
pub fn separate_lags(lags: &mut [f64], lo: f64, hi: f64) {
    let n = lags.len();
    let r = LAG_RATIO_MIN;
    for i in 0..n {
        let floor = if i == 0 { lo } else { lags[i - 1] * r };
        lags[i] = lags[i].max(floor);
    }
    for i in (0..n).rev() {
        let ceil = if i + 1 == n { hi } else { lags[i + 1] / r };
        lags[i] = lags[i].min(ceil);
    }
}

/// Lag roots shared by groups of tables (the Mach numbers of a grid),
/// optimized from `start`: Nelder-Mead on ln β, within `bounds` and with
/// neighbours at least [`LAG_RATIO_MIN`] apart ([`separate_lags`]), for
/// `evaluations` evaluations of the objective Σ_groups ln(worst fit error
/// of the group), so that every group's worst element counts, relatively,
/// not only the hardest group's. Returns the lags (ascending) and the
/// groups' worst errors. Deterministic (a sequential search over a
/// deterministic objective).
pub fn optimize_lags(
    ks: &[f64],
    groups: &[Vec<&[DMatrix<Complex64>]>],
    start: &[f64],
    bounds: (f64, f64),
    evaluations: usize,
) -> Result<(Vec<f64>, Vec<f64>), RfaError> {
    let n = start.len();
    let (lo, hi) = (bounds.0.ln(), bounds.1.ln());
    let to_lags = |x: &[f64]| -> Vec<f64> {
        let mut l: Vec<f64> = x.iter().map(|v| v.clamp(lo, hi).exp()).collect();
        l.sort_by(|a, b| a.total_cmp(b));
        separate_lags(&mut l, bounds.0, bounds.1);
        l
    };
    let count = std::cell::Cell::new(0usize);
    let objective = |x: &[f64]| -> Result<f64, RfaError> {
        count.set(count.get() + 1);
        // Outside the bounds or with lags too close: the value at the
        // moved lags, plus a penalty (the distance moved in ln β) that
        // leads back.
        let lags = to_lags(x);
        let mut sorted = x.to_vec();
        sorted.sort_by(|a, b| a.total_cmp(b));
        let out: f64 = sorted
            .iter()
            .zip(&lags)
            .map(|(v, l)| (v - l.ln()).abs())
            .sum();
        let e = group_errors(ks, groups, &lags)?;
        Ok(e.iter().map(|v| v.max(1e-12).ln()).sum::<f64>() + 10.0 * out)
    };
    // Two rounds, each half of the evaluations: Nelder-Mead stalls on a
    // collapsed simplex, so the second starts a fresh one (half the steps)
    // at the first one's best point.
    let mut best: Vec<f64> = start.iter().map(|b| b.ln().clamp(lo, hi)).collect();
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::new();
    for (round, step) in [(1, 0.3), (2, 0.15)] {
        let budget = evaluations * round / 2;
        let x0 = best.clone();
        simplex = vec![(x0.clone(), objective(&x0)?)];
        for i in 0..n {
            let mut x = x0.clone();
            // Step towards the middle of the range in ln β.
            x[i] += if x[i] < 0.5 * (lo + hi) { step } else { -step };
            let v = objective(&x)?;
            simplex.push((x, v));
        }
        while count.get() + 2 <= budget && n > 0 {
            nelder_mead_step(&mut simplex, &objective)?;
        }
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        best = simplex[0].0.clone();
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let lags = to_lags(&simplex[0].0);
    let errors = group_errors(ks, groups, &lags)?;
    Ok((lags, errors))
}

/// One Nelder-Mead step on `simplex` (n + 1 points with their values):
/// reflection, expansion, contraction or shrinking towards the best.
fn nelder_mead_step<F>(simplex: &mut [(Vec<f64>, f64)], objective: &F) -> Result<(), RfaError>
where
    F: Fn(&[f64]) -> Result<f64, RfaError>,
{
    let n = simplex.len() - 1;
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let centroid: Vec<f64> = (0..n)
        .map(|i| simplex[..n].iter().map(|p| p.0[i]).sum::<f64>() / n as f64)
        .collect();
    let worst = simplex[n].0.clone();
    let along = |t: f64| -> Vec<f64> {
        (0..n)
            .map(|i| centroid[i] + t * (worst[i] - centroid[i]))
            .collect()
    };
    let xr = along(-1.0);
    let fr = objective(&xr)?;
    if fr < simplex[0].1 {
        let xe = along(-2.0);
        let fe = objective(&xe)?;
        simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
    } else if fr < simplex[n - 1].1 {
        simplex[n] = (xr, fr);
    } else {
        let xc = along(0.5);
        let fc = objective(&xc)?;
        if fc < simplex[n].1 {
            simplex[n] = (xc, fc);
        } else {
            let best = simplex[0].0.clone();
            for p in simplex.iter_mut().skip(1) {
                for (x, b) in p.0.iter_mut().zip(&best) {
                    *x = b + 0.5 * (*x - b);
                }
                p.1 = objective(&p.0)?;
            }
        }
    }
    Ok(())
}

/// Linear interpolation of Roger coefficients between fits with the same
/// lags (weights summing to one).
pub fn blend(fits: &[(&RogerFit, f64)]) -> RogerFit {
    let first = fits[0].0;
    let mut coefficients: Vec<DMatrix<f64>> = first
        .coefficients
        .iter()
        .map(|c| DMatrix::zeros(c.nrows(), c.ncols()))
        .collect();
    for (fit, w) in fits {
        debug_assert_eq!(fit.lags, first.lags, "blended fits share their lags");
        for (acc, c) in coefficients.iter_mut().zip(&fit.coefficients) {
            *acc += c * *w;
        }
    }
    RogerFit {
        lags: first.lags.clone(),
        coefficients,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A table that Roger's form with these lags represents exactly.
    fn exact_table(ks: &[f64], lags: &[f64]) -> (Vec<DMatrix<Complex64>>, Vec<DMatrix<f64>>) {
        let coefficients: Vec<DMatrix<f64>> = (0..3 + lags.len())
            .map(|c| DMatrix::from_fn(2, 2, |i, j| ((c * 7 + i * 3 + j) as f64 * 0.37).sin()))
            .collect();
        let fit = RogerFit {
            lags: lags.to_vec(),
            coefficients: coefficients.clone(),
        };
        (ks.iter().map(|&k| fit.eval(k)).collect(), coefficients)
    }

    #[test]
    fn a_table_in_the_form_is_recovered_exactly() {
        let ks: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let lags = [0.2, 0.7];
        let (table, truth) = exact_table(&ks, &lags);
        let fit = fit_roger(&ks, &table, &lags).unwrap();
        for (a, b) in fit.coefficients.iter().zip(&truth) {
            assert!((a - b).norm() < 1e-9, "{a} vs {b}");
        }
        assert!(fit_error(&fit, &ks, &table) < 1e-10);
    }

    /// With A2 given, the other terms of a table in the form are
    /// recovered exactly when it is the true A2 (least squares and
    /// minimax), and the table with its A2 p^2 part taken out is fitted
    /// exactly with A2 = 0 given (no p^2 term).
    #[test]
    fn a_given_a2_is_kept_and_the_other_terms_fitted() {
        let ks: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let lags = [0.2, 0.7];
        let (table, truth) = exact_table(&ks, &lags);
        for iterations in [0, 5] {
            let fit =
                fit_roger_minimax_given(&ks, &table, &lags, iterations, Some(&truth[2])).unwrap();
            assert_eq!(fit.coefficients.len(), truth.len());
            assert_eq!(fit.coefficients[2], truth[2]);
            for (a, b) in fit.coefficients.iter().zip(&truth) {
                assert!((a - b).norm() < 1e-9, "{a} vs {b}");
            }
        }
        let without: Vec<DMatrix<Complex64>> = table
            .iter()
            .zip(&ks)
            .map(|(q, &k)| q + truth[2].map(|v| Complex64::new(v * k * k, 0.0)))
            .collect();
        let zero = DMatrix::zeros(2, 2);
        let fit = fit_roger_minimax_given(&ks, &without, &lags, 0, Some(&zero)).unwrap();
        assert_eq!(fit.coefficients[2], zero);
        for c in [0, 1, 3, 4] {
            assert!((&fit.coefficients[c] - &truth[c]).norm() < 1e-9, "term {c}");
        }
        // No lags: [A0, A1, A2 given].
        let (table, truth) = exact_table(&ks, &[]);
        let fit = fit_roger_minimax_given(&ks, &table, &[], 3, Some(&truth[2])).unwrap();
        assert_eq!(fit.coefficients.len(), 3);
        for (a, b) in fit.coefficients.iter().zip(&truth) {
            assert!((a - b).norm() < 1e-9, "{a} vs {b}");
        }
    }

    #[test]
    fn the_fit_is_exact_at_k_zero() {
        let ks: Vec<f64> = (0..15).map(|i| i as f64 * 0.1).collect();
        // A lag the basis does not contain: the fit is approximate but
        // exact at k = 0.
        let (table, _) = exact_table(&ks, &[0.33]);
        let fit = fit_roger(&ks, &table, &[0.1, 1.0]).unwrap();
        let z = fit.eval(0.0);
        for (a, b) in z.iter().zip(table[0].iter()) {
            assert!((a - b).norm() < 1e-14);
        }
    }

    #[test]
    fn the_lag_search_finds_the_lags_of_a_table_in_the_form() {
        // Two tables made of the same two lags (a "grid" of two groups):
        // from a start away from them the search reaches a fit error near
        // zero, where the start's is not.
        let ks: Vec<f64> = (0..12).map(|i| i as f64 * 0.05).collect();
        let lags = [0.08, 0.35];
        let (a, _) = exact_table(&ks, &lags);
        let b: Vec<_> = a
            .iter()
            .map(|q| q.transpose() * Complex64::new(0.5, 0.0) + q * Complex64::new(0.2, 0.0))
            .collect();
        let groups = vec![vec![a.as_slice()], vec![b.as_slice()]];
        let start = [0.02, 1.0];
        let e0 = group_errors(&ks, &groups, &start).unwrap();
        let (found, e) = optimize_lags(&ks, &groups, &start, (0.01, 2.0), 300).unwrap();
        assert!(e0.iter().all(|&v| v > 1e-3), "{e0:?}");
        assert!(e.iter().all(|&v| v < 1e-6), "{e:?} with {found:?}");
        for (f, l) in found.iter().zip(&lags) {
            assert!((f - l).abs() < 1e-3 * l, "{found:?}");
        }
    }

    #[test]
    fn separated_lags_keep_the_ratio_and_the_bounds() {
        let mut l = [0.01, 0.4929, 0.4930, 0.4950, 0.4959];
        separate_lags(&mut l, 0.005, 0.5);
        for w in l.windows(2) {
            assert!(w[1] >= LAG_RATIO_MIN * w[0] * (1.0 - 1e-12), "{l:?}");
        }
        assert!(l[0] >= 0.005 && l[4] <= 0.5, "{l:?}");
        // Lags already apart stay where they are.
        let mut m = [0.02, 0.1, 0.4];
        separate_lags(&mut m, 0.005, 0.5);
        assert_eq!(m, [0.02, 0.1, 0.4]);
    }

    #[test]
    fn the_minimax_refinement_lowers_the_worst_deviation_and_keeps_k_zero_exact() {
        let ks: Vec<f64> = (0..10).map(|i| i as f64 * 0.06).collect();
        // Lags the basis does not contain, and a delay: not in the form.
        let (table, _) = exact_table(&ks, &[0.04, 0.9]);
        let table: Vec<_> = table
            .iter()
            .zip(&ks)
            .map(|(q, &k)| q * Complex64::new(0.0, -0.8 * k).exp())
            .collect();
        let lags = [0.2, 0.5];
        let ls = fit_roger(&ks, &table, &lags).unwrap();
        let mm = fit_roger_minimax(&ks, &table, &lags, 20).unwrap();
        let (e_ls, e_mm) = (fit_error(&ls, &ks, &table), fit_error(&mm, &ks, &table));
        assert!(e_mm < 0.9 * e_ls, "minimax {e_mm} vs least squares {e_ls}");
        assert_eq!(mm.coefficients[0], ls.coefficients[0]);
        let z = mm.eval(0.0);
        for (a, b) in z.iter().zip(table[0].iter()) {
            assert!((a - b).norm() < 1e-14);
        }
    }

    #[test]
    fn refuses_tables_without_the_steady_point() {
        let ks = [0.1, 0.2, 0.3, 0.4];
        let table: Vec<_> = ks
            .iter()
            .map(|_| DMatrix::<Complex64>::zeros(1, 1))
            .collect();
        assert_eq!(fit_roger(&ks, &table, &[0.2]), Err(RfaError::NoSteadyPoint));
    }
}
