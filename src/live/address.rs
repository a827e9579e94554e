//! Where a live stream comes from, as a user writes it: the forms MAVLink's own tools
//! (pymavlink, MAVProxy, mavlink-router) use.
//!
//! | form | what it does |
//! |---|---|
//! | `udpin:HOST:PORT` (or `udp:`) | listens for UDP datagrams on HOST:PORT (`udpin:0.0.0.0:14550`, where PX4 and ArduPilot SITL send) |
//! | `udpout:HOST:PORT` | sends a ground station's `HEARTBEAT` to HOST:PORT once a second, so that a vehicle listening there starts streaming to us, and reads what comes back |
//! | `tcp:HOST:PORT` (or `tcpout:`) | connects to a TCP server (`tcp:127.0.0.1:5760`, a SITL's port) |
//! | `tcpin:HOST:PORT` | listens for one TCP connection at a time |
//! | `serial:DEVICE:BAUD` | a serial port (a telemetry radio: `serial:/dev/ttyUSB0:57600`) |
//! | `ws://HOST:PORT/PATH` | a WebSocket carrying raw MAVLink bytes in binary frames (`stereoflight bridge`, pymavlink's WebSocket server) |

use std::str::FromStr;

use serde::Serialize;

/// A live stream's source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LiveAddress {
    /// Listen for UDP on host:port.
    UdpIn(HostPort),
    /// Announce ourselves to host:port over UDP and read its replies.
    UdpOut(HostPort),
    /// Connect to a TCP server.
    TcpOut(HostPort),
    /// Listen for a TCP connection.
    TcpIn(HostPort),
    /// A serial port at a baud rate.
    Serial {
        /// The device (`/dev/ttyUSB0`, `COM3`).
        device: String,
        /// Bits a second.
        baud: u32,
    },
    /// A WebSocket URL (`ws://` or `wss://`).
    WebSocket(String),
}

/// A host (a name, an IPv4 address or a bracketed IPv6 one) and a port.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HostPort {
    /// As written, without brackets.
    pub host: String,
    /// 0–65535 (0 for "any", when listening).
    pub port: u16,
}

impl std::fmt::Display for HostPort {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.host.contains(':') {
            write!(f, "[{}]:{}", self.host, self.port)
        } else {
            write!(f, "{}:{}", self.host, self.port)
        }
    }
}

/// The forms a source can take, for messages.
pub const ADDRESS_FORMS: &str = "udpin:HOST:PORT, udpout:HOST:PORT, tcp:HOST:PORT, tcpin:HOST:PORT, serial:DEVICE:BAUD or ws://HOST:PORT/PATH";

/// A source that cannot be used, named with the forms that can.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("live source '{}': {problem} (the forms are {ADDRESS_FORMS})", crate::quoted::quoted(.value))]
pub struct AddressError {
    /// The source as given.
    pub value: String,
    /// What is wrong with it.
    pub problem: String,
}

impl FromStr for LiveAddress {
    type Err = AddressError;

    fn from_str(s: &str) -> Result<Self, AddressError> {
        let fail = |problem: &str| AddressError {
            value: s.to_string(),
            problem: problem.to_string(),
        };
        if s.starts_with("ws://") || s.starts_with("wss://") {
            let rest = s.split_once("://").map(|(_, r)| r).unwrap_or("");
            if rest.is_empty() || rest.starts_with('/') {
                return Err(fail("the URL has no host"));
            }
            return Ok(LiveAddress::WebSocket(s.to_string()));
        }
        let Some((scheme, rest)) = s.split_once(':') else {
            return Err(fail("no scheme"));
        };
        let host_port = || parse_host_port(rest).map_err(|p| fail(&p));
        match scheme {
            "udpin" | "udp" => Ok(LiveAddress::UdpIn(host_port()?)),
            "udpout" => Ok(LiveAddress::UdpOut(host_port()?)),
            "tcp" | "tcpout" => Ok(LiveAddress::TcpOut(host_port()?)),
            "tcpin" => Ok(LiveAddress::TcpIn(host_port()?)),
            "serial" => {
                let (device, baud) = rest
                    .rsplit_once(':')
                    .ok_or_else(|| fail("a serial port is serial:DEVICE:BAUD"))?;
                let baud: u32 = baud
                    .parse()
                    .ok()
                    .filter(|&b| (50..=20_000_000).contains(&b))
                    .ok_or_else(|| fail("the baud rate is a whole number, 50 to 20000000"))?;
                if device.is_empty() {
                    return Err(fail("no serial device"));
                }
                Ok(LiveAddress::Serial {
                    device: device.to_string(),
                    baud,
                })
            }
            _ => Err(fail("an unknown scheme")),
        }
    }
}

