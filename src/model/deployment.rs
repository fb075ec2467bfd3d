//! The deployment as a hybrid system (MODEL.md section 2, paper eq. 19 and
//! 47 solved by coordinate partitioning): each coordinate of
//! q = (theta1, phi) is free or held (at its stop, by the latch, by its
//! lock); events are located in time to far better than 1e-9 s.
//!
//! - Impulses (the built-in charge, each increase of the cumulative
//!   `impulse` input) jump the generalized momentum of theta1 by J r_p.
//! - The latch holds phi = 0 until theta1 reaches `latch_release_theta1` or
//!   the time reaches `latch_release_time`.
//! - The locks at theta1_lock and phi_lock are impacts with restitution e;
//!   a lock pin engages (the coordinate is held for good) at a plastic
//!   impact, or once a rebound would be slower than [`LOCK_ENGAGE_SPEED`].
//! - The stops at theta1 = 0 (stowed against the body) and phi = 0 (folded
//!   onto the inner wing) are unilateral and plastic: a coordinate rests on
//!   its stop while the stop pushes, and leaves it when the stop would have
//!   to pull.

use super::dynamics::{
    applied_forces, coriolis, kinetic_energy, mass_matrix, spring_energy, Environment,
};
use super::geometry::body_clearance;
use super::integrator::{dopri_step, next_step_size, State4, Tolerance};
use super::params::Params;
use nalgebra::{Matrix2, Vector2};

/// A rebound slower than this (rad/s) lets the lock pin engage.
pub const LOCK_ENGAGE_SPEED: f64 = 1e-3;

/// Largest internal step, s.
const MAX_STEP: f64 = 2e-3;

/// How a coordinate is constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hold {
    Free,
    /// Resting on its lower stop (theta1 = 0 or phi = 0), unilateral.
    Stop,
    /// phi held at 0 by the latch (bilateral) until release.
    Latch,
    /// Held by its lock pin, for good.
    Lock,
}

impl Hold {
    fn code(self) -> u8 {
        match self {
            Hold::Free => 0,
            Hold::Stop => 1,
            Hold::Latch => 2,
            Hold::Lock => 3,
        }
    }
    fn from_code(c: u8) -> Option<Hold> {
        Some(match c {
            0 => Hold::Free,
            1 => Hold::Stop,
            2 => Hold::Latch,
            3 => Hold::Lock,
            _ => return None,
        })
    }
}

/// Names of the coordinates, for messages.
pub const COORDINATE_NAMES: [&str; 2] = ["theta1", "phi"];

/// What happened during a step, for the log.
#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    /// An impulse J (N.s) at the piston arm, with the change of theta1' it gave.
    Impulse {
        time: f64,
        impulse: f64,
        builtin: bool,
        rate_change: f64,
    },
    /// The latch released the outer wing.
    Released { time: f64, theta1: f64 },
    /// A lock impact: angular impulse (N.m.s) and incoming speed (rad/s).
    LockImpact {
        time: f64,
        coordinate: usize,
        impulse: f64,
        speed: f64,
        energy_loss: f64,
        engaged: bool,
    },
    /// A plastic impact on a lower stop.
    StopImpact {
        time: f64,
        coordinate: usize,
        impulse: f64,
    },
    /// A coordinate left its stop.
    LeftStop { time: f64, coordinate: usize },
    /// Both locks engaged.
    Deployed { time: f64 },
    /// A corner of the outer plate entered the body.
    EnteredBody { time: f64, clearance: f64 },
    /// The outer plate left the body again.
    LeftBody { time: f64 },
}

/// The complete state of the deployment.
#[derive(Clone, Debug, PartialEq)]
pub struct DeploymentState {
    pub time: f64,
    /// (theta1, phi), rad.
    pub q: Vector2<f64>,
    /// Their rates, rad/s.
    pub qd: Vector2<f64>,
    pub hold: [Hold; 2],
    /// Time of the latch release, if it happened.
    pub released_at: Option<f64>,
    /// Times at which the locks engaged.
    pub locked_at: [Option<f64>; 2],
    /// Sum of the lock impacts' angular impulses, N.m.s.
    pub lock_impulse: [f64; 2],
    /// Kinetic energy lost in impacts, J.
    pub impact_loss: f64,
    /// Whether the built-in charge has fired.
    pub charge_fired: bool,
    /// The integrator's proposed next step, s.
    pub step_hint: f64,
    /// Whether a corner of the outer plate is inside the body.
    pub inside_body: bool,
}

