//! The lander mission's nodes as separate `visnav node` processes over Zenoh on loopback,
//! and the faults issue 6 says they must survive:
//! - the lander process killed (SIGKILL) and restarted: the rover stops on its first tick after
//!   the last fix turned stale (0.8 s; 0.85-0.9 s after the fix on an idle machine) and resumes
//!   after the restart; the killed lander's recording keeps every fix it sent;
//! - a flood of junk and foreign packets from a misbehaving node: bounded queues, the rover's
//!   memory does not grow, the junk is counted;
//! - a network partition between lander and rover (a TCP proxy on the link that cuts it and
//!   refuses connections): the rover stops the same way, resumes when the link heals;
//! - the rover's real-time recording replays identically through `visnav replay`.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;
use support::{free_port, wait_for};
use visnav_bus::node::{Clock, Input, SystemClock, recorded_inputs, recorded_outputs};
use visnav_bus::{Actuation, Message};
use visnav_io::recording::read_recording;
use visnav_missions::lander::topics;

/// The process tests share the machine's two cores: one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("visnav-proc-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn node(args: &[&str], log: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_visnav"))
        .arg("node")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(std::fs::File::create(log).unwrap())
        .spawn()
        .unwrap()
}

/// The rover's drive commands so far: (time, driving?).
fn commands(rover: &Path) -> Vec<(u64, bool)> {
    let Ok(rec) = read_recording(rover) else {
        return vec![];
    };
    recorded_outputs(&rec)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|(t, o)| match o.message {
            Message::ActuatorCommand(c) if o.topic == topics::COMMAND => {
                Some((t, matches!(c.actuation, Actuation::Drive { .. })))
            }
            _ => None,
        })
        .collect()
}

/// Fixes the rover received: (time received, time of validity).
fn fixes_received(rover: &Path) -> Vec<(u64, u64)> {
    let rec = read_recording(rover).unwrap();
    recorded_inputs(&rec)
        .unwrap()
        .into_iter()
        .filter_map(|(t, i)| match i {
            Input::Message {
                topic,
                message: Message::PoseFix(f),
                ..
            } if topic == topics::FIX => Some((t, f.time_of_validity_ns)),
            _ => None,
        })
        .collect()
}

fn driving_since(rover: &Path, since_ns: u64, seconds: f64) -> bool {
    commands(rover)
        .iter()
        .filter(|(t, d)| *t > since_ns && *d)
        .count() as f64
        >= seconds * 10.0
}

/// The resident memory of process `pid`, kB. Panics when it cannot be read: a probe that
/// read 0 would pass any bound.
fn rss_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status"))
        .unwrap_or_else(|e| panic!("cannot read /proc/{pid}/status: {e}"));
    let kb: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or_else(|| panic!("no VmRSS in /proc/{pid}/status:\n{status}"));
    assert!(kb > 0, "process {pid} reports no resident memory");
    kb
}

fn stats_line(child: Child) -> serde_json::Value {
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "node exited with {}", out.status);
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.lines().last().unwrap_or("{}")).unwrap()
}

/// How long after an outage begins a packet already on its way may still arrive, ns.
const IN_FLIGHT_NS: u64 = 300_000_000;

/// The supervisor's staleness limit, as the rover node runs it.
const MAX_FIX_AGE_NS: u64 = 800_000_000;

