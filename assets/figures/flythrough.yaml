# Figure 5 of the course: a camera fly-through. The viewpoint (camera:) is fixed; the camera
# that flies is an object with a frustum, keyframed like any camera (looking at the bunny),
# drawn at its keyframes as fading ghosts, with its path as a tube (a trace of its origin).
# One frame (fps 1, duration 1): the figure is a still; the ghosts and the trace show the motion.
render: {width: 640, height: 420, samples: 4, background: '#ffffff', fps: 1, duration: 1, shadows: false}
camera:
  fov_y_deg: 31
  position: [0.9, 4.0, 5.6]
  orientation: {look_at: [0.0, 0.2, 0.65]}
objects:
  - name: ground
    grid: {size: 4, step: 0.5, line: 0.006}
    material: {color: '#c8ccd2', roughness: 0.9}
  - name: bunny
    model: /usr/share/glmark2/models/bunny.obj
    position: [0, 0.5, 0]
    scale: 0.5
    material: {color: '#c9a27e', roughness: 0.6}
  - name: flycam
    frustum: {fov_y_deg: 50, width: 640, height: 480, depth: 0.42, line: 0.014}
    material: {color: '#1f2f4f', roughness: 0.6}
    interpolation: {position: cubic}
    target: bunny
    keyframes:
      - {t: 0, position: [1.9, 0.45, -0.5]}
      - {t: 1, position: [1.55, 0.8, 1.05]}
      - {t: 2, position: [0.35, 1.1, 1.8]}
      - {t: 3, position: [-1.15, 0.95, 1.4]}
      - {t: 4, position: [-1.85, 0.6, 0.15]}
    ghost: {times: [0, 1, 2, 3, 4], opacity: [0.5, 1.0]}
  - name: path
    trace: {object: flycam, from: 0, to: 4, samples: 200, radius: 0.012}
    material: {color: '#e8730c', roughness: 0.5}
labels:   # beside each keyframe, outside the loop of the path
  - {text: 't = 0 s', at: [1.9, 0.45, -0.5], offset: [20, 0], align: left, size: 17}
  - {text: 't = 1 s', at: [1.55, 0.8, 1.05], offset: [20, -8], align: left, size: 17}
  - {text: 't = 2 s', at: [0.35, 1.1, 1.8], offset: [0, -26], align: top, size: 17}
  - {text: 't = 3 s', at: [-1.15, 0.95, 1.4], offset: [-20, -8], align: right, size: 17}
  - {text: 't = 4 s', at: [-1.85, 0.6, 0.15], offset: [-20, 0], align: right, size: 17}
