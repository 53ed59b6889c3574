//! The few facts the harness needs from modelDescription.xml: GUID, Co-Simulation model
//! identifier and each ScalarVariable's name, value reference, causality and type element.
//! A small attribute tokenizer (quoted values may hold `>`), not a general XML parser.

#[derive(Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    /// Real, Integer, Boolean, String or Enumeration.
    pub ty: String,
}

#[derive(Debug)]
pub struct ModelDescription {
    pub guid: String,
    pub model_identifier: String,
    pub variables: Vec<Variable>,
}

/// An element's attributes (name, unescaped value) in document order.
type Attributes = Vec<(String, String)>;

/// Attributes of the element starting at `s` (just after `<Name`), and the rest after `>`.
fn attributes(s: &str) -> Result<(Attributes, &str), String> {
    let mut attrs = Vec::new();
    let mut rest = s;
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("/>").or_else(|| rest.strip_prefix('>')) {
            return Ok((attrs, r));
        }
        let eq = rest.find('=').ok_or("attribute without `=`")?;
        let key = rest[..eq].trim().to_string();
        let after = rest[eq + 1..].trim_start();
        let quote = after
            .chars()
            .next()
            .filter(|c| *c == '"' || *c == '\'')
            .ok_or("unquoted attribute value")?;
        let body = &after[1..];
        let end = body.find(quote).ok_or("unterminated attribute value")?;
        attrs.push((key, unescape(&body[..end])));
        rest = &body[end + 1..];
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

fn attr<'a>(a: &'a [(String, String)], k: &str) -> Option<&'a str> {
    a.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str())
}

/// The attributes of the first `<tag ...>` element.
fn element<'a>(xml: &'a str, tag: &str) -> Result<(Attributes, &'a str), String> {
    let open = format!("<{tag}");
    let mut from = 0;
    while let Some(i) = xml[from..].find(&open) {
        let after = &xml[from + i + open.len()..];
        if after.starts_with(|c: char| c.is_whitespace() || c == '>' || c == '/') {
            return attributes(after);
        }
        from += i + open.len();
    }
    Err(format!("no <{tag}> element"))
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let (root, _) = element(xml, "fmiModelDescription")?;
    if attr(&root, "fmiVersion") != Some("2.0") {
        return Err("not an FMI 2.0 model description".into());
    }
    let guid = attr(&root, "guid").ok_or("no guid")?.to_string();
    let (cs, _) = element(xml, "CoSimulation")
        .map_err(|_| "not a Co-Simulation FMU (no <CoSimulation>)".to_string())?;
    let model_identifier = attr(&cs, "modelIdentifier").ok_or("no modelIdentifier")?.to_string();
    let mut variables = Vec::new();
    let mut rest = xml;
    while let Ok((a, after)) = element(rest, "ScalarVariable") {
        let name = attr(&a, "name").ok_or("ScalarVariable without name")?.to_string();
        let vr = attr(&a, "valueReference").ok_or("ScalarVariable without valueReference")?;
        let vr: u32 = vr.parse().map_err(|e| format!("valueReference `{vr}` of {name}: {e}"))?;
        let causality = attr(&a, "causality").unwrap_or("local").to_string();
        let t = after
            .trim_start()
            .strip_prefix('<')
            .ok_or_else(|| format!("{name}: no type element"))?;
        let ty: String = t.chars().take_while(|c| c.is_ascii_alphanumeric()).collect();
        variables.push(Variable { name, vr, causality, ty });
        rest = after;
    }
    if variables.is_empty() {
        return Err("no ScalarVariable".into());
    }
    Ok(ModelDescription { guid, model_identifier, variables })
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g-1}">
  <CoSimulation modelIdentifier="M_id"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="3" description="a > b &amp; c" causality="output">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name='k' valueReference="7" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <ScalarVariable name="l" valueReference="9"><Boolean/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn reads_guid_identifier_and_variables() {
        let md = parse(XML).map_err(|e| e.to_string());
        let md = md.as_ref().map_err(String::as_str);
        assert_eq!(md.map(|m| m.guid.as_str()), Ok("{g-1}"));
        assert_eq!(md.map(|m| m.model_identifier.as_str()), Ok("M_id"));
        let vars = md.map(|m| &m.variables[..]).unwrap_or(&[]);
        assert_eq!(vars.len(), 3);
        assert_eq!(
            vars[0],
            Variable { name: "x".into(), vr: 3, causality: "output".into(), ty: "Real".into() }
        );
        assert_eq!(
            vars[1],
            Variable {
                name: "k".into(),
                vr: 7,
                causality: "parameter".into(),
                ty: "Integer".into()
            }
        );
        assert_eq!(vars[2].causality, "local");
        assert_eq!(vars[2].ty, "Boolean");
    }

    #[test]
    fn rejects_fmi3_and_model_exchange_only() {
        assert!(parse(&XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")).is_err());
        assert!(parse(&XML.replace("CoSimulation", "ModelExchange")).is_err());
    }
}
