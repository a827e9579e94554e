//! The native transports of a live stream: UDP, TCP, a serial port, a WebSocket; each read
//! as raw bytes on a thread of its own ([`LinkReader`]), reopened after a loss, its state told
//! as it changes. Reading is all a link does, with one exception said where it is: `udpout:`
//! sends a ground station's `HEARTBEAT` once a second, so that a vehicle listening there
//! starts to stream (what every ground station does). No byte from a page, the app or a user
//! is ever written to a vehicle.

use std::io::Read;
use std::net::{SocketAddr, TcpListener, TcpStream, ToSocketAddrs, UdpSocket};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError};
use std::time::{Duration, Instant};

use super::address::{HostPort, LiveAddress};
use super::health::LinkState;

/// How long one read waits before the reader looks at its stop flag.
const READ_WAIT: Duration = Duration::from_millis(100);

/// The longest wait between two attempts to reopen a lost link.
const RETRY_MAX: Duration = Duration::from_secs(2);

/// Byte chunks queued between the reader and its consumer: a consumer that falls behind makes
/// the reader wait (and the system drop datagrams), never the queue grow.
const QUEUE: usize = 1024;

/// The largest WebSocket message or frame accepted: a MAVLink frame is at most 280 bytes, a
/// bridge batches a few hundred.
pub const MAX_WEBSOCKET_MESSAGE: usize = 1 << 20;

/// What the reader tells its consumer.
#[derive(Debug, Clone, PartialEq)]
pub enum LinkEvent {
    /// The link's state changed.
    State(LinkState),
    /// Bytes arrived.
    Bytes(Vec<u8>),
    /// Something arrived that is not MAVLink bytes (a WebSocket text message), in words.
    Ignored(String),
}

/// Why a link could not be opened or read.
#[derive(Debug, thiserror::Error)]
pub enum LinkError {
    /// The host name resolves to nothing.
    #[error("{0} resolves to no address")]
    NoAddress(String),
    /// The system refused (a port in use, no route, a device that is not there).
    #[error("{what}: {source}")]
    Io {
        /// What was being done.
        what: String,
        /// The system's word.
        source: std::io::Error,
    },
    /// The serial port would not open.
    #[error("serial port {device}: {message}")]
    Serial {
        /// The device.
        device: String,
        /// The driver's word.
        message: String,
    },
    /// The WebSocket handshake or stream failed.
    #[error("WebSocket {url}: {message}")]
    WebSocket {
        /// The URL.
        url: String,
        /// What failed.
        message: String,
    },
    /// The other end closed the link.
    #[error("{0}")]
    Closed(String),
}

fn io(what: impl Into<String>) -> impl FnOnce(std::io::Error) -> LinkError {
    let what = what.into();
    move |source| LinkError::Io { what, source }
}

fn resolve(a: &HostPort) -> Result<SocketAddr, LinkError> {
    (a.host.as_str(), a.port)
        .to_socket_addrs()
        .map_err(io(format!("resolving {a}")))?
        .next()
        .ok_or_else(|| LinkError::NoAddress(a.to_string()))
}

/// One opened link.
enum Connection {
    Udp {
        socket: UdpSocket,
        /// For `udpout:`: where the heartbeat goes and when it went last.
        announce: Option<(SocketAddr, Instant)>,
    },
    Tcp(TcpStream),
    TcpListening(TcpListener, Option<TcpStream>),
    Serial(Box<dyn serialport::SerialPort>),
    WebSocket(Box<tungstenite::WebSocket<tungstenite::stream::MaybeTlsStream<TcpStream>>>),
}

/// What one read gave.
enum Got {
    Bytes(usize),
    Nothing,
    Text(String),
}

