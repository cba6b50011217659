// checkpoint.cpp: a run's state to and from JSON, checked member by member on reading.
#include "playful/sim/checkpoint.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace playful::sim {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "playful.checkpoint";
constexpr int kVersion = 1;

// reads members of one JSON object, with errors naming the file and the member's path
class Reader {
 public:
  Reader(const json& j, std::string source, std::string path)
      : j_(j), source_(std::move(source)), path_(std::move(path)) {
    if (!j_.is_object()) fail("is not an object");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("--resume '" + source_ +
                     "': " + (path_.empty() ? "the file" : "'" + path_ + "'") + " " + what);
  }

  const json& member(const std::string& key) const {
    auto it = j_.find(key);
    if (it == j_.end()) Reader(j_, source_, join(key)).fail("is missing");
    return *it;
  }

  Reader object(const std::string& key) const { return Reader(member(key), source_, join(key)); }

  std::string text(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_string()) at(key).fail("is not a string");
    return v.get<std::string>();
  }

  bool boolean(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_boolean()) at(key).fail("is not true or false");
    return v.get<bool>();
  }

  std::uint64_t count(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_number_unsigned()) at(key).fail("is not a non-negative integer");
    return v.get<std::uint64_t>();
  }

  double real(const std::string& key) const { return real_of(member(key), join(key)); }

  std::vector<double> reals(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_array()) at(key).fail("is not an array");
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& e : v) out.push_back(real_of(e, join(key)));
    return out;
  }

  template <std::size_t N>
  std::array<double, N> fixed(const std::string& key) const {
    const auto v = reals(key);
    if (v.size() != N) at(key).fail("does not have " + std::to_string(N) + " numbers");
    std::array<double, N> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
  }

  std::vector<std::string> texts(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_array()) at(key).fail("is not an array");
    std::vector<std::string> out;
    for (const auto& e : v) {
      if (!e.is_string()) at(key).fail("has an entry that is not a string");
      out.push_back(e.get<std::string>());
    }
    return out;
  }

  const json& array(const std::string& key) const {
    const json& v = member(key);
    if (!v.is_array()) at(key).fail("is not an array");
    return v;
  }

  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  Reader at(const std::string& key) const { return Reader(json::object(), source_, join(key)); }

  double real_of(const json& v, const std::string& path) const {
    if (!v.is_number())
      Reader(json::object(), source_, path).fail("has an entry that is not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d))
      Reader(json::object(), source_, path).fail("has an entry that is not finite");
    return d;
  }

  const json& j_;
  std::string source_, path_;
};

json body_json(const physics::BodyState& b) {
  return {{"name", b.name},
          {"position", b.position},
          {"quaternion", b.quaternion},
          {"rotation", b.rotation},
          {"linear_velocity", b.linear_velocity},
          {"angular_velocity", b.angular_velocity}};
}

}  // namespace

Checkpoint capture_checkpoint(const Experiment& e, const std::string& program, std::uint64_t seed,
                              const ParamTable& params, double next_record,
                              bool row_at_checkpoint) {
  Checkpoint c;
  c.program = program;
  c.seed = seed;
  for (const auto& p : params.params()) c.parameters.emplace_back(p.name, p.get());
  c.robot = e.robot().name();
  c.sensors = e.robot().sensor_names();
  c.motors = e.robot().motor_names();
  c.world = e.world().state();
  c.experiment = e.state();
  c.controller = e.controller().state_json();
  c.next_record = next_record;
  c.row_at_checkpoint = row_at_checkpoint;
  return c;
}

