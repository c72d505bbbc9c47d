//! The report page: what it holds (inputs, summary, plots, tables, attached files) and how it is written
//! as one HTML document with inline CSS and embedded images, fetching nothing.

use super::text::{base64, escape};

/// A table: a title, an optional note, a header and rows of display text.
#[derive(Debug, Clone, Default)]
pub struct Table {
    pub title: String,
    pub note: Option<String>,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// Shown folded in a `<details>` element (for long tables).
    pub folded: bool,
    /// CSS class of the table ("pairs" for quantity-value tables), or empty.
    pub class: &'static str,
}

impl Table {
    /// A two-column table of quantity and value.
    pub fn pairs(title: &str, rows: Vec<(String, String)>) -> Self {
        Self {
            class: "pairs",
            title: title.into(),
            header: vec!["Quantity".into(), "Value".into()],
            rows: rows.into_iter().map(|(k, v)| vec![k, v]).collect(),
            ..Self::default()
        }
    }
}

/// An image embedded as a `data:` URL.
#[derive(Debug, Clone)]
pub struct Plot {
    pub caption: String,
    /// The file it came from, or where it was made from.
    pub source: String,
    pub mime: &'static str,
    pub data: Vec<u8>,
}

/// A file attached to the page as a download link with a `data:` URL (e.g. a KML for Google Earth).
#[derive(Debug, Clone)]
pub struct Attachment {
    pub name: String,
    pub mime: &'static str,
    pub data: Vec<u8>,
    pub description: String,
}

/// The mission (or engine) file found on disk.
#[derive(Debug, Clone)]
pub struct InputFile {
    pub path: String,
    pub text: String,
    /// What comparing its SHA-256 with the recorded one showed.
    pub check: String,
}

/// Everything the report shows.
#[derive(Debug, Clone, Default)]
pub struct Page {
    /// The mission (or engine) name.
    pub title: String,
    /// What kind of output folder, in words ("single flight (apogee fly)").
    pub kind: String,
    pub folder: String,
    /// The inputs that produced the results: versions, seed, mission hash and path.
    pub inputs: Vec<(String, String)>,
    pub input_file: Option<InputFile>,
    /// Points to read first (warnings, failed flights, a changed mission file).
    pub notes: Vec<String>,
    pub summary: Vec<Table>,
    pub plots: Vec<Plot>,
    pub tables: Vec<Table>,
    pub attachments: Vec<Attachment>,
    /// Other files of the folder, listed by name.
    pub other_files: Vec<String>,
    pub generated: String,
}

const CSS: &str = r#"
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #111; background: #fff;
  margin: 0 auto; max-width: 1100px; padding: 1.5em 2em 3em; line-height: 1.4; font-size: 15px; }
