//! The declaration check finds each kind of mistake, and passes the test models.
use super::model::{MINIMAL, TEST, of_variables, with_info, with_variable};
use crate::{
    Causality, DeclarationError as E, Initial, ModelDescription, Start, VarType, Variability,
    Variable,
};

fn errors(md: &ModelDescription) -> Vec<E> {
    md.validate()
        .expect_err("the declaration should be rejected")
}

#[test]
fn the_test_models_are_valid() {
    assert_eq!(TEST.validate(), Ok(()));
    assert_eq!(MINIMAL.validate(), Ok(()));
}

#[test]
fn duplicate_and_empty_names() {
    let md = with_variable(1, |v| v.name = "mass");
    assert_eq!(errors(&md), [E::DuplicateName { name: "mass" }]);
    let md = with_variable(1, |v| v.name = "");
    assert_eq!(errors(&md), [E::EmptyName { position: 1 }]);
}

#[test]
fn names_and_texts_with_illegal_characters() {
    let md = with_variable(1, |v| v.name = "ti\nny");
    assert!(matches!(&errors(&md)[..], [E::IllegalCharacter { field }] if field.contains("name")));
    let md = with_variable(1, |v| v.description = "bell \u{7}");
    assert!(matches!(&errors(&md)[..], [E::IllegalCharacter { .. }]));
    // A line break is fine in a description (xs:string), not in a version (normalizedString).
    assert_eq!(
        with_variable(1, |v| v.description = "two\nlines").validate(),
        Ok(())
    );
    let md = with_info(|i| i.version = "1\n2");
    assert!(matches!(&errors(&md)[..], [E::IllegalCharacter { field }] if field == "version"));
}

#[test]
fn value_references_must_be_unique_and_dense_per_type() {
    let md = with_variable(1, |v| v.vr = 0);
    assert_eq!(
        errors(&md),
        [E::DuplicateValueReference {
            name: "tiny",
            ty: VarType::Real,
            vr: 0
        }]
    );
    let md = with_variable(1, |v| v.vr = 12);
    assert_eq!(
        errors(&md),
        [E::ValueReferenceNotDense {
            name: "tiny",
            ty: VarType::Real,
            vr: 12,
            count: 12
        }]
    );
    // The same number in another type's space is no clash: TEST uses 0 in all three.
    for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
        assert!(TEST.variable(ty, 0).is_some());
    }
    assert_eq!(TEST.validate(), Ok(()));
}

#[test]
fn illegal_causality_variability_combinations() {
    let md = with_variable(5, |v| v.variability = Variability::Fixed);
    assert_eq!(
        errors(&md),
        [E::IllegalCombination {
            name: "force",
            causality: Causality::Input,
            variability: Variability::Fixed
        }]
    );
    let md = with_variable(0, |v| v.variability = Variability::Continuous);
    assert!(matches!(
        errors(&md)[0],
        E::IllegalCombination { name: "mass", .. }
    ));
    let md = with_variable(3, |v| {
        v.causality = Causality::Local;
        v.variability = Variability::Continuous;
    });
    assert!(errors(&md).contains(&E::ContinuousNonReal { name: "seed" }));
}

#[test]
fn illegal_initial_values() {
    // A parameter is always exact.
    let md = with_variable(0, |v| v.initial = Some(Initial::Approx));
    assert!(errors(&md).contains(&E::IllegalInitial {
        name: "mass",
        initial: Initial::Approx
    }));
    // An input has no initial at all.
    let md = with_variable(5, |v| v.initial = Some(Initial::Exact));
    assert_eq!(
        errors(&md),
        [E::IllegalInitial {
            name: "force",
            initial: Initial::Exact
        }]
    );
    // A calculated parameter cannot be exact.
    let md = with_variable(10, |v| {
        v.initial = Some(Initial::Exact);
        v.start = Start::Real(1.0);
    });
    assert_eq!(
        errors(&md),
        [E::IllegalInitial {
            name: "inertia",
            initial: Initial::Exact
        }]
    );
}

