//! Input generators for the readers' property tests and the long fuzz run (feature `fuzz`).
//!
//! A reader (request flags, parameter file, joint state, design file, URL fragment) must refuse
//! what it cannot use with a short message and never panic, hang or let a non-finite number into
//! its output. These strategies produce what a black-box fuzzer throws at it: numbers at and past
//! every boundary (±0, subnormals, 1e±308, ±∞, NaN, integers past 2⁶³), JSON of every type in
//! every place, valid documents with a few fields replaced, removed or added, and the same
//! documents cut short or with a character changed.

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use serde_json::{Map, Value};

/// Numbers a reader meets: special values, values near the usual boundaries (0, ±1, ±π, ±180,
/// ±10, 1e-4 … 1e-1), plausible engine values (|x| ≤ 2), and any bit pattern.
pub fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => prop::sample::select(vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-308,
            -1e-308,
            5e-324,
            1e308,
            -1e308,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            std::f64::consts::PI,
            -std::f64::consts::PI,
            180.0,
            -180.0,
            180.000_001,
            10.0,
            10.000_001,
            1e-4,
            9.9e-5,
            0.05,
            0.1,
            9_223_372_036_854_775_808.0,
            4_294_967_296.0,
            1e6,
            1e9,
        ]),
        4 => -2.0..2.0f64,
        2 => -1000.0..1000.0f64,
        1 => any::<f64>(),
    ]
}

/// Any JSON value, nested at most `depth` levels (numbers from [`number`], non-finite ones
/// becoming null as JSON has none; integers past 2⁶³; short and long strings).
pub fn json_value(depth: u32) -> BoxedStrategy<Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        number().prop_map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)),
        prop::sample::select(vec![
            u64::MAX,
            9_223_372_036_854_775_808,
            4_294_967_296,
            1_000_000,
            21,
            3,
            0
        ])
        .prop_map(|n| Value::Number(n.into())),
        any::<i64>().prop_map(|n| Value::Number(n.into())),
        "[a-zA-Z_]{0,12}".prop_map(Value::String),
        prop::sample::select(vec!["left", "right", "preview", "lqr", "v5", "v6", ""])
            .prop_map(|s| Value::String(s.to_owned())),
        (1usize..200_000).prop_map(|n| Value::String("x".repeat(n))),
    ];
    leaf.prop_recursive(depth, 32, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..30).prop_map(Value::Array),
            prop::collection::btree_map("[a-zA-Z_]{1,10}", inner, 0..6)
                .prop_map(|m| Value::Object(m.into_iter().collect::<Map<_, _>>())),
        ]
    })
    .boxed()
}

