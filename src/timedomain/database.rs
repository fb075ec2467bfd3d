//! The aerodynamic database: Roger approximations of the generalized
//! aerodynamic forces of the fixed structural coordinates
//! ([`crate::structure`], 31 by default) over a rectangular grid of
//! configurations (theta1, phi) and Mach numbers, with lag roots shared by
//! the whole grid so that the coefficients interpolate (MODEL.md section 3).
//!
//! Default grid (see [`DatabaseOptions::for_params`]): theta1 in {60, 90,
//! 119.5 (the lock)} deg (below 60 deg the 60 deg coefficients are used:
//! clamped), phi every 15 deg from 0 to 180, Mach 0, 0.5, 0.8,
//! 0.95 (doublet lattice) and 1.2, 2.0, 3.0 (piston theory), k from 0 to
//! 0.5 (9 values, b = half the inner chord: 0.5 is 950 Hz at 300 m/s),
//! 6 lags spread geometrically ([`fit_roger_grid`]): worst fit error
//! 8.2 / 4.5 / 40 / 49 % at Mach 0 / 0.5 / 0.8 / 0.95. The searched fit
//! (8 lags over [`SEARCHED_K`], [`optimize_lags`] with neighbours at least
//! [`LAG_RATIO_MIN`] apart, a minimax refinement per element) gives 1.13 /
//! 0.53 / 5.99 / 38.0 % but is not the default: 310 states instead of
//! 248, and the FMU's modal step does not engage on it
//! (docs/timedomain.md, which also says why Mach 0.95 does not fit; its
//! non-finite state in a hardening test was an apparent mass that made
//! Mbar indefinite, now fitted again: [`bounded_roger_point`]). Linear interpolation in the fold angle costs 5 % on the flutter
//! speed midway at 30 deg spacing, 1.7 % at 15 deg, 0.8 % at 10 deg
//! (docs/timedomain.md): hence 15 deg. Between Mach 0.95 and
//! 1.2 the coefficients are interpolated linearly in Mach: the same bridge
//! as [`crate::aero::gaf::Regime::TransonicBlend`] (an engineering
//! approximation). Piston-theory points are fitted with A0 and A1 only
//! (Q is exactly A0 + A1 p there): their lag coefficients are zero, the lag
//! states stay.
//!
//! Every grid point holds, in the general rational form of
//! [`RationalAero`] with R and E shared by the grid (for Roger's form
//! R = diag(-β_l I), E = [I; I; ..]):
//!
//! - Q_hh: A0, A1, A2 and D ([`Database::rational`]);
//! - the output rows [`OUTPUTS`] (aerodynamic lift and the moments about the
//!   root pin O1 about x_B and y_B, per coordinate): their own A0, A1, A2
//!   and D, on the same lag states ([`Database::extras`]);
//! - the steady forces per unit incidence alpha (uniform w / V = alpha on
//!   every box: the flow turned to come from -z_B, lift along +z_B): the n
//!   generalized forces and the 3 outputs ([`AeroExtras`]; steady only).
//!
//! All are interpolated with the same weights.
//!
//! The build runs the grid points in parallel with rayon; the results are
//! collected in grid order and every fit is a sequential computation, so
//! the database is the same bit for bit whatever the thread count.
//!
//! File format (little endian), version [`FORMAT_VERSION`]:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FWAERODB` |
//! | 4 | format version (u32) |
//! | 8 | hash of the parameters and options that shape it ([`shape_hash`]) |
//! | 8 | payload length (u64) |
//! | 8 | FNV-1a 64 checksum of the payload |
//! | .. | payload: counts and f64 arrays, see [`Database::to_bytes`] |
//!
//! Version 3 added the flutter table (densities and inverse flutter
//! speeds after the grid points); version 2 (outputs and incidence, the
//! general form's R and E) replaced version 1 (Roger coefficients of Q_hh
//! only).

use super::flutter_table::{FlutterTable, FlutterTableOptions, NO_FLUTTER};
use super::minstate::{self, MinStateOptions, SharedLags};
use super::rational::RationalAero;
use super::rfa::{
    fit_roger, fit_roger_grid, fit_roger_minimax_given, geometric_lags, optimize_lags, RfaError,
    RogerFit, LAG_RATIO_MIN,
};
use crate::aero::gaf::{self, AeroOptions};
use crate::aero::{Mesh, MeshOptions};
use crate::flutter::wing::modes_at_boxes;
use crate::model::params::Params;
use crate::structure::{NormalModes, WingOptions, WingStructure};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use rayon::prelude::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

/// The 17 reduced frequencies of the searched 8-lag fit
/// (docs/timedomain.md, "Fit error").
pub const SEARCHED_K: [f64; 17] = [
    0.0, 0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45,
    0.5,
];

/// The densest air the FMU takes (the `rho` input's maximum), kg/m^3:
/// every database must keep Mbar = M - rho b^2 / 2 A2 positive definite
/// up to it ([`Database::apparent_mass_density`]).
pub const DENSITY_MAX: f64 = 10.0;

/// Version of the binary format; bump it when the layout or the meaning of
/// the content changes.
pub const FORMAT_VERSION: u32 = 3;
const MAGIC: &[u8; 8] = b"FWAERODB";
/// File name of the database in the FMU's resources.
pub const FILE_NAME: &str = "aero.db";

/// The grid and the methods of a database.
#[derive(Clone, Debug, PartialEq)]
pub struct DatabaseOptions {
    /// Inner wing angles of the grid, rad (ascending).
    pub theta1: Vec<f64>,
    /// Fold angles of the grid, rad (ascending).
    pub phi: Vec<f64>,
    /// Mach numbers (ascending).
    pub mach: Vec<f64>,
    /// Reduced frequencies (ascending, the first 0).
    pub k: Vec<f64>,
    /// Number of lag roots shared by the grid (Roger's form).
    pub lags: usize,
    /// Evaluations of the Nelder-Mead search of the shared lags
    /// ([`optimize_lags`]); 0: the older search of a geometric spread's two
    /// ends ([`fit_roger_grid`]).
    pub lag_evaluations: usize,
    /// Lawson iterations per element refining each grid point's least
    /// squares towards the minimax fit ([`fit_roger_minimax`]); 0: least
    /// squares.
    pub minimax: usize,
    /// The form of the fit.
    pub form: FitForm,
    /// The flutter boundary table built with the database (None: none).
    pub flutter: Option<FlutterTableOptions>,
    /// Aerodynamic mesh.
    pub mesh: MeshOptions,
    /// Structural discretisation (gives the coordinates).
    pub wing: WingOptions,
}

impl DatabaseOptions {
    /// The default grid for the lock angle of `p`.
    pub fn for_params(p: &Params) -> Self {
        let deg = std::f64::consts::PI / 180.0;
        DatabaseOptions {
            theta1: vec![60.0 * deg, 90.0 * deg, p.lock_theta1],
            phi: (0..=12).map(|i| 15.0 * i as f64 * deg).collect(),
            mach: vec![0.0, 0.5, 0.8, 0.95, 1.2, 2.0, 3.0],
            // The 6-lag fit of earlier versions: the 8-lag searched fit
            // (`--lags 8 --lag-evaluations 300 --minimax 10 --k` with
            // SEARCHED_K) fits much better, but it has 310 states instead
            // of 248 and the FMU's modal step does not engage on it
            // (docs/timedomain.md, "Fit error"). (Its non-finite state in
            // tests/threads.rs was an indefinite Mbar, now refitted:
            // `bounded_roger_point`.)
            k: vec![0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5],
            lags: 6,
            lag_evaluations: 0,
            minimax: 0,
            form: FitForm::Roger,
            flutter: Some(FlutterTableOptions::default()),
            mesh: MeshOptions::default(),
            wing: WingOptions::default(),
        }
    }
}

/// Which rational form the database holds.
#[derive(Clone, Debug, PartialEq)]
pub enum FitForm {
    /// Roger's form with [`DatabaseOptions::lags`] lags shared by the grid
    /// (N_L = lags x n).
    Roger,
    /// Karpel's minimum state, R and E shared by the grid
    /// ([`super::minstate`]).
    MinimumState(MinStateOptions),
}

/// What went wrong with a database, and what to do.
#[derive(Debug)]
pub enum DatabaseError {
    /// The file is not there.
    Missing(PathBuf),
    /// The file is not a database of this version, or is damaged.
    Corrupted { path: Option<PathBuf>, why: String },
    /// Building failed.
    Build(String),
    /// Reading or writing failed.
    Io(PathBuf, std::io::Error),
}

impl std::fmt::Display for DatabaseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DatabaseError::Missing(p) => write!(
                f,
                "aerodynamic database {} is missing: package the FMU with scripts/deploy.sh \
                 (it runs `foldwing database --out build/resources/aero.db` before packaging)",
                p.display()
            ),
            DatabaseError::Corrupted { path, why } => write!(
                f,
                "aerodynamic database {} is unusable ({why}): rebuild it with `foldwing database`",
                path.as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_else(|| "(bytes)".into())
            ),
            DatabaseError::Build(s) => write!(f, "building the aerodynamic database failed: {s}"),
            DatabaseError::Io(p, e) => write!(f, "{}: {e}", p.display()),
        }
    }
}

impl std::error::Error for DatabaseError {}

impl From<RfaError> for DatabaseError {
    fn from(e: RfaError) -> Self {
        DatabaseError::Build(e.to_string())
    }
}

/// One grid point in the general rational form of [`RationalAero`]
/// (the roots R and the matrix E are the database's): Q_hh and the output
/// rows ([`OUTPUTS`]), and the steady incidence column.
#[derive(Clone, Debug, PartialEq)]
pub struct GridPoint {
    /// A0, A1, A2 of Q_hh (n x n).
    pub a: [DMatrix<f64>; 3],
    /// D of Q_hh (n x N_L).
    pub d: DMatrix<f64>,
    /// A0, A1, A2 of the output rows (3 x n).
    pub out_a: [DMatrix<f64>; 3],
    /// D of the output rows (3 x N_L).
    pub out_d: DMatrix<f64>,
    /// Steady generalized forces per unit incidence (n).
    pub incidence: DVector<f64>,
    /// Steady outputs per unit incidence (3).
    pub out_incidence: DVector<f64>,
    /// Q_hh's worst element's largest deviation over the k table divided
    /// by that element's largest magnitude ([`rational_fit_error`]).
    pub fit_error: f64,
    /// The same for the output rows.
    pub output_fit_error: f64,
}

impl GridPoint {
    fn zeros(n: usize, nl: usize) -> Self {
        let z = |r: usize, c: usize| DMatrix::zeros(r, c);
        let no = OUTPUTS.len();
        GridPoint {
            a: [z(n, n), z(n, n), z(n, n)],
            d: z(n, nl),
            out_a: [z(no, n), z(no, n), z(no, n)],
            out_d: z(no, nl),
            incidence: DVector::zeros(n),
            out_incidence: DVector::zeros(no),
            fit_error: 0.0,
            output_fit_error: 0.0,
        }
    }

    /// self += w x (the matrices, not the errors).
    fn add_scaled(&mut self, x: &GridPoint, w: f64) {
        self.combine(x, w, |s, v| *s += v);
    }

    /// self = 0 + w x: the bits of [`Self::clear`] then
    /// [`Self::add_scaled`] (`0 + y` is `y + 0`, -0 made +0 alike), in one
    /// pass; the errors zeroed.
    fn set_scaled(&mut self, x: &GridPoint, w: f64) {
        self.combine(x, w, |s, v| *s = v + 0.0);
        self.fit_error = 0.0;
        self.output_fit_error = 0.0;
    }

