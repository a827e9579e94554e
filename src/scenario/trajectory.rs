//! The trajectory `stereoflight simulate` writes: one row per output instant, as CSV or JSON.

use std::io::{self, Write};

use serde::Serialize;

use super::flight::FlightEnd;
use crate::aircraft::air_angles;
use crate::attitude::SwitchLog;
use crate::sim::{Halt, Simulation};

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
    /// The autopilot's phase, or "manual" (a flight recording's own, read from its file).
    pub phase: std::borrow::Cow<'static, str>,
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
            phase: sim.phase().into(),
            shadow_error: s.shadow_error(),
        }
    }
}

/// The header line of the CSV (`simulate`'s, and the first columns of a flight recording).
pub const CSV_HEADER: &str = "t,north_m,east_m,down_m,altitude_m,v_north,v_east,v_down,airspeed,alpha_deg,beta_deg,psi_deg,theta_deg,phi_deg,chart,chart_1,chart_2,chart_3,chart_4,qw,qx,qy,qz,p,q,r,elevator_deg,aileron_deg,rudder_deg,throttle,phase,shadow_error";

/// CSV with a header; `chart_1…chart_4` are the active chart's coordinates (`chart_4` only for
/// the quaternion).
pub fn write_csv(out: &mut (impl Write + ?Sized), rows: &[TrajectoryRow]) -> io::Result<()> {
    write_csv_header(out)?;
    rows.iter().try_for_each(|r| write_csv_row(out, r))
}

/// The CSV header line.
pub fn write_csv_header(out: &mut (impl Write + ?Sized)) -> io::Result<()> {
    writeln!(out, "{CSV_HEADER}")
}

/// One CSV row, for writing a flight as it is flown.
pub fn write_csv_row(out: &mut (impl Write + ?Sized), r: &TrajectoryRow) -> io::Result<()> {
    write_csv_fields(out, r)?;
    writeln!(out)
}

/// One CSV row's fields, without the line's end (a flight recording adds its own columns).
pub fn write_csv_fields(out: &mut (impl Write + ?Sized), r: &TrajectoryRow) -> io::Result<()> {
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
    write!(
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
    )
}

#[derive(Serialize)]
struct SwitchJson {
    t: f64,
    from: &'static str,
    to: &'static str,
    theta_deg: f64,
}

#[derive(Serialize)]
struct EndJson {
    /// duration, figure-done, stop, ground-contact, non-finite
    reason: &'static str,
    t: f64,
    /// The one-line account of a halt (ground contact, non-finite state).
    #[serde(skip_serializing_if = "Option::is_none")]
    message: Option<String>,
}

/// A flight written as one JSON object while it is flown:
/// `{"aircraft", "scheme", "dt", "samples": [...], "switch_count", "switches_omitted",
/// "switches": [...], "end": {"reason", "t", "message"?}}`. The samples come first because the
/// switches are known only at the end.
pub struct JsonTrajectory {
    rows: u64,
}

impl JsonTrajectory {
    /// Writes the head of the object, up to the opening of `samples`.
    pub fn begin(
        out: &mut (impl Write + ?Sized),
        aircraft: &str,
        scheme: &str,
        dt: f64,
    ) -> io::Result<Self> {
        let text = |s: &str| serde_json::Value::from(s).to_string();
        write!(
            out,
            "{{\"aircraft\":{},\"scheme\":{},\"dt\":{},\"samples\":[",
            text(aircraft),
            text(scheme),
            serde_json::Value::from(dt)
        )?;
        Ok(Self { rows: 0 })
    }

    /// One sample.
    pub fn row(&mut self, out: &mut (impl Write + ?Sized), row: &TrajectoryRow) -> io::Result<()> {
        if self.rows > 0 {
            out.write_all(b",")?;
        }
        self.rows += 1;
        serde_json::to_writer(&mut *out, row).map_err(io::Error::other)
    }

    /// Closes `samples` and writes the switches and how the flight ended.
    pub fn finish(
        self,
        out: &mut (impl Write + ?Sized),
        switches: &SwitchLog,
        ended: &FlightEnd,
        end: f64,
    ) -> io::Result<()> {
        let list: Vec<SwitchJson> = switches
            .kept()
            .iter()
            .map(|s| SwitchJson {
                t: s.t,
                from: s.from.name(),
                to: s.to.name(),
                theta_deg: s.theta.to_degrees(),
            })
            .collect();
        let (reason, message) = match ended {
            FlightEnd::Duration => ("duration", None),
            FlightEnd::FigureDone => ("figure-done", None),
            FlightEnd::Stop => ("stop", None),
            FlightEnd::Halted(h @ Halt::GroundContact { .. }) => {
                ("ground-contact", Some(h.to_string()))
            }
            FlightEnd::Halted(h @ Halt::NonFinite { .. }) => ("non-finite", Some(h.to_string())),
        };
        write!(
            out,
            "],\"switch_count\":{},\"switches_omitted\":{},\"switches\":",
            switches.total(),
            switches.omitted()
        )?;
        serde_json::to_writer(&mut *out, &list).map_err(io::Error::other)?;
        out.write_all(b",\"end\":")?;
        serde_json::to_writer(
            &mut *out,
            &EndJson {
                reason,
                t: end,
                message,
            },
        )
        .map_err(io::Error::other)?;
        writeln!(out, "}}")
    }
}
