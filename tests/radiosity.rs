//! Radiosity: form factors against closed forms, their properties, the hemicube's convergence,
//! the solvers against a hand-solved cube, and the failure modes.
//!
//! Closed-form references: `tests/reference/form_factors.py` (Howell's catalogue C-11 and C-14,
//! mpmath at 40 digits).

#![allow(clippy::excessive_precision, clippy::needless_range_loop)]

use approx::assert_abs_diff_eq;
use glam::DVec3;
use luz::radiosity::form_factor::*;
use luz::radiosity::form_factor_matrix::FormFactors;
use luz::radiosity::hemicube::*;
use luz::radiosity::solve::*;
use luz::radiosity::{FormFactorMethod, RoomSpec, Solver};

const F_OPPOSITE: f64 = 0.19982489569838738304; // unit cube, opposite faces
const F_ADJACENT: f64 = 0.20004377607540315424; // unit cube, adjacent faces
const F_POINT_SQUARE: f64 = 0.23945647046077353883; // unit square, 1 above its centre

/// A square of half-size `half` at z = `height`, facing down (towards the origin).
fn square(half: f64, height: f64) -> Vec<DVec3> {
    vec![
        DVec3::new(-half, -half, height),
        DVec3::new(-half, half, height),
        DVec3::new(half, half, height),
        DVec3::new(half, -half, height),
    ]
}

/// Point-to-centred-square form factor by the corner formula (Howell B-3, four corners):
/// F = (2/π)[x/√(1+x²) atan(y/√(1+x²)) + y/√(1+y²) atan(x/√(1+y²))] with x = y = half/height.
fn point_to_centred_square(half: f64, height: f64) -> f64 {
    let x = half / height;
    let s = (1.0 + x * x).sqrt();
    (2.0 / std::f64::consts::PI) * 2.0 * (x / s) * (x / s).atan()
}

#[test]
fn closed_forms_match_mpmath() {
    assert_abs_diff_eq!(
        parallel_rectangles(1.0, 1.0, 1.0).unwrap(),
        F_OPPOSITE,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        perpendicular_rectangles(1.0, 1.0, 1.0).unwrap(),
        F_ADJACENT,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        parallel_rectangles(2.0, 1.0, 0.5).unwrap(),
        0.5089886690414376228,
        epsilon = 1e-15
    );
    // Reciprocity of the perpendicular pair: A₁F₁₂ = A₂F₂₁ (2 · F(h=1, w=2) = 1 · F(h=2, w=1)).
    let f12 = perpendicular_rectangles(1.0, 2.0, 1.0).unwrap();
    let f21 = perpendicular_rectangles(2.0, 1.0, 1.0).unwrap();
    assert_abs_diff_eq!(f12, 0.11642630139768094403, epsilon = 1e-15);
    assert_abs_diff_eq!(2.0 * f12, f21, epsilon = 1e-15);
    // Closure of the cube: F_opposite + 4 F_adjacent = 1.
    assert_abs_diff_eq!(F_OPPOSITE + 4.0 * F_ADJACENT, 1.0, epsilon = 1e-15);
}

#[test]
fn contour_integral_is_exact_for_a_point() {
    let f = point_polygon(DVec3::ZERO, DVec3::Z, &square(0.5, 1.0)).unwrap();
    assert_abs_diff_eq!(f, F_POINT_SQUARE, epsilon = 1e-15);
    assert_abs_diff_eq!(
        point_to_centred_square(0.5, 1.0),
        F_POINT_SQUARE,
        epsilon = 1e-15
    );
    // Part of a polygon below the tangent plane is clipped away: a vertical square standing on
    // the plane, straddling the point's horizon, counts only its upper half.
    let wall = vec![
        DVec3::new(-0.5, 1.0, -0.5),
        DVec3::new(0.5, 1.0, -0.5),
        DVec3::new(0.5, 1.0, 0.5),
        DVec3::new(-0.5, 1.0, 0.5),
    ];
    let upper = vec![
        DVec3::new(-0.5, 1.0, 0.0),
        DVec3::new(0.5, 1.0, 0.0),
        DVec3::new(0.5, 1.0, 0.5),
        DVec3::new(-0.5, 1.0, 0.5),
    ];
    assert_abs_diff_eq!(
        point_polygon(DVec3::ZERO, DVec3::Z, &wall).unwrap(),
        point_polygon(DVec3::ZERO, DVec3::Z, &upper).unwrap(),
        epsilon = 1e-15
    );
    // Polygons of any size are clipped (up to 8 vertices on the stack, more in a vector): the
    // square with each edge cut into k pieces is the same square, and the same wall clipped.
    let cut = |q: &[DVec3], k: usize| -> Vec<DVec3> {
        (0..q.len())
            .flat_map(|e| {
                let (a, b) = (q[e], q[(e + 1) % q.len()]);
                (0..k).map(move |i| a + (b - a) * (i as f64 / k as f64))
            })
            .collect()
    };
    for k in [2, 3, 7] {
        assert_abs_diff_eq!(
            point_polygon(DVec3::ZERO, DVec3::Z, &cut(&square(0.5, 1.0), k)).unwrap(),
            F_POINT_SQUARE,
            epsilon = 1e-15
        );
        assert_abs_diff_eq!(
            point_polygon(DVec3::ZERO, DVec3::Z, &cut(&wall, k)).unwrap(),
            point_polygon(DVec3::ZERO, DVec3::Z, &upper).unwrap(),
            epsilon = 1e-15
        );
    }
}

fn unit_square_z(z: f64, up: bool) -> [DVec3; 4] {
    let q = [
        DVec3::new(0.0, 0.0, z),
        DVec3::new(1.0, 0.0, z),
        DVec3::new(1.0, 1.0, z),
        DVec3::new(0.0, 1.0, z),
    ];
    if up { q } else { [q[0], q[3], q[2], q[1]] }
}

#[test]
fn patch_to_patch_converges_to_the_closed_forms() {
    let (floor, ceiling) = (unit_square_z(0.0, true), unit_square_z(1.0, false));
    let errors: Vec<f64> = [2, 4, 6, 8]
        .iter()
        .map(|&n| (patch_to_patch(&floor, &ceiling, n).unwrap() - F_OPPOSITE).abs())
        .collect();
    assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
    assert!(errors[3] < 1e-10, "{errors:?}");
    // Adjacent faces: the shared edge slows the convergence, but order 8 is within 1e-3.
    let wall = [
        DVec3::ZERO,
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(0.0, 1.0, 0.0),
    ];
    let adj = patch_to_patch(&floor, &wall, 8).unwrap();
    assert!((adj - F_ADJACENT).abs() < 1e-3, "{adj}");
    // The double quadrature converges too, more slowly.
    let q = quadrature(&floor, &ceiling, 8).unwrap();
    assert!((q - F_OPPOSITE).abs() < 1e-5 && (q - F_OPPOSITE).abs() > errors[3]);
}