    /// `op(s, v * w)` element by element over the matrices and vectors,
    /// without a temporary (the same operations, the same bits).
    fn combine(&mut self, x: &GridPoint, w: f64, op: impl Fn(&mut f64, f64) + Copy) {
        fn each(a: &mut [f64], b: &[f64], w: f64, op: impl Fn(&mut f64, f64)) {
            for (s, v) in a.iter_mut().zip(b) {
                op(s, v * w);
            }
        }
        for c in 0..3 {
            each(self.a[c].as_mut_slice(), x.a[c].as_slice(), w, op);
            each(self.out_a[c].as_mut_slice(), x.out_a[c].as_slice(), w, op);
        }
        each(self.d.as_mut_slice(), x.d.as_slice(), w, op);
        each(self.out_d.as_mut_slice(), x.out_d.as_slice(), w, op);
        each(self.incidence.as_mut_slice(), x.incidence.as_slice(), w, op);
        each(
            self.out_incidence.as_mut_slice(),
            x.out_incidence.as_slice(),
            w,
            op,
        );
    }

    /// Whether `self` has the shapes of a point with `n` coordinates and
    /// `nl` lag states.
    fn has_shape(&self, n: usize, nl: usize) -> bool {
        let no = OUTPUTS.len();
        self.a.iter().all(|m| m.shape() == (n, n))
            && self.d.shape() == (n, nl)
            && self.out_a.iter().all(|m| m.shape() == (no, n))
            && self.out_d.shape() == (no, nl)
            && self.incidence.len() == n
            && self.out_incidence.len() == no
    }

    /// Set to zero (the matrices and the errors), keeping the storage.
    fn clear(&mut self) {
        for c in 0..3 {
            self.a[c].fill(0.0);
            self.out_a[c].fill(0.0);
        }
        self.d.fill(0.0);
        self.out_d.fill(0.0);
        self.incidence.fill(0.0);
        self.out_incidence.fill(0.0);
        self.fit_error = 0.0;
        self.output_fit_error = 0.0;
    }
}

/// What the FMU needs beside Q_hh at one (theta1, phi, Mach)
/// ([`Database::extras`]). With the dynamic pressure q_d, p = s b / V and
/// the lag states x_L of [`Database::rational`] (the same R and E), the
/// aerodynamic outputs are
///
///   y = q_d [A0 q + (b/V) A1 q' + (b/V)^2 A2 q'' + D x_L + y_alpha alpha]
///
/// in the order of [`OUTPUTS`] (lift N, moments about O1 in frame B N m),
/// and the generalized forces gain `q_d f_alpha alpha`. The incidence
/// terms are steady (quasi-steady in the time domain): the missile's angle
/// of attack changes slowly against the wing's modes, and its lag would
/// need alpha's rate.
#[derive(Clone, Debug, PartialEq)]
pub struct AeroExtras {
    /// Steady generalized forces per unit incidence alpha (uniform
    /// w / V = alpha on every box), n (per rad, times q_d: N or N m).
    pub f_alpha: DVector<f64>,
    /// A0 of the output rows (3 x n).
    pub a0: DMatrix<f64>,
    /// A1 of the output rows (3 x n).
    pub a1: DMatrix<f64>,
    /// A2 of the output rows (3 x n).
    pub a2: DMatrix<f64>,
    /// D of the output rows (3 x N_L), on the lag states of Q_hh.
    pub d: DMatrix<f64>,
    /// Steady outputs per unit incidence (3).
    pub y_alpha: DVector<f64>,
}

/// The database.
#[derive(Clone, Debug, PartialEq)]
pub struct Database {
    /// Hash of what shaped it ([`shape_hash`]).
    pub hash: u64,
    /// Number of structural coordinates.
    pub n: usize,
    /// Reference semichord b, m (k = omega b / V).
    pub semichord: f64,
    pub theta1: Vec<f64>,
    pub phi: Vec<f64>,
    pub mach: Vec<f64>,
    /// The k table that was fitted.
    pub k: Vec<f64>,
    /// Roger's lag roots β_l (reduced) if the fit is Roger's (D holds
    /// A3, A4, .. side by side), empty for the minimum-state form.
    pub lags: Vec<f64>,
    /// The diagonal of R (reduced roots, < 0), N_L, shared by the grid.
    pub roots: Vec<f64>,
    /// E (N_L x n), shared by the grid.
    pub e: DMatrix<f64>,
    /// Points in the order theta1 (slowest), phi, Mach (fastest).
    pub points: Vec<GridPoint>,
    /// The flutter boundary ([`Database::flutter_speed`]).
    pub flutter: Option<FlutterTable>,
}

/// FNV-1a 64.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Hash of everything that shapes a database: the geometry, material and
/// stiffness parameters (also those that only the flutter boundary and the
/// structural matrices use, so that a database is never paired with other
/// structural parameters), the grid, the mesh and the structural options.
pub fn shape_hash(p: &Params, o: &DatabaseOptions) -> u64 {
    let mut b = Vec::new();
    let mut put = |v: f64| b.extend_from_slice(&v.to_bits().to_le_bytes());
    for v in [
        p.inner_span,
        p.inner_chord,
        p.outer_span,
        p.outer_chord,
        p.thickness,
        p.density,
        p.youngs_modulus,
        p.poisson_ratio,
        p.torsion_k,
        p.flap_k,
        p.flap_eta,
        p.fold_pin_k,
        p.pin_footprint,
        p.damping,
    ] {
        put(v);
    }
    for list in [&o.theta1, &o.phi, &o.mach, &o.k] {
        put(list.len() as f64);
        for &v in list.iter() {
            put(v);
        }
    }
    match &o.form {
        FitForm::Roger => put(-1.0),
        FitForm::MinimumState(m) => {
            for v in [m.states, m.iterations, m.final_iterations] {
                put(v as f64);
            }
        }
    }
    match &o.flutter {
        None => put(-1.0),
        Some(f) => {
            for v in [f.modes as f64, f.v_min, f.v_max, f.steps as f64, f.tol] {
                put(v);
            }
            for &m in &f.mach {
                put(m);
            }
            for &r in &f.rho {
                put(r);
            }
        }
    }
    // (Hashed only when set, so that the tables' hash, which zeroes them,
    // is that of the versions before them.)
    if o.lag_evaluations != 0 || o.minimax != 0 {
        put(o.lag_evaluations as f64);
        put(o.minimax as f64);
        // The search's revision: since c183f48 the searched lags are kept
        // LAG_RATIO_MIN apart and the search restarts once, so that a
        // cached database of the earlier search is not taken for this one;
        // since revision 3 a point whose A2 would leave Mbar indefinite
        // below DENSITY_MAX is refitted (`Database::fit`): the searched
        // 8 lags had such a point, which an older cached file still holds.
        // (An older plain fit with such a point keeps its hash: the
        // out-of-plane model refuses it, and its message says to delete
        // the cached copy.)
        put(LAG_RATIO_MIN);
        put(3.0);
    }
    for v in [
        o.lags as f64,
        o.mesh.strips as f64,
        o.mesh.chordwise as f64,
        o.wing.degree_span as f64,
        o.wing.degree_chord as f64,
        o.wing.component_modes as f64,
        o.wing.flap_deflection,
        FORMAT_VERSION as f64,
    ] {
        put(v);
    }
    fnv1a(&b)
}

/// Q(k) of the fixed coordinates at one configuration and Mach number
/// (with the mesh's reference semichord b, m).
pub fn gaf_of_coordinates(
    wing: &WingStructure,
    theta1: f64,
    phi: f64,
    mach: f64,
    o: &DatabaseOptions,
) -> Result<(f64, Vec<DMatrix<Complex64>>), DatabaseError> {
    let t = point_tables(wing, theta1, phi, mach, o)?;
    Ok((t.semichord, t.q))
}

/// Everything the database tabulates at one grid point.
#[derive(Clone, Debug)]
pub struct PointTables {
    /// Reference semichord b, m.
    pub semichord: f64,
    /// Q_hh(k), n x n, at the k of the options.
    pub q: Vec<DMatrix<Complex64>>,
    /// The output rows ([`OUTPUTS`]) per coordinate, 3 x n, at each k.
    pub outputs: Vec<DMatrix<Complex64>>,
    /// Steady forces per unit incidence (uniform w / V = alpha): the n
    /// generalized forces, then the 3 outputs.
    pub incidence: Vec<f64>,
}

impl PointTables {
    /// The raw tables of a grid as bytes (a cache for refitting: the
    /// aerodynamics is the slow part of a build), tagged with `hash`.
    pub fn grid_to_bytes(hash: u64, grid: &[PointTables]) -> Vec<u8> {
        let mut b = Vec::new();
        let mut put = |v: f64| b.extend_from_slice(&v.to_le_bytes());
        put(f64::from_bits(hash));
        put(grid.len() as f64);
        for t in grid {
            put(t.semichord);
            put(t.q.len() as f64);
            put(t.q[0].nrows() as f64);
            for m in t.q.iter().chain(&t.outputs) {
                for z in m.iter() {
                    put(z.re);
                    put(z.im);
                }
            }
            put(t.incidence.len() as f64);
            for &v in &t.incidence {
                put(v);
            }
        }
        b
    }

    /// Read [`PointTables::grid_to_bytes`]; None if the hash differs or the
    /// bytes are not such a cache.
    pub fn grid_from_bytes(hash: u64, bytes: &[u8]) -> Option<Vec<PointTables>> {
        let mut at = 0;
        let mut get = || -> Option<f64> {
            let v = f64::from_le_bytes(bytes.get(at..at + 8)?.try_into().ok()?);
            at += 8;
            Some(v)
        };
        if get()?.to_bits() != hash {
            return None;
        }
        let count = get()? as usize;
        let mut grid = Vec::with_capacity(count.min(1 << 16));
        for _ in 0..count {
            let semichord = get()?;
            let nk = get()? as usize;
            let n = get()? as usize;
            let mut mat = |r: usize| -> Option<DMatrix<Complex64>> {
                let mut v = Vec::with_capacity(r * n);
                for _ in 0..r * n {
                    let re = get()?;
                    v.push(Complex64::new(re, get()?));
                }
                Some(DMatrix::from_vec(r, n, v))
            };
            let q = (0..nk).map(|_| mat(n)).collect::<Option<Vec<_>>>()?;
            let outputs = (0..nk)
                .map(|_| mat(OUTPUTS.len()))
                .collect::<Option<Vec<_>>>()?;
            let ni = get()? as usize;
            let incidence = (0..ni).map(|_| get()).collect::<Option<Vec<_>>>()?;
            grid.push(PointTables {
                semichord,
                q,
                outputs,
                incidence,
            });
        }
        Some(grid)
    }
}

/// The output rows of the database, in this order: the aerodynamic lift
/// (total normal force on both plates along +z_B, N per unit dynamic
/// pressure: m^2), and the aerodynamic moments about the root pin O1
/// about +x_B and +y_B (m^3): with a box's load point at (x_B, y_B) and
/// normal force F along +z_B, `M_x = y_B F` and `M_y = -x_B F`. The
/// normal forces have no moment about z_B.
pub const OUTPUTS: [&str; 3] = ["lift", "moment_x", "moment_y"];

