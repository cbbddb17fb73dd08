//! Recordings: what a node receives and sends, in MCAP (the robotics log format, readable by
//! Foxglove and the `mcap` tools).
//!
//! [`Recorder`] writes messages (opaque bytes with a topic, a schema name and two timestamps)
//! into chunks and ends a chunk every [`RecorderOptions::flush_every`] messages, writing it
//! through to the operating system. A process killed at any moment leaves a file whose
//! complete chunks [`read_recording`] still returns: a crash loses at most the messages of
//! the chunk being filled. [`read_recording`] reads complete and truncated files alike and
//! says which it was.
//!
//! ```
//! use visnav_io::recording::{Recorder, RecorderOptions, read_recording};
//! let path = std::env::temp_dir().join(format!("visnav-doc-{}.mcap", std::process::id()));
//! let mut rec = Recorder::create(&path, RecorderOptions::default())?;
//! let fixes = rec.channel("/lander/fix", "visnav.PoseFix", "visnav-bus")?;
//! rec.write(fixes, 1_000, 1_000, b"\x01\x02")?;
//! rec.finish()?;
//! let back = read_recording(&path)?;
//! assert!(back.complete && back.messages[0].data == b"\x01\x02");
//! # std::fs::remove_file(&path).ok();
//! # Ok::<(), visnav_io::recording::RecordingError>(())
//! ```

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// What can go wrong with a recording.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecordingError {
    /// The file could not be created, opened or read.
    #[error("{path}: {source}")]
    Os {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The MCAP library refused a write or found the file malformed from its start.
    #[error("{path}: MCAP: {message}")]
    Mcap {
        /// The file.
        path: PathBuf,
        /// What it said.
        message: String,
    },
    /// A channel id this recorder did not hand out.
    #[error("unknown channel {0}")]
    UnknownChannel(u16),
    /// Settings that cannot work.
    #[error("invalid recorder option: {0}")]
    InvalidOption(&'static str),
}

/// Recorder settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RecorderOptions {
    /// End the chunk and write it through to the OS after this many messages (the most a
    /// crash can lose).
    pub flush_every: usize,
    /// Also end a chunk when it reaches this many bytes.
    pub chunk_size_bytes: u64,
}

impl Default for RecorderOptions {
    fn default() -> Self {
        Self {
            flush_every: 32,
            chunk_size_bytes: 256 * 1024,
        }
    }
}

/// A channel of a recording, as [`Recorder::channel`] returns it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ChannelId(u16);

/// Writes an MCAP recording.
pub struct Recorder {
    path: PathBuf,
    writer: Option<mcap::Writer<BufWriter<File>>>,
    options: RecorderOptions,
    channels: Vec<u16>,
    sequence: u32,
    since_flush: usize,
    written: u64,
}

impl std::fmt::Debug for Recorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder")
            .field("path", &self.path)
            .field("written", &self.written)
            .finish()
    }
}

/// What a finished recording holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RecordingSummary {
    /// Messages written.
    pub messages: u64,
    /// Channels.
    pub channels: usize,
}

