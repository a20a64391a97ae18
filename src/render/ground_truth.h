#pragma once
// What Renderer::render_ground_truth gives: per pixel the depth and normal, the ids and the
// forward flow of one frame, from one single-sample pass without lighting, blending, tone
// mapping or labels (docs/ground-truth.md), and per instance the pixels it covers unoccluded.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace quatcam::render {

/// What a ground-truth pass computes besides points, normals and ids.
struct GroundTruthRequest {
  /// GroundTruthImage::depth is the distance from the camera centre, not z along the optical axis.
  bool ray_depth = false;
  bool world_normals = false;  ///< normals in the world frame instead of the OpenCV camera frame
  /// Draw and read the normals back (false: GroundTruthImage::normal stays empty, 16 bytes a
  /// pixel neither cleared, written nor read).
  bool normals = true;
  /// Draw and read the class ids back (false: GroundTruthImage::klass stays empty).
  bool classes = true;
  /// Forward flow: needs the draw list of the next time (same items, in the same order).
  bool flow = false;
  /// Per instance id, the pixels its items cover when drawn alone (one extra pass per id).
  bool coverage = false;
};

/// A pixel box, inclusive, OpenCV pixels (u right, v down); empty when pixels == 0.
struct PixelBox {
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  long long pixels = 0;
  void add(int u, int v) { add_run(u, u, v); }
  /// Pixels u0 … u1 (u0 <= u1) of row v: the same as add of each, at once.
  void add_run(int u0, int u1, int v) {
    if (pixels == 0) {
      u_min = u0;
      u_max = u1;
      v_min = v_max = v;
    } else {
      u_min = u0 < u_min ? u0 : u_min;
      u_max = u1 > u_max ? u1 : u_max;
      v_min = v < v_min ? v : v_min;
      v_max = v > v_max ? v : v_max;
    }
    pixels += u1 - u0 + 1;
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
/// depth, the normal and the ids are 0 and the flow is kUnknownFlow.
struct GroundTruthImage {
  /// Middlebury's "unknown flow" (any component above 1e9): background, and surface points at or
  /// behind the next frame's camera plane.
  static constexpr float kUnknownFlow = 1e10f;
  int width = 0;
  int height = 0;
  /// 1 per pixel, metres: Z of the surface point in the OpenCV camera frame, or with
  /// GroundTruthRequest::ray_depth its distance from the camera centre. The point of pixel (u, v)
  /// is Z ((u - cx) / fx, (v - cy) / fy, 1) (perspective; camera::Intrinsics).
  std::vector<float> depth;
  std::vector<float> normal;    ///< 3 per pixel: unit, in the frame GroundTruthRequest says (with normals)
  /// 1 per pixel, DrawItem::instance_id (ids are 16-bit: the scene keeps them within 1…65535;
  /// larger ones are written as 65535).
  std::vector<std::uint16_t> instance;
  std::vector<std::uint16_t> klass;  ///< 1 per pixel, DrawItem::class_id (with classes), as instance
  std::vector<float> flow;      ///< 2 per pixel with GroundTruthRequest::flow, else empty
  /// 2 per pixel: the flow to the previous frame, where the caller asks for it (the flow of a
  /// second pass whose "next" draw list is the previous time's), else empty.
  std::vector<float> flow_backward;
  std::vector<InstanceCoverage> coverage;  ///< with GroundTruthRequest::coverage, by id ascending

  std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
  }
};

}  // namespace quatcam::render
