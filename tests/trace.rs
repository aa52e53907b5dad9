//! The tracer, checked by properties of small renders (64 × 48) and by its failure modes.

use approx::assert_abs_diff_eq;
use assert_cmd::Command;
use luz::report::Lang;
use luz::report::Value;
use luz::trace::RenderOptions;
use luz::trace::scene::{Scene, SceneSpec};
use serde_json::json;

fn scene(v: serde_json::Value) -> Scene {
    SceneSpec::from_json(&v.to_string())
        .unwrap()
        .build()
        .unwrap()
}

fn render(s: &Scene) -> luz::image::Image {
    s.render(&RenderOptions::default(), &|_| {}).unwrap().0
}

fn camera(pos: [f64; 3], at: [f64; 3]) -> serde_json::Value {
    json!({ "position": pos, "look_at": at, "up": [0, 1, 0], "vfov": 50, "width": 64, "height": 48 })
}

fn floor_and_ball(with_ball: bool) -> serde_json::Value {
    let mut objects = vec![
        json!({ "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white" }),
    ];
    if with_ball {
        objects.push(
            json!({ "type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "white" }),
        );
    }
    json!({
        "camera": camera([0.0, 6.0, 6.0], [0.0, 0.0, 0.0]), "ambient": 0.1,
        "materials": { "white": { "color": 0.8, "ka": 1.0, "kd": 0.9 } },
        "lights": [ { "type": "point", "position": [0, 6, 0], "intensity": 1.0 } ],
        "objects": objects
    })
}

#[test]
fn a_point_in_shadow_is_darker_than_the_same_point_lit() {
    // The light at (0, 6, 0) is 5 above the ball's centre, so the ball's shadow on the floor is
    // the disc of radius 6 tan(asin(1/5)) = 1.22 around the origin. The floor point (0, 0, 1) is
    // in it and, seen from the camera at (0, 6, 6), in front of the ball: find its pixel.
    let with = scene(floor_and_ball(true));
    let without = scene(floor_and_ball(false));
    let p = with
        .camera
        .view()
        .transform_point3(glam::DVec3::new(0.0, 0.0, 1.0));
    let clip = with.camera.viewport() * with.camera.projection(0.1, 100.0) * p.extend(1.0);
    let (x, y) = ((clip.x / clip.w) as usize, (clip.y / clip.w) as usize);
    let (a, b) = (render(&with).pixel(x, y), render(&without).pixel(x, y));
    // In shadow only the ambient term remains: k_a I_A C = 0.1 · 0.8.
    assert_abs_diff_eq!(a[0], 0.08, epsilon = 1e-12);
    assert!(b[0] > a[0] + 0.3, "lit {b:?} vs shadowed {a:?}");
}

#[test]
fn no_shadow_acne_on_a_lit_floor() {
    // A floor lit by a distant light, nothing to shadow it: every floor pixel has the same colour
    // (k_d C I cos θ + k_a I_A C); a surface that shadowed itself would leave dark speckles.
    let s = scene(json!({
        "camera": camera([0.0, 2.0, 6.0], [0.0, 0.0, 0.0]), "ambient": 0.1, "background": 0.0,
        "materials": { "white": { "color": 1.0, "ka": 1.0, "kd": 0.5 } },
        "lights": [ { "type": "distant", "direction": [0.3, -1, -0.2], "intensity": 1.0 } ],
        "objects": [ { "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white" } ]
    }));
    let cos = 1.0 / glam::DVec3::new(0.3, -1.0, -0.2).length();
    let expect = 0.5 * cos + 0.1;
    let im = render(&s);
    let floor: Vec<[f64; 3]> = im.pixels().iter().copied().filter(|p| p[0] > 0.0).collect();
    assert!(floor.len() > 1000);
    for p in floor {
        assert_abs_diff_eq!(p[0], expect, epsilon = 1e-12);
    }
}

#[test]
fn a_mirror_returns_the_colour_of_what_it_faces() {
    // A perfect mirror at z = 0 facing the camera at z = 5; behind the camera, a red wall at z = 8
    // lit head-on by a point light at (0, 0, 6). The centre pixel sees the wall's centre through
    // the mirror: k_d C I (N·L) = 0.9 · (1, 0.1, 0.1) · 1 · 1.
    let s = scene(json!({
        "camera": camera([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]), "background": [0.0, 1.0, 0.0],
        "materials": {
            "mirror": { "color": 1.0, "kd": 0.0, "mirror": 1.0 },
            "red": { "color": [1.0, 0.1, 0.1], "kd": 0.9 }
        },
        "lights": [ { "type": "point", "position": [0, 0, 6], "intensity": 1.0 } ],
        "objects": [
            { "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "mirror" },
            { "type": "plane", "point": [0, 0, 8], "normal": [0, 0, -1], "material": "red", "bounds": { "min": [-50, -50, 7], "max": [50, 50, 9] } }
        ]
    }));
    let c = render(&s).pixel(32, 24);
    // The ray through the pixel's centre, by hand: it meets the mirror after 5/|d_z| and the wall
    // 8/|d_z| later, off the axis by (d_x, d_y) · 13/|d_z|; there N·L = 2/|L|, L = (0, 0, 6) − P.
    let d = s.camera.ray(32.5, 24.5).direction;
    let off = glam::DVec2::new(d.x, d.y) * (13.0 / d.z.abs());
    let n_dot_l = 2.0 / (4.0 + off.length_squared()).sqrt();
    // The reflected ray starts 1e-7 off the mirror (the offset along the normal), which moves
    // the wall point by about as much: 1e-9 covers it.
    assert_abs_diff_eq!(c[0], 0.9 * n_dot_l, epsilon = 1e-9);
    assert_abs_diff_eq!(c[1], 0.09 * n_dot_l, epsilon = 1e-9);
}

#[test]
fn a_glass_sphere_inverts_what_is_behind_it() {
    // A ball lens (n = 1.5, R = 1, focal length nR/(2(n − 1)) = 1.5 from its centre) in front of a
    // backdrop 5 behind it: red above y = 0, blue below. Through the ball the image is upside
    // down: a pixel above the centre shows blue, one below shows red.
    let s = scene(json!({
        "camera": camera([0.0, 0.0, 6.0], [0.0, 0.0, 0.0]), "ambient": 1.0,
        "materials": {
            "glass": { "color": 1.0, "kd": 0.0, "transparency": 1.0, "ior": 1.5, "fresnel": false },
            "red": { "color": [1.0, 0.0, 0.0], "ka": 1.0, "kd": 0.0 },
            "blue": { "color": [0.0, 0.0, 1.0], "ka": 1.0, "kd": 0.0 }
        },
        "lights": [],
        "objects": [
            { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass" },
            { "type": "plane", "point": [0, 0, -5], "normal": [0, 0, 1], "material": "red", "bounds": { "min": [-50, 0, -6], "max": [50, 50, -4] } },
            { "type": "plane", "point": [0, 0, -5], "normal": [0, 0, 1], "material": "blue", "bounds": { "min": [-50, -50, -6], "max": [50, 0, -4] } }
        ]
    }));
    let im = render(&s);
    let (above, below) = (im.pixel(32, 20), im.pixel(32, 28));
    assert!(
        above[2] > 0.9 && above[0] < 0.1,
        "above the centre: {above:?}"
    );
    assert!(
        below[0] > 0.9 && below[2] < 0.1,
        "below the centre: {below:?}"
    );
    // Outside the ball the backdrop is seen upright.
    assert!(im.pixel(4, 2)[0] > 0.9 && im.pixel(4, 45)[2] > 0.9);
}

fn shipped(name: &str) -> Scene {
    let text = std::fs::read_to_string(format!(
        "{}/exercises/scenes/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let mut spec = SceneSpec::from_json(&text).unwrap();
    spec.camera.width = 64;
    spec.camera.height = 48;
    spec.build().unwrap()
}

#[test]
fn the_image_does_not_depend_on_the_thread_count() {
    let s = shipped("four-spheres.json");
    let opts = RenderOptions {
        samples: 2,
        max_depth: None,
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| s.render(&opts, &|_| {}).unwrap())
    };
    let (a, ca) = run(1);
    let (b, cb) = run(2);
    assert_eq!(a.pixels(), b.pixels(), "bit-identical");
    assert_eq!(ca, cb);
    assert_eq!(a.encode_png(1.0).unwrap(), b.encode_png(1.0).unwrap());
}

#[test]
fn explain_matches_the_pixel() {
    let s = shipped("four-spheres.json");
    let im = render(&s);
    for (x, y) in [(20, 30), (32, 24), (50, 10), (5, 40)] {
        let e = s.explain(x, y, None, Lang::En).unwrap();
        let Value::Vector(c) = &e.answers[0].value else {
            panic!()
        };
        let p = im.pixel(x, y);
        for k in 0..3 {
            assert_abs_diff_eq!(c[k], p[k], epsilon = 1e-12);
        }
    }
}

#[test]
fn the_glass_cube_refracts_like_exercise_6_5() {
    // The central ray meets the top face at 45°; in glass of index √2 it continues at 30° from
    // the vertical (Snell: sin θₜ = sin 45°/√2 = 1/2): direction (0, −cos 30°, −sin 30°).
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/scenes/glass-cube.json"
    ))
    .unwrap();
    let spec = SceneSpec::from_json(&text).unwrap();
    let (w, h) = (spec.camera.width, spec.camera.height);
    let s = spec.build().unwrap();
    let e = s.explain(w / 2, h / 2, None, Lang::En).unwrap();
    let refr = e
        .steps
        .iter()
        .find(|st| st.text.contains("refracted ray"))
        .expect("a refracted ray");
    let Value::Vector(d) = &refr.value else {
        panic!()
    };
    // The pixel centre is half a pixel off the exact 45° ray: allow 1e-3.
    assert_abs_diff_eq!(d[1], -(30f64.to_radians().cos()), epsilon = 1e-3);
    assert_abs_diff_eq!(d[2], -0.5, epsilon = 1e-3);
}

#[test]
fn an_extended_light_casts_a_penumbra() {
    // A small disc light above a ball: between the umbra under the ball and the fully lit floor
    // far away, the floor takes intermediate values.
    let s = scene(json!({
        "camera": { "position": [0, 8, 0.01], "look_at": [0, 0, 0], "up": [0, 0, -1], "vfov": 60, "width": 64, "height": 48 },
        "materials": { "white": { "color": 1.0, "kd": 1.0 } },
        "lights": [ { "type": "disc", "center": [0, 4, 0], "normal": [0, -1, 0], "radius": 1.0, "intensity": 1.0, "samples": 64 } ],
        "objects": [
            { "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "white" },
            { "type": "sphere", "center": [0, 1.2, 0], "radius": 0.6, "material": "white" }
        ]
    }));
    let im = render(&s);
    let row: Vec<f64> = (0..64).map(|x| im.pixel(x, 24)[0]).collect();
    let distinct: std::collections::BTreeSet<u64> = row.iter().map(|v| (v * 1e6) as u64).collect();
    assert!(
        distinct.len() > 20,
        "a gradual penumbra: {} distinct values",
        distinct.len()
    );
}

fn luz() -> Command {
    Command::cargo_bin("luz").unwrap()
}

#[test]
fn bad_scenes_are_exit_2_and_write_nothing() {
    let dir = std::env::temp_dir().join(format!("luz-trace-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/scenes/four-spheres.json"
    ))
    .unwrap();
    let mut cases: Vec<(String, &str)> = Vec::new();
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["colour"] = json!(1);
    cases.push((v.to_string(), "colour"));
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["objects"][0]["radius"] = json!(-2);
    cases.push((v.to_string(), "objects[0]"));
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["materials"]["glass"]["ior"] = json!(0);
    cases.push((v.to_string(), "ior"));
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["camera"]["width"] = json!(0);
    cases.push((v.to_string(), "camera"));
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["objects"][1]["material"] = json!("jade");
    cases.push((v.to_string(), "jade"));
    // A camera so far from what it looks at that the distance overflows: named, once.
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["camera"]["position"] = json!([1e308, 0.0, 0.0]);
    cases.push((v.to_string(), ": camera.look_at: is too far from position"));
    let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
    v["camera"]["look_at"] = v["camera"]["position"].clone();
    cases.push((
        v.to_string(),
        ": camera.look_at: is the camera's own position",
    ));
    for (k, (text, needle)) in cases.iter().enumerate() {
        let scene = dir.join(format!("bad{k}.json"));
        std::fs::write(&scene, text).unwrap();
        let out = dir.join(format!("bad{k}.png"));
        let a = luz()
            .args([
                "trace",
                scene.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ])
            .assert()
            .code(2);
        let err = String::from_utf8_lossy(&a.get_output().stderr).to_string();
        assert!(err.contains(needle), "{needle:?} in {err}");
        assert!(!out.exists());
    }
    // An image of 100000 × 100000 pixels is refused before anything is allocated or written.
    let scene = dir.join("ok.json");
    std::fs::write(&scene, &good).unwrap();
    let out = dir.join("huge.png");
    let a = luz()
        .args([
            "trace",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "100000",
            "--height",
            "100000",
        ])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&a.get_output().stderr).contains("pixels"));
    assert!(!out.exists());
    luz()
        .args(["trace", scene.to_str().unwrap(), "--explain", "5000,1"])
        .assert()
        .code(2);
    luz()
        .args(["trace", scene.to_str().unwrap(), "--explain", "a,b"])
        .assert()
        .code(2);
}

#[test]
fn trace_writes_png_and_ppm_and_reports_stats() {
    let dir = std::env::temp_dir().join(format!("luz-trace-ok-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/scenes/quadrics.json"
    );
    let png = dir.join("q.png");
    let a = luz()
        .args([
            "trace",
            scene,
            "-o",
            png.to_str().unwrap(),
            "--width",
            "64",
            "--height",
            "48",
            "--stats",
            "--quiet",
        ])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&a.get_output().stdout).to_string();
    assert!(
        text.contains("3072 primary") && text.contains("rays per second"),
        "{text}"
    );
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
    let ppm = dir.join("q.ppm");
    luz()
        .args([
            "trace",
            scene,
            "-o",
            ppm.to_str().unwrap(),
            "--width",
            "8",
            "--height",
            "6",
        ])
        .assert()
        .success();
    assert!(std::fs::read(&ppm).unwrap().starts_with(b"P6\n8 6\n255\n"));
    let e = luz()
        .args([
            "trace",
            scene,
            "--width",
            "64",
            "--height",
            "48",
            "--explain",
            "32,30",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&e.get_output().stdout).unwrap();
    assert_eq!(v["id"], "pixel 32,30");
}

#[test]
fn a_mesh_scene_loads_its_obj_files_and_renders() {
    use std::collections::BTreeMap;
    let dir = format!("{}/exercises/scenes", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(format!("{dir}/mesh.json")).unwrap();
    let mut spec = SceneSpec::from_json(&text).unwrap();
    spec.camera.width = 64;
    spec.camera.height = 48;
    let meshes: BTreeMap<String, String> = spec
        .mesh_files()
        .iter()
        .map(|f| {
            (
                f.to_string(),
                std::fs::read_to_string(format!("{dir}/{f}")).unwrap(),
            )
        })
        .collect();
    let scene = spec.build_with_meshes(&meshes).unwrap();
    // 48 × 24 quads of the torus, 20 faces of the icosahedron, the floor.
    assert_eq!(scene.objects.len(), 2 * 48 * 24 + 20 + 1);
    assert!(scene.uses_bvh());
    // The same image through the BVH and through the flat list.
    let opts = luz::trace::RenderOptions::default();
    let (a, _) = scene.render(&opts, &|_| {}).unwrap();
    let (b, _) = scene
        .clone()
        .with_bvh_from(usize::MAX)
        .render(&opts, &|_| {})
        .unwrap();
    assert_eq!(a.to_rgb8(1.0), b.to_rgb8(1.0));
    // A smooth triangle's normal is interpolated: the torus's outermost point faces +x.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 1 0 1\nf 1//1 2//2 3//3\n";
    let one = SceneSpec::from_json(
        r#"{ "camera": { "position": [0.3,0.3,5], "look_at": [0.3,0.3,0], "up": [0,1,0], "vfov": 5,
        "width": 1, "height": 1 }, "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
        "objects": [ { "type": "mesh", "obj": "t.obj", "material": "m" } ] }"#,
    )
    .unwrap();
    let s = one
        .build_with_meshes(&BTreeMap::from([("t.obj".into(), obj.into())]))
        .unwrap();
    let e = s.explain(0, 0, None, luz::report::Lang::En).unwrap();
    let hit = &e.steps[1].text;
    assert!(
        !hit.contains("N = (0, 0, 1)"),
        "the normal was not interpolated: {hit}"
    );
}

#[test]
fn a_broken_mesh_is_refused_not_a_panic() {
    use std::collections::BTreeMap;
    let spec = SceneSpec::from_json(
        r#"{ "camera": { "position": [0,0,5], "look_at": [0,0,0], "up": [0,1,0], "vfov": 45,
        "width": 8, "height": 8 }, "materials": { "m": { "color": 1.0, "kd": 1.0 } }, "lights": [],
        "objects": [ { "type": "mesh", "obj": "bad.obj", "material": "m" } ] }"#,
    )
    .unwrap();
    for bad in [
        "v 0 0 0\nf 1 2 3\n",
        "nonsense\n",
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
        "",
    ] {
        let e = spec
            .build_with_meshes(&BTreeMap::from([("bad.obj".into(), bad.into())]))
            .unwrap_err();
        assert!(e.to_string().contains("objects[0].obj"), "{bad:?}: {e}");
    }
}

