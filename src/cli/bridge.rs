//! `stereoflight bridge`: a vehicle's MAVLink offered to pages as a read-only WebSocket, and
//! with `--serve` the app beside it (module [`crate::bridge`]). Runs until Ctrl-C, saying on
//! stderr where pages connect, the link's state as it changes and the pages coming and going.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use clap::Args;

use crate::bridge::{Bridge, BridgeConfig, MAX_CLIENTS_DEFAULT, OriginPolicy, WEBSOCKET_PATH};
use crate::live::LiveAddress;

use super::CliError;

#[derive(Debug, Args)]
pub struct BridgeArgs {
    /// Where the MAVLink comes from: udpin:HOST:PORT, udpout:HOST:PORT, tcp:HOST:PORT,
    /// tcpin:HOST:PORT or serial:DEVICE:BAUD
    pub source: String,
    /// Where pages connect (ws://ADDRESS/mavlink); another machine's pages need 0.0.0.0:PORT
    #[arg(long, default_value = "127.0.0.1:8765")]
    pub listen: String,
    /// Serve the app's files from this folder too [default folder: web]
    #[arg(long, num_args = 0..=1, default_missing_value = "web", value_name = "DIR")]
    pub serve: Option<PathBuf>,
    /// Let pages of this origin in too (scheme://host or scheme://host:port); pages of this
    /// machine always may
    #[arg(long, value_name = "ORIGIN")]
    pub allow_origin: Vec<String>,
    /// Pages connected at once
    #[arg(long, default_value_t = MAX_CLIENTS_DEFAULT)]
    pub max_clients: usize,
    /// Stop after this many seconds [default: at Ctrl-C]
    #[arg(long, value_parser = super::parse_finite)]
    pub duration: Option<f64>,
}

pub(super) fn run(args: &BridgeArgs) -> Result<String, CliError> {
    let source: LiveAddress = args
        .source
        .parse()
        .map_err(|e: crate::live::AddressError| CliError::Usage(e.to_string()))?;
    if matches!(source, LiveAddress::WebSocket(_)) {
        return Err(CliError::Usage(format!(
            "bridge source '{source}': a bridge reads a vehicle's link (udpin:, udpout:, tcp:, tcpin:, serial:), not another WebSocket"
        )));
    }
    let listen: SocketAddr = args.listen.parse().map_err(|_| {
        CliError::Usage(format!(
            "--listen '{}' is not an address and port (e.g. 127.0.0.1:8765)",
            crate::quoted::quoted(&args.listen)
        ))
    })?;
    if args.max_clients == 0 || args.max_clients > 1000 {
        return Err(CliError::Usage(format!(
            "--max-clients {} is out of range (1–1000)",
            args.max_clients
        )));
    }
    for origin in &args.allow_origin {
        if !(origin.starts_with("http://") || origin.starts_with("https://")) {
            return Err(CliError::Usage(format!(
                "--allow-origin '{}' is not an origin (scheme://host[:port], e.g. https://docs.example.org)",
                crate::quoted::quoted(origin)
            )));
        }
    }
    if let Some(d) = args.duration
        && d <= 0.0
    {
        return Err(CliError::Usage(format!(
            "--duration {} must be more than 0 seconds",
            crate::number_text::Shown(d)
        )));
    }
    let bridge = Bridge::start(BridgeConfig {
        source: source.clone(),
        listen,
        serve: args.serve.clone(),
        origins: OriginPolicy {
            also: args.allow_origin.clone(),
        },
        max_clients: args.max_clients,
    })
    .map_err(|e| CliError::Usage(e.to_string()))?;
    let address = bridge.address();
    let websocket = format!("ws://{address}{WEBSOCKET_PATH}");
    eprintln!(
        "bridge: {source} → {websocket} (read-only: nothing a page sends reaches the vehicle)"
    );
    if !address.ip().is_loopback() {
        eprintln!(
            "note: listening on {address}, beyond this machine: pages of other origins still need --allow-origin"
        );
    }
    if args.serve.is_some() {
        eprintln!("the app: http://{address}/?live={websocket}");
    }
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        let _ = ctrlc::set_handler(move || stop.store(true, Ordering::Relaxed));
    }
    let start = Instant::now();
    let mut clients = 0;
    while !stop.load(Ordering::Relaxed)
        && args
            .duration
            .is_none_or(|d| start.elapsed().as_secs_f64() < d)
    {
        std::thread::sleep(Duration::from_millis(100));
        for state in bridge.link_states() {
            match state {
                crate::live::LinkState::Connecting => eprintln!("{source}: connecting"),
                crate::live::LinkState::Open => eprintln!("{source}: open"),
                crate::live::LinkState::Closed { reason } => {
                    eprintln!("{source}: closed: {reason}")
                }
            }
        }
        let stats = bridge.stats();
        if stats.clients != clients {
            clients = stats.clients;
            eprintln!("pages connected: {clients}");
        }
    }
    let stats = bridge.stats();
    drop(bridge);
    serde_json::to_string(&serde_json::json!({"event": "bridge-summary", "stats": stats}))
        .map_err(|e| CliError::Failure(format!("cannot write JSON: {e}")))
}
