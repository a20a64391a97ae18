# The topics of `quatcam help TOPIC`: each is a Markdown file of the repository, whole, or the
# part of it between the lines `<!-- help: MARKER -->` and `<!-- /help -->`. The build embeds
# their text into the executable (cmake/embed_help.cmake), so the help is the docs and cannot
# drift from them; a marker that is missing fails the build.
#
# Each entry: NAME|FILE|MARKER (empty: the whole file)|SUMMARY (shown by `quatcam help`).
set(QUATCAM_HELP_TOPICS
    "scene|docs/scene-files.md||every key of a scene file: render, camera, objects, motion, lights, diagrams, labels"
    "orientation|docs/scene-files.md|orientation|every notation of an orientation, with the same rotation in each"
    "formats|docs/formats.md||the pose formats written (json, TUM, KITTI, nerfstudio, COLMAP) and their axes"
    "conventions|README.md|conventions|quaternions, frames, Euler angles and intrinsics in a few lines"
    "figure|docs/figures.md||figure files: views in a grid with captions"
    "quat|docs/quat.md||the quaternion calculator"
    "compare|docs/regression-testing.md||golden images and regression tests built on quatcam compare"
    "cli|docs/cli.md||every subcommand and option, PNG metadata, limits, video out"
    "backends|docs/backends.md||the GL backends OSMesa and EGL: --backend, QUATCAM_BACKEND, --device, info --gl")
