// `quatcam quat ...`: a quaternion calculator for students and engineers. Each subcommand reads
// quaternions in any notation of math/quaternion_text.h, calls the math module and prints the
// result as text (fmt) or, with --json, as one JSON object (nlohmann). Numbers print as the
// shortest text that reads back to the same double (at most 17 significant digits). Angles are
// degrees unless --rad. Errors are thrown (InputError naming the argument); main prints them.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "base/error.h"
#include "cli/commands.h"
#include "math/interpolation.h"
#include "math/quaternion.h"
#include "math/quaternion_text.h"
#include "math/rotation.h"

namespace quatcam::cli {
namespace {

namespace qm = quatcam::math;
using Json = nlohmann::ordered_json;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Options shared by the subcommands; each subcommand uses the ones it declares.
struct QuatOptions {
  std::vector<std::string> args;
  bool json = false;
  bool rad = false;        // angles in and out in radians
  bool normalize = false;  // explicitly use q/|q| for rotations, whatever |q|
  bool long_way = false;   // slerp: Arc::long_way
  bool world = false;      // integrate: W in world axes (default body)
  std::string euler = "ZYX";
};

// ---- reading arguments ---------------------------------------------------------------------

SourceLoc argument(const std::string& name) { return SourceLoc{"argument " + name, 0, 0}; }

Eigen::Quaterniond read_quaternion(const std::string& text, const std::string& name) {
  return qm::parse_quaternion(text, argument(name));
}

double read_number(const std::string& text, const std::string& name) {
  return qm::parse_number(text, argument(name));
}

// A quaternion used as a rotation: normalised when within 1e-3 of unit length (CONVENTIONS'
// input rule: 0.7071+0.7071k is a quarter turn), or any non-zero quaternion when the user asked
// for --normalize.
Eigen::Quaterniond as_rotation(const Eigen::Quaterniond& q, const std::string& name, bool normalize) {
  const SourceLoc loc = argument(name);
  if (normalize && std::isfinite(qm::norm(q)) && qm::norm(q) > 0.0) return qm::normalized(q);
  try {
    return qm::normalized_within(q, qm::kInputUnitTolerance, loc);
  } catch (const InputError& e) {
    if (normalize || !(qm::norm(q) > 0.0) || !std::isfinite(qm::norm(q))) throw;
    throw InputError(loc, e.message() + "; pass --normalize to use q/|q|");
  }
}

void require_count(const QuatOptions& o, std::size_t count, const std::string& usage) {
  if (o.args.size() != count) {
    throw InputError(fmt::format("quat {} takes {} argument{}, got {}", usage, count,
                                 count == 1 ? "" : "s", o.args.size()));
  }
}

double angle_in(double value, const QuatOptions& o) { return o.rad ? value : value / kRadToDeg; }
double angle_out(double rad, const QuatOptions& o) { return o.rad ? rad : rad * kRadToDeg; }
const char* angle_unit(const QuatOptions& o) { return o.rad ? "rad" : "deg"; }
std::string angle_key(const std::string& base, const QuatOptions& o) {
  return base + (o.rad ? "_rad" : "_deg");
}

// ---- text --------------------------------------------------------------------------------------

std::string num(double v) { return fmt::format("{}", v + 0.0); }  // shortest round trip; −0 → 0

std::string list(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v[i]);
  return out + "]";
}

std::string matrix_rows(const Eigen::MatrixXd& m, const std::string& indent) {
  std::string out;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out += (r ? indent : std::string()) + list(m.row(r).transpose()) + "\n";
  }
  return out;
}

// The course's written form, all four parts: "0.5 - 0.5i + 0j + 0.5k".
std::string written(const Eigen::Quaterniond& q) {
  std::string out = num(q.w());
  const double parts[3] = {q.x(), q.y(), q.z()};
  const char units[3] = {'i', 'j', 'k'};
  for (int i = 0; i < 3; ++i) {
    const double p = parts[i] + 0.0;
    out += (std::signbit(p) ? " - " : " + ") + num(std::abs(p)) + units[i];
  }
  return out;
}

