//! The FoldingWing model behind the generic FMI layer: inputs and
//! parameters by value reference, the deployment simulation, outputs, and
//! the flat state bytes.

use super::variables::{self, vr, UNITS};
use crate::fmi::model::{
    Fmi2Model, InstantiateContext, LogCategory, Logger, ModelError, NullLogger, Phase, StepOutcome,
};
use crate::fmi::variable::{Unit, Variable};
use crate::model::deployment::{Deployment, DeploymentState, Event, Hold, COORDINATE_NAMES};
use crate::model::dynamics::Environment;
use crate::model::geometry::body_clearance;
use crate::model::loads::{centroids, pin_loads, PinLoads};
use crate::model::params::Params;
use crate::structure::{PlateId, WingStructure};
use crate::timedomain::database::{self, load_or_build, shape_hash, DatabaseOptions};
use crate::timedomain::outofplane::{
    Forcing, OutOfPlane, OutOfPlaneModel, Outputs, Schedule, StepKey, HELD_AFTER, TRANSONIC_BAND,
};
use nalgebra::{DMatrix, Vector3};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

/// The inputs of INTERFACE.md, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    pub speed: f64,
    pub air_density: f64,
    /// Cumulative actuator impulse, N.s.
    pub impulse: f64,
    pub piston_force: f64,
    pub incidence: f64,
    pub sound_speed: f64,
    pub specific_force: [f64; 3],
    pub body_rate: [f64; 3],
}

impl Inputs {
    /// The table's start values.
    pub fn start() -> Self {
        let s = |r| start_value(r);
        Inputs {
            speed: s(vr::V),
            air_density: s(vr::RHO),
            impulse: s(vr::IMPULSE),
            piston_force: s(vr::PISTON_FORCE),
            incidence: s(vr::ALPHA),
            sound_speed: s(vr::SOUND_SPEED),
            specific_force: [
                s(vr::BODY_ACCEL_X),
                s(vr::BODY_ACCEL_Y),
                s(vr::BODY_ACCEL_Z),
            ],
            body_rate: [
                s(vr::BODY_OMEGA_X),
                s(vr::BODY_OMEGA_Y),
                s(vr::BODY_OMEGA_Z),
            ],
        }
    }

    pub fn environment(&self) -> Environment {
        Environment {
            speed: self.speed,
            air_density: self.air_density,
            incidence: self.incidence,
            piston_force: self.piston_force,
            specific_force: Vector3::from(self.specific_force),
            body_rate: Vector3::from(self.body_rate),
        }
    }

    fn values(&self) -> [f64; 12] {
        let [ax, ay, az] = self.specific_force;
        let [wx, wy, wz] = self.body_rate;
        [
            self.speed,
            self.air_density,
            self.impulse,
            self.piston_force,
            self.incidence,
            self.sound_speed,
            ax,
            ay,
            az,
            wx,
            wy,
            wz,
        ]
    }

    fn from_values(v: [f64; 12]) -> Self {
        Inputs {
            speed: v[0],
            air_density: v[1],
            impulse: v[2],
            piston_force: v[3],
            incidence: v[4],
            sound_speed: v[5],
            specific_force: [v[6], v[7], v[8]],
            body_rate: [v[9], v[10], v[11]],
        }
    }
}

fn start_value(r: u32) -> f64 {
    variables::variables()
        .iter()
        .find(|v| v.value_reference == r)
        .map_or(0.0, |v| v.start)
}

/// How the out-of-plane aeroelastic model was asked for
/// (`aeroelastic.enabled`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum AeroelasticRequest {
    /// Left at its start value: on when the FMU has its database, off
    /// (logged) when not.
    IfAvailable,
    /// Set to true: a missing database is an error.
    Required,
    /// Set to false.
    Off,
}

/// A model handed in by a caller (tests, tools), compared by identity.
#[derive(Clone, Debug)]
struct Given(Arc<OutOfPlaneModel>);

impl PartialEq for Given {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// The pin loads of the last communication point they were read at, with
/// what they are a function of (the deployment's q, q' and holds and the
/// inputs, compared bit for bit; the parameters clear it): the wing at rest
/// on its locks with the inputs held has the same loads step after step,
/// and each root output read at one point shares them. Not state: equal
/// whatever it holds.
#[derive(Clone, Debug, Default)]
struct LoadsCache(Option<(LoadsKey, PinLoads)>);

/// What [`FoldingWing::loads`] depends on besides the parameters, as bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct LoadsKey {
    q: [u64; 4],
    hold: [Hold; 2],
    inputs: [u64; 12],
}

impl PartialEq for LoadsCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// One FoldingWing instance.
#[derive(Clone, Debug, PartialEq)]
pub struct FoldingWing {
    params: Params,
    inputs: Inputs,
    deployment: Deployment,
    /// Part of the cumulative `impulse` input already applied, N.s.
    applied_impulse: f64,
    start_time: f64,
    /// The FMU's resources folder (from fmi2Instantiate).
    resource_dir: Option<PathBuf>,
    request: AeroelasticRequest,
    /// `aeroelastic.schedule_tolerance`.
    schedule_tolerance: f64,
    /// `aeroelastic.modes`: 0 no reduction, else the normal modes kept.
    modes: u32,
    /// `aeroelastic.folded_modes`: the folded wing's modes added.
    folded_modes: u32,
    /// `aeroelastic.lag_modes`: the lowest modes whose lag states are
    /// kept (0: all).
    lag_modes: u32,
    /// `aeroelastic.deployment_step`: 0 to 3.
    deployment_step: u8,
    /// `aeroelastic.correction_order`: 0 to 6 (`OutOfPlane::order`).
    correction_order: u8,
    /// `aeroelastic.deployment_turn`, rad.
    deployment_turn: f64,
    given: Option<Given>,
    /// The out-of-plane motion, when the aeroelastic model runs.
    out_of_plane: Option<OutOfPlane>,
    /// The Mach number of the last step lay in the transonic band.
    transonic: bool,
    /// Outputs at the current communication point (cleared by any change).
    cached: Option<Outputs>,
    /// The pin loads and what they were computed from (see
    /// [`LoadsCache`]).
    loads: LoadsCache,
    /// Whether building the out-of-plane model for the outputs before
    /// initialization ([`Self::early_model`]) was tried with the current
    /// parameters, and whether `out_of_plane` comes from it.
    early_tried: bool,
    early: bool,
}

/// `flutter.speed` where there is no flutter (or no database), m/s.
pub const NO_FLUTTER: f64 = crate::timedomain::flutter_table::NO_FLUTTER;

const STATE_MAGIC: &[u8; 4] = b"FWMS";
/// 2: the out-of-plane parameters, the aeroelastic request and the
/// out-of-plane states; 3: with the count of exact repeats of the cached
/// step (which decides whether the stored states are modal coordinates);
/// 4: with `aeroelastic.modes`; 5: with `aeroelastic.deployment_step`;
/// 6: with the schedule held and served corrected, and for how many steps
/// (`HELD_AFTER`), and `aeroelastic.correction_order`; 7: with
/// `aeroelastic.lag_modes`; 8: with `aeroelastic.deployment_turn`.
const STATE_VERSION: u16 = 8;

/// Models built in this process, by the database's hash,
/// `aeroelastic.modes` and `folded_modes`, and `lag_modes`: an FMU reset per case of a sweep builds the
/// structure (and projects the database) once (immutable data only: the
/// instances' computations stay their own).
type ModelCache = Mutex<HashMap<(u64, (usize, usize), usize), Arc<OutOfPlaneModel>>>;

/// `aeroelastic.lag_modes` as [`OutOfPlaneModel::lag_coordinates`] keeps
/// it: 0 where it keeps every coordinate's lags (0, or at least the
/// model's `coordinates`).
fn normalized_lags(k: usize, coordinates: usize) -> usize {
    if k >= coordinates {
        0
    } else {
        k
    }
}

fn model_cache() -> &'static ModelCache {
    static CACHE: OnceLock<ModelCache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// Empties this process's caches of models and databases (what no live
/// instance holds is freed). Runs when the shared library is unloaded
/// ([`RELEASE_AT_UNLOAD`]): a host that loads the FMU afresh for every
/// simulation (fmpy's `simulate_fmu` does, from a new folder each time)
/// would otherwise lose the 28 MB of the database and structure at each
/// unload, where valgrind reports them definitely lost. Skips a cache that
/// another thread holds at that moment.
pub fn release_caches() {
    if let Ok(mut cache) = model_cache().try_lock() {
        drop(std::mem::take(&mut *cache));
    }
    crate::timedomain::database::release_memory_cache();
}