/// Q_hh, the output rows and the incidence column at one configuration and
/// Mach number. The output rows are generalized forces with the virtual
/// displacements z = 1 (lift), z = y_B (moment about x_B) and z = -x_B
/// (moment about y_B) at the load points; the incidence column is the
/// response to the uniform downwash w / V = 1 at k = 0 (the same sign as
/// a nose-up pitch about y_B: [`gaf::rigid_modes`]).
pub fn point_tables(
    wing: &WingStructure,
    theta1: f64,
    phi: f64,
    mach: f64,
    o: &DatabaseOptions,
) -> Result<PointTables, DatabaseError> {
    let mesh = Mesh::build(&wing.params, theta1, phi, &o.mesh)
        .map_err(|e| DatabaseError::Build(e.to_string()))?;
    let n = wing.len();
    let identity = NormalModes {
        omega: vec![0.0; n],
        shapes: DMatrix::identity(n, n),
    };
    let shapes = modes_at_boxes(wing, theta1, phi, &mesh, &identity);
    let nb = mesh.len();
    // Virtual displacements of the rows, times the box area: the n
    // coordinates, then lift, moment_x (z = y_B = -y_A), moment_y
    // (z = -x_B = x_A).
    let mut weights = DMatrix::<f64>::zeros(n + OUTPUTS.len(), nb);
    for j in 0..nb {
        let a = mesh.area[j];
        for h in 0..n {
            weights[(h, j)] = shapes.z_load[(j, h)] * a;
        }
        weights[(n, j)] = a;
        weights[(n + 1, j)] = -mesh.load[j][1] * a;
        weights[(n + 2, j)] = mesh.load[j][0] * a;
    }
    let weights = weights.map(|v| Complex64::new(v, 0.0));
    let opts = AeroOptions::default();
    let per_k: Vec<(DMatrix<Complex64>, Option<Vec<f64>>)> =
        o.k.par_iter()
            .map(|&k| {
                let (qjj, _) = gaf::qjj_any_mach(&mesh, mach, k, &opts)?;
                let w = gaf::downwash(&mesh, k, &shapes);
                let all = &weights * (&qjj * w);
                let incidence = (k == 0.0).then(|| {
                    let ones = DMatrix::from_element(nb, 1, Complex64::new(1.0, 0.0));
                    (&weights * (&qjj * ones)).iter().map(|z| z.re).collect()
                });
                Ok((all, incidence))
            })
            .collect::<Result<_, crate::aero::AeroError>>()
            .map_err(|e| DatabaseError::Build(e.to_string()))?;
    let incidence = per_k
        .iter()
        .find_map(|(_, i)| i.clone())
        .ok_or_else(|| DatabaseError::Build("the k table must contain k = 0".into()))?;
    let q = per_k
        .iter()
        .map(|(a, _)| a.rows(0, n).into_owned())
        .collect();
    let outputs = per_k
        .iter()
        .map(|(a, _)| a.rows(n, OUTPUTS.len()).into_owned())
        .collect();
    Ok(PointTables {
        semichord: mesh.b_ref(),
        q,
        outputs,
        incidence,
    })
}

/// The fit error of a rational approximation as the issue asks for it: for
/// each element, the largest deviation over the tabulated k divided by
/// that element's largest magnitude; the worst element's value (elements
/// that are zero everywhere, below 1e-12 of the table's largest, are
/// skipped).
pub fn rational_fit_error(aero: &RationalAero, ks: &[f64], table: &[DMatrix<Complex64>]) -> f64 {
    let fitted: Vec<DMatrix<Complex64>> = ks.iter().map(|&k| aero.eval(k)).collect();
    element_error(table, &fitted)
}

/// Worst over elements of max_k |table - fitted| / max_k |table|.
pub(crate) fn element_error(table: &[DMatrix<Complex64>], fitted: &[DMatrix<Complex64>]) -> f64 {
    let (n, m) = table[0].shape();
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
                .zip(fitted)
                .map(|(q, f)| (q[(i, j)] - f[(i, j)]).norm())
                .fold(0.0, f64::max);
            worst = worst.max(dev / largest);
        }
    }
    worst
}

/// Roger's fit of a table with `lags` (none at piston-theory Mach numbers,
/// where Q is exactly A0 + A1 p: the lag coefficients are then zero), as
/// A0, A1, A2 and D = [A3 A4 ..]; with `a2`, A2 is that, not fitted
/// (away from piston theory).
fn roger_point(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
    piston: bool,
    minimax: usize,
    a2: Option<&DMatrix<f64>>,
) -> Result<RogerPoint, RfaError> {
    let (n, m) = table[0].shape();
    let fit = if piston {
        fit_roger(ks, table, &[])?
    } else {
        fit_roger_minimax_given(ks, table, lags, minimax, a2)?
    };
    let mut d = DMatrix::zeros(n, lags.len() * m);
    if !piston {
        for l in 0..lags.len() {
            d.view_mut((0, l * m), (n, m))
                .copy_from(&fit.coefficients[3 + l]);
        }
    }
    let c = &fit.coefficients;
    Ok(([c[0].clone(), c[1].clone(), c[2].clone()], d))
}

/// A0, A1, A2 and D of one grid point ([`roger_point`]).
type RogerPoint = ([DMatrix<f64>; 3], DMatrix<f64>);

/// A grid point (theta1, phi, Mach).
pub type GridCorner = (f64, f64, f64);

/// Whether [`bounded_roger_point`] fitted a point again.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Refit {
    /// The plain fit keeps Mbar positive definite up to [`DENSITY_MAX`].
    None,
    /// It did so up to `before` kg/m^3 only: fitted again with A2 = 0.
    WithoutA2 { before: f64 },
}

/// [`roger_point`] for Q_hh with an apparent mass that takes no mass
/// away below [`DENSITY_MAX`]. An A2 that the table hardly determines
/// (transonic tables, close lags: coefficients of 1e8 that cancel at the
/// tabulated k) can take more than the wing's mass away in some
/// direction, and then the kinetic energy is indefinite (the searched 8
/// lags at theta1 = 90 deg, phi = 0, Mach 0.95: Mbar indefinite from
/// rho = 0.13 kg/m^3, where A had a real root of 2e6 1/s and the state
/// diverged). Such a point is fitted again without the p^2 term (A2 = 0,
/// as at the piston-theory points: Mbar = M). (Bounding A2's symmetric
/// part instead, its eigenvalues in the metric of M clipped, left the
/// large lag coefficients without the term they cancelled: a fit error
/// of 9e5 % there.) The minimum-state form is not refitted: the
/// out-of-plane model refuses such a database.
fn bounded_roger_point(
    ks: &[f64],
    table: &[DMatrix<Complex64>],
    lags: &[f64],
    piston: bool,
    minimax: usize,
    metric: &MassMetric,
) -> Result<(RogerPoint, Refit), RfaError> {
    let plain = roger_point(ks, table, lags, piston, minimax, None)?;
    let before = metric.density_limit(&plain.0[2]);
    if piston || before > DENSITY_MAX {
        return Ok((plain, Refit::None));
    }
    let zero = DMatrix::zeros(plain.0[2].nrows(), plain.0[2].ncols());
    let fit = roger_point(ks, table, lags, piston, minimax, Some(&zero))?;
    Ok((fit, Refit::WithoutA2 { before }))
}

/// The structure's mass M (its Cholesky factor L) and the semichord b,
/// to tell how much mass a fitted A2 takes away: the symmetric part of
/// Mbar = M - rho b^2 / 2 A2 is positive definite exactly while
/// rho b^2 / 2 lambda < 1, lambda the largest eigenvalue of
/// L^-1 sym(A2) L^-T (the Rayleigh quotient of sym(A2) in the metric of
/// M). A physical apparent mass adds mass (lambda <= 0).
struct MassMetric {
    l: DMatrix<f64>,
    semichord: f64,
}

impl MassMetric {
    /// None when M is not positive definite.
    fn new(mass: &DMatrix<f64>, semichord: f64) -> Option<Self> {
        Some(MassMetric {
            l: mass.clone().cholesky()?.l(),
            semichord,
        })
    }

    /// L^-1 sym(a2) L^-T (symmetrized against rounding), None when L is
    /// singular.
    fn scaled(&self, a2: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let sym = (a2 + a2.transpose()) * 0.5;
        // L^-1 S, then L^-1 (L^-1 S)^T = L^-1 S L^-T.
        let x = self.l.solve_lower_triangular(&sym)?;
        let y = self.l.solve_lower_triangular(&x.transpose())?;
        Some((&y + y.transpose()) * 0.5)
    }

    /// The density, kg/m^3, up to which `a2` keeps the symmetric part of
    /// Mbar positive definite (infinite when it takes no mass away).
    fn density_limit(&self, a2: &DMatrix<f64>) -> f64 {
        let Some(y) = self.scaled(a2) else {
            return 0.0;
        };
        let lambda = y.symmetric_eigenvalues().max();
        if lambda.is_nan() {
            0.0
        } else if lambda > 0.0 {
            2.0 / (self.semichord * self.semichord * lambda)
        } else {
            f64::INFINITY
        }
    }
}

/// The roots and E of Roger's form with `lags` for n coordinates.
fn roger_form(lags: &[f64], n: usize) -> (Vec<f64>, DMatrix<f64>) {
    let mut e = DMatrix::zeros(lags.len() * n, n);
    let mut roots = Vec::with_capacity(lags.len() * n);
    for (l, beta) in lags.iter().enumerate() {
        for i in 0..n {
            e[(l * n + i, i)] = 1.0;
            roots.push(-beta);
        }
    }
    (roots, e)
}

impl Database {
    /// Build the database for `p` on the grid of `o`; `progress` is told
    /// what is being done (it is called from the calling thread only).
    pub fn build(
        p: &Params,
        o: &DatabaseOptions,
        progress: &mut dyn FnMut(&str),
    ) -> Result<Database, DatabaseError> {
        let wing =
            WingStructure::new(p, &o.wing).map_err(|e| DatabaseError::Build(e.to_string()))?;
        let mut cells = Vec::new();
        for &t in &o.theta1 {
            for &f in &o.phi {
                for &m in &o.mach {
                    cells.push((t, f, m));
                }
            }
        }
        progress(&format!(
            "aerodynamic database: {} grid points x {} reduced frequencies, {} coordinates",
            cells.len(),
            o.k.len(),
            wing.len()
        ));
        let tables: Vec<PointTables> = cells
            .par_iter()
            .map(|&(t, f, m)| point_tables(&wing, t, f, m, o))
            .collect::<Result<_, _>>()?;
        let mut db = Database::fit(p, o, &tables, progress)?;
        db.add_flutter_table(&wing, o, progress)?;
        Ok(db)
    }

    /// Build the flutter boundary table of `o.flutter` (if any) for the
    /// structure `wing` the database was built for.
    pub fn add_flutter_table(
        &mut self,
        wing: &WingStructure,
        o: &DatabaseOptions,
        progress: &mut dyn FnMut(&str),
    ) -> Result<(), DatabaseError> {
        if let Some(fo) = &o.flutter {
            progress(&format!(
                "aerodynamic database: flutter table ({} configurations x {} Mach numbers x {} densities)",
                self.theta1.len() * self.phi.len(),
                fo.mach.len(),
                fo.rho.len()
            ));
            self.flutter = Some(FlutterTable::build(wing, self, fo).map_err(DatabaseError::Build)?);
        }
        Ok(())
    }

