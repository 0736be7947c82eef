//! The bodies of the six FMU-state functions, the same in both FMI versions: get (new or
//! overwritten), set, free, serialised size, serialise, deserialise. Each runs on the instance
//! inside its version's state guard, and reads through a state pointer only after the instance's
//! registry of live states has vouched for it ([`owned_snapshot`], [`state_slot`]).
//!
//! # Safety
//! As for [`crate::adapter`]: the importer passes pointers that are NULL or valid for the lengths
//! it gives.

use crate::adapter::{
    input_slice, output_ref, output_slice, owned_snapshot, register_state, state_slot,
};
use crate::fmu_state::Snapshot;
use crate::instance::{CallResult, Instance};
use crate::model::{Model, ModelError};
use crate::status::Status;
use std::ffi::c_void;

/// An FMU state handle of either version (`fmi2FMUstate`, `fmi3FMUState`).
pub(crate) type StateHandle = *mut c_void;

/// Get: a new state if `*state` is NULL, else overwrites the state it points to.
pub(crate) unsafe fn get<M: Model>(i: &mut Instance<M>, state: *mut StateHandle) -> CallResult {
    let slot = state_slot(i, state)?;
    let snapshot = i.snapshot();
    if slot.is_null() {
        *slot = register_state(i, snapshot);
    } else {
        *owned_snapshot(i, *slot)? = snapshot;
    }
    Ok(Status::Ok)
}

/// Set: restores the live state `state` of this instance.
pub(crate) fn set<M: Model>(i: &mut Instance<M>, state: StateHandle) -> CallResult {
    let snapshot = owned_snapshot(i, state)?;
    i.restore(snapshot);
    Ok(Status::Ok)
}

/// Free: sets `*state` to NULL; NULL or `*state == NULL` is a no-op.
pub(crate) unsafe fn free<M: Model>(i: &mut Instance<M>, state: *mut StateHandle) -> CallResult {
    if state.is_null() {
        return Ok(Status::Ok);
    }
    let slot = state_slot(i, state)?;
    if slot.is_null() {
        return Ok(Status::Ok);
    }
    let snapshot = owned_snapshot(i, *slot)?;
    snapshot.magic = 0;
    i.fmu_states.remove(&(*slot as usize));
    // SAFETY: registered addresses are boxes of Snapshot<M> made by `register_state`; it has just
    // left the registry, so it is freed once.
    drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
    *slot = std::ptr::null_mut();
    Ok(Status::Ok)
}

/// Serialised size of the live state `state` into `*size`.
pub(crate) unsafe fn serialized_size<M: Model>(
    i: &mut Instance<M>,
    state: StateHandle,
    size: *mut usize,
) -> CallResult {
    // SAFETY: see the module documentation.
    let size = unsafe { output_ref(size, "size") }?;
    let snapshot = owned_snapshot(i, state)?;
    *size = i.serialize(snapshot).len();
    Ok(Status::Ok)
}

/// Serialise the live state `state` into the `size` bytes at `bytes`; `size` must be what
/// `size_function` (the version's SerializedFMUStateSize) returned.
pub(crate) unsafe fn serialize<M: Model>(
    i: &mut Instance<M>,
    state: StateHandle,
    bytes: *mut u8,
    size: usize,
    size_function: &str,
) -> CallResult {
    let snapshot = owned_snapshot(i, state)?;
    let data = i.serialize(snapshot);
    if size != data.len() {
        return Err(ModelError::error(format!(
            "buffer size {size} differs from the serialized size {} (from {size_function})",
            data.len()
        )));
    }
    // SAFETY: see the module documentation.
    unsafe { output_slice(bytes, size, "serializedState") }?.copy_from_slice(&data);
    Ok(Status::Ok)
}

/// Deserialise the `size` bytes at `bytes` into a new state (or over `*state`).
pub(crate) unsafe fn deserialize<M: Model>(
    i: &mut Instance<M>,
    bytes: *const u8,
    size: usize,
    state: *mut StateHandle,
) -> CallResult {
    let slot = state_slot(i, state)?;
    let data = unsafe { input_slice(bytes, size, "serializedState") }?;
    let snapshot = i.deserialize(data)?;
    if slot.is_null() {
        *slot = register_state(i, snapshot);
    } else {
        *owned_snapshot(i, *slot)? = snapshot;
    }
    Ok(Status::Ok)
}
