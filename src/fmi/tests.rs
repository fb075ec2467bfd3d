//! The layer driven through its generic functions, as a master would drive
//! the exported symbols, with a small toy model: a first-order lag
//! x' = g (u - k x) with a cumulative "count" input that kicks x, and a
//! `fail` parameter that makes the next step fail, panic or be discarded.

use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_void};
use std::path::PathBuf;
use std::ptr;

use super::bindings::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Status, fmi2Status as S, fmi2StatusKind as K, fmi2String, fmi2Type,
};
use super::functions as f;
use super::instance::Instance;
use super::model::{
    Fmi2Model, InstantiateContext, LogCategory, Logger, ModelError, Phase, StepOutcome,
};
use super::snapshot::{self, LayerState};
use super::state::State;
use super::variable::{Causality, Dependencies, Initial, Unit, ValueType, Variability, Variable};

// ---- the toy model ---------------------------------------------------------

const U: u32 = 0;
const COUNT: u32 = 1;
const K_GAIN: u32 = 10;
const FAIL: u32 = 11;
const DOUBLED: u32 = 12;
const X: u32 = 20;
const POSITIVE: u32 = 21;

#[allow(clippy::too_many_arguments)]
const fn var(
    name: &'static str,
    value_reference: u32,
    value_type: ValueType,
    causality: Causality,
    variability: Variability,
    start: f64,
    min: f64,
    max: f64,
) -> Variable {
    Variable {
        name,
        value_reference,
        value_type,
        causality,
        variability,
        initial: match causality {
            Causality::Input => None,
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
        },
        start,
        unit: "",
        display_unit: None,
        min,
        max,
        description: "",
        dependencies: Dependencies::NotApplicable,
    }
}

const INF: f64 = f64::INFINITY;

static TOY_VARIABLES: [Variable; 7] = {
    use Causality::*;
    use ValueType::*;
    use Variability::*;
    [
        var("u", U, Real, Input, Continuous, 0.0, -10.0, 10.0),
        var("count", COUNT, Real, Input, Discrete, 0.0, 0.0, 1e3),
        var("k", K_GAIN, Real, Parameter, Fixed, 1.0, 0.01, 100.0),
        var("fail", FAIL, Real, Parameter, Tunable, 0.0, 0.0, 3.0),
        var("doubled", DOUBLED, Boolean, Parameter, Fixed, 0.0, 0.0, 1.0),
        var("x", X, Real, Output, Continuous, 0.0, -INF, INF),
        var(
            "positive", POSITIVE, Boolean, Output, Discrete, 0.0, 0.0, 1.0,
        ),
    ]
};

#[derive(Debug)]
struct Toy {
    t: f64,
    x: f64,
    u: f64,
    count: f64,
    seen_count: f64,
    k: f64,
    fail: f64,
    doubled: bool,
    resource_dir: Option<PathBuf>,
}

impl Fmi2Model for Toy {
    const MODEL_IDENTIFIER: &'static str = "Toy";