void print_quaternion(const Eigen::Quaterniond& q) {
  fmt::print("{}\n", written(q));
  fmt::print("  wxyz: {}\n", list(qm::to_wxyz_vector(q)));
  fmt::print("  xyzw: {}\n", list(q.coeffs()));  // Eigen's coeffs() is (x, y, z, w)
  fmt::print("  norm: {}\n", num(qm::norm(q)));
}

// ---- JSON --------------------------------------------------------------------------------------

Json json_quaternion(const Eigen::Quaterniond& q) {
  return Json{{"w", q.w() + 0.0}, {"x", q.x() + 0.0}, {"y", q.y() + 0.0}, {"z", q.z() + 0.0}};
}
Json json_list(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i] + 0.0);
  return out;
}
Json json_rows(const Eigen::MatrixXd& m) {
  Json out = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(json_list(m.row(r).transpose()));
  return out;
}
void print_json(const Json& j) { fmt::print("{}\n", j.dump()); }

Json json_result(const Eigen::Quaterniond& q) {
  return Json{{"result", json_quaternion(q)}, {"norm", qm::norm(q)}};
}

void print_result(const Eigen::Quaterniond& q, const QuatOptions& o) {
  if (o.json) {
    print_json(json_result(q));
  } else {
    print_quaternion(q);
  }
}

// ---- show: every representation ---------------------------------------------------------------

void show(const Eigen::Quaterniond& q, const QuatOptions& o, const qm::EulerSequence& seq) {
  const double n = qm::norm(q);
  const bool unit = qm::is_unit(q, qm::kInputUnitTolerance);  // counts as unit for input
  const bool rotation_defined = std::isfinite(n) && n > 0.0;
  Json j;
  j["quaternion"] = json_quaternion(q);
  j["wxyz"] = json_list(qm::to_wxyz_vector(q));
  j["xyzw"] = json_list(q.coeffs());  // Eigen's coeffs() is (x, y, z, w)
  j["norm"] = n;
  j["unit"] = unit;
  if (!o.json) {
    fmt::print("quaternion   {}\n", written(q));
    fmt::print("wxyz         {}\n", list(qm::to_wxyz_vector(q)));
    fmt::print("xyzw         {}\n", list(q.coeffs()));
    fmt::print("norm         {}{}\n", num(n), unit ? " (unit)" : "");
  }
  if (rotation_defined) {
    // S_q(p) = q p q⁻¹ is a rotation for every non-zero q: the rotation of q/|q| (the input
    // rule's normalisation within 1e-3), said so when |q| is off 1 beyond it.
    const Eigen::Quaterniond r = qm::normalized(q);
    const qm::AxisAngle aa = qm::to_axis_angle(r);
    const qm::EulerAngles e = qm::to_euler(r, seq);
    const Eigen::Matrix3d m = qm::to_rotation_matrix(r);
    const Eigen::Vector3d euler_out = e.angles_rad.unaryExpr([&](double a) { return angle_out(a, o); });
    j["rotation"] = Json{{"of_normalized", !unit},
                         {"axis", json_list(aa.unit_axis)},
                         {angle_key("angle", o), angle_out(aa.angle_rad, o)},
                         {"matrix", json_rows(m)},
                         {"euler", Json{{"order", qm::to_string(seq)},
                                        {angle_key("angles", o), json_list(euler_out)},
                                        {"gimbal_lock", e.gimbal_lock}}}};
    if (!o.json) {
      if (!unit) {
        fmt::print("rotation     of q/|q| (|q| = {} is not within 1e-3 of 1)\n", num(n));
      }
      fmt::print("axis-angle   {} {} about {}\n", num(angle_out(aa.angle_rad, o)), angle_unit(o),
                 list(aa.unit_axis));
      fmt::print("matrix       {}", matrix_rows(m, "             "));
      fmt::print("euler {}    {} {}{}\n", qm::to_string(seq), list(euler_out), angle_unit(o),
                 e.gimbal_lock ? "  (gimbal lock: the first and third axes coincide, only their "
                                 "combined turn is determined; the third angle is set to 0)"
                               : "");
    }
  } else {
    j["rotation"] = nullptr;
    if (!o.json) fmt::print("rotation     none (a zero or non-finite quaternion is no rotation)\n");
  }
  const Eigen::Matrix4d left = qm::left_matrix(q), right = qm::right_matrix(q);
  j["left_matrix"] = json_rows(left);
  j["right_matrix"] = json_rows(right);
  if (o.json) {
    print_json(j);
  } else {
    fmt::print("M(q)         {}", matrix_rows(left, "             "));
    fmt::print("  (p -> q p on (w, x, y, z) columns; p -> p q:)\n");
    fmt::print("             {}", matrix_rows(right, "             "));
  }
}

