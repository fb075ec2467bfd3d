//! The FoldingWing variable table: the single source of truth for value
//! references, names, units, start values, ranges and descriptions
//! (INTERFACE.md). The FMI layer, modelDescription.xml and the generated
//! documentation all read it.

use crate::fmi::variable::{Causality, Dependencies, Unit, ValueType, Variability, Variable};
use crate::model::params::{Params, PAPER_TABLE1};

const INF: f64 = f64::INFINITY;
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Units with their SI base-unit exponents.
pub const UNITS: &[Unit] = &[
    Unit::new("rad", 0, 0, 0, 1, Some(("deg", DEG))),
    Unit::new("rad/s", 0, 0, -1, 1, Some(("deg/s", DEG))),
    Unit::new("m", 0, 1, 0, 0, None),
    Unit::new("m/s", 0, 1, -1, 0, None),
    Unit::new("m/s2", 0, 1, -2, 0, None),
    Unit::new("kg/m3", 1, -3, 0, 0, None),
    Unit::new("N", 1, 1, -2, 0, None),
    Unit::new("N.m", 1, 2, -2, 0, None),
    Unit::new("N.s", 1, 1, -1, 0, None),
    Unit::new("N.m.s", 1, 2, -1, 0, None),
    Unit::new("N.m/rad", 1, 2, -2, -1, None),
    Unit::new("1/rad2", 0, 0, 0, -2, None),
    Unit::new("s", 0, 0, 1, 0, None),
    Unit::new("Pa", 1, -1, -2, 0, None),
    Unit::new("J", 1, 2, -2, 0, None),
    Unit::new("1", 0, 0, 0, 0, None),
];

/// Value references, by name. Inputs 0.., parameters 100.., outputs 200..
pub mod vr {
    pub const V: u32 = 0;
    pub const RHO: u32 = 1;
    pub const IMPULSE: u32 = 2;
    pub const PISTON_FORCE: u32 = 3;
    pub const ALPHA: u32 = 4;
    pub const SOUND_SPEED: u32 = 5;
    pub const BODY_ACCEL_X: u32 = 6;
    pub const BODY_ACCEL_Y: u32 = 7;
    pub const BODY_ACCEL_Z: u32 = 8;
    pub const BODY_OMEGA_X: u32 = 9;
    pub const BODY_OMEGA_Y: u32 = 10;
    pub const BODY_OMEGA_Z: u32 = 11;

    pub const INNER_SPAN: u32 = 100;
    pub const INNER_CHORD: u32 = 101;
    pub const OUTER_SPAN: u32 = 102;
    pub const OUTER_CHORD: u32 = 103;
    pub const THICKNESS: u32 = 104;
    pub const DENSITY: u32 = 105;
    pub const SPRING_K: u32 = 106;
    pub const SPRING_ETA: u32 = 107;
    pub const SPRING_FREE_ANGLE: u32 = 108;
    pub const LOCK_THETA1: u32 = 109;
    pub const LOCK_PHI: u32 = 110;
    pub const LOCK_RESTITUTION: u32 = 111;
    pub const LATCH_RELEASE_THETA1: u32 = 112;
    pub const LATCH_RELEASE_TIME: u32 = 113;
    pub const PISTON_ARM: u32 = 114;
    pub const ACTUATOR_IMPULSE: u32 = 115;
    pub const ACTUATOR_FIRE_TIME: u32 = 116;
    pub const AERO_ENABLED: u32 = 117;
    pub const AERO_EDGE_CD: u32 = 118;
    pub const AERO_SKIN_CF: u32 = 119;
    pub const YOUNGS_MODULUS: u32 = 120;
    pub const POISSON_RATIO: u32 = 121;
    pub const TORSION_K: u32 = 122;
    pub const FLAP_K: u32 = 123;
    pub const FLAP_ETA: u32 = 124;
    pub const FOLD_PIN_K: u32 = 125;
    pub const PIN_FOOTPRINT: u32 = 126;
    pub const DAMPING: u32 = 127;
    pub const AEROELASTIC_ENABLED: u32 = 128;
    pub const SCHEDULE_TOLERANCE: u32 = 129;
    pub const AEROELASTIC_MODES: u32 = 130;
    pub const AEROELASTIC_FOLDED_MODES: u32 = 131;
    pub const DEPLOYMENT_STEP: u32 = 132;
    pub const CORRECTION_ORDER: u32 = 133;
    pub const AEROELASTIC_LAG_MODES: u32 = 134;
    pub const DEPLOYMENT_TURN: u32 = 135;