    /// The Mach-matched flutter speed (m/s) at (theta1, phi) (rad), density
    /// `rho` (kg/m^3) and speed of sound `sound_speed` (m/s), from the
    /// flutter table ([`FlutterTable::flutter_speed`]);
    /// [`NO_FLUTTER`] (1e6 m/s) where the wing does not flutter up to
    /// [`FlutterTableOptions::v_max`] or the database has no table.
    pub fn flutter_speed(&self, theta1: f64, phi: f64, rho: f64, sound_speed: f64) -> f64 {
        self.flutter.as_ref().map_or(NO_FLUTTER, |t| {
            t.flutter_speed(theta1, phi, rho, sound_speed)
        })
    }

    /// The tables of every grid point (in grid order), for [`Database::fit`].
    pub fn tables(p: &Params, o: &DatabaseOptions) -> Result<Vec<PointTables>, DatabaseError> {
        let wing =
            WingStructure::new(p, &o.wing).map_err(|e| DatabaseError::Build(e.to_string()))?;
        let mut cells = Vec::new();
        for &t in &o.theta1 {
            for &f in &o.phi {
                for &m in &o.mach {
                    cells.push((t, f, m));
                }
            }
        }
        cells
            .par_iter()
            .map(|&(t, f, m)| point_tables(&wing, t, f, m, o))
            .collect()
    }

    /// The hash of what shapes the tables alone (not the fit), for a cache
    /// of [`Database::tables`].
    pub fn tables_hash(p: &Params, o: &DatabaseOptions) -> u64 {
        shape_hash(
            p,
            &DatabaseOptions {
                lags: 0,
                lag_evaluations: 0,
                minimax: 0,
                form: FitForm::Roger,
                flutter: None,
                ..o.clone()
            },
        )
    }

    /// Fit the tables of every grid point (in grid order, as
    /// [`point_tables`] gives them) in the form of `o`.
    pub fn fit(
        p: &Params,
        o: &DatabaseOptions,
        tables: &[PointTables],
        progress: &mut dyn FnMut(&str),
    ) -> Result<Database, DatabaseError> {
        let mut cells = Vec::new();
        for &t in &o.theta1 {
            for &f in &o.phi {
                for &m in &o.mach {
                    cells.push((t, f, m));
                }
            }
        }
        if tables.len() != cells.len() || tables.is_empty() {
            return Err(DatabaseError::Build(format!(
                "{} tables for {} grid points",
                tables.len(),
                cells.len()
            )));
        }
        let n = tables[0].q[0].nrows();
        let semichord = tables[0].semichord;
        let piston = |m: f64| m >= crate::aero::piston::MACH_MIN;
        if let FitForm::MinimumState(ms) = &o.form {
            return Ok(Database::fit_minimum_state(
                p, o, ms, &cells, tables, progress,
            ));
        }
        progress("aerodynamic database: fitting Roger's form with shared lags");
        let lags = Database::shared_lags(o, &cells, tables, progress)?;
        let (roots, e) = roger_form(&lags, n);
        let mass = WingStructure::new(p, &o.wing)
            .map_err(|e| DatabaseError::Build(e.to_string()))?
            .mass()
            .clone();
        let metric = MassMetric::new(&mass, semichord).ok_or_else(|| {
            DatabaseError::Build("the structure's mass matrix is not positive definite".into())
        })?;
        let fitted: Vec<(GridPoint, Refit)> = cells
            .par_iter()
            .zip(tables)
            .map(|(&(_, _, m), t)| {
                let ((a, d), refit) =
                    bounded_roger_point(&o.k, &t.q, &lags, piston(m), o.minimax, &metric)?;
                let (out_a, out_d) =
                    roger_point(&o.k, &t.outputs, &lags, piston(m), o.minimax, None)?;
                let mut pt = GridPoint {
                    a,
                    d,
                    out_a,
                    out_d,
                    incidence: DVector::from_column_slice(&t.incidence[..n]),
                    out_incidence: DVector::from_column_slice(&t.incidence[n..]),
                    fit_error: 0.0,
                    output_fit_error: 0.0,
                };
                pt.fit_error = rational_fit_error(&point_q(&pt, &roots, &e), &o.k, &t.q);
                pt.output_fit_error =
                    rational_fit_error(&point_outputs(&pt, &roots, &e), &o.k, &t.outputs);
                Ok((pt, refit))
            })
            .collect::<Result<_, RfaError>>()?;
        let mut points = Vec::with_capacity(fitted.len());
        for (&(t, f, m), (pt, refit)) in cells.iter().zip(fitted) {
            let at = format!(
                "theta1 = {:.1} deg, phi = {:.1} deg, Mach {m}",
                t.to_degrees(),
                f.to_degrees()
            );
            if let Refit::WithoutA2 { before } = refit {
                progress(&format!(
                    "aerodynamic database: at {at} the fitted A2 kept Mbar = M - rho b^2/2 A2 positive definite only up to rho = {before:.3} kg/m^3 (the FMU takes up to {DENSITY_MAX}): fitted again without it (A2 = 0), fit error {:.2} %",
                    100.0 * pt.fit_error
                ));
            }
            points.push(pt);
        }
        let worst = points.iter().map(|p| p.fit_error).fold(0.0, f64::max);
        progress(&format!(
            "aerodynamic database: done, lags {lags:.4?}, worst fit error {:.3} %",
            100.0 * worst
        ));
        Ok(Database {
            hash: shape_hash(p, o),
            n,
            semichord,
            theta1: o.theta1.clone(),
            phi: o.phi.clone(),
            mach: o.mach.clone(),
            k: o.k.clone(),
            lags,
            roots,
            e,
            points,
            flutter: None,
        })
    }

    /// Roger's lags shared by the doublet-lattice points of the grid: the
    /// Nelder-Mead search of [`optimize_lags`] over the Mach numbers as
    /// groups (every Mach number's worst element counts), within
    /// [k_1 / 2, k_max] (lags beyond the fitted range saturate there and
    /// left the high-frequency modes undamped at low speed: spurious
    /// flutter at 30 m/s), from the geometric spread of [`fit_roger_grid`]
    /// (that spread alone with `lag_evaluations` = 0).
    fn shared_lags(
        o: &DatabaseOptions,
        cells: &[(f64, f64, f64)],
        tables: &[PointTables],
        progress: &mut dyn FnMut(&str),
    ) -> Result<Vec<f64>, DatabaseError> {
        let piston = |m: f64| m >= crate::aero::piston::MACH_MIN;
        let dlm: Vec<f64> = o.mach.iter().copied().filter(|&m| !piston(m)).collect();
        if dlm.is_empty() || o.lags == 0 {
            return Ok(geometric_lags(0.1, 1.0, o.lags));
        }
        let sub: Vec<Vec<DMatrix<Complex64>>> = cells
            .iter()
            .zip(tables)
            .filter(|((_, _, m), _)| !piston(*m))
            .map(|(_, t)| t.q.clone())
            .collect();
        let (fits, _) = fit_roger_grid(&o.k, &sub, o.lags)?;
        let start = fits[0].lags.clone();
        if o.lag_evaluations == 0 {
            return Ok(start);
        }
        let groups: Vec<Vec<&[DMatrix<Complex64>]>> = dlm
            .iter()
            .map(|&mach| {
                cells
                    .iter()
                    .zip(tables)
                    .filter(|((_, _, m), _)| *m == mach)
                    .map(|(_, t)| t.q.as_slice())
                    .collect()
            })
            .collect();
        let k_max = o.k.iter().copied().fold(0.0, f64::max);
        let k_min =
            o.k.iter()
                .copied()
                .filter(|&k| k > 0.0)
                .fold(k_max, f64::min);
        let bounds = (0.5 * k_min, k_max);
        progress(&format!(
            "aerodynamic database: searching {} lags shared by {} Mach numbers ({} evaluations)",
            o.lags,
            dlm.len(),
            o.lag_evaluations
        ));
        let (lags, errors) = optimize_lags(&o.k, &groups, &start, bounds, o.lag_evaluations)?;
        let line: Vec<String> = dlm
            .iter()
            .zip(&errors)
            .map(|(m, e)| format!("M {m}: {:.2} %", 100.0 * e))
            .collect();
        progress(&format!(
            "aerodynamic database: lags {lags:.4?}, worst least-squares fit error {}",
            line.join(", ")
        ));
        Ok(lags)
    }

    /// The minimum-state form: R and E fitted once on Q_hh of every
    /// doublet-lattice point, then D (and A1, A2) per point for Q_hh and
    /// the output rows; piston-theory points get A0 + A1 p (D = 0).
    fn fit_minimum_state(
        p: &Params,
        o: &DatabaseOptions,
        ms: &MinStateOptions,
        cells: &[(f64, f64, f64)],
        tables: &[PointTables],
        progress: &mut dyn FnMut(&str),
    ) -> Database {
        let n = tables[0].q[0].nrows();
        let piston = |m: f64| m >= crate::aero::piston::MACH_MIN;
        let sub: Vec<&[DMatrix<Complex64>]> = cells
            .iter()
            .zip(tables)
            .filter(|((_, _, m), _)| !piston(*m))
            .map(|(_, t)| t.q.as_slice())
            .collect();
        let shared = if sub.is_empty() {
            SharedLags {
                roots: vec![],
                e: DMatrix::zeros(0, n),
            }
        } else {
            minstate::fit_grid(&o.k, &sub, ms, progress).shared
        };
        let nl = shared.roots.len();
        let points: Vec<GridPoint> = cells
            .par_iter()
            .zip(tables)
            .map(|(&(_, _, m), t)| {
                let (a, d, out_a, out_d) = if piston(m) || nl == 0 {
                    let q =
                        roger_point(&o.k, &t.q, &[], true, 0, None).expect("k = 0 is tabulated");
                    let y = roger_point(&o.k, &t.outputs, &[], true, 0, None)
                        .expect("k = 0 is tabulated");
                    (
                        q.0,
                        DMatrix::zeros(n, nl),
                        y.0,
                        DMatrix::zeros(OUTPUTS.len(), nl),
                    )
                } else {
                    let q = minstate::fit_rows(&o.k, &t.q, &shared);
                    let y = minstate::fit_rows(&o.k, &t.outputs, &shared);
                    (q.a, q.d, y.a, y.d)
                };
                let mut pt = GridPoint {
                    a,
                    d,
                    out_a,
                    out_d,
                    incidence: DVector::from_column_slice(&t.incidence[..n]),
                    out_incidence: DVector::from_column_slice(&t.incidence[n..]),
                    fit_error: 0.0,
                    output_fit_error: 0.0,
                };
                pt.fit_error =
                    rational_fit_error(&point_q(&pt, &shared.roots, &shared.e), &o.k, &t.q);
                pt.output_fit_error = rational_fit_error(
                    &point_outputs(&pt, &shared.roots, &shared.e),
                    &o.k,
                    &t.outputs,
                );
                pt
            })
            .collect();
        let worst = points.iter().map(|p| p.fit_error).fold(0.0, f64::max);
        progress(&format!(
            "aerodynamic database: done, minimum state with {nl} lag states, worst fit error {:.3} %",
            100.0 * worst
        ));
        Database {
            hash: shape_hash(p, o),
            n,
            semichord: tables[0].semichord,
            theta1: o.theta1.clone(),
            phi: o.phi.clone(),
            mach: o.mach.clone(),
            k: o.k.clone(),
            lags: vec![],
            roots: shared.roots,
            e: shared.e,
            points,
            flutter: None,
        }
    }

    /// Index of the point (i theta1, j phi, m Mach).
    pub fn index(&self, i: usize, j: usize, m: usize) -> usize {
        (i * self.phi.len() + j) * self.mach.len() + m
    }

