//! The library's errors in the user's language.
//!
//! [`Error::Invalid`] carries both languages from where it is raised. [`Error::Domain`] and
//! [`Error::Degenerate`] carry a short English phrase (`"a finite number > 0"`) whose
//! Portuguese is in the catalogue [`phrase`]; a test checks that every phrase in the sources
//! is there. [`json_problem`] and [`io_problem`] put the messages of serde_json and of the
//! operating system into either language.

use super::lang::{Lang, Texts};
use crate::error::Error;

impl Error {
    /// The message in `lang`: what was refused, its value, what is accepted.
    ///
    /// ```
    /// use luz::report::Lang;
    /// let e = luz::optics::critical_angle(-1.5, 1.0).unwrap_err();
    /// assert_eq!(e.message(Lang::En), "n1 = -1.5 is out of range: expected a finite number > 0");
    /// assert_eq!(e.message(Lang::Pt), "n1 = -1,5 está fora do domínio: esperado um número finito > 0");
    /// ```
    #[must_use]
    pub fn message(&self, lang: Lang) -> String {
        match self {
            Error::Domain {
                name,
                value,
                expected,
            } => format!(
                "{name} = {} {} {}",
                number(*value, lang),
                lang.pick(
                    "is out of range: expected",
                    "está fora do domínio: esperado"
                ),
                phrase(expected, lang)
            ),
            Error::ZeroVector { name } => format!(
                "{name} {}",
                lang.pick(
                    "has no direction: expected a finite, non-zero vector",
                    "não tem direção: esperado um vetor finito e não nulo"
                )
            ),
            Error::Degenerate { what } => format!(
                "{}: {}",
                lang.pick("degenerate input", "entrada degenerada"),
                phrase(what, lang)
            ),
            Error::Invalid { location, problem } => {
                format!("{}: {}", location.get(lang), problem.get(lang))
            }
        }
    }
}

/// A refused value as the user's language writes it: `NaN` and `∞` for the non-finite ones.
fn number(x: f64, lang: Lang) -> String {
    if x.is_nan() {
        "NaN".into()
    } else {
        lang.num(x)
    }
}

/// The Portuguese of the library's short English phrases (`expected …`, `what …`); English
/// returns the phrase itself. A phrase missing from the catalogue is returned in English (the
/// test `every_phrase_is_translated` keeps that from happening).
///
/// ```
/// use luz::report::{Lang, messages::phrase};
/// assert_eq!(phrase("a finite number > 0", Lang::Pt), "um número finito > 0");
/// assert_eq!(phrase("a finite number > 0", Lang::En), "a finite number > 0");
/// ```
#[must_use]
pub fn phrase(en: &str, lang: Lang) -> &str {
    if lang == Lang::En {
        return en;
    }
    PHRASES
        .iter()
        .find(|(e, _)| *e == en)
        .map_or(en, |(_, pt)| pt)
}

