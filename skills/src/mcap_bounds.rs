//! Reading an MCAP file with every size bounded. The `mcap` crate's chunk flattener trusts a
//! chunk's `uncompressed_size`, and the length of each record inside a decompressed chunk, and
//! allocates that much: a corrupted field (7e18 bytes at the top level, 5.6e14 inside a chunk,
//! both found by fuzzing) would abort the process instead of returning an error. So a scan checks
//! the top-level sizes against the bytes there are, and the records are read with the crate's
//! sans-io reader under a record length limit, which bounds the records inside chunks too.
//! Two more trusted fields, found by `cargo fuzz` (`fuzz/regressions/`): a record inside an
//! uncompressed chunk longer than the chunk (the reader's remaining count underflows: a panic
//! with overflow checks, records read past the chunk without), and a string's length (the
//! parser reserves it before reading: 2.16 GB for a channel's metadata). Both are checked here.

use std::path::Path;

use mcap::records::Record;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use crate::Error;

/// The MCAP magic at both ends of a file.
const MAGIC: &[u8; 8] = b"\x89MCAP0\r\n";
/// Opcode (1 byte) and record length (8 bytes).
const RECORD_PREFIX: usize = 9;
const OPCODE_FOOTER: u8 = 0x02;
const OPCODE_CHUNK: u8 = 0x06;
/// A chunk starts with message_start_time, message_end_time (8 bytes each), then
/// uncompressed_size (8 bytes).
const CHUNK_UNCOMPRESSED_SIZE_AT: usize = 16;
/// The most a chunk may expand by: zstd on our JSON messages stays far below (about 10×); the
/// bound only keeps a corrupted size from allocating without limit.
const MAX_CHUNK_EXPANSION: u64 = 1024;
/// The largest uncompressed chunk read, whatever its compressed size (1 GiB).
const MAX_CHUNK_BYTES: u64 = 1 << 30;

/// Checks the record lengths (a record running past the end: a truncated or corrupted file) and
/// chunk sizes of `bytes` (an MCAP file; `path` names it in errors). Structure beyond sizes (bad
/// opcodes, CRCs, a missing footer) is left to the reader, which reports it without allocating
/// by it.
///
/// # Errors
/// [`Error::McapRecordSize`] naming the record (index from 0, opcode, byte offset), the field
/// and its value against its limit.
/// The records of MCAP `bytes` with every size bounded (see the module), for readers of other
/// MCAP profiles (rosbag2's) that must not trust the sizes either.
pub fn bounded_records(bytes: &[u8], path: &Path) -> Result<Vec<Record<'static>>, Error> {
    check_record_sizes(bytes, path)?;
    read_records(bytes, path)
}

pub(crate) fn check_record_sizes(bytes: &[u8], path: &Path) -> Result<(), Error> {
    if !bytes.starts_with(MAGIC) {
        return Ok(());
    }
    let mut offset = MAGIC.len();
    let mut index = 0;
    while bytes.len() - offset >= RECORD_PREFIX {
        let opcode = bytes[offset];
        let length = u64_at(bytes, offset + 1);
        let content = offset + RECORD_PREFIX;
        let available = (bytes.len() - content) as u64;
        let too_large = |field: &'static str, value: u64, limit: u64| Error::McapRecordSize {
            path: path.to_owned(),
            index,
            opcode,
            offset: offset as u64,
            field,
            value,
            limit,
        };
        // A truncated file, or a corrupted length (the reader adds 9 to it unchecked).
        if length > available {
            return Err(too_large("record length", length, available));
        }
        // length ≤ available, a slice length: the cast is exact.
        let length = length as usize;
        if opcode == OPCODE_CHUNK && length >= CHUNK_UNCOMPRESSED_SIZE_AT + 8 {
            let uncompressed = u64_at(bytes, content + CHUNK_UNCOMPRESSED_SIZE_AT);
            let limit = (length as u64).saturating_mul(MAX_CHUNK_EXPANSION).min(MAX_CHUNK_BYTES);
            if uncompressed > limit {
                return Err(too_large("chunk uncompressed_size", uncompressed, limit));
            }
            if let Some((value, limit)) = overrun_in_uncompressed_chunk(&bytes[content..][..length])
            {
                return Err(too_large("record length inside the chunk", value, limit));
            }
        }
        if opcode == OPCODE_FOOTER {
            break;
        }
        offset = content + length;
        index += 1;
    }
    Ok(())
}

