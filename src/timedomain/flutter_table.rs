//! The flutter boundary built with the aerodynamic database: the flutter
//! speed of the rational-function state-space model (where the largest
//! real part of its eigenvalues crosses zero) tabulated at the database's
//! configurations (theta1, phi), at Mach numbers of its own (denser than
//! the database's through the transonic bridge) and on a logarithmic grid
//! of densities, then looked up with the Mach number matched to the speed
//! (M = V / a) in [`FlutterTable::flutter_speed`], cheaply enough for every
//! communication step.
//!
//! The table is computed in the wing's normal modes (the lowest
//! [`FlutterTableOptions::modes`] of K(phi) in the fixed coordinates:
//! M = I, K = diag(omega^2), C the structure's damping projected), with
//! the database's rational aerodynamics at each grid point projected onto
//! them (A_r = Phiᵀ A Phi, D_r = Phiᵀ D, E_r = E Phi: the same lag states).
//!
//! Lookup. Each entry holds the inverse flutter speed u = 1 / V_f (0 where
//! the model does not flutter below [`FlutterTableOptions::v_max`]);
//! u is interpolated linearly in theta1, phi and ln(rho) (clamped to the
//! grid). For each Mach segment of the grid, u is linear in M, and the
//! matched flutter speed is the lowest V with V u(V / a) = 1; beyond the
//! last grid Mach number u is held constant. Where no such V exists (no
//! flutter up to v_max at any Mach number), the lookup returns
//! [`NO_FLUTTER`].

use super::database::Database;
use super::rational::RationalAero;
use super::statespace::{assemble_rational, bounded_eigenvalues, first_instability, Structure};
use crate::structure::WingStructure;
use nalgebra::DMatrix;
use rayon::prelude::*;

/// The flutter speed reported where the model does not flutter in the
/// tabulated range, m/s.
pub const NO_FLUTTER: f64 = 1.0e6;

/// The largest real part of the eigenvalues (1/s) of the state-space
/// model at speed `v` (m/s) and density `rho` (kg/m^3).
pub fn max_growth_rational(
    s: &Structure,
    aero: &RationalAero,
    semichord: f64,
    v: f64,
    rho: f64,
) -> f64 {
    largest_real_part(assemble_rational(s, aero, semichord, v, rho).a)
}

/// The largest real part of the eigenvalues of `a`
/// ([`bounded_eigenvalues`] at patience 1: balanced, a bounded Schur
/// iteration, then unbalanced; thousands of models per table). If the
/// iteration does not converge the model is taken as unstable (+infinity):
/// the table then errs on the side of flutter.
pub fn largest_real_part(a: DMatrix<f64>) -> f64 {
    bounded_eigenvalues(a, 1).map_or(f64::INFINITY, |ev| {
        ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
    })
}

/// The aerodynamics without the lag states that nothing feeds back from
/// (columns of D that are zero: the piston-theory points). Those states
/// only integrate E q' with their stable roots r V / b, so dropping them
/// leaves the other eigenvalues as they are.
pub fn without_idle_lags(aero: &RationalAero) -> RationalAero {
    let keep: Vec<usize> = (0..aero.roots.len())
        .filter(|&l| aero.d.column(l).iter().any(|&v| v != 0.0))
        .collect();
    RationalAero {
        a0: aero.a0.clone(),
        a1: aero.a1.clone(),
        a2: aero.a2.clone(),
        roots: keep.iter().map(|&l| aero.roots[l]).collect(),
        e: DMatrix::from_fn(keep.len(), aero.e.ncols(), |r, c| aero.e[(keep[r], c)]),
        d: DMatrix::from_fn(aero.d.nrows(), keep.len(), |r, c| aero.d[(r, keep[c])]),
    }
}

