//! Who may join the bus and what each may publish: mutual TLS between every pair of nodes and
//! Zenoh's access control on the certificates' names, configured by one Zenoh configuration
//! file per node.
//!
//! On an open bus any process that reaches the network can publish a goal, a path or an
//! actuator command, and the rover obeys. A secured bus closes that in two layers, both Zenoh's
//! own:
//! - **authentication**: every link is TLS with certificates on both sides
//!   (`transport/link/tls`, `enable_mtls`), each node's signed by the set's certificate
//!   authority with the node's role as its common name, and only TLS links are allowed
//!   (`transport/link/protocols`), so a process without such a certificate never gets a link
//!   and both ends of every link know the other's role;
//! - **authorization** (`access_control`): every node's session admits a publication only
//!   from the roles allowed to publish that key ([`Grant`]); everything else is refused at the
//!   receiver, before it reaches a node.
//!
//! [`CredentialSet::generate`] makes a development set: a certificate authority, a key and
//! certificate per role, and one Zenoh JSON5 file per role ([`CredentialSet::write`]) with the
//! same access-control section in each. A node loads its role's file with
//! [`crate::transport::BusConfig::with_zenoh_config`]; the file is Zenoh's documented format, so
//! an operator can read and edit the rules as in any Zenoh deployment.
//!
//! Refused publications are counted by [`RefusalCounter`], a `tracing` layer that listens to
//! the decisions of Zenoh's access-control interceptor; the runtime puts the count in every
//! health report its process sends ([`crate::Health::packets_unauthorized`]).
//!
//! Peer mode: every node checks what reaches it directly. Through a Zenoh router the router is
//! the one that sees the senders' certificates, and it needs the same section.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// A role and the keys it may publish.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grant {
    /// The role, which is also the common name of its certificate (`[a-z0-9-]`, 1-32
    /// characters).
    pub role: String,
    /// The keys (Zenoh key expressions) it may publish; empty for a role that only listens.
    pub publish: Vec<String>,
}

impl Grant {
    /// A role allowed to publish `keys`.
    pub fn new(role: &str, keys: &[&str]) -> Self {
        Self {
            role: role.to_owned(),
            publish: keys.iter().map(|k| (*k).to_owned()).collect(),
        }
    }
}

/// What can go wrong making or writing a credential set.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SecurityError {
    /// A role name a certificate's common name or a file name cannot carry as is.
    #[error("invalid role {0:?}: use 1-32 characters of a-z, 0-9 and '-'")]
    InvalidRole(String),
    /// Two grants for one role.
    #[error("role {0:?} is granted twice")]
    DuplicateRole(String),
    /// Making a key or a certificate.
    #[error("making the certificates: {0}")]
    Certificate(String),
    /// Writing a file.
    #[error("writing {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

/// One role's key and certificate (PEM).
#[derive(Debug, Clone)]
struct Identity {
    key_pem: String,
    certificate_pem: String,
}

/// A development credential set: a certificate authority, each role's key and certificate, and
/// the access-control rules.
#[derive(Debug, Clone)]
pub struct CredentialSet {
    grants: Vec<Grant>,
    authority_pem: String,
    identities: Vec<Identity>,
    subscribe: String,
}

/// The name of a set's certificate authority ([`CredentialSet::write`]).
pub const AUTHORITY_FILE: &str = "ca.pem";

/// The host names a development certificate is valid for (name checks are off on a
/// development set's links, see [`CredentialSet::node_config`]).
const DEVELOPMENT_NAMES: [&str; 2] = ["localhost", "127.0.0.1"];

