#![allow(clippy::unwrap_used)]
use visnav_detect::chessboard::*;
use visnav_image::load_gray_u8;
#[test]
fn dump() {
    let mut out = String::new();
    for side in ["left", "right"] {
        for i in 1..=14 {
            let f = format!("{side}{i:02}.jpg");
            let img = load_gray_u8(format!(
                "/work/shared/realdata/opencv_stereo_chessboard_9x6/{f}"
            ))
            .unwrap();
            let c = find_corners(
                &img,
                PatternSize { cols: 9, rows: 6 },
                &ChessboardConfig::default(),
            )
            .unwrap();
            let v: Vec<[f64; 2]> = c
                .map(|c| c.iter().map(|p| [p.x, p.y]).collect())
                .unwrap_or_default();
            out += &format!("{f} {}\n", serde_json::to_string(&v).unwrap());
        }
    }
    std::fs::write("/tmp/dbg/ours.txt", out).unwrap();
}
