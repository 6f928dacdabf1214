//! A running simulation: the state, the time, and the step over one communication interval,
//! subdivided internally and split at the maneuver's kinks (SPEC §2, §5, §8).

use super::analysis::{self, Handling, LinearSystem};
use super::equations::{State, Vehicle, P, PHI, PSI, R, V, X, Y};
use super::equations::AxleForces;
use super::integration::{advance_steer, rk4_step_from, Augmented, Discretization, Heading, Trig, MAX_EXACT_STEP, MAX_RK4_STEP};
use super::maneuver::{ManeuverSignal, Segment, Shape, SteerPolynomial, SINE_OMEGA};
use super::outputs::{Diagnostics, Outputs, ATTACK_ANGLE_LIMIT, LATERAL_ACCELERATION_LIMIT_G};
use super::parameters::{ManeuverKind, Parameters};
use super::tires;
use super::validity::RuleViolation;

/// The inputs, held constant over a communication step (SPEC §8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Steer added to the maneuver, rad.
    pub delta: f64,
    /// Forward speed, m/s.
    pub u: f64,
}

/// Why a step could not be completed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepError {
    /// The state became non-finite during the step (an unstable vehicle); the state and time were
    /// left as they were before the step.
    NonFinite {
        /// The end of the step that failed, s.
        step_end: f64,
    },
}

/// A memo of a function of the speed u for the last two speeds (a master may alternate two).
#[derive(Clone, Copy, Debug)]
struct SpeedMemo<T: Copy> {
    slots: [Option<(f64, T)>; 2],
}

impl<T: Copy> SpeedMemo<T> {
    const EMPTY: Self = Self { slots: [None, None] };

    /// The value at u: remembered, or computed by `compute` (and remembered).
    #[inline]
    fn get(&mut self, u: f64, compute: impl FnOnce() -> T) -> T {
        for (speed, value) in self.slots.iter().flatten() {
            if same(*speed, u) {
                return *value;
            }
        }
        let value = compute();
        self.slots = [Some((u, value)), self.slots[0]];
        value
    }

    /// The entries whose value `keep` accepts.
    fn retain(&mut self, mut keep: impl FnMut(f64, &T) -> bool) {
        for slot in &mut self.slots {
            if slot.as_ref().is_some_and(|(u, value)| !keep(*u, value)) {
                *slot = None;
            }
        }
    }
}

/// Quantities that depend on the speed only, recomputed when u changes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SpeedDependent {
    u: f64,
    yaw_gain_ss: Option<f64>,
    max_eig_real: f64,
}

/// What the current time and state give for one set of inputs: the steer, the derivative and
/// the axle forces behind it, and the diagnostics. The end of a step computes it once for the
/// finiteness check, the outputs, the diagnostics and the next RK4 step's first stage.
#[derive(Clone, Copy, Debug)]
struct Evaluation {
    inputs: Inputs,
    delta: f64,
    derivative: State,
    forces: AxleForces,
    diagnostics: Diagnostics,
}

/// Whether two values are the same bits (a memo key: -0.0 and 0.0 differ, NaN equals itself).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

fn same_inputs(a: Inputs, b: Inputs) -> bool {
    same(a.delta, b.delta) && same(a.u, b.u)
}

/// Memos of pure functions, keyed by their exact arguments: a hit returns the very bits a fresh
/// computation would, so results never depend on what was cached (a restored FMU state steps on
/// bit-identically without them).
#[derive(Clone, Copy, Debug)]
struct Memos {
    /// sin and cos of the last ψ asked for (the end of a step is the start of the next).
    heading: Heading,
    /// The libm at the last grid point near ψ.
    heading_trig: Trig,
    /// The steer polynomial of a segment at a time (the end of a step is the start of the next).
    steer: Option<(Segment, f64, SteerPolynomial)>,
    /// The libm at the last grid point near the sine's phase.
    steer_trig: Trig,
}

impl Memos {
    fn new() -> Self {
        Self { heading: Heading::ZERO, heading_trig: Trig::default(), steer: None, steer_trig: Trig::default() }
    }

    /// `Heading::of(psi)`.
    #[inline]
    fn heading(&mut self, psi: f64) -> Heading {
        if !same(self.heading.psi, psi) {
            self.heading = Heading::of(psi, &mut self.heading_trig);
        }
        self.heading
    }

    /// `steer_polynomial(segment, t)`.
    #[inline]
    fn steer(&mut self, segment: &Segment, t: f64) -> SteerPolynomial {
        match self.steer {
            Some((s, time, polynomial)) if same(time, t) && s == *segment => polynomial,
            _ => {
                let polynomial = steer_polynomial(segment, t, &mut self.steer_trig);
                self.steer = Some((*segment, t, polynomial));
                polynomial
            }
        }
    }
}

