//! The 34 FMI 2.0 Co-Simulation functions as generic Rust functions over a
//! model `M`; [`export_fmi2!`](crate::export_fmi2) wraps each in the
//! `#[no_mangle] extern "C"` symbol of the same name.
//!
//! Every function: catches panics (fmi2Error, logged, and the instance goes to
//! the error state), refuses a NULL or dead instance pointer (fmi2Error, no
//! logger to tell), checks the call against the state machine (fmi2Error and
//! a message naming the call and the state), turns the C arrays into slices
//! (NULL with a non-zero length is refused) and calls the instance.
//!
//! # Safety
//!
//! The functions are `unsafe` because they take the master's raw pointers.
//! The caller (the master, through the exported symbols) must pass, as the
//! standard requires: an instance pointer returned by `instantiate` of the
//! same model and not yet freed, or NULL; arrays valid for the lengths given;
//! NUL-terminated strings; and FMU-state pointers of that instance. NULL is
//! always accepted where a pointer is expected, and an FMU state that is not
//! the instance's is refused without being read. One instance is used from
//! one thread at a time, and the logger callback must not call back into the
//! instance that is logging.

use std::any::Any;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::bindings::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer,
    fmi2Real, fmi2Status, fmi2Status as S, fmi2StatusKind, fmi2StatusKind as K, fmi2String,
    fmi2Type, fmi2TypesPlatform, fmi2ValueReference, fmi2Version,
};
use super::instance::{Instance, INSTANCE_MAGIC};
use super::logging::CallbackLogger;
use super::model::{Fmi2Model, InstantiateContext};
use super::resource_uri::resource_dir;
use super::state::{legal, State, StateMask};
use super::variable::ValueType;

/// The text of a panic payload.
fn panic_text(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}

/// The live instance behind `c`, or `None` for NULL, a misaligned pointer or
/// one whose magic number is not that of a live instance.
///
/// # Safety
/// `c` is NULL or a pointer returned by [`instantiate`]`::<M>`.
unsafe fn instance<'a, M: Fmi2Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    let p = c as *mut Instance<M>;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: by the contract, a non-NULL `c` points to an Instance<M>.
    unsafe {
        if ptr::addr_of!((*p).magic).read() != INSTANCE_MAGIC {
            return None;
        }
        Some(&mut *p)
    }
}

/// Runs `body` for one call of the instance `c`: checks the pointer and the
/// state machine, logs a refusal (`Err`) as an error of `call`, and turns a
/// panic into fmi2Error with the instance in the error state.
///
/// # Safety
/// As for [`instance`].
unsafe fn with_instance<M: Fmi2Model>(
    c: fmi2Component,
    call: &str,
    allowed: StateMask,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, String>,
) -> fmi2Status {
    let outer = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: forwarded contract.
        let Some(inst) = (unsafe { instance::<M>(c) }) else {
            return S::fmi2Error;
        };
        if let Err(e) = inst.check_legal(allowed) {
            inst.logger.error(&format!("{call}: {e}"));
            return S::fmi2Error;
        }
        match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
            Ok(Ok(status)) => status,
            Ok(Err(message)) => {
                inst.logger.error(&format!("{call}: {message}"));
                S::fmi2Error
            }
            Err(payload) => {
                inst.state = State::Error;
                inst.logger.error(&format!(
                    "{call}: internal error (panic: {}); the instance is now in the error state: \
                     call fmi2Reset or fmi2FreeInstance",
                    panic_text(&*payload)
                ));
                S::fmi2Error
            }
        }
    }));
    outer.unwrap_or(S::fmi2Error)
}

/// A C array as a slice; NULL is fine for an empty one.
///
/// # Safety
/// `data` is NULL or valid for reading `n` values.
unsafe fn slice<'a, T>(data: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if data.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    if !data.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("{what} is not a valid array of length {n}"));
    }
    // SAFETY: non-NULL, aligned, and valid for n values by the contract.
    Ok(unsafe { std::slice::from_raw_parts(data, n) })
}

/// A C output array as a mutable slice.
///
/// # Safety
/// `data` is NULL or valid for writing `n` values, and not aliased.
unsafe fn slice_mut<'a, T>(data: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if data.is_null() {
        return Err(format!("{what} is NULL but its length is {n}"));
    }
    if !data.is_aligned() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("{what} is not a valid array of length {n}"));
    }
    // SAFETY: non-NULL, aligned, and valid for n values by the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(data, n) })
}

/// A C string as Rust text (invalid UTF-8 replaced), `None` for NULL.
///
/// # Safety
/// `s` is NULL or NUL-terminated.
unsafe fn text(s: *const c_char) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the contract.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

