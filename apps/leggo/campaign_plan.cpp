#include "campaign_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/io/run_folder.hpp"
#include "leggo/experiment/seed_sets.hpp"

namespace leggo::app {
namespace {

namespace fs = std::filesystem;

// The parameters a campaign may vary: how each is read and applied.
constexpr int kMaxRuns = 10000;  // a bound on the plan, whatever the numbers
const char* const kParameters[] = {"scenario",   "speed",     "rock_height", "payload",    "step_frequency", "gait",
                                   "controller", "estimator", "plant",       "plant_seed", "terrain_seed",   "variant"};

bool isSeed(const std::string& name) { return name == "plant_seed" || name == "terrain_seed"; }

// `controller.KEY` and `plant.KEY`: a key of the controller file or the
// plant profile, set over the file's in every cell (config/overrides.hpp).
bool isOverride(const std::string& name) { return name.rfind("controller.", 0) == 0 || name.rfind("plant.", 0) == 0; }

bool isNumeric(const CampaignParameter& p) {
  if (isOverride(p.name)) {
    for (const std::string& v : p.values) {
      char* end = nullptr;
      (void)std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') return false;
    }
    return true;
  }
  return p.name == "speed" || p.name == "rock_height" || p.name == "payload" || p.name == "step_frequency" ||
         isSeed(p.name);
}

// Values as text, the way the folder names and the summary show them.
std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A grid parameter's names, each one `named` knows (`allowed` says which).
template <class Named>
std::vector<std::string> namedValues(config::Section& grid, const std::string& name, const std::string& allowed,
                                     Named named) {
  std::vector<std::string> v = grid.texts(name, allowed);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!named(v[i])) grid.fail(name, "item " + std::to_string(i) + " must be " + allowed + ", not '" + v[i] + "'");
  return v;
}

std::vector<std::string> readValues(config::Section& grid, const std::string& name, const fs::path& dir) {
  // The numeric parameters are read by the caller, with their units and ranges.
  if (name == "controller") return namedValues(grid, name, "paper or closed_loop", control::controllerModeNamed);
  if (name == "estimator") return namedValues(grid, name, "linear_kf or invariant_ekf", control::estimatorFilterNamed);
  if (name == "plant") {
    std::vector<std::string> v = grid.texts(name, "plant profile files, relative to the campaign file");
    for (std::string& p : v) {
      const fs::path full = (dir / p).lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(full, ec)) grid.fail(name, "no such plant profile: " + full.string());
      p = full.string();
    }
    return v;
  }
  return grid.texts(name, "gait names from the gait table");  // gait
}

// A controller.KEY or plant.KEY value set over the scenario's (the grid's wins).
void setOver(experiment::Scenario& s, config::Override o) {
  const bool controller = o.key.rfind("controller.", 0) == 0;
  o.key = o.key.substr(o.key.find('.') + 1);
  config::Overrides& list = controller ? s.controller_overrides : s.plant_overrides;
  std::erase_if(list, [&](const config::Override& had) { return had.key == o.key; });
  list.push_back(std::move(o));
}

void apply(const CampaignParameter& param, const std::string& value, experiment::Scenario& s, const std::string& file) {
  const std::string& name = param.name;
  if (isOverride(name)) {
    setOver(s, {name, value, file, config::lineOfKey(file, "grid"), "grid." + name});
  } else if (name == "variant") {
    const auto at = std::find(param.values.begin(), param.values.end(), value) - param.values.begin();
    for (const config::Override& o : param.variants[static_cast<std::size_t>(at)]) setOver(s, o);
  } else if (name == "speed") {
    for (auto& p : s.command)
      if (p.twist.vx != 0.0) p.twist.vx = std::stod(value);
  } else if (name == "rock_height") {
    s.terrain.rock_height = std::stod(value);
  } else if (name == "payload") {
    s.payload.mass = std::stod(value);
  } else if (name == "step_frequency") {
    s.step_frequency = std::stod(value);
  } else if (name == "gait") {
    s.gait = value;
  } else if (name == "controller") {
    s.mode = control::controllerModeNamed(value);
  } else if (name == "estimator") {
    s.estimator = control::estimatorFilterNamed(value);
  } else if (name == "plant") {
    s.plant = value;
  } else if (name == "plant_seed") {
    s.plant_seed = std::stoull(value);
  } else if (name == "terrain_seed") {
    s.terrain_seed = std::stoull(value);
  }
}

