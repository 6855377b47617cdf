//! Each kind of bad scene gives the expected message: file:line:column, key path, value, reason.

use std::path::Path;

use liquidsim_scene::{SceneError, parse_scene};

const BASE: &str = r#"
[simulation]
domain = { min = [0.0, 0.0, 0.0], max = [1.0, 1.0, 1.0] }

[[fluids]]
name = "water"
spacing = 0.05
"#;

fn problems(text: &str) -> Vec<String> {
    match parse_scene(text, Path::new("bad.toml")) {
        Err(SceneError::Invalid { problems, .. }) => {
            problems.iter().map(|p| p.to_string()).collect()
        }
        Err(other) => panic!("expected validation problems, got: {other}"),
        Ok(_) => panic!("expected validation problems, the scene was accepted"),
    }
}

fn parse_error(text: &str) -> String {
    match parse_scene(text, Path::new("bad.toml")) {
        Err(e @ SceneError::Parse { .. }) => e.to_string(),
        Err(other) => panic!("expected a parse error, got: {other}"),
        Ok(_) => panic!("expected a parse error, the scene was accepted"),
    }
}

/// Line (1-based) of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .map(|i| i + 1)
        .unwrap_or_else(|| panic!("{needle:?} not in text"))
}

#[test]
fn base_scene_is_valid() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    assert_eq!(scene.name, "ok");
    assert_eq!(scene.fluids[0].h(), 0.1);
}

#[test]
fn negative_radius_names_line_column_path_value_reason() {
    let text = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"sphere\", center = [0.5, 0.5, 0.5], radius = -0.2 }}\n"
    );
    let p = problems(&text);
    assert_eq!(p.len(), 1, "{p:?}");
    let line = line_of(&text, "radius = -0.2");
    let col = text.lines().nth(line - 1).unwrap().find("-0.2").unwrap() + 1;
    assert_eq!(
        p[0],
        format!("bad.toml:{line}:{col}: solids[0].shape.radius = -0.2: must be positive")
    );
}

#[test]
fn h_smaller_than_spacing() {
    let text = format!("{BASE}interaction_radius = 0.04\n");
    let p = problems(&text);
    assert_eq!(p.len(), 1, "{p:?}");
    let line = line_of(&text, "interaction_radius");
    assert!(
        p[0].starts_with(&format!(
            "bad.toml:{line}:22: fluids[0].interaction_radius = 0.04: h must exceed"
        )),
        "{}",
        p[0]
    );
}

#[test]
fn nan_is_rejected() {
    let text = format!("{BASE}rest_density = nan\n");
    let p = problems(&text);
    assert!(
        p[0].contains("fluids[0].rest_density = NaN: must be a finite number"),
        "{p:?}"
    );
}

#[test]
fn light_inside_a_solid() {
    let text = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"box\", min = [0.0, 0.0, 0.0], max = [0.5, 0.5, 0.5] }}\n\
         [[lights]]\nkind = \"point\"\nposition = [0.25, 0.25, 0.25]\nintensity = [1.0, 1.0, 1.0]\n"
    );
    let p = problems(&text);
    assert_eq!(p.len(), 1, "{p:?}");
    let line = line_of(&text, "position = [0.25");
    assert!(p[0].starts_with(&format!("bad.toml:{line}:12: lights[0].position = [0.25, 0.25, 0.25]: the light is inside solids[0]")), "{}", p[0]);
}

#[test]
fn emitter_outside_the_domain() {
    let text = format!(
        "{BASE}\n[[emitters]]\nfluid = \"water\"\nposition = [2.0, 0.5, 0.5]\ndirection = [0.0, -1.0, 0.0]\n"
    );
    let p = problems(&text);
    assert_eq!(p.len(), 1, "{p:?}");
    assert!(
        p[0].contains(
            "emitters[0].position = [2, 0.5, 0.5]: emitter outside the simulation domain"
        ),
        "{}",
        p[0]
    );
}

#[test]
fn fluid_name_used_twice_and_unknown_fluid() {
    let text = format!(
        "{BASE}\n[[fluids]]\nname = \"water\"\nspacing = 0.05\n\n[[bodies]]\nfluid = \"oil\"\nshape = {{ kind = \"box\", min = [0.1, 0.1, 0.1], max = [0.2, 0.2, 0.2] }}\n"
    );
    let p = problems(&text);
    assert_eq!(p.len(), 2, "{p:?}");
    assert!(
        p[0].contains("fluids[1].name = \"water\": fluid name already used by fluids[0]"),
        "{}",
        p[0]
    );
    assert!(
        p[1].contains("bodies[0].fluid = \"oil\": no fluid of that name"),
        "{}",
        p[1]
    );
}