/// The lowest speed in `[v_lo, v_hi]` (m/s) at which an eigenvalue's real
/// part crosses zero, for fixed aerodynamics `aero`: a scan over `steps`
/// geometrically spaced speeds, then bisection to a relative `tol`. None if
/// the model is stable over the whole range.
#[allow(clippy::too_many_arguments)]
pub fn flutter_speed_rational(
    s: &Structure,
    aero: &RationalAero,
    semichord: f64,
    rho: f64,
    v_lo: f64,
    v_hi: f64,
    steps: usize,
    tol: f64,
) -> Option<f64> {
    let g = |v: f64| max_growth_rational(s, aero, semichord, v, rho);
    first_instability(
        g,
        v_lo,
        |i| v_lo * (v_hi / v_lo).powf(i as f64 / steps as f64),
        steps,
        tol,
    )
}

/// Project a rational approximation onto the modes `phi` (n x m).
pub fn project(aero: &RationalAero, phi: &DMatrix<f64>) -> RationalAero {
    let pt = phi.transpose();
    RationalAero {
        a0: &pt * &aero.a0 * phi,
        a1: &pt * &aero.a1 * phi,
        a2: &pt * &aero.a2 * phi,
        roots: aero.roots.clone(),
        e: &aero.e * phi,
        d: &pt * &aero.d,
    }
}

/// The model of the flutter table at (theta1, phi, mach): the structure
/// and the database's aerodynamics projected onto the `modes` lowest normal
/// modes of K(phi) (at most the structure's coordinates), without the lag
/// states nothing feeds back from ([`without_idle_lags`]).
pub fn modal_model(
    wing: &WingStructure,
    db: &Database,
    theta1: f64,
    phi: f64,
    mach: f64,
    modes: usize,
) -> Result<(Structure, RationalAero), String> {
    let modes = wing
        .normal_modes(phi, modes.min(wing.len()))
        .map_err(|e| e.to_string())?;
    let sh = &modes.shapes;
    let mats = wing.matrices(theta1, phi).map_err(|e| e.to_string())?;
    let st = Structure {
        mass: sh.transpose() * &mats.mass * sh,
        damping: sh.transpose() * &mats.damping * sh,
        stiffness: sh.transpose() * &mats.stiffness * sh,
    };
    // Roger's form projects onto Roger's form in the modes (L m lag states
    // instead of L n); the minimum state keeps its own.
    let aero = match db.interpolate(theta1, phi, mach) {
        Some(mut roger) => {
            for c in roger.coefficients.iter_mut() {
                *c = sh.transpose() * &*c * sh;
            }
            RationalAero::from_roger(&roger)
        }
        None => project(&db.rational(theta1, phi, mach), sh),
    };
    Ok((st, without_idle_lags(&aero)))
}

/// Options of the flutter table.
#[derive(Clone, Debug, PartialEq)]
pub struct FlutterTableOptions {
    /// Normal modes kept.
    pub modes: usize,
    /// Mach numbers of the table (ascending; the database's aerodynamics
    /// interpolated there). Denser than the database's grid through the
    /// transonic bridge, where the flutter speed changes fastest.
    pub mach: Vec<f64>,
    /// Densities, kg/m^3 (ascending).
    pub rho: Vec<f64>,
    /// Lowest and highest speed searched, m/s (the flutter speed of the
    /// open wing scales as 1 / sqrt(rho): about 850 m/s at sea level, well
    /// above 3000 m/s at the lowest densities, which then get NO_FLUTTER).
    pub v_min: f64,
    pub v_max: f64,
    /// Scan steps (geometric) before bisection.
    pub steps: usize,
    /// Relative tolerance of the bisection.
    pub tol: f64,
}

impl Default for FlutterTableOptions {
    fn default() -> Self {
        FlutterTableOptions {
            modes: 10,
            mach: vec![
                0.0, 0.25, 0.5, 0.65, 0.8, 0.875, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.4, 1.6, 2.0,
                2.5, 3.0,
            ],
            // 0.02 to 1.6 kg/m^3 (about 26 km to below sea level), factor 2.
            rho: (0..7).map(|i| 0.025 * 2f64.powi(i)).collect(),
            v_min: 30.0,
            v_max: 3000.0,
            steps: 24,
            tol: 1e-4,
        }
    }
}

