//! Hostile bytes: decoding never panics and never allocates beyond the input, whatever it is
//! given; it answers with a typed error.

use planner_ros2::msg::geometry_msgs::TwistStamped;
use planner_ros2::msg::sensor_msgs::JointState;
use planner_ros2::msg::std_msgs::Bool;
use planner_ros2::msg::tf2_msgs::TFMessage;
use planner_ros2::{
    cdr::{CDR_LE, decode, encode},
    error::CdrError,
};
use proptest::prelude::*;

use crate::samples;

#[test]
fn every_truncation_of_a_message_is_an_error() {
    let bytes = encode(&samples::joint_state()).expect("encodes");
    for len in 0..bytes.len() {
        // Up to 3 bytes may be alignment padding a writer left off, but this message ends with
        // a float64, so every cut loses data.
        let error = decode::<JointState>(&bytes[..len]).expect_err("a cut message");
        let expected = if len < 4 { "Truncated" } else { "Body" };
        assert!(format!("{error:?}").starts_with(expected), "{len} bytes: {error:?}");
    }
}

#[test]
fn a_huge_sequence_length_fails_at_the_end_of_the_input() {
    // An empty header, then four sequences claiming 2^32 - 1 elements with no bytes behind.
    let mut bytes = CDR_LE.to_vec();
    bytes.extend([0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0]);
    bytes.extend(u32::MAX.to_le_bytes());
    assert!(matches!(decode::<JointState>(&bytes), Err(CdrError::Body { .. })));
    let mut tf = CDR_LE.to_vec();
    tf.extend(u32::MAX.to_le_bytes());
    tf.extend([0u8; 64]);
    assert!(matches!(decode::<TFMessage>(&tf), Err(CdrError::Body { .. })));
}

#[test]
fn other_representations_trailing_bytes_and_bad_booleans_are_refused() {
    let mut bytes = encode(&Bool { data: true }).expect("encodes");
    bytes[1] = 0x07; // PL_CDR2_LE
    assert!(matches!(decode::<Bool>(&bytes), Err(CdrError::Representation { id: [0, 7] })));
    let mut long = encode(&samples::twist()).expect("encodes");
    long.extend([0; 8]);
    assert!(matches!(decode::<TwistStamped>(&long), Err(CdrError::Trailing { count: 8, .. })));
    assert!(decode::<Bool>(&[0, 1, 0, 0, 2]).is_err());
    // Padding to a multiple of 4 is accepted, as writers may add it.
    assert_eq!(decode::<Bool>(&[0, 1, 0, 0, 1, 0, 0, 0]).expect("padded"), Bool { data: true });
}

#[test]
fn big_endian_cdr_decodes_too() {
    let bytes = [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2];
    let time: planner_ros2::msg::builtin_interfaces::Time = decode(&bytes).expect("CDR_BE");
    assert_eq!((time.sec, time.nanosec), (1, 2));
}

proptest! {
    #[test]
    fn arbitrary_bytes_never_panic(body in proptest::collection::vec(any::<u8>(), 0..256)) {
        let mut bytes = CDR_LE.to_vec();
        bytes.extend(&body);
        let _ = decode::<JointState>(&bytes);
        let _ = decode::<TFMessage>(&bytes);
        let _ = decode::<TwistStamped>(&bytes);
        let _ = decode::<JointState>(&body);
    }

    #[test]
    fn corrupted_messages_never_panic(at in 0usize..200, byte in any::<u8>()) {
        let mut bytes = encode(&samples::tf()).expect("encodes");
        let at = at % bytes.len();
        bytes[at] = byte;
        let _ = decode::<TFMessage>(&bytes);
    }
}