#[test]
fn every_problem_is_reported_at_once() {
    let text = r#"
[simulation]
fps = -30
domain = { min = [0.0, 0.0, 0.0], max = [1.0, -1.0, 1.0] }

[[fluids]]
name = "water"
spacing = 0.0
friction = 2.0

[camera]
fov_y = 200.0

[render]
resolution = [0, 100]
"#;
    let p = problems(text);
    let paths: Vec<&str> = p
        .iter()
        .map(|s| {
            s.split(": ")
                .nth(1)
                .unwrap_or("")
                .split(" = ")
                .next()
                .unwrap_or("")
        })
        .collect();
    assert_eq!(
        paths,
        [
            "simulation.fps",
            "simulation.domain.max",
            "fluids[0].spacing",
            "fluids[0].friction",
            "camera.fov_y",
            "render.resolution"
        ],
        "{p:#?}"
    );
}

#[test]
fn unknown_key_is_a_parse_error_with_position_and_path() {
    let text = format!("{BASE}viscosity = 0.1\n");
    let e = parse_error(&text);
    let line = line_of(&text, "viscosity");
    assert!(
        e.starts_with(&format!(
            "bad.toml:{line}:1: fluids[0].viscosity: unknown field `viscosity`"
        )),
        "{e}"
    );
}

#[test]
fn wrong_type_is_a_parse_error_with_path() {
    let text = BASE.replace("spacing = 0.05", "spacing = \"fine\"");
    let e = parse_error(&text);
    assert!(
        e.contains("fluids[0].spacing: invalid type: string \"fine\""),
        "{e}"
    );
}

#[test]
fn missing_domain_is_reported() {
    let e = parse_error("[simulation]\nfps = 30\n[[fluids]]\nname = \"w\"\nspacing = 0.1\n");
    assert!(e.contains("missing field `domain`"), "{e}");
}

#[test]
fn syntax_error_has_line_and_column() {
    let e = parse_error("[simulation\n");
    assert!(e.starts_with("bad.toml:1:"), "{e}");
}

#[test]
fn photon_settings_are_checked_and_default_on() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    assert!(scene.render.caustics);
    assert_eq!(scene.render.photons, 300_000);
    assert_eq!(scene.render.gather_radius, 0.01);
    assert_eq!(scene.render.ambient_light, glam::Vec3::ZERO);
    let text = format!("{BASE}\n[render]\nphotons = 0\ngather_radius = -0.5\n");
    let p = problems(&text).join("\n");
    assert!(
        p.contains("render.photons = 0: must lie in 1..=20000000"),
        "{p}"
    );
    assert!(
        p.contains("render.gather_radius = -0.5: must be positive"),
        "{p}"
    );
    // No photons are needed with caustics off.
    let off = format!("{BASE}\n[render]\ncaustics = false\nphotons = 0\n");
    assert!(parse_scene(&off, Path::new("ok.toml")).is_ok());
}

#[test]
fn bounced_light_settings_are_checked_and_default_on() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    let r = &scene.render;
    assert!(r.indirect);
    assert_eq!(
        (r.global_photons, r.global_radius, r.gather_rays),
        (100_000, 0.03, 16)
    );
    let text = format!(
        "{BASE}\n[render]\nglobal_photons = 3000000\nglobal_radius = 0.0\ngather_rays = 0\n"
    );
    let p = problems(&text).join("\n");
    for want in [
        "render.global_photons = 3000000: must lie in 1..=2000000",
        "render.global_radius = 0: must be positive",
        "render.gather_rays = 0: must lie in 1..=4096",
    ] {
        assert!(p.contains(want), "{want} in {p}");
    }
    // Neither photons nor gathers are needed with bounced light off.
    let off = format!("{BASE}\n[render]\nindirect = false\nglobal_photons = 0\ngather_rays = 0\n");
    assert!(parse_scene(&off, Path::new("ok.toml")).is_ok());
}

#[test]
fn droplet_particles_default_range_and_message() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    assert_eq!(scene.mesh.droplet_particles, 120);
    let off = parse_scene(
        &format!("{BASE}\n[mesh]\ndroplet_particles = 0\n"),
        Path::new("ok.toml"),
    )
    .expect("0 turns droplets off");
    assert_eq!(off.mesh.droplet_particles, 0);
    let text = format!("{BASE}\n[mesh]\ndroplet_particles = 200000\n");
    let p = problems(&text);
    assert_eq!(p.len(), 1, "{p:?}");
    let line = line_of(&text, "droplet_particles = 200000");
    assert!(
        p[0].starts_with(&format!(
            "bad.toml:{line}:21: mesh.droplet_particles = 200000: must be at most 100000"
        )),
        "{}",
        p[0]
    );
    let e = parse_error(&format!("{BASE}\n[mesh]\ndroplet_particles = -1\n"));
    assert!(e.contains("droplet_particles"), "{e}");
}

