//! A scan of an MCAP file's top-level records that checks every size field against the bytes
//! there are, before the `mcap` crate reads the file: its chunk flattener trusts a chunk's
//! `uncompressed_size` and allocates that much for decompression, so a corrupted field
//! (7e18 bytes) would abort the process instead of returning an error.

use std::path::Path;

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

/// The little-endian u64 at `at` (the caller checked the 8 bytes are there).
fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(word)
}
