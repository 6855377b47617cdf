//! The step's phases one at a time on tiny hand-made states.
