//! Solving the radiosity system (Eq. 6.5, §6.4): B = E + ρ F B, patch by patch
//! B_i = E_i + ρ_i Σ_j F_ij B_j, by Jacobi and Gauss–Seidel iteration and by progressive
//! refinement (shooting).
//!
//! The iteration converges when the spectral radius of ρF is below 1; that is guaranteed when
//! every ρ_i < 1 and every row sum Σ_j F_ij ≤ 1 (then ‖ρF‖∞ < 1). With a reflectance of 1 or
//! more, or rows summing above 1 (form factors that create energy), it may diverge and the
//! system may be singular: the solvers check these conditions first and report them as errors,
//! and they also stop with an error if the residual grows without bound, instead of hanging or
//! returning infinities.

use super::form_factor_matrix::FormFactors;
use crate::error::{Error, Result};
use crate::report::{Lang, Texts};
use rayon::prelude::*;
use serde::Serialize;

/// Stopping rules for the iterative solvers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolveOptions {
    /// Stop when the residual (see [`Solution::residuals`]) is below this.
    pub tolerance: f64,
    /// The cap on iterations (sweeps for Jacobi and Gauss–Seidel, shots for progressive).
    pub max_iterations: usize,
}

impl Default for SolveOptions {
    /// tolerance 1e-10, 10 000 iterations.
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 10_000,
        }
    }
}

/// A solution of the radiosity system, with how it was reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    /// B_i for each patch (the unit of the emission E).
    pub radiosity: Vec<f64>,
    /// Iterations taken (sweeps, or shots).
    pub iterations: usize,
    /// The residual after each iteration: max_i |E_i + ρ_i Σ_j F_ij B_j − B_i| for Jacobi and
    /// Gauss–Seidel; for progressive refinement, the unshot power left over the power emitted,
    /// Σ ΔB_i A_i / Σ E_i A_i.
    pub residuals: Vec<f64>,
    /// Whether the tolerance was met (false: the iteration cap was reached first).
    pub converged: bool,
}

/// Checks the inputs: sizes, E ≥ 0, 0 ≤ ρ < 1, F ≥ 0 with row sums ≤ 1 (+1e-9 for rounding).
fn check(f: &FormFactors, e: &[f64], rho: &[f64], opts: &SolveOptions) -> Result<()> {
    check_options(opts)?;
    check_channel(f.len(), e, rho)?;
    check_matrix(f)
}

/// A tolerance > 0 and at least one iteration, each named.
fn check_options(opts: &SolveOptions) -> Result<()> {
    if !(opts.tolerance.is_finite() && opts.tolerance > 0.0) {
        return Err(Error::Domain {
            name: "tolerance",
            value: opts.tolerance,
            expected: "a finite number > 0",
        });
    }
    if opts.max_iterations == 0 {
        return Err(Error::Domain {
            name: "max_iterations",
            value: 0.0,
            expected: "at least one iteration",
        });
    }
    Ok(())
}

/// One channel's E ≥ 0 and 0 ≤ ρ < 1, n of each.
fn check_channel(n: usize, e: &[f64], rho: &[f64]) -> Result<()> {
    if e.len() != n || rho.len() != n {
        let (ne, nr) = (e.len(), rho.len());
        return Err(Error::invalid(
            system(),
            Texts::by(|l| match l {
                Lang::En => format!("{n} patches but {ne} emissions and {nr} reflectances"),
                Lang::Pt => format!("{n} retalhos mas {ne} emissões e {nr} refletâncias"),
            }),
        ));
    }
    for i in 0..n {
        if !(e[i].is_finite() && e[i] >= 0.0) {
            return Err(Error::invalid(
                patch(i),
                Texts::by(|l| {
                    format!(
                        "{} = {} ({} ≥ 0)",
                        l.pick("emission", "emissão"),
                        l.num(e[i]),
                        l.pick("expected a finite number", "esperado um número finito")
                    )
                }),
            ));
        }
        if !(rho[i].is_finite() && (0.0..1.0).contains(&rho[i])) {
            return Err(Error::invalid(
                patch(i),
                Texts::by(|l| {
                    format!(
                        "{} = {} ({})",
                        l.pick("reflectance", "refletância"),
                        l.num(rho[i]),
                        l.pick(
                            "expected 0 ≤ ρ < 1: with ρ ≥ 1 the iteration need not converge",
                            "esperado 0 ≤ ρ < 1: com ρ ≥ 1 a iteração pode não convergir"
                        )
                    )
                }),
            ));
        }
    }
    // Every B is at most max E / (1 − max ρ) (the rows sum to at most 1): refuse a room whose
    // radiosities could pass the largest f64, naming its brightest emitter.
    let rho_max = rho.iter().copied().fold(0.0, f64::max);
    let brightest = e
        .iter()
        .copied()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((k, e_k)) = brightest.filter(|(_, e_max)| e_max / (1.0 - rho_max) >= 1e300) {
        return Err(Error::invalid(
            patch(k),
            Texts::by(|l| {
                format!(
                    "{} = {} {}",
                    l.pick("emission", "emissão"),
                    l.num(e_k),
                    l.pick(
                        "is too large: with the room's reflectances the radiosities could pass 10³⁰⁰ (lower the emissions)",
                        "é grande demais: com as refletâncias da sala as radiosidades poderiam passar de 10³⁰⁰ (reduza as emissões)"
                    )
                )
            }),
        ));
    }
    Ok(())
}