/// The tone map's table and comparisons give `tone_map`'s level for every value next to each of
/// the 255 thresholds (±8 ulps), and for 100,000 values spread over 12 decades, at three
/// exposures.
#[test]
fn the_tone_map_table_is_the_formula_at_every_threshold() {
    use luz::image::{ToneMap, tone_map};
    for exposure in [1.0, 0.37, 2.5] {
        let map = ToneMap::new(exposure);
        for level in 0..255 {
            let t = ((level as f64 + 0.5) / 255.0).powf(2.2) / exposure;
            for k in -8i64..=8 {
                let v = f64::from_bits((t.to_bits() as i64 + k) as u64);
                assert_eq!(
                    map.apply(v),
                    tone_map(v, exposure),
                    "{v:e} at exposure {exposure}"
                );
            }
        }
        for k in 0..100_000 {
            let v = 10f64.powf(-10.0 + 12.0 * k as f64 / 100_000.0);
            assert_eq!(
                map.apply(v),
                tone_map(v, exposure),
                "{v:e} at exposure {exposure}"
            );
        }
    }
}

/// The book's gallery cannot drift from the code: every eighth row (and the last) of each
/// committed image (`book/src/images/NAME.png`, 512 × 384, 2 × 2 samples, as the tracer
/// chapter says) is traced again and must be the same bytes. Regenerate an image with
/// `luz trace exercises/scenes/NAME.json --width 512 --height 384 --samples 2 -o book/src/images/NAME.png`.
#[test]
fn the_gallery_images_are_what_the_code_renders() {
    let root = env!("CARGO_MANIFEST_DIR");
    for name in [
        "four-spheres",
        "glass-cube",
        "mesh",
        "quadrics",
        "room-spot-area",
    ] {
        let path = format!("{root}/exercises/scenes/{name}.json");
        let mut spec = SceneSpec::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap();
        (spec.camera.width, spec.camera.height) = (512, 384);
        let dir = std::path::Path::new(&path).parent().unwrap();
        let meshes = spec
            .mesh_files()
            .into_iter()
            .map(|f| (f.to_string(), std::fs::read_to_string(dir.join(f)).unwrap()))
            .collect();
        let scene = spec.build_with_meshes(&meshes).unwrap();
        let png = std::fs::File::open(format!("{root}/book/src/images/{name}.png")).unwrap();
        let mut reader = png::Decoder::new(png).read_info().unwrap();
        let mut committed = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut committed).unwrap();
        assert_eq!((info.width, info.height), (512, 384), "{name}");
        assert_eq!(info.color_type, png::ColorType::Rgb, "{name}");
        let rows: Vec<usize> = (0..384).step_by(8).chain([383]).collect();
        let opts = RenderOptions {
            samples: 2,
            max_depth: None,
        };
        let traced = scene.render_rows_rgb8(&rows, &opts, 1.0).unwrap();
        for (y, row) in rows.iter().zip(&traced) {
            let want = &committed[y * 512 * 3..(y + 1) * 512 * 3];
            assert!(
                row == want,
                "{name}: row {y} differs from the committed image; regenerate it"
            );
        }
    }
}