#[test]
fn surface_tension_and_adhesion_are_checked_and_default_off() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    assert_eq!(
        (scene.fluids[0].surface_tension, scene.fluids[0].adhesion),
        (0.0, 0.0)
    );
    let water = format!("{BASE}surface_tension = 0.0728\nadhesion = 0.5\n");
    let scene = parse_scene(&water, Path::new("ok.toml")).expect("valid");
    assert_eq!(scene.fluids[0].surface_tension, 0.0728);
    let text = format!("{BASE}surface_tension = -0.07\nadhesion = 2.5\n");
    let p = problems(&text).join("\n");
    for want in [
        "fluids[0].surface_tension = -0.07: must not be negative",
        "fluids[0].adhesion = 2.5: must lie in [0, 2]",
    ] {
        assert!(p.contains(want), "{want} in {p}");
    }
    // A tension whose capillary waves the time step cannot follow.
    let stiff = BASE
        .replace("[simulation]\n", "[simulation]\ntime_step = 0.01\n")
        .replace(
            "spacing = 0.05",
            "spacing = 0.001\nsurface_tension = 0.0728",
        );
    let p = problems(&stiff).join("\n");
    assert!(
        p.contains("fluids[0].surface_tension = 0.0728: needs a time step of at most 7.393e-4 s"),
        "{p}"
    );
    // Adhesion without surface tension is valid but has no effect: a warning.
    let idle = format!("{BASE}adhesion = 1.0\n");
    let scene = parse_scene(&idle, Path::new("ok.toml")).expect("valid");
    let w = liquidsim_scene::validate::ineffective(&scene);
    assert!(w.iter().any(|p| p.path == "fluids[0].adhesion"), "{w:?}");
}

#[test]
fn mesh_anisotropic_defaults_on_and_takes_a_bool() {
    let scene = parse_scene(BASE, Path::new("ok.toml")).expect("valid");
    assert!(scene.mesh.anisotropic);
    let text = format!("{BASE}\n[mesh]\nanisotropic = false\n");
    let scene = parse_scene(&text, Path::new("ok.toml")).expect("valid");
    assert!(!scene.mesh.anisotropic);
    let e = parse_error(&format!("{BASE}\n[mesh]\nanisotropic = 1\n"));
    assert!(e.contains("mesh.anisotropic"), "{e}");
}

#[test]
fn a_mesh_solid_may_move() {
    let text = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"mesh\", path = \"knot.obj\" }}\n\
         spin = {{ axis = [0, 1, 0], degrees_per_second = 10 }}\n"
    );
    let p = problems(&text);
    assert!(!p.iter().any(|m| m.contains("solids[0].spin")), "{p:?}");
}

#[test]
fn solid_motion_is_checked_with_key_paths() {
    let ok = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"sphere\", center = [0.5, 0.5, 0.5], radius = 0.1 }}\n\
         motion = [{{ t = 0.0 }}, {{ t = 1.0, translate = [0.1, 0, 0], rotate = [0, 0, 30] }}]\n"
    );
    let scene = parse_scene(&ok, Path::new("ok.toml")).expect("valid");
    assert!(scene.solids[0].is_moving());
    let text = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"sphere\", center = [0.5, 0.5, 0.5], radius = 0.1 }}\n\
         motion = [\n  {{ t = 1.0 }},\n  {{ t = 0.5, rotate = {{ axis = [0, 2, 0], degrees = 10 }} }},\n  \
         {{ t = 2.0, rotate = {{ axis = [0, 1, 0], degrees = 200 }} }},\n]\n\
         [[solids]]\nshape = {{ kind = \"sphere\", center = [0.5, 0.5, 0.5], radius = 0.1 }}\n\
         spin = {{ axis = [0, 0, 0], degrees_per_second = 10 }}\n\
         motion = [{{ t = 0.0, rotate = {{ axis = [0, 0, 0], degrees = 5 }} }}]\n"
    );
    let p = problems(&text);
    assert_eq!(p.len(), 5, "{p:?}");
    let line = line_of(&text, "t = 0.5");
    assert!(
        p[0].starts_with(&format!("bad.toml:{line}:"))
            && p[0].ends_with(
                "solids[0].motion[1].t = 0.5: keyframe times must increase: the previous \
                 keyframe is at t = 1"
            ),
        "{p:?}"
    );
    let rest = &p[1..];
    for want in [
        "solids[0].motion[2].rotate.degrees = 190: turns 180° or more",
        "solids[1].spin = { .. }: a solid has either motion keyframes or a spin, not both",
        "solids[1].spin.axis = [0, 0, 0]: must not be the zero vector",
        "solids[1].motion[0].rotate.axis = [0, 0, 0]: must not be the zero vector",
    ] {
        assert!(rest.iter().any(|m| m.contains(want)), "{want} not in {p:?}");
    }
    let unknown = format!(
        "{BASE}\n[[solids]]\nshape = {{ kind = \"sphere\", center = [0.5, 0.5, 0.5], radius = 0.1 }}\n\
         spin = {{ axis = [0, 1, 0], degrees_per_second = 10, phase = 3 }}\n"
    );
    assert!(
        parse_error(&unknown).contains("phase"),
        "{}",
        parse_error(&unknown)
    );
}