// ---- the subcommands -----------------------------------------------------------------------------

using Action = void (*)(const QuatOptions&);

void run_show(const QuatOptions& o) {
  require_count(o, 1, "show Q");
  const qm::EulerSequence seq = qm::parse_euler_order(o.euler, argument("--euler"));
  show(read_quaternion(o.args[0], "Q"), o, seq);
}

void run_mul(const QuatOptions& o) {
  if (o.args.size() < 2) {
    throw InputError(fmt::format("quat mul Q1 Q2 [Q3 ...] takes at least 2 quaternions, got {}", o.args.size()));
  }
  Eigen::Quaterniond product = read_quaternion(o.args[0], "Q1");
  for (std::size_t i = 1; i < o.args.size(); ++i) {
    product = qm::multiply(product, read_quaternion(o.args[i], fmt::format("Q{}", i + 1)));
  }
  print_result(product, o);
}

void run_conj(const QuatOptions& o) {
  require_count(o, 1, "conj Q");
  print_result(qm::conjugate(read_quaternion(o.args[0], "Q")), o);
}

void require_nonzero(const Eigen::Quaterniond& q, const std::string& name, const std::string& why) {
  if (!(qm::norm(q) > 0.0)) {
    throw InputError(argument(name), fmt::format("quaternion {} is zero; {}", qm::to_string_wxyz(q), why));
  }
}

void run_inv(const QuatOptions& o) {
  require_count(o, 1, "inv Q");
  const Eigen::Quaterniond q = read_quaternion(o.args[0], "Q");
  require_nonzero(q, "Q", "it has no inverse");
  print_result(qm::inverse(q), o);
}

void run_exp(const QuatOptions& o) {
  require_count(o, 1, "exp Q");
  print_result(qm::exp(read_quaternion(o.args[0], "Q")), o);
}

void run_log(const QuatOptions& o) {
  require_count(o, 1, "log Q");
  const Eigen::Quaterniond q = read_quaternion(o.args[0], "Q");
  require_nonzero(q, "Q", "log 0 is undefined");
  print_result(qm::log(q), o);
}

void run_pow(const QuatOptions& o) {
  require_count(o, 2, "pow Q T");
  const Eigen::Quaterniond q = read_quaternion(o.args[0], "Q");
  const double t = read_number(o.args[1], "T");
  if (t <= 0.0) require_nonzero(q, "Q", fmt::format("0^{} is undefined", num(t)));
  print_result(qm::pow(q, t), o);
}

void run_rotate(const QuatOptions& o) {
  require_count(o, 4, "rotate Q VX VY VZ");
  const Eigen::Quaterniond q = as_rotation(read_quaternion(o.args[0], "Q"), "Q", o.normalize);
  const Eigen::Vector3d v(read_number(o.args[1], "VX"), read_number(o.args[2], "VY"),
                          read_number(o.args[3], "VZ"));
  const Eigen::Vector3d r = qm::rotate(q, v);  // q checked unit just above
  if (o.json) {
    print_json(Json{{"vector", json_list(r)}});
  } else {
    fmt::print("{}\n", list(r));
  }
}

