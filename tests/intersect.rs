//! Intersections: each method against independent values, and the cases where methods fail.
//!
//! Reference values come from `tests/reference/intersect.py` (mpmath, 60 digits, on the exact
//! binary inputs the tests use) or from closed forms stated beside them.

#![allow(clippy::excessive_precision)]

use approx::assert_abs_diff_eq;
use glam::{DMat4, DVec3, DVec4};
use luz::intersect::Ray;
use luz::intersect::implicit::*;
use luz::intersect::plane::*;
use luz::intersect::quadric::*;
use luz::intersect::sphere::*;
use luz::intersect::triangle::*;

fn ray(o: [f64; 3], d: [f64; 3]) -> Ray {
    Ray::new(DVec3::from(o), DVec3::from(d)).unwrap()
}

// ---------------------------------------------------------------- plane

#[test]
fn exercise_6_19_and_the_chapter_sign() {
    let r = ray([-2.0, 1.0, 2.0], [1.0, 0.0, -1.0]);
    let (p0, n) = (DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, 1.0, 2.0));
    let hit = intersect_plane(&r, p0, n, 0.0).unwrap().hit().unwrap();
    // By hand: n·(P₀ − P_s) = (1,1,2)·(3,0,−2) = −1, n·d = −1, t = 1, P = (−1, 1, 1).
    assert_eq!(hit.t, 1.0);
    assert_eq!(hit.point, DVec3::new(-1.0, 1.0, 1.0));
    assert_abs_diff_eq!((hit.point - p0).dot(n), 0.0, epsilon = 1e-15);
    // The chapter's t = n·(P_s − P₀)/(n·d) = −1 gives (−3, 1, 3), which is off the plane:
    // (P − P₀)·n = (−4, 0, 3)·(1, 1, 2) = 2.
    let chapter_t = n.dot(r.origin - p0) / n.dot(r.direction);
    assert_eq!(chapter_t, -1.0);
    assert_eq!((r.at(chapter_t) - p0).dot(n), 2.0);
}

#[test]
fn plane_outcomes() {
    let n = DVec3::Z;
    assert_eq!(
        intersect_plane(&ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]), DVec3::ZERO, n, 0.0).unwrap(),
        PlaneIntersection::Parallel
    );
    assert_eq!(
        intersect_plane(&ray([3.0, 4.0, 0.0], [1.0, 1.0, 0.0]), DVec3::ZERO, n, 0.0).unwrap(),
        PlaneIntersection::InPlane
    );
    assert_eq!(
        intersect_plane(&ray([0.0, 0.0, 1.0], [0.0, 0.0, 1.0]), DVec3::ZERO, n, 0.0).unwrap(),
        PlaneIntersection::Behind { t: -1.0 }
    );
    // From below: a hit on the back face, normal turned to face the ray.
    let h = intersect_plane(&ray([0.0, 0.0, -1.0], [0.0, 0.0, 4.0]), DVec3::ZERO, n, 0.0)
        .unwrap()
        .hit()
        .unwrap();
    assert_eq!((h.t, h.normal, h.front_face), (0.25, -DVec3::Z, false));
    assert!(
        intersect_plane(
            &ray([0.0; 3], [1.0, 0.0, 0.0]),
            DVec3::ZERO,
            DVec3::ZERO,
            0.0
        )
        .is_err()
    );
}

#[test]
fn exercise_6_17_xy_plane_is_a_case() {
    // Plane z = 0: t = −z_s/z_d. From (1, 2, 3) along (1, 1, −2): t = 1.5, P = (2.5, 3.5, 0).
    let h = intersect_plane(
        &ray([1.0, 2.0, 3.0], [1.0, 1.0, -2.0]),
        DVec3::ZERO,
        DVec3::Z,
        0.0,
    )
    .unwrap()
    .hit()
    .unwrap();
    assert_eq!(h.t, 1.5);
    assert_eq!(h.point, DVec3::new(2.5, 3.5, 0.0));
}

// ---------------------------------------------------------------- sphere

const FAR: f64 = 1e4;

fn far_ray_f64(k: f64) -> [f64; 3] {
    let n = (k * k + FAR * FAR).sqrt();
    [k / n, 0.0, FAR / n]
}

fn far_ray_f32(k: f64) -> [f32; 3] {
    let n = (k * k + FAR * FAR).sqrt() as f32;
    [k as f32 / n, 0.0, 1e4f32 / n]
}

