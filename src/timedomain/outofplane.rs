//! The out-of-plane aeroelastic motion of the folding wing in the time
//! domain, as the FMU integrates it over one communication step (MODEL.md
//! section 3, paper eq. 45 to 51).
//!
//! States `x = (q, q', x_L)`: the structure's fixed coordinates q
//! ([`WingStructure`], 31 by default), their rates, and the N_L aerodynamic
//! lag states of the general rational form ([`RationalAero`]): 2 n + N_L
//! states ([`statespace::assemble_rational`]).
//!
//! **Schedule.** The matrices depend on the configuration (theta1, phi), the
//! Mach number V / a, V and rho. Over one step they are frozen at a
//! [`Schedule`]: the inputs V, rho and a of the communication point, and the
//! configuration at the middle of the step (the mean of its start and end:
//! the deployment is advanced first, see the FMU model). The large motion
//! drives the schedule; the out-of-plane motion does not feed back into it
//! (it is small: its inertia and aerodynamic couplings into theta1 and phi
//! are of second order, MODEL.md section 3).
//!
//! **Integration.** With the schedule and the forcing f held over the step
//! (FMI's inputs are held), the step is exact:
//! `x(t + h) = exp(A h) x(t) + int_0^h exp(A s) ds B f`, both from one
//! exponential of the augmented matrix `[[A, B], [0, 0]] h` (Van Loan
//! 1978). No numerical damping whatever h, and the result does not depend
//! on how a span of constant coefficients is cut into steps. The pair is
//! cached and recomputed only when h or the schedule changes beyond the
//! schedule tolerance; within it the step is corrected to the current
//! schedule by exponential time differencing ([`Correction`]: by default
//! the state over the step is a cubic Hermite form, [`CUBIC`]; with
//! [`STIFF`] the stiff pairs' free motion is exponentiated at the current
//! schedule besides, [`StiffPairs`]; ETD2RK's linear one as an option).
//!
//! **Forcing** (generalized forces, N or N.m per coordinate):
//! - the steady incidence alpha: `q_d alpha Q_alpha` with Q_alpha the
//!   database's steady generalized forces of a uniform downwash w / V = 1;
//! - the missile's motion: each mass element at r (in the wing plane, frame
//!   B) with in-plane velocity v relative to B feels the out-of-plane
//!   inertial load per unit mass
//!   `-(f_z + w_z (w_x x + w_y y) + 2 (w_x v_y - w_y v_x))`
//!   (f the specific force of O1, w the missile's rate, held over the step:
//!   the angular acceleration of the missile is not an input and is taken
//!   as zero). Its generalized forces come from the first mass moments of
//!   the coordinates' shapes ([`MassRows`]). Terms in w^2 times the
//!   deflection itself (a stiffness change of order |w|^2 against the
//!   structure's omega^2 > 4e5 1/s^2) are neglected.

use super::database::{Database, GridPoint, DENSITY_MAX};
use super::gemv::{gemv, gemv_rows};
use super::lu::SmallLu;
use super::rational::RationalAero;
use super::statespace::{
    assemble_rational, balance, exponential, exponential_augmented, real_modes, RealModes,
    StateSpace, Structure,
};
use crate::model::geometry::Configuration;
use crate::structure::legendre::gauss_legendre;
use crate::structure::{PlateId, WingStructure};
use nalgebra::{DMatrix, DVector, Vector3};
use num_complex::Complex64;
use std::cell::RefCell;
use std::sync::Arc;

/// The Mach band in which the database bridges the doublet lattice and
/// piston theory (an engineering approximation, MODEL.md section 3).
pub const TRANSONIC_BAND: (f64, f64) = (0.95, 1.2);

/// Relative difference below which two step sizes share one
/// discretization.
pub const STEP_MATCH: f64 = 1e-9;

/// First mass moments of the coordinates' shapes on one plate, in the
/// plate's local axes (s along its span from its origin, c across it):
/// `m0_i = int rho t phi_i dA`, `ms_i = int rho t s phi_i dA`,
/// `mc_i = int rho t c phi_i dA` (kg, kg.m per unit coordinate).
#[derive(Clone, Debug, PartialEq)]
pub struct MassRows {
    pub m0: DVector<f64>,
    pub ms: DVector<f64>,
    pub mc: DVector<f64>,
}

impl MassRows {
    /// By Gauss–Legendre quadrature, exact for the polynomial shapes (the
    /// shapes have the plate's Legendre degrees; one more for s or c).
    pub fn of_plate(wing: &WingStructure, plate: PlateId) -> MassRows {
        let (span, chord, areal) = match plate {
            PlateId::Inner => (
                wing.inner.plate.span,
                wing.inner.plate.chord,
                wing.inner.plate.areal_mass,
            ),
            PlateId::Outer => (
                wing.outer.plate.span,
                wing.outer.plate.chord,
                wing.outer.plate.areal_mass,
            ),
        };
        let (xs, ws) = gauss_legendre(wing.options.degree_span / 2 + 2);
        let (xc, wc) = gauss_legendre(wing.options.degree_chord / 2 + 2);
        let n = wing.len();
        let mut r = MassRows {
            m0: DVector::zeros(n),
            ms: DVector::zeros(n),
            mc: DVector::zeros(n),
        };
        for (a, wa) in xs.iter().zip(&ws) {
            let s = 0.5 * span * (a + 1.0);
            for (b, wb) in xc.iter().zip(&wc) {
                let c = 0.5 * chord * b;
                let w = wa * wb * 0.25 * span * chord * areal;
                let row = wing.local_rows(plate, s, c).w;
                r.m0.axpy(w, &row, 1.0);
                r.ms.axpy(w * s, &row, 1.0);
                r.mc.axpy(w * c, &row, 1.0);
            }
        }
        r
    }
}

/// What the model is built from once per instance: the structure and the
/// database in its coordinates.
#[derive(Debug)]
pub struct OutOfPlaneModel {
    pub structure: WingStructure,
    pub database: Arc<Database>,
    inner: MassRows,
    outer: MassRows,
    /// Row of w at the outer tip's trailing corner (s = l2, c = +c2/2: the
    /// corner downstream once deployed).
    tip: DVector<f64>,
    /// The modal reduction q = T eta (n x m, `aeroelastic.modes`), None
    /// for the structure's own coordinates; `database`, the mass rows and
    /// the tip row are then in eta.
    basis: Option<DMatrix<f64>>,
    /// The rows of alpha1 = q_0 and beta1 = q_1 (the root coordinates) in
    /// the model's coordinates (with `basis`).
    root_rows: Option<[DVector<f64>; 2]>,
    /// The request the basis was built for: (the deployed wing's modes,
    /// the folded wing's modes added) ([`Self::reduced_folded`]); (0, 0)
    /// unreduced.
    reduction: (usize, usize),
    /// The `k` of [`Self::with_lag_coordinates`] (0: every coordinate's
    /// lag states).
    lag_coordinates: usize,
    /// The last [`Self::structure_at`] (its (theta1, phi) bits): a step's
    /// discretization, its correction and the output maps each ask for
    /// the same configuration, and C(phi), Caughey's damping, costs a
    /// symmetric eigenproblem of the full structure each time (a function
    /// of the key: reused or not, the same bits).
    structure_cache: std::sync::Mutex<Option<((u64, u64), Structure)>>,
}

impl OutOfPlaneModel {
    /// Check that the database is in the structure's coordinates and that
    /// its apparent mass keeps Mbar = M - rho b^2 / 2 A2 positive definite
    /// for every density the FMU takes ([`Database::apparent_mass_density`]:
    /// beyond it the kinetic energy is indefinite, and in the case found
    /// the state diverged within a few steps).
    pub fn new(structure: WingStructure, database: Arc<Database>) -> Result<Self, String> {
        if database.n != structure.len() {
            return Err(format!(
                "the aerodynamic database has {} coordinates, the structure {}: they were not built with the same options",
                database.n,
                structure.len()
            ));
        }
        if let (limit, Some((t, f, mach))) = database.apparent_mass_density(structure.mass())? {
            if limit <= DENSITY_MAX {
                return Err(format!(
                    "the aerodynamic database's apparent mass A2 at theta1 = {:.1} deg, phi = {:.1} deg, Mach {mach} keeps Mbar = M - rho b^2/2 A2 positive definite only up to rho = {limit:.3} kg/m^3, below the {DENSITY_MAX} kg/m^3 the rho input takes (the kinetic energy turns indefinite and the out-of-plane state may diverge): rebuild it with this version's `foldwing database`, which fits such points of Roger's form again without A2 (delete any cached copy, aero-<hash>.db under ~/.cache/foldwing or $FOLDWING_CACHE; a minimum-state database needs other settings)",
                    t.to_degrees(),
                    f.to_degrees()
                ));
            }
        }
        let inner = MassRows::of_plate(&structure, PlateId::Inner);
        let outer = MassRows::of_plate(&structure, PlateId::Outer);
        let p = &structure.params;
        let tip = structure
            .local_rows(PlateId::Outer, p.outer_span, 0.5 * p.outer_chord)
            .w;
        Ok(OutOfPlaneModel {
            structure,
            database,
            inner,
            outer,
            tip,
            basis: None,
            root_rows: None,
            reduction: (0, 0),
            lag_coordinates: 0,
            structure_cache: Default::default(),
        })
    }

    /// The model reduced to the `modes` lowest mass-normalized normal modes
    /// of K at the deployed configuration (phi = lock.phi; the structure
    /// does not depend on theta1): q = T eta with one fixed basis T, so
    /// that the states stay continuous while the wing opens. Every matrix
    /// in q is projected (M, C(phi), K(phi) as T^T X T, the database's
    /// grid points once here ([`Database::project`]), the mass, tip and
    /// point rows as rows T, the forces as T^T g), and the outputs read q =
    /// T eta. A Ritz projection: valid at every configuration, exact for
    /// the retained modes at the deployed one and less accurate the
    /// further the fold angle is from it. `modes` = 0 is [`Self::new`]
    /// (no reduction); it may not exceed the structure's coordinates.
    pub fn reduced(
        structure: WingStructure,
        database: Arc<Database>,
        modes: usize,
    ) -> Result<Self, String> {
        if modes == 0 {
            return Self::new(structure, database);
        }
        let n = structure.len();
        if modes > n {
            return Err(format!(
                "aeroelastic.modes = {modes}: the structure has {n} coordinates (allowed 0, no reduction, or 1 to {n})"
            ));
        }
        let t = structure
            .normal_modes(structure.params.lock_phi, modes)
            .map_err(|e| e.to_string())?
            .shapes;
        if t.ncols() != modes {
            return Err(format!(
                "aeroelastic.modes = {modes}: only {} normal modes found",
                t.ncols()
            ));
        }
        Self::on_basis(structure, database, t)
    }

    /// [`Self::reduced`] with the basis augmented by the `folded` lowest
    /// normal modes of the folded wing (phi = 0), mass-orthonormalized
    /// against the deployed ones ([`Self::augmented_basis`]): the
    /// deployed modes alone represent the folded wing's deflections badly
    /// (docs/timedomain.md, "Modal reduction"). `folded` = 0 is
    /// [`Self::reduced`]; without deployed modes (`modes` = 0) there is no
    /// reduction and `folded` is ignored.
    pub fn reduced_folded(
        structure: WingStructure,
        database: Arc<Database>,
        modes: usize,
        folded: usize,
    ) -> Result<Self, String> {
        if modes == 0 || folded == 0 {
            return Self::reduced(structure, database, modes);
        }
        let n = structure.len();
        if modes > n || folded > n {
            return Err(format!(
                "aeroelastic.modes = {modes}, aeroelastic.folded_modes = {folded}: the structure has {n} coordinates (allowed 0 to {n} each)"
            ));
        }
        let t = Self::augmented_basis(&structure, modes, &[(0.0, folded)])?;
        let mut m = Self::on_basis(structure, database, t)?;
        m.reduction = (modes, folded);
        Ok(m)
    }

    /// The request the model's basis was built for: (deployed modes,
    /// folded modes added); (0, 0) without a reduction.
    pub fn reduction(&self) -> (usize, usize) {
        self.reduction
    }

    /// A Ritz basis of the deployed wing's `modes` lowest normal modes
    /// augmented by the `count` lowest at each fold angle `phi` (rad) of
    /// `extra`, mass-orthonormalized in that order (modified Gram-Schmidt
    /// in the M inner product; vectors that the earlier ones span to 1e-8
    /// are dropped): for [`Self::on_basis`].
    pub fn augmented_basis(
        structure: &WingStructure,
        modes: usize,
        extra: &[(f64, usize)],
    ) -> Result<DMatrix<f64>, String> {
        let m = structure.mass();
        let mut cols: Vec<DVector<f64>> = Vec::new();
        let mut sets = vec![(structure.params.lock_phi, modes)];
        sets.extend_from_slice(extra);
        for (phi, count) in sets {
            let shapes = structure
                .normal_modes(phi, count)
                .map_err(|e| e.to_string())?
                .shapes;
            for v in shapes.column_iter() {
                let mut v = v.into_owned();
                let before = (v.transpose() * m * &v)[(0, 0)].sqrt();
                for _ in 0..2 {
                    for c in &cols {
                        let a = (c.transpose() * m * &v)[(0, 0)];
                        v.axpy(-a, c, 1.0);
                    }
                }
                let norm = (v.transpose() * m * &v)[(0, 0)].sqrt();
                if norm > 1e-8 * before {
                    cols.push(v / norm);
                }
            }
        }
        Ok(DMatrix::from_columns(&cols))
    }

    /// The model in the coordinates eta of q = T eta for any Ritz basis
    /// `t` (n x m, full column rank; mass-normalized normal modes in
    /// [`Self::reduced`]).
    pub fn on_basis(
        structure: WingStructure,
        database: Arc<Database>,
        t: DMatrix<f64>,
    ) -> Result<Self, String> {
        let full = Self::new(structure, database)?;
        if t.nrows() != full.structure.len() || t.ncols() == 0 {
            return Err(format!(
                "the basis is {} x {}, the structure has {} coordinates",
                t.nrows(),
                t.ncols(),
                full.structure.len()
            ));
        }
        let tt = t.transpose();
        let rows = |r: &MassRows| MassRows {
            m0: &tt * &r.m0,
            ms: &tt * &r.ms,
            mc: &tt * &r.mc,
        };
        Ok(OutOfPlaneModel {
            database: Arc::new(full.database.project(&t)),
            inner: rows(&full.inner),
            outer: rows(&full.outer),
            tip: &tt * &full.tip,
            root_rows: Some([t.row(0).transpose(), t.row(1).transpose()]),
            reduction: (t.ncols(), 0),
            lag_coordinates: 0,
            basis: Some(t),
            structure: full.structure,
            structure_cache: Default::default(),
        })
    }

    /// The model with the aerodynamic lag states of only its first `k`
    /// coordinates (`aeroelastic.lag_modes`: the lowest k modes of a
    /// reduction; 0, or k at least the coordinates, keeps all): the lag
    /// states driven by the other coordinates' rates are dropped, with
    /// their columns of D ([`Database::keep_lags`]); A0, A1 and A2 stay,
    /// so the fit stays exact at k = 0. Meant for the modes above the
    /// fitted reduced frequencies (at m = 10 the six of 946 to 2465 Hz
    /// have k = omega b / V of 1 to 3 at 250 m/s, beyond the fit's 0.5:
    /// their lag terms there are the fit's extrapolation). Only on a
    /// reduced model (the structure's own coordinates are not ordered by
    /// frequency) and on Roger's layout, where each lag state follows one
    /// coordinate: otherwise an error.
    pub fn with_lag_coordinates(mut self, k: usize) -> Result<Self, String> {
        let n = self.database.n;
        if self.lag_coordinates != 0 {
            return Err(format!(
                "the out-of-plane model keeps the lag states of {} coordinates already",
                self.lag_coordinates
            ));
        }
        if k == 0 || k >= n {
            self.lag_coordinates = 0;
            return Ok(self);
        }
        if self.basis.is_none() {
            return Err(format!(
                "aeroelastic.lag_modes = {k} needs a modal reduction (aeroelastic.modes > 0): the lag states are kept for the lowest k modes"
            ));
        }
        let e = &self.database.e;
        let single = (0..e.nrows()).all(|l| e.row(l).iter().filter(|v| **v != 0.0).count() <= 1);
        if self.database.lags.is_empty() || !single {
            return Err(format!(
                "aeroelastic.lag_modes = {k} needs a database in Roger's form (each lag state driven by one coordinate); this one is in the general (minimum-state) form"
            ));
        }
        let keep: Vec<usize> = (0..e.nrows())
            .filter(|&l| (k..n).all(|j| e[(l, j)] == 0.0))
            .collect();
        self.database = Arc::new(self.database.keep_lags(&keep));
        self.lag_coordinates = k;
        Ok(self)
    }

    /// The k of [`Self::with_lag_coordinates`] (0: all).
    pub fn lag_coordinates(&self) -> usize {
        self.lag_coordinates
    }

    /// The modes of the reduction (0: none, the structure's coordinates).
    pub fn modes(&self) -> usize {
        self.basis.as_ref().map_or(0, |t| t.ncols())
    }

    /// The reduction's basis T (q = T eta), None without a reduction.
    pub fn basis(&self) -> Option<&DMatrix<f64>> {
        self.basis.as_ref()
    }

    /// The structure's coordinates q (n) of the model's coordinates `c`
    /// (m with a reduction, else n): q = T eta.
    pub fn structural(&self, c: DVector<f64>) -> DVector<f64> {
        match &self.basis {
            Some(t) => t * c,
            None => c,
        }
    }

    /// Rows of w, dw/ds, dw/dc at the local point (s, c) of `plate` over
    /// the model's coordinates.
    pub fn local_rows(&self, plate: PlateId, s: f64, c: f64) -> crate::structure::plate::PointRows {
        let r = self.structure.local_rows(plate, s, c);
        match &self.basis {
            Some(t) => {
                let tt = t.transpose();
                crate::structure::plate::PointRows {
                    w: &tt * r.w,
                    w_s: &tt * r.w_s,
                    w_c: &tt * r.w_c,
                }
            }
            None => r,
        }
    }

    /// Number of the model's structural coordinates: n, or the modes m of
    /// the reduction.
    pub fn coordinates(&self) -> usize {
        match &self.basis {
            Some(t) => t.ncols(),
            None => self.structure.len(),
        }
    }

    /// Number of states 2 n + N_L.
    pub fn states(&self) -> usize {
        2 * self.coordinates() + self.database.rational(0.0, 0.0, 0.0).lag_states()
    }

    /// The aerodynamics at the schedule (interpolated in the database).
    pub fn aero(&self, s: &Schedule) -> RationalAero {
        self.database.rational(s.theta1, s.phi, s.mach())
    }

    /// The state-space model at the schedule (the same assembly as
    /// [`assemble_rational`] with the structure's M, C(phi), K(phi)).
    pub fn state_space(&self, s: &Schedule) -> Result<(StateSpace, RationalAero), String> {
        let st = self.structure_at(s.theta1, s.phi)?;
        let aero = self.aero(s);
        let ss = assemble_rational(&st, &aero, self.database.semichord, s.speed, s.density);
        Ok((ss, aero))
    }

    /// The structure's M, C(phi), K(phi) at the configuration, in the
    /// model's coordinates (T^T X T with a reduction).
    pub fn structure_at(&self, theta1: f64, phi: f64) -> Result<Structure, String> {
        let key = (theta1.to_bits(), phi.to_bits());
        let cache = || {
            self.structure_cache
                .lock()
                .unwrap_or_else(|e| e.into_inner())
        };
        if let Some((k, st)) = &*cache() {
            if *k == key {
                return Ok(st.clone());
            }
        }
        let st = self.structure_uncached(theta1, phi)?;
        *cache() = Some((key, st.clone()));
        Ok(st)
    }