    /// Number of lag states N_L.
    pub fn lag_states(&self) -> usize {
        self.roots.len()
    }

    /// The grid point's Q_hh in the general form.
    pub fn rational_at(&self, i: usize, j: usize, m: usize) -> RationalAero {
        point_q(&self.points[self.index(i, j, m)], &self.roots, &self.e)
    }

    /// The grid point's output rows in the general form (3 x n).
    pub fn outputs_at(&self, i: usize, j: usize, m: usize) -> RationalAero {
        point_outputs(&self.points[self.index(i, j, m)], &self.roots, &self.e)
    }

    /// The grid point's fit as a [`RogerFit`] (None unless the database
    /// holds Roger's form).
    pub fn fit_at(&self, i: usize, j: usize, m: usize) -> Option<RogerFit> {
        self.as_roger(&self.points[self.index(i, j, m)])
    }

    fn as_roger(&self, pt: &GridPoint) -> Option<RogerFit> {
        if self.lags.is_empty() {
            return None;
        }
        let n = self.n;
        let mut coefficients: Vec<DMatrix<f64>> = pt.a.to_vec();
        for l in 0..self.lags.len() {
            coefficients.push(pt.d.columns(l * n, n).into_owned());
        }
        Some(RogerFit {
            lags: self.lags.clone(),
            coefficients,
        })
    }

    /// The Mach grid's (index, weight) pairs that [`Self::interpolate_point`]
    /// combines at `mach` (the second weight 0 where one point serves).
    pub fn mach_weights(&self, mach: f64) -> [(usize, f64); 2] {
        weights(&self.mach, mach).0
    }

    /// Everything of a grid point interpolated linearly in theta1, phi and
    /// Mach (each clamped to the grid): exact at the grid points, linear in
    /// Q between them since R and E are shared.
    pub fn interpolate_point(&self, theta1: f64, phi: f64, mach: f64) -> GridPoint {
        let mut acc = GridPoint::zeros(self.n, self.lag_states());
        self.interpolate_point_into(theta1, phi, mach, &mut acc);
        acc
    }

    /// [`Database::interpolate_point`] into `acc`, reusing its storage when
    /// it has the database's shapes (the same operations, the same bits).
    pub fn interpolate_point_into(&self, theta1: f64, phi: f64, mach: f64, acc: &mut GridPoint) {
        let wt = weights(&self.theta1, theta1);
        let wp = weights(&self.phi, phi);
        let wm = weights(&self.mach, mach);
        if !acc.has_shape(self.n, self.lag_states()) {
            *acc = GridPoint::zeros(self.n, self.lag_states());
        }
        // The first term written over the buffer (as clearing it and
        // adding: the same bits), the others added.
        let mut first = true;
        for &(i, a) in wt.as_slice() {
            for &(j, b) in wp.as_slice() {
                for &(m, c) in wm.as_slice() {
                    let w = a * b * c;
                    if w != 0.0 {
                        let p = &self.points[self.index(i, j, m)];
                        if first {
                            acc.set_scaled(p, w);
                            first = false;
                        } else {
                            acc.add_scaled(p, w);
                        }
                    }
                }
            }
        }
        if first {
            acc.clear();
        }
    }

    /// The density, kg/m^3, up to which the apparent mass keeps the
    /// symmetric part of Mbar = M - rho b^2 / 2 A2 positive definite
    /// everywhere in the database, for the structure's mass `mass`, and
    /// the grid point (theta1, phi, Mach) that bounds it (None where no A2
    /// takes mass away: infinite). Beyond it the kinetic energy is
    /// indefinite: a conservative guard (A2 is not symmetric and the
    /// system is damped), but in the case found A had a real root of 2e6
    /// 1/s there and the state diverged within a few steps. The grid
    /// points suffice: M is
    /// constant, A2 is interpolated multilinearly, and the largest
    /// eigenvalue of a symmetric matrix is convex in each weight, so that
    /// over a cell it is largest at a corner (and the limit is smallest
    /// there). An error when M is not positive definite or not in the
    /// database's coordinates.
    pub fn apparent_mass_density(
        &self,
        mass: &DMatrix<f64>,
    ) -> Result<(f64, Option<GridCorner>), String> {
        if mass.shape() != (self.n, self.n) {
            return Err(format!(
                "the mass matrix is {} x {}, the database has {} coordinates",
                mass.nrows(),
                mass.ncols(),
                self.n
            ));
        }
        let metric = MassMetric::new(mass, self.semichord)
            .ok_or("the structure's mass matrix is not positive definite")?;
        let mut worst = (f64::INFINITY, None);
        for (i, &t) in self.theta1.iter().enumerate() {
            for (j, &f) in self.phi.iter().enumerate() {
                for (m, &mach) in self.mach.iter().enumerate() {
                    let limit = metric.density_limit(&self.points[self.index(i, j, m)].a[2]);
                    if limit < worst.0 {
                        worst = (limit, Some((t, f, mach)));
                    }
                }
            }
        }
        Ok(worst)
    }

    /// Roger's coefficients at (theta1, phi, Mach), interpolated as
    /// [`Database::interpolate_point`] does (None unless the database holds
    /// Roger's form).
    pub fn interpolate(&self, theta1: f64, phi: f64, mach: f64) -> Option<RogerFit> {
        self.as_roger(&self.interpolate_point(theta1, phi, mach))
    }

    /// The aerodynamics at (theta1, phi, Mach) in the general rational form
    /// that the time-domain model integrates ([`RationalAero`]), interpolated
    /// as [`Database::interpolate_point`] does.
    pub fn rational(&self, theta1: f64, phi: f64, mach: f64) -> RationalAero {
        point_q(
            &self.interpolate_point(theta1, phi, mach),
            &self.roots,
            &self.e,
        )
    }

    /// The incidence column and the output rows at (theta1, phi, Mach)
    /// ([`AeroExtras`]), interpolated as [`Database::rational`] is and on
    /// its lag states.
    pub fn extras(&self, theta1: f64, phi: f64, mach: f64) -> AeroExtras {
        let pt = self.interpolate_point(theta1, phi, mach);
        let [a0, a1, a2] = pt.out_a;
        AeroExtras {
            f_alpha: pt.incidence,
            a0,
            a1,
            a2,
            d: pt.out_d,
            y_alpha: pt.out_incidence,
        }
    }

    /// Whether the lag states are Roger's: N_L = L n roots in L blocks of n
    /// equal values (the lags), with E the stacked identity.
    fn is_roger_layout(&self) -> bool {
        let (n, l) = (self.n, self.lags.len());
        l > 0
            && self.roots.len() == l * n
            && self.e.shape() == (l * n, n)
            && (0..l).all(|k| {
                (0..n).all(|i| {
                    self.roots[k * n + i] == -self.lags[k]
                        && (0..n).all(|j| self.e[(k * n + i, j)] == if i == j { 1.0 } else { 0.0 })
                })
            })
    }

    /// The database in the coordinates eta of q = T eta (`t`: n x m, the
    /// columns a Ritz basis, normal modes say), every grid point projected
    /// once: Q_hh -> T^T Q T (A0, A1, A2 and D's blocks), the output rows
    /// -> rows T, the incidence forces -> T^T f_alpha. Roger's layout is
    /// rebuilt with L blocks of m lag states (D_l -> T^T D_l T, E the
    /// stacked identity of m: L m lag states instead of L n); any other
    /// form keeps its lag states (D -> T^T D, E -> E T, output D as it
    /// is). Interpolation commutes with the projection (both linear), so
    /// the projected database's Q at any (theta1, phi, Mach) is T^T Q T of
    /// the original's. The grid, the k table, the flutter table and the
    /// hash (of the shaping parameters, which T does not change) are kept.
    pub fn project(&self, t: &DMatrix<f64>) -> Database {
        assert_eq!(t.nrows(), self.n, "the basis must have n rows");
        let (n, m) = (self.n, t.ncols());
        let tt = t.transpose();
        let roger = self.is_roger_layout();
        let lags = self.lags.len();
        let (roots, e) = if roger {
            let mut e = DMatrix::zeros(lags * m, m);
            let mut roots = Vec::with_capacity(lags * m);
            for (k, beta) in self.lags.iter().enumerate() {
                for i in 0..m {
                    e[(k * m + i, i)] = 1.0;
                    roots.push(-beta);
                }
            }
            (roots, e)
        } else {
            (self.roots.clone(), &self.e * t)
        };
        let points = self
            .points
            .iter()
            .map(|p| {
                let (d, out_d) = if roger {
                    let mut d = DMatrix::zeros(m, lags * m);
                    let mut out_d = DMatrix::zeros(p.out_d.nrows(), lags * m);
                    for k in 0..lags {
                        d.columns_mut(k * m, m)
                            .copy_from(&(&tt * p.d.columns(k * n, n) * t));
                        out_d
                            .columns_mut(k * m, m)
                            .copy_from(&(p.out_d.columns(k * n, n) * t));
                    }
                    (d, out_d)
                } else {
                    (&tt * &p.d, p.out_d.clone())
                };
                GridPoint {
                    a: std::array::from_fn(|c| &tt * &p.a[c] * t),
                    d,
                    out_a: std::array::from_fn(|c| &p.out_a[c] * t),
                    out_d,
                    incidence: &tt * &p.incidence,
                    out_incidence: p.out_incidence.clone(),
                    fit_error: p.fit_error,
                    output_fit_error: p.output_fit_error,
                }
            })
            .collect();
        Database {
            hash: self.hash,
            n: m,
            semichord: self.semichord,
            theta1: self.theta1.clone(),
            phi: self.phi.clone(),
            mach: self.mach.clone(),
            k: self.k.clone(),
            lags: if roger { self.lags.clone() } else { Vec::new() },
            roots,
            e,
            points,
            flutter: self.flutter.clone(),
        }
    }

    /// The database with only the lag states `keep` (indices into the N_L
    /// lag states, ascending): the roots, E's rows and the D columns of
    /// every point's Q_hh and output rows. The rest of the fit (A0, A1,
    /// A2, the incidence) is unchanged, so it stays exact at k = 0 (a lag
    /// term vanishes at p = 0). The result is in the general rational
    /// form (no Roger layout).
    pub fn keep_lags(&self, keep: &[usize]) -> Database {
        let points = self
            .points
            .iter()
            .map(|p| GridPoint {
                d: p.d.select_columns(keep),
                out_d: p.out_d.select_columns(keep),
                ..p.clone()
            })
            .collect();
        Database {
            hash: self.hash,
            n: self.n,
            semichord: self.semichord,
            theta1: self.theta1.clone(),
            phi: self.phi.clone(),
            mach: self.mach.clone(),
            k: self.k.clone(),
            lags: Vec::new(),
            roots: keep.iter().map(|&l| self.roots[l]).collect(),
            e: self.e.select_rows(keep),
            points,
            flutter: self.flutter.clone(),
        }
    }

    /// The worst fit error of Q_hh over the grid.
    pub fn worst_fit_error(&self) -> f64 {
        self.points.iter().map(|p| p.fit_error).fold(0.0, f64::max)
    }

