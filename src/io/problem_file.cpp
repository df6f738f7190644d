#include "mintime/io/problem_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

#include "mintime/core/error.hpp"

namespace mintime::io {

std::string SourceLocation::to_string() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::vector<std::filesystem::path> ProblemFile::model_files() const {
  if (model.kind == ModelKind::urdf) return {model.urdf_file};
  return {};
}

SourceLocation ProblemFile::location(const std::string& field) const {
  // "model.dh.links[1].mass" -> "model.dh.links[1]" -> "model.dh.links" -> ... -> "model".
  std::string path = field;
  while (!path.empty()) {
    if (const auto it = locations.find(path); it != locations.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.resize(cut);
  }
  if (const auto it = locations.find(""); it != locations.end()) return it->second;  // the file
  return {source, 0, 0};
}

void ProblemFile::fail(const std::string& field, const std::string& message) const {
  throw InvalidArgument(location(field).to_string() + ": " + field + ": " + message);
}

std::string_view to_string(ModelKind kind) {
  switch (kind) {
    case ModelKind::preset:
      return "preset";
    case ModelKind::dh:
      return "dh";
    case ModelKind::urdf:
      return "urdf";
    case ModelKind::double_integrator:
      return "double_integrator";
    case ModelKind::linear:
      return "linear";
  }
  return "unknown";
}

namespace {

using Node = YAML::Node;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t k = 0; k < words.size(); ++k) out += (k ? ", " : "") + words[k];
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// " (did you mean x?)" when a word is a likely typo of one of `options`.
std::string suggestion(const std::string& word, const std::vector<std::string>& options) {
  std::size_t best = 3;  // at most two edits away
  std::string match;
  for (const auto& o : options) {
    const std::size_t d = edit_distance(word, o);
    if (d < best) best = d, match = o;
  }
  return match.empty() ? "" : " (did you mean " + match + "?)";
}

/// The prefix of YAML's own tags (!!int is "tag:yaml.org,2002:int").
const std::string kYamlTag = "tag:yaml.org,2002:";

/// Where a mark is in `source` (the file alone when the mark is unknown). Given the UTF-8 `text`
/// the mark came from, the column counts characters, as editors do, not yaml-cpp's bytes.
SourceLocation location_of(const std::string& source, const YAML::Mark& m,
                           const std::string* text = nullptr) {
  if (m.is_null()) return {source, 0, 0};
  int column = m.column;
  // yaml-cpp's positions start after a UTF-8 byte-order mark.
  const std::size_t start = text && text->rfind("\xef\xbb\xbf", 0) == 0 ? 3 : 0;
  if (text && m.column >= 0 && m.pos >= m.column &&
      start + static_cast<std::size_t>(m.pos) <= text->size()) {
    column = 0;  // the bytes that start a character, from the line's start to the mark
    const char* const line = text->data() + start + (m.pos - m.column);
    for (int b = 0; b < m.column; ++b)
      if ((static_cast<unsigned char>(line[b]) & 0xC0) != 0x80) ++column;
  }
  return {source, m.line + 1, column + 1};
}

/// How a node reads in a message: its text for scalars (quoted when it was a quoted string).
std::string describe(const Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Scalar: {
      // Quoted, or with its explicit tag: "got 1" would hide why !!str 1 is not a number.
      const std::string& tag = node.Tag();
      if (tag == "!") return "\"" + node.Scalar() + "\"";
      if (tag.empty() || tag == "?") return node.Scalar();
      const std::string shown =
          tag.rfind(kYamlTag, 0) == 0 ? "!!" + tag.substr(kYamlTag.size()) : tag;
      return shown + " " + node.Scalar();
    }
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a mapping";
  }
  return "?";
}

/// One value in the file with its path and position (the key's position when the value is empty,
/// since yaml-cpp places an empty value at the start of the next line).
struct Entry {
  Node node;
  YAML::Mark mark;
  std::string path;
};

class Parser {
 public:
  /// `text`: the UTF-8 text parsed, for columns in characters (null: yaml-cpp's own columns).
  Parser(ProblemFile& out, const std::string* text) : out_(out), text_(text) {}

  SourceLocation at(const YAML::Mark& m) const { return location_of(out_.source, m, text_); }
  [[noreturn]] void fail(const Entry& e, const std::string& expected,
                         const std::string& got) const {
    throw InvalidArgument(at(e.mark).to_string() + ": " + e.path + ": expected " + expected +
                          ", got " + got);
  }
  [[noreturn]] void fail(const Entry& e, const std::string& expected) const {
    fail(e, expected, describe(e.node));
  }
  void record(const Entry& e) const { out_.locations[e.path] = at(e.mark); }
  ProblemFile& out() { return out_; }