/// The tabulated inverse flutter speeds.
#[derive(Clone, Debug, PartialEq)]
pub struct FlutterTable {
    pub theta1: Vec<f64>,
    pub phi: Vec<f64>,
    pub mach: Vec<f64>,
    pub rho: Vec<f64>,
    /// 1 / V_f (s/m), 0 where no flutter up to the range's top; order
    /// theta1 (slowest), phi, Mach, rho (fastest).
    pub inverse_speed: Vec<f64>,
}

/// Linear interpolation weights of `x` on the ascending `grid` (clamped).
pub(crate) fn weights(grid: &[f64], x: f64) -> [(usize, f64); 2] {
    if grid.len() == 1 || x.is_nan() || x <= grid[0] {
        return [(0, 1.0), (0, 0.0)];
    }
    let last = grid.len() - 1;
    if x >= grid[last] {
        return [(last, 1.0), (last, 0.0)];
    }
    let i = grid.partition_point(|&g| g <= x) - 1;
    let s = (x - grid[i]) / (grid[i + 1] - grid[i]);
    [(i, 1.0 - s), (i + 1, s)]
}

impl FlutterTable {
    /// Tabulate the flutter speeds of `db` (built for `wing`) at its grid
    /// points and the densities of `o`, in parallel over grid points (each
    /// entry is a sequential computation, collected in grid order).
    pub fn build(
        wing: &WingStructure,
        db: &Database,
        o: &FlutterTableOptions,
    ) -> Result<FlutterTable, String> {
        let mut cells = Vec::new();
        for i in 0..db.theta1.len() {
            for j in 0..db.phi.len() {
                for &m in &o.mach {
                    cells.push((i, j, m));
                }
            }
        }
        let per_cell: Vec<Vec<f64>> = cells
            .par_iter()
            .map(|&(i, j, mach)| {
                let (theta1, phi) = (db.theta1[i], db.phi[j]);
                let (st, aero) = modal_model(wing, db, theta1, phi, mach, o.modes)?;
                Ok(o.rho
                    .iter()
                    .map(|&rho| {
                        flutter_speed_rational(
                            &st,
                            &aero,
                            db.semichord,
                            rho,
                            o.v_min,
                            o.v_max,
                            o.steps,
                            o.tol,
                        )
                        .map_or(0.0, |v| 1.0 / v)
                    })
                    .collect())
            })
            .collect::<Result<_, String>>()?;
        Ok(FlutterTable {
            theta1: db.theta1.clone(),
            phi: db.phi.clone(),
            mach: o.mach.clone(),
            rho: o.rho.clone(),
            inverse_speed: per_cell.into_iter().flatten().collect(),
        })
    }

    fn at(&self, i: usize, j: usize, m: usize, r: usize) -> f64 {
        self.inverse_speed[((i * self.phi.len() + j) * self.mach.len() + m) * self.rho.len() + r]
    }

    /// u = 1 / V_f at each grid Mach number, interpolated in theta1, phi
    /// and ln(rho).
    pub fn inverse_speeds(&self, theta1: f64, phi: f64, rho: f64) -> Vec<f64> {
        let wt = weights(&self.theta1, theta1);
        let wp = weights(&self.phi, phi);
        let lr: Vec<f64> = self.rho.iter().map(|r| r.ln()).collect();
        let wr = weights(&lr, rho.max(1e-300).ln());
        (0..self.mach.len())
            .map(|m| {
                let mut u = 0.0;
                for &(i, a) in &wt {
                    for &(j, b) in &wp {
                        for &(r, c) in &wr {
                            let w = a * b * c;
                            if w != 0.0 {
                                u += w * self.at(i, j, m, r);
                            }
                        }
                    }
                }
                u
            })
            .collect()
    }

