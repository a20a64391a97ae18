#pragma once
// What Renderer::render_ground_truth gives: per pixel the surface point and normal, the ids and
// the forward flow of one frame, from one single-sample pass without lighting, blending, tone
// mapping or labels (docs/ground-truth.md), and per instance the pixels it covers unoccluded.

#include <cstdint>
#include <vector>

namespace quatcam::render {

/// What a ground-truth pass computes besides points, normals and ids.
struct GroundTruthRequest {
  bool world_normals = false;  ///< normals in the world frame instead of the OpenCV camera frame
  /// Read the normals back (false: GroundTruthImage::normal stays empty, a read-back saved).
  bool normals = true;
  /// Forward flow: needs the draw list of the next time (same items, in the same order).
  bool flow = false;
  /// Per instance id, the pixels its items cover when drawn alone (one extra pass per id).
  bool coverage = false;
};

/// A pixel box, inclusive, OpenCV pixels (u right, v down); empty when pixels == 0.
struct PixelBox {
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  long long pixels = 0;
  void add(int u, int v) {
    if (pixels == 0) {
      u_min = u_max = u;
      v_min = v_max = v;
    } else {
      u_min = u < u_min ? u : u_min;
      u_max = u > u_max ? u : u_max;
      v_min = v < v_min ? v : v_min;
      v_max = v > v_max ? v : v_max;
    }
    ++pixels;
  }
};

/// The pixels instance `id` covers drawn alone (nothing in front of it), inside the image.
struct InstanceCoverage {
  std::uint32_t id = 0;
  PixelBox box;
  /// Its silhouette: 1 per pixel (rows top first), 1 where it covers.
  std::vector<std::uint8_t> mask;
};

/// Rows top first, pixel (u, v) at index v * width + u. Where no surface is (background), the
/// point, the normal and the ids are 0 and the flow is kUnknownFlow.
struct GroundTruthImage {
  /// Middlebury's "unknown flow" (any component above 1e9): background, and surface points at or
  /// behind the next frame's camera plane.
  static constexpr float kUnknownFlow = 1e10f;
  int width = 0;
  int height = 0;
  std::vector<float> point_cv;  ///< 3 per pixel: (X, Y, Z) in the OpenCV camera frame, metres
  std::vector<float> normal;    ///< 3 per pixel: unit, in the frame GroundTruthRequest says (with normals)
  std::vector<std::uint32_t> instance;  ///< 1 per pixel, DrawItem::instance_id
  std::vector<std::uint32_t> klass;     ///< 1 per pixel, DrawItem::class_id
  std::vector<float> flow;      ///< 2 per pixel with GroundTruthRequest::flow, else empty
  /// 2 per pixel: the flow to the previous frame, where the caller asks for it (the flow of a
  /// second pass whose "next" draw list is the previous time's), else empty.
  std::vector<float> flow_backward;
  std::vector<InstanceCoverage> coverage;  ///< with GroundTruthRequest::coverage, by id ascending
};

}  // namespace quatcam::render