std::string cellName(const std::vector<CampaignParameter>& params, const std::vector<std::string>& values) {
  std::string name;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const bool file = params[i].name == "plant" || params[i].name == "scenario";
    std::string v = file ? fs::path(values[i]).stem().string() : values[i];
    name += (i ? "," : "") + params[i].name + "=" + v;
  }
  return name.empty() ? "base" : name;
}

// Writes a plan's file, or (resuming) checks that it is there as it would be written.
void writeOrCheck(const fs::path& path, const std::string& text, const char* what, bool resume,
                  const std::string& campaign_file, const fs::path& out) {
  if (!resume) {
    io::writeFileAtomically(path, text, what);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream was;
  was << in.rdbuf();
  if (in && was.str() == text) return;
  throw config::ConfigError(campaign_file, 0, "",
                            "cannot resume " + out.string() + ": its " + what + " " + path.filename().string() +
                                (in ? " differs from what the campaign file plans now"
                                    : " is not there, and the campaign file plans it now") +
                                " (the file, a scenario or a configuration it names changed). Resume only an unchanged "
                                "campaign, or plan it into a new --out");
}

// One grid parameter's values, checked against the base scenarios.
CampaignParameter readParameter(config::Section& grid, const std::string& key,
                                const std::vector<experiment::Scenario>& bases,
                                const std::vector<std::string>& base_files, const fs::path& dir) {
  CampaignParameter param{key, {}, {}};
  if (key == "scenario") {
    param.values = base_files;
  } else if (key == "speed") {
    for (double v : grid.numbers(key, {0.01, 5.0}, "m/s", "forward speeds of the walking command"))
      param.values.push_back(numberText(v));
    for (const experiment::Scenario& base : bases) {
      bool walks = false;
      for (const auto& p : base.command) walks = walks || p.twist.vx != 0.0;
      if (!walks) grid.fail(key, base.source + ": the command never walks forward, so there is no speed to vary");
    }
  } else if (key == "rock_height") {
    for (double v : grid.numbers(key, config::nonNegative(0.5), "m", "tallest rocks")) param.values.push_back(numberText(v));
    for (const experiment::Scenario& base : bases) {
      if (base.terrain.type != "rough" && base.terrain.type != "course")
        grid.fail(key, base.source + ": its terrain is '" + base.terrain.type + "', which has no rocks (rough or course has)");
    }
  } else if (key == "payload") {
    for (double v : grid.numbers(key, config::nonNegative(100.0), "kg", "payload masses")) param.values.push_back(numberText(v));
  } else if (key == "step_frequency") {
    for (double v : grid.numbers(key, {0.05, 10.0}, "Hz", "step frequencies")) param.values.push_back(numberText(v));
  } else if (isSeed(key)) {
    // The same robot on other ground, or another robot on the same ground:
    // each cell fixes this draw while the seeds vary the rest.
    const auto max = static_cast<double>(experiment::kMaxSeed);
    const std::vector<double> seeds = grid.numbers(
        key, {0.0, max}, "", key == "plant_seed" ? "the plant's model error draws" : "the terrain's draws");
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (seeds[i] != std::floor(seeds[i])) grid.fail(key, "item " + std::to_string(i) + " is not a whole number");
      param.values.push_back(std::to_string(static_cast<std::uint64_t>(seeds[i])));
    }
  } else if (key == "variant") {
    // Named sets of controller.KEY and plant.KEY values, one cell each: a
    // one-at-a-time study that a product of parameters cannot express.
    config::Section variants = grid.section(key, "named sets of controller.KEY and plant.KEY values");
    for (const std::string& name : variants.keys()) {
      if (!io::isPlainName(name)) variants.fail(name, "'" + name + "' is not a plain name (it names a cell's folder)");
      config::Overrides set = variants.overrides(name, "controller.KEY and plant.KEY values ({}: the files as they are)", true);
      for (const config::Override& o : set)
        if (!isOverride(o.key)) throw config::ConfigError(o.file, o.line, o.origin, "a variant sets controller.KEY or plant.KEY");
      param.values.push_back(name);
      param.variants.push_back(std::move(set));
    }
    variants.finish();
  } else if (isOverride(key)) {
    param.values = grid.values(key, std::string(key.rfind("controller.", 0) == 0 ? "controller" : "plant profile") +
                                        " values, set over the file's in every cell");
    for (const std::string& v : param.values) {
      // Each value names the cell's folder.
      const bool plain = v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.+-") ==
                         std::string::npos;
      if (!plain || v == "." || v == "..") grid.fail(key, "'" + v + "': a campaign varies numbers and plain words (each names a cell's folder)");
    }
  } else {
    param.values = readValues(grid, key, dir);
  }
  return param;
}

