#include "topocover/environment/environment_format.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace topocover {
namespace {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

std::vector<Token> Tokenize(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() &&
           (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r'))
      ++pos;
    if (pos >= line.size()) break;
    const std::size_t begin = pos;
    while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t' &&
           line[pos] != '\r')
      ++pos;
    tokens.push_back({line.substr(begin, pos - begin), static_cast<int>(begin) + 1});
  }
  return tokens;
}

class Parser {
 public:
  explicit Parser(const std::string& source) { env_.source = source; }

  Result<Environment> Parse(std::string_view text) {
    int line_number = 0;
    std::size_t pos = 0;
    // Lines end in LF, CR LF or a lone CR (old Mac files).
    while (pos <= text.size()) {
      std::size_t end = text.find_first_of("\r\n", pos);
      if (end == std::string_view::npos) end = text.size();
      const std::size_t next =
          end +
          (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
      std::string_view line = text.substr(pos, end - pos);
      ++line_number;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
        line = line.substr(0, hash);
      }
      if (auto error = ParseLine(line_number, line)) return *error;
      if (end == text.size()) break;
      pos = next;
    }
    if (env_.unit == LengthUnit::kMillimetres && env_.size_line == 0) {
      return Error{
          "'units mm' needs a 'size W H' statement in millimetres (there is no "
          "default size in mm)",
          env_.source, units_line_, 1};
    }
    return env_;
  }

 private:
  std::optional<Error> Fail(int line, int column, std::string message) const {
    return Error{std::move(message), env_.source, line, column};
  }

  static constexpr double kMaxCoordinate = 1e9;
  // Parses token `t` as a finite real number within +-kMaxCoordinate.
  std::optional<Error> Number(int line, const Token& t, const char* what,
                              double* out) const {
    const char* first = t.text.data();
    const char* last = first + t.text.size();
    if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
    auto [ptr, ec] = std::from_chars(first, last, *out);
    if (ec != std::errc() || ptr != last || !std::isfinite(*out)) {
      return Fail(line, t.column,
                  "expected a number for " + std::string(what) + ", got '" +
                      std::string(t.text) + "'");
    }
    // No world is a billion of its units across: such a value is a typing error, and
    // read on it would pass unseen (a shape far outside the world).
    if (std::abs(*out) > kMaxCoordinate) {
      return Fail(line, t.column,
                  "expected a number from -1e9 to 1e9 for " + std::string(what) +
                      ", got '" + std::string(t.text) + "'");
    }
    return std::nullopt;
  }

  std::optional<Error> Arity(int line, const std::vector<Token>& tokens, std::size_t want,
                             const char* usage) const {
    const std::size_t got = tokens.size() - 1;
    if (got == want) return std::nullopt;
    const int column =
        got > want ? tokens[want + 1].column
                   : tokens.back().column + static_cast<int>(tokens.back().text.size());
    // Appends rather than operator+ chains: GCC 12 warns falsely (-Wrestrict) on those.
    std::string message = "'";
    message.append(tokens[0].text).append("' takes ").append(std::to_string(want));
    message.append(" arguments (")
        .append(usage)
        .append("), got ")
        .append(std::to_string(got));
    return Fail(line, column, std::move(message));
  }

  std::optional<Error> ParseLine(int line, std::string_view text) {
    const std::vector<Token> tokens = Tokenize(text);
    if (tokens.empty()) return std::nullopt;
    const std::string_view keyword = tokens[0].text;
    if (keyword == "units") return ParseUnits(line, tokens);
    if (keyword == "size") return ParseSize(line, tokens);
    if (keyword == "line") return ParseShapeLine(line, tokens);
    if (keyword == "circle") return ParseCircle(line, tokens);
    if (keyword == "start") return ParseStart(line, tokens);
    if (keyword == "origin") return ParseOrigin(line, tokens);
    if (keyword == "wall") return ParseWall(line, tokens);
    return Fail(line, tokens[0].column,
                "unknown keyword '" + std::string(keyword) +
                    "' (expected size, line, circle, start, origin, wall or units)");
  }

  std::optional<Error> ParseUnits(int line, const std::vector<Token>& t) {
    if (auto e = Arity(line, t, 1, "units mm|cells")) return e;
    if (units_line_ != 0) {
      return Fail(
          line, t[0].column,
          "'units' given twice (first on line " + std::to_string(units_line_) + ")");
    }
    if (statements_ > 0) {
      return Fail(line, t[0].column, "'units' must come before every other statement");
    }
    if (t[1].text == "mm") {
      env_.unit = LengthUnit::kMillimetres;
    } else if (t[1].text == "cells") {
      env_.unit = LengthUnit::kCells;
    } else {
      return Fail(
          line, t[1].column,
          "expected 'mm' or 'cells' after 'units', got '" + std::string(t[1].text) + "'");
    }
    units_line_ = line;
    return std::nullopt;
  }

