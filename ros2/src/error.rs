//! What can be wrong with CDR bytes.

/// Why bytes are not a message of the expected type, or a message would not encode.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CdrError {
    /// Fewer bytes than the 4-byte encapsulation header.
    #[error("{len} bytes: shorter than the 4-byte CDR encapsulation header")]
    Truncated {
        /// How many bytes there were.
        len: usize,
    },
    /// The encapsulation header names another representation (XCDR2, parameter lists).
    #[error("encapsulation {id:02x?} is not plain CDR (XCDR1, 00 00 or 00 01)")]
    Representation {
        /// The header's representation identifier.
        id: [u8; 2],
    },
    /// The body does not decode as the type: it ends early, a string is not UTF-8, a boolean
    /// is neither 0 nor 1.
    #[error("the CDR body is not a {type_name}")]
    Body {
        /// The ROS 2 type expected.
        type_name: &'static str,
        /// What the decoder found.
        #[source]
        source: cdr_encoding::Error,
    },
    /// Bytes left after the message, more than alignment padding.
    #[error("{count} bytes left after the {type_name}")]
    Trailing {
        /// The ROS 2 type decoded.
        type_name: &'static str,
        /// How many bytes were left.
        count: usize,
    },
    /// The message did not encode.
    #[error("encoding a {type_name}")]
    Encode {
        /// The ROS 2 type.
        type_name: &'static str,
        /// The encoder's error.
        #[source]
        source: cdr_encoding::Error,
    },
}
