//! A folder's files over HTTP/1.1, one request a connection (`Connection: close`): a request's
//! head read with a bound on its size and time, GET and HEAD only, nothing outside the folder.
//! `stereoflight bridge --serve` serves the app with it beside its WebSocket (which reads a
//! [`Head`] first to route the request), and `cargo xtask serve` and the browser tests serve
//! `web/` with it.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The largest request head read: the longest URL Chromium sends (2 MiB) and its headers. A
/// page's options ride in its query, which the app reads and bounds itself; the server only
/// looks at the path.
pub const MAX_HEAD: usize = (2 << 20) + (16 << 10);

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
    let mut buf = vec![0u8; 64 << 10];
    loop {
        if start.elapsed() > HEAD_TIME || bytes.len() > MAX_HEAD {
            return None;
        }
        match stream.read(&mut buf) {
            Ok(0) => return None,
            Ok(n) => {
                bytes.extend_from_slice(&buf[..n]);
                // Parsed once the head's empty line has come, not after every read: a long
                // head is read in linear time.
                let from = bytes.len().saturating_sub(n + 3);
                if !bytes[from..].windows(4).any(|w| w == b"\r\n\r\n") {
                    continue;
                }
            }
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
pub fn serve_file(stream: &mut TcpStream, head: &Head, root: &Path) {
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

/// One connection: its request read and answered with a file under `root`; a head too large,
/// too slow or not HTTP is dropped.
pub fn answer(mut stream: TcpStream, root: &Path) {
    if let Some(head) = read_head(&mut stream) {
        serve_file(&mut stream, &head, root);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_path_resolves_inside_its_folder_only() {
        let root = std::env::temp_dir().join(format!("static-files-{}", std::process::id()));
        std::fs::create_dir_all(root.join("pkg")).unwrap();
        std::fs::write(root.join("index.html"), "<p>").unwrap();
        std::fs::write(root.join("pkg/a b.wasm"), [0u8]).unwrap();
        assert_eq!(resolve(&root, "/"), Some(root.join("index.html")));
        assert_eq!(
            resolve(&root, "/pkg/a%20b.wasm"),
            Some(root.join("pkg/a b.wasm"))
        );
        for outside in [
            "/../etc/passwd",
            "/pkg/../../x",
            "/%2e%2e/x",
            "/..%5cx",
            "/a\\b",
            "/nothing",
        ] {
            assert_eq!(resolve(&root, outside), None, "{outside}");
        }
        assert_eq!(content_type(&root.join("pkg/a b.wasm")), "application/wasm");
        assert_eq!(
            content_type(Path::new("x.mjs")),
            "text/javascript; charset=utf-8"
        );
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_request_is_answered_and_a_bad_one_dropped() {
        use std::io::{Read, Write};
        let root = std::env::temp_dir().join(format!("static-files-serve-{}", std::process::id()));
        std::fs::create_dir_all(&root).unwrap();
        std::fs::write(root.join("index.html"), "<p>hello").unwrap();
        let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        let address = listener.local_addr().unwrap();
        let served = root.clone();
        let server = std::thread::spawn(move || {
            for stream in listener.incoming().take(4).flatten() {
                answer(stream, &served);
            }
        });
        let ask = |request: &[u8]| {
            let mut client = TcpStream::connect(address).unwrap();
            client.write_all(request).unwrap();
            let mut reply = String::new();
            client.read_to_string(&mut reply).unwrap();
            reply
        };
        let ok = ask(b"GET /index.html?x=1 HTTP/1.1\r\nHost: a\r\n\r\n");
        assert!(
            ok.starts_with("HTTP/1.1 200 OK") && ok.ends_with("<p>hello"),
            "{ok}"
        );
        // A page's long query (the app's bad-option checks send 42 kB of it) is served too.
        let long = format!(
            "GET /?view={} HTTP/1.1\r\nHost: a\r\n\r\n",
            "x".repeat(100_000)
        );
        assert!(ask(long.as_bytes()).ends_with("<p>hello"));
        assert!(ok.contains("Content-Type: text/html"), "{ok}");
        let post = ask(b"POST / HTTP/1.1\r\nHost: a\r\n\r\n");
        assert!(post.starts_with("HTTP/1.1 405"), "{post}");
        assert_eq!(ask(b"\x16\x03\x01 not http\r\n\r\n"), "");
        server.join().unwrap();
        std::fs::remove_dir_all(&root).unwrap();
    }
}