    pub const THETA1: u32 = 200;
    pub const THETA2: u32 = 201;
    pub const PHI: u32 = 202;
    pub const THETA1_DOT: u32 = 203;
    pub const THETA2_DOT: u32 = 204;
    pub const PHI_DOT: u32 = 205;
    pub const INNER_LOCKED: u32 = 206;
    pub const OUTER_LOCKED: u32 = 207;
    pub const DEPLOYED: u32 = 208;
    pub const DEPLOY_TIME: u32 = 209;
    pub const ROOT_FORCE_X: u32 = 210;
    pub const ROOT_FORCE_Y: u32 = 211;
    pub const ROOT_FORCE_Z: u32 = 212;
    pub const ROOT_MOMENT_X: u32 = 213;
    pub const ROOT_MOMENT_Y: u32 = 214;
    pub const ROOT_MOMENT_Z: u32 = 215;
    pub const FOLD_PIN_MOMENT: u32 = 216;
    pub const LOCK_INNER_IMPULSE: u32 = 217;
    pub const LOCK_OUTER_IMPULSE: u32 = 218;
    pub const LATCH_RELEASED: u32 = 219;
    pub const LATCH_RELEASE_TIME_OUT: u32 = 220;
    pub const INNER_CENTROID_X: u32 = 221;
    pub const INNER_CENTROID_Y: u32 = 222;
    pub const OUTER_CENTROID_X: u32 = 223;
    pub const OUTER_CENTROID_Y: u32 = 224;
    pub const ENERGY_KINETIC: u32 = 225;
    pub const ENERGY_SPRING: u32 = 226;
    pub const BODY_CLEARANCE: u32 = 227;
    pub const ALPHA1: u32 = 228;
    pub const ALPHA1_DOT: u32 = 229;
    pub const BETA1: u32 = 230;
    pub const AERO_LIFT: u32 = 231;
    pub const TIP_DEFLECTION: u32 = 232;
    pub const ROOT_TORSION_MOMENT: u32 = 233;
    pub const ROOT_BENDING_MOMENT: u32 = 234;
    pub const FLUTTER_SPEED: u32 = 235;
    pub const FLUTTER_MARGIN: u32 = 236;
    pub const MACH: u32 = 237;
    pub const MODE1: u32 = 238;
    pub const MODE2: u32 = 239;
    pub const MODE3: u32 = 240;
    pub const MODE4: u32 = 241;
    pub const AEROELASTIC_ACTIVE: u32 = 242;
}

/// The fold spring's energy in the stowed state (phi = 0), J.
const STOWED_SPRING_ENERGY: f64 = {
    let d = PAPER_TABLE1.spring_free_angle;
    0.5 * PAPER_TABLE1.spring_k * (1.0 + PAPER_TABLE1.spring_eta * d * d) * d * d
};

/// Start value of `aeroelastic.schedule_tolerance`: within it the step
/// is corrected to the current schedule (docs/timedomain.md), so that 0.03
/// is both faster and some 1000 times more accurate than 0.01 was with the
/// matrices frozen (V and rho changing every step: 2e-5 against 2.6e-2).
pub const SCHEDULE_TOLERANCE: f64 = 0.03;

/// Start value of `aeroelastic.deployment_step`, the out-of-plane step
/// while the configuration moves within it (docs/timedomain.md, Step): 0
/// the matrices frozen at the middle configuration, 1 exponential time
/// differencing about the end configuration with the moving terms linear
/// over the step, 3 (the default) the same with them quadratic (through
/// the middle of the step), 2 the fourth-order commutator-free Magnus
/// step. 1 and 3 leave the stiff modes in equilibrium with the end's
/// matrices, where the outputs are read (root loads some 20 times closer
/// at 1 ms than 0); 3 is the closest at 1 ms on every output measured.
/// 1 and 3 integrate a step in pieces (`DEPLOYMENT_TURN`).
pub const DEPLOYMENT_STEP: i32 = 3;