    fn structure_uncached(&self, theta1: f64, phi: f64) -> Result<Structure, String> {
        let m = self
            .structure
            .matrices(theta1, phi)
            .map_err(|e| e.to_string())?;
        Ok(match &self.basis {
            Some(t) => {
                let tt = t.transpose();
                Structure {
                    mass: &tt * m.mass * t,
                    damping: &tt * m.damping * t,
                    stiffness: &tt * m.stiffness * t,
                }
            }
            None => Structure {
                mass: m.mass,
                damping: m.damping,
                stiffness: m.stiffness,
            },
        })
    }

    /// alpha1 and beta1 (the root coordinates q_0, q_1) of the model's
    /// coordinates `q`.
    fn root_angles(&self, q: &nalgebra::DVectorView<f64>) -> (f64, f64) {
        match &self.root_rows {
            Some([a, b]) => (a.dot(q), b.dot(q)),
            None => (q[0], q[1]),
        }
    }

    /// The rows of q'' and the lag rates at the schedule ([`Accel`]), with
    /// the structure `st` at its configuration: the same terms as
    /// [`assemble_rational`], not multiplied out.
    fn accel(&self, s: &Schedule, st: &Structure) -> Result<Accel, String> {
        let db = &self.database;
        let pt = db.interpolate_point(s.theta1, s.phi, s.mach());
        let b = db.semichord;
        let (v, rho) = (s.speed, s.density);
        let qd = 0.5 * rho * v * v;
        let mbar = &st.mass - &pt.a[2] * (0.5 * rho * b * b);
        let n = st.mass.nrows();
        let nl = pt.d.ncols();
        let mut rows = DMatrix::zeros(n, 2 * n + nl);
        rows.columns_mut(0, n)
            .copy_from(&(&pt.a[0] * qd - &st.stiffness));
        rows.columns_mut(n, n)
            .copy_from(&(&pt.a[1] * (0.5 * rho * v * b) - &st.damping));
        rows.columns_mut(2 * n, nl).copy_from(&(&pt.d * qd));
        let rows_t = rows.transpose();
        let Some(lu) = SmallLu::new(&mbar) else {
            return Err("the aerodynamic apparent mass leaves M singular".into());
        };
        Ok(Accel {
            schedule: *s,
            minv: lu.inverse(),
            mbar,
            lu,
            inverse_work: Vec::new(),
            work: RefCell::new(vec![0.0; n]),
            rows_t,
            lag: DVector::from_iterator(db.roots.len(), db.roots.iter().map(|r| r * v / b)),
            f_alpha: pt.incidence,
            out_a: pt.out_a,
            out_d: pt.out_d,
            out_alpha: pt.out_incidence,
            moments: self.mass_moment_rows(s),
        })
    }

    /// [`Self::accel`] into `acc` (an [`Accel`] of this model at another
    /// schedule), reusing its storage and the interpolation buffer `pt`
    /// (filled at the first call): the same operations, the same bits. The
    /// mass-moment rows are kept when the configuration (theta1, phi) is
    /// the same bits as `acc`'s. On an error `acc` is left unusable (the
    /// caller drops it).
    fn accel_into(
        &self,
        s: &Schedule,
        st: &Structure,
        pt: &mut Option<GridPoint>,
        acc: &mut Accel,
    ) -> Result<(), String> {
        let db = &self.database;
        let pt = match pt {
            Some(p) => {
                db.interpolate_point_into(s.theta1, s.phi, s.mach(), p);
                p
            }
            None => pt.insert(db.interpolate_point(s.theta1, s.phi, s.mach())),
        };
        let b = db.semichord;
        let (v, rho) = (s.speed, s.density);
        let qd = 0.5 * rho * v * v;
        // Elementwise as `X - Y * c` of [`Self::accel`] (its negative,
        // `Y * c - X`, the same bits with the sign), into the transpose's
        // rows `o..` (column j of X and Y: the row j of the transpose).
        let n = st.mass.nrows();
        let ns = acc.rows_t.nrows();
        let t = acc.rows_t.as_mut_slice();
        let mut minus = |o: usize, x: &DMatrix<f64>, y: &DMatrix<f64>, c: f64| {
            let columns = x
                .as_slice()
                .chunks_exact(n)
                .zip(y.as_slice().chunks_exact(n));
            for (j, (xc, yc)) in columns.enumerate() {
                for (i, (x, y)) in xc.iter().zip(yc).enumerate() {
                    t[i * ns + o + j] = y * c - x;
                }
            }
        };
        minus(0, &st.stiffness, &pt.a[0], qd);
        minus(n, &st.damping, &pt.a[1], 0.5 * rho * v * b);
        for (j, dc) in pt.d.as_slice().chunks_exact(n).enumerate() {
            for (i, d) in dc.iter().enumerate() {
                t[i * ns + 2 * n + j] = d * qd;
            }
        }
        let cm = 0.5 * rho * b * b;
        for ((o, m), a2) in acc
            .mbar
            .as_mut_slice()
            .iter_mut()
            .zip(st.mass.as_slice())
            .zip(pt.a[2].as_slice())
        {
            *o = m - a2 * cm;
        }
        if !acc.lu.factor(&acc.mbar) {
            return Err("the aerodynamic apparent mass leaves M singular".into());
        }
        acc.lu.inverse_into(&mut acc.minv, &mut acc.inverse_work);
        for (o, r) in acc.lag.iter_mut().zip(db.roots.iter()) {
            *o = r * v / b;
        }
        std::mem::swap(&mut acc.f_alpha, &mut pt.incidence);
        std::mem::swap(&mut acc.out_a, &mut pt.out_a);
        std::mem::swap(&mut acc.out_d, &mut pt.out_d);
        std::mem::swap(&mut acc.out_alpha, &mut pt.out_incidence);
        let same_cfg = acc.schedule.theta1.to_bits() == s.theta1.to_bits()
            && acc.schedule.phi.to_bits() == s.phi.to_bits();
        if !same_cfg {
            acc.moments = self.mass_moment_rows(s);
        }
        acc.schedule = *s;
        Ok(())
    }

    /// Rows of int rho w, int x rho w, int y rho w over q at the
    /// configuration (frame B).
    fn mass_moment_rows(&self, s: &Schedule) -> [DVector<f64>; 3] {
        let n = self.coordinates();
        let cfg = Configuration::new(&self.structure.params, s.theta1, s.phi);
        let mut m0 = DVector::zeros(n);
        let mut mx = DVector::zeros(n);
        let mut my = DVector::zeros(n);
        for (rows, pp) in [(&self.inner, &cfg.inner), (&self.outer, &cfg.outer)] {
            let (e, nrm) = (pp.span_dir(), pp.chord_dir());
            m0 += &rows.m0;
            mx += &rows.m0 * pp.origin.x + &rows.ms * e.x + &rows.mc * nrm.x;
            my += &rows.m0 * pp.origin.y + &rows.ms * e.y + &rows.mc * nrm.y;
        }
        [m0, mx, my]
    }

    /// The outputs (as [`Self::output_maps`] gives them) evaluated at the
    /// state `x` and generalized forces `g` with the terms of `at` (its
    /// schedule `s`), without forming the maps: what a corrected step
    /// reads, at the current schedule, for the cost of one q''.
    fn outputs_direct(
        &self,
        at: &Accel,
        s: &Schedule,
        x: &DVector<f64>,
        g: &DVector<f64>,
        incidence: f64,
        (qa, row): (&mut DVector<f64>, &mut Vec<f64>),
    ) -> [f64; OUTPUTS] {
        let n = self.coordinates();
        let nl = at.lag.len();
        at.apply(x, Some(g), qa);
        let b = self.database.semichord;
        let qdyn = s.dynamic_pressure();
        let c1 = 0.5 * s.density * s.speed * b;
        let c2 = 0.5 * s.density * b * b;
        let (q, qdot) = (x.rows(0, n), x.rows(n, n));
        let qa = &*qa;
        let air: [f64; 3] = std::array::from_fn(|a| {
            let mut v = qdyn * row_dot(&at.out_a[0], a, &q, row)
                + c1 * row_dot(&at.out_a[1], a, &qdot, row)
                + c2 * row_dot(&at.out_a[2], a, &qa.rows(0, n), row);
            if nl > 0 {
                v += qdyn * row_dot(&at.out_d, a, &x.rows(2 * n, nl), row);
            }
            v + qdyn * at.out_alpha[a] * incidence
        });
        let [m0, mx, my] = &at.moments;
        let p = &self.structure.params;
        let mut y = [0.0; OUTPUTS];
        let (alpha1, beta1) = self.root_angles(&q);
        y[0] = alpha1;
        y[1] = self.root_angles(&qdot).0;
        y[2] = beta1;
        y[3] = self.tip.dot(&q);
        y[4] = air[0];
        y[5] = air[0] - m0.dot(qa);
        y[6] = air[1] - my.dot(qa);
        y[7] = air[2] + mx.dot(qa);
        y[8] = p.torsion_k * alpha1;
        y[9] = p.flap_k
            * (1.0 + 6.0 * p.flap_eta * self.structure.options.flap_deflection.powi(2))
            * beta1;
        y
    }

    /// The generalized forces of the missile's motion at the schedule's
    /// configuration, with in-plane rates (theta1', phi') (see the module
    /// docs).
    pub fn inertial_forces(&self, s: &Schedule, f: &Forcing) -> DVector<f64> {
        let mut out = DVector::zeros(self.coordinates());
        self.inertial_forces_into(s, f, &mut out);
        out
    }

    /// [`Self::inertial_forces`] into `out` (length n), without allocating:
    /// element by element, in the same order of operations.
    pub fn inertial_forces_into(&self, s: &Schedule, f: &Forcing, out: &mut DVector<f64>) {
        let cfg = Configuration::new(&self.structure.params, s.theta1, s.phi);
        let [wx, wy, wz] = f.body_rate;
        let fz = f.specific_force_z;
        let o2 = cfg.outer.origin;
        let rate_outer = f.theta1_dot - f.phi_dot;
        out.fill(0.0);
        for (rows, pp, plate) in [
            (&self.inner, &cfg.inner, PlateId::Inner),
            (&self.outer, &cfg.outer, PlateId::Outer),
        ] {
            let (e, nrm) = (pp.span_dir(), pp.chord_dir());
            // In-plane velocity v = v0 + rate ez x (r - r0).
            let (v0, r0, rate) = match plate {
                PlateId::Inner => (Vector3::zeros(), Vector3::zeros(), f.theta1_dot),
                PlateId::Outer => (Vector3::z().cross(&o2) * f.theta1_dot, o2, rate_outer),
            };
            for i in 0..out.len() {
                let (m0, ms, mc) = (rows.m0[i], rows.ms[i], rows.mc[i]);
                // int rho phi x dA and int rho phi y dA, frame B.
                let mx = m0 * pp.origin.x + ms * e.x + mc * nrm.x;
                let my = m0 * pp.origin.y + ms * e.y + mc * nrm.y;
                // int rho phi v_x = v0x m0 - rate (my - r0y m0), v_y likewise.
                let mvx = m0 * v0.x - (my - m0 * r0.y) * rate;
                let mvy = m0 * v0.y + (mx - m0 * r0.x) * rate;
                out[i] -= m0 * fz + (mx * wx + my * wy) * wz + (mvy * wx - mvx * wy) * 2.0;
            }
        }
    }
}

/// Row `r` of `m` dotted with `v`: the row copied into `buf` (grown once)
/// and summed as nalgebra's `row(r).transpose().dot(v)` sums it, without
/// that owned transpose's allocation.
fn row_dot(m: &DMatrix<f64>, r: usize, v: &nalgebra::DVectorView<f64>, buf: &mut Vec<f64>) -> f64 {
    buf.clear();
    buf.extend(m.row(r).iter());
    nalgebra::DVectorView::from_slice(buf, buf.len()).dot(v)
}

/// What the matrices of a step are frozen at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schedule {
    /// rad.
    pub theta1: f64,
    /// rad.
    pub phi: f64,
    /// Flight speed V, m/s.
    pub speed: f64,
    /// Air density, kg/m^3.
    pub density: f64,
    /// Speed of sound, m/s.
    pub sound_speed: f64,
}

impl Schedule {
    pub fn mach(&self) -> f64 {
        self.speed / self.sound_speed
    }

    /// Whether matrices computed at `self` serve for `other`: the fold and
    /// inner angles within `tol` rad, V, rho and the Mach number within the
    /// relative `tol` (tol = 0: the same schedule). The angles and the Mach
    /// number are compared where the database clamps them: the structure
    /// does not depend on theta1, and the aerodynamics do not below the
    /// grid's first theta1, so the stowed wing keeps one discretization
    /// (`clamp_theta1`; the output maps need the actual theta1, which
    /// places the masses).
    pub(crate) fn serves(
        &self,
        other: &Schedule,
        db: &Database,
        tol: f64,
        clamp_theta1: bool,
    ) -> bool {
        let clamp = |grid: &[f64], x: f64| x.clamp(grid[0], grid[grid.len() - 1]);
        let t1 = |x: f64| {
            if clamp_theta1 {
                clamp(&db.theta1, x)
            } else {
                x
            }
        };
        let near = |a: f64, b: f64, scale: f64| (a - b).abs() <= tol * scale;
        let rel = |a: f64, b: f64| a == b || near(a, b, a.abs().max(b.abs()));
        near(t1(self.theta1), t1(other.theta1), 1.0)
            && near(self.phi, other.phi, 1.0)
            && rel(self.speed, other.speed)
            && rel(self.density, other.density)
            && rel(clamp(&db.mach, self.mach()), clamp(&db.mach, other.mach()))
    }

    /// Where a new discretization is placed when the schedule `self` has
    /// left the tolerance `tol` of the cached one at `old`: ahead of it,
    /// V, rho and the speed of sound carried on by [`AHEAD`] times their
    /// move from `old`, so that, the motion going on, the new one serves
    /// from `self` to about 1 + AHEAD tolerances beyond (some 1.8 times the
    /// steps per exponential of placing it at `self`; each step is
    /// corrected to its own schedule, [`Correction`], and its error grows
    /// with the distance to the cached one, which stays within `tol`).
    /// `self` itself where the angles moved, the point would not serve
    /// `self` (a jump), or leaves V, rho or the speed of sound
    /// non-positive; [`OutOfPlane::advance`] places it at `self` too when
    /// the cached step was just repeated at its own schedule (the inputs
    /// held, then changed: a schedule placed ahead would never be served
    /// exactly if the new inputs are held in turn). A
    /// function of `self` and `old` alone (the cached schedule is the
    /// step's key: a restore finds it again).
    fn ahead(&self, old: &Schedule, db: &Database, tol: f64) -> Schedule {
        if old.theta1 != self.theta1 || old.phi != self.phi {
            return *self;
        }
        let on = |x: f64, x0: f64| x + AHEAD * (x - x0);
        let p = Schedule {
            speed: on(self.speed, old.speed),
            density: on(self.density, old.density),
            sound_speed: on(self.sound_speed, old.sound_speed),
            ..*self
        };
        let positive = p.speed > 0.0 && p.density > 0.0 && p.sound_speed > 0.0;
        if positive && p.serves(self, db, tol, true) {
            p
        } else {
            *self
        }
    }

    /// Dynamic pressure, Pa.
    pub fn dynamic_pressure(&self) -> f64 {
        0.5 * self.density * self.speed * self.speed
    }
}

/// How far ahead of the schedule a new discretization is placed, in
/// moves of the schedule since the last one ([`Schedule::ahead`]): below
/// 1, so that the schedule that left one tolerance lies within the next.
pub const AHEAD: f64 = 0.8;

/// The inputs that force the out-of-plane motion, held over a step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Forcing {
    /// Steady incidence alpha, rad.
    pub incidence: f64,
    /// Specific force of O1 along z_B, m/s^2.
    pub specific_force_z: f64,
    /// The missile's rate in B, rad/s.
    pub body_rate: [f64; 3],
    /// In-plane rates of the deployment, rad/s.
    pub theta1_dot: f64,
    pub phi_dot: f64,
}

/// The exact discretization of one schedule and step.
#[derive(Clone, Debug)]
struct Step {
    schedule: Schedule,
    h: f64,
    /// How many steps in a row, up to [`MODAL_AFTER`], reused it with
    /// exactly its schedule (a schedule tolerance's lag does not count).
    repeats: u32,
    /// The schedule that the step served, corrected, at the last steps in
    /// a row, and how many (up to [`HELD_AFTER`]); None after a step at
    /// its own schedule.
    held: Option<(Schedule, u32)>,
    map: Map,
    /// Steady generalized forces per unit incidence and dynamic pressure.
    f_alpha: DVector<f64>,
    /// What corrects the step when it serves a schedule within the
    /// tolerance but not equal to its own (in the modal coordinates when
    /// the step is modal; None with order 0 or where A is not invertible,
    /// at V = 0: such steps are frozen at their schedule).
    correction: Option<Box<Correction>>,
}

/// The rows of q'' at one schedule, evaluated without forming A:
/// `q'' = Mbar^-1 (g - Kbar q - Cbar q' + q_d D x_L)` (the rows n..2n of
/// [`assemble_rational`]'s A and B), and the lag rates `r V / b`: all of A
/// that the schedule moves (R and E are the database's, fixed).
#[derive(Clone, Debug)]
struct Accel {
    schedule: Schedule,
    /// Mbar^-1, Mbar = M - rho b^2 / 2 A2, from its [`SmallLu`]: a
    /// corrected step evaluates q'' up to eleven times per schedule, and
    /// a product by the inverse costs less than two triangular sweeps.
    minv: DMatrix<f64>,
    /// The right-hand side of [`Self::apply`] (n; work space, not state).
    work: RefCell<Vec<f64>>,
    /// The transpose of `[-Kbar, -Cbar, q_d D]` (states x n): Kbar = K -
    /// q_d A0, Cbar = C - rho V b / 2 A1 and q_d D (n x N_L) side by side,
    /// so that one product by the state gives them all, by rows
    /// ([`gemv_rows`]: a short, wide matrix).
    rows_t: DMatrix<f64>,
    /// The lag rates r V / b (N_L).
    lag: DVector<f64>,
    /// Steady generalized forces per unit incidence and dynamic pressure.
    f_alpha: DVector<f64>,
    /// The database's output rows A0, A1, A2 (3 x n), D (3 x N_L) and
    /// steady outputs per unit incidence (3) ([`AeroExtras`]).
    out_a: [DMatrix<f64>; 3],
    out_d: DMatrix<f64>,
    out_alpha: DVector<f64>,
    /// Rows of int rho w, int x rho w, int y rho w at the configuration
    /// ([`OutOfPlaneModel::mass_moment_rows`]).
    moments: [DVector<f64>; 3],
    /// Mbar, its factors and the inverse's work space, kept so that
    /// [`OutOfPlaneModel::accel_into`] allocates nothing.
    mbar: DMatrix<f64>,
    lu: SmallLu,
    inverse_work: Vec<f64>,
}

impl Accel {
    /// `out = Mbar^-1 (g - Kbar q - Cbar q' + q_d D x_L)` for the state
    /// `x` (g = 0 when None).
    fn apply(&self, x: &DVector<f64>, g: Option<&DVector<f64>>, out: &mut DVector<f64>) {
        let mut r = self.work.borrow_mut();
        match g {
            Some(g) => r.copy_from_slice(g.as_slice()),
            None => r.fill(0.0),
        }
        gemv_rows(&mut r, 1.0, &self.rows_t, x.as_slice(), true);
        gemv(out.as_mut_slice(), 1.0, &self.minv, &r, false);
    }
}

