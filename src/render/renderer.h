#pragma once
// Draws a DrawList into an image: multisampled framebuffer object with depth, resolved and read
// back, linear light encoded as 8-bit sRGB.

#include <memory>

#include "image/image.h"
#include "render/context.h"
#include "render/draw_list.h"
#include "render/ground_truth.h"

namespace quatcam::render {

/// Largest width x height x samples (2^27 samples, about 1.6 GiB of framebuffer at 12 bytes
/// per sample; kMaxImageSide in draw_list.h bounds each side). Larger requests are refused
/// before any allocation, so a typo in a size never exhausts memory.
inline constexpr long long kMaxFramebufferSamples = 1LL << 27;

/// Seconds spent in each stage of Renderer::render, summed over the frames rendered (steady
/// clock). llvmpipe draws when the frame is read back, so `readback` holds most of the drawing.
struct RenderTimes {
  double upload_s = 0.0;    ///< meshes not yet on the GPU, and the draw queues
  double draw_s = 0.0;      ///< issuing the GL draw calls
  double readback_s = 0.0;  ///< resolve and glReadPixels (waits for the rasteriser)
  double encode_s = 0.0;    ///< linear RGBA halfs to 8-bit sRGB, labels
  double ground_truth_s = 0.0;  ///< render_ground_truth: its passes and read-backs
  int frames = 0;
};

class Renderer {
 public:
  /// Compiles the embedded mesh shaders; throws quatcam::Error naming the shader and the log.
  explicit Renderer(Context& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders one frame. The result has 3 channels (RGB), or 4 (RGBA, straight alpha) when
  /// draw_list.transparent_background is set; rows top first. Opaque items, then translucent
  /// ones (Material::opacity), then labels on top (drawn with image::draw_markup in
  /// image::kDefaultFontPath, loaded with the first frame that has a label: quatcam::Error
  /// naming the file and the Debian package when it is missing; InputError for label text
  /// with bad markup or a character the font lacks).
  /// Throws InputError when size.samples exceeds the context's GL_MAX_SAMPLES (the message
  /// names the maximum), or the size breaks kMaxImageSide / kMaxFramebufferSamples; throws
  /// PreconditionError for a mesh whose arrays disagree in length, an opacity outside
  /// [0, 1], a label size <= 0, outline < 0, pixel_scale <= 0 or ortho_height_m <= 0, and quatcam::Error when GL
  /// reports a failure.
  image::Image render(const DrawList& draw_list, const RenderSize& size);

  /// The ground truth of one frame (render/ground_truth.h, docs/ground-truth.md): one
  /// single-sample pass (size.samples is ignored) of the items with DrawItem::ground_truth, an
  /// opacity above 0 and a mesh, drawn opaque (translucency, alpha masks, normal maps, labels
  /// and lighting play no part), with a 32-bit float depth test. The normal is the
  /// interpolated vertex normal, renormalised, turned towards the camera on back faces. With
  /// request.flow, `next` is the draw list of the next time: item i moves to next->items[i]'s
  /// world_from_object and the camera to next->camera (PreconditionError when the item counts
  /// differ or next is null). With request.coverage, each instance id > 0 is drawn alone once
  /// more (without the depth test: the pixels it would cover unoccluded). The image is drawn
  /// upside down (rows come back top first), so ids and depths of pixels on a triangle edge
  /// follow GL's fill rule for that orientation. Throws as render does.
  GroundTruthImage render_ground_truth(const DrawList& draw_list, const RenderSize& size,
                                       const GroundTruthRequest& request, const DrawList* next = nullptr);
  /// The same into `out`, whose vectors are reused: a frame of the size of the last one fills
  /// them in place (no allocation; only the coverage masks, a byte a pixel per instance, are
  /// cleared), so a caller that keeps a few images and hands each back to the next frame once
  /// its files are encoded saves the page faults and memsets of every frame's 40 MB (1080p).
  /// Vectors the request does not ask for are emptied (their capacity kept); flow_backward is
  /// left as it is.
  void render_ground_truth(const DrawList& draw_list, const RenderSize& size, const GroundTruthRequest& request,
                           const DrawList* next, GroundTruthImage& out);

  /// Where the time of the frames rendered so far went.
  const RenderTimes& times() const noexcept;

 private:
  /// Composites draw_list.labels over the read-back frame (see Label in draw_list.h).
  void draw_labels(const DrawList& draw_list, image::Image& out);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Checks a size against the limits above and the context's: throws InputError
/// ("width 0 must be at least 1", "samples 8 exceeds GL_MAX_SAMPLES 4 of this OpenGL context").
void check_render_size(const RenderSize& size, const ContextInfo& info);

}  // namespace quatcam::render
