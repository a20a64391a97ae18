#pragma once
// Figure files (docs/figures.md): several views, each a scene (inline or a file) with a
// caption, laid out in a grid under a title; and the convention card of a camera. The views
// are rendered and composed by `quatcam figure` (pipeline/figure_job.h, figure/layout.h).
//
//   figure: {title: '...', columns: 2, gap: 24, caption_size: 20, title_size: 28,
//            background: '#ffffff'}
//   views:
//     - caption: 'General attitude'
//       scene: gimbal_general.yaml        # a file, relative to the figure file
//     - caption: 'Pitch 90°'
//       scene: {render: {...}, camera: {...}, diagrams: [...]}   # or inline

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/color.h"
#include "math/pose.h"
#include "render/draw_list.h"
#include "scene/scene.h"

namespace quatcam::figure {

/// Defaults of `figure:`.
inline constexpr int kDefaultFigureColumns = 2;
inline constexpr int kDefaultFigureGapPx = 24;
inline constexpr double kDefaultCaptionSizePx = 20.0;
inline constexpr double kDefaultTitleSizePx = 28.0;

/// One view: a scene rendered at t = 0 (its frame 0) and its caption (text markup of
/// text/font.h; may be empty).
struct FigureView {
  scene::Scene scene;
  std::string caption;
  SourceLoc loc;  ///< where the view's entry starts
};

/// A figure file, read and checked; every view's scene loaded.
struct Figure {
  std::filesystem::path file;
  std::string title;  ///< empty: no title strip
  int columns = kDefaultFigureColumns;
  int gap_px = kDefaultFigureGapPx;
  double caption_size_px = kDefaultCaptionSizePx;
  double title_size_px = kDefaultTitleSizePx;
  image::Rgb background{255, 255, 255};  ///< 8-bit sRGB (white for print)
  std::vector<FigureView> views;  ///< at least one
};

/// Reads a figure file. Throws InputError at file:line:column for an unknown key (with a
/// suggestion), no views, columns or sizes out of range, and every error of a view's scene.
Figure load_figure(const std::filesystem::path& file);
/// The same from text, as if read from `file`.
Figure parse_figure(const std::string& text, const std::filesystem::path& file);

/// What the convention card shows of a camera: its pose, intrinsics for width x height, and
/// where it came from (for the title).
struct CardCamera {
  math::Pose world_from_camera;  ///< OpenGL camera frame to world
  camera::Intrinsics intrinsics;
  int width = 640;
  int height = 480;
  std::string source;  ///< e.g. "poses.json, frame 0 (t = 0 s)"
  bool intrinsics_known = true;  ///< false: a pose file without intrinsics (45° assumed)
  math::NormalisationReport normalisations;  ///< what reading the file normalised, for --verbose
};

/// The camera of frame `frame` of a scene file (.yaml, .yml), or of a pose file: quatcam's
/// poses.json, TUM or COLMAP images.txt (poses/camera_path.h, which tells them by content;
/// frame N of images.txt is its Nth image in IMAGE_ID order). Pose files hold no intrinsics: a 45° vertical field of view at 640 x 480
/// is assumed and the card says so. Throws InputError for an unreadable file or a frame
/// outside the file's frames.
CardCamera read_card_camera(const std::filesystem::path& file, int frame);

/// The convention card's viewer: vertical field of view, and the share of the half-width and
/// half-height of the view the drawing may fill (the rest is margin for its labels).
inline constexpr double kCardFovYDeg = 40.0;
inline constexpr double kCardFill = 0.78;

/// Where the convention card's viewer stands (`eye`) and looks (`target`), world coordinates.
struct CardView {
  Eigen::Vector3d eye;
  Eigen::Vector3d target;
};
/// The viewer of a card of `camera` drawn depth_m deep with world axes at world_axes_at: it looks
/// from behind, right of and above the camera (direction gl_z + 1.1 gl_x + 0.75 gl_y), up along
/// the camera's up, at the middle of what the card draws (frustum, OpenGL and OpenCV axes, world
/// axes), from the distance at which all of it fills kCardFill of the view (aspect = width /
/// height) — centred, with a margin for the labels.
CardView card_view(const CardCamera& camera, double depth_m, const Eigen::Vector3d& world_axes_at, double fov_y_deg,
                   double aspect);

/// A one-view figure: the convention card of `camera` (figure 7): its frustum with OpenGL and
/// OpenCV axes, the image corners' (u, v), world axes, seen by a viewer placed behind, right
/// of and above the camera. The view is 1024 x 768 on white.
Figure convention_card_figure(const CardCamera& camera);

}  // namespace quatcam::figure