/// Start value of `aeroelastic.deployment_turn`, rad: the largest turn of
/// theta1 or phi over one piece of a moving step (`deployment_step` 1 and
/// 3 integrate a step in pieces, split at the schedule's kinks and then
/// evenly where the wing turns further; docs/timedomain.md, "Moving
/// configuration"). On the shipped database at m = 10, lag_modes 4, 1 ms
/// steps (bench_fmu, against the same model at 0.1 ms): split at the kinks
/// alone 1.7e-3 on alpha1 and 8.6e-5 to 3.2e-4 on the others (one piece
/// per step, before: 3.8e-2 and 3.4e-4 to 5.1e-3); 0.025 2.3e-5 and
/// 2.4e-6 to 9.0e-6 for about twice the CPU time; 0.0125 3.3e-6 and
/// 1.3e-7 to 2.1e-6 for about three times.
pub const DEPLOYMENT_TURN: f64 = 0.025;

/// Start value of `aeroelastic.correction_order`, how a step served within
/// the schedule tolerance is corrected to the current schedule
/// (`OutOfPlane::order`, docs/timedomain.md "The cubic iterated"): 6, the
/// state cubic over the step with the stiff pairs' free motion
/// exponentiated at the current schedule (order 5), the cubic passed a
/// second time through its corrected end point (after the deployment, V
/// and rho every step, at the default tolerance every output within 1e-6
/// of the exact schedule where order 5 left alpha1 at 2.3e-6). The
/// library's `OutOfPlane::new` keeps 4.
pub const CORRECTION_ORDER: i32 = crate::timedomain::outofplane::ITERATED as i32;

/// Largest `aeroelastic.modes`: the structure's coordinates (31 with the
/// default structural options).
pub const MAX_MODES: i32 = 31;

/// The inputs that change the loads at once (direct feedthrough).
const LOAD_INPUTS: &[&str] = &[
    "V",
    "rho",
    "piston_force",
    "body.accel_x",
    "body.accel_y",
    "body.accel_z",
    "body.omega_x",
    "body.omega_y",
    "body.omega_z",
];

const fn boolean(
    name: &'static str,
    value_reference: u32,
    causality: Causality,
    variability: Variability,
    start: bool,
    description: &'static str,
) -> Variable {
    let mut v = Variable::real(
        name,
        value_reference,
        causality,
        variability,
        if start { 1.0 } else { 0.0 },
        "",
        0.0,
        1.0,
        description,
    );
    v.value_type = ValueType::Boolean;
    v
}

const fn input(
    name: &'static str,
    value_reference: u32,
    start: f64,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &'static str,
) -> Variable {
    Variable::real(
        name,
        value_reference,
        Causality::Input,
        Variability::Continuous,
        start,
        unit,
        min,
        max,
        description,
    )
}

const fn parameter(
    name: &'static str,
    value_reference: u32,
    start: f64,
    unit: &'static str,
    min: f64,
    max: f64,
    description: &'static str,
) -> Variable {
    Variable::real(
        name,
        value_reference,
        Causality::Parameter,
        Variability::Fixed,
        start,
        unit,
        min,
        max,
        description,
    )
}

const fn output(
    name: &'static str,
    value_reference: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable::real(
        name,
        value_reference,
        Causality::Output,
        Variability::Continuous,
        start,
        unit,
        -INF,
        INF,
        description,
    )
}

const fn load_output(
    name: &'static str,
    value_reference: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    let mut v = output(name, value_reference, 0.0, unit, description);
    v.dependencies = Dependencies::Inputs(LOAD_INPUTS);
    v
}

const fn integer_parameter(
    name: &'static str,
    value_reference: u32,
    start: i32,
    min: i32,
    max: i32,
    description: &'static str,
) -> Variable {
    let mut v = Variable::real(
        name,
        value_reference,
        Causality::Parameter,
        Variability::Fixed,
        start as f64,
        "",
        min as f64,
        max as f64,
        description,
    );
    v.value_type = ValueType::Integer;
    v
}

/// The table. Start values of parameters are those of
/// [`Params::paper_table1`].
pub fn variables() -> &'static [Variable] {
    &VARIABLES
}

/// The default parameters the table's start values stand for.
pub fn default_params() -> Params {
    Params::paper_table1()
}

