//! The command-line front end: argument types and output formatting. It calls the library and
//! formats what it returns; it computes nothing itself.

pub mod output;
pub mod quiz;
pub mod solver;
pub mod radiosity;
pub mod study;
pub mod trace;

use clap::ValueEnum;
use luz::report::messages::io_problem;
use luz::report::{Lang, Texts};
use std::path::Path;

/// Output formats shared by the commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Plain text for a terminal.
    Text,
    /// JSON on stdout, stable and documented in the book.
    Json,
}

/// A command's failure: a one-line message for stderr, in both languages (the process exits
/// with code 2).
#[derive(Debug)]
pub struct Failure(pub Texts);

impl Failure {
    /// A failure with its English and Portuguese messages.
    pub fn new(en: impl Into<String>, pt: impl Into<String>) -> Self {
        Failure(Texts {
            en: en.into(),
            pt: pt.into(),
        })
    }

    /// A failure whose message `write` gives in each language.
    pub fn by(write: impl Fn(Lang) -> String) -> Self {
        Failure(Texts::by(write))
    }

    /// A library error about the file at `path`.
    pub fn in_file(path: &Path, e: luz::Error) -> Self {
        Failure::by(|l| format!("{}: {}", path.display(), e.message(l)))
    }

    /// A file that cannot be read (`what`: "scene file", "arquivo da cena").
    pub fn unreadable(what: (&str, &str), path: &Path, e: &std::io::Error) -> Self {
        let why = io_problem(e);
        Failure::by(|l| {
            format!(
                "{} {} {}: {}",
                l.pick("cannot read", "não foi possível ler"),
                l.pick(what.0, what.1),
                path.display(),
                why.get(l)
            )
        })
    }

    /// The message in `lang`.
    pub fn message(&self, lang: Lang) -> &str {
        self.0.get(lang)
    }
}

/// `value` if it is finite and > 0, else a refusal naming `flag` and the value.
pub fn positive_flag(flag: &str, value: f64) -> Result<f64, Failure> {
    if value.is_finite() && value > 0.0 {
        return Ok(value);
    }
    let flag = flag.to_string();
    Err(Failure::by(move |l| {
        format!(
            "{flag} = {}: {}",
            l.num(value),
            l.pick(
                "expected a finite number > 0",
                "esperado um número finito > 0"
            )
        )
    }))
}

/// The largest scene, room or exercise file luz reads (JSON): 16 MiB, far above any real one.
pub const MAX_JSON_BYTES: u64 = 16 << 20;
/// The largest mesh (OBJ) file luz reads: 256 MiB (some millions of triangles).
pub const MAX_MESH_BYTES: u64 = 256 << 20;

/// Reads a text input of at most `limit` bytes: a larger one — or an endless one such as
/// /dev/zero — is refused after `limit` + 1 bytes, never read whole. Errors name the file and
/// the limit; a file that is not UTF-8 is refused too.
pub fn read_input(what: (&str, &str), path: &Path, limit: u64) -> Result<String, Failure> {
    use std::io::Read;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
        .map_err(|e| Failure::unreadable(what, path, &e))?;
    let (en, pt) = (what.0.to_string(), what.1.to_string());
    let shown = path.display().to_string();
    if bytes.len() as u64 > limit {
        let mib = limit >> 20;
        return Err(Failure::by(move |l| match l {
            Lang::En => format!("{en} {shown}: larger than {mib} MiB, the limit for it"),
            Lang::Pt => format!("{pt} {shown}: maior que {mib} MiB, o limite para ele"),
        }));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        Failure::by(move |l| match l {
            Lang::En => format!("{en} {shown}: not UTF-8 text (byte {at})"),
            Lang::Pt => format!("{pt} {shown}: não é texto UTF-8 (byte {at})"),
        })
    })
}

impl From<luz::Error> for Failure {
    fn from(e: luz::Error) -> Self {
        Failure::by(|l| e.message(l))
    }
}

impl From<serde_json::Error> for Failure {
    fn from(e: serde_json::Error) -> Self {
        Failure::new(
            format!("could not write JSON: {e}"),
            format!("não foi possível escrever o JSON: {e}"),
        )
    }
}

/// The image formats `-o` writes, chosen by the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// `.png`.
    Png,
    /// `.ppm` (binary P6).
    Ppm,
}

impl ImageFormat {
    /// The format `path` names by its extension (`.png` or `.ppm`, any case), PNG for `-`
    /// (stdout); any other extension, or none, is refused, naming it.
    pub fn of(path: &Path) -> Result<Self, Failure> {
        if path.as_os_str() == "-" {
            return Ok(ImageFormat::Png); // stdout
        }
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        match ext.to_ascii_lowercase().as_str() {
            "png" => Ok(ImageFormat::Png),
            "ppm" => Ok(ImageFormat::Ppm),
            _ => Err(Failure::by(|l| {
                let shown = if ext.is_empty() {
                    l.pick("no extension", "sem extensão").to_string()
                } else {
                    format!(".{ext}")
                };
                format!(
                    "-o {}: {shown}; {}",
                    path.display(),
                    l.pick(
                        "luz writes .png or .ppm images",
                        "o luz grava imagens .png ou .ppm"
                    )
                )
            })),
        }
    }

