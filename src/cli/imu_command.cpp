// `quatcam imu SCENE -o FILE`: the synthetic IMU of the scene's camera (or of an object) as a
// CSV file, without rendering. The work is pipeline::imu_record and sensor::to_imu_csv.

#include <fmt/format.h>

#include <optional>
#include <string>

#include "base/atomic_file.h"
#include "cli/commands.h"
#include "cli/input_options.h"
#include "pipeline/imu_record.h"
#include "pipeline/scene_input.h"
#include "sensor/imu.h"

namespace quatcam::cli {
namespace {

struct ImuOptions : pipeline::InputOptions {
  std::string output;
  std::optional<std::string> object;
};

int run_imu(const ImuOptions& options) {
  const pipeline::PreparedScene prepared = pipeline::prepare_scene(options);
  const pipeline::ImuRecord record =
      pipeline::imu_record(prepared.scene, scene::timeline(prepared.scene), options.object);
  base::write_file_atomic(options.output, sensor::to_imu_csv(record.samples));
  fmt::print("{}\n", options.output);
  return 0;
}

}  // namespace

void add_imu_command(CLI::App& app, const GlobalFlags& /*flags*/, int& exit_code) {
  auto options = std::make_shared<ImuOptions>();
  CLI::App* cmd = app.add_subcommand(
      "imu",
      "Write the synthetic IMU of the scene's camera (camera: {imu: {rate_hz, ...}}) or of an object "
      "(--object NAME) as CSV, without rendering: timestamp [ns], angular velocity [rad/s] and specific "
      "force [m/s^2] in the IMU's axes, one line per sample at the IMU's rate over the frames' span "
      "(EuRoC's imu0/data.csv columns; docs/datasets.md).");
  cmd->add_option("scene", options->input, "Scene file (.yaml, .yml, .json) whose camera or object has an imu")
      ->required();
  cmd->add_option("-o,--output", options->output, "The CSV file to write (whole or not at all)")->required();
  cmd->add_option("--object", options->object, "The object whose imu is written (default: the camera's)");
  cmd->add_option("--fps", options->fps, "Frames per second, overriding render.fps (the span is the frames')");
  cmd->callback([options, &exit_code] { exit_code = run_imu(*options); });
}

}  // namespace quatcam::cli
