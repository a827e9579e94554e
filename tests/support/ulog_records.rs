//! ULog files made record by record, for tests that need a file no logger writes: a record of
//! a given type and payload, and a whole small log of topics with one data message each.

/// One ULog record: its size, its type, its payload.
pub fn record(kind: u8, payload: &[u8]) -> Vec<u8> {
    let mut m = (payload.len() as u16).to_le_bytes().to_vec();
    m.push(kind);
    m.extend_from_slice(payload);
    m
}

/// The file header (version 1, timestamp 0) and the flag bits record every log starts with.
pub fn header() -> Vec<u8> {
    let mut out = b"ULog\x01\x12\x35\x01".to_vec();
    out.extend_from_slice(&0u64.to_le_bytes());
    out.extend(record(b'B', &[0u8; 40]));
    out
}

/// An `A` record: subscribe `msg_id` to the format `name`.
pub fn subscription(msg_id: u16, name: &str) -> Vec<u8> {
    let mut payload = vec![0u8];
    payload.extend_from_slice(&msg_id.to_le_bytes());
    payload.extend_from_slice(name.as_bytes());
    record(b'A', &payload)
}

/// A ULog of `topics` (name, format fields, one data message's payload after its msg_id).
pub fn ulog_with(topics: &[(&str, &str, Vec<u8>)]) -> Vec<u8> {
    let mut out = header();
    for (name, fields, _) in topics {
        out.extend(record(b'F', format!("{name}:{fields}").as_bytes()));
    }
    for (id, (name, _, _)) in topics.iter().enumerate() {
        out.extend(subscription(id as u16, name));
    }
    for (id, (_, _, data)) in topics.iter().enumerate() {
        let mut payload = (id as u16).to_le_bytes().to_vec();
        payload.extend_from_slice(data);
        out.extend(record(b'D', &payload));
    }
    out
}

/// A small readable ULog: `vehicle_attitude` at 10 samples, level, 4 ms apart.
pub fn small_attitude_log() -> Vec<u8> {
    let mut out = header();
    out.extend(record(
        b'F',
        b"vehicle_attitude:uint64_t timestamp;float[4] q;",
    ));
    out.extend(subscription(0, "vehicle_attitude"));
    for i in 0..10u64 {
        let mut payload = 0u16.to_le_bytes().to_vec();
        payload.extend_from_slice(&(1000 + 4000 * i).to_le_bytes());
        for c in [1.0f32, 0.0, 0.0, 0.0] {
            payload.extend_from_slice(&c.to_le_bytes());
        }
        out.extend(record(b'D', &payload));
    }
    out
}

/// `levels` formats `e0`…: `e0` one byte, each next an array of `width` of the one before, every
/// field named with `name_length` x's; the last is subscribed, so the reader expands them all.
pub fn expanding_formats(levels: usize, width: usize, name_length: usize) -> Vec<u8> {
    let mut bytes = header();
    let name = "x".repeat(name_length);
    bytes.extend(record(b'F', format!("e0:uint8_t {name};").as_bytes()));
    for i in 1..levels {
        bytes.extend(record(
            b'F',
            format!("e{i}:e{}[{width}] {name};", i - 1).as_bytes(),
        ));
    }
    bytes.extend(subscription(0, &format!("e{}", levels - 1)));
    bytes
}