fn parse_host_port(s: &str) -> Result<HostPort, String> {
    let (host, port) = if let Some(rest) = s.strip_prefix('[') {
        let (host, after) = rest
            .split_once(']')
            .ok_or("an IPv6 address is written [ADDRESS]:PORT")?;
        let port = after.strip_prefix(':').ok_or("no port")?;
        (host, port)
    } else {
        s.rsplit_once(':').ok_or("no port (HOST:PORT)")?
    };
    if host.is_empty() {
        return Err("no host".to_string());
    }
    let port = port
        .parse::<u16>()
        .map_err(|_| "the port is a whole number, 0 to 65535".to_string())?;
    Ok(HostPort {
        host: host.to_string(),
        port,
    })
}

impl std::fmt::Display for LiveAddress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LiveAddress::UdpIn(a) => write!(f, "udpin:{a}"),
            LiveAddress::UdpOut(a) => write!(f, "udpout:{a}"),
            LiveAddress::TcpOut(a) => write!(f, "tcp:{a}"),
            LiveAddress::TcpIn(a) => write!(f, "tcpin:{a}"),
            LiveAddress::Serial { device, baud } => write!(f, "serial:{device}:{baud}"),
            LiveAddress::WebSocket(url) => f.write_str(url),
        }
    }
}

impl Serialize for LiveAddress {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_form_reads_and_prints_back() {
        for (given, shown) in [
            ("udpin:0.0.0.0:14550", "udpin:0.0.0.0:14550"),
            ("udp:127.0.0.1:14550", "udpin:127.0.0.1:14550"),
            ("udpout:10.0.0.2:14555", "udpout:10.0.0.2:14555"),
            ("tcp:127.0.0.1:5760", "tcp:127.0.0.1:5760"),
            ("tcpout:localhost:5760", "tcp:localhost:5760"),
            ("tcpin:[::1]:5760", "tcpin:[::1]:5760"),
            ("serial:/dev/ttyUSB0:57600", "serial:/dev/ttyUSB0:57600"),
            ("serial:COM3:115200", "serial:COM3:115200"),
            ("ws://127.0.0.1:8765/mavlink", "ws://127.0.0.1:8765/mavlink"),
        ] {
            let a: LiveAddress = given.parse().unwrap();
            assert_eq!(a.to_string(), shown);
        }
    }

    #[test]
    fn a_bad_source_is_named_with_the_forms() {
        for (bad, problem) in [
            ("14550", "no scheme"),
            ("udpin:14550", "no port"),
            ("udpin::14550", "no host"),
            ("tcp:host:99999", "the port is a whole number"),
            ("serial:/dev/ttyUSB0", "a serial port is"),
            ("serial:/dev/ttyUSB0:fast", "the baud rate"),
            ("ftp:host:21", "an unknown scheme"),
            ("ws://", "no host"),
            ("tcpin:[::1:5760", "IPv6"),
        ] {
            let e = bad.parse::<LiveAddress>().unwrap_err().to_string();
            assert!(
                e.contains(bad) && e.contains(problem) && e.contains("udpin:HOST:PORT"),
                "{e}"
            );
        }
    }
}
