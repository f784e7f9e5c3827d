// topocover: one binary, one subcommand per job. Each subcommand only maps flags
// onto a library's options and prints its summary.
#include "cli.h"

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{
      "topocover: complete-coverage robotics experiments (simulate, run a Khepera, "
      "track video, calibrate, compute coverage metrics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "topocover 0.1.0");
  const topocover::cli::Runner sim = topocover::cli::AddSimCommand(app);
  const topocover::cli::Runner compare = topocover::cli::AddCompareCommand(app);
  const topocover::cli::Runner calibrate = topocover::cli::AddCalibrateCommand(app);
  const topocover::cli::Runner track = topocover::cli::AddTrackCommand(app);
  const topocover::cli::Runner render = topocover::cli::AddRenderCommand(app);
  const topocover::cli::Runner emulate = topocover::cli::AddEmulateCommand(app);
  const topocover::cli::Runner khepera = topocover::cli::AddKheperaCommand(app);
  const topocover::cli::Runner metrics = topocover::cli::AddMetricsCommand(app);
  const topocover::cli::Runner evaluate = topocover::cli::AddEvaluateCommand(app);
  const topocover::cli::Runner view = topocover::cli::AddViewCommand(app);
  const topocover::cli::Runner edit = topocover::cli::AddEditCommand(app);
  const topocover::cli::Runner env = topocover::cli::AddEnvCommand(app);
  const topocover::cli::Runner batch = topocover::cli::AddBatchCommand(app);
  const topocover::cli::Runner landmarks = topocover::cli::AddLandmarksCommand(app);
  const topocover::cli::Runner oracle = topocover::cli::AddOracleCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return topocover::cli::kExitBadInput;
  }
  if (app.got_subcommand("sim")) return sim();
  if (app.got_subcommand("compare")) return compare();
  if (app.got_subcommand("calibrate")) return calibrate();
  if (app.got_subcommand("track")) return track();
  if (app.got_subcommand("render")) return render();
  if (app.got_subcommand("emulate")) return emulate();
  if (app.got_subcommand("khepera")) return khepera();
  if (app.got_subcommand("metrics")) return metrics();
  if (app.got_subcommand("evaluate")) return evaluate();
  if (app.got_subcommand("view")) return view();
  if (app.got_subcommand("edit")) return edit();
  if (app.got_subcommand("env")) return env();
  if (app.got_subcommand("batch")) return batch();
  if (app.got_subcommand("landmarks")) return landmarks();
  if (app.got_subcommand("floor-oracle")) return oracle();
  return topocover::cli::kExitBadInput;
}
