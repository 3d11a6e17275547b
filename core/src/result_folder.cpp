#include "result_folder.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

namespace texplore {
namespace {

std::string read_if(const std::string& f) {
  std::error_code ec;
  if (!fs::exists(f, ec)) return "";
  return read_text_file(f, "file");
}

void load_trials(ResultRun& run) {
  std::error_code ec;
  const fs::path tdir = fs::path(run.dir) / "trials";
  if (fs::is_directory(tdir, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(tdir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("trial-", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        run.trials.push_back(parse_trial_file(read_text_file(f.string(), "trial file"), f.string()));
      } catch (const std::exception&) {
        // A damaged trial is left out of the figures; resume runs it again.
      }
    }
  }
  if (run.trials.empty()) {
    const std::string csv = read_if(run.dir + "/episodes.csv");
    if (!csv.empty())
      for (auto& t : parse_episodes_csv(csv, run.dir + "/episodes.csv")) {
        TrialRecord r;
        r.result = std::move(t);
        run.trials.push_back(std::move(r));
      }
  }
}

}  // namespace

std::vector<ResultRun> load_result_runs(const std::string& dir) {
  std::vector<ResultRun> runs;
  const std::string index = dir + "/index.json";
  std::error_code ec;
  if (fs::exists(index, ec)) {
    YAML::Node j;
    try {
      j = YAML::LoadFile(index);
      for (const auto& r : j["runs"]) {
        ResultRun run;
        run.name = r["name"].as<std::string>();
        run.rel = r["dir"].as<std::string>();
        run.dir = run.rel == "." ? dir : dir + "/" + run.rel;
        for (const auto& s : r["settings"])
          run.settings.emplace_back(s["path"].as<std::string>(), s["value"].as<std::string>());
        if (r["spec"] && r["spec"]["features"])
          for (const auto& f : r["spec"]["features"])
            run.features.push_back({f["name"].as<std::string>(), f["min"].as<double>(0), f["max"].as<double>(0),
                                    f["integer"].as<bool>(false)});
        runs.push_back(std::move(run));
      }
    } catch (const YAML::Exception& e) {
      throw tx::Error(TX_ERR_STATE, index + ": unreadable: " + e.msg);
    }
  } else {
    ResultRun run;
    run.name = fs::path(dir).filename().string();
    run.rel = ".";
    run.dir = dir;
    runs.push_back(std::move(run));
  }
  for (auto& run : runs) {
    run.resolved = read_if(run.dir + "/config.resolved.yaml");
    if (!run.resolved.empty()) {
      try {
        run.config = parse_config(run.resolved, run.dir + "/config.resolved.yaml");
        run.have_config = true;
      } catch (const std::exception&) {
        // Plotting does not need the config; the report shows its text.
      }
    }
    load_trials(run);
  }
  return runs;
}

std::map<uint64_t, std::vector<double>> accuracy_by_step(const ResultRun& run) {
  std::map<uint64_t, std::vector<double>> by_step;
  for (const auto& t : run.trials)
    for (const auto& e : t.result.episodes)
      for (const auto& m : e.model_accuracy) by_step[m.step].push_back(m.distance);
  return by_step;
}

}  // namespace texplore
