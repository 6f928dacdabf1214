//! `cargo xtask bench`: every benchmark of the FMU, and `target/bench/summary.md`.
//!
//! 1. Packages `target/fmu/vehicle.fmu` and extracts its binary and model description to
//!    `target/bench/vehicle/`: the C-ABI benchmark loads what users get.
//! 2. Builds the trivial FMU of `benches/trivial_fmu` (gcc, zip) into `target/bench/trivial.fmu`.
//! 3. Runs the criterion benchmarks `benches/model.rs` and `benches/c_abi.rs` (results under
//!    `target/bench/criterion`), then `benches/fmpy_bench.py` in the venv.
//! 4. Writes the table of medians, the budgets and the machine to `target/bench/summary.md`.

use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{cargo, root, run};

/// The trivial FMU's model identifier.
const TRIVIAL: &str = "trivial";

/// The budgets of issue 6 (§2).
const LINEAR_BUDGET_NS: f64 = 100.0;
const LOAD_DEPENDENT_BUDGET_NS: f64 = 300.0;
const FMPY_BUDGET_RATIO: f64 = 1.1;

/// Runs every benchmark and writes `target/bench/summary.md`.
pub fn bench() -> Result<(), String> {
    crate::setup::ensure_libclang()?;
    let load_before = load_average();
    let out = root().join("target/bench");
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;

    let fmu = crate::package::build()?;
    let vehicle_dir = out.join("vehicle");
    extract(&fmu, &vehicle_dir, &["modelDescription.xml", "binaries/linux64/vehicle.so"])?;
    let trivial_fmu = build_trivial_fmu(&out)?;

    let criterion = out.join("criterion");
    // Fresh results only: a benchmark renamed or dropped must not linger in the table.
    let _ = std::fs::remove_dir_all(&criterion);
    run(cargo()
        .args(["bench", "--bench", "model", "--bench", "c_abi"])
        .env("CRITERION_HOME", &criterion)
        .env("VEHICLE_SO", vehicle_dir.join("binaries/linux64/vehicle.so"))
        .env("VEHICLE_MODEL_DESCRIPTION", vehicle_dir.join("modelDescription.xml"))
        .env("TRIVIAL_SO", out.join("trivial/binaries/linux64/trivial.so")))?;

    let python = crate::setup::ensure_venv()?;
    let fmpy_json = out.join("fmpy.json");
    run(Command::new(&python).arg(root().join("benches/fmpy_bench.py")).arg(&fmu).arg(&trivial_fmu).arg(&fmpy_json).arg("7"))?;

    let medians = criterion_medians(&criterion)?;
    let fmpy = std::fs::read_to_string(&fmpy_json).map_err(|e| format!("cannot read {}: {e}", fmpy_json.display()))?;
    let fmpy: serde_json::Value = serde_json::from_str(&fmpy).map_err(|e| format!("{}: {e}", fmpy_json.display()))?;
    let load = format!("load average (1 min) {load_before} at the start, {} at the end", load_average());
    let summary = summary(&medians, &fmpy, &load);
    let path = out.join("summary.md");
    std::fs::write(&path, &summary).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("{summary}");
    eprintln!("xtask: wrote {}", path.display());
    Ok(())
}

