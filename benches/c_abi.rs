//! Through the C ABI, as a native master pays it: the packaged binary is loaded with dlopen
//! (libloading), instantiated through `fmi2Instantiate`, and each timed iteration is one
//! `fmi2DoStep` plus one `fmi2GetReal` of one output (`r`).
//!
//! The binary is `$VEHICLE_SO` (`cargo xtask bench` passes `binaries/linux64/vehicle.so`
//! extracted from `target/fmu/vehicle.fmu`), else `target/release/libvehicle.so`; the value
//! references and GUID come from `$VEHICLE_MODEL_DESCRIPTION` (the FMU's modelDescription.xml),
//! else the checked-in `modelDescription/modelDescription.xml`. Nothing of the crate is linked.
//! With `$TRIVIAL_SO` (benches/trivial_fmu, built by `cargo xtask bench`) the trivial FMU runs in
//! the same harness first: the floor of a C call pair.
//!
//! Time is the thread's CPU time (benches/common), so other processes on the cores do not count.
//!
//! Excitation: the sine with dwell (maneuver 4) from t = 0, and every instance is reset and
//! re-initialized every 2.5 s of simulated time (the sine with dwell lasts 1.93 s), outside the
//! timed region; the first step after each reset is not timed either (it computes the exact
//! discretization of the regular step once). The kinks of the maneuver (three per cycle, none on
//! the 1 ms grid) are timed: a master running the maneuver pays them.

use std::collections::HashMap;
use std::ffi::CString;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

mod common;

use common::thread_cpu_time;
use criterion::{BenchmarkId, Criterion};
use fmi_sys::fmi2::*;
use libloading::Library;

/// Simulated time between resets, s.
const CYCLE_TIME: f64 = 2.5;
/// Forward speed, m/s (60 mph).
const SPEED: f64 = 26.8224;

fn manifest_path(relative: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// The exported functions a co-simulation master calls here.
struct Fmu {
    _library: Library,
    guid: CString,
    /// The importer callbacks (fmi-sys's C logger shim); they outlive every instance.
    callbacks: Box<fmi2CallbackFunctions>,
    /// Value reference of each variable, by name (each type has its own numbering).
    vr: HashMap<String, u32>,
    instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component,
    free: unsafe extern "C" fn(fmi2Component),
    setup: unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    enter: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    exit: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    get_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status,
    set_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status,
    set_integer: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status,
    set_boolean: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status,
}

/// The value of attribute `name` in an XML start tag.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(&tag[start..start + tag[start..].find('"')?])
}

impl Fmu {
    fn load() -> Fmu {
        let binary = std::env::var_os("VEHICLE_SO").map_or_else(|| manifest_path("target/release/libvehicle.so"), PathBuf::from);
        let description = std::env::var_os("VEHICLE_MODEL_DESCRIPTION")
            .map_or_else(|| manifest_path("modelDescription/modelDescription.xml"), PathBuf::from);
        eprintln!("c_abi: binary {}, model description {}", binary.display(), description.display());
        let xml = std::fs::read_to_string(&description).unwrap_or_else(|e| panic!("{}: {e}", description.display()));
        let root_tag = &xml[xml.find("<fmiModelDescription").expect("fmiModelDescription")..];
        let guid = CString::new(attribute(root_tag, "guid").expect("guid")).unwrap();
        let vr = xml
            .split("<ScalarVariable")
            .skip(1)
            .map(|tag| {
                let tag = &tag[..tag.find('>').unwrap()];
                (attribute(tag, "name").unwrap().to_string(), attribute(tag, "valueReference").unwrap().parse().unwrap())
            })
            .collect();
        // SAFETY: the library is an FMI 2.0 binary; each symbol has the type of fmi2Functions.h.
        unsafe {
            let library = Library::new(&binary).unwrap_or_else(|e| panic!("dlopen {}: {e}", binary.display()));
            macro_rules! get {
                ($name:literal) => {
                    *library.get($name).unwrap_or_else(|e| panic!("{}: {e}", String::from_utf8_lossy($name)))
                };
            }
            Fmu {
                guid,
                callbacks: Box::new(fmi2CallbackFunctions {
                    logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
                    allocateMemory: None,
                    freeMemory: None,
                    stepFinished: None,
                    componentEnvironment: std::ptr::null_mut(),
                }),
                vr,
                instantiate: get!(b"fmi2Instantiate"),
                free: get!(b"fmi2FreeInstance"),
                setup: get!(b"fmi2SetupExperiment"),
                enter: get!(b"fmi2EnterInitializationMode"),
                exit: get!(b"fmi2ExitInitializationMode"),
                reset: get!(b"fmi2Reset"),
                do_step: get!(b"fmi2DoStep"),
                get_real: get!(b"fmi2GetReal"),
                set_real: get!(b"fmi2SetReal"),
                set_integer: get!(b"fmi2SetInteger"),
                set_boolean: get!(b"fmi2SetBoolean"),
                _library: library,
            }
        }
    }

