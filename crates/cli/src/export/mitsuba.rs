//! `liquidsim export`: one frame of a run directory (or a scene file's solids) as a Mitsuba 3
//! scene, `scene.xml` with plain PLY meshes under `meshes/`, so the frame can be path-traced by
//! Mitsuba and our light checked against it.
//!
//! What maps how (the units are ours, SI, on both sides):
//! - camera: a `perspective` sensor with our vertical field of view (`fov_axis = "y"`), the
//!   scene's resolution and samples per pixel (overridable, `-Dresx= -Dresy= -Dspp=`);
//! - lights: an area light is a `rectangle` spanning `center ± u ± v` with an `area` emitter of
//!   the same radiance, emitting along `u × v` as ours; a point light is a `point` emitter of the
//!   same radiant intensity (W/sr);
//! - solids: at their pose at the frame's time (`liquidsim_scene::motion`; a turned box is the
//!   equivalent plate), spheres as `sphere`, boxes as `cube` and plates as a `cube` in the
//!   plate's frame, half-spaces as a large `rectangle`, capsules as generated PLY meshes; a checkered material's
//!   solid is always a PLY whose texture coordinates are the two world coordinates our checker
//!   reads, over twice the square size, so Mitsuba's `checkerboard` picks the same squares;
//! - materials: opaque ones as two-sided `diffuse` (a `blendbsdf` with a mirror for
//!   `reflectivity`, whose diffuse part is divided by 1 − r as ours adds the mirror to the full
//!   diffuse shading); transparent ones as `dielectric` with an absorbing `homogeneous` medium
//!   inside, σt = ε·c per metre;
//! - the liquid: Mitsuba's PLY reader ignores our per-face `front`/`back` tags, so the mesh is
//!   split into one PLY per (front, back) pair, each a `dielectric` with `ext_ior` the front
//!   side's index (where the normal points) and `int_ior` the back side's, and the two sides'
//!   media as exterior and interior. A tint t (ours: applied on entering) becomes a
//!   `specular_transmittance` of √(t_front · t_back) at every crossing, which gives the same
//!   product over any path that enters and leaves;
//! - droplets: each a `sphere` of its fluid's `dielectric` in air, with the fluid's medium inside.
//!
//! Not exported (printed as notes): the Phong lobe, blur (gloss) and the ambient term.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow};
use glam::Vec3;
use liquidsim_scene::{Light, Material, Medium, Mesh, Scene, Shape};

use super::ExportArgs;
use crate::rundir::RunDir;
use crate::{CliError, Globals};

/// What an export wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// The scene file.
    pub xml: PathBuf,
    /// The PLY files written (absolute or as given under the output folder).
    pub meshes: Vec<PathBuf>,
    /// What could not be carried over exactly.
    pub notes: Vec<String>,
}

/// Runs `liquidsim export --mitsuba OUT_DIR`.
pub fn run(args: &ExportArgs, out_dir: &Path, globals: Globals) -> Result<(), CliError> {
    let (scene, mesh, t) = if let Some(path) = &args.scene {
        let scene = liquidsim_scene::load_scene(path).map_err(CliError::invalid)?;
        (scene, None, 0.0)
    } else {
        let Some(root) = &args.run_dir else {
            return Err(CliError::invalid(anyhow!(
                "give a run directory or --scene"
            )));
        };
        let Some(n) = args.frame else {
            return Err(CliError::invalid(anyhow!(
                "--frame N: which frame of {} to export",
                root.display()
            )));
        };
        let run = RunDir::new(root);
        let scene = run.load_scene().map_err(CliError::invalid)?;
        let path = run.mesh_path(n);
        if !path.exists() {
            return Err(CliError::invalid(anyhow!(
                "frame {n} is not meshed: {} does not exist (run `liquidsim mesh` first)",
                path.display()
            )));
        }
        let mesh = liquidsim_scene::io::read_mesh(&path).map_err(|e| {
            CliError::invalid(
                anyhow::Error::new(e).context(format!("cannot read the mesh of frame {n}")),
            )
        })?;
        let t = scene.simulation.frame_time(n);
        (scene, Some(mesh), t)
    };
    let out = export_mitsuba(&scene, mesh.as_ref(), t, out_dir)?;
    if !globals.quiet {
        for n in &out.notes {
            eprintln!("note: {n}");
        }
    }
    println!(
        "wrote {} and {} PLY meshes (render: mitsuba {})",
        out.xml.display(),
        out.meshes.len(),
        out.xml.display()
    );
    Ok(())
}