/// Extracts `names` from the zip archive `archive` into `dir`, keeping their paths.
fn extract(archive: &Path, dir: &Path, names: &[&str]) -> Result<(), String> {
    let file = std::fs::File::open(archive).map_err(|e| format!("cannot open {}: {e}", archive.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", archive.display()))?;
    for name in names {
        let mut entry = zip.by_name(name).map_err(|e| format!("{}: {name}: {e}", archive.display()))?;
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(|e| format!("{}: {name}: {e}", archive.display()))?;
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().expect("a file in a folder")).map_err(|e| e.to_string())?;
        std::fs::write(&path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    Ok(())
}

/// Compiles `benches/trivial_fmu/trivial.c` and zips it with its model description.
fn build_trivial_fmu(out: &Path) -> Result<PathBuf, String> {
    let sources = root().join("benches/trivial_fmu");
    let binary = out.join(format!("{TRIVIAL}/binaries/linux64/{TRIVIAL}.so"));
    std::fs::create_dir_all(binary.parent().expect("binaries/linux64")).map_err(|e| e.to_string())?;
    run(Command::new("gcc")
        .args(["-O2", "-shared", "-fPIC", "-fvisibility=hidden", "-o"])
        .arg(&binary)
        .arg(sources.join("trivial.c")))
    .map_err(|e| format!("{e}\nxtask: the trivial FMU needs a C compiler (Debian: apt-get install gcc)"))?;
    let fmu = out.join(format!("{TRIVIAL}.fmu"));
    let file = std::fs::File::create(&fmu).map_err(|e| format!("cannot create {}: {e}", fmu.display()))?;
    let mut archive = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, path) in [
        ("modelDescription.xml".to_string(), sources.join("modelDescription.xml")),
        (format!("binaries/linux64/{TRIVIAL}.so"), binary),
    ] {
        let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        archive.start_file(name, options).map_err(|e| e.to_string())?;
        archive.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    archive.finish().map_err(|e| e.to_string())?;
    Ok(fmu)
}

/// Median time (ns) of every criterion benchmark under `dir`, by its full id.
fn criterion_medians(dir: &Path) -> Result<BTreeMap<String, f64>, String> {
    let mut medians = BTreeMap::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(folder) = pending.pop() {
        let entries = std::fs::read_dir(&folder).map_err(|e| format!("cannot read {}: {e}", folder.display()))?;
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                if path.file_name().is_some_and(|n| n == "new") {
                    let read = |name: &str| -> Result<serde_json::Value, String> {
                        let file = path.join(name);
                        let text = std::fs::read_to_string(&file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
                        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))
                    };
                    let id = read("benchmark.json")?["full_id"].as_str().map(str::to_string);
                    let median = read("estimates.json")?["median"]["point_estimate"].as_f64();
                    if let (Some(id), Some(median)) = (id, median) {
                        medians.insert(id, median);
                    }
                } else {
                    pending.push(path);
                }
            }
        }
    }
    if medians.is_empty() {
        return Err(format!("no criterion results under {}", dir.display()));
    }
    Ok(medians)
}

/// The 1-minute load average (how busy the machine was with other work).
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg").ok().and_then(|s| s.split_whitespace().next().map(str::to_string)).unwrap_or_else(|| "?".into())
}

/// Sorts benchmark ids with a numeric last part (a step size, an instance count) by its value.
fn natural_order(a: &str, b: &str) -> std::cmp::Ordering {
    let split = |id: &str| {
        let (head, tail) = id.rsplit_once('/').unwrap_or(("", id));
        (head.to_string(), tail.parse::<f64>().ok(), tail.to_string())
    };
    let ((ha, na, ta), (hb, nb, tb)) = (split(a), split(b));
    ha.cmp(&hb).then(match (na, nb) {
        (Some(x), Some(y)) => x.total_cmp(&y),
        _ => ta.cmp(&tb),
    })
}

/// The CPU model and core count, from lscpu (the machine the numbers hold for).
fn machine() -> String {
    let lscpu = Command::new("lscpu").output().map(|o| String::from_utf8_lossy(&o.stdout).into_owned()).unwrap_or_default();
    let field = |name: &str| {
        lscpu.lines().find_map(|line| line.strip_prefix(name).map(|rest| rest.trim().to_string())).unwrap_or_else(|| "?".into())
    };
    format!("{}, {} CPU(s)", field("Model name:"), field("CPU(s):"))
}

fn ns(value: Option<f64>) -> String {
    match value {
        Some(v) if v >= 10_000.0 => format!("{:.1} µs", v / 1000.0),
        Some(v) => format!("{v:.0} ns"),
        None => "—".into(),
    }
}

fn verdict(holds: Option<bool>) -> &'static str {
    match holds {
        Some(true) => "holds",
        Some(false) => "**missed**",
        None => "not measured",
    }
}