fn mcap_err(path: &Path, e: impl std::fmt::Display) -> RecordingError {
    RecordingError::Mcap {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

impl Recorder {
    /// Creates (or truncates) `path`.
    pub fn create(
        path: impl AsRef<Path>,
        options: RecorderOptions,
    ) -> Result<Self, RecordingError> {
        let path = path.as_ref().to_path_buf();
        if options.flush_every == 0 || options.chunk_size_bytes == 0 {
            return Err(RecordingError::InvalidOption(
                "flush_every and chunk_size_bytes must be > 0",
            ));
        }
        let file = File::create(&path).map_err(|source| RecordingError::Os {
            path: path.clone(),
            source,
        })?;
        let writer = mcap::WriteOptions::new()
            .compression(None)
            .chunk_size(Some(options.chunk_size_bytes))
            .profile("visnav")
            .create(BufWriter::new(file))
            .map_err(|e| mcap_err(&path, e))?;
        Ok(Self {
            path,
            writer: Some(writer),
            options,
            channels: Vec::new(),
            sequence: 0,
            since_flush: 0,
            written: 0,
        })
    }

    fn writer(&mut self) -> Result<&mut mcap::Writer<BufWriter<File>>, RecordingError> {
        let path = self.path.clone();
        self.writer
            .as_mut()
            .ok_or_else(|| mcap_err(&path, "recorder already finished"))
    }

    /// Adds a channel: a topic (`/lander/fix`), the schema's name (the message type) and the
    /// message encoding (how the bytes are encoded).
    pub fn channel(
        &mut self,
        topic: &str,
        schema_name: &str,
        encoding: &str,
    ) -> Result<ChannelId, RecordingError> {
        let path = self.path.clone();
        let w = self.writer()?;
        let schema = w
            .add_schema(schema_name, "", &[])
            .map_err(|e| mcap_err(&path, e))?;
        let id = w
            .add_channel(schema, topic, encoding, &BTreeMap::new())
            .map_err(|e| mcap_err(&path, e))?;
        self.channels.push(id);
        Ok(ChannelId(id))
    }

    /// Writes one message. `log_time_ns`: when it was recorded; `publish_time_ns`: when its
    /// sender published it (both on the injected clock).
    pub fn write(
        &mut self,
        channel: ChannelId,
        log_time_ns: u64,
        publish_time_ns: u64,
        data: &[u8],
    ) -> Result<(), RecordingError> {
        if !self.channels.contains(&channel.0) {
            return Err(RecordingError::UnknownChannel(channel.0));
        }
        let path = self.path.clone();
        let header = mcap::records::MessageHeader {
            channel_id: channel.0,
            sequence: self.sequence,
            log_time: log_time_ns,
            publish_time: publish_time_ns,
        };
        self.sequence = self.sequence.wrapping_add(1);
        self.writer()?
            .write_to_known_channel(&header, data)
            .map_err(|e| mcap_err(&path, e))?;
        self.written += 1;
        self.since_flush += 1;
        if self.since_flush >= self.options.flush_every {
            self.flush()?;
        }
        Ok(())
    }

    /// Ends the current chunk and writes everything through to the OS.
    pub fn flush(&mut self) -> Result<(), RecordingError> {
        let path = self.path.clone();
        self.writer()?.flush().map_err(|e| mcap_err(&path, e))?;
        self.since_flush = 0;
        Ok(())
    }

    /// Writes the summary and footer and closes the file.
    pub fn finish(mut self) -> Result<RecordingSummary, RecordingError> {
        let path = self.path.clone();
        if let Some(mut w) = self.writer.take() {
            w.finish().map_err(|e| mcap_err(&path, e))?;
        }
        Ok(RecordingSummary {
            messages: self.written,
            channels: self.channels.len(),
        })
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        // An unfinished recorder (an error path, a panic elsewhere) still closes its file
        // properly; the error, if any, has nobody to go to.
        if let Some(mut w) = self.writer.take() {
            let _ = w.finish();
        }
    }
}

/// One recorded message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RecordedMessage {
    /// The channel's topic.
    pub topic: String,
    /// The channel's schema name.
    pub schema_name: String,
    /// The recorder's sequence number.
    pub sequence: u32,
    /// Recording time, ns.
    pub log_time_ns: u64,
    /// Publication time, ns.
    pub publish_time_ns: u64,
    /// The bytes.
    pub data: Vec<u8>,
}

/// A recording read back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Recording {
    /// Every message that could be read, in file order.
    pub messages: Vec<RecordedMessage>,
    /// The file ended properly (footer and closing magic); false for a recording cut short.
    pub complete: bool,
    /// Why reading stopped early, for an incomplete file.
    pub stopped_because: Option<String>,
}

/// Reads a recording, complete or cut short by a crash: every message of every complete chunk.
pub fn read_recording(path: impl AsRef<Path>) -> Result<Recording, RecordingError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|source| RecordingError::Os {
        path: path.to_path_buf(),
        source,
    })?;
    parse_recording(&bytes, path)
}

/// [`read_recording`] on the bytes of a recording already in memory; `path` only names them in
/// errors.
///
/// # Errors
/// [`RecordingError::Mcap`] for bytes that are not an MCAP file.
pub fn parse_recording(bytes: &[u8], path: &Path) -> Result<Recording, RecordingError> {
    if bytes.len() < 8 || &bytes[..8] != mcap::MAGIC {
        return Err(mcap_err(path, "not an MCAP file (no magic at the start)"));
    }
    let mut complete = bytes.len() >= 16 && &bytes[bytes.len() - 8..] == mcap::MAGIC;
    let mut messages = Vec::new();
    let mut stopped_because = None;
    // The mcap reader panics (an integer underflow) on a chunk whose records overrun it, so
    // such a chunk and what follows are cut off here and reported as damage.
    let readable = match first_damaged_chunk(bytes) {
        Some(damage) => {
            complete = false;
            stopped_because = Some(damage.reason);
            bytes.get(..damage.offset).unwrap_or(bytes)
        }
        None => bytes,
    };
    // MessageStream reads linearly and needs no summary, so a truncated file yields what
    // precedes the cut. For a complete file it also validates the end.
    let stream = match mcap::MessageStream::new(readable) {
        Ok(s) => s,
        Err(e) => return Err(mcap_err(path, e)),
    };
    for m in stream {
        match m {
            Ok(m) => messages.push(RecordedMessage {
                topic: m.channel.topic.clone(),
                schema_name: m
                    .channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
                sequence: m.sequence,
                log_time_ns: m.log_time,
                publish_time_ns: m.publish_time,
                data: m.data.into_owned(),
            }),
            Err(e) => {
                // Damage found above is the reason; the reader's error is its consequence.
                stopped_because.get_or_insert_with(|| e.to_string());
                break;
            }
        }
    }
    let complete = complete && stopped_because.is_none();
    Ok(Recording {
        messages,
        complete,
        stopped_because,
    })
}

