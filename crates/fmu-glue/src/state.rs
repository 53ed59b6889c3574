//! The FMU-state byte format: little-endian fields inside a versioned, checksummed envelope.
//!
//! ```text
//! magic   8 bytes  "QFTCFMU\0"
//! version u32      FORMAT_VERSION
//! guid    u32 length + UTF-8 bytes (must equal the FMU's GUID)
//! payload u64 length + bytes (glue fields, variable values, model state)
//! check   u64      FNV-1a 64 of every byte before it
//! ```

/// Bumped whenever the payload layout changes; older or newer blobs are refused. The
/// payload holds the core's states in `ftc_core::state` order, so a bump of its
/// `LAYOUT_VERSION` bumps this too (checked at compile time below).
pub const FORMAT_VERSION: u32 = 4;
const _: () = assert!(
    ftc_core::state::LAYOUT_VERSION == 4,
    "the core's state layout changed: bump FORMAT_VERSION and this check"
);
const MAGIC: &[u8; 8] = b"QFTCFMU\0";

use ftc_core::state::Visitor;
use std::convert::Infallible;

/// An FMU state handed out by fmi2GetFMUstate / fmi3GetFMUState or the deserialization
/// calls: the sealed bytes of this format. Its address is the handle.
pub struct Snapshot {
    pub bytes: Vec<u8>,
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(data: &[u8], seed: u64) -> u64 {
    let mut h = seed;
    for b in data {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// Appends little-endian fields.
#[derive(Default)]
pub struct StateWriter {
    pub buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        StateWriter { buf: Vec::new() }
    }
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn bool(&mut self, v: bool) {
        self.buf.push(v as u8);
    }
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn f64s<'a>(&mut self, vs: impl IntoIterator<Item = &'a f64>) {
        for v in vs {
            self.f64(*v);
        }
    }
    pub fn bools(&mut self, vs: &[bool]) {
        for v in vs {
            self.bool(*v);
        }
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
}

/// The visitor methods of the writer (append the value) or the reader (replace it).
macro_rules! visits {
    (write $($t:ident)*) => {$(
        fn $t(&mut self, v: &mut $t) -> Result<(), Infallible> {
            StateWriter::$t(self, *v);
            Ok(())
        }
    )*};
    (read $($t:ident)*) => {$(
        fn $t(&mut self, v: &mut $t) -> Result<(), String> {
            *v = StateReader::$t(self)?;
            Ok(())
        }
    )*};
}

/// The writer as the core's state visitor: each value it is shown is appended.
impl Visitor for StateWriter {
    type Error = Infallible;
    visits!(write f64 u64 u32 bool);
}

impl StateWriter {
    /// Let a core state `save_state` write into this buffer: `w.save(|w| c.save_state(w))`.
    pub fn save(&mut self, f: impl FnOnce(&mut Self) -> Result<(), Infallible>) {
        match f(self) {
            Ok(()) => {}
            Err(never) => match never {},
        }
    }
}

/// Reads what [`StateWriter`] wrote; every read is bounds-checked.
pub struct StateReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Visitor for StateReader<'_> {
    type Error = String;
    visits!(read f64 u64 u32 bool);
}

impl<'a> StateReader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        StateReader { data, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.data.len()).ok_or_else(|| {
            format!(
                "FMU state truncated: need {n} bytes at offset {}, have {}",
                self.pos,
                self.data.len()
            )
        })?;
        let s = &self.data[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn arr<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let s = self.take(N)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(format!("FMU state corrupt: boolean byte {v} at offset {}", self.pos - 1)),
        }
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.arr()?))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.arr()?))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.arr()?))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(u64::from_le_bytes(self.arr()?)))
    }
    pub fn f64s<'b>(&mut self, out: impl IntoIterator<Item = &'b mut f64>) -> Result<(), String> {
        for v in out {
            *v = self.f64()?;
        }
        Ok(())
    }
    pub fn bools(&mut self, out: &mut [bool]) -> Result<(), String> {
        for v in out {
            *v = self.bool()?;
        }
        Ok(())
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| "FMU state corrupt: length overflow".to_string())?;
        self.take(n)
    }
    pub fn finish(&self) -> Result<(), String> {
        if self.pos == self.data.len() {
            Ok(())
        } else {
            Err(format!("FMU state corrupt: {} trailing bytes", self.data.len() - self.pos))
        }
    }
}

/// Wrap a payload in the envelope.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut w = StateWriter::new();
    w.buf.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.u32(guid.len() as u32);
    w.buf.extend_from_slice(guid.as_bytes());
    w.bytes(payload);
    let sum = fnv1a64(&w.buf, FNV_OFFSET);
    w.u64(sum);
    w.buf
}

/// Check the envelope and return the payload.
pub fn open<'a>(guid: &str, data: &'a [u8]) -> Result<&'a [u8], String> {
    if data.len() < MAGIC.len() + 4 + 4 + 8 + 8 {
        return Err(format!(
            "serialized FMU state of {} bytes is too short to be one of ours",
            data.len()
        ));
    }
    if &data[..8] != MAGIC {
        return Err("serialized FMU state does not start with the magic \"QFTCFMU\"; not a state \
            of this FMU"
            .into());
    }
    let (body, tail) = data.split_at(data.len() - 8);
    let mut t = [0u8; 8];
    t.copy_from_slice(tail);
    let want = u64::from_le_bytes(t);
    let got = fnv1a64(body, FNV_OFFSET);
    if want != got {
        return Err(format!(
            "serialized FMU state checksum mismatch (stored {want:#018x}, computed \
             {got:#018x}); the data is corrupt"
        ));
    }
    let mut r = StateReader::new(&body[8..]);
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}; this FMU reads version \
             {FORMAT_VERSION}"
        ));
    }
    let n = r.u32()? as usize;
    let g = r.take(n)?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to GUID {}, this FMU is {guid}",
            String::from_utf8_lossy(g)
        ));
    }
    let payload = r.bytes()?;
    r.finish()?;
    Ok(payload)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn envelope_round_trip_and_rejections() {
        let blob = seal("{abc}", &[1, 2, 3]);
        assert_eq!(open("{abc}", &blob).unwrap(), &[1, 2, 3]);
        assert!(open("{abd}", &blob).unwrap_err().contains("GUID"));
        let mut bad = blob.clone();
        bad[20] ^= 1;
        assert!(open("{abc}", &bad).unwrap_err().contains("checksum"));
        let mut v2 = blob.clone();
        v2[8] = (FORMAT_VERSION + 1) as u8;
        let n = v2.len();
        let sum = fnv1a64(&v2[..n - 8], FNV_OFFSET);
        v2[n - 8..].copy_from_slice(&sum.to_le_bytes());
        let want = format!("version {}", FORMAT_VERSION + 1);
        assert!(open("{abc}", &v2).unwrap_err().contains(&want));
        assert!(open("{abc}", &blob[..10]).is_err());
    }

    #[test]
    fn reader_is_bounds_checked() {
        let mut w = StateWriter::new();
        w.f64(1.5);
        w.bool(true);
        let mut r = StateReader::new(&w.buf);
        assert_eq!(r.f64().unwrap(), 1.5);
        assert!(r.bool().unwrap());
        assert!(r.u32().is_err());
        // FNV-1a 64 test vector: "a" -> 0xaf63dc4c8601ec8c
        assert_eq!(fnv1a64(b"a", FNV_OFFSET), 0xaf63_dc4c_8601_ec8c);
    }
}
