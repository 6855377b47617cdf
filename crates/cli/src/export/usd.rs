//! `liquidsim export --usd OUT.usd`: the whole shot as one animated USD stage, binary crate
//! (`.usd`, `.usdc`) or text (`.usda`), for Blender, Houdini and any other USD reader.
//!
//! The stage's time codes are our frame numbers, played at the scene's `simulation.fps`
//! (`timeCodesPerSecond = framesPerSecond = fps`, `startTimeCode`/`endTimeCode` the first and
//! last exported frame); units are ours (`metersPerUnit = 1`, `upAxis = "Y"`). It holds:
//!
//! - `/World/Liquid`, a `Mesh` whose points, normals and topology are time samples, one per
//!   frame (the topology changes every frame, so there is nothing to share between samples);
//!   the media on both sides of each face (our PLY's `front`/`back` tags: fluid index, −1 for
//!   air) as the `int` primvars `front` and `back` of `uniform` interpolation; no velocities (the
//!   mesh's vertices do not follow particles from one frame to the next);
//! - `/World/Particles` (`--particles`), `Points` with the particles' positions, widths (their
//!   fluid's spacing), velocities (m/s) and the `int` primvar `fluid`;
//! - `/World/Solids/SolidN`, every visible solid as the mesh the Mitsuba export makes of it (a
//!   half-space as a large square); a solid with `motion` or `spin` keeps its rest-pose mesh
//!   and carries its rigid pose (`liquidsim_scene::motion`) as an `xformOp:transform` with one
//!   time sample per frame;
//! - `/World/Lights`: an area light as a `RectLight` of the same radiance (`intensity` × `color`,
//!   W/(m²·sr)), facing along `u × v`; a point light as a `SphereLight` with `treatAsPoint`,
//!   `intensity` × `color` its radiant intensity in W/sr;
//! - `/World/Camera`, with our vertical field of view and the image's aspect (apertures and
//!   focal length in tenths of a metre, as `UsdGeomCamera` counts them);
//! - `/World/Looks`, a `UsdPreviewSurface` material per solid material and per fluid, bound to
//!   the solids and to the liquid (the liquid takes its most common inner fluid's): `diffuseColor`
//!   our diffuse colour; `roughness` from `blur` (see [`roughness`]); a mirror's `reflectivity` as
//!   the specular workflow's `specularColor`; a transparent material or fluid as `ior`, with
//!   `opacity` 1 − the mean fraction of white light it passes over [`TINT_DEPTH`] and
//!   `diffuseColor` the colour of that light (its tint and Beer–Lambert absorption),
//!   `opacityThreshold` 0 (translucency, not a cut-out).
//!
//! Both formats are written by the `openusd` crate (pure Rust). Three defects of its
//! version 0.6 (the last one this workspace's toolchain builds) are worked around here and
//! checked against Pixar's reader (`tools/check_usd.py`): the children lists (`primChildren`,
//! `properties`) are token arrays in its output where the crate format has token vectors, so
//! they are retyped after writing ([`fix_children_lists`]); and it compresses integer arrays
//! from 4 elements where Pixar's reader expects compression only from 16, so an integer array of
//! 4 to 15 elements is never written: a solid of 2 to 15 triangles is refined (each triangle
//! split in four) until it has 16 or more, a liquid frame of 2 to 15 triangles (which a
//! marching-cubes surface hardly ever is) is padded to 16 with degenerate triangles, and a points
//! frame of 4 to 15 particles with zero-width points.
//! Its text writer leaves the brackets off a one-item `apiSchemas` list, which Pixar's parser
//! rejects; they are put back after writing.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow};
use glam::Vec3;
use liquidsim_scene::{Light, Material, Medium, Mesh, ParticleFrame, Scene};
use openusd::gf;
use openusd::sdf::{
    self, AbstractData, AttributeSpec, PrimSpec, RelationshipSpec, Specifier, Value, Variability,
};
use rayon::prelude::*;

use super::ExportArgs;
use super::mitsuba::{PlyMesh, shape_mesh};
use crate::rundir::{FrameSelection, RunDir, read_failure};
use crate::{CliError, Globals};

/// The depth (metres) over which a transparent material's colour and opacity are taken.
pub const TINT_DEPTH: f32 = 0.1;

/// The smallest integer array Pixar's reader reads as compressed (see the module docs).
const MIN_COMPRESSED: usize = 16;

/// The frames of a run to export: the liquid mesh of each, and the particles where asked.
#[derive(Debug, Clone, Default)]
pub struct Shot {
    /// Frame numbers (the stage's time codes), increasing.
    pub frames: Vec<u64>,
    /// The liquid surface of each frame.
    pub meshes: Vec<Mesh>,
    /// The particles of each frame (`--particles`), or empty.
    pub particles: Vec<ParticleFrame>,
}

/// What an export wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct UsdWritten {
    /// The stage file.
    pub path: PathBuf,
    /// Its size in bytes.
    pub bytes: u64,
    /// What could not be carried over exactly.
    pub notes: Vec<String>,
}