#[test]
fn hemicube_sum_tends_to_one_at_second_order() {
    let excess: Vec<f64> = [8, 16, 32, 64, 128]
        .iter()
        .map(|&n| hemicube_sum(n).unwrap() - 1.0)
        .collect();
    for w in excess.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((order - 2.0).abs() < 0.05, "observed order {order}");
    }
    assert!(excess.iter().all(|e| *e > 0.0));
    assert!(hemicube_sum(7).is_err() && hemicube_sum(0).is_err());
}

#[test]
fn hemicube_and_hemisphere_against_the_closed_form() {
    let sq = vec![square(0.5, 1.0)];
    let errors: Vec<f64> = [16, 64, 256]
        .iter()
        .map(|&n| {
            (Hemicube::new(n)
                .unwrap()
                .form_factors(DVec3::ZERO, DVec3::Z, &sq, None)
                .unwrap()[0]
                - F_POINT_SQUARE)
                .abs()
        })
        .collect();
    assert!(errors[2] < 1e-3 && errors[2] < errors[0], "{errors:?}");
    let h = hemisphere_form_factors(DVec3::ZERO, DVec3::Z, &sq, None, 256).unwrap()[0];
    assert!((h - F_POINT_SQUARE).abs() < 2e-3, "{h}");
}

#[test]
fn hemicube_occlusion() {
    // A square of half-size 0.25 at height 1 in front of one of half-size 1 at height 2: the far
    // one is seen only around the near one's shadow, F = F(1 at 2) − F(0.25 at 1) exactly
    // (the near square's projection, half-size 0.5 at height 2, lies inside the far square).
    let polys = vec![square(1.0, 2.0), square(0.25, 1.0)];
    let f = Hemicube::new(256)
        .unwrap()
        .form_factors(DVec3::ZERO, DVec3::Z, &polys, None)
        .unwrap();
    let far_alone = point_to_centred_square(1.0, 2.0);
    let near = point_to_centred_square(0.25, 1.0);
    assert!((f[1] - near).abs() < 2e-3, "{} vs {near}", f[1]);
    assert!(
        (f[0] - (far_alone - near)).abs() < 2e-3,
        "{} vs {}",
        f[0],
        far_alone - near
    );
    // Without the occluder the far square gets all of its form factor.
    let alone = Hemicube::new(256)
        .unwrap()
        .form_factors(DVec3::ZERO, DVec3::Z, &polys[..1], None)
        .unwrap();
    assert!((alone[0] - far_alone).abs() < 2e-3);
}

