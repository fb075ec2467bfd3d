//! Where a database's fit misses the issue's 1 % (max over the fitted k of
//! |fit - table| / max_k |table|, per element of Q_hh), and why.
//!
//! ```sh
//! cargo run --release -- database --tables /tmp/t.bin --out /tmp/aero.db
//! cargo run --release --example rfa_diagnose -- summary /tmp/aero.db /tmp/t.bin
//! cargo run --release --example rfa_diagnose -- dense /tmp/aero.db I J M
//! cargo run --release --example rfa_diagnose -- flutter /tmp/aero.db MACH
//! cargo run --release --example rfa_diagnose -- range MACH LAGS PHI_DEG,..
//! ```
//!
//! - `summary`: per Mach number, the worst error, how many grid points are
//!   within 1 %, and how the elements above 1 % spread over the elements'
//!   sizes (an element's largest magnitude over the matrix's largest) and
//!   over the k of their largest deviation. TABLES are the tables of the
//!   database's grid (`--tables` of `foldwing database`, default
//!   parameters).
//! - `dense`: grid point (I theta1, J phi, M Mach) tabulated again at k =
//!   0, 0.005, .., k_max: the error at the database's k and over the dense
//!   k (whether the fit holds between the tabulated k), and the worst
//!   element's curve.
//! - `flutter`: at the lock angle and every phi of the grid, the lowest
//!   instability speed of the flutter table's model (10 normal modes, Mach
//!   fixed, rho 1.224 kg/m^3) and the eigenvalue that crosses there with
//!   its reduced frequency k = omega b / V (a k far above the fitted range
//!   points at the fit outside it, not at flutter).
//! - `range`: what LAGS lags fitted to a few points alone (the lock angle,
//!   the given phi, MACH) reach over k <= 0.05 .. 0.5 on a dense k grid: a
//!   bound on what lags shared by a grid can do.

use foldingwing::model::params::Params;
use foldingwing::structure::WingStructure;
use foldingwing::timedomain::database::{
    point_tables, shape_hash, Database, DatabaseOptions, PointTables,
};
use foldingwing::timedomain::flutter_table::{
    flutter_speed_rational, modal_model, FlutterTableOptions,
};
use foldingwing::timedomain::rfa::{fit_error, fit_roger_minimax, geometric_lags, optimize_lags};
use foldingwing::timedomain::statespace::{assemble_rational, bounded_eigenvalues};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::path::Path;

/// Per element: (error, i, j, size relative to the matrix's largest, index
/// of the k of the largest deviation).
fn element_errors(
    table: &[DMatrix<Complex64>],
    fitted: &[DMatrix<Complex64>],
) -> Vec<(f64, usize, usize, f64, usize)> {
    let (n, m) = table[0].shape();
    let overall = table
        .iter()
        .flat_map(|q| q.iter().map(|z| z.norm()))
        .fold(0.0, f64::max);
    let mut out = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let largest = table.iter().map(|q| q[(i, j)].norm()).fold(0.0, f64::max);
            if largest <= 1e-12 * overall {
                continue;
            }
            let (at, dev) = table
                .iter()
                .zip(fitted)
                .map(|(q, f)| (q[(i, j)] - f[(i, j)]).norm())
                .enumerate()
                .fold((0, 0.0), |a, (k, d)| if d > a.1 { (k, d) } else { a });
            out.push((dev / largest, i, j, largest / overall, at));
        }
    }
    out
}

fn usage() -> String {
    "usage: rfa_diagnose summary AERO_DB TABLES | dense AERO_DB I J M | flutter AERO_DB MACH \
     | range MACH LAGS PHI_DEG,.."
        .into()
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize| args.get(i).ok_or_else(usage);
    let num = |i: usize| -> Result<f64, String> { arg(i)?.parse().map_err(|_| usage()) };
    let p = Params::preset("table1").ok_or("no preset")?;
    if arg(1)? == "range" {
        let phis = arg(4)?
            .split(',')
            .map(|v| v.parse::<f64>().map(f64::to_radians))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| usage())?;
        return range(&p, num(2)?, num(3)? as usize, &phis);
    }
    let db = Database::read(Path::new(arg(2)?)).map_err(|e| e.to_string())?;
    let o = DatabaseOptions {
        k: db.k.clone(),
        theta1: db.theta1.clone(),
        phi: db.phi.clone(),
        mach: db.mach.clone(),
        ..DatabaseOptions::for_params(&p)
    };
    let default = DatabaseOptions::for_params(&p);
    println!(
        "{} lag states, lags {:.4?}, k = {:?}; {} the default database of this build",
        db.lag_states(),
        db.lags,
        db.k,
        if db.hash == shape_hash(&p, &default) {
            "is"
        } else {
            "is not"
        }
    );
    match arg(1)?.as_str() {
        "flutter" => flutter(&db, &p, &o, num(3)?),
        "dense" => dense(
            &db,
            &p,
            &o,
            num(3)? as usize,
            num(4)? as usize,
            num(5)? as usize,
        ),
        "summary" => {
            let bytes = std::fs::read(arg(3)?).map_err(|e| format!("{}: {e}", arg(3).unwrap()))?;
            let tables = PointTables::grid_from_bytes(Database::tables_hash(&p, &o), &bytes)
                .ok_or("the tables are not those of the database's grid")?;
            summary(&db, &tables);
            Ok(())
        }
        _ => Err(usage()),
    }
}

