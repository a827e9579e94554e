//! Files from strangers: each case is a file made to break a reader (a record too short for its
//! fields, formats nested thousands deep, a header that claims a billion steps, a row of a
//! hundred million commas). Every one gets a one-line message naming what is wrong, in bounded
//! time and memory, and neither the library nor the CLI panics.

mod support;

use stereoflight::log::csv_file::MAX_RECORD_BYTES;
use stereoflight::log::{FlightLog, ReadOptions};
use stereoflight::recorder::FlightRecording;
use support::TempDir;
use support::ulog_records::*;

/// The reader's one-line message for `bytes`, which it must refuse.
fn refused(name: &str, bytes: &[u8]) -> String {
    let e = FlightLog::read_bytes(name, bytes, &ReadOptions::default())
        .expect_err("the file is refused")
        .to_string();
    assert_one_line(&e);
    e
}

fn assert_one_line(message: &str) {
    assert!(
        !message.chars().any(char::is_control),
        "one line, no control characters: {message:?}"
    );
    assert!(
        message.len() < 2000,
        "{} bytes: {}…",
        message.len(),
        &message[..200]
    );
}

/// The CLI's `log` on `bytes` must exit 2 with one line on stderr and no panic.
fn cli_refuses(dir: &TempDir, name: &str, bytes: &[u8]) -> String {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    let out = support::run_cli(&["log", path.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
    stderr
}

#[test]
fn a_subscription_or_parameter_record_of_no_bytes_is_an_error_not_a_panic() {
    let dir = TempDir::new("crafted-short-records");
    let mut empty_subscription = header();
    empty_subscription.extend(record(
        b'F',
        b"vehicle_attitude:uint64_t timestamp;float[4] q;",
    ));
    empty_subscription.extend(record(b'A', &[]));
    let e = refused("a.ulg", &empty_subscription);
    assert!(e.contains("AddLoggedMessage too short"), "{e}");
    cli_refuses(&dir, "a.ulg", &empty_subscription);

    let mut empty_parameter = header();
    empty_parameter.extend(record(b'P', &[]));
    let e = refused("p.ulg", &empty_parameter);
    assert!(
        e.contains("parameter message key_len exceeds message size"),
        "{e}"
    );
    cli_refuses(&dir, "p.ulg", &empty_parameter);

    // A key longer than its record (one changed byte of a real log's parameter).
    let mut long_key = header();
    long_key.extend(record(b'P', b"\x60int32_t X\x00\x00\x00\x00"));
    let e = refused("k.ulg", &long_key);
    assert!(e.contains("at byte 59"), "the record's own offset: {e}");
    cli_refuses(&dir, "k.ulg", &long_key);
}

#[test]
fn one_changed_byte_anywhere_in_a_real_px4_log_never_panics() {
    // Each byte of the definitions section of a real log set to 0x00 and 0xff in turn: the
    // section of records the short-record panics were in.
    let real = std::fs::read("tests/logs/px4/sample_log_small.ulg").unwrap();
    let options = ReadOptions::default();
    let head = 12_000.min(real.len());
    for at in (16..head).step_by(7) {
        for value in [0x00, 0xff, real[at] ^ 0x20] {
            let mut bytes = real[..head].to_vec();
            bytes[at] = value;
            if let Err(e) = FlightLog::read_bytes("changed.ulg", &bytes, &options) {
                assert_one_line(&e.to_string());
            }
        }
    }
}

/// `count` formats, each holding the one before as a field.
fn nested_formats(count: usize, name_length: usize) -> Vec<u8> {
    let mut out = header();
    let field = "f".repeat(name_length);
    out.extend(record(b'F', b"n0:uint64_t timestamp;"));
    for i in 1..count {
        out.extend(record(
            b'F',
            format!("n{i}:uint64_t timestamp;n{} {field};", i - 1).as_bytes(),
        ));
    }
    out.extend(subscription(0, &format!("n{}", count - 1)));
    out
}

#[test]
fn formats_nested_thousands_deep_are_refused_at_once() {
    for count in [5_000, 20_000] {
        let bytes = nested_formats(count, 1);
        let e = refused("nested.ulg", &bytes);
        assert!(e.contains("nest more than 32 deep"), "{e}");
    }
    let dir = TempDir::new("crafted-nested");
    cli_refuses(&dir, "nested.ulg", &nested_formats(20_000, 1));
    // 32 deep is allowed, and read.
    let mut ok = nested_formats(30, 1);
    ok.extend(record(
        b'F',
        b"vehicle_attitude:uint64_t timestamp;float[4] q;",
    ));
    let e = refused("thirty.ulg", &ok);
    assert!(e.contains("no vehicle_attitude messages"), "{e}");
}

#[test]
fn formats_that_expand_to_gigabytes_of_names_are_refused() {
    // 200 formats, each an array of 100 of the one before with a 60 000-character name: a
    // few megabytes of file that expand without end.
    let bytes = expanding_formats(200, 100, 60_000);
    let e = refused("wide.ulg", &bytes);
    assert!(
        e.contains("expand to more than") || e.contains("nest more than"),
        "{e}"
    );
    // Wide but shallow: 16 levels of 100-element arrays of empty formats.
    let mut bytes = header();
    bytes.extend(record(b'F', b"w0:"));
    for i in 1..16 {
        bytes.extend(record(b'F', format!("w{i}:w{}[100] a;", i - 1).as_bytes()));
    }
    bytes.extend(subscription(0, "w15"));
    // (Which bound it meets first, the fields' or the names', depends on the order the parser
    // takes the formats in: either refuses it.)
    let e = refused("shallow.ulg", &bytes);
    assert!(
        e.contains("expand to more than 1048576 fields")
            || e.contains("expand to more than 64 MiB of field names"),
        "{e}"
    );
}

#[test]
fn a_duplicate_subscription_is_one_line_naming_both() {
    let mut bytes = header();
    bytes.extend(record(
        b'F',
        b"vehicle_attitude:uint64_t timestamp;float[4] q;",
    ));
    bytes.extend(record(b'F', b"sensor_baro:uint64_t timestamp;float p;"));
    bytes.extend(subscription(3, "vehicle_attitude"));
    bytes.extend(subscription(3, "sensor_baro"));
    let e = refused("dup.ulg", &bytes);
    assert!(
        e.contains("duplicate registration for msg_id 3: first vehicle_attitude, then sensor_baro"),
        "{e}"
    );
}

#[test]
fn a_corrupt_record_is_reported_at_its_own_offset() {
    let mut bytes = small_attitude_log();
    let bad_at = bytes.len();
    // A data record of the wrong size for its format.
    let mut payload = 0u16.to_le_bytes().to_vec();
    payload.extend_from_slice(&[0u8; 5]);
    bytes.extend(record(b'D', &payload));
    bytes.extend(record(b'D', &payload));
    let log = FlightLog::read_bytes("bad.ulg", &bytes, &ReadOptions::default()).unwrap();
    assert_eq!(log.len(), 10);
    let note = log.source.notes.join(" ");
    assert!(
        note.contains(&format!("a corrupt record at byte {bad_at} ")),
        "{note}"
    );
    // Past the first 64 KiB chunk too: the offset is the record's, not its chunk's.
    let mut long = small_attitude_log();
    while long.len() < 300_015 {
        long.extend(record(b'O', &[1, 0]));
    }
    let bad_at = long.len();
    long.extend(record(b'D', &payload));
    let log = FlightLog::read_bytes("long.ulg", &long, &ReadOptions::default()).unwrap();
    let note = log.source.notes.join(" ");
    assert!(note.contains(&format!("at byte {bad_at} ")), "{note}");
}

#[test]
fn a_recording_claiming_a_billion_steps_is_damaged_not_a_crash() {
    let text = format!(
        "{}\n# {{\"format\":1,\"program\":\"x\",\"segments\":[{{\"steps\":1000000000}}]}}\n",
        stereoflight::recorder::MAGIC
    );
    let e = FlightRecording::read("huge.csv", &text)
        .expect_err("refused")
        .to_string();
    assert_one_line(&e);
    assert!(
        e.contains("claims 1000000000 steps; a recording holds at most 288000")
            || e.contains("header is not readable"),
        "{e}"
    );
}

#[test]
fn a_row_of_millions_of_commas_is_refused_at_the_record_bound() {
    let mut bytes = b"t,qw,qx,qy,qz\n0,1,0,0,0\n".to_vec();
    bytes.extend(std::iter::repeat_n(b',', 3 * MAX_RECORD_BYTES));
    bytes.push(b'\n');
    let e = refused("commas.csv", &bytes);
    assert!(
        e.contains(&format!("row 3 is longer than {MAX_RECORD_BYTES} bytes")),
        "{e}"
    );
    // The header itself, and a quoted field that hides the line breaks of a long record.
    let header = vec![b','; 2 * MAX_RECORD_BYTES];
    let e = refused("header.csv", &header);
    assert!(e.contains("row 1 is longer than"), "{e}");
    let mut quoted = b"t,qw,qx,qy,qz\n\"".to_vec();
    for _ in 0..30_000 {
        quoted.extend_from_slice(b",,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,\n");
    }
    quoted.extend_from_slice(b"\"\n");
    let e = refused("quoted.csv", &quoted);
    assert!(e.contains("row 2 is longer than"), "{e}");
}

#[test]
fn header_text_reaches_a_message_escaped_and_cut() {
    // A quoted header with line breaks, an escape sequence that would clear a terminal, and a
    // 500 kB column name: one line, escaped, short.
    let long = "n".repeat(500_000);
    let text = format!("\"when\nnow\",\x1b[2J,{long}\n0,1,2\n");
    let e = refused("odd.csv", text.as_bytes());
    assert!(e.contains("'when\\nnow', '\\u{1b}[2J'"), "{e}");
    assert!(e.contains("(500000 characters)"), "{e}");
    assert!(e.len() < 700, "{}", e.len());
}

#[test]
fn a_header_cut_at_the_bound_inside_a_character_is_still_text() {
    // A header one byte past the bound, whose last character straddles it: the first read
    // stops inside that character. It is text, too long, not "neither a ULog nor a CSV".
    let wide = |length: usize| {
        let mut header = b"t,qw,qx,qy,qz,".to_vec();
        if (length - header.len()) % 2 == 1 {
            header.push(b'a');
        }
        while header.len() < length {
            header.extend_from_slice("é".as_bytes());
        }
        assert_eq!(header.len(), length);
        header.extend_from_slice(b"\n0,1,0,0,0,0\n1,1,0,0,0,0\n");
        header
    };
    let e = refused("wide.csv", &wide(MAX_RECORD_BYTES + 1));
    assert!(e.contains("row 1 is longer than 1048576 bytes"), "{e}");
    // At the bound exactly, it is read.
    let log = FlightLog::read_bytes("wide.csv", &wide(MAX_RECORD_BYTES), &ReadOptions::default())
        .unwrap();
    assert_eq!(log.len(), 2);
}

#[test]
fn a_fifo_is_read_no_further_than_the_size_limit() {
    let dir = TempDir::new("crafted-fifo");
    let fifo = dir.join("endless.ulg");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped: no mkfifo here");
        return;
    }
    let path = fifo.clone();
    // An endless stream of records of a topic that is read and passed over.
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        let Ok(mut pipe) = std::fs::OpenOptions::new().write(true).open(&path) else {
            return;
        };
        let mut start = header();
        start.extend(record(
            b'F',
            b"sensor_baro:uint64_t timestamp;uint8_t[32000] p;uint8_t[32000] r;",
        ));
        start.extend(subscription(0, "sensor_baro"));
        if pipe.write_all(&start).is_err() {
            return;
        }
        let mut payload = vec![0u8; 2 + 8 + 64_000];
        payload[..2].copy_from_slice(&0u16.to_le_bytes());
        let data = record(b'D', &payload);
        while pipe.write_all(&data).is_ok() {}
    });
    let out = support::run_cli(&["log", fifo.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("goes on past 805306368 bytes; the largest log read is 768 MiB"),
        "{stderr}"
    );
    writer.join().unwrap();
}

#[test]
fn goals_nested_deeper_than_json_reads_are_named_as_nesting() {
    let deep = format!("{}{}", "[".repeat(200), "]".repeat(200));
    let (lesson, errors) = stereoflight::app_model::lessons::Lesson::parse(&deep);
    assert!(lesson.goals.is_empty());
    let e = errors[0].to_string();
    assert!(e.contains("JSON nested more than 128 deep"), "{e}");
    // 120 deep is JSON: it is read, and refused as goals for what it is.
    let valid = format!("{}{}", "[".repeat(120), "]".repeat(120));
    let (_, errors) = stereoflight::app_model::lessons::Lesson::parse(&valid);
    assert!(
        !errors.iter().any(|e| e.to_string().contains("not JSON")),
        "{errors:?}"
    );
}
