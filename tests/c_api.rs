//! libfoldingwing.so driven through its C API as an FMI master drives it:
//! loaded from target/<profile>/ by `foldingwing::master` (libloading),
//! called only through the exported `fmi2*` symbols with the committed
//! bindings' types. The master's safe calls do the ordinary work; its raw
//! function table (`Fmu::api`) makes the calls a safe API cannot express
//! (NULL instances, pointers that are no FMU state).
#![cfg(all(
    feature = "fmi-export",
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

use std::ops::Deref;
use std::ptr;

use foldingwing::fmi::bindings::*;
use foldingwing::fmi::snapshot::{self, LayerState};
use foldingwing::fmi::state::State;
use foldingwing::fmi::{Causality, ValueType, Variable};
use foldingwing::fmu_model::variables::{variables, vr};
use foldingwing::master::{self, FmuState, Instance, Options, Status};

mod common;
use common::library_path;

const OK: Status = Status::Ok;
const ERROR: Status = Status::Error;

/// Communication step, s.
const H: f64 = 1e-3;

fn load() -> master::Fmu {
    master::Fmu::load(library_path()).unwrap_or_else(|e| panic!("{e}"))
}

/// The status a call returned (the master refuses nothing in these tests).
fn st<T>(result: Result<T, master::Error>) -> Status {
    match result {
        Ok(_) => OK,
        Err(master::Error::Call { status, .. }) => status,
        Err(e) => panic!("the master refused the call: {e}"),
    }
}

/// The status of a call that returns one.
fn status(result: Result<Status, master::Error>) -> Status {
    match result {
        Ok(s) => s,
        e => st(e),
    }
}

/// Every message an instance logged is well formed: the "%s" format and a
/// category declared in modelDescription.xml.
fn check_log(instance: &Instance) {
    for e in instance.log() {
        assert!(
            e.expanded,
            "a message with a format other than \"%s\": {e:?}"
        );
        assert!(
            ["logEvents", "logStatusWarning", "logStatusError", "logAll"]
                .contains(&e.category.as_str()),
            "undeclared log category {}",
            e.category
        );
    }
}

fn has(instance: &Instance, status: Status, parts: &[&str]) -> bool {
    instance
        .log()
        .iter()
        .any(|e| e.status == status && parts.iter().all(|p| e.message.contains(p)))
}

fn dump(instance: &Instance) -> String {
    format!("{:#?}", instance.log())
}

// ---- one instance ----------------------------------------------------------

/// A master instance whose log is checked when it is cleared and dropped.
struct Fmu<'a>(Instance<'a>);

impl<'a> Deref for Fmu<'a> {
    type Target = Instance<'a>;
    fn deref(&self) -> &Instance<'a> {
        &self.0
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            check_log(&self.0);
        }
    }
}

fn vrs_of(kind: ValueType) -> Vec<u32> {
    variables()
        .iter()
        .filter(|v| v.value_type == kind)
        .map(|v| v.value_reference)
        .collect()
}