/// Writes `scene` (with the liquid `mesh` of one frame, if any) as a Mitsuba 3 scene into `dir`,
/// every moving solid at its pose at time `t` seconds (the frame's time).
pub fn export_mitsuba(
    scene: &Scene,
    mesh: Option<&Mesh>,
    t: f64,
    dir: &Path,
) -> Result<Exported, CliError> {
    let mesh_dir = dir.join("meshes");
    std::fs::create_dir_all(&mesh_dir)
        .with_context(|| format!("cannot create {}", mesh_dir.display()))
        .map_err(CliError::runtime)?;
    let mut w = Writer {
        xml: String::new(),
        meshes: Vec::new(),
        notes: Vec::new(),
        dir: dir.to_path_buf(),
    };
    w.header(scene)?;
    w.lights(scene);
    w.solids(scene, t)?;
    if let Some(m) = mesh {
        w.liquid(scene, m)?;
    }
    w.xml.push_str("</scene>\n");
    let xml = dir.join("scene.xml");
    std::fs::write(&xml, &w.xml)
        .with_context(|| format!("cannot write {}", xml.display()))
        .map_err(CliError::runtime)?;
    Ok(Exported {
        xml,
        meshes: w.meshes,
        notes: w.notes,
    })
}

struct Writer {
    xml: String,
    meshes: Vec<PathBuf>,
    notes: Vec<String>,
    dir: PathBuf,
}

fn v3(v: Vec3) -> String {
    format!("{}, {}, {}", v.x, v.y, v.z)
}

