//! The shape of modelDescription.xml: element order, attributes, ModelStructure.
use super::model::{MINIMAL, TEST};
use super::parse::{at, elements, top_level};

#[test]
fn top_level_elements_follow_the_schema_sequence() {
    let e = elements(&TEST.to_xml());
    assert_eq!(
        top_level(&e),
        [
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let structure: Vec<&str> = e
        .iter()
        .filter_map(|x| x.path.strip_prefix("fmiModelDescription/ModelStructure/"))
        .filter(|rest| !rest.contains('/'))
        .collect();
    assert_eq!(structure, ["Outputs", "InitialUnknowns"]);
}

#[test]
fn root_attributes_are_complete_and_carry_no_clock() {
    let xml = TEST.to_xml();
    let e = elements(&xml);
    let root = &e[0];
    assert_eq!(root.path, "fmiModelDescription");
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("modelName"), Some("Test <Model> & \"Co\""));
    assert_eq!(root.attr("guid"), Some(TEST.guid().as_str()));
    assert_eq!(root.attr("version"), Some("1.2.3"));
    assert_eq!(root.attr("license"), Some("MIT OR Apache-2.0"));
    assert_eq!(root.attr("variableNamingConvention"), Some("flat"));
    assert_eq!(root.attr("numberOfEventIndicators"), Some("0"));
    assert_eq!(root.attr("generationDateAndTime"), None);
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
}

#[test]
fn co_simulation_declares_every_capability_flag() {
    let e = elements(&TEST.to_xml());
    let cs = at(&e, "fmiModelDescription/CoSimulation");
    assert_eq!(cs.len(), 1);
    let expected = [
        ("modelIdentifier", "TestModel"),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ];
    assert_eq!(cs[0].attributes.len(), expected.len());
    for (name, value) in expected {
        assert_eq!(cs[0].attr(name), Some(value), "{name}");
    }
}

#[test]
fn unit_definitions_list_exactly_the_units_used_with_exponents() {
    let e = elements(&TEST.to_xml());
    let names: Vec<&str> = at(&e, "fmiModelDescription/UnitDefinitions/Unit")
        .iter()
        .map(|u| u.attr("name").unwrap())
        .collect();
    // Table order, each once, although "m" is used twice.
    assert_eq!(
        names,
        ["m", "m/s2", "rad", "kg", "kg.m2", "N", "N.m", "s", "1/s"]
    );
    let base = at(&e, "fmiModelDescription/UnitDefinitions/Unit/BaseUnit");
    let newton_metre = &base[names.iter().position(|n| *n == "N.m").unwrap()];
    assert_eq!(newton_metre.attr("kg"), Some("1"));
    assert_eq!(newton_metre.attr("m"), Some("2"));
    assert_eq!(newton_metre.attr("s"), Some("-2"));
    assert_eq!(
        newton_metre.attributes.len(),
        3,
        "zero exponents are left out"
    );
}

#[test]
fn log_categories_and_default_experiment() {
    let e = elements(&TEST.to_xml());
    let categories = at(&e, "fmiModelDescription/LogCategories/Category");
    assert_eq!(categories.len(), 2);
    assert_eq!(categories[0].attr("name"), Some("logEvents"));
    assert_eq!(categories[1].attr("description"), Some("warnings"));
    let de = at(&e, "fmiModelDescription/DefaultExperiment")[0];
    assert_eq!(de.attr("startTime"), Some("0.0"));
    assert_eq!(de.attr("stopTime"), Some("10.0"));
    assert_eq!(de.attr("tolerance"), Some("1e-6"));
    assert_eq!(de.attr("stepSize"), Some("0.001"));
}

#[test]
fn scalar_variables_in_declaration_order_with_type_elements() {
    let e = elements(&TEST.to_xml());
    let sv = at(&e, "fmiModelDescription/ModelVariables/ScalarVariable");
    let names: Vec<&str> = sv.iter().map(|v| v.attr("name").unwrap()).collect();
    let declared: Vec<&str> = TEST.variables.iter().map(|v| v.name).collect();
    assert_eq!(names, declared);
    let types: Vec<&str> = e
        .iter()
        .filter_map(|x| {
            x.path
                .strip_prefix("fmiModelDescription/ModelVariables/ScalarVariable/")
        })
        .collect();
    assert_eq!(types.len(), TEST.variables.len(), "one type element each");
    assert_eq!(&types[..5], ["Real", "Real", "Real", "Integer", "Boolean"]);

    let mass = sv[0];
    assert_eq!(mass.attr("valueReference"), Some("0"));
    assert_eq!(mass.attr("causality"), Some("parameter"));
    assert_eq!(mass.attr("variability"), Some("fixed"));
    assert_eq!(mass.attr("initial"), Some("exact"));
    let reals = at(&e, "fmiModelDescription/ModelVariables/ScalarVariable/Real");
    assert_eq!(reals[0].attr("unit"), Some("kg"));
    assert_eq!(reals[0].attr("min"), Some("0.0"));
    assert_eq!(reals[0].attr("max"), Some("100.0"));
    assert_eq!(reals[0].attr("start"), Some("1.5"));
    let integers = at(
        &e,
        "fmiModelDescription/ModelVariables/ScalarVariable/Integer",
    );
    assert_eq!(integers[0].attr("min"), Some("0"));
    assert_eq!(integers[0].attr("max"), Some("1000"));
    assert_eq!(integers[0].attr("start"), Some("42"));
    assert_eq!(
        integers[1].attr("start"),
        None,
        "calculated output has no start"
    );
    let booleans = at(
        &e,
        "fmiModelDescription/ModelVariables/ScalarVariable/Boolean",
    );
    assert_eq!(booleans[0].attr("start"), Some("true"));
    assert_eq!(booleans[1].attr("start"), None);
}

#[test]
fn initial_is_written_only_where_the_standard_allows_it() {
    let e = elements(&TEST.to_xml());
    let sv = at(&e, "fmiModelDescription/ModelVariables/ScalarVariable");
    let initial = |name: &str| {
        sv.iter()
            .find(|v| v.attr("name") == Some(name))
            .unwrap()
            .attr("initial")
    };
    assert_eq!(initial("force"), None, "inputs have no initial");
    assert_eq!(initial("torque"), None);
    assert_eq!(initial("position"), Some("calculated"));
    assert_eq!(initial("inertia"), Some("calculated"));
    assert_eq!(initial("offset"), Some("exact"));
    assert_eq!(initial("estimate"), Some("approx"));
    assert_eq!(initial("gain"), Some("exact"));
    assert_eq!(
        initial("count"),
        Some("calculated"),
        "the default is made explicit"
    );
    let gain = sv.iter().find(|v| v.attr("name") == Some("gain")).unwrap();
    assert_eq!(gain.attr("variability"), Some("tunable"));
}

#[test]
fn outputs_list_every_output_with_sorted_input_dependencies() {
    let e = elements(&TEST.to_xml());
    let outputs = at(&e, "fmiModelDescription/ModelStructure/Outputs/Unknown");
    let index = |name| TEST.index_of(name).unwrap().to_string();
    let listed: Vec<&str> = outputs.iter().map(|u| u.attr("index").unwrap()).collect();
    let expected: Vec<String> = ["position", "accel", "flag", "offset", "estimate", "count"]
        .map(index)
        .to_vec();
    assert_eq!(listed, expected);
    // position: no direct dependency on any input, stated as an empty list.
    assert_eq!(outputs[0].attr("dependencies"), Some(""));
    assert_eq!(outputs[0].attr("dependenciesKind"), None);
    // accel depends on torque and force, listed by ascending index.
    assert_eq!(index("force"), "6");
    assert_eq!(outputs[1].attr("dependencies"), Some("6 7"));
    assert_eq!(
        outputs[1].attr("dependenciesKind"),
        Some("dependent dependent")
    );
}

#[test]
fn initial_unknowns_are_calculated_or_approx_outputs_and_calculated_parameters() {
    let e = elements(&TEST.to_xml());
    let unknowns = at(
        &e,
        "fmiModelDescription/ModelStructure/InitialUnknowns/Unknown",
    );
    let listed: Vec<&str> = unknowns.iter().map(|u| u.attr("index").unwrap()).collect();
    // By ascending index; "offset" (exact), inputs, parameters and the local are absent.
    let expected: Vec<String> = ["position", "accel", "flag", "inertia", "estimate", "count"]
        .map(|n| TEST.index_of(n).unwrap().to_string())
        .to_vec();
    assert_eq!(listed, expected);
    let deps: Vec<(Option<&str>, Option<&str>)> = unknowns
        .iter()
        .map(|u| (u.attr("dependencies"), u.attr("dependenciesKind")))
        .collect();
    let index = |name| TEST.index_of(name).unwrap();
    assert_eq!((index("mass"), index("enabled")), (1, 5));
    assert_eq!(
        deps,
        [
            // position: from mass and enabled.
            (Some("1 5"), Some("dependent dependent")),
            // accel: its groups joined, by ascending index.
            (Some("1 6 7"), Some("dependent dependent dependent")),
            // flag: undeclared, so "depends on every known".
            (None, None),
            // inertia: declared empty, "depends on none".
            (Some(""), None),
            (None, None),
            (None, None),
        ]
    );
}

#[test]
fn optional_elements_are_left_out_not_written_empty() {
    let xml = MINIMAL.to_xml();
    let e = elements(&xml);
    assert_eq!(
        top_level(&e),
        [
            "CoSimulation",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    for absent in [
        "<Outputs",
        "<InitialUnknowns",
        "<Derivatives",
        "<TypeDefinitions",
        "<UnitDefinitions",
        "<LogCategories",
        "description=",
        "author=",
    ] {
        assert!(!xml.contains(absent), "{absent} in\n{xml}");
    }
    assert!(!TEST.to_xml().contains("<Derivatives"));
    assert!(!TEST.to_xml().contains("<TypeDefinitions"));
}

#[test]
fn text_is_escaped_and_reads_back_unchanged() {
    let xml = TEST.to_xml();
    assert!(xml.contains("mass &lt;m&gt; &amp; &quot;quoted&quot;"));
    assert!(!xml.contains("<m>"));
    let e = elements(&xml);
    let sv = at(&e, "fmiModelDescription/ModelVariables/ScalarVariable");
    assert_eq!(
        sv[0].attr("description"),
        Some("mass <m> & \"quoted\" 'single'")
    );
    assert_eq!(
        e[0].attr("description"),
        Some("A model to test 'escaping' <of> & \"text\"")
    );
}

#[test]
fn output_is_deterministic() {
    assert_eq!(TEST.to_xml(), TEST.to_xml());
}