/// Every record of `bytes` (an MCAP file; `path` names it in errors), chunks flattened and their
/// CRCs checked, with no record longer than the file could expand to ([`MAX_CHUNK_EXPANSION`]
/// times its length, at most [`MAX_CHUNK_BYTES`]); call [`check_record_sizes`] first.
///
/// # Errors
/// A compression this build cannot read ([`Error::McapUnsupported`]); any other error of the
/// reader as [`Error::McapRecord`] naming the top-level record it was reading (a chunk whose
/// compressed data is corrupt, say), or [`Error::McapFormat`] when it was reading none.
pub(crate) fn read_records(bytes: &[u8], path: &Path) -> Result<Vec<Record<'static>>, Error> {
    let mut fed = 0;
    read_fed(bytes, &mut fed).map_err(|failure| {
        // The reader asks for a whole record before it decodes it, so the last byte fed lies
        // in the record it failed on.
        let record = fed.checked_sub(1).and_then(|last| record_at(bytes, last));
        let source = match failure {
            Failed::Reader(source) => source,
            Failed::String { value, limit } => {
                let (index, opcode, offset) = record.unwrap_or((0, 0, 0));
                return Error::McapRecordSize {
                    path: path.to_owned(),
                    index,
                    opcode,
                    offset: offset as u64,
                    field: "string length",
                    value,
                    limit,
                };
            }
        };
        match (source, record) {
            (mcap::McapError::UnsupportedCompression(compression), record) => {
                Error::McapUnsupported {
                    path: path.to_owned(),
                    compression,
                    offset: record.map_or(0, |r| r.2 as u64),
                }
            }
            (source, Some((index, opcode, offset))) => Error::McapRecord {
                path: path.to_owned(),
                index,
                opcode,
                offset: offset as u64,
                source,
            },
            (source, None) => Error::McapFormat { path: path.to_owned(), source },
        }
    })
}

/// The top-level record holding byte `position`: (index from 0, opcode, byte offset).
fn record_at(bytes: &[u8], position: usize) -> Option<(usize, u8, usize)> {
    if !bytes.starts_with(MAGIC) {
        return None;
    }
    let mut offset = MAGIC.len();
    let mut index = 0;
    while bytes.len() - offset >= RECORD_PREFIX {
        let opcode = bytes[offset];
        let length = usize::try_from(u64_at(bytes, offset + 1)).ok()?;
        let end = offset.checked_add(RECORD_PREFIX)?.checked_add(length)?;
        if (offset..end).contains(&position) {
            return Some((index, opcode, offset));
        }
        offset = end.min(bytes.len());
        index += 1;
    }
    None
}

/// Why [`read_fed`] stopped: the reader's error, or a string longer than its record.
enum Failed {
    Reader(mcap::McapError),
    String { value: u64, limit: u64 },
}

impl From<mcap::McapError> for Failed {
    fn from(error: mcap::McapError) -> Self {
        Failed::Reader(error)
    }
}

fn read_fed(bytes: &[u8], fed: &mut usize) -> Result<Vec<Record<'static>>, Failed> {
    let limit = (bytes.len() as u64).saturating_mul(MAX_CHUNK_EXPANSION).min(MAX_CHUNK_BYTES);
    let options = LinearReaderOptions::default()
        .with_validate_chunk_crcs(true)
        // At most 1 GiB: the cast is exact on every target with 64-bit or 32-bit usize.
        .with_record_length_limit(usize::try_from(limit).unwrap_or(usize::MAX));
    let mut reader = LinearReader::new_with_options(options);
    let mut records = Vec::new();
    while let Some(event) = reader.next_event() {
        match event? {
            LinearReadEvent::ReadRequest(wanted) => {
                let n = wanted.min(bytes.len() - *fed);
                reader.insert(n).copy_from_slice(&bytes[*fed..*fed + n]);
                reader.notify_read(n);
                *fed += n;
            }
            LinearReadEvent::Record { data, opcode } => {
                if let Some((value, limit)) = overlong_string(opcode, data) {
                    return Err(Failed::String { value, limit });
                }
                records.push(mcap::parse_record(opcode, data)?.into_owned());
            }
        }
    }
    Ok(records)
}