fn rgb(v: Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// A row-major 4×4 affine matrix with columns `x`, `y`, `z` and translation `t`.
fn matrix(x: Vec3, y: Vec3, z: Vec3, t: Vec3) -> String {
    format!(
        "{} {} {} {} {} {} {} {} {} {} {} {} 0 0 0 1",
        x.x, y.x, z.x, t.x, x.y, y.y, z.y, t.y, x.z, y.z, z.z, t.z
    )
}

/// Two unit vectors spanning the plane with normal `n`, with `a × b = n`.
fn basis(n: Vec3) -> (Vec3, Vec3) {
    let helper = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let a = helper.cross(n).normalize();
    (a, n.cross(a))
}

impl Writer {
    fn header(&mut self, scene: &Scene) -> Result<(), CliError> {
        let r = &scene.render;
        let c = &scene.camera;
        let [resx, resy] = r.resolution;
        let fov_y = match c.view_plane {
            None => c.fov_y,
            Some([pw, ph]) => {
                if (pw / ph - resx as f32 / resy as f32).abs() > 1e-3 * pw / ph {
                    self.notes.push(format!(
                        "camera.view_plane {pw}×{ph} stretches the {resx}×{resy} image; Mitsuba's \
                         pixels are square: exported with the vertical field of view"
                    ));
                }
                2.0 * (0.5 * ph).atan().to_degrees()
            }
        };
        if !(fov_y > 0.0 && fov_y < 180.0) {
            return Err(CliError::invalid(anyhow!(
                "camera.fov_y = {fov_y}: Mitsuba needs a field of view between 0 and 180 degrees"
            )));
        }
        let x = &mut self.xml;
        let _ = write!(
            x,
            r#"<scene version="3.0.0">
    <!-- Exported by liquidsim from the scene "{name}". Units: metres; radiance W/(m²·sr). -->
    <default name="spp" value="{spp}"/>
    <default name="resx" value="{resx}"/>
    <default name="resy" value="{resy}"/>
    <!-- Paths of any length (-1; Russian roulette ends them): LiquidSim's photons and gather
         rays follow light through any number of bounces; render.max_depth = {depth} bounds only
         its eye rays' tree of reflections and refractions. -->
    <default name="max_depth" value="-1"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="{fov_y}"/>
        <string name="fov_axis" value="y"/>
        <transform name="to_world">
            <lookat origin="{o}" target="{t}" up="{u}"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$resx"/>
            <integer name="height" value="$resy"/>
            <string name="pixel_format" value="rgb"/>
            <rfilter type="box"/>
        </film>
    </sensor>
"#,
            name = xml_escape(&scene.name),
            spp = r.supersamples.max(1),
            depth = r.max_depth.max(1),
            o = v3(c.position),
            t = v3(c.target),
            u = v3(c.up),
        );
        if r.background != Vec3::ZERO {
            let _ = write!(
                x,
                "\n    <emitter type=\"constant\">\n        <rgb name=\"radiance\" value=\"{}\"/>\n    </emitter>\n",
                rgb(r.background)
            );
            self.notes.push(
                "render.background became a constant emitter: in Mitsuba it also lights the scene"
                    .into(),
            );
        }
        if r.ambient_light != Vec3::ZERO {
            self.notes
                .push("render.ambient_light (the thesis' ambient term) is not exported".into());
        }
        Ok(())
    }

    fn lights(&mut self, scene: &Scene) {
        for (i, l) in scene.lights.iter().enumerate() {
            match *l {
                Light::Point {
                    position,
                    intensity,
                } => {
                    let _ = write!(
                        self.xml,
                        "\n    <emitter type=\"point\" id=\"light{i}\">\n        <point name=\"position\" value=\"{}\"/>\n        <rgb name=\"intensity\" value=\"{}\"/>\n    </emitter>\n",
                        v3(position),
                        rgb(intensity)
                    );
                }
                Light::Area {
                    center,
                    u,
                    v,
                    radiance,
                    ..
                } => {
                    // The rectangle is [-1, 1]² in its local xy plane emitting along +z: columns
                    // u, v and the unit u × v carry it onto ours, emitting along u × v.
                    let n = u.cross(v).normalize_or_zero();
                    let _ = write!(
                        self.xml,
                        "\n    <shape type=\"rectangle\" id=\"light{i}\">\n        <transform name=\"to_world\">\n            <matrix value=\"{}\"/>\n        </transform>\n        <emitter type=\"area\">\n            <rgb name=\"radiance\" value=\"{}\"/>\n        </emitter>\n    </shape>\n",
                        matrix(u, v, n, center),
                        rgb(radiance)
                    );
                }
            }
        }
    }

    /// The BSDF (and interior medium, for a transparent material) of a solid; `None` is the
    /// renderer's default grey.
    fn material(&mut self, m: Option<&Material>, id: &str) -> (String, Option<String>) {
        let Some(m) = m else {
            return (diffuse_bsdf(&rgb_tex(Vec3::splat(0.8))), None);
        };
        if m.blur != 0.0 {
            self.notes.push(format!(
                "material {:?}: blur (glossy rays) is not exported; Mitsuba's is a perfect one",
                m.name
            ));
        }
        if m.transparent {
            let medium = (m.absorption() != Vec3::ZERO).then(|| {
                let mid = format!("{id}_medium");
                let _ = write!(self.xml, "{}", medium_xml(&mid, m.absorption()));
                mid
            });
            let t = m.tint.max(Vec3::ZERO);
            let bsdf = dielectric(
                m.refractive_index,
                1.0,
                Vec3::new(t.x.sqrt(), t.y.sqrt(), t.z.sqrt()),
            );
            return (bsdf, medium);
        }
        if m.specular != Vec3::ZERO {
            self.notes.push(format!(
                "material {:?}: the Phong lobe (specular) is not exported",
                m.name
            ));
        }
        // Ours adds `reflectivity` × the mirrored ray to the full diffuse shading; Mitsuba's
        // blend of weight r takes (1 − r) of its diffuse part and r of a perfect mirror, so the
        // diffuse colours are divided by 1 − r (exact while they stay at most 1).
        let r = m.reflectivity.clamp(0.0, 1.0);
        let k = if r > 0.0 {
            1.0 / (1.0 - r).max(1e-6)
        } else {
            1.0
        };
        let mut clamped = false;
        let mut colour = |c: Vec3| {
            let c = c * k;
            clamped |= c.max_element() > 1.0;
            rgb(c.min(Vec3::ONE))
        };
        let tex = match m.checker {
            None => format!(
                "<rgb name=\"reflectance\" value=\"{}\"/>",
                colour(m.diffuse)
            ),
            // The PLY's texture coordinates are world coordinates over 2·size (see `checker_uv`):
            // Mitsuba's color0 (where ⌊2u⌋ + ⌊2v⌋ is even) is our `diffuse`.
            Some(ch) => format!(
                "<texture type=\"checkerboard\" name=\"reflectance\">\n                <rgb name=\"color0\" value=\"{}\"/>\n                <rgb name=\"color1\" value=\"{}\"/>\n            </texture>",
                colour(m.diffuse),
                colour(ch.color)
            ),
        };
        if clamped {
            self.notes.push(format!(
                "material {:?}: diffuse + reflectivity exceed 1, which Mitsuba's blend cannot \
                 hold: its diffuse part is clamped",
                m.name
            ));
        }
        let diffuse = diffuse_bsdf(&tex);
        if r > 0.0 {
            let bsdf = format!(
                "<bsdf type=\"blendbsdf\">\n        <float name=\"weight\" value=\"{r}\"/>\n        {diffuse}\n        <bsdf type=\"conductor\"/>\n        </bsdf>"
            );
            return (bsdf, None);
        }
        (diffuse, None)
    }

    fn solids(&mut self, scene: &Scene, t: f64) -> Result<(), CliError> {
        for (i, solid) in scene.solids.iter().enumerate() {
            if !solid.visible {
                continue;
            }
            let mat = match &solid.material {
                None => None,
                Some(name) => Some(scene.material(name).ok_or_else(|| {
                    CliError::invalid(anyhow!(
                        "solids[{i}].material = {name:?}: no [[materials]] entry has that name"
                    ))
                })?),
            };
            let id = format!("solid{i}");
            let (bsdf, medium) = self.material(mat, &id);
            let interior = medium
                .map(|m| format!("\n        <ref name=\"interior\" id=\"{m}\"/>"))
                .unwrap_or_default();
            let checker = mat.and_then(|m| m.checker).filter(|c| c.size > 0.0);
            let shape = match (solid.shape_at(t), checker) {
                (Shape::Sphere { center, radius }, None) => format!(
                    "<shape type=\"sphere\" id=\"{id}\">\n        <point name=\"center\" value=\"{}\"/>\n        <float name=\"radius\" value=\"{radius}\"/>",
                    v3(center)
                ),
                (Shape::Box { min, max }, None) => {
                    let h = 0.5 * (max - min);
                    format!(
                        "<shape type=\"cube\" id=\"{id}\">\n        <transform name=\"to_world\">\n            <matrix value=\"{}\"/>\n        </transform>",
                        matrix(
                            h.x * Vec3::X,
                            h.y * Vec3::Y,
                            h.z * Vec3::Z,
                            0.5 * (min + max)
                        )
                    )
                }
                (
                    Shape::Plate {
                        center,
                        u,
                        v,
                        thickness,
                    },
                    None,
                ) => {
                    let n = 0.5 * thickness * u.cross(v).normalize_or_zero();
                    format!(
                        "<shape type=\"cube\" id=\"{id}\">\n        <transform name=\"to_world\">\n            <matrix value=\"{}\"/>\n        </transform>",
                        matrix(u, v, n, center)
                    )
                }
                (Shape::HalfSpace { point, normal }, None) => {
                    let n = normal.normalize_or_zero();
                    if n == Vec3::ZERO {
                        return Err(CliError::invalid(anyhow!(
                            "solids[{i}].shape.normal is zero"
                        )));
                    }
                    let (a, b) = basis(n);
                    let l = half_space_extent(scene, point);
                    format!(
                        "<shape type=\"rectangle\" id=\"{id}\">\n        <transform name=\"to_world\">\n            <matrix value=\"{}\"/>\n        </transform>",
                        matrix(l * a, l * b, n, point)
                    )
                }
                (shape, checker) => {
                    let Some(mut m) = shape_mesh(&shape, scene) else {
                        return Err(CliError::invalid(anyhow!(
                            "solids[{i}]: its shape has no surface to export"
                        )));
                    };
                    if let Some(c) = checker {
                        m = checker_uv(&m, c.size);
                    }
                    let file = format!("meshes/{id}.ply");
                    self.write_ply(&file, &m)?;
                    format!(
                        "<shape type=\"ply\" id=\"{id}\">\n        <string name=\"filename\" value=\"{file}\"/>"
                    )
                }
            };
            let _ = write!(
                self.xml,
                "\n    {shape}\n        {bsdf}{interior}\n    </shape>\n"
            );
        }
        Ok(())
    }

    fn liquid(&mut self, scene: &Scene, mesh: &Mesh) -> Result<(), CliError> {
        if !mesh.is_consistent() {
            return Err(CliError::invalid(anyhow!(
                "the liquid mesh is inconsistent (array lengths or indices out of range)"
            )));
        }
        let fluid = |m: Medium| -> Result<Option<&liquidsim_scene::Fluid>, CliError> {
            match m.fluid_index() {
                None => Ok(None),
                Some(k) => scene.fluids.get(k).map(Some).ok_or_else(|| {
                    CliError::invalid(anyhow!(
                        "the liquid mesh names fluid {k}, but the scene has {} fluids",
                        scene.fluids.len()
                    ))
                }),
            }
        };
        let mut groups: BTreeMap<(Medium, Medium), Vec<usize>> = BTreeMap::new();
        for (t, s) in mesh.sides.iter().enumerate() {
            groups.entry((s.front, s.back)).or_default().push(t);
        }
        // One absorbing medium per fluid that absorbs, shared by every interface and droplet it
        // touches.
        let mut media: BTreeMap<usize, String> = BTreeMap::new();
        let droplet_media = mesh.droplets.iter().map(|d| (Medium::AIR, Medium(d.fluid)));
        for (front, back) in groups.keys().copied().chain(droplet_media) {
            for m in [front, back] {
                if let (Some(k), Some(f)) = (m.fluid_index(), fluid(m)?)
                    && f.absorption() != Vec3::ZERO
                    && !media.contains_key(&k)
                {
                    let id = format!("fluid{k}_medium");
                    let _ = write!(self.xml, "{}", medium_xml(&id, f.absorption()));
                    media.insert(k, id);
                }
            }
        }
        for f in &scene.fluids {
            if f.blur != 0.0 {
                self.notes.push(format!(
                    "fluid {:?}: blur (glossy rays) is not exported",
                    f.name
                ));
            }
        }
        for ((front, back), faces) in &groups {
            let (ff, fb) = (fluid(*front)?, fluid(*back)?);
            let ior = |f: Option<&liquidsim_scene::Fluid>| f.map_or(1.0, |f| f.refractive_index);
            let tint = |f: Option<&liquidsim_scene::Fluid>| f.map_or(Vec3::ONE, |f| f.tint);
            let t = (tint(ff) * tint(fb)).max(Vec3::ZERO);
            let name = format!("liquid_{}_{}", side_name(*front), side_name(*back));
            let file = format!("meshes/{name}.ply");
            self.write_ply(&file, &submesh(mesh, faces))?;
            let mut refs = String::new();
            for (role, m) in [("exterior", front), ("interior", back)] {
                if let Some(id) = m.fluid_index().and_then(|k| media.get(&k)) {
                    let _ = write!(refs, "\n        <ref name=\"{role}\" id=\"{id}\"/>");
                }
            }
            let _ = write!(
                self.xml,
                "\n    <!-- {} triangles between {} (front, where the normals point) and {} (back) -->\n    <shape type=\"ply\" id=\"{name}\">\n        <string name=\"filename\" value=\"{file}\"/>\n        {}{refs}\n    </shape>\n",
                faces.len(),
                ff.map_or("air", |f| f.name.as_str()),
                fb.map_or("air", |f| f.name.as_str()),
                dielectric(
                    ior(fb),
                    ior(ff),
                    Vec3::new(t.x.sqrt(), t.y.sqrt(), t.z.sqrt())
                ),
            );
        }
        // Droplets: spheres of their fluid's dielectric in air, its medium inside.
        for (k, d) in mesh.droplets.iter().enumerate() {
            let Some(f) = fluid(Medium(d.fluid))? else {
                continue;
            };
            let t = f.tint.max(Vec3::ZERO);
            let interior = media
                .get(&(d.fluid as usize))
                .map(|id| format!("\n        <ref name=\"interior\" id=\"{id}\"/>"))
                .unwrap_or_default();
            let _ = write!(
                self.xml,
                "\n    <shape type=\"sphere\" id=\"droplet{k}\">\n        <point name=\"center\" value=\"{}\"/>\n        <float name=\"radius\" value=\"{}\"/>\n        {}{interior}\n    </shape>\n",
                v3(d.center),
                d.radius,
                dielectric(
                    f.refractive_index,
                    1.0,
                    Vec3::new(t.x.sqrt(), t.y.sqrt(), t.z.sqrt())
                ),
            );
        }
        Ok(())
    }

    fn write_ply(&mut self, rel: &str, mesh: &PlyMesh) -> Result<(), CliError> {
        let path = self.dir.join(rel);
        std::fs::write(&path, mesh.encode())
            .with_context(|| format!("cannot write {}", path.display()))
            .map_err(CliError::runtime)?;
        self.meshes.push(path);
        Ok(())
    }
}

fn side_name(m: Medium) -> String {
    match m.fluid_index() {
        None => "air".into(),
        Some(k) => format!("fluid{k}"),
    }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace("--", "- -")
}

fn rgb_tex(c: Vec3) -> String {
    format!("<rgb name=\"reflectance\" value=\"{}\"/>", rgb(c))
}

fn diffuse_bsdf(reflectance: &str) -> String {
    // Ours shade both sides of a surface; Mitsuba's diffuse is black from behind.
    format!(
        "<bsdf type=\"twosided\">\n            <bsdf type=\"diffuse\">\n            {reflectance}\n            </bsdf>\n        </bsdf>"
    )
}

fn dielectric(int_ior: f32, ext_ior: f32, transmittance: Vec3) -> String {
    let t = if transmittance == Vec3::ONE {
        String::new()
    } else {
        format!(
            "\n            <rgb name=\"specular_transmittance\" value=\"{}\"/>",
            rgb(transmittance)
        )
    };
    format!(
        "<bsdf type=\"dielectric\">\n            <float name=\"int_ior\" value=\"{int_ior}\"/>\n            <float name=\"ext_ior\" value=\"{ext_ior}\"/>{t}\n        </bsdf>"
    )
}

/// A purely absorbing medium: Beer–Lambert with σt per metre (our scene units are metres).
/// Mitsuba reads an RGB σt as a reflectance (each channel at most 1): it gets σt / max σt and
/// `scale` = max σt.
fn medium_xml(id: &str, sigma_t: Vec3) -> String {
    let scale = sigma_t.max_element().max(f32::MIN_POSITIVE);
    format!(
        "\n    <medium type=\"homogeneous\" id=\"{id}\">\n        <rgb name=\"sigma_t\" value=\"{}\"/>\n        <float name=\"scale\" value=\"{scale}\"/>\n        <rgb name=\"albedo\" value=\"0 0 0\"/>\n    </medium>\n",
        rgb(sigma_t / scale)
    )
}

/// Half the edge of the rectangle standing for a half-space: far beyond the domain and camera,
/// so its edge never shows.
fn half_space_extent(scene: &Scene, point: Vec3) -> f32 {
    let d = scene.simulation.domain;
    let far = (d.max - d.min).length()
        + (scene.camera.position - point).length()
        + (d.center() - point).length();
    100.0 * far.max(1.0)
}

/// A triangle mesh as Mitsuba reads it: positions, normals, optional texture coordinates.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlyMesh {
    /// Vertex positions (metres).
    pub positions: Vec<Vec3>,
    /// Unit vertex normals.
    pub normals: Vec<Vec3>,
    /// Texture coordinates (empty, or one per vertex).
    pub uvs: Vec<[f32; 2]>,
    /// Counter-clockwise triangles seen from where the normals point.
    pub triangles: Vec<[u32; 3]>,
}