impl Connection {
    fn open(address: &LiveAddress) -> Result<Self, LinkError> {
        Ok(match address {
            LiveAddress::UdpIn(a) => {
                let socket =
                    UdpSocket::bind(resolve(a)?).map_err(io(format!("listening on udp {a}")))?;
                socket
                    .set_read_timeout(Some(READ_WAIT))
                    .map_err(io("udp"))?;
                Connection::Udp {
                    socket,
                    announce: None,
                }
            }
            LiveAddress::UdpOut(a) => {
                let to = resolve(a)?;
                let any: SocketAddr = if to.is_ipv6() {
                    "[::]:0".parse().expect("an address")
                } else {
                    "0.0.0.0:0".parse().expect("an address")
                };
                let socket = UdpSocket::bind(any).map_err(io("udp"))?;
                socket
                    .set_read_timeout(Some(READ_WAIT))
                    .map_err(io("udp"))?;
                Connection::Udp {
                    socket,
                    announce: Some((to, Instant::now() - Duration::from_secs(2))),
                }
            }
            LiveAddress::TcpOut(a) => {
                let to = resolve(a)?;
                let stream = TcpStream::connect_timeout(&to, Duration::from_secs(3))
                    .map_err(io(format!("connecting to tcp {a}")))?;
                stream
                    .set_read_timeout(Some(READ_WAIT))
                    .map_err(io("tcp"))?;
                Connection::Tcp(stream)
            }
            LiveAddress::TcpIn(a) => {
                let listener =
                    TcpListener::bind(resolve(a)?).map_err(io(format!("listening on tcp {a}")))?;
                listener.set_nonblocking(true).map_err(io("tcp"))?;
                Connection::TcpListening(listener, None)
            }
            LiveAddress::Serial { device, baud } => {
                let port = serialport::new(device, *baud)
                    .timeout(READ_WAIT)
                    .open()
                    .map_err(|e| LinkError::Serial {
                        device: device.clone(),
                        message: e.to_string(),
                    })?;
                Connection::Serial(port)
            }
            LiveAddress::WebSocket(url) => {
                let fail = |message: String| LinkError::WebSocket {
                    url: url.clone(),
                    message,
                };
                if url.starts_with("wss://") {
                    return Err(fail(
                        "wss:// (TLS) is for the browser; natively, connect to the bridge's ws:// address"
                            .to_string(),
                    ));
                }
                let config = tungstenite::protocol::WebSocketConfig::default()
                    .max_message_size(Some(MAX_WEBSOCKET_MESSAGE))
                    .max_frame_size(Some(MAX_WEBSOCKET_MESSAGE));
                let (socket, _) =
                    tungstenite::client::connect_with_config(url.as_str(), Some(config), 3)
                        .map_err(|e| fail(e.to_string()))?;
                if let tungstenite::stream::MaybeTlsStream::Plain(stream) = socket.get_ref() {
                    stream
                        .set_read_timeout(Some(READ_WAIT))
                        .map_err(io("websocket"))?;
                }
                Connection::WebSocket(Box::new(socket))
            }
        })
    }

    fn read(&mut self, buf: &mut [u8]) -> Result<Got, LinkError> {
        let timed_out = |e: &std::io::Error| {
            matches!(
                e.kind(),
                std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
            )
        };
        match self {
            Connection::Udp { socket, announce } => {
                if let Some((to, last)) = announce
                    && last.elapsed() >= Duration::from_secs(1)
                {
                    *last = Instant::now();
                    // A ground station announcing itself (the one thing a link sends).
                    let _ = socket.send_to(&ground_station_heartbeat(), *to);
                }
                match socket.recv_from(buf) {
                    Ok((n, _)) => Ok(Got::Bytes(n)),
                    Err(e) if timed_out(&e) => Ok(Got::Nothing),
                    // A refused heartbeat comes back as an error on the next read: no one
                    // listens there yet.
                    Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => Ok(Got::Nothing),
                    Err(e) => Err(io("udp")(e)),
                }
            }
            Connection::Tcp(stream) => match stream.read(buf) {
                Ok(0) => Err(LinkError::Closed(
                    "the other end closed the connection".to_string(),
                )),
                Ok(n) => Ok(Got::Bytes(n)),
                Err(e) if timed_out(&e) => Ok(Got::Nothing),
                Err(e) => Err(io("tcp")(e)),
            },
            Connection::TcpListening(listener, client) => {
                if client.is_none() {
                    match listener.accept() {
                        Ok((stream, _)) => {
                            stream.set_nonblocking(false).map_err(io("tcp"))?;
                            stream
                                .set_read_timeout(Some(READ_WAIT))
                                .map_err(io("tcp"))?;
                            *client = Some(stream);
                        }
                        Err(e) if timed_out(&e) => {
                            std::thread::sleep(READ_WAIT);
                            return Ok(Got::Nothing);
                        }
                        Err(e) => return Err(io("tcp")(e)),
                    }
                }
                let stream = client.as_mut().expect("accepted above");
                match stream.read(buf) {
                    Ok(0) => {
                        *client = None;
                        Ok(Got::Nothing)
                    }
                    Ok(n) => Ok(Got::Bytes(n)),
                    Err(e) if timed_out(&e) => Ok(Got::Nothing),
                    Err(_) => {
                        *client = None;
                        Ok(Got::Nothing)
                    }
                }
            }
            Connection::Serial(port) => match port.read(buf) {
                Ok(n) => Ok(Got::Bytes(n)),
                Err(e) if timed_out(&e) => Ok(Got::Nothing),
                Err(e) => Err(io("serial")(e)),
            },
            Connection::WebSocket(socket) => match socket.read() {
                Ok(tungstenite::Message::Binary(bytes)) => {
                    let n = bytes.len().min(buf.len());
                    buf[..n].copy_from_slice(&bytes[..n]);
                    Ok(Got::Bytes(n))
                }
                Ok(tungstenite::Message::Text(text)) => Ok(Got::Text(format!(
                    "a text message of {} bytes (MAVLink comes in binary messages)",
                    text.len()
                ))),
                Ok(tungstenite::Message::Close(frame)) => Err(LinkError::Closed(match frame {
                    Some(f) if !f.reason.is_empty() => {
                        format!(
                            "the WebSocket was closed: {}",
                            crate::quoted::quoted(&f.reason)
                        )
                    }
                    _ => "the WebSocket was closed".to_string(),
                })),
                Ok(_) => Ok(Got::Nothing),
                Err(tungstenite::Error::Io(e)) if timed_out(&e) => Ok(Got::Nothing),
                Err(tungstenite::Error::ConnectionClosed | tungstenite::Error::AlreadyClosed) => {
                    Err(LinkError::Closed("the WebSocket was closed".to_string()))
                }
                Err(e) => Err(LinkError::WebSocket {
                    url: String::new(),
                    message: e.to_string(),
                }),
            },
        }
    }
}