/// The orientation rule: from the centre of a closed cube, the six faces wound inwards receive
/// all of the hemicube (sum 1), wound outwards nothing (they show their backs), yet they still
/// occlude: a square behind an outward-wound face gets nothing either. The hemisphere agrees.
#[test]
fn polygons_seen_from_behind_occlude_but_receive_nothing() {
    let inward = [
        vec![
            DVec3::new(-1.0, -1.0, -1.0),
            DVec3::new(1.0, -1.0, -1.0),
            DVec3::new(1.0, 1.0, -1.0),
            DVec3::new(-1.0, 1.0, -1.0),
        ],
        vec![
            DVec3::new(-1.0, -1.0, 1.0),
            DVec3::new(-1.0, 1.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(1.0, -1.0, 1.0),
        ],
        vec![
            DVec3::new(-1.0, -1.0, -1.0),
            DVec3::new(-1.0, 1.0, -1.0),
            DVec3::new(-1.0, 1.0, 1.0),
            DVec3::new(-1.0, -1.0, 1.0),
        ],
        vec![
            DVec3::new(1.0, -1.0, -1.0),
            DVec3::new(1.0, -1.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(1.0, 1.0, -1.0),
        ],
        vec![
            DVec3::new(-1.0, -1.0, -1.0),
            DVec3::new(-1.0, -1.0, 1.0),
            DVec3::new(1.0, -1.0, 1.0),
            DVec3::new(1.0, -1.0, -1.0),
        ],
        vec![
            DVec3::new(-1.0, 1.0, -1.0),
            DVec3::new(1.0, 1.0, -1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(-1.0, 1.0, 1.0),
        ],
    ];
    let centre = DVec3::new(0.1, -0.2, 0.05);
    for poly in &inward {
        assert!(luz::radiosity::hemicube::faces(poly, centre));
    }
    let outward: Vec<Vec<DVec3>> = inward
        .iter()
        .map(|p| p.iter().rev().copied().collect())
        .collect();
    let cube = Hemicube::new(64).unwrap();
    let normal = DVec3::new(0.3, 0.4, 1.0).normalize();
    let sum_in: f64 = cube
        .form_factors(centre, normal, &inward, None)
        .unwrap()
        .iter()
        .sum();
    assert!((sum_in - 1.0).abs() < 1e-12, "{sum_in}");
    let f_out = cube.form_factors(centre, normal, &outward, None).unwrap();
    assert!(f_out.iter().all(|&f| f == 0.0), "{f_out:?}");
    // A front-facing square beyond the top face: hidden by the top face, wound either way.
    let mut beyond = outward.clone();
    beyond.push(square(0.5, 3.0));
    assert_eq!(
        cube.form_factors(centre, DVec3::Z, &beyond, None).unwrap()[6],
        0.0
    );
    let mut open = outward[..1].to_vec(); // without the top face the square is seen
    open.push(square(0.5, 3.0));
    assert!(cube.form_factors(centre, DVec3::Z, &open, None).unwrap()[1] > 0.01);
    let h_in: f64 = hemisphere_form_factors(centre, normal, &inward, None, 64)
        .unwrap()
        .iter()
        .sum();
    let h_out: f64 = hemisphere_form_factors(centre, normal, &outward, None, 64)
        .unwrap()
        .iter()
        .sum();
    assert!((h_in - 1.0).abs() < 1e-9 && h_out == 0.0, "{h_in} {h_out}");
}

fn cube(subdivision: usize, rho: f64) -> RoomSpec {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/rooms/unit-cube.json"
    ))
    .unwrap();
    let mut spec = RoomSpec::from_json(&text).unwrap();
    spec.subdivision = subdivision;
    for q in &mut spec.quads {
        q.reflectance = luz::radiosity::Color::Grey(rho);
    }
    spec
}

#[test]
fn cube_form_factor_properties() {
    let room = cube(1, 0.5).build().unwrap();
    let f = room
        .form_factors(FormFactorMethod::Exact { order: 8 })
        .unwrap();
    // floor (0) – ceiling (1) opposite; floor – back (2) adjacent.
    assert_abs_diff_eq!(f.get(0, 1), F_OPPOSITE, epsilon = 1e-10);
    assert!((f.get(0, 2) - F_ADJACENT).abs() < 1e-3);
    for i in 0..6 {
        assert_eq!(f.get(i, i), 0.0);
        assert!(
            (f.row_sum(i) - 1.0).abs() < 4e-3,
            "closure row {i}: {}",
            f.row_sum(i)
        );
        for j in 0..6 {
            let (ai, aj) = (room.patches[i].area, room.patches[j].area);
            assert_abs_diff_eq!(ai * f.get(i, j), aj * f.get(j, i), epsilon = 1e-3);
        }
    }
    // Subdivided, by the hemicube: rows sum to 1, F_ii = 0, reciprocity to the hemicube's error.
    let room = cube(4, 0.5).build().unwrap();
    let f = room
        .form_factors(FormFactorMethod::Hemicube { resolution: 64 })
        .unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..room.patches.len() {
        assert!((f.row_sum(i) - 1.0).abs() < 1e-12);
        assert_eq!(f.get(i, i), 0.0);
        for j in 0..room.patches.len() {
            let (ai, aj) = (room.patches[i].area, room.patches[j].area);
            worst = worst.max((ai * f.get(i, j) - aj * f.get(j, i)).abs() / ai);
        }
    }
    assert!(worst < 0.02, "reciprocity error {worst}");
}

/// The six-patch cube solved by hand: by symmetry B_c (ceiling, E = 1), B_f (floor) and B_w (each
/// wall) satisfy
///   B_c = 1 + ρ(F_o B_f + 4 F_a B_w),  B_f = ρ(F_o B_c + 4 F_a B_w),
///   B_w = ρ(F_a B_c + F_a B_f + F_o B_w + 2 F_a B_w),
/// a 3 × 3 linear system solved here by Cramer's rule with the closed-form F.
fn cube_by_hand(rho: f64) -> [f64; 3] {
    let (o, a) = (F_OPPOSITE, F_ADJACENT);
    let m = [
        [1.0, -rho * o, -4.0 * rho * a],
        [-rho * o, 1.0, -4.0 * rho * a],
        [-rho * a, -rho * a, 1.0 - rho * (o + 2.0 * a)],
    ];
    let rhs = [1.0, 0.0, 0.0];
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    [0, 1, 2].map(|c| {
        let mut mc = m;
        for r in 0..3 {
            mc[r][c] = rhs[r];
        }
        det(mc) / d
    })
}

#[test]
fn six_patch_cube_solves_to_the_hand_solution() {
    let rho = 0.5;
    let [bc, bf, bw] = cube_by_hand(rho);
    // Replace the computed F by the closed forms, so the solvers alone are tested.
    let room = cube(1, rho).build().unwrap();
    let mut f = FormFactors::zeros(6);
    let opposite = [1, 0, 3, 2, 5, 4]; // floor/ceiling, back/front, left/right
    for i in 0..6 {
        for j in 0..6 {
            if i != j {
                f.set(
                    i,
                    j,
                    if opposite[i] == j {
                        F_OPPOSITE
                    } else {
                        F_ADJACENT
                    },
                );
            }
        }
    }
    let opts = SolveOptions {
        tolerance: 1e-13,
        max_iterations: 1000,
    };
    for solver in [Solver::Jacobi, Solver::GaussSeidel, Solver::Progressive] {
        let s = room.solve(&f, solver, &opts).unwrap();
        let b: Vec<f64> = s.radiosity.iter().map(|c| c[0]).collect();
        assert_abs_diff_eq!(b[1], bc, epsilon = 1e-11);
        assert_abs_diff_eq!(b[0], bf, epsilon = 1e-11);
        for w in 2..6 {
            assert_abs_diff_eq!(b[w], bw, epsilon = 1e-11);
        }
        assert!(s.channels[0].converged);
    }
    // Energy balance: what leaves all patches equals what is emitted plus what is reflected,
    // Σ A_i B_i = Σ A_i E_i + Σ A_i ρ_i H_i with H_i = Σ_j F_ij B_j.
    let b = [bf, bc, bw, bw, bw, bw];
    let gathered: f64 = (0..6)
        .map(|i| (0..6).map(|j| f.get(i, j) * b[j]).sum::<f64>())
        .sum();
    assert_abs_diff_eq!(b.iter().sum::<f64>(), 1.0 + rho * gathered, epsilon = 1e-12);
}

#[test]
fn gauss_seidel_needs_fewer_sweeps_than_jacobi() {
    let room = cube(4, 0.7).build().unwrap();
    let f = room
        .form_factors(FormFactorMethod::Hemicube { resolution: 32 })
        .unwrap();
    let opts = SolveOptions {
        tolerance: 1e-10,
        max_iterations: 10_000,
    };
    let j = room.solve(&f, Solver::Jacobi, &opts).unwrap();
    let g = room.solve(&f, Solver::GaussSeidel, &opts).unwrap();
    let p = room.solve(&f, Solver::Progressive, &opts).unwrap();
    assert!(g.channels[0].iterations < j.channels[0].iterations);
    for i in 0..room.patches.len() {
        assert!((j.radiosity[i][0] - g.radiosity[i][0]).abs() < 1e-8);
        assert!((p.radiosity[i][0] - g.radiosity[i][0]).abs() < 1e-6);
    }
    // Residual histories decrease (monotonically for these contractions).
    assert!(j.channels[0].residuals.windows(2).all(|w| w[1] <= w[0]));
}

#[test]
fn divergent_and_singular_systems_are_errors() {
    let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]).unwrap();
    let o = SolveOptions::default();
    // ρ = 1 in a closed pair: (I − ρF) is singular.
    let e = jacobi(&f, &[1.0, 0.0], &[1.0, 1.0], &o).unwrap_err();
    assert!(
        e.to_string().contains("patch 0") && e.to_string().contains("reflectance"),
        "{e}"
    );
    // Rows summing above 1.
    let bad = FormFactors::from_rows(vec![vec![0.0, 1.5], vec![0.9, 0.0]]).unwrap();
    let e = gauss_seidel(&bad, &[1.0, 0.0], &[0.9, 0.9], &o).unwrap_err();
    assert!(e.to_string().contains("sum to 1.5"), "{e}");
    assert!(progressive(&bad, &[1.0, 0.0], &[0.9, 0.9], &[1.0, 1.0], &o).is_err());
    // Negative emission, NaN reflectance.
    assert!(jacobi(&f, &[-1.0, 0.0], &[0.5, 0.5], &o).is_err());
    assert!(jacobi(&f, &[1.0, 0.0], &[f64::NAN, 0.5], &o).is_err());
    // The iteration cap is reported, not hidden.
    let slow = jacobi(
        &f,
        &[1.0, 0.0],
        &[0.999, 0.999],
        &SolveOptions {
            tolerance: 1e-12,
            max_iterations: 10,
        },
    )
    .unwrap();
    assert!(!slow.converged && slow.iterations == 10);
}

