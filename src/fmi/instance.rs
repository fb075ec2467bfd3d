//! One FMU instance: the model, the state machine, the logger and the FMU
//! states handed out. Safe Rust on slices and plain values; the C pointers
//! are turned into those in [`super::functions`].
//!
//! Every method that can refuse a call returns `Err(message)` having changed
//! nothing (a refusal leaves the state machine where it was); only a failure
//! inside the model moves the instance to [`State::Error`], and the method
//! says so in its message.

use std::collections::HashMap;

use super::bindings::{fmi2Boolean, fmi2Status, fmi2Status as S};
use super::logging::CallbackLogger;
use super::model::{Fmi2Model, InstantiateContext, ModelError, Phase, StepOutcome};
use super::snapshot::{self, LayerState};
use super::state::{legal, State, StateMask};
use super::variable::{Causality, ValueType, Variability, Variable};

/// Marks a live instance (checked on every call, cleared on free), so that a
/// stale or foreign pointer is refused in most cases instead of being used.
pub const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"

/// One FMU state handed to the master: the serialized bytes (see
/// [`snapshot`]); its address is the `fmi2FMUstate` handle.
struct FmuState {
    bytes: Vec<u8>,
}

pub struct Instance<M: Fmi2Model> {
    pub(crate) magic: u64,
    pub(crate) model: M,
    pub(crate) state: State,
    /// Status of the last fmi2DoStep (OK, Warning or Discard).
    last_step: fmi2Status,
    context: InstantiateContext,
    pub(crate) logger: CallbackLogger,
    guid: String,
    /// The model's variables sorted by value reference, and their index
    /// there by value reference when the references are small (a look-up
    /// per value read or set, cheaper than hashing at every call; else a
    /// binary search).
    variables: Vec<(u32, &'static Variable)>,
    by_reference: Vec<u32>,
    /// FMU states by handle; freed with the instance at the latest.
    fmu_states: HashMap<usize, Box<FmuState>>,
}

/// Value references below this are looked up in a table
/// (`Instance::by_reference`).
const DIRECT_REFERENCES: u32 = 1 << 16;

fn status_code(status: fmi2Status) -> u8 {
    match status {
        S::fmi2Warning => 1,
        S::fmi2Discard => 2,
        _ => 0,
    }
}

fn status_from_code(code: u8) -> fmi2Status {
    match code {
        1 => S::fmi2Warning,
        2 => S::fmi2Discard,
        _ => S::fmi2OK,
    }
}

fn type_name(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "Real",
        ValueType::Boolean => "Boolean",
        ValueType::Integer => "Integer",
    }
}

impl<M: Fmi2Model> Instance<M> {
    /// A new instance around a freshly instantiated model, in state
    /// instantiated.
    pub fn new(model: M, context: InstantiateContext, logger: CallbackLogger) -> Self {
        let mut variables: Vec<(u32, &'static Variable)> = M::variables()
            .iter()
            .map(|v| (v.value_reference, v))
            .collect();
        variables.sort_by_key(|&(vr, _)| vr);
        let mut by_reference = Vec::new();
        if let Some(&(top, _)) = variables.last() {
            if top < DIRECT_REFERENCES {
                by_reference = vec![u32::MAX; top as usize + 1];
                for (i, &(vr, _)) in variables.iter().enumerate() {
                    by_reference[vr as usize] = i as u32;
                }
            }
        }
        Instance {
            magic: INSTANCE_MAGIC,
            model,
            state: State::Instantiated,
            last_step: S::fmi2OK,
            context,
            logger,
            guid: M::guid(),
            variables,
            by_reference,
            fmu_states: HashMap::new(),
        }
    }

    /// `Err` naming the current state and the legal ones if the call is
    /// illegal now.
    pub fn check_legal(&self, allowed: StateMask) -> Result<(), String> {
        if allowed.contains(self.state) {
            Ok(())
        } else {
            Err(format!(
                "illegal call in state {} (legal in: {})",
                self.state.name(),
                allowed.names()
            ))
        }
    }

    /// The variable with value reference `vr`.
    fn lookup(&self, vr: u32) -> Option<&'static Variable> {
        if !self.by_reference.is_empty() {
            let i = *self.by_reference.get(vr as usize)?;
            return self.variables.get(i as usize).map(|&(_, v)| v);
        }
        self.variables
            .binary_search_by_key(&vr, |&(r, _)| r)
            .ok()
            .map(|i| self.variables[i].1)
    }