/// Exponential integration of the schedule's move within the tolerance
/// (exponential time differencing, Cox & Matthews 2002): with the cached
/// step's A0 = A(s0), B0, and the current A = A0 + dA, B = B0 + dB, the
/// variation of constants is
/// `x(h) = Phi x + Gamma g + int_0^h exp(A0 (h - s)) N(x(s)) ds`,
/// N(x) = dA x + dB g. The exponential Euler prediction is
/// `a = Phi x + Gamma g + J0 N(x)`; order 2 (ETD2RK, their ETD2RK) takes
/// the state linear over the step, `x <- a + J1 dA (a - x)`; order
/// [`CUBIC`] (the default) cubic ([`cubic_correction`]), with J2 and J3
/// too. Here `J_k = int_0^h exp(A0 (h - s)) (s / h)^k ds`: J0 = A0^-1
/// (Phi - I) and, by parts, J_k = A0^-1 (k J_(k-1) / h - I). So no J is
/// formed: a sum `sum_k J_k v_k` is evaluated as Horner's scheme in A0^-1
/// ([`Horner`]), four solves by A0's blocks ([`BlockSolve`], some 2 n^2 +
/// 2 n N_L multiply-adds each) and one product by Phi, where the J on the
/// columns n.. took (states - n) x states each (J0 to J3: 0.43 MB each on
/// the full model, and a block solve of states - n columns each per
/// discretization). dA x and dB g are nonzero only in the rows of q'' and
/// of the lags (the lag rates' diagonal).
#[derive(Clone, Debug)]
struct Correction {
    accel: Accel,
    solve: BlockSolve,
    /// With order [`STIFF`]: the stiff pairs of A0.
    stiff: Option<Box<StiffPairs>>,
    /// Whether the pairs were sought (`stiff` is None also where A0 has
    /// none): a step discretized without them (about a moving step's
    /// end, [`OutOfPlane::advance_end_quadratic`]) seeks them when it
    /// first serves another schedule corrected
    /// ([`OutOfPlane::seek_stiff_pairs`]).
    sought: bool,
    /// V^-1 when the step is modal (the sums are formed in x, the state is
    /// in the modal coordinates: `zeta = V^-1 x`).
    inverse: Option<DMatrix<f64>>,
}

/// The stiff oscillatory pairs of A0 (|lambda| h above [`STIFF_TURN`],
/// [`super::stiff::stiff_pairs`]): V_k (states x 2, (Re y, -Im y) of the
/// right eigenvector y), W_k (2 x states, 2 (Re, Im) of the left one
/// scaled to z^T y = 1: W_k V_k = I, W_k V_j = 0) and L_k = W_k A0 V_k =
/// [[Re l, -Im l], [Im l, Re l]]. Over a step served at another schedule
/// their free motion turns by up to 15 rad, which no polynomial in s
/// follows, and the schedule's move shifts their eigenvalues by amounts
/// whose second order matters (docs/timedomain.md, "What the cubic's
/// error is made of"). So the step takes it out of the state, x_p the
/// current fixed point (q = Kbar^-1 g, q' = 0, x_L = 0) and zeta_k = W_k
/// (x - x_p): the corrected step of x - sum_k V_k zeta_k, plus the pairs'
/// free motion `Phi V zeta + sum_k V_k (exp((L_k + W_k dA V_k) h) -
/// exp(L_k h)) zeta_k` (exact at dA = 0 whatever the rounding of V; their
/// coupling into the other modes, of first order, is left out).
#[derive(Clone, Debug)]
struct StiffPairs {
    v: DMatrix<f64>,
    w: DMatrix<f64>,
    l: Vec<[f64; 4]>,
    /// exp(L_k h) (row-major).
    e0: Vec<[f64; 4]>,
    /// Phi V (states x 2 p).
    phi_v: DMatrix<f64>,
    /// A0's rows of q'' times V (n x 2 p), as [`perturbation`] forms them
    /// (Mbar0^-1 times the cached schedule's rows).
    a0v: DMatrix<f64>,
    /// W's columns of q', transposed (n x 2 p: W_k's rows contiguous).
    w_vt: DMatrix<f64>,
    /// Row 4 k + 2 i + j: `W_k[i, L_q] V_k[L_q, j]` over the lags q (4 p x
    /// N_L): the lag rows' share of W_k dA V_k per unit change of the lag
    /// rates.
    w_lag: DMatrix<f64>,
    /// R^T V at the cached configuration's Mach cell, by parts.
    rows: RowsV,
}

/// The current schedule's rows of q'' times V, R^T V = qd A0 V_q - K V_q +
/// c_v A1 V_v - C V_v + qd D V_L (c_v = rho V b / 2; [`Accel`]'s
/// `rows_t`), by parts: the database interpolates linearly in Mach, so at
/// the cached step's configuration (theta1, phi) and within its Mach cell
/// A0, A1 and D are `sum_m w_m X_m` over the cell's two Mach points (their
/// matrices at this configuration), and R^T V is a sum of seven n x 2 p
/// matrices formed once per discretization. On the full model (27 pairs)
/// this replaces 31 x 248 x 54 multiply-adds per step by 6 x 31 x 54
/// (elsewhere the product is formed).
#[derive(Clone, Debug)]
struct RowsV {
    /// The configuration's bits and the cell's Mach indices.
    config: (u64, u64),
    cell: [usize; 2],
    /// -(K V_q + C V_v).
    structural: DMatrix<f64>,
    /// Per Mach point of the cell: A0 V_q, A1 V_v, D V_L.
    parts: [[DMatrix<f64>; 3]; 2],
}

impl RowsV {
    fn new(db: &Database, s: &Schedule, st: &Structure, v: &DMatrix<f64>) -> Self {
        let n = st.mass.nrows();
        let nl = v.nrows() - 2 * n;
        let (vq, vv, vl) = (v.rows(0, n), v.rows(n, n), v.rows(2 * n, nl));
        let structural = -(&st.stiffness * vq + &st.damping * vv);
        let w = db.mach_weights(s.mach());
        let cell = [w[0].0, if w[1].1 != 0.0 { w[1].0 } else { w[0].0 }];
        let parts = cell.map(|m| {
            let p = db.interpolate_point(s.theta1, s.phi, db.mach[m]);
            [&p.a[0] * vq, &p.a[1] * vv, &p.d * vl]
        });
        RowsV {
            config: (s.theta1.to_bits(), s.phi.to_bits()),
            cell,
            structural,
            parts,
        }
    }

    /// `out = R^T V` at `s` (qd, c_v its), false where `s` is outside the
    /// configuration or the Mach cell (`out` untouched).
    fn at(&self, db: &Database, s: &Schedule, out: &mut DMatrix<f64>) -> bool {
        if (s.theta1.to_bits(), s.phi.to_bits()) != self.config {
            return false;
        }
        let mut w = [0.0; 2];
        for (m, wm) in db.mach_weights(s.mach()) {
            if wm == 0.0 {
                continue;
            }
            match self.cell.iter().position(|&c| c == m) {
                Some(k) => w[k] += wm,
                None => return false,
            }
        }
        let qd = 0.5 * s.density * s.speed * s.speed;
        let cv = 0.5 * s.density * s.speed * db.semichord;
        out.copy_from(&self.structural);
        for (parts, w) in self.parts.iter().zip(w) {
            if w != 0.0 {
                for (c, part) in [qd * w, cv * w, qd * w].into_iter().zip(parts) {
                    add(out.as_mut_slice(), c, part.as_slice());
                }
            }
        }
        true
    }
}

impl StiffPairs {
    /// The stiff pairs of `ss` (the structure `st`, the cached schedule's
    /// `accel`) at the step `h` (`phi` = exp(A h)); None without any.
    fn new(
        (ss, st, accel): (&StateSpace, &Structure, &Accel),
        (db, s): (&Database, &Schedule),
        h: f64,
        phi: &DMatrix<f64>,
    ) -> Option<Self> {
        let pairs = super::stiff::stiff_pairs(ss, st, h, STIFF_TURN);
        if pairs.is_empty() {
            return None;
        }
        let ns = ss.len();
        let p = pairs.len();
        let mut v = DMatrix::zeros(ns, 2 * p);
        let mut w = DMatrix::zeros(2 * p, ns);
        let mut l = Vec::with_capacity(p);
        for (k, pair) in pairs.iter().enumerate() {
            for i in 0..ns {
                v[(i, 2 * k)] = pair.right[i].re;
                v[(i, 2 * k + 1)] = -pair.right[i].im;
                w[(2 * k, i)] = 2.0 * pair.left[i].re;
                w[(2 * k + 1, i)] = 2.0 * pair.left[i].im;
            }
            let (re, im) = (pair.lambda.re, pair.lambda.im);
            l.push([re, -im, im, re]);
        }
        let e0 = l.iter().map(|&m| exp2(m, h)).collect();
        let phi_v = phi * &v;
        let a0v = &accel.minv * accel.rows_t.tr_mul(&v);
        let n = ss.n;
        let w_vt = w.columns(n, n).transpose();
        let w_lag = DMatrix::from_fn(4 * p, ns - 2 * n, |r, q| {
            let (k, i, j) = (r / 4, (r % 4) / 2, r % 2);
            w[(2 * k + i, 2 * n + q)] * v[(2 * n + q, 2 * k + j)]
        });
        let rows = RowsV::new(db, s, st, &v);
        Some(StiffPairs {
            v,
            w,
            l,
            e0,
            phi_v,
            a0v,
            w_vt,
            w_lag,
            rows,
        })
    }
}

/// Work space of [`stiff_split`] (resized to the pairs).
#[derive(Clone, Debug, Default)]
struct StiffWork {
    /// Kbar (n x n) and q = Kbar^-1 g (n), with the LU's work space.
    kbar: DMatrix<f64>,
    q: Vec<f64>,
    lu: SmallLu,
    lu_work: Vec<f64>,
    /// zeta (2 p) and (exp(L~ h) - exp(L h)) zeta (2 p).
    zeta: DVector<f64>,
    turn: DVector<f64>,
    /// The current rows times V (n x 2 p), then Mbar^-1 times them.
    rows_v: DMatrix<f64>,
    dav: DMatrix<f64>,
    /// The lag rates' change (N_L), and `w_lag` times it (4 p).
    dlag: Vec<f64>,
    lag_share: Vec<f64>,
    /// x - V zeta and the pairs' free motion (states).
    xr: DVector<f64>,
    free: DVector<f64>,
}

/// The split of [`StiffPairs`] for the step from `x` (forces `g`, the
/// current schedule's `at`, the cached one's `c.accel`), into `w.xr` (x -
/// V zeta) and `w.free` (the pairs' free motion at the end of the step).
/// Per step: Kbar's LU, and R^T V for all the W_k dA V_k (by the Mach
/// cell's parts, [`RowsV`], or else one product of the current rows by V;
/// dA V = Mbar^-1 R^T V - A0's, on the rows of q''; the lag rates' change
/// on the lag rows).
fn stiff_split(
    sp: &StiffPairs,
    (c, at, db): (&Correction, &Accel, &Database),
    x: &DVector<f64>,
    g: &DVector<f64>,
    h: f64,
    w: &mut StiffWork,
) {
    let n = at.rows_t.ncols();
    let ns = x.len();
    let p2 = sp.v.ncols();
    if w.xr.len() != ns || w.zeta.len() != p2 || w.kbar.nrows() != n {
        *w = StiffWork {
            kbar: DMatrix::zeros(n, n),
            q: vec![0.0; n],
            lu: SmallLu::default(),
            lu_work: vec![0.0; n],
            zeta: DVector::zeros(p2),
            turn: DVector::zeros(p2),
            rows_v: DMatrix::zeros(n, p2),
            dav: DMatrix::zeros(n, p2),
            dlag: vec![0.0; at.lag.len()],
            lag_share: vec![0.0; 2 * p2],
            xr: DVector::zeros(ns),
            free: DVector::zeros(ns),
        };
    }
    // x_p: q = Kbar^-1 g (rows_t's first n rows are -Kbar^T).
    for i in 0..n {
        for j in 0..n {
            w.kbar[(i, j)] = -at.rows_t[(j, i)];
        }
    }
    w.xr.copy_from(x);
    if w.lu.factor(&w.kbar) {
        w.q.copy_from_slice(g.as_slice());
        w.lu.solve_in_place(&mut w.q, &mut w.lu_work);
        for (f, q) in w.xr.as_mut_slice()[..n].iter_mut().zip(&w.q) {
            *f -= q;
        }
    }
    gemv(w.zeta.as_mut_slice(), 1.0, &sp.w, w.xr.as_slice(), false);
    // dA V on the rows of q'': Mbar^-1 R^T V - A0's (R^T V by the Mach
    // cell's parts, [`RowsV`]; outside the cell by columns, [`gemv_rows`]).
    if !sp.rows.at(db, &at.schedule, &mut w.rows_v) {
        by_columns(&mut w.rows_v, &sp.v, |o, x| {
            gemv_rows(o, 1.0, &at.rows_t, x, false)
        });
    }
    by_columns(&mut w.dav, &w.rows_v, |o, x| {
        gemv(o, 1.0, &at.minv, x, false)
    });
    w.dav -= &sp.a0v;
    for ((d, l), l0) in w.dlag.iter_mut().zip(at.lag.iter()).zip(c.accel.lag.iter()) {
        *d = l - l0;
    }
    // (As products: the dot products one by one ran latency-bound.)
    gemv(&mut w.lag_share, 1.0, &sp.w_lag, &w.dlag, false);
    for (k, (l, e0)) in sp.l.iter().zip(&sp.e0).enumerate() {
        // W_k's q' columns times dA V_k: the 2 x 2 block alone, its four
        // sums side by side (the whole W_v dA V was 2 p x n x 2 p).
        // (Column-major: column c is [c n, (c + 1) n).)
        let (wt, dv) = (sp.w_vt.as_slice(), w.dav.as_slice());
        let (w0, w1) = (&wt[2 * k * n..][..n], &wt[(2 * k + 1) * n..][..n]);
        let (d0, d1) = (&dv[2 * k * n..][..n], &dv[(2 * k + 1) * n..][..n]);
        let mut b = [0.0; 4];
        for r in 0..n {
            b[0] += w0[r] * d0[r];
            b[1] += w0[r] * d1[r];
            b[2] += w1[r] * d0[r];
            b[3] += w1[r] * d1[r];
        }
        let mut m = *l;
        for (ij, m) in m.iter_mut().enumerate() {
            *m += b[ij] + w.lag_share[4 * k + ij];
        }
        let e = exp2(m, h);
        let (z0, z1) = (w.zeta[2 * k], w.zeta[2 * k + 1]);
        w.turn[2 * k] = (e[0] - e0[0]) * z0 + (e[1] - e0[1]) * z1;
        w.turn[2 * k + 1] = (e[2] - e0[2]) * z0 + (e[3] - e0[3]) * z1;
    }
    gemv(
        w.free.as_mut_slice(),
        1.0,
        &sp.phi_v,
        w.zeta.as_slice(),
        false,
    );
    gemv(w.free.as_mut_slice(), 1.0, &sp.v, w.turn.as_slice(), true);
    w.xr.copy_from(x);
    gemv(w.xr.as_mut_slice(), -1.0, &sp.v, w.zeta.as_slice(), true);
}

/// `out`'s column j = `product` of `b`'s column j (small products by our
/// [`gemv`] kernels: matrixmultiply's packing costs more at these sizes).
fn by_columns(out: &mut DMatrix<f64>, b: &DMatrix<f64>, product: impl Fn(&mut [f64], &[f64])) {
    for j in 0..b.ncols() {
        product(out.column_mut(j).as_mut_slice(), b.column(j).as_slice());
    }
}

/// exp(M h) of the 2 x 2 `m` (row-major): e^(t h) (cosh(s h) I +
/// sinh(s h) / s (M - t I)), t = tr M / 2, s^2 = ((m00 - m11) / 2)^2 +
/// m01 m10 (s imaginary for a complex pair: cos and sin).
fn exp2(m: [f64; 4], h: f64) -> [f64; 4] {
    let t = 0.5 * (m[0] + m[3]);
    let disc = 0.25 * (m[0] - m[3]).powi(2) + m[1] * m[2];
    let (c, sh) = if disc < 0.0 {
        let w = (-disc).sqrt();
        ((w * h).cos(), (w * h).sin() / w)
    } else if disc > 0.0 {
        let w = disc.sqrt();
        ((w * h).cosh(), (w * h).sinh() / w)
    } else {
        (1.0, h)
    };
    let e = (t * h).exp();
    [
        e * (c + sh * (m[0] - t)),
        e * sh * m[1],
        e * sh * m[2],
        e * (c + sh * (m[3] - t)),
    ]
}

/// A0 z = y by A0's blocks (the rows of q, q'' and of the lags,
/// [`assemble_rational`]: A0 = [[0, I, 0], [A_qq, A_qv, A_qL], [0, E,
/// Lambda]], Lambda the lag rates' diagonal): `z_q' = y_q`,
/// `z_L = Lambda^-1 (y_L - E z_q')`,
/// `z_q = A_qq^-1 (y_q'' - A_qv z_q' - A_qL z_L)`, A_qq = -Mbar^-1 Kbar by
/// its [`SmallLu`]. A dense LU of A0 and its solves would cost more than
/// the exponential.
#[derive(Clone, Debug)]
struct BlockSolve {
    lu: SmallLu,
    a_v: DMatrix<f64>,
    /// A_qL transposed (N_L x n: [`gemv_rows`]).
    a_l_t: DMatrix<f64>,
    /// 1 / Lambda_jj.
    inv_lambda: Vec<f64>,
    /// Work space (n; not state).
    work: RefCell<(Vec<f64>, Vec<f64>)>,
}

impl BlockSolve {
    /// The blocks of `ss.a`; None where A is singular (V = 0: the lag
    /// rates vanish; or A_qq singular).
    fn new(ss: &StateSpace) -> Option<Self> {
        let (ns, n) = (ss.len(), ss.n);
        let nl = ns - 2 * n;
        let a = &ss.a;
        let lambda: Vec<f64> = (0..nl).map(|j| a[(2 * n + j, 2 * n + j)]).collect();
        if lambda.iter().any(|l| *l == 0.0 || !l.is_finite()) {
            return None;
        }
        let lu = SmallLu::new(&a.view((n, 0), (n, n)).into_owned())?;
        Some(BlockSolve {
            lu,
            a_v: a.view((n, n), (n, n)).into_owned(),
            a_l_t: a.view((n, 2 * n), (n, nl)).transpose(),
            inv_lambda: lambda.iter().map(|l| 1.0 / l).collect(),
            work: RefCell::new((vec![0.0; n], vec![0.0; n])),
        })
    }

    /// `z = A0^-1 y` (states each); `e` is the lag rows' E (N_L x n, the
    /// database's, the same bits as A0's).
    fn solve(&self, e: &DMatrix<f64>, y: &[f64], z: &mut [f64]) {
        let n = self.a_v.nrows();
        let (zq, rest) = z.split_at_mut(n);
        let (zv, zl) = rest.split_at_mut(n);
        zv.copy_from_slice(&y[..n]);
        zl.copy_from_slice(&y[2 * n..]);
        gemv(zl, -1.0, e, zv, true);
        for (v, r) in zl.iter_mut().zip(&self.inv_lambda) {
            *v *= r;
        }
        let mut w = self.work.borrow_mut();
        let (rhs, scratch) = &mut *w;
        rhs.copy_from_slice(&y[n..2 * n]);
        gemv(rhs, -1.0, &self.a_v, zv, true);
        gemv_rows(rhs, -1.0, &self.a_l_t, zl, true);
        self.lu.solve_in_place(rhs, scratch);
        zq.copy_from_slice(rhs);
    }
}

