// Shared conventions of the topocover subcommands.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

namespace topocover::cli {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure =
    1;  // the job ran but failed, or output could not be written
inline constexpr int kExitBadInput = 2;  // bad usage, or an input file that is wrong

// A flag's value given by name and stored as the named value (an enum or an
// integer): `->transform(Choice<Detector>({{"topocover", kTopocover}, ...}))`. A name
// not in the list is refused with "expected a, b or c, got 'x'".
template <class T>
CLI::Validator Choice(std::vector<std::pair<std::string, T>> choices) {
  std::string expected, names;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    expected += (k == 0                    ? ""
                 : k + 1 == choices.size() ? " or "
                                           : ", ") +
                choices[k].first;
    names += (k == 0 ? "" : "|") + choices[k].first;
  }
  return CLI::Validator(
      [choices, expected](std::string& value) -> std::string {
        for (const auto& [name, v] : choices) {
          if (value == name) {
            value = std::to_string(static_cast<long long>(v));
            return {};
          }
        }
        return "expected " + expected + ", got '" + value + "'";
      },
      names);
}

// A seed (an unsigned 64-bit integer): `->check(Seed())`. A sign, a fraction or a
// value past 2^64 - 1 is refused with "a seed is a whole number from 0 to
// 18446744073709551615, got 'x'" (CLI11 alone would wrap -1 round to 2^64 - 1).
inline CLI::Validator Seed() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const bool digits = !value.empty() && value.size() <= 20 &&
                            value.find_first_not_of("0123456789") == std::string::npos;
        if (digits && (value.size() < 20 || value <= "18446744073709551615")) return {};
        return "a seed is a whole number from 0 to 18446744073709551615, got '" + value +
               "'";
      },
      "SEED");
}

// Each subcommand registers itself on `app` and returns a runner, called after
// parsing when the subcommand was chosen; the runner returns the exit code.
using Runner = std::function<int()>;
Runner AddSimCommand(CLI::App& app);
Runner AddCompareCommand(CLI::App& app);
Runner AddCalibrateCommand(CLI::App& app);
Runner AddEmulateCommand(CLI::App& app);
Runner AddKheperaCommand(CLI::App& app);
Runner AddMetricsCommand(CLI::App& app);
Runner AddEvaluateCommand(CLI::App& app);
Runner AddViewCommand(CLI::App& app);
Runner AddEditCommand(CLI::App& app);
Runner AddEnvCommand(CLI::App& app);
Runner AddBatchCommand(CLI::App& app);
Runner AddLandmarksCommand(CLI::App& app);
Runner AddOracleCommand(CLI::App& app);
// Registers both `track` and `render`.
Runner AddTrackCommand(CLI::App& app);
Runner AddRenderCommand(CLI::App& app);
// Registered by AddCalibrateCommand on the calibrate subcommand.
Runner AddFloorCommand(CLI::App& calibrate);

}  // namespace topocover::cli
