//! Replays the fuzz corpus and every crash reproducer through the fuzz targets' own logic
//! (tests/support/call_sequence.rs), so whatever the fuzzer once found stays fixed: every file in
//! fuzz/regressions/<target>/ (crash, timeout and leak inputs that `cargo xtask fuzz` copies
//! there) and in fuzz/corpus/<target>/ (the inputs that reached new code).

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

#[path = "support/call_sequence.rs"]
mod call_sequence;

/// Longer than any input takes (the fuzz runs time out at 10 s on an optimized build); an input
/// that takes longer is a hang, as libFuzzer's -timeout reports.
const TIME_LIMIT: Duration = Duration::from_secs(30);

const TARGETS: [(&str, fn(&[u8])); 2] = [("call_sequence", call_sequence::call_sequence), ("deserialize", call_sequence::deserialize)];

fn inputs(folder: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)
        .map(|entries| entries.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect())
        .unwrap_or_default();
    files.sort();
    files
}

/// Seeds that are always replayed, whatever the corpus holds: the empty input and a few
/// hand-written sequences (a full run, an error and a reset, FMU state round trips).
fn seeds() -> Vec<Vec<u8>> {
    vec![
        vec![],
        // setup+initialize, a burst of 60 steps of 10 ms, read Reals, terminate.
        vec![23, 9, 60, 1, 12, 4, 2, 33, 34, 40, 5],
        // a step before initialization (error), reset, initialize, steps, save state, restore.
        vec![7, 6, 6, 23, 9, 20, 0, 20, 0, 9, 10, 1, 21, 0, 12, 3, 32, 33, 35],
        // serialize round trip with and without a corrupted byte.
        vec![23, 9, 30, 1, 20, 1, 22, 1, 1, 0, 22, 1, 1, 0, 0, 5, 0, 7],
    ]
}

#[test]
fn fuzz_corpus_and_regressions_replay_cleanly() {
    // One test function: the targets' log capture and FMU-state registry are process-wide.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut replayed = 0;
    let mut failures = Vec::new();
    let started = Instant::now();
    for (target, run) in TARGETS {
        for seed in seeds() {
            run(&seed);
            replayed += 1;
        }
        for folder in [root.join("regressions").join(target), root.join("corpus").join(target)] {
            for file in inputs(&folder) {
                let data = std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
                // In a thread of its own, so a hang fails the test instead of blocking it (the
                // hung thread ends with the test process).
                let (done, outcome) = mpsc::channel();
                std::thread::spawn(move || {
                    let result = std::panic::catch_unwind(|| run(&data)).map_err(|panic| {
                        panic.downcast_ref::<String>().cloned().or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                    });
                    let _ = done.send(result);
                });
                match outcome.recv_timeout(TIME_LIMIT) {
                    Ok(Ok(())) => {}
                    Ok(Err(message)) => failures.push(format!("{target}: {} fails: {}", file.display(), message.unwrap_or_default())),
                    Err(_) => failures.push(format!("{target}: {} does not return within {TIME_LIMIT:?} (a hang)", file.display())),
                }
                replayed += 1;
            }
        }
    }
    eprintln!("replayed {replayed} fuzz inputs in {:.1} s", started.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "{} of {replayed} fuzz inputs fail (replay one with FUZZ_TRACE=1 cargo fuzz run <target> <file> to see its calls):\n{}", failures.len(), failures.join("\n"));
}
