//! The subset of SSP 1.0 this project writes, and its `SystemStructure.ssd` text.
//!
//! Only what every host we test reads alike: components with typed connectors and inline
//! parameter sets, component-to-component connections, a default experiment. No system-level
//! connectors (libcosim and ecos treat every child of `Elements` as a component and every
//! connection end as a component's connector), no signal dictionaries, no parameter
//! mappings. The namespace prefixes are the standard's `ssd`, `ssc`, `ssv` and must stay so:
//! libcosim (Boost property tree) and ecos (pugixml) match element names with their prefix.
//! Two vendor annotations carry the step size: OSP's on the default experiment (libcosim)
//! and OpenModelica's on the system (OMSimulator, which opens no system without it).

use std::fmt::Write;

/// A start value of a parameter set, typed like the FMU variable it sets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
        }
    }

    /// The XML Schema lexical form: `f64`'s `Display` is the shortest text that reads back
    /// to the same double, and never uses an exponent, which every parser here accepts.
    fn text(&self) -> String {
        match self {
            Value::Real(x) => format!("{x}"),
            Value::Integer(n) => format!("{n}"),
            Value::Boolean(b) => format!("{b}"),
        }
    }
}

/// One parameter of a component's parameter set: an FMU variable name and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: Value,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Input,
    Output,
}

impl Kind {
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Input => "input",
            Kind::Output => "output",
        }
    }
}

/// A Real connector of a component; its name is the FMU variable's.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: Kind,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU inside the archive, relative to the SSD: `resources/<modelIdentifier>.fmu`.
    pub source: String,
    pub connectors: Vec<Connector>,
    pub parameters: Vec<Parameter>,
}

