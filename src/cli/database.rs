//! `foldwing database`: build the aerodynamic database (Roger RFA of the
//! GAFs over the grid of configurations and Mach numbers,
//! [`crate::timedomain::database`]) and write it, e.g. into the FMU's
//! resources: `foldwing database --out build/resources/aero.db` (the
//! packager ships build/resources/ in FoldingWing.fmu).

use crate::model::params::Params;
use crate::structure::WingStructure;
use crate::timedomain::database::{Database, DatabaseOptions, FitForm, PointTables, DENSITY_MAX};
use crate::timedomain::minstate::MinStateOptions;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `foldwing database`.
#[derive(Debug, Args)]
pub struct DatabaseArgs {
    /// Parameter preset: table1 (default) or section4.
    #[arg(long, default_value = "table1")]
    pub preset: String,
    /// Output file.
    #[arg(long, short, default_value = "build/resources/aero.db")]
    pub out: PathBuf,
    /// Number of lag roots shared by the grid (default: the database's).
    #[arg(long)]
    pub lags: Option<usize>,
    /// Evaluations of the search for the shared lags (0: the geometric
    /// spread of earlier versions; default: the database's).
    #[arg(long)]
    pub lag_evaluations: Option<usize>,
    /// Lawson (minimax) iterations per element (0: least squares; default:
    /// the database's).
    #[arg(long)]
    pub minimax: Option<usize>,
    /// The reduced frequencies to tabulate and fit, comma separated, the
    /// first 0 (default: the database's).
    #[arg(long, value_delimiter = ',')]
    pub k: Option<Vec<f64>>,
    /// Print the fit error of every grid point.
    #[arg(long)]
    pub report: bool,
    /// Build no flutter boundary table.
    #[arg(long)]
    pub no_flutter_table: bool,
    /// The rational form: roger (the default) or minstate (Karpel's
    /// minimum state).
    #[arg(long, default_value = "roger")]
    pub form: String,
    /// Number of lag states of the minimum-state form (default: the
    /// database's).
    #[arg(long)]
    pub states: Option<usize>,
    /// Cache of the tabulated aerodynamics: read if it matches the
    /// parameters and grid, else computed and written (refitting is then
    /// quick).
    #[arg(long)]
    pub tables: Option<PathBuf>,
}

/// Run `foldwing database`.
pub fn run(a: &DatabaseArgs) -> Result<(), String> {
    let p = Params::preset(&a.preset)
        .ok_or_else(|| format!("unknown preset {:?}: use table1 or section4", a.preset))?;
    let mut o = DatabaseOptions::for_params(&p);
    if let Some(l) = a.lags {
        o.lags = l;
    }
    if let Some(v) = a.lag_evaluations {
        o.lag_evaluations = v;
    }
    if let Some(v) = a.minimax {
        o.minimax = v;
    }
    if let Some(k) = &a.k {
        o.k = k.clone();
    }
    if a.no_flutter_table {
        o.flutter = None;
    }
    match a.form.as_str() {
        "roger" => o.form = FitForm::Roger,
        "minstate" => {
            let mut m = MinStateOptions::default();
            if let Some(s) = a.states {
                m.states = s;
            }
            o.form = FitForm::MinimumState(m);
        }
        other => return Err(format!("unknown form {other:?}: use minstate or roger")),
    }
    let t0 = std::time::Instant::now();
    let log = &mut |m: &str| eprintln!("{m}");
    let db = match &a.tables {
        None => Database::build(&p, &o, log).map_err(|e| e.to_string())?,
        Some(path) => {
            let th = Database::tables_hash(&p, &o);
            let cached = std::fs::read(path)
                .ok()
                .and_then(|b| PointTables::grid_from_bytes(th, &b));
            let tables = match cached {
                Some(t) => {
                    eprintln!("tables from {}", path.display());
                    t
                }
                None => {
                    let t = Database::tables(&p, &o).map_err(|e| e.to_string())?;
                    std::fs::write(path, PointTables::grid_to_bytes(th, &t))
                        .map_err(|e| format!("{}: {e}", path.display()))?;
                    t
                }
            };
            let mut db = Database::fit(&p, &o, &tables, log).map_err(|e| e.to_string())?;
            let wing = WingStructure::new(&p, &o.wing).map_err(|e| e.to_string())?;
            db.add_flutter_table(&wing, &o, log)
                .map_err(|e| e.to_string())?;
            db
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    if a.report {
        println!("theta1_deg,phi_deg,mach,fit_error_percent,output_fit_error_percent");
        for (i, t) in db.theta1.iter().enumerate() {
            for (j, f) in db.phi.iter().enumerate() {
                for (m, mach) in db.mach.iter().enumerate() {
                    let pt = &db.points[db.index(i, j, m)];
                    println!(
                        "{:.2},{:.1},{mach},{:.4},{:.4}",
                        t.to_degrees(),
                        f.to_degrees(),
                        100.0 * pt.fit_error,
                        100.0 * pt.output_fit_error
                    );
                }
            }
        }
    }
    if db.flutter.is_some() {
        let t1 = *db.theta1.last().unwrap_or(&0.0);
        let line: Vec<String> = db
            .phi
            .iter()
            .map(|f| {
                format!(
                    "{:.0}:{:.0}",
                    f.to_degrees(),
                    db.flutter_speed(t1, *f, 1.224, 340.3)
                )
            })
            .collect();
        eprintln!(
            "flutter speed (m/s, Mach matched) at theta1 = {:.1} deg, rho 1.224, a 340.3, by phi (deg): {}",
            t1.to_degrees(),
            line.join(" ")
        );
    }
    // What the out-of-plane model checks at initialization
    // (`Database::apparent_mass_density`), told here so that a database's
    // margin is seen when it is built.
    let mass = WingStructure::new(&p, &o.wing)
        .map_err(|e| e.to_string())?
        .mass()
        .clone();
    match db.apparent_mass_density(&mass)? {
        (limit, Some((t, f, mach))) => eprintln!(
            "apparent mass: Mbar = M - rho b^2/2 A2 positive definite up to rho = {limit:.2} kg/m^3 (the FMU takes up to {DENSITY_MAX}), bounded at theta1 = {:.1} deg, phi = {:.1} deg, Mach {mach}",
            t.to_degrees(),
            f.to_degrees()
        ),
        (_, None) => eprintln!("apparent mass: no grid point's A2 takes mass away"),
    }
    db.write(&a.out).map_err(|e| e.to_string())?;
    eprintln!(
        "wrote {} ({} bytes, hash {:016x}, {} grid points, worst fit error {:.3} % of the \
         element's largest magnitude over k <= {}) in {seconds:.1} s",
        a.out.display(),
        db.to_bytes().len(),
        db.hash,
        db.points.len(),
        100.0 * db.worst_fit_error(),
        db.k.last().copied().unwrap_or(0.0)
    );
    Ok(())
}