#[test]
fn bad_rooms_name_the_quad_and_the_field() {
    let err = |json: &str| {
        RoomSpec::from_json(json)
            .and_then(|s| s.build())
            .unwrap_err()
            .to_string()
    };
    let planar = r#"{"quads": [{"name": "wall", "corners": [[0,0,0],[1,0,0],[1,1,0.1],[0,1,0]], "reflectance": 0.5}]}"#;
    let e = err(planar);
    assert!(
        e.contains("quad 0 (\"wall\")") && e.contains("not coplanar"),
        "{e}"
    );
    let zero = r#"{"quads": [{"corners": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]], "reflectance": 0.5}]}"#;
    assert!(err(zero).contains("zero area"));
    let rho = r#"{"quads": [{"corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": [0.5, 1.0, 0.5]}]}"#;
    let e = err(rho);
    assert!(e.contains("reflectance[1] = 1"), "{e}");
    let unknown = r#"{"quads": [{"corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "colour": 1}]}"#;
    assert!(err(unknown).contains("colour"));
    assert!(err(r#"{"quads": []}"#).contains("no quads"));
    let bowtie =
        r#"{"quads": [{"corners": [[0,0,0],[1,1,0],[1,0,0],[0,1,0]], "reflectance": 0.5}]}"#;
    assert!(err(bowtie).contains("convex") || err(bowtie).contains("zero area"));
}

#[test]
fn shipped_rooms_build_and_solve() {
    // As shipped (the Cornell box's floor 32 × 32: patches wholly under the blocks), and the
    // Cornell box cut 4 × 4 everywhere (none wholly under a block) and 12 × 12.
    for (name, subdivision) in [
        ("unit-cube.json", None),
        ("cornell-box.json", None),
        ("cornell-box.json", Some(4)),
        ("cornell-box.json", Some(12)),
    ] {
        let path = format!("{}/exercises/rooms/{name}", env!("CARGO_MANIFEST_DIR"));
        let mut spec = RoomSpec::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
        if let Some(s) = subdivision {
            spec = spec.uniform(s);
        }
        let room = spec.build().unwrap();
        let f = room
            .form_factors(FormFactorMethod::Hemicube { resolution: 32 })
            .unwrap();
        let s = room
            .solve(&f, Solver::GaussSeidel, &SolveOptions::default())
            .unwrap();
        assert!(s.channels.iter().all(|c| c.converged));
        assert!(
            s.radiosity
                .iter()
                .flatten()
                .all(|b| b.is_finite() && *b >= 0.0)
        );
        // In the closed cube every patch sees the whole hemisphere; the Cornell box is open at
        // its front (z = 0), so its rows sum to less than 1. Its floor runs on under the
        // blocks: a floor patch wholly under one is buried (nothing of it in the room) and its
        // row is 0 exactly (it sees only the backs of the block's faces); one that straddles a
        // block's foot measures from its part in the room. The part of the floor in the room
        // is its area less the blocks' footprints (shoelace), to the 16 × 16 samples' error
        // (5.5 × 10⁻⁵ measured at subdivisions 4 and 12, 2 × 10⁻⁶ as shipped).
        let tops: Vec<[DVec3; 4]> = spec
            .quads
            .iter()
            .filter(|q| q.name.as_deref().is_some_and(|n| n.contains("block top")))
            .map(|q| q.corners)
            .collect();
        let under_a_block = |c: DVec3| {
            tops.iter().any(|q| {
                // Inside the (convex) footprint in the xz plane: the same side of every edge.
                let side = |k: usize| {
                    let (a, b) = (q[k], q[(k + 1) % 4]);
                    (b.x - a.x) * (c.z - a.z) - (b.z - a.z) * (c.x - a.x)
                };
                (0..4).all(|k| side(k) > 0.0) || (0..4).all(|k| side(k) < 0.0)
            })
        };
        let (mut hidden, mut straddling, mut floor_in_room) = (0, 0, 0.0);
        for (i, p) in room.patches.iter().enumerate() {
            let sum = f.row_sum(i);
            if name == "unit-cube.json" {
                assert!((sum - 1.0).abs() < 1e-9, "{name} row {i}: {sum}");
                assert_eq!(p.in_room, 1.0);
                continue;
            }
            if p.quad == 0 {
                floor_in_room += p.area * p.in_room;
            }
            let buried = p.corners.iter().filter(|&&c| under_a_block(c)).count();
            if p.quad == 0 && buried == 4 {
                hidden += 1;
                assert_eq!((p.in_room, sum), (0.0, 0.0), "{name} row {i}");
            } else {
                if p.quad == 0 && buried > 0 {
                    // The part in the room, counted independently on 64 × 64 points (the
                    // patches are near-parallelograms: equal weights): within 0.01 (measured
                    // 5.4 × 10⁻³). A corner may reach in by less than the 16 × 16 samples'
                    // spacing, leaving in_room 0.
                    straddling += usize::from(p.in_room < 1.0);
                    let c = p.corners;
                    let clear = (0..64 * 64)
                        .filter(|k| {
                            let (u, v) = ((k % 64) as f64 + 0.5, (k / 64) as f64 + 0.5);
                            let (u, v) = (u / 64.0, v / 64.0);
                            let at = c[0] * (1.0 - u) * (1.0 - v)
                                + c[1] * u * (1.0 - v)
                                + c[2] * u * v
                                + c[3] * (1.0 - u) * v;
                            !under_a_block(at)
                        })
                        .count() as f64
                        / 4096.0;
                    assert!(
                        (p.in_room - clear).abs() < 0.01,
                        "{name} row {i}: {buried} corners under, in_room {} against {clear}",
                        p.in_room
                    );
                } else if p.quad == 0 {
                    // A block's corner may reach into a patch whose corners are all clear.
                    assert!(p.in_room > 0.8, "{name} row {i}: {}", p.in_room);
                } else {
                    assert_eq!(p.in_room, 1.0, "{name} row {i}");
                }
                if p.in_room == 0.0 {
                    assert_eq!(sum, 0.0, "{name} row {i}: a sliver measured as buried");
                } else {
                    assert!(sum <= 1.0 + 1e-9 && sum > 0.0, "{name} row {i}: {sum}");
                }
            }
        }
        if name == "cornell-box.json" {
            assert!(straddling > 0, "no floor patch straddles a block's foot");
            assert_eq!(
                hidden > 0,
                subdivision != Some(4),
                "{hidden} floor patches buried"
            );
            let shoelace = |q: &[DVec3]| {
                let n = q.len();
                0.5 * (0..n)
                    .map(|k| q[k].x * q[(k + 1) % n].z - q[(k + 1) % n].x * q[k].z)
                    .sum::<f64>()
                    .abs()
            };
            let floor = shoelace(&spec.quads[0].corners);
            let expected = floor - tops.iter().map(|q| shoelace(q)).sum::<f64>();
            assert!(
                (floor_in_room / expected - 1.0).abs() < 2e-4,
                "the floor's part in the room: {floor_in_room} mm², footprints give {expected}"
            );
        }
    }
}

#[test]
fn cornell_colour_bleeding() {
    // The red wall tints the floor next to it more than the floor next to the green wall.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/rooms/cornell-box.json"
    );
    let room = RoomSpec::from_json(&std::fs::read_to_string(path).unwrap())
        .unwrap()
        .build()
        .unwrap();
    let f = room
        .form_factors(FormFactorMethod::Hemicube { resolution: 32 })
        .unwrap();
    let s = room
        .solve(&f, Solver::GaussSeidel, &SolveOptions::default())
        .unwrap();
    let floor: Vec<usize> = (0..room.patches.len())
        .filter(|&i| room.patches[i].quad == 0)
        .collect();
    let near_red = floor
        .iter()
        .max_by(|a, b| {
            room.patches[**a]
                .center
                .x
                .total_cmp(&room.patches[**b].center.x)
        })
        .unwrap();
    let near_green = floor
        .iter()
        .min_by(|a, b| {
            room.patches[**a]
                .center
                .x
                .total_cmp(&room.patches[**b].center.x)
        })
        .unwrap();
    let ratio = |i: usize| s.radiosity[i][0] / s.radiosity[i][1];
    assert!(
        ratio(*near_red) > ratio(*near_green),
        "{} vs {}",
        ratio(*near_red),
        ratio(*near_green)
    );
}

#[test]
fn parallel_rectangles_small_against_their_distance() {
    use luz::radiosity::form_factor::parallel_rectangles;
    // mpmath at 60 digits, from the closed form (tests/reference/form_factors.py's formula):
    // X = Y = 1e-4, 1e-3, 1e-2; X = 1e-2, Y = 2e-2; X = Y = 0.05 (the closed form again).
    for (x, y, reference) in [
        (1e-4, 1e-4, 3.183_098_840_617_247_8e-9),
        (1e-3, 1e-3, 3.183_096_739_773_802_6e-7),
        (1e-2, 1e-2, 3.182_886_673_282_919_6e-5),
        (1e-2, 2e-2, 6.365_136_949_537_841_7e-5),
    ] {
        let f = parallel_rectangles(x, y, 1.0).unwrap();
        assert!(
            ((f - reference) / reference).abs() < 1e-13,
            "X = {x}, Y = {y}: {f:e}"
        );
    }
    // Continuous across the switch at 0.03.
    let (below, above) = (
        parallel_rectangles(0.029_999_999, 0.029_999_999, 1.0).unwrap(),
        parallel_rectangles(0.030_000_001, 0.030_000_001, 1.0).unwrap(),
    );
    assert!(((above - below) / below).abs() < 1e-6);
}

/// The Cornell box against an independent path tracer: Mitsuba 3's per-patch radiosities
/// (`exercises/rooms/cornell-reference.json`, made by `cornell_reference.py` beside it; noise
/// 0.01–0.1 % per quad), averaged over each quad by area, at luz's defaults: the room as
/// shipped (floor 32 × 32, walls and ceiling 6 × 6, blocks and light 4 × 4: 1,452 patches) and
/// the exact method with the blocks' shadows clipped (`Room::accurate_method`). Every surface
/// is within 2 %: the room within 1 % (measured: floor −0.60 %, ceiling's strips −0.84 to
/// +0.74 %, walls within 0.19 %), the blocks' sides within 2 % (−0.76 to +1.90 %, the short
/// block's dark sides, which see its shadow on the floor).
///
/// And at 4 × 4 patches a quad (304), where the floor was first meshed: the floor within 1.5 %
/// (−0.9 %; the hemicube 64 was −3.9 %, and 6–9 % too bright before the orientation rule),
/// the room's other surfaces within 3 % (the ceiling's strips around the light, −2.4 %; −3.8 %
/// before the floor's rows left out its points under the blocks). The blocks' sides are not
/// checked there: the dark ones see the blocks' shadows on the floor, which 4 × 4 floor patches
/// blur (+14 to +31 %; the book's radiosity chapter has the table).
#[test]
fn cornell_box_against_the_path_traced_reference() {
    let (reference, spec) = cornell_box_and_reference();
    for (spec, floor, room_bound, sides) in [
        (spec.clone(), 0.01, 0.01, Some(0.02)),
        (spec.uniform(4), 0.015, 0.03, None),
    ] {
        let room = spec.build().unwrap();
        let method = room.accurate_method(4, 64).unwrap();
        assert_eq!(method, FormFactorMethod::Exact { order: 4 });
        let f = room.form_factors(method).unwrap();
        let s = room
            .solve(&f, Solver::GaussSeidel, &SolveOptions::default())
            .unwrap();
        let patches = room.patches.len();
        for (name, rel) in against_the_reference(&reference, &room, &s.radiosity) {
            let bound = match name.as_str() {
                n if n.contains("block side") => match sides {
                    Some(b) => b,
                    None => continue,
                },
                n if n.starts_with("floor") => floor,
                _ => room_bound,
            };
            for r in rel {
                assert!(
                    r.abs() < bound,
                    "{patches} patches, {name}: {:+.2} %",
                    100.0 * r
                );
            }
        }
    }
}

/// The shipped Cornell box and its path-traced reference (`exercises/rooms/`).
fn cornell_box_and_reference() -> (serde_json::Value, RoomSpec) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/exercises/rooms");
    let read = |name: &str| std::fs::read_to_string(format!("{dir}/{name}")).unwrap();
    (
        serde_json::from_str(&read("cornell-reference.json")).unwrap(),
        RoomSpec::from_json(&read("cornell-box.json")).unwrap(),
    )
}