    fn variable(&self, vr: u32, expected: ValueType) -> Result<&'static Variable, String> {
        let v = self
            .lookup(vr)
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        if v.value_type != expected {
            return Err(format!(
                "value reference {vr} ({}) is a {} variable, not a {}",
                v.name,
                type_name(v.value_type),
                type_name(expected)
            ));
        }
        Ok(v)
    }

    /// Whether `v` may be set now (causality and variability vs. state).
    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        let (allowed, rule) = match (v.causality, v.variability) {
            (Causality::Output, _) => {
                return Err(format!("{} is an output and cannot be set", v.name));
            }
            (Causality::Parameter, Variability::Fixed) => (
                legal::SET_FIXED,
                "a fixed parameter, settable only before fmi2ExitInitializationMode",
            ),
            (Causality::Parameter, _) => (legal::SET, "a tunable parameter"),
            (Causality::Input, _) => (legal::SET, "an input"),
        };
        if allowed.contains(self.state) {
            Ok(())
        } else {
            Err(format!(
                "{} is {rule}; the instance is in state {}",
                v.name,
                self.state.name()
            ))
        }
    }

    /// Refuses a value reference that appears twice in one set call: the
    /// checks see each value against the current state, so a pair such as
    /// (impulse = 5, impulse = 3) would slip past a monotonicity check.
    fn check_unique(vrs: &[u32]) -> Result<(), String> {
        let mut sorted = vrs.to_vec();
        sorted.sort_unstable();
        match sorted.windows(2).find(|w| w[0] == w[1]) {
            Some(w) => Err(format!(
                "value reference {} appears more than once in one call; set each variable once",
                w[0]
            )),
            None => Ok(()),
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        for &vr in vrs {
            self.variable(vr, ValueType::Real)?;
        }
        for (&vr, value) in vrs.iter().zip(out.iter_mut()) {
            *value = self.model.get_real(vr);
        }
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [fmi2Boolean]) -> Result<(), String> {
        for &vr in vrs {
            self.variable(vr, ValueType::Boolean)?;
        }
        for (&vr, value) in vrs.iter().zip(out.iter_mut()) {
            *value = fmi2Boolean::from(self.model.get_boolean(vr));
        }
        Ok(())
    }

    /// Whether the model has any variable of type `t`.
    pub fn has_type(&self, t: ValueType) -> bool {
        self.variables.iter().any(|(_, v)| v.value_type == t)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), String> {
        for &vr in vrs {
            self.variable(vr, ValueType::Integer)?;
        }
        for (&vr, value) in vrs.iter().zip(out.iter_mut()) {
            *value = self.model.get_integer(vr);
        }
        Ok(())
    }

    /// The one path of every typed setter: each value reference is checked
    /// (type, causality and phase, then the table's check `in_table`:
    /// finiteness and range), then every value by the model (`validate`),
    /// and only then are all of them applied (`apply`), or none: a refused
    /// value leaves the instance as it was. `show` prints a value in the
    /// messages.
    #[allow(clippy::too_many_arguments)]
    fn set_checked<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        value_type: ValueType,
        in_table: impl Fn(&Variable, T) -> Result<(), String>,
        validate: impl Fn(&M, u32, T, Phase) -> Result<(), ModelError>,
        apply: impl Fn(&mut M, u32, T),
        show: impl Fn(T) -> String,
    ) -> Result<(), String> {
        Self::check_unique(vrs)?;
        let phase = self.state.phase();
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(vr, value_type)?;
            self.check_settable(v)?;
            in_table(v, value)?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            validate(&self.model, vr, value, phase).map_err(|e| {
                format!(
                    "{} = {} refused: {e}",
                    self.lookup(vr).map_or("?", |v| v.name),
                    show(value)
                )
            })?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            apply(&mut self.model, vr, value);
        }
        Ok(())
    }

    /// The variable's range check of a value, in the words of the setters.
    fn in_range(v: &Variable, value: f64, shown: &dyn std::fmt::Display) -> Result<(), String> {
        if v.in_range(value) {
            Ok(())
        } else {
            Err(format!(
                "{} = {shown} is outside its range {}",
                v.name,
                v.range_text()
            ))
        }
    }

    /// As [`Self::set_real`]: every value checked against its range (table,
    /// then model), then all applied, or none.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        self.set_checked(
            vrs,
            values,
            ValueType::Integer,
            |v, value| Self::in_range(v, f64::from(value), &value),
            |m, vr, value, phase| m.validate_integer(vr, value, phase),
            |m, vr, value| m.set_integer(vr, value),
            |value| value.to_string(),
        )
    }

    /// Checks every value (table, then model), then applies all of them, or
    /// none.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.set_checked(
            vrs,
            values,
            ValueType::Real,
            |v, value| {
                if !value.is_finite() {
                    return Err(format!(
                        "{} = {value} is not a finite number; its range is {}",
                        v.name,
                        v.range_text()
                    ));
                }
                Self::in_range(v, value, &value)
            },
            |m, vr, value, phase| m.validate_real(vr, value, phase),
            |m, vr, value| m.set_real(vr, value),
            |value| value.to_string(),
        )
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[fmi2Boolean]) -> Result<(), String> {
        self.set_checked(
            vrs,
            values,
            ValueType::Boolean,
            |_, _| Ok(()),
            |m, vr, value, phase| m.validate_boolean(vr, value != 0, phase),
            |m, vr, value| m.set_boolean(vr, value != 0),
            |value| (value != 0).to_string(),
        )
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not a finite number"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "stopTime = {stop} must be a finite number >= startTime = {start}"
                ));
            }
        }
        self.model.setup_experiment(start, stop);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) {
        self.state = State::InitializationMode;
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), String> {
        match self.model.exit_initialization(&mut self.logger) {
            Ok(()) => {
                self.state = State::StepComplete;
                Ok(())
            }
            Err(e) => {
                self.state = State::Error;
                Err(format!(
                    "{e}; the instance is now in the error state: call fmi2Reset, set consistent parameters and initialize again"
                ))
            }
        }
    }

    pub fn terminate(&mut self) {
        self.state = State::Terminated;
    }

    /// Back to what fmi2Instantiate left: a new model from the same
    /// instantiation context. The logging settings and the FMU states
    /// handed out are the master's and stay.
    pub fn reset(&mut self) -> Result<(), String> {
        match M::instantiate(&self.context) {
            Ok(model) => {
                self.model = model;
                self.state = State::Instantiated;
                self.last_step = S::fmi2OK;
                Ok(())
            }
            Err(e) => {
                self.state = State::Error;
                Err(format!(
                    "re-instantiating the model failed: {e}; the instance is in the error state"
                ))
            }
        }
    }

    pub fn do_step(&mut self, current: f64, step: f64) -> Result<fmi2Status, String> {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!(
                "communicationStepSize = {step} must be a finite number > 0"
            ));
        }
        let time = self.model.time();
        if !current.is_finite() || (current - time).abs() > 1e-9 * time.abs().max(1.0) {
            return Err(format!(
                "currentCommunicationPoint = {current} is not the FMU's current time {time} \
                 (steps must follow each other; restore an FMU state to go back)"
            ));
        }
        self.logger.take_warned();
        match self.model.do_step(time, step, &mut self.logger) {
            Ok(StepOutcome::Completed) => {
                let status = if self.logger.take_warned() {
                    S::fmi2Warning
                } else {
                    S::fmi2OK
                };
                self.last_step = status;
                Ok(status)
            }
            Ok(StepOutcome::Discarded {
                last_successful_time,
            }) => {
                self.state = State::StepFailed;
                self.last_step = S::fmi2Discard;
                self.logger.warning(&format!(
                    "fmi2DoStep: the step from t = {time} by {step} s was discarded at t = {last_successful_time}; \
                     the FMU asks to end the simulation there (fmi2Terminated)"
                ));
                Ok(S::fmi2Discard)
            }
            Err(e) => {
                self.state = State::Error;
                Err(format!(
                    "the step from t = {time} by {step} s failed: {e}; the instance is now in the error \
                     state with its state at t = {time}: restore an FMU state (fmi2SetFMUstate) or call fmi2Reset"
                ))
            }
        }
    }

    fn layer_state(&self) -> LayerState {
        LayerState {
            state: self.state,
            last_step: status_code(self.last_step),
        }
    }

    fn fmu_state(&self, handle: usize) -> Result<&FmuState, String> {
        self.fmu_states
            .get(&handle)
            .map(|b| &**b)
            .ok_or_else(|| format!("{handle:#x} is not an FMU state of this instance"))
    }

    /// Stores `bytes` as a new FMU state, or over `existing` (non-zero) if
    /// that is one of this instance's; returns the handle.
    fn store(&mut self, existing: usize, bytes: Vec<u8>) -> Result<usize, String> {
        if existing == 0 {
            let boxed = Box::new(FmuState { bytes });
            let handle = &*boxed as *const FmuState as usize;
            self.fmu_states.insert(handle, boxed);
            Ok(handle)
        } else {
            let slot = self
                .fmu_states
                .get_mut(&existing)
                .ok_or_else(|| format!("{existing:#x} is not an FMU state of this instance"))?;
            slot.bytes = bytes;
            Ok(existing)
        }
    }

    /// fmi2GetFMUstate: a snapshot of the layer state and the model.
    pub fn get_fmu_state(&mut self, existing: usize) -> Result<usize, String> {
        let bytes = snapshot::encode(&self.guid, self.layer_state(), &self.model.serialize());
        self.store(existing, bytes)
    }

    /// fmi2SetFMUstate: restores a snapshot; on error nothing changes.
    pub fn set_fmu_state(&mut self, handle: usize) -> Result<(), String> {
        // The fields apart: the snapshot is read while the model is written.
        let bytes = &self
            .fmu_states
            .get(&handle)
            .ok_or_else(|| format!("{handle:#x} is not an FMU state of this instance"))?
            .bytes;
        let (layer, model_bytes) = snapshot::decode(bytes, &self.guid)?;
        self.model
            .deserialize(model_bytes)
            .map_err(|e| format!("the model refused the FMU state: {e}"))?;
        self.state = layer.state;
        self.last_step = status_from_code(layer.last_step);
        Ok(())
    }

    pub fn free_fmu_state(&mut self, handle: usize) -> Result<(), String> {
        self.fmu_states
            .remove(&handle)
            .map(drop)
            .ok_or_else(|| format!("{handle:#x} is not an FMU state of this instance"))
    }

    pub fn serialized_size(&self, handle: usize) -> Result<usize, String> {
        Ok(self.fmu_state(handle)?.bytes.len())
    }

    pub fn serialize(&self, handle: usize, out: &mut [u8]) -> Result<(), String> {
        let bytes = &self.fmu_state(handle)?.bytes;
        if out.len() != bytes.len() {
            return Err(format!(
                "size = {} but this FMU state serializes to {} bytes (fmi2SerializedFMUstateSize)",
                out.len(),
                bytes.len()
            ));
        }
        out.copy_from_slice(bytes);
        Ok(())
    }

    /// fmi2DeSerializeFMUstate: checks the buffer (format, GUID, length,
    /// checksum) and keeps it as an FMU state; the instance is not changed.
    pub fn deserialize(&mut self, bytes: &[u8], existing: usize) -> Result<usize, String> {
        snapshot::decode(bytes, &self.guid)?;
        self.store(existing, bytes.to_vec())
    }

    #[cfg(test)]
    pub fn fmu_state_count(&self) -> usize {
        self.fmu_states.len()
    }

    pub fn last_step_status(&self) -> fmi2Status {
        self.last_step
    }

    /// Time reached by the last step (the model's time).
    pub fn last_successful_time(&self) -> f64 {
        self.model.time()
    }

    /// fmi2Terminated: after a discarded step the FMU cannot go on past
    /// fmi2LastSuccessfulTime.
    pub fn terminated(&self) -> bool {
        self.last_step == S::fmi2Discard
    }
}