/// `start` (an output connector) feeds `end` (an input connector), as (element, connector).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start: (String, String),
    pub end: (String, String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct System {
    pub name: String,
    pub description: String,
    /// The name of every component's parameter set. The same name on each component makes
    /// them one set in ecos, which applies a set by name at initialization.
    pub parameter_set: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub stop_time: f64,
    /// The communication step the tests use; written as libcosim's fixed-step algorithm
    /// annotation (on the default experiment) and as OMSimulator's fixed-step master (on the
    /// system), each of which the other hosts ignore.
    pub step_size: f64,
}

/// XML attribute text, escaped.
fn attr(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// OMSimulator's namespace, as its own exports and `schema/oms.xsd` spell it. It, too, matches
/// element names with their prefix (pugixml), so the prefix must be `oms`.
pub const OMS_NS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// OMSimulator's fixed-step co-simulation master ("oms-ma"). Its importer accepts only the
/// names of its own masters here; a system without one has no type and is refused.
pub const OMS_FIXED_STEP_MASTER: &str = "oms-ma";
/// The tolerance its schema requires on `FixedStepMaster`; the fixed-step master does not
/// use it (only its variable-step masters do), so the value is OMSimulator's default.
pub const OMS_RELATIVE_TOLERANCE: f64 = 1e-4;

/// One element per line, two spaces per level, in schema order, so that each component's
/// `source` sits alone on the line a user edits to swap the component.
pub fn to_xml(system: &System) -> String {
    let mut x = String::new();
    // `writeln!` into a String cannot fail.
    let mut line = |depth: usize, text: &str| {
        let _ = writeln!(x, "{}{text}", "  ".repeat(depth));
    };
    line(0, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    line(
        0,
        &format!(
            r#"<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" xmlns:ssv="{SSV_NS}" xmlns:osp="{OSP_NS}" xmlns:oms="{OMS_NS}" version="1.0" name="{}">"#,
            attr(&system.name)
        ),
    );
    line(
        1,
        &format!(
            r#"<ssd:System name="{}" description="{}">"#,
            attr(&system.name),
            attr(&system.description)
        ),
    );
    line(2, "<ssd:Elements>");
    for c in &system.components {
        component(&mut line, c, &system.parameter_set);
    }
    line(2, "</ssd:Elements>");
    line(2, "<ssd:Connections>");
    for c in &system.connections {
        line(
            3,
            &format!(
                r#"<ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                attr(&c.start.0),
                attr(&c.start.1),
                attr(&c.end.0),
                attr(&c.end.1)
            ),
        );
    }
    line(2, "</ssd:Connections>");
    oms_annotation(&mut line, system.step_size);
    line(1, "</ssd:System>");
    line(
        1,
        &format!(
            r#"<ssd:DefaultExperiment startTime="0" stopTime="{}">"#,
            Value::Real(system.stop_time).text()
        ),
    );
    line(2, "<ssd:Annotations>");
    line(3, r#"<ssc:Annotation type="com.opensimulationplatform">"#);
    line(4, "<osp:Algorithm>");
    line(
        5,
        &format!(
            r#"<osp:FixedStepAlgorithm baseStepSize="{}"/>"#,
            Value::Real(system.step_size).text()
        ),
    );
    line(4, "</osp:Algorithm>");
    line(3, "</ssc:Annotation>");
    line(2, "</ssd:Annotations>");
    line(1, "</ssd:DefaultExperiment>");
    line(0, "</ssd:SystemStructureDescription>");
    x
}

/// OMSimulator's vendor annotation on the system: which master runs it, at which step.
///
/// OMSimulator 2.x takes the system's type from this annotation and refuses a system without
/// one. Where it is read: the first `ssc:Annotation` of the system's `ssd:Annotations`, of
/// type `org.openmodelica`, holding `oms:Annotations` / `oms:SimulationInformation` /
/// `oms:FixedStepMaster` (older releases also read the `oms:SimulationInformation` without
/// the `oms:Annotations` wrapper, and warn that it is deprecated). SSP 1.0 puts
/// `ssd:Annotations` last in `ssd:System` and allows any vendor element inside one
/// annotation; the attributes are the three `schema/oms.xsd` requires.
fn oms_annotation(line: &mut impl FnMut(usize, &str), step_size: f64) {
    line(2, "<ssd:Annotations>");
    line(3, r#"<ssc:Annotation type="org.openmodelica">"#);
    line(4, "<oms:Annotations>");
    line(5, "<oms:SimulationInformation>");
    line(
        6,
        &format!(
            r#"<oms:FixedStepMaster description="{OMS_FIXED_STEP_MASTER}" stepSize="{}" relativeTolerance="{}"/>"#,
            Value::Real(step_size).text(),
            Value::Real(OMS_RELATIVE_TOLERANCE).text()
        ),
    );
    line(5, "</oms:SimulationInformation>");
    line(4, "</oms:Annotations>");
    line(3, "</ssc:Annotation>");
    line(2, "</ssd:Annotations>");
}

fn component(line: &mut impl FnMut(usize, &str), c: &Component, set_name: &str) {
    line(
        3,
        &format!(
            r#"<ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            attr(&c.name),
            attr(&c.source)
        ),
    );
    line(4, "<ssd:Connectors>");
    for k in &c.connectors {
        line(
            5,
            &format!(
                r#"<ssd:Connector name="{}" kind="{}"><ssc:Real/></ssd:Connector>"#,
                attr(&k.name),
                k.kind.as_str()
            ),
        );
    }
    line(4, "</ssd:Connectors>");
    if !c.parameters.is_empty() {
        line(4, "<ssd:ParameterBindings>");
        line(5, "<ssd:ParameterBinding>");
        line(6, "<ssd:ParameterValues>");
        line(
            7,
            &format!(
                r#"<ssv:ParameterSet version="1.0" name="{}">"#,
                attr(set_name)
            ),
        );
        line(8, "<ssv:Parameters>");
        for p in &c.parameters {
            line(
                9,
                &format!(
                    r#"<ssv:Parameter name="{}"><ssv:{} value="{}"/></ssv:Parameter>"#,
                    attr(&p.name),
                    p.value.type_name(),
                    p.value.text()
                ),
            );
        }
        line(8, "</ssv:Parameters>");
        line(7, "</ssv:ParameterSet>");
        line(6, "</ssd:ParameterValues>");
        line(5, "</ssd:ParameterBinding>");
        line(4, "</ssd:ParameterBindings>");
    }
    line(3, "</ssd:Component>");
}