/// Each quad's area-weighted mean radiosity (over the whole quad, the part buried under a
/// block black, as the reference measures it) against the path-traced reference's, per channel:
/// (quad name, relative error of R, G, B). Checks the reference's noise (under 0.2 %) too.
fn against_the_reference(
    reference: &serde_json::Value,
    room: &luz::radiosity::Room,
    radiosity: &[[f64; 3]],
) -> Vec<(String, [f64; 3])> {
    let quads = reference["quads"].as_array().unwrap();
    assert_eq!(quads.len(), room.quad_names.len());
    quads
        .iter()
        .enumerate()
        .map(|(qi, q)| {
            let (mut area, mut b) = (0.0, [0.0; 3]);
            for (p, bp) in room.patches.iter().zip(radiosity) {
                if p.quad == qi {
                    // A patch's radiosity is that of its part in the room; the reference's
                    // points under the blocks see their insides and count as black.
                    area += p.area;
                    for c in 0..3 {
                        b[c] += p.area * p.in_room * bp[c];
                    }
                }
            }
            let name = q["name"].as_str().unwrap().to_string();
            let rel = [0, 1, 2].map(|c| {
                let r = q["B"][c].as_f64().unwrap();
                let noise = q["stderr"][c].as_f64().unwrap();
                assert!(noise < 2e-3 * r, "{name}: reference noise {noise} on {r}");
                b[c] / area / r - 1.0
            });
            (name, rel)
        })
        .collect()
}

