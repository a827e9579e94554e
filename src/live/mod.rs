//! A vehicle watched while it flies: MAVLink telemetry decoded (`decoder`, over the MAVLink
//! project's `mavlink` crate), the followed vehicle's attitude made into the time series a log
//! is and its charts followed as it arrives (`stream`), the link's state in words (`health`),
//! where a stream comes from (`address`), and natively the transports that read it (`link`:
//! UDP, TCP, serial, WebSocket). In the browser the bytes come from a WebSocket the page opens
//! and are fed to the same [`LiveStream`]. docs/live.md

#![warn(missing_docs)]

pub mod address;
pub mod decoder;
pub mod health;
#[cfg(not(target_arch = "wasm32"))]
pub mod link;
pub mod stream;

pub use address::{AddressError, LiveAddress};
pub use decoder::{LinkCounts, MavlinkDecoder, Received, Telemetry};
pub use health::{LinkHealth, LinkState, LiveStatus};
pub use stream::{LiveConfig, LiveStream, StreamCounts, Vehicle};
