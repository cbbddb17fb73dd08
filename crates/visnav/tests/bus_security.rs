//! The secured bus (issue 16): mutual TLS and Zenoh's access control, made by
//! `visnav bus credentials`, between real `visnav node` processes on loopback.
//!
//! One rover process runs throughout, with its role's credentials, and hears:
//! - a process without a certificate: it never gets a link, so what it sends goes nowhere;
//! - a process with ground's credentials sending drive commands (only the rover's own process
//!   may): every one refused, counted exactly in the rover's health, and the wheels stay still;
//!   the same commands with the rover's credentials do move them (so the refusal is what held
//!   the rover, not the commands);
//! - a real ground node started with the lander's credentials: its path and goal are refused,
//!   and the rover does not drive although a real lander sends it fixes; the same ground node
//!   with its own credentials makes it drive.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use support::{free_port, wait_for};
use visnav_bus::node::{Clock, SystemClock};
use visnav_bus::transport::{Bus, BusConfig, BusPublisher};
use visnav_bus::{Actuation, ActuatorCommand, Message, NodeId};
use visnav_missions::lander::topics;

/// A child process killed when the test ends, passed or not.
struct Running(Child);

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn node(args: &[&str], log: &Path) -> Running {
    Running(
        Command::new(env!("CARGO_BIN_EXE_visnav"))
            .arg("node")
            .args(args)
            .stdout(Stdio::piped())
            .stderr(std::fs::File::create(log).unwrap())
            .spawn()
            .unwrap(),
    )
}

/// Every JSON line a process prints, collected by a thread as it prints them.
fn collect(child: &mut Running) -> Arc<Mutex<Vec<serde_json::Value>>> {
    let lines: Arc<Mutex<Vec<serde_json::Value>>> = Arc::default();
    let out = child.0.stdout.take().unwrap();
    let sink = lines.clone();
    std::thread::spawn(move || {
        for line in BufReader::new(out).lines() {
            let Ok(line) = line else { break };
            if let Ok(v) = serde_json::from_str(&line) {
                sink.lock().unwrap().push(v);
            }
        }
    });
    lines
}

/// The rover's view, from its `--jsonl` lines.
struct Rover {
    lines: Arc<Mutex<Vec<serde_json::Value>>>,
}

impl Rover {
    /// The newest health report's count of refused publications.
    fn unauthorized(&self) -> Option<u64> {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .rev()
            .find(|v| v["topic"] == topics::ROVER_HEALTH)
            .and_then(|v| v["message"]["packets_unauthorized"].as_u64())
    }

    /// The distance its wheels have turned, from its newest odometry.
    fn distance_m(&self) -> f64 {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .rev()
            .find(|v| v["topic"] == topics::ODOMETRY)
            .and_then(|v| v["message"]["distance_m"].as_f64())
            .unwrap_or(0.0)
    }

    /// Drive commands its controller sent from line `from` on.
    fn drives_since(&self, from: usize) -> usize {
        self.lines.lock().unwrap()[from..]
            .iter()
            .filter(|v| v["topic"] == topics::COMMAND && v["message"]["actuation"] == "drive")
            .count()
    }

    fn len(&self) -> usize {
        self.lines.lock().unwrap().len()
    }
}