std::string checkpoint_json(const Checkpoint& c) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["program"] = c.program;
  j["seed"] = c.seed;
  json params = json::array();
  for (const auto& [name, value] : c.parameters) params.push_back({name, value});
  j["parameters"] = params;
  j["robot"] = {{"name", c.robot}, {"sensors", c.sensors}, {"motors", c.motors}};
  // the world
  json bodies = json::array();
  for (const auto& b : c.world.bodies) bodies.push_back(body_json(b));
  j["world"] = {{"time", c.world.time},
                {"steps", c.world.steps},
                {"rand_state", c.world.rand_state},
                {"bodies", bodies},
                {"servo_targets", c.world.servo_targets},
                {"geom_order", c.world.geom_order}};
  // the loop, the controller, the recorder
  j["experiment"] = {{"control_steps", c.experiment.control_steps},
                     {"holding", c.experiment.holding},
                     {"noise_rng", c.experiment.noise_rng},
                     {"noise_means", c.experiment.noise_means},
                     {"x", c.experiment.x},
                     {"x_noisy", c.experiment.x_noisy},
                     {"y", c.experiment.y}};
  j["controller"] = json::parse(c.controller);
  j["recorder"] = {{"next_time", c.next_record}, {"row_at_checkpoint", c.row_at_checkpoint}};
  return j.dump(1) + "\n";
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& source) {
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded())
    throw InputError("--resume '" + source + "': not a checkpoint (not valid JSON, or truncated)");
  Reader r(root, source, "");
  if (r.text("format") != kFormat) r.fail("is not a playful checkpoint (format)");
  if (r.count("version") != static_cast<std::uint64_t>(kVersion))
    r.fail("has an unsupported version");

  // the run
  Checkpoint c;
  c.program = r.text("program");
  c.seed = r.count("seed");
  for (const auto& p : r.array("parameters")) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
      Reader(json::object(), source, "parameters").fail("has an entry that is not [name, value]");
    c.parameters.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
  }
  const Reader robot = r.object("robot");
  c.robot = robot.text("name");
  c.sensors = robot.texts("sensors");
  c.motors = robot.texts("motors");

  // the world
  const Reader world = r.object("world");
  c.world.time = world.real("time");
  c.world.steps = world.count("steps");
  c.world.rand_state = world.count("rand_state");
  for (const auto& b : world.array("bodies")) {
    const Reader body(b, source, world.join("bodies[]"));
    physics::BodyState s;
    s.name = body.text("name");
    s.position = body.fixed<3>("position");
    s.quaternion = body.fixed<4>("quaternion");
    s.rotation = body.fixed<12>("rotation");
    s.linear_velocity = body.fixed<3>("linear_velocity");
    s.angular_velocity = body.fixed<3>("angular_velocity");
    c.world.bodies.push_back(std::move(s));
  }
  c.world.servo_targets = world.reals("servo_targets");
  for (const auto& g : world.array("geom_order")) {
    if (!g.is_number_unsigned() || g.get<std::uint64_t>() > 1000000)
      Reader(json::object(), source, world.join("geom_order"))
          .fail("has an entry that is not a geom index");
    c.world.geom_order.push_back(static_cast<int>(g.get<std::uint64_t>()));
  }

  // the loop, the controller, the recorder
  const Reader ex = r.object("experiment");
  c.experiment.control_steps = ex.count("control_steps");
  c.experiment.holding = ex.boolean("holding");
  c.experiment.noise_rng = ex.text("noise_rng");
  c.experiment.noise_means = ex.reals("noise_means");
  c.experiment.x = ex.reals("x");
  c.experiment.x_noisy = ex.reals("x_noisy");
  c.experiment.y = ex.reals("y");
  const json& controller = r.member("controller");
  if (!controller.is_object())
    Reader(json::object(), source, "controller").fail("is not an object");
  c.controller = controller.dump();
  const Reader recorder = r.object("recorder");
  c.next_record = recorder.real("next_time");
  c.row_at_checkpoint = recorder.boolean("row_at_checkpoint");
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError("--resume '" + file.string() + "': no such file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError("--resume '" + file.string() + "': is not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("--resume '" + file.string() + "': cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("--resume '" + file.string() + "': cannot be read");
  return parse_checkpoint(text.str(), file.string());
}

void check_checkpoint_run(const Checkpoint& c, const std::string& program, std::uint64_t seed,
                          const ParamTable& params, const std::string& source) {
  const std::string head = "--resume '" + source + "': ";
  if (c.program != program)
    throw InputError(head + "written by '" + c.program + "', not by '" + program + "'");
  if (c.seed != seed)
    throw InputError(head + "written with --seed " + std::to_string(c.seed) + ", this run has " +
                     std::to_string(seed));
  // every parameter, by name, with its exact text
  for (const auto& [name, value] : c.parameters) {
    if (!params.has(name))
      throw InputError(head + "has parameter '" + name + "', which this program does not know");
    const std::string here = params.get(name);
    if (here != value)
      throw InputError(head + "parameter " + name + " is " + value + " there but " + here +
                       " here (pass the same --set values)");
  }
  for (const auto& p : params.params()) {
    bool found = false;
    for (const auto& entry : c.parameters) found = found || entry.first == p.name;
    if (!found) throw InputError(head + "lacks parameter '" + p.name + "'");
  }
}

void restore_checkpoint(const Checkpoint& c, Experiment& e, const std::string& source) {
  const std::string head = "--resume '" + source + "': ";
  const auto& robot = e.robot();
  if (c.robot != robot.name())
    throw InputError(head + "the robot is '" + c.robot + "', here '" + robot.name() + "'");
  if (c.sensors != robot.sensor_names())
    throw InputError(head + "the robot's sensors differ from this run's");
  if (c.motors != robot.motor_names())
    throw InputError(head + "the robot's motors differ from this run's");
  // each part checks its own sizes and values
  try {
    e.world().restore(c.world);
    e.controller().restore_state_json(c.controller);
    e.restore(c.experiment);
  } catch (const InputError& err) {
    throw InputError(head + err.what());
  }
}

}  // namespace playful::sim