/// Grid point (i, j, m) tabulated at k = 0, 0.005, .., k_max: the fit error
/// at the database's k (all on that grid) and over the dense k, and the
/// worst element over the dense k.
fn dense(
    db: &Database,
    p: &Params,
    o: &DatabaseOptions,
    i: usize,
    j: usize,
    m: usize,
) -> Result<(), String> {
    let aero = db.rational_at(i, j, m);
    let k_max = db.k.last().copied().unwrap_or(0.0);
    let dk: Vec<f64> = (0..=(k_max / 0.005).round() as usize)
        .map(|s| s as f64 * 0.005)
        .collect();
    let wing = WingStructure::new(p, &o.wing).map_err(|e| e.to_string())?;
    let od = DatabaseOptions {
        k: dk.clone(),
        ..o.clone()
    };
    let table = point_tables(&wing, o.theta1[i], o.phi[j], o.mach[m], &od)
        .map_err(|e| e.to_string())?
        .q;
    let fitted: Vec<_> = dk.iter().map(|&k| aero.eval(k)).collect();
    let at_db: Vec<usize> =
        db.k.iter()
            .filter_map(|k| dk.iter().position(|d| (d - k).abs() < 1e-9))
            .collect();
    let pick = |v: &[DMatrix<Complex64>]| -> Vec<DMatrix<Complex64>> {
        at_db.iter().map(|&s| v[s].clone()).collect()
    };
    let worst = |e: &[(f64, usize, usize, f64, usize)]| e.iter().map(|x| x.0).fold(0.0, f64::max);
    let on_db = element_errors(&pick(&table), &pick(&fitted));
    let mut on_dense = element_errors(&table, &fitted);
    on_dense.sort_by(|a, b| b.0.total_cmp(&a.0));
    let (e, a, b, size, _) = on_dense[0];
    println!(
        "theta1 {:.1} deg, phi {:.0} deg, Mach {}: fit error {:.3} % at the database's {} k \
         ({} of them on the dense grid), {:.3} % over the {} dense k; worst element there ({a}, {b}), \
         size {size:.2e} of the matrix's largest",
        o.theta1[i].to_degrees(),
        o.phi[j].to_degrees(),
        o.mach[m],
        100.0 * worst(&on_db),
        db.k.len(),
        at_db.len(),
        100.0 * e,
        dk.len()
    );
    let largest = table.iter().map(|q| q[(a, b)].norm()).fold(0.0, f64::max);
    println!("k,table_re,table_im,fit_re,fit_im,deviation_percent");
    for ((&k, q), f) in dk.iter().zip(&table).zip(&fitted) {
        println!(
            "{k:.3},{:.5e},{:.5e},{:.5e},{:.5e},{:.3}",
            q[(a, b)].re,
            q[(a, b)].im,
            f[(a, b)].re,
            f[(a, b)].im,
            100.0 * (q[(a, b)] - f[(a, b)]).norm() / largest
        );
    }
    Ok(())
}