 private:
  ProblemFile& out_;
  const std::string* text_;
};

/// A mapping whose keys are checked: each must be allowed and appear once.
class Map {
 public:
  Map(Parser& p, const Entry& e, std::vector<std::string> allowed)
      : p_(p), entry_(e), allowed_(std::move(allowed)) {
    if (!e.node.IsMap()) p.fail(e, "a mapping with keys " + join(allowed_));
    p.record(e);
    for (auto it = e.node.begin(); it != e.node.end(); ++it) {
      const Node key = it->first;
      if (!key.IsScalar())
        p.fail({key, key.Mark(), e.path.empty() ? "(top level)" : e.path}, "keys that are names",
               describe(key));
      const std::string name = key.Scalar();
      if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end())
        p.fail({key, key.Mark(), child(name)}, "one of the keys " + join(allowed_),
               "an unknown key" + suggestion(name, allowed_));
      if (entries_.count(name))
        p.fail({key, key.Mark(), child(name)}, "each key once", "a second '" + name + "'");
      const Node value = it->second;
      const Entry entry{value, value.IsNull() ? key.Mark() : value.Mark(), child(name)};
      entries_.emplace(name, entry);
      p.record(entry);
    }
  }

  bool has(const std::string& key) const { return entries_.count(key) > 0; }
  const Entry& get(const std::string& key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end())
      p_.fail({entry_.node, entry_.mark, child(key)}, "a value (required key)", "nothing");
    return it->second;
  }
  const Entry& entry() const { return entry_; }
  std::string child(const std::string& key) const {
    return entry_.path.empty() ? key : entry_.path + "." + key;
  }
  /// The keys present, in file order is not needed: sorted.
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [name, e] : entries_) k.push_back(name);
    return k;
  }

 private:
  Parser& p_;
  Entry entry_;
  std::vector<std::string> allowed_;
  std::map<std::string, Entry> entries_;
};

// --- scalars -------------------------------------------------------------------------------------

/// YAML's own tags for numbers and flags.
enum class ScalarKind { number, integer, flag, word };

/// A plain scalar that can be read as `kind`: not text by its quotes ("12", tag "!") or by an
/// explicit tag other than YAML's own for that kind (!!float or !!int for a number, !!int for an
/// integer, !!bool for a flag; none for a word such as free): !!str 12 is text.
bool untyped_scalar(const Node& node, ScalarKind kind) {
  if (!node.IsScalar()) return false;
  const std::string& tag = node.Tag();
  if (tag.empty() || tag == "?") return true;
  switch (kind) {
    case ScalarKind::number:
      return tag == kYamlTag + "float" || tag == kYamlTag + "int";
    case ScalarKind::integer:
      return tag == kYamlTag + "int";
    case ScalarKind::flag:
      return tag == kYamlTag + "bool";
    case ScalarKind::word:
      return false;
  }
  return false;
}

/// Any number YAML allows, including .inf and .nan (rejected by the callers that need finite).
double any_number(const Parser& p, const Entry& e) {
  if (!untyped_scalar(e.node, ScalarKind::number)) p.fail(e, "a number");
  std::string s = e.node.Scalar();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  bool negative = false;
  std::string body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body.erase(0, 1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") return negative ? -kInf : kInf;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec != std::errc() || end != body.data() + body.size() || body.empty() ||
      !(std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '.'))
    p.fail(e, "a number");
  // !!int says an integer: 1.5 tagged so is a contradiction, not a number.
  if (e.node.Tag() == kYamlTag + "int" && body.find_first_not_of("0123456789") != std::string::npos)
    p.fail(e, "an integer (it is tagged !!int)");
  return negative ? -v : v;
}

double finite(const Parser& p, const Entry& e, const std::string& unit = "") {
  const double v = any_number(p, e);
  if (!std::isfinite(v)) p.fail(e, "a finite number" + unit);
  return v;
}
double positive(const Parser& p, const Entry& e, const std::string& unit = "") {
  const double v = any_number(p, e);
  if (!std::isfinite(v) || !(v > 0.0)) p.fail(e, "a finite number > 0" + unit);
  return v;
}
double non_negative(const Parser& p, const Entry& e, const std::string& unit = "") {
  const double v = any_number(p, e);
  if (!std::isfinite(v) || !(v >= 0.0)) p.fail(e, "a finite number >= 0" + unit);
  return v;
}
double in_range(const Parser& p, const Entry& e, double lo, double hi, const std::string& why) {
  const double v = any_number(p, e);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "a number in [" << lo << ", " << hi << "] (" << why << ")";
    p.fail(e, s.str());
  }
  return v;
}
int integer(const Parser& p, const Entry& e, int lo, int hi) {
  const std::string range =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!untyped_scalar(e.node, ScalarKind::integer)) p.fail(e, range);
  const std::string& s = e.node.Scalar();
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) p.fail(e, range);
  return v;
}
bool boolean(const Parser& p, const Entry& e) {
  if (untyped_scalar(e.node, ScalarKind::flag)) {
    std::string s = e.node.Scalar();
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s == "true") return true;
    if (s == "false") return false;
  }
  p.fail(e, "true or false");
}
std::string text(const Parser& p, const Entry& e) {
  if (!e.node.IsScalar()) p.fail(e, "a text");
  return e.node.Scalar();
}
std::string choice(const Parser& p, const Entry& e, const std::vector<std::string>& options) {
  if (!e.node.IsScalar()) p.fail(e, "one of " + join(options));
  const std::string s = e.node.Scalar();
  if (std::find(options.begin(), options.end(), s) == options.end())
    p.fail(e, "one of " + join(options), "'" + s + "'" + suggestion(s, options));
  return s;
}

