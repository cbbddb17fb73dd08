//! The dock mission as two `visnav node` processes over Zenoh UDP on loopback (the paper's two
//! computers talked over UDP): the vision sensor with the simulated chaser, and the
//! controller. The controller commands the jets while fixes come; when the vision process is
//! killed (SIGKILL) it commands every jet off on its first command after the last fix turned
//! stale (0.5 s), and keeps them off. That rule is checked exactly on the controller's own
//! recording; the wall-clock delay after the kill is reported (0.85-0.9 s on an idle machine),
//! not bounded, since when the scheduler runs the controller's tick on a loaded 2-core machine
//! is not the controller's doing.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use std::io::{BufRead, BufReader};
use std::net::UdpSocket;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use visnav_bus::node::{Clock, Input, SystemClock, recorded_inputs, recorded_outputs};
use visnav_bus::{Actuation, Message};
use visnav_io::recording::read_recording;

/// The controller's fix timeout (`ControllerConfig::fix_timeout_s`), ns.
const FIX_TIMEOUT_NS: u64 = 500_000_000;

fn free_udp_port() -> u16 {
    UdpSocket::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn log(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!(
        "visnav-dock-proc-{name}-{}.log",
        std::process::id()
    ))
}

fn node(args: &[&str], name: &str, stdout: Stdio) -> Child {
    Command::new(env!("CARGO_BIN_EXE_visnav"))
        .arg("node")
        .args(args)
        .stdout(stdout)
        .stderr(std::fs::File::create(log(name)).unwrap())
        .spawn()
        .unwrap()
}

/// A jet command the controller sent: (time ns, all jets off?, any jet on?).
#[derive(Debug, Clone, Copy)]
struct Sent {
    time_ns: u64,
    stop: bool,
    firing: bool,
}

#[test]
fn jets_go_off_when_the_vision_process_is_killed() {
    let port = free_udp_port().to_string();
    let record = std::env::temp_dir().join(format!("visnav-dock-proc-rec-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&record);
    let mut control = node(
        &[
            "dock-control",
            "--listen",
            &port,
            "--jsonl",
            "--duration",
            "40",
            "--record",
            record.to_str().unwrap(),
        ],
        "control",
        Stdio::piped(),
    );
    let sent: Arc<Mutex<Vec<Sent>>> = Arc::default();
    let reader = {
        let sent = sent.clone();
        let out = control.stdout.take().unwrap();
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines() {
                let Ok(line) = line else { break };
                let Ok(v) = serde_json::from_str::<serde_json::Value>(&line) else {
                    continue;
                };
                if v["topic"] != "visnav/dock/chaser/jets" {
                    continue;
                }
                let debug = v["message"]["debug"].as_str().unwrap_or("").to_owned();
                let firing = debug.contains("Jets")
                    && !debug.contains("duty: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]");
                sent.lock().unwrap().push(Sent {
                    time_ns: v["time_ns"].as_u64().unwrap(),
                    stop: debug.contains("Stop"),
                    firing,
                });
            }
        })
    };
    std::thread::sleep(Duration::from_millis(500));
    let mut sensor = node(
        &["dock-sensor", "--connect", &port, "--duration", "40"],
        "sensor",
        Stdio::null(),
    );
    // Wait for the loop to close: the controller fires jets (x starts 0.24 m off).
    let t0 = Instant::now();
    loop {
        let firing = sent.lock().unwrap().iter().filter(|s| s.firing).count();
        if firing >= 10 {
            break;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "the controller never fired: {:?}; sensor log: {}",
            sent.lock().unwrap().last(),
            std::fs::read_to_string(log("sensor")).unwrap_or_default()
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    sensor.kill().unwrap();
    let killed_ns = SystemClock.now_ns();
    sensor.wait().unwrap();
    std::thread::sleep(Duration::from_millis(2500));
    control.kill().unwrap();
    control.wait().unwrap();
    reader.join().unwrap();
    let sent = sent.lock().unwrap().clone();
    let after: Vec<&Sent> = sent.iter().filter(|s| s.time_ns > killed_ns).collect();
    let first_stop = after
        .iter()
        .position(|s| s.stop)
        .expect("the controller never stopped the jets");
    let stop_delay_s = (after[first_stop].time_ns - killed_ns) as f64 * 1e-9;
    assert!(after[first_stop..].iter().all(|s| s.stop && !s.firing));
    assert!(after[first_stop..].len() >= 10, "{}", after.len());

    // The rule, exactly, on the controller's recording: a command issued when the newest fix
    // it had received was older than the timeout is a stop, and the first command after the
    // last fix before the kill turned stale is one.
    let file = std::fs::read_dir(&record)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "mcap"))
        .expect("the controller's recording");
    let rec = read_recording(&file).unwrap();
    let fixes: Vec<(u64, u64)> = recorded_inputs(&rec)
        .unwrap()
        .into_iter()
        .filter_map(|(t, i)| match i {
            Input::Message {
                message: Message::PoseFix(f),
                ..
            } => Some((t, f.time_of_validity_ns)),
            _ => None,
        })
        .collect();
    let commands: Vec<(u64, bool)> = recorded_outputs(&rec)
        .unwrap()
        .into_iter()
        .filter_map(|(_, o)| match o.message {
            Message::ActuatorCommand(c) => {
                Some((c.issued_ns, matches!(c.actuation, Actuation::Stop)))
            }
            _ => None,
        })
        .collect();
    let newest_fix = |issued: u64| {
        fixes
            .iter()
            .filter(|(t, _)| *t <= issued)
            .map(|(_, tov)| *tov)
            .max()
    };
    // 1 us of slack for the controller's age in floating-point seconds.
    let stale = |issued: u64| {
        newest_fix(issued).is_none_or(|tov| issued.saturating_sub(tov) > FIX_TIMEOUT_NS + 1_000)
    };
    let fired_stale = commands
        .iter()
        .filter(|(t, stop)| stale(*t) && !stop)
        .count();
    assert_eq!(fired_stale, 0, "jet commands issued on a stale fix");
    let last = fixes
        .iter()
        .filter(|(t, _)| *t < killed_ns)
        .map(|(_, tov)| *tov)
        .max()
        .expect("fixes before the kill");
    let first_stale = commands
        .iter()
        .find(|(t, _)| *t > last + FIX_TIMEOUT_NS + 1_000)
        .expect("commands after the last fix went stale");
    assert!(
        first_stale.1,
        "the first command after the fix went stale was not a stop"
    );
    eprintln!(
        "jets off {stop_delay_s:.2} s after the vision process was killed, {:.3} s after the \
         last fix's time of validity",
        (first_stale.0 - last) as f64 * 1e-9
    );
    let _ = std::fs::remove_dir_all(&record);
}