impl DeploymentState {
    /// Stowed and folded, at rest, at time `t0`.
    pub fn stowed(t0: f64) -> Self {
        DeploymentState {
            time: t0,
            q: Vector2::zeros(),
            qd: Vector2::zeros(),
            hold: [Hold::Stop, Hold::Latch],
            released_at: None,
            locked_at: [None, None],
            lock_impulse: [0.0, 0.0],
            impact_loss: 0.0,
            charge_fired: false,
            step_hint: 1e-5,
            inside_body: false,
        }
    }

    /// Both locks engaged.
    pub fn deployed_at(&self) -> Option<f64> {
        match self.locked_at {
            [Some(a), Some(b)] => Some(a.max(b)),
            _ => None,
        }
    }
}

/// Accelerations and constraint forces at a state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    /// q'', rad/s2.
    pub qdd: Vector2<f64>,
    /// Generalized constraint force on each held coordinate (N.m): the
    /// stop, latch or lock reaction (0 for free coordinates).
    pub reaction: Vector2<f64>,
    /// The largest generalized force in the balance (N.m), the scale of
    /// its round-off.
    pub force_scale: f64,
}

/// Reactions smaller than this fraction of the forces in the balance are
/// round-off: a stop lets go only of a wing that is really pulled off it.
const STOP_ROUND_OFF: f64 = 1e-12;

impl Dynamics {
    /// How firmly coordinate j's stop pushes (N.m): negative when the stop
    /// would have to pull, i.e. when the coordinate leaves it.
    pub fn stop_margin(&self, j: usize) -> f64 {
        self.reaction[j] + STOP_ROUND_OFF * self.force_scale
    }
}

/// Solve M q'' + c = Q + lambda with q''_j = 0 and q'_j = 0 for held j.
pub fn constrained_dynamics(
    p: &Params,
    env: &Environment,
    q: Vector2<f64>,
    qd: Vector2<f64>,
    hold: [Hold; 2],
) -> Dynamics {
    let m = mass_matrix(p, q.y);
    let rhs = applied_forces(p, env, q, qd) - coriolis(p, q.y, qd);
    let free = [hold[0] == Hold::Free, hold[1] == Hold::Free];
    let qdd = solve_on(&m, &rhs, free);
    // lambda = M q'' + c - Q on the held rows.
    let residual = m * qdd - rhs;
    let reaction = Vector2::new(
        if free[0] { 0.0 } else { residual.x },
        if free[1] { 0.0 } else { residual.y },
    );
    let force_scale = rhs.amax().max((m * qdd).amax());
    Dynamics {
        qdd,
        reaction,
        force_scale,
    }
}

/// Solve the rows and columns of M x = b marked in `set`, zero elsewhere.
fn solve_on(m: &Matrix2<f64>, b: &Vector2<f64>, set: [bool; 2]) -> Vector2<f64> {
    match set {
        [true, true] => {
            let det = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
            Vector2::new(
                (m[(1, 1)] * b.x - m[(0, 1)] * b.y) / det,
                (m[(0, 0)] * b.y - m[(1, 0)] * b.x) / det,
            )
        }
        [true, false] => Vector2::new(b.x / m[(0, 0)], 0.0),
        [false, true] => Vector2::new(0.0, b.y / m[(1, 1)]),
        [false, false] => Vector2::zeros(),
    }
}

/// A state event: a function that must stay >= 0 in the current phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Crossing {
    Lock(usize),
    Stop(usize),
    Release,
    LeaveStop(usize),
}

/// The deployment simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Deployment {
    pub params: Params,
    pub state: DeploymentState,
    pub tolerance: Tolerance,
}

impl Deployment {
    /// Stowed at time `t0` with the given parameters.
    pub fn new(params: Params, t0: f64) -> Self {
        Deployment {
            params,
            state: DeploymentState::stowed(t0),
            tolerance: Tolerance::default(),
        }
    }

    /// Accelerations and reactions now.
    pub fn dynamics(&self, env: &Environment) -> Dynamics {
        constrained_dynamics(
            &self.params,
            env,
            self.state.q,
            self.state.qd,
            self.state.hold,
        )
    }

    pub fn kinetic_energy(&self) -> f64 {
        kinetic_energy(&self.params, self.state.q.y, self.state.qd)
    }