/// How far above 1 a row of F may sum from rounding alone.
pub(crate) const ROW_SUM_SLACK: f64 = 1e-9;

/// F ≥ 0, finite, rows summing to at most 1 + [`ROW_SUM_SLACK`]; rows checked in parallel, the
/// first bad row reported.
fn check_matrix(f: &FormFactors) -> Result<()> {
    let bad = (0..f.len()).into_par_iter().find_first(|&i| {
        let row = f.row(i);
        row.iter().any(|x| !(x.is_finite() && *x >= 0.0))
            || row.iter().sum::<f64>() > 1.0 + ROW_SUM_SLACK
    });
    let Some(i) = bad else {
        return Ok(());
    };
    let row = f.row(i);
    if let Some(j) = row.iter().position(|x| !(x.is_finite() && *x >= 0.0)) {
        return Err(Error::invalid(
            Texts::by(|l| format!("{} F[{i}][{j}]", l.pick("form factor", "fator de forma"))),
            Texts::by(|l| {
                format!(
                    "= {} ({} ≥ 0)",
                    l.num(row[j]),
                    l.pick("expected a finite number", "esperado um número finito")
                )
            }),
        ));
    }
    let sum: f64 = row.iter().sum();
    Err(Error::invalid(
        patch(i),
        Texts::by(|l| {
            format!(
                "{} {} > 1{}",
                l.pick("its form factors sum to", "seus fatores de forma somam"),
                l.num(sum),
                l.pick(
                    ", which creates energy: the system may diverge",
                    ", o que cria energia: o sistema pode divergir"
                )
            )
        }),
    ))
}

/// max_i |E_i + ρ_i Σ_j F_ij B_j − B_i|.
///
/// ```
/// use luz::radiosity::{form_factor_matrix::FormFactors, solve::residual};
/// let f = FormFactors::from_rows(vec![vec![0.0, 0.5], vec![0.5, 0.0]])?;
/// assert_eq!(residual(&f, &[1.0, 0.0], &[0.5, 0.5], &[1.0, 0.0]), 0.25);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn residual(f: &FormFactors, e: &[f64], rho: &[f64], b: &[f64]) -> f64 {
    (0..f.len())
        .into_par_iter()
        .map(|i| (e[i] + rho[i] * gather(f.row(i), b) - b[i]).abs())
        .reduce(|| 0.0, max_or_nan)
}

