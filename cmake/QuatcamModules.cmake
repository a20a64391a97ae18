# The modules of quatcam: the one place that lists them (../shared/STYLE.md, README "Layout").
# Each is a folder src/<module>/ with one job; read the list downwards, that is the dependency
# order, and nothing points upwards. Used by the build (library sources, one test program per
# module) and by the include test (tests/architecture/check_includes.cmake), which fails when a
# file reaches outside its module's row.
#
# QUATCAM_USES_<module>: the modules (or single headers of a module, "render/draw_list.h") that
#   <module> may include besides itself.
# QUATCAM_THIRD_PARTY_<module>: include prefixes of third-party and system headers it may use
#   (standard C++ headers are always allowed).
set(QUATCAM_MODULES base math sensor camera anim image text document render diagram model poses scene
    compare figure pipeline cli)

set(_posix "unistd.h;fcntl.h;poll.h;signal.h;spawn.h;sys/")

set(QUATCAM_USES_base "")
set(QUATCAM_THIRD_PARTY_base "fmt/;${_posix}")

set(QUATCAM_USES_math "base")
set(QUATCAM_THIRD_PARTY_math "Eigen/;fmt/")

set(QUATCAM_USES_sensor "base;math")
set(QUATCAM_THIRD_PARTY_sensor "Eigen/;fmt/")

set(QUATCAM_USES_camera "base;math")
set(QUATCAM_THIRD_PARTY_camera "Eigen/;fmt/")

set(QUATCAM_USES_anim "base;math")
set(QUATCAM_THIRD_PARTY_anim "Eigen/;fmt/")

set(QUATCAM_USES_image "base")
set(QUATCAM_THIRD_PARTY_image "Eigen/;png.h;libdeflate.h;isa-l/;stb/;openexr;fmt/;${_posix}")  # libdeflate.h: PNG image data and OpenEXR ZIP chunks (libdeflate-dev); isa-l/: igzip, OpenEXR ZIP chunks (libisal-dev, amd64); stb/: texture decoding (libstb-dev); openexr: OpenEXRCore, the C API of libopenexr, for the ground truth (libopenexr-dev)

set(QUATCAM_USES_text "base;image")
set(QUATCAM_THIRD_PARTY_text "ft2build.h;freetype/;fmt/")

set(QUATCAM_USES_document "base;math;image/color.h")
set(QUATCAM_THIRD_PARTY_document "Eigen/;yaml-cpp/;fmt/")

set(QUATCAM_USES_render "base;math;camera;image;text")
set(QUATCAM_THIRD_PARTY_render "Eigen/;GL/;EGL/;quatcam_gl_functions.h;fmt/;dlfcn.h;${_posix}")  # quatcam_gl_functions.h: generated (cmake/gl_functions.cmake); dlfcn.h: libOSMesa is opened at run time

set(QUATCAM_USES_diagram "base;math;camera;image/color.h;render/draw_list.h")
set(QUATCAM_THIRD_PARTY_diagram "Eigen/;fmt/")

set(QUATCAM_USES_model "base;math;anim;camera;image;render/draw_list.h")  # image: textures decoded at import
set(QUATCAM_THIRD_PARTY_model "Eigen/;assimp/;nlohmann/;fmt/;${_posix}")  # POSIX: capturing what assimp prints

set(QUATCAM_USES_poses "base;math;camera;document")
set(QUATCAM_THIRD_PARTY_poses "Eigen/;nlohmann/;fmt/")

set(QUATCAM_USES_scene "base;math;sensor;camera;anim;image/color.h;image/png_compression.h;image/environment_map.h;text;document;diagram;model;poses;render/draw_list.h")
set(QUATCAM_THIRD_PARTY_scene "Eigen/;yaml-cpp/;fmt/")

set(QUATCAM_USES_compare "base;math;image;text;poses")
set(QUATCAM_THIRD_PARTY_compare "Eigen/;nlohmann/;fmt/;quatcam_version.h;${_posix}")

set(QUATCAM_USES_figure "base;math;camera;anim;image;text;document;diagram;poses;scene;render/draw_list.h")
set(QUATCAM_THIRD_PARTY_figure "Eigen/;fmt/")

set(QUATCAM_USES_pipeline "base;math;sensor;camera;anim;image;text;document;render;diagram;model;poses;scene;compare;figure")
set(QUATCAM_THIRD_PARTY_pipeline "Eigen/;fmt/;nlohmann/;quatcam_version.h;${_posix}")

set(QUATCAM_USES_cli "base;math;sensor;camera;anim;image;text;document;render;diagram;model;poses;scene;compare;figure;pipeline")
set(QUATCAM_THIRD_PARTY_cli "Eigen/;CLI/;fmt/;nlohmann/;quatcam_version.h;${_posix}")

# Modules that make up quatcam_lib (everything but the executable's cli).
set(QUATCAM_LIBRARY_MODULES ${QUATCAM_MODULES})
list(REMOVE_ITEM QUATCAM_LIBRARY_MODULES cli)