/// In a chunk record's `content` stored uncompressed (its compression the empty string), the
/// first record whose prefix and length run past the chunk's records: (its size, the bytes left).
fn overrun_in_uncompressed_chunk(content: &[u8]) -> Option<(u64, u64)> {
    // uncompressed_crc (4 bytes) after uncompressed_size, then the compression string.
    let compression_at = CHUNK_UNCOMPRESSED_SIZE_AT + 8 + 4;
    if u32_at(content, compression_at)? != 0 {
        return None;
    }
    // records: a u64 byte count, then the records; a count past the chunk is the reader's to
    // refuse.
    let count_at = compression_at + 4;
    let count = u64::from_le_bytes(*content.get(count_at..)?.first_chunk()?);
    let records = content.get(count_at + 8..)?;
    let mut left = &records[..usize::try_from(count).ok().filter(|&n| n <= records.len())?];
    while !left.is_empty() {
        let size = match left.get(1..RECORD_PREFIX) {
            Some(length) => u64_at(length, 0).saturating_add(RECORD_PREFIX as u64),
            None => RECORD_PREFIX as u64,
        };
        if size > left.len() as u64 {
            return Some((size, left.len() as u64));
        }
        // size ≤ left.len(), a slice length: the cast is exact.
        left = &left[size as usize..];
    }
    None
}

/// The fields of a record up to its last string, as the MCAP specification lays them out.
#[derive(Clone, Copy)]
enum Field {
    Fixed(usize),
    /// A u32 length, then that many bytes of UTF-8: the length is what the parser reserves.
    String,
    /// A u32 byte count, then entries of fixed size.
    IntMap,
    /// A u32 byte count, then string keys and values.
    StringMap,
}

/// The fields of each record kind with a string, by opcode.
fn string_fields(opcode: u8) -> &'static [Field] {
    use Field::{Fixed, IntMap, String, StringMap};
    match opcode {
        0x01 => &[String, String],                      // header: profile, library
        0x03 => &[Fixed(2), String, String],            // schema: id, name, encoding
        0x04 => &[Fixed(4), String, String, StringMap], // channel: ids, topic, encoding, metadata
        0x06 => &[Fixed(28), String],                   // chunk: compression
        0x08 => &[Fixed(32), IntMap, Fixed(8), String], // chunk index: compression
        0x09 => &[Fixed(16), String, String],           // attachment: name, media type
        0x0A => &[Fixed(40), String, String],           // attachment index: name, media type
        0x0C => &[String, StringMap],                   // metadata: name, metadata
        0x0D => &[Fixed(16), String],                   // metadata index: name
        _ => &[],
    }
}

/// The first string in record `data` (of `opcode`) longer than the bytes after its length:
/// (its length, those bytes). A field cut short is left to the parser, which reports it
/// without allocating by it.
fn overlong_string(opcode: u8, data: &[u8]) -> Option<(u64, u64)> {
    let length_at = |at: usize| u32_at(data, at).and_then(|n| usize::try_from(n).ok());
    // The end of the string at `at`; `Err(Some(..))` when it is too long, `Err(None)` when cut.
    let string = |at: usize| -> Result<usize, Option<(u64, u64)>> {
        let length = length_at(at).ok_or(None)?;
        let left = data.len().saturating_sub(at + 4);
        if length > left { Err(Some((length as u64, left as u64))) } else { Ok(at + 4 + length) }
    };
    let mut at = 0;
    for field in string_fields(opcode) {
        at = match *field {
            Field::Fixed(n) => at + n,
            Field::IntMap => at + 4 + length_at(at)?,
            Field::String => match string(at) {
                Ok(next) => next,
                Err(found) => return found,
            },
            Field::StringMap => {
                let end = (at + 4 + length_at(at)?).min(data.len());
                at += 4;
                while at < end {
                    match string(at).and_then(string) {
                        Ok(next) => at = next,
                        Err(found) => return found,
                    }
                }
                at
            }
        };
        if at > data.len() {
            return None;
        }
    }
    None
}

/// The little-endian u32 at `at`, if the 4 bytes are there.
fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(*bytes.get(at..)?.first_chunk()?))
}

/// The little-endian u64 at `at` (the caller checked the 8 bytes are there).
fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(word)
}
