//! The lander's source from image files: the on/off sets of a `visnav localize stereo`
//! manifest.

use super::{LedStereoSource, StereoImages};
use anyhow::{Result, anyhow, bail};
use visnav_io::source::{OnOffSet, OnOffSetFiles};

/// On/off sets from image files: all LEDs lit gives a set's on frames, none its off frames.
#[derive(Debug)]
pub struct SetFiles {
    files: OnOffSetFiles,
    /// The set whose on frames were given and whose off frames come next.
    pending: Option<OnOffSet>,
    exhausted: bool,
}

impl SetFiles {
    /// The sets of a manifest.
    pub fn new(files: OnOffSetFiles) -> Self {
        Self {
            files,
            pending: None,
            exhausted: false,
        }
    }
}

impl LedStereoSource for SetFiles {
    fn describe(&self) -> String {
        "on/off image sets".to_owned()
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        match lit {
            [true, true, true] => {
                let Some(set) = self.files.next_set() else {
                    self.exhausted = true;
                    return Ok(None);
                };
                let set = set?;
                let on = [set.left_on.clone(), set.right_on.clone()];
                self.pending = Some(set);
                Ok(Some(on))
            }
            [false, false, false] => {
                let set = self
                    .pending
                    .take()
                    .ok_or_else(|| anyhow!("a dark frame was asked for before a lit one"))?;
                Ok(Some([set.left_off, set.right_off]))
            }
            _ => bail!("image sets hold all-lit and dark frames only; LEDs {lit:?} were asked for"),
        }
    }

    fn lights_leds_singly(&self) -> bool {
        false
    }

    fn exhausted(&self) -> bool {
        self.exhausted
    }

    fn set_brightness_for_range(&mut self, _range_m: f64) -> Result<()> {
        Ok(())
    }
}
