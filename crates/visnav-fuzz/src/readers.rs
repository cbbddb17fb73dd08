//! The bodies for the readers of files, devices and peers.

use std::path::Path;
use std::time::Instant;

use visnav_bus::crc32::crc32;
use visnav_io::markerboard::{self, BoardState, MarkerPosition, Ring};
use visnav_io::source::{PixelFormat, SequenceManifest, SetsManifest, gray_from_buffer};
use visnav_io::{filestorage, mavlink::MavlinkConfig, mavlink::TelemetryDecoder};

use crate::Input;

/// Image files from bytes (every loader), and camera buffers in every pixel format.
///
/// Invariant: an 8-bit image that decodes, encoded as PNG and decoded again, is the same image.
pub fn image(data: &[u8]) {
    let name = Path::new("fuzz");
    if let Ok(img) = visnav_image::decode_u8(data, name)
        && let Ok(png) = visnav_image::encode_png_u8(&img.view())
    {
        let again = visnav_image::decode_u8(&png, name);
        assert!(
            again.as_ref().is_ok_and(|a| *a == img),
            "PNG round trip changed the image: {again:?}"
        );
    }
    let _ = visnav_image::decode_u16(data, name);
    let _ = visnav_image::decode_gray_u8(data, name);

    // The same bytes as a camera buffer: format, size and stride from the first bytes.
    let mut input = Input::new(data);
    let format = PixelFormat::ALL
        .get(usize::from(input.u8()) % PixelFormat::ALL.len())
        .copied()
        .unwrap_or(PixelFormat::Grey);
    let width = u32::from(input.u8() % 80);
    let height = u32::from(input.u8() % 80);
    let stride_bytes = usize::from(input.u16() % 512);
    let bytes = input.rest();
    let Ok(mut dst) = visnav_image::Image::new(1, 1, 1) else {
        return;
    };
    if gray_from_buffer(format, width, height, stride_bytes, bytes, &mut dst).is_ok() {
        assert_eq!(
            dst.size(),
            (width, height),
            "{format:?} buffer decoded to another size"
        );
    }
}

/// OpenCV FileStorage (YAML and XML, told apart by content) as camera and stereo
/// calibrations, and ROS camera_info. Bytes that are not UTF-8 are read with U+FFFD in their
/// place, so every input reaches the parsers.
///
/// Invariants: a document written back as YAML reads back as the same document; written as
/// XML it reads back, and the second round trip changes nothing.
pub fn calibration(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let path = Path::new("fuzz.yml");
    if let Ok(doc) = filestorage::parse_named(&text, path) {
        let _ = visnav_io::camera_from_document(&doc);
        let _ = visnav_io::stereo_from_document(&doc);
        // YAML says what each node is, so what it writes reads back as the same document
        // (compared as the text written again: NaN, which files may hold, is not equal to
        // itself in the tree).
        if let Ok(written) = doc.to_string(filestorage::Format::Yaml) {
            let again = filestorage::parse_named(&written, path)
                .and_then(|d| d.to_string(filestorage::Format::Yaml));
            assert!(
                again.as_ref().is_ok_and(|a| *a == written),
                "YAML round trip changed the document:\n{written}\n{again:?}"
            );
        }
        // XML does not (an empty list, an empty map and an empty string are all `<a></a>`; a
        // one-element list reads as its element, as in OpenCV): what it writes reads back,
        // and from then on stays the same.
        if let Ok(written) = doc.to_string(filestorage::Format::Xml) {
            let once = filestorage::parse_named(&written, path)
                .and_then(|d| d.to_string(filestorage::Format::Xml));
            let twice = once.as_ref().ok().map(|w| {
                filestorage::parse_named(w, path)
                    .and_then(|d| d.to_string(filestorage::Format::Xml))
                    .ok()
            });
            assert!(
                once.is_ok() && twice == Some(once.as_ref().ok().cloned()),
                "XML round trip does not settle:\n{written}\n{once:?}\n{twice:?}"
            );
        }
    }
    let _ = visnav_io::parse_ros_camera_info(&text);
}

