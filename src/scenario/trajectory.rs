//! The trajectory `stereoflight simulate` writes: one row per output instant, as CSV or JSON.

use std::io::{self, Write};

use serde::Serialize;

use crate::aircraft::air_angles;
use crate::attitude::ChartSwitch;
use crate::sim::Simulation;

/// One instant of a flight. Angles in degrees where the name says `_deg`, else radians; chart
/// coordinates as the chart holds them (ψ θ φ in rad, λ μ σ, λ μ δ, or w x y z).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrajectoryRow {
    pub t: f64,
    pub north_m: f64,
    pub east_m: f64,
    pub down_m: f64,
    pub altitude_m: f64,
    pub v_north: f64,
    pub v_east: f64,
    pub v_down: f64,
    pub airspeed: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub psi_deg: f64,
    pub theta_deg: f64,
    pub phi_deg: f64,
    pub chart: &'static str,
    /// The active chart's coordinates (three, or four for the quaternion).
    pub chart_coordinates: Vec<f64>,
    pub qw: f64,
    pub qx: f64,
    pub qy: f64,
    pub qz: f64,
    pub p: f64,
    pub q: f64,
    pub r: f64,
    pub elevator_deg: f64,
    pub aileron_deg: f64,
    pub rudder_deg: f64,
    pub throttle: f64,
    pub phase: &'static str,
    /// Geodesic distance between the chart attitude and the shadow quaternion, rad.
    pub shadow_error: f64,
}

impl TrajectoryRow {
    pub fn from_simulation(sim: &Simulation) -> Self {
        let s = sim.state();
        let v = s.velocity_ned();
        let (airspeed, alpha, beta) = air_angles(&s.velocity_body);
        let e = s.attitude.to_euler();
        let q = s.attitude.to_quaternion();
        let surfaces = sim.surfaces();
        Self {
            t: sim.t(),
            north_m: s.position_ned.x,
            east_m: s.position_ned.y,
            down_m: s.position_ned.z,
            altitude_m: s.altitude(),
            v_north: v.x,
            v_east: v.y,
            v_down: v.z,
            airspeed,
            alpha_deg: alpha.to_degrees(),
            beta_deg: beta.to_degrees(),
            psi_deg: e.psi.to_degrees(),
            theta_deg: e.theta.to_degrees(),
            phi_deg: e.phi.to_degrees(),
            chart: s.attitude.chart().name(),
            chart_coordinates: s.attitude.coordinates(),
            qw: q.w,
            qx: q.x,
            qy: q.y,
            qz: q.z,
            p: s.omega_body.x,
            q: s.omega_body.y,
            r: s.omega_body.z,
            elevator_deg: surfaces.elevator.to_degrees(),
            aileron_deg: surfaces.aileron.to_degrees(),
            rudder_deg: surfaces.rudder.to_degrees(),
            throttle: surfaces.throttle,
            phase: sim.phase(),
            shadow_error: s.shadow_error(),
        }
    }
}

const CSV_HEADER: &str = "t,north_m,east_m,down_m,altitude_m,v_north,v_east,v_down,airspeed,alpha_deg,beta_deg,psi_deg,theta_deg,phi_deg,chart,chart_1,chart_2,chart_3,chart_4,qw,qx,qy,qz,p,q,r,elevator_deg,aileron_deg,rudder_deg,throttle,phase,shadow_error";

/// CSV with a header; `chart_1…chart_4` are the active chart's coordinates (`chart_4` only for
/// the quaternion).
pub fn write_csv(out: &mut impl Write, rows: &[TrajectoryRow]) -> io::Result<()> {
    writeln!(out, "{CSV_HEADER}")?;
    for r in rows {
        let c = &r.chart_coordinates;
        let coordinate = |i: usize| c.get(i).map_or(String::new(), |v| format!("{v:?}"));
        let numbers = [
            r.t,
            r.north_m,
            r.east_m,
            r.down_m,
            r.altitude_m,
            r.v_north,
            r.v_east,
            r.v_down,
            r.airspeed,
            r.alpha_deg,
            r.beta_deg,
            r.psi_deg,
            r.theta_deg,
            r.phi_deg,
        ];
        let after = [
            r.qw,
            r.qx,
            r.qy,
            r.qz,
            r.p,
            r.q,
            r.r,
            r.elevator_deg,
            r.aileron_deg,
            r.rudder_deg,
            r.throttle,
        ];
        // `{:?}` is the shortest text that reads back to the same f64 (1e-18, not 0.000…).
        let join = |values: &[f64]| {
            values
                .iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(",")
        };
        writeln!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            join(&numbers),
            r.chart,
            coordinate(0),
            coordinate(1),
            coordinate(2),
            coordinate(3),
            join(&after),
            r.phase,
            format_args!("{:?}", r.shadow_error)
        )?;
    }
    Ok(())
}

#[derive(Serialize)]
struct SwitchJson {
    t: f64,
    from: &'static str,
    to: &'static str,
    theta_deg: f64,
}

#[derive(Serialize)]
struct TrajectoryJson<'a> {
    aircraft: &'a str,
    scheme: &'a str,
    dt: f64,
    switches: Vec<SwitchJson>,
    samples: &'a [TrajectoryRow],
}

/// One JSON object: `{"aircraft", "scheme", "dt", "switches": [...], "samples": [...]}`.
pub fn write_json(
    out: &mut impl Write,
    aircraft: &str,
    scheme: &str,
    dt: f64,
    switches: &[ChartSwitch],
    rows: &[TrajectoryRow],
) -> io::Result<()> {
    let doc = TrajectoryJson {
        aircraft,
        scheme,
        dt,
        switches: switches
            .iter()
            .map(|s| SwitchJson {
                t: s.t,
                from: s.from.name(),
                to: s.to.name(),
                theta_deg: s.theta.to_degrees(),
            })
            .collect(),
        samples: rows,
    };
    serde_json::to_writer(&mut *out, &doc).map_err(io::Error::other)?;
    writeln!(out)
}
