//! Benches of the scene crate: frame file I/O.
use criterion::{Criterion, criterion_group, criterion_main};

fn frame_io(_c: &mut Criterion) {}

criterion_group!(benches, frame_io);
criterion_main!(benches);
