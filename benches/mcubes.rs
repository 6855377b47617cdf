//! Benches of the mcubes crate (names `mcubes/...`, stable across changes: the performance record).
use criterion::{Criterion, criterion_group, criterion_main};

fn placeholder(_c: &mut Criterion) {}

criterion_group!(benches, placeholder);
criterion_main!(benches);