#[test]
fn far_unit_sphere_hit_at_half_radius() {
    // mpmath: near 9999.1339620958557985 (f64 inputs), 9999.1339495896460276 (f32 inputs).
    let (c64, c32) = ([0.0, 0.0, FAR], [0.0f32, 0.0, 1e4]);
    let exact64 = 9999.1339620958557985;
    let d = far_ray_f64(0.5);
    let robust = robust_roots([0.0; 3], d, c64, 1.0).unwrap().near;
    let naive = naive_roots([0.0; 3], d, c64, 1.0).unwrap().near;
    let chapter = chapter_roots([0.0; 3], d, c64, 1.0).unwrap().near;
    // f64: all three hit; the robust root is exact to 1 ulp, the others lose about 8 digits.
    assert!((robust - exact64).abs() < 2e-12, "robust {robust}");
    assert!((naive - exact64).abs() < 1e-6 && (naive - exact64).abs() > 1e-10);
    assert!((chapter - exact64).abs() < 1e-4 && (chapter - exact64).abs() > 1e-10);
    // f32: the robust method keeps 7 digits; the naive one finds the sphere tangent (both roots
    // 10000) and the chapter's rounds the chord to 9999 and 10001.
    let exact32 = 9999.1339495896460276;
    let r32 = robust_roots([0.0f32; 3], far_ray_f32(0.5), c32, 1.0).unwrap();
    assert!(((r32.near as f64) - exact32).abs() < 2e-3, "{r32:?}");
    let n32 = naive_roots([0.0f32; 3], far_ray_f32(0.5), c32, 1.0).unwrap();
    assert_eq!((n32.near, n32.far), (10000.0, 10000.0));
    let ch32 = chapter_roots([0.0f32; 3], far_ray_f32(0.5), c32, 1.0).unwrap();
    assert_eq!((ch32.near, ch32.far), (9999.0, 10001.0));
}

#[test]
fn far_unit_sphere_missed_at_one_and_a_half_radii() {
    // mpmath: no real root (the line passes 1.5 radii from the centre).
    let (c64, c32) = ([0.0, 0.0, FAR], [0.0f32, 0.0, 1e4]);
    let d = far_ray_f64(1.5);
    assert!(robust_roots([0.0; 3], d, c64, 1.0).is_none());
    assert!(naive_roots([0.0; 3], d, c64, 1.0).is_none());
    assert!(chapter_roots([0.0; 3], d, c64, 1.0).is_none());
    // f32: the naive and chapter forms report false hits; the robust one does not.
    assert!(robust_roots([0.0f32; 3], far_ray_f32(1.5), c32, 1.0).is_none());
    assert!(naive_roots([0.0f32; 3], far_ray_f32(1.5), c32, 1.0).is_some());
    assert!(chapter_roots([0.0f32; 3], far_ray_f32(1.5), c32, 1.0).is_some());
}

#[test]
fn origin_inside_exercise_6_20() {
    // mpmath: roots −1.3933259094191531085 and 4.5933259094191531085 (t = (16 ± √896)/10).
    let s = Sphere::new(DVec3::new(2.0, 4.0, 1.0), 8.0).unwrap();
    let r = ray([2.0, 0.0, 5.0], [1.0, 0.0, -2.0]);
    for m in [SphereMethod::Naive, SphereMethod::Robust] {
        let roots = s.roots(&r, m).unwrap();
        assert_abs_diff_eq!(roots.near, -1.3933259094191531085, epsilon = 1e-14);
        assert_abs_diff_eq!(roots.far, 4.5933259094191531085, epsilon = 1e-14);
        let hit = s.intersect(&r, 0.0, m).unwrap();
        assert_abs_diff_eq!(hit.t, 4.5933259094191531085, epsilon = 1e-14);
        assert!(!hit.front_face);
    }
    // The chapter's method needs a unit V; with the normalised ray it gives distances, and its
    // formula P = E + (v − d)V returns the point *behind* the eye (the near root, t < 0).
    let unit = r.normalized();
    let p = s.chapter_point(&unit).unwrap();
    let behind = r.at(-1.3933259094191531085);
    assert!((p - behind).length() < 1e-13, "{p} vs {behind}");
    assert!((p - r.origin).dot(r.direction) < 0.0);
}

#[test]
fn non_unit_direction() {
    // Eye at z = 5, unit sphere at the origin, direction (0, 0, −2): the hit is at t = 2.
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -2.0]);
    assert_eq!(s.intersect(&r, 0.0, SphereMethod::Robust).unwrap().t, 2.0);
    assert_eq!(s.intersect(&r, 0.0, SphereMethod::Naive).unwrap().t, 2.0);
    // The chapter's v = EO·V = 10 is no longer a distance; its d² = 1 − 25 + 100 = 76 gives
    // t = 10 − √76 = 1.2822…, a point 2.4356 from the surface.
    let t = s.roots(&r, SphereMethod::Chapter).unwrap().near;
    assert_abs_diff_eq!(t, 10.0 - 76f64.sqrt(), epsilon = 1e-14);
    assert!(((r.at(t)).length() - 1.0).abs() > 1.0);
}