    /// The binary form (see the module docs).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut pl = Vec::new();
        let u = |pl: &mut Vec<u8>, v: u64| pl.extend_from_slice(&v.to_le_bytes());
        let f = |pl: &mut Vec<u8>, v: f64| pl.extend_from_slice(&v.to_le_bytes());
        u(&mut pl, self.n as u64);
        f(&mut pl, self.semichord);
        for list in [
            &self.theta1,
            &self.phi,
            &self.mach,
            &self.k,
            &self.lags,
            &self.roots,
        ] {
            u(&mut pl, list.len() as u64);
            for &v in list.iter() {
                f(&mut pl, v);
            }
        }
        let mat = |pl: &mut Vec<u8>, m: &DMatrix<f64>| {
            for &v in m.iter() {
                pl.extend_from_slice(&v.to_le_bytes());
            }
        };
        mat(&mut pl, &self.e);
        for p in &self.points {
            f(&mut pl, p.fit_error);
            f(&mut pl, p.output_fit_error);
            for m in p.a.iter().chain([&p.d]).chain(&p.out_a).chain([&p.out_d]) {
                mat(&mut pl, m);
            }
            for &v in p.incidence.iter().chain(p.out_incidence.iter()) {
                f(&mut pl, v);
            }
        }
        match &self.flutter {
            None => u(&mut pl, 0),
            Some(t) => {
                u(&mut pl, 1);
                u(&mut pl, t.mach.len() as u64);
                u(&mut pl, t.rho.len() as u64);
                for &v in t.mach.iter().chain(&t.rho).chain(&t.inverse_speed) {
                    f(&mut pl, v);
                }
            }
        }
        let mut out = Vec::with_capacity(36 + pl.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&self.hash.to_le_bytes());
        out.extend_from_slice(&(pl.len() as u64).to_le_bytes());
        out.extend_from_slice(&fnv1a(&pl).to_le_bytes());
        out.extend_from_slice(&pl);
        out
    }

    /// Read the binary form, checking magic, version, length and checksum.
    pub fn from_bytes(bytes: &[u8]) -> Result<Database, String> {
        if bytes.len() < 36 || &bytes[..8] != MAGIC {
            return Err("not a FoldingWing aerodynamic database".into());
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this build reads {FORMAT_VERSION}"
            ));
        }
        let hash = u64::from_le_bytes(bytes[12..20].try_into().unwrap());
        let len = u64::from_le_bytes(bytes[20..28].try_into().unwrap()) as usize;
        let sum = u64::from_le_bytes(bytes[28..36].try_into().unwrap());
        let pl = &bytes[36..];
        if pl.len() != len {
            return Err(format!("payload of {} bytes, header says {len}", pl.len()));
        }
        if fnv1a(pl) != sum {
            return Err("checksum mismatch".into());
        }
        let mut r = Reader { b: pl, at: 0 };
        let n = r.count()?;
        let semichord = r.f64()?;
        let mut lists = Vec::new();
        for _ in 0..6 {
            let c = r.count()?;
            lists.push((0..c).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?);
        }
        let roots = lists.pop().unwrap();
        let lags = lists.pop().unwrap();
        let k = lists.pop().unwrap();
        let mach = lists.pop().unwrap();
        let phi = lists.pop().unwrap();
        let theta1 = lists.pop().unwrap();
        let nl = roots.len();
        let no = OUTPUTS.len();
        let e = r.matrix(nl, n)?;
        let count = theta1.len() * phi.len() * mach.len();
        let mut points = Vec::with_capacity(count);
        for _ in 0..count {
            let fit_error = r.f64()?;
            let output_fit_error = r.f64()?;
            let a = [r.matrix(n, n)?, r.matrix(n, n)?, r.matrix(n, n)?];
            let d = r.matrix(n, nl)?;
            let out_a = [r.matrix(no, n)?, r.matrix(no, n)?, r.matrix(no, n)?];
            let out_d = r.matrix(no, nl)?;
            let incidence = DVector::from_column_slice(r.matrix(n, 1)?.as_slice());
            let out_incidence = DVector::from_column_slice(r.matrix(no, 1)?.as_slice());
            points.push(GridPoint {
                a,
                d,
                out_a,
                out_d,
                incidence,
                out_incidence,
                fit_error,
                output_fit_error,
            });
        }
        let flutter = match r.count()? {
            0 => None,
            1 => {
                let nm = r.count()?;
                let nr = r.count()?;
                let table_mach = (0..nm).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?;
                let rho = (0..nr).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?;
                let inverse_speed = (0..theta1.len() * phi.len() * nm * nr)
                    .map(|_| r.f64())
                    .collect::<Result<Vec<_>, _>>()?;
                Some(FlutterTable {
                    theta1: theta1.clone(),
                    phi: phi.clone(),
                    mach: table_mach,
                    rho,
                    inverse_speed,
                })
            }
            other => return Err(format!("flutter table tag {other}")),
        };
        if r.at != pl.len() {
            return Err("trailing bytes after the flutter table".into());
        }
        Ok(Database {
            hash,
            n,
            semichord,
            theta1,
            phi,
            mach,
            k,
            lags,
            roots,
            e,
            points,
            flutter,
        })
    }

    /// Write to `path` (through a temporary file, renamed).
    pub fn write(&self, path: &Path) -> Result<(), DatabaseError> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| DatabaseError::Io(dir.into(), e))?;
        }
        let tmp = path.with_extension(format!("tmp{}", std::process::id()));
        std::fs::write(&tmp, self.to_bytes()).map_err(|e| DatabaseError::Io(tmp.clone(), e))?;
        std::fs::rename(&tmp, path).map_err(|e| DatabaseError::Io(path.into(), e))
    }

    /// Read from `path`.
    pub fn read(path: &Path) -> Result<Database, DatabaseError> {
        let bytes = match std::fs::read(path) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(DatabaseError::Missing(path.into()))
            }
            Err(e) => return Err(DatabaseError::Io(path.into(), e)),
        };
        Database::from_bytes(&bytes).map_err(|why| DatabaseError::Corrupted {
            path: Some(path.into()),
            why,
        })
    }
}

/// Q_hh of a point in the general form.
fn point_q(pt: &GridPoint, roots: &[f64], e: &DMatrix<f64>) -> RationalAero {
    RationalAero {
        a0: pt.a[0].clone(),
        a1: pt.a[1].clone(),
        a2: pt.a[2].clone(),
        roots: roots.to_vec(),
        e: e.clone(),
        d: pt.d.clone(),
    }
}

/// The output rows of a point in the general form.
fn point_outputs(pt: &GridPoint, roots: &[f64], e: &DMatrix<f64>) -> RationalAero {
    RationalAero {
        a0: pt.out_a[0].clone(),
        a1: pt.out_a[1].clone(),
        a2: pt.out_a[2].clone(),
        roots: roots.to_vec(),
        e: e.clone(),
        d: pt.out_d.clone(),
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take8(&mut self) -> Result<[u8; 8], String> {
        let s = self
            .b
            .get(self.at..self.at + 8)
            .ok_or("truncated payload")?;
        self.at += 8;
        Ok(s.try_into().unwrap())
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take8()?))
    }
    fn matrix(&mut self, r: usize, c: usize) -> Result<DMatrix<f64>, String> {
        let v = (0..r * c)
            .map(|_| self.f64())
            .collect::<Result<Vec<_>, _>>()?;
        Ok(DMatrix::from_vec(r, c, v))
    }
    fn count(&mut self) -> Result<usize, String> {
        let v = u64::from_le_bytes(self.take8()?);
        if v > 1 << 20 {
            return Err(format!("implausible count {v}"));
        }
        Ok(v as usize)
    }
}

/// Linear interpolation weights of `x` on the ascending `grid` (clamped).
fn weights(grid: &[f64], x: f64) -> Weights {
    if grid.len() == 1 || x <= grid[0] {
        return Weights([(0, 1.0), (0, 0.0)], 1);
    }
    let last = grid.len() - 1;
    if x >= grid[last] {
        return Weights([(last, 1.0), (0, 0.0)], 1);
    }
    let i = grid.partition_point(|&g| g <= x) - 1;
    let s = (x - grid[i]) / (grid[i + 1] - grid[i]);
    Weights([(i, 1.0 - s), (i + 1, s)], 2)
}

/// One or two (index, weight) pairs of [`weights`], without allocating.
struct Weights([(usize, f64); 2], usize);

impl Weights {
    fn as_slice(&self) -> &[(usize, f64)] {
        &self.0[..self.1]
    }
}

/// The disk cache directory: `$FOLDWING_CACHE`, else
/// `$XDG_CACHE_HOME/foldwing`, else `$HOME/.cache/foldwing`.
pub fn cache_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("FOLDWING_CACHE") {
        return Some(d.into());
    }
    if let Some(d) = std::env::var_os("XDG_CACHE_HOME") {
        return Some(Path::new(&d).join("foldwing"));
    }
    std::env::var_os("HOME").map(|h| Path::new(&h).join(".cache").join("foldwing"))
}

type Cache = Mutex<HashMap<u64, Arc<Database>>>;

fn memory_cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Empties the in-memory cache: a database no instance holds any more is
/// freed (instances keep theirs: they hold an `Arc`). Skipped if another
/// thread holds the cache right now or one panicked holding it (this runs
/// when the library is unloaded, where waiting could hang the host).
pub fn release_memory_cache() {
    if let Ok(mut cache) = memory_cache().try_lock() {
        drop(std::mem::take(&mut *cache));
    }
}

