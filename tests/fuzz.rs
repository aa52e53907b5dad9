//! Property tests that fuzz the three JSON loaders (exercise files, scenes, rooms) and the
//! NAME=VALUE parser in-process: whatever they are given, they return a value or an error —
//! never a panic — and what they accept is usable: an exercise solves to finite numbers or is
//! refused, a scene renders a tiny image of finite pixels, a room builds patches of finite area.
//! (`tests/hostile.rs` runs a seeded corpus through the binary; these draw new inputs each run,
//! from proptest's generator.)

use luz::radiosity::RoomSpec;
use luz::report::Lang;
use luz::solver::exercise::Exercise;
use luz::solver::{builtin, solve};
use luz::trace::RenderOptions;
use luz::trace::scene::SceneSpec;
use proptest::prelude::*;
use serde_json::Value;

/// A JSON value of a kind a hostile file might hold.
fn hostile_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        any::<f64>()
            .prop_map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)),
        prop_oneof![
            Just(0.0),
            Just(-1.0),
            Just(1e308),
            Just(-1e-320),
            Just(1e-300)
        ]
        .prop_map(Value::from),
        any::<i64>().prop_map(Value::from),
        ".{0,12}".prop_map(Value::from),
        proptest::collection::vec(-1e6f64..1e6, 0..5).prop_map(|v| serde_json::json!(v)),
        Just(serde_json::json!({})),
    ]
}

/// Every path to a leaf or a list of numbers, as in the hostile corpus.
fn paths(v: &Value, at: Vec<String>, out: &mut Vec<Vec<String>>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let mut p = at.clone();
                p.push(k.clone());
                paths(x, p, out);
            }
        }
        Value::Array(a) if !a.iter().all(Value::is_number) => {
            for (i, x) in a.iter().enumerate() {
                let mut p = at.clone();
                p.push(i.to_string());
                paths(x, p, out);
            }
        }
        _ => out.push(at),
    }
}

/// `text` (a shipped file) with the leaves at `picks` (taken modulo the leaf count) replaced.
fn mutated(text: &str, picks: &[(usize, Value)]) -> String {
    let mut doc: Value = serde_json::from_str(text).unwrap();
    let mut all = Vec::new();
    paths(&doc, Vec::new(), &mut all);
    for (k, v) in picks {
        let path = &all[k % all.len()];
        let slot = path.iter().fold(&mut doc, |d, key| match d {
            Value::Array(a) => &mut a[key.parse::<usize>().unwrap()],
            other => &mut other[key.as_str()],
        });
        *slot = v.clone();
    }
    doc.to_string()
}

fn shipped(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn any_text_is_read_or_refused(text in ".{0,200}") {
        let _ = Exercise::from_json(&text);
        let _ = SceneSpec::from_json(&text);
        let _ = RoomSpec::from_json(&text);
    }

    #[test]
    fn a_mutated_exercise_solves_to_finite_numbers_or_is_refused(
        id in prop::sample::select(luz::solver::ids()),
        picks in proptest::collection::vec((any::<usize>(), hostile_value()), 1..4),
    ) {
        let text = shipped(&format!("exercises/{id}.json"));
        if let Ok(e) = Exercise::from_json(&mutated(&text, &picks)) {
            for lang in [Lang::En, Lang::Pt] {
                if let Ok(s) = solve(&e, lang) {
                    prop_assert!(s.is_finite(), "{id}: a non-finite number was accepted");
                }
            }
        }
    }

    #[test]
    fn a_mutated_scene_renders_finite_pixels_or_is_refused(
        name in prop::sample::select(vec!["four-spheres", "quadrics", "room-spot-area", "glass-cube"]),
        picks in proptest::collection::vec((any::<usize>(), hostile_value()), 1..4),
    ) {
        let text = shipped(&format!("exercises/scenes/{name}.json"));
        let opts = RenderOptions { samples: 1, max_depth: Some(3) };
        if let Ok(mut spec) = SceneSpec::from_json(&mutated(&text, &picks))
            && {
                (spec.camera.width, spec.camera.height) = (4, 3);
                true
            }
            && let Ok(scene) = spec.build()
            && scene.worst_case_rays(&opts) < 1e5
        {
            let (rgb, _) = scene.render_rgb8(&opts, &|_| {}, 1.0).unwrap();
            prop_assert_eq!(rgb.len(), 4 * 3 * 3);
            let (image, _) = scene.render(&opts, &|_| {}).unwrap();
            for y in 0..3 {
                for x in 0..4 {
                    prop_assert!(image.pixel(x, y).iter().all(|c| c.is_finite()), "{name}");
                }
            }
        }
    }

    #[test]
    fn a_mutated_room_builds_finite_patches_or_is_refused(
        picks in proptest::collection::vec((any::<usize>(), hostile_value()), 1..4),
    ) {
        let text = shipped("exercises/rooms/unit-cube.json");
        if let Ok(spec) = RoomSpec::from_json(&mutated(&text, &picks))
            && let Ok(room) = spec.build()
        {
            prop_assert!(!room.patches.is_empty());
            for p in &room.patches {
                prop_assert!(p.area.is_finite() && p.area > 0.0 && p.center.is_finite());
            }
        }
    }

    #[test]
    fn name_value_never_panics_and_keeps_values_finite(
        id in prop::sample::select(luz::solver::ids()),
        k in any::<usize>(),
        value in prop_oneof![
            ".{0,24}",
            "-?[0-9]{1,4}([.,][0-9]{1,4})?(e[+-]?[0-9]{1,3})?(deg|rad|m|cm|cd|lux)?",
            "[-0-9.,; e]{1,20}",
        ],
        pt in any::<bool>(),
    ) {
        let mut e = builtin(id).unwrap();
        let name = e.givens[k % e.givens.len()].name.clone();
        let lang = if pt { Lang::Pt } else { Lang::En };
        if e.set_in(&name, &value, lang).is_ok() {
            let g = e.given(&name).unwrap();
            match &g.value {
                luz::solver::exercise::GivenValue::Number(x) => prop_assert!(x.is_finite()),
                luz::solver::exercise::GivenValue::Numbers(v) => {
                    prop_assert!(v.iter().all(|x| x.is_finite()));
                }
                luz::solver::exercise::GivenValue::Text(_) => {}
            }
            if let Ok(s) = solve(&e, lang) {
                prop_assert!(s.is_finite(), "{id} --set {name}={value}");
            }
        }
    }
}
