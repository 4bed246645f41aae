//! Checkpoint files: a run's arguments and where it stood, so that `stbn resume` can
//! continue it to the bytes an uninterrupted run gives.
//!
//! Layout: the 8 bytes `STBNCKPT`, the format version (u32), the payload's length (u64) and
//! its CRC-32 (u32), all little-endian, then the payload: a [`RunCheckpoint`] in postcard's
//! serde encoding. Written atomically (a reader sees the previous checkpoint or the new one).

use std::io::{Seek, SeekFrom, Write};
use std::path::Path;

use serde::{Deserialize, Serialize};
use stbn_core::ResumeState;

use crate::{IoError, write_atomic};

/// The first bytes of every checkpoint file.
pub const CHECKPOINT_MAGIC: &[u8; 8] = b"STBNCKPT";

/// The version this build writes and reads.
pub const CHECKPOINT_VERSION: u32 = 1;

const HEADER: usize = 8 + 4 + 8 + 4;

/// What a checkpoint holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunCheckpoint {
    /// The run's working directory: relative paths in `args` are relative to it.
    pub cwd: String,
    /// The run's command line after the program name.
    pub args: Vec<String>,
    /// Where the run stood; `None` before its first state (a resume starts it again).
    pub state: Option<ResumeState>,
}

/// Writes `checkpoint` to `path`, replacing the previous one atomically. The payload is
/// streamed to the file (no second copy of the state in memory), then the header written.
pub fn write_checkpoint(path: &Path, checkpoint: &RunCheckpoint) -> Result<(), IoError> {
    write_atomic(path, |w| {
        let io = |e: std::io::Error| IoError::io(path, e);
        w.write_all(&[0; HEADER]).map_err(io)?;
        let mut sum = Summing {
            inner: &mut *w,
            crc: crc32fast::Hasher::new(),
            len: 0,
        };
        postcard::to_io(checkpoint, &mut sum)
            .map_err(|e| IoError::format(path, format!("cannot write the checkpoint: {e}")))?;
        let (len, crc) = (sum.len, sum.crc.finalize());
        let mut head = Vec::with_capacity(HEADER);
        head.extend_from_slice(CHECKPOINT_MAGIC);
        head.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
        head.extend_from_slice(&len.to_le_bytes());
        head.extend_from_slice(&crc.to_le_bytes());
        w.seek(SeekFrom::Start(0)).map_err(io)?;
        w.write_all(&head).map_err(io)
    })
}

/// A writer that counts and checksums what passes through it.
struct Summing<W> {
    inner: W,
    crc: crc32fast::Hasher,
    len: u64,
}

impl<W: Write> Write for Summing<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.crc.update(&buf[..n]);
        self.len += n as u64;
        Ok(n)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// Reads a checkpoint, refusing files above `memory_limit` bytes before reading them, and
/// truncated, damaged or foreign ones with a line saying which.
pub fn read_checkpoint(path: &Path, memory_limit: u64) -> Result<RunCheckpoint, IoError> {
    let meta = std::fs::metadata(path).map_err(|e| IoError::io(path, e))?;
    if !meta.is_file() {
        return Err(IoError::format(
            path,
            "is not a file; expected a checkpoint",
        ));
    }
    if meta.len() > memory_limit {
        return Err(IoError::format(
            path,
            format!(
                "checkpoint of {} bytes is above the memory limit of {memory_limit} bytes",
                meta.len()
            ),
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| IoError::io(path, e))?;
    let bad = |msg: String| Err(IoError::format(path, msg));
    if bytes.len() < HEADER || &bytes[..8] != CHECKPOINT_MAGIC {
        return bad("is not an stbn checkpoint (expected the bytes STBNCKPT first)".into());
    }
    let word = |at: usize, len: usize| -> u64 {
        let mut b = [0u8; 8];
        b[..len].copy_from_slice(&bytes[at..at + len]);
        u64::from_le_bytes(b)
    };
    let version = word(8, 4);
    if version != u64::from(CHECKPOINT_VERSION) {
        return bad(format!(
            "checkpoint version {version}; this stbn reads version {CHECKPOINT_VERSION}"
        ));
    }
    let (declared, crc) = (word(12, 8), word(20, 4) as u32);
    let payload = &bytes[HEADER..];
    if declared != payload.len() as u64 {
        return bad(format!(
            "checkpoint is truncated or padded: its header says {declared} bytes of state, \
             the file has {}",
            payload.len()
        ));
    }
    if crc32fast::hash(payload) != crc {
        return bad("checkpoint is damaged: its checksum does not match".into());
    }
    postcard::from_bytes(payload).or_else(|e| bad(format!("checkpoint is damaged: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use stbn_core::{Event, Flow, Observer, VoidAndClusterBuilder};

    fn state() -> ResumeState {
        struct First(Option<ResumeState>);
        impl Observer for First {
            fn event(&mut self, e: Event<'_>) -> Flow {
                if let Event::State(s) = e {
                    self.0 = Some(s);
                    return Flow::Cancel;
                }
                Flow::Continue
            }
            fn wants_state(&self) -> bool {
                true
            }
        }
        let cfg = VoidAndClusterBuilder::new(&[32, 32, 4]).build().unwrap();
        let mut first = First(None);
        let _ = cfg.generate(&mut first);
        first.0.expect("a state")
    }

    #[test]
    fn a_checkpoint_round_trips_and_damage_is_named() {
        let dir = std::env::temp_dir().join(format!("stbn-ckpt-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("run.ckpt");
        let c = RunCheckpoint {
            cwd: "/tmp".into(),
            args: vec!["generate".into(), "--size".into(), "32x32x4".into()],
            state: Some(state()),
        };
        write_checkpoint(&path, &c).unwrap();
        assert_eq!(read_checkpoint(&path, u64::MAX).unwrap(), c);
        let good = std::fs::read(&path).unwrap();
        let cases: Vec<(Vec<u8>, &str)> = vec![
            (good[..good.len() - 3].to_vec(), "truncated"),
            (b"PNG".to_vec(), "not an stbn checkpoint"),
            (
                {
                    let mut b = good.clone();
                    b[8] = 9;
                    b
                },
                "version 9",
            ),
            (
                {
                    let mut b = good.clone();
                    let at = b.len() / 2;
                    b[at] ^= 0x40;
                    b
                },
                "checksum",
            ),
        ];
        for (bytes, want) in cases {
            std::fs::write(&path, &bytes).unwrap();
            let e = read_checkpoint(&path, u64::MAX).unwrap_err().to_string();
            assert!(e.contains(want), "{e}");
        }
        std::fs::write(&path, &good).unwrap();
        let e = read_checkpoint(&path, 100).unwrap_err().to_string();
        assert!(e.contains("above the memory limit"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