/// Runs `liquidsim export --usd OUT`.
pub fn run(args: &ExportArgs, out: &Path, globals: Globals) -> Result<(), CliError> {
    let (scene, shot) = if let Some(path) = &args.scene {
        let scene = liquidsim_scene::load_scene(path).map_err(CliError::invalid)?;
        (scene, Shot::default())
    } else {
        let Some(root) = &args.run_dir else {
            return Err(CliError::invalid(anyhow!(
                "give a run directory or --scene"
            )));
        };
        let run = RunDir::new(root);
        let scene = run.load_scene().map_err(CliError::invalid)?;
        let selection = FrameSelection::from_options(args.frame, args.frames.as_deref())
            .map_err(CliError::invalid)?;
        let frames = selection.pick(&run.meshed_frames());
        if frames.is_empty() {
            return Err(CliError::invalid(anyhow!(
                "{selection} of {}: nothing is meshed there (run `liquidsim mesh` first)",
                root.display()
            )));
        }
        let shot = Shot::read(&run, &frames, args.particles)?;
        (scene, shot)
    };
    let written = export_usd(&scene, &shot, out)?;
    if !globals.quiet {
        for n in &written.notes {
            eprintln!("note: {n}");
        }
    }
    println!(
        "wrote {} ({} frames, {} bytes)",
        written.path.display(),
        shot.frames.len(),
        written.bytes
    );
    Ok(())
}

impl Shot {
    /// Reads the meshes (and with `particles` the particle frames) of `frames` in parallel.
    pub fn read(run: &RunDir, frames: &[u64], particles: bool) -> Result<Shot, CliError> {
        let meshes = frames
            .par_iter()
            .map(|&n| {
                liquidsim_scene::io::read_mesh(&run.mesh_path(n))
                    .map_err(|e| read_failure(e, format!("cannot read the mesh of frame {n}")))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let particles = if particles {
            frames
                .par_iter()
                .map(|&n| {
                    liquidsim_scene::io::read_particles(&run.frame_path(n, "lsf")).map_err(|e| {
                        read_failure(e, format!("cannot read the particles of frame {n}"))
                    })
                })
                .collect::<Result<Vec<_>, _>>()?
        } else {
            Vec::new()
        };
        Ok(Shot {
            frames: frames.to_vec(),
            meshes,
            particles,
        })
    }
}

/// Whether `path` asks for the text format (`.usda`).
fn is_text(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("usda"))
}

/// Writes `scene` with the liquid (and particles) of `shot` as one USD stage at `out`.
pub fn export_usd(scene: &Scene, shot: &Shot, out: &Path) -> Result<UsdWritten, CliError> {
    let (layer, notes) = stage(scene, shot).map_err(CliError::invalid)?;
    let bytes = encode(&layer, is_text(out)).map_err(CliError::runtime)?;
    liquidsim_scene::io::atomic_write(out, |w| w.write_all(&bytes))
        .with_context(|| format!("cannot write {}", out.display()))
        .map_err(CliError::runtime)?;
    Ok(UsdWritten {
        path: out.to_path_buf(),
        bytes: bytes.len() as u64,
        notes,
    })
}

/// The layer as `.usda` text or a `.usdc` crate file.
pub fn encode(layer: &sdf::Data, text: bool) -> anyhow::Result<Vec<u8>> {
    if text {
        let mut out = Vec::new();
        openusd::usda::TextWriter::write(layer, &mut out).context("cannot encode the stage")?;
        let text = String::from_utf8(out).context("the text writer wrote invalid UTF-8")?;
        return Ok(bracket_api_schemas(&text).into_bytes());
    }
    let mut out = Cursor::new(Vec::new());
    openusd::usdc::CrateWriter::write(layer, &mut out).context("cannot encode the stage")?;
    fix_children_lists(out.into_inner())
}

/// Puts a one-item `apiSchemas` list op in brackets: openusd 0.6 writes `apiSchemas = "X"`,
/// which Pixar's text parser rejects (a token list needs `["X"]`).
fn bracket_api_schemas(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 64);
    for line in text.split_inclusive('\n') {
        let body = line.trim_end_matches('\n');
        match body.split_once("apiSchemas = \"") {
            Some((head, item)) if item.ends_with('"') && !item.contains(',') => {
                out.push_str(&format!("{head}apiSchemas = [\"{item}]"));
                out.push_str(&line[body.len()..]);
            }
            _ => out.push_str(line),
        }
    }
    out
}

/// The crate file's value type of a token and of a vector of tokens.
const TOKEN: u64 = 11;
const TOKEN_VECTOR: u64 = 41;