impl PlyMesh {
    /// Binary little-endian PLY: `x y z nx ny nz [u v]` floats and `vertex_indices` lists.
    pub fn encode(&self) -> Vec<u8> {
        let uv = !self.uvs.is_empty();
        let mut out = format!(
            "ply\nformat binary_little_endian 1.0\ncomment liquidsim export for Mitsuba\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n{}element face {}\nproperty list uchar int vertex_indices\nend_header\n",
            self.positions.len(),
            if uv { "property float u\nproperty float v\n" } else { "" },
            self.triangles.len()
        )
        .into_bytes();
        for (i, (p, n)) in self.positions.iter().zip(&self.normals).enumerate() {
            for f in [p.x, p.y, p.z, n.x, n.y, n.z] {
                out.extend_from_slice(&f.to_le_bytes());
            }
            if let Some(t) = self.uvs.get(i) {
                out.extend_from_slice(&t[0].to_le_bytes());
                out.extend_from_slice(&t[1].to_le_bytes());
            }
        }
        for t in &self.triangles {
            out.push(3);
            for &i in t {
                out.extend_from_slice(&(i as i32).to_le_bytes());
            }
        }
        out
    }
}

/// The triangles `faces` of `mesh` with only the vertices they use.
fn submesh(mesh: &Mesh, faces: &[usize]) -> PlyMesh {
    let mut map = vec![u32::MAX; mesh.positions.len()];
    let mut out = PlyMesh::default();
    for &f in faces {
        let t = mesh.triangles[f].map(|i| {
            let i = i as usize;
            if map[i] == u32::MAX {
                map[i] = out.positions.len() as u32;
                out.positions.push(mesh.positions[i]);
                out.normals.push(mesh.normals[i]);
            }
            map[i]
        });
        out.triangles.push(t);
    }
    out
}

