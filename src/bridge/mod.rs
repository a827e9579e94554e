//! `stereoflight bridge`: a vehicle's MAVLink offered to pages, read-only. It reads a live
//! source (UDP, TCP, serial: the transports of [`crate::live::link`]) and sends every byte to
//! each page connected to its WebSocket (`ws://HOST:PORT/mavlink`, binary messages). Nothing a
//! page sends goes anywhere: the bridge reads a page's messages only to count and drop them,
//! and holds no way to write to the link (its reader writes nothing but, on `udpout:`, its own
//! ground-station heartbeat). It listens on 127.0.0.1
//! unless told otherwise, lets through only the pages of the origins its
//! [`OriginPolicy`](crate::bridge::origin::OriginPolicy)
//! allows, takes at most `max_clients` pages at once, and with `--serve` serves the app's
//! files too, so one command takes a vehicle to a browser.

pub mod origin;

use std::io::{Cursor, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use serde::Serialize;
use static_files as http;
use tungstenite::handshake::server::{ErrorResponse, Request, Response};

use crate::live::LinkState;
use crate::live::LiveAddress;
use crate::live::link::{LinkEvent, LinkReader};
pub use origin::OriginPolicy;

/// The WebSocket's path.
pub const WEBSOCKET_PATH: &str = "/mavlink";

/// Pages at once unless set.
pub const MAX_CLIENTS_DEFAULT: usize = 8;

/// Chunks queued for one page: a page that falls this far behind loses chunks (counted)
/// rather than hold up the others or grow the queue.
const CLIENT_QUEUE: usize = 512;

/// The most bytes sent to a page in one WebSocket message.
const BATCH_BYTES: usize = 64 << 10;

/// The largest message a page may send (it is dropped all the same).
const MAX_PAGE_MESSAGE: usize = 64 << 10;

/// How the bridge runs.
#[derive(Debug, Clone)]
pub struct BridgeConfig {
    /// Where the MAVLink comes from.
    pub source: LiveAddress,
    /// Where pages connect (127.0.0.1:8765 unless told).
    pub listen: SocketAddr,
    /// The app's files to serve, if any.
    pub serve: Option<PathBuf>,
    /// The pages let in.
    pub origins: OriginPolicy,
    /// Pages at once.
    pub max_clients: usize,
}

/// What the bridge has done, counted as it runs.
#[derive(Debug, Default)]
struct Counters {
    bytes_in: AtomicU64,
    clients: AtomicUsize,
    pages_served: AtomicU64,
    refused_origin: AtomicU64,
    refused_full: AtomicU64,
    page_messages_dropped: AtomicU64,
    chunks_dropped_slow: AtomicU64,
}

/// The counters at one moment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct BridgeStats {
    /// Bytes read from the vehicle's link.
    pub bytes_in: u64,
    /// Pages connected now.
    pub clients: usize,
    /// Pages that have connected in all.
    pub pages_served: u64,
    /// Handshakes refused for their origin.
    pub refused_origin: u64,
    /// Handshakes refused because `max_clients` pages were connected.
    pub refused_full: u64,
    /// Messages pages sent, dropped unread (nothing a page sends reaches the vehicle).
    pub page_messages_dropped: u64,
    /// Chunks a page was too slow to take.
    pub chunks_dropped_slow: u64,
}

/// Why the bridge could not start.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    /// The listening address is taken or not this machine's.
    #[error("cannot listen on {address}: {source}")]
    Listen {
        /// Where.
        address: SocketAddr,
        /// The system's word.
        source: std::io::Error,
    },
    /// The folder to serve is not there.
    #[error(
        "--serve '{0}': no such folder (the app's files are web/ once built: cargo xtask build-web)"
    )]
    NoFolder(String),
}

type Clients = Arc<Mutex<Vec<SyncSender<Arc<[u8]>>>>>;

/// A running bridge; dropping it stops it.
pub struct Bridge {
    address: SocketAddr,
    counters: Arc<Counters>,
    link: Receiver<LinkState>,
    stop: Arc<AtomicBool>,
}