    fn vr(&self, name: &str) -> u32 {
        *self.vr.get(name).unwrap_or_else(|| panic!("no variable {name}"))
    }
}

fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what}");
}

/// A model variant: the structural switches set before initialization.
#[derive(Clone, Copy)]
struct Variant {
    name: &'static str,
    roll_dof: bool,
    load_dependent: bool,
    load_transfer: i32,
}

const LINEAR_2DOF: Variant = Variant { name: "linear_2dof", roll_dof: false, load_dependent: false, load_transfer: 1 };
const LINEAR_3DOF: Variant = Variant { name: "linear_3dof", roll_dof: true, load_dependent: false, load_transfer: 1 };
const LOAD_ELASTIC: Variant = Variant { name: "load_dependent_elastic", roll_dof: true, load_dependent: true, load_transfer: 1 };
const LOAD_REPORT: Variant = Variant { name: "load_dependent_report", roll_dof: true, load_dependent: true, load_transfer: 2 };

/// One instance with its own simulated time.
struct Slave<'a> {
    fmu: &'a Fmu,
    c: fmi2Component,
    variant: Variant,
    time: f64,
    steps: u64,
}

impl<'a> Slave<'a> {
    fn new(fmu: &'a Fmu, variant: Variant) -> Self {
        let name = CString::new(format!("bench_{}", variant.name)).unwrap();
        // SAFETY: the arguments are valid for the call; loggingOn = false.
        let c = unsafe {
            (fmu.instantiate)(name.as_ptr(), fmi2Type_fmi2CoSimulation, fmu.guid.as_ptr(), std::ptr::null(), &*fmu.callbacks, 0, 0)
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let mut slave = Slave { fmu, c, variant, time: 0.0, steps: 0 };
        slave.initialize();
        slave
    }

    /// Sets the variant up and initializes at t = 0 (after fmi2Instantiate or fmi2Reset).
    fn initialize(&mut self) {
        let fmu = self.fmu;
        let v = self.variant;
        // SAFETY: valid instance and one-element arrays.
        unsafe {
            ok((fmu.set_boolean)(self.c, &fmu.vr("roll_dof"), 1, &i32::from(v.roll_dof)), "roll_dof");
            ok((fmu.set_boolean)(self.c, &fmu.vr("load_dependent_tires"), 1, &i32::from(v.load_dependent)), "load_dependent_tires");
            ok((fmu.set_integer)(self.c, &fmu.vr("load_transfer"), 1, &v.load_transfer), "load_transfer");
            ok((fmu.set_integer)(self.c, &fmu.vr("maneuver"), 1, &4), "maneuver");
            ok((fmu.set_real)(self.c, &fmu.vr("maneuver_start"), 1, &0.0), "maneuver_start");
            ok((fmu.set_real)(self.c, &fmu.vr("u"), 1, &SPEED), "u");
            ok((fmu.setup)(self.c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
            ok((fmu.enter)(self.c), "fmi2EnterInitializationMode");
            ok((fmu.exit)(self.c), "fmi2ExitInitializationMode");
        }
        self.time = 0.0;
        self.steps = 0;
    }

    /// Back to rest when the cycle is over, plus the untimed first step (outside any timing).
    fn restart_if_due(&mut self, step: f64) {
        if self.steps == 0 || self.time + step > CYCLE_TIME * (1.0 + 1e-12) {
            if self.steps != 0 || self.time != 0.0 {
                // SAFETY: valid instance.
                ok(unsafe { (self.fmu.reset)(self.c) }, "fmi2Reset");
                self.initialize();
            }
            self.step(step);
        }
    }

    /// One fmi2DoStep(step) and one fmi2GetReal of r.
    #[inline(always)]
    fn step(&mut self, step: f64) -> f64 {
        let r = self.fmu.vr("r");
        self.step_with(step, r)
    }

    #[inline(always)]
    fn step_with(&mut self, step: f64, r: u32) -> f64 {
        let mut value = 0.0;
        // SAFETY: valid instance and one-element arrays.
        unsafe {
            ok((self.fmu.do_step)(self.c, self.time, step, 1), "fmi2DoStep");
            ok((self.fmu.get_real)(self.c, &r, 1, &mut value), "fmi2GetReal");
        }
        self.steps += 1;
        self.time = self.steps as f64 * step;
        value
    }

    /// Steps that fit before the next restart.
    fn steps_left(&self, step: f64) -> u64 {
        ((CYCLE_TIME - self.time) / step + 1e-9).floor().max(0.0) as u64
    }
}

impl Drop for Slave<'_> {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { (self.fmu.free)(self.c) }
    }
}

/// Times `iters` × (optional `before` + fmi2DoStep(step) + fmi2GetReal) round-robin over `slaves`.
fn timed(iters: u64, slaves: &mut [Slave], step: f64, mut before: impl FnMut(&Slave, u64)) -> Duration {
    let r = slaves[0].fmu.vr("r");
    let mut total = Duration::ZERO;
    let mut remaining = iters;
    let mut k = 0u64;
    while remaining > 0 {
        for slave in slaves.iter_mut() {
            slave.restart_if_due(step);
        }
        let rounds = slaves.iter().map(|s| s.steps_left(step)).min().unwrap().max(1);
        let n = remaining.min(rounds * slaves.len() as u64);
        let start = thread_cpu_time();
        let mut done = 0;
        'chunk: loop {
            for slave in slaves.iter_mut() {
                if done == n {
                    break 'chunk;
                }
                before(slave, k);
                black_box(slave.step_with(step, r));
                k += 1;
                done += 1;
            }
        }
        total += thread_cpu_time() - start;
        remaining -= n;
    }
    total
}