/// Every triangle with its own vertices, flat normals and the texture coordinates our planar
/// checker reads: the two world coordinates other than the face normal's largest axis, over
/// twice the square size (Mitsuba's checkerboard flips colour at every half unit).
fn checker_uv(m: &PlyMesh, size: f32) -> PlyMesh {
    let s = 1.0 / (2.0 * size);
    let mut out = PlyMesh::default();
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        if n == Vec3::ZERO {
            continue;
        }
        let k = out.positions.len() as u32;
        let ab = n.abs();
        for p in [a, b, c] {
            let (x, y) = if ab.x >= ab.y && ab.x >= ab.z {
                (p.y, p.z)
            } else if ab.y >= ab.z {
                (p.x, p.z)
            } else {
                (p.x, p.y)
            };
            out.positions.push(p);
            out.normals.push(n);
            out.uvs.push([x * s, y * s]);
        }
        out.triangles.push([k, k + 1, k + 2]);
    }
    out
}

/// A tessellated surface of `shape` (outward normals, counter-clockwise from outside).
pub(super) fn shape_mesh(shape: &Shape, scene: &Scene) -> Option<PlyMesh> {
    match *shape {
        Shape::Box { min, max } => {
            let h = 0.5 * (max - min);
            Some(frame_box(
                0.5 * (min + max),
                h.x * Vec3::X,
                h.y * Vec3::Y,
                h.z * Vec3::Z,
            ))
        }
        Shape::Plate {
            center,
            u,
            v,
            thickness,
        } => Some(frame_box(
            center,
            u,
            v,
            0.5 * thickness * u.cross(v).normalize_or_zero(),
        )),
        Shape::HalfSpace { point, normal } => {
            let n = normal.normalize_or_zero();
            if n == Vec3::ZERO {
                return None;
            }
            let (a, b) = basis(n);
            let l = half_space_extent(scene, point);
            let c = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
            Some(PlyMesh {
                positions: c
                    .iter()
                    .map(|&(x, y)| point + l * (x * a + y * b))
                    .collect(),
                normals: vec![n; 4],
                uvs: Vec::new(),
                triangles: vec![[0, 1, 2], [0, 2, 3]],
            })
        }
        Shape::Sphere { center, radius } => Some(capsule(center, center, radius)),
        Shape::Capsule { a, b, radius } => Some(capsule(a, b, radius)),
        Shape::Mesh(ref m) => m.geometry.as_deref().map(|g| {
            let mut out = solid_mesh(g, m.smooth);
            // A moving solid's triangles at its pose (the identity leaves them as they are).
            if !m.pose.is_identity() {
                out.positions.iter_mut().for_each(|p| *p = m.pose.apply(*p));
                out.normals
                    .iter_mut()
                    .for_each(|n| *n = m.pose.apply_vector(*n));
            }
            out
        }),
    }
}