    /// The Mach-matched flutter speed (m/s) at (theta1, phi) (rad), density
    /// `rho` (kg/m^3) and speed of sound `sound_speed` (m/s):
    /// [`NO_FLUTTER`] where the table holds none.
    pub fn flutter_speed(&self, theta1: f64, phi: f64, rho: f64, sound_speed: f64) -> f64 {
        if !(sound_speed > 0.0 && sound_speed.is_finite() && rho > 0.0 && rho.is_finite()) {
            return NO_FLUTTER;
        }
        let u = self.inverse_speeds(theta1, phi, rho);
        let a = sound_speed;
        // f(M) = a M u(M) - 1 rises through 0 at the matched flutter point.
        let f = |m: usize| a * self.mach[m] * u[m] - 1.0;
        if self.mach.is_empty() {
            return NO_FLUTTER;
        }
        if f(0) >= 0.0 {
            // Flutter below the lowest grid Mach number: u held constant.
            return if u[0] > 0.0 { 1.0 / u[0] } else { NO_FLUTTER };
        }
        for m in 0..self.mach.len() - 1 {
            if f(m + 1) >= 0.0 {
                // u linear in M on the segment: a M (u0 + s (M - M0)) = 1.
                let (m0, m1) = (self.mach[m], self.mach[m + 1]);
                let s = (u[m + 1] - u[m]) / (m1 - m0);
                let (qa, qb, qc) = (a * s, a * (u[m] - s * m0), -1.0);
                let mach = if qa.abs() < 1e-14 * qb.abs().max(1e-300) {
                    -qc / qb
                } else {
                    let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
                    // The root inside [m0, m1].
                    let r1 = (-qb + disc) / (2.0 * qa);
                    let r2 = (-qb - disc) / (2.0 * qa);
                    let inside = |r: f64| r >= m0 - 1e-9 && r <= m1 + 1e-9;
                    if inside(r1) {
                        r1
                    } else if inside(r2) {
                        r2
                    } else {
                        m1
                    }
                };
                return a * mach.clamp(m0, m1);
            }
        }
        let last = *u.last().unwrap();
        let v = if last > 0.0 { 1.0 / last } else { NO_FLUTTER };
        if v >= a * self.mach[self.mach.len() - 1] {
            v
        } else {
            NO_FLUTTER
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(u: impl Fn(f64) -> f64) -> FlutterTable {
        let mach = vec![0.0, 0.5, 0.8, 1.2, 2.0];
        FlutterTable {
            theta1: vec![1.0],
            phi: vec![2.0],
            rho: vec![1.0],
            inverse_speed: mach.iter().map(|&m| u(m)).collect(),
            mach,
        }
    }

    #[test]
    fn the_matched_speed_solves_v_equals_vf_at_v_over_a() {
        // V_f(M) = 400 - 50 M (linear in 1/V_f only approximately, so use a
        // table that is linear in u): u(M) = 1 / 400 + M / 4000.
        let t = table(|m| 1.0 / 400.0 + m / 4000.0);
        let a = 340.0;
        let v = t.flutter_speed(1.0, 2.0, 1.0, a);
        let m = v / a;
        assert!((v * (1.0 / 400.0 + m / 4000.0) - 1.0).abs() < 1e-12, "{v}");
        // A table without flutter.
        let none = table(|_| 0.0);
        assert_eq!(none.flutter_speed(1.0, 2.0, 1.0, a), NO_FLUTTER);
        // Flutter only at high Mach: 1 / u(2) = 500 m/s < 2 a = 680 m/s.
        let high = table(|m| if m >= 2.0 { 1.0 / 500.0 } else { 0.0 });
        let v = high.flutter_speed(1.0, 2.0, 1.0, a);
        let m = v / a;
        // u linear between 1.2 (0) and 2 (1/500): V u = 1 at the crossing.
        let u = (m - 1.2) / 0.8 / 500.0;
        assert!((v * u - 1.0).abs() < 1e-9 && m > 1.2 && m < 2.0, "{v}");
        assert_eq!(t.flutter_speed(1.0, 2.0, f64::NAN, a), NO_FLUTTER);
    }
}
