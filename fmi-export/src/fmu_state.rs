//! FMU states by value: a snapshot is a clone of the model plus the adapter's own state; serialised, it is
//! a versioned, size- and checksum-checked byte string, restorable in another process.
//!
//! Layout (little endian): magic `FMIXSTAT` (8 bytes), format version u32, GUID length u32 + GUID bytes,
//! lifecycle u8, time f64, last successful time f64, terminated u8, payload length u64 + the model's
//! payload ([`crate::Model::write_state`]), FNV-1a-64 of everything before it (u64).

use crate::lifecycle::Lifecycle;

/// Marks a live snapshot in memory (guards against foreign or freed pointers).
pub(crate) const SNAPSHOT_MAGIC: u64 = 0x464d_4958_534e_4150; // "FMIXSNAP"
const MAGIC: &[u8; 8] = b"FMIXSTAT";
/// Version of the byte layout; a buffer of another version is rejected.
pub const FORMAT_VERSION: u32 = 1;

/// The adapter's part of a state: what is not inside the model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdapterState {
    /// Lifecycle state.
    pub lifecycle: Lifecycle,
    /// Communication time of the instance, s.
    pub time: f64,
    /// Time at the end of the last successful step, s (fmi2LastSuccessfulTime).
    pub last_successful_time: f64,
    /// Whether the model asked to terminate (fmi2Terminated).
    pub terminated: bool,
}

/// One saved FMU state (what an `fmi2FMUstate` points to).
pub struct Snapshot<M> {
    pub(crate) magic: u64,
    /// The model, by value.
    pub model: M,
    /// The adapter's state.
    pub adapter: AdapterState,
}

impl<M> Snapshot<M> {
    /// A snapshot of `model` and `adapter`.
    pub fn new(model: M, adapter: AdapterState) -> Self {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            model,
            adapter,
        }
    }
}

fn lifecycle_code(l: Lifecycle) -> u8 {
    Lifecycle::ALL.iter().position(|x| *x == l).unwrap_or(0) as u8
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Serialise the adapter state and the model's payload for the model with `guid`.
pub fn encode(guid: &str, adapter: &AdapterState, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(64 + guid.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.push(lifecycle_code(adapter.lifecycle));
    out.extend_from_slice(&adapter.time.to_le_bytes());
    out.extend_from_slice(&adapter.last_successful_time.to_le_bytes());
    out.push(u8::from(adapter.terminated));
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|e| *e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "serialized FMU state too short: {} bytes, ended inside the {what}",
                    self.bytes.len()
                )
            })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.take(1, what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4, what)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8, what)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64(what)?))
    }
}

/// Check and split a serialised state of the model with `guid`: the adapter state and the model payload.
pub fn decode<'a>(guid: &str, bytes: &'a [u8]) -> Result<(AdapterState, &'a [u8]), String> {
    if bytes.len() < 8 + 8 {
        return Err(format!(
            "serialized FMU state too short: {} bytes",
            bytes.len()
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("serialized FMU state is corrupt or truncated (checksum mismatch)".into());
    }
    let mut r = Reader { bytes: body, at: 0 };
    if r.take(8, "magic")? != MAGIC {
        return Err("the bytes are not a serialized FMU state of this FMU (bad magic)".into());
    }
    let version = r.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let n = r.u32("GUID length")? as usize;
    let g = r.take(n, "GUID")?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to GUID {}, this FMU is {guid}",
            String::from_utf8_lossy(g)
        ));
    }
    let code = r.u8("lifecycle")? as usize;
    let lifecycle = *Lifecycle::ALL
        .get(code)
        .filter(|l| !matches!(l, Lifecycle::Fatal | Lifecycle::StepInProgress))
        .ok_or_else(|| format!("serialized FMU state has an invalid lifecycle code {code}"))?;
    let time = r.f64("time")?;
    let last_successful_time = r.f64("last successful time")?;
    if !(time.is_finite() && last_successful_time.is_finite() && last_successful_time <= time) {
        return Err(format!(
            "serialized FMU state has time {time} s and last successful time \
             {last_successful_time} s; both must be finite, the second not after the first"
        ));
    }
    let terminated = match r.u8("terminated flag")? {
        0 => false,
        1 => true,
        x => {
            return Err(format!(
                "serialized FMU state has an invalid terminated flag {x}"
            ));
        }
    };
    let len = r.u64("payload length")?;
    let len = usize::try_from(len).map_err(|_| format!("payload length {len} too large"))?;
    let payload = r.take(len, "model payload")?;
    if r.at != body.len() {
        return Err(format!(
            "serialized FMU state has {} trailing bytes",
            body.len() - r.at
        ));
    }
    Ok((
        AdapterState {
            lifecycle,
            time,
            last_successful_time,
            terminated,
        },
        payload,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> (AdapterState, Vec<u8>) {
        let a = AdapterState {
            lifecycle: Lifecycle::StepComplete,
            time: 0.1 + 0.2,
            last_successful_time: 0.3,
            terminated: false,
        };
        (a, vec![1, 2, 3, 250])
    }

    #[test]
    fn round_trip_is_exact() {
        let (a, p) = sample();
        let bytes = encode("{g}", &a, &p);
        let (b, q) = decode("{g}", &bytes).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.time.to_bits(), b.time.to_bits());
        assert_eq!(p, q);
    }

    #[test]
    fn truncated_extended_flipped_or_foreign_bytes_are_rejected() {
        let (a, p) = sample();
        let bytes = encode("{g}", &a, &p);
        assert!(decode("{g}", &bytes[..bytes.len() - 1]).is_err());
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode("{g}", &longer).is_err());
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x40;
            assert!(decode("{g}", &bad).is_err(), "flip at byte {i} accepted");
        }
        assert!(decode("{other}", &bytes).unwrap_err().contains("GUID"));
        assert!(decode("{g}", &[0u8; 64]).is_err());
        assert!(decode("{g}", &[]).is_err());
    }

    #[test]
    fn a_well_checksummed_state_with_a_non_finite_or_inverted_time_is_rejected() {
        let (a, p) = sample();
        for (time, last) in [
            (f64::NAN, 0.3),
            (f64::INFINITY, 0.3),
            (0.3, f64::NAN),
            (0.3, f64::NEG_INFINITY),
            (0.3, 0.4),
        ] {
            let bad = AdapterState {
                time,
                last_successful_time: last,
                ..a
            };
            let e = decode("{g}", &encode("{g}", &bad, &p)).unwrap_err();
            assert!(e.contains("time"), "{time}, {last}: {e}");
        }
    }
}
