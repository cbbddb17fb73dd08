//! AFL++ entry point: `visnav-fuzz-afl TARGET` runs the visnav-fuzz body `TARGET` in AFL's
//! persistent loop (see `visnav_fuzz::TARGETS` for the names).

fn main() {
    let name = std::env::args().nth(1).unwrap_or_default();
    let Some(target) = visnav_fuzz::target(&name) else {
        let names: Vec<&str> = visnav_fuzz::TARGETS.iter().map(|t| t.name).collect();
        eprintln!("usage: visnav-fuzz-afl TARGET, one of {}", names.join(", "));
        std::process::exit(2);
    };
    afl::fuzz!(|data: &[u8]| {
        (target.body)(data);
    });
}