#[test]
fn start_values_required_and_forbidden() {
    let md = with_variable(5, |v| v.start = Start::None);
    assert_eq!(errors(&md), [E::MissingStart { name: "force" }]);
    let md = with_variable(0, |v| v.start = Start::None);
    assert_eq!(errors(&md), [E::MissingStart { name: "mass" }]);
    let md = with_variable(12, |v| v.start = Start::None);
    assert_eq!(
        errors(&md),
        [E::MissingStart { name: "estimate" }],
        "approx needs a start"
    );
    let md = with_variable(7, |v| v.start = Start::Real(0.0));
    assert_eq!(errors(&md), [E::ForbiddenStart { name: "position" }]);
    let md = with_variable(0, |v| v.start = Start::Integer(1));
    assert_eq!(errors(&md), [E::StartTypeMismatch { name: "mass" }]);
    let md = with_variable(1, |v| v.start = Start::Real(f64::NAN));
    assert_eq!(
        errors(&md),
        [E::NonFinite {
            name: "tiny",
            attribute: "start"
        }]
    );
}

#[test]
fn bounds_must_hold_start_and_fit_the_type() {
    let md = with_variable(0, |v| v.start = Start::Real(100.5));
    assert_eq!(
        errors(&md),
        [E::OutOfRange {
            name: "mass",
            attribute: "start"
        }]
    );
    let md = with_variable(0, |v| v.start = Start::Real(-0.1));
    assert_eq!(
        errors(&md),
        [E::OutOfRange {
            name: "mass",
            attribute: "start"
        }]
    );
    assert_eq!(
        with_variable(0, |v| v.start = Start::Real(100.0)).validate(),
        Ok(())
    );
    let md = with_variable(0, |v| v.min = Some(200.0));
    assert_eq!(
        errors(&md),
        [E::OutOfRange {
            name: "mass",
            attribute: "min > max"
        }]
    );
    let md = with_variable(3, |v| v.start = Start::Integer(1001));
    assert_eq!(
        errors(&md),
        [E::OutOfRange {
            name: "seed",
            attribute: "start"
        }]
    );
    let md = with_variable(3, |v| v.max = Some(10.5));
    assert!(errors(&md).contains(&E::NonIntegerBound { name: "seed" }));
    let md = with_variable(4, |v| v.min = Some(0.0));
    assert_eq!(
        errors(&md),
        [E::AttributeNotAllowed {
            name: "enabled",
            attribute: "min"
        }]
    );
    let md = with_variable(0, |v| v.max = Some(f64::INFINITY));
    assert_eq!(
        errors(&md),
        [E::NonFinite {
            name: "mass",
            attribute: "max"
        }]
    );
}

#[test]
fn units_must_be_in_the_table_and_on_reals() {
    let md = with_variable(0, |v| v.unit = Some("kilogram"));
    assert_eq!(
        errors(&md),
        [E::UnknownUnit {
            name: "mass",
            unit: "kilogram"
        }]
    );
    let md = with_variable(3, |v| v.unit = Some("s"));
    assert_eq!(
        errors(&md),
        [E::AttributeNotAllowed {
            name: "seed",
            attribute: "unit"
        }]
    );
}

/// `accel` depending on `inputs` directly, with no initial dependencies to agree with.
fn without_initial(index: usize, inputs: &'static [&'static str]) -> ModelDescription {
    with_variable(index, |v| {
        v.depends_on = inputs;
        v.initial_depends_on = None;
    })
}

#[test]
fn dependencies_must_name_declared_inputs_of_outputs() {
    let md = without_initial(8, &["force", "thrust"]);
    assert_eq!(
        errors(&md),
        [E::UnknownDependency {
            name: "accel",
            dependency: "thrust"
        }]
    );
    let md = without_initial(8, &["mass"]);
    assert_eq!(
        errors(&md),
        [E::DependencyNotInput {
            name: "accel",
            dependency: "mass"
        }]
    );
    let md = without_initial(8, &["force", "force"]);
    assert_eq!(
        errors(&md),
        [E::DuplicateDependency {
            name: "accel",
            dependency: "force"
        }]
    );
    let md = with_variable(0, |v| v.depends_on = &["force"]);
    assert_eq!(errors(&md), [E::DependsOnNotOutput { name: "mass" }]);
}