/// Writes through an output pointer, refusing NULL.
///
/// # Safety
/// `out` is NULL or valid for writing a `T`.
unsafe fn write_out<T>(out: *mut T, value: T, what: &str) -> Result<(), String> {
    if out.is_null() || !out.is_aligned() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-NULL and writable by the contract.
    unsafe { out.write(value) };
    Ok(())
}

// ---- common functions ------------------------------------------------------

pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}

pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr().cast()
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let call = "fmi2SetDebugLogging";
    unsafe {
        with_instance::<M>(c, call, legal::SET_DEBUG_LOGGING, |inst| {
            let pointers = slice(categories, n_categories, "categories[]")?;
            let mut names = Vec::with_capacity(pointers.len());
            for (i, p) in pointers.iter().enumerate() {
                names.push(text(*p).ok_or_else(|| format!("categories[{i}] is NULL"))?);
            }
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            inst.logger.set_debug_logging(logging_on != 0, &names)?;
            Ok(S::fmi2OK)
        })
    }
}

/// fmi2Instantiate: a new instance, or NULL (logged, when there is a logger)
/// for a NULL `functions`, a NULL instance name, a type other than
/// Co-Simulation, a NULL or wrong GUID, or a model that fails to
/// instantiate. A resource location that names no local folder is logged as
/// a warning and ignored.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn instantiate<M: Fmi2Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() || !functions.is_aligned() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL, valid by the contract; copied, not kept.
        let functions = unsafe { functions.read() };
        // SAFETY: NULL or NUL-terminated strings by the contract.
        let (name, guid, location) = unsafe {
            (
                text(instance_name),
                text(fmu_guid),
                text(fmu_resource_location),
            )
        };
        let mut logger = CallbackLogger::new(
            functions.logger,
            functions.componentEnvironment,
            name.as_deref().unwrap_or(""),
            logging_on != 0,
        );
        let call = "fmi2Instantiate";
        let Some(name) = name else {
            logger.error(&format!("{call}: instanceName is NULL"));
            return ptr::null_mut();
        };
        if fmu_type != fmi2Type::fmi2CoSimulation {
            logger.error(&format!(
                "{call}: fmuType = {} but this FMU supports Co-Simulation only (fmi2CoSimulation = 1)",
                fmu_type.0
            ));
            return ptr::null_mut();
        }
        let expected = M::guid();
        match guid {
            None => {
                logger.error(&format!("{call}: fmuGUID is NULL; this FMU is {expected}"));
                return ptr::null_mut();
            }
            Some(g) if g != expected => {
                logger.error(&format!(
                    "{call}: fmuGUID {g} is not this binary's GUID {expected}: the \
                     modelDescription.xml and the shared library come from different builds"
                ));
                return ptr::null_mut();
            }
            Some(_) => {}
        }
        let resource_dir = match location.as_deref().map(resource_dir) {
            None => None,
            Some(Ok(dir)) => dir,
            Some(Err(e)) => {
                logger.warning(&format!(
                    "{call}: fmuResourceLocation ignored (the FMU runs without resources): {e}"
                ));
                None
            }
        };
        let context = InstantiateContext {
            instance_name: name,
            resource_dir,
        };
        match catch_unwind(AssertUnwindSafe(|| M::instantiate(&context))) {
            Ok(Ok(model)) => {
                let instance = Box::new(Instance::new(model, context, logger));
                Box::into_raw(instance) as fmi2Component
            }
            Ok(Err(e)) => {
                logger.error(&format!("{call}: the model could not be instantiated: {e}"));
                ptr::null_mut()
            }
            Err(payload) => {
                logger.error(&format!(
                    "{call}: internal error (panic: {})",
                    panic_text(&*payload)
                ));
                ptr::null_mut()
            }
        }
    }));
    result.unwrap_or(ptr::null_mut())
}