/// A mesh solid's triangles: shared vertices with the angle-weighted vertex normals when it is
/// shaded smooth, else three vertices of each triangle with its own normal (flat facets).
fn solid_mesh(g: &liquidsim_scene::TriMesh, smooth: bool) -> PlyMesh {
    if smooth {
        return PlyMesh {
            positions: g.positions().to_vec(),
            normals: g.vertex_normals().to_vec(),
            uvs: Vec::new(),
            triangles: g.triangles().to_vec(),
        };
    }
    let mut m = PlyMesh::default();
    for (i, t) in g.triangles().iter().enumerate() {
        let n = g.face_normal(i as u32);
        let k = m.positions.len() as u32;
        for &v in t {
            m.positions.push(g.positions()[v as usize]);
            m.normals.push(n);
        }
        m.triangles.push([k, k + 1, k + 2]);
    }
    m
}

/// The six faces of the box `c ± x ± y ± z` (a right-handed frame), four vertices each.
fn frame_box(c: Vec3, x: Vec3, y: Vec3, z: Vec3) -> PlyMesh {
    let mut m = PlyMesh::default();
    // Each face: its outward axis and two in-plane axes with a × b along the outward one.
    for (n, a, b) in [
        (x, y, z),
        (-x, z, y),
        (y, z, x),
        (-y, x, z),
        (z, x, y),
        (-z, y, x),
    ] {
        let k = m.positions.len() as u32;
        let un = n.normalize_or_zero();
        for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            m.positions.push(c + n + s * a + t * b);
            m.normals.push(un);
        }
        m.triangles.push([k, k + 1, k + 2]);
        m.triangles.push([k, k + 2, k + 3]);
    }
    m
}

