//! The call-sequence harness of the FoldingWing C API, shared by the fuzz
//! target (`fuzz/fuzz_targets/c_api.rs`, libFuzzer with AddressSanitizer)
//! and by the corpus replay in the test suite (`tests/fuzz_corpus.rs`, a
//! plain `cargo test`).
//!
//! [`run`] reads the input as a program: each byte picks an operation on
//! one of three instance slots, the following bytes its arguments. The
//! operations are every `fmi2*` function, called in any order and with any
//! arguments the standard lets a master pass: NaN, infinities, huge and
//! negative values, unknown value references, type mismatches, NULL where
//! allowed (and NULL arrays with a length, which the FMU must refuse),
//! foreign and freed FMU-state handles, random and forged bytes for
//! fmi2DeSerializeFMUstate. Instance pointers are always live ones or NULL
//! (anything else is undefined behaviour by the standard).
//!
//! The harness keeps its own model of each instance's state, from the
//! standard's state machine (section 4.2.4), and panics when the FMU breaks
//! a rule:
//!
//! - a call that is illegal in the current state, or whose arguments are
//!   invalid (a value out of its documented range, NaN, an unknown value
//!   reference, a step size <= 0, a communication point that is not the
//!   FMU's time, ...), returns fmi2Error and changes nothing (the serialized
//!   FMU state before and after are equal);
//! - a legal call with valid arguments succeeds;
//! - every fmi2Error and fmi2Warning comes with a log message of that
//!   status, in the "%s" format and a declared category; no message reports
//!   a caught panic;
//! - every Real the FMU returns is finite (unless the instance runs from a
//!   forged FMU state that the FMU accepted).
//!
//! The fuzzer adds AddressSanitizer's checks and treats any panic as a crash.

use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr;

use foldingwing::fmi::bindings::*;
use foldingwing::fmi::snapshot;
use foldingwing::fmi::state::State;
use foldingwing::fmi::{Causality, ValueType, Variability, Variable};
use foldingwing::fmu_model::variables::variables;
use foldingwing::master::{Fmu, Instance, Options, Status};

/// At most this many instance slots.
const SLOTS: usize = 3;
/// At most this many fmi2DoStep calls per input, so that an execution
/// stays short.
const STEP_BUDGET: usize = 96;
/// Largest legal step the harness takes, s.
const MAX_STEP: f64 = 0.02;

// ---- reading the input -----------------------------------------------------

/// The input, read from the front; zeros once it is used up.
struct Input<'a> {
    data: &'a [u8],
    at: usize,
}

impl Input<'_> {
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    fn u64(&mut self) -> u64 {
        u64::from(self.u32()) | (u64::from(self.u32()) << 32)
    }

    /// A fraction in [0, 1].
    fn fraction(&mut self) -> f64 {
        f64::from(self.u16()) / f64::from(u16::MAX)
    }

    fn pick<T: Copy>(&mut self, options: &[T]) -> T {
        options[usize::from(self.u8()) % options.len()]
    }

    /// Up to `max` bytes.
    fn bytes(&mut self, max: usize) -> Vec<u8> {
        let n = usize::from(self.u8()) % (max + 1);
        (0..n).map(|_| self.u8()).collect()
    }

    /// A short string without NUL bytes.
    fn text(&mut self) -> String {
        let choices = [
            "",
            "file:///tmp",
            "file:///nonexistent/resources",
            "file://localhost/tmp/",
            "file://otherhost/tmp",
            "http://example.com/",
            "relative/path",
            "/tmp",
            "file:///tmp/%zz",
            "file:///tmp/%00x",
            "%s%s%n%s",
            "logEvents",
            "logStatusWarning",
            "logStatusError",
            "logAll",
        ];
        if self.bool() {
            self.pick(&choices).to_string()
        } else {
            let raw = self.bytes(24);
            raw.into_iter()
                .map(|b| if b == 0 { 'x' } else { char::from(b) })
                .collect()
        }
    }

    /// A C string: `text`, or raw bytes that need not be UTF-8.
    fn c_text(&mut self) -> CString {
        if self.u8() % 4 == 0 {
            let raw: Vec<u8> = self.bytes(24).into_iter().map(|b| b.max(1)).collect();
            CString::new(raw).expect("no NUL bytes")
        } else {
            CString::new(self.text()).expect("no NUL bytes")
        }
    }
}

/// The next double below `x` (finite `x`).
fn next_below(x: f64) -> f64 {
    if x == 0.0 {
        -f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

fn next_above(x: f64) -> f64 {
    -next_below(-x)
}

/// A double of any kind: special values, the ends of `v`'s range and the
/// doubles just outside them, values inside, raw bits.
fn real_for(input: &mut Input, v: Option<&Variable>) -> f64 {
    let (min, max, start) = v.map_or((f64::NEG_INFINITY, f64::INFINITY, 0.0), |v| {
        (v.min, v.max, v.start)
    });
    let finite = |x: f64, or: f64| if x.is_finite() { x } else { or };
    match input.u8() % 20 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => -0.0,
        4 => 0.0,
        5 => f64::MAX,
        6 => -f64::MAX,
        7 => f64::MIN_POSITIVE,
        8 => f64::from_bits(1),
        9 => finite(min, -1e300),
        10 => finite(max, 1e300),
        11 => next_below(finite(min, -f64::MAX)),
        12 => next_above(finite(max, f64::MAX)),
        13 => f64::from_bits(input.u64()),
        14 => -1.0 - input.fraction() * 1e3,
        // Inside the range: most values a master sends are legal.
        _ => {
            let (lo, hi) = (finite(min, start - 1e3), finite(max, start + 1e3));
            // Mostly the moderate part of a wide range, where runs are short.
            let f = input.fraction();
            let x = if input.bool() {
                lo + f * (hi - lo)
            } else {
                start + f * f * (hi - start).min(10.0 * start.abs().max(1.0))
            };
            x.clamp(lo, hi)
        }
    }
}

// ---- the harness's model of an instance ------------------------------------

/// What the standard allows, as the harness knows it (the table of section
/// 4.2.4, written out here independently of the FMU's own).
mod allowed {
    use super::State::{self, *};

    pub fn set_debug_logging(s: State) -> bool {
        !matches!(s, Fatal)
    }
    pub fn setup_experiment(s: State) -> bool {
        s == Instantiated
    }
    pub fn enter_initialization_mode(s: State) -> bool {
        s == Instantiated
    }
    pub fn exit_initialization_mode(s: State) -> bool {
        s == InitializationMode
    }
    pub fn terminate(s: State) -> bool {
        matches!(s, StepComplete | StepFailed)
    }
    pub fn reset(s: State) -> bool {
        !matches!(s, StepInProgress | Fatal)
    }
    pub fn fmu_state(s: State) -> bool {
        reset(s)
    }
    pub fn get(s: State) -> bool {
        matches!(
            s,
            InitializationMode | StepComplete | StepFailed | StepCanceled | Terminated | Error
        )
    }
    pub fn set(s: State) -> bool {
        matches!(s, Instantiated | InitializationMode | StepComplete)
    }
    pub fn set_fixed(s: State) -> bool {
        matches!(s, Instantiated | InitializationMode)
    }
    pub fn do_step(s: State) -> bool {
        s == StepComplete
    }
    pub fn status(s: State) -> bool {
        matches!(s, StepComplete | StepInProgress | StepFailed | Terminated)
    }
}

/// An FMU state handle an instance gave out.
struct Handle {
    ptr: fmi2FMUstate,
    /// The instance state it holds, if known.
    state: Option<State>,
    /// Whether its bytes came from this FMU (not forged by the harness).
    trusted: bool,
}

/// One live instance and what the harness knows of it.
struct Slot<'f> {
    instance: Instance<'f>,
    /// The instance's state; `None` when the harness cannot tell.
    state: Option<State>,
    has_logger: bool,
    handles: Vec<Handle>,
    /// Runs from a forged FMU state the FMU accepted: its values may be odd.
    tainted: bool,
}