/// fmi2FreeInstance: frees the instance and every FMU state it handed out.
/// NULL (or a pointer that is no live instance) is ignored.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: forwarded contract.
        if let Some(inst) = unsafe { instance::<M>(c) } {
            inst.magic = 0;
            // SAFETY: the pointer came from Box::into_raw in `instantiate`
            // and, being live until now, was not freed before.
            drop(unsafe { Box::from_raw(inst as *mut Instance<M>) });
        }
    }));
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let stop = (stop_time_defined != 0).then_some(stop_time);
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", legal::SETUP_EXPERIMENT, |inst| {
            inst.setup_experiment(start_time, stop).map(|()| S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    let call = "fmi2EnterInitializationMode";
    unsafe {
        with_instance::<M>(c, call, legal::ENTER_INITIALIZATION_MODE, |inst| {
            inst.enter_initialization_mode();
            Ok(S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    let call = "fmi2ExitInitializationMode";
    unsafe {
        with_instance::<M>(c, call, legal::EXIT_INITIALIZATION_MODE, |inst| {
            inst.exit_initialization_mode().map(|()| S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2Terminate", legal::TERMINATE, |inst| {
            inst.terminate();
            Ok(S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2Reset", legal::RESET, |inst| {
            inst.reset().map(|()| S::fmi2OK)
        })
    }
}

// ---- getters and setters ---------------------------------------------------

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetReal", legal::GET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            let out = slice_mut(value, nvr, "value[]")?;
            inst.get_real(vrs, out).map(|()| S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBoolean", legal::GET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            let out = slice_mut(value, nvr, "value[]")?;
            inst.get_boolean(vrs, out).map(|()| S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", legal::SET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            let values = slice(value, nvr, "value[]")?;
            inst.set_real(vrs, values)
                .map(|()| S::fmi2OK)
                .map_err(|e| format!("{e}; nothing was set"))
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetBoolean", legal::SET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            let values = slice(value, nvr, "value[]")?;
            inst.set_boolean(vrs, values)
                .map(|()| S::fmi2OK)
                .map_err(|e| format!("{e}; nothing was set"))
        })
    }
}

/// The answer for a type the variable table has no variables of (Integer,
/// String): fine for none, an error naming the first value reference.
fn no_variables_of_type(kind: &str, vrs: &[fmi2ValueReference]) -> Result<fmi2Status, String> {
    match vrs.first() {
        None => Ok(S::fmi2OK),
        Some(vr) => Err(format!(
            "value reference {vr} is not an {kind} variable (this FMU has no {kind} variables)"
        )),
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetInteger", legal::GET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            if !inst.has_type(ValueType::Integer) {
                return no_variables_of_type("Integer", vrs);
            }
            let out = slice_mut(value, nvr, "value[]")?;
            inst.get_integer(vrs, out).map(|()| S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetInteger", legal::SET, |inst| {
            let vrs = slice(vr, nvr, "vr[]")?;
            if !inst.has_type(ValueType::Integer) {
                return no_variables_of_type("Integer", vrs);
            }
            let values = slice(value, nvr, "value[]")?;
            inst.set_integer(vrs, values)
                .map(|()| S::fmi2OK)
                .map_err(|e| format!("{e}; nothing was set"))
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetString", legal::GET, |_| {
            no_variables_of_type("String", slice(vr, nvr, "vr[]")?)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetString", legal::SET, |_| {
            no_variables_of_type("String", slice(vr, nvr, "vr[]")?)
        })
    }
}

// ---- FMU state -------------------------------------------------------------

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", legal::FMU_STATE, |inst| {
            if fmu_state.is_null() || !fmu_state.is_aligned() {
                return Err("FMUstate is NULL".into());
            }
            let existing = fmu_state.read() as usize;
            let handle = inst.get_fmu_state(existing)?;
            fmu_state.write(handle as fmi2FMUstate);
            Ok(S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetFMUstate", legal::FMU_STATE, |inst| {
            inst.set_fmu_state(fmu_state as usize).map(|()| S::fmi2OK)
        })
    }
}

/// fmi2FreeFMUstate: frees `*fmu_state` and sets it to NULL; a NULL pointer
/// or a NULL state is fine.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn free_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", legal::FMU_STATE, |inst| {
            if fmu_state.is_null() || !fmu_state.is_aligned() {
                return Ok(S::fmi2OK);
            }
            let handle = fmu_state.read() as usize;
            if handle != 0 {
                inst.free_fmu_state(handle)?;
                fmu_state.write(ptr::null_mut());
            }
            Ok(S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let call = "fmi2SerializedFMUstateSize";
    unsafe {
        with_instance::<M>(c, call, legal::FMU_STATE, |inst| {
            let n = inst.serialized_size(fmu_state as usize)?;
            write_out(size, n, "size")?;
            Ok(S::fmi2OK)
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializeFMUstate", legal::FMU_STATE, |inst| {
            let out = slice_mut(serialized_state.cast::<u8>(), size, "serializedState[]")?;
            inst.serialize(fmu_state as usize, out).map(|()| S::fmi2OK)
        })
    }
}

