//! CDR serialization as ROS 2 does it: a 4-byte encapsulation header followed by
//! the message in plain (XCDR1) CDR, aligned relative to the end of the header.
//!
//! The body is produced by the `cdr-encoding` crate through serde, the same code
//! `ros2-client` publishes with, so a bag holds exactly what went over DDS.
//! Fixed-size arrays (`[f64; 24]`) serialize as serde tuples, which CDR writes
//! without a length; `Vec`s are sequences, written with a `uint32` length.

use byteorder::{BigEndian, LittleEndian};
use serde::{Serialize, de::DeserializeOwned};

/// Encapsulation header of little-endian plain CDR (`CDR_LE`), the one ROS 2
/// writes on little-endian machines and rosbag2 stores.
pub const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];
/// Encapsulation header of big-endian plain CDR (`CDR_BE`), accepted when decoding.
pub const CDR_BE_HEADER: [u8; 4] = [0x00, 0x00, 0x00, 0x00];

/// Largest number of padding bytes a DDS implementation may append to round a
/// payload up to a multiple of 4.
const MAX_TRAILING_PADDING: usize = 3;

/// Why bytes could not be encoded or decoded as CDR.
#[derive(Debug, thiserror::Error)]
pub enum CdrError {
    /// The payload is too short to hold the encapsulation header.
    #[error("CDR payload of {0} bytes has no 4-byte encapsulation header")]
    MissingHeader(usize),
    /// The encapsulation is not plain CDR (e.g. XCDR2 or a parameter list).
    #[error("unsupported CDR encapsulation {0:02x} {1:02x}: only plain CDR is supported")]
    UnsupportedEncapsulation(u8, u8),
    /// The value cannot be represented in CDR (e.g. a map or a sequence of unknown length).
    #[error("cannot encode as CDR: {0}")]
    Encode(cdr_encoding::Error),
    /// The bytes are not a valid encoding of the requested type.
    #[error("cannot decode CDR: {0}")]
    Decode(cdr_encoding::Error),
    /// More bytes follow the message than alignment padding explains.
    #[error("{0} unexpected bytes after the end of the message")]
    TrailingBytes(usize),
}

/// Encodes `msg` as little-endian CDR with its encapsulation header (the form
/// MCAP `cdr` channels and rosbag2 store), appending to `out`.
///
/// # Errors
/// [`CdrError::Encode`] if `T`'s serde representation has no CDR encoding; never
/// for this crate's message types.
pub fn encode_cdr_into<T: Serialize>(msg: &T, out: &mut Vec<u8>) -> Result<(), CdrError> {
    out.extend_from_slice(&CDR_LE_HEADER);
    // The serializer counts alignment from its own start, i.e. from the end of
    // the header, as CDR encapsulation requires.
    cdr_encoding::to_writer::<T, LittleEndian, _>(&mut *out, msg).map_err(CdrError::Encode)
}

/// Encodes `msg` as little-endian CDR with its encapsulation header.
///
/// # Errors
/// As [`encode_cdr_into`].
pub fn try_encode_cdr<T: Serialize>(msg: &T) -> Result<Vec<u8>, CdrError> {
    let mut out = Vec::with_capacity(64);
    encode_cdr_into(msg, &mut out)?;
    Ok(out)
}

/// Encodes `msg` as little-endian CDR with its encapsulation header `00 01 00 00`.
///
/// # Panics
/// If `T`'s serde representation has no CDR encoding (maps, sequences of unknown
/// length). This crate's message types always encode; for other types use
/// [`try_encode_cdr`].
pub fn encode_cdr<T: Serialize>(msg: &T) -> Vec<u8> {
    match try_encode_cdr(msg) {
        Ok(bytes) => bytes,
        Err(e) => panic!("encode_cdr: {e}"),
    }
}

/// Decodes a CDR payload with its encapsulation header (little or big endian).
///
/// Up to 3 bytes of alignment padding after the message are accepted.
///
/// # Errors
/// [`CdrError`] if the header is missing or unsupported, the body does not decode
/// as `T`, or unexplained bytes follow it.
pub fn decode_cdr<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CdrError> {
    let (header, body) = bytes
        .split_first_chunk::<4>()
        .ok_or(CdrError::MissingHeader(bytes.len()))?;
    // Bytes 2 and 3 are encapsulation options (padding length); they do not
    // change how the body reads.
    let (value, consumed) = match [header[0], header[1]] {
        [0x00, 0x01] => cdr_encoding::from_bytes::<T, LittleEndian>(body),
        [0x00, 0x00] => cdr_encoding::from_bytes::<T, BigEndian>(body),
        [a, b] => return Err(CdrError::UnsupportedEncapsulation(a, b)),
    }
    .map_err(CdrError::Decode)?;
    let trailing = body.len() - consumed;
    if trailing > MAX_TRAILING_PADDING {
        return Err(CdrError::TrailingBytes(trailing));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtin_interfaces::Time;
    use crate::std_msgs::Header;

    #[test]
    fn header_encodes_by_hand() {
        // Header{stamp{sec=1, nanosec=2}, frame_id="ab"}:
        // encapsulation 00 01 00 00, int32 1, uint32 2, string length 3 ("ab" + NUL),
        // 'a' 'b' 0.
        let h = Header {
            stamp: Time { sec: 1, nanosec: 2 },
            frame_id: "ab".into(),
        };
        assert_eq!(
            encode_cdr(&h),
            [
                0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, b'a', b'b', 0
            ]
        );
    }

    #[test]
    fn fixed_arrays_have_no_length_and_align_to_eight() {
        // String "" is 4 (length 1) + 1 (NUL) = 5 bytes after the 8-byte Time:
        // body offset 13, so float64 values start after 3 padding bytes at 16.
        #[derive(serde::Serialize)]
        struct S {
            header: Header,
            values: [f64; 2],
        }
        let bytes = encode_cdr(&S {
            header: Header::default(),
            values: [1.0, 2.0],
        });
        assert_eq!(bytes.len(), 4 + 16 + 16);
        assert_eq!(&bytes[4 + 13..4 + 16], &[0, 0, 0]);
        assert_eq!(&bytes[4 + 16..4 + 24], &1.0f64.to_le_bytes());
    }

    #[test]
    fn big_endian_payload_decodes() {
        let bytes = [0, 0, 0, 0, 0, 0, 0, 7, 0, 0, 0, 9];
        assert_eq!(
            decode_cdr::<Time>(&bytes).unwrap(),
            Time { sec: 7, nanosec: 9 }
        );
    }

    #[test]
    fn padding_is_accepted_but_garbage_is_not() {
        let mut bytes = encode_cdr(&Time { sec: 7, nanosec: 9 });
        bytes.extend_from_slice(&[0, 0, 0]);
        assert!(decode_cdr::<Time>(&bytes).is_ok());
        bytes.push(0);
        assert!(matches!(
            decode_cdr::<Time>(&bytes),
            Err(CdrError::TrailingBytes(4))
        ));
    }

    #[test]
    fn bad_headers_are_errors() {
        assert!(matches!(
            decode_cdr::<Time>(&[0, 1]),
            Err(CdrError::MissingHeader(2))
        ));
        assert!(matches!(
            decode_cdr::<Time>(&[0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]),
            Err(CdrError::UnsupportedEncapsulation(0, 7))
        ));
        assert!(matches!(
            decode_cdr::<Time>(&[0, 1, 0, 0, 1]),
            Err(CdrError::Decode(_))
        ));
    }
}
