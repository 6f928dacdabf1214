//! What the in-process FMI tests share: the importer callbacks.

use fmi_sys::fmi2::fmi2CallbackFunctions;

/// Callbacks with fmi-sys's C logger shim, which formats the message printf-style as real
/// importers do and forwards it to the `log` crate.
pub fn logging_callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}
