// CSV files read by column name, with fast-cpp-csv-parser (Debian's libfccp-dev): a
// header line is required; columns may come in any order; columns not asked for are
// ignored; a missing required column is an error that names it. Fields may be quoted
// ("..." with "" for a quote); spaces and tabs around fields are trimmed.
#pragma once

#include "topocover/core/error.h"

#include <optional>
#include <string>
#include <vector>

namespace topocover {

struct CsvColumn {
  std::string name;
  bool required = true;
};

struct CsvTable {
  std::string source;
  std::vector<CsvColumn> columns;  // as asked for
  std::vector<bool> present;       // per column: in the file's header
  // Per row: the fields in the order of `columns` ("" for an absent column).
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // per row: its 1-based line in the file

  // The field as a finite real: all of it a number ("12abc", "nan", "" are errors
  // naming the file, line and column).
  Result<double> Number(std::size_t row, std::size_t column) const;
  // The first `count` columns of a row as finite reals (errors as Number's).
  Result<std::vector<double>> Numbers(std::size_t row, std::size_t count) const;
  // The same, nullopt for an empty field.
  Result<std::optional<double>> OptionalNumber(std::size_t row, std::size_t column) const;
};

// At most 16 columns.
Result<CsvTable> ReadCsvColumns(const std::string& path,
                                const std::vector<CsvColumn>& columns);

}  // namespace topocover
