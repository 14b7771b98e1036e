//! Scenario text: JSON and TOML parsing whose errors carry the field path, line and column;
//! writing that parses back to an equal file; and a reader for `[x, y]` pairs.

use super::{
    AGENT_FIELDS, AgentSpec, DensityComponent, DensitySpec, GaussianMixtureSpec, Problem,
    ScenarioError, ScenarioFile,
};
use serde::de::{self, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The serde path as the problem's field; the root (`.`) is the scenario itself.
fn field_of(path: &serde_path_to_error::Path) -> String {
    let p = path.to_string();
    if p == "." { "scenario".into() } else { p }
}

/// Line and column (1-based) of byte `offset` in `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

impl ScenarioFile {
    /// Parses JSON. Errors name the field path and the line and column.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        let mut de = serde_json::Deserializer::from_str(text);
        let file: ScenarioFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let field = field_of(e.path());
            Problem::new(field, format!("{} (JSON)", e.into_inner()))
        })?;
        de.end()
            .map_err(|e| Problem::new("scenario", format!("{e} (JSON)")))?;
        Ok(file)
    }

    /// Parses TOML. Errors name the field path and the line and column.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        let de = toml::Deserializer::new(text);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let field = field_of(e.path());
            let inner = e.into_inner();
            let message = inner.message().trim_end().replace('\n', "; ");
            let at = match inner.span() {
                Some(span) => {
                    let (line, column) = line_column(text, span.start);
                    format!(" at line {line} column {column}")
                }
                None => String::new(),
            };
            Problem::new(field, format!("{message}{at} (TOML)")).into()
        })
    }

    /// Pretty JSON with a final newline; parsing it gives back an equal file. Fails if a number is
    /// not finite, since JSON cannot spell it.
    pub fn to_json(&self) -> Result<String, ScenarioError> {
        self.require_finite()?;
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| Problem::new("scenario", format!("cannot write JSON: {e}")))?;
        Ok(text + "\n")
    }

    /// TOML; parsing it gives back an equal file.
    pub fn to_toml(&self) -> Result<String, ScenarioError> {
        toml::to_string(self)
            .map_err(|e| Problem::new("scenario", format!("cannot write TOML: {e}")).into())
    }

    /// Refuses non-finite numbers: serde_json would write them as `null`, which does not load.
    fn require_finite(&self) -> Result<(), ScenarioError> {
        let problems = self.non_finite();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(ScenarioError { problems })
        }
    }
}

/// Exactly two numbers `[x, y]`. Serde's own `[f64; 2]` lets the TOML reader drop extra elements.
struct Pair([f64; 2]);

impl<'de> Deserialize<'de> for Pair {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(PairVisitor)
    }
}

struct PairVisitor;

impl<'de> Visitor<'de> for PairVisitor {
    type Value = Pair;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a pair of numbers [x, y]")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Pair, A::Error> {
        let x = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let y = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        let mut len = 2;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            len += 1;
        }
        if len > 2 {
            return Err(de::Error::invalid_length(len, &self));
        }
        Ok(Pair([x, y]))
    }
}

pub(super) fn pair<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    Pair::deserialize(d).map(|p| p.0)
}

pub(super) fn pairs<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[f64; 2]>, D::Error> {
    Vec::<Pair>::deserialize(d).map(|v| v.into_iter().map(|p| p.0).collect())
}

/// The kinds of [`DensitySpec`], as files spell them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub(super) enum DensityKind {
    Uniform,
    GaussianMixture,
}

/// Every field any density kind has, read directly (an internally tagged enum would buffer the
/// fields and lose the path of an error inside them); [`DensitySpec`] is made from it and
/// refuses the fields its kind does not have.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DensityFields {
    kind: DensityKind,
    #[serde(default)]
    base: Option<f64>,
    #[serde(default)]
    components: Option<Vec<DensityComponent>>,
}

impl TryFrom<DensityFields> for DensitySpec {
    type Error = String;

    fn try_from(d: DensityFields) -> Result<Self, String> {
        let unused =
            |field: &str, kind: &str| format!("`{field}` is not a field of kind \"{kind}\"");
        match d.kind {
            DensityKind::Uniform => match (d.base, d.components) {
                (Some(_), _) => Err(unused("base", "uniform")),
                (_, Some(_)) => Err(unused("components", "uniform")),
                (None, None) => Ok(DensitySpec::Uniform),
            },
            DensityKind::GaussianMixture => Ok(DensitySpec::GaussianMixture(GaussianMixtureSpec {
                base: d.base,
                components: d.components.unwrap_or_default(),
            })),
        }
    }
}

/// An agent is written as its twelve numbers, flat, in the order of [`AGENT_FIELDS`].
impl Serialize for AgentSpec {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut out = serializer.serialize_struct("AgentSpec", AGENT_FIELDS.len())?;
        for (name, v) in AGENT_FIELDS.iter().zip(self.values()) {
            out.serialize_field(name, &v)?;
        }
        out.end()
    }
}

/// The index in [`AGENT_FIELDS`] of a key; an unknown key is an error while reading the key, so
/// its path names it (`agents[1].zmax`).
struct AgentField(usize);

impl<'de> Deserialize<'de> for AgentField {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Name;
        impl Visitor<'_> for Name {
            type Value = AgentField;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("field identifier")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<AgentField, E> {
                match AGENT_FIELDS.iter().position(|f| *f == v) {
                    Some(k) => Ok(AgentField(k)),
                    None => Err(E::unknown_field(v, &AGENT_FIELDS)),
                }
            }
        }
        deserializer.deserialize_identifier(Name)
    }
}

/// Every one of the twelve numbers exactly once, no other field.
impl<'de> Deserialize<'de> for AgentSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Fields;
        impl<'de> Visitor<'de> for Fields {
            type Value = AgentSpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("struct AgentSpec")
            }
            fn visit_map<M: MapAccess<'de>>(self, mut map: M) -> Result<AgentSpec, M::Error> {
                let mut values = [None; 12];
                while let Some(AgentField(k)) = map.next_key()? {
                    if values[k].is_some() {
                        return Err(de::Error::duplicate_field(AGENT_FIELDS[k]));
                    }
                    values[k] = Some(map.next_value::<f64>()?);
                }
                let mut out = [0.0; 12];
                for (k, v) in values.into_iter().enumerate() {
                    out[k] = v.ok_or_else(|| de::Error::missing_field(AGENT_FIELDS[k]))?;
                }
                Ok(AgentSpec::from_values(out))
            }
        }
        deserializer.deserialize_struct("AgentSpec", &AGENT_FIELDS, Fields)
    }
}