/// English and Portuguese of every `expected` and `what` phrase of the library.
pub(crate) const PHRASES: &[(&str, &str)] = &[
    ("0 < near < far", "0 < near < far"),
    (
        "1 to 8 Gauss points per side",
        "1 a 8 pontos de Gauss por lado",
    ),
    (
        "1 to 8 samples per pixel side",
        "1 a 8 amostras por lado do pixel",
    ),
    ("a delta form factor ≥ 0", "um fator de forma elementar ≥ 0"),
    ("a finite angle in rad", "um ângulo finito em rad"),
    (
        "a finite distance greater than near",
        "uma distância finita maior que near",
    ),
    ("a finite number > 0", "um número finito > 0"),
    ("a finite number ≥ 0", "um número finito ≥ 0"),
    (
        "a half-width large enough that cos β < 1 in f64 (β > 1e-8 rad)",
        "uma semiabertura grande o bastante para que cos β < 1 em f64 (β > 10⁻⁸ rad)",
    ),
    ("a row of the image", "uma linha da imagem"),
    ("a sine in [0, 1]", "um seno em [0, 1]"),
    (
        "a whole number of cells ≥ 0",
        "um número inteiro de células ≥ 0",
    ),
    (
        "an angle in [0, π/2) rad (at π/2 the patch has no projected area)",
        "um ângulo em [0, π/2) rad (em π/2 o retalho não tem área projetada)",
    ),
    (
        "an angle of incidence in [0°, 90°]",
        "um ângulo de incidência em [0°, 90°]",
    ),
    ("fewer than 2³² − 1 polygons", "menos de 2³² − 1 polígonos"),
    ("fewer than 2³² − 1 quads", "menos de 2³² − 1 quadriláteros"),
    ("at least 1 patch per side", "pelo menos 1 retalho por lado"),
    (
        "one subdivision per quad of the room",
        "uma subdivisão por quadrilátero da sala",
    ),
    (
        "an even number of cells per face, 2 to 4096",
        "um número par de células por face, de 2 a 4096",
    ),
    (
        "an even whole number, 2 to 4096",
        "um número inteiro par, de 2 a 4096",
    ),
    ("at least 1 cell per side", "ao menos 1 célula por lado"),
    (
        "at most 2²⁶ samples in all (width × height × samples²): lower the samples or the image size",
        "no máximo 2²⁶ amostras ao todo (largura × altura × amostras²): reduza as amostras ou o tamanho da imagem",
    ),
    ("at least 1 point", "ao menos 1 ponto"),
    ("at least one iteration", "ao menos uma iteração"),
    ("at least 1 sample", "ao menos 1 amostra"),
    ("at least 1 × 1 pixels", "ao menos 1 × 1 pixels"),
    ("at least 1", "ao menos 1"),
    (
        "at most 2^26 (about 67 million) pixels",
        "no máximo 2^26 (cerca de 67 milhões de) pixels",
    ),
    ("finite coordinates", "coordenadas finitas"),
    (
        "one value per polygon vertex",
        "um valor por vértice do polígono",
    ),
    ("sixteen finite numbers", "dezesseis números finitos"),
    (
        "whole numbers of pixels, 1 to 65536",
        "números inteiros de pixels, de 1 a 65536",
    ),
    ("a coefficient in [0, 1]", "um coeficiente em [0, 1]"),
    ("[0, 1]", "[0, 1]"),
    (
        "a cosine in [0, 1] (an angle of incidence in [0, π/2])",
        "um cosseno em [0, 1] (um ângulo de incidência em [0, π/2])",
    ),
    (
        "an angle of incidence in [0, π/2] rad",
        "um ângulo de incidência em [0, π/2] rad",
    ),
    (
        "an angle of refraction in (0, π/2] rad",
        "um ângulo de refração em (0, π/2] rad",
    ),
    (
        "a half-aperture in (0, π/2] rad",
        "uma semiabertura em (0, π/2] rad",
    ),
    ("degrees in (0, 180)", "graus em (0, 180)"),
    ("an angle in [0, π] rad", "um ângulo em [0, π] rad"),
    ("an angle in [0, π/2] rad", "um ângulo em [0, π/2] rad"),
    (
        "L and V point in opposite directions, so they have no halfway vector",
        "L e V apontam em direções opostas, então não têm vetor bissetor",
    ),
    (
        "Q has no quadratic part: the surface is a plane (or nothing)",
        "Q não tem parte quadrática: a superfície é um plano (ou nada)",
    ),
    (
        "Q is not symmetric (Q[i][j] ≠ Q[j][i])",
        "Q não é simétrica (Q[i][j] ≠ Q[j][i])",
    ),
    (
        "Q is the zero matrix: every point satisfies xᵀQx = 0",
        "Q é a matriz nula: todo ponto satisfaz xᵀQx = 0",
    ),
    (
        "a form-factor matrix must be square",
        "uma matriz de fatores de forma deve ser quadrada",
    ),
    (
        "a polygon needs at least 3 vertices",
        "um polígono precisa de ao menos 3 vértices",
    ),
    (
        "an occluder needs at least 3 vertices",
        "um oclusor precisa de ao menos 3 vértices",
    ),
    (
        "attenuation c1 = c2 = c3 = 0 divides by zero",
        "a atenuação c1 = c2 = c3 = 0 divide por zero",
    ),
    (
        "both sources have zero intensity, so every position is equally (un)lit",
        "as duas fontes têm intensidade zero, então toda posição é igualmente (não) iluminada",
    ),
    ("the PNG encoder failed", "o codificador PNG falhou"),
    (
        "the interpolated normal is zero (the vertex normals cancel)",
        "a normal interpolada é nula (as normais dos vértices se cancelam)",
    ),
    (
        "the lit point is at the light source (no direction to the light)",
        "o ponto iluminado está na fonte (sem direção para a luz)",
    ),
    (
        "the occluder is degenerate or its plane holds the light",
        "o oclusor é degenerado ou seu plano contém a fonte",
    ),
    (
        "the point and the vertices must have finite coordinates",
        "o ponto e os vértices devem ter coordenadas finitas",
    ),
    (
        "the point is outside the polygon",
        "o ponto está fora do polígono",
    ),
    (
        "the quadrilateral has zero area",
        "o quadrilátero tem área zero",
    ),
    (
        "the rectangle's edges are zero or parallel (zero area)",
        "as arestas do retângulo são nulas ou paralelas (área zero)",
    ),
    ("the transform is singular", "a transformação é singular"),
    (
        "the triangle has zero area, so barycentric coordinates are undefined",
        "o triângulo tem área zero, então as coordenadas baricêntricas não são definidas",
    ),
    (
        "the triangle has zero area, so it has no normal",
        "o triângulo tem área zero, então não tem normal",
    ),
    (
        "the worked point is behind the light",
        "o ponto de exemplo está atrás da fonte",
    ),
];