impl Bridge {
    /// Binds and starts: the link's reader, the hub that hands its bytes to every page, and the
    /// listener.
    pub fn start(config: BridgeConfig) -> Result<Self, BridgeError> {
        if let Some(folder) = &config.serve
            && !folder.is_dir()
        {
            return Err(BridgeError::NoFolder(folder.display().to_string()));
        }
        let listener = TcpListener::bind(config.listen).map_err(|source| BridgeError::Listen {
            address: config.listen,
            source,
        })?;
        let address = listener
            .local_addr()
            .map_err(|source| BridgeError::Listen {
                address: config.listen,
                source,
            })?;
        listener
            .set_nonblocking(true)
            .map_err(|source| BridgeError::Listen { address, source })?;
        let counters = Arc::new(Counters::default());
        let stop = Arc::new(AtomicBool::new(false));
        let clients: Clients = Arc::default();
        let (link_send, link) = std::sync::mpsc::sync_channel(64);
        {
            let (counters, stop, clients) = (counters.clone(), stop.clone(), clients.clone());
            let source = config.source.clone();
            std::thread::spawn(move || hub(source, &clients, &counters, &stop, &link_send));
        }
        {
            let (counters, stop) = (counters.clone(), stop.clone());
            std::thread::spawn(move || listen(&listener, &config, &clients, &counters, &stop));
        }
        Ok(Self {
            address,
            counters,
            link,
            stop,
        })
    }

    /// Where pages connect.
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// The link's state changes since the last call.
    pub fn link_states(&self) -> Vec<LinkState> {
        self.link.try_iter().collect()
    }

    /// The counters now.
    pub fn stats(&self) -> BridgeStats {
        let c = &self.counters;
        BridgeStats {
            bytes_in: c.bytes_in.load(Ordering::Relaxed),
            clients: c.clients.load(Ordering::Relaxed),
            pages_served: c.pages_served.load(Ordering::Relaxed),
            refused_origin: c.refused_origin.load(Ordering::Relaxed),
            refused_full: c.refused_full.load(Ordering::Relaxed),
            page_messages_dropped: c.page_messages_dropped.load(Ordering::Relaxed),
            chunks_dropped_slow: c.chunks_dropped_slow.load(Ordering::Relaxed),
        }
    }
}

impl Drop for Bridge {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

/// Reads the link and hands each chunk to every page's queue.
fn hub(
    source: LiveAddress,
    clients: &Clients,
    counters: &Counters,
    stop: &AtomicBool,
    link_states: &SyncSender<LinkState>,
) {
    let reader = LinkReader::spawn(source);
    while !stop.load(Ordering::Relaxed) {
        match reader.next(Duration::from_millis(100)) {
            Some(LinkEvent::Bytes(bytes)) => {
                counters
                    .bytes_in
                    .fetch_add(bytes.len() as u64, Ordering::Relaxed);
                let chunk: Arc<[u8]> = bytes.into();
                let mut list = clients.lock().unwrap_or_else(|p| p.into_inner());
                list.retain(|client| match client.try_send(chunk.clone()) {
                    Ok(()) => true,
                    Err(TrySendError::Full(_)) => {
                        counters.chunks_dropped_slow.fetch_add(1, Ordering::Relaxed);
                        true
                    }
                    Err(TrySendError::Disconnected(_)) => false,
                });
            }
            Some(LinkEvent::State(state)) => {
                let _ = link_states.try_send(state);
            }
            Some(LinkEvent::Ignored(_)) | None => {}
        }
    }
}

fn listen(
    listener: &TcpListener,
    config: &BridgeConfig,
    clients: &Clients,
    counters: &Arc<Counters>,
    stop: &Arc<AtomicBool>,
) {
    while !stop.load(Ordering::Relaxed) {
        match listener.accept() {
            Ok((stream, _)) => {
                let (config, clients, counters, stop) = (
                    config.clone(),
                    clients.clone(),
                    counters.clone(),
                    stop.clone(),
                );
                std::thread::spawn(move || connection(stream, &config, &clients, &counters, &stop));
            }
            Err(_) => std::thread::sleep(Duration::from_millis(20)),
        }
    }
}

/// The head bytes already read, then the stream: the WebSocket handshake reads the request
/// from the start.
struct Replayed {
    head: Cursor<Vec<u8>>,
    stream: TcpStream,
}

impl Read for Replayed {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.head.read(buf)?;
        if n > 0 {
            return Ok(n);
        }
        self.stream.read(buf)
    }
}

impl Write for Replayed {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.stream.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.stream.flush()
    }
}

