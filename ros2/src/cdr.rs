//! CDR encoding as ROS 2 puts a message on the wire: the 4-byte encapsulation header, then the
//! body in plain CDR (XCDR1: primitives aligned to their size, up to 8, counted from the body's
//! start). The body is `cdr-encoding`'s, the serde CDR of RustDDS and ros2-client.

use byteorder::{BigEndian, LittleEndian};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::error::CdrError;

/// The encapsulation header of little-endian plain CDR (`CDR_LE`), what ROS 2 writes.
pub const CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// The encapsulation header of big-endian plain CDR (`CDR_BE`), which a decoder must read too.
pub const CDR_BE: [u8; 4] = [0x00, 0x00, 0x00, 0x00];

/// A ROS 2 message type: its names, and serde fields in the order of its `.msg` definition.
pub trait Message: Serialize + DeserializeOwned {
    /// The ROS 2 name, `geometry_msgs/msg/Twist`.
    const ROS_TYPE: &'static str;
    /// The DDS type name ROS 2 registers on the wire, `geometry_msgs::msg::dds_::Twist_`.
    const DDS_TYPE: &'static str;
}

/// `message` as ROS 2 sends it: [`CDR_LE`], then the little-endian CDR body.
pub fn encode<M: Message>(message: &M) -> Result<Vec<u8>, CdrError> {
    let mut bytes = CDR_LE.to_vec();
    cdr_encoding::to_writer::<M, LittleEndian, _>(&mut bytes, message)
        .map_err(|source| CdrError::Encode { type_name: M::ROS_TYPE, source })?;
    Ok(bytes)
}

/// The message in `bytes` (little- or big-endian plain CDR with its header). Never panics:
/// hostile input gives a [`CdrError`], and no allocation outgrows the input, since every
/// sequence element decoded consumes input bytes and sequences grow only as elements decode.
pub fn decode<M: Message>(bytes: &[u8]) -> Result<M, CdrError> {
    let Some((header, body)) = bytes.split_first_chunk::<4>() else {
        return Err(CdrError::Truncated { len: bytes.len() });
    };
    let decoded = match [header[0], header[1]] {
        [0x00, 0x01] => cdr_encoding::from_bytes::<M, LittleEndian>(body),
        [0x00, 0x00] => cdr_encoding::from_bytes::<M, BigEndian>(body),
        id => return Err(CdrError::Representation { id }),
    };
    let (message, consumed) =
        decoded.map_err(|source| CdrError::Body { type_name: M::ROS_TYPE, source })?;
    // Writers may pad the body to a multiple of 4; anything longer is another message.
    let count = body.len().saturating_sub(consumed);
    if count >= 4 {
        return Err(CdrError::Trailing { type_name: M::ROS_TYPE, count });
    }
    Ok(message)
}