/// A coarse sphere of flat triangles with the sphere's normals at its vertices (Phong-shaded)
/// against the sphere itself, lit from the side. Shaded by the interpolated normal the mesh is
/// lit as if it were round, but a shadow ray from the flat triangle towards a light low over
/// the round surface meets the next triangle: along the terminator, points that the sphere
/// shows lit come out black (the "shadow terminator" blotches). Rays that leave a smooth
/// triangle start from the point lifted to the curved surface (`Surface::leaving_point`), and
/// no pixel the sphere shows lit is black on the mesh; from the flat triangle, 6 of its 219 lit
/// pixels were (64 × 48, 12 × 6 facets).
#[test]
fn a_coarse_smooth_mesh_does_not_shadow_itself_along_the_terminator() {
    use std::collections::BTreeMap;
    use std::f64::consts::PI;
    use std::fmt::Write;
    // A UV sphere of radius 1: 12 segments around, 6 rings, normals radial.
    let (segments, rings) = (12, 6);
    let mut obj = String::new();
    for r in 0..=rings {
        let theta = PI * r as f64 / rings as f64;
        for s in 0..segments {
            let phi = 2.0 * PI * s as f64 / segments as f64;
            let (x, y, z) = (
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            );
            writeln!(obj, "v {x} {y} {z}\nvn {x} {y} {z}").unwrap();
        }
    }
    let at = |r: usize, s: usize| r * segments + s % segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let (a, b, c, d) = (at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
            if r > 0 {
                writeln!(obj, "f {a}//{a} {b}//{b} {c}//{c}").unwrap();
            }
            if r + 1 < rings {
                writeln!(obj, "f {a}//{a} {c}//{c} {d}//{d}").unwrap();
            }
        }
    }
    let with = |object: serde_json::Value| {
        json!({ "camera": camera([0.0, 0.0, 4.0], [0.0, 0.0, 0.0]), "background": 0.5,
            "ambient": 0.0, "max_depth": 0,
            "materials": { "m": { "color": 1.0, "kd": 1.0 } },
            "lights": [ { "type": "distant", "direction": [-1.0, -0.2, 0.1], "intensity": 1 } ],
            "objects": [ object ] })
    };
    let mesh = SceneSpec::from_json(
        &with(json!({ "type": "mesh", "obj": "ball.obj", "material": "m" })).to_string(),
    )
    .unwrap()
    .build_with_meshes(&BTreeMap::from([("ball.obj".into(), obj)]))
    .unwrap();
    let sphere = scene(with(
        json!({ "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" }),
    ));
    let (m, s) = (render(&mesh), render(&sphere));
    let (w, h) = (s.width(), s.height());
    let mut lit = 0;
    let mut black = 0;
    for y in 0..h {
        for x in 0..w {
            let (pm, ps) = (m.pixel(x, y)[0], s.pixel(x, y)[0]);
            if ps > 0.05 && ps != 0.5 {
                lit += 1;
                black += usize::from(pm == 0.0);
            }
        }
    }
    assert!(lit > 100, "{lit} lit pixels on the sphere");
    assert_eq!(
        black, 0,
        "{black} of {lit} pixels lit on the sphere are black on the mesh"
    );
}