/// `S = sum_(k=0)^K J_k v_k` ([`Correction`]) by Horner's scheme in
/// A0^-1: with `J_k v = (k / h) J_(k-1) A0^-1 v - A0^-1 v` (the J commute
/// with A0), `u_K = A0^-1 v_K`, `u_k = A0^-1 (v_k + (k + 1) / h u_(k+1))`
/// down to u_0, and `S = Phi u_0 - (u_0 + u_1 + .. + u_K)`: the terms are
/// given from k = K down to 0 ([`Self::term`]), then the caller adds
/// `Phi u - minus`. (Each u_k carries about 1 / (lambda h)^(k+1) of the
/// roots lambda with small lambda h, which cancels in S: the same
/// rounding as the J formed by the recurrence itself.)
#[derive(Clone, Debug)]
struct Horner {
    /// The last u_k (states).
    u: DVector<f64>,
    /// The sum of the u_k so far (states).
    minus: DVector<f64>,
    /// The right-hand side (states).
    y: DVector<f64>,
    /// The next k expected (None before the first term).
    next: Option<usize>,
}

impl Horner {
    fn new(ns: usize) -> Self {
        Horner {
            u: DVector::zeros(ns),
            minus: DVector::zeros(ns),
            y: DVector::zeros(ns),
            next: None,
        }
    }

    /// The term `c J_k v` (v on the rows n.., where dA x and dB g are
    /// nonzero; None for a zero v_k); the first call's k is the largest.
    fn term(
        &mut self,
        solve: &BlockSolve,
        e: &DMatrix<f64>,
        h: f64,
        k: usize,
        v: Option<(f64, &DVector<f64>)>,
    ) {
        let n = solve.a_v.nrows();
        // (On slices: the loops vectorize.)
        let y = self.y.as_mut_slice();
        match self.next {
            Some(j) => {
                debug_assert_eq!(j, k, "Horner: the terms from the largest k down");
                let c = (k + 1) as f64 / h;
                for (y, u) in y.iter_mut().zip(self.u.as_slice()) {
                    *y = c * u;
                }
            }
            None => {
                y.fill(0.0);
                self.minus.fill(0.0);
            }
        }
        if let Some((c, v)) = v {
            for (y, v) in y[n..].iter_mut().zip(v.as_slice()) {
                *y += c * v;
            }
        }
        solve.solve(e, self.y.as_slice(), self.u.as_mut_slice());
        add(self.minus.as_mut_slice(), 1.0, self.u.as_slice());
        // (None after k = 0: ready for the next sum.)
        self.next = k.checked_sub(1);
    }

    /// `next += Phi u - minus`: the sum (its terms given down to k = 0)
    /// added to a dense step's `next`.
    fn add_dense(&self, phi: &DMatrix<f64>, next: &mut DVector<f64>) {
        gemv(next.as_mut_slice(), 1.0, phi, self.u.as_slice(), true);
        add(next.as_mut_slice(), -1.0, self.minus.as_slice());
    }

    /// `next = Phi (x + u) - minus`: Phi x and the sum in one product by
    /// Phi (`xs` work space).
    fn with_dense(
        &self,
        phi: &DMatrix<f64>,
        x: &DVector<f64>,
        xs: &mut DVector<f64>,
        next: &mut DVector<f64>,
    ) {
        xs.copy_from(x);
        add(xs.as_mut_slice(), 1.0, self.u.as_slice());
        gemv(next.as_mut_slice(), 1.0, phi, xs.as_slice(), false);
        add(next.as_mut_slice(), -1.0, self.minus.as_slice());
    }
}

/// The order of [`OutOfPlane::order`] whose correction interpolates the
/// state over the step by the cubic Hermite form through x(0), x'(0) and
/// the predicted x(h), x'(h) (see [`OutOfPlane::advance`]).
pub const CUBIC: u8 = 4;

/// The order of [`OutOfPlane::order`] that adds to the cubic correction
/// the stiff pairs' free motion, exponentiated at the current schedule
/// ([`StiffPairs`]).
pub const STIFF: u8 = 5;

/// The order of [`OutOfPlane::order`] that passes [`STIFF`]'s cubic
/// twice: first through the exponential Euler prediction a of x(h), then
/// through the first pass's corrected end point instead of a (the rates
/// at the end from it too), the corrected step being the second pass's.
/// The first pass's end is right to second order in the schedule's move
/// where a is right to first, so the cubic's ends, and with them the
/// terms in dA, gain an order (docs/timedomain.md, "The cubic iterated").
/// A third pass changes the third digit of the error only. (A modal step
/// is not corrected at orders [`STIFF`] and above: a move away from its
/// schedule is discretized anew, dense.)
pub const ITERATED: u8 = 6;

/// A pair of A0 is stiff, for [`StiffPairs`], when its |lambda| h exceeds
/// this (found by [`super::stiff::stiff_pairs`]: inverse iteration from
/// the structure's normal modes with omega h above 0.75 of it).
pub const STIFF_TURN: f64 = 4.0;

/// How a step maps the stored state (see [`OutOfPlane::stored_state`]).
#[derive(Clone, Debug)]
enum Map {
    /// The state is x: `x <- Phi x + Gamma g`.
    Dense {
        /// Phi = exp(A h).
        transition: DMatrix<f64>,
        /// Gamma = int_0^h exp(A s) ds B (states x n).
        input: DMatrix<f64>,
    },
    /// The state is zeta, the real modal coordinates of A
    /// ([`RealModes`]): per block L_k of one or two coordinates,
    /// `z_k <- exp(L_k h) z_k + int_0^h exp(L_k s) ds (V^-1 B g)_k`: the
    /// same exact discretization, a 2 x 2 product per pair of states.
    Modal {
        /// V: `x = V zeta`.
        basis: DMatrix<f64>,
        /// (first coordinate, size) per block.
        blocks: Vec<(usize, usize)>,
        /// exp(L_k h), row-major.
        decay: Vec<Vec<f64>>,
        /// int_0^h exp(L_k s) ds, row-major.
        weight: Vec<Vec<f64>>,
        /// V^-1 B (states x n).
        input: DMatrix<f64>,
    },
}

/// After this many steps in a row with exactly the same schedule (the wing
/// locked, the inputs held) the dense step is replaced by the modal one:
/// its decomposition costs some 4000 dense steps (on 248 states, about
/// 60 ms against 12 us), so it is not spent on schedules that change
/// every few steps.
pub const MODAL_AFTER: u32 = 500;

/// A schedule that a step served within the tolerance, corrected, this
/// many steps in a row (the inputs held after they moved) is discretized
/// at itself at the next step: from then on the held steps are exact (and
/// turn modal after [`MODAL_AFTER`] more), where the cached step would
/// have corrected every one of them for as long as the hold lasts (about
/// 7 us per step at m = 10, under 1 us exact and modal). 50 corrected
/// steps cost about one exponential at m = 10.
pub const HELD_AFTER: u32 = 50;

/// Where the cached step was computed ([`OutOfPlane::cache_keys`]): what
/// [`OutOfPlane::restore_caches`] needs to compute it again and continue
/// bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepKey {
    pub schedule: Schedule,
    pub h: f64,
    /// Exact repeats, up to [`MODAL_AFTER`] (modal there).
    pub repeats: u32,
    /// The schedule held and served corrected, and for how many steps
    /// ([`HELD_AFTER`]).
    pub held: Option<(Schedule, u32)>,
}

/// The modal step is used only if its transition `V exp(L h) V^-1` and
/// input map match the dense exponential's to this fraction of the
/// largest entry (both balanced; [`modal_matches`]). The lag roots come in
/// clusters (each of Roger's roots once per coordinate) whose single
/// eigenvectors do not pass it in air; with the clusters as blocks on
/// their refined invariant subspaces ([`real_modes`]) the modal
/// transition is within 2.2e-12 of the Padé exponential at the deployed
/// schedule (`tests/fmu_timedomain.rs`,
/// `on_the_shipped_database_the_modal_form_reproduces_the_pade_exponential`).
pub const MODAL_MATCH: f64 = 1e-10;

/// Largest condition number of the modal basis V for which a step is taken
/// in modal coordinates (their rounding is about it times 1e-16); beyond
/// it, near a coalescence of two roots say, the dense exponential serves.
pub const MAX_MODAL_CONDITION: f64 = 1e7;

/// A modal form with the blocks' exp(L_k h) and their integrals.
struct ModalStep {
    modes: RealModes,
    decay: Vec<Vec<f64>>,
    weight: Vec<Vec<f64>>,
}

fn modal_step(modes: RealModes, h: f64) -> ModalStep {
    let (decay, weight) = modes
        .blocks
        .iter()
        .zip(&modes.matrices)
        .map(|(&(_, size), l)| block_step(l, size, h))
        .unzip();
    ModalStep {
        modes,
        decay,
        weight,
    }
}

/// Whether the modal step is the dense one to rounding: its transition
/// `V exp(L h) V^-1` matches the dense `transition` to [`MODAL_MATCH`] of
/// the largest entry, and its input map `V W V^-1 B` (W the blocks'
/// integrals, `vib` = V^-1 B) the dense `input` to [`MODAL_MATCH`] of
/// each column's largest entry, all balanced (rows scaled by D^-1, columns
/// of the transition by D).
fn modal_matches(
    m: &ModalStep,
    transition: &DMatrix<f64>,
    input: &DMatrix<f64>,
    vib: &DMatrix<f64>,
) -> bool {
    let modes = &m.modes;
    // V times a block diagonal (per block, row-major).
    let times_blocks = |blocks: &[Vec<f64>]| {
        let mut out = modes.basis.clone();
        for (&(o, size), e) in modes.blocks.iter().zip(blocks) {
            let cols = modes.basis.columns(o, size);
            let e = DMatrix::from_row_slice(size, size, e);
            out.columns_mut(o, size).copy_from(&(cols * e));
        }
        out
    };
    let phi = times_blocks(&m.decay) * &modes.inverse;
    let gamma = times_blocks(&m.weight) * vib;
    let d = &modes.scaling;
    let n = phi.nrows();
    let (mut diff, mut top) = (0.0f64, 0.0f64);
    for j in 0..n {
        for i in 0..n {
            let s = d[j] / d[i];
            diff = diff.max(((phi[(i, j)] - transition[(i, j)]) * s).abs());
            top = top.max((transition[(i, j)] * s).abs());
        }
    }
    if !(diff.is_finite() && diff <= MODAL_MATCH * top) {
        return false;
    }
    (0..input.ncols()).all(|j| {
        let (mut diff, mut top) = (0.0f64, 0.0f64);
        for i in 0..n {
            diff = diff.max(((gamma[(i, j)] - input[(i, j)]) / d[i]).abs());
            top = top.max((input[(i, j)] / d[i]).abs());
        }
        diff.is_finite() && diff <= MODAL_MATCH * top
    })
}

/// exp(L h) and int_0^h exp(L s) ds of one block of the modal form
/// (size x size, row-major): closed form for a size 1, else the top row of
/// blocks of the exponential of `[[L h, I h], [0, 0]]` (Van Loan 1978).
fn block_step(l: &[f64], size: usize, h: f64) -> (Vec<f64>, Vec<f64>) {
    if size == 1 {
        let p = phi1(Complex64::new(l[0], 0.0), h).re;
        return (vec![(l[0] * h).exp()], vec![p]);
    }
    let mut aug = DMatrix::<f64>::zeros(2 * size, 2 * size);
    for i in 0..size {
        for j in 0..size {
            aug[(i, j)] = l[size * i + j] * h;
        }
        aug[(i, size + i)] = h;
    }
    let e = exponential(&aug);
    let part = |c0: usize| -> Vec<f64> {
        (0..size * size)
            .map(|k| e[(k / size, c0 + k % size)])
            .collect()
    };
    (part(0), part(size))
}

/// `out = m v` for one block (size x size, row-major) of the modal step.
fn block_times(m: &[f64], size: usize, v: &[f64], out: &mut [f64]) {
    match size {
        1 => out[0] = m[0] * v[0],
        2 => {
            out[0] = m[0] * v[0] + m[1] * v[1];
            out[1] = m[2] * v[0] + m[3] * v[1];
        }
        _ => {
            for (i, o) in out.iter_mut().enumerate() {
                let row = &m[i * size..(i + 1) * size];
                *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
            }
        }
    }
}

/// `dx = (A - A0) x + (B - B0) g` on the rows n.. (those of q'' and of
/// the lags; the rows of q are zero), A0, B0 at `at0` and A, B at `at`;
/// `qa` is work space (n).
fn perturbation(
    at0: &Accel,
    at: &Accel,
    x: &DVector<f64>,
    g: Option<&DVector<f64>>,
    dx: &mut DVector<f64>,
    qa: &mut DVector<f64>,
) {
    perturbation_with(at0, at, x, (g, g), dx, qa);
}

/// [`perturbation`] with forces of their own at either schedule:
/// `dx = (A x + B g) - (A0 x + B0 g0)` for `(g, g0)`.
fn perturbation_with(
    at0: &Accel,
    at: &Accel,
    x: &DVector<f64>,
    (g, g0): (Option<&DVector<f64>>, Option<&DVector<f64>>),
    dx: &mut DVector<f64>,
    qa: &mut DVector<f64>,
) {
    let n = at.rows_t.ncols();
    let nl = at.lag.len();
    at.apply(x, g, qa);
    dx.rows_mut(0, n).copy_from(qa);
    at0.apply(x, g0, qa);
    dx.rows_mut(0, n).axpy(-1.0, qa, 1.0);
    for j in 0..nl {
        dx[n + j] = (at.lag[j] - at0.lag[j]) * x[2 * n + j];
    }
}

/// Work space of [`cubic_correction`].
#[derive(Clone, Debug)]
struct CubicWork {
    /// x'(0) and the predicted x'(h) (states).
    rate0: DVector<f64>,
    rate1: DVector<f64>,
    /// One coefficient of the cubic (states).
    coef: DVector<f64>,
    /// dA times it (states - n) and q'' (n).
    dx: DVector<f64>,
    qa: DVector<f64>,
}

impl CubicWork {
    fn new(n: usize, ns: usize) -> Self {
        CubicWork {
            rate0: DVector::zeros(ns),
            rate1: DVector::zeros(ns),
            coef: DVector::zeros(ns),
            dx: DVector::zeros(ns - n),
            qa: DVector::zeros(n),
        }
    }
}

/// `out = A x + B g` (g = 0 when None) at the schedule of `at`, without
/// forming A: the rows of q (q'), of q'' ([`Accel::apply`]) and of the
/// lags (`E q' + (r V / b) x_L`, [`assemble_rational`]).
fn rate(
    at: &Accel,
    e: &DMatrix<f64>,
    x: &DVector<f64>,
    g: Option<&DVector<f64>>,
    w: &mut CubicWork,
) {
    let n = at.rows_t.ncols();
    let nl = at.lag.len();
    let out = &mut w.coef;
    out.rows_mut(0, n).copy_from(&x.rows(n, n));
    at.apply(x, g, &mut w.qa);
    out.rows_mut(n, n).copy_from(&w.qa);
    let o = &mut out.as_mut_slice()[2 * n..];
    gemv(o, 1.0, e, &x.as_slice()[n..2 * n], false);
    for j in 0..nl {
        o[j] += at.lag[j] * x[2 * n + j];
    }
}

/// The cubic correction (order [`CUBIC`]) of a step served at another
/// schedule: with `a` = Phi x + Gamma g + J0 N(x) the exponential Euler
/// prediction of x(h) (as x, in the original coordinates), the state over
/// the step is taken as the cubic Hermite form through x, x'(0) = A x +
/// B g, a and x'(h) = A a + B g (A, B the current schedule's), in
/// tau = s / h: `p(tau) = x + tau d1 + tau^2 d2 + tau^3 d3`, d1 = h x'(0),
/// d2 = 3 (a - x) - h (2 x'(0) + x'(h)), d3 = 2 (x - a) + h (x'(0) + x'(h));
/// in the variation of constants ([`Correction`]) N(p(tau)) = N(x) +
/// sum_k tau^k dA d_k (N linear), so x(h) = a + J1 dA d1 + J2 dA d2 +
/// J3 dA d3: the terms are given to `hn` ([`Horner`]), and the caller
/// adds `Phi u - minus` (in its coordinates). `e` is the lag rows' E
/// (N_L x n, the database's: `x_L' = E q' + ..`). ETD2RK's linear form
/// through x and a misses the state's turn over the step (the flutter
/// mode turns 0.8 rad in 1 ms at the deployed schedule: theta^2 / 8 of
/// dA x); the cubic form's error is of fourth order in it
/// (theta^4 / 384).
#[allow(clippy::too_many_arguments)]
fn cubic_correction(
    c: &Correction,
    (at, e): (&Accel, &DMatrix<f64>),
    h: f64,
    x: &DVector<f64>,
    a: &DVector<f64>,
    g: &DVector<f64>,
    w: &mut CubicWork,
    hn: &mut Horner,
) {
    rate(at, e, x, Some(g), w);
    std::mem::swap(&mut w.rate0, &mut w.coef);
    rate(at, e, a, Some(g), w);
    std::mem::swap(&mut w.rate1, &mut w.coef);
    let terms: [(usize, [f64; 4]); 3] = [
        // (k of J_k, coefficients of (x, a, h x'(0), h x'(h)) in d_k),
        // from the largest k (Horner).
        (3, [2.0, -2.0, 1.0, 1.0]),
        (2, [-3.0, 3.0, -2.0, -1.0]),
        (1, [0.0, 0.0, 1.0, 0.0]),
    ];
    for (k, [cx, ca, c0, c1]) in terms {
        let (r0, r1) = (w.rate0.as_slice(), w.rate1.as_slice());
        for (((d, x), a), (r0, r1)) in w
            .coef
            .as_mut_slice()
            .iter_mut()
            .zip(x.as_slice())
            .zip(a.as_slice())
            .zip(r0.iter().zip(r1))
        {
            *d = cx * x + ca * a + h * (c0 * r0 + c1 * r1);
        }
        perturbation(&c.accel, at, &w.coef, None, &mut w.dx, &mut w.qa);
        hn.term(&c.solve, e, h, k, Some((1.0, &w.dx)));
    }
    hn.term(&c.solve, e, h, 0, None);
}

/// The second pass of an [`ITERATED`] correction, as the difference to
/// the first: with the cubic's end moved from the prediction a to the
/// first pass's corrected end a + `delta`, x'(h) = A a + B g moves by A
/// delta (the current schedule's A), so d3 by -2 delta + h A delta and
/// d2 by 3 delta - h A delta ([`cubic_correction`]; d1 = h x'(0) stays),
/// and the corrected step gains J3 dA (-2 delta + h A delta) + J2 dA
/// (3 delta - h A delta), given to `hn` (the caller adds `Phi u - minus`):
/// the same sum as the whole second pass's, without its first rate and
/// its d1 product.
fn iterated_terms(
    c: &Correction,
    (at, e): (&Accel, &DMatrix<f64>),
    h: f64,
    delta: &DVector<f64>,
    w: &mut CubicWork,
    hn: &mut Horner,
) {
    rate(at, e, delta, None, w);
    std::mem::swap(&mut w.rate1, &mut w.coef);
    for (k, [cd, cr]) in [(3, [-2.0, 1.0]), (2, [3.0, -1.0])] {
        for ((d, v), r) in w
            .coef
            .as_mut_slice()
            .iter_mut()
            .zip(delta.as_slice())
            .zip(w.rate1.as_slice())
        {
            *d = cd * v + h * (cr * r);
        }
        perturbation(&c.accel, at, &w.coef, None, &mut w.dx, &mut w.qa);
        hn.term(&c.solve, e, h, k, Some((1.0, &w.dx)));
    }
    hn.term(&c.solve, e, h, 1, None);
    hn.term(&c.solve, e, h, 0, None);
}