/// The database an instance with parameters `p` uses: from the in-memory
/// cache, else `resource_dir/aero.db` if its hash matches, else the disk
/// cache (`cache_dir()/aero-<hash>.db`), else built (logging progress
/// through `log`) and stored in both caches. The shipped database must be
/// present and sound: a missing or damaged one is an error, whatever the
/// parameters (a damaged cache file is rebuilt).
pub fn load_or_build(
    resource_dir: Option<&Path>,
    p: &Params,
    log: &mut dyn FnMut(&str),
) -> Result<Arc<Database>, DatabaseError> {
    let o = DatabaseOptions::for_params(p);
    let hash = shape_hash(p, &o);
    if let Some(db) = memory_cache().lock().unwrap().get(&hash) {
        return Ok(db.clone());
    }
    let dir = resource_dir.ok_or_else(|| DatabaseError::Missing(PathBuf::from(FILE_NAME)))?;
    let shipped = Database::read(&dir.join(FILE_NAME))?;
    let db = if shipped.hash == hash {
        shipped
    } else {
        log(&format!(
            "the shipped aerodynamic database was built for other parameters \
             (hash {:016x}, these need {hash:016x})",
            shipped.hash
        ));
        let cached = cache_dir().map(|d| d.join(format!("aero-{hash:016x}.db")));
        match cached.as_deref().map(Database::read) {
            Some(Ok(db)) if db.hash == hash => {
                log("loaded it from the disk cache");
                db
            }
            _ => {
                let db = Database::build(p, &o, log)?;
                if let Some(path) = &cached {
                    if let Err(e) = db.write(path) {
                        log(&format!("could not cache the database: {e}"));
                    }
                }
                db
            }
        }
    };
    let db = Arc::new(db);
    memory_cache().lock().unwrap().insert(hash, db.clone());
    Ok(db)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small grid on a coarse mesh, quick in debug.
    fn small() -> (Params, DatabaseOptions) {
        let p = Params::default();
        let deg = std::f64::consts::PI / 180.0;
        let o = DatabaseOptions {
            theta1: vec![p.lock_theta1],
            phi: vec![120.0 * deg, 180.0 * deg],
            mach: vec![0.0, 0.5, 2.0],
            mesh: MeshOptions {
                strips: 8,
                chordwise: 4,
                ..MeshOptions::default()
            },
            flutter: None,
            ..DatabaseOptions::for_params(&p)
        };
        (p, o)
    }

    fn built() -> &'static Database {
        static DB: OnceLock<Database> = OnceLock::new();
        DB.get_or_init(|| {
            let (p, o) = small();
            Database::build(&p, &o, &mut |_| {}).unwrap()
        })
    }

    /// The projected database is T^T Q T of the original at any point
    /// between the grid's (interpolation commutes with the projection),
    /// at every k, with Roger's layout rebuilt on m lag states per lag;
    /// the output rows are rows T, the incidence T^T f_alpha.
    #[test]
    fn the_projected_database_is_the_projection_of_the_interpolated_one() {
        let db = built();
        let (n, m) = (db.n, 5);
        let t = DMatrix::from_fn(n, m, |i, j| ((1 + i * 7 + j * 3) as f64).sin());
        let r = db.project(&t);
        assert_eq!(
            (r.n, r.lag_states(), r.lags.len()),
            (m, db.lags.len() * m, db.lags.len())
        );
        assert!(r.is_roger_layout());
        let (theta1, phi, mach) = (db.theta1[0], 2.7, 0.3);
        let (full, red) = (
            db.rational(theta1, phi, mach),
            r.rational(theta1, phi, mach),
        );
        for k in [0.0, 0.05, 0.2, 0.5] {
            let want = t.transpose().map(|v| Complex64::new(v, 0.0))
                * full.eval(k)
                * t.map(|v| Complex64::new(v, 0.0));
            let got = red.eval(k);
            assert!((&got - &want).norm() <= 1e-12 * want.norm(), "k = {k}");
        }
        let (ef, er) = (db.extras(theta1, phi, mach), r.extras(theta1, phi, mach));
        let close =
            |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).norm() <= 1e-12 * b.norm().max(1e-300);
        assert!(close(&er.a0, &(&ef.a0 * &t)));
        assert!(close(&er.a2, &(&ef.a2 * &t)));
        let ft = t.transpose() * &ef.f_alpha;
        assert!((&er.f_alpha - &ft).norm() <= 1e-12 * ft.norm());
        // The output rows' lag part on the reduced lag states: the output
        // rows at k evaluate to (outputs at k) T.
        let (of, or) = (
            point_outputs(&db.interpolate_point(theta1, phi, mach), &db.roots, &db.e),
            point_outputs(&r.interpolate_point(theta1, phi, mach), &r.roots, &r.e),
        );
        for k in [0.05, 0.3] {
            let want = of.eval(k) * t.map(|v| Complex64::new(v, 0.0));
            assert!(
                (or.eval(k) - &want).norm() <= 1e-12 * want.norm(),
                "k = {k}"
            );
        }
        // The identity projects onto the database itself.
        let same = db.project(&DMatrix::identity(n, n));
        assert_eq!(same.points.len(), db.points.len());
        assert!(close(&same.points[1].d, &db.points[1].d) && same.e == db.e);
    }

    #[test]
    fn subsonic_fits_are_within_one_percent_and_exact_at_k_zero() {
        let db = built();
        for (idx, pt) in db.points.iter().enumerate() {
            assert!(
                pt.fit_error <= 0.01,
                "grid point {idx}: fit error {:.3} %",
                100.0 * pt.fit_error
            );
        }
        // A0 is Q(0) of the DLM at the grid point itself.
        let (p, o) = small();
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let (_, q) = gaf_of_coordinates(&wing, db.theta1[0], db.phi[1], 0.5, &o).unwrap();
        let a0 = &db.points[db.index(0, 1, 1)].a[0];
        let scale = q[0].iter().map(|z| z.norm()).fold(0.0, f64::max);
        for (a, z) in a0.iter().zip(q[0].iter()) {
            assert!((a - z.re).abs() <= 1e-12 * scale);
        }
    }

    #[test]
    fn piston_theory_points_have_no_lag_terms_and_fit_exactly() {
        let db = built();
        let m = db.mach.iter().position(|&m| m >= 1.2).unwrap();
        let pt = &db.points[db.index(0, 0, m)];
        assert_eq!(pt.d.norm(), 0.0);
        assert_eq!(pt.out_d.norm(), 0.0);
        assert!(pt.fit_error < 1e-8, "{}", pt.fit_error);
        assert!(pt.output_fit_error < 1e-8, "{}", pt.output_fit_error);
        assert_eq!(db.lags.len(), small().1.lags);
    }

    /// Coordinates of the rigid rotation of the whole wing whose z at the
    /// load points is `z(x_B, y_B)` (least squares on the shapes; the
    /// residual shows it is in their span).
    fn rigid(
        wing: &WingStructure,
        theta1: f64,
        phi: f64,
        mesh: &Mesh,
        z: impl Fn(f64, f64) -> f64,
    ) -> DVector<f64> {
        let n = wing.len();
        let identity = NormalModes {
            omega: vec![0.0; n],
            shapes: DMatrix::identity(n, n),
        };
        let sh = modes_at_boxes(wing, theta1, phi, mesh, &identity);
        let target = DVector::from_fn(mesh.len(), |j, _| z(-mesh.load[j][0], -mesh.load[j][1]));
        let q = sh
            .z_load
            .clone()
            .svd(true, true)
            .solve(&target, 1e-12)
            .unwrap();
        let resid = (&sh.z_load * &q - &target).norm();
        assert!(resid <= 1e-8 * target.norm(), "residual {resid}");
        q
    }

    #[test]
    fn output_rows_are_the_forces_of_rigid_rotations_and_incidence_is_a_rigid_pitch() {
        // Independent of the output rows' construction: a rigid rotation
        // of the wing about +x_B (z = y_B) or +y_B (z = -x_B) through O1 is
        // a combination q_r of the coordinates, and its virtual work
        // q_r^T Q_hh is the moment about that axis; a nose-up rigid
        // rotation z = x_B has w / V = 1, the unit incidence.
        let (p, mut o) = small();
        o.k = vec![0.0, 0.1, 0.4];
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let (t1, phi) = (p.lock_theta1, 120f64.to_radians());
        let mesh = Mesh::build(&p, t1, phi, &o.mesh).unwrap();
        for mach in [0.0, 0.8, 2.0] {
            let t = point_tables(&wing, t1, phi, mach, &o).unwrap();
            let qx = rigid(&wing, t1, phi, &mesh, |_, y| y);
            let qy = rigid(&wing, t1, phi, &mesh, |x, _| -x);
            let qa = rigid(&wing, t1, phi, &mesh, |x, _| x);
            for (ik, q) in t.q.iter().enumerate() {
                let c = |v: &DVector<f64>| v.map(|x| Complex64::new(x, 0.0));
                let mx = c(&qx).transpose() * q;
                let my = c(&qy).transpose() * q;
                let scale = q.norm();
                assert!((mx - t.outputs[ik].row(1)).norm() <= 1e-9 * scale);
                assert!((my - t.outputs[ik].row(2)).norm() <= 1e-9 * scale);
            }
            let n = wing.len();
            let f = t.q[0].map(|z| z.re) * &qa;
            let y = t.outputs[0].map(|z| z.re) * &qa;
            for i in 0..n {
                assert!((f[i] - t.incidence[i]).abs() <= 1e-9 * f.norm(), "M {mach}");
            }
            for i in 0..3 {
                assert!(
                    (y[i] - t.incidence[n + i]).abs() <= 1e-9 * y.norm(),
                    "M {mach}"
                );
            }
        }
    }

    #[test]
    fn lift_per_incidence_matches_datcom_and_piston_theory() {
        // The open wing (a single swept panel, no image: aspect ratio
        // s^2 / S = 6, sweep 29.5 deg) at Mach 0 and 0.5 against the
        // Helmbold-DATCOM lift slope
        // 2 pi A / (2 + sqrt(A^2 beta^2 (1 + tan^2 L / beta^2) + 4));
        // the centre of pressure's spanwise station between the elliptic
        // loading's 4 / (3 pi) of the span and the uniform loading's 1/2
        // (measured: lift slope 7 % below DATCOM at the default mesh, whose
        // lift converges from below as 1 / strips, docs/aero.md; station
        // 0.494); piston theory (first order)
        // at Mach 2: 4 / M on every box.
        let p = Params::default();
        let o = DatabaseOptions {
            k: vec![0.0],
            ..DatabaseOptions::for_params(&p)
        };
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let (t1, phi) = (p.lock_theta1, std::f64::consts::PI);
        let span = p.inner_span + p.outer_span;
        let area = p.inner_span * p.inner_chord + p.outer_span * p.outer_chord;
        let aspect = span * span / area;
        let sweep = t1 - std::f64::consts::FRAC_PI_2;
        for mach in [0.0f64, 0.5] {
            let t = point_tables(&wing, t1, phi, mach, &o).unwrap();
            let n = wing.len();
            let lift = t.incidence[n];
            let b2 = 1.0 - mach * mach;
            let datcom = 2.0 * std::f64::consts::PI * aspect
                / (2.0 + (aspect * aspect * b2 * (1.0 + sweep.tan().powi(2) / b2) + 4.0).sqrt());
            let cla = lift / area;
            println!("M {mach}: lift slope {cla:.4} 1/rad, DATCOM {datcom:.4}");
            assert!(
                (cla - datcom).abs() <= 0.08 * datcom,
                "M {mach}: lift slope {cla} vs DATCOM {datcom}"
            );
            // Spanwise station of the centre of pressure along the span
            // axis: (M_x, M_y) = (y_B, -x_B) L, station = r . (cos t1, sin t1).
            let (mx, my) = (t.incidence[n + 1], t.incidence[n + 2]);
            let (x, y) = (-my / lift, mx / lift);
            let station = (x * t1.cos() + y * t1.sin()) / span;
            let elliptic = 4.0 / (3.0 * std::f64::consts::PI);
            println!("M {mach}: centre of pressure at {station:.4} of the span");
            // Sweep back moves the load outboard of the elliptic
            // loading's station, never beyond the uniform loading's 1/2.
            assert!(
                station > elliptic && station < 0.5,
                "M {mach}: centre of pressure at {station} of the span"
            );
        }
        let mach = 2.0;
        let t = point_tables(&wing, t1, phi, mach, &o).unwrap();
        let lift = t.incidence[wing.len()];
        let piston = 4.0 / mach * area;
        assert!((lift - piston).abs() <= 1e-6 * piston, "{lift} vs {piston}");
    }

    #[test]
    fn extras_at_a_grid_point_give_the_output_table_on_the_lag_states_of_q() {
        let db = built();
        let (p, o) = small();
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let (t1, phi, mach) = (db.theta1[0], db.phi[1], db.mach[1]);
        let t = point_tables(&wing, t1, phi, mach, &o).unwrap();
        let x = db.extras(t1, phi, mach);
        let q = db.rational(t1, phi, mach);
        assert_eq!(x.d.ncols(), q.lag_states());
        let rows = RationalAero {
            a0: x.a0,
            a1: x.a1,
            a2: x.a2,
            roots: q.roots.clone(),
            e: q.e.clone(),
            d: x.d,
        };
        let err = rational_fit_error(&rows, &o.k, &t.outputs);
        println!("output rows fit error {:.3} %", 100.0 * err);
        assert!(err <= 0.01, "{err}");
        // Exact at k = 0, and the incidence is the table's.
        assert!((rows.eval(0.0) - &t.outputs[0]).norm() <= 1e-12 * t.outputs[0].norm());
        for (a, b) in x.f_alpha.iter().chain(x.y_alpha.iter()).zip(&t.incidence) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-30));
        }
    }

    #[test]
    fn a_minimum_state_database_is_exact_at_k_zero_interpolates_and_round_trips() {
        let (p, mut o) = small();
        o.form = FitForm::MinimumState(MinStateOptions {
            states: 8,
            iterations: 4,
            final_iterations: 10,
        });
        let db = Database::build(&p, &o, &mut |_| {}).unwrap();
        assert!(db.lags.is_empty() && db.lag_states() == 8);
        assert!(db.roots.iter().all(|&r| r < 0.0));
        assert!(db.interpolate(db.theta1[0], db.phi[0], 0.0).is_none());
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let t = point_tables(&wing, db.theta1[0], db.phi[1], 0.5, &o).unwrap();
        let q = db.rational(db.theta1[0], db.phi[1], 0.5);
        assert!((q.eval(0.0) - &t.q[0]).norm() <= 1e-12 * t.q[0].norm());
        let err = rational_fit_error(&q, &o.k, &t.q);
        assert_eq!(err, db.points[db.index(0, 1, 1)].fit_error);
        // Halfway in phi: the average of the two points' Q (shared R, E).
        let (a, b) = (db.rational_at(0, 0, 0), db.rational_at(0, 1, 0));
        let mid = db.rational(db.theta1[0], 0.5 * (db.phi[0] + db.phi[1]), 0.0);
        for k in [0.05, 0.3] {
            let want = (a.eval(k) + b.eval(k)) * Complex64::new(0.5, 0.0);
            assert!((mid.eval(k) - &want).norm() <= 1e-12 * want.norm());
        }
        let piston = db.index(0, 0, 2);
        assert_eq!(db.points[piston].d.norm(), 0.0);
        assert_eq!(Database::from_bytes(&db.to_bytes()).unwrap(), db);
    }

    #[test]
    fn bytes_round_trip_and_damage_is_detected() {
        let db = built();
        let bytes = db.to_bytes();
        assert_eq!(&Database::from_bytes(&bytes).unwrap(), db);
        let mut bad = bytes.clone();
        let at = bad.len() / 2;
        bad[at] ^= 1;
        let e = Database::from_bytes(&bad).unwrap_err();
        assert!(e.contains("checksum"), "{e}");
        let mut old = bytes.clone();
        old[8] = 99;
        assert!(Database::from_bytes(&old).unwrap_err().contains("version"));
        assert!(Database::from_bytes(&bytes[..bytes.len() - 8]).is_err());
    }

    #[test]
    fn interpolation_is_exact_at_grid_points_and_linear_between() {
        let db = built();
        let a = db.interpolate(db.theta1[0], db.phi[1], 0.5).unwrap();
        assert_eq!(a, db.fit_at(0, 1, 1).unwrap());
        let mid = db
            .interpolate(db.theta1[0], 0.5 * (db.phi[0] + db.phi[1]), 0.0)
            .unwrap();
        let (x, y) = (db.fit_at(0, 0, 0).unwrap(), db.fit_at(0, 1, 0).unwrap());
        for c in 0..mid.coefficients.len() {
            let want = 0.5 * (&x.coefficients[c] + &y.coefficients[c]);
            assert!((&mid.coefficients[c] - want).norm() <= 1e-12 * x.coefficients[c].norm());
        }
    }

    #[test]
    fn the_hash_follows_the_shaping_parameters_only() {
        let (p, o) = small();
        let h = shape_hash(&p, &o);
        let mut q = p.clone();
        q.spring_k *= 2.0; // the fold spring does not shape the database
        assert_eq!(shape_hash(&q, &o), h);
        q.youngs_modulus *= 1.1;
        assert_ne!(shape_hash(&q, &o), h);
        let mut q = p.clone();
        q.inner_chord *= 1.01;
        assert_ne!(shape_hash(&q, &o), h);
    }

    #[test]
    fn missing_and_damaged_files_are_clear_errors() {
        let dir = std::env::temp_dir().join(format!("fw-db-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let e = load_or_build(Some(&dir), &Params::default(), &mut |_| {}).unwrap_err();
        assert!(matches!(e, DatabaseError::Missing(_)), "{e}");
        assert!(e.to_string().contains("foldwing database"));
        std::fs::write(
            dir.join(FILE_NAME),
            b"FWAERODB garbage that is long enough....",
        )
        .unwrap();
        let e = load_or_build(Some(&dir), &Params::default(), &mut |_| {}).unwrap_err();
        assert!(matches!(e, DatabaseError::Corrupted { .. }), "{e}");
        // A sound database of the right hash is taken as it is.
        // (Parameters of its own, so that the process-wide memory cache
        // holds nothing another test would take for the default database.)
        let p = Params {
            damping: 0.0123,
            ..Params::default()
        };
        let mut mine = built().clone();
        mine.hash = shape_hash(&p, &DatabaseOptions::for_params(&p));
        mine.write(&dir.join(FILE_NAME)).unwrap();
        let got = load_or_build(Some(&dir), &p, &mut |_| {}).unwrap();
        assert_eq!(*got, mine);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Whether the symmetric part of M - rho b^2 / 2 A2 has a Cholesky
    /// factor: the definition the density limit is checked against.
    fn positive_definite(m: &DMatrix<f64>, a2: &DMatrix<f64>, b: f64, rho: f64) -> bool {
        let mbar = m - a2 * (0.5 * rho * b * b);
        ((&mbar + mbar.transpose()) * 0.5).cholesky().is_some()
    }

    /// The density limit against its definition: Mbar's symmetric part
    /// has a Cholesky factor just below it and none just above, for a
    /// general (nonsymmetric) A2 and a mass with light directions; in
    /// closed form for A2 = alpha M (2 / (b^2 alpha)); infinite for an A2
    /// that adds mass.
    #[test]
    fn the_density_limit_is_where_mbar_stops_being_positive_definite() {
        let n = 6;
        let b = 0.025;
        let g = DMatrix::from_fn(n, n, |i, j| ((1 + 3 * i + 5 * j) as f64).sin());
        let m = &g * g.transpose() * 1e-3 + DMatrix::from_diagonal_element(n, n, 1e-7);
        let metric = MassMetric::new(&m, b).unwrap();
        let a2 = DMatrix::from_fn(n, n, |i, j| 40.0 * ((2 + i * i + 7 * j) as f64).cos());
        let limit = metric.density_limit(&a2);
        assert!(limit.is_finite() && limit > 0.0, "{limit}");
        assert!(positive_definite(&m, &a2, b, 0.999 * limit));
        assert!(!positive_definite(&m, &a2, b, 1.001 * limit));
        let alpha = 3.0e3;
        let closed = 2.0 / (b * b * alpha);
        let got = metric.density_limit(&(&m * alpha));
        assert!((got / closed - 1.0).abs() < 1e-9, "{got} against {closed}");
        assert_eq!(metric.density_limit(&(&m * -alpha)), f64::INFINITY);
    }

    /// The database built keeps Mbar positive definite beyond DENSITY_MAX
    /// (its limit, found at a grid point, is where the definition says);
    /// one grid point's A2 set to take mass away (alpha M: the limit 1
    /// kg/m^3 in closed form) is found, at that point, and the
    /// out-of-plane model refuses the database with a message that names
    /// the point and the limit.
    #[test]
    fn a_database_whose_apparent_mass_takes_the_mass_away_is_refused() {
        use crate::timedomain::outofplane::OutOfPlaneModel;
        let (p, o) = small();
        let db = built();
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let m = wing.mass().clone();
        let (limit, at) = db.apparent_mass_density(&m).unwrap();
        assert!(limit > DENSITY_MAX, "{limit} at {at:?}");
        // Some grid point's fitted A2 takes a little mass away: its limit
        // is where the definition says.
        let (t, f, mach) = at.expect("a finite limit");
        let a2 = &db.interpolate_point(t, f, mach).a[2];
        assert!(positive_definite(&m, a2, db.semichord, 0.999 * limit));
        assert!(!positive_definite(&m, a2, db.semichord, 1.001 * limit));
        let mut bad = db.clone();
        let k = bad.index(0, 1, 1);
        bad.points[k].a[2] = &m * (2.0 / (db.semichord * db.semichord));
        let (limit, at) = bad.apparent_mass_density(&m).unwrap();
        assert!((limit - 1.0).abs() < 1e-9, "{limit}");
        assert_eq!(at, Some((o.theta1[0], o.phi[1], o.mach[1])));
        let err = OutOfPlaneModel::new(wing, Arc::new(bad)).unwrap_err();
        assert!(
            err.contains("phi = 180.0 deg, Mach 0.5") && err.contains("rho = 1.000 kg/m^3"),
            "{err}"
        );
    }

    /// Where the table leaves A2 undetermined: the searched 8 lags (as
    /// `foldwing database --lags 8 --lag-evaluations 300 --minimax 10 --k`
    /// SEARCHED_K found them) at theta1 = 90 deg, phi = 0, Mach 0.95 fit
    /// an A2 that takes more than the wing's mass away below sea-level
    /// density (Mbar's symmetric part has no Cholesky factor at 1.224
    /// kg/m^3; the FMU's state diverged there in tests/threads.rs). The
    /// bounded fit drops it (A2 = 0, Mbar = M), keeps A0 = Q(0), and fits
    /// the rest again to within a small multiple of the plain fit's
    /// error. (Slow in debug: one doublet-lattice point at 17 k.)
    #[test]
    #[ignore]
    fn the_bounded_fit_keeps_the_apparent_mass_physical_where_the_table_does_not() {
        let p = Params::default();
        let o = DatabaseOptions {
            k: SEARCHED_K.to_vec(),
            ..DatabaseOptions::for_params(&p)
        };
        let wing = WingStructure::new(&p, &o.wing).unwrap();
        let m = wing.mass().clone();
        let deg = std::f64::consts::PI / 180.0;
        let t = point_tables(&wing, 90.0 * deg, 0.0, 0.95, &o).unwrap();
        let b = t.semichord;
        let lags = [
            0.0555, 0.2365, 0.2493, 0.2657, 0.3349, 0.4079, 0.4289, 0.4688,
        ];
        let metric = MassMetric::new(&m, b).unwrap();
        let plain = roger_point(&o.k, &t.q, &lags, false, 10, None).unwrap();
        let before = metric.density_limit(&plain.0[2]);
        assert!(before < 1.224, "{before}");
        assert!(!positive_definite(&m, &plain.0[2], b, 1.224));
        let ((a, d), refit) = bounded_roger_point(&o.k, &t.q, &lags, false, 10, &metric).unwrap();
        assert_eq!(refit, Refit::WithoutA2 { before });
        assert_eq!(a[2].amax(), 0.0);
        assert_eq!(a[0], t.q[0].map(|z| z.re));
        let (roots, e) = roger_form(&lags, m.nrows());
        let error = |a: [DMatrix<f64>; 3], d: DMatrix<f64>| {
            let pt = GridPoint {
                a,
                d,
                out_a: std::array::from_fn(|_| DMatrix::zeros(0, m.nrows())),
                out_d: DMatrix::zeros(0, roots.len()),
                incidence: DVector::zeros(m.nrows()),
                out_incidence: DVector::zeros(0),
                fit_error: 0.0,
                output_fit_error: 0.0,
            };
            rational_fit_error(&point_q(&pt, &roots, &e), &o.k, &t.q)
        };
        let (plain_err, err) = (error(plain.0, plain.1), error(a, d));
        println!(
            "plain fit: error {:.2} %, Mbar positive definite up to {before:.3} kg/m^3; without A2: error {:.2} %",
            100.0 * plain_err,
            100.0 * err
        );
        assert!(err < 3.0 * plain_err, "{err} against {plain_err}");
    }
}