    pub fn spring_energy(&self) -> f64 {
        spring_energy(&self.params, self.state.q.y)
    }

    /// Apply an impulse J (N.s) of the piston at its arm: the generalized
    /// momentum of theta1 jumps by J r_p (held coordinates absorb their
    /// share; a coordinate on its stop leaves it if pushed away).
    pub fn apply_impulse(&mut self, impulse: f64, builtin: bool, events: &mut Vec<Event>) {
        let p = &self.params;
        let m = mass_matrix(p, self.state.q.y);
        let kick = Vector2::new(impulse * p.piston_arm, 0.0);
        let mut movable = [
            matches!(self.state.hold[0], Hold::Free | Hold::Stop),
            matches!(self.state.hold[1], Hold::Free | Hold::Stop),
        ];
        let mut dv = solve_on(&m, &kick, movable);
        for j in 0..2 {
            if self.state.hold[j] == Hold::Stop && self.state.qd[j] + dv[j] < 0.0 {
                movable[j] = false;
                dv = solve_on(&m, &kick, movable);
            }
        }
        let before = self.state.qd.x;
        self.state.qd += dv;
        for (j, hold) in self.state.hold.iter_mut().enumerate() {
            if *hold == Hold::Stop && movable[j] && self.state.qd[j] > 0.0 {
                *hold = Hold::Free;
            }
        }
        events.push(Event::Impulse {
            time: self.state.time,
            impulse,
            builtin,
            rate_change: self.state.qd.x - before,
        });
    }

    /// Advance to `t_end` with the environment held, collecting events.
    pub fn advance(
        &mut self,
        t_end: f64,
        env: &Environment,
        events: &mut Vec<Event>,
    ) -> Result<(), String> {
        let mut guard = 0usize;
        loop {
            guard += 1;
            if guard > 50_000_000 {
                return Err("the integrator made no progress".into());
            }
            self.apply_time_events(events);
            self.put_back_what_went_past(events);
            self.leave_stops_if_pulled(env, events);
            if self.state.time >= t_end {
                self.state.time = t_end;
                return Ok(());
            }
            let t_stop = self.next_time_event().map_or(t_end, |te| te.min(t_end));
            if self.state.hold.iter().all(|&h| h != Hold::Free) {
                // Nothing moves: the state and its forces are constant until
                // a time event or an input changes.
                self.state.time = t_stop;
                continue;
            }
            self.integrate_step(t_stop, env, events)?;
        }
    }

    fn next_time_event(&self) -> Option<f64> {
        let mut next: Option<f64> = None;
        let mut consider = |t: f64| {
            next = Some(next.map_or(t, |n: f64| n.min(t)));
        };
        let p = &self.params;
        if !self.state.charge_fired && p.actuator_impulse > 0.0 {
            consider(p.actuator_fire_time);
        }
        if self.state.hold[1] == Hold::Latch && self.state.released_at.is_none() {
            consider(p.latch_release_time);
        }
        next.filter(|&t| t > self.state.time)
    }

    fn apply_time_events(&mut self, events: &mut Vec<Event>) {
        let p = &self.params;
        let t = self.state.time;
        let (release_time, impulse, fire_time) = (
            p.latch_release_time,
            p.actuator_impulse,
            p.actuator_fire_time,
        );
        if self.state.hold[1] == Hold::Latch
            && self.state.released_at.is_none()
            && release_time <= t
        {
            self.release(events);
        }
        if !self.state.charge_fired && impulse > 0.0 && fire_time <= t {
            self.state.charge_fired = true;
            self.apply_impulse(impulse, true, events);
        }
    }

    fn release(&mut self, events: &mut Vec<Event>) {
        self.state.hold[1] = Hold::Free;
        self.state.released_at = Some(self.state.time);
        events.push(Event::Released {
            time: self.state.time,
            theta1: self.state.q.x,
        });
    }

