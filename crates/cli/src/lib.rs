//! The `liquidsim` command. A thin library so tests can run the same pipeline in-process.