/// Sends `n` drive commands at 20 Hz, each valid for 0.2 s.
fn drive(publisher: &mut BusPublisher, n: usize) {
    for _ in 0..n {
        let now = SystemClock.now_ns();
        let command = ActuatorCommand {
            issued_ns: now,
            expires_ns: now + 200_000_000,
            actuation: Actuation::Drive {
                forward_m_per_s: 0.1,
                yaw_rate_rad_per_s: 0.0,
            },
        };
        publisher.send(&Message::ActuatorCommand(command)).unwrap();
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn credentials(dir: &Path) -> PathBuf {
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .args(["bus", "credentials", "--out"])
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for role in [
        "ground",
        "lander",
        "rover",
        "dock-sensor",
        "dock-control",
        "monitor",
    ] {
        let file = v["roles"][role].as_str().unwrap();
        assert!(Path::new(file).is_file(), "{role}: {file}");
    }
    assert!(Path::new(v["authority"].as_str().unwrap()).is_file());
    // Each role's key is readable by its owner only.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        let key = dir.join("rover-key.pem");
        let mode = std::fs::metadata(&key).unwrap().permissions().mode();
        assert_eq!(mode & 0o077, 0, "{mode:o}");
    }
    dir.to_path_buf()
}

#[test]
fn only_authenticated_processes_of_the_right_role_can_make_the_rover_move() {
    let dir = std::env::temp_dir().join(format!("visnav-secure-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let keys = credentials(&dir.join("keys"));
    let role = |r: &str| keys.join(format!("{r}.json5"));
    let port = free_port();
    let p = port.to_string();
    let mut rover_process = node(
        &[
            "rover",
            "--zenoh-config",
            role("rover").to_str().unwrap(),
            "--listen",
            &p,
            "--duration",
            "90",
            "--jsonl",
        ],
        &dir.join("rover.log"),
    );
    let rover = Rover {
        lines: collect(&mut rover_process),
    };
    wait_for(
        "the rover's first health report",
        Duration::from_secs(20),
        || rover.unauthorized().is_some(),
    );

    // No credentials: no link, whatever it sends.
    let stranger = Bus::open(&BusConfig::loopback(0, &[port]), NodeId(90)).unwrap();
    let mut commands = stranger.publisher(topics::COMMAND).unwrap();
    std::thread::sleep(Duration::from_secs(2));
    assert_eq!(
        stranger.peer_count(),
        0,
        "a session without credentials got a link"
    );
    drive(&mut commands, 10);
    drop(commands);
    stranger.close().unwrap();

    // Ground's credentials, drive commands (the rover's own process only): all refused.
    let config = |r: &str| BusConfig::loopback(0, &[port]).with_zenoh_config(role(r));
    let ground = Bus::open(&config("ground"), NodeId(91)).unwrap();
    wait_for("ground's link", Duration::from_secs(10), || {
        ground.peer_count() == 1
    });
    let mut commands = ground.publisher(topics::COMMAND).unwrap();
    std::thread::sleep(Duration::from_millis(500));
    let sent = 30;
    drive(&mut commands, sent);
    wait_for(
        "the refusals in the rover's health",
        Duration::from_secs(10),
        || rover.unauthorized() >= Some(sent as u64),
    );
    std::thread::sleep(Duration::from_millis(1500));
    let refused = rover.unauthorized().unwrap();
    assert_eq!(refused, sent as u64, "refused publications counted");
    let still = rover.distance_m();
    assert_eq!(still, 0.0, "the rover moved on refused commands");
    drop(commands);
    ground.close().unwrap();

    // The same commands with the rover's own credentials move the wheels.
    let own = Bus::open(&config("rover"), NodeId(92)).unwrap();
    wait_for("the rover role's link", Duration::from_secs(10), || {
        own.peer_count() == 1
    });
    let mut commands = own.publisher(topics::COMMAND).unwrap();
    std::thread::sleep(Duration::from_millis(500));
    drive(&mut commands, sent);
    wait_for("the wheels turning", Duration::from_secs(5), || {
        rover.distance_m() > 0.01
    });
    drop(commands);
    own.close().unwrap();
    assert_eq!(rover.unauthorized(), Some(refused));
    let moved_m = rover.distance_m();
    eprintln!(
        "no credentials: no link; ground role: {refused} of {sent} drive commands refused, \
         wheels still; rover role: wheels turned {moved_m:.3} m"
    );

    // A real ground node with the lander's credentials: its path is refused, and the rover
    // stays put although a real lander fixes it.
    let from = rover.len();
    let lander = node(
        &[
            "lander",
            "--zenoh-config",
            role("lander").to_str().unwrap(),
            "--connect",
            &p,
            "--duration",
            "60",
        ],
        &dir.join("lander.log"),
    );
    let impostor = node(
        &[
            "ground",
            "--zenoh-config",
            role("lander").to_str().unwrap(),
            "--connect",
            &p,
            "--duration",
            "8",
        ],
        &dir.join("impostor.log"),
    );
    wait_for("the impostor's refusals", Duration::from_secs(15), || {
        rover.unauthorized() > Some(refused + 3)
    });
    std::thread::sleep(Duration::from_secs(4));
    assert_eq!(
        rover.drives_since(from),
        0,
        "the rover drove on a path from the wrong role"
    );
    let refused_impostor = rover.unauthorized().unwrap() - refused;
    drop(impostor);

    // The same ground node with its own credentials: the rover drives.
    let from = rover.len();
    let _ground = node(
        &[
            "ground",
            "--zenoh-config",
            role("ground").to_str().unwrap(),
            "--connect",
            &p,
            "--duration",
            "30",
        ],
        &dir.join("ground.log"),
    );
    wait_for(
        "the rover driving on ground's path",
        Duration::from_secs(25),
        || rover.drives_since(from) >= 5,
    );
    eprintln!(
        "impostor ground: {refused_impostor} publications refused, no drive; real ground: \
         the rover drives"
    );
    drop(lander);
    drop(rover_process);
    let _ = std::fs::remove_dir_all(&dir);
}