    /// A free coordinate beyond its stop or lock is put back on it, with
    /// the impact if it still moves outward. A crossing is found at the end
    /// of a step; a coordinate that dips past its stop and back within the
    /// step goes unseen, and if another event ends that step at an instant
    /// when it is past, no later step would see it cross again (found by
    /// the fuzzer: a missile spinning at 1000 rad/s about the root pin,
    /// the inner wing chattering on its stop while the outer one rebounds
    /// on its lock, drifted into the body).
    fn put_back_what_went_past(&mut self, events: &mut Vec<Event>) {
        for j in 0..2 {
            if self.state.hold[j] != Hold::Free {
                continue;
            }
            let lock = if j == 0 {
                self.params.lock_theta1
            } else {
                self.params.lock_phi
            };
            let (q, qd) = (self.state.q[j], self.state.qd[j]);
            if q < 0.0 {
                if qd < 0.0 {
                    self.apply_crossing(Crossing::Stop(j), events);
                } else {
                    self.state.q[j] = 0.0;
                }
            } else if q > lock {
                if qd > 0.0 {
                    self.apply_crossing(Crossing::Lock(j), events);
                } else {
                    self.state.q[j] = lock;
                }
            }
        }
    }

    fn leave_stops_if_pulled(&mut self, env: &Environment, events: &mut Vec<Event>) {
        // Only a coordinate on its stop can leave it: without one the
        // reactions need not be computed (every step once locked).
        if !self.state.hold.contains(&Hold::Stop) {
            return;
        }
        for _ in 0..2 {
            let dynamics = self.dynamics(env);
            let Some(j) =
                (0..2).find(|&j| self.state.hold[j] == Hold::Stop && dynamics.stop_margin(j) < 0.0)
            else {
                return;
            };
            self.state.hold[j] = Hold::Free;
            events.push(Event::LeftStop {
                time: self.state.time,
                coordinate: j,
            });
        }
    }

    fn crossings(&self) -> Vec<Crossing> {
        let mut list = Vec::with_capacity(4);
        for j in 0..2 {
            match self.state.hold[j] {
                Hold::Free => {
                    list.push(Crossing::Lock(j));
                    list.push(Crossing::Stop(j));
                }
                Hold::Stop => list.push(Crossing::LeaveStop(j)),
                Hold::Latch => list.push(Crossing::Release),
                Hold::Lock => {}
            }
        }
        list
    }

    fn crossing_value(&self, c: Crossing, y: &State4, env: &Environment) -> f64 {
        let p = &self.params;
        match c {
            Crossing::Lock(0) => p.lock_theta1 - y[0],
            Crossing::Lock(_) => p.lock_phi - y[1],
            Crossing::Stop(j) => y[j],
            Crossing::Release => p.latch_release_theta1 - y[0],
            Crossing::LeaveStop(j) => {
                let d = constrained_dynamics(
                    p,
                    env,
                    Vector2::new(y[0], y[1]),
                    Vector2::new(y[2], y[3]),
                    self.state.hold,
                );
                d.stop_margin(j)
            }
        }
    }