// --- lists ---------------------------------------------------------------------------------------

Entry item(const Entry& list, std::size_t k) {
  const Node n = list.node[k];
  return {n, n.Mark(), list.path + "[" + std::to_string(k) + "]"};
}

/// A list of finite numbers; with `scalar_ok` a single number stands for "the same for all".
std::vector<double> numbers(const Parser& p, const Entry& e, bool scalar_ok,
                            const std::string& what = "finite numbers") {
  if (scalar_ok && e.node.IsScalar()) return {finite(p, e)};
  if (!e.node.IsSequence() || e.node.size() == 0)
    p.fail(e, std::string(scalar_ok ? "a number or " : "") + "a non-empty list of " + what);
  std::vector<double> v;
  for (std::size_t k = 0; k < e.node.size(); ++k) v.push_back(finite(p, item(e, k)));
  return v;
}
Eigen::VectorXd vector(const Parser& p, const Entry& e) {
  const std::vector<double> v = numbers(p, e, false);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
Eigen::Vector3d vector3(const Parser& p, const Entry& e) {
  if (!e.node.IsSequence() || e.node.size() != 3) p.fail(e, "a list of 3 numbers");
  const Eigen::VectorXd v = vector(p, e);
  return v;
}
/// A matrix as a list of rows of equal length.
Eigen::MatrixXd matrix(const Parser& p, const Entry& e) {
  if (!e.node.IsSequence() || e.node.size() == 0) p.fail(e, "a non-empty list of rows");
  const std::size_t rows = e.node.size();
  std::size_t cols = 0;
  Eigen::MatrixXd M;
  for (std::size_t r = 0; r < rows; ++r) {
    const Entry row = item(e, r);
    const std::vector<double> v = numbers(p, row, false);
    if (r == 0) {
      cols = v.size();
      M.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    } else if (v.size() != cols) {
      p.fail(row, "a row of " + std::to_string(cols) + " numbers like the first",
             "a list of " + std::to_string(v.size()));
    }
    for (std::size_t c = 0; c < cols; ++c) M(r, c) = v[c];
  }
  return M;
}

// --- sections ------------------------------------------------------------------------------------

double angle_factor(const ProblemFile& f) {
  return f.angle_unit == AngleUnit::degree ? std::numbers::pi / 180.0 : 1.0;
}

models::DcMotor motor(Parser& p, const Entry& e) {
  const Map m(p, e, {"R", "L", "Ke", "Kt", "N", "I_m"});
  models::DcMotor motor;
  motor.resistance = positive(p, m.get("R"), " [Ohm]");
  motor.inductance = m.has("L") ? non_negative(p, m.get("L"), " [H]") : 0.0;
  motor.back_emf_constant = positive(p, m.get("Ke"), " [V s/rad]");
  motor.torque_constant = positive(p, m.get("Kt"), " [N m/A]");
  motor.gear_ratio = m.has("N") ? positive(p, m.get("N")) : 1.0;
  motor.rotor_inertia = m.has("I_m") ? non_negative(p, m.get("I_m"), " [kg m^2]") : 0.0;
  return motor;
}

void dh_section(Parser& p, const Entry& e, ProblemModel& model) {
  const Map m(p, e, {"convention", "links"});
  if (m.has("convention"))
    model.convention = choice(p, m.get("convention"), {"standard", "modified"}) == "standard"
                           ? models::DhConvention::standard
                           : models::DhConvention::modified;
  const Entry& links = m.get("links");
  if (!links.node.IsSequence() || links.node.size() == 0)
    p.fail(links, "a non-empty list of links");
  const double deg = angle_factor(p.out());
  for (std::size_t k = 0; k < links.node.size(); ++k) {
    const Entry le = item(links, k);
    const Map l(p, le, {"a", "alpha", "d", "theta", "joint", "mass", "com", "inertia", "effort"});
    models::DhRow row;
    row.a = l.has("a") ? finite(p, l.get("a"), " [m]") : 0.0;
    row.alpha = l.has("alpha") ? deg * finite(p, l.get("alpha")) : 0.0;
    row.d = l.has("d") ? finite(p, l.get("d"), " [m]") : 0.0;
    row.theta = l.has("theta") ? deg * finite(p, l.get("theta")) : 0.0;
    if (l.has("joint"))
      row.type = choice(p, l.get("joint"), {"revolute", "prismatic"}) == "revolute"
                     ? models::JointType::revolute
                     : models::JointType::prismatic;
    models::RigidBodyInertia body;
    body.mass = positive(p, l.get("mass"), " [kg]");
    if (l.has("com")) body.com = vector3(p, l.get("com"));
    if (l.has("inertia")) {
      const Map in(p, l.get("inertia"), {"xx", "yy", "zz", "xy", "xz", "yz"});
      const auto read = [&](const char* key) {
        return in.has(key) ? finite(p, in.get(key), " [kg m^2]") : 0.0;
      };
      body.inertia << read("xx"), read("xy"), read("xz"), read("xy"), read("yy"), read("yz"),
          read("xz"), read("yz"), read("zz");
      try {
        body.validate("link " + std::to_string(k + 1));
      } catch (const InvalidArgument& error) {
        p.fail(in.entry(), "a physical inertia about the centre of mass [kg m^2]",
               std::string(error.what()));
      }
    }
    model.dh_effort.push_back(l.has("effort") ? positive(p, l.get("effort"), " [N m] or [N]")
                                              : kInf);
    model.dh_rows.push_back(row);
    model.dh_bodies.push_back(body);
  }
}

void model_section(Parser& p, const Entry& e) {
  ProblemModel& model = p.out().model;
  const std::vector<std::string> kinds{"preset", "dh", "urdf", "double_integrator", "linear"};
  std::vector<std::string> allowed = kinds;
  for (const char* k : {"state_form", "rotor_inertia", "motors", "gravity"}) allowed.push_back(k);
  const Map m(p, e, allowed);
  std::vector<std::string> given;
  for (const auto& k : kinds)
    if (m.has(k)) given.push_back(k);
  if (given.size() != 1)
    p.fail(m.entry(), "exactly one of " + join(kinds),
           given.empty() ? std::string("none") : join(given));
  const std::string kind = given.front();
  const Entry& body = m.get(kind);
  if (kind == "preset") {
    model.kind = ModelKind::preset;
    const std::vector<std::string> names{"pedro_two_link", "puma600_three_joints", "ur5_like",
                                         "panda_like", "scara_like"};
    if (body.node.IsScalar()) {
      model.preset = choice(p, body, names);
    } else {
      const Map pm(p, body, {"name", "link_mass", "elbow_motor", "payload"});
      model.preset = choice(p, pm.get("name"), names);
      const auto only = [&](const std::string& key, const std::string& preset) {
        if (pm.has(key) && model.preset != preset)
          p.fail(pm.get(key), "no " + key + " for " + model.preset + " (" + preset + " only)",
                 describe(pm.get(key).node));
        return pm.has(key);
      };
      if (only("link_mass", "pedro_two_link"))
        model.pedro.link_mass =
            choice(p, pm.get("link_mass"), {"uniform_rod", "point_at_tip"}) == "uniform_rod"
                ? models::PedroArmOptions::LinkMass::uniform_rod
                : models::PedroArmOptions::LinkMass::point_at_tip;
      if (only("elbow_motor", "pedro_two_link"))
        model.pedro.elbow_motor =
            choice(p, pm.get("elbow_motor"), {"at_elbow", "at_base"}) == "at_elbow"
                ? models::PedroArmOptions::ElbowMotor::at_elbow
                : models::PedroArmOptions::ElbowMotor::at_base;
      if (only("payload", "puma600_three_joints"))
        model.payload = non_negative(p, pm.get("payload"), " [kg]");
    }
  } else if (kind == "dh") {
    model.kind = ModelKind::dh;
    dh_section(p, body, model);
  } else if (kind == "urdf") {
    model.kind = ModelKind::urdf;
    std::string file;
    if (body.node.IsMap()) {
      const Map um(p, body, {"file"});
      file = text(p, um.get("file"));
    } else {
      file = text(p, body);
    }
    if (file.empty()) p.fail(body, "a URDF file name");
    const std::filesystem::path path(file);
    model.urdf_file = path.is_absolute() ? path : p.out().directory / path;
  } else if (kind == "double_integrator") {
    model.kind = ModelKind::double_integrator;
    if (!body.node.IsNull()) {
      const Map dm(p, body, {"gain"});
      if (dm.has("gain")) model.gain = positive(p, dm.get("gain"));
    }
    model.A = Eigen::Matrix2d{{0.0, 1.0}, {0.0, 0.0}};
    model.B = Eigen::Vector2d(0.0, model.gain);
  } else {
    model.kind = ModelKind::linear;
    const Map lm(p, body, {"A", "B"});
    model.A = matrix(p, lm.get("A"));
    if (model.A.rows() != model.A.cols())
      p.fail(lm.get("A"), "a square matrix",
             std::to_string(model.A.rows()) + " x " + std::to_string(model.A.cols()));
    model.B = matrix(p, lm.get("B"));
    if (model.B.rows() != model.A.rows())
      p.fail(lm.get("B"), std::to_string(model.A.rows()) + " rows (as A)",
             std::to_string(model.B.rows()));
  }

  const bool arm = model.kind == ModelKind::preset || model.kind == ModelKind::dh ||
                   model.kind == ModelKind::urdf;
  for (const char* key : {"state_form", "rotor_inertia", "motors", "gravity"})
    if (m.has(key) && !arm)
      p.fail(m.get(key), std::string("no ") + key + " for a " + kind + " model (arm models only)",
             describe(m.get(key).node));
  if (m.has("state_form")) {
    const std::string form = choice(
        p, m.get("state_form"), {"torque", "voltage_current", "voltage_jerk", "voltage_static"});
    model.state_form_given = true;
    model.state_form = form == "torque"            ? models::ArmStateForm::torque
                       : form == "voltage_current" ? models::ArmStateForm::voltage_current
                       : form == "voltage_jerk"    ? models::ArmStateForm::voltage_jerk
                                                   : models::ArmStateForm::voltage_static;
  }
  if (m.has("rotor_inertia")) model.rotor_inertia = boolean(p, m.get("rotor_inertia"));
  if (m.has("gravity")) {
    model.gravity_given = true;
    model.gravity = vector3(p, m.get("gravity"));
  }
  if (m.has("motors")) {
    const Entry& me = m.get("motors");
    if (me.node.IsMap()) {
      model.motors.push_back(motor(p, me));
    } else if (me.node.IsSequence() && me.node.size() > 0) {
      for (std::size_t k = 0; k < me.node.size(); ++k)
        model.motors.push_back(motor(p, item(me, k)));
    } else {
      p.fail(me, "one motor (a mapping) or a list of motors, one per joint");
    }
  }
}

/// State values: finite numbers, or `free` (NaN here) for a component left free at that end.
Eigen::VectorXd state_values(const Parser& p, const Entry& e) {
  if (!e.node.IsSequence() || e.node.size() == 0)
    p.fail(e, "a non-empty list of finite numbers or free");
  Eigen::VectorXd v(static_cast<Eigen::Index>(e.node.size()));
  for (std::size_t k = 0; k < e.node.size(); ++k) {
    const Entry entry = item(e, k);
    p.record(entry);  // for the builder's checks of one joint against its limits
    const bool free = untyped_scalar(entry.node, ScalarKind::word) && entry.node.Scalar() == "free";
    double value = std::numeric_limits<double>::quiet_NaN();
    if (!free) {
      try {
        value = finite(p, entry);
      } catch (const InvalidArgument&) {
        p.fail(entry, "a finite number or free");
      }
    }
    v[static_cast<Eigen::Index>(k)] = value;
  }
  return v;
}

void boundary_section(Parser& p, const Entry& e, ProblemBoundary& b) {
  const bool linear =
      p.out().model.kind == ModelKind::double_integrator || p.out().model.kind == ModelKind::linear;
  const Map m(
      p, e,
      linear ? std::vector<std::string>{"x"} : std::vector<std::string>{"q", "dq", "i", "ddq"});
  if (linear) {
    b.x = state_values(p, m.get("x"));
    return;
  }
  b.q = state_values(p, m.get("q"));
  if (m.has("dq")) b.dq = state_values(p, m.get("dq"));
  if (m.has("i")) b.i = state_values(p, m.get("i"));
  if (m.has("ddq")) b.ddq = state_values(p, m.get("ddq"));
}

void bounds_section(Parser& p, const Entry& e) {
  ProblemFile& f = p.out();
  const Map m(p, e, {"lower", "upper"});
  f.lower = numbers(p, m.get("lower"), true);
  f.upper = numbers(p, m.get("upper"), true);
  const std::size_t n = std::max(f.lower.size(), f.upper.size());
  if (f.lower.size() != f.upper.size() && f.lower.size() != 1 && f.upper.size() != 1)
    p.fail(m.get("upper"), std::to_string(f.lower.size()) + " values as in lower",
           describe(m.get("upper").node));
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = f.lower[f.lower.size() == 1 ? 0 : k];
    const double hi = f.upper[f.upper.size() == 1 ? 0 : k];
    if (!(lo < hi)) {
      const Entry& at = m.get("upper");
      const Entry where = at.node.IsSequence() ? item(at, k) : at;
      std::ostringstream got;
      got << "lower = " << lo << " and upper = " << hi;
      p.fail(where, "lower < upper", got.str());
    }
  }
}