/// After an outage that began at `cut_ns`: checks the rover's safety rule exactly on its own
/// recording, whatever the machine's load, and returns the wall-clock figure.
///
/// The rule (`visnav_control::supervisor`): a command issued when the newest fix the rover has
/// received is older than the staleness limit is a stop. Every command in the recording is
/// checked against the fixes recorded before it, and the first command after the last
/// pre-outage fix turned stale must be a stop. How long after the fix that was in wall-clock
/// time depends on when the scheduler ran the rover's 10 Hz tick (0.85-0.9 s on an idle
/// machine, 1.4 s seen on a loaded 2-core CI machine), so that figure is reported, not bounded
/// tighter than the tick gap the recording shows. Returns (seconds from the last fix's time of
/// validity to the stop, the longest gap between the rover's commands around it).
fn stop_after_outage(rover: &Path, cut_ns: u64) -> (f64, f64) {
    let rec = read_recording(rover).unwrap();
    let fixes = fixes_received(rover);
    let commands: Vec<(u64, bool)> = recorded_outputs(&rec)
        .unwrap()
        .into_iter()
        .filter_map(|(_, o)| match o.message {
            Message::ActuatorCommand(c) if o.topic == topics::COMMAND => {
                Some((c.issued_ns, matches!(c.actuation, Actuation::Drive { .. })))
            }
            _ => None,
        })
        .collect();
    // The rule, on every command.
    let mut drove_stale = 0;
    for &(issued, drive) in &commands {
        let newest = fixes
            .iter()
            .filter(|(t, _)| *t <= issued)
            .map(|(_, tov)| *tov)
            .max();
        if drive && newest.is_none_or(|tov| issued.saturating_sub(tov) > MAX_FIX_AGE_NS) {
            drove_stale += 1;
        }
    }
    assert_eq!(drove_stale, 0, "drive commands issued on a stale fix");
    // A fix already on its way when the outage began may still arrive just after it (the
    // same allowance the partition test gives the link): the rover rightly drives on it.
    let last = fixes
        .iter()
        .filter(|(t, _)| *t < cut_ns + IN_FLIGHT_NS)
        .map(|(_, tov)| *tov)
        .max()
        .expect("fixes before the outage");
    let stale_at = last + MAX_FIX_AGE_NS;
    let first_stale = commands
        .iter()
        .position(|(t, _)| *t > stale_at)
        .expect("commands after the fix went stale");
    assert!(
        !commands[first_stale].1,
        "the rover's first command after its fix went stale was not a stop"
    );
    let stop = commands[first_stale].0;
    let window = commands
        .iter()
        .filter(|(t, _)| *t + 2_000_000_000 > last && *t < stop + 1_000_000_000)
        .map(|(t, _)| *t)
        .collect::<Vec<_>>();
    let gap = window.windows(2).map(|w| w[1] - w[0]).max().unwrap_or(0);
    ((stop - last) as f64 * 1e-9, gap as f64 * 1e-9)
}