  std::optional<Error> ParseSize(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 2, "size W H")) return e;
    if (env_.size_line != 0) {
      return Fail(
          line, t[0].column,
          "'size' given twice (first on line " + std::to_string(env_.size_line) + ")");
    }
    if (!env_.shapes.empty() || env_.start) {
      return Fail(line, t[0].column, "'size' must come before shapes and 'start'");
    }
    double dims[2];
    for (int k = 0; k < 2; ++k) {
      const Token& tok = t[1 + k];
      if (auto e = Number(line, tok, k == 0 ? "the width" : "the height", &dims[k]))
        return e;
      if (env_.unit == LengthUnit::kCells) {
        if (dims[k] != std::floor(dims[k])) {
          return Fail(
              line, tok.column,
              "expected a whole number of cells, got '" + std::string(tok.text) + "'");
        }
        if (dims[k] < 1 || dims[k] > kMaxGridSideCells) {
          return Fail(line, tok.column,
                      "grid side must be between 1 and " +
                          std::to_string(kMaxGridSideCells) + " cells, got '" +
                          std::string(tok.text) + "'");
        }
      } else if (dims[k] <= 0) {
        return Fail(line, tok.column,
                    "size must be positive, got '" + std::string(tok.text) + "'");
      }
    }
    env_.width = dims[0];
    env_.height = dims[1];
    env_.size_line = line;
    return std::nullopt;
  }

  std::optional<Error> ParseShapeLine(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 4, "line x0 y0 x1 y1")) return e;
    static const char* kNames[] = {"x0", "y0", "x1", "y1"};
    double v[4];
    for (int k = 0; k < 4; ++k) {
      if (auto e = Number(line, t[1 + k], kNames[k], &v[k])) return e;
    }
    env_.shapes.push_back(LineShape{v[0], v[1], v[2], v[3]});
    return std::nullopt;
  }

  std::optional<Error> ParseCircle(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 3, "circle cx cy r")) return e;
    static const char* kNames[] = {"cx", "cy", "the radius r"};
    double v[3];
    for (int k = 0; k < 3; ++k) {
      if (auto e = Number(line, t[1 + k], kNames[k], &v[k])) return e;
    }
    if (v[2] < 0) {
      return Fail(
          line, t[3].column,
          "the radius must not be negative, got '" + std::string(t[3].text) + "'");
    }
    env_.shapes.push_back(CircleShape{v[0], v[1], v[2]});
    return std::nullopt;
  }

  std::optional<Error> ParseStart(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 3, "start x y H")) return e;
    if (env_.start_line != 0) {
      return Fail(
          line, t[0].column,
          "'start' given twice (first on line " + std::to_string(env_.start_line) + ")");
    }
    StartSpec s;
    if (auto e = Number(line, t[1], "x", &s.x)) return e;
    if (auto e = Number(line, t[2], "y", &s.y)) return e;
    const std::optional<Heading> heading = HeadingFromString(t[3].text);
    if (!heading) {
      return Fail(
          line, t[3].column,
          "expected a heading N, E, S or W, got '" + std::string(t[3].text) + "'");
    }
    s.heading = *heading;
    env_.start = s;
    env_.start_line = line;
    return std::nullopt;
  }

  std::optional<Error> ParseOrigin(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 2, "origin X Y")) return e;
    if (origin_line_ != 0) {
      return Fail(
          line, t[0].column,
          "'origin' given twice (first on line " + std::to_string(origin_line_) + ")");
    }
    Point2d o;
    if (auto e = Number(line, t[1], "X", &o.x)) return e;
    if (auto e = Number(line, t[2], "Y", &o.y)) return e;
    env_.origin = o;
    origin_line_ = line;
    return std::nullopt;
  }

  std::optional<Error> ParseWall(int line, const std::vector<Token>& t) {
    ++statements_;
    if (auto e = Arity(line, t, 1, "wall W")) return e;
    if (wall_line_ != 0) {
      return Fail(
          line, t[0].column,
          "'wall' given twice (first on line " + std::to_string(wall_line_) + ")");
    }
    double w = 0;
    if (auto e = Number(line, t[1], "the wall thickness W", &w)) return e;
    if (w < 0) {
      return Fail(line, t[1].column,
                  "the wall thickness must not be negative, got '" +
                      std::string(t[1].text) + "'");
    }
    env_.wall = w;
    wall_line_ = line;
    return std::nullopt;
  }

  Environment env_;
  int wall_line_ = 0;
  int origin_line_ = 0;
  int units_line_ = 0;
  int statements_ = 0;
};

}  // namespace

Result<Environment> ParseEnvironment(std::string_view text, const std::string& source) {
  return Parser(source).Parse(text);
}

Result<Environment> LoadEnvironmentFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open environment file", path};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{"cannot read environment file", path};
  return ParseEnvironment(text.str(), path);
}

}  // namespace topocover