/// Retypes the children lists of a crate file from token arrays to token vectors (the value
/// representations in its FIELDS section; the values' bytes are the same), moving the sections
/// after it and the table of contents by the change in the section's compressed size.
///
/// A crate file: an 88-byte header whose bytes 16..24 hold the table of contents' offset, the
/// values, then the sections; the table is a count and per section a 16-byte name, its start
/// and size. FIELDS holds the field count, the LZ4-compressed token indices and the
/// LZ4-compressed 64-bit value representations (type in bits 48..56, bit 63 "array").
pub fn fix_children_lists(bytes: Vec<u8>) -> anyhow::Result<Vec<u8>> {
    const VECTORS: [&str; 6] = [
        "primChildren",
        "properties",
        "primOrder",
        "propertyOrder",
        "variantChildren",
        "variantSetChildren",
    ];
    let file = openusd::usdc::CrateFile::open(Cursor::new(&bytes[..]))
        .context("the crate writer's output does not read back")?;
    let u64_at = |i: usize| -> anyhow::Result<u64> {
        let b = bytes
            .get(i..i + 8)
            .ok_or_else(|| anyhow!("crate file cut short at byte {i}"))?;
        Ok(u64::from_le_bytes(b.try_into()?))
    };
    let fields = file
        .sections
        .iter()
        .find(|s| s.name() == "FIELDS")
        .ok_or_else(|| anyhow!("the crate file has no FIELDS section"))?;
    let start = fields.start as usize;
    let end = start + fields.size as usize;
    let reps_at = start + 16 + u64_at(start + 8)? as usize;
    let mut reps = Vec::with_capacity(8 * file.fields.len());
    for f in &file.fields {
        let mut rep = f.value_rep.0;
        let name = file.tokens.get(f.token_index).map(String::as_str);
        if (rep >> 48) & 0xFF == TOKEN
            && rep >> 63 == 1
            && name.is_some_and(|n| VECTORS.contains(&n))
        {
            rep = (rep & !(0xFF << 48) & !(1 << 63)) | (TOKEN_VECTOR << 48);
        }
        reps.extend_from_slice(&rep.to_le_bytes());
    }
    // One LZ4 chunk: a zero chunk count, then the block.
    let mut block = vec![0u8];
    block.extend_from_slice(&lz4_flex::block::compress(&reps));
    let toc = u64_at(16)? as usize;
    if !(end <= toc && toc <= bytes.len()) {
        return Err(anyhow!(
            "the FIELDS section does not precede the table of contents"
        ));
    }
    let mut out = Vec::with_capacity(bytes.len() + 64);
    out.extend_from_slice(&bytes[..reps_at]);
    out.extend_from_slice(&(block.len() as u64).to_le_bytes());
    out.extend_from_slice(&block);
    let new_end = out.len();
    out.extend_from_slice(&bytes[end..toc]);
    let new_toc = out.len();
    let count = u64_at(toc)? as usize;
    out.extend_from_slice(&bytes[toc..toc + 8]);
    for i in 0..count {
        let e = toc + 8 + 32 * i;
        let (s, size) = (u64_at(e + 16)? as usize, u64_at(e + 24)?);
        let (s, size) = match s.cmp(&start) {
            std::cmp::Ordering::Equal => (s, (new_end - start) as u64),
            std::cmp::Ordering::Greater => (s + new_end - end, size),
            std::cmp::Ordering::Less => (s, size),
        };
        out.extend_from_slice(&bytes[e..e + 16]);
        out.extend_from_slice(&(s as u64).to_le_bytes());
        out.extend_from_slice(&size.to_le_bytes());
    }
    out.extend_from_slice(&bytes[toc + 8 + 32 * count..]);
    out[16..24].copy_from_slice(&(new_toc as u64).to_le_bytes());
    Ok(out)
}

/// A layer under construction.
struct Layer {
    data: sdf::Data,
}

fn path(p: &str) -> anyhow::Result<sdf::Path> {
    sdf::Path::new(p).map_err(|e| anyhow!("USD path {p:?}: {e}"))
}

fn authoring(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("cannot author the stage: {e}")
}

impl Layer {
    fn new() -> Self {
        let mut data = sdf::Data::new();
        data.create_spec(sdf::Path::abs_root(), sdf::SpecType::PseudoRoot);
        Layer { data }
    }

    fn meta(&mut self, p: &str, field: &str, value: Value) -> anyhow::Result<()> {
        let p = path(p)?;
        self.data.set_field(&p, field, value);
        Ok(())
    }

    fn prim(&mut self, p: &str, type_name: &str) -> anyhow::Result<()> {
        PrimSpec::new(&mut self.data, path(p)?, Specifier::Def, type_name).map_err(authoring)?;
        Ok(())
    }

    fn declare(
        &mut self,
        prim: &str,
        name: &str,
        ty: &str,
        uniform: bool,
    ) -> anyhow::Result<String> {
        let p = format!("{prim}.{name}");
        let v = if uniform {
            Variability::Uniform
        } else {
            Variability::Varying
        };
        AttributeSpec::new(&mut self.data, path(&p)?, ty, v, false).map_err(authoring)?;
        Ok(p)
    }

    /// An attribute with a default value.
    fn attr(&mut self, prim: &str, name: &str, ty: &str, value: Value) -> anyhow::Result<()> {
        let uniform = matches!(
            name,
            "subdivisionScheme" | "info:id" | "xformOpOrder" | "purpose"
        );
        let p = self.declare(prim, name, ty, uniform)?;
        self.meta(&p, "default", value)
    }

    /// An attribute of one value per time code.
    fn samples(
        &mut self,
        prim: &str,
        name: &str,
        ty: &str,
        samples: Vec<(f64, Value)>,
    ) -> anyhow::Result<String> {
        let p = self.declare(prim, name, ty, false)?;
        self.meta(&p, "timeSamples", Value::TimeSamples(samples))?;
        Ok(p)
    }

    /// A relationship to one target.
    fn rel(&mut self, prim: &str, name: &str, target: &str) -> anyhow::Result<()> {
        let p = format!("{prim}.{name}");
        let mut r = RelationshipSpec::new(&mut self.data, path(&p)?, Variability::Varying, false)
            .map_err(authoring)?;
        r.set_target_paths([path(target)?]);
        Ok(())
    }

    /// An attribute connected to another one (a shader network's wire).
    fn connect(&mut self, prim: &str, name: &str, ty: &str, source: &str) -> anyhow::Result<()> {
        let p = format!("{prim}.{name}");
        let mut a = AttributeSpec::new(&mut self.data, path(&p)?, ty, Variability::Varying, false)
            .map_err(authoring)?;
        a.set_connection_paths([path(source)?]);
        Ok(())
    }

    /// Applies the API schemas `names` to `prim`.
    fn api(&mut self, prim: &str, names: &[&str]) -> anyhow::Result<()> {
        self.meta(
            prim,
            "apiSchemas",
            Value::TokenListOp(sdf::TokenListOp::prepended(
                names.iter().map(|&n| openusd::tf::Token::from(n)),
            )),
        )
    }