#[cfg(all(feature = "fmi-export", target_os = "linux"))]
extern "C" fn release_caches_at_unload() {
    // Nothing may unwind out of a destructor the loader calls.
    let _ = std::panic::catch_unwind(release_caches);
}

/// [`release_caches`] in the ELF destructors: the loader calls it at
/// `dlclose` of the shared library (and at exit).
#[cfg(all(feature = "fmi-export", target_os = "linux"))]
#[used]
#[link_section = ".fini_array"]
pub static RELEASE_AT_UNLOAD: extern "C" fn() = release_caches_at_unload;

/// The hash of the parameters that shape the structure and the database.
fn shaping(p: &Params) -> u64 {
    shape_hash(p, &DatabaseOptions::for_params(p))
}

impl FoldingWing {
    /// A new instance at the table's start values.
    pub fn new() -> Self {
        let params = variables::default_params();
        FoldingWing {
            deployment: Deployment::new(params.clone(), 0.0),
            params,
            inputs: Inputs::start(),
            applied_impulse: 0.0,
            start_time: 0.0,
            resource_dir: None,
            request: AeroelasticRequest::IfAvailable,
            schedule_tolerance: variables::SCHEDULE_TOLERANCE,
            modes: 0,
            folded_modes: 0,
            lag_modes: 0,
            deployment_step: variables::DEPLOYMENT_STEP as u8,
            deployment_turn: variables::DEPLOYMENT_TURN,
            correction_order: variables::CORRECTION_ORDER as u8,
            given: None,
            out_of_plane: None,
            transonic: false,
            cached: None,
            loads: LoadsCache::default(),
            early_tried: false,
            early: false,
        }
    }

    /// Use `model` for the out-of-plane motion instead of loading the
    /// database from the resources at initialization (tests and tools with
    /// a database of their own, a coarse one say). Its parameters must be
    /// those of the instance at initialization.
    pub fn with_model(mut self, model: Arc<OutOfPlaneModel>) -> Self {
        self.given = Some(Given(model));
        self
    }

    /// An impulse (N.s, along +z) at the local point (s, c) of a plate
    /// (s from the plate's root along its span, c across it), now: a
    /// hammer blow for the vibration case. An error without the model.
    pub fn apply_point_impulse(
        &mut self,
        plate: PlateId,
        s: f64,
        c: f64,
        impulse: f64,
    ) -> Result<(), ModelError> {
        let sch = self.schedule_now();
        self.cached = None;
        self.out_of_plane
            .as_mut()
            .ok_or_else(|| ModelError::new("the out-of-plane aeroelastic model is off"))?
            .apply_point_impulse(&sch, plate, s, c, impulse)
            .map_err(ModelError::new)
    }

    /// w, w', w'' and the slopes dw/ds, dw/dc at the local point (s, c) of a
    /// plate now (zeros without the model).
    pub fn point_motion(&self, plate: PlateId, s: f64, c: f64) -> [f64; 5] {
        let st = &self.deployment.state;
        match &self.out_of_plane {
            Some(oop) => oop
                .point_motion(
                    &self.schedule_now(),
                    &self.forcing(st.qd.x, st.qd.y),
                    plate,
                    s,
                    c,
                )
                .unwrap_or([f64::NAN; 5]),
            None => [0.0; 5],
        }
    }

    /// The out-of-plane motion, when it runs.
    pub fn out_of_plane(&self) -> Option<&OutOfPlane> {
        self.out_of_plane.as_ref()
    }

    /// The schedule at the current communication point.
    fn schedule_now(&self) -> Schedule {
        let s = &self.deployment.state;
        Schedule {
            theta1: s.q.x,
            phi: s.q.y,
            speed: self.inputs.speed,
            density: self.effective_density(),
            sound_speed: self.inputs.sound_speed,
        }
    }

    /// rho for the out-of-plane aerodynamics: 0 with aero.enabled = false.
    fn effective_density(&self) -> f64 {
        if self.params.aero_enabled {
            self.inputs.air_density
        } else {
            0.0
        }
    }

    fn forcing(&self, theta1_dot: f64, phi_dot: f64) -> Forcing {
        Forcing {
            incidence: self.inputs.incidence,
            specific_force_z: self.inputs.specific_force[2],
            body_rate: self.inputs.body_rate,
            theta1_dot,
            phi_dot,
        }
    }

    /// The deployment again from `state` (of this step), to be advanced
    /// inside the step: the same parameters and tolerance.
    fn replay(&self, state: &DeploymentState) -> Deployment {
        Deployment {
            params: self.deployment.params.clone(),
            state: state.clone(),
            tolerance: self.deployment.tolerance,
        }
    }

    /// The schedule (configuration of `state`, the inputs of now) and
    /// forcing (its rates) of a deployment state.
    fn configuration(&self, state: &DeploymentState) -> (Schedule, Forcing) {
        let schedule = Schedule {
            theta1: state.q.x,
            phi: state.q.y,
            ..self.schedule_now()
        };
        (schedule, self.forcing(state.qd.x, state.qd.y))
    }