/// A `HEARTBEAT` of a ground station (system 255, `MAV_TYPE_GCS`, `MAV_AUTOPILOT_INVALID`),
/// as MAVLink 2.
fn ground_station_heartbeat() -> Vec<u8> {
    use mavlink::dialects::common::{HEARTBEAT_DATA, MavAutopilot, MavMessage, MavType};
    let header = mavlink::MavHeader {
        system_id: 255,
        component_id: 190,
        sequence: 0,
    };
    let message = MavMessage::HEARTBEAT(HEARTBEAT_DATA {
        mavtype: MavType::MAV_TYPE_GCS,
        autopilot: MavAutopilot::MAV_AUTOPILOT_INVALID,
        mavlink_version: 3,
        ..Default::default()
    });
    let mut bytes = Vec::new();
    let _ = mavlink::write_v2_msg(&mut bytes, header, &message);
    bytes
}

/// A link read on its own thread: its events arrive through [`LinkReader::next`]; it reopens a
/// lost link until stopped (dropping the reader stops it).
pub struct LinkReader {
    events: Receiver<LinkEvent>,
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl LinkReader {
    /// Starts reading `address`.
    pub fn spawn(address: LiveAddress) -> Self {
        let (send, events) = std::sync::mpsc::sync_channel(QUEUE);
        let stop = Arc::new(AtomicBool::new(false));
        let flag = stop.clone();
        let thread = std::thread::Builder::new()
            .name(format!("live {address}"))
            .spawn(move || run(&address, &send, &flag))
            .ok();
        Self {
            events,
            stop,
            thread,
        }
    }

    /// The next event, waiting at most `wait`.
    pub fn next(&self, wait: Duration) -> Option<LinkEvent> {
        self.events.recv_timeout(wait).ok()
    }

    /// Every event waiting now, without waiting.
    pub fn drain(&self) -> impl Iterator<Item = LinkEvent> + '_ {
        self.events.try_iter()
    }
}

impl Drop for LinkReader {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// Sends `event` unless the reader is stopping; false when the consumer is gone.
fn tell(send: &SyncSender<LinkEvent>, stop: &AtomicBool, mut event: LinkEvent) -> bool {
    loop {
        if stop.load(Ordering::Relaxed) {
            return false;
        }
        match send.try_send(event) {
            Ok(()) => return true,
            Err(TrySendError::Full(back)) => {
                event = back;
                std::thread::sleep(Duration::from_millis(5));
            }
            Err(TrySendError::Disconnected(_)) => return false,
        }
    }
}

fn run(address: &LiveAddress, send: &SyncSender<LinkEvent>, stop: &AtomicBool) {
    let mut retry = Duration::from_millis(250);
    let mut buf = vec![0u8; 1 << 16];
    while !stop.load(Ordering::Relaxed) {
        if !tell(send, stop, LinkEvent::State(LinkState::Connecting)) {
            return;
        }
        let reason = match Connection::open(address) {
            Ok(mut link) => {
                retry = Duration::from_millis(250);
                if !tell(send, stop, LinkEvent::State(LinkState::Open)) {
                    return;
                }
                loop {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let event = match link.read(&mut buf) {
                        Ok(Got::Bytes(n)) => LinkEvent::Bytes(buf[..n].to_vec()),
                        Ok(Got::Nothing) => continue,
                        Ok(Got::Text(what)) => LinkEvent::Ignored(what),
                        Err(e) => break e.to_string(),
                    };
                    if !tell(send, stop, event) {
                        return;
                    }
                }
            }
            Err(e) => e.to_string(),
        };
        if !tell(send, stop, LinkEvent::State(LinkState::Closed { reason })) {
            return;
        }
        let until = Instant::now() + retry;
        while Instant::now() < until {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        retry = (retry * 2).min(RETRY_MAX);
    }
}