    /// A row-vector transform (`xformOp:transform`) with rows `x`, `y`, `z` and translation `t`.
    fn transform(&mut self, prim: &str, x: Vec3, y: Vec3, z: Vec3, t: Vec3) -> anyhow::Result<()> {
        self.attr(prim, "xformOp:transform", "matrix4d", matrix(x, y, z, t))?;
        self.attr(
            prim,
            "xformOpOrder",
            "token[]",
            Value::token_vec(["xformOp:transform"]),
        )
    }

    /// A moving solid's rigid pose as an animated `xformOp:transform`: its pose at the first
    /// frame as the default, and one sample per frame of the shot (time code = frame number).
    fn pose_samples(
        &mut self,
        prim: &str,
        solid: &liquidsim_scene::Solid,
        scene: &Scene,
        frames: &[u64],
    ) -> anyhow::Result<()> {
        let at = |n: u64| pose_matrix(&solid.pose_at(scene.simulation.frame_time(n)));
        let first = frames.first().copied().unwrap_or(0);
        self.attr(prim, "xformOp:transform", "matrix4d", at(first))?;
        if !frames.is_empty() {
            let p = format!("{prim}.xformOp:transform");
            let samples = frames.iter().map(|&n| (n as f64, at(n))).collect();
            self.meta(&p, "timeSamples", Value::TimeSamples(samples))?;
        }
        self.attr(
            prim,
            "xformOpOrder",
            "token[]",
            Value::token_vec(["xformOp:transform"]),
        )
    }
}

/// The row-vector matrix with rows `x`, `y`, `z` (the images of the axes) and translation `t`.
fn matrix(x: Vec3, y: Vec3, z: Vec3, t: Vec3) -> Value {
    let m = [
        x.x, x.y, x.z, 0.0, y.x, y.y, y.z, 0.0, z.x, z.y, z.z, 0.0, t.x, t.y, t.z, 1.0,
    ]
    .map(f64::from);
    Value::Matrix4d(gf::Matrix4d(m))
}

/// A solid's pose `p ↦ R p + t` as USD's row-vector matrix.
fn pose_matrix(pose: &liquidsim_scene::Pose) -> Value {
    let r = |a: Vec3| pose.apply_vector(a);
    matrix(r(Vec3::X), r(Vec3::Y), r(Vec3::Z), pose.translation)
}

fn v3(v: Vec3) -> gf::Vec3f {
    gf::Vec3f::from(v.to_array())
}

fn v3s(v: &[Vec3]) -> Value {
    Value::Vec3fVec(v.iter().map(|&p| v3(p)).collect())
}

/// `[min, max]` of `points` (zero for none).
fn extent(points: &[Vec3]) -> Value {
    let (lo, hi) = if points.is_empty() {
        (Vec3::ZERO, Vec3::ZERO)
    } else {
        points
            .iter()
            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &p| {
                (lo.min(p), hi.max(p))
            })
    };
    Value::Vec3fVec(vec![v3(lo), v3(hi)])
}

/// A USD identifier from a scene name: letters, digits and `_`, not starting with a digit.
fn identifier(prefix: &str, name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert_str(0, prefix);
    }
    s
}

/// `UsdPreviewSurface` roughness for our blur size l.
///
/// Our glossy rays spread uniformly over a square of side l at unit distance, an RMS tangent of
/// l/√12 per axis; a microfacet lobe of (GGX/Beckmann) width α turns the mirrored ray by twice
/// the facet slope, whose RMS is α/√2 per axis, so α = l/√24; UsdPreviewSurface's roughness is
/// √α, at most 1.
pub fn roughness(blur: f32) -> f32 {
    (blur.max(0.0) / 24f32.sqrt()).sqrt().min(1.0)
}

/// Colour and opacity of a transparent medium seen through [`TINT_DEPTH`]: the light that gets
/// through (tint × Beer–Lambert) and 1 − its mean.
fn see_through(tint: Vec3, absorption: Vec3) -> (Vec3, f32) {
    let t =
        (tint.max(Vec3::ZERO) * (-absorption.max(Vec3::ZERO) * TINT_DEPTH).exp()).min(Vec3::ONE);
    (t, 1.0 - (t.x + t.y + t.z) / 3.0)
}

/// What a `UsdPreviewSurface` gets.
struct Surface {
    diffuse: Vec3,
    roughness: f32,
    opacity: f32,
    ior: Option<f32>,
    specular: Option<Vec3>,
}

impl Surface {
    fn of_material(m: &Material, notes: &mut Vec<String>) -> Self {
        if m.checker.is_some() {
            notes.push(format!(
                "material {:?}: the checker is not exported (its `diffuse` colour is)",
                m.name
            ));
        }
        if m.transparent {
            let (diffuse, opacity) = see_through(m.tint, m.absorption());
            return Surface {
                diffuse,
                roughness: roughness(m.blur),
                opacity,
                ior: Some(m.refractive_index),
                specular: None,
            };
        }
        let r = m.reflectivity.clamp(0.0, 1.0);
        Surface {
            diffuse: m.diffuse.clamp(Vec3::ZERO, Vec3::ONE),
            roughness: roughness(m.blur),
            opacity: 1.0,
            ior: None,
            specular: (r > 0.0).then_some(Vec3::splat(r)),
        }
    }

    fn of_fluid(f: &liquidsim_scene::Fluid) -> Self {
        let (diffuse, opacity) = see_through(f.tint, f.absorption());
        Surface {
            diffuse,
            roughness: roughness(f.blur),
            opacity,
            ior: Some(f.refractive_index),
            specular: None,
        }
    }