    /// A moving step from `start` (the deployment at `t0`, after any impulse
    /// of the communication point) to the deployment's state now, `h` later,
    /// in the pieces that `aeroelastic.deployment_step` 1 and 3 integrate one
    /// by one: the moving matrices about each piece's end are smooth inside
    /// a piece. They have kinks where the schedule has: at the step's
    /// `events` (a lock or stop impact makes the rates jump, a latch release
    /// or a stop left the accelerations) and where theta1 or phi crosses a
    /// line of the database's grid (its coefficients are linear between the
    /// lines: the slope of A(s) jumps there; theta1's first line is where
    /// the clamp below it ends). Across a kink, the quadratic in s through a
    /// piece's start, middle and end is first order only: on the shipped
    /// database at 1 ms steps alpha1's error grew a hundredfold where theta1
    /// crossed 90 deg, and the outer lock's impact inside the step left
    /// every output off by 3e-4 to 4e-2 (docs/timedomain.md, "Moving
    /// configuration"). The configurations inside the step come from the
    /// deployment advanced again from `start` (DOPRI5 at the same
    /// tolerance): an event's piece ends just before it (its rates, the
    /// left limit) and the next starts there with the rates just after it;
    /// a grid crossing is located on the cubic Hermite interpolant of the
    /// angles between the ends of its event-free interval, then the
    /// deployment advanced there. The last piece ends at the deployment's
    /// own state, as one piece did before. Kinks closer than
    /// [`KINK_MERGE`] h to another or to an end are not split at.
    fn moving_pieces(
        &self,
        start: &DeploymentState,
        t0: f64,
        h: f64,
        env: &Environment,
        events: &[Event],
    ) -> Option<Vec<Piece>> {
        let end = &self.deployment.state;
        let db = &self.out_of_plane.as_ref()?.model.database;
        let (thetas, phis) = (&db.theta1, &db.phi);
        let fresh = |state: &DeploymentState| self.replay(state);
        let mut scratch = Vec::new();
        // How far from an event its limits are taken, as a fraction of the
        // step: at least 1 ns (the deployment advanced again locates an
        // event within some 1e-12 relative of its angles, over their rate,
        // of the main run's), at most a tenth of a merged kink's reach.
        let eps = (EVENT_SIDE_S / h).clamp(EVENT_SIDE, 0.1 * KINK_MERGE);
        // The deployment just before (`-1`) or after (`1`) the fraction c of
        // the step, from `state` (at a fraction before it).
        let side = |state: &DeploymentState, c: f64, sign: f64, scratch: &mut Vec<Event>| {
            let mut probe = fresh(state);
            probe
                .advance(t0 + (c + sign * eps) * h, env, scratch)
                .ok()?;
            Some(probe.state)
        };
        // Events in the step (its ends included: a time event at its start
        // fires after `start` was taken): cuts, or, within KINK_MERGE of an
        // end, only their rates there (the right limit of the last such
        // event at the start, the left limit of the first at the end).
        let mut first = start.clone();
        let mut last = end.clone();
        let mut cuts: Vec<f64> = Vec::new();
        let mut near_end: Option<f64> = None;
        let mut times: Vec<f64> = events
            .iter()
            .filter_map(event_time)
            .map(|t| (t - t0) / h)
            .collect();
        times.sort_by(f64::total_cmp);
        for c in times {
            if !(0.0..=1.0).contains(&c) {
                continue;
            }
            if c < KINK_MERGE {
                first.qd = side(start, c, 1.0, &mut scratch)?.qd;
            } else if c > 1.0 - KINK_MERGE {
                near_end = near_end.or(Some(c));
            } else if cuts.last().is_none_or(|&p| c - p >= KINK_MERGE) {
                cuts.push(c);
            }
        }
        if let Some(c) = near_end {
            last.qd = side(start, c, -1.0, &mut scratch)?.qd;
        }
        // A schedule that the grid's clamp holds still (the stowed wing
        // below theta1's first line, phi on its latch: the structure
        // depends on phi, not on theta1) has no kink.
        // Nor does a wing out of the air (V = 0: the step is frozen at its
        // middle, and pieces of other lengths would each take an
        // exponential).
        let still = self
            .configuration(start)
            .0
            .serves(&self.configuration(end).0, db, 0.0, true);
        if self.inputs.speed <= 0.0 || (cuts.is_empty() && still) {
            let mut inner = fresh(start);
            inner.advance(t0 + 0.5 * h, env, &mut scratch).ok()?;
            return Some(vec![self.piece(h, &first, &last, Some(&inner.state))]);
        }
        let mut inner = fresh(start);
        let mut pieces = Vec::new();
        // The current piece's start: its fraction and state (the right
        // limit at an event).
        let mut from = (0.0, first);
        for (k, &to) in cuts.iter().chain([&1.0]).enumerate() {
            let is_event = k < cuts.len();
            // The interval's end: just before the event, or the state now.
            let left = if is_event {
                side(&inner.state, to, -1.0, &mut scratch)?
            } else {
                last.clone()
            };
            // Grid crossings inside it, on the cubic Hermite interpolant.
            let span = (to - from.0) * h;
            let mut inside: Vec<f64> = [(thetas, 0), (phis, 1)]
                .iter()
                .flat_map(|&(grid, j)| {
                    let (q, qd) = (
                        |st: &DeploymentState| st.q[j],
                        |st: &DeploymentState| st.qd[j],
                    );
                    crossings(q(&from.1), qd(&from.1), q(&left), qd(&left), span, grid)
                })
                .map(|u| from.0 + u * (to - from.0))
                .collect();
            inside.sort_by(f64::total_cmp);
            let mut ends: Vec<f64> = Vec::new();
            for c in inside {
                let after = ends.last().copied().unwrap_or(from.0);
                if c - after >= KINK_MERGE && to - c >= KINK_MERGE {
                    ends.push(c);
                }
            }
            ends.push(to);
            // Then evenly, where a piece would turn further than
            // `aeroelastic.deployment_turn` (the turn taken as proportional
            // to the time over the interval).
            let rate = (left.q - from.1.q).abs().max() / (to - from.0);
            let mut a = from.0;
            let mut even = Vec::with_capacity(ends.len());
            for &b in &ends {
                let n = (rate * (b - a) / self.deployment_turn).ceil().max(1.0);
                even.extend((1..n as usize).map(|i| a + (b - a) * i as f64 / n));
                even.push(b);
                a = b;
            }
            let ends = even;
            for (j, &b) in ends.iter().enumerate() {
                inner
                    .advance(t0 + 0.5 * (from.0 + b) * h, env, &mut scratch)
                    .ok()?;
                let middle = inner.state.clone();
                let at_b = if j + 1 == ends.len() {
                    left.clone()
                } else {
                    inner.advance(t0 + b * h, env, &mut scratch).ok()?;
                    inner.state.clone()
                };
                pieces.push(self.piece((b - from.0) * h, &from.1, &at_b, Some(&middle)));
                from = (b, at_b);
            }
            if is_event {
                // After the event: the configuration of its left limit
                // (continuous across it), the rates of its right one.
                inner.advance(t0 + (to + eps) * h, env, &mut scratch).ok()?;
                from.1.qd = inner.state.qd;
            }
        }
        Some(pieces)
    }

    /// One piece of a moving step: `h` long from `a` to `b` through `middle`
    /// (None: the mean of the ends).
    fn piece(
        &self,
        h: f64,
        a: &DeploymentState,
        b: &DeploymentState,
        middle: Option<&DeploymentState>,
    ) -> Piece {
        let mean = |x: f64, y: f64| 0.5 * (x + y);
        let mid = (
            Schedule {
                theta1: mean(a.q.x, b.q.x),
                phi: mean(a.q.y, b.q.y),
                ..self.schedule_now()
            },
            self.forcing(mean(a.qd.x, b.qd.x), mean(a.qd.y, b.qd.y)),
        );
        Piece {
            h,
            start: self.configuration(a),
            end: self.configuration(b),
            mid,
            middle: middle.map_or(mid, |m| self.configuration(m)),
        }
    }

    /// Before fmi2ExitInitializationMode builds the out-of-plane model,
    /// build it for the outputs, at rest, when they are first read: they
    /// must be those the initialized instance gives for the same inputs
    /// (the incidence's lift, the inertial loads, the flutter speed), as
    /// one master reads them in initialization mode and another only after
    /// it (issue 6: libcosim against fmpy's loop). Setting a parameter
    /// drops it; fmi2ExitInitializationMode builds the model again (from
    /// the process's caches) and reports any error.
    fn early_model(&mut self) {
        let at_start = self.deployment.state.time == self.start_time && self.applied_impulse == 0.0;
        if self.out_of_plane.is_some() || self.early_tried || !at_start {
            return;
        }
        self.early_tried = true;
        if let Ok(Some(mut oop)) = self.build_out_of_plane(&mut NullLogger) {
            self.tune(&mut oop);
            self.out_of_plane = Some(oop);
            self.early = true;
            self.cached = None;
        }
    }

    /// Forget the model [`Self::early_model`] built (its parameters change).
    fn drop_early_model(&mut self) {
        if self.early {
            self.out_of_plane = None;
            self.early = false;
        }
        self.early_tried = false;
    }

    /// The out-of-plane outputs now (zero without the aeroelastic model).
    fn oop_outputs(&mut self) -> Outputs {
        if let Some(o) = self.cached {
            return o;
        }
        let s = &self.deployment.state;
        let (schedule, forcing) = (self.schedule_now(), self.forcing(s.qd.x, s.qd.y));
        let o = match &mut self.out_of_plane {
            Some(oop) => oop.outputs(&schedule, &forcing).unwrap_or_default(),
            None => Outputs::default(),
        };
        self.cached = Some(o);
        o
    }

    /// phi_k^T M q of the k-th lowest normal mode at the current fold angle.
    fn modal_amplitude(&self, k: usize) -> f64 {
        let Some(oop) = &self.out_of_plane else {
            return 0.0;
        };
        let st = &oop.model.structure;
        match st.normal_modes(self.deployment.state.q.y, k + 1) {
            Ok(m) => {
                let x = oop.x();
                // q = T eta with a modal reduction.
                let q = oop
                    .model
                    .structural(x.rows(0, oop.model.coordinates()).into_owned());
                let shape: DMatrix<f64> = m.shapes.columns(k, 1).into_owned();
                (shape.transpose() * st.mass() * q)[(0, 0)]
            }
            Err(_) => f64::NAN,
        }
    }

    /// The reduction asked for: (`aeroelastic.modes`,
    /// `aeroelastic.folded_modes`), the folded ones only with deployed ones
    /// ([`OutOfPlaneModel::reduction`]'s convention).
    fn reduction(&self) -> (usize, usize) {
        let modes = self.modes as usize;
        let folded = if modes == 0 {
            0
        } else {
            self.folded_modes as usize
        };
        (modes, folded)
    }

    /// The lag states asked for (`aeroelastic.lag_modes`, 0 without a
    /// reduction: [`OutOfPlaneModel::with_lag_coordinates`]).
    fn lag_modes(&self) -> usize {
        if self.modes == 0 {
            0
        } else {
            self.lag_modes as usize
        }
    }

    /// The instance's settings of the out-of-plane step
    /// (`aeroelastic.schedule_tolerance`, `aeroelastic.correction_order`),
    /// in one place for the three places an out-of-plane model is made
    /// (early, at the end of initialization, on a restore).
    fn tune(&self, oop: &mut OutOfPlane) {
        oop.tolerance = self.schedule_tolerance;
        oop.order = self.correction_order;
    }