// The cells (every combination, the first parameter slowest) and their runs,
// seeds first_seed.. each; each run's scenario written (or, resuming, checked).
void planCells(CampaignPlan& plan, const std::vector<experiment::Scenario>& bases,
               const std::vector<std::string>& base_files, std::pair<double, double> distance_duration,
               const std::string& file, const fs::path& out, bool resume) {
  const auto [distance, duration] = distance_duration;
  std::size_t count = 1;
  for (const auto& p : plan.parameters) count *= p.values.size();
  if (count * static_cast<std::size_t>(plan.seeds) > kMaxRuns) {
    throw config::ConfigError(file, 0, "grid", std::to_string(count) + " cells × " + std::to_string(plan.seeds) +
                                                   " seeds is more than the " + std::to_string(kMaxRuns) +
                                                   " runs a campaign may have");
  }
  if (!resume) fs::create_directories(out / "scenarios");
  for (std::size_t c = 0; c < count; ++c) {
    std::vector<std::string> values;
    std::size_t rest = c;
    for (std::size_t i = plan.parameters.size(); i-- > 0;) {
      const auto& vals = plan.parameters[i].values;
      values.insert(values.begin(), vals[rest % vals.size()]);
      rest /= vals.size();
    }
    std::size_t which = 0;  // the cell's base scenario
    for (std::size_t i = 0; i < plan.parameters.size(); ++i)
      if (plan.parameters[i].name == "scenario")
        which = static_cast<std::size_t>(std::find(base_files.begin(), base_files.end(), values[i]) - base_files.begin());
    experiment::Scenario cell = bases[which];
    if (distance >= 0.0) cell.distance = distance;
    if (duration > 0.0) cell.duration = duration;
    for (std::size_t i = 0; i < values.size(); ++i) apply(plan.parameters[i], values[i], cell, file);
    const std::string name = cellName(plan.parameters, values);
    // A cell the scenario loader refuses (a gait not in the table, a step
    // frequency outside the controller's range) is the campaign file's error.
    try {
      (void)experiment::loadScenarioSetup(cell);
    } catch (const config::ConfigError& e) {
      throw config::ConfigError(file, config::lineOfKey(file, "grid"), "grid",
                                "cell " + name + " is not a valid scenario: " + e.what());
    }
    plan.cells.push_back(values);
    for (int seed = plan.first_seed; seed < plan.first_seed + plan.seeds; ++seed) {
      experiment::Scenario s = cell;
      s.seed = static_cast<std::uint64_t>(seed);
      s.name = plan.name;
      const std::string run = name + "_seed" + std::to_string(seed);
      const fs::path scenario = out / "scenarios" / (run + ".yaml");
      writeOrCheck(scenario, experiment::scenarioYaml(s), "campaign scenario", resume, file, out);
      plan.runs.push_back({name, values, seed, fs::absolute(scenario),
                           fs::absolute(out / "runs" / name / ("seed" + std::to_string(seed)))});
    }
  }
}