/// Adaptive subdivision on the Cornell box: from the solution at 4 × 4 patches a quad (304
/// patches, the exact method), the quads whose neighbouring patches differ most, by flux, are
/// cut finer within 640 patches — the floor (the blocks' shadows and footprints) into 16 × 16,
/// the back and red walls into 8 × 8 — and solved again. Against the path tracer every room
/// surface is then within 1 % (measured 0.66 %; 2.4 % before) and the blocks' sides within 7 %
/// (6.2 %, the short block's side facing the open front, which sees the block's shadow on the
/// floor; 31 % before).
#[test]
fn adaptive_subdivision_brings_the_cornell_box_to_the_reference() {
    let (reference, spec) = cornell_box_and_reference();
    let solve = |room: &luz::radiosity::Room| {
        let f = room
            .form_factors(room.accurate_method(4, 64).unwrap())
            .unwrap();
        room.solve(&f, Solver::GaussSeidel, &SolveOptions::default())
            .unwrap()
            .radiosity
    };
    let spec = spec.uniform(4);
    let coarse = spec.build().unwrap();
    let plan = coarse.adaptive_subdivisions(&solve(&coarse), 640);
    assert_eq!(
        &plan[..3],
        &[16, 4, 4],
        "floor, ceiling front, ceiling back: {plan:?}"
    );
    let fine = spec.subdivided(&plan).unwrap().build().unwrap();
    assert!(fine.patches.len() <= 640);
    for (name, rel) in against_the_reference(&reference, &fine, &solve(&fine)) {
        let bound = if name.contains("block side") {
            0.07
        } else {
            0.01
        };
        for r in rel {
            assert!(r.abs() < bound, "{name}: {:+.2} %", 100.0 * r);
        }
    }
}

/// luz's default for the unit cube: nothing occludes, so the contour integral (exact) is chosen.
/// At subdivision 1 it gives the 6-patch analytic solution (ρ = 0.5, ceiling E = 1, from the
/// closed-form F of opposite unit squares, 0.19982489569838738, and F_adj = (1 − F_opp)/4,
/// solved with sympy: ceiling 1.09090909811, floor 0.181745826108, walls 0.181836268946) to
/// 10⁻⁵ (Gauss order 4 on squares that share an edge: 3.4 × 10⁻⁶); at the shipped subdivision 4 every row of F sums to 1 within 10⁻⁹ (the closed room
/// creates no energy) and every patch is within 0.1 % (here 10⁻⁶) of the order-8 solution,
/// where the hemicube at patch centres is off by up to 0.9 %.
#[test]
fn the_default_method_is_exact_in_the_unit_cube() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/rooms/unit-cube.json"
    ))
    .unwrap();
    let mut spec = RoomSpec::from_json(&text).unwrap();
    let solve = |room: &luz::radiosity::Room, method| {
        let f = room.form_factors(method).unwrap();
        let opts = SolveOptions {
            tolerance: 1e-13,
            ..SolveOptions::default()
        };
        (room.solve(&f, Solver::GaussSeidel, &opts).unwrap(), f)
    };
    spec.subdivision = 1;
    let six = spec.build().unwrap();
    let method = six.accurate_method(4, 64).unwrap();
    assert_eq!(method, FormFactorMethod::Exact { order: 4 });
    let (s, _) = solve(&six, method);
    let analytic = [0.181745826108, 1.09090909811, 0.181836268946];
    for (i, b) in s.radiosity.iter().enumerate() {
        let want = analytic[i.min(2)];
        assert!(
            (b[0] - want).abs() < 1e-5 * want,
            "patch {i}: {} vs {want}",
            b[0]
        );
    }
    spec.subdivision = 4;
    let room = spec.build().unwrap();
    let (s, f) = solve(&room, room.accurate_method(4, 64).unwrap());
    for i in 0..room.patches.len() {
        assert!(
            (f.row_sum(i) - 1.0).abs() < 1e-9,
            "row {i}: {}",
            f.row_sum(i)
        );
    }
    let (fine, _) = solve(&room, FormFactorMethod::Exact { order: 8 });
    let (hemicube, _) = solve(&room, FormFactorMethod::Hemicube { resolution: 64 });
    let worst = |x: &luz::radiosity::RoomSolution| {
        x.radiosity
            .iter()
            .zip(&fine.radiosity)
            .map(|(a, b)| (a[0] / b[0] - 1.0).abs())
            .fold(0.0, f64::max)
    };
    assert!(worst(&s) < 1e-6, "default: {}", worst(&s));
    assert!(
        worst(&hemicube) > 5e-3,
        "the hemicube's centre error: {}",
        worst(&hemicube)
    );
}

/// The radiosity chapter's images cannot drift from the code: each is rendered again as
/// `luz radiosity` renders it (the room's camera, 3 × 3 samples, the automatic exposure, the
/// command's default solver and tolerances) and must be the committed PNG byte for byte.
/// Regenerate with `luz radiosity exercises/rooms/unit-cube.json -o book/src/images/cube-radiosity.png`
/// and `luz radiosity exercises/rooms/cornell-box.json --subdivision 12 --resolution 128 -o
/// book/src/images/cornell-radiosity.png`.
#[test]
fn the_books_radiosity_images_are_what_the_code_renders() {
    use luz::radiosity::solve::SolveOptions;
    use luz::radiosity::{FormFactorMethod, RoomSpec, Solver};
    let root = env!("CARGO_MANIFEST_DIR");
    for (room, subdivision, resolution, image) in [
        ("unit-cube", None, 64, "cube-radiosity"),
        ("cornell-box", Some(12), 128, "cornell-radiosity"),
    ] {
        let text = std::fs::read_to_string(format!("{root}/exercises/rooms/{room}.json")).unwrap();
        let mut spec = RoomSpec::from_json(&text).unwrap();
        if let Some(s) = subdivision {
            spec = spec.uniform(s);
        }
        let room_built = spec.build().unwrap();
        let method = room_built.accurate_method(4, resolution).unwrap();
        if room == "unit-cube" {
            assert!(
                matches!(method, FormFactorMethod::Exact { .. }),
                "nothing occludes in a cube"
            );
        }
        let f = room_built.form_factors(method).unwrap();
        let opts = SolveOptions {
            tolerance: 1e-8,
            max_iterations: 100_000,
        };
        let sol = room_built.solve(&f, Solver::GaussSeidel, &opts).unwrap();
        let camera = room_built.camera.unwrap();
        let rendered = room_built
            .render_antialiased(&room_built.vertex_radiosity(&sol.radiosity), &camera, 3)
            .unwrap();
        let png = rendered
            .encode_png(room_built.auto_exposure(&sol.radiosity))
            .unwrap();
        let committed = std::fs::read(format!("{root}/book/src/images/{image}.png")).unwrap();
        assert!(
            png == committed,
            "{image}.png differs from what the code renders; regenerate it"
        );
    }
}