    /// Load or take the out-of-plane model, as `aeroelastic.enabled` asks.
    fn build_out_of_plane(
        &self,
        logger: &mut dyn Logger,
    ) -> Result<Option<OutOfPlane>, ModelError> {
        if self.request == AeroelasticRequest::Off {
            return Ok(None);
        }
        let model = if let Some(Given(m)) = &self.given {
            if shaping(&m.structure.params) != shaping(&self.params) {
                return Err(ModelError::new(
                    "the out-of-plane model given to this instance was built for other structural parameters",
                ));
            }
            let lags = normalized_lags(self.lag_modes(), m.coordinates());
            if m.reduction() != self.reduction() || m.lag_coordinates() != lags {
                if m.modes() != 0 {
                    return Err(ModelError::new(format!(
                        "the out-of-plane model given to this instance is reduced to {:?} (deployed, folded) modes with the lag states of {} (0: all), aeroelastic.modes, aeroelastic.folded_modes and aeroelastic.lag_modes ask for {:?} and {}",
                        m.reduction(),
                        m.lag_coordinates(),
                        self.reduction(),
                        self.lag_modes()
                    )));
                }
                // A full model given: reduce it as asked.
                let (modes, folded) = self.reduction();
                Arc::new(
                    OutOfPlaneModel::reduced_folded(
                        m.structure.clone(),
                        m.database.clone(),
                        modes,
                        folded,
                    )
                    .and_then(|r| r.with_lag_coordinates(self.lag_modes()))
                    .map_err(ModelError::new)?,
                )
            } else {
                m.clone()
            }
        } else {
            let file = self
                .resource_dir
                .as_ref()
                .map(|d| d.join(database::FILE_NAME))
                .filter(|f| f.exists());
            if file.is_none() {
                let why = match &self.resource_dir {
                    None => "the FMU was instantiated without a resource location".to_string(),
                    Some(d) => format!("{} is missing", d.join(database::FILE_NAME).display()),
                };
                if self.request == AeroelasticRequest::Required {
                    return Err(ModelError::new(format!(
                        "aeroelastic.enabled = true but {why}: package the FMU with its database (scripts/deploy.sh) or set aeroelastic.enabled = false"
                    )));
                }
                logger.log(
                    LogCategory::Warning,
                    &format!(
                        "{why}: the out-of-plane aeroelastic model is off (alpha1, aero.lift, tip.deflection and the modal outputs stay 0; the root loads are the rigid plates'); set aeroelastic.enabled = false to say so, or true to require it"
                    ),
                );
                return Ok(None);
            }
            let db = load_or_build(self.resource_dir.as_deref(), &self.params, &mut |m| {
                logger.log(LogCategory::All, m)
            })
            .map_err(|e| ModelError::new(e.to_string()))?;
            // (lag_modes at or above the basis's size keeps every lag, as
            // 0 does: one model for both.)
            let basis = self.reduction().0 + self.reduction().1;
            let key = (
                db.hash,
                self.reduction(),
                normalized_lags(self.lag_modes(), basis.max(1)),
            );
            let cached = model_cache().lock().unwrap().get(&key).cloned();
            match cached {
                Some(m) => m,
                None => {
                    let o = DatabaseOptions::for_params(&self.params);
                    let st = WingStructure::new(&self.params, &o.wing)
                        .map_err(|e| ModelError::new(e.to_string()))?;
                    let (modes, folded) = self.reduction();
                    let m = Arc::new(
                        OutOfPlaneModel::reduced_folded(st, db.clone(), modes, folded)
                            .and_then(|r| r.with_lag_coordinates(self.lag_modes()))
                            .map_err(ModelError::new)?,
                    );
                    model_cache().lock().unwrap().insert(key, m.clone());
                    m
                }
            }
        };
        logger.log(
            LogCategory::All,
            &format!(
                "out-of-plane aeroelastic model: {} {}, {} states",
                model.coordinates(),
                if model.modes() > 0 {
                    "normal modes of the deployed wing (aeroelastic.modes)"
                } else {
                    "coordinates"
                },
                model.states()
            ),
        );
        Ok(Some(OutOfPlane::new(model)))
    }

    /// The physics state, for tools and tests.
    pub fn deployment(&self) -> &Deployment {
        &self.deployment
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The flutter speed of the current configuration, density and Mach,
    /// m/s, from the database's flutter boundary (Mach matched to the
    /// speed): [`NO_FLUTTER`] where it has none, in vacuum, with
    /// aero.enabled = false or without the aeroelastic model.
    fn flutter_speed(&self) -> f64 {
        let rho = self.effective_density();
        match &self.out_of_plane {
            Some(oop) if rho > 0.0 => {
                let s = &self.deployment.state;
                oop.model
                    .database
                    .flutter_speed(s.q.x, s.q.y, rho, self.inputs.sound_speed)
            }
            _ => NO_FLUTTER,
        }
    }

    /// The loads of the wing on the missile now (cached: [`LoadsCache`]).
    fn loads(&mut self) -> PinLoads {
        let s = &self.deployment.state;
        let key = LoadsKey {
            q: [s.q.x, s.q.y, s.qd.x, s.qd.y].map(f64::to_bits),
            hold: s.hold,
            inputs: self.inputs.values().map(f64::to_bits),
        };
        if let Some((k, loads)) = &self.loads.0 {
            if *k == key {
                return *loads;
            }
        }
        let env = self.inputs.environment();
        let dynamics = self.deployment.dynamics(&env);
        let loads = pin_loads(&self.deployment, &env, &dynamics);
        self.loads.0 = Some((key, loads));
        loads
    }
}

/// The Real parameter behind value reference `r`.
fn param_slot(p: &mut Params, r: u32) -> Option<&mut f64> {
    Some(match r {
        vr::INNER_SPAN => &mut p.inner_span,
        vr::INNER_CHORD => &mut p.inner_chord,
        vr::OUTER_SPAN => &mut p.outer_span,
        vr::OUTER_CHORD => &mut p.outer_chord,
        vr::THICKNESS => &mut p.thickness,
        vr::DENSITY => &mut p.density,
        vr::SPRING_K => &mut p.spring_k,
        vr::SPRING_ETA => &mut p.spring_eta,
        vr::SPRING_FREE_ANGLE => &mut p.spring_free_angle,
        vr::LOCK_THETA1 => &mut p.lock_theta1,
        vr::LOCK_PHI => &mut p.lock_phi,
        vr::LOCK_RESTITUTION => &mut p.lock_restitution,
        vr::LATCH_RELEASE_THETA1 => &mut p.latch_release_theta1,
        vr::LATCH_RELEASE_TIME => &mut p.latch_release_time,
        vr::PISTON_ARM => &mut p.piston_arm,
        vr::ACTUATOR_IMPULSE => &mut p.actuator_impulse,
        vr::ACTUATOR_FIRE_TIME => &mut p.actuator_fire_time,
        vr::AERO_EDGE_CD => &mut p.aero_edge_cd,
        vr::AERO_SKIN_CF => &mut p.aero_skin_cf,
        vr::YOUNGS_MODULUS => &mut p.youngs_modulus,
        vr::POISSON_RATIO => &mut p.poisson_ratio,
        vr::TORSION_K => &mut p.torsion_k,
        vr::FLAP_K => &mut p.flap_k,
        vr::FLAP_ETA => &mut p.flap_eta,
        vr::FOLD_PIN_K => &mut p.fold_pin_k,
        vr::PIN_FOOTPRINT => &mut p.pin_footprint,
        vr::DAMPING => &mut p.damping,
        _ => return None,
    })
}

/// The input behind value reference `r`.
fn input_slot(i: &mut Inputs, r: u32) -> Option<&mut f64> {
    Some(match r {
        vr::V => &mut i.speed,
        vr::RHO => &mut i.air_density,
        vr::IMPULSE => &mut i.impulse,
        vr::PISTON_FORCE => &mut i.piston_force,
        vr::ALPHA => &mut i.incidence,
        vr::SOUND_SPEED => &mut i.sound_speed,
        vr::BODY_ACCEL_X => &mut i.specific_force[0],
        vr::BODY_ACCEL_Y => &mut i.specific_force[1],
        vr::BODY_ACCEL_Z => &mut i.specific_force[2],
        vr::BODY_OMEGA_X => &mut i.body_rate[0],
        vr::BODY_OMEGA_Y => &mut i.body_rate[1],
        vr::BODY_OMEGA_Z => &mut i.body_rate[2],
        _ => return None,
    })
}

impl FoldingWing {
    /// Checks across parameters that no single range can express.
    fn check_parameters(p: &Params) -> Result<(), ModelError> {
        if p.piston_arm > p.inner_span {
            return Err(ModelError::new(format!(
                "piston.arm = {} m lies beyond the inner wing: allowed (0, inner.span = {} m]",
                p.piston_arm, p.inner_span
            )));
        }
        if p.latch_release_theta1 > p.lock_theta1 {
            return Err(ModelError::new(format!(
                "latch.release_theta1 = {} rad lies beyond lock.theta1 = {} rad: allowed [0, lock.theta1]",
                p.latch_release_theta1, p.lock_theta1
            )));
        }
        let half_chord = 0.5 * p.inner_chord.min(p.outer_chord);
        if p.pin_footprint > half_chord {
            return Err(ModelError::new(format!(
                "pin.footprint = {} m is more than half a chord: allowed [1e-4, min(inner.chord, outer.chord) / 2 = {half_chord} m]",
                p.pin_footprint
            )));
        }
        Ok(())
    }