/// What the harness expects of a call.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    Error,
    Success,
    /// Either; an error must still change nothing unless `may_fail_inside`.
    Any,
}

/// The whole run.
struct Harness<'f> {
    fmu: &'f Fmu,
    api: Api,
    slots: Vec<Option<Slot<'f>>>,
    /// Serialized FMU states seen, to feed fmi2DeSerializeFMUstate.
    saved: Vec<Vec<u8>>,
    steps: usize,
    guid: String,
    /// FW_FUZZ_TRACE set: print each call and its status (to read a crash).
    trace: bool,
}

use foldingwing::master::Api;

fn variable(vr: u32) -> Option<&'static Variable> {
    variables().iter().find(|v| v.value_reference == vr)
}

/// A value reference: mostly one of the table's, sometimes none.
fn value_reference(input: &mut Input, kind: ValueType) -> u32 {
    let table = variables();
    match input.u8() % 8 {
        0 => input.u32(),
        1 => input.pick(&[u32::MAX, 9999, 99, 228, 300]),
        2 => table[usize::from(input.u8()) % table.len()].value_reference,
        _ => {
            let of: Vec<u32> = table
                .iter()
                .filter(|v| v.value_type == kind)
                .map(|v| v.value_reference)
                .collect();
            of[usize::from(input.u8()) % of.len()]
        }
    }
}

fn is_error(s: Status) -> bool {
    s == Status::Error
}

impl<'f> Harness<'f> {
    fn new(fmu: &'f Fmu) -> Self {
        Harness {
            fmu,
            api: *fmu.api(),
            slots: (0..SLOTS).map(|_| None).collect(),
            saved: Vec::new(),
            steps: 0,
            guid: fmu.guid().to_string(),
            trace: std::env::var_os("FW_FUZZ_TRACE").is_some(),
        }
    }

    /// The serialized FMU state of slot `k` (fmi2GetFMUstate into a fresh
    /// handle, serialized, freed), or `None` where FMU states are illegal.
    fn state_bytes(&self, k: usize) -> Option<Vec<u8>> {
        let slot = self.slots[k].as_ref()?;
        let c = slot.instance.component();
        let mut s: fmi2FMUstate = ptr::null_mut();
        unsafe {
            if (self.api.get_fmu_state)(c, &mut s) != fmi2Status::fmi2OK {
                return None;
            }
            let mut size = 0usize;
            let ok = (self.api.serialized_fmu_state_size)(c, s, &mut size) == fmi2Status::fmi2OK;
            let mut bytes = vec![0u8; size];
            let ok = ok
                && (self.api.serialize_fmu_state)(c, s, bytes.as_mut_ptr().cast(), size)
                    == fmi2Status::fmi2OK;
            assert_eq!(
                (self.api.free_fmu_state)(c, &mut s),
                fmi2Status::fmi2OK,
                "fmi2FreeFMUstate of a fresh state"
            );
            assert!(ok, "fmi2SerializeFMUstate of a fresh state failed");
            Some(bytes)
        }
    }

    /// Runs one call on slot `k` and checks it: the status against
    /// `expect`, its log messages, and that a refusal changed nothing.
    /// `may_fail_inside`: an fmi2Error may come from the model and move the
    /// instance to the error state (the harness then knows it is there).
    fn check(
        &mut self,
        k: usize,
        what: &str,
        expect: Expect,
        may_fail_inside: bool,
        call: impl FnOnce(fmi2Component) -> fmi2Status,
    ) -> Status {
        let (c, logged_before) = {
            let slot = self.slots[k].as_ref().expect("a live slot");
            (slot.instance.component(), slot.instance.log().len())
        };
        let before = self.state_bytes(k);
        let status = Status::from_raw(call(c));
        if self.trace {
            eprintln!(
                "slot {k} ({:?}): {what} -> {status} (expected {expect:?})",
                self.state_of(k)
            );
        }
        let slot = self.slots[k].as_mut().expect("a live slot");
        let log = slot.instance.log();
        let new = &log[logged_before.min(log.len())..];
        for e in new {
            assert!(
                e.expanded,
                "{what}: a message with a format other than %s: {e:?}"
            );
            assert!(
                ["logEvents", "logStatusWarning", "logStatusError", "logAll"]
                    .contains(&e.category.as_str()),
                "{what}: undeclared category {e:?}"
            );
            assert!(
                !e.message.contains("panic"),
                "{what}: the FMU caught a panic: {}",
                e.message
            );
        }
        assert!(
            !matches!(status, Status::Fatal | Status::Pending),
            "{what}: {status}"
        );
        if slot.has_logger && matches!(status, Status::Error | Status::Warning) {
            assert!(
                new.iter().any(|e| e.status == status),
                "{what} returned {status} without a message of that status; logged: {new:?}"
            );
        }
        match expect {
            Expect::Error => assert_eq!(
                status,
                Status::Error,
                "{what} should have been refused; logged: {new:?}"
            ),
            Expect::Success => assert!(
                matches!(status, Status::Ok | Status::Warning),
                "{what} should have succeeded but returned {status}; logged: {new:?}"
            ),
            Expect::Any => {}
        }
        if is_error(status) {
            if may_fail_inside && expect != Expect::Error {
                // A failure inside the model: the instance is in the error
                // state, or (a refusal after all) where it was.
                let refused = before.is_some() && self.state_bytes(k) == before;
                if !refused {
                    self.slots[k].as_mut().unwrap().state = Some(State::Error);
                }
            } else if let Some(before) = before {
                assert_eq!(
                    self.state_bytes(k).as_ref(),
                    Some(&before),
                    "{what} was refused but changed the instance"
                );
            }
        }
        status
    }

