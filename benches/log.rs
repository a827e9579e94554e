//! Reading and analysing a one-hour 250 Hz PX4 log (900 000 attitude samples and as many body
//! rates), beside a plain read of the same file: its bytes into memory, and px4-ulog's parse
//! with nothing decoded.
//!
//! cargo bench --bench log        (or: cargo xtask bench)
//!
//! It writes the log to the system's temporary folder first (a ULog of continuous loops and
//! rolls, 78 MB; written once and reused), times each step five times and prints the median,
//! and measures the peak memory of one read + analysis in a child process of its own (VmHWM).
//! As a test (`cargo test --benches`) it does the same on a one-minute log, once.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use nalgebra::Vector3;
use stereoflight::attitude::Quaternion;
use stereoflight::log::{AnalysisConfig, FlightLog, LogAnalysis, ReadOptions};

const RATE_HZ: u32 = 250;

/// One ULog message: size, type, payload.
fn message(out: &mut Vec<u8>, kind: u8, payload: &[u8]) {
    out.extend_from_slice(&(payload.len() as u16).to_le_bytes());
    out.push(kind);
    out.extend_from_slice(payload);
}

/// The body rates of the synthetic flight: a pitch rate that loops every 12 s or so, with a
/// roll and yaw that wander, so the attitude visits the whole sphere.
fn rates_at(t: f64) -> Vector3<f64> {
    Vector3::new(
        0.3 * (0.2 * t).sin(),
        0.5 + 0.1 * (0.05 * t).sin(),
        0.1 * (0.1 * t).cos(),
    )
}

/// Writes `seconds` of the flight as a ULog of PX4's vehicle_attitude and
/// vehicle_angular_velocity at 250 Hz.
fn write_log(path: &Path, seconds: u32) -> std::io::Result<()> {
    let mut out = b"ULog\x01\x12\x35\x01".to_vec();
    out.extend_from_slice(&0u64.to_le_bytes());
    message(&mut out, b'B', &[0u8; 40]);
    message(
        &mut out,
        b'F',
        b"vehicle_attitude:uint64_t timestamp;uint64_t timestamp_sample;float[4] q;float[4] delta_q_reset;uint8_t quat_reset_counter;",
    );
    message(
        &mut out,
        b'F',
        b"vehicle_angular_velocity:uint64_t timestamp;uint64_t timestamp_sample;float[3] xyz;",
    );
    message(&mut out, b'A', b"\x00\x00\x00vehicle_attitude");
    message(&mut out, b'A', b"\x00\x01\x00vehicle_angular_velocity");
    let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
    file.write_all(&out)?;
    let dt = 1.0 / f64::from(RATE_HZ);
    let mut q = Quaternion::IDENTITY;
    for i in 0..seconds * RATE_HZ {
        let t = f64::from(i) * dt;
        let micros = 1_000_000 + u64::from(i) * 1_000_000 / u64::from(RATE_HZ);
        let mut attitude = vec![0u8, 0];
        attitude.extend_from_slice(&micros.to_le_bytes());
        attitude.extend_from_slice(&micros.to_le_bytes());
        for c in [q.w, q.x, q.y, q.z] {
            attitude.extend_from_slice(&(c as f32).to_le_bytes());
        }
        attitude.extend_from_slice(&[0u8; 17]);
        let omega = rates_at(t);
        let mut rates = vec![1u8, 0];
        rates.extend_from_slice(&micros.to_le_bytes());
        rates.extend_from_slice(&micros.to_le_bytes());
        for c in [omega.x, omega.y, omega.z] {
            rates.extend_from_slice(&(c as f32).to_le_bytes());
        }
        let mut record = Vec::with_capacity(96);
        message(&mut record, b'D', &attitude);
        message(&mut record, b'D', &rates);
        file.write_all(&record)?;
        let mean = (omega + rates_at(t + dt)) * 0.5;
        q = q.mul(&Quaternion::body_rotation(&mean, dt)).normalized();
    }
    file.flush()
}

fn read_and_analyse(path: &Path) -> (FlightLog, LogAnalysis) {
    let log = FlightLog::read_file(path, &ReadOptions::default(), &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{e}"));
    let analysis = LogAnalysis::of(&log, AnalysisConfig::default());
    (log, analysis)
}

/// The peak resident memory of this process, MB.
fn peak_memory_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// Median seconds of `runs` runs of `body`.
fn median_seconds(runs: usize, mut body: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            body();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // The child: one read + analysis, then its peak memory.
    if let Some(i) = args.iter().position(|a| a == "--peak-memory-of") {
        let (log, analysis) = read_and_analyse(Path::new(&args[i + 1]));
        std::hint::black_box((&log, &analysis));
        println!("{}", peak_memory_mb().unwrap_or(f64::NAN));
        return;
    }
    let full = args.iter().any(|a| a == "--bench");
    let (seconds, runs) = if full { (3600, 5) } else { (60, 1) };
    let path: PathBuf =
        std::env::temp_dir().join(format!("stereoflight-bench-{seconds}s-250hz.ulg"));
    if !path.exists() {
        let start = Instant::now();
        write_log(&path, seconds).expect("the bench log is written");
        eprintln!(
            "wrote {} ({:.0} MB) in {:.1} s",
            path.display(),
            std::fs::metadata(&path)
                .map(|m| m.len() as f64 / 1e6)
                .unwrap_or(0.0),
            start.elapsed().as_secs_f64()
        );
    }
    let size_mb = std::fs::metadata(&path)
        .map(|m| m.len() as f64 / 1e6)
        .unwrap_or(0.0);
    let bytes = median_seconds(runs, || {
        std::hint::black_box(std::fs::read(&path).expect("readable"));
    });
    let mut messages = 0u64;
    let parse = median_seconds(runs, || {
        let mut count = 0u64;
        px4_ulog::stream_parser::read_file_with_simple_callback(
            path.to_str().expect("a UTF-8 temporary path"),
            &mut |_| {
                count += 1;
                px4_ulog::stream_parser::SimpleCallbackResult::KeepReading
            },
        )
        .expect("px4-ulog reads it");
        messages = count;
    });
    let read = median_seconds(runs, || {
        let log = FlightLog::read_file(&path, &ReadOptions::default(), &mut |_, _| {}).unwrap();
        std::hint::black_box(log);
    });
    let (log, analysis) = read_and_analyse(&path);
    let analyse = median_seconds(runs, || {
        std::hint::black_box(LogAnalysis::of(&log, AnalysisConfig::default()));
    });
    let peak = std::process::Command::new(std::env::current_exe().expect("this bench"))
        .args(["--peak-memory-of", path.to_str().unwrap()])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .and_then(|s| s.trim().parse::<f64>().ok());
    println!(
        "log: {} samples ({seconds} s at {RATE_HZ} Hz, attitude + rates), {size_mb:.0} MB ULog, {} switches; median of {runs}",
        log.len(),
        analysis.summary.switches
    );
    println!("  plain read, the file's bytes into memory   {bytes:>7.3} s");
    println!("  plain read, px4-ulog parse, nothing decoded {parse:>7.3} s ({messages} messages)");
    println!("  FlightLog::read_file                        {read:>7.3} s");
    println!("  LogAnalysis::of (with the drift of 5 schemes) {analyse:>5.3} s");
    println!(
        "  read + analysis                             {:>7.3} s",
        read + analyse
    );
    match peak {
        Some(mb) => println!("  peak memory of read + analysis (VmHWM)      {mb:>7.0} MB"),
        None => println!("  peak memory: not measured (no /proc/self/status)"),
    }
    assert_eq!(log.len(), (seconds * RATE_HZ) as usize);
}