/// The markdown summary.
fn summary(medians: &BTreeMap<String, f64>, fmpy: &serde_json::Value, load: &str) -> String {
    let get = |id: &str| medians.get(id).copied();
    let mut s = String::new();
    s.push_str("# vehicle.fmu benchmarks\n\n");
    s.push_str(&format!(
        "Machine: {}; {load}. Times are medians of criterion's samples, in thread CPU time (other processes \
         on the cores do not count, though they still share caches and the host); fmpy runs are process CPU \
         time, 7 rounds. Written by `cargo xtask bench`.\n\n",
        machine()
    ));

    let c_abi = |variant: &str| get(&format!("c_abi/do_step_1ms_get_real/{variant}"));
    let linear = c_abi("linear_3dof");
    let load = [c_abi("load_dependent_elastic"), c_abi("load_dependent_report")];
    let load_worst = load.iter().flatten().copied().fold(None, |m: Option<f64>, v| Some(m.map_or(v, |m| m.max(v))));
    let ratio = fmpy["vehicle_r"]["paired_ratio_median"].as_f64();
    s.push_str("## Budgets (issue 6)\n\n| budget | measured | limit | |\n|---|---|---|---|\n");
    s.push_str(&format!(
        "| linear 3-DoF, fmi2DoStep(1 ms) + fmi2GetReal through the C ABI | {} | {LINEAR_BUDGET_NS:.0} ns | {} |\n",
        ns(linear),
        verdict(linear.map(|v| v <= LINEAR_BUDGET_NS))
    ));
    s.push_str(&format!(
        "| load-dependent 3-DoF (elastic / report transfer), same | {} / {} | {LOAD_DEPENDENT_BUDGET_NS:.0} ns | {} |\n",
        ns(load[0]),
        ns(load[1]),
        verdict(load_worst.map(|v| v <= LOAD_DEPENDENT_BUDGET_NS))
    ));
    s.push_str(&format!(
        "| fmpy simulate_fmu, 100 s at 1 ms, output r: vehicle / trivial FMU (median of per-round ratios) | {} | {FMPY_BUDGET_RATIO} | {} |\n\n",
        ratio.map_or("—".into(), |r| format!("{r:.3}")),
        verdict(ratio.map(|r| r <= FMPY_BUDGET_RATIO))
    ));

    let section = |s: &mut String, title: &str, prefix: &str, note: &str| {
        let mut rows: Vec<_> = medians.iter().filter(|(id, _)| id.starts_with(prefix)).collect();
        rows.sort_by(|(a, _), (b, _)| natural_order(a, b));
        if rows.is_empty() {
            return;
        }
        s.push_str(&format!("## {title}\n\n{note}\n\n| benchmark | median |\n|---|---|\n"));
        for (id, median) in rows {
            s.push_str(&format!("| {} | {} |\n", &id[prefix.len()..], ns(Some(*median))));
        }
        s.push('\n');
    };
    section(
        &mut s,
        "Model alone: one 1 ms Simulation::step",
        "model/",
        "Sine with dwell from t = 0 for the variants, restarted every 2.5 s; maneuvers 0–4 on the linear \
         3-DoF model with 10 s cycles (maneuver 0 with delta = 0.01 rad). `step_1ms_and_outputs` adds \
         Simulation::outputs after every step.",
    );
    section(
        &mut s,
        "Through the C ABI: fmi2DoStep + one fmi2GetReal",
        "c_abi/do_step_1ms_get_real/",
        "The packaged binary, dlopened; sine with dwell from t = 0, instance reset every 2.5 s (outside the \
         timing). `trivial_fmu` is the same harness around the trivial FMU.",
    );
    section(
        &mut s,
        "How cost grows: communication step (per fmi2DoStep + fmi2GetReal)",
        "c_abi/step_size/",
        "Internal steps: at most 10 ms (exact, linear) or 1 ms (RK4, load-dependent).",
    );
    section(
        &mut s,
        "How cost grows: instances stepped round-robin (per fmi2DoStep + fmi2GetReal)",
        "c_abi/instances_round_robin/",
        "1 ms steps, every instance its own vehicle.",
    );
    section(
        &mut s,
        "How cost grows: fmi2SetReal before every fmi2DoStep(1 ms) + fmi2GetReal",
        "c_abi/set_real_do_step_get_real/",
        "The same value again (cached), a parameter the dynamics do not see (maneuver_amplitude), one they \
         do (K_phi_f: a new exact discretization and eigenvalues each step), the speed input u.",
    );

    s.push_str(
        "## Through fmpy: simulate_fmu, 100 s at output_interval 1 ms\n\n| run | CPU time (median) | / trivial | fastest | / trivial | median of per-round ratios |\n|---|---|---|---|---|---|\n",
    );
    if let Some(runs) = fmpy.as_object() {
        for (name, run) in runs.iter().filter(|(name, _)| !name.starts_with('_')) {
            let seconds = |key: &str| run[key].as_f64().map_or("—".into(), |v| format!("{v:.3} s"));
            let ratio = |key: &str| run[key].as_f64().map_or("—".into(), |v| format!("{v:.3}"));
            s.push_str(&format!(
                "| {name} | {} | {} | {} | {} | {} |\n",
                seconds("cpu_median_s"),
                ratio("ratio_to_trivial"),
                seconds("cpu_min_s"),
                ratio("ratio_min_to_trivial"),
                ratio("paired_ratio_median")
            ));
        }
    }
    s.push_str("\n`vehicle_all_outputs` records all 23 outputs (fmpy's recorder reads and stores them every step).\n");
    s
}
