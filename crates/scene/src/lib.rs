//! `liquidsim-scene`: the vocabulary every LiquidSim stage shares.
//!
//! # Example
//! A scene read from TOML text and validated; every setting not given takes its documented
//! default, and a bad value is reported with its key path, value and reason:
//!
//! ```
//! use std::path::Path;
//! use liquidsim_scene::{PressureModel, parse_scene};
//!
//! let text = r#"
//! name = "drop"
//!
//! [simulation]
//! domain = { min = [-0.2, 0.0, -0.2], max = [0.2, 0.4, 0.2] }
//!
//! [[fluids]]
//! name = "water"
//! spacing = 0.01
//!
//! [[bodies]]
//! fluid = "water"
//! shape = { kind = "sphere", center = [0.0, 0.2, 0.0], radius = 0.05 }
//! "#;
//! let scene = parse_scene(text, Path::new("drop.toml"))?;
//! assert_eq!(scene.fluids[0].pressure, PressureModel::Water);
//! assert_eq!(scene.fluids[0].h(), 0.02); // the interaction radius: twice the spacing
//!
//! let bad = text.replace("spacing = 0.01", "spacing = -0.01");
//! let message = parse_scene(&bad, Path::new("bad.toml")).unwrap_err().to_string();
//! assert!(message.contains("fluids[0].spacing"), "{message}");
//! # Ok::<(), liquidsim_scene::SceneError>(())
//! ```
//!
//! # Modules
//! - [`config`]: the scene file schema (TOML), every setting with unit and default;
//! - [`validate`]: loading a scene file and reporting every problem with file, line, column, key
//!   path, value and reason;
//! - [`limits`]: the stages' limits and a scene's memory estimate, which validation applies;
//! - [`overrides`]: `--set key.path=value` overrides applied before validation;
//! - [`shape`]: solid shapes with signed distance; [`motion`]: their pose over time;
//!   [`trimesh`]: closed triangle meshes as solids (closest point, signed distance, inside test);
//! - [`frame`], [`mesh`]: particle frames and tagged surface meshes;
//! - [`io`]: their file formats (`.lsf`, VTK, PLY, OBJ), all written atomically;
//! - [`populate`]: filling fluid bodies with particles; [`rng`]: reproducible random numbers.

#![warn(missing_docs)]

pub mod config;
pub mod frame;
pub mod io;
pub mod limits;
pub mod mesh;
pub mod motion;
pub mod overrides;
pub mod populate;
pub mod rng;
pub mod shape;
pub mod trimesh;
pub mod validate;

pub use config::{
    Arrangement, Body, BodyShape, Camera, Checker, Emitter, Fluid, ImageFormat, Light, Material,
    MeshSettings, ParticleFormat, PressureModel, PreviewSphere, RenderSettings, Rgb, Scene,
    Simulation, Solid, Sweep,
};
pub use frame::ParticleFrame;
pub use mesh::{Droplet, FaceSides, Medium, Mesh};
pub use motion::{AxisAngle, Keyframe, Pose, Rotation, Spin};
pub use overrides::{Override, OverrideError};
pub use shape::{Aabb, MeshSolid, Shape};
pub use trimesh::{TriMesh, TriMeshError};
pub use validate::{
    Diagnostic, SceneError, load_scene, load_scene_with, parse_scene, parse_scene_with,
    with_body_paths, with_solid_paths,
};