/// The sets and sequence manifests and the simulator's scenario files (JSON), all three on
/// every input (invalid UTF-8 replaced, as for [`calibration`]).
///
/// Invariant: a scenario that parses, written as JSON, parses back equal.
pub fn manifests(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let _ = SetsManifest::parse(&text, Path::new("dir/sets.json"));
    let _ = SequenceManifest::parse(&text, Path::new("dir/sequence.json"));
    if let Ok(scenario) = visnav_sim::scenario::Scenario::from_json(&text)
        && let Ok(json) = serde_json::to_string(&scenario)
    {
        let again = visnav_sim::scenario::Scenario::from_json(&json);
        assert!(
            again.as_ref().is_ok_and(|a| *a == scenario),
            "scenario JSON round trip changed it:\n{json}\n{again:?}"
        );
    }
}

/// The marker board's firmware loop: every byte decoded and applied, as the board (and its
/// emulator) does.
///
/// Invariants: a byte decodes exactly when it is a command byte, and encodes back to itself;
/// the commands a state reports bring a dark board to that state; LED levels are in 0..1.
pub fn markerboard(data: &[u8]) {
    let mut state = BoardState::default();
    for &byte in data {
        match markerboard::decode(byte) {
            Ok(command) => {
                assert!(markerboard::is_command_byte(byte), "{byte:#04x} decoded");
                assert_eq!(markerboard::encode(command), byte, "{command:?}");
                state = state.apply(command);
            }
            Err(_) => assert!(!markerboard::is_command_byte(byte), "{byte:#04x} refused"),
        }
    }
    let replayed = state
        .commands()
        .into_iter()
        .fold(BoardState::default(), BoardState::apply);
    assert_eq!(replayed, state, "commands() does not rebuild the state");
    for position in (0..3).filter_map(MarkerPosition::from_index) {
        for ring in [Ring::Inner, Ring::Outer] {
            let level = state.led_level(position, ring);
            assert!(
                (0.0..=1.0).contains(&level),
                "{position:?} {ring:?}: {level}"
            );
        }
    }
}

/// Bus packets: the bytes as a packet (and as the start of a stream of them), then the bytes
/// after the first as the payload of a packet whose header and CRC are right (its kind the
/// first byte), so that the payload decoders are reached too.
///
/// Invariant: a packet that decodes encodes back to the same bytes (the format has one
/// encoding per message).
pub fn bus_packet(data: &[u8]) {
    let _ = visnav_bus::decode(data);
    if let Ok((_, used)) = visnav_bus::decode_prefix(data) {
        assert!(
            used <= data.len(),
            "decode_prefix took {used} of {} bytes",
            data.len()
        );
    }
    let mut input = Input::new(data);
    let kind = input.u8();
    let payload = input.rest();
    let payload = payload
        .get(..payload.len().min(visnav_bus::MAX_PAYLOAD_LEN))
        .unwrap_or(payload);
    let mut packet = Vec::with_capacity(visnav_bus::HEADER_LEN + payload.len() + 4);
    packet.extend_from_slice(&visnav_bus::MAGIC);
    packet.push(visnav_bus::FORMAT_VERSION);
    packet.push(kind);
    packet.extend_from_slice(&7u32.to_le_bytes());
    packet.extend_from_slice(&3u16.to_le_bytes());
    packet.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    packet.extend_from_slice(payload);
    let crc = crc32(&packet);
    packet.extend_from_slice(&crc.to_le_bytes());
    if let Ok(envelope) = visnav_bus::decode(&packet) {
        let again =
            visnav_bus::encode_to_vec(&envelope.message, envelope.sequence, envelope.sender);
        assert!(
            again.as_ref().is_ok_and(|a| *a == packet),
            "{:?} re-encodes differently: {again:?}",
            envelope.message
        );
    }
}

/// MCAP recordings, complete or cut short.
///
/// Invariant: a recording read as complete gives no reason for stopping early.
pub fn recording(data: &[u8]) {
    if let Ok(rec) = visnav_io::recording::parse_recording(data, Path::new("fuzz.mcap")) {
        assert!(
            !rec.complete || rec.stopped_because.is_none(),
            "complete, yet stopped because {:?}",
            rec.stopped_because
        );
    }
}

/// The MAVLink byte stream from a vehicle, through the client's own decoding.
///
/// Invariant: the frames' bytes are some of the bytes received.
pub fn mavlink(data: &[u8]) {
    let mut decoder = TelemetryDecoder::new(MavlinkConfig::default());
    decoder.feed(data, Instant::now());
    let stats = decoder.stats();
    assert_eq!(stats.bytes_received, data.len() as u64);
    assert!(stats.frame_bytes <= stats.bytes_received, "{stats:?}");
    assert!(stats.undecodable_frames <= stats.frames, "{stats:?}");
}