#[test]
fn initial_dependencies_must_name_knowns_of_initial_unknowns() {
    // accel (8) is an initial unknown; mass a parameter (exact), force an input.
    let md = with_variable(8, |v| {
        v.initial_depends_on = Some(&[&["force", "torque", "nothing"]])
    });
    assert_eq!(
        errors(&md),
        [E::UnknownDependency {
            name: "accel",
            dependency: "nothing"
        }]
    );
    // Another initial unknown is no known; an output fixed by its start value ("offset",
    // initial = exact) is one.
    let md = with_variable(8, |v| {
        v.initial_depends_on = Some(&[&["force", "torque", "position", "offset"]])
    });
    assert_eq!(
        errors(&md),
        [E::InitialDependencyNotKnown {
            name: "accel",
            dependency: "position"
        }]
    );
    let md = with_variable(8, |v| {
        v.initial_depends_on = Some(&[&["force", "torque"], &["mass", "force"]])
    });
    assert_eq!(
        errors(&md),
        [E::DuplicateDependency {
            name: "accel",
            dependency: "force"
        }]
    );
    // What an output reads at every communication point it reads at the first one.
    let md = with_variable(8, |v| v.initial_depends_on = Some(&[&["force", "mass"]]));
    assert_eq!(
        errors(&md),
        [E::DirectDependencyNotInitial {
            name: "accel",
            dependency: "torque"
        }]
    );
    // Only initial unknowns declare them: not a parameter, not an exact output.
    let md = with_variable(0, |v| v.initial_depends_on = Some(&[]));
    assert_eq!(
        errors(&md),
        [E::InitialDependsOnNotInitialUnknown { name: "mass" }]
    );
    let md = with_variable(11, |v| v.initial_depends_on = Some(&[]));
    assert_eq!(
        errors(&md),
        [E::InitialDependsOnNotInitialUnknown { name: "offset" }]
    );
}

#[test]
fn model_level_facts() {
    let md = with_info(|i| i.model_identifier = "Aerial-Arm");
    assert_eq!(
        errors(&md),
        [E::BadModelIdentifier {
            identifier: "Aerial-Arm"
        }]
    );
    let md = with_info(|i| i.model_identifier = "9lives");
    assert_eq!(
        errors(&md),
        [E::BadModelIdentifier {
            identifier: "9lives"
        }]
    );
    let md = with_info(|i| i.model_name = "");
    assert_eq!(errors(&md), [E::EmptyModelName]);
    let md = with_info(|i| i.default_stop_time = 0.0);
    assert!(matches!(errors(&md)[..], [E::BadDefaultExperiment { .. }]));
    let md = with_info(|i| i.default_step_size = 0.0);
    assert!(matches!(errors(&md)[..], [E::BadDefaultExperiment { .. }]));
    let md = with_info(|i| i.default_tolerance = f64::NAN);
    assert!(matches!(errors(&md)[..], [E::BadDefaultExperiment { .. }]));
    let md = with_info(|i| {
        i.log_categories = &[
            crate::LogCategory {
                name: "logEvents",
                description: "",
            },
            crate::LogCategory {
                name: "logEvents",
                description: "",
            },
        ]
    });
    assert_eq!(errors(&md), [E::DuplicateLogCategory { name: "logEvents" }]);
}

#[test]
fn independent_variable_rules() {
    let time = Variable {
        causality: Causality::Independent,
        initial: None,
        ..Variable::real_output("time")
    };
    assert_eq!(of_variables(vec![time]).validate(), Ok(()));
    let with_start = Variable {
        start: Start::Real(0.0),
        ..time
    };
    assert_eq!(
        errors(&of_variables(vec![with_start])),
        [E::ForbiddenStart { name: "time" }]
    );
}

#[test]
fn every_error_has_a_message_naming_its_subject() {
    let md = with_variable(8, |v| v.depends_on = &["thrust"]);
    let message = errors(&md)[0].to_string();
    assert!(
        message.contains("accel") && message.contains("thrust"),
        "{message}"
    );
}