void cost_section(Parser& p, const Entry& e) {
  ProblemFile& f = p.out();
  const Map m(p, e,
              {"type", "eps_start", "eps_end", "weights", "final_time", "time_weight", "fuel"});
  if (m.has("type")) f.cost_type = choice(p, m.get("type"), {"time_energy", "time_fuel", "energy"});
  if (f.cost_type == "time_fuel") {
    // Paper 002's lambda T + int sum F_j |u_j|, smoothed by (eps/2) u'Wu with eps -> eps_end.
    if (m.has("time_weight")) f.time_weight = positive(p, m.get("time_weight"));
    f.fuel = {1.0};
    if (m.has("fuel")) {
      const Entry& w = m.get("fuel");
      f.fuel = numbers(p, w, true);
      for (std::size_t k = 0; k < f.fuel.size(); ++k)
        if (!(f.fuel[k] >= 0.0)) p.fail(w.node.IsSequence() ? item(w, k) : w, "fuel >= 0");
    }
  } else {
    for (const char* key : {"time_weight", "fuel"})
      if (m.has(key))
        p.fail(
            m.get(key),
            "no " + std::string(key) + " with type " + f.cost_type + " (type time_fuel has them)",
            std::string("a ") + key);
  }
  if (f.cost_type == "energy") {
    // Minimum energy in a given time: no eps continuation, T given instead of found.
    for (const char* key : {"eps_start", "eps_end"})
      if (m.has(key))
        p.fail(m.get(key), "no eps with type energy (J = int u'Wu / 2 in the given final_time)",
               std::string("a ") + key);
    if (!m.has("final_time")) p.fail(e, "a final_time [s] with type energy", "none");
    f.final_time = positive(p, m.get("final_time"), " [s]");
  } else if (m.has("final_time")) {
    p.fail(m.get("final_time"),
           "no final_time with type " + f.cost_type +
               " (T is found); type energy "
               "gives minimum energy in a fixed time",
           "a final_time");
  }
  if (m.has("eps_start")) f.eps_start = positive(p, m.get("eps_start"));
  if (m.has("eps_end")) f.eps_end = positive(p, m.get("eps_end"));
  if (!(f.eps_end <= f.eps_start)) {
    std::ostringstream got;
    got << "eps_end = " << f.eps_end << " above eps_start = " << f.eps_start;
    p.fail(m.has("eps_end") ? m.get("eps_end") : m.get("eps_start"), "eps_end <= eps_start",
           got.str());
  }
  if (m.has("weights")) {
    const Entry& w = m.get("weights");
    f.weights = numbers(p, w, true);
    for (std::size_t k = 0; k < f.weights.size(); ++k)
      if (!(f.weights[k] > 0.0)) p.fail(w.node.IsSequence() ? item(w, k) : w, "weights > 0");
  }
}