void run_slerp(const QuatOptions& o) {
  require_count(o, 3, "slerp Q1 Q2 T");
  const Eigen::Quaterniond a = as_rotation(read_quaternion(o.args[0], "Q1"), "Q1", o.normalize);
  const Eigen::Quaterniond b = as_rotation(read_quaternion(o.args[1], "Q2"), "Q2", o.normalize);
  const double t = read_number(o.args[2], "T");
  if (o.long_way && a.coeffs() == -b.coeffs()) {  // coeffs() (x, y, z, w): b is exactly −a
    throw InputError(argument("Q2"), "--long-way from q to -q has no defined arc (every great circle joins them)");
  }
  print_result(qm::slerp(a, b, t, o.long_way ? qm::Arc::long_way : qm::Arc::shortest), o);
}

void run_squad(const QuatOptions& o) {
  require_count(o, 5, "squad Q0 Q1 Q2 Q3 T");
  std::vector<Eigen::Quaterniond> k;
  for (int i = 0; i < 4; ++i) {
    const std::string name = fmt::format("Q{}", i);
    k.push_back(as_rotation(read_quaternion(o.args[static_cast<std::size_t>(i)], name), name, o.normalize));
  }
  const double t = read_number(o.args[4], "T");
  print_result(qm::squad_segment(k[0], k[1], k[2], k[3], t), o);
}

void run_dist(const QuatOptions& o) {
  require_count(o, 2, "dist Q1 Q2");
  const Eigen::Quaterniond a = as_rotation(read_quaternion(o.args[0], "Q1"), "Q1", o.normalize);
  const Eigen::Quaterniond b = as_rotation(read_quaternion(o.args[1], "Q2"), "Q2", o.normalize);
  const double angle = angle_out(qm::angular_distance(a, b), o);
  if (o.json) {
    print_json(Json{{angle_key("angle", o), angle}});
  } else {
    fmt::print("{} {}\n", num(angle), angle_unit(o));
  }
}

void run_from_euler(const QuatOptions& o) {
  require_count(o, 4, "from-euler ORDER A B C");
  const qm::EulerSequence seq = qm::parse_euler_order(o.args[0], argument("ORDER"));
  const Eigen::Vector3d angles(angle_in(read_number(o.args[1], "A"), o),
                               angle_in(read_number(o.args[2], "B"), o),
                               angle_in(read_number(o.args[3], "C"), o));
  show(qm::from_euler(seq, angles), o, seq);
}

void run_from_axis_angle(const QuatOptions& o) {
  require_count(o, 4, "from-axis-angle AX AY AZ ANGLE");
  const Eigen::Vector3d axis(read_number(o.args[0], "AX"), read_number(o.args[1], "AY"),
                             read_number(o.args[2], "AZ"));
  if (axis.lpNorm<Eigen::Infinity>() == 0.0) {
    throw InputError(argument("AX AY AZ"), "the axis (0, 0, 0) is zero; a rotation axis needs a direction");
  }
  const double angle = angle_in(read_number(o.args[3], "ANGLE"), o);
  show(qm::from_axis_angle(axis, angle), o, qm::parse_euler_order(o.euler, argument("--euler")));
}

void run_from_matrix(const QuatOptions& o) {
  Eigen::Matrix3d m;
  if (o.args.size() == 1) {
    m = qm::parse_matrix3(o.args[0], argument("M"));
  } else if (o.args.size() == 9) {
    for (int i = 0; i < 9; ++i) {
      m(i / 3, i % 3) = read_number(o.args[static_cast<std::size_t>(i)], fmt::format("R{}{}", i / 3, i % 3));
    }
  } else {
    throw InputError(fmt::format(
        "quat from-matrix takes one matrix '[[r00, r01, r02], [..], [..]]' or 9 numbers by rows, got {} arguments",
        o.args.size()));
  }
  // CONVENTIONS' input rule: orthonormal to 1e-3, projected to the nearest rotation.
  show(qm::rotation_within(m, qm::kInputUnitTolerance, argument("M"), "the matrix"), o,
       qm::parse_euler_order(o.euler, argument("--euler")));
}

