#include "topocover/core/csv_table.h"

// The parser's error path copies file names with strncpy, which GCC flags when it
// inlines it here; the library truncates on purpose.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#define CSV_IO_NO_THREAD
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include <array>
#include <charconv>
#include <cmath>
#include <tuple>
#include <utility>

namespace topocover {
namespace {

template <std::size_t N, std::size_t... I>
Result<CsvTable> ReadN(const std::string& path, const std::vector<CsvColumn>& columns,
                       std::index_sequence<I...>) {
  CsvTable t;
  t.source = path;
  t.columns = columns;
  try {
    io::CSVReader<N, io::trim_chars<' ', '\t'>, io::double_quote_escape<',', '"'>> in(
        path);
    in.read_header(static_cast<io::ignore_column>(io::ignore_extra_column |
                                                  io::ignore_missing_column),
                   columns[I].name...);
    for (const CsvColumn& c : columns) {
      const bool has = in.has_column(c.name);
      if (!has && c.required) {
        return Error{"the header has no column '" + c.name + "'", path, 1};
      }
      t.present.push_back(has);
    }
    std::array<std::string, N> f;
    for (;;) {
      f.fill(std::string());
      if (!in.read_row(f[I]...)) break;
      t.rows.emplace_back(f.begin(), f.end());
      t.lines.push_back(static_cast<int>(in.get_file_line()));
    }
  } catch (const io::error::can_not_open_file&) {
    return Error{"cannot open", path};
  } catch (const io::error::header_missing&) {
    return Error{"empty: a header line naming the columns is required", path};
  } catch (const io::error::base& e) {
    // The library's message names the file, the line and the column.
    return Error{e.what(), ""};
  }
  return t;
}

template <std::size_t... N>
Result<CsvTable> Dispatch(const std::string& path, const std::vector<CsvColumn>& columns,
                          std::index_sequence<N...>) {
  Result<CsvTable> out = Error{"at most 16 columns", path};
  (void)((columns.size() == N + 1
              ? (out = ReadN<N + 1>(path, columns, std::make_index_sequence<N + 1>{}),
                 true)
              : false) ||
         ...);
  return out;
}

}  // namespace

Result<std::optional<double>> CsvTable::OptionalNumber(std::size_t row,
                                                       std::size_t column) const {
  const std::string& s = rows[row][column];
  if (s.empty()) return std::optional<double>();
  const char* first = s.data();
  const char* last = first + s.size();
  if (*first == '+') ++first;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
    return Error{"column '" + columns[column].name +
                     "': expected a finite number, got '" + s + "'",
                 source, lines[row]};
  }
  return std::optional<double>(v);
}

Result<double> CsvTable::Number(std::size_t row, std::size_t column) const {
  Result<std::optional<double>> v = OptionalNumber(row, column);
  if (!v) return v.error();
  if (!*v) {
    return Error{"column '" + columns[column].name + "': expected a number, got nothing",
                 source, lines[row]};
  }
  return **v;
}

Result<std::vector<double>> CsvTable::Numbers(std::size_t row, std::size_t count) const {
  std::vector<double> out;
  out.reserve(count);
  for (std::size_t c = 0; c < count; ++c) {
    Result<double> v = Number(row, c);
    if (!v) return v.error();
    out.push_back(*v);
  }
  return out;
}

Result<CsvTable> ReadCsvColumns(const std::string& path,
                                const std::vector<CsvColumn>& columns) {
  if (columns.empty()) return Error{"no columns asked for", path};
  return Dispatch(path, columns, std::make_index_sequence<16>{});
}

}  // namespace topocover