impl CredentialSet {
    /// A set for `grants`: a fresh certificate authority (ECDSA P-256) and a fresh key and
    /// certificate per role, signed by it, its common name the role. Every role may subscribe
    /// to `subscribe` (a key expression such as `visnav/**`).
    pub fn generate(grants: &[Grant], subscribe: &str) -> Result<Self, SecurityError> {
        use rcgen::{
            BasicConstraints, CertificateParams, DnType, ExtendedKeyUsagePurpose, IsCa, Issuer,
            KeyPair, KeyUsagePurpose,
        };
        let mut seen = std::collections::HashSet::new();
        for g in grants {
            let ok = (1..=32).contains(&g.role.len())
                && g.role
                    .bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-');
            if !ok {
                return Err(SecurityError::InvalidRole(g.role.clone()));
            }
            if !seen.insert(g.role.clone()) {
                return Err(SecurityError::DuplicateRole(g.role.clone()));
            }
        }
        let cert = |e: rcgen::Error| SecurityError::Certificate(e.to_string());
        let authority_key = KeyPair::generate().map_err(cert)?;
        let mut authority = CertificateParams::new(Vec::<String>::new()).map_err(cert)?;
        authority
            .distinguished_name
            .push(DnType::CommonName, "VisNav development authority");
        authority.is_ca = IsCa::Ca(BasicConstraints::Constrained(0));
        authority.key_usages = vec![KeyUsagePurpose::KeyCertSign, KeyUsagePurpose::CrlSign];
        let authority_pem = authority.self_signed(&authority_key).map_err(cert)?.pem();
        let issuer = Issuer::new(authority, &authority_key);
        let mut identities = Vec::new();
        for g in grants {
            let key = KeyPair::generate().map_err(cert)?;
            let names: Vec<String> = DEVELOPMENT_NAMES.iter().map(|n| (*n).to_owned()).collect();
            let mut params = CertificateParams::new(names).map_err(cert)?;
            params.distinguished_name.push(DnType::CommonName, &g.role);
            params.key_usages = vec![KeyUsagePurpose::DigitalSignature];
            params.extended_key_usages = vec![
                ExtendedKeyUsagePurpose::ServerAuth,
                ExtendedKeyUsagePurpose::ClientAuth,
            ];
            let certificate = params.signed_by(&key, &issuer).map_err(cert)?;
            identities.push(Identity {
                key_pem: key.serialize_pem(),
                certificate_pem: certificate.pem(),
            });
        }
        Ok(Self {
            grants: grants.to_vec(),
            authority_pem,
            identities,
            subscribe: subscribe.to_owned(),
        })
    }

    /// The roles, in the order granted.
    pub fn roles(&self) -> impl Iterator<Item = &str> {
        self.grants.iter().map(|g| g.role.as_str())
    }

    /// The Zenoh `access_control` section every node of the set carries: default deny; each
    /// role may publish its grants' keys into this session (ingress puts); every role may
    /// subscribe to the set's key expression, and this session may send it everything it
    /// publishes (egress) and subscribe to it.
    ///
    /// Each role is one subject (its certificate's common name) with one policy, so Zenoh
    /// decides each message once for it: [`RefusalCounter`] counts those decisions.
    pub fn access_control(&self) -> serde_json::Value {
        use serde_json::json;
        let mut rules = vec![
            json!({"id": "subscribe", "messages": ["declare_subscriber"],
                   "flows": ["ingress", "egress"], "permission": "allow",
                   "key_exprs": [self.subscribe]}),
            json!({"id": "send", "messages": ["put"], "flows": ["egress"],
                   "permission": "allow", "key_exprs": [self.subscribe]}),
        ];
        let mut subjects = Vec::new();
        let mut policies = Vec::new();
        for g in &self.grants {
            let mut granted = vec!["subscribe".to_owned(), "send".to_owned()];
            if !g.publish.is_empty() {
                let id = format!("publish-{}", g.role);
                rules.push(json!({"id": id, "messages": ["put"], "flows": ["ingress"],
                                  "permission": "allow", "key_exprs": g.publish}));
                granted.push(id);
            }
            subjects.push(json!({"id": g.role, "cert_common_names": [g.role]}));
            policies.push(json!({"id": g.role, "rules": granted, "subjects": [g.role]}));
        }
        json!({
            "enabled": true,
            "default_permission": "deny",
            "rules": rules,
            "subjects": subjects,
            "policies": policies,
        })
    }