/// The tracer's own rule for the BVH: spheres stay in the flat list (four at a time) up to
/// `BVH_FROM_SPHERES` − 1 of them, other bounded objects up to `BVH_FROM` − 1, planes apart; and
/// the image is the same whichever way the objects are found.
#[test]
fn the_bvh_is_used_from_the_measured_counts_and_changes_no_pixel() {
    use luz::trace::scene::{BVH_FROM, BVH_FROM_SPHERES};
    let with = |spheres: usize, triangles: usize| {
        let mut objects = vec![
            json!({ "type": "plane", "point": [0, -2, 0], "normal": [0, 1, 0], "material": "m" }),
        ];
        for i in 0..spheres {
            let x = -3.0 + 6.0 * i as f64 / spheres.max(1) as f64;
            objects.push(json!({ "type": "sphere", "center": [x, 0, -1.0 - i as f64 % 3.0], "radius": 0.3, "material": "m" }));
        }
        for i in 0..triangles {
            let y = 0.5 * i as f64;
            objects.push(json!({ "type": "triangle", "a": [-1, y, -4], "b": [1, y, -4], "c": [0, y + 0.4, -4], "material": "m" }));
        }
        scene(json!({
            "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov": 60, "width": 32, "height": 24 },
            "max_depth": 2,
            "materials": { "m": { "color": [0.8, 0.6, 0.4], "kd": 0.8, "ks": 0.2, "mirror": 0.3 } },
            "lights": [ { "type": "point", "position": [2, 4, 3], "intensity": 20 } ],
            "objects": objects
        }))
    };
    assert!(!with(BVH_FROM_SPHERES - 1, 0).uses_bvh());
    assert!(with(BVH_FROM_SPHERES, 0).uses_bvh());
    assert!(!with(BVH_FROM_SPHERES - 1, BVH_FROM - 1).uses_bvh());
    assert!(with(0, BVH_FROM).uses_bvh());
    for s in [
        with(BVH_FROM_SPHERES - 1, BVH_FROM - 1),
        with(BVH_FROM_SPHERES, BVH_FROM),
    ] {
        let flat = s.clone().with_bvh_from(usize::MAX);
        let tree = s.clone().with_bvh_from(0);
        assert!(!flat.uses_bvh() && tree.uses_bvh());
        assert_eq!(render(&flat).to_rgb8(1.0), render(&tree).to_rgb8(1.0));
        assert_eq!(render(&s).to_rgb8(1.0), render(&tree).to_rgb8(1.0));
    }
}
