//! Benches of the scene crate: `.lsf` frame file I/O of a 1 000 000-particle frame (26 MB).
//!
//! - `scene/frame_io/1m/write`: `lsf::write`, the production path: stream the frame into a
//!   temporary file, `fsync` it, rename it over the previous iteration's file. The fsync makes
//!   this depend on the disk (and on what else is writing to it).
//! - `scene/frame_io/1m/read`: `lsf::read`: read the file (page cache warm) and decode with every
//!   check and the CRC-32.
//! - `.../encode`, `.../decode`: the in-memory halves alone;
//!   `.../write_nosync`: encode plus a plain file write without fsync (what the OS does for us).
//!
//! Files go to a temporary directory under the system temp dir.
use std::hint::black_box;
use std::io::Write;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use liquidsim_scene::ParticleFrame;
use liquidsim_scene::io::lsf;

const N: usize = 1_000_000;

/// A deterministic frame with varied, non-trivial values (an LCG, no dependency).
fn frame(n: usize) -> ParticleFrame {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut v = |s: f32| Vec3::new(next() * s, next() * s, next() * s);
    let positions = (0..n).map(|_| v(4.0)).collect();
    let velocities = (0..n).map(|_| v(2.0)).collect();
    ParticleFrame {
        frame: 123,
        time: 4.1,
        positions,
        velocities,
        fluid_ids: (0..n).map(|i| (i % 4) as u16).collect(),
    }
}

fn frame_io(c: &mut Criterion) {
    let f = frame(N);
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("frame.lsf");
    let bytes = lsf::encode(&f).expect("consistent frame");
    let size = bytes.len() as u64;

    let mut group = c.benchmark_group("scene/frame_io/1m");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(6))
        .throughput(Throughput::Bytes(size));
    group.bench_function("write", |b| {
        b.iter(|| lsf::write(&path, black_box(&f)).expect("write"))
    });
    group.bench_function("read", |b| {
        b.iter(|| black_box(lsf::read(&path).expect("read")))
    });
    group.bench_function("encode", |b| {
        let mut buf = Vec::new();
        b.iter(|| {
            lsf::encode_into(black_box(&f), &mut buf).expect("encode");
            black_box(buf.len())
        })
    });
    group.bench_function("decode", |b| {
        b.iter(|| black_box(lsf::decode(black_box(&bytes)).expect("decode")))
    });
    let plain = dir.path().join("plain.lsf");
    group.bench_function("write_nosync", |b| {
        b.iter(|| {
            let buf = lsf::encode(black_box(&f)).expect("encode");
            let mut file = std::fs::File::create(&plain).expect("create");
            file.write_all(&buf).expect("write");
        })
    });
    group.finish();
}

criterion_group!(benches, frame_io);
criterion_main!(benches);