    fn log_events(&self, events: &[Event], logger: &mut dyn Logger) {
        for e in events {
            let (category, text) = describe(e, &self.params);
            logger.log(category, &text);
        }
    }
}

/// One piece of a moving step ([`FoldingWing::moving_pieces`]): its length
/// and the schedules and forcings at its start, its end and its middle
/// (`mid`, the mean of the ends, for a step that freezes it).
struct Piece {
    h: f64,
    start: (Schedule, Forcing),
    end: (Schedule, Forcing),
    mid: (Schedule, Forcing),
    middle: (Schedule, Forcing),
}

/// Kinks of a moving step's schedule closer than this fraction of the step
/// to another or to an end are not split at (a piece's correction sums
/// carry 1 / (lambda h)^3 of its slow roots in their rounding: pieces of a
/// few us would lose digits; a kink left at 0.05 of a piece costs about
/// 0.05^2 of the error a kink in the middle would).
pub const KINK_MERGE: f64 = 0.05;

/// How far before and after an event, as a fraction of the step, the
/// deployment is taken for its rates' left and right limits, and at least
/// how far in seconds ([`EVENT_SIDE_S`]): the deployment advanced again
/// from the step's start takes other DOPRI5 steps than the main run and
/// locates an event within some 1e-12 of the angles over their rate of
/// it (up to about 1e-9 s for a slow stop impact).
const EVENT_SIDE: f64 = 1e-7;
const EVENT_SIDE_S: f64 = 1e-9;

/// The time of an event after which the deployment's rates or
/// accelerations jump (not the body clearance's).
fn event_time(e: &Event) -> Option<f64> {
    match *e {
        Event::Impulse { time, .. }
        | Event::Released { time, .. }
        | Event::LockImpact { time, .. }
        | Event::StopImpact { time, .. }
        | Event::LeftStop { time, .. } => Some(time),
        Event::Deployed { .. } | Event::EnteredBody { .. } | Event::LeftBody { .. } => None,
    }
}

/// Where the cubic Hermite interpolant through (q0, v0) and (q1, v1) over
/// `span` s crosses a line of `grid`, as fractions of the span in (0, 1)
/// (bisection; only lines with q0 and q1 on either side).
fn crossings(q0: f64, v0: f64, q1: f64, v1: f64, span: f64, grid: &[f64]) -> Vec<f64> {
    let p = |u: f64| {
        let (u2, u3) = (u * u, u * u * u);
        (2.0 * u3 - 3.0 * u2 + 1.0) * q0
            + (u3 - 2.0 * u2 + u) * span * v0
            + (3.0 * u2 - 2.0 * u3) * q1
            + (u3 - u2) * span * v1
    };
    grid.iter()
        .filter(|&&g| (q0 - g) * (q1 - g) < 0.0)
        .map(|&g| {
            let (mut lo, mut hi) = (0.0, 1.0);
            let below = q0 < g;
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                if (p(m) < g) == below {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        })
        .collect()
}

impl Default for FoldingWing {
    fn default() -> Self {
        FoldingWing::new()
    }
}

fn describe(e: &Event, p: &Params) -> (LogCategory, String) {
    let name = |j: usize| COORDINATE_NAMES[j];
    match *e {
        Event::Impulse {
            time,
            impulse,
            builtin,
            rate_change,
        } => (
            LogCategory::Events,
            format!(
                "t = {time:.9} s: {} impulse {impulse} N.s at piston.arm = {} m: theta1_dot changes by {rate_change:.6} rad/s",
                if builtin { "built-in charge fired:" } else { "actuator" },
                p.piston_arm
            ),
        ),
        Event::Released { time, theta1 } => (
            LogCategory::Events,
            format!(
                "t = {time:.9} s: latch released the outer wing at theta1 = {:.4} deg",
                theta1.to_degrees()
            ),
        ),
        Event::LockImpact {
            time,
            coordinate,
            impulse,
            speed,
            energy_loss,
            engaged,
        } => (
            LogCategory::Events,
            format!(
                "t = {time:.9} s: {} lock impact at {speed:.4} rad/s, angular impulse {:.6} N.m.s, energy lost {energy_loss:.6} J{}",
                if coordinate == 0 { "inner" } else { "outer" },
                impulse.abs(),
                if engaged { ", lock engaged" } else { ", rebound" }
            ),
        ),
        Event::StopImpact {
            time,
            coordinate,
            impulse,
        } => (
            LogCategory::Events,
            format!(
                "t = {time:.9} s: {} came to rest on its stop (angular impulse {:.6} N.m.s)",
                name(coordinate),
                impulse.abs()
            ),
        ),
        Event::LeftStop { time, coordinate } => (
            LogCategory::Events,
            format!("t = {time:.9} s: {} left its stop", name(coordinate)),
        ),
        Event::Deployed { time } => (
            LogCategory::Events,
            format!("t = {time:.9} s: both locks engaged: deployed"),
        ),
        Event::EnteredBody { time, clearance } => (
            LogCategory::Warning,
            format!(
                "t = {time:.9} s: a corner of the outer plate entered the body (clearance {clearance:.6} m)"
            ),
        ),
        Event::LeftBody { time } => (
            LogCategory::Warning,
            format!("t = {time:.9} s: the outer plate left the body"),
        ),
    }
}

impl Fmi2Model for FoldingWing {
    const MODEL_IDENTIFIER: &'static str = "FoldingWing";

    fn variables() -> &'static [Variable] {
        variables::variables()
    }

    fn units() -> &'static [Unit] {
        UNITS
    }

    fn instantiate(context: &InstantiateContext) -> Result<Self, ModelError> {
        let mut m = FoldingWing::new();
        m.resource_dir = context.resource_dir.clone();
        Ok(m)
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) {
        self.start_time = start_time;
        self.deployment = Deployment::new(self.params.clone(), start_time);
    }

    fn get_real(&mut self, r: u32) -> f64 {
        if let Some(v) = input_slot(&mut self.inputs, r) {
            return *v;
        }
        if let Some(v) = param_slot(&mut self.params, r) {
            return *v;
        }
        if r == vr::SCHEDULE_TOLERANCE {
            return self.schedule_tolerance;
        }
        if r == vr::DEPLOYMENT_TURN {
            return self.deployment_turn;
        }
        self.early_model();
        let s = &self.deployment.state;
        let p = &self.params;
        match r {
            vr::THETA1 => s.q.x,
            vr::PHI => s.q.y,
            vr::THETA2 => s.q.x - s.q.y,
            vr::THETA1_DOT => s.qd.x,
            vr::PHI_DOT => s.qd.y,
            vr::THETA2_DOT => s.qd.x - s.qd.y,
            vr::DEPLOY_TIME => s.deployed_at().unwrap_or(-1.0),
            vr::LOCK_INNER_IMPULSE => s.lock_impulse[0].abs(),
            vr::LOCK_OUTER_IMPULSE => s.lock_impulse[1].abs(),
            vr::LATCH_RELEASE_TIME_OUT => s.released_at.unwrap_or(-1.0),
            vr::ENERGY_KINETIC => self.deployment.kinetic_energy(),
            vr::ENERGY_SPRING => self.deployment.spring_energy(),
            vr::BODY_CLEARANCE => body_clearance(p, s.q.x, s.q.y),
            vr::MACH => self.inputs.speed / self.inputs.sound_speed,
            vr::FLUTTER_SPEED => self.flutter_speed(),
            vr::FLUTTER_MARGIN => 1.0 - self.inputs.speed / self.flutter_speed(),
            vr::MODE1 => self.modal_amplitude(0),
            vr::MODE2 => self.modal_amplitude(1),
            vr::MODE3 => self.modal_amplitude(2),
            vr::MODE4 => self.modal_amplitude(3),
            vr::INNER_CENTROID_X => centroids(&self.deployment)[0].x,
            vr::INNER_CENTROID_Y => centroids(&self.deployment)[0].y,
            vr::OUTER_CENTROID_X => centroids(&self.deployment)[1].x,
            vr::OUTER_CENTROID_Y => centroids(&self.deployment)[1].y,
            vr::ROOT_FORCE_X => self.loads().root_force.x,
            vr::ROOT_FORCE_Y => self.loads().root_force.y,
            vr::ROOT_FORCE_Z => self.loads().root_force.z + self.oop_outputs().root_force_z,
            vr::ROOT_MOMENT_X => self.loads().root_moment.x + self.oop_outputs().root_moment_x,
            vr::ROOT_MOMENT_Y => self.loads().root_moment.y + self.oop_outputs().root_moment_y,
            vr::ROOT_MOMENT_Z => self.loads().root_moment.z,
            vr::FOLD_PIN_MOMENT => self.loads().fold_pin_moment,
            vr::ALPHA1 => self.oop_outputs().alpha1,
            vr::ALPHA1_DOT => self.oop_outputs().alpha1_dot,
            vr::BETA1 => self.oop_outputs().beta1,
            vr::AERO_LIFT => self.oop_outputs().aero_lift,
            vr::TIP_DEFLECTION => self.oop_outputs().tip_deflection,
            vr::ROOT_TORSION_MOMENT => self.oop_outputs().torsion_moment,
            vr::ROOT_BENDING_MOMENT => self.oop_outputs().bending_moment,
            _ => f64::NAN,
        }
    }

