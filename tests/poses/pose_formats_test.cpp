// Each pose format against a frame computed by hand here, not by the code under test.
//
// The hand-computed frame ("kTurned"): a camera at c = (1, 2, 3), turned 90° about +Y
// (camera-to-world, OpenGL camera frame):
//   q_gl = (cos 45°, sin 45° (0, 1, 0)) = wxyz(s, 0, s, 0), s = √½.
//   R_gl = R_y(90°) = [[0, 0, 1], [0, 1, 0], [−1, 0, 0]]: the camera's X axis is world (0, 0, −1),
//   its Y axis world (0, 1, 0), its Z axis world (1, 0, 0); it looks along −Z = world (−1, 0, 0).
//   camera_to_world (rows) = [[0, 0, 1, 1], [0, 1, 0, 2], [−1, 0, 0, 3], [0, 0, 0, 1]].
// OpenCV optical frame = OpenGL frame turned 180° about X: columns 2 and 3 of R negated,
//   R_cv = [[0, 0, −1], [0, −1, 0], [−1, 0, 0]]: x right = (0, 0, −1), y down = (0, −1, 0),
//   z forward = (−1, 0, 0) (the view direction); det = +1.
//   R_cv is the 180° turn about u = (1, 0, −1)/√2 (2uuᵀ − I = R_cv), so
//   q_cv = wxyz(0, s, 0, −s); TUM writes it xyzw: (s, 0, −s, 0), position (1, 2, 3).
// COLMAP, world-to-camera of the OpenCV frame: R_cw = R_cvᵀ = R_cv (symmetric),
//   q_cw = conj(q_cv) = wxyz(0, −s, 0, s), t = −R_cw c = −(−3, −2, −1) = (3, 2, 1);
//   check: centre −R_cwᵀ t = −R_cv (3, 2, 1) = −(−1, −2, −3) = (1, 2, 3).
// A world point one metre ahead and one to the right: P = (0, 2, 2).
//   In the OpenCV frame: R_cw P + t = (−2, −2, 0) + (3, 2, 1) = (1, 0, 1).
//   With fx = fy = 100, cx = 320, cy = 240 (quatcam/OpenCV pixels) it lands at u = 420, v = 240,
//   the centre of pixel column 420, row 240. COLMAP and nerfstudio put that centre at
//   (420.5, 240.5): their principal point is (320.5, 240.5).

#include "poses/pose_formats.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "math/quaternion.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"

namespace quatcam::poses {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_input_error;
using quatcam::test::kNoSourceLoc;

using Json = nlohmann::ordered_json;

const double kS = std::sqrt(0.5);
// Exact decimal inputs only pass through one or two products with 0, ±1 and s, plus one
// quaternion rotation of the camera centre (COLMAP's t): a few ulps of values of size 3.
constexpr double kTol = 1e-14;

camera::Intrinsics hand_intrinsics() { return {100.0, 100.0, 320.0, 240.0}; }

FrameRecord turned_frame() {
  FrameRecord frame;
  frame.frame = 0;
  frame.t_s = 0.0;
  frame.file = "frame_0000.png";
  frame.world_from_camera = math::Pose{math::from_wxyz(kS, 0.0, kS, 0.0), {1.0, 2.0, 3.0}};
  return frame;
}

PoseSequence hand_sequence() {
  PoseSequence sequence;
  sequence.width = 640;
  sequence.height = 480;
  sequence.fps = 24.0;
  sequence.intrinsics = hand_intrinsics();
  sequence.frames.push_back(turned_frame());
  return sequence;
}

// Identity camera at the origin, for multi-frame checks.
FrameRecord identity_frame(int index, double time_s, std::string file) {
  FrameRecord frame;
  frame.frame = index;
  frame.t_s = time_s;
  frame.file = std::move(file);
  return frame;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> data_lines(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text))
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string token; in >> token;) out.push_back(token);
  return out;
}

// strtod, and the token must be a number in full.
double parse_double(const std::string& token) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "'" << token << "' is not a number";
  return value;
}

int significant_digits(const std::string& token) {
  int digits = 0;
  bool leading = true;
  for (const char c : token) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

Eigen::Matrix4d matrix_of(const Json& rows) {
  Eigen::Matrix4d m;
  EXPECT_EQ(rows.size(), 4u);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(rows[static_cast<std::size_t>(r)].size(), 4u);
    for (int c = 0; c < 4; ++c)
      m(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
  }
  return m;
}

// camera_to_world of kTurned, OpenGL camera frame, written out by hand (see the top).
Eigen::Matrix4d hand_camera_to_world() {
  Eigen::Matrix4d m;
  m << 0, 0, 1, 1,  //
      0, 1, 0, 2,   //
      -1, 0, 0, 3,  //
      0, 0, 0, 1;
  return m;
}

void expect_near_matrix(const Eigen::Matrix4d& actual, const Eigen::Matrix4d& expected,
                        double tolerance) {
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tolerance) << "actual\n"
                                                                  << actual << "\nexpected\n"
                                                                  << expected;
}

