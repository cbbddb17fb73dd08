#![allow(clippy::unwrap_used)]
use visnav_detect::chessboard::*;
use visnav_image::load_gray_u8;
#[test]
fn dump() {
    let files: Vec<String> = std::env::var("FILES").unwrap().split(',').map(String::from).collect();
    for f in files {
        let img = load_gray_u8(format!("/work/shared/realdata/opencv_stereo_chessboard_9x6/{f}")).unwrap();
        let sig: f64 = std::env::var("SIG").map(|s| s.parse().unwrap()).unwrap_or(2.0);
        for refiner in [Refiner::None, Refiner::Saddle(SaddleConfig{sigma_px: sig, ..Default::default()})] {
            let c = find_corners(&img, PatternSize{cols:9,rows:6}, &ChessboardConfig{refiner, ..Default::default()}).unwrap();
            let v: Vec<[f64;2]> = c.map(|c| c.iter().map(|p| [p.x,p.y]).collect()).unwrap_or_default();
            println!("{f} {}", serde_json::to_string(&v).unwrap());
        }
    }
}
#[test]
fn save_decoded() {
    let img = load_gray_u8("/work/shared/realdata/opencv_stereo_chessboard_9x6/left01.jpg").unwrap();
    visnav_image::save_u8("/tmp/left01_rust.png", &img.view()).unwrap();
}
