//! The system files, on FMU archives made here with just the variables the contract names
//! (the real FMUs are checked the same way by the packaging run itself).
use std::collections::HashMap;
use std::io::{Cursor, Read};
use std::path::PathBuf;

use super::check::{check, variables};
use super::ssd::{Kind, Value};
use super::study::{CONTROL, DESIRED, PLANT_EXTRA_OUTPUTS, STATE};
use super::{Archive, SYSTEMS, systems, to_xml};
use crate::archive::{Entry, zip_bytes};

/// A modelDescription.xml declaring `vars` as (name, causality, type).
fn model_description(name: &str, vars: &[(String, &str, &str)]) -> String {
    let mut x = format!(
        "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{name}\" \
         guid=\"{{0}}\">\n<CoSimulation modelIdentifier=\"{name}\"/>\n<ModelVariables>\n"
    );
    for (i, (v, causality, ty)) in vars.iter().enumerate() {
        let variability = match (*causality, *ty) {
            ("parameter", _) => "fixed",
            (_, "Real") => "continuous",
            _ => "discrete",
        };
        x += &format!(
            "<ScalarVariable name=\"{v}\" valueReference=\"{i}\" causality=\"{causality}\" \
             variability=\"{variability}\"><{ty} start=\"0\"/></ScalarVariable>\n"
        );
    }
    x + "</ModelVariables>\n</fmiModelDescription>\n"
}

fn owned(
    names: &[&str],
    suffix: &str,
    causality: &'static str,
    ty: &'static str,
) -> Vec<(String, &'static str, &'static str)> {
    names
        .iter()
        .map(|n| (format!("{n}{suffix}"), causality, ty))
        .collect()
}

fn plant_variables() -> Vec<(String, &'static str, &'static str)> {
    let mut v = owned(&CONTROL, "", "input", "Real");
    v.extend(owned(&STATE, "", "output", "Real"));
    v.extend(owned(&STATE, "_meas", "output", "Real"));
    v.extend(owned(&PLANT_EXTRA_OUTPUTS, "", "output", "Real"));
    v.extend(owned(&["t_g", "m_o", "T_i", "m1"], "", "parameter", "Real"));
    v.extend(owned(
        &["elastic_joint", "limits_enabled", "grasp_enabled"],
        "",
        "parameter",
        "Boolean",
    ));
    v
}

fn controller_variables() -> Vec<(String, &'static str, &'static str)> {
    let mut v = owned(&STATE, "", "input", "Real");
    v.extend(owned(&CONTROL, "", "output", "Real"));
    v.extend(owned(&DESIRED, "", "output", "Real"));
    v.extend(owned(&["t_g", "m_o"], "", "parameter", "Real"));
    v.extend(owned(
        &["elastic_joint", "known_object_mass"],
        "",
        "parameter",
        "Boolean",
    ));
    v.push(("trajectory".into(), "parameter", "Integer"));
    v
}

fn fmu(name: &str, vars: &[(String, &str, &str)]) -> Archive {
    let bytes = zip_bytes(vec![Entry {
        name: "modelDescription.xml".into(),
        data: model_description(name, vars).into_bytes(),
        executable: false,
    }])
    .unwrap();
    (PathBuf::from(format!("/out/{name}.fmu")), vec![], bytes)
}

fn all_fmus() -> Vec<Archive> {
    vec![
        fmu("AerialArmPlant", &plant_variables()),
        fmu("AerialArmController", &controller_variables()),
        fmu("AerialArmHoverController", &controller_variables()),
    ]
}

fn known(vars: &[(String, &str, &str)]) -> HashMap<String, super::check::VariableInfo> {
    variables(&model_description("M", vars)).unwrap().1
}

fn catalogue(
    controller: Vec<(String, &'static str, &'static str)>,
) -> HashMap<String, HashMap<String, super::check::VariableInfo>> {
    HashMap::from([
        (
            "resources/AerialArmPlant.fmu".to_string(),
            known(&plant_variables()),
        ),
        (
            "resources/AerialArmController.fmu".to_string(),
            known(&controller),
        ),
    ])
}