    /// The Zenoh configuration (JSON5) of `role`'s nodes, its key and certificate in `dir` (as
    /// [`Self::write`] names them): TLS links only, certificates on both sides checked against
    /// the set's authority, and the access-control section. Host names are not checked on
    /// connecting (`verify_name_on_connect: false`): the peer's identity is its role, from its
    /// certificate. `None` for a role not in the set.
    pub fn node_config(&self, role: &str, dir: &Path) -> Option<String> {
        self.grants.iter().position(|g| g.role == role)?;
        let file = |name: String| dir.join(name).to_string_lossy().into_owned();
        let (key, certificate) = (file(format!("{role}-key.pem")), file(format!("{role}.pem")));
        let config = serde_json::json!({
            "transport": {"link": {
                "protocols": ["tls"],
                "tls": {
                    "root_ca_certificate": file(AUTHORITY_FILE.to_owned()),
                    "enable_mtls": true,
                    "listen_private_key": key,
                    "listen_certificate": certificate,
                    "connect_private_key": key,
                    "connect_certificate": certificate,
                    "verify_name_on_connect": false,
                },
            }},
            "access_control": self.access_control(),
        });
        let body = serde_json::to_string_pretty(&config).unwrap_or_default();
        Some(format!(
            "// VisNav development credentials for role `{role}`: Zenoh configuration \
             (JSON5).\n// Made by `visnav bus credentials`; the access control is the same in \
             every role's file.\n{body}\n"
        ))
    }

    /// Writes the set into `dir` (created if missing): [`AUTHORITY_FILE`], and per role
    /// `{role}.pem`, `{role}-key.pem` and `{role}.json5`, the keys readable by their owner
    /// only. The authority's own key is not kept: to add a role, make a new set. Returns the
    /// role files written.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, SecurityError> {
        let werr = |path: &Path| {
            let path = path.to_path_buf();
            move |source| SecurityError::Write { path, source }
        };
        std::fs::create_dir_all(dir).map_err(werr(dir))?;
        let dir = std::fs::canonicalize(dir).map_err(werr(dir))?;
        let authority = dir.join(AUTHORITY_FILE);
        std::fs::write(&authority, &self.authority_pem).map_err(werr(&authority))?;
        let mut written = Vec::new();
        for (role, identity) in self.roles().zip(&self.identities) {
            let certificate = dir.join(format!("{role}.pem"));
            std::fs::write(&certificate, &identity.certificate_pem).map_err(werr(&certificate))?;
            let key = dir.join(format!("{role}-key.pem"));
            write_private(&key, &identity.key_pem).map_err(werr(&key))?;
            let path = dir.join(format!("{role}.json5"));
            let text = self.node_config(role, &dir).unwrap_or_default();
            std::fs::write(&path, text).map_err(werr(&path))?;
            written.push(path);
        }
        Ok(written)
    }
}

/// Writes `text` to `path`, readable and writable by its owner only (Unix).
fn write_private(path: &Path, text: &str) -> std::io::Result<()> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create(true).truncate(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.mode(0o600);
    }
    use std::io::Write as _;
    options.open(path)?.write_all(text.as_bytes())
}

/// Publications refused by Zenoh's access control in this process so far.
static REFUSED_PUTS: AtomicU64 = AtomicU64::new(0);

/// Publications this process's Zenoh sessions refused at ingress (a sender whose role may not
/// publish the key) since the process started; 0 unless a [`RefusalCounter`] is installed.
pub fn refused_publications() -> u64 {
    REFUSED_PUTS.load(Ordering::Relaxed)
}

/// The `tracing` target of Zenoh's access-control interceptor.
pub const ACL_TARGET: &str = "zenoh::net::routing::interceptor::access_control";

/// A `tracing` layer that counts Zenoh's access-control refusals of incoming publications.
///
/// Zenoh decides each publication in its interceptor and reports the decision as a trace event
/// (`... is unauthorized to Put (ingress) on KEY`), and counts nothing it exposes. This layer
/// enables only that target at trace level (see [`RefusalCounter::layer`]), so nothing else
/// gets more verbose, and counts the refusals into [`refused_publications`].
///
/// Zenoh also decides a key once when it first learns it, to cache the answer (an event
/// `caching permissions for KEY` followed by one decision per message type, Put among them, on
/// the same thread); that decision is not a packet and is not counted. Decisions are made once
/// per message because each role is a single subject ([`CredentialSet::access_control`]).
/// Zenoh 1.10's wording; `tests/bus_security.rs` of the `visnav` crate checks the count exactly.
#[derive(Debug, Clone, Copy, Default)]
pub struct RefusalCounter;

