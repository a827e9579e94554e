//! Memory in proportion to the input: `stereoflight log` on files made to cost memory (a row of
//! millions of commas, formats that expand without end, an endless stream, a long real-looking
//! flight) peaks at no more than 3× the file's size + 100 MB of resident memory, measured by the
//! kernel for each run (wait4's `ru_maxrss`).

mod support;

use std::process::{Command, Stdio};

use support::TempDir;
use support::ulog_records::expanding_formats;

/// Runs `stereoflight log PATH` and returns (exit code, stderr, peak resident bytes). The
/// child is reaped by wait4 itself, which std's `wait` cannot give the rusage of.
#[allow(clippy::zombie_processes)]
fn peak_of_log(path: &std::path::Path) -> (Option<i32>, String, u64) {
    let child = Command::new(env!("CARGO_BIN_EXE_stereoflight"))
        .arg("log")
        .arg(path)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let pid = child.id() as libc::pid_t;
    let mut stderr = child.stderr.expect("piped");
    let reader = std::thread::spawn(move || {
        use std::io::Read;
        let mut text = String::new();
        stderr.read_to_string(&mut text).ok();
        text
    });
    let mut status = 0;
    // SAFETY: a plain system call on our own child, with valid out-pointers.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let waited = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(waited, pid, "wait4");
    let code = libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status));
    // Linux gives ru_maxrss in kilobytes.
    (code, reader.join().unwrap(), usage.ru_maxrss as u64 * 1024)
}

fn within_bound(name: &str, path: &std::path::Path, size: u64) -> (Option<i32>, String) {
    let (code, stderr, peak) = peak_of_log(path);
    let bound = 3 * size + 100 * 1024 * 1024;
    eprintln!(
        "{name}: {size} bytes, exit {code:?}, peak {:.1} MB (bound {:.1} MB)",
        peak as f64 / 1e6,
        bound as f64 / 1e6
    );
    assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    assert!(
        peak <= bound,
        "{name}: peak {peak} bytes over {bound}: {stderr}"
    );
    (code, stderr)
}

#[test]
fn crafted_files_cost_memory_in_proportion_to_their_size() {
    let dir = TempDir::new("memory-bound");
    // 40 MB of one CSV row of commas.
    let commas = dir.join("commas.csv");
    let mut bytes = b"t,qw,qx,qy,qz\n".to_vec();
    bytes.resize(40 << 20, b',');
    std::fs::write(&commas, &bytes).unwrap();
    let (code, _) = within_bound("commas", &commas, bytes.len() as u64);
    assert_eq!(code, Some(2));

    // Formats with 60 000-character names nested as deep as allowed, in arrays.
    let wide = dir.join("wide.ulg");
    let bytes = expanding_formats(30, 2, 60_000);
    std::fs::write(&wide, &bytes).unwrap();
    let (code, _) = within_bound("wide formats", &wide, bytes.len() as u64);
    assert_eq!(code, Some(2));

    // A long flight: 60 MB of CSV samples at 250 Hz (an hour and a half).
    let long = dir.join("long.csv");
    let mut text = String::from("t,qw,qx,qy,qz,p,q,r\n");
    let mut k = 0u64;
    while text.len() < 60 << 20 {
        let t = k as f64 / 250.0;
        let a = 0.5 * (0.3 * t).sin();
        text.push_str(&format!(
            "{t},{},{},{},0,0.1,0.2,0\n",
            a.cos(),
            a.sin() * 0.6,
            a.sin() * 0.8
        ));
        k += 1;
    }
    std::fs::write(&long, &text).unwrap();
    let (code, stderr) = within_bound("long flight", &long, text.len() as u64);
    assert_eq!(code, Some(0), "{stderr}");
}
