//! Direct value-reference lookup and the per-variable rules the layer enforces.
//!
//! The declaration keeps each base type's value references dense (0..n), so one `Vec` per
//! type indexed by vr gives O(1) lookup without scanning the variable table on every call.
//! Everything a Set needs (which states may set it, its min/max) is precomputed here once per
//! instance, so the hot path is an index, a bit test and two comparisons.

use crate::state_machine::{State, StateSet};
use model_description::{Causality, ModelDescription, VarType, Variability, Variable};

/// One variable, prepared for the layer's checks.
#[derive(Clone, Copy, Debug)]
pub struct Slot {
    pub var: &'static Variable,
    /// The states in which `fmi2Set*` may write this variable.
    pub settable: StateSet,
    /// Declared bounds, `-inf`/`+inf` when absent.
    pub min: f64,
    pub max: f64,
}

/// Which states may set a variable, following the footnotes of the standard's table
/// (FMI 2.0 section 4.2.4):
/// * Instantiated: variability ≠ constant with initial exact/approx. Inputs have no `initial`
///   attribute but must have a start value, and hosts (FMPy among them) set them before
///   initialization, so inputs count as settable here too.
/// * InitializationMode: variability ≠ constant with initial = exact, or causality = input.
/// * StepComplete: causality = input, or a parameter with variability = tunable.
///
/// Outputs, calculated parameters, locals and the independent variable are never settable.
pub fn settable_states(var: &Variable) -> StateSet {
    use model_description::Initial;
    if var.variability == Variability::Constant {
        return StateSet::EMPTY;
    }
    let input = var.causality == Causality::Input;
    let exact = var.initial == Some(Initial::Exact);
    let approx = var.initial == Some(Initial::Approx);
    let tunable_parameter =
        var.causality == Causality::Parameter && var.variability == Variability::Tunable;
    let mut set = StateSet::EMPTY;
    if input || exact || approx {
        set = set.union(State::Instantiated.bit());
    }
    if input || exact {
        set = set.union(State::InitializationMode.bit());
    }
    if input || tunable_parameter {
        set = set.union(State::StepComplete.bit());
    }
    set
}

/// The variables of one FMU, indexed by (type, vr).
#[derive(Clone, Debug)]
pub struct VarTable {
    reals: Vec<Slot>,
    integers: Vec<Slot>,
    booleans: Vec<Slot>,
}

impl VarTable {
    /// Builds the index, refusing a declaration whose value references are not dense per
    /// type (a gap or a duplicate would make direct indexing wrong).
    pub fn new(description: &'static ModelDescription) -> Result<Self, String> {
        let mut table = VarTable {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
        };
        for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
            let mut slots: Vec<Option<Slot>> = vec![None; description.count(ty)];
            for var in description.variables.iter().filter(|v| v.ty == ty) {
                let index = var.vr as usize;
                let Some(entry) = slots.get_mut(index) else {
                    return Err(format!(
                        "variable {} has {ty:?} value reference {} outside 0..{}",
                        var.name,
                        var.vr,
                        description.count(ty)
                    ));
                };
                if let Some(other) = entry {
                    return Err(format!(
                        "variables {} and {} share {ty:?} value reference {}",
                        other.var.name, var.name, var.vr
                    ));
                }
                *entry = Some(Slot {
                    var,
                    settable: settable_states(var),
                    min: var.min.unwrap_or(f64::NEG_INFINITY),
                    max: var.max.unwrap_or(f64::INFINITY),
                });
            }
            // Every slot is filled: n variables of this type landed on n distinct indices < n.
            let slots = slots.into_iter().flatten().collect();
            *table.slots_mut(ty) = slots;
        }
        Ok(table)
    }

    fn slots_mut(&mut self, ty: VarType) -> &mut Vec<Slot> {
        match ty {
            VarType::Real => &mut self.reals,
            VarType::Integer => &mut self.integers,
            VarType::Boolean => &mut self.booleans,
        }
    }

    pub fn slots(&self, ty: VarType) -> &[Slot] {
        match ty {
            VarType::Real => &self.reals,
            VarType::Integer => &self.integers,
            VarType::Boolean => &self.booleans,
        }
    }

    /// The variable of type `ty` with value reference `vr`, in O(1).
    #[inline]
    pub fn get(&self, ty: VarType, vr: u32) -> Option<&Slot> {
        self.slots(ty).get(vr as usize)
    }

    pub fn count(&self, ty: VarType) -> usize {
        self.slots(ty).len()
    }
}

/// Why a value may not be stored; the caller adds the call's name.
pub fn check_real(slot: &Slot, value: f64) -> Result<(), String> {
    let name = slot.var.name;
    let vr = slot.var.vr;
    if !value.is_finite() {
        return Err(format!("{name} (vr {vr}) = {value} is not a finite number"));
    }
    if value < slot.min {
        return Err(format!(
            "{name} (vr {vr}) = {value} is below its minimum {}",
            slot.min
        ));
    }
    if value > slot.max {
        return Err(format!(
            "{name} (vr {vr}) = {value} is above its maximum {}",
            slot.max
        ));
    }
    Ok(())
}

