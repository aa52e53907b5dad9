//! The catalogue of the chapter's formulas, each in plain Unicode (text output) and in LaTeX
//! (Markdown and LaTeX output) side by side, shared by the exercises, `luz calc` and the
//! tracer's `--explain`.

/// A formula in its two written forms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Formula {
    /// Plain Unicode, for a terminal.
    pub unicode: &'static str,
    /// LaTeX (math mode).
    pub latex: &'static str,
}

const fn f(unicode: &'static str, latex: &'static str) -> Formula {
    Formula { unicode, latex }
}

/// Flux of an isotropic source (§6.1): Φ = 4π I.
pub const ISOTROPIC_FLUX: Formula = f("Φ = I ω = 4π I", r"\Phi = I\,\omega = 4\pi I");
/// Snell's law solved for the transmitted angle (§6.1).
pub const SNELL: Formula = f(
    "θₜ = asin(n₁ sin θᵢ / n₂)",
    r"\theta_t = \arcsin\frac{n_1\sin\theta_i}{n_2}",
);
/// The critical angle (§6.1): sin θ_c = n₂/n₁.
pub const CRITICAL_ANGLE: Formula = f("θ_c = asin(n₂ / n₁)", r"\theta_c = \arcsin\frac{n_2}{n_1}");
/// The mirror direction of L about N (Exercise 6.10).
pub const REFLECTION_VECTOR: Formula = f("R = 2N(N·L) − L", r"R = 2N(N\cdot L) - L");
/// Blinn's half vector (§6.3).
pub const HALF_VECTOR: Formula = f("H = (L + V)/|L + V|", r"H = \frac{L+V}{|L+V|}");
/// The ray–plane parameter (§6.5), with the chapter's sign corrected.
pub const PLANE_T: Formula = f(
    "t = n·(P₀ − P_s) / (n·d)",
    r"t = \frac{\vec n\cdot(P_0 - P_s)}{\vec n\cdot\vec d}",
);
/// A point of a ray.
pub const RAY_POINT: Formula = f("P = P_s + t d", r"P = P_s + t\,\vec d");
/// The reflected direction of a ray, for the tracer.
pub const MIRROR_DIRECTION: Formula = f(
    "R = D − 2(D·N)N",
    r"\vec R = \vec D - 2(\vec D\cdot\vec N)\vec N",
);
/// The refracted direction of a ray, for the tracer.
pub const REFRACTED_DIRECTION: Formula = f(
    "T = η D + (η cos θᵢ − cos θₜ) N",
    r"\vec T = \eta\vec D + (\eta\cos\theta_i - \cos\theta_t)\vec N",
);
/// The roots of the ray–sphere quadratic a t² + 2b t + c = 0 (§6.5).
pub const SPHERE_ROOTS: Formula = f(
    "t = (−b ∓ √(b² − ac)) / a",
    r"t = \frac{-b \mp \sqrt{b^2 - ac}}{a}",
);
/// The chapter's ray–sphere method (§6.5), for a unit direction and an eye outside.
pub const SPHERE_CHAPTER: Formula = f(
    "v = EO·V, d = √(r² − (EO·EO − v²)), t = v ∓ d",
    r"v = \vec{EO}\cdot V,\ d = \sqrt{r^2 - (\vec{EO}\cdot\vec{EO} - v^2)},\ t = v \mp d",
);
/// The textbook quadratic formula for the ray–sphere roots.
pub const SPHERE_NAIVE: Formula = f(
    "t = (−b ∓ √(b² − 4ac))/2a",
    r"t = \frac{-b \mp \sqrt{b^2 - 4ac}}{2a}",
);
