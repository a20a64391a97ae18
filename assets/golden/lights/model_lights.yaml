# Golden scene: the lights of a glTF file (model_lights.gltf, written by make_lights_gltf.py):
# its KHR_lights_punctual spot (warm, 20/30 degree cones, pointing down from 2 m) and its point
# light (blue, range 2 m) on a node that the model's animation 'slide' moves from x = -1 to +1.
# The scene declares no lights, so the model's replace the default rig. Frame 0: the bulb at
# x = -1 lights the wall's left; at 1 s it is at x = +1.
render: {width: 160, height: 120, samples: 4, background: '#1a1a20', fps: 4, duration: 1.0}
camera:
  fov_y_deg: 55
  position: [0, 2.2, 3.4]
  orientation: {look_at: [0, 0.4, 0]}
objects:
  - {name: room, model: model_lights.gltf, animation: slide}