fn connection(
    mut stream: TcpStream,
    config: &BridgeConfig,
    clients: &Clients,
    counters: &Counters,
    stop: &AtomicBool,
) {
    let _ = stream.set_nonblocking(false);
    let Some(head) = http::read_head(&mut stream) else {
        return;
    };
    if !head.upgrade {
        match config.serve.as_deref() {
            Some(root) => http::serve_file(&mut stream, &head, root),
            None => http::respond(
                &mut stream,
                "404 Not Found",
                "text/plain",
                b"this bridge serves only its WebSocket (/mavlink); start it with --serve to serve the app",
                head.method == "HEAD",
            ),
        }
        return;
    }
    if head.path != WEBSOCKET_PATH {
        http::respond(
            &mut stream,
            "404 Not Found",
            "text/plain",
            b"the WebSocket is /mavlink",
            false,
        );
        return;
    }
    // A place among the pages, or a refusal before the handshake.
    let taken = counters
        .clients
        .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| {
            (n < config.max_clients).then_some(n + 1)
        })
        .is_ok();
    if !taken {
        counters.refused_full.fetch_add(1, Ordering::Relaxed);
        let body = format!(
            "this bridge takes {} pages at once (--max-clients)",
            config.max_clients
        );
        http::respond(
            &mut stream,
            "503 Service Unavailable",
            "text/plain",
            body.as_bytes(),
            false,
        );
        return;
    }
    serve_page(stream, head.bytes, config, clients, counters, stop);
    counters.clients.fetch_sub(1, Ordering::SeqCst);
}

/// One page: the handshake (its origin checked), then every chunk of the link sent to it, and
/// whatever it sends read and dropped.
fn serve_page(
    stream: TcpStream,
    head: Vec<u8>,
    config: &BridgeConfig,
    clients: &Clients,
    counters: &Counters,
    stop: &AtomicBool,
) {
    let refused = AtomicBool::new(false);
    let check = |request: &Request, response: Response| -> Result<Response, ErrorResponse> {
        let origin = request
            .headers()
            .get("origin")
            .and_then(|o| o.to_str().ok());
        if config.origins.allows(origin) {
            Ok(response)
        } else {
            refused.store(true, Ordering::Relaxed);
            let mut refusal = ErrorResponse::new(Some(format!(
                "origin '{}' may not read this bridge (pages of this machine may; others with --allow-origin)",
                crate::quoted::quoted(origin.unwrap_or(""))
            )));
            *refusal.status_mut() = tungstenite::http::StatusCode::FORBIDDEN;
            Err(refusal)
        }
    };
    let socket_config = tungstenite::protocol::WebSocketConfig::default()
        .max_message_size(Some(MAX_PAGE_MESSAGE))
        .max_frame_size(Some(MAX_PAGE_MESSAGE));
    let replayed = Replayed {
        head: Cursor::new(head),
        stream,
    };
    let accepted = tungstenite::accept_hdr_with_config(replayed, check, Some(socket_config));
    let mut socket = match accepted {
        Ok(socket) => socket,
        Err(_) => {
            if refused.load(Ordering::Relaxed) {
                counters.refused_origin.fetch_add(1, Ordering::Relaxed);
            }
            return;
        }
    };
    counters.pages_served.fetch_add(1, Ordering::Relaxed);
    let _ = socket
        .get_mut()
        .stream
        .set_read_timeout(Some(Duration::from_millis(20)));
    let (send, chunks) = std::sync::mpsc::sync_channel::<Arc<[u8]>>(CLIENT_QUEUE);
    clients.lock().unwrap_or_else(|p| p.into_inner()).push(send);
    let mut batch = Vec::new();
    loop {
        if stop.load(Ordering::Relaxed) {
            let _ = socket.close(None);
            let _ = socket.flush();
            return;
        }
        batch.clear();
        match chunks.recv_timeout(Duration::from_millis(20)) {
            Ok(chunk) => {
                batch.extend_from_slice(&chunk);
                while batch.len() < BATCH_BYTES {
                    match chunks.try_recv() {
                        Ok(more) => batch.extend_from_slice(&more),
                        Err(_) => break,
                    }
                }
                if socket
                    .send(tungstenite::Message::Binary(batch.clone().into()))
                    .is_err()
                {
                    return;
                }
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => return,
        }
        match socket.read() {
            Ok(tungstenite::Message::Close(_)) => {
                let _ = socket.flush();
                return;
            }
            // Pings are answered by tungstenite itself; anything else a page sends is
            // dropped here, unread: the bridge has no way to the vehicle.
            Ok(tungstenite::Message::Ping(_) | tungstenite::Message::Pong(_)) => {}
            Ok(_) => {
                counters
                    .page_messages_dropped
                    .fetch_add(1, Ordering::Relaxed);
            }
            Err(tungstenite::Error::Io(e))
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) => {}
            Err(_) => return,
        }
    }
}
