//! The command line's arguments, for every command: one positional file (or
//! `-` for stdin) and `--flag [VALUE]` pairs ([`Args`]), many positional files
//! with `--out DIR` ([`MultiArgs`]), and the readings of a flag's value as a
//! number, a whole number or a shard `I/N`. Every error is a `usage` error
//! naming the flag. Not here: what a command does with them.

use footbridge_crowd::error::{Error, Range};
use std::io::Read;

/// Command-line arguments after the command: one positional file and flags.
pub struct Args {
    file: Option<String>,
    flags: Vec<(String, Option<String>)>,
}

impl Args {
    /// Splits `raw` into the file and `--flag [value]` pairs; `valued` lists
    /// the flags that take a value, `switches` those that take none.
    pub fn parse(raw: &[String], valued: &[&str], switches: &[&str]) -> Result<Self, Error> {
        let mut file = None;
        let mut flags = Vec::new();
        let mut iter = raw.iter();
        while let Some(arg) = iter.next() {
            if arg.starts_with("--") {
                if valued.contains(&arg.as_str()) {
                    flags.push((arg.clone(), Some(next_value(arg, &mut iter)?)));
                } else if switches.contains(&arg.as_str()) {
                    flags.push((arg.clone(), None));
                } else {
                    return Err(unknown_option(arg));
                }
            } else if file.is_none() {
                file = Some(arg.clone());
            } else {
                return Err(Error::usage(
                    arg.as_str(),
                    "unexpected argument: give one input file",
                ));
            }
        }
        Ok(Args { file, flags })
    }

    /// Whether the switch `name` was given.
    pub fn has(&self, name: &str) -> bool {
        self.flags.iter().any(|(n, _)| n == name)
    }

    /// The value of flag `name` (the last one given), if any.
    pub fn value(&self, name: &str) -> Option<&str> {
        self.flags
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .and_then(|(_, v)| v.as_deref())
    }

    /// The value of flag `name`, or a usage error saying `what` to give.
    pub fn required(&self, name: &str, what: &str) -> Result<&str, Error> {
        self.value(name).ok_or_else(|| Error::usage(name, what))
    }

    /// The value of flag `name` as a number (`default` when absent).
    pub fn number(&self, name: &str, default: f64) -> Result<f64, Error> {
        self.value(name)
            .map_or(Ok(default), |text| number(name, text))
    }

    /// A whole-number flag `name` in [lo, hi] (`default` when absent), or an error naming it.
    pub fn whole(&self, name: &str, default: f64, lo: f64, hi: f64) -> Result<u64, Error> {
        let v = self.number(name, default)?;
        Range::closed(lo, hi, "")
            .check_whole(name, Some(v))
            .map_err(as_usage)
    }

    /// The shard `I/N` of flag `name` (0 ≤ I < N), or None when absent.
    pub fn shard(&self, name: &str) -> Result<Option<(usize, usize)>, Error> {
        let Some(text) = self.value(name) else {
            return Ok(None);
        };
        let bad = || Error::usage(name, format!("'{text}' is not I/N with 0 ≤ I < N"));
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (i, n): (usize, usize) = (i.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?);
        if n == 0 || i >= n {
            return Err(bad());
        }
        Ok(Some((i, n)))
    }

    /// The text of the input file, or of stdin for `-`.
    pub fn input_text(&self) -> Result<String, Error> {
        let path = self
            .file
            .as_deref()
            .ok_or_else(|| Error::usage("FILE", "give the input JSON file, or - for stdin"))?;
        if path == "-" {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| Error::io("FILE", format!("cannot read stdin: {e}")))?;
            Ok(text)
        } else {
            std::fs::read_to_string(path)
                .map_err(|e| Error::io("FILE", format!("cannot read {path}: {e}")))
        }
    }
}

/// `--out DIR FILE...`: the output folder and many positional files.
pub struct MultiArgs {
    pub out: String,
    pub files: Vec<String>,
}

impl MultiArgs {
    /// Splits `raw` into `--out DIR` and one or more files.
    pub fn parse(raw: &[String]) -> Result<Self, Error> {
        let (mut out, mut files) = (None, Vec::new());
        let mut iter = raw.iter();
        while let Some(arg) = iter.next() {
            if arg == "--out" {
                out = Some(next_value(arg, &mut iter)?);
            } else if arg.starts_with("--") {
                return Err(unknown_option(arg));
            } else {
                files.push(arg.clone());
            }
        }
        let out = out.ok_or_else(|| Error::usage("--out", "give the output directory"))?;
        if files.is_empty() {
            return Err(Error::usage("FILE", "give one or more shard files"));
        }
        Ok(MultiArgs { out, files })
    }
}

/// `text`, the value of flag `name`, as a number.
pub fn number(name: &str, text: &str) -> Result<f64, Error> {
    text.parse::<f64>()
        .map_err(|_| Error::usage(name, format!("'{text}' is not a number")))
}

/// An error of the core about an option's value, as a usage error naming the option.
pub fn as_usage(error: Error) -> Error {
    Error::usage(error.field, error.message)
}

/// The cores of this machine: the default number of threads.
pub fn cores() -> f64 {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1) as f64
}

/// The value after flag `flag`, or a usage error.
fn next_value<'a>(
    flag: &str,
    iter: &mut impl Iterator<Item = &'a String>,
) -> Result<String, Error> {
    iter.next()
        .cloned()
        .ok_or_else(|| Error::usage(flag, "needs a value"))
}

fn unknown_option(arg: &str) -> Error {
    Error::usage(arg, "unknown option (see footbridge --help)")
}
