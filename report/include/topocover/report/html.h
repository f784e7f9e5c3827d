// The pieces of a self-contained HTML page (one offline file: images inlined, no
// network): text escaped, bytes in Base64, captioned figures with legends, rows of
// numbers that name the JSON key they show (so a test can check every number on a
// page against the file it came from).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace topocover::report {

// `text` for HTML text or a quoted attribute: & < > " ' replaced.
std::string Escape(std::string_view text);
// Text to place inside a <script> element: "</" would end it early.
std::string ScriptSafe(std::string_view text);
// Base64 of bytes (RFC 4648, padded).
std::string Base64(std::span<const std::uint8_t> bytes);
// A data: URI of bytes of the given MIME type ("image/png").
std::string DataUri(std::string_view mime, std::span<const std::uint8_t> bytes);

// One swatch of a legend: a CSS colour ("#d62728", "rgb(...)", or a CSS gradient
// for a scale) and what it means.
struct LegendEntry {
  std::string colour;
  std::string label;
};

struct ImageFigure {
  std::string id;   // the figure's data-figure attribute (unique on the page)
  std::string src;  // a data: URI (inlined) or a file name beside the page
  std::string alt;
  std::string caption;  // what the image shows, in a sentence or two
  std::vector<LegendEntry> legend;
  std::string link;  // the file the image was also written to; empty: none
};

// <figure data-figure=ID> with the image, its legend and its caption.
std::string FigureHtml(const ImageFigure& figure);

// A number as shown on a page, in an element that names its key in the page's JSON
// (a nested key as "a.b", an array's element as "a.0") and, as data-value, the
// number as the JSON holds it (none: the JSON holds null, and `text` says so).
// `text` is HTML.
std::string NumberHtml(std::string_view key, std::optional<double> value,
                       std::string_view text);

// A table row <tr><th>label</th><td>cell</td></tr>; `cell_html` is HTML.
std::string TableRow(std::string_view label, std::string_view cell_html);

// The page up to its <body> (title, character set, the house style), and its end,
// which marks the body data-ready="1" once every script has run.
std::string PageStart(std::string_view title);
std::string PageEnd();

}  // namespace topocover::report
