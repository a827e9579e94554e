//! `stereoflight live` and `stereoflight bridge` against a real MAVLink peer: pymavlink (PyPI,
//! in a virtual environment under target/tools, made on first use) as the vehicle, streaming
//! fixture flights over UDP and TCP (tests/mavlink/vehicle.py), directly and through the bridge. What the live command follows must be what the log
//! reader reads from the same flight: the same chart sequence, switch times within one sample,
//! and the attitudes to the last bit (float32 on the wire, exactly representable in f64).

mod support;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use serde_json::Value;
use support::{TempDir, succeeded, switch_charts};

/// The pymavlink the tests use.
const PYMAVLINK: &str = "pymavlink==2.4.50";

/// A Python with pymavlink: the one in target/tools/pymavlink, made (once) if missing.
fn python() -> &'static Path {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON.get_or_init(|| {
        let target = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .parent()
            .expect("the target folder")
            .to_path_buf();
        let venv = target.join("tools/pymavlink");
        let python = venv.join("bin/python");
        let has_it = |python: &Path| {
            Command::new(python)
                .args(["-c", "import pymavlink"])
                .output()
                .is_ok_and(|o| o.status.success())
        };
        if !has_it(&python) {
            let made = Command::new("python3")
                .args(["-m", "venv", "--clear"])
                .arg(&venv)
                .status()
                .is_ok_and(|s| s.success());
            assert!(
                made,
                "these tests need python3 with venv (Debian: apt-get install python3-venv)"
            );
            let installed = Command::new(venv.join("bin/pip"))
                .args([
                    "install",
                    "--quiet",
                    "--disable-pip-version-check",
                    PYMAVLINK,
                ])
                .status()
                .is_ok_and(|s| s.success());
            assert!(installed, "pip could not install {PYMAVLINK}");
        }
        python
    })
}

fn vehicle_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/mavlink/vehicle.py")
}

fn free_port(udp: bool) -> u16 {
    if udp {
        std::net::UdpSocket::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port()
    } else {
        std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port()
    }
}

/// The `stereoflight live` source and the vehicle's `--to` of one link on a free port: UDP
/// (the receiver listens) or TCP (the vehicle listens, as a SITL does).
fn link_pair(udp: bool) -> (String, String) {
    let port = free_port(udp);
    if udp {
        (
            format!("udpin:127.0.0.1:{port}"),
            format!("udpout:127.0.0.1:{port}"),
        )
    } else {
        (
            format!("tcp:127.0.0.1:{port}"),
            format!("tcpin:127.0.0.1:{port}"),
        )
    }
}

/// A running `stereoflight live`, its stderr read on a thread (so it can be waited on).
struct Live {
    child: Child,
    stderr: std::sync::mpsc::Receiver<String>,
    seen: Vec<String>,
}

impl Live {
    fn start(args: &[&str]) -> Self {
        let mut child = Command::new(env!("CARGO_BIN_EXE_stereoflight"))
            .arg("live")
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let stderr = child.stderr.take().unwrap();
        let (send, lines) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                if send.send(line).is_err() {
                    return;
                }
            }
        });
        Self {
            child,
            stderr: lines,
            seen: Vec::new(),
        }
    }

    /// Waits for a stderr line containing `what` (at most 20 s).
    fn wait_for(&mut self, what: &str) {
        let until = Instant::now() + Duration::from_secs(20);
        while Instant::now() < until {
            if let Ok(line) = self.stderr.recv_timeout(Duration::from_millis(100)) {
                let found = line.contains(what);
                self.seen.push(line);
                if found {
                    return;
                }
            }
        }
        panic!("no '{what}' from stereoflight live: {:?}", self.seen);
    }

    /// Waits for the end (at most 90 s), returning stdout's lines and every stderr line.
    fn finish(mut self) -> (Vec<String>, Vec<String>) {
        let until = Instant::now() + Duration::from_secs(90);
        loop {
            match self.child.try_wait().unwrap() {
                Some(status) => {
                    let mut out = String::new();
                    use std::io::Read;
                    self.child
                        .stdout
                        .take()
                        .unwrap()
                        .read_to_string(&mut out)
                        .unwrap();
                    self.seen.extend(self.stderr.try_iter());
                    assert!(
                        status.success(),
                        "live ended with {status}: {:?}",
                        self.seen
                    );
                    return (out.lines().map(str::to_string).collect(), self.seen);
                }
                None if Instant::now() > until => {
                    self.child.kill().ok();
                    panic!("stereoflight live did not end: {:?}", self.seen);
                }
                None => std::thread::sleep(Duration::from_millis(50)),
            }
        }
    }
}

