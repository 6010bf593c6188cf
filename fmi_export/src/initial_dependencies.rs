//! The check that a model's declared initial dependencies are its true ones.
//!
//! `InitialUnknowns` tell a host which knowns (inputs and exact parameters) each value a
//! model computes at initialization is computed from; OMSimulator, for one, builds its
//! initialization order from them. A list that is too short makes a host read an output
//! before setting what it depends on; one that is too long makes it see algebraic loops that
//! are not there. So each FMU's tests run [`check`]: from a few base configurations, every
//! known is perturbed alone, the model is initialized, and each initial unknown that changes
//! must list that known; and every listed known must change its unknown from at least one
//! base (so the lists hold nothing that the model does not read).

use std::collections::{BTreeMap, BTreeSet};

use model_description::{ModelDescription, Start, VarType, Variable};

use crate::{FmuModel, Log, Severity, Values};

/// Drops every message: the check looks at values only.
struct Silent;

impl Log for Silent {
    fn log(&mut self, _: Severity, _: &str) {}
}

/// For each initial unknown, the knowns whose perturbation changed it.
pub type Observed = BTreeMap<&'static str, BTreeSet<&'static str>>;

/// The value of `v` in `values`, as bits, so that "unchanged" means bit for bit.
fn bits(values: &Values, v: &Variable) -> u64 {
    let i = v.vr as usize;
    match v.ty {
        VarType::Real => values.reals[i].to_bits(),
        VarType::Integer => values.integers[i] as u64,
        VarType::Boolean => values.booleans[i] as u64,
    }
}

/// The initial unknowns after initializing a fresh model at `values`, or the model's reason
/// to refuse the configuration.
fn initialized<M: FmuModel>(values: &Values) -> Result<Vec<u64>, String> {
    let md = M::description();
    let mut values = values.clone();
    M::new()
        .initialize(&mut values, 0.0, &mut Silent)
        .map_err(|e| e.0)?;
    Ok(md
        .variables
        .iter()
        .filter(|v| v.is_initial_unknown())
        .map(|v| bits(&values, v))
        .collect())
}

/// Candidate perturbations of `v` from its value in `values`, within its declared bounds:
/// a Real moves by 10 % (at least 0.01) up, else down; an Integer by one; a Boolean flips.
fn perturbed(values: &Values, v: &Variable) -> Vec<Values> {
    let i = v.vr as usize;
    let mut out = Vec::new();
    match v.ty {
        VarType::Real => {
            let x = values.reals[i];
            let step = (x.abs() * 0.1).max(0.01);
            let (lo, hi) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            for y in [x + step, x - step] {
                if lo <= y && y <= hi {
                    let mut p = values.clone();
                    p.reals[i] = y;
                    out.push(p);
                }
            }
        }
        VarType::Integer => {
            for d in [1, -1] {
                let mut p = values.clone();
                p.integers[i] = values.integers[i].wrapping_add(d);
                out.push(p);
            }
        }
        VarType::Boolean => {
            let mut p = values.clone();
            p.booleans[i] = !values.booleans[i];
            out.push(p);
        }
    }
    out
}

/// What perturbing each known from `base` changes (every perturbation the model accepts, so
/// a threshold just below or above the base value is crossed). Panics if the model refuses
/// `base` itself.
pub fn observe<M: FmuModel>(base: &Values) -> Observed {
    let md = M::description();
    let unknowns: Vec<&Variable> = md
        .variables
        .iter()
        .filter(|v| v.is_initial_unknown())
        .collect();
    let reference = initialized::<M>(base)
        .unwrap_or_else(|e| panic!("the model refuses the base configuration: {e}"));
    let mut observed: Observed = unknowns.iter().map(|u| (u.name, BTreeSet::new())).collect();
    for known in md.variables.iter().filter(|v| v.is_initial_known()) {
        for after in perturbed(base, known)
            .iter()
            .filter_map(|p| initialized::<M>(p).ok())
        {
            for ((u, a), b) in unknowns.iter().zip(&after).zip(&reference) {
                if a != b {
                    observed.get_mut(u.name).unwrap().insert(known.name);
                }
            }
        }
    }
    observed
}

/// The model's start values with `setup` applied: a base configuration for [`check`].
pub fn base<M: FmuModel>(setup: impl FnOnce(&ModelDescription, &mut Values)) -> Values {
    let md = M::description();
    let mut values = Values::from_start_values(md);
    setup(md, &mut values);
    values
}

/// Sets the variable `name` of `md` in `values` (a test helper for [`base`]).
pub fn set(md: &ModelDescription, values: &mut Values, name: &str, value: Start) {
    let v = md
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    let i = v.vr as usize;
    match value {
        Start::Real(x) => values.reals[i] = x,
        Start::Integer(n) => values.integers[i] = n,
        Start::Boolean(b) => values.booleans[i] = b,
        Start::None => panic!("no value for {name}"),
    }
}

/// Every problem with the declared initial dependencies of `M`, observed from `bases`: an
/// initial unknown that declares none, a known that changes an unknown which does not list
/// it, and a listed known that changes its unknown from no base.
pub fn check<M: FmuModel>(bases: &[Values]) -> Result<(), Vec<String>> {
    let md = M::description();
    let mut seen: Observed = BTreeMap::new();
    for b in bases {
        for (u, ks) in observe::<M>(b) {
            seen.entry(u).or_default().extend(ks);
        }
    }
    let mut problems = Vec::new();
    for u in md.variables.iter().filter(|v| v.is_initial_unknown()) {
        let Some(declared) = u.initial_dependencies() else {
            problems.push(format!("{}: declares no initial dependencies", u.name));
            continue;
        };
        let declared: BTreeSet<&str> = declared.collect();
        let observed = &seen[u.name];
        for k in observed.difference(&declared) {
            problems.push(format!(
                "{}: changes with {k}, which it does not list",
                u.name
            ));
        }
        for k in declared.difference(observed) {
            problems.push(format!(
                "{}: lists {k}, which changes it from no base configuration",
                u.name
            ));
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}
