#include "topocover/report/html.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <fmt/core.h>

namespace topocover::report {

std::string Escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ScriptSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '<' && k + 1 < text.size() && text[k + 1] == '/') {
      out += "<\\/";
      ++k;
    } else {
      out += text[k];
    }
  }
  return out;
}

std::string Base64(std::span<const std::uint8_t> bytes) {
  using namespace boost::archive::iterators;
  using It = base64_from_binary<transform_width<const std::uint8_t*, 6, 8>>;
  std::string out(It(bytes.data()), It(bytes.data() + bytes.size()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string DataUri(std::string_view mime, std::span<const std::uint8_t> bytes) {
  return "data:" + std::string(mime) + ";base64," + Base64(bytes);
}

std::string FigureHtml(const ImageFigure& f) {
  std::string html = fmt::format("<figure data-figure=\"{}\"><img src=\"{}\" alt=\"{}\">",
                                 Escape(f.id), Escape(f.src), Escape(f.alt));
  if (!f.legend.empty()) {
    html += "<ul class=\"legend\">";
    for (const LegendEntry& e : f.legend) {
      html +=
          fmt::format("<li><span class=\"swatch\" style=\"background:{}\"></span>{}</li>",
                      Escape(e.colour), Escape(e.label));
    }
    html += "</ul>";
  }
  html += "<figcaption>" + Escape(f.caption);
  if (!f.link.empty()) html += fmt::format(" (<a href=\"{0}\">{0}</a>)", Escape(f.link));
  return html + "</figcaption></figure>\n";
}

std::string NumberHtml(std::string_view key, std::optional<double> value,
                       std::string_view text) {
  return fmt::format(
      "<span data-key=\"{}\"{}>{}</span>", Escape(key),
      value ? fmt::format(" data-value=\"{:.17g}\"", *value) : std::string(), text);
}

std::string TableRow(std::string_view label, std::string_view cell_html) {
  return fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", Escape(label), cell_html);
}

std::string PageStart(std::string_view title) {
  return fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      "<title>{}</title><style>\n"
      "body{{font-family:'DejaVu Sans',sans-serif;margin:1.5em 2em;color:#222;"
      "max-width:1400px}}\n"
      "h1{{font-size:1.5em}} h2{{font-size:1.2em;margin-top:1.6em;border-bottom:1px "
      "solid #ddd}}\n"
      "table{{border-collapse:collapse}} td,th{{padding:3px 12px;text-align:left;"
      "vertical-align:top}} th{{font-weight:normal;color:#555}}\n"
      "td{{font-variant-numeric:tabular-nums}}\n"
      ".figures{{display:flex;flex-wrap:wrap;gap:18px;align-items:flex-start}}\n"
      "figure{{margin:0;width:640px;max-width:100%}} figure img{{width:100%;border:1px "
      "solid #ccc}}\n"
      "figcaption{{font-size:.9em;color:#444;margin-top:4px}}\n"
      "ul.legend{{list-style:none;padding:0;margin:4px 0;font-size:.85em;display:flex;"
      "flex-wrap:wrap;gap:4px 14px}}\n"
      ".swatch{{display:inline-block;width:14px;height:14px;margin-right:5px;"
      "border:1px solid #888;vertical-align:-2px}}\n"
      "figure.chart{{width:900px;margin-top:12px}}\n"
      "</style></head><body>\n",
      Escape(title));
}

std::string PageEnd() {
  return "<script>document.body.dataset.ready = \"1\";</script>\n</body></html>\n";
}

}  // namespace topocover::report
