//! `luz radiosity` and `luz study radiosity` from the command line: outputs and bad input.

use assert_cmd::Command;
use std::path::PathBuf;

fn luz() -> Command {
    Command::cargo_bin("luz").unwrap()
}

fn room(name: &str) -> String {
    format!("{}/exercises/rooms/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("luz-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &std::path::Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn solves_and_renders_the_unit_cube() {
    let dir = scratch("cube");
    let png = dir.join("cube.png");
    let a = luz()
        .args(["radiosity", &room("unit-cube.json"), "-o"])
        .arg(&png)
        .assert()
        .success();
    let text = String::from_utf8_lossy(&a.get_output().stdout).to_string();
    assert!(
        text.contains("96 patches") && text.contains("Gauss–Seidel"),
        "{text}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // No temporary file is left beside it.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn json_output_has_every_patch() {
    let out = luz()
        .args([
            "radiosity",
            &room("cornell-box.json"),
            "--subdivision",
            "4",
            "--format",
            "json",
            "--resolution",
            "16",
            "--solver",
            "jacobi",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let patches = v["patches"].as_array().unwrap();
    assert_eq!(patches.len(), 19 * 16);
    assert!(patches.iter().all(|p| {
        p["radiosity"]
            .as_array()
            .unwrap()
            .iter()
            .all(|b| b.as_f64().unwrap() >= 0.0)
    }));
    assert_eq!(v["channels"].as_array().unwrap().len(), 3);
    assert!(v["channels"][0]["converged"].as_bool().unwrap());
}

#[test]
fn exact_form_factors_on_the_cube() {
    luz()
        .args([
            "radiosity",
            &room("unit-cube.json"),
            "--form-factors",
            "exact",
            "--order",
            "4",
            "--subdivision",
            "2",
        ])
        .assert()
        .success();
}

fn fails_with(args: &[&str], needle: &str) {
    let a = luz().args(args).assert().code(2);
    let o = a.get_output();
    assert!(
        o.stdout.is_empty(),
        "stdout: {}",
        String::from_utf8_lossy(&o.stdout)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains(needle), "expected {needle:?} in {err}");
    assert!(err.lines().count() <= 2, "a short message: {err}");
}

#[test]
fn bad_rooms_are_exit_2_with_the_place_named() {
    let dir = scratch("bad");
    let malformed = write(
        &dir,
        "malformed.json",
        "{ \"quads\": [ { \"corners\": 3 } ] }",
    );
    fails_with(&["radiosity", malformed.to_str().unwrap()], "line 1");
    let nonplanar = write(
        &dir,
        "nonplanar.json",
        r#"{"quads": [{"name": "left wall", "corners": [[0,0,0],[1,0,0],[1,1,0.2],[0,1,0]], "reflectance": 0.5}]}"#,
    );
    fails_with(
        &["radiosity", nonplanar.to_str().unwrap()],
        "quad 0 (\"left wall\"): corners are not coplanar",
    );
    let white = write(
        &dir,
        "white.json",
        r#"{"quads": [{"corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 1.0}]}"#,
    );
    fails_with(&["radiosity", white.to_str().unwrap()], "reflectance = 1");
    fails_with(
        &["radiosity", "/no/such/room.json"],
        "cannot read room file",
    );
    // -o on a room without a camera: an error, and no file.
    let png = dir.join("never.png");
    let nocam = write(
        &dir,
        "nocam.json",
        r#"{"quads": [{"corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "emission": 1}]}"#,
    );
    fails_with(
        &[
            "radiosity",
            nocam.to_str().unwrap(),
            "-o",
            png.to_str().unwrap(),
        ],
        "no \"camera\"",
    );
    assert!(!png.exists());
    fails_with(
        &["radiosity", &room("unit-cube.json"), "--resolution", "33"],
        "resolution",
    );
    fails_with(
        &["radiosity", &room("unit-cube.json"), "--exposure=-1"],
        "--exposure",
    );
}

#[test]
fn study_radiosity_runs_small() {
    let out = luz()
        .args([
            "study",
            "radiosity-room",
            &room("unit-cube.json"),
            "--subdivisions",
            "1,2",
            "--resolutions",
            "8",
            "--reps",
            "1",
            "--format",
            "json",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 2);
    assert_eq!(v[1]["patches"].as_u64(), Some(24));
}

/// The exact method handles occlusion: on the Cornell box `--form-factors exact` solves (it
/// used to be refused), and the default (`auto`) chooses it and says so (here at 4 × 4 patches
/// a quad, 304 patches; the library's test checks the choice as shipped). Per patch and channel
/// the two methods agree: the hemicube 256 differs by a median of 0.2 % and a 90th percentile
/// of 2.6 % (bounds 1 % and 5 %; patches brighter than 1 % of the light) — it measures from
/// each patch's centre only, the exact method over its area.
#[test]
fn the_exact_method_solves_an_occluded_room() {
    let run = |args: &[&str]| -> serde_json::Value {
        let mut all = vec!["radiosity", "--format", "json"];
        all.extend_from_slice(args);
        let out = luz()
            .args(&all)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        serde_json::from_slice(&out).unwrap()
    };
    let cornell = room("cornell-box.json");
    let cornell = [cornell.as_str(), "--subdivision", "4"];
    let exact = run(&[&cornell[..], &["--form-factors", "exact"]].concat());
    let auto = run(&cornell);
    assert_eq!(
        exact["patches"], auto["patches"],
        "auto chose the exact method"
    );
    assert_eq!(auto["form_factors"]["method"], "exact");
    let hemi = run(&[
        &cornell[..],
        &["--form-factors", "hemicube", "--resolution", "256"],
    ]
    .concat());
    let values = |v: &serde_json::Value| -> Vec<f64> {
        v["patches"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|p| {
                p["radiosity"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (e, h) = (values(&exact), values(&hemi));
    assert_eq!(e.len(), 3 * 304);
    let top = e.iter().cloned().fold(0.0, f64::max);
    let mut rel: Vec<f64> = e
        .iter()
        .zip(&h)
        .filter(|&(_, &b)| b > 0.01 * top)
        .map(|(a, b)| (a - b).abs() / b)
        .collect();
    rel.sort_by(f64::total_cmp);
    let (median, p90) = (rel[rel.len() / 2], rel[rel.len() * 9 / 10]);
    assert!(
        median < 0.01 && p90 < 0.05,
        "median {median}, 90th percentile {p90}"
    );
}

/// The render takes its size from --width/--height and is anti-aliased (--samples S, S × S
/// per pixel): a lit square turned 30° on black has pixels between black and its colour along
/// its edges with S = 3, none with S = 1. Bad settings are refused before the solve, naming
/// the setting.
#[test]
fn the_render_has_a_size_and_smooth_edges() {
    let dir = scratch("render");
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let corner = |x: f64, y: f64| format!("[{}, {}, 0]", c * x - s * y, s * x + c * y);
    let square = write(
        &dir,
        "square.json",
        &format!(
            r#"{{ "quads": [ {{ "corners": [{}, {}, {}, {}], "reflectance": 0, "emission": 1 }} ],
            "camera": {{ "position": [0,0,4], "look_at": [0,0,0], "up": [0,1,0], "vfov": 40,
            "width": 16, "height": 16 }} }}"#,
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0)
        ),
    );
    let png = dir.join("c.png");
    let between = |samples: &str| {
        luz()
            .args([
                "radiosity",
                square.to_str().unwrap(),
                "--width",
                "40",
                "--height",
                "30",
            ])
            .args(["--samples", samples, "--exposure", "1", "-o"])
            .arg(&png)
            .assert()
            .success();
        let decoder = png::Decoder::new(std::fs::File::open(&png).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (40, 30));
        buf[..info.buffer_size()]
            .iter()
            .filter(|&&v| v > 0 && v < 255)
            .count()
    };
    assert_eq!(between("1"), 0);
    assert!(between("3") > 20, "{}", between("3"));
    let png = png.to_str().unwrap();
    fails_with(
        &[
            "radiosity",
            &room("unit-cube.json"),
            "--samples",
            "9",
            "-o",
            png,
        ],
        "samples = 9",
    );
    fails_with(
        &[
            "radiosity",
            &room("unit-cube.json"),
            "--width",
            "4096",
            "--height",
            "4096",
            "-o",
            png,
        ],
        "at most 2²⁶ samples",
    );
}

/// A room whose form-factor matrix would pass the memory limit is refused before anything is
/// allocated (at once, exit 2), naming the patch count, the memory and how to raise the limit.
#[test]
fn a_room_too_large_for_memory_is_refused_before_the_work() {
    // 6 quads × 32² = 6144 patches: 6144² × 8 B = 0.28 GiB.
    fails_with(
        &[
            "radiosity",
            &room("unit-cube.json"),
            "--subdivision",
            "32",
            "--max-memory",
            "0.25",
        ],
        "6144 patches need a 6144 × 6144 form-factor matrix of 0.29 GiB, over the limit of 0.25 GiB",
    );
    fails_with(
        &["radiosity", &room("unit-cube.json"), "--max-memory=-1"],
        "--max-memory = -1",
    );
    luz()
        .args([
            "radiosity",
            &room("unit-cube.json"),
            "--subdivision",
            "2",
            "--max-memory",
            "0.25",
        ])
        .assert()
        .success();
}

/// The text output speaks the user's language whole: Portuguese words, the decimal comma, no
/// e-notation.
#[test]
fn the_text_output_is_portuguese_in_portuguese() {
    let out = luz()
        .args(["radiosity", &room("unit-cube.json"), "--lang", "pt"])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    for word in [
        "96 retalhos",
        "fatores de forma: exato",
        "iterações",
        "resíduo final",
        "retalho",
        "superfície",
    ] {
        assert!(text.contains(word), "{word:?} missing in:\n{text}");
    }
    for english in [
        "patches",
        "iterations",
        "residual",
        "surface",
        "form factors",
    ] {
        assert!(
            !text.contains(english),
            "{english:?} in Portuguese output:\n{text}"
        );
    }
    assert!(text.contains("0,15366"), "no decimal comma:\n{text}");
    assert!(!text.contains("e-"), "e-notation:\n{text}");
}

/// Emissions so large that the radiosities could overflow are refused before solving, naming
/// the patch and its emission (it used to print "converged" with null values, then "diverged").
#[test]
fn an_emission_that_would_overflow_is_refused_naming_it() {
    let dir = scratch("overflow");
    let text = std::fs::read_to_string(room("unit-cube.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["quads"][1]["emission"] = 1e308.into();
    let big = write(&dir, "big.json", &v.to_string());
    fails_with(
        &["radiosity", big.to_str().unwrap()],
        "emission = 10³⁰⁸ is too large",
    );
    fails_with(
        &["radiosity", big.to_str().unwrap(), "--lang", "pt"],
        "emissão = 10³⁰⁸ é grande demais",
    );
    v["quads"][1]["emission"] = 1e290.into();
    let fine = write(&dir, "fine.json", &v.to_string());
    luz()
        .args(["radiosity", fine.to_str().unwrap()])
        .assert()
        .success();
}

/// Flags that take numbers take negative ones as values (to refuse them by name), and the
/// refusal names the flag as typed.
#[test]
fn negative_and_zero_flag_values_are_refused_naming_the_flag() {
    let room = format!(
        "{}/exercises/rooms/unit-cube.json",
        env!("CARGO_MANIFEST_DIR")
    );
    for (args, needle) in [
        (vec!["--tolerance", "-1"], "--tolerance = -1"),
        (vec!["--max-iterations", "0"], "--max-iterations"),
        (vec!["--exposure", "-2"], "--exposure = -2"),
        (vec!["--max-memory", "-1"], "--max-memory = -1"),
        (vec!["--subdivision", "-3"], "'-3' for '--subdivision"),
        (vec!["--resolution", "-64"], "'-64' for '--resolution"),
        (vec!["--order", "-1"], "'-1' for '--order"),
        (vec!["--width", "-5"], "'-5' for '--width"),
        (vec!["--height", "-5"], "'-5' for '--height"),
        (vec!["--samples", "-2"], "'-2' for '--samples"),
        (vec!["--adaptive", "-3"], "'-3' for '--adaptive"),
        (vec!["--adaptive", "1000000000000"], "7.45058 × 10¹⁵ GiB"),
    ] {
        let mut cmd = assert_cmd::Command::cargo_bin("luz").unwrap();
        cmd.env("LANG", "C").arg("radiosity").arg(&room).args(&args);
        let out = cmd.assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).into_owned();
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(out.get_output().stdout.is_empty());
    }
}

/// `--adaptive PATCHES`: the unit cube (6 quads of 4 × 4) refined within 200 patches — two
/// faces doubled, 96 + 2 × 48 = 192 — says so in the JSON and in the text of both languages;
/// a budget below the room's own patches, or one whose matrix would pass `--max-memory`, is
/// refused before any work (exit 2, naming the flag).
#[test]
fn adaptive_subdivision_from_the_command_line() {
    let cube = room("unit-cube.json");
    let out = luz()
        .args(["radiosity", &cube, "--adaptive", "200", "--format", "json"])
        .assert()
        .success();
    let json: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(json["patches"].as_array().unwrap().len(), 192);
    assert_eq!(json["adaptive"]["budget"], 200);
    assert_eq!(json["adaptive"]["patches_before"], 96);
    let subs: Vec<u64> = json["adaptive"]["subdivisions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_u64().unwrap())
        .collect();
    assert_eq!(subs.iter().filter(|&&s| s == 8).count(), 2, "{subs:?}");
    assert_eq!(subs.iter().filter(|&&s| s == 4).count(), 4, "{subs:?}");
    for (lang, words) in [
        (
            "en",
            "adaptive subdivision: 96 → 192 patches (at most 200); quads cut finer:",
        ),
        (
            "pt",
            "subdivisão adaptativa: 96 → 192 retalhos (no máximo 200); quadriláteros subdivididos:",
        ),
    ] {
        let out = luz()
            .args(["radiosity", &cube, "--adaptive", "200", "--lang", lang])
            .assert()
            .success();
        let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
        assert!(text.contains(words), "{lang}: {text}");
    }
    fails_with(
        &["radiosity", &cube, "--adaptive", "50"],
        "--adaptive = 50: expected at least the room's 96 patches",
    );
    fails_with(
        &[
            "radiosity",
            &cube,
            "--adaptive",
            "10000",
            "--max-memory",
            "0.25",
        ],
        "10000 patches need a 10000 × 10000 form-factor matrix",
    );
}