/// The larger of two residuals, NaN if either is (`f64::max` would drop a NaN and let a
/// broken iteration pass for converged).
fn max_or_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Σ_j F_ij B_j for one row, in four running sums (independent additions the processor can
/// overlap, several times faster than one chain; the rounding differs from a single sum's by a
/// few ulps, far below any tolerance).
fn gather(row: &[f64], b: &[f64]) -> f64 {
    let n = row.len().min(b.len());
    let (row, b) = (&row[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (rc, rr) = row.split_at(n - n % 4);
    let (bc, br) = b.split_at(n - n % 4);
    for (r4, b4) in rc.chunks_exact(4).zip(bc.chunks_exact(4)) {
        for k in 0..4 {
            acc[k] += r4[k] * b4[k];
        }
    }
    let tail: f64 = rr.iter().zip(br).map(|(fij, bj)| fij * bj).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

fn diverged(r: f64, first: f64) -> bool {
    !r.is_finite() || r > 1e6 * first.max(f64::MIN_POSITIVE)
}

fn diverged_error(iterations: usize, r: f64) -> Error {
    Error::invalid(
        Texts::by(|l| {
            l.pick("radiosity iteration", "iteração de radiosidade")
                .into()
        }),
        Texts::by(|l| {
            format!(
                "{} {iterations} {} {})",
                l.pick("diverged after", "divergiu após"),
                l.pick("iterations (residual", "iterações (resíduo"),
                l.num(r)
            )
        }),
    )
}

/// "patch i", where an error is.
fn patch(i: usize) -> Texts {
    Texts::by(|l| format!("{} {i}", l.pick("patch", "retalho")))
}

/// "radiosity system", where an error is.
fn system() -> Texts {
    Texts::by(|l| l.pick("radiosity system", "sistema de radiosidade").into())
}

/// Jacobi iteration: B⁽ᵏ⁺¹⁾ = E + ρ F B⁽ᵏ⁾, from B⁽⁰⁾ = E. Errors: the checks of the module.
///
/// ```
/// use luz::radiosity::{form_factor_matrix::FormFactors, solve::{jacobi, SolveOptions}};
/// // Two patches facing each other, F = 0.5 both ways, ρ = 0.5, one emits 1:
/// // B₁ = 1 + 0.25 B₂, B₂ = 0.25 B₁ ⇒ B₁ = 16/15, B₂ = 4/15.
/// let f = FormFactors::from_rows(vec![vec![0.0, 0.5], vec![0.5, 0.0]])?;
/// let s = jacobi(&f, &[1.0, 0.0], &[0.5, 0.5], &SolveOptions::default())?;
/// assert!((s.radiosity[0] - 16.0 / 15.0).abs() < 1e-10 && s.converged);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn jacobi(f: &FormFactors, e: &[f64], rho: &[f64], opts: &SolveOptions) -> Result<Solution> {
    check(f, e, rho, opts)?;
    let mut next = vec![0.0; f.len()];
    converge(e.to_vec(), opts, None, |b| {
        // One sweep, rows in parallel (each row reads only the previous iterate).
        next.par_iter_mut()
            .enumerate()
            .for_each(|(i, x)| *x = e[i] + rho[i] * gather(f.row(i), b));
        b.copy_from_slice(&next);
        residual(f, e, rho, b)
    })
}

/// Gauss–Seidel iteration (the method the chapter names, §6.4): like Jacobi, but each B_i is
/// updated in place, so later rows of a sweep use the new values; it typically needs about half
/// the sweeps. Errors: the checks of the module.
///
/// ```
/// use luz::radiosity::{form_factor_matrix::FormFactors, solve::{gauss_seidel, jacobi, SolveOptions}};
/// let f = FormFactors::from_rows(vec![vec![0.0, 0.5], vec![0.5, 0.0]])?;
/// let o = SolveOptions::default();
/// let gs = gauss_seidel(&f, &[1.0, 0.0], &[0.5, 0.5], &o)?;
/// assert!((gs.radiosity[1] - 4.0 / 15.0).abs() < 1e-10);
/// assert!(gs.iterations < jacobi(&f, &[1.0, 0.0], &[0.5, 0.5], &o)?.iterations);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn gauss_seidel(
    f: &FormFactors,
    e: &[f64],
    rho: &[f64],
    opts: &SolveOptions,
) -> Result<Solution> {
    let mut one = gauss_seidel_channels(f, &[e], &[rho], opts)?;
    Ok(one.remove(0))
}

/// [`gauss_seidel`] for several channels (R, G, B) of one room at once: each sweep reads each
/// row of F once for every channel still iterating, so the matrix — the cost, once it no longer
/// fits in the caches — is read once per sweep instead of once per channel. Each channel
/// stops at its own tolerance and gets exactly the values and iteration count it gets alone
/// ([`gauss_seidel`] is this function with one channel). Errors: the checks of the module
/// (the first to happen), divergence.
///
/// ```
/// use luz::radiosity::{form_factor_matrix::FormFactors, solve::{gauss_seidel, gauss_seidel_channels, SolveOptions}};
/// let f = FormFactors::from_rows(vec![vec![0.0, 0.5], vec![0.5, 0.0]])?;
/// let o = SolveOptions::default();
/// let (e, rho) = ([1.0, 0.0], [[0.5, 0.5], [0.2, 0.9]]);
/// let both = gauss_seidel_channels(&f, &[&e, &e], &[&rho[0], &rho[1]], &o)?;
/// // B₁ = 1/(1 − ρ₁ρ₂/4), B₂ = ρ₂ B₁/2 for each channel (solved by hand).
/// for (s, [r1, r2]) in both.iter().zip(rho) {
///     let b1 = 1.0 / (1.0 - r1 * r2 / 4.0);
///     assert!((s.radiosity[0] - b1).abs() < 1e-9 && (s.radiosity[1] - r2 * b1 / 2.0).abs() < 1e-9);
/// }
/// // A channel's result does not depend on the others being solved beside it.
/// assert_eq!(both[1], gauss_seidel(&f, &e, &rho[1], &o)?);
/// assert!(both[1].iterations < both[0].iterations); // ρ₁ρ₂ = 0.18 contracts faster than 0.25
/// # Ok::<(), luz::Error>(())
/// ```
pub fn gauss_seidel_channels(
    f: &FormFactors,
    e: &[&[f64]],
    rho: &[&[f64]],
    opts: &SolveOptions,
) -> Result<Vec<Solution>> {
    let k = e.len().min(rho.len());
    check_options(opts)?;
    for c in 0..k {
        check_channel(f.len(), e[c], rho[c])?;
    }
    check_matrix(f)?;
    let n = f.len();
    let mut b: Vec<Vec<f64>> = e[..k].iter().map(|x| x.to_vec()).collect();
    let mut residuals: Vec<Vec<f64>> = vec![Vec::new(); k];
    let mut done: Vec<Option<Solution>> = vec![None; k];
    // A sweep's row i needs Σ_{j<i} F_ij B_j of this sweep's values, which is sequential, and
    // Σ_{j≥i} F_ij B_j of the last sweep's, which is not: `upper` holds the latter for every
    // row and channel (row-major, k per row), computed for all rows in parallel in the same
    // pass over F that gives the last sweep's residual. The sequential part reads half of F.
    let mut upper = vec![0.0; n * k];
    let mut it = 0;
    loop {
        let active: Vec<usize> = (0..k).filter(|&c| done[c].is_none()).collect();
        if active.is_empty() {
            break;
        }
        // One parallel pass: each active channel's residual of its current B (after sweep
        // `it`) and its upper sums for sweep `it + 1`.
        let r = upper
            .par_chunks_mut(k)
            .enumerate()
            .fold(
                || vec![0.0; active.len()],
                |mut acc, (i, up)| {
                    let row = f.row(i);
                    for (slot, &c) in active.iter().enumerate() {
                        let (lo, hi) =
                            (gather(&row[..i], &b[c][..i]), gather(&row[i..], &b[c][i..]));
                        up[c] = hi;
                        let r = (e[c][i] + rho[c][i] * (lo + hi) - b[c][i]).abs();
                        acc[slot] = max_or_nan(acc[slot], r);
                    }
                    acc
                },
            )
            .reduce(
                || vec![0.0; active.len()],
                |a, x| a.iter().zip(&x).map(|(p, q)| max_or_nan(*p, *q)).collect(),
            );
        if it > 0 {
            for (slot, &c) in active.iter().enumerate() {
                let r = r[slot];
                residuals[c].push(r);
                if diverged(r, residuals[c][0]) {
                    return Err(diverged_error(it, r));
                }
                if r < opts.tolerance {
                    done[c] = Some(Solution {
                        radiosity: std::mem::take(&mut b[c]),
                        iterations: it,
                        residuals: std::mem::take(&mut residuals[c]),
                        converged: true,
                    });
                }
            }
        }
        if it == opts.max_iterations {
            break;
        }
        let active: Vec<usize> = (0..k).filter(|&c| done[c].is_none()).collect();
        it += 1;
        for i in 0..n {
            let row = &f.row(i)[..i];
            for &c in &active {
                b[c][i] = e[c][i] + rho[c][i] * (gather(row, &b[c][..i]) + upper[i * k + c]);
            }
        }
    }
    Ok((0..k)
        .map(|c| {
            done[c].take().unwrap_or_else(|| Solution {
                radiosity: std::mem::take(&mut b[c]),
                iterations: opts.max_iterations,
                residuals: std::mem::take(&mut residuals[c]),
                converged: false,
            })
        })
        .collect())
}

/// The loop shared by the three solvers: from the initial B, apply `step` (which updates B and
/// returns the residual after it) until the residual is below the tolerance (converged), the cap
/// is reached (not converged), or the residual exceeds 10⁶ times `scale` — the first residual
/// when `scale` is `None` — or is not finite (an error).
fn converge(
    mut b: Vec<f64>,
    opts: &SolveOptions,
    scale: Option<f64>,
    mut step: impl FnMut(&mut Vec<f64>) -> f64,
) -> Result<Solution> {
    let mut residuals = Vec::new();
    for k in 1..=opts.max_iterations {
        let r = step(&mut b);
        residuals.push(r);
        if diverged(r, scale.unwrap_or(residuals[0])) {
            return Err(diverged_error(k, r));
        }
        if r < opts.tolerance {
            return Ok(Solution {
                radiosity: b,
                iterations: k,
                residuals,
                converged: true,
            });
        }
    }
    Ok(Solution {
        radiosity: b,
        iterations: opts.max_iterations,
        residuals,
        converged: false,
    })
}

/// Progressive refinement (Cohen, Chen, Wallace and Greenberg 1988): repeatedly take the patch i
/// with the most unshot power ΔB_i A_i and shoot it: every patch j receives
/// ΔB_j += ρ_j F_ji ΔB_i (F_ji = F_ij A_i/A_j by reciprocity; here read from the matrix), and
/// ΔB_i = 0. It converges to the same solution as the gathering methods, and its early images
/// are already useful. The residual it records is the unshot power over the emitted power.
/// `areas` are the patches' areas. Errors: the checks of the module, an area ≤ 0.
///
/// ```
/// use luz::radiosity::{form_factor_matrix::FormFactors, solve::{progressive, SolveOptions}};
/// let f = FormFactors::from_rows(vec![vec![0.0, 0.5], vec![0.5, 0.0]])?;
/// let s = progressive(&f, &[1.0, 0.0], &[0.5, 0.5], &[1.0, 1.0], &SolveOptions::default())?;
/// assert!((s.radiosity[0] - 16.0 / 15.0).abs() < 1e-9);
/// # Ok::<(), luz::Error>(())
/// ```
pub fn progressive(
    f: &FormFactors,
    e: &[f64],
    rho: &[f64],
    areas: &[f64],
    opts: &SolveOptions,
) -> Result<Solution> {
    check(f, e, rho, opts)?;
    let n = f.len();
    if areas.len() != n {
        let na = areas.len();
        return Err(Error::invalid(
            system(),
            Texts::by(|l| match l {
                Lang::En => format!("{n} patches but {na} areas"),
                Lang::Pt => format!("{n} retalhos mas {na} áreas"),
            }),
        ));
    }
    if let Some(i) = areas.iter().position(|a| !(a.is_finite() && *a > 0.0)) {
        return Err(Error::invalid(
            patch(i),
            Texts::by(|l| {
                format!(
                    "{} = {} ({} > 0)",
                    l.pick("area", "área"),
                    l.num(areas[i]),
                    l.pick("expected", "esperado")
                )
            }),
        ));
    }
    let emitted: f64 = e.iter().zip(areas).map(|(e, a)| e * a).sum();
    if emitted == 0.0 {
        return Ok(Solution {
            radiosity: e.to_vec(),
            iterations: 0,
            residuals: Vec::new(),
            converged: true,
        });
    }
    let mut unshot = e.to_vec();
    converge(e.to_vec(), opts, Some(1.0), |b| {
        let (i, _) = unshot
            .iter()
            .zip(areas)
            .map(|(u, a)| u * a)
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (j, p)| {
                if p > best.1 { (j, p) } else { best }
            });
        let shoot = unshot[i];
        unshot[i] = 0.0;
        for j in 0..n {
            let fji = f.get(j, i);
            if fji != 0.0 {
                let d = rho[j] * fji * shoot;
                b[j] += d;
                unshot[j] += d;
            }
        }
        unshot.iter().zip(areas).map(|(u, a)| u * a).sum::<f64>() / emitted
    })
}
