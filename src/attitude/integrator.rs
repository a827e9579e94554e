//! Attitude-only integration at given body rates: the kinematics of the paper on its own, as the
//! `integrate` command and the accuracy studies use it.

use nalgebra::Vector3;

use super::chart::Attitude;
use super::switching::{ChartSwitch, ChartSwitching, Scheme, SwitchingConfig, rk4_chart_step};

/// Integrates `dR/dt = R [ω]×` in the active chart of a [`Scheme`], switching as it goes.
#[derive(Debug, Clone)]
pub struct AttitudeIntegrator {
    attitude: Attitude,
    switching: ChartSwitching,
    t: f64,
    steps: u64,
}

impl AttitudeIntegrator {
    /// Starts at `initial` (in any representation), converted into the scheme's starting chart.
    pub fn new(initial: &Attitude, scheme: Scheme, config: SwitchingConfig) -> Self {
        let switching = ChartSwitching::new(scheme, config);
        Self {
            attitude: switching.initial(initial),
            switching,
            t: 0.0,
            steps: 0,
        }
    }

    /// One RK4 step of `dt` seconds at constant body rates `omega_body` (rad/s), then the regime
    /// check. Allocation-free except when a switch is logged.
    #[inline]
    pub fn step(&mut self, omega_body: &Vector3<f64>, dt: f64) {
        let next = match &self.attitude {
            Attitude::Euler(e) => Attitude::Euler(rk4_chart_step(e, omega_body, dt)),
            Attitude::Nadir(n) => Attitude::Nadir(rk4_chart_step(n, omega_body, dt)),
            Attitude::Zenith(z) => Attitude::Zenith(rk4_chart_step(z, omega_body, dt)),
            Attitude::Quaternion(q) => Attitude::Quaternion(rk4_chart_step(q, omega_body, dt)),
        };
        self.t += dt;
        self.steps += 1;
        self.attitude = self.switching.settle(next, self.t);
    }

    /// The attitude now, in the chart the scheme holds it in.
    pub fn attitude(&self) -> &Attitude {
        &self.attitude
    }

    /// Time integrated so far, s.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The chart switches so far, in order (in a very long run the first and the latest ones).
    pub fn switches(&self) -> &[ChartSwitch] {
        self.switching.log()
    }

    /// The bounded switch log, with the count of switches it let go.
    pub fn switch_log(&self) -> &crate::attitude::SwitchLog {
        self.switching.switch_log()
    }

    /// The scheme it integrates with.
    pub fn scheme(&self) -> Scheme {
        self.switching.scheme()
    }
}
