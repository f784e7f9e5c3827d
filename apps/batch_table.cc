// The folders of batches as one table (topocover batch merge).
#include "topocover/core/json_text.h"
#include "topocover/core/text_file.h"

#include "batch.h"

#include <filesystem>
#include <map>
#include <set>

namespace topocover::cli {

namespace fs = std::filesystem;

std::string BatchTable::Csv() const {
  auto field = [](const nlohmann::json& v) -> std::string {
    if (v.is_null()) return "";
    std::string s = v.is_string() ? v.get<std::string>() : JsonText(v);
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  auto line = [&](const std::vector<nlohmann::json>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c) out += ',';
      out += field(cells[c]);
    }
    out += '\n';
  };
  line(std::vector<nlohmann::json>(columns.begin(), columns.end()));
  for (const auto& row : rows) line(row);
  return out;
}

nlohmann::json BatchTable::ToJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json o = nlohmann::json::object();
    for (std::size_t c = 0; c < columns.size(); ++c) o[columns[c]] = row[c];
    out.push_back(std::move(o));
  }
  return out;
}

Result<BatchTable> MergeBatchFolders(const std::vector<std::string>& dirs) {
  std::map<std::string, nlohmann::json> records;  // by id
  for (const std::string& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) return Error{"not a batch folder", d};
    for (const fs::directory_entry& e : fs::directory_iterator(d, ec)) {
      for (const char* name : {"run.done.json", "run.failed.json"}) {
        const fs::path file = e.path() / name;
        if (!fs::exists(file)) continue;
        Result<std::string> text = ReadTextFile(file.string(), "a batch run's record");
        if (!text) return text.error();
        nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
        if (j.is_discarded() || !j.is_object() || !j.contains("id"))
          return Error{"not a batch run's record", file.string()};
        const std::string id = j["id"].is_string() ? j["id"].get<std::string>() : "";
        if (id.empty())
          return Error{"a batch run's record without its id", file.string()};
        records[id] = std::move(j);
        break;  // done wins over a failure before it
      }
    }
    if (ec) return Error{"cannot list: " + ec.message(), d};
  }
  BatchTable t;
  t.columns = {"id", "kind", "status", "seconds", "error"};
  std::set<std::string> option_keys, summary_keys;
  for (const auto& [id, j] : records) {
    const nlohmann::json options = j.value("options", nlohmann::json::object());
    const nlohmann::json summary = j.value("summary", nlohmann::json::object());
    for (const auto& [k, v] : options.items()) option_keys.insert(k);
    for (const auto& [k, v] : summary.items())
      if (v.is_primitive() && !v.is_null()) summary_keys.insert(k);
  }
  for (const std::string& k : option_keys) t.columns.push_back("option." + k);
  for (const std::string& k : summary_keys) t.columns.push_back(k);
  for (const auto& [id, j] : records) {
    std::vector<nlohmann::json> row;
    row.push_back(id);
    row.push_back(j.value("kind", ""));
    row.push_back(j.value("status", ""));
    row.push_back(j.value("seconds", nlohmann::json(nullptr)));
    row.push_back(j.value("error", nlohmann::json(nullptr)));
    const nlohmann::json options = j.value("options", nlohmann::json::object());
    const nlohmann::json summary = j.value("summary", nlohmann::json::object());
    for (const std::string& k : option_keys)
      row.push_back(options.contains(k) ? options[k] : nlohmann::json(nullptr));
    for (const std::string& k : summary_keys) {
      const bool has = summary.contains(k) && summary[k].is_primitive();
      row.push_back(has ? summary[k] : nlohmann::json(nullptr));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace topocover::cli