template <typename F>
void expect_precondition(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected PreconditionError with '" << part << "'";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

// Values whose shortest decimal needs many digits, or that print in exponent form.
const std::vector<double> kAwkward = {0.1,  1.0 / 3.0, std::nextafter(1.0, 2.0), 1e-300,
                                      123456789.123456789, -2.5e-8, 2.0 / 3.0 * 1e10};

// ---- quatcam json ---------------------------------------------------------------------------

TEST(PoseJson, HandComputedFrameHasPositionOrientationAndMatrix) {
  const Json json = Json::parse(to_quatcam_json(hand_sequence()));
  EXPECT_EQ(json["width"].get<int>(), 640);
  EXPECT_EQ(json["height"].get<int>(), 480);
  EXPECT_EQ(json["fps"].get<double>(), 24.0);
  // quatcam's own intrinsics, not shifted.
  EXPECT_EQ(json["intrinsics"]["fx"].get<double>(), 100.0);
  EXPECT_EQ(json["intrinsics"]["fy"].get<double>(), 100.0);
  EXPECT_EQ(json["intrinsics"]["cx"].get<double>(), 320.0);
  EXPECT_EQ(json["intrinsics"]["cy"].get<double>(), 240.0);

  ASSERT_EQ(json["frames"].size(), 1u);
  const Json& frame = json["frames"][0];
  EXPECT_EQ(frame["frame"].get<int>(), 0);
  EXPECT_EQ(frame["time"].get<double>(), 0.0);
  EXPECT_EQ(frame["file"].get<std::string>(), "frame_0000.png");
  const Json& camera = frame["camera"];
  EXPECT_EQ(camera["position"], Json::array({1.0, 2.0, 3.0}));
  // Camera-to-world, OpenGL frame, named parts: wxyz(s, 0, s, 0) exactly as given.
  EXPECT_EQ(camera["orientation"]["w"].get<double>(), kS);
  EXPECT_EQ(camera["orientation"]["x"].get<double>(), 0.0);
  EXPECT_EQ(camera["orientation"]["y"].get<double>(), kS);
  EXPECT_EQ(camera["orientation"]["z"].get<double>(), 0.0);
  expect_near_matrix(matrix_of(camera["camera_to_world"]), hand_camera_to_world(), kTol);
  EXPECT_TRUE(frame["objects"].is_object());
  EXPECT_TRUE(frame["objects"].empty());
}

TEST(PoseJson, KeysComeInTheDocumentedOrder) {
  PoseSequence sequence = hand_sequence();
  sequence.frames[0].objects.push_back({"box", math::Pose{}, {1, 1, 1}});
  const Json json = Json::parse(to_quatcam_json(sequence));
  auto keys = [](const Json& object) {
    std::vector<std::string> out;
    for (const auto& item : object.items()) out.push_back(item.key());
    return out;
  };
  EXPECT_EQ(keys(json), (std::vector<std::string>{"width", "height", "fps", "intrinsics",
                                                  "conventions", "frames"}));
  EXPECT_EQ(keys(json["intrinsics"]), (std::vector<std::string>{"fx", "fy", "cx", "cy"}));
  const Json& frame = json["frames"][0];
  EXPECT_EQ(keys(frame),
            (std::vector<std::string>{"frame", "time", "file", "camera", "objects"}));
  EXPECT_EQ(keys(frame["camera"]),
            (std::vector<std::string>{"position", "orientation", "camera_to_world"}));
  EXPECT_EQ(keys(frame["camera"]["orientation"]), (std::vector<std::string>{"w", "x", "y", "z"}));
  EXPECT_EQ(keys(frame["objects"]["box"]),
            (std::vector<std::string>{"position", "orientation", "scale"}));
}

TEST(PoseJson, ConventionsAreStatedInWords) {
  const Json json = Json::parse(to_quatcam_json(hand_sequence()));
  const Json& conventions = json["conventions"];
  ASSERT_TRUE(conventions.is_object());
  std::string all;
  for (const auto& item : conventions.items()) all += item.value().get<std::string>() + "\n";
  for (const char* part : {"Hamilton", "w, x, y, z", "camera_to_world", "OpenGL", "-Z",
                           "OpenCV", "top-left pixel at (0, 0)", "rows"})
    EXPECT_NE(all.find(part), std::string::npos) << "conventions lack '" << part << "':\n" << all;
}

TEST(PoseJson, ObjectsAreKeyedByNameWithPositionOrientationScale) {
  PoseSequence sequence = hand_sequence();
  // "box": 90° about +Z, wxyz(s, 0, 0, s), at (4, 5, 6), scale (1, 2, 3).
  sequence.frames[0].objects.push_back(
      {"box", math::Pose{math::from_wxyz(kS, 0.0, 0.0, kS), {4.0, 5.0, 6.0}}, {1.0, 2.0, 3.0}});
  sequence.frames[0].objects.push_back({"ball", math::Pose{}, {0.5, 0.5, 0.5}});
  const Json json = Json::parse(to_quatcam_json(sequence));
  const Json& objects = json["frames"][0]["objects"];
  ASSERT_EQ(objects.size(), 2u);
  const Json& box = objects["box"];
  EXPECT_EQ(box["position"], Json::array({4.0, 5.0, 6.0}));
  EXPECT_EQ(box["orientation"]["w"].get<double>(), kS);
  EXPECT_EQ(box["orientation"]["x"].get<double>(), 0.0);
  EXPECT_EQ(box["orientation"]["y"].get<double>(), 0.0);
  EXPECT_EQ(box["orientation"]["z"].get<double>(), kS);
  EXPECT_EQ(box["scale"], Json::array({1.0, 2.0, 3.0}));
  const Json& ball = objects["ball"];
  EXPECT_EQ(ball["position"], Json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(ball["orientation"]["w"].get<double>(), 1.0);
  EXPECT_EQ(ball["scale"], Json::array({0.5, 0.5, 0.5}));
}

TEST(PoseJson, MultipleFramesKeepOrderIndexTimeAndFile) {
  PoseSequence sequence = hand_sequence();
  sequence.frames = {identity_frame(5, 5.0 / 24.0, "frame_0005.png"),
                     identity_frame(6, 6.0 / 24.0, "frame_0006.png"),
                     identity_frame(7, 7.0 / 24.0, "frame_0007.png")};
  const Json json = Json::parse(to_quatcam_json(sequence));
  ASSERT_EQ(json["frames"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const int index = 5 + static_cast<int>(i);
    EXPECT_EQ(json["frames"][i]["frame"].get<int>(), index);
    EXPECT_EQ(json["frames"][i]["time"].get<double>(), index / 24.0);  // round-trips exactly
    EXPECT_EQ(json["frames"][i]["file"].get<std::string>(), fmt::format("frame_{:04d}.png", index));
  }
}

TEST(PoseJson, DoublesRoundTripExactly) {
  PoseSequence sequence = hand_sequence();
  sequence.intrinsics.cx = kAwkward[0];
  sequence.intrinsics.cy = kAwkward[1];
  sequence.frames.clear();
  for (std::size_t i = 0; i < kAwkward.size(); ++i) {
    FrameRecord frame = identity_frame(static_cast<int>(i), kAwkward[i], "f.png");
    frame.world_from_camera.translation = {kAwkward[i], -kAwkward[i], 0.5};
    sequence.frames.push_back(frame);
  }
  const Json json = Json::parse(to_quatcam_json(sequence));
  EXPECT_EQ(json["intrinsics"]["cx"].get<double>(), kAwkward[0]);
  EXPECT_EQ(json["intrinsics"]["cy"].get<double>(), kAwkward[1]);
  for (std::size_t i = 0; i < kAwkward.size(); ++i) {
    EXPECT_EQ(json["frames"][i]["time"].get<double>(), kAwkward[i]);
    EXPECT_EQ(json["frames"][i]["camera"]["position"][0].get<double>(), kAwkward[i]);
    EXPECT_EQ(json["frames"][i]["camera"]["position"][1].get<double>(), -kAwkward[i]);
  }
}

TEST(PoseJson, ArraysOfNumbersStayOnOneLine) {
  const std::string text = to_quatcam_json(hand_sequence());
  EXPECT_NE(text.find("\n        \"position\": [1.0, 2.0, 3.0],\n"), std::string::npos) << text;
  // camera_to_world row by row; its last row is exact.
  EXPECT_NE(text.find("\n          [0.0, 0.0, 0.0, 1.0]\n        ]"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0.0,"), std::string::npos) << "negative zero written:\n" << text;
}

TEST(PoseJson, EmptySequenceHasNoFrames) {
  PoseSequence sequence = hand_sequence();
  sequence.frames.clear();
  const std::string text = to_quatcam_json(sequence);
  EXPECT_EQ(text.back(), '\n');
  const Json json = Json::parse(text);
  EXPECT_TRUE(json["frames"].is_array());
  EXPECT_TRUE(json["frames"].empty());
}

TEST(PoseJson, NamesAreEscaped) {
  PoseSequence sequence = hand_sequence();
  sequence.frames[0].file = "a \"quoted\"\\name.png";
  sequence.frames[0].objects.push_back({"caf\xc3\xa9 \"x\"", math::Pose{}, {1, 1, 1}});
  const Json json = Json::parse(to_quatcam_json(sequence));
  EXPECT_EQ(json["frames"][0]["file"].get<std::string>(), "a \"quoted\"\\name.png");
  EXPECT_TRUE(json["frames"][0]["objects"].contains("caf\xc3\xa9 \"x\""));
}

// ---- TUM ------------------------------------------------------------------------------------

TEST(PoseTum, HandComputedFrameIsTheOpenCvFrameCameraToWorld) {
  const std::vector<std::string> lines = data_lines(to_tum(hand_sequence()));
  ASSERT_EQ(lines.size(), 1u);
  const std::vector<std::string> t = tokens(lines[0]);
  ASSERT_EQ(t.size(), 8u) << lines[0];
  EXPECT_EQ(parse_double(t[0]), 0.0);  // timestamp
  // position of the optical centre: the camera position (1, 2, 3), unchanged by the flip
  EXPECT_EQ(parse_double(t[1]), 1.0);
  EXPECT_EQ(parse_double(t[2]), 2.0);
  EXPECT_EQ(parse_double(t[3]), 3.0);
  // qx qy qz qw of q_cv = wxyz(0, s, 0, −s), i.e. xyzw (s, 0, −s, 0)
  const Eigen::Quaterniond q = math::from_xyzw(parse_double(t[4]), parse_double(t[5]),
                                               parse_double(t[6]), parse_double(t[7]));
  expect_same_rotation(q, math::from_xyzw(kS, 0.0, -kS, 0.0), kTol);

  // The optical frame's axes: the point (1, 0, 1) of the OpenCV frame (right, forward) is the
  // world point P = (0, 2, 2) of the hand computation.
  const Eigen::Vector3d p_world = math::rotate(q, Eigen::Vector3d(1, 0, 1)) + Eigen::Vector3d(1, 2, 3);
  expect_near_vector(p_world, Eigen::Vector3d(0, 2, 2), kTol);
}

TEST(PoseTum, HeaderStatesFrameAndLineFormat) {
  const std::string text = to_tum(hand_sequence());
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_GE(lines.size(), 2u);
  std::string header;
  for (const std::string& line : lines)
    if (line.rfind("#", 0) == 0) header += line + "\n";
  // Comment lines come first, all of them, and the last one names the columns.
  EXPECT_EQ(lines[lines.size() - 2], "# timestamp tx ty tz qx qy qz qw");
  for (const char* part : {"camera-to-world", "OpenCV", "x right, y down, z forward", "xyzw",
                           "frames 0 to 0", "seconds"})
    EXPECT_NE(header.find(part), std::string::npos) << "header lacks '" << part << "':\n" << header;
  EXPECT_EQ(text.back(), '\n');
}

TEST(PoseTum, MultipleFramesOneLineEachInOrder) {
  PoseSequence sequence = hand_sequence();
  sequence.frames = {identity_frame(0, 0.0, "a.png"), identity_frame(2, 2.0 / 24.0, "b.png"),
                     identity_frame(9, 9.0 / 24.0, "c.png")};
  const std::string text = to_tum(sequence);
  const std::vector<std::string> lines = data_lines(text);
  ASSERT_EQ(lines.size(), 3u);
  const double times[] = {0.0, 2.0 / 24.0, 9.0 / 24.0};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<std::string> t = tokens(lines[i]);
    ASSERT_EQ(t.size(), 8u);
    EXPECT_EQ(parse_double(t[0]), times[i]);
    // Identity OpenGL camera: the OpenCV frame is 180° about X, xyzw (±1, 0, 0, 0).
    expect_same_rotation(math::from_xyzw(parse_double(t[4]), parse_double(t[5]),
                                         parse_double(t[6]), parse_double(t[7])),
                         math::from_xyzw(1.0, 0.0, 0.0, 0.0), 0.0);
  }
  // Not consecutive: the header lists the indices.
  EXPECT_NE(text.find("frames 0 2 9"), std::string::npos) << text;
}

TEST(PoseTum, NumbersRoundTripWithAtMost17SignificantDigits) {
  PoseSequence sequence = hand_sequence();
  sequence.frames.clear();
  for (std::size_t i = 0; i < kAwkward.size(); ++i) {
    FrameRecord frame = identity_frame(static_cast<int>(i), kAwkward[i], "f.png");
    frame.world_from_camera.translation = {kAwkward[i], -kAwkward[i], 0.5};
    sequence.frames.push_back(frame);
  }
  const std::vector<std::string> lines = data_lines(to_tum(sequence));
  ASSERT_EQ(lines.size(), kAwkward.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> t = tokens(lines[i]);
    ASSERT_EQ(t.size(), 8u);
    EXPECT_EQ(parse_double(t[0]), kAwkward[i]) << t[0];
    EXPECT_EQ(parse_double(t[1]), kAwkward[i]) << t[1];
    EXPECT_EQ(parse_double(t[2]), -kAwkward[i]) << t[2];
    for (const std::string& token : t) EXPECT_LE(significant_digits(token), 17) << token;
  }
  // Shortest form: 0.1 is written "0.1", not 0.10000000000000001.
  EXPECT_EQ(tokens(lines[0])[0], "0.1");
}

// ---- nerf transforms.json -------------------------------------------------------------------

TEST(PoseNerf, IntrinsicsAnglesAndHalfPixelShift) {
  const Json json = Json::parse(to_nerf_transforms(hand_sequence()));
  // camera_angle_x = 2 atan(w / (2 fl_x)) = 2 atan(640 / 200) = 2 atan(3.2);
  // camera_angle_y = 2 atan(480 / 200) = 2 atan(2.4).
  EXPECT_NEAR(json["camera_angle_x"].get<double>(), 2.0 * std::atan(3.2), 1e-15);
  EXPECT_NEAR(json["camera_angle_y"].get<double>(), 2.0 * std::atan(2.4), 1e-15);
  EXPECT_EQ(json["fl_x"].get<double>(), 100.0);
  EXPECT_EQ(json["fl_y"].get<double>(), 100.0);
  // instant-ngp / nerfstudio: top-left pixel centre at (0.5, 0.5), so cx + 0.5, cy + 0.5.
  EXPECT_EQ(json["cx"].get<double>(), 320.5);
  EXPECT_EQ(json["cy"].get<double>(), 240.5);
  EXPECT_EQ(json["w"].get<int>(), 640);
  EXPECT_EQ(json["h"].get<int>(), 480);
}

TEST(PoseNerf, TransformMatrixIsCameraToWorldOpenGl) {
  const Json json = Json::parse(to_nerf_transforms(hand_sequence()));
  ASSERT_EQ(json["frames"].size(), 1u);
  const Json& frame = json["frames"][0];
  EXPECT_EQ(frame["file_path"].get<std::string>(), "frame_0000.png");
  EXPECT_EQ(frame["frame"].get<int>(), 0);
  EXPECT_EQ(frame["time"].get<double>(), 0.0);
  const Eigen::Matrix4d c2w = matrix_of(frame["transform_matrix"]);
  expect_near_matrix(c2w, hand_camera_to_world(), kTol);

  // nerfstudio's ray (cameras.py: image coords (j + 0.5, i + 0.5), OpenGL camera direction
  // ((x − cx) / fx, −(y − cy) / fy, −1), turned by c2w): the centre of pixel column 420,
  // row 240 must see P = (0, 2, 2) of the hand computation.
  const double x = 420 + 0.5;
  const double y = 240 + 0.5;
  const Eigen::Vector3d dir_camera((x - json["cx"].get<double>()) / json["fl_x"].get<double>(),
                                   -(y - json["cy"].get<double>()) / json["fl_y"].get<double>(),
                                   -1.0);
  const Eigen::Vector3d origin = c2w.block<3, 1>(0, 3);
  const Eigen::Vector3d dir_world = c2w.block<3, 3>(0, 0) * dir_camera;
  // dir_camera = (1, 0, −1) → world (−1, 0, −1): origin + dir = (0, 2, 2).
  expect_near_vector(origin + dir_world, Eigen::Vector3d(0, 2, 2), kTol);
}

TEST(PoseNerf, FilePathsAsGivenForEveryFrame) {
  PoseSequence sequence = hand_sequence();
  sequence.frames = {identity_frame(0, 0.0, "frame_0000.png"),
                     identity_frame(1, 1.0 / 24.0, "images/frame_0001.png")};
  const Json json = Json::parse(to_nerf_transforms(sequence));
  ASSERT_EQ(json["frames"].size(), 2u);
  EXPECT_EQ(json["frames"][0]["file_path"].get<std::string>(), "frame_0000.png");
  EXPECT_EQ(json["frames"][1]["file_path"].get<std::string>(), "images/frame_0001.png");
  EXPECT_EQ(json["frames"][1]["time"].get<double>(), 1.0 / 24.0);
  expect_near_matrix(matrix_of(json["frames"][1]["transform_matrix"]),
                     Eigen::Matrix4d::Identity(), 0.0);
}

// ---- COLMAP ---------------------------------------------------------------------------------

TEST(PoseColmap, CameraIsOnePinholeWithHalfPixelShift) {
  const ColmapModel model = to_colmap(hand_sequence());
  const std::vector<std::string> lines = lines_of(model.cameras_txt);
  ASSERT_EQ(lines.size(), 4u) << model.cameras_txt;
  EXPECT_EQ(lines[0], "# Camera list with one line of data per camera:");
  EXPECT_EQ(lines[1], "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]");
  EXPECT_EQ(lines[2], "# Number of cameras: 1");
  // PINHOLE fx fy cx cy, with COLMAP's top-left pixel centre at (0.5, 0.5): 320 + 0.5, 240 + 0.5.
  EXPECT_EQ(lines[3], "1 PINHOLE 640 480 100 100 320.5 240.5");
}

TEST(PoseColmap, ImageIsWorldToCameraOfTheOpenCvFrame) {
  const ColmapModel model = to_colmap(hand_sequence());
  const std::vector<std::string> lines = lines_of(model.images_txt);
  ASSERT_GE(lines.size(), 6u);
  EXPECT_EQ(lines[0], "# Image list with two lines of data per image:");
  EXPECT_EQ(lines[1], "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME");
  EXPECT_EQ(lines[2], "#   POINTS2D[] as (X, Y, POINT3D_ID)");
  EXPECT_EQ(lines[3], "# Number of images: 1, mean observations per image: 0");
  // The image line, then an empty POINTS2D line: the last two lines of the file.
  ASSERT_EQ(lines.back(), "");
  const std::vector<std::string> t = tokens(lines[lines.size() - 2]);
  ASSERT_EQ(t.size(), 10u) << lines[lines.size() - 2];
  EXPECT_EQ(t[0], "1");  // IMAGE_ID = frame 0 + 1
  EXPECT_EQ(t[8], "1");  // CAMERA_ID
  EXPECT_EQ(t[9], "frame_0000.png");
  // QW QX QY QZ = conj(q_cv) = wxyz(0, −s, 0, s); t = −R_cw c = (3, 2, 1).
  const Eigen::Quaterniond q_cw = math::from_wxyz(parse_double(t[1]), parse_double(t[2]),
                                                  parse_double(t[3]), parse_double(t[4]));
  expect_same_rotation(q_cw, math::from_wxyz(0.0, -kS, 0.0, kS), kTol);
  const Eigen::Vector3d t_cw(parse_double(t[5]), parse_double(t[6]), parse_double(t[7]));
  expect_near_vector(t_cw, Eigen::Vector3d(3, 2, 1), kTol);

  // COLMAP's projection with the written numbers: P = (0, 2, 2) → camera (1, 0, 1) →
  // u = fx X / Z + cx = 100 + 320.5 = 420.5 = quatcam's u (420) + 0.5, v = 240.5.
  const std::vector<std::string> camera = tokens(data_lines(model.cameras_txt).at(0));
  const double fx = parse_double(camera[4]), fy = parse_double(camera[5]);
  const double cx = parse_double(camera[6]), cy = parse_double(camera[7]);
  const Eigen::Vector3d p_camera = math::rotate(q_cw, Eigen::Vector3d(0, 2, 2)) + t_cw;
  expect_near_vector(p_camera, Eigen::Vector3d(1, 0, 1), kTol);
  EXPECT_NEAR(fx * p_camera.x() / p_camera.z() + cx, 420.0 + 0.5, 1e-12);
  EXPECT_NEAR(fy * p_camera.y() / p_camera.z() + cy, 240.0 + 0.5, 1e-12);
  // The camera centre −R_cwᵀ t is back at (1, 2, 3).
  expect_near_vector(-math::rotate(math::conjugate(q_cw), t_cw), Eigen::Vector3d(1, 2, 3), kTol);
}

TEST(PoseColmap, HeaderStatesConventionsAndEachFramesTimeBeforeAnyImage) {
  PoseSequence sequence = hand_sequence();
  sequence.frames = {identity_frame(3, 0.125, "frame_0003.png"),
                     identity_frame(4, 1.0 / 6.0, "frame_0004.png")};
  const ColmapModel model = to_colmap(sequence);
  const std::vector<std::string> lines = lines_of(model.images_txt);
  // All comments first (COLMAP reads an image line and the line after it as one image).
  std::size_t first_data = 0;
  while (first_data < lines.size() && lines[first_data].rfind("#", 0) == 0) ++first_data;
  for (std::size_t i = first_data; i < lines.size(); ++i)
    EXPECT_NE(lines[i].rfind("#", 0), 0u) << "comment after the first image: " << lines[i];
  std::string header;
  for (std::size_t i = 0; i < first_data; ++i) header += lines[i] + "\n";
  for (const char* part : {"Number of images: 2", "world-to-camera", "OpenCV",
                           "IMAGE_ID 4 is frame 3 at time 0.125 s",
                           "IMAGE_ID 5 is frame 4 at time 0.16666666666666666 s"})
    EXPECT_NE(header.find(part), std::string::npos) << "header lacks '" << part << "':\n" << header;

  // Two lines per image: the image line and an empty points line.
  ASSERT_EQ(lines.size() - first_data, 4u);
  EXPECT_EQ(tokens(lines[first_data])[0], "4");
  EXPECT_EQ(tokens(lines[first_data])[9], "frame_0003.png");
  EXPECT_EQ(lines[first_data + 1], "");
  EXPECT_EQ(tokens(lines[first_data + 2])[0], "5");
  EXPECT_EQ(tokens(lines[first_data + 2])[9], "frame_0004.png");
  EXPECT_EQ(lines[first_data + 3], "");
  // Identity OpenGL camera at the origin: world-to-camera of the OpenCV frame is 180° about X,
  // wxyz(0, ±1, 0, 0), t = 0.
  const std::vector<std::string> t = tokens(lines[first_data]);
  expect_same_rotation(math::from_wxyz(parse_double(t[1]), parse_double(t[2]),
                                       parse_double(t[3]), parse_double(t[4])),
                       math::from_wxyz(0.0, 1.0, 0.0, 0.0), 0.0);
  for (int i = 5; i < 8; ++i) EXPECT_EQ(parse_double(t[static_cast<std::size_t>(i)]), 0.0);
}

TEST(PoseColmap, NegativeZeroIsWrittenAsZero) {
  // q_cw of kTurned has zero parts that come out of the products as −0.
  for (const std::string& line : data_lines(to_colmap(hand_sequence()).images_txt))
    for (const std::string& token : tokens(line)) EXPECT_NE(token, "-0") << line;
  for (const std::string& line : data_lines(to_tum(hand_sequence())))
    for (const std::string& token : tokens(line)) EXPECT_NE(token, "-0") << line;
}

TEST(PoseColmap, Points3dIsTheHeaderOnly) {
  const ColmapModel model = to_colmap(hand_sequence());
  EXPECT_EQ(model.points3d_txt,
            "# 3D point list with one line of data per point:\n"
            "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
            "# Number of points: 0, mean track length: 0\n");
}

TEST(PoseColmap, NumbersRoundTripExactly) {
  PoseSequence sequence = hand_sequence();
  sequence.intrinsics = {kAwkward[1], kAwkward[4], kAwkward[0], kAwkward[2]};
  const std::vector<std::string> camera = tokens(data_lines(to_colmap(sequence).cameras_txt).at(0));
  ASSERT_EQ(camera.size(), 8u);
  EXPECT_EQ(parse_double(camera[4]), kAwkward[1]);
  EXPECT_EQ(parse_double(camera[5]), kAwkward[4]);
  EXPECT_EQ(parse_double(camera[6]), kAwkward[0] + 0.5);
  EXPECT_EQ(parse_double(camera[7]), kAwkward[2] + 0.5);
  for (std::size_t i = 4; i < 8; ++i) EXPECT_LE(significant_digits(camera[i]), 17) << camera[i];
}

// ---- preconditions --------------------------------------------------------------------------

TEST(PoseFormats, NonUnitRotationIsAPreconditionErrorNamingTheFrame) {
  PoseSequence sequence = hand_sequence();
  sequence.frames.push_back(identity_frame(1, 0.5, "b.png"));
  sequence.frames[1].world_from_camera.rotation = math::from_wxyz(1.1, 0.0, 0.0, 0.0);
  const std::string part = "frames[1].world_from_camera.rotation";
  expect_precondition([&] { (void)to_quatcam_json(sequence); }, part);
  expect_precondition([&] { (void)to_tum(sequence); }, part);
  expect_precondition([&] { (void)to_nerf_transforms(sequence); }, part);
  expect_precondition([&] { (void)to_colmap(sequence); }, part);
}

TEST(PoseFormats, ObjectPreconditions) {
  PoseSequence sequence = hand_sequence();
  sequence.frames[0].objects.push_back({"box", math::Pose{}, {1, 1, 1}});
  sequence.frames[0].objects.push_back({"box", math::Pose{}, {1, 1, 1}});
  expect_precondition([&] { (void)to_quatcam_json(sequence); }, "'box' appears twice");

  sequence.frames[0].objects.pop_back();
  sequence.frames[0].objects[0].world_from_object.rotation = math::from_wxyz(0, 0, 0, 0);
  expect_precondition([&] { (void)to_quatcam_json(sequence); },
                      "frames[0].objects[0].world_from_object.rotation");

  sequence.frames[0].objects[0].world_from_object.rotation = Eigen::Quaterniond::Identity();
  sequence.frames[0].objects[0].scale.y() = std::numeric_limits<double>::infinity();
  expect_precondition([&] { (void)to_quatcam_json(sequence); }, "frames[0].objects[0].scale");
}

TEST(PoseFormats, SequencePreconditions) {
  {
    PoseSequence sequence = hand_sequence();
    sequence.width = 0;
    expect_precondition([&] { (void)to_tum(sequence); }, "image size 0x480");
  }
  {
    PoseSequence sequence = hand_sequence();
    sequence.intrinsics.fx = 0.0;
    expect_precondition([&] { (void)to_nerf_transforms(sequence); }, "fx = 0");
  }
  {
    PoseSequence sequence = hand_sequence();
    sequence.fps = 0.0;
    expect_precondition([&] { (void)to_quatcam_json(sequence); }, "fps = 0");
  }
  {
    PoseSequence sequence = hand_sequence();
    sequence.frames[0].t_s = std::nan("");
    expect_precondition([&] { (void)to_tum(sequence); }, "frames[0].t_s");
  }
  {
    PoseSequence sequence = hand_sequence();
    sequence.frames.push_back(turned_frame());  // frame 0 twice
    expect_precondition([&] { (void)to_colmap(sequence); }, "frames[1].frame = 0 appears twice");
  }
  {
    PoseSequence sequence = hand_sequence();
    sequence.frames[0].world_from_camera.translation.x() = std::nan("");
    expect_precondition([&] { (void)to_colmap(sequence); },
                        "frames[0].world_from_camera.translation");
  }
}

TEST(PoseFormats, FileNamePreconditionsOfNerfAndColmap) {
  PoseSequence sequence = hand_sequence();
  sequence.frames[0].file = "";
  expect_precondition([&] { (void)to_nerf_transforms(sequence); }, "frames[0].file is empty");
  expect_precondition([&] { (void)to_colmap(sequence); }, "frames[0].file is empty");
  EXPECT_NO_THROW((void)to_quatcam_json(sequence));
  EXPECT_NO_THROW((void)to_tum(sequence));

  sequence.frames[0].file = "my frame.png";
  expect_precondition([&] { (void)to_colmap(sequence); }, "contains white space");
  EXPECT_NO_THROW((void)to_nerf_transforms(sequence));
}

TEST(PoseFormats, InvalidUtf8NameIsAPreconditionError) {
  PoseSequence sequence = hand_sequence();
  sequence.frames[0].objects.push_back({"bad\xff", math::Pose{}, {1, 1, 1}});
  expect_precondition([&] { (void)to_quatcam_json(sequence); }, "not valid UTF-8");
}

TEST(PoseFormats, OrthographicCameraIsDescribedByJsonAndRefusedByPinholeFormats) {
  PoseSequence sequence = hand_sequence();
  sequence.projection = camera::Projection::orthographic;
  sequence.ortho_height_m = 3.5;
  const Json json = Json::parse(to_quatcam_json(sequence));
  EXPECT_EQ(json["projection"], "orthographic");
  EXPECT_DOUBLE_EQ(json["ortho_height_m"].get<double>(), 3.5);
  EXPECT_FALSE(json["intrinsics"].contains("fx"));  // no pinhole focal length to report
  EXPECT_TRUE(json["intrinsics"].contains("cx"));
  EXPECT_NE(json["conventions"]["intrinsics"].get<std::string>().find("height / ortho_height_m"),
            std::string::npos);
  expect_input_error([&] { (void)to_nerf_transforms(sequence); }, kNoSourceLoc,
                     "the camera is orthographic, and the nerf format describes pinhole cameras "
                     "only; expected --format json, tum or kitti");
  expect_input_error([&] { (void)to_colmap(sequence); }, kNoSourceLoc,
                     "the camera is orthographic, and the colmap format describes pinhole cameras "
                     "only; expected --format json, tum or kitti");
  EXPECT_NO_THROW(to_tum(sequence));  // poses only: the projection does not matter
}
// ---- quatcam json read back -----------------------------------------------------------------

// Every kind of value the writer writes: a scene, objects, awkward numbers, several frames.
PoseSequence full_sequence() {
  PoseSequence sequence = hand_sequence();
  sequence.scene = "../scenes/demo scene.yaml";
  sequence.intrinsics.cx = kAwkward[0];
  sequence.intrinsics.cy = kAwkward[1];
  sequence.frames.clear();
  for (std::size_t i = 0; i < kAwkward.size(); ++i) {
    FrameRecord frame = turned_frame();
    frame.frame = 3 + 2 * static_cast<int>(i);
    frame.t_s = kAwkward[i];
    frame.file = fmt::format("shot_{:03d}.png", frame.frame);
    frame.world_from_camera.translation = {kAwkward[i], -kAwkward[i], 0.5};
    frame.objects.push_back({"box", math::Pose{math::from_wxyz(kS, 0.0, 0.0, kS), {4.0, kAwkward[i], 6.0}},
                             {1.0, 2.0, kAwkward[i]}});
    frame.objects.push_back({"ball \"one\"", math::Pose{}, {0.5, 0.5, 0.5}});
    sequence.frames.push_back(frame);
  }
  return sequence;
}

TEST(PoseJsonRead, ReadsBackWhatWasWrittenByteForByte) {
  const std::string text = to_quatcam_json(full_sequence());
  const PoseSequence back = parse_quatcam_json(text, "poses.json");
  EXPECT_EQ(back.scene, "../scenes/demo scene.yaml");
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.fps, 24.0);
  EXPECT_EQ(back.intrinsics.cy, kAwkward[1]);
  ASSERT_EQ(back.frames.size(), kAwkward.size());
  EXPECT_EQ(back.frames[1].frame, 5);
  EXPECT_EQ(back.frames[1].file, "shot_005.png");
  EXPECT_EQ(back.frames[1].t_s, kAwkward[1]);
  ASSERT_EQ(back.frames[1].objects.size(), 2u);
  EXPECT_EQ(back.frames[1].objects[1].name, "ball \"one\"");
  EXPECT_EQ(back.frames[1].objects[0].scale.z(), kAwkward[1]);
  EXPECT_EQ(to_quatcam_json(back), text);
}

TEST(PoseJsonRead, RatesAreWrittenWithBodyAxesAndNullsAndReadBackByteForByte) {
  PoseSequence sequence = full_sequence();
  math::PoseRates camera;
  camera.velocity = {1.0, kAwkward[1], 0.0};
  camera.acceleration = {0.0, 2.0, 0.0};
  camera.angular_velocity_world = {0.0, 0.0, 1.0};
  camera.angular_acceleration_world = {0.0, kAwkward[0], 0.0};
  math::PoseRates corner;  // a key of a C⁰ path: no velocity; a C¹ rotation: no angular acceleration
  corner.linear_order = 0;
  corner.angular_order = 1;
  corner.angular_velocity_world = {0.5, 0.0, 0.0};
  for (FrameRecord& frame : sequence.frames) {
    frame.camera_rates = camera;
    for (ObjectPose& object : frame.objects) object.rates = corner;
  }
  const std::string text = to_quatcam_json(sequence);
  EXPECT_NE(text.find("\"velocity\": null"), std::string::npos);
  EXPECT_NE(text.find("\"angular_acceleration_body\": null"), std::string::npos);
  // The box turns 90° about z (wxyz(√½, 0, 0, √½)): world x is its body −y.
  const nlohmann::json body = nlohmann::json::parse(text)["frames"][0]["objects"]["box"]["angular_velocity_body"];
  EXPECT_NEAR(body[0].get<double>(), 0.0, 1e-15);  // one rotation of a vector: rounding only
  EXPECT_NEAR(body[1].get<double>(), -0.5, 1e-15);
  EXPECT_NEAR(body[2].get<double>(), 0.0, 1e-15);
  const PoseSequence back = parse_quatcam_json(text, "poses.json");
  ASSERT_TRUE(back.frames[0].camera_rates.has_value());
  EXPECT_EQ(back.frames[0].camera_rates->velocity.y(), kAwkward[1]);
  EXPECT_EQ(back.frames[0].objects[0].rates->linear_order, 0);
  EXPECT_EQ(back.frames[0].objects[0].rates->angular_order, 1);
  EXPECT_EQ(to_quatcam_json(back), text);
}

TEST(PoseJsonRead, OrthographicAndSceneLessDocumentsReadBackByteForByte) {
  PoseSequence sequence = hand_sequence();
  sequence.projection = camera::Projection::orthographic;
  sequence.ortho_height_m = 3.5;
  const std::string text = to_quatcam_json(sequence);
  const PoseSequence back = parse_quatcam_json(text, "poses.json");
  EXPECT_EQ(back.projection, camera::Projection::orthographic);
  EXPECT_EQ(back.ortho_height_m, 3.5);
  EXPECT_TRUE(back.scene.empty());
  EXPECT_EQ(to_quatcam_json(back), text);
  EXPECT_EQ(text.find("\"scene\""), std::string::npos);  // written only when known
}

TEST(PoseJsonRead, ErrorsNameFileLineAndColumn) {
  const std::string good = to_quatcam_json(full_sequence());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  // yaml-cpp places an unclosed mapping at its start.
  expect_input_error([] { (void)parse_quatcam_json("{\"width\": ", "p.json"); }, SourceLoc{"p.json", 1, 1},
                     "not quatcam's poses json");
  // Line 3 is "  "width": 640,": the value's column.
  expect_input_error([&] { (void)parse_quatcam_json(replaced("\"width\": 640", "\"width\": \"wide\""), "p.json"); },
                     SourceLoc{"p.json", 3, 12}, "expected an integer for width");
  expect_input_error([&] { (void)parse_quatcam_json(replaced("\"width\": 640", "\"width\": -640"), "p.json"); },
                     SourceLoc{"p.json", 3, 12}, "width must be positive, got -640");
  expect_input_error([&] { (void)parse_quatcam_json(replaced("\"width\": 640", "\"widht\": 640"), "p.json"); },
                     SourceLoc{"p.json", 3, 3}, "widht");
  const std::string non_unit = replaced("\"w\": 0.7071067811865476", "\"w\": 0.8");
  // Line 29 is '        "orientation": {' of frame 0's camera: the mapping's column.
  expect_input_error([&] { (void)parse_quatcam_json(non_unit, "p.json"); }, SourceLoc{"p.json", 29, 24},
                     "frames[0].camera.orientation wxyz(0.8, 0, 0.7071067811865476, 0) has norm 1.0677078252031311; "
                     "expected a unit quaternion (within 1e-06 of 1)");
  // Line 66 is '      "frame": 3,' of frames[1].
  expect_input_error([&] { (void)parse_quatcam_json(replaced("\"frame\": 5,", "\"frame\": 3,"), "p.json"); },
                     SourceLoc{"p.json", 66, 16}, "frames[1].frame = 3 appears twice in frames");
}

TEST(PoseJsonRead, AFileThatCannotBeReadIsAnInputErrorNamingIt) {
  expect_input_error([] { (void)read_quatcam_json("/nonexistent/poses.json"); },
                     SourceLoc{"/nonexistent/poses.json"}, "cannot read the pose file");
}

TEST(PoseJsonMerge, SameRenderSettingsMatchAndEachDifferenceIsNamed) {
  const PoseSequence base = full_sequence();
  EXPECT_EQ(sequence_mismatch(base, base), "");
  const auto mismatch = [&](auto change) {
    PoseSequence other = base;
    change(other);
    return sequence_mismatch(base, other);
  };
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.scene = "other.yaml"; }),
            "scene '../scenes/demo scene.yaml' there, 'other.yaml' now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.height = 481; }), "image size 640x480 there, 640x481 now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.fps = 25; }), "fps 24 there, 25 now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.intrinsics.fx = 101; }),
            "intrinsics fx 100 fy 100 cx 0.1 cy 0.3333333333333333 there, fx 101 fy 100 cx 0.1 cy "
            "0.3333333333333333 now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.projection = camera::Projection::orthographic; }),
            "projection perspective there, orthographic now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.ortho_height_m = 7; }), "");  // not written for a pinhole camera
  PoseSequence ortho = base;
  ortho.projection = camera::Projection::orthographic;
  ortho.ortho_height_m = 2;
  PoseSequence taller = ortho;
  taller.ortho_height_m = 3;
  taller.intrinsics.fx = 5;  // not written for an orthographic camera
  EXPECT_EQ(sequence_mismatch(ortho, taller), "ortho_height_m 2 there, 3 now");
  EXPECT_EQ(mismatch([](PoseSequence& s) { s.frames.front().objects.pop_back(); }),
            "objects (frame 3) 'box', 'ball \"one\"' there, 'box' now");
}

TEST(PoseJsonMerge, FramesOfBothInFrameOrderTheNewReplacingTheOld) {
  PoseSequence existing = hand_sequence();
  existing.frames = {identity_frame(0, 0.0, "a0.png"), identity_frame(1, 1 / 24.0, "old.png"),
                     identity_frame(4, 4 / 24.0, "a4.png")};
  PoseSequence run = hand_sequence();
  run.scene = "s.yaml";
  run.frames = {identity_frame(2, 2 / 24.0, "a2.png"), identity_frame(1, 1 / 24.0, "new.png")};
  const PoseSequence merged = merged_sequence(existing, run);
  EXPECT_EQ(merged.scene, "s.yaml");  // the run's header
  ASSERT_EQ(merged.frames.size(), 4u);
  EXPECT_EQ(merged.frames[0].file, "a0.png");
  EXPECT_EQ(merged.frames[1].file, "new.png");
  EXPECT_EQ(merged.frames[2].file, "a2.png");
  EXPECT_EQ(merged.frames[3].file, "a4.png");
}

}  // namespace
}  // namespace quatcam::poses