/// The exact method with occluders, against a closed form: from the centre of a tiny patch
/// (Gauss order 1: its centre only), a card halfway up hides exactly the half x > 0 of a 2 × 2
/// square 1 above. What is left is two 1 × 1 rectangles with a corner over the point, each
/// F = (1/2π)(A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))) with A = B = 1
/// (differential area to a parallel rectangle, Howell's catalogue C-11). The one Gauss point is
/// the patch's centre, so the values agree to rounding (10⁻¹²).
#[test]
fn a_card_hides_half_the_emitter_exactly() {
    use luz::radiosity::visibility::{Occluders, visible_patch_to_patch};
    let e = 1e-4;
    let receiver = [
        DVec3::new(-e, -e, 0.0),
        DVec3::new(e, -e, 0.0),
        DVec3::new(e, e, 0.0),
        DVec3::new(-e, e, 0.0),
    ];
    let emitter = [
        DVec3::new(-1.0, -1.0, 1.0),
        DVec3::new(-1.0, 1.0, 1.0),
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(1.0, -1.0, 1.0),
    ];
    let card = [
        DVec3::new(0.0, -2.0, 0.5),
        DVec3::new(0.0, 2.0, 0.5),
        DVec3::new(2.0, 2.0, 0.5),
        DVec3::new(2.0, -2.0, 0.5),
    ];
    let corner = |a: f64, b: f64| {
        let (sa, sb) = ((1.0 + a * a).sqrt(), (1.0 + b * b).sqrt());
        (a / sa * (b / sa).atan() + b / sb * (a / sb).atan()) / (2.0 * std::f64::consts::PI)
    };
    let occ = Occluders::new(&[receiver, emitter, card]).unwrap();
    assert_eq!(occ.quads(), vec![2]);
    let hidden = visible_patch_to_patch((&receiver, 0), (&emitter, 1), 1, &occ).unwrap();
    let open = visible_patch_to_patch(
        (&receiver, 0),
        (&emitter, 1),
        1,
        &Occluders::new(&[receiver, emitter]).unwrap(),
    )
    .unwrap();
    assert!((open - 4.0 * corner(1.0, 1.0)).abs() < 1e-12, "{open}");
    assert!((hidden - 2.0 * corner(1.0, 1.0)).abs() < 1e-12, "{hidden}");
    // Moved off the axis by 0.1, the card's shadow edge moves to x = 0.2 at the emitter.
    let shifted = card.map(|c| c + DVec3::new(0.1, 0.0, 0.0));
    let occ = Occluders::new(&[receiver, emitter, shifted]).unwrap();
    let f = visible_patch_to_patch((&receiver, 0), (&emitter, 1), 1, &occ).unwrap();
    let expected = 2.0 * corner(1.0, 1.0) + 2.0 * corner(0.2, 1.0);
    assert!((f - expected).abs() < 1e-12, "{f} against {expected}");
}

/// A closed room with an occluder in it creates no energy: the unit cube with a box floating
/// inside (its faces wound outwards). Every patch's hemisphere is tiled by the walls and the
/// box's faces that it sees, with the box's shadows clipped away, so every row of the exact F
/// sums to 1 within 10⁻⁹ — where the same room without clipping (the box's faces counted as if
/// nothing hid what lies behind them) gives rows far above 1.
#[test]
fn a_closed_room_with_an_occluder_keeps_its_energy() {
    let cube = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/exercises/rooms/unit-cube.json"
    ))
    .unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&cube).unwrap();
    // A box [0.3, 0.6] × [0.2, 0.5] × [0.35, 0.65], faces wound outwards.
    let (x0, x1, y0, y1, z0, z1) = (0.3, 0.6, 0.2, 0.5, 0.35, 0.65);
    let faces = [
        [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]], // bottom, −y
        [[x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]], // top, +y
        [[x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0]], // −x
        [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]], // +x
        [[x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]], // −z
        [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]], // +z
    ];
    for f in faces {
        v["quads"].as_array_mut().unwrap().push(serde_json::json!({
            "corners": f, "reflectance": 0.5, "subdivision": 2
        }));
    }
    let spec = RoomSpec::from_json(&v.to_string()).unwrap();
    let room = spec.build().unwrap();
    assert!(!room.nothing_occludes());
    let f = room
        .form_factors(FormFactorMethod::Exact { order: 3 })
        .unwrap();
    for i in 0..f.len() {
        assert!(
            (f.row_sum(i) - 1.0).abs() < 1e-9,
            "patch {i}: {}",
            f.row_sum(i)
        );
    }
    // Without clipping the walls would also see the room behind the box: rows above 1.
    let unclipped: f64 = (0..f.len())
        .map(|i| {
            let pi = &room.patches[i];
            room.patches
                .iter()
                .filter(|pj| pj.quad != pi.quad && pj.normal.dot(pi.center - pj.center) > 0.0)
                .map(|pj| patch_to_patch(&pi.corners, &pj.corners, 3).unwrap())
                .sum::<f64>()
        })
        .fold(0.0, f64::max);
    assert!(unclipped > 1.05, "{unclipped}");
}