void solver_section(Parser& p, const Entry& e) {
  ProblemSolver& s = p.out().solver;
  const Map m(p, e,
              {"tolerance", "intermediate_tolerance", "bc_tolerance", "max_nodes", "initial_nodes",
               "max_newton_iterations", "max_mesh_iterations", "final_time_guess",
               "final_time_search", "max_steps", "eps_factor", "min_eps_factor", "max_eps_factor",
               "max_time_rise", "step_mesh_growth", "step_mesh_slack", "balanced_start",
               "hamiltonian_homotopy", "moving_target_start"});
  if (m.has("tolerance"))
    s.tolerance = in_range(p, m.get("tolerance"), 1e-13, 0.1,
                           "a relative residual: below 1e-13 rounding errors prevent it, above "
                           "0.1 it means nothing");
  if (m.has("intermediate_tolerance")) {
    const Entry& e = m.get("intermediate_tolerance");
    s.intermediate_tolerance = any_number(p, e);
    if (!(s.intermediate_tolerance == 0.0 ||
          (s.intermediate_tolerance >= 1e-13 && s.intermediate_tolerance <= 0.1)))
      p.fail(e, "0 (every step at tolerance) or a relative residual in [1e-13, 0.1]");
  }
  if (m.has("bc_tolerance"))
    s.bc_tolerance =
        in_range(p, m.get("bc_tolerance"), 1e-14, 1e-3, "below 1e-14 rounding errors prevent it");
  if (m.has("initial_nodes")) s.initial_nodes = integer(p, m.get("initial_nodes"), 3, 100000);
  if (m.has("max_nodes")) s.max_nodes = integer(p, m.get("max_nodes"), 3, 10000000);
  if (s.max_nodes < s.initial_nodes)
    p.fail(m.has("max_nodes") ? m.get("max_nodes") : m.get("initial_nodes"),
           "max_nodes >= initial_nodes",
           std::to_string(s.max_nodes) + " < " + std::to_string(s.initial_nodes));
  if (m.has("max_newton_iterations"))
    s.max_newton_iterations = integer(p, m.get("max_newton_iterations"), 1, 1000);
  if (m.has("max_mesh_iterations"))
    s.max_mesh_iterations = integer(p, m.get("max_mesh_iterations"), 1, 1000);
  if (m.has("final_time_guess"))
    s.final_time_guess = positive(p, m.get("final_time_guess"), " [s]");
  if (m.has("final_time_search"))
    s.final_time_search = integer(p, m.get("final_time_search"), 0, 100);
  if (m.has("max_steps")) s.max_steps = integer(p, m.get("max_steps"), 1, 100000);
  if (m.has("max_time_rise")) {
    s.max_time_rise = any_number(p, m.get("max_time_rise"));
    if (!(s.max_time_rise >= 0.0)) p.fail(m.get("max_time_rise"), "a share >= 0");
  }
  if (m.has("step_mesh_growth")) {
    s.step_mesh_growth = any_number(p, m.get("step_mesh_growth"));
    if (!(s.step_mesh_growth >= 1.0 && std::isfinite(s.step_mesh_growth)))
      p.fail(m.get("step_mesh_growth"), "a finite factor >= 1");
  }
  if (m.has("step_mesh_slack"))
    s.step_mesh_slack = integer(p, m.get("step_mesh_slack"), 0, 10000000);
  if (m.has("balanced_start")) s.balanced_start = boolean(p, m.get("balanced_start"));
  if (m.has("hamiltonian_homotopy"))
    s.hamiltonian_homotopy = boolean(p, m.get("hamiltonian_homotopy"));
  if (m.has("moving_target_start"))
    s.moving_target_start = boolean(p, m.get("moving_target_start"));
  const auto factor = [&](const char* key, double& value) {
    if (m.has(key)) value = any_number(p, m.get(key));
    if (!(value > 0.0 && value < 1.0)) p.fail(m.get(key), "a number in (0, 1)");
  };
  factor("eps_factor", s.eps_factor);
  factor("min_eps_factor", s.min_eps_factor);
  factor("max_eps_factor", s.max_eps_factor);
  if (!(s.min_eps_factor <= s.eps_factor && s.eps_factor <= s.max_eps_factor)) {
    std::ostringstream got;
    got << s.min_eps_factor << ", " << s.eps_factor << ", " << s.max_eps_factor;
    p.fail(m.entry(), "min_eps_factor <= eps_factor <= max_eps_factor", got.str());
  }
}