    fn get_boolean(&mut self, r: u32) -> bool {
        let s = &self.deployment.state;
        match r {
            vr::AERO_ENABLED => self.params.aero_enabled,
            vr::AEROELASTIC_ENABLED => self.request != AeroelasticRequest::Off,
            // (Not yet with a model built early for the outputs.)
            vr::AEROELASTIC_ACTIVE => self.out_of_plane.is_some() && !self.early,
            vr::INNER_LOCKED => s.hold[0] == Hold::Lock,
            vr::OUTER_LOCKED => s.hold[1] == Hold::Lock,
            vr::DEPLOYED => s.deployed_at().is_some(),
            vr::LATCH_RELEASED => s.released_at.is_some(),
            _ => false,
        }
    }

    fn validate_real(&self, r: u32, value: f64, _phase: Phase) -> Result<(), ModelError> {
        if r == vr::IMPULSE && value < self.inputs.impulse {
            return Err(ModelError::new(format!(
                "impulse = {value} N.s is less than its previous value {} N.s: the cumulative impulse may not decrease (allowed [{}, 10000] N.s)",
                self.inputs.impulse, self.inputs.impulse
            )));
        }
        Ok(())
    }

    fn set_real(&mut self, r: u32, value: f64) {
        self.cached = None;
        if r == vr::SCHEDULE_TOLERANCE {
            self.schedule_tolerance = value;
            if let Some(oop) = &mut self.out_of_plane {
                let stiff = oop.stiff();
                oop.tolerance = value;
                if oop.stiff() != stiff {
                    // (As for aeroelastic.correction_order.)
                    oop.invalidate();
                }
            }
        } else if r == vr::DEPLOYMENT_TURN {
            // (The table's range, 0.005 to 10, is checked before.)
            self.deployment_turn = value;
        } else if let Some(v) = input_slot(&mut self.inputs, r) {
            *v = value;
        } else if let Some(v) = param_slot(&mut self.params, r) {
            *v = value;
            self.loads.0 = None;
            self.deployment = Deployment::new(self.params.clone(), self.start_time);
            self.drop_early_model();
        }
    }

    fn set_boolean(&mut self, r: u32, value: bool) {
        self.cached = None;
        self.loads.0 = None;
        self.drop_early_model();
        if r == vr::AEROELASTIC_ENABLED {
            self.request = if value {
                AeroelasticRequest::Required
            } else {
                AeroelasticRequest::Off
            };
        } else if r == vr::AERO_ENABLED {
            self.params.aero_enabled = value;
            self.deployment = Deployment::new(self.params.clone(), self.start_time);
        }
    }