/// `segment.polynomial_at(t)` with the sine's sine and cosine by `Trig` (the same to rounding).
#[inline]
fn steer_polynomial(segment: &Segment, t: f64, trig: &mut Trig) -> SteerPolynomial {
    match segment.shape {
        Shape::Sine { amplitude, origin } => {
            let (sin, cos) = trig.sin_cos(SINE_OMEGA * (t - origin));
            SteerPolynomial { sine: amplitude * sin, cosine: amplitude * cos, ..Default::default() }
        }
        Shape::Affine { .. } => segment.polynomial_at(t),
    }
}

/// Whether every value is finite, branch-free: x·0 is 0 for a finite x and NaN otherwise.
#[inline]
fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0; 4];
    for chunk in values.chunks(4) {
        for (lane, &x) in lanes.iter_mut().zip(chunk) {
            *lane += x * 0.0;
        }
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) == 0.0
}

/// ⌈q⌉, at least 1, for a finite q ≥ 0 (f64::ceil calls the libm on baseline x86-64).
fn substeps(q: f64) -> usize {
    let n = q as usize;
    (if (n as f64) < q { n + 1 } else { n }).max(1)
}

/// The time tolerance under which a kink counts as lying on a step boundary, s.
fn kink_tolerance(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}

/// A vehicle, its state and time, and the caches the step needs.
#[derive(Clone, Debug)]
pub struct Simulation {
    vehicle: Vehicle,
    handling: Handling,
    signal: ManeuverSignal,
    state: State,
    time: f64,
    /// Two exact discretizations: the regular internal step and the last odd one (the end of a
    /// communication step), so a run at a fixed step never recomputes an exponential. The pieces
    /// of a step split at a kink take the series of `augmented` instead; one too long for it
    /// only ever replaces slot 1.
    discretizations: [Option<Discretization>; 2],
    speed_dependent: SpeedMemo<SpeedDependent>,
    memos: Memos,
    /// The evaluation at the current time and state for the last inputs asked for; None after
    /// any change of the time or state.
    current: Option<Evaluation>,
    /// The linear system at u.
    systems: SpeedMemo<LinearSystem>,
    /// The Frobenius norm of the linear system's F at u.
    linear_norms: SpeedMemo<f64>,
    /// (u, the augmented system at u) for the pieces of steps split at a kink.
    augmented: Option<(f64, Augmented)>,
}

impl Simulation {
    /// A simulation at rest on its path at `start_time`: all states zero (SPEC §8).
    pub fn new(params: &Parameters, start_time: f64) -> Result<Self, RuleViolation> {
        let vehicle = Vehicle::new(params)?;
        Ok(Self {
            handling: Handling::new(&vehicle),
            signal: ManeuverSignal::new(params),
            vehicle,
            state: State::zeros(),
            time: start_time,
            discretizations: [None, None],
            speed_dependent: SpeedMemo::EMPTY,
            memos: Memos::new(),
            current: None,
            systems: SpeedMemo::EMPTY,
            linear_norms: SpeedMemo::EMPTY,
            augmented: None,
        })
    }

    /// Replaces the parameters, keeping the state and time (a tunable change between steps).
    /// Setting the same values again changes nothing; the exact discretizations, the
    /// eigenvalues and the other speed-dependent caches are kept while the linear system they
    /// come from is unchanged (a parameter the dynamics do not see, such as the maneuver's), so a
    /// change costs at most one new exponential.
    pub fn set_parameters(&mut self, params: &Parameters) -> Result<(), RuleViolation> {
        if params == self.vehicle.params() {
            return Ok(());
        }
        let vehicle = Vehicle::new(params)?;
        let handling = Handling::new(&vehicle);
        // The speeds the caches hold, and whether the linear system at each is unchanged.
        let mut held = [f64::NAN; 7];
        let speeds = self.discretizations.iter().flatten().map(|d| d.key().1);
        let speeds = speeds.chain(self.speed_dependent.slots.iter().flatten().map(|(u, _)| *u));
        let speeds = speeds.chain(self.linear_norms.slots.iter().flatten().map(|(u, _)| *u));
        for (slot, u) in held.iter_mut().zip(speeds.chain(self.augmented.as_ref().map(|(u, _)| *u))) {
            *slot = u;
        }
        let mut verdicts: [Option<(f64, bool)>; 7] = [None; 7];
        for (i, &u) in held.iter().enumerate() {
            if !u.is_nan() && !held[..i].iter().any(|&v| same(v, u)) {
                let old = self.linear_system_at(u);
                verdicts[i] = Some((u, analysis::linear_system(&vehicle, u) == old));
            }
        }
        let unchanged = |u: f64| verdicts.iter().flatten().any(|&(speed, same_system)| same(speed, u) && same_system);
        for slot in &mut self.discretizations {
            if slot.as_ref().is_some_and(|d| !unchanged(d.key().1)) {
                *slot = None;
            }
        }
        let same_handling = handling == self.handling;
        self.speed_dependent.retain(|u, _| same_handling && unchanged(u));
        self.linear_norms.retain(|u, _| unchanged(u));
        self.systems = SpeedMemo::EMPTY;
        if self.augmented.as_ref().is_some_and(|(u, _)| !unchanged(*u)) {
            self.augmented = None;
        }
        self.signal = ManeuverSignal::new(params);
        self.handling = handling;
        self.vehicle = vehicle;
        self.memos = Memos::new();
        self.current = None;
        Ok(())
    }