    fn variables() -> &'static [Variable] {
        &TOY_VARIABLES
    }

    fn units() -> &'static [Unit] {
        &[]
    }

    fn instantiate(context: &InstantiateContext) -> Result<Self, ModelError> {
        if context.instance_name == "refuse" {
            return Err(ModelError::new("this toy refuses the name \"refuse\""));
        }
        Ok(Toy {
            t: 0.0,
            x: 0.0,
            u: 0.0,
            count: 0.0,
            seen_count: 0.0,
            k: 1.0,
            fail: 0.0,
            doubled: false,
            resource_dir: context.resource_dir.clone(),
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) {
        self.t = start_time;
    }

    fn get_real(&mut self, vr: u32) -> f64 {
        match vr {
            U => self.u,
            COUNT => self.count,
            K_GAIN => self.k,
            FAIL => self.fail,
            X => self.x,
            _ => unreachable!("the layer checked vr {vr}"),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> bool {
        match vr {
            DOUBLED => self.doubled,
            POSITIVE => self.x > 0.0,
            _ => unreachable!("the layer checked vr {vr}"),
        }
    }

    fn validate_real(&self, vr: u32, value: f64, _phase: Phase) -> Result<(), ModelError> {
        if vr == COUNT && value < self.count {
            return Err(ModelError::new(format!(
                "count is cumulative and may not decrease (it is {})",
                self.count
            )));
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, value: f64) {
        match vr {
            U => self.u = value,
            COUNT => self.count = value,
            K_GAIN => self.k = value,
            FAIL => self.fail = value,
            _ => unreachable!("the layer checked vr {vr}"),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) {
        match vr {
            DOUBLED => self.doubled = value,
            _ => unreachable!("the layer checked vr {vr}"),
        }
    }

    fn exit_initialization(&mut self, logger: &mut dyn Logger) -> Result<(), ModelError> {
        if self.doubled && self.k > 50.0 {
            return Err(ModelError::new("doubled with k > 50 is unstable"));
        }
        logger.log(LogCategory::All, "toy initialized");
        Ok(())
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        logger: &mut dyn Logger,
    ) -> Result<StepOutcome, ModelError> {
        match self.fail as u32 {
            1 => return Err(ModelError::new("the toy was told to fail")),
            2 => panic!("the toy was told to panic"),
            3 => {
                self.t = current_time + 0.5 * step_size;
                return Ok(StepOutcome::Discarded {
                    last_successful_time: self.t,
                });
            }
            _ => {}
        }
        if self.count > self.seen_count {
            logger.log(
                LogCategory::Events,
                &format!(
                    "kick of {} at t = {current_time}",
                    self.count - self.seen_count
                ),
            );
            self.x += self.count - self.seen_count;
            self.seen_count = self.count;
        }
        let gain = if self.doubled { 2.0 } else { 1.0 };
        self.x += step_size * gain * (self.u - self.k * self.x);
        self.t = current_time + step_size;
        if self.x > 5.0 {
            logger.log(LogCategory::Warning, "x above 5: 100% odd");
        }
        Ok(StepOutcome::Completed)
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn serialize(&self) -> Vec<u8> {
        let mut out = vec![1u8];
        for v in [
            self.t,
            self.x,
            self.u,
            self.count,
            self.seen_count,
            self.k,
            self.fail,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(u8::from(self.doubled));
        out
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        if bytes.len() != 58 || bytes[0] != 1 {
            return Err(ModelError::new("not a toy state"));
        }
        let v: Vec<f64> = bytes[1..57]
            .chunks(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        (
            self.t,
            self.x,
            self.u,
            self.count,
            self.seen_count,
            self.k,
            self.fail,
        ) = (v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
        self.doubled = bytes[57] != 0;
        Ok(())
    }
}

// ---- a master for tests ----------------------------------------------------

/// What the logger callback received.
#[derive(Default)]
struct Log {
    entries: RefCell<Vec<(fmi2Status, String, String)>>,
    /// Calls whose format was not "%s".
    bad_formats: RefCell<usize>,
}

impl Log {
    fn has(&self, status: fmi2Status, parts: &[&str]) -> bool {
        self.entries
            .borrow()
            .iter()
            .any(|(s, _, m)| *s == status && parts.iter().all(|p| m.contains(p)))
    }

    fn count(&self, category: &str) -> usize {
        self.entries
            .borrow()
            .iter()
            .filter(|(_, c, _)| c == category)
            .count()
    }

    fn clear(&self) {
        self.entries.borrow_mut().clear();
    }

    fn dump(&self) -> String {
        format!("{:#?}", self.entries.borrow())
    }
}

/// The logger, with the one variadic argument the layer always passes as a
/// fixed sixth parameter: stable Rust cannot define a C-variadic function.
/// On the x86_64 and AArch64 Linux ABIs a variadic pointer argument travels
/// exactly like a fixed one, which is what a test on this machine needs.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    if text(format) != "%s" {
        *log.bad_formats.borrow_mut() += 1;
    }
    log.entries
        .borrow_mut()
        .push((status, text(category), text(message)));
}

fn logger_callback() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: see `record`; same size, and the layer always passes exactly
    // one argument after the format.
    Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record as Fixed)
    })
}

fn guid() -> CString {
    CString::new(Toy::guid()).unwrap()
}

/// One toy instance and its log.
struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
}

impl Fmu {
    fn try_new(
        name: &str,
        guid: &CStr,
        resources: Option<&str>,
        logging_on: bool,
    ) -> (fmi2Component, Box<Log>) {
        let log = Box::<Log>::default();
        let functions = fmi2CallbackFunctions {
            logger: logger_callback(),
            componentEnvironment: &*log as *const Log as *mut c_void,
            ..Default::default()
        };
        let name = CString::new(name).unwrap();
        let resources = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            f::instantiate::<Toy>(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &functions,
                0,
                i32::from(logging_on),
            )
        };
        (c, log)
    }

    fn new(name: &str) -> Fmu {
        let (c, log) = Fmu::try_new(name, &guid(), None, true);
        assert!(!c.is_null(), "instantiate failed: {}", log.dump());
        Fmu { c, log }
    }

    /// Instantiated, set up at t = 0 and initialized.
    fn initialized(name: &str) -> Fmu {
        let fmu = Fmu::new(name);
        assert_eq!(fmu.setup(0.0), S::fmi2OK);
        assert_eq!(fmu.enter(), S::fmi2OK);
        assert_eq!(fmu.exit(), S::fmi2OK);
        fmu
    }

    fn instance(&self) -> &Instance<Toy> {
        unsafe { &*(self.c as *const Instance<Toy>) }
    }

    fn state(&self) -> State {
        self.instance().state
    }

    fn setup(&self, start: f64) -> fmi2Status {
        unsafe { f::setup_experiment::<Toy>(self.c, 0, 0.0, start, 0, 0.0) }
    }
    fn enter(&self) -> fmi2Status {
        unsafe { f::enter_initialization_mode::<Toy>(self.c) }
    }
    fn exit(&self) -> fmi2Status {
        unsafe { f::exit_initialization_mode::<Toy>(self.c) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { f::do_step::<Toy>(self.c, t, h, 0) }
    }
    fn time(&self) -> f64 {
        self.instance().model.time()
    }
    fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { f::set_real::<Toy>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { f::set_boolean::<Toy>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut out = vec![f64::NAN; vrs.len()];
        match unsafe { f::get_real::<Toy>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            S::fmi2OK => Ok(out),
            s => Err(s),
        }
    }
    fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut out = vec![-1; vrs.len()];
        match unsafe { f::get_boolean::<Toy>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            S::fmi2OK => Ok(out),
            s => Err(s),
        }
    }
    fn x(&self) -> f64 {
        self.get_real(&[X]).unwrap()[0]
    }
    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            unsafe { f::get_fmu_state::<Toy>(self.c, &mut s) },
            S::fmi2OK
        );
        assert!(!s.is_null());
        s
    }
    fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { f::set_fmu_state::<Toy>(self.c, s) }
    }
    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { f::serialized_fmu_state_size::<Toy>(self.c, s, &mut size) },
            S::fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { f::serialize_fmu_state::<Toy>(self.c, s, bytes.as_mut_ptr().cast(), size) },
            S::fmi2OK
        );
        bytes
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        match unsafe {
            f::de_serialize_fmu_state::<Toy>(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        } {
            S::fmi2OK => Ok(s),
            st => Err(st),
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { f::free_instance::<Toy>(self.c) };
    }
}

/// Every output and input, bit for bit.
fn fingerprint(fmu: &Fmu) -> (Vec<u64>, Vec<i32>) {
    let reals = fmu.get_real(&[U, COUNT, K_GAIN, FAIL, X]).unwrap();
    let bools = fmu.get_boolean(&[DOUBLED, POSITIVE]).unwrap();
    (reals.iter().map(|v| v.to_bits()).collect(), bools)
}

