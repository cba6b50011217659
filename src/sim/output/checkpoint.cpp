// checkpoint.cpp: a run's state to and from JSON, checked member by member on reading.
#include "playful/sim/output/checkpoint.hpp"

#include <nlohmann/json.hpp>

#include "base/json_reader.hpp"
#include "playful/base/files.hpp"

namespace playful::sim {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "playful.checkpoint";
constexpr int kVersion = 2;

std::string prefix(const std::string& source) { return "--resume '" + source + "': "; }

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
  c.robot_state = e.robot().state();
  c.world = e.world().state();
  c.experiment = e.state();
  // a section for each hook with state (a teacher function has none)
  for (const auto& h : e.hooks()) {
    HookState state = h->state();
    if (!state.numbers.empty() || !state.texts.empty())
      c.hooks.emplace_back(std::string(h->name()), std::move(state));
  }
  const auto* savable = control::capability<const control::Savable>(e.controller());
  c.controller = savable ? savable->state_json() : "{}";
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
  // the robot's own state, when it has one (a robot without writes none, as before)
  if (!c.robot_state.empty()) j["robot"]["state"] = c.robot_state;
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
  // each hook's section: its arrays of numbers and its texts by name
  json hooks = json::object();
  for (const auto& [name, state] : c.hooks) {
    json section = json::object();
    for (const auto& [key, values] : state.numbers) section[key] = values;
    for (const auto& [key, text] : state.texts) section[key] = text;
    hooks[name] = section;
  }
  j["hooks"] = hooks;
  j["controller"] = json::parse(c.controller);
  j["recorder"] = {{"next_time", c.next_record}, {"row_at_checkpoint", c.row_at_checkpoint}};
  return j.dump(1) + "\n";
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& source) {
  const json root = base::JsonReader::parse(text, prefix(source));
  const base::JsonReader r(root, prefix(source));
  // version 1 (before the hooks) is read too
  Checkpoint c;
  c.version = r.value().contains("version") && r.value()["version"] == 1 ? 1 : kVersion;
  r.check_header(kFormat, c.version, "playful checkpoint");

  // the run
  c.program = r.text("program");
  c.seed = r.count("seed");
  c.parameters = r.text_pairs("parameters");
  const base::JsonReader robot = r.object("robot");
  c.robot = robot.text("name");
  c.sensors = robot.texts("sensors");
  c.motors = robot.texts("motors");
  // a checkpoint from before the robots' state, or of a robot without, has none
  if (robot.value().contains("state")) c.robot_state = robot.reals("state");

  // the world
  const base::JsonReader world = r.object("world");
  c.world.time = world.real("time");
  c.world.steps = world.count("steps");
  c.world.rand_state = world.count("rand_state");
  for (const base::JsonReader& body : world.objects("bodies")) {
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
  for (const std::uint64_t g : world.counts("geom_order", 1000000))
    c.world.geom_order.push_back(static_cast<int>(g));

  // the loop, the controller, the recorder
  const base::JsonReader ex = r.object("experiment");
  c.experiment.control_steps = ex.count("control_steps");
  c.experiment.holding = ex.boolean("holding");
  c.experiment.noise_rng = ex.text("noise_rng");
  c.experiment.noise_means = ex.reals("noise_means");
  c.experiment.x = ex.reals("x");
  c.experiment.x_noisy = ex.reals("x_noisy");
  c.experiment.y = ex.reals("y");
  if (c.version == 1) {
    // version 1 kept the reward, the coupling and the memory in the loop's state (a checkpoint
    // from before the rewards has none)
    if (ex.value().contains("reward_mean"))
      c.hooks.push_back({"reward",
                         {{{"reward", {ex.value().contains("reward") ? ex.real("reward") : 0.0}},
                           {"mean", {ex.real("reward_mean")}}},
                          {}}});
    if (ex.value().contains("coupling_history"))
      c.hooks.push_back({"coupling", {{{"history", ex.reals("coupling_history")}}, {}}});
    if (ex.value().contains("memory")) {
      const base::JsonReader memory = ex.object("memory");
      c.hooks.push_back(
          {"memory", {{{"numbers", memory.reals("numbers")}}, {{"rng", memory.text("rng")}}}});
    }
  } else {
    // each hook's section: arrays of finite numbers and texts
    const base::JsonReader hooks = r.object("hooks");
    for (const auto& [name, section] : hooks.value().items()) {
      const base::JsonReader h = hooks.object(name);
      HookState state;
      for (const auto& [key, v] : section.items()) {
        if (v.is_string())
          state.texts.emplace_back(key, h.text(key));
        else
          state.numbers.emplace_back(key, h.reals(key));
      }
      c.hooks.emplace_back(name, std::move(state));
    }
  }
  c.controller = r.object("controller").value().dump();
  const base::JsonReader recorder = r.object("recorder");
  c.next_record = recorder.real("next_time");
  c.row_at_checkpoint = recorder.boolean("row_at_checkpoint");
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::string text;
  try {
    text = base::read_file(file);
  } catch (const base::ReadError& e) {
    using Reason = base::ReadError::Reason;
    const std::string head = prefix(file.string());
    if (e.reason() == Reason::missing) throw InputError(head + "no such file");
    if (e.reason() == Reason::not_a_file) throw InputError(head + "is not a file");
    throw InputError(head + "cannot be read (" + e.detail() + ")");
  }
  return parse_checkpoint(text, file.string());
}

bool presentation_parameter(std::string_view name) {
  for (const char* prefix : {"render.", "camera.", "video.", "overlay.", "metrics.", "modes."})
    if (name.starts_with(prefix)) return true;
  return false;
}

void check_checkpoint_run(const Checkpoint& c, const std::string& program, std::uint64_t seed,
                          const ParamTable& params, const std::string& source) {
  const std::string head = prefix(source);
  if (c.program != program)
    throw InputError(head + "written by '" + c.program + "', not by '" + program + "'");
  if (c.seed != seed)
    throw InputError(head + "written with --seed " + std::to_string(c.seed) + ", this run has " +
                     std::to_string(seed));
  // every parameter, by name (as it is called now), with its exact text; those that only shape
  // the outputs (the frames, the video, the panel, the metrics, the modes) may differ
  for (const auto& [saved_name, value] : c.parameters) {
    const std::string name = params.current_name(saved_name);
    if (presentation_parameter(name)) continue;
    // a mode rule's threshold that this body's rules do not have (every program bound all of
    // them before the rules moved to the bodies) changes nothing in the run
    if (!params.has(name) && name.starts_with("modes.")) continue;
    if (!params.has(name))
      throw InputError(head + "has parameter '" + name + "', which this program does not know");
    const std::string here = params.get(name);
    if (here != value)
      throw InputError(head + "parameter " + name + " is " + value + " there but " + here +
                       " here (pass the same --set values)");
  }
  for (const auto& p : params.params()) {
    if (presentation_parameter(p.name)) continue;
    bool found = false;
    for (const auto& entry : c.parameters)
      found = found || params.current_name(entry.first) == p.name;
    if (!found) throw InputError(head + "lacks parameter '" + p.name + "'");
  }
}

void restore_checkpoint(const Checkpoint& c, Experiment& e, const std::string& source) {
  const std::string head = prefix(source);
  const auto& robot = e.robot();
  if (c.robot != robot.name())
    throw InputError(head + "the robot is '" + c.robot + "', here '" + robot.name() + "'");
  if (c.sensors != robot.sensor_names())
    throw InputError(head + "the robot's sensors differ from this run's");
  if (c.motors != robot.motor_names())
    throw InputError(head + "the robot's motors differ from this run's");
  // the hooks: a section for each of this run's, none for another
  auto section = [&c](std::string_view name) -> const HookState* {
    for (const auto& [n, s] : c.hooks)
      if (n == name) return &s;
    return nullptr;
  };
  for (const auto& h : e.hooks()) {
    const HookState now = h->state();
    if (!section(h->name()) && (!now.numbers.empty() || !now.texts.empty()))
      throw InputError(head + "lacks the state of the " + std::string(h->name()) + " hook");
  }
  if (c.version != 1)
    for (const auto& [name, s] : c.hooks)
      if (!e.hook(name))
        throw InputError(head + "has the state of a " + name + " hook, which this run has not");
  // each part checks its own sizes and values
  try {
    e.world().restore(c.world);
    e.robot().restore_state(c.robot_state);
    if (auto* savable = control::capability<control::Savable>(e.controller()))
      savable->restore_state_json(c.controller);
    else if (c.controller != "{}")
      throw InputError("controller state: expected {} for a controller without state");
    e.restore(c.experiment);
    for (const auto& h : e.hooks())
      if (const HookState* s = section(h->name())) h->restore(*s);
  } catch (const InputError& err) {
    throw InputError(head + err.what());
  }
}

}  // namespace playful::sim
