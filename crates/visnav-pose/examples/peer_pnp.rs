//! Times visnav-pose's PnP on the inputs that `tools/peer/peer_pnp.py` wrote, for the
//! side-by-side comparison with OpenCV's `solvePnP`.
//!
//! ```text
//! cargo run --release -p visnav-pose --example peer_pnp -- DIR
//! ```
//!
//! Reads `DIR/inputs.json` (`{"camera": {...}, "sets": [{"name", "object", "image_px"}]}`)
//! and prints one JSON object per set and method:
//! `{"set", "method": "epnp" | "solve_pnp", "n", "ns_per_call", "rms_px", "rvec", "tvec"}`.

#[path = "../../../tools/peer/peer_harness.rs"]
#[allow(dead_code, reason = "each peer driver uses part of the shared harness")]
mod peer_harness;
use peer_harness::{Res, camera, f64s, time};
use serde_json::{Value, json};

use visnav_pose::pnp::{PnpConfig, epnp, solve_pnp};

fn arrays<const N: usize>(v: &Value) -> Res<Vec<[f64; N]>> {
    v.as_array()
        .ok_or("expected an array")?
        .iter()
        .map(|p| {
            f64s(p)?
                .try_into()
                .map_err(|_| format!("expected {N} numbers").into())
        })
        .collect()
}

fn main() -> Res<()> {
    let dir = std::env::args().nth(1).ok_or("usage: peer_pnp DIR")?;
    let input: Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{dir}/inputs.json"))?)?;
    let cam = camera(&input["camera"])?;
    let repeats = input["repeats"].as_u64().unwrap_or(7) as usize;
    let calls = input["calls"].as_u64().unwrap_or(200) as usize;
    let cfg = PnpConfig::default();
    for set in input["sets"].as_array().ok_or("sets")? {
        let name = set["name"].as_str().ok_or("name")?;
        let obj = arrays::<3>(&set["object"])?;
        let img = arrays::<2>(&set["image_px"])?;
        let e = epnp(&cam, &obj, &img)?;
        let s = solve_pnp(&cam, &obj, &img, &cfg)?;
        let te = time(repeats, calls, || epnp(&cam, &obj, &img));
        let ts = time(repeats, calls, || solve_pnp(&cam, &obj, &img, &cfg));
        for (method, sol, t) in [("epnp", e, te), ("solve_pnp", s, ts)] {
            println!(
                "{}",
                json!({"set": name, "method": method, "n": obj.len(), "ns_per_call": t,
                       "rms_px": sol.rms_px, "iterations": sol.iterations,
                       "rvec": sol.rvec.as_slice(), "tvec": sol.tvec.as_slice()})
            );
        }
    }
    Ok(())
}
