//! Fuzz target (b): fmi2DeSerializeFMUstate on arbitrary bytes and on mutated valid states, then
//! restoring, reading and stepping whatever was accepted (tests/support/call_sequence.rs).
#![no_main]

#[path = "../../tests/support/call_sequence.rs"]
mod call_sequence;

libfuzzer_sys::fuzz_target!(|data: &[u8]| call_sequence::deserialize(data));