void checks_section(Parser& p, const Entry& e) {
  ProblemChecks& c = p.out().checks;
  const Map m(p, e, {"final_state_error", "hamiltonian", "minimum_condition"});
  if (m.has("final_state_error")) c.final_state_error = positive(p, m.get("final_state_error"));
  if (m.has("hamiltonian")) c.hamiltonian = positive(p, m.get("hamiltonian"));
  if (m.has("minimum_condition")) c.minimum_condition = positive(p, m.get("minimum_condition"));
}

void output_section(Parser& p, const Entry& e) {
  const Map m(p, e, {"directory", "plots", "sample_period"});
  if (m.has("directory")) {
    p.out().output_directory = text(p, m.get("directory"));
    if (p.out().output_directory.empty()) p.fail(m.get("directory"), "a directory name");
  }
  if (m.has("plots")) p.out().plots = boolean(p, m.get("plots"));
  if (m.has("sample_period")) p.out().sample_period = positive(p, m.get("sample_period"), " [s]");
}

ProblemFile parse(const Node& root, const std::string& source,
                  const std::filesystem::path& directory, const std::string* utf8_text) {
  ProblemFile f;
  f.source = source;
  f.directory = directory;
  Parser p(f, utf8_text);
  const Entry top{root, root.IsNull() ? YAML::Mark() : root.Mark(), ""};
  if (!root.IsMap()) {
    throw InvalidArgument(p.at(top.mark).to_string() +
                          ": (top level): expected a mapping with keys model, start, target, "
                          "bounds, ..., got " +
                          describe(root));
  }
  const Map m(p, top,
              {"name", "description", "angle_unit", "model", "bounds", "start", "target", "cost",
               "solver", "checks", "output"});
  if (m.has("name")) f.name = text(p, m.get("name"));
  if (m.has("description")) f.description = text(p, m.get("description"));
  if (m.has("angle_unit"))
    f.angle_unit = choice(p, m.get("angle_unit"), {"deg", "rad"}) == "deg" ? AngleUnit::degree
                                                                           : AngleUnit::radian;
  model_section(p, m.get("model"));
  boundary_section(p, m.get("start"), f.start);
  boundary_section(p, m.get("target"), f.target);
  if (m.has("bounds")) bounds_section(p, m.get("bounds"));
  if (m.has("cost")) cost_section(p, m.get("cost"));
  if (m.has("solver")) solver_section(p, m.get("solver"));
  if (m.has("checks")) checks_section(p, m.get("checks"));
  if (m.has("output")) output_section(p, m.get("output"));
  return f;
}