// Angular velocities print in deg/s (rad/s with --rad).
std::string rate_key(const std::string& base, const QuatOptions& o) { return base + (o.rad ? "_rad_s" : "_deg_s"); }

void run_omega(const QuatOptions& o) {
  require_count(o, 3, "omega Q0 Q1 DT");
  const Eigen::Quaterniond a = as_rotation(read_quaternion(o.args[0], "Q0"), "Q0", o.normalize);
  const Eigen::Quaterniond b = as_rotation(read_quaternion(o.args[1], "Q1"), "Q1", o.normalize);
  const double dt = read_number(o.args[2], "DT");
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError(argument("DT"), fmt::format("DT = {} s; expected a positive time in seconds", num(dt)));
  }
  const qm::AngularVelocity w = qm::angular_velocity_between(a, b, dt);
  const Eigen::Vector3d body = angle_out(1.0, o) * w.body, world = angle_out(1.0, o) * w.world;
  if (o.json) {
    print_json(Json{{rate_key("angular_velocity_body", o), json_list(body)},
                    {rate_key("angular_velocity_world", o), json_list(world)}});
  } else {
    fmt::print("body   {} {}/s\n", list(body), angle_unit(o));
    fmt::print("world  {} {}/s\n", list(world), angle_unit(o));
  }
}

void run_integrate(const QuatOptions& o) {
  require_count(o, 5, "integrate Q WX WY WZ DT");
  const Eigen::Quaterniond q = as_rotation(read_quaternion(o.args[0], "Q"), "Q", o.normalize);
  const Eigen::Vector3d w(angle_in(read_number(o.args[1], "WX"), o), angle_in(read_number(o.args[2], "WY"), o),
                          angle_in(read_number(o.args[3], "WZ"), o));
  const double dt = read_number(o.args[4], "DT");
  print_result(qm::integrate_angular_velocity(q, w, dt, o.world ? qm::RateFrame::world : qm::RateFrame::body), o);
}

struct Spec {
  const char* name;
  const char* args;
  const char* help;
  Action action;
  bool angles, rotation, euler, long_way;
  bool frame = false;  // --world
};

}  // namespace

