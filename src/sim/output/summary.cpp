#include "sim/output/summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "playful/base/files.hpp"
#include "playful/sim/output/recorder.hpp"

namespace playful::sim {

namespace {

// a metric value as JSON: null when absent or not finite
nlohmann::json metric_value(std::optional<double> v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// the parameter values as typed JSON
nlohmann::json params_json(const ParamTable& table) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : table.params()) {
    const std::string v = p.get();
    if (p.type == "real") {
      j[p.name] = parse_real(v, p.name);
    } else if (p.type == "int") {
      j[p.name] = parse_int(v, p.name);
    } else if (p.type == "bool") {
      j[p.name] = parse_bool(v, p.name);
    } else if (p.type == "reals") {
      auto a = nlohmann::json::array();
      std::size_t start = 0;
      while (!v.empty()) {
        const std::size_t comma = v.find(',', start);
        a.push_back(parse_real(v.substr(start, comma - start), p.name));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      j[p.name] = a;
    } else {
      j[p.name] = v;
    }
  }
  return j;
}

// the slot of a metric: a dotted name ("modes.fractions.walk") nests objects
nlohmann::json& metric_slot(nlohmann::json& metrics, const std::string& name) {
  nlohmann::json* j = &metrics;
  std::size_t start = 0;
  for (std::size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
    j = &(*j)[name.substr(start, dot - start)];
  return (*j)[name.substr(start)];
}

}  // namespace

void Outcome::add_failure(const std::string& what) {
  if (code == exit_code::ok) {
    status = "failed";
    code = exit_code::failed;
  }
  if (message.find(what) != std::string::npos) return;
  message += (message.empty() ? "" : "; ") + what;
}

struct Summary::Impl : MetricsSink {
  nlohmann::json root;
  nlohmann::json metrics = nlohmann::json::object();
  void number(const std::string& name, std::optional<double> v) override {
    metric_slot(metrics, name) = metric_value(v);
  }
  void numbers(const std::string& name, std::span<const std::optional<double>> vs) override {
    auto a = nlohmann::json::array();
    for (const auto& v : vs) a.push_back(metric_value(v));
    metric_slot(metrics, name) = a;
  }
};

Summary::Summary(const std::string& program, const RunOptions& o, const ParamTable& params)
    : impl_(std::make_unique<Impl>()) {
  auto& j = impl_->root;
  j["program"] = program;
  j["seed"] = o.seed;
  j["options"] = {{"simtime", o.simtime.text()},
                  {"record_interval", o.record_interval},
                  {"series_format", std::string(series_format_name(o.series_format))},
                  {"frames", o.frames},
                  {"video", o.video},
                  {"fps", o.fps},
                  {"size", std::to_string(o.width) + "x" + std::to_string(o.height)},
                  {"checkpoint_every", o.checkpoint_every ? o.checkpoint_every->text() : ""}};
  j["parameters"] = params_json(params);
  outcome({});
}

Summary::~Summary() = default;

void Summary::outcome(const Outcome& outcome) {
  auto& j = impl_->root;
  j["status"] = outcome.status;
  j["exit_code"] = outcome.code;
  if (outcome.message.empty())
    j.erase("message");
  else
    j["message"] = outcome.message;
}

void Summary::times(double simulated_s, double requested_s, double wall_s, double loop_wall_s,
                    std::uint64_t control_steps, std::uint64_t physics_steps) {
  auto& j = impl_->root;
  j["simulated_s"] = simulated_s;
  j["requested_s"] = requested_s;
  j["wall_s"] = wall_s;
  j["realtime_factor"] = wall_s > 0 ? simulated_s / wall_s : 0.0;
  j["loop_wall_s"] = loop_wall_s;
  j["loop_realtime_factor"] = loop_wall_s > 0 ? simulated_s / loop_wall_s : 0.0;
  j["control_steps"] = control_steps;
  j["physics_steps"] = physics_steps;
}

void Summary::robot(const physics::Robot& r) {
  impl_->root["robot"] = {{"name", r.name()},
                          {"sensors", r.sensor_names()},
                          {"motors", r.motor_names()},
                          {"mass_kg", r.mass()},
                          {"dof", r.dof()}};
}

void Summary::arena(const physics::Arena* arena) {
  impl_->root["arena"] = arena ? arena->name() : "none";
  // its walls, from the inside out, for the track plot (scripts/plot.sh reads them back)
  auto rings = nlohmann::json::array();
  if (arena)
    for (const auto& r : arena->rings())
      rings.push_back({{"half_size", r.half_size},
                       {"thickness", r.thickness},
                       {"height", r.height},
                       {"barrier", r.barrier}});
  impl_->root["arena_rings"] = rings;
}

void Summary::plots(const std::string& state) { impl_->root["plots"] = state; }

void Summary::resumed(const std::string& checkpoint, double from_s) {
  impl_->root["resumed"] = {{"checkpoint", checkpoint},
                            {"from_s", from_s},
                            {"note", "metrics cover the resumed part only"}};
}

MetricsSink& Summary::metrics() { return *impl_; }

void Summary::write(const std::filesystem::path& folder) const {
  base::AtomicFile file(folder / "summary.json");
  write(file);
}

void Summary::write(base::AtomicFile& file) const {
  nlohmann::json j = impl_->root;
  j["metrics"] = impl_->metrics;
  file.write(j.dump(2) + "\n");
  file.commit();
}

}  // namespace playful::sim