/// The offset of the first byte that breaks UTF-8 in `text` (overlong forms, surrogates and code
/// points past U+10FFFF included), or npos.
std::size_t invalid_utf8(const std::string& text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = byte(i);
    const int length = lead < 0x80                   ? 1
                       : lead >= 0xc2 && lead < 0xe0 ? 2
                       : lead >= 0xe0 && lead < 0xf0 ? 3
                       : lead >= 0xf0 && lead < 0xf5 ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (int k = 1; k < length; ++k)
      if ((byte(i + k) & 0xc0) != 0x80) return i;
    const unsigned char second = length > 1 ? byte(i + 1) : 0;
    if ((lead == 0xe0 && second < 0xa0) || (lead == 0xed && second >= 0xa0) ||
        (lead == 0xf0 && second < 0x90) || (lead == 0xf4 && second >= 0x90))
      return i;
    i += length;
  }
  return std::string::npos;
}

/// "source:line:column" of a byte offset.
std::string position_of(const std::string& text, std::size_t offset, const std::string& source) {
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + offset, '\n');
  const std::size_t line_start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column =
      offset - (line_start == std::string::npos || offset == 0 ? 0 : line_start + 1) + 1;
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

/// yaml-cpp decodes UTF-16 and UTF-32 into UTF-8 without checking them: a lone surrogate comes
/// out as bytes that are not UTF-8. Every key and scalar of the document is checked instead.
void check_decoded_text(const Node& node, const std::string& source) {
  if (node.IsScalar()) {
    if (invalid_utf8(node.Scalar()) != std::string::npos)
      throw InvalidArgument(location_of(source, node.Mark()).to_string() +
                            ": (YAML): expected Unicode text, got a value that is not (a lone "
                            "surrogate in UTF-16?)");
  } else if (node.IsSequence()) {
    for (const Node& item : node) check_decoded_text(item, source);
  } else if (node.IsMap()) {
    for (const auto& pair : node) {
      check_decoded_text(pair.first, source);
      check_decoded_text(pair.second, source);
    }
  }
}

