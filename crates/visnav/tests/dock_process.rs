//! The dock mission as two `visnav node` processes over Zenoh UDP on loopback (the paper's two
//! computers talked over UDP): the vision sensor with the simulated chaser, and the
//! controller. The controller commands the jets while fixes come; when the vision process is
//! killed (SIGKILL) it commands every jet off within a second and keeps them off.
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
use visnav_bus::node::{Clock, SystemClock};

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
    let mut control = node(
        &[
            "dock-control",
            "--listen",
            &port,
            "--jsonl",
            "--duration",
            "40",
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
    eprintln!("jets off {stop_delay_s:.2} s after the vision process was killed");
    // The 0.5 s fix timeout, plus up to a fix period and a control tick.
    assert!(stop_delay_s < 1.0, "{stop_delay_s}");
    assert!(after[first_stop..].iter().all(|s| s.stop && !s.firing));
    assert!(after[first_stop..].len() >= 10, "{}", after.len());
}
