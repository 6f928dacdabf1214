//! The co-simulation state machine of FMI 2.0 §4.2.4: the states and, for each function, the
//! states it may be called in (one mask per function, as in the Reference FMUs).

use super::status::{FmiError, FmiResult};

/// The states of an FMI 2.0 co-simulation slave.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelState {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Initialized; between steps.
    StepComplete,
    /// A step returned fmi2Discard; the run cannot go on but outputs are readable.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After a call returned fmi2Error.
    Error,
    /// After a call returned fmi2Fatal.
    Fatal,
}

impl ModelState {
    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// A set of states, as a bit mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateMask(u8);

impl StateMask {
    const fn of(states: &[ModelState]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        Self(bits)
    }

    /// Whether the mask holds `state`.
    pub fn contains(self, state: ModelState) -> bool {
        self.0 & state.bit() != 0
    }
}

use ModelState::*;

/// Every state an instance can be freed or reset in.
const ANY_LIVE: StateMask = StateMask::of(&[Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error]);
/// States whose values can be read (FMI 2.0 §4.2.4 table: fmi2GetXXX).
const READABLE: StateMask = StateMask::of(&[InitializationMode, StepComplete, StepFailed, Terminated, Error]);

/// The FMI functions that take an instance, for the allowed-state check and the log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    DoStep,
    GetStatus,
}

impl Call {
    /// The states this function may be called in.
    pub fn allowed(self) -> StateMask {
        match self {
            Call::SetDebugLogging | Call::Reset => ANY_LIVE,
            Call::SetupExperiment | Call::EnterInitializationMode => StateMask::of(&[Instantiated]),
            Call::ExitInitializationMode => StateMask::of(&[InitializationMode]),
            Call::Terminate => StateMask::of(&[StepComplete, StepFailed]),
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => READABLE,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
                StateMask::of(&[Instantiated, InitializationMode, StepComplete])
            }
            Call::DoStep => StateMask::of(&[StepComplete]),
            Call::GetStatus => StateMask::of(&[StepComplete, StepFailed, Terminated]),
        }
    }

    /// Ok when `state` allows this call, else the error the standard asks for.
    pub fn check(self, state: ModelState) -> FmiResult {
        if self.allowed().contains(state) {
            Ok(())
        } else {
            Err(FmiError::error(format!("not allowed in state {state:?} (illegal call sequence, FMI 2.0 section 4.2.4)")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        assert!(Call::DoStep.check(StepComplete).is_ok());
        for state in [Instantiated, InitializationMode, StepFailed, Terminated, Error, Fatal] {
            assert!(Call::DoStep.check(state).is_err(), "{state:?}");
        }
    }

    #[test]
    fn nothing_but_free_is_allowed_after_fatal() {
        for call in [Call::Reset, Call::GetReal, Call::SetReal, Call::SetDebugLogging, Call::Terminate] {
            assert!(call.check(Fatal).is_err(), "{call:?}");
        }
    }

    #[test]
    fn values_are_readable_after_an_error_but_not_writable() {
        assert!(Call::GetReal.check(Error).is_ok());
        assert!(Call::SetReal.check(Error).is_err());
        assert!(Call::Reset.check(Error).is_ok());
    }
}
