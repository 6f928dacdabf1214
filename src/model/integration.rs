//! Integration over one internal step: an exact discretization of the linear model (matrix
//! exponential of the system augmented with the steer signal's generator) and classical RK4 for
//! the load-dependent tires. Both are allocation-free (fixed-size nalgebra types).

use nalgebra::{SMatrix, SVector};

use super::analysis::LinearSystem;
use super::equations::{State, Vehicle, N_LINEAR, PSI, V, X, Y};
use super::maneuver::{SteerPolynomial, SINE_OMEGA};

/// Longest internal step of the exact integrator, s. The states v…ψ are exact for any step; this
/// bounds the Simpson quadrature of the path X, Y (error ~ h⁴, far below 1e-6 of the distance).
pub const MAX_EXACT_STEP: f64 = 0.01;
/// Longest internal step of RK4 with load-dependent tires, s (error ~ (h·|λ|)⁴, λ ≈ 10 1/s).
pub const MAX_RK4_STEP: f64 = 1e-3;

/// Size of the steer generator: δ = affine + sine with affine' = slope, slope' = 0,
/// sine' = ω·cosine, cosine' = −ω·sine.
const N_STEER: usize = 4;
const N_AUGMENTED: usize = N_LINEAR + N_STEER;

type LinearState = SVector<f64, N_LINEAR>;

/// z(τ) = Φ·z(0) + Γ·w(0) over one fixed step τ.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Propagator {
    phi: SMatrix<f64, N_LINEAR, N_LINEAR>,
    gamma: SMatrix<f64, N_LINEAR, N_STEER>,
}

impl Propagator {
    fn from_exponential(e: &SMatrix<f64, N_AUGMENTED, N_AUGMENTED>) -> Self {
        Self {
            phi: e.fixed_view::<N_LINEAR, N_LINEAR>(0, 0).into_owned(),
            gamma: e.fixed_view::<N_LINEAR, N_STEER>(0, N_LINEAR).into_owned(),
        }
    }

    fn apply(&self, z: &LinearState, w: &SVector<f64, N_STEER>) -> LinearState {
        self.phi * z + self.gamma * w
    }
}

/// The exact discretization of the linear model for one step length and speed, with the
/// half-step propagator the path quadrature needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discretization {
    step: f64,
    speed: f64,
    half: Propagator,
    full: Propagator,
}

impl Discretization {
    /// Discretizes `system` (built at speed `speed`) for steps of length `step`.
    pub fn new(system: &LinearSystem, step: f64, speed: f64) -> Self {
        let mut augmented = SMatrix::<f64, N_AUGMENTED, N_AUGMENTED>::zeros();
        augmented.fixed_view_mut::<N_LINEAR, N_LINEAR>(0, 0).copy_from(&system.f);
        // δ = affine + sine drives the vehicle through G.
        augmented.fixed_view_mut::<N_LINEAR, 1>(0, N_LINEAR).copy_from(&system.g);
        augmented.fixed_view_mut::<N_LINEAR, 1>(0, N_LINEAR + 2).copy_from(&system.g);
        augmented[(N_LINEAR, N_LINEAR + 1)] = 1.0;
        augmented[(N_LINEAR + 2, N_LINEAR + 3)] = SINE_OMEGA;
        augmented[(N_LINEAR + 3, N_LINEAR + 2)] = -SINE_OMEGA;
        let half = (augmented * (0.5 * step)).exp();
        let full = half * half;
        Self {
            step,
            speed,
            half: Propagator::from_exponential(&half),
            full: Propagator::from_exponential(&full),
        }
    }

    /// The step length and speed it was computed for: recomputing from them gives the same bits.
    pub fn key(&self) -> (f64, f64) {
        (self.step, self.speed)
    }

    /// Whether this discretization serves a step of length `step` at speed `speed`. The step may
    /// differ in its last bits (importers' step sizes jitter); 1e-10 relative keeps the error
    /// far below the accuracy target over any run.
    pub fn serves(&self, step: f64, speed: f64) -> bool {
        self.speed == speed && (self.step - step).abs() <= 1e-10 * self.step
    }

    /// Advances `z` over one step with steer `steer` (given at the step start) at speed u. The
    /// states v…ψ are exact; X, Y use Simpson's rule on the exact start, mid and end states.
    pub fn advance(&self, z: &mut State, steer: &SteerPolynomial, u: f64) {
        let w = SVector::<f64, N_STEER>::new(steer.affine, steer.slope, steer.sine, steer.cosine);
        let start: LinearState = z.fixed_rows::<N_LINEAR>(0).into_owned();
        let mid = self.half.apply(&start, &w);
        let end = self.full.apply(&start, &w);
        let velocity = |s: &LinearState| {
            let (sin_psi, cos_psi) = s[PSI].sin_cos();
            (u * cos_psi - s[V] * sin_psi, u * sin_psi + s[V] * cos_psi)
        };
        let (dx0, dy0) = velocity(&start);
        let (dx1, dy1) = velocity(&mid);
        let (dx2, dy2) = velocity(&end);
        z.fixed_rows_mut::<N_LINEAR>(0).copy_from(&end);
        z[X] += self.step / 6.0 * (dx0 + 4.0 * dx1 + dx2);
        z[Y] += self.step / 6.0 * (dy0 + 4.0 * dy1 + dy2);
    }
}

/// One classical Runge–Kutta step of length h from time t, with the steer δ(t) given as a function.
pub fn rk4_step(vehicle: &Vehicle, z: &mut State, t: f64, h: f64, u: f64, steer: impl Fn(f64) -> f64) {
    let f = |time: f64, state: &State| vehicle.derivative(state, steer(time), u);
    let k1 = f(t, z);
    let k2 = f(t + 0.5 * h, &(*z + k1 * (0.5 * h)));
    let k3 = f(t + 0.5 * h, &(*z + k2 * (0.5 * h)));
    let k4 = f(t + h, &(*z + k3 * h));
    *z += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
}