    fn live(&self) -> Vec<usize> {
        (0..SLOTS).filter(|&k| self.slots[k].is_some()).collect()
    }

    /// A live slot chosen by the input, if any.
    fn some_slot(&self, input: &mut Input) -> Option<usize> {
        let live = self.live();
        (!live.is_empty()).then(|| live[usize::from(input.u8()) % live.len()])
    }

    fn state_of(&self, k: usize) -> Option<State> {
        self.slots[k].as_ref().and_then(|s| s.state)
    }

    /// `Expect::Error` if the harness knows the call is illegal now, else
    /// `legal_then`.
    fn legal(&self, k: usize, rule: fn(State) -> bool, legal_then: Expect) -> Expect {
        match self.state_of(k) {
            Some(s) if !rule(s) => Expect::Error,
            Some(_) => legal_then,
            None => Expect::Any,
        }
    }

    fn set_state(&mut self, k: usize, state: State) {
        if let Some(slot) = self.slots[k].as_mut() {
            slot.state = Some(state);
        }
    }

    /// After a call that succeeded: the state the standard moves to.
    fn moved_to(&mut self, k: usize, status: Status, state: State) {
        if matches!(status, Status::Ok | Status::Warning) && self.state_of(k).is_some() {
            self.set_state(k, state);
        }
    }

    // ---- the operations ----------------------------------------------------

    fn instantiate(&mut self, input: &mut Input) {
        let k = usize::from(input.u8()) % SLOTS;
        self.slots[k] = None; // frees the instance there, with its states
        let options = Options {
            logging_on: input.bool(),
            logger: input.u8() % 8 != 0,
            guid: None,
            resource_uri: input.bool().then(|| input.text()),
        };
        let name = input.text();
        let instance = self
            .fmu
            .instantiate_with(&name, &options)
            .unwrap_or_else(|e| panic!("fmi2Instantiate with valid arguments failed: {e}"));
        for e in instance.log() {
            assert!(
                e.status != Status::Error,
                "fmi2Instantiate succeeded but logged an error: {e:?}"
            );
        }
        self.slots[k] = Some(Slot {
            instance,
            state: Some(State::Instantiated),
            has_logger: options.logger,
            handles: Vec::new(),
            tainted: false,
        });
    }

    /// fmi2Instantiate with an argument it must refuse: NULL back.
    fn instantiate_refused(&mut self, input: &mut Input) {
        let name = input.c_text();
        let guid = CString::new(self.guid.clone()).unwrap();
        let other_guid = input.c_text();
        let functions = fmi2CallbackFunctions::default();
        let which = input.u8() % 5;
        let c = unsafe {
            match which {
                0 => (self.api.instantiate)(
                    ptr::null(),
                    fmi2Type::fmi2CoSimulation,
                    guid.as_ptr(),
                    ptr::null(),
                    &functions,
                    0,
                    1,
                ),
                1 => (self.api.instantiate)(
                    name.as_ptr(),
                    fmi2Type(input.u32() | 2),
                    guid.as_ptr(),
                    ptr::null(),
                    &functions,
                    0,
                    1,
                ),
                2 => (self.api.instantiate)(
                    name.as_ptr(),
                    fmi2Type::fmi2ModelExchange,
                    guid.as_ptr(),
                    ptr::null(),
                    &functions,
                    0,
                    1,
                ),
                3 => {
                    let g = if other_guid.as_bytes() == guid.as_bytes() {
                        c"{wrong}".as_ptr()
                    } else {
                        other_guid.as_ptr()
                    };
                    let g = if input.bool() { ptr::null() } else { g };
                    (self.api.instantiate)(
                        name.as_ptr(),
                        fmi2Type::fmi2CoSimulation,
                        g,
                        ptr::null(),
                        &functions,
                        0,
                        1,
                    )
                }
                _ => (self.api.instantiate)(
                    name.as_ptr(),
                    fmi2Type::fmi2CoSimulation,
                    guid.as_ptr(),
                    ptr::null(),
                    ptr::null(),
                    0,
                    1,
                ),
            }
        };
        if !c.is_null() {
            unsafe { (self.api.free_instance)(c) };
            panic!("fmi2Instantiate accepted a bad argument (case {which})");
        }
        // With a logger, the refusal is logged.
        if which < 4 {
            let wing = self.fmu.instantiate_with(
                "x",
                &Options {
                    guid: Some("{wrong}".into()),
                    ..Options::default()
                },
            );
            match wing {
                Err(foldingwing::master::Error::Call {
                    message: Some(m), ..
                }) => assert!(m.contains("fmi2Instantiate"), "{m}"),
                other => panic!("a wrong GUID gave {other:?}"),
            }
        }
    }

    fn free(&mut self, input: &mut Input) {
        let k = usize::from(input.u8()) % SLOTS;
        self.slots[k] = None;
    }

    fn setup_experiment(&mut self, input: &mut Input, k: usize) {
        let tolerance_defined = input.u8() as i32 % 3;
        let tolerance = real_for(input, None);
        let start = if input.bool() {
            input.pick(&[0.0, 1.0, -1.0, 1e6])
        } else {
            real_for(input, None)
        };
        let stop_defined = input.u8() as i32 % 3;
        let stop = if input.bool() {
            start + 1.0
        } else {
            real_for(input, None)
        };
        let bad = !start.is_finite() || (stop_defined != 0 && !(stop.is_finite() && stop >= start));
        let expect = self.legal(
            k,
            allowed::setup_experiment,
            if bad { Expect::Error } else { Expect::Success },
        );
        let api = self.api;
        self.check(k, "fmi2SetupExperiment", expect, false, |c| unsafe {
            (api.setup_experiment)(c, tolerance_defined, tolerance, start, stop_defined, stop)
        });
    }