impl<'a> Fmu<'a> {
    fn new(fmu: &'a master::Fmu, name: &str) -> Fmu<'a> {
        Fmu(fmu
            .instantiate(name)
            .unwrap_or_else(|e| panic!("fmi2Instantiate failed: {e}")))
    }

    /// Instantiated, set up at t = 0, `before` applied in initialization
    /// mode, initialized.
    fn initialized(fmu: &'a master::Fmu, name: &str, before: impl Fn(&Fmu)) -> Fmu<'a> {
        let instance = Fmu::new(fmu, name);
        assert_eq!(status(instance.setup_experiment(0.0, None)), OK);
        assert_eq!(status(instance.enter_initialization_mode()), OK);
        before(&instance);
        assert_eq!(
            status(instance.exit_initialization_mode()),
            OK,
            "{}",
            dump(&instance)
        );
        instance
    }

    fn clear(&self) {
        check_log(&self.0);
        self.clear_log();
    }

    fn set_real_status(&self, vrs: &[u32], values: &[f64]) -> Status {
        status(self.set_real(vrs, values))
    }

    fn set_boolean_status(&self, vrs: &[u32], values: &[bool]) -> Status {
        status(self.set_boolean(vrs, values))
    }

    /// Every variable of the table, bit for bit.
    fn fingerprint(&self) -> Vec<u64> {
        let reals = self.get_real(&vrs_of(ValueType::Real)).expect("GetReal");
        let bools = self
            .get_boolean(&vrs_of(ValueType::Boolean))
            .expect("GetBoolean");
        reals
            .iter()
            .map(|v| v.to_bits())
            .chain(bools.iter().map(|b| *b as u64))
            .collect()
    }

    fn now(&self) -> f64 {
        self.time()
            .expect("fmi2GetRealStatus(fmi2LastSuccessfulTime)")
    }

    fn step(&self, t: f64, h: f64) -> Status {
        status(self.do_step(t, h))
    }

    /// `n` steps of H from the current time, asserting each succeeds.
    fn run(&self, n: usize) {
        for _ in 0..n {
            let s = self.step(self.now(), H);
            assert!(
                s == OK || s == Status::Warning,
                "fmi2DoStep: {s:?}: {}",
                dump(self)
            );
        }
    }

    /// The fingerprints after each of `n` steps.
    fn trajectory(&self, n: usize) -> Vec<Vec<u64>> {
        (0..n)
            .map(|_| {
                self.run(1);
                self.fingerprint()
            })
            .collect()
    }

    fn snapshot(&self) -> FmuState {
        let s = self.get_state().expect("fmi2GetFMUstate");
        assert!(!s.as_ptr().is_null());
        s
    }

    fn serialize(&self, s: &FmuState) -> Vec<u8> {
        self.serialize_state(s).expect("fmi2SerializeFMUstate")
    }

    /// fmi2FreeFMUstate, which also sets the master's handle to NULL.
    fn free(&self, s: FmuState) {
        let mut handle = s.as_ptr();
        let freed = unsafe { (self.fmu().api().free_fmu_state)(self.component(), &mut handle) };
        assert_eq!(Status::from_raw(freed), OK);
        assert!(handle.is_null());
    }
}

fn by_name(name: &str) -> &'static Variable {
    variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// A flight condition with something happening: speed, density, incidence.
fn flight(fmu: &Fmu) {
    assert_eq!(
        fmu.set_real_status(&[vr::V, vr::RHO, vr::ALPHA], &[150.0, 1.0, 0.02]),
        OK,
        "{}",
        dump(fmu)
    );
}

// ---- tests -------------------------------------------------------------------

#[test]
fn version_and_types_platform() {
    let fmu = load();
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
}

#[test]
fn only_fmi2_functions_are_exported() {
    let path = library_path();
    let out = match std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&path)
        .output()
    {
        Ok(out) if out.status.success() => out,
        Ok(out) => panic!("nm failed: {}", String::from_utf8_lossy(&out.stderr)),
        Err(e) => {
            eprintln!("skipped: nm is not available ({e})");
            return;
        }
    };
    let listing = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = listing
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .collect();
    let foreign: Vec<_> = names.iter().filter(|n| !n.starts_with("fmi2")).collect();
    assert!(foreign.is_empty(), "exported besides fmi2*: {foreign:?}");
    assert_eq!(names.len(), 34, "{names:?}");
}

#[test]
fn two_interleaved_instances_are_independent() {
    let lib = load();
    let a = Fmu::initialized(&lib, "a", flight);
    let b = Fmu::initialized(&lib, "b", |fmu| {
        assert_eq!(fmu.set_real_status(&[vr::V, vr::RHO], &[40.0, 0.4]), OK);
    });
    for i in 0..20 {
        a.run(1);
        b.run(2);
        if i == 5 {
            assert_eq!(b.set_real_status(&[vr::IMPULSE], &[1.0]), OK);
            assert_eq!(b.set_real_status(&[vr::RHO], &[f64::NAN]), ERROR);
        }
    }
    let a_trajectory = a.fingerprint();
    drop(b);
    let alone = Fmu::initialized(&lib, "a alone", flight);
    alone.run(20);
    assert_eq!(alone.fingerprint(), a_trajectory);
    assert_eq!(a.now().to_bits(), alone.now().to_bits());
}

#[test]
fn fmu_states_round_trip_bit_exactly() {
    let lib = load();
    let fmu = Fmu::initialized(&lib, "state", flight);
    fmu.run(3);
    let s = fmu.snapshot();
    let bytes = fmu.serialize(&s);
    // Across the actuator's fire time (4.2 ms) and past it.
    let expected = fmu.trajectory(12);
    assert_ne!(expected[0], expected[11], "the wing should move");

    // In memory.
    assert_eq!(status(fmu.set_state(&s)), OK);
    assert_eq!(fmu.trajectory(12), expected);

    // Serialized, into a fresh instance.
    let fresh = Fmu::initialized(&lib, "fresh", |_| {});
    let s2 = fresh.deserialize_state(&bytes).unwrap();
    assert_eq!(
        fresh.serialize(&s2),
        bytes,
        "deserialize/serialize round trip"
    );
    assert_eq!(status(fresh.set_state(&s2)), OK);
    assert_eq!(fresh.trajectory(12), expected);
    fresh.free(s2);
    fmu.free(s);

    // Into a fresh instance in another process.
    let dir = std::env::temp_dir().join(format!("fw-c-api-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let state_file = dir.join("state.bin");
    let out_file = dir.join("trajectory.bin");
    std::fs::write(&state_file, &bytes).unwrap();
    let child = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "restore_a_state_from_another_process",
            "--test-threads=1",
        ])
        .env("FW_C_API_STATE", &state_file)
        .env("FW_C_API_OUT", &out_file)
        .output()
        .expect("run the child test process");
    assert!(
        child.status.success(),
        "the child process failed:\n{}\n{}",
        String::from_utf8_lossy(&child.stdout),
        String::from_utf8_lossy(&child.stderr)
    );
    let child: Vec<u64> = std::fs::read(&out_file)
        .expect("the child's trajectory")
        .chunks(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(child, expected.concat());
}

/// The child half of `fmu_states_round_trip_bit_exactly`: runs only when
/// that test starts it with a state file.
#[test]
fn restore_a_state_from_another_process() {
    let (Some(state), Some(out)) = (
        std::env::var_os("FW_C_API_STATE"),
        std::env::var_os("FW_C_API_OUT"),
    ) else {
        return;
    };
    let lib = load();
    let fmu = Fmu::initialized(&lib, "child", |_| {});
    let s = fmu
        .deserialize_state(&std::fs::read(state).unwrap())
        .unwrap();
    assert_eq!(status(fmu.set_state(&s)), OK);
    let words: Vec<u8> = fmu
        .trajectory(12)
        .concat()
        .iter()
        .flat_map(|w| w.to_le_bytes())
        .collect();
    std::fs::write(out, words).unwrap();
}

#[test]
fn reset_returns_every_variable_to_its_start_value() {
    let lib = load();
    let fresh = Fmu::new(&lib, "fresh");
    assert_eq!(status(fresh.enter_initialization_mode()), OK);
    let start = fresh.fingerprint();

    let fmu = Fmu::new(&lib, "reset");
    let spring_k = by_name("spring.k");
    assert_eq!(
        fmu.set_real_status(&[spring_k.value_reference], &[2.0 * spring_k.start]),
        OK
    );
    assert_eq!(fmu.set_boolean_status(&[vr::AERO_ENABLED], &[false]), OK);
    assert_eq!(status(fmu.setup_experiment(0.0, None)), OK);
    assert_eq!(status(fmu.enter_initialization_mode()), OK);
    assert_eq!(status(fmu.exit_initialization_mode()), OK);
    flight(&fmu);
    assert_eq!(fmu.set_real_status(&[vr::IMPULSE], &[2.0]), OK);
    fmu.run(8);
    assert_ne!(fmu.fingerprint(), start);

    assert_eq!(status(fmu.reset()), OK);
    assert_eq!(status(fmu.enter_initialization_mode()), OK);
    assert_eq!(fmu.fingerprint(), start);
    // Inputs and parameters are at the table's start values.
    for v in variables()
        .iter()
        .filter(|v| v.causality != Causality::Output)
    {
        let value = match v.value_type {
            ValueType::Real => fmu.get_real(&[v.value_reference]).unwrap()[0],
            ValueType::Boolean => {
                f64::from(u8::from(fmu.get_boolean(&[v.value_reference]).unwrap()[0]))
            }
            ValueType::Integer => f64::from(fmu.get_integer(&[v.value_reference]).unwrap()[0]),
        };
        assert_eq!(value.to_bits(), v.start.to_bits(), "{}", v.name);
    }
}

/// One bad call of the master.
type Check<'a> = Box<dyn Fn() -> Status + 'a>;

#[test]
fn bad_input_is_refused_named_and_leaves_the_instance_intact() {
    let lib = load();
    let fmu = Fmu::initialized(&lib, "victim", flight);
    let twin = Fmu::initialized(&lib, "twin", flight);
    for m in [&fmu, &twin] {
        assert_eq!(m.set_real_status(&[vr::IMPULSE], &[2.0]), OK);
        m.run(2);
    }
    let t = fmu.now();
    let s = fmu.snapshot();
    let good_bytes = fmu.serialize(&s);
    let spring_k = by_name("spring.k");
    let unknown = 9999u32;

    let checks: Vec<(&str, Check, Vec<String>)> = vec![
        (
            "NaN speed",
            Box::new(|| fmu.set_real_status(&[vr::RHO, vr::V], &[1.1, f64::NAN])),
            vec!["fmi2SetReal".into(), "V = NaN".into()],
        ),
        (
            "infinite density",
            Box::new(|| fmu.set_real_status(&[vr::RHO], &[f64::INFINITY])),
            vec!["rho = inf".into()],
        ),
        (
            "negative density",
            Box::new(|| fmu.set_real_status(&[vr::RHO], &[-1.0])),
            vec!["rho = -1".into(), by_name("rho").range_text()],
        ),
        (
            "negative speed",
            Box::new(|| fmu.set_real_status(&[vr::V], &[-5.0])),
            vec!["V = -5".into(), by_name("V").range_text()],
        ),
        (
            "decreasing impulse",
            Box::new(|| fmu.set_real_status(&[vr::IMPULSE], &[1.0])),
            vec!["impulse = 1".into()],
        ),
        (
            "zero step",
            Box::new(|| fmu.step(t, 0.0)),
            vec!["fmi2DoStep".into(), "communicationStepSize = 0".into()],
        ),
        (
            "negative step",
            Box::new(|| fmu.step(t, -H)),
            vec!["fmi2DoStep".into(), "communicationStepSize = -".into()],
        ),
        (
            "NaN step",
            Box::new(|| fmu.step(t, f64::NAN)),
            vec!["fmi2DoStep".into(), "communicationStepSize = NaN".into()],
        ),
        (
            "communication point not now",
            Box::new(|| fmu.step(t + 0.5, H)),
            vec!["fmi2DoStep".into(), format!("{}", t + 0.5), format!("{t}")],
        ),
        (
            "unknown value reference (get)",
            Box::new(|| st(fmu.get_real(&[vr::THETA1, unknown]))),
            vec!["fmi2GetReal".into(), "9999".into()],
        ),
        (
            "unknown value reference (set)",
            Box::new(|| fmu.set_real_status(&[vr::V, unknown], &[10.0, 1.0])),
            vec!["fmi2SetReal".into(), "9999".into()],
        ),
        (
            "fixed parameter after initialization",
            Box::new(|| fmu.set_real_status(&[spring_k.value_reference], &[1.0])),
            vec!["spring.k".into(), "fixed parameter".into()],
        ),
        (
            "setting an output",
            Box::new(|| fmu.set_real_status(&[vr::THETA1], &[1.0])),
            vec!["theta1".into(), "output".into()],
        ),
        (
            "a Real through GetBoolean",
            Box::new(|| st(fmu.get_boolean(&[vr::THETA1]))),
            vec!["fmi2GetBoolean".into(), "theta1".into()],
        ),
        (
            "truncated state",
            Box::new(|| st(fmu.deserialize_state(&good_bytes[..good_bytes.len() - 3]))),
            vec!["fmi2DeSerializeFMUstate".into(), "truncated".into()],
        ),
        (
            "foreign state",
            Box::new(|| {
                let foreign = snapshot::encode(
                    "{not-foldingwing}",
                    LayerState {
                        state: State::StepComplete,
                        last_step: 0,
                    },
                    b"whatever",
                );
                st(fmu.deserialize_state(&foreign))
            }),
            vec!["fmi2DeSerializeFMUstate".into(), "{not-foldingwing}".into()],
        ),
        (
            "an FMU state that is not this instance's",
            Box::new(|| {
                let mut not_a_state = 0u64;
                Status::from_raw(unsafe {
                    (lib.api().set_fmu_state)(
                        fmu.component(),
                        (&mut not_a_state as *mut u64).cast(),
                    )
                })
            }),
            vec!["fmi2SetFMUstate".into(), "not an FMU state".into()],
        ),
        (
            "integer variables",
            Box::new(|| {
                let mut i = 0;
                Status::from_raw(unsafe {
                    (lib.api().get_integer)(fmu.component(), [vr::V].as_ptr(), 1, &mut i)
                })
            }),
            vec!["fmi2GetInteger".into()],
        ),
        (
            "cancel step",
            Box::new(|| Status::from_raw(unsafe { (lib.api().cancel_step)(fmu.component()) })),
            vec!["fmi2CancelStep".into()],
        ),
        (
            "directional derivatives",
            Box::new(|| {
                Status::from_raw(unsafe {
                    (lib.api().get_directional_derivative)(
                        fmu.component(),
                        ptr::null(),
                        0,
                        ptr::null(),
                        0,
                        ptr::null(),
                        ptr::null_mut(),
                    )
                })
            }),
            vec!["fmi2GetDirectionalDerivative".into()],
        ),
        (
            "input derivatives",
            Box::new(|| {
                Status::from_raw(unsafe {
                    (lib.api().set_real_input_derivatives)(
                        fmu.component(),
                        ptr::null(),
                        0,
                        ptr::null(),
                        ptr::null(),
                    )
                })
            }),
            vec!["fmi2SetRealInputDerivatives".into()],
        ),
        (
            "output derivatives",
            Box::new(|| {
                Status::from_raw(unsafe {
                    (lib.api().get_real_output_derivatives)(
                        fmu.component(),
                        ptr::null(),
                        0,
                        ptr::null(),
                        ptr::null_mut(),
                    )
                })
            }),
            vec!["fmi2GetRealOutputDerivatives".into()],
        ),
        (
            "initialization again",
            Box::new(|| st(fmu.enter_initialization_mode())),
            vec!["fmi2EnterInitializationMode".into(), "stepComplete".into()],
        ),
    ];
    for (what, call, parts) in &checks {
        fmu.clear();
        assert_eq!(call(), ERROR, "{what}");
        let parts: Vec<&str> = parts.iter().map(String::as_str).collect();
        assert!(
            has(&fmu, ERROR, &parts),
            "{what}: no error naming {parts:?} in {}",
            dump(&fmu)
        );
        assert_eq!(
            fmu.fingerprint(),
            twin.fingerprint(),
            "{what} changed the instance"
        );
    }
    // The state handle is still good, and both go on alike.
    assert_eq!(fmu.serialize(&s), good_bytes);
    fmu.free(s);
    for m in [&fmu, &twin] {
        assert_eq!(m.set_real_status(&[vr::IMPULSE], &[3.0]), OK);
    }
    let (ours, theirs) = (fmu.trajectory(6), twin.trajectory(6));
    assert_ne!(ours[0], ours[5], "the wing should move");
    assert_eq!(ours, theirs);
}

#[test]
fn null_instances_and_wrong_guids_are_refused_without_a_crash() {
    let lib = load();
    let c: fmi2Component = ptr::null_mut();
    let mut x = 0.0;
    let mut b = 0;
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut st = fmi2Status::fmi2OK;
    let mut size = 0usize;
    unsafe {
        (lib.api().free_instance)(c);
        for (name, status) in [
            (
                "SetDebugLogging",
                (lib.api().set_debug_logging)(c, 1, 0, ptr::null()),
            ),
            (
                "SetupExperiment",
                (lib.api().setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "EnterInitializationMode",
                (lib.api().enter_initialization_mode)(c),
            ),
            (
                "ExitInitializationMode",
                (lib.api().exit_initialization_mode)(c),
            ),
            ("Terminate", (lib.api().terminate)(c)),
            ("Reset", (lib.api().reset)(c)),
            (
                "GetReal",
                (lib.api().get_real)(c, [vr::V].as_ptr(), 1, &mut x),
            ),
            (
                "GetInteger",
                (lib.api().get_integer)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            (
                "GetBoolean",
                (lib.api().get_boolean)(c, [vr::DEPLOYED].as_ptr(), 1, &mut b),
            ),
            (
                "GetString",
                (lib.api().get_string)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            ("SetReal", (lib.api().set_real)(c, [vr::V].as_ptr(), 1, &x)),
            (
                "SetInteger",
                (lib.api().set_integer)(c, ptr::null(), 0, ptr::null()),
            ),
            (
                "SetBoolean",
                (lib.api().set_boolean)(c, [vr::AERO_ENABLED].as_ptr(), 1, &b),
            ),
            (
                "SetString",
                (lib.api().set_string)(c, ptr::null(), 0, ptr::null()),
            ),
            ("GetFMUstate", (lib.api().get_fmu_state)(c, &mut s)),
            ("SetFMUstate", (lib.api().set_fmu_state)(c, s)),
            ("FreeFMUstate", (lib.api().free_fmu_state)(c, &mut s)),
            (
                "SerializedFMUstateSize",
                (lib.api().serialized_fmu_state_size)(c, s, &mut size),
            ),
            (
                "SerializeFMUstate",
                (lib.api().serialize_fmu_state)(c, s, ptr::null_mut(), 0),
            ),
            (
                "DeSerializeFMUstate",
                (lib.api().de_serialize_fmu_state)(c, ptr::null(), 0, &mut s),
            ),
            ("DoStep", (lib.api().do_step)(c, 0.0, H, 0)),
            ("CancelStep", (lib.api().cancel_step)(c)),
            (
                "GetStatus",
                (lib.api().get_status)(c, fmi2StatusKind::fmi2DoStepStatus, &mut st),
            ),
            (
                "GetRealStatus",
                (lib.api().get_real_status)(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut x),
            ),
            (
                "GetIntegerStatus",
                (lib.api().get_integer_status)(c, fmi2StatusKind::fmi2DoStepStatus, &mut b),
            ),
            (
                "GetBooleanStatus",
                (lib.api().get_boolean_status)(c, fmi2StatusKind::fmi2Terminated, &mut b),
            ),
            (
                "GetStringStatus",
                (lib.api().get_string_status)(
                    c,
                    fmi2StatusKind::fmi2PendingStatus,
                    ptr::null_mut(),
                ),
            ),
        ] {
            assert_eq!(status, fmi2Status::fmi2Error, "fmi2{name}(NULL)");
        }
    }

    let wrong = "{00000000-0000-0000-0000-000000000000}";
    let refused = lib.instantiate_with(
        "wrong guid",
        &Options {
            guid: Some(wrong.into()),
            ..Options::default()
        },
    );
    match refused {
        Err(master::Error::Call {
            function: "fmi2Instantiate",
            status: ERROR,
            message: Some(m),
        }) => assert!(m.contains("fmi2Instantiate") && m.contains(wrong), "{m}"),
        other => panic!("a wrong GUID gave {other:?}"),
    }

    // NULL callback struct: NULL, and nothing to log to.
    let g = std::ffi::CString::new(lib.guid()).unwrap();
    let c = unsafe {
        (lib.api().instantiate)(
            c"no callbacks".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            g.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            1,
        )
    };
    assert!(c.is_null());
}

#[test]
fn a_master_without_a_logger_runs_fine() {
    let lib = load();
    let silent = lib
        .instantiate_with(
            "silent",
            &Options {
                logger: false,
                resource_uri: Some("file:///nonexistent/resources".into()),
                ..Options::default()
            },
        )
        .expect("an instance without a logger");
    assert_eq!(st(silent.do_step(0.0, H)), ERROR); // illegal now, logged nowhere
    assert_eq!(status(silent.enter_initialization_mode()), OK);
    assert_eq!(status(silent.exit_initialization_mode()), OK);
    assert_eq!(status(silent.do_step(0.0, H)), OK);
    assert_eq!(status(silent.terminate()), OK);
    assert!(silent.log().is_empty());
}

/// An FMU laid out as the packager writes it (modelDescription.xml, the
/// binary under binaries/linux64/, resources/), as a folder and zipped.
#[test]
fn an_unzipped_fmu_and_its_archive_load_like_the_bare_library() {
    use std::io::Write;
    let root = std::env::temp_dir().join(format!("fw-c-api-fmu-{}", std::process::id()));
    let folder = root.join("FoldingWing");
    let binaries = folder.join("binaries/linux64");
    std::fs::create_dir_all(&binaries).unwrap();
    std::fs::create_dir_all(folder.join("resources")).unwrap();
    let xml = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    std::fs::write(folder.join("modelDescription.xml"), &xml).unwrap();
    let so = std::fs::read(library_path()).unwrap();
    std::fs::write(binaries.join("FoldingWing.so"), &so).unwrap();
    let archive = root.join("FoldingWing.fmu");
    {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&archive).unwrap());
        // Stored: the debug library is large, and deflate would only cost time.
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        zip.start_file("modelDescription.xml", options).unwrap();
        zip.write_all(&xml).unwrap();
        zip.add_directory("resources/", options).unwrap();
        zip.start_file("binaries/linux64/FoldingWing.so", options)
            .unwrap();
        zip.write_all(&so).unwrap();
        zip.finish().unwrap();
    }

    let bare = load();
    let reference = {
        let wing = Fmu::initialized(&bare, "bare", flight);
        wing.trajectory(10)
    };
    for path in [&folder, &archive] {
        let fmu = master::Fmu::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(fmu.guid(), bare.guid(), "{}", path.display());
        assert_eq!(
            fmu.description().variables.len(),
            variables().len(),
            "{}",
            path.display()
        );
        for v in variables() {
            let d = fmu.variable(v.name).unwrap();
            assert_eq!(d.value_reference, v.value_reference, "{}", v.name);
        }
        let wing = Fmu::initialized(&fmu, "from the FMU", flight);
        assert_eq!(wing.trajectory(10), reference, "{}", path.display());
        // The resources folder reaches the FMU as a file: URI: no warning.
        assert!(
            !wing
                .log()
                .iter()
                .any(|e| e.message.contains("fmuResourceLocation")),
            "{}",
            dump(&wing)
        );
    }
    let _ = std::fs::remove_dir_all(&root);
}
