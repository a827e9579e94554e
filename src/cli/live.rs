//! `stereoflight live`: a vehicle followed as it flies. One JSON line on stdout per chart
//! switch as it happens, the link's state on stderr as it changes, and at the end (after
//! `--duration`, a silence of `--until-silent`, or Ctrl-C) the summary `stereoflight log` gives
//! of the same samples; `--out` records the stream as a CSV that `stereoflight log` and the app
//! read.

use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use clap::Args;
use serde::Serialize;

use crate::live::link::{LinkEvent, LinkReader};
use crate::live::{LiveAddress, LiveConfig, LiveStatus, LiveStream, StreamCounts, Vehicle};
use crate::log::body_frame::BodyFrame;
use crate::log::{LogAnalysis, LogSource, Summary};

use super::json::to_json;
use super::log::AnalysisFlags;
use super::{CliError, output_file, parse_finite};
use crate::log::report::SwitchRecord;

#[derive(Debug, Args)]
pub struct LiveArgs {
    /// Where the MAVLink comes from: udpin:HOST:PORT, udpout:HOST:PORT, tcp:HOST:PORT,
    /// tcpin:HOST:PORT, serial:DEVICE:BAUD or ws://HOST:PORT/PATH
    pub source: String,
    /// Stop after this many seconds [default: at Ctrl-C]
    #[arg(long, value_parser = parse_finite)]
    pub duration: Option<f64>,
    /// Stop once no message has come for this many seconds, after the first one
    #[arg(long, value_parser = parse_finite, value_name = "SECONDS")]
    pub until_silent: Option<f64>,
    /// Record the stream to this CSV (stereoflight log and the app read it)
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Follow this MAVLink system id [default: the first flight controller heard]
    #[arg(long)]
    pub system: Option<u32>,
    /// Body frame: as-logged, tailsitter or rotate:PSI,THETA,PHI [default: tailsitter for a
    /// vehicle whose heartbeat says it is one, else as-logged]
    #[arg(long)]
    pub frame: Option<String>,
    #[command(flatten)]
    pub analysis: AnalysisFlags,
}

/// The line printed at the end.
#[derive(Serialize)]
struct End<'a> {
    event: &'static str,
    address: &'a LiveAddress,
    status: LiveStatus,
    dropouts: u64,
    followed: Option<u32>,
    vehicles: &'a [Vehicle],
    frame: BodyFrame,
    counts: StreamCounts,
    source: Option<&'a LogSource>,
    summary: Option<&'a Summary>,
    switch_count: u64,
    switches_omitted: u64,
    switches: Vec<SwitchRecord>,
}

/// One switch as it happens.
#[derive(Serialize)]
struct SwitchLine {
    event: &'static str,
    #[serde(flatten)]
    switch: SwitchRecord,
}

fn positive(name: &str, v: Option<f64>) -> Result<Option<f64>, CliError> {
    match v {
        Some(s) if s <= 0.0 => Err(CliError::Usage(format!(
            "--{name} {} must be more than 0 seconds",
            crate::number_text::Shown(s)
        ))),
        other => Ok(other),
    }
}

pub(super) fn run(args: &LiveArgs) -> Result<String, CliError> {
    let address: LiveAddress = args
        .source
        .parse()
        .map_err(|e: crate::live::AddressError| CliError::Usage(e.to_string()))?;
    let frame = args
        .frame
        .as_deref()
        .map(str::parse::<BodyFrame>)
        .transpose()
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let duration = positive("duration", args.duration)?;
    let until_silent = positive("until-silent", args.until_silent)?;
    if let Some(out) = &args.out
        && output_file::is_json(out)?
    {
        return Err(CliError::Usage(format!(
            "--out '{}': a live recording is a CSV (.csv), which stereoflight log and the app read",
            out.display()
        )));
    }
    let analysis = args.analysis.config()?;
    let config = LiveConfig {
        frame,
        system: args.system,
        analysis,
        window_s: f64::INFINITY,
    };
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // The first Ctrl-C ends the watch (the summary and the recording are written); a
        // second one while they are ends the process as an interrupt ends any command.
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::Relaxed) {
                output_file::interrupted();
            }
        });
    }
    let mut stream = LiveStream::new(config);
    let mut health = crate::live::LinkHealth::default();
    let reader = LinkReader::spawn(address.clone());
    let start = Instant::now();
    let now = || start.elapsed().as_secs_f64();
    let mut shown: Option<LiveStatus> = None;
    let mut stdout = std::io::stdout();
    loop {
        if stop.load(Ordering::Relaxed) || duration.is_some_and(|d| now() >= d) {
            break;
        }
        let first = reader.next(Duration::from_millis(100));
        for event in first.into_iter().chain(reader.drain()) {
            match event {
                LinkEvent::State(state) => health.set_state(state, now()),
                LinkEvent::Bytes(bytes) => {
                    let before = stream.counts().link.frames;
                    stream.feed(&bytes);
                    health.arrived((stream.counts().link.frames - before) as usize, now());
                }
                LinkEvent::Ignored(what) => eprintln!("note: ignored {what}"),
            }
        }
        for s in stream.take_switches() {
            let line = SwitchLine {
                event: "switch",
                switch: SwitchRecord::from(&s),
            };
            let text = serde_json::to_string(&line)
                .map_err(|e| CliError::Failure(format!("cannot write JSON: {e}")))?;
            if writeln!(stdout, "{text}")
                .and_then(|()| stdout.flush())
                .is_err()
            {
                // The reader of stdout has gone: end as `| head` ends any tool.
                return Ok(String::new());
            }
        }
        // Said when the state changes (a rate or a silence growing is the same state).
        let status = health.status(now());
        let same = match (&shown, &status) {
            (Some(LiveStatus::Closed { reason: a }), LiveStatus::Closed { reason: b }) => a == b,
            (Some(before), now) => std::mem::discriminant(before) == std::mem::discriminant(now),
            (None, _) => false,
        };
        if !same {
            eprintln!("{address}: {status}");
            shown = Some(status);
        }
        if let (Some(quiet), Some(age)) = (until_silent, health.last_message_age(now()))
            && age >= quiet
        {
            break;
        }
    }
    drop(reader);
    let status = health.status(now());
    for note in stream.notes() {
        eprintln!("note: {note}");
    }
    let log = stream.to_log(&address.to_string());
    let analysis = log.as_ref().map(|l| LogAnalysis::of(l, analysis));
    if let (Some(out), Some(log)) = (&args.out, &log) {
        let comments = vec![format!(
            "stereoflight live recording of {address}, {} samples",
            log.len()
        )];
        output_file::write_streamed(out, |w| {
            crate::log::csv_file::write(log, &comments, w)
                .map_err(|e| CliError::Failure(format!("cannot write '{}': {e}", out.display())))
        })?;
        eprintln!("wrote {} samples to {}", log.len(), out.display());
    }
    let switches = analysis.as_ref().map(|a| a.switch_log());
    let end = End {
        event: "summary",
        address: &address,
        status,
        dropouts: health.dropouts(),
        followed: stream.followed(),
        vehicles: stream.vehicles(),
        frame: stream.frame(),
        counts: stream.counts(),
        source: log.as_ref().map(|l| &l.source),
        summary: analysis.as_ref().map(|a| &a.summary),
        switch_count: switches.map_or(0, |s| s.total()),
        switches_omitted: switches.map_or(0, |s| s.omitted()),
        switches: switches
            .map(|s| s.kept().iter().map(SwitchRecord::from).collect())
            .unwrap_or_default(),
    };
    if log.is_none() {
        eprintln!("note: no attitude arrived from {address}");
    }
    to_json(&end)
}