h1 { font-size: 1.7em; margin: 0 0 0.2em; }
h2 { font-size: 1.3em; border-bottom: 2px solid #333; padding-bottom: 0.15em; margin-top: 1.8em; }
h3 { font-size: 1.05em; margin: 1.3em 0 0.4em; }
.kind { font-size: 1.05em; color: #333; margin: 0 0 1em; }
.note { margin: 0.3em 0 0.6em; color: #333; font-size: 0.92em; }
ul.notes { border-left: 4px solid #b8860b; background: #fff8e1; padding: 0.6em 1em 0.6em 2em; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; margin: 0.3em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #999; padding: 0.2em 0.55em; text-align: left; vertical-align: top; }
td.n { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
th { background: #e8e8e8; }
tbody tr:nth-child(even) { background: #f5f5f5; }
table.inputs th { width: 14em; }
table.pairs td:last-child { text-align: left; }
table.pairs td:first-child { min-width: 17em; }
code, pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.88em; }
pre { background: #f4f4f4; border: 1px solid #ccc; padding: 0.7em; overflow-x: auto; white-space: pre-wrap; }
details { margin: 0.4em 0 1em; }
summary { cursor: pointer; font-weight: bold; }
figure { margin: 1em 0 1.6em; page-break-inside: avoid; break-inside: avoid; }
figure img { max-width: 100%; height: auto; border: 1px solid #ccc; }
figcaption { font-size: 0.9em; color: #333; margin-top: 0.25em; }
footer { margin-top: 3em; font-size: 0.85em; color: #444; border-top: 1px solid #999; padding-top: 0.5em; }
@media print {
  body { max-width: none; padding: 0; font-size: 11pt; }
  table { font-size: 8pt; }
  h2 { page-break-after: avoid; break-after: avoid; }
  table, figure { page-break-inside: avoid; break-inside: avoid; }
  .scroll { overflow: visible; }
  tbody tr:nth-child(even) { background: none; }
  a[download] { text-decoration: none; color: #111; }
}
"#;

fn is_numeric(s: &str) -> bool {
    !s.is_empty() && s.trim().parse::<f64>().is_ok()
}

fn table_html(t: &Table, out: &mut String) {
    let mut body = String::new();
    if t.class.is_empty() {
        body.push_str("<div class=\"scroll\"><table>\n<thead><tr>");
    } else {
        body.push_str(&format!(
            "<div class=\"scroll\"><table class=\"{}\">\n<thead><tr>",
            t.class
        ));
    }
    for h in &t.header {
        body.push_str(&format!("<th>{}</th>", escape(h)));
    }
    body.push_str("</tr></thead>\n<tbody>\n");
    for r in &t.rows {
        body.push_str("<tr>");
        for c in r {
            if is_numeric(c) {
                body.push_str(&format!("<td class=\"n\">{}</td>", escape(c)));
            } else {
                body.push_str(&format!("<td>{}</td>", escape(c)));
            }
        }
        body.push_str("</tr>\n");
    }
    body.push_str("</tbody></table></div>\n");
    let note = t
        .note
        .as_ref()
        .map(|n| format!("<p class=\"note\">{}</p>\n", escape(n)))
        .unwrap_or_default();
    if t.folded {
        out.push_str(&format!(
            "<details>\n<summary>{} ({} rows)</summary>\n{note}{body}</details>\n",
            escape(&t.title),
            t.rows.len()
        ));
    } else {
        if !t.title.is_empty() {
            out.push_str(&format!("<h3>{}</h3>\n", escape(&t.title)));
        }
        out.push_str(&note);
        out.push_str(&body);
    }
}

impl Page {
    /// The whole HTML document.
    pub fn to_html(&self) -> String {
        let mut h = String::with_capacity(
            64 * 1024
                + self
                    .plots
                    .iter()
                    .map(|p| p.data.len() * 4 / 3)
                    .sum::<usize>()
                + self
                    .attachments
                    .iter()
                    .map(|a| a.data.len() * 4 / 3)
                    .sum::<usize>(),
        );
        h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
        h.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
        h.push_str(&format!(
            "<title>{} — apogee report</title>\n<style>{CSS}</style>\n</head>\n<body>\n",
            escape(&self.title)
        ));
        h.push_str(&format!(
            "<header>\n<h1>{}</h1>\n<p class=\"kind\">{} — folder <code>{}</code></p>\n</header>\n",
            escape(&self.title),
            escape(&self.kind),
            escape(&self.folder)
        ));
        self.inputs_html(&mut h);
        if !self.notes.is_empty() {
            h.push_str("<ul class=\"notes\">\n");
            for n in &self.notes {
                h.push_str(&format!("<li>{}</li>\n", escape(n)));
            }
            h.push_str("</ul>\n");
        }
        h.push_str("<section id=\"summary\">\n<h2>2. Summary</h2>\n");
        for t in &self.summary {
            table_html(t, &mut h);
        }
        h.push_str("</section>\n");
        self.plots_html(&mut h);
        h.push_str("<section id=\"tables\">\n<h2>4. Tables</h2>\n");
        if self.tables.is_empty() {
            h.push_str("<p>No tables for this kind of output.</p>\n");
        }
        for t in &self.tables {
            table_html(t, &mut h);
        }
        h.push_str("</section>\n");
        self.files_html(&mut h);
        h.push_str(&format!(
            "<footer>Written by apogee {} on {}. This file is self-contained: it needs no network \
             and no other file.</footer>\n</body>\n</html>\n",
            escape(env!("CARGO_PKG_VERSION")),
            escape(&self.generated)
        ));
        h
    }

    fn inputs_html(&self, h: &mut String) {
        h.push_str("<section id=\"inputs\">\n<h2>1. Inputs</h2>\n");
        h.push_str("<table class=\"inputs\"><tbody>\n");
        for (k, v) in &self.inputs {
            h.push_str(&format!(
                "<tr><th>{}</th><td>{}</td></tr>\n",
                escape(k),
                escape(v)
            ));
        }
        h.push_str("</tbody></table>\n");
        if let Some(f) = &self.input_file {
            h.push_str(&format!(
                "<p class=\"note\">{}</p>\n<details>\n<summary>Mission file <code>{}</code></summary>\n<pre>{}</pre>\n</details>\n",
                escape(&f.check),
                escape(&f.path),
                escape(&f.text)
            ));
        }
        h.push_str("</section>\n");
    }

    fn plots_html(&self, h: &mut String) {
        h.push_str("<section id=\"plots\">\n<h2>3. Plots</h2>\n");
        if self.plots.is_empty() {
            h.push_str("<p>No plots in this folder.</p>\n");
        }
        for (i, p) in self.plots.iter().enumerate() {
            h.push_str(&format!(
                "<figure id=\"plot-{}\">\n<img src=\"data:{};base64,{}\" alt=\"{}\">\n\
                 <figcaption>Figure {}: {} <span class=\"note\">({})</span></figcaption>\n</figure>\n",
                i + 1,
                p.mime,
                base64(&p.data),
                escape(&p.caption),
                i + 1,
                escape(&p.caption),
                escape(&p.source)
            ));
        }
        h.push_str("</section>\n");
    }

    fn files_html(&self, h: &mut String) {
        if self.attachments.is_empty() && self.other_files.is_empty() {
            return;
        }
        h.push_str("<section id=\"files\">\n<h2>5. Files</h2>\n");
        if !self.attachments.is_empty() {
            h.push_str("<p>Attached to this report (the link saves the file):</p>\n<ul>\n");
            for a in &self.attachments {
                h.push_str(&format!(
                    "<li><a download=\"{}\" href=\"data:{};base64,{}\">{}</a> — {}</li>\n",
                    escape(&a.name),
                    a.mime,
                    base64(&a.data),
                    escape(&a.name),
                    escape(&a.description)
                ));
            }
            h.push_str("</ul>\n");
        }
        if !self.other_files.is_empty() {
            h.push_str(&format!(
                "<p>Other files of the folder (not embedded): {}.</p>\n",
                self.other_files
                    .iter()
                    .map(|f| format!("<code>{}</code>", escape(f)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        h.push_str("</section>\n");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_escapes_everything_it_is_given() {
        let page = Page {
            title: "<script>alert(1)</script>".into(),
            kind: "fly".into(),
            folder: "out/\"x\"".into(),
            inputs: vec![("seed".into(), "1 & 2".into())],
            summary: vec![Table::pairs(
                "Key <figures>",
                vec![("apogee".into(), "2000".into())],
            )],
            ..Page::default()
        };
        let h = page.to_html();
        assert!(!h.contains("<script>"), "{h}");
        assert!(h.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
        assert!(h.contains("1 &amp; 2"));
        assert!(h.contains("Key &lt;figures&gt;"));
        assert!(h.contains("<td class=\"n\">2000</td>"));
        assert!(!h.contains("http://") && !h.contains("https://"));
    }

    #[test]
    fn plots_are_data_urls() {
        let page = Page {
            plots: vec![Plot {
                caption: "Thrust".into(),
                source: "thrust.svg".into(),
                mime: "image/svg+xml",
                data: b"<svg/>".to_vec(),
            }],
            ..Page::default()
        };
        let h = page.to_html();
        assert!(
            h.contains("src=\"data:image/svg+xml;base64,PHN2Zy8+\""),
            "{h}"
        );
    }
}