fn vehicle(args: &[&str]) -> Output {
    let out = Command::new(python())
        .arg(vehicle_script())
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "vehicle.py {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The summary line (the last JSON document on stdout) and the switch lines before it.
fn summary_and_switch_lines(lines: &[String]) -> (Value, Vec<Value>) {
    let start = lines.iter().position(|l| l == "{").expect("a summary");
    let summary: Value = serde_json::from_str(&lines[start..].join("\n")).unwrap();
    let switches = lines[..start]
        .iter()
        .map(|l| serde_json::from_str::<Value>(l).unwrap())
        .collect();
    (summary, switches)
}

/// `stereoflight log FILE --out samples.json`: the head printed and the per-sample document.
fn log_of(file: &Path, dir: &TempDir, name: &str) -> (Value, Value) {
    let out = dir.join(name);
    let printed = succeeded(&[
        "log",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let head: Value = serde_json::from_slice(&printed.stdout).unwrap();
    let samples: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    (head, samples)
}

/// Streams `fixture` from pymavlink over `transport` ("udp" or "tcp") into `stereoflight live`
/// and compares what it followed with `stereoflight log` of the same flight.
fn stream_and_compare(fixture: &str, transport: &str, speed: &str) {
    let dir = TempDir::new(&format!(
        "live-peer-{transport}-{}",
        fixture.replace('/', "-")
    ));
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join(fixture);
    let (reference, samples) = log_of(&fixture, &dir, "fixture.json");
    let recorded = dir.join("live.csv");
    let sent = dir.join("sent.csv");
    let (live_source, vehicle_to) = link_pair(transport == "udp");
    python();
    let mut live = Live::start(&[
        &live_source,
        "--until-silent",
        "2",
        "--out",
        recorded.to_str().unwrap(),
    ]);
    if transport == "udp" {
        live.wait_for("waiting for data");
    }
    let fixture_samples = dir.join("fixture.json");
    vehicle(&[
        "--samples",
        fixture_samples.to_str().unwrap(),
        "--to",
        &vehicle_to,
        "--speed",
        speed,
        "--sent",
        sent.to_str().unwrap(),
    ]);
    let (stdout, stderr) = live.finish();
    let (summary, switch_lines) = summary_and_switch_lines(&stdout);
    assert!(
        stderr.iter().any(|l| l.contains(": live at")),
        "the state was shown: {stderr:?}"
    );

    // Everything arrived, and nothing was lost or refused.
    let n = samples["samples"].as_array().unwrap().len() as u64;
    assert_eq!(summary["counts"]["samples"], n, "{}", summary["counts"]);
    assert_eq!(summary["counts"]["link"]["bytes_outside_frames"], 0);
    assert_eq!(summary["counts"]["link"]["lost_frames"], 0);
    assert_eq!(summary["vehicles"][0]["vehicle_type"], 1);
    assert_eq!(
        summary["source"]["attitude_from"]
            .as_str()
            .unwrap()
            .split(' ')
            .next(),
        Some("ATTITUDE_QUATERNION")
    );

    // The same chart sequence as the log reader's, at the same samples (the wire's times are
    // whole milliseconds: within one sample).
    let expected = &reference["switches"];
    assert_eq!(switch_charts(&summary["switches"]), switch_charts(expected));
    let interval = 1.0 / reference["summary"]["sample_rate_hz"].as_f64().unwrap();
    for (got, want) in summary["switches"]
        .as_array()
        .unwrap()
        .iter()
        .zip(expected.as_array().unwrap())
    {
        let (a, b) = (got["t"].as_f64().unwrap(), want["t"].as_f64().unwrap());
        assert!(
            (a - b).abs() <= interval,
            "switch at {a} s, the log's at {b} s"
        );
    }
    // The lines printed as it flew are the summary's switches.
    assert_eq!(
        switch_lines.len() as u64,
        summary["switch_count"].as_u64().unwrap()
    );
    for (line, s) in switch_lines
        .iter()
        .zip(summary["switches"].as_array().unwrap())
    {
        assert_eq!(line["event"], "switch");
        assert_eq!((&line["t"], &line["to"]), (&s["t"], &s["to"]));
    }

    // To the bit: the recording holds exactly the float32 values that went out (normalised
    // as the log reader normalises), at the times they were sent.
    let (sent_head, sent_samples) = log_of(&sent, &dir, "sent.json");
    assert_eq!(sent_head["switches"], summary["switches"]);
    let text = std::fs::read_to_string(&recorded).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let sent_rows = sent_samples["samples"].as_array().unwrap();
    assert_eq!(rows.len(), sent_rows.len());
    for (row, s) in rows.iter().zip(sent_rows) {
        let q: Vec<f64> = s["quaternion"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_f64().unwrap())
            .collect();
        assert_eq!(row[0].to_bits(), s["t"].as_f64().unwrap().to_bits());
        for k in 0..4 {
            assert_eq!(
                row[1 + k].to_bits(),
                q[k].to_bits(),
                "t = {}: {row:?} vs {q:?}",
                row[0]
            );
        }
    }
    // And the recording is a log like any other.
    let (recorded_head, _) = log_of(&recorded, &dir, "recorded.json");
    assert_eq!(recorded_head["switches"], summary["switches"]);
}

#[test]
fn the_jsbsim_f16_loop_streamed_over_udp_gives_the_log_readers_charts_and_attitudes() {
    stream_and_compare("tests/logs/jsbsim/f16-loop.csv", "udp", "8");
}

#[test]
fn a_250_hz_loop_streamed_over_tcp_gives_the_log_readers_charts_and_attitudes() {
    stream_and_compare("tests/logs/ulog/loop-250hz.ulg", "tcp", "4");
}

/// Samples of a hover as PX4 reports a tailsitter (multicopter frame): level, heading 40°,
/// wobbling a degree, 4 s at 250 Hz.
fn hover_samples(path: &Path) {
    let samples: Vec<Value> = (0..1000)
        .map(|i| {
            let t = f64::from(i) / 250.0;
            let wobble = (1.0f64).to_radians() * (t * 3.0).sin();
            let e = stereoflight::attitude::Euler::new(40f64.to_radians(), wobble, 0.5 * wobble);
            let q = stereoflight::attitude::Quaternion::from_euler(&e);
            serde_json::json!({"t": t, "quaternion": [q.w, q.x, q.y, q.z], "rates": [0.0, 0.0, 0.0]})
        })
        .collect();
    std::fs::write(path, serde_json::json!({ "samples": samples }).to_string()).unwrap();
}

#[test]
fn a_tailsitters_stream_is_shown_in_its_fixed_wing_frame_in_the_zenith_chart() {
    let dir = TempDir::new("live-peer-tailsitter");
    let samples = dir.join("hover.json");
    hover_samples(&samples);
    for offset in ["0,0,0,0", "0.7071068,0,0.7071068,0"] {
        let port = free_port(true);
        let mut live = Live::start(&[&format!("udpin:127.0.0.1:{port}"), "--until-silent", "1.5"]);
        live.wait_for("waiting for data");
        vehicle(&[
            "--samples",
            samples.to_str().unwrap(),
            "--to",
            &format!("udpout:127.0.0.1:{port}"),
            "--speed",
            "4",
            "--type",
            "20",
            "--offset",
            offset,
        ]);
        let (stdout, _) = live.finish();
        let (summary, switches) = summary_and_switch_lines(&stdout);
        assert_eq!(summary["frame"], "tailsitter", "offset {offset}");
        assert!(switches.is_empty(), "{switches:?}");
        let s = &summary["summary"];
        assert_eq!(s["samples"], 1000);
        // The whole hover beyond ±Θ: nose up, near 90°.
        assert!(s["time_beyond_threshold_s"].as_f64().unwrap() > 3.9, "{s}");
        assert!(
            s["worst_euler"]["theta_deg"].as_f64().unwrap() > 88.9,
            "{s}"
        );
        assert!(
            summary["source"]["notes"]
                .as_array()
                .unwrap()
                .iter()
                .any(|n| n.as_str().unwrap().contains("tailsitter")),
            "{}",
            summary["source"]
        );
    }
}

#[test]
fn damaged_streams_are_counted_not_fatal_and_nothing_is_sent_back() {
    let dir = TempDir::new("live-peer-hostile");
    let samples = dir.join("hover.json");
    hover_samples(&samples);
    for kind in [
        "garbage",
        "bad-crc",
        "truncated",
        "unknown-id",
        "zero-quaternion",
        "backwards",
        "flood",
    ] {
        // A flood of 11 000 datagrams can overrun a busy machine's UDP receive buffer (the
        // kernel drops them, and the link counts them as lost frames), so the flood, whose
        // counts are checked exactly, goes over TCP; the other kinds over UDP.
        let (live_source, vehicle_to) = link_pair(kind != "flood");
        let mut live = Live::start(&[&live_source, "--until-silent", "1.5"]);
        if kind != "flood" {
            live.wait_for("waiting for data");
        }
        let out = vehicle(&[
            "--samples",
            samples.to_str().unwrap(),
            "--to",
            &vehicle_to,
            "--speed",
            "8",
            "--hostile",
            kind,
            "--listen-for",
            "0.5",
        ]);
        // A receiver that only reads sends nothing back.
        let heard: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(heard["messages_received"], 0, "{kind}");
        let (stdout, stderr) = live.finish();
        let (summary, _) = summary_and_switch_lines(&stdout);
        let counts = &summary["counts"];
        let link = &counts["link"];
        let samples = counts["samples"].as_u64().unwrap();
        match kind {
            "garbage" | "truncated" => {
                assert!(
                    link["bytes_outside_frames"].as_u64().unwrap() > 0,
                    "{kind}: {counts}"
                );
                assert_eq!(samples, 1000, "{kind}: {counts}");
            }
            "bad-crc" => {
                // 50 frames of 20 bytes (MAVLink 2 cuts the payload's trailing zeros); pymavlink
                // packs them with the sequence number of the frame before, so no frame is
                // missing from the sequence.
                assert!(
                    link["bytes_outside_frames"].as_u64().unwrap() >= 50 * 20,
                    "{kind}: {counts}"
                );
                assert_eq!(samples, 1000, "{kind}: {counts}");
            }
            "unknown-id" => {
                assert!(
                    link["bytes_outside_frames"].as_u64().unwrap() >= 50 * 16,
                    "{kind}: {counts}"
                );
                assert_eq!(samples, 1000, "{kind}: {counts}");
            }
            "zero-quaternion" => {
                assert_eq!(samples, 1000 - 20, "{kind}: {counts}");
                assert_eq!(counts["skipped"], 20, "{kind}: {counts}");
            }
            "backwards" => {
                assert_eq!(samples, 990, "{kind}: {counts}");
                assert_eq!(counts["skipped"], 10, "{kind}: {counts}");
            }
            "flood" => {
                assert_eq!(link["lost_frames"], 0, "{kind}: {counts}");
                assert_eq!(samples, 1000, "{kind}: {counts}");
                assert_eq!(counts["attitude_quaternion"], 10_000, "{kind}: {counts}");
                assert_eq!(counts["skipped"], 9000, "{kind}: {counts}");
            }
            _ => unreachable!(),
        }
        assert!(!stderr.iter().any(|l| l.contains("panicked")), "{stderr:?}");
    }
}

/// A running `stereoflight bridge` from `source`, on a free port.
struct BridgeRun {
    child: Child,
    port: u16,
}

impl BridgeRun {
    fn start(source: &str, extra: &[&str]) -> Self {
        let port = free_port(false);
        let listen = format!("127.0.0.1:{port}");
        let child = Command::new(env!("CARGO_BIN_EXE_stereoflight"))
            .args(["bridge", source, "--listen", &listen])
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let until = Instant::now() + Duration::from_secs(10);
        while std::net::TcpStream::connect(&listen).is_err() {
            assert!(Instant::now() < until, "the bridge did not start");
            std::thread::sleep(Duration::from_millis(20));
        }
        Self { child, port }
    }

    fn websocket(&self) -> String {
        format!("ws://127.0.0.1:{}/mavlink", self.port)
    }

    /// Opens the WebSocket as a page of `origin` would.
    fn connect(
        &self,
        origin: &str,
    ) -> Result<
        tungstenite::WebSocket<tungstenite::stream::MaybeTlsStream<std::net::TcpStream>>,
        tungstenite::Error,
    > {
        use tungstenite::client::IntoClientRequest;
        let mut request = self.websocket().into_client_request().unwrap();
        request
            .headers_mut()
            .insert("Origin", origin.parse().unwrap());
        tungstenite::connect(request).map(|(socket, _)| socket)
    }

    /// Stops it (SIGINT, as Ctrl-C) and returns its summary line and stderr.
    fn stop(self) -> (Value, String) {
        interrupt(self.child.id());
        let out = self.child.wait_with_output().unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        let summary = serde_json::from_str(stdout.trim()).unwrap_or(Value::Null);
        (summary, String::from_utf8_lossy(&out.stderr).to_string())
    }
}

/// Sends SIGINT to `pid`, as Ctrl-C does.
fn interrupt(pid: u32) {
    Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .unwrap();
}

#[test]
fn through_the_bridge_a_websocket_reader_follows_the_same_flight_and_pages_cannot_write() {
    let dir = TempDir::new("bridge-peer");
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/logs/jsbsim/f16-loop.csv");
    let (reference, _) = log_of(&fixture, &dir, "fixture.json");
    let udp = free_port(true);
    let bridge = BridgeRun::start(&format!("udpin:127.0.0.1:{udp}"), &[]);
    // A page of another site is refused at the handshake; one of this machine is let in.
    match bridge.connect("http://evil.example") {
        Err(tungstenite::Error::Http(response)) => assert_eq!(response.status(), 403),
        other => panic!("a foreign origin was let in: {:?}", other.map(|_| ())),
    }
    let mut page = bridge
        .connect("http://localhost:8080")
        .expect("a local page");
    // What the page sends (a command to arm, as MAVLink) goes nowhere.
    let mut arm = support::mavlink_stream::Sender::new(255);
    arm.send(&mavlink::dialects::common::MavMessage::COMMAND_LONG(
        mavlink::dialects::common::COMMAND_LONG_DATA {
            command: mavlink::dialects::common::MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
            param1: 1.0,
            target_system: 1,
            ..Default::default()
        },
    ));
    for _ in 0..20 {
        page.send(tungstenite::Message::Binary(arm.bytes.clone().into()))
            .unwrap();
    }
    let recorded = dir.join("through-bridge.csv");
    let mut live = Live::start(&[
        &bridge.websocket(),
        "--until-silent",
        "2",
        "--out",
        recorded.to_str().unwrap(),
    ]);
    live.wait_for("waiting for data");
    let sent = vehicle(&[
        "--samples",
        dir.join("fixture.json").to_str().unwrap(),
        "--to",
        &format!("udpout:127.0.0.1:{udp}"),
        "--speed",
        "8",
        "--listen-for",
        "1.0",
    ]);
    let heard: Value = serde_json::from_slice(&sent.stdout).unwrap();
    assert_eq!(
        heard["messages_received"], 0,
        "the vehicle heard nothing from the bridge"
    );
    let (stdout, _) = live.finish();
    let (summary, _) = summary_and_switch_lines(&stdout);
    assert_eq!(summary["counts"]["samples"], 1921);
    assert_eq!(
        switch_charts(&summary["switches"]),
        switch_charts(&reference["switches"])
    );
    // The page that was left open got the stream too.
    let mut got = 0usize;
    if let tungstenite::stream::MaybeTlsStream::Plain(s) = page.get_ref() {
        s.set_read_timeout(Some(Duration::from_millis(300)))
            .unwrap();
    }
    while let Ok(message) = page.read() {
        got += message.len();
    }
    assert!(got > 100_000, "the open page was sent {got} bytes");
    drop(page);
    let (summary, stderr) = bridge.stop();
    let stats = &summary["stats"];
    assert_eq!(stats["refused_origin"], 1, "{stderr}");
    assert_eq!(stats["page_messages_dropped"], 20, "{stderr}");
    assert!(stderr.contains("read-only"), "{stderr}");
}

#[test]
fn the_bridge_takes_so_many_pages_serves_the_app_and_nothing_outside_it() {
    let dir = TempDir::new("bridge-serve");
    std::fs::write(dir.join("index.html"), "<title>stereoflight</title>").unwrap();
    let udp = free_port(true);
    let bridge = BridgeRun::start(
        &format!("udpin:127.0.0.1:{udp}"),
        &[
            "--max-clients",
            "1",
            "--serve",
            dir.path().to_str().unwrap(),
        ],
    );
    let first = bridge
        .connect("http://127.0.0.1:9")
        .expect("the first page");
    match bridge.connect("http://127.0.0.1:9") {
        Err(tungstenite::Error::Http(response)) => assert_eq!(response.status(), 503),
        other => panic!("a second page was let in: {:?}", other.map(|_| ())),
    }
    drop(first);
    let get = |path: &str| {
        use std::io::{Read, Write};
        let mut s = std::net::TcpStream::connect(("127.0.0.1", bridge.port)).unwrap();
        write!(s, "GET {path} HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
        let mut text = String::new();
        s.read_to_string(&mut text).unwrap();
        text
    };
    assert!(get("/").contains("<title>stereoflight</title>"));
    assert!(get("/index.html?live=ws://x").starts_with("HTTP/1.1 200"));
    for outside in [
        "/../Cargo.toml",
        "/%2e%2e/Cargo.toml",
        "/..%5cCargo.toml",
        "/nothing.js",
    ] {
        assert!(get(outside).starts_with("HTTP/1.1 404"), "{outside}");
    }
    let (summary, _) = bridge.stop();
    assert_eq!(summary["stats"]["refused_full"], 1);
}

#[test]
fn bad_bridge_arguments_are_named() {
    for (args, says) in [
        (
            vec!["bridge", "ws://127.0.0.1:1/mavlink"],
            "not another WebSocket",
        ),
        (
            vec!["bridge", "udpin:127.0.0.1:1", "--listen", "everywhere"],
            "--listen 'everywhere'",
        ),
        (
            vec!["bridge", "udpin:127.0.0.1:1", "--max-clients", "0"],
            "--max-clients 0",
        ),
        (
            vec!["bridge", "udpin:127.0.0.1:1", "--allow-origin", "evil"],
            "--allow-origin 'evil'",
        ),
        (
            vec!["bridge", "udpin:127.0.0.1:1", "--serve", "/no/such/folder"],
            "no such folder",
        ),
        (
            vec!["live", "udpin:127.0.0.1:1", "--out", "x.json"],
            "a live recording is a CSV",
        ),
        (
            vec!["live", "udpin:127.0.0.1:1", "--frame", "sideways"],
            "unknown frame 'sideways'",
        ),
        (
            vec!["live", "udpin:127.0.0.1:1", "--duration", "0"],
            "--duration 0",
        ),
    ] {
        let out = support::run_cli(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
}

#[test]
fn the_live_panel_shows_the_link_the_vehicle_and_the_way_back() {
    use eframe::egui;
    use stereoflight::ui::headless::HeadlessApp;
    let (mut app, notices) = HeadlessApp::new(
        "live=udpin:127.0.0.1:9&frame=as-logged",
        egui::vec2(1280.0, 1400.0),
    );
    assert!(notices.is_empty(), "{notices:?}");
    assert!(app.model.live().is_some());
    app.ctx.enable_accesskit();
    app.model
        .live_link_state(stereoflight::live::LinkState::Open, 0.0);
    let bytes = support::mavlink_stream::pull_over(
        1,
        mavlink::dialects::common::MavType::MAV_TYPE_FIXED_WING,
    );
    for piece in bytes.chunks(4096) {
        // The frame's clock: the headless runner's input time starts at 0 and grows 1/60 s a frame.
        app.model.feed_live(piece, 0.0);
        app.idle(1);
    }
    let output = app.run(vec![]);
    let nodes = output.platform_output.accesskit_update.unwrap().nodes;
    let labels: Vec<String> = nodes
        .iter()
        .filter_map(|(_, n)| n.label().or(n.value()).map(str::to_string))
        .collect();
    for wanted in [
        "udpin:127.0.0.1:9",
        "system 1: fixed wing (MAV_TYPE 1)",
        "Record…",
        "Back to live flight",
    ] {
        assert!(
            labels.iter().any(|l| l.contains(wanted)),
            "no '{wanted}' in {labels:?}"
        );
    }
    assert!(
        labels
            .iter()
            .any(|l| l.starts_with("live at") || l.starts_with("no data")),
        "{labels:?}"
    );
    assert_eq!(app.model.readout().phase, "log");
    let back = app.rect("close-live").expect("the way back");
    app.click(back.center());
    app.idle(2);
    assert!(app.model.live().is_none());
    assert_ne!(app.model.readout().phase, "log");
}

#[test]
fn a_websocket_that_sends_text_and_then_dies_is_noted_counted_and_not_fatal() {
    // A server of our own: a text message, a second of a pull-up in binary, then it goes away.
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    let server = std::thread::spawn(move || {
        let (stream, _) = listener.accept().unwrap();
        let mut socket = tungstenite::accept(stream).unwrap();
        socket
            .send(tungstenite::Message::Text("hello, not MAVLink".into()))
            .unwrap();
        let bytes = support::mavlink_stream::pull_over(
            1,
            mavlink::dialects::common::MavType::MAV_TYPE_FIXED_WING,
        );
        for piece in bytes.chunks(2000) {
            socket
                .send(tungstenite::Message::Binary(piece.to_vec().into()))
                .unwrap();
        }
        std::thread::sleep(Duration::from_millis(300));
        // The bridge dies: the connection drops without a closing handshake.
        drop(socket);
        drop(listener);
    });
    let mut live = Live::start(&[
        &format!("ws://127.0.0.1:{port}/mavlink"),
        "--until-silent",
        "2",
    ]);
    live.wait_for("live at");
    server.join().unwrap();
    let (stdout, stderr) = live.finish();
    let (summary, switches) = summary_and_switch_lines(&stdout);
    assert!(
        stderr.iter().any(|l| l.contains("ignored a text message")),
        "{stderr:?}"
    );
    assert!(
        stderr.iter().any(|l| l.contains("closed:")),
        "the loss was shown: {stderr:?}"
    );
    assert_eq!(summary["counts"]["samples"], 400);
    assert_eq!(switches.len(), 2);
}
