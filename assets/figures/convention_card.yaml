# Figure 7: the convention test card of a camera (also `quatcam figure --card FILE`): its
# frustum with OpenGL (solid) and OpenCV (thin) axes, the image corners' pixel coordinates
# (u, v) and the world axes. Change the camera's pose or intrinsics.
render: {width: 1024, height: 768, samples: 4, background: '#ffffff', shadows: false}
camera:
  fov_y_deg: 40
  # Where `quatcam figure --card` puts its viewer for this camera (scene::card_view): behind,
  # right of and above it, the whole card centred.
  position: [2.702, 3.162, 2.786]
  orientation: {look_at: [0.148, 1.080, 1.519], up: [-0.0391, 0.9664, -0.2542]}
lights:
  - {type: directional, direction: [-1, -2, -1.5], intensity: 2.6}
  - {type: directional, direction: [1, 0.5, -0.5], intensity: 0.8}
  - {type: ambient, intensity: 0.5}
diagrams:
  - camera_card:
      position: [0.4, 1.0, 1.6]
      orientation: {look_at: [0, 0.3, -1]}
      intrinsics: {fx: 500, fy: 500, cx: 319.5, cy: 239.5}
      width: 640
      height: 480
      depth: 1.0
      world_axes_at: [-0.653, 1.319, 1.99]   # the world axes drawn beside the camera (directions)