impl RefusalCounter {
    /// The counter with its filter (Zenoh's access-control events only), ready to add to a
    /// `tracing_subscriber` registry next to the process's own formatting layer.
    pub fn layer<S>() -> impl tracing_subscriber::Layer<S>
    where
        S: tracing::Subscriber + for<'a> tracing_subscriber::registry::LookupSpan<'a>,
    {
        use tracing_subscriber::Layer as _;
        RefusalCounter.with_filter(
            tracing_subscriber::filter::Targets::new()
                .with_target(ACL_TARGET, tracing::Level::TRACE),
        )
    }
}

impl<S: tracing::Subscriber> tracing_subscriber::Layer<S> for RefusalCounter {
    fn on_event(&self, event: &tracing::Event<'_>, _: tracing_subscriber::layer::Context<'_, S>) {
        if !event.metadata().target().starts_with(ACL_TARGET) {
            return;
        }
        let mut visitor = Decision::Other;
        event.record(&mut visitor);
        match visitor {
            Decision::Caching => CACHING.set(true),
            Decision::Put { refused } => {
                // The first Put decision after `caching permissions` is the cache's own.
                if !CACHING.replace(false) && refused {
                    REFUSED_PUTS.fetch_add(1, Ordering::Relaxed);
                }
            }
            Decision::Other => {}
        }
    }
}

std::thread_local! {
    /// Whether Zenoh is filling its permission cache on this thread (see [`RefusalCounter`]).
    static CACHING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// What one access-control event says.
enum Decision {
    /// `ACL (ingress): caching permissions for KEY`.
    Caching,
    /// A decision on an incoming publication.
    Put {
        /// Refused.
        refused: bool,
    },
    /// Anything else.
    Other,
}

impl tracing::field::Visit for Decision {
    fn record_debug(&mut self, field: &tracing::field::Field, value: &dyn std::fmt::Debug) {
        if field.name() != "message" {
            return;
        }
        let text = format!("{value:?}");
        *self = if text.starts_with("ACL (ingress): caching permissions") {
            Decision::Caching
        } else if text.contains(" to Put (ingress) on ") {
            Decision::Put {
                refused: text.contains("is unauthorized to"),
            }
        } else {
            Decision::Other
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set() -> CredentialSet {
        CredentialSet::generate(
            &[
                Grant::new("ground", &["visnav/lander/rover1/goal"]),
                Grant::new("monitor", &[]),
            ],
            "visnav/**",
        )
        .unwrap()
    }

    #[test]
    fn every_role_has_its_own_key_and_a_certificate_named_for_it() {
        let (a, b) = (set(), set());
        assert_eq!(a.identities.len(), 2);
        assert_ne!(a.identities[0].key_pem, a.identities[1].key_pem);
        assert_ne!(a.identities[0].key_pem, b.identities[0].key_pem);
        assert_ne!(a.authority_pem, b.authority_pem);
        for i in &a.identities {
            assert!(i.key_pem.starts_with("-----BEGIN PRIVATE KEY-----"));
            assert!(i.certificate_pem.starts_with("-----BEGIN CERTIFICATE-----"));
        }
        let config = a.node_config("ground", Path::new("/keys")).unwrap();
        assert!(config.contains("\"/keys/ground-key.pem\""), "{config}");
        assert!(a.node_config("nobody", Path::new("/keys")).is_none());
    }

    #[test]
    fn bad_roles_are_refused() {
        for bad in ["", "Ground", "a:b", "x\ny", &"r".repeat(33)] {
            let e = CredentialSet::generate(&[Grant::new(bad, &[])], "visnav/**");
            assert!(matches!(e, Err(SecurityError::InvalidRole(_))), "{bad:?}");
        }
        let twice = [Grant::new("a", &[]), Grant::new("a", &[])];
        assert!(matches!(
            CredentialSet::generate(&twice, "visnav/**"),
            Err(SecurityError::DuplicateRole(_))
        ));
    }

    #[test]
    fn a_listening_role_gets_no_publish_policy() {
        let acl = set().access_control();
        let rules = |i: usize| acl["policies"][i]["rules"].as_array().unwrap().len();
        assert_eq!((rules(0), rules(1)), (3, 2));
        assert_eq!(acl["policies"][1]["subjects"][0], "monitor");
        assert_eq!(acl["default_permission"], "deny");
    }
}