// ---- tests -------------------------------------------------------------------

#[test]
fn a_normal_run_follows_the_lag() {
    let fmu = Fmu::initialized("run");
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.set_real(&[U], &[2.0]), S::fmi2OK);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(fmu.step(t, 0.1), S::fmi2OK);
        t += 0.1;
    }
    // Explicit Euler of x' = 2 - x: x_n = 2 (1 - 0.9^n).
    assert!((fmu.x() - 2.0 * (1.0 - 0.9f64.powi(10))).abs() < 1e-12);
    assert_eq!(fmu.get_boolean(&[POSITIVE]).unwrap(), vec![1]);
    assert_eq!(unsafe { f::terminate::<Toy>(fmu.c) }, S::fmi2OK);
    assert_eq!(fmu.state(), State::Terminated);
    assert_eq!(*fmu.log.bad_formats.borrow(), 0);
    // Getters still work after terminate.
    assert!(fmu.get_real(&[X]).is_ok());
}

#[test]
fn version_and_platform_come_from_the_header() {
    let v = unsafe { CStr::from_ptr(f::get_version()) };
    let p = unsafe { CStr::from_ptr(f::get_types_platform()) };
    assert_eq!(v.to_str().unwrap(), "2.0");
    assert_eq!(p.to_str().unwrap(), "default");
}

#[test]
fn illegal_calls_are_refused_naming_the_call_and_state_and_change_nothing() {
    let fmu = Fmu::new("order");
    // Stepping, reading and terminating before initialization.
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2Error);
    assert!(fmu.log.has(S::fmi2Error, &["fmi2DoStep", "instantiated"]));
    assert_eq!(fmu.get_real(&[X]), Err(S::fmi2Error));
    assert!(fmu.log.has(S::fmi2Error, &["fmi2GetReal", "instantiated"]));
    assert_eq!(unsafe { f::terminate::<Toy>(fmu.c) }, S::fmi2Error);
    assert_eq!(fmu.exit(), S::fmi2Error);
    assert_eq!(fmu.state(), State::Instantiated);
    // The legal sequence still works afterwards.
    assert_eq!(fmu.setup(0.0), S::fmi2OK);
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.setup(0.0), S::fmi2Error);
    assert!(fmu
        .log
        .has(S::fmi2Error, &["fmi2SetupExperiment", "initializationMode"]));
    assert_eq!(fmu.enter(), S::fmi2Error);
    assert_eq!(fmu.exit(), S::fmi2OK);
    assert_eq!(fmu.exit(), S::fmi2Error);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    assert_eq!(unsafe { f::terminate::<Toy>(fmu.c) }, S::fmi2OK);
    assert_eq!(fmu.step(0.1, 0.1), S::fmi2Error);
    assert!(fmu.log.has(S::fmi2Error, &["fmi2DoStep", "terminated"]));
    assert_eq!(fmu.set_real(&[U], &[1.0]), S::fmi2Error);
    assert!(fmu.log.has(S::fmi2Error, &["fmi2SetReal", "terminated"]));
    assert_eq!(unsafe { f::terminate::<Toy>(fmu.c) }, S::fmi2Error);
    assert_eq!(fmu.state(), State::Terminated);
    // Reset is legal here and starts over.
    assert_eq!(unsafe { f::reset::<Toy>(fmu.c) }, S::fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
}

#[test]
fn a_null_instance_is_refused_by_every_function() {
    let c: fmi2Component = ptr::null_mut();
    let vr = [X];
    let mut r = [0.0];
    let mut b = [0];
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut st = S::fmi2OK;
    unsafe {
        f::free_instance::<Toy>(c);
        let results = [
            f::set_debug_logging::<Toy>(c, 1, 0, ptr::null()),
            f::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0),
            f::enter_initialization_mode::<Toy>(c),
            f::exit_initialization_mode::<Toy>(c),
            f::terminate::<Toy>(c),
            f::reset::<Toy>(c),
            f::get_real::<Toy>(c, vr.as_ptr(), 1, r.as_mut_ptr()),
            f::get_integer::<Toy>(c, vr.as_ptr(), 1, b.as_mut_ptr()),
            f::get_boolean::<Toy>(c, vr.as_ptr(), 1, b.as_mut_ptr()),
            f::get_string::<Toy>(c, vr.as_ptr(), 0, ptr::null_mut()),
            f::set_real::<Toy>(c, vr.as_ptr(), 1, r.as_ptr()),
            f::set_integer::<Toy>(c, vr.as_ptr(), 1, b.as_ptr()),
            f::set_boolean::<Toy>(c, vr.as_ptr(), 1, b.as_ptr()),
            f::set_string::<Toy>(c, vr.as_ptr(), 0, ptr::null()),
            f::get_fmu_state::<Toy>(c, &mut s),
            f::set_fmu_state::<Toy>(c, s),
            f::free_fmu_state::<Toy>(c, &mut s),
            f::serialized_fmu_state_size::<Toy>(c, s, &mut size),
            f::serialize_fmu_state::<Toy>(c, s, ptr::null_mut(), 0),
            f::de_serialize_fmu_state::<Toy>(c, ptr::null(), 0, &mut s),
            f::get_directional_derivative::<Toy>(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut(),
            ),
            f::set_real_input_derivatives::<Toy>(c, ptr::null(), 0, ptr::null(), ptr::null()),
            f::get_real_output_derivatives::<Toy>(c, ptr::null(), 0, ptr::null(), ptr::null_mut()),
            f::do_step::<Toy>(c, 0.0, 0.1, 0),
            f::cancel_step::<Toy>(c),
            f::get_status::<Toy>(c, K::fmi2DoStepStatus, &mut st),
            f::get_real_status::<Toy>(c, K::fmi2LastSuccessfulTime, r.as_mut_ptr()),
            f::get_integer_status::<Toy>(c, K::fmi2DoStepStatus, b.as_mut_ptr()),
            f::get_boolean_status::<Toy>(c, K::fmi2Terminated, b.as_mut_ptr()),
            f::get_string_status::<Toy>(c, K::fmi2PendingStatus, ptr::null_mut()),
        ];
        assert!(results.iter().all(|s| *s == S::fmi2Error), "{results:?}");
    }
}