    fn enter(&mut self, k: usize) {
        let expect = self.legal(k, allowed::enter_initialization_mode, Expect::Success);
        let api = self.api;
        let s = self.check(
            k,
            "fmi2EnterInitializationMode",
            expect,
            false,
            |c| unsafe { (api.enter_initialization_mode)(c) },
        );
        self.moved_to(k, s, State::InitializationMode);
    }

    fn exit(&mut self, k: usize) {
        // Legal, it may still fail: parameters inconsistent across ranges.
        let expect = self.legal(k, allowed::exit_initialization_mode, Expect::Any);
        let api = self.api;
        let s = self.check(k, "fmi2ExitInitializationMode", expect, true, |c| unsafe {
            (api.exit_initialization_mode)(c)
        });
        self.moved_to(k, s, State::StepComplete);
    }

    fn terminate(&mut self, k: usize) {
        let expect = self.legal(k, allowed::terminate, Expect::Success);
        let api = self.api;
        let s = self.check(k, "fmi2Terminate", expect, false, |c| unsafe {
            (api.terminate)(c)
        });
        self.moved_to(k, s, State::Terminated);
    }

    fn reset(&mut self, k: usize) {
        let expect = self.legal(k, allowed::reset, Expect::Success);
        let api = self.api;
        let s = self.check(k, "fmi2Reset", expect, true, |c| unsafe { (api.reset)(c) });
        if matches!(s, Status::Ok | Status::Warning) {
            let slot = self.slots[k].as_mut().unwrap();
            slot.state = Some(State::Instantiated);
            slot.tainted = false;
        }
    }

    /// Whether setting `vr` to `value` must be refused now (`Some(true)`),
    /// must be accepted (`Some(false)`), or may go either way (`None`).
    fn set_real_refused(&self, k: usize, vr: u32, value: f64) -> Option<bool> {
        let Some(v) = variable(vr) else {
            return Some(true);
        };
        if v.value_type != ValueType::Real || v.causality == Causality::Output {
            return Some(true);
        }
        if !(value.is_finite() && value >= v.min && value <= v.max) {
            return Some(true);
        }
        let state = self.state_of(k)?;
        let settable = if v.causality == Causality::Parameter && v.variability == Variability::Fixed
        {
            allowed::set_fixed(state)
        } else {
            allowed::set(state)
        };
        if !settable {
            return Some(true);
        }
        // The cumulative impulse may not decrease: the harness does not
        // track its value.
        if v.name == "impulse" {
            return None;
        }
        Some(false)
    }

    fn set_real(&mut self, input: &mut Input, k: usize) {
        let n = usize::from(input.u8() % 5);
        let mut vrs = Vec::with_capacity(n);
        let mut values = Vec::with_capacity(n);
        for _ in 0..n {
            let vr = value_reference(input, ValueType::Real);
            vrs.push(vr);
            values.push(real_for(input, variable(vr)));
        }
        let mut verdicts: Vec<Option<bool>> = vrs
            .iter()
            .zip(&values)
            .map(|(&vr, &x)| self.set_real_refused(k, vr, x))
            .collect();
        let mut sorted = vrs.clone();
        sorted.sort_unstable();
        if sorted.windows(2).any(|w| w[0] == w[1]) {
            verdicts.push(Some(true));
        }
        let null_arrays = n > 0 && input.u8() % 16 == 0;
        let expect = if null_arrays || verdicts.contains(&Some(true)) {
            Expect::Error
        } else if verdicts.contains(&None) {
            Expect::Any
        } else {
            Expect::Success
        };
        let expect = self.legal(k, allowed::set, expect);
        if self.trace {
            let named: Vec<String> = vrs
                .iter()
                .zip(&values)
                .map(|(vr, x)| format!("{} = {x:e}", variable(*vr).map_or("?", |v| v.name)))
                .collect();
            eprintln!("fmi2SetReal({})", named.join(", "));
        }
        let api = self.api;
        self.check(k, "fmi2SetReal", expect, false, |c| unsafe {
            if null_arrays {
                (api.set_real)(c, ptr::null(), n, ptr::null())
            } else {
                (api.set_real)(c, vrs.as_ptr(), n, values.as_ptr())
            }
        });
    }

    fn set_boolean(&mut self, input: &mut Input, k: usize) {
        let n = usize::from(input.u8() % 4);
        let vrs: Vec<u32> = (0..n)
            .map(|_| value_reference(input, ValueType::Boolean))
            .collect();
        let values: Vec<fmi2Boolean> = (0..n)
            .map(|_| {
                if input.bool() {
                    input.u32() as i32
                } else {
                    i32::from(input.bool())
                }
            })
            .collect();
        let state = self.state_of(k);
        let mut refused = false;
        for &vr in &vrs {
            match variable(vr) {
                Some(v)
                    if v.value_type == ValueType::Boolean && v.causality != Causality::Output =>
                {
                    if let Some(s) = state {
                        let fixed = v.causality == Causality::Parameter
                            && v.variability == Variability::Fixed;
                        refused |= !(if fixed {
                            allowed::set_fixed(s)
                        } else {
                            allowed::set(s)
                        });
                    }
                }
                _ => refused = true,
            }
        }
        let mut sorted = vrs.clone();
        sorted.sort_unstable();
        refused |= sorted.windows(2).any(|w| w[0] == w[1]);
        let expect = self.legal(
            k,
            allowed::set,
            if refused {
                Expect::Error
            } else {
                Expect::Success
            },
        );
        let api = self.api;
        self.check(k, "fmi2SetBoolean", expect, false, |c| unsafe {
            (api.set_boolean)(c, vrs.as_ptr(), n, values.as_ptr())
        });
    }