    fn get_integer(&mut self, r: u32) -> i32 {
        match r {
            vr::AEROELASTIC_MODES => self.modes as i32,
            vr::AEROELASTIC_FOLDED_MODES => self.folded_modes as i32,
            vr::AEROELASTIC_LAG_MODES => self.lag_modes as i32,
            vr::DEPLOYMENT_STEP => i32::from(self.deployment_step),
            vr::CORRECTION_ORDER => i32::from(self.correction_order),
            _ => 0,
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) {
        self.cached = None;
        if r == vr::AEROELASTIC_MODES {
            // (The table's range, 0 to MAX_MODES, is checked before.)
            self.modes = value.max(0) as u32;
            self.drop_early_model();
        } else if r == vr::AEROELASTIC_FOLDED_MODES {
            self.folded_modes = value.max(0) as u32;
            self.drop_early_model();
        } else if r == vr::AEROELASTIC_LAG_MODES {
            self.lag_modes = value.max(0) as u32;
            self.drop_early_model();
        } else if r == vr::DEPLOYMENT_STEP {
            // (The table's range, 0 to 2, is checked before.)
            self.deployment_step = value.clamp(0, 3) as u8;
        } else if r == vr::CORRECTION_ORDER {
            // (The table's range, 0 to 6, is checked before.)
            let order = value.clamp(0, 6) as u8;
            if let Some(oop) = self
                .out_of_plane
                .as_mut()
                .filter(|_| order != self.correction_order)
            {
                // (The next step discretizes at the new order, as a state
                // restored with it would.)
                oop.order = order;
                oop.invalidate();
            }
            self.correction_order = order;
        }
    }

    fn exit_initialization(&mut self, logger: &mut dyn Logger) -> Result<(), ModelError> {
        FoldingWing::check_parameters(&self.params)?;
        self.loads.0 = None;
        self.deployment = Deployment::new(self.params.clone(), self.start_time);
        // An impulse set during initialization is applied at the first step.
        self.applied_impulse = 0.0;
        let mut oop = self.build_out_of_plane(logger)?;
        if let Some(oop) = &mut oop {
            self.tune(oop);
        }
        self.out_of_plane = oop;
        self.transonic = false;
        self.cached = None;
        (self.early, self.early_tried) = (false, true);
        Ok(())
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        logger: &mut dyn Logger,
    ) -> Result<StepOutcome, ModelError> {
        // Stepping changes the deployment's state only (not its parameters).
        let saved = (self.deployment.state.clone(), self.applied_impulse);
        self.cached = None;
        let before = (self.deployment.state.q, self.deployment.state.qd);
        let mut events = Vec::new();
        self.deployment.state.time = current_time;
        let new_impulse = self.inputs.impulse - self.applied_impulse;
        if new_impulse > 0.0 {
            self.deployment
                .apply_impulse(new_impulse, false, &mut events);
            self.applied_impulse = self.inputs.impulse;
        }
        let env = self.inputs.environment();
        // The start of the step, for the configuration inside it, where it
        // may move (not with both locks engaged: nothing is cloned then).
        let start = (self.out_of_plane.is_some()
            && self.deployment_step != 0
            && self.deployment.state.hold != [Hold::Lock, Hold::Lock])
        .then(|| self.deployment.state.clone());
        if let Err(why) = self
            .deployment
            .advance(current_time + step_size, &env, &mut events)
        {
            (self.deployment.state, self.applied_impulse) = saved;
            return Err(ModelError::new(format!(
                "doStep from t = {current_time} s by {step_size} s failed: {why}; the state is that at t = {current_time} s"
            )));
        }
        // The schedule of the step: the inputs of the communication point
        // and the configuration at the middle of the step (the mean of its
        // ends; exact once the wing is locked).
        let s = &self.deployment.state;
        let mid = |a: f64, b: f64| 0.5 * (a + b);
        let schedule = Schedule {
            theta1: mid(before.0.x, s.q.x),
            phi: mid(before.0.y, s.q.y),
            ..self.schedule_now()
        };
        let forcing = self.forcing(mid(before.1.x, s.qd.x), mid(before.1.y, s.qd.y));
        let at_rest = before.0 == s.q;
        let start = start.filter(|_| !at_rest);
        // `aeroelastic.deployment_step` 1 and 3 step a moving configuration
        // in pieces between the kinks of its schedule inside the step (events,
        // grid lines: [`Self::moving_pieces`]); 2 takes it at the step's two
        // Gauss points, from the deployment itself advanced there again from
        // the step's start (the same DOPRI5 core and events).
        // (Should the deployment advanced again fail inside the step, the
        // step is one piece, its middle the mean of its ends.)
        let pieces = match (&start, self.deployment_step) {
            (Some(st), 1 | 3) => self
                .moving_pieces(st, current_time, step_size, &env, &events)
                .or_else(|| {
                    Some(vec![self.piece(
                        step_size,
                        st,
                        &self.deployment.state,
                        None,
                    )])
                }),
            _ => None,
        };
        let gauss = if let (Some(start), 2) = (start, self.deployment_step) {
            let mut inner = self.replay(&start);
            let mut scratch = Vec::new();
            let mut at = |c: f64| -> Option<(Schedule, Forcing)> {
                inner
                    .advance(current_time + c * step_size, &env, &mut scratch)
                    .ok()?;
                Some(self.configuration(&inner.state))
            };
            let c = 3f64.sqrt() / 6.0;
            at(0.5 - c).zip(at(0.5 + c))
        } else {
            None
        };
        // (Stepped in place: the instance's out-of-plane part is large.)
        if let Some(oop) = &mut self.out_of_plane {
            // A wing at rest over the step (on its locks, say) is in its
            // configuration exactly: matrices computed on the way there,
            // within the schedule tolerance, would otherwise serve it for
            // good (issue 7: the deployed wing kept those of short of the
            // locks).
            if at_rest {
                if let (Some(key), _) = oop.cache_keys() {
                    if (key.schedule.theta1, key.schedule.phi) != (schedule.theta1, schedule.phi) {
                        oop.invalidate();
                    }
                }
            }
            let mid = (&schedule, &forcing);
            let stepped = match (&pieces, &gauss, self.deployment_step) {
                (Some(pieces), _, order) => {
                    // (A piece that fails leaves the state of the step's
                    // start, as one step would: kept where there are several.)
                    let saved = (pieces.len() > 1).then(|| oop.x());
                    let mut result = Ok(());
                    for p in pieces {
                        let (start, end) = ((&p.start.0, &p.start.1), (&p.end.0, &p.end.1));
                        let mid = (&p.mid.0, &p.mid.1);
                        result = if order == 3 {
                            let middle = (&p.middle.0, &p.middle.1);
                            oop.advance_end_quadratic(p.h, start, end, mid, middle)
                        } else {
                            oop.advance_end(p.h, start, end, mid)
                        };
                        if result.is_err() {
                            break;
                        }
                    }
                    if let (Err(_), Some(x)) = (&result, saved) {
                        oop.invalidate();
                        *oop.stored_state_mut() = x;
                    }
                    result
                }
                (None, Some(((s1, f1), (s2, f2))), 2) => {
                    oop.advance_moving(step_size, [(s1, f1), (s2, f2)], mid)
                }
                _ => oop.advance(step_size, &schedule, &forcing),
            };
            if let Err(why) = stepped {
                (self.deployment.state, self.applied_impulse) = saved;
                return Err(ModelError::new(format!(
                    "doStep from t = {current_time} s by {step_size} s failed in the out-of-plane model: {why}; the state is that at t = {current_time} s"
                )));
            }
            let mach = schedule.mach();
            let inside = mach > TRANSONIC_BAND.0 && mach < TRANSONIC_BAND.1;
            if inside && !self.transonic {
                logger.log(
                    LogCategory::Warning,
                    &format!(
                        "t = {current_time:.9} s: Mach {mach:.3} lies in the transonic band {} < M < {}: the aerodynamics there interpolate between the doublet lattice and piston theory (an engineering approximation)",
                        TRANSONIC_BAND.0, TRANSONIC_BAND.1
                    ),
                );
            }
            self.transonic = inside;
        }
        self.log_events(&events, logger);
        Ok(StepOutcome::Completed)
    }

    fn time(&self) -> f64 {
        self.deployment.state.time
    }

    fn serialize(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(512);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        let mut params = self.params.clone();
        for &r in PARAM_VRS.iter() {
            let v = *param_slot(&mut params, r).expect("PARAM_VRS are parameters");
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(self.params.aero_enabled as u8);
        for v in self.inputs.values() {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.applied_impulse.to_le_bytes());
        out.extend_from_slice(&self.start_time.to_le_bytes());
        self.deployment.state_to_bytes(&mut out);
        for &r in OOP_PARAM_VRS.iter() {
            let v = *param_slot(&mut params, r).expect("OOP_PARAM_VRS are parameters");
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(match self.request {
            AeroelasticRequest::IfAvailable => 0,
            AeroelasticRequest::Required => 1,
            AeroelasticRequest::Off => 2,
        });
        out.push(self.transonic as u8);
        out.extend_from_slice(&self.schedule_tolerance.to_le_bytes());
        out.extend_from_slice(&self.modes.to_le_bytes());
        out.extend_from_slice(&self.folded_modes.to_le_bytes());
        out.extend_from_slice(&self.lag_modes.to_le_bytes());
        out.push(self.deployment_step);
        out.push(self.correction_order);
        out.extend_from_slice(&self.deployment_turn.to_le_bytes());
        // (A model built early for the outputs is no state: at rest, and
        // built again from the parameters when they are read.)
        match self.out_of_plane.as_ref().filter(|_| !self.early) {
            None => out.push(0),
            Some(oop) => {
                out.push(1);
                // The state as stored (modal coordinates when the cached
                // step is modal: restore_caches below reinterprets them).
                let x = oop.stored_state();
                out.extend_from_slice(&(x.len() as u32).to_le_bytes());
                for v in x.iter() {
                    out.extend_from_slice(&v.to_le_bytes());
                }
                // Where the caches were computed (a continuation with a
                // schedule tolerance is bit-exact only with the same ones).
                let (step, maps) = oop.cache_keys();
                let put_schedule = |out: &mut Vec<u8>, s: &Schedule| {
                    for v in [s.theta1, s.phi, s.speed, s.density, s.sound_speed] {
                        out.extend_from_slice(&v.to_le_bytes());
                    }
                };
                match step {
                    None => out.push(0),
                    Some(key) => {
                        out.push(1);
                        put_schedule(&mut out, &key.schedule);
                        out.extend_from_slice(&key.h.to_le_bytes());
                        out.extend_from_slice(&key.repeats.to_le_bytes());
                        // (How long the current schedule has been held,
                        // corrected: where the step settles on it.)
                        match key.held {
                            None => out.push(0),
                            Some((s, k)) => {
                                out.push(1);
                                put_schedule(&mut out, &s);
                                out.extend_from_slice(&k.to_le_bytes());
                            }
                        }
                    }
                }
                match maps {
                    None => out.push(0),
                    Some(s) => {
                        out.push(1);
                        put_schedule(&mut out, &s);
                    }
                }
            }
        }
        out
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let bad = |why: &str| {
            ModelError::new(format!(
                "the FoldingWing state buffer is not valid ({why}); the instance is unchanged"
            ))
        };
        let mut r = Reader(bytes);
        if r.take::<4>()
            .ok_or_else(|| bad("shorter than its header"))?
            != *STATE_MAGIC
        {
            return Err(bad("not a FoldingWing state"));
        }
        let version = u16::from_le_bytes(r.take::<2>().ok_or_else(|| bad("truncated"))?);
        if version != STATE_VERSION {
            return Err(bad("written by another version of the state format"));
        }
        let mut restored = FoldingWing::new();
        for &vr in PARAM_VRS.iter() {
            *param_slot(&mut restored.params, vr).expect("PARAM_VRS are parameters") =
                r.f64().ok_or_else(|| bad("truncated"))?;
        }
        restored.params.aero_enabled = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [0] => false,
            [1] => true,
            _ => return Err(bad("corrupted")),
        };
        let mut inputs = [0.0; 12];
        for v in inputs.iter_mut() {
            *v = r.f64().ok_or_else(|| bad("truncated"))?;
        }
        restored.inputs = Inputs::from_values(inputs);
        restored.applied_impulse = r.f64().ok_or_else(|| bad("truncated"))?;
        restored.start_time = r.f64().ok_or_else(|| bad("truncated"))?;
        let state =
            Deployment::state_from_bytes(&mut r.0).ok_or_else(|| bad("truncated or corrupted"))?;
        for &vr in OOP_PARAM_VRS.iter() {
            *param_slot(&mut restored.params, vr).expect("OOP_PARAM_VRS are parameters") =
                r.f64().ok_or_else(|| bad("truncated"))?;
        }
        restored.request = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [0] => AeroelasticRequest::IfAvailable,
            [1] => AeroelasticRequest::Required,
            [2] => AeroelasticRequest::Off,
            _ => return Err(bad("corrupted")),
        };
        restored.transonic = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [0] => false,
            [1] => true,
            _ => return Err(bad("corrupted")),
        };
        restored.schedule_tolerance = r.f64().ok_or_else(|| bad("truncated"))?;
        if !(0.0..=0.1).contains(&restored.schedule_tolerance) {
            return Err(bad("values out of range"));
        }
        restored.modes = u32::from_le_bytes(r.take::<4>().ok_or_else(|| bad("truncated"))?);
        restored.folded_modes = u32::from_le_bytes(r.take::<4>().ok_or_else(|| bad("truncated"))?);
        restored.lag_modes = u32::from_le_bytes(r.take::<4>().ok_or_else(|| bad("truncated"))?);
        restored.deployment_step = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [o @ 0..=3] => o,
            _ => return Err(bad("values out of range")),
        };
        restored.correction_order = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [o @ 0..=6] => o,
            _ => return Err(bad("values out of range")),
        };
        restored.deployment_turn = r.f64().ok_or_else(|| bad("truncated"))?;
        if !(0.005..=10.0).contains(&restored.deployment_turn) {
            return Err(bad("values out of range"));
        }
        if restored.modes > variables::MAX_MODES as u32
            || restored.folded_modes > variables::MAX_MODES as u32
            || restored.lag_modes > variables::MAX_MODES as u32
        {
            return Err(bad("values out of range"));
        }
        restored.resource_dir = self.resource_dir.clone();
        restored.given = self.given.clone();
        restored.out_of_plane = match r.take::<1>().ok_or_else(|| bad("truncated"))? {
            [0] => None,
            [1] => {
                let count = u32::from_le_bytes(r.take::<4>().ok_or_else(|| bad("truncated"))?);
                let Some(mine) = &self.out_of_plane else {
                    return Err(bad(
                        "it holds out-of-plane states but this instance runs without the aeroelastic model",
                    ));
                };
                let lags = normalized_lags(restored.lag_modes(), mine.model.coordinates());
                if mine.model.reduction() != restored.reduction()
                    || mine.model.lag_coordinates() != lags
                {
                    let (m, f) = restored.reduction();
                    let (mm, mf) = mine.model.reduction();
                    let (l, ml) = (restored.lag_modes(), mine.model.lag_coordinates());
                    return Err(bad(&format!(
                        "its out-of-plane states are those of aeroelastic.modes = {m} (aeroelastic.folded_modes = {f}, aeroelastic.lag_modes = {l}), this instance runs with aeroelastic.modes = {mm} (aeroelastic.folded_modes = {mf}, aeroelastic.lag_modes = {ml})"
                    )));
                }
                if count as usize != mine.stored_state().len()
                    || shaping(&mine.model.structure.params) != shaping(&restored.params)
                {
                    return Err(bad(
                        "its out-of-plane states belong to another aerodynamic database or structure",
                    ));
                }
                let mut oop = OutOfPlane::new(mine.model.clone());
                restored.tune(&mut oop);
                for v in oop.stored_state_mut().iter_mut() {
                    *v = r.f64().ok_or_else(|| bad("truncated"))?;
                    if !v.is_finite() {
                        return Err(bad("non-finite out-of-plane state"));
                    }
                }
                let schedule = |r: &mut Reader| -> Result<Option<Schedule>, ModelError> {
                    match r.take::<1>().ok_or_else(|| bad("truncated"))? {
                        [0] => Ok(None),
                        [1] => {
                            let mut v = [0.0; 5];
                            for x in v.iter_mut() {
                                *x = r.f64().ok_or_else(|| bad("truncated"))?;
                            }
                            let s = Schedule {
                                theta1: v[0],
                                phi: v[1],
                                speed: v[2],
                                density: v[3],
                                sound_speed: v[4],
                            };
                            let sane = v.iter().all(|x| x.is_finite())
                                && (0.0..=3000.0).contains(&s.speed)
                                && (0.0..=10.0).contains(&s.density)
                                && (1.0..=2000.0).contains(&s.sound_speed);
                            if sane {
                                Ok(Some(s))
                            } else {
                                Err(bad("corrupted out-of-plane schedule"))
                            }
                        }
                        _ => Err(bad("corrupted")),
                    }
                };
                let step = match schedule(&mut r)? {
                    Some(s) => {
                        let h = r.f64().ok_or_else(|| bad("truncated"))?;
                        if !(h > 0.0 && h.is_finite()) {
                            return Err(bad("corrupted out-of-plane step"));
                        }
                        let repeats =
                            u32::from_le_bytes(r.take::<4>().ok_or_else(|| bad("truncated"))?);
                        let held = match schedule(&mut r)? {
                            Some(at) => {
                                let k = u32::from_le_bytes(
                                    r.take::<4>().ok_or_else(|| bad("truncated"))?,
                                );
                                if !(1..=HELD_AFTER).contains(&k) {
                                    return Err(bad("corrupted out-of-plane hold count"));
                                }
                                Some((at, k))
                            }
                            None => None,
                        };
                        Some(StepKey {
                            schedule: s,
                            h,
                            repeats,
                            held,
                        })
                    }
                    None => None,
                };
                let maps = schedule(&mut r)?;
                oop.restore_caches(step, maps)
                    .map_err(|e| bad(&format!("its out-of-plane schedule is unusable: {e}")))?;
                Some(oop)
            }
            _ => return Err(bad("corrupted")),
        };
        if !r.0.is_empty() {
            return Err(bad("trailing bytes"));
        }
        let in_range = Self::variables().iter().all(|v| {
            let r = v.value_reference;
            let value = param_slot(&mut restored.params.clone(), r)
                .copied()
                .or_else(|| input_slot(&mut restored.inputs.clone(), r).copied());
            value.is_none_or(|x| v.in_range(x))
        });
        // What is applied of the cumulative impulse lies between 0 and it.
        let finite = (0.0..=restored.inputs.impulse).contains(&restored.applied_impulse)
            && restored.start_time.is_finite();
        if !in_range || !finite {
            return Err(bad("values out of range"));
        }
        // The angles between their stops and locks (to rounding), as a
        // simulation leaves them.
        let slack = 1e-9;
        let p = &restored.params;
        let angles_possible = (-slack..=p.lock_theta1 + slack).contains(&state.q.x)
            && (-slack..=p.lock_phi + slack).contains(&state.q.y);
        if !angles_possible {
            return Err(bad("angles outside their stops and locks"));
        }
        // (Parameters inconsistent across ranges are legal before
        // initialization, where such a state may be taken:
        // fmi2ExitInitializationMode checks them.)
        restored.deployment = Deployment {
            params: restored.params.clone(),
            state,
            tolerance: self.deployment.tolerance,
        };
        // Every output finite (rates so large that an energy overflows, say,
        // cannot come from a simulation).
        let outputs_finite = Self::variables()
            .iter()
            .filter(|v| {
                v.causality == crate::fmi::Causality::Output
                    && v.value_type == crate::fmi::ValueType::Real
            })
            .all(|v| restored.get_real(v.value_reference).is_finite());
        if !outputs_finite {
            return Err(bad("non-finite outputs"));
        }
        *self = restored;
        Ok(())
    }
}