static VARIABLES: [Variable; 91] = {
    use Causality::*;
    use Variability::*;
    const D: Params = PAPER_TABLE1;
    [
        // ---- inputs --------------------------------------------------------
        input("V", vr::V, 0.0, "m/s", 0.0, 3000.0,
            "flight speed (free-stream speed seen by the wing; the free stream is (-V, 0, 0) in frame B)"),
        input("rho", vr::RHO, 1.224, "kg/m3", 0.0, crate::timedomain::database::DENSITY_MAX, "air density"),
        {
            let mut v = input("impulse", vr::IMPULSE, 0.0, "N.s", 0.0, 1e4,
                "cumulative impulse delivered by the actuator piston; each increase is applied as one impulse at piston.arm at the communication point where it is seen; it may not decrease");
            v.variability = Discrete;
            v
        },
        input("piston_force", vr::PISTON_FORCE, 0.0, "N", 0.0, 1e6,
            "piston force on the inner wing at piston.arm (a time-resolved actuator instead of an impulse), held over the step"),
        input("alpha", vr::ALPHA, 0.0, "rad", -0.5 * std::f64::consts::PI, 0.5 * std::f64::consts::PI,
            "incidence of the free stream on the wing plane (drives the out-of-plane aerodynamics; the in-plane edge loads of the deployment use V cos(alpha))"),
        input("sound_speed", vr::SOUND_SPEED, 340.29, "m/s", 1.0, 2000.0,
            "speed of sound, for M = V / sound_speed"),
        input("body.accel_x", vr::BODY_ACCEL_X, 0.0, "m/s2", -1e5, 1e5,
            "specific force of O1 in frame B (acceleration minus gravity, what an accelerometer at O1 reads): a boost of n g along the nose is +n*9.81"),
        input("body.accel_y", vr::BODY_ACCEL_Y, 0.0, "m/s2", -1e5, 1e5,
            "specific force of O1 in frame B, y component (outboard)"),
        input("body.accel_z", vr::BODY_ACCEL_Z, 0.0, "m/s2", -1e5, 1e5,
            "specific force of O1 in frame B, z component (along the root pin)"),
        input("body.omega_x", vr::BODY_OMEGA_X, 0.0, "rad/s", -1e3, 1e3,
            "angular rate of the missile in frame B, x component (roll)"),
        input("body.omega_y", vr::BODY_OMEGA_Y, 0.0, "rad/s", -1e3, 1e3,
            "angular rate of the missile in frame B, y component"),
        input("body.omega_z", vr::BODY_OMEGA_Z, 0.0, "rad/s", -1e3, 1e3,
            "angular rate of the missile in frame B, z component"),
        // ---- parameters ----------------------------------------------------
        parameter("inner.span", vr::INNER_SPAN, D.inner_span, "m", 1e-3, 10.0, "inner plate span l1"),
        parameter("inner.chord", vr::INNER_CHORD, D.inner_chord, "m", 1e-3, 10.0, "inner plate chord c1"),
        parameter("outer.span", vr::OUTER_SPAN, D.outer_span, "m", 1e-3, 10.0, "outer plate span l2"),
        parameter("outer.chord", vr::OUTER_CHORD, D.outer_chord, "m", 1e-3, 10.0, "outer plate chord c2"),
        parameter("thickness", vr::THICKNESS, D.thickness, "m", 1e-5, 0.1, "plate thickness t"),
        parameter("density", vr::DENSITY, D.density, "kg/m3", 1.0, 30000.0, "plate material density"),
        parameter("spring.k", vr::SPRING_K, D.spring_k, "N.m/rad", 0.0, 1e6,
            "fold spring stiffness k2 (the paper's 30 read as N.mm/rad, Adams units)"),
        parameter("spring.eta", vr::SPRING_ETA, D.spring_eta, "1/rad2", 0.0, 1e3,
            "fold spring cubic hardening eta2: torque k2 (d + 2 eta2 d^3), d = spring.free_angle - phi"),
        parameter("spring.free_angle", vr::SPRING_FREE_ANGLE, D.spring_free_angle, "rad", 0.0, 1000.0,
            "fold angle at which the spring is relaxed (above lock.phi: preload when open)"),
        parameter("lock.theta1", vr::LOCK_THETA1, D.lock_theta1, "rad", 0.01, std::f64::consts::PI,
            "inner lock angle theta1_lock (119.5 deg)"),
        parameter("lock.phi", vr::LOCK_PHI, D.lock_phi, "rad", 0.01, std::f64::consts::PI,
            "outer lock angle (180 deg, straight)"),
        parameter("lock.restitution", vr::LOCK_RESTITUTION, D.lock_restitution, "1", 0.0, 1.0,
            "coefficient of restitution of the lock impacts (0 = plastic); the lock engages once a rebound is slower than 1e-3 rad/s"),
        parameter("latch.release_theta1", vr::LATCH_RELEASE_THETA1, D.latch_release_theta1, "rad", 0.0, std::f64::consts::PI,
            "the outer wing is released when theta1 reaches this"),
        parameter("latch.release_time", vr::LATCH_RELEASE_TIME, D.latch_release_time, "s", 0.0, INF,
            "or at this time, whichever comes first (a large value disables it)"),
        parameter("piston.arm", vr::PISTON_ARM, D.piston_arm, "m", 1e-4, 10.0,
            "lever arm r_p of the piston about the root pin"),
        parameter("actuator.impulse", vr::ACTUATOR_IMPULSE, D.actuator_impulse, "N.s", 0.0, 1e4,
            "built-in charge: one impulse at actuator.fire_time (0 leaves deployment to the impulse input)"),
        parameter("actuator.fire_time", vr::ACTUATOR_FIRE_TIME, D.actuator_fire_time, "s", 0.0, INF,
            "built-in charge: time at which the piston hits the inner wing"),
        boolean("aero.enabled", vr::AERO_ENABLED, Parameter, Fixed, D.aero_enabled,
            "aerodynamic loads on (true) or off"),
        parameter("aero.edge_cd", vr::AERO_EDGE_CD, D.aero_edge_cd, "1", 0.0, 10.0,
            "drag coefficient, on thickness, of the plates' edges moving edge-on through the air"),
        parameter("aero.skin_cf", vr::AERO_SKIN_CF, D.aero_skin_cf, "1", 0.0, 1.0,
            "skin-friction coefficient of each face of the plates (in-plane motion)"),
        parameter("E", vr::YOUNGS_MODULUS, D.youngs_modulus, "Pa", 1e6, 1e13,
            "Young's modulus of the plates (out-of-plane model; shapes the aerodynamic database)"),
        parameter("nu", vr::POISSON_RATIO, D.poisson_ratio, "1", -0.99, 0.49,
            "Poisson's ratio of the plates"),
        parameter("torsion.k", vr::TORSION_K, D.torsion_k, "N.m/rad", 0.0, 1e9,
            "root torsion stiffness k_alpha1 (about the inner span axis x1)"),
        parameter("flap.k", vr::FLAP_K, D.flap_k, "N.m/rad", 0.0, 1e8,
            "root flap stiffness k_theta1 (about the inner chord axis y1 through O1)"),
        parameter("flap.eta", vr::FLAP_ETA, D.flap_eta, "1/rad2", 0.0, 1e4,
            "root flap cubic hardening; the linear out-of-plane model takes the tangent stiffness at zero flap, flap.k"),
        parameter("fold_pin.k", vr::FOLD_PIN_K, D.fold_pin_k, "N.m/rad", 0.0, 1e8,
            "out-of-plane rotational stiffness of the fold pin (isotropic, on the relative rotation of the two footprints)"),
        parameter("pin.footprint", vr::PIN_FOOTPRINT, D.pin_footprint, "m", 1e-4, 5.0,
            "half-length of the edge segment over which the pin springs act (at most half of each chord)"),
        parameter("damping", vr::DAMPING, D.damping, "1", 0.0, 1.0,
            "structural damping ratio zeta of every normal mode of the out-of-plane motion (viscous, Caughey)"),
        boolean("aeroelastic.enabled", vr::AEROELASTIC_ENABLED, Parameter, Fixed, true,
            "out-of-plane aeroelastic model (needs resources/aero.db): left at its start value it runs when the FMU has its database and is off, with a warning, when not; set to true it is required (a missing database is an error); false switches it off"),
        parameter("aeroelastic.schedule_tolerance", vr::SCHEDULE_TOLERANCE, SCHEDULE_TOLERANCE, "1", 0.0, 0.1,
            "the out-of-plane matrices (exact exponential of the step) are recomputed once theta1 or phi (rad) or, relatively, V, rho or the Mach number have moved by more than this from where they were computed (a new point is placed ahead of the motion: V, rho and the speed of sound carried on by 0.8 times their move since the last point, within the tolerance of the current ones); within it the step is corrected to the current schedule by exponential time differencing (the state cubic over the step, its rate at both ends from the current matrices), and a schedule held so for 50 steps is then computed at itself (exact, and modal after 500 more); 0 recomputes at every change (exact schedule, one exponential of 279 x 279 per step while the wing opens or the flight conditions change)"),
        integer_parameter("aeroelastic.modes", vr::AEROELASTIC_MODES, 0, 0, MAX_MODES,
            "modal reduction of the out-of-plane model: 0 (the default) integrates all 31 structural coordinates (248 states); m = 1 to 31 projects them onto the m lowest normal modes of the deployed wing (one fixed basis q = T eta: states 2 m + 6 m, a Ritz projection valid at every configuration and most accurate near the deployed one), so that the exponentials and steps shrink with (8 m)^2 to ^3. Measured on the shipped database: m = 10 (80 states) keeps the deployed flutter speed within 0.01 % and the deployed outputs within 1e-4 of the full model's (alpha1 1e-2), and runs about 10 times faster with V and rho changing every step (bench_fmu, default tolerance: 81x to 109x against 8.5x to 11x real time); the deployed modes alone miss the folded wing's deflections during the deployment (tip.deflection 20 % off): add aeroelastic.folded_modes = 4 there (docs/timedomain.md, Modal reduction)"),
        integer_parameter("aeroelastic.folded_modes", vr::AEROELASTIC_FOLDED_MODES, 0, 0, MAX_MODES,
            "with aeroelastic.modes > 0: adds the lowest this many normal modes of the folded wing (phi = 0) to the reduction's basis, mass-orthonormalized against the deployed ones (vectors they already span are dropped), so that the deflections during the deployment are represented too; 0 (the default) keeps the deployed modes alone; ignored with aeroelastic.modes = 0 (docs/timedomain.md)"),
        integer_parameter("aeroelastic.lag_modes", vr::AEROELASTIC_LAG_MODES, 0, 0, MAX_MODES,
            "with aeroelastic.modes > 0: keeps the aerodynamic lag states (Roger's, 6 per mode) of the lowest this many modes of the reduction's basis only, the faster modes' lags dropped with their lag forces (their quasi-steady A0, A1, A2 forces stay, so the forces stay exact at zero frequency); those modes lie above the fitted reduced frequencies (k = omega b / V of 1 to 3 for the six of 946 to 2465 Hz at m = 10 and 250 m/s, against the fit's 0.5), where the lag terms are the fit's extrapolation. 0 (the default), or at least the basis's size, keeps all; ignored with aeroelastic.modes = 0. Measured on the shipped database at m = 10: 4 keeps 44 of the 80 states, the deployed flutter speed unchanged (649.74 m/s, p-k 649.69) and the outputs within 4.3e-5 of all lags' (V and rho every step); through the C API 1.5 to 1.7 times faster with V and rho every step (at tolerance 0.02 60x, every output within 4.6e-7 of the same model's exact-schedule reference) and 1.7 to 2.7 times during the deployment (README, Lag states of the fast modes)"),
        integer_parameter("aeroelastic.deployment_step", vr::DEPLOYMENT_STEP, DEPLOYMENT_STEP, 0, 3,
            "the out-of-plane step while the wing opens (the configuration moving within the step): 3 (the default) exponential time differencing about the matrices of the step's end configuration, the moving matrices and forcing interpolated quadratically over the step (through its middle, the configuration there from the deployment); 1 the same interpolated linearly; both leave the stiff modes in equilibrium with the end's matrices, where the outputs are read; 0 the matrices frozen at the mean of the step's end configurations (as before: root loads some 20 times further off at 1 ms); 2 the fourth-order commutator-free Magnus step on the step's two Gauss points (two exponentials per step; fourth order where the modes are resolved, the stiff ones as with 0); 1 and 3 integrate a moving step in pieces, split at the deployment's events and grid crossings and by aeroelastic.deployment_turn; steps without motion of the configuration are the same with all four (docs/timedomain.md)"),
        parameter("aeroelastic.deployment_turn", vr::DEPLOYMENT_TURN, DEPLOYMENT_TURN, "rad", 0.005, 10.0,
            "with aeroelastic.deployment_step 1 or 3: the largest turn of theta1 or phi over one piece of a moving step. Such a step is integrated in pieces: split where the deployment has an event (a lock or stop impact, the latch release) and where theta1 or phi crosses a line of the database's grid (the schedule's kinks), then evenly so that no piece turns by more than this; each piece costs one exponential. 0.025 (the default) keeps the outputs within about 1e-5 (alpha1 2.3e-5) of 0.1 ms steps at 1 ms on the shipped database (m = 10, lag_modes 4) for about twice the CPU time of one piece per step, 0.0125 within about 3e-6 for three times; a value above the turn of any step (10) splits at the kinks only, at about one piece's cost (alpha1 1.7e-3, the others 8.6e-5 to 3.2e-4) (README, The moving step in pieces)"),
        integer_parameter("aeroelastic.correction_order", vr::CORRECTION_ORDER, CORRECTION_ORDER, 0, 6,
            "how a step served within aeroelastic.schedule_tolerance is corrected to the current schedule (exponential time differencing about the cached matrices): 6 (the default) as 5, the cubic then passed a second time, through the first pass's corrected end point instead of the exponential Euler prediction: on the shipped model (m = 10, V and rho every step after the deployment) every output within 1e-6 of the exact-schedule reference at the default tolerance (order 5: alpha1 2.3e-6) and within about 1e-6 at tolerance 0.1, for some 25 % more CPU time per corrected step (README, The cubic iterated); 5 the state cubic over the step (its value and rate at both ends, the rates from the current matrices), with the stiff structural pairs (turning more than 4 rad per step) taken out of the cubic and their free motion exponentiated at the current schedule (their eigenvalues shifted by the schedule's move; the pairs found at each new discretization by inverse iteration from the normal modes): alpha1 some 4 to 7 times and root.force_z 1.6 to 2 times closer than with 4; 4 the cubic alone; 2 and 3 the state linear over the step (ETD2RK); 1 exponential Euler; 0 none (the cached matrices frozen, the steady forces the current schedule's) (docs/timedomain.md)"),
        // ---- outputs -------------------------------------------------------
        output("theta1", vr::THETA1, 0.0, "rad", "inner wing angle about the root pin, from +x toward +y"),
        output("theta2", vr::THETA2, 0.0, "rad", "theta1 - phi (the paper's absolute outer angle, up to the sense of phi)"),
        output("phi", vr::PHI, 0.0, "rad", "opening angle of the outer wing about the fold pin (0 folded, pi straight)"),
        output("theta1_dot", vr::THETA1_DOT, 0.0, "rad/s", "rate of theta1"),
        output("theta2_dot", vr::THETA2_DOT, 0.0, "rad/s", "rate of theta2"),
        output("phi_dot", vr::PHI_DOT, 0.0, "rad/s", "rate of phi"),
        boolean("inner_locked", vr::INNER_LOCKED, Output, Discrete, false, "the inner lock has engaged"),
        boolean("outer_locked", vr::OUTER_LOCKED, Output, Discrete, false, "the outer lock has engaged"),
        boolean("deployed", vr::DEPLOYED, Output, Discrete, false, "both locks have engaged"),
        {
            let mut v = output("deploy_time", vr::DEPLOY_TIME, -1.0, "s", "time at which both locks engaged, -1 before");
            v.variability = Discrete;
            v
        },
        load_output("root.force_x", vr::ROOT_FORCE_X, "N", "force of the wing on the missile at O1, frame B, x"),
        load_output("root.force_y", vr::ROOT_FORCE_Y, "N", "force of the wing on the missile at O1, frame B, y"),
        load_output("root.force_z", vr::ROOT_FORCE_Z, "N", "force of the wing on the missile at O1, frame B, z"),
        load_output("root.moment_x", vr::ROOT_MOMENT_X, "N.m", "moment of the wing on the missile about O1, frame B, x"),
        load_output("root.moment_y", vr::ROOT_MOMENT_Y, "N.m", "moment of the wing on the missile about O1, frame B, y"),
        load_output("root.moment_z", vr::ROOT_MOMENT_Z, "N.m", "moment of the wing on the missile about O1, frame B, z (through pin, lock, stop and piston together)"),
        load_output("fold_pin.moment", vr::FOLD_PIN_MOMENT, "N.m", "moment of the inner wing on the outer wing about the fold pin axis, positive in the sense of increasing phi (spring plus latch or lock)"),
        {
            let mut v = output("lock.inner_impulse", vr::LOCK_INNER_IMPULSE, 0.0, "N.m.s", "angular impulse of the inner lock's impact (about the root pin), 0 before it");
            v.variability = Discrete;
            v
        },
        {
            let mut v = output("lock.outer_impulse", vr::LOCK_OUTER_IMPULSE, 0.0, "N.m.s", "angular impulse of the outer lock's impact (about the fold pin), 0 before it");
            v.variability = Discrete;
            v
        },
        boolean("latch.released", vr::LATCH_RELEASED, Output, Discrete, false, "the latch has released the outer wing"),
        {
            let mut v = output("latch.released_at", vr::LATCH_RELEASE_TIME_OUT, -1.0, "s", "time of the latch release, -1 before");
            v.variability = Discrete;
            v
        },
        output("inner.centroid_x", vr::INNER_CENTROID_X, 0.5 * D.inner_span, "m", "inner plate centroid, frame B, x"),
        output("inner.centroid_y", vr::INNER_CENTROID_Y, 0.0, "m", "inner plate centroid, frame B, y"),
        output("outer.centroid_x", vr::OUTER_CENTROID_X, D.inner_span - 0.5 * D.outer_span, "m", "outer plate centroid, frame B, x"),
        output("outer.centroid_y", vr::OUTER_CENTROID_Y, 0.0, "m", "outer plate centroid, frame B, y"),
        output("energy.kinetic", vr::ENERGY_KINETIC, 0.0, "J", "kinetic energy of the in-plane motion relative to the missile"),
        output("energy.spring", vr::ENERGY_SPRING, STOWED_SPRING_ENERGY, "J", "energy stored in the fold spring"),
        output("body.clearance", vr::BODY_CLEARANCE, 0.0, "m", "smallest distance of the outer plate's corners from the body wall (negative: inside the body; a warning is logged)"),
        output("alpha1", vr::ALPHA1, 0.0, "rad", "root torsion: rotation of the wing about the inner span axis x1 (out-of-plane model)"),
        output("alpha1_dot", vr::ALPHA1_DOT, 0.0, "rad/s", "rate of alpha1"),
        output("beta1", vr::BETA1, 0.0, "rad", "root flap: rotation of the inner plate about its chord axis y1 through O1"),
        load_output("aero.lift", vr::AERO_LIFT, "N", "total aerodynamic normal force on both plates along +z (frame B) from the out-of-plane model: incidence plus elastic motion"),
        output("tip.deflection", vr::TIP_DEFLECTION, 0.0, "m", "out-of-plane displacement (+z, frame B) of the outer tip's trailing corner (the corner at c = +c2/2, downstream once deployed)"),
        output("root.torsion_moment", vr::ROOT_TORSION_MOMENT, 0.0, "N.m", "moment in the root torsion spring, torsion.k alpha1, about x1 (on the missile)"),
        output("root.bending_moment", vr::ROOT_BENDING_MOMENT, 0.0, "N.m", "moment in the root flap spring, flap.k beta1, about y1 (on the missile)"),
        output("flutter.speed", vr::FLUTTER_SPEED, 1e6, "m/s", "flutter speed of the current configuration at the current density and Mach (from the database flutter boundary); 1e6 m/s where there is none, or no boundary in the database"),
        output("flutter.margin", vr::FLUTTER_MARGIN, 1.0, "1", "1 - V / flutter.speed (1 at rest, 0 at flutter, negative beyond)"),
        output("mach", vr::MACH, 0.0, "1", "Mach number V / sound_speed at which the aerodynamics are scheduled; 0.95 to 1.2 is the transonic bridge (a warning is logged on entering it)"),
        output("mode1.amplitude", vr::MODE1, 0.0, "", "amplitude (kg^0.5 m, mass-normalised) of the lowest normal mode at the current fold angle: phi_k^T M q"),
        output("mode2.amplitude", vr::MODE2, 0.0, "", "amplitude of the second normal mode at the current fold angle"),
        output("mode3.amplitude", vr::MODE3, 0.0, "", "amplitude of the third normal mode at the current fold angle"),
        output("mode4.amplitude", vr::MODE4, 0.0, "", "amplitude of the fourth normal mode at the current fold angle"),
        boolean("aeroelastic.active", vr::AEROELASTIC_ACTIVE, Output, Discrete, false, "the out-of-plane aeroelastic model runs (see aeroelastic.enabled)"),
    ]
};
