//! A mesh solid clips the surface as the shape it approximates: a block of liquid around a
//! sphere, clipped by the analytic sphere and by a 5 120-triangle icosphere, gives the same
//! volume, area and flush contact.

mod common;

use std::path::Path;

use common::*;
use glam::Vec3;
use liquidsim_mcubes::{MeshParams, mesh_particles};
use liquidsim_scene::trimesh::icosphere;
use liquidsim_scene::{MeshSolid, Shape, TriMesh};

const S: f32 = 0.01;
const C: Vec3 = Vec3::new(0.08, 0.0, 0.08);
const R: f32 = 0.05;

#[test]
fn icosphere_clips_the_surface_as_the_sphere_does() {
    for aniso in [false, true] {
        // A 16 × 10 × 16 block with a half ball of radius 5 s sunk into its floor.
        let mesh_for = |shape: Shape| {
            let p = lattice(Vec3::ZERO, [16, 10, 16], S, 0.1, 5, |p| {
                (p - C).length() > R
            });
            let mut params = MeshParams::new(0.5 * S, 2.0 * S).with_spacings(vec![S]);
            params.anisotropic = aniso;
            mesh_particles(&frame(p), &params, &[shape], None).unwrap()
        };
        let analytic = mesh_for(Shape::Sphere {
            center: C,
            radius: R,
        });
        let (v, f) = icosphere(C, R, 4);
        let ico = TriMesh::new(Path::new("ico"), v, f).unwrap();
        let triangulated = mesh_for(Shape::Mesh(MeshSolid::from_geometry("ico", ico.clone())));
        let (va, vt) = (analytic.signed_volume(), triangulated.signed_volume());
        let (aa, at) = (analytic.area(), triangulated.area());
        eprintln!(
            "anisotropic {aniso}: volume {va:.6e} vs {vt:.6e} ({:+.3} %), area {aa:.5} vs {at:.5} ({:+.3} %)",
            100.0 * (vt / va - 1.0),
            100.0 * (at / aa - 1.0)
        );
        assert!((vt / va - 1.0).abs() < 0.005, "volume {vt} vs {va}");
        assert!((at / aa - 1.0).abs() < 0.01, "area {at} vs {aa}");
        // Flush on the mesh as on the sphere: no vertex inside it beyond a hair.
        let deepest = triangulated
            .positions
            .iter()
            .map(|&p| ico.signed_distance(p))
            .fold(f32::INFINITY, f32::min);
        assert!(
            deepest > -0.05 * S,
            "a vertex {deepest} m inside the icosphere"
        );
    }
}