/// Where a damaged chunk starts, and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Damage {
    offset: usize,
    reason: String,
}

/// Whether the attachment record whose body is `bytes[content..end]` holds what its fields say:
/// log and create times (8 + 8), name and media type (each a `u32` length and the bytes), the
/// data length (`u64`), the data and a CRC (4).
fn attachment_fits(bytes: &[u8], content: usize, end: usize) -> bool {
    let string_end = |at: usize| -> Option<usize> {
        let len = usize::try_from(le_u32(bytes, at)?).ok()?;
        at.checked_add(4)?.checked_add(len)
    };
    let fits = || -> Option<bool> {
        let name_end = string_end(content.checked_add(16)?)?;
        let media_end = string_end(name_end)?;
        let data_len = usize::try_from(le_u64(bytes, media_end)?).ok()?;
        let crc_end = media_end
            .checked_add(8)?
            .checked_add(data_len)?
            .checked_add(4)?;
        Some(crc_end <= end)
    };
    fits().unwrap_or(false)
}

/// Little-endian `u64` at `at`, if the bytes are there.
fn le_u64(bytes: &[u8], at: usize) -> Option<u64> {
    let b: [u8; 8] = bytes.get(at..at.checked_add(8)?)?.try_into().ok()?;
    Some(u64::from_le_bytes(b))
}

/// Little-endian `u32` at `at`, if the bytes are there.
fn le_u32(bytes: &[u8], at: usize) -> Option<u32> {
    let b: [u8; 4] = bytes.get(at..at.checked_add(4)?)?.try_into().ok()?;
    Some(u32::from_le_bytes(b))
}

/// The first uncompressed chunk whose records do not tile its records section exactly.
///
/// Walks the top-level records (opcode `u8`, length `u64`, content) after the magic; in each
/// Chunk record (opcode 0x06: start and end times `u64`, uncompressed size `u64`, CRC `u32`,
/// compression string, records byte array) walks the inner records. A cut-short file ends the
/// walk without damage: the reader reports cuts itself. Compressed chunks (never written by
/// [`Recorder`]) are left to the reader.
fn first_damaged_chunk(bytes: &[u8]) -> Option<Damage> {
    const CHUNK: u8 = 0x06;
    const ATTACHMENT: u8 = 0x09;
    const HEADER: usize = 9;
    let mut at = mcap::MAGIC.len();
    while let (Some(&opcode), Some(len)) = (bytes.get(at), le_u64(bytes, at + 1)) {
        let content = at + HEADER;
        // A length no file of this size can hold is damage, not a cut: the mcap reader
        // overflows on it (`9 + len`, found by fuzzing, regressions/recording/).
        let end = match usize::try_from(len)
            .ok()
            .and_then(|l| content.checked_add(l))
        {
            Some(end) if len <= bytes.len() as u64 => end,
            _ => {
                return Some(Damage {
                    offset: at,
                    reason: format!(
                        "the record at byte {at} claims {len} bytes, more than the file holds"
                    ),
                });
            }
        };
        if end > bytes.len() {
            // A chunk cut by the end of the file: the reader underflows on its records
            // (found by fuzzing, regressions/recording/), and none of its messages can be
            // read anyway, so the file ends before it.
            if opcode == CHUNK {
                return Some(Damage {
                    offset: at,
                    reason: format!("the file ends inside the chunk at byte {at} (cut short)"),
                });
            }
            return None;
        }
        // The reader slices an attachment's body by its own lengths without checking them
        // against the record (a panic, found by fuzzing, regressions/recording/).
        if opcode == ATTACHMENT && !attachment_fits(bytes, content, end) {
            return Some(Damage {
                offset: at,
                reason: format!("the attachment at byte {at} is damaged (its lengths overrun it)"),
            });
        }
        if opcode == CHUNK {
            let damaged = |what: &str| Damage {
                offset: at,
                reason: format!("the chunk at byte {at} is damaged ({what})"),
            };
            let compression_len = le_u32(bytes, content + 28)? as usize;
            if compression_len > 0 {
                at = end;
                continue;
            }
            let records_len_at = content + 32 + compression_len;
            let records_len = le_u64(bytes, records_len_at).and_then(|n| usize::try_from(n).ok());
            let records = records_len_at + 8;
            let records_end = match records_len.and_then(|n| records.checked_add(n)) {
                Some(e) if e <= end => e,
                _ => return Some(damaged("its records overrun it")),
            };
            let mut inner = records;
            while inner < records_end {
                let next = le_u64(bytes, inner + 1)
                    .and_then(|l| usize::try_from(l).ok())
                    .and_then(|l| (inner + HEADER).checked_add(l));
                match next {
                    Some(n) if n <= records_end => inner = n,
                    _ => return Some(damaged("a record overruns the chunk")),
                }
            }
        }
        at = end;
    }
    None
}
