//! No input makes the readers panic: random bytes, and random mutations of valid files.

use proptest::prelude::*;
use std::path::Path;
use visnav_io::filestorage;

const YAML: &str = include_str!("data/opencv/mono.yml");
const XML: &str = include_str!("data/opencv/stereo.xml");
const MIXED: &str = include_str!("data/opencv/mixed.yml");
const ROS: &str = "image_width: 640\nimage_height: 480\ncamera_name: cam\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [600, 0, 320, 0, 600, 240, 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";

/// Runs every reader on the bytes; only the absence of a panic is checked. The readers take
/// text: bytes that are not UTF-8 are replaced by U+FFFD (as a file read lossily would be), so
/// every input reaches them; returning early on them tested almost nothing, since random
/// bytes are rarely UTF-8.
fn read_all(bytes: &[u8]) {
    let text = &*String::from_utf8_lossy(bytes);
    if let Ok(doc) = filestorage::parse_named(text, Path::new("fuzz")) {
        let _ = visnav_io::camera_from_document(&doc);
        let _ = visnav_io::stereo_from_document(&doc);
        // Whatever was read can be written back (or is refused with an error).
        let _ = doc.to_string(filestorage::Format::Yaml);
        let _ = doc.to_string(filestorage::Format::Xml);
    }
    let _ = visnav_io::parse_ros_camera_info(text);
}

#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, Vec<u8>),
    Replace(usize, u8),
    Truncate(usize),
}

fn apply(base: &str, edits: &[Edit]) -> Vec<u8> {
    let mut b = base.as_bytes().to_vec();
    for e in edits {
        let n = b.len().max(1);
        match e {
            Edit::Delete(at, len) => {
                let at = at % n;
                let end = (at + len).min(b.len());
                if at < end {
                    b.drain(at..end);
                }
            }
            Edit::Insert(at, bytes) => {
                let at = (at % n).min(b.len());
                b.splice(at..at, bytes.iter().copied());
            }
            Edit::Replace(at, v) => {
                if !b.is_empty() {
                    let at = at % b.len();
                    b[at] = *v;
                }
            }
            Edit::Truncate(at) => b.truncate(at % n),
        }
    }
    b
}

fn interesting_byte() -> impl Strategy<Value = u8> {
    prop_oneof![
        Just(b' '),
        Just(b'\n'),
        Just(b':'),
        Just(b'-'),
        Just(b'['),
        Just(b']'),
        Just(b'{'),
        Just(b'}'),
        Just(b','),
        Just(b'"'),
        Just(b'\''),
        Just(b'\\'),
        Just(b'#'),
        Just(b'!'),
        Just(b'<'),
        Just(b'>'),
        Just(b'/'),
        Just(b'&'),
        Just(b';'),
        Just(b'.'),
        Just(b'\t'),
        any::<u8>(),
    ]
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1usize..20).prop_map(|(a, l)| Edit::Delete(a, l)),
        (
            any::<usize>(),
            proptest::collection::vec(interesting_byte(), 1..6)
        )
            .prop_map(|(a, v)| Edit::Insert(a, v)),
        (any::<usize>(), interesting_byte()).prop_map(|(a, v)| Edit::Replace(a, v)),
        any::<usize>().prop_map(Edit::Truncate),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        read_all(&bytes);
    }

    #[test]
    fn random_text_never_panics(bytes in proptest::collection::vec(interesting_byte(), 0..256)) {
        read_all(&bytes);
    }

    #[test]
    fn mutated_yaml_never_panics(edits in proptest::collection::vec(edit(), 1..6)) {
        read_all(&apply(YAML, &edits));
    }

    #[test]
    fn mutated_xml_never_panics(edits in proptest::collection::vec(edit(), 1..6)) {
        read_all(&apply(XML, &edits));
    }

    #[test]
    fn mutated_mixed_never_panics(edits in proptest::collection::vec(edit(), 1..4)) {
        read_all(&apply(MIXED, &edits));
    }

    #[test]
    fn mutated_ros_never_panics(edits in proptest::collection::vec(edit(), 1..6)) {
        read_all(&apply(ROS, &edits));
    }
}
