//! Helpers of the tests over a real Zenoh transport on loopback.
#![allow(clippy::unwrap_used, reason = "test helpers")]

/// A loopback port free now.
pub fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}