fn config() -> Criterion {
    Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2))
}

fn step_1ms(c: &mut Criterion, fmu: &Fmu) {
    let mut group = c.benchmark_group("c_abi/do_step_1ms_get_real");
    for variant in [LINEAR_2DOF, LINEAR_3DOF, LOAD_ELASTIC, LOAD_REPORT] {
        let mut slaves = [Slave::new(fmu, variant)];
        group.bench_function(variant.name, |b| b.iter_custom(|iters| timed(iters, &mut slaves, 1e-3, |_, _| {})));
    }
    group.finish();
}

fn step_sizes(c: &mut Criterion, fmu: &Fmu) {
    for variant in [LINEAR_3DOF, LOAD_ELASTIC] {
        let mut group = c.benchmark_group(format!("c_abi/step_size/{}", variant.name));
        for step in [1e-4, 1e-3, 1e-2, 1e-1] {
            let mut slaves = [Slave::new(fmu, variant)];
            group.bench_function(BenchmarkId::from_parameter(step), |b| {
                b.iter_custom(|iters| timed(iters, &mut slaves, step, |_, _| {}))
            });
        }
        group.finish();
    }
}

fn instances(c: &mut Criterion, fmu: &Fmu) {
    for variant in [LINEAR_3DOF, LOAD_ELASTIC] {
        let mut group = c.benchmark_group(format!("c_abi/instances_round_robin/{}", variant.name));
        for n in [1usize, 2, 4, 8, 16, 32, 64] {
            let mut slaves: Vec<Slave> = (0..n).map(|_| Slave::new(fmu, variant)).collect();
            group.bench_function(BenchmarkId::from_parameter(n), |b| {
                b.iter_custom(|iters| timed(iters, &mut slaves, 1e-3, |_, _| {}))
            });
        }
        group.finish();
    }
}