/// Parses JSON `text` as a `T` (a scene, a room, an exercise); an error names `what`, the path
/// of the field in the document (`objects[2].radius`) and the problem with its line and column.
///
/// ```
/// # use luz::report::Lang;
/// let e = luz::trace::scene::SceneSpec::from_json(r#"{ "camera": { "width": "x" } }"#).unwrap_err();
/// assert!(e.message(Lang::En).starts_with("scene file, camera.width: invalid type"), "{}", e.message(Lang::En));
/// ```
pub(crate) fn from_json_at<T: serde::de::DeserializeOwned>(
    text: &str,
    what: crate::report::Texts,
) -> crate::Result<T> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let problem = json_problem(e.inner());
        let location = if path.is_empty() || path == "." {
            what
        } else {
            crate::report::Texts::by(|l| format!("{}, {path}", what.get(l)))
        };
        crate::Error::invalid(location, problem)
    })
}

/// A serde_json error as a problem in both languages: what is wrong, then where (line and
/// column). The common messages are translated; any other keeps serde's English after a
/// Portuguese lead.
///
/// ```
/// use luz::report::{Lang, messages::json_problem};
/// let e = serde_json::from_str::<serde_json::Value>("{").unwrap_err();
/// assert_eq!(json_problem(&e).get(Lang::Pt), "o texto termina no meio de um objeto (linha 1, coluna 1)");
/// ```
#[must_use]
pub fn json_problem(e: &serde_json::Error) -> Texts {
    let full = e.to_string();
    // serde_json appends " at line L column C"; say it ourselves.
    let what = full
        .rsplit_once(" at line ")
        .map_or(full.as_str(), |(w, _)| w);
    let (line, column) = (e.line(), e.column());
    let pt_what = json_pt(what);
    Texts {
        en: format!("{what} (line {line}, column {column})"),
        pt: format!("{pt_what} (linha {line}, coluna {column})"),
    }
}

fn json_pt(what: &str) -> String {
    let rest = |prefix: &str| what.strip_prefix(prefix).map(json_types);
    if let Some(r) = rest("missing field ") {
        return format!("falta o campo {r}");
    }
    if let Some(r) = rest("unknown field ") {
        return format!("campo desconhecido {r}");
    }
    if let Some(r) = rest("unknown variant ") {
        return format!("variante desconhecida {r}");
    }
    if let Some(r) = rest("duplicate field ") {
        return format!("campo repetido {r}");
    }
    if let Some(r) = rest("invalid type: ") {
        return format!("tipo inválido: {r}");
    }
    if let Some(r) = rest("invalid value: ") {
        return format!("valor inválido: {r}");
    }
    if let Some(r) = rest("invalid length ") {
        return format!("comprimento inválido: {r}");
    }
    if what.starts_with("data did not match any variant of untagged enum") {
        return "o valor não é de nenhuma das formas aceitas (um número, uma lista de números ou um texto)".into();
    }
    match what {
        "EOF while parsing a value" => "o texto termina no meio de um valor".into(),
        "EOF while parsing an object" => "o texto termina no meio de um objeto".into(),
        "EOF while parsing a list" => "o texto termina no meio de uma lista".into(),
        "EOF while parsing a string" => "o texto termina no meio de um texto entre aspas".into(),
        "expected value" => "esperado um valor".into(),
        "expected `,` or `}`" => "esperado `,` ou `}`".into(),
        "expected `,` or `]`" => "esperado `,` ou `]`".into(),
        "expected `:`" => "esperado `:`".into(),
        "expected ident" => "esperada uma palavra (true, false ou null)".into(),
        "trailing characters" => "há caracteres depois do fim do documento".into(),
        "trailing comma" => "vírgula sobrando".into(),
        "key must be a string" => "a chave deve ser um texto entre aspas".into(),
        "invalid number" => "número inválido".into(),
        "number out of range" => "número fora do intervalo".into(),
        "invalid escape" => "sequência de escape inválida".into(),
        "invalid unicode code point" => "ponto de código Unicode inválido".into(),
        "recursion limit exceeded" => "aninhamento profundo demais".into(),
        w if w.starts_with("control character") => {
            "caractere de controle dentro de um texto entre aspas".into()
        }
        w => format!("JSON malformado ({w})"),
    }
}