#[test]
fn instantiate_refuses_what_it_cannot_run_and_says_why() {
    // No callbacks at all: NULL, no crash.
    let c = unsafe {
        f::instantiate::<Toy>(
            c"a".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid().as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            1,
        )
    };
    assert!(c.is_null());

    let (c, log) = Fmu::try_new("a", c"{wrong}", None, true);
    assert!(c.is_null());
    assert!(log.has(S::fmi2Error, &["fmi2Instantiate", "{wrong}", &Toy::guid()]));

    let (c, log) = Fmu::try_new("refuse", &guid(), None, true);
    assert!(c.is_null());
    assert!(log.has(S::fmi2Error, &["refuses"]));

    // NULL GUID, NULL name, Model Exchange.
    let log = Box::<Log>::default();
    let functions = fmi2CallbackFunctions {
        logger: logger_callback(),
        componentEnvironment: &*log as *const Log as *mut c_void,
        ..Default::default()
    };
    let g = guid();
    let cases = [
        (
            c"n".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            ptr::null(),
            "fmuGUID is NULL",
        ),
        (
            ptr::null(),
            fmi2Type::fmi2CoSimulation,
            g.as_ptr(),
            "instanceName is NULL",
        ),
        (
            c"n".as_ptr(),
            fmi2Type::fmi2ModelExchange,
            g.as_ptr(),
            "Co-Simulation only",
        ),
        (c"n".as_ptr(), fmi2Type(7), g.as_ptr(), "fmuType = 7"),
    ];
    for (name, kind, guid, message) in cases {
        let c = unsafe { f::instantiate::<Toy>(name, kind, guid, ptr::null(), &functions, 0, 0) };
        assert!(c.is_null(), "{message}");
        assert!(
            log.has(S::fmi2Error, &[message]),
            "{message}: {}",
            log.dump()
        );
    }
}

#[test]
fn a_null_logger_logs_nowhere() {
    let functions = fmi2CallbackFunctions::default();
    let g = guid();
    let c = unsafe {
        f::instantiate::<Toy>(
            c"quiet".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            &functions,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(f::do_step::<Toy>(c, 0.0, 0.1, 0), S::fmi2Error);
        assert_eq!(f::enter_initialization_mode::<Toy>(c), S::fmi2OK);
        assert_eq!(f::exit_initialization_mode::<Toy>(c), S::fmi2OK);
        assert_eq!(f::do_step::<Toy>(c, 0.0, 0.1, 0), S::fmi2OK);
        f::free_instance::<Toy>(c);
    }
}

#[test]
fn the_resource_location_reaches_the_model() {
    let (c, log) = Fmu::try_new("r", &guid(), Some("file:///tmp/my%20fmu/resources"), true);
    let fmu = Fmu { c, log };
    assert_eq!(
        fmu.instance().model.resource_dir,
        Some(PathBuf::from("/tmp/my fmu/resources"))
    );
    let (c, log) = Fmu::try_new("r", &guid(), Some("http://example.org/r"), true);
    let fmu = Fmu { c, log };
    assert_eq!(fmu.instance().model.resource_dir, None);
    assert!(fmu
        .log
        .has(S::fmi2Warning, &["fmuResourceLocation", "http"]));
    let (c, log) = Fmu::try_new("r", &guid(), None, true);
    let fmu = Fmu { c, log };
    assert_eq!(fmu.instance().model.resource_dir, None);
}

#[test]
fn set_is_atomic_and_every_refusal_names_the_variable() {
    let fmu = Fmu::initialized("set");
    assert_eq!(fmu.set_real(&[U, COUNT], &[1.0, 2.0]), S::fmi2OK);
    let before = fingerprint(&fmu);
    let cases: &[(&[u32], &[f64], &[&str])] = &[
        (&[U, 999], &[3.0, 0.0], &["unknown value reference 999"]),
        (&[U, X], &[3.0, 1.0], &["x is an output"]),
        (
            &[U, K_GAIN],
            &[3.0, 2.0],
            &["k is a fixed parameter", "stepComplete"],
        ),
        (
            &[U, U],
            &[3.0, 4.0],
            &["value reference 0 appears more than once"],
        ),
        (
            &[COUNT, U],
            &[5.0, 11.0],
            &["u = 11 is outside its range [-10, 10]"],
        ),
        (
            &[U],
            &[f64::NAN],
            &["u = NaN is not a finite number", "[-10, 10]"],
        ),
        (&[U], &[f64::INFINITY], &["u = inf is not a finite number"]),
        (&[U], &[f64::NEG_INFINITY], &["u = -inf"]),
        (
            &[U, COUNT],
            &[3.0, 1.0],
            &["count = 1 refused", "may not decrease"],
        ),
        (
            &[U, DOUBLED],
            &[3.0, 1.0],
            &["doubled", "Boolean variable, not a Real"],
        ),
    ];
    for (vrs, values, parts) in cases {
        fmu.log.clear();
        assert_eq!(fmu.set_real(vrs, values), S::fmi2Error, "{parts:?}");
        assert!(
            fmu.log.has(S::fmi2Error, parts)
                && fmu
                    .log
                    .has(S::fmi2Error, &["fmi2SetReal", "nothing was set"]),
            "{parts:?}: {}",
            fmu.log.dump()
        );
        assert_eq!(fingerprint(&fmu), before, "{parts:?} changed something");
        assert_eq!(fmu.state(), State::StepComplete);
    }
    // Booleans: wrong type, and a fixed one after initialization.
    assert_eq!(fmu.set_boolean(&[U], &[1]), S::fmi2Error);
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2SetBoolean", "u", "Real variable, not a Boolean"]
    ));
    assert_eq!(fmu.set_boolean(&[DOUBLED], &[1]), S::fmi2Error);
    assert!(fmu.log.has(S::fmi2Error, &["doubled is a fixed parameter"]));
    assert_eq!(fmu.set_boolean(&[POSITIVE], &[1]), S::fmi2Error);
    assert_eq!(fingerprint(&fmu), before);
    // A tunable parameter may change while stepping.
    assert_eq!(fmu.set_real(&[FAIL], &[0.0]), S::fmi2OK);
}