/// No seam where two coplanar quads of one material meet: a 2 × 2 square cut into a left quad
/// of 2 × 2 patches and a right one of 3 × 3, so the right quad's corners fall inside the left
/// one's patch edges (T-junctions). The patches carry a linear field B = 1 + x + y/2. Rendered
/// head-on (60 pixels per unit, so the field's slope is 0.017 per pixel), the colour changes
/// across the shared line x = 0 (measured 0.033) by no more than between neighbouring columns
/// elsewhere (up to 0.036 where the fans' triangles meet): under 0.05. Shaded quad by quad (each
/// side's vertices averaging only its own patches) the jump is 0.51.
#[test]
fn coplanar_quads_meet_without_a_seam() {
    use luz::camera::Camera;
    use luz::radiosity::RoomSpec;
    let spec = RoomSpec::from_json(
        r#"{ "quads": [
          { "corners": [[-1,-1,0],[0,-1,0],[0,1,0],[-1,1,0]], "reflectance": 0.5, "subdivision": 2 },
          { "corners": [[0,-1,0],[1,-1,0],[1,1,0],[0,1,0]], "reflectance": 0.5, "subdivision": 3 } ] }"#,
    )
    .unwrap();
    let room = spec.build().unwrap();
    let b: Vec<[f64; 3]> = room
        .patches
        .iter()
        .map(|p| [1.0 + p.center.x + 0.5 * p.center.y; 3])
        .collect();
    // 2 units across 120 pixels: the camera at distance 1/tan(30°) sees exactly the square.
    let d = 1.0 / 30f64.to_radians().tan();
    let cam = Camera::new(
        DVec3::new(0.0, 0.0, d),
        DVec3::ZERO,
        DVec3::Y,
        60.0,
        120,
        120,
    )
    .unwrap();
    let im = room.render(&room.vertex_radiosity(&b), &cam).unwrap();
    let jump = |x: usize| {
        (5..115)
            .map(|y| (im.pixel(x + 1, y)[0] - im.pixel(x, y)[0]).abs())
            .fold(0.0, f64::max)
    };
    let seam = jump(59); // columns 59 and 60 lie either side of x = 0
    let elsewhere = (5..115)
        .filter(|x| !(58..=60).contains(x))
        .map(jump)
        .fold(0.0, f64::max);
    assert!(
        seam < 0.05,
        "jump across the seam {seam}, elsewhere {elsewhere}"
    );
    assert!(elsewhere < 0.05, "elsewhere {elsewhere}");
    // Each vertex on the line x = 0 is one value whichever quad it belongs to.
    let v = room.vertex_radiosity(&b);
    for (i, p) in room.vertices.iter().enumerate() {
        for (j, q) in room.vertices.iter().enumerate() {
            if p.distance(*q) < 1e-12 {
                assert_eq!(v[i], v[j], "vertices {i} and {j} at {p}");
            }
        }
    }
}

/// A surface is one material: a lamp set into a ceiling (coplanar, another emission) keeps its
/// edge, and so does a coplanar quad of another reflectance on the ceiling's other side.
#[test]
fn a_lamp_in_a_ceiling_keeps_its_edge() {
    use luz::radiosity::RoomSpec;
    let spec = RoomSpec::from_json(
        r#"{ "subdivision": 1, "quads": [
          { "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "reflectance": 0.5 },
          { "corners": [[1,0,0],[2,0,0],[2,1,0],[1,1,0]], "reflectance": 0.5, "emission": 1 },
          { "corners": [[-1,0,0],[0,0,0],[0,1,0],[-1,1,0]], "reflectance": 0.7 } ] }"#,
    )
    .unwrap();
    let v = spec
        .build()
        .unwrap()
        .vertex_radiosity(&[[1.0; 3], [5.0; 3], [2.0; 3]]);
    // At x = 1: vertex 1 (the ceiling) and 4 (the lamp); at x = 0: vertex 0 (the ceiling) and 9
    // (the other reflectance).
    assert_eq!((v[1], v[4]), ([1.0; 3], [5.0; 3]));
    assert_eq!((v[0], v[9]), ([1.0; 3], [2.0; 3]));
}

/// The room's hemicube scans each quad once and gives each cell to the patch holding the point
/// it sees; scanning every patch's polygon instead is the independent check. On the Cornell box
/// (a tapered floor, occluding blocks, patches in contact) every row must sum to the same
/// value, and an entry may differ only by the cells whose centres lie on a line between two
/// patches. A wrong patch lookup moves whole patches' worth (0.17 in one entry, seen).
#[test]
fn scanning_quads_once_gives_each_patch_its_own_cells() {
    let (_, spec) = cornell_box_and_reference();
    let room = spec.uniform(5).build().unwrap();
    let f = room
        .form_factors(FormFactorMethod::Hemicube { resolution: 64 })
        .unwrap();
    let cube = Hemicube::new(64).unwrap();
    let polygons: Vec<Vec<DVec3>> = room.patches.iter().map(|p| p.corners.to_vec()).collect();
    let (mut worst_row, mut worst_entry) = (0.0f64, 0.0f64);
    for (i, p) in room.patches.iter().enumerate() {
        let by_patch = cube
            .form_factors(p.viewpoint, p.normal, &polygons, Some(i))
            .unwrap();
        let row = f.row(i);
        let (a, b): (f64, f64) = (row.iter().sum(), by_patch.iter().sum());
        assert!((a - b).abs() < 1e-12, "row {i} sums to {a}, by patch {b}");
        let diff: f64 = row.iter().zip(&by_patch).map(|(x, y)| (x - y).abs()).sum();
        worst_row = worst_row.max(diff);
        worst_entry = row
            .iter()
            .zip(&by_patch)
            .fold(worst_entry, |w, (x, y)| w.max((x - y).abs()));
    }
    // One top-face cell at the centre holds 1/(π (N/2)²) ≈ 3.1e-4 of the hemicube; measured:
    // 1.8e-4 in one entry, 3.5e-4 in a row (the cells on a line between two neighbours), so
    // the bounds allow less than one central cell per entry and two in a row.
    assert!(worst_entry < 3e-4, "an entry moved {worst_entry}");
    assert!(worst_row < 6e-4, "a row moved {worst_row} in all");
}

/// A cell whose centre lies exactly on a line between two patches is shared by them. A diamond
/// 1 above the hemicube, cut 2 × 2, has its grid lines on the top face's two diagonals, which
/// run through cell centres; a quarter turn maps the hemicube's cells and the diamond's patches
/// onto themselves, so the four patches must get the same form factor. Given to one side, the
/// diagonals' cells make them differ by 8 % (0.094 against 0.102, seen).
#[test]
fn cells_on_a_line_between_patches_are_shared() {
    use luz::radiosity::quad_grid::QuadGrid;
    let diamond = [
        DVec3::new(0.0, -1.0, 1.0),
        DVec3::new(-1.0, 0.0, 1.0),
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(1.0, 0.0, 1.0),
    ];
    let cube = Hemicube::new(64).unwrap();
    let grid = QuadGrid::new(diamond, 0, 2).unwrap();
    let f = cube
        .grid_form_factors(DVec3::ZERO, DVec3::Z, &[grid], None)
        .unwrap();
    let whole = cube
        .form_factors(DVec3::ZERO, DVec3::Z, &[diamond.to_vec()], None)
        .unwrap()[0];
    assert!(whole > 0.3, "the diamond faces the centre: {whole}");
    assert!((f.iter().sum::<f64>() - whole).abs() < 1e-12);
    for x in &f {
        assert!((x - whole / 4.0).abs() < 1e-12 * whole, "{f:?}");
    }
}
