//! `visnav bus credentials`: a development credential set for the secured bus.

use anyhow::Result;
use std::path::PathBuf;

/// `visnav bus` subcommands.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Make a development certificate set in DIR: a certificate authority (`ca.pem`), a key
    /// and certificate per role (ground, lander, rover, dock-sensor, dock-control, and
    /// monitor, which only listens; `ROLE.pem`, `ROLE-key.pem`, the role as common name), and
    /// `ROLE.json5` per role: Zenoh configuration files for mutual TLS and the access-control
    /// rules (each role may publish only its own keys; the rover's drive commands only from the
    /// rover's process). Run each node with its role's file: `visnav node rover
    /// --zenoh-config DIR/rover.json5`. Prints the files as JSON.
    #[command(
        after_help = "Every link is TLS with a certificate on both sides: a process \
    without one signed by the set's authority gets no link; one with another role's \
    certificate is refused every publication its role may not make, and each node's health \
    reports count those refusals (packets_unauthorized). The keys are readable by their owner \
    only and the authority's key is not kept: for development and tests. A deployment keeps \
    each role's files on its own machine."
    )]
    Credentials {
        /// Where to write the set (created if missing; existing files are replaced).
        #[arg(long)]
        out: PathBuf,
    },
}

/// The roles of VisNav's missions and the keys each may publish; `monitor` listens only.
#[cfg(feature = "zenoh")]
pub fn grants() -> Vec<visnav_bus::security::Grant> {
    use visnav_missions::{dock, lander};
    let mut grants: Vec<visnav_bus::security::Grant> = lander::topics::PUBLISHERS
        .iter()
        .chain(dock::topics::PUBLISHERS)
        .map(|(role, keys)| visnav_bus::security::Grant::new(role, keys))
        .collect();
    grants.push(visnav_bus::security::Grant::new("monitor", &[]));
    grants
}

/// Runs `visnav bus`.
pub fn run(command: Command) -> Result<()> {
    match command {
        Command::Credentials { out } => credentials(&out),
    }
}

#[cfg(feature = "zenoh")]
fn credentials(out: &std::path::Path) -> Result<()> {
    use visnav_bus::security::{AUTHORITY_FILE, CredentialSet};
    let set = CredentialSet::generate(&grants(), "visnav/**")?;
    let files = set.write(out)?;
    let roles: serde_json::Map<String, serde_json::Value> = set
        .roles()
        .zip(&files)
        .map(|(r, f)| (r.to_owned(), f.display().to_string().into()))
        .collect();
    println!(
        "{}",
        serde_json::json!({
            "authority": out.join(AUTHORITY_FILE).display().to_string(),
            "roles": roles,
        })
    );
    Ok(())
}

#[cfg(not(feature = "zenoh"))]
fn credentials(_out: &std::path::Path) -> Result<()> {
    anyhow::bail!(
        "this visnav was built without the Zenoh transport; rebuild with \
         `cargo build --release -p visnav --features zenoh`"
    )
}
