//! One integration segment of a phase: from a state to a scheduled end time or the first located event, with the
//! solver continuing from the step size the previous segment ended with, and the states at the output grid's
//! times read from the integrator's dense output (Hairer, Norsett & Wanner 1993, "Solving Ordinary Differential
//! Equations I", sec. II.6, continuous Runge-Kutta methods).

use apogee_numerics::{Direction, NumericsError, Outcome, Segment, Solver, StepControl};

/// The fixed-rate output grid of a body: the next output time and the interval.
#[derive(Debug, Clone, Copy)]
pub(crate) struct OutputGrid {
    /// The next output time \[s\].
    pub next: f64,
    /// The interval between output times \[s\].
    pub dt: f64,
}

impl OutputGrid {
    /// A grid of interval `dt` whose first time is the first multiple of `dt` after `t`; no output time at all
    /// for a `dt` that is not a positive finite number (a rate of 0: no rows).
    pub(crate) fn after(t: f64, dt: f64) -> Self {
        if !(dt.is_finite() && dt > 0.0) {
            return OutputGrid {
                next: f64::INFINITY,
                dt: f64::INFINITY,
            };
        }
        OutputGrid {
            next: (t / dt).floor() * dt + dt,
            dt,
        }
    }
}

/// What a segment produced.
pub(crate) struct Stretch<const N: usize> {
    /// The solver's outcome: the final time and state, the event that stopped it, its work.
    pub out: Outcome<N>,
    /// The states at the output times that fell inside the segment.
    pub samples: Vec<(f64, [f64; N])>,
    /// The state at the end of every accepted step.
    pub step_ends: Vec<(f64, [f64; N])>,
}

/// The equations and events of one phase over one segment.
pub(crate) struct Equations<F, G, P> {
    /// The right-hand side dy/dt = f(t, y).
    pub rhs: F,
    /// The event functions g(t, y) (a zero crossing in the given direction stops the segment there).
    pub events: G,
    /// The projection applied to each accepted state (e.g. the quaternion's normalisation).
    pub project: P,
}

/// A phase's use of each accepted step's end (t, y), called right after the step (its right-hand side's last
/// evaluation is then still the step's own, which the free flight's maxima read instead of evaluating again).
pub(crate) fn no_step_tap<const N: usize>(_t: f64, _y: &[f64; N]) {}

/// Integrates from (t, y) to `t_end` or the first event, continuing from the step size `h_prev`, and reads the
/// states at the grid's times from the dense output (the grid advances past each); `tap` sees each accepted
/// step's end as it is made.
#[allow(clippy::too_many_arguments)]
pub(crate) fn advance<const N: usize, F, G, P, T>(
    solver: &Solver,
    h_prev: f64,
    eq: Equations<F, G, P>,
    t: f64,
    y: [f64; N],
    t_end: f64,
    directions: &[Direction],
    grid: &mut OutputGrid,
    mut tap: T,
) -> Result<Stretch<N>, NumericsError>
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
    G: FnMut(f64, &[f64; N], &mut [f64]),
    P: FnMut(&mut [f64; N]),
    T: FnMut(f64, &[f64; N]),
{
    let mut samples = Vec::new();
    let mut step_ends = Vec::new();
    let out = continuing(solver, h_prev).integrate(
        eq.rhs,
        t,
        y,
        t_end,
        directions,
        eq.events,
        eq.project,
        |seg: &Segment<N>| {
            tap(seg.t1(), seg.y1());
            step_ends.push((seg.t1(), *seg.y1()));
            sample_times(seg, grid, &mut samples);
        },
    )?;
    Ok(Stretch {
        out,
        samples,
        step_ends,
    })
}

/// Output times (and interpolated states) that fall inside an accepted step.
fn sample_times<const N: usize>(
    seg: &Segment<N>,
    grid: &mut OutputGrid,
    out: &mut Vec<(f64, [f64; N])>,
) {
    while grid.next <= seg.t1() + 1e-12 {
        let ts = grid.next;
        out.push((ts, seg.eval(ts.clamp(seg.t0(), seg.t1()))));
        grid.next += grid.dt;
    }
}

/// The solver, starting from the step size the previous segment ended with.
fn continuing(solver: &Solver, h: f64) -> Solver {
    let mut s = *solver;
    if let StepControl::Adaptive { h_init, h_max, .. } = &mut s.control {
        if h.is_finite() && h > 0.0 {
            *h_init = h.min(*h_max);
        }
    }
    s
}