/// Every path to a value inside `v` (object keys and array indices), `v` itself first.
#[must_use]
pub fn paths(v: &Value) -> Vec<Vec<PathStep>> {
    fn walk(v: &Value, at: &mut Vec<PathStep>, out: &mut Vec<Vec<PathStep>>) {
        out.push(at.clone());
        match v {
            Value::Object(map) => {
                for (k, x) in map {
                    at.push(PathStep::Key(k.clone()));
                    walk(x, at, out);
                    at.pop();
                }
            }
            Value::Array(items) => {
                for (i, x) in items.iter().enumerate() {
                    at.push(PathStep::Index(i));
                    walk(x, at, out);
                    at.pop();
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(v, &mut Vec::new(), &mut out);
    out
}

/// One step of a path into a JSON document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathStep {
    /// An object key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// One change to a JSON document.
#[derive(Clone, Debug)]
pub enum Mutation {
    /// Replace the value at path number `path` (modulo the number of paths) by `value`.
    Replace {
        /// Which path.
        path: usize,
        /// The new value.
        value: Value,
    },
    /// Remove the value at path number `path` from its object or array.
    Remove {
        /// Which path.
        path: usize,
    },
    /// Add `key` with `value` to the object at path number `path` (if it is one).
    Add {
        /// Which path.
        path: usize,
        /// The key.
        key: String,
        /// Its value.
        value: Value,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        6 => (any::<usize>(), json_value(2)).prop_map(|(path, value)| Mutation::Replace { path, value }),
        1 => any::<usize>().prop_map(|path| Mutation::Remove { path }),
        1 => (any::<usize>(), "[a-z_]{1,12}", json_value(1))
            .prop_map(|(path, key, value)| Mutation::Add { path, key, value }),
    ]
}

fn slot<'a>(v: &'a mut Value, path: &[PathStep]) -> Option<&'a mut Value> {
    let mut v = v;
    for step in path {
        v = match (step, v) {
            (PathStep::Key(k), Value::Object(map)) => map.get_mut(k)?,
            (PathStep::Index(i), Value::Array(items)) => items.get_mut(*i)?,
            _ => return None,
        };
    }
    Some(v)
}

/// `base` with `mutations` applied (each at a path chosen modulo the paths there are then).
#[must_use]
pub fn apply(base: &Value, mutations: &[Mutation]) -> Value {
    let mut v = base.clone();
    for m in mutations {
        let all = paths(&v);
        let pick = |i: usize| all[i % all.len()].clone();
        match m {
            Mutation::Replace { path, value } => {
                if let Some(s) = slot(&mut v, &pick(*path)) {
                    *s = value.clone();
                }
            }
            Mutation::Remove { path } => {
                let mut p = pick(*path);
                if let Some(last) = p.pop()
                    && let Some(parent) = slot(&mut v, &p)
                {
                    match (parent, last) {
                        (Value::Object(map), PathStep::Key(k)) => {
                            map.remove(&k);
                        }
                        (Value::Array(items), PathStep::Index(i)) if i < items.len() => {
                            items.remove(i);
                        }
                        _ => {}
                    }
                }
            }
            Mutation::Add { path, key, value } => {
                if let Some(Value::Object(map)) = slot(&mut v, &pick(*path)) {
                    map.insert(key.clone(), value.clone());
                }
            }
        }
    }
    v
}

/// How the text of a mutated document is damaged: not at all, cut at a position, or one byte
/// replaced (positions modulo the length).
#[derive(Clone, Copy, Debug)]
pub enum Damage {
    /// The text as serialised.
    None,
    /// Cut after this many bytes.
    Truncate(usize),
    /// This byte replaced by that one.
    Replace(usize, u8),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        8 => Just(Damage::None),
        1 => any::<usize>().prop_map(Damage::Truncate),
        1 => (any::<usize>(), prop::sample::select(b"{}[],:\"0-e.x\\ ".to_vec()))
            .prop_map(|(i, b)| Damage::Replace(i, b)),
    ]
}

/// `text` damaged by `damage`, kept valid UTF-8.
#[must_use]
pub fn damaged(text: &str, damage: Damage) -> String {
    let mut bytes = text.as_bytes().to_vec();
    match damage {
        Damage::Truncate(n) if !bytes.is_empty() => bytes.truncate(n % bytes.len()),
        Damage::Replace(i, b) if !bytes.is_empty() => {
            let i = i % bytes.len();
            bytes[i] = b;
        }
        Damage::None | Damage::Truncate(_) | Damage::Replace(..) => {}
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Documents derived from `base`: up to `max_mutations` changes, then possibly damaged text.
pub fn mutated_text(base: Value, max_mutations: usize) -> impl Strategy<Value = String> {
    (
        prop::collection::vec(mutation(), 0..=max_mutations),
        damage(),
    )
        .prop_map(move |(m, d)| damaged(&apply(&base, &m).to_string(), d))
}

/// Every path in `v` at which a JSON null sits, in `kick schema`'s notation (`a.b[].c`).
#[must_use]
pub fn null_paths(v: &Value) -> Vec<String> {
    fn walk(v: &Value, at: &str, out: &mut Vec<String>) {
        match v {
            Value::Null => out.push(at.to_owned()),
            Value::Array(items) => items.iter().for_each(|x| walk(x, &format!("{at}[]"), out)),
            Value::Object(map) => {
                for (k, x) in map {
                    let path = if at.is_empty() {
                        k.clone()
                    } else {
                        format!("{at}.{k}")
                    };
                    walk(x, &path, out);
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(v, "", &mut out);
    out
}

/// Tallies of one reader's fuzz run.
#[derive(Debug, Default)]
pub struct Tally {
    /// Cases run.
    pub cases: u64,
    /// Inputs the reader accepted.
    pub accepted: u64,
    /// Inputs it refused.
    pub refused: u64,
    /// Accepted inputs also run further (through the engine, planned, …: the reader says).
    pub deep: u64,
    /// The longest refusal, characters.
    pub longest_message: usize,
    /// The slowest case.
    pub slowest: std::time::Duration,
}

impl Tally {
    /// Counts a refusal and checks its message: not empty, at most 300 characters.
    ///
    /// # Errors
    /// The message is empty or too long.
    pub fn refused(&mut self, message: &str) -> Result<(), TestCaseError> {
        self.refused += 1;
        let n = message.chars().count();
        self.longest_message = self.longest_message.max(n);
        prop_assert!(n <= 300, "{n} characters: {message}");
        prop_assert!(!message.is_empty());
        Ok(())
    }
}

/// The slowest a single case may be; anything longer counts as a hang.
pub const SLOWEST_CASE: std::time::Duration = std::time::Duration::from_secs(5);

/// Runs one reader's property test: `KICK_FUZZ_CASES` cases (300 by default) drawn from
/// `strategy` with the fixed seed `KICK_FUZZ_SEED` (1 by default, so a run's tallies
/// reproduce), each checked by `case` and timed against [`SLOWEST_CASE`]; prints the tallies
/// (`deep` names what [`Tally::deep`] counts) and panics with the smallest failing input.
///
/// # Panics
/// When a case fails, which is what a test is for.
#[allow(clippy::panic)]
pub fn run_reader<S: Strategy>(
    reader: &str,
    deep: &str,
    strategy: &S,
    case: impl Fn(S::Value, &mut Tally) -> Result<(), TestCaseError>,
) where
    S::Value: std::fmt::Debug,
{
    use proptest::test_runner::{Config, RngSeed, TestRunner};
    let var = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse::<u64>().ok())
            .unwrap_or(default)
    };
    let mut runner = TestRunner::new(Config {
        cases: u32::try_from(var("KICK_FUZZ_CASES", 300)).unwrap_or(u32::MAX),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(var("KICK_FUZZ_SEED", 1)),
        ..Config::default()
    });
    let tally = std::cell::RefCell::new(Tally::default());
    let result = runner.run(strategy, |input| {
        let started = std::time::Instant::now();
        let mut t = tally.borrow_mut();
        t.cases += 1;
        case(input, &mut t)?;
        let took = started.elapsed();
        t.slowest = t.slowest.max(took);
        prop_assert!(took < SLOWEST_CASE, "a case took {took:?}");
        Ok(())
    });
    let t = tally.borrow();
    eprintln!(
        "fuzz {reader}: {} cases, {} accepted ({} {deep}), {} refused; 0 panics, 0 non-finite \
         outputs; longest message {} characters, slowest case {:.1} ms",
        t.cases,
        t.accepted,
        t.deep,
        t.refused,
        t.longest_message,
        t.slowest.as_secs_f64() * 1e3
    );
    if let Err(e) = result {
        panic!("{reader}: {e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutations_change_the_document_where_asked() {
        let base = serde_json::json!({"a": {"b": 1, "c": [1, 2]}});
        let all = paths(&base);
        assert_eq!(all.len(), 6);
        let b = all
            .iter()
            .position(|p| p == &[PathStep::Key("a".into()), PathStep::Key("b".into())])
            .unwrap_or(0);
        let v = apply(
            &base,
            &[Mutation::Replace {
                path: b,
                value: Value::Null,
            }],
        );
        assert_eq!(null_paths(&v), vec!["a.b".to_owned()]);
        let v = apply(&base, &[Mutation::Remove { path: b }]);
        assert!(v["a"].get("b").is_none());
        assert_eq!(damaged("{}", Damage::Truncate(1)), "{");
    }
}