/// serde's names of the JSON kinds, in Portuguese.
fn json_types(s: &str) -> String {
    s.replace(", expected one of ", "; esperado um de ")
        .replace(", expected ", "; esperado ")
        .replace("a sequence", "uma lista")
        .replace("a string", "um texto")
        .replace("a map", "um objeto")
        .replace("a boolean", "um booleano")
        .replace("a number", "um número")
        .replace("floating point", "número")
        .replace("integer", "inteiro")
        .replace("string ", "texto ")
        .replace("map", "objeto")
        .replace("sequence", "lista")
        .replace("struct ", "objeto ")
        .replace("f64", "um número")
        .replace("usize", "um inteiro ≥ 0")
        .replace("u32", "um inteiro ≥ 0")
        .replace("an array of length", "uma lista de comprimento")
        .replace("unit value", "valor nulo")
        .replace("boolean", "booleano")
}

/// An operating-system error as a problem in both languages.
///
/// ```
/// use luz::report::{Lang, messages::io_problem};
/// let e = std::io::Error::from(std::io::ErrorKind::NotFound);
/// assert_eq!(io_problem(&e).get(Lang::Pt), "não existe");
/// ```
#[must_use]
pub fn io_problem(e: &std::io::Error) -> Texts {
    use std::io::ErrorKind as K;
    let (en, pt) = match e.kind() {
        K::NotFound => ("does not exist", "não existe"),
        K::PermissionDenied => ("permission denied", "permissão negada"),
        K::IsADirectory => ("is a directory", "é um diretório"),
        K::NotADirectory => (
            "a parent is not a directory",
            "um dos diretórios do caminho não é diretório",
        ),
        K::InvalidData => ("is not UTF-8 text", "não é texto UTF-8"),
        K::StorageFull => ("no space left on the device", "sem espaço no dispositivo"),
        K::ReadOnlyFilesystem => (
            "the file system is read-only",
            "o sistema de arquivos é somente leitura",
        ),
        K::AlreadyExists => ("already exists", "já existe"),
        K::BrokenPipe => ("the pipe was closed", "o pipe foi fechado"),
        _ => {
            let msg = e.to_string();
            return Texts {
                pt: format!("erro do sistema ({msg})"),
                en: msg,
            };
        }
    };
    Texts::by(|l| l.pick(en, pt).to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every `expected: "…"`, `what: "…"` and `in_range(…, "…")` phrase in the library's
    /// sources has its Portuguese in [`PHRASES`].
    #[test]
    fn every_phrase_is_translated() {
        let src = concat!(env!("CARGO_MANIFEST_DIR"), "/src");
        let mut missing = Vec::new();
        let mut stack = vec![std::path::PathBuf::from(src)];
        while let Some(dir) = stack.pop() {
            for entry in std::fs::read_dir(dir).unwrap() {
                let path = entry.unwrap().path();
                if path.is_dir() {
                    stack.push(path);
                    continue;
                }
                // The study's families name themselves with a `what` that is no error phrase.
                if path.extension().is_none_or(|e| e != "rs")
                    || path.ends_with("messages.rs")
                    || path.ends_with("study/mod.rs")
                {
                    continue;
                }
                let text = std::fs::read_to_string(&path).unwrap();
                for key in ["expected: \"", "what: \""] {
                    for piece in text.split(key).skip(1) {
                        let phrase = piece.split('"').next().unwrap();
                        if !PHRASES.iter().any(|(e, _)| *e == phrase) {
                            missing.push(format!("{}: {phrase}", path.display()));
                        }
                    }
                }
                for piece in text.split("in_range(").skip(1) {
                    let call = piece.split(')').next().unwrap();
                    if let Some(phrase) = call.rsplit('"').nth(1)
                        && call.matches('"').count() >= 4
                        && !PHRASES.iter().any(|(e, _)| *e == phrase)
                    {
                        missing.push(format!("{}: {phrase}", path.display()));
                    }
                }
            }
        }
        assert!(
            missing.is_empty(),
            "phrases with no Portuguese: {missing:#?}"
        );
    }

    #[test]
    fn portuguese_messages_use_the_decimal_comma() {
        let e = Error::Domain {
            name: "n",
            value: 1.5e-7,
            expected: "a finite number > 0",
        };
        assert_eq!(
            e.message(Lang::Pt),
            "n = 1,5 × 10⁻⁷ está fora do domínio: esperado um número finito > 0"
        );
        let nan = Error::Domain {
            name: "n",
            value: f64::NAN,
            expected: "a finite number > 0",
        };
        assert!(nan.message(Lang::En).starts_with("n = NaN is out of range"));
    }
}
