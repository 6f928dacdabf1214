//! Fuzz target (a): arbitrary sequences of FMI 2.0 calls with arbitrary arguments on one or two
//! instances. The decoding and the checks live in tests/support/call_sequence.rs, shared with
//! tests/fuzz_regressions.rs, which replays the corpus and every crash under `cargo test`.
#![no_main]

#[path = "../../tests/support/call_sequence.rs"]
mod call_sequence;

libfuzzer_sys::fuzz_target!(|data: &[u8]| call_sequence::call_sequence(data));
