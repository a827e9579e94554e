//! MAVLink streams for the live tests, written with the `mavlink` crate's own encoder (the
//! tests against a real peer use pymavlink, tests/mavlink/vehicle.py).

use mavlink::MavHeader;
use mavlink::dialects::common::{
    ATTITUDE_DATA, ATTITUDE_QUATERNION_DATA, HEARTBEAT_DATA, MavAutopilot, MavMessage, MavType,
    VFR_HUD_DATA,
};

/// One system's frames, in MAVLink 2, sequence numbers counting up.
pub struct Sender {
    pub system: u8,
    pub sequence: u8,
    pub bytes: Vec<u8>,
}

impl Sender {
    pub fn new(system: u8) -> Self {
        Self {
            system,
            sequence: 0,
            bytes: Vec::new(),
        }
    }

    /// The next frame's header; the sequence counts on.
    fn header(&mut self) -> MavHeader {
        let header = MavHeader {
            system_id: u32::from(self.system),
            component_id: 1,
            sequence: self.sequence,
        };
        self.sequence = self.sequence.wrapping_add(1);
        header
    }

    pub fn send(&mut self, message: &MavMessage) {
        let header = self.header();
        mavlink::write_v2_msg(&mut self.bytes, header, message).unwrap();
    }

    pub fn send_v1(&mut self, message: &MavMessage) {
        let header = self.header();
        mavlink::write_v1_msg(&mut self.bytes, header, message).unwrap();
    }

    pub fn heartbeat(&mut self, mavtype: MavType, autopilot: MavAutopilot) {
        self.send(&MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            mavtype,
            autopilot,
            mavlink_version: 3,
            ..Default::default()
        }));
    }

    /// An `ATTITUDE_QUATERNION` of pitch `theta_deg` (heading north, wings level).
    pub fn pitch(&mut self, ms: u32, theta_deg: f64) {
        let half = theta_deg.to_radians() / 2.0;
        self.quaternion(
            ms,
            [half.cos() as f32, 0.0, half.sin() as f32, 0.0],
            [0.0; 4],
        );
    }

    pub fn quaternion(&mut self, ms: u32, q: [f32; 4], offset: [f32; 4]) {
        self.send(&MavMessage::ATTITUDE_QUATERNION(ATTITUDE_QUATERNION_DATA {
            time_boot_ms: ms,
            q1: q[0],
            q2: q[1],
            q3: q[2],
            q4: q[3],
            rollspeed: 0.01,
            pitchspeed: 0.02,
            yawspeed: 0.03,
            repr_offset_q: offset,
        }));
    }

    pub fn euler(&mut self, ms: u32, roll: f32, pitch: f32, yaw: f32) {
        self.send(&MavMessage::ATTITUDE(ATTITUDE_DATA {
            time_boot_ms: ms,
            roll,
            pitch,
            yaw,
            ..Default::default()
        }));
    }

    pub fn hud(&mut self, airspeed: f32, altitude: f32) {
        self.send(&MavMessage::VFR_HUD(VFR_HUD_DATA {
            airspeed,
            alt: altitude,
            ..Default::default()
        }));
    }
}

/// A pull up through the vertical and over: θ from 0 to 90° and back down the other side, as
/// `ATTITUDE_QUATERNION` at 100 Hz, with a heartbeat a second.
pub fn pull_over(system: u8, mavtype: MavType) -> Vec<u8> {
    let mut s = Sender::new(system);
    for i in 0..400u32 {
        if i % 100 == 0 {
            s.heartbeat(mavtype, MavAutopilot::MAV_AUTOPILOT_PX4);
        }
        // The nose goes up through 90° and over onto its back: pitch about y from 0 to 180°.
        let angle = 180.0 * f64::from(i) / 399.0;
        s.pitch(10 * i, angle);
        if i % 10 == 0 {
            s.hud(40.0, 120.0);
        }
    }
    s.bytes
}