    /// Writes `Material` `path` with its shader.
    fn write(&self, l: &mut Layer, path: &str) -> anyhow::Result<()> {
        l.prim(path, "Material")?;
        let shader = format!("{path}/Surface");
        l.prim(&shader, "Shader")?;
        l.attr(
            &shader,
            "info:id",
            "token",
            Value::token("UsdPreviewSurface"),
        )?;
        let colour = |c: Vec3| Value::Vec3f(v3(c));
        l.attr(
            &shader,
            "inputs:diffuseColor",
            "color3f",
            colour(self.diffuse),
        )?;
        l.attr(
            &shader,
            "inputs:roughness",
            "float",
            Value::Float(self.roughness),
        )?;
        l.attr(&shader, "inputs:metallic", "float", Value::Float(0.0))?;
        l.attr(
            &shader,
            "inputs:opacity",
            "float",
            Value::Float(self.opacity),
        )?;
        l.attr(
            &shader,
            "inputs:opacityThreshold",
            "float",
            Value::Float(0.0),
        )?;
        if let Some(ior) = self.ior {
            l.attr(&shader, "inputs:ior", "float", Value::Float(ior))?;
        }
        if let Some(s) = self.specular {
            l.attr(&shader, "inputs:useSpecularWorkflow", "int", Value::Int(1))?;
            l.attr(&shader, "inputs:specularColor", "color3f", colour(s))?;
        }
        l.declare(&shader, "outputs:surface", "token", false)?;
        l.connect(
            path,
            "outputs:surface",
            "token",
            &format!("{shader}.outputs:surface"),
        )
    }
}

/// Binds `material` to `prim`.
fn bind(l: &mut Layer, prim: &str, material: &str) -> anyhow::Result<()> {
    l.api(prim, &["MaterialBindingAPI"])?;
    l.rel(prim, "material:binding", material)
}

/// One frame of the liquid as the mesh schema's arrays.
struct MeshSample {
    points: Value,
    normals: Value,
    counts: Value,
    indices: Value,
    front: Value,
    back: Value,
    extent: Value,
}

fn side(m: Medium) -> i32 {
    m.fluid_index().map_or(-1, |k| k as i32)
}

impl MeshSample {
    fn new(mesh: &Mesh) -> Self {
        let mut tris: Vec<[u32; 3]> = mesh.triangles.clone();
        let mut front: Vec<i32> = mesh.sides.iter().map(|s| side(s.front)).collect();
        let mut back: Vec<i32> = mesh.sides.iter().map(|s| side(s.back)).collect();
        if (2..MIN_COMPRESSED).contains(&tris.len()) {
            tris.resize(MIN_COMPRESSED, [0; 3]);
            front.resize(MIN_COMPRESSED, -1);
            back.resize(MIN_COMPRESSED, -1);
        }
        MeshSample {
            points: v3s(&mesh.positions),
            normals: v3s(&mesh.normals),
            counts: Value::IntVec(vec![3; tris.len()]),
            indices: Value::IntVec(tris.iter().flatten().map(|&i| i as i32).collect()),
            front: Value::IntVec(front),
            back: Value::IntVec(back),
            extent: extent(&mesh.positions),
        }
    }
}

/// Every triangle of `m` split in four at its edges' midpoints (the same surface, four times the
/// triangles; the new vertices' normals the normalised means of their edges' ends).
fn refine(m: &PlyMesh) -> PlyMesh {
    let mut out = PlyMesh::default();
    for t in &m.triangles {
        let k = out.positions.len() as u32;
        let [a, b, c] = t.map(|i| i as usize);
        for (i, j) in [(a, a), (b, b), (c, c), (a, b), (b, c), (c, a)] {
            out.positions.push(0.5 * (m.positions[i] + m.positions[j]));
            out.normals
                .push((m.normals[i] + m.normals[j]).normalize_or(m.normals[i]));
        }
        let [pa, pb, pc, ab, bc, ca] = [k, k + 1, k + 2, k + 3, k + 4, k + 5];
        out.triangles
            .extend([[pa, ab, ca], [ab, pb, bc], [ca, bc, pc], [ab, bc, ca]]);
    }
    out
}

/// A static mesh (a solid) with vertex normals; one of 2 to 15 triangles is refined until it
/// has at least 16 (see the module docs).
fn static_mesh(l: &mut Layer, prim: &str, m: &PlyMesh) -> anyhow::Result<()> {
    l.prim(prim, "Mesh")?;
    let mut refined;
    let mut m = m;
    while (2..MIN_COMPRESSED).contains(&m.triangles.len()) {
        refined = refine(m);
        m = &refined;
    }
    let tris = &m.triangles;
    l.attr(prim, "points", "point3f[]", v3s(&m.positions))?;
    l.attr(prim, "normals", "normal3f[]", v3s(&m.normals))?;
    l.meta(
        &format!("{prim}.normals"),
        "interpolation",
        Value::token("vertex"),
    )?;
    l.attr(
        prim,
        "faceVertexCounts",
        "int[]",
        Value::IntVec(vec![3; tris.len()]),
    )?;
    l.attr(
        prim,
        "faceVertexIndices",
        "int[]",
        Value::IntVec(tris.iter().flatten().map(|&i| i as i32).collect()),
    )?;
    l.attr(prim, "extent", "float3[]", extent(&m.positions))?;
    l.attr(prim, "subdivisionScheme", "token", Value::token("none"))
}