/// A UTF-16 or UTF-32 text (by its byte-order mark), which yaml-cpp converts itself.
bool is_wide(const std::string& text) {
  return text.size() >= 2 &&
         ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff') ||
          (text.size() >= 4 && text.compare(0, 4, std::string("\0\0\xfe\xff", 4)) == 0));
}

Node load(const std::string& text, const std::string& source) {
  // YAML text is Unicode; a UTF-16 or UTF-32 file yaml-cpp converts itself, anything else must
  // be UTF-8 (the summary, JSON, carries the names on).
  const bool wide = is_wide(text);
  if (!wide) {
    const std::size_t bad = invalid_utf8(text);
    if (bad != std::string::npos) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(text[bad]));
      throw InvalidArgument(position_of(text, bad, source) +
                            ": (YAML): expected UTF-8 text, got the byte " + hex);
    }
  }
  std::vector<Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InvalidArgument(location_of(source, e.mark, wide ? nullptr : &text).to_string() +
                          ": (YAML): expected valid YAML, got " + e.msg);
  }
  // A second document would be ignored, its keys unchecked: one document per problem.
  for (std::size_t k = 1; k < documents.size(); ++k)
    if (!documents[k].IsNull())
      throw InvalidArgument(
          location_of(source, documents[k].Mark(), wide ? nullptr : &text).to_string() +
          ": (YAML): expected one document, got a second one (after ---)");
  if (wide && !documents.empty()) check_decoded_text(documents.front(), source);
  return documents.empty() ? Node() : documents.front();
}

}  // namespace

ProblemFile parse_problem_string(const std::string& text, const std::string& source,
                                 const std::filesystem::path& directory) {
  return parse(load(text, source), source, directory, is_wide(text) ? nullptr : &text);
}

ProblemFile parse_problem_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read problem file " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  return parse_problem_string(text.str(), path.string(), dir);
}

}  // namespace mintime::io