void add_quat_command(CLI::App& app, GlobalFlags& flags, int& exit_code) {
  CLI::App* quat = app.add_subcommand(
      "quat",
      "Quaternion calculator. Q is any notation: 0.7071+0.7071k, wxyz:[w,x,y,z], xyzw:[x,y,z,w], "
      "{w: ..,x: ..,y: ..,z: ..}, {axis: [..], angle_deg: ..}, {euler_deg: [..], order: ZYX}, "
      "{matrix: [[..],[..],[..]]}. Arguments may start with '-' (-i, -0.5+0.5k): no -- needed.");
  quat->require_subcommand(0, 1);  // none: main prints quat's usage (unfinished_command)
  const Spec specs[] = {
      {"show", "Q", "Print wxyz, xyzw, norm, axis-angle, matrix, Euler angles, M(q)", run_show, true, false, true, false},
      {"mul", "Q1 Q2 [Q3 ...]", "Hamilton product Q1 Q2 ... (\"Q2 then Q1\" as rotations)", run_mul, false, false, false, false},
      {"conj", "Q", "Conjugate (w, -x, -y, -z)", run_conj, false, false, false, false},
      {"inv", "Q", "Inverse conj(q) / |q|^2", run_inv, false, false, false, false},
      {"exp", "Q", "Exponential e^w (cos|v| + v/|v| sin|v|)", run_exp, false, false, false, false},
      {"log", "Q", "Principal logarithm (ln|q|, u theta)", run_log, false, false, false, false},
      {"pow", "Q T", "Real power q^T = |q|^T (cos T theta + u sin T theta)", run_pow, false, false, false, false},
      {"rotate", "Q VX VY VZ", "Rotate the vector: q (0, v) conj(q)", run_rotate, false, true, false, false},
      {"slerp", "Q1 Q2 T", "Spherical interpolation, shorter arc unless --long-way", run_slerp, false, true, false, true},
      {"squad", "Q0 Q1 Q2 Q3 T", "Shoemake's squad between Q1 (T=0) and Q2 (T=1)", run_squad, false, true, false, false},
      {"dist", "Q1 Q2", "Angle of the rotation from Q1 to Q2 (q and -q equal)", run_dist, true, true, false, false},
      {"from-euler", "ORDER A B C", "From Euler angles, SciPy's naming (ZYX intrinsic, zyx extrinsic)", run_from_euler, true, false, false, false},
      {"from-axis-angle", "AX AY AZ ANGLE", "From an axis (any length, not zero) and an angle", run_from_axis_angle, true, false, true, false},
      {"from-matrix", "M | R00 .. R22", "From a rotation matrix, by rows", run_from_matrix, true, false, true, false},
      {"omega", "Q0 Q1 DT", "Constant angular velocity (deg/s) taking Q0 to Q1 in DT seconds, body and world axes", run_omega, true, true, false, false},
      {"integrate", "Q WX WY WZ DT", "Q turned by the constant angular velocity W (deg/s, body axes unless --world) for DT seconds: q exp(W DT/2)", run_integrate, true, true, false, false, true},
  };
  for (const Spec& spec : specs) {
    auto options = std::make_shared<QuatOptions>();
    CLI::App* sub = quat->add_subcommand(spec.name, fmt::format("{}: {}", spec.args, spec.help));
    sub->footer(fmt::format("Arguments: {}", spec.args));
    // The arguments are taken in order from what CLI11 leaves over, not from a positional option:
    // so a quaternion like -i or -0.5+0.5k needs no "--", and "[[1, 0, 0], ...]" is not split
    // at its commas the way CLI11 splits a bracketed value for a vector option.
    sub->allow_extras(true);
    sub->fallthrough(false);
    sub->add_flag("--json", options->json, "Print one JSON object");
    // The global flags, which the other subcommands leave to main's parser: here an unknown
    // word stays an argument (no fallthrough), so they are declared again. -q and -v cannot be
    // quaternions, and CLI11 still reads -0.5 or -0.5+0.5i as an argument (a digit after '-').
    sub->add_flag("-q,--quiet", flags.quiet, "As before the subcommand: no informational output");
    sub->add_flag("-v,--verbose", flags.verbose, "As before the subcommand: more diagnostics");
    if (spec.angles) sub->add_flag("--rad", options->rad, "Angles in radians (default degrees)");
    if (spec.rotation) {
      sub->add_flag("--normalize", options->normalize,
                    "Use q/|q| for any non-zero q (default: |q| must be within 1e-3 of 1, and is normalised)");
    }
    if (spec.euler) sub->add_option("--euler", options->euler, "Euler order to print (default ZYX)");
    if (spec.long_way) sub->add_flag("--long-way", options->long_way, "Keep Q2's sign: the longer arc");
    if (spec.frame) sub->add_flag("--world", options->world, "W is in world axes: exp(W DT/2) q");
    const Action action = spec.action;
    const std::string args_text = spec.args;
    sub->callback([options, action, sub, args_text, &exit_code] {
      options->args = sub->remaining();
      if (options->args.empty()) {
        throw InputError(fmt::format("quat {} needs {} (see quatcam quat {} --help)", sub->get_name(),
                                     args_text, sub->get_name()));
      }
      action(*options);
      exit_code = 0;
    });
  }
}

}  // namespace quatcam::cli