    fn get(&mut self, input: &mut Input, k: usize) {
        let boolean = input.bool();
        let kind = if boolean {
            ValueType::Boolean
        } else {
            ValueType::Real
        };
        let n = usize::from(input.u8() % 6);
        let vrs: Vec<u32> = (0..n).map(|_| value_reference(input, kind)).collect();
        let known = vrs
            .iter()
            .all(|&vr| variable(vr).is_some_and(|v| v.value_type == kind));
        let null_output = n > 0 && input.u8() % 16 == 0;
        let expect = self.legal(
            k,
            allowed::get,
            if known && !null_output {
                Expect::Success
            } else {
                Expect::Error
            },
        );
        let api = self.api;
        let mut reals = vec![f64::NAN; n];
        let mut bools = vec![-7; n];
        let what = if boolean {
            "fmi2GetBoolean"
        } else {
            "fmi2GetReal"
        };
        let s = self.check(k, what, expect, false, |c| unsafe {
            match (boolean, null_output) {
                (true, true) => (api.get_boolean)(c, vrs.as_ptr(), n, ptr::null_mut()),
                (false, true) => (api.get_real)(c, vrs.as_ptr(), n, ptr::null_mut()),
                (true, false) => (api.get_boolean)(c, vrs.as_ptr(), n, bools.as_mut_ptr()),
                (false, false) => (api.get_real)(c, vrs.as_ptr(), n, reals.as_mut_ptr()),
            }
        });
        if s == Status::Ok {
            if boolean {
                assert!(
                    bools.iter().all(|&b| b == 0 || b == 1),
                    "fmi2GetBoolean gave {bools:?}"
                );
            } else if !self.slots[k].as_ref().unwrap().tainted {
                for (vr, x) in vrs.iter().zip(&reals) {
                    assert!(
                        x.is_finite(),
                        "fmi2GetReal: {} = {x}",
                        variable(*vr).map_or("?", |v| v.name)
                    );
                }
            }
        }
    }

    /// Every Real finite, when the harness can ask.
    fn all_finite(&self, k: usize) {
        let slot = self.slots[k].as_ref().unwrap();
        if slot.tainted || !slot.state.is_some_and(allowed::get) {
            return;
        }
        for v in variables()
            .iter()
            .filter(|v| v.value_type == ValueType::Real)
        {
            let mut x = f64::NAN;
            let s = unsafe {
                (self.api.get_real)(slot.instance.component(), &v.value_reference, 1, &mut x)
            };
            assert_eq!(s, fmi2Status::fmi2OK, "fmi2GetReal({})", v.name);
            assert!(x.is_finite(), "{} = {x}", v.name);
        }
    }

    /// fmi2Get/SetInteger on the table's Integer variables (fixed
    /// parameters: `aeroelastic.modes`, `aeroelastic.folded_modes`) or on
    /// any value reference, and fmi2Get/SetString (this FMU has no String
    /// variables: refused unless empty).
    fn integer_and_string(&mut self, input: &mut Input, k: usize) {
        let n = usize::from(input.u8() % 3);
        let integers: Vec<&Variable> = variables()
            .iter()
            .filter(|v| v.value_type == ValueType::Integer)
            .collect();
        let vrs: Vec<u32> = (0..n)
            .map(|_| {
                let r = input.u32();
                if r % 4 != 0 && !integers.is_empty() {
                    integers[(r / 4) as usize % integers.len()].value_reference
                } else {
                    r % 300
                }
            })
            .collect();
        let which = input.u8() % 4;
        let ints: Vec<i32> = (0..n)
            .map(|i| match input.u8() % 6 {
                0 => input.u32() as i32,
                1 => -1,
                2 => i32::MAX,
                // Mostly inside the variable's range.
                _ => variable(vrs[i]).map_or(0, |v| {
                    let (lo, hi) = (v.min.max(-1e6) as i64, v.max.min(1e6) as i64);
                    (lo + i64::from(input.u16()) % (hi - lo + 1).max(1)) as i32
                }),
            })
            .collect();
        let state = self.state_of(k);
        let integer = |vr: u32| variable(vr).filter(|v| v.value_type == ValueType::Integer);
        let mut sorted = vrs.clone();
        sorted.sort_unstable();
        let repeated = sorted.windows(2).any(|w| w[0] == w[1]);
        let (rule, refused): (fn(State) -> bool, bool) = match which {
            0 => (allowed::get, vrs.iter().any(|&vr| integer(vr).is_none())),
            2 => (
                allowed::set,
                repeated
                    || vrs.iter().zip(&ints).any(|(&vr, &x)| match integer(vr) {
                        Some(v) => {
                            let fixed = v.causality == Causality::Parameter
                                && v.variability == Variability::Fixed;
                            let settable = state.is_none_or(|s| {
                                if fixed {
                                    allowed::set_fixed(s)
                                } else {
                                    allowed::set(s)
                                }
                            });
                            !(settable && f64::from(x) >= v.min && f64::from(x) <= v.max)
                        }
                        None => true,
                    }),
            ),
            1 => (allowed::get, n > 0),
            _ => (allowed::set, n > 0),
        };
        let expect = self.legal(
            k,
            rule,
            if refused {
                Expect::Error
            } else {
                Expect::Success
            },
        );
        let api = self.api;
        let mut got = vec![i32::MIN; n];
        let mut strings: Vec<fmi2String> = vec![ptr::null(); n];
        let text = c"text";
        let inputs: Vec<fmi2String> = vec![text.as_ptr(); n];
        let what = [
            "fmi2GetInteger",
            "fmi2GetString",
            "fmi2SetInteger",
            "fmi2SetString",
        ][usize::from(which)];
        let status = self.check(k, what, expect, false, |c| unsafe {
            match which {
                0 => (api.get_integer)(c, vrs.as_ptr(), n, got.as_mut_ptr()),
                1 => (api.get_string)(c, vrs.as_ptr(), n, strings.as_mut_ptr()),
                2 => (api.set_integer)(c, vrs.as_ptr(), n, ints.as_ptr()),
                _ => (api.set_string)(c, vrs.as_ptr(), n, inputs.as_ptr()),
            }
        });
        if which == 0 && status == Status::Ok {
            for (&vr, &x) in vrs.iter().zip(&got) {
                let v = integer(vr).expect("accepted");
                assert!(
                    f64::from(x) >= v.min && f64::from(x) <= v.max,
                    "fmi2GetInteger: {} = {x} outside its range",
                    v.name
                );
            }
        }
    }

    /// The FMU's time, when it can be asked.
    fn time(&self, k: usize) -> Option<f64> {
        let slot = self.slots[k].as_ref()?;
        let mut t = f64::NAN;
        let s = unsafe {
            (self.api.get_real_status)(
                slot.instance.component(),
                fmi2StatusKind::fmi2LastSuccessfulTime,
                &mut t,
            )
        };
        (s == fmi2Status::fmi2OK).then_some(t)
    }