/// The layer of the whole stage, and notes on what it leaves out.
pub fn stage(scene: &Scene, shot: &Shot) -> anyhow::Result<(sdf::Data, Vec<String>)> {
    let mut l = Layer::new();
    let mut notes = Vec::new();
    let fps = scene.simulation.fps;
    let (first, last) = match (shot.frames.first(), shot.frames.last()) {
        (Some(&a), Some(&b)) => (a as f64, b as f64),
        _ => (0.0, 0.0),
    };
    for (k, v) in [
        ("defaultPrim", Value::token("World")),
        ("upAxis", Value::token("Y")),
        ("metersPerUnit", Value::Double(1.0)),
        ("timeCodesPerSecond", Value::Double(fps)),
        ("framesPerSecond", Value::Double(fps)),
        ("startTimeCode", Value::Double(first)),
        ("endTimeCode", Value::Double(last)),
        (
            "documentation",
            Value::String(format!(
                "LiquidSim scene \"{}\"; units: metres, seconds",
                scene.name
            )),
        ),
    ] {
        l.meta("/", k, v)?;
    }
    l.prim("/World", "Xform")?;
    l.meta("/World", "kind", Value::token("assembly"))?;
    l.prim("/World/Looks", "Scope")?;
    camera(&mut l, scene)?;
    lights(&mut l, scene)?;
    solids(&mut l, scene, &shot.frames, &mut notes)?;
    if !shot.meshes.is_empty() {
        liquid(&mut l, scene, shot)?;
    }
    if !shot.particles.is_empty() {
        particles(&mut l, scene, shot)?;
    }
    if scene.render.ambient_light != Vec3::ZERO {
        notes.push("render.ambient_light (the thesis' ambient term) is not exported".into());
    }
    Ok((l.data, notes))
}

fn camera(l: &mut Layer, scene: &Scene) -> anyhow::Result<()> {
    let c = &scene.camera;
    let [resx, resy] = scene.render.resolution;
    let aspect = resx.max(1) as f32 / resy.max(1) as f32;
    // Height of the view plane at unit distance.
    let h = match c.view_plane {
        Some([_, ph]) => ph,
        None => 2.0 * (0.5 * c.fov_y.to_radians()).tan(),
    };
    // The camera looks down its −z with +y up.
    let z = (c.position - c.target).normalize_or(Vec3::Z);
    let x = c.up.cross(z).normalize_or(Vec3::X);
    let y = z.cross(x);
    let p = "/World/Camera";
    l.prim(p, "Camera")?;
    l.transform(p, x, y, z, c.position)?;
    // Apertures and focal length in tenths of a metre; only their ratios matter.
    let va = 0.24f32;
    l.attr(p, "verticalAperture", "float", Value::Float(va))?;
    l.attr(p, "horizontalAperture", "float", Value::Float(va * aspect))?;
    l.attr(p, "focalLength", "float", Value::Float(va / h))?;
    l.attr(p, "projection", "token", Value::token("perspective"))?;
    let d = scene.simulation.domain;
    let far = 1000.0 * ((d.max - d.min).length() + (c.position - d.center()).length()).max(1.0);
    l.attr(
        p,
        "clippingRange",
        "float2",
        Value::Vec2f(gf::Vec2f::from([1e-3, far])),
    )
}

fn lights(l: &mut Layer, scene: &Scene) -> anyhow::Result<()> {
    if scene.lights.is_empty() {
        return Ok(());
    }
    l.prim("/World/Lights", "Scope")?;
    for (i, light) in scene.lights.iter().enumerate() {
        let p = format!("/World/Lights/Light{i}");
        // Colour and intensity: the largest channel as the intensity, the colour at most 1.
        let split = |c: Vec3| {
            let k = c.max_element().max(f32::MIN_POSITIVE);
            (Value::Vec3f(v3(c.max(Vec3::ZERO) / k)), Value::Float(k))
        };
        match *light {
            Light::Point {
                position,
                intensity,
            } => {
                l.prim(&p, "SphereLight")?;
                l.transform(&p, Vec3::X, Vec3::Y, Vec3::Z, position)?;
                l.attr(&p, "treatAsPoint", "bool", Value::Bool(true))?;
                l.attr(&p, "inputs:radius", "float", Value::Float(0.0))?;
                let (colour, k) = split(intensity);
                l.attr(&p, "inputs:color", "color3f", colour)?;
                l.attr(&p, "inputs:intensity", "float", k)?;
            }
            Light::Area {
                center,
                u,
                v,
                radiance,
                ..
            } => {
                // A RectLight spans x (width) and y (height) and emits along its −z; ours emits
                // along u × v: z = −(u × v), x = û, y = z × x.
                l.prim(&p, "RectLight")?;
                let n = u.cross(v).normalize_or(Vec3::Y);
                let z = -n;
                let x = u.normalize_or(Vec3::X);
                let y = z.cross(x);
                l.transform(&p, x, y, z, center)?;
                l.attr(&p, "inputs:width", "float", Value::Float(2.0 * u.length()))?;
                l.attr(&p, "inputs:height", "float", Value::Float(2.0 * v.length()))?;
                let (colour, k) = split(radiance);
                l.attr(&p, "inputs:color", "color3f", colour)?;
                l.attr(&p, "inputs:intensity", "float", k)?;
            }
        }
        l.attr(&p, "inputs:normalize", "bool", Value::Bool(false))?;
    }
    Ok(())
}