pub fn check_integer(slot: &Slot, value: i32) -> Result<(), String> {
    let name = slot.var.name;
    let vr = slot.var.vr;
    let v = f64::from(value);
    if v < slot.min {
        return Err(format!(
            "{name} (vr {vr}) = {value} is below its minimum {}",
            slot.min
        ));
    }
    if v > slot.max {
        return Err(format!(
            "{name} (vr {vr}) = {value} is above its maximum {}",
            slot.max
        ));
    }
    Ok(())
}

/// `fmi2Boolean` is a C int whose only defined values are `fmi2False` (0) and `fmi2True`
/// (1); anything else is refused rather than guessed.
pub fn check_boolean(slot: &Slot, value: i32) -> Result<bool, String> {
    match value {
        0 => Ok(false),
        1 => Ok(true),
        other => Err(format!(
            "{} (vr {}) = {other} is neither fmi2False (0) nor fmi2True (1)",
            slot.var.name, slot.var.vr
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_description::{ModelInfo, Variable};

    static INFO: ModelInfo = crate::project_info("t", "", "");

    model_description::variables! {
        static GOOD_VARS;
        U: Real = Variable::real_input("u", 0.0).min(-1.0).max(1.0),
        Y: Real = Variable::real_output("y"),
        K: Real = Variable::real_parameter("k", 1.0).tunable(),
        N: Integer = Variable::integer_parameter("n", 3).min(0.0),
    }
    static GOOD: ModelDescription = ModelDescription {
        info: &INFO,
        variables: &GOOD_VARS,
    };

    // Tables built without `numbered`, as a hand-written one could be.
    static GAP_VARS: [Variable; 2] = [
        Variable::real_output("y"),
        Variable {
            vr: 2,
            ..Variable::real_input("u", 0.0)
        },
    ];
    static GAP: ModelDescription = ModelDescription {
        info: &INFO,
        variables: &GAP_VARS,
    };

    static DUP_VARS: [Variable; 2] = [Variable::real_output("y"), Variable::real_input("u", 0.0)];
    static DUP: ModelDescription = ModelDescription {
        info: &INFO,
        variables: &DUP_VARS,
    };

    #[test]
    fn index_is_direct_and_typed() {
        let t = VarTable::new(&GOOD).unwrap();
        assert_eq!(t.get(VarType::Real, 0).unwrap().var.name, "u");
        assert_eq!(t.get(VarType::Real, 1).unwrap().var.name, "y");
        assert_eq!(t.get(VarType::Integer, 0).unwrap().var.name, "n");
        assert!(t.get(VarType::Integer, 1).is_none());
        assert!(t.get(VarType::Boolean, 0).is_none());
        assert_eq!(t.count(VarType::Real), 3);
    }

    #[test]
    fn gaps_and_duplicates_are_refused() {
        assert!(VarTable::new(&GAP).unwrap_err().contains("outside 0..2"));
        assert!(VarTable::new(&DUP).unwrap_err().contains("share"));
    }

    #[test]
    fn settability_follows_the_footnotes() {
        use State::*;
        let t = VarTable::new(&GOOD).unwrap();
        let slot = |vr| t.get(VarType::Real, vr).unwrap().settable;
        let (u, y, k) = (slot(U.0), slot(Y.0), slot(K.0));
        for s in [Instantiated, InitializationMode, StepComplete] {
            assert!(u.contains(s), "input in {s}");
            assert!(!y.contains(s), "output in {s}");
            assert!(k.contains(s), "tunable parameter in {s}");
        }
        let n = t.get(VarType::Integer, N.0).unwrap().settable;
        assert!(n.contains(Instantiated) && n.contains(InitializationMode));
        assert!(
            !n.contains(StepComplete),
            "fixed parameter after initialization"
        );
        for s in [StepFailed, StepCanceled, Terminated, Error, Fatal] {
            assert!(!u.contains(s) && !k.contains(s) && !n.contains(s), "{s}");
        }
    }

    #[test]
    fn values_are_checked_against_the_declaration() {
        let t = VarTable::new(&GOOD).unwrap();
        let u = t.get(VarType::Real, U.0).unwrap();
        assert!(check_real(u, 0.5).is_ok());
        assert!(check_real(u, 1.0).is_ok(), "bounds are inclusive");
        assert!(
            check_real(u, f64::NAN)
                .unwrap_err()
                .contains("u (vr 0) = NaN")
        );
        assert!(
            check_real(u, f64::INFINITY)
                .unwrap_err()
                .contains("not a finite")
        );
        assert!(
            check_real(u, -1.5)
                .unwrap_err()
                .contains("below its minimum -1")
        );
        assert!(
            check_real(u, 2.0)
                .unwrap_err()
                .contains("above its maximum 1")
        );
        let n = t.get(VarType::Integer, N.0).unwrap();
        assert!(check_integer(n, 0).is_ok());
        assert!(check_integer(n, -1).unwrap_err().contains("n (vr 0) = -1"));
        assert!(check_boolean(n, 1).unwrap());
        assert!(!check_boolean(n, 0).unwrap());
        assert!(check_boolean(n, 2).is_err());
    }
}