    /// `analysis::linear_system(vehicle, u)`, remembered for the last two speeds.
    fn linear_system_at(&mut self, u: f64) -> LinearSystem {
        let vehicle = &self.vehicle;
        self.systems.get(u, || analysis::linear_system(vehicle, u))
    }

    /// The vehicle being simulated.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The closed-form handling quantities of the vehicle.
    pub fn handling(&self) -> &Handling {
        &self.handling
    }

    /// The current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The current state [v, r, p, φ, ψ, X, Y].
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Moves the simulation to a time and state set from outside (Model Exchange: the importer's
    /// integrator owns them; FMU state: a restore).
    pub fn set_time_and_state(&mut self, time: f64, state: State) {
        self.time = time;
        self.state = state;
        self.current = None;
    }

    /// The (step, speed) keys of the cached discretizations: with `restore_discretizations` a
    /// restored simulation steps on bit-identically (a jittered step reuses the cached one).
    pub fn discretization_keys(&self) -> [Option<(f64, f64)>; 2] {
        self.discretizations.map(|d| d.map(|d| d.key()))
    }

    /// Recomputes the cache from `discretization_keys` of another simulation with the same parameters.
    pub fn restore_discretizations(&mut self, keys: [Option<(f64, f64)>; 2]) {
        let vehicle = &self.vehicle;
        self.discretizations = keys.map(|key| {
            key.map(|(step, u)| Discretization::new(&analysis::linear_system(vehicle, u), step, u))
        });
    }

    /// The time derivative of the state at the current time, for the given inputs.
    pub fn derivative(&self, inputs: Inputs) -> State {
        self.vehicle.derivative(&self.state, self.steer_at(self.time, inputs), inputs.u)
    }

    /// The Frobenius norm of the linear system's state matrix F at speed u
    /// (`analysis::linear_system(vehicle, u).f.norm()`), remembered for the last two speeds.
    pub fn linear_system_norm(&mut self, u: f64) -> f64 {
        if let Some(norm) = self.linear_norms.slots.iter().flatten().find_map(|&(speed, norm)| same(speed, u).then_some(norm)) {
            return norm;
        }
        let norm = self.linear_system_at(u).f.norm();
        self.linear_norms.get(u, || norm)
    }

    /// The first kink of the maneuver strictly after t: a time event for an importer's integrator.
    pub fn next_kink_after(&self, t: f64) -> Option<f64> {
        self.signal.next_kink_after(t)
    }

    /// The steer that is constant over the step: `delta` plus the circle's steer for maneuver 3,
    /// recomputed from the current u (SPEC §5, §8).
    fn constant_steer(&self, inputs: Inputs) -> f64 {
        let p = self.vehicle.params();
        if p.maneuver == ManeuverKind::SteadyCircle {
            inputs.delta + self.handling.steer_for_circle(inputs.u, p.maneuver_radius)
        } else {
            inputs.delta
        }
    }

    /// The road-wheel steer δ = delta + maneuver(t) at time t, rad.
    pub fn steer_at(&self, t: f64, inputs: Inputs) -> f64 {
        self.constant_steer(inputs) + steer_polynomial(&self.signal.segment_at(t), t, &mut Trig::default()).value()
    }

    /// Evaluates the current state at time t (`steer_at(t)` and `derivative_and_forces`) into
    /// `current` (written in place: it is large).
    fn evaluate(&mut self, t: f64, inputs: Inputs) {
        let segment = self.signal.segment_at(t);
        let delta = self.constant_steer(inputs) + self.memos.steer(&segment, t).value();
        let z = &self.state;
        let heading = self.memos.heading(z[PSI]);
        let (derivative, forces) = self.vehicle.derivative_and_forces_with_heading(z, delta, inputs.u, heading.sin, heading.cos);
        let p = self.vehicle.params();
        let a_y = derivative[V] + inputs.u * z[R];
        // The clamped loads are max(unclamped, 0): none is <= 0 when no unclamped one is.
        let wheel_lifted =
            forces.loads.any_lifted() && (!p.clamp_tire_loads || tires::unclamped_tire_loads(p, z[PHI], z[P]).any_lifted());
        let diagnostics = Diagnostics {
            lateral_acceleration_high: a_y.abs() > LATERAL_ACCELERATION_LIMIT_G * p.g,
            attack_angle_high: forces.alpha1.abs() > ATTACK_ANGLE_LIMIT || forces.alpha2.abs() > ATTACK_ANGLE_LIMIT,
            wheel_lifted,
            beyond_critical_speed: self.handling.yaw_gain_ss(inputs.u).is_none(),
        };
        self.current = Some(Evaluation { inputs, delta, derivative, forces, diagnostics });
    }

    /// Makes `current` the evaluation for these inputs.
    fn ensure_current(&mut self, inputs: Inputs) {
        if !self.current.as_ref().is_some_and(|e| same_inputs(e.inputs, inputs)) {
            self.evaluate(self.time, inputs);
        }
    }

    /// Advances the state from the current time to `step_end`, with the inputs held.
    pub fn step(&mut self, step_end: f64, inputs: Inputs) -> Result<(), StepError> {
        let before = self.state;
        // `current` stays the evaluation at the start until the end replaces it: the first RK4
        // stage may take it.
        let mut first = true;
        let constant = self.constant_steer(inputs);
        let mut t = self.time;
        let mut split = false;
        // A kink within rounding of a step boundary is not split off; the tolerance is also bounded
        // by the step itself, so steps far shorter than 1e-12·t still integrate.
        let tolerance = kink_tolerance(step_end).min(1e-6 * (step_end - t));
        while step_end - t > tolerance {
            let kink = self.signal.next_kink_after(t + tolerance).filter(|&kink| kink < step_end - tolerance);
            split |= kink.is_some();
            let interval_end = kink.unwrap_or(step_end);
            self.integrate_smooth_interval(t, interval_end, constant, inputs.u, split, std::mem::take(&mut first));
            t = interval_end;
        }
        // A finite state can still overflow the outputs (a_y): check the derivative too. The
        // outputs, the diagnostics and the next step reuse it.
        self.evaluate(step_end, inputs);
        let end = self.current.as_ref().expect("just evaluated");
        if all_finite(self.state.as_slice()) && all_finite(end.derivative.as_slice()) {
            self.time = step_end;
            Ok(())
        } else {
            self.state = before;
            self.current = None;
            Err(StepError::NonFinite { step_end })
        }
    }

    /// Integrates over [start, end], on which the maneuver has no kink, in equal substeps.
    /// `split`: the interval is a piece of a communication step split at a kink. `first`: it
    /// starts the step, where `current` (if any) is the evaluation at its start (RK4 takes its
    /// first stage from it).
    fn integrate_smooth_interval(&mut self, start: f64, end: f64, constant_steer: f64, u: f64, split: bool, first: bool) {
        // The midpoint decides the segment: a kink within rounding of either end is not crossed.
        let segment = self.signal.segment_at(0.5 * (start + end));
        let max_step = if self.vehicle.is_linear() { MAX_EXACT_STEP } else { MAX_RK4_STEP };
        // At most `max_step` up to rounding: a 1 ms step that spans 1 ms plus a rounding error
        // of its end points is one substep, not two.
        let count = substeps((end - start) / max_step * (1.0 - 1e-9));
        let substep = (end - start) / count as f64;
        if self.vehicle.is_linear() {
            if split && count == 1 && self.advance_piece(&segment, start, substep, constant_steer, u) {
                return;
            }
            let slot = self.discretization_slot(substep, u, split);
            let Self { discretizations, state, memos, .. } = self;
            let discretization = discretizations[slot].as_ref().expect("filled by discretization_slot");
            let mut heading = memos.heading(state[PSI]);
            for k in 0..count {
                let t = start + substep * k as f64;
                let mut steer = memos.steer(&segment, t);
                steer.affine += constant_steer;
                heading = discretization.advance(state, &steer, u, &heading, &mut memos.heading_trig);
            }
            memos.heading = heading;
        } else {
            let Self { vehicle, state, memos, current, .. } = self;
            let mut start_point = if first { current.as_ref() } else { None };
            for k in 0..count {
                let t = start + substep * k as f64;
                // The last substep ends exactly at `end`, where the next step's memos are keyed.
                let t_end = if k + 1 == count { end } else { start + substep * (k + 1) as f64 };
                let steer = memos.steer(&segment, t);
                let delta = constant_steer + steer.value();
                let steer_mid = constant_steer + advance_steer(&steer, 0.5 * substep).value();
                let steer_end = constant_steer + memos.steer(&segment, t_end).value();
                let heading = memos.heading(state[PSI]);
                let k1 = match start_point.take() {
                    Some(e) if same(e.delta, delta) && same(e.inputs.u, u) => e.derivative,
                    _ => vehicle.derivative_and_forces_with_heading(state, delta, u, heading.sin, heading.cos).0,
                };
                rk4_step_from(vehicle, state, substep, u, &k1, &heading, steer_mid, steer_end);
            }
        }
    }

    /// Advances over a piece of a step split at a kink by the series of `Augmented` (no new
    /// exponential for its odd length); false when the piece is too long for the series.
    fn advance_piece(&mut self, segment: &Segment, start: f64, tau: f64, constant_steer: f64, u: f64) -> bool {
        if !self.augmented.as_ref().is_some_and(|(speed, _)| same(*speed, u)) {
            self.augmented = Some((u, Augmented::new(&self.linear_system_at(u))));
        }
        let Self { augmented, state, memos, .. } = self;
        let augmented = &augmented.as_ref().expect("built above").1;
        let heading = memos.heading(state[PSI]);
        let mut steer = memos.steer(segment, start);
        steer.affine += constant_steer;
        match augmented.advance(state, &steer, u, tau, &heading, &mut memos.heading_trig) {
            Some(end) => {
                memos.heading = end;
                true
            }
            None => false,
        }
    }

    /// The cache slot holding the exact discretization for a step length and speed, computed
    /// into the two-entry cache when missing: a regular interval's goes to slot 0 (the previous
    /// one moves to slot 1), a kink piece's to slot 1, so the regular step survives the kinks.
    fn discretization_slot(&mut self, step: f64, u: f64, split: bool) -> usize {
        if let Some(slot) = self.discretizations.iter().position(|d| d.as_ref().is_some_and(|d| d.serves(step, u))) {
            return slot;
        }
        let fresh = Some(Discretization::new(&self.linear_system_at(u), step, u));
        if split {
            self.discretizations[1] = fresh;
            1
        } else {
            self.discretizations = [fresh, self.discretizations[0]];
            0
        }
    }

    fn speed_dependent(&mut self, u: f64) -> SpeedDependent {
        let (handling, vehicle) = (&self.handling, &self.vehicle);
        self.speed_dependent.get(u, || SpeedDependent {
            u,
            yaw_gain_ss: handling.yaw_gain_ss(u),
            max_eig_real: analysis::max_eigenvalue_real_part(vehicle, u),
        })
    }

    /// The out-of-range conditions at the current time and state (the `diagnostics` of
    /// `outputs`, without computing the other outputs).
    pub fn diagnostics(&mut self, inputs: Inputs) -> Diagnostics {
        self.ensure_current(inputs);
        self.current.as_ref().expect("ensured").diagnostics
    }

    /// Every output at the current time and state, for the given inputs.
    pub fn outputs(&mut self, inputs: Inputs) -> Outputs {
        let u = inputs.u;
        let speed = self.speed_dependent(u);
        self.ensure_current(inputs);
        let e = self.current.as_ref().expect("ensured");
        let (z, dz, forces, delta) = (&self.state, &e.derivative, &e.forces, e.delta);
        let p = self.vehicle.params();
        Outputs {
            v: z[V],
            r: z[R],
            p: z[P],
            phi: z[PHI],
            beta: z[V] / u,
            a_y: dz[V] + u * z[R],
            psi: z[PSI],
            x: z[X],
            y: z[Y],
            delta_applied: delta,
            delta_sw: p.steering_ratio * delta,
            alpha1: forces.alpha1,
            alpha2: forces.alpha2,
            fz_fl: forces.loads.fl,
            fz_fr: forces.loads.fr,
            fz_rl: forces.loads.rl,
            fz_rr: forces.loads.rr,
            c1: forces.stiffness.c1,
            c2: forces.stiffness.c2,
            fy1: forces.fy1,
            fy2: forces.fy2,
            yaw_gain_ss: speed.yaw_gain_ss.unwrap_or(0.0),
            max_eig_real: speed.max_eig_real,
            diagnostics: e.diagnostics,
        }
    }
}