/// The terms past the exponential Euler prediction `a` of x(h) from `x`
/// (both as x, g the forces) into `hn` ([`Correction`]): the cubic form's
/// ([`cubic_correction`], order [`CUBIC`]) or ETD2RK's J1 dA (a - x)
/// (orders 2 and 3); false, no term, at order 1.
fn correction_terms(
    order: u8,
    c: &Correction,
    (at, e): (&Accel, &DMatrix<f64>),
    h: f64,
    (x, a, g): (&DVector<f64>, &DVector<f64>, &DVector<f64>),
    w: &mut CubicWork,
    hn: &mut Horner,
) -> bool {
    if order >= CUBIC {
        cubic_correction(c, (at, e), h, x, a, g, w, hn);
        true
    } else if order >= 2 {
        w.coef.copy_from(a);
        w.coef -= x;
        perturbation(&c.accel, at, &w.coef, None, &mut w.dx, &mut w.qa);
        hn.term(&c.solve, e, h, 1, Some((1.0, &w.dx)));
        hn.term(&c.solve, e, h, 0, None);
        true
    } else {
        false
    }
}

/// `out += c v` on slices (nalgebra's generic vector sums did not
/// vectorize here).
fn add(out: &mut [f64], c: f64, v: &[f64]) {
    debug_assert_eq!(out.len(), v.len());
    for (o, v) in out.iter_mut().zip(v) {
        *o += c * v;
    }
}

/// `out += exp(L h) y` for the blocks of a modal step (Phi in the modal
/// coordinates); `t` is work space (states).
fn modal_phi_add(
    blocks: &[(usize, usize)],
    decay: &[Vec<f64>],
    y: &[f64],
    t: &mut [f64],
    out: &mut DVector<f64>,
) {
    for (&(o, size), d) in blocks.iter().zip(decay) {
        block_times(d, size, &y[o..o + size], &mut t[o..o + size]);
    }
    for (o, t) in out.iter_mut().zip(t.iter()) {
        *o += t;
    }
}

/// `(e^(lambda h) - 1) / lambda`, accurate for small `lambda h` (h at 0).
fn phi1(lambda: Complex64, h: f64) -> Complex64 {
    let z = lambda * h;
    if z.norm() < 1e-3 {
        // Taylor to z^3: the next term is below 1e-14 relative.
        h * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))
    } else {
        // e^z - 1 without cancellation: expm1(x) cos y - 2 sin^2(y / 2)
        // + i e^x sin y.
        let (x, y) = (z.re, z.im);
        let half = (0.5 * y).sin();
        let em1 = Complex64::new(x.exp_m1() * y.cos() - 2.0 * half * half, x.exp() * y.sin());
        em1 / lambda
    }
}

/// The state and the cached discretization of one instance.
#[derive(Clone, Debug)]
pub struct OutOfPlane {
    pub model: Arc<OutOfPlaneModel>,
    /// The state as stored: `x = (q, q', x_L)` itself, or its real modal
    /// coordinates in the basis of the cached step when that step is modal
    /// ([`Self::x`] gives x either way).
    state: DVector<f64>,
    step: Option<Box<Step>>,
    maps: Option<Box<OutputMaps>>,
    /// Counts the steps and maps computed: the key of `work.cv`.
    generation: (u64, u64),
    /// Number of exponentials computed (for tests and benchmarks).
    pub recomputed: u64,
    /// How far the schedule may move before the matrices are recomputed
    /// ([`Schedule::serves`]; within it the step is corrected, `order`);
    /// 0 by default (recompute at every change).
    pub tolerance: f64,
    /// Order of the exponential integrator that corrects a step served
    /// within the tolerance ([`Correction`]): 0 freezes the schedule (the
    /// step of the cached one), 1 exponential Euler, 2 (and 3) ETD2RK, the
    /// state linear over the step, [`CUBIC`] (the default) the state
    /// cubic over the step: on the shipped model, V and rho changing at
    /// every step (`bench_fmu`), 4 to 50 times closer to the exact
    /// exponential at each step's schedule than ETD2RK for some 30 % more
    /// time per step (docs/timedomain.md, "Cubic correction"); [`STIFF`]
    /// the cubic with the stiff pairs' free motion exponentiated
    /// ([`StiffPairs`], "Stiff pairs"); [`ITERATED`] (the FMU's default)
    /// that cubic passed a second time, through its corrected end point
    /// ("The cubic iterated").
    pub order: u8,
    /// Work space of a step, so that it allocates nothing.
    work: Work,
}

/// Preallocated buffers of [`OutOfPlane::advance`] and
/// [`OutOfPlane::outputs`]; none of them is state.
#[derive(Clone, Debug)]
struct Work {
    /// The generalized forces (n).
    g: DVector<f64>,
    /// The next state (states).
    next: DVector<f64>,
    /// `input * g` for the forces `gamma_of` (both valid when `gamma_valid`):
    /// with inputs held, the forces repeat step after step, and the product
    /// is the same bits whether reused or recomputed.
    gamma_g: DVector<f64>,
    gamma_of: DVector<f64>,
    gamma_valid: bool,
    /// C x and D g of the outputs (10 each).
    cx: DVector<f64>,
    dg: DVector<f64>,
    /// V^-1 B g of a modal step (states).
    u: DVector<f64>,
    /// C V for the output maps and the modal basis of the generations
    /// `cv.0` (outputs straight from the modal coordinates).
    cv: Option<((u64, u64), DMatrix<f64>)>,
    /// The structure's matrices at (theta1, phi) and the rows of q'' at
    /// the last corrected step's schedule (functions of their keys).
    structure: Option<((f64, f64), Structure)>,
    accel: Option<Accel>,
    /// The interpolation buffer of [`OutOfPlaneModel::accel_into`].
    point: Option<GridPoint>,
    /// An output row of [`OutOfPlaneModel::outputs_direct`] (work space).
    row: Vec<f64>,
    /// dA x + dB g of a corrected step (states - n), q'' at one schedule (n).
    dx: DVector<f64>,
    qa: DVector<f64>,
    /// The exponential Euler prediction a of a corrected dense step (x of
    /// a modal one: V a), states.
    delta: DVector<f64>,
    /// The first pass's correction of an iterated one ([`ITERATED`]; a
    /// modal step is not corrected at that order: [`OutOfPlane::advance`]
    /// discretizes a move away from it anew), states.
    end: DVector<f64>,
    /// x of a corrected modal step (states).
    xs: DVector<f64>,
    /// Work space of the cubic correction.
    cubic: CubicWork,
    /// The correction's sums of J_k products ([`Horner`]).
    horner: Horner,
    /// V^-1 times a sum, and work space, of a corrected modal step
    /// (states each).
    modal_y: DVector<f64>,
    modal_t: DVector<f64>,
    /// The schedule, forcing, stored state and outputs of the last
    /// corrected step's outputs ([`OutOfPlane::outputs`]).
    last: Option<LastOutputs>,
    /// The missile's inertial forces (n) at the configuration and forcing
    /// of `inertial_of` ([`OutOfPlaneModel::inertial_forces_into`] is a
    /// function of them alone: reused when they repeat bit for bit).
    inertial: DVector<f64>,
    inertial_of: Option<((u64, u64), Forcing)>,
    /// Blocks of the modal step whose coordinates in the stored state are
    /// a fixed point of the block's map (`fixed_valid[k]`): mapped onto
    /// themselves, bit for bit, by its exp(L_k h) and its share of Gamma
    /// g, so a block found on one (a lag block settles within some 100
    /// steps of held inputs) is not multiplied again while the step
    /// (`fixed_generation`), Gamma g and the stored state
    /// ([`OutOfPlane::unsettle`] where it is changed otherwise) stay.
    fixed_valid: Vec<bool>,
    /// When each block's `fixed_valid` was set: a number drawn from
    /// `stamps`, never reused, so that a block whose fixed point is still
    /// valid with the same stamp holds the same coordinates.
    fixed_stamp: Vec<u64>,
    stamps: u64,
    fixed_generation: u64,
    /// The blocks (first coordinate, size) a partial modal step moved.
    moved: Vec<(usize, usize)>,
    /// The outputs' C V zeta by block of the modal step: `block_out[k]`
    /// is block k's columns of C V (of `block_cv`) times its coordinates
    /// while they sat on the fixed point of stamp `block_stamp[k]`
    /// (`fixed_stamp`), reused while that holds; the blocks are summed in
    /// their order, so the outputs are a function of the state.
    block_out: Vec<[f64; OUTPUTS]>,
    block_stamp: Vec<u64>,
    block_cv: (u64, u64),
    /// Sums of `block_out` over groups of [`GROUP`] consecutive blocks
    /// (valid when `group_valid`).
    group_out: Vec<[f64; OUTPUTS]>,
    group_valid: Vec<bool>,
    /// D g of the outputs for the forces `dg_of` and the maps of
    /// generation `dg_maps` (reused when both repeat).
    dg_of: DVector<f64>,
    dg_maps: Option<u64>,
    /// The forces at the start, the end and the middle of a step of
    /// [`OutOfPlane::advance_about_end`] (n each).
    g0: DVector<f64>,
    ge: DVector<f64>,
    gm: DVector<f64>,
    /// Its predicted x(h/2) (states) and d(h/2), then 4 d(h/2) - 2 d(0)
    /// (states - n).
    xm: DVector<f64>,
    dm: DVector<f64>,
    /// The structure (its (theta1, phi) bits) and the rows of q'' at its
    /// middle schedule, apart from `structure` and `accel` (the start's)
    /// and from the model's cache (the end's, which the output maps ask
    /// for next): functions of their keys.
    mid_structure: Option<((u64, u64), Structure)>,
    mid_accel: Option<Accel>,
    /// [`stiff_split`]'s.
    stiff: StiffWork,
}

impl Work {
    /// The structure and the rows of q'' at `s` in `structure` and
    /// `accel` (kept while the schedule repeats).
    fn prepare(&mut self, model: &OutOfPlaneModel, s: &Schedule) -> Result<(), String> {
        let key = (s.theta1, s.phi);
        if self.structure.as_ref().is_none_or(|(k, _)| *k != key) {
            self.structure = Some((key, model.structure_at(s.theta1, s.phi)?));
        }
        if self.accel.as_ref().is_none_or(|a| a.schedule != *s) {
            let st = &self.structure.as_ref().expect("just set").1;
            update_accel(model, s, st, &mut self.point, &mut self.accel)?;
        }
        Ok(())
    }

    fn new(n: usize, ns: usize) -> Self {
        Work {
            g: DVector::zeros(n),
            next: DVector::zeros(ns),
            gamma_g: DVector::zeros(ns),
            gamma_of: DVector::zeros(n),
            gamma_valid: false,
            cx: DVector::zeros(OUTPUTS),
            dg: DVector::zeros(OUTPUTS),
            u: DVector::zeros(ns),
            cv: None,
            structure: None,
            accel: None,
            point: None,
            row: Vec::new(),
            dx: DVector::zeros(ns - n),
            qa: DVector::zeros(n),
            delta: DVector::zeros(ns),
            end: DVector::zeros(ns),
            xs: DVector::zeros(ns),
            cubic: CubicWork::new(n, ns),
            horner: Horner::new(ns),
            modal_y: DVector::zeros(ns),
            modal_t: DVector::zeros(ns),
            last: None,
            inertial: DVector::zeros(n),
            inertial_of: None,
            fixed_valid: Vec::new(),
            fixed_stamp: Vec::new(),
            stamps: 0,
            moved: Vec::new(),
            fixed_generation: 0,
            block_out: Vec::new(),
            block_stamp: Vec::new(),
            group_out: Vec::new(),
            group_valid: Vec::new(),
            block_cv: (0, 0),
            dg_of: DVector::zeros(n),
            dg_maps: None,
            g0: DVector::zeros(n),
            ge: DVector::zeros(n),
            gm: DVector::zeros(n),
            xm: DVector::zeros(ns),
            dm: DVector::zeros(ns - n),
            mid_structure: None,
            mid_accel: None,
            stiff: StiffWork::default(),
        }
    }

    /// [`forces_into`] into `g`, with the inertial forces reused when the
    /// configuration and the forcing repeat (the same bits).
    fn forces(
        &mut self,
        model: &OutOfPlaneModel,
        s: &Schedule,
        f: &Forcing,
        f_alpha: &DVector<f64>,
    ) {
        let key = ((s.theta1.to_bits(), s.phi.to_bits()), *f);
        let known = self
            .inertial_of
            .as_ref()
            .is_some_and(|(k, kf)| *k == key.0 && same_forcing(kf, f));
        if !known {
            model.inertial_forces_into(s, f, &mut self.inertial);
            self.inertial_of = Some(key);
        }
        self.g.copy_from(&self.inertial);
        if f.incidence != 0.0 && s.speed > 0.0 {
            self.g
                .axpy(s.dynamic_pressure() * f.incidence, f_alpha, 1.0);
        }
    }
}

/// The rows of q'' at `s` (structure `st`) into `slot`: updated in place
/// ([`OutOfPlaneModel::accel_into`], no allocation: Mbar's factors and
/// inverse in the kept storage too)
/// when it holds an [`Accel`] of this model's shapes, else formed (the
/// first schedule). On an error the slot is left empty.
fn update_accel(
    model: &OutOfPlaneModel,
    s: &Schedule,
    st: &Structure,
    point: &mut Option<GridPoint>,
    slot: &mut Option<Accel>,
) -> Result<(), String> {
    let (n, nl) = (model.coordinates(), model.database.lag_states());
    match slot
        .take()
        .filter(|a| a.rows_t.shape() == (2 * n + nl, n) && a.lag.len() == nl)
    {
        Some(mut a) => {
            model.accel_into(s, st, point, &mut a)?;
            *slot = Some(a);
        }
        None => *slot = Some(model.accel(s, st)?),
    }
    Ok(())
}

/// Whether two forcings are the same bits.
fn same_forcing(a: &Forcing, b: &Forcing) -> bool {
    let bits = |f: &Forcing| {
        [
            f.incidence,
            f.specific_force_z,
            f.body_rate[0],
            f.body_rate[1],
            f.body_rate[2],
            f.theta1_dot,
            f.phi_dot,
        ]
        .map(f64::to_bits)
    };
    bits(a) == bits(b)
}

/// Whether two slices hold the same bits (without an early exit, so that
/// the comparison vectorizes).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .fold(0u64, |acc, (x, y)| acc | (x.to_bits() ^ y.to_bits()))
            == 0
}

/// The step generation, schedule, forcing and stored state of a corrected
/// step's last outputs, and the outputs.
type LastOutputs = (u64, Schedule, Forcing, DVector<f64>, [f64; OUTPUTS]);

/// Number of rows of the output maps (the fields of [`Outputs`]).
const OUTPUTS: usize = 10;

/// Blocks of the modal step per group of the outputs' sum
/// ([`OutOfPlane::outputs`]).
const GROUP: usize = 8;

impl PartialEq for OutOfPlane {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.model, &other.model) && self.x() == other.x()
    }
}

impl OutOfPlane {
    /// At rest: every state zero.
    pub fn new(model: Arc<OutOfPlaneModel>) -> Self {
        let n = model.states();
        let work = Work::new(model.coordinates(), n);
        OutOfPlane {
            model,
            state: DVector::zeros(n),
            step: None,
            maps: None,
            generation: (0, 0),
            recomputed: 0,
            tolerance: 0.0,
            order: CUBIC,
            work,
        }
    }

    /// The generalized forces of the forcing at the schedule, with the
    /// steady forces per unit incidence and dynamic pressure `f_alpha` there.
    pub fn forces_with(&self, s: &Schedule, f: &Forcing, f_alpha: &DVector<f64>) -> DVector<f64> {
        let mut g = DVector::zeros(self.model.coordinates());
        forces_into(&self.model, s, f, f_alpha, &mut g);
        g
    }

    /// The generalized forces of the forcing at the schedule.
    pub fn forces(&self, s: &Schedule, f: &Forcing) -> DVector<f64> {
        let extras = self.model.database.extras(s.theta1, s.phi, s.mach());
        self.forces_with(s, f, &extras.f_alpha)
    }

    /// The state x = (q, q', x_L) (computed from the modal coordinates
    /// when the cached step is modal).
    pub fn x(&self) -> DVector<f64> {
        match self.step.as_deref().map(|st| &st.map) {
            Some(Map::Modal { basis, .. }) => basis * &self.state,
            _ => self.state.clone(),
        }
    }

    /// Whether the cached step is modal (after [`MODAL_AFTER`] steps with
    /// exactly the same schedule and a well-conditioned eigenbasis).
    pub fn is_modal(&self) -> bool {
        matches!(
            self.step.as_deref().map(|st| &st.map),
            Some(Map::Modal { .. })
        )
    }

    /// The state as stored and serialized: x, or, when the cached step is
    /// modal, its modal coordinates (a restored state continues bit for
    /// bit only in the same representation: [`Self::restore_caches`]
    /// recomputes the step, and so the basis, at the saved keys).
    pub fn stored_state(&self) -> &DVector<f64> {
        &self.state
    }

    /// The stored state to overwrite (restoring a serialized state, before
    /// [`Self::restore_caches`] with the keys saved with it).
    pub fn stored_state_mut(&mut self) -> &mut DVector<f64> {
        self.unsettle();
        &mut self.state
    }

    /// How many blocks of the modal step sit on their fixed points (are
    /// copied, not multiplied, while the step and the forces stay; for
    /// tests and benchmarks), and how many blocks it has.
    pub fn settled_blocks(&self) -> (usize, usize) {
        match self.step.as_deref().map(|st| &st.map) {
            Some(Map::Modal { blocks, .. }) if self.work.fixed_generation == self.generation.0 => (
                self.work.fixed_valid.iter().filter(|&&v| v).count(),
                blocks.len(),
            ),
            Some(Map::Modal { blocks, .. }) => (0, blocks.len()),
            _ => (0, 0),
        }
    }

    /// Forget which blocks of the modal step are on their fixed points
    /// (the stored state changes other than by a step).
    fn unsettle(&mut self) {
        self.work.fixed_valid.clear();
    }