    fn rhs<'a>(
        params: &'a Params,
        hold: [Hold; 2],
        env: &Environment,
    ) -> impl Fn(f64, &State4) -> State4 + 'a {
        let env = *env;
        move |_t: f64, y: &State4| {
            let d = constrained_dynamics(
                params,
                &env,
                Vector2::new(y[0], y[1]),
                Vector2::new(y[2], y[3]),
                hold,
            );
            [y[2], y[3], d.qdd.x, d.qdd.y]
        }
    }

    /// One accepted adaptive step toward `t_stop`, ending early at the first
    /// state event, which is then applied.
    fn integrate_step(
        &mut self,
        t_stop: f64,
        env: &Environment,
        events: &mut Vec<Event>,
    ) -> Result<(), String> {
        let t0 = self.state.time;
        let y0: State4 = [
            self.state.q.x,
            self.state.q.y,
            self.state.qd.x,
            self.state.qd.y,
        ];
        let tol = self.tolerance;
        let remaining = t_stop - t0;
        let hint = self.state.step_hint.min(MAX_STEP);
        let mut h = hint.min(remaining);
        let params = self.params.clone();
        let rhs = Self::rhs(&params, self.state.hold, env);
        let mut f = |t: f64, y: &State4| rhs(t, y);
        let (y1, err) = loop {
            let (y1, err) = dopri_step(&mut f, t0, &y0, h, tol);
            if !y1.iter().all(|v| v.is_finite()) {
                if h < 1e-15 {
                    return Err(format!("the state became non-finite at t = {t0}"));
                }
                h *= 0.1;
                continue;
            }
            if err <= 1.0 {
                break (y1, err);
            }
            h = next_step_size(h, err).max(1e-16);
            if h < 1e-14 {
                return Err(format!("the step size fell below 1e-14 s at t = {t0}"));
            }
        };
        let truncated = h >= remaining;
        let proposed = next_step_size(h, err).min(MAX_STEP);
        self.state.step_hint = if truncated {
            hint.max(proposed)
        } else {
            proposed
        };

        // The first crossing inside the step, located on the integrator's
        // own trajectory (a fresh step of size tau from t0) by the Illinois
        // method, to 1e-14 s.
        let mut first: Option<(f64, Crossing, State4)> = None;
        for c in self.crossings() {
            let g0 = self.crossing_value(c, &y0, env);
            let g1 = self.crossing_value(c, &y1, env);
            if !(g0 >= 0.0 && g1 < 0.0) {
                continue;
            }
            let (tau, ye) = self.locate(c, &y0, t0, h, g0, g1, env);
            if first.as_ref().is_none_or(|(t, _, _)| tau < *t) {
                first = Some((tau, c, ye));
            }
        }
        match first {
            None => {
                self.set_state(if truncated { t_stop } else { t0 + h }, &y1);
            }
            Some((tau, c, ye)) => {
                self.set_state(t0 + tau, &ye);
                self.apply_crossing(c, events);
            }
        }
        self.check_body(events);
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn locate(
        &self,
        c: Crossing,
        y0: &State4,
        t0: f64,
        h: f64,
        g0: f64,
        g1: f64,
        env: &Environment,
    ) -> (f64, State4) {
        let rhs = Self::rhs(&self.params, self.state.hold, env);
        let mut f = |t: f64, y: &State4| rhs(t, y);
        let tol = self.tolerance;
        let (mut a, mut fa) = (0.0, g0);
        let (mut b, mut fb) = (h, g1);
        let mut side = 0i8;
        for _ in 0..200 {
            if b - a <= 1e-14 {
                break;
            }
            let mut tau = (a * fb - b * fa) / (fb - fa);
            if !(tau > a && tau < b) {
                tau = 0.5 * (a + b);
            }
            let (y, _) = dopri_step(&mut f, t0, y0, tau, tol);
            let g = self.crossing_value(c, &y, env);
            if g == 0.0 {
                // Exactly on the boundary: the event happens here.
                return (tau, y);
            }
            if g > 0.0 {
                a = tau;
                fa = g;
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            } else {
                b = tau;
                fb = g;
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            }
        }
        // The earliest point known to be at or past the crossing, so that
        // the event is applied where it happened (within 1e-14 s).
        let (y, _) = dopri_step(&mut f, t0, y0, b, tol);
        (b, y)
    }

    fn set_state(&mut self, t: f64, y: &State4) {
        self.state.time = t;
        self.state.q = Vector2::new(y[0], y[1]);
        self.state.qd = Vector2::new(y[2], y[3]);
    }

    fn apply_crossing(&mut self, c: Crossing, events: &mut Vec<Event>) {
        let t = self.state.time;
        match c {
            Crossing::Release => {
                self.state.q.x = self.state.q.x.max(self.params.latch_release_theta1);
                self.release(events);
            }
            Crossing::LeaveStop(j) => {
                self.state.hold[j] = Hold::Free;
                events.push(Event::LeftStop {
                    time: t,
                    coordinate: j,
                });
            }
            Crossing::Stop(j) => {
                self.state.q[j] = 0.0;
                let (impulse, _) = self.impact(j, 0.0);
                self.state.hold[j] = Hold::Stop;
                events.push(Event::StopImpact {
                    time: t,
                    coordinate: j,
                    impulse,
                });
            }
            Crossing::Lock(j) => {
                self.state.q[j] = if j == 0 {
                    self.params.lock_theta1
                } else {
                    self.params.lock_phi
                };
                let speed = self.state.qd[j].abs();
                let e = self.params.lock_restitution;
                let engaged = e * speed < LOCK_ENGAGE_SPEED;
                let (impulse, energy_loss) = self.impact(j, if engaged { 0.0 } else { e });
                self.state.lock_impulse[j] += impulse;
                if engaged {
                    self.state.hold[j] = Hold::Lock;
                    self.state.locked_at[j] = Some(t);
                }
                events.push(Event::LockImpact {
                    time: t,
                    coordinate: j,
                    impulse,
                    speed,
                    energy_loss,
                    engaged,
                });
                if engaged && self.state.hold == [Hold::Lock, Hold::Lock] {
                    events.push(Event::Deployed { time: t });
                }
            }
        }
    }

    /// Impact of coordinate j on its stop or lock: q'_j -> -e q'_j, the
    /// other free coordinate keeps its generalized momentum. Returns the
    /// angular impulse on j (N.m.s) and the kinetic energy lost (J).
    fn impact(&mut self, j: usize, restitution: f64) -> (f64, f64) {
        let p = &self.params;
        let m = mass_matrix(p, self.state.q.y);
        let before = self.state.qd;
        let mut dv = Vector2::zeros();
        dv[j] = -(1.0 + restitution) * before[j];
        let i = 1 - j;
        if self.state.hold[i] == Hold::Free {
            dv[i] = -m[(i, j)] * dv[j] / m[(i, i)];
        }
        self.state.qd = before + dv;
        let impulse = (m * dv)[j];
        let loss = kinetic_energy(p, self.state.q.y, before)
            - kinetic_energy(p, self.state.q.y, self.state.qd);
        self.state.impact_loss += loss;
        (impulse, loss)
    }

    fn check_body(&mut self, events: &mut Vec<Event>) {
        let clearance = body_clearance(&self.params, self.state.q.x, self.state.q.y);
        let inside = clearance < -1e-12;
        if inside != self.state.inside_body {
            self.state.inside_body = inside;
            let time = self.state.time;
            events.push(if inside {
                Event::EnteredBody { time, clearance }
            } else {
                Event::LeftBody { time }
            });
        }
    }

    /// Flat little-endian bytes of the state (not the parameters).
    pub fn state_to_bytes(&self, out: &mut Vec<u8>) {
        let s = &self.state;
        for v in [s.time, s.q.x, s.q.y, s.qd.x, s.qd.y] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(s.hold[0].code());
        out.push(s.hold[1].code());
        for v in [s.released_at, s.locked_at[0], s.locked_at[1]] {
            out.push(v.is_some() as u8);
            out.extend_from_slice(&v.unwrap_or(0.0).to_le_bytes());
        }
        for v in [
            s.lock_impulse[0],
            s.lock_impulse[1],
            s.impact_loss,
            s.step_hint,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(s.charge_fired as u8);
        out.push(s.inside_body as u8);
    }

    /// Read what [`Deployment::state_to_bytes`] wrote; `None` if malformed.
    pub fn state_from_bytes(bytes: &mut &[u8]) -> Option<DeploymentState> {
        fn f64_(b: &mut &[u8]) -> Option<f64> {
            let (head, rest) = b.split_first_chunk::<8>()?;
            *b = rest;
            Some(f64::from_le_bytes(*head))
        }
        fn u8_(b: &mut &[u8]) -> Option<u8> {
            let (head, rest) = b.split_first()?;
            *b = rest;
            Some(*head)
        }
        fn opt(b: &mut &[u8]) -> Option<Option<f64>> {
            let flag = u8_(b)?;
            let v = f64_(b)?;
            match flag {
                0 => Some(None),
                1 => Some(Some(v)),
                _ => None,
            }
        }
        let time = f64_(bytes)?;
        let q = Vector2::new(f64_(bytes)?, f64_(bytes)?);
        let qd = Vector2::new(f64_(bytes)?, f64_(bytes)?);
        let hold = [Hold::from_code(u8_(bytes)?)?, Hold::from_code(u8_(bytes)?)?];
        let released_at = opt(bytes)?;
        let locked_at = [opt(bytes)?, opt(bytes)?];
        let lock_impulse = [f64_(bytes)?, f64_(bytes)?];
        let impact_loss = f64_(bytes)?;
        let step_hint = f64_(bytes)?;
        let charge_fired = u8_(bytes)? == 1;
        let inside_body = u8_(bytes)? == 1;
        // Every number finite, the event times included: the outputs
        // (deploy_time, lock impulses) report them as they are.
        let events = [released_at, locked_at[0], locked_at[1]];
        let all_finite = [time, q.x, q.y, qd.x, qd.y, step_hint, impact_loss]
            .iter()
            .chain(&lock_impulse)
            .chain(events.iter().flatten())
            .all(|v| v.is_finite());
        if !all_finite || step_hint <= 0.0 {
            return None;
        }
        Some(DeploymentState {
            time,
            q,
            qd,
            hold,
            released_at,
            locked_at,
            lock_impulse,
            impact_loss,
            charge_fired,
            step_hint,
            inside_body,
        })
    }
}
