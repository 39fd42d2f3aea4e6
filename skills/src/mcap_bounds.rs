//! Reading an MCAP file with every size bounded. The `mcap` crate's chunk flattener trusts a
//! chunk's `uncompressed_size`, and the length of each record inside a decompressed chunk, and
//! allocates that much: a corrupted field (7e18 bytes at the top level, 5.6e14 inside a chunk,
//! both found by fuzzing) would abort the process instead of returning an error. So a scan checks
//! the top-level sizes against the bytes there are, and the records are read with the crate's
//! sans-io reader under a record length limit, which bounds the records inside chunks too.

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
    read_fed(bytes, &mut fed).map_err(|source| {
        // The reader asks for a whole record before it decodes it, so the last byte fed lies
        // in the record it failed on.
        let record = fed.checked_sub(1).and_then(|last| record_at(bytes, last));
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

fn read_fed(bytes: &[u8], fed: &mut usize) -> Result<Vec<Record<'static>>, mcap::McapError> {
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
                records.push(mcap::parse_record(opcode, data)?.into_owned());
            }
        }
    }
    Ok(records)
}

/// The little-endian u64 at `at` (the caller checked the 8 bytes are there).
fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(word)
}