#[test]
fn lander_killed_and_restarted_and_a_flood_the_rover_stops_resumes_and_loses_nothing() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = scratch("kill");
    let r = free_port().to_string();
    let rover_file = dir.join("rover/rover.mcap");
    let rover = node(
        &[
            "rover",
            "--listen",
            &r,
            "--duration",
            "40",
            "--record",
            dir.join("rover").to_str().unwrap(),
        ],
        &dir.join("rover.log"),
    );
    std::thread::sleep(Duration::from_millis(500));
    let ground = node(
        &[
            "ground",
            "--connect",
            &r,
            "--duration",
            "40",
            "--record",
            dir.join("ground").to_str().unwrap(),
        ],
        &dir.join("ground.log"),
    );
    let mut lander = node(
        // Killed below; the duration only bounds it if the test fails before the kill.
        &[
            "lander",
            "--connect",
            &r,
            "--duration",
            "40",
            "--record",
            dir.join("lander1").to_str().unwrap(),
        ],
        &dir.join("lander1.log"),
    );
    wait_for("the rover to drive 3 s", Duration::from_secs(25), || {
        driving_since(&rover_file, 0, 3.0)
    });

    // A misbehaving node floods the fix topic: junk bytes and valid packets of the wrong kind.
    let rss_before = rss_kb(rover.id());
    {
        use visnav_bus::transport::{Bus, BusConfig};
        let bus = Bus::open(
            &BusConfig::loopback(0, &[r.parse().unwrap()]),
            visnav_bus::NodeId(99),
        )
        .unwrap();
        let mut p = bus.publisher(topics::FIX).unwrap();
        std::thread::sleep(Duration::from_millis(300));
        let junk = Message::Telemetry(visnav_bus::canonical::telemetry());
        for i in 0..3000u32 {
            p.send_raw(&i.to_le_bytes().repeat(9)).unwrap();
            p.send(&junk).unwrap();
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    let rss_after = rss_kb(rover.id());

    // The lander dies.
    std::thread::sleep(Duration::from_secs(1));
    lander.kill().unwrap();
    lander.wait().unwrap();
    let kill_ns = SystemClock.now_ns();
    std::thread::sleep(Duration::from_secs(3));
    let restart_ns = SystemClock.now_ns();
    let lander2 = node(
        &[
            "lander",
            "--connect",
            &r,
            "--duration",
            "14",
            "--record",
            dir.join("lander2").to_str().unwrap(),
        ],
        &dir.join("lander2.log"),
    );
    wait_for(
        "the rover to drive again after the restart",
        Duration::from_secs(20),
        || driving_since(&rover_file, restart_ns, 1.0),
    );
    let rover_stats = stats_line(rover);
    stats_line(ground);
    stats_line(lander2);

    // Stopped on its first tick after the fix went stale, resumed after the restart.
    let (stopped_after, tick_gap) = stop_after_outage(&rover_file, kill_ns);
    eprintln!(
        "kill: stopped {stopped_after:.3} s after the last fix (longest tick gap \
         {tick_gap:.3} s); flood: {rover_stats}; rover RSS {rss_before} -> {rss_after} kB"
    );
    let resumed = commands(&rover_file)
        .into_iter()
        .find(|(t, d)| *t > restart_ns && *d)
        .unwrap()
        .0;
    assert!(
        (resumed - restart_ns) as f64 * 1e-9 < 15.0,
        "resumed {} s after the restart",
        (resumed - restart_ns) as f64 * 1e-9
    );

    // Nothing the killed lander recorded is lost: every fix the rover got from it is in its
    // recording, which reads back although the process died mid-file.
    let lander1 = read_recording(dir.join("lander1/lander.mcap")).unwrap();
    let sent: Vec<u64> = recorded_outputs(&lander1)
        .unwrap()
        .into_iter()
        .filter_map(|(_, o)| match o.message {
            Message::PoseFix(f) => Some(f.time_of_validity_ns),
            _ => None,
        })
        .collect();
    let got: Vec<u64> = fixes_received(&rover_file)
        .into_iter()
        .filter(|(t, _)| *t < kill_ns)
        .map(|(_, tov)| tov)
        .collect();
    assert!(got.len() >= 5, "{} fixes before the kill", got.len());
    for tov in &got {
        assert!(
            sent.contains(tov),
            "fix {tov} missing from the lander's recording"
        );
    }

    // The flood: counted, bounded. 3000 junk packets and 3000 Telemetry packets went to the
    // fix topic; the rover's subscriber keeps 64 packets (node.rs), so some are dropped
    // unseen, and only the junk is malformed.
    let rejected = rover_stats["rejected"].as_u64().unwrap();
    assert!((1..=3000).contains(&rejected), "{rover_stats}");
    let rec = read_recording(&rover_file).unwrap();
    let last_health = recorded_outputs(&rec)
        .unwrap()
        .into_iter()
        .filter_map(|(_, o)| match o.message {
            Message::Health(h) if o.topic == topics::ROVER_HEALTH => Some(h),
            _ => None,
        })
        .next_back()
        .expect("the rover's health reports");
    // Every Telemetry packet that reached the rover on the fix topic is in its recording, and
    // with the ones it knows it missed (gaps in node 99's sequence) there are at most 3000.
    let foreign = recorded_inputs(&rec)
        .unwrap()
        .into_iter()
        .filter(|(_, i)| {
            matches!(
                i,
                Input::Message {
                    topic,
                    message: Message::Telemetry(_),
                    ..
                } if topic == topics::FIX
            )
        })
        .count() as u64;
    let missed = rover_stats["missed"].as_u64().unwrap();
    assert!(
        foreign >= 1,
        "no Telemetry reached the rover: {rover_stats}"
    );
    assert!(
        foreign <= 3000,
        "{foreign} Telemetry packets from 3000 sent"
    );
    let refused = rover_stats["refused"].as_u64().unwrap();
    eprintln!(
        "flood: {rejected} junk packets rejected, {foreign} Telemetry packets delivered on the \
         fix topic, {refused} inputs refused, {missed} packets known missed, of 3000 + 3000 \
         sent; the rover's last health: {} refused",
        last_health.packets_rejected
    );
    // Every Telemetry packet on the fix topic was refused by the rover, and counted in its
    // health as in the process's counters.
    assert_eq!(refused, foreign, "{rover_stats}");
    assert_eq!(last_health.packets_rejected, refused, "{last_health:?}");
    assert!(
        rss_after < rss_before + 30_000,
        "rover memory grew from {rss_before} kB to {rss_after} kB"
    );

    // The rover's real-time recording replays identically.
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .arg("replay")
        .arg(&rover_file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{} {}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A TCP proxy whose link can be cut: while down it closes every connection and refuses new
/// ones (what a radio link going out of range looks like to TCP).
fn proxy(listen: TcpListener, to: u16, up: Arc<AtomicBool>) {
    std::thread::spawn(move || {
        for client in listen.incoming().flatten() {
            if !up.load(Ordering::SeqCst) {
                continue; // dropped: refused
            }
            let Ok(server) = TcpStream::connect(("127.0.0.1", to)) else {
                continue;
            };
            for (mut a, mut b) in [
                (client.try_clone().unwrap(), server.try_clone().unwrap()),
                (server, client),
            ] {
                let up = up.clone();
                std::thread::spawn(move || {
                    a.set_read_timeout(Some(Duration::from_millis(50))).unwrap();
                    let mut buf = [0u8; 16384];
                    loop {
                        if !up.load(Ordering::SeqCst) {
                            let _ = a.shutdown(std::net::Shutdown::Both);
                            let _ = b.shutdown(std::net::Shutdown::Both);
                            return;
                        }
                        match a.read(&mut buf) {
                            Ok(0) => return,
                            Ok(n) => {
                                if b.write_all(&buf[..n]).is_err() {
                                    return;
                                }
                            }
                            Err(e)
                                if matches!(
                                    e.kind(),
                                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                                ) => {}
                            Err(_) => return,
                        }
                    }
                });
            }
        }
    });
}

#[test]
fn a_partition_between_lander_and_rover_stops_the_rover_until_the_link_heals() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = scratch("partition");
    let r = free_port();
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let p = listener.local_addr().unwrap().port().to_string();
    let up = Arc::new(AtomicBool::new(true));
    proxy(listener, r, up.clone());
    let rover_file = dir.join("rover/rover.mcap");
    let rs = r.to_string();
    let rover = node(
        &[
            "rover",
            "--listen",
            &rs,
            "--duration",
            "32",
            "--record",
            dir.join("rover").to_str().unwrap(),
        ],
        &dir.join("rover.log"),
    );
    std::thread::sleep(Duration::from_millis(500));
    let ground = node(
        &["ground", "--connect", &rs, "--duration", "32"],
        &dir.join("ground.log"),
    );
    // The lander reaches the rover only through the proxy.
    let lander = node(
        &["lander", "--connect", &p, "--duration", "32"],
        &dir.join("lander.log"),
    );
    wait_for("the rover to drive 3 s", Duration::from_secs(25), || {
        driving_since(&rover_file, 0, 3.0)
    });
    up.store(false, Ordering::SeqCst);
    let cut_ns = SystemClock.now_ns();
    std::thread::sleep(Duration::from_secs(3));
    // Nothing reaches the rover from the lander while the link is down.
    let during: Vec<_> = fixes_received(&rover_file)
        .into_iter()
        .filter(|(t, _)| *t > cut_ns + IN_FLIGHT_NS)
        .collect();
    assert!(
        during.is_empty(),
        "{} fixes through a cut link",
        during.len()
    );
    up.store(true, Ordering::SeqCst);
    let heal_ns = SystemClock.now_ns();
    wait_for(
        "the rover to drive again after the link healed",
        Duration::from_secs(20),
        || driving_since(&rover_file, heal_ns, 1.0),
    );
    stats_line(rover);
    stats_line(ground);
    stats_line(lander);
    let (stopped_after, tick_gap) = stop_after_outage(&rover_file, cut_ns);
    let resumed = commands(&rover_file)
        .into_iter()
        .find(|(t, d)| *t > heal_ns && *d)
        .map_or(f64::NAN, |(t, _)| (t - heal_ns) as f64 * 1e-9);
    eprintln!(
        "partition: stopped {stopped_after:.3} s after the last fix (longest tick gap \
         {tick_gap:.3} s), resumed {resumed:.2} s after the link healed"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn demo_distributed_runs_the_traverse_as_processes_and_gets_there() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = scratch("demo");
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .args(["demo", "--distributed", "--json", "--record"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(String::from_utf8_lossy(&out.stdout).trim()).unwrap();
    // A healthy run logs no ERROR (the node processes' stderr is the demo's).
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("ERROR"), "{stderr}");
    let t = &v["missions"]["lander_traverse"];
    assert_eq!(t["arrived"], true, "{v}");
    assert!(t["traverse_fixes"].as_u64().unwrap() >= 60, "{v}");
    assert!(t["min_hazard_clearance_m"].as_f64().unwrap() > 0.2, "{v}");
    // Every process recorded, and the records replay.
    for node in ["ground", "lander", "rover", "vehicle"] {
        let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
            .arg("replay")
            .arg(dir.join(format!("{node}.mcap")))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{node}: {}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
