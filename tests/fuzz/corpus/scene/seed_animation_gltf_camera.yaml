# Golden scene: tests/data/gltf/animated_rotations.gltf seen through its own camera 'main_cam'
# (yfov 0.6 rad, znear 0.05, zfar 50), which rides on the animated node 'arm' together with
# the 'hand' triangle; the three other triangles turn by LINEAR, STEP and CUBICSPLINE rotation
# keys. Frame 24 (t = 1 s) is the golden: the camera has moved with the arm, the triangles are
# between keys.
render: {width: 320, height: 240, samples: 4, fps: 24}
camera: {from_model: rig, name: main_cam}
objects:
  - name: rig
    model: ../../../tests/data/gltf/animated_rotations.gltf
    animation: spin
    material: {color: '#80b0e0'}
lights:
  - {type: ambient, intensity: 0.5}
  - {type: directional, direction: [0, 0, -1], intensity: 2.0}
