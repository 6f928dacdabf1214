//! A running simulation: the state, the time, and the step over one communication interval,
//! subdivided internally and split at the maneuver's kinks (SPEC §2, §5, §8).

use super::analysis::{self, Handling};
use super::equations::{State, Vehicle, P, PHI, PSI, R, V, X, Y};
use super::integration::{rk4_step, Discretization, MAX_EXACT_STEP, MAX_RK4_STEP};
use super::maneuver::{ManeuverSignal, SteerPolynomial};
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

/// Quantities that depend on the speed only, recomputed when u changes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SpeedDependent {
    u: f64,
    yaw_gain_ss: Option<f64>,
    max_eig_real: f64,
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
    /// Two exact discretizations: the regular internal step and the last odd one (a kink or the
    /// end of a communication step), so a run at a fixed step never recomputes an exponential.
    discretizations: [Option<Discretization>; 2],
    speed_dependent: Option<SpeedDependent>,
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
            speed_dependent: None,
        })
    }

    /// Replaces the parameters, keeping the state and time (a tunable change between steps).
    pub fn set_parameters(&mut self, params: &Parameters) -> Result<(), RuleViolation> {
        let state = self.state;
        *self = Self::new(params, self.time)?;
        self.state = state;
        Ok(())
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
        self.constant_steer(inputs) + self.signal.value(t)
    }

    /// Advances the state from the current time to `step_end`, with the inputs held.
    pub fn step(&mut self, step_end: f64, inputs: Inputs) -> Result<(), StepError> {
        let before = self.state;
        let constant = self.constant_steer(inputs);
        let mut t = self.time;
        while step_end - t > kink_tolerance(step_end) {
            let interval_end = self
                .signal
                .next_kink_after(t + kink_tolerance(t))
                .filter(|&kink| kink < step_end - kink_tolerance(step_end))
                .unwrap_or(step_end);
            self.integrate_smooth_interval(t, interval_end, constant, inputs.u);
            t = interval_end;
        }
        // A finite state can still overflow the outputs (a_y): check the derivative too.
        let derivative = self.vehicle.derivative(&self.state, self.steer_at(step_end, inputs), inputs.u);
        if self.state.iter().chain(derivative.iter()).all(|x| x.is_finite()) {
            self.time = step_end;
            Ok(())
        } else {
            self.state = before;
            Err(StepError::NonFinite { step_end })
        }
    }

    /// Integrates over [start, end], on which the maneuver has no kink, in equal substeps.
    fn integrate_smooth_interval(&mut self, start: f64, end: f64, constant_steer: f64, u: f64) {
        // The midpoint decides the segment: a kink within rounding of either end is not crossed.
        let segment = self.signal.segment_at(0.5 * (start + end));
        let max_step = if self.vehicle.is_linear() { MAX_EXACT_STEP } else { MAX_RK4_STEP };
        let count = ((end - start) / max_step).ceil().max(1.0);
        let substep = (end - start) / count;
        let count = count as usize;
        if self.vehicle.is_linear() {
            let slot = self.discretization_slot(substep, u);
            let discretization = self.discretizations[slot].as_ref().expect("filled by discretization_slot");
            for k in 0..count {
                let t = start + substep * k as f64;
                let mut steer: SteerPolynomial = segment.polynomial_at(t);
                steer.affine += constant_steer;
                discretization.advance(&mut self.state, &steer, u);
            }
        } else {
            let steer = |time: f64| constant_steer + segment.polynomial_at(time).value();
            for k in 0..count {
                let t = start + substep * k as f64;
                rk4_step(&self.vehicle, &mut self.state, t, substep, u, steer);
            }
        }
    }

    /// The cache slot holding the exact discretization for a step length and speed, computed
    /// into the two-entry cache when missing.
    fn discretization_slot(&mut self, step: f64, u: f64) -> usize {
        if let Some(slot) = self.discretizations.iter().position(|d| d.is_some_and(|d| d.serves(step, u))) {
            return slot;
        }
        let fresh = Discretization::new(&analysis::linear_system(&self.vehicle, u), step, u);
        // The most recent entry moves to slot 1, so slot 0 keeps the regular step.
        self.discretizations = [self.discretizations[1], Some(fresh)];
        1
    }

    fn speed_dependent(&mut self, u: f64) -> SpeedDependent {
        match self.speed_dependent {
            Some(cached) if cached.u == u => cached,
            _ => {
                let fresh = SpeedDependent {
                    u,
                    yaw_gain_ss: self.handling.yaw_gain_ss(u),
                    max_eig_real: analysis::max_eigenvalue_real_part(&self.vehicle, u),
                };
                self.speed_dependent = Some(fresh);
                fresh
            }
        }
    }

    /// Every output at the current time and state, for the given inputs.
    pub fn outputs(&mut self, inputs: Inputs) -> Outputs {
        let u = inputs.u;
        let delta = self.steer_at(self.time, inputs);
        let z = self.state;
        let (dz, forces) = self.vehicle.derivative_and_forces(&z, delta, u);
        let speed = self.speed_dependent(u);
        let p = self.vehicle.params();
        let a_y = dz[V] + u * z[R];
        let unclamped = tires::unclamped_tire_loads(p, z[PHI], z[P]);
        let diagnostics = Diagnostics {
            lateral_acceleration_high: a_y.abs() > LATERAL_ACCELERATION_LIMIT_G * p.g,
            attack_angle_high: forces.alpha1.abs() > ATTACK_ANGLE_LIMIT || forces.alpha2.abs() > ATTACK_ANGLE_LIMIT,
            wheel_lifted: unclamped.any_lifted(),
            beyond_critical_speed: speed.yaw_gain_ss.is_none(),
        };
        Outputs {
            v: z[V],
            r: z[R],
            p: z[P],
            phi: z[PHI],
            beta: z[V] / u,
            a_y,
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
            diagnostics,
        }
    }
}