#[test]
fn tangent_and_near_tangent() {
    // Exactly tangent: the line y = 1 touches the unit sphere at t = 5.
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let r = ray([-5.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
    let robust = s.roots(&r, SphereMethod::Robust).unwrap();
    assert_eq!((robust.near, robust.far), (5.0, 5.0));
    assert!(s.roots(&r, SphereMethod::Naive).is_some());
    assert!(
        s.roots(&r, SphereMethod::Chapter).is_none(),
        "the chapter's test is strict"
    );
    // Near tangent, y = 1 − 1e-9: mpmath roots 4.9999552786410935878, 5.0000447213589064122.
    let r = ray([-5.0, 1.0 - 1e-9, 0.0], [1.0, 0.0, 0.0]);
    let robust = s.roots(&r, SphereMethod::Robust).unwrap();
    let naive = s.roots(&r, SphereMethod::Naive).unwrap();
    // The problem is ill-conditioned (dt/dy = y/√(1 − y²) ≈ 2.2e4, so rounding y alone moves the
    // roots by up to 2.5e-12); the robust roots are within 2e-14 of the reference.
    assert_abs_diff_eq!(robust.near, 4.9999552786410935878, epsilon = 2e-14);
    assert_abs_diff_eq!(robust.far, 5.0000447213589064122, epsilon = 2e-14);
    // The naive discriminant b² − 4ac = 100 − (100 − 8e-9) keeps 7 digits: error ~2.5e-12.
    assert!((naive.near - 4.9999552786410935878).abs() > 1e-13);
    assert!((naive.near - 4.9999552786410935878).abs() < 1e-11);
}

#[test]
fn secondary_ray_just_off_a_huge_sphere() {
    // f32: r = 1000 at (0, −1000, 0), origin 0.01 above the top, aimed down; the exact root is
    // the height itself, f32(0.01) = 0.009999999776482582.
    let (o, d, c) = (
        [0.0f32, 1e-2, 0.0],
        [0.0f32, -1.0, 0.0],
        [0.0f32, -1e3, 0.0],
    );
    let exact = 1e-2f32 as f64;
    let robust = robust_roots(o, d, c, 1e3).unwrap().near as f64;
    let naive = naive_roots(o, d, c, 1e3).unwrap().near as f64;
    assert!((robust - exact).abs() / exact < 1e-5, "robust {robust}");
    assert!((naive - exact).abs() / exact > 5e-4, "naive {naive}"); // 0.1 % off
    // f64: r = 1e6, origin 1e-4 above. mpmath: 1.0000000000000000479e-4. Here both methods are
    // limited by the inputs themselves: f = o − c = 1e6 + 1e-4 is rounded to ulp(1e6) = 1.2e-10,
    // and c = f·f − r² cancels in its last bits; both keep 6 digits.
    let (o, d, c): ([f64; 3], [f64; 3], [f64; 3]) =
        ([0.0, 1e-4, 0.0], [0.0, -1.0, 0.0], [0.0, -1e6, 0.0]);
    for roots in [robust_roots(o, d, c, 1e6), naive_roots(o, d, c, 1e6)] {
        let t = roots.unwrap().near;
        assert!((t - 1e-4).abs() / 1e-4 < 1e-6, "{t}");
    }
}

#[test]
fn nearest_after_t_min_skips_the_surface_the_ray_starts_on() {
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    // Start on the surface at (0, 0, 1), going in: roots 0 and 2.
    let r = ray([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
    assert_eq!(s.intersect(&r, 1e-9, SphereMethod::Robust).unwrap().t, 2.0);
}

#[test]
fn bad_spheres() {
    assert!(Sphere::new(DVec3::ZERO, -1.0).is_err());
    assert!(Sphere::new(DVec3::ZERO, 0.0).is_err());
    assert!(Sphere::new(DVec3::ZERO, f64::NAN).is_err());
    assert!(Sphere::new(DVec3::new(f64::INFINITY, 0.0, 0.0), 1.0).is_err());
    assert!(Ray::new(DVec3::ZERO, DVec3::ZERO).is_err());
    assert!(Ray::new(DVec3::ZERO, DVec3::new(f64::NAN, 1.0, 0.0)).is_err());
}

// ---------------------------------------------------------------- triangle

/// The study's fan, unmoved.
fn fan() -> (DVec3, Vec<DVec3>) {
    luz::study::triangle::fan(0.0)
}

type TriangleTest = fn(&Ray, DVec3, DVec3, DVec3, f64) -> Option<TriangleHit>;

fn fan_hits(test: TriangleTest, ray: &Ray, c: DVec3, rim: &[DVec3]) -> usize {
    (0..rim.len())
        .filter(|&i| test(ray, c, rim[i], rim[(i + 1) % rim.len()], 0.0).is_some())
        .count()
}

#[test]
fn rays_at_shared_edges_find_no_cracks_in_the_watertight_test() {
    // 7 × 1999 rays from one eye at points along the 7 edges shared inside a triangle fan.
    // Measured when this test was written: Möller–Trumbore misses both triangles of 1736 of
    // the 13 993 rays (12 %); the watertight test misses none.
    let (c, rim) = fan();
    let eye = DVec3::new(0.3, -0.2, 5.0);
    let (mut mt_cracks, mut wt_cracks) = (0, 0);
    for e in &rim {
        for k in 1..2000 {
            let target = c + (k as f64 / 2000.0) * (*e - c);
            let r = Ray::new(eye, target - eye).unwrap();
            mt_cracks += (fan_hits(moller_trumbore, &r, c, &rim) == 0) as usize;
            wt_cracks += (fan_hits(watertight, &r, c, &rim) == 0) as usize;
        }
    }
    assert_eq!(wt_cracks, 0);
    assert!(mt_cracks > 1000, "Möller–Trumbore cracks: {mt_cracks}");
}

#[test]
fn rays_at_a_shared_vertex() {
    // 2000 rays from different eyes aimed exactly at the fan's centre vertex. Measured: MT
    // misses every triangle for 58 of them; watertight for none.
    let (c, rim) = fan();
    let (mut mt, mut wt) = (0, 0);
    for k in 0..2000 {
        let a = k as f64 * 0.001;
        let o = c + DVec3::new(a.cos() * 3.0, a.sin() * 3.0, 4.0 + a);
        let r = Ray::new(o, c - o).unwrap();
        mt += (fan_hits(moller_trumbore, &r, c, &rim) == 0) as usize;
        wt += (fan_hits(watertight, &r, c, &rim) == 0) as usize;
    }
    assert_eq!(wt, 0);
    assert!(mt > 10, "{mt}");
}

#[test]
fn the_two_triangle_tests_agree_inside() {
    // Exercise 6.18: a triangle on the xz plane, A = (0,0,0), B = (4,0,0), C = (0,0,4); ray from
    // (1, 3, 1) along (0, −1, 0.5): y = 0 at t = 3, point (1, 0, 2.5), λ = (1 − 1/4 − 2.5/4, …).
    let (a, b, c) = (
        DVec3::ZERO,
        DVec3::new(4.0, 0.0, 0.0),
        DVec3::new(0.0, 0.0, 4.0),
    );
    let r = ray([1.0, 3.0, 1.0], [0.0, -1.0, 0.5]);
    let expect = DVec3::new(1.0 - 0.25 - 0.625, 0.25, 0.625);
    for test in [moller_trumbore as TriangleTest, watertight] {
        let h = test(&r, a, b, c, 0.0).unwrap();
        assert_abs_diff_eq!(h.t, 3.0, epsilon = 1e-15);
        assert_abs_diff_eq!(h.barycentric, expect, epsilon = 1e-15);
        assert_abs_diff_eq!(h.hit.point, DVec3::new(1.0, 0.0, 2.5), epsilon = 1e-15);
    }
    // Outside, and in the plane of the triangle: misses for both.
    let out = ray([5.0, 3.0, 5.0], [0.0, -1.0, 0.0]);
    let inplane = ray([-1.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
    for test in [moller_trumbore as TriangleTest, watertight] {
        assert!(test(&out, a, b, c, 0.0).is_none());
        assert!(test(&inplane, a, b, c, 0.0).is_none());
    }
}

// ---------------------------------------------------------------- quadric

#[test]
fn quadric_sphere_matches_the_sphere_methods() {
    let q = Quadric::sphere(DVec3::new(2.0, 4.0, 1.0), 8.0).unwrap();
    let r = ray([2.0, 0.0, 5.0], [1.0, 0.0, -2.0]);
    let roots = q.roots(&r).roots;
    assert_abs_diff_eq!(roots[0], -1.3933259094191531085, epsilon = 1e-13);
    assert_abs_diff_eq!(roots[1], 4.5933259094191531085, epsilon = 1e-13);
    let h = q.intersect(&r, 0.0, f64::INFINITY, None).unwrap();
    // The gradient normal agrees with (P − C)/r.
    let expect = (h.point - DVec3::new(2.0, 4.0, 1.0)) / 8.0;
    assert_abs_diff_eq!(h.normal, -expect, epsilon = 1e-12); // from inside, turned to the ray
}

#[test]
fn cylinder_axis_cases() {
    let cyl = Quadric::cylinder(DVec3::ZERO, 1.0).unwrap();
    // Parallel to the axis, inside: a = b = 0, c = −1: no intersection.
    assert_eq!(
        cyl.roots(&ray([0.5, 0.0, 0.0], [0.0, 0.0, 1.0])).case,
        QuadricCase::NoSolution
    );
    // On the surface, along the axis: every t.
    assert_eq!(
        cyl.roots(&ray([1.0, 0.0, 0.0], [0.0, 0.0, 1.0])).case,
        QuadricCase::OnSurface
    );
    // Nearly parallel, tilt 1e-8: x = 1e-8 t reaches 1 at t = 1e8 (closed form), found.
    let r = cyl.roots(&ray([0.0, 0.0, 0.0], [1e-8, 0.0, 1.0]));
    assert_eq!(r.case, QuadricCase::Quadratic);
    assert_abs_diff_eq!(r.roots[1], 1e8, epsilon = 1e-6);
}

#[test]
fn cone_near_parallel_to_its_surface() {
    // x² + y² = z² and the ray (−1, 0, 0) + t (1, 0, 1 + ε): closed form t = 1/(2 + ε).
    let cone = Quadric::cone(DVec3::ZERO, std::f64::consts::FRAC_PI_4).unwrap();
    // Exactly parallel to the generator x = z: a = 0 up to tan(π/4)² rounding; the root is 1/2.
    let exact = cone.roots(&ray([-1.0, 0.0, 0.0], [1.0, 0.0, 1.0]));
    assert!(
        exact.roots.iter().any(|&t| (t - 0.5).abs() < 1e-15),
        "{exact:?}"
    );
    for eps in [1e-6, 1e-10] {
        let r = ray([-1.0, 0.0, 0.0], [1.0, 0.0, 1.0 + eps]);
        let roots = cone.roots(&r);
        let t = roots.roots.iter().copied().find(|t| *t > 0.0).unwrap();
        assert_abs_diff_eq!(t, 1.0 / (2.0 + eps), epsilon = 1e-15);
        // The textbook root (−b + √(b² − ac))/a on the same coefficients cancels: with ε = 1e-10
        // it keeps only ~6 digits.
        let [a, b, c] = roots.coefficients;
        let textbook = (-b - (b * b - a * c).sqrt()) / a;
        if eps == 1e-10 {
            assert!(
                (textbook - 1.0 / (2.0 + eps)).abs() > 1e-9,
                "textbook {textbook}"
            );
        }
    }
    // Exactly a = 0 (a cone written with k = 1 exactly): the explicit linear case.
    let k1 = Quadric::new(DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 0.0))).unwrap();
    let lin = k1.roots(&ray([-1.0, 0.0, 0.0], [1.0, 0.0, 1.0]));
    assert_eq!(lin.case, QuadricCase::Linear);
    assert_eq!(lin.roots, vec![0.5]);
}

#[test]
fn named_quadrics_have_their_closed_form_hits() {
    let r = ray([-5.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let e = Quadric::ellipsoid(DVec3::ZERO, DVec3::new(2.0, 1.0, 1.0)).unwrap();
    assert_abs_diff_eq!(
        e.intersect(&r, 0.0, f64::INFINITY, None).unwrap().t,
        3.0,
        epsilon = 1e-14
    );
    let h = Quadric::hyperboloid(DVec3::ZERO, 1.0, 1.0).unwrap();
    assert_abs_diff_eq!(
        h.intersect(&r, 0.0, f64::INFINITY, None).unwrap().t,
        4.0,
        epsilon = 1e-14
    );
    // Paraboloid x² + y² = z (f = 1/4), from (0, 0, −1) up the axis: the vertex at t = 1.
    let p = Quadric::paraboloid(DVec3::ZERO, 0.25).unwrap();
    let up = ray([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]);
    let hit = p.intersect(&up, 0.0, f64::INFINITY, None).unwrap();
    assert_abs_diff_eq!(hit.t, 1.0, epsilon = 1e-15);
    assert_abs_diff_eq!(hit.normal, -DVec3::Z, epsilon = 1e-15);
    // The paraboloid through (2, 0, 4): a horizontal ray at z = 4 meets it at x = ±2.
    let side = ray([-5.0, 0.0, 4.0], [1.0, 0.0, 0.0]);
    assert_abs_diff_eq!(
        p.intersect(&side, 0.0, f64::INFINITY, None).unwrap().t,
        3.0,
        epsilon = 1e-14
    );
}

#[test]
fn quadric_clipping() {
    let cyl = Quadric::cylinder(DVec3::ZERO, 1.0).unwrap();
    let r = ray([-5.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    assert_eq!(cyl.intersect(&r, 0.0, 4.5, None).unwrap().t, 4.0);
    assert!(cyl.intersect(&r, 0.0, 3.9, None).is_none());
    // Clip to a box that excludes the front wall: the back wall at t = 6 is next.
    let b = (DVec3::new(0.0, -2.0, -1.0), DVec3::new(2.0, 2.0, 1.0));
    assert_eq!(
        cyl.intersect(&r, 0.0, f64::INFINITY, Some(b)).unwrap().t,
        6.0
    );
}

#[test]
fn bad_quadrics() {
    assert!(Quadric::new(DMat4::ZERO).is_err());
    let mut q = DMat4::IDENTITY;
    q.x_axis.y = 0.5;
    assert!(Quadric::new(q).is_err(), "not symmetric");
    let mut nan = DMat4::IDENTITY;
    nan.w_axis.w = f64::NAN;
    assert!(Quadric::new(nan).is_err());
    let mut plane = DMat4::ZERO;
    plane.w_axis.z = 1.0;
    plane.z_axis.w = 1.0;
    assert!(Quadric::new(plane).is_err(), "no quadratic part");
    assert!(Quadric::sphere(DVec3::ZERO, -1.0).is_err());
    assert!(Quadric::cone(DVec3::ZERO, 2.0).is_err());
    assert!(
        Quadric::sphere(DVec3::ZERO, 1.0)
            .unwrap()
            .transformed(DMat4::ZERO)
            .is_err()
    );
}

// ---------------------------------------------------------------- implicit

fn torus_f(p: DVec3) -> f64 {
    torus(p, 2.0, 1.0)
}

fn torus_g(p: DVec3) -> DVec3 {
    torus_gradient(p, 2.0, 1.0)
}

#[test]
fn torus_along_its_diameter() {
    // From (−10, 0, 0) along +x the roots are x = −3, −1, 1, 3 (closed form), so t = 7 first.
    let r = ray([-10.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let s = Bracketing {
        t_max: 30.0,
        ..Bracketing::default()
    };
    let newton = newton_bisection(&r, torus_f, Some(&torus_g), 0.0, &s).unwrap();
    let ill = illinois(&r, torus_f, 0.0, &s).unwrap();
    let st = sphere_trace(
        &r,
        |p| torus_distance(p, 2.0, 1.0),
        0.0,
        &SphereTracing::default(),
    )
    .unwrap();
    for out in [newton, ill, st] {
        let h = out.hit().unwrap_or_else(|| panic!("{out:?}"));
        assert_abs_diff_eq!(h.t, 7.0, epsilon = 1e-8);
        assert_abs_diff_eq!(h.normal, -DVec3::X, epsilon = 1e-6);
    }
    // From inside the hole, t_min past the first root: the next root ahead is x = 1 (t = 11).
    let next = newton_bisection(&r, torus_f, Some(&torus_g), 10.0, &s).unwrap();
    assert_abs_diff_eq!(next.hit().unwrap().t, 11.0, epsilon = 1e-10);
}

#[test]
fn thin_shell_is_stepped_over_by_plain_marching() {
    // A torus with tube radius 1e-3 (shell 0.002 thick) and a marching step of 0.01 whose
    // samples straddle it: x = −2.001 and −1.999 lie between samples t = 7.99 and 8.00 + 0.005.
    let r = ray([-10.005, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let f = |p: DVec3| torus(p, 2.0, 1e-3);
    let plain = Bracketing {
        t_max: 30.0,
        search_minima: false,
        ..Bracketing::default()
    };
    assert_eq!(
        illinois(&r, f, 0.0, &plain).unwrap(),
        Outcome::Miss,
        "the false miss"
    );
    // Searching the minima of |g| finds the hidden pair; the first root is x = −2.001.
    let careful = Bracketing {
        t_max: 30.0,
        ..Bracketing::default()
    };
    let h = illinois(&r, f, 0.0, &careful).unwrap().hit().unwrap();
    assert_abs_diff_eq!(h.t, 10.005 - 2.001, epsilon = 1e-9);
    // Sphere tracing on the exact distance cannot overshoot.
    let st = sphere_trace(
        &r,
        |p| torus_distance(p, 2.0, 1e-3),
        0.0,
        &SphereTracing::default(),
    )
    .unwrap();
    assert_abs_diff_eq!(st.hit().unwrap().t, 10.005 - 2.001, epsilon = 1e-8);
}

#[test]
fn tangent_ray_over_the_top_of_the_tube() {
    // The line z = 1 touches the torus (R = 2, r = 1) at x = ±2: g(x) = (u² − 4u)² with
    // u = x + 2 near the first touch, a double root. Bracketing reports it as undecided.
    let r = ray([-10.005, 0.0, 1.0], [1.0, 0.0, 0.0]);
    let s = Bracketing {
        t_max: 30.0,
        ..Bracketing::default()
    };
    match illinois(&r, torus_f, 0.0, &s).unwrap() {
        Outcome::Undecided {
            reason: Undecided::Tangent,
            t,
        } => {
            assert_abs_diff_eq!(t, 8.005, epsilon = 1e-3)
        }
        other => panic!("expected a tangent, got {other:?}"),
    }
    // Sphere tracing crawls along the tube's top and hits its step cap.
    let st = sphere_trace(
        &r,
        |p| torus_distance(p, 2.0, 1.0),
        0.0,
        &SphereTracing {
            max_steps: 200,
            ..SphereTracing::default()
        },
    )
    .unwrap();
    assert!(
        matches!(
            st,
            Outcome::Undecided {
                reason: Undecided::IterationCap,
                ..
            }
        ),
        "{st:?}"
    );
}

#[test]
fn implicit_settings_are_checked() {
    let r = ray([0.0; 3], [1.0, 0.0, 0.0]);
    let bad = Bracketing {
        step: 0.0,
        ..Bracketing::default()
    };
    assert!(illinois(&r, torus_f, 0.0, &bad).is_err());
    let bad = SphereTracing {
        epsilon: -1.0,
        ..SphereTracing::default()
    };
    assert!(sphere_trace(&r, |p| p.length() - 1.0, 0.0, &bad).is_err());
}

// ---------------------------------------------------------------- properties

use proptest::prelude::*;

proptest! {
    /// On well-conditioned random cases the three sphere methods agree, and the robust hit
    /// point lies on the sphere.
    #[test]
    fn sphere_methods_agree_when_well_conditioned(
        ox in -10.0f64..10.0, oy in -10.0f64..10.0, oz in 5.0f64..20.0,
        tx in -0.5f64..0.5, ty in -0.5f64..0.5, r in 0.5f64..2.0,
    ) {
        let o = DVec3::new(ox, oy, oz);
        let target = DVec3::new(tx, ty, 0.0) * r;
        let d = (target - o).normalize();
        let s = Sphere::new(DVec3::ZERO, r).unwrap();
        let ray = Ray::new(o, d).unwrap();
        let a = s.roots(&ray, SphereMethod::Robust).unwrap();
        let b = s.roots(&ray, SphereMethod::Naive).unwrap();
        let c = s.roots(&ray, SphereMethod::Chapter).unwrap();
        prop_assert!((a.near - b.near).abs() < 1e-9 && (a.near - c.near).abs() < 1e-9);
        prop_assert!(((ray.at(a.near)).length() - r).abs() < 1e-12);
        // Scaling the direction scales t inversely, for the robust method.
        let fast = Ray::new(o, d * 3.0).unwrap();
        let a3 = s.roots(&fast, SphereMethod::Robust).unwrap();
        prop_assert!((a3.near * 3.0 - a.near).abs() < 1e-12);
    }

    /// The surface dispatch: for every kind of surface the t-only test finds the same t as the
    /// full intersection (or both miss), within the same interval, and the record built from
    /// that t equals the full one bit for bit (the tracer relies on it: the winner's record is
    /// built from its t).
    #[test]
    fn basic_intersect_agrees_with_the_full_intersection(
        ox in -4.0f64..4.0, oy in -4.0f64..4.0, oz in 3.0f64..9.0,
        tx in -2.0f64..2.0, ty in -2.0f64..2.0, t_max in 0.5f64..20.0,
    ) {
        use luz::intersect::{Interval, surface::Surface};
        let o = DVec3::new(ox, oy, oz);
        let ray = Ray::new(o, DVec3::new(tx, ty, 0.0) - o).unwrap();
        let surfaces = [
            Surface::Sphere(Sphere::new(DVec3::new(0.3, -0.2, 0.1), 1.2).unwrap()),
            Surface::Plane { point: DVec3::ZERO, normal: DVec3::Z, bounds: None },
            Surface::Plane {
                point: DVec3::ZERO,
                normal: DVec3::new(0.0, 0.6, 0.8),
                bounds: Some((DVec3::splat(-1.0), DVec3::splat(1.0))),
            },
            Surface::Triangle([DVec3::new(-1.0, -1.0, 0.0), DVec3::new(1.5, -0.5, 0.2), DVec3::new(0.0, 1.5, -0.3)]),
            Surface::Quadric(Quadric::cylinder(DVec3::ZERO, 0.8).unwrap(), Some((DVec3::splat(-2.0), DVec3::splat(2.0)))),
            Surface::Torus(DVec3::ZERO, 1.0, 0.3),
        ];
        for (k, s) in surfaces.iter().enumerate() {
            for range in [Interval::AHEAD, Interval::up_to(t_max)] {
                let full = s.intersect(&ray, range);
                let t = s.basic_intersect(&ray, range);
                prop_assert_eq!(t, full.map(|h| h.t), "surface {} in {:?}", k, range);
                if let Some(t) = t {
                    prop_assert!(range.contains(t));
                    if range == Interval::AHEAD {
                        prop_assert_eq!(s.interaction(&ray, t), full, "surface {}", k);
                    }
                }
            }
        }
    }

    /// The t-only sphere test with its two early rejections gives the robust roots' t bit for
    /// bit, where the rejections are closest to being wrong: rays aimed within 10⁻¹⁶–10⁻⁴ of
    /// the rim (inside and out), spheres from 1 to 10⁸ radii away, origins on and inside the
    /// sphere. With no margin on the plain discriminant it fails (a grazing hit rejected).
    #[test]
    fn robust_nearest_is_the_robust_roots_nearest(
        log_r in -3.0f64..3.0, log_dist in 0.0f64..8.0, log_off in -16.0f64..-4.0,
        inward in any::<bool>(), phi in 0.0f64..std::f64::consts::TAU, start in 0usize..3, t_max in prop_oneof![Just(f64::INFINITY), 0.0f64..1e9],
    ) {
        let r = 10f64.powf(log_r);
        let c = [0.3 * r, -0.2 * r, 0.1 * r];
        let centre = DVec3::from_array(c);
        // The eye: far away, on the sphere, or inside it.
        let dir0 = DVec3::new(phi.cos(), phi.sin(), 0.7).normalize();
        let o = match start {
            0 => centre + dir0 * r * 10f64.powf(log_dist).max(1.0),
            1 => centre + dir0 * r,
            _ => centre + dir0 * r * 0.5,
        };
        // Aim at a point of the rim as seen from o (perpendicular to o − centre), pushed in or out.
        let side = dir0.cross(DVec3::Z).normalize();
        let off = 10f64.powf(log_off) * if inward { -1.0 } else { 1.0 };
        let target = centre + side * r * (1.0 + off);
        let d = (target - o).to_array();
        let o = o.to_array();
        let reference = robust_roots(o, d, c, r)
            .and_then(|roots| roots.nearest_after(0.0))
            .filter(|t| *t < t_max);
        prop_assert_eq!(robust_nearest(o, d, c, r, 0.0, t_max), reference);
    }

    /// The sphere list (four at a time, rejections without branches) finds what testing each
    /// sphere alone by `robust_nearest` finds, bit for bit: the nearest t and its sphere (the
    /// first of equal ones), and every sphere met before t_max, in order — for 1 to 11
    /// spheres (a padded last chunk), rays grazing one of them, from outside and inside.
    #[test]
    fn the_sphere_list_is_each_sphere_tested_alone(
        spheres in proptest::collection::vec((-5.0f64..5.0, -5.0f64..5.0, -12.0f64..-2.0, 0.2f64..3.0), 1..12),
        graze in 0usize..12, log_off in -15.0f64..-1.0, inward in any::<bool>(),
        inside in any::<bool>(), t_max in prop_oneof![Just(f64::INFINITY), 0.5f64..30.0],
    ) {
        let list_of: Vec<Sphere> = spheres
            .iter()
            .map(|&(x, y, z, r)| Sphere::new(DVec3::new(x, y, z), r).unwrap())
            .collect();
        let mut list = SphereList::default();
        for s in &list_of {
            list.push(s);
        }
        prop_assert_eq!(list.len(), list_of.len());
        // Aim at the rim of one sphere (or start inside it).
        let aim = &list_of[graze % list_of.len()];
        let o = if inside { aim.center() } else { DVec3::ZERO };
        let side = (aim.center() - DVec3::ZERO).cross(DVec3::Y).normalize();
        let off = 10f64.powf(log_off) * if inward { -1.0 } else { 1.0 };
        let target = aim.center() + side * aim.radius() * (1.0 + off);
        let ray = Ray::new(o, target - o).unwrap();
        let (oa, da) = (ray.origin.to_array(), ray.direction.to_array());
        let alone: Vec<Option<f64>> = list_of
            .iter()
            .map(|s| robust_nearest(oa, da, s.center().to_array(), s.radius(), 0.0, t_max))
            .collect();
        let mut expected: Option<(f64, usize)> = None;
        for (i, t) in alone.iter().enumerate() {
            if let Some(t) = *t
                && expected.is_none_or(|(best, _)| t < best)
            {
                expected = Some((t, i));
            }
        }
        prop_assert_eq!(list.nearest(&ray, t_max), expected);
        let met: Vec<usize> = (0..alone.len()).filter(|&i| alone[i].is_some()).collect();
        let mut found = Vec::new();
        list.for_each_hit(&ray, t_max, |i| { found.push(i); true });
        prop_assert_eq!(&found, &met);
        // Stopping early stops at the first.
        let mut first = Vec::new();
        list.for_each_hit(&ray, t_max, |i| { first.push(i); false });
        prop_assert_eq!(first, met.first().copied().into_iter().collect::<Vec<_>>());
    }

    /// Away from the edges, the two triangle tests agree on t and on the barycentrics.
    #[test]
    fn triangle_tests_agree_inside(u in 0.01f64..0.98, v in 0.01f64..0.98, ox in -3.0f64..3.0, oy in -3.0f64..3.0) {
        prop_assume!(u + v < 0.98);
        let (a, b, c) = (DVec3::new(0.0, 0.0, 0.0), DVec3::new(2.0, 0.1, 0.3), DVec3::new(0.2, 1.5, -0.4));
        let target = a + u * (b - a) + v * (c - a);
        let o = DVec3::new(ox, oy, 4.0);
        let ray = Ray::new(o, target - o).unwrap();
        let m = moller_trumbore(&ray, a, b, c, 0.0).unwrap();
        let w = watertight(&ray, a, b, c, 0.0).unwrap();
        prop_assert!((m.t - 1.0).abs() < 1e-12 && (w.t - 1.0).abs() < 1e-12);
        prop_assert!((m.barycentric - w.barycentric).length() < 1e-12);
        prop_assert!((w.barycentric - DVec3::new(1.0 - u - v, u, v)).length() < 1e-12);
    }
}

#[test]
fn a_rotated_cylinder_near_its_axis_keeps_t_in_its_own_frame() {
    use luz::intersect::quadric::{FramedQuadric, Quadric};
    // A unit cylinder turned 0.7 rad about x; a ray 0.5 off its axis at 1e-8 rad from it meets
    // the wall at t = √0.75 / sin ε (closed form in the cylinder's frame).
    let turn = glam::DMat4::from_rotation_x(0.7);
    let framed = FramedQuadric::new(Quadric::cylinder(DVec3::ZERO, 1.0).unwrap(), turn).unwrap();
    let world = framed.world().unwrap();
    let eps: f64 = 1e-8;
    let ray = Ray::new(
        turn.transform_point3(DVec3::new(0.5, 0.0, 0.0)),
        turn.transform_vector3(DVec3::new(0.0, eps.sin(), eps.cos())),
    )
    .unwrap();
    let exact = 0.75f64.sqrt() / eps.sin();
    let local = framed.intersect(&ray, 0.0, f64::INFINITY).unwrap().t;
    // The world ray's rounding (1e-16 in a unit direction) is 1e-8 of the angle: that is the
    // floor; the local frame reaches it.
    assert!(
        ((local - exact) / exact).abs() < 1e-7,
        "local frame: {local:e} vs {exact:e}"
    );
    // The world matrix's rounding swamps a = ε²: the world frame loses t.
    let w = world
        .intersect(&ray, 0.0, f64::INFINITY, None)
        .map_or(0.0, |h| h.t);
    assert!(
        ((w - exact) / exact).abs() > 1e-3,
        "world frame kept t: {w:e}"
    );
}

#[test]
fn a_bvh_over_boxes_spaced_exponentially_finds_every_one() {
    use luz::intersect::bvh::{Aabb, Bvh};
    // Boxes at x = 2ⁱ: the surface-area heuristic peels them off one at a time, a tree as deep
    // as there are boxes (300) unless the build bounds its depth. A traversal stack that filled
    // used to drop nodes silently: here every box must be found by a ray through it alone.
    let n = 300;
    let centre = |i: i32| DVec3::new(2f64.powi(i), 0.0, 0.0);
    let boxes: Vec<Aabb> = (0..n)
        .map(|i| Aabb {
            lo: centre(i) * 0.98 - DVec3::new(0.0, 0.25, 0.25),
            hi: centre(i) * 1.02 + DVec3::new(0.0, 0.25, 0.25),
        })
        .collect();
    let bvh = Bvh::build(&boxes);
    assert!(bvh.depth() <= 64, "depth {}", bvh.depth());
    for i in 0..n {
        let ray = ray([centre(i).x, 0.0, -10.0], [0.0, 0.0, 1.0]);
        // Only box i is really hit: found if and only if the traversal tests it.
        let found = bvh.nearest(&ray, f64::INFINITY, |k, _| (k == i as usize).then_some(1.0));
        assert_eq!(found.map(|(_, k)| k), Some(i as usize), "box {i}");
        let mut along = Vec::new();
        bvh.for_each_along(&ray, f64::INFINITY, |k| {
            along.push(k);
            true
        });
        // Whole leaves are visited: box i and at most a few neighbours sharing its leaf.
        assert!(
            along.contains(&(i as usize)) && along.len() <= 4,
            "box {i}: {along:?}"
        );
    }
}
