//! Runs a measuring child process (a `bench-worker` or the SCIP script) with a watchdog: results
//! arrive one line per instance; a child that dies or stays silent too long is killed, its
//! current instance recorded as an error, and a new child resumes after it.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};

use super::record::{Measurement, Outcome};

/// How often the harness looks at the Ctrl-C flag while waiting for a line.
const POLL: Duration = Duration::from_millis(200);

/// What one child run produced.
#[derive(Debug, Default)]
pub struct ChildRun {
    /// One measurement per instance solved (in order), including synthesised errors.
    pub results: Vec<Measurement>,
    /// Resident memory of a freshly started child, KiB (the floor under every peak).
    pub start_rss_kib: Option<u64>,
    /// Whether Ctrl-C stopped it.
    pub interrupted: bool,
}

/// Solves `instances` (names, in order) for `backend` with children made by `spawn(from)`,
/// which must report the instances from index `from` on. `silence` is how long a child may go
/// without a line before it is killed; `on_result` sees every measurement as it arrives.
pub fn run_children(
    instances: &[String],
    backend: &str,
    silence: Duration,
    stop: &AtomicBool,
    mut spawn: impl FnMut(usize) -> Command,
    mut on_result: impl FnMut(&Measurement) -> Result<()>,
) -> Result<ChildRun> {
    let mut run = ChildRun::default();
    while run.results.len() < instances.len() {
        if stop.load(Ordering::Relaxed) {
            run.interrupted = true;
            return Ok(run);
        }
        let from = run.results.len();
        let mut cmd = spawn(from);
        let mut child = cmd
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .with_context(|| format!("starting {cmd:?}"))?;
        let stdout = child.stdout.take().context("child stdout")?;
        let stderr = child.stderr.take().context("child stderr")?;
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let err_reader = std::thread::spawn(move || {
            let mut text = String::new();
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                if text.len() < 4000 {
                    text.push_str(&line);
                    text.push(' ');
                }
            }
            text
        });
        let mut last = Instant::now();
        let mut failure = None;
        loop {
            match rx.recv_timeout(POLL) {
                Ok(line) => {
                    if let Some(kib) = line.strip_prefix("start\t") {
                        last = Instant::now();
                        let kib = kib.trim().parse().ok();
                        run.start_rss_kib = match (run.start_rss_kib, kib) {
                            (Some(a), Some(b)) => Some(a.min(b)),
                            (a, b) => a.or(b),
                        };
                        continue;
                    }
                    if !line.starts_with("result\t") {
                        // A backend's own output on stdout: not part of the protocol (and no
                        // sign of progress for the watchdog).
                        continue;
                    }
                    last = Instant::now();
                    let m = Measurement::from_line(&line)?;
                    let expected = &instances[run.results.len()];
                    if &m.instance != expected {
                        anyhow::bail!("child reported `{}`, expected `{expected}`", m.instance);
                    }
                    on_result(&m)?;
                    run.results.push(m);
                    if run.results.len() == instances.len() {
                        break;
                    }
                }
                Err(RecvTimeoutError::Timeout) => {
                    if stop.load(Ordering::Relaxed) {
                        let _ = child.kill();
                        let _ = child.wait();
                        run.interrupted = true;
                        return Ok(run);
                    }
                    if last.elapsed() > silence {
                        let _ = child.kill();
                        failure = Some(format!(
                            "killed after {:.0} s without an answer",
                            silence.as_secs_f64()
                        ));
                        break;
                    }
                }
                Err(RecvTimeoutError::Disconnected) => break,
            }
        }
        let status = child.wait().context("waiting for a child")?;
        let stderr_text = err_reader.join().unwrap_or_default();
        if stop.load(Ordering::Relaxed) && run.results.len() < instances.len() {
            run.interrupted = true;
            return Ok(run);
        }
        if run.results.len() < instances.len() {
            let why = failure.unwrap_or_else(|| format!("worker exited ({status})"));
            let note = format!("{why}: {}", stderr_text.trim());
            let m =
                Measurement::failed(&instances[run.results.len()], backend, Outcome::Error, note);
            on_result(&m)?;
            run.results.push(m);
        }
    }
    Ok(run)
}