/// The visible solids as meshes of their rest shapes; a moving one carries its pose per frame.
fn solids(
    l: &mut Layer,
    scene: &Scene,
    frames: &[u64],
    notes: &mut Vec<String>,
) -> anyhow::Result<()> {
    let visible: Vec<(usize, &liquidsim_scene::Solid)> = scene
        .solids
        .iter()
        .enumerate()
        .filter(|(_, s)| s.visible)
        .collect();
    if visible.is_empty() {
        return Ok(());
    }
    l.prim("/World/Solids", "Xform")?;
    let mut written: Vec<String> = Vec::new();
    for (i, solid) in visible {
        let Some(mesh) = shape_mesh(&solid.shape, scene) else {
            return Err(anyhow!("solids[{i}]: its shape has no surface to export"));
        };
        let p = format!("/World/Solids/Solid{i}");
        static_mesh(l, &p, &mesh)?;
        if solid.has_motion() {
            l.pose_samples(&p, solid, scene, frames)?;
        }
        let look = match &solid.material {
            None => {
                let look = "/World/Looks/Default".to_string();
                if !written.contains(&look) {
                    Surface::of_material(&Material::diffuse("default", Vec3::splat(0.8)), notes)
                        .write(l, &look)?;
                }
                look
            }
            Some(name) => {
                let m = scene.material(name).ok_or_else(|| {
                    anyhow!("solids[{i}].material = {name:?}: no [[materials]] entry has that name")
                })?;
                let look = format!("/World/Looks/{}", identifier("Material_", name));
                if !written.contains(&look) {
                    Surface::of_material(m, notes).write(l, &look)?;
                }
                look
            }
        };
        bind(l, &p, &look)?;
        if !written.contains(&look) {
            written.push(look);
        }
    }
    Ok(())
}

fn liquid(l: &mut Layer, scene: &Scene, shot: &Shot) -> anyhow::Result<()> {
    for (mesh, n) in shot.meshes.iter().zip(&shot.frames) {
        if !mesh.is_consistent() {
            return Err(anyhow!(
                "the liquid mesh of frame {n} is inconsistent (array lengths or indices out of range)"
            ));
        }
        if let Some(k) = mesh
            .sides
            .iter()
            .flat_map(|s| [s.front, s.back])
            .filter_map(Medium::fluid_index)
            .find(|&k| k >= scene.fluids.len())
        {
            return Err(anyhow!(
                "the liquid mesh of frame {n} names fluid {k}, but the scene has {} fluids",
                scene.fluids.len()
            ));
        }
    }
    let frames: Vec<MeshSample> = shot.meshes.par_iter().map(MeshSample::new).collect();
    let times: Vec<f64> = shot.frames.iter().map(|&n| n as f64).collect();
    let mut cols: [Vec<(f64, Value)>; 7] = Default::default();
    for (t, s) in times.iter().zip(frames) {
        for (c, v) in cols.iter_mut().zip([
            s.points, s.normals, s.counts, s.indices, s.front, s.back, s.extent,
        ]) {
            c.push((*t, v));
        }
    }
    let [points, normals, counts, indices, front, back, ext] = cols;
    let p = "/World/Liquid";
    l.prim(p, "Mesh")?;
    l.samples(p, "points", "point3f[]", points)?;
    let n = l.samples(p, "normals", "normal3f[]", normals)?;
    l.meta(&n, "interpolation", Value::token("vertex"))?;
    l.samples(p, "faceVertexCounts", "int[]", counts)?;
    l.samples(p, "faceVertexIndices", "int[]", indices)?;
    l.samples(p, "extent", "float3[]", ext)?;
    for (name, s) in [("primvars:front", front), ("primvars:back", back)] {
        let a = l.samples(p, name, "int[]", s)?;
        l.meta(&a, "interpolation", Value::token("uniform"))?;
    }
    l.attr(p, "subdivisionScheme", "token", Value::token("none"))?;
    // Every fluid's look; the mesh takes that of the fluid most often behind its faces.
    let mut behind = vec![0usize; scene.fluids.len()];
    for m in &shot.meshes {
        for s in &m.sides {
            if let Some(k) = s.back.fluid_index().filter(|&k| k < behind.len()) {
                behind[k] += 1;
            }
        }
    }
    let looks: Vec<String> = scene
        .fluids
        .iter()
        .map(|f| {
            format!(
                "/World/Looks/{}",
                identifier("Fluid_", &format!("Fluid_{}", f.name))
            )
        })
        .collect();
    for (f, look) in scene.fluids.iter().zip(&looks) {
        Surface::of_fluid(f).write(l, look)?;
    }
    let main = (0..behind.len()).max_by_key(|&k| (behind[k], std::cmp::Reverse(k)));
    if let Some(k) = main {
        bind(l, p, &looks[k])?;
    }
    Ok(())
}

