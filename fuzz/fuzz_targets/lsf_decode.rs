//! The `.lsf` decoder never panics, and whatever it accepts is the one canonical encoding of the
//! frame it returns (so no corruption can decode to a different frame).
#![no_main]
use libfuzzer_sys::fuzz_target;
use liquidsim_scene::io::lsf;

fuzz_target!(|data: &[u8]| {
    if let Ok(frame) = lsf::decode(data) {
        let again = lsf::encode(&frame).expect("a decoded frame is consistent");
        assert_eq!(again, data, "accepted a non-canonical encoding");
    }
});