    fn do_step(&mut self, input: &mut Input, k: usize) {
        if self.steps >= STEP_BUDGET {
            return;
        }
        self.steps += 1;
        let h = match input.u8() % 12 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => 0.0,
            3 => -1e-3,
            4 => -0.0,
            5 => f64::MIN_POSITIVE,
            _ => {
                input.pick(&[1e-6, 1e-5, 1e-4, 1e-3, 2e-3, 5e-3, 1e-2])
                    * (1.0 + input.fraction()).min(MAX_STEP / 1e-2)
            }
        };
        let now = self.time(k);
        let t = match (input.u8() % 8, now) {
            (0, _) => f64::NAN,
            (1, Some(t)) => t + t.abs().max(1.0) * 1e-6,
            (2, Some(t)) => t - t.abs().max(1.0) * 1e-3,
            (3, _) => -f64::INFINITY,
            (_, Some(t)) => t,
            (_, None) => 0.0,
        };
        let valid_args = h.is_finite()
            && h > 0.0
            && now.is_some_and(|n| (t - n).abs() <= 1e-9 * n.abs().max(1.0));
        let expect = match self.state_of(k) {
            Some(s) if !allowed::do_step(s) => Expect::Error,
            Some(_) if !valid_args => Expect::Error,
            Some(_) => Expect::Any,
            None => Expect::Any,
        };
        let no_prior = input.u8() as i32 % 3;
        let api = self.api;
        let s = self.check(k, "fmi2DoStep", expect, valid_args, |c| unsafe {
            (api.do_step)(c, t, h, no_prior)
        });
        if s == Status::Discard {
            self.set_state(k, State::StepFailed);
        }
        if matches!(s, Status::Ok | Status::Warning) {
            if let Some(after) = self.time(k) {
                let slot = self.slots[k].as_ref().unwrap();
                assert!(
                    slot.tainted || after >= t,
                    "the time went back from {t} to {after}"
                );
            }
            self.all_finite(k);
        }
    }

    /// A stretch of ordinary steps, to get deep into a deployment.
    fn run_stretch(&mut self, input: &mut Input, k: usize) {
        let n = usize::from(input.u8() % 24) + 1;
        let h = input.pick(&[1e-3, 2e-3, 5e-3]);
        for _ in 0..n {
            if self.steps >= STEP_BUDGET || self.state_of(k) != Some(State::StepComplete) {
                return;
            }
            self.steps += 1;
            let Some(t) = self.time(k) else { return };
            let api = self.api;
            let s = self.check(k, "fmi2DoStep", Expect::Any, true, |c| unsafe {
                (api.do_step)(c, t, h, 0)
            });
            if s == Status::Discard {
                self.set_state(k, State::StepFailed);
            }
            if matches!(s, Status::Ok | Status::Warning) {
                self.all_finite(k);
            } else {
                return;
            }
        }
    }

    /// A handle value: one of slot `k`'s, another slot's, or garbage.
    fn handle(&self, input: &mut Input, k: usize) -> (fmi2FMUstate, Option<usize>) {
        let own = &self.slots[k].as_ref().unwrap().handles;
        match input.u8() % 6 {
            0 => (ptr::null_mut(), None),
            1 => ((input.u64() as usize) as fmi2FMUstate, None),
            2 => {
                // Another live slot's handle.
                for j in self.live() {
                    if j != k {
                        if let Some(h) = self.slots[j].as_ref().unwrap().handles.first() {
                            return (h.ptr, None);
                        }
                    }
                }
                (8usize as fmi2FMUstate, None)
            }
            _ if !own.is_empty() => {
                let i = usize::from(input.u8()) % own.len();
                (own[i].ptr, Some(i))
            }
            _ => (16usize as fmi2FMUstate, None),
        }
    }

    fn fmu_state(&mut self, input: &mut Input, k: usize) {
        let api = self.api;
        let op = input.u8() % 6;
        let (handle, index) = self.handle(input, k);
        let legal = self.state_of(k).map(allowed::fmu_state);
        let expect = |valid: bool| match legal {
            Some(false) => Expect::Error,
            Some(true) if valid => Expect::Success,
            Some(true) => Expect::Error,
            None => Expect::Any,
        };
        match op {
            // fmi2GetFMUstate, new or over one of the instance's.
            0 => {
                let over = input.bool();
                let mut s = if over { handle } else { ptr::null_mut() };
                let valid = !over || handle.is_null() || index.is_some();
                let status = self.check(k, "fmi2GetFMUstate", expect(valid), false, |c| unsafe {
                    (api.get_fmu_state)(c, &mut s)
                });
                if status == Status::Ok {
                    assert!(!s.is_null(), "fmi2GetFMUstate gave NULL");
                    let state = self.state_of(k);
                    let slot = self.slots[k].as_mut().unwrap();
                    let trusted = !slot.tainted;
                    match slot.handles.iter_mut().find(|h| h.ptr == s) {
                        Some(h) => {
                            h.state = state;
                            h.trusted = trusted;
                        }
                        None => slot.handles.push(Handle {
                            ptr: s,
                            state,
                            trusted,
                        }),
                    }
                }
            }
            // fmi2SetFMUstate.
            1 => {
                // A handle of forged bytes holds model bytes the FMU may refuse.
                let own = index.map(|i| self.slots[k].as_ref().unwrap().handles[i].trusted);
                let e = match (legal, own) {
                    (Some(true), Some(false)) => Expect::Any,
                    _ => expect(own.is_some()),
                };
                let status = self.check(k, "fmi2SetFMUstate", e, false, |c| unsafe {
                    (api.set_fmu_state)(c, handle)
                });
                if status == Status::Ok {
                    let slot = self.slots[k].as_mut().unwrap();
                    let h = &slot.handles[index.expect("only its own handles are accepted")];
                    slot.state = h.state;
                    slot.tainted = !h.trusted;
                }
            }
            // fmi2FreeFMUstate; NULL and a pointer to NULL are fine.
            2 => {
                let null_pointer = input.u8() % 8 == 0;
                let mut s = handle;
                let valid = null_pointer || handle.is_null() || index.is_some();
                let status = self.check(k, "fmi2FreeFMUstate", expect(valid), false, |c| unsafe {
                    (api.free_fmu_state)(
                        c,
                        if null_pointer {
                            ptr::null_mut()
                        } else {
                            &mut s
                        },
                    )
                });
                if status == Status::Ok && !null_pointer {
                    assert!(s.is_null(), "fmi2FreeFMUstate left the handle");
                    if let Some(i) = index {
                        self.slots[k].as_mut().unwrap().handles.remove(i);
                    }
                }
            }
            // fmi2SerializedFMUstateSize and fmi2SerializeFMUstate.
            3 => {
                let mut size = 0usize;
                let null_size = input.u8() % 8 == 0;
                let status = self.check(
                    k,
                    "fmi2SerializedFMUstateSize",
                    expect(index.is_some() && !null_size),
                    false,
                    |c| unsafe {
                        (api.serialized_fmu_state_size)(
                            c,
                            handle,
                            if null_size {
                                ptr::null_mut()
                            } else {
                                &mut size
                            },
                        )
                    },
                );
                let wrong = input.u8() % 4 == 0;
                let n = if wrong {
                    size.wrapping_add(usize::from(input.u8()) + 1) % 4096
                } else {
                    size
                };
                let mut bytes = vec![0u8; n];
                let ok = status == Status::Ok && !wrong;
                let serialized = self.check(
                    k,
                    "fmi2SerializeFMUstate",
                    expect(ok && index.is_some()),
                    false,
                    |c| unsafe {
                        (api.serialize_fmu_state)(c, handle, bytes.as_mut_ptr().cast(), n)
                    },
                );
                if serialized == Status::Ok && self.saved.len() < 8 {
                    self.saved.push(bytes);
                }
            }
            // fmi2DeSerializeFMUstate of saved, corrupted, forged or random bytes.
            _ => {
                let (bytes, valid) = self.bytes_to_restore(input);
                let over = input.bool();
                let mut s = if over { handle } else { ptr::null_mut() };
                let target_ok = !over || handle.is_null() || index.is_some();
                let e = match (valid, target_ok) {
                    (_, false) => expect(false),
                    (Some(true), true) => expect(true),
                    (Some(false), true) => expect(false),
                    (None, true) => {
                        if legal == Some(false) {
                            Expect::Error
                        } else {
                            Expect::Any
                        }
                    }
                };
                let status = self.check(k, "fmi2DeSerializeFMUstate", e, false, |c| unsafe {
                    (api.de_serialize_fmu_state)(
                        c,
                        if bytes.is_empty() {
                            ptr::null()
                        } else {
                            bytes.as_ptr().cast::<c_char>()
                        },
                        bytes.len(),
                        &mut s,
                    )
                });
                if status == Status::Ok {
                    let layer = snapshot::decode(&bytes, &self.guid)
                        .expect("the FMU accepted bytes its own decoder refuses")
                        .0;
                    let state = Some(layer.state);
                    let slot = self.slots[k].as_mut().unwrap();
                    let trusted = valid == Some(true);
                    match slot.handles.iter_mut().find(|h| h.ptr == s) {
                        Some(h) => {
                            h.state = state;
                            h.trusted = trusted;
                        }
                        None => slot.handles.push(Handle {
                            ptr: s,
                            state,
                            trusted,
                        }),
                    }
                }
            }
        }
    }

    /// Bytes for fmi2DeSerializeFMUstate and whether the FMU must accept
    /// them (`Some(true)`: bytes it wrote), refuse them (`Some(false)`) or
    /// may do either (`None`: forged with a valid envelope).
    fn bytes_to_restore(&self, input: &mut Input) -> (Vec<u8>, Option<bool>) {
        let saved = (!self.saved.is_empty())
            .then(|| self.saved[usize::from(input.u8()) % self.saved.len()].clone());
        match (input.u8() % 6, saved) {
            (0, Some(b)) => (b, Some(true)),
            (1, Some(mut b)) if !b.is_empty() => {
                // One byte changed: the checksum must catch it.
                let i = usize::from(input.u16()) % b.len();
                let flip = input.u8().max(1);
                b[i] ^= flip;
                (b, Some(false))
            }
            (2, Some(b)) if !b.is_empty() => {
                let n = usize::from(input.u16()) % b.len();
                (b[..n].to_vec(), Some(false))
            }
            (3, Some(b)) => {
                // A valid envelope around changed model bytes and layer state.
                let Ok((layer, model)) = snapshot::decode(&b, &self.guid) else {
                    return (b, Some(true));
                };
                let mut model = model.to_vec();
                for _ in 0..(input.u8() % 4) {
                    if !model.is_empty() {
                        let i = usize::from(input.u16()) % model.len();
                        model[i] = input.u8();
                    }
                }
                if input.u8() % 4 == 0 {
                    model.truncate(usize::from(input.u16()) % (model.len() + 1));
                }
                let mut layer = layer;
                if input.u8() % 4 == 0 {
                    layer.state = State::from_code(input.u8() % 9 + 1).unwrap_or(layer.state);
                    layer.last_step = input.u8() % 3;
                }
                (snapshot::encode(&self.guid, layer, &model), None)
            }
            _ => {
                let b = input.bytes(200);
                let valid = snapshot::decode(&b, &self.guid).is_ok();
                (b, if valid { None } else { Some(false) })
            }
        }
    }

    fn debug_logging(&mut self, input: &mut Input, k: usize) {
        let on = input.u8() as i32 % 3;
        let n = usize::from(input.u8() % 4);
        let owned: Vec<CString> = (0..n).map(|_| input.c_text()).collect();
        let known = owned.iter().all(|n| {
            ["logEvents", "logStatusWarning", "logStatusError", "logAll"]
                .iter()
                .any(|k| k.as_bytes() == n.as_bytes())
        });
        let mut pointers: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let null_element = n > 0 && input.u8() % 8 == 0;
        if null_element {
            pointers[0] = ptr::null();
        }
        let null_array = n > 0 && input.u8() % 8 == 0;
        let expect = self.legal(
            k,
            allowed::set_debug_logging,
            if known && !null_element && !null_array {
                Expect::Success
            } else {
                Expect::Error
            },
        );
        let api = self.api;
        self.check(k, "fmi2SetDebugLogging", expect, false, |c| unsafe {
            (api.set_debug_logging)(
                c,
                on,
                n,
                if null_array {
                    ptr::null()
                } else {
                    pointers.as_ptr()
                },
            )
        });
    }

    fn status(&mut self, input: &mut Input, k: usize) {
        let kind = fmi2StatusKind(input.pick(&[0, 1, 2, 3, 7, u32::MAX]));
        let which = input.u8() % 5;
        let null_out = input.u8() % 8 == 0;
        // Which kind each function answers (the others give fmi2Discard).
        let answers = match which {
            0 => kind == fmi2StatusKind::fmi2DoStepStatus,
            1 => kind == fmi2StatusKind::fmi2LastSuccessfulTime,
            3 => kind == fmi2StatusKind::fmi2Terminated,
            _ => false,
        };
        let expect = self.legal(
            k,
            allowed::status,
            if answers && null_out {
                Expect::Error
            } else {
                Expect::Any
            },
        );
        let api = self.api;
        let (mut st, mut x, mut i, mut b, mut s) = (fmi2Status::fmi2OK, 0.0, 0, 0, ptr::null());
        let status = self.check(k, "fmi2Get*Status", expect, false, |c| unsafe {
            match (which, null_out) {
                (0, false) => (api.get_status)(c, kind, &mut st),
                (0, true) => (api.get_status)(c, kind, ptr::null_mut()),
                (1, false) => (api.get_real_status)(c, kind, &mut x),
                (1, true) => (api.get_real_status)(c, kind, ptr::null_mut()),
                (2, _) => (api.get_integer_status)(c, kind, &mut i),
                (3, false) => (api.get_boolean_status)(c, kind, &mut b),
                (3, true) => (api.get_boolean_status)(c, kind, ptr::null_mut()),
                _ => (api.get_string_status)(c, kind, &mut s),
            }
        });
        if self.state_of(k).is_some_and(allowed::status) {
            let want = if answers && !null_out {
                Status::Ok
            } else if answers {
                Status::Error
            } else {
                Status::Discard
            };
            assert_eq!(
                status, want,
                "fmi2Get*Status (function {which}, kind {})",
                kind.0
            );
        }
        if status == Status::Ok && which == 1 {
            assert!(x.is_finite(), "fmi2LastSuccessfulTime = {x}");
        }
    }

    fn unsupported(&mut self, input: &mut Input, k: usize) {
        let which = input.u8() % 4;
        let api = self.api;
        let vr = [0u32, 200];
        let order = [1, 1];
        let mut out = [0.0; 2];
        let n = usize::from(input.u8() % 3);
        self.check(
            k,
            "an unsupported function",
            Expect::Error,
            false,
            |c| unsafe {
                match which {
                    0 => (api.get_directional_derivative)(
                        c,
                        vr.as_ptr(),
                        n,
                        vr.as_ptr(),
                        n,
                        out.as_ptr(),
                        out.as_mut_ptr(),
                    ),
                    1 => (api.set_real_input_derivatives)(
                        c,
                        vr.as_ptr(),
                        n,
                        order.as_ptr(),
                        out.as_ptr(),
                    ),
                    2 => (api.get_real_output_derivatives)(
                        c,
                        vr.as_ptr(),
                        n,
                        order.as_ptr(),
                        out.as_mut_ptr(),
                    ),
                    _ => (api.cancel_step)(c),
                }
            },
        );
    }

    /// Any function with a NULL instance: fmi2Error (fmi2FreeInstance: nothing).
    fn null_instance(&mut self, input: &mut Input) {
        let api = self.api;
        let c: fmi2Component = ptr::null_mut();
        let mut x = 0.0;
        let mut b = 0;
        let mut s: fmi2FMUstate = ptr::null_mut();
        let mut size = 0usize;
        let mut st = fmi2Status::fmi2OK;
        let vr = [0u32];
        let status = unsafe {
            match input.u8() % 20 {
                0 => {
                    (api.free_instance)(c);
                    fmi2Status::fmi2Error
                }
                1 => (api.set_debug_logging)(c, 1, 0, ptr::null()),
                2 => (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                3 => (api.enter_initialization_mode)(c),
                4 => (api.exit_initialization_mode)(c),
                5 => (api.terminate)(c),
                6 => (api.reset)(c),
                7 => (api.get_real)(c, vr.as_ptr(), 1, &mut x),
                8 => (api.set_real)(c, vr.as_ptr(), 1, &x),
                9 => (api.get_boolean)(c, vr.as_ptr(), 1, &mut b),
                10 => (api.set_boolean)(c, vr.as_ptr(), 1, &b),
                11 => (api.get_fmu_state)(c, &mut s),
                12 => (api.set_fmu_state)(c, s),
                13 => (api.free_fmu_state)(c, &mut s),
                14 => (api.serialized_fmu_state_size)(c, s, &mut size),
                15 => (api.de_serialize_fmu_state)(c, ptr::null(), 0, &mut s),
                16 => (api.do_step)(c, 0.0, 1e-3, 0),
                17 => (api.get_status)(c, fmi2StatusKind::fmi2DoStepStatus, &mut st),
                18 => (api.get_real_status)(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut x),
                _ => (api.cancel_step)(c),
            }
        };
        assert_eq!(status, fmi2Status::fmi2Error, "a call with a NULL instance");
    }
}