fn particles(l: &mut Layer, scene: &Scene, shot: &Shot) -> anyhow::Result<()> {
    let samples: Vec<[Value; 5]> = shot
        .particles
        .par_iter()
        .map(|f| {
            let mut pos = f.positions.clone();
            let mut vel = f.velocities.clone();
            let mut ids: Vec<i32> = f.fluid_ids.iter().map(|&k| k as i32).collect();
            let mut widths: Vec<f32> = f
                .fluid_ids
                .iter()
                .map(|&k| scene.fluids.get(k as usize).map_or(0.0, |f| f.spacing))
                .collect();
            if (4..MIN_COMPRESSED).contains(&pos.len()) {
                let at = pos[0];
                pos.resize(MIN_COMPRESSED, at);
                vel.resize(MIN_COMPRESSED, Vec3::ZERO);
                ids.resize(MIN_COMPRESSED, ids[0]);
                widths.resize(MIN_COMPRESSED, 0.0);
            }
            // The extent bounds the points' spheres.
            let r = 0.5 * widths.iter().fold(0.0f32, |a, &w| a.max(w));
            let (lo, hi) = pos
                .iter()
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &p| {
                    (lo.min(p - r), hi.max(p + r))
                });
            let ext = if pos.is_empty() {
                extent(&[])
            } else {
                Value::Vec3fVec(vec![v3(lo), v3(hi)])
            };
            [
                ext,
                v3s(&pos),
                v3s(&vel),
                Value::FloatVec(widths),
                Value::IntVec(ids),
            ]
        })
        .collect();
    let mut cols: [Vec<(f64, Value)>; 5] = Default::default();
    for (&n, s) in shot.frames.iter().zip(samples) {
        for (c, v) in cols.iter_mut().zip(s) {
            c.push((n as f64, v));
        }
    }
    let [ext, points, velocities, widths, ids] = cols;
    let p = "/World/Particles";
    l.prim(p, "Points")?;
    l.samples(p, "extent", "float3[]", ext)?;
    l.samples(p, "points", "point3f[]", points)?;
    l.samples(p, "velocities", "vector3f[]", velocities)?;
    let w = l.samples(p, "widths", "float[]", widths)?;
    l.meta(&w, "interpolation", Value::token("vertex"))?;
    let f = l.samples(p, "primvars:fluid", "int[]", ids)?;
    l.meta(&f, "interpolation", Value::token("vertex"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(m: &PlyMesh) -> f32 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                0.5 * (b - a).cross(c - a).length()
            })
            .sum()
    }

    #[test]
    fn refining_keeps_the_surface_and_its_orientation() {
        let quad = PlyMesh {
            positions: vec![
                Vec3::ZERO,
                Vec3::new(2.0, 0.0, 0.0),
                Vec3::new(2.0, 0.0, -1.0),
                Vec3::new(0.0, 0.0, -1.0),
            ],
            normals: vec![Vec3::Y; 4],
            uvs: Vec::new(),
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        };
        let r = refine(&quad);
        assert_eq!(r.triangles.len(), 8);
        assert!((area(&r) - area(&quad)).abs() < 1e-6);
        for t in &r.triangles {
            let [a, b, c] = t.map(|i| r.positions[i as usize]);
            assert!((b - a).cross(c - a).dot(Vec3::Y) > 0.0, "winding kept");
        }
    }

    #[test]
    fn roughness_grows_with_blur_and_stays_in_range() {
        assert_eq!(roughness(0.0), 0.0);
        assert!(roughness(0.05) < roughness(0.2));
        // α = l/√24: a blur of √24 is the roughest lobe.
        assert_eq!(roughness(24f32.sqrt()), 1.0);
        assert_eq!(roughness(100.0), 1.0);
    }

    #[test]
    fn api_schema_lists_get_their_brackets() {
        let t = "def Mesh \"A\" (\n    prepend apiSchemas = \"MaterialBindingAPI\"\n)\n";
        assert_eq!(
            bracket_api_schemas(t),
            "def Mesh \"A\" (\n    prepend apiSchemas = [\"MaterialBindingAPI\"]\n)\n"
        );
    }

    #[test]
    fn a_moving_solid_carries_its_pose_per_frame_and_a_still_one_none() {
        use openusd::sdf::AbstractData;
        let text = r#"
[simulation]
fps = 10
domain = { min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }
[[fluids]]
name = "water"
spacing = 0.05
[[solids]]
shape = { kind = "box", min = [-0.1, -0.1, -0.1], max = [0.1, 0.1, 0.1] }
boundary_particles = false
motion = [{ t = 0.0 }, { t = 0.4, translate = [0.4, 0.0, 0.0], rotate = { axis = [0, 0, 1], degrees = 90 } }]
[[solids]]
shape = { kind = "sphere", center = [0.5, 0.5, 0.5], radius = 0.1 }
boundary_particles = false
"#;
        let scene = liquidsim_scene::parse_scene(text, Path::new("m.toml")).unwrap();
        let shot = Shot {
            frames: vec![0, 2, 4, 6],
            meshes: Vec::new(),
            particles: Vec::new(),
        };
        let (data, _) = stage(&scene, &shot).unwrap();
        let at = |p: &str, f: &str| data.get_field(&p.into(), f).unwrap().into_owned();
        let Value::TimeSamples(samples) =
            at("/World/Solids/Solid0.xformOp:transform", "timeSamples")
        else {
            panic!("no time samples");
        };
        assert_eq!(samples.len(), 4);
        for (code, m) in &samples {
            let Value::Matrix4d(gf::Matrix4d(m)) = m else {
                panic!("{m:?}");
            };
            let pose = scene.solids[0].pose_at(code / 10.0);
            // Row-vector convention: a point's image is p · M; check the box's corner.
            let p = Vec3::new(0.1, 0.1, 0.1);
            let img = |k: usize| {
                (f64::from(p.x) * m[k]
                    + f64::from(p.y) * m[4 + k]
                    + f64::from(p.z) * m[8 + k]
                    + m[12 + k]) as f32
            };
            let got = Vec3::new(img(0), img(1), img(2));
            assert!((got - pose.apply(p)).length() < 1e-6, "{code}: {got}");
        }
        // Frame 2 (t = 0.2 s): half way, 45° about z, the centre moved by (0.2, 0, 0).
        let Value::Matrix4d(gf::Matrix4d(m)) = &samples[1].1 else {
            panic!();
        };
        assert!((m[12] - 0.2).abs() < 1e-6 && m[13].abs() < 1e-6);
        assert!((m[0] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-6);
        let still = data.get_field(&"/World/Solids/Solid1.xformOp:transform".into(), "default");
        assert!(still.is_err(), "a still solid has no transform");
    }
}