/// What lags fitted to a few points alone can reach: the points (lock
/// angle, `phis`, `mach`) tabulated at k = 0, 0.005, .., 0.5; for each
/// range k <= k_fit, `lags` lags searched for those points alone
/// ([`optimize_lags`], within [k_fit / 20, k_fit]) and the worst error
/// over the dense k of the range, least squares and minimax (10 Lawson
/// rounds).
fn range(p: &Params, mach: f64, lags: usize, phis: &[f64]) -> Result<(), String> {
    let o = DatabaseOptions::for_params(p);
    let wing = WingStructure::new(p, &o.wing).map_err(|e| e.to_string())?;
    let dk: Vec<f64> = (0..=100).map(|i| i as f64 * 0.005).collect();
    let od = DatabaseOptions {
        k: dk.clone(),
        ..o.clone()
    };
    let theta1 = *o.theta1.last().ok_or("empty grid")?;
    let tables = phis
        .iter()
        .map(|&f| point_tables(&wing, theta1, f, mach, &od).map(|t| t.q))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    println!("k_fit,lags,least_squares_percent,minimax_percent,roots");
    for k_fit in [0.05, 0.1, 0.15, 0.2, 0.3, 0.5] {
        let n = dk.iter().filter(|&&k| k <= k_fit + 1e-9).count();
        let ks = &dk[..n];
        let sub: Vec<&[DMatrix<Complex64>]> = tables.iter().map(|t| &t[..n]).collect();
        let start = geometric_lags(0.2 * k_fit, k_fit, lags);
        let (roots, e) = optimize_lags(
            ks,
            std::slice::from_ref(&sub),
            &start,
            (0.05 * k_fit, k_fit),
            150,
        )
        .map_err(|e| e.to_string())?;
        let mut mm: f64 = 0.0;
        for t in &sub {
            let f = fit_roger_minimax(ks, t, &roots, 10).map_err(|e| e.to_string())?;
            mm = mm.max(fit_error(&f, ks, t));
        }
        println!(
            "{k_fit},{lags},{:.3},{:.3},{roots:.4?}",
            100.0 * e[0],
            100.0 * mm
        );
    }
    Ok(())
}

/// Per Mach number: the worst error, the points within 1 %, and where the
/// elements above 1 % are (see the module docs).
fn summary(db: &Database, tables: &[PointTables]) {
    let sizes = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1];
    for (m, mach) in db.mach.iter().enumerate() {
        let mut worst: f64 = 0.0;
        let mut within = 0;
        let mut count = 0;
        let mut by_size = vec![0usize; sizes.len() + 1];
        let mut by_k = vec![0usize; db.k.len()];
        let mut worst_large: f64 = 0.0;
        for i in 0..db.theta1.len() {
            for j in 0..db.phi.len() {
                let at = db.index(i, j, m);
                let aero = db.rational_at(i, j, m);
                let fitted: Vec<_> = db.k.iter().map(|&k| aero.eval(k)).collect();
                let errs = element_errors(&tables[at].q, &fitted);
                let e = errs.iter().map(|x| x.0).fold(0.0, f64::max);
                worst = worst.max(e);
                count += 1;
                if e <= 0.01 {
                    within += 1;
                }
                for x in errs.iter().filter(|x| x.0 > 0.01) {
                    by_size[sizes.iter().take_while(|&&s| x.3 >= s).count()] += 1;
                    by_k[x.4] += 1;
                }
                for x in errs.iter().filter(|x| x.3 >= 1e-2) {
                    worst_large = worst_large.max(x.0);
                }
            }
        }
        println!(
            "Mach {mach}: worst {:.3} %, {within} of {count} points within 1 %; \
             elements above 1 % by size (< 1e-6, [1e-6, 1e-5), .., >= 0.1 of the largest): \
             {by_size:?}; by the k of their largest deviation: {by_k:?}; worst of the \
             elements >= 1e-2 of the largest: {:.3} %",
            100.0 * worst,
            100.0 * worst_large
        );
    }
}

/// The lowest instability at the lock angle per phi (see the module docs).
fn flutter(db: &Database, p: &Params, o: &DatabaseOptions, mach: f64) -> Result<(), String> {
    let fo = FlutterTableOptions::default();
    let wing = WingStructure::new(p, &o.wing).map_err(|e| e.to_string())?;
    let theta1 = *db.theta1.last().ok_or("empty grid")?;
    let rho = 1.224;
    println!("phi_deg,speed_m_s,growth_1_s,omega_rad_s,k");
    for &phi in &db.phi {
        let (st, aero) = modal_model(&wing, db, theta1, phi, mach, fo.modes)?;
        let v = flutter_speed_rational(
            &st,
            &aero,
            db.semichord,
            rho,
            fo.v_min,
            fo.v_max,
            fo.steps,
            fo.tol,
        );
        match v {
            None => println!("{:.0},none,,,", phi.to_degrees()),
            Some(v) => {
                // The eigenvalue with the largest real part just above.
                // Balanced, then Schur (as the table's largest_real_part).
                let a = assemble_rational(&st, &aero, db.semichord, v * (1.0 + 1e-3), rho).a;
                let ev = bounded_eigenvalues(a, 10).ok_or("no Schur form")?;
                let z = ev
                    .iter()
                    .copied()
                    .fold(Complex64::new(f64::NEG_INFINITY, 0.0), |a, z| {
                        if z.re > a.re {
                            z
                        } else {
                            a
                        }
                    });
                println!(
                    "{:.0},{v:.1},{:.3e},{:.1},{:.3}",
                    phi.to_degrees(),
                    z.re,
                    z.im.abs(),
                    z.im.abs() * db.semichord / v
                );
            }
        }
    }
    Ok(())
}
