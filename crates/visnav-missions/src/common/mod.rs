//! What several missions share: report plots, fault injection's windows and marks, and the
//! test for a frame that repeats the last. (Health reports and packet counters are the
//! runtime's: `visnav_bus::node::Bookkeeping`.)

pub mod faults;
pub mod plot;

/// Tells a frame that repeats the one before it exactly. A real sensor's noise never does; a
/// camera that stopped and goes on delivering its last image does.
#[derive(Debug, Clone, Default)]
pub struct RepeatedFrames {
    size: (u32, u32),
    previous: Vec<u8>,
}

impl RepeatedFrames {
    /// Whether `image` repeats the previous frame pixel for pixel; remembers it for the next.
    pub fn repeats(&mut self, image: &visnav_image::ImageView<'_, u8>) -> bool {
        let same = self.size == image.size()
            && image
                .rows()
                .zip(self.previous.chunks_exact(image.row_len().max(1)))
                .all(|(a, b)| a == b);
        if !same {
            self.size = image.size();
            self.previous.clear();
            for row in image.rows() {
                self.previous.extend_from_slice(row);
            }
        }
        same
    }
}