/// Reads little-endian values off the front of a byte slice.
struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Option<[u8; N]> {
        let (head, rest) = self.0.split_first_chunk::<N>()?;
        self.0 = rest;
        Some(*head)
    }
    fn f64(&mut self) -> Option<f64> {
        self.take::<8>().map(f64::from_le_bytes)
    }
}

/// The Real parameters in their serialization order.
const PARAM_VRS: [u32; 19] = [
    vr::INNER_SPAN,
    vr::INNER_CHORD,
    vr::OUTER_SPAN,
    vr::OUTER_CHORD,
    vr::THICKNESS,
    vr::DENSITY,
    vr::SPRING_K,
    vr::SPRING_ETA,
    vr::SPRING_FREE_ANGLE,
    vr::LOCK_THETA1,
    vr::LOCK_PHI,
    vr::LOCK_RESTITUTION,
    vr::LATCH_RELEASE_THETA1,
    vr::LATCH_RELEASE_TIME,
    vr::PISTON_ARM,
    vr::ACTUATOR_IMPULSE,
    vr::ACTUATOR_FIRE_TIME,
    vr::AERO_EDGE_CD,
    vr::AERO_SKIN_CF,
];

/// The out-of-plane parameters (state format 2), written after the
/// deployment state.
const OOP_PARAM_VRS: [u32; 8] = [
    vr::YOUNGS_MODULUS,
    vr::POISSON_RATIO,
    vr::TORSION_K,
    vr::FLAP_K,
    vr::FLAP_ETA,
    vr::FOLD_PIN_K,
    vr::PIN_FOOTPRINT,
    vr::DAMPING,
];
