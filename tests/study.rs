//! The study runs, and its accuracy verdicts are the ones the stability tests establish.
//! (No timing is asserted: it depends on the machine.)

use assert_cmd::Command;
use luz::study::{Verdict, study_intersect};

fn verdict(s: &luz::study::IntersectStudy, method: &str, precision: &str, case: &str) -> Verdict {
    s.rows
        .iter()
        .find(|r| r.method == method && r.precision == precision)
        .and_then(|r| r.cases.iter().find(|c| c.case == case))
        .map(|c| c.verdict)
        .unwrap_or_else(|| panic!("no {method} {precision} {case}"))
}

#[test]
fn verdicts_match_the_stability_tests() {
    let s = study_intersect(32, 2);
    assert!(matches!(
        verdict(&s, "robust", "f32", "far_miss"),
        Verdict::Correct { .. }
    ));
    assert_eq!(verdict(&s, "naive", "f32", "far_miss"), Verdict::FalseHit);
    assert_eq!(verdict(&s, "chapter", "f32", "far_miss"), Verdict::FalseHit);
    assert!(matches!(
        verdict(&s, "naive", "f32", "far_hit"),
        Verdict::WrongRoot { .. }
    ));
    match verdict(&s, "robust", "f32", "far_hit") {
        Verdict::Correct { relative_error } => assert!(relative_error < 1e-3),
        v => panic!("{v:?}"),
    }
    assert!(matches!(
        verdict(&s, "chapter", "f64", "inside"),
        Verdict::WrongRoot { .. }
    ));
    assert_eq!(verdict(&s, "chapter", "f64", "tangent"), Verdict::FalseMiss);
    assert!(matches!(
        verdict(&s, "chapter", "f64", "non_unit"),
        Verdict::WrongRoot { .. }
    ));
    for m in ["naive", "robust"] {
        for case in ["inside", "tangent", "non_unit"] {
            assert!(
                matches!(verdict(&s, m, "f64", case), Verdict::Correct { .. }),
                "{m} {case}"
            );
        }
    }
    assert_eq!(
        verdict(&s, "watertight", "f64", "edge_cracks"),
        Verdict::Cracks {
            count: 0,
            of: 13993
        }
    );
    assert!(
        matches!(verdict(&s, "moller_trumbore", "f64", "edge_cracks"), Verdict::Cracks { count, .. } if count > 0)
    );
    assert!(matches!(
        verdict(&s, "quadric", "f64", "cone_parallel"),
        Verdict::Correct { .. }
    ));
    assert!(
        s.rows
            .iter()
            .all(|r| r.ns_per_test.is_finite() && r.ns_per_test > 0.0)
    );
}

#[test]
fn cli_json_is_valid_and_has_every_method() {
    let out = Command::cargo_bin("luz")
        .unwrap()
        .args([
            "study",
            "intersect",
            "--batch",
            "64",
            "--reps",
            "3",
            "--format",
            "json",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9); // 3 sphere methods × 2 precisions, 2 triangle tests, 1 quadric
    assert!(
        rows.iter()
            .all(|r| r["ns_per_test"].as_f64().unwrap() > 0.0)
    );
}

#[test]
fn cli_rejects_bad_counts() {
    let a = Command::cargo_bin("luz")
        .unwrap()
        .args(["study", "intersect", "--batch", "0"])
        .assert()
        .code(2);
    assert!(a.get_output().stdout.is_empty());
    assert!(String::from_utf8_lossy(&a.get_output().stderr).contains("--batch"));
}

fn luz_study(args: &[&str]) -> assert_cmd::assert::Assert {
    Command::cargo_bin("luz")
        .unwrap()
        .env("LANG", "C")
        .arg("study")
        .args(args)
        .assert()
}

#[test]
fn a_family_prints_its_table_as_csv_and_draws_its_chart() {
    let dir = std::env::temp_dir().join(format!("luz-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let chart = dir.join("fresnel.svg");
    let out = luz_study(&[
        "fresnel",
        "--quick",
        "--format",
        "csv",
        "--chart",
        chart.to_str().unwrap(),
    ])
    .success()
    .get_output()
    .stdout
    .clone();
    let csv = String::from_utf8(out).unwrap();
    assert!(csv.starts_with("method,index_ratio,max_abs_error_R,max_rel_error_T,ns_per_call\n"));
    assert_eq!(csv.lines().count(), 1 + 21);
    let svg = std::fs::read_to_string(&chart).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("schlick"));
    // A chart is SVG only.
    luz_study(&[
        "fresnel",
        "--quick",
        "--chart",
        dir.join("x.png").to_str().unwrap(),
    ])
    .code(2);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn study_all_writes_a_table_and_a_chart_per_family() {
    let dir = std::env::temp_dir().join(format!("luz-study-all-{}", std::process::id()));
    luz_study(&["all", "--quick", "--out", dir.to_str().unwrap()]).success();
    for f in luz::study::FAMILIES {
        assert!(dir.join(format!("{}.csv", f.name)).exists(), "{}", f.name);
        assert!(dir.join(format!("{}.svg", f.name)).exists(), "{}", f.name);
    }
    assert_eq!(luz::study::FAMILIES.len(), 10);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn advise_answers_for_every_shipped_scene() {
    let scene_path = |scene: &str| {
        format!(
            "{}/exercises/scenes/{scene}.json",
            env!("CARGO_MANIFEST_DIR")
        )
    };
    let advice = |scene: &str| {
        let out = luz_study(&["advise", &scene_path(scene), "--format", "csv"])
            .success()
            .get_output()
            .stdout
            .clone();
        String::from_utf8(out).unwrap()
    };
    for scene in [
        "four-spheres",
        "glass-cube",
        "quadrics",
        "room-spot-area",
        "mesh",
    ] {
        let csv = advice(scene);
        assert!(csv.lines().count() > 1, "{scene}");
        assert!(!csv.contains("none measured"), "{scene}: {csv}");
    }
    // The glass sphere of four-spheres (transparent: rays start inside) is never given the
    // chapter's formula.
    let four = advice("four-spheres");
    let glass = four.lines().nth(2).unwrap();
    assert!(!glass.contains("chapter"), "{glass}");
    let path = scene_path("four-spheres");
    luz_study(&["advise", &path, "--tolerance", "0"]).code(2);
}