// plan.json: what the campaign runs, for the summary and a resumption.
// A campaign that says what it is for is held to the seeds that purpose may
// use: tuning reads development seeds only, so that no evaluation seed (on
// which acceptance figures are measured) is ever tuned on; an evaluation
// reads evaluation seeds only. The set a purpose allows:
std::string_view seedSetOf(const std::string& purpose) { return purpose == "tuning" ? "development" : "evaluation"; }

void checkPurpose(config::Section& root, CampaignPlan& plan) {
  plan.purpose = root.text("purpose", "tuning (development seeds 1-999 only) or evaluation (1001 and up only)");
  if (plan.purpose != "tuning" && plan.purpose != "evaluation")
    root.fail("purpose", "'" + plan.purpose + "' is not a purpose: tuning or evaluation");
  const auto first = static_cast<std::uint64_t>(plan.first_seed), last = first + static_cast<std::uint64_t>(plan.seeds) - 1;
  const std::string seeds = "seeds " + std::to_string(first) + "-" + std::to_string(last);
  const char* key = root.has("first_seed") ? "first_seed" : "seeds";
  // The sets are intervals: the first seed and the last decide.
  if (plan.purpose == "tuning" && experiment::seedSet(last) != seedSetOf(plan.purpose))
    root.fail(key, "a tuning campaign reads development seeds only (1-" + std::to_string(experiment::kLastDevelopmentSeed) +
                       "), but its " + seeds + " reach evaluation seeds, which no tuning may read (CONTRIBUTING.md)");
  if (plan.purpose == "evaluation" && experiment::seedSet(first) != seedSetOf(plan.purpose))
    root.fail(key, "an evaluation campaign measures on evaluation seeds only (" +
                       std::to_string(experiment::kFirstEvaluationSeed) + " and up), but its " + seeds +
                       " include development seeds; set first_seed: " + std::to_string(experiment::kFirstEvaluationSeed));
}

// A grid's plant_seed or terrain_seed values, held to the campaign's purpose.
void checkPurposeSeeds(const config::Section& grid, const CampaignParameter& seeds, const std::string& purpose) {
  for (const std::string& v : seeds.values) {
    if (experiment::seedSet(std::stoull(v)) != seedSetOf(purpose))
      grid.fail(seeds.name, "seed " + v + " is not a" + (purpose == "tuning" ? " development" : "n evaluation") +
                                " seed, and the campaign's purpose is " + purpose + " (CONTRIBUTING.md)");
  }
}

void writePlanJson(const CampaignPlan& plan, const std::string& file, const fs::path& out, bool resume) {
  nlohmann::json j;
  j["name"] = plan.name;
  j["source"] = plan.source;
  j["seeds"] = plan.seeds;
  j["first_seed"] = plan.first_seed;
  if (!plan.purpose.empty()) j["purpose"] = plan.purpose;
  j["success"] = {{"min_walked_share", plan.min_walked_share}, {"max_cross_track_m", plan.max_cross_track}};
  j["parameters"] = nlohmann::json::array();
  for (const auto& p : plan.parameters) j["parameters"].push_back({{"name", p.name}, {"numeric", isNumeric(p)}, {"values", p.values}});
  j["runs"] = nlohmann::json::array();
  for (const auto& r : plan.runs) {
    j["runs"].push_back({{"cell", r.cell}, {"values", r.values}, {"seed", r.seed}, {"scenario", r.scenario.string()},
                         {"folder", r.folder.string()}});
  }
  writeOrCheck(out / "plan.json", j.dump(2) + "\n", "campaign plan", resume, file, out);
}

}  // namespace