#[test]
fn the_two_system_files_differ_in_the_controller_source_line_only() {
    let a = to_xml(&SYSTEMS[0].system());
    let b = to_xml(&SYSTEMS[1].system());
    let (la, lb): (Vec<&str>, Vec<&str>) = (a.lines().collect(), b.lines().collect());
    assert_eq!(la.len(), lb.len());
    let differing: Vec<(usize, &str, &str)> = (0..la.len())
        .filter(|&i| la[i] != lb[i])
        .map(|i| (i, la[i], lb[i]))
        .collect();
    // The system's name and description say which controller it holds; apart from those
    // two header lines, only the source attribute of the controller component differs.
    let body: Vec<_> = differing
        .iter()
        .filter(|(_, x, _)| {
            !x.contains("<ssd:SystemStructureDescription") && !x.contains("<ssd:System ")
        })
        .collect();
    assert_eq!(body.len(), 1, "{differing:#?}");
    let (_, x, y) = body[0];
    assert!(
        x.contains(r#"source="resources/AerialArmController.fmu""#),
        "{x}"
    );
    assert!(
        y.contains(r#"source="resources/AerialArmHoverController.fmu""#),
        "{y}"
    );
    assert_eq!(
        x.replace("AerialArmController", "AerialArmHoverController"),
        *y
    );
}

#[test]
fn the_loop_is_wired_as_the_contract_says() {
    let s = SYSTEMS[0].system();
    let wired: Vec<String> = s
        .connections
        .iter()
        .map(|c| format!("{}.{}->{}.{}", c.start.0, c.start.1, c.end.0, c.end.1))
        .collect();
    for n in STATE {
        assert!(
            wired.contains(&format!("plant.{n}_meas->controller.{n}")),
            "{n}"
        );
    }
    for n in CONTROL {
        assert!(wired.contains(&format!("controller.{n}->plant.{n}")), "{n}");
    }
    assert_eq!(wired.len(), STATE.len() + CONTROL.len());
    // Component to component only: every end names one of the two components.
    for c in &s.connections {
        for e in [&c.start.0, &c.end.0] {
            assert!(e == "plant" || e == "controller", "{e}");
        }
    }
    assert!(
        s.components
            .iter()
            .all(|c| c.connectors.iter().all(|k| k.kind == Kind::Output
                || s.connections
                    .iter()
                    .any(|w| w.end == (c.name.clone(), k.name.clone())))),
        "every input connector is fed"
    );
}

#[test]
fn the_ssd_text_names_every_element_with_the_standard_prefixes() {
    let xml = to_xml(&SYSTEMS[0].system());
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
    assert!(xml.contains(r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription""#));
    assert!(xml.contains(r#"version="1.0" name="AerialArm""#));
    assert_eq!(xml.matches("<ssd:Connection ").count(), 13);
    assert_eq!(xml.matches("<ssd:Component ").count(), 2);
    assert_eq!(
        xml.matches("<ssv:ParameterSet version=\"1.0\" name=\"aerial_grasp\">")
            .count(),
        2
    );
    assert!(
        xml.contains(
            r#"<ssv:Parameter name="trajectory"><ssv:Integer value="1"/></ssv:Parameter>"#
        )
    );
    assert!(xml.contains(r#"<ssv:Parameter name="t_g"><ssv:Real value="2.67"/></ssv:Parameter>"#));
    assert!(xml.contains(
        r#"<ssv:Parameter name="grasp_enabled"><ssv:Boolean value="true"/></ssv:Parameter>"#
    ));
    assert!(xml.contains(r#"<osp:FixedStepAlgorithm baseStepSize="0.001"/>"#));
    assert!(xml.contains(r#"<ssd:DefaultExperiment startTime="0" stopTime="10">"#));
    // Balanced: every opened element is closed (self-closing ones aside).
    let opened = xml.matches("<ssd:").count()
        + xml.matches("<ssv:").count()
        + xml.matches("<ssc:").count()
        + xml.matches("<osp:").count()
        + xml.matches("<oms:").count();
    let closed = xml.matches("</ssd:").count()
        + xml.matches("</ssv:").count()
        + xml.matches("</ssc:").count()
        + xml.matches("</osp:").count()
        + xml.matches("</oms:").count();
    let selfclosed = xml.matches("/>").count();
    assert_eq!(opened, closed + selfclosed);
}

/// The lines of `xml` from the one starting (after indentation) with `first` to the one
/// starting with `last`, trimmed.
fn block<'a>(xml: &'a str, first: &str, last: &str) -> Vec<&'a str> {
    let lines: Vec<&str> = xml.lines().map(str::trim).collect();
    let a = lines.iter().position(|l| l.starts_with(first)).unwrap();
    let b = a + lines[a..].iter().position(|l| l.starts_with(last)).unwrap();
    lines[a..=b].to_vec()
}

#[test]
fn the_system_carries_omsimulators_fixed_step_master_last() {
    for s in SYSTEMS {
        let xml = to_xml(&s.system());
        assert!(xml.contains(
            r#"xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd""#
        ));
        // SSP 1.0: ssd:Annotations is the last child of ssd:System, after the connections;
        // OMSimulator reads the first ssc:Annotation there, so it is the only one.
        let tail = block(&xml, "</ssd:Connections>", "</ssd:System>");
        assert_eq!(
            tail,
            [
                "</ssd:Connections>",
                "<ssd:Annotations>",
                r#"<ssc:Annotation type="org.openmodelica">"#,
                "<oms:Annotations>",
                "<oms:SimulationInformation>",
                r#"<oms:FixedStepMaster description="oms-ma" stepSize="0.001" relativeTolerance="0.0001"/>"#,
                "</oms:SimulationInformation>",
                "</oms:Annotations>",
                "</ssc:Annotation>",
                "</ssd:Annotations>",
                "</ssd:System>",
            ]
        );
        assert_eq!(xml.matches("<oms:FixedStepMaster ").count(), 1);
    }
}

#[test]
fn omsimulators_step_is_the_systems_step() {
    let mut s = SYSTEMS[0].system();
    s.step_size = 2.5e-4;
    let xml = to_xml(&s);
    assert!(xml.contains(r#"stepSize="0.00025""#), "{xml}");
    assert!(xml.contains(r#"baseStepSize="0.00025""#), "{xml}");
}

#[test]
fn the_contract_fmus_pass_the_check() {
    for s in SYSTEMS {
        let mut cat = catalogue(controller_variables());
        cat.insert(
            format!("resources/{}.fmu", s.controller),
            known(&controller_variables()),
        );
        check(&s.system(), &cat).unwrap();
    }
}

#[test]
fn a_missing_or_mistyped_variable_is_named() {
    let s = SYSTEMS[0].system();
    let mut vars = controller_variables();
    vars.retain(|(n, _, _)| n != "theta1m_dot");
    let err = check(&s, &catalogue(vars)).unwrap_err();
    assert!(
        err.contains("theta1m_dot") && err.contains("controller"),
        "{err}"
    );

    let mut vars = controller_variables();
    vars.retain(|(n, _, _)| n != "trajectory");
    vars.push(("trajectory".into(), "parameter", "Real"));
    let err = check(&s, &catalogue(vars)).unwrap_err();
    assert!(
        err.contains("trajectory") && err.contains("Integer"),
        "{err}"
    );

    let mut vars = controller_variables();
    vars.retain(|(n, _, _)| n != "u_t");
    vars.push(("u_t".into(), "input", "Real"));
    let err = check(&s, &catalogue(vars)).unwrap_err();
    assert!(
        err.contains("connector u_t") && err.contains("output"),
        "{err}"
    );

    let mut cat = catalogue(controller_variables());
    cat.remove("resources/AerialArmController.fmu");
    let err = check(&s, &cat).unwrap_err();
    assert!(err.contains("does not make"), "{err}");
}

#[test]
fn an_unfed_input_or_a_backwards_connection_is_refused() {
    let mut s = SYSTEMS[0].system();
    s.connections.pop();
    let err = check(&s, &catalogue(controller_variables())).unwrap_err();
    assert!(
        err.contains("plant.tau") && err.contains("exactly one"),
        "{err}"
    );

    let mut s = SYSTEMS[0].system();
    let c = s.connections.pop().unwrap();
    s.connections.push(super::ssd::Connection {
        start: c.end,
        end: c.start,
    });
    let err = check(&s, &catalogue(controller_variables())).unwrap_err();
    assert!(err.contains("from a declared output"), "{err}");
}

#[test]
fn archives_hold_the_ssd_and_the_fmus_and_are_reproducible() {
    let fmus = all_fmus();
    let a = systems(&fmus).unwrap();
    let b = systems(&fmus).unwrap();
    assert_eq!(a.len(), 2);
    for ((path, names, bytes), (_, _, again)) in a.iter().zip(&b) {
        assert_eq!(bytes, again);
        assert_eq!(path.parent().unwrap(), std::path::Path::new("/out"));
        let mut zip = zip::ZipArchive::new(Cursor::new(bytes.clone())).unwrap();
        let mut ssd = String::new();
        zip.by_name("SystemStructure.ssd")
            .unwrap()
            .read_to_string(&mut ssd)
            .unwrap();
        assert!(names.contains(&"resources/AerialArmPlant.fmu".to_string()));
        let controller = if path.ends_with("AerialArm.ssp") {
            "AerialArmController"
        } else {
            assert!(path.ends_with("AerialArmHover.ssp"));
            "AerialArmHoverController"
        };
        assert!(ssd.contains(&format!("resources/{controller}.fmu")));
        let mut inner = Vec::new();
        zip.by_name(&format!("resources/{controller}.fmu"))
            .unwrap()
            .read_to_end(&mut inner)
            .unwrap();
        let original = &fmus
            .iter()
            .find(|f| f.0.ends_with(format!("{controller}.fmu")))
            .unwrap()
            .2;
        assert_eq!(&inner, original, "the FMU is stored byte for byte");
    }
}

#[test]
fn values_print_in_a_form_every_parser_reads_back() {
    // Rust's Display for f64 is the shortest round-trip text, never an exponent.
    for x in [2.67, 0.01, 1e-3, 128.0, -0.14715, 1e-12] {
        let s = to_xml_value(Value::Real(x));
        assert!(!s.contains('e'), "{s}");
        assert_eq!(s.parse::<f64>().unwrap(), x);
    }
    assert_eq!(to_xml_value(Value::Boolean(false)), "false");
    assert_eq!(to_xml_value(Value::Integer(-3)), "-3");
}

fn to_xml_value(v: Value) -> String {
    let mut s = SYSTEMS[0].system();
    s.components[0].parameters = vec![super::ssd::Parameter {
        name: "p".into(),
        value: v,
    }];
    let xml = to_xml(&s);
    let at = xml.find(r#"<ssv:Parameter name="p">"#).unwrap();
    let rest = &xml[at..];
    let v0 = rest.find("value=\"").unwrap() + 7;
    let v1 = rest[v0..].find('"').unwrap();
    rest[v0..v0 + v1].to_string()
}