    /// Advance by `h` > 0 with the schedule and the forcing held.
    pub fn advance(&mut self, h: f64, s: &Schedule, f: &Forcing) -> Result<(), String> {
        let db = &self.model.database;
        let (fresh, exact) = match &self.step {
            // Masters that compute the step as the difference of two
            // communication points round it in the last bits: such steps
            // share the discretization (a phase error below 1e-7 rad per
            // step in the 73 kHz mode).
            Some(st) => {
                // A modal step corrects by the cubic alone (no stiff split
                // in its coordinates): with the stiff pairs' orders a move
                // away from a modal step's schedule is discretized anew
                // (dense, at the current schedule), and the steps after it
                // are split.
                let modal_moved =
                    self.stiff() && matches!(st.map, Map::Modal { .. }) && st.schedule != *s;
                let fresh = (st.h - h).abs() > STEP_MATCH * h
                    || !st.schedule.serves(s, db, self.tolerance, true)
                    || modal_moved;
                (fresh, !fresh && st.schedule == *s)
            }
            None => (true, false),
        };
        // Once at MODAL_AFTER the count stays there while the step serves
        // (a modal step reused within the schedule tolerance stays modal,
        // and its key says so: a restore recomputes it modal).
        let repeats = match &self.step {
            Some(st) if exact => (st.repeats + 1).min(MODAL_AFTER),
            Some(st) if !fresh && st.repeats >= MODAL_AFTER => st.repeats,
            _ => 0,
        };
        // Served corrected at the same schedule as at the step before:
        // the count of such steps in a row, this one included (0 for a
        // step at its own schedule or a fresh one).
        let held = match &self.step {
            Some(st) if !fresh && !exact => match st.held {
                Some((at, k)) if at == *s => k + 1,
                _ => 1,
            },
            _ => 0,
        };
        // (The schedule held [`HELD_AFTER`] steps: discretized at itself.)
        let settle = held > HELD_AFTER;
        let repeats = if settle { 0 } else { repeats };
        let upgrade = !fresh
            && repeats == MODAL_AFTER
            && matches!(
                self.step.as_deref().map(|st| &st.map),
                Some(Map::Dense { .. })
            )
            && self
                .step
                .as_ref()
                .is_some_and(|st| st.repeats < MODAL_AFTER);
        // A new discretization takes the state into its representation;
        // both are kept aside until the step has succeeded.
        let mut staged = None;
        if fresh || upgrade || settle {
            // (Ahead of the motion when the step is corrected within a
            // tolerance: [`Schedule::ahead`].)
            let (key_s, key_h) = match (&self.step, upgrade) {
                (Some(st), true) => (st.schedule, st.h),
                // (Not after a hold: a jump from held inputs is placed
                // at the new schedule, which may then be held in turn and
                // be served exactly, and turn modal.)
                (Some(st), false)
                    if !settle && self.tolerance > 0.0 && self.order > 0 && st.repeats == 0 =>
                {
                    (s.ahead(&st.schedule, db, self.tolerance), h)
                }
                _ => (*s, h),
            };
            let (mut step, inverse) =
                self.discretize(key_h, &key_s, upgrade, self.order > 0, self.stiff())?;
            step.repeats = repeats;
            step.held = (step.schedule != *s).then_some((*s, 1));
            let x = self.x();
            let state = match inverse {
                Some(inv) => inv * x,
                None => x,
            };
            staged = Some((Box::new(step), state));
        }
        let fresh = fresh || upgrade || settle;
        if !fresh && !exact {
            self.seek_stiff_pairs()?;
        }
        let db = &self.model.database;
        let (st, state) = match &staged {
            Some((st, state)) => (&**st, state),
            None => (self.step.as_deref().expect("not fresh"), &self.state),
        };
        let w = &mut self.work;
        if fresh {
            w.gamma_valid = false;
        }
        // A step served within the tolerance at another schedule is
        // corrected to the current one ([`Correction`]); the forces are
        // then those of the current schedule too. Without a correction
        // (order 0, or A singular there) the matrices stay those of the
        // cached schedule, but the steady forces q_d alpha f_alpha are
        // still the current schedule's.
        let moved = st.schedule != *s;
        // (Not at order 0, whatever the step was discretized with: a
        // deployment's step about the end has its correction at every
        // order, a restored one only at order > 0.)
        let correction = st.correction.as_deref().filter(|_| moved && self.order > 0);
        let current = moved && f.incidence != 0.0 && s.speed > 0.0;
        if correction.is_some() || current {
            w.prepare(&self.model, s)?;
        }
        let accel = w.accel.take();
        let f_alpha = match (correction.is_some() || current, &accel) {
            (true, Some(a)) => &a.f_alpha,
            _ => &st.f_alpha,
        };
        w.forces(&self.model, s, f, f_alpha);
        w.accel = accel;
        // With the inputs held the forces repeat bit for bit: Gamma g is
        // then reused (the same bits as recomputing it).
        let reuse = w.gamma_valid && same_bits(w.gamma_of.as_slice(), w.g.as_slice());
        // Whether the step wrote only the blocks in `w.moved` (modal).
        let mut partial = false;
        match &st.map {
            Map::Dense { transition, input } => {
                // x <- Phi x + Gamma g, into a preallocated buffer.
                // (The products by [`gemv`]: fused, four rows at a time.)
                if !reuse {
                    gemv(w.gamma_g.as_mut_slice(), 1.0, input, w.g.as_slice(), false);
                }
                let e = &self.model.database.e;
                match (correction, &w.accel) {
                    (Some(c), Some(at)) => {
                        // The stiff pairs' free motion out of the state
                        // ([`StiffPairs`]), exponentiated below.
                        let stiff = c.stiff.as_deref();
                        if let Some(sp) = stiff {
                            stiff_split(sp, (c, at, db), state, &w.g, h, &mut w.stiff);
                        }
                        let state = match stiff {
                            Some(_) => &w.stiff.xr,
                            None => state,
                        };
                        // a = Phi x + Gamma g + J0 (dA x + dB g)
                        //   = Phi (x + u) + Gamma g - u, u = A0^-1 N(x).
                        perturbation(&c.accel, at, state, Some(&w.g), &mut w.dx, &mut w.qa);
                        let hn = &mut w.horner;
                        hn.term(&c.solve, e, h, 0, Some((1.0, &w.dx)));
                        hn.with_dense(transition, state, &mut w.xs, &mut w.next);
                        add(w.next.as_mut_slice(), 1.0, w.gamma_g.as_slice());
                        w.delta.copy_from(&w.next);
                        let more = correction_terms(
                            self.order,
                            c,
                            (at, e),
                            h,
                            (state, &w.delta, &w.g),
                            &mut w.cubic,
                            hn,
                        );
                        if more {
                            hn.add_dense(transition, &mut w.next);
                        }
                        if more && self.order >= ITERATED {
                            // Again through the corrected end point: the
                            // first pass's correction (next - a, a in
                            // `delta`) moves the cubic's end.
                            w.end.copy_from(&w.next);
                            add(w.end.as_mut_slice(), -1.0, w.delta.as_slice());
                            iterated_terms(c, (at, e), h, &w.end, &mut w.cubic, hn);
                            hn.add_dense(transition, &mut w.next);
                        }
                        if stiff.is_some() {
                            add(w.next.as_mut_slice(), 1.0, w.stiff.free.as_slice());
                        }
                    }
                    _ => {
                        gemv(
                            w.next.as_mut_slice(),
                            1.0,
                            transition,
                            state.as_slice(),
                            false,
                        );
                        add(w.next.as_mut_slice(), 1.0, w.gamma_g.as_slice());
                    }
                }
            }
            Map::Modal {
                basis,
                blocks,
                decay,
                weight,
                input,
            } => {
                if !reuse {
                    w.u.gemv(1.0, input, &w.g, 0.0);
                    for (&(o, size), p) in blocks.iter().zip(weight) {
                        block_times(
                            p,
                            size,
                            &w.u.as_slice()[o..o + size],
                            &mut w.gamma_g.as_mut_slice()[o..o + size],
                        );
                    }
                }
                // A block of the stored state on a fixed point of its map
                // (found with this step and this Gamma g, the state not
                // changed since) stays there: not multiplied, not written.
                let track = correction.is_none() && !fresh;
                if !(track && reuse && w.fixed_generation == self.generation.0)
                    || w.fixed_valid.len() != blocks.len()
                {
                    w.fixed_valid.clear();
                    w.fixed_valid.resize(blocks.len(), false);
                    w.fixed_stamp.resize(blocks.len(), 0);
                    w.fixed_generation = self.generation.0;
                }
                w.moved.clear();
                for (k, (&(o, size), d)) in blocks.iter().zip(decay).enumerate() {
                    if w.fixed_valid[k] {
                        continue;
                    }
                    let z = &state.as_slice()[o..o + size];
                    let next = &mut w.next.as_mut_slice()[o..o + size];
                    block_times(d, size, z, next);
                    for (v, g) in next.iter_mut().zip(&w.gamma_g.as_slice()[o..o + size]) {
                        *v += g;
                    }
                    // (Finite, so that the check below may skip it.)
                    if track && same_bits(next, z) && next.iter().all(|v| v.is_finite()) {
                        w.fixed_valid[k] = true;
                        w.stamps += 1;
                        w.fixed_stamp[k] = w.stamps;
                    } else {
                        w.moved.push((o, size));
                    }
                }
                partial = track;
                let inverse = correction.and_then(|c| c.inverse.as_ref());
                if let (Some(c), Some(at), Some(inverse)) = (correction, &w.accel, inverse) {
                    // As the dense step's, with x = V zeta and the sums
                    // taken into the modal coordinates:
                    // V^-1 (Phi u - minus) = exp(L h) V^-1 u - V^-1 minus.
                    let e = &self.model.database.e;
                    let hn = &mut w.horner;
                    let into_modal = |next: &mut DVector<f64>,
                                      hn: &Horner,
                                      y: &mut DVector<f64>,
                                      t: &mut DVector<f64>| {
                        gemv(y.as_mut_slice(), 1.0, inverse, hn.u.as_slice(), false);
                        modal_phi_add(blocks, decay, y.as_slice(), t.as_mut_slice(), next);
                        gemv(
                            next.as_mut_slice(),
                            -1.0,
                            inverse,
                            hn.minus.as_slice(),
                            true,
                        );
                    };
                    w.xs.gemv(1.0, basis, state, 0.0);
                    perturbation(&c.accel, at, &w.xs, Some(&w.g), &mut w.dx, &mut w.qa);
                    hn.term(&c.solve, e, h, 0, Some((1.0, &w.dx)));
                    into_modal(&mut w.next, hn, &mut w.modal_y, &mut w.modal_t);
                    // a as x: V a.
                    w.delta.gemv(1.0, basis, &w.next, 0.0);
                    let more = correction_terms(
                        self.order,
                        c,
                        (at, e),
                        h,
                        (&w.xs, &w.delta, &w.g),
                        &mut w.cubic,
                        hn,
                    );
                    if more {
                        into_modal(&mut w.next, hn, &mut w.modal_y, &mut w.modal_t);
                    }
                }
            }
        }
        if !reuse {
            w.gamma_of.copy_from(&w.g);
            w.gamma_valid = true;
        }
        // A partial modal step wrote only the blocks that moved (the others
        // are on their fixed points, finite since they were reached).
        let finite = |v: &[f64]| v.iter().fold(true, |ok, x| ok & x.is_finite());
        let ok = if partial {
            w.moved
                .iter()
                .all(|&(o, size)| finite(&w.next.as_slice()[o..o + size]))
        } else {
            finite(w.next.as_slice())
        };
        if !ok {
            // Nothing changed (a staged discretization's Gamma g is dropped).
            if fresh {
                w.gamma_valid = false;
            }
            w.fixed_valid.clear();
            return Err("the out-of-plane state is no longer finite".into());
        }
        match staged {
            Some((st, _)) => {
                self.step = Some(st);
                self.generation.0 += 1;
                self.recomputed += 1;
            }
            None => {
                let st = self.step.as_mut().expect("not fresh");
                st.repeats = repeats;
                st.held = (held > 0).then_some((*s, held));
            }
        }
        if partial {
            let w = &mut self.work;
            for &(o, size) in &w.moved {
                self.state.as_mut_slice()[o..o + size]
                    .copy_from_slice(&w.next.as_slice()[o..o + size]);
            }
        } else {
            std::mem::swap(&mut self.state, &mut self.work.next);
        }
        Ok(())
    }

    /// Advance by `h` > 0 while the configuration moves within the step:
    /// `gauss` are the schedules and forcings at the step's two Gauss
    /// points t + (1/2 -+ sqrt(3)/6) h (the inputs held, the configuration
    /// and its rates those of the deployment there). Where their matrices
    /// differ, the fourth-order commutator-free Magnus step (Blanes & Moan,
    /// Appl. Numer. Math. 56, 2006; Blanes, Casas, Oteo & Ros, Phys. Rep.
    /// 470, 2009, sec. 5) of the augmented system
    /// (x, 1)' = [[A(t), B(t) g(t)], [0, 0]] (x, 1), so that the forcing's
    /// variation is integrated with the matrices': with M_i that matrix at
    /// the Gauss points, a1 = 1/4 + sqrt(3)/6, a2 = 1/4 - sqrt(3)/6,
    /// `(x, 1) <- exp(h (a2 M_1 + a1 M_2)) exp(h (a1 M_1 + a2 M_2)) (x, 1)`:
    /// two exponentials of (states + 1) square. The product's logarithm is
    /// the two-point Gauss Magnus expansion,
    /// `h/2 (M_1 + M_2) + sqrt(3) h^2 / 12 [M_2, M_1]` to O(h^5); that
    /// single exponential (Iserles & Norsett 1999) is not usable here: the
    /// series converges for h ||A|| < pi, and at 1 ms h ||A|| is some 500
    /// (the 73 kHz structural mode): its commutator gave the stiff modes
    /// real parts of hundreds per step, the state overflowed within the
    /// deployment. Each factor here is the exponential of a matrix of the
    /// model at a configuration near the Gauss points (a2 < 0: 4 % beyond
    /// them), bounded as the frozen step is. The step is computed afresh
    /// (no discretization is cached: the next step's schedule is another)
    /// and the state is left as x. Where the two schedules share their
    /// matrices (the stowed wing below the database's first theta1, where
    /// only theta1 moves), the step is [`Self::advance`] at `mid` (the
    /// schedule and forcing frozen at the middle of the step, as with
    /// order 2).
    pub fn advance_moving(
        &mut self,
        h: f64,
        gauss: [(&Schedule, &Forcing); 2],
        mid: (&Schedule, &Forcing),
    ) -> Result<(), String> {
        let db = &self.model.database;
        let [(s1, f1), (s2, f2)] = gauss;
        if s1.serves(s2, db, 0.0, true) {
            return self.advance(h, mid.0, mid.1);
        }
        let gauss_point = |s: &Schedule, f: &Forcing| -> Result<_, String> {
            let (ss, _) = self.model.state_space(s)?;
            let f_alpha = db.extras(s.theta1, s.phi, s.mach()).f_alpha;
            let b = &ss.b * self.forces_with(s, f, &f_alpha);
            Ok((ss.a, b))
        };
        let (a1, b1) = gauss_point(s1, f1)?;
        let (a2, b2) = gauss_point(s2, f2)?;
        let x = commutator_free_magnus4([(&a1, &b1), (&a2, &b2)], h, &self.x());
        if !x.iter().all(|v| v.is_finite()) {
            return Err("the out-of-plane state is no longer finite".into());
        }
        self.state = x;
        self.step = None;
        self.generation.0 += 1;
        self.recomputed += 1;
        self.work.gamma_valid = false;
        self.unsettle();
        Ok(())
    }

    /// Advance by `h` while the configuration moves from `start` to `end`
    /// (schedules and forcings at the step's ends): exponential time
    /// differencing about the END's matrices A_e, x' = A_e x + r(s) with
    /// r(s) = (A(s) - A_e) x(s) + B(s) g(s) interpolated linearly between
    /// s = 0 and h (r(h) = B_e g_e does not depend on x(h): explicit),
    /// `x <- Phi_e x + Gamma_e g_e + (J0 - J1) (r(0) - r(h))`, J0 = Psi1,
    /// J1 = Psi2 of [`Correction`] (the sum by Horner's scheme: one
    /// product by Phi_e, shared with Phi_e x, and two block solves). Stiff
    /// modes that settle within the step end
    /// in the equilibrium of the end's matrices (where the outputs are
    /// read), not of the middle's. Where the two ends share their matrices
    /// (the stowed wing below the database's first theta1) or there is no
    /// correction (V = 0), the step is [`Self::advance`] at `mid`.
    pub fn advance_end(
        &mut self,
        h: f64,
        start: (&Schedule, &Forcing),
        end: (&Schedule, &Forcing),
        mid: (&Schedule, &Forcing),
    ) -> Result<(), String> {
        self.advance_about_end(h, start, end, mid, None)
    }

    /// [`Self::advance_end`] with r(s) interpolated quadratically, through
    /// its value at the middle of the step too: `middle` is the schedule
    /// and forcing at t + h/2 (the configuration there from the
    /// deployment), x(h/2) predicted as the mean of x(0) and the linear
    /// form's x(h) (its error, O(h^2), enters r multiplied by
    /// A(h/2) - A_e = O(h)):
    /// `x <- Phi_e x + Gamma_e g_e + (Psi1 - 3 Psi2 + 2 Psi3) d(0) + 4 (Psi2 - Psi3) d(h/2)`
    /// with d(s) = r(s) - B_e g_e and Psi3 = int_0^h exp(A_e (h - s))
    /// (s/h)^2 ds: beyond second order where the modes are resolved
    /// (tests/deployment_step: error ratios 4.6 to 8 per halving), the
    /// stiff modes as with the linear form. Computed as the linear form's
    /// x(h) (needed for x(h/2) anyway) plus
    /// `(Psi2 - Psi3) (4 d(h/2) - 2 d(0))`, the same sum regrouped: two
    /// sums by Horner's scheme (J0 - J1 on d(0), J1 - J2 on the
    /// combination), each one product by Phi_e and its block solves.
    ///
    /// Per step, besides the end's exponential and its correction: the
    /// start's rows of q'' are those of the step replaced (the previous
    /// end; formed again, from the structure still cached, only where V or
    /// rho moved in between), the middle's are updated in place in the
    /// work space (with its structure: the one eigenproblem of C(phi) per
    /// step beyond the end's), the products are the project's fused
    /// [`gemv`], and nothing is allocated but by the discretization.
    pub fn advance_end_quadratic(
        &mut self,
        h: f64,
        start: (&Schedule, &Forcing),
        end: (&Schedule, &Forcing),
        mid: (&Schedule, &Forcing),
        middle: (&Schedule, &Forcing),
    ) -> Result<(), String> {
        self.advance_about_end(h, start, end, mid, Some(middle))
    }