bool runFinished(const CampaignRun& run) { return io::inspectFolder(run.folder).state == io::FolderState::Complete; }

CampaignPlan planCampaign(const std::string& file, const fs::path& out, bool resume) {
  config::Section root = config::Section::parseFile(file);
  // Absolute, so that the files it plans read alike however the campaign
  // file was named (a resume from another folder, or by its full path).
  const fs::path dir = fs::absolute(file).parent_path();
  CampaignPlan plan;
  plan.source = fs::absolute(file).lexically_normal().string();
  plan.name = root.text("name", "campaign name (a plain folder name)");
  if (!io::isPlainName(plan.name)) root.fail("name", "'" + plan.name + "' is not a plain folder name");
  // The base scenario: one at the top, or several as the grid's `scenario`
  // (then each cell is one of them with the other parameters applied).
  std::vector<std::string> base_files;
  if (root.has("scenario"))
    base_files.push_back((dir / root.text("scenario", "base scenario, relative to the campaign file")).lexically_normal().string());
  plan.seeds = static_cast<int>(root.integer("seeds", 1, 1000, "", "how many seeds every cell runs"));
  // Development seeds are 1-999, evaluation seeds 1001 and up (CONTRIBUTING.md):
  // a campaign that measures what was tuned elsewhere starts at 1001.
  if (root.has("first_seed"))
    plan.first_seed = static_cast<int>(root.integer("first_seed", 1, 1000000, "", "the first seed of every cell"));
  if (root.has("purpose")) checkPurpose(root, plan);
  // Absent: each scenario's own.
  const double distance = root.numberOr("distance", -1.0, config::nonNegative(1e4), "m",
                                        "stop when walked this far (default: the scenario's)");
  const double duration = root.numberOr("duration", -1.0, {0.01, 1e5}, "s",
                                        "longest a run may take (default: the scenario's)");
  if (root.has("success")) {
    config::Section success = root.section("success", "what a successful run also needs");
    plan.min_walked_share = success.numberOr("min_walked_share", 0.0, config::nonNegative(1.0), "",
                                             "share of the commanded speed walked");
    plan.max_cross_track = success.numberOr("max_cross_track", 0.0, config::nonNegative(100.0), "m",
                                            "farthest off the commanded path (0: no limit)");
    success.finish();
  }
  config::Section grid = root.section("grid", "parameter values; every combination is a cell");
  if (grid.has("scenario")) {
    if (!base_files.empty()) grid.fail("scenario", "name the scenarios here or at the top of the file, not both");
    for (const std::string& f : grid.texts("scenario", "scenario files, relative to the campaign file"))
      base_files.push_back((dir / f).lexically_normal().string());
  }
  if (base_files.empty()) root.fail("scenario", "a campaign needs a scenario: `scenario: FILE`, or `scenario: [FILE, ...]` in its grid");
  std::vector<experiment::Scenario> bases;
  for (const std::string& f : base_files) bases.push_back(experiment::loadScenario(f));
  for (const std::string& key : grid.keys()) {
    bool known = false;
    for (const char* p : kParameters) known = known || key == p;
    if (!known && !isOverride(key)) {
      std::string allowed;
      for (const char* p : kParameters) allowed += std::string(allowed.empty() ? "" : ", ") + p;
      grid.fail(key, "is not a campaign parameter (allowed: " + allowed +
                         ", and controller.KEY or plant.KEY for a key of the controller file or plant profile)");
    }
    plan.parameters.push_back(readParameter(grid, key, bases, base_files, dir));
    if (isSeed(key) && !plan.purpose.empty()) checkPurposeSeeds(grid, plan.parameters.back(), plan.purpose);
  }
  grid.finish();
  root.finish();

  planCells(plan, bases, base_files, {distance, duration}, file, out, resume);
  writePlanJson(plan, file, out, resume);
  return plan;
}

}  // namespace leggo::app
