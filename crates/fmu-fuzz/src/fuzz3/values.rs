//! The typed get/set families of FMI 3.0: Float64 (with `time`), Int32, Int64
//! (enumerations), Boolean, and the types the FMUs have no variables of; value references
//! of the wrong type, unknown, `time` and the clock; NULL arrays and nValues ≠ nvr.

use super::*;

impl Fuzzer3<'_> {
    /// A typed get/set of a type the FMUs have no variables of: nValueReferences = 0 is
    /// accepted where the call's state allows it, any reference is unknown.
    pub(super) fn no_such_type(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let n = *self.core.rng.pick(&[0usize, 0, 1, 2]);
        let vr = [*self.core.rng.pick(&[0u32, 1, self.x.time_vr, u32::MAX]), 0];
        let p_vr = if n > 0 && self.core.rng.chance(0.1) { null() } else { vr.as_ptr() };
        let get = self.core.rng.chance(0.5);
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok =
            st.is_some_and(|s| if get { MASK_GET.contains(&s) } else { MASK_SET.contains(&s) });
        let want = if state_ok && n == 0 { OK } else { ERROR };
        let mut buf = [0u64; 4];
        let p = buf.as_mut_ptr();
        let mut sizes = [0usize; 2];
        let strs: [fmi3String; 2] = [c"x".as_ptr(), c"y".as_ptr()];
        let bins: [fmi3Binary; 2] = [b"ab".as_ptr(), b"cd".as_ptr()];
        let mut strs_out: [fmi3String; 2] = [null(); 2];
        let mut bins_out: [fmi3Binary; 2] = [null(); 2];
        let k = self.core.rng.below(9) + if get { 0 } else { 9 };
        // Every value array holds at least 2 ≥ n elements of its type (`buf` is 32 bytes,
        // aligned for any of the numeric types); `p_vr` is NULL or 2 references.
        let (name, f) = nth_call!(k, api;
            fmi3GetFloat32(c, p_vr, n, p.cast(), n),
            fmi3GetInt8(c, p_vr, n, p.cast(), n),
            fmi3GetUInt8(c, p_vr, n, p.cast(), n),
            fmi3GetInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt32(c, p_vr, n, p.cast(), n),
            fmi3GetUInt64(c, p_vr, n, p.cast(), n),
            fmi3GetString(c, p_vr, n, strs_out.as_mut_ptr(), n),
            fmi3GetBinary(c, p_vr, n, sizes.as_mut_ptr(), bins_out.as_mut_ptr(), n),
            fmi3SetFloat32(c, p_vr, n, p.cast(), n),
            fmi3SetInt8(c, p_vr, n, p.cast(), n),
            fmi3SetUInt8(c, p_vr, n, p.cast(), n),
            fmi3SetInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt32(c, p_vr, n, p.cast(), n),
            fmi3SetUInt64(c, p_vr, n, p.cast(), n),
            fmi3SetString(c, p_vr, n, strs.as_ptr(), n),
            fmi3SetBinary(c, p_vr, n, [2usize, 2].as_ptr(), bins.as_ptr(), n),
        );
        self.call(name, inst, &[want], f);
    }
}
