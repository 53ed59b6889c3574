//! The serialized FMU states a fuzzer deserializes: garbage, or a state serialized earlier,
//! kept, truncated, bit-flipped, re-sealed with a wrong version, GUID or trailing bytes, or
//! with a corrupt payload under a valid envelope (the FMU's format: magic, version, GUID
//! length and text, payload, FNV-1a 64 checksum).

use crate::Rng;

/// FNV-1a 64 (the state envelope's checksum; re-sealing lets us build blobs with a valid
/// checksum but a wrong version, GUID or payload).
fn fnv1a64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Append the envelope checksum to `body` (a state re-sealed after a change).
pub(crate) fn reseal(body: &mut Vec<u8>) {
    let sum = fnv1a64(body);
    body.extend_from_slice(&sum.to_le_bytes());
}

/// How a fuzzer changes the format version of a serialized state.
#[derive(Clone, Copy)]
pub enum WrongVersion {
    /// One of 0, the version ± 1, 999, u32::MAX (never the version itself).
    Pick,
    /// The version with its top and bottom bits flipped.
    Flip,
}

/// A blob to deserialize, from garbage or from a state serialized earlier (`blobs`): valid,
/// truncated, bit-flipped, re-sealed with a wrong version, GUID or trailing bytes, or with a
/// corrupt payload. Returns the bytes and what the FMU must do: `Some(snap)` accept them as
/// that state (`taint` marks the snap of a corrupt payload the envelope accepts), `None`
/// refuse them. `valid` = how many of the nine variants keep the blob as it is.
pub fn blob_variant<S: Clone>(
    rng: &mut Rng,
    blobs: &[(Vec<u8>, Option<S>)],
    valid: usize,
    version: WrongVersion,
    taint: impl FnOnce(S) -> S,
) -> (Vec<u8>, Option<S>) {
    if blobs.is_empty() || rng.chance(0.1) {
        let n = *rng.pick(&[0usize, 1, 7, 31, 64, 300]);
        let mut b: Vec<u8> = (0..n).map(|_| rng.next_u64() as u8).collect();
        if n >= 8 && rng.chance(0.5) {
            b[..8].copy_from_slice(b"QFTCFMU\0");
        }
        return (b, None);
    }
    let (blob, snap) = blobs[rng.below(blobs.len())].clone();
    let n = blob.len();
    let body_len = n - 8;
    let mut b = blob.clone();
    let v = rng.below(9);
    if v < valid {
        return (b, snap);
    }
    match v + 2 - valid {
        2 => {
            b.truncate(rng.below(n));
            return (b, None);
        }
        3 => {
            let k = rng.below(n);
            b[k] ^= 1 << rng.below(8);
            return (b, None);
        }
        4 => {
            b.truncate(body_len);
            let cur = u32::from_le_bytes([b[8], b[9], b[10], b[11]]);
            let v = match version {
                // A fixed list went stale when the format moved to version 2: the values
                // around the blob's own, which is never taken.
                WrongVersion::Pick => {
                    let v = match *rng.pick(&[0u32, 1, 2, 3, 4]) {
                        0 => 0,
                        1 => cur.wrapping_sub(1),
                        2 => cur.wrapping_add(1),
                        3 => 999,
                        _ => u32::MAX,
                    };
                    if v == cur {
                        cur ^ 0x8000_0000
                    } else {
                        v
                    }
                }
                WrongVersion::Flip => cur ^ 0x8000_0001,
            };
            b[8..12].copy_from_slice(&v.to_le_bytes());
        }
        5 => {
            b.truncate(body_len);
            // The GUID text starts after magic(8) + version(4) + length(4); change one digit.
            let k = 16 + 1 + rng.below(8);
            b[k] = if b[k] == b'0' { b'1' } else { b'0' };
        }
        6 => {
            b.truncate(body_len);
            b.extend_from_slice(&[0, 1, 2]);
        }
        _ => {
            // Corrupt the payload and reseal: the envelope is valid, the content is not.
            b.truncate(body_len);
            let guid_len = u32::from_le_bytes([b[12], b[13], b[14], b[15]]) as usize;
            let payload_start = 16 + guid_len + 8;
            if payload_start >= body_len {
                return (blob, snap);
            }
            let span = body_len - payload_start;
            for _ in 0..1 + rng.below(3) {
                let k = payload_start + rng.below(span);
                if rng.chance(0.5) && k + 8 <= body_len {
                    let word = *rng.pick(&[
                        u64::MAX,
                        0x7ff8_0000_0000_0000,
                        0x7ff0_0000_0000_0000,
                        1 << 40,
                        0,
                    ]);
                    b[k..k + 8].copy_from_slice(&word.to_le_bytes());
                } else {
                    b[k] = rng.next_u64() as u8;
                }
            }
            reseal(&mut b);
            return (b, snap.map(taint));
        }
    }
    reseal(&mut b);
    (b, None)
}