/// Runs the input as a call sequence against `fmu` (see the module
/// documentation); panics when the FMU breaks a rule.
pub fn run(fmu: &Fmu, data: &[u8]) {
    let mut input = Input { data, at: 0 };
    let mut harness = Harness::new(fmu);
    // Most inputs start with an instance, so that the fuzzer need not
    // discover fmi2Instantiate first.
    if data.first().is_some_and(|b| b & 0x80 == 0) {
        harness.slots[0] = None;
        let instance = fmu.instantiate("first").expect("fmi2Instantiate");
        harness.slots[0] = Some(Slot {
            instance,
            state: Some(State::Instantiated),
            has_logger: true,
            handles: Vec::new(),
            tainted: false,
        });
    }
    let mut ops = 0;
    while !input.done() && ops < 400 {
        ops += 1;
        let op = input.u8();
        match op % 24 {
            0 => harness.instantiate(&mut input),
            1 => harness.instantiate_refused(&mut input),
            2 => harness.free(&mut input),
            3 => harness.null_instance(&mut input),
            code => {
                let Some(k) = harness.some_slot(&mut input) else {
                    continue;
                };
                match code {
                    4 => harness.setup_experiment(&mut input, k),
                    5 => harness.enter(k),
                    6 => harness.exit(k),
                    7 => harness.terminate(k),
                    8 => harness.reset(k),
                    9..=11 => harness.set_real(&mut input, k),
                    12 => harness.set_boolean(&mut input, k),
                    13 | 14 => harness.get(&mut input, k),
                    15 => harness.integer_and_string(&mut input, k),
                    16 | 17 => harness.do_step(&mut input, k),
                    18 => harness.run_stretch(&mut input, k),
                    19 | 20 => harness.fmu_state(&mut input, k),
                    21 => harness.debug_logging(&mut input, k),
                    22 => harness.status(&mut input, k),
                    _ => harness.unsupported(&mut input, k),
                }
            }
        }
    }
    // Freeing every instance frees the FMU states left with it.
    harness.slots.clear();
}