/// A capsule around the segment `a`–`b` (a sphere when they coincide): two hemispheres of
/// `radius` joined by a cylinder, 32 × 48 quads.
fn capsule(a: Vec3, b: Vec3, radius: f32) -> PlyMesh {
    const STACKS: u32 = 32;
    const SLICES: u32 = 48;
    let axis = (b - a).normalize_or(Vec3::Y);
    let (e1, e2) = basis(axis);
    let mut m = PlyMesh::default();
    // Rings from the pole beyond `b` to the pole beyond `a`; the equator ring appears twice,
    // once at each end of the cylinder.
    let mut rings = Vec::new();
    for i in 0..=STACKS {
        let theta = std::f32::consts::PI * i as f32 / STACKS as f32;
        rings.push((theta, if 2 * i <= STACKS { b } else { a }));
        if 2 * i == STACKS {
            rings.push((theta, a));
        }
    }
    for &(theta, c) in &rings {
        for j in 0..SLICES {
            let phi = std::f32::consts::TAU * j as f32 / SLICES as f32;
            let d = theta.cos() * axis + theta.sin() * (phi.cos() * e1 + phi.sin() * e2);
            m.positions.push(c + radius * d);
            m.normals.push(d);
        }
    }
    let last = rings.len() as u32 - 1;
    for r in 0..last {
        for j in 0..SLICES {
            let j1 = (j + 1) % SLICES;
            let (p, q) = (r * SLICES, (r + 1) * SLICES);
            // Seen from outside, down the rings (away from `b`) then along φ is
            // counter-clockwise: e1 × e2 = axis. The pole rings are one point each, so the
            // quads next to them are single triangles.
            if r + 1 != last {
                m.triangles.push([p + j, q + j, q + j1]);
            }
            if r != 0 {
                m.triangles.push([p + j, q + j1, p + j1]);
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn outward(m: &PlyMesh, center: Vec3) -> bool {
        m.triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let n = (b - a).cross(c - a);
            n.dot((a + b + c) / 3.0 - center) > 0.0
        })
    }

    fn volume(m: &PlyMesh) -> f32 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn generated_solids_are_closed_outward_and_of_their_volume() {
        let b = frame_box(
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::X,
            2.0 * Vec3::Y,
            0.5 * Vec3::Z,
        );
        assert!(outward(&b, Vec3::new(1.0, 2.0, 3.0)));
        assert!((volume(&b) - 8.0).abs() < 1e-4, "{}", volume(&b));
        let (a, bb, r) = (Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), 0.25);
        let c = capsule(a, bb, r);
        assert!(outward(&c, Vec3::new(0.0, 0.0, 0.5)));
        let exact = std::f32::consts::PI * r * r * (1.0 + 4.0 / 3.0 * r);
        // 32 × 48 facets fall short of the round volume by well under 1 %.
        assert!(
            (volume(&c) / exact - 1.0).abs() < 0.01,
            "{} vs {exact}",
            volume(&c)
        );
    }

    #[test]
    fn checker_coordinates_pick_our_squares() {
        // Mitsuba: color0 where ⌊2u⌋ + ⌊2v⌋ is even; ours: `diffuse` where ⌊x/s⌋ + ⌊z/s⌋ is
        // even on a floor.
        let s = 0.3;
        let floor = PlyMesh {
            positions: vec![
                Vec3::new(-1.0, 0.0, -1.0),
                Vec3::new(1.0, 0.0, 1.0),
                Vec3::new(1.0, 0.0, -1.0),
            ],
            normals: vec![Vec3::Y; 3],
            uvs: Vec::new(),
            triangles: vec![[0, 1, 2]],
        };
        let m = checker_uv(&floor, s);
        for (p, uv) in m.positions.iter().zip(&m.uvs) {
            let ours = ((p.x / s).floor() as i64 + (p.z / s).floor() as i64) & 1;
            let theirs = ((2.0 * uv[0]).floor() as i64 + (2.0 * uv[1]).floor() as i64) & 1;
            assert_eq!(ours, theirs, "{p}");
        }
    }

    #[test]
    fn moving_solids_are_written_at_their_pose_at_the_frame_time() {
        let text = r#"
[simulation]
domain = { min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }
[[fluids]]
name = "water"
spacing = 0.05
[[solids]]
shape = { kind = "sphere", center = [0.0, 0.25, 0.0], radius = 0.125 }
boundary_particles = false
motion = [{ t = 0.0 }, { t = 1.0, translate = [0.5, 0.0, 0.0] }]
[[solids]]
shape = { kind = "box", min = [-0.5, 0.0, -0.25], max = [0.5, 0.25, 0.25] }
boundary_particles = false
spin = { axis = [0, 1, 0], degrees_per_second = 90 }
"#;
        let scene = liquidsim_scene::parse_scene(text, Path::new("m.toml")).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let xml = |t: f64| {
            let out = export_mitsuba(&scene, None, t, dir.path()).unwrap();
            std::fs::read_to_string(out.xml).unwrap()
        };
        let start = xml(0.0);
        assert!(start.contains("value=\"0, 0.25, 0\""), "{start}");
        let half = xml(0.5);
        assert!(half.contains("value=\"0.25, 0.25, 0\""), "{half}");
        // The spinning box a quarter turn on (t = 1 s): a cube whose frame maps x to -z.
        let turned = xml(1.0);
        let cube = &turned[turned.find("id=\"solid1\"").unwrap()..];
        let m = cube.split("matrix value=\"").nth(1).unwrap();
        let nums: Vec<f32> = m
            .split('"')
            .next()
            .unwrap()
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        // Row-major to_world: its first column is the image of x (half-edge 0.5 along -z).
        let x_image = Vec3::new(nums[0], nums[4], nums[8]);
        assert!((x_image - Vec3::new(0.0, 0.0, -0.5)).length() < 1e-5, "{m}");
    }

    #[test]
    fn a_moving_mesh_solid_is_written_with_its_triangles_at_the_pose() {
        let text = r#"
[simulation]
domain = { min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }
[[fluids]]
name = "water"
spacing = 0.05
[[solids]]
shape = { kind = "sphere", center = [0.0, 0.25, 0.0], radius = 0.125 }
boundary_particles = false
spin = { axis = [0, 1, 0], center = [0.0, 0.0, 0.0], degrees_per_second = 90 }
"#;
        let mut scene = liquidsim_scene::parse_scene(text, Path::new("m.toml")).unwrap();
        let (v, f) = liquidsim_scene::trimesh::cube(Vec3::new(0.5, 0.0, 0.0), 0.2, Vec3::ZERO);
        let mesh = liquidsim_scene::TriMesh::new(Path::new("cube"), v, f).unwrap();
        scene.solids[0].shape = Shape::Mesh(liquidsim_scene::MeshSolid::from_geometry(
            "cube",
            mesh.clone(),
        ));
        // A quarter turn about y through the origin (t = 1 s) takes x to -z.
        let pose = scene.solids[0].pose_at(1.0);
        let ply = shape_mesh(&scene.solids[0].shape_at(1.0), &scene).unwrap();
        assert_eq!(ply.positions.len(), 3 * mesh.triangles().len());
        for (k, t) in mesh.triangles().iter().enumerate() {
            for (c, &v) in t.iter().enumerate() {
                let want = pose.apply(mesh.positions()[v as usize]);
                assert!((ply.positions[3 * k + c] - want).length() < 1e-6);
            }
            let n = pose.apply_vector(mesh.face_normal(k as u32));
            assert!((ply.normals[3 * k] - n).length() < 1e-6);
        }
        let centre = ply.positions.iter().copied().sum::<Vec3>() / ply.positions.len() as f32;
        assert!(
            (centre - Vec3::new(0.0, 0.0, -0.5)).length() < 1e-5,
            "{centre}"
        );
        // At rest (t = 0) the triangles are the file's, bit for bit.
        let rest = shape_mesh(&scene.solids[0].shape_at(0.0), &scene).unwrap();
        let flat = shape_mesh(&scene.solids[0].shape, &scene).unwrap();
        assert_eq!(rest.positions, flat.positions);
    }
}