#[test]
fn parameters_are_settable_before_initialization_ends() {
    let fmu = Fmu::new("params");
    assert_eq!(fmu.set_real(&[K_GAIN], &[2.0]), S::fmi2OK);
    assert_eq!(fmu.set_boolean(&[DOUBLED], &[1]), S::fmi2OK);
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.set_real(&[K_GAIN], &[3.0]), S::fmi2OK);
    assert_eq!(fmu.set_real(&[K_GAIN], &[1000.0]), S::fmi2Error);
    assert!(fmu
        .log
        .has(S::fmi2Error, &["k = 1000 is outside its range [0.01, 100]"]));
    assert_eq!(fmu.get_real(&[K_GAIN]).unwrap(), vec![3.0]);
    assert_eq!(fmu.get_boolean(&[DOUBLED]).unwrap(), vec![1]);
}

#[test]
fn get_checks_every_value_reference_and_type() {
    let fmu = Fmu::initialized("get");
    assert_eq!(fmu.get_real(&[X, 12345]), Err(S::fmi2Error));
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2GetReal", "unknown value reference 12345"]
    ));
    assert_eq!(fmu.get_real(&[POSITIVE]), Err(S::fmi2Error));
    assert!(fmu
        .log
        .has(S::fmi2Error, &["positive", "Boolean variable, not a Real"]));
    assert_eq!(fmu.get_boolean(&[X]), Err(S::fmi2Error));
    // NULL arrays: fine when empty, refused otherwise.
    let mut out = [0.0];
    unsafe {
        assert_eq!(
            f::get_real::<Toy>(fmu.c, ptr::null(), 0, ptr::null_mut()),
            S::fmi2OK
        );
        assert_eq!(
            f::get_real::<Toy>(fmu.c, ptr::null(), 1, out.as_mut_ptr()),
            S::fmi2Error
        );
        assert_eq!(
            f::get_real::<Toy>(fmu.c, [X].as_ptr(), 1, ptr::null_mut()),
            S::fmi2Error
        );
        assert_eq!(
            f::set_real::<Toy>(fmu.c, [U].as_ptr(), 1, ptr::null()),
            S::fmi2Error
        );
        assert_eq!(
            f::set_real::<Toy>(fmu.c, ptr::null(), 0, ptr::null()),
            S::fmi2OK
        );
    }
    assert!(fmu
        .log
        .has(S::fmi2Error, &["value[] is NULL but its length is 1"]));
}

#[test]
fn there_are_no_integer_or_string_variables() {
    let fmu = Fmu::initialized("types");
    let mut i = [0];
    let mut s: [fmi2String; 1] = [ptr::null()];
    unsafe {
        assert_eq!(
            f::get_integer::<Toy>(fmu.c, ptr::null(), 0, ptr::null_mut()),
            S::fmi2OK
        );
        assert_eq!(
            f::set_integer::<Toy>(fmu.c, ptr::null(), 0, ptr::null()),
            S::fmi2OK
        );
        assert_eq!(
            f::get_string::<Toy>(fmu.c, ptr::null(), 0, ptr::null_mut()),
            S::fmi2OK
        );
        assert_eq!(
            f::set_string::<Toy>(fmu.c, ptr::null(), 0, ptr::null()),
            S::fmi2OK
        );
        assert_eq!(
            f::get_integer::<Toy>(fmu.c, [U].as_ptr(), 1, i.as_mut_ptr()),
            S::fmi2Error
        );
        assert_eq!(
            f::set_integer::<Toy>(fmu.c, [U].as_ptr(), 1, i.as_ptr()),
            S::fmi2Error
        );
        assert_eq!(
            f::get_string::<Toy>(fmu.c, [X].as_ptr(), 1, s.as_mut_ptr()),
            S::fmi2Error
        );
        assert_eq!(
            f::set_string::<Toy>(fmu.c, [X].as_ptr(), 1, s.as_ptr()),
            S::fmi2Error
        );
    }
    assert!(fmu.log.has(
        S::fmi2Error,
        &[
            "fmi2GetInteger",
            "value reference 0",
            "no Integer variables"
        ]
    ));
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2SetString", "value reference 20", "no String variables"]
    ));
}

#[test]
fn bad_step_arguments_are_refused_and_the_run_continues_like_a_twin() {
    let fmu = Fmu::initialized("bad");
    let twin = Fmu::initialized("twin");
    for m in [&fmu, &twin] {
        assert_eq!(m.set_real(&[U], &[3.0]), S::fmi2OK);
        assert_eq!(m.step(0.0, 0.1), S::fmi2OK);
    }
    let t = fmu.time();
    for (tc, h, part) in [
        (t, 0.0, "communicationStepSize = 0"),
        (t, -0.1, "communicationStepSize = -0.1"),
        (t, f64::NAN, "communicationStepSize = NaN"),
        (t, f64::INFINITY, "communicationStepSize = inf"),
        (t + 0.05, 0.1, "is not the FMU's current time"),
        (0.0, 0.1, "is not the FMU's current time"),
        (f64::NAN, 0.1, "currentCommunicationPoint = NaN"),
    ] {
        fmu.log.clear();
        assert_eq!(fmu.step(tc, h), S::fmi2Error, "{part}");
        assert!(
            fmu.log.has(S::fmi2Error, &["fmi2DoStep", part]),
            "{part}: {}",
            fmu.log.dump()
        );
        assert_eq!(fmu.state(), State::StepComplete);
    }
    // The message gives both times.
    fmu.log.clear();
    fmu.step(5.0, 0.1);
    assert!(
        fmu.log.has(S::fmi2Error, &["= 5 ", &format!("{t}")]),
        "{}",
        fmu.log.dump()
    );
    // A communication point off by rounding only is accepted.
    for m in [&fmu, &twin] {
        assert_eq!(m.step(t * (1.0 + 1e-12), 0.1), S::fmi2OK);
        assert_eq!(m.step(m.time(), 0.1), S::fmi2OK);
    }
    assert_eq!(fingerprint(&fmu), fingerprint(&twin));
    assert_eq!(fmu.time().to_bits(), twin.time().to_bits());
}