/// fmi2DeSerializeFMUstate: a new FMU state (or `*fmu_state` overwritten, if
/// it is one of this instance's) from serialized bytes; a truncated, foreign
/// or corrupted buffer is refused and nothing changes.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn de_serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", legal::FMU_STATE, |inst| {
            if fmu_state.is_null() || !fmu_state.is_aligned() {
                return Err("FMUstate is NULL".into());
            }
            let bytes = slice(serialized_state.cast::<u8>(), size, "serializedState[]")?;
            let existing = fmu_state.read() as usize;
            let handle = inst.deserialize(bytes, existing)?;
            fmu_state.write(handle as fmi2FMUstate);
            Ok(S::fmi2OK)
        })
    }
}

// ---- optional functions this layer does not provide ------------------------

/// # Safety
/// See the [module documentation](self).
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: Fmi2Model>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let call = "fmi2GetDirectionalDerivative";
    unsafe {
        with_instance::<M>(c, call, legal::GET_DIRECTIONAL_DERIVATIVE, |_| {
            Err("not supported by this FMU (providesDirectionalDerivative = false)".into())
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn set_real_input_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    let call = "fmi2SetRealInputDerivatives";
    unsafe {
        with_instance::<M>(c, call, legal::SET_REAL_INPUT_DERIVATIVES, |_| {
            Err("not supported by this FMU (canInterpolateInputs = false)".into())
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_real_output_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    let call = "fmi2GetRealOutputDerivatives";
    unsafe {
        with_instance::<M>(c, call, legal::GET_REAL_OUTPUT_DERIVATIVES, |_| {
            Err("not supported by this FMU (maxOutputDerivativeOrder = 0)".into())
        })
    }
}

// ---- stepping --------------------------------------------------------------

/// fmi2DoStep. `noSetFMUStatePriorToCurrentPoint` is accepted and changes
/// nothing (FMU states are kept until freed).
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", legal::DO_STEP, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// fmi2CancelStep: steps are synchronous, so there is never one to cancel.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", legal::SET_DEBUG_LOGGING, |_| {
            Err(
                "not supported: fmi2DoStep runs synchronously (canRunAsynchronuously = false), \
                 so no step is ever in progress"
                    .into(),
            )
        })
    }
}

/// A status kind the function has no answer for: fmi2Discard, as the
/// standard says, with a warning.
fn unavailable(
    inst: &mut Instance<impl Fmi2Model>,
    call: &str,
    kind: fmi2StatusKind,
) -> fmi2Status {
    inst.logger.warning(&format!(
        "{call}: no status of kind {} is available from this function",
        kind.0
    ));
    S::fmi2Discard
}

/// fmi2GetStatus(fmi2DoStepStatus): the status of the last fmi2DoStep (steps
/// are synchronous, never pending).
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let call = "fmi2GetStatus";
    unsafe {
        with_instance::<M>(c, call, legal::GET_STATUS, |inst| {
            if kind == K::fmi2DoStepStatus {
                write_out(value, inst.last_step_status(), "value")?;
                Ok(S::fmi2OK)
            } else {
                Ok(unavailable(inst, call, kind))
            }
        })
    }
}

/// fmi2GetRealStatus(fmi2LastSuccessfulTime): the time the FMU has reached.
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let call = "fmi2GetRealStatus";
    unsafe {
        with_instance::<M>(c, call, legal::GET_STATUS, |inst| {
            if kind == K::fmi2LastSuccessfulTime {
                write_out(value, inst.last_successful_time(), "value")?;
                Ok(S::fmi2OK)
            } else {
                Ok(unavailable(inst, call, kind))
            }
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    let call = "fmi2GetIntegerStatus";
    unsafe {
        with_instance::<M>(c, call, legal::GET_STATUS, |inst| {
            Ok(unavailable(inst, call, kind))
        })
    }
}

/// fmi2GetBooleanStatus(fmi2Terminated): true after a discarded step (the
/// FMU cannot continue past fmi2LastSuccessfulTime).
///
/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let call = "fmi2GetBooleanStatus";
    unsafe {
        with_instance::<M>(c, call, legal::GET_STATUS, |inst| {
            if kind == K::fmi2Terminated {
                write_out(value, fmi2Boolean::from(inst.terminated()), "value")?;
                Ok(S::fmi2OK)
            } else {
                Ok(unavailable(inst, call, kind))
            }
        })
    }
}

/// # Safety
/// See the [module documentation](self).
pub unsafe fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    let call = "fmi2GetStringStatus";
    unsafe {
        with_instance::<M>(c, call, legal::GET_STATUS, |inst| {
            Ok(unavailable(inst, call, kind))
        })
    }
}