    fn advance_about_end(
        &mut self,
        h: f64,
        start: (&Schedule, &Forcing),
        end: (&Schedule, &Forcing),
        mid: (&Schedule, &Forcing),
        middle: Option<(&Schedule, &Forcing)>,
    ) -> Result<(), String> {
        let (se, fe) = end;
        let (s0, f0) = start;
        // Matrices the same at both ends (the stowed wing below the grid's
        // first theta1, phi on its latch): the step is frozen at the middle
        // unless the forcing moves (the rates, with the missile turning),
        // which the forms below integrate with the end's exponential (the
        // cached one: a schedule that the clamp holds still keeps it).
        let db = &self.model.database;
        let still = s0.serves(se, db, 0.0, true);
        let forced = f0 != fe || middle.is_some_and(|(_, fm)| fm != fe);
        if se.speed <= 0.0 || (still && !forced) {
            return self.advance(h, mid.0, mid.1);
        }
        let reuse = self.step.as_ref().is_some_and(|st| {
            // (Under the clamp a dense step only: a modal one would send the
            // step to the frozen one below.)
            let clamped = still
                && st.schedule.serves(se, db, 0.0, true)
                && matches!(st.map, Map::Dense { .. });
            (st.schedule == *se || clamped)
                && (st.h - h).abs() <= STEP_MATCH * h
                && st.correction.is_some()
        });
        if !reuse {
            // The step about to be replaced was, while the wing moves, the
            // previous one, about its end: this step's start. Its rows of
            // q'' there (from [`OutOfPlaneModel::accel`], the same bits as
            // [`Work::prepare`]'s) serve as the start's when the schedule
            // is the same (below); where only V or rho moved in between,
            // the start's are formed now, before the discretization, while
            // the model's structure cache still holds that configuration
            // (it holds the end's after): no eigenproblem, and the end's
            // structure stays cached for the output maps.
            let at_start = |a: &Accel| a.schedule == *s0;
            let w = &mut self.work;
            let recycle = self
                .step
                .as_ref()
                .and_then(|st| st.correction.as_ref())
                .is_some_and(|c| at_start(&c.accel));
            if !recycle && !w.accel.as_ref().is_some_and(at_start) {
                // (An error is reported below, where they are needed.)
                let _ = w.prepare(&self.model, s0);
            }
            // (The state is x already unless the cached step is modal.)
            let x = self.is_modal().then(|| self.x());
            // (With its correction whatever the order.)
            let (step, _) = self.discretize(h, se, false, true, false)?;
            if let Some(x) = x {
                self.state = x;
            }
            let old = self.step.replace(Box::new(step));
            if let Some(c) = old.and_then(|st| st.correction) {
                let w = &mut self.work;
                if at_start(&c.accel) && !w.accel.as_ref().is_some_and(at_start) {
                    w.accel = Some(c.accel);
                }
            }
            self.generation.0 += 1;
            self.recomputed += 1;
            self.work.gamma_valid = false;
            self.unsettle();
        }
        let st = self.step.as_deref().expect("just set");
        let (Some(c), Map::Dense { transition, input }) = (st.correction.as_deref(), &st.map)
        else {
            // (A singular A_e, or a modal step at the same schedule.)
            return self.advance(h, mid.0, mid.1);
        };
        let w = &mut self.work;
        // (Already there unless the step was reused or this is the first.)
        if w.accel.as_ref().is_none_or(|a| a.schedule != *s0) {
            w.prepare(&self.model, s0)?;
        }
        let a0 = w.accel.as_ref().expect("prepared");
        let x = &self.state;
        forces_into(&self.model, s0, f0, &a0.f_alpha, &mut w.g0);
        forces_into(&self.model, se, fe, &st.f_alpha, &mut w.ge);
        // d(0) = r(0) - B_e g_e.
        perturbation_with(
            &c.accel,
            a0,
            x,
            (Some(&w.g0), Some(&w.ge)),
            &mut w.dx,
            &mut w.qa,
        );
        // The linear form, x(h) = Phi_e x + Gamma_e g_e + (J0 - J1) d(0)
        // = Phi_e (x + u) + Gamma_e g_e - minus ([`Horner`]; the products
        // by [`gemv`], as in [`Self::advance`]).
        let e = &self.model.database.e;
        let hn = &mut w.horner;
        hn.term(&c.solve, e, h, 1, Some((-1.0, &w.dx)));
        hn.term(&c.solve, e, h, 0, Some((1.0, &w.dx)));
        hn.with_dense(transition, x, &mut w.xs, &mut w.next);
        gemv(w.next.as_mut_slice(), 1.0, input, w.ge.as_slice(), true);
        if let Some((sm, fm)) = middle {
            // d(h/2) at the predicted x(h/2) = (x + linear x(h)) / 2.
            for ((m, a), b) in w.xm.iter_mut().zip(x.iter()).zip(w.next.iter()) {
                *m = (a + b) * 0.5;
            }
            // The structure and the rows of q'' there, in place (not
            // through the model's cache: it keeps the end's).
            let key = (sm.theta1.to_bits(), sm.phi.to_bits());
            if w.mid_structure.as_ref().is_none_or(|(k, _)| *k != key) {
                w.mid_structure = None;
                let st_m = self.model.structure_uncached(sm.theta1, sm.phi)?;
                w.mid_structure = Some((key, st_m));
            }
            let st_m = &w.mid_structure.as_ref().expect("just set").1;
            if w.mid_accel.as_ref().is_none_or(|a| a.schedule != *sm) {
                update_accel(&self.model, sm, st_m, &mut w.point, &mut w.mid_accel)?;
            }
            let am = w.mid_accel.as_ref().expect("just set");
            forces_into(&self.model, sm, fm, &am.f_alpha, &mut w.gm);
            perturbation_with(
                &c.accel,
                am,
                &w.xm,
                (Some(&w.gm), Some(&w.ge)),
                &mut w.dm,
                &mut w.qa,
            );
            // (J0 - 3 J1 + 2 J2) d0 + 4 (J1 - J2) dm is the linear form's
            // (J0 - J1) d0 plus (J1 - J2) (4 dm - 2 d0).
            for (m, d) in w.dm.iter_mut().zip(w.dx.iter()) {
                *m = 4.0 * *m - 2.0 * d;
            }
            let hn = &mut w.horner;
            hn.term(&c.solve, e, h, 2, Some((-1.0, &w.dm)));
            hn.term(&c.solve, e, h, 1, Some((1.0, &w.dm)));
            hn.term(&c.solve, e, h, 0, None);
            hn.add_dense(transition, &mut w.next);
        }
        if !w.next.iter().all(|v| v.is_finite()) {
            return Err("the out-of-plane state is no longer finite".into());
        }
        std::mem::swap(&mut self.state, &mut self.work.next);
        self.work.gamma_valid = false;
        Ok(())
    }

    /// The discretization at (h, s): with `modal`, modal when A has a
    /// well-conditioned eigenbasis ([`MAX_MODAL_CONDITION`]), with V^-1 (to
    /// take a state into it), else dense; with its [`Correction`] when
    /// `corrected` (the order is above 0, or the deployment's step about
    /// the end). A function of its arguments alone, so that a restored
    /// state finds the same one.
    fn discretize(
        &self,
        h: f64,
        s: &Schedule,
        modal: bool,
        corrected: bool,
        stiff: bool,
    ) -> Result<(Step, Option<DMatrix<f64>>), String> {
        let (ss, _) = self.model.state_space(s)?;
        let f_alpha = self
            .model
            .database
            .extras(s.theta1, s.phi, s.mach())
            .f_alpha;
        let (transition, input) = dense_discretization(&ss, h);
        let modal = modal
            .then(|| real_modes(&ss.a, MAX_MODAL_CONDITION))
            .flatten()
            .map(|m| {
                let vib = &m.inverse * &ss.b;
                (modal_step(m, h), vib)
            })
            .filter(|(m, vib)| modal_matches(m, &transition, &input, vib));
        if let Some((
            ModalStep {
                modes,
                decay,
                weight,
            },
            vib,
        )) = modal
        {
            // The correction forms its sums in x, and takes them into the
            // modal coordinates by V^-1.
            let correction = if corrected {
                self.correction(s, &ss, h, None)?.map(|mut c| {
                    c.inverse = Some(modes.inverse.clone());
                    c
                })
            } else {
                None
            };
            let step = Step {
                schedule: *s,
                h,
                repeats: 0,
                held: None,
                map: Map::Modal {
                    basis: modes.basis,
                    blocks: modes.blocks,
                    decay,
                    weight,
                    input: vib,
                },
                f_alpha,
                correction,
            };
            return Ok((step, Some(modes.inverse)));
        }
        let correction = if corrected {
            self.correction(s, &ss, h, stiff.then_some(&transition))?
        } else {
            None
        };
        Ok((
            Step {
                schedule: *s,
                h,
                repeats: 0,
                held: None,
                map: Map::Dense { transition, input },
                f_alpha,
                correction,
            },
            None,
        ))
    }

    /// The [`Correction`] of the step at `s` (A = `ss.a`): A's blocks for
    /// its solves and the rows of q'' there; with the transition Phi =
    /// exp(A h) given, its [`StiffPairs`] (order [`STIFF`]). None where A
    /// is singular (V = 0: the lag rates vanish).
    fn correction(
        &self,
        s: &Schedule,
        ss: &StateSpace,
        h: f64,
        stiff: Option<&DMatrix<f64>>,
    ) -> Result<Option<Box<Correction>>, String> {
        if s.speed <= 0.0 {
            return Ok(None);
        }
        let Some(solve) = BlockSolve::new(ss) else {
            return Ok(None);
        };
        let st = self.model.structure_at(s.theta1, s.phi)?;
        let accel = self.model.accel(s, &st)?;
        let sought = stiff.is_some();
        let stiff = stiff
            .and_then(|phi| StiffPairs::new((ss, &st, &accel), (&self.model.database, s), h, phi))
            .map(Box::new);
        Ok(Some(Box::new(Correction {
            accel,
            solve,
            stiff,
            sought,
            inverse: None,
        })))
    }

    /// The stiff pairs of the cached step, where the stiff orders ask for
    /// them and it was discretized without them (about a moving step's
    /// end, which does not split): sought as [`Self::correction`] would
    /// have (the same function of the step's schedule, length and
    /// transition), so that the step is what a restore discretizes at its
    /// key ([`Self::restore_caches`]) once it serves another schedule
    /// corrected. (Without it, after the deployment V or rho moving within
    /// the tolerance were corrected without the split until the next
    /// discretization, and a state restored there continued with it.)
    fn seek_stiff_pairs(&mut self) -> Result<(), String> {
        if !self.stiff() {
            return Ok(());
        }
        let model = self.model.clone();
        let Some(st) = self.step.as_deref_mut() else {
            return Ok(());
        };
        let (Some(c), Map::Dense { transition, .. }) = (st.correction.as_deref_mut(), &st.map)
        else {
            return Ok(());
        };
        if c.sought || c.inverse.is_some() {
            return Ok(());
        }
        let (ss, _) = model.state_space(&st.schedule)?;
        let structure = model.structure_at(st.schedule.theta1, st.schedule.phi)?;
        c.stiff = StiffPairs::new(
            (&ss, &structure, &c.accel),
            (&model.database, &st.schedule),
            st.h,
            transition,
        )
        .map(Box::new);
        c.sought = true;
        Ok(())
    }

    /// An impulse `impulse` (N.s, along +z) at the local point (s, c) of
    /// `plate`: the rates jump by (M - rho b^2/2 A2)^-1 phi(s, c) J (the
    /// apparent mass included).
    pub fn apply_point_impulse(
        &mut self,
        sch: &Schedule,
        plate: PlateId,
        s: f64,
        c: f64,
        impulse: f64,
    ) -> Result<(), String> {
        let (ss, _) = self.model.state_space(sch)?;
        let row = self.model.local_rows(plate, s, c).w;
        let dx = &ss.b * (row * impulse);
        match self.step.as_deref().map(|st| &st.map) {
            Some(Map::Modal { basis, .. }) => {
                let dz = basis
                    .clone()
                    .lu()
                    .solve(&dx)
                    .ok_or("the modal basis is singular")?;
                self.unsettle();
                self.state += dz;
            }
            _ => {
                self.unsettle();
                self.state += dx;
            }
        }
        self.maps = None;
        Ok(())
    }

    /// w (m), w' (m/s), w'' (m/s^2) and the slopes dw/ds, dw/dc (rad) at
    /// the local point (s, c) of `plate`, with the schedule and forcing of
    /// the communication point.
    pub fn point_motion(
        &self,
        sch: &Schedule,
        f: &Forcing,
        plate: PlateId,
        s: f64,
        c: f64,
    ) -> Result<[f64; 5], String> {
        let n = self.model.coordinates();
        let (ss, _) = self.model.state_space(sch)?;
        let g = self.forces(sch, f);
        let x = self.x();
        let rate = &ss.a * &x + &ss.b * g;
        let r = self.model.local_rows(plate, s, c);
        let q = x.rows(0, n);
        Ok([
            r.w.dot(&q),
            r.w.dot(&x.rows(n, n)),
            r.w.dot(&rate.rows(n, n)),
            r.w_s.dot(&q),
            r.w_c.dot(&q),
        ])
    }

    /// Where the cached discretization and output maps were computed (the
    /// schedule, step size and count of exact repeats, which decides
    /// whether the step is modal; the schedule): with a schedule tolerance
    /// the discretization may lag behind the current schedule, so that a
    /// restored state continues bit for bit only with the same one
    /// ([`Self::restore_caches`]); the output maps follow from it and the
    /// schedule of the outputs ([`Self::outputs`]), and their key only
    /// spares recomputing them.
    pub fn cache_keys(&self) -> (Option<StepKey>, Option<Schedule>) {
        (
            self.step.as_ref().map(|st| StepKey {
                schedule: st.schedule,
                h: st.h,
                repeats: st.repeats,
                held: st.held,
            }),
            self.maps.as_ref().map(|m| m.schedule),
        )
    }

    /// Recompute the caches at the keys [`Self::cache_keys`] gave. The
    /// stored state is taken as it was saved with them: in the modal
    /// coordinates of the step at `step` when that step is modal (it is
    /// not converted).
    pub fn restore_caches(
        &mut self,
        step: Option<StepKey>,
        maps: Option<Schedule>,
    ) -> Result<(), String> {
        self.step = match step {
            Some(StepKey {
                schedule: s,
                h,
                repeats,
                held,
            }) => {
                let mut st = self
                    .discretize(h, &s, repeats >= MODAL_AFTER, self.order > 0, self.stiff())?
                    .0;
                st.repeats = repeats.min(MODAL_AFTER);
                st.held = held.map(|(at, k)| (at, k.min(HELD_AFTER)));
                Some(Box::new(st))
            }
            None => None,
        };
        self.generation.0 += 1;
        self.work.gamma_valid = false;
        self.unsettle();
        self.maps = match maps {
            Some(s) => Some(Box::new(self.model.output_maps(&s)?)),
            None => None,
        };
        self.generation.1 += 1;
        Ok(())
    }

    /// Whether a discretization takes the stiff pairs ([`StiffPairs`]):
    /// at order [`STIFF`] with a schedule tolerance (at 0 no step is
    /// corrected). A change of either drops the cached step in the FMU,
    /// so that a restored state, discretized at the current ones, finds
    /// the same step.
    pub fn stiff(&self) -> bool {
        self.order >= STIFF && self.tolerance > 0.0
    }

    /// The stiff pairs ([`StiffPairs`]) of the cached step's correction:
    /// 0 without a step, a correction or any pair.
    pub fn stiff_pairs(&self) -> usize {
        self.step
            .as_ref()
            .and_then(|st| st.correction.as_ref())
            .and_then(|c| c.stiff.as_ref())
            .map_or(0, |sp| sp.l.len())
    }

    /// Forget the cached discretization (after the state is restored, say);
    /// the state is kept (as x).
    pub fn invalidate(&mut self) {
        self.unsettle();
        self.state = self.x();
        self.step = None;
        self.generation.0 += 1;
        self.work.gamma_valid = false;
    }

    /// The outputs at the current state with the schedule and forcing of
    /// the communication point. Every output is linear in the state, the
    /// generalized forces and alpha, at one schedule: `s` itself when the
    /// last step corrects to it ([`Correction`]: evaluated directly from
    /// the terms at `s`, without the maps), else, through maps, that of
    /// the last step's matrices when it serves `s` (within the tolerance,
    /// the same matrices as the motion used), else `s` itself. So the maps
    /// are a function of the state and `s`, never of which outputs were
    /// read before or when (issue 6: with a tolerance, maps kept from the
    /// last read made the outputs depend on the read history); they are
    /// cached by that schedule.
    pub fn outputs(&mut self, s: &Schedule, f: &Forcing) -> Result<Outputs, String> {
        let db = &self.model.database;
        if self.step.as_deref().is_some_and(|st| {
            st.correction.is_some()
                && (st.schedule != *s || st.repeats == 0)
                && st.schedule.serves(s, db, self.tolerance, false)
        }) {
            // A corrected step's matrices: the current schedule's terms,
            // evaluated directly. So too on a step just computed at this
            // schedule (not yet repeated: with V and rho moving, or the
            // wing, the next step is corrected again), where forming the
            // output maps (C, D of the state space) cost as much as the
            // exponential; they serve once the schedule repeats (held
            // inputs, the modal step's outputs).
            let w = &mut self.work;
            w.prepare(&self.model, s)?;
            // Read output by output, at the same point: the last values
            // serve while the state, schedule and forcing repeat bit for
            // bit (the state compared as stored, with its step).
            let same = |a: &DVector<f64>, b: &DVector<f64>| {
                a.iter()
                    .zip(b.iter())
                    .all(|(x, y)| x.to_bits() == y.to_bits())
            };
            if let Some((lg, ls, lf, lx, y)) = &w.last {
                if *lg == self.generation.0 && ls == s && lf == f && same(lx, &self.state) {
                    return Ok(Outputs::from_array(*y));
                }
            }
            // The forces as the step formed them (the inertial forces kept
            // while the configuration and forcing repeat: the same bits).
            let at = w.accel.take().expect("prepared");
            w.forces(&self.model, s, f, &at.f_alpha);
            w.accel = Some(at);
            let at = w.accel.as_ref().expect("prepared");
            let x = match self.step.as_deref().map(|st| &st.map) {
                Some(Map::Modal { basis, .. }) => {
                    w.xs.gemv(1.0, basis, &self.state, 0.0);
                    &w.xs
                }
                _ => &self.state,
            };
            let y = self
                .model
                .outputs_direct(at, s, x, &w.g, f.incidence, (&mut w.qa, &mut w.row));
            match &mut w.last {
                Some((lg, ls, lf, lx, ly)) => {
                    (*lg, *ls, *lf, *ly) = (self.generation.0, *s, *f, y);
                    lx.copy_from(&self.state);
                }
                None => w.last = Some((self.generation.0, *s, *f, self.state.clone(), y)),
            }
            return Ok(Outputs::from_array(y));
        }
        let at = match &self.step {
            Some(st) if st.schedule.serves(s, db, self.tolerance, false) => st.schedule,
            _ => *s,
        };
        if self.maps.as_ref().is_none_or(|m| m.schedule != at) {
            self.maps = Some(Box::new(self.model.output_maps(&at)?));
            self.generation.1 += 1;
        }
        let maps = self.maps.as_ref().expect("just set");
        let w = &mut self.work;
        w.forces(&self.model, s, f, &maps.f_alpha);
        // y = C x + D g + e alpha, without allocating; C x = (C V) zeta
        // from modal coordinates.
        match self.step.as_deref().map(|st| &st.map) {
            Some(Map::Modal { basis, blocks, .. }) => {
                if w.cv.as_ref().is_none_or(|(g, _)| *g != self.generation) {
                    w.cv = Some((self.generation, &maps.c * basis));
                }
                let cv = &w.cv.as_ref().expect("just set").1;
                // By block, a block's share kept while it sits on one
                // fixed point (a settled lag block's), summed in block order.
                if w.block_cv != self.generation || w.block_stamp.len() != blocks.len() {
                    w.block_stamp.clear();
                    w.block_stamp.resize(blocks.len(), 0);
                    w.block_out.resize(blocks.len(), [0.0; OUTPUTS]);
                    w.group_valid.clear();
                    w.block_cv = self.generation;
                }
                let fixed =
                    w.fixed_valid.len() == blocks.len() && w.fixed_generation == self.generation.0;
                // Summed by groups of GROUP blocks, a group's sum kept while
                // none of its blocks changed: the order of the additions is
                // the same either way.
                let groups = blocks.len().div_ceil(GROUP);
                if w.group_out.len() != groups || w.group_valid.len() != groups {
                    w.group_out.clear();
                    w.group_out.resize(groups, [0.0; OUTPUTS]);
                    w.group_valid.clear();
                    w.group_valid.resize(groups, false);
                }
                let mut y = [0.0; OUTPUTS];
                for (gi, group) in blocks.chunks(GROUP).enumerate() {
                    let mut changed = !w.group_valid[gi];
                    for (kk, &(o, size)) in group.iter().enumerate() {
                        let k = gi * GROUP + kk;
                        let stamp = if fixed && w.fixed_valid[k] {
                            w.fixed_stamp[k]
                        } else {
                            0
                        };
                        if stamp == 0 || w.block_stamp[k] != stamp {
                            let z = &self.state.as_slice()[o..o + size];
                            let mut c = [0.0; OUTPUTS];
                            for (j, &zj) in z.iter().enumerate() {
                                let col = &cv.as_slice()[(o + j) * OUTPUTS..(o + j + 1) * OUTPUTS];
                                for (ci, &a) in c.iter_mut().zip(col) {
                                    *ci += a * zj;
                                }
                            }
                            w.block_out[k] = c;
                            w.block_stamp[k] = stamp;
                            changed = true;
                        }
                    }
                    if changed {
                        let mut p = [0.0; OUTPUTS];
                        for k in gi * GROUP..gi * GROUP + group.len() {
                            for (pi, ci) in p.iter_mut().zip(&w.block_out[k]) {
                                *pi += ci;
                            }
                        }
                        w.group_out[gi] = p;
                        w.group_valid[gi] = true;
                    }
                    for (yi, pi) in y.iter_mut().zip(&w.group_out[gi]) {
                        *yi += pi;
                    }
                }
                w.cx.copy_from_slice(&y);
            }
            _ => w.cx.gemv(1.0, &maps.c, &self.state, 0.0),
        }
        // D g, kept while the forces and the maps repeat.
        if w.dg_maps != Some(self.generation.1) || !same_bits(w.dg_of.as_slice(), w.g.as_slice()) {
            w.dg.gemv(1.0, &maps.d, &w.g, 0.0);
            w.dg_of.copy_from(&w.g);
            w.dg_maps = Some(self.generation.1);
        }
        let y: [f64; OUTPUTS] =
            std::array::from_fn(|i| w.cx[i] + w.dg[i] + maps.e[i] * f.incidence);
        Ok(Outputs::from_array(y))
    }
}