#[test]
fn a_failing_step_enters_the_error_state_and_a_snapshot_recovers() {
    let fmu = Fmu::initialized("fail");
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    let saved = fmu.get_state();
    let before = fingerprint(&fmu);
    assert_eq!(fmu.set_real(&[FAIL], &[1.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.1, 0.1), S::fmi2Error);
    assert!(fmu
        .log
        .has(S::fmi2Error, &["fmi2DoStep", "told to fail", "error state"]));
    assert_eq!(fmu.state(), State::Error);
    // In the error state: getters yes, stepping and setting no.
    assert!(fmu.get_real(&[X]).is_ok());
    assert_eq!(fmu.step(0.1, 0.1), S::fmi2Error);
    assert!(fmu
        .log
        .has(S::fmi2Error, &["fmi2DoStep", "illegal call in state error"]));
    assert_eq!(fmu.set_real(&[FAIL], &[0.0]), S::fmi2Error);
    // Back to the snapshot: stepComplete, and the model as it was.
    assert_eq!(fmu.set_state(saved), S::fmi2OK);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fingerprint(&fmu), before);
    assert_eq!(fmu.step(0.1, 0.1), S::fmi2OK);
}

#[test]
fn a_panic_in_the_model_is_caught_and_reported() {
    let fmu = Fmu::initialized("panic");
    assert_eq!(fmu.set_real(&[FAIL], &[2.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2Error);
    assert!(
        fmu.log
            .has(S::fmi2Error, &["fmi2DoStep", "panic", "told to panic"]),
        "{}",
        fmu.log.dump()
    );
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(unsafe { f::reset::<Toy>(fmu.c) }, S::fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
}

#[test]
fn a_failed_initialization_enters_the_error_state() {
    let fmu = Fmu::new("init");
    assert_eq!(fmu.set_real(&[K_GAIN], &[60.0]), S::fmi2OK);
    assert_eq!(fmu.set_boolean(&[DOUBLED], &[1]), S::fmi2OK);
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.exit(), S::fmi2Error);
    assert!(fmu
        .log
        .has(S::fmi2Error, &["fmi2ExitInitializationMode", "unstable"]));
    assert_eq!(fmu.state(), State::Error);
}

#[test]
fn a_discarded_step_reports_its_time_and_termination() {
    let fmu = Fmu::initialized("discard");
    let (mut st, mut t, mut term) = (S::fmi2Fatal, f64::NAN, -1);
    unsafe {
        assert_eq!(
            f::get_status::<Toy>(fmu.c, K::fmi2DoStepStatus, &mut st),
            S::fmi2OK
        );
        assert_eq!(st, S::fmi2OK);
        assert_eq!(
            f::get_boolean_status::<Toy>(fmu.c, K::fmi2Terminated, &mut term),
            S::fmi2OK
        );
        assert_eq!(term, 0);
    }
    assert_eq!(fmu.set_real(&[FAIL], &[3.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.2), S::fmi2Discard);
    assert_eq!(fmu.state(), State::StepFailed);
    unsafe {
        assert_eq!(
            f::get_real_status::<Toy>(fmu.c, K::fmi2LastSuccessfulTime, &mut t),
            S::fmi2OK
        );
        assert_eq!(t, 0.1);
        assert_eq!(
            f::get_boolean_status::<Toy>(fmu.c, K::fmi2Terminated, &mut term),
            S::fmi2OK
        );
        assert_eq!(term, 1);
        assert_eq!(
            f::get_status::<Toy>(fmu.c, K::fmi2DoStepStatus, &mut st),
            S::fmi2OK
        );
        assert_eq!(st, S::fmi2Discard);
        // Kinds a function has no answer for: fmi2Discard.
        let mut i = 0;
        assert_eq!(
            f::get_integer_status::<Toy>(fmu.c, K::fmi2DoStepStatus, &mut i),
            S::fmi2Discard
        );
        assert_eq!(
            f::get_real_status::<Toy>(fmu.c, K::fmi2Terminated, &mut t),
            S::fmi2Discard
        );
        assert_eq!(
            f::get_string_status::<Toy>(fmu.c, K::fmi2PendingStatus, ptr::null_mut()),
            S::fmi2Discard
        );
        assert_eq!(
            f::get_status::<Toy>(fmu.c, K::fmi2DoStepStatus, ptr::null_mut()),
            S::fmi2Error
        );
    }
    // stepFailed: no more steps, but terminate is legal.
    assert_eq!(fmu.step(0.1, 0.1), S::fmi2Error);
    assert_eq!(unsafe { f::terminate::<Toy>(fmu.c) }, S::fmi2OK);
}

#[test]
fn cancel_step_and_the_optional_functions_say_they_are_not_supported() {
    let fmu = Fmu::initialized("opt");
    unsafe {
        assert_eq!(f::cancel_step::<Toy>(fmu.c), S::fmi2Error);
        assert_eq!(
            f::get_directional_derivative::<Toy>(
                fmu.c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            S::fmi2Error
        );
        assert_eq!(
            f::set_real_input_derivatives::<Toy>(fmu.c, ptr::null(), 0, ptr::null(), ptr::null()),
            S::fmi2Error
        );
        assert_eq!(
            f::get_real_output_derivatives::<Toy>(
                fmu.c,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            S::fmi2Error
        );
    }
    for name in [
        "fmi2CancelStep",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
    ] {
        assert!(
            fmu.log.has(S::fmi2Error, &[name, "not supported"]),
            "{name}"
        );
    }
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
}

#[test]
fn fmu_states_restore_bit_exactly_in_memory_and_serialized() {
    let fmu = Fmu::initialized("state");
    assert_eq!(fmu.set_real(&[U, COUNT], &[4.0, 1.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    let expected: Vec<_> = (0..5)
        .map(|i| {
            assert_eq!(fmu.step(fmu.time(), 0.1 + 0.01 * f64::from(i)), S::fmi2OK);
            fingerprint(&fmu)
        })
        .collect();
    // Back in time in memory, and the same future.
    assert_eq!(fmu.set_state(s), S::fmi2OK);
    for (i, e) in expected.iter().enumerate() {
        assert_eq!(fmu.step(fmu.time(), 0.1 + 0.01 * i as f64), S::fmi2OK);
        assert_eq!(&fingerprint(&fmu), e);
    }
    // Serialized into a fresh instance: the same future again.
    let other = Fmu::initialized("other");
    let s2 = other.deserialize(&bytes).unwrap();
    assert_eq!(
        other.serialize(s2),
        bytes,
        "serialization is a bit-exact round trip"
    );
    assert_eq!(other.set_state(s2), S::fmi2OK);
    for (i, e) in expected.iter().enumerate() {
        assert_eq!(other.step(other.time(), 0.1 + 0.01 * i as f64), S::fmi2OK);
        assert_eq!(&fingerprint(&other), e);
    }
    // Overwriting a state in place keeps its handle.
    let mut again = s;
    assert_eq!(
        unsafe { f::get_fmu_state::<Toy>(fmu.c, &mut again) },
        S::fmi2OK
    );
    assert_eq!(again, s);
    // Free: NULL afterwards; NULL and a NULL pointer are fine.
    let mut s = s;
    unsafe {
        assert_eq!(f::free_fmu_state::<Toy>(fmu.c, &mut s), S::fmi2OK);
        assert!(s.is_null());
        assert_eq!(f::free_fmu_state::<Toy>(fmu.c, &mut s), S::fmi2OK);
        assert_eq!(f::free_fmu_state::<Toy>(fmu.c, ptr::null_mut()), S::fmi2OK);
    }
    // s2 is other's: freed with it, never by hand (no leak, no crash).
}

#[test]
fn a_state_from_before_initialization_restores_the_state_machine() {
    let fmu = Fmu::new("phases");
    let s = fmu.get_state();
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.exit(), S::fmi2OK);
    assert_eq!(fmu.set_state(s), S::fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
    assert_eq!(fmu.set_real(&[K_GAIN], &[5.0]), S::fmi2OK);
}

#[test]
fn bad_fmu_state_buffers_and_handles_are_refused_and_change_nothing() {
    let fmu = Fmu::initialized("corrupt");
    assert_eq!(fmu.set_real(&[U], &[1.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    let before = fingerprint(&fmu);

    let mut corrupted = bytes.clone();
    corrupted[bytes.len() / 2] ^= 0x10;
    let foreign = snapshot::encode(
        "{another-model}",
        LayerState {
            state: State::StepComplete,
            last_step: 0,
        },
        &fmu.instance().model.serialize(),
    );
    let cases: [(&[u8], &str); 5] = [
        (&bytes[..bytes.len() - 1], "truncated"),
        (&bytes[..10], "truncated"),
        (&corrupted, "checksum"),
        (&foreign, "another FMU"),
        (b"definitely not a state", "magic"),
    ];
    for (buffer, part) in cases {
        fmu.log.clear();
        assert_eq!(fmu.deserialize(buffer), Err(S::fmi2Error), "{part}");
        assert!(
            fmu.log
                .has(S::fmi2Error, &["fmi2DeSerializeFMUstate", part]),
            "{part}: {}",
            fmu.log.dump()
        );
        assert_eq!(fingerprint(&fmu), before);
    }
    // Over an existing state: refused, and that state is intact.
    let mut target = s;
    unsafe {
        assert_eq!(
            f::de_serialize_fmu_state::<Toy>(
                fmu.c,
                corrupted.as_ptr().cast(),
                corrupted.len(),
                &mut target
            ),
            S::fmi2Error
        );
    }
    assert_eq!(fmu.serialize(s), bytes);
    // A handle this instance never gave out.
    let stranger = Fmu::initialized("stranger");
    let theirs = stranger.get_state();
    assert_eq!(fmu.set_state(theirs), S::fmi2Error);
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2SetFMUstate", "not an FMU state of this instance"]
    ));
    assert_eq!(fmu.set_state(ptr::null_mut()), S::fmi2Error);
    // Wrong buffer size for serialization.
    let mut small = vec![0u8; bytes.len() - 1];
    unsafe {
        assert_eq!(
            f::serialize_fmu_state::<Toy>(fmu.c, s, small.as_mut_ptr().cast(), small.len()),
            S::fmi2Error
        );
    }
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2SerializeFMUstate", "fmi2SerializedFMUstateSize"]
    ));
    assert_eq!(fingerprint(&fmu), before);
    assert_eq!(fmu.state(), State::StepComplete);
}

#[test]
fn reset_returns_every_variable_to_its_start_value() {
    let fresh = Fmu::new("fresh");
    assert_eq!(fresh.enter(), S::fmi2OK);
    let start = fingerprint(&fresh);

    let fmu = Fmu::new("reset");
    assert_eq!(fmu.set_real(&[K_GAIN], &[7.0]), S::fmi2OK);
    assert_eq!(fmu.set_boolean(&[DOUBLED], &[1]), S::fmi2OK);
    assert_eq!(fmu.setup(0.0), S::fmi2OK);
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.exit(), S::fmi2OK);
    assert_eq!(fmu.set_real(&[U, COUNT], &[2.0, 3.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    assert_ne!(fingerprint(&fmu), start);
    assert_eq!(unsafe { f::reset::<Toy>(fmu.c) }, S::fmi2OK);
    assert_eq!(fmu.state(), State::Instantiated);
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fingerprint(&fmu), start);
    assert_eq!(fmu.get_real(&[K_GAIN]).unwrap(), vec![1.0]);
    // The start values are those of the table.
    for v in Toy::variables() {
        let value = match v.value_type {
            ValueType::Real => fmu.get_real(&[v.value_reference]).unwrap()[0],
            ValueType::Boolean => f64::from(fmu.get_boolean(&[v.value_reference]).unwrap()[0]),
            ValueType::Integer => unreachable!("the toy has no Integer variables"),
        };
        assert_eq!(value, v.start, "{}", v.name);
    }
}

#[test]
fn debug_logging_switches_categories_but_never_errors() {
    let fmu = Fmu::initialized("logging");
    assert_eq!(fmu.log.count("logAll"), 1, "{}", fmu.log.dump());
    assert_eq!(fmu.set_real(&[COUNT], &[1.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    assert_eq!(fmu.log.count("logEvents"), 1);
    // Events off.
    let events = CString::new("logEvents").unwrap();
    let list = [events.as_ptr()];
    unsafe {
        assert_eq!(
            f::set_debug_logging::<Toy>(fmu.c, 0, 1, list.as_ptr()),
            S::fmi2OK
        );
    }
    assert_eq!(fmu.set_real(&[COUNT], &[2.0]), S::fmi2OK);
    assert_eq!(fmu.step(fmu.time(), 0.1), S::fmi2OK);
    assert_eq!(fmu.log.count("logEvents"), 1);
    // Everything off: errors still come through.
    unsafe {
        assert_eq!(
            f::set_debug_logging::<Toy>(fmu.c, 0, 0, ptr::null()),
            S::fmi2OK
        );
    }
    fmu.log.clear();
    assert_eq!(fmu.set_real(&[U], &[f64::NAN]), S::fmi2Error);
    assert_eq!(fmu.log.count("logStatusError"), 1);
    // An unknown category is refused and changes nothing.
    let bogus = CString::new("logBogus").unwrap();
    let list = [events.as_ptr(), bogus.as_ptr()];
    unsafe {
        assert_eq!(
            f::set_debug_logging::<Toy>(fmu.c, 1, 2, list.as_ptr()),
            S::fmi2Error
        );
        assert_eq!(
            f::set_debug_logging::<Toy>(fmu.c, 1, 1, ptr::null()),
            S::fmi2Error
        );
    }
    assert!(fmu.log.has(
        S::fmi2Error,
        &["fmi2SetDebugLogging", "logBogus", "logEvents"]
    ));
    assert_eq!(fmu.set_real(&[COUNT], &[3.0]), S::fmi2OK);
    assert_eq!(fmu.step(fmu.time(), 0.1), S::fmi2OK);
    assert_eq!(fmu.log.count("logEvents"), 0);
    assert_eq!(*fmu.log.bad_formats.borrow(), 0);
}

#[test]
fn logging_off_at_instantiation_keeps_errors_only() {
    let (c, log) = Fmu::try_new("off", &guid(), None, false);
    let fmu = Fmu { c, log };
    assert_eq!(fmu.enter(), S::fmi2OK);
    assert_eq!(fmu.exit(), S::fmi2OK);
    assert_eq!(fmu.set_real(&[COUNT], &[1.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2OK);
    assert!(fmu.log.entries.borrow().is_empty(), "{}", fmu.log.dump());
    assert_eq!(fmu.step(0.0, 0.1), S::fmi2Error);
    assert_eq!(fmu.log.count("logStatusError"), 1);
}

#[test]
fn a_model_warning_makes_the_step_a_warning_and_percent_signs_survive() {
    let fmu = Fmu::initialized("warn");
    assert_eq!(fmu.set_real(&[COUNT], &[10.0]), S::fmi2OK);
    assert_eq!(fmu.step(0.0, 0.01), S::fmi2Warning);
    assert!(fmu.log.has(S::fmi2Warning, &["x above 5: 100% odd"]));
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(*fmu.log.bad_formats.borrow(), 0);
}

#[test]
fn two_instances_interleaved_stay_independent() {
    let a = Fmu::initialized("a");
    let b = Fmu::initialized("b");
    let a_alone = Fmu::initialized("a alone");
    assert_eq!(a.set_real(&[U], &[1.0]), S::fmi2OK);
    assert_eq!(a_alone.set_real(&[U], &[1.0]), S::fmi2OK);
    assert_eq!(b.set_real(&[U], &[-5.0]), S::fmi2OK);
    for i in 0..20 {
        let h = 0.05;
        assert_eq!(a.step(a.time(), h), S::fmi2OK);
        assert_eq!(b.step(b.time(), 2.0 * h), S::fmi2OK);
        if i == 10 {
            assert_eq!(b.set_real(&[COUNT], &[1.0]), S::fmi2OK);
            assert_eq!(b.set_real(&[U], &[f64::NAN]), S::fmi2Error);
        }
    }
    for _ in 0..20 {
        assert_eq!(a_alone.step(a_alone.time(), 0.05), S::fmi2OK);
    }
    assert_eq!(fingerprint(&a), fingerprint(&a_alone));
    assert!(b.x() < 0.0 && a.x() > 0.0);
    assert!(a
        .log
        .entries
        .borrow()
        .iter()
        .all(|(s, _, _)| *s != S::fmi2Error));
}

#[test]
fn freeing_an_instance_frees_the_states_it_handed_out() {
    let fmu = Fmu::initialized("free");
    let _s1 = fmu.get_state();
    let _s2 = fmu.get_state();
    assert_eq!(fmu.instance().fmu_state_count(), 2);
    // Dropping frees the instance with both states (Miri/valgrind see no leak).
}