    /// `image` encoded in this format at `exposure`.
    pub fn encode(self, image: &luz::image::Image, exposure: f64) -> Result<Vec<u8>, Failure> {
        Ok(match self {
            ImageFormat::Png => image.encode_png(exposure)?,
            ImageFormat::Ppm => image.encode_ppm(exposure),
        })
    }

    /// 8-bit RGB pixels written to `out` in this format, atomically. A PPM is its header and
    /// then the pixels as they are, so they are not copied into a new buffer first.
    pub fn write_rgb8(
        self,
        out: &OutputFile,
        width: usize,
        height: usize,
        rgb: &[u8],
    ) -> Result<(), Failure> {
        match self {
            ImageFormat::Png => {
                write_atomically(out, &luz::image::encode_png_rgb8(width, height, rgb)?)
            }
            ImageFormat::Ppm => {
                let header = luz::image::ppm_header(width, height);
                write_parts_atomically(out, &[header.as_bytes(), rgb])
            }
        }
    }
}

pub use output::{OutputFile, write_atomically, write_parts_atomically};

/// The language for messages before the arguments are parsed: `--lang X` (or `--lang=X`)
/// among them, else the locale variables.
pub fn error_language(args: &[std::ffi::OsString]) -> Lang {
    let mut it = args.iter().filter_map(|a| a.to_str());
    while let Some(a) = it.next() {
        let value = match a.strip_prefix("--lang=") {
            Some(v) => Some(v),
            None if a == "--lang" => it.next(),
            None => None,
        };
        match value {
            Some("pt") => return Lang::Pt,
            Some("en") => return Lang::En,
            _ => {}
        }
    }
    solver::language(None)
}

/// A usage error from clap in `lang`: clap's own message in English; in Portuguese, the same
/// facts (the argument, the value, the accepted values, the suggestion) in Portuguese.
pub fn usage_message(e: &clap::Error, lang: Lang) -> String {
    use clap::error::{ContextKind as C, ContextValue as V, ErrorKind as K};
    if lang == Lang::En {
        let rendered = e.render().to_string();
        if e.kind() == K::DisplayHelpOnMissingArgumentOrSubcommand {
            return rendered; // `luz` alone: the help
        }
        // clap's message on two lines: the error, with the arguments it lists and its tip,
        // then where to look; the usage block is left out.
        let mut first = String::new();
        for line in rendered.lines() {
            let l = line.trim();
            if l.is_empty() || l.starts_with("Usage:") || l.starts_with("For more information") {
                continue;
            }
            if first.is_empty() {
                first = l.to_string();
            } else if l.starts_with("tip:") {
                first += &format!("; {l}");
            } else {
                first += &format!(" {l}");
            }
        }
        return format!("{first}\nFor more information, try '--help'.\n");
    }
    let get = |k: C| -> String {
        match e.get(k) {
            Some(V::String(s)) => s.clone(),
            Some(V::Strings(v)) => v.join(", "),
            Some(V::StyledStr(s)) => s.to_string(),
            Some(V::StyledStrs(v)) => v
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            Some(V::Number(n)) => n.to_string(),
            _ => String::new(),
        }
    };
    let arg = get(C::InvalidArg);
    let value = get(C::InvalidValue);
    let valid = get(C::ValidValue);
    let suggested = {
        let s = get(C::SuggestedArg);
        if s.is_empty() {
            get(C::SuggestedSubcommand)
        } else {
            s
        }
    };
    let mut out = match e.kind() {
        K::InvalidValue => format!("valor inválido {value:?} para {arg}"),
        K::ValueValidation => {
            let why = std::error::Error::source(e)
                .map(|s| s.to_string())
                .unwrap_or_default();
            let why = if why.contains("is not in") {
                format!(
                    " (fora do intervalo aceito: {})",
                    why.rsplit("is not in ").next().unwrap_or("")
                )
            } else if why.is_empty() {
                String::new()
            } else {
                " (não é um número válido)".into()
            };
            format!("valor inválido {value:?} para {arg}{why}")
        }
        K::UnknownArgument => format!("argumento inesperado {arg:?}"),
        K::InvalidSubcommand => format!("comando desconhecido {:?}", get(C::InvalidSubcommand)),
        K::MissingRequiredArgument => format!("faltam argumentos obrigatórios: {arg}"),
        K::MissingSubcommand | K::DisplayHelpOnMissingArgumentOrSubcommand => {
            "falta o comando (list, solve, key, quiz, check, calc, trace, radiosity, study, completions)".into()
        }
        K::ArgumentConflict => {
            let other = get(C::PriorArg);
            format!("o argumento {arg} não pode ser usado com {other}")
        }
        K::TooManyValues => format!("valor a mais {value:?} para {arg}"),
        K::TooFewValues | K::WrongNumberOfValues => format!("número errado de valores para {arg}"),
        K::NoEquals => format!("{arg} precisa de um valor com '='"),
        K::InvalidUtf8 => "um argumento não é texto UTF-8".into(),
        _ => "argumentos inválidos".into(),
    };
    if !valid.is_empty() {
        out += &format!("; valores possíveis: {valid}");
    }
    if !suggested.is_empty() {
        out += &format!("; talvez {suggested}?");
    }
    format!("erro: {out}\nPara mais informações, tente '--help'.\n")
}
