# A visual-inertial sequence: 20 frames a second of a small scene from a camera on a C² path
# (cubic B-splines for position and orientation, keys from before the first frame to after the
# last, so the path is C² over all frames), with a 200 Hz IMU riding on the camera
# (docs/datasets.md). `quatcam imu` writes the IMU alone; `render --layout euroc` writes the
# frames, the IMU and the ground truth as EuRoC's folders.
render: {width: 160, height: 120, samples: 1, background: '#1a1a20', fps: 20, duration: 1}
camera:
  fov_y_deg: 50
  interpolation: bspline
  keyframes:
    - {t: -0.5, position: [-0.8, 0.9, 4.0], orientation: {look_at: [0, 0.3, 0]}}
    - {t: 0.0, position: [0.0, 1.0, 4.0], orientation: {look_at: [0, 0.3, 0]}}
    - {t: 0.5, position: [1.2, 1.2, 3.6], orientation: {look_at: [0, 0.4, 0]}}
    - {t: 1.0, position: [2.2, 1.5, 2.8], orientation: {look_at: [0, 0.3, 0]}}
    - {t: 1.5, position: [2.8, 1.7, 1.6], orientation: {look_at: [0, 0.4, 0]}}
  imu:
    rate_hz: 200
    gravity: [0, -9.81, 0]
    # Noise of a consumer MEMS IMU (the EuRoC MAV's ADIS16448, as Kalibr's imu.yaml gives it).
    gyro: {noise_density: 1.6968e-4, random_walk: 1.9393e-5}
    accel: {noise_density: 2.0e-3, random_walk: 3.0e-3}
    seed: 7
objects:
  - name: floor
    primitive: plane
    scale: [6, 1, 6]
    material: {color: '#4b5563', roughness: 0.9}
  - name: cube
    primitive: cube
    position: [0, 0.35, 0]
    scale: 0.7
    material: {color: '#3b82f6', roughness: 0.35}
  - name: sphere
    primitive: sphere
    position: [1.2, 0.3, -0.6]
    scale: 0.6
    material: {color: '#e5e7eb', roughness: 0.25}
