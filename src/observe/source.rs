//! Opening an input file: plain, gzip or zstd, told by its first bytes
//! (not its name), read as a stream with a count of the bytes read from
//! disk for a progress bar.

use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::ObserveError;

/// How a file is compressed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compression {
    /// Not at all.
    None,
    /// gzip (`.csv.gz`), members concatenated or not.
    Gzip,
    /// Zstandard (`.csv.zst`).
    Zstd,
}

impl Compression {
    /// The compression of a file that starts with `magic`.
    ///
    /// ```
    /// use fairway::observe::source::Compression;
    /// assert_eq!(Compression::of(&[0x1f, 0x8b, 8, 0]), Compression::Gzip);
    /// assert_eq!(Compression::of(&[0x28, 0xb5, 0x2f, 0xfd]), Compression::Zstd);
    /// assert_eq!(Compression::of(b"MMSI"), Compression::None);
    /// ```
    pub fn of(magic: &[u8]) -> Self {
        match magic {
            [0x1f, 0x8b, ..] => Self::Gzip,
            [0x28, 0xb5, 0x2f, 0xfd, ..] => Self::Zstd,
            _ => Self::None,
        }
    }
}

/// Counts the bytes read through it.
struct Counting<R> {
    inner: R,
    read: Arc<AtomicU64>,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read.fetch_add(n as u64, Ordering::Relaxed);
        Ok(n)
    }
}

/// An opened input: the decompressed text as a stream, the file's size and
/// a count of its bytes read so far.
pub struct Source {
    /// The decompressed text.
    pub reader: Box<dyn BufRead>,
    /// Size of the file on disk, bytes.
    pub file_bytes: u64,
    /// Bytes of the file read so far.
    pub bytes_read: Arc<AtomicU64>,
    /// How it is compressed.
    pub compression: Compression,
}

/// Opens `path` for streaming.
pub fn open(path: &Path) -> Result<Source, ObserveError> {
    let io = |e: std::io::Error| ObserveError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let mut file = File::open(path).map_err(io)?;
    let file_bytes = file.metadata().map_err(io)?.len();
    let mut magic = [0u8; 4];
    let mut got = 0;
    while got < magic.len() {
        match file.read(&mut magic[got..]).map_err(io)? {
            0 => break,
            n => got += n,
        }
    }
    let compression = Compression::of(&magic[..got]);
    let bytes_read = Arc::new(AtomicU64::new(got as u64));
    let counted = Counting {
        inner: file,
        read: bytes_read.clone(),
    };
    let raw = std::io::Cursor::new(magic[..got].to_vec()).chain(counted);
    const BUFFER: usize = 1 << 16;
    let reader: Box<dyn BufRead> = match compression {
        Compression::None => Box::new(BufReader::with_capacity(BUFFER, raw)),
        Compression::Gzip => Box::new(BufReader::with_capacity(
            BUFFER,
            flate2::read::MultiGzDecoder::new(BufReader::with_capacity(BUFFER, raw)),
        )),
        Compression::Zstd => {
            let decoder =
                ruzstd::decoding::StreamingDecoder::new(BufReader::with_capacity(BUFFER, raw))
                    .map_err(|e| ObserveError::Io {
                        path: path.display().to_string(),
                        message: format!("is not a valid zstd file: {e}"),
                    })?;
            Box::new(BufReader::with_capacity(BUFFER, decoder))
        }
    };
    Ok(Source {
        reader,
        file_bytes,
        bytes_read,
        compression,
    })
}
