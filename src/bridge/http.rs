//! The bridge's HTTP side: a request's head read with a bound on its size and time, and the
//! app's files served (GET and HEAD only, nothing outside the folder). The WebSocket itself is
//! `tungstenite`'s.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The largest request head read: a browser's is under 2 kB.
pub const MAX_HEAD: usize = 16 << 10;

/// How long a client may take to send its request head.
pub const HEAD_TIME: Duration = Duration::from_secs(5);

/// A request's head as parsed, with the bytes read (the WebSocket handshake reads them again).
pub struct Head {
    /// The method.
    pub method: String,
    /// The path, without its query.
    pub path: String,
    /// Whether it asks for a WebSocket.
    pub upgrade: bool,
    /// The bytes of the head, as read.
    pub bytes: Vec<u8>,
}

/// Reads the head of a request (up to the empty line); `None` for one too large, too slow or
/// not HTTP.
pub fn read_head(stream: &mut TcpStream) -> Option<Head> {
    let start = Instant::now();
    stream
        .set_read_timeout(Some(Duration::from_millis(200)))
        .ok()?;
    let mut bytes = Vec::new();
    let mut buf = [0u8; 2048];
    loop {
        if start.elapsed() > HEAD_TIME || bytes.len() > MAX_HEAD {
            return None;
        }
        match stream.read(&mut buf) {
            Ok(0) => return None,
            Ok(n) => bytes.extend_from_slice(&buf[..n]),
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) =>
            {
                continue;
            }
            Err(_) => return None,
        }
        let mut headers = [httparse::EMPTY_HEADER; 64];
        let mut request = httparse::Request::new(&mut headers);
        match request.parse(&bytes) {
            Ok(httparse::Status::Complete(_)) => {
                let header = |name: &str| {
                    request
                        .headers
                        .iter()
                        .find(|h| h.name.eq_ignore_ascii_case(name))
                        .map(|h| String::from_utf8_lossy(h.value).to_ascii_lowercase())
                };
                let upgrade = header("upgrade").is_some_and(|u| u.contains("websocket"));
                let target = request.path.unwrap_or("/");
                return Some(Head {
                    method: request.method.unwrap_or("").to_string(),
                    path: target.split(['?', '#']).next().unwrap_or("/").to_string(),
                    upgrade,
                    bytes,
                });
            }
            Ok(httparse::Status::Partial) => continue,
            Err(_) => return None,
        }
    }
}

/// Writes a whole response and closes.
pub fn respond(stream: &mut TcpStream, status: &str, kind: &str, body: &[u8], head_only: bool) {
    let header = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = stream.write_all(header.as_bytes());
    if !head_only {
        let _ = stream.write_all(body);
    }
    let _ = stream.flush();
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        "ttf" => "font/ttf",
        "ulg" | "csv" => "application/octet-stream",
        "txt" | "md" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// The file a request path names under `root`: `None` outside it (`..`, a backslash, a
/// percent-escape other than a space) or missing; a folder gives its `index.html`.
pub fn resolve(root: &Path, path: &str) -> Option<PathBuf> {
    let decoded = path.replace("%20", " ");
    if decoded.contains('%')
        || decoded
            .split('/')
            .any(|part| part == ".." || part.contains('\\'))
    {
        return None;
    }
    let mut file = root.join(decoded.trim_start_matches('/'));
    if file.is_dir() {
        file = file.join("index.html");
    }
    file.is_file().then_some(file)
}

/// Answers a plain request for a file under `root` (or 404, 405).
pub fn serve_file(stream: &mut TcpStream, head: &Head, root: Option<&Path>) {
    let head_only = head.method == "HEAD";
    if head.method != "GET" && !head_only {
        respond(
            stream,
            "405 Method Not Allowed",
            "text/plain",
            b"GET only",
            false,
        );
        return;
    }
    let Some(root) = root else {
        respond(
            stream,
            "404 Not Found",
            "text/plain",
            b"this bridge serves only its WebSocket (/mavlink); start it with --serve to serve the app",
            head_only,
        );
        return;
    };
    match resolve(root, &head.path) {
        Some(file) => match std::fs::read(&file) {
            Ok(bytes) => respond(stream, "200 OK", content_type(&file), &bytes, head_only),
            Err(_) => respond(
                stream,
                "500 Internal Server Error",
                "text/plain",
                b"cannot read",
                head_only,
            ),
        },
        None => respond(
            stream,
            "404 Not Found",
            "text/plain",
            b"not found",
            head_only,
        ),
    }
}