/// A tunable parameter (or the speed input) set through fmi2SetReal before every step.
fn tunable(c: &mut Criterion, fmu: &Fmu) {
    let cases: [(&str, &str, [f64; 2]); 4] = [
        ("same_K_phi_f_every_step", "K_phi_f", [10846.543587, 10846.543587]),
        ("maneuver_amplitude_alternating", "maneuver_amplitude", [0.02, 0.025]),
        ("K_phi_f_alternating", "K_phi_f", [10846.543587, 11846.543587]),
        ("u_alternating", "u", [SPEED, SPEED + 0.01]),
    ];
    for variant in [LINEAR_3DOF, LOAD_ELASTIC] {
        let mut group = c.benchmark_group(format!("c_abi/set_real_do_step_get_real/{}", variant.name));
        for (name, variable, values) in cases {
            let vr = fmu.vr(variable);
            let mut slaves = [Slave::new(fmu, variant)];
            group.bench_function(name, |b| {
                b.iter_custom(|iters| {
                    timed(iters, &mut slaves, 1e-3, |slave, k| {
                        // SAFETY: valid instance and one-element arrays.
                        ok(unsafe { (fmu.set_real)(slave.c, &vr, 1, &values[(k % 2) as usize]) }, variable);
                    })
                })
            });
        }
        group.finish();
    }
}

/// The trivial FMU of benches/trivial_fmu (one state, one Euler step), when `$TRIVIAL_SO` names
/// its binary: the same harness around an FMU that computes nearly nothing, so its time is the
/// harness's and the C call's own.
fn trivial_reference(c: &mut Criterion) {
    let Some(path) = std::env::var_os("TRIVIAL_SO") else { return };
    type Instantiate = unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
    type GetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
    // SAFETY: the trivial FMU's binary and its fmi2Functions.h signatures.
    unsafe {
        let library = Library::new(&path).unwrap_or_else(|e| panic!("dlopen {}: {e}", PathBuf::from(&path).display()));
        let instantiate: Instantiate = *library.get(b"fmi2Instantiate").unwrap();
        let do_step: DoStep = *library.get(b"fmi2DoStep").unwrap();
        let get_real: GetReal = *library.get(b"fmi2GetReal").unwrap();
        let free: unsafe extern "C" fn(fmi2Component) = *library.get(b"fmi2FreeInstance").unwrap();
        let callbacks = fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let guid = c"{8c4e810f-3df3-4a00-8276-176fa3c9f000}";
        let instance = instantiate(c"trivial".as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
        assert!(!instance.is_null(), "the trivial FMU refused to instantiate");
        let mut steps = 0u64;
        c.bench_function("c_abi/do_step_1ms_get_real/trivial_fmu", |b| {
            b.iter_custom(|iters| {
                let start = thread_cpu_time();
                for _ in 0..iters {
                    let mut value = 0.0;
                    ok(do_step(instance, steps as f64 * 1e-3, 1e-3, 1), "fmi2DoStep");
                    ok(get_real(instance, &0, 1, &mut value), "fmi2GetReal");
                    black_box(value);
                    steps += 1;
                }
                thread_cpu_time() - start
            })
        });
        free(instance);
    }
}

fn main() {
    let fmu = Fmu::load();
    let mut c = config().configure_from_args();
    trivial_reference(&mut c);
    step_1ms(&mut c, &fmu);
    step_sizes(&mut c, &fmu);
    instances(&mut c, &fmu);
    tunable(&mut c, &fmu);
    c.final_summary();
}