impl Outputs {
    /// From the values in the order of the fields.
    fn from_array(y: [f64; OUTPUTS]) -> Self {
        Outputs {
            alpha1: y[0],
            alpha1_dot: y[1],
            beta1: y[2],
            tip_deflection: y[3],
            aero_lift: y[4],
            root_force_z: y[5],
            root_moment_x: y[6],
            root_moment_y: y[7],
            torsion_moment: y[8],
            bending_moment: y[9],
        }
    }
}

/// The generalized forces of the forcing at the schedule into `g`, with the
/// steady forces per unit incidence and dynamic pressure `f_alpha` there.
fn forces_into(
    model: &OutOfPlaneModel,
    s: &Schedule,
    f: &Forcing,
    f_alpha: &DVector<f64>,
    g: &mut DVector<f64>,
) {
    model.inertial_forces_into(s, f, g);
    if f.incidence != 0.0 && s.speed > 0.0 {
        g.axpy(s.dynamic_pressure() * f.incidence, f_alpha, 1.0);
    }
}

/// The outputs as linear maps at one schedule: y = C x + D g + e alpha,
/// in the order of the fields of [`Outputs`].
#[derive(Clone, Debug)]
struct OutputMaps {
    schedule: Schedule,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    e: DVector<f64>,
    f_alpha: DVector<f64>,
}

impl OutOfPlaneModel {
    /// The output maps (see [`OutOfPlane::outputs`]): with
    /// q'' = A_r x + B_r g (the rows of q'' of the state space),
    /// - the aerodynamic outputs (lift, moments about O1 along x_B, y_B)
    ///   `q_d [A0 q + (b/V) A1 q' + (b/V)^2 A2 q'' + D x_L + y_alpha alpha]`,
    ///   written without dividing by V;
    /// - the force of the elastic motion on the missile at O1, the air's
    ///   less what accelerates the mass: `F_z = L - int rho w''`, and its
    ///   moments `M_x = M_air,x - int y rho w''`, `M_y = M_air,y + int x rho w''`;
    /// - the root springs' moments.
    fn output_maps(&self, s: &Schedule) -> Result<OutputMaps, String> {
        let n = self.coordinates();
        let (ss, _) = self.state_space(s)?;
        let ns = ss.len();
        let nl = ns - 2 * n;
        let ex = self.database.extras(s.theta1, s.phi, s.mach());
        let ar = ss.a.rows(n, n).into_owned();
        let br = ss.b.rows(n, n).into_owned();
        let b = self.database.semichord;
        let qdyn = s.dynamic_pressure();
        let c1 = 0.5 * s.density * s.speed * b;
        let c2 = 0.5 * s.density * b * b;
        let no = ex.a0.nrows();
        let mut air_c = DMatrix::zeros(no, ns);
        air_c.view_mut((0, 0), (no, n)).copy_from(&(&ex.a0 * qdyn));
        air_c.view_mut((0, n), (no, n)).copy_from(&(&ex.a1 * c1));
        if nl > 0 {
            air_c
                .view_mut((0, 2 * n), (no, nl))
                .copy_from(&(&ex.d * qdyn));
        }
        air_c += &ex.a2 * &ar * c2;
        let air_d = &ex.a2 * &br * c2;
        let air_e = &ex.y_alpha * qdyn;
        let p = &self.structure.params;
        // Rows of int rho w'', int x rho w'', int y rho w'' over q''.
        let [m0, mx, my] = self.mass_moment_rows(s);
        let k = OUTPUTS;
        let mut c = DMatrix::zeros(k, ns);
        let mut d = DMatrix::zeros(k, n);
        let mut e = DVector::zeros(k);
        match &self.root_rows {
            Some([a, b]) => {
                c.view_mut((0, 0), (1, n)).copy_from(&a.transpose());
                c.view_mut((1, n), (1, n)).copy_from(&a.transpose());
                c.view_mut((2, 0), (1, n)).copy_from(&b.transpose());
            }
            None => {
                c[(0, 0)] = 1.0;
                c[(1, n)] = 1.0;
                c[(2, 1)] = 1.0;
            }
        }
        c.view_mut((3, 0), (1, n)).copy_from(&self.tip.transpose());
        // Lift.
        c.row_mut(4).copy_from(&air_c.row(0));
        d.row_mut(4).copy_from(&air_d.row(0));
        e[4] = air_e[0];
        // The root: F_z, M_x, M_y.
        for (r, w, sign, a) in [(5, &m0, -1.0, 0), (6, &my, -1.0, 1), (7, &mx, 1.0, 2)] {
            let wt = w.transpose();
            c.row_mut(r).copy_from(&(air_c.row(a) + (&wt * &ar) * sign));
            d.row_mut(r).copy_from(&(air_d.row(a) + (&wt * &br) * sign));
            e[r] = air_e[a];
        }
        let flap =
            p.flap_k * (1.0 + 6.0 * p.flap_eta * self.structure.options.flap_deflection.powi(2));
        match &self.root_rows {
            Some([a, b]) => {
                c.view_mut((8, 0), (1, n))
                    .copy_from(&(a.transpose() * p.torsion_k));
                c.view_mut((9, 0), (1, n))
                    .copy_from(&(b.transpose() * flap));
            }
            None => {
                c[(8, 0)] = p.torsion_k;
                c[(9, 1)] = flap;
            }
        }
        Ok(OutputMaps {
            schedule: *s,
            c,
            d,
            e,
            f_alpha: ex.f_alpha,
        })
    }
}

/// The dense exact discretization: Phi = exp(A h) and
/// Gamma = int_0^h exp(A s) ds B, from one exponential of the augmented
/// matrix `[[A, B], [0, 0]] h` (Van Loan 1978), balanced.
fn dense_discretization(ss: &StateSpace, h: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (ns, n) = (ss.len(), ss.n);
    // The input block is scaled to the norm of A h (the top-right block
    // of the exponential is linear in it), so that it does not add
    // squarings and their rounding to the transition.
    let ah = &ss.a * h;
    let bh = &ss.b * h;
    let norm1 = |m: &DMatrix<f64>| {
        m.column_iter()
            .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let scale = (norm1(&bh) / norm1(&ah).max(1.0)).max(f64::MIN_POSITIVE);
    let mut aug = DMatrix::zeros(ns + n, ns + n);
    aug.view_mut((0, 0), (ns, ns)).copy_from(&ah);
    aug.view_mut((0, ns), (ns, n)).copy_from(&(bh / scale));
    let (phi, gamma) = balanced_exp_augmented(aug, ns);
    (phi, gamma * scale)
}

/// exp of the augmented matrix `X = [[P, Q], [0, 0]]` (P the first `ns`
/// rows and columns) as its blocks (Phi, Gamma), `exp(X) = [[Phi, Gamma],
/// [0, I]]`: balanced as the whole matrix (its zero rows are left alone:
/// D = 1 on the inputs), then exponentiated in its block form
/// ([`exponential_augmented`]): exp(X) = D exp(D^-1 X D) D^-1.
fn balanced_exp_augmented(mut aug: DMatrix<f64>, ns: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = aug.ncols() - ns;
    let d = balance(&mut aug);
    let (mut phi, mut gamma) = exponential_augmented(
        &aug.view((0, 0), (ns, ns)).into_owned(),
        &aug.view((0, ns), (ns, n)).into_owned(),
    );
    for j in 0..ns {
        for i in 0..ns {
            phi[(i, j)] *= d[i] / d[j];
        }
    }
    for j in 0..n {
        for i in 0..ns {
            gamma[(i, j)] *= d[i] / d[ns + j];
        }
    }
    (phi, gamma)
}

/// One step of x' = A(t) x + b(t) by the fourth-order commutator-free
/// Magnus method ([`OutOfPlane::advance_moving`]) from (A, b) at the two
/// Gauss points t + (1/2 -+ sqrt(3)/6) h:
/// `x <- exp(h (a2 M_1 + a1 M_2)) exp(h (a1 M_1 + a2 M_2)) (x, 1)`.
pub fn commutator_free_magnus4(
    gauss: [(&DMatrix<f64>, &DVector<f64>); 2],
    h: f64,
    x: &DVector<f64>,
) -> DVector<f64> {
    let [(a1, b1), (a2, b2)] = gauss;
    let (w1, w2) = (0.25 + 3f64.sqrt() / 6.0, 0.25 - 3f64.sqrt() / 6.0);
    let mut x = x.clone();
    for (c1, c2) in [(w1, w2), (w2, w1)] {
        let a = a1 * (c1 * h) + a2 * (c2 * h);
        let b = b1 * (c1 * h) + b2 * (c2 * h);
        x = augmented_exp_times(a, &b, &x);
    }
    x
}

/// The exact step of x' = A x + b (A, b constant) over `h`, as
/// [`augmented_exp_times`] of (A h, b h): the frozen step of one schedule.
pub fn frozen_step(a: &DMatrix<f64>, b: &DVector<f64>, h: f64, x: &DVector<f64>) -> DVector<f64> {
    augmented_exp_times(a * h, &(b * h), x)
}

/// `Phi x + c` with `[[Phi, c], [0, 1]] = exp([[a, b], [0, 0]])` (the
/// exact step of x' = a x + b over a unit time), balanced, the column b
/// scaled as in [`dense_discretization`].
fn augmented_exp_times(a: DMatrix<f64>, b: &DVector<f64>, x: &DVector<f64>) -> DVector<f64> {
    let ns = a.nrows();
    let norm1 = a
        .column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let scale = (b.iter().map(|v| v.abs()).sum::<f64>() / norm1.max(1.0)).max(f64::MIN_POSITIVE);
    let mut aug = DMatrix::zeros(ns + 1, ns + 1);
    aug.view_mut((0, 0), (ns, ns)).copy_from(&a);
    aug.view_mut((0, ns), (ns, 1)).copy_from(&(b / scale));
    let (phi, gamma) = balanced_exp_augmented(aug, ns);
    let mut next = gamma.column(0) * scale;
    next.gemv(1.0, &phi, x, 1.0);
    next
}

/// The out-of-plane outputs at a communication point (SI, frame B).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Outputs {
    /// Root torsion alpha1, rad, and its rate, rad/s.
    pub alpha1: f64,
    pub alpha1_dot: f64,
    /// Root flap beta1, rad.
    pub beta1: f64,
    /// w at the outer tip's trailing corner, m.
    pub tip_deflection: f64,
    /// Total aerodynamic normal force on both plates along +z_B, N.
    pub aero_lift: f64,
    /// Force of the elastic motion on the missile at O1 along z_B, N
    /// (aerodynamic plus inertial; the rigid plates' share is the
    /// deployment model's).
    pub root_force_z: f64,
    /// Moments of it about O1, x_B and y_B, N.m.
    pub root_moment_x: f64,
    pub root_moment_y: f64,
    /// Moment in the root torsion spring about x1 (torsion_k alpha1), N.m.
    pub torsion_moment: f64,
    /// Moment in the root flap spring about y1 (tangent flap stiffness
    /// times beta1), N.m.
    pub bending_moment: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small matrix of the rational form's shape, [[0, I, 0], [A_qq,
    /// A_qv, A_qL], [0, E, Lambda]] (n = 2, N_L = 4), with its roots of
    /// order 1 (so that the quadrature below converges fast at h = 1).
    fn rational_shape() -> StateSpace {
        let (n, nl) = (2, 4);
        let ns = 2 * n + nl;
        let mut a = DMatrix::zeros(ns, ns);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        let rows = [
            [-4.0, 1.0, -0.3, 0.1, 0.2, -0.1, 0.05, 0.3],
            [0.5, -3.0, 0.05, -0.2, -0.1, 0.25, 0.15, -0.05],
        ];
        for (i, r) in rows.iter().enumerate() {
            for (j, v) in r.iter().enumerate() {
                a[(n + i, j)] = *v;
            }
        }
        for j in 0..nl {
            a[(2 * n + j, n)] = 0.3 + 0.1 * j as f64;
            a[(2 * n + j, n + 1)] = -0.2 + 0.15 * j as f64;
            a[(2 * n + j, 2 * n + j)] = -0.5 * (j + 1) as f64;
        }
        StateSpace {
            n,
            lags: nl,
            a,
            b: DMatrix::zeros(ns, n),
        }
    }

    #[test]
    fn the_block_solve_inverts_the_rational_form() {
        let ss = rational_shape();
        let ns = ss.len();
        let solve = BlockSolve::new(&ss).expect("invertible");
        let e = ss.a.view((2 * ss.n, ss.n), (ss.lags, ss.n)).into_owned();
        let y = DVector::from_fn(ns, |i, _| (1.0 + i as f64).sin());
        let mut z = DVector::zeros(ns);
        solve.solve(&e, y.as_slice(), z.as_mut_slice());
        let r = &ss.a * &z - &y;
        assert!(r.amax() < 1e-14 * y.amax(), "residual {:.1e}", r.amax());
    }

    /// Horner's scheme in A^-1 against J_k = int_0^h exp(A (h - s))
    /// (s/h)^k ds by 40-point Gauss-Legendre quadrature (exact to
    /// rounding for this smooth integrand, an independent path).
    #[test]
    fn horner_sums_match_the_integrals_by_quadrature() {
        let ss = rational_shape();
        let (n, ns) = (ss.n, ss.len());
        let h = 1.0;
        let solve = BlockSolve::new(&ss).expect("invertible");
        let e = ss.a.view((2 * n, n), (ss.lags, n)).into_owned();
        let (nodes, weights) = crate::structure::legendre::gauss_legendre(40);
        let j = |k: i32| -> DMatrix<f64> {
            let mut sum = DMatrix::zeros(ns, ns);
            for (t, w) in nodes.iter().zip(&weights) {
                let s = 0.5 * h * (t + 1.0);
                sum += exponential(&(&ss.a * (h - s))) * (0.5 * h * w * (s / h).powi(k));
            }
            sum
        };
        let v: Vec<DVector<f64>> = (0..4)
            .map(|k| DVector::from_fn(ns - n, |i, _| ((k * 7 + i) as f64 * 0.37).cos()))
            .collect();
        let full = |v: &DVector<f64>| {
            let mut f = DVector::zeros(ns);
            f.rows_mut(n, ns - n).copy_from(v);
            f
        };
        let mut expected = DVector::zeros(ns);
        for (k, v) in v.iter().enumerate() {
            expected += j(k as i32) * full(v);
        }
        let mut hn = Horner::new(ns);
        for k in (0..4).rev() {
            hn.term(&solve, &e, h, k, Some((1.0, &v[k])));
        }
        let got = exponential(&(&ss.a * h)) * &hn.u - &hn.minus;
        let err = (&got - &expected).amax() / expected.amax();
        assert!(err < 1e-12, "Horner against quadrature: {err:.1e}");
        // Again with a zero term and a coefficient (the sum restarts).
        for k in (0..3).rev() {
            let term = (k != 1).then(|| (-2.0, &v[k]));
            hn.term(&solve, &e, h, k, term);
        }
        let got = exponential(&(&ss.a * h)) * &hn.u - &hn.minus;
        let expected = (j(0) * full(&v[0]) + j(2) * full(&v[2])) * -2.0;
        let err = (&got - &expected).amax() / expected.amax();
        assert!(err < 1e-12, "the second sum: {err:.1e}");
    }

    /// [`RowsV`] (R^T V by the Mach cell's parts) against the product by
    /// the current schedule's rows (`Accel::rows_t`, interpolated and
    /// assembled as every step does), on the shipped database at m = 10,
    /// V and rho moved within the cell; outside it, no answer. (Skipped
    /// without build/resources/aero.db, which `scripts/deploy.sh` builds,
    /// unless FOLDWING_REQUIRE_AERO=1: then a failure.)
    #[test]
    fn the_rows_times_v_by_parts_match_the_product() {
        use crate::model::params::Params;
        use crate::structure::WingOptions;
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("build/resources/aero.db");
        let db = match Database::read(&path) {
            Ok(db) => db,
            // scripts/test.sh runs this test again once the database is
            // built, with FOLDWING_REQUIRE_AERO=1: a skip would pass.
            Err(e) if std::env::var_os("FOLDWING_REQUIRE_AERO").is_some_and(|v| v == "1") => {
                panic!("{}: {e}", path.display())
            }
            Err(e) => {
                eprintln!("SKIPPED: {}: {e}", path.display());
                return;
            }
        };
        let p = Params::default();
        let st = WingStructure::new(&p, &WingOptions::default()).unwrap();
        let model = OutOfPlaneModel::reduced(st, Arc::new(db), 10).unwrap();
        let s0 = Schedule {
            theta1: p.lock_theta1,
            phi: p.lock_phi,
            speed: 250.0,
            density: 1.1,
            sound_speed: 340.29,
        };
        let st0 = model.structure_at(s0.theta1, s0.phi).unwrap();
        let ns = model.state_space(&s0).unwrap().0.len();
        let v = DMatrix::from_fn(ns, 4, |i, j| ((i * 5 + j) as f64 * 0.3).sin());
        let rows = RowsV::new(&model.database, &s0, &st0, &v);
        for (speed, density) in [(250.0, 1.1), (262.0, 1.05), (240.0, 1.2)] {
            let s = Schedule {
                speed,
                density,
                ..s0
            };
            let direct = model.accel(&s, &st0).unwrap().rows_t.tr_mul(&v);
            let mut parts = DMatrix::zeros(direct.nrows(), direct.ncols());
            assert!(rows.at(&model.database, &s, &mut parts), "{s:?}");
            let err = (&parts - &direct).amax() / direct.amax();
            assert!(err < 1e-12, "{speed} {density}: {err:.1e}");
        }
        // Mach 0.88: the next cell of the grid.
        let far = Schedule { speed: 300.0, ..s0 };
        let mut parts = DMatrix::zeros(10, 4);
        assert!(!rows.at(&model.database, &far, &mut parts));
    }

    /// exp2 (the closed form) against the Taylor exponential of the 2 x 2
    /// matrix (`statespace::exponential`): a complex pair (a stiff mode's
    /// block, 15 rad per step), a real pair, a double root.
    #[test]
    fn the_closed_form_2x2_exponential_matches_the_taylor_one() {
        for m in [
            [-0.3e3, 15.5e3, -15.4e3, -0.35e3],
            [-2.0e3, 0.4e3, 0.3e3, -1.0e3],
            [-1.0e3, 1.0e3, 0.0, -1.0e3],
        ] {
            let h = 1e-3;
            let got = exp2(m, h);
            let x = DMatrix::from_row_slice(2, 2, &m) * h;
            let e = exponential(&x);
            let want = [e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]];
            let scale = want.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).abs() < 1e-12 * scale, "{m:?}: {got:?} {want:?}");
            }
        }
    }
}
